//! Property tests (proptest, 256 cases each): random degree `1..=24`, random family and
//! admissible parameter, `t ∈ [0, 1]` and control points in `[−100, 100]`.
//!
//! Parameters are drawn from `[lo + 3%·(1 − lo), 1]` of `domain::alpha(n)` / `domain::beta(n)`
//! (the open lower end kept 3% of the width away, the closed upper end 1 included), from
//! `[−3, 3]` where the parameter has no effect (α for n ≤ 3, β for n ≤ 2), with the special
//! values 0 and 1 drawn often.
//!
//! Tolerances (stated per test) are multiples of `ε = 2⁻⁵²` times the natural scale of the
//! quantity; "size" is the polygon size `max_i ‖P_i‖_∞`. For `f32` points (`Vec2`) the
//! tolerances use `ε₃₂ = 2⁻²³` instead.

use ballcurve_exact::cases::{make_family, param_in};
use ballcurve_exact::rational as common;

use ballcurve::basis::{self, Family};
use ballcurve::construction::{alpha_geometry, beta_geometry};
use ballcurve::domain;
use ballcurve::glam::{DMat2, DVec2, DVec3, Mat2, Vec2};
use ballcurve::{convert, eval, AlphaCurve, BetaCurve, Curve, Point, Scalar};
use common::{f64_to_q, fam_of, q_to_f64, Q};
use num_traits::{One, Signed, Zero};
use proptest::prelude::*;

const EPS: f64 = f64::EPSILON;
const EPS32: f64 = f32::EPSILON as f64;

/// 256 cases per property (proptest's default; the `PROPTEST_CASES` environment variable
/// overrides it, e.g. for a longer local run).
fn config() -> ProptestConfig {
    ProptestConfig::default()
}

fn unit() -> impl Strategy<Value = f64> {
    prop_oneof![4 => 0.0..=1.0f64, 1 => Just(0.0), 1 => Just(1.0)]
}

prop_compose! {
    /// `(n, family)` with an admissible parameter.
    fn degree_family()(n in 1usize..=24, kind in 0u8..5, u in unit()) -> (usize, Family) {
        (n, make_family(n, kind, u))
    }
}

prop_compose! {
    /// `(family, points)`: `n + 1` random 3-D coordinates.
    fn curve_data()((n, f) in degree_family(),
                    c in prop::collection::vec(prop::array::uniform3(-100.0f64..100.0), 25))
                    -> (Family, Vec<[f64; 3]>) {
        (f, c[..=n].to_vec())
    }
}

prop_compose! {
    /// A sextic parameter for the α (`is_alpha`) or β family and seven points.
    fn sextic_data()(is_alpha in any::<bool>(), u in unit(),
                     c in prop::array::uniform7(prop::array::uniform2(-100.0f64..100.0)))
                     -> (bool, f64, [DVec2; 7]) {
        let iv = if is_alpha { domain::alpha(6) } else { domain::beta(6) };
        (is_alpha, param_in(iv, u), c.map(|[x, y]| DVec2::new(x, y)))
    }
}

fn d2(c: &[[f64; 3]]) -> Vec<DVec2> {
    c.iter().map(|p| DVec2::new(p[0], p[1])).collect()
}
fn d3(c: &[[f64; 3]]) -> Vec<DVec3> {
    c.iter().map(|p| DVec3::new(p[0], p[1], p[2])).collect()
}
fn f2(c: &[[f64; 3]]) -> Vec<Vec2> {
    c.iter()
        .map(|p| Vec2::new(p[0] as f32, p[1] as f32))
        .collect()
}

fn size<P: Point>(pts: &[P]) -> f64 {
    pts.iter().map(|p| p.max_abs().to_f64()).fold(0.0, f64::max)
}

/// `max_k |a_k − b_k|`.
fn dist<P: Point>(a: P, b: P) -> f64 {
    (0..P::DIM)
        .map(|k| (a.coord(k).to_f64() - b.coord(k).to_f64()).abs())
        .fold(0.0, f64::max)
}

fn basis_values(f: Family, n: usize, t: f64) -> Vec<f64> {
    let mut out = vec![0.0; n + 1];
    basis::eval(f, n, t, &mut out).expect("admissible");
    out
}
fn basis_derivs(f: Family, n: usize, t: f64) -> Vec<f64> {
    let mut out = vec![0.0; n + 1];
    basis::deriv(f, n, t, &mut out).expect("admissible");
    out
}
fn matrix(f: Family, n: usize) -> Vec<Vec<f64>> {
    let mut m = vec![0.0; (n + 1) * (n + 1)];
    basis::bernstein_matrix(f, n, &mut m).expect("admissible");
    m.chunks(n + 1).map(<[f64]>::to_vec).collect()
}

