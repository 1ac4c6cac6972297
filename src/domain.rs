//! Admissible shape parameters, per degree, computed exactly from the closed forms.
//!
//! A parameter is admissible when every basis function is nonnegative on `[0, 1]` (so the
//! curve has the convex-hull property) and the functions are linearly independent (so the
//! conversion matrix is invertible). The paper uses `[0, 1]`, which is sufficient; the
//! admissible intervals are larger.
//!
//! **α family** `(1 − α) W + α S`, `m = ⌊n/2⌋`. Where `S_i > W_i` nonnegativity needs
//! `−α ≤ W_i / (S_i − W_i)`; the ratio `W_i/S_i` is smallest for `i = m − 1` (and `m`),
//! where both are `const · t^i s^(m+1)`, giving `r = 2^(m−1) / C(2m−1, m−1)` and the lower end
//! `−r / (1 − r)`. At that end `b_{m−1} ≡ 0`, so the end is excluded. For `α > 1`, `b_0` turns
//! negative near `t = 1`, so the upper end is `1`. For `n ≤ 3`, `W = S` and `α` has no effect:
//! every finite `α` is admissible.
//!
//! **β family** `(1 − β) S + β B`. Nonnegativity for `β < 0` needs
//! `−β ≤ 1 / (R_i − 1)` with `R_i = C(n,i) / C(m+i,i)` (the largest `B_i/S_i`, at `t = 0`),
//! over the lower half `i ≤ ⌈n/2⌉ − 1`; the lower end is `−C(m+i,i) / (C(n,i) − C(m+i,i))` for
//! the `i` with the largest `R_i`. At that end `c_i` gains an extra zero at `t = 0`, the
//! lower-half functions stop being independent and the matrix is singular, so the end is
//! excluded. Upper end `1`. For `n ≤ 2`, `S = B`: every finite `β` is admissible.
//!
//! Both lower ends are roots of `det M(α)` / `det N(β)`, and no root lies inside the
//! intervals (for `n = 6`: `det M = 4(α+1)²(3α+2)³/10125`, `det N = (β+2)⁴/81`).
//!
//! | n | α | β | | n | α | β |
//! |---|---|---|---|---|---|---|
//! | 1–2 | ℝ | ℝ | | 13 | (−16/215, 1] | (−42/101, 1] |
//! | 3 | ℝ | (−2, 1] | | 14 | (−16/413, 1] | (−30/61, 1] |
//! | 4 | (−2, 1] | (−3, 1] | | 15 | (−16/413, 1] | (−22/69, 1] |
//! | 5 | (−2, 1] | (−3/2, 1] | | 16 | (−128/6307, 1] | (−99/265, 1] |
//! | 6 | (−2/3, 1] | (−2, 1] | | 17 | (−128/6307, 1] | (−99/377, 1] |
//! | 7 | (−2/3, 1] | (−10/11, 1] | | 18 | (−128/12027, 1] | (−143/469, 1] |
//! | 8 | (−8/27, 1] | (−15/13, 1] | | 19 | (−128/12027, 1] | (−1001/4813, 1] |
//! | 9 | (−8/27, 1] | (−5/7, 1] | | 20 | (−256/45933, 1] | (−1001/4167, 1] |
//! | 10 | (−8/55, 1] | (−7/8, 1] | | 21 | (−256/45933, 1] | (−143/826, 1] |
//! | 11 | (−8/55, 1] | (−56/109, 1] | | 22 | (−256/87923, 1] | (−104/523, 1] |
//! | 12 | (−16/215, 1] | (−21/34, 1] | | 23, 24 | (−256/87923, 1], (−1024/675015, 1] | (−1768/12653, 1], (−663/4144, 1] |
//!
//! (`cargo test --test domain` checks every degree up to 24: nonnegative on a dense grid just
//! inside, a negative value just outside, and a nonsingular matrix inside.)

use core::cmp::Ordering;
use core::fmt;

