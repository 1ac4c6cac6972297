//! Interpolating splines of least bending energy.
//!
//! [`Spline::interpolate`] builds `k` segments on the knots `0, 1, …, k` through data points
//! `d₀ … d_k` and picks the free control points so that the total bending energy
//! `Σᵢ ∫₀¹ |cᵢ″|²` is smallest under the requested continuity. It works on the Bézier
//! polygons `V` of the segments (and converts each to the requested family at the end), with
//! the first and second derivatives at the data points as unknowns — `Tⱼ = s′(j)`,
//! `Aⱼ = s″(j)` — so that the continuity holds by construction (degree `n`, `h = 1`):
//!
//! `V₀ = dⱼ, V₁ = dⱼ + Tⱼ/n, V₂ = dⱼ + 2Tⱼ/n + Aⱼ/(n(n−1))` and mirrored at the segment end
//! (`Vₙ = dⱼ₊₁, Vₙ₋₁ = dⱼ₊₁ − Tⱼ₊₁/n, Vₙ₋₂ = dⱼ₊₁ − 2Tⱼ₊₁/n + Aⱼ₊₁/(n(n−1))`).
//!
//! - **C²** (`n ≥ 3`; computed at degree 5 and reduced for `n = 3, 4`): unknowns `Tⱼ, Aⱼ` and the inner points `V₃ … Vₙ₋₃` of every segment;
//!   the energy is a positive definite quadratic in them (it vanishes only for a straight
//!   spline, which cannot interpolate zero perturbations unless it is zero), so the minimizer
//!   solves one symmetric banded system (bandwidth `n + 1`; Cholesky on its envelope).
//! - **C¹** (`n ≥ 3`): the tangents are local, from the data (Bessel's parabola through
//!   `dⱼ₋₁, dⱼ, dⱼ₊₁`, on uniform knots the Catmull–Rom tangent `(dⱼ₊₁ − dⱼ₋₁)/2`); the inner
//!   points `V₂ … Vₙ₋₂` of each segment minimize its own energy (a small system per segment).
//! - **G⁰**: straight segments (energy 0, the minimizer).
//! - G¹ and G² requests are met by the C¹ and C² constructions (which imply them).
//!
//! **What the minimizer is.** By Holladay's theorem the natural cubic spline minimizes
//! `∫|s″|²` among *all* C² (indeed H²) interpolants, and the cubic Hermite segment minimizes
//! it among all curves with given end points and end derivatives. Both are representable at
//! every degree `n ≥ 3` (degree elevation keeps C²), so the least-energy spline of degree `n`
//! *is* the cubic one elevated: natural/clamped/periodic cubic spline for C², cubic Hermite
//! with the Bessel tangents for C¹ (the tests check this against an exact rational cubic
//! spline). The higher degree adds no lower energy here; it pays off where the points are
//! held fixed and the shape parameter is the handle ([`Spline::set_parameter`]), and in
//! fitting.
//!
//! Ends ([`Ends`]): `Natural` leaves `T₀, A₀, T_k, A_k` free — the energy minimizer then
//! satisfies the natural end conditions of the variational problem by itself (for C¹:
//! Bessel end tangents, the tangent of the parabola through the first or last three points);
//! `Clamped(start, end)` fixes `T₀ = start`, `T_k = end` (derivatives with respect to the
//! global parameter); `Periodic` closes the curve with a segment from the last point back to
//! the first (a data set whose last point equals its first is taken as already closed) and
//! makes that join as continuous as the others.
//!
//! **The shape parameter.** Every admissible family of degree `n` spans the polynomials of
//! degree `≤ n`, so the minimum over free control points is the same polynomial spline for
//! every family and parameter: the parameter is not an extra degree of freedom here, and the
//! segments keep the parameter of `family`. (With the control points fixed it is one — see
//! [`fit::min_energy_parameter`](crate::fit::min_energy_parameter) and
//! [`Spline::set_parameter`], which keeps the continuity.)

use super::{check_data, Continuity, Spline};
use crate::algorithms::reduce_best;
use crate::basis::{Family, MAX_POINTS};
use crate::error::{check_finite, Error};
use crate::fit::energy::energy_matrix;
use crate::point::{Point, Scalar};
use crate::solve::Envelope;
use crate::Curve;

