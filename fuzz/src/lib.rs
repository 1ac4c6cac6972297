//! Shared input decoding and oracles of the fuzz targets.
//!
//! Every target decodes the fuzzer's bytes with [`Input`] into degrees, families, points and
//! parameters, calls the public API, and checks two things:
//!
//! 1. **No panic**, for any input whatsoever (libFuzzer reports a panic as a crash; the
//!    targets are built with debug assertions, so integer overflow counts).
//! 2. **Finite results for inputs in range.** A call whose inputs are all *in range* and
//!    that returns `Ok` (or a plain value) must give finite numbers. In range means:
//!    - every coordinate finite with `|x| ≤ 1e100` (`f64` points) or `|x| ≤ 1e12` (`f32`);
//!    - the parameter `t` finite with `|t| ≤ 16` (`f64`) or `|t| ≤ 2` (`f32`);
//!    - the shape parameter admissible for the degree (`Family::validate`) and
//!      `|α|, |β| ≤ 10⁶` (`f64`) or `≤ 10³` (`f32`) — this only restricts the degrees where
//!      every finite parameter is admissible (α for `n ≤ 3`, β for `n ≤ 2`), since elsewhere
//!      the admissible intervals lie in `(−3, 1]`;
//!    - the degree in `1..=24`, slices of the documented lengths.
//!
//!    Why these limits: on `|t| ≤ R` every basis function of a blend `w₀K₀ + w₁K₁` is at
//!    most `(|w₀| + |w₁|)·C(24,12)·(2R+1)²⁴ < (2|p| + 1)·10³⁷` for `R = 16`
//!    (`< (2|p| + 1)·10¹⁹` for `R = 2`), and every algorithm's intermediates (de Casteljau
//!    levels, Horner partial sums in `t/s` or `s/t`, the converted Bézier points) are bounded
//!    by the same factor times `‖P‖∞`, so `10¹⁰⁰·10⁶·10³⁷` (`10¹²·10³·10¹⁹` in `f32`) stays far
//!    below the largest float. Outside these limits results may overflow to ±∞ or give NaN
//!    (e.g. `α = −f64::MAX` at `n = 3` is admissible and gives `∞ − ∞`); they must still not
//!    panic.
//!
//! Functions with documented preconditions instead of a `Result` (`Family::eval_unchecked`,
//! `Classic::term(n, i)` with `i ≤ n`, `Monomial::value` with power tables of length
//! `> max power`, …) are called within those preconditions.

use ballcurve::basis::MAX_DEGREE;
use ballcurve::{Family, Point, Scalar};

/// A cursor over the fuzzer's bytes; reads past the end give zeros.
pub struct Input<'a> {
    data: &'a [u8],
}

impl<'a> Input<'a> {
    /// Wraps the fuzzer's bytes.
    pub fn new(data: &'a [u8]) -> Self {
        Input { data }
    }

    /// One byte.
    pub fn byte(&mut self) -> u8 {
        match self.data.split_first() {
            Some((b, rest)) => {
                self.data = rest;
                *b
            }
            None => 0,
        }
    }

    /// Eight bytes as an integer.
    pub fn u64(&mut self) -> u64 {
        (0..8).fold(0u64, |a, _| (a << 8) | self.byte() as u64)
    }

    /// A number in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Any `f64`: special values, raw bit patterns, or moderate numbers.
    pub fn float(&mut self) -> f64 {
        match self.byte() % 16 {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => -0.0,
            4 => f64::MAX,
            5 => -f64::MAX,
            6 => f64::MIN_POSITIVE,
            7 => f64::from_bits(1),
            8 | 9 => f64::from_bits(self.u64()),
            _ => self.moderate(),
        }
    }

    /// `±u · 10ᵏ`, `u ∈ [0, 1)`, `|k| ≤ 120`: mostly in range, sometimes not.
    pub fn moderate(&mut self) -> f64 {
        let sign = if self.byte() & 1 == 0 { 1.0 } else { -1.0 };
        let k = (self.byte() % 241) as i32 - 120;
        sign * self.unit() * 10f64.powi(k)
    }

    /// An evaluation parameter: mostly in `[0, 1]` and near its ends and middle, sometimes
    /// anything.
    pub fn t(&mut self) -> f64 {
        match self.byte() % 8 {
            0 => 0.0,
            1 => 1.0,
            2 => 0.5,
            3 => self.unit() * 2f64.powi(-((self.byte() % 64) as i32)),
            4 => 1.0 - self.unit() * 2f64.powi(-((self.byte() % 64) as i32)),
            5 => (self.unit() - 0.5) * 40.0,
            6 => self.float(),
            _ => self.unit(),
        }
    }

