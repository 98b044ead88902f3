//! `import hinfgen`: the generated arms' functions on NumPy arrays, one closed-loop run, and a
//! study into its report folder, from Python.
//!
//! - `hinfgen.arm(name)` is an [`PyArm`]: `name`, `n`, `joints`, `constants`, `functions`,
//!   `param_names`, `nominal()`, `design()`, and every generated function as an attribute
//!   (`arm.mass_matrix(q)`), driven by the arm's `FUNCTIONS` table ([`call`]);
//! - `hinfgen.simulate(arm, law, ...)` runs the simulator once ([`sim`]);
//! - `hinfgen.run_study(path, out)` is `hinfgen study PATH --out OUT` ([`hinfgen::job`]).
//!
//! Errors are Python exceptions with one-line messages naming the argument: `TypeError` for a
//! wrong type, dtype or argument list, `ValueError` for a wrong shape, a non-finite value, an
//! unknown arm or parameter, or a study's or run's error (the CLI's message).

mod arms;
mod call;
mod sim;
mod sweep;
mod timing;

use std::path::PathBuf;

use numpy::{PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyAttributeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use arms::{ArmInfo, Constant};

/// One generated arm (`hinfgen.arm(name)`).
#[pyclass(frozen, module = "hinfgen", name = "Arm")]
struct PyArm {
    info: &'static ArmInfo,
}

/// One generated function of an arm, bound to it (`arm.mass_matrix`).
#[pyclass(frozen, module = "hinfgen", name = "Function")]
struct PyFunction {
    info: &'static ArmInfo,
    index: usize,
}

fn constant(py: Python<'_>, c: &Constant) -> PyResult<Py<PyAny>> {
    Ok(match c {
        Constant::Float(x) => x.into_pyobject(py)?.into_any().unbind(),
        Constant::Int(x) => x.into_pyobject(py)?.into_any().unbind(),
        Constant::Bool(x) => x.into_pyobject(py)?.to_owned().into_any().unbind(),
        Constant::Text(x) => x.into_pyobject(py)?.into_any().unbind(),
        Constant::Names(x) => PyList::new(py, x)?.into_any().unbind(),
        Constant::Vector(x) => numpy::PyArray1::from_slice(py, x).into_any().unbind(),
        Constant::Matrix(x) => numpy::PyArray2::from_vec2(py, x)?.into_any().unbind(),
        Constant::Table(entries) => {
            let d = PyDict::new(py);
            for (name, c) in entries {
                d.set_item(name, constant(py, c)?)?;
            }
            d.into_any().unbind()
        }
    })
}

/// A flat column-major (n × k) parameter as the NumPy array users write: (n,) or (n, k).
fn param_array<'py>(py: Python<'py>, flat: &[f64], n: usize, size: usize) -> PyResult<Bound<'py, PyAny>> {
    if size == 1 {
        return Ok(numpy::PyArray1::from_slice(py, flat).into_any());
    }
    let rows: Vec<Vec<f64>> = (0..n).map(|i| (0..size).map(|j| flat[j * n + i]).collect()).collect();
    Ok(numpy::PyArray2::from_vec2(py, &rows)?.into_any())
}