use crate::error::Error;
use crate::math::{binomial, gcd};

/// An exact rational number `num / den`, `den > 0`, in lowest terms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ratio {
    /// Numerator.
    pub num: i64,
    /// Denominator (positive).
    pub den: u64,
}

impl Ratio {
    /// `num / den` reduced to lowest terms (`den > 0`).
    pub const fn new(num: i64, den: u64) -> Ratio {
        let g = gcd(num.unsigned_abs(), den);
        let g = if g == 0 { 1 } else { g };
        Ratio {
            num: num / g as i64,
            den: den / g,
        }
    }
    /// Nearest `f64`.
    #[inline]
    pub fn to_f64(self) -> f64 {
        self.num as f64 / self.den as f64
    }
    /// Writes `num / den` rounded to 6 decimals, like `{:.6}` (`-0.666667` for `-2/3`), but
    /// from the exact rational with integer arithmetic: long division of `|num|` by `den`
    /// gives the integer part and six decimals, the last rounded half to even on the
    /// remainder, with a `-` for a negative `num`. No floating-point formatting (and no
    /// 128-bit division) is linked, which keeps the WebAssembly build small.
    ///
    /// ```
    /// use ballcurve::domain::Ratio;
    /// let mut s = String::new();
    /// Ratio::new(-2, 3).write_decimal6(&mut s).unwrap();
    /// assert_eq!(s, "-0.666667");
    /// ```
    pub fn write_decimal6(self, w: &mut impl fmt::Write) -> fmt::Result {
        let den = self.den.max(1);
        let mag = self.num.unsigned_abs();
        let (mut int, mut rem) = (mag / den, mag % den);
        let mut frac: u32 = 0;
        for _ in 0..6 {
            // 10 · rem = digit · den + rem', by ten additions of rem < den, each reduced
            // below den (the true sum is < 2 den, so the wrapped difference is exact).
            let (mut digit, mut r) = (0, 0u64);
            for _ in 0..10 {
                let (sum, carry) = r.overflowing_add(rem);
                if carry || sum >= den {
                    r = sum.wrapping_sub(den);
                    digit += 1;
                } else {
                    r = sum;
                }
            }
            frac = 10 * frac + digit;
            rem = r;
        }
        // Round half to even: rem / den against 1/2, compared as rem against den − rem.
        let up = den - rem;
        if rem > up || (rem == up && frac % 2 == 1) {
            frac += 1;
            if frac == 1_000_000 {
                frac = 0;
                int += 1;
            }
        }
        let sign = if self.num < 0 { "-" } else { "" };
        write!(w, "{sign}{int}.{frac:06}")
    }

    /// Exact comparison of a finite `x` with this rational.
    pub fn cmp_f64(self, x: f64) -> Ordering {
        cmp_exact(x, self.num, self.den).reverse()
    }
}

impl fmt::Display for Ratio {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 {
            write!(f, "{}", self.num)
        } else {
            write!(f, "{}/{}", self.num, self.den)
        }
    }
}

/// Exact comparison of the finite float `x` with `num / den` (`den > 0`).
fn cmp_exact(x: f64, num: i64, den: u64) -> Ordering {
    let xs = x < 0.0;
    let ns = num < 0;
    if x == 0.0 || num == 0 {
        let a = if x == 0.0 {
            0
        } else if xs {
            -1
        } else {
            1
        };
        let b = num.signum();
        return a.cmp(&b);
    }
    if xs != ns {
        return if xs {
            Ordering::Less
        } else {
            Ordering::Greater
        };
    }
    // Same sign: compare magnitudes |x|·den vs |num|, then flip for negatives.
    let bits = x.abs().to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    let (mant, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp - 1075)
    };
    // |x| = mant · 2^e.
    let lhs = mant as u128 * den as u128; // < 2^117
    let rhs = num.unsigned_abs() as u128;
    let mag = if e >= 0 {
        if e >= 64 || (lhs << e) >> e != lhs {
            Ordering::Greater
        } else {
            (lhs << e).cmp(&rhs)
        }
    } else {
        let k = (-e) as u32;
        // rhs · 2^k ≥ 2^127 > lhs when the shift would overflow.
        if k >= 118 || rhs.leading_zeros() <= k {
            Ordering::Less
        } else {
            lhs.cmp(&(rhs << k))
        }
    };
    if xs {
        mag.reverse()
    } else {
        mag
    }
}

