{% for line in banner %}//! {{ line }}
{% endfor -%}
//!
//! The two elementary operations the generated functions spend most of their time in, written
//! so that they cost no call:
//!
//! - [`sincos`]: the sine and cosine of one angle, inlined. An angle is reduced to
//!   r ∈ [−π/4, π/4] by a three-part Cody–Waite subtraction of k π/2, and sin r and cos r are
//!   their Taylor polynomials to degree 17 and 16, whose truncation errors (below 1e-19 and
//!   3e-18) are far under half an ulp. The result is within 2 ulp of libm's (the tests of
//!   `hinfgen-check` measure it on 10⁶ angles and at every multiple of π/4). Arguments with
//!   |x| ≥ 8·10⁵, infinities and NaN go to `libm::sincos`.
//! - [`mul_add`]: a · b + c, one fused multiply–add instruction where the build enables the
//!   `fma` target feature (e.g. `-C target-cpu=x86-64-v3` or `native`; C compilers contract
//!   a · b + c the same way by default), and exactly the separate product and sum otherwise, so a
//!   build for generic x86-64 computes what it did before fusion, bit for bit.

/// a · b + c: rounded once (one `vfmadd`) where the `fma` target feature is enabled at compile
/// time on x86-64, rounded after the product and after the sum otherwise.
///
/// Safety of its `unsafe` block (one of the crate's two): the block is compiled only when the whole
/// build targets CPUs with the `fma` feature, so the instruction exists wherever the code runs,
/// and the intrinsics read and write registers only.
#[inline(always)]
#[must_use]
pub fn mul_add(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(all(target_arch = "x86_64", target_feature = "fma"))]
    #[allow(unsafe_code)]
    unsafe {
        use core::arch::x86_64::{_mm_cvtsd_f64, _mm_fmadd_sd, _mm_set_sd};
        _mm_cvtsd_f64(_mm_fmadd_sd(_mm_set_sd(a), _mm_set_sd(b), _mm_set_sd(c)))
    }
    #[cfg(not(all(target_arch = "x86_64", target_feature = "fma")))]
    {
        a * b + c
    }
}

/// Below this |x| the reduction is exact to the last bits: k = round(x · 2/π) stays under 2¹⁹,
/// so k · P1 and k · P2 (33 significant bits each) are exact products.
const REDUCED_LIMIT: f64 = 8.0e5;
/// 2/π.
const FRAC_2_PI: f64 = 0.636_619_772_367_581_4;
/// π/2 = P1 + P2 + P3 to 2⁻¹²⁰: P1 and P2 are its first two 33-bit pieces, P3 the rest.
const P1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const P2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const P3: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);
/// 1.5 · 2⁵²: adding and subtracting it rounds a double under 2⁵¹ to the nearest integer.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// Taylor coefficients of sin r = r + r z (S3 + z (S5 + …)), z = r², and
/// cos r = 1 − z/2 + z² (C4 + z (C6 + …)): ±1/k!, each k! an exact double.
const S3: f64 = -1.0 / 6.0;
const S5: f64 = 1.0 / 120.0;
const S7: f64 = -1.0 / 5_040.0;
const S9: f64 = 1.0 / 362_880.0;
const S11: f64 = -1.0 / 39_916_800.0;
const S13: f64 = 1.0 / 6_227_020_800.0;
const S15: f64 = -1.0 / 1_307_674_368_000.0;
const S17: f64 = 1.0 / 355_687_428_096_000.0;
const C4: f64 = 1.0 / 24.0;
const C6: f64 = -1.0 / 720.0;
const C8: f64 = 1.0 / 40_320.0;
const C10: f64 = -1.0 / 3_628_800.0;
const C12: f64 = 1.0 / 479_001_600.0;
const C14: f64 = -1.0 / 87_178_291_200.0;
const C16: f64 = 1.0 / 20_922_789_888_000.0;

