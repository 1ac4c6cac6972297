//! Degree reduction `n → n − 1`: an exact test, exact reduction, and the best approximation
//! that keeps both end points.
//!
//! # Exact test
//!
//! A curve `Σ P_i f_i(t)` has degree `< n` iff its coefficient of `tⁿ`,
//! `lead = Σ P_i·[tⁿ] f_i`, vanishes ([`leading_coefficient`]). Every classic basis function
//! is a monomial `c t^a s^b`, whose `tⁿ` coefficient is `c·(−1)^b` when `a + b = n` and 0
//! otherwise; families blend these ([`Family::blend`]). Examples (`m = ⌊n/2⌋`):
//!
//! - Bézier: `lead = Σ (−1)^(n−i) C(n, i) P_i = Δⁿ P_0`, the `n`-th forward difference;
//! - Wang-Ball `n = 2m`: only `W_(m−1)`, `W_m`, `W_(m+1)` have degree `n`, and
//!   `lead = (−1)^m 2^m (P_m − (P_(m−1) + P_(m+1))/2)`: e.g. a sextic Wang-Ball curve is
//!   quintic iff `P3 = (P2 + P4)/2`;
//! - Wang-Ball and Said-Ball `n = 2m + 1`: `lead = (−1)^(m+1) c (P_m − P_(m+1))` (`c = 2^m`,
//!   resp. `C(2m, m)`): the curve has degree `2m` iff `P_m = P_(m+1)`.
//!
//! These are exactly the images of [`elevate`](super::elevate): reduction is its inverse.
//!
//! # Best reduction with fixed end points
//!
//! Among curves `R` of degree `n − 1` with `R(0) = c(0)`, `R(1) = c(1)`, the one minimising
//! `∫₀¹ |c(t) − R(t)|² dt` (continuous `L²` on `[0, 1]`, Euclidean norm) has error
//! `e = c − R` with `e(0) = e(1) = 0` and `e ⊥ t(1−t)·Π_(n−3)`; so `e = t(1−t)·q` with
//! `∫ t²(1−t)² q p = 0` for all `p` of degree `≤ n − 3`: `q` is a multiple of the Jacobi
//! polynomial `P_k^(2,2)(2t − 1)`, `k = n − 2`. Its Bernstein form (from
//! `P_k^(α,β)(x) = Σ_j C(k+α, k−j) C(k+β, j) ((x−1)/2)^j ((x+1)/2)^(k−j)`) gives
//!
//! ```text
//! e = γ·Σ_i J_i B^n_i,   J_i = (−1)^(n−1−i) C(n, i−1) C(n, i+1) / C(n, i)   (J_0 = J_n = 0),
//! ```
//!
//! and `γ` makes `c − e` of degree `n − 1`: `Δⁿ J_0 = −Σ C(n, i−1) C(n, n−1−i) = −C(2n, n−2)`,
//! so `γ = −lead / C(2n, n−2)`. The squared error is
//! `‖e‖² = |γ|²·∫ t²(1−t)² P_k^(2,2)(2t−1)² dt = |γ|²·(k+1)(k+2) / ((2k+5)(k+3)(k+4))`.
//! `R` is then the exact reduction of `V − e`.

use super::check_points;
use crate::basis::{Family, MAX_POINTS, MIN_DEGREE};
use crate::convert::{from_bezier_unchecked, to_bezier_unchecked};
use crate::curve::Curve;
use crate::error::{check_finite, check_len, Error};
use crate::math::binomial;
use crate::point::{Point, Scalar};

/// The error of a [`reduce_best`] approximation `R` of a curve `c`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReductionError<S> {
    /// `∫₀¹ |c(t) − R(t)|² dt` (squared `L²` error, Euclidean norm of the coordinates).
    pub l2_squared: S,
    /// `max_i |e_i|∞` over the Bernstein coefficients of `e = c − R`: a bound of
    /// `max_t |c(t) − R(t)|∞` on `[0, 1]` (convex hull property).
    pub bound: S,
}

/// The `tⁿ` coefficient of basis function `i` of `family`, degree `n` (module docs).
fn lead_weight(family: Family, n: usize, i: usize) -> f64 {
    family
        .blend()
        .iter()
        .map(|&(w, k)| {
            let term = k.term(n, i);
            if w == 0.0 || term.t_pow + term.s_pow != n {
                0.0
            } else {
                let sign = if term.s_pow % 2 == 0 { 1.0 } else { -1.0 };
                w * sign * term.coeff as f64
            }
        })
        .sum()
}

