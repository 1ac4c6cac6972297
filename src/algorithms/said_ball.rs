//! Said-Ball evaluation by its own recursive algorithm (after Said 1989; Hu, Wang & Jin 1996),
//! derived here from the closed forms of [`basis::said_ball`](mod@crate::basis::said_ball).
//!
//! # Derivation
//!
//! With `m = ⌊n/2⌋`, `s = 1 − t`, the Said-Ball functions are `S_i = C(m+i, i) t^i s^(m+1)`
//! for `i ≤ ⌈n/2⌉ − 1`, for even `n` the middle `S_m = C(2m, m) t^m s^m`, and mirror images.
//! `C(m+i, i) t^i s^(m+1)` is the probability that in independent trials with success
//! probability `t` the `(m+1)`-th failure comes after exactly `i` successes. So a Said-Ball
//! curve is the expected control point of this game: play until `m + 1` failures (stop at
//! `P_i`, `i` = successes) or `m + 1` successes (stop at `P_(n−j)`, `j` = failures); for even
//! `n` the state of `m` successes and `m` failures stops at `P_m` (probability
//! `C(2m, m) t^m s^m`). The expected value `V(a, b)` from the state of `a` successes and `b`
//! failures obeys `V(a, b) = s·V(a, b+1) + t·V(a+1, b)` — one interpolation per state — with
//! `V(a, m+1) = P_a`, `V(m+1, b) = P_(n−b)`, and the curve point is `V(0, 0)`.
//!
//! **Degree lowering.** Removing the last row and column of the square of states lowers the
//! degree by two: a Said-Ball curve of degree `2k + 1` with lower points `L_0..L_k` and upper
//! points `R_0..R_k` (`R_j = P_(n−j)`) equals the one of degree `2k − 1` with
//!
//! ```text
//! c = lerp(L_k, R_k, t)                        (V(k, k))
//! L'_a = lerp(L_a, L'_(a+1), t),  a = k−1 … 0  (V(a, k)),   L'_k = c
//! R'_b = lerp(R'_(b+1), R_b, t),  b = k−1 … 0  (V(k, b)),   R'_k = c
//! ```
//!
//! (`2k + 1` interpolations; for even `n = 2m` the first corner is `c = P_m` itself).
//!
//! **Implementation.** The same states, swept row by row (`b = m … 0`, inside a row
//! `a = m … 0`) with one array `row[a] = V(a, b + 1)` and a carry `V(a + 1, b)`:
//!
//! ```text
//! row[a] = P_a                                   (a ≤ m; V(a, m+1))
//! for b = m … 0:
//!     carry = P_(n−b)                            (V(m+1, b))
//!     for a = m … 0:
//!         row[a] = lerp(row[a], carry, t);  carry = row[a]      (V(a, b))
//! c(t) = row[0]
//! ```
//!
//! except that for even `n` the state `(m, m)` is terminal (`row[m] = P_m` stays). Row `b`
//! needs only `row[a]` of row `b + 1`, so consecutive rows overlap in the processor and the
//! dependency chain is `2m + 1` interpolations long.
//!
//! **Cost.** One interpolation per non-terminal state: `(m + 1)²` for `n = 2m + 1` and
//! `(m + 1)² − 1 = m(m + 2)` for `n = 2m` — 15 for the sextic, between Wang-Ball
//! (`⌊3n/2⌋ = 9`) and de Casteljau (`n(n+1)/2 = 21`).

use super::{check_points, Interp, Jet, Val};
use crate::basis::MAX_POINTS;
use crate::error::Error;
use crate::point::Point;

/// Half of the point capacity, plus the middle.
const HALF: usize = MAX_POINTS / 2 + 1;

/// The scheme of the module docs for degree `1 ≤ n ≤ 24`; `p(i)` is control point `i`.
#[inline(always)]
pub(crate) fn scheme<I: Interp>(n: usize, p: impl Fn(usize) -> I, t: I::S) -> I {
    let m = n / 2;
    // row[a] = V(a, m + 1) = P_a; for even n, row[m] = P_m is the terminal state V(m, m)
    let mut row = [p(0); HALF];
    for (a, r) in row.iter_mut().enumerate().take(m + 1) {
        *r = p(a);
    }
    let row = &mut row[..=m];
    let mut b = m;
    if n % 2 == 0 {
        // row b = m: V(m, m) = P_m is terminal, the rest interpolates towards it
        let mut carry = row[m];
        for r in row[..m].iter_mut().rev() {
            *r = r.lerp(carry, t);
            carry = *r;
        }
        if m == 0 {
            return row[0];
        }
        b = m - 1;
    }
    loop {
        let mut carry = p(n - b); // V(m + 1, b)
        for r in row.iter_mut().rev() {
            *r = r.lerp(carry, t); // V(a, b) = (1 − t) V(a, b + 1) + t V(a + 1, b)
            carry = *r;
        }
        if b == 0 {
            return row[0];
        }
        b -= 1;
    }
}

/// The point at `t` of the Said-Ball curve with control points `points`
/// (`c(t) = Σ P_i S_i(t)`, degree `n = points.len() − 1`, `1 ≤ n ≤ 24`), by the recursion of
/// the module docs: `m(m + 2)` interpolations for `n = 2m`, `(m + 1)²` for `n = 2m + 1`
/// (15 for `n = 6`).
///
/// ```
/// use ballcurve::{algorithms, eval, Family};
/// let p = [0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];
/// let v = algorithms::eval_said_ball(&p, 0.7)?;
/// approx::assert_abs_diff_eq!(v, eval::basis_sum(Family::SaidBall, &p, 0.7)?, epsilon = 1e-14);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval_said_ball<P: Point>(points: &[P], t: P::Scalar) -> Result<P, Error> {
    check_points("points", points)?;
    Ok(eval_unchecked(points, t))
}

#[inline]
pub(crate) fn eval_unchecked<P: Point>(points: &[P], t: P::Scalar) -> P {
    scheme(points.len() - 1, |i| Val(points[i]), t).0
}

/// The point and first derivative `(c(t), c'(t))` of a Said-Ball curve: the same recursion on
/// (point, derivative) pairs. Each interpolation `(1 − t)a + t b` also yields
/// `(b − a) + (1 − t)a' + t b'`: one interpolation of the points, one of the derivatives, one
/// subtraction and one sum, as many times as [`eval_said_ball`] interpolates.
///
/// ```
/// use ballcurve::algorithms;
/// // sextic Said-Ball: c'(0) = 4 (P1 − P0)  (S_0 = s⁴, S_1 = 4 t s⁴)
/// let p = [0.0_f64, 1.0, 2.0, 0.0, 1.0, 1.0, 0.0];
/// let (v, d) = algorithms::deriv_said_ball(&p, 0.0)?;
/// assert_eq!(v, 0.0);
/// approx::assert_abs_diff_eq!(d, 4.0, epsilon = 1e-14);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn deriv_said_ball<P: Point>(points: &[P], t: P::Scalar) -> Result<(P, P), Error> {
    check_points("points", points)?;
    Ok(deriv_unchecked(points, t))
}

#[inline]
pub(crate) fn deriv_unchecked<P: Point>(points: &[P], t: P::Scalar) -> (P, P) {
    let j = scheme(points.len() - 1, |i| Jet::constant(points[i]), t);
    (j.v, j.d)
}
