//! The numeric abstractions every algorithm is written against: [`Scalar`] (`f32`, `f64`)
//! and [`Point`] (glam vectors and plain scalars).

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// A floating-point number type the algorithms compute in (`f32` or `f64`).
///
/// Shape parameters and matrix entries are always `f64`; they are converted once with
/// [`Scalar::from_f64`] where a computation runs in `f32`.
pub trait Scalar:
    Copy
    + Debug
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 1/2, the switch point of the Volk–Schumaker scheme.
    const HALF: Self;
    /// Conversion from `f64` (rounding to nearest for `f32`).
    fn from_f64(x: f64) -> Self;
    /// Conversion to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Neither NaN nor infinite.
    fn is_finite(self) -> bool;
    /// Absolute value.
    fn abs(self) -> Self;
}

macro_rules! impl_scalar {
    ($t:ty) => {
        impl Scalar for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const HALF: Self = 0.5;
            #[inline(always)]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                if self < 0.0 {
                    -self
                } else {
                    self
                }
            }
        }
    };
}
impl_scalar!(f32);
impl_scalar!(f64);

/// A point (or vector) of an affine space over [`Point::Scalar`]: what control points are.
///
/// Implemented for glam's `Vec2`, `Vec3`, `Vec3A`, `Vec4`, `DVec2`, `DVec3`, `DVec4` and for
/// the scalars `f32` and `f64` (one-dimensional curves, handy for basis-level work).
pub trait Point:
    Copy
    + Debug
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<<Self as Point>::Scalar, Output = Self>
    + 'static
{
    /// The coordinate type.
    type Scalar: Scalar;
    /// Number of coordinates.
    const DIM: usize;
    /// The origin.
    const ORIGIN: Self;
    /// All coordinates finite.
    fn is_finite_point(&self) -> bool;
    /// Largest absolute coordinate (the ∞-norm).
    fn max_abs(&self) -> Self::Scalar;
    /// Coordinate `k` (`k < DIM`); out-of-range `k` returns 0.
    fn coord(&self, k: usize) -> Self::Scalar;
    /// Sets coordinate `k` (`k < DIM`); out-of-range `k` is ignored.
    fn set_coord(&mut self, k: usize, v: Self::Scalar);
    /// Affine combination `(1 − t)·self + t·other`, computed in that form so that `t = 0`
    /// gives `self` and `t = 1` gives `other` exactly (the form `self + t·(other − self)`
    /// is not exact at `t = 1`).
    #[inline(always)]
    fn lerp_to(self, other: Self, t: Self::Scalar) -> Self {
        self * (<Self::Scalar as Scalar>::ONE - t) + other * t
    }
}

macro_rules! impl_point_glam {
    ($t:ty, $s:ty, $dim:expr, [$($k:tt => $f:ident),*]) => {
        impl Point for $t {
            type Scalar = $s;
            const DIM: usize = $dim;
            const ORIGIN: Self = <$t>::ZERO;
            #[inline(always)]
            fn is_finite_point(&self) -> bool {
                self.is_finite()
            }
            #[inline(always)]
            fn max_abs(&self) -> $s {
                // Branch-free: a running maximum (NaN-ignoring) and a NaN flag, NaN when any
                // coordinate is NaN.
                let (mut m, mut nan): ($s, bool) = (0.0, false);
                $( let a = Scalar::abs(self.$f); m = if a > m { a } else { m }; nan |= a.is_nan(); )*
                if nan { <$s>::NAN } else { m }
            }
            #[inline(always)]
            fn coord(&self, k: usize) -> $s {
                match k { $($k => self.$f,)* _ => 0.0 }
            }
            #[inline(always)]
            fn set_coord(&mut self, k: usize, v: $s) {
                match k { $($k => self.$f = v,)* _ => {} }
            }
        }
    };
}
impl_point_glam!(glam::Vec2, f32, 2, [0 => x, 1 => y]);
impl_point_glam!(glam::Vec3, f32, 3, [0 => x, 1 => y, 2 => z]);
impl_point_glam!(glam::Vec3A, f32, 3, [0 => x, 1 => y, 2 => z]);
impl_point_glam!(glam::Vec4, f32, 4, [0 => x, 1 => y, 2 => z, 3 => w]);
impl_point_glam!(glam::DVec2, f64, 2, [0 => x, 1 => y]);
impl_point_glam!(glam::DVec3, f64, 3, [0 => x, 1 => y, 2 => z]);
impl_point_glam!(glam::DVec4, f64, 4, [0 => x, 1 => y, 2 => z, 3 => w]);

macro_rules! impl_point_scalar {
    ($t:ty) => {
        impl Point for $t {
            type Scalar = $t;
            const DIM: usize = 1;
            const ORIGIN: Self = 0.0;
            #[inline(always)]
            fn is_finite_point(&self) -> bool {
                <$t>::is_finite(*self)
            }
            #[inline(always)]
            fn max_abs(&self) -> $t {
                Scalar::abs(*self)
            }
            #[inline(always)]
            fn coord(&self, k: usize) -> $t {
                if k == 0 {
                    *self
                } else {
                    0.0
                }
            }
            #[inline(always)]
            fn set_coord(&mut self, k: usize, v: $t) {
                if k == 0 {
                    *self = v;
                }
            }
        }
    };
}
impl_point_scalar!(f32);
impl_point_scalar!(f64);
