//! The simulator's parts: trajectories, friction models, disturbances, integrators, divergence.

use hinfgen::Arm;
use hinfgen::disturbance::{Series, Signal};
use hinfgen::friction::Friction;
use hinfgen::sim::{ControllerDesign, Integrator, Law, Scenario, SimError, simulate};
use hinfgen::trajectory::Trajectory;

type Paper = hinfgen::arm::Paper2link;

fn trajectories() -> Vec<(&'static str, Trajectory<2>)> {
    vec![
        ("cubic", Trajectory::Cubic { q0: [0.1, 0.2], qf: [1.3, -0.4], tf: 1.0 }),
        ("quintic", Trajectory::Quintic { q0: [0.1, 0.2], qf: [1.3, -0.4], tf: 1.5 }),
        (
            "via points",
            Trajectory::ViaPoints {
                times: vec![0.0, 0.4, 1.0, 1.6],
                points: vec![[0.0, 0.0], [0.5, -0.3], [0.2, 0.4], [1.0, 0.1]],
            },
        ),
    ]
}

#[test]
fn trajectory_derivatives_are_consistent() {
    // Central differences of q_ref and qd_ref against qd_ref and qdd_ref, away from the knots.
    let h = 1e-6;
    for (name, tr) in trajectories() {
        for k in 1..400 {
            let t = k as f64 * 0.005 + 0.0013;
            let (a, b, c) = (tr.at(t - h), tr.at(t), tr.at(t + h));
            for i in 0..2 {
                let dq = (c.q[i] - a.q[i]) / (2.0 * h);
                let dqd = (c.qd[i] - a.qd[i]) / (2.0 * h);
                assert!(
                    (dq - b.qd[i]).abs() <= 1e-7 * (1.0 + b.qd[i].abs()),
                    "{name} t={t}: dq/dt {dq} vs qd {}",
                    b.qd[i]
                );
                assert!(
                    (dqd - b.qdd[i]).abs() <= 1e-5 * (1.0 + b.qdd[i].abs()),
                    "{name} t={t}: dqd/dt {dqd} vs qdd {}",
                    b.qdd[i]
                );
            }
        }
        let end = tr.at(tr.end_time() + 1.0);
        assert_eq!(end.qd, [0.0; 2], "{name}: holds at rest after the end");
        assert_eq!(end.qdd, [0.0; 2]);
    }
}

#[test]
fn trajectory_endpoints() {
    let Trajectory::Cubic { q0, qf, .. } = trajectories()[0].1.clone() else { unreachable!() };
    let tr = &trajectories()[0].1;
    assert_eq!(tr.at(0.0).q, q0);
    assert!((tr.at(1.0).q[0] - qf[0]).abs() < 1e-15);
    let via = &trajectories()[2].1;
    assert!((via.at(0.4).q[0] - 0.5).abs() < 1e-12 && (via.at(1.0).q[1] - 0.4).abs() < 1e-12);
}

const LUGRE: Friction = Friction::LuGre { sigma0: 1.2, sigma1: 1.0, sigma2: 1.0, fc: 1.0, fs: 1.5, vs: 0.01 };

#[test]
fn lugre_steady_state_is_g_sigma0_plus_sigma1_v() {
    let Friction::LuGre { sigma0, sigma1, fc, fs, vs, .. } = LUGRE else { unreachable!() };
    for v in [-2.0_f64, -0.05, -0.005, 0.003, 0.01, 0.2, 3.0] {
        // ż = 0  <=>  z = g(v) sgn(v); z relaxes with time constant g/|v|, so step in
        // fractions of it (explicit Euler contracts the error by 0.99 per step).
        let g = (fc + (fs - fc) * (-(v / vs) * (v / vs)).exp()) / sigma0;
        let h = 0.01 * g / v.abs();
        let mut z = 0.0;
        for _ in 0..5000 {
            z += h * LUGRE.state_rate(v, z);
        }
        let want = g * sigma0 * v.signum() + sigma1 * v;
        let got = LUGRE.torque(v, z);
        assert!((got - want).abs() <= 1e-9 * want.abs().max(1.0), "v = {v}: {got} vs {want}");
    }
}

