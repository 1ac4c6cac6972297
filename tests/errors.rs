//! Every kind of bad input: the `Error` variant and a `Display` message that names the
//! argument, its value and what is allowed. Plus the documented non-errors: `eval` at NaN
//! gives NaN, outside `[0, 1]` it extrapolates the polynomial, and huge `t` never panics.

use ballcurve_exact::rational as common;

use ballcurve::basis::{self, Family};
use ballcurve::domain;
use ballcurve::glam::{DVec2, DVec3, Vec2};
use ballcurve::{convert, eval, AlphaBasis, AlphaCurve, BetaBasis, BetaCurve, Curve, Error};
use common::*;

fn poly7() -> [DVec2; 7] {
    [
        (0., 0.),
        (1., 2.),
        (2., -1.),
        (3., 3.),
        (4., 0.5),
        (5., 2.),
        (6., 0.),
    ]
    .map(|(x, y)| DVec2::new(x, y))
}

/// Asserts a `Parameter` error for `name = value` at `degree` and checks its message.
fn assert_parameter_error(r: Result<(), Error>, name: &str, value: f64, degree: usize) {
    let e = r.expect_err("must be rejected");
    match e {
        Error::Parameter {
            name: n,
            value: v,
            degree: d,
            interval,
        } => {
            assert_eq!(n, name);
            assert!(
                v == value || (v.is_nan() && value.is_nan()),
                "{v} vs {value}"
            );
            assert_eq!(d, degree);
            let expected = match name {
                "alpha" => domain::alpha(degree),
                _ => domain::beta(degree),
            };
            assert_eq!(interval, expected);
            let msg = e.to_string();
            assert!(msg.contains(name), "{msg}");
            assert!(msg.contains(&format!("{value}")), "{msg}");
            assert!(msg.contains(&format!("{interval}")), "{msg}");
            assert!(msg.contains(&format!("degree {degree}")), "{msg}");
        }
        other => panic!("expected Error::Parameter, got {other:?}"),
    }
}

/// Every entry point that takes a sextic α, with `alpha = a`.
fn alpha_entry_points(a: f64) -> Vec<Result<(), Error>> {
    let mut out = [0.0; 7];
    let mut m = [0.0; 49];
    let mut v = [DVec2::ZERO; 7];
    let c = AlphaCurve::new(poly7(), 0.5).expect("valid");
    let mut c2 = c;
    let r = vec![
        AlphaBasis::new(a).map(drop),
        AlphaCurve::new(poly7(), a).map(drop),
        AlphaCurve::from_bezier(poly7(), a).map(drop),
        c.with_alpha(a).map(drop),
        c2.set_alpha(a),
        basis::alpha(6, a, 0.5, &mut out),
        basis::deriv(Family::Alpha(a), 6, 0.5, &mut out),
        basis::bernstein_matrix(Family::Alpha(a), 6, &mut m),
        convert::to_bezier(Family::Alpha(a), &poly7(), &mut v),
        convert::from_bezier(Family::Alpha(a), &poly7(), &mut v),
        eval::basis_sum(Family::Alpha(a), &poly7(), 0.5).map(drop),
        Curve::new(Family::Alpha(a), &poly7()).map(drop),
        Curve::new(Family::Alpha(0.5), &poly7())
            .expect("valid")
            .with_parameter(a)
            .map(drop),
    ];
    if r[4].is_err() {
        assert_eq!(c2, c, "set_alpha must leave the curve unchanged on error");
    } else {
        assert_eq!(c2.alpha(), a);
    }
    r
}

