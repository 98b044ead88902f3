{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! What every generated arm of `{{ arm_dir }}` shares: the [`Arm`] trait that each arm's crate
//! implements, the parameter and design structs its functions take, the by-name table entry
//! [`Function`], and [`math`], the sin, cos and fused multiply–add the generated functions call.
//! Each arm is a crate of its own, so a changed arm recompiles that arm alone.
#![no_std]
// Three `unsafe` blocks exist, in `math::mul_add`, `math::single::mul_add` and `math::sincos2`'s 128-bit path (x86-64
// intrinsics), compiled only where the `fma` target feature is enabled; the crate denies `unsafe`
// everywhere else.
#![deny(unsafe_code)]
// The generated code is reviewed through snapshots, not written by hand: these style lints
// would only ask for different spellings of the same arithmetic.
#![allow(clippy::approx_constant, clippy::assign_op_pattern, clippy::too_many_arguments, clippy::type_complexity, clippy::unreadable_literal)]

pub mod math;

/// The physical parameters of a plant: the runtime arguments of the `*_param` functions. Each
/// arm model has its own struct; a simulated plant may differ from the controller's nominal
/// model (a payload, a mass error).
pub trait ParamSet: Copy + PartialEq + core::fmt::Debug + Send + Sync {
    /// The parameters' names, in the order `scaled` numbers them.
    const NAMES: &'static [&'static str];
    /// A copy with each link's block of each parameter (a mass, a centre-of-mass vector, an
    /// inertia tensor) scaled by one factor, `factor(parameter index, link index)`. Scaling a
    /// whole inertia tensor by a positive factor keeps it positive definite.
    #[must_use]
    fn scaled(&self, factor: &mut dyn FnMut(usize, usize) -> f64) -> Self;
    /// How many numbers one link holds of each parameter, in the order of `NAMES`.
    const SIZES: &'static [usize];
    /// Link `link`'s block of parameter `k` (`NAMES[k]`), `SIZES[k]` numbers. Panics if `k` or
    /// `link` is out of range.
    fn block(&self, k: usize, link: usize) -> &[f64];
    /// Link `link`'s block of parameter `k`, to change it. Panics if `k` or `link` is out of range.
    fn block_mut(&mut self, k: usize, link: usize) -> &mut [f64];
    /// The sum of the link masses [kg].
    fn total_mass(&self) -> f64;
}
{% if let Some(d) = interface.design %}
/// {{ d.doc }} Each arm's designed values are its `DESIGN` constant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct {{ d.name }}<const N: usize> {
{% for f in d.fields %}    /// {{ f.doc }}
    pub {{ f.name }}: {{ f.ty }},
{% endfor %}}
{% endif %}
{% for ps in interface.param_structs %}
/// {{ ps.doc }}
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct {{ ps.name }}<const N: usize> {
{% for f in ps.fields %}    /// {{ f.doc }}
    pub {{ f.name }}: {{ f.ty }},
{% endfor %}}

impl<const N: usize> ParamSet for {{ ps.name }}<N> {
    const NAMES: &'static [&'static str] = &[{% for f in ps.fields %}"{{ f.name }}", {% endfor %}];

    fn scaled(&self, factor: &mut dyn FnMut(usize, usize) -> f64) -> Self {
        let mut p = *self;
{% for f in ps.fields %}        for (i, x) in p.{{ f.name }}.iter_mut().enumerate() {
            let s = factor({{ loop.index0 }}, i);
{% if f.size == 1 %}            *x *= s;
{% else %}            x.iter_mut().for_each(|v| *v *= s);
{% endif %}        }
{% endfor %}        p
    }

    const SIZES: &'static [usize] = &[{% for f in ps.fields %}{{ f.size }}, {% endfor %}];

    fn block(&self, k: usize, link: usize) -> &[f64] {
        match k {
{% for f in ps.fields %}{% if f.size == 1 %}            {{ loop.index0 }} => core::slice::from_ref(&self.{{ f.name }}[link]),
{% else %}            {{ loop.index0 }} => &self.{{ f.name }}[link],
{% endif %}{% endfor %}            _ => panic!("parameter index out of range"),
        }
    }

    fn block_mut(&mut self, k: usize, link: usize) -> &mut [f64] {
        match k {
{% for f in ps.fields %}{% if f.size == 1 %}            {{ loop.index0 }} => core::slice::from_mut(&mut self.{{ f.name }}[link]),
{% else %}            {{ loop.index0 }} => &mut self.{{ f.name }}[link],
{% endif %}{% endfor %}            _ => panic!("parameter index out of range"),
        }
    }

    fn total_mass(&self) -> f64 {
        self.mass.iter().sum()
    }
}
{% endfor %}
/// A generated function over flat slices: its inputs in order, and the output it writes.
pub type FlatCall = fn(&[&[f64]], &mut [f64]);

/// One generated function callable by name, with flat column-major inputs and output: for
/// cross-checks against reference values, for benchmarks and for the simulator's
/// single-precision controllers; a control loop calls the typed functions.
#[derive(Debug, Clone, Copy)]
pub struct Function {
    /// The function's name.
    pub name: &'static str,
    /// Its input names, in order.
    pub inputs: &'static [&'static str],
    /// The number of values of each input.
    pub input_lens: &'static [usize],
    /// Its output names, in order.
    pub outputs: &'static [&'static str],
    /// The number of values of its outputs, concatenated in order.
    pub output_len: usize,
    /// Whether the benchmarks time it.
    pub benchmark: bool,
    /// Evaluates it. Panics if an input is shorter than `input_lens` says or `out` is not
    /// `output_len` long.
    pub call: FlatCall,
    /// For a function with a matrix output: the same evaluation with the output's matrices
    /// stored row-major (C's and NumPy's order), for bindings that would otherwise transpose.
    /// `None` when no output is a matrix (both orders agree).
    pub call_rows: Option<FlatCall>,
}

