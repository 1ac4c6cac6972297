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

/// Rows `0..=48` of Pascal's triangle in `f64` (`BINOMIAL_F64[n][k] = C(n, k)`, 0 for
/// `k > n`): exact, since `C(48, 24) < 2⁵³`. A table, so that hot loops (Bernstein evaluation,
/// products, Newton, the compensated Horner steps of [`crate::accurate`]) index instead of
/// dividing on their dependency chains.
pub(crate) static BINOMIAL_F64: [[f64; 49]; 49] = binomial_table();

const fn binomial_table() -> [[f64; 49]; 49] {
    let mut t = [[0.0; 49]; 49];
    let mut n = 0;
    while n < 49 {
        let mut k = 0;
        while k <= n {
            t[n][k] = binomial(n, k) as f64;
            k += 1;
        }
        n += 1;
    }
    t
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
    }
}