#[pymethods]
impl PyArm {
    /// The arm's name.
    #[getter]
    fn name(&self) -> &'static str {
        self.info.name
    }

    /// The number of joints.
    #[getter]
    fn n(&self) -> usize {
        self.info.n
    }

    /// The joints' names, base to tip.
    #[getter]
    fn joints(&self) -> Vec<&'static str> {
        self.info.joints.clone()
    }

    /// The names of the generated functions, in the arm's table order.
    #[getter]
    fn functions(&self) -> Vec<&'static str> {
        self.info.functions.iter().map(|f| f.name).collect()
    }

    /// The names of the physical parameters the `*_param` functions take in `params`.
    #[getter]
    fn param_names(&self) -> Vec<&'static str> {
        self.info.param_names.to_vec()
    }

    /// The arm's constants: a fresh dict of floats, ints, strings, lists and NumPy arrays.
    #[getter]
    fn constants<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, c) in &self.info.constants {
            d.set_item(name, constant(py, c)?)?;
        }
        Ok(d)
    }

    /// The nominal parameters as a dict of arrays, (n,) or (n, k) each: the `params` the
    /// `*_param` twins default to.
    fn nominal<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for ((name, flat), size) in self.info.param_names.iter().zip(&self.info.nominal).zip(self.info.param_sizes) {
            d.set_item(name, param_array(py, flat, self.info.n, *size)?)?;
        }
        Ok(d)
    }

    /// The designed controller, the laws' defaults: kp, kv, p21, p22 as (n, n) arrays, r a float.
    fn design<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, flat) in arms::DESIGN_NAMES.iter().zip(&self.info.design) {
            if flat.len() == 1 {
                d.set_item(name, flat[0])?;
            } else {
                let a = numpy::PyArray1::from_slice(py, flat).reshape([self.info.n, self.info.n])?;
                // Flat column-major: the transpose of the row-major reading.
                d.set_item(name, a.call_method0("transpose")?.call_method0("copy")?)?;
            }
        }
        Ok(d)
    }

    fn __getattr__(&self, name: &str) -> PyResult<PyFunction> {
        match self.info.function(name) {
            Some((index, _)) => Ok(PyFunction { info: self.info, index }),
            None => Err(PyAttributeError::new_err(format!(
                "arm {}: no attribute {name:?}; its functions are {}",
                self.info.name,
                self.functions().join(", ")
            ))),
        }
    }

    fn __dir__(&self) -> Vec<&'static str> {
        let mut names = vec!["name", "n", "joints", "constants", "functions", "param_names", "nominal", "design"];
        names.extend(self.functions());
        names
    }

    fn __repr__(&self) -> String {
        format!("hinfgen.arm({:?})", self.info.name)
    }
}

#[pymethods]
impl PyFunction {
    /// The function's name.
    #[getter]
    fn name(&self) -> &'static str {
        self.info.functions[self.index].name
    }

    /// Its inputs' names, in order (signals, then the design or the parameters).
    #[getter]
    fn inputs(&self) -> Vec<&'static str> {
        self.info.functions[self.index].inputs.to_vec()
    }

    /// Its outputs' names, in order: one, or (qdd, tau, u) for a closed-loop function, which
    /// returns them as a tuple.
    #[getter]
    fn outputs(&self) -> Vec<&'static str> {
        self.info.functions[self.index].outputs.to_vec()
    }

    #[pyo3(signature = (*args, **kwargs))]
    fn __call__(
        &self,
        py: Python<'_>,
        args: &Bound<'_, PyTuple>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Py<PyAny>> {
        call::call(py, self.info, self.info.functions[self.index], args, kwargs)
    }

    fn __repr__(&self) -> String {
        let f = self.info.functions[self.index];
        format!("<hinfgen function {}.{}({})>", self.info.name, f.name, f.inputs.join(", "))
    }
}

/// The arm called `name` (`arms()` lists them); ValueError naming the known arms otherwise.
#[pyfunction]
fn arm(name: &str) -> PyResult<PyArm> {
    arms::find(name).map(|(_, info)| PyArm { info }).map_err(PyValueError::new_err)
}

/// The compiled arms' names.
#[pyfunction]
#[pyo3(name = "arms")]
fn arm_names() -> Vec<&'static str> {
    arms::arms().iter().map(|a| a.name).collect()
}

