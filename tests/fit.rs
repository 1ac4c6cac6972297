//! Energies and optimal shape parameters against exact rational references, and fitting
//! within tolerance on the committed data sets (tests/data).

use ballcurve_exact::rational as common;
mod fit_support;

use ballcurve::domain;
use ballcurve::fit::{self, Energy};
use ballcurve::glam::DVec2;
use ballcurve::{AlphaCurve, BetaCurve, Curve, Error, Family};
use common::*;
use fit_support::{family_for, grid_point};
use num_traits::{Signed, Zero};
use proptest::prelude::*;

fn qpoints(p: &[DVec2]) -> Vec<QPoint> {
    p.iter().map(|&x| dvec2_q(x)).collect()
}

fn curve_case() -> impl Strategy<Value = (Family, Vec<DVec2>)> {
    (1usize..=10).prop_flat_map(|n| (family_for(n), prop::collection::vec(grid_point(), n + 1)))
}

/// `|computed − exact| ≤ 1e-13 · n⁴ · (max |P|)² · (n + 1)²`: a few hundred ulps of the size of
/// the terms of the Gram sum (the energy is a sum of `(n+1)²` products of Bézier points times
/// Gram entries times `n²(n−1)²`).
fn energy_tol(n: usize, pts: &[DVec2]) -> Q {
    let m = pts
        .iter()
        .map(|p| p.abs().max_element())
        .fold(1.0, f64::max);
    let nf = n as f64;
    f64_to_q(1e-13 * nf.powi(4) * m * m * (nf + 1.0).powi(2))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// `∫|p″|²` and `∫|p‴|²` from the Gram formula equal the exact integral of the exact
    /// polynomial (expanded in the power basis and integrated monomial by monomial).
    #[test]
    fn energies_are_exact((family, pts) in curve_case()) {
        let n = pts.len() - 1;
        let c = Curve::new(family, &pts).unwrap();
        let basis = fam_of(family).polys(n);
        let coords = curve_coords(&basis, &qpoints(&pts));
        let tol = energy_tol(n, &pts);
        assert_within(fit::bending_energy(&c), &inner_derivative(&coords, &coords, 2), &tol, "bending");
        assert_within(fit::jerk_energy(&c), &inner_derivative(&coords, &coords, 3), &tol, "jerk");
        assert_eq!(Energy::Bending.of(&c), fit::bending_energy(&c));
    }
}

/// The exact quadratic `E(p) = A + 2B p + C p²` of `family` (α or β) for `pts`: `(B, C)` with
/// `B = ⟨K₀⁽ʳ⁾, (K₁ − K₀)⁽ʳ⁾⟩`, `C = ⟨(K₁ − K₀)⁽ʳ⁾, (K₁ − K₀)⁽ʳ⁾⟩`, from exact polynomials.
fn exact_quadratic(family: Family, pts: &[DVec2], r: usize) -> (Q, Q) {
    let n = pts.len() - 1;
    let [(_, k0), (_, k1)] = fam_of(family).parts();
    let qp = qpoints(pts);
    let w = curve_coords(&classic(k0, n), &qp);
    let s = curve_coords(&classic(k1, n), &qp);
    let d: Vec<Poly> = s.iter().zip(&w).map(|(a, b)| a - b).collect();
    (inner_derivative(&w, &d, r), inner_derivative(&d, &d, r))
}

/// What `min_energy_parameter` must return for the exact vertex `v` (module docs of
/// `fit::parameter`): `Some(v)` inside, `Some(1)` above, `None` (an error) at or below the
/// open lower end.
fn expected(interval: domain::Interval, v: &Q) -> Option<Q> {
    let lo = f64_to_q(interval.lo_f64());
    let lo_exact = match interval.lo {
        domain::Bound::Open(r) => Q::new(r.num.into(), (r.den as i64).into()),
        _ => lo,
    };
    if v > &qi(1) {
        Some(qi(1))
    } else if v <= &lo_exact {
        None
    } else {
        Some(v.clone())
    }
}

