//! The Monte Carlo robustness section, for a study whose `[uncertainty]` sweep ran: its setup,
//! per controller and case the failed and saturated shares and the worst sample, percentile
//! tables of max |e| and ‖e‖ L2 per joint, and the distributions of max |e| and ‖e‖ L2.

use hinfgen_sim::Arm;
use hinfgen_study::Study;
use hinfgen_study::sweep::{DistributionKind, Outcome, PERCENTILES, Sweep, SweepRuns};

use crate::doc::{Figure, Panel, Section, Series, Table, joint_name, joint_title, num};
use crate::notes::Values;
use crate::part::{Input, Part};

/// The robustness section; `None` when no sweep ran.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    Ok(input.sweep.into_iter().map(|sw| Part::of_section(report_section::<A, N>(sw, input.study), values)).collect())
}

/// A percentile in the report's number format; "–" where no run finished.
fn sci(x: f64) -> String {
    if x.is_nan() { "–".to_owned() } else { num(x) }
}

fn percent(x: f64) -> String {
    format!("{:.1} %", 100.0 * x)
}

/// The report's robustness section: the sweep's setup, per controller and case the shares of
/// failed and saturated runs and the worst sample, percentile tables of max |e| and ‖e‖ L2 per
/// joint, and a figure of the empirical distribution of max |e|, one panel per joint.
pub fn report_section<A: Arm<N>, const N: usize>(sweep: &Sweep<N>, study: &Study<N>) -> Section {
    use std::fmt::Write as _;
    let f = &sweep.file;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "The certificate γ* holds for the controller's own model, without torque saturation. This sweep measures \
        beyond it: {} samples (seed {}) of a plant around the study's ({}), each factor drawn independently per link \
        or joint:\n",
        f.samples,
        f.seed,
        study.plant_text()
    );
    let _ = writeln!(s, "| parameter | links / joints | factor |");
    let _ = writeln!(s, "|---|---|---|");
    for p in &f.parameters {
        let links = if p.name.starts_with("payload.") {
            "–".to_owned()
        } else if p.links.is_empty() {
            "all".to_owned()
        } else {
            p.links.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
        };
        let range = match p.distribution {
            DistributionKind::Uniform => format!("uniform in [{}, {}]", 1.0 - p.spread, 1.0 + p.spread),
            DistributionKind::Normal => format!(
                "normal, mean 1, σ = {}, truncated to [{}, {}]",
                p.spread,
                1.0 - 3.0 * p.spread,
                1.0 + 3.0 * p.spread
            ),
        };
        let _ = writeln!(s, "| {} | {links} | {range} |", p.name);
    }
    let _ = writeln!(
        s,
        "\nPercentiles are nearest-rank over the runs that reached the horizon. A failed run diverged (or drew an \
        unphysical plant); a saturated run hit an effort limit at least once. The worst sample is the first failed \
        one, else the one with the largest max |e| over the joints.\n"
    );
    let heads: Vec<String> =
        PERCENTILES.iter().map(|p| if *p == 100.0 { "max".to_owned() } else { format!("p{p}") }).collect();
    let head = |what: &str| {
        let mut h = vec!["controller".to_owned(), "case".to_owned(), "joint".to_owned()];
        h.extend(heads.iter().map(|p| format!("{what} {p}")));
        h
    };
    let mut max_table = Table { head: head("max\\|e\\| [rad]"), rows: vec![] };
    let mut l2_table = Table { head: head("‖e‖ L2 [rad·√s]"), rows: vec![] };
    let mut values = Vec::new();
    for r in &sweep.runs {
        let sum = r.summary();
        let key = format!("sweep.{}.{}", r.controller.name, r.case.name);
        let worst = &sweep.draws[sum.worst];
        let factors: Vec<String> = worst.factors.iter().map(|(n, x)| format!("{n} × {x:.4}")).collect();
        let how = match (&sum.worst_failure, &r.outcomes[sum.worst]) {
            (None, Outcome::Finished { max_e, .. }) => {
                format!("max |e| = [{}] rad", max_e.iter().map(|x| sci(*x)).collect::<Vec<_>>().join(", "))
            }
            (Some(m), _) | (None, Outcome::Failed(m)) => format!("failed: {m}"),
        };
        let _ = writeln!(
            s,
            "- **{}, {}**: failed {}, saturated {}; worst sample #{} ({how}): {}.",
            r.controller.label,
            r.case.label,
            percent(sum.failed),
            percent(sum.saturated),
            sum.worst,
            factors.join(", ")
        );
        for j in 0..N {
            let row = |v: &[f64]| {
                let mut cells = vec![
                    r.controller.label.clone(),
                    r.case.label.clone(),
                    format!("{}{}", j + 1, joint_name::<A, N>(j)),
                ];
                cells.extend(v.iter().map(|x| sci(*x)));
                cells
            };
            max_table.rows.push(row(&sum.max_e[j]));
            l2_table.rows.push(row(&sum.l2_e[j]));
            for (k, p) in heads.iter().enumerate() {
                values.push((format!("{key}.max_e{}.{p}", j + 1), sum.max_e[j][k]));
                values.push((format!("{key}.l2_e{}.{p}", j + 1), sum.l2_e[j][k]));
            }
        }
        values.push((format!("{key}.failed_pct"), 100.0 * sum.failed));
        values.push((format!("{key}.saturated_pct"), 100.0 * sum.saturated));
    }
    let panels_of = |what: &str, unit: &str, l2: bool| -> Vec<Panel> {
        (0..N)
            .map(|j| Panel {
                title: joint_title::<A, N>(j),
                x: format!("{what} [{unit}]"),
                y: "share of samples ≤ x".to_owned(),
                series: sweep
                    .runs
                    .iter()
                    .map(|r| Series::line(format!("{}, {}", r.controller.label, r.case.label), cdf(r, j, l2)))
                    .collect(),
                references: vec![],
            })
            .collect()
    };
    let panels = panels_of("max |e|", "rad", false);
    let l2_panels = panels_of("‖e‖ L2", "rad·√s", true);
    Section {
        values,
        title: "Robustness: Monte Carlo over an uncertain plant".to_owned(),
        markdown: s,
        tables: vec![max_table, l2_table],
        figures: vec![
            Figure {
                stem: "robustness_max_e".to_owned(),
                title: format!("Empirical distribution of max |e| per joint over {} plants", f.samples),
                columns: N.min(2),
                panels,
            },
            Figure {
                stem: "robustness_l2_e".to_owned(),
                title: format!("Empirical distribution of ‖e‖ L2 per joint over {} plants", f.samples),
                columns: N.min(2),
                panels: l2_panels,
            },
        ],
    }
}

/// The empirical distribution of joint `j`'s max |e| (or, with `l2`, its ‖e‖ L2) over the runs
/// that finished, as a share of all samples (a curve that ends below 1 leaves out the failed
/// runs); at most ~500 points.
fn cdf<const N: usize>(r: &SweepRuns<N>, j: usize, l2: bool) -> Vec<(f64, f64)> {
    let mut v: Vec<f64> = r
        .outcomes
        .iter()
        .filter_map(|o| match o {
            Outcome::Finished { max_e, l2_e, .. } => Some(if l2 { l2_e[j] } else { max_e[j] }),
            Outcome::Failed(_) => None,
        })
        .collect();
    v.sort_by(f64::total_cmp);
    let n = r.outcomes.len().max(1) as f64;
    let every = (v.len() / 500).max(1);
    let mut points: Vec<(f64, f64)> =
        v.iter().enumerate().step_by(every).map(|(i, x)| (*x, (i + 1) as f64 / n)).collect();
    if let Some(last) = v.last() {
        points.push((*last, v.len() as f64 / n));
    }
    points
}
