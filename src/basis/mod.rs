//! Basis functions of degree `n`: the three classic bases and the two shape-parameter families.
//!
//! Every classic basis function is a single monomial in `t` and `s = 1 − t`,
//! `f_i(t) = c · t^a · s^b` ([`Monomial`]), so values, derivatives and Bernstein coefficients
//! are computed by one formula each ([`Monomial::value`], [`Monomial::bernstein_coefficient`])
//! for all three bases:
//!
//! | basis | lower half `f_i` | module |
//! |---|---|---|
//! | Bernstein | `C(n,i) t^i s^(n−i)` | [`bernstein`](mod@bernstein) |
//! | Said-Ball | `C(m+i,i) t^i s^(m+1)`, `i ≤ ⌈n/2⌉−1`; even-n middle `C(n,m) t^m s^m` | [`said_ball`](mod@said_ball) |
//! | Wang-Ball | `(2t)^i s^(i+2)`, `i ≤ m−1`; middle `(2t)^m s^⌈n/2⌉` | [`wang_ball`](mod@wang_ball) |
//!
//! (`m = ⌊n/2⌋`; upper halves by the symmetry `f_{n−i}(t) = f_i(1 − t)`.)
//! The families of the paper are blends ([`Family::blend`]):
//! `α`-family `b_i = (1 − α) W_i + α S_i`, `β`-family `c_i = (1 − β) S_i + β B_i`.

pub mod bernstein;
mod family;
pub mod said_ball;
mod sextic;
pub mod wang_ball;

pub use family::{Classic, Family};
pub use sextic::{AlphaBasis, BetaBasis};

use crate::error::{check_len, Error};
use crate::point::Scalar;

/// Smallest supported degree.
pub const MIN_DEGREE: usize = 1;
/// Largest supported degree of the runtime-degree API (basis functions, [`crate::Curve`]).
pub const MAX_DEGREE: usize = 24;
/// `MAX_DEGREE + 1`: capacity of fixed-size buffers.
pub const MAX_POINTS: usize = MAX_DEGREE + 1;

/// Checks `MIN_DEGREE ≤ n ≤ MAX_DEGREE`.
#[inline]
pub fn check_degree(n: usize) -> Result<(), Error> {
    if (MIN_DEGREE..=MAX_DEGREE).contains(&n) {
        Ok(())
    } else {
        Err(Error::Degree {
            degree: n,
            min: MIN_DEGREE,
            max: MAX_DEGREE,
        })
    }
}

/// One classic basis function `coeff · t^t_pow · s^s_pow`, `s = 1 − t`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Monomial {
    /// The integer coefficient `c`.
    pub coeff: u64,
    /// Power of `t`.
    pub t_pow: usize,
    /// Power of `s = 1 − t`.
    pub s_pow: usize,
}

impl Monomial {
    /// The zero function `0 · t⁰ s⁰`: what the `term` functions return for an index above
    /// the degree or a degree above [`MAX_DEGREE`] (instead of panicking).
    pub const ZERO: Monomial = Monomial {
        coeff: 0,
        t_pow: 0,
        s_pow: 0,
    };

    /// The mirror image `f(1 − t)`: swaps the powers of `t` and `s`.
    #[inline]
    pub const fn mirror(self) -> Monomial {
        Monomial {
            coeff: self.coeff,
            t_pow: self.s_pow,
            s_pow: self.t_pow,
        }
    }

    /// `c · t^a · s^b` from tables of powers `tp[k] = t^k`, `sp[k] = s^k`
    /// (NaN if a table is too short).
    #[inline(always)]
    pub fn value<S: Scalar>(self, tp: &[S], sp: &[S]) -> S {
        self.value_with(self.coeff as f64, tp, sp)
    }

    /// `c · t^a · s^b` with the coefficient `c` given instead of `self.coeff`.
    #[inline(always)]
    pub(crate) fn value_with<S: Scalar>(self, c: f64, tp: &[S], sp: &[S]) -> S {
        match (tp.get(self.t_pow), sp.get(self.s_pow)) {
            (Some(&x), Some(&y)) => S::from_f64(c) * x * y,
            _ => S::from_f64(f64::NAN),
        }
    }

    /// Derivative `c · (a t^(a−1) s^b − b t^a s^(b−1))` from tables of powers
    /// (NaN if a table is too short).
    #[inline(always)]
    pub fn derivative<S: Scalar>(self, tp: &[S], sp: &[S]) -> S {
        self.derivative_with(self.coeff as f64, tp, sp)
    }

