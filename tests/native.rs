//! Ball-native evaluation: agreement with the definition and with de Casteljau, exact sextic
//! references, and the documented operation counts (asserted with counting types).

use std::cell::Cell;
use std::ops::{Add, Div, Mul, Neg, Sub};

use ballcurve::algorithms::{
    deriv_native, deriv_said_ball, deriv_wang_ball, eval_classic, eval_native, eval_said_ball,
    eval_wang_ball,
};
use ballcurve::basis::{Classic, MAX_DEGREE};
use ballcurve::glam::DVec2;
use ballcurve::{convert, domain, eval, Curve, Error, Family, Point, Scalar};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, ToPrimitive, Zero};
use proptest::prelude::*;

// ---------------------------------------------------------------------------------------
// Counting types: a scalar and a one-dimensional point that count every operation.

thread_local! {
    static LERP: Cell<usize> = const { Cell::new(0) };
    static P_ADD: Cell<usize> = const { Cell::new(0) };
    static P_SUB: Cell<usize> = const { Cell::new(0) };
    static P_MUL: Cell<usize> = const { Cell::new(0) };
    static S_OPS: Cell<usize> = const { Cell::new(0) };
}

fn bump(c: &'static std::thread::LocalKey<Cell<usize>>) {
    c.with(|c| c.set(c.get() + 1));
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Counts {
    lerp: usize,
    add: usize,
    sub: usize,
    mul: usize,
    scalar: usize,
}

fn reset() {
    for c in [&LERP, &P_ADD, &P_SUB, &P_MUL, &S_OPS] {
        c.with(|c| c.set(0));
    }
}

fn counts() -> Counts {
    Counts {
        lerp: LERP.with(Cell::get),
        add: P_ADD.with(Cell::get),
        sub: P_SUB.with(Cell::get),
        mul: P_MUL.with(Cell::get),
        scalar: S_OPS.with(Cell::get),
    }
}

/// A counting scalar.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
struct Cs(f64);

macro_rules! scalar_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for Cs {
            type Output = Cs;
            fn $f(self, o: Cs) -> Cs {
                bump(&S_OPS);
                Cs(self.0 $op o.0)
            }
        }
    };
}
scalar_op!(Add, add, +);
scalar_op!(Sub, sub, -);
scalar_op!(Mul, mul, *);
scalar_op!(Div, div, /);
impl Neg for Cs {
    type Output = Cs;
    fn neg(self) -> Cs {
        bump(&S_OPS);
        Cs(-self.0)
    }
}
impl Scalar for Cs {
    const ZERO: Self = Cs(0.0);
    const ONE: Self = Cs(1.0);
    const HALF: Self = Cs(0.5);
    fn from_f64(x: f64) -> Self {
        Cs(x)
    }
    fn to_f64(self) -> f64 {
        self.0
    }
    fn is_finite(self) -> bool {
        self.0.is_finite()
    }
    fn abs(self) -> Self {
        Cs(self.0.abs())
    }
}

/// A counting one-dimensional point; `lerp_to` counts as one interpolation (its inner
/// subtraction, product and sum are not counted again).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Cp(f64);

impl Add for Cp {
    type Output = Cp;
    fn add(self, o: Cp) -> Cp {
        bump(&P_ADD);
        Cp(self.0 + o.0)
    }
}
impl Sub for Cp {
    type Output = Cp;
    fn sub(self, o: Cp) -> Cp {
        bump(&P_SUB);
        Cp(self.0 - o.0)
    }
}
impl Mul<Cs> for Cp {
    type Output = Cp;
    fn mul(self, o: Cs) -> Cp {
        bump(&P_MUL);
        Cp(self.0 * o.0)
    }
}
impl Point for Cp {
    type Scalar = Cs;
    const DIM: usize = 1;
    const ORIGIN: Self = Cp(0.0);
    fn is_finite_point(&self) -> bool {
        self.0.is_finite()
    }
    fn max_abs(&self) -> Cs {
        Cs(self.0.abs())
    }
    fn coord(&self, k: usize) -> Cs {
        Cs(if k == 0 { self.0 } else { 0.0 })
    }
    fn set_coord(&mut self, k: usize, v: Cs) {
        if k == 0 {
            self.0 = v.0;
        }
    }
    fn lerp_to(self, other: Self, t: Cs) -> Self {
        bump(&LERP);
        Cp(self.0 + (other.0 - self.0) * t.0)
    }
}

