//! Least-squares fitting of one curve to a point sequence (feature `std`).
//!
//! The fit interpolates the first and last data point and chooses the other control points
//! to minimize `Σⱼ |p(tⱼ) − dⱼ|² + λ·∫|p″|²` with the parameters `tⱼ`, where
//! `λ = 10⁻⁴·N·(tol/L)²/(n²(n−1)²)` (`N` data points, `L` the chord): a regularization that
//! decides among curves the data leave undetermined (e.g. a piece with fewer points than
//! unknowns) and is small against `N·tol²` elsewhere:
//!
//! 1. start from chord-length parameters;
//! 2. solve the linear least-squares problem for the Bézier polygon (normal equations,
//!    Cholesky), then convert to the requested family;
//! 3. refine every `tⱼ` by four safeguarded Newton steps on `|p(t) − dⱼ|²`
//!    (`t ← t − (p − d)·p′ / (|p′|² + (p − d)·p″)`, clamped to `[0, 1]`, kept only if the
//!    distance decreases);
//! 4. repeat from 2 until the largest `|p(tⱼ) − dⱼ|` is ≤ `tol`, has not improved by 0.1 % on
//!    the best round for 4 rounds, or 48 rounds have run, and return the best round.
//!
//! From the second round on, the residuals are weighted `|r|² − (1 − μ)(r·T)²` with `T` the
//! unit tangent of the previous curve at the point's parameter: the normal component of the
//! error counts fully and the tangential one (which the next reparametrization removes
//! anyway) with weight `μ` — the tangent-distance minimization of Wang, Pottmann & Liu (ACM
//! TOG 25, 2006), a Gauss–Newton step for the distances, much faster than plain alternation.
//! `μ` is adapted like a Levenberg–Marquardt damping: it starts at 0.1, drops tenfold after
//! a round that improves the largest error (down to 10⁻⁶) and grows tenfold (up to 1, plain
//! alternation) after one that does not, which restarts from the best round's parameters.
//!
//! `|p(tⱼ) − dⱼ|` is the distance from `dⱼ` to *one* point of the curve, hence an upper bound
//! of the distance from `dⱼ` to the curve: `max_error ≤ tol` is a sound certificate that every
//! data point lies within `tol` of the curve.
//!
//! The shape parameter of `family` is used as given: the least-squares optimum over free
//! control points is the same curve for every admissible parameter (the family spans all
//! polynomials of the degree; see [`fit`](super)), and
//! [`best_parameter`](super::best_parameter) of the result returns the same parameter.

use super::energy::{dot, energy_matrix};
use crate::basis::{Family, MAX_POINTS};
use crate::error::Error;
use crate::point::{Point, Scalar};
use crate::solve::Envelope;
use crate::spline::check_data;
use crate::Curve;

/// The regularization weight: `λ = 10⁻⁴ · N · (tol/L)² / (n²(n−1)²)`, `L` the chord.
const REGULARIZATION: f64 = 1e-4;

/// Range of the weight μ of the tangential component of the residuals (adapted per round).
const TANGENTIAL: (f64, f64) = (1e-6, 1.0);

/// Rounds of least squares and Newton reparametrization.
const ROUNDS: usize = 48;

/// The rounds stop early when the largest error has not improved by this fraction on the
/// best one for [`PATIENCE`] rounds in a row.
const STALL: f64 = 1e-3;

/// See [`STALL`].
const PATIENCE: usize = 4;

/// Newton steps per round.
const STEPS: usize = 4;

/// The result of [`fit_curve`].
#[derive(Clone, Debug, PartialEq)]
pub struct CurveFit<P> {
    /// The fitted curve.
    pub curve: Curve<P>,
    /// `maxⱼ |curve(tⱼ) − dⱼ|`: an upper bound of every data point's distance to the curve.
    pub max_error: f64,
    /// The parameters `tⱼ` of the data points on the curve.
    pub parameters: Vec<f64>,
}

