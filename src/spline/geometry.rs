//! The geometry toolkit on splines, by delegation to the segments
//! ([`crate::geometry`]): bounding box and nearest point.

use super::Spline;
use crate::error::Error;
use crate::geometry::{GeoPoint, Vector};

impl<P: GeoPoint> Spline<P> {
    /// The axis-aligned bounding box `[lo, hi]` of the spline on `[u₀, u_k]`: the union of the
    /// segments' tight boxes ([`Curve::bounding_box`](crate::Curve::bounding_box)).
    ///
    /// ```
    /// use ballcurve::{Family, glam::DVec2, spline::{Continuity, Ends, Spline}};
    /// let data = [(0., 0.), (1., 1.), (2., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let s = Spline::interpolate(Family::Alpha(0.5), 6, &data, Continuity::C2, Ends::Natural)?;
    /// let [lo, hi] = s.bounding_box();
    /// assert!(lo.x == 0.0 && hi.x == 2.0 && lo.y <= 0.0 && hi.y >= 1.0);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn bounding_box(&self) -> [P; 2] {
        let boxes = self.segments.iter().map(|c| {
            let [lo, hi] = c.bounding_box();
            (lo.to_f64v(), hi.to_f64v())
        });
        let (lo, hi) = boxes
            .reduce(|(a, b), (c, d)| (a.min_v(c), b.max_v(d)))
            .unwrap_or((P::ORIGIN.to_f64v(), P::ORIGIN.to_f64v()));
        [P::from_f64v(lo), P::from_f64v(hi)]
    }

    /// The point of the spline nearest to `q`: `(u, d)` with `u` the global parameter in
    /// `[u₀, u_k]` and `d = |s(u) − q|`, within `tol` of the true minimum distance (the
    /// guarantee of [`Curve::nearest`](crate::Curve::nearest) on each segment). The segment
    /// whose bounding box is closest to `q` is searched first, then every other whose box is
    /// not farther than the best distance found so far (the points of a segment are at least
    /// as far as its box), so the result is the global minimum over all segments.
    ///
    /// Errors: [`Error::Range`] for a `tol` that is not finite and `> 0`,
    /// [`Error::NonFinite`] for a non-finite `q`.
    ///
    /// ```
    /// use ballcurve::{Family, glam::DVec2, spline::{Continuity, Ends, Spline}};
    /// let data = [(0., 0.), (1., 0.), (2., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let s = Spline::interpolate(Family::Beta(0.5), 6, &data, Continuity::C1, Ends::Natural)?;
    /// let (u, d) = s.nearest(DVec2::new(1.5, 1.0), 1e-12)?;
    /// assert!((u - 1.5).abs() < 1e-9 && (d - 1.0).abs() < 1e-12);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn nearest(&self, q: P, tol: f64) -> Result<(f64, f64), Error> {
        let qf = q.to_f64v();
        let gaps: Vec<f64> = self
            .segments
            .iter()
            .map(|c| {
                let [lo, hi] = c.bounding_box();
                (lo.to_f64v().max_v(qf).min_v(hi.to_f64v()) - qf).length()
            })
            .collect();
        // The segment with the closest box first (a good first bound), then all in order.
        let first = (0..gaps.len()).fold(0, |m, i| if gaps[i] < gaps[m] { i } else { m });
        let mut best: Option<(f64, f64)> = None;
        for i in core::iter::once(first).chain((0..gaps.len()).filter(|&i| i != first)) {
            if best.is_some_and(|(_, d)| gaps[i] > d) {
                continue;
            }
            let (t, d) = self.segments[i].nearest(q, tol)?;
            if best.is_none_or(|(_, b)| d < b) {
                let h = self.knots[i + 1] - self.knots[i];
                best = Some((self.knots[i] + t * h, d));
            }
        }
        best.ok_or(Error::Length {
            name: "segments",
            expected: 1,
            actual: 0,
        })
    }
}
