use super::{bernstein, check_degree, powers, said_ball, wang_ball, Monomial, MAX_DEGREE};
use crate::accurate::eft::{two_prod, two_sum};
use crate::domain;
use crate::error::Error;
use crate::point::Scalar;

/// One of the three classic bases.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Classic {
    /// Bernstein (Bézier curves).
    Bernstein,
    /// Said-Ball.
    SaidBall,
    /// Wang-Ball.
    WangBall,
}

impl Classic {
    /// Basis function `i` of degree `n` (`i ≤ n ≤ 24`) as a monomial `c t^a s^b`
    /// ([`Monomial::ZERO`] out of range).
    #[inline]
    pub const fn term(self, n: usize, i: usize) -> Monomial {
        match self {
            Classic::Bernstein => bernstein::term(n, i),
            Classic::SaidBall => said_ball::term(n, i),
            Classic::WangBall => wang_ball::term(n, i),
        }
    }

    /// Whether `self` and `other` are the same basis at degree `n` (Wang-Ball = Said-Ball for
    /// `n ≤ 3`, Said-Ball = Bernstein for `n ≤ 2`): then every blend of the two is that basis.
    #[inline]
    pub(crate) fn coincides(self, other: Classic, n: usize) -> bool {
        (0..=n).all(|i| self.term(n, i) == other.term(n, i))
    }
}

/// A basis family of any degree: a classic basis or one of the paper's shape-parameter
/// families, generalised to degree `n` (SPEC §6).
///
/// - `Alpha(α)`: `b_i = (1 − α) W_i + α S_i`; `α = 0` Wang-Ball, `α = 1` Said-Ball.
/// - `Beta(β)`: `c_i = (1 − β) S_i + β B_i`; `β = 0` Said-Ball, `β = 1` Bernstein.
///
/// The parameter must lie in [`domain::alpha`]`(n)` / [`domain::beta`]`(n)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Family {
    /// Bernstein basis (Bézier curves).
    Bernstein,
    /// Said-Ball basis.
    SaidBall,
    /// Wang-Ball basis.
    WangBall,
    /// The α-B family `(1 − α) W + α S` (paper §2).
    Alpha(f64),
    /// The β-B family `(1 − β) S + β B` (paper §3).
    Beta(f64),
}

impl From<Classic> for Family {
    /// The classic basis as a family without a shape parameter.
    #[inline]
    fn from(k: Classic) -> Family {
        match k {
            Classic::Bernstein => Family::Bernstein,
            Classic::SaidBall => Family::SaidBall,
            Classic::WangBall => Family::WangBall,
        }
    }
}

impl Family {
    /// The family as a blend `w₀·K₀ + w₁·K₁` of classic bases: this is the one place where the
    /// paper's families are defined (`b = (1−α)W + αS`, `c = (1−β)S + βB`).
    #[inline]
    pub fn blend(self) -> [(f64, Classic); 2] {
        match self {
            Family::Bernstein => [(1.0, Classic::Bernstein), (0.0, Classic::Bernstein)],
            Family::SaidBall => [(1.0, Classic::SaidBall), (0.0, Classic::SaidBall)],
            Family::WangBall => [(1.0, Classic::WangBall), (0.0, Classic::WangBall)],
            Family::Alpha(a) => [(1.0 - a, Classic::WangBall), (a, Classic::SaidBall)],
            Family::Beta(b) => [(1.0 - b, Classic::SaidBall), (b, Classic::Bernstein)],
        }
    }

    /// The shape parameter, if the family has one.
    #[inline]
    pub fn parameter(self) -> Option<f64> {
        match self {
            Family::Alpha(a) => Some(a),
            Family::Beta(b) => Some(b),
            _ => None,
        }
    }

