//! The admissible parameter intervals of `ballcurve::domain`, for every degree 1..=24 and both
//! families, checked against independent computations in exact arithmetic (`common`):
//!
//! - the lower ends against the sympy-derived table (n ≤ 12) and, for every degree, against a
//!   numerical search of the nonnegativity threshold over `(i, t)`;
//! - nonnegativity on a dense rational `t` grid just inside both ends (exact), and in the
//!   crate's `f64` evaluation; since every basis function is affine in the parameter,
//!   nonnegativity at both ends of `[lo + δ, 1]` implies it on the whole interval;
//! - a negative basis value (exact) just outside each finite end;
//! - nonsingularity: the exact determinant of the conversion matrix is nonzero at many
//!   rational parameters inside, and zero at the open lower end.

use ballcurve_exact::rational as common;

use ballcurve::basis::{self, Family};
use ballcurve::domain::{self, Bound, Interval, Ratio};
use common::*;
use num_bigint::BigInt;
use num_traits::{One, Pow, Zero};

const MAX_N: usize = 24;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Which {
    Alpha,
    Beta,
}

fn interval(w: Which, n: usize) -> Interval {
    match w {
        Which::Alpha => domain::alpha(n),
        Which::Beta => domain::beta(n),
    }
}

fn fam(w: Which, p: Q) -> Fam {
    match w {
        Which::Alpha => Fam::Alpha(p),
        Which::Beta => Fam::Beta(p),
    }
}

fn family(w: Which, p: f64) -> Family {
    match w {
        Which::Alpha => Family::Alpha(p),
        Which::Beta => Family::Beta(p),
    }
}

fn ratio_q(r: Ratio) -> Q {
    q(r.num, r.den as i64)
}

/// The exact lower end, if finite (and checks that it is open).
fn lower_end(w: Which, n: usize) -> Option<Q> {
    match interval(w, n).lo {
        Bound::Unbounded => None,
        Bound::Open(r) => Some(ratio_q(r)),
        Bound::Closed(r) => panic!("{w:?} n={n}: closed lower end {r}"),
    }
}

/// Degrees below which the parameter has no effect (W = S for n ≤ 3, S = B for n ≤ 2).
fn trivial(w: Which, n: usize) -> bool {
    match w {
        Which::Alpha => n <= 3,
        Which::Beta => n <= 2,
    }
}

/// Dense exact grid on [0, 1]: `k/128` plus points approaching both ends (`10⁻ᵏ`, `1 − 10⁻ᵏ`).
fn grid() -> Vec<Q> {
    let mut g: Vec<Q> = (0..=128).map(|k| q(k, 128)).collect();
    for k in 2u32..=8 {
        let e = Q::new(BigInt::one(), BigInt::from(10).pow(k));
        g.push(e.clone());
        g.push(Q::one() - e);
    }
    g
}

/// The first basis function and grid point where the value is negative (exact sign), with the
/// value, or `None` when all are `≥ 0`.
fn first_negative(polys: &[Poly], grid: &[Q]) -> Option<(usize, Q, f64)> {
    for (i, p) in polys.iter().enumerate() {
        let ip = IntPoly::new(p);
        for t in grid {
            if ip.sign_at(t) == core::cmp::Ordering::Less {
                return Some((i, t.clone(), q_to_f64(&p.eval(t))));
            }
        }
    }
    None
}

