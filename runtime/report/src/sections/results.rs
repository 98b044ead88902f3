//! Every run on every joint: errors, attenuation, the auxiliary ratio, peak torques; and the
//! figures of the runs (trajectories, errors, torques).

use hinfgen_sim::analysis;

use crate::doc::{Table, joint_name, num};
use crate::figures;
use crate::notes::put;
use hinfgen_sim::Arm;

use crate::notes::Values;
use crate::part::{Block, Input, Part};

/// The results tables, their `<controller>.<case>.*` values, and the runs' figures.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let Input { study, runs, .. } = *input;
    // Results: every run, every joint.
    let mut head = vec!["controller".to_owned(), "case".to_owned()];
    let name = |j: usize| joint_name::<A, N>(j);
    head.extend((0..N).map(|j| format!("max\\|e{}\\|{} [rad]", j + 1, name(j))));
    head.extend((0..N).map(|j| format!("‖e{}‖{} L2 [rad·√s]", j + 1, name(j))));
    head.push("‖z‖/‖w‖".into());
    head.push("‖u‖/‖M(K_p e + K_v ė)‖".into());
    let mut results = Table { head, rows: Vec::new() };
    let mut head = vec!["controller".to_owned(), "case".to_owned()];
    head.extend((0..N).map(|j| format!("peak \\|τ{}\\|{} [N m]", j + 1, name(j))));
    head.extend((0..N).map(|j| format!("peak \\|u{}\\|{} [N m]", j + 1, name(j))));
    let mut torques = Table { head, rows: Vec::new() };
    for r in runs {
        let m = &r.run.metrics;
        let key = format!("{}.{}", r.controller.name, r.case.name);
        let last = r.run.samples.last().ok_or("a run without samples")?;
        let peak_u: [f64; N] = core::array::from_fn(|j| r.run.samples.iter().map(|s| s.u[j].abs()).fold(0.0, f64::max));
        for (j, peak) in peak_u.iter().enumerate() {
            put(values, format!("{key}.max_e{}", j + 1), m.max_e[j]);
            put(values, format!("{key}.l2_e{}", j + 1), m.l2_e[j]);
            put(values, format!("{key}.norm{}", j + 1), r.discrete_norm[j]);
            put(values, format!("{key}.e_end{}", j + 1), last.e[j].abs());
            put(values, format!("{key}.peak_tau{}", j + 1), m.peak_tau[j]);
            put(values, format!("{key}.peak_u{}", j + 1), *peak);
        }
        let ratio = (m.w_l2 > 0.0).then(|| m.attenuation());
        if let Some(x) = ratio {
            put(values, format!("{key}.ratio"), x);
        }
        let aux = if study.law::<A>(&r.controller).has_auxiliary() {
            analysis::auxiliary_ratio::<A, N>(
                study.controller_design::<A>(&r.controller).map_err(|e| e.to_string())?,
                &r.run.samples,
                &study.trajectory,
            )
        } else {
            None
        };
        if let Some(x) = aux {
            put(values, format!("{key}.aux_ratio"), x);
        }
        let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
        row.extend(m.max_e.iter().chain(&m.l2_e).map(|x| num(*x)));
        row.push(ratio.map_or("–".into(), num));
        row.push(aux.map_or("–".into(), num));
        results.rows.push(row);
        let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
        row.extend(m.peak_tau.iter().chain(&peak_u).map(|x| num(*x)));
        torques.rows.push(row);
    }
    let results_intro = "Every controller on every case, every joint. ‖z‖/‖w‖ is the run's measured attenuation \
        (z = [W x; √r u]); ‖u‖/‖M(K_p e + K_v ė)‖ compares the H∞ auxiliary input with the computed-torque feedback \
        over the run's samples."
        .to_owned();

    Ok(vec![Part {
        title: Some("Results".to_owned()),
        blocks: vec![Block::Text(results_intro), Block::Table(results), Block::Table(torques)],
        figures: figures::runs::<A, N>(study, runs),
    }])
}
