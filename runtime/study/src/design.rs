//! The controller design of an arm, read from its IR (design/ir/<arm>.json): the gains, P, r,
//! W, Q, β* and the longest stable control period that design/ derived from the arm file. The
//! laws take the design at run time, so a changed `[controller]` or `[hinf]` needs only a
//! derivation; a changed model (masses, URDF, joints) needs compiled code, and an IR whose
//! model is not the one this program was built from is refused.

use std::path::Path;

use hinfgen_sim::{Arm, ControllerDesign, Design, DesignSource};
use serde_json::Value;

/// Why an arm's design cannot be read from its IR; each names the IR file.
#[derive(Debug, thiserror::Error)]
pub enum DesignError {
    /// The IR file could not be read.
    #[error(
        "{path}: cannot read the arm's IR ({source}); run `make design`, or pass --ir with the folder that holds it"
    )]
    Read {
        /// The IR file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The IR directory holds an unfinished commit.
    #[error("{dir}: holds an interrupted commit (.commit/); run `make design` to complete it")]
    Interrupted {
        /// The IR directory.
        dir: String,
    },
    /// The IR file is not an arm IR of the shape design/ writes.
    #[error("{path}: {field}: {message}; run `make design`")]
    Malformed {
        /// The IR file.
        path: String,
        /// The missing or malformed field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The IR's model is not the compiled one.
    #[error(
        "{path}: the arm's model (hash {ir}) is not the one this hinfgen was built from (hash {compiled}): \
         the masses, joints or URDF changed; run `make build` to compile the new model"
    )]
    StaleModel {
        /// The IR file.
        path: String,
        /// The first 16 digits of the IR's model hash.
        ir: String,
        /// The first 16 digits of the compiled arm's.
        compiled: String,
    },
}

/// The design of arm `A` in IR directory `dir` (the file `<dir>/<A::NAME>.json`).
pub fn read_design<A: Arm<N>, const N: usize>(dir: &Path) -> Result<ControllerDesign<N>, DesignError> {
    if dir.join(".commit").exists() {
        return Err(DesignError::Interrupted { dir: dir.display().to_string() });
    }
    let file = dir.join(format!("{}.json", A::NAME));
    let path = file.display().to_string();
    let text = std::fs::read_to_string(&file).map_err(|source| DesignError::Read { path: path.clone(), source })?;
    let doc: Value = serde_json::from_str(&text).map_err(|e| DesignError::Malformed {
        path: path.clone(),
        field: "(document)".to_owned(),
        message: format!("not JSON ({e})"),
    })?;
    let bad = |field: &str, message: &str| DesignError::Malformed {
        path: path.clone(),
        field: field.to_owned(),
        message: message.to_owned(),
    };
    let text_at = |field: &str| -> Result<String, DesignError> {
        doc.pointer(&pointer(field)).and_then(Value::as_str).map(str::to_owned).ok_or_else(|| bad(field, "missing"))
    };
    let model_hash = text_at("model_hash")?;
    if model_hash != A::MODEL_HASH {
        return Err(DesignError::StaleModel {
            path: path.clone(),
            ir: model_hash.chars().take(16).collect(),
            compiled: A::MODEL_HASH.chars().take(16).collect(),
        });
    }
    let number = |field: &str| -> Result<f64, DesignError> {
        doc.pointer(&pointer(field)).and_then(Value::as_f64).ok_or_else(|| bad(field, "missing or not a number"))
    };
    let rows = |field: &str, size: usize| -> Result<Vec<Vec<f64>>, DesignError> {
        let shape = format!("must be {size} rows of {size} numbers");
        let m = doc.pointer(&pointer(field)).and_then(Value::as_array).ok_or_else(|| bad(field, &shape))?;
        let out: Option<Vec<Vec<f64>>> = m
            .iter()
            .map(|row| row.as_array().filter(|r| r.len() == size)?.iter().map(Value::as_f64).collect())
            .collect();
        out.filter(|m| m.len() == size).ok_or_else(|| bad(field, &shape))
    };
    let configuration = |field: &str| -> Result<[f64; N], DesignError> {
        doc.pointer(&pointer(field))
            .and_then(Value::as_array)
            .filter(|v| v.len() == N)
            .and_then(|v| v.iter().map(Value::as_f64).collect::<Option<Vec<f64>>>())
            .map(|v| core::array::from_fn(|i| v[i]))
            .ok_or_else(|| bad(field, &format!("must be {N} numbers")))
    };
    let square = |m: &[Vec<f64>], i0: usize, j0: usize| -> [[f64; N]; N] {
        core::array::from_fn(|i| core::array::from_fn(|j| m[i0 + i][j0 + j]))
    };
    let (kp, kv, p) = (rows("constants.kp", N)?, rows("constants.kv", N)?, rows("constants.p", 2 * N)?);
    let gains = Design {
        kp: square(&kp, 0, 0),
        kv: square(&kv, 0, 0),
        p21: square(&p, N, 0),
        p22: square(&p, N, N),
        r: number("constants.r")?,
    };
    Ok(ControllerDesign {
        gains,
        w: rows("constants.w", 2 * N)?,
        q: Some(rows("constants.q", 2 * N)?),
        p: Some(p),
        beta_star: number("certificate.beta_star")?,
        maximiser: configuration("certificate.maximiser")?.to_vec(),
        max_control_period: number("sampling.max_period")?,
        fast_at: vec![configuration("sampling.fastest_at")?, configuration("sampling.max_period_at")?],
        payload: None,
        source: DesignSource::Ir {
            path: path.clone(),
            input_hash: text_at("input_hash")?,
            model_hash,
            urdf_sha256: doc.pointer("/arm/urdf/sha256").and_then(Value::as_str).map(str::to_owned),
        },
    })
}

/// A dotted field as a JSON pointer: `constants.kp` → `/constants/kp`.
fn pointer(field: &str) -> String {
    field.split('.').fold(String::new(), |acc, part| acc + "/" + part)
}
