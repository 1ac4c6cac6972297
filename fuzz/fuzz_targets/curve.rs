//! The runtime-degree curve, every constructor and method, on several point types:
//! `ballcurve::Curve` (and the `Point` helpers it is built on).
#![no_main]

use ballcurve::glam::{DVec2, DVec3, DVec4, Vec2, Vec3, Vec4};
use ballcurve::{Curve, Family, Point, Scalar};
use ballcurve_fuzz::{
    assert_finite, check_error, family_in_range, points_in_range, t_in_range, Input,
};
use libfuzzer_sys::fuzz_target;

fn check<P: Point>(inp: &mut Input, c: Curve<P>, in_range: bool) {
    let n = c.degree();
    let t = P::Scalar::from_f64(inp.t());
    let t_ok = in_range && t_in_range(t);
    assert!((1..=24).contains(&n));
    assert_eq!(c.points().len(), n + 1);
    assert_eq!(c.bezier_points().len(), n + 1);
    assert!(c.family().validate(n).is_ok());
    let vals = [
        c.eval(t),
        c.eval_basis_sum(t),
        c.deriv(t),
        c.reverse().eval(t),
        c.hodograph().eval(t),
        c.construction(t).point(),
    ];
    if in_range {
        assert_finite("points", c.points());
        assert_finite("bezier_points", c.bezier_points());
        assert_finite("tangents", &[c.start_tangent(), c.end_tangent()]);
    }
    if t_ok {
        assert_finite("eval, deriv, …", &vals);
        assert_finite("construction", c.construction(t).points());
    }
    match c.split(t) {
        Ok((l, r)) => {
            assert_eq!((l.degree(), r.degree()), (n, n));
            assert_finite("split", l.points());
            assert_finite("split", r.points());
            if t_ok {
                assert_finite("split", l.bezier_points());
                assert_finite("split", r.bezier_points());
            }
        }
        Err(e) => check_error(&e),
    }
    let a = P::Scalar::from_f64(inp.moderate());
    let b: P = inp.point();
    match c.transform(|q| q * a + b) {
        Ok(k) => assert_finite("transform", k.points()),
        Err(e) => check_error(&e),
    }
    let p = inp.param(matches!(c.family(), Family::Alpha(_)), n);
    match c.with_parameter(p) {
        Ok(k) => assert_eq!(k.points(), c.points()),
        Err(e) => check_error(&e),
    }
    let f = inp.family(n);
    match c.to_family(f) {
        Ok(k) => {
            assert_eq!(k.family(), f);
            assert_finite("to_family", k.points());
        }
        Err(e) => check_error(&e),
    }
    // The Point helpers, any coordinate index.
    let q = c.points()[0];
    let k = inp.byte() as usize % 6;
    let mut q2 = q;
    q2.set_coord(k, q.coord(k));
    assert!(q2 == q || !q.is_finite_point());
    let _ = (q.max_abs(), q.lerp_to(b, t));
}

fn run<P: Point>(inp: &mut Input) {
    let len = match inp.byte() % 16 {
        0 => inp.byte() as usize,
        _ => inp.byte() as usize % 27,
    };
    let pts: Vec<P> = inp.points(len);
    let n = len.wrapping_sub(1);
    let family = inp.family(n);
    let made = [
        Curve::new(family, &pts),
        Curve::bezier(&pts),
        Curve::wang_ball(&pts),
        Curve::said_ball(&pts),
        Curve::from_bezier(family, &pts),
    ];
    for c in made {
        match c {
            Ok(c) => {
                assert!((2..=25).contains(&len), "accepted {len} points");
                // In range: the curve's own control points and parameter (for from_bezier
                // the points are the solution of P·M = V, not the input).
                let in_range = points_in_range(c.points())
                    && family_in_range::<P::Scalar>(c.family(), c.degree());
                check(inp, c, in_range);
            }
            Err(e) => check_error(&e),
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut inp = Input::new(data);
    match inp.byte() % 7 {
        0 => run::<DVec2>(&mut inp),
        1 => run::<DVec3>(&mut inp),
        2 => run::<DVec4>(&mut inp),
        3 => run::<f64>(&mut inp),
        4 => run::<Vec2>(&mut inp),
        5 => run::<Vec3>(&mut inp),
        _ => run::<Vec4>(&mut inp),
    }
});
