//! The evaluation algorithms, the conversions and the de Casteljau triangle on slices of any
//! length and any point type: `ballcurve::{eval, convert, Construction}`.
#![no_main]

use ballcurve::glam::{DVec2, DVec3, Vec2, Vec3A};
use ballcurve::{convert, eval, Construction, Point, Scalar};
use ballcurve_fuzz::{
    assert_finite, check_error, family_in_range, points_in_range, t_in_range, Input,
};
use libfuzzer_sys::fuzz_target;

fn run<P: Point>(inp: &mut Input) {
    let len = match inp.byte() % 16 {
        0 => inp.byte() as usize,
        _ => inp.byte() as usize % 27,
    };
    let pts: Vec<P> = inp.points(len);
    let n = len.wrapping_sub(1);
    let family = inp.family(n);
    let t = P::Scalar::from_f64(inp.t());
    let ok_len = (2..=25).contains(&len);
    let pts_ok = points_in_range(&pts);
    let in_range = ok_len && pts_ok && t_in_range(t);
    let fam_ok = in_range && family_in_range::<P::Scalar>(family, n);

    // Point evaluations.
    match eval::basis_sum(family, &pts, t) {
        Ok(p) => {
            assert!(ok_len && family.validate(n).is_ok());
            if fam_ok {
                assert_finite("basis_sum", &[p]);
            }
        }
        Err(e) => check_error(&e),
    }
    for (name, r) in [
        ("de_casteljau", eval::de_casteljau(&pts, t)),
        ("horner", eval::horner(&pts, t)),
        ("horner_deriv", eval::horner_deriv(&pts, t)),
    ] {
        match r {
            Ok(p) => {
                assert!(ok_len, "{name} accepted {len} points");
                if in_range {
                    assert_finite(name, &[p]);
                }
            }
            Err(e) => check_error(&e),
        }
    }

    // Conversions, with an output of the right length or not.
    let out_len = if inp.byte() % 8 == 0 {
        inp.byte() as usize
    } else {
        len
    };
    let mut v = vec![P::ORIGIN; out_len];
    match convert::to_bezier(family, &pts, &mut v) {
        Ok(()) => {
            if fam_ok {
                assert_finite("to_bezier", &v);
            }
        }
        Err(e) => check_error(&e),
    }
    let mut q = vec![P::ORIGIN; out_len];
    match convert::from_bezier(family, &pts, &mut q) {
        // The inverse may overflow next to a singular end of the interval; the API documents
        // no finiteness for it (Curve::from_bezier checks and refuses instead).
        Ok(()) => assert!(ok_len && pts.iter().all(|p| p.is_finite_point())),
        Err(e) => check_error(&e),
    }

    // The de Casteljau triangle (28 fits degree 6, 325 degree 24).
    construction::<P, 28>(inp, &pts, t, in_range);
    construction::<P, 325>(inp, &pts, t, in_range);
}

fn construction<P: Point, const CAP: usize>(inp: &mut Input, pts: &[P], t: P::Scalar, ok: bool) {
    match Construction::<P, CAP>::new(pts, t) {
        Ok(c) => {
            let n = c.degree();
            assert_eq!(n + 1, pts.len());
            assert_eq!(c.points().len(), (n + 1) * (n + 2) / 2);
            for k in 0..=n + 1 {
                assert_eq!(c.level(k).len(), (n + 1).saturating_sub(k));
            }
            let k = inp.byte() as usize;
            let _ = c.level(k);
            let _ = (c.t(), c.point());
            let mut l = vec![P::ORIGIN; inp.byte() as usize % 30];
            let mut r = vec![P::ORIGIN; inp.byte() as usize % 30];
            c.left(&mut l);
            c.right(&mut r);
            if ok {
                assert_finite("construction", c.points());
                assert_finite("construction.left", &l);
                assert_finite("construction.right", &r);
            }
        }
        Err(e) => check_error(&e),
    }
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    match inp.byte() % 6 {
        0 => run::<f64>(&mut inp),
        1 => run::<DVec2>(&mut inp),
        2 => run::<DVec3>(&mut inp),
        3 => run::<f32>(&mut inp),
        4 => run::<Vec2>(&mut inp),
        _ => run::<Vec3A>(&mut inp),
    }
});
