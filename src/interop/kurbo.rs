//! [kurbo](https://docs.rs/kurbo) integration (feature `kurbo`): a 2D `f64` curve
//! ([`Curve<DVec2>`], and the sextic [`AlphaCurve<DVec2>`]/[`BetaCurve<DVec2>`] through
//! `to_curve()`) is usable wherever kurbo takes a curve or a shape.
//!
//! | kurbo trait | implemented by | contract notes |
//! |---|---|---|
//! | [`ParamCurve`] | [`Curve::eval`]; `subsegment` = the piece re-expressed in the same family | the piece of an admissible curve is exact in its family up to rounding; if the family's conversion of the piece fails (it cannot for finite ranges), the piece is returned as a Bézier curve |
//! | [`ParamCurveDeriv`] | [`Curve::hodograph`] (a Bézier curve of degree `n − 1`) | `DerivResult = Curve<DVec2>` |
//! | [`ParamCurveArclen`] | [`Curve::arc_length`], [`Curve::inverse_arc_length`] | `accuracy` is the absolute length error, as in kurbo; a non-positive or non-finite `accuracy` is replaced by `1e-12 · (1 + polygon length)` (kurbo's traits cannot fail) |
//! | [`ParamCurveArea`] | [`Curve::signed_area`] minus the chord term `½(x(1)·y(0) − y(1)·x(0))` | kurbo's signed area of a segment is the shoelace integral `½∫(x y′ − y x′) dt` **without** the closing chord; ours closes the region with the chord |
//! | [`ParamCurveNearest`] | [`Curve::nearest`] | `accuracy` as above; returns kurbo's `Nearest { distance_sq, t }` |
//! | [`ParamCurveCurvature`] | `−`[`Curve::curvature`] | kurbo's sign convention is `p″ × p′ / |p′|³`, the opposite of ours (positive when turning counter-clockwise) |
//! | [`Shape`] | [`Curve::to_cubics`] pieces as `MoveTo`, `CurveTo`… | like kurbo's `CubicBez`: an open curve, `area() = 0`, `winding() = 0`, `perimeter` = arc length, `bounding_box` = [`Curve::bounding_box`] |
//!
//! The sextic [`AlphaCurve<DVec2>`] and [`BetaCurve<DVec2>`] implement the same traits by
//! delegation to `to_curve()`; their `subsegment` stays in the type (same shape parameter,
//! control points `P = V·M⁻¹` of the piece) and their `DerivResult` is the hodograph as a
//! Bézier [`Curve<DVec2>`].
//!
//! **Not implemented: `ParamCurveExtrema`.** Its contract caps the extrema at
//! `MAX_EXTREMA = 4` (enough for cubics); a degree-`n` curve has up to `2(n − 1)` in 2D, so the
//! trait cannot be honoured. Use the inherent [`Curve::extrema`] (a [`FixedVec`] of every
//! extremum) and [`Curve::bounding_box`] instead.
//!
//! [`Shape::path_elements`]'s `tolerance` is the cubic export's Hausdorff tolerance
//! ([`Curve::to_cubics`]); a non-positive or non-finite tolerance is replaced as for
//! `accuracy`. [`Curve::to_bezpath`] is the fallible form.
//!
//! [`AlphaCurve<DVec2>`]: crate::AlphaCurve
//! [`BetaCurve<DVec2>`]: crate::BetaCurve
//! [`FixedVec`]: crate::geometry::FixedVec

extern crate std;
use std::vec::Vec;

use core::ops::Range;

use glam::DVec2;
use kurbo::{
    BezPath, Nearest, ParamCurve, ParamCurveArclen, ParamCurveArea, ParamCurveCurvature,
    ParamCurveDeriv, ParamCurveNearest, PathEl, Point, Rect, Shape,
};

use crate::basis::Family;
use crate::curve::Curve;
use crate::error::Error;

#[inline]
fn pt(p: DVec2) -> Point {
    Point::new(p.x, p.y)
}

#[inline]
fn vec(p: Point) -> DVec2 {
    DVec2::new(p.x, p.y)
}