    /// A short name: `"bernstein"`, `"said-ball"`, `"wang-ball"`, `"alpha"`, `"beta"`.
    pub fn name(self) -> &'static str {
        match self {
            Family::Bernstein => "bernstein",
            Family::SaidBall => "said-ball",
            Family::WangBall => "wang-ball",
            Family::Alpha(_) => "alpha",
            Family::Beta(_) => "beta",
        }
    }

    /// The same family with a new shape parameter (classic families are returned unchanged).
    #[inline]
    pub fn with_parameter(self, p: f64) -> Family {
        match self {
            Family::Alpha(_) => Family::Alpha(p),
            Family::Beta(_) => Family::Beta(p),
            f => f,
        }
    }

    /// Checks the degree (`1..=24`) and the parameter against its admissible interval.
    pub fn validate(self, n: usize) -> Result<(), Error> {
        check_degree(n)?;
        match self {
            Family::Alpha(a) => domain::check("alpha", a, n, domain::alpha(n)),
            Family::Beta(b) => domain::check("beta", b, n, domain::beta(n)),
            _ => Ok(()),
        }
    }

    /// Coefficient of `B_j` in basis function `i` of degree `n`: the blend of the classic
    /// closed forms ([`Monomial::bernstein_coefficient`]). No validation of the parameter;
    /// NaN for `n > 24`, `i > n` or `j > n`.
    ///
    /// Where both blended functions are the same monomial (e.g. Wang-Ball = Said-Ball for
    /// `n ≤ 3`, or the middle Said-Ball and Bernstein functions) the blend is that monomial
    /// itself (the weights sum to 1), so the parameter cannot spoil it by rounding.
    /// Otherwise `(a0 + p (a1 − a0)) / C(n, j)` with the exact integer numerators `a0, a1` of
    /// the two closed forms and the parameter `p`, evaluated with error-free transformations:
    /// every entry is within about 1 ulp of the exact value for the given `p`, also where the
    /// blend cancels near the lower end of the admissible interval.
    #[inline]
    pub fn bernstein_entry(self, n: usize, i: usize, j: usize) -> f64 {
        if n > MAX_DEGREE || i > n || j > n {
            return f64::NAN;
        }
        let [a, b, c] = self.bernstein_numerator_parts(n, i, j);
        let (sum, sum_err) = two_sum(a, b);
        (sum + (sum_err + c)) / crate::math::binomial(n, j) as f64
    }

    /// The exact numerator of [`Family::bernstein_entry`] over `C(n, j)`, as three doubles
    /// whose exact sum it is (`n ≤ 24`, `i, j ≤ n` assumed).
    ///
    /// Where both blended functions are the same monomial, or the second has weight 0, it is
    /// the integer numerator `a0` of the first (`[a0, 0, 0]`). Otherwise, with the exact
    /// integer numerators `a0, a1` of the two closed forms (sharing the denominator `C(n, j)`)
    /// and the parameter `p = w1` (`w0 = 1 − p`), the numerator is `a0 + p (a1 − a0)`:
    /// `a1 − a0` is an exact integer and `p (a1 − a0) = prod + prod_err` exactly (TwoProd),
    /// so the parts are `[a0, prod, prod_err]`.
    #[inline]
    pub(crate) fn bernstein_numerator_parts(self, n: usize, i: usize, j: usize) -> [f64; 3] {
        let [(_, k0), (w1, k1)] = self.blend();
        let (m0, m1) = (k0.term(n, i), k1.term(n, i));
        let a0 = m0.bernstein_numerator(n, j) as f64;
        if m0 == m1 || w1 == 0.0 {
            return [a0, 0.0, 0.0];
        }
        blend_parts(a0, m1.bernstein_numerator(n, j) as f64, w1)
    }

    /// Values of the `n + 1` functions at `t` into `out[..=n]`. No validation of the
    /// parameter; `out.len() > n` expected (a shorter `out` is filled as far as it goes);
    /// NaN for `n > 24`.
    ///
    /// How each blend `w0·f + w1·g` (`w0 = 1 − p`, `w1 = p`) is evaluated:
    /// - `f` and `g` the same monomial, or `p = 0`: just `f` (the weights sum to 1). E.g. for
    ///   `n ≤ 3` every finite `α` is admissible and gives Wang-Ball values exactly, even for
    ///   `|α| ~ 1e300` where `(1 − α)·W + α·W` would round to 0.
    /// - the same powers `tᵃsᵇ` with coefficients `c0, c1` (e.g. sextic `b2 = (4 + 6α) t²s⁴`,
    ///   and in general the functions that vanish at the lower end of the interval): one
    ///   monomial with the coefficient `c0 + p (c1 − c0)` computed with error-free
    ///   transformations, so the value stays accurate to a few ulps where the blend cancels.
    /// - otherwise `w0·f + w1·g`.
    #[inline]
    pub fn eval_unchecked<S: Scalar>(self, n: usize, t: S, out: &mut [S]) {
        self.blend_into(n, t, out, Monomial::value_with);
    }

    /// Derivatives of the `n + 1` functions at `t` into `out[..=n]`, evaluated like
    /// [`Family::eval_unchecked`]. No validation of the parameter; NaN for `n > 24`.
    #[inline]
    pub fn deriv_unchecked<S: Scalar>(self, n: usize, t: S, out: &mut [S]) {
        self.blend_into(n, t, out, Monomial::derivative_with);
    }

    /// The blend of [`Family::eval_unchecked`] for `f` = value or derivative of a monomial
    /// with a given coefficient.
    #[inline(always)]
    fn blend_into<S: Scalar>(
        self,
        n: usize,
        t: S,
        out: &mut [S],
        f: fn(Monomial, f64, &[S], &[S]) -> S,
    ) {
        if n > MAX_DEGREE {
            out.iter_mut()
                .take(n.saturating_add(1))
                .for_each(|o| *o = S::from_f64(f64::NAN));
            return;
        }
        let (tp, sp) = powers(n, t);
        let [(w0f, k0), (p, k1)] = self.blend();
        let (w0, w1) = (S::from_f64(w0f), S::from_f64(p));
        for (i, o) in out.iter_mut().enumerate().take(n + 1) {
            let (m0, m1) = (k0.term(n, i), k1.term(n, i));
            let (c0, c1) = (m0.coeff as f64, m1.coeff as f64);
            *o = if m0 == m1 || p == 0.0 {
                f(m0, c0, &tp, &sp)
            } else if (m0.t_pow, m0.s_pow) == (m1.t_pow, m1.s_pow) {
                f(m0, blend_exact(c0, c1, p), &tp, &sp)
            } else {
                w0 * f(m0, c0, &tp, &sp) + w1 * f(m1, c1, &tp, &sp)
            };
        }
    }
}

/// `a0 + p (a1 − a0)` for integers `a0, a1 < 2^53` (so `a1 − a0` is exact), with the product
/// and the sum made error-free (Dekker, Knuth): within about 1 ulp of the exact value even
/// when it cancels. `= a0` for `p = 0` and `= a1` for `p = 1`, exactly.
#[inline]
fn blend_exact(a0: f64, a1: f64, p: f64) -> f64 {
    let [a, prod, prod_err] = blend_parts(a0, a1, p);
    let (sum, sum_err) = two_sum(a, prod);
    sum + (sum_err + prod_err)
}

/// `[a0, prod, prod_err]` with `prod + prod_err = p (a1 − a0)` exactly (integers
/// `a0, a1 < 2^53`): three doubles whose exact sum is `a0 + p (a1 − a0)`.
#[inline]
fn blend_parts(a0: f64, a1: f64, p: f64) -> [f64; 3] {
    let (prod, prod_err) = two_prod(p, a1 - a0);
    [a0, prod, prod_err]
}
