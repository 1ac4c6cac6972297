//! The geometry built on the shared root finder — bounding box and extrema, inflections,
//! nearest point, line / curve / self intersections — against exact rational references
//! (Sturm-sequence root isolation of the exact polynomials of sextic α/β curves with rational
//! points and parameters) and proptest properties over every family and degree.

use ballcurve_exact::cases::make_family;
use ballcurve_exact::rational as common;
mod geometry_support;

use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{Curve, Error, Family};
use common::{f64_to_q, q_to_f64, Fam, Poly, Rng, Q};
use geometry_support::{close, coords, roots01, roots_open, Root};
use num_traits::Signed;
use proptest::prelude::*;

// ------------------------------------------------------------------------------------------
// Exact references: sextic α/β curves with integer points and f64 (dyadic or not) parameters
// ------------------------------------------------------------------------------------------

/// The families of the exact tests: the paper's α and β at several admissible parameters.
fn sextic_families() -> Vec<Family> {
    vec![
        Family::Alpha(0.25),
        Family::Alpha(-1.0 / 3.0),
        Family::Alpha(1.0),
        Family::Alpha(-0.6),
        Family::Beta(-0.5),
        Family::Beta(1.0 / 3.0),
        Family::Beta(0.75),
        Family::Beta(-1.5),
    ]
}

/// A curve with integer points in `[−10, 10]²` and its exact coordinate polynomials.
fn exact_case(f: Family, rng: &mut Rng) -> (Curve<DVec2>, Vec<Poly>) {
    let pts: Vec<DVec2> = (0..7)
        .map(|_| {
            DVec2::new(
                rng.uniform(-10.0, 10.0).round(),
                rng.uniform(-10.0, 10.0).round(),
            )
        })
        .collect();
    let c = Curve::new(f, &pts).unwrap();
    let qpts: Vec<Vec<Q>> = pts.iter().map(|p| common::dvec2_q(*p)).collect();
    (c, coords(&Fam::of(f), &qpts))
}

fn assert_roots(got: &[f64], exact: &[Root], tol: f64, what: &str) {
    assert_eq!(
        got.len(),
        exact.len(),
        "{what}: {got:?} vs exact {:?}",
        exact.iter().map(Root::f64).collect::<Vec<_>>()
    );
    for (g, e) in got.iter().zip(exact) {
        assert!(close(*g, e, tol), "{what}: {g} vs exact {}", e.f64());
    }
}

#[test]
fn exact_extrema_and_bounding_boxes_of_sextics() {
    let mut rng = Rng(7);
    for f in sextic_families() {
        for _ in 0..6 {
            let (c, xy) = exact_case(f, &mut rng);
            let mut ex: Vec<Root> = Vec::new();
            let mut lo_hi = Vec::new();
            for p in &xy {
                let r = roots_open(&p.deriv());
                // The coordinate's exact min and max over {0, 1} ∪ its extrema.
                let mut vals = vec![
                    p.eval(&Q::from_integer(0.into())),
                    p.eval(&Q::from_integer(1.into())),
                ];
                vals.extend(r.iter().map(|r| p.eval(&r.mid())));
                let min = vals.iter().min().unwrap().clone();
                let max = vals.iter().max().unwrap().clone();
                lo_hi.push((min, max));
                ex.extend(r);
            }
            ex.sort_by_key(Root::mid);
            assert_roots(
                &c.extrema(),
                &ex,
                1e-13,
                &format!("extrema {f:?} {:?}", c.points()),
            );
            let [lo, hi] = c.bounding_box();
            for (k, (el, eh)) in lo_hi.iter().enumerate() {
                let (l, h) = (lo.to_array()[k], hi.to_array()[k]);
                let tol = f64_to_q(1e-13);
                assert!(
                    (f64_to_q(l) - el).abs() <= tol,
                    "box {f:?} lo[{k}] {l} vs {}",
                    q_to_f64(el)
                );
                assert!(
                    (f64_to_q(h) - eh).abs() <= tol,
                    "box {f:?} hi[{k}] {h} vs {}",
                    q_to_f64(eh)
                );
            }
        }
    }
}

#[test]
fn exact_inflections_of_sextics() {
    let mut rng = Rng(11);
    let mut total = 0;
    for f in sextic_families() {
        for _ in 0..6 {
            let (c, xy) = exact_case(f, &mut rng);
            let (x1, y1) = (xy[0].deriv(), xy[1].deriv());
            let (x2, y2) = (x1.deriv(), y1.deriv());
            let k = &(&x1 * &y2) - &(&y1 * &x2);
            let exact: Vec<Root> = roots_open(&k).into_iter().filter(|r| r.odd).collect();
            total += exact.len();
            assert_roots(
                &c.inflections(),
                &exact,
                1e-13,
                &format!("inflections {f:?} {:?}", c.points()),
            );
        }
    }
    assert!(
        total > 10,
        "the cases have inflections to compare ({total})"
    );
}

