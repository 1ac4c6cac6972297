//! The classic bases (SPEC §1) as closed forms `coeff · tᵃ · sᵇ` (`s = 1 − t`), written
//! **independently of the crate** (the crate's own tables are what is under test), and the
//! exact decoding of `f64` values. The one definition both references evaluate.

use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// `C(n, k)` as a big integer (product formula), 0 for `k > n`.
pub fn binom(n: usize, k: usize) -> BigInt {
    if k > n {
        return BigInt::zero();
    }
    let mut r = BigInt::one();
    for i in 0..k {
        r = r * BigInt::from(n - i) / BigInt::from(i + 1);
    }
    r
}

/// The exact value of a finite `f64` as `(m, e)` with `x = m · 2^e` (`m` signed), decoded
/// from the IEEE-754 bits. Panics on NaN/∞ (test helper).
pub fn f64_parts(x: f64) -> (BigInt, i64) {
    assert!(x.is_finite(), "reference inputs are finite, got {x}");
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i64;
    let frac = bits & ((1u64 << 52) - 1);
    let (mant, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1u64 << 52), exp - 1075)
    };
    let m = BigInt::from(mant);
    (if bits >> 63 == 1 { -m } else { m }, e)
}

/// A classic basis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Classic {
    /// `B_i = C(n,i) tⁱ s^(n−i)`.
    Bernstein,
    /// Said-Ball, SPEC §1.
    Said,
    /// Wang-Ball, SPEC §1.
    Wang,
}

/// One classic basis function as written in SPEC §1: `coeff · tᵃ · sᵇ`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Term {
    /// Integer coefficient.
    pub coeff: BigInt,
    /// Power of `t`.
    pub a: usize,
    /// Power of `s = 1 − t`.
    pub b: usize,
}

impl Term {
    fn new(coeff: BigInt, a: usize, b: usize) -> Term {
        Term { coeff, a, b }
    }
    /// The mirror image `f(1 − t)`.
    pub fn mirror(&self) -> Term {
        Term::new(self.coeff.clone(), self.b, self.a)
    }
    fn coeff_f64(&self) -> f64 {
        self.coeff.abs().to_f64().unwrap_or(f64::INFINITY)
    }
    /// `c · t^a · (1−t)^b` in `f64` (for numerical searches, not for reference values).
    pub fn value_f64(&self, t: f64) -> f64 {
        let c = self.coeff.to_f64().unwrap_or(f64::NAN);
        c * t.powi(self.a as i32) * (1.0 - t).powi(self.b as i32)
    }
    /// `|c| · |t|^a · |1−t|^b`: the magnitude scale of the value (for error bounds; `f64`
    /// is accurate enough for a tolerance).
    pub fn value_scale(&self, t: f64) -> f64 {
        self.coeff_f64() * t.abs().powi(self.a as i32) * (1.0 - t).abs().powi(self.b as i32)
    }
    /// `|c| (a |t|^(a−1) |s|^b + b |t|^a |s|^(b−1))`: the magnitude scale of the derivative.
    pub fn deriv_scale(&self, t: f64) -> f64 {
        let (ta, sa) = (t.abs(), (1.0 - t).abs());
        let (a, b) = (self.a as i32, self.b as i32);
        let mut r = 0.0;
        if a > 0 {
            r += a as f64 * ta.powi(a - 1) * sa.powi(b);
        }
        if b > 0 {
            r += b as f64 * ta.powi(a) * sa.powi(b - 1);
        }
        self.coeff_f64() * r
    }
}

/// Basis function `i ≤ n` of degree `n` of a classic basis (SPEC §1; `m = ⌊n/2⌋`); the upper
/// half by symmetry, `f_{n−i}(t) = f_i(1 − t)`.
pub fn term(basis: Classic, n: usize, i: usize) -> Term {
    let m = n / 2;
    let up = n.div_ceil(2);
    match basis {
        Classic::Bernstein => Term::new(binom(n, i), i, n - i),
        // lower half i ≤ ⌈n/2⌉ − 1: C(m+i, i) tⁱ s^(m+1); even-n middle C(n,m) t^m s^m.
        Classic::Said => {
            if i < up {
                Term::new(binom(m + i, i), i, m + 1)
            } else if 2 * i == n {
                Term::new(binom(n, m), m, m)
            } else {
                term(basis, n, n - i).mirror()
            }
        }
        // i ≤ m − 1: (2t)ⁱ s^(i+2); middle W_m = (2t)^m s^⌈n/2⌉ (and its mirror
        // W_⌈n/2⌉ = (2s)^m t^⌈n/2⌉ for odd n).
        Classic::Wang => {
            if i < m {
                Term::new(BigInt::one() << i, i, i + 2)
            } else if i == m {
                Term::new(BigInt::one() << m, m, up)
            } else {
                term(basis, n, n - i).mirror()
            }
        }
    }
}

/// The `n + 1` functions of a classic basis of degree `n`.
pub fn terms(basis: Classic, n: usize) -> Vec<Term> {
    (0..=n).map(|i| term(basis, n, i)).collect()
}
