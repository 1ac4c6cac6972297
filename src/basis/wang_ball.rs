//! The Wang-Ball basis (Wang 1987), any degree `n`, `m = ⌊n/2⌋`:
//!
//! - lower half, `0 ≤ i ≤ m − 1`: `W_i(t) = (2t)^i (1−t)^(i+2)`;
//! - middle: `W_m(t) = (2t)^m (1−t)^⌈n/2⌉` and `W_⌈n/2⌉(t) = (2(1−t))^m t^⌈n/2⌉`
//!   (one function when `n` is even);
//! - upper half by symmetry: `W_{n−i}(t) = W_i(1 − t)`.
//!
//! Sextic: `s², 2t s³, 4t² s⁴, 8t³ s³, 4t⁴ s², 2t³ s, t²`.

use super::Monomial;

/// `W_i` of degree `n` as a monomial (`i ≤ n ≤ 24`; otherwise [`Monomial::ZERO`]).
///
/// ```
/// use ballcurve::basis::{wang_ball, Monomial};
/// assert_eq!(wang_ball::term(6, 0), Monomial { coeff: 1, t_pow: 0, s_pow: 2 });
/// assert_eq!(wang_ball::term(6, 3), Monomial { coeff: 8, t_pow: 3, s_pow: 3 });
/// assert_eq!(wang_ball::term(5, 3), Monomial { coeff: 4, t_pow: 3, s_pow: 2 });
/// ```
#[inline]
pub const fn term(n: usize, i: usize) -> Monomial {
    if i > n || n > super::MAX_DEGREE {
        return Monomial::ZERO;
    }
    let m = n / 2;
    let half_up = n.div_ceil(2);
    if i < m {
        Monomial {
            coeff: 1 << i,
            t_pow: i,
            s_pow: i + 2,
        }
    } else if i == m {
        Monomial {
            coeff: 1 << m,
            t_pow: m,
            s_pow: half_up,
        }
    } else {
        term(n, n - i).mirror()
    }
}