/// A random line through integer points, `a` in `[−r, r]²` and `b − a` in `[−5, 5]²` (`None`
/// when they coincide), and the exact signed distance `(y − a_y)·d_x − (x − a_x)·d_y` of the
/// curve with coordinates `xy` to it (`d = b − a`), a polynomial in `t`.
fn random_line(xy: &[Poly], r: f64, rng: &mut Rng) -> Option<(DVec2, DVec2, Poly)> {
    let a = DVec2::new(rng.uniform(-r, r).round(), rng.uniform(-r, r).round());
    let b = a + DVec2::new(
        rng.uniform(-5.0, 5.0).round(),
        rng.uniform(-5.0, 5.0).round(),
    );
    if a == b {
        return None;
    }
    let (ax, ay, dx, dy) = (
        f64_to_q(a.x),
        f64_to_q(a.y),
        f64_to_q(b.x - a.x),
        f64_to_q(b.y - a.y),
    );
    let dist =
        &(&xy[1] - &Poly::constant(ay)).scale(&dx) - &(&xy[0] - &Poly::constant(ax)).scale(&dy);
    Some((a, b, dist))
}

#[test]
fn exact_line_crossings_of_sextics() {
    let mut rng = Rng(13);
    let mut total = 0;
    for f in sextic_families() {
        for _ in 0..6 {
            let (c, xy) = exact_case(f, &mut rng);
            let Some((a, b, dist)) = random_line(&xy, 4.0, &mut rng) else {
                continue;
            };
            let exact = roots01(&dist);
            total += exact.len();
            let got = c.intersect_line(a, b).unwrap();
            assert_roots(
                &got,
                &exact,
                1e-13,
                &format!("line {f:?} {:?} through {a} {b}", c.points()),
            );
        }
    }
    assert!(total > 20, "the cases have crossings to compare ({total})");
}

/// A Bézier curve of degree `n` with integer points in `[−10, 10]²` and its exact coordinate
/// polynomials.
fn exact_bezier(n: usize, rng: &mut Rng) -> (Curve<DVec2>, Vec<Poly>) {
    let pts: Vec<DVec2> = (0..=n)
        .map(|_| {
            DVec2::new(
                rng.uniform(-10.0, 10.0).round(),
                rng.uniform(-10.0, 10.0).round(),
            )
        })
        .collect();
    let c = Curve::bezier(&pts).unwrap();
    let qpts: Vec<Vec<Q>> = pts.iter().map(|p| common::dvec2_q(*p)).collect();
    (c, coords(&Fam::of(Family::Bernstein), &qpts))
}

/// The degree-3 polynomials of the root finder (a cubic's signed distance to a line and its
/// inflection polynomial `x′y″ − y′x″`, a quartic's hodograph coordinates), solved between
/// their critical points (`roots.rs`, `cubic`): against the exact roots (Sturm isolation of
/// the rational polynomials), including touching lines (double roots, through the general
/// isolation's clusters).
#[test]
fn exact_roots_of_degree_three() {
    let mut rng = Rng(19);
    let (mut crossings, mut inflections, mut extrema, mut touching) = (0, 0, 0, 0);
    for _ in 0..300 {
        let (c, xy) = exact_bezier(3, &mut rng);
        if let Some((a, b, dist)) = random_line(&xy, 6.0, &mut rng) {
            if !dist.is_zero() {
                let exact = roots01(&dist);
                crossings += exact.len();
                touching += exact.iter().filter(|r| !r.odd).count();
                let what = format!("line {:?} through {a} {b}", c.points());
                let got = c.intersect_line(a, b).unwrap();
                // A double root (a touching line) is listed once, within the cluster's width.
                let tol = if exact.iter().all(|r| r.odd) {
                    1e-13
                } else {
                    1e-6
                };
                assert_roots(&got, &exact, tol, &what);
            }
        }
        let (x1, y1) = (xy[0].deriv(), xy[1].deriv());
        let (x2, y2) = (x1.deriv(), y1.deriv());
        let k = &(&x1 * &y2) - &(&y1 * &x2);
        if !k.is_zero() {
            let exact: Vec<Root> = roots_open(&k).into_iter().filter(|r| r.odd).collect();
            inflections += exact.len();
            let what = format!("inflections {:?}", c.points());
            assert_roots(&c.inflections(), &exact, 1e-13, &what);
        }
        let (q, qxy) = exact_bezier(4, &mut rng);
        let mut ex: Vec<Root> = Vec::new();
        // (The Sturm reference needs no root at the ends: such cases are skipped.)
        let (zero, one) = (Q::from_integer(0.into()), Q::from_integer(1.into()));
        let at_ends = qxy.iter().any(|p| {
            let d = p.deriv();
            d.eval(&zero) == zero || d.eval(&one) == zero
        });
        for p in &qxy {
            ex.extend(roots_open(&p.deriv()));
        }
        ex.sort_by_key(Root::mid);
        let what = format!("extrema {:?}", q.points());
        if !at_ends && ex.iter().all(|r| r.odd) {
            extrema += ex.len();
            assert_roots(&q.extrema(), &ex, 1e-13, &what);
        }
    }
    assert!(
        crossings > 200 && inflections > 50 && extrema > 300,
        "the cases have roots to compare ({crossings}, {inflections}, {extrema}, {touching})"
    );
}

