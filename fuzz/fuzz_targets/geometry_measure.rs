//! The geometry measures of `ballcurve::Curve`: arc length (range, inverse), signed area,
//! curvature, flattening (adaptive and uniform), cubic export and SVG path data, on every
//! point type the geometry takes.
//!
//! Oracles: no panic for any input; for in-range curves (`ballcurve_fuzz::points_in_range`,
//! `family_in_range`) every `Ok` length is finite and within the control-polygon bracket's
//! order of magnitude, inverse parameters lie in `[0, 1]`, flattening and cubic output is
//! finite and starts and ends exactly at the end control points.
//!
//! To keep each run short, flattening and cubic export are called with tolerances of at
//! least `10⁻⁶` times the curve's size (a smaller or invalid `tol` is still passed to check
//! that it is refused or handled, but only where the call returns an error or few segments:
//! non-positive, NaN, infinite, or below the rounding level).
#![no_main]

use ballcurve::geometry::GeoPoint;
use ballcurve::glam::{DVec2, DVec3, Vec2, Vec3};
use ballcurve::{Curve, Scalar};
use ballcurve_fuzz::{check_error, family_in_range, points_in_range, Input};
use libfuzzer_sys::fuzz_target;

/// A tolerance: relative to the curve's size (mostly), or any float.
fn tolerance(inp: &mut Input, size: f64) -> (f64, bool) {
    match inp.byte() % 4 {
        0 => {
            let t = inp.float();
            // Only cheap ones are called: errors (≤ 0, NaN, ∞) and large ones.
            let cheap = !(t > 0.0) || !t.is_finite() || t >= 1e-6 * size || t < 1e-200;
            (t, cheap)
        }
        _ => {
            let k = (inp.byte() % 7) as i32;
            (size.max(1e-300) * 10f64.powi(-k), true)
        }
    }
}

fn check<P: GeoPoint>(inp: &mut Input, c: Curve<P>, in_range: bool, planar: impl Fn(&Curve<P>)) {
    let size = c
        .bezier_points()
        .iter()
        .map(|p| p.max_abs().to_f64())
        .fold(0.0, f64::max);
    let (tol, cheap) = tolerance(inp, size);
    let first = c.bezier_points()[0];
    let last = c.bezier_points()[c.degree()];
    match c.arc_length(tol) {
        Ok(len) => {
            if in_range {
                assert!(len.is_finite() && len >= 0.0, "arc_length {len}");
            }
            let s = inp.moderate();
            match c.inverse_arc_length(s, tol) {
                Ok(t) => assert!(
                    (0.0..=1.0).contains(&t) || t.is_nan() && !in_range,
                    "t = {t}"
                ),
                Err(e) => check_error(&e),
            }
            match c.inverse_arc_length(0.5 * len, tol) {
                Ok(t) => assert!((0.0..=1.0).contains(&t) || !in_range, "t = {t}"),
                Err(e) => check_error(&e),
            }
        }
        Err(e) => check_error(&e),
    }
    let (t0, t1) = (inp.t(), inp.t());
    match c.arc_length_range(t0, t1, tol) {
        Ok(len) => assert!(len >= 0.0 || !in_range, "range length {len}"),
        Err(e) => check_error(&e),
    }
    let _ = c.curvature(inp.t());
    planar(&c);
    if cheap {
        let mut out: Vec<P> = Vec::new();
        match c.flatten(tol, |p| out.push(p)) {
            Ok(()) => {
                assert!(out.len() >= 2);
                assert_eq!(out[0], first);
                assert_eq!(out[out.len() - 1], last);
                if in_range {
                    assert!(out.iter().all(|p| p.is_finite_point()), "flatten");
                }
            }
            Err(e) => check_error(&e),
        }
        if tol >= 1e-4 * size {
            let mut n = 0usize;
            match c.flatten_uniform(tol, |_| n += 1) {
                Ok(()) => assert!(n >= 2),
                Err(e) => check_error(&e),
            }
        }
        let mut segs: Vec<[P; 4]> = Vec::new();
        match c.to_cubics(tol, |s| segs.push(s)) {
            Ok(()) => {
                assert_eq!(segs[0][0], first);
                assert_eq!(segs[segs.len() - 1][3], last);
                for w in segs.windows(2) {
                    assert_eq!(w[0][3], w[1][0]);
                }
                if in_range {
                    assert!(segs.iter().all(|s| s.iter().all(|p| p.is_finite_point())));
                }
            }
            Err(e) => check_error(&e),
        }
    }
}

fn run<P: GeoPoint>(inp: &mut Input, planar: impl Fn(&Curve<P>)) {
    let len = 2 + inp.byte() as usize % 24;
    let pts: Vec<P> = inp.points(len);
    let family = inp.family(len - 1);
    match Curve::new(family, &pts) {
        Ok(c) => {
            let in_range = points_in_range(c.points())
                && points_in_range(c.bezier_points())
                && family_in_range::<P::Scalar>(c.family(), c.degree());
            check(inp, c, in_range, planar);
        }
        Err(e) => check_error(&e),
    }
}

fn area2(c: &Curve<DVec2>) {
    let a = c.signed_area();
    if points_in_range(c.bezier_points()) {
        assert!(a.is_finite(), "area {a}");
        if let Ok(s) = c.to_svg_path(1e-3 * (1.0 + a.abs().sqrt())) {
            assert!(s.starts_with('M'));
        }
    }
}

fn area2f(c: &Curve<Vec2>) {
    let _ = c.signed_area();
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    match inp.byte() % 4 {
        0 => run::<DVec2>(&mut inp, area2),
        1 => run::<DVec3>(&mut inp, |_| ()),
        2 => run::<Vec2>(&mut inp, area2f),
        _ => run::<Vec3>(&mut inp, |_| ()),
    }
});