/// The arm an argument names: an `Arm` or its name.
fn arm_of(x: &Bound<'_, PyAny>) -> PyResult<&'static ArmInfo> {
    if let Ok(a) = x.cast::<PyArm>() {
        return Ok(a.get().info);
    }
    let name: String = x
        .extract()
        .map_err(|_| PyTypeError::new_err("arm: must be an arm name (str) or hinfgen.arm(...)".to_owned()))?;
    arms::find(&name).map(|(_, info)| info).map_err(PyValueError::new_err)
}

/// A vector argument of `simulate`: None, or n finite numbers.
fn opt_vector(py: Python<'_>, x: Option<&Bound<'_, PyAny>>, what: &str, n: usize) -> PyResult<Option<Vec<f64>>> {
    let Some(x) = x.filter(|x| !x.is_none()) else {
        return Ok(None);
    };
    let a = call::float_array(py, x, what)?;
    let arg = call::arg(&a, &[n], what, false)?;
    let shape = a.shape().to_vec();
    if shape.len() != 1 {
        return Err(PyValueError::new_err(format!("{what}: must have shape ({n},), got {}", call::shape_text(&shape))));
    }
    Ok(Some(arg.values().to_vec()))
}

fn opt_float(x: Option<f64>, what: &str) -> PyResult<Option<f64>> {
    match x {
        Some(v) if !v.is_finite() => Err(PyValueError::new_err(format!("{what}: must be finite, got {v}"))),
        _ => Ok(x),
    }
}

/// One closed-loop run; see the module's stub for the arguments. Returns a dict of NumPy
/// arrays: `t` (S,), `q`, `qd`, `q_ref`, `e`, `ed`, `tau`, `u`, `w` (S, n), and `metrics`.
#[pyfunction]
#[pyo3(signature = (arm, law = "hinf", *, r = None, trajectory = "cubic", q0 = None, qf = None, tf = 1.0,
    horizon = 2.0, step = 1e-4, integrator = "rk4", control_period = None, td = None, effort = None,
    initial_error = None, params = None))]
#[allow(clippy::too_many_arguments)]
fn simulate<'py>(
    py: Python<'py>,
    arm: &Bound<'py, PyAny>,
    law: &str,
    r: Option<f64>,
    trajectory: &str,
    q0: Option<&Bound<'py, PyAny>>,
    qf: Option<&Bound<'py, PyAny>>,
    tf: f64,
    horizon: f64,
    step: f64,
    integrator: &str,
    control_period: Option<f64>,
    td: Option<&Bound<'py, PyAny>>,
    effort: Option<&Bound<'py, PyAny>>,
    initial_error: Option<&Bound<'py, PyAny>>,
    params: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let info = arm_of(arm)?;
    let n = info.n;
    let mut plant: Vec<Option<Vec<f64>>> = vec![None; info.param_names.len()];
    if let Some(p) = params.filter(|p| !p.is_none()) {
        let dict = p.cast::<PyDict>().map_err(|_| {
            PyTypeError::new_err(format!(
                "params: must be a dict of some of {} (the rest nominal)",
                info.param_names.join(", ")
            ))
        })?;
        for (key, value) in dict.iter() {
            let key: String =
                key.extract().map_err(|_| PyTypeError::new_err("params: keys must be strings".to_owned()))?;
            let Some(k) = info.param_names.iter().position(|p| *p == key) else {
                return Err(PyValueError::new_err(format!(
                    "params: unknown parameter {key:?}; the arm's parameters are {}",
                    info.param_names.join(", ")
                )));
            };
            let what = format!("params[{key:?}]");
            let size = info.param_sizes[k];
            let core = if size == 1 { vec![n] } else { vec![n, size] };
            let a = call::float_array(py, &value, &what)?;
            if a.shape().to_vec() != core {
                return Err(PyValueError::new_err(format!(
                    "{what}: must have shape {}, got {}",
                    call::shape_text(&core),
                    call::shape_text(a.shape())
                )));
            }
            plant[k] = Some(call::arg(&a, &core, &what, false)?.values().to_vec());
        }
    }
    let req = sim::Request {
        law: law.to_owned(),
        r: opt_float(r, "r")?,
        trajectory: trajectory.to_owned(),
        q0: opt_vector(py, q0, "q0", n)?,
        qf: opt_vector(py, qf, "qf", n)?,
        tf,
        horizon,
        step,
        integrator: integrator.to_owned(),
        control_period: opt_float(control_period, "control_period")?,
        td: opt_vector(py, td, "td", n)?,
        effort: opt_vector(py, effort, "effort", n)?,
        initial_error: opt_vector(py, initial_error, "initial_error", n)?,
        plant,
    };
    let simulate = info.simulate;
    let out = py.detach(|| simulate(&req)).map_err(PyValueError::new_err)?;
    let d = PyDict::new(py);
    d.set_item("t", numpy::PyArray1::from_vec(py, out.t))?;
    let samples = d.get_item("t")?.map_or(0, |t| t.len().unwrap_or(0));
    for (name, values) in out.series {
        d.set_item(name, numpy::PyArray1::from_vec(py, values).reshape([samples, out.n])?)?;
    }
    let m = PyDict::new(py);
    for (name, values) in out.metrics {
        m.set_item(name, numpy::PyArray1::from_vec(py, values))?;
    }
    for (name, value) in out.scalars {
        m.set_item(name, value)?;
    }
    d.set_item("metrics", m)?;
    Ok(d)
}

