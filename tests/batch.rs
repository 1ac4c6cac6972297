//! Batch evaluation (`ballcurve::batch`, `eval_many`, `deriv_many`, `sample_uniform`) against
//! exact rational arithmetic.
//!
//! Every `f64` (and `f32`) is an exact dyadic rational `m·2^e`, so the exact value of a Bézier curve
//! at a floating-point parameter is computable with `BigRational` from the definition
//! `c(t) = Σᵢ Vᵢ C(n,i) tⁱ (1 − t)ⁿ⁻ⁱ` with big integers (`m·2^e`), independently of the
//! library. The accuracy contract is
//! `|computed − exact| ≤ 1e−14 · size` with `size = maxᵢ ‖Vᵢ‖∞` (the polygon size).

use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{batch, AlphaCurve, BetaCurve, Curve, Error, Family, Point, Scalar};
use num_bigint::BigInt;
use num_traits::{ToPrimitive, Zero};
use proptest::prelude::*;

/// An exact dyadic rational `m · 2^e` (every finite float is one). Sums and products of
/// dyadics are dyadic, so Bernstein sums at float parameters are exact without any gcd work.
#[derive(Clone, Debug)]
struct Dy {
    m: BigInt,
    e: i64,
}

impl Dy {
    fn zero() -> Dy {
        Dy {
            m: BigInt::zero(),
            e: 0,
        }
    }
    fn int(k: u64) -> Dy {
        Dy {
            m: BigInt::from(k),
            e: 0,
        }
    }
    fn add(&self, o: &Dy) -> Dy {
        let e = self.e.min(o.e);
        Dy {
            m: (&self.m << (self.e - e) as usize) + (&o.m << (o.e - e) as usize),
            e,
        }
    }
    fn neg(&self) -> Dy {
        Dy {
            m: -&self.m,
            e: self.e,
        }
    }
    fn mul(&self, o: &Dy) -> Dy {
        Dy {
            m: &self.m * &o.m,
            e: self.e + o.e,
        }
    }
    /// Nearest `f64` (to within a relative 2⁻⁶⁰, enough for error ratios).
    fn to_f64(&self) -> f64 {
        let bits = self.m.bits() as i64;
        let shift = (bits - 62).max(0);
        let top = (&self.m >> shift as usize).to_f64().unwrap_or(f64::NAN);
        top * 2f64.powi((self.e + shift).clamp(-1070, 1020) as i32)
    }
}

/// `x` exactly.
fn q(x: f64) -> Dy {
    assert!(x.is_finite(), "non-finite {x}");
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = (bits & ((1 << 52) - 1)) as i64;
    let (m, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | 1 << 52, exp - 1075)
    };
    let m = if x.is_sign_negative() { -m } else { m };
    Dy {
        m: BigInt::from(m),
        e,
    }
}

fn binom(n: usize, k: usize) -> Dy {
    let mut r: u64 = 1;
    for i in 0..k {
        r = r * (n - i) as u64 / (i + 1) as u64;
    }
    Dy::int(r)
}

/// `[x⁰, x¹, …, xᵐ]` exactly.
fn powers(x: &Dy, m: usize) -> Vec<Dy> {
    let mut p = vec![Dy::int(1)];
    for i in 0..m {
        let next = p[i].mul(x);
        p.push(next);
    }
    p
}

/// Exact `Σᵢ wᵢ C(m,i) tⁱ (1 − t)ᵐ⁻ⁱ` for exact weights `w` (degree `m = w.len() − 1`).
fn bernstein_sum(w: &[Dy], t: f64) -> Dy {
    let m = w.len() - 1;
    let t = q(t);
    let s = Dy::int(1).add(&t.neg());
    let (tp, sp) = (powers(&t, m), powers(&s, m));
    let mut acc = Dy::zero();
    for (i, wi) in w.iter().enumerate() {
        acc = acc.add(&binom(m, i).mul(wi).mul(&tp[i]).mul(&sp[m - i]));
    }
    acc
}

/// Exact `Σᵢ vᵢ C(n,i) tⁱ (1 − t)ⁿ⁻ⁱ` for one coordinate.
fn bezier_exact(v: &[f64], t: f64) -> Dy {
    let w: Vec<Dy> = v.iter().map(|&x| q(x)).collect();
    bernstein_sum(&w, t)
}

