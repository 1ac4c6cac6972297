//! Curves: control points in a basis family.
//!
//! - [`AlphaCurve`], [`BetaCurve`]: the paper's sextic curves `p(t) = Σ Pᵢ bᵢ(t)` (eq. 2) and
//!   `q(t) = Σ Qᵢ cᵢ(t)` (eq. 10), stored as seven points; zero-cost fixed size.
//! - [`Curve`]: any family ([`Family`](crate::Family)) and any degree `1 ≤ n ≤ 24`, chosen at
//!   run time (fixed capacity, no allocation); covers the classic Wang-Ball, Said-Ball and
//!   Bézier curves.
//!
//! Every curve keeps its equivalent Bézier polygon `V = P·M` (paper eq. 6, 14), computed once
//! at construction, and evaluates with the Volk–Schumaker scheme on it
//! ([`crate::eval::horner`]): `O(n)` per point, and accurate to a few ulps of the polygon size.
//! Exception, by measurement: a [`Curve`] of the Wang-Ball family evaluates natively on its
//! control points ([`crate::algorithms::eval_wang_ball`], `⌊3n/2⌋` interpolations), which is
//! faster.
//! With the polygon every curve also caches its low parts and an error bound (the
//! double-double polygon of [`crate::accurate`], one compensated dot product per entry of `M`
//! at construction), on which `eval_accurate` & co run compensated Volk–Schumaker: this makes
//! them a few times plain `eval` instead of tens of times, at the price of `n + 2` more points
//! per curve (`Curve<DVec2>` 1 240 bytes instead of 824, the sextic types 360 instead of 232)
//! and a slower construction (BENCHMARKS.md, *Accurate evaluation*).
//! `eval` takes any `t`: outside `[0, 1]` the polynomial is extrapolated; NaN gives NaN.

mod general;
mod sextic;

pub use general::Curve;
pub use sextic::{AlphaCurve, BetaCurve};

use crate::error::Error;
use crate::point::{Point, Scalar};

/// Checks a split parameter.
pub(crate) fn check_t<S: Scalar>(t: S) -> Result<(), Error> {
    if t.is_finite() {
        Ok(())
    } else {
        Err(Error::Range {
            name: "t",
            value: t.to_f64(),
            allowed: "a finite number",
        })
    }
}

/// Applies `f` to every point; errors when a result is not finite.
pub(crate) fn map_points<P: Point>(pts: &mut [P], mut f: impl FnMut(P) -> P) -> Result<(), Error> {
    for p in pts.iter_mut() {
        *p = f(*p);
    }
    crate::error::check_finite("transformed points", pts)
}