/// `(lead, scale)`: the `tⁿ` coefficient and `Σ |[tⁿ] f_i|·|P_i|∞`, the size of the terms
/// it cancels.
fn lead_and_scale<P: Point>(family: Family, points: &[P]) -> (P, P::Scalar) {
    let n = points.len() - 1;
    let mut lead = P::ORIGIN;
    let mut scale = P::Scalar::ZERO;
    for (i, p) in points.iter().enumerate() {
        let w = lead_weight(family, n, i);
        if w != 0.0 {
            lead = lead + *p * P::Scalar::from_f64(w);
            scale = scale + P::Scalar::from_f64(w.abs()) * p.max_abs();
        }
    }
    (lead, scale)
}

/// The coefficient of `tⁿ` of the curve with control points `points` in `family`:
/// `Σ P_i·[tⁿ] f_i` (module docs). The curve has degree `< n` iff it is zero; e.g. for a sextic
/// Wang-Ball curve it is `−8·(P3 − (P2 + P4)/2)`.
///
/// ```
/// use ballcurve::{algorithms, Family};
/// let p = [0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];
/// assert_eq!(algorithms::leading_coefficient(Family::WangBall, &p)?, -8.0 * (2.0 - 2.0));
/// let q = [0.0_f64, 3.0, -1.0, 7.0, 5.0, 1.0, 4.0];
/// assert_eq!(algorithms::leading_coefficient(Family::WangBall, &q)?, -8.0 * (7.0 - 2.0));
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn leading_coefficient<P: Point>(family: Family, points: &[P]) -> Result<P, Error> {
    let n = check_points("points", points)?;
    family.validate(n)?;
    Ok(lead_and_scale(family, points).0)
}

/// Validates a reduction `points → out`: `n ∈ 2..=24`, `out.len() = n`, both families.
fn check_reduction<P>(
    family: Family,
    points: &[P],
    target: Family,
    out: &[P],
) -> Result<usize, Error> {
    let n = check_points("points", points)?;
    if n < MIN_DEGREE + 1 {
        return Err(Error::Degree {
            degree: n,
            min: MIN_DEGREE + 1,
            max: crate::basis::MAX_DEGREE,
        });
    }
    family.validate(n)?;
    target.validate(n - 1)?;
    check_len("out", n, out.len())?;
    Ok(n)
}

/// Inverse Bézier elevation of `v` (degree `n`) into `out` (degree `n − 1`), exact when `v`
/// is of degree `n − 1`: from `V_i = (i/n) R_(i−1) + (1 − i/n) R_i`, the left half by
/// `R_i = (n V_i − i R_(i−1)) / (n − i)` and the right half by
/// `R_(i−1) = (n V_i − (n − i) R_i) / i`, each with factors `≤ 1` (`i < n/2`).
fn reduce_bezier_unchecked<P: Point>(v: &[P], out: &mut [P]) {
    let n = v.len() - 1;
    let r = n / 2;
    let nn = P::Scalar::from_f64(n as f64);
    out[0] = v[0];
    for i in 1..r {
        let a = P::Scalar::from_f64(i as f64);
        let d = P::Scalar::from_f64(1.0 / (n - i) as f64);
        out[i] = (v[i] * nn - out[i - 1] * a) * d;
    }
    out[n - 1] = v[n];
    for i in (r + 1..n).rev() {
        let a = P::Scalar::from_f64((n - i) as f64);
        let d = P::Scalar::from_f64(1.0 / i as f64);
        out[i - 1] = (v[i] * nn - out[i] * a) * d;
    }
}

/// Writes the degree-`(n − 1)` form in `target` of a degree-`n` Bézier polygon `v` of degree
/// `n − 1` (exact inverse of elevation).
fn reduce_from_bezier<P: Point>(v: &[P], target: Family, out: &mut [P]) {
    if target == Family::Bernstein {
        reduce_bezier_unchecked(v, out);
    } else {
        let n = v.len() - 1;
        let mut r = [P::ORIGIN; MAX_POINTS];
        reduce_bezier_unchecked(v, &mut r[..n]);
        from_bezier_unchecked(target, &r[..n], out);
    }
}

