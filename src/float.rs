//! The floating-point functions `core` lacks, written once for both builds: `std`'s methods
//! with the `std` feature, the `libm` crate without it (the kurbo pattern). Algorithms call
//! `x.sqrt()` through [`Float`] and read the same in both modes.

/// `f64` functions beyond `core` (square root, rounding, …).
pub(crate) trait Float: Sized {
    /// Square root.
    fn sqrt(self) -> Self;
    /// Largest integer ≤ `self`.
    fn floor(self) -> Self;
    /// Smallest integer ≥ `self`.
    fn ceil(self) -> Self;
    /// Cube root.
    fn cbrt(self) -> Self;
    /// Arc cosine.
    fn acos(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
}

#[cfg(feature = "std")]
impl Float for f64 {
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn floor(self) -> f64 {
        f64::floor(self)
    }
    #[inline(always)]
    fn ceil(self) -> f64 {
        f64::ceil(self)
    }
    #[inline(always)]
    fn cbrt(self) -> f64 {
        f64::cbrt(self)
    }
    #[inline(always)]
    fn acos(self) -> f64 {
        f64::acos(self)
    }
    #[inline(always)]
    fn cos(self) -> f64 {
        f64::cos(self)
    }
}

#[cfg(not(feature = "std"))]
impl Float for f64 {
    #[inline(always)]
    fn sqrt(self) -> f64 {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn floor(self) -> f64 {
        libm::floor(self)
    }
    #[inline(always)]
    fn ceil(self) -> f64 {
        libm::ceil(self)
    }
    #[inline(always)]
    fn cbrt(self) -> f64 {
        libm::cbrt(self)
    }
    #[inline(always)]
    fn acos(self) -> f64 {
        libm::acos(self)
    }
    #[inline(always)]
    fn cos(self) -> f64 {
        libm::cos(self)
    }
}
