//! Geometry of every curve: bounding box, arc length, area, curvature, nearest point,
//! intersections, flattening and cubic export — for every [`Family`](crate::Family) and
//! degree `1 ≤ n ≤ 24`.
//!
//! Every operation works on the curve's cached Bézier polygon `V = P·M` (paper eq. 6, 14),
//! converted once to `f64` ([`GeoPoint::F64`]): the same answers for every family, and the
//! Bernstein form's convex-hull and subdivision properties for the guarantees. Each operation
//! is one file; the shared layer below them (Bézier polygons in `f64`, root isolation in
//! Bernstein form, quadrature) is written once.
//!
//! **Tolerances are guarantees**, each documented where it is taken: a distance in length
//! units (arc length, nearest distance, flattening and cubic-export deviation, intersection
//! points), never a hint. A tolerance must be finite and `> 0`, otherwise the call returns
//! [`Error::Range`] naming it.
//!
//! Methods are inherent methods of [`Curve`](crate::Curve) for the point types of
//! [`GeoPoint`] (`DVec2`, `DVec3`, `Vec2`, `Vec3`); the 2D-only ones (area, inflections,
//! intersections) need [`Planar`]. The sextic [`AlphaCurve`](crate::AlphaCurve) and
//! [`BetaCurve`](crate::BetaCurve) reach them through `to_curve()`.
//!
//! Bounded results come in fixed-capacity [`FixedVec`]s (no allocation; capacity from the
//! degree bound of the problem; curve–curve intersections in a [`Tiered`] pair of them, a
//! small one tried first), unbounded output (flattening, cubic pieces) through callbacks.

// The shared layer.
pub(crate) mod bezier;
mod fixed;
pub(crate) mod quadrature;
pub(crate) mod roots;
pub(crate) mod zeros;

// One module per operation (public for their documentation: what each tolerance bounds).
pub mod arclen;
pub mod area;
pub mod bbox;
pub mod cubics;
pub mod curvature;
pub mod flatten;
pub mod inflection;
pub mod intersect;
pub mod nearest;
#[cfg(feature = "std")]
pub mod svg;

pub use bbox::EXTREMA_CAPACITY;
pub use fixed::{FixedVec, Tiered};
pub use inflection::INFLECTION_CAPACITY;
pub use intersect::{
    INTERSECTION_CAPACITY, INTERSECTION_SMALL_CAPACITY, LINE_CAPACITY, SELF_INTERSECTION_CAPACITY,
};

use glam::{DVec2, DVec3, Vec2, Vec3};

use crate::error::Error;
use crate::point::Point;

/// A deterministic stream of uniform numbers in `[0, 1)` for the unit tests (splitmix64).
#[cfg(test)]
pub(crate) fn test_uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = seed;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for glam::DVec2 {}
    impl Sealed for glam::DVec3 {}
    impl Sealed for glam::Vec2 {}
    impl Sealed for glam::Vec3 {}
}

/// An `f64` vector the geometry computes in: `DVec2` or `DVec3`.
pub trait Vector: Point<Scalar = f64> + sealed::Sealed {
    /// Dot product.
    fn dot(self, other: Self) -> f64;
    /// The norm of the cross product: `|a × b|` in 3D, `|a.x b.y − a.y b.x|` in 2D.
    fn cross_norm(self, other: Self) -> f64;
    /// Euclidean length.
    #[inline]
    fn length(self) -> f64 {
        crate::float::Float::sqrt(self.dot(self))
    }
    /// The cross product as the curvature takes it: signed `a.x b.y − a.y b.x` in 2D,
    /// the norm `|a × b|` in 3D (space has no orientation to sign it by).
    fn curvature_cross(self, other: Self) -> f64;
    /// The squared norm of the cross product, `|a × b|² = |a|²|b|² − (a·b)²` without the
    /// cancellation (`(a.x b.y − a.y b.x)²` in 2D).
    fn cross_sq(self, other: Self) -> f64;
    /// Componentwise minimum.
    fn min_v(self, other: Self) -> Self;
    /// Componentwise maximum.
    fn max_v(self, other: Self) -> Self;
}

