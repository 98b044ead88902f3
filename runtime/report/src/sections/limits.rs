//! Joint limits: per run and joint the share of the samples outside the position range and over
//! the velocity limit, for arms with limits.

use crate::doc::{Table, tuple};
use hinfgen_sim::{Arm, Limits};

use crate::notes::{Values, put};
use crate::part::{Block, Input, Part};

/// The joint-limits table; `None` for an arm without position or velocity limits.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let limits = Limits::<N>::of::<A>();
    if !limits.any_position() && !limits.velocity.iter().any(|v| v.is_finite()) {
        return Ok(Vec::new());
    }
    let mut head = vec!["controller".to_owned(), "case".to_owned()];
    head.extend((1..=N).map(|j| format!("joint {j}: range / velocity")));
    let mut rows = Vec::new();
    for r in input.runs {
        let m = &r.run.metrics;
        let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
        for j in 0..N {
            row.push(format!("{:.1} % / {:.1} %", 100.0 * m.outside_range[j], 100.0 * m.over_velocity[j]));
            let key = format!("{}.{}", r.controller.name, r.case.name);
            put(values, format!("{key}.outside_range{}", j + 1), 100.0 * m.outside_range[j]);
            put(values, format!("{key}.over_velocity{}", j + 1), 100.0 * m.over_velocity[j]);
        }
        rows.push(row);
    }
    let stops = if input.study.file.hard_stops {
        "The plant models the position limits as hard stops (stiff spring–dampers, `hard_stops = true`)."
    } else {
        "The plant moves freely past the position limits (`hard_stops = true` models them as hard stops)."
    };
    let intro = format!(
        "The arm's position ranges are [{}, {}] and its velocity limits {} (rad, rad/s; m, m/s for a prismatic \
         joint). {stops} Share of the samples outside the range, and over the velocity limit, per joint:",
        tuple(&limits.lower),
        tuple(&limits.upper),
        tuple(&limits.velocity)
    );
    Ok(vec![Part {
        title: Some("Joint limits".to_owned()),
        blocks: vec![Block::Text(intro), Block::Table(Table { head, rows })],
        figures: Vec::new(),
    }])
}