/// Fits one curve of `family` and `degree` to `data` (first and last point interpolated)
/// by least squares with Newton reparametrization (module docs); stops as soon as every
/// point is within `tol`. Whether it got there is `max_error ≤ tol`.
///
/// Errors: fewer than two points ([`Error::Length`]), non-finite data ([`Error::NonFinite`]),
/// repeated consecutive points ([`Error::Repeated`]), `tol` not finite and positive
/// ([`Error::Range`]), an inadmissible degree or parameter.
///
/// ```
/// use ballcurve::{fit, Family, glam::DVec2};
/// let data: Vec<DVec2> = (0..=20).map(|i| i as f64 / 20.0)
///     .map(|x| DVec2::new(x, (3.0 * x).sin())).collect();
/// let f = fit::fit_curve(&data, Family::Alpha(0.5), 6, 1e-4)?;
/// assert!(f.max_error <= 1e-4);
/// # Ok::<(), ballcurve::Error>(())
/// ```
pub fn fit_curve<P: Point>(
    data: &[P],
    family: Family,
    degree: usize,
    tol: f64,
) -> Result<CurveFit<P>, Error> {
    check_inputs(data, family, degree, tol)?;
    let f = fit_bezier(data, degree, None, tol)?;
    Ok(CurveFit {
        curve: Curve::from_bezier(family, &f.bezier[..=degree])?,
        max_error: f.max_error,
        parameters: f.parameters,
    })
}

/// The checks shared by the fitting entry points.
pub(crate) fn check_inputs<P: Point>(
    data: &[P],
    family: Family,
    degree: usize,
    tol: f64,
) -> Result<(), Error> {
    family.validate(degree)?;
    check_data("data", data, 2)?;
    if !(tol > 0.0 && tol.is_finite()) {
        return Err(Error::Range {
            name: "tol",
            value: tol,
            allowed: "a finite number > 0",
        });
    }
    Ok(())
}

/// The data with their current parameters and the unit tangents of the current curve there
/// (empty in the first round).
#[derive(Clone, Copy)]
struct Samples<'a, P> {
    data: &'a [P],
    t: &'a [f64],
    tangents: &'a [P],
    mu: f64,
}

/// A fitted Bézier polygon.
pub(crate) struct BezierFit<P> {
    pub bezier: [P; MAX_POINTS],
    pub max_error: f64,
    pub parameters: Vec<f64>,
}

fn norm<P: Point>(p: P) -> f64 {
    dot(p, p).sqrt()
}

/// Chord-length parameters of `data` in `[0, 1]`.
fn chord_parameters<P: Point>(data: &[P]) -> Vec<f64> {
    let mut t = Vec::with_capacity(data.len());
    let mut acc = 0.0;
    t.push(0.0);
    for w in data.windows(2) {
        acc += norm(w[1] - w[0]);
        t.push(acc);
    }
    let total = acc;
    for x in t.iter_mut() {
        *x /= total;
    }
    if let Some(last) = t.last_mut() {
        *last = 1.0;
    }
    t
}

/// Fits a degree-`n` Bézier polygon to `data` (ends interpolated). With `dirs = Some((u₀, u₁))`
/// the end tangents are constrained to the directions `u₀` at the start and `u₁` at the end
/// (`V₁ = V₀ + τ₀u₀`, `Vₙ₋₁ = Vₙ − τ₁u₁`, `τ > 0`; `n ≥ 3`): the G¹ joins of
/// [`fit_spline`](super::fit_spline).
pub(crate) fn fit_bezier<P: Point>(
    data: &[P],
    n: usize,
    dirs: Option<(P, P)>,
    tol: f64,
) -> Result<BezierFit<P>, Error> {
    let mut t = chord_parameters(data);
    let mut tangents: Vec<P> = Vec::new();
    let mut best: Option<BezierFit<P>> = None;
    let mut idle = 0;
    let mut mu = 0.1;
    for _ in 0..ROUNDS {
        let samples = Samples {
            data,
            t: &t,
            tangents: &tangents,
            mu,
        };
        let bezier = least_squares(samples, n, dirs, tol)?;
        let c = Curve::new_unchecked(Family::Bernstein, &bezier[..=n]);
        let hodo = c.hodograph();
        let mut max_error: f64 = 0.0;
        for (tj, d) in t.iter_mut().zip(data) {
            for _ in 0..STEPS {
                *tj = newton_step(&c, &hodo, *tj, *d);
            }
            let e = norm(c.eval(P::Scalar::from_f64(*tj)) - *d);
            if e.is_nan() || e > max_error {
                max_error = e; // NaN stays (e > NaN is false), and is refused below
            }
        }
        tangents = unit_tangents(&hodo, &t);
        if !max_error.is_finite() {
            return Err(Error::Range {
                name: "data",
                value: max_error,
                allowed: "points whose fit stays finite (moderate coordinates)",
            });
        }
        let improved = best
            .as_ref()
            .is_none_or(|b| max_error < b.max_error * (1.0 - STALL));
        idle = if improved { 0 } else { idle + 1 };
        if best.as_ref().is_none_or(|b| max_error < b.max_error) {
            best = Some(BezierFit {
                bezier,
                max_error,
                parameters: t.clone(),
            });
            mu = (mu * 0.1).max(TANGENTIAL.0);
        } else if let Some(b) = &best {
            // A worse round: back to the best parameters, with more tangential damping.
            t.clone_from(&b.parameters);
            let c = Curve::new_unchecked(Family::Bernstein, &b.bezier[..=n]);
            tangents = unit_tangents(&c.hodograph(), &t);
            mu = (mu * 10.0).min(TANGENTIAL.1);
        }
        if max_error <= tol || idle >= PATIENCE {
            break;
        }
    }
    best.ok_or(Error::Length {
        name: "data",
        expected: 2,
        actual: data.len(),
    })
}

