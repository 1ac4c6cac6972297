//! Batch evaluation: many parameters at once, vectorized, allocation-free.
//!
//! [`eval_many`], [`deriv_many`] and [`sample_uniform`] take a Bézier polygon `V₀ … Vₙ` (what
//! every curve caches) and fill a caller-provided buffer. The curve types expose the same
//! operations as methods (`AlphaCurve::eval_many`, …).
//!
//! # Schemes
//!
//! All coefficients are taken relative to a reference point `r`, the centre of the polygon's
//! bounding box, so that the rounding errors scale with the polygon's extent `D = maxᵢ |Vᵢ − r|`
//! and not with its distance from the origin (control points near `10⁶` with a small polygon
//! lose nothing but the final rounding of `r + …`).
//!
//! **Centred power form** (degree `n ≤ POWER_MAX_DEGREE`). With `y = 2t − 1`,
//! `tⁱ sⁿ⁻ⁱ = 2⁻ⁿ (1 + y)ⁱ (1 − y)ⁿ⁻ⁱ`, so
//!
//! ```text
//! c(t) = r + Σₖ aₖ yᵏ,   Σₖ aₖ yᵏ = 2⁻ⁿ Σᵢ C(n,i) (Vᵢ − r) (1 + y)ⁱ (1 − y)ⁿ⁻ⁱ.
//! ```
//!
//! The coefficients `aₖ` are computed (in `f64`, `O(n²)`) by Horner's rule in homogeneous
//! form on polynomials in `y` (products by `1 ± y` are shifted sums), then one exact scaling
//! by `2⁻ⁿ`. Evaluation is a Horner loop in `u = t − ½ = y/2` on the coefficients
//! `bₖ = 2ᵏ aₖ` (`n` multiply-adds per coordinate, no division, no branch): scaling by powers
//! of two is exact, so every Horner step in `u` is the step in `y` times `2ʲ` and the result is
//! bit for bit that of the loop in `y`, with one operation a point fewer (`t − ½` instead of
//! `2t − 1`). On `[0, 1]`, `|y| ≤ 1`, and
//! `Σₖ |aₖ|` is at most `2^⌈n/2⌉·D`-ish (exactly: 2.5 D for n = 3, 8 D for n = 6, 16 D for
//! n = 8, by maximizing over polygons with `|Vᵢ − r| ≤ D`), so the a-priori Horner error
//! bound is `≈ 2n·ε·Σₖ|aₖ|` — a few `10⁻¹⁵·D` for the degrees it is used for. The tests
//! measure it against exact rational evaluation.
//!
//! **Volk–Schumaker** (degree `n > POWER_MAX_DEGREE`, where the power form's conditioning
//! `Σ|aₖ|/D` grows like `2^(n/2)`): the scheme of [`crate::eval::horner`],
//! `sⁿ Σ C(n,i)(Vᵢ − r)(t/s)ⁱ` for `t ≤ 1/2` and `tⁿ Σ C(n,i)(Vᵢ − r)(s/t)ⁿ⁻ⁱ` otherwise, with
//! the choice of direction made per lane by selects (no branch).
//!
//! # Vectorization
//!
//! The kernels are plain scalar Rust written so that LLVM vectorizes them (no `unsafe`);
//! nothing is allocated. The one exception is wasm `simd128`, where LLVM leaves the lane
//! chunks mostly scalar: there `crate::lanes` has explicit `f64x2` versions of the chunk
//! kernels (the safe `core::arch::wasm32` intrinsics, the same operations in the same order).
//!
//! - **Power form**: a loop over the parameters with one point per iteration and a degree
//!   that is a compile-time constant (the sextic curves' `DEG`, or on dispatched builds a
//!   `match` on the run-time degree), so the Horner steps unroll and the loop vectorizer
//!   evaluates as many points at once as a vector register holds. Points at `t = 0` or `1`
//!   are counted branch-free in the same loop and fixed per block of parameters.
//! - **Volk–Schumaker**, and the power form of run-time degree on builds without dispatch:
//!   chunks of [`LANES`] parameters held in arrays, each coordinate evaluated for the whole
//!   chunk (structure of arrays), straight-line lane-wise arithmetic for the SLP vectorizer.
//!   The tail (`len % LANES` parameters) runs through the same chunk code on a zero-padded
//!   copy, so a parameter's result does not depend on its position in the slice.
//!
//! On the default x86-64 target this gives SSE2 (`mulpd`/`addpd`), on wasm `simd128`
//! `f64x2` operations. **Run-time dispatch** (x86-64 with the `std` feature): the same
//! kernel code is compiled a second time inside a `#[target_feature]` function for
//! x86-64-v3 (AVX2, 4 `f64` per register), and [`Sampler::eval_many`],
//! [`Sampler::sample_uniform`], the free functions and the curves' batch methods run that
//! copy when the CPU has AVX2 (checked once; later calls cost one atomic load). With the
//! opt-in `avx512` feature, an x86-64-v4 (AVX-512) copy is added. The
//! `#[target_feature]` wrappers and the detection are the `pulp` crate's; this crate stays
//! free of `unsafe`. The kernels use separate multiplications and additions (Rust never
//! contracts them into FMAs), in the same order in every copy, so all copies — and the
//! wasm build — give bit-identical results. Builds without dispatch (no_std, other
//! architectures, wasm) do not depend on `pulp`.
//!
//! Outside `[0, 1]` the polynomial is extrapolated; a NaN parameter gives a NaN point.