/// (sin x, cos x). Inlined and branch-free for |x| < 8·10⁵; larger arguments, infinities and NaN
/// are passed to `libm::sincos`.
#[inline(always)]
#[must_use]
pub fn sincos(x: f64) -> (f64, f64) {
    // one comparison, false for NaN too
    let fast = x.abs() < REDUCED_LIMIT;
    if !fast {
        return libm::sincos(x);
    }
    // t = 1.5 · 2⁵² + k exactly, so k mod 4 is in the last two bits of t's significand.
    let t = x * FRAC_2_PI + ROUND;
    let k = t - ROUND;
    let r = mul_add(-k, P3, mul_add(-k, P2, mul_add(-k, P1, x)));
    let z = r * r;
    let ps = mul_add(
        z,
        mul_add(z, mul_add(z, mul_add(z, mul_add(z, mul_add(z, mul_add(z, S17, S15), S13), S11), S9), S7), S5),
        S3,
    );
    let s = mul_add(r * z, ps, r);
    let pc = mul_add(z, mul_add(z, mul_add(z, mul_add(z, mul_add(z, mul_add(z, C16, C14), C12), C10), C8), C6), C4);
    let c = mul_add(z * z, pc, mul_add(-0.5, z, 1.0));
    // x = k π/2 + r: the quadrant k mod 4 swaps the pair (odd k) and flips both signs (k mod 4 ≥ 2).
    let quadrant = t.to_bits();
    let (s, c) = if quadrant & 1 == 0 { (s, c) } else { (c, -s) };
    let flip = (quadrant & 2) << 62;
    (f64::from_bits(s.to_bits() ^ flip), f64::from_bits(c.to_bits() ^ flip))
}

/// (sin, cos) of two angles at once, each lane bit for bit what [`sincos`] gives. Where the
/// build enables FMA on x86-64 the two share one pass of 128-bit instructions (the generated
/// functions pair up their joint angles for it); otherwise, or when a lane is outside the fast
/// path's range, it is two calls of [`sincos`]. (Pairs, not fours: 256-bit FMAs lower the clock
/// of many Xeons, and measured slower here.)
#[inline(always)]
#[must_use]
pub fn sincos2(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    #[cfg(all(target_arch = "x86_64", target_feature = "avx", target_feature = "fma"))]
    if let Some(both) = sincos2_fma(x) {
        return both;
    }
    // two plain calls (not `x.map`, whose closure LLVM leaves out of line)
    let (s0, c0) = sincos(x[0]);
    let (s1, c1) = sincos(x[1]);
    ([s0, s1], [c0, c1])
}

/// [`sincos`]'s fast path on two lanes, the same operations in the same order (so the same
/// roundings); `None` when a lane is outside it.
///
/// Safety of its `unsafe` block: it is compiled only when the whole build targets CPUs with the
/// `avx` and `fma` features, so every instruction exists wherever the code runs; the intrinsics
/// read and write registers only.
#[cfg(all(target_arch = "x86_64", target_feature = "avx", target_feature = "fma"))]
#[inline(always)]
#[allow(unsafe_code)]
fn sincos2_fma(x: [f64; 2]) -> Option<([f64; 2], [f64; 2])> {
    use core::arch::x86_64::{
        __m128d, _mm_add_pd, _mm_and_si128, _mm_blendv_pd, _mm_castpd_si128, _mm_castsi128_pd, _mm_cmpeq_epi64,
        _mm_cvtsd_f64, _mm_fmadd_pd, _mm_mul_pd, _mm_set_pd, _mm_set1_epi64x, _mm_set1_pd, _mm_setzero_si128,
        _mm_slli_epi64, _mm_sub_pd, _mm_unpackhi_pd, _mm_xor_pd,
    };
    if !(x[0].abs() < REDUCED_LIMIT && x[1].abs() < REDUCED_LIMIT) {
        return None;
    }
    unsafe {
        let c = _mm_set1_pd;
        let fma = |a: __m128d, b: __m128d, d: __m128d| _mm_fmadd_pd(a, b, d);
        let v = _mm_set_pd(x[1], x[0]);
        let t = _mm_add_pd(_mm_mul_pd(v, c(FRAC_2_PI)), c(ROUND));
        let k = _mm_sub_pd(t, c(ROUND));
        let nk = _mm_xor_pd(k, c(-0.0));
        let r = fma(nk, c(P3), fma(nk, c(P2), fma(nk, c(P1), v)));
        let z = _mm_mul_pd(r, r);
        let ps = fma(
            z,
            fma(z, fma(z, fma(z, fma(z, fma(z, fma(z, c(S17), c(S15)), c(S13)), c(S11)), c(S9)), c(S7)), c(S5)),
            c(S3),
        );
        let s = fma(_mm_mul_pd(r, z), ps, r);
        let pc = fma(z, fma(z, fma(z, fma(z, fma(z, fma(z, c(C16), c(C14)), c(C12)), c(C10)), c(C8)), c(C6)), c(C4));
        let co = fma(_mm_mul_pd(z, z), pc, fma(c(-0.5), z, c(1.0)));
        let bits = _mm_castpd_si128(t);
        let even = _mm_castsi128_pd(_mm_cmpeq_epi64(_mm_and_si128(bits, _mm_set1_epi64x(1)), _mm_setzero_si128()));
        // even lanes keep (s, c); odd lanes take (c, −s)
        let s1 = _mm_blendv_pd(co, s, even);
        let c1 = _mm_blendv_pd(_mm_xor_pd(s, c(-0.0)), co, even);
        let flip = _mm_castsi128_pd(_mm_slli_epi64::<62>(_mm_and_si128(bits, _mm_set1_epi64x(2))));
        let (sin, cos) = (_mm_xor_pd(s1, flip), _mm_xor_pd(c1, flip));
        let lanes = |v: __m128d| [_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v))];
        Some((lanes(sin), lanes(cos)))
    }
}