/// Cubics in closed form: `y = 4t(1 − t)` (the cubic elevation of a parabola, control
/// ordinates `0, 4/3, 4/3, 0`) crosses `y = ¾` at `t = ¼, ¾` and touches `y = 1` at `t = ½`
/// (a double root, listed once); `y = 192(t − ¼)(t − ½)(t − ¾)`, whose Bernstein
/// coefficients are the integers `−18, 26, −26, 18` (blossoms: `c_j = 192[j = 3] −
/// 96·C(j, 2) + 44j − 18`), crosses `y = 0` at exactly `¼, ½, ¾` (three monotone pieces
/// between its critical points).
#[test]
fn cubic_line_crossings_in_closed_form() {
    let p = Curve::bezier(&[
        v(0.0, 0.0),
        v(1.0, 4.0 / 3.0),
        v(2.0, 4.0 / 3.0),
        v(3.0, 0.0),
    ])
    .unwrap();
    let ts = p.intersect_line(v(0.0, 0.75), v(1.0, 0.75)).unwrap();
    assert_eq!(ts.len(), 2, "{ts:?}");
    assert!(
        (ts[0] - 0.25).abs() < 1e-15 && (ts[1] - 0.75).abs() < 1e-15,
        "{ts:?}"
    );
    let touch = p.intersect_line(v(0.0, 1.0), v(1.0, 1.0)).unwrap();
    assert_eq!(touch.len(), 1, "{touch:?}");
    assert!((touch[0] - 0.5).abs() < 1e-7, "{touch:?}");
    let s = Curve::bezier(&[v(0.0, -18.0), v(1.0, 26.0), v(2.0, -26.0), v(3.0, 18.0)]).unwrap();
    for (a, b) in [(v(0.0, 0.0), v(1.0, 0.0)), (v(5.0, 0.0), v(-2.0, 0.0))] {
        let ts = s.intersect_line(a, b).unwrap();
        assert_eq!(ts.len(), 3, "{ts:?}");
        for (t, want) in ts.iter().zip([0.25, 0.5, 0.75]) {
            assert!((t - want).abs() < 1e-15, "{ts:?}");
        }
    }
}

#[test]
fn exact_crossings_of_sextics_with_a_segment_curve() {
    // intersect() against a degree-1 curve along a line: its t are the exact roots of the
    // signed distance (Sturm isolation), its u the exact projection (p(t) − A)·D / |D|².
    let mut rng = Rng(17);
    let mut total = 0;
    for f in sextic_families() {
        for _ in 0..4 {
            let (c, xy) = exact_case(f, &mut rng);
            let a = DVec2::new(
                rng.uniform(-4.0, 4.0).round(),
                rng.uniform(-4.0, 4.0).round(),
            );
            let d = DVec2::new(
                rng.uniform(1.0, 5.0).round(),
                rng.uniform(-5.0, 5.0).round(),
            );
            let (a0, a1) = (a - 16.0 * d, a + 16.0 * d); // covers the curve's box
            let seg = Curve::bezier(&[a0, a1]).unwrap();
            let (ax, ay, dx, dy) = (f64_to_q(a.x), f64_to_q(a.y), f64_to_q(d.x), f64_to_q(d.y));
            let dist = &(&xy[1] - &Poly::constant(ay)).scale(&dx)
                - &(&xy[0] - &Poly::constant(ax)).scale(&dy);
            let exact: Vec<Root> = roots01(&dist).into_iter().filter(|r| r.odd).collect();
            total += exact.len();
            let tu = c.intersect(&seg, 1e-10).unwrap();
            let ts: Vec<f64> = tu.iter().map(|x| x.0).collect();
            assert_roots(
                &ts,
                &exact,
                1e-12,
                &format!("segment {f:?} {:?}", c.points()),
            );
            let (a0x, a0y) = (f64_to_q(a0.x), f64_to_q(a0.y));
            let (ex, ey) = (f64_to_q(a1.x - a0.x), f64_to_q(a1.y - a0.y));
            let len2 = &ex * &ex + &ey * &ey;
            for (&(_, u), r) in tu.iter().zip(&exact) {
                let t = r.mid();
                let proj = ((xy[0].eval(&t) - &a0x) * &ex + (xy[1].eval(&t) - &a0y) * &ey) / &len2;
                assert!(
                    (f64_to_q(u) - &proj).abs() <= f64_to_q(1e-12),
                    "u {u} vs {}",
                    q_to_f64(&proj)
                );
            }
        }
    }
    assert!(total > 10, "the cases have crossings ({total})");
}