use crate::basis::{check_degree, MAX_DEGREE, MAX_POINTS};
use crate::error::{check_len, Error};
use crate::math::binomial;
use crate::point::{Point, Scalar};

pub use crate::lanes::LANES;

/// Largest degree evaluated with the centred power form; higher degrees use the
/// Volk–Schumaker scheme (module docs).
pub const POWER_MAX_DEGREE: usize = 8;

/// Parameters per block of the fixed-degree drivers and of uniform sampling (a multiple
/// of [`LANES`]; a block's parameters and points stay in L1).
const BLOCK: usize = 32 * LANES;

/// Largest point dimension handled by the lane kernels; points with more coordinates are
/// evaluated one at a time with [`crate::eval::horner`].
use crate::lanes::MAX_DIM;

/// Marker for "degree known only at run time" in the kernel drivers.
const RUNTIME: usize = usize::MAX;

/// Which evaluation scheme a [`Kernel`] holds coefficients for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Scheme {
    /// `r + Σ bₖ uᵏ`, `u = t − ½` (`bₖ = 2ᵏ aₖ`, `aₖ` the coefficients in `y = 2t − 1`).
    Power,
    /// `r + Σ C(n,i)(Vᵢ − r) tⁱ sⁿ⁻ⁱ` by Volk–Schumaker.
    VolkSchumaker,
}

/// Prepared coefficients, structure of arrays: `a[k][j]` is coefficient `j` of coordinate `k`.
#[derive(Clone, Copy, Debug)]
struct Kernel<S> {
    scheme: Scheme,
    n: usize,
    r: [S; MAX_DIM],
    a: [[S; MAX_POINTS]; MAX_DIM],
    /// The polygon's first and last point, returned exactly at `t = 0` and `t = 1`.
    ends: [[S; MAX_DIM]; 2],
}

/// The coordinates of `pts` as `f64`, structure of arrays (`dim ≤ MAX_DIM` coordinates).
fn coords_f64<P: Point>(pts: &[P]) -> [[f64; MAX_POINTS]; MAX_DIM] {
    let mut c = [[0.0; MAX_POINTS]; MAX_DIM];
    for (k, ck) in c.iter_mut().enumerate().take(P::DIM) {
        for (x, p) in ck.iter_mut().zip(pts) {
            *x = p.coord(k).to_f64();
        }
    }
    c
}

/// The hodograph `n (Vᵢ₊₁ − Vᵢ)`, `i < n`, coordinate-wise in `f64`.
fn hodograph_f64(v: &[[f64; MAX_POINTS]; MAX_DIM], n: usize) -> [[f64; MAX_POINTS]; MAX_DIM] {
    let mut h = [[0.0; MAX_POINTS]; MAX_DIM];
    let k = n as f64;
    for (hk, vk) in h.iter_mut().zip(v) {
        for (x, w) in hk.iter_mut().zip(vk.windows(2)).take(n) {
            if let [a, b] = *w {
                *x = (b - a) * k;
            }
        }
    }
    h
}

/// Centred power coefficients `bₖ = 2ᵏ aₖ` of `Σᵢ dᵢ Bᵢⁿ(t)` in `t − ½`, where `aₖ` are its
/// coefficients in `y = 2t − 1` (module docs): `2ⁿ Σ aₖ yᵏ = Σᵢ C(n,i) dᵢ pⁱ wⁿ⁻ⁱ` with
/// `p = 1 + y`, `w = 1 − y`, by Horner in homogeneous form, `S ← S·p + C(n,i) dᵢ·wⁿ⁻ⁱ` for
/// `i = n−1, …, 0` (polynomial products by `1 ± y` are shifted sums; `wᵐ` has exact integer
/// coefficients), then the exact scalings `bₖ = 2ᵏ⁻ⁿ Sₖ`.
fn centred_power(d: &[f64; MAX_POINTS], n: usize) -> [f64; MAX_POINTS] {
    let n = n.min(MAX_DEGREE);
    let mut s = [0.0; MAX_POINTS]; // S, degree n − 1 − i after step i
    let mut w = [0.0; MAX_POINTS]; // wⁿ⁻ⁱ
    s[0] = d[n];
    w[0] = 1.0;
    for i in (0..n).rev() {
        let m = n - i; // degree of S and w after this step
        for k in (1..=m).rev() {
            s[k] += s[k - 1];
            w[k] -= w[k - 1];
        }
        let c = binomial(n, i) as f64 * d[i];
        for (sk, wk) in s.iter_mut().zip(&w).take(m + 1) {
            *sk += c * wk;
        }
    }
    let mut scale = 1.0_f64; // 2⁻ⁿ, exact
    for _ in 0..n {
        scale *= 0.5;
    }
    for sk in s.iter_mut() {
        *sk *= scale; // 2ᵏ⁻ⁿ
        scale *= 2.0;
    }
    s
}

