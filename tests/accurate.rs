//! Compensated evaluation (`ballcurve::accurate`, `eval_accurate` & co) against exact
//! references: the error-free transformations exactly; on a fixed-seed sample of every family
//! and degree 3, 6, 12, 24 (the accuracy study's case mix plus ill-conditioned points near a
//! root of multiplicity `k`, condition 1 … 10³⁰): the certified bound is never below the
//! exact error, a certified result is faithfully rounded, every result is within the a priori
//! bound `u|c| + k·cond·|c|` of the crate docs, and every result with condition ≤ 10¹⁰
//! (n ≤ 12) or ≤ 10⁸ (n = 24) is faithfully rounded; derivatives against exact rational
//! derivatives; a property test of the certified bound over random inputs.

use ballcurve_exact::rational as common;
#[allow(dead_code)]
#[path = "../xtask/src/exact.rs"]
mod exact;
#[allow(dead_code)]
#[path = "../xtask/src/exact_compensated.rs"]
mod exact_compensated;

use ballcurve::accurate::{self, eft, Accurate};
use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{domain, AlphaCurve, BetaCurve, Curve, Error, Family};
use common::{f64_to_q, Degree, Fam, Q};
use exact::{case, Dy, Rng, DEGREES, FAMILIES};
use exact_compensated::{
    exact_and_magnitude, ill_case, is_faithful, k_horner, k_native, measure_coord, CoordMeasure,
};
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use proptest::prelude::*;

const SEED: u64 = 0x00AC_C0DE;

fn dy(x: f64) -> Dy {
    Dy::from_f64(x)
}

#[test]
fn error_free_transformations_are_exact() {
    let mut rng = Rng::new(SEED);
    for _ in 0..20_000 {
        let draw = |rng: &mut Rng| {
            let e = rng.range(-300.0, 300.0) as i32;
            rng.sign() * rng.range(1.0, 2.0) * 2f64.powi(e)
        };
        let (a, b) = (draw(&mut rng), draw(&mut rng));
        let (s, e) = eft::two_sum(a, b);
        assert_eq!(s, a + b);
        assert!(
            dy(s).add(&dy(e)) == dy(a).add(&dy(b)),
            "two_sum {a:e} {b:e}"
        );
        let (hi, lo) = if a.abs() >= b.abs() { (a, b) } else { (b, a) };
        let (s2, e2) = eft::fast_two_sum(hi, lo);
        assert_eq!((s2, e2), (s, e), "fast_two_sum {a:e} {b:e}");
        // products within range (no underflow of the residual)
        let (x, y) = (
            a * 2f64.powi(-(a.abs().log2() as i32)),
            b * 2f64.powi(-(b.abs().log2() as i32)),
        );
        let (p, r) = eft::two_prod(x, y);
        assert_eq!(p, x * y);
        assert!(
            dy(p).add(&dy(r)) == dy(x).mul(&dy(y)),
            "two_prod {x:e} {y:e}"
        );
        let (ph, pl) = eft::split(x);
        assert_eq!(ph + pl, x);
        for h in [ph, pl] {
            let m = dy(h).m.abs();
            let tz = m.trailing_zeros().unwrap_or(0);
            assert!(
                m.bits() - tz <= 26,
                "split {x:e}: {h:e} has more than 26 bits"
            );
        }
        // vector versions are the scalar ones coordinate-wise
        let v = eft::two_prod(x, DVec2::new(y, -y));
        assert_eq!(v, (DVec2::new(p, -p), DVec2::new(r, -r)));
    }
}

/// The per-coordinate measures of a result of `family` on `points` at `t`.
fn measures(
    family: Family,
    points: &[DVec2],
    t: f64,
    r: &Accurate<DVec2>,
    k: f64,
) -> [CoordMeasure; 2] {
    let ex = exact_and_magnitude(family, points, t);
    [0, 1].map(|c| {
        let (x, b) = if c == 0 {
            (r.value.x, r.bound.x)
        } else {
            (r.value.y, r.bound.y)
        };
        measure_coord(x, b, r.faithful, &ex[c].0, ex[c].1, k)
    })
}

