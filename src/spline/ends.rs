//! Closed-form first and second derivatives at the ends of a curve of any family and degree
//! (SPEC §9), as fixed linear combinations of the control points `b₀ … bₙ`.
//!
//! At `t = 0`, `p′(0) = a·(b₁ − b₀)` and `p″(0) = Σᵢ cᵢ bᵢ`, with (`m = ⌊n/2⌋`):
//!
//! | basis | `a` | `p″(0)` |
//! |---|---|---|
//! | Bernstein | `n` | `n(n−1)(b₀ − 2b₁ + b₂)` |
//! | Wang-Ball, `n ≥ 4` | `2` | `2b₀ − 12b₁ + 8b₂ + 2bₙ` (the far end enters through `Wₙ = t²(…)`) |
//! | Wang-Ball = Said-Ball, `n = 3` | `2` | `2b₀ − 8b₁ + 4b₂ + 2b₃` |
//! | Said-Ball, `n ≥ 4` | `m + 1` | `(m+1)[m·b₀ − 2(m+1)·b₁ + (m+2)·b₂]` |
//! | Wang-Ball, Said-Ball, `n ≤ 2` | as Bernstein | as Bernstein |
//!
//! and the families blend them with their weights ([`Family::blend`]): α: `a = 2 + (m−1)α`,
//! `p″(0) = (1−α)·[Wang] + α·[Said]`; β: `a = (m+1) + (n−m−1)β`,
//! `p″(0) = (1−β)·[Said] + β·[Bernstein]` (for `n = 6`: the paper's `(2α + 2)(P₁ − P₀)` and
//! `(2β + 4)(Q₁ − Q₀)`). At `t = 1` replace `bᵢ` by `bₙ₋ᵢ` and negate `p′`:
//! `p′(1) = a·(bₙ − bₙ₋₁)`, `p″(1) = Σᵢ cᵢ bₙ₋ᵢ`.
//!
//! So `p′` at an end involves the end point and its neighbour only, and `p″(0)` the points
//! `b₀, b₁, b₂` and — for the α family of degree `n ≥ 3` — the far end point `bₙ`.

use crate::basis::{Classic, Family, MAX_POINTS};
use crate::point::{Point, Scalar};
use crate::Curve;

/// The end-derivative formula of one family and degree at `t = 0` (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct EndForm {
    /// `p′(0) = a (b₁ − b₀)`.
    pub a: f64,
    /// `p″(0) = Σ c[i] bᵢ` (`c[i] = 0` for `i > n`).
    pub c: [f64; MAX_POINTS],
}

fn classic_form(k: Classic, n: usize) -> EndForm {
    let mut c = [0.0; MAX_POINTS];
    let nf = n as f64;
    let bernstein = |c: &mut [f64; MAX_POINTS]| {
        if n >= 2 {
            let f = nf * (nf - 1.0);
            c[0] = f;
            c[1] = -2.0 * f;
            c[2] = f;
        }
        EndForm { a: nf, c: *c }
    };
    match (k, n) {
        (Classic::Bernstein, _) | (_, 0..=2) => bernstein(&mut c),
        (_, 3) => {
            c[..4].copy_from_slice(&[2.0, -8.0, 4.0, 2.0]);
            EndForm { a: 2.0, c }
        }
        (Classic::WangBall, _) => {
            c[0] = 2.0;
            c[1] = -12.0;
            c[2] = 8.0;
            c[n] = 2.0;
            EndForm { a: 2.0, c }
        }
        (Classic::SaidBall, _) => {
            let m = (n / 2) as f64;
            c[0] = (m + 1.0) * m;
            c[1] = -2.0 * (m + 1.0) * (m + 1.0);
            c[2] = (m + 1.0) * (m + 2.0);
            EndForm { a: m + 1.0, c }
        }
    }
}

/// The end form of `family` at degree `n` (`1 ≤ n ≤ 24`): the blend of the classic forms.
pub(crate) fn end_form(family: Family, n: usize) -> EndForm {
    let [(w0, k0), (w1, k1)] = family.blend();
    let (f0, f1) = (classic_form(k0, n), classic_form(k1, n));
    if w1 == 0.0 || f0 == f1 {
        return f0;
    }
    let mut c = [0.0; MAX_POINTS];
    for (i, x) in c.iter_mut().enumerate() {
        *x = w0 * f0.c[i] + w1 * f1.c[i];
    }
    EndForm {
        a: w0 * f0.a + w1 * f1.a,
        c,
    }
}

/// First and second derivative at one end, with the magnitudes of the sums that form them
/// (`a(‖b₁‖ + ‖b₀‖)`, `Σ |cᵢ| ‖bᵢ‖`, ∞-norms): the scale of their rounding errors.
#[derive(Clone, Copy, Debug)]
pub(crate) struct EndDerivatives<P> {
    pub d1: P,
    pub d2: P,
    pub mag1: f64,
    pub mag2: f64,
}

/// The derivatives at `t = 0` (`at_end = false`) or `t = 1` (`true`) by the closed forms.
pub(crate) fn end_derivatives<P: Point>(curve: &Curve<P>, at_end: bool) -> EndDerivatives<P> {
    let n = curve.degree();
    let f = end_form(curve.family(), n);
    let pts = curve.points();
    let b = |i: usize| if at_end { pts[n - i] } else { pts[i] };
    let s = |x: f64| P::Scalar::from_f64(x);
    let norm = |p: P| p.max_abs().to_f64();
    let sign = if at_end { -1.0 } else { 1.0 };
    let d1 = (b(1) - b(0)) * s(sign * f.a);
    let mag1 = f.a.abs() * (norm(b(1)) + norm(b(0)));
    let mut d2 = P::ORIGIN;
    let mut mag2 = 0.0;
    for (i, &c) in f.c.iter().enumerate().take(n + 1) {
        if c != 0.0 {
            d2 = d2 + b(i) * s(c);
            mag2 += c.abs() * norm(b(i));
        }
    }
    EndDerivatives { d1, d2, mag1, mag2 }
}

/// `(p′(0), p″(0))` of `curve` by the closed forms of the module docs (no evaluation of the
/// curve: a fixed combination of at most four control points).
///
/// ```
/// use ballcurve::{Curve, Family, glam::DVec2, spline::derivatives_at_start};
/// let p: Vec<DVec2> = (0..7).map(|i| DVec2::new(i as f64, (i * i) as f64)).collect();
/// let c = Curve::new(Family::Alpha(0.0), &p)?;       // sextic Wang-Ball
/// let (d1, d2) = derivatives_at_start(&c);
/// assert_eq!(d1, 2.0 * (p[1] - p[0]));
/// assert_eq!(d2, 2.0 * p[0] - 12.0 * p[1] + 8.0 * p[2] + 2.0 * p[6]);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn derivatives_at_start<P: Point>(curve: &Curve<P>) -> (P, P) {
    let d = end_derivatives(curve, false);
    (d.d1, d.d2)
}

/// `(p′(1), p″(1))` of `curve` by the closed forms of the module docs.
pub fn derivatives_at_end<P: Point>(curve: &Curve<P>) -> (P, P) {
    let d = end_derivatives(curve, true);
    (d.d1, d.d2)
}
