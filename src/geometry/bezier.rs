//! Bézier polygons in `f64`: the one representation every geometry operation computes on.
//!
//! `Bez<V>` is a Bézier curve `b(t) = Σ Vᵢ Bᵢⁿ(t)` of degree `n ≤ 24` (any family's curve
//! reaches it through its cached polygon `V = P·M`), with the operations the toolkit shares:
//! evaluation (Volk–Schumaker, [`crate::eval`]), hodograph, de Casteljau subdivision,
//! sub-segments, and the control-polygon bounds behind the convex-hull property.

use super::{GeoPoint, Vector};
use crate::basis::MAX_POINTS;
use crate::eval::{hodograph_into, horner_unchecked};

/// A Bézier polygon of degree `n` (`n + 1` points, `0 ≤ n ≤ 24`) in `f64`.
///
/// The capacity `N` (points, `n < N`; default 25) lets an operation on low degrees subdivide
/// small arrays ([`Bez::resized`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bez<V, const N: usize = MAX_POINTS> {
    n: usize,
    v: [V; N],
}

impl<V: Vector, const N: usize> Bez<V, N> {
    /// The same polygon with capacity `M` (`degree < M`; extra points are dropped otherwise).
    #[cfg_attr(not(feature = "compact"), inline)]
    #[cfg_attr(feature = "compact", inline(never))]
    pub(crate) fn resized<const M: usize>(&self) -> Bez<V, M> {
        let mut v = [V::ORIGIN; M];
        let n = self.n.min(M - 1);
        v[..=n].copy_from_slice(&self.v[..=n]);
        Bez { n, v }
    }

    /// The polygon of `points` (`1 ≤ len ≤ 25`), widened to `f64`. In `compact` builds (the
    /// `.wasm`) this and the other cold helpers marked so are compiled once, not inlined at
    /// every use.
    #[cfg_attr(not(feature = "compact"), inline)]
    #[cfg_attr(feature = "compact", inline(never))]
    pub(crate) fn from_points<P: GeoPoint<F64 = V>>(points: &[P]) -> Self {
        Self::from_points_inline(points)
    }

    /// [`Self::from_points`], always inlined: for the per-point operations (curvature), whose
    /// work is as small as the call and the copies of a compiled `from_points`.
    #[inline(always)]
    pub(crate) fn from_points_inline<P: GeoPoint<F64 = V>>(points: &[P]) -> Self {
        let mut v = [V::ORIGIN; N];
        let n = points.len().clamp(1, N) - 1;
        for (dst, src) in v.iter_mut().zip(points.iter()).take(n + 1) {
            *dst = src.to_f64v();
        }
        Bez { n, v }
    }

    /// The polygon of `f64` points (`1 ≤ len ≤ 25`).
    #[inline]
    #[cfg_attr(not(any(test, feature = "kurbo")), allow(dead_code))]
    pub(crate) fn new(points: &[V]) -> Self {
        let mut v = [V::ORIGIN; N];
        let n = points.len().clamp(1, N) - 1;
        v[..=n].copy_from_slice(&points[..=n]);
        Bez { n, v }
    }

    /// The degree.
    #[inline(always)]
    pub(crate) fn degree(&self) -> usize {
        self.n
    }

    /// The `n + 1` control points.
    #[inline(always)]
    pub(crate) fn points(&self) -> &[V] {
        &self.v[..=self.n]
    }

    /// The first control point `b(0)`.
    #[inline(always)]
    pub(crate) fn start(&self) -> V {
        self.v[0]
    }

    /// The last control point `b(1)`.
    #[inline(always)]
    pub(crate) fn end(&self) -> V {
        self.v[self.n]
    }

    /// `b(t)` (Volk–Schumaker).
    #[inline]
    pub(crate) fn eval(&self, t: f64) -> V {
        horner_unchecked(self.points(), t)
    }

    /// The hodograph `b′` as a polygon of degree `n − 1`: `n (Vᵢ₊₁ − Vᵢ)`; for `n = 0` the
    /// zero polygon of degree 0.
    #[cfg_attr(not(feature = "compact"), inline)]
    #[cfg_attr(feature = "compact", inline(never))]
    pub(crate) fn hodograph(&self) -> Self {
        self.hodograph_inline()
    }

    /// [`Self::hodograph`], always inlined (as [`Self::from_points_inline`]).
    #[inline(always)]
    pub(crate) fn hodograph_inline(&self) -> Self {
        let mut v = [V::ORIGIN; N];
        if self.n == 0 {
            return Bez { n: 0, v };
        }
        hodograph_into(self.points(), &mut v);
        Bez { n: self.n - 1, v }
    }