/// `hinfgen study PATH --out OUT`: run the study file and write its report folder, through
/// the CLI's own library call. Returns the summary lines the CLI prints. `ir` is the CLI's
/// `--ir`, `battery = False` its `--no-battery`, `uncertainty = False` its
/// `--no-uncertainty`, `samples` its `--samples`.
#[pyfunction]
#[pyo3(signature = (path, out = PathBuf::from("report"), *, ir = PathBuf::from("design/ir"), battery = true,
    uncertainty = true, samples = None))]
fn run_study(
    py: Python<'_>,
    path: PathBuf,
    out: PathBuf,
    ir: PathBuf,
    battery: bool,
    uncertainty: bool,
    samples: Option<usize>,
) -> PyResult<Vec<String>> {
    let options = hinfgen::study::RunOptions { battery, uncertainty, samples, worst_case: true };
    py.detach(move || hinfgen::job::run_study_to_folder(&path, &ir, &out, &options, &hinfgen::study::Quiet))
        .map_err(PyValueError::new_err)
}

/// The sweep of study `path` (with `samples` instead of the file's): a dict of its `arm`, `n`,
/// `samples`, `runs` (controller/case pairs) and `model_hash`; a `ValueError` for a study
/// without `[uncertainty]`. For `hinfgen.sweep`.
#[pyfunction]
#[pyo3(signature = (path, *, ir = PathBuf::from("design/ir"), samples = None))]
fn sweep_plan<'py>(
    py: Python<'py>,
    path: PathBuf,
    ir: PathBuf,
    samples: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let options = hinfgen::study::RunOptions { battery: false, uncertainty: true, samples, worst_case: true };
    let plan = py.detach(move || hinfgen::job::sweep_plan(&path, &ir, &options)).map_err(PyValueError::new_err)?;
    let d = PyDict::new(py);
    d.set_item("arm", plan.arm)?;
    d.set_item("n", plan.n)?;
    d.set_item("samples", plan.samples)?;
    d.set_item("runs", plan.runs)?;
    d.set_item("model_hash", plan.model_hash)?;
    Ok(d)
}

/// Samples `start..stop` of study `path`'s sweep on `threads` threads, with the GIL released: a
/// dict of `start`, `max_e` and `l2_e` ((samples, runs, n) float64, NaN where a run failed),
/// `saturated` ((samples, runs) bool) and `failures` (a list of (sample, run, message)). For
/// `hinfgen.sweep`'s workers.
#[pyfunction]
#[pyo3(signature = (path, start, stop, *, ir = PathBuf::from("design/ir"), samples = None, threads = 1))]
fn sweep_shard<'py>(
    py: Python<'py>,
    path: PathBuf,
    start: usize,
    stop: usize,
    ir: PathBuf,
    samples: Option<usize>,
    threads: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let options = hinfgen::study::RunOptions { battery: false, uncertainty: true, samples, worst_case: true };
    let f = py
        .detach(move || hinfgen::job::sweep_shard(&path, &ir, &options, start, stop, threads))
        .map_err(PyValueError::new_err)?;
    let d = PyDict::new(py);
    d.set_item("start", f.start)?;
    d.set_item("max_e", numpy::PyArray1::from_vec(py, f.max_e).reshape([f.samples, f.runs, f.n])?)?;
    d.set_item("l2_e", numpy::PyArray1::from_vec(py, f.l2_e).reshape([f.samples, f.runs, f.n])?)?;
    d.set_item("saturated", numpy::PyArray1::from_vec(py, f.saturated).reshape([f.samples, f.runs])?)?;
    d.set_item("failures", f.failures)?;
    Ok(d)
}

