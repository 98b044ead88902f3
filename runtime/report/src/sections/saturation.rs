//! Torque limits: the share of samples at the effort limit, for arms with limits.

use crate::doc::{Table, joint_title, tuple};
use hinfgen_sim::Arm;

use crate::notes::Values;
use crate::part::{Block, Input, Part};

/// The saturation table; `None` for an arm without effort limits.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, _values: &mut Values) -> Result<Vec<Part>, String> {
    let Input { study, runs, .. } = *input;
    let effort = study.effort::<A>();
    let saturation = effort.iter().any(|e| e.is_finite()).then(|| {
        let mut head = vec!["controller".to_owned(), "case".to_owned()];
        head.extend((0..N).map(|j| joint_title::<A, N>(j)));
        let rows = runs
            .iter()
            .map(|r| {
                let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
                row.extend(r.run.metrics.saturated.iter().map(|f| format!("{:.1} %", 100.0 * f)));
                row
            })
            .collect();
        Table { head, rows }
    });
    let saturation_intro = format!(
        "The commanded torque is saturated at the {} effort limits {} N·m. Share of the samples at the limit, per joint:",
        if study.effort.is_some() { "study file's" } else { "arm file's" },
        tuple(&effort)
    );
    Ok(saturation
        .map(|table| Part {
            title: Some("Torque limits".to_owned()),
            blocks: vec![Block::Text(saturation_intro), Block::Table(table)],
            figures: Vec::new(),
        })
        .into_iter()
        .collect())
}
