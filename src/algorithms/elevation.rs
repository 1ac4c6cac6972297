//! Degree elevation `n → n + 1`: the same curve written with one more control point.
//!
//! Closed forms (each verified in the docs of its function and in `tests/elevation.rs`):
//!
//! | form | rule |
//! |---|---|
//! | Bézier | `Q_i = (i/(n+1))·P_(i−1) + (1 − i/(n+1))·P_i` |
//! | Wang-Ball `2m → 2m+1` | duplicate the middle point `P_m` |
//! | Wang-Ball `2m+1 → 2m+2` | insert `(P_m + P_(m+1))/2` between `P_m` and `P_(m+1)` |
//! | Said-Ball `2m → 2m+1` | duplicate the middle point `P_m` |
//! | anything else (Said-Ball `2m+1 → 2m+2`, α, β, change of family) | through Bernstein: `V = P·M`, elevate `V`, `Q = V'·M'⁻¹` |

use super::check_points;
use crate::basis::{check_degree, Family, MAX_POINTS};
use crate::convert::{from_bezier_unchecked, to_bezier_unchecked};
use crate::curve::Curve;
use crate::error::{check_finite, check_len, Error};
use crate::point::{Point, Scalar};

/// Validates an elevation `points → out`: degree `n ∈ 1..=23`, `out.len() = n + 2`.
fn check_elevation<P>(points: &[P], out: &[P]) -> Result<usize, Error> {
    let n = check_points("points", points)?;
    check_degree(n + 1)?;
    check_len("out", n + 2, out.len())?;
    Ok(n)
}

/// Bézier degree elevation: `Q_0 = P_0`, `Q_(n+1) = P_n` and
/// `Q_i = (i/(n+1))·P_(i−1) + (1 − i/(n+1))·P_i` (`n` interpolations), from multiplying
/// `Σ P_i B^n_i` by `(1 − t) + t` and collecting `B^(n+1)_i`. `out.len()` must be
/// `points.len() + 1` and the new degree at most 24.
///
/// ```
/// let mut q = [0.0_f64; 3];
/// ballcurve::algorithms::elevate_bezier(&[0.0, 2.0], &mut q)?;
/// assert_eq!(q, [0.0, 1.0, 2.0]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn elevate_bezier<P: Point>(points: &[P], out: &mut [P]) -> Result<(), Error> {
    check_elevation(points, out)?;
    elevate_bezier_unchecked(points, out);
    Ok(())
}

pub(crate) fn elevate_bezier_unchecked<P: Point>(points: &[P], out: &mut [P]) {
    let n = points.len() - 1;
    let k = (n + 1) as f64;
    out[0] = points[0];
    out[n + 1] = points[n];
    for i in 1..=n {
        out[i] = points[i].lerp_to(points[i - 1], P::Scalar::from_f64(i as f64 / k));
    }
}

/// Wang-Ball degree elevation, exact and without arithmetic except one midpoint
/// (`m = ⌊n/2⌋`, functions as in [`basis::wang_ball`](mod@crate::basis::wang_ball)):
///
/// - `n = 2m`: duplicate the middle, `(…, P_m, P_m, …)`, because the new middle pair sums to
///   the old middle function, `(2t)^m s^(m+1) + (2s)^m t^(m+1) = 2^m t^m s^m (s + t)
///   = (2t)^m s^m`, and every other function is unchanged;
/// - `n = 2m + 1`: insert `(P_m + P_(m+1))/2` in the middle, because
///   `(2t)^m s^(m+1) = (2t)^m s^(m+2) + ½·(2t)^(m+1) s^(m+1)` and its mirror image.
///
/// ```
/// let mut q = [0.0_f64; 5];
/// ballcurve::algorithms::elevate_wang_ball(&[0.0, 1.0, 3.0, 4.0], &mut q)?;
/// assert_eq!(q, [0.0, 1.0, 2.0, 3.0, 4.0]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn elevate_wang_ball<P: Point>(points: &[P], out: &mut [P]) -> Result<(), Error> {
    check_elevation(points, out)?;
    elevate_wang_ball_unchecked(points, out);
    Ok(())
}

fn elevate_wang_ball_unchecked<P: Point>(points: &[P], out: &mut [P]) {
    let n = points.len() - 1;
    let m = n / 2;
    let mid = if n % 2 == 0 {
        points[m]
    } else {
        (points[m] + points[m + 1]) * P::Scalar::HALF
    };
    insert_after_middle(points, mid, out);
}

/// `out = (P_0, …, P_m, mid, P_(m+1), …, P_n)`, `m = ⌊n/2⌋`.
fn insert_after_middle<P: Point>(points: &[P], mid: P, out: &mut [P]) {
    let m = (points.len() - 1) / 2;
    out[..=m].copy_from_slice(&points[..=m]);
    out[m + 1] = mid;
    out[m + 2..].copy_from_slice(&points[m + 1..]);
}