// ------------------------------------------------------------------------------------------
// Properties over every family and degree
// ------------------------------------------------------------------------------------------

prop_compose! {
    /// A planar curve of any family and degree `1..=max_n`, points in `[−100, 100]²`.
    fn curve2(max_n: usize)(n in 1..=max_n, kind in 0u8..5, u in 0.0..=1.0f64,
                            c in prop::collection::vec(prop::array::uniform2(-100.0f64..100.0), 25))
                            -> Curve<DVec2> {
        let pts: Vec<DVec2> = c[..=n].iter().map(|p| DVec2::from_array(*p)).collect();
        Curve::new(make_family(n, kind, u), &pts).unwrap()
    }
}

prop_compose! {
    fn curve3(max_n: usize)(n in 1..=max_n, kind in 0u8..5, u in 0.0..=1.0f64,
                            c in prop::collection::vec(prop::array::uniform3(-100.0f64..100.0), 25))
                            -> Curve<DVec3> {
        let pts: Vec<DVec3> = c[..=n].iter().map(|p| DVec3::from_array(*p)).collect();
        Curve::new(make_family(n, kind, u), &pts).unwrap()
    }
}

fn samples<P: ballcurve::Point<Scalar = f64>>(c: &Curve<P>, m: usize) -> Vec<P> {
    let mut out = vec![P::ORIGIN; m];
    c.sample_uniform(&mut out);
    out
}

/// `max |Δ²V|·n(n−1)`: a bound of `|p″|` (for the sampling slack of the face test).
fn second_derivative_bound<P: ballcurve::Point<Scalar = f64>>(c: &Curve<P>) -> f64 {
    let v = c.bezier_points();
    let n = v.len() - 1;
    if n < 2 {
        return 0.0;
    }
    let m = v
        .windows(3)
        .map(|w| (w[2] - w[1] - (w[1] - w[0])).max_abs())
        .fold(0.0, f64::max);
    (n * (n - 1)) as f64 * m
}

fn check_box<P: ballcurve::Point<Scalar = f64>>(c: &Curve<P>, lo: P, hi: P) {
    let m = 10_001;
    let s = samples(c, m);
    let h = 1.0 / (m - 1) as f64;
    let slack = 1e-12
        * c.bezier_points()
            .iter()
            .map(|p| p.max_abs())
            .fold(1.0, f64::max);
    // Between samples a coordinate exceeds the sampled extreme by at most |x″|·h²/8.
    let face = second_derivative_bound(c) * h * h / 8.0 + slack;
    for k in 0..P::DIM {
        let (l, u) = (lo.coord(k), hi.coord(k));
        let smin = s.iter().map(|p| p.coord(k)).fold(f64::INFINITY, f64::min);
        let smax = s
            .iter()
            .map(|p| p.coord(k))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(
            smin >= l - slack && smax <= u + slack,
            "coord {k}: samples [{smin}, {smax}] outside [{l}, {u}]"
        );
        assert!(
            smin - l <= face && u - smax <= face,
            "coord {k}: face not touched: [{l}, {u}] vs samples [{smin}, {smax}] (slack {face})"
        );
    }
}

