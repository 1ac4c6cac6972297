//! The `approx` impls (feature `approx`): what is compared (family, parameter, degree,
//! control points; not the Bézier polygon) and that each tolerance is applied as approx
//! defines it, at its boundary.

use approx::{abs_diff_eq, assert_relative_eq, relative_eq, ulps_eq, AbsDiffEq};
use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{AlphaBasis, AlphaCurve, BetaBasis, BetaCurve, Curve, Family};

fn pts(n: usize) -> Vec<DVec2> {
    (0..=n)
        .map(|i| DVec2::new(i as f64, ((i * 7) % 5) as f64 - 2.0))
        .collect()
}

/// `x` moved by `k` ulps (towards +∞ for `k > 0`).
fn ulps(x: f64, k: i64) -> f64 {
    f64::from_bits((x.to_bits() as i64 + if x >= 0.0 { k } else { -k }) as u64)
}

#[test]
fn families() {
    use Family::*;
    let classic = [Bernstein, SaidBall, WangBall];
    for (i, a) in classic.iter().enumerate() {
        for (j, b) in classic.iter().enumerate() {
            assert_eq!(abs_diff_eq!(*a, *b, epsilon = 1.0), i == j, "{a:?} {b:?}");
            assert_eq!(relative_eq!(*a, *b, max_relative = 1.0), i == j);
            assert_eq!(ulps_eq!(*a, *b, max_ulps = 1000), i == j);
        }
        // A classic family is never a parametrised one, even where the bases coincide
        // (Alpha(0) = Wang-Ball, Beta(1) = Bernstein as bases): the representation differs.
        for p in [Alpha(0.0), Alpha(1.0), Beta(0.0), Beta(1.0)] {
            assert!(!abs_diff_eq!(*a, p, epsilon = 10.0) && !abs_diff_eq!(p, *a, epsilon = 10.0));
        }
    }
    assert!(!abs_diff_eq!(Alpha(0.5), Beta(0.5), epsilon = 1.0));
    // The parameter by f64's own comparison, tolerance boundaries included.
    assert!(abs_diff_eq!(Alpha(0.5), Alpha(0.75), epsilon = 0.25));
    assert!(!abs_diff_eq!(Alpha(0.5), Alpha(0.75), epsilon = 0.249));
    assert!(relative_eq!(
        Beta(-1.0),
        Beta(-1.5),
        epsilon = 0.0,
        max_relative = 1.0 / 3.0
    ));
    assert!(!relative_eq!(
        Beta(-1.0),
        Beta(-1.5),
        epsilon = 0.0,
        max_relative = 0.33
    ));
    assert!(ulps_eq!(
        Beta(0.3),
        Beta(ulps(0.3, 4)),
        epsilon = 0.0,
        max_ulps = 4
    ));
    assert!(!ulps_eq!(
        Beta(0.3),
        Beta(ulps(0.3, 5)),
        epsilon = 0.0,
        max_ulps = 4
    ));
    // Defaults are f64's.
    assert_eq!(Family::default_epsilon(), f64::EPSILON);
}

#[test]
fn bases() {
    let a = AlphaBasis::new(0.25).unwrap();
    assert!(ulps_eq!(
        a,
        AlphaBasis::new(ulps(0.25, 2)).unwrap(),
        epsilon = 0.0,
        max_ulps = 2
    ));
    assert!(!ulps_eq!(
        a,
        AlphaBasis::new(ulps(0.25, 3)).unwrap(),
        epsilon = 0.0,
        max_ulps = 2
    ));
    assert!(abs_diff_eq!(
        a,
        AlphaBasis::new(0.3).unwrap(),
        epsilon = 0.0625
    ));
    let b = BetaBasis::new(-1.0).unwrap();
    assert!(relative_eq!(
        b,
        BetaBasis::new(-1.1).unwrap(),
        max_relative = 0.1
    ));
    assert!(!relative_eq!(
        b,
        BetaBasis::new(-1.1).unwrap(),
        max_relative = 0.09
    ));
}

