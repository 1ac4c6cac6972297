//! Splines: closed-form end derivatives against exact polynomials, continuity at every join
//! (measured with Horner derivatives, not the closed forms), least-energy interpolation
//! against an exact rational cubic spline, local tension, split, errors.
#![cfg(feature = "std")] // splines need the `std` feature

use ballcurve_exact::rational as common;
mod fit_support;

use ballcurve::glam::DVec2;
use ballcurve::spline::{self, Continuity, Ends, Spline};
use ballcurve::{Curve, Error, Family};
use common::*;
use fit_support::{family_for, grid_point};
use num_traits::Zero;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// The closed forms of SPEC §9 equal the exact derivatives of the exact polynomial.
    #[test]
    fn end_derivatives_are_exact(
        (family, pts) in (1usize..=12).prop_flat_map(|n| (family_for(n), prop::collection::vec(grid_point(), n + 1)))
    ) {
        let n = pts.len() - 1;
        let c = Curve::new(family, &pts).unwrap();
        let coords = curve_coords(&fam_of(family).polys(n), &pts.iter().map(|&p| dvec2_q(p)).collect::<Vec<_>>());
        let m = pts.iter().map(|p| p.abs().max_element()).fold(1.0, f64::max);
        let tol = f64_to_q(1e-13 * m * (n * n * n) as f64);
        for (at_end, (d1, d2)) in [(false, spline::derivatives_at_start(&c)), (true, spline::derivatives_at_end(&c))] {
            let t = if at_end { qi(1) } else { Q::zero() };
            for k in 0..2 {
                let e1 = coords[k].deriv().eval(&t);
                let e2 = coords[k].deriv().deriv().eval(&t);
                assert_within(d1[k], &e1, &tol, "p'");
                assert_within(d2[k], &e2, &tol, "p''");
            }
        }
    }
}

/// `|a − b| ≤ 1e-12 · max(|a|, |b|, floor)` coordinate-free.
fn rel(a: DVec2, b: DVec2, floor: f64) -> f64 {
    (a - b).length() / a.length().max(b.length()).max(floor)
}

/// Second derivative of a segment by its Bézier polygon (Horner on the second hodograph).
fn second(c: &Curve<DVec2>, t: f64) -> DVec2 {
    c.hodograph().hodograph().eval(t)
}

/// The largest relative jump of s, s′, s″ at the joins (Horner derivatives of the segments).
fn jumps(s: &Spline<DVec2>, floor: f64) -> [f64; 3] {
    let k = s.len();
    let mut worst = [0.0f64; 3];
    let h: Vec<f64> = s.knots().windows(2).map(|w| w[1] - w[0]).collect();
    for j in 0..s.joins() {
        let (a, b) = (&s.segments()[j], &s.segments()[(j + 1) % k]);
        let (ha, hb) = (h[j], h[(j + 1) % k]);
        worst[0] = worst[0].max(rel(a.eval(1.0), b.eval(0.0), floor));
        worst[1] = worst[1].max(rel(a.deriv(1.0) / ha, b.deriv(0.0) / hb, floor));
        worst[2] = worst[2].max(rel(
            second(a, 1.0) / (ha * ha),
            second(b, 0.0) / (hb * hb),
            floor,
        ));
    }
    worst
}