fn cross(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn box_contains_every_sample_and_touches_each_face(c in curve2(24)) {
        let [lo, hi] = c.bounding_box();
        check_box(&c, lo, hi);
        let e = c.extrema();
        prop_assert!(e.windows(2).all(|w| w[0] < w[1]) && e.iter().all(|&t| t > 0.0 && t < 1.0));
    }

    #[test]
    fn box_in_3d(c in curve3(12)) {
        let [lo, hi] = c.bounding_box();
        check_box(&c, lo, hi);
    }

    #[test]
    fn nearest_is_global(c in curve2(12), q in prop::array::uniform2(-150.0f64..150.0)) {
        let q = DVec2::from_array(q);
        let tol = 1e-9;
        let (t, d) = c.nearest(q, tol).unwrap();
        prop_assert!((0.0..=1.0).contains(&t));
        let slack = 1e-12 * 200.0;
        prop_assert!(((c.eval(t) - q).length() - d).abs() <= slack, "the point at t is at d");
        for p in samples(&c, 10_000) {
            prop_assert!(d <= (p - q).length() + tol + slack, "sample closer: {} < {d}", (p - q).length());
        }
    }

    #[test]
    fn nearest_in_3d(c in curve3(8), q in prop::array::uniform3(-150.0f64..150.0)) {
        let q = DVec3::from_array(q);
        let (t, d) = c.nearest(q, 1e-9).unwrap();
        prop_assert!(((c.eval(t) - q).length() - d).abs() <= 1e-9);
        for p in samples(&c, 10_000) {
            prop_assert!(d <= (p - q).length() + 1e-9 + 1e-10);
        }
    }

    #[test]
    fn nearest_of_a_point_on_the_curve(c in curve2(12), s in 0.0..=1.0f64) {
        let q = c.eval(s);
        let (_, d) = c.nearest(q, 1e-10).unwrap();
        prop_assert!(d <= 1e-10 + 1e-12);
    }

    #[test]
    fn inflections_are_sign_changes_of_the_sampled_curvature(c in curve2(10)) {
        let inf = c.inflections();
        prop_assert!(inf.windows(2).all(|w| w[0] < w[1]));
        let h = c.hodograph();
        let hh = h.hodograph();
        let k = |t: f64| cross(h.eval(t), if c.degree() >= 2 { hh.eval(t) } else { DVec2::ZERO });
        // Every reported inflection: opposite signs a little to each side (when resolvable).
        for &t in inf.iter() {
            let (a, b) = (k((t - 1e-5).max(0.0)), k((t + 1e-5).min(1.0)));
            let scale = k(t).abs() + 1e-9 * (a.abs() + b.abs());
            if a.abs() > scale && b.abs() > scale {
                prop_assert!(a * b < 0.0, "no sign change at {t}: {a}, {b}");
            }
        }
        // Every clear sign change between samples: an inflection in that interval.
        let m = 2000;
        let vals: Vec<f64> = (0..=m).map(|i| k(i as f64 / m as f64)).collect();
        let big = 1e-6 * vals.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for i in 0..m {
            if vals[i].abs() > big && vals[i + 1].abs() > big && vals[i] * vals[i + 1] < 0.0 {
                let (a, b) = (i as f64 / m as f64, (i + 1) as f64 / m as f64);
                prop_assert!(inf.iter().any(|&t| t >= a - 1e-12 && t <= b + 1e-12), "missed inflection in [{a}, {b}]: {inf:?}");
            }
        }
    }

    #[test]
    fn line_crossings_lie_on_the_line_and_none_is_missed(c in curve2(16),
            a in prop::array::uniform2(-60.0f64..60.0), b in prop::array::uniform2(-60.0f64..60.0)) {
        let (a, b) = (DVec2::from_array(a), DVec2::from_array(b));
        prop_assume!((b - a).length() > 1e-3);
        let ts = c.intersect_line(a, b).unwrap();
        let d = (b - a).normalize();
        let dist = |t: f64| cross(d, c.eval(t) - a);
        prop_assert!(ts.windows(2).all(|w| w[0] < w[1]));
        for &t in ts.iter() {
            prop_assert!(dist(t).abs() <= 1e-9, "t = {t} is {} off the line", dist(t));
        }
        let m = 4000;
        let vals: Vec<f64> = (0..=m).map(|i| dist(i as f64 / m as f64)).collect();
        for i in 0..m {
            if vals[i] * vals[i + 1] < 0.0 {
                let (lo, hi) = (i as f64 / m as f64, (i + 1) as f64 / m as f64);
                prop_assert!(ts.iter().any(|&t| t >= lo - 1e-9 && t <= hi + 1e-9), "missed crossing in [{lo}, {hi}]: {ts:?}");
            }
        }
    }

    #[test]
    fn curve_intersections_lie_on_both_and_none_is_missed(c in curve2(8), r in curve2(8)) {
        let tol = 1e-9;
        let tu = c.intersect(&r, tol).unwrap();
        for &(t, u) in tu.iter() {
            prop_assert!((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u));
            prop_assert!((c.eval(t) - r.eval(u)).length() <= tol, "gap {} at ({t}, {u})", (c.eval(t) - r.eval(u)).length());
        }
        // Transversal crossings of the two dense polylines: an intersection nearby.
        let m = 600;
        let (pc, pr) = (samples(&c, m + 1), samples(&r, m + 1));
        for i in 0..m {
            let (a0, a1) = (pc[i], pc[i + 1]);
            for j in 0..m {
                let (b0, b1) = (pr[j], pr[j + 1]);
                let (da, db) = (a1 - a0, b1 - b0);
                let den = cross(da, db);
                if den.abs() < 0.2 * da.length() * db.length() {
                    continue; // near-parallel: tangential, leave to the exact tests
                }
                let s = cross(b0 - a0, db) / den;
                let v = cross(b0 - a0, da) / den;
                if (0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&v) {
                    let (t, u) = ((i as f64 + s) / m as f64, (j as f64 + v) / m as f64);
                    prop_assert!(tu.iter().any(|&(x, y)| (x - t).abs() < 0.02 && (y - u).abs() < 0.02),
                        "polylines cross at ({t}, {u}), not found in {tu:?}");
                }
            }
        }
    }

    #[test]
    fn self_intersections_lie_on_the_curve(c in curve2(8)) {
        let tol = 1e-9;
        for &(t, u) in c.self_intersections(tol).unwrap().iter() {
            prop_assert!(t < u);
            prop_assert!((c.eval(t) - c.eval(u)).length() <= tol);
        }
    }
}

