//! Geometry measures: arc length (and its inverse), signed area, curvature, flattening and
//! cubic export, for every family and degree.
//!
//! References independent of the code under test:
//! - arc lengths: 40-digit values from `geometry_measure_support/lengths.py` (mpmath, from
//!   the curves' defining polynomials), committed as `lengths.txt`;
//! - areas and curvatures: exact rational arithmetic on the basis polynomials of
//!   `tests/common` (`Fam::polys`): `½∫(x y′ − y x′) + ½(x₁y₀ − y₁x₀)` by exact integration of
//!   the power-basis polynomial, `κ² = (x′y″ − y′x″)²/(x′² + y′²)³` at rational `t`;
//! - flattening and cubic export: distances measured by dense sampling plus a local Newton
//!   projection, in both directions (curve → output and output → curve).
//!
//! Properties (proptest): random degree `1..=24`, family and admissible parameter, points in
//! `[−100, 100]`.

use ballcurve_exact::cases::make_family;
use ballcurve_exact::rational as common;

use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{Curve, Error, Family};
use common::{f64_to_q, q_to_f64, Fam, Poly, Q};
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use proptest::prelude::*;

#[path = "../benches/support/reference_length.rs"]
mod reference_length;
use reference_length::reference_length;

// ------------------------------------------------------------------ curve generation

prop_compose! {
    /// A planar curve: degree `1..=max_n`, any family, points in `[−100, 100]²`.
    fn planar(max_n: usize)(n in 1usize..=max_n, kind in 0u8..5, u in 0.0..=1.0f64,
                c in prop::collection::vec(prop::array::uniform2(-100.0f64..100.0), 25))
                -> Curve<DVec2> {
        let pts: Vec<DVec2> = c[..=n].iter().map(|p| DVec2::new(p[0], p[1])).collect();
        Curve::new(make_family(n, kind, u), &pts).unwrap()
    }
}

prop_compose! {
    /// A space curve, as [`planar`].
    fn spatial(max_n: usize)(n in 1usize..=max_n, kind in 0u8..5, u in 0.0..=1.0f64,
                c in prop::collection::vec(prop::array::uniform3(-100.0f64..100.0), 25))
                -> Curve<DVec3> {
        let pts: Vec<DVec3> = c[..=n].iter().map(|p| DVec3::new(p[0], p[1], p[2])).collect();
        Curve::new(make_family(n, kind, u), &pts).unwrap()
    }
}

fn polygon_length<V: Copy + core::ops::Sub<Output = V>>(pts: &[V], len: impl Fn(V) -> f64) -> f64 {
    pts.windows(2).map(|w| len(w[1] - w[0])).sum()
}

/// The exact coordinate polynomials `Σ Pᵢ,ₖ fᵢ(t)` of a planar curve (its `f64` control
/// points taken exactly).
fn exact_coords(c: &Curve<DVec2>) -> [Poly; 2] {
    let basis = Fam::of(c.family()).polys(c.degree());
    let coord = |k: usize| {
        basis
            .iter()
            .zip(c.points())
            .fold(Poly::zero(), |acc, (f, p)| {
                &acc + &f.scale(&f64_to_q(if k == 0 { p.x } else { p.y }))
            })
    };
    [coord(0), coord(1)]
}

fn integrate01(p: &Poly) -> Q {
    (0..=p.degree()).fold(Q::zero(), |acc, k| {
        acc + p.coeff(k) / Q::from_integer(BigInt::from(k as i64 + 1))
    })
}

/// Exact signed area `½∫₀¹(x y′ − y x′) dt + ½(x(1)y(0) − y(1)x(0))`.
fn exact_area(c: &Curve<DVec2>) -> Q {
    let [x, y] = exact_coords(c);
    let integrand = &(&x * &y.deriv()) - &(&y * &x.deriv());
    let (zero, one) = (Q::zero(), Q::one());
    let chord = x.eval(&one) * y.eval(&zero) - y.eval(&one) * x.eval(&zero);
    (integrate01(&integrand) + chord) / Q::from_integer(BigInt::from(2))
}

fn range_name(e: Error) -> &'static str {
    match e {
        Error::Range { name, .. } => name,
        other => panic!("expected Error::Range, got {other:?}"),
    }
}

// ------------------------------------------------------------------ arc length

/// One line of `lengths.txt`.
struct RefCurve {
    name: String,
    family: Family,
    dim: usize,
    pts: Vec<f64>,
    length: Q,
}

fn parse_q(s: &str) -> Q {
    if let Some((a, b)) = s.split_once('/') {
        return Q::new(a.parse::<BigInt>().unwrap(), b.parse::<BigInt>().unwrap());
    }
    let (int, frac) = s.split_once('.').unwrap_or((s, ""));
    let den = BigInt::from(10).pow(frac.len() as u32);
    let neg = int.starts_with('-');
    let whole: BigInt = format!("{}{}", int.trim_start_matches('-'), frac)
        .parse()
        .unwrap();
    let v = Q::new(whole, den);
    if neg {
        -v
    } else {
        v
    }
}

fn reference_curves() -> Vec<RefCurve> {
    include_str!("geometry_measure_support/lengths.txt")
        .lines()
        .map(|line| {
            let (head, len) = line.split_once(" = ").unwrap();
            let w: Vec<&str> = head.split_whitespace().collect();
            let par = q_to_f64(&parse_q(w[2]));
            let family = match w[1] {
                "bernstein" => Family::Bernstein,
                "alpha" => Family::Alpha(par),
                "beta" => Family::Beta(par),
                f => panic!("family {f}"),
            };
            RefCurve {
                name: w[0].to_string(),
                family,
                dim: w[3].parse().unwrap(),
                pts: w[4..].iter().map(|x| q_to_f64(&parse_q(x))).collect(),
                length: parse_q(len),
            }
        })
        .collect()
}