#[test]
fn dahl_approaches_coulomb_at_large_displacement() {
    let dahl = Friction::Dahl { sigma0: 1.0, fc: 5.0, sigma1: 0.0 };
    for v in [-0.5_f64, 0.5, 2.0] {
        let (mut fd, h) = (0.0, 1e-3);
        // after a displacement of 40 F_c/σ₀ the state is within e^-40 of ±F_c
        let steps = (40.0 * 5.0 / v.abs() / h) as usize;
        for _ in 0..steps {
            fd += h * dahl.state_rate(v, fd);
        }
        assert!((dahl.torque(v, fd) - 5.0 * v.signum()).abs() < 1e-6, "v = {v}: {fd}");
    }
}

#[test]
fn friction_is_dissipative() {
    // Coulomb + viscous: F v >= 0 at every velocity. Dahl and LuGre (from rest, zero state):
    // the energy ∫ F v dt put into friction is never negative (they are passive).
    let cv = Friction::CoulombViscous { fc: 5.0, fv: 1.0 };
    let mut rng = hinfgen::rng::Rng::new(5);
    for _ in 0..1000 {
        let v = rng.uniform(-3.0, 3.0);
        assert!(cv.torque(v, 0.0) * v >= 0.0);
    }
    for model in [Friction::Dahl { sigma0: 1.0, fc: 5.0, sigma1: 1.0 }, LUGRE] {
        let (mut z, mut work, h) = (0.0, 0.0, 1e-4);
        for k in 0..200_000 {
            let t = k as f64 * h;
            let v = 0.8 * (3.0 * t).sin() + 0.3 * (11.0 * t).cos() - 0.3;
            work += h * model.torque(v, z) * v;
            z += h * model.state_rate(v, z);
            assert!(work >= -1e-9, "{model:?}: friction generated energy {work} at t = {t}");
        }
    }
}

fn scenario(integrator: Integrator) -> Scenario<hinfgen::PlanarParams<2>, 2> {
    let deg = std::f64::consts::PI / 180.0;
    Scenario {
        trajectory: Trajectory::Cubic { q0: [10.0 * deg, 15.0 * deg], qf: [75.0 * deg, 65.0 * deg], tf: 1.0 },
        law: Law::Hinf { r: 1e-6 },
        design: ControllerDesign::compiled::<Paper>(),
        precision: hinfgen_sim::Precision::F64,
        friction: [Friction::None; 2],
        disturbances: vec![Signal::Sinusoid { amplitude: [10.0, -20.0], frequency: 1.0, phase: 0.0 }],
        plant: Paper::NOMINAL,
        effort: Paper::EFFORT,
        initial_error: [0.01, -0.02],
        horizon: 1.5,
        integrator,
        sample_period: None,
        bound: 1e3,
        limits: hinfgen::sim::Limits::of::<Paper>(),
        hard_stops: None,
    }
}

#[test]
fn rk4_and_dormand_prince_agree() {
    let a = simulate::<Paper, 2>(&scenario(Integrator::Rk4 { h: 1e-4 })).unwrap();
    let b = simulate::<Paper, 2>(&scenario(Integrator::DormandPrince { rtol: 1e-10, atol: 1e-12, h: 1e-3 })).unwrap();
    let (fa, fb) = (a.samples.last().unwrap(), b.samples.last().unwrap());
    for i in 0..2 {
        assert!((fa.q[i] - fb.q[i]).abs() < 1e-9, "q[{i}]: {} vs {}", fa.q[i], fb.q[i]);
    }
    assert!((a.metrics.z_l2 - b.metrics.z_l2).abs() < 1e-8 * a.metrics.z_l2);
    assert!(b.steps < a.steps, "the adaptive method should need fewer steps on a smooth case");
}

