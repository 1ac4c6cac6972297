//! The Horner loop of the batch kernel's power form over a chunk of [`LANES`] parameters —
//! the hot loop of `eval_many` — in one place, with an explicit `f64x2` version for wasm
//! `simd128` builds.
//!
//! LLVM auto-vectorizes the generic loop into packed SSE2 on x86-64, but for wasm32 it keeps
//! most of it scalar (measured: 152 scalar `f64.mul` against 14 `f64x2.mul` in the wasm
//! wrapper's kernel). With `target_feature = "simd128"` the `f64` case is therefore written
//! with the (safe) `core::arch::wasm32` intrinsics; the operations and their order are the
//! same (`acc·y + c`, no fused multiply-add), so both versions give identical bits.

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use core::any::Any;

use crate::basis::MAX_POINTS;
use crate::point::Scalar;

/// Number of parameters evaluated together in one chunk.
pub const LANES: usize = 8;

/// Largest point dimension handled by the lane kernels.
pub(crate) const MAX_DIM: usize = 4;

/// Coefficients, structure of arrays: `a[k][j]` is coefficient `j` of coordinate `k`.
pub(crate) type Coeffs<S> = [[S; MAX_POINTS]; MAX_DIM];

/// `acc[k][l] = Σⱼ a[k][j] y_lʲ` (`j ≤ n`) for the coordinates `k < dim`, by Horner's rule
/// `acc ← acc·y + a[k][j]`, `j = n − 1, …, 0`; the `dim · LANES` chains are interleaved.
#[inline(always)]
pub(crate) fn power<S: Scalar>(
    a: &Coeffs<S>,
    n: usize,
    y: &[S; LANES],
    dim: usize,
) -> [[S; LANES]; MAX_DIM] {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        let any_a: &dyn Any = a;
        let any_y: &dyn Any = y;
        if let (Some(a), Some(y)) = (any_a.downcast_ref(), any_y.downcast_ref()) {
            let r: [[f64; LANES]; MAX_DIM] = wasm::power(a, n, y, dim);
            let mut out = [[S::ZERO; LANES]; MAX_DIM];
            let any_out: &mut dyn Any = &mut out;
            if let Some(o) = any_out.downcast_mut::<[[f64; LANES]; MAX_DIM]>() {
                *o = r;
            }
            return out;
        }
    }
    power_generic(a, n, y, dim)
}

/// The portable loop of [`power`].
#[inline(always)]
fn power_generic<S: Scalar>(
    a: &Coeffs<S>,
    n: usize,
    y: &[S; LANES],
    dim: usize,
) -> [[S; LANES]; MAX_DIM] {
    let mut acc = [[S::ZERO; LANES]; MAX_DIM];
    for (acc, a) in acc.iter_mut().zip(a).take(dim) {
        *acc = [a.get(n).copied().unwrap_or(S::ZERO); LANES];
    }
    for j in (0..n.min(MAX_POINTS)).rev() {
        for (acc, a) in acc.iter_mut().zip(a).take(dim) {
            let c = a[j];
            for (acc, &y) in acc.iter_mut().zip(y) {
                *acc = *acc * y + c;
            }
        }
    }
    acc
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm {
    use core::arch::wasm32::{f64x2, f64x2_add, f64x2_extract_lane, f64x2_mul, f64x2_splat, v128};

    use super::{Coeffs, LANES, MAX_DIM, MAX_POINTS};

    /// `f64x2` vectors per chunk.
    const V: usize = LANES / 2;

    /// [`super::power`] for `f64` on `f64x2` vectors (same operations, same order).
    #[inline(always)]
    pub(super) fn power(
        a: &Coeffs<f64>,
        n: usize,
        y: &[f64; LANES],
        dim: usize,
    ) -> [[f64; LANES]; MAX_DIM] {
        let mut yv = [f64x2_splat(0.0); V];
        for (v, y) in yv.iter_mut().zip(y.chunks_exact(2)) {
            if let [y0, y1] = *y {
                *v = f64x2(y0, y1);
            }
        }
        let mut acc: [[v128; V]; MAX_DIM] = [[f64x2_splat(0.0); V]; MAX_DIM];
        for (acc, a) in acc.iter_mut().zip(a).take(dim) {
            *acc = [f64x2_splat(a.get(n).copied().unwrap_or(0.0)); V];
        }
        for j in (0..n.min(MAX_POINTS)).rev() {
            for (acc, a) in acc.iter_mut().zip(a).take(dim) {
                let c = f64x2_splat(a[j]);
                for (acc, &y) in acc.iter_mut().zip(&yv) {
                    *acc = f64x2_add(f64x2_mul(*acc, y), c);
                }
            }
        }
        let mut out = [[0.0; LANES]; MAX_DIM];
        for (o, acc) in out.iter_mut().zip(&acc).take(dim) {
            for (o, &v) in o.chunks_exact_mut(2).zip(acc) {
                if let [o0, o1] = o {
                    *o0 = f64x2_extract_lane::<0>(v);
                    *o1 = f64x2_extract_lane::<1>(v);
                }
            }
        }
        out
    }
}
