//! The kurbo trait implementations (feature `kurbo`) against kurbo's own `CubicBez` answers
//! on cubic Béziers, and their contracts on sextic α/β curves.
#![cfg(feature = "kurbo")]

use ballcurve::glam::DVec2;
use ballcurve::{AlphaCurve, BetaCurve, Curve};
use kurbo::{
    CubicBez, ParamCurve, ParamCurveArclen, ParamCurveArea, ParamCurveCurvature, ParamCurveDeriv,
    ParamCurveNearest, PathEl, Point, Shape,
};
use proptest::prelude::*;

fn kp(p: DVec2) -> Point {
    Point::new(p.x, p.y)
}

fn cubic_pair(p: [DVec2; 4]) -> (Curve<DVec2>, CubicBez) {
    (
        Curve::bezier(&p).unwrap(),
        CubicBez::new(kp(p[0]), kp(p[1]), kp(p[2]), kp(p[3])),
    )
}

fn arb_point() -> impl Strategy<Value = DVec2> {
    (-100.0..100.0f64, -100.0..100.0f64).prop_map(|(x, y)| DVec2::new(x, y))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn cubic_answers_match_kurbo(
        p0 in arb_point(), p1 in arb_point(), p2 in arb_point(), p3 in arb_point(),
        q in arb_point(), t in 0.0..1.0f64,
    ) {
        let (c, k) = cubic_pair([p0, p1, p2, p3]);
        // ParamCurve
        let (a, b) = (ParamCurve::eval(&c, t), k.eval(t));
        prop_assert!(a.distance(b) <= 1e-12 * 200.0, "eval {a:?} {b:?}");
        prop_assert_eq!(ParamCurve::start(&c), k.start());
        prop_assert_eq!(ParamCurve::end(&c), k.end());
        let (sa, sb) = (c.subsegment(0.2..0.7), k.subsegment(0.2..0.7));
        for s in [0.0, 0.3, 1.0] {
            prop_assert!(ParamCurve::eval(&sa, s).distance(sb.eval(s)) <= 1e-10);
        }
        // ParamCurveDeriv: kurbo's derivative is a QuadBez.
        let (da, db) = (ParamCurveDeriv::deriv(&c), k.deriv());
        prop_assert!(ParamCurve::eval(&da, t).distance(db.eval(t)) <= 1e-9);
        // ParamCurveArea
        prop_assert!(close(ParamCurveArea::signed_area(&c), k.signed_area(), 1e-12));
        // ParamCurveArclen: both within their accuracy of each other.
        let (la, lb) = (c.arclen(1e-9), k.arclen(1e-9));
        prop_assert!((la - lb).abs() <= 2e-9 + 1e-12 * la, "arclen {la} {lb}");
        let s = 0.4 * la;
        let (ta, tb) = (c.inv_arclen(s, 1e-9), k.inv_arclen(s, 1e-9));
        // Compare through the length they reach (parameters can differ where speed → 0).
        prop_assert!((c.subsegment(0.0..ta).arclen(1e-10) - s).abs() <= 1e-8);
        prop_assert!((k.subsegment(0.0..tb).arclen(1e-10) - s).abs() <= 1e-6);
        // ParamCurveNearest: ours is global, so never farther than kurbo's.
        let (na, nb) = (ParamCurveNearest::nearest(&c, kp(q), 1e-9), k.nearest(kp(q), 1e-9));
        prop_assert!(na.distance_sq.sqrt() <= nb.distance_sq.sqrt() + 1e-8,
            "nearest {na:?} {nb:?}");
        prop_assert!(ParamCurve::eval(&c, na.t).distance(kp(q)) <= na.distance_sq.sqrt() + 1e-8);
        // ParamCurveCurvature: same sign convention as kurbo.
        let (ka, kb) = (ParamCurveCurvature::curvature(&c, t), k.curvature(t));
        prop_assert!(close(ka, kb, 1e-7) || (ka - kb).abs() <= 1e-9, "curvature {ka} {kb}");
        // Shape
        let (ba, bb) = (Shape::bounding_box(&c), Shape::bounding_box(&k));
        for (x, y) in [(ba.x0, bb.x0), (ba.y0, bb.y0), (ba.x1, bb.x1), (ba.y1, bb.y1)] {
            prop_assert!((x - y).abs() <= 1e-9, "box {ba:?} {bb:?}");
        }
        prop_assert_eq!(Shape::area(&c), Shape::area(&k));
        prop_assert_eq!(Shape::winding(&c, kp(q)), Shape::winding(&k, kp(q)));
        prop_assert!((c.perimeter(1e-9) - k.perimeter(1e-9)).abs() <= 2e-9 + 1e-12 * la);
    }
}