    /// The derivative with the coefficient `c` given instead of `self.coeff`.
    #[inline(always)]
    pub(crate) fn derivative_with<S: Scalar>(self, c: f64, tp: &[S], sp: &[S]) -> S {
        if self.t_pow >= tp.len() || self.s_pow >= sp.len() {
            return S::from_f64(f64::NAN);
        }
        let mut d = S::ZERO;
        if self.t_pow > 0 {
            d = d + S::from_f64(self.t_pow as f64) * tp[self.t_pow - 1] * sp[self.s_pow];
        }
        if self.s_pow > 0 {
            d = d - S::from_f64(self.s_pow as f64) * tp[self.t_pow] * sp[self.s_pow - 1];
        }
        S::from_f64(c) * d
    }

    /// Coefficient of the degree-`n` Bernstein polynomial `B_j` in this monomial
    /// (`a + b ≤ n`): multiplying by `(t + s)^(n−a−b)` gives
    /// `c · t^a s^b = Σ_k c·C(n−a−b, k) / C(n, a+k) · B_{a+k}`, so the coefficient of `B_j` is
    /// `c · C(n−a−b, j−a) / C(n, j)` for `a ≤ j ≤ n − b`, else 0.
    ///
    /// Numerator and denominator are exact integers, so the result is correctly rounded.
    /// NaN for `n >` [`MAX_DEGREE`] (where the integers could overflow).
    #[inline]
    pub fn bernstein_coefficient(self, n: usize, j: usize) -> f64 {
        if n > MAX_DEGREE {
            return f64::NAN;
        }
        self.bernstein_numerator(n, j) as f64 / crate::math::binomial(n, j) as f64
    }

    /// The exact numerator `c · C(n−a−b, j−a)` of [`Monomial::bernstein_coefficient`] over
    /// the common denominator `C(n, j)` (0 outside `a ≤ j ≤ n − b`; `n ≤ 24` assumed).
    #[inline]
    pub(crate) fn bernstein_numerator(self, n: usize, j: usize) -> u64 {
        let k = self.t_pow.saturating_add(self.s_pow);
        if j < self.t_pow || j.saturating_add(self.s_pow) > n || k > n {
            return 0;
        }
        self.coeff * crate::math::binomial(n - k, j - self.t_pow)
    }
}

/// Tables `tp[k] = t^k`, `sp[k] = (1 − t)^k` for `k ≤ n`.
#[inline(always)]
pub(crate) fn powers<S: Scalar>(n: usize, t: S) -> ([S; MAX_POINTS + 1], [S; MAX_POINTS + 1]) {
    let s = S::ONE - t;
    let mut tp = [S::ONE; MAX_POINTS + 1];
    let mut sp = [S::ONE; MAX_POINTS + 1];
    for k in 1..=n.min(MAX_POINTS) {
        tp[k] = tp[k - 1] * t;
        sp[k] = sp[k - 1] * s;
    }
    (tp, sp)
}

/// Values of all `n + 1` functions of `family` at `t`, written to `out` (`out.len() == n + 1`).
///
/// Validates the degree, the length and the family's parameter; `t` may be any number
/// (outside `[0, 1]` the polynomials are extrapolated, NaN gives NaN).
///
/// ```
/// use ballcurve::basis::{self, Family};
/// let mut out = [0.0; 7];
/// basis::eval(Family::Alpha(1.0), 6, 0.5, &mut out)?;      // α = 1: Said-Ball
/// assert_eq!(out[3], 20.0 / 64.0);                           // S_3 = 20 t³ s³
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval<S: Scalar>(family: Family, n: usize, t: S, out: &mut [S]) -> Result<(), Error> {
    family.validate(n)?;
    check_len("out", n + 1, out.len())?;
    family.eval_unchecked(n, t, out);
    Ok(())
}

/// First derivatives `f_i'(t)` of all `n + 1` functions of `family`, written to `out`.
///
/// ```
/// use ballcurve::basis::{self, Family};
/// let mut d = [0.0; 7];
/// basis::deriv(Family::Alpha(0.5), 6, 0.0, &mut d)?;
/// assert_eq!(d[0], -(2.0 * 0.5 + 2.0));                      // b0'(0) = −(2α + 2)
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn deriv<S: Scalar>(family: Family, n: usize, t: S, out: &mut [S]) -> Result<(), Error> {
    family.validate(n)?;
    check_len("out", n + 1, out.len())?;
    family.deriv_unchecked(n, t, out);
    Ok(())
}

