//! An arm's module constants: its description, controller, certificate and sampling, as typed
//! `pub const`s with their docs.

use super::{ConstView, f64_literal};
use crate::ir::{Certificate, Constants, Sampling};

pub(super) fn matrix_const(doc: &str, name: &str, m: &[Vec<f64>]) -> ConstView {
    let rows: Vec<String> = m
        .iter()
        .map(|row| format!("[{}]", row.iter().map(|x| f64_literal(*x)).collect::<Vec<_>>().join(", ")))
        .collect();
    let (r, c) = (m.len(), m.first().map_or(0, Vec::len));
    ConstView {
        doc: vec![doc.to_owned()],
        name: name.to_owned(),
        ty: format!("[[f64; {c}]; {r}]"),
        value: format!("[{}]", rows.join(", ")),
    }
}

pub(super) fn vector_const(doc: &str, name: &str, v: &[f64]) -> ConstView {
    ConstView {
        doc: vec![doc.to_owned()],
        name: name.to_owned(),
        ty: format!("[f64; {}]", v.len()),
        value: format!("[{}]", v.iter().map(|x| f64_literal(*x)).collect::<Vec<_>>().join(", ")),
    }
}

pub(super) fn controller_constants(c: &Constants) -> Vec<ConstView> {
    vec![
        matrix_const("Position gain K_p of eq. (7), symmetric positive definite (unit 1/s^2).", "KP", &c.kp),
        matrix_const("Velocity gain K_v of eq. (7), symmetric positive definite (unit 1/s).", "KV", &c.kv),
        matrix_const("Lyapunov weight Q (2n x 2n) in P A + A^T P = -Q.", "Q", &c.q),
        matrix_const("Performance weight W on x = [e; ed] in z = [W x; sqrt(r) u].", "W", &c.w),
        ConstView {
            doc: vec![
                "Control weight r of the H-infinity law: u = (1/r) M(q)^-1 (P21 e + P22 ed).".to_owned(),
                "r = 1 is the paper's eq. (8) exactly; smaller r gives a stronger auxiliary input.".to_owned(),
            ],
            name: "R".to_owned(),
            ty: "f64".to_owned(),
            value: f64_literal(c.r),
        },
        matrix_const("Lyapunov matrix P: the solution of P A + A^T P = -Q, A = [[0, I], [-K_p, -K_v]].", "P", &c.p),
    ]
}

pub(super) fn scalar_const(doc: Vec<String>, name: &str, x: f64) -> ConstView {
    ConstView { doc, name: name.to_owned(), ty: "f64".to_owned(), value: f64_literal(x) }
}

const ASSUMPTIONS: &str = "Assumes the plant has the controller's M, C and G, w in L2 and zero initial error.";

pub(super) fn certificate_constants(c: &Certificate) -> Vec<ConstView> {
    let how = match (c.resolution, c.starts) {
        (Some(res), _) => format!("{} ({res} points per free angle).", c.method),
        (None, Some(starts)) => format!("{} ({starts} starts).", c.method),
        _ => format!("{}.", c.method),
    };
    vec![
        scalar_const(
            vec![
                "beta* = sup_q lambda_max(R P2^T M(q)^-2 P2 R), R = (Q - W^T W)^(-1/2), P2 = [P21 P22].".to_owned(),
                format!("Computed by {how}"),
            ],
            "BETA_STAR",
            c.beta_star,
        ),
        vector_const("The configuration where BETA_STAR is attained (unit rad).", "BETA_STAR_AT", &c.maximiser),
        scalar_const(
            vec![
                "Certified L2 gain of the H-infinity law (9) from w to z = [W x; sqrt(r) u], x = [e; ed]:".to_owned(),
                "gamma* = (1/r + 1/beta*)^(-1/2), so that int |z|^2 dt <= gamma*^2 int |w|^2 dt (units: rad and"
                    .to_owned(),
                format!("rad/s of error per N m of disturbance). {ASSUMPTIONS}"),
            ],
            "GAMMA_STAR",
            c.gamma_star,
        ),
        scalar_const(
            vec![
                "The same storage function's L2-gain bound for computed torque (7) alone (u = 0):".to_owned(),
                format!("gamma_ctc* = sqrt(beta*). {ASSUMPTIONS}"),
            ],
            "GAMMA_CTC_STAR",
            c.gamma_ctc_star,
        ),
    ]
}

pub(super) fn sampling_constants(s: &Sampling) -> Vec<ConstView> {
    vec![
        scalar_const(
            vec![
                "Fastest rate of the linearised error system with the H-infinity law, max over the sampled q (unit 1/s)."
                    .to_owned(),
            ],
            "FASTEST_RATE",
            s.fastest_rate,
        ),
        scalar_const(
            vec![
                "The longest zero-order-hold control period for which the sampled error system is stable at".to_owned(),
                "every sampled configuration (unit s). Sampling slower than this makes the loop unstable.".to_owned(),
            ],
            "MAX_CONTROL_PERIOD",
            s.max_period,
        ),
        vector_const("The configuration that limits MAX_CONTROL_PERIOD (unit rad).", "MAX_CONTROL_PERIOD_AT", &s.max_period_at),
        scalar_const(
            vec!["The largest RK4 step that keeps the fastest mode stable (unit s); accuracy may need less.".to_owned()],
            "RK4_STEP_MAX",
            s.rk4_step,
        ),
    ]
}