/// `run_study` with the sweep's outcomes given: `max_e`, `l2_e` ((samples, runs, n)),
/// `saturated` ((samples, runs)) and `failures` of every sample, as `sweep_shard` returns them
/// merged. The report is the one `run_study` writes when it runs the sweep itself.
#[pyfunction]
#[pyo3(signature = (path, out, max_e, l2_e, saturated, failures, *, ir = PathBuf::from("design/ir"), battery = true,
    samples = None))]
#[allow(clippy::too_many_arguments)]
fn report_sweep(
    py: Python<'_>,
    path: PathBuf,
    out: PathBuf,
    max_e: &Bound<'_, PyAny>,
    l2_e: &Bound<'_, PyAny>,
    saturated: &Bound<'_, PyAny>,
    failures: Vec<(usize, usize, String)>,
    ir: PathBuf,
    battery: bool,
    samples: Option<usize>,
) -> PyResult<Vec<String>> {
    let max_e = max_e.cast::<numpy::PyArray3<f64>>()?.readonly();
    let l2_e = l2_e.cast::<numpy::PyArray3<f64>>()?.readonly();
    let saturated = saturated.cast::<numpy::PyArray2<bool>>()?.readonly();
    let shape = max_e.shape().to_vec();
    if l2_e.shape() != shape.as_slice() || saturated.shape() != &shape[..2] {
        return Err(PyValueError::new_err(format!(
            "report_sweep: max_e, l2_e and saturated must have shapes (S, R, n), (S, R, n) and (S, R), got {:?}, {:?} \
             and {:?}",
            shape,
            l2_e.shape(),
            saturated.shape()
        )));
    }
    let given = hinfgen::job::FlatOutcomes {
        start: 0,
        samples: shape[0],
        runs: shape[1],
        n: shape[2],
        max_e: max_e.as_array().iter().copied().collect(),
        l2_e: l2_e.as_array().iter().copied().collect(),
        saturated: saturated.as_array().iter().copied().collect(),
        failures,
    };
    let options = hinfgen::study::RunOptions { battery, uncertainty: true, samples, worst_case: true };
    py.detach(move || {
        hinfgen::job::run_study_with_outcomes_to_folder(&path, &ir, &out, &options, &hinfgen::study::Quiet, &given)
    })
    .map_err(PyValueError::new_err)
}

/// A list of rows as a 2-D float64 array.
fn matrix<'py>(py: Python<'py>, m: &[Vec<f64>]) -> PyResult<Bound<'py, PyAny>> {
    let cols = m.first().map_or(0, Vec::len);
    Ok(numpy::PyArray1::from_iter(py, m.iter().flatten().copied()).reshape([m.len(), cols])?.into_any())
}

/// Complex numbers from (re, im) pairs, as a complex128 array.
fn complexes<'py>(py: Python<'py>, z: &[(f64, f64)]) -> Bound<'py, PyAny> {
    numpy::PyArray1::from_iter(py, z.iter().map(|(re, im)| numpy::Complex64::new(*re, *im))).into_any()
}

/// Loop margins as a dict of arrays, one entry per joint.
fn margins_dict<'py>(py: Python<'py>, m: &[hinfgen::job::MarginsFlat]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let names = ["alpha", "gain_low", "gain_high", "phase_deg", "omega", "classical_phase_deg", "crossover"];
    for (k, name) in names.iter().enumerate() {
        d.set_item(*name, numpy::PyArray1::from_iter(py, m.iter().map(|x| x[k])))?;
    }
    Ok(d)
}