/// End conditions of [`Spline::interpolate`] (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Ends<P> {
    /// No conditions: the energy minimizer's own (natural) end conditions.
    Natural,
    /// Given first derivatives `s′(u₀)`, `s′(u_k)` at the two ends.
    Clamped(P, P),
    /// A closed spline: the last point joins the first with the same continuity.
    Periodic,
}

/// A control point as an affine function of the unknowns: `c + Σ coef·x[index]`.
#[derive(Clone, Copy)]
struct Lin<P> {
    c: P,
    terms: [(usize, f64); 2],
    len: usize,
}

impl<P: Point> Lin<P> {
    fn fixed(c: P) -> Self {
        Lin {
            c,
            terms: [(0, 0.0); 2],
            len: 0,
        }
    }
    fn with(mut self, index: usize, coef: f64) -> Self {
        self.terms[self.len] = (index, coef);
        self.len += 1;
        self
    }
    fn terms(&self) -> &[(usize, f64)] {
        &self.terms[..self.len]
    }
}

/// A derivative at a data point: known, or unknown number `index`.
#[derive(Clone, Copy)]
enum Slot<P> {
    Fixed(P),
    Free(usize),
}

impl<P: Point> Slot<P> {
    /// `base + f·slot` as a [`Lin`] (adding to an existing one).
    fn add_to(self, l: Lin<P>, f: f64) -> Lin<P> {
        match self {
            Slot::Fixed(p) => Lin {
                c: l.c + p * P::Scalar::from_f64(f),
                ..l
            },
            Slot::Free(i) => l.with(i, f),
        }
    }
}

impl<P: Point> Spline<P> {
    /// The spline of least bending energy of `family` and `degree` through `data` with
    /// `continuity` and `ends`, on the knots `0, 1, …, k` (module docs of the construction).
    ///
    /// Errors: fewer than two points ([`Error::Length`]), non-finite data or clamped
    /// tangents ([`Error::NonFinite`]), a point equal to its predecessor
    /// ([`Error::Repeated`]), an inadmissible family parameter ([`Error::Parameter`]), a
    /// degree outside `1..=24` or below the continuity's minimum (C¹, G¹: 3; C², G²: 5)
    /// ([`Error::Degree`]).
    ///
    /// ```
    /// use ballcurve::{Family, glam::DVec2, spline::{Continuity, Ends, Spline}};
    /// let data = [(0., 0.), (1., 1.), (2., 0.), (3., 1.)].map(|(x, y)| DVec2::new(x, y));
    /// let s = Spline::interpolate(Family::Alpha(0.5), 6, &data, Continuity::C2, Ends::Natural)?;
    /// assert_eq!(s.len(), 3);
    /// for (j, d) in data.iter().enumerate() {
    ///     assert!((s.eval(j as f64) - *d).length() < 1e-12);
    /// }
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    pub fn interpolate(
        family: Family,
        degree: usize,
        data: &[P],
        continuity: Continuity,
        ends: Ends<P>,
    ) -> Result<Spline<P>, Error> {
        family.validate(degree)?;
        check_data("data", data, 2)?;
        let n = degree;
        let periodic = matches!(ends, Ends::Periodic);
        let mut d = data.to_vec();
        if periodic && d.len() > 2 && d.first() == d.last() {
            d.pop();
        }
        if let Ends::Clamped(a, b) = ends {
            check_finite("ends", &[a, b])?;
        }
        let min = match continuity {
            Continuity::G0 => 1,
            Continuity::G1 | Continuity::C1 => 3,
            Continuity::G2 | Continuity::C2 => 3,
        };
        if n < min {
            return Err(Error::Degree {
                degree: n,
                min,
                max: crate::basis::MAX_DEGREE,
            });
        }
        let k = if periodic { d.len() } else { d.len() - 1 };
        let c2 = matches!(continuity, Continuity::G2 | Continuity::C2);
        let polygons = match continuity {
            Continuity::G0 => straight(&d, k, n),
            _ if c2 && n < 5 => reduced(least_energy(&d, k, 5, continuity, ends)?, n)?,
            _ => least_energy(&d, k, n, continuity, ends)?,
        };
        let segments = polygons
            .iter()
            .map(|v| Curve::from_bezier(family, &v[..=n]))
            .collect::<Result<Vec<_>, _>>()?;
        let knots = (0..=k).map(|i| i as f64).collect();
        Spline::build(segments, knots, continuity, periodic)
    }
}