fn beta_entry_points(b: f64) -> Vec<Result<(), Error>> {
    let mut out = [0.0; 7];
    let mut m = [0.0; 49];
    let mut v = [DVec2::ZERO; 7];
    let c = BetaCurve::new(poly7(), 0.5).expect("valid");
    let mut c2 = c;
    let r = vec![
        BetaBasis::new(b).map(drop),
        BetaCurve::new(poly7(), b).map(drop),
        BetaCurve::from_bezier(poly7(), b).map(drop),
        c.with_beta(b).map(drop),
        c2.set_beta(b),
        basis::beta(6, b, 0.5, &mut out),
        basis::deriv(Family::Beta(b), 6, 0.5, &mut out),
        basis::bernstein_matrix(Family::Beta(b), 6, &mut m),
        convert::to_bezier(Family::Beta(b), &poly7(), &mut v),
        convert::from_bezier(Family::Beta(b), &poly7(), &mut v),
        eval::basis_sum(Family::Beta(b), &poly7(), 0.5).map(drop),
        Curve::new(Family::Beta(b), &poly7()).map(drop),
    ];
    if r[4].is_err() {
        assert_eq!(c2, c, "set_beta must leave the curve unchanged on error");
    } else {
        assert_eq!(c2.beta(), b);
    }
    r
}

/// The next double towards −∞ / +∞.
fn next_down(x: f64) -> f64 {
    if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}
fn next_up(x: f64) -> f64 {
    if x >= 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

#[test]
fn alpha_nan_and_infinities() {
    for a in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for r in alpha_entry_points(a) {
            assert_parameter_error(r, "alpha", a, 6);
        }
    }
}

#[test]
fn beta_nan_and_infinities() {
    for b in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for r in beta_entry_points(b) {
            assert_parameter_error(r, "beta", b, 6);
        }
    }
}

/// `(−2/3, 1]`: the double nearest −2/3 lies just above −2/3 (accepted); the next one down
/// lies below (rejected); 1 is accepted, the next double above 1 is not; also clearly outside.
#[test]
fn alpha_outside_the_interval_on_both_sides() {
    let near = -2.0 / 3.0;
    assert!(
        f64_to_q(near) > q(-2, 3),
        "the double nearest -2/3 is above -2/3"
    );
    assert!(alpha_entry_points(near).into_iter().all(|r| r.is_ok()));
    assert!(alpha_entry_points(1.0).into_iter().all(|r| r.is_ok()));
    for a in [
        next_down(near),
        -0.7,
        -1.0,
        -5.0,
        next_up(1.0),
        1.001,
        2.0,
        1e300,
    ] {
        for r in alpha_entry_points(a) {
            assert_parameter_error(r, "alpha", a, 6);
        }
    }
}

/// `(−2, 1]`: −2 itself is rejected (open end), the next double up accepted.
#[test]
fn beta_outside_the_interval_on_both_sides() {
    assert!(beta_entry_points(next_up(-2.0))
        .into_iter()
        .all(|r| r.is_ok()));
    assert!(beta_entry_points(1.0).into_iter().all(|r| r.is_ok()));
    for b in [-2.0, next_down(-2.0), -3.0, next_up(1.0), 1.5, -1e300] {
        for r in beta_entry_points(b) {
            assert_parameter_error(r, "beta", b, 6);
        }
    }
}

/// Other degrees carry their own interval in the error.
#[test]
fn parameter_errors_at_other_degrees() {
    let pts: Vec<DVec2> = (0..9).map(|i| DVec2::new(i as f64, 0.0)).collect();
    // degree 8: α ∈ (−8/27, 1], β ∈ (−15/13, 1]
    assert_parameter_error(
        Curve::new(Family::Alpha(-0.3), &pts).map(drop),
        "alpha",
        -0.3,
        8,
    );
    assert_parameter_error(
        Curve::new(Family::Beta(-1.2), &pts).map(drop),
        "beta",
        -1.2,
        8,
    );
    assert!(Curve::new(Family::Alpha(-0.29), &pts).is_ok());
    let mut out = [0.0; 9];
    assert_parameter_error(basis::beta(8, 1.01, 0.5, &mut out), "beta", 1.01, 8);
}

fn assert_degree_error(r: Result<(), Error>, degree: usize) {
    let e = r.expect_err("bad degree");
    assert_eq!(
        e,
        Error::Degree {
            degree,
            min: 1,
            max: 24
        }
    );
    let msg = e.to_string();
    assert!(msg.contains(&format!("degree = {degree}")), "{msg}");
    assert!(msg.contains("1..=24"), "{msg}");
}

