//! The Bézier path: the polygon `V = P·M` carried in double-double, then compensated de
//! Casteljau on it.
//!
//! `Vⱼ = (Σᵢ Nᵢⱼ Pᵢ) / C(n, j)` with the exact numerators `Nᵢⱼ` of the conversion matrix
//! ([`Family::bernstein_entry`]): each `Nᵢⱼ` is the exact sum of three doubles (`a₀` and the
//! TwoProd of `p (a₁ − a₀)`), so the numerator `Σᵢ Nᵢⱼ Pᵢ` is a compensated dot product
//! (Dot2, Ogita, Rump & Oishi 2005) of at most `3(n + 1)` exact products, and the division by
//! the integer `C(n, j)` keeps its residual (TwoProd). Each `Vⱼ` enters de Casteljau as a
//! compensated quantity `(hi, lo, bound)` instead of an exact point: an `f64` polygon would
//! already carry an error of `O(u)·cond`.

use super::comp::{gamma, Comp};
use super::eft::{abs, two_sum, Factor};
use crate::basis::{Family, MAX_POINTS};
use crate::eval::de_casteljau_scheme;
use crate::point::Point;

/// `Vⱼ` in double-double with a running bound (module docs), `points.len() = n + 1 ≤ 25`.
#[inline]
pub(crate) fn polygon<P: Point<Scalar = f64>, const B: bool>(
    family: Family,
    points: &[P],
) -> [Comp<P, B>; MAX_POINTS] {
    let n = points.len() - 1;
    let mut out = [Comp::exact(P::ORIGIN); MAX_POINTS];
    // Dot2 sums at most 2·3(n + 1) error terms: γ of that count bounds their rounding.
    let g_dot = gamma((6 * (n + 1)) as f64);
    for (j, o) in out.iter_mut().enumerate().take(n + 1) {
        let (mut acc, mut err, mut mag) = (P::ORIGIN, P::ORIGIN, P::ORIGIN);
        for (i, &pt) in points.iter().enumerate() {
            for x in family.bernstein_numerator_parts(n, i, j) {
                if x != 0.0 {
                    let (q, pi) = Factor::new(x).two_prod(pt);
                    let (a, sg) = two_sum(acc, q);
                    acc = a;
                    err = err + (pi + sg);
                    if B {
                        mag = mag + abs(pi) + abs(sg);
                    }
                }
            }
        }
        let c = crate::math::binomial(n, j) as f64;
        let r = 1.0 / c;
        let hi = acc * r;
        // c·hi = pp + pe exactly, and acc − pp is exact (Sterbenz: pp is within 3 ulps of acc)
        let (pp, pe) = Factor::new(c).two_prod(hi);
        let d = acc - pp;
        let num = (d - pe) + err;
        let lo = num * r;
        let b = if B {
            // (acc + err_exact)/c − hi − lo: the Dot2 rounding g_dot·mag, the 4 roundings of
            // lo (2 sums, the rounded 1/c, the product) and the rounding of this bound.
            (mag * g_dot + (abs(d) + abs(pe) + abs(err)) * gamma(4.0))
                * (r * (1.0 + 4.0 * super::comp::U))
        } else {
            P::ORIGIN
        };
        *o = Comp { v: hi, e: lo, b };
    }
    out
}

/// Compensated de Casteljau on the double-double polygon of `points` in `family`.
#[inline]
pub(crate) fn eval<P: Point<Scalar = f64>, const B: bool>(
    family: Family,
    points: &[P],
    t: f64,
) -> Comp<P, B> {
    let v = polygon::<P, B>(family, points);
    de_casteljau_scheme(points.len() - 1, |i| v[i], super::comp::Weights::new(t))
}
