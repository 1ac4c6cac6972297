//! The one linear solver of interpolation and fitting: Cholesky factorization of a symmetric
//! positive definite matrix stored by its *envelope* (row `i` from its first nonzero column
//! `first[i]` to the diagonal).
//!
//! Cholesky fill-in stays inside the envelope, so a banded matrix (the C² interpolation
//! system, bandwidth `O(n)`) factors in `O(N·w²)`, and a periodic one, whose last rows reach
//! back to column 0, in `O(N·w²)` plus `O(w·N)` per wrapped row; a small dense system (one
//! least-squares fit) is the envelope with `first[i] = 0`. The matrix is scaled
//! symmetrically to a unit diagonal before factoring (Jacobi scaling), which makes the result
//! independent of the units of the unknowns (positions, tangents, second derivatives).

use crate::error::Error;

/// A symmetric matrix by its lower envelope.
pub(crate) struct Envelope {
    first: Vec<usize>,
    rows: Vec<Vec<f64>>,
    scale: Vec<f64>,
}

/// The factorization failed: the matrix is not (numerically) positive definite, which for
/// the systems of fitting and interpolation happens only when their data overflow.
fn not_positive_definite() -> Error {
    Error::Range {
        name: "data",
        value: f64::NAN,
        allowed: "points whose linear system is numerically positive definite (finite, \
                  moderate coordinates)",
    }
}

impl Envelope {
    /// A zero matrix whose row `i` may hold entries in columns `first[i]..=i`.
    pub(crate) fn new(first: Vec<usize>) -> Self {
        let rows = first
            .iter()
            .enumerate()
            .map(|(i, &f)| vec![0.0; i + 1 - f.min(i)])
            .collect();
        let n = first.len();
        Envelope {
            first,
            rows,
            scale: vec![1.0; n],
        }
    }

    /// The dimension.
    pub(crate) fn len(&self) -> usize {
        self.first.len()
    }

    /// Adds `v` to entries `(i, j)` and `(j, i)` (once on the diagonal). The entry must lie
    /// inside the envelope (checked by the caller's layout; outside entries are a bug and are
    /// dropped in release builds).
    pub(crate) fn add(&mut self, i: usize, j: usize, v: f64) {
        let (r, c) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(c >= self.first[r], "entry ({r}, {c}) outside the envelope");
        if let Some(x) = c
            .checked_sub(self.first[r])
            .and_then(|k| self.rows[r].get_mut(k))
        {
            *x += v;
        }
    }

    fn get(&self, r: usize, c: usize) -> f64 {
        c.checked_sub(self.first[r])
            .and_then(|k| self.rows[r].get(k))
            .copied()
            .unwrap_or(0.0)
    }

    /// Replaces the matrix by its scaled Cholesky factor.
    pub(crate) fn factor(&mut self) -> Result<(), Error> {
        let n = self.len();
        for i in 0..n {
            let d = self.get(i, i);
            if !(d.is_finite() && d > 0.0) {
                return Err(not_positive_definite());
            }
            self.scale[i] = 1.0 / d.sqrt();
        }
        for i in 0..n {
            let fi = self.first[i];
            for (k, x) in self.rows[i].iter_mut().enumerate() {
                *x *= self.scale[i] * self.scale[fi + k];
            }
        }
        for i in 0..n {
            let fi = self.first[i];
            for j in fi..=i {
                let fj = self.first[j];
                let lo = fi.max(fj);
                let mut s = self.rows[i][j - fi];
                for k in lo..j {
                    s -= self.rows[i][k - fi] * self.rows[j][k - fj];
                }
                if j < i {
                    s /= self.rows[j][j - fj];
                } else if !(s.is_finite() && s > 0.0) {
                    return Err(not_positive_definite());
                } else {
                    s = s.sqrt();
                }
                self.rows[i][j - fi] = s;
            }
        }
        Ok(())
    }

    /// Solves `A x = b` in place with the factor of [`Envelope::factor`].
    pub(crate) fn solve(&self, b: &mut [f64]) {
        let n = self.len();
        for (x, s) in b.iter_mut().zip(&self.scale) {
            *x *= s;
        }
        // L y = b
        for i in 0..n {
            let fi = self.first[i];
            let mut s = b[i];
            for (l, x) in self.rows[i].iter().zip(&b[fi..i]) {
                s -= l * x;
            }
            b[i] = s / self.rows[i][i - fi];
        }
        // Lᵀ x = y
        for i in (0..n).rev() {
            let fi = self.first[i];
            b[i] /= self.rows[i][i - fi];
            let xi = b[i];
            for (x, l) in b[fi..i].iter_mut().zip(&self.rows[i]) {
                *x -= l * xi;
            }
        }
        for (x, s) in b.iter_mut().zip(&self.scale) {
            *x *= s;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::needless_range_loop)] // a dense reference matrix, indexed as in the math
    fn banded_and_wrapped_systems() {
        // A = tridiagonal(−1, 4, −1) with a wrap-around entry (0, n−1): periodic Laplacian-like.
        let n = 7;
        let mut first: Vec<usize> = (0..n).map(|i: usize| i.saturating_sub(1)).collect();
        first[n - 1] = 0;
        let mut a = Envelope::new(first);
        let mut dense = vec![vec![0.0; n]; n];
        for i in 0..n {
            a.add(i, i, 4.0);
            dense[i][i] = 4.0;
            let j = (i + 1) % n;
            a.add(i, j, -1.0);
            dense[i][j] = -1.0;
            dense[j][i] = -1.0;
        }
        let x: Vec<f64> = (0..n).map(|i| i as f64 - 2.5).collect();
        let mut b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| dense[i][j] * x[j]).sum())
            .collect();
        a.factor().unwrap();
        a.solve(&mut b);
        for (u, v) in b.iter().zip(&x) {
            assert!((u - v).abs() < 1e-13, "{u} {v}");
        }
    }

    #[test]
    fn indefinite_is_refused() {
        let mut a = Envelope::new(vec![0, 0]);
        a.add(0, 0, 1.0);
        a.add(1, 1, 1.0);
        a.add(0, 1, 2.0);
        assert!(a.factor().is_err());
    }
}
