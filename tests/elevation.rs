//! Degree elevation and reduction, checked against exact rational evaluation of the bases
//! from the closed forms of SPEC §1 in `crates/exact` (independently of the library's tables).

use ballcurve::algorithms::{
    elevate, elevate_bezier, elevate_curve, elevate_said_ball, elevate_wang_ball,
    leading_coefficient, reduce_best, reduce_best_curve, reduce_exact, reduce_exact_curve,
};
use ballcurve::basis::MAX_DEGREE;
use ballcurve::glam::DVec2;
use ballcurve::{domain, eval, Curve, Error, Family};
use ballcurve_exact::closed_forms::{term, Term};
use ballcurve_exact::rational::{self as common, Kind};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use proptest::prelude::*;

type Q = BigRational;

fn q(num: i64, den: i64) -> Q {
    Q::new(BigInt::from(num), BigInt::from(den))
}

fn qf(x: f64) -> Q {
    Q::from_float(x).unwrap()
}

fn pw(x: &Q, k: usize) -> Q {
    (0..k).fold(Q::one(), |acc, _| acc * x)
}

/// `C(n, k)`.
fn binom(n: usize, k: usize) -> Q {
    common::binom_q(n, k)
}

/// Basis function `i` of a classic basis at `t`, from the closed forms of SPEC §1
/// (`ballcurve_exact::closed_forms`): `c · tᵃ · (1 − t)ᵇ`.
fn classic(kind: Kind, n: usize, i: usize, t: &Q) -> Q {
    let Term { coeff, a, b } = term(kind, n, i);
    Q::from_integer(coeff) * pw(t, a) * pw(&(Q::one() - t), b)
}

/// Wang-Ball `W^n_i(t)`.
fn wang(n: usize, i: usize, t: &Q) -> Q {
    classic(Kind::Wang, n, i, t)
}

/// Said-Ball `S^n_i(t)`.
fn said(n: usize, i: usize, t: &Q) -> Q {
    classic(Kind::Said, n, i, t)
}

/// Bernstein `B^n_i(t)`.
fn bern(n: usize, i: usize, t: &Q) -> Q {
    classic(Kind::Bernstein, n, i, t)
}

/// Exact value of the curve `Σ P_i f_i(t)` for a family (blends typed from SPEC §2, §3, §6).
fn exact(family: Family, p: &[f64], t: &Q) -> Q {
    let n = p.len() - 1;
    let f = |i: usize| -> Q {
        match family {
            Family::Bernstein => bern(n, i, t),
            Family::SaidBall => said(n, i, t),
            Family::WangBall => wang(n, i, t),
            Family::Alpha(a) => (Q::one() - qf(a)) * wang(n, i, t) + qf(a) * said(n, i, t),
            Family::Beta(b) => (Q::one() - qf(b)) * said(n, i, t) + qf(b) * bern(n, i, t),
        }
    };
    p.iter()
        .enumerate()
        .fold(Q::zero(), |acc, (i, pi)| acc + f(i) * qf(*pi))
}

fn int_points(n: usize, seed: i64) -> Vec<f64> {
    (0..=n as i64)
        .map(|i| (((i * 37 + seed * 11) % 23) - 11) as f64)
        .collect()
}

/// `n + 3` distinct rational parameters in `[0, 1]`: equality of two polynomials of degree
/// `≤ n + 1` there is equality of the polynomials.
fn sample_ts(n: usize) -> Vec<Q> {
    (0..n + 3).map(|k| q(k as i64, n as i64 + 2)).collect()
}