/// Exact derivative `n Σᵢ (vᵢ₊₁ − vᵢ) C(n−1,i) tⁱ (1 − t)ⁿ⁻¹⁻ⁱ` for one coordinate.
fn bezier_deriv_exact(v: &[f64], t: f64) -> Dy {
    let n = Dy::int((v.len() - 1) as u64);
    let w: Vec<Dy> = v
        .windows(2)
        .map(|p| q(p[1]).add(&q(p[0]).neg()).mul(&n))
        .collect();
    bernstein_sum(&w, t)
}

fn coords<P: Point>(pts: &[P], k: usize) -> Vec<f64> {
    pts.iter().map(|p| p.coord(k).to_f64()).collect()
}

fn size<P: Point>(pts: &[P]) -> f64 {
    pts.iter().map(|p| p.max_abs().to_f64()).fold(0.0, f64::max)
}

/// Largest `|got − exact| / size` over the points and coordinates.
fn rel_error<P: Point>(
    poly: &[P],
    ts: &[P::Scalar],
    got: &[P],
    exact: impl Fn(&[f64], f64) -> Dy,
    size: f64,
) -> f64 {
    let mut worst = 0.0_f64;
    for k in 0..P::DIM {
        let v = coords(poly, k);
        for (t, g) in ts.iter().zip(got) {
            let e = exact(&v, t.to_f64());
            let err = q(g.coord(k).to_f64()).add(&e.neg()).to_f64().abs();
            worst = worst.max(err / size);
        }
    }
    worst
}

fn params(m: usize) -> Vec<f64> {
    // Includes the endpoints, t = 1/2 and values on both sides of the switch.
    let mut ts: Vec<f64> = (0..m).map(|i| i as f64 / (m - 1) as f64).collect();
    ts.extend([0.5, 0.5 - 1e-12, 0.5 + 1e-12, 1e-9, 1.0 - 1e-9, 0.25, 0.75]);
    ts
}

fn dvec2_polygon() -> impl Strategy<Value = Vec<DVec2>> {
    (1usize..=24).prop_flat_map(|n| {
        prop::collection::vec((-1.0f64..1.0, -1.0f64..1.0), n + 1)
            .prop_map(|v| v.into_iter().map(|(x, y)| DVec2::new(x, y)).collect())
    })
}

