//! The Bernstein basis `B_i(t) = C(n,i) t^i (1−t)^(n−i)`, `i = 0..=n`.

use super::Monomial;
use crate::math::binomial;

/// `B_i` of degree `n` as a monomial (`i ≤ n ≤ 24`; otherwise [`Monomial::ZERO`]).
///
/// ```
/// use ballcurve::basis::{bernstein, Monomial};
/// assert_eq!(bernstein::term(6, 2), Monomial { coeff: 15, t_pow: 2, s_pow: 4 });
/// ```
#[inline]
pub const fn term(n: usize, i: usize) -> Monomial {
    if i > n || n > super::MAX_DEGREE {
        return Monomial::ZERO;
    }
    Monomial {
        coeff: binomial(n, i),
        t_pow: i,
        s_pow: n - i,
    }
}