// ------------------------------------------------------------------------------------------
// Closed forms, degenerate input, errors
// ------------------------------------------------------------------------------------------

fn v(x: f64, y: f64) -> DVec2 {
    DVec2::new(x, y)
}

#[test]
fn closed_form_crossings_of_two_parabolas() {
    // p(t) = (t, 4t(1 − t)), r(u) = (u, 1 − 4u(1 − u)): equal where 8t(1 − t) = 1,
    // t = ½ ∓ √2/4, with u = t.
    let p = Curve::bezier(&[v(0.0, 0.0), v(0.5, 2.0), v(1.0, 0.0)]).unwrap();
    let r = Curve::bezier(&[v(0.0, 1.0), v(0.5, -1.0), v(1.0, 1.0)]).unwrap();
    let tu = p.intersect(&r, 1e-12).unwrap();
    let t0 = 0.5 - 2f64.sqrt() / 4.0;
    assert_eq!(tu.len(), 2, "{tu:?}");
    for (&(t, u), e) in tu.iter().zip([t0, 1.0 - t0]) {
        assert!(
            (t - e).abs() < 1e-14 && (u - e).abs() < 1e-14,
            "({t}, {u}) vs {e}"
        );
    }
}

#[test]
fn tangent_line_and_tangent_curves_touch_once() {
    let p = Curve::bezier(&[v(0.0, 0.0), v(0.5, 2.0), v(1.0, 0.0)]).unwrap();
    let ts = p.intersect_line(v(-1.0, 1.0), v(2.0, 1.0)).unwrap();
    assert_eq!(ts.len(), 1, "{ts:?}");
    assert!((ts[0] - 0.5).abs() < 1e-7);
    // y = 1 − (2t − 1)² touches y = 1 + (2u − 1)² at (½, 1) only.
    let r = Curve::bezier(&[v(0.0, 2.0), v(0.5, 0.0), v(1.0, 2.0)]).unwrap();
    let tu = p.intersect(&r, 1e-10).unwrap();
    assert_eq!(tu.len(), 1, "{tu:?}");
    assert!(
        (tu[0].0 - 0.5).abs() < 1e-4 && (tu[0].1 - 0.5).abs() < 1e-4,
        "{tu:?}"
    );
}

#[test]
fn overlapping_curves_report_the_ends_of_the_overlap() {
    let c = Curve::new(
        Family::Alpha(0.5),
        &[
            v(0.0, 0.0),
            v(1.0, 3.0),
            v(2.0, -1.0),
            v(4.0, 2.0),
            v(5.0, 0.0),
        ],
    )
    .unwrap();
    let (left, _) = c.split(0.5).unwrap();
    let tu = c.intersect(&left, 1e-9).unwrap();
    // The overlap is c([0, ½]) = left([0, 1]): its ends are (0, 0) and (½, 1).
    assert!(
        tu.iter().any(|&(t, u)| t.abs() < 1e-6 && u.abs() < 1e-6),
        "{tu:?}"
    );
    assert!(
        tu.iter()
            .any(|&(t, u)| (t - 0.5).abs() < 1e-6 && (u - 1.0).abs() < 1e-6),
        "{tu:?}"
    );
    for &(t, u) in tu.iter() {
        assert!((c.eval(t) - left.eval(u)).length() <= 1e-9);
    }
    let same = c.intersect(&c, 1e-9).unwrap();
    assert!(
        same.iter().any(|&(t, u)| t == 0.0 && u.abs() < 1e-6),
        "{same:?}"
    );
    assert!(
        same.iter()
            .any(|&(t, u)| t == 1.0 && (u - 1.0).abs() < 1e-6),
        "{same:?}"
    );
}

#[test]
fn loops_cusps_and_straight_curves() {
    // The loop of a cubic: one double point, symmetric (t + u = 1).
    let l = Curve::bezier(&[v(0.0, 0.0), v(2.0, 1.0), v(-1.0, 1.0), v(1.0, 0.0)]).unwrap();
    let s = l.self_intersections(1e-12).unwrap();
    assert_eq!(s.len(), 1, "{s:?}");
    assert!((s[0].0 + s[0].1 - 1.0).abs() < 1e-12);
    // A cusp (V1 = V2 mirrored: p′(½) = 0) is not a double point.
    let cusp = Curve::bezier(&[v(0.0, 0.0), v(1.0, 1.0), v(0.0, 1.0), v(1.0, 0.0)]).unwrap();
    assert!(cusp.self_intersections(1e-10).unwrap().is_empty());
    let (t, d) = cusp.nearest(cusp.eval(0.5), 1e-12).unwrap();
    assert!(d <= 1e-12 && (cusp.eval(t) - cusp.eval(0.5)).length() <= 1e-12);
    // Straight curve: no inflections, lies on its line.
    let line = Curve::new(
        Family::Beta(0.5),
        &[v(0.0, 0.0), v(1.0, 1.0), v(3.0, 3.0), v(4.0, 4.0)],
    )
    .unwrap();
    assert!(line.inflections().is_empty());
    assert_eq!(
        &line.intersect_line(v(0.0, 0.0), v(1.0, 1.0)).unwrap()[..],
        &[0.0, 1.0]
    );
    // Zero-length curve.
    let dot = Curve::bezier(&[v(1.0, 2.0); 5]).unwrap();
    assert_eq!(dot.bounding_box(), [v(1.0, 2.0), v(1.0, 2.0)]);
    assert!(dot.extrema().is_empty() && dot.inflections().is_empty());
    let (_, d) = dot.nearest(v(4.0, 6.0), 1e-12).unwrap();
    assert_eq!(d, 5.0);
    assert!(dot.self_intersections(1e-9).unwrap().is_empty());
    let tu = dot.intersect(&l, 1e-9).unwrap();
    assert!(tu.len() <= 1);
    // A curve through the dot's point meets it.
    let through = Curve::bezier(&[v(0.0, 0.0), v(2.0, 4.0)]).unwrap();
    let tu = dot.intersect(&through, 1e-9).unwrap();
    assert_eq!(tu.len(), 1, "{tu:?}");
    assert!((tu[0].1 - 0.5).abs() < 1e-9);
}

