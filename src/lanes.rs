//! The lane kernels of the batch evaluator: one chunk of [`LANES`] parameters, every
//! coordinate, in one place — the centred power form, Volk–Schumaker and the end-point test —
//! with explicit `f64x2` versions for wasm `simd128` builds.
//!
//! LLVM auto-vectorizes these generic loops poorly for wasm32 (measured: 152 scalar
//! `f64.mul` against 14 `f64x2.mul` in the wasm wrapper's kernel), so with
//! `target_feature = "simd128"` the `f64` case is written with the (safe)
//! `core::arch::wasm32` intrinsics. The operations and their order are the same (`acc·y + c`,
//! `r + acc`, no fused multiply-add), so both versions give identical bits; the native ↔ wasm
//! agreement test (`wasm/test/agreement.test.mjs`) compares them bit for bit.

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

/// One value per coordinate and lane: `v[k][l]`.
pub(crate) type Values<S> = [[S; LANES]; MAX_DIM];

/// `v[k][l] = r[k] + Σⱼ a[k][j] u_lʲ` with `u_l = t_l − ½` (`j ≤ n`), for the coordinates
/// `k < dim`, by Horner's rule `acc ← acc·u + a[k][j]`, `j = n − 1, …, 0`; the `dim · LANES`
/// chains are interleaved.
#[inline(always)]
pub(crate) fn power<S: Scalar>(
    a: &Coeffs<S>,
    r: &[S; MAX_DIM],
    n: usize,
    t: &[S; LANES],
    dim: usize,
) -> Values<S> {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    if let Some((a, r, t)) = as_f64(a, r, t) {
        return from_f64(wasm::power(a, r, n, t, dim));
    }
    let n = n.min(MAX_POINTS - 1);
    let mut u = [S::ZERO; LANES];
    for (u, &t) in u.iter_mut().zip(t) {
        *u = t - S::HALF;
    }
    let mut acc = [[S::ZERO; LANES]; MAX_DIM];
    for (acc, a) in acc.iter_mut().zip(a).take(dim) {
        *acc = [a[n]; LANES];
    }
    for j in (0..n).rev() {
        for (acc, a) in acc.iter_mut().zip(a).take(dim) {
            let c = a[j];
            for (acc, &u) in acc.iter_mut().zip(&u) {
                *acc = *acc * u + c;
            }
        }
    }
    for (acc, &r) in acc.iter_mut().zip(r).take(dim) {
        for acc in acc.iter_mut() {
            *acc = r + *acc;
        }
    }
    acc
}

/// `v[k][l] = r[k] + Σᵢ a[k][i] t_lⁱ s_lⁿ⁻ⁱ` (`s = 1 − t`, `a[k][i] = C(n,i)·dᵢ`) by
/// Volk–Schumaker, for the coordinates `k < dim`: for a lane with `t ≤ 1/2`,
/// `sⁿ Σ a[k][i] (t/s)ⁱ` (Horner from `aₙ`), otherwise `tⁿ Σ a[k][i] (s/t)ⁿ⁻ⁱ` (Horner from
/// `a₀`); the direction is chosen per lane by selects.
#[inline(always)]
pub(crate) fn volk_schumaker<S: Scalar>(
    a: &Coeffs<S>,
    r: &[S; MAX_DIM],
    n: usize,
    t: &[S; LANES],
    dim: usize,
) -> Values<S> {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    if let Some((a, r, t)) = as_f64(a, r, t) {
        return from_f64(wasm::volk_schumaker(a, r, n, t, dim));
    }
    let n = n.min(MAX_POINTS - 1);
    let mut lower = [false; LANES];
    let mut u = [S::ZERO; LANES];
    let mut z = [S::ZERO; LANES];
    for (((lo, u), z), &t) in lower.iter_mut().zip(&mut u).zip(&mut z).zip(t) {
        let s = S::ONE - t;
        *lo = t <= S::HALF;
        let w;
        (w, *z) = if *lo { (t, s) } else { (s, t) };
        *u = w / *z;
    }
    // zⁿ, lane-wise (n multiplications, like eval::horner).
    let mut zn = [S::ONE; LANES];
    for _ in 0..n {
        for (zn, &z) in zn.iter_mut().zip(&z) {
            *zn = *zn * z;
        }
    }
    let mut out = [[S::ZERO; LANES]; MAX_DIM];
    for ((o, a), &r) in out.iter_mut().zip(a).zip(r).take(dim) {
        let a = &a[..=n];
        // Horner order: aₙ, aₙ₋₁, … for lower lanes; a₀, a₁, … for upper lanes.
        let mut acc = [S::ZERO; LANES];
        if let (Some(&first), Some(&last)) = (a.first(), a.last()) {
            for (acc, &lo) in acc.iter_mut().zip(&lower) {
                *acc = if lo { last } else { first };
            }
        }
        // (a[k], a[len − 1 − k]) for k ≥ 1
        let later = a.get(1..).unwrap_or(&[]);
        let earlier = a.get(..a.len().saturating_sub(1)).unwrap_or(&[]);
        for (&fwd, &bwd) in later.iter().zip(earlier.iter().rev()) {
            for ((acc, &lo), &u) in acc.iter_mut().zip(&lower).zip(&u) {
                let c = if lo { bwd } else { fwd };
                *acc = *acc * u + c;
            }
        }
        for ((o, &acc), &zn) in o.iter_mut().zip(&acc).zip(&zn) {
            *o = r + acc * zn;
        }
    }
    out
}