/// sin x, as [`sincos`] computes it.
#[inline(always)]
#[must_use]
pub fn sin(x: f64) -> f64 {
    sincos(x).0
}

/// cos x, as [`sincos`] computes it.
#[inline(always)]
#[must_use]
pub fn cos(x: f64) -> f64 {
    sincos(x).1
}

/// The single-precision counterparts that the `f32` functions of an arm's `single` module call
/// (cargo feature `f32` of the arm's crate), for FPUs without double precision (Cortex-M4F,
/// M33, M7 with a single-precision FPU).
///
/// - [`sincos`](single::sincos): |x| is reduced to r ∈ [−π/4, π/4] by a three-part Cody–Waite
///   subtraction of k π/2 whose first two parts have 12 significant bits, so k · P1 and k · P2
///   are exact for k < 2¹² (|x| < 6000); sin r and cos r are their Taylor polynomials to degree
///   9 and 10, whose truncation errors (below 2e-9 and 3e-9 relative) are under a tenth of the
///   half-ulp of f32 (3e-8). Larger arguments, infinities and NaN go to `libm::sincosf`.
/// - [`mul_add`](single::mul_add): a · b + c, fused where the build enables `fma` on x86-64,
///   the separate product and sum elsewhere (so a Cortex-M4F computes what a generic x86-64
///   build computes, bit for bit).
pub mod single {
    /// a · b + c in single precision: one `vfmadd` where the `fma` target feature is enabled on
    /// x86-64, rounded after the product and after the sum otherwise.
    ///
    /// Safety of its `unsafe` block: compiled only when the whole build targets CPUs with the `fma`
    /// feature; the intrinsics read and write registers only.
    #[inline(always)]
    #[must_use]
    pub fn mul_add(a: f32, b: f32, c: f32) -> f32 {
        #[cfg(all(target_arch = "x86_64", target_feature = "fma"))]
        #[allow(unsafe_code)]
        unsafe {
            use core::arch::x86_64::{_mm_cvtss_f32, _mm_fmadd_ss, _mm_set_ss};
            _mm_cvtss_f32(_mm_fmadd_ss(_mm_set_ss(a), _mm_set_ss(b), _mm_set_ss(c)))
        }
        #[cfg(not(all(target_arch = "x86_64", target_feature = "fma")))]
        {
            a * b + c
        }
    }

    /// Below this |x|, k = round(x · 2/π) stays under 2¹², so k · P1 and k · P2 are exact.
    const REDUCED_LIMIT: f32 = 6000.0;

    /// 2/π rounded to f32.
    const FRAC_2_PI: f32 = f32::from_bits(0x3F22_F983);

    /// π/2 = P1 + P2 + P3 to 2e-15: P1 and P2 hold 12 significant bits each, P3 the rest.
    const P1: f32 = f32::from_bits(0x3FC9_0000);

