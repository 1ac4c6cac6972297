//! Energies, the optimal shape parameter, and fitting (SPEC §9).
//!
//! - [`energy`](mod@energy): bending `∫|p″|²` and jerk `∫|p‴|²` energy in closed form from the
//!   Bézier polygon (Bernstein Gram matrix).
//! - [`parameter`](mod@parameter): the α or β minimizing an energy, or fitting samples in
//!   least squares, for fixed control points — the vertex of an exact quadratic, because the
//!   families are affine in their parameter; `with_min_energy()` on the curve types.
//! - `fit_curve`, `fit_spline` (feature `std`): least-squares fitting of one curve and
//!   automatic segmentation of a spline within a distance tolerance.
//!
//! **Where the parameter matters.** Every admissible family of degree `n` spans all
//! polynomials of degree `≤ n` (its conversion matrix is invertible), so an optimization over
//! *free control points* reaches the same curves whatever the parameter: the parameter is an
//! extra degree of freedom only when the control points are held fixed. Accordingly the
//! closed forms here optimize the parameter for given points, while interpolation
//! (`Spline::interpolate`, feature `std`) and fitting optimize the
//! points for the given parameter (and would find the same curve for any other).

#[cfg(feature = "std")]
mod curve_fit;
pub mod energy;
pub mod parameter;
#[cfg(feature = "std")]
mod spline_fit;

#[cfg(feature = "std")]
pub use curve_fit::{fit_curve, CurveFit};
pub use energy::{bending_energy, jerk_energy, Energy};
pub use parameter::{best_parameter, min_energy_parameter};
#[cfg(feature = "std")]
pub use spline_fit::fit_spline;