/// Data: `k + 1` points along a wavy path, consecutive points distinct.
fn data_case() -> impl Strategy<Value = Vec<DVec2>> {
    prop::collection::vec((-40i32..=40, -40i32..=40), 2..=10).prop_map(|v| {
        v.iter()
            .enumerate()
            .map(|(i, &(x, y))| DVec2::new(i as f64 * 2.0 + x as f64 / 40.0, y as f64 / 8.0))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// C² interpolation through every point, continuous s′, s″ at every join (≤ 1e-12
    /// relative), every family and degree, all end conditions.
    #[test]
    fn c2_interpolation(
        data in data_case(),
        (n, family) in (3usize..=10).prop_flat_map(|n| (Just(n), family_for(n))),
        ends in 0..3u8,
    ) {
        let ends = match ends { 0 => Ends::Natural, 1 => Ends::Clamped(DVec2::new(1.0, 0.5), DVec2::new(0.0, -1.0)), _ => Ends::Periodic };
        let s = Spline::interpolate(family, n, &data, Continuity::C2, ends).unwrap();
        for (j, d) in data.iter().enumerate() {
            prop_assert!((s.eval(j as f64) - *d).length() <= 1e-12 * 20.0, "point {j}");
        }
        let w = jumps(&s, 1.0);
        prop_assert!(w.iter().all(|&x| x <= 1e-12), "jumps {w:?}");
        if let Ends::Clamped(a, b) = ends {
            prop_assert!(rel(s.deriv(0.0), a, 1.0) <= 1e-12);
            prop_assert!(rel(s.deriv(s.len() as f64), b, 1.0) <= 1e-12);
        }
        prop_assert!(s.check(Continuity::C2).is_ok());
        prop_assert!(s.check(Continuity::G2).is_ok() || s.segments().iter().any(|c| c.deriv(0.0).length() < 1e-9));
    }

    /// C¹ interpolation: through every point, continuous s′.
    #[test]
    fn c1_interpolation(data in data_case(), n in 3usize..=9, periodic in any::<bool>()) {
        let ends = if periodic { Ends::Periodic } else { Ends::Natural };
        let s = Spline::interpolate(Family::Beta(0.25), n, &data, Continuity::C1, ends).unwrap();
        for (j, d) in data.iter().enumerate() {
            prop_assert!((s.eval(j as f64) - *d).length() <= 1e-12 * 20.0);
        }
        let w = jumps(&s, 1.0);
        prop_assert!(w[0] <= 1e-12 && w[1] <= 1e-12, "jumps {w:?}");
    }
}

/// The exact natural (or clamped) cubic spline through `d` on knots 0..k at `u = j + t`:
/// second derivatives from the tridiagonal system, solved in rationals.
fn exact_cubic_spline(
    d: &[DVec2],
    clamped: Option<(DVec2, DVec2)>,
    coord: usize,
    j: usize,
    t: &Q,
) -> Q {
    let k = d.len() - 1;
    let y: Vec<Q> = d.iter().map(|p| f64_to_q(p[coord])).collect();
    // rows: a_i M_{i−1} + b_i M_i + c_i M_{i+1} = r_i, i = 0..=k
    let (mut a, mut b, mut c, mut r) = (
        vec![Q::zero(); k + 1],
        vec![Q::zero(); k + 1],
        vec![Q::zero(); k + 1],
        vec![Q::zero(); k + 1],
    );
    for i in 1..k {
        a[i] = qi(1);
        b[i] = qi(4);
        c[i] = qi(1);
        r[i] = qi(6) * (&y[i + 1] - qi(2) * &y[i] + &y[i - 1]);
    }
    match clamped {
        None => {
            b[0] = qi(1);
            b[k] = qi(1);
        }
        Some((s, e)) => {
            b[0] = qi(2);
            c[0] = qi(1);
            r[0] = qi(6) * (&y[1] - &y[0] - f64_to_q(s[coord]));
            a[k] = qi(1);
            b[k] = qi(2);
            r[k] = qi(6) * (f64_to_q(e[coord]) - (&y[k] - &y[k - 1]));
        }
    }
    for i in 1..=k {
        let f = &a[i] / &b[i - 1];
        b[i] = &b[i] - &f * &c[i - 1];
        r[i] = &r[i] - &f * &r[i - 1];
    }
    let mut m = vec![Q::zero(); k + 1];
    m[k] = &r[k] / &b[k];
    for i in (0..k).rev() {
        m[i] = (&r[i] - &c[i] * &m[i + 1]) / &b[i];
    }
    let s = qi(1) - t;
    let six = qi(6);
    &m[j] * &s * &s * &s / &six
        + &m[j + 1] * t * t * t / &six
        + (&y[j] - &m[j] / &six) * &s
        + (&y[j + 1] - &m[j + 1] / &six) * t
}

/// Least bending energy with free inner points is the cubic spline (Holladay), at every
/// degree: the degree-6 α spline equals the exact rational natural/clamped cubic spline.
#[test]
fn least_energy_spline_is_the_exact_cubic_spline() {
    let data: Vec<DVec2> = [
        (0., 0.),
        (1., 2.),
        (2.5, 1.),
        (3., -1.),
        (5., 0.),
        (6., 2.),
        (6.5, 3.),
    ]
    .iter()
    .map(|&(x, y)| DVec2::new(x, y))
    .collect();
    for (ends, clamped) in [
        (Ends::Natural, None),
        (
            Ends::Clamped(DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0)),
            Some((DVec2::new(1.0, 0.0), DVec2::new(0.0, 1.0))),
        ),
    ] {
        for (family, n) in [
            (Family::Alpha(0.5), 6),
            (Family::Beta(-0.5), 7),
            (Family::Bernstein, 3),
            (Family::WangBall, 4),
        ] {
            let s = Spline::interpolate(family, n, &data, Continuity::C2, ends).unwrap();
            for j in 0..data.len() - 1 {
                for i in 0..=8 {
                    let t = q(i, 8);
                    let u = j as f64 + i as f64 / 8.0;
                    let p = if i == 8 {
                        s.segments()[j].eval(1.0)
                    } else {
                        s.eval(u)
                    };
                    for k in 0..2 {
                        let e = exact_cubic_spline(&data, clamped, k, j, &t);
                        assert_within(p[k], &e, &f64_to_q(1e-12 * 8.0), "cubic spline");
                    }
                }
            }
        }
    }
}

/// The held-out call: α = 0.5, sextic, C², natural ends.
#[test]
fn sextic_c2_natural() {
    let data: Vec<DVec2> = (0..9)
        .map(|i| DVec2::new(i as f64, ((i * i) % 5) as f64 - 2.0))
        .collect();
    let s =
        Spline::interpolate(Family::Alpha(0.5), 6, &data, Continuity::C2, Ends::Natural).unwrap();
    assert_eq!(s.len(), 8);
    assert_eq!(s.knots(), &[0., 1., 2., 3., 4., 5., 6., 7., 8.]);
    assert!(s
        .segments()
        .iter()
        .all(|c| c.family() == Family::Alpha(0.5) && c.degree() == 6));
    for (j, d) in data.iter().enumerate() {
        assert!((s.eval(j as f64) - *d).length() < 1e-12);
    }
    for j in 1..8 {
        let u = j as f64;
        let (l, r) = (&s.segments()[j - 1], &s.segments()[j]);
        assert!(rel(l.deriv(1.0), s.deriv(u), 1.0) < 1e-12);
        assert!(rel(r.deriv(0.0), s.deriv(u), 1.0) < 1e-12);
        assert!(rel(second(l, 1.0), second(r, 0.0), 1.0) < 1e-12);
        // one-sided difference quotients agree with deriv from both sides
        let hq = 1e-6;
        let fd = (s.eval(u + hq) - s.eval(u - hq)) / (2.0 * hq);
        assert!((fd - s.deriv(u)).length() < 1e-6);
    }
    // natural ends: s″ = 0 at both ends
    assert!(s.second_deriv(0.0).length() < 1e-11 && s.second_deriv(8.0).length() < 1e-11);
}

/// Local tension: a new parameter for one segment keeps C² (measured with Horner) and moves
/// only that segment.
#[test]
fn set_parameter_keeps_continuity() {
    let data: Vec<DVec2> = (0..6)
        .map(|i| DVec2::new(i as f64, if i % 2 == 0 { 0.0 } else { 1.5 }))
        .collect();
    for (family, values) in [
        (Family::Alpha(0.5), [0.95, -0.25, 0.0]),
        (Family::Beta(0.5), [1.0, -0.7, 0.2]),
    ] {
        for cont in [Continuity::C2, Continuity::C1] {
            for n in [5, 6, 9] {
                let mut s = Spline::interpolate(family, n, &data, cont, Ends::Natural).unwrap();
                let before = s.clone();
                for (i, &v) in values.iter().enumerate() {
                    s.set_parameter(i + 1, v).unwrap();
                    assert_eq!(s.segments()[i + 1].family().parameter(), Some(v));
                }
                let w = jumps(&s, 1.0);
                assert!(w[0] <= 1e-12 && w[1] <= 1e-12, "{w:?}");
                if cont == Continuity::C2 {
                    assert!(w[2] <= 1e-12, "{family:?} n={n}: {w:?}");
                }
                assert!(s.check(cont).is_ok());
                assert_eq!(s.segments()[0], before.segments()[0]);
                let moved = (s.eval(1.3) - before.eval(1.3)).length();
                let beta = matches!(family, Family::Beta(_));
                if cont == Continuity::C2 && (n == 5 || (n == 6 && beta)) {
                    // the end data fix the curve: at n = 5 every inner point, at n = 6 for β
                    // all but the t³s³ coefficient, which is b₃·20 t³s³ for every β
                    assert!(moved < 1e-12, "{moved}");
                } else if n >= 6 {
                    assert!(
                        moved > 1e-6,
                        "the shape changed: {family:?} {cont:?} n={n} {moved}"
                    );
                }
            }
        }
    }
    let mut s =
        Spline::interpolate(Family::Alpha(0.5), 4, &data, Continuity::C2, Ends::Natural).unwrap();
    assert!(matches!(
        s.set_parameter(0, 0.2),
        Err(Error::Degree { min: 5, .. })
    ));
    assert!(matches!(
        s.set_parameter(9, 0.2),
        Err(Error::Range { name: "index", .. })
    ));
    assert!(matches!(
        s.set_parameter(0, 2.0),
        Err(Error::Parameter { .. })
    ));
    let mut b =
        Spline::interpolate(Family::Bernstein, 6, &data, Continuity::C2, Ends::Natural).unwrap();
    assert!(matches!(
        b.set_parameter(0, 0.2),
        Err(Error::Unsupported { .. })
    ));
}

#[test]
fn new_checks_every_join() {
    let data: Vec<DVec2> = (0..5)
        .map(|i| DVec2::new(i as f64, (i % 2) as f64))
        .collect();
    let s =
        Spline::interpolate(Family::Alpha(0.3), 6, &data, Continuity::C2, Ends::Natural).unwrap();
    let segs = s.segments().to_vec();
    assert!(Spline::new(segs.clone(), Continuity::C2).is_ok());
    // perturb one inner point next to join 2 (between segments 2 and 3)
    let mut p = segs[3].points().to_vec();
    p[1] += DVec2::new(0.0, 1e-6);
    let mut broken = segs.clone();
    broken[3] = Curve::new(Family::Alpha(0.3), &p).unwrap();
    let e = Spline::new(broken.clone(), Continuity::C1).unwrap_err();
    assert!(
        matches!(
            e,
            Error::Continuity {
                join: 2,
                continuity: "C1",
                ..
            }
        ),
        "{e}"
    );
    assert!(Spline::new(broken.clone(), Continuity::G0).is_ok());
    // the same tangent direction, another length: G¹ but not C¹
    let mut g = segs[3].points().to_vec();
    g[1] = g[0] + (g[1] - g[0]) * 2.0;
    let mut g1 = segs.clone();
    g1[3] = Curve::new(Family::Alpha(0.3), &g).unwrap();
    assert!(Spline::new(g1.clone(), Continuity::G1).is_ok());
    assert!(Spline::new(g1, Continuity::C1).is_err());
    // other degree, other family, knots
    let mut d = segs.clone();
    d[1] = Curve::new(Family::Alpha(0.3), &segs[1].points()[..6]).unwrap();
    assert!(matches!(
        Spline::new(d, Continuity::G0),
        Err(Error::Mismatch {
            index: 1,
            what: "degree",
            ..
        })
    ));
    let mut f = segs.clone();
    f[2] = segs[2].to_family(Family::Beta(0.3)).unwrap();
    assert!(matches!(
        Spline::new(f, Continuity::G0),
        Err(Error::Mismatch {
            index: 2,
            what: "family",
            ..
        })
    ));
    assert!(matches!(
        Spline::<DVec2>::new(vec![], Continuity::G0),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        Spline::with_knots(segs.clone(), vec![0.0, 1.0, 1.0, 2.0, 3.0], Continuity::G0),
        Err(Error::Range { name: "knots", .. })
    ));
    assert!(matches!(
        Spline::with_knots(segs.clone(), vec![0.0, 1.0], Continuity::G0),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        Spline::with_knots(
            segs.clone(),
            vec![0.0, 1.0, f64::NAN, 2.0, 3.0],
            Continuity::G0
        ),
        Err(Error::NonFinite { .. })
    ));
    // non-uniform knots: C¹ scales with the interval lengths
    assert!(Spline::with_knots(segs, vec![0.0, 2.0, 3.0, 4.0, 5.0], Continuity::C1).is_err());
}

#[test]
fn split_keeps_the_curve() {
    let data: Vec<DVec2> = (0..6)
        .map(|i| DVec2::new(i as f64, ((i * 7) % 3) as f64))
        .collect();
    let s =
        Spline::interpolate(Family::Beta(0.4), 6, &data, Continuity::C2, Ends::Natural).unwrap();
    for u in [0.5, 2.0, 3.7] {
        let (l, r) = s.split(u).unwrap();
        assert_eq!(l.knots().last(), Some(&u));
        assert_eq!(r.knots().first(), Some(&u));
        for i in 0..=20 {
            let x = i as f64 / 20.0 * 5.0;
            let part = if x <= u { &l } else { &r };
            assert!((part.eval(x) - s.eval(x)).length() < 1e-12, "u={u} x={x}");
        }
        assert!(l.check(Continuity::C2).is_ok() && r.check(Continuity::C2).is_ok());
    }
    assert!(matches!(s.split(0.0), Err(Error::Range { name: "u", .. })));
    assert!(matches!(s.split(f64::NAN), Err(Error::Range { .. })));
}

#[test]
fn interpolation_errors() {
    let f = Family::Alpha(0.5);
    let d = [DVec2::ZERO, DVec2::X, DVec2::ONE];
    assert!(matches!(
        Spline::interpolate(f, 6, &d[..1], Continuity::C2, Ends::Natural),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        Spline::interpolate(
            f,
            6,
            &[DVec2::ZERO, DVec2::ZERO],
            Continuity::C2,
            Ends::Natural
        ),
        Err(Error::Repeated { index: 1, .. })
    ));
    assert!(matches!(
        Spline::interpolate(
            f,
            6,
            &[DVec2::ZERO, DVec2::INFINITY],
            Continuity::C1,
            Ends::Natural
        ),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        Spline::interpolate(
            f,
            6,
            &d,
            Continuity::C2,
            Ends::Clamped(DVec2::NAN, DVec2::X)
        ),
        Err(Error::NonFinite { name: "ends", .. })
    ));
    assert!(matches!(
        Spline::interpolate(f, 2, &d, Continuity::C1, Ends::Natural),
        Err(Error::Degree { min: 3, .. })
    ));
    assert!(matches!(
        Spline::interpolate(Family::Alpha(-0.9), 6, &d, Continuity::C1, Ends::Natural),
        Err(Error::Parameter { .. })
    ));
    // G⁰: straight segments
    let s = Spline::interpolate(f, 6, &d, Continuity::G0, Ends::Natural).unwrap();
    assert!((s.eval(0.5) - DVec2::new(0.5, 0.0)).length() < 1e-15);
    // periodic: closed, a repeated first point at the end is the same closed curve
    let p = Spline::interpolate(f, 6, &d, Continuity::C2, Ends::Periodic).unwrap();
    let q2 = Spline::interpolate(
        f,
        6,
        &[d[0], d[1], d[2], d[0]],
        Continuity::C2,
        Ends::Periodic,
    )
    .unwrap();
    assert!(p.is_closed() && p.len() == 3 && q2.len() == 3);
    assert!((p.eval(3.0) - d[0]).length() < 1e-12);
    assert!(rel(p.deriv(0.0), p.deriv(3.0), 1.0) < 1e-12);
}

/// The new errors' messages name the argument and what is allowed.
#[test]
fn error_messages() {
    let d = [DVec2::ZERO, DVec2::X, DVec2::X];
    let e =
        Spline::interpolate(Family::Alpha(0.5), 6, &d, Continuity::C2, Ends::Natural).unwrap_err();
    assert_eq!(
        e.to_string(),
        "data[2] equals data[1]; consecutive points must differ"
    );
    let a = Curve::new(
        Family::Alpha(0.5),
        &[DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y],
    )
    .unwrap();
    let b = Curve::new(Family::Alpha(0.5), &[DVec2::ONE, DVec2::X]).unwrap();
    let e = Spline::new(vec![a, b], Continuity::G0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "segments[1] has another degree than segments[0]; all must have the same degree"
    );
    let c = Curve::new(
        Family::Alpha(0.5),
        &[DVec2::ONE, DVec2::X, DVec2::ZERO, DVec2::Y],
    )
    .unwrap();
    let e = Spline::new(vec![a, c], Continuity::G0).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.starts_with("segments 0 and 1 do not join with G0 continuity: relative mismatch "),
        "{msg}"
    );
    assert!(msg.ends_with("> tolerance 0.000000000001"), "{msg}");
    let e = ballcurve::fit::min_energy_parameter(
        Family::WangBall,
        &[DVec2::ZERO; 7],
        ballcurve::fit::Energy::Bending,
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "family = wang-ball is not supported here; allowed: Family::Alpha(_) or Family::Beta(_) (the value is ignored)");
    let e = Error::NoOptimum {
        name: "alpha",
        degree: 6,
        vertex: Some(-0.75),
        interval: ballcurve::domain::alpha(6),
    };
    assert_eq!(
        e.to_string(),
        "the objective is smallest at alpha = -0.75, at or beyond the open end of the admissible \
         interval (-2/3 (≈ -0.666667), 1] for degree 6: no admissible alpha attains the minimum"
    );
}