fn check_optimum(family: Family, pts: &[DVec2], energy: Energy) -> &'static str {
    let n = pts.len() - 1;
    let (b, c) = exact_quadratic(family, pts, energy.order());
    let got = fit::min_energy_parameter(family, pts, energy);
    if c.is_zero() {
        assert!(
            matches!(got, Err(Error::NoOptimum { vertex: None, .. })),
            "{got:?}"
        );
        return "constant";
    }
    let v = -b / &c;
    let interval = if matches!(family, Family::Alpha(_)) {
        domain::alpha(n)
    } else {
        domain::beta(n)
    };
    match expected(interval, &v) {
        Some(e) => {
            let got = got.unwrap_or_else(|e| panic!("{e}"));
            // relative 1e-11 of the vertex (the quadratic's coefficients are sums of
            // Gram-weighted products, each accurate to a few ulps of its terms)
            let tol = (e.abs() + qi(1)) * f64_to_q(1e-11);
            assert_within(got, &e, &tol, "optimal parameter");
            if e == qi(1) {
                "upper end"
            } else {
                "inside"
            }
        }
        None => {
            match got {
                Err(Error::NoOptimum {
                    vertex: Some(x), ..
                }) => {
                    assert_within(x, &v, &((v.abs() + qi(1)) * f64_to_q(1e-11)), "vertex");
                }
                other => panic!("expected NoOptimum at the open end, got {other:?}"),
            }
            "open end"
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Sextic polygons: the optimal α and β are the exact vertices `−B/C` (restricted).
    #[test]
    fn sextic_optimal_parameters_are_exact(pts in prop::collection::vec(grid_point(), 7)) {
        for family in [Family::Alpha(0.0), Family::Beta(0.0)] {
            for energy in [Energy::Bending, Energy::Jerk] {
                check_optimum(family, &pts, energy);
            }
        }
    }

    /// Other degrees as well.
    #[test]
    fn optimal_parameters_are_exact(
        pts in (4usize..=9).prop_flat_map(|n| prop::collection::vec(grid_point(), n + 1)),
        alpha in any::<bool>(),
    ) {
        let family = if alpha { Family::Alpha(0.7) } else { Family::Beta(-0.1) };
        check_optimum(family, &pts, Energy::Bending);
    }

    /// Least squares: `α* = Σ (q − W)·D / Σ |D|²` exactly, for random targets at t = j/8.
    #[test]
    fn best_parameter_is_exact(
        pts in prop::collection::vec(grid_point(), 7),
        targets in prop::collection::vec(grid_point(), 9),
        alpha in any::<bool>(),
    ) {
        let family = if alpha { Family::Alpha(0.3) } else { Family::Beta(0.3) };
        let samples: Vec<(f64, DVec2)> =
            targets.iter().enumerate().map(|(j, &q)| (j as f64 / 8.0, q)).collect();
        let [(_, k0), (_, k1)] = fam_of(family).parts();
        let qp = qpoints(&pts);
        let w = curve_coords(&classic(k0, 6), &qp);
        let s = curve_coords(&classic(k1, 6), &qp);
        let (mut num, mut den) = (Q::zero(), Q::zero());
        for (t, q) in &samples {
            let t = f64_to_q(*t);
            let qq = dvec2_q(*q);
            for k in 0..2 {
                let wk = w[k].eval(&t);
                let dk = s[k].eval(&t) - &wk;
                num += (&qq[k] - wk) * &dk;
                den += &dk * &dk;
            }
        }
        let got = fit::best_parameter(family, &pts, &samples);
        if den.is_zero() {
            let degenerate = matches!(got, Err(Error::NoOptimum { vertex: None, .. }));
            prop_assert!(degenerate, "{:?}", got);
        } else {
            let v = num / den;
            let interval = if alpha { domain::alpha(6) } else { domain::beta(6) };
            match expected(interval, &v) {
                Some(e) => assert_within(got.unwrap(), &e, &((e.abs() + qi(1)) * f64_to_q(1e-11)), "best"),
                None => {
                    let open_end = matches!(got, Err(Error::NoOptimum { vertex: Some(_), .. }));
                    prop_assert!(open_end, "{:?}", got);
                }
            }
        }
    }
}

/// Every branch of the restriction is reached on fixed polygons (decided exactly above):
/// a deterministic sequence of grid polygons reaches the inside, the closed upper end and the
/// open lower end.
#[test]
fn every_end_case_occurs() {
    let mut rng = Rng(7);
    let mut seen = std::collections::BTreeSet::new();
    for i in 0..400 {
        // every other polygon collinear (on the x axis): there the Said-Ball end (α = 1) is
        // often the smoothest
        let mut grid = || (rng.uniform(-8.0, 8.0) * 8.0).round() / 8.0;
        let pts: Vec<DVec2> = (0..7)
            .map(|_| DVec2::new(grid(), if i % 2 == 0 { grid() } else { 0.0 }))
            .collect();
        for family in [Family::Alpha(0.0), Family::Beta(0.0)] {
            seen.insert((family.name(), check_optimum(family, &pts, Energy::Bending)));
        }
    }
    // a collinear polygon found by a search (its vertex is decided exactly by check_optimum)
    let upper: Vec<DVec2> = [-8.0, -7.375, -7.875, 0.0, -1.375, 2.625, 4.5]
        .iter()
        .map(|&x| DVec2::new(x, 0.0))
        .collect();
    seen.insert((
        "alpha",
        check_optimum(Family::Alpha(0.0), &upper, Energy::Bending),
    ));
    for case in [
        ("alpha", "inside"),
        ("beta", "inside"),
        ("alpha", "upper end"),
        ("alpha", "open end"),
    ] {
        assert!(seen.contains(&case), "{case:?} not reached: {seen:?}");
    }
}

#[test]
fn with_min_energy_on_every_curve_type() {
    let p = [
        (0., 0.),
        (1., 2.),
        (2., 0.),
        (3., 2.),
        (4., 0.),
        (5., 2.),
        (6., 0.),
    ]
    .map(|(x, y)| DVec2::new(x, y));
    let a = fit::min_energy_parameter(Family::Alpha(0.9), &p, Energy::Bending).unwrap();
    let b = fit::min_energy_parameter(Family::Beta(0.9), &p, Energy::Bending).unwrap();
    assert_eq!(
        AlphaCurve::new(p, 0.2)
            .unwrap()
            .with_min_energy()
            .unwrap()
            .alpha(),
        a
    );
    assert_eq!(
        BetaCurve::new(p, 0.2)
            .unwrap()
            .with_min_energy()
            .unwrap()
            .beta(),
        b
    );
    let c = Curve::new(Family::Alpha(0.4), &p)
        .unwrap()
        .with_min_energy()
        .unwrap();
    assert_eq!(c.family(), Family::Alpha(a));
    // the parameter value of the family argument is ignored
    assert_eq!(
        fit::min_energy_parameter(Family::Alpha(-0.5), &p, Energy::Bending).unwrap(),
        a
    );
    // the energy really is smallest there among nearby admissible parameters
    let e = |x: f64| fit::bending_energy(&Curve::new(Family::Alpha(x), &p).unwrap());
    assert!(e(a) <= e(a + 1e-4) && e(a) <= e(a - 1e-4));
}

#[test]
fn parameter_errors() {
    let p = [
        DVec2::ZERO,
        DVec2::X,
        DVec2::Y,
        DVec2::ONE,
        DVec2::new(2.0, 0.0),
        DVec2::new(3.0, 1.0),
        DVec2::new(4.0, 0.0),
    ];
    let e = fit::min_energy_parameter(Family::Bernstein, &p, Energy::Bending).unwrap_err();
    assert!(
        matches!(e, Error::Unsupported { name: "family", .. }),
        "{e}"
    );
    assert!(e.to_string().contains("family"), "{e}");
    let e = fit::min_energy_parameter(Family::Alpha(0.0), &p[..4], Energy::Bending).unwrap_err();
    assert!(
        matches!(
            e,
            Error::NoOptimum {
                vertex: None,
                degree: 3,
                ..
            }
        ),
        "{e}"
    );
    assert!(e.to_string().contains("does not depend on alpha"), "{e}");
    let none: [DVec2; 0] = [];
    assert!(matches!(
        fit::min_energy_parameter(Family::Beta(0.0), &none, Energy::Jerk),
        Err(Error::Length { .. })
    ));
    let mut bad = p;
    bad[3].x = f64::NAN;
    assert!(matches!(
        fit::min_energy_parameter(Family::Beta(0.0), &bad, Energy::Bending),
        Err(Error::NonFinite { index: 3, .. })
    ));
    assert!(matches!(
        fit::best_parameter(Family::Beta(0.0), &p, &[]),
        Err(Error::Length {
            name: "samples",
            ..
        })
    ));
    assert!(matches!(
        fit::best_parameter(Family::Beta(0.0), &p, &[(f64::INFINITY, DVec2::ZERO)]),
        Err(Error::NonFinite {
            name: "samples",
            ..
        })
    ));
    assert!(matches!(
        fit::best_parameter(Family::SaidBall, &p, &[(0.5, DVec2::ZERO)]),
        Err(Error::Unsupported { .. })
    ));
    // D(t) = 0 at the ends: samples only there leave the parameter free
    assert!(matches!(
        fit::best_parameter(
            Family::Alpha(0.0),
            &p,
            &[(0.0, DVec2::ONE), (1.0, DVec2::ONE)]
        ),
        Err(Error::NoOptimum { vertex: None, .. })
    ));
}

// ---------------------------------------------------------------------------------------------
// Fitting
// ---------------------------------------------------------------------------------------------

#[cfg(feature = "std")] // fitting needs the `std` feature
mod fitting {
    use super::*;

    /// The committed data sets: `name, points` (x y per line).
    fn data_sets() -> Vec<(String, Vec<DVec2>)> {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
        let mut v: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "txt"))
            .map(|p| {
                let text = std::fs::read_to_string(&p).unwrap();
                let pts = text
                    .lines()
                    .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
                    .map(|l| {
                        let mut it = l.split_whitespace().map(|x| x.parse::<f64>().unwrap());
                        DVec2::new(it.next().unwrap(), it.next().unwrap())
                    })
                    .collect();
                (p.file_stem().unwrap().to_string_lossy().into_owned(), pts)
            })
            .collect();
        v.sort_by(|a, b| a.0.cmp(&b.0));
        assert!(v.len() >= 4, "tests/data has the data sets");
        v
    }

    /// Samples per segment of the distance check.
    const SAMPLES: usize = 256;

    /// An upper bound of the distance from `d` to the spline, computed here independently of the
    /// crate's fitting: the nearest of 64 samples per segment, refined by Newton steps on the
    /// segment, halving a step until it improves (each iterate is a point of the curve, so its distance bounds the true one).
    fn distance_bound(s: &ballcurve::spline::Spline<DVec2>, d: DVec2) -> f64 {
        let mut best = f64::INFINITY;
        for c in s.segments() {
            // convex hull: the curve lies in its Bézier polygon's box; skip a box farther
            // away than the best point found so far
            let v = c.bezier_points();
            let (lo, hi) = v
                .iter()
                .fold((v[0], v[0]), |(a, b), &p| (a.min(p), b.max(p)));
            if (d.clamp(lo, hi) - d).length() >= best {
                continue;
            }
            let h = c.hodograph();
            let (mut t, mut e) = (0.0, f64::INFINITY);
            for i in 0..=SAMPLES {
                let u = i as f64 / SAMPLES as f64;
                let x = (c.eval(u) - d).length();
                if x < e {
                    (t, e) = (u, x);
                }
            }
            for _ in 0..30 {
                let r = c.eval(t) - d;
                let (d1, d2) = (h.eval(t), h.deriv(t));
                let den = d1.dot(d1) + r.dot(d2);
                let mut step = if den > 0.0 { r.dot(d1) / den } else { 0.0 };
                let mut moved = false;
                for _ in 0..30 {
                    let u = (t - step).clamp(0.0, 1.0);
                    let x = (c.eval(u) - d).length();
                    if x < e {
                        (t, e, moved) = (u, x, true);
                        break;
                    }
                    step *= 0.5;
                }
                if !moved {
                    break;
                }
            }
            best = best.min(e);
        }
        best
    }

    fn size(data: &[DVec2]) -> f64 {
        let (lo, hi) = data
            .iter()
            .fold((data[0], data[0]), |(a, b), &p| (a.min(p), b.max(p)));
        (hi - lo).max_element()
    }

    #[test]
    fn fit_spline_is_within_tolerance_on_every_data_set() {
        for (name, data) in data_sets() {
            for rel in [1e-2, 1e-3] {
                let tol = rel * size(&data);
                for (family, n) in [
                    (Family::Alpha(0.5), 6),
                    (Family::Beta(0.5), 6),
                    (Family::Bernstein, 3),
                ] {
                    let s = fit::fit_spline(&data, family, n, tol)
                        .unwrap_or_else(|e| panic!("{name}: {e}"));
                    let worst = data
                        .iter()
                        .map(|&d| distance_bound(&s, d))
                        .fold(0.0, f64::max);
                    assert!(
                        worst <= tol,
                        "{name} {family:?} n={n} tol={tol:e}: worst {worst:e}"
                    );
                    // G¹ at every join, measured with Horner derivatives (not the closed forms)
                    for w in s.segments().windows(2) {
                        let (a, b) = (w[0].deriv(1.0).normalize(), w[1].deriv(0.0).normalize());
                        assert!((a - b).length() <= 1e-9, "{name}: tangents {a} {b}");
                        assert!((w[0].eval(1.0) - w[1].eval(0.0)).length() <= 1e-12 * size(&data));
                    }
                }
            }
        }
    }

    #[test]
    fn fit_curve_certificate_and_parameter_independence() {
        let (_, data) = data_sets()
            .into_iter()
            .find(|(n, _)| n == "spiral")
            .unwrap();
        let part = &data[..40];
        let f = fit::fit_curve(part, Family::Alpha(0.2), 6, 1e-6).unwrap();
        for (t, d) in f.parameters.iter().zip(part) {
            assert!((f.curve.eval(*t) - *d).length() <= f.max_error * (1.0 + 1e-12));
        }
        assert_eq!(f.curve.eval(0.0), part[0]);
        assert!((f.curve.eval(1.0) - part[39]).length() < 1e-12);
        // free control points: the same curve whatever the parameter (module docs)
        let g = fit::fit_curve(part, Family::Alpha(0.9), 6, 1e-6).unwrap();
        for i in 0..=16 {
            let t = i as f64 / 16.0;
            assert!((f.curve.eval(t) - g.curve.eval(t)).length() < 1e-9);
        }
    }

    #[test]
    fn fitting_errors() {
        let d = [DVec2::ZERO, DVec2::X, DVec2::ONE];
        let f = Family::Alpha(0.5);
        assert!(matches!(
            fit::fit_spline(&d[..1], f, 6, 0.1),
            Err(Error::Length {
                expected: 2,
                actual: 1,
                ..
            })
        ));
        assert!(matches!(
            fit::fit_curve(&[DVec2::ZERO, DVec2::X, DVec2::X], f, 6, 0.1),
            Err(Error::Repeated { index: 2, .. })
        ));
        assert!(matches!(
            fit::fit_spline(&[DVec2::ZERO, DVec2::NAN], f, 6, 0.1),
            Err(Error::NonFinite { index: 1, .. })
        ));
        for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = fit::fit_spline(&d, f, 6, tol).unwrap_err();
            assert!(matches!(e, Error::Range { name: "tol", .. }), "{e}");
        }
        assert!(matches!(
            fit::fit_spline(&d, f, 2, 0.1),
            Err(Error::Degree { min: 3, .. })
        ));
        assert!(matches!(
            fit::fit_curve(&d, Family::Alpha(2.0), 6, 0.1),
            Err(Error::Parameter { .. })
        ));
        assert!(matches!(
            fit::fit_curve(&d, f, 25, 0.1),
            Err(Error::Degree { .. })
        ));
        // huge coordinates: an error or a finite fit, no panic
        let big = [DVec2::ZERO, DVec2::splat(1e300), DVec2::new(-1e300, 1e300)];
        if let Ok(s) = fit::fit_spline(&big, f, 6, 1.0) {
            assert!(s
                .segments()
                .iter()
                .all(|c| c.points().iter().all(|p| p.is_finite())));
        }
    }
}
