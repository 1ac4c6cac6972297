//! # ballcurve
//!
//! Generalized Ball curves with shape parameters, after Tu & Yan, *Two Extensions of Sextic
//! Generalized Ball Curves* (2022), extended to every degree `1 ≤ n ≤ 24`.
//!
//! - [`basis`]: Bernstein, Said-Ball, Wang-Ball, and the paper's families
//!   `α`: `(1 − α)·Wang-Ball + α·Said-Ball` and `β`: `(1 − β)·Said-Ball + β·Bernstein`;
//!   sextic types [`AlphaBasis`], [`BetaBasis`] (paper Definitions 1 and 3).
//! - [`domain`]: the admissible parameter interval of each family and degree.
//! - [`convert`]: conversion to and from Bézier (Bernstein) control points, `V = P·M(α)`
//!   (paper eq. 6, 14).
//! - [`curve`]: [`AlphaCurve`], [`BetaCurve`] (sextic, paper eq. 2, 10) and the runtime-degree
//!   [`Curve`] for every family.
//! - [`eval`]: the evaluation algorithms (basis sum, de Casteljau, Volk–Schumaker Horner).
//! - [`algorithms`]: Ball-native evaluation (Wang-Ball in `⌊3n/2⌋` interpolations, Said-Ball,
//!   α/β as blends), degree elevation and reduction.
//! - [`accurate`]: compensated evaluation (as if in twice the working precision) with a
//!   certified error bound and a faithful-rounding test: `eval_accurate`,
//!   `eval_with_error_bound` on every curve type.
//! - [`geometry`]: bounding box, arc length, area, curvature, nearest point, intersections,
//!   flattening and cubic export of every curve, with guaranteed tolerances.
//! - [`construction`]: the paper's geometric drawing method (the de Casteljau triangle),
//!   splitting, and the geometric meaning of the parameters (paper §2.3, §3.3).
//! - [`fit`]: bending/jerk energy in closed form, the exactly optimal shape parameter
//!   (energy or least squares), and (feature `std`) curve and spline fitting.
//! - `spline` (feature `std`): joined curves with G⁰/G¹/C¹/G²/C² continuity, local tension,
//!   interpolation.
//!
//! ```
//! use ballcurve::{AlphaCurve, glam::DVec2};
//! let pts = [(0., 0.), (1., 2.), (2., 0.), (3., 2.), (4., 0.), (5., 2.), (6., 0.)]
//!     .map(|(x, y)| DVec2::new(x, y));
//! let c = AlphaCurve::new(pts, 0.5)?;
//! assert_eq!(c.eval(0.0), pts[0]);
//! assert_eq!(c.eval(1.0), pts[6]);
//! // p'(0) = (2α + 2)(P1 − P0), paper §2.2
//! approx::assert_abs_diff_eq!(c.deriv(0.0).distance(3.0 * (pts[1] - pts[0])), 0.0, epsilon = 1e-12);
//! # Ok::<(), ballcurve::Error>(())
//! ```
//!
//! `no_std`: disable the default `std` feature and enable `libm`.
//!
//! On x86-64, `std` also enables run-time CPU-feature dispatch of the batch kernels to AVX2
//! ([`batch`], *Vectorization*); the opt-in `avx512` feature adds AVX-512 (Rust ≥ 1.89).
//!
//! ## Figures
//!
//! The paper's Figures 2 and 5, drawn by this crate (`cargo xtask figures`; the SVG files
//! `docs/fig2.svg` and `docs/fig5.svg` ship in the package and are embedded here inline, so
//! they show on docs.rs and offline).
//!
//! **Figure 2**: α-B curves ([`AlphaCurve`]) for α = 0, 1/4, 2/4, 3/4, 1 — as α grows the curve
//! approaches its control polygon.
//!
#![doc = include_str!("../docs/fig2.svg")]
//!
//! **Figure 5**: β-B curves ([`BetaCurve`]) for β = 0, 1/3, 2/3, 1.
//!
#![doc = include_str!("../docs/fig5.svg")]
#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!(
    "ballcurve needs the `std` feature (default) or the `libm` feature for no_std builds"
);

pub use glam;

pub mod accurate;
pub mod algorithms;
pub mod basis;
pub mod batch;
pub mod construction;
pub mod convert;
pub mod curve;
pub mod domain;
mod error;
pub mod eval;
pub mod fit;
mod float;
pub mod geometry;
#[cfg(any(feature = "approx", feature = "serde", feature = "kurbo"))]
pub mod interop;
mod lanes;
mod math;
mod point;
#[cfg(feature = "std")]
mod solve;
#[cfg(feature = "std")]
pub mod spline;

pub use basis::{AlphaBasis, BetaBasis, Family};
pub use construction::Construction;
pub use curve::{AlphaCurve, BetaCurve, Curve};
pub use error::Error;
pub use point::{Point, Scalar};

/// The README's examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