    /// Splits at `t` (de Casteljau) into the polygons of `[0, t]` and `[t, 1]`.
    #[inline]
    pub(crate) fn split(&self, t: f64) -> (Self, Self) {
        let n = self.n;
        let mut w = self.v;
        let mut left = [V::ORIGIN; N];
        let mut right = [V::ORIGIN; N];
        left[0] = w[0];
        right[n] = w[n];
        for level in 1..=n {
            for i in 0..=n - level {
                w[i] = w[i].lerp_to(w[i + 1], t);
            }
            left[level] = w[0];
            right[n - level] = w[n - level];
        }
        (Bez { n, v: left }, Bez { n, v: right })
    }

    /// Splits at `t` in place (de Casteljau): `self` becomes the polygon of `[t, 1]`, `left`
    /// receives that of `[0, t]` (the same points as [`split`](Self::split), without the
    /// copies: the walks that cut a curve left to right keep one remainder).
    #[inline]
    pub(crate) fn split_in_place(&mut self, t: f64, left: &mut Self) {
        let n = self.n;
        left.n = n;
        left.v[0] = self.v[0];
        for level in 1..=n {
            for i in 0..=n - level {
                self.v[i] = self.v[i].lerp_to(self.v[i + 1], t);
            }
            left.v[level] = self.v[0];
        }
    }

    /// The polygon of the part `[t0, t1]` reparametrised to `[0, 1]` (`t0 < t1`; reversed
    /// when `t0 > t1`).
    pub(crate) fn subsegment(&self, t0: f64, t1: f64) -> Self {
        if t0 > t1 {
            return self.subsegment(t1, t0).reversed();
        }
        let right = if t0 == 0.0 { *self } else { self.split(t0).1 };
        if t1 >= 1.0 && t0 == 0.0 {
            return right;
        }
        let u = if t0 == 1.0 {
            0.0
        } else {
            (t1 - t0) / (1.0 - t0)
        };
        if u >= 1.0 {
            right
        } else {
            right.split(u).0
        }
    }

    /// The same curve traversed backwards.
    #[cfg_attr(not(feature = "compact"), inline)]
    #[cfg_attr(feature = "compact", inline(never))]
    pub(crate) fn reversed(&self) -> Self {
        let mut v = [V::ORIGIN; N];
        for (dst, src) in v.iter_mut().zip(self.v[..=self.n].iter().rev()) {
            *dst = *src;
        }
        Bez { n: self.n, v }
    }

    /// Componentwise min and max of the control points: a box containing the curve on
    /// `[0, 1]` (convex hull property).
    #[inline]
    pub(crate) fn control_box(&self) -> (V, V) {
        let mut lo = self.v[0];
        let mut hi = self.v[0];
        for p in &self.v[1..=self.n] {
            lo = lo.min_v(*p);
            hi = hi.max_v(*p);
        }
        (lo, hi)
    }

    /// Largest absolute coordinate of the control points (the scale for rounding margins).
    #[cfg_attr(not(feature = "compact"), inline)]
    #[cfg_attr(feature = "compact", inline(never))]
    pub(crate) fn max_abs(&self) -> f64 {
        self.points()
            .iter()
            .map(|p| p.max_abs())
            .fold(0.0, |a, b| if b > a { b } else { a })
    }
}

/// A Bézier polygon prepared for repeated evaluation of `b`, `b′` and `b″` at one parameter:
/// the polygons of the hodographs with their binomials `C(n, i)` multiplied in, so that one
/// division-free pass ([`Jet::at`]) gives all three.
pub(crate) struct Jet<V, const N: usize = MAX_POINTS> {
    /// `C(d, i)·Vᵢ` of `b`, `b′`, `b″` (`d` each one's degree).
    b: [Bez<V, N>; 3],
}

impl<V: Vector, const N: usize> Jet<V, N> {
    /// Prepares `b` (degree `n ≥ 0`; derivatives of order above `n` are zero).
    pub(crate) fn new(b: &Bez<V, N>) -> Self {
        let h1 = b.hodograph();
        let h2 = h1.hodograph();
        let mut out = [*b, h1, h2];
        for poly in out.iter_mut() {
            let d = poly.n;
            for (i, p) in poly.v.iter_mut().enumerate().take(d + 1) {
                *p = *p * crate::math::binomial(d, i) as f64;
            }
        }
        Jet { b: out }
    }

