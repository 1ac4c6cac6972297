//! Small exact integer helpers shared by the closed forms.

/// Binomial coefficient `C(n, k)` (0 when `k > n`), exact for the degrees supported.
#[inline]
pub const fn binomial(n: usize, k: usize) -> u64 {
    if k > n {
        return 0;
    }
    let k = if k > n - k { n - k } else { k };
    let mut r: u64 = 1;
    let mut i = 0;
    while i < k {
        // r * (n - i) / (i + 1) stays an integer at every step.
        r = r * (n - i) as u64 / (i + 1) as u64;
        i += 1;
    }
    r
}

/// Rows `0..=24` of Pascal's triangle in `f64` (`BINOMIAL_F64[n][k] = C(n, k)`, 0 for
/// `k > n`): exact. A table, so that hot loops (Bernstein evaluation, the compensated Horner
/// steps of [`crate::accurate`]) index instead of dividing on their dependency chains. Only
/// the curves' degrees (`≤ 24`): the rows of the root finder's products (degree up to 48)
/// are built per polynomial by [`binomial_row`] (a table up to row 48 was 7 KiB more of the
/// `.wasm`).
pub(crate) static BINOMIAL_F64: [[f64; 25]; 25] = binomial_table();

const fn binomial_table() -> [[f64; 25]; 25] {
    let mut t = [[0.0; 25]; 25];
    let mut n = 0;
    while n < 25 {
        let mut k = 0;
        while k <= n {
            t[n][k] = binomial(n, k) as f64;
            k += 1;
        }
        n += 1;
    }
    t
}

/// `C(n, i)` for `i = 0..=n` in the first `n + 1` entries (0 after them), exact for
/// `n ≤ 48` (`C(48, 24) < 2⁵³`, and so is every product `C(n, i)·(n − i)` of the
/// recurrence): row `n` of [`BINOMIAL_F64`], or for `n > 24` the recurrence
/// `C(n, i + 1) = C(n, i)·(n − i)/(i + 1)` over the first half and the mirror image.
pub(crate) fn binomial_row<const N: usize>(n: usize) -> [f64; N] {
    let mut r = [0.0; N];
    if let Some(row) = BINOMIAL_F64.get(n) {
        for (x, &c) in r.iter_mut().zip(row.iter()).take(n + 1) {
            *x = c;
        }
    } else if n < N {
        let mut c = 1.0;
        for i in 0..=n / 2 {
            r[i] = c;
            r[n - i] = c;
            c = c * (n - i) as f64 / (i + 1) as f64;
        }
    }
    r
}

/// Greatest common divisor.
pub const fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        let r = a % b;
        a = b;
        b = r;
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn binomials() {
        assert_eq!(binomial(6, 3), 20);
        assert_eq!(binomial(24, 12), 2_704_156);
        assert_eq!(binomial(5, 7), 0);
        assert_eq!(binomial(0, 0), 1);
        assert_eq!(gcd(12, 18), 6);
        for (n, row) in BINOMIAL_F64.iter().enumerate() {
            for (k, &c) in row.iter().enumerate() {
                assert_eq!(c, binomial(n, k) as f64, "C({n}, {k})");
            }
        }
        for n in 0..=48 {
            let row = binomial_row::<49>(n);
            for (k, &c) in row.iter().enumerate() {
                assert_eq!(c, binomial(n, k) as f64, "C({n}, {k})");
            }
        }
    }
}
