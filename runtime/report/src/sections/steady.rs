//! The steady state under T_d at the end of the reference, the closed-loop poles there, and the
//! scale of M(q).

use hinfgen_sim::{Complex, analysis};

use crate::doc::{Table, joint_name, num, tuple};
use crate::notes::put;
use hinfgen_sim::Arm;
use hinfgen_study::FrictionModel;

use crate::notes::Values;
use crate::part::{Block, Input, Part};

/// Per controller: the steady error, the horizon's error, the poles; the range of M(q)'s eigenvalues.
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let Input { study, runs, plant, .. } = *input;
    let f = &study.file;
    let q_f = study.trajectory.at(study.trajectory.end_time()).q;
    let td_case = f.cases.iter().find(|c| c.td && c.disturbance.is_empty() && c.friction == FrictionModel::None);
    let mut head = vec!["controller".to_owned()];
    let name = |j: usize| joint_name::<A, N>(j);
    head.extend((0..N).map(|j| format!("e{}{} steady [rad]", j + 1, name(j))));
    if let Some(c) = td_case {
        head.extend((0..N).map(|j| format!("\\|e{}\\|{} at {} s, {} [rad]", j + 1, name(j), f.horizon, c.label)));
    }
    head.extend(["slowest pole [1/s]", "its time constant [s]", "fastest pole [1/s]"].map(str::to_owned));
    let mut steady = Table { head, rows: Vec::new() };
    for c in &f.controllers {
        let law = study.law::<A>(c);
        if let Some(r) = law.control_weight() {
            put(values, format!("{}.r", c.name), r);
        }
        let mut row = vec![c.label.clone()];
        match analysis::steady_state::<A, N>(
            law,
            study.controller_design::<A>(c).map_err(|e| e.to_string())?,
            &plant,
            &q_f,
            &study.td,
        ) {
            Ok(ss) => {
                row.extend(ss.e.iter().map(|x| num(*x)));
                if let Some(case) = td_case {
                    let run = runs.iter().find(|r| r.controller.name == c.name && r.case.name == case.name);
                    let end = run.and_then(|r| r.run.samples.last());
                    row.extend((0..N).map(|j| end.map_or("–".into(), |s| num(s.e[j].abs()))));
                }
                let (slow, fast) = (ss.slowest(), ss.fastest());
                // A double pole (computed torque's critically damped pair) splits under the
                // Jacobian's round-off into a pair with an imaginary part of order sqrt(1e-10):
                // only an imaginary part above 0.1 % of the modulus is shown.
                let pole = |p: Complex<f64>| {
                    if p.im.abs() > 1e-3 * p.norm() {
                        format!("{} ± {}i", num(p.re), num(p.im.abs()))
                    } else {
                        num(p.re)
                    }
                };
                row.push(pole(slow));
                row.push(if slow.re < 0.0 { num(-1.0 / slow.re) } else { "unstable".into() });
                row.push(pole(fast));
                for j in 0..N {
                    put(values, format!("{}.steady_e{}", c.name, j + 1), ss.e[j]);
                }
                put(values, format!("{}.slowest_pole", c.name), slow.re);
                put(values, format!("{}.slowest_time", c.name), -1.0 / slow.re);
                put(values, format!("{}.fastest_pole", c.name), fast.re);
            }
            Err(m) => {
                for key in (1..=N)
                    .map(|j| format!("steady_e{j}"))
                    .chain(["slowest_pole", "slowest_time", "fastest_pole"].map(str::to_owned))
                {
                    values.insert(format!("{}.{key}", c.name), None);
                }
                row.push(m);
                row.extend(core::iter::repeat_n("–".to_owned(), steady.head.len() - 2));
            }
        }
        steady.rows.push(row);
    }
    let steady_intro = format!(
        "At the end of the reference, q_f = {} rad held at rest, each law's equilibrium error under the constant \
         T_d = {} N m on the simulated plant, friction-free (Newton's method on the torque balance \
         τ(q_f − e) = G(q_f − e) + T_d, from the generated functions), beside the error the T_d run reached at the \
         horizon, and the eigenvalues of the closed-loop error dynamics linearised at that equilibrium. A slowest \
         pole whose time constant is comparable to the horizon means the run ended before the error settled.",
        tuple(&q_f),
        tuple(&study.td)
    );
    let qs = runs[0].run.samples.iter().map(|s| s.q_ref);
    let (lo, hi) = analysis::mass_eigen_range::<A, N>(qs);
    put(values, "mass.eig_min".into(), lo);
    put(values, "mass.eig_max".into(), hi);
    let mass_scale = format!(
        "The controller's mass matrix M(q) along the reference has eigenvalues from {} to {} (kg·m² for revolute \
         joints): the auxiliary input u = (1/r) M(q)⁻¹ (P₂₁ e + P₂₂ ė) scales with their inverse.",
        num(lo),
        num(hi)
    );
    Ok(vec![Part {
        title: Some("Steady state and closed-loop poles".to_owned()),
        blocks: vec![Block::Text(steady_intro), Block::Table(steady), Block::Text(mass_scale)],
        figures: Vec::new(),
    }])
}