/// A closed spline checks its closing join too.
#[test]
fn closed_splines_check_the_closing_join() {
    let d = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
    let p = Spline::interpolate(Family::Beta(0.2), 7, &d, Continuity::C2, Ends::Periodic).unwrap();
    let segs = p.segments().to_vec();
    let c = Spline::closed(segs.clone(), Continuity::C2).unwrap();
    assert!(c.is_closed() && c.joins() == 4);
    assert!(jumps(&c, 1.0).iter().all(|&x| x <= 1e-12));
    // the open spline of the same segments has one join fewer; its last segment's tangent
    // at the end still matches the first's at the start
    let o = Spline::new(segs.clone(), Continuity::C2).unwrap();
    assert_eq!(o.joins(), 3);
    let mut last = segs[3].points().to_vec();
    let end = last.len() - 1;
    last[end] += DVec2::new(1e-9, 0.0);
    let mut broken = segs;
    broken[3] = Curve::new(Family::Beta(0.2), &last).unwrap();
    let e = Spline::closed(broken, Continuity::G0).unwrap_err();
    assert!(matches!(e, Error::Continuity { join: 3, .. }), "{e}");
}

// ---------------------------------------------------------------------------------------------
// Geometry by delegation: bounding box and nearest point over all segments.

/// Two parabolic arcs `y = ±4x(1 − x)` shifted: the box and the nearest points are known by
/// hand (the tops (½, 1) and (3/2, −1); from (½, 3) straight down, distance 2).
#[test]
fn bounding_box_and_nearest_of_known_arcs() {
    let p = |x: f64, y: f64| DVec2::new(x, y);
    let a = Curve::bezier(&[p(0.0, 0.0), p(0.5, 2.0), p(1.0, 0.0)]).unwrap();
    let b = Curve::bezier(&[p(1.0, 0.0), p(1.5, -2.0), p(2.0, 0.0)]).unwrap();
    let s = Spline::with_knots(vec![a, b], vec![0.0, 2.0, 3.0], Continuity::G0).unwrap();
    let [lo, hi] = s.bounding_box();
    assert!((lo - p(0.0, -1.0)).abs().max_element() <= 1e-15, "{lo}");
    assert!((hi - p(2.0, 1.0)).abs().max_element() <= 1e-15, "{hi}");
    // Knots 0, 2, 3: the top of the first arc is at u = 1, the bottom of the second at 2.5.
    let (u, d) = s.nearest(p(0.5, 3.0), 1e-12).unwrap();
    assert!(
        (d - 2.0).abs() <= 1e-12 && (u - 1.0).abs() < 1e-6,
        "{u} {d}"
    );
    let (u, d) = s.nearest(p(1.5, -3.0), 1e-12).unwrap();
    assert!(
        (d - 2.0).abs() <= 1e-12 && (u - 2.5).abs() < 1e-6,
        "{u} {d}"
    );
    assert!(matches!(
        s.nearest(p(0.0, 0.0), 0.0),
        Err(Error::Range { name: "tol", .. })
    ));
    assert!(matches!(
        s.nearest(p(f64::NAN, 0.0), 1e-9),
        Err(Error::NonFinite { name: "q", .. })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// On interpolating splines: the box holds every sample and is attained (each side within
    /// rounding of some segment's box side); the nearest distance is `|s(u) − q|`, and no
    /// sample of any segment is closer than it minus the tolerance.
    #[test]
    fn box_and_nearest_cover_every_segment(
        data in data_case(),
        n in 3usize..=8,
        q in grid_point(),
    ) {
        let s = Spline::interpolate(Family::Alpha(0.25), n, &data, Continuity::C2, Ends::Natural)
            .unwrap();
        let [lo, hi] = s.bounding_box();
        let k = s.len();
        let mut closest = f64::INFINITY;
        for j in 0..=400 * k {
            let u = j as f64 / 400.0;
            let x = s.eval(u);
            prop_assert!(x.cmpge(lo - 1e-12).all() && x.cmple(hi + 1e-12).all());
            closest = closest.min((x - q).length());
        }
        let sides = s.segments().iter().map(|c| c.bounding_box());
        let (mut l, mut h) = (DVec2::INFINITY, DVec2::NEG_INFINITY);
        for [a, b] in sides { l = l.min(a); h = h.max(b); }
        prop_assert_eq!((l, h), (lo, hi));
        let (u, d) = s.nearest(q, 1e-10).unwrap();
        prop_assert!((0.0..=k as f64).contains(&u));
        prop_assert!(((s.eval(u) - q).length() - d).abs() <= 1e-9);
        prop_assert!(d <= closest + 1e-10, "{} > {}", d, closest);
    }
}

// ---------------------------------------------------------------------------------------------
// Geometry by delegation: arc length, flattening, cubic export, SVG path data.

/// `∫ |s′(u)| du` by composite 5-point Gauss–Legendre on 4096 intervals per knot interval,
/// through `Spline::deriv` only (independent of the arc-length code): ~1e-14 relative, also
/// for segments that nearly stop (where `|s′|` bends sharply).
fn reference_length(s: &Spline<DVec2>) -> f64 {
    let x = [
        0.0,
        0.538_469_310_105_683,
        -0.538_469_310_105_683,
        0.906_179_845_938_664,
        -0.906_179_845_938_664,
    ];
    let w = [
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
        0.236_926_885_056_189,
    ];
    let knots = s.knots().to_vec();
    let mut total = 0.0;
    for k in 0..s.len() {
        let (a, b) = (knots[k], knots[k + 1]);
        // Fine enough for a segment that nearly stops: with 256 intervals a near-cusp
        // (speed down to about 0.01 of its mean) left the composite rule 4·10⁻⁸ off (the
        // saved regression case), 3·10⁻¹⁴ with 4096.
        let m = 4096;
        let h = (b - a) / m as f64;
        for j in 0..m {
            let c = a + (j as f64 + 0.5) * h;
            for (xi, wi) in x.iter().zip(w) {
                total += wi * h / 2.0 * s.deriv(c + xi * h / 2.0).length();
            }
        }
    }
    total
}

/// The distance from `q` to the polyline `line`.
fn to_polyline(q: DVec2, line: &[DVec2]) -> f64 {
    line.windows(2)
        .map(|w| {
            let d = w[1] - w[0];
            let t = if d.length_squared() > 0.0 {
                ((q - w[0]).dot(d) / d.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (w[0] + d * t - q).length()
        })
        .fold(f64::INFINITY, f64::min)
}

/// A cubic Bézier piece at `t` (de Casteljau).
fn cubic_at(c: &[DVec2; 4], t: f64) -> DVec2 {
    let l = |a: DVec2, b: DVec2| a + (b - a) * t;
    let (a, b, d) = (l(c[0], c[1]), l(c[1], c[2]), l(c[2], c[3]));
    let (e, f) = (l(a, b), l(b, d));
    l(e, f)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Length within tol of an independent quadrature; the polyline and the cubic pieces are
    /// within tol of the spline both ways (their points measured by `nearest`, dense spline
    /// samples measured against them), start and end at the data's ends, give every join
    /// once, and the SVG path is exactly the cubic pieces' numbers.
    #[test]
    fn length_flatten_cubics_and_svg(
        data in data_case(),
        n in 3usize..=8,
        alpha in 0.0f64..=1.0,
    ) {
        let s = Spline::interpolate(Family::Alpha(alpha), n, &data, Continuity::C2, Ends::Natural)
            .unwrap();
        let k = s.len();
        let scale = data.iter().map(|p| p.abs().max_element()).fold(1.0, f64::max);
        let tol = 1e-9 * scale;
        let len = s.arc_length(tol).unwrap();
        let want = reference_length(&s);
        prop_assert!((len - want).abs() <= tol + 1e-13 * want, "{} vs {}", len, want);

        let samples: Vec<DVec2> = (0..=300 * k).map(|j| s.eval(j as f64 / 300.0)).collect();
        let ftol = 1e-3 * scale;
        let mut line = Vec::new();
        s.flatten(ftol, |p| line.push(p)).unwrap();
        prop_assert_eq!(line[0], s.eval(0.0));
        prop_assert!((*line.last().unwrap() - data[data.len() - 1]).length() <= 1e-12 * scale);
        prop_assert!(line.windows(2).all(|w| w[0] != w[1]), "a join given twice");
        for &p in &line {
            let (_, d) = s.nearest(p, 1e-12 * scale).unwrap();
            prop_assert!(d <= 1e-9 * scale, "vertex {} off the spline by {}", p, d);
        }
        for &q in &samples {
            let d = to_polyline(q, &line);
            prop_assert!(d <= ftol * (1.0 + 1e-9), "sample {} is {} from the polyline", q, d);
        }

        let mut pieces = Vec::new();
        s.to_cubics(ftol, |c| pieces.push(c)).unwrap();
        prop_assert!(pieces.windows(2).all(|w| w[0][3] == w[1][0]), "pieces do not chain");
        prop_assert_eq!(pieces[0][0], line[0]);
        prop_assert_eq!(pieces[pieces.len() - 1][3], *line.last().unwrap());
        let dense: Vec<DVec2> = pieces
            .iter()
            .flat_map(|c| (0..=400).map(move |j| cubic_at(c, j as f64 / 400.0)))
            .collect();
        for c in &pieces {
            for j in 0..=16 {
                let (_, d) = s.nearest(cubic_at(c, j as f64 / 16.0), 1e-12 * scale).unwrap();
                prop_assert!(d <= ftol, "a cubic point is {} from the spline", d);
            }
        }
        // Spline samples against the cubics' dense polyline: within tol plus the polyline's
        // own chord error (the pieces are smooth; 400 chords per piece).
        for &q in samples.iter().step_by(7) {
            let d = to_polyline(q, &dense);
            prop_assert!(d <= ftol * 1.01, "sample {} is {} from the cubics", q, d);
        }

        let svg = s.to_svg_path(ftol).unwrap();
        let nums: Vec<f64> = svg
            .split([' ', 'M', 'C'])
            .filter(|t| !t.is_empty())
            .map(|t| t.parse().unwrap())
            .collect();
        let mut want = vec![pieces[0][0].x, pieces[0][0].y];
        for c in &pieces {
            for p in &c[1..] {
                want.extend([p.x, p.y]);
            }
        }
        prop_assert_eq!(nums, want);
        prop_assert_eq!(svg.matches('C').count(), pieces.len());
    }
}

/// Where two segments do not meet bit for bit (a G⁰ join within the continuity check's
/// rounding), the polyline gives both ends and the cubic export bridges them with a straight
/// piece, so its pieces still chain.
#[test]
fn joins_that_differ_by_rounding_are_bridged() {
    let p = |x: f64, y: f64| DVec2::new(x, y);
    let gap = 1e-14;
    let a = Curve::bezier(&[p(0.0, 0.0), p(0.5, 2.0), p(1.0, 0.0)]).unwrap();
    let b = Curve::bezier(&[p(1.0 + gap, 0.0), p(1.5, -2.0), p(2.0, 0.0)]).unwrap();
    let s = Spline::new(vec![a, b], Continuity::G0).unwrap();
    let mut line = Vec::new();
    s.flatten(1e-3, |q| line.push(q)).unwrap();
    assert!(line.contains(&p(1.0, 0.0)) && line.contains(&p(1.0 + gap, 0.0)));
    let mut pieces = Vec::new();
    s.to_cubics(1e-3, |c| pieces.push(c)).unwrap();
    assert!(pieces.windows(2).all(|w| w[0][3] == w[1][0]));
    let bridge = pieces.iter().find(|c| c[0] == p(1.0, 0.0)).unwrap();
    assert_eq!(bridge[3], p(1.0 + gap, 0.0));
    // A straight spline's length is its chord, and a joined one's the sum of its arcs.
    let line2 = Spline::new(
        vec![
            Curve::bezier(&[p(0.0, 0.0), p(3.0, 4.0)]).unwrap(),
            Curve::bezier(&[p(3.0, 4.0), p(3.0, 10.0)]).unwrap(),
        ],
        Continuity::G0,
    )
    .unwrap();
    assert!((line2.arc_length(1e-12).unwrap() - 11.0).abs() <= 1e-12);
    assert_eq!(
        line2.to_svg_path(1e-9).unwrap(),
        "M0 0 C1 1.3333333333333333 2 2.6666666666666665 3 4 C3 6 3 8 3 10"
    );
}

/// Bad tolerances: an `Error::Range` naming `tol`, and no output.
#[test]
fn geometry_exports_refuse_bad_tolerances() {
    let data = [(0., 0.), (1., 1.), (2., 0.)].map(|(x, y)| DVec2::new(x, y));
    let s =
        Spline::interpolate(Family::Beta(0.5), 6, &data, Continuity::C2, Ends::Natural).unwrap();
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let range = |e: Error| matches!(e, Error::Range { name: "tol", .. });
        assert!(range(s.arc_length(tol).unwrap_err()));
        let mut calls = 0;
        assert!(range(s.flatten(tol, |_| calls += 1).unwrap_err()));
        assert!(range(s.to_cubics(tol, |_| calls += 1).unwrap_err()));
        assert!(range(s.to_svg_path(tol).unwrap_err()));
        assert_eq!(calls, 0);
    }
}