/// Whether some lane is exactly `0` or `1` (branch-free; the wasm `simd128` version may also
/// answer yes for a lane within 2⁻⁵⁴ of 0, which costs the caller only its exact fix-up loop).
#[inline(always)]
pub(crate) fn has_end<S: Scalar>(t: &[S; LANES]) -> bool {
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    {
        let any_t: &dyn Any = t;
        if let Some(t) = any_t.downcast_ref() {
            return wasm::has_end(t);
        }
    }
    let mut any = false;
    for &t in t {
        any |= (t == S::ZERO) | (t == S::ONE);
    }
    any
}

/// The `f64` views of the kernel's arguments, when `S` is `f64`.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
#[allow(clippy::type_complexity)]
fn as_f64<'a, S: Scalar>(
    a: &'a Coeffs<S>,
    r: &'a [S; MAX_DIM],
    t: &'a [S; LANES],
) -> Option<(&'a Coeffs<f64>, &'a [f64; MAX_DIM], &'a [f64; LANES])> {
    let (a, r, t): (&dyn Any, &dyn Any, &dyn Any) = (a, r, t);
    Some((a.downcast_ref()?, r.downcast_ref()?, t.downcast_ref()?))
}

/// `v` as `Values<S>` (`S` is `f64` where this is called).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn from_f64<S: Scalar>(v: Values<f64>) -> Values<S> {
    let mut out = [[S::ZERO; LANES]; MAX_DIM];
    let any_out: &mut dyn Any = &mut out;
    if let Some(o) = any_out.downcast_mut::<Values<f64>>() {
        *o = v;
    }
    out
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm {
    use core::arch::wasm32::{
        f64x2, f64x2_abs, f64x2_add, f64x2_div, f64x2_eq, f64x2_extract_lane, f64x2_le, f64x2_mul,
        f64x2_splat, f64x2_sub, v128, v128_any_true, v128_bitselect, v128_or,
    };

    use super::{Coeffs, Values, LANES, MAX_DIM, MAX_POINTS};

    /// `f64x2` vectors per chunk.
    const V: usize = LANES / 2;

    /// The lanes of `y` as `f64x2` vectors.
    #[inline(always)]
    fn load(y: &[f64; LANES]) -> [v128; V] {
        let mut v = [f64x2_splat(0.0); V];
        for (v, y) in v.iter_mut().zip(y.chunks_exact(2)) {
            if let [y0, y1] = *y {
                *v = f64x2(y0, y1);
            }
        }
        v
    }

    /// The vectors `v` as lanes.
    #[inline(always)]
    fn store(v: &[v128; V], o: &mut [f64; LANES]) {
        for (o, &v) in o.chunks_exact_mut(2).zip(v) {
            if let [o0, o1] = o {
                *o0 = f64x2_extract_lane::<0>(v);
                *o1 = f64x2_extract_lane::<1>(v);
            }
        }
    }

    /// [`super::power`] on `f64x2` vectors (same operations, same order).
    #[inline(always)]
    pub(super) fn power(
        a: &Coeffs<f64>,
        r: &[f64; MAX_DIM],
        n: usize,
        t: &[f64; LANES],
        dim: usize,
    ) -> Values<f64> {
        let n = n.min(MAX_POINTS - 1);
        let half = f64x2_splat(0.5);
        let mut uv = load(t);
        for u in uv.iter_mut() {
            *u = f64x2_sub(*u, half);
        }
        let mut acc: [[v128; V]; MAX_DIM] = [[f64x2_splat(0.0); V]; MAX_DIM];
        for (acc, a) in acc.iter_mut().zip(a).take(dim) {
            *acc = [f64x2_splat(a[n]); V];
        }
        for j in (0..n).rev() {
            for (acc, a) in acc.iter_mut().zip(a).take(dim) {
                let c = f64x2_splat(a[j]);
                for (acc, &u) in acc.iter_mut().zip(&uv) {
                    *acc = f64x2_add(f64x2_mul(*acc, u), c);
                }
            }
        }
        let mut out = [[0.0; LANES]; MAX_DIM];
        for ((o, acc), &r) in out.iter_mut().zip(&mut acc).zip(r).take(dim) {
            let r = f64x2_splat(r);
            for acc in acc.iter_mut() {
                *acc = f64x2_add(r, *acc);
            }
            store(acc, o);
        }
        out
    }

    /// [`super::volk_schumaker`] on `f64x2` vectors (same operations, same order; the
    /// per-lane choices are bit selects).
    #[inline(always)]
    pub(super) fn volk_schumaker(
        a: &Coeffs<f64>,
        r: &[f64; MAX_DIM],
        n: usize,
        t: &[f64; LANES],
        dim: usize,
    ) -> Values<f64> {
        let n = n.min(MAX_POINTS - 1);
        let tv = load(t);
        let (one, half) = (f64x2_splat(1.0), f64x2_splat(0.5));
        let mut lower = [f64x2_splat(0.0); V];
        let mut u = [f64x2_splat(0.0); V];
        let mut zn = [one; V];
        for (((lo, u), zn), &t) in lower.iter_mut().zip(&mut u).zip(&mut zn).zip(&tv) {
            let s = f64x2_sub(one, t);
            *lo = f64x2_le(t, half);
            let w = v128_bitselect(t, s, *lo);
            let z = v128_bitselect(s, t, *lo);
            *u = f64x2_div(w, z);
            for _ in 0..n {
                *zn = f64x2_mul(*zn, z);
            }
        }
        let mut out = [[0.0; LANES]; MAX_DIM];
        for ((o, a), &r) in out.iter_mut().zip(a).zip(r).take(dim) {
            let a = &a[..=n];
            let (first, last) = match (a.first(), a.last()) {
                (Some(&f), Some(&l)) => (f64x2_splat(f), f64x2_splat(l)),
                _ => (f64x2_splat(0.0), f64x2_splat(0.0)),
            };
            let mut acc = [f64x2_splat(0.0); V];
            for (acc, &lo) in acc.iter_mut().zip(&lower) {
                *acc = v128_bitselect(last, first, lo);
            }
            let later = a.get(1..).unwrap_or(&[]);
            let earlier = a.get(..a.len().saturating_sub(1)).unwrap_or(&[]);
            for (&fwd, &bwd) in later.iter().zip(earlier.iter().rev()) {
                let (fwd, bwd) = (f64x2_splat(fwd), f64x2_splat(bwd));
                for ((acc, &lo), &u) in acc.iter_mut().zip(&lower).zip(&u) {
                    let c = v128_bitselect(bwd, fwd, lo);
                    *acc = f64x2_add(f64x2_mul(*acc, u), c);
                }
            }
            let r = f64x2_splat(r);
            for (acc, &zn) in acc.iter_mut().zip(&zn) {
                *acc = f64x2_add(r, f64x2_mul(*acc, zn));
            }
            store(&acc, o);
        }
        out
    }

    /// [`super::has_end`]: `|t − ½| = ½` lane-wise (`t − ½` is the power kernel's `u`, so
    /// LLVM computes it once), one `any_true`. True for `t = 0` and `t = 1`; a `t` within
    /// 2⁻⁵⁴ of 0 also passes (`t − ½` rounds to `−½`): that only sends the chunk to the cold
    /// fix-up, which tests `t = 0` exactly.
    #[inline(always)]
    pub(super) fn has_end(t: &[f64; LANES]) -> bool {
        let half = f64x2_splat(0.5);
        let ends = load(t).map(|t| f64x2_eq(f64x2_abs(f64x2_sub(t, half)), half));
        v128_any_true(v128_or(
            v128_or(ends[0], ends[1]),
            v128_or(ends[2], ends[3]),
        ))
    }
}