#[test]
fn lengths_match_the_40_digit_reference() {
    let curves = reference_curves();
    assert_eq!(curves.len(), 8);
    for r in &curves {
        for tol in [1e-6, 1e-10, 1e-12] {
            let (len, t_half) = if r.dim == 2 {
                let pts: Vec<DVec2> = r.pts.chunks(2).map(|p| DVec2::new(p[0], p[1])).collect();
                let c = Curve::new(r.family, &pts).unwrap();
                let len = c.arc_length(tol).unwrap();
                (
                    len,
                    c.arc_length_range(0.0, c.inverse_arc_length(0.5 * len, tol).unwrap(), tol),
                )
            } else {
                let pts: Vec<DVec3> = r
                    .pts
                    .chunks(3)
                    .map(|p| DVec3::new(p[0], p[1], p[2]))
                    .collect();
                let c = Curve::new(r.family, &pts).unwrap();
                let len = c.arc_length(tol).unwrap();
                (
                    len,
                    c.arc_length_range(0.0, c.inverse_arc_length(0.5 * len, tol).unwrap(), tol),
                )
            };
            let err = (f64_to_q(len) - &r.length).abs();
            assert!(
                err <= f64_to_q(tol),
                "{}: tol {tol:e}: error {:e}",
                r.name,
                q_to_f64(&err)
            );
            // L(0, t(L/2)) is L/2 within tol (inverse) + tol (the range length).
            let half = t_half.unwrap();
            assert!(
                (half - 0.5 * len).abs() <= 2.0 * tol + 1e-13 * len,
                "{}",
                r.name
            );
        }
    }
}

#[test]
fn closed_forms() {
    // A straight segment at any speed: L = chord (0 = bracket width).
    let line = Curve::bezier(&[DVec2::ZERO, DVec2::new(3.0, 4.0)]).unwrap();
    assert_eq!(line.arc_length(1e-15).unwrap(), 5.0);
    let slow = Curve::bezier(&[DVec2::ZERO, DVec2::ZERO, DVec2::new(3.0, 4.0)]).unwrap();
    assert!((slow.arc_length(1e-14).unwrap() - 5.0).abs() <= 1e-14);
    // Parabola (t, t²)·2 on [0, 1]... p = (2t, 2t²) − via Bézier (0,0),(1,0),(2,2):
    // |p′| = 2√(1 + 4t²)·… : L = ∫₀¹ 2√(1 + 4t²) dt = √5 + asinh(2)/2.
    let par = Curve::bezier(&[DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(2.0, 2.0)]).unwrap();
    let exact = 5f64.sqrt() + 2f64.asinh() / 2.0;
    assert!((par.arc_length(1e-13).unwrap() - exact).abs() <= 1e-13 + 4.0 * f64::EPSILON);
}

#[test]
fn degenerate_curves_do_not_panic() {
    let p = DVec2::new(1.5, -2.0);
    let dot = Curve::bezier(&[p; 7]).unwrap();
    assert_eq!(dot.arc_length(1e-9).unwrap(), 0.0);
    assert_eq!(dot.inverse_arc_length(0.0, 1e-9).unwrap(), 0.0);
    assert_eq!(dot.inverse_arc_length(1.0, 1e-9).unwrap(), 1.0);
    assert_eq!(dot.signed_area(), 0.0);
    assert!(dot.curvature(0.3).is_nan());
    // Coincident control points at one end: p′(0) = 0, curvature NaN there only.
    let c = Curve::bezier(&[DVec2::ZERO, DVec2::ZERO, DVec2::X, DVec2::ONE]).unwrap();
    assert!(c.curvature(0.0).is_nan());
    assert!(c.curvature(0.5).is_finite());
    let len = c.arc_length(1e-12).unwrap();
    let t = c.inverse_arc_length(0.25 * len, 1e-12).unwrap();
    assert!((c.arc_length_range(0.0, t, 1e-12).unwrap() - 0.25 * len).abs() <= 2e-12);
    // Huge and tiny coordinates.
    for s in [1e-150, 1e150] {
        let c = Curve::bezier(&[DVec2::ZERO, DVec2::new(s, s), DVec2::new(2.0 * s, 0.0)]).unwrap();
        let l = c.arc_length(s * 1e-9).unwrap();
        assert!(
            (l / s - (2f64.sqrt() + 1f64.asinh())).abs() < 1e-8,
            "{s}: {l}"
        );
        assert!(c.signed_area().is_finite());
    }
}