type Polygon<P> = [P; MAX_POINTS];

/// The degree-5 polygons reduced to degree `n < 5` by best reduction (exact here: the pieces
/// are cubic, module docs).
fn reduced<P: Point>(polygons: Vec<Polygon<P>>, n: usize) -> Result<Vec<Polygon<P>>, Error> {
    polygons
        .into_iter()
        .map(|mut v| {
            for deg in (n + 1..=5).rev() {
                let mut r = [P::ORIGIN; MAX_POINTS];
                reduce_best(
                    Family::Bernstein,
                    &v[..=deg],
                    Family::Bernstein,
                    &mut r[..deg],
                )?;
                v = r;
            }
            Ok(v)
        })
        .collect()
}

/// Straight segments from `d[j]` to `d[j + 1]` (cyclically).
fn straight<P: Point>(d: &[P], k: usize, n: usize) -> Vec<Polygon<P>> {
    (0..k)
        .map(|j| {
            let (a, b) = (d[j], d[(j + 1) % d.len()]);
            let mut v = [P::ORIGIN; MAX_POINTS];
            for (i, x) in v.iter_mut().enumerate().take(n + 1) {
                *x = a.lerp_to(b, P::Scalar::from_f64(i as f64 / n as f64));
            }
            v
        })
        .collect()
}

/// The local (Bessel, uniform knots: Catmull–Rom) tangents of C¹ interpolation.
fn local_tangents<P: Point>(d: &[P], periodic: bool, ends: Ends<P>) -> Vec<P> {
    let m = d.len();
    let half = P::Scalar::from_f64(0.5);
    (0..m)
        .map(|j| {
            if periodic {
                return (d[(j + 1) % m] - d[(j + m - 1) % m]) * half;
            }
            match (j, ends) {
                (0, Ends::Clamped(a, _)) => a,
                (j, Ends::Clamped(_, b)) if j == m - 1 => b,
                _ if m == 2 => d[1] - d[0],
                (0, _) => {
                    (d[1] * P::Scalar::from_f64(4.0) - d[0] * P::Scalar::from_f64(3.0) - d[2])
                        * half
                }
                (j, _) if j == m - 1 => {
                    (d[j] * P::Scalar::from_f64(3.0) - d[j - 1] * P::Scalar::from_f64(4.0)
                        + d[j - 2])
                        * half
                }
                (j, _) => (d[j + 1] - d[j - 1]) * half,
            }
        })
        .collect()
}

