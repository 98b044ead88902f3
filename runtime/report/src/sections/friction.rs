//! Friction: the parameters per joint and the peak friction torque of every friction run; the
//! friction figures.

use crate::doc::{Table, joint_name, num};
use crate::figures;
use crate::notes::put;
use hinfgen_sim::Arm;
use hinfgen_study::{FrictionModel, RunResult};

use crate::notes::Values;
use crate::part::{Block, Input, Part};

/// The friction tables (studies with a friction case) and the `friction.*`, `stroke*` values.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let Input { study, runs, joints: fr, .. } = *input;
    let stroke: [f64; N] = core::array::from_fn(|j| {
        let (a, b) = runs[0]
            .run
            .samples
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| (a.min(s.q_ref[j]), b.max(s.q_ref[j])));
        b - a
    });
    let mut head = vec!["joint".to_owned()];
    head.extend(["F_c [N m]", "σ₀ [N m/rad]", "F_c/σ₀ [rad]", "stroke of q_ref [rad]"].map(str::to_owned));
    let mut friction_parameters = Table { head, rows: Vec::new() };
    for (j, length) in stroke.iter().enumerate() {
        friction_parameters.rows.push(vec![
            format!("{}{}", j + 1, joint_name::<A, N>(j)),
            num(fr[j].fc),
            num(fr[j].sigma0),
            num(fr[j].fc / fr[j].sigma0),
            num(*length),
        ]);
        put(values, format!("friction.fc{}", j + 1), fr[j].fc);
        put(values, format!("friction.sigma0{}", j + 1), fr[j].sigma0);
        put(values, format!("friction.fc_over_sigma0{}", j + 1), fr[j].fc / fr[j].sigma0);
        put(values, format!("stroke{}", j + 1), *length);
    }
    let friction_runs: Vec<&RunResult<N>> = runs.iter().filter(|r| r.case.friction != FrictionModel::None).collect();
    let friction = (!friction_runs.is_empty()).then(|| {
        let mut head = vec!["controller".to_owned(), "case".to_owned()];
        let name = |j: usize| joint_name::<A, N>(j);
        head.extend((0..N).map(|j| format!("peak \\|F{}\\|{} [N m]", j + 1, name(j))));
        head.extend((0..N).map(|j| format!("peak \\|F{k} − σ₁ qd{k}\\|{} / F_c", name(j), k = j + 1)));
        let mut table = Table { head, rows: Vec::new() };
        for r in &friction_runs {
            let peak: [f64; N] =
                core::array::from_fn(|j| r.run.samples.iter().map(|s| s.friction[j].abs()).fold(0.0, f64::max));
            // Without the viscous term: Coulomb's F_c sgn(q̇), Dahl's F_d, LuGre's σ₀ z + σ₂ ż.
            let dry: [f64; N] = core::array::from_fn(|j| {
                r.run.samples.iter().map(|s| (s.friction[j] - fr[j].sigma1 * s.qd[j]).abs()).fold(0.0, f64::max)
            });
            for j in 0..N {
                let key = format!("{}.{}", r.controller.name, r.case.name);
                put(values, format!("{key}.peak_friction{}", j + 1), peak[j]);
                put(values, format!("{key}.peak_dry_friction{}", j + 1), dry[j]);
            }
            let mut row = vec![r.controller.label.clone(), r.case.label.clone()];
            row.extend(peak.iter().map(|x| num(*x)));
            row.extend(dry.iter().zip(&fr).map(|(p, joint)| num(p / joint.fc)));
            table.rows.push(row);
        }
        table
    });
    let friction_intro = "The friction parameters per joint, and the largest friction torque each run reached: in \
        total, and without the viscous term σ₁ q̇ against F_c (Coulomb's F_c sgn(q̇), Dahl's F_d, LuGre's σ₀ z + σ₂ ż). \
        Dahl's and LuGre's bristle states approach F_c only after a displacement of a few F_c/σ₀, so a stroke shorter \
        than that leaves them well below F_c; Coulomb's reaches F_c as soon as the joint moves."
        .to_owned();

    Ok(friction
        .map(|table| Part {
            title: Some("Friction".to_owned()),
            blocks: vec![Block::Text(friction_intro), Block::Table(friction_parameters), Block::Table(table)],
            figures: figures::friction::<A, N>(study, runs),
        })
        .into_iter()
        .collect())
}
