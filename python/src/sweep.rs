//! `hinfgen.sweep`: a study's Monte Carlo sweep in shards on a Ray cluster. Ray is a Python
//! library, so the driver is Python (`sweep.py`, embedded here and run when the extension is
//! imported, as the submodule `hinfgen._sweep`); its workers call `sweep_shard`, the Rust sweep
//! of a range of samples, and the driver merges the shards through `report_sweep` into the report
//! `run_study` writes.

use std::ffi::CString;

use pyo3::prelude::*;

/// The driver's source.
const SOURCE: &str = include_str!("sweep.py");

/// Run the driver's source as `hinfgen._sweep` and export its `sweep` from `m`. The submodule is
/// registered in `sys.modules`, so that Ray's workers find the shard task by its module's name.
pub(crate) fn add(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let code = CString::new(SOURCE)?;
    let module = PyModule::from_code(py, &code, c"hinfgen/_sweep.py", c"hinfgen._sweep")?;
    py.import("sys")?.getattr("modules")?.set_item("hinfgen._sweep", &module)?;
    m.add("_sweep", &module)?;
    m.add("sweep", module.getattr("sweep")?)?;
    Ok(())
}