/// The frozen-configuration linear analysis of study `path` (what its report's section "Linear
/// analysis at frozen configurations" shows): a list with one dict per controller and plant
/// (`controller`, `plant` ("nominal" or "plant"), `gamma`, `generated`, `dt`, `omega`,
/// `points`); each point a dict of `t`, `q`, the plant's `a`, `b`, the feedback `k`, `w`,
/// `ku`, `r`, `poles`, `weighted_error` and `performance` ((norm, ω)), `sigma` (over `omega`),
/// `margins` (a dict of per-joint arrays) and, under `control_period`, `sampled` (`phi`,
/// `gamma`, `poles`, `margins`).
#[pyfunction]
#[pyo3(signature = (path, *, ir = PathBuf::from("design/ir")))]
fn frozen_analysis<'py>(py: Python<'py>, path: PathBuf, ir: PathBuf) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let all = py.detach(move || hinfgen::job::frozen_analysis(&path, &ir)).map_err(PyValueError::new_err)?;
    let mut out = Vec::new();
    for f in &all {
        let d = PyDict::new(py);
        d.set_item("controller", &f.controller)?;
        d.set_item("plant", &f.plant)?;
        d.set_item("gamma", f.gamma)?;
        d.set_item("generated", f.generated)?;
        d.set_item("dt", f.dt)?;
        d.set_item("omega", numpy::PyArray1::from_slice(py, &f.omega))?;
        let mut points = Vec::new();
        for p in &f.points {
            let e = PyDict::new(py);
            e.set_item("t", p.t)?;
            e.set_item("q", numpy::PyArray1::from_slice(py, &p.q))?;
            for (name, m) in [("a", &p.a), ("b", &p.b), ("k", &p.k), ("w", &p.w), ("ku", &p.ku)] {
                e.set_item(name, matrix(py, m)?)?;
            }
            e.set_item("r", p.r)?;
            e.set_item("poles", complexes(py, &p.poles))?;
            e.set_item("weighted_error", p.weighted_error)?;
            e.set_item("performance", p.performance)?;
            e.set_item("sigma", numpy::PyArray1::from_slice(py, &p.sigma))?;
            e.set_item("margins", margins_dict(py, &p.margins)?)?;
            if let Some(sampled) = &p.sampled {
                let s = PyDict::new(py);
                s.set_item("phi", matrix(py, &sampled.phi)?)?;
                s.set_item("gamma", matrix(py, &sampled.gamma)?)?;
                s.set_item("poles", complexes(py, &sampled.poles))?;
                s.set_item("margins", margins_dict(py, &sampled.margins)?)?;
                e.set_item("sampled", s)?;
            }
            points.push(e);
        }
        d.set_item("points", points)?;
        out.push(d);
    }
    Ok(out)
}

/// The Rust ns per call of `arm`'s `function` ("mass_matrix" or "forward_dynamics") over the
/// states of `q`, `qd`, `tau` ((S, n) each), called directly in a Rust loop, once per round:
/// the baseline of `make bench-python`.
#[pyfunction]
#[pyo3(signature = (arm, function, q, qd, tau, rounds = 5))]
fn time_rust(
    py: Python<'_>,
    arm: &Bound<'_, PyAny>,
    function: &str,
    q: &Bound<'_, PyAny>,
    qd: &Bound<'_, PyAny>,
    tau: &Bound<'_, PyAny>,
    rounds: usize,
) -> PyResult<Vec<f64>> {
    let info = arm_of(arm)?;
    let core = [info.n];
    let (q, qd, tau) =
        (call::float_array(py, q, "q")?, call::float_array(py, qd, "qd")?, call::float_array(py, tau, "tau")?);
    let (q, qd, tau) =
        (call::arg(&q, &core, "q", false)?, call::arg(&qd, &core, "qd", false)?, call::arg(&tau, &core, "tau", false)?);
    let (q, qd, tau) = (q.values(), qd.values(), tau.values());
    let time = info.time_native;
    py.detach(|| time(function, q, qd, tau, rounds)).map_err(PyValueError::new_err)
}

/// hinfgen's generated arms from Python: `arm(name)` (every generated function on NumPy arrays,
/// batched), `arms()`, `simulate(arm, law, ...)`, `run_study(path, out)`; see hinfgen.pyi.
#[pymodule]
#[pyo3(name = "hinfgen")]
fn hinfgen_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyArm>()?;
    m.add_class::<PyFunction>()?;
    m.add_function(wrap_pyfunction!(arm, m)?)?;
    m.add_function(wrap_pyfunction!(arm_names, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(run_study, m)?)?;
    m.add_function(wrap_pyfunction!(time_rust, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_plan, m)?)?;
    m.add_function(wrap_pyfunction!(sweep_shard, m)?)?;
    m.add_function(wrap_pyfunction!(report_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(frozen_analysis, m)?)?;
    sweep::add(m)?;
    Ok(())
}