#[test]
fn sampled_controller_with_zero_order_hold() {
    let mut s = scenario(Integrator::Rk4 { h: 1e-4 });
    let continuous = simulate::<Paper, 2>(&s).unwrap();
    s.sample_period = Some(1e-3);
    let sampled = simulate::<Paper, 2>(&s).unwrap();
    // torques are piecewise constant over each control period
    let taus: Vec<f64> = sampled.samples[1..10].iter().map(|x| x.tau[0]).collect();
    assert!(taus.windows(2).all(|w| w[0] == w[1]), "{taus:?}");
    // and a 1 kHz controller tracks almost as well as the continuous one
    let (c, d) = (continuous.metrics.max_e[1], sampled.metrics.max_e[1]);
    assert!((d - c).abs() < 0.2 * c, "continuous {c} vs sampled {d}");
    s.sample_period = Some(1.5e-4);
    assert!(matches!(simulate::<Paper, 2>(&s), Err(SimError::Invalid(m)) if m.contains("whole number of steps")));
}

#[test]
fn divergence_is_an_error_naming_time_and_cause() {
    let mut s = scenario(Integrator::Rk4 { h: 0.05 });
    s.disturbances = vec![Signal::Constant { value: [1e9, 1e9] }];
    let err = simulate::<Paper, 2>(&s).unwrap_err().to_string();
    assert!(err.starts_with("diverged at t = "), "{err}");
    assert!(err.contains("likely cause: the step h = 0.05 s is too large"), "{err}");
}

#[test]
fn csv_series_replay() {
    let s = Series::<2>::parse_csv("t,w1,w2\n0,0,0\n1,10,-10\n2,10,-10\n", "w.csv").unwrap();
    let sig = Signal::Series(s);
    assert_eq!(sig.at(0.5), [5.0, -5.0]);
    assert_eq!(sig.at(5.0), [10.0, -10.0]);
    let e = Series::<2>::parse_csv("t,w1,w2\n0,0,0\n0,1,1\n", "w.csv").unwrap_err().to_string();
    assert_eq!(e, "w.csv:3: time 0 does not increase (previous 0)");
    let e = Series::<2>::parse_csv("0,1\n", "w.csv").unwrap_err().to_string();
    assert_eq!(e, "w.csv:1: expected 3 columns (t, w1..w2), got 2");
}