/// Exact degree reduction: if the curve with control points `points` in `family` is of
/// degree `n − 1`, writes its control points in `target` (degree `n − 1`, `out.len() = n`)
/// and returns `Ok(true)`; otherwise leaves `out` unchanged and returns `Ok(false)`.
///
/// The test is `|lead|∞ ≤ tol·Σ_i |[tⁿ] f_i|·|P_i|∞` ([`leading_coefficient`]); `tol = 0`
/// asks for exact cancellation, a few `1e−15` to `1e−12` accepts rounding in computed points.
/// Closed forms where they exist (the inverses of [`elevate`](super::elevate)): Wang-Ball
/// `2m → 2m − 1` drops the middle point, Wang-Ball and Said-Ball `2m + 1 → 2m` merge the
/// middle pair (their mean); otherwise through the Bernstein form (inverse Bézier elevation,
/// then [`convert::from_bezier`](crate::convert::from_bezier)).
///
/// ```
/// use ballcurve::{algorithms, Family};
/// let p = [0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0];       // P3 = (P2 + P4)/2
/// let mut q = [0.0; 6];
/// assert!(algorithms::reduce_exact(Family::WangBall, &p, Family::WangBall, 0.0, &mut q)?);
/// assert_eq!(q, [0.0, 3.0, -1.0, 5.0, 1.0, 4.0]);
/// let p7 = [0.0_f64, 3.0, -1.0, 7.0, 5.0, 1.0, 4.0];      // P3 ≠ (P2 + P4)/2
/// assert!(!algorithms::reduce_exact(Family::WangBall, &p7, Family::WangBall, 1e-12, &mut q)?);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn reduce_exact<P: Point>(
    family: Family,
    points: &[P],
    target: Family,
    tol: P::Scalar,
    out: &mut [P],
) -> Result<bool, Error> {
    let n = check_reduction(family, points, target, out)?;
    check_finite("points", points)?;
    let (lead, scale) = lead_and_scale(family, points);
    let within = lead.max_abs() <= tol * scale; // false for NaN
    if !within {
        return Ok(false);
    }
    let m = n / 2;
    let mut tmp = [P::ORIGIN; MAX_POINTS];
    let res = &mut tmp[..n];
    match (family, target) {
        (Family::WangBall, Family::WangBall) if n % 2 == 0 => {
            res[..m].copy_from_slice(&points[..m]);
            res[m..].copy_from_slice(&points[m + 1..]);
        }
        (Family::WangBall, Family::WangBall) | (Family::SaidBall, Family::SaidBall)
            if n % 2 == 1 =>
        {
            res[..m].copy_from_slice(&points[..m]);
            res[m] = (points[m] + points[m + 1]) * P::Scalar::HALF;
            res[m + 1..].copy_from_slice(&points[m + 2..]);
        }
        _ => {
            let mut v = [P::ORIGIN; MAX_POINTS];
            to_bezier_unchecked(family, points, &mut v[..=n]);
            reduce_from_bezier(&v[..=n], target, res);
        }
    }
    check_finite("out", res)?;
    out.copy_from_slice(res);
    Ok(true)
}

