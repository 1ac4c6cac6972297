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
/// `k > n`): exact. A table, so that hot loops (Bernstein evaluation, products, Newton, the
/// compensated Horner steps of [`crate::accurate`]) index instead of dividing on their
/// dependency chains. Rows `25..=48` (the root finder's products): [`binomial_row`].
pub(crate) static BINOMIAL_F64: [[f64; 25]; 25] = pascal::<25, 25>(0);

/// Rows `first..first + R` of Pascal's triangle in `f64`, `C` columns (0 beyond a row's end).
const fn pascal<const R: usize, const C: usize>(first: usize) -> [[f64; C]; R] {
    let mut t = [[0.0; C]; R];
    let mut r = 0;
    while r < R {
        let n = first + r;
        let mut k = 0;
        while k <= n && k < C {
            t[r][k] = binomial(n, k) as f64;
            k += 1;
        }
        r += 1;
    }
    t
}

/// `C(n, i)`, `i = 0..=n`, exact in `f64` for `n ≤ 48` (`C(48, 24) < 2⁵³`): a row of
/// [`BINOMIAL_F64`], or for `n > 24` of [`high_rows`].
#[inline(always)]
pub(crate) fn binomial_row(n: usize) -> &'static [f64] {
    match BINOMIAL_F64.get(n) {
        Some(row) => &row[..=n],
        None => &high_rows()[n - 25][..=n],
    }
}

/// Rows `25..=48` of Pascal's triangle (49 columns). With `std`, built on first use: not
/// stored in the binary (7 KiB of the npm package's `.wasm`); without it, a constant table.
#[cfg(feature = "std")]
#[cold]
fn high_rows() -> &'static [[f64; 49]; 24] {
    static ROWS: std::sync::OnceLock<[[f64; 49]; 24]> = std::sync::OnceLock::new();
    ROWS.get_or_init(|| pascal::<24, 49>(25))
}

/// Rows `25..=48` of Pascal's triangle (49 columns). With `std`, built on first use: not
/// stored in the binary (7 KiB of the npm package's `.wasm`); without it, a constant table.
#[cfg(not(feature = "std"))]
#[cold]
fn high_rows() -> &'static [[f64; 49]; 24] {
    static ROWS: [[f64; 49]; 24] = pascal::<24, 49>(25);
    &ROWS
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
            let row = binomial_row(n);
            assert_eq!(row.len(), n + 1);
            for (k, &c) in row.iter().enumerate() {
                assert_eq!(c, binomial(n, k) as f64, "C({n}, {k})");
            }
        }
    }
}