/// `nearest` at coarse and fine tolerances (the root of `D′` is refined only as far as the
/// tolerance needs): the parabola `x = 2t − 1, y = x²` as a cubic (the elevation of the
/// quadratic `(−1, 1), (0, −1), (1, 1)`), from `q = (0, b)`: `D = x² + (x² − b)²` on
/// `x ∈ [−1, 1]` has its critical points at `x = 0` (distance `|b|`) and `x² = b − ½` (for
/// `½ < b ≤ 3/2`, distance `√(b − ¼)`), and the ends `x = ±1` (distance `√(1 + (1 − b)²)`):
/// the minimum is the least of these.
#[test]
fn nearest_within_the_tolerance_in_closed_form() {
    let c = Curve::bezier(&[
        v(-1.0, 1.0),
        v(-1.0 / 3.0, -1.0 / 3.0),
        v(1.0 / 3.0, -1.0 / 3.0),
        v(1.0, 1.0),
    ])
    .unwrap();
    for b in [0.3f64, -1.0, 0.6, 0.75, 1.2, 1.5, 2.0, 5.0] {
        let mut exact = b.abs().min((1.0 + (1.0 - b) * (1.0 - b)).sqrt());
        if b > 0.5 && b <= 1.5 {
            exact = exact.min((b - 0.25).sqrt());
        }
        let q = v(0.0, b);
        for tol in [1e-1, 1e-2, 1e-4, 1e-6, 1e-9, 1e-12] {
            let (t, d) = c.nearest(q, tol).unwrap();
            assert!((0.0..=1.0).contains(&t));
            assert!(
                ((c.eval(t) - q).length() - d).abs() <= 1e-14,
                "b = {b}: d at t"
            );
            assert!(
                d >= exact - 1e-14 && d <= exact + tol,
                "b = {b}, tol {tol}: {d} vs {exact}"
            );
        }
    }
}

#[test]
fn errors_name_the_argument() {
    let c = Curve::bezier(&[v(0.0, 0.0), v(0.5, 2.0), v(1.0, 0.0)]).unwrap();
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            c.nearest(v(0.0, 0.0), tol),
            Err(Error::Range { name: "tol", .. })
        ));
        assert!(matches!(
            c.intersect(&c, tol),
            Err(Error::Range { name: "tol", .. })
        ));
        assert!(matches!(
            c.self_intersections(tol),
            Err(Error::Range { name: "tol", .. })
        ));
    }
    assert!(matches!(
        c.nearest(v(f64::NAN, 0.0), 1e-9),
        Err(Error::NonFinite { name: "q", .. })
    ));
    assert!(matches!(
        c.intersect_line(v(f64::INFINITY, 0.0), v(1.0, 1.0)),
        Err(Error::NonFinite { name: "a", .. })
    ));
    assert!(matches!(
        c.intersect_line(v(0.0, 0.0), v(0.0, f64::NAN)),
        Err(Error::NonFinite { name: "b", .. })
    ));
    let e = c.intersect_line(v(1.0, 1.0), v(1.0, 1.0)).unwrap_err();
    assert!(matches!(e, Error::Range { name: "b - a", .. }));
    assert!(e.to_string().contains("distinct"), "{e}");
    // Huge but finite: no overflow of b − a, no panic.
    assert!(c
        .intersect_line(v(-f64::MAX, 0.0), v(f64::MAX, 1.0))
        .is_ok());
}

