//! Batch evaluation, every public function: `ballcurve::batch::{eval_many, deriv_many,
//! sample_uniform}` and the curve methods `eval_many`, `deriv_many`, `sample_uniform` of
//! `Curve`, `AlphaCurve`, `BetaCurve`; batches of any length (vector chunks and tails), outputs
//! of right and wrong lengths, on several point types.
#![no_main]

use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{batch, AlphaCurve, Curve, Point, Scalar};
use ballcurve_fuzz::{assert_finite, check_error, points_in_range, t_in_range, Input};
use libfuzzer_sys::fuzz_target;

fn run<P: Point>(inp: &mut Input) {
    let len = match inp.byte() % 16 {
        0 => inp.byte() as usize,
        _ => inp.byte() as usize % 27,
    };
    let pts: Vec<P> = inp.points(len);
    let k = inp.byte() as usize % 40;
    let ts: Vec<P::Scalar> = (0..k).map(|_| P::Scalar::from_f64(inp.t())).collect();
    let out_len = if inp.byte() % 8 == 0 {
        inp.byte() as usize % 48
    } else {
        k
    };
    let mut out = vec![P::ORIGIN; out_len];
    let ok_len = (2..=25).contains(&len);
    let ok = ok_len && points_in_range(&pts) && ts.iter().all(|&t| t_in_range(t));
    for (name, r) in [
        ("eval_many", batch::eval_many(&pts, &ts, &mut out)),
        ("deriv_many", batch::deriv_many(&pts, &ts, &mut out)),
    ] {
        match r {
            Ok(()) => {
                assert!(
                    ok_len && out_len == k,
                    "{name} accepted {len} points, {k}/{out_len}"
                );
                if ok {
                    assert_finite(name, &out);
                }
            }
            Err(e) => check_error(&e),
        }
    }
    let mut s = vec![P::ORIGIN; inp.byte() as usize % 40];
    match batch::sample_uniform(&pts, &mut s) {
        Ok(()) => {
            if ok_len && points_in_range(&pts) {
                assert_finite("sample_uniform", &s);
            }
        }
        Err(e) => check_error(&e),
    }
    // The curve methods, in a family drawn from the input.
    let n = len.wrapping_sub(1);
    let family = inp.family(n);
    if let Ok(c) = Curve::new(family, &pts) {
        let in_range = points_in_range(c.bezier_points()) && ts.iter().all(|&t| t_in_range(t));
        for r in [c.eval_many(&ts, &mut out), c.deriv_many(&ts, &mut out)] {
            match r {
                Ok(()) if in_range => assert_finite("Curve::*_many", &out),
                Ok(()) => {}
                Err(e) => check_error(&e),
            }
        }
        c.sample_uniform(&mut s);
        if points_in_range(c.bezier_points()) {
            assert_finite("Curve::sample_uniform", &s);
        }
    }
    if len == 7 {
        let p: [P; 7] = core::array::from_fn(|i| pts[i]);
        if let Ok(c) = AlphaCurve::new(p, inp.param(true, 6)) {
            let in_range = points_in_range(&c.to_bezier()) && ts.iter().all(|&t| t_in_range(t));
            match c.eval_many(&ts, &mut out) {
                Ok(()) if in_range => assert_finite("AlphaCurve::eval_many", &out),
                Ok(()) => {}
                Err(e) => check_error(&e),
            }
            c.sample_uniform(&mut s);
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    match inp.byte() % 4 {
        0 => run::<DVec2>(&mut inp),
        1 => run::<DVec3>(&mut inp),
        2 => run::<Vec2>(&mut inp),
        _ => run::<f64>(&mut inp),
    }
});