/// Best degree reduction with both end points kept: writes to `out` (`n` points) the
/// control points in `target` of the degree-`(n − 1)` curve `R` with `R(0) = c(0)`,
/// `R(1) = c(1)` that minimises the continuous `L²` error `∫₀¹ |c(t) − R(t)|² dt`, and returns
/// that error (module docs: the error is a multiple of `t(1−t)·P_(n−2)^(2,2)(2t−1)`, so the
/// solution is explicit; no linear system is solved). When `c` already has degree `n − 1`
/// the result is its exact reduction and the error 0 (up to rounding). `n ≥ 2`.
///
/// ```
/// use ballcurve::{algorithms, Family};
/// // the quadratic 0, 1, 0 (t ↦ 2t(1−t)) by a line through its end points: R = 0,
/// // error ∫ 4t²(1−t)² = 2/15
/// let mut r = [1.0_f64; 2];
/// let e = algorithms::reduce_best(Family::Bernstein, &[0.0, 1.0, 0.0], Family::Bernstein, &mut r)?;
/// assert_eq!(r, [0.0, 0.0]);
/// approx::assert_abs_diff_eq!(e.l2_squared, 2.0 / 15.0, epsilon = 1e-15);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn reduce_best<P: Point>(
    family: Family,
    points: &[P],
    target: Family,
    out: &mut [P],
) -> Result<ReductionError<P::Scalar>, Error> {
    let n = check_reduction(family, points, target, out)?;
    check_finite("points", points)?;
    let mut v = [P::ORIGIN; MAX_POINTS];
    let v = &mut v[..=n];
    to_bezier_unchecked(family, points, v);
    // γ = −Δⁿ V_0 / C(2n, n − 2): the Bernstein lead, one formula with every family's.
    let lead = lead_and_scale(Family::Bernstein, v).0;
    let gamma = lead * P::Scalar::from_f64(-1.0 / binomial(2 * n, n - 2) as f64);
    let mut jmax = 0.0f64;
    for (i, vi) in v.iter_mut().enumerate().take(n) {
        if i == 0 {
            continue;
        }
        let mag = (binomial(n, i - 1) * binomial(n, i + 1)) as f64 / binomial(n, i) as f64;
        let j = if (n - 1 - i) % 2 == 0 { mag } else { -mag };
        jmax = jmax.max(mag);
        *vi = *vi - gamma * P::Scalar::from_f64(j);
    }
    let mut res = [P::ORIGIN; MAX_POINTS];
    reduce_from_bezier(v, target, &mut res[..n]);
    check_finite("out", &res[..n])?;
    out.copy_from_slice(&res[..n]);
    let k = (n - 2) as f64;
    let norm = (k + 1.0) * (k + 2.0) / ((2.0 * k + 5.0) * (k + 3.0) * (k + 4.0));
    let mut g2 = P::Scalar::ZERO;
    for d in 0..P::DIM {
        let g = gamma.coord(d);
        g2 = g2 + g * g;
    }
    Ok(ReductionError {
        l2_squared: g2 * P::Scalar::from_f64(norm),
        bound: gamma.max_abs() * P::Scalar::from_f64(jmax),
    })
}

/// [`reduce_exact`] on a [`Curve`]: `Some` curve of degree `n − 1` in `target` when the curve
/// is of lower degree (relative tolerance `tol`), `None` otherwise.
///
/// ```
/// use ballcurve::{algorithms, Curve, Family};
/// let c = Curve::wang_ball(&[0.0_f64, 3.0, -1.0, 2.0, 5.0, 1.0, 4.0])?;
/// let r = algorithms::reduce_exact_curve(&c, Family::Bernstein, 1e-14)?.expect("quintic");
/// approx::assert_abs_diff_eq!(r.eval(0.3), c.eval(0.3), epsilon = 1e-13);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn reduce_exact_curve<P: Point>(
    curve: &Curve<P>,
    target: Family,
    tol: P::Scalar,
) -> Result<Option<Curve<P>>, Error> {
    let n = curve.degree();
    let mut q = [P::ORIGIN; MAX_POINTS];
    let q = &mut q[..n];
    if reduce_exact(curve.family(), curve.points(), target, tol, q)? {
        Ok(Some(Curve::new(target, q)?))
    } else {
        Ok(None)
    }
}

/// [`reduce_best`] on a [`Curve`]: the best end-point-preserving `L²` approximation of degree
/// `n − 1` in `target`, and its error.
///
/// ```
/// use ballcurve::{algorithms, AlphaCurve, Family};
/// let c = AlphaCurve::new([0.0_f64, 3.0, -1.0, 7.0, 5.0, 1.0, 4.0], 0.5)?.to_curve();
/// let (r, err) = algorithms::reduce_best_curve(&c, Family::Alpha(0.5))?;
/// assert_eq!((r.degree(), r.eval(0.0), r.eval(1.0)), (5, 0.0, 4.0));
/// assert!(err.l2_squared > 0.0);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn reduce_best_curve<P: Point>(
    curve: &Curve<P>,
    target: Family,
) -> Result<(Curve<P>, ReductionError<P::Scalar>), Error> {
    let n = curve.degree();
    let mut q = [P::ORIGIN; MAX_POINTS];
    let q = &mut q[..n];
    let err = reduce_best(curve.family(), curve.points(), target, q)?;
    Ok((Curve::new(target, q)?, err))
}
