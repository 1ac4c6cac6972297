//! Inflections: where the signed curvature of a planar curve changes sign.

use glam::DVec2;

use super::bezier::Bez;
use super::roots::{roots, Bernstein, U};
use super::{FixedVec, Planar};
use crate::curve::Curve;

/// Capacity of [`Curve::inflections`]: the roots of `x′y″ − y′x″`, degree `≤ 2n − 3 = 45`.
pub const INFLECTION_CAPACITY: usize = 45;

/// Differences of order `order` (1 or 2) of coordinate `k`: `Δᵒʳᵈᵉʳ Vᵢ,ₖ`, the Bernstein
/// coefficients of `b′ₖ / n` (order 1) and `b″ₖ / (n(n − 1))` (order 2), with their rounding
/// bound (one rounding of a value `≤ 2·max|V|`; for `Δ²` three, on values `≤ 4·max|V|`).
fn differences<const N: usize>(v: &[DVec2], k: usize, order: usize, scale: f64) -> Bernstein<N> {
    let n = v.len() - 1;
    Bernstein::from_fn(n - order, |i| {
        let x = |j: usize| v[j].to_array()[k];
        let d = if order == 1 {
            x(i + 1) - x(i)
        } else {
            (x(i + 2) - x(i + 1)) - (x(i + 1) - x(i))
        };
        let bound = if order == 1 { 2.0 } else { 16.0 };
        (d, bound * U * scale)
    })
}

/// `x′y″ − y′x″` up to the positive factor `n²(n − 1)`: `Δx·Δ²y − Δy·Δ²x` as a Bernstein
/// polynomial of degree `2n − 3` (its leading power-basis term cancels; the Bernstein form
/// keeps degree `2n − 3`, which has the same roots). `None` below degree 2.
pub(crate) fn curvature_numerator<const N: usize>(b: &Bez<DVec2>) -> Option<Bernstein<N>> {
    if b.degree() < 2 {
        return None;
    }
    let v = b.points();
    let s = b.max_abs();
    let (dx, dy) = (differences::<N>(v, 0, 1, s), differences::<N>(v, 1, 1, s));
    let (ddx, ddy) = (differences::<N>(v, 0, 2, s), differences::<N>(v, 1, 2, s));
    Some(dx.mul(&ddy).add_scaled(&dy.mul(&ddx), -1.0))
}

/// The inflections of `b` in `(0, 1)`, ascending ([`Curve::inflections`]).
pub(crate) fn inflections_bez(b: &Bez<DVec2>) -> FixedVec<f64, INFLECTION_CAPACITY> {
    // 2n − 2 coefficients: small arrays for low degrees.
    let n = b.degree();
    if !super::roots::COMPACT && n <= 5 {
        inflections_in::<8>(b)
    } else if !super::roots::COMPACT && n <= 13 {
        inflections_in::<24>(b)
    } else {
        inflections_in::<{ super::roots::MAX_COEFFS }>(b)
    }
}

fn inflections_in<const N: usize>(b: &Bez<DVec2>) -> FixedVec<f64, INFLECTION_CAPACITY> {
    let mut out = FixedVec::new();
    let Some(k) = curvature_numerator::<N>(b) else {
        return out;
    };
    let r = roots(&k);
    if r.vanishes {
        return out;
    }
    let inner: FixedVec<f64, { super::roots::MAX_COEFFS }> = {
        let mut v = r.roots;
        v.retain(|&t| t > 0.0 && t < 1.0);
        v
    };
    // The sign between consecutive roots (at the middle of each gap, and of the end gaps) is
    // constant; a root is an inflection when the signs on its two sides differ.
    let sign_at = |t: f64| k.eval(t).signum();
    let mut left = sign_at(0.5 * inner.first().map_or(0.5, |&t| t));
    for (i, &t) in inner.iter().enumerate() {
        let next = inner.get(i + 1).copied().unwrap_or(1.0);
        let right = sign_at(0.5 * (t + next));
        if right != left {
            out.push(t);
        }
        left = right;
    }
    out
}

impl<P: Planar> Curve<P> {
    /// The parameters in the open interval `(0, 1)` where the signed curvature changes sign,
    /// ascending.
    ///
    /// The curvature `κ = (x′y″ − y′x″) / |p′|³` has the sign of `x′y″ − y′x″`, a polynomial of
    /// degree `2n − 3` in Bernstein form (`n²(n − 1)·(Δx·Δ²y − Δy·Δ²x)` over the Bézier polygon
    /// `V = P·M`, built with the shared product). Its roots come from the shared Bernstein root
    /// isolation; a root is listed when the sign differs on its two sides (odd multiplicity):
    /// a point where the curvature only touches zero (an even root, e.g. a flat point) is not
    /// an inflection. A straight curve (the polynomial vanishes) has none; so has a degree ≤ 2
    /// curve. Inflections closer together than the rounding resolution merge and cancel.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // An S-shaped cubic, symmetric about its middle: the inflection is at t = ½.
    /// let c = Curve::bezier(&[
    ///     DVec2::new(0.0, 0.0), DVec2::new(1.0, 1.0), DVec2::new(2.0, -1.0), DVec2::new(3.0, 0.0),
    /// ])?;
    /// let inf = c.inflections();
    /// assert_eq!(inf.len(), 1);
    /// assert!((inf[0] - 0.5).abs() < 1e-15);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn inflections(&self) -> FixedVec<f64, INFLECTION_CAPACITY> {
        inflections_bez(&Bez::from_points(self.bezier_points()))
    }
}