fn counting_points(n: usize) -> Vec<Cp> {
    (0..=n).map(|i| Cp(((i * 7) % 5) as f64 - 1.5)).collect()
}

fn count<R>(f: impl FnOnce() -> R) -> Counts {
    reset();
    let _ = f();
    counts()
}

/// `⌊3n/2⌋`
fn wang_lerps(n: usize) -> usize {
    3 * n / 2
}

/// `m(m+2)` for `n = 2m`, `(m+1)²` for `n = 2m+1`
fn said_lerps(n: usize) -> usize {
    let m = n / 2;
    if n % 2 == 0 {
        m * (m + 2)
    } else {
        (m + 1) * (m + 1)
    }
}

#[test]
fn operation_counts() {
    let t = Cs(0.3);
    assert_eq!(wang_lerps(6), 9);
    assert_eq!(said_lerps(6), 15);
    for n in 1..=MAX_DEGREE {
        let p = counting_points(n);
        let only_lerps = |lerp| Counts {
            lerp,
            ..Counts::default()
        };
        assert_eq!(
            count(|| eval_wang_ball(&p, t)),
            only_lerps(wang_lerps(n)),
            "n = {n}"
        );
        assert_eq!(
            count(|| eval_said_ball(&p, t)),
            only_lerps(said_lerps(n)),
            "n = {n}"
        );
        assert_eq!(
            count(|| eval::de_casteljau(&p, t)),
            only_lerps(n * (n + 1) / 2)
        );
        // Horner: n steps of acc·u + V_i·C(n,i), then ·sⁿ; scalars: s = 1 − t, u = t/s, n powers.
        let h = count(|| eval::horner(&p, t));
        assert_eq!(
            (h.lerp, h.add, h.sub, h.mul),
            (0, n, 0, 2 * n + 1),
            "n = {n}"
        );
        assert_eq!(h.scalar, n + 2, "n = {n}");
        // α native: Wang-Ball + Said-Ball + (1−α)·W + α·S; for n ≤ 3 the two bases coincide
        // and Wang-Ball alone is evaluated.
        let a = count(|| eval_native(Family::Alpha(0.5), &p, t));
        let a_expected = if n <= 3 {
            only_lerps(wang_lerps(n))
        } else {
            Counts {
                lerp: wang_lerps(n) + said_lerps(n),
                add: 1,
                mul: 2,
                ..Counts::default()
            }
        };
        assert_eq!(a, a_expected, "n = {n}");
        // β native: Said-Ball + Horner + blend; for n ≤ 2 Said-Ball alone.
        let b = count(|| eval_native(Family::Beta(0.5), &p, t));
        let b_expected = if n <= 2 {
            (said_lerps(n), 0, 0, 0)
        } else {
            (said_lerps(n), n + 1, 0, 2 * n + 3)
        };
        assert_eq!((b.lerp, b.add, b.sub, b.mul), b_expected, "n = {n}");
        // α = 0 is Wang-Ball alone, β = 1 Bézier alone (weight 0 skipped, weight 1 unscaled)
        assert_eq!(
            count(|| eval_native(Family::Alpha(0.0), &p, t)),
            only_lerps(wang_lerps(n))
        );
        // (for n ≤ 2 Said-Ball = Bernstein and the Said-Ball scheme is used)
        let b1 = if n <= 2 { only_lerps(said_lerps(n)) } else { h };
        assert_eq!(
            count(|| eval_native(Family::Beta(1.0), &p, t)),
            b1,
            "n = {n}"
        );
        // derivatives: each interpolation of (value, derivative) pairs is
        // lerp(a, b, t) and (b − a) + lerp(a', b', t)
        let per = |k| Counts {
            lerp: 2 * k,
            add: k,
            sub: k,
            mul: 0,
            scalar: 0,
        };
        assert_eq!(count(|| deriv_wang_ball(&p, t)), per(wang_lerps(n)));
        assert_eq!(count(|| deriv_said_ball(&p, t)), per(said_lerps(n)));
    }
}

// ---------------------------------------------------------------------------------------
// Agreement with the definition (basis sum) and with de Casteljau on the Bézier form.

fn size(p: &[DVec2]) -> f64 {
    p.iter().map(|q| q.abs().max_element()).fold(0.0, f64::max)
}

