//! The Said-Ball basis (Said 1989; Hu, Wang & Jin 1996), any degree `n`, `m = ⌊n/2⌋`:
//!
//! - lower half, `0 ≤ i ≤ ⌈n/2⌉ − 1`: `S_i(t) = C(m+i, i) t^i (1−t)^(m+1)`;
//! - even `n`, middle: `S_m(t) = C(n, m) t^m (1−t)^m`;
//! - upper half by symmetry: `S_{n−i}(t) = S_i(1 − t)`.
//!
//! Sextic: `s⁴, 4t s⁴, 10t² s⁴, 20t³ s³, 10t⁴ s², 4t⁴ s, t⁴`.

use super::Monomial;
use crate::math::binomial;

/// `S_i` of degree `n` as a monomial (`i ≤ n ≤ 24`; otherwise [`Monomial::ZERO`]).
///
/// ```
/// use ballcurve::basis::{said_ball, Monomial};
/// assert_eq!(said_ball::term(6, 2), Monomial { coeff: 10, t_pow: 2, s_pow: 4 });
/// assert_eq!(said_ball::term(6, 3), Monomial { coeff: 20, t_pow: 3, s_pow: 3 });
/// assert_eq!(said_ball::term(6, 5), Monomial { coeff: 4, t_pow: 4, s_pow: 1 });
/// ```
#[inline]
pub const fn term(n: usize, i: usize) -> Monomial {
    if i > n || n > super::MAX_DEGREE {
        return Monomial::ZERO;
    }
    let m = n / 2;
    let lower_end = n.div_ceil(2); // indices < lower_end form the lower half
    if i < lower_end {
        Monomial {
            coeff: binomial(m + i, i),
            t_pow: i,
            s_pow: m + 1,
        }
    } else if 2 * i == n {
        Monomial {
            coeff: binomial(n, m),
            t_pow: m,
            s_pow: m,
        }
    } else {
        term(n, n - i).mirror()
    }
}
