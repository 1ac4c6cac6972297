//! Evaluation algorithms for a curve given by control points.
//!
//! Three independent ways to compute the same point, which the tests cross-check:
//!
//! | function | input | cost (degree n, per coordinate) | notes |
//! |---|---|---|---|
//! | [`basis_sum`] | control points of any [`Family`] | `O(n)` basis values + `n + 1` products | definition (paper eq. 2, 10) |
//! | [`de_casteljau`] | Bézier points | `n(n+1)/2` interpolations | the paper's geometric drawing method |
//! | [`horner`] | Bézier points | `n` multiply-adds + 1 division + `n` for `sⁿ` | Volk–Schumaker scheme; what curves use |
//!
//! [`horner`] evaluates `Σ C(n,i) Vᵢ tⁱ sⁿ⁻ⁱ` as `sⁿ · Σ C(n,i) Vᵢ uⁱ` with `u = t/s` for
//! `t ≤ 1/2`, and as `tⁿ · Σ C(n,i) Vᵢ vⁿ⁻ⁱ` with `v = s/t` otherwise, so `|u|, |v| ≤ 1` on
//! `[0, 1]`: the sum is a convex-like Horner recurrence whose rounding error stays of the order
//! of the polygon size times a few ulps. The curve types cache their Bézier points and use it.

use crate::algorithms::{Interp, Val};
use crate::basis::{check_degree, Family, MAX_POINTS};
use crate::error::Error;
use crate::point::{Point, Scalar};

fn check_points<P>(name: &'static str, pts: &[P]) -> Result<(), Error> {
    if pts.is_empty() {
        return Err(Error::Length {
            name,
            expected: 2,
            actual: 0,
        });
    }
    check_degree(pts.len() - 1)
}

/// `Σ Pᵢ fᵢ(t)` over the basis functions of `family` (degree `points.len() − 1`).
///
/// ```
/// use ballcurve::{eval, Family};
/// // cubic Wang-Ball: s², 2ts², 2t²s, t²
/// let p = eval::basis_sum(Family::WangBall, &[0.0_f64, 1.0, 1.0, 0.0], 0.5)?;
/// assert_eq!(p, 0.5);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn basis_sum<P: Point>(family: Family, points: &[P], t: P::Scalar) -> Result<P, Error> {
    check_points("points", points)?;
    family.validate(points.len() - 1)?;
    Ok(basis_sum_unchecked(family, points, t))
}

pub(crate) fn basis_sum_unchecked<P: Point>(family: Family, points: &[P], t: P::Scalar) -> P {
    let n = points.len() - 1;
    let mut f = [P::Scalar::ZERO; MAX_POINTS];
    family.eval_unchecked(n, t, &mut f);
    let mut acc = P::ORIGIN;
    for (p, w) in points.iter().zip(f.iter()) {
        acc = acc + *p * *w;
    }
    acc
}

/// De Casteljau's algorithm on Bézier points: `n` levels of linear interpolation at `t`.
///
/// ```
/// let p = ballcurve::eval::de_casteljau(&[0.0_f64, 1.0, 1.0, 0.0], 0.5)?;
/// assert_eq!(p, 0.75);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn de_casteljau<P: Point>(bezier: &[P], t: P::Scalar) -> Result<P, Error> {
    check_points("bezier", bezier)?;
    Ok(de_casteljau_unchecked(bezier, t))
}

pub(crate) fn de_casteljau_unchecked<P: Point>(bezier: &[P], t: P::Scalar) -> P {
    de_casteljau_scheme(bezier.len() - 1, |i| Val(bezier[i]), t).0
}

/// De Casteljau's `n` levels of interpolation on any [`Interp`] quantity; `p(i)` is Bézier
/// point `i`, `n ≤ 24` (the compensated version runs the same scheme).
#[inline(always)]
pub(crate) fn de_casteljau_scheme<I: Interp>(n: usize, p: impl Fn(usize) -> I, t: I::S) -> I {
    let mut w = [p(0); MAX_POINTS];
    for (i, x) in w.iter_mut().enumerate().take(n + 1) {
        *x = p(i);
    }
    for level in 1..=n {
        for i in 0..=n - level {
            w[i] = w[i].lerp(w[i + 1], t);
        }
    }
    w[0]
}

/// Volk–Schumaker Horner scheme for a Bézier curve (module docs): `O(n)` operations.
///
/// ```
/// let p = ballcurve::eval::horner(&[0.0_f64, 1.0, 1.0, 0.0], 0.5)?;
/// assert_eq!(p, 0.75);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn horner<P: Point>(bezier: &[P], t: P::Scalar) -> Result<P, Error> {
    check_points("bezier", bezier)?;
    Ok(horner_unchecked(bezier, t))
}

#[inline]
pub(crate) fn horner_unchecked<P: Point>(bezier: &[P], t: P::Scalar) -> P {
    let n = bezier.len() - 1;
    let one = P::Scalar::ONE;
    let s = one - t;
    // C(n, i), exact (a table row: no divisions in the loop).
    let c = crate::math::binomial_row(n);
    if t <= P::Scalar::HALF {
        // sⁿ Σ C(n,i) Vᵢ (t/s)ⁱ, Horner from i = n down.
        let u = t / s;
        let mut acc = bezier[n];
        let mut sn = one;
        for i in (0..n).rev() {
            acc = acc * u + bezier[i] * P::Scalar::from_f64(c[i]);
            sn = sn * s;
        }
        acc * sn
    } else {
        // tⁿ Σ C(n,i) Vᵢ (s/t)ⁿ⁻ⁱ, Horner from i = 0 up.
        let v = s / t;
        let mut acc = bezier[0];
        let mut tn = one;
        for (b, &ci) in bezier.iter().zip(c).skip(1) {
            acc = acc * v + *b * P::Scalar::from_f64(ci);
            tn = tn * t;
        }
        acc * tn
    }
}

/// Derivative of a Bézier curve at `t`: `n · Σ (Vᵢ₊₁ − Vᵢ) B^(n−1)_i(t)` (Horner on the
/// hodograph). A degree-1 curve has a constant derivative.
///
/// ```
/// let d = ballcurve::eval::horner_deriv(&[0.0_f64, 1.0, 1.0, 0.0], 0.0)?;
/// assert_eq!(d, 3.0);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn horner_deriv<P: Point>(bezier: &[P], t: P::Scalar) -> Result<P, Error> {
    check_points("bezier", bezier)?;
    Ok(horner_deriv_unchecked(bezier, t))
}

#[inline]
pub(crate) fn horner_deriv_unchecked<P: Point>(bezier: &[P], t: P::Scalar) -> P {
    let n = bezier.len() - 1;
    if n == 0 {
        return P::ORIGIN;
    }
    let mut h = [P::ORIGIN; MAX_POINTS];
    hodograph_into(bezier, &mut h);
    horner_unchecked(&h[..n], t)
}

/// Hodograph control points `n (Vᵢ₊₁ − Vᵢ)`, `i < n`, into `out[..n]`.
#[inline]
pub(crate) fn hodograph_into<P: Point>(bezier: &[P], out: &mut [P]) {
    let n = bezier.len() - 1;
    let k = P::Scalar::from_f64(n as f64);
    for i in 0..n {
        out[i] = (bezier[i + 1] - bezier[i]) * k;
    }
}
