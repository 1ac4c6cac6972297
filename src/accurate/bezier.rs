//! The double-double Bézier polygon: the curve's `f64` polygon `hi` (what plain `eval` uses,
//! [`crate::convert::to_bezier`]) and the low parts of the *scaled* polygon,
//! `loⱼ ≈ C(n, j)·Vⱼ − fl(C(n, j)·hiⱼ)`, computed once at construction with the exact
//! integer numerators of `M`: the Horner step of [`super::horner`] needs `C(n, j)·Vⱼ` in
//! double-double, and so gets it as one product `fl(C·hiⱼ)` and the cached `loⱼ` (no TwoProd
//! per step).
//!
//! `C(n, j)·Vⱼ = Σᵢ Nᵢⱼ Pᵢ` with the exact numerators `Nᵢⱼ` of the conversion matrix
//! ([`Family::bernstein_entry`]): each `Nᵢⱼ` is the exact sum of three doubles (`a₀` and the
//! TwoProd of `p (a₁ − a₀)`), so `loⱼ = Σᵢ Nᵢⱼ Pᵢ − fl(C(n, j)·hiⱼ)` is a compensated dot
//! product (Dot2, Ogita, Rump & Oishi 2005) of at most `3(n + 1)` exact products and one
//! double. The running bound of Dot2 (the error terms' magnitudes times `γ` of their count,
//! and the final sum) bounds its error; the curve keeps its maximum over `j` per coordinate,
//! divided by `C(n, j)` (one point, not one per `j`: the cache costs `n + 2` points, not
//! `2(n + 1)`). An `f64` polygon alone would
//! already carry an error of `O(u)·cond` relative to the result.
//!
//! Computed per coordinate in `f64` for every coordinate type (for `f32` points the low parts
//! are rounded to `f32`; the accurate methods exist for `f64` coordinates only).

use super::comp::{gamma, U};
use super::eft::{two_prod, two_sum};
use crate::basis::Family;
use crate::point::{Point, Scalar};

/// `lo[j] ≈ C(n, j)·Vⱼ − fl(C(n, j)·hi[j])` for the polygon `V = P·M` of `points` in
/// `family` (module docs); returns `err` with `|C(n, j)·Vⱼ − fl(C(n, j)·hiⱼ) − loⱼ| ≤
/// C(n, j)·err` for every `j` (the maximum over `j` per coordinate).
/// `points.len() = hi.len() = lo.len() = n + 1 ≤ 25`.
pub(crate) fn residual<P: Point>(family: Family, points: &[P], hi: &[P], lo: &mut [P]) -> P {
    let n = points.len() - 1;
    // Dot2 sums at most 2·(3(n + 1) + 1) error terms: γ of that count bounds their rounding.
    let g_dot = gamma((6 * (n + 2)) as f64);
    let mut err = P::ORIGIN;
    for (j, o) in lo.iter_mut().enumerate().take(n + 1) {
        let c = crate::math::binomial(n, j) as f64;
        for k in 0..P::DIM {
            // fl(C·hi), as the Horner step computes it
            let q = c * hi[j].coord(k).to_f64();
            let (mut acc, mut e, mut mag) = (-q, 0.0, 0.0);
            for (i, pt) in points.iter().enumerate() {
                let x = pt.coord(k).to_f64();
                for w in family.bernstein_numerator_parts(n, i, j) {
                    if w != 0.0 {
                        let (p, pi) = two_prod(w, x);
                        let (a, sg) = two_sum(acc, p);
                        acc = a;
                        e += pi + sg;
                        mag = mag + pi.abs() + sg.abs();
                    }
                }
            }
            let l = acc + e;
            // the Dot2 rounding g_dot·mag and the final sum u|l|, per unit of C(n, j)
            let b = (mag * g_dot + l.abs() * U) / c * (1.0 + 4.0 * U);
            o.set_coord(k, P::Scalar::from_f64(l));
            if b > err.coord(k).to_f64() || b.is_nan() {
                err.set_coord(k, P::Scalar::from_f64(b));
            }
        }
    }
    err
}

#[cfg(test)]
mod tests {
    use crate::curve::{AlphaCurve, Curve};
    use glam::DVec2;

    /// The price of the cache (documented in `crate::curve` and `crate::accurate`).
    #[test]
    fn cached_sizes() {
        assert_eq!(core::mem::size_of::<Curve<DVec2>>(), 1240);
        assert_eq!(core::mem::size_of::<AlphaCurve<DVec2>>(), 360);
    }
}