const CONTRACT: f64 = 1e-14;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// `batch::eval_many` on Bézier polygons of every degree 1..=24 is within the contract.
    #[test]
    fn eval_many_exact_any_degree(poly in dvec2_polygon(), ts in prop::collection::vec(0.0f64..=1.0, 1..20)) {
        let mut out = vec![DVec2::ZERO; ts.len()];
        batch::eval_many(&poly, &ts, &mut out).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let err = rel_error(&poly, &ts, &out, bezier_exact, size(&poly));
        prop_assert!(err <= CONTRACT, "degree {}: error {err:e} × size", poly.len() - 1);
    }

    /// Far from the origin: coordinates near 10⁶ with a polygon of extent ~1. The error stays
    /// within the contract and within a few ulps of 10⁶ (the final rounding of `r + …`).
    #[test]
    fn eval_many_far_from_origin(poly in dvec2_polygon(), ts in prop::collection::vec(0.0f64..=1.0, 1..12)) {
        let far: Vec<DVec2> = poly.iter().map(|p| *p + DVec2::new(1.0e6, -1.0e6)).collect();
        let mut out = vec![DVec2::ZERO; ts.len()];
        batch::eval_many(&far, &ts, &mut out).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let s = size(&far);
        let err = rel_error(&far, &ts, &out, bezier_exact, s);
        prop_assert!(err <= CONTRACT, "error {err:e} × size");
        // Absolute error at most 4 ulp(10⁶) = 4.7e−10: the extent, not the offset, drives it.
        prop_assert!(err * s <= 4.0 * f64::EPSILON * 1.0e6 * 2.0, "abs error {:e}", err * s);
    }

    /// `batch::deriv_many` against the exact derivative, relative to the hodograph's size.
    #[test]
    fn deriv_many_exact(poly in dvec2_polygon(), ts in prop::collection::vec(0.0f64..=1.0, 1..12)) {
        let n = poly.len() - 1;
        let hsize = poly.windows(2).map(|w| (w[1] - w[0]).abs().max_element() * n as f64).fold(0.0, f64::max);
        prop_assume!(hsize > 0.0);
        let mut out = vec![DVec2::ZERO; ts.len()];
        batch::deriv_many(&poly, &ts, &mut out).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let err = rel_error(&poly, &ts, &out, bezier_deriv_exact, hsize);
        prop_assert!(err <= CONTRACT, "degree {n}: derivative error {err:e} × hodograph size");
    }

    /// The sextic curves' `eval_many` / `deriv_many` agree with the exact value of their
    /// Bézier polygon `V = P·M` and with the single-point `eval` / `deriv`.
    #[test]
    fn sextic_curves(pts in prop::collection::vec((-4.0f64..4.0, -4.0f64..4.0), 7),
                     alpha in -0.6f64..=1.0, beta in -1.9f64..=1.0,
                     ts in prop::collection::vec(-0.25f64..=1.25, 1..16)) {
        let mut p = [DVec2::ZERO; 7];
        for (d, (x, y)) in p.iter_mut().zip(pts) { *d = DVec2::new(x, y); }
        let a = AlphaCurve::new(p, alpha).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let b = BetaCurve::new(p, beta).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let inside: Vec<f64> = ts.iter().map(|t| t.clamp(0.0, 1.0)).collect();
        for (v, eval_many, eval) in [
            (a.to_bezier(), &(|t: &[f64], o: &mut [DVec2]| a.eval_many(t, o)) as &dyn Fn(&[f64], &mut [DVec2]) -> Result<(), Error>, &(|t| a.eval(t)) as &dyn Fn(f64) -> DVec2),
            (b.to_bezier(), &|t: &[f64], o: &mut [DVec2]| b.eval_many(t, o), &|t| b.eval(t)),
        ] {
            let mut out = vec![DVec2::ZERO; inside.len()];
            eval_many(&inside, &mut out).map_err(|e| TestCaseError::fail(e.to_string()))?;
            let s = size(&v);
            let err = rel_error(&v, &inside, &out, bezier_exact, s);
            prop_assert!(err <= CONTRACT, "error {err:e} × size");
            // Extrapolation (t outside [0, 1]) agrees with the single-point scheme.
            let mut out = vec![DVec2::ZERO; ts.len()];
            eval_many(&ts, &mut out).map_err(|e| TestCaseError::fail(e.to_string()))?;
            for (&t, o) in ts.iter().zip(&out) {
                prop_assert!(
                    approx::abs_diff_eq!(*o, eval(t), epsilon = 1e-13 * s),
                    "t = {t}: {:e}",
                    (*o - eval(t)).abs().max_element()
                );
            }
        }
        let v = a.to_bezier();
        let mut d = vec![DVec2::ZERO; inside.len()];
        a.deriv_many(&inside, &mut d).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let hsize = v.windows(2).map(|w| (w[1] - w[0]).abs().max_element() * 6.0).fold(0.0, f64::max);
        if hsize > 0.0 {
            let err = rel_error(&v, &inside, &d, bezier_deriv_exact, hsize);
            prop_assert!(err <= CONTRACT, "derivative error {err:e}");
        }
    }

    /// `f32` points: same scheme, the contract scaled to `f32` (16 ε_f32 × size).
    #[test]
    fn eval_many_f32(pts in prop::collection::vec((-1.0f32..1.0, -1.0f32..1.0), 2..=25),
                     ts in prop::collection::vec(0.0f32..=1.0, 1..12)) {
        let poly: Vec<Vec2> = pts.into_iter().map(|(x, y)| Vec2::new(x, y)).collect();
        let mut out = vec![Vec2::ZERO; ts.len()];
        batch::eval_many(&poly, &ts, &mut out).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let err = rel_error(&poly, &ts, &out, bezier_exact, size(&poly));
        prop_assert!(err <= 16.0 * f32::EPSILON as f64, "degree {}: error {err:e}", poly.len() - 1);
    }
}

