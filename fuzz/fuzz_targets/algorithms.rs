//! The Ball-native algorithms, every public function: `ballcurve::algorithms` (Wang-Ball and
//! Said-Ball evaluation and derivatives, the native evaluation of every family, degree
//! elevation and reduction), on several point types.
#![no_main]

use ballcurve::algorithms as alg;
use ballcurve::basis::Classic;
use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{Curve, Family, Point, Scalar};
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
    let target = inp.family(n.wrapping_add(1));
    let t = P::Scalar::from_f64(inp.t());
    let ok_len = (2..=25).contains(&len);
    let pts_ok = ok_len && points_in_range(&pts);
    let t_ok = pts_ok && t_in_range(t);
    let fam_ok = family_in_range::<P::Scalar>(family, n);

    // Evaluation and derivatives in the classic forms (validate the length only).
    let classic = [
        ("eval_wang_ball", alg::eval_wang_ball(&pts, t)),
        ("eval_said_ball", alg::eval_said_ball(&pts, t)),
        (
            "eval_classic",
            alg::eval_classic(Classic::Bernstein, &pts, t),
        ),
    ];
    for (name, r) in classic {
        match r {
            Ok(p) => {
                assert!(ok_len, "{name} accepted {len} points");
                if t_ok {
                    assert_finite(name, &[p]);
                }
            }
            Err(e) => check_error(&e),
        }
    }
    for (name, r) in [
        ("deriv_wang_ball", alg::deriv_wang_ball(&pts, t)),
        ("deriv_said_ball", alg::deriv_said_ball(&pts, t)),
    ] {
        match r {
            Ok((p, d)) => {
                if t_ok {
                    assert_finite(name, &[p, d]);
                }
            }
            Err(e) => check_error(&e),
        }
    }
    // Every family natively (validates the parameter too).
    for (name, r) in [
        ("eval_native", alg::eval_native(family, &pts, t)),
        ("deriv_native", alg::deriv_native(family, &pts, t)),
    ] {
        match r {
            Ok(p) => {
                assert!(family.validate(n).is_ok());
                if t_ok && fam_ok {
                    assert_finite(name, &[p]);
                }
            }
            Err(e) => check_error(&e),
        }
    }
    match alg::leading_coefficient(family, &pts) {
        Ok(p) => {
            if pts_ok && fam_ok {
                assert_finite("leading_coefficient", &[p]);
            }
        }
        Err(e) => check_error(&e),
    }

    // Elevation n → n + 1 and reduction n → n − 1, with outputs of the right length or not.
    let up_len = if inp.byte() % 8 == 0 {
        inp.byte() as usize
    } else {
        len + 1
    };
    let mut up = vec![P::ORIGIN; up_len];
    let fam_target_ok = fam_ok && family_in_range::<P::Scalar>(target, n.wrapping_add(1));
    for (name, r) in [
        ("elevate_bezier", alg::elevate_bezier(&pts, &mut up)),
        ("elevate_wang_ball", alg::elevate_wang_ball(&pts, &mut up)),
        ("elevate_said_ball", alg::elevate_said_ball(&pts, &mut up)),
    ] {
        match r {
            Ok(()) => {
                if pts_ok {
                    assert_finite(name, &up);
                }
            }
            Err(e) => check_error(&e),
        }
    }
    match alg::elevate(family, &pts, target, &mut up) {
        Ok(()) => {
            if pts_ok && fam_target_ok {
                assert_finite("elevate", &up);
            }
        }
        Err(e) => check_error(&e),
    }
    let down_len = if inp.byte() % 8 == 0 {
        inp.byte() as usize
    } else {
        len.saturating_sub(1)
    };
    let mut down = vec![P::ORIGIN; down_len];
    let tol = P::Scalar::from_f64(inp.float());
    match alg::reduce_exact(family, &pts, target, tol, &mut down) {
        Ok(_) => {}
        Err(e) => check_error(&e),
    }
    match alg::reduce_best(family, &pts, target, &mut down) {
        Ok(err) => {
            // The reduction solves a linear system next to singular ends too: results are
            // not required finite, but must not panic.
            let _ = (err.l2_squared, err.bound);
        }
        Err(e) => check_error(&e),
    }

    // The curve versions.
    if let Ok(c) = Curve::new(family, &pts) {
        match alg::elevate_curve(&c, target) {
            Ok(k) => {
                assert_eq!(k.degree(), c.degree() + 1);
                assert_finite("elevate_curve", k.points());
            }
            Err(e) => check_error(&e),
        }
        match alg::reduce_exact_curve(&c, target, tol) {
            Ok(Some(k)) => assert_finite("reduce_exact_curve", k.points()),
            Ok(None) => {}
            Err(e) => check_error(&e),
        }
        match alg::reduce_best_curve(&c, target) {
            Ok((k, _)) => assert_finite("reduce_best_curve", k.points()),
            Err(e) => check_error(&e),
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