impl<S: Scalar> Kernel<S> {
    /// Coefficients for the degree-`n` Bézier polygon with coordinates `v` (`dim` of them).
    fn new(v: &[[f64; MAX_POINTS]; MAX_DIM], n: usize, dim: usize) -> Self {
        let scheme = if n <= POWER_MAX_DEGREE {
            Scheme::Power
        } else {
            Scheme::VolkSchumaker
        };
        let mut kern = Kernel {
            scheme,
            n,
            r: [S::ZERO; MAX_DIM],
            a: [[S::ZERO; MAX_POINTS]; MAX_DIM],
            ends: [[S::ZERO; MAX_DIM]; 2],
        };
        for (k, ((vk, rk), ak)) in v
            .iter()
            .zip(&mut kern.r)
            .zip(&mut kern.a)
            .enumerate()
            .take(dim)
        {
            let pts = &vk[..=n];
            if let (Some(&first), Some(&last)) = (pts.first(), pts.last()) {
                kern.ends[0][k] = S::from_f64(first);
                kern.ends[1][k] = S::from_f64(last);
            }
            let lo = pts.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = pts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            // The reference point, representable in S, and the differences to it in f64.
            *rk = S::from_f64(0.5 * lo + 0.5 * hi);
            let r = rk.to_f64();
            let mut d = [0.0; MAX_POINTS];
            for (di, x) in d.iter_mut().zip(pts) {
                *di = x - r;
            }
            match scheme {
                Scheme::Power => {
                    let c = centred_power(&d, n);
                    for (a, c) in ak.iter_mut().zip(c) {
                        *a = S::from_f64(c);
                    }
                }
                Scheme::VolkSchumaker => {
                    for (i, (a, di)) in ak.iter_mut().zip(d).enumerate().take(n + 1) {
                        *a = S::from_f64(binomial(n, i) as f64 * di);
                    }
                }
            }
        }
        kern
    }

    /// One chunk, power form with the run-time degree: the operations of
    /// [`Kernel::power_points`], with the step `j` as the outer loop so that the
    /// `DIM·LANES` independent Horner chains are interleaved. Writes all `LANES` points of
    /// `out` (a fixed-size chunk: no per-lane length test).
    #[inline(always)]
    fn power_chunk<P: Point<Scalar = S>>(&self, t: &[S; LANES], out: &mut [P; LANES]) {
        let n = self.n.min(MAX_DEGREE);
        let v = crate::lanes::power(&self.a, &self.r, n, t, P::DIM);
        write_values(&v, out);
    }

    /// One chunk, Volk–Schumaker with the direction chosen per lane by selects.
    #[inline(always)]
    fn vs_chunk<P: Point<Scalar = S>>(&self, t: &[S; LANES], out: &mut [P; LANES]) {
        let n = self.n.min(MAX_DEGREE);
        let v = crate::lanes::volk_schumaker(&self.a, &self.r, n, t, P::DIM);
        write_values(&v, out);
    }

    /// One chunk of `LANES` parameters into `out`.
    #[inline(always)]
    fn chunk<P: Point<Scalar = S>, const POWER: bool>(&self, t: &[S; LANES], out: &mut [P; LANES]) {
        if POWER {
            self.power_chunk(t, out);
        } else {
            self.vs_chunk(t, out);
        }
        self.fix_ends(t, out);
    }

    /// Replaces the points at `t = 0` and `t = 1` by the polygon's end points, which the
    /// curve interpolates (the power form and the reference-point shift would otherwise
    /// round them). One lane-wise test per chunk; the fix-up loop runs only for chunks that
    /// hold an end parameter.
    #[inline(always)]
    fn fix_ends<P: Point<Scalar = S>>(&self, t: &[S; LANES], out: &mut [P; LANES]) {
        if crate::lanes::has_end(t) {
            self.fix_ends_cold(t, out);
        }
    }

    #[cold]
    #[inline(never)]
    fn fix_ends_cold<P: Point<Scalar = S>>(&self, t: &[S], out: &mut [P]) {
        for (o, &t) in out.iter_mut().zip(t) {
            let end = if t == S::ZERO {
                &self.ends[0]
            } else if t == S::ONE {
                &self.ends[1]
            } else {
                continue;
            };
            for (k, &e) in end.iter().enumerate().take(P::DIM) {
                o.set_coord(k, e);
            }
        }
    }

    /// One chunk into `out` (`out.len() ≤ LANES`): written through a fixed-size array (no
    /// per-lane length checks), which is `out` itself for a full chunk and the scratch chunk
    /// `tmp` (then copied) for a short tail; on wasm32 the chunk code is inlined once, for a
    /// smaller `.wasm`.
    #[inline(always)]
    fn chunk_into<P: Point<Scalar = S>, const POWER: bool>(
        &self,
        t: &[S; LANES],
        out: &mut [P],
        tmp: &mut [P; LANES],
    ) {
        // Full chunks inlined at a call site of their own off wasm: faster on x86-64
        // (`sample_uniform_1e6` 2.6 against 3.9 ms), at the cost of a second copy of the code.
        #[cfg(not(target_arch = "wasm32"))]
        if let Ok(full) = <&mut [P; LANES]>::try_from(&mut *out) {
            return self.chunk::<P, POWER>(t, full);
        }
        let short = out.len() < LANES;
        let dst: &mut [P; LANES] = match <&mut [P; LANES]>::try_from(&mut *out) {
            Ok(full) => full,
            Err(_) => tmp,
        };
        // Opaque to LLVM, which would otherwise merge the two destinations into stores to
        // `out` guarded lane by lane by `out.len()` (two extra instructions a point on wasm).
        let dst = core::hint::black_box(dst);
        self.chunk::<P, POWER>(t, dst);
        if short {
            for (o, p) in out.iter_mut().zip(tmp.iter()) {
                *o = *p;
            }
        }
    }

