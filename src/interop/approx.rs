//! [`approx`] 0.5 comparisons (feature `approx`): [`AbsDiffEq`], [`RelativeEq`] and
//! [`UlpsEq`] for [`Curve`], [`AlphaCurve`], [`BetaCurve`], [`AlphaBasis`], [`BetaBasis`] and
//! [`Family`].
//!
//! **What is compared**: the *representation* — the same family (the same variant; `Alpha`
//! and `Beta` with approximately equal parameters), the same degree, and approximately equal
//! control points, each pair by the point type's own comparison (for glam vectors: every
//! coordinate, glam's `approx-05` impls, which this feature enables). All three comparisons
//! apply the one tolerance (`epsilon`, `max_relative`, `max_ulps`) to the parameter and to
//! every coordinate.
//!
//! **Not compared**: the cached Bézier polygon `V = P·M`. It is a function of the family and
//! the control points, so comparing it as well would add nothing for curves of one family,
//! and would make curves of *different* families that trace the same shape (a Said-Ball and
//! a β = 0 curve, or `c` and `c.to_family(f)`) compare by their polygons while their families
//! differ. Such curves are not approximately equal here, as they are not `==`; to ask whether
//! two curves trace the same polynomial whatever their families, compare their
//! `bezier_points()` / `to_bezier()` (slices and arrays of glam vectors implement the same
//! traits).
//!
//! The epsilon type is the point type's (`f64` for `DVec2`, `DVec3`, `DVec4` and `f64`
//! points; `f32` for the `f32` vectors, widened exactly to compare the `f64` parameter).
//!
//! ```
//! use approx::{assert_relative_eq, relative_eq, ulps_eq};
//! use ballcurve::{Curve, Family, glam::DVec2};
//! let p = [DVec2::new(0.0, 0.0), DVec2::new(1.0, 2.0), DVec2::new(3.0, 1.0)];
//! let a = Curve::new(Family::Alpha(0.25), &p)?;
//! let b = Curve::new(Family::Alpha(0.25 + 1e-15), &p.map(|q| q * (1.0 + 1e-15)))?;
//! assert!(a != b && relative_eq!(a, b, max_relative = 1e-14));
//! assert!(!relative_eq!(a, b, max_relative = 1e-17));
//! assert!(ulps_eq!(a, a.with_parameter(0.25)?));
//! // The same Bézier polygon in another family: the same shape, not the same curve.
//! let c = a.to_family(Family::Bernstein)?;
//! assert!(!relative_eq!(a, c, max_relative = 1e-9));
//! assert_relative_eq!(a.bezier_points(), c.bezier_points(), max_relative = 1e-14);
//! # Ok::<(), ballcurve::Error>(())
//! ```

use approx::{AbsDiffEq, RelativeEq, UlpsEq};

use crate::basis::{AlphaBasis, BetaBasis, Family};
use crate::curve::{AlphaCurve, BetaCurve, Curve};
use crate::point::Point;

/// The family a basis type stands for (itself for [`Family`]).
trait AsFamily {
    fn as_family(&self) -> Family;
}

impl AsFamily for Family {
    fn as_family(&self) -> Family {
        *self
    }
}

impl AsFamily for AlphaBasis {
    fn as_family(&self) -> Family {
        self.family()
    }
}

impl AsFamily for BetaBasis {
    fn as_family(&self) -> Family {
        self.family()
    }
}

/// Same variant, and for `Alpha`/`Beta` parameters equal by `eq`.
fn family_eq(a: Family, b: Family, eq: impl Fn(f64, f64) -> bool) -> bool {
    match (a, b) {
        (Family::Alpha(x), Family::Alpha(y)) | (Family::Beta(x), Family::Beta(y)) => eq(x, y),
        _ => a.parameter().is_none() && a == b,
    }
}

