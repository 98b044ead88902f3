//! Bench-only: CasADi's own C code for the benchmarked functions, behind a small safe wrapper,
//! so criterion can run it beside hinfgen's generated Rust on the same inputs.

use std::ffi::{CString, c_char, c_int};

type EvalFn = unsafe extern "C" fn(*const *const f64, *mut *mut f64, *mut i64, *mut f64, c_int) -> c_int;
type WorkFn = unsafe extern "C" fn(*mut i64, *mut i64, *mut i64, *mut i64) -> c_int;

#[repr(C)]
struct Entry {
    name: *const c_char,
    eval: Option<EvalFn>,
    work: Option<WorkFn>,
}

unsafe extern "C" {
    /// bench/casadi_c/registry.c: the function table, by `<arm>_<function>`.
    fn hinfgen_casadi_lookup(name: *const c_char) -> *const Entry;
}

/// One CasADi-generated C function with its work arrays.
pub struct CasadiFn {
    eval: EvalFn,
    args: Vec<*const f64>,
    res: Vec<*mut f64>,
    iw: Vec<i64>,
    w: Vec<f64>,
}

impl CasadiFn {
    /// The C function `<arm>_<function>`, or None if the registry does not have it.
    pub fn new(symbol: &str) -> Option<Self> {
        let name = CString::new(symbol).ok()?;
        // SAFETY: the registry is a static, null-terminated table of valid entries.
        let entry = unsafe { hinfgen_casadi_lookup(name.as_ptr()).as_ref()? };
        let (eval, work) = (entry.eval?, entry.work?);
        let (mut sz_arg, mut sz_res, mut sz_iw, mut sz_w) = (0i64, 0i64, 0i64, 0i64);
        // SAFETY: CasADi's *_work writes the four sizes and nothing else.
        unsafe { work(&mut sz_arg, &mut sz_res, &mut sz_iw, &mut sz_w) };
        Some(CasadiFn {
            eval,
            args: vec![std::ptr::null(); sz_arg as usize],
            res: vec![std::ptr::null_mut(); sz_res as usize],
            iw: vec![0; sz_iw as usize],
            w: vec![0.0; sz_w as usize],
        })
    }

    /// Evaluate with dense column-major inputs into one dense column-major output.
    ///
    /// Panics if the slices are shorter than the function's ports (checked by the caller's
    /// shapes; CasADi reads exactly the dense sizes).
    #[inline]
    pub fn call(&mut self, inputs: &[&[f64]], out: &mut [f64]) {
        assert!(inputs.len() <= self.args.len() && !self.res.is_empty());
        for (slot, x) in self.args.iter_mut().zip(inputs) {
            *slot = x.as_ptr();
        }
        self.res[0] = out.as_mut_ptr();
        // SAFETY: the pointers address live slices of the function's dense input and output
        // sizes, and the work arrays have the sizes CasADi asked for.
        unsafe { (self.eval)(self.args.as_ptr(), self.res.as_mut_ptr(), self.iw.as_mut_ptr(), self.w.as_mut_ptr(), 0) };
    }
}

/// Size of the state pool.
pub const POOL: usize = 1024;

/// Sampling range of a benchmark input, by port name (the interface's names).
fn range(port: &str) -> (f64, f64) {
    let pi = std::f64::consts::PI;
    match port {
        "q" | "q_ref" => (-pi, pi),
        "qd" | "qd_ref" | "ed" => (-2.0, 2.0),
        "qdd" | "qdd_ref" => (-5.0, 5.0),
        "tau" => (-50.0, 50.0),
        "e" => (-0.5, 0.5),
        // The controller design the laws take at run time (any values time the same).
        "kp" => (50.0, 200.0),
        "kv" => (10.0, 30.0),
        "p21" | "p22" => (0.1, 2.0),
        "r" => (0.5, 2.0),
        other => panic!("no benchmark sampling range for input {other:?}"),
    }
}

/// A pool of seeded inputs of one function that benchmarks cycle through (no single repeated
/// state): `POOL` sets of flat inputs, one vector per port.
pub struct Pool {
    inputs: Vec<Vec<Vec<f64>>>,
}

impl Pool {
    /// Inputs for a function with these ports and lengths, from `seed`.
    #[must_use]
    pub fn new(seed: u64, ports: &[&str], lens: &[usize]) -> Self {
        let mut rng = hinfgen_core::Rng::new(seed);
        let inputs = (0..POOL)
            .map(|_| {
                ports
                    .iter()
                    .zip(lens)
                    .map(|(port, len)| {
                        let (lo, hi) = range(port);
                        (0..*len).map(|_| rng.uniform(lo, hi)).collect()
                    })
                    .collect()
            })
            .collect();
        Pool { inputs }
    }

    /// The flat inputs of state `k`.
    #[must_use]
    pub fn get(&self, k: usize) -> Vec<&[f64]> {
        self.inputs[k % POOL].iter().map(Vec::as_slice).collect()
    }

    /// The (q, q̇, q̈) states of an `N`-joint inverse dynamics, typed, seeded as the generated
    /// function's pool: what `check/src/rnea.rs` is called with beside it.
    #[must_use]
    pub fn id_states<const N: usize>() -> Vec<[[f64; N]; 3]> {
        let pool = Pool::new(7, &["q", "qd", "qdd"], &[N; 3]);
        (0..POOL)
            .map(|k| {
                let s = pool.get(k);
                std::array::from_fn(|j| *hinfgen_generated::flat::vector(s[j]))
            })
            .collect()
    }
}