    /// Power form of degree `DEG` (fixed at compile time), one point per iteration of a
    /// plain loop: coordinate `k` of `out[l]` is `r[k] + Σⱼ a[k][j] u_lʲ` with
    /// `u_l = t_l − ½`, by Horner. The Horner steps unroll, and LLVM's loop vectorizer runs
    /// the loop over as many points at once as the vector registers hold (2 `f64` with SSE2
    /// or simd128, 4 with AVX2, 8 with AVX-512). Returns whether some parameter is `0` or `1`
    /// (counted branch-free, so that the loop stays vectorizable; the caller fixes them).
    #[inline(always)]
    fn power_points<P: Point<Scalar = S>, const DEG: usize>(
        &self,
        ts: &[S],
        out: &mut [P],
    ) -> bool {
        let n = DEG.min(MAX_DEGREE);
        let mut ends = 0_usize;
        for (o, &t) in out.iter_mut().zip(ts) {
            ends += usize::from((t == S::ZERO) | (t == S::ONE));
            let u = t - S::HALF;
            let mut p = P::ORIGIN;
            for (k, (a, &r)) in self.a.iter().zip(&self.r).enumerate().take(P::DIM) {
                let mut acc = a[n];
                for j in (0..n).rev() {
                    acc = acc * u + a[j];
                }
                p.set_coord(k, r + acc);
            }
            *o = p;
        }
        ends != 0
    }

    /// Power form of degree `DEG` at every parameter of `ts` into `out` (equal lengths), in
    /// blocks that stay in L1 between the evaluation and the end-point fix.
    #[inline(always)]
    fn power_slice<P: Point<Scalar = S>, const DEG: usize>(&self, ts: &[S], out: &mut [P]) {
        debug_assert_eq!(DEG, self.n);
        for (tb, ob) in ts.chunks(BLOCK).zip(out.chunks_mut(BLOCK)) {
            if self.power_points::<P, DEG>(tb, ob) {
                self.fix_ends_cold(tb, ob);
            }
        }
    }

    /// Volk–Schumaker (`POWER = false`) or the power form with the run-time degree at every
    /// parameter of `ts` into `out` (equal lengths), in chunks of `LANES` (the tail
    /// zero-padded, so that a result does not depend on its position).
    #[inline(always)]
    fn over_chunks<P: Point<Scalar = S>, const POWER: bool>(&self, ts: &[S], out: &mut [P]) {
        let mut tmp = [P::ORIGIN; LANES];
        let mut pad = [S::ZERO; LANES];
        for (tch, och) in ts.chunks(LANES).zip(out.chunks_mut(LANES)) {
            let t: &[S; LANES] = match <&[S; LANES]>::try_from(tch) {
                Ok(t) => t,
                Err(_) => {
                    for (d, s) in pad.iter_mut().zip(tch) {
                        *d = *s;
                    }
                    &pad
                }
            };
            self.chunk_into::<P, POWER>(t, och, &mut tmp);
        }
    }

    /// Evaluates at every parameter of `ts` into `out` (equal lengths).
    #[inline(always)]
    fn eval_slice<P: Point<Scalar = S>, const DEG: usize>(&self, ts: &[S], out: &mut [P]) {
        if DEG != RUNTIME && DEG <= POWER_MAX_DEGREE {
            // A fixed low degree always uses the power form (see `Kernel::new`).
            return self.power_slice::<P, DEG>(ts, out);
        }
        match self.scheme {
            Scheme::Power => self.power_runtime(ts, out),
            Scheme::VolkSchumaker => self.over_chunks::<P, false>(ts, out),
        }
    }

    /// Power form, degree `n ≤ POWER_MAX_DEGREE` known only at run time. Where the kernels
    /// are dispatched (x86-64 with `std`), `n` is made a compile-time constant by a `match`
    /// (nine instantiations of [`Kernel::power_slice`]: the lane-chunk form below is not
    /// vectorized well by LLVM for AVX2). Elsewhere, chunks of `LANES` in registers, one
    /// instantiation (the wasm build stays small).
    #[inline(always)]
    fn power_runtime<P: Point<Scalar = S>>(&self, ts: &[S], out: &mut [P]) {
        #[cfg(all(feature = "std", target_arch = "x86_64"))]
        match self.n {
            0 => self.power_slice::<P, 0>(ts, out),
            1 => self.power_slice::<P, 1>(ts, out),
            2 => self.power_slice::<P, 2>(ts, out),
            3 => self.power_slice::<P, 3>(ts, out),
            4 => self.power_slice::<P, 4>(ts, out),
            5 => self.power_slice::<P, 5>(ts, out),
            6 => self.power_slice::<P, 6>(ts, out),
            7 => self.power_slice::<P, 7>(ts, out),
            _ => self.power_slice::<P, POWER_MAX_DEGREE>(ts, out),
        }
        #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
        self.over_chunks::<P, true>(ts, out);
    }

    /// Evaluates at `tᵢ = i / (len − 1)` (correctly rounded; `len = 1`: `t = 0`) into `out`,
    /// through blocks of parameters.
    #[inline(always)]
    fn eval_uniform<P: Point<Scalar = S>, const DEG: usize>(&self, out: &mut [P]) {
        let mut params = UniformParams::new(out.len());
        let mut ts = [S::ZERO; BLOCK];
        for ob in out.chunks_mut(BLOCK) {
            for tc in ts.chunks_exact_mut(LANES) {
                tc.copy_from_slice(&params.next_chunk());
            }
            self.eval_slice::<P, DEG>(&ts[..ob.len()], ob);
        }
    }
}

/// Coordinate `k` of `out[l]` is `v[k][l]` (a whole chunk: no per-lane length test).
#[inline(always)]
fn write_values<S: Scalar, P: Point<Scalar = S>>(
    v: &crate::lanes::Values<S>,
    out: &mut [P; LANES],
) {
    for (k, v) in v.iter().enumerate().take(P::DIM) {
        for (o, &v) in out.iter_mut().zip(v) {
            o.set_coord(k, v);
        }
    }
}

