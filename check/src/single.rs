//! The single-precision functions (an arm crate's `single` module) against the f64 ones, with
//! an error bound derived from the IR itself, state by state.
//!
//! # The bound
//!
//! Every IR function is straight-line code. Evaluating it in exact arithmetic alongside f64
//! values `v` and carrying, per value, a bound `μ` on |fl₃₂(v) − v| (running error analysis,
//! Wilkinson; Higham, *Accuracy and Stability of Numerical Algorithms*, §3.3) gives, with
//! u = 2⁻²⁴ the unit roundoff of f32 and every operation rounded once:
//!
//! | op | μ of the result |
//! |---|---|
//! | input x, constant c | u·\|x\| (rounded once to f32) |
//! | a ± b | μa + μb + u·\|v\| |
//! | a · b | \|a\|·μb + \|b\|·μa + μa·μb + u·\|v\| |
//! | a / b | (μa + \|v\|·μb) / (\|b\| − μb) + u·\|v\| (unbounded when \|b\| ≤ μb) |
//! | −a | μa (exact) |
//! | a + a | 2·μa (no rounding; the error doubles) |
//! | sin a, cos a | μa + [`SINCOS_ERROR`] (\|sin′\|, \|cos′\| ≤ 1) |
//! | sqrt a | μa / (2·sqrt(\|a\| − μa)) + u·\|v\| |
//!
//! A fused multiply–add rounds once where this counts two roundings, so the bound holds for
//! the fused and the unfused code alike. The f64 values carry their own rounding (2⁻⁵³ per
//! operation), added with the same rules, so at every state and output element
//! |f32 − f64| ≤ μ₃₂ + μ₆₄. Where M is ill-conditioned, the division rule is where the bound
//! grows: the pivots of the unrolled LDLᵀ solve are the |b| of the rule, so a small pivot
//! (a large cond(M)) enlarges μ exactly as it enlarges the error. The bound is not fitted to
//! the measured errors; the tests assert the measured errors stay under it at every state.

use std::collections::BTreeMap;
use std::path::Path;

use hinfgen_core::rng::Rng;
use hinfgen_core::vec::norm_inf;
use hinfgen_generated::{Arm, Function};
use serde::Deserialize;

use crate::cross_check;

/// The unit roundoff of f32, 2⁻²⁴.
pub const U32: f64 = 5.960_464_477_539_063e-8;

/// The unit roundoff of f64, 2⁻⁵³.
pub const U64: f64 = f64::EPSILON / 2.0;

/// The absolute error of `math::single::sincos` for |x| < 6000, beyond its argument's: 4 ulp
/// of 1 (the polynomials' truncation under 3e-9, the reduction's under 1e-10 at |x| < 6000, and
/// the roundings of the Horner steps). `tests/math.rs` measures it on 10⁶ angles.
pub const SINCOS_ERROR: f64 = 4.0 * 2.0 * U32;

/// How many seeded states each function is measured at.
pub const STATES: usize = 100_000;

/// One IR instruction, as the bound reads it.
#[derive(Debug, Deserialize)]
struct RawInstr {
    op: String,
    out: Option<usize>,
    value: Option<f64>,
    input: Option<usize>,
    output: Option<usize>,
    nz: Option<usize>,
    arg: Option<usize>,
    #[serde(default)]
    args: Vec<usize>,
}

#[derive(Debug, Deserialize)]
struct RawFunction {
    name: String,
    outputs: Vec<serde::de::IgnoredAny>,
    instructions: Vec<RawInstr>,
}

#[derive(Debug, Deserialize)]
struct RawIr {
    functions: Vec<RawFunction>,
}

/// What an operation does to a value and its error bound.
#[derive(Debug, Clone, Copy)]
enum Kind {
    Input(usize, usize),
    Const(f64),
    /// An output element (column-major); every function has one output.
    Output(usize),
    Add,
    Sub,
    Mul,
    Div,
    Neg,
    Twice,
    Sq,
    Inv,
    Copy,
    Sin,
    Cos,
    Sqrt,
}

#[derive(Debug, Clone, Copy)]
struct Instr {
    kind: Kind,
    out: usize,
    a: usize,
    b: usize,
}

