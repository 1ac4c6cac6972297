//! Local tension: a new shape parameter for one segment, with its end derivatives kept.

use super::ends::end_form;
use super::{Continuity, Spline};
use crate::basis::MAX_POINTS;
use crate::error::{check_finite, Error};
use crate::point::{Point, Scalar};
use crate::Curve;

impl<P: Point> Spline<P> {
    /// Gives segment `index` the shape parameter `parameter` and moves its inner control
    /// points so that both its end derivatives stay exactly as they were (by the closed forms
    /// of the module docs), which keeps every join's continuity:
    ///
    /// - G⁰: the points are kept;
    /// - G¹, C¹: `p′` kept: `b₁ ← b₀ + (a/a′)(b₁ − b₀)` with the old and new factors `a`,
    ///   `a′`, and likewise `bₙ₋₁` (degree `n ≥ 3`);
    /// - G², C²: also `p″` kept: `b₂ ← (p″(0) − Σ_(i≠2) c′ᵢ bᵢ)/c′₂` with the new
    ///   coefficients `c′` (including the far end point for the α family), and likewise
    ///   `bₙ₋₂` (degree `n ≥ 5`, so that the four moved points are distinct).
    ///
    /// The segment's shape changes only through the points left in place, and only if their
    /// basis functions depend on the parameter: at degree 5 under G²/C² (and degree 3 under
    /// G¹/C¹) the end data fix every inner point, and for the sextic β family under G²/C²
    /// the one point left, `b₃`, multiplies `20t³s³` for every β — in these cases the curve
    /// stays the same Hermite curve and only its control points and parameter change. Use a
    /// higher degree (or the α family at degree 6) for a visible tension handle.
    ///
    /// Errors: `index` out of range ([`Error::Range`]); a classic family
    /// ([`Error::Unsupported`]); an inadmissible parameter ([`Error::Parameter`]); a degree
    /// too low for the continuity ([`Error::Degree`]); a non-finite result. On error the
    /// spline is unchanged.
    pub fn set_parameter(&mut self, index: usize, parameter: f64) -> Result<(), Error> {
        let seg = *self.segments.get(index).ok_or(Error::Range {
            name: "index",
            value: index as f64,
            allowed: "a segment index below the number of segments",
        })?;
        let old = seg.family();
        if old.parameter().is_none() {
            return Err(Error::Unsupported {
                name: "segments",
                given: old.name(),
                allowed: "segments of Family::Alpha or Family::Beta",
            });
        }
        let new = old.with_parameter(parameter);
        let n = seg.degree();
        new.validate(n)?;
        let level = match self.continuity {
            Continuity::G0 => 0,
            Continuity::G1 | Continuity::C1 => 1,
            Continuity::G2 | Continuity::C2 => 2,
        };
        let min = [1, 3, 5][level];
        if n < min {
            return Err(Error::Degree {
                degree: n,
                min,
                max: crate::basis::MAX_DEGREE,
            });
        }
        let (fo, fnew) = (end_form(old, n), end_form(new, n));
        let s = |x: f64| P::Scalar::from_f64(x);
        let old_pts = seg.points();
        let mut b = [P::ORIGIN; MAX_POINTS];
        b[..=n].copy_from_slice(old_pts);
        // Index maps of the two ends: start i ↦ i, end i ↦ n − i.
        let ends: [fn(usize, usize) -> usize; 2] = [|_, i| i, |n, i| n - i];
        if level >= 1 {
            for map in ends {
                let (e0, e1) = (map(n, 0), map(n, 1));
                b[e1] = b[e0] + (old_pts[e1] - old_pts[e0]) * s(fo.a / fnew.a);
            }
        }
        if level == 2 {
            for map in ends {
                let mut target = P::ORIGIN;
                for (i, &c) in fo.c.iter().enumerate().take(n + 1) {
                    target = target + old_pts[map(n, i)] * s(c);
                }
                let mut rest = P::ORIGIN;
                for (i, &c) in fnew.c.iter().enumerate().take(n + 1) {
                    if i != 2 {
                        rest = rest + b[map(n, i)] * s(c);
                    }
                }
                b[map(n, 2)] = (target - rest) * s(1.0 / fnew.c[2]);
            }
        }
        check_finite("points", &b[..=n])?;
        self.segments[index] = Curve::new(new, &b[..=n])?;
        Ok(())
    }
}