#[test]
fn wang_and_said_closed_forms_are_exact() {
    for n in 1..MAX_DEGREE {
        for seed in 0..if n < 12 { 3 } else { 1 } {
            let p = int_points(n, seed);
            let mut w = vec![0.0; n + 2];
            elevate_wang_ball(&p, &mut w).unwrap();
            let mut s = vec![0.0; n + 2];
            elevate_said_ball(&p, &mut s).unwrap();
            for t in sample_ts(n) {
                assert_eq!(
                    exact(Family::WangBall, &p, &t),
                    exact(Family::WangBall, &w, &t),
                    "wang n={n}"
                );
                if n % 2 == 0 {
                    // closed form: exact
                    assert_eq!(
                        exact(Family::SaidBall, &p, &t),
                        exact(Family::SaidBall, &s, &t),
                        "said n={n}"
                    );
                } else {
                    // through Bernstein: rounding only
                    let d =
                        (exact(Family::SaidBall, &p, &t) - exact(Family::SaidBall, &s, &t)).abs();
                    assert!(d.to_f64().unwrap() <= 1e-13 * 11.0, "said n={n}");
                }
            }
            // the rules of SPEC §7, literally
            let m = n / 2;
            if n % 2 == 0 {
                assert_eq!(w[m], w[m + 1]);
                assert_eq!(s[m], s[m + 1]);
            } else {
                assert_eq!(w[m + 1], (p[m] + p[m + 1]) / 2.0);
            }
        }
    }
}

#[test]
fn bezier_elevation_is_exact_up_to_rounding() {
    for n in 1..MAX_DEGREE {
        let p = int_points(n, 1);
        let mut e = vec![0.0; n + 2];
        elevate_bezier(&p, &mut e).unwrap();
        for t in sample_ts(n) {
            let d = (exact(Family::Bernstein, &p, &t) - exact(Family::Bernstein, &e, &t)).abs();
            assert!(d.to_f64().unwrap() <= 1e-14 * 11.0, "n={n}");
        }
    }
}

/// A parameter in the inner part `[lo/2, 1]` of the admissible interval (`lo` bounded by
/// −1): towards the lower end the conversion matrix approaches a singular one and the
/// conversions through Bernstein form lose digits in proportion (e.g. ~1e−10 relative for
/// β within 1e−3 of the end at n = 14), which is conditioning, not an error of elevation.
fn param_in(interval: domain::Interval, u: f64) -> f64 {
    let lo = interval.lo_f64().max(-1.0) / 2.0;
    lo + (1.0 - lo) * u
}

/// A family chosen by `k`, its parameter admissible for degrees `n` and `n + 1` (and `n − 1`).
fn family(k: usize, n: usize, u: f64) -> Family {
    let both = |f: fn(usize) -> domain::Interval| {
        let x = param_in(f(n + 1), u).max(param_in(f(n), u));
        let x = if n > 1 {
            x.max(param_in(f(n - 1), u))
        } else {
            x
        };
        assert!(f(n).contains(x) && f(n + 1).contains(x));
        x
    };
    match k % 5 {
        0 => Family::Bernstein,
        1 => Family::SaidBall,
        2 => Family::WangBall,
        3 => Family::Alpha(both(domain::alpha)),
        _ => Family::Beta(both(domain::beta)),
    }
}

/// Error amplification of `P = V·M⁻¹` at degree `n`: `max_i Σ_j |(M⁻¹)_ji|`, from the
/// images of the unit vectors under `convert::from_bezier`.
fn kappa(f: Family, n: usize) -> f64 {
    let mut rows = vec![0.0f64; n + 1];
    for j in 0..=n {
        let mut v = vec![0.0; n + 1];
        v[j] = 1.0;
        let mut o = vec![0.0; n + 1];
        ballcurve::convert::from_bezier(f, &v, &mut o).unwrap();
        for (r, x) in rows.iter_mut().zip(&o) {
            *r += x.abs();
        }
    }
    rows.into_iter().fold(1.0, f64::max)
}

fn size(p: &[DVec2]) -> f64 {
    p.iter().map(|v| v.abs().max_element()).fold(0.0, f64::max)
}