    /// `[b(t), b′(t), b″(t)]`, for `t ∈ [0, 1]`: each `Σ pᵢ·tⁱsᵈ⁻ⁱ` (`s = 1 − t`, the `pᵢ`
    /// carrying their binomials) by the division-free scheme `r ← r·s + pᵢ·tⁱ`, every term a
    /// positive multiple of its coefficient on `[0, 1]` (the rounding of Volk–Schumaker's
    /// Horner in `t/s`, without its division and its branch on `t ≤ ½`, which were the
    /// longest part of a flattening step's dependency chain: the sextics' `flatten(1e-3)`
    /// took 0.82 of the time, the cubics' 0.89). At `t = 0` and `t = 1` the value is the end
    /// point exactly.
    #[inline(always)]
    pub(crate) fn at(&self, t: f64) -> [V; 3] {
        let s = 1.0 - t;
        let n = self.b[0].degree();
        if !super::roots::COMPACT && N >= 3 && n == N - 1 {
            // Degree N − 1 exactly: slices of constant length, so the loops unroll (not in
            // `compact` builds, whose one capacity makes this degree 24: unrolled 25-point
            // loops are kilobytes of code for the rarest degree).
            return [
                bernstein_sum(&self.b[0].v[..N], t, s),
                bernstein_sum(&self.b[1].v[..N - 1], t, s),
                bernstein_sum(&self.b[2].v[..N - 2], t, s),
            ];
        }
        let mut out = [V::ORIGIN; 3];
        for (k, o) in out.iter_mut().enumerate() {
            *o = bernstein_sum(self.b[k].points(), t, s);
        }
        if n < 2 {
            out[2] = V::ORIGIN;
        }
        if n < 1 {
            out[1] = V::ORIGIN;
        }
        out
    }
}

/// `Σ pᵢ·tⁱsᵈ⁻ⁱ` (`d = len − 1`, `s = 1 − t`; the `pᵢ` carry their binomials) by
/// `r ← r·s + pᵢ·tⁱ` ([`Jet::at`]).
#[inline(always)]
fn bernstein_sum<V: Vector>(pts: &[V], t: f64, s: f64) -> V {
    let mut acc = pts[0];
    let mut tk = 1.0;
    for p in &pts[1..] {
        tk *= t;
        acc = acc * s + *p * tk;
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn sample() -> Bez<DVec2> {
        Bez::new(&[
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 3.0),
            DVec2::new(4.0, -1.0),
            DVec2::new(6.0, 2.0),
        ])
    }

    #[test]
    fn split_pieces_reproduce_the_curve() {
        let b = sample();
        let (l, r) = b.split(0.25);
        let close = |a: DVec2, b: DVec2| (a - b).length() <= 1e-14;
        assert!(close(l.eval(0.5), b.eval(0.125)));
        assert!(close(r.eval(0.5), b.eval(0.625)));
        assert!(close(l.end(), b.eval(0.25)));
        assert_eq!(l.end(), r.start());
        let (mut right, mut left) = (b, b);
        right.split_in_place(0.25, &mut left);
        assert_eq!((left, right), (l, r));
    }

    #[test]
    fn subsegment_and_reverse() {
        let b = sample();
        let s = b.subsegment(0.25, 0.75);
        let close = |a: DVec2, b: DVec2| (a - b).length() <= 1e-14;
        assert!(close(s.start(), b.eval(0.25)));
        assert!(close(s.end(), b.eval(0.75)));
        assert!(close(s.eval(0.5), b.eval(0.5)));
        let r = b.subsegment(0.75, 0.25);
        assert_eq!(r.start(), s.end());
        assert_eq!(b.subsegment(0.0, 1.0), b);
    }

    #[test]
    fn jet_gives_value_and_derivatives() {
        let b = sample();
        let jet = Jet::new(&b);
        let (h1, h2) = (b.hodograph(), b.hodograph().hodograph());
        for t in [0.0, 0.2, 0.5, 0.7, 1.0] {
            let [p, d1, d2] = jet.at(t);
            let close = |a: DVec2, b: DVec2| (a - b).length() <= 1e-13;
            assert!(close(p, b.eval(t)) && close(d1, h1.eval(t)) && close(d2, h2.eval(t)));
        }
        assert_eq!(jet.at(1.0)[0], b.end());
        assert_eq!(jet.at(0.0)[0], b.start());
    }

    #[test]
    fn hodograph_of_a_cubic() {
        let h = sample().hodograph();
        assert_eq!(h.degree(), 2);
        assert_eq!(h.points()[0], DVec2::new(3.0, 9.0));
        assert_eq!(
            sample().control_box(),
            (DVec2::new(0.0, -1.0), DVec2::new(6.0, 3.0))
        );
    }
}