    const P2: f32 = f32::from_bits(0x39FD_A000);

    const P3: f32 = f32::from_bits(0x33A2_2169);

    /// 1.5 · 2²³: adding and subtracting it rounds an f32 under 2²² to the nearest integer.
    const ROUND: f32 = 12_582_912.0;

    /// Taylor coefficients ±1/k!, each rounded once to f32.
    const S3: f32 = -1.0 / 6.0;

    const S5: f32 = 1.0 / 120.0;

    const S7: f32 = -1.0 / 5_040.0;

    const S9: f32 = 1.0 / 362_880.0;

    const C4: f32 = 1.0 / 24.0;

    const C6: f32 = -1.0 / 720.0;

    const C8: f32 = 1.0 / 40_320.0;

    const C10: f32 = -1.0 / 3_628_800.0;

    /// (sin x, cos x) in single precision. Inlined and branch-free for |x| < 6000; larger
    /// arguments, infinities and NaN are passed to `libm::sincosf`.
    #[inline(always)]
    #[must_use]
    pub fn sincos(x: f32) -> (f32, f32) {
        let fast = x.abs() < REDUCED_LIMIT;
        if !fast {
            return libm::sincosf(x);
        }
        let t = x * FRAC_2_PI + ROUND;
        let k = t - ROUND;
        let r = mul_add(-k, P3, mul_add(-k, P2, mul_add(-k, P1, x)));
        let z = r * r;
        let ps = mul_add(z, mul_add(z, mul_add(z, S9, S7), S5), S3);
        let s = mul_add(r * z, ps, r);
        let pc = mul_add(z, mul_add(z, mul_add(z, C10, C8), C6), C4);
        let c = mul_add(z * z, pc, mul_add(-0.5, z, 1.0));
        let quadrant = t.to_bits();
        let (s, c) = if quadrant & 1 == 0 { (s, c) } else { (c, -s) };
        let flip = (quadrant & 2) << 30;
        (f32::from_bits(s.to_bits() ^ flip), f32::from_bits(c.to_bits() ^ flip))
    }

    /// (sin, cos) of two angles: two calls of [`sincos`] (a single-precision FPU has no lanes).
    #[inline(always)]
    #[must_use]
    pub fn sincos2(x: [f32; 2]) -> ([f32; 2], [f32; 2]) {
        let (s0, c0) = sincos(x[0]);
        let (s1, c1) = sincos(x[1]);
        ([s0, s1], [c0, c1])
    }

    /// sin x, as [`sincos`] computes it.
    #[inline(always)]
    #[must_use]
    pub fn sin(x: f32) -> f32 {
        sincos(x).0
    }

    /// cos x, as [`sincos`] computes it.
    #[inline(always)]
    #[must_use]
    pub fn cos(x: f32) -> f32 {
        sincos(x).1
    }
}

/// Two f64 lanes, one plant per lane, for the arm crates' `lanes` modules (cargo feature
/// `lanes`): every operation is the scalar one applied to each lane, so a lane's result is the
/// f64 function's bit for bit; on x86-64 the arithmetic compiles to SSE2's packed instructions.
pub mod lanes {
    use core::ops::{Add, Div, Mul, Neg, Sub};

    /// Two doubles operated on together.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct F64x2(pub [f64; 2]);

    impl F64x2 {
        /// Both lanes `x`.
        #[inline(always)]
        #[must_use]
        pub const fn splat(x: f64) -> Self {
            Self([x, x])
        }

        /// `f` on each lane.
        #[inline(always)]
        #[must_use]
        pub fn map(self, f: fn(f64) -> f64) -> Self {
            Self([f(self.0[0]), f(self.0[1])])
        }

        /// `f` on each pair of lanes.
        #[inline(always)]
        #[must_use]
        pub fn zip(self, b: Self, f: fn(f64, f64) -> f64) -> Self {
            Self([f(self.0[0], b.0[0]), f(self.0[1], b.0[1])])
        }

        /// The lanes' minima, as `f64::min`.
        #[inline(always)]
        #[must_use]
        pub fn min(self, b: Self) -> Self {
            Self([f64::min(self.0[0], b.0[0]), f64::min(self.0[1], b.0[1])])
        }

