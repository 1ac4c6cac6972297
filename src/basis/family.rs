use super::{bernstein, check_degree, powers, said_ball, wang_ball, Monomial, MAX_DEGREE};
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
        let [(_, k0), (w1, k1)] = self.blend();
        let (m0, m1) = (k0.term(n, i), k1.term(n, i));
        // Identical functions, or weight 0 on the second one (then w0 = 1 − 0 = 1).
        if m0 == m1 || w1 == 0.0 {
            return m0.bernstein_coefficient(n, j);
        }
        // Both coefficients share the denominator C(n, j): with exact integer numerators
        // a0, a1 and the parameter p = w1 (w0 = 1 − p) the entry is (a0 + p (a1 − a0)) / C(n, j).
        // The numerator is computed with error-free transformations, so even where it
        // cancels (p near the lower end of the interval) the entry stays within ~1 ulp.
        let a0 = m0.bernstein_numerator(n, j) as f64;
        let d = m1.bernstein_numerator(n, j) as f64 - a0; // exact: integers < 2^53
        let (prod, prod_err) = two_product(w1, d);
        let (sum, sum_err) = two_sum(a0, prod);
        (sum + (sum_err + prod_err)) / crate::math::binomial(n, j) as f64
    }

    /// Values of the `n + 1` functions at `t` into `out[..=n]`. No validation of the
    /// parameter; `out.len() > n` expected (a shorter `out` is filled as far as it goes);
    /// NaN for `n > 24`.
    ///
    /// A function that is the same monomial in both blended bases is evaluated once, without
    /// the weights: e.g. for `n ≤ 3` every finite `α` is admissible and gives Wang-Ball values
    /// exactly, even for `|α| ~ 1e300` where `(1 − α)·W + α·W` would round to 0.
    #[inline]
    pub fn eval_unchecked<S: Scalar>(self, n: usize, t: S, out: &mut [S]) {
        if n > MAX_DEGREE {
            out.iter_mut()
                .take(n + 1)
                .for_each(|o| *o = S::from_f64(f64::NAN));
            return;
        }
        let (tp, sp) = powers(n, t);
        let [(w0, k0), (w1, k1)] = self.blend();
        let (w0, w1) = (S::from_f64(w0), S::from_f64(w1));
        for (i, o) in out.iter_mut().enumerate().take(n + 1) {
            let (m0, m1) = (k0.term(n, i), k1.term(n, i));
            let v0 = m0.value(&tp, &sp);
            // Identical monomials: the blend is the monomial (weights sum to 1).
            *o = if m0 == m1 {
                v0
            } else {
                w0 * v0 + w1 * m1.value(&tp, &sp)
            };
        }
    }

    /// Derivatives of the `n + 1` functions at `t` into `out[..=n]`. No validation of the
    /// parameter; NaN for `n > 24`.
    #[inline]
    pub fn deriv_unchecked<S: Scalar>(self, n: usize, t: S, out: &mut [S]) {
        if n > MAX_DEGREE {
            out.iter_mut()
                .take(n + 1)
                .for_each(|o| *o = S::from_f64(f64::NAN));
            return;
        }
        let (tp, sp) = powers(n, t);
        let [(w0, k0), (w1, k1)] = self.blend();
        let (w0, w1) = (S::from_f64(w0), S::from_f64(w1));
        for (i, o) in out.iter_mut().enumerate().take(n + 1) {
            let (m0, m1) = (k0.term(n, i), k1.term(n, i));
            let v0 = m0.derivative(&tp, &sp);
            // Identical monomials: the blend is the monomial (weights sum to 1).
            *o = if m0 == m1 {
                v0
            } else {
                w0 * v0 + w1 * m1.derivative(&tp, &sp)
            };
        }
    }
}

/// `a · b = p + e` exactly (Dekker's product with Veltkamp splitting; no FMA needed).
#[inline]
fn two_product(a: f64, b: f64) -> (f64, f64) {
    fn split(x: f64) -> (f64, f64) {
        let c = 134_217_729.0 * x; // 2^27 + 1
        let hi = c - (c - x);
        (hi, x - hi)
    }
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// `a + b = s + e` exactly (Knuth's two-sum).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}
