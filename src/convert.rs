//! Conversion between control points of any family and Bézier (Bernstein) control points.
//!
//! With the conversion matrix `M` of a family (`f = M·B`, see
//! [`basis::bernstein_matrix`](crate::basis::bernstein_matrix)) a curve `Σ Pᵢ fᵢ` equals the
//! Bézier curve of `V = P·M`, i.e. `V_j = Σᵢ M_ij Pᵢ` (paper eq. 6 and 14). The inverse
//! solves `P·M = V` by Gaussian elimination with partial pivoting; `M` is invertible exactly
//! for admissible parameters ([`crate::domain`]).

use crate::basis::{Family, MAX_POINTS};
use crate::error::{check_finite, check_len, Error};
use crate::point::{Point, Scalar};

/// `V = P·M`: the Bézier control points of the curve with control points `points` in
/// `family` (degree `points.len() − 1`), written to `out` (same length).
///
/// ```
/// use ballcurve::{convert, Family};
/// let p = [0.0_f64, 6.0, 0.0, 0.0, 0.0, 0.0, 0.0];
/// let mut v = [0.0; 7];
/// convert::to_bezier(Family::Alpha(0.0), &p, &mut v)?;
/// assert_eq!(v[1], 2.0);  // V1 = ((4 − 2α) P0 + (2 + 2α) P1) / 6
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn to_bezier<P: Point>(family: Family, points: &[P], out: &mut [P]) -> Result<(), Error> {
    if points.is_empty() {
        return Err(Error::Length {
            name: "points",
            expected: 2,
            actual: 0,
        });
    }
    family.validate(points.len() - 1)?;
    check_len("out", points.len(), out.len())?;
    to_bezier_unchecked(family, points, out);
    Ok(())
}

pub(crate) fn to_bezier_unchecked<P: Point>(family: Family, points: &[P], out: &mut [P]) {
    let n = points.len() - 1;
    for (j, o) in out.iter_mut().enumerate().take(n + 1) {
        let mut acc = P::ORIGIN;
        for (i, p) in points.iter().enumerate() {
            let m = family.bernstein_entry(n, i, j);
            if m != 0.0 {
                acc = acc + *p * P::Scalar::from_f64(m);
            }
        }
        *o = acc;
    }
}

/// The inverse of [`to_bezier`]: control points `P` of `family` with `P·M = V`.
///
/// Fails for non-finite input or an inadmissible parameter (where `M` may be singular).
///
/// ```
/// use ballcurve::{convert, Family};
/// let v = [0.0_f64, 2.0, 0.0, 1.0, 0.0, 0.0, 0.0];
/// let mut p = [0.0; 7];
/// convert::from_bezier(Family::Beta(0.5), &v, &mut p)?;
/// let mut back = [0.0; 7];
/// convert::to_bezier(Family::Beta(0.5), &p, &mut back)?;
/// for (a, b) in back.iter().zip(&v) { approx::assert_abs_diff_eq!(a, b, epsilon = 1e-14); }
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn from_bezier<P: Point>(family: Family, bezier: &[P], out: &mut [P]) -> Result<(), Error> {
    if bezier.is_empty() {
        return Err(Error::Length {
            name: "bezier",
            expected: 2,
            actual: 0,
        });
    }
    family.validate(bezier.len() - 1)?;
    check_len("out", bezier.len(), out.len())?;
    check_finite("bezier", bezier)?;
    from_bezier_unchecked(family, bezier, out);
    Ok(())
}

/// Solves `P·M = V`, i.e. `Mᵀ Pᵀ = Vᵀ`, with partial pivoting (the matrix in `f64`, the
/// right-hand sides as points).
pub(crate) fn from_bezier_unchecked<P: Point>(family: Family, bezier: &[P], out: &mut [P]) {
    let n = bezier.len() - 1;
    let k = n + 1;
    // a[r][c] = Mᵀ[r][c] = M[c][r]
    let mut a = [[0.0f64; MAX_POINTS]; MAX_POINTS];
    for (r, row) in a.iter_mut().enumerate().take(k) {
        for (c, e) in row.iter_mut().enumerate().take(k) {
            *e = family.bernstein_entry(n, c, r);
        }
    }
    let mut rhs = [P::ORIGIN; MAX_POINTS];
    rhs[..k].copy_from_slice(bezier);
    for col in 0..k {
        // pivot
        let mut piv = col;
        let mut best = a[col][col].abs();
        for (r, row) in a.iter().enumerate().take(k) {
            if r > col && row[col].abs() > best {
                best = row[col].abs();
                piv = r;
            }
        }
        a.swap(col, piv);
        rhs.swap(col, piv);
        let d = a[col][col];
        if d == 0.0 {
            continue; // singular: only reachable for inadmissible parameters
        }
        for r in col + 1..k {
            let f = a[r][col] / d;
            if f != 0.0 {
                let pivot_row = a[col];
                for (x, y) in a[r][col..k].iter_mut().zip(&pivot_row[col..k]) {
                    *x -= f * y;
                }
                rhs[r] = rhs[r] - rhs[col] * P::Scalar::from_f64(f);
            }
        }
    }
    for col in (0..k).rev() {
        let mut acc = rhs[col];
        for c in col + 1..k {
            let e = a[col][c];
            if e != 0.0 {
                acc = acc - out[c] * P::Scalar::from_f64(e);
            }
        }
        let d = a[col][col];
        out[col] = if d == 0.0 {
            acc
        } else {
            acc * P::Scalar::from_f64(1.0 / d)
        };
    }
}
