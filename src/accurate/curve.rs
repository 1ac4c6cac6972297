//! The accurate evaluation methods of the curve types (`f64` coordinates).

use super::{finish, horner, Accurate};
use crate::curve::{AlphaCurve, BetaCurve, Curve};
use crate::point::Point;

macro_rules! accurate_methods {
    ($ty:ident, $example:literal) => {
        impl<P: Point<Scalar = f64>> $ty<P> {
            /// The point at `t`, as if computed in twice the working precision and rounded:
            /// relative error `≤ u + c·u²·cond` (compensated Volk–Schumaker on the
            /// double-double Bézier polygon cached at construction, [`crate::accurate`]),
            /// faithfully rounded where `cond` is below about `1/(c·u)` (`c ≈ 6 (n + 2)²`).
            #[doc = $example]
            #[inline]
            pub fn eval_accurate(&self, t: f64) -> P {
                let (hi, lo, err) = self.bezier_dd();
                finish::<P, false>(horner::eval(hi, lo, err, t)).value
            }

            /// [`Self::eval_accurate`] with a certified per-coordinate bound on its absolute
            /// error (running error analysis, [`crate::accurate`]): `(x, bound)`.
            #[inline]
            pub fn eval_with_error_bound(&self, t: f64) -> (P, P) {
                let r = self.eval_accurate_certified(t);
                (r.value, r.bound)
            }

            /// [`Self::eval_accurate`] with its certified bound and the run-time test of
            /// faithful rounding ([`Accurate::faithful`]).
            #[inline]
            pub fn eval_accurate_certified(&self, t: f64) -> Accurate<P> {
                let (hi, lo, err) = self.bezier_dd();
                finish::<P, true>(horner::eval(hi, lo, err, t))
            }

            /// The first derivative at `t`, compensated like [`Self::eval_accurate`].
            #[inline]
            pub fn deriv_accurate(&self, t: f64) -> P {
                let (hi, lo, err) = self.bezier_dd();
                finish::<P, false>(horner::deriv(hi, lo, err, t)).value
            }

            /// [`Self::deriv_accurate`] with a certified per-coordinate error bound and the
            /// faithful-rounding test.
            #[inline]
            pub fn deriv_accurate_certified(&self, t: f64) -> Accurate<P> {
                let (hi, lo, err) = self.bezier_dd();
                finish::<P, true>(horner::deriv(hi, lo, err, t))
            }
        }
    };
}

accurate_methods!(
    Curve,
    "\n```\nuse ballcurve::{Curve, Family, glam::DVec2};\n// y = (2t − 1)³ · 1 as a cubic Said-Ball curve\nlet p = [(0., -1.), (1., 2.), (2., -2.), (3., 1.)].map(|(x, y)| DVec2::new(x, y));\nlet c = Curve::new(Family::SaidBall, &p)?;\nlet t = 0.5 + 1.0 / 1024.0;\nlet (x, bound) = c.eval_with_error_bound(t);\nlet exact_y = (2.0 * t - 1.0).powi(3);\nassert!((x.y - exact_y).abs() <= bound.y);\nassert_eq!(c.eval_accurate(t), x);\nassert!(c.eval_accurate_certified(t).faithful);\n# Ok::<(), ballcurve::Error>(())\n```"
);
accurate_methods!(
    AlphaCurve,
    "\n```\nuse ballcurve::AlphaCurve;\nlet c = AlphaCurve::new([1.0_f64, -2.0, 3.0, -4.0, 3.0, -2.0, 1.0], 0.5)?;\nlet r = c.eval_accurate_certified(0.3);\nassert!(r.faithful && r.bound <= f64::EPSILON * r.value.abs());\nassert_eq!(c.eval_accurate(0.3), r.value);\n# Ok::<(), ballcurve::Error>(())\n```"
);
accurate_methods!(
    BetaCurve,
    "\n```\nuse ballcurve::BetaCurve;\nlet c = BetaCurve::new([1.0_f64, -2.0, 3.0, -4.0, 3.0, -2.0, 1.0], -0.5)?;\nlet (x, bound) = c.eval_with_error_bound(0.7);\nassert!((x - c.eval(0.7)).abs() <= 1e-13 + bound);\n# Ok::<(), ballcurve::Error>(())\n```"
);
