//! Automatic segmentation: a G¹ spline within a distance tolerance of every data point
//! (feature `std`), in the manner of Schneider's algorithm (Graphics Gems, 1990).
//!
//! A range of data points is fitted with one curve ([`fit_curve`](super::fit_curve)'s least
//! squares and Newton reparametrization) whose end tangents are constrained to directions
//! estimated from the data — the chord to the neighbour at the two ends of the data, the
//! central difference `dᵢ₊₁ − dᵢ₋₁` at a split point — so that adjacent pieces share their
//! tangent direction (G¹). A range *fits* when every point is within `tol` by the
//! Newton-refined bound `|p(tⱼ) − dⱼ|`. Segmentation is greedy: from the current start, the
//! range is doubled until it no longer fits and then bisected to the longest range that does
//! (Schneider splits at the worst point instead, which for constrained end tangents tends to
//! cut short pieces near the ends; the greedy longest fit needs fewer pieces on the same
//! data). A range of two points is met exactly, so every step advances; the pieces are
//! returned in order on the knots `0, 1, …, k`.

use super::curve_fit::{check_inputs, fit_bezier};
use crate::basis::Family;
use crate::error::Error;
use crate::point::Point;
use crate::spline::{Continuity, Spline};
use crate::Curve;

/// Fits a G¹ spline of `family` and `degree` (`≥ 3`) to `data` so that every data point is
/// within `tol` of it (module docs); the segment count is what the data need.
///
/// Errors: those of [`fit_curve`](super::fit_curve), and [`Error::Degree`] below degree 3.
///
/// ```
/// use ballcurve::{fit, Family, glam::DVec2};
/// let data: Vec<DVec2> = (0..=200).map(|i| i as f64 * 0.05)
///     .map(|a| DVec2::new(a.cos(), a.sin()) * (1.0 + 0.1 * a)).collect();
/// let s = fit::fit_spline(&data, Family::Beta(0.5), 6, 1e-3)?;
/// assert!(s.len() >= 1);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn fit_spline<P: Point>(
    data: &[P],
    family: Family,
    degree: usize,
    tol: f64,
) -> Result<Spline<P>, Error> {
    check_inputs(data, family, degree, tol)?;
    if degree < 3 {
        return Err(Error::Degree {
            degree,
            min: 3,
            max: crate::basis::MAX_DEGREE,
        });
    }
    let last = data.len() - 1;
    let direction = |i: usize| -> P {
        if i == 0 {
            data[1] - data[0]
        } else if i == last {
            data[last] - data[last - 1]
        } else {
            let c = data[i + 1] - data[i - 1];
            if c != P::ORIGIN {
                c
            } else {
                data[i] - data[i - 1]
            }
        }
    };
    let fit = |a: usize, b: usize| {
        fit_bezier(
            &data[a..=b],
            degree,
            Some((direction(a), direction(b))),
            tol,
        )
    };
    let mut segments = Vec::new();
    let mut a = 0;
    while a < last {
        // The longest range [a, b] that fits: double the length until a fit fails, then
        // bisect between the last success and the failure. [a, a + 1] always fits.
        let mut good = (a + 1, fit(a, a + 1)?);
        let mut bad = None;
        let mut len = 2;
        while good.0 < last {
            let b = (a + len).min(last);
            let f = fit(a, b)?;
            if f.max_error <= tol {
                good = (b, f);
                len *= 2;
            } else {
                bad = Some(b);
                break;
            }
        }
        if let Some(mut hi) = bad {
            while hi - good.0 > 1 {
                let mid = good.0 + (hi - good.0) / 2;
                let f = fit(a, mid)?;
                if f.max_error <= tol {
                    good = (mid, f);
                } else {
                    hi = mid;
                }
            }
        }
        segments.push(Curve::from_bezier(family, &good.1.bezier[..=degree])?);
        a = good.0;
    }
    let knots = (0..=segments.len()).map(|i| i as f64).collect();
    Spline::with_knots(segments, knots, Continuity::G1)
}
