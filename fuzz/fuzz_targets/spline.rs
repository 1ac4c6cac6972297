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
    let continuity = [Continuity::G0, Continuity::G1, Continuity::C1, Continuity::G2, Continuity::C2]
        [(inp.byte() % 5) as usize];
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
    let _ = (spline.eval(u), spline.deriv(u), spline.second_deriv(u), spline.locate(u));
    for j in 0..=spline.joins() {
        let _ = spline.join_mismatch(j, continuity);
    }
    match spline.split(u) {
        Ok((l, r)) => assert!(l.len() + r.len() >= spline.len()),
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
            assert_eq!(format!("{spline:?}"), format!("{before:?}"), "unchanged on error");
        }
    }
});
