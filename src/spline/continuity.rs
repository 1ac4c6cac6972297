//! The continuity measures of a join (definitions in the [`spline`](super) module docs).

use super::ends::{end_derivatives, EndDerivatives};
use super::Continuity;
use crate::fit::energy::dot;
use crate::point::{Point, Scalar};
use crate::Curve;

/// The relative tolerance of [`Spline::new`](super::Spline::new)'s continuity checks: a join
/// passes when every mismatch of the module docs is at most `10⁻¹²`.
pub const JOIN_TOLERANCE: f64 = 1e-12;

fn norm<P: Point>(p: P) -> f64 {
    dot(p, p).sqrt()
}

fn inf_norm<P: Point>(p: P) -> f64 {
    p.max_abs().to_f64()
}

/// `‖x − y‖∞ / scale`, 0 when both are exactly equal.
fn relative<P: Point>(x: P, y: P, scale: f64) -> f64 {
    let d = inf_norm(x - y);
    if d == 0.0 {
        0.0
    } else {
        d / scale
    }
}

/// Derivatives with respect to the global parameter on an interval of length `h`.
fn scaled<P: Point>(d: EndDerivatives<P>, h: f64) -> EndDerivatives<P> {
    let s = |x: f64| P::Scalar::from_f64(x);
    EndDerivatives {
        d1: d.d1 * s(1.0 / h),
        d2: d.d2 * s(1.0 / (h * h)),
        mag1: d.mag1 / h,
        mag2: d.mag2 / (h * h),
    }
}

/// Unit tangent, curvature vector and their error scales of one side of a join.
struct Frame<P> {
    tangent: P,
    tangent_scale: f64,
    curvature: P,
    curvature_scale: f64,
}

fn frame<P: Point>(d: &EndDerivatives<P>) -> Option<Frame<P>> {
    let l = norm(d.d1);
    if !(l.is_finite() && l > 0.0) {
        return None;
    }
    let s = |x: f64| P::Scalar::from_f64(x);
    let tangent = d.d1 * s(1.0 / l);
    let curvature = (d.d2 - tangent * s(dot(d.d2, tangent))) * s(1.0 / (l * l));
    let tangent_scale = d.mag1 / l;
    Some(Frame {
        tangent,
        tangent_scale,
        curvature,
        curvature_scale: d.mag2 / (l * l) + 2.0 * inf_norm(curvature) * tangent_scale,
    })
}

/// The largest relative mismatch of `continuity` where `p` (on an interval of length `hp`)
/// ends and `q` (length `hq`) starts.
pub(crate) fn mismatch<P: Point>(
    p: &Curve<P>,
    hp: f64,
    q: &Curve<P>,
    hq: f64,
    continuity: Continuity,
) -> f64 {
    let (pn, q0) = (p.points()[p.degree()], q.points()[0]);
    let size = p
        .points()
        .iter()
        .chain(q.points())
        .map(|x| inf_norm(*x))
        .fold(0.0, f64::max);
    let mut worst = relative(pn, q0, size);
    if continuity == Continuity::G0 {
        return worst;
    }
    let dp = scaled(end_derivatives(p, true), hp);
    let dq = scaled(end_derivatives(q, false), hq);
    match continuity {
        Continuity::C1 | Continuity::C2 => {
            worst = worst.max(relative(dp.d1, dq.d1, dp.mag1 + dq.mag1));
            if continuity == Continuity::C2 {
                worst = worst.max(relative(dp.d2, dq.d2, dp.mag2 + dq.mag2));
            }
        }
        Continuity::G1 | Continuity::G2 => {
            let (Some(fp), Some(fq)) = (frame(&dp), frame(&dq)) else {
                return f64::INFINITY;
            };
            worst = worst.max(relative(
                fp.tangent,
                fq.tangent,
                fp.tangent_scale + fq.tangent_scale,
            ));
            if continuity == Continuity::G2 {
                worst = worst.max(relative(
                    fp.curvature,
                    fq.curvature,
                    fp.curvature_scale + fq.curvature_scale,
                ));
            }
        }
        Continuity::G0 => {}
    }
    worst
}
