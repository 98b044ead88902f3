//! Calling a generated function from Python: NumPy arguments → checked flat inputs → the
//! function's [`Function::call`] once per state, with the GIL released → a NumPy result.
//!
//! Every argument has a core shape (a scalar `()`, a vector `(n,)`, a matrix `(n, n)` or a
//! parameter block `(n, k)`), optionally after leading batch dimensions. The arguments that
//! have batch dimensions must all have the same ones; an argument without them is used for
//! every state. The result has the batch dimensions, then the output's core shape.

use std::borrow::Cow;

use numpy::{PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use hinfgen_generated::Function;

use crate::arms::{ArmInfo, DESIGN_NAMES};

/// The most inputs a generated function has (a closed-loop function's signals, design and
/// parameters), for the stack array of slices the loop passes.
const MAX_INPUTS: usize = 24;

/// What an input of a generated function is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A signal (q, qd, τ, a reference, an error): positional or by name, required.
    Signal,
    /// A field of the controller design (`DESIGN_NAMES[i]`): keyword, defaults to the arm's.
    Design(usize),
    /// A physical parameter (`param_names[i]`): a key of the `params` dict, defaults to the
    /// nominal value.
    Param(usize),
}

/// The role of input `name` of function `f` of arm `a`: the physical parameters are inputs of
/// the `_param` twins and of the closed-loop functions only (the others hold them as constants).
pub fn role(a: &ArmInfo, name: &str) -> Role {
    if let Some(i) = a.param_names.iter().position(|p| *p == name) {
        return Role::Param(i);
    }
    match DESIGN_NAMES.iter().position(|d| *d == name) {
        Some(i) => Role::Design(i),
        None => Role::Signal,
    }
}

/// The core shape of a flat input or output of `len` values of an arm with `n` joints.
pub fn core_shape(len: usize, n: usize, name: &str) -> Vec<usize> {
    if len == 1 && (n != 1 || name == "r") {
        vec![]
    } else if len == n {
        vec![n]
    } else {
        vec![n, len / n]
    }
}

/// `(7,)`, `(7, 3)`, `()`: a shape as Python prints it.
pub fn shape_text(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => format!("({})", shape.iter().map(usize::to_string).collect::<Vec<_>>().join(", ")),
    }
}

/// `x` as a C-contiguous float64 array: float64 as it is, other real dtypes (ints, float32,
/// float16) converted, which is exact; anything else (bool, complex, object, text) refused.
pub fn float_array<'py>(py: Python<'py>, x: &Bound<'py, PyAny>, what: &str) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    if let Ok(a) = x.cast::<PyArrayDyn<f64>>()
        && a.is_c_contiguous()
    {
        return Ok(a.readonly());
    }
    let np = py.import("numpy")?;
    let a = np.call_method1("asarray", (x,)).map_err(|e| {
        PyTypeError::new_err(format!("{what}: must be an array of real numbers, got {}: {e}", type_name(x)))
    })?;
    let dtype = a.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    let size: usize = dtype.getattr("itemsize")?.extract()?;
    let exact = match kind.as_str() {
        "f" => size <= 8,
        "i" | "u" => true,
        _ => false,
    };
    if !exact {
        let name: String = dtype.getattr("name")?.extract()?;
        return Err(PyTypeError::new_err(format!(
            "{what}: must be real numbers (float64; int and float32 arrays are converted), got dtype {name}"
        )));
    }
    if kind != "f" {
        // An integer beyond 2^53 has no exact float64.
        let big: bool = np
            .call_method1("any", (np.call_method1("abs", (&a,))?.call_method1("__gt__", (1u64 << 53,))?,))?
            .extract()?;
        if big {
            return Err(PyValueError::new_err(format!(
                "{what}: integers must be at most 2^53 in magnitude to convert exactly to float64"
            )));
        }
    }
    // asarray, not ascontiguousarray, which makes a 0-d array 1-d.
    let kwargs = pyo3::types::PyDict::new(py);
    kwargs.set_item("dtype", "float64")?;
    kwargs.set_item("order", "C")?;
    let a = np.call_method("asarray", (a,), Some(&kwargs))?;
    Ok(a.cast_into::<PyArrayDyn<f64>>().map_err(PyErr::from)?.readonly())
}