#[test]
fn upper_ends_and_unbounded_cases() {
    let one = Bound::Closed(Ratio::new(1, 1));
    for n in 1..=MAX_N {
        for w in [Which::Alpha, Which::Beta] {
            let i = interval(w, n);
            if trivial(w, n) {
                assert_eq!(i, Interval::ALL, "{w:?} n={n}");
                assert_eq!(i.lo_f64(), f64::NEG_INFINITY);
                assert_eq!(i.hi_f64(), f64::INFINITY);
                // The parameter really has no effect: the blend is the classic basis exactly.
                for p in [q(-100, 1), q(-7, 3), q(5, 2), q(1000, 1)] {
                    let base = match w {
                        Which::Alpha => classic(Kind::Wang, n),
                        Which::Beta => classic(Kind::Said, n),
                    };
                    assert_eq!(fam(w, p).polys(n), base, "{w:?} n={n}");
                }
            } else {
                assert_eq!(i.hi, one, "{w:?} n={n}: upper end");
                assert!(i.hi_closed() && !i.lo_closed(), "{w:?} n={n}");
                assert_eq!(i.hi_f64(), 1.0);
                assert!(
                    i.contains(1.0) && !i.contains(1.0 + f64::EPSILON),
                    "{w:?} n={n}"
                );
            }
        }
    }
}

/// The sympy-derived lower ends quoted in the documentation of `src/domain.rs` (n ≤ 12).
#[test]
fn lower_ends_match_the_sympy_table() {
    let alpha: [(usize, i64, u64); 9] = [
        (4, -2, 1),
        (5, -2, 1),
        (6, -2, 3),
        (7, -2, 3),
        (8, -8, 27),
        (9, -8, 27),
        (10, -8, 55),
        (11, -8, 55),
        (12, -16, 215),
    ];
    let beta: [(usize, i64, u64); 10] = [
        (3, -2, 1),
        (4, -3, 1),
        (5, -3, 2),
        (6, -2, 1),
        (7, -10, 11),
        (8, -15, 13),
        (9, -5, 7),
        (10, -7, 8),
        (11, -56, 109),
        (12, -21, 34),
    ];
    for (w, table) in [(Which::Alpha, &alpha[..]), (Which::Beta, &beta[..])] {
        for &(n, num, den) in table {
            assert_eq!(
                interval(w, n).lo,
                Bound::Open(Ratio::new(num, den)),
                "{w:?} n={n}"
            );
            let lo = interval(w, n).lo_f64();
            assert!(
                approx::relative_eq!(
                    lo,
                    num as f64 / den as f64,
                    epsilon = 0.0,
                    max_relative = 1e-16
                ),
                "{w:?} n={n}"
            );
        }
    }
}