/// [`family_eq`], the same number of points, and every pair of points equal by `eq`.
fn curve_eq<P>(
    (fa, pa): (Family, &[P]),
    (fb, pb): (Family, &[P]),
    param: impl Fn(f64, f64) -> bool,
    eq: impl Fn(&P, &P) -> bool,
) -> bool {
    family_eq(fa, fb, param) && pa.len() == pb.len() && pa.iter().zip(pb).all(|(a, b)| eq(a, b))
}

/// The three traits for a basis type ([`AsFamily`]) or a curve (`family()`, `points()`), each
/// comparison delegated to [`family_eq`] / [`curve_eq`] with `f64`'s and `P`'s own method.
macro_rules! impl_approx {
    (basis: $($t:ty),*) => {$(
        impl AbsDiffEq for $t {
            type Epsilon = f64;
            #[inline]
            fn default_epsilon() -> f64 {
                f64::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, epsilon: f64) -> bool {
                family_eq(self.as_family(), other.as_family(), |x, y| x.abs_diff_eq(&y, epsilon))
            }
        }

        impl RelativeEq for $t {
            #[inline]
            fn default_max_relative() -> f64 {
                f64::default_max_relative()
            }
            fn relative_eq(&self, other: &Self, epsilon: f64, max_relative: f64) -> bool {
                family_eq(self.as_family(), other.as_family(), |x, y| {
                    x.relative_eq(&y, epsilon, max_relative)
                })
            }
        }

        impl UlpsEq for $t {
            #[inline]
            fn default_max_ulps() -> u32 {
                f64::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, epsilon: f64, max_ulps: u32) -> bool {
                family_eq(self.as_family(), other.as_family(), |x, y| {
                    x.ulps_eq(&y, epsilon, max_ulps)
                })
            }
        }
    )*};
    (curve: $($t:ident),*) => {$(
        impl<P> AbsDiffEq for $t<P>
        where
            P: Point + AbsDiffEq,
            P::Epsilon: Copy + Into<f64>,
        {
            type Epsilon = P::Epsilon;
            #[inline]
            fn default_epsilon() -> P::Epsilon {
                P::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, epsilon: P::Epsilon) -> bool {
                let e = epsilon.into();
                curve_eq(
                    (self.family(), &self.points()[..]),
                    (other.family(), &other.points()[..]),
                    |x, y| x.abs_diff_eq(&y, e),
                    |a, b| a.abs_diff_eq(b, epsilon),
                )
            }
        }

        impl<P> RelativeEq for $t<P>
        where
            P: Point + RelativeEq,
            P::Epsilon: Copy + Into<f64>,
        {
            #[inline]
            fn default_max_relative() -> P::Epsilon {
                P::default_max_relative()
            }
            fn relative_eq(
                &self,
                other: &Self,
                epsilon: P::Epsilon,
                max_relative: P::Epsilon,
            ) -> bool {
                let (e, r) = (epsilon.into(), max_relative.into());
                curve_eq(
                    (self.family(), &self.points()[..]),
                    (other.family(), &other.points()[..]),
                    |x, y| x.relative_eq(&y, e, r),
                    |a, b| a.relative_eq(b, epsilon, max_relative),
                )
            }
        }

        impl<P> UlpsEq for $t<P>
        where
            P: Point + UlpsEq,
            P::Epsilon: Copy + Into<f64>,
        {
            #[inline]
            fn default_max_ulps() -> u32 {
                P::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, epsilon: P::Epsilon, max_ulps: u32) -> bool {
                let e = epsilon.into();
                curve_eq(
                    (self.family(), &self.points()[..]),
                    (other.family(), &other.points()[..]),
                    |x, y| x.ulps_eq(&y, e, max_ulps),
                    |a, b| a.ulps_eq(b, epsilon, max_ulps),
                )
            }
        }
    )*};
}

impl_approx!(basis: Family, AlphaBasis, BetaBasis);
impl_approx!(curve: Curve, AlphaCurve, BetaCurve);