fn points(n: usize) -> impl Strategy<Value = Vec<DVec2>> {
    prop::collection::vec((-100.0f64..100.0, -100.0f64..100.0), n + 1)
        .prop_map(|v| v.into_iter().map(|(x, y)| DVec2::new(x, y)).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The elevated curve is the original one (any family into any family).
    #[test]
    fn elevation_keeps_the_curve(
        (n, p) in (1usize..MAX_DEGREE).prop_flat_map(|n| (Just(n), points(n))),
        kf in 0usize..5, kt in 0usize..5, uf in 0.0f64..=1.0, ut in 0.0f64..=1.0,
    ) {
        let (from, to) = (family(kf, n, uf), family(kt, n, ut));
        let mut e = vec![DVec2::ZERO; n + 2];
        elevate(from, &p, to, &mut e).unwrap();
        let scale = size(&p).max(size(&e));
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            let a = eval::basis_sum(from, &p, t).unwrap();
            let b = eval::basis_sum(to, &e, t).unwrap();
            prop_assert!(approx::abs_diff_eq!(a, b, epsilon = 1e-13 * scale),
                "{from:?} -> {to:?} n={n} t={t}: {a} vs {b} (scale {scale})");
        }
    }

    /// Elevation followed by exact reduction gives the control points back.
    #[test]
    fn elevation_then_exact_reduction_is_identity(
        (n, p) in (1usize..MAX_DEGREE).prop_flat_map(|n| (Just(n), points(n))),
        k in 0usize..5, u in 0.0f64..=1.0,
    ) {
        let f = family(k, n, u);
        let mut e = vec![DVec2::ZERO; n + 2];
        elevate(f, &p, f, &mut e).unwrap();
        let mut back = vec![DVec2::ZERO; n + 1];
        // tol 1e−9: the elevated points carry the rounding of the conversion through
        // Bernstein form, amplified by the conditioning of M (large for α near the end of its
        // short negative range at high degree); a genuine degree-n curve of random points has
        // |lead| / scale of order 0.1.
        prop_assert!(reduce_exact(f, &e, f, 1e-9, &mut back).unwrap(), "{f:?} n={n}");
        let exact_form = matches!(f, Family::WangBall) || (f == Family::SaidBall && n % 2 == 0);
        if exact_form {
            prop_assert_eq!(&back, &p);
        } else {
            // through Bernstein form: rounding amplified by κ (see `kappa`) of the family at
            // degree n (up to ~6e3 for α near its lower end at n = 20)
            let tol = 1e-13 * size(&p).max(size(&e)) * kappa(f, n);
            for (a, b) in back.iter().zip(&p) {
                prop_assert!(approx::abs_diff_eq!(*a, *b, epsilon = tol), "{f:?} n={n}: {a} vs {b}");
            }
        }
    }

    /// The leading coefficient is the `tⁿ` coefficient of the exact polynomial: its `n`-th
    /// difference with step 1 divided by `n!`.
    #[test]
    fn leading_coefficient_is_exact(n in 1usize..=12, k in 0usize..5, u in 0.0f64..=1.0,
                                    seed in 0i64..50) {
        let f = family(k, n, u);
        let p = int_points(n, seed);
        let lead = leading_coefficient(f, &p).unwrap();
        // The exact tⁿ coefficient of Σ pᵢ bᵢ (its n-th difference over n!).
        let exact_lead = |p: &[f64]| {
            let mut d = Q::zero();
            for j in 0..=n {
                let sign = if (n - j) % 2 == 0 { Q::one() } else { -Q::one() };
                d += sign * binom(n, j) * exact(f, p, &q(j as i64, 1));
            }
            let fact = (1..=n).fold(Q::one(), |a, j| a * q(j as i64, 1));
            d / fact
        };
        let want = exact_lead(&p).to_f64().unwrap();
        // Absolute floor for a lead that is exactly 0 (the curve is of lower degree): the
        // rounding of Σ pᵢ·Lᵢ, Lᵢ the basis functions' own exact leads, is at most
        // (n + 2)ε·Σ|pᵢ||Lᵢ| (times 4 for the entries' own rounding).
        let floor: f64 = (0..=n)
            .map(|i| {
                let mut e = vec![0.0; n + 1];
                e[i] = 1.0;
                p[i].abs() * exact_lead(&e).to_f64().unwrap().abs()
            })
            .sum::<f64>()
            * 4.0
            * (n + 2) as f64
            * f64::EPSILON;
        prop_assert!(
            approx::relative_eq!(lead, want, epsilon = floor, max_relative = 1e-12),
            "{lead} vs {want} (floor {floor:e})"
        );
    }
}