#[test]
fn degree_zero_and_twenty_five() {
    for n in [0usize, 25, 100] {
        let mut out = vec![0.0; n + 1];
        assert_degree_error(basis::bernstein(n, 0.5, &mut out), n);
        assert_degree_error(basis::said_ball(n, 0.5, &mut out), n);
        assert_degree_error(basis::wang_ball(n, 0.5, &mut out), n);
        assert_degree_error(basis::alpha(n, 0.5, 0.5, &mut out), n);
        assert_degree_error(basis::beta(n, 0.5, 0.5, &mut out), n);
        assert_degree_error(basis::deriv(Family::Bernstein, n, 0.5, &mut out), n);
        let mut m = vec![0.0; (n + 1) * (n + 1)];
        assert_degree_error(basis::bernstein_matrix(Family::WangBall, n, &mut m), n);
        let pts = vec![DVec2::ONE; n + 1];
        let mut v = pts.clone();
        assert_degree_error(Curve::new(Family::SaidBall, &pts).map(drop), n);
        assert_degree_error(Curve::from_bezier(Family::SaidBall, &pts).map(drop), n);
        assert_degree_error(convert::to_bezier(Family::Bernstein, &pts, &mut v), n);
        assert_degree_error(convert::from_bezier(Family::Bernstein, &pts, &mut v), n);
        assert_degree_error(eval::basis_sum(Family::Bernstein, &pts, 0.5).map(drop), n);
        assert_degree_error(eval::de_casteljau(&pts, 0.5).map(drop), n);
        assert_degree_error(eval::horner(&pts, 0.5).map(drop), n);
        assert_degree_error(eval::horner_deriv(&pts, 0.5).map(drop), n);
    }
    assert_degree_error(basis::check_degree(0), 0);
    assert!(basis::check_degree(24).is_ok() && basis::check_degree(1).is_ok());
}

fn assert_length_error(r: Result<(), Error>, name: &str, expected: usize, actual: usize) {
    let e = r.expect_err("bad length");
    assert_eq!(
        e,
        Error::Length {
            name: match name {
                "out" => "out",
                "points" => "points",
                _ => "bezier",
            },
            expected,
            actual
        }
    );
    let msg = e.to_string();
    assert!(
        msg.contains(name) && msg.contains(&expected.to_string()),
        "{msg}"
    );
    assert!(msg.contains(&actual.to_string()), "{msg}");
}

#[test]
fn wrong_out_length() {
    for len in [0usize, 6, 8] {
        let mut out = vec![0.0; len];
        assert_length_error(basis::bernstein(6, 0.5, &mut out), "out", 7, len);
        assert_length_error(basis::alpha(6, 0.5, 0.5, &mut out), "out", 7, len);
        assert_length_error(basis::beta(6, 0.5, 0.5, &mut out), "out", 7, len);
        assert_length_error(
            basis::deriv(Family::WangBall, 6, 0.5, &mut out),
            "out",
            7,
            len,
        );
        let mut v = vec![DVec2::ZERO; len];
        assert_length_error(
            convert::to_bezier(Family::Alpha(0.5), &poly7(), &mut v),
            "out",
            7,
            len,
        );
        assert_length_error(
            convert::from_bezier(Family::Beta(0.5), &poly7(), &mut v),
            "out",
            7,
            len,
        );
    }
    let mut m = vec![0.0; 48];
    assert_length_error(
        basis::bernstein_matrix(Family::Beta(0.0), 6, &mut m),
        "out",
        49,
        48,
    );
    // empty point slices
    let empty: [DVec2; 0] = [];
    let mut v: [DVec2; 0] = [];
    assert_length_error(
        Curve::new(Family::Bernstein, &empty).map(drop),
        "points",
        2,
        0,
    );
    assert_length_error(
        convert::to_bezier(Family::Bernstein, &empty, &mut v),
        "points",
        2,
        0,
    );
    assert_length_error(
        convert::from_bezier(Family::Bernstein, &empty, &mut v),
        "bezier",
        2,
        0,
    );
    assert_length_error(eval::de_casteljau(&empty, 0.5).map(drop), "bezier", 2, 0);
    assert_length_error(
        eval::basis_sum(Family::Bernstein, &empty, 0.5).map(drop),
        "points",
        2,
        0,
    );
    // A construction that does not fit its capacity names the longest polygon that fits:
    // 10 triangle points hold a polygon of 4 (4·5/2 = 10), 28 one of 7.
    let r = ballcurve::Construction::<f64, 10>::new(&[0.0; 5], 0.5).map(drop);
    assert_length_error(r, "bezier", 4, 5);
    assert!(ballcurve::Construction::<f64, 10>::new(&[0.0; 4], 0.5).is_ok());
    let r = ballcurve::Construction::<f64, 28>::new(&[0.0; 8], 0.5).map(drop);
    assert_length_error(r, "bezier", 7, 8);
    let r = ballcurve::Construction::<f64, 28>::new(&[], 0.5).map(drop);
    assert_length_error(r, "bezier", 1, 0);
}