/// The parameters `tᵢ = i / (len − 1)` (correctly rounded; `len = 1` gives `t = 0`) of
/// uniform sampling into `len` points, one chunk of `LANES` after the other.
struct UniformParams<S> {
    /// `len − 1` (at least 1).
    m: S,
    /// The indices `i` of the next chunk as floats (exact below 2⁵³ for f64, 2²⁴ for f32).
    idx: [S; LANES],
}

impl<S: Scalar> UniformParams<S> {
    #[inline(always)]
    fn new(len: usize) -> Self {
        // len = 1: m = 1 and the only index is 0, so t = 0.
        let m = S::from_f64(len.saturating_sub(1).max(1) as f64);
        let mut idx = [S::ZERO; LANES];
        let mut x = S::ZERO;
        for i in idx.iter_mut() {
            *i = x;
            x = x + S::ONE;
        }
        UniformParams { m, idx }
    }

    /// The parameters of the next chunk (a plain method, not a closure-taking driver, so
    /// that it is inlined into the dispatched kernel).
    #[inline(always)]
    fn next_chunk(&mut self) -> [S; LANES] {
        let step = S::from_f64(LANES as f64);
        let mut t = [S::ZERO; LANES];
        for (t, i) in t.iter_mut().zip(self.idx.iter_mut()) {
            *t = *i / self.m;
            *i = *i + step;
        }
        t
    }
}

fn check_bezier<P>(bezier: &[P]) -> Result<(), Error> {
    if bezier.is_empty() {
        return Err(Error::Length {
            name: "bezier",
            expected: 2,
            actual: 0,
        });
    }
    check_degree(bezier.len() - 1)
}

/// A batch evaluator prepared once for one Bézier curve `c(t) = Σᵢ Vᵢ C(n,i) tⁱ (1 − t)ⁿ⁻ⁱ`
/// (degree `1..=24`), or for its derivative `c'(t) = n Σᵢ (Vᵢ₊₁ − Vᵢ) Bᵢⁿ⁻¹(t)`.
///
/// [`Sampler::new`] / [`Sampler::derivative`] compute the coefficients of the module's scheme
/// once (`O(n²)` flops); every [`Sampler::eval_many`] / [`Sampler::sample_uniform`] call then
/// only evaluates, so many short calls on one curve cost no more per point than one long call.
/// [`eval_many`]`(bezier, ts, out)` is `Sampler::new(bezier)?.eval_many(ts, out)`, with the same
/// results bit for bit. `Copy`, no allocation (about 1.5 KB for `DVec3`).
///
/// The end points are exact: a parameter equal to `0` (or `1`) gives exactly the first (last)
/// point of the evaluated polygon: `V₀` and `Vₙ`, or `n (V₁ − V₀)` and `n (Vₙ − Vₙ₋₁)`
/// (rounded once) for a derivative sampler.
///
/// ```
/// use ballcurve::batch::Sampler;
/// let s = Sampler::new(&[0.0_f64, 1.0, 1.0, 0.0])?;
/// let mut out = [0.0; 3];
/// s.eval_many(&[0.0, 0.5, 1.0], &mut out)?;
/// assert_eq!(out, [0.0, 0.75, 0.0]);
/// let d = Sampler::derivative(&[0.0_f64, 1.0, 1.0, 0.0])?;
/// d.eval_many(&[0.0, 0.5, 1.0], &mut out)?;
/// assert_eq!(out, [3.0, 0.0, -3.0]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Sampler<P: Point> {
    kernel: Kernel<P::Scalar>,
    /// The Bézier polygon (for points with more than `MAX_DIM` coordinates, evaluated one
    /// at a time by `eval::horner`).
    bezier: [P; MAX_POINTS],
    n: usize,
    derivative: bool,
}

impl<P: Point> Sampler<P> {
    /// The evaluator of the Bézier curve with control points `bezier` (degree
    /// `bezier.len() − 1`). Errors with [`Error::Degree`] for an empty or too long polygon.
    pub fn new(bezier: &[P]) -> Result<Self, Error> {
        check_bezier(bezier)?;
        Ok(Self::new_unchecked(bezier, false))
    }

    /// The evaluator of the derivative `c'(t)` of the Bézier curve `bezier` (constant for
    /// degree 1). Errors as [`Sampler::new`].
    pub fn derivative(bezier: &[P]) -> Result<Self, Error> {
        check_bezier(bezier)?;
        Ok(Self::new_unchecked(bezier, true))
    }

    /// `bezier.len()` is `1..=MAX_POINTS`.
    #[inline(always)]
    pub(crate) fn new_unchecked(bezier: &[P], derivative: bool) -> Self {
        let n = bezier.len().saturating_sub(1).min(MAX_DEGREE);
        let mut poly = [P::ORIGIN; MAX_POINTS];
        for (d, s) in poly.iter_mut().zip(bezier) {
            *d = *s;
        }
        let v = coords_f64(&poly[..=n]);
        let kernel = if derivative {
            Kernel::new(&hodograph_f64(&v, n), n.saturating_sub(1), P::DIM)
        } else {
            Kernel::new(&v, n, P::DIM)
        };
        Sampler {
            kernel,
            bezier: poly,
            n,
            derivative,
        }
    }

    /// The degree of the evaluated polynomial: `n`, or `n − 1` for a derivative sampler.
    pub fn degree(&self) -> usize {
        self.kernel.n
    }