/// Faithful-rounding target of issue 15 for degree `n`.
fn faithful_target(n: usize) -> f64 {
    if n <= 12 {
        1e10
    } else {
        1e8
    }
}

fn check(what: &str, m: &CoordMeasure, n: usize, target: bool) {
    assert!(
        m.bound_holds,
        "{what}: certified bound below the error: {m:?}"
    );
    assert!(
        !m.certified || m.faithful,
        "{what}: certified but not faithful: {m:?}"
    );
    assert!(
        m.apriori_ratio <= 1.0,
        "{what}: a priori bound violated: {m:?}"
    );
    if target && m.cond <= faithful_target(n) && !m.underflow {
        assert!(
            m.faithful,
            "{what}: cond {:e} not faithfully rounded: {m:?}",
            m.cond
        );
    }
}

/// The fixed-seed sample: `random` cases of the study's mix and `ill` ill-conditioned ones.
fn sample(n: usize, family: Family, random: u64, ill: u64) -> Vec<(Family, Vec<DVec2>, f64)> {
    let mut v: Vec<_> = (0..random)
        .map(|i| {
            let c = case(SEED, family, n, i);
            (c.family, c.points, c.t)
        })
        .collect();
    v.extend(
        (0..ill).filter_map(|i| ill_case(SEED, family, n, i).map(|c| (c.family, c.points, c.t))),
    );
    v
}

#[test]
fn curve_path_bounds_and_faithful_rounding() {
    let mut conds = Vec::new();
    for &n in &DEGREES {
        for &fam in &FAMILIES {
            // (the exact ill-conditioned polygons of degree 24 take ~0.2 s each to solve)
            let ill = if n == 24 { 16 } else { 100 };
            let cases = sample(n, fam, 60, ill);
            assert_eq!(
                cases.len() as u64,
                60 + ill,
                "{fam:?} n={n}: singular ill cases"
            );
            for (family, points, t) in cases {
                let c = Curve::new(family, &points).expect("valid case");
                let r = c.eval_accurate_certified(t);
                assert_eq!(
                    c.eval_accurate(t),
                    r.value,
                    "{family:?} bound tracking changes value"
                );
                assert_eq!(c.eval_with_error_bound(t), (r.value, r.bound));
                assert_eq!(accurate::eval_bezier_dd(family, &points, t), Ok(r));
                if n == 6 {
                    let p: [DVec2; 7] = points.clone().try_into().expect("7 points");
                    match family {
                        Family::Alpha(a) => {
                            let s = AlphaCurve::new(p, a).expect("valid");
                            assert_eq!(s.eval_accurate_certified(t), r);
                            assert_eq!(s.eval_accurate(t), r.value);
                        }
                        Family::Beta(b) => {
                            let s = BetaCurve::new(p, b).expect("valid");
                            assert_eq!(s.eval_accurate_certified(t), r);
                            assert_eq!(s.eval_with_error_bound(t), (r.value, r.bound));
                        }
                        _ => {}
                    }
                }
                let k = k_horner(n);
                for (i, m) in measures(family, &points, t, &r, k).iter().enumerate() {
                    let what = format!("horner {family:?} n={n} t={t:e} coord {i} P={points:?}");
                    check(&what, m, n, true);
                    conds.push(m.cond);
                }
            }
        }
    }
    // The sample covers the whole range of conditions.
    let covered = |lo: f64, hi: f64| conds.iter().filter(|&&c| c >= lo && c < hi).count();
    for (lo, hi) in [
        (1.0, 1e5),
        (1e5, 1e10),
        (1e10, 1e16),
        (1e16, 1e24),
        (1e24, 1e40),
    ] {
        assert!(
            covered(lo, hi) >= 20,
            "cond in [{lo:e}, {hi:e}): {}",
            covered(lo, hi)
        );
    }
}

#[test]
fn native_schemes_bounds_and_faithful_rounding() {
    for &n in &DEGREES {
        for &fam in &FAMILIES {
            for (family, points, t) in sample(n, fam, 30, if n == 24 { 6 } else { 40 }) {
                let r = accurate::eval(family, &points, t).expect("valid");
                for (i, m) in measures(family, &points, t, &r, k_native(family, n))
                    .iter()
                    .enumerate()
                {
                    let what = format!("native {family:?} n={n} t={t:e} coord {i}");
                    check(&what, m, n, true);
                }
            }
        }
    }
}