/// One function's instructions, ready to evaluate with error bounds.
#[derive(Debug)]
pub struct Program {
    instrs: Vec<Instr>,
    slots: usize,
}

fn parse(f: &RawFunction) -> Program {
    let mut slots = 0;
    let instrs = f
        .instructions
        .iter()
        .map(|i| {
            let arg = |k: usize| i.args.get(k).copied().unwrap_or(0);
            let kind = match i.op.as_str() {
                "input" => Kind::Input(i.input.expect("input"), i.nz.expect("nz")),
                "const" => Kind::Const(i.value.expect("value")),
                "output" => {
                    assert_eq!(i.output, Some(0), "{}: one output", f.name);
                    Kind::Output(i.nz.expect("nz"))
                }
                "add" => Kind::Add,
                "sub" => Kind::Sub,
                "mul" => Kind::Mul,
                "div" => Kind::Div,
                "neg" => Kind::Neg,
                "twice" => Kind::Twice,
                "sq" => Kind::Sq,
                "inv" => Kind::Inv,
                "copy" => Kind::Copy,
                "sin" => Kind::Sin,
                "cos" => Kind::Cos,
                "sqrt" => Kind::Sqrt,
                other => panic!("{}: the f32 bound knows no op {other:?}; add its rule to check/src/single.rs", f.name),
            };
            let out = i.out.unwrap_or(0);
            let a = i.arg.unwrap_or_else(|| arg(0));
            let b = arg(1);
            slots = slots.max(out + 1).max(a + 1).max(b + 1);
            Instr { kind, out, a, b }
        })
        .collect();
    Program { instrs, slots }
}

/// One instruction's f64 value and its bounds (μ₃₂, μ₆₄) from its operands'; `None` for an output.
fn apply(i: &Instr, v: &[f64], m: &[(f64, f64)], inputs: &[&[f64]]) -> Option<(f64, (f64, f64))> {
    let round = |x: f64| (U32 * x.abs(), U64 * x.abs());
    let (va, vb) = (v[i.a], v[i.b]);
    let (ma, mb) = (m[i.a], m[i.b]);
    let (x, e) = match i.kind {
        Kind::Output(..) => return None,
        Kind::Input(port, nz) => {
            let x = inputs[port][nz];
            (x, (U32 * x.abs(), 0.0))
        }
        Kind::Const(c) => (c, (U32 * c.abs(), 0.0)),
        Kind::Add | Kind::Sub => {
            let x = if matches!(i.kind, Kind::Add) { va + vb } else { va - vb };
            let r = round(x);
            (x, (ma.0 + mb.0 + r.0, ma.1 + mb.1 + r.1))
        }
        Kind::Mul | Kind::Sq => {
            let (vb, mb) = if matches!(i.kind, Kind::Sq) { (va, ma) } else { (vb, mb) };
            let x = va * vb;
            let r = round(x);
            let prop = |ea: f64, eb: f64| va.abs() * eb + vb.abs() * ea + ea * eb;
            (x, (prop(ma.0, mb.0) + r.0, prop(ma.1, mb.1) + r.1))
        }
        Kind::Div | Kind::Inv => {
            let (va, ma, vb, mb) =
                if matches!(i.kind, Kind::Inv) { (1.0, (0.0, 0.0), va, ma) } else { (va, ma, vb, mb) };
            let x = va / vb;
            let r = round(x);
            let prop = |ea: f64, eb: f64| {
                let d = vb.abs() - eb;
                if d > 0.0 { (ea + x.abs() * eb) / d } else { f64::INFINITY }
            };
            (x, (prop(ma.0, mb.0) + r.0, prop(ma.1, mb.1) + r.1))
        }
        Kind::Neg => (-va, ma),
        Kind::Twice => (va + va, (2.0 * ma.0, 2.0 * ma.1)),
        Kind::Copy => (va, ma),
        Kind::Sin | Kind::Cos => {
            let x = if matches!(i.kind, Kind::Sin) { va.sin() } else { va.cos() };
            (x, (ma.0 + SINCOS_ERROR, ma.1 + 4.0 * U64))
        }
        Kind::Sqrt => {
            let x = va.sqrt();
            let r = round(x);
            let prop = |ea: f64| {
                let d = va.abs() - ea;
                if d > 0.0 { ea / (2.0 * d.sqrt()) } else { f64::INFINITY }
            };
            (x, (prop(ma.0) + r.0, prop(ma.1) + r.1))
        }
    };
    Some((x, e))
}

