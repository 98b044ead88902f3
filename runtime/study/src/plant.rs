//! The simulated plant when it differs from the controller's model: a study file's `[plant]`
//! table and the matching `hinfgen run` flags.
//!
//! The plant starts from the arm's nominal parameters. Then, in this order:
//! 1. `set` replaces a parameter's value on every link (absolute values);
//! 2. `scale` multiplies each link's block of a parameter by a factor (a mass, a centre-of-mass
//!    vector, an inertia tensor, a length);
//! 3. a Monte Carlo draw (`[uncertainty]`, see [`crate::sweep`]) multiplies by its factors;
//! 4. a `payload` is attached to the last link ([`payload::attach_to`]).
//!
//! `friction` replaces per-joint friction parameters of the study (or of the arm's defaults),
//! for every case's friction model.

use std::collections::BTreeMap;

use serde::Deserialize;

use hinfgen_sim::arm::ParamSet;
use hinfgen_sim::friction::JointFriction;
use hinfgen_sim::payload::{self, Payload};
pub use hinfgen_sim::plant::{FRICTION_NAMES, check_physical, friction_field, friction_strict, positive_definite};

/// A study file's `[plant]` table. Every field is optional; an empty table is the model.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlantFile {
    /// Parameter name -> its value on each link: a number per link for a scalar parameter, a
    /// list per link for a vector one (`com` [m] and `inertia` [kg m²] of URDF arms).
    #[serde(default)]
    pub set: BTreeMap<String, Vec<LinkValue>>,
    /// Parameter name -> one factor per link on the link's whole block.
    #[serde(default)]
    pub scale: BTreeMap<String, Vec<f64>>,
    /// A rigid payload on the last link, unknown to the controller.
    pub payload: Option<PayloadFile>,
    /// Per-joint friction parameters of the plant, replacing the study's `[friction]` values.
    pub friction: Option<FrictionParams>,
}

impl PlantFile {
    /// One line for reports: how the plant differs from the controller's model.
    pub fn describe(&self) -> String {
        let mut parts = Vec::new();
        for (k, v) in &self.set {
            let shown: Vec<String> = v.iter().map(|x| format!("{:?}", x.values())).collect();
            parts.push(format!("{k} = [{}]", shown.join(", ")));
        }
        for (k, v) in &self.scale {
            parts.push(format!("{k} × {v:?}"));
        }
        if let Some(p) = &self.payload {
            parts.push(format!("a {} kg payload at {:?} m on the last link", p.mass, p.com));
        }
        let friction = self.friction.clone().unwrap_or_default();
        for (k, list) in friction.lists().iter().enumerate() {
            if let Some(v) = list {
                parts.push(format!("friction {} = {v:?}", FRICTION_NAMES[k]));
            }
        }
        if parts.is_empty() { "the controller's model".to_owned() } else { parts.join("; ") }
    }
}

/// One link's value of a parameter in `[plant] set`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum LinkValue {
    /// A scalar parameter (a mass, a planar arm's length, com or inertia).
    Scalar(f64),
    /// A vector parameter (a URDF arm's com, 3 numbers, or inertia, 6 numbers).
    Vector(Vec<f64>),
}

impl LinkValue {
    fn values(&self) -> Vec<f64> {
        match self {
            LinkValue::Scalar(x) => vec![*x],
            LinkValue::Vector(v) => v.clone(),
        }
    }
}

/// `[plant.payload]`: a rigid body fixed to the last link.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PayloadFile {
    /// Mass [kg], > 0.
    pub mass: f64,
    /// Its centre of mass in the last joint's frame [m]. A planar arm's last joint frame has x
    /// along the link, so there it must be `[x, 0, 0]`, x measured from the last joint.
    pub com: Vec<f64>,
    /// Inertia about its centre of mass, xx, yy, zz, xy, xz, yz [kg m²] (default: a point mass).
    /// A planar arm uses zz.
    #[serde(default)]
    pub inertia: Option<Vec<f64>>,
}

