//! The floating-point functions `core` lacks, written once for both builds: `std`'s methods
//! with the `std` feature, the `libm` crate without it (the kurbo pattern). Algorithms call
//! `x.sqrt()` through [`Float`] and read the same in both modes.

/// `f64` functions beyond `core` (square root, rounding, …).
pub(crate) trait Float: Sized {
    /// Square root.
    fn sqrt(self) -> Self;
    /// Smallest integer ≥ `self`.
    fn ceil(self) -> Self;
}

#[cfg(feature = "std")]
impl Float for f64 {
    #[inline(always)]
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn ceil(self) -> f64 {
        f64::ceil(self)
    }
}

#[cfg(not(feature = "std"))]
impl Float for f64 {
    #[inline(always)]
    fn sqrt(self) -> f64 {
        libm::sqrt(self)
    }
    #[inline(always)]
    fn ceil(self) -> f64 {
        libm::ceil(self)
    }
}

/// `x` clamped to `[lo, hi]` (NaN stays NaN), without `f64::clamp`'s check of `lo ≤ hi`: that
/// check's panic message formats floats, which links some 20 KiB of Rust float formatting
/// into the `.wasm` (the package formats numbers in JavaScript; `wasm/src/error.rs`).
#[inline]
pub(crate) fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}
