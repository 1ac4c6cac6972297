//! Compensated Volk–Schumaker Horner on a double-double Bézier polygon (after Graillat,
//! Langlois & Louvet 2009 and Delgado & Peña's compensated Volk–Schumaker): what the curve
//! types' `eval_accurate` run, on the polygon `V = hi + lo` cached at construction
//! ([`super::bezier::residual`]).
//!
//! The plain scheme ([`crate::eval::horner`]) evaluates `c(t) = bⁿ Σₖ C(n, k) Wₖ rᵏ` with
//! `r = t/s`, `b = s = 1 − t` for `t ≤ ½` (`Wₖ = V_{n−k}`), and `r = s/t`, `b = t` otherwise
//! (`Wₖ = Vₖ`). Here every quantity is compensated ([`Comp`]: value, correction, bound):
//! `1 − t = s + ŝ` exactly (TwoSum); `r = r_h + r_l` in double-double (`r_h = fl(a/b)`, the
//! exact residual `a − r_h b` by TwoProd); `bⁿ` in double-double (binary powering, [`power`]); every
//! Horner step `acc·r + C(n, k)·(hiₖ + loₖ)` with TwoProd / TwoSum, the rounding errors
//! `π, σ` and the low-order terms `e·r_h + v·r_l + (C·hi)_err + C·lo` summed into the
//! correction; the final `acc · bⁿ` by TwoProd. One compensated step costs 2 TwoProds
//! (`acc·r_h`, `C·hi`), 1 TwoSum and 6 operations per coordinate (plus 12 for the running
//! bound), against 3 operations of the plain step; the step's value chain is the plain one
//! (a product and a sum), the correction runs beside it. In FMA builds the correction's two
//! products are fused (`fma(e, r_h, fma(v, r_l, q))`: 4 operations, two roundings fewer; the
//! bound below counts the unfused roundings and so covers both; [`super::eft`], module docs).
//!
//! **A priori bound** (`t ∈ [0, 1]`, no underflow): with `mag = (1 + 2|p|)(A₀ + A₁)` the
//! magnitude of the native schemes ([`crate::accurate`], module docs; `A` for a classic basis),
//! which bounds `Σⱼ (Σᵢ |Mᵢⱼ||Pᵢ|) Bⱼ(t)` and so the polygon's own magnitude `Σⱼ |Vⱼ| Bⱼ(t)`,
//!
//! ```text
//! |x − c| ≤ u|c| + K_n · mag,   K_n = γ₂ₙ₊₃ γ₃ₙ₊₇ + γ²₆₍ₙ₊₂₎ + (2n + 8) u².
//! ```
//!
//! *Sketch.* The exact Horner values `hₖ = hₖ₋₁ R + Wₖ` (exact `R`, `Wₖ`) minus the computed
//! `vₖ` satisfy `εₖ = εₖ₋₁ R + qₖ` with `qₖ = πₖ + σₖ + vₖ₋₁ r_l + (C·hi)ₖ,err + C·loₖ` plus
//! second-order terms, and the correction `eₖ` is that recurrence computed in floating point
//! (depth `2n + 3` with the 3 sums of `qₖ`): `|Σ eₖ − Σ εₖ| ≤ γ₂ₙ₊₃ Σₖ |qₖ||R|^{n−k}`. As
//! for compensated Horner, `Σ (|πₖ| + |σₖ|)|R|^{n−k} ≤ γ₂ₙ Σ |C Wₖ||R|^{n−k}`; `|r_l| ≤ u|R|`
//! and `|(C·hi)_err| ≤ u|C hi|` add `2u`, and `|loₖ|` is the error of the `f64` polygon, at
//! most `γₙ₊₄ Σᵢ |Mᵢₖ||Pᵢ|`: together `γ₂ₙ₊₃ (γ₂ₙ + γₙ₊₄ + 3u) ≤ γ₂ₙ₊₃ γ₃ₙ₊₇` after the
//! factor `bⁿ` (`|b|ⁿ Σ |C Wₖ||R|^{n−k} = Σⱼ |Vⱼ| Bⱼ(t)`). The polygon's residual error is
//! at most `γ²₆₍ₙ₊₂₎ mag` (Dot2 of at most `3(n + 1) + 1` products,
//! [`super::bezier::residual`]); the double-double `r` and `bⁿ` (relative errors `≤ 4u²` and
//! `≤ 3n u²`), the second-order products `e·r_l` and the final product add at most
//! `(2n + 8) u² mag`; the final `x = fl(v + e)` adds `u|c|`. `tests/accurate.rs` checks the
//! bound against exact rational values (ill-conditioned points included).
//!
//! **Running bound** (`B = true`): every quantity carries `b ≥ |v + e − exact|`, propagated
//! through each operation as in [`super::comp`] (the computed magnitudes of the summed terms
//! times `γ` of their rounding depth, the dropped second-order products, the inputs' bounds
//! times the factors), starting from the cached bound on `|V − hi − lo|`.

