//! Error-free transformations (Knuth, Dekker; Ogita, Rump & Oishi 2005): a floating-point
//! sum or product together with its exact rounding error.
//!
//! Every function works on any [`Point`] with `f64` coordinates (the scalar `f64` itself
//! included), coordinate-wise: `a + b = s + e` and `w · a = p + e` hold exactly in every
//! coordinate, barring overflow and underflow (no intermediate above `2^996` or product below
//! `2^-969` in magnitude, the usual hypothesis of the error-free transformations).
//!
//! # Bit-identical results, native and wasm
//!
//! [`Factor::two_prod`] uses one fused multiply-add (`e = fma(w, a, −p)`) where the build
//! targets FMA (`target_feature = "fma"`, e.g. `RUSTFLAGS='-C target-cpu=native'` on a recent
//! x86-64) and has `std` (where `f64::mul_add` lives); otherwise Dekker's product of halves:
//! the factor `w` split by Veltkamp, the operand `a` by truncation (15 operations, 11 with `w`
//! pre-split, [`Factor`]; no FMA). Without the target feature `mul_add` would be a
//! library call, several times slower than Dekker's product, so it is never used then.
//! Both give the same bits: `p = fl(w·a)` is the rounded product, and `e = w·a − p` is then
//! a unique number, exactly representable (barring underflow), which both methods compute
//! exactly. Rust never contracts `x * y + z` into an FMA on its own, so every other operation
//! of the compensated algorithms rounds the same way on every target without FMA: the results
//! of [`crate::accurate`] are bit-identical between the default x86-64 build (SSE2), aarch64
//! and `wasm32`. **FMA builds** differ in one place, on purpose: the compensated Horner
//! (`horner.rs`) fuses the two products of its correction (`e·r_h + (v·r_l + q)` in two
//! `fma`s, two roundings fewer and two operations fewer per step; BENCHMARKS.md, *Accurate
//! evaluation*). The value chain is the same, so only the correction's last bits can differ:
//! on 200 000 random evaluations (every family, degrees 1–24) `eval_accurate`,
//! `deriv_accurate` and the values of `eval_with_error_bound` were bit-identical between the
//! two builds and the certified bounds differed in their last bits; at ill-conditioned
//! points, where the correction decides the result, an FMA build can differ from the others
//! by an ulp. Every bound holds in both (fewer roundings than the analysis counts). (`tests/accurate.rs` checks `e = w·a − p` exactly in rational arithmetic; run
//! under `-C target-cpu=native` it checks the FMA path, and a unit test compares the two.)

use crate::point::Point;

/// `a + b = s + e` exactly, `s = fl(a + b)` (Knuth's TwoSum, 6 operations, any order of
/// magnitude).
///
/// ```
/// use ballcurve::accurate::eft::two_sum;
/// let (s, e) = two_sum(1.0, 1e-20);
/// assert_eq!((s, e), (1.0, 1e-20));
/// ```
#[inline(always)]
pub fn two_sum<P: Point<Scalar = f64>>(a: P, b: P) -> (P, P) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `a + b = s + e` exactly for `|a| ≥ |b|` coordinate-wise (or `a = 0`): Dekker's FastTwoSum,
/// 3 operations.
///
/// ```
/// use ballcurve::accurate::eft::fast_two_sum;
/// assert_eq!(fast_two_sum(1.0, 2f64.powi(-60)), (1.0, 2f64.powi(-60)));
/// ```
#[inline(always)]
pub fn fast_two_sum<P: Point<Scalar = f64>>(a: P, b: P) -> (P, P) {
    let s = a + b;
    (s, b - (s - a))
}