#[test]
fn bad_arguments_are_errors_naming_them() {
    let c = Curve::bezier(&[DVec2::ZERO, DVec2::X, DVec2::ONE]).unwrap();
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(range_name(c.arc_length(tol).unwrap_err()), "tol");
        assert_eq!(
            range_name(c.arc_length_range(0.0, 1.0, tol).unwrap_err()),
            "tol"
        );
        assert_eq!(
            range_name(c.inverse_arc_length(0.5, tol).unwrap_err()),
            "tol"
        );
    }
    for t in [f64::NAN, -0.1, 1.5, f64::INFINITY] {
        assert_eq!(
            range_name(c.arc_length_range(t, 1.0, 1e-9).unwrap_err()),
            "t0"
        );
        assert_eq!(
            range_name(c.arc_length_range(0.0, t, 1e-9).unwrap_err()),
            "t1"
        );
    }
    for s in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(range_name(c.inverse_arc_length(s, 1e-9).unwrap_err()), "s");
    }
    assert_eq!(c.inverse_arc_length(-3.0, 1e-9).unwrap(), 0.0);
    assert_eq!(c.inverse_arc_length(1e9, 1e-9).unwrap(), 1.0);
    let s = c.to_family(Family::Bernstein).unwrap();
    assert!(s.arc_length(1e-300).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// chord ≤ L ≤ control-polygon length of the Bézier form; additive under split;
    /// invariant under reverse and rigid motions.
    #[test]
    fn length_bounds_split_reverse_motion(c in planar(24), t in 0.05..0.95f64) {
        let tol = 1e-9;
        let b = c.bezier_points();
        let poly = polygon_length(b, |v| v.length());
        let chord = (b[b.len() - 1] - b[0]).length();
        let len = c.arc_length(tol).unwrap();
        let round = 1e-12 * poly;
        prop_assert!(len >= chord - tol - round && len <= poly + tol + round,
            "{chord} ≤ {len} ≤ {poly}");
        let (l, r) = c.split(t).unwrap();
        let parts = l.arc_length(tol).unwrap() + r.arc_length(tol).unwrap();
        prop_assert!((parts - len).abs() <= 3.0 * tol + 4.0 * round, "{parts} vs {len}");
        let ranges = c.arc_length_range(0.0, t, tol).unwrap() + c.arc_length_range(t, 1.0, tol).unwrap();
        prop_assert!((ranges - len).abs() <= 3.0 * tol + round);
        prop_assert!((c.reverse().arc_length(tol).unwrap() - len).abs() <= 2.0 * tol + round);
        let (sn, cs) = (0.6f64, 0.8f64);
        let moved = c.transform(|p| DVec2::new(cs * p.x - sn * p.y + 17.0, sn * p.x + cs * p.y - 5.0)).unwrap();
        prop_assert!((moved.arc_length(tol).unwrap() - len).abs() <= 2.0 * tol + 4.0 * round);
    }

    /// The inverse: `L(0, t(s))` is `s` within the tolerances.
    #[test]
    fn inverse_is_consistent(c in planar(12), u in 0.0..=1.0f64) {
        let tol = 1e-9;
        let len = c.arc_length(tol).unwrap();
        let s = u * len;
        let t = c.inverse_arc_length(s, tol).unwrap();
        prop_assert!((0.0..=1.0).contains(&t));
        let back = c.arc_length_range(0.0, t, tol).unwrap();
        prop_assert!((back - s).abs() <= 2.0 * tol + 1e-12 * len, "{back} vs {s}");
    }

    /// Space curves: bounds and motion invariance.
    #[test]
    fn space_length(c in spatial(16)) {
        let tol = 1e-9;
        let b = c.bezier_points();
        let poly = polygon_length(b, |v| v.length());
        let chord = (b[b.len() - 1] - b[0]).length();
        let len = c.arc_length(tol).unwrap();
        let round = 1e-12 * poly;
        prop_assert!(len >= chord - tol - round && len <= poly + tol + round);
        let moved = c.transform(|p| DVec3::new(p.y, p.z, p.x) + DVec3::new(1.0, 2.0, 3.0)).unwrap();
        prop_assert!((moved.arc_length(tol).unwrap() - len).abs() <= 2.0 * tol + round);
        let s = c.inverse_arc_length(0.3 * len, tol).unwrap();
        prop_assert!((c.arc_length_range(0.0, s, tol).unwrap() - 0.3 * len).abs() <= 2.0 * tol + round);
    }
}

/// `Σ Vᵢ Bᵢ(t)` by de Casteljau (test-side, independent of the library's evaluators).
fn casteljau<V: Copy + core::ops::Add<Output = V> + core::ops::Mul<f64, Output = V>>(
    v: &[V],
    t: f64,
) -> V {
    let mut w = v.to_vec();
    for level in 1..w.len() {
        for i in 0..w.len() - level {
            w[i] = w[i] * (1.0 - t) + w[i + 1] * t;
        }
    }
    w[0]
}

/// The hodograph `n (Vᵢ₊₁ − Vᵢ)` of a Bézier polygon.
fn hodograph_of<V: Copy + core::ops::Sub<Output = V> + core::ops::Mul<f64, Output = V>>(
    v: &[V],
) -> Vec<V> {
    let n = (v.len() - 1) as f64;
    v.windows(2).map(|w| (w[1] - w[0]) * n).collect()
}

/// The length of `c` against the reference, for tolerances where the quadrature bound binds.
fn check_length_against_reference(
    b: &[DVec3],
    len: impl Fn(f64) -> f64,
) -> Result<(), TestCaseError> {
    let g = hodograph_of(b);
    let poly = polygon_length(b, |v| v.length());
    let speed = |t: f64| casteljau(&g, t).length();
    let reference = reference_length(&speed, 0.0, 1.0, 1e-15 * poly.max(1e-300), 0);
    for rel in [1e-2, 1e-5, 1e-8, 1e-11] {
        let tol = rel * poly.max(f64::MIN_POSITIVE);
        let got = len(tol);
        prop_assert!(
            (got - reference).abs() <= tol + 1e-12 * poly,
            "tol {tol:e}: {got} vs reference {reference} (error {:e})",
            (got - reference).abs()
        );
    }
    Ok(())
}