/// `accuracy` when usable, else a tight default for the curve's size (kurbo's traits cannot
/// return an error).
fn accuracy(c: &Curve<DVec2>, accuracy: f64) -> f64 {
    if accuracy.is_finite() && accuracy > 0.0 {
        accuracy
    } else {
        let size: f64 = c
            .bezier_points()
            .windows(2)
            .map(|w| (w[1] - w[0]).length())
            .sum();
        1e-12 * (1.0 + size)
    }
}

impl Curve<DVec2> {
    /// The curve as a kurbo [`BezPath`] of cubic pieces within Hausdorff distance `tol`
    /// ([`Curve::to_cubics`]): `MoveTo(p(0))`, then one `CurveTo` per piece. Errors for a
    /// `tol` that is not finite and `> 0`.
    ///
    /// ```
    /// use ballcurve::{Curve, glam::DVec2};
    /// let pts = [(0., 0.), (1., 2.), (3., 2.), (4., 0.)].map(|(x, y)| DVec2::new(x, y));
    /// let path = Curve::bezier(&pts)?.to_bezpath(1e-6)?;
    /// assert_eq!(path.elements().len(), 2); // a cubic exports as itself
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn to_bezpath(&self, tol: f64) -> Result<BezPath, Error> {
        let mut path = BezPath::new();
        path.move_to(pt(self.bezier_points()[0]));
        self.to_cubics(tol, |[_, a, b, c]: [DVec2; 4]| {
            path.curve_to(pt(a), pt(b), pt(c))
        })?;
        Ok(path)
    }
}

impl ParamCurve for Curve<DVec2> {
    #[inline]
    fn eval(&self, t: f64) -> Point {
        pt(Curve::eval(self, t))
    }

    fn subsegment(&self, range: Range<f64>) -> Self {
        let v = crate::geometry::bezier::Bez::<DVec2>::new(self.bezier_points())
            .subsegment(range.start, range.end);
        Curve::from_bezier(self.family(), v.points())
            .or_else(|_| Curve::from_bezier(Family::Bernstein, v.points()))
            .unwrap_or(*self)
    }

    #[inline]
    fn start(&self) -> Point {
        pt(self.points()[0])
    }

    #[inline]
    fn end(&self) -> Point {
        pt(self.points()[self.degree()])
    }
}

impl ParamCurveDeriv for Curve<DVec2> {
    type DerivResult = Curve<DVec2>;

    #[inline]
    fn deriv(&self) -> Curve<DVec2> {
        self.hodograph()
    }
}

impl ParamCurveArclen for Curve<DVec2> {
    fn arclen(&self, acc: f64) -> f64 {
        self.arc_length(accuracy(self, acc)).unwrap_or(f64::NAN)
    }

    fn inv_arclen(&self, arclen: f64, acc: f64) -> f64 {
        if arclen.is_nan() {
            return f64::NAN;
        }
        if arclen <= 0.0 {
            return 0.0;
        }
        let acc = accuracy(self, acc);
        let total = self.arc_length(acc).unwrap_or(f64::NAN);
        if arclen >= total {
            return 1.0;
        }
        self.inverse_arc_length(arclen, acc).unwrap_or(f64::NAN)
    }
}

impl ParamCurveArea for Curve<DVec2> {
    /// kurbo's convention: `½∫₀¹ (x y′ − y x′) dt` (no closing chord).
    fn signed_area(&self) -> f64 {
        let (p0, p1) = (self.points()[0], self.points()[self.degree()]);
        Curve::signed_area(self) - 0.5 * (p1.x * p0.y - p1.y * p0.x)
    }
}

impl ParamCurveNearest for Curve<DVec2> {
    fn nearest(&self, p: Point, acc: f64) -> Nearest {
        match Curve::nearest(self, vec(p), accuracy(self, acc)) {
            Ok((t, d)) => Nearest {
                distance_sq: d * d,
                t,
            },
            Err(_) => Nearest {
                distance_sq: f64::NAN,
                t: f64::NAN,
            },
        }
    }
}

