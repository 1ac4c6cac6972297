//! WebAssembly bindings of [`ballcurve`]: the npm package `ballcurve`.
//!
//! The JavaScript API (camelCase, flat `Float64Array` coordinates in and out):
//!
//! - classes [`AlphaCurve`], [`BetaCurve`] (the paper's sextic curves) and [`Curve`] (any
//!   family, degree 1..=24), each holding a 2D or 3D core curve ([`ballcurve::AlphaCurve`],
//!   [`ballcurve::BetaCurve`], [`ballcurve::Curve`] over `DVec2`/`DVec3`);
//! - the geometry of every curve (`bbox`, `extrema`, `length`, `lengthRange`, `tAtLength`,
//!   `area`, `curvature`, `inflections`, `project`, `intersectLine`, `intersect`,
//!   `selfIntersections`, `flatten`, `toCubics`, `toSVGPath`), through the core's
//!   [`ballcurve::geometry`];
//! - class [`Samples`]: parameter and point buffers in the module's memory, evaluated in place
//!   by the curves' `evalSamples` / `derivSamples` (batch evaluation with no copy);
//! - functions `alphaBasis`, `betaBasis`, `alphaMatrix`, `betaMatrix`, `basis`, `basisDeriv`,
//!   `basisMatrix`, `admissibleInterval`, `alphaGeometry`, `betaGeometry`;
//! - with the feature `fit` (the package's second module, `ballcurve/fit`): fitting
//!   (`minEnergyParameter`, `bestParameter`, `fitCurve`, `fitSpline`, `energy()` and
//!   `withMinEnergy()` on the curve classes) and class `Spline`. The default build (the
//!   package's main module) leaves them out, so that the curves' `.wasm` does not carry them.
//!
//! Bad input never traps: every export returns `Result<_, `[`Error`]`>`, thrown in JavaScript
//! as a `RangeError` or `TypeError` whose message names the argument and the allowed values.
//! The core crate knows nothing of JavaScript; all argument checking beyond the core's lives
//! in `args`.

mod args;
mod curves;
mod error;
mod export;
#[cfg(feature = "fit")]
mod fit;
mod flat;
mod functions;
mod geometry;
mod interval;
mod json;
mod many;
mod object;
mod samples;
#[cfg(feature = "fit")]
mod seq;
#[cfg(feature = "fit")]
mod spline;

pub use curves::{AlphaCurve, BetaCurve, Curve};
pub use error::{Error, JsonError};
#[cfg(feature = "fit")]
pub use fit::{best_parameter, fit_curve, fit_spline, min_energy_parameter};
pub use functions::{
    alpha_basis, alpha_geometry, alpha_matrix, basis, basis_deriv, basis_matrix, beta_basis,
    beta_geometry, beta_matrix,
};
pub use interval::admissible_interval;
pub use samples::Samples;
#[cfg(feature = "fit")]
pub use spline::Spline;

use wasm_bindgen::prelude::*;

/// The allocator of the `.wasm`: `lol_alloc`'s free list (about 1 KiB of code instead of
/// dlmalloc's 8), behind a lock so that no `unsafe` single-thread promise is needed. The
/// memory test (`test/memory.test.mjs`) checks that create/evaluate/free cycles keep the
/// wasm memory flat.
#[cfg(target_arch = "wasm32")]
#[global_allocator]
static ALLOCATOR: lol_alloc::LockedAllocator<lol_alloc::FreeListAllocator> =
    lol_alloc::LockedAllocator::new(lol_alloc::FreeListAllocator::new());

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"
/** A basis family: Bernstein (Bézier), Said-Ball, Wang-Ball, or the paper's shape-parameter
 *  families `"alpha"` ((1 − α)·Wang-Ball + α·Said-Ball) and `"beta"` ((1 − β)·Said-Ball + β·Bernstein). */
export type Family = "bernstein" | "said-ball" | "wang-ball" | "alpha" | "beta";

/** A curve as `toJSON()` returns it and `fromJSON()` reads it: the JSON shape of the Rust
 *  crate's `serde` feature, e.g. `{"family": "alpha", "parameter": 0.25, "points": [[0, 0], [1, 2], …]}`. */
