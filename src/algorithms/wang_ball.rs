//! Wang-Ball evaluation in `⌊3n/2⌋` interpolations (SPEC §7).
//!
//! # Derivation
//!
//! With `m = ⌊n/2⌋`, `s = 1 − t`, the Wang-Ball functions are `W_i = (2t)^i s^(i+2)`
//! (`i < m`), `W_m = (2t)^m s^⌈n/2⌉`, and mirror images. A degree-`n` curve equals a
//! degree-`(n − 1)` Wang-Ball curve whose control points differ only in the middle:
//!
//! - `n = 2m + 1 → 2m`: the middle pair `(2t)^m s^(m+1) P_m + (2s)^m t^(m+1) P_(m+1)` is
//!   `(2t)^m s^m·(s P_m + t P_(m+1))`, the middle function of degree `2m` times
//!   `lerp(P_m, P_(m+1), t)`; all other functions are the same. One interpolation.
//! - `n = 2m → 2m − 1`: `(2t)^(m−1) s^(m+1) P_(m−1) + (2t)^m s^m P_m + (2s)^(m−1) t^(m+1) P_(m+1)`
//!   equals `(2t)^(m−1) s^m·lerp(P_(m−1), P_m) + (2s)^(m−1) t^m·lerp(P_m, P_(m+1))`
//!   (the `P_m` terms: `2^(m−1) t^m s^m + 2^(m−1) t^m s^m = (2t)^m s^m`). Two interpolations.
//!
//! Two consecutive steps (even, then odd) replace `P_(m−1), c, P_(m+1)` by the quadratic
//! de Casteljau point `lerp(lerp(P_(m−1), c), lerp(c, P_(m+1)))`, so the whole scheme is a
//! nested quadratic Bézier evaluation from the middle outwards:
//!
//! ```text
//! c = P_m                       (n = 2m)       c = lerp(P_m, P_(m+1), t)   (n = 2m + 1)
//! for j = m−1 down to 0:  c = quad(P_j, c, P_(n−j); t)          (3 interpolations)
//! ```
//!
//! Total: `3m` interpolations for `n = 2m`, `3m + 1` for `n = 2m + 1`, i.e. `⌊3n/2⌋`
//! (9 for the sextic; de Casteljau needs `n(n+1)/2 = 21`). No buffer is needed.

use super::{check_points, Interp, Jet, Val};
use crate::error::Error;
use crate::point::Point;

/// The scheme of the module docs for degree `n ≥ 1` on any [`Interp`] quantity; `p(i)` is
/// control point `i` (no validation).
#[inline(always)]
pub(crate) fn scheme<I: Interp>(n: usize, p: impl Fn(usize) -> I, t: I::S) -> I {
    let m = n / 2;
    let mut c = if n % 2 == 1 {
        p(m).lerp(p(m + 1), t)
    } else {
        p(m)
    };
    for j in (0..m).rev() {
        let a = p(j).lerp(c, t);
        let b = c.lerp(p(n - j), t);
        c = a.lerp(b, t);
    }
    c
}

/// The point at `t` of the Wang-Ball curve with control points `points`
/// (`c(t) = Σ P_i W_i(t)`, degree `n = points.len() − 1`, `1 ≤ n ≤ 24`), in `⌊3n/2⌋`
/// interpolations (module docs; 9 for `n = 6`). `t` may be any number (extrapolation outside
/// `[0, 1]`).
///
/// ```
/// use ballcurve::{algorithms, eval, Family};
/// let p = [0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];
/// let w = algorithms::eval_wang_ball(&p, 0.3)?;
/// let r = eval::basis_sum(Family::WangBall, &p, 0.3)?;
/// approx::assert_abs_diff_eq!(w, r, epsilon = 1e-14);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval_wang_ball<P: Point>(points: &[P], t: P::Scalar) -> Result<P, Error> {
    check_points("points", points)?;
    Ok(eval_unchecked(points, t))
}

#[inline]
pub(crate) fn eval_unchecked<P: Point>(points: &[P], t: P::Scalar) -> P {
    scheme(points.len() - 1, |i| Val(points[i]), t).0
}

/// The point and the first derivative `(c(t), c'(t))` of a Wang-Ball curve, by the same
/// scheme run on (point, derivative) pairs: each interpolation `(1 − t)a + t b` also yields
/// `(b − a) + (1 − t)a' + t b'`, so the cost is `⌊3n/2⌋` interpolations of points,
/// `⌊3n/2⌋` of derivatives, `⌊3n/2⌋` subtractions and `⌊3n/2⌋` additions.
///
/// ```
/// use ballcurve::algorithms;
/// // quadratic: Wang-Ball = Bernstein, c'(0) = 2 (P1 − P0)
/// let (p, d) = algorithms::deriv_wang_ball(&[0.0_f64, 1.0, 0.0], 0.0)?;
/// assert_eq!((p, d), (0.0, 2.0));
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn deriv_wang_ball<P: Point>(points: &[P], t: P::Scalar) -> Result<(P, P), Error> {
    check_points("points", points)?;
    Ok(deriv_unchecked(points, t))
}

#[inline]
pub(crate) fn deriv_unchecked<P: Point>(points: &[P], t: P::Scalar) -> (P, P) {
    let j = scheme(points.len() - 1, |i| Jet::constant(points[i]), t);
    (j.v, j.d)
}