fn assert_nonfinite(r: Result<(), Error>, name: &str, index: usize) {
    let e = r.expect_err("non-finite input");
    match e {
        Error::NonFinite { name: n, index: i } => {
            assert_eq!((n, i), (name, index));
            let msg = e.to_string();
            assert!(msg.contains(&format!("{name}[{index}]")), "{msg}");
            assert!(msg.contains("finite"), "{msg}");
        }
        other => panic!("expected NonFinite, got {other:?}"),
    }
}

/// NaN, +∞ and −∞ in each coordinate of each point, for 2-D, 3-D and `f32` points.
#[test]
fn non_finite_control_points() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..7 {
            for coord in 0..3 {
                let mut p3: [DVec3; 7] = core::array::from_fn(|i| DVec3::splat(i as f64));
                p3[k][coord] = bad;
                assert_nonfinite(AlphaCurve::new(p3, 0.5).map(drop), "points", k);
                assert_nonfinite(BetaCurve::new(p3, 0.5).map(drop), "points", k);
                assert_nonfinite(Curve::new(Family::WangBall, &p3).map(drop), "points", k);
                assert_nonfinite(AlphaCurve::from_bezier(p3, 0.5).map(drop), "bezier", k);
                assert_nonfinite(BetaCurve::from_bezier(p3, 0.5).map(drop), "bezier", k);
                assert_nonfinite(
                    Curve::from_bezier(Family::Alpha(0.2), &p3).map(drop),
                    "bezier",
                    k,
                );
                let mut out = [DVec3::ZERO; 7];
                assert_nonfinite(
                    convert::from_bezier(Family::Beta(0.1), &p3, &mut out),
                    "bezier",
                    k,
                );
                if coord < 2 {
                    let mut p2 = poly7();
                    p2[k][coord] = bad;
                    assert_nonfinite(AlphaCurve::new(p2, 0.0).map(drop), "points", k);
                    let mut pf = poly7().map(|v| Vec2::new(v.x as f32, v.y as f32));
                    pf[k][coord] = bad as f32;
                    assert_nonfinite(BetaCurve::new(pf, 1.0).map(drop), "points", k);
                }
            }
        }
    }
}

/// A transform that produces non-finite points is refused.
#[test]
fn transform_to_non_finite() {
    let c = AlphaCurve::new(poly7(), 0.5).expect("valid");
    // P0 = (0, 0) times ∞ is NaN: the first bad point is index 0.
    assert_nonfinite(
        c.transform(|p| p * f64::INFINITY).map(drop),
        "transformed points",
        0,
    );
    let g = Curve::new(Family::Beta(0.5), &poly7()).expect("valid");
    assert_nonfinite(
        g.transform(|p| if p.x == 3.0 { DVec2::NAN } else { p })
            .map(drop),
        "transformed points",
        3,
    );
}