    /// A degree: mostly `0..=26`, sometimes any `usize`.
    pub fn degree(&mut self) -> usize {
        match self.byte() % 16 {
            0 => self.u64() as usize,
            _ => (self.byte() % 27) as usize,
        }
    }

    /// A shape parameter for degree `n`: inside the admissible interval (often at or next to
    /// its ends), or any float.
    pub fn param(&mut self, alpha: bool, n: usize) -> f64 {
        let iv = if n > MAX_DEGREE {
            ballcurve::domain::Interval::ALL
        } else if alpha {
            ballcurve::domain::alpha(n)
        } else {
            ballcurve::domain::beta(n)
        };
        let lo = iv.lo_f64().max(-3.0);
        let hi = iv.hi_f64().min(3.0);
        match self.byte() % 8 {
            0 => lo,
            1 => hi,
            2 => next_up(lo, self.byte() % 4),
            3 => next_up(hi, self.byte() % 4),
            4 => 0.0,
            5 => self.float(),
            _ => lo + (hi - lo) * self.unit(),
        }
    }

    /// A family for degree `n`.
    pub fn family(&mut self, n: usize) -> Family {
        match self.byte() % 5 {
            0 => Family::Bernstein,
            1 => Family::SaidBall,
            2 => Family::WangBall,
            3 => Family::Alpha(self.param(true, n)),
            _ => Family::Beta(self.param(false, n)),
        }
    }

    /// A point of type `P` with coordinates from [`Input::float`] or [`Input::moderate`].
    pub fn point<P: Point>(&mut self) -> P {
        let mut p = P::ORIGIN;
        for k in 0..P::DIM {
            let x = if self.byte() % 8 == 0 {
                self.float()
            } else {
                self.moderate()
            };
            p.set_coord(k, P::Scalar::from_f64(x));
        }
        p
    }

    /// `len` points.
    pub fn points<P: Point>(&mut self, len: usize) -> Vec<P> {
        (0..len).map(|_| self.point()).collect()
    }

    /// Whether any bytes remain.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }
}

/// `x` moved up by `k` ulps (finite `x`; for the ends of intervals).
pub fn next_up(mut x: f64, k: u8) -> f64 {
    for _ in 0..k {
        x = if x == 0.0 {
            f64::from_bits(1)
        } else if x > 0.0 {
            f64::from_bits(x.to_bits() + 1)
        } else {
            f64::from_bits(x.to_bits() - 1)
        };
    }
    x
}

/// The in-range limits `(max |coordinate|, max |t|, max |shape parameter|)` for the scalar
/// type `S`.
pub fn limits<S: Scalar>() -> (f64, f64, f64) {
    if S::from_f64(1e300).is_finite() {
        (1e100, 16.0, 1e6)
    } else {
        (1e12, 2.0, 1e3)
    }
}

/// The family is valid for degree `n` and its parameter within the in-range limit.
pub fn family_in_range<S: Scalar>(family: Family, n: usize) -> bool {
    let (_, _, pmax) = limits::<S>();
    family.validate(n).is_ok() && family.parameter().is_none_or(|p| p.abs() <= pmax)
}

/// Every coordinate of every point is finite and within the in-range limit.
pub fn points_in_range<P: Point>(pts: &[P]) -> bool {
    let (xmax, _, _) = limits::<P::Scalar>();
    pts.iter().all(|p| {
        p.is_finite_point() && {
            let m = p.max_abs().to_f64();
            m <= xmax
        }
    })
}

/// `t` is finite and within the in-range limit for scalar type `S`.
pub fn t_in_range<S: Scalar>(t: S) -> bool {
    let (_, tmax, _) = limits::<S>();
    t.is_finite() && t.to_f64().abs() <= tmax
}

/// Asserts that every point is finite (the oracle for in-range inputs).
#[track_caller]
pub fn assert_finite<P: Point>(what: &str, pts: &[P]) {
    if let Some(i) = pts.iter().position(|p| !p.is_finite_point()) {
        panic!(
            "{what}: non-finite result {:?} at index {i} for in-range input",
            pts[i]
        );
    }
}

/// Asserts that every number is finite.
#[track_caller]
pub fn assert_finite_scalars<S: Scalar>(what: &str, xs: &[S]) {
    if let Some(i) = xs.iter().position(|x| !x.is_finite()) {
        panic!(
            "{what}: non-finite result {:?} at index {i} for in-range input",
            xs[i]
        );
    }
}

/// Formats an error (exercises every `Display` arm) and checks the message is not empty.
pub fn check_error(e: &ballcurve::Error) {
    let s = e.to_string();
    assert!(!s.is_empty(), "empty error message for {e:?}");
}
