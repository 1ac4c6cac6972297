//! The paper's two sextic bases as zero-cost types with a validated parameter.

use super::Family;
use crate::error::Error;
use crate::point::Scalar;

macro_rules! sextic_basis {
    ($(#[$doc:meta])* $name:ident, $variant:ident, $param:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $name {
            $param: f64,
        }

        impl $name {
            /// Validates the parameter against its admissible interval for degree 6.
            pub fn new($param: f64) -> Result<Self, Error> {
                Family::$variant($param).validate(6)?;
                Ok(Self { $param })
            }

            /// The shape parameter.
            #[inline]
            #[must_use]
            pub fn $param(&self) -> f64 {
                self.$param
            }

            /// The degree-generic family this basis is the sextic member of.
            #[inline]
            #[must_use]
            pub fn family(&self) -> Family {
                Family::$variant(self.$param)
            }

            /// The seven basis functions at `t` (any `t`; extrapolated outside `[0, 1]`).
            #[inline]
            #[must_use]
            pub fn eval<S: Scalar>(&self, t: S) -> [S; 7] {
                let mut out = [S::ZERO; 7];
                self.family().eval_unchecked(6, t, &mut out);
                out
            }

            /// The seven first derivatives at `t`.
            #[inline]
            #[must_use]
            pub fn deriv<S: Scalar>(&self, t: S) -> [S; 7] {
                let mut out = [S::ZERO; 7];
                self.family().deriv_unchecked(6, t, &mut out);
                out
            }

            /// The conversion matrix to the sextic Bernstein basis: `m[i][j]` is the
            /// coefficient of `B_j` in basis function `i` (`b = M·B`).
            #[must_use]
            pub fn bernstein_matrix(&self) -> [[f64; 7]; 7] {
                let f = self.family();
                core::array::from_fn(|i| core::array::from_fn(|j| f.bernstein_entry(6, i, j)))
            }
        }
    };
}

sextic_basis!(
    /// The paper's α-B basis (Definition 1, eq. 1, with the errata of SPEC §8):
    ///
    /// ```text
    /// b0 = (1 − 2αt + αt²) s²        b4 = (4 + 6α) t⁴ s²
    /// b1 = (2 + 2α − 4αt) t s³       b5 = (2 − 2α + 4αt) t³ s
    /// b2 = (4 + 6α) t² s⁴            b6 = (1 − α + αt²) t²
    /// b3 = (8 + 12α) t³ s³           (s = 1 − t)
    /// ```
    ///
    /// equal to `(1 − α)·W_i + α·S_i`: Wang-Ball at `α = 0`, Said-Ball at `α = 1`.
    /// Admissible `α ∈ (−2/3, 1]` (the paper uses `[0, 1]`). Its matrix is `M(α)` (eq. 3).
    ///
    /// ```
    /// use ballcurve::AlphaBasis;
    /// let b = AlphaBasis::new(0.25)?;
    /// let v: [f64; 7] = b.eval(0.5);
    /// approx::assert_abs_diff_eq!(v.iter().sum::<f64>(), 1.0, epsilon = 1e-15);
    /// let m = b.bernstein_matrix();
    /// approx::assert_abs_diff_eq!(m[2][2], (4.0 + 6.0 * 0.25) / 15.0, epsilon = 1e-16);
    /// assert!(AlphaBasis::new(-0.7).is_err());
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    AlphaBasis,
    Alpha,
    alpha
);

sextic_basis!(
    /// The paper's β-B basis (Definition 3, eq. 9):
    ///
    /// ```text
    /// c0 = (1 − 2βt + βt²) s⁴        c4 = (10 + 5β) t⁴ s²
    /// c1 = (4 + 2β − 6βt) t s⁴       c5 = (4 − 4β + 6βt) t⁴ s
    /// c2 = (10 + 5β) t² s⁴           c6 = (1 − β + βt²) t⁴
    /// c3 = 20 t³ s³                  (s = 1 − t)
    /// ```
    ///
    /// equal to `(1 − β)·S_i + β·B_i`: Said-Ball at `β = 0`, Bernstein at `β = 1`.
    /// Admissible `β ∈ (−2, 1]` (the paper uses `[0, 1]`). Its matrix is `N(β)` (eq. 11).
    ///
    /// ```
    /// use ballcurve::BetaBasis;
    /// let b = BetaBasis::new(1.0)?;
    /// let v: [f64; 7] = b.eval(0.5);
    /// assert_eq!(v[3], 20.0 / 64.0);
    /// assert_eq!(b.bernstein_matrix()[3][3], 1.0);
    /// # Ok::<(), ballcurve::Error>(())
    /// ```
    BetaBasis,
    Beta,
    beta
);