#[test]
fn split_with_non_finite_t() {
    let a = AlphaCurve::new(poly7(), 0.5).expect("valid");
    let b = BetaCurve::new(poly7(), -1.0).expect("valid");
    let g = Curve::new(Family::WangBall, &poly7()).expect("valid");
    for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for r in [
            a.split(t).map(drop),
            b.split(t).map(drop),
            g.split(t).map(drop),
        ] {
            let e = r.expect_err("non-finite t");
            match e {
                Error::Range {
                    name,
                    value,
                    allowed,
                } => {
                    assert_eq!(name, "t");
                    assert!(value.to_bits() == t.to_bits() || (value.is_nan() && t.is_nan()));
                    let msg = e.to_string();
                    assert!(
                        msg.contains("t = ") && msg.contains(&format!("{t}")),
                        "{msg}"
                    );
                    assert!(msg.contains(allowed), "{msg}");
                }
                other => panic!("expected Range, got {other:?}"),
            }
        }
    }
}

#[test]
fn error_is_a_std_error() {
    let e: Box<dyn std::error::Error> = Box::new(AlphaBasis::new(2.0).expect_err("outside"));
    assert!(e.to_string().contains("alpha = 2"));
}

// ---------------------------------------------------------------------------------------------
// Not errors
// ---------------------------------------------------------------------------------------------

#[test]
fn eval_at_nan_gives_nan() {
    let a = AlphaCurve::new(poly7(), 0.5).expect("valid");
    let b = BetaCurve::new(poly7(), 0.5).expect("valid");
    let g = Curve::new(Family::Alpha(0.25), &poly7()).expect("valid");
    for p in [
        a.eval(f64::NAN),
        a.deriv(f64::NAN),
        a.eval_basis_sum(f64::NAN),
        b.eval(f64::NAN),
        b.deriv(f64::NAN),
        g.eval(f64::NAN),
        g.eval_basis_sum(f64::NAN),
        g.deriv(f64::NAN),
    ] {
        assert!(p.x.is_nan() && p.y.is_nan(), "{p:?}");
    }
    let v: [f64; 7] = AlphaBasis::new(0.5).expect("valid").eval(f64::NAN);
    assert!(v.iter().all(|x| x.is_nan()), "{v:?}");
    let mut out = [0.0; 7];
    basis::beta(6, 0.5, f64::NAN, &mut out).expect("NaN t is not an error");
    assert!(out.iter().all(|x| x.is_nan()), "{out:?}");
}

/// Outside `[0, 1]` `eval` is the polynomial: compared with the exact `Σ P_i b_i(t)` within
/// `64 ε · Σ_j |V_j| |B_j(t)|` (the magnitude of the Bernstein terms, which grows outside
/// `[0, 1]`).
#[test]
fn eval_outside_unit_interval_extrapolates() {
    let p = poly7();
    let pq: Vec<QPoint> = p.iter().map(|&x| dvec2_q(x)).collect();
    let bern = bernstein_terms(6);
    for (fam, is_alpha, param) in [
        (Family::Alpha(0.3), true, 0.3),
        (Family::Alpha(-0.5), true, -0.5),
        (Family::Beta(0.7), false, 0.7),
        (Family::Beta(-1.5), false, -1.5),
    ] {
        let f = if is_alpha {
            Fam::Alpha(f64_to_q(param))
        } else {
            Fam::Beta(f64_to_q(param))
        };
        let polys = f.polys(6);
        let v_exact = points_times_matrix(&pq, &matrix(&f, 6));
        let g = Curve::new(fam, &p).expect("valid");
        for t in [-3.0, -1.0, -0.5, -0.01, 1.01, 1.5, 2.0, 4.0] {
            let tq = f64_to_q(t);
            let exact = combine(&pq, &eval_all(&polys, &tq));
            let got = if is_alpha {
                AlphaCurve::new(p, param).expect("valid").eval(t)
            } else {
                BetaCurve::new(p, param).expect("valid").eval(t)
            };
            for c in 0..2 {
                let scale: f64 = v_exact
                    .iter()
                    .zip(&bern)
                    .map(|(v, b)| q_to_f64(&v[c]).abs() * b.value_scale(t))
                    .sum();
                for (what, x) in [("sextic", got[c]), ("Curve", g.eval(t)[c])] {
                    assert_within(
                        x,
                        &exact[c],
                        &f64_to_q(64.0 * f64::EPSILON * scale),
                        &format!("{what} {fam:?} t={t} coord {c}"),
                    );
                }
            }
        }
    }
}

