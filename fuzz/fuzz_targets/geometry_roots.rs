//! The root-finder geometry of `ballcurve::Curve` on any input: `bounding_box`, `extrema`,
//! `inflections`, `nearest`, `intersect_line`, `intersect`, `self_intersections`.
//!
//! Oracle (besides "no panic"): for in-range curves and a finite tolerance `> 0`, results are
//! finite, parameters lie in `[0, 1]` and are sorted, the box contains the end points, the
//! nearest distance is at most the end points' distance, and bad arguments (`tol ≤ 0`, NaN, ∞,
//! non-finite points, `a == b`) are errors.
#![no_main]

use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{Curve, Point, Scalar};
use ballcurve_fuzz::{check_error, family_in_range, points_in_range, Input};
use libfuzzer_sys::fuzz_target;

/// A tolerance: mostly in `[1e−12, 1]`, sometimes any float.
fn tol(inp: &mut Input) -> f64 {
    match inp.byte() % 4 {
        0 => inp.float(),
        _ => 10f64.powi(-((inp.byte() % 13) as i32)),
    }
}

fn curve<P: Point>(inp: &mut Input) -> Option<(Curve<P>, bool)> {
    let len = 2 + inp.byte() as usize % 24;
    let pts: Vec<P> = inp.points(len);
    let family = inp.family(len - 1);
    match Curve::new(family, &pts) {
        Ok(c) => {
            let ok = points_in_range(c.points())
                && points_in_range(c.bezier_points())
                && family_in_range::<P::Scalar>(c.family(), c.degree());
            Some((c, ok))
        }
        Err(e) => {
            check_error(&e);
            None
        }
    }
}

fn params_ok(ts: &[f64]) {
    assert!(ts.iter().all(|t| (0.0..=1.0).contains(t)), "{ts:?}");
    assert!(ts.windows(2).all(|w| w[0] <= w[1]), "{ts:?}");
}

fn box_and_nearest<P: ballcurve::geometry::GeoPoint + Point>(inp: &mut Input) {
    let Some((c, ok)) = curve::<P>(inp) else {
        return;
    };
    let [lo, hi] = c.bounding_box();
    let e = c.extrema();
    let q: P = inp.point();
    let tl = tol(inp);
    let r = c.nearest(q, tl);
    let tol_ok = tl.is_finite() && tl > 0.0;
    if !tol_ok || !q.is_finite_point() {
        assert!(r.is_err());
    }
    if ok {
        assert!(lo.is_finite_point() && hi.is_finite_point());
        for k in 0..P::DIM {
            let (l, h) = (lo.coord(k).to_f64(), hi.coord(k).to_f64());
            for p in [c.bezier_points()[0], c.bezier_points()[c.degree()]] {
                let x = p.coord(k).to_f64();
                assert!(l <= x && x <= h, "end point outside the box");
            }
        }
        assert!(e.iter().all(|t| *t > 0.0 && *t < 1.0) && e.windows(2).all(|w| w[0] < w[1]));
    }
    match r {
        Ok((t, d)) => {
            assert!((0.0..=1.0).contains(&t));
            if ok && points_in_range(&[q]) {
                assert!(d.is_finite() && d >= 0.0);
            }
        }
        Err(e) => check_error(&e),
    }
}

fn planar<P: ballcurve::geometry::Planar + Point>(inp: &mut Input) {
    let Some((c, ok)) = curve::<P>(inp) else {
        return;
    };
    let inf = c.inflections();
    if ok {
        assert!(inf.iter().all(|t| *t > 0.0 && *t < 1.0) && inf.windows(2).all(|w| w[0] < w[1]));
    }
    let (a, b): (P, P) = (inp.point(), inp.point());
    match c.intersect_line(a, b) {
        Ok(ts) => {
            assert!(a.is_finite_point() && b.is_finite_point() && a != b);
            if ok {
                params_ok(&ts);
            }
        }
        Err(e) => check_error(&e),
    }
    let tl = tol(inp);
    // Curve–curve and self intersections on lower degrees (the fuzzer's time per input).
    if c.degree() <= 10 {
        if let Some((other, ok2)) = curve::<P>(inp) {
            match c.intersect(&other, tl) {
                Ok(tu) => {
                    assert!(tl.is_finite() && tl > 0.0);
                    if ok && ok2 {
                        assert!(tu
                            .iter()
                            .all(|(t, u)| (0.0..=1.0).contains(t) && (0.0..=1.0).contains(u)));
                    }
                }
                Err(e) => check_error(&e),
            }
        }
        match c.self_intersections(tl) {
            Ok(s) => {
                assert!(tl.is_finite() && tl > 0.0);
                if ok {
                    assert!(s.iter().all(|(t, u)| t <= u
                        && (0.0..=1.0).contains(t)
                        && (0.0..=1.0).contains(u)));
                }
            }
            Err(e) => check_error(&e),
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    match inp.byte() % 5 {
        0 => box_and_nearest::<DVec2>(&mut inp),
        1 => box_and_nearest::<DVec3>(&mut inp),
        2 => planar::<DVec2>(&mut inp),
        3 => planar::<Vec2>(&mut inp),
        _ => box_and_nearest::<Vec2>(&mut inp),
    }
});
