//! The study's errors: a bad file, a bad field or a failed run, naming the file and the field.

use hinfgen_sim::SimError;

/// A bad study file or a failed run, with the file and the field.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Read {
        /// The study file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not valid TOML or does not match [`crate::StudyFile`].
    #[error("{path}: {message}")]
    Parse {
        /// The study file.
        path: String,
        /// The parser's message, on one line.
        message: String,
    },
    /// A field has a bad value.
    #[error("{path}: {field}: {message}")]
    Field {
        /// The study file.
        path: String,
        /// The field's dotted path, e.g. `trajectory.q0_deg`.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A run stopped early.
    #[error("{path}: run {run}: {source}")]
    Run {
        /// The study file.
        path: String,
        /// The run, as `controller/case`.
        run: String,
        /// Why the simulation stopped.
        source: Box<SimError>,
    },
    /// A run of the H∞ battery stopped early.
    #[error("{path}: {source}")]
    Battery {
        /// The study file.
        path: String,
        /// The run that stopped, by law and signal.
        source: BatteryError,
    },
}

/// A run of the battery that stopped early, named by its law and its disturbance signal.
#[derive(Debug, thiserror::Error)]
#[error("H∞ battery, law {law}, signal {signal}: {source}")]
pub struct BatteryError {
    /// The law's label, as `Law::label` gives it.
    pub law: String,
    /// The disturbance signal, e.g. "sinusoid 3 Hz".
    pub signal: String,
    /// Why the simulation stopped.
    #[source]
    pub source: Box<SimError>,
}