export interface CurveJSON {
  /** The basis family. */
  family: Family;
  /** α or β: present exactly for `"alpha"` and `"beta"`. */
  parameter?: number;
  /** The control points, each `[x, y]` or `[x, y, z]` (all of one length). */
  points: number[][];
}

/** The admissible shape parameters of a family and degree (see `admissibleInterval`). */
export interface AdmissibleInterval {
  /** Lower end (`-Infinity` when unbounded). */
  lo: number;
  /** Upper end (`Infinity` when unbounded). */
  hi: number;
  /** Whether `lo` belongs to the interval. */
  loClosed: boolean;
  /** Whether `hi` belongs to the interval. */
  hiClosed: boolean;
  /** The exact interval, e.g. `"(-2/3, 1]"`. */
  text: string;
}

/** A bounding box (see `bbox`): the componentwise minimum and maximum, `Float64Array(dim)` each. */
export interface BoundingBox {
  min: Float64Array;
  max: Float64Array;
}

/** The nearest point of a curve to a query point (see `project`). */
export interface Projection {
  /** The parameter of the nearest point, in `[0, 1]`. */
  t: number;
  /** Its distance to the query point. */
  distance: number;
  /** The nearest point `eval(t)`, `Float64Array(dim)`. */
  point: Float64Array;
}

/** The geometry methods of every curve class that the package's JavaScript glue implements. */
interface CurveGeometryGlue {
  /** The tight bounding box of the curve over `t ∈ [0, 1]`: `{ min, max }`, each a
   *  `Float64Array(dim)` (the box of the end points and of the points at `extrema()`). */
  bbox(): BoundingBox;
  /** The globally nearest point of the curve (`t ∈ [0, 1]`) to `q` (`dim` numbers):
   *  `{ t, distance, point }`, the distance within `tol` of the true minimum (default
   *  `1e-9`), `point = eval(t)`. Throws `RangeError` for a `q` of the wrong length or with a
   *  non-finite entry, or a `tol` that is not a finite number `> 0`; `TypeError` if `q` is not
   *  an array. */
  project(q: Float64Array | number[], tol?: number): Projection;
  /** The arc length `∫₀¹ |p′(t)| dt`, within `tol` (absolute, length units; default
   *  `1e-9`). Throws `RangeError` if `tol` is not a finite number `> 0`, `TypeError` if it is
   *  not a number. */
  length(tol?: number): number;
  /** The arc length from `t0` to `t1` (`∫ |p′|`, negative when `t1 < t0`), within `tol`
   *  (default `1e-9`). Throws `RangeError` for a bad `t0`, `t1` or `tol`. */
  lengthRange(t0: number, t1: number, tol?: number): number;
  /** The parameter `t` whose arc length from `0` is `s` (`0 ≤ s ≤ length()`), within `tol` in
   *  length (default `1e-9`): `|lengthRange(0, t) − s| ≤ tol`. Throws `RangeError` for `s`
   *  outside `[0, length]` or a bad `tol`. */
  tAtLength(s: number, tol?: number): number;
  /** Every `t ∈ [0, 1]` where the curve meets the infinite line through the points `a ≠ b`
   *  (2 numbers each), ascending, a tangential touching once. 2D only: throws `TypeError`
   *  for a 3D curve, `RangeError` for bad `a`, `b`. */
  intersectLine(a: Float64Array | number[], b: Float64Array | number[]): Float64Array;
}
export interface AlphaCurve extends CurveGeometryGlue {}
export interface BetaCurve extends CurveGeometryGlue {}
export interface Curve extends CurveGeometryGlue {}

/** The geometric meaning of α (see `alphaGeometry`); each point is a `Float64Array(dim)`. */
export interface AlphaGeometry {
  v1: Float64Array;
  v3: Float64Array;
  v5: Float64Array;
  q1: Float64Array;
  q2: Float64Array;
  /** `[1 + α, 2 − α]`. */
  ratio: Float64Array;
}

/** The geometric meaning of β (see `betaGeometry`); each point is a `Float64Array(dim)`. */
export interface BetaGeometry {
  v1: Float64Array;
  v2: Float64Array;
  v4: Float64Array;
  v5: Float64Array;
  /** `[2 + β, 1 − β]`. */
  ratio: Float64Array;
}
"#;
