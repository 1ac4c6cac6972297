//! Bounding box and extrema: the tight axis-aligned box of the curve over `t ∈ [0, 1]`, from the
//! end points and the roots of the hodograph's coordinates (the shared root finder, `geometry/roots.rs`).

use super::bezier::Bez;
use super::roots::{for_each_root_where, Bernstein};
use super::{FixedVec, GeoPoint, Vector};
use crate::curve::Curve;

/// Capacity of [`Curve::extrema`]: 3 coordinates × at most 23 roots of a hodograph coordinate
/// (degree `n − 1 ≤ 23`).
pub const EXTREMA_CAPACITY: usize = 69;

/// Roots closer than this (`64 ε ≈ 1.4e−14`) are one extremum in [`Curve::extrema`] (e.g. a
/// cusp, where every coordinate's derivative vanishes at the same `t`).
const SAME_ROOT: f64 = 64.0 * f64::EPSILON;

/// Coordinate `k` of the hodograph, up to the factor `n`: `dᵢ = Vᵢ₊₁,ₖ − Vᵢ,ₖ` (each difference
/// rounds once, so `|error| ≤ u·|dᵢ|`). `None` for a degree-0 polygon.
pub(crate) fn hodograph_coord<V: Vector, const M: usize, const N: usize>(
    b: &Bez<V, M>,
    k: usize,
) -> Option<Bernstein<N>> {
    let n = b.degree();
    if n == 0 {
        return None;
    }
    let v = b.points();
    Some(Bernstein::from_fn(n - 1, |i| {
        let d = v[i + 1].coord(k) - v[i].coord(k);
        (d, 0.5 * f64::EPSILON * d.abs())
    }))
}

/// The parameters in `(0, 1)` where coordinate `k`'s derivative vanishes (ascending; none for a
/// constant coordinate); with `(maxima, minima)` false, the simple roots where the coordinate
/// has a maximum (its derivative falls), resp. a minimum, are skipped.
pub(crate) fn coord_extrema<V: Vector, const M: usize>(
    b: &Bez<V, M>,
    k: usize,
    wanted: (bool, bool),
    f: impl FnMut(f64),
) {
    // Small arrays for low degrees (the hodograph has n coefficients).
    if !super::roots::COMPACT && b.degree() <= 8 {
        coord_extrema_in::<V, M, 8>(b, k, wanted, f)
    } else if !super::roots::COMPACT {
        coord_extrema_in::<V, M, 25>(b, k, wanted, f)
    } else {
        coord_extrema_in::<V, M, { super::roots::MAX_COEFFS }>(b, k, wanted, f)
    }
}

fn coord_extrema_in<V: Vector, const M: usize, const N: usize>(
    b: &Bez<V, M>,
    k: usize,
    (maxima, minima): (bool, bool),
    mut f: impl FnMut(f64),
) {
    if let Some(h) = hodograph_coord::<V, M, N>(b, k) {
        let want = |falling: bool| if falling { maxima } else { minima };
        for_each_root_where(&h, want, |t| {
            if t > 0.0 && t < 1.0 {
                f(t)
            }
        });
    }
}

/// The tight box `(min, max)` of `b` over `[0, 1]`. Per coordinate: the end points, and — only
/// when the control polygon reaches beyond them (else the convex hull property already proves
/// the end points extreme) — the coordinate at the roots of its derivative.
pub(crate) fn bounding_box_bez<V: Vector, const N: usize>(b: &Bez<V, N>) -> (V, V) {
    let (clo, chi) = b.control_box();
    let (s, e) = (b.start(), b.end());
    let (mut lo, mut hi) = (s.min_v(e), s.max_v(e));
    for k in 0..V::DIM {
        let (mut l, mut h) = (lo.coord(k), hi.coord(k));
        let (below, above) = (clo.coord(k) < l, chi.coord(k) > h);
        if below || above {
            let (x, n) = b.coord(k);
            // Only the side that overhangs can move: maxima for the top, minima for the bottom.
            coord_extrema(b, k, (above, below), |t| {
                let v = crate::eval::horner_unchecked(&x[..=n], t);
                l = l.min(v);
                h = h.max(v);
            });
            lo.set_coord(k, l);
            hi.set_coord(k, h);
        }
    }
    (lo, hi)
}

impl<P: GeoPoint> Curve<P> {
    /// The tight axis-aligned bounding box `[min, max]` of the curve over `t ∈ [0, 1]`.
    ///
    /// Per coordinate the minimum and maximum of the end points and of the coordinate at the
    /// parameters where its derivative vanishes ([`extrema`](Self::extrema)); a coordinate whose
    /// control-polygon range lies within its end points' range (convex hull property of the
    /// Bézier polygon `V = P·M`, paper eq. 6) needs no root finding. Each face is the curve's
    /// coordinate at a computed parameter, so the box is tight up to the rounding of the root
    /// (a few ulps) and of evaluation. `f32` curves are computed in `f64` and rounded to nearest.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // x = t, y = 4t(1 − t): a parabola with its top y = 1 at t = ½.
    /// let c = Curve::bezier(&[DVec2::new(0.0, 0.0), DVec2::new(0.5, 2.0), DVec2::new(1.0, 0.0)])?;
    /// let [lo, hi] = c.bounding_box();
    /// assert_eq!(lo, DVec2::new(0.0, 0.0));
    /// assert!((hi - DVec2::new(1.0, 1.0)).length() < 1e-15);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn bounding_box(&self) -> [P; 2] {
        let v = self.bezier_points();
        // Small polygons for low degrees.
        let (lo, hi) = if v.len() <= 8 {
            bounding_box_bez(&Bez::<P::F64, 8>::from_points(v))
        } else {
            bounding_box_bez(&Bez::<P::F64>::from_points(v))
        };
        [P::from_f64v(lo), P::from_f64v(hi)]
    }

    /// The parameters in the open interval `(0, 1)` where some coordinate's derivative
    /// vanishes (`x′(t) = 0` or `y′(t) = 0` …): the roots of the hodograph's coordinates, found
    /// by the shared Bernstein root isolation, ascending, with roots closer than `64 ε` merged.
    /// A coordinate that is constant along the curve contributes none; a double root (an
    /// inflection of a coordinate) is listed once.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// // x = t, y = 4t(1 − t): y′ = 0 at t = ½, x′ never.
    /// let c = Curve::bezier(&[DVec2::new(0.0, 0.0), DVec2::new(0.5, 2.0), DVec2::new(1.0, 0.0)])?;
    /// assert_eq!(&c.extrema()[..], &[0.5]);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn extrema(&self) -> FixedVec<f64, EXTREMA_CAPACITY> {
        let b: Bez<P::F64> = Bez::from_points(self.bezier_points());
        let mut out: FixedVec<f64, EXTREMA_CAPACITY> = FixedVec::new();
        for k in 0..P::DIM {
            coord_extrema(&b, k, (true, true), |t| {
                out.push(t);
            });
        }
        out.sort_by(|x, y| x.total_cmp(y).is_lt());
        let mut last = f64::NEG_INFINITY;
        out.retain(|&t| {
            let keep = t - last > SAME_ROOT;
            if keep {
                last = t;
            }
            keep
        });
        out
    }
}
