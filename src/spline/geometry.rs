//! The geometry toolkit on splines, by delegation to the segments
//! ([`crate::geometry`]): bounding box, nearest point, arc length, flattening, cubic
//! export and SVG path data.

use std::string::String;

use super::Spline;
use crate::error::Error;
use crate::geometry::{check_tol, svg, GeoPoint, Planar, Vector};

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

    /// The arc length `∫ |s′(u)| du` of the whole spline within `tol` (absolute, length
    /// units): the sum of the segments' [`Curve::arc_length`](crate::Curve::arc_length)
    /// with the budget `tol / k` each (`k` segments), so the errors add up to at most `tol`
    /// (a segment's length does not depend on its knot interval).
    ///
    /// Errors: [`Error::Range`] for a `tol` that is not finite and `> 0`.
    ///
    /// ```
    /// use ballcurve::{Family, glam::DVec2, spline::{Continuity, Ends, Spline}};
    /// let data = [(0., 0.), (1., 0.), (3., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let s = Spline::interpolate(Family::Alpha(0.5), 6, &data, Continuity::C2, Ends::Natural)?;
    /// assert!((s.arc_length(1e-12)? - 3.0).abs() <= 1e-12); // a straight spline
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn arc_length(&self, tol: f64) -> Result<f64, Error> {
        let tol = check_tol("tol", tol)?;
        // A budget that underflows is raised to the smallest normal number: far below the
        // rounding level every segment's length is raised to anyway.
        let share = (tol / self.segments.len() as f64).max(f64::MIN_POSITIVE);
        self.segments.iter().map(|c| c.arc_length(share)).sum()
    }

    /// Calls `f` for the vertices of a polyline from `s(u₀)` to `s(u_k)` within Hausdorff
    /// distance `tol` of the spline: each segment's
    /// [`Curve::flatten`](crate::Curve::flatten) in turn, a join point given once when the
    /// segments meet exactly there (otherwise both ends: the polyline bridges the gap, which
    /// the continuity check bounds by rounding).
    ///
    /// Errors: [`Error::Range`] for a `tol` that is not finite and `> 0` (before any call of
    /// `f`).
    ///
    /// ```
    /// use ballcurve::{Family, glam::DVec2, spline::{Continuity, Ends, Spline}};
    /// let data = [(0., 0.), (1., 1.), (2., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let s = Spline::interpolate(Family::Beta(0.5), 6, &data, Continuity::C2, Ends::Natural)?;
    /// let mut line = Vec::new();
    /// s.flatten(1e-3, |p| line.push(p))?;
    /// assert_eq!(line[0], data[0]);
    /// assert_eq!(*line.last().unwrap(), data[2]);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn flatten(&self, tol: f64, mut f: impl FnMut(P)) -> Result<(), Error> {
        let tol = check_tol("tol", tol)?;
        let mut last: Option<P> = None;
        for c in &self.segments {
            let mut start = true;
            c.flatten(tol, |p| {
                let repeat = start && last == Some(p);
                start = false;
                if !repeat {
                    f(p);
                    last = Some(p);
                }
            })?;
        }
        Ok(())
    }

    /// Calls `f` for cubic Bézier pieces within Hausdorff distance `tol` of the spline, each
    /// starting where the previous one ends (bit for bit): each segment's
    /// [`Curve::to_cubics`](crate::Curve::to_cubics) in turn, and where two segments do not
    /// meet exactly, a straight piece between their ends.
    ///
    /// Errors: [`Error::Range`] for a `tol` that is not finite and `> 0` (before any call of
    /// `f`).
    ///
    /// ```
    /// use ballcurve::{Family, glam::DVec2, spline::{Continuity, Ends, Spline}};
    /// let data = [(0., 0.), (1., 1.), (2., 0.), (3., 1.)].map(|(x, y)| DVec2::new(x, y));
    /// let s = Spline::interpolate(Family::Alpha(0.5), 6, &data, Continuity::C2, Ends::Natural)?;
    /// let mut pieces = Vec::new();
    /// s.to_cubics(1e-6, |c| pieces.push(c))?;
    /// assert!(pieces.windows(2).all(|w| w[0][3] == w[1][0]));
    /// assert_eq!((pieces[0][0], pieces.last().unwrap()[3]), (data[0], data[3]));
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn to_cubics(&self, tol: f64, mut f: impl FnMut([P; 4])) -> Result<(), Error> {
        let tol = check_tol("tol", tol)?;
        let mut last: Option<P> = None;
        for c in &self.segments {
            let mut start = true;
            c.to_cubics(tol, |piece| {
                if start {
                    start = false;
                    if let Some(a) = last.filter(|&a| a != piece[0]) {
                        f(line_piece(a, piece[0]));
                    }
                }
                f(piece);
                last = Some(piece[3]);
            })?;
        }
        Ok(())
    }
}

/// The straight segment from `a` to `b` as a cubic Bézier piece (control points at thirds;
/// the ends exactly `a` and `b`).
fn line_piece<P: GeoPoint>(a: P, b: P) -> [P; 4] {
    let (fa, fb) = (a.to_f64v(), b.to_f64v());
    let d = fb - fa;
    [
        a,
        P::from_f64v(fa + d * (1.0 / 3.0)),
        P::from_f64v(fa + d * (2.0 / 3.0)),
        b,
    ]
}

impl<P: Planar> Spline<P> {
    /// The spline as SVG path data, `M x y C x₁ y₁ x₂ y₂ x₃ y₃ C …`, from
    /// [`to_cubics`](Self::to_cubics): within Hausdorff distance `tol` of the spline, numbers
    /// as [`Curve::to_svg_path`](crate::Curve::to_svg_path) writes them.
    ///
    /// Errors as [`to_cubics`](Self::to_cubics).
    ///
    /// ```
    /// use ballcurve::{Family, glam::DVec2, spline::{Continuity, Ends, Spline}};
    /// let data = [(0., 0.), (1., 1.), (2., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let s = Spline::interpolate(Family::Alpha(0.5), 6, &data, Continuity::C2, Ends::Natural)?;
    /// let d = s.to_svg_path(1e-3)?;
    /// assert!(d.starts_with("M0 0 C") && d.ends_with(" 2 0"));
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn to_svg_path(&self, tol: f64) -> Result<String, Error> {
        let tol = check_tol("tol", tol)?;
        svg::path_data(self.segments[0].bezier_points()[0], |f| {
            self.to_cubics(tol, f)
        })
    }
}