use super::comp::{eta, gamma, Comp, U};
#[cfg(all(feature = "std", target_feature = "fma"))]
use super::eft::mul_add;
use super::eft::{abs, two_sum, Factor};
use crate::point::Point;

/// A scalar in double-double with a bound: `|exact − (h + l)| ≤ b`.
#[derive(Clone, Copy, Debug)]
struct Dd {
    h: f64,
    l: f64,
    b: f64,
}

/// `C·(hi + lo)` for an exact integer `C < 2⁵³`, the point `hi + lo` known within `err`:
/// `(C hi, π) = TwoProd`, correction `π + C·lo`.
#[inline(always)]
fn scaled<P: Point<Scalar = f64>, const B: bool>(c: f64, hi: P, lo: P, err: P) -> Comp<P, B> {
    let (v, pi) = Factor::new(c).two_prod(hi);
    let cl = lo * c;
    let e = pi + cl;
    let b = if B {
        err * c + (abs(cl) + abs(e)) * U + eta::<P>()
    } else {
        P::ORIGIN
    };
    Comp { v, e, b }
}

/// `x·y` in double-double: `(h, π) = TwoProd(x_h, y_h)`, `l = fl(x_l y_h + fl(π + x_h y_l))`,
/// the product `x_l y_l` dropped; with `B` the running bound `(|π| + |x_h y_l| + |x_l y_h|)·γ₃`
/// (the three roundings of `l`) `+ |x_l||y_l| + x_b(|y_h| + |y_l|) + y_b(|x_h| + |x_l|) +
/// x_b y_b` (the dropped product and the inputs' bounds) `+ η`.
#[inline(always)]
fn dd_mul<const B: bool>(x: Dd, y: Dd) -> Dd {
    let (h, pi) = Factor::new(y.h).two_prod(x.h);
    let (t1, t2) = (x.h * y.l, x.l * y.h);
    Dd {
        h,
        l: t2 + (pi + t1),
        b: if B {
            (pi.abs() + t1.abs() + t2.abs()) * gamma(3.0)
                + x.l.abs() * y.l.abs()
                + x.b * (y.h.abs() + y.l.abs())
                + y.b * (x.h.abs() + x.l.abs() + x.b)
                + super::comp::ETA
        } else {
            0.0
        },
    }
}

/// `bⁿ` in double-double by binary powering ([`dd_mul`]): `⌊log₂ n⌋` squarings and
/// `popcount(n) − 1` products (3 for the sextic, against 6 for a chain of `n` factors). Its
/// relative error is at most `(n − 1)δ`, `δ` the relative error of one [`dd_mul`] (by induction,
/// `E(2k) ≤ 2E(k) + δ`, `E(j + k) ≤ E(j) + E(k) + δ`, `E(1) = 0`, up to `O(δ²)`): the bound of
/// the chain `bᵏ⁺¹ = bᵏ·b`. The same operations on every target, so the same bits.
#[inline(always)]
fn power<const B: bool>(b: Dd, n: usize) -> Dd {
    let mut acc: Option<Dd> = None;
    let (mut base, mut m) = (b, n);
    while m > 0 {
        if m & 1 == 1 {
            acc = Some(match acc {
                None => base,
                Some(a) => dd_mul::<B>(a, base),
            });
        }
        m >>= 1;
        if m > 0 {
            base = dd_mul::<B>(base, base);
        }
    }
    acc.unwrap_or(Dd {
        h: 1.0,
        l: 0.0,
        b: 0.0,
    })
}

