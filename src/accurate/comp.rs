//! The compensated interpolation (the template of Jiang, Li, Cheng & Su 2010 for de
//! Casteljau), written once for every interpolation scheme of the crate: a quantity is carried
//! as a value `v` (what the plain scheme computes), a first-order correction `e` (the
//! propagated rounding errors, computed exactly where they arise by [`eft`](super::eft)), and,
//! when asked for, a running bound `b ≥ |v + e − exact|` per coordinate.
//!
//! # One interpolation
//!
//! With `s + ŝ = 1 − t` exactly (TwoSum) and inputs `a ≈ v_a + e_a`, `c ≈ v_c + e_c`:
//!
//! ```text
//! (p₁, π₁) = TwoProd(s, v_a)    (p₂, π₂) = TwoProd(t, v_c)    (v, σ) = TwoSum(p₁, p₂)
//! e = (s·e_a + t·e_c) + ((π₁ + π₂ + σ) + ŝ·v_a)
//! ```
//!
//! so `s·v_a + t·v_c = v + π₁ + π₂ + σ` exactly, and the exact `(1 − t)·a + t·c` differs from
//! `v + e` only by the rounding of `e` (at most 4 roundings deep: `γ₄·A`,
//! `A = |π₁| + |π₂| + |σ| + |s e_a| + |t e_c| + |ŝ v_a|`), the second-order `ŝ·e_a`, and the
//! inputs' own errors: the running bound is `b = γ₄·A + |ŝ|·|e_a| + (|s| + |ŝ|)·b_a + |t|·b_c`.
//! Sums and scalings (for derivatives and blends) are the same with TwoSum / TwoProd.

use super::eft::{abs, two_sum, Factor};
use crate::algorithms::Interp;
use crate::point::Point;

/// The unit roundoff `u = 2⁻⁵³` of `f64`.
pub const U: f64 = f64::EPSILON / 2.0;

/// The absolute error an error-free transformation may make under gradual underflow, with
/// margin (`2⁻¹⁰⁶⁸ = 64·2⁻¹⁰⁷⁴`): added to the running bound at every operation, so that the
/// bound stays certified for subnormal intermediates (e.g. `t = 5·10⁻³²⁴`).
pub(crate) const ETA: f64 = f64::from_bits(64); // 64 · 2⁻¹⁰⁷⁴ (a subnormal)

/// `γ_k = k u / (1 − k u)`.
#[inline(always)]
pub const fn gamma(k: f64) -> f64 {
    k * U / (1.0 - k * U)
}

/// The parameter of a compensated scheme: `t`, and `1 − t = s + ŝ` exactly.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Weights {
    t: Factor,
    s: Factor,
    s_err: f64,
    abs_t: f64,
    abs_s: f64,
    abs_s_err: f64,
}

impl Weights {
    #[inline(always)]
    pub(crate) fn new(t: f64) -> Weights {
        let (s, s_err) = two_sum(1.0, -t);
        Weights {
            t: Factor::new(t),
            s: Factor::new(s),
            s_err,
            abs_t: t.abs(),
            abs_s: s.abs() + s_err.abs(),
            abs_s_err: s_err.abs(),
        }
    }
}

/// [`ETA`] in every coordinate.
#[inline(always)]
pub(crate) fn eta<P: Point<Scalar = f64>>() -> P {
    let mut e = P::ORIGIN;
    for k in 0..P::DIM {
        e.set_coord(k, ETA);
    }
    e
}

/// A compensated quantity: value, correction and (when `B`) running bound (module docs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Comp<P, const B: bool> {
    pub v: P,
    pub e: P,
    pub b: P,
}

impl<P: Point<Scalar = f64>, const B: bool> Comp<P, B> {
    /// An exact input (`e = b = 0`).
    #[inline(always)]
    pub(crate) fn exact(p: P) -> Self {
        Comp {
            v: p,
            e: P::ORIGIN,
            b: P::ORIGIN,
        }
    }

    /// `self + o`: `(v, σ) = TwoSum(v₁, v₂)`, `e = (σ + e₁) + e₂`,
    /// `b = γ₂ (|σ| + |e₁| + |e₂|) + b₁ + b₂`.
    #[inline(always)]
    pub(crate) fn add(self, o: Self) -> Self {
        let (v, sg) = two_sum(self.v, o.v);
        let e = (sg + self.e) + o.e;
        let b = if B {
            (abs(sg) + abs(self.e) + abs(o.e)) * gamma(2.0) + self.b + o.b + eta::<P>()
        } else {
            P::ORIGIN
        };
        Comp { v, e, b }
    }