/// Said-Ball degree elevation. `n = 2m`: duplicate the middle point — the functions
/// `C(m+i, i) t^i s^(m+1)`, `i < m`, are the same in degrees `2m` and `2m + 1`, and the new
/// middle pair `C(2m, m)(t^m s^(m+1) + s^m t^(m+1)) = C(2m, m) t^m s^m` is the old middle.
/// `n = 2m + 1`: every function changes; the elevation goes through the Bernstein form
/// (`V = P·M`, [`elevate_bezier`], `Q = V'·M'⁻¹`).
///
/// ```
/// let mut q = [0.0_f64; 4];
/// ballcurve::algorithms::elevate_said_ball(&[0.0, 5.0, 1.0], &mut q)?;
/// assert_eq!(q, [0.0, 5.0, 5.0, 1.0]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn elevate_said_ball<P: Point>(points: &[P], out: &mut [P]) -> Result<(), Error> {
    elevate(Family::SaidBall, points, Family::SaidBall, out)
}

/// Degree elevation from `family` (degree `n = points.len() − 1`) into `target` of degree
/// `n + 1`: `out` (length `n + 2`) holds control points whose `target` curve is the same
/// polynomial curve. Uses the closed forms of [`elevate_bezier`], [`elevate_wang_ball`] and
/// [`elevate_said_ball`] when `family == target` allows, otherwise the Bernstein form
/// (`V = P·M`, elevate, `Q = V'·M'⁻¹` by [`convert::from_bezier`](crate::convert::from_bezier)).
///
/// Validates both families (the parameter of `target` against the interval of degree
/// `n + 1`), the lengths, and that the result is finite.
///
/// ```
/// use ballcurve::{algorithms, eval, Family};
/// let p = [0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];
/// let mut q = [0.0; 8];
/// algorithms::elevate(Family::Alpha(0.5), &p, Family::Beta(0.25), &mut q)?;
/// let (a, b) = (eval::basis_sum(Family::Alpha(0.5), &p, 0.3)?,
///               eval::basis_sum(Family::Beta(0.25), &q, 0.3)?);
/// approx::assert_abs_diff_eq!(a, b, epsilon = 1e-13);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn elevate<P: Point>(
    family: Family,
    points: &[P],
    target: Family,
    out: &mut [P],
) -> Result<(), Error> {
    let n = check_elevation(points, out)?;
    family.validate(n)?;
    target.validate(n + 1)?;
    check_finite("points", points)?;
    match (family, target) {
        (Family::Bernstein, Family::Bernstein) => elevate_bezier_unchecked(points, out),
        (Family::WangBall, Family::WangBall) => elevate_wang_ball_unchecked(points, out),
        (Family::SaidBall, Family::SaidBall) if n % 2 == 0 => {
            insert_after_middle(points, points[n / 2], out)
        }
        _ => {
            let mut v = [P::ORIGIN; MAX_POINTS];
            let v = &mut v[..=n];
            to_bezier_unchecked(family, points, v);
            if target == Family::Bernstein {
                elevate_bezier_unchecked(v, out);
            } else {
                let mut e = [P::ORIGIN; MAX_POINTS];
                elevate_bezier_unchecked(v, &mut e[..n + 2]);
                from_bezier_unchecked(target, &e[..n + 2], out);
            }
        }
    }
    check_finite("out", out)
}

/// [`elevate`] on a [`Curve`]: the same curve, one degree higher, in `target`.
/// (For the sextic [`AlphaCurve`](crate::AlphaCurve) / [`BetaCurve`](crate::BetaCurve) use
/// their `to_curve()` first.)
///
/// ```
/// use ballcurve::{algorithms, AlphaCurve, Family};
/// let p = [0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];
/// let c = AlphaCurve::new(p, 0.5)?.to_curve();
/// let e = algorithms::elevate_curve(&c, Family::WangBall)?;
/// assert_eq!(e.degree(), 7);
/// approx::assert_abs_diff_eq!(e.eval(0.6), c.eval(0.6), epsilon = 1e-13);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn elevate_curve<P: Point>(curve: &Curve<P>, target: Family) -> Result<Curve<P>, Error> {
    let n = curve.degree();
    let mut q = [P::ORIGIN; MAX_POINTS];
    let q = q.get_mut(..n + 2).ok_or(Error::Degree {
        degree: n + 1,
        min: crate::basis::MIN_DEGREE,
        max: crate::basis::MAX_DEGREE,
    })?;
    elevate(curve.family(), curve.points(), target, q)?;
    Curve::new(target, q)
}