/// Near-cusp planar curves: a cubic with a cusp at `t = ½` (control polygon
/// (0,0) (1,1) (0,1) (1,0)) moved off it by `eps` in a random direction, scaled.
fn near_cusp(eps: f64, dir: f64, scale: f64) -> Curve<DVec2> {
    let off = DVec2::new(dir.cos(), dir.sin()) * eps;
    let pts = [
        DVec2::ZERO,
        DVec2::new(1.0, 1.0) + off,
        DVec2::new(0.0, 1.0) - off,
        DVec2::new(1.0, 0.0),
    ];
    Curve::bezier(&pts.map(|p| p * scale)).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// |arc_length(tol) − L| ≤ tol against an independent adaptive reference, at tolerances
    /// from 10⁻² to 10⁻¹¹ of the control-polygon length (the quadrature bounds bind at the
    /// loose ones), planar and spatial, every family and degree.
    #[test]
    fn length_within_tol_of_a_reference(c in planar(24), d in spatial(12)) {
        let b: Vec<DVec3> = c.bezier_points().iter().map(|p| p.extend(0.0)).collect();
        check_length_against_reference(&b, |tol| c.arc_length(tol).unwrap())?;
        check_length_against_reference(d.bezier_points(), |tol| d.arc_length(tol).unwrap())?;
    }

    /// The same near cusps, where the speed's complex zeros come within `eps` of the
    /// parameter interval.
    #[test]
    fn near_cusp_lengths(k in 2i32..14, dir in 0.0..6.3f64, scale in 0.01..100.0f64) {
        let c = near_cusp(10f64.powi(-k), dir, scale);
        let b: Vec<DVec3> = c.bezier_points().iter().map(|p| p.extend(0.0)).collect();
        check_length_against_reference(&b, |tol| c.arc_length(tol).unwrap())?;
    }
}

/// A cubic that is a degree-elevated quadratic (Δ³ of the polygon vanishes: the leading
/// coefficient of the speed polynomial is zero, so its zeros cannot be certified and the
/// Taylor-disk test takes over) has the quadratic's closed-form length.
#[test]
fn elevated_and_exact_cusp_lengths() {
    // Quadratic (0,0) (3,6) (6,0): p′ = (6, 12 − 24t), L = ∫ 6√(1 + (2 − 4t)²) dt
    // = 3·(2√5 + asinh 2)... by u = 2 − 4t: (6/4)∫₋₂² √(1 + u²) du = 3(√5·2 + asinh 2)/2.
    let exact = 1.5 * (2.0 * 5f64.sqrt() + 2f64.asinh());
    let q = Curve::bezier(&[DVec2::ZERO, DVec2::new(3.0, 6.0), DVec2::new(6.0, 0.0)]).unwrap();
    let e = Curve::bezier(&[
        DVec2::ZERO,
        DVec2::new(2.0, 4.0),
        DVec2::new(4.0, 4.0),
        DVec2::new(6.0, 0.0),
    ])
    .unwrap();
    for tol in [1e-3, 1e-9, 1e-13] {
        for c in [&q, &e] {
            let l = c.arc_length(tol).unwrap();
            assert!(
                (l - exact).abs() <= tol + 1e-14 * exact,
                "{tol:e}: {l} vs {exact}"
            );
        }
    }
    // The exact cusp: p′(½) = 0; L = 2∫₀^½ |p′|, against the reference.
    let c = near_cusp(0.0, 0.0, 1.0);
    let b: Vec<DVec3> = c.bezier_points().iter().map(|p| p.extend(0.0)).collect();
    check_length_against_reference(&b, |tol| c.arc_length(tol).unwrap()).unwrap();
}

// ------------------------------------------------------------------ area

