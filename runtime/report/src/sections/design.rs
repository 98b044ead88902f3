//! The design the study ran: the gains, the weights, P, the certificate and the control period,
//! and the IR, model and URDF hashes that identify it, so that a report names the design that
//! produced it.

use hinfgen_sim::{Arm, DesignSource};

use crate::doc::num;
use crate::notes::{Values, put};
use crate::part::{Block, Input, Part};

/// A matrix as rows of numbers in one markdown code span per row.
fn matrix(rows: &[Vec<f64>]) -> String {
    rows.iter()
        .map(|r| format!("`[{}]`", r.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")))
        .collect::<Vec<_>>()
        .join("<br>")
}

fn square<const N: usize>(m: &[[f64; N]; N]) -> Vec<Vec<f64>> {
    m.iter().map(|r| r.to_vec()).collect()
}

/// The design section; the `design.*` values (r, β*, γ*, γ_ctc*, the longest stable period).
pub fn section<A: Arm<N>, const N: usize>(input: &Input<'_, A, N>, values: &mut Values) -> Result<Vec<Part>, String> {
    let d = input.study.design::<A>();
    let g = &d.gains;
    put(values, "design.r".into(), g.r);
    put(values, "design.beta_star".into(), d.beta_star);
    put(values, "design.gamma_star".into(), d.gamma_star_at(g.r));
    put(values, "design.gamma_ctc_star".into(), d.gamma_ctc_star());
    put(values, "design.max_control_period".into(), d.max_control_period);
    let origin = match &d.source {
        DesignSource::Compiled => format!("the generated crate (`{}::DESIGN`)", A::NAME),
        DesignSource::Redesigned { beta_method, .. } => format!("a redesign in the study (β* from the {beta_method})"),
        DesignSource::Ir { path, input_hash, model_hash, urdf_sha256 } => format!(
            "`{path}`: input hash `{}`, model hash `{}`{}",
            &input_hash[..16.min(input_hash.len())],
            &model_hash[..16.min(model_hash.len())],
            urdf_sha256.as_ref().map(|h| format!(", URDF SHA-256 `{}`", &h[..16.min(h.len())])).unwrap_or_default()
        ),
    };
    let period = match input.study.file.control_period {
        Some(p) => {
            format!("{} s (the study's); the design is stable sampled up to {} s", num(p), num(d.max_control_period))
        }
        None => format!("continuous (the design is stable sampled up to {} s)", num(d.max_control_period)),
    };
    let mut rows = vec![
        vec!["K_p [1/s²]".to_owned(), matrix(&square(&g.kp))],
        vec!["K_v [1/s]".to_owned(), matrix(&square(&g.kv))],
    ];
    if let Some(q) = &d.q {
        rows.push(vec!["Q".to_owned(), matrix(q)]);
    }
    rows.push(vec!["W".to_owned(), matrix(&d.w)]);
    rows.push(vec!["r (designed)".to_owned(), num(g.r)]);
    match &d.p {
        Some(p) => rows.push(vec!["P".to_owned(), matrix(p)]),
        None => {
            rows.push(vec!["P₂₁".to_owned(), matrix(&square(&g.p21))]);
            rows.push(vec!["P₂₂".to_owned(), matrix(&square(&g.p22))]);
        }
    }
    rows.push(vec!["β*".to_owned(), num(d.beta_star)]);
    rows.push(vec!["γ* at the designed r [rad, rad/s per N·m]".to_owned(), num(d.gamma_star_at(g.r))]);
    rows.push(vec!["γ_ctc* = √β*".to_owned(), num(d.gamma_ctc_star())]);
    rows.push(vec!["control period".to_owned(), period]);
    let table = crate::doc::Table { head: vec!["quantity".to_owned(), "value".to_owned()], rows };
    let text = format!(
        "The controllers ran with this design of arm `{}`, read from {origin}. A controller entry with its own `r` \
         runs the H∞ law at that r with this P.",
        A::NAME
    );
    let mut blocks = vec![Block::Text(text), Block::Table(table)];
    // Controller entries with gains or weights of their own: each one's redesign.
    let designs = input.study.controller_designs::<A>().map_err(|e| e.to_string())?;
    let mut redesigns = crate::doc::Table {
        head: ["controller", "K_p", "K_v", "Q", "W", "P", "known payload", "β* (estimated)", "γ* at its r"]
            .map(str::to_owned)
            .to_vec(),
        rows: Vec::new(),
    };
    let mut method = None;
    for (c, rd) in input.study.file.controllers.iter().zip(designs) {
        let DesignSource::Redesigned { beta_method, .. } = &rd.source else { continue };
        method = Some(beta_method.clone());
        let r = c.r.unwrap_or(rd.gains.r);
        redesigns.rows.push(vec![
            c.label.clone(),
            matrix(&square(&rd.gains.kp)),
            matrix(&square(&rd.gains.kv)),
            rd.q.as_deref().map_or("–".to_owned(), matrix),
            matrix(&rd.w),
            rd.p.as_deref().map_or("–".to_owned(), matrix),
            rd.payload.map_or("–".to_owned(), |p| {
                format!("{} kg at ({}) m", num(p.mass), p.com.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", "))
            }),
            num(rd.beta_star),
            num(rd.gamma_star_at(r)),
        ]);
    }
    if let Some(m) = method {
        blocks.push(Block::Text(format!(
            "Controllers with gains or weights of their own ran with a redesign: P solved again from P A + Aᵀ P = −Q \
             (residual ≤ 1e-10), and β* = sup_q ‖M(q)⁻¹ P₂ R‖₂² estimated as the {m}. A controller with a known \
             payload runs both laws on the arm's model with that payload attached to its last link (M, C and G \
             through the `_param` functions), with its design's gains and P, and its β* is estimated with that \
             M. Their γ* is therefore an estimate, not design/'s certified search; derive an arm file with these \
             gains (and the payload in the last link) for a certificate."
        )));
        blocks.push(Block::Table(redesigns));
    }
    Ok(vec![Part { title: Some("The design".to_owned()), blocks, figures: Vec::new() }])
}