/// The C¹ or C² least-energy Bézier polygons (module docs).
fn least_energy<P: Point>(
    d: &[P],
    k: usize,
    n: usize,
    continuity: Continuity,
    ends: Ends<P>,
) -> Result<Vec<Polygon<P>>, Error> {
    let m = d.len();
    let periodic = matches!(ends, Ends::Periodic);
    let c2 = matches!(continuity, Continuity::C2 | Continuity::G2);
    let tangents = if c2 {
        vec![P::ORIGIN; m] // unused: the tangents are unknowns
    } else {
        local_tangents(d, periodic, ends)
    };
    // Unknown numbering: per data point its tangent and second derivative (C²), then the
    // inner points of the segment starting there.
    let mut count = 0;
    let mut next = || {
        count += 1;
        count - 1
    };
    let mut t_slot = Vec::with_capacity(m);
    let mut a_slot = Vec::with_capacity(m);
    let mut inner = Vec::with_capacity(k);
    let (lo, hi) = if c2 { (3, n - 3) } else { (2, n - 2) };
    for (j, &tangent) in tangents.iter().enumerate() {
        if c2 {
            t_slot.push(match (j, ends) {
                (0, Ends::Clamped(a, _)) => Slot::Fixed(a),
                (j, Ends::Clamped(_, b)) if j == m - 1 => Slot::Fixed(b),
                _ => Slot::Free(next()),
            });
            a_slot.push(Slot::Free(next()));
        } else {
            t_slot.push(Slot::Fixed(tangent));
            a_slot.push(Slot::Fixed(P::ORIGIN));
        }
        if j < k {
            inner.push((lo..=hi).map(|_| next()).collect::<Vec<_>>());
        }
    }
    let nf = n as f64;
    let f2 = 1.0 / (nf * (nf - 1.0));
    let segment = |s: usize| -> [Lin<P>; MAX_POINTS] {
        let (j0, j1) = (s, (s + 1) % m);
        let mut v = [Lin::fixed(P::ORIGIN); MAX_POINTS];
        v[0] = Lin::fixed(d[j0]);
        v[n] = Lin::fixed(d[j1]);
        v[1] = t_slot[j0].add_to(Lin::fixed(d[j0]), 1.0 / nf);
        v[n - 1] = t_slot[j1].add_to(Lin::fixed(d[j1]), -1.0 / nf);
        if c2 {
            v[2] = a_slot[j0].add_to(t_slot[j0].add_to(Lin::fixed(d[j0]), 2.0 / nf), f2);
            v[n - 2] = a_slot[j1].add_to(t_slot[j1].add_to(Lin::fixed(d[j1]), -2.0 / nf), f2);
        }
        for (i, &x) in (lo..=hi).zip(&inner[s]) {
            v[i] = Lin::fixed(P::ORIGIN).with(x, 1.0);
        }
        v
    };
    let lins: Vec<_> = (0..k).map(segment).collect();
    let mut polygons = vec![[P::ORIGIN; MAX_POINTS]; k];
    if count > 0 {
        let x = solve_energy(&lins, n, count)?;
        for (poly, lin) in polygons.iter_mut().zip(&lins) {
            for (v, l) in poly.iter_mut().zip(lin.iter()).take(n + 1) {
                let mut p = l.c;
                for &(i, c) in l.terms() {
                    for (kk, xk) in x.iter().enumerate() {
                        let value = p.coord(kk) + P::Scalar::from_f64(c * xk[i]);
                        p.set_coord(kk, value);
                    }
                }
                *v = p;
            }
        }
    } else {
        for (poly, lin) in polygons.iter_mut().zip(&lins) {
            for (v, l) in poly.iter_mut().zip(lin.iter()).take(n + 1) {
                *v = l.c;
            }
        }
    }
    Ok(polygons)
}

/// Minimizes `Σ_segments Σ_ab Q_ab V_a·V_b` over the unknowns (`V = c + J x`, coordinate by
/// coordinate): `H x = −g`, `H = Σ JᵀQJ`, `g = Σ JᵀQc`. Returns `x` per coordinate.
fn solve_energy<P: Point>(
    lins: &[[Lin<P>; MAX_POINTS]],
    n: usize,
    count: usize,
) -> Result<Vec<Vec<f64>>, Error> {
    let mut q = [[0.0f64; MAX_POINTS]; MAX_POINTS];
    energy_matrix(n, 2, &mut q);
    let mut first: Vec<usize> = (0..count).collect();
    for seg in lins {
        let touched = seg[..=n].iter().flat_map(|l| l.terms().iter().map(|t| t.0));
        let lo = touched.clone().min().unwrap_or(0);
        for i in touched {
            first[i] = first[i].min(lo);
        }
    }
    let mut h = Envelope::new(first);
    let mut g = vec![vec![0.0; count]; P::DIM];
    for seg in lins {
        for (a, la) in seg[..=n].iter().enumerate() {
            for (b, lb) in seg[..=n].iter().enumerate() {
                let qab = q[a][b];
                for &(ia, ca) in la.terms() {
                    for &(ib, cb) in lb.terms() {
                        if ia >= ib {
                            h.add(ia, ib, qab * ca * cb);
                        }
                    }
                    for (kk, gk) in g.iter_mut().enumerate() {
                        gk[ia] += qab * ca * lb.c.coord(kk).to_f64();
                    }
                }
            }
        }
    }
    h.factor()?;
    for gk in g.iter_mut() {
        for x in gk.iter_mut() {
            *x = -*x;
        }
        h.solve(gk);
    }
    Ok(g)
}
