//! The `Validator`: every rule an IR document must meet before anything is rendered, each failure
//! one [`IrError`] line that names the file, the section or function and the instruction.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use super::document::{
    ArmInfo, Certificate, Constants, Element, ElementType, Export, Function, Ir, Model, Port, Sampling,
};
use super::error::IrError;
use super::ops::{BinaryOp, Instr, UnaryOp};
use super::raw::{RawConstants, RawExport, RawFunction, RawInstruction, RawIr};
use crate::names;

/// The constants the generated module defines itself (the table of its functions).
const TEMPLATE_CONSTANTS: &[&str] = &["FUNCTIONS"];

/// Checks one IR document; `path` names it in every message.
pub(super) struct Validator<'a> {
    path: &'a Path,
}

impl<'a> Validator<'a> {
    pub(super) fn new(path: &'a Path) -> Self {
        Validator { path }
    }

    fn err(&self, context: impl Into<String>, message: impl Into<String>) -> IrError {
        IrError::Invalid { path: self.path.to_owned(), context: context.into(), message: message.into() }
    }

    fn identifier(&self, context: &str, name: &str) -> Result<(), IrError> {
        if !names::is_identifier(name) {
            let pattern = &names::facts().names.identifier;
            return Err(self.err(context, format!("{name:?} must be a lower-case identifier matching {pattern}")));
        }
        if names::is_rust_keyword(name) {
            return Err(self.err(context, format!("{name:?} is a Rust keyword")));
        }
        Ok(())
    }

    pub(super) fn ir(&self, raw: RawIr) -> Result<Ir, IrError> {
        let version = names::facts().schema_version;
        if raw.schema_version != version {
            return Err(self.err(
                "schema_version",
                format!(
                    "this codegen reads schema version {version}, the file has {}; regenerate the IR with `make design`",
                    raw.schema_version
                ),
            ));
        }
        if raw.input_hash.len() != 64 || !raw.input_hash.chars().all(|c| c.is_ascii_hexdigit()) {
            return Err(self.err("input_hash", "must be 64 hexadecimal digits (SHA-256)"));
        }
        if let Some(arm) = &raw.arm {
            self.arm(arm)?;
        }
        match (&raw.model_hash, &raw.arm) {
            (Some(h), Some(_)) if h.len() == 64 && h.chars().all(|c| c.is_ascii_hexdigit()) => {}
            (Some(_), Some(_)) => return Err(self.err("model_hash", "must be 64 hexadecimal digits (SHA-256)")),
            (None, Some(_)) => return Err(self.err("model_hash", "missing: arm IR records its model's hash")),
            (Some(_), None) => return Err(self.err("model_hash", "only arm IR has a model")),
            (None, None) => {}
        }
        let constants = match (raw.constants, &raw.arm) {
            (Some(c), Some(arm)) => Some(self.constants(c, arm.n)?),
            (None, None) => None,
            _ => return Err(self.err("constants", "present exactly when `arm` is present")),
        };
        let certificate = match (raw.certificate, &raw.arm) {
            (Some(c), Some(arm)) => Some(self.certificate(c, arm.n)?),
            (None, None) => None,
            _ => return Err(self.err("certificate", "present exactly when `arm` is present")),
        };
        let sampling = match (raw.sampling, &raw.arm) {
            (Some(s), Some(arm)) => Some(self.sampling(s, arm.n)?),
            (None, None) => None,
            _ => return Err(self.err("sampling", "present exactly when `arm` is present")),
        };
        let exports = match (raw.exports, &raw.arm) {
            (Some(e), Some(arm)) => self.exports(e, arm.n)?,
            (None, None) => Vec::new(),
            _ => return Err(self.err("exports", "present exactly when `arm` is present")),
        };
        let mut names = BTreeSet::new();
        let mut functions = Vec::with_capacity(raw.functions.len());
        for (i, f) in raw.functions.into_iter().enumerate() {
            let context = format!("functions[{i}] ({})", f.name);
            self.identifier(&context, &f.name)?;
            if !names.insert(f.name.clone()) {
                return Err(self.err(context, "duplicate function name"));
            }
            functions.push(self.function(&context, f)?);
        }
        Ok(Ir {
            path: self.path.to_owned(),
            generator: raw.generator,
            source: raw.source,
            input_hash: raw.input_hash,
            model_hash: raw.model_hash,
            arm: raw.arm,
            constants,
            certificate,
            sampling,
            exports,
            functions,
        })
    }