    /// `out[j]` = the curve (or derivative) at `ts[j]`. Errors with [`Error::Length`] if
    /// `out.len() != ts.len()`. Allocates nothing.
    pub fn eval_many(&self, ts: &[P::Scalar], out: &mut [P]) -> Result<(), Error> {
        check_batch(ts, out)?;
        self.eval_into::<RUNTIME>(ts, out);
        Ok(())
    }

    /// Uniform sampling, `out[i]` at `tᵢ = i / (len − 1)` (as [`sample_uniform`]).
    pub fn sample_uniform(&self, out: &mut [P]) {
        self.uniform_into::<RUNTIME>(out);
    }

    /// The point (or derivative) at `t`, one at a time, for `P::DIM > MAX_DIM`.
    #[inline(always)]
    fn one(&self, t: P::Scalar) -> P {
        let v = &self.bezier[..=self.n];
        if self.derivative {
            crate::eval::horner_deriv_unchecked(v, t)
        } else {
            crate::eval::horner_unchecked(v, t)
        }
    }

    /// [`Sampler::eval_many`] without the length check (`ts.len() == out.len()`), for a
    /// degree `DEG` known at compile time (or [`RUNTIME`]).
    #[inline(always)]
    pub(crate) fn eval_into<const DEG: usize>(&self, ts: &[P::Scalar], out: &mut [P]) {
        self.eval_into_on::<DEG>(Isa::Detect, ts, out);
    }

    /// [`Sampler::sample_uniform`] for a degree `DEG` known at compile time (or [`RUNTIME`]).
    #[inline(always)]
    pub(crate) fn uniform_into<const DEG: usize>(&self, out: &mut [P]) {
        self.uniform_into_on::<DEG>(Isa::Detect, out);
    }

    /// [`Sampler::eval_into`] with the kernel compiled for `isa`.
    #[inline(always)]
    fn eval_into_on<const DEG: usize>(&self, isa: Isa, ts: &[P::Scalar], out: &mut [P]) {
        if P::DIM > MAX_DIM {
            for (o, &t) in out.iter_mut().zip(ts) {
                *o = self.one(t);
            }
            return;
        }
        let kernel = &self.kernel;
        dispatch(isa, Slice::<P, DEG> { kernel, ts, out });
    }

    /// [`Sampler::uniform_into`] with the kernel compiled for `isa`.
    #[inline(always)]
    fn uniform_into_on<const DEG: usize>(&self, isa: Isa, out: &mut [P]) {
        if P::DIM > MAX_DIM {
            let mut params = UniformParams::new(out.len());
            for och in out.chunks_mut(LANES) {
                for (o, t) in och.iter_mut().zip(params.next_chunk()) {
                    *o = self.one(t);
                }
            }
            return;
        }
        dispatch(
            isa,
            Uniform::<P, DEG> {
                kernel: &self.kernel,
                out,
            },
        );
    }
}

/// Which instruction set [`dispatch`] compiles a kernel run for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Isa {
    /// The best one the CPU has, detected at run time (module docs, *Vectorization*).
    Detect,
    /// The build's target features only (what every other target always uses).
    #[cfg_attr(not(test), expect(dead_code, reason = "the tests compare against it"))]
    Baseline,
}

/// A kernel run handed to [`dispatch`]: `run` and everything it calls are
/// `#[inline(always)]`, so that each instantiation compiles the whole kernel for its
/// instruction set (a closure would stay a separate function, compiled for the baseline).
trait Run {
    /// What the run returns.
    type Output;
    /// Performs the run.
    fn run(self) -> Self::Output;
}

/// [`Kernel::eval_slice`] over `ts` into `out`.
struct Slice<'a, P: Point, const DEG: usize> {
    kernel: &'a Kernel<P::Scalar>,
    ts: &'a [P::Scalar],
    out: &'a mut [P],
}

impl<P: Point, const DEG: usize> Run for Slice<'_, P, DEG> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        self.kernel.eval_slice::<P, DEG>(self.ts, self.out);
    }
}

/// [`Kernel::eval_uniform`] into `out`.
struct Uniform<'a, P: Point, const DEG: usize> {
    kernel: &'a Kernel<P::Scalar>,
    out: &'a mut [P],
}

impl<P: Point, const DEG: usize> Run for Uniform<'_, P, DEG> {
    type Output = ();
    #[inline(always)]
    fn run(self) {
        self.kernel.eval_uniform::<P, DEG>(self.out);
    }
}

/// A [`Run`] as pulp's operation type.
#[cfg(all(feature = "std", target_arch = "x86_64"))]
struct Dispatched<J>(J);

#[cfg(all(feature = "std", target_arch = "x86_64"))]
impl<J: Run> pulp::WithSimd for Dispatched<J> {
    type Output = J::Output;
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> J::Output {
        self.0.run()
    }
}

/// Performs `job` compiled for `isa`. On x86-64 with `std` and [`Isa::Detect`], pulp's
/// `Arch::dispatch` runs it inside a `#[target_feature(enable = "avx2", …)]` function when
/// the CPU has x86-64-v3 (AVX2; the detection is cached in an atomic, so the check costs one
/// load), otherwise as compiled for the build's target. Both instantiations perform the same
/// IEEE operations in the same order (Rust never contracts `a * b + c` into an FMA), so their
/// results agree bit for bit.
#[inline(always)]
fn dispatch<J: Run>(isa: Isa, job: J) -> J::Output {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    if isa == Isa::Detect {
        return pulp::Arch::new().dispatch(Dispatched(job));
    }
    let _ = isa;
    job.run()
}

