//! The recursive Newton–Euler algorithm against the generated (symbolically derived) inverse
//! dynamics, for every arm and perturbed plants: two independent derivations, one answer.

use hinfgen::Arm;
use hinfgen_check::physics::perturbed;
use hinfgen_check::rnea::Chain;
use hinfgen_core::Rng;
use hinfgen_core::vec::rel_err;

fn check<A: Arm<N, Params = hinfgen::PlanarParams<N>>, const N: usize>(angle_offset: f64) {
    let mut rng = Rng::new(77 + N as u64);
    for _ in 0..500 {
        let mut p = perturbed(&mut rng, &A::NOMINAL);
        p.armature = rng.vector(0.0, 5.0); // drives the nominal arms lack
        let chain = Chain { relative_angles: A::RELATIVE_ANGLES, angle_offset, gravity: A::GRAVITY, params: p };
        let (q, qd, qdd): ([f64; N], [f64; N], [f64; N]) =
            (rng.vector(-3.2, 3.2), rng.vector(-3.0, 3.0), rng.vector(-10.0, 10.0));
        let want = A::inverse_dynamics_param(&q, &qd, &qdd, &p);
        let got = chain.inverse_dynamics(&q, &qd, &qdd);
        assert!(rel_err(&got, &want) <= 1e-12, "{}: RNEA {got:?} vs generated {want:?}", A::NAME);
    }
}

macro_rules! rnea_test {
    ($module:ident, $ty:ident, $n:literal) => {
        #[test]
        fn $module() {
            check::<hinfgen::arm::$ty, $n>(hinfgen_generated::$module::ANGLE_OFFSET);
        }
    };
}

hinfgen_generated::for_each_planar_arm!(rnea_test);