/// `Q` with a power-of-two denominator as a dyadic number.
fn q_to_dy(x: &Q) -> Dy {
    let d = x.denom();
    let e = d.trailing_zeros().unwrap_or(0);
    assert!(d == &(BigInt::one() << e as usize), "not dyadic: {x}");
    Dy {
        m: x.numer().clone(),
        e: -(e as i64),
    }
}

#[test]
fn derivatives_against_exact_rational_derivatives() {
    let mut certified = 0;
    let mut total = 0;
    for &n in &[3usize, 6, 12] {
        let deg = Degree::new(n);
        for &fam in &FAMILIES {
            for (family, points, t) in sample(n, fam, 15, 20) {
                let polys = deg.polys(&Fam::of(family));
                let tq = f64_to_q(t);
                let d: Vec<Q> = polys.iter().map(|p| p.deriv().eval(&tq)).collect();
                let c = Curve::new(family, &points).expect("valid");
                let r = c.deriv_accurate_certified(t);
                assert_eq!(c.deriv_accurate(t), r.value);
                for k in 0..2 {
                    let exact = points.iter().zip(&d).fold(Q::zero(), |acc, (p, di)| {
                        acc + f64_to_q(if k == 0 { p.x } else { p.y }) * di
                    });
                    let ex = q_to_dy(&exact);
                    let (x, b) = if k == 0 {
                        (r.value.x, r.bound.x)
                    } else {
                        (r.value.y, r.bound.y)
                    };
                    let err = dy(x).sub(&ex).abs();
                    assert!(
                        !dy(b).sub(&err).m.is_negative(),
                        "deriv {family:?} n={n} t={t:e}: bound {b:e} < error {:e}",
                        err.abs_to_f64_scaled(0)
                    );
                    if r.faithful {
                        assert!(
                            is_faithful(x, &ex),
                            "deriv {family:?} n={n} t={t:e}: not faithful"
                        );
                    }
                    total += 1;
                }
                certified += usize::from(r.faithful);
            }
        }
    }
    // Most derivatives of the random mix are certified (the ill cases mostly are not).
    assert!(
        certified * 4 >= total / 2,
        "{certified} of {} certified",
        total / 2
    );
}

