//! The generated crate's `math` module against libm: the inlined `sincos` over the whole range
//! it reduces itself, at and around every multiple of π/4 (where the quadrant changes), and for
//! the arguments it hands on to libm; `mul_add` against the product and sum.

use hinfgen_core::Rng;
use hinfgen_generated::math;

/// Largest allowed |ours − libm| for values in [−1, 1]: 2 ulp of 1 (each side is within about an
/// ulp of the true value).
const ABS: f64 = 2.0 * f64::EPSILON;

fn error(x: f64) -> f64 {
    let (s, c) = math::sincos(x);
    let (ls, lc) = libm::sincos(x);
    (s - ls).abs().max((c - lc).abs())
}

#[test]
fn sincos_matches_libm_on_a_million_angles() {
    let mut rng = Rng::new(0x5EED_51C0);
    let mut worst = (0.0_f64, 0.0_f64);
    for k in 0..1_000_000 {
        // half of the samples where robot angles live, the rest up to the end of the fast path
        let span = if k % 2 == 0 { 8.0 } else { 7.9e5 };
        let x = rng.uniform(-span, span);
        let e = error(x);
        if e > worst.0 {
            worst = (e, x);
        }
    }
    assert!(worst.0 <= ABS, "|sincos − libm| = {:e} at x = {:e}", worst.0, worst.1);
}

#[test]
fn sincos_matches_libm_at_quadrant_boundaries() {
    for k in -4000_i64..=4000 {
        let x = k as f64 * core::f64::consts::FRAC_PI_4;
        let (mut below, mut above) = (x, x);
        for _ in 0..=3 {
            for y in [below, above] {
                assert!(error(y) <= ABS, "at x = {y:e} (k = {k}): {:e}", error(y));
            }
            (below, above) = (below.next_down(), above.next_up());
        }
    }
}

#[test]
fn small_angles_keep_their_relative_accuracy() {
    let mut x = 1e-300_f64;
    while x < 1.0 {
        for v in [x, -x] {
            let (s, c) = math::sincos(v);
            let (ls, lc) = libm::sincos(v);
            assert!((s - ls).abs() <= f64::EPSILON * ls.abs(), "sin({v:e}) = {s:e}, libm {ls:e}");
            assert!((c - lc).abs() <= f64::EPSILON, "cos({v:e}) = {c:e}, libm {lc:e}");
        }
        x *= 1.7;
    }
}

#[test]
fn large_and_special_arguments_are_libms() {
    for x in [8.0e5, -8.0e5, 1e6, -3.5e9, 1e300, f64::MAX, f64::INFINITY, f64::NEG_INFINITY] {
        let (s, c) = math::sincos(x);
        let (ls, lc) = libm::sincos(x);
        assert!(s.to_bits() == ls.to_bits() && c.to_bits() == lc.to_bits(), "x = {x:e}");
    }
    let (s, c) = math::sincos(f64::NAN);
    assert!(s.is_nan() && c.is_nan());
    assert_eq!((math::sin(0.5), math::cos(0.5)), math::sincos(0.5));
}

#[test]
fn mul_add_is_the_product_plus_the_sum() {
    let mut rng = Rng::new(11);
    for _ in 0..10_000 {
        let (a, b, c) = (rng.uniform(-1e3, 1e3), rng.uniform(-1e3, 1e3), rng.uniform(-1e6, 1e6));
        let got = math::mul_add(a, b, c);
        // one rounding (fma) or two (a b, then + c): within an ulp of the largest of |a b|, |c| and the sum
        let scale = (a * b).abs().max(c.abs()).max((a * b + c).abs());
        assert!((got - (a * b + c)).abs() <= f64::EPSILON * scale, "{a} {b} {c}: {got:e} against {:e}", a * b + c);
        #[cfg(not(all(target_arch = "x86_64", target_feature = "fma")))]
        assert_eq!(got.to_bits(), (a * b + c).to_bits(), "without fma it is the separate product and sum");
    }
}