/// The worst-conditioned polygons for the centred power form: every `Vᵢ − r = ±D`. All
/// `2^(n+1)` sign patterns for `n ≤ 8` (the degrees that use it), at many parameters.
#[test]
fn power_form_worst_sign_polygons() {
    let ts = params(65);
    let mut worst = 0.0_f64;
    for n in 1..=batch::POWER_MAX_DEGREE {
        for mask in 0u32..(1 << (n + 1)) {
            // Offset 3 so the reference point is not the origin; size = 4.
            let poly: Vec<f64> = (0..=n)
                .map(|i| if mask >> i & 1 == 1 { 4.0 } else { 2.0 })
                .collect();
            let mut out = vec![0.0; ts.len()];
            batch::eval_many(&poly, &ts, &mut out).unwrap_or_else(|e| panic!("{e}"));
            worst = worst.max(rel_error(&poly, &ts, &out, bezier_exact, 4.0));
        }
    }
    eprintln!("power form, sign polygons n ≤ 8: max error {worst:e} × size");
    assert!(worst <= CONTRACT, "{worst:e}");
}

/// Sextic curves far from the origin (coordinates ≈ 10⁶, extent ≈ 1).
#[test]
fn sextic_far_from_origin() {
    let base = DVec2::new(1.0e6 + 0.375, 2.0e6 - 0.625);
    let p = [
        (0.0, 0.0),
        (0.2, 1.0),
        (0.5, -0.4),
        (0.9, 0.8),
        (1.1, -0.3),
        (1.4, 0.6),
        (1.7, 0.1),
    ]
    .map(|(x, y)| base + DVec2::new(x, y));
    let c = AlphaCurve::new(p, 0.3).unwrap_or_else(|e| panic!("{e}"));
    let ts = params(101);
    let mut out = vec![DVec2::ZERO; ts.len()];
    c.eval_many(&ts, &mut out).unwrap_or_else(|e| panic!("{e}"));
    let v = c.to_bezier();
    let s = size(&v);
    let err = rel_error(&v, &ts, &out, bezier_exact, s);
    eprintln!(
        "sextic at 1e6: error {err:e} × size ({:e} absolute)",
        err * s
    );
    assert!(err <= CONTRACT);
}