/// The unit tangents of the curve with hodograph `hodo` at the parameters `t` (0 where the
/// derivative vanishes).
fn unit_tangents<P: Point>(hodo: &Curve<P>, t: &[f64]) -> Vec<P> {
    t.iter()
        .map(|&tj| {
            let d = hodo.eval(P::Scalar::from_f64(tj));
            let l = norm(d);
            if l > 0.0 {
                d * P::Scalar::from_f64(1.0 / l)
            } else {
                P::ORIGIN
            }
        })
        .collect()
}

/// One safeguarded Newton step for the parameter of the point of `c` nearest to `d`.
fn newton_step<P: Point>(c: &Curve<P>, hodo: &Curve<P>, t: f64, d: P) -> f64 {
    let s = P::Scalar::from_f64;
    let r = c.eval(s(t)) - d;
    let d1 = hodo.eval(s(t));
    let d2 = hodo.deriv(s(t));
    let den = dot(d1, d1) + dot(r, d2);
    if den.is_nan() || den <= 0.0 {
        return t;
    }
    let u = crate::float::clamp(t - dot(r, d1) / den, 0.0, 1.0);
    if norm(c.eval(s(u)) - d) < norm(r) {
        u
    } else {
        t
    }
}

/// The regularized linear least-squares polygon for fixed parameters (module docs).
fn least_squares<P: Point>(
    samples: Samples<'_, P>,
    n: usize,
    dirs: Option<(P, P)>,
    tol: f64,
) -> Result<[P; MAX_POINTS], Error> {
    let data = samples.data;
    let (first, last) = (data[0], data[data.len() - 1]);
    let chord = norm(last - first).max(f64::MIN_POSITIVE);
    let mut tau = [f64::NAN; 2];
    loop {
        let v = solve_polygon(samples, n, dirs, tau, (first, last), (chord, tol))?;
        let Some((u0, u1)) = dirs else {
            return Ok(v);
        };
        // τ must be positive (a G¹ join keeps the tangent's direction): if the free
        // solution reverses a tangent, fix both lengths to chord/n and solve again.
        let t0 = dot(v[1] - first, u0) / dot(u0, u0);
        let t1 = dot(last - v[n - 1], u1) / dot(u1, u1);
        let ok = |x: f64| x > 1e-9 * chord / norm(u0).max(norm(u1));
        if (ok(t0) && ok(t1)) || !tau[0].is_nan() {
            return Ok(v);
        }
        tau = [chord / n as f64 / norm(u0), chord / n as f64 / norm(u1)];
    }
}