#[test]
fn coordinates_are_independent_and_bit_identical() {
    for &n in &[1usize, 2, 5, 6, 13, 24] {
        for &fam in &FAMILIES {
            for (family, points, t) in sample(n.max(3), fam, 10, 0) {
                let points = &points[..=n.min(points.len() - 1)];
                let Ok(c2) = Curve::new(family, points) else {
                    continue;
                };
                let p3: Vec<DVec3> = points.iter().map(|p| DVec3::new(p.x, p.y, -p.x)).collect();
                let c3 = Curve::new(family, &p3).expect("valid");
                let xs: Vec<f64> = points.iter().map(|p| p.y).collect();
                let c1 = Curve::new(family, &xs).expect("valid");
                let (r2, r3, r1) = (
                    c2.eval_accurate_certified(t),
                    c3.eval_accurate_certified(t),
                    c1.eval_accurate_certified(t),
                );
                assert_eq!(r2.value.y, r1.value);
                assert_eq!(r2.bound.y, r1.bound);
                assert_eq!(r3.value.truncate(), r2.value);
                assert_eq!(r3.value.z, -r2.value.x);
                assert_eq!(c2.deriv_accurate(t).y, c1.deriv_accurate(t));
            }
        }
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let p = [0.0_f64, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
    assert!(matches!(
        accurate::eval(Family::Alpha(2.0), &p, 0.5),
        Err(Error::Parameter { name: "alpha", .. })
    ));
    assert!(matches!(
        accurate::deriv(Family::Beta(-5.0), &p, 0.5),
        Err(Error::Parameter { name: "beta", .. })
    ));
    assert!(matches!(
        accurate::eval(Family::Bernstein, &[1.0_f64], 0.5),
        Err(Error::Degree { degree: 0, .. })
    ));
    assert!(matches!(
        accurate::eval_bezier_dd(Family::Bernstein, &[0.0_f64; 26], 0.5),
        Err(Error::Degree { degree: 25, .. })
    ));
    assert!(matches!(
        accurate::eval(Family::SaidBall, &[0.0, f64::NAN, 1.0], 0.5),
        Err(Error::NonFinite {
            name: "points",
            index: 1
        })
    ));
    assert!(matches!(
        accurate::eval::<f64>(Family::SaidBall, &[], 0.5),
        Err(Error::Length { .. })
    ));
    let c = AlphaCurve::new(p, 0.5).expect("valid");
    for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let r = c.eval_accurate_certified(t);
        assert!(!r.faithful, "t = {t}: certified");
        assert!(!c.deriv_accurate_certified(t).faithful);
        let _ = (
            c.eval_accurate(t),
            c.deriv_accurate(t),
            c.eval_with_error_bound(t),
        );
    }
    // huge control points overflow: never a certificate, no panic
    let big = Curve::new(
        Family::Alpha(0.3),
        &[1e300_f64, -1e300, 1e300, -1e300, 1e300],
    )
    .expect("finite");
    let r = big.eval_accurate_certified(0.4);
    assert!(!r.faithful || r.bound.is_finite());
    // extrapolation: the bound is still certified
    let e = c.eval_accurate_certified(1.5);
    let ex = exact_poly_value(Family::Alpha(0.5), &p, 1.5);
    assert!(!dy(e.bound).sub(&dy(e.value).sub(&ex).abs()).m.is_negative());
}

/// `Σ Pᵢ fᵢ(t)` exactly for any dyadic `t` (also outside `[0, 1]`), from the rational
/// polynomials of `tests/common`.
fn exact_poly_value(family: Family, p: &[f64], t: f64) -> Dy {
    let polys = Degree::new(p.len() - 1).polys(&Fam::of(family));
    let tq = f64_to_q(t);
    let v = p
        .iter()
        .zip(&polys)
        .fold(Q::zero(), |acc, (x, f)| acc + f64_to_q(*x) * f.eval(&tq));
    q_to_dy(&v)
}

fn param_in(iv: domain::Interval, u: f64) -> f64 {
    let lo = if iv.lo_f64().is_finite() {
        iv.lo_f64()
    } else {
        -3.0
    };
    let hi = if iv.hi_f64().is_finite() {
        iv.hi_f64()
    } else {
        3.0
    };
    let p = lo + (hi - lo) * u;
    if iv.contains(p) {
        p
    } else {
        hi
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn certified_bound_is_never_below_the_exact_error(
        p in prop::collection::vec(-1e3f64..1e3, 2..=25),
        t in 0.0f64..=1.0,
        which in 0usize..5,
        u in 0.0f64..=1.0,
        shift in prop::bool::ANY,
    ) {
        let n = p.len() - 1;
        let family = match which {
            0 => Family::Bernstein,
            1 => Family::WangBall,
            2 => Family::SaidBall,
            3 => Family::Alpha(param_in(domain::alpha(n), u)),
            _ => Family::Beta(param_in(domain::beta(n), u)),
        };
        // Optionally shift y so that the curve nearly passes through 0 at t (cond ~ 1/u).
        let mut pts: Vec<DVec2> = p.iter().enumerate().map(|(i, &y)| DVec2::new(i as f64, y)).collect();
        if shift {
            let c = Curve::new(family, &pts).expect("valid").eval(t);
            for q in &mut pts { q.y -= c.y; }
        }
        let c = Curve::new(family, &pts).expect("valid");
        let r = c.eval_accurate_certified(t);
        let ex = exact::reference(family, &pts, t);
        for (k, (x, b)) in [(r.value.x, r.bound.x), (r.value.y, r.bound.y)].into_iter().enumerate() {
            let err = dy(x).sub(&ex[k].0).abs();
            prop_assert!(!dy(b).sub(&err).m.is_negative(), "bound {b:e} < error, coord {k}");
            if r.faithful {
                prop_assert!(is_faithful(x, &ex[k].0));
            }
        }
    }
}