/// Huge `t` never panics (results may overflow to ±∞/NaN); `split` reports the overflow as an
/// error instead of returning non-finite curves.
#[test]
fn huge_t_does_not_panic() {
    let a = AlphaCurve::new(poly7(), 0.5).expect("valid");
    let b = BetaCurve::new(poly7(), 0.5).expect("valid");
    let g = Curve::new(Family::Beta(-0.5), &poly7()).expect("valid");
    for t in [1e300, -1e300, f64::MAX, -f64::MAX, 1e-300] {
        let _ = (
            a.eval(t),
            a.deriv(t),
            a.eval_basis_sum(t),
            a.construction(t).point(),
        );
        let _ = (
            b.eval(t),
            b.deriv(t),
            g.eval(t),
            g.deriv(t),
            g.construction(t).point(),
        );
        let _ = AlphaBasis::new(0.5).expect("valid").eval(t);
        let mut out = [0.0; 7];
        basis::alpha(6, 0.5, t, &mut out).expect("any t");
        basis::deriv(Family::WangBall, 6, t, &mut out).expect("any t");
        for r in [
            a.split(t).map(drop),
            b.split(t).map(drop),
            g.split(t).map(drop),
        ] {
            if t.abs() > 1.0 {
                assert!(
                    matches!(r, Err(Error::NonFinite { name: "split", .. })),
                    "t={t}: {r:?}"
                );
            } else {
                assert!(r.is_ok(), "t={t}: {r:?}");
            }
        }
    }
    // The overflow shows as infinities, not as a wrong finite value.
    assert!(!a.eval(1e300).is_finite());
}

/// The public low-level helpers (`Family::eval_unchecked`, `deriv_unchecked`,
/// `bernstein_entry`, `Classic::term`, `Monomial::value`/`derivative`/
/// `bernstein_coefficient`) skip validation for speed, but out-of-contract input (degree
/// above 24, index above the degree, short power tables) must not panic: it yields NaN (values)
/// or the zero function (terms), never an index or overflow panic.
#[test]
fn unchecked_helpers_do_not_panic() {
    use ballcurve::basis::{Classic, Monomial};
    for n in [40usize, 25, 70, 200] {
        let mut out = vec![0.0f64; n + 1];
        for f in [
            Family::Bernstein,
            Family::SaidBall,
            Family::WangBall,
            Family::Alpha(0.5),
            Family::Beta(0.5),
        ] {
            f.eval_unchecked(n, 0.5, &mut out);
            assert!(out.iter().all(|x| x.is_nan()), "{f:?} n={n}: {out:?}");
            f.deriv_unchecked(n, 0.5, &mut out);
            assert!(out.iter().all(|x| x.is_nan()), "{f:?} n={n}");
            assert!(f.bernstein_entry(n, 1, 1).is_nan(), "{f:?} n={n}");
        }
    }
    for f in [Family::SaidBall, Family::WangBall, Family::Beta(0.5)] {
        // index above the degree
        assert!(f.bernstein_entry(6, 7, 2).is_nan());
        assert!(f.bernstein_entry(6, 2, 9).is_nan());
    }
    for c in [Classic::Bernstein, Classic::SaidBall, Classic::WangBall] {
        let zero = Monomial {
            coeff: 0,
            t_pow: 0,
            s_pow: 0,
        };
        assert_eq!(c.term(6, 7), zero, "{c:?}");
        assert_eq!(c.term(200, 100), zero, "{c:?}");
        assert!(c.term(6, 2).coeff > 0);
    }
    let m = Monomial {
        coeff: 3,
        t_pow: 5,
        s_pow: 2,
    };
    let short = [1.0f64, 0.5];
    assert!(m.value(&short, &short).is_nan());
    assert!(m.derivative(&short, &short).is_nan());
    assert!(m.bernstein_coefficient(200, 100).is_nan());
    assert_eq!(m.bernstein_coefficient(7, 5), 3.0 / 21.0);
}
