//! Compensated evaluation, every public function of `ballcurve::accurate` and the curves'
//! `eval_accurate` family, on `f64`, `DVec2`, `DVec3`: no panic; bad input is an error; for
//! in-range input finite values and nonnegative finite bounds, and the two compensated paths
//! (native, double-double Bézier) within the sum of their certified bounds — both bound the
//! distance to the same exact value.
#![no_main]

use ballcurve::accurate::{self, Accurate};
use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{Curve, Point};
use ballcurve_fuzz::{check_error, family_in_range, points_in_range, t_in_range, Input};
use libfuzzer_sys::fuzz_target;

fn coords<P: Point<Scalar = f64>>(p: P) -> impl Iterator<Item = f64> {
    (0..P::DIM).map(move |k| p.coord(k))
}

fn run<P: Point<Scalar = f64>>(inp: &mut Input) {
    let len = match inp.byte() % 16 {
        0 => inp.byte() as usize,
        _ => inp.byte() as usize % 27,
    };
    let pts: Vec<P> = inp.points(len);
    let n = len.wrapping_sub(1);
    let family = inp.family(n);
    let t = inp.t();
    let ok = (2..=25).contains(&len)
        && points_in_range(&pts)
        && family_in_range::<f64>(family, n)
        && t_in_range(t);
    let results: [(&str, Result<Accurate<P>, ballcurve::Error>); 3] = [
        ("eval", accurate::eval(family, &pts, t)),
        ("deriv", accurate::deriv(family, &pts, t)),
        ("eval_bezier_dd", accurate::eval_bezier_dd(family, &pts, t)),
    ];
    for (name, r) in &results {
        match r {
            Ok(a) => {
                assert!(
                    family.validate(n).is_ok(),
                    "{name} accepted {family:?} n={n}"
                );
                if ok {
                    assert!(coords(a.value).all(f64::is_finite), "{name}: {a:?}");
                    assert!(
                        coords(a.bound).all(|b| b.is_finite() && b >= 0.0),
                        "{name}: {a:?}"
                    );
                }
            }
            Err(e) => check_error(e),
        }
    }
    if let (Ok(a), Ok(b)) = (&results[0].1, &results[2].1) {
        if ok {
            for k in 0..P::DIM {
                let d = (a.value.coord(k) - b.value.coord(k)).abs();
                let s = (a.bound.coord(k) + b.bound.coord(k)) * (1.0 + 1e-15);
                assert!(
                    d <= s,
                    "native {a:?} and bezier-dd {b:?} farther apart than their bounds"
                );
            }
        }
    }
    // The curve methods (compensated Volk–Schumaker on the cached double-double Bézier
    // polygon, another scheme than the free `eval`): a certified bound of their own, so both
    // results lie within the sum of their bounds of the same exact value.
    if let Ok(c) = Curve::new(family, &pts) {
        let r = c.eval_accurate_certified(t);
        if let (true, Ok(a)) = (ok && t_in_range(t), &results[0].1) {
            assert!(coords(r.value).all(f64::is_finite), "curve: {r:?}");
            assert!(
                coords(r.bound).all(|b| b.is_finite() && b >= 0.0),
                "curve: {r:?}"
            );
            for k in 0..P::DIM {
                let d = (a.value.coord(k) - r.value.coord(k)).abs();
                let s = (a.bound.coord(k) + r.bound.coord(k)) * (1.0 + 1e-15);
                assert!(
                    d <= s,
                    "free eval {a:?} and curve {r:?} farther apart than their bounds"
                );
            }
        }
        let _ = (
            c.eval_accurate(t),
            c.deriv_accurate(t),
            c.eval_with_error_bound(t),
        );
    }
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    match inp.byte() % 3 {
        0 => run::<f64>(&mut inp),
        1 => run::<DVec2>(&mut inp),
        _ => run::<DVec3>(&mut inp),
    }
});