#[test]
fn sextic_wang_ball_is_quintic_iff_p3_is_the_midpoint() {
    let mut p = [0.0, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];
    let mut r = [0.0; 6];
    assert_eq!(leading_coefficient(Family::WangBall, &p).unwrap(), 0.0);
    assert!(reduce_exact(Family::WangBall, &p, Family::WangBall, 0.0, &mut r).unwrap());
    assert_eq!(r, [0.0, 3.0, -1.0, 5.0, 1.0, 4.0]);
    // the reduction is the same curve (exact rationals)
    for t in sample_ts(6) {
        assert_eq!(
            exact(Family::WangBall, &p, &t),
            exact(Family::WangBall, &r, &t)
        );
    }
    // any other P3: degree 6, lead = −8 (P3 − (P2 + P4)/2)
    for d in [1e-9, 0.5, -3.0] {
        p[3] = 2.0 + d;
        let lead = leading_coefficient(Family::WangBall, &p).unwrap();
        approx::assert_abs_diff_eq!(lead, -8.0 * d, epsilon = 1e-12);
        let mut r2 = [7.0; 6];
        assert!(!reduce_exact(Family::WangBall, &p, Family::WangBall, 1e-12, &mut r2).unwrap());
        assert_eq!(r2, [7.0; 6], "out untouched");
    }
}

#[test]
fn odd_ball_curves_lose_a_degree_iff_the_middle_pair_coincides() {
    for fam in [Family::WangBall, Family::SaidBall] {
        let p = [1.0, -2.0, 4.0, 4.0, 0.0, 3.0];
        let mut r = [0.0; 5];
        assert!(reduce_exact(fam, &p, fam, 0.0, &mut r).unwrap());
        assert_eq!(r, [1.0, -2.0, 4.0, 0.0, 3.0]);
        let p2 = [1.0, -2.0, 4.0, 4.5, 0.0, 3.0];
        assert!(!reduce_exact(fam, &p2, fam, 1e-12, &mut r).unwrap());
    }
}

/// Repeated Bézier elevation: the elevated polygons converge to the curve — the point
/// `Q_i` of the degree-`N` polygon approaches `c(i/N)` like `O(1/N)`.
#[test]
fn repeated_bezier_elevation_converges_to_the_curve() {
    let p = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 3.0),
        DVec2::new(2.0, -2.0),
        DVec2::new(3.0, 3.0),
        DVec2::new(4.0, 0.0),
    ];
    let mut cur = p.to_vec();
    let mut dists = Vec::new();
    loop {
        let n = cur.len() - 1;
        let d = cur
            .iter()
            .enumerate()
            .map(|(i, qi)| (*qi - eval::de_casteljau(&p, i as f64 / n as f64).unwrap()).length())
            .fold(0.0, f64::max);
        dists.push((n, d));
        if n == MAX_DEGREE {
            break;
        }
        let mut next = vec![DVec2::ZERO; n + 2];
        elevate_bezier(&cur, &mut next).unwrap();
        cur = next;
    }
    for w in dists.windows(2) {
        assert!(w[1].1 < w[0].1, "distance must decrease: {dists:?}");
    }
    // O(1/N): N·distance stays bounded, and degree 24 is ~6× closer than degree 4
    let (n0, d0) = dists[0];
    let (n1, d1) = *dists.last().unwrap();
    assert_eq!((n0, n1), (4, 24));
    assert!(d1 < d0 / 4.0, "{dists:?}");
    for &(n, d) in &dists {
        assert!(n as f64 * d <= 1.2 * n0 as f64 * d0, "{dists:?}");
    }
}

/// Repeated Wang-Ball elevation only inserts points on the middle edge of the polygon: the
/// elevated polygons are the original polygon, traced with more vertices.
#[test]
fn repeated_wang_ball_elevation_keeps_the_polygon() {
    let p = int_points(5, 2);
    let mut cur = p.clone();
    while cur.len() <= MAX_DEGREE {
        let n = cur.len() - 1;
        let mut next = vec![0.0; n + 2];
        elevate_wang_ball(&cur, &mut next).unwrap();
        // every new point is on the segment P2 P3 (the middle edge of the quintic)
        for x in &next[2..next.len() - 2] {
            let (a, b) = (p[2].min(p[3]), p[2].max(p[3]));
            assert!(*x >= a && *x <= b);
        }
        assert_eq!(&next[..2], &p[..2]);
        assert_eq!(&next[next.len() - 2..], &p[4..]);
        cur = next;
    }
    let t = q(1, 3);
    assert_eq!(
        exact(Family::WangBall, &p, &t),
        exact(Family::WangBall, &cur, &t)
    );
}

