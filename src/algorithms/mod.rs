//! Ball-native algorithms: evaluation in the Wang-Ball and Said-Ball forms without converting
//! to Bézier form, native evaluation of the α and β families, degree elevation and degree
//! reduction.
//!
//! # Evaluation
//!
//! | function | form | interpolations (degree `n`, `m = ⌊n/2⌋`) | `n = 6` |
//! |---|---|---|---|
//! | [`eval::de_casteljau`](crate::eval::de_casteljau) | Bézier | `n(n+1)/2` | 21 |
//! | [`eval_wang_ball`] | Wang-Ball | `⌊3n/2⌋` | 9 |
//! | [`eval_said_ball`] | Said-Ball | `m(m+2)` (`n = 2m`), `(m+1)²` (`n = 2m+1`) | 15 |
//! | [`eval_native`] | any [`Family`] | sum of its two classic parts + 2 products + 1 sum | α: 24 + 3 |
//!
//! One interpolation is `a + (b − a)·t`: one subtraction, one multiplication by a scalar and
//! one addition per coordinate. The counts are asserted in `tests/native.rs` with a counting
//! point type. The Bézier part of a β curve uses the `O(n)` Volk–Schumaker scheme
//! ([`eval::horner`](crate::eval::horner): `2n + 1` point products, `n` point sums).
//!
//! Which path the curve types take, by measurement (BENCHMARKS.md, "Ball-native evaluation"):
//! a [`Curve`](crate::Curve) of the Wang-Ball family evaluates with [`eval_wang_ball`] (about
//! 3× faster than Horner on its Bézier polygon at every measured degree); all other curves,
//! and the sextic [`AlphaCurve`](crate::AlphaCurve) and [`BetaCurve`](crate::BetaCurve), keep
//! Horner on the Bézier polygon cached at construction, which is faster than the native α/β
//! blend (two schemes per point). The native α/β path wins when the control points change
//! between evaluations: it needs no conversion `V = P·M` (which costs more than a hundred
//! evaluations).
//!
//! # Degree elevation and reduction
//!
//! - [`elevate`] raises the degree by one, exactly, from any family into any family
//!   ([`elevate_bezier`], [`elevate_wang_ball`], [`elevate_said_ball`] are the closed forms).
//! - [`leading_coefficient`] is the coefficient of `tⁿ`: a curve is of lower degree iff it
//!   vanishes; [`reduce_exact`] then lowers the degree exactly (the inverse of [`elevate`]).
//! - [`reduce_best`] is the best `L²([0, 1])` approximation of degree `n − 1` with both end
//!   points kept, with its error ([`ReductionError`]).

mod elevation;
mod native;
mod reduction;
mod said_ball;
mod wang_ball;

pub use elevation::{elevate, elevate_bezier, elevate_curve, elevate_said_ball, elevate_wang_ball};
pub use native::{deriv_native, eval_classic, eval_native};
pub use reduction::{
    leading_coefficient, reduce_best, reduce_best_curve, reduce_exact, reduce_exact_curve,
    ReductionError,
};
pub use said_ball::{deriv_said_ball, eval_said_ball};
pub(crate) use wang_ball::eval_unchecked as wang_ball_eval_unchecked;
pub use wang_ball::{deriv_wang_ball, eval_wang_ball};
pub(crate) use {said_ball::scheme as said_ball_scheme, wang_ball::scheme as wang_ball_scheme};

use crate::basis::{check_degree, Family, MAX_POINTS};
use crate::domain::{self, Interval};
use crate::error::Error;
use crate::point::Point;

/// `domain::alpha(n)` and `domain::beta(n)` for `n ≤ 24`, evaluated at compile time (the
/// intervals are `const fn`s of `n`), so that validating a parameter on every native
/// evaluation costs two exact comparisons instead of the binomial sums of the interval.
static DOMAINS: [(Interval, Interval); MAX_POINTS] = {
    let mut table = [(Interval::ALL, Interval::ALL); MAX_POINTS];
    let mut n = 0;
    while n < MAX_POINTS {
        table[n] = (domain::alpha(n), domain::beta(n));
        n += 1;
    }
    table
};

/// [`Family::validate`] with the tabulated intervals (same checks, same errors).
#[inline]
pub(crate) fn validate(family: Family, n: usize) -> Result<(), Error> {
    check_degree(n)?;
    let (a, b) = DOMAINS[n];
    match family {
        Family::Alpha(x) => domain::check("alpha", x, n, a),
        Family::Beta(x) => domain::check("beta", x, n, b),
        _ => Ok(()),
    }
}

/// Checks that `points` holds a curve of degree `1..=24`.
pub(crate) fn check_points<P>(name: &'static str, points: &[P]) -> Result<usize, Error> {
    if points.is_empty() {
        return Err(Error::Length {
            name,
            expected: 2,
            actual: 0,
        });
    }
    let n = points.len() - 1;
    check_degree(n)?;
    Ok(n)
}

/// A quantity carried through an interpolation scheme: a point ([`Val`]), a point together
/// with its derivative in `t` ([`Jet`]), or their compensated versions ([`crate::accurate`]). The evaluation schemes are written once over this
/// trait, so a scheme's derivative is the scheme itself run on jets (forward differentiation).
pub(crate) trait Interp: Copy {
    /// The parameter: a scalar, or a prepared parameter (the compensated schemes of
    /// [`crate::accurate`] carry `1 − t` exactly).
    type S: Copy;
    /// `(1 − t)·self + t·other`.
    fn lerp(self, other: Self, t: Self::S) -> Self;
}

/// A plain point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Val<P>(pub P);

impl<P: Point> Interp for Val<P> {
    type S = P::Scalar;
    #[inline(always)]
    fn lerp(self, other: Self, t: P::Scalar) -> Self {
        Val(self.0.lerp_to(other.0, t))
    }
}

/// A point `v(t)` and its derivative `d = v'(t)`. For `a(t)`, `b(t)`:
/// `((1 − t) a + t b)' = (b − a) + (1 − t) a' + t b'`: one interpolation of the values
/// (sharing `b − a`), one of the derivatives, one addition.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Jet<P> {
    pub v: P,
    pub d: P,
}

impl<P: Point> Jet<P> {
    /// A constant point (derivative 0).
    #[inline(always)]
    pub(crate) fn constant(p: P) -> Self {
        Jet { v: p, d: P::ORIGIN }
    }
}

impl<P: Point> Interp for Jet<P> {
    type S = P::Scalar;
    #[inline(always)]
    fn lerp(self, other: Self, t: P::Scalar) -> Self {
        Jet {
            v: self.v.lerp_to(other.v, t),
            d: (other.v - self.v) + self.d.lerp_to(other.d, t),
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::format;

    #[test]
    fn tabulated_validation_is_family_validate() {
        for n in 0..=MAX_POINTS + 1 {
            for x in [
                -3.0,
                -1.5,
                -0.7,
                -0.6,
                -0.2,
                -0.05,
                0.0,
                0.5,
                1.0,
                1.0001,
                f64::NAN,
            ] {
                for f in [Family::Alpha(x), Family::Beta(x), Family::WangBall] {
                    assert_eq!(
                        format!("{:?}", validate(f, n)),
                        format!("{:?}", f.validate(n))
                    );
                }
            }
        }
    }
}