/// Bernstein basis `B_i(t) = C(n,i) t^i (1−t)^(n−i)` of degree `n` at `t`.
///
/// ```
/// let mut out = [0.0; 3];
/// ballcurve::basis::bernstein(2, 0.5, &mut out)?;
/// assert_eq!(out, [0.25, 0.5, 0.25]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn bernstein<S: Scalar>(n: usize, t: S, out: &mut [S]) -> Result<(), Error> {
    eval(Family::Bernstein, n, t, out)
}

/// Said-Ball basis of degree `n` at `t` (lower half `C(m+i,i) t^i (1−t)^(m+1)`).
///
/// ```
/// let mut out = [0.0; 7];
/// ballcurve::basis::said_ball(6, 0.5, &mut out)?;
/// assert_eq!(out[0], 1.0 / 16.0);                            // S_0 = s⁴
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn said_ball<S: Scalar>(n: usize, t: S, out: &mut [S]) -> Result<(), Error> {
    eval(Family::SaidBall, n, t, out)
}

/// Wang-Ball basis of degree `n` at `t` (lower half `(2t)^i (1−t)^(i+2)`).
///
/// ```
/// let mut out = [0.0; 7];
/// ballcurve::basis::wang_ball(6, 0.5, &mut out)?;
/// assert_eq!(out[0], 0.25);                                  // W_0 = s²
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn wang_ball<S: Scalar>(n: usize, t: S, out: &mut [S]) -> Result<(), Error> {
    eval(Family::WangBall, n, t, out)
}

/// α-family `b_i = (1 − α) W_i + α S_i` of degree `n` (paper Definition 1 for `n = 6`).
///
/// `α` must lie in [`crate::domain::alpha`]`(n)`, e.g. `(−2/3, 1]` for `n = 6`.
///
/// ```
/// let mut out = [0.0; 7];
/// ballcurve::basis::alpha(6, 0.0, 0.5, &mut out)?;           // α = 0: Wang-Ball
/// assert_eq!(out[0], 0.25);
/// assert!(ballcurve::basis::alpha(6, 2.0, 0.5, &mut out).is_err());
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn alpha<S: Scalar>(n: usize, alpha: f64, t: S, out: &mut [S]) -> Result<(), Error> {
    eval(Family::Alpha(alpha), n, t, out)
}

/// β-family `c_i = (1 − β) S_i + β B_i` of degree `n` (paper Definition 3 for `n = 6`).
///
/// `β` must lie in [`crate::domain::beta`]`(n)`, e.g. `(−2, 1]` for `n = 6`.
///
/// ```
/// let mut out = [0.0; 7];
/// ballcurve::basis::beta(6, 1.0, 0.5, &mut out)?;            // β = 1: Bernstein
/// assert_eq!(out[3], 20.0 / 64.0);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn beta<S: Scalar>(n: usize, beta: f64, t: S, out: &mut [S]) -> Result<(), Error> {
    eval(Family::Beta(beta), n, t, out)
}

/// The Bernstein conversion matrix of `family` at degree `n`, row-major into `out`
/// (`out.len() == (n+1)²`): `out[i*(n+1) + j]` is the coefficient of `B_j` in basis function
/// `i`, so `f = M·B`. For `n = 6` this is the paper's `M(α)` (eq. 3) or `N(β)` (eq. 11).
///
/// Computed from the closed form [`Monomial::bernstein_coefficient`] blended by
/// [`Family::blend`]; no tables.
///
/// ```
/// let mut m = [0.0; 49];
/// ballcurve::basis::bernstein_matrix(ballcurve::basis::Family::Beta(0.0), 6, &mut m)?;
/// assert_eq!(m[1 * 7 + 1], 4.0 / 6.0);                       // N(0)[1][1] = (4 + 2β)/6
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn bernstein_matrix(family: Family, n: usize, out: &mut [f64]) -> Result<(), Error> {
    family.validate(n)?;
    check_len("out", (n + 1) * (n + 1), out.len())?;
    for i in 0..=n {
        for j in 0..=n {
            out[i * (n + 1) + j] = family.bernstein_entry(n, i, j);
        }
    }
    Ok(())
}
