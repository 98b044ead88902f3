//! The empirical H∞ check: a battery of disturbance signals for each law, its measured
//! attenuation against the law's certified γ*.

use hinfgen_sim::disturbance::{RandomSignal, Signal};
use hinfgen_sim::friction::{Friction, GENERIC_FRICTION, JointFriction};
use hinfgen_sim::trajectory::Trajectory;
use hinfgen_sim::{Arm, ControllerDesign, Integrator, Law, Scenario, simulate};

use crate::error::BatteryError;
use crate::spec::FrictionModel;
use crate::study::Study;

/// The disturbance battery of the empirical H∞ check: 21 signals with zero initial error —
/// constants, steps, sinusoids across the closed loop's bandwidth, chirps, seeded random
/// signals, and each friction model with T_d. Amplitudes follow `td`.
pub fn battery<A: Arm<N>, const N: usize>(
    td: [f64; N],
    study: Option<&Study<N>>,
) -> Vec<(String, Vec<Signal<N>>, [Friction; N])> {
    let none = [Friction::None; N];
    let amp = td.map(f64::abs).iter().fold(0.0_f64, |a, b| a.max(*b)).max(1.0);
    let alt: [f64; N] = core::array::from_fn(|i| if i % 2 == 0 { amp } else { -amp });
    let mut v: Vec<(String, Vec<Signal<N>>, [Friction; N])> = vec![
        ("constant T_d".to_owned(), vec![Signal::Constant { value: td }], none),
        ("constant -T_d".to_owned(), vec![Signal::Constant { value: td.map(|x| -x) }], none),
        ("constant alternating".to_owned(), vec![Signal::Constant { value: alt }], none),
    ];
    for t0 in [0.1, 0.5, 1.0] {
        v.push((format!("step at {t0} s"), vec![Signal::Step { t0, value: td }], none));
    }
    for f in [0.3, 1.0, 1.6, 3.0, 10.0] {
        v.push((format!("sinusoid {f} Hz"), vec![Signal::Sinusoid { amplitude: alt, frequency: f, phase: 0.5 }], none));
    }
    v.push(("chirp 0.1-5 Hz".to_owned(), vec![Signal::Chirp { amplitude: alt, f0: 0.1, f1: 5.0, t1: 1.0 }], none));
    v.push(("chirp 5-0.1 Hz".to_owned(), vec![Signal::Chirp { amplitude: alt, f0: 5.0, f1: 0.1, t1: 1.0 }], none));
    for (seed, cutoff) in [(1, 2.0), (2, 5.0), (3, 5.0), (4, 20.0)] {
        v.push((
            format!("random seed {seed}, {cutoff} Hz"),
            vec![Signal::Random(RandomSignal::new(seed, [amp; N], cutoff))],
            none,
        ));
    }
    v.push((
        "T_d + sinusoid 1.6 Hz".to_owned(),
        vec![Signal::Constant { value: td }, Signal::Sinusoid { amplitude: alt, frequency: 1.6, phase: 0.0 }],
        none,
    ));
    for model in [FrictionModel::Coulomb, FrictionModel::Dahl, FrictionModel::Lugre] {
        let friction = match study {
            Some(s) => s.friction_model(model),
            None => default_friction::<A, N>(model),
        };
        v.push((format!("T_d + {}", model.name()), vec![Signal::Constant { value: td }], friction));
    }
    v
}

/// Friction for runs without a study file. Coulomb + viscous takes each joint's values from the
/// arm's URDF (`<dynamics friction damping>`, `Arm::FRICTION` and `Arm::DAMPING`) when it gives
/// any; otherwise, and for the Dahl and LuGre models, which need parameters a URDF does not
/// carry, every joint gets [`GENERIC_FRICTION`].
pub fn default_friction<A: Arm<N>, const N: usize>(model: FrictionModel) -> [Friction; N] {
    default_joints::<A, N>(model).map(|j| model.of(&j))
}

/// The joint friction parameters of [`default_friction`].
pub fn default_joints<A: Arm<N>, const N: usize>(model: FrictionModel) -> [JointFriction; N] {
    let from_urdf = model == FrictionModel::Coulomb && A::FRICTION.iter().chain(&A::DAMPING).any(|x| *x > 0.0);
    core::array::from_fn(|i| {
        if from_urdf {
            JointFriction { fc: A::FRICTION[i], sigma1: A::DAMPING[i], ..GENERIC_FRICTION }
        } else {
            GENERIC_FRICTION
        }
    })
}

/// One battery result.
#[derive(Debug, Clone)]
pub struct BatteryResult {
    /// The law, e.g. "computed torque" or "H∞, r = 1e-6".
    pub law: String,
    /// The battery signal's name.
    pub signal: String,
    /// Measured attenuation ‖z‖₂ / ‖w‖₂.
    pub ratio: f64,
    /// The law's certified bound γ*, which `ratio` must not exceed.
    pub gamma: f64,
}

/// Run the battery for computed torque and the H∞ law at each r of design `design`, on
/// `trajectory`.
#[allow(clippy::too_many_arguments)]
pub fn run_battery<A: Arm<N>, const N: usize>(
    design: &ControllerDesign<N>,
    trajectory: &Trajectory<N>,
    td: [f64; N],
    rs: &[f64],
    horizon: f64,
    step: f64,
    study: Option<&Study<N>>,
) -> Result<Vec<BatteryResult>, BatteryError> {
    let mut out = Vec::new();
    for law in Law::battery(rs) {
        let (name, gamma) = (law.label(), law.certified_gamma(design));
        for (signal, disturbances, friction) in battery::<A, N>(td, study) {
            let s = Scenario {
                trajectory: trajectory.clone(),
                law,
                design: design.clone(),
                friction,
                disturbances,
                plant: A::NOMINAL,
                effort: A::EFFORT,
                initial_error: [0.0; N],
                horizon,
                integrator: Integrator::Rk4 { h: step },
                sample_period: None,
                bound: 1e3,
                limits: hinfgen_sim::Limits::of::<A>(),
                hard_stops: None,
            };
            let run = simulate::<A, N>(&s).map_err(|source| BatteryError {
                law: name.clone(),
                signal: signal.clone(),
                source: Box::new(source),
            })?;
            out.push(BatteryResult { law: name.clone(), signal, ratio: run.metrics.attenuation(), gamma });
        }
    }
    Ok(out)
}