fn type_name(x: &Bound<'_, PyAny>) -> String {
    x.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".to_owned())
}

/// One checked argument: its batch dimensions and its values, state after state, each state's
/// values flat and column-major as [`Function::call`] takes them.
pub struct Arg<'a> {
    batch: Vec<usize>,
    data: Cow<'a, [f64]>,
}

/// Check `a` against the core shape `core` (what for the messages) and lay it out flat.
pub fn arg<'a>(a: &'a PyReadonlyArrayDyn<'_, f64>, core: &[usize], what: &str, limit: bool) -> PyResult<Arg<'a>> {
    let shape = a.shape();
    let k = core.len();
    if shape.len() < k || shape[shape.len() - k..] != *core {
        let allowed = if core.is_empty() {
            "a number, or an array of numbers (one per state)".to_owned()
        } else {
            format!(
                "shape {} or (..., {})",
                shape_text(core),
                core.iter().map(usize::to_string).collect::<Vec<_>>().join(", ")
            )
        };
        return Err(PyValueError::new_err(format!("{what}: must have {allowed}, got shape {}", shape_text(shape))));
    }
    let values = a.as_slice().map_err(|e| PyValueError::new_err(format!("{what}: {e}")))?;
    // A limit (a joint's effort) may be +inf: no limit.
    let allowed = |v: &f64| v.is_finite() || (limit && *v == f64::INFINITY);
    if let Some(i) = values.iter().position(|v| !allowed(v)) {
        let mut index = Vec::with_capacity(shape.len());
        let mut rest = i;
        for d in shape.iter().rev() {
            index.push(rest % d);
            rest /= d;
        }
        index.reverse();
        return Err(PyValueError::new_err(format!(
            "{what}: value at index {} is {}; values must be finite{}",
            shape_text(&index),
            values[i],
            if limit { " or inf (no limit)" } else { "" }
        )));
    }
    let batch = shape[..shape.len() - k].to_vec();
    let data = match core {
        [r, c] => {
            // Row-major (r, c) blocks → column-major, state by state.
            let len = r * c;
            let mut flat = vec![0.0; values.len()];
            for (src, dst) in values.chunks_exact(len).zip(flat.chunks_exact_mut(len)) {
                for i in 0..*r {
                    for j in 0..*c {
                        dst[j * r + i] = src[i * c + j];
                    }
                }
            }
            Cow::Owned(flat)
        }
        _ => Cow::Borrowed(values),
    };
    Ok(Arg { batch, data })
}

/// Evaluate `f` at the states `first..` into `dst` (count × output_len values, each state's
/// output in NumPy's row-major order, as `Function::call_rows` stores matrices): the loop over
/// the arm's function table, no allocation in it.
fn kernel(f: &Function, inputs: &[(&[f64], bool)], first: usize, dst: &mut [f64]) {
    let call = f.call_rows.unwrap_or(f.call);
    let mut slices: [&[f64]; MAX_INPUTS] = [&[]; MAX_INPUTS];
    let k = inputs.len();
    for (s, dst) in dst.chunks_exact_mut(f.output_len).enumerate() {
        let s = first + s;
        for (slot, ((data, batched), len)) in slices.iter_mut().zip(inputs.iter().zip(f.input_lens)) {
            *slot = if *batched { &data[s * len..(s + 1) * len] } else { &data[..*len] };
        }
        call(&slices[..k], dst);
    }
}

/// Batches of at least this many states are split over threads (below it, starting them costs
/// more than it saves).
const PARALLEL_STATES: usize = 4096;
/// States per task of a split batch.
const TASK_STATES: usize = 1024;
/// The most threads a call may ask for.
const MAX_THREADS: usize = 1024;