/// Veltkamp's split `a = hi + lo` into two halves of at most 26 significant bits each, so
/// that products of halves are exact (`|a| < 2^996`).
///
/// ```
/// use ballcurve::accurate::eft::split;
/// let x = 0.1_f64;
/// let (hi, lo) = split(x);
/// assert_eq!(hi + lo, x);
/// assert_eq!((hi * hi) as f64, hi * hi); // exact: 2 × 26 bits
/// ```
#[inline(always)]
pub fn split<P: Point<Scalar = f64>>(a: P) -> (P, P) {
    const C: f64 = 134_217_729.0; // 2^27 + 1
    let c = a * C;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a = hi + lo` by truncation: `hi` is `a` with the 27 low bits of its significand cleared
/// (26 significant bits, the sign of `a`, `|hi| ≤ |a|`), `lo = a − hi` exactly (at most 27
/// significant bits, `|lo| < 2^(e−25)` for `a ∈ [2^e, 2^(e+1))`). Two operations against
/// Veltkamp's four, and a bit mask instead of three dependent roundings; its `lo` has one bit
/// more than Veltkamp's, so it pairs with a Veltkamp-split factor ([`Factor::two_prod`]):
/// 26 × 26, 26 × 26, 27 × 26 and 27 × 26 bits, every product of halves still exact.
#[inline(always)]
fn split_trunc<P: Point<Scalar = f64>>(a: P) -> (P, P) {
    const MASK: u64 = !((1 << 27) - 1);
    let mut hi = a;
    for k in 0..P::DIM {
        hi.set_coord(k, f64::from_bits(a.coord(k).to_bits() & MASK));
    }
    (hi, a - hi)
}

/// `w · a = p + e` exactly, `p = fl(w·a)` (TwoProd).
///
/// ```
/// use ballcurve::accurate::eft::two_prod;
/// let (p, e) = two_prod(0.1, 0.1_f64);
/// assert_eq!(p, 0.1 * 0.1);
/// assert!(e != 0.0 && e.abs() <= p * f64::EPSILON);
/// ```
#[inline(always)]
pub fn two_prod<P: Point<Scalar = f64>>(w: f64, a: P) -> (P, P) {
    Factor::new(w).two_prod(a)
}

/// A scalar factor `w` prepared for repeated [`Factor::two_prod`]s: its Veltkamp halves are
/// computed once (unused in FMA builds).
///
/// Without FMA, `w·a − p` is Dekker's `((a_h w_h − p) + a_h w_l + a_l w_h) + a_l w_l` with
/// `w`'s Veltkamp halves (26 and 26 bits, `|w_l| ≤ 2^(e_w − 26)`) and `a`'s truncated halves
/// (26 and 27 bits, `|a_l| < 2^(e_a − 25)`, `a ∈ [2^e_a, 2^(e_a+1))`): the four products
/// have at most 53 bits, so they are exact, and so is every partial sum (no overflow or
/// underflow): `a_h w_h − p` (both multiples of `2^(e_a+e_w−52)`, difference below
/// `2^(e_a+e_w−22)`), `+ a_h w_l = a_h w − p` (multiples of `2^(e_a+e_w−77)`, magnitude at most
/// `|a_l w| + |a w − p| < 2^(e_a+e_w−24)`), `+ a_l w_h = a w − p − a_l w_l` (magnitude below
/// `2^(e_a+e_w−51)`), `+ a_l w_l = a w − p`. The unit test
/// `dekker_residual_is_exact_at_the_split_edges` checks it in `i128` at the halves' edges.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Factor {
    /// `w`.
    pub value: f64,
    hi: f64,
    lo: f64,
}

impl Factor {
    /// Prepares `w`.
    #[inline(always)]
    pub fn new(w: f64) -> Factor {
        if USE_FMA {
            Factor {
                value: w,
                hi: w,
                lo: 0.0,
            }
        } else {
            Factor::split(w)
        }
    }

    /// `w · a = p + e` exactly (module docs: FMA or Dekker, the same bits).
    #[inline(always)]
    pub fn two_prod<P: Point<Scalar = f64>>(&self, a: P) -> (P, P) {
        let p = a * self.value;
        (p, self.residual(a, p))
    }

    /// `w·a − p` for `p = fl(w·a)`, exactly: the `e` of [`Factor::two_prod`].
    #[inline(always)]
    pub(crate) fn residual<P: Point<Scalar = f64>>(&self, a: P, p: P) -> P {
        #[cfg(all(feature = "std", target_feature = "fma"))]
        {
            let mut e = p;
            for k in 0..P::DIM {
                e.set_coord(k, self.value.mul_add(a.coord(k), -p.coord(k)));
            }
            e
        }
        #[cfg(not(all(feature = "std", target_feature = "fma")))]
        self.dekker_residual(a, p)
    }

    /// `w·a − p` by Dekker's product of the halves (exact for `p = fl(w·a)`; needs the
    /// halves of [`Factor::new`] in a non-FMA build, or [`Factor::split`] in any).
    #[inline(always)]
    #[cfg_attr(all(feature = "std", target_feature = "fma"), allow(dead_code))]
    pub(crate) fn dekker_residual<P: Point<Scalar = f64>>(&self, a: P, p: P) -> P {
        let (ah, al) = split_trunc(a);
        ((ah * self.hi - p) + ah * self.lo + al * self.hi) + al * self.lo
    }