#[test]
fn a_cubic_exports_as_itself() {
    let p = [(0., 0.), (1., 3.), (4., -1.), (6., 2.)].map(|(x, y)| DVec2::new(x, y));
    let (c, k) = cubic_pair(p);
    let els: Vec<PathEl> = c.path_elements(1e-3).collect();
    let kels: Vec<PathEl> = k.path_elements(1e-3).collect();
    assert_eq!(els, kels);
    assert_eq!(c.to_bezpath(1e-3).unwrap().elements(), &kels[..]);
    assert!(c.to_bezpath(0.0).is_err());
    assert!(c.to_bezpath(f64::NAN).is_err());
}

/// The zigzag sextic polygon of the sextic tests.
fn sextic_polygon() -> [DVec2; 7] {
    [
        (0., 0.),
        (1., 3.),
        (2.5, -1.),
        (4., 4.),
        (5.5, -0.5),
        (7., 2.5),
        (8., 0.),
    ]
    .map(|(x, y)| DVec2::new(x, y))
}

#[test]
fn sextic_path_stays_within_tolerance() {
    let p = sextic_polygon();
    for c in [
        AlphaCurve::new(p, 0.25).unwrap().to_curve(),
        BetaCurve::new(p, -0.5).unwrap().to_curve(),
    ] {
        let path = c.to_bezpath(1e-4).unwrap();
        assert!(path.elements().len() >= 2);
        // Every point of the exported path lies within tol of the curve (nearest is global).
        for seg in path.segments() {
            for i in 0..=20 {
                let x = seg.eval(i as f64 / 20.0);
                let n = ParamCurveNearest::nearest(&c, x, 1e-12);
                assert!(n.distance_sq.sqrt() <= 1e-4 + 1e-12, "{x:?}: {n:?}");
            }
        }
        // kurbo's own algorithms run on our curve through the traits.
        let len = c.arclen(1e-9);
        assert!((len - path.perimeter(1e-9)).abs() <= 1e-2 * len);
        assert_eq!(kurbo::ParamCurve::start(&c), kp(p[0]));
        let t = c.inv_arclen(0.5 * len, 1e-10);
        assert!((c.subsegment(0.0..t).arclen(1e-10) - 0.5 * len).abs() <= 1e-8);
    }
}

#[test]
fn bad_accuracy_does_not_panic() {
    let p = [(0., 0.), (1., 3.), (4., -1.), (6., 2.)].map(|(x, y)| DVec2::new(x, y));
    let (c, k) = cubic_pair(p);
    for acc in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!((c.arclen(acc) - k.arclen(1e-12)).abs() <= 1e-9);
        let n = ParamCurveNearest::nearest(&c, Point::new(1.0, 1.0), acc);
        assert!(n.distance_sq.is_finite());
        assert!(c.path_elements(acc).count() >= 2);
    }
}

#[test]
fn sextic_types_implement_the_traits() {
    let p = sextic_polygon();
    let a = AlphaCurve::new(p, 0.25).unwrap();
    let b = BetaCurve::new(p, -0.5).unwrap();
    let (ca, cb) = (a.to_curve(), b.to_curve());
    for t in [0.0, 0.3, 0.7, 1.0] {
        assert_eq!(ParamCurve::eval(&a, t), ParamCurve::eval(&ca, t));
        assert_eq!(
            ParamCurveCurvature::curvature(&b, t),
            ParamCurveCurvature::curvature(&cb, t)
        );
        assert_eq!(
            ParamCurve::eval(&ParamCurveDeriv::deriv(&a), t),
            ParamCurve::eval(&ParamCurveDeriv::deriv(&ca), t)
        );
    }
    assert_eq!(a.arclen(1e-9), ca.arclen(1e-9));
    assert_eq!(
        ParamCurveArea::signed_area(&b),
        ParamCurveArea::signed_area(&cb)
    );
    let q = Point::new(3.0, 1.0);
    assert_eq!(
        ParamCurveNearest::nearest(&a, q, 1e-9).t,
        ParamCurveNearest::nearest(&ca, q, 1e-9).t
    );
    assert_eq!(
        a.to_bezpath(1e-6).unwrap().elements(),
        ca.to_bezpath(1e-6).unwrap().elements()
    );
    assert!(b.to_bezpath(-1.0).is_err());
    // subsegment stays an α-B curve with the same α, on the same piece of the curve.
    let s = a.subsegment(0.25..0.75);
    assert_eq!(s.alpha(), 0.25);
    for u in [0.0, 0.5, 1.0] {
        let x = ParamCurve::eval(&s, u);
        let y = ParamCurve::eval(&a, 0.25 + 0.5 * u);
        assert!(x.distance(y) <= 1e-12, "{x:?} {y:?}");
    }
}