/// Evaluate every state into `dst`: on rayon's pool (`threads` None, every core unless
/// `RAYON_NUM_THREADS` says otherwise), on a pool of `threads` threads, or in this thread
/// (`threads` 1, or a batch too small to split). Each state is computed by the same code
/// whichever thread runs it, so the result is the same bit for bit.
fn run(f: &Function, inputs: &[(&[f64], bool)], dst: &mut [f64], threads: Option<usize>) -> Result<(), String> {
    use rayon::prelude::*;
    let out_len = f.output_len;
    let split = |dst: &mut [f64]| {
        dst.par_chunks_mut(TASK_STATES * out_len)
            .enumerate()
            .for_each(|(t, part)| kernel(f, inputs, t * TASK_STATES, part));
    };
    match threads {
        _ if dst.len() < PARALLEL_STATES * out_len => kernel(f, inputs, 0, dst),
        Some(1) => kernel(f, inputs, 0, dst),
        None => split(dst),
        Some(k) => rayon::ThreadPoolBuilder::new()
            .num_threads(k)
            .build()
            .map_err(|e| format!("threads: cannot start {k} threads: {e}"))?
            .install(|| split(dst)),
    }
    Ok(())
}

/// Run `f` over every state of `args` (in `f.inputs` order) with the GIL released, and return
/// the result: a float for one state of a scalar function, else an array; or, with `out`, the
/// result written into that array (float64, C-contiguous, writeable, of the result's shape).
pub fn evaluate(
    py: Python<'_>,
    a: &ArmInfo,
    f: &'static Function,
    args: &[Arg<'_>],
    who: &str,
    out: Option<Bound<'_, PyAny>>,
    threads: Option<usize>,
) -> PyResult<Py<PyAny>> {
    let mut batch: Option<(&[usize], &str)> = None;
    for (arg, name) in args.iter().zip(f.inputs) {
        if arg.batch.is_empty() {
            continue;
        }
        match batch {
            None => batch = Some((&arg.batch, name)),
            Some((b, first)) if b != arg.batch.as_slice() => {
                return Err(PyValueError::new_err(format!(
                    "{who}: {name}: batch shape {} differs from {first}'s {}; batched arguments must share their leading dimensions",
                    shape_text(&arg.batch),
                    shape_text(b)
                )));
            }
            Some(_) => {}
        }
    }
    let batch: Vec<usize> = batch.map(|(b, _)| b.to_vec()).unwrap_or_default();
    // A function with several outputs of one shape (n-vectors, or n × n matrices for a
    // closed-loop Jacobian) returns them stacked: (..., k, n) or (..., k, n, n).
    let several = f.outputs.len() > 1;
    let out_core = if several {
        let k = f.outputs.len();
        std::iter::once(k).chain(core_shape(f.output_len / k, a.n, "")).collect()
    } else {
        core_shape(f.output_len, a.n, "")
    };
    let inputs: Vec<(&[f64], bool)> = args.iter().map(|x| (&x.data[..], !x.batch.is_empty())).collect();
    let shape: Vec<usize> = batch.iter().chain(&out_core).copied().collect();
    if let Some(out) = out {
        let wrong = || {
            PyValueError::new_err(format!(
                "{who}: out: must be a writeable C-contiguous float64 array of shape {}, got {}",
                shape_text(&shape),
                match out.cast::<numpy::PyUntypedArray>() {
                    Ok(x) => format!("one of shape {} and dtype {}", shape_text(x.shape()), x.dtype()),
                    Err(_) => type_name(&out),
                }
            ))
        };
        let array = out.cast::<PyArrayDyn<f64>>().map_err(|_| wrong())?;
        if array.shape() != shape.as_slice() || !array.is_c_contiguous() {
            return Err(wrong());
        }
        let mut rw = array
            .try_readwrite()
            .map_err(|e| PyValueError::new_err(format!("{who}: out: {e} (it may not be an input)")))?;
        let dst = rw.as_slice_mut().map_err(|_| wrong())?;
        py.detach(|| run(f, &inputs, dst, threads)).map_err(|e| PyValueError::new_err(format!("{who}: {e}")))?;
        drop(rw);
        return Ok(out.unbind());
    }
    if batch.is_empty() && out_core.is_empty() {
        let mut value = [0.0];
        kernel(f, &inputs, 0, &mut value);
        return Ok(value[0].into_pyobject(py)?.into_any().unbind());
    }
    // NumPy's allocator, not a Vec: it asks the kernel for huge pages for large arrays, which
    // makes the first touch of a large result several times cheaper.
    let array = PyArrayDyn::<f64>::zeros(py, shape, false);
    {
        let mut rw = array.readwrite();
        let dst = rw.as_slice_mut().map_err(|e| PyValueError::new_err(format!("{who}: {e}")))?;
        py.detach(|| run(f, &inputs, dst, threads)).map_err(|e| PyValueError::new_err(format!("{who}: {e}")))?;
    }
    if several {
        // The tuple of the outputs, each a view of the stacked array: array[:, ..., :, k] with
        // one full slice per batch dimension (the output's own dimensions follow k).
        let parts: Vec<Bound<'_, PyAny>> = (0..f.outputs.len())
            .map(|k| {
                let mut index: Vec<Bound<'_, PyAny>> =
                    batch.iter().map(|_| pyo3::types::PySlice::full(py).into_any()).collect();
                index.push(k.into_pyobject(py)?.into_any());
                array.as_any().get_item(PyTuple::new(py, index)?)
            })
            .collect::<PyResult<_>>()?;
        return Ok(PyTuple::new(py, parts)?.into_any().unbind());
    }
    Ok(array.into_any().unbind())
}

/// Parse a call of `f` of arm `a`: signals positionally or by name, `params` (a dict, for a
/// `*_param` twin) positionally after them or by name, design fields by keyword.
pub fn call(
    py: Python<'_>,
    a: &'static ArmInfo,
    f: &'static Function,
    args: &Bound<'_, PyTuple>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Py<PyAny>> {
    let who = format!("{}.{}", a.name, f.name);
    let roles: Vec<Role> = f.inputs.iter().map(|name| role(a, name)).collect();
    let signals: Vec<&str> =
        f.inputs.iter().zip(&roles).filter(|(_, r)| **r == Role::Signal).map(|(n, _)| *n).collect();
    let has_params = roles.iter().any(|r| matches!(r, Role::Param(_)));
    let has_design = roles.iter().any(|r| matches!(r, Role::Design(_)));
    let mut positional: Vec<&str> = signals.clone();
    if has_params {
        positional.push("params");
    }
    let usage = || {
        let mut s = positional.join(", ");
        if has_design {
            s.push_str(", *, kp, kv, p21, p22, r, out, threads");
        } else {
            s.push_str(", *, out, threads");
        }
        format!("{who}({s})")
    };
    if args.len() > positional.len() {
        return Err(PyTypeError::new_err(format!(
            "{who}: takes {} positional arguments, got {}; call it as {}",
            positional.len(),
            args.len(),
            usage()
        )));
    }
    let mut given: Vec<(String, Bound<'_, PyAny>)> =
        positional.iter().zip(args.iter()).map(|(name, v)| ((*name).to_owned(), v)).collect();
    if let Some(kw) = kwargs {
        for (key, value) in kw.iter() {
            let key: String = key.extract()?;
            let known = positional.contains(&key.as_str())
                || key == "out"
                || key == "threads"
                || (has_design && DESIGN_NAMES.contains(&key.as_str()));
            if !known {
                return Err(PyTypeError::new_err(format!(
                    "{who}: unexpected argument {key:?}; call it as {}",
                    usage()
                )));
            }
            if given.iter().any(|(k, _)| *k == key) {
                return Err(PyTypeError::new_err(format!("{who}: argument {key:?} given twice")));
            }
            given.push((key, value));
        }
    }
    let lookup = |name: &str| given.iter().find(|(k, _)| k == name).map(|(_, v)| v.clone());
    // The parameters: a dict of some of the arm's parameter names, the rest nominal.
    let mut param_values: Vec<Option<Bound<'_, PyAny>>> = vec![None; a.param_names.len()];
    if let Some(p) = lookup("params").filter(|p| !p.is_none()) {
        let dict = p.cast::<PyDict>().map_err(|_| {
            PyTypeError::new_err(format!(
                "{who}: params: must be a dict of some of {} (the rest nominal), got {}",
                a.param_names.join(", "),
                type_name(&p)
            ))
        })?;
        for (key, value) in dict.iter() {
            let key: String =
                key.extract().map_err(|_| PyTypeError::new_err(format!("{who}: params: keys must be strings")))?;
            let Some(i) = a.param_names.iter().position(|n| *n == key) else {
                return Err(PyValueError::new_err(format!(
                    "{who}: params: unknown parameter {key:?}; the arm's parameters are {}",
                    a.param_names.join(", ")
                )));
            };
            param_values[i] = Some(value);
        }
    }
    // Convert every input first (the guards), then lay them out.
    let mut guards: Vec<Option<PyReadonlyArrayDyn<'_, f64>>> = Vec::with_capacity(f.inputs.len());
    for (name, r) in f.inputs.iter().zip(&roles) {
        let value = match r {
            Role::Signal => Some(lookup(name).ok_or_else(|| {
                PyTypeError::new_err(format!("{who}: missing argument {name:?}; call it as {}", usage()))
            })?),
            Role::Design(_) => lookup(name).filter(|v| !v.is_none()),
            Role::Param(i) => param_values[*i].clone(),
        };
        let what = match r {
            Role::Param(_) => format!("{who}: params[{name:?}]"),
            _ => format!("{who}: {name}"),
        };
        guards.push(value.map(|v| float_array(py, &v, &what)).transpose()?);
    }
    let mut laid: Vec<Arg<'_>> = Vec::with_capacity(f.inputs.len());
    for (((name, r), guard), len) in f.inputs.iter().zip(&roles).zip(&guards).zip(f.input_lens) {
        let core = core_shape(*len, a.n, name);
        let what = match r {
            Role::Param(_) => format!("{who}: params[{name:?}]"),
            _ => format!("{who}: {name}"),
        };
        let x = match (guard, r) {
            (Some(g), _) => arg(g, &core, &what, *name == "effort")?,
            (None, Role::Design(i)) => Arg { batch: vec![], data: Cow::Borrowed(&a.design[*i][..]) },
            (None, Role::Param(i)) => Arg { batch: vec![], data: Cow::Borrowed(&a.nominal[*i][..]) },
            (None, Role::Signal) => {
                return Err(PyTypeError::new_err(format!("{who}: missing argument {name:?}; call it as {}", usage())));
            }
        };
        if *name == "r"
            && let Some(bad) = x.data.iter().find(|r| !(1e-12..=1e12).contains(*r))
        {
            return Err(PyValueError::new_err(format!(
                "{what}: must be in [1e-12, 1e12] (the arm files' range of controller.r), got {bad:e}"
            )));
        }
        laid.push(x);
    }
    if laid.len() > MAX_INPUTS {
        return Err(PyValueError::new_err(format!("{who}: more than {MAX_INPUTS} inputs")));
    }
    let threads = match lookup("threads").filter(|t| !t.is_none()) {
        None => None,
        Some(t) => match t.extract::<usize>() {
            Ok(k) if (1..=MAX_THREADS).contains(&k) && !t.is_instance_of::<pyo3::types::PyBool>() => Some(k),
            _ => {
                return Err(PyValueError::new_err(format!(
                    "{who}: threads: must be None (every core) or a whole number from 1 to {MAX_THREADS}, got {}",
                    t.repr().map(|r| r.to_string()).unwrap_or_else(|_| type_name(&t))
                )));
            }
        },
    };
    evaluate(py, a, f, &laid, &who, lookup("out").filter(|o| !o.is_none()), threads)
}

impl Arg<'_> {
    /// The values, state after state, flat.
    pub fn values(&self) -> &[f64] {
        &self.data
    }
}