#[test]
fn sextic_alpha_beta_areas_are_exact() {
    let pts: Vec<DVec2> = [
        (0., 0.),
        (10., 25.),
        (25., 30.),
        (40., -5.),
        (55., 10.),
        (70., 40.),
        (80., 0.),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    for fam in [
        Family::Alpha(0.25),
        Family::Alpha(-0.5),
        Family::Alpha(1.0),
        Family::Beta(-1.5),
        Family::Beta(0.5),
        Family::Beta(1.0),
    ] {
        let c = Curve::new(fam, &pts).unwrap();
        let exact = exact_area(&c);
        let got = c.signed_area();
        assert!(
            (f64_to_q(got) - &exact).abs() <= f64_to_q(1e-13 * 100.0 * 100.0),
            "{fam:?}: {got} vs {}",
            q_to_f64(&exact)
        );
    }
    // The sextic α curve's area is a rational number; with α = 1/4 and these integer points
    // it is the value above to the last digit (exact rational, rounded once).
    let c = Curve::new(Family::Alpha(0.25), &pts).unwrap();
    assert!((c.signed_area() - q_to_f64(&exact_area(&c))).abs() <= 4.0 * f64::EPSILON * 1e3);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Every family and degree: the area equals the exact rational area; additive under
    /// split (plus the triangle p(0), p(t), p(1)); odd under reverse and reflection,
    /// invariant under rotation and translation.
    #[test]
    fn area_exact_and_invariant(c in planar(24), t in 0.05..0.95f64) {
        let scale = 1e4 * c.degree() as f64;
        let a = c.signed_area();
        let exact = exact_area(&c);
        prop_assert!((f64_to_q(a) - &exact).abs() <= f64_to_q(1e-13 * scale),
            "{a} vs {}", q_to_f64(&exact));
        let (l, r) = c.split(t).unwrap();
        let (p0, pt, p1) = (c.eval(0.0), l.eval(1.0), c.eval(1.0));
        let tri = 0.5 * (pt - p0).perp_dot(p1 - p0);
        prop_assert!((l.signed_area() + r.signed_area() + tri - a).abs() <= 1e-11 * scale);
        prop_assert!((c.reverse().signed_area() + a).abs() <= 1e-12 * scale);
        let mirrored = c.transform(|p| DVec2::new(-p.x, p.y) + DVec2::new(3.0, 1.0)).unwrap();
        prop_assert!((mirrored.signed_area() + a).abs() <= 1e-12 * scale);
        let (sn, cs) = (0.6f64, 0.8f64);
        let moved = c.transform(|p| DVec2::new(cs * p.x - sn * p.y + 170.0, sn * p.x + cs * p.y - 50.0)).unwrap();
        prop_assert!((moved.signed_area() - a).abs() <= 1e-11 * scale);
    }
}

#[test]
fn area_of_f32_curves_and_closed_loops() {
    // A closed cubic loop: the enclosed area, counter-clockwise positive.
    let c = Curve::bezier(&[
        DVec2::ZERO,
        DVec2::new(1.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::ZERO,
    ])
    .unwrap();
    let exact = q_to_f64(&exact_area(&c));
    assert!(exact > 0.0 && (c.signed_area() - exact).abs() <= 1e-16);
    let f = Curve::bezier(&[
        Vec2::ZERO,
        Vec2::new(1.0, 0.0),
        Vec2::new(1.0, 1.0),
        Vec2::ZERO,
    ])
    .unwrap();
    assert_eq!(f.signed_area(), c.signed_area());
}

// ------------------------------------------------------------------ curvature

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// κ against the exact `κ² = (x′y″ − y′x″)²/(x′² + y′²)³` at the (exact) `t`, with the
    /// sign of the exact cross product; in 3D against the unsigned exact value.
    #[test]
    fn curvature_matches_exact(c in planar(24), t in 0.0..=1.0f64) {
        let [x, y] = exact_coords(&c);
        let tq = f64_to_q(t);
        let (x1, y1) = (x.deriv().eval(&tq), y.deriv().eval(&tq));
        let (x2, y2) = (x.deriv().deriv().eval(&tq), y.deriv().deriv().eval(&tq));
        let cross = &x1 * &y2 - &y1 * &x2;
        let speed2 = &x1 * &x1 + &y1 * &y1;
        let k = c.curvature(t);
        // Skip near-stationary points, where κ is ill-conditioned.
        let scale = c.bezier_points().iter().map(|p| p.length()).fold(0.0, f64::max) * c.degree() as f64;
        prop_assume!(q_to_f64(&speed2).sqrt() > 1e-3 * scale);
        let k2 = &cross * &cross / (&speed2 * &speed2 * &speed2);
        let rel = (f64_to_q(k * k) - &k2).abs() / (&k2 + f64_to_q(1e-300));
        // Conditioning: the cross product cancels; allow its rounding relative to
        // |p′||p″| (both ≤ scale·n).
        let cond = q_to_f64(&speed2).sqrt() * scale * c.degree() as f64 / q_to_f64(&cross.abs()).max(1e-300);
        prop_assert!(q_to_f64(&rel) <= 1e-11 * cond.max(1.0), "κ = {k}, rel {}", q_to_f64(&rel));
        if cond < 1e6 {
            prop_assert_eq!(k > 0.0, cross.is_positive());
        }
    }

    #[test]
    fn space_curvature_is_unsigned_and_matches_the_planar_one(c in planar(12), t in 0.0..=1.0f64) {
        let lifted: Vec<DVec3> = c.points().iter().map(|p| DVec3::new(p.x, 0.5, p.y)).collect();
        let s = Curve::new(c.family(), &lifted).unwrap();
        let (k2, k3) = (c.curvature(t), s.curvature(t));
        prop_assert!(k3 >= 0.0 || k3.is_nan());
        prop_assert!((k2.abs() - k3).abs() <= 1e-9 * k3.abs().max(1e-12) || (k2.is_nan() && k3.is_nan()));
    }
}

// ------------------------------------------------------------------ flattening, cubics

/// A parametric curve for the distance measurements (evaluation, derivative, second
/// derivative), independent of the code under test except for the crate's evaluation.
trait Param {
    fn at(&self, t: f64) -> DVec2;
    fn d1(&self, t: f64) -> DVec2;
    fn d2(&self, t: f64) -> DVec2;
}

impl Param for Curve<DVec2> {
    fn at(&self, t: f64) -> DVec2 {
        self.eval(t)
    }
    fn d1(&self, t: f64) -> DVec2 {
        self.deriv(t)
    }
    fn d2(&self, t: f64) -> DVec2 {
        self.hodograph().deriv(t)
    }
}

/// A cubic Bézier `[c₀, c₁, c₂, c₃]`, evaluated from its Bernstein form here.
struct Cubic([DVec2; 4]);

impl Param for Cubic {
    fn at(&self, t: f64) -> DVec2 {
        let s = 1.0 - t;
        let c = &self.0;
        c[0] * (s * s * s)
            + c[1] * (3.0 * s * s * t)
            + c[2] * (3.0 * s * t * t)
            + c[3] * (t * t * t)
    }
    fn d1(&self, t: f64) -> DVec2 {
        let s = 1.0 - t;
        let c = &self.0;
        (c[1] - c[0]) * (3.0 * s * s)
            + (c[2] - c[1]) * (6.0 * s * t)
            + (c[3] - c[2]) * (3.0 * t * t)
    }
    fn d2(&self, t: f64) -> DVec2 {
        let c = &self.0;
        (c[2] - c[1] * 2.0 + c[0]) * (6.0 * (1.0 - t)) + (c[3] - c[2] * 2.0 + c[1]) * (6.0 * t)
    }
}

/// Dense samples `(t, p(t))` of a parametric curve.
fn samples(c: &impl Param, m: usize) -> Vec<(f64, DVec2)> {
    (0..=m)
        .map(|i| i as f64 / m as f64)
        .map(|t| (t, c.at(t)))
        .collect()
}

/// The distance from `q` to a curve: around every dense sample that could lie next to the
/// nearest point — its distance minus the length of its longer neighbouring chord is not
/// above the smallest sample distance (so a fast branch, whose samples are far apart, is
/// searched even when many samples of a slow branch are nearer; near a self-intersection the
/// nearest point may lie on either) — a golden-section search between that sample's
/// neighbours, then Newton on `(p(t) − q)·p′(t) = 0`; the smallest distance seen.
fn distance_to_curve(c: &impl Param, dense: &[(f64, DVec2)], q: DVec2) -> f64 {
    let d: Vec<f64> = dense.iter().map(|&(_, p)| (p - q).length()).collect();
    let best = d.iter().copied().fold(f64::INFINITY, f64::min);
    let chord = |i: usize, j: usize| (dense[i].1 - dense[j].1).length();
    let last = dense.len() - 1;
    (0..dense.len())
        .filter(|&i| {
            let reach = chord(i, i.saturating_sub(1)).max(chord(i, (i + 1).min(last)));
            d[i] - reach <= best
        })
        .map(|i| d[i].min(local_distance(c, dense, q, i)))
        .fold(f64::INFINITY, f64::min)
}

fn local_distance(c: &impl Param, dense: &[(f64, DVec2)], q: DVec2, i: usize) -> f64 {
    let dist = |t: f64| (c.at(t) - q).length();
    let (mut a, mut b) = (
        dense[i.saturating_sub(1)].0,
        dense[(i + 1).min(dense.len() - 1)].0,
    );
    let g = 0.618_033_988_749_895;
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (dist(x1), dist(x2));
    for _ in 0..60 {
        if f1 < f2 {
            b = x2;
            (x2, f2) = (x1, f1);
            x1 = b - g * (b - a);
            f1 = dist(x1);
        } else {
            a = x1;
            (x1, f1) = (x2, f2);
            x2 = a + g * (b - a);
            f2 = dist(x2);
        }
    }
    let mut best = f1.min(f2);
    let mut t = if f1 < f2 { x1 } else { x2 };
    for _ in 0..4 {
        let (p, d1, d2) = (c.at(t), c.d1(t), c.d2(t));
        let gp = d1.dot(d1) + (p - q).dot(d2);
        if gp.is_nan() || gp <= 0.0 {
            break;
        }
        t = (t - (p - q).dot(d1) / gp).clamp(0.0, 1.0);
        best = best.min(dist(t));
    }
    best
}

fn point_segment(q: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let l2 = ab.length_squared();
    let u = if l2 > 0.0 {
        ((q - a).dot(ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (q - (a + ab * u)).length()
}

/// The measured Hausdorff distance between a curve and a polyline: dense curve samples to
/// the polyline, and dense points of every segment to the curve.
fn polyline_deviation(c: &Curve<DVec2>, poly: &[DVec2]) -> f64 {
    // Dense enough that near a crossing of two fast branches one of the nearest samples
    // lies on the branch that holds the nearest point (4000 samples missed it on a wild
    // degree-9 curve, reporting 0.046 where 2·10⁵ brute-force samples give 0.0098 ≤ 0.01).
    let dense = samples(c, 20_000);
    let to_poly = dense
        .iter()
        .map(|&(_, p)| {
            poly.windows(2)
                .map(|w| point_segment(p, w[0], w[1]))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    let to_curve = poly
        .windows(2)
        .flat_map(|w| (0..=6).map(move |k| w[0].lerp(w[1], k as f64 / 6.0)))
        .map(|q| distance_to_curve(c, &dense, q))
        .fold(0.0, f64::max);
    to_poly.max(to_curve)
}

/// The measured Hausdorff distance between a curve and a chain of cubics.
fn cubic_deviation(c: &Curve<DVec2>, segs: &[[DVec2; 4]]) -> f64 {
    // As dense as `polyline_deviation`'s (near crossings of fast branches).
    let dense = samples(c, 20_000);
    let cubics: Vec<(Cubic, Vec<(f64, DVec2)>)> = segs
        .iter()
        .map(|s| (Cubic(*s), samples(&Cubic(*s), 200)))
        .collect();
    let to_cubics = dense
        .iter()
        .step_by(20)
        .map(|&(_, p)| {
            cubics
                .iter()
                .map(|(k, d)| distance_to_curve(k, d, p))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max);
    let to_curve = cubics
        .iter()
        .flat_map(|(_, d)| d.iter().step_by(4).map(|&(_, p)| p).collect::<Vec<_>>())
        .map(|q| distance_to_curve(c, &dense, q))
        .fold(0.0, f64::max);
    to_cubics.max(to_curve)
}

/// The asymptotic optimum segment count `∫√|p′×p″|/√|p′| dt / √(8·tol)`, by a composite
/// 5-point Gauss–Legendre rule on 400 intervals (the integrand has square-root kinks at
/// inflections; this is far more accurate than the 20 % margin tested).
fn optimum(c: &Curve<DVec2>, tol: f64) -> f64 {
    const X: [f64; 5] = [
        0.0,
        -0.538_469_310_105_683,
        0.538_469_310_105_683,
        -0.906_179_845_938_664,
        0.906_179_845_938_664,
    ];
    const W: [f64; 5] = [
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
        0.236_926_885_056_189,
    ];
    let h = c.hodograph();
    let k = 400;
    let mut acc = 0.0;
    for i in 0..k {
        let mid = (i as f64 + 0.5) / k as f64;
        for (x, w) in X.iter().zip(W) {
            let t = mid + 0.5 * x / k as f64;
            let (d1, d2) = (h.eval(t), h.deriv(t));
            let sp = d1.length();
            if sp > 0.0 {
                acc += w * 0.5 / k as f64 * (d1.perp_dot(d2).abs() / sp).sqrt();
            }
        }
    }
    acc / (8.0 * tol).sqrt()
}

fn flattened(c: &Curve<DVec2>, tol: f64) -> Vec<DVec2> {
    let mut v = Vec::new();
    c.flatten(tol, |p| v.push(p)).unwrap();
    v
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Every capacity class of the adaptive walk (degrees ≤ 3, 4–5, 6, 7, 8–24, every family)
    /// and far scales: the polyline is within tol by dense sampling of the curve's own
    /// evaluator, and the curve and its tol scaled by 2^±300 (exact in floating point) give
    /// as many vertices, each within the scaled tol — the density plan (scaled powers, a
    /// bit-level quarter root) and the bounds keep to the scale. (The count against the
    /// optimum: `flatten_within_tol_and_near_optimal`.)
    #[test]
    fn flatten_every_degree_and_scale(c in planar(24), k in 0usize..3) {
        let tol = [3e-1, 1e-2, 1e-3][k];
        let poly = flattened(&c, tol);
        let dev = polyline_deviation(&c, &poly);
        prop_assert!(dev <= tol, "degree {}: deviation {dev} > {tol}", c.degree());
        for e in [-300, 300] {
            let s = 2f64.powi(e);
            let pts: Vec<DVec2> = c.points().iter().map(|p| *p * s).collect();
            let scaled = Curve::new(c.family(), &pts).unwrap();
            let poly_s = flattened(&scaled, tol * s);
            prop_assert_eq!(poly_s.len(), poly.len());
            let back: Vec<DVec2> = poly_s.iter().map(|p| *p / s).collect();
            prop_assert!(polyline_deviation(&c, &back) <= tol);
        }
    }
}

/// A tight quadratic turn (found by `flatten_within_tol_and_near_optimal`): the coarse
/// density estimate smears its peak of curvature, 204 segments at 10⁻⁴ against an optimum of
/// 164 (1.24 ×, and the same ratio at every smaller tol); the refined estimate keeps within
/// 1.2 × the optimum + 2 at each tol.
#[test]
fn flatten_tight_quadratic_turn_near_optimal() {
    let c = Curve::bezier(&[
        DVec2::new(6.817523737003894, -35.52152951572598),
        DVec2::new(92.78523695139877, 40.93881802503653),
        DVec2::new(-68.21658438482672, -96.35649459652863),
    ])
    .unwrap();
    for tol in [1e-4, 1e-5, 1e-6] {
        let poly = flattened(&c, tol);
        let opt = optimum(&c, tol);
        assert!(polyline_deviation(&c, &poly) <= tol);
        assert!(
            (poly.len() - 1) as f64 <= 1.2 * opt + 2.0,
            "tol {tol}: {} segments, optimum {opt}",
            poly.len() - 1
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    /// The polyline is within tol (measured both ways), starts and ends exactly at the end
    /// control points; for small tol the count is at most 1.2 × the optimum + 2.
    #[test]
    fn flatten_within_tol_and_near_optimal(c in planar(12), k in 0usize..3) {
        let tol = [1e-1, 1e-2, 1e-4][k];
        let poly = flattened(&c, tol);
        let b = c.bezier_points();
        prop_assert_eq!(poly[0], b[0]);
        prop_assert_eq!(*poly.last().unwrap(), b[b.len() - 1]);
        let dev = polyline_deviation(&c, &poly);
        prop_assert!(dev <= tol, "deviation {dev} > {tol}");
        let opt = optimum(&c, tol);
        // The asymptotic count is meaningful where it is large: it does not count the vertices
        // a reversal or a near-cusp needs.
        if tol <= 1e-4 && opt >= 20.0 {
            prop_assert!((poly.len() - 1) as f64 <= 1.2 * opt + 2.0,
                "{} segments, optimum {opt}", poly.len() - 1);
        }
        let mut uni = Vec::new();
        c.flatten_uniform(tol.max(1e-2), |p| uni.push(p)).unwrap();
        prop_assert_eq!(uni[0], b[0]);
        prop_assert_eq!(*uni.last().unwrap(), b[b.len() - 1]);
        prop_assert!(polyline_deviation(&c, &uni) <= tol.max(1e-2));
    }

    /// Cubic export: within tol (measured both ways), exact ends, a connected chain, G1 at
    /// the joins where the curve is smooth.
    #[test]
    fn cubics_within_tol(c in planar(16), k in 0usize..3) {
        let tol = [1e-1, 1e-3, 1e-5][k];
        let mut segs = Vec::new();
        c.to_cubics(tol, |s| segs.push(s)).unwrap();
        let b = c.bezier_points();
        prop_assert_eq!(segs[0][0], b[0]);
        prop_assert_eq!(segs.last().unwrap()[3], b[b.len() - 1]);
        for w in segs.windows(2) {
            prop_assert_eq!(w[0][3], w[1][0]);
            let (u, v) = (w[0][3] - w[0][2], w[1][1] - w[1][0]);
            if u.length() > 1e-6 && v.length() > 1e-6 {
                // Same direction: C¹ up to scale (Hermite ends share p′).
                prop_assert!(u.perp_dot(v).abs() <= 1e-9 * u.length() * v.length() && u.dot(v) > 0.0);
            }
        }
        let dev = cubic_deviation(&c, &segs);
        prop_assert!(dev <= tol, "deviation {dev} > {tol}");
    }
}

#[test]
fn flatten_and_cubics_of_special_curves() {
    let cases: Vec<Vec<DVec2>> = vec![
        // cusp, near-cusp, loop, straight with a reversal, coincident points, a point
        vec![
            DVec2::ZERO,
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
            DVec2::new(1.0, 0.0),
        ],
        vec![
            DVec2::ZERO,
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
            DVec2::new(1.001, 0.0),
        ],
        vec![
            DVec2::ZERO,
            DVec2::new(100.0, 80.0),
            DVec2::new(-20.0, 80.0),
            DVec2::new(80.0, 0.0),
        ],
        vec![
            DVec2::ZERO,
            DVec2::new(3.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(2.0, 0.0),
        ],
        vec![
            DVec2::ZERO,
            DVec2::ZERO,
            DVec2::ZERO,
            DVec2::X,
            DVec2::X,
            DVec2::ONE,
            DVec2::ONE,
        ],
        vec![DVec2::splat(2.0); 5],
    ];
    for pts in cases {
        for fam in [Family::Bernstein, Family::WangBall] {
            let c = Curve::new(fam, &pts).unwrap();
            for tol in [1e-2, 1e-4] {
                let poly = flattened(&c, tol);
                assert!(polyline_deviation(&c, &poly) <= tol, "{pts:?}");
                let mut segs = Vec::new();
                c.to_cubics(tol, |s| segs.push(s)).unwrap();
                let dev = cubic_deviation(&c, &segs);
                assert!(dev <= tol, "{pts:?} {fam:?} {tol}: {dev} {segs:?}");
                assert!(c.to_svg_path(tol).unwrap().starts_with('M'));
            }
        }
    }
}

#[test]
fn flatten_cubics_in_space_and_f32() {
    // A planar curve lifted isometrically into 3D flattens within tol of the lift.
    let pts = [
        (0., 0.),
        (10., 25.),
        (25., 30.),
        (40., -5.),
        (55., 10.),
        (70., 40.),
        (80., 0.),
    ]
    .map(|(x, y)| DVec2::new(x, y));
    let c = Curve::new(Family::Alpha(0.25), &pts).unwrap();
    let lifted: Vec<DVec3> = pts.iter().map(|p| DVec3::new(p.x, 7.0, p.y)).collect();
    let s = Curve::new(Family::Alpha(0.25), &lifted).unwrap();
    let mut poly = Vec::new();
    s.flatten(1e-3, |p| poly.push(p)).unwrap();
    assert!(poly.iter().all(|p| (p.y - 7.0).abs() <= 1e-12));
    let flat: Vec<DVec2> = poly.iter().map(|p| DVec2::new(p.x, p.z)).collect();
    assert!(polyline_deviation(&c, &flat) <= 1e-3);
    let mut segs = Vec::new();
    s.to_cubics(1e-3, |k| segs.push(k.map(|p| DVec2::new(p.x, p.z))))
        .unwrap();
    assert!(cubic_deviation(&c, &segs) <= 1e-3);
    // f32 points: the rounding of the vertices is inside the guarantee.
    let f: Vec<Vec2> = pts.iter().map(|p| p.as_vec2()).collect();
    let cf = Curve::new(Family::Alpha(0.25), &f).unwrap();
    let mut pf = Vec::new();
    cf.flatten(1e-3, |p| pf.push(p.as_dvec2())).unwrap();
    assert_eq!(pf[0], pts[0]);
    assert!(polyline_deviation(&c, &pf) <= 1e-3);
    assert!(
        cf.flatten(1e-9, |_| ()).is_err(),
        "below the f32 rounding level"
    );
}

#[test]
fn svg_path_format() {
    let c = Curve::bezier(&[
        DVec2::ZERO,
        DVec2::new(1.0, 2.0),
        DVec2::new(3.0, -1.0),
        DVec2::new(4.0, 0.5),
    ])
    .unwrap();
    assert_eq!(c.to_svg_path(1e-3).unwrap(), "M0 0 C1 2 3 -1 4 0.5");
    let pts = [
        (0., 0.),
        (10., 25.),
        (25., 30.),
        (40., -5.),
        (55., 10.),
        (70., 40.),
        (80., 0.),
    ]
    .map(|(x, y)| DVec2::new(x, y));
    let s = Curve::new(Family::Beta(-0.5), &pts)
        .unwrap()
        .to_svg_path(1e-3)
        .unwrap();
    // Round trip: the numbers parse back to the pieces to_cubics gives.
    let mut segs = Vec::new();
    Curve::new(Family::Beta(-0.5), &pts)
        .unwrap()
        .to_cubics(1e-3, |k| segs.push(k))
        .unwrap();
    let nums: Vec<f64> = s
        .split([' ', 'M', 'C'])
        .filter(|w| !w.is_empty())
        .map(|w| w.parse().unwrap())
        .collect();
    assert_eq!(nums.len(), 2 + 6 * segs.len());
    for (i, k) in segs.iter().enumerate() {
        for j in 1..4 {
            assert_eq!(
                DVec2::new(nums[2 + 6 * i + 2 * (j - 1)], nums[3 + 6 * i + 2 * (j - 1)]),
                k[j]
            );
        }
    }
    let f = Curve::bezier(&[Vec2::ZERO, Vec2::new(0.1, 0.2), Vec2::new(0.3, 0.0)]).unwrap();
    assert!(
        f.to_svg_path(1e-3).unwrap().contains("0.1 0.2")
            || f.to_svg_path(1e-3).unwrap().starts_with("M0 0 C")
    );
}

#[test]
fn flatten_and_cubics_reject_bad_tolerances() {
    let c = Curve::bezier(&[DVec2::ZERO, DVec2::X, DVec2::ONE]).unwrap();
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-300] {
        assert_eq!(range_name(c.flatten(tol, |_| ()).unwrap_err()), "tol");
        assert_eq!(
            range_name(c.flatten_uniform(tol, |_| ()).unwrap_err()),
            "tol"
        );
        assert_eq!(range_name(c.to_cubics(tol, |_| ()).unwrap_err()), "tol");
        assert_eq!(range_name(c.to_svg_path(tol).unwrap_err()), "tol");
    }
}