/// Independent numerical computation of the lower end for every degree: each basis function
/// is `f = K0 + p (K1 − K0)` (α: K0 = W, K1 = S; β: K0 = S, K1 = B), so for `p < 0` it stays
/// nonnegative at `t` iff `p ≥ −K0(t) / (K1(t) − K0(t))` wherever `K1 > K0`. The lower end is
/// the supremum of that threshold over `i` and `t ∈ (0, 1)`, searched on a fine grid that
/// approaches both ends (where the β threshold attains its supremum in the limit). Likewise
/// the upper end is the infimum of `K0 / (K0 − K1)` where `K0 > K1`.
#[test]
fn lower_and_upper_ends_match_a_numerical_threshold_search() {
    let mut ts: Vec<f64> = (1..4000).map(|k| k as f64 / 4000.0).collect();
    for k in 3..=9 {
        let e = 10f64.powi(-k);
        ts.extend([e, 1.0 - e]);
    }
    for n in 1..=MAX_N {
        for w in [Which::Alpha, Which::Beta] {
            if trivial(w, n) {
                continue;
            }
            let (k0, k1) = match w {
                Which::Alpha => (wang_terms(n), said_terms(n)),
                Which::Beta => (said_terms(n), bernstein_terms(n)),
            };
            let (mut sup_lo, mut inf_hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for &t in &ts {
                for (a, b) in k0.iter().zip(&k1) {
                    let (x, y) = (a.value_f64(t), b.value_f64(t));
                    if y > x * (1.0 + 1e-12) {
                        sup_lo = sup_lo.max(-x / (y - x));
                    }
                    if x > y * (1.0 + 1e-12) {
                        inf_hi = inf_hi.min(x / (x - y));
                    }
                }
            }
            let i = interval(w, n);
            let lo = i.lo_f64();
            assert!(
                approx::relative_eq!(sup_lo, lo, epsilon = 0.0, max_relative = 1e-6),
                "{w:?} n={n}: numerical lower end {sup_lo}, domain says {lo} ({i})"
            );
            assert!(
                approx::abs_diff_eq!(inf_hi, 1.0, epsilon = 1e-6),
                "{w:?} n={n}: numerical upper end {inf_hi}"
            );
        }
    }
}

/// Exact nonnegativity on the grid at `lo + (1 − lo)·10⁻⁶` and at `1`, and the crate's `f64`
/// values there are `≥ −4(n+2) ε · scale` (rounding of values that are exactly ≥ 0).
#[test]
fn nonnegative_just_inside_both_ends() {
    let g = grid();
    let tiny = q(1, 1_000_000);
    for n in 1..=MAX_N {
        let deg = Degree::new(n);
        for w in [Which::Alpha, Which::Beta] {
            let Some(lo) = lower_end(w, n) else { continue };
            let inside = &lo + (Q::one() - &lo) * &tiny;
            for p in [inside, Q::one()] {
                let polys = deg.polys(&fam(w, p.clone()));
                if let Some((i, t, v)) = first_negative(&polys, &g) {
                    panic!("{w:?} n={n} p={p}: f_{i}({t}) = {v:e} < 0");
                }
                // The crate at the nearest double (which it must accept).
                let pf = q_to_f64(&p);
                assert!(interval(w, n).contains(pf), "{w:?} n={n}: {pf} rejected");
                let scaler = fam(w, f64_to_q(pf)).scaler(n);
                let mut out = vec![0.0; n + 1];
                for t in &g {
                    let tf = q_to_f64(t);
                    basis::eval(family(w, pf), n, tf, &mut out).expect("admissible");
                    let scale = scaler.values(tf);
                    for (k, (&o, s)) in out.iter().zip(&scale).enumerate() {
                        let bound = -4.0 * (n + 2) as f64 * f64::EPSILON * s;
                        assert!(o >= bound, "{w:?} n={n} p={pf} t={tf}: f_{k} = {o:e}");
                    }
                }
            }
        }
    }
}

/// A negative value (exact) somewhere on the grid at `lo − (1 − lo)·10⁻³` and at
/// `1 + 10⁻³`, and the crate rejects both.
#[test]
fn negative_just_outside_each_finite_end() {
    let g = grid();
    let margin = q(1, 1000);
    for n in 1..=MAX_N {
        let deg = Degree::new(n);
        for w in [Which::Alpha, Which::Beta] {
            let Some(lo) = lower_end(w, n) else { continue };
            let below = &lo - (Q::one() - &lo) * &margin;
            let above = Q::one() + &margin;
            for p in [below, above] {
                let neg = first_negative(&deg.polys(&fam(w, p.clone())), &g);
                assert!(
                    neg.is_some(),
                    "{w:?} n={n} p={p}: no negative value on the grid"
                );
                let pf = q_to_f64(&p);
                assert!(!interval(w, n).contains(pf), "{w:?} n={n}: {pf} accepted");
                let mut out = vec![0.0; n + 1];
                assert!(basis::eval(family(w, pf), n, 0.5, &mut out).is_err());
            }
        }
    }
}

/// Exact determinant of the conversion matrix: nonzero at rational parameters across the
/// interval (`lo + (1 − lo)·k/7`, `k = 1..=7`, and `lo + (1 − lo)/1000`), zero at the open
/// lower end. For the degrees where the parameter has no effect, nonzero everywhere tried.
#[test]
fn conversion_matrix_nonsingular_inside_singular_at_lower_end() {
    for n in 1..=MAX_N {
        let deg = Degree::new(n);
        for w in [Which::Alpha, Which::Beta] {
            match lower_end(w, n) {
                None => {
                    for p in [q(-50, 1), q(-1, 3), q(2, 1), q(77, 1)] {
                        let d = det(&deg.matrix(&fam(w, p.clone())));
                        assert!(!d.is_zero(), "{w:?} n={n} p={p}: singular");
                    }
                }
                Some(lo) => {
                    let width = Q::one() - &lo;
                    let mut ps: Vec<Q> = (1..=7).map(|k| &lo + &width * q(k, 7)).collect();
                    ps.push(&lo + &width * q(1, 1000));
                    for p in ps {
                        let d = det(&deg.matrix(&fam(w, p.clone())));
                        assert!(!d.is_zero(), "{w:?} n={n} p={p}: singular inside");
                    }
                    let d = det(&deg.matrix(&fam(w, lo.clone())));
                    assert!(
                        d.is_zero(),
                        "{w:?} n={n}: det at the open lower end {lo} is {} (not singular)",
                        q_to_f64(&d)
                    );
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// No singular parameter anywhere inside: det as a polynomial in the parameter, Sturm count
// ---------------------------------------------------------------------------------------------

/// `det((1 − p) K0 + p K1)` as an exact polynomial in `p`: every row of the matrix is affine
/// in `p`, so the determinant has degree ≤ n + 1; interpolated (Newton divided differences)
/// from exact determinants at `p = 0, 1, …, n + 1`, and checked at one more point.
fn det_polynomial(deg: &Degree, w: Which) -> Poly {
    let n = deg.n;
    let xs: Vec<Q> = (0..=n as i64 + 1).map(qi).collect();
    let mut c: Vec<Q> = xs
        .iter()
        .map(|x| det(&deg.matrix(&fam(w, x.clone()))))
        .collect();
    for k in 1..c.len() {
        for i in (k..c.len()).rev() {
            c[i] = (&c[i] - &c[i - 1]) / (&xs[i] - &xs[i - k]);
        }
    }
    let mut p = Poly::zero();
    for i in (0..c.len()).rev() {
        let lin = Poly::lin(&[-xs[i].clone(), Q::one()]);
        p = &(&p * &lin) + &Poly::constant(c[i].clone());
    }
    let x = q(-1, 3);
    assert_eq!(
        p.eval(&x),
        det(&deg.matrix(&fam(w, x.clone()))),
        "{w:?} n={n}: interpolation"
    );
    p
}

/// Remainder of `a` divided by `b` (exact long division).
fn rem(a: &Poly, b: &Poly) -> Poly {
    let mut r = a.clone();
    let db = b.degree();
    let lb = b.coeff(db);
    while !r.is_zero() && r.degree() >= db {
        let k = r.degree() - db;
        let f = r.coeff(r.degree()) / &lb;
        let mut sh = vec![Q::zero(); k];
        sh.push(f);
        r = &r - &(&Poly::from_coeffs(sh) * b);
    }
    r
}

/// `p` times a positive constant making its coefficients coprime integers (same signs
/// everywhere, so the Sturm sign counts are unchanged; keeps the numbers small).
fn primitive(p: &Poly) -> Poly {
    if p.is_zero() {
        return p.clone();
    }
    let cs: Vec<Q> = (0..=p.degree()).map(|k| p.coeff(k)).collect();
    let l = cs.iter().fold(BigInt::one(), |l, x| lcm(&l, x.denom()));
    let ints: Vec<BigInt> = cs.iter().map(|x| x.numer() * (&l / x.denom())).collect();
    let g = ints.iter().fold(BigInt::zero(), |g, x| gcd(&g, x));
    Poly::from_coeffs(ints.into_iter().map(|x| Q::from_integer(x / &g)).collect())
}

/// `p / (x − a)` for a root `a` (synthetic division).
fn deflate(p: &Poly, a: &Q) -> Poly {
    let d = p.degree();
    let mut out = vec![Q::zero(); d];
    let mut acc = Q::zero();
    for k in (1..=d).rev() {
        acc = acc * a + p.coeff(k);
        out[k - 1] = acc.clone();
    }
    Poly::from_coeffs(out)
}

/// Number of sign changes of the Sturm sequence at `x`.
fn sign_changes(seq: &[Poly], x: &Q) -> usize {
    let signs: Vec<bool> = seq
        .iter()
        .map(|p| p.eval(x))
        .filter(|v| !v.is_zero())
        .map(|v| v > Q::zero())
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// The determinant of the conversion matrix has the open lower end as a root and no root in
/// `(lo, 1]` (Sturm's theorem on the determinant with the factor `(p − lo)` divided out), and
/// is a nonzero constant where the parameter has no effect. Heavier than the tests above, so
/// run on every degree but with one Sturm sequence per family.
#[test]
fn no_singular_parameter_inside_the_interval() {
    for n in 1..=MAX_N {
        let deg = Degree::new(n);
        for w in [Which::Alpha, Which::Beta] {
            let mut d = det_polynomial(&deg, w);
            let Some(lo) = lower_end(w, n) else {
                assert_eq!(d.degree(), 0, "{w:?} n={n}: det depends on the parameter");
                assert!(!d.is_zero(), "{w:?} n={n}: singular");
                continue;
            };
            let mut mult = 0;
            while d.eval(&lo).is_zero() {
                d = deflate(&d, &lo);
                mult += 1;
            }
            assert!(
                mult >= 1,
                "{w:?} n={n}: det does not vanish at the lower end {lo}"
            );
            assert!(!d.eval(&Q::one()).is_zero(), "{w:?} n={n}: singular at 1");
            let mut seq = vec![primitive(&d), primitive(&d.deriv())];
            while !seq[seq.len() - 1].is_zero() {
                let k = seq.len();
                let r = rem(&seq[k - 2], &seq[k - 1]);
                seq.push(primitive(&-&r));
            }
            seq.pop();
            let roots = sign_changes(&seq, &lo) - sign_changes(&seq, &Q::one());
            assert_eq!(
                roots, 0,
                "{w:?} n={n}: det has {roots} root(s) in ({lo}, 1]"
            );
        }
    }
}

fn decimal6(r: Ratio) -> String {
    let mut s = String::new();
    r.write_decimal6(&mut s).unwrap();
    s
}

/// `Ratio::write_decimal6` (integer arithmetic on the exact end) writes what `{:.6}` of the
/// nearest `f64` writes, for every finite end of every interval, so the interval text is
/// unchanged; plus hand-computed cases: exact, rounding up, ties to even, negative zero.
#[test]
fn decimal6_matches_float_formatting_of_every_end() {
    for n in 1..=24 {
        for i in [domain::alpha(n), domain::beta(n)] {
            for b in [i.lo, i.hi] {
                if let Bound::Closed(r) | Bound::Open(r) = b {
                    assert_eq!(decimal6(r), format!("{:.6}", r.to_f64()), "{r} (n = {n})");
                }
            }
        }
    }
    let cases = [
        (-2, 3, "-0.666667"),
        (1, 8, "0.125000"),
        (7, 1, "7.000000"),
        (-1024, 675015, "-0.001517"),
        (1, 2_000_000, "0.000000"),
        (3, 2_000_000, "0.000002"),
        (5, 2_000_000, "0.000002"),
        (-1, 3_000_000, "-0.000000"),
        (2_999_999_999, 1_000_000_000, "3.000000"),
        (-19_999_995, 10_000_000, "-2.000000"),
        (i64::MIN, 1, "-9223372036854775808.000000"),
        (i64::MAX, u64::MAX, "0.500000"),
        (i64::MAX - 1, u64::MAX, "0.500000"),
    ];
    for (num, den, text) in cases {
        assert_eq!(decimal6(Ratio::new(num, den)), text, "{num}/{den}");
    }
}