/// `c(t) = bⁿ Σₖ Wₖ rᵏ` compensated (module docs); `coef(i, C(n, i))` is the compensated
/// `C(n, i)·Vᵢ` of Bézier index `i` (degree `n ≥ 0`).
#[inline(always)]
pub(crate) fn horner<P: Point<Scalar = f64>, const B: bool>(
    n: usize,
    coef: impl Fn(usize, f64) -> Comp<P, B>,
    t: f64,
) -> Comp<P, B> {
    let (s, s_err) = two_sum(1.0, -t);
    let low = t <= 0.5;
    // r = a / b with a, b in double-double (one of the low parts is 0).
    let (a, b) = if low {
        (
            Dd {
                h: t,
                l: 0.0,
                b: 0.0,
            },
            Dd {
                h: s,
                l: s_err,
                b: 0.0,
            },
        )
    } else {
        (
            Dd {
                h: s,
                l: s_err,
                b: 0.0,
            },
            Dd {
                h: t,
                l: 0.0,
                b: 0.0,
            },
        )
    };
    let rh = a.h / b.h;
    // ρ = a_h − r_h b_h, exact (the remainder of the rounded quotient is a double, and
    // `a_h − fl(r_h b_h)` is exact by Sterbenz): one fused multiply-add, or Dekker's product
    // with b_h as the pre-split factor and r_h as the operand (its split waits on the
    // division, shorter than a Veltkamp split of r_h, [`Factor::two_prod`]). The same double
    // either way (module docs of [`super::eft`]).
    #[cfg(all(feature = "std", target_feature = "fma"))]
    let rho = (-rh).mul_add(b.h, a.h);
    #[cfg(not(all(feature = "std", target_feature = "fma")))]
    let rho = {
        let (q, qe) = Factor::new(b.h).two_prod(rh);
        (a.h - q) - qe
    };
    let rbl = rh * b.l;
    let num = (rho + a.l) - rbl;
    let rl = num / b.h;
    let r = Dd {
        h: rh,
        l: rl,
        b: if B {
            let inv = 1.0 / b.h.abs();
            ((rho.abs() + a.l.abs() + rbl.abs()) * gamma(2.0)
                + num.abs() * b.l.abs() * inv * (1.0 + 4.0 * U))
                * inv
                * (1.0 + 4.0 * U)
                + rl.abs() * U
                + super::comp::ETA
        } else {
            0.0
        },
    };
    let r_abs = r.h.abs() + r.l.abs() + r.b;
    let fr = Factor::new(r.h);
    let row = crate::math::binomial_row(n);
    // One compensated Horner step `acc·r + w` in double-double. A macro, not a closure: with
    // the running bound a closure is large enough that LLVM calls it from the unrolled loop
    // instead of inlining it (measured slower).
    macro_rules! step {
        ($acc:expr, $w:expr) => {{
            let (acc, w): (Comp<P, B>, Comp<P, B>) = ($acc, $w);
            let (p, pi) = fr.two_prod(acc.v);
            let (v, sg) = two_sum(p, w.v);
            let c1 = acc.e * r.h;
            let c2 = acc.v * r.l;
            // The correction `e·r_h + v·r_l + π + σ + w_e`: with FMA the two products fused
            // (two roundings fewer, the same bound; the value chain is unchanged, the
            // correction's last bits may differ from a build without FMA), else as written.
            #[cfg(all(feature = "std", target_feature = "fma"))]
            let e = mul_add(acc.e, r.h, mul_add(acc.v, r.l, (pi + sg) + w.e));
            #[cfg(not(all(feature = "std", target_feature = "fma")))]
            let e = c1 + ((pi + sg) + (c2 + w.e));
            let bnd = if B {
                let t = abs(pi) + abs(sg) + abs(c1) + abs(c2) + abs(w.e);
                t * gamma(4.0)
                    + abs(acc.v) * r.b
                    + abs(acc.e) * (r.l.abs() + r.b)
                    + acc.b * r_abs
                    + w.b
                    + eta::<P>()
            } else {
                P::ORIGIN
            };
            Comp { v, e, b: bnd }
        }};
    }
    // Wₖ = V_{n−k} (t ≤ ½) or Vₖ, with C(n, k) = C(n, n − k). Natively two loops, so that
    // neither tests the direction nor checks an index per step, over `1..n + 1` rather than
    // `1..=n` (with the inclusive range's extra exit test the sextic's loop stayed rolled, and
    // scalar in FMA builds; with the half-open range LLVM unrolls it and computes the two
    // coordinates of a `DVec2` in one SIMD register; BENCHMARKS.md, *Accurate evaluation*).
    // The same operations in the same order as one loop over an index map: the bits do not
    // depend on the loop's shape.
    let mut acc;
    if cfg!(target_arch = "wasm32") {
        // one loop (a smaller .wasm, the npm package's budget), the same bits
        let idx = |k: usize| if low { n - k } else { k };
        acc = coef(idx(0), 1.0);
        for (k, &c) in row.iter().enumerate().skip(1) {
            acc = step!(acc, coef(idx(k), c));
        }
    } else if low {
        acc = coef(n, 1.0);
        #[allow(clippy::needless_range_loop)] // the index form measured to vectorize
        for k in 1..n + 1 {
            acc = step!(acc, coef(n - k, row[k]));
        }
    } else {
        acc = coef(0, 1.0);
        #[allow(clippy::needless_range_loop)]
        for k in 1..n + 1 {
            acc = step!(acc, coef(k, row[k]));
        }
    }
    let pw = power::<B>(b, n);
    // acc · bⁿ
    let (x, pi) = Factor::new(pw.h).two_prod(acc.v);
    let (c1, c2) = (acc.v * pw.l, acc.e * pw.h);
    let e = pi + (c1 + c2);
    let bnd = if B {
        (abs(pi) + abs(c1) + abs(c2)) * gamma(2.0)
            + abs(acc.e) * pw.l.abs()
            + acc.b * (pw.h.abs() + pw.l.abs() + pw.b)
            + (abs(acc.v) + abs(acc.e)) * pw.b
            + eta::<P>()
    } else {
        P::ORIGIN
    };
    Comp { v: x, e, b: bnd }
}