#[test]
fn curves_compare_family_degree_and_points() {
    let p = pts(6);
    let c = Curve::new(Family::Alpha(0.25), &p).unwrap();
    assert!(ulps_eq!(c, c, max_ulps = 0) && abs_diff_eq!(c, c, epsilon = 0.0));
    // One coordinate moved by d: equal exactly for epsilon ≥ d.
    let mut q = p.clone();
    q[3].y += 0.5;
    let d = Curve::new(Family::Alpha(0.25), &q).unwrap();
    assert!(abs_diff_eq!(c, d, epsilon = 0.5) && !abs_diff_eq!(c, d, epsilon = 0.4999));
    // Relative: |Δ| = 0.5 against max(|y|, |y + 0.5|).
    let r = 0.5 / p[3].y.abs().max(q[3].y.abs());
    assert!(relative_eq!(c, d, epsilon = 0.0, max_relative = r));
    assert!(!relative_eq!(c, d, epsilon = 0.0, max_relative = r * 0.999));
    // The parameter takes the same tolerance.
    let e = c.with_parameter(0.5).unwrap();
    assert!(abs_diff_eq!(c, e, epsilon = 0.25) && !abs_diff_eq!(c, e, epsilon = 0.2));
    // Another degree never compares equal (elevated: the same polynomial).
    let up = Curve::new(Family::Alpha(0.25), &pts(7)).unwrap();
    assert!(!abs_diff_eq!(c, up, epsilon = 100.0));
    let mut lo = c.points().to_vec();
    lo.pop();
    let short = Curve::new(Family::Alpha(0.25), &lo).unwrap();
    assert!(!abs_diff_eq!(c, short, epsilon = 100.0) && !abs_diff_eq!(short, c, epsilon = 100.0));
    // Another family with the same Bézier polygon: not equal; the polygons are.
    let b = c.to_family(Family::Bernstein).unwrap();
    assert!(!relative_eq!(c, b, epsilon = 1.0, max_relative = 1.0));
    assert_relative_eq!(c.bezier_points(), b.bezier_points(), max_relative = 1e-15);
}

#[test]
fn sextic_curves_agree_with_curve() {
    let p: [DVec2; 7] = pts(6).try_into().unwrap();
    let mut q = p;
    q[2].x += 1e-3;
    for (x, y) in [(0.25, 0.25), (0.25, 0.2501), (-0.5, 1.0)] {
        let (a, b) = (
            AlphaCurve::new(p, x).unwrap(),
            AlphaCurve::new(q, y).unwrap(),
        );
        for eps in [1e-4, 1e-3, 0.75, 2.0] {
            assert_eq!(
                abs_diff_eq!(a, b, epsilon = eps),
                abs_diff_eq!(a.to_curve(), b.to_curve(), epsilon = eps),
                "alpha {x} {y} {eps}"
            );
            let (a, b) = (BetaCurve::new(p, x).unwrap(), BetaCurve::new(q, y).unwrap());
            assert_eq!(
                relative_eq!(a, b, max_relative = eps),
                relative_eq!(a.to_curve(), b.to_curve(), max_relative = eps),
                "beta {x} {y} {eps}"
            );
        }
    }
}

#[test]
fn other_point_types() {
    // 3D f64 points, and f32 points (epsilon f32, widened for the parameter).
    let p3: Vec<DVec3> = pts(4).iter().map(|p| p.extend(1.0)).collect();
    let c3 = Curve::new(Family::Beta(0.5), &p3).unwrap();
    assert!(ulps_eq!(
        c3,
        c3.transform(|p| p * 1.0).unwrap(),
        max_ulps = 0
    ));
    let pf: Vec<Vec2> = pts(3).iter().map(|p| p.as_vec2()).collect();
    let cf = Curve::new(Family::Alpha(0.5), &pf).unwrap();
    let gf = Curve::new(Family::Alpha(0.5 + 1e-7), &pf).unwrap();
    assert!(abs_diff_eq!(cf, gf, epsilon = 2e-7_f32) && !abs_diff_eq!(cf, gf, epsilon = 5e-8_f32));
}

#[test]
fn non_finite_tolerances_and_values() {
    let c = Curve::new(Family::Alpha(0.25), &pts(3)).unwrap();
    // NaN tolerances: every `<=` is false, as for f64 (relative_eq still accepts `==`).
    assert!(relative_eq!(
        c,
        c,
        epsilon = f64::NAN,
        max_relative = f64::NAN
    ));
    assert!(!abs_diff_eq!(
        c,
        c.with_parameter(0.5).unwrap(),
        epsilon = f64::NAN
    ));
    assert!(abs_diff_eq!(
        c,
        c.with_parameter(0.5).unwrap(),
        epsilon = f64::INFINITY
    ));
}