/// The interface every generated arm provides. Vectors are `[f64; N]`, matrices row-major
/// `[[f64; N]; N]`.
pub trait Arm<const N: usize> {
{% for c in interface.consts %}    /// {{ c.doc }}
    const {{ c.name }}: {{ c.ty }};
{% endfor %}    /// The runtime physical parameters of the `*_param` functions.
    type Params: ParamSet;
    /// The nominal parameters the controllers were designed with.
    const NOMINAL: Self::Params;
{% if let Some(d) = interface.design %}    /// The controller design of the arm file (the laws' default design).
    const DESIGN: {{ d.name }}<N>;
{% endif %}    /// Every function with one output, callable by name.
    const FUNCTIONS: &'static [Function];
    /// Every function with several outputs (the closed-loop functions), callable by name with
    /// its outputs concatenated in order.
    const TUPLE_FUNCTIONS: &'static [Function];
    /// The functions of [`Arm::FUNCTIONS`] in single precision (the arm crate's module `single`:
    /// inputs rounded once to f32, every operation in f32, outputs widened exactly), callable by
    /// name; empty where the arm crate is compiled without its cargo feature `f32`.
    const SINGLE: &'static [Function];

    /// |W x|² with x = [e; ė] and the arm's performance weight W.
    fn weighted_error_sq(e: &[f64; N], ed: &[f64; N]) -> f64;

    /// Entry (i, j) of the arm's performance weight W (2n × 2n) in z = [W x; √r u]. Panics if
    /// i or j is not below 2n.
    fn performance_weight(i: usize, j: usize) -> f64;

    /// γ* of the H∞ law for another control weight `r` (the auxiliary input scaled by R / r).
    #[must_use]
    fn gamma_star_at(r: f64) -> f64 {
        libm::pow(1.0 / r + 1.0 / Self::BETA_STAR, -0.5)
    }
{% for m in interface.methods %}
    /// {{ m.doc }}
    fn {{ m.name }}({% for p in m.params %}{{ p.name }}: {{ p.ty }}, {% endfor %}) -> {{ m.ret_ty }};
{%- endfor %}
}

/// Loading and storing the flat column-major values of [`Function::call`].
#[doc(hidden)]
pub mod flat {
    /// The first `R` values as a vector, without copying. Panics if there are fewer.
    #[must_use]
    pub fn vector<const R: usize>(x: &[f64]) -> &[f64; R] {
        x[..R].try_into().expect("an input is shorter than its port")
    }

    /// The first `R * C` values, column-major, as a row-major matrix. Panics if there are fewer.
    #[must_use]
    pub fn matrix<const R: usize, const C: usize>(x: &[f64]) -> [[f64; C]; R] {
        core::array::from_fn(|i| core::array::from_fn(|j| x[j * R + i]))
    }

    /// A row-major matrix into `out`, column-major. Panics if `out` is shorter than `R * C`.
    pub fn store_matrix<const R: usize, const C: usize>(m: &[[f64; C]; R], out: &mut [f64]) {
        // One length check up front; with R and C known the loops unroll without bounds checks.
        let out = &mut out[..R * C];
        for j in 0..C {
            for i in 0..R {
                out[j * R + i] = m[i][j];
            }
        }
    }

    /// A row-major matrix into `out`, row-major. Panics if `out` is shorter than `R * C`.
    pub fn store_rows<const R: usize, const C: usize>(m: &[[f64; C]; R], out: &mut [f64]) {
        for (o, row) in out[..R * C].chunks_exact_mut(C).zip(m) {
            o.copy_from_slice(row);
        }
    }

    /// The first `R` values as a single-precision vector, each rounded once. Panics if there are fewer.
    #[must_use]
    #[allow(clippy::cast_possible_truncation)]
    pub fn vector_f32<const R: usize>(x: &[f64]) -> [f32; R] {
        core::array::from_fn(|i| x[i] as f32)
    }

    /// [`matrix`] in single precision, each value rounded once.
    #[must_use]
    #[allow(clippy::cast_possible_truncation)]
    pub fn matrix_f32<const R: usize, const C: usize>(x: &[f64]) -> [[f32; C]; R] {
        core::array::from_fn(|i| core::array::from_fn(|j| x[j * R + i] as f32))
    }

    /// A single-precision vector into `out`, widened (exactly) to f64.
    pub fn store_vector_f32<const R: usize>(v: &[f32; R], out: &mut [f64]) {
        for (o, x) in out[..R].iter_mut().zip(v) {
            *o = f64::from(*x);
        }
    }

    /// [`store_matrix`] of a single-precision matrix, widened (exactly) to f64.
    pub fn store_matrix_f32<const R: usize, const C: usize>(m: &[[f32; C]; R], out: &mut [f64]) {
        let out = &mut out[..R * C];
        for j in 0..C {
            for i in 0..R {
                out[j * R + i] = f64::from(m[i][j]);
            }
        }
    }
}