impl ParamCurveCurvature for Curve<DVec2> {
    /// kurbo's sign convention: `p″ × p′ / |p′|³` (negative when turning counter-clockwise).
    #[inline]
    fn curvature(&self, t: f64) -> f64 {
        -Curve::curvature(self, t)
    }
}

impl Shape for Curve<DVec2> {
    type PathElementsIter<'iter> = std::vec::IntoIter<PathEl>;

    fn path_elements(&self, tolerance: f64) -> Self::PathElementsIter<'_> {
        let mut els = Vec::new();
        els.push(PathEl::MoveTo(pt(self.bezier_points()[0])));
        let tol = accuracy(self, tolerance);
        let _ = self.to_cubics(tol, |[_, a, b, c]: [DVec2; 4]| {
            els.push(PathEl::CurveTo(pt(a), pt(b), pt(c)))
        });
        els.into_iter()
    }

    /// 0: an open curve has no interior (as kurbo's `CubicBez`).
    fn area(&self) -> f64 {
        0.0
    }

    fn perimeter(&self, acc: f64) -> f64 {
        self.arclen(acc)
    }

    /// 0: an open curve has no interior (as kurbo's `CubicBez`).
    fn winding(&self, _pt: Point) -> i32 {
        0
    }

    fn bounding_box(&self) -> Rect {
        let [lo, hi] = Curve::bounding_box(self);
        Rect::new(lo.x, lo.y, hi.x, hi.y)
    }
}

/// The kurbo traits of a sextic curve type, by delegation to its [`Curve`].
macro_rules! sextic_kurbo {
    ($ty:ident, $param:ident) => {
        impl crate::$ty<DVec2> {
            /// [`Curve::to_bezpath`] of the curve: cubic pieces within Hausdorff distance
            /// `tol`. Errors for a `tol` that is not finite and `> 0`.
            pub fn to_bezpath(&self, tol: f64) -> Result<BezPath, Error> {
                self.to_curve().to_bezpath(tol)
            }
        }

        impl ParamCurve for crate::$ty<DVec2> {
            #[inline]
            fn eval(&self, t: f64) -> Point {
                pt(crate::$ty::eval(self, t))
            }

            fn subsegment(&self, range: Range<f64>) -> Self {
                let v = crate::geometry::bezier::Bez::<DVec2>::new(&self.to_bezier())
                    .subsegment(range.start, range.end);
                let mut w = [DVec2::ZERO; 7];
                w.copy_from_slice(v.points());
                crate::$ty::from_bezier(w, self.$param()).unwrap_or(*self)
            }

            #[inline]
            fn start(&self) -> Point {
                pt(self.points()[0])
            }

            #[inline]
            fn end(&self) -> Point {
                pt(self.points()[6])
            }
        }

        impl ParamCurveDeriv for crate::$ty<DVec2> {
            type DerivResult = Curve<DVec2>;

            #[inline]
            fn deriv(&self) -> Curve<DVec2> {
                self.hodograph()
            }
        }

        impl ParamCurveArclen for crate::$ty<DVec2> {
            fn arclen(&self, acc: f64) -> f64 {
                self.to_curve().arclen(acc)
            }

            fn inv_arclen(&self, arclen: f64, acc: f64) -> f64 {
                self.to_curve().inv_arclen(arclen, acc)
            }
        }

        impl ParamCurveArea for crate::$ty<DVec2> {
            fn signed_area(&self) -> f64 {
                ParamCurveArea::signed_area(&self.to_curve())
            }
        }

        impl ParamCurveNearest for crate::$ty<DVec2> {
            fn nearest(&self, p: Point, acc: f64) -> Nearest {
                ParamCurveNearest::nearest(&self.to_curve(), p, acc)
            }
        }

        impl ParamCurveCurvature for crate::$ty<DVec2> {
            #[inline]
            fn curvature(&self, t: f64) -> f64 {
                ParamCurveCurvature::curvature(&self.to_curve(), t)
            }
        }
    };
}

sextic_kurbo!(AlphaCurve, alpha);
sextic_kurbo!(BetaCurve, beta);