/// Every function of an IR file with one output by name: those of the `single` module's
/// `FUNCTIONS` table (the closed-loop functions, with three, are the simulator's and f64 only).
#[must_use]
pub fn programs(ir: &Path) -> BTreeMap<String, Program> {
    let text = std::fs::read_to_string(ir).unwrap_or_else(|e| panic!("{}: {e}", ir.display()));
    let raw: RawIr = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", ir.display()));
    raw.functions.iter().filter(|f| f.outputs.len() == 1).map(|f| (f.name.clone(), parse(f))).collect()
}

impl Program {
    /// The f64 value of every output element (column-major) and its bound on |f32 − f64|.
    pub fn bound(&self, inputs: &[&[f64]], value: &mut [f64], bound: &mut [f64]) {
        let mut v = vec![0.0; self.slots];
        // (μ₃₂, μ₆₄) per slot
        let mut m = vec![(0.0, 0.0); self.slots];
        for i in &self.instrs {
            if let Kind::Output(nz) = i.kind {
                value[nz] = v[i.a];
                bound[nz] = m[i.a].0 + m[i.a].1;
                continue;
            }
            if let Some((x, e)) = apply(i, &v, &m, inputs) {
                v[i.out] = x;
                m[i.out] = e;
            }
        }
    }
}

impl Program {
    /// The function evaluated op by op in f32 with `f32_sincos` for sin and cos: what the
    /// generated f32 code computes where the build does not fuse multiply–adds.
    #[allow(clippy::cast_possible_truncation)]
    pub fn eval_f32(&self, inputs: &[&[f64]], f32_sincos: fn(f32) -> (f32, f32), value: &mut [f64]) {
        let mut v = vec![0.0_f32; self.slots];
        for i in &self.instrs {
            let (a, b) = (v[i.a], v[i.b]);
            v[i.out] = match i.kind {
                Kind::Output(nz) => {
                    value[nz] = f64::from(a);
                    continue;
                }
                Kind::Input(port, nz) => inputs[port][nz] as f32,
                Kind::Const(c) => c as f32,
                Kind::Add => a + b,
                Kind::Sub => a - b,
                Kind::Mul => a * b,
                Kind::Div => a / b,
                Kind::Neg => -a,
                Kind::Twice => a + a,
                Kind::Sq => a * a,
                Kind::Inv => 1.0 / a,
                Kind::Copy => a,
                Kind::Sin => f32_sincos(a).0,
                Kind::Cos => f32_sincos(a).1,
                Kind::Sqrt => a.sqrt(),
            };
        }
    }
}

/// One function's f32 error over the seeded states, relative as ‖Δ‖∞ / (1 + ‖f64‖∞).
#[derive(Debug, Clone)]
pub struct Measured {
    /// The function's name.
    pub function: String,
    /// The median over the states.
    pub p50: f64,
    /// The 99th percentile.
    pub p99: f64,
    /// The largest.
    pub max: f64,
    /// The largest derived bound over the states, in the same relative measure.
    pub bound_max: f64,
    /// The states where some element's |f32 − f64| exceeded its bound.
    pub violations: usize,
    /// The first violation: state, element, error, bound.
    pub first_violation: Option<(usize, usize, f64, f64)>,
}