/// Solves the normal equations for the free coordinates of the polygon.
fn solve_polygon<P: Point>(
    samples: Samples<'_, P>,
    n: usize,
    dirs: Option<(P, P)>,
    tau: [f64; 2],
    (first, last): (P, P),
    (chord, tol): (f64, f64),
) -> Result<[P; MAX_POINTS], Error> {
    let s = P::Scalar::from_f64;
    let unit = |k: usize| {
        let mut e = P::ORIGIN;
        e.set_coord(k, P::Scalar::ONE);
        e
    };
    // V_i = c_i + Σ_u J[i][u]·x_u with point-valued J.
    let mut c = [P::ORIGIN; MAX_POINTS];
    let mut jac: Vec<Vec<(usize, P)>> = vec![Vec::new(); n + 1];
    let mut count = 0;
    c[0] = first;
    c[n] = last;
    let free_lo = match dirs {
        Some((u0, u1)) if n >= 3 => {
            c[1] = first;
            c[n - 1] = last;
            if tau[0].is_nan() {
                jac[1].push((count, u0));
                jac[n - 1].push((count + 1, u1 * s(-1.0)));
                count += 2;
            } else {
                c[1] = first + u0 * s(tau[0]);
                c[n - 1] = last - u1 * s(tau[1]);
            }
            2
        }
        _ => 1,
    };
    let free_hi = if free_lo == 2 { n - 2 } else { n - 1 };
    for (i, j) in jac.iter_mut().enumerate().take(free_hi + 1).skip(free_lo) {
        for k in 0..P::DIM {
            j.push((count, unit(k)));
            count += 1;
        }
        c[i] = P::ORIGIN;
    }
    if count == 0 {
        return Ok(c);
    }
    let Samples {
        data,
        t,
        tangents,
        mu,
    } = samples;
    let mut a = Envelope::new(vec![0; count]);
    let mut rhs = vec![0.0; count];
    let mut b = [0.0; MAX_POINTS];
    let mut row: Vec<P> = vec![P::ORIGIN; count];
    for (j, (tj, d)) in t.iter().zip(data).enumerate() {
        // Squared distance weighted `|r|² − (1 − μ)(r·T)²`: the normal component in full,
        // the tangential one with weight μ (module docs).
        let tan = tangents.get(j).copied().unwrap_or(P::ORIGIN);
        let wdot = |x: P, y: P| dot(x, y) - (1.0 - mu) * dot(x, tan) * dot(y, tan);
        Family::Bernstein.eval_unchecked(n, *tj, &mut b);
        row.iter_mut().for_each(|r| *r = P::ORIGIN);
        let mut fixed = P::ORIGIN;
        for i in 0..=n {
            fixed = fixed + c[i] * s(b[i]);
            for &(u, e) in &jac[i] {
                row[u] = row[u] + e * s(b[i]);
            }
        }
        let r = *d - fixed;
        for u in 0..count {
            rhs[u] += wdot(row[u], r);
            for v in 0..=u {
                a.add(u, v, wdot(row[u], row[v]));
            }
        }
    }
    let nf = n as f64;
    let lambda = REGULARIZATION * data.len() as f64 * (tol / chord).powi(2)
        / (nf * nf * (nf - 1.0) * (nf - 1.0)).max(1.0);
    let mut q = [[0.0f64; MAX_POINTS]; MAX_POINTS];
    energy_matrix(n, 2, &mut q);
    for i in 0..=n {
        for k in 0..=n {
            let w = lambda * q[i][k];
            for &(u, e) in &jac[i] {
                rhs[u] -= w * dot(e, c[k]);
                for &(v, f) in &jac[k] {
                    if u >= v {
                        a.add(u, v, w * dot(e, f));
                    }
                }
            }
        }
    }
    a.factor()?;
    a.solve(&mut rhs);
    let mut v = c;
    for i in 0..=n {
        for &(u, e) in &jac[i] {
            v[i] = v[i] + e * s(rhs[u]);
        }
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn exact_parameters_reproduce_the_curve() {
        let v = [
            DVec2::new(0., 0.),
            DVec2::new(0.3, 1.),
            DVec2::new(0.7, 1.2),
            DVec2::new(1., 0.),
        ];
        let c = Curve::bezier(&v).unwrap();
        let t: Vec<f64> = (0..=20).map(|i| i as f64 / 20.0).collect();
        let data: Vec<DVec2> = t.iter().map(|&t| c.eval(t)).collect();
        let samples = Samples {
            data: &data,
            t: &t,
            tangents: &[],
            mu: 1.0,
        };
        let w = least_squares(samples, 3, None, 1e-9).unwrap();
        for i in 0..4 {
            assert!((w[i] - v[i]).length() < 1e-12, "{i}: {:?} {:?}", w[i], v[i]);
        }
    }
}