    /// `−self` (exact).
    #[inline(always)]
    pub(crate) fn neg(self) -> Self {
        Comp {
            v: P::ORIGIN - self.v,
            e: P::ORIGIN - self.e,
            b: self.b,
        }
    }

    /// `w · self` for an exact scalar `w`: `(v, μ) = TwoProd(w, v₁)`, `e = μ + w·e₁`,
    /// `b = γ₂ (|μ| + |w e₁|) + |w| b₁`.
    #[inline(always)]
    pub(crate) fn scale(self, w: f64) -> Self {
        let (v, mu) = Factor::new(w).two_prod(self.v);
        let we = self.e * w;
        let e = mu + we;
        let b = if B {
            (abs(mu) + abs(we)) * gamma(2.0) + self.b * w.abs() + eta::<P>()
        } else {
            P::ORIGIN
        };
        Comp { v, e, b }
    }

    /// `(1 − t)·self + t·o` (module docs).
    #[inline(always)]
    pub(crate) fn lerp_comp(self, o: Self, w: &Weights) -> Self {
        let (p1, pi1) = w.s.two_prod(self.v);
        let (p2, pi2) = w.t.two_prod(o.v);
        let (v, sg) = two_sum(p1, p2);
        let (c1, c2, c3) = (self.e * w.s.value, o.e * w.t.value, self.v * w.s_err);
        // the propagated part first: 3 operations from e_a, e_c to e (the loop-carried chain)
        let e = (c1 + c2) + (((pi1 + pi2) + sg) + c3);
        let b = if B {
            let a = abs(pi1) + abs(pi2) + abs(sg) + abs(c1) + abs(c2) + abs(c3);
            a * gamma(4.0)
                + abs(self.e) * w.abs_s_err
                + self.b * w.abs_s
                + o.b * w.abs_t
                + eta::<P>()
        } else {
            P::ORIGIN
        };
        Comp { v, e, b }
    }
}

impl<P: Point<Scalar = f64>, const B: bool> Interp for Comp<P, B> {
    type S = Weights;
    #[inline(always)]
    fn lerp(self, other: Self, t: Weights) -> Self {
        self.lerp_comp(other, &t)
    }
}

/// A compensated value and its compensated derivative in `t`:
/// `((1 − t) a + t c)' = (c − a) + (1 − t) a' + t c'` with every operation compensated.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CompJet<P, const B: bool> {
    pub v: Comp<P, B>,
    pub d: Comp<P, B>,
}

impl<P: Point<Scalar = f64>, const B: bool> CompJet<P, B> {
    /// A constant exact input.
    #[inline(always)]
    pub(crate) fn exact(p: P) -> Self {
        CompJet {
            v: Comp::exact(p),
            d: Comp::exact(P::ORIGIN),
        }
    }
}

/// The linear operations of a compensated quantity that the blends of two schemes need.
pub(crate) trait Linear: Interp<S = Weights> {
    /// `self + o`.
    fn add(self, o: Self) -> Self;
    /// `−self`.
    fn neg(self) -> Self;
    /// `w · self`.
    fn scale(self, w: f64) -> Self;
}

impl<P: Point<Scalar = f64>, const B: bool> Linear for Comp<P, B> {
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Comp::add(self, o)
    }
    #[inline(always)]
    fn neg(self) -> Self {
        Comp::neg(self)
    }
    #[inline(always)]
    fn scale(self, w: f64) -> Self {
        Comp::scale(self, w)
    }
}

impl<P: Point<Scalar = f64>, const B: bool> Linear for CompJet<P, B> {
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        CompJet {
            v: self.v.add(o.v),
            d: self.d.add(o.d),
        }
    }
    #[inline(always)]
    fn neg(self) -> Self {
        CompJet {
            v: self.v.neg(),
            d: self.d.neg(),
        }
    }
    #[inline(always)]
    fn scale(self, w: f64) -> Self {
        CompJet {
            v: self.v.scale(w),
            d: self.d.scale(w),
        }
    }
}

impl<P: Point<Scalar = f64>, const B: bool> Interp for CompJet<P, B> {
    type S = Weights;
    #[inline(always)]
    fn lerp(self, o: Self, t: Weights) -> Self {
        CompJet {
            v: self.v.lerp_comp(o.v, &t),
            d: o.v.add(self.v.neg()).add(self.d.lerp_comp(o.d, &t)),
        }
    }
}