/// Where the build enables FMA, `mul_add` rounds once: (1 + 2⁻³⁰)(1 − 2⁻³⁰) − 1 = −2⁻⁶⁰ exactly,
/// where the rounded product would be 1 and the result 0.
#[cfg(all(target_arch = "x86_64", target_feature = "fma"))]
#[test]
fn mul_add_rounds_once_with_fma() {
    let d = 2.0_f64.powi(-30);
    assert_eq!(math::mul_add(1.0 + d, 1.0 - d, -1.0), -(d * d));
}

/// `sincos2` is `sincos` lane by lane, bit for bit, whether its lanes go through the paired
/// 128-bit path (FMA builds) or the scalar one, and when one lane needs libm.
#[test]
fn sincos2_is_sincos_per_lane() {
    let mut rng = Rng::new(23);
    let bits = |(s, c): (f64, f64)| (s.to_bits(), c.to_bits());
    for k in 0..200_000 {
        let span = if k % 2 == 0 { 8.0 } else { 7.9e5 };
        let x = [rng.uniform(-span, span), rng.uniform(-span, span)];
        let (s, c) = math::sincos2(x);
        for lane in 0..2 {
            assert_eq!(bits((s[lane], c[lane])), bits(math::sincos(x[lane])), "lane {lane} of {x:?}");
        }
    }
    for x in [[1.0, 1e6], [f64::NAN, 0.5], [-3.0, f64::INFINITY]] {
        let (s, c) = math::sincos2(x);
        for lane in 0..2 {
            let (ls, lc) = math::sincos(x[lane]);
            assert!(s[lane].to_bits() == ls.to_bits() || (s[lane].is_nan() && ls.is_nan()), "{x:?}");
            assert!(c[lane].to_bits() == lc.to_bits() || (c[lane].is_nan() && lc.is_nan()), "{x:?}");
        }
    }
}

/// |math::single::sincos(x) − sin/cos(x)| in f64, for the f32 argument x.
fn single_error(x: f32) -> f64 {
    let (s, c) = math::single::sincos(x);
    let (es, ec) = (f64::from(x).sin(), f64::from(x).cos());
    (f64::from(s) - es).abs().max((f64::from(c) - ec).abs())
}

#[test]
fn single_sincos_is_within_its_bound_on_a_million_angles() {
    // The bound the f32 error analysis charges each sin and cos (hinfgen_check::single).
    let bound = hinfgen_check::single::SINCOS_ERROR;
    let mut rng = Rng::new(0x05EE_DF32);
    let (mut worst, mut worst_libm) = ((0.0_f64, 0.0_f32), 0.0_f64);
    for k in 0..1_000_000 {
        // half where robot angles live, the rest up to the end of the fast path
        let span = if k % 2 == 0 { 8.0 } else { 5999.0 };
        #[allow(clippy::cast_possible_truncation)]
        let x = rng.uniform(-span, span) as f32;
        let e = single_error(x);
        if e > worst.0 {
            worst = (e, x);
        }
        let (ls, lc) = libm::sincosf(x);
        let el = (f64::from(ls) - f64::from(x).sin()).abs().max((f64::from(lc) - f64::from(x).cos()).abs());
        worst_libm = worst_libm.max(el);
    }
    println!("single sincos: worst {:e} at {:e}; libm sincosf: worst {worst_libm:e}", worst.0, worst.1);
    assert!(worst.0 <= bound, "|single::sincos − sin/cos| = {:e} > {bound:e} at x = {:e}", worst.0, worst.1);
}

#[test]
fn single_sincos_at_quadrant_boundaries_and_beyond_the_fast_path() {
    let bound = hinfgen_check::single::SINCOS_ERROR;
    for k in -7000_i32..=7000 {
        #[allow(clippy::cast_possible_truncation)]
        let x = (f64::from(k) * core::f64::consts::FRAC_PI_4) as f32;
        for y in [x, f32::from_bits(x.to_bits() + 1), f32::from_bits(x.to_bits().saturating_sub(1))] {
            let e = single_error(y);
            assert!(e <= bound, "|single::sincos − sin/cos| = {e:e} at x = {y:e}");
        }
    }
    for x in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
        let (s, c) = math::single::sincos(x);
        assert!(s.is_nan() && c.is_nan(), "sincos({x}) = ({s}, {c})");
    }
}