/// Best reduction: end points kept, error orthogonal to every admissible correction (the
/// normal equations, in exact rationals), reported error equal to the exact integral.
#[test]
fn best_reduction_is_the_constrained_l2_optimum() {
    for n in 2..=MAX_DEGREE {
        for seed in 0..2 {
            let p = int_points(n, seed);
            let mut r = vec![0.0; n];
            let err = reduce_best(Family::Bernstein, &p, Family::Bernstein, &mut r).unwrap();
            assert_eq!(r[0], p[0]);
            assert_eq!(r[n - 1], p[n]);
            // e = V − elevate(R), exactly, in degree-n Bernstein coefficients
            let rq: Vec<Q> = r.iter().map(|x| qf(*x)).collect();
            let e: Vec<Q> = (0..=n)
                .map(|i| {
                    let up = if i < n {
                        rq[i].clone() * q((n - i) as i64, n as i64)
                    } else {
                        Q::zero()
                    };
                    let lo = if i > 0 {
                        rq[i - 1].clone() * q(i as i64, n as i64)
                    } else {
                        Q::zero()
                    };
                    qf(p[i]) - up - lo
                })
                .collect();
            // ∫ B^a_i B^b_j = C(a,i) C(b,j) / ((a+b+1) C(a+b, i+j))
            let ip = |a: usize, i: usize, b: usize, j: usize| {
                binom(a, i) * binom(b, j) / (q((a + b + 1) as i64, 1) * binom(a + b, i + j))
            };
            // orthogonal to t(1−t) B^(n−3)_j = C(n−3, j)/C(n−1, j+1) · B^(n−1)_(j+1)
            let e_norm2: Q = (0..=n)
                .flat_map(|i| (0..=n).map(move |j| (i, j)))
                .fold(Q::zero(), |acc, (i, j)| {
                    acc + &e[i] * &e[j] * ip(n, i, n, j)
                });
            for j in 0..n.saturating_sub(2) {
                let mut dot = Q::zero();
                let mut mag = Q::zero();
                for (i, ei) in e.iter().enumerate() {
                    let w = ip(n, i, n - 1, j + 1) * binom(n - 3, j) / binom(n - 1, j + 1);
                    mag += (ei * &w).abs();
                    dot += ei * w;
                }
                let (dot, mag) = (dot.to_f64().unwrap(), mag.to_f64().unwrap());
                // relative to the terms, or at rounding level when e itself is (a curve that
                // is nearly of degree n − 1 already)
                assert!(
                    approx::abs_diff_eq!(dot, 0.0, epsilon = 1e-9 * mag + 1e-15),
                    "n={n} j={j}: {dot} vs {mag}"
                );
            }
            let want = e_norm2.to_f64().unwrap();
            assert!(
                approx::relative_eq!(err.l2_squared, want, epsilon = 1e-28, max_relative = 1e-9),
                "n={n}: {} vs {want}",
                err.l2_squared
            );
            // the bound bounds the sampled error
            for k in 0..=200 {
                let t = k as f64 / 200.0;
                approx::assert_abs_diff_eq!(
                    eval::de_casteljau(&p, t).unwrap(),
                    eval::de_casteljau(&r, t).unwrap(),
                    epsilon = err.bound * (1.0 + 1e-9) + 1e-12
                );
            }
        }
    }
}

/// Perturbing the interior points of the best reduction can only increase the error.
#[test]
fn best_reduction_beats_perturbations() {
    let p = int_points(7, 3);
    let mut r = vec![0.0; 7];
    let best = reduce_best(Family::Bernstein, &p, Family::Bernstein, &mut r).unwrap();
    let l2 = |r: &[f64]| {
        let k = 4000;
        (0..k)
            .map(|j| {
                let t = (j as f64 + 0.5) / k as f64;
                let d = eval::horner(&p, t).unwrap() - eval::horner(r, t).unwrap();
                d * d / k as f64
            })
            .sum::<f64>()
    };
    let base = l2(&r);
    approx::assert_relative_eq!(base, best.l2_squared, epsilon = 0.0, max_relative = 1e-6);
    for i in 1..6 {
        for d in [-1e-2, 1e-2] {
            let mut r2 = r.clone();
            r2[i] += d;
            assert!(l2(&r2) > base, "perturbing R_{i} by {d}");
        }
    }
}