#[test]
fn f32_curves() {
    use ballcurve::glam::Vec2;
    let c = Curve::bezier(&[
        Vec2::new(0.0, 0.0),
        Vec2::new(0.5, 2.0),
        Vec2::new(1.0, 0.0),
    ])
    .unwrap();
    let [_, hi] = c.bounding_box();
    assert!((hi.y - 1.0).abs() < 1e-7);
    let (_, d) = c.nearest(Vec2::new(0.5, 2.0), 1e-9).unwrap();
    assert!((d - 1.0).abs() < 1e-9);
    assert_eq!(
        c.intersect_line(Vec2::new(0.0, 0.75), Vec2::new(1.0, 0.75))
            .unwrap()
            .len(),
        2
    );
}

/// More crossings than the small list of `intersect` holds (16): the large list takes over
/// and finds them all. The curve is `(t, T₁₈(2t − 1))` (Chebyshev, 18 simple zeros at
/// `rⱼ = (1 + cos((2j + 1)π/36))/2`), its Bézier polygon built as the product
/// `2³⁵ Πⱼ (t − rⱼ)` in Bernstein form; the other curve is the segment `y = 0`.
#[test]
fn many_crossings_fill_the_large_list() {
    let m = 18;
    let r: Vec<f64> = (0..m)
        .map(|j| 0.5 * (1.0 + ((2 * j + 1) as f64 * std::f64::consts::PI / (2 * m) as f64).cos()))
        .collect();
    // (f·(t − r))ₖ = (a + 1 − k)/(a + 1)·fₖ·(−r) + k/(a + 1)·fₖ₋₁·(1 − r), f of degree a
    let mut f = vec![2f64.powi(2 * m as i32 - 1)];
    for &rj in &r {
        let a = f.len() - 1;
        let mut g = vec![0.0; a + 2];
        for (k, gk) in g.iter_mut().enumerate() {
            let lo = if k <= a {
                (a + 1 - k) as f64 / (a + 1) as f64 * f[k] * -rj
            } else {
                0.0
            };
            let hi = if k >= 1 {
                k as f64 / (a + 1) as f64 * f[k - 1] * (1.0 - rj)
            } else {
                0.0
            };
            *gk = lo + hi;
        }
        f = g;
    }
    let pts: Vec<DVec2> = f
        .iter()
        .enumerate()
        .map(|(i, &y)| v(i as f64 / m as f64, y))
        .collect();
    let c = Curve::bezier(&pts).unwrap();
    let seg = Curve::bezier(&[v(-0.5, 0.0), v(1.5, 0.0)]).unwrap();
    let tu = c.intersect(&seg, 1e-10).unwrap();
    let mut want = r.clone();
    want.sort_by(f64::total_cmp);
    assert_eq!(tu.len(), m, "{tu:?}");
    for (&(t, u), &rj) in tu.iter().zip(&want) {
        assert!((t - rj).abs() <= 1e-9, "t {t} against {rj}");
        assert!((seg.eval(u) - c.eval(t)).length() <= 2e-10);
    }
}

/// Two crossings close together on either side of a monotone cut of one curve (found by the
/// proptest above): Newton from one pair of pieces may converge to the neighbouring pair's
/// crossing, which must not end that pair's search. Checked against the crossings of the two
/// halves of `r` split at its extremum, each found on its own.
#[test]
fn a_crossing_next_to_a_neighbours_is_not_lost() {
    let c = Curve::new(
        Family::SaidBall,
        &[
            v(3.9160989739325234, -70.3502186517139),
            v(57.94887711256687, 18.1490364293225),
            v(-45.129050226255764, 86.41355022522626),
            v(-74.44415333992309, 89.88173263501132),
        ],
    )
    .unwrap();
    let r = Curve::new(
        Family::Beta(-0.5095526329449949),
        &[
            v(-13.686220778638916, -71.71400862850946),
            v(20.524036272490232, -46.993642880690686),
            v(-17.065558955457803, 74.89397827738104),
            v(99.76584764458228, 50.63272528160605),
            v(-0.19922475337843545, -85.70782433605204),
            v(-11.4840398505716, -4.548656429204901),
        ],
    )
    .unwrap();
    let tu = c.intersect(&r, 1e-9).unwrap();
    let ue = r.extrema()[0];
    let (rl, rr) = r.split(ue).unwrap();
    let mut want: Vec<(f64, f64)> = Vec::new();
    for &(t, w) in c.intersect(&rl, 1e-9).unwrap().iter() {
        want.push((t, w * ue));
    }
    for &(t, w) in c.intersect(&rr, 1e-9).unwrap().iter() {
        want.push((t, ue + w * (1.0 - ue)));
    }
    assert_eq!(want.len(), 2, "{want:?}");
    assert_eq!(tu.len(), 2, "{tu:?} against {want:?}");
    for (&(t, u), &(t2, u2)) in tu.iter().zip(&want) {
        assert!(
            (t - t2).abs() <= 1e-9 && (u - u2).abs() <= 1e-8,
            "({t}, {u}) against ({t2}, {u2})"
        );
        assert!((c.eval(t) - r.eval(u)).length() <= 1e-9);
    }
}
