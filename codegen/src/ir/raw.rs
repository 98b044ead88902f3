//! The serde form of the IR sections that are validated into other types (`deny_unknown_fields`:
//! a misspelt key is an error, not a default).

use std::collections::BTreeMap;

use serde::Deserialize;

use super::document::{ArmInfo, Certificate, ElementType, Generator, Port, Sampling};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawIr {
    pub(super) schema_version: u32,
    pub(super) generator: Generator,
    pub(super) source: String,
    pub(super) input_hash: String,
    /// Arm IR only: the hash of the model (design/ir.py `model_hash`).
    pub(super) model_hash: Option<String>,
    pub(super) arm: Option<ArmInfo>,
    pub(super) constants: Option<RawConstants>,
    pub(super) certificate: Option<Certificate>,
    pub(super) sampling: Option<Sampling>,
    pub(super) exports: Option<Vec<RawExport>>,
    pub(super) functions: Vec<RawFunction>,
}

/// One constant of the generated module as the IR lists it.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawExport {
    pub(super) name: String,
    #[serde(rename = "type")]
    pub(super) ty: ElementType,
    pub(super) shape: Vec<usize>,
    pub(super) value: serde_json::Value,
    pub(super) doc: Vec<String>,
    pub(super) unit: String,
    #[serde(default)]
    pub(super) trait_doc: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawConstants {
    pub(super) kp: Vec<Vec<f64>>,
    pub(super) kv: Vec<Vec<f64>>,
    pub(super) q: Vec<Vec<f64>>,
    pub(super) w: Vec<Vec<f64>>,
    pub(super) r: f64,
    pub(super) p: Vec<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawFunction {
    pub(super) name: String,
    pub(super) doc: String,
    pub(super) inputs: Vec<Port>,
    pub(super) outputs: Vec<Port>,
    pub(super) benchmark: bool,
    pub(super) lanes: bool,
    pub(super) single: bool,
    pub(super) op_count: usize,
    pub(super) op_counts: BTreeMap<String, usize>,
    #[serde(default)]
    pub(super) alternatives: BTreeMap<String, usize>,
    pub(super) instructions: Vec<RawInstruction>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawInstruction {
    pub(super) op: String,
    pub(super) out: Option<usize>,
    pub(super) args: Option<Vec<usize>>,
    pub(super) input: Option<usize>,
    pub(super) output: Option<usize>,
    pub(super) nz: Option<usize>,
    pub(super) arg: Option<usize>,
    pub(super) value: Option<f64>,
}
