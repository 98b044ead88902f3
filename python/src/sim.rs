//! `hinfgen.simulate`: one closed-loop run of an arm's generated controller on its plant, with
//! the checks `hinfgen run` makes, named by the Python arguments.

use hinfgen_generated::{Arm, ParamSet};
use hinfgen_sim::controller::ControllerDesign;
use hinfgen_sim::disturbance::Signal;
use hinfgen_sim::friction::Friction;
use hinfgen_sim::simulate::{self as sim, Integrator, Limits, Scenario};
use hinfgen_sim::trajectory::Trajectory;
use hinfgen_study::LawKind;

/// A run, as the Python arguments give it (already finite where checked on the Python side).
pub struct Request {
    /// "ctc" or "hinf".
    pub law: String,
    /// The H∞ law's weight (default: the designed r).
    pub r: Option<f64>,
    /// "cubic" or "quintic".
    pub trajectory: String,
    /// The reference's start and end [rad]; default: inside the joint ranges, 0.5 rad apart.
    pub q0: Option<Vec<f64>>,
    /// See `q0`.
    pub qf: Option<Vec<f64>>,
    /// The move's duration [s].
    pub tf: f64,
    /// Simulated time [s].
    pub horizon: f64,
    /// The RK4 step, or the Dormand–Prince output step [s].
    pub step: f64,
    /// "rk4" or "dormand_prince".
    pub integrator: String,
    /// Zero-order-hold control period [s]; `None`: continuous.
    pub control_period: Option<f64>,
    /// Constant disturbance T_d [N m] (default 0).
    pub td: Option<Vec<f64>>,
    /// Torque limits [N m] (default: the arm's).
    pub effort: Option<Vec<f64>>,
    /// Initial tracking error e(0) [rad] (default 0).
    pub initial_error: Option<Vec<f64>>,
    /// The plant's parameters, flat column-major by the arm's parameter names; `None`: nominal.
    pub plant: Vec<Option<Vec<f64>>>,
}