/// Points `c(tⱼ)` for every `tⱼ` of `ts` of the Bézier curve `bezier`, into `out`.
#[inline(always)]
pub(crate) fn eval_many_unchecked<P: Point, const DEG: usize>(
    bezier: &[P],
    ts: &[P::Scalar],
    out: &mut [P],
) {
    Sampler::new_unchecked(bezier, false).eval_into::<DEG>(ts, out);
}

/// Derivatives `c'(tⱼ)` of the Bézier curve `bezier`, into `out`.
#[inline(always)]
pub(crate) fn deriv_many_unchecked<P: Point, const DEG: usize>(
    bezier: &[P],
    ts: &[P::Scalar],
    out: &mut [P],
) {
    Sampler::new_unchecked(bezier, true).eval_into::<DEG>(ts, out);
}

/// `out[i] = c(i / (len − 1))` of the Bézier curve `bezier`.
#[inline(always)]
pub(crate) fn sample_uniform_unchecked<P: Point, const DEG: usize>(bezier: &[P], out: &mut [P]) {
    Sampler::new_unchecked(bezier, false).uniform_into::<DEG>(out);
}

/// Checks the lengths of a batch call.
#[inline]
pub(crate) fn check_batch<S, P>(ts: &[S], out: &[P]) -> Result<(), Error> {
    check_len("out", ts.len(), out.len())
}

/// `out[j] = c(ts[j])` for the Bézier curve with control points `bezier` (degree
/// `bezier.len() − 1`, `1..=24`): `c(t) = Σᵢ Vᵢ C(n,i) tⁱ (1 − t)ⁿ⁻ⁱ`.
///
/// Errors: [`Error::Length`] if `out.len() != ts.len()`, [`Error::Degree`] for an empty or
/// too long polygon. Allocates nothing; see the module docs for the scheme and its accuracy.
///
/// ```
/// use ballcurve::batch;
/// let mut out = [0.0_f64; 3];
/// batch::eval_many(&[0.0, 1.0, 1.0, 0.0], &[0.0, 0.5, 1.0], &mut out)?;
/// assert_eq!(out, [0.0, 0.75, 0.0]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn eval_many<P: Point>(bezier: &[P], ts: &[P::Scalar], out: &mut [P]) -> Result<(), Error> {
    check_bezier(bezier)?;
    check_batch(ts, out)?;
    eval_many_unchecked::<P, RUNTIME>(bezier, ts, out);
    Ok(())
}

/// `out[j] = c'(ts[j])`, the derivative `c'(t) = n Σᵢ (Vᵢ₊₁ − Vᵢ) Bᵢⁿ⁻¹(t)` of the Bézier
/// curve `bezier` (constant for degree 1). Errors as [`eval_many`].
///
/// ```
/// use ballcurve::batch;
/// let mut out = [0.0_f64; 2];
/// batch::deriv_many(&[0.0, 1.0, 1.0, 0.0], &[0.0, 1.0], &mut out)?;
/// assert_eq!(out, [3.0, -3.0]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn deriv_many<P: Point>(bezier: &[P], ts: &[P::Scalar], out: &mut [P]) -> Result<(), Error> {
    check_bezier(bezier)?;
    check_batch(ts, out)?;
    deriv_many_unchecked::<P, RUNTIME>(bezier, ts, out);
    Ok(())
}

/// Uniform sampling: `out[i] = c(i / (len − 1))` for `len = out.len() ≥ 2`, with
/// `tᵢ = i / (len − 1)` correctly rounded in the point's scalar type (so the first and last
/// samples are exactly `V₀` and `Vₙ` up to the final rounding). `len = 1` samples `t = 0`;
/// `len = 0` does nothing. Errors only for an empty or too long polygon.
///
/// ```
/// use ballcurve::batch;
/// let mut out = [0.0_f64; 5];
/// batch::sample_uniform(&[0.0, 1.0, 1.0, 0.0], &mut out)?;
/// assert_eq!(out, [0.0, 0.5625, 0.75, 0.5625, 0.0]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn sample_uniform<P: Point>(bezier: &[P], out: &mut [P]) -> Result<(), Error> {
    check_bezier(bezier)?;
    sample_uniform_unchecked::<P, RUNTIME>(bezier, out);
    Ok(())
}

/// Degree marker for the sextic curves' batch methods: lets the compiler unroll the
/// degree-6 Horner loop.
pub(crate) const SEXTIC: usize = 6;
/// Degree marker for their derivatives (degree 5).
pub(crate) const QUINTIC: usize = 5;
/// Degree marker for a degree known only at run time.
pub(crate) const DYNAMIC: usize = RUNTIME;

#[cfg(test)]
mod tests {
    //! The dispatched kernels against the baseline build of the same kernels, and the
    //! fixed-degree driver against the run-time-degree one, bit for bit.
    extern crate std;
    use super::*;
    use glam::{DVec2, DVec3, DVec4, Vec2, Vec3, Vec4};
    use std::format;