#[test]
fn csv_output_has_named_columns() {
    let run = simulate::<Paper, 2>(&Scenario { horizon: 0.01, ..scenario(Integrator::Rk4 { h: 1e-3 }) }).unwrap();
    let mut out = Vec::new();
    // A planar arm numbers its joints.
    assert_eq!(hinfgen::arm::joint_names::<Paper, 2>(), [None, None]);
    hinfgen::sim::write_csv(&run.samples, &[None, None], &mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    assert_eq!(
        text.lines().next().unwrap(),
        "t [s],q1 [rad],q2 [rad],qd1 [rad/s],qd2 [rad/s],q_ref1 [rad],q_ref2 [rad],e1 [rad],e2 [rad],ed1 [rad/s],\
         ed2 [rad/s],tau1 [N m],tau2 [N m],u1 [N m],u2 [N m],w1 [N m],w2 [N m]"
    );
    assert_eq!(text.lines().count(), 12);
    let row: Vec<f64> = text.lines().nth(3).unwrap().split(',').map(|x| x.parse().unwrap()).collect();
    let s = &run.samples[2];
    assert_eq!(row.len(), 17);
    assert!((row[3] - s.qd[0]).abs() <= 1e-9 * s.qd[0].abs() && (row[4] - s.qd[1]).abs() <= 1e-9 * s.qd[1].abs());
    // A URDF arm's columns carry its joint names.
    let mut out = Vec::new();
    hinfgen::sim::write_csv(&run.samples, &[Some("shoulder"), Some("elbow")], &mut out).unwrap();
    let text = String::from_utf8(out).unwrap();
    assert!(text.starts_with("t [s],q_shoulder [rad],q_elbow [rad],qd_shoulder [rad/s]"), "{text:.80}");
    assert!(text.lines().next().unwrap().ends_with(",w_shoulder [N m],w_elbow [N m]"));
}

#[test]
fn plant_mismatch_changes_the_run() {
    let mut s = scenario(Integrator::Rk4 { h: 1e-4 });
    s.law = Law::ComputedTorque;
    s.initial_error = [0.0; 2];
    s.disturbances.clear();
    let exact = simulate::<Paper, 2>(&s).unwrap();
    s.plant.mass[1] *= 1.2; // a 20 % payload on link 2
    let heavy = simulate::<Paper, 2>(&s).unwrap();
    assert!(exact.metrics.max_e[1] < 1e-9, "exact model: {:e}", exact.metrics.max_e[1]);
    assert!(heavy.metrics.max_e[1] > 1e-3, "payload: {:e}", heavy.metrics.max_e[1]);
}

#[test]
fn torque_is_saturated_at_the_effort_limits() {
    // The paper arm sets no limits: nothing saturates.
    assert!(Paper::EFFORT.iter().all(|e| e.is_infinite()));
    let free = simulate::<Paper, 2>(&scenario(Integrator::Rk4 { h: 1e-4 })).unwrap();
    assert_eq!(free.metrics.saturated, [0.0; 2]);
    // Limits below the peak torques the run asks for: the applied torque stays within them,
    // some samples sit at the limit, and tracking suffers.
    let effort = [0.5 * free.metrics.peak_tau[0], 0.5 * free.metrics.peak_tau[1]];
    let limited = simulate::<Paper, 2>(&Scenario { effort, ..scenario(Integrator::Rk4 { h: 1e-4 }) }).unwrap();
    for s in &limited.samples {
        assert!(s.tau[0].abs() <= effort[0] && s.tau[1].abs() <= effort[1], "{:?} exceeds {effort:?}", s.tau);
    }
    let saturated = limited.metrics.saturated;
    assert!(saturated[0] > 0.0 && saturated.iter().all(|f| *f < 1.0), "{saturated:?}");
    assert!(limited.metrics.max_e[0] > free.metrics.max_e[0]);
}

#[test]
fn a_diverging_sampled_loop_blames_the_control_period() {
    // Computed torque with K_p = 100, K_v = 20 held over 0.25 s is unstable: the error grows
    // by a factor each period.
    let s = Scenario {
        law: Law::ComputedTorque,
        sample_period: Some(0.25),
        horizon: 30.0,
        ..scenario(Integrator::Rk4 { h: 1e-3 })
    };
    let err = simulate::<Paper, 2>(&s).unwrap_err().to_string();
    assert!(err.contains("the control period 0.25 s is too long for this loop"), "{err}");
    assert!(!err.contains("step h ="), "{err}");
}

/// Max |e| over the last tenth of a run held at the configuration that limits the control
/// period, sampled at `factor` × MAX_CONTROL_PERIOD, relative to the initial error; `None` if it
/// diverged.
fn sampled_growth<A: hinfgen::Arm<N>, const N: usize>(factor: f64) -> Option<f64> {
    let period = factor * A::MAX_CONTROL_PERIOD;
    let q = A::MAX_CONTROL_PERIOD_AT;
    let e0 = 1e-4;
    let s = Scenario {
        trajectory: Trajectory::Cubic { q0: q, qf: q, tf: 1.0 },
        law: Law::Hinf { r: A::R },
        design: ControllerDesign::compiled::<A>(),
        precision: hinfgen_sim::Precision::F64,
        friction: [Friction::None; N],
        disturbances: vec![],
        plant: A::NOMINAL,
        effort: A::EFFORT,
        initial_error: [e0; N],
        horizon: 400.0 * period,
        integrator: Integrator::Rk4 { h: period / 10.0 },
        sample_period: Some(period),
        bound: 1e3,
        limits: hinfgen::sim::Limits::of::<A>(),
        hard_stops: None,
    };
    let run = simulate::<A, N>(&s).ok()?;
    let tail = &run.samples[run.samples.len() * 9 / 10..];
    let worst = tail.iter().flat_map(|s| s.e.iter()).fold(0.0_f64, |a, b| a.max(b.abs()));
    Some(worst / e0)
}

/// The design's MAX_CONTROL_PERIOD is where the sampled loop turns unstable: stable at 0.9×,
/// unstable at 1.5×, for the paper arm and for a light arm whose H∞ loop is fast.
#[test]
fn max_control_period_separates_stable_from_unstable() {
    fn check<A: hinfgen::Arm<N>, const N: usize>() {
        let stable = sampled_growth::<A, N>(0.9);
        assert!(stable.is_some_and(|g| g < 1.0), "{}: at 0.9 T* the error grew by {stable:?}", A::NAME);
        let unstable = sampled_growth::<A, N>(1.5);
        assert!(unstable.is_none_or(|g| g > 10.0), "{}: at 1.5 T* the error grew by only {unstable:?}", A::NAME);
    }
    check::<Paper, 2>();
    check::<hinfgen::arm::Planar3link, 3>();
}

/// A disturbance that pushes the Panda's joint 4 past its upper limit (−0.0698 rad): without hard
/// stops the joint leaves its range and the metrics count the time outside; with them it stays
/// within a few hundredths of a radian of the limit.
#[test]
fn hard_stops_hold_a_joint_at_its_limit_and_the_metrics_count_the_time_outside() {
    use hinfgen::arm::Panda;
    use hinfgen::sim::{HardStops, Limits};
    let limits = Limits::<7>::of::<Panda>();
    let mut q0 = limits.inside();
    q0[3] = -0.2;
    let mut td = [0.0; 7];
    td[3] = -60.0; // w enters as M q̈ + … + w = τ: a negative w pushes q up
    let scenario = |hard_stops: Option<HardStops<7>>| Scenario {
        trajectory: Trajectory::Cubic { q0, qf: q0, tf: 0.1 },
        law: Law::ComputedTorque,
        design: ControllerDesign::compiled::<Panda>(),
        precision: hinfgen_sim::Precision::F64,
        friction: [Friction::None; 7],
        disturbances: vec![Signal::Constant { value: td }],
        plant: Panda::NOMINAL,
        effort: Panda::EFFORT,
        initial_error: [0.0; 7],
        horizon: 1.0,
        integrator: Integrator::Rk4 { h: 1e-4 },
        sample_period: None,
        bound: 1e3,
        limits,
        hard_stops,
    };
    let free = simulate::<Panda, 7>(&scenario(None)).unwrap();
    let top = |r: &hinfgen::sim::Run<7>| r.samples.iter().map(|s| s.q[3]).fold(f64::NEG_INFINITY, f64::max);
    assert!(top(&free) > 0.2, "{}", top(&free));
    assert!(free.metrics.outside_range[3] > 0.5, "{:?}", free.metrics.outside_range);
    assert!(free.metrics.outside_range.iter().enumerate().all(|(i, x)| i == 3 || *x == 0.0));
    let stopped = simulate::<Panda, 7>(&scenario(Some(HardStops::for_arm::<Panda>(&q0)))).unwrap();
    assert!(top(&stopped) < limits.upper[3] + 0.03, "{}", top(&stopped));
    assert!(stopped.metrics.outside_range[3] > 0.0);
}

#[test]
fn the_velocity_limit_counts_the_time_over_it() {
    let mut s = scenario(Integrator::Rk4 { h: 1e-4 });
    s.limits.velocity = [0.5, f64::INFINITY];
    let run = simulate::<Paper, 2>(&s).unwrap();
    assert!(
        run.metrics.over_velocity[0] > 0.0 && run.metrics.over_velocity[0] < 1.0,
        "{:?}",
        run.metrics.over_velocity
    );
    assert_eq!(run.metrics.over_velocity[1], 0.0);
}
