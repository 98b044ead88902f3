//! The worst plant in the uncertainty box, for a study whose `[uncertainty] worst_case` search
//! ran: per controller and case the sweep's maximum, the worst plant found, its factors, its
//! metric and the simulations it took, and a convergence figure (the best metric against the
//! simulations run, with the sweep's maximum as a line).

use hinfgen_sim::Arm;
use hinfgen_study::sweep::Outcome;
use hinfgen_study::worst::WorstCase;

use crate::doc::{Figure, Panel, Section, Series, Table, num};
use crate::notes::Values;
use crate::part::{Input, Part};

/// The worst-case section; `None` when no search ran.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let (Some(sweep), false) = (input.sweep, input.worst.is_empty()) else { return Ok(Vec::new()) };
    let budget = sweep.file.worst_case.as_ref().map_or(0.0, |w| w.budget);
    Ok(vec![Part::of_section(report_section(input.worst, sweep.file.samples, budget), values)])
}

/// A metric in the report's number format; a failed run is "failed".
fn value(x: f64) -> String {
    if x.is_finite() { num(x) } else { "failed".to_owned() }
}

/// The section of the searches `worst` with `budget` simulations each, after a sweep of
/// `samples` plants.
fn report_section<const N: usize>(worst: &[WorstCase<N>], samples: usize, budget: f64) -> Section {
    use std::fmt::Write as _;
    let metric = worst[0].metric;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "After the sweep, a particle swarm searched the same box of factors for the plant that maximises \
        `{}` ({}), with a budget of {budget} simulations per controller and case. Its first swarm is the sweep's worst samples, so it starts at the sweep's maximum without a \
        simulation; every position is kept inside the box (a particle that leaves it is put back on its surface), \
        and each generation runs as many simulations as the swarm has particles. \"Found after\" counts the \
        simulations run when the search first reached its best; 0 means the sweep's sample stayed the worst.\n",
        metric.name(),
        metric.describe()
    );
    let mut table = Table {
        head: vec![
            "controller".into(),
            "case".into(),
            format!("Monte Carlo max ({samples} samples)"),
            "sample".into(),
            "worst found".into(),
            "worst / Monte Carlo".into(),
            "found after [simulations]".into(),
            "simulations run".into(),
            "factors of the worst plant".into(),
        ],
        rows: vec![],
    };
    let mut values = Vec::new();
    let mut panels = Vec::new();
    for w in worst {
        let factors: Vec<String> = w.factors.iter().map(|(n, x)| format!("{n} × {x:.4}")).collect();
        let found = match (&w.skipped, &w.outcome) {
            (Some(why), _) => format!("– ({why})"),
            (None, Outcome::Failed(why)) => format!("failed: {why}"),
            (None, Outcome::Finished { .. }) => value(w.found),
        };
        let relative = if w.found.is_finite() && w.monte_carlo.is_finite() && w.skipped.is_none() {
            format!("{:.4}", w.found / w.monte_carlo)
        } else {
            "–".to_owned()
        };
        table.rows.push(vec![
            w.controller.label.clone(),
            w.case.label.clone(),
            value(w.monte_carlo),
            format!("#{}", w.monte_carlo_sample),
            found,
            relative,
            w.found_at.to_string(),
            w.simulations.to_string(),
            factors.join(", "),
        ]);
        let key = format!("worst.{}.{}", w.controller.name, w.case.name);
        values.push((format!("{key}.monte_carlo"), w.monte_carlo));
        values.push((format!("{key}.found"), w.found));
        values.push((format!("{key}.found_at"), w.found_at as f64));
        values.push((format!("{key}.simulations"), w.simulations as f64));
        let curve: Vec<(f64, f64)> =
            w.convergence.iter().filter(|(_, v)| v.is_finite()).map(|(n, v)| (*n as f64, *v)).collect();
        let end = curve.last().map_or(1.0, |c| c.0.max(1.0));
        panels.push(Panel {
            title: format!("{}, {}", w.controller.label, w.case.label),
            x: "simulations".to_owned(),
            y: metric.axis().to_owned(),
            series: vec![Series::line("best found by the search", curve)],
            references: if w.monte_carlo.is_finite() {
                vec![Series::line(
                    format!("Monte Carlo maximum of {samples} samples"),
                    vec![(0.0, w.monte_carlo), (end, w.monte_carlo)],
                )]
            } else {
                vec![]
            },
        });
    }
    Section {
        values,
        title: "Robustness: the worst plant in the box".to_owned(),
        markdown: s,
        tables: vec![table],
        figures: vec![Figure {
            stem: "worst_case".to_owned(),
            title: format!(
                "The worst-case search: the best {} found against the simulations run (at most {budget} per run)",
                metric.name()
            ),
            columns: worst.len().min(2),
            panels,
        }],
    }
}