/// A parameter's result does not depend on its position (full chunk or padded tail), and
/// matches a one-element call; every length 0..=3·LANES+1 is exercised.
#[test]
fn chunking_is_invisible() {
    let poly: Vec<DVec3> = (0..7)
        .map(|i| DVec3::new(i as f64, (i * i) as f64 * 0.1, 1.0 - i as f64))
        .collect();
    let c = Curve::new(Family::Alpha(0.25), &poly).unwrap_or_else(|e| panic!("{e}"));
    let big = Curve::bezier(
        &(0..20)
            .map(|i| DVec3::splat(i as f64).with_y((i % 3) as f64))
            .collect::<Vec<_>>(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    for curve in [c, big] {
        for len in 0..=3 * batch::LANES + 1 {
            let ts: Vec<f64> = (0..len).map(|i| (i as f64 * 0.137).fract()).collect();
            let mut out = vec![DVec3::ZERO; len];
            curve
                .eval_many(&ts, &mut out)
                .unwrap_or_else(|e| panic!("{e}"));
            for (&t, o) in ts.iter().zip(&out) {
                let mut one = [DVec3::ZERO];
                curve
                    .eval_many(&[t], &mut one)
                    .unwrap_or_else(|e| panic!("{e}"));
                assert_eq!(*o, one[0], "len {len}, t = {t}");
            }
        }
    }
}

#[test]
fn sample_uniform_is_eval_many_at_i_over_m() {
    let p = [0., 1., 2., 3., 4., 5., 6.].map(|x| Vec2::new(x, (x * 0.7).sin()));
    let c = BetaCurve::new(p, -0.5).unwrap_or_else(|e| panic!("{e}"));
    for len in [0usize, 1, 2, 3, 7, 8, 9, 49, 100] {
        let mut got = vec![Vec2::ZERO; len];
        c.sample_uniform(&mut got);
        let m = len.saturating_sub(1).max(1) as f32;
        let ts: Vec<f32> = (0..len)
            .map(|i| if len == 1 { 0.0 } else { i as f32 / m })
            .collect();
        let mut want = vec![Vec2::ZERO; len];
        c.eval_many(&ts, &mut want)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(got, want, "len {len}");
        if len >= 2 {
            assert_eq!(ts[len - 1], 1.0);
        }
    }
    // The free function and the runtime-degree curve do the same.
    let v = c.to_bezier();
    let mut a = [Vec2::ZERO; 13];
    let mut b = [Vec2::ZERO; 13];
    batch::sample_uniform(&v, &mut a).unwrap_or_else(|e| panic!("{e}"));
    Curve::bezier(&v)
        .unwrap_or_else(|e| panic!("{e}"))
        .sample_uniform(&mut b);
    assert_eq!(a, b);
}

#[test]
fn errors_not_panics() {
    let c = AlphaCurve::new([DVec2::ONE; 7], 0.5).unwrap_or_else(|e| panic!("{e}"));
    let mut out = [DVec2::ZERO; 3];
    assert_eq!(
        c.eval_many(&[0.0, 1.0], &mut out),
        Err(Error::Length {
            name: "out",
            expected: 2,
            actual: 3
        })
    );
    assert!(matches!(
        c.deriv_many(&[0.0; 4], &mut out),
        Err(Error::Length { .. })
    ));
    let g = c.to_curve();
    assert!(matches!(
        g.eval_many(&[0.0; 4], &mut out),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        g.deriv_many(&[0.0; 2], &mut out),
        Err(Error::Length { .. })
    ));
    let none: [f64; 0] = [];
    assert!(matches!(
        batch::eval_many(&none, &[0.5], &mut [0.0]),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        batch::eval_many(&[1.0; 26], &[0.5], &mut [0.0]),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        batch::deriv_many(&[1.0; 1], &[0.5], &mut [0.0]),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        batch::sample_uniform(&none, &mut [0.0]),
        Err(Error::Degree { .. } | Error::Length { .. })
    ));
    // Empty batches are fine; NaN parameters give NaN points.
    assert_eq!(c.eval_many(&[], &mut []), Ok(()));
    let mut o = [DVec2::ZERO; 1];
    c.eval_many(&[f64::NAN], &mut o)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(o[0].is_nan());
}

/// Degree 1: the derivative is constant; `deriv_many` returns `V₁ − V₀` everywhere.
#[test]
fn degree_one_derivative() {
    let mut out = [DVec2::ZERO; 10];
    let ts: Vec<f64> = (0..10).map(|i| i as f64 / 9.0).collect();
    batch::deriv_many(
        &[DVec2::new(1.0, 2.0), DVec2::new(4.0, -2.0)],
        &ts,
        &mut out,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(out.iter().all(|d| *d == DVec2::new(3.0, -4.0)));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A prepared `Sampler` gives bit for bit what the one-shot functions give, for the
    /// curve, its derivative and uniform sampling, at every degree 1..=24.
    #[test]
    fn sampler_is_the_one_shot_functions(poly in dvec2_polygon(), ts in prop::collection::vec(-0.5f64..=1.5, 0..40), m in 0usize..30) {
        let fail = |e: Error| TestCaseError::fail(e.to_string());
        let s = batch::Sampler::new(&poly).map_err(fail)?;
        let d = batch::Sampler::derivative(&poly).map_err(fail)?;
        prop_assert_eq!(s.degree(), poly.len() - 1);
        prop_assert_eq!(d.degree(), poly.len() - 2);
        let (mut a, mut b) = (vec![DVec2::ZERO; ts.len()], vec![DVec2::ZERO; ts.len()]);
        s.eval_many(&ts, &mut a).map_err(fail)?;
        batch::eval_many(&poly, &ts, &mut b).map_err(fail)?;
        prop_assert_eq!(&a, &b);
        d.eval_many(&ts, &mut a).map_err(fail)?;
        batch::deriv_many(&poly, &ts, &mut b).map_err(fail)?;
        prop_assert_eq!(&a, &b);
        let (mut u, mut w) = (vec![DVec2::ZERO; m], vec![DVec2::ZERO; m]);
        s.sample_uniform(&mut u);
        batch::sample_uniform(&poly, &mut w).map_err(fail)?;
        prop_assert_eq!(u, w);
    }

    /// `t = 0` and `t = 1` give the polygon's end points exactly (finding 9 of ACCURACY.md),
    /// wherever they sit in a chunk, for tiny end points beside a large polygon, far from the
    /// origin, in `f64` and `f32`; the derivative gives `n (V₁ − V₀)` and `n (Vₙ − Vₙ₋₁)`.
    #[test]
    fn end_points_are_exact(poly in dvec2_polygon(), scale in prop::sample::select(vec![1e-30, 1e-20, 1.0, 1e6]),
                            offset in prop::sample::select(vec![0.0, 1e6]), pos in 0usize..20) {
        let fail = |e: Error| TestCaseError::fail(e.to_string());
        let n = poly.len() - 1;
        let mut v: Vec<DVec2> = poly.iter().map(|p| *p + DVec2::splat(offset)).collect();
        // Tiny end points: the reference-point shift would round them to 0 (finding 9).
        v[0] *= scale;
        v[n] *= scale;
        let mut ts = vec![0.37; 20];
        ts[pos] = 0.0;
        ts[19 - pos] = 1.0;
        let mut out = vec![DVec2::ZERO; 20];
        batch::eval_many(&v, &ts, &mut out).map_err(fail)?;
        prop_assert_eq!(out[pos], v[0]);
        prop_assert_eq!(out[19 - pos], v[n]);
        batch::deriv_many(&v, &ts, &mut out).map_err(fail)?;
        prop_assert_eq!(out[pos], (v[1] - v[0]) * n as f64);
        prop_assert_eq!(out[19 - pos], (v[n] - v[n - 1]) * n as f64);
        let mut u = vec![DVec2::ZERO; pos + 2];
        batch::sample_uniform(&v, &mut u).map_err(fail)?;
        prop_assert_eq!(u[0], v[0]);
        prop_assert_eq!(u[pos + 1], v[n]);
        let v32: Vec<Vec2> = v.iter().map(|p| p.as_vec2()).collect();
        let ts32: Vec<f32> = ts.iter().map(|&t| t as f32).collect();
        let mut o32 = vec![Vec2::ZERO; 20];
        batch::eval_many(&v32, &ts32, &mut o32).map_err(fail)?;
        prop_assert_eq!(o32[pos], v32[0]);
        prop_assert_eq!(o32[19 - pos], v32[n]);
    }
}

/// The curve types' batch methods interpolate the end points of their Bézier polygon
/// exactly, as the single-point `eval` does, on the polygon of ACCURACY.md's finding 9.
#[test]
fn curves_interpolate_end_points() {
    let v = [
        DVec2::new(1e-20, 3.0),
        DVec2::new(1.0, 1e-30),
        DVec2::new(1e-20, 1e-25),
    ];
    let mut out = [DVec2::ZERO; 9];
    let ts = [0.0, 1.0, 0.0, 0.5, 1.0, 0.0, 0.0, 1.0, 1.0];
    batch::eval_many(&v, &ts, &mut out).unwrap_or_else(|e| panic!("{e}"));
    for (o, &t) in out.iter().zip(&ts) {
        if t == 0.0 {
            assert_eq!(*o, v[0]);
        } else if t == 1.0 {
            assert_eq!(*o, v[2]);
        }
    }
    let p = [0., 1., 2., 3., 4., 5., 6.].map(|x| DVec2::new(x * 1e-3 + 1e6, (x * 0.7).sin()));
    let a = AlphaCurve::new(p, 0.3).unwrap_or_else(|e| panic!("{e}"));
    let b = BetaCurve::new(p, -1.5).unwrap_or_else(|e| panic!("{e}"));
    let c = Curve::new(Family::Alpha(0.3), &p).unwrap_or_else(|e| panic!("{e}"));
    let mut o = [DVec2::ZERO; 2];
    for (bez, res) in [
        (a.to_bezier(), a.eval_many(&[0.0, 1.0], &mut o).map(|()| o)),
        (b.to_bezier(), b.eval_many(&[0.0, 1.0], &mut o).map(|()| o)),
    ] {
        let res = res.unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(res, [bez[0], bez[6]]);
    }
    c.eval_many(&[0.0, 1.0], &mut o)
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(o, [a.eval(0.0), a.eval(1.0)]);
}