        /// The lanes' maxima, as `f64::max`.
        #[inline(always)]
        #[must_use]
        pub fn max(self, b: Self) -> Self {
            Self([f64::max(self.0[0], b.0[0]), f64::max(self.0[1], b.0[1])])
        }
    }

    macro_rules! lanewise {
        ($trait:ident, $method:ident, $op:tt) => {
            impl $trait for F64x2 {
                type Output = Self;
                #[inline(always)]
                fn $method(self, b: Self) -> Self {
                    Self([self.0[0] $op b.0[0], self.0[1] $op b.0[1]])
                }
            }
        };
    }
    lanewise!(Add, add, +);
    lanewise!(Sub, sub, -);
    lanewise!(Mul, mul, *);
    lanewise!(Div, div, /);

    impl Neg for F64x2 {
        type Output = Self;
        #[inline(always)]
        fn neg(self) -> Self {
            Self([-self.0[0], -self.0[1]])
        }
    }

    /// A function over two plants' flat inputs and outputs ([`PairCall::call`]).
    pub type PairFn = fn([&[&[f64]]; 2], [&mut [f64]; 2]);

    /// A closed-loop function on two plants by name: `call([a, b], [out_a, out_b])` evaluates it
    /// at plant a's flat column-major inputs in lane 0 and plant b's in lane 1, and writes each
    /// plant's outputs, concatenated, as [`crate::Function::call`] does for one plant.
    #[derive(Debug, Clone, Copy)]
    pub struct PairCall {
        /// The function's name.
        pub name: &'static str,
        /// Evaluates it on the two plants.
        pub call: PairFn,
    }

    /// Input `k` of both plants as one scalar of lanes.
    #[must_use]
    pub fn scalar(x: [&[&[f64]]; 2], k: usize) -> F64x2 {
        F64x2([x[0][k][0], x[1][k][0]])
    }

    /// Input `k` of both plants as a vector of lanes.
    #[must_use]
    pub fn vector<const R: usize>(x: [&[&[f64]]; 2], k: usize) -> [F64x2; R] {
        core::array::from_fn(|i| F64x2([x[0][k][i], x[1][k][i]]))
    }

    /// Input `k` of both plants (column-major) as a row-major matrix of lanes.
    #[must_use]
    pub fn matrix<const R: usize, const C: usize>(x: [&[&[f64]]; 2], k: usize) -> [[F64x2; C]; R] {
        core::array::from_fn(|i| core::array::from_fn(|j| F64x2([x[0][k][j * R + i], x[1][k][j * R + i]])))
    }

    /// A vector of lanes into both plants' outputs from `start`.
    pub fn store<const R: usize>(y: &[F64x2; R], out: &mut [&mut [f64]; 2], start: usize) {
        for (i, v) in y.iter().enumerate() {
            out[0][start + i] = v.0[0];
            out[1][start + i] = v.0[1];
        }
    }

    /// [`super::mul_add`] on each lane.
    #[inline(always)]
    #[must_use]
    pub fn mul_add(a: F64x2, b: F64x2, c: F64x2) -> F64x2 {
        F64x2([super::mul_add(a.0[0], b.0[0], c.0[0]), super::mul_add(a.0[1], b.0[1], c.0[1])])
    }

    /// [`super::sincos`] on each lane (one [`super::sincos2`]).
    #[inline(always)]
    #[must_use]
    pub fn sincos(x: F64x2) -> (F64x2, F64x2) {
        let (s, c) = super::sincos2(x.0);
        (F64x2(s), F64x2(c))
    }

    /// [`sincos`] of two angles.
    #[inline(always)]
    #[must_use]
    pub fn sincos2(x: [F64x2; 2]) -> ([F64x2; 2], [F64x2; 2]) {
        let (s0, c0) = sincos(x[0]);
        let (s1, c1) = sincos(x[1]);
        ([s0, s1], [c0, c1])
    }

    /// sin on each lane, as [`sincos`] computes it.
    #[inline(always)]
    #[must_use]
    pub fn sin(x: F64x2) -> F64x2 {
        sincos(x).0
    }

    /// cos on each lane, as [`sincos`] computes it.
    #[inline(always)]
    #[must_use]
    pub fn cos(x: F64x2) -> F64x2 {
        sincos(x).1
    }
}