/// The seeded inputs of one state: joint positions uniform over the joint ranges (±π where a
/// joint has none), velocities uniform within ±min(limit, π) rad/s, accelerations within ±10
/// rad/s², torques within ±min(limit, 50) N m; every other input (gains, weights, parameters)
/// from the arm's reference file, sample by sample in turn.
fn state_inputs<A: Arm<N>, const N: usize>(
    f: &Function,
    reference: &cross_check::Evaluations,
    k: usize,
    rng: &mut Rng,
) -> Vec<Vec<f64>> {
    let samples = reference.outputs.values().next().map_or(1, Vec::len);
    f.inputs
        .iter()
        .zip(f.input_lens)
        .map(|(port, len)| {
            let range = |lo: f64, hi: f64| {
                if lo.is_finite() && hi.is_finite() && lo < hi {
                    (lo, hi)
                } else {
                    (-core::f64::consts::PI, core::f64::consts::PI)
                }
            };
            match *port {
                "q" | "q_ref" => (0..*len)
                    .map(|i| {
                        let (lo, hi) = range(A::Q_MIN[i], A::Q_MAX[i]);
                        rng.uniform(lo, hi)
                    })
                    .collect(),
                "qd" | "qd_ref" => (0..*len)
                    .map(|i| {
                        let v = A::QD_MAX[i].min(core::f64::consts::PI);
                        rng.uniform(-v, v)
                    })
                    .collect(),
                "qdd" | "qdd_ref" => (0..*len).map(|_| rng.uniform(-10.0, 10.0)).collect(),
                "tau" => (0..*len)
                    .map(|i| {
                        let t = A::EFFORT[i].min(50.0);
                        rng.uniform(-t, t)
                    })
                    .collect(),
                other => reference.inputs[other][k % samples].clone(),
            }
        })
        .collect()
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss, clippy::cast_precision_loss)]
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted[i]
}

/// Measure every function of arm `A` in f32 (`single`: the arm's `single::FUNCTIONS`) against
/// f64 at `states` seeded states, with the derived bound at each. `ir_dir` holds the arm's IR
/// and reference file.
#[must_use]
pub fn measure<A: Arm<N>, const N: usize>(
    ir_dir: &Path,
    single: &[Function],
    states: usize,
    seed: u64,
) -> Vec<Measured> {
    let programs = programs(&ir_dir.join(format!("{}.json", A::NAME)));
    let reference = cross_check::load(&ir_dir.join(format!("{}.reference.json", A::NAME)));
    let mut results = Vec::new();
    for (f64_fn, f32_fn) in A::FUNCTIONS.iter().zip(single) {
        assert_eq!(f64_fn.name, f32_fn.name, "{}: the f32 table is in another order", A::NAME);
        let program = &programs[f64_fn.name];
        let evals = &reference.functions[f64_fn.name];
        let mut rng = Rng::new(seed);
        let (mut y64, mut y32) = (vec![0.0; f64_fn.output_len], vec![0.0; f64_fn.output_len]);
        let (mut value, mut bound) = (vec![0.0; f64_fn.output_len], vec![0.0; f64_fn.output_len]);
        let mut errors = Vec::with_capacity(states);
        let (mut bound_max, mut violations, mut first_violation) = (0.0_f64, 0, None);
        for k in 0..states {
            let owned = state_inputs::<A, N>(f64_fn, evals, k, &mut rng);
            let inputs: Vec<&[f64]> = owned.iter().map(Vec::as_slice).collect();
            (f64_fn.call)(&inputs, &mut y64);
            (f32_fn.call)(&inputs, &mut y32);
            program.bound(&inputs, &mut value, &mut bound);
            let scale = 1.0 + norm_inf(&y64);
            let mut delta: f64 = 0.0;
            let mut violated = false;
            for (i, ((a, b), mu)) in y32.iter().zip(&y64).zip(&bound).enumerate() {
                let d = (a - b).abs();
                delta = delta.max(d);
                // NaN in either is a violation too
                let within = d <= *mu;
                if !within && !violated {
                    violated = true;
                    if first_violation.is_none() {
                        first_violation = Some((k, i, d, *mu));
                    }
                }
            }
            violations += usize::from(violated);
            errors.push(delta / scale);
            bound_max = bound_max.max(norm_inf(&bound) / scale);
        }
        errors.sort_by(f64::total_cmp);
        results.push(Measured {
            function: f64_fn.name.to_owned(),
            p50: percentile(&errors, 0.5),
            p99: percentile(&errors, 0.99),
            max: errors.last().copied().unwrap_or(0.0),
            bound_max,
            violations,
            first_violation,
        });
    }
    results
}
