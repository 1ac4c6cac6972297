//! The paper's sextic curves, every method: `ballcurve::{AlphaCurve, BetaCurve}` and
//! `construction::{alpha_geometry, beta_geometry}`.
#![no_main]

use ballcurve::construction::{alpha_geometry, beta_geometry};
use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{AlphaCurve, BetaCurve, Family, Point, Scalar};
use ballcurve_fuzz::{
    assert_finite, check_error, family_in_range, points_in_range, t_in_range, Input,
};
use libfuzzer_sys::fuzz_target;

macro_rules! exercise {
    ($inp:ident, $P:ty, $Curve:ident, $variant:ident, $alpha:expr, $param:ident, $with:ident,
     $set:ident, $geometry:ident, [$($g:ident),*]) => {{
        let pts: [$P; 7] = core::array::from_fn(|_| $inp.point());
        let p = $inp.param($alpha, 6);
        let t = <$P as Point>::Scalar::from_f64($inp.t());
        let fam_ok = family_in_range::<<$P as Point>::Scalar>(Family::$variant(p), 6);
        let in_range = points_in_range(&pts) && fam_ok;
        let t_ok = in_range && t_in_range(t);
        // The free geometry function takes any parameter; finite for in-range input.
        let g = $geometry(&pts, p);
        if in_range {
            assert_finite("geometry", &[$(g.$g),*]);
        }
        let made = [$Curve::new(pts, p), $Curve::from_bezier(pts, p)];
        for c in made {
            let mut c = match c {
                Ok(c) => c,
                Err(e) => {
                    check_error(&e);
                    continue;
                }
            };
            assert!(Family::$variant(p).validate(6).is_ok());
            assert_eq!(c.$param().to_bits(), p.to_bits());
            assert_eq!(c.family(), Family::$variant(p));
            let v = c.to_bezier();
            let vals = [
                c.eval(t),
                c.eval_basis_sum(t),
                c.deriv(t),
                c.start_tangent(),
                c.end_tangent(),
                c.reverse().eval(t),
                c.hodograph().eval(t),
                c.to_curve().eval(t),
                c.construction(t).point(),
            ];
            if in_range {
                assert_finite("points / to_bezier", c.points());
                assert_finite("to_bezier", &v);
                assert_finite("tangents", &vals[3..5]);
            }
            if t_ok {
                assert_finite("eval, deriv, …", &vals);
                assert_finite("construction", c.construction(t).points());
            }
            let g = c.geometry();
            if in_range {
                assert_finite("geometry", &[$(g.$g),*]);
            }
            match c.split(t) {
                Ok((l, r)) => {
                    // split checks the pieces' control points; their Bézier polygons are
                    // finite when the input is in range (at |P| ≈ f64::MAX, P·M can overflow).
                    let (lb, rb) = (l.to_bezier(), r.to_bezier());
                    let all: &[&[$P]] = if t_ok {
                        &[l.points(), r.points(), &lb, &rb]
                    } else {
                        &[l.points(), r.points()]
                    };
                    if !all.iter().all(|s| s.iter().all(|q| q.is_finite_point())) {
                        panic!(
                            "split({t:?}) of {:?} (parameter {p:?}) gave non-finite pieces {all:?}",
                            c.points()
                        );
                    }
                }
                Err(e) => check_error(&e),
            }
            // An affine map from the input.
            let a = <$P as Point>::Scalar::from_f64($inp.moderate());
            let b: $P = $inp.point();
            match c.transform(|q| q * a + b) {
                Ok(k) => {
                    assert_finite("transform", k.points());
                    // In range is about the new curve's own points (b may be near f64::MAX).
                    if fam_ok && points_in_range(k.points()) {
                        assert_finite("transform", &k.to_bezier());
                    }
                }
                Err(e) => check_error(&e),
            }
            // A new parameter: on error the curve must be unchanged.
            let q = $inp.param($alpha, 6);
            let before = c;
            match c.$with(q) {
                Ok(k) => assert_eq!(k.points(), c.points()),
                Err(e) => check_error(&e),
            }
            match c.$set(q) {
                Ok(()) => assert_eq!(c.$param().to_bits(), q.to_bits()),
                Err(e) => {
                    check_error(&e);
                    assert_eq!(c, before, "failed setter changed the curve");
                }
            }
        }
    }};
}

fn run<P: Point>(inp: &mut Input) {
    if inp.byte() & 1 == 0 {
        exercise!(
            inp,
            P,
            AlphaCurve,
            Alpha,
            true,
            alpha,
            with_alpha,
            set_alpha,
            alpha_geometry,
            [v1, v3, v5, q1, q2]
        );
    } else {
        exercise!(
            inp,
            P,
            BetaCurve,
            Beta,
            false,
            beta,
            with_beta,
            set_beta,
            beta_geometry,
            [v1, v2, v4, v5]
        );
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