/// One end of an [`Interval`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    /// No bound (`−∞` or `+∞`).
    Unbounded,
    /// The end is included.
    Closed(Ratio),
    /// The end is excluded.
    Open(Ratio),
}

/// An interval of admissible parameters, with exact rational ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interval {
    /// Lower end.
    pub lo: Bound,
    /// Upper end.
    pub hi: Bound,
}

impl Interval {
    /// The whole real line (parameter has no effect).
    pub const ALL: Interval = Interval {
        lo: Bound::Unbounded,
        hi: Bound::Unbounded,
    };

    /// `x` is finite and lies in the interval (exact comparison with the rational ends).
    pub fn contains(&self, x: f64) -> bool {
        if !x.is_finite() {
            return false;
        }
        let lo_ok = match self.lo {
            Bound::Unbounded => true,
            Bound::Closed(r) => r.cmp_f64(x) != Ordering::Greater,
            Bound::Open(r) => r.cmp_f64(x) == Ordering::Less,
        };
        let hi_ok = match self.hi {
            Bound::Unbounded => true,
            Bound::Closed(r) => r.cmp_f64(x) != Ordering::Less,
            Bound::Open(r) => r.cmp_f64(x) == Ordering::Greater,
        };
        lo_ok && hi_ok
    }

    /// Lower end as `f64` (`−∞` if unbounded).
    pub fn lo_f64(&self) -> f64 {
        match self.lo {
            Bound::Unbounded => f64::NEG_INFINITY,
            Bound::Closed(r) | Bound::Open(r) => r.to_f64(),
        }
    }

    /// Upper end as `f64` (`+∞` if unbounded).
    pub fn hi_f64(&self) -> f64 {
        match self.hi {
            Bound::Unbounded => f64::INFINITY,
            Bound::Closed(r) | Bound::Open(r) => r.to_f64(),
        }
    }

    /// Whether the lower end is included.
    pub fn lo_closed(&self) -> bool {
        matches!(self.lo, Bound::Closed(_))
    }

    /// Whether the upper end is included.
    pub fn hi_closed(&self) -> bool {
        matches!(self.hi, Bound::Closed(_))
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let approx = |f: &mut fmt::Formatter<'_>, r: Ratio| {
            if r.den == 1 {
                write!(f, "{r}")
            } else {
                write!(f, "{r} (≈ ")?;
                r.write_decimal6(f)?;
                write!(f, ")")
            }
        };
        match self.lo {
            Bound::Unbounded => write!(f, "(-inf")?,
            Bound::Closed(r) => {
                write!(f, "[")?;
                approx(f, r)?
            }
            Bound::Open(r) => {
                write!(f, "(")?;
                approx(f, r)?
            }
        }
        write!(f, ", ")?;
        match self.hi {
            Bound::Unbounded => write!(f, "inf)"),
            Bound::Closed(r) => {
                approx(f, r)?;
                write!(f, "]")
            }
            Bound::Open(r) => {
                approx(f, r)?;
                write!(f, ")")
            }
        }
    }
}

const ONE: Bound = Bound::Closed(Ratio { num: 1, den: 1 });

/// Admissible `α` for the degree-`n` α family `(1 − α) W + α S` (module docs).
/// `n = 6`: `(−2/3, 1]`.
///
/// ```
/// let i = ballcurve::domain::alpha(6);
/// assert!(i.contains(-0.66) && i.contains(1.0) && !i.contains(-0.6667) && !i.contains(1.01));
/// ```
pub const fn alpha(n: usize) -> Interval {
    if n <= 3 {
        return Interval::ALL;
    }
    let m = n / 2;
    let w = 1u64 << (m - 1);
    let s = binomial(2 * m - 1, m - 1);
    Interval {
        lo: Bound::Open(Ratio::new(-(w as i64), s - w)),
        hi: ONE,
    }
}