/// A finished run: its samples as columns and its metrics.
pub struct Output {
    /// Number of joints.
    pub n: usize,
    /// Sample times [s].
    pub t: Vec<f64>,
    /// Per-sample joint values, sample after sample, by name (q, qd, q_ref, e, ed, tau, u, w, friction).
    pub series: Vec<(&'static str, Vec<f64>)>,
    /// Per-joint metrics by name.
    pub metrics: Vec<(&'static str, Vec<f64>)>,
    /// Scalar metrics by name.
    pub scalars: Vec<(&'static str, f64)>,
}

fn vector<const N: usize>(name: &str, v: &Option<Vec<f64>>, default: [f64; N]) -> Result<[f64; N], String> {
    match v {
        None => Ok(default),
        Some(v) if v.len() != N => Err(format!("{name}: must have {N} values (one per joint), got {}", v.len())),
        Some(v) => Ok(core::array::from_fn(|i| v[i])),
    }
}

/// Run `req` for arm `A`.
pub fn simulate<A: Arm<N>, const N: usize>(req: &Request) -> Result<Output, String> {
    let design = ControllerDesign::<N>::compiled::<A>();
    let law = match req.law.as_str() {
        "ctc" => LawKind::Ctc,
        "hinf" => LawKind::Hinf,
        other => return Err(format!("law: must be \"ctc\" or \"hinf\", got {other:?}")),
    };
    if let Some(r) = req.r {
        if !(1e-12..=1e12).contains(&r) {
            return Err(format!("r: must be in [1e-12, 1e12] (the arm files' range of controller.r), got {r:e}"));
        }
        if !law.takes_weight() {
            return Err("r: only allowed with law=\"hinf\"".to_owned());
        }
    }
    let law = law.law(req.r, design.r());
    let limits = Limits::<N>::of::<A>();
    let q0 = vector::<N>("q0", &req.q0, limits.inside())?;
    let qf = vector::<N>("qf", &req.qf, limits.move_from(&q0, 0.5))?;
    if !(req.tf.is_finite() && req.tf > 0.0) {
        return Err(format!("tf: must be finite and > 0 [s], got {}", req.tf));
    }
    let trajectory = match req.trajectory.as_str() {
        "cubic" => Trajectory::Cubic { q0, qf, tf: req.tf },
        "quintic" => Trajectory::Quintic { q0, qf, tf: req.tf },
        other => return Err(format!("trajectory: must be \"cubic\" or \"quintic\", got {other:?}")),
    };
    for (name, x) in [("horizon", req.horizon), ("step", req.step)] {
        if !(x.is_finite() && x > 0.0) {
            return Err(format!("{name}: must be finite and > 0 [s], got {x}"));
        }
    }
    sim::recorded_samples::<N>(req.horizon, req.step).map_err(|m| format!("step, horizon: {m}"))?;
    if let Some(p) = req.control_period
        && !(p.is_finite() && p >= req.step)
    {
        return Err(format!("control_period: must be finite and >= step ({} s) [s], got {p}", req.step));
    }
    let integrator = match req.integrator.as_str() {
        "rk4" => Integrator::Rk4 { h: req.step },
        "dormand_prince" => Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10, h: req.step },
        other => return Err(format!("integrator: must be \"rk4\" or \"dormand_prince\", got {other:?}")),
    };
    if matches!(integrator, Integrator::Rk4 { .. })
        && let Some(t) = trajectory.off_grid(req.step)
    {
        return Err(format!(
            "step: RK4 needs the trajectory's breakpoint t = {t} s to be a whole number of steps, got {} s",
            req.step
        ));
    }
    if sim::whole_steps(req.horizon, req.step).is_none() {
        return Err(format!("horizon: must be a whole number of steps (step {} s), got {} s", req.step, req.horizon));
    }
    if trajectory.end_time() > req.horizon {
        return Err(format!(
            "horizon: must be >= the trajectory's end t = {} s, got {} s",
            trajectory.end_time(),
            req.horizon
        ));
    }
    let td = vector::<N>("td", &req.td, [0.0; N])?;
    let effort = vector::<N>("effort", &req.effort, A::EFFORT)?;
    if let Some(i) = effort.iter().position(|e| e.is_nan() || *e <= 0.0) {
        return Err(format!("effort: must be > 0 [N m] per joint, got {} at joint {}", effort[i], i + 1));
    }
    let initial_error = vector::<N>("initial_error", &req.initial_error, [0.0; N])?;
    let mut plant = A::NOMINAL;
    for (k, value) in req.plant.iter().enumerate() {
        if let Some(flat) = value {
            for link in 0..N {
                for (j, x) in plant.block_mut(k, link).iter_mut().enumerate() {
                    *x = flat[j * N + link];
                }
            }
        }
    }
    let s = Scenario {
        trajectory,
        law,
        design,
        precision: hinfgen_sim::Precision::F64,
        friction: [Friction::None; N],
        disturbances: vec![Signal::Constant { value: td }],
        plant,
        effort,
        initial_error,
        horizon: req.horizon,
        integrator,
        sample_period: req.control_period,
        bound: 1e3,
        limits,
        hard_stops: None,
    };
    let run = sim::simulate::<A, N>(&s).map_err(|e| e.to_string())?;
    let column =
        |get: fn(&sim::Sample<N>) -> &[f64; N]| -> Vec<f64> { run.samples.iter().flat_map(|x| *get(x)).collect() };
    let m = &run.metrics;
    Ok(Output {
        n: N,
        t: run.samples.iter().map(|x| x.t).collect(),
        series: vec![
            ("q", column(|x| &x.q)),
            ("qd", column(|x| &x.qd)),
            ("q_ref", column(|x| &x.q_ref)),
            ("e", column(|x| &x.e)),
            ("ed", column(|x| &x.ed)),
            ("tau", column(|x| &x.tau)),
            ("u", column(|x| &x.u)),
            ("w", column(|x| &x.w)),
        ],
        metrics: vec![
            ("max_e", m.max_e.to_vec()),
            ("max_ed", m.max_ed.to_vec()),
            ("l2_e", m.l2_e.to_vec()),
            ("rms_e", m.rms_e.to_vec()),
            ("peak_tau", m.peak_tau.to_vec()),
            ("saturated", m.saturated.to_vec()),
            ("outside_range", m.outside_range.to_vec()),
            ("over_velocity", m.over_velocity.to_vec()),
        ],
        scalars: vec![
            ("z_l2", m.z_l2),
            ("w_l2", m.w_l2),
            ("attenuation", m.attenuation()),
            ("certified_gamma", law.certified_gamma(&s.design)),
            ("steps", run.steps as f64),
        ],
    })
}