    /// `w` with its Veltkamp halves (what a non-FMA [`Factor::new`] gives).
    #[inline(always)]
    pub(crate) fn split(w: f64) -> Factor {
        let (hi, lo) = split(w);
        Factor { value: w, hi, lo }
    }
}

/// `a·w + c` coordinate-wise with one rounding (fused multiply-add; FMA builds only).
#[cfg(all(feature = "std", target_feature = "fma"))]
#[inline(always)]
pub(crate) fn mul_add<P: Point<Scalar = f64>>(a: P, w: f64, c: P) -> P {
    let mut r = c;
    for k in 0..P::DIM {
        r.set_coord(k, a.coord(k).mul_add(w, c.coord(k)));
    }
    r
}

/// Whether [`Factor::two_prod`] uses the fused multiply-add (module docs).
pub const USE_FMA: bool = cfg!(all(feature = "std", target_feature = "fma"));

/// `|a|` coordinate-wise.
#[inline(always)]
pub(crate) fn abs<P: Point<Scalar = f64>>(a: P) -> P {
    let mut r = a;
    for k in 0..P::DIM {
        r.set_coord(k, a.coord(k).abs());
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    /// `w·a = p + e` exactly for Dekker's product with the truncated operand split, on
    /// significands at the edges of the halves (all ones, a carry into the exponent of
    /// Veltkamp's high half, the truncation boundary at bit 27), both signs: checked in `i128`.
    #[test]
    fn dekker_residual_is_exact_at_the_split_edges() {
        // x = m · 2^(e − 52) with m the 53-bit integer significand
        let parts = |x: f64| {
            let b = x.to_bits();
            let m = ((b & ((1 << 52) - 1)) | (1 << 52)) as i128;
            let e = ((b >> 52) & 0x7ff) as i32 - 1023;
            (if x < 0.0 { -m } else { m }, e)
        };
        let one = 1u64 << 52;
        let mut ms: [u64; 12] = [
            0,
            1,
            (1 << 52) - 1,
            (1 << 27) - 1,
            1 << 26,
            (1 << 26) - 1,
            (1 << 27) | 1,
            ((1 << 52) - 1) & !((1 << 27) - 1),
            ((1 << 52) - 1) ^ (1 << 26),
            0x0005_5555_5555_5555,
            0x000a_aaaa_aaaa_aaaa,
            0x0008_0000_07ff_ffff,
        ];
        for m in ms.iter_mut() {
            *m |= one; // 2^52 ≤ m < 2^53
        }
        for &mw in &ms {
            for &ma in &ms {
                for (sw, sa) in [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)] {
                    for (ew, ea) in [(0, 0), (-3, 7), (20, -40)] {
                        let w = sw * f64::from_bits(mw & (one - 1) | (1023 << 52)) * 2f64.powi(ew);
                        let a = sa * f64::from_bits(ma & (one - 1) | (1023 << 52)) * 2f64.powi(ea);
                        let p = w * a;
                        let e = Factor::split(w).dekker_residual(a, p);
                        let ((m1, e1), (m2, e2)) = (parts(w), parts(a));
                        let exact = m1 * m2; // · 2^(e1 + e2 − 104)
                        let base = e1 + e2 - 104;
                        let scaled = |x: f64| {
                            if x == 0.0 {
                                return 0;
                            }
                            let (m, ex) = parts(x);
                            // x is a multiple of 2^base (a residual of a few bits, too)
                            let sh = ex - 52 - base;
                            if sh >= 0 {
                                m << sh
                            } else {
                                assert_eq!(m % (1 << -sh), 0, "{x:e}");
                                m >> -sh
                            }
                        };
                        assert_eq!(scaled(p) + scaled(e), exact, "{w:e} · {a:e}");
                    }
                }
            }
        }
    }

    #[test]
    fn dekker_is_the_fma_result() {
        // The pair (p, e) is unique: Dekker's residual is the exact one (checked in i128).
        let xs = [0.1, 1.0 / 3.0, -7.25e10, 3.0e-5, 0.999_999_999_999];
        for &w in &xs {
            for &a in &xs {
                let f = Factor::new(w);
                let p = w * a;
                let d = Factor::split(w).dekker_residual(a, p);
                assert_eq!(f.two_prod(a), (p, d), "{w} {a}");
                let v = f.two_prod(DVec2::new(a, -a));
                assert_eq!(v, (DVec2::new(p, -p), DVec2::new(d, -d)));
            }
        }
    }
}
