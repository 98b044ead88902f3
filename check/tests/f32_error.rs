//! Every function of every arm compiled in, in f32 against f64 at 10⁵ seeded states: the
//! measured error stays under the bound derived from the IR ([`hinfgen_check::single`]) at
//! every state and output element. With `HINFGEN_F32_RECORD=<dir>` each arm's figures are
//! also written to `<dir>/<arm>.json`, which `make f32-error` turns into docs/f32-error.md.

use std::fmt::Write as _;
use std::path::Path;

use hinfgen_check::single::{STATES, measure};

fn run<A: hinfgen_generated::Arm<N>, const N: usize>(single: &[hinfgen_generated::Function]) {
    let ir_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../design/ir");
    // `Arm::SINGLE`, through which the simulator runs the f32 laws, is the module's table.
    let names = |t: &[hinfgen_generated::Function]| t.iter().map(|f| f.name).collect::<Vec<_>>();
    assert_eq!(names(A::SINGLE), names(single), "{}: Arm::SINGLE is not the single module's table", A::NAME);
    let results = measure::<A, N>(&ir_dir, single, STATES, 21);
    let mut json = String::from("[\n");
    for (k, r) in results.iter().enumerate() {
        let sep = if k + 1 == results.len() { "" } else { "," };
        let _ = writeln!(
            json,
            "  {{\"function\": \"{}\", \"p50\": {:e}, \"p99\": {:e}, \"max\": {:e}, \"bound\": {:e}, \"states\": {STATES}}}{sep}",
            r.function, r.p50, r.p99, r.max, r.bound_max
        );
    }
    json.push_str("]\n");
    if let Ok(dir) = std::env::var("HINFGEN_F32_RECORD") {
        std::fs::create_dir_all(&dir).expect("record directory");
        std::fs::write(Path::new(&dir).join(format!("{}.json", A::NAME)), &json).expect("record file");
    }
    // Without fused multiply–adds, the generated f32 code is the IR evaluated op by op in f32.
    #[cfg(not(target_feature = "fma"))]
    {
        let programs = hinfgen_check::single::programs(&ir_dir.join(format!("{}.json", A::NAME)));
        let reference = hinfgen_check::cross_check::load(&ir_dir.join(format!("{}.reference.json", A::NAME)));
        for f in single {
            let e = &reference.functions[f.name];
            let (mut got, mut want) = (vec![0.0; f.output_len], vec![0.0; f.output_len]);
            for k in 0..reference.samples {
                let inputs: Vec<&[f64]> = f.inputs.iter().map(|port| e.inputs[*port][k].as_slice()).collect();
                (f.call)(&inputs, &mut got);
                programs[f.name].eval_f32(&inputs, hinfgen_generated::math::single::sincos, &mut want);
                assert!(
                    got.iter().zip(&want).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "{}::{} sample {k}: the generated f32 code is not the IR in f32: {got:?} != {want:?}",
                    A::NAME,
                    f.name
                );
            }
        }
    }
    for r in &results {
        assert!(
            r.violations == 0,
            "{}::{}: the f32 error exceeds the derived bound at {} of {STATES} states; first (state, element, error, bound) {:?}",
            A::NAME,
            r.function,
            r.violations,
            r.first_violation
        );
    }
}

macro_rules! tests {
    ($module:ident, $ty:ident, $n:literal) => {
        #[test]
        fn $module() {
            run::<hinfgen_generated::$module::$ty, $n>(&hinfgen_generated::$module::single::FUNCTIONS);
        }
    };
}

hinfgen_generated::for_each_arm!(tests);