#[test]
fn best_reduction_of_a_lower_degree_curve_is_exact() {
    for n in 2..=MAX_DEGREE {
        let p = int_points(n - 1, 4);
        let mut e = vec![0.0; n + 1];
        elevate(Family::Bernstein, &p, Family::SaidBall, &mut e).unwrap();
        let mut r = vec![0.0; n];
        let err = reduce_best(Family::SaidBall, &e, Family::Bernstein, &mut r).unwrap();
        assert!(err.l2_squared <= 1e-24 * 121.0, "n={n}: {err:?}");
        for (a, b) in r.iter().zip(&p) {
            assert!(
                approx::abs_diff_eq!(a, b, epsilon = 1e-12 * 11.0),
                "n={n}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn reduction_into_other_families_is_the_same_curve() {
    let c = Curve::new(Family::Alpha(0.5), &int_points(6, 5)).unwrap();
    let (rb, eb) = reduce_best_curve(&c, Family::Bernstein).unwrap();
    for target in [
        Family::WangBall,
        Family::SaidBall,
        Family::Alpha(0.25),
        Family::Beta(0.5),
    ] {
        let (r, e) = reduce_best_curve(&c, target).unwrap();
        assert_eq!(r.degree(), 5);
        assert_eq!(e, eb);
        for k in 0..=10 {
            let t = k as f64 / 10.0;
            approx::assert_abs_diff_eq!(r.eval(t), rb.eval(t), epsilon = 1e-12);
        }
    }
    // an elevated curve reduces exactly, in any target
    let up = elevate_curve(&c, Family::Beta(0.5)).unwrap();
    let down = reduce_exact_curve(&up, Family::Alpha(0.5), 1e-12)
        .unwrap()
        .unwrap();
    for (a, b) in down.points().iter().zip(c.points()) {
        approx::assert_abs_diff_eq!(a, b, epsilon = 1e-12);
    }
    assert!(reduce_exact_curve(&c, Family::Bernstein, 1e-12)
        .unwrap()
        .is_none());
}

#[test]
fn bad_input_is_an_error() {
    let p = [0.0; 25];
    let mut out = [0.0; 26];
    assert!(matches!(
        elevate_bezier(&p, &mut out),
        Err(Error::Degree { .. })
    ));
    let mut short = [0.0; 7];
    assert!(matches!(
        elevate_wang_ball(&[0.0; 7], &mut short),
        Err(Error::Length { .. })
    ));
    let mut o8 = [0.0; 8];
    assert!(matches!(
        elevate(Family::Bernstein, &[0.0; 7], Family::Alpha(5.0), &mut o8),
        Err(Error::Parameter { .. })
    ));
    assert!(matches!(
        elevate(
            Family::Bernstein,
            &[0.0, f64::NAN, 1.0],
            Family::WangBall,
            &mut [0.0; 4]
        ),
        Err(Error::NonFinite { .. })
    ));
    let mut o1 = [0.0; 1];
    assert!(matches!(
        reduce_best(Family::Bernstein, &[0.0, 1.0], Family::Bernstein, &mut o1),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        reduce_exact(
            Family::Bernstein,
            &[0.0; 7],
            Family::Bernstein,
            0.0,
            &mut [0.0; 7]
        ),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        reduce_exact(
            Family::Bernstein,
            &[0.0, f64::INFINITY, 0.0],
            Family::Bernstein,
            0.0,
            &mut [0.0; 2]
        ),
        Err(Error::NonFinite { .. })
    ));
    let c = Curve::bezier(&[0.0; 25]).unwrap();
    assert!(matches!(
        elevate_curve(&c, Family::Bernstein),
        Err(Error::Degree { .. })
    ));
}