    /// The module's constants: upper-case names, each once and none the template defines itself,
    /// a value of the declared type and shape, and trait items of a shape the trait can express.
    fn exports(&self, raw: Vec<RawExport>, n: usize) -> Result<Vec<Export>, IrError> {
        let mut names = BTreeSet::new();
        let mut out = Vec::with_capacity(raw.len());
        for (i, e) in raw.into_iter().enumerate() {
            let ctx = format!("exports[{i}] ({})", e.name);
            let mut chars = e.name.chars();
            let upper = chars.next().is_some_and(|c| c.is_ascii_uppercase())
                && chars.all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_');
            if !upper {
                return Err(self.err(ctx, "the name must be an upper-case identifier matching [A-Z][A-Z0-9_]*"));
            }
            if TEMPLATE_CONSTANTS.contains(&e.name.as_str()) {
                return Err(self.err(ctx, format!("the generated module defines {} itself", e.name)));
            }
            if !names.insert(e.name.clone()) {
                return Err(self.err(ctx, "is listed twice"));
            }
            if e.shape.len() > 2 || e.shape.contains(&0) {
                return Err(self.err(
                    ctx,
                    format!("shape {:?}: must be [], [k] or [rows, cols] with k, rows, cols >= 1", e.shape),
                ));
            }
            if e.doc.is_empty() || e.doc.iter().any(|l| l.trim().is_empty()) {
                return Err(self.err(ctx, "needs a doc of non-empty lines"));
            }
            if e.trait_doc.as_ref().is_some_and(|d| d.trim().is_empty()) {
                return Err(self.err(ctx, "trait_doc must not be empty"));
            }
            if e.trait_doc.is_some() && !e.shape.iter().all(|&d| d == n) {
                return Err(self.err(
                    ctx,
                    format!(
                        "shape {:?}: an Arm trait item is a scalar, an n-vector or an n x n matrix (n = {n})",
                        e.shape
                    ),
                ));
            }
            let mut elements = Vec::new();
            self.export_value(&ctx, e.ty, &e.shape, &e.value, &mut elements)?;
            out.push(Export {
                name: e.name,
                ty: e.ty,
                shape: e.shape,
                elements,
                doc: e.doc,
                unit: e.unit,
                trait_doc: e.trait_doc,
            });
        }
        Ok(out)
    }

    /// Flatten `value` (row-major) into `out`, checking it against `ty` and `shape`.
    fn export_value(
        &self,
        ctx: &str,
        ty: ElementType,
        shape: &[usize],
        value: &serde_json::Value,
        out: &mut Vec<Element>,
    ) -> Result<(), IrError> {
        if let [len, rest @ ..] = shape {
            match value.as_array() {
                Some(items) if items.len() == *len => {
                    return items.iter().try_for_each(|v| self.export_value(ctx, ty, rest, v, out));
                }
                _ => return Err(self.err(ctx, format!("the value does not have the shape {shape:?}"))),
            }
        }
        let element = match (ty, value) {
            (ElementType::F64, serde_json::Value::Null) => Some(Element::F64(f64::INFINITY)),
            (ElementType::F64, serde_json::Value::String(s)) if s == "-inf" => Some(Element::F64(f64::NEG_INFINITY)),
            (ElementType::F64, v) => v.as_f64().filter(|x| x.is_finite()).map(Element::F64),
            (ElementType::Bool, v) => v.as_bool().map(Element::Bool),
            (ElementType::Usize, v) => v.as_u64().and_then(|x| usize::try_from(x).ok()).map(Element::Usize),
            (ElementType::Str, v) => v.as_str().map(|s| Element::Str(s.to_owned())),
        };
        out.push(element.ok_or_else(|| {
            self.err(ctx, format!("{value} is not a {ty:?} (f64: a finite number, null for +infinity or \"-inf\")"))
        })?);
        Ok(())
    }

