//! Native evaluation of every family: a point of a family `w₀·K₀ + w₁·K₁`
//! ([`Family::blend`]) is the same blend of the classic evaluations of the same control points,
//! `c(t) = w₀·Σ P_i K₀_i(t) + w₁·Σ P_i K₁_i(t)`. For the paper's families:
//!
//! - α-B: `p(t) = (1 − α)·W(t) + α·S(t)` (Wang-Ball and Said-Ball curves of the same `P`);
//! - β-B: `q(t) = (1 − β)·S(t) + β·B(t)` (Said-Ball and Bézier curves of the same `Q`).
//!
//! No conversion matrix is formed. The alternative, used by the curve types, converts once
//! (`V = P·M`) and then evaluates the Bézier polygon in `O(n)`
//! ([`eval::horner`](crate::eval::horner)).

use super::{check_points, said_ball, wang_ball};
use crate::basis::{Classic, Family};
use crate::error::Error;
use crate::eval::{horner_deriv_unchecked, horner_unchecked};
use crate::point::{Point, Scalar};

/// The point at `t` of the curve `Σ P_i K_i(t)` of a classic basis `K`, each by its own scheme:
/// Wang-Ball [`eval_wang_ball`](super::eval_wang_ball) (`⌊3n/2⌋` interpolations), Said-Ball
/// [`eval_said_ball`](super::eval_said_ball) (`m(m+2)` or `(m+1)²`), Bernstein
/// [`eval::horner`](crate::eval::horner) (`2n + 1` point products, `n` point sums).
///
/// ```
/// use ballcurve::{algorithms, basis::Classic};
/// let p = [0.0_f64, 1.0, 1.0, 0.0];
/// assert_eq!(algorithms::eval_classic(Classic::Bernstein, &p, 0.5)?, 0.75);
/// assert_eq!(algorithms::eval_classic(Classic::WangBall, &p, 0.5)?, 0.5);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval_classic<P: Point>(basis: Classic, points: &[P], t: P::Scalar) -> Result<P, Error> {
    check_points("points", points)?;
    Ok(classic_unchecked(basis, points, t))
}

#[inline(always)]
fn classic_unchecked<P: Point>(basis: Classic, points: &[P], t: P::Scalar) -> P {
    match basis {
        Classic::WangBall => wang_ball::eval_unchecked(points, t),
        Classic::SaidBall => said_ball::eval_unchecked(points, t),
        Classic::Bernstein => horner_unchecked(points, t),
    }
}

#[inline(always)]
fn classic_deriv_unchecked<P: Point>(basis: Classic, points: &[P], t: P::Scalar) -> P {
    match basis {
        Classic::WangBall => wang_ball::deriv_unchecked(points, t).1,
        Classic::SaidBall => said_ball::deriv_unchecked(points, t).1,
        Classic::Bernstein => horner_deriv_unchecked(points, t),
    }
}

/// The point at `t` of the curve with control points `points` in `family`, evaluated natively:
/// `w₀·K₀(P; t) + w₁·K₁(P; t)` with `[(w₀, K₀), (w₁, K₁)] = family.blend()`, each classic part
/// by [`eval_classic`]. Classic families cost one scheme; the α family costs
/// Wang-Ball + Said-Ball (`⌊3n/2⌋ + m(m+2)` or `+ (m+1)²` interpolations, 24 for `n = 6`) and
/// the β family Said-Ball + Bernstein, each plus 2 point products and 1 point sum.
///
/// Validates the degree and the parameter.
///
/// ```
/// use ballcurve::{algorithms, AlphaCurve, Family};
/// let p = [0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];
/// let native = algorithms::eval_native(Family::Alpha(0.25), &p, 0.4)?;
/// let cached = AlphaCurve::new(p, 0.25)?.eval(0.4);     // convert once, then Horner
/// approx::assert_abs_diff_eq!(native, cached, epsilon = 1e-13);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval_native<P: Point>(family: Family, points: &[P], t: P::Scalar) -> Result<P, Error> {
    let n = check_points("points", points)?;
    super::validate(family, n)?;
    Ok(native_unchecked(family, points, t))
}

/// [`eval_native`] without validation (`points.len()` in `2..=25`).
#[inline]
pub(crate) fn native_unchecked<P: Point>(family: Family, points: &[P], t: P::Scalar) -> P {
    match family {
        Family::WangBall => wang_ball::eval_unchecked(points, t),
        Family::SaidBall => said_ball::eval_unchecked(points, t),
        Family::Bernstein => horner_unchecked(points, t),
        Family::Alpha(_) | Family::Beta(_) => blend_parts(family, points.len() - 1, |k| {
            classic_unchecked(k, points, t)
        }),
    }
}

/// The first derivative at `t` of the curve with control points `points` in `family`,
/// natively: `w₀·K₀'(P; t) + w₁·K₁'(P; t)` (Wang-Ball and Said-Ball parts by their schemes on
/// (point, derivative) pairs, [`deriv_wang_ball`](super::deriv_wang_ball),
/// [`deriv_said_ball`](super::deriv_said_ball); the Bernstein part by Horner on the hodograph).
///
/// ```
/// use ballcurve::{algorithms, Family};
/// let p = [0.0_f64, 1.0, 2.0, 0.0, 1.0, 1.0, 0.0];
/// // p'(0) = (2α + 2)(P1 − P0), paper §2.2
/// let d = algorithms::deriv_native(Family::Alpha(0.5), &p, 0.0)?;
/// approx::assert_abs_diff_eq!(d, 3.0, epsilon = 1e-14);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn deriv_native<P: Point>(family: Family, points: &[P], t: P::Scalar) -> Result<P, Error> {
    let n = check_points("points", points)?;
    super::validate(family, n)?;
    Ok(blend_parts(family, n, |k| {
        classic_deriv_unchecked(k, points, t)
    }))
}

/// `w₀·part(K₀) + w₁·part(K₁)` over `family.blend()`; a part of weight 0 is skipped and a
/// weight 1 is not multiplied, so a classic family (and `α`, `β` ∈ {0, 1}) costs one part.
/// Where the two blended bases coincide at degree `n` (α: `n ≤ 3`, β: `n ≤ 2`, where every
/// parameter is admissible) the blend is that basis itself: one part, unweighted, so a huge
/// parameter cannot amplify the two parts' rounding differences.
#[inline(always)]
fn blend_parts<P: Point>(family: Family, n: usize, part: impl Fn(Classic) -> P) -> P {
    let weighted = |w: f64, k: Classic| {
        let v = part(k);
        if w == 1.0 {
            v
        } else {
            v * P::Scalar::from_f64(w)
        }
    };
    let [(_, k0), (_, k1)] = family.blend();
    if k0.coincides(k1, n) {
        return part(k0);
    }
    match family.blend() {
        [(w0, k0), (0.0, _)] => weighted(w0, k0),
        [(0.0, _), (w1, k1)] => weighted(w1, k1),
        [(w0, k0), (w1, k1)] => weighted(w0, k0) + weighted(w1, k1),
    }
}