impl PayloadFile {
    /// The payload these values describe; an error names the field (`mass`, `com`, `inertia`)
    /// and what it allows.
    pub fn resolve(&self) -> Result<Payload, (String, String)> {
        if !(self.mass.is_finite() && self.mass > 0.0) {
            return Err(("mass".into(), format!("must be finite and > 0 [kg], got {}", self.mass)));
        }
        if self.com.len() != 3 || !self.com.iter().all(|x| x.is_finite()) {
            return Err(("com".into(), "must be 3 finite numbers [m], x, y, z".into()));
        }
        let inertia = match &self.inertia {
            None => [0.0; 6],
            Some(v) if v.len() == 6 && v.iter().all(|x| x.is_finite()) => core::array::from_fn(|j| v[j]),
            Some(_) => {
                return Err(("inertia".into(), "must be 6 finite numbers [kg m²], xx, yy, zz, xy, xz, yz".into()));
            }
        };
        Ok(Payload { mass: self.mass, com: core::array::from_fn(|j| self.com[j]), inertia })
    }
}

/// Per-joint friction parameters, each optional: `[plant.friction]` (a list per joint) and the
/// `--plant-friction` flag. The names are those of a study's `[friction]` table.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionParams {
    /// Stiffness σ₀ of Dahl and LuGre [N m/rad], > 0.
    pub sigma0: Option<Vec<f64>>,
    /// Viscous coefficient σ₁ [N m s/rad], >= 0.
    pub sigma1: Option<Vec<f64>>,
    /// LuGre damping σ₂ [N m s/rad], >= 0.
    pub sigma2: Option<Vec<f64>>,
    /// Coulomb level F_c [N m], > 0.
    pub fc: Option<Vec<f64>>,
    /// Stiction level F_s [N m], >= 0.
    pub fs: Option<Vec<f64>>,
    /// Stribeck velocity v_s [rad/s], > 0.
    pub vs: Option<Vec<f64>>,
}

impl FrictionParams {
    fn lists(&self) -> [&Option<Vec<f64>>; 6] {
        [&self.sigma0, &self.sigma1, &self.sigma2, &self.fc, &self.fs, &self.vs]
    }

    /// The list of the parameter named `name` (one of [`FRICTION_NAMES`]), to set it.
    pub fn list_mut(&mut self, name: &str) -> Option<&mut Option<Vec<f64>>> {
        let k = FRICTION_NAMES.iter().position(|n| *n == name)?;
        [&mut self.sigma0, &mut self.sigma1, &mut self.sigma2, &mut self.fc, &mut self.fs, &mut self.vs]
            .into_iter()
            .nth(k)
    }

    /// Check every list has `n` valid values; errors name `name` relative to this table.
    pub fn check(&self, n: usize) -> Result<(), FieldError> {
        for (k, list) in self.lists().iter().enumerate() {
            if let Some(v) = list {
                check_friction_list(FRICTION_NAMES[k], k, v, n)?;
            }
        }
        Ok(())
    }

    /// `joints` with these parameters replacing theirs.
    pub fn apply<const N: usize>(&self, joints: &mut [JointFriction; N]) {
        for (k, list) in self.lists().iter().enumerate() {
            if let Some(v) = list {
                for (j, x) in joints.iter_mut().zip(v) {
                    *friction_field(j, k) = *x;
                }
            }
        }
    }
}

/// Check one list of friction parameter `k`.
pub fn check_friction_list(name: &str, k: usize, v: &[f64], n: usize) -> Result<(), FieldError> {
    if v.len() != n {
        return Err(FieldError::new(name, format!("must list {n} values (one per joint), got {}", v.len())));
    }
    let ok = |x: f64| x.is_finite() && (x > 0.0 || (!friction_strict(k) && x == 0.0));
    if !v.iter().all(|x| ok(*x)) {
        let need = if friction_strict(k) { "> 0" } else { ">= 0" };
        return Err(FieldError::new(name, format!("values must be finite and {need}")));
    }
    Ok(())
}

/// A bad entry, with the field relative to the table it came from (`scale.mass`, `payload.com`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    /// The field, e.g. `scale.mass`.
    pub field: String,
    /// What is wrong.
    pub message: String,
}

impl FieldError {
    /// An error at `field`.
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        FieldError { field: field.into(), message: message.into() }
    }
}

