//! The paper's Table 1 beside ours, for studies with `paper_table` rows.

use crate::doc::{Table, num};
use hinfgen_sim::Arm;

use crate::notes::Values;
use crate::part::{Block, Input, Part};

/// Ours beside the paper's rows, every joint; `None` without `paper_table` rows.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, _values: &mut Values) -> Result<Vec<Part>, String> {
    let Input { study, runs, .. } = *input;
    let f = &study.file;
    let paper = (!f.paper_table.is_empty()).then(|| {
        let mut head = vec!["controller".to_owned(), "case".to_owned(), "paper row".to_owned()];
        for j in 1..=N {
            head.push(format!("max\\|e{j}\\| ours"));
            head.push("paper".into());
        }
        for j in 1..=N {
            head.push(format!("‖e{j}‖ discrete ours"));
            head.push("paper".into());
        }
        let mut table = Table { head, rows: Vec::new() };
        for r in runs {
            let p = f.paper_table.iter().find(|p| p.controller == r.controller.name && p.case == r.case.name);
            let mut row =
                vec![r.controller.label.clone(), r.case.label.clone(), p.map_or("–".to_owned(), |p| p.row.clone())];
            for j in 0..N {
                row.push(num(r.run.metrics.max_e[j]));
                row.push(p.map_or("–".to_owned(), |p| format!("{}", p.max_e[j])));
            }
            for j in 0..N {
                row.push(num(r.discrete_norm[j]));
                row.push(p.map_or("–".to_owned(), |p| format!("{}", p.norm[j])));
            }
            table.rows.push(row);
        }
        table
    });
    let paper_intro = format!(
        "The study file's `paper_table` rows beside the runs they name; ours: the discrete norm samples every {} s.",
        f.norm_sampling
    );
    Ok(paper
        .map(|table| Part {
            title: Some("Table 1 beside the paper's".to_owned()),
            blocks: vec![Block::Text(paper_intro), Block::Table(table)],
            figures: Vec::new(),
        })
        .into_iter()
        .collect())
}