    /// Deterministic pseudo-random values in `[-1, 1)` (xorshift).
    fn values(seed: u64, len: usize) -> impl Iterator<Item = f64> {
        let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        (0..len).map(move |_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
    }

    fn polygon<P: Point>(n: usize, seed: u64) -> [P; MAX_POINTS] {
        let mut v = values(seed, MAX_POINTS * P::DIM);
        let mut poly = [P::ORIGIN; MAX_POINTS];
        for p in poly.iter_mut().take(n + 1) {
            for k in 0..P::DIM {
                let c = v.next().unwrap_or(0.0);
                p.set_coord(k, P::Scalar::from_f64(1000.0 + 3.0 * c));
            }
        }
        poly
    }

    /// Parameters in `[-0.25, 1.25)` with both ends, `0.5`, and a tail.
    fn params<S: Scalar>(len: usize, seed: u64) -> [S; 203] {
        let mut ts = [S::ZERO; 203];
        for (t, v) in ts.iter_mut().zip(values(seed, len)) {
            *t = S::from_f64(0.5 + 0.75 * v);
        }
        for (i, t) in [0.0, 1.0, 0.5, 1.0, 0.0].into_iter().enumerate() {
            ts[(i * 37) % len] = S::from_f64(t);
        }
        ts
    }

    fn bits<P: Point>(pts: &[P]) -> impl Iterator<Item = u64> + '_ {
        pts.iter()
            .flat_map(|p| (0..P::DIM).map(move |k| p.coord(k).to_f64().to_bits()))
    }

    fn assert_same<P: Point>(a: &[P], b: &[P], what: &str) {
        assert_eq!(a.len(), b.len());
        if let Some(i) = a
            .iter()
            .zip(b)
            .position(|(p, q)| !bits(&[*p]).eq(bits(&[*q])))
        {
            panic!("{what}: point {i}: {:?} != {:?}", a[i], b[i]);
        }
    }

    fn check<P: Point>() {
        let len = 203;
        let ts = params::<P::Scalar>(len, 7);
        for n in 1..=MAX_DEGREE {
            let poly = polygon::<P>(n, n as u64);
            for derivative in [false, true] {
                let s = Sampler::new_unchecked(&poly[..=n], derivative);
                for m in [len, 1, 7, 8, 9, 64] {
                    let (ts, what) = (&ts[..m], (n, derivative, m));
                    let mut a = [P::ORIGIN; 203];
                    let mut b = [P::ORIGIN; 203];
                    s.eval_into_on::<RUNTIME>(Isa::Detect, ts, &mut a[..m]);
                    s.eval_into_on::<RUNTIME>(Isa::Baseline, ts, &mut b[..m]);
                    assert_same(&a[..m], &b[..m], &format!("eval {what:?}"));
                    // The fixed-degree driver agrees with the run-time degree one, and the
                    // per-point power form with the lane-chunk one (used where the kernels
                    // are not dispatched: wasm, no_std).
                    if s.degree() == SEXTIC {
                        s.eval_into_on::<SEXTIC>(Isa::Detect, ts, &mut b[..m]);
                        assert_same(&a[..m], &b[..m], &format!("eval::<6> {what:?}"));
                    }
                    if s.kernel.scheme == Scheme::Power {
                        s.kernel.over_chunks::<P, true>(ts, &mut b[..m]);
                        assert_same(&a[..m], &b[..m], &format!("chunks {what:?}"));
                    }
                    s.uniform_into_on::<RUNTIME>(Isa::Detect, &mut a[..m]);
                    s.uniform_into_on::<RUNTIME>(Isa::Baseline, &mut b[..m]);
                    assert_same(&a[..m], &b[..m], &format!("uniform {what:?}"));
                }
            }
        }
    }

    /// `eval_into::<DEG>` for the degrees the curves use, against `RUNTIME`, both ISAs.
    fn check_fixed<P: Point>() {
        let ts = params::<P::Scalar>(203, 11);
        let poly = polygon::<P>(6, 3);
        for (derivative, deg) in [(false, SEXTIC), (true, QUINTIC)] {
            let s = Sampler::new_unchecked(&poly[..7], derivative);
            assert_eq!(s.degree(), deg);
            for isa in [Isa::Detect, Isa::Baseline] {
                let mut a = [P::ORIGIN; 203];
                let mut b = [P::ORIGIN; 203];
                s.eval_into_on::<RUNTIME>(Isa::Baseline, &ts, &mut a);
                match deg {
                    SEXTIC => s.eval_into_on::<SEXTIC>(isa, &ts, &mut b),
                    _ => s.eval_into_on::<QUINTIC>(isa, &ts, &mut b),
                }
                assert_same(&a, &b, &format!("eval {deg} {isa:?}"));
                s.uniform_into_on::<RUNTIME>(Isa::Baseline, &mut a);
                match deg {
                    SEXTIC => s.uniform_into_on::<SEXTIC>(isa, &mut b),
                    _ => s.uniform_into_on::<QUINTIC>(isa, &mut b),
                }
                assert_same(&a, &b, &format!("uniform {deg} {isa:?}"));
                // Exact ends.
                assert_same(&b[..1], &[s.kernel_end::<P>(0)], "t = 0");
                assert_same(&b[202..], &[s.kernel_end::<P>(1)], "t = 1");
            }
        }
    }

    impl<P: Point> Sampler<P> {
        fn kernel_end<Q: Point<Scalar = P::Scalar>>(&self, i: usize) -> Q {
            let mut q = Q::ORIGIN;
            for k in 0..Q::DIM {
                q.set_coord(k, self.kernel.ends[i][k]);
            }
            q
        }
    }

    #[test]
    fn dispatched_equals_baseline() {
        check::<f64>();
        check::<DVec2>();
        check::<DVec3>();
        check::<DVec4>();
        check::<f32>();
        check::<Vec2>();
        check::<Vec3>();
        check::<Vec4>();
    }

    #[test]
    fn fixed_degree_equals_runtime_degree() {
        check_fixed::<f64>();
        check_fixed::<DVec2>();
        check_fixed::<DVec3>();
        check_fixed::<f32>();
        check_fixed::<Vec2>();
        check_fixed::<Vec4>();
    }
}