/// Admissible `β` for the degree-`n` β family `(1 − β) S + β B` (module docs).
/// `n = 6`: `(−2, 1]`.
///
/// ```
/// let i = ballcurve::domain::beta(6);
/// assert!(i.contains(-1.99) && !i.contains(-2.0) && i.contains(1.0) && !i.contains(f64::NAN));
/// ```
pub const fn beta(n: usize) -> Interval {
    if n <= 2 {
        return Interval::ALL;
    }
    let m = n / 2;
    let half = n.div_ceil(2);
    // The i maximising R_i = C(n,i)/C(m+i,i), kept as the fraction best_num/best_den.
    let mut best_num = 1u64;
    let mut best_den = 1u64;
    let mut i = 0;
    while i < half {
        let b = binomial(n, i);
        let sd = binomial(m + i, i);
        if b as u128 * best_den as u128 > best_num as u128 * sd as u128 {
            best_num = b;
            best_den = sd;
        }
        i += 1;
    }
    // lo = −1/(R − 1) = −den/(num − den)
    Interval {
        lo: Bound::Open(Ratio::new(-(best_den as i64), best_num - best_den)),
        hi: ONE,
    }
}

/// Validates a shape parameter.
pub(crate) fn check(
    name: &'static str,
    value: f64,
    degree: usize,
    interval: Interval,
) -> Result<(), Error> {
    if interval.contains(value) {
        Ok(())
    } else {
        Err(Error::Parameter {
            name,
            value,
            degree,
            interval,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_compare() {
        let r = Ratio::new(-2, 3);
        assert_eq!(r.cmp_f64(-2.0 / 3.0), Ordering::Less); // f64(−2/3) > −2/3
        assert_eq!(r.cmp_f64(-0.7), Ordering::Greater);
        assert_eq!(Ratio::new(1, 1).cmp_f64(1.0), Ordering::Equal);
        assert_eq!(Ratio::new(1, 1).cmp_f64(f64::MAX), Ordering::Less);
        assert_eq!(Ratio::new(1, 1).cmp_f64(5e-324), Ordering::Greater);
        assert_eq!(Ratio::new(-1, 3).cmp_f64(-5e-324), Ordering::Less);
        assert_eq!(Ratio::new(0, 1).cmp_f64(-0.0), Ordering::Equal);
        assert_eq!(Ratio::new(3, 1).cmp_f64(1e300), Ordering::Less);
    }

    #[test]
    fn display() {
        extern crate std;
        use std::string::ToString;
        assert_eq!(alpha(6).to_string(), "(-2/3 (≈ -0.666667), 1]");
        assert_eq!(beta(4).to_string(), "(-3, 1]");
        assert_eq!(alpha(2).to_string(), "(-inf, inf)");
    }

    #[test]
    fn sextic_intervals() {
        assert_eq!(alpha(6).lo, Bound::Open(Ratio::new(-2, 3)));
        assert_eq!(beta(6).lo, Bound::Open(Ratio::new(-2, 1)));
        assert_eq!(alpha(8).lo, Bound::Open(Ratio::new(-8, 27)));
        assert_eq!(beta(7).lo, Bound::Open(Ratio::new(-10, 11)));
        assert_eq!(beta(12).lo, Bound::Open(Ratio::new(-21, 34)));
        assert_eq!(alpha(12).lo, Bound::Open(Ratio::new(-16, 215)));
        assert_eq!(beta(4).lo, Bound::Open(Ratio::new(-3, 1)));
        assert_eq!(beta(5).lo, Bound::Open(Ratio::new(-3, 2)));
    }
}