/// The compensated point at `t` of the Bézier polygon `V` given by `hi` and the scaled low
/// parts `lo` of [`super::bezier::residual`] (`C(n, i)·Vᵢ = fl(C(n, i)·hiᵢ) + loᵢ` within
/// `C(n, i)·err`).
#[inline(always)]
pub(crate) fn eval<P: Point<Scalar = f64>, const B: bool>(
    hi: &[P],
    lo: &[P],
    err: P,
    t: f64,
) -> Comp<P, B> {
    // (natively: the lengths agree, so the unrolled steps index without checks)
    #[cfg(not(target_arch = "wasm32"))]
    let lo = &lo[..hi.len()];
    horner(
        hi.len() - 1,
        |i, c| Comp {
            v: hi[i] * c,
            e: lo[i],
            b: if B { err * c } else { P::ORIGIN },
        },
        t,
    )
}

/// The compensated first derivative `n Σ (Vᵢ₊₁ − Vᵢ) Bᵢ,ₙ₋₁(t)`: the unscaled low parts
/// `(loᵢ − π)/C(n, i)` (`(fl(C hiᵢ), π) = TwoProd(C(n, i), hiᵢ)`), the differences in
/// double-double (TwoSum of the high parts plus the difference of the low parts), each scaled
/// by the integer `n·C(n − 1, i)`.
#[inline(always)]
pub(crate) fn deriv<P: Point<Scalar = f64>, const B: bool>(
    hi: &[P],
    lo: &[P],
    err: P,
    t: f64,
) -> Comp<P, B> {
    let n = hi.len() - 1;
    let nf = n as f64;
    let row = crate::math::binomial_row(n);
    // Vᵢ − hiᵢ = (loᵢ − πᵢ)/C(n, i) within err + u(|loᵢ − πᵢ|/C + |unscaled|)
    let unscaled = |i: usize| {
        let c = row[i];
        let (_, pi) = Factor::new(c).two_prod(hi[i]);
        let d = lo[i] - pi;
        let l = d * (1.0 / c);
        let b = if B {
            err + (abs(d) * (1.0 / c) + abs(l)) * (2.0 * U)
        } else {
            P::ORIGIN
        };
        (l, b)
    };
    horner(
        n - 1,
        |i, c| {
            let ((l0, b0), (l1, b1)) = (unscaled(i), unscaled(i + 1));
            let (dh, de) = two_sum(hi[i + 1], P::ORIGIN - hi[i]);
            let dlo = l1 - l0;
            let dl = de + dlo;
            let derr = if B {
                b0 + b1 + (abs(dlo) + abs(dl)) * U
            } else {
                P::ORIGIN
            };
            scaled(c * nf, dh, dl, derr)
        },
        t,
    )
}
