//! The figures of the runs, drawn from their samples; each section asks for its own.

use hinfgen_sim::{Arm, Sample};
use hinfgen_study::{FrictionModel, RunResult, Study};

use crate::doc::{Figure, Panel, Series, joint_name, joint_title};

/// At most about 2000 points of a run.
fn trace<const N: usize>(samples: &[Sample<N>], f: impl Fn(&Sample<N>) -> (f64, f64)) -> Vec<(f64, f64)> {
    let every = (samples.len() / 2000).max(1);
    samples.iter().step_by(every).map(f).collect()
}

/// The figures of the runs: per joint the trajectory; per controller and joint e and ė with every
/// case overlaid; per controller τ and u of every joint and case (u for a law that has one).
pub fn runs<A: Arm<N>, const N: usize>(study: &Study<N>, runs: &[RunResult<N>]) -> Vec<Figure> {
    let mut figs = Vec::new();
    // The trajectory under the first case with a disturbance, where the controllers differ.
    let shown = study
        .file
        .cases
        .iter()
        .filter(|c| runs.iter().any(|r| r.case.name == c.name))
        .find(|c| c.disturbed() || c.friction != FrictionModel::None)
        .unwrap_or(&runs[0].case);
    let shown_runs: Vec<&RunResult<N>> = runs.iter().filter(|r| r.case.name == shown.name).collect();
    for j in 0..N {
        let reference = Series::line("q_ref", trace(&shown_runs[0].run.samples, |s| (s.t, s.q_ref[j])));
        let series = shown_runs
            .iter()
            .map(|r| Series::line(r.controller.label.clone(), trace(&r.run.samples, |s| (s.t, s.q[j]))))
            .collect();
        let error = shown_runs
            .iter()
            .map(|r| Series::line(r.controller.label.clone(), trace(&r.run.samples, |s| (s.t, s.e[j]))))
            .collect();
        figs.push(Figure {
            stem: format!("fig{}_trajectory_q{}", j + 1, j + 1),
            title: format!("Fig. {}: trajectory of {}, {}", j + 1, joint_title::<A, N>(j), shown.label),
            columns: 1,
            panels: vec![
                Panel {
                    title: format!("q{} (solid, per controller) and q_ref (dashed)", j + 1),
                    x: "t [s]".into(),
                    y: format!("q{} [rad]", j + 1),
                    series,
                    references: vec![reference],
                },
                Panel {
                    title: format!("e{} = q_ref − q", j + 1),
                    x: "t [s]".into(),
                    y: format!("e{} [rad]", j + 1),
                    series: error,
                    references: Vec::new(),
                },
            ],
        });
    }
    let mut number = N + 1;
    for c in &study.file.controllers {
        let mine: Vec<&RunResult<N>> = runs.iter().filter(|r| r.controller.name == c.name).collect();
        for (what, short, unit) in [("tracking error", "e", "rad"), ("velocity error", "ed", "rad/s")] {
            for j in 0..N {
                let series = mine
                    .iter()
                    .map(|r| {
                        Series::line(
                            r.case.label.clone(),
                            trace(&r.run.samples, |s| (s.t, if short == "e" { s.e[j] } else { s.ed[j] })),
                        )
                    })
                    .collect();
                figs.push(Figure {
                    stem: format!("fig{number}_{}_{short}_joint{}", c.name, j + 1),
                    title: format!("Fig. {number}: {what} of {}, {}", joint_title::<A, N>(j), c.label),
                    columns: 1,
                    panels: vec![Panel {
                        title: format!("{short}{}", j + 1),
                        x: "t [s]".into(),
                        y: format!("{short}{} [{unit}]", j + 1),
                        series,
                        references: Vec::new(),
                    }],
                });
                number += 1;
            }
        }
    }
    for c in &study.file.controllers {
        let mine: Vec<&RunResult<N>> = runs.iter().filter(|r| r.controller.name == c.name).collect();
        let hinf = study.law::<A>(c).has_auxiliary();
        let mut panels = Vec::new();
        for j in 0..N {
            let per_case = |get: &dyn Fn(&Sample<N>) -> f64| -> Vec<Series> {
                mine.iter()
                    .map(|r| Series::line(r.case.label.clone(), trace(&r.run.samples, |s| (s.t, get(s)))))
                    .collect()
            };
            panels.push(Panel {
                title: format!("τ{}{} (applied torque)", j + 1, joint_name::<A, N>(j)),
                x: "t [s]".into(),
                y: format!("τ{} [N m]", j + 1),
                series: per_case(&|s| s.tau[j]),
                references: Vec::new(),
            });
            if hinf {
                panels.push(Panel {
                    title: format!("u{}{} (auxiliary input)", j + 1, joint_name::<A, N>(j)),
                    x: "t [s]".into(),
                    y: format!("u{} [N m]", j + 1),
                    series: per_case(&|s| s.u[j]),
                    references: Vec::new(),
                });
            }
        }
        figs.push(Figure {
            stem: format!("torque_{}", c.name),
            title: if hinf {
                format!("Joint torques τ and auxiliary inputs u, {}, every case", c.label)
            } else {
                format!("Joint torques τ, {}, every case (u = 0)", c.label)
            },
            columns: if hinf { 2 } else { 1 },
            panels,
        });
    }
    figs
}

/// Per friction case the friction torque against time and against velocity, every controller.
pub fn friction<A: Arm<N>, const N: usize>(study: &Study<N>, runs: &[RunResult<N>]) -> Vec<Figure> {
    let mut figs = Vec::new();
    for case in study.file.cases.iter().filter(|c| c.friction != FrictionModel::None) {
        let mine: Vec<&RunResult<N>> = runs.iter().filter(|r| r.case.name == case.name).collect();
        let mut panels = Vec::new();
        for j in 0..N {
            let per_controller = |get: &dyn Fn(&Sample<N>) -> (f64, f64)| -> Vec<Series> {
                mine.iter().map(|r| Series::line(r.controller.label.clone(), trace(&r.run.samples, get))).collect()
            };
            panels.push(Panel {
                title: format!("friction torque of {} against time", joint_title::<A, N>(j)),
                x: "t [s]".into(),
                y: format!("F{} [N m]", j + 1),
                series: per_controller(&|s| (s.t, s.friction[j])),
                references: Vec::new(),
            });
            panels.push(Panel {
                title: format!("friction torque of {} against velocity", joint_title::<A, N>(j)),
                x: format!("qd{} [rad/s]", j + 1),
                y: format!("F{} [N m]", j + 1),
                series: per_controller(&|s| (s.qd[j], s.friction[j])),
                references: Vec::new(),
            });
        }
        figs.push(Figure {
            stem: format!("friction_{}", case.name),
            title: format!("Friction torque, {} ({} model), every controller", case.label, case.friction.name()),
            columns: 2,
            panels,
        });
    }
    figs
}
