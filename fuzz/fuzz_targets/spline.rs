//! Splines: construction with continuity checks, interpolation, local tension, split and
//! evaluation: `ballcurve::spline`.
#![no_main]

use ballcurve::glam::DVec2;
use ballcurve::spline::{Continuity, Ends, Spline};
use ballcurve::Curve;
use ballcurve_fuzz::{check_error, Input};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    let n = inp.degree().min(30);
    let family = inp.family(n.min(24));
    let continuity = [
        Continuity::G0,
        Continuity::G1,
        Continuity::C1,
        Continuity::G2,
        Continuity::C2,
    ][(inp.byte() % 5) as usize];
    let ends = match inp.byte() % 3 {
        0 => Ends::Natural,
        1 => Ends::Clamped(inp.point(), inp.point()),
        _ => Ends::Periodic,
    };
    let len = (inp.byte() % 16) as usize;
    let pts: Vec<DVec2> = inp.points(len);
    let mut spline = match Spline::interpolate(family, n, &pts, continuity, ends) {
        Ok(s) => s,
        Err(e) => {
            check_error(&e);
            // segments given directly
            let k = (inp.byte() % 4) as usize;
            let segs: Vec<Curve<DVec2>> = (0..k)
                .filter_map(|_| Curve::new(family, &inp.points::<DVec2>(n.clamp(1, 24) + 1)).ok())
                .collect();
            match Spline::new(segs, continuity) {
                Ok(s) => s,
                Err(e) => {
                    check_error(&e);
                    return;
                }
            }
        }
    };
    let u = inp.t() * spline.len() as f64;
    let _ = (
        spline.eval(u),
        spline.deriv(u),
        spline.second_deriv(u),
        spline.locate(u),
    );
    for j in 0..=spline.joins() {
        let _ = spline.join_mismatch(j, continuity);
    }
    match spline.split(u) {
        Ok((l, r)) => assert!(l.len() + r.len() >= spline.len()),
        Err(e) => check_error(&e),
    }
    // The geometry by delegation: box, nearest point, length, flattening, cubic export and
    // SVG path data, at a tolerance relative to the spline's size (at least 10⁻⁶ of it, to
    // keep runs short) or an invalid one.
    let [lo, hi] = spline.bounding_box();
    let size = lo.abs().max(hi.abs()).max_element();
    let tol = match inp.byte() % 4 {
        0 => [0.0, -1.0, f64::NAN, f64::INFINITY][(inp.byte() % 4) as usize],
        _ => size.max(1e-300) * 10f64.powi(-((inp.byte() % 7) as i32)),
    };
    let q = inp.point::<DVec2>();
    match spline.nearest(q, tol) {
        Ok((u, _)) => assert!(
            u.is_nan() || (0.0..=spline.knots()[spline.len()]).contains(&u),
            "nearest u = {u}"
        ),
        Err(e) => check_error(&e),
    }
    match spline.arc_length(tol) {
        Ok(l) => assert!(!(l < 0.0), "length {l}"),
        Err(e) => check_error(&e),
    }
    let start = spline.segments()[0].bezier_points()[0];
    let end = *spline.segments()[spline.len() - 1]
        .bezier_points()
        .last()
        .unwrap();
    let mut line = Vec::new();
    match spline.flatten(tol, |p| line.push(p)) {
        Ok(()) => assert!(line.len() >= 2 && line[0] == start && line[line.len() - 1] == end),
        Err(e) => check_error(&e),
    }
    let mut pieces: Vec<[DVec2; 4]> = Vec::new();
    match spline.to_cubics(tol, |c| pieces.push(c)) {
        Ok(()) => {
            assert!(pieces[0][0] == start && pieces[pieces.len() - 1][3] == end);
            assert!(
                pieces.windows(2).all(|w| w[0][3] == w[1][0]),
                "pieces chain"
            );
        }
        Err(e) => check_error(&e),
    }
    match spline.to_svg_path(tol) {
        Ok(d) => assert!(d.starts_with('M') && d.matches('C').count() == pieces.len()),
        Err(e) => check_error(&e),
    }
    let i = (inp.byte() % 4) as usize;
    let alpha = inp.byte() % 2 == 0;
    let p = inp.param(alpha, spline.degree());
    let before = spline.clone();
    match spline.set_parameter(i, p) {
        Ok(()) => {}
        Err(e) => {
            check_error(&e);
            // Compared as Debug text: bit for bit, NaN included (the compensated evaluation's
            // cached residuals are NaN for points near the largest float, and NaN ≠ NaN).
            assert_eq!(
                format!("{spline:?}"),
                format!("{before:?}"),
                "unchanged on error"
            );
        }
    }
});