// ---------------------------------------------------------------------------------------------
// Basis functions
// ---------------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config())]

    /// Every value is `≥ 0` up to its rounding: `f_i(t) ≥ −4(n+2) ε · scale_i` (scale = the
    /// term magnitudes `|w0| |K0_i| + |w1| |K1_i|`); in practice the values are `≥ 0`.
    #[test]
    fn nonnegative((n, f) in degree_family(), t in unit()) {
        let v = basis_values(f, n, t);
        let s = fam_of(f).scaler(n).values(t);
        for i in 0..=n {
            prop_assert!(v[i] >= -4.0 * (n + 2) as f64 * EPS * s[i], "f_{i} = {:e}", v[i]);
        }
    }

    /// `|Σ f_i(t) − 1| ≤ (n + 2) ε (|w0| + |w1|)`, the sum taken exactly: the first-order
    /// worst case of the evaluation. A value `c·tᵃ·sᵇ` carries `a + b` multiplication
    /// roundings and the rounding of `s = fl(1 − t)` raised to the power `b`, in all at most
    /// `2n` units `u = ε/2`; the blend adds three. The issue's `4 ε` holds for the sextic
    /// (tested on a dense grid in `sextic_partition_of_unity_4_eps`) but not for every degree:
    /// proptest found `4.5 ε` for Bernstein `n = 12`, and 20000 samples at `n = 24` reach `5 ε`.
    #[test]
    fn partition_of_unity((n, f) in degree_family(), t in unit()) {
        let v = basis_values(f, n, t);
        let sum = v.iter().fold(Q::zero(), |acc, &x| acc + f64_to_q(x));
        let err = q_to_f64(&(sum - Q::one()).abs());
        let w: f64 = f.blend().iter().map(|(x, _)| x.abs()).sum();
        let bound = (n + 2) as f64 * EPS * w;
        prop_assert!(err <= bound, "|sum - 1| = {:e} = {} eps", err, err / EPS);
    }

    /// `f_i(t) = f_{n−i}(1 − t)` within `4(n+2) ε · scale_i + ε · dscale_i`: the two sides
    /// round the products differently, and `fl(1 − t)` moves the argument by up to `ε/2`
    /// (absolute), which changes `f_i` by up to `|f_i'| ε/2` (`dscale` = derivative magnitude).
    #[test]
    fn symmetry((n, f) in degree_family(), t in unit()) {
        let a = basis_values(f, n, t);
        let b = basis_values(f, n, 1.0 - t);
        let sc = fam_of(f).scaler(n);
        let (s, ds) = (sc.values(t), sc.derivs(t));
        for i in 0..=n {
            let tol = 4.0 * (n + 2) as f64 * EPS * s[i] + EPS * ds[i];
            prop_assert!(approx::abs_diff_eq!(a[i], b[n - i], epsilon = tol), "i={i}: {:e} vs {:e}", a[i], b[n - i]);
        }
    }

    /// Ends: `f_0(0) = 1`, `f_i(0) = 0` (i > 0), `f_n(1) = 1`, `f_i(1) = 0` (i < n); only
    /// `f_0, f_1` can have a nonzero derivative at 0, with `f_0'(0) = n (M_01 − M_00)` (from
    /// `f_0 = Σ_j M_0j B_j`) and `f_1'(0) = −f_0'(0)`, mirrored at 1. Values within `2 ε (|w0|+|w1|)`,
    /// derivatives within `8 n ε (|w0|+|w1|)`.
    #[test]
    fn endpoint_values_and_derivatives((n, f) in degree_family()) {
        let w = f.blend().iter().map(|(x, _)| x.abs()).sum::<f64>();
        let v0 = basis_values(f, n, 0.0);
        let v1 = basis_values(f, n, 1.0);
        prop_assert!(approx::abs_diff_eq!(v0[0], 1.0, epsilon = 2.0 * EPS * w) && approx::abs_diff_eq!(v1[n], 1.0, epsilon = 2.0 * EPS * w));
        for i in 1..=n {
            prop_assert_eq!(v0[i], 0.0);
            prop_assert_eq!(v1[n - i], 0.0);
        }
        let d0 = basis_derivs(f, n, 0.0);
        let d1 = basis_derivs(f, n, 1.0);
        let m = matrix(f, n);
        let tol = 8.0 * n as f64 * EPS * w;
        let slope = n as f64 * (m[0][1] - m[0][0]);
        prop_assert!(approx::abs_diff_eq!(d0[0], slope, epsilon = tol), "f_0'(0) = {} vs {}", d0[0], slope);
        prop_assert!(approx::abs_diff_eq!(d1[n], -slope, epsilon = tol), "f_n'(1) = {} vs {}", d1[n], -slope);
        prop_assert!(approx::abs_diff_eq!(d0[0], -d0[1], epsilon = tol) && approx::abs_diff_eq!(d1[n], -d1[n - 1], epsilon = tol));
        for i in 2..=n {
            prop_assert_eq!(d0[i], 0.0);
            prop_assert_eq!(d1[n - i], 0.0);
        }
        if n == 6 {
            // SPEC §2–3: b0'(0) = −(2α + 2), c0'(0) = −(2β + 4).
            match f {
                Family::Alpha(a) => prop_assert!(approx::abs_diff_eq!(d0[0], -(2.0 * a + 2.0), epsilon = tol)),
                Family::Beta(b) => prop_assert!(approx::abs_diff_eq!(d0[0], -(2.0 * b + 4.0), epsilon = tol)),
                _ => {}
            }
        }
    }

    /// α = 0 → Wang-Ball, α = 1 → Said-Ball, β = 0 → Said-Ball, β = 1 → Bernstein: values,
    /// derivatives and matrices bit for bit.
    #[test]
    fn degeneracies(n in 1usize..=24, t in -0.5f64..1.5) {
        for (f, g) in [
            (Family::Alpha(0.0), Family::WangBall),
            (Family::Alpha(1.0), Family::SaidBall),
            (Family::Beta(0.0), Family::SaidBall),
            (Family::Beta(1.0), Family::Bernstein),
        ] {
            prop_assert_eq!(basis_values(f, n, t), basis_values(g, n, t), "{:?}", f);
            prop_assert_eq!(basis_derivs(f, n, t), basis_derivs(g, n, t), "{:?}", f);
            prop_assert_eq!(matrix(f, n), matrix(g, n), "{:?}", f);
        }
    }

    /// Where the parameter has no effect (α for n ≤ 3, where Wang-Ball = Said-Ball; β for
    /// n ≤ 2, where Said-Ball = Bernstein) every finite parameter is admissible, and the basis,
    /// its derivatives, its matrix and curves must not depend on it, even for huge values:
    /// values within `4(n+2) ε · scale_i` of the classic basis (scale of the classic terms,
    /// independent of the parameter), matrices within `2 ε`, curve points within
    /// `1e−13 · size`.
    #[test]
    fn parameter_without_effect(n in 1usize..=3, p in prop_oneof![-1e300f64..1e300, -1e6f64..1e6, -3.0f64..3.0],
                                is_alpha in any::<bool>(), t in unit(),
                                c in prop::collection::vec(prop::array::uniform2(-100.0f64..100.0), 4)) {
        let (f, g) = if is_alpha || n == 3 {
            (Family::Alpha(p), Family::WangBall)
        } else {
            (Family::Beta(p), Family::SaidBall)
        };
        let (v, w) = (basis_values(f, n, t), basis_values(g, n, t));
        let (dv, dw) = (basis_derivs(f, n, t), basis_derivs(g, n, t));
        let sc = fam_of(g).scaler(n);
        let (s, ds) = (sc.values(t), sc.derivs(t));
        for i in 0..=n {
            let k = 4.0 * (n + 2) as f64 * EPS;
            prop_assert!(approx::abs_diff_eq!(v[i], w[i], epsilon = k * s[i]), "{:?} f_{}: {:e} vs {:e}", f, i, v[i], w[i]);
            prop_assert!(approx::abs_diff_eq!(dv[i], dw[i], epsilon = k * ds[i]), "{:?} f_{}': {:e} vs {:e}", f, i, dv[i], dw[i]);
        }
        let (m, mg) = (matrix(f, n), matrix(g, n));
        for i in 0..=n {
            for j in 0..=n {
                prop_assert!(approx::relative_eq!(m[i][j], mg[i][j], epsilon = 0.0, max_relative = 2.0 * EPS), "{:?} M[{}][{}]", f, i, j);
            }
        }
        let pts: Vec<DVec2> = c[..=n].iter().map(|&[x, y]| DVec2::new(x, y)).collect();
        let (cf, cg) = (Curve::new(f, &pts).expect("admissible"), Curve::new(g, &pts).expect("valid"));
        prop_assert!(approx::abs_diff_eq!(cf.eval(t), cg.eval(t), epsilon = 1e-13 * size(&pts)));
    }

    /// `Σ_j M_ij B_j(t) = f_i(t)` within `4(n+2) ε (scale_i + Σ_j |M_ij| B_j(t))`.
    #[test]
    fn matrix_times_bernstein_is_the_basis((n, f) in degree_family(), t in unit()) {
        let m = matrix(f, n);
        let b = basis_values(Family::Bernstein, n, t);
        let v = basis_values(f, n, t);
        let s = fam_of(f).scaler(n).values(t);
        for i in 0..=n {
            let mb: f64 = (0..=n).map(|j| m[i][j] * b[j]).sum();
            let mag: f64 = (0..=n).map(|j| (m[i][j] * b[j]).abs()).sum();
            let tol = 4.0 * (n + 2) as f64 * EPS * (s[i] + mag);
            prop_assert!(approx::abs_diff_eq!(mb, v[i], epsilon = tol), "i={i}: {mb:e} vs {:e}", v[i]);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Curves of any degree
// ---------------------------------------------------------------------------------------------

/// The three evaluation algorithms agree within `1e−13 · size` (f64) / `2e−5 · size` (f32,
/// about 170 ε₃₂), and `Curve::eval` (Horner, or the native Wang-Ball scheme for Wang-Ball
/// curves), `eval_basis_sum` are the same numbers.
fn check_algorithms<P: Point>(
    f: Family,
    pts: &[P],
    t: P::Scalar,
    tol: f64,
) -> Result<(), TestCaseError> {
    let mut bez = pts.to_vec();
    convert::to_bezier(f, pts, &mut bez).expect("admissible");
    let a = eval::basis_sum(f, pts, t).expect("valid");
    let b = eval::de_casteljau(&bez, t).expect("valid");
    let c = eval::horner(&bez, t).expect("valid");
    let s = size(pts).max(f64::MIN_POSITIVE);
    prop_assert!(
        dist(a, b) <= tol * s,
        "basis_sum vs de_casteljau: {}",
        dist(a, b) / s
    );
    prop_assert!(
        dist(b, c) <= tol * s,
        "de_casteljau vs horner: {}",
        dist(b, c) / s
    );
    prop_assert!(
        dist(a, c) <= tol * s,
        "basis_sum vs horner: {}",
        dist(a, c) / s
    );
    let curve = Curve::new(f, pts).expect("valid");
    // Curve::eval: Horner on V, except the native scheme for Wang-Ball curves (algorithms)
    let native = ballcurve::algorithms::eval_wang_ball(pts, t).expect("valid");
    prop_assert_eq!(
        curve.eval(t),
        if f == Family::WangBall { native } else { c }
    );
    prop_assert_eq!(curve.eval_basis_sum(t), a);
    prop_assert_eq!(curve.bezier_points(), &bez[..]);
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn three_algorithms_agree((f, c) in curve_data(), t in unit()) {
        check_algorithms(f, &d2(&c), t, 1e-13)?;
        check_algorithms(f, &d3(&c), t, 1e-13)?;
        check_algorithms(f, &f2(&c), t as f32, 2e-5)?;
    }

    /// Convex hull: with a nonnegative basis the point lies in the bounding box of the control
    /// points, up to `4(n+2) ε · size` (2-D, 3-D) and `4(n+2) ε₃₂ · size` (f32).
    #[test]
    fn convex_hull((f, c) in curve_data(), t in unit()) {
        let n = c.len() - 1;
        let p3 = d3(&c);
        let curve = Curve::new(f, &p3).expect("valid");
        let x = curve.eval(t);
        let tol = 4.0 * (n + 2) as f64 * EPS * size(&p3);
        for k in 0..3 {
            let lo = p3.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
            let hi = p3.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
            prop_assert!(x[k] >= lo - tol && x[k] <= hi + tol, "coord {k}: {} not in [{lo}, {hi}]", x[k]);
        }
        let pf = f2(&c);
        let y = Curve::new(f, &pf).expect("valid").eval(t as f32);
        let tol = 4.0 * (n + 2) as f64 * EPS32 * size(&pf);
        for k in 0..2 {
            let lo = pf.iter().map(|p| p[k]).fold(f32::INFINITY, f32::min) as f64;
            let hi = pf.iter().map(|p| p[k]).fold(f32::NEG_INFINITY, f32::max) as f64;
            let v = y[k] as f64;
            prop_assert!(v >= lo - tol && v <= hi + tol, "f32 coord {k}: {v} not in [{lo}, {hi}]");
        }
    }

    /// Affine invariance: transforming the control points by `x ↦ A x + b` transforms the
    /// curve, within `1e−13 · (‖A‖ size + |b|)` (f64) and `2e−5 ·` the same (f32).
    #[test]
    fn affine_invariance((f, c) in curve_data(), t in unit(),
                         a in prop::array::uniform4(-3.0f64..3.0), b in prop::array::uniform2(-50.0f64..50.0)) {
        let m = DMat2::from_cols_array(&a);
        let off = DVec2::from_array(b);
        let pts = d2(&c);
        let curve = Curve::new(f, &pts).expect("valid");
        let moved = curve.transform(|p| m * p + off).expect("finite");
        let expect = m * curve.eval(t) + off;
        let scale = a.iter().map(|x| x.abs()).sum::<f64>() * size(&pts) + off.abs().max_element();
        prop_assert!(approx::abs_diff_eq!(moved.eval(t), expect, epsilon = 1e-13 * scale), "{:e}", dist(moved.eval(t), expect) / scale);
        // f32
        let m32 = Mat2::from_cols_array(&a.map(|x| x as f32));
        let o32 = Vec2::new(b[0] as f32, b[1] as f32);
        let pf = f2(&c);
        let cf = Curve::new(f, &pf).expect("valid");
        let mf = cf.transform(|p| m32 * p + o32).expect("finite");
        let ef = m32 * cf.eval(t as f32) + o32;
        prop_assert!(dist(mf.eval(t as f32), ef) <= 2e-5 * scale);
    }

    /// `from_bezier(to_bezier(P)) = P` and `to_bezier(from_bezier(V)) = V` within
    /// `1e−9 · size` (the conversion is solved in `f64`; its condition number grows near the
    /// open lower end of the interval and with the degree).
    #[test]
    fn bezier_round_trip((f, c) in curve_data()) {
        let pts = d2(&c);
        let mut v = pts.clone();
        let mut back = pts.clone();
        convert::to_bezier(f, &pts, &mut v).expect("admissible");
        convert::from_bezier(f, &v, &mut back).expect("admissible");
        let s = size(&pts);
        for (x, y) in pts.iter().zip(&back) {
            prop_assert!(approx::abs_diff_eq!(*x, *y, epsilon = 1e-9 * s), "{:e}", dist(*x, *y) / s);
        }
        let curve = Curve::from_bezier(f, &pts).expect("admissible");
        prop_assert_eq!(curve.family(), f);
        for (x, y) in curve.bezier_points().iter().zip(&pts) {
            prop_assert!(approx::abs_diff_eq!(*x, *y, epsilon = 1e-9 * s));
        }
        // to_family keeps the curve
        let other = curve.to_family(Family::Bernstein).expect("valid");
        prop_assert!(approx::abs_diff_eq!(other.eval(0.3), curve.eval(0.3), epsilon = 1e-9 * s));
    }

    /// Split at `t`: the halves meet at the curve point, and `left(u) = c(u t)`,
    /// `right(u) = c(t + u (1 − t))`, within `1e−9 · size` (the halves' control points go
    /// through `from_bezier`).
    #[test]
    fn split_reproduces_the_curve((f, c) in curve_data(), t in 0.0f64..=1.0, u in 0.0f64..=1.0) {
        let pts = d2(&c);
        let curve = Curve::new(f, &pts).expect("valid");
        let (l, r) = curve.split(t).expect("finite");
        prop_assert_eq!(l.family(), f);
        prop_assert_eq!(r.degree(), curve.degree());
        let s = size(&pts);
        let tol = 1e-9 * s;
        let at = curve.eval(t);
        prop_assert!(approx::abs_diff_eq!(l.eval(1.0), at, epsilon = tol) && approx::abs_diff_eq!(r.eval(0.0), at, epsilon = tol));
        prop_assert!(approx::abs_diff_eq!(l.eval(u), curve.eval(u * t), epsilon = tol), "left");
        prop_assert!(approx::abs_diff_eq!(r.eval(u), curve.eval(t + u * (1.0 - t)), epsilon = tol), "right");
        // The drawing method's last level is the curve point.
        let k = curve.construction(t);
        prop_assert_eq!(k.point(), k.level(curve.degree())[0]);
        prop_assert!(approx::abs_diff_eq!(k.point(), at, epsilon = 1e-13 * s));
        prop_assert_eq!(k.level(0), curve.bezier_points());
    }

    /// `reverse().eval(t) = eval(1 − t)` within `1e−12 · size`, and reversing twice gives the
    /// same control points.
    #[test]
    fn reverse((f, c) in curve_data(), t in unit()) {
        let pts = d2(&c);
        let curve = Curve::new(f, &pts).expect("valid");
        let r = curve.reverse();
        let s = size(&pts);
        prop_assert!(approx::abs_diff_eq!(r.eval(t), curve.eval(1.0 - t), epsilon = 1e-12 * s));
        let rr = r.reverse();
        prop_assert_eq!(rr.points(), curve.points());
    }

    /// The hodograph is the derivative: `hodograph().eval(t) = deriv(t) = Σ P_i f_i'(t)`
    /// within `1e−12 · n · size · (1 + |parameter|)`; the start/end tangents are
    /// `n (V1 − V0)`, `n (Vn − V(n−1))`.
    #[test]
    fn hodograph_and_tangents((f, c) in curve_data(), t in unit()) {
        let pts = d2(&c);
        let n = pts.len() - 1;
        let curve = Curve::new(f, &pts).expect("valid");
        let h = curve.hodograph();
        let d = curve.deriv(t);
        let direct = basis_derivs(f, n, t)
            .iter()
            .zip(&pts)
            .fold(DVec2::ZERO, |acc, (w, p)| acc + *p * *w);
        let tol = 1e-12 * n as f64 * size(&pts) * (1.0 + f.parameter().unwrap_or(0.0).abs());
        prop_assert!(approx::abs_diff_eq!(h.eval(t), d, epsilon = tol), "hodograph {:e}", dist(h.eval(t), d));
        prop_assert!(approx::abs_diff_eq!(direct, d, epsilon = tol), "basis derivative {:e}", dist(direct, d));
        let v = curve.bezier_points();
        let nn = n as f64;
        prop_assert!(approx::abs_diff_eq!(curve.start_tangent(), (v[1] - v[0]) * nn, epsilon = tol));
        prop_assert!(approx::abs_diff_eq!(curve.end_tangent(), (v[n] - v[n - 1]) * nn, epsilon = tol));
        // and in terms of the control points: c'(0) = f_1'(0) (P1 − P0)
        let d0 = basis_derivs(f, n, 0.0);
        prop_assert!(approx::abs_diff_eq!(curve.start_tangent(), (pts[1] - pts[0]) * d0[1], epsilon = tol));
        // endpoint interpolation
        prop_assert!(approx::abs_diff_eq!(curve.eval(0.0), pts[0], epsilon = 4.0 * EPS * size(&pts)));
        prop_assert!(approx::abs_diff_eq!(curve.eval(1.0), pts[n], epsilon = 4.0 * EPS * size(&pts)));
    }

    /// Changing the parameter keeps the control points and equals a fresh curve.
    #[test]
    fn with_parameter_keeps_points((f, c) in curve_data(), u in unit()) {
        let pts = d2(&c);
        let n = pts.len() - 1;
        let curve = Curve::new(f, &pts).expect("valid");
        let g = make_family(n, match f { Family::Alpha(_) => 3, Family::Beta(_) => 4, _ => 0 }, u);
        if let Some(p) = g.parameter() {
            let changed = curve.with_parameter(p).expect("admissible");
            prop_assert_eq!(changed.points(), curve.points());
            prop_assert_eq!(changed, Curve::new(g, &pts).expect("valid"));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The sextic curves and the geometric meaning of the parameters
// ---------------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config())]

    /// SPEC §4: `p(0) = P0`, `p(1) = P6`, `p'(0) = (2α+2)(P1 − P0)`, `p'(1) = (2α+2)(P6 − P5)`,
    /// `q'(0) = (2β+4)(Q1 − Q0)`, `q'(1) = (2β+4)(Q6 − Q5)`, within `64 ε · size`; the sextic
    /// types agree with the runtime-degree `Curve`.
    #[test]
    fn sextic_ends_and_tangents((is_alpha, p, pts) in sextic_data(), t in unit()) {
        let s = size(&pts);
        let tol = 64.0 * EPS * s;
        let (k, curve, start, end, e, rev, bez) = if is_alpha {
            let c = AlphaCurve::new(pts, p).expect("admissible");
            prop_assert_eq!(c.family(), Family::Alpha(p));
            (2.0 * p + 2.0, c.to_curve(), c.start_tangent(), c.end_tangent(), [c.eval(0.0), c.eval(1.0), c.eval(t), c.eval(1.0 - t)], c.reverse().eval(t), c.to_bezier())
        } else {
            let c = BetaCurve::new(pts, p).expect("admissible");
            (2.0 * p + 4.0, c.to_curve(), c.start_tangent(), c.end_tangent(), [c.eval(0.0), c.eval(1.0), c.eval(t), c.eval(1.0 - t)], c.reverse().eval(t), c.to_bezier())
        };
        prop_assert!(approx::abs_diff_eq!(e[0], pts[0], epsilon = tol) && approx::abs_diff_eq!(e[1], pts[6], epsilon = tol));
        prop_assert!(approx::abs_diff_eq!(start, (pts[1] - pts[0]) * k, epsilon = tol), "start {:?}", start);
        prop_assert!(approx::abs_diff_eq!(end, (pts[6] - pts[5]) * k, epsilon = tol), "end {:?}", end);
        prop_assert_eq!(curve.eval(t), e[2]);
        prop_assert_eq!(curve.bezier_points(), &bez[..]);
        // reversing the polygon reverses the curve
        prop_assert!(approx::abs_diff_eq!(rev, e[3], epsilon = 1e-12 * s), "reverse {:e}", dist(rev, e[3]) / s);
    }

    /// The sextic curves' split, reverse, hodograph and drawing method (`DVec3`, `Vec2`).
    #[test]
    fn sextic_split_reverse_hodograph((is_alpha, p, pts) in sextic_data(), t in 0.0f64..=1.0, u in 0.0f64..=1.0) {
        let p3 = pts.map(|v| DVec3::new(v.x, v.y, v.x - v.y));
        let s = size(&p3);
        let tol = 1e-9 * s;
        macro_rules! check {
            ($c:expr) => {{
                let c = $c;
                let (l, r) = c.split(t).expect("finite");
                prop_assert!(approx::abs_diff_eq!(l.eval(u), c.eval(u * t), epsilon = tol));
                prop_assert!(approx::abs_diff_eq!(r.eval(u), c.eval(t + u * (1.0 - t)), epsilon = tol));
                prop_assert!(approx::abs_diff_eq!(c.reverse().eval(u), c.eval(1.0 - u), epsilon = 1e-12 * s));
                prop_assert!(approx::abs_diff_eq!(c.hodograph().eval(u), c.deriv(u), epsilon = 1e-12 * s));
                let k = c.construction(t);
                prop_assert_eq!(k.points().len(), 28);
                prop_assert_eq!(k.level(0), &c.to_bezier()[..]);
                prop_assert!(approx::abs_diff_eq!(k.point(), c.eval(t), epsilon = 1e-13 * s));
                prop_assert!(approx::abs_diff_eq!(c.eval_basis_sum(t), c.eval(t), epsilon = 1e-13 * s));
            }};
        }
        if is_alpha {
            check!(AlphaCurve::new(p3, p).expect("admissible"));
        } else {
            check!(BetaCurve::new(p3, p).expect("admissible"));
        }
        // f32 points: looser, 2e-5 · size (split through from_bezier: 1e-3 · size).
        let pf = pts.map(|v| Vec2::new(v.x as f32, v.y as f32));
        let sf = size(&pf);
        let tf = t as f32;
        if is_alpha {
            let c = AlphaCurve::new(pf, p).expect("admissible");
            prop_assert!(dist(c.eval_basis_sum(tf), c.eval(tf)) <= 2e-5 * sf);
            let (l, _) = c.split(tf).expect("finite");
            prop_assert!(dist(l.eval(u as f32), c.eval(u as f32 * tf)) <= 1e-3 * sf);
        } else {
            let c = BetaCurve::new(pf, p).expect("admissible");
            prop_assert!(dist(c.eval_basis_sum(tf), c.eval(tf)) <= 2e-5 * sf);
            let (_, r) = c.split(tf).expect("finite");
            prop_assert!(dist(r.eval(u as f32), c.eval(tf + u as f32 * (1.0 - tf))) <= 1e-3 * sf);
        }
    }

    /// SPEC §4, geometric meaning: the constructions of `alpha_geometry`/`beta_geometry` are
    /// the Bézier points (within `16 ε · size`) and divide the edges in the stated ratios:
    /// V1 divides P0P1 in `(1+α) : (2−α)`, V5 divides P5P6 in `(2−α) : (1+α)`; V1 divides Q0Q1
    /// in `(2+β) : (1−β)`, V5 divides Q5Q6 in `(1−β) : (2+β)`.
    #[test]
    fn geometric_meaning((is_alpha, p, pts) in sextic_data()) {
        let s = size(&pts);
        let tol = 16.0 * EPS * s;
        if is_alpha {
            let c = AlphaCurve::new(pts, p).expect("admissible");
            let v = c.to_bezier();
            let g = alpha_geometry(&pts, p);
            prop_assert_eq!(c.geometry(), g);
            prop_assert!(approx::abs_diff_eq!(g.v1, v[1], epsilon = tol) && approx::abs_diff_eq!(g.v5, v[5], epsilon = tol) && approx::abs_diff_eq!(g.v3, v[3], epsilon = 4.0 * tol));
            prop_assert_eq!(g.ratio, (1.0 + p, 2.0 - p));
            prop_assert!(approx::abs_diff_eq!(g.q1, (pts[0] + pts[6]) * 0.5, epsilon = tol) && approx::abs_diff_eq!(g.q2, (pts[1] + pts[5]) * 0.5, epsilon = tol));
            // |P0 V1| : |V1 P1| = (1+α) : (2−α), as vectors: (2−α)(V1 − P0) = (1+α)(P1 − V1)
            let r = 8.0 * tol;
            prop_assert!(approx::abs_diff_eq!((v[1] - pts[0]) * (2.0 - p), (pts[1] - v[1]) * (1.0 + p), epsilon = r));
            prop_assert!(approx::abs_diff_eq!((v[5] - pts[5]) * (1.0 + p), (pts[6] - v[5]) * (2.0 - p), epsilon = r));
        } else {
            let c = BetaCurve::new(pts, p).expect("admissible");
            let v = c.to_bezier();
            let g = beta_geometry(&pts, p);
            prop_assert_eq!(c.geometry(), g);
            prop_assert!(approx::abs_diff_eq!(g.v1, v[1], epsilon = tol) && approx::abs_diff_eq!(g.v5, v[5], epsilon = tol));
            prop_assert!(approx::abs_diff_eq!(g.v2, v[2], epsilon = 4.0 * tol) && approx::abs_diff_eq!(g.v4, v[4], epsilon = 4.0 * tol));
            prop_assert_eq!(g.ratio, (2.0 + p, 1.0 - p));
            let r = 8.0 * tol;
            prop_assert!(approx::abs_diff_eq!((v[1] - pts[0]) * (1.0 - p), (pts[1] - v[1]) * (2.0 + p), epsilon = r));
            prop_assert!(approx::abs_diff_eq!((v[5] - pts[5]) * (2.0 + p), (pts[6] - v[5]) * (1.0 - p), epsilon = r));
        }
    }
}

/// The bound `|Σ − 1| ≤ 4 ε` (naive `f64` sum) for the sextic bases, on a dense
/// deterministic grid of 4001 values of `t` and parameters across both admissible intervals.
#[test]
fn sextic_partition_of_unity_4_eps() {
    let mut worst: f64 = 0.0;
    for k in 0..=20 {
        let u = k as f64 / 20.0;
        for f in [
            Family::Alpha(param_in(domain::alpha(6), u)),
            Family::Beta(param_in(domain::beta(6), u)),
        ] {
            for j in 0..=4000 {
                let t = j as f64 / 4000.0;
                let sum: f64 = basis_values(f, 6, t).iter().sum();
                let e = (sum - 1.0).abs() / EPS;
                worst = worst.max(e);
                assert!(
                    approx::abs_diff_eq!(sum, 1.0, epsilon = 4.0 * EPS),
                    "{f:?} t={t}: |sum - 1| = {e} eps"
                );
            }
        }
    }
    eprintln!("sextic partition of unity: worst {worst} eps");
}