impl Vector for DVec2 {
    #[inline(always)]
    fn dot(self, o: Self) -> f64 {
        self.x * o.x + self.y * o.y
    }
    #[inline(always)]
    fn cross_norm(self, o: Self) -> f64 {
        let c = self.x * o.y - self.y * o.x;
        if c < 0.0 {
            -c
        } else {
            c
        }
    }
    #[inline(always)]
    fn curvature_cross(self, o: Self) -> f64 {
        self.x * o.y - self.y * o.x
    }
    #[inline(always)]
    fn cross_sq(self, o: Self) -> f64 {
        let c = self.x * o.y - self.y * o.x;
        c * c
    }
    #[inline(always)]
    fn min_v(self, o: Self) -> Self {
        DVec2::min(self, o)
    }
    #[inline(always)]
    fn max_v(self, o: Self) -> Self {
        DVec2::max(self, o)
    }
}

impl Vector for DVec3 {
    #[inline(always)]
    fn dot(self, o: Self) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    #[inline(always)]
    fn cross_norm(self, o: Self) -> f64 {
        let c = self.cross(o);
        crate::float::Float::sqrt(c.x * c.x + c.y * c.y + c.z * c.z)
    }
    #[inline(always)]
    fn curvature_cross(self, o: Self) -> f64 {
        self.cross_norm(o)
    }
    #[inline(always)]
    fn cross_sq(self, o: Self) -> f64 {
        let c = self.cross(o);
        c.x * c.x + c.y * c.y + c.z * c.z
    }
    #[inline(always)]
    fn min_v(self, o: Self) -> Self {
        DVec3::min(self, o)
    }
    #[inline(always)]
    fn max_v(self, o: Self) -> Self {
        DVec3::max(self, o)
    }
}

/// A point type the geometry toolkit takes: `DVec2`, `DVec3` (computed as is) and `Vec2`,
/// `Vec3` (computed in `f64` and rounded back once at the end, so `f32` curves get the same
/// guarantees up to that final rounding).
pub trait GeoPoint: Point + sealed::Sealed {
    /// The `f64` vector of the same dimension.
    type F64: Vector;
    /// The unit roundoff of [`from_f64v`](Self::from_f64v): 0 for `f64` points, `2⁻²⁴` for
    /// `f32` points (what a guaranteed tolerance must leave room for in the output).
    const ROUNDING: f64;
    /// Exact widening to `f64`.
    fn to_f64v(self) -> Self::F64;
    /// Rounding back from `f64`.
    fn from_f64v(v: Self::F64) -> Self;
}

impl GeoPoint for DVec2 {
    const ROUNDING: f64 = 0.0;
    type F64 = DVec2;
    #[inline(always)]
    fn to_f64v(self) -> DVec2 {
        self
    }
    #[inline(always)]
    fn from_f64v(v: DVec2) -> Self {
        v
    }
}

impl GeoPoint for DVec3 {
    const ROUNDING: f64 = 0.0;
    type F64 = DVec3;
    #[inline(always)]
    fn to_f64v(self) -> DVec3 {
        self
    }
    #[inline(always)]
    fn from_f64v(v: DVec3) -> Self {
        v
    }
}

impl GeoPoint for Vec2 {
    const ROUNDING: f64 = 1.0 / 16_777_216.0;
    type F64 = DVec2;
    #[inline(always)]
    fn to_f64v(self) -> DVec2 {
        self.as_dvec2()
    }
    #[inline(always)]
    fn from_f64v(v: DVec2) -> Self {
        v.as_vec2()
    }
}

impl GeoPoint for Vec3 {
    const ROUNDING: f64 = 1.0 / 16_777_216.0;
    type F64 = DVec3;
    #[inline(always)]
    fn to_f64v(self) -> DVec3 {
        self.as_dvec3()
    }
    #[inline(always)]
    fn from_f64v(v: DVec3) -> Self {
        v.as_vec3()
    }
}

/// A planar point type (`DVec2`, `Vec2`): what area, inflections, signed curvature and
/// intersections need.
pub trait Planar: GeoPoint<F64 = DVec2> {}
impl Planar for DVec2 {}
impl Planar for Vec2 {}

/// Checks a tolerance: finite and `> 0`, else [`Error::Range`] naming `name`.
pub(crate) fn check_tol(name: &'static str, tol: f64) -> Result<f64, Error> {
    if tol.is_finite() && tol > 0.0 {
        Ok(tol)
    } else {
        Err(Error::Range {
            name,
            value: tol,
            allowed: "a finite number > 0",
        })
    }
}

/// Checks that a query point is finite, else [`Error::NonFinite`] naming `name`.
pub(crate) fn check_point<V: Vector>(name: &'static str, q: V) -> Result<V, Error> {
    if q.is_finite_point() {
        Ok(q)
    } else {
        Err(Error::NonFinite { name, index: 0 })
    }
}
