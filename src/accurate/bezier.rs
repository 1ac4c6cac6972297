//! The double-double Bézier polygon: the curve's `f64` polygon `hi` (what plain `eval` uses,
//! [`crate::convert::to_bezier`]) and its low parts `lo ≈ V − hi`, computed once at
//! construction with the exact integer numerators of `M`.
//!
//! `Vⱼ = (Σᵢ Nᵢⱼ Pᵢ) / C(n, j)` with the exact numerators `Nᵢⱼ` of the conversion matrix
//! ([`Family::bernstein_entry`]): each `Nᵢⱼ` is the exact sum of three doubles (`a₀` and the
//! TwoProd of `p (a₁ − a₀)`), so the residual numerator `Σᵢ Nᵢⱼ Pᵢ − C(n, j)·hiⱼ` is a
//! compensated dot product (Dot2, Ogita, Rump & Oishi 2005) of at most `3(n + 1) + 1` exact
//! products, and `loⱼ` is it divided by the integer `C(n, j)`. The running bound of Dot2 (the
//! error terms' magnitudes times `γ` of their count, the final sum and the division) bounds
//! `|Vⱼ − hiⱼ − loⱼ|`; the curve keeps its maximum over `j` per coordinate (one point, not one
//! per `j`: the cache costs `n + 2` points, not `2(n + 1)`). An `f64` polygon alone would
//! already carry an error of `O(u)·cond` relative to the result.
//!
//! Computed per coordinate in `f64` for every coordinate type (for `f32` points the low parts
//! are rounded to `f32`; the accurate methods exist for `f64` coordinates only).

use super::comp::{gamma, U};
use super::eft::{two_prod, two_sum};
use crate::basis::Family;
use crate::point::{Point, Scalar};

/// `lo[j] ≈ Vⱼ − hi[j]` for the polygon `V = P·M` of `points` in `family` (module docs);
/// returns the bound on `|Vⱼ − hiⱼ − loⱼ|` (maximum over `j`, per coordinate).
/// `points.len() = hi.len() = lo.len() = n + 1 ≤ 25`.
pub(crate) fn residual<P: Point>(family: Family, points: &[P], hi: &[P], lo: &mut [P]) -> P {
    let n = points.len() - 1;
    // Dot2 sums at most 2·(3(n + 1) + 1) error terms: γ of that count bounds their rounding.
    let g_dot = gamma((6 * (n + 2)) as f64);
    let mut err = P::ORIGIN;
    for (j, o) in lo.iter_mut().enumerate().take(n + 1) {
        let c = crate::math::binomial(n, j) as f64;
        for k in 0..P::DIM {
            let h = hi[j].coord(k).to_f64();
            let (q, qe) = two_prod(c, h);
            let (mut acc, mut e, mut mag) = (-q, -qe, qe.abs());
            for (i, pt) in points.iter().enumerate() {
                let x = pt.coord(k).to_f64();
                for w in family.bernstein_numerator_parts(n, i, j) {
                    if w != 0.0 {
                        let (p, pi) = two_prod(w, x);
                        let (a, sg) = two_sum(acc, p);
                        acc = a;
                        e = e + (pi + sg);
                        mag = mag + pi.abs() + sg.abs();
                    }
                }
            }
            let num = acc + e;
            let l = num / c;
            // the Dot2 rounding g_dot·mag, the final sum u|num|, the division u|l|
            let b = ((mag * g_dot + num.abs() * U) / c + l.abs() * U) * (1.0 + 4.0 * U);
            o.set_coord(k, P::Scalar::from_f64(l));
            if b > err.coord(k).to_f64() || b.is_nan() {
                err.set_coord(k, P::Scalar::from_f64(b));
            }
        }
    }
    err
}