/// The resolved plant: parameters before the payload, the payload, and the friction overrides.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant<P> {
    /// The parameters after `set` and `scale`.
    pub params: P,
    /// The payload on the last link, if any.
    pub payload: Option<Payload>,
    /// Friction parameters replacing the study's.
    pub friction: FrictionParams,
    /// The number of links.
    pub links: usize,
}

impl PartialEq for FrictionParams {
    fn eq(&self, other: &Self) -> bool {
        self.lists() == other.lists()
    }
}

impl<P: ParamSet> Plant<P> {
    /// The plant of `file` on an arm with nominal parameters `nominal` and `n` links.
    pub fn new(file: &PlantFile, nominal: P, n: usize) -> Result<Self, FieldError> {
        let names = P::NAMES;
        let index = |field: &str, name: &str| {
            names.iter().position(|x| *x == name).ok_or_else(|| {
                FieldError::new(
                    format!("{field}.{name}"),
                    format!("unknown parameter; this arm has {}", names.join(", ")),
                )
            })
        };
        let mut params = nominal;
        for (name, links) in &file.set {
            let field = format!("set.{name}");
            let k = index("set", name)?;
            if links.len() != n {
                return Err(FieldError::new(
                    field,
                    format!("must list {n} values (one per link), got {}", links.len()),
                ));
            }
            for (i, value) in links.iter().enumerate() {
                let v = value.values();
                let size = P::SIZES[k];
                if v.len() != size {
                    return Err(FieldError::new(
                        format!("{field}[{i}]"),
                        format!("{name} has {size} number(s) per link, got {}", v.len()),
                    ));
                }
                if !v.iter().all(|x| x.is_finite()) {
                    return Err(FieldError::new(format!("{field}[{i}]"), "values must be finite"));
                }
                params.block_mut(k, i).copy_from_slice(&v);
            }
        }
        let mut factors = vec![vec![1.0; n]; names.len()];
        for (name, v) in &file.scale {
            let field = format!("scale.{name}");
            let k = index("scale", name)?;
            if v.len() != n {
                return Err(FieldError::new(field, format!("must have {n} factors (one per link), got {}", v.len())));
            }
            if v.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
                return Err(FieldError::new(field, "factors must be finite and > 0"));
            }
            factors[k].clone_from(v);
        }
        params = params.scaled(&mut |k, i| factors[k][i]);
        check_physical(&params, n).map_err(|(k, i, m)| {
            let via = if file.set.contains_key(names[k]) { "set" } else { "scale" };
            FieldError::new(format!("{via}.{}[{i}]", names[k]), m)
        })?;
        let payload = match &file.payload {
            None => None,
            Some(p) => {
                let payload = p.resolve().map_err(|(field, m)| FieldError::new(format!("payload.{field}"), m))?;
                payload::attach_to(&params, n, &payload).map_err(|(field, m)| FieldError::new(field, m))?;
                Some(payload)
            }
        };
        let friction = file.friction.clone().unwrap_or_default();
        friction.check(n).map_err(|e| FieldError::new(format!("friction.{}", e.field), e.message))?;
        Ok(Plant { params, payload, friction, links: n })
    }

    /// The simulated parameters at the plant's own values: `params` with the payload attached.
    pub fn simulated(&self) -> Result<P, FieldError> {
        self.realise(&mut |_, _| 1.0, [1.0, 1.0])
    }

    /// The simulated parameters: `params` with `factor(parameter, link)` applied, then the
    /// payload with its mass and offset scaled by `payload_factor` (mass, com).
    pub fn realise(
        &self,
        factor: &mut dyn FnMut(usize, usize) -> f64,
        payload_factor: [f64; 2],
    ) -> Result<P, FieldError> {
        let params = self.params.scaled(factor);
        match &self.payload {
            None => Ok(params),
            Some(p) => {
                let scaled =
                    Payload { mass: p.mass * payload_factor[0], com: p.com.map(|x| x * payload_factor[1]), ..*p };
                payload::attach_to(&params, self.links, &scaled).map_err(|(field, m)| FieldError::new(field, m))
            }
        }
    }
}