    fn sampling(&self, s: Sampling, n: usize) -> Result<Sampling, IrError> {
        for (name, x) in [("fastest_rate", s.fastest_rate), ("max_period", s.max_period), ("rk4_step", s.rk4_step)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(self.err(format!("sampling.{name}"), format!("must be finite and > 0, got {x}")));
            }
        }
        for (name, q) in [("fastest_at", &s.fastest_at), ("max_period_at", &s.max_period_at)] {
            if q.len() != n || q.iter().any(|x| !x.is_finite()) {
                return Err(self.err(format!("sampling.{name}"), format!("must be {n} finite angles")));
            }
        }
        Ok(s)
    }

    fn certificate(&self, c: Certificate, n: usize) -> Result<Certificate, IrError> {
        let positive = |name: &str, x: f64| {
            if x.is_finite() && x > 0.0 {
                Ok(())
            } else {
                Err(self.err(format!("certificate.{name}"), format!("must be finite and > 0, got {x}")))
            }
        };
        positive("beta_star", c.beta_star)?;
        positive("gamma_star", c.gamma_star)?;
        positive("gamma_ctc_star", c.gamma_ctc_star)?;
        positive("r", c.r)?;
        positive("q_scale", c.q_scale)?;
        // γ* must be what the formula gives: the IR records it, and the generated docs quote it, as
        // certified.
        let expect = (1.0 / c.r + 1.0 / c.beta_star).powf(-0.5);
        if (c.gamma_star - expect).abs() > 1e-12 * expect
            || (c.gamma_ctc_star - c.beta_star.sqrt()).abs() > 1e-12 * c.gamma_ctc_star
        {
            return Err(self.err("certificate", "gamma_star / gamma_ctc_star do not follow from beta_star and r"));
        }
        if c.maximiser.len() != n || c.maximiser.iter().any(|x| !x.is_finite()) {
            return Err(self.err("certificate.maximiser", format!("must be {n} finite angles")));
        }
        Ok(c)
    }

    fn arm(&self, arm: &ArmInfo) -> Result<(), IrError> {
        self.identifier("arm.name", &arm.name)?;
        if names::is_reserved_module(&arm.name) {
            return Err(self.err(
                "arm.name",
                format!(
                    "{:?} is reserved by the generated crate ({})",
                    arm.name,
                    names::facts().names.reserved_modules.join(", ")
                ),
            ));
        }
        let type_name = names::camel_case(&arm.name);
        if names::is_reserved_type(&type_name) {
            return Err(self.err(
                "arm.name",
                format!("{:?} becomes the type {type_name}, which the generated crate uses", arm.name),
            ));
        }
        if arm.n == 0 || arm.joints.len() != arm.n {
            return Err(self.err(
                "arm.joints",
                format!("n = {} but {} joints are listed; need n >= 1 joints", arm.n, arm.joints.len()),
            ));
        }
        for (i, joint) in arm.joints.iter().enumerate() {
            if !joint.effort.is_none_or(|e| e.is_finite() && e > 0.0) {
                return Err(self.err(format!("arm.joints[{i}].effort"), "must be finite and > 0, or null"));
            }
            if !matches!(joint.kind.as_str(), "revolute" | "prismatic") {
                return Err(self.err(format!("arm.joints[{i}].kind"), "must be \"revolute\" or \"prismatic\""));
            }
        }
        if !(arm.gravity.magnitude.is_finite() && arm.gravity.magnitude >= 0.0) {
            return Err(self.err("arm.gravity.magnitude", "must be finite and >= 0"));
        }
        if !(arm.reach.is_finite() && arm.reach >= 0.0) {
            return Err(self.err("arm.reach", "must be finite and >= 0"));
        }
        match (arm.model, arm.angle_offset, arm.gravity.reference) {
            (Model::Planar, Some(offset), Some(_)) if offset.is_finite() => {}
            (Model::Planar, ..) => {
                return Err(
                    self.err("arm.angle_offset", "a planar arm needs a finite angle_offset and gravity.reference")
                );
            }
            (Model::Spatial, None, None) => {}
            (Model::Spatial, ..) => {
                return Err(self.err("arm.angle_offset", "only planar arms have angle_offset and gravity.reference"));
            }
        }
        let mut names = BTreeSet::new();
        for (i, p) in arm.parameters.iter().enumerate() {
            let ctx = format!("arm.parameters[{i}]");
            self.identifier(&ctx, &p.name)?;
            if !names.insert(&p.name) {
                return Err(self.err(ctx, format!("parameter {:?} is listed twice", p.name)));
            }
            let ok = p.size >= 1
                && p.nominal.len() == arm.n
                && p.nominal.iter().all(|row| row.len() == p.size && row.iter().all(|x| x.is_finite()));
            if !ok {
                return Err(self.err(
                    ctx,
                    format!("nominal must be {} rows (one per link) of size = {} finite values", arm.n, p.size),
                ));
            }
        }
        Ok(())
    }

    fn matrix(&self, name: &str, m: Vec<Vec<f64>>, dim: usize) -> Result<Vec<Vec<f64>>, IrError> {
        let context = format!("constants.{name}");
        if m.len() != dim || m.iter().any(|row| row.len() != dim) {
            return Err(self.err(context, format!("must be {dim}x{dim}")));
        }
        if m.iter().flatten().any(|x| !x.is_finite()) {
            return Err(self.err(context, "must be finite"));
        }
        Ok(m)
    }

    fn constants(&self, c: RawConstants, n: usize) -> Result<Constants, IrError> {
        if !(c.r.is_finite() && c.r > 0.0) {
            return Err(self.err("constants.r", format!("must be finite and > 0, got {}", c.r)));
        }
        Ok(Constants {
            kp: self.matrix("kp", c.kp, n)?,
            kv: self.matrix("kv", c.kv, n)?,
            q: self.matrix("q", c.q, 2 * n)?,
            w: self.matrix("w", c.w, 2 * n)?,
            r: c.r,
            p: self.matrix("p", c.p, 2 * n)?,
        })
    }

    /// Inputs and outputs share one namespace in the generated function, so names must be
    /// unique across both.
    fn ports(&self, context: &str, inputs: &[Port], outputs: &[Port]) -> Result<(), IrError> {
        let mut seen: BTreeMap<&str, String> = BTreeMap::new();
        let all = inputs.iter().map(|p| ("inputs", p)).chain(outputs.iter().map(|p| ("outputs", p)));
        let mut index: BTreeMap<&str, usize> = BTreeMap::new();
        for (kind, port) in all {
            let i = index.entry(kind).or_default();
            let ctx = format!("{context}: {kind}[{i}]");
            *i += 1;
            self.identifier(&ctx, &port.name)?;
            if let Some(first) = seen.insert(&port.name, ctx.clone()) {
                return Err(self.err(ctx, format!("name {:?} is already used by {first}", port.name)));
            }
            if port.shape[0] == 0 || port.shape[1] == 0 {
                return Err(self.err(ctx, format!("shape {:?} has a zero dimension", port.shape)));
            }
        }
        Ok(())
    }

    fn function(&self, context: &str, f: RawFunction) -> Result<Function, IrError> {
        self.ports(context, &f.inputs, &f.outputs)?;
        if f.outputs.is_empty() {
            return Err(self.err(context, "a function needs at least one output"));
        }
        if f.lanes && f.outputs.len() < 2 {
            return Err(self.err(
                context,
                "lanes: only a function of several outputs (a closed-loop function) is printed on lanes",
            ));
        }
        if !f.single && f.outputs.len() < 2 {
            return Err(self.err(
                context,
                "single: a function of one output is printed in f32 too (the `single` module's table pairs \
                 with the f64 one)",
            ));
        }
        let mut defined: BTreeSet<usize> = BTreeSet::new();
        let mut written: Vec<Vec<bool>> = f.outputs.iter().map(|p| vec![false; p.numel()]).collect();
        let mut counts: BTreeMap<String, usize> = BTreeMap::new();
        let mut instructions = Vec::with_capacity(f.instructions.len());
        for (k, raw) in f.instructions.into_iter().enumerate() {
            let ctx = format!("{context}: instructions[{k}] ({})", raw.op);
            let instr = self.instruction(&ctx, &raw, &f.inputs, &f.outputs)?;
            let (reads, defines): (Vec<usize>, Option<usize>) = match &instr {
                Instr::Input { out, .. } | Instr::Const { out, .. } => (vec![], Some(*out)),
                Instr::Output { arg, .. } => (vec![*arg], None),
                Instr::Unary { arg, out, .. } => (vec![*arg], Some(*out)),
                Instr::Binary { lhs, rhs, out, .. } => (vec![*lhs, *rhs], Some(*out)),
            };
            for t in reads {
                if !defined.contains(&t) {
                    return Err(self.err(ctx, format!("temporary {t} is used before it is defined")));
                }
            }
            if let Some(t) = defines
                && !defined.insert(t)
            {
                return Err(self.err(ctx, format!("temporary {t} is defined twice (the IR must be SSA)")));
            }
            if let Instr::Output { output, nz, .. } = instr {
                let slot = &mut written[output][nz];
                if *slot {
                    return Err(
                        self.err(ctx, format!("output {:?} element {nz} is written twice", f.outputs[output].name))
                    );
                }
                *slot = true;
            }
            match instr {
                Instr::Unary { op, .. } if op != UnaryOp::Copy => *counts.entry(op.name().to_owned()).or_default() += 1,
                Instr::Binary { op, .. } => *counts.entry(op.name().to_owned()).or_default() += 1,
                _ => {}
            }
            instructions.push(instr);
        }
        for (port, w) in f.outputs.iter().zip(&written) {
            if let Some(nz) = w.iter().position(|x| !x) {
                return Err(self.err(context, format!("output {:?} element {nz} is never written", port.name)));
            }
        }
        let total: usize = counts.values().sum();
        if counts != f.op_counts || total != f.op_count {
            return Err(self.err(
                context,
                format!(
                    "op_count {} / op_counts {:?} do not match the instructions ({total} / {counts:?})",
                    f.op_count, f.op_counts
                ),
            ));
        }
        Ok(Function {
            name: f.name,
            doc: f.doc,
            inputs: f.inputs,
            outputs: f.outputs,
            benchmark: f.benchmark,
            lanes: f.lanes,
            single: f.single,
            op_counts: counts,
            alternatives: f.alternatives,
            instructions,
        })
    }

    fn instruction(
        &self,
        ctx: &str,
        raw: &RawInstruction,
        inputs: &[Port],
        outputs: &[Port],
    ) -> Result<Instr, IrError> {
        let need =
            |field: Option<usize>, name: &str| field.ok_or_else(|| self.err(ctx, format!("missing field `{name}`")));
        let args = |count: usize| -> Result<&[usize], IrError> {
            match &raw.args {
                Some(a) if a.len() == count => Ok(a.as_slice()),
                Some(a) => Err(self.err(ctx, format!("needs {count} args, has {}", a.len()))),
                None => Err(self.err(ctx, "missing field `args`")),
            }
        };
        let element =
            |index: usize, nz: usize, ports: &[Port], kind: &str| match ports.get(index) {
                None => Err(self.err(ctx, format!("{kind} {index} does not exist ({} {kind}s)", ports.len()))),
                Some(p) if nz >= p.numel() => Err(self
                    .err(ctx, format!("element {nz} is out of range for {kind} {:?} of shape {:?}", p.name, p.shape))),
                Some(_) => Ok(()),
            };
        let op = raw.op.as_str();
        if op == "input" {
            let (input, nz) = (need(raw.input, "input")?, need(raw.nz, "nz")?);
            element(input, nz, inputs, "input")?;
            return Ok(Instr::Input { input, nz, out: need(raw.out, "out")? });
        }
        if op == "output" {
            let (output, nz) = (need(raw.output, "output")?, need(raw.nz, "nz")?);
            element(output, nz, outputs, "output")?;
            return Ok(Instr::Output { output, nz, arg: need(raw.arg, "arg")? });
        }
        if op == "const" {
            let value = raw.value.ok_or_else(|| self.err(ctx, "missing field `value`"))?;
            if !value.is_finite() {
                return Err(self.err(ctx, format!("constant {value} is not finite")));
            }
            return Ok(Instr::Const { value, out: need(raw.out, "out")? });
        }
        if let Some(u) = UnaryOp::ALL.iter().find(|u| u.name() == op) {
            let a = args(1)?;
            return Ok(Instr::Unary { op: *u, arg: a[0], out: need(raw.out, "out")? });
        }
        if let Some(b) = BinaryOp::ALL.iter().find(|b| b.name() == op) {
            let a = args(2)?;
            return Ok(Instr::Binary { op: *b, lhs: a[0], rhs: a[1], out: need(raw.out, "out")? });
        }
        let known: Vec<&str> = ["input", "output", "const"]
            .into_iter()
            .chain(UnaryOp::ALL.iter().map(|u| u.name()))
            .chain(BinaryOp::ALL.iter().map(|b| b.name()))
            .collect();
        Err(self.err(ctx, format!("unknown op {op:?}; known ops are {}", known.join(", "))))
    }
}