fn bezier_of(family: Family, p: &[DVec2]) -> Vec<DVec2> {
    let mut v = vec![DVec2::ZERO; p.len()];
    convert::to_bezier(family, p, &mut v).unwrap();
    v
}

/// A parameter inside the admissible interval of degree `n` (bounded to `[−1, 1]`), from
/// `u ∈ [0, 1]`.
fn param_in(interval: domain::Interval, u: f64) -> f64 {
    let lo = interval.lo_f64().max(-1.0);
    let lo = lo + 1e-6 * (1.0 - lo);
    let x = lo + (1.0 - lo) * u;
    assert!(interval.contains(x));
    x
}

fn points_strategy() -> impl Strategy<Value = Vec<DVec2>> {
    (1usize..=MAX_DEGREE).prop_flat_map(|n| {
        prop::collection::vec((-100.0f64..100.0, -100.0f64..100.0), n + 1)
            .prop_map(|v| v.into_iter().map(|(x, y)| DVec2::new(x, y)).collect())
    })
}

fn check_close(a: DVec2, b: DVec2, scale: f64, what: &str) -> Result<(), TestCaseError> {
    let tol = 1e-13 * scale.max(f64::MIN_POSITIVE);
    prop_assert!(
        approx::abs_diff_eq!(a, b, epsilon = tol),
        "{what}: {a} vs {b}, diff {} > {tol}",
        (a - b).abs().max_element()
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn native_agrees_with_basis_sum_and_de_casteljau(
        p in points_strategy(), t in 0.0f64..=1.0, ua in 0.0f64..=1.0, ub in 0.0f64..=1.0,
    ) {
        let n = p.len() - 1;
        let sz = size(&p);
        let families = [
            Family::WangBall,
            Family::SaidBall,
            Family::Bernstein,
            Family::Alpha(param_in(domain::alpha(n), ua)),
            Family::Beta(param_in(domain::beta(n), ub)),
        ];
        for f in families {
            let native = eval_native(f, &p, t).unwrap();
            let sum = eval::basis_sum(f, &p, t).unwrap();
            let dc = eval::de_casteljau(&bezier_of(f, &p), t).unwrap();
            check_close(native, sum, sz, &format!("{f:?} n={n} native vs basis sum"))?;
            check_close(native, dc, sz, &format!("{f:?} n={n} native vs de Casteljau"))?;
        }
        let w = eval_wang_ball(&p, t).unwrap();
        check_close(w, eval::basis_sum(Family::WangBall, &p, t).unwrap(), sz, "wang")?;
        let s = eval_said_ball(&p, t).unwrap();
        check_close(s, eval::basis_sum(Family::SaidBall, &p, t).unwrap(), sz, "said")?;
        prop_assert_eq!(eval_classic(Classic::WangBall, &p, t).unwrap(), w);
        // Curve::eval of a Wang-Ball curve takes the native path
        prop_assert_eq!(Curve::wang_ball(&p).unwrap().eval(t), w);
        prop_assert_eq!(eval_classic(Classic::SaidBall, &p, t).unwrap(), s);
    }

    #[test]
    fn native_derivatives_agree_with_bezier_hodograph(
        p in points_strategy(), t in 0.0f64..=1.0, ua in 0.0f64..=1.0, ub in 0.0f64..=1.0,
    ) {
        let n = p.len() - 1;
        // derivatives are up to 2n·size; compare relative to that
        let sz = 2.0 * n as f64 * size(&p);
        let (wv, wd) = deriv_wang_ball(&p, t).unwrap();
        let (sv, sd) = deriv_said_ball(&p, t).unwrap();
        prop_assert_eq!(wv, eval_wang_ball(&p, t).unwrap());
        prop_assert_eq!(sv, eval_said_ball(&p, t).unwrap());
        let wb = bezier_of(Family::WangBall, &p);
        let sb = bezier_of(Family::SaidBall, &p);
        check_close(wd, eval::horner_deriv(&wb, t).unwrap(), sz, "wang deriv")?;
        check_close(sd, eval::horner_deriv(&sb, t).unwrap(), sz, "said deriv")?;
        for f in [
            Family::Alpha(param_in(domain::alpha(n), ua)),
            Family::Beta(param_in(domain::beta(n), ub)),
        ] {
            let d = deriv_native(f, &p, t).unwrap();
            check_close(d, eval::horner_deriv(&bezier_of(f, &p), t).unwrap(), sz, "deriv")?;
        }
    }
}

// ---------------------------------------------------------------------------------------
// Exact sextic references: the paper's polynomials typed here, evaluated in rationals.

type Q = BigRational;

fn q(num: i64, den: i64) -> Q {
    Q::new(BigInt::from(num), BigInt::from(den))
}

fn pw(x: &Q, k: u32) -> Q {
    (0..k).fold(Q::one(), |acc, _| acc * x)
}

/// Sextic Wang-Ball (SPEC §1): s², 2ts³, 4t²s⁴, 8t³s³, 4t⁴s², 2t³s, t².
fn wang6(t: &Q) -> [Q; 7] {
    let s = Q::one() - t;
    [
        pw(&s, 2),
        q(2, 1) * t * pw(&s, 3),
        q(4, 1) * pw(t, 2) * pw(&s, 4),
        q(8, 1) * pw(t, 3) * pw(&s, 3),
        q(4, 1) * pw(t, 4) * pw(&s, 2),
        q(2, 1) * pw(t, 3) * &s,
        pw(t, 2),
    ]
}

/// Sextic Said-Ball: s⁴, 4ts⁴, 10t²s⁴, 20t³s³, 10t⁴s², 4t⁴s, t⁴.
fn said6(t: &Q) -> [Q; 7] {
    let s = Q::one() - t;
    [
        pw(&s, 4),
        q(4, 1) * t * pw(&s, 4),
        q(10, 1) * pw(t, 2) * pw(&s, 4),
        q(20, 1) * pw(t, 3) * pw(&s, 3),
        q(10, 1) * pw(t, 4) * pw(&s, 2),
        q(4, 1) * pw(t, 4) * &s,
        pw(t, 4),
    ]
}

/// Sextic Bernstein.
fn bern6(t: &Q) -> [Q; 7] {
    let s = Q::one() - t;
    let c = [1, 6, 15, 20, 15, 6, 1];
    std::array::from_fn(|i| q(c[i], 1) * pw(t, i as u32) * pw(&s, 6 - i as u32))
}

/// Paper Definition 1 (corrected, SPEC §2).
fn alpha6(a: &Q, t: &Q) -> [Q; 7] {
    let s = Q::one() - t;
    let one = Q::one();
    let two = q(2, 1);
    [
        (&one - &two * a * t + a * t * t) * pw(&s, 2),
        (&two + &two * a - q(4, 1) * a * t) * t * pw(&s, 3),
        (q(4, 1) + q(6, 1) * a) * pw(t, 2) * pw(&s, 4),
        (q(8, 1) + q(12, 1) * a) * pw(t, 3) * pw(&s, 3),
        (q(4, 1) + q(6, 1) * a) * pw(t, 4) * pw(&s, 2),
        (&two - &two * a + q(4, 1) * a * t) * pw(t, 3) * &s,
        (&one - a + a * t * t) * pw(t, 2),
    ]
}

/// Paper Definition 3 (SPEC §3).
fn beta6(b: &Q, t: &Q) -> [Q; 7] {
    let s = Q::one() - t;
    let one = Q::one();
    [
        (&one - q(2, 1) * b * t + b * t * t) * pw(&s, 4),
        (q(4, 1) + q(2, 1) * b - q(6, 1) * b * t) * t * pw(&s, 4),
        (q(10, 1) + q(5, 1) * b) * pw(t, 2) * pw(&s, 4),
        q(20, 1) * pw(t, 3) * pw(&s, 3),
        (q(10, 1) + q(5, 1) * b) * pw(t, 4) * pw(&s, 2),
        (q(4, 1) - q(4, 1) * b + q(6, 1) * b * t) * pw(t, 4) * &s,
        (&one - b + b * t * t) * pw(t, 4),
    ]
}

fn dot(f: &[Q; 7], p: &[i64; 7]) -> Q {
    f.iter()
        .zip(p)
        .fold(Q::zero(), |acc, (fi, pi)| acc + fi * q(*pi, 1))
}

fn to_f64(x: &Q) -> f64 {
    x.to_f64().unwrap()
}

#[test]
fn sextic_exact_references() {
    let pts: [[i64; 7]; 3] = [
        [0, 3, -1, 2, 5, 1, 4],
        [10, -20, 35, -7, 12, 40, -3],
        [1, 1, 1, 1, 1, 1, 1],
    ];
    // dyadic t and parameters: exactly representable, so the reference is the exact value
    let ts = [(0, 1), (1, 8), (3, 8), (1, 2), (5, 8), (13, 16), (1, 1)];
    let alphas = [(0, 1), (1, 4), (1, 2), (1, 1), (-1, 2), (-5, 8)];
    let betas = [(0, 1), (1, 4), (3, 4), (1, 1), (-1, 1), (-15, 8)];
    for p in &pts {
        let pf = p.map(|x| x as f64);
        let scale = pf.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let tol = 4e-16 * scale * 8.0;
        for &(tn, td) in &ts {
            let tq = q(tn, td);
            let t = tn as f64 / td as f64;
            let close = |got: f64, exact: &Q, what: &str| {
                let e = to_f64(exact);
                assert!(
                    approx::abs_diff_eq!(got, e, epsilon = tol),
                    "{what} t={t}: {got} vs {e}"
                );
            };
            close(
                eval_wang_ball(&pf, t).unwrap(),
                &dot(&wang6(&tq), p),
                "wang",
            );
            close(
                eval_said_ball(&pf, t).unwrap(),
                &dot(&said6(&tq), p),
                "said",
            );
            close(
                eval_classic(Classic::Bernstein, &pf, t).unwrap(),
                &dot(&bern6(&tq), p),
                "bernstein",
            );
            for &(an, ad) in &alphas {
                let a = an as f64 / ad as f64;
                let exact = dot(&alpha6(&q(an, ad), &tq), p);
                close(
                    eval_native(Family::Alpha(a), &pf, t).unwrap(),
                    &exact,
                    "alpha",
                );
            }
            for &(bn, bd) in &betas {
                let b = bn as f64 / bd as f64;
                let exact = dot(&beta6(&q(bn, bd), &tq), p);
                close(
                    eval_native(Family::Beta(b), &pf, t).unwrap(),
                    &exact,
                    "beta",
                );
            }
        }
    }
}

#[test]
fn sextic_exact_derivatives() {
    // Exact derivative references: the 7-point central difference is exact for polynomials
    // of degree ≤ 6, evaluated in rationals on the typed sextic bases.
    let p = [10i64, -20, 35, -7, 12, 40, -3];
    let pf = p.map(|x| x as f64);
    for &(tn, td) in &[(0, 1), (1, 4), (1, 2), (7, 8), (1, 1)] {
        let t0 = q(tn, td);
        let t = tn as f64 / td as f64;
        for (family, basis) in [
            (Family::WangBall, wang6 as fn(&Q) -> [Q; 7]),
            (Family::SaidBall, said6),
        ] {
            // g(h) = Σ P_i f_i(t0 + h) is a degree-6 polynomial in h; g'(0) from its values
            // at h = 0, ±1, ±2, ±3 by the exact 7-point central-difference formula.
            let g = |h: i64| dot(&basis(&(&t0 + q(h, 1))), &p);
            let d =
                (q(45, 1) * (g(1) - g(-1)) - q(9, 1) * (g(2) - g(-2)) + (g(3) - g(-3))) / q(60, 1);
            let got = match family {
                Family::WangBall => deriv_wang_ball(&pf, t).unwrap().1,
                _ => deriv_said_ball(&pf, t).unwrap().1,
            };
            let e = to_f64(&d);
            assert!(
                approx::abs_diff_eq!(got, e, epsilon = 1e-13 * 40.0 * 12.0),
                "{family:?} t={t}: {got} vs {e}"
            );
        }
    }
}

#[test]
fn bad_input_is_an_error() {
    let empty: [f64; 0] = [];
    assert!(matches!(
        eval_wang_ball(&empty, 0.5),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        eval_said_ball(&[1.0], 0.5),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        deriv_wang_ball(&[1.0; 26], 0.5),
        Err(Error::Degree { .. })
    ));
    assert!(matches!(
        deriv_said_ball(&empty, 0.5),
        Err(Error::Length { .. })
    ));
    assert!(matches!(
        eval_native(Family::Alpha(2.0), &[0.0; 7], 0.5),
        Err(Error::Parameter { .. })
    ));
    assert!(matches!(
        deriv_native(Family::Beta(f64::NAN), &[0.0; 7], 0.5),
        Err(Error::Parameter { .. })
    ));
    assert!(matches!(
        eval_classic(Classic::Bernstein, &[0.0; 30], 0.5),
        Err(Error::Degree { .. })
    ));
}
