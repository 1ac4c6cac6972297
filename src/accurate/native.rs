//! Compensated native evaluation: compensated Wang-Ball (`⌊3n/2⌋` interpolations), compensated
//! Said-Ball (`m(m+2)` or `(m+1)²`), compensated de Casteljau (Bernstein, `n(n+1)/2`; Jiang
//! et al. 2010), each the crate's own scheme ([`crate::algorithms`], [`crate::eval`]) run on
//! compensated quantities ([`super::comp`]); α and β as compensated blends
//! `K₀ + p·(K₁ − K₀)` of the two classic results with the exact shape parameter `p` (no
//! rounded `1 − p`).

use super::comp::{Linear, Weights};
use crate::algorithms::{said_ball_scheme, wang_ball_scheme};
use crate::basis::{Classic, Family};
use crate::eval::de_casteljau_scheme;

/// The classic scheme of `basis` on compensated inputs `p(i)`. Inlined natively (the
/// schemes' loops stay in registers); one out-of-line copy per quantity type on wasm32,
/// where code size counts (the npm package's budget).
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
#[cfg_attr(target_arch = "wasm32", inline(never))]
fn classic<I: Linear>(basis: Classic, n: usize, p: impl Fn(usize) -> I, w: Weights) -> I {
    match basis {
        Classic::WangBall => wang_ball_scheme(n, p, w),
        Classic::SaidBall => said_ball_scheme(n, p, w),
        Classic::Bernstein => de_casteljau_scheme(n, p, w),
    }
}

/// `Σ Pᵢ fᵢ(t)` of `family` at degree `n` (no validation) on compensated inputs `p(i)`:
/// one classic scheme where the family is one basis (weight 0 or 1 on the second, or the two
/// bases the same at this degree), else the blend `K₀ + p (K₁ − K₀)`.
#[inline(always)]
pub(crate) fn native<I: Linear>(family: Family, n: usize, p: impl Fn(usize) -> I, t: f64) -> I {
    let w = Weights::new(t);
    let [(_, k0), (w1, k1)] = family.blend();
    if w1 == 0.0 || k0.coincides(k1, n) {
        return classic(k0, n, p, w);
    }
    if w1 == 1.0 {
        return classic(k1, n, p, w);
    }
    let a = classic(k0, n, &p, w);
    let c = classic(k1, n, &p, w);
    a.add(c.add(a.neg()).scale(w1))
}
