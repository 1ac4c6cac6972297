//! Energies and fitting: `minEnergyParameter`, `bestParameter`, `fitCurve`, `fitSpline`, and
//! `withMinEnergy()` on the curve classes (the core's [`ballcurve::fit`]).
//!
//! Point sequences are flat like everywhere in the package, in 2D unless the optional last
//! argument `dim` is 3 (a flat array alone cannot tell 6 points in 2D from 4 in 3D).

use ballcurve::fit::{self, Energy};
use ballcurve::glam::DVec3;
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use crate::args::family_kind;
use crate::curves::{AlphaCurve, BetaCurve, Curve};
use crate::error::Error;
use crate::flat::{read3, Shape};
use crate::object::object;
use crate::seq::{choice, dim_arg, entries, points_seq, Sequence};
use crate::spline::Spline;

#[wasm_bindgen(typescript_custom_section)]
const TS_FIT: &'static str = r#"
/** The energy `minEnergyParameter` minimizes: `"bending"` `∫₀¹ |p″(t)|² dt` or `"jerk"` `∫₀¹ |p‴(t)|² dt`. */
export type Energy = "bending" | "jerk";

/** The result of `fitCurve`. */
export interface CurveFit {
  /** The fitted curve (first and last data point interpolated). */
  curve: Curve;
  /** `maxⱼ |curve(tⱼ) − dⱼ|`: an upper bound of every data point's distance to the curve. */
  maxError: number;
  /** The parameters `tⱼ` of the data points on the curve, one per point. */
  ts: Float64Array;
}

/** The result of `fitSpline`. */
export interface SplineFit {
  /** The fitted G¹ spline (knots 0, 1, …, segmentCount). */
  spline: Spline;
  /** The largest distance of a data point to the spline (measured with `nearest`, to within `tol / 1000`). */
  maxError: number;
}
"#;

const ENERGIES: &[&str] = &["bending", "jerk"];

/// The α or β (`family` `"alpha"` or `"beta"`) that minimizes the `energy` (`"bending"`, the
/// default, or `"jerk"`) of the curve with the fixed control points `points`, degree
/// `points.length / dim − 1`: the vertex `−B/C` of the exact quadratic
/// `E(α) = A + 2Bα + Cα²` (both families are affine in their parameter), restricted to the
/// admissible interval. A vertex above 1 gives 1 (the closed end).
///
/// Throws `RangeError` when no admissible parameter attains the minimum — the vertex lies at
/// or below the open lower end of the interval, or the energy does not depend on the
/// parameter (e.g. α at degree ≤ 3) — and for bad points (length, non-finite) or a degree
/// outside 1..=24; `TypeError` for a classic family or a non-string `energy`.
#[wasm_bindgen(js_name = minEnergyParameter)]
pub fn min_energy_parameter(
    #[wasm_bindgen(unchecked_param_type = "\"alpha\" | \"beta\"")] family: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] points: &JsValue,
    #[wasm_bindgen(unchecked_optional_param_type = "Energy")] energy: Option<JsValue>,
    #[wasm_bindgen(unchecked_optional_param_type = "number")] dim: Option<f64>,
) -> Result<f64, Error> {
    let kind = family_kind(&family)?;
    let energy = energy_arg(energy)?;
    let pts = points_seq("points", points, dim_arg(dim)?)?;
    Ok(fit::min_energy_parameter(kind, &pts, energy)?)
}

/// The least-squares α or β for the fixed control points `points` and target samples
/// `samples = [t₀, x₀, y₀, t₁, x₁, y₁, …]` (with `z` in 3D): minimizes `Σⱼ |p(tⱼ) − qⱼ|²`,
/// closed form `Σⱼ (qⱼ − W(tⱼ))·D(tⱼ) / Σⱼ |D(tⱼ)|²` (`W` the parameter-0 curve, `D` the
/// change per unit parameter), restricted to the admissible interval like
/// `minEnergyParameter`. At least one sample; all numbers finite. Throws like
/// `minEnergyParameter`.
#[wasm_bindgen(js_name = bestParameter)]
pub fn best_parameter(
    #[wasm_bindgen(unchecked_param_type = "\"alpha\" | \"beta\"")] family: JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] points: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] samples: &JsValue,
    dim: Option<f64>,
) -> Result<f64, Error> {
    let kind = family_kind(&family)?;
    let dim = dim_arg(dim)?;
    let pts = points_seq("points", points, dim)?;
    let samples: Vec<(f64, DVec3)> = entries("samples", samples, dim + 1)?
        .chunks_exact(dim + 1)
        .map(|s| (s[0], read3(&s[1..])))
        .collect();
    Ok(fit::best_parameter(kind, &pts, &samples)?)
}

/// Fits one curve of `family` (with `parameter` for `"alpha"`/`"beta"`) and `degree` to the
/// point sequence `data` (first and last point interpolated) by least squares with Newton
/// reparametrization; stops as soon as every point is within `tol`. Returns
/// `{ curve, maxError, ts }`: whether the fit reached `tol` is `maxError <= tol`.
///
/// Throws `RangeError` for fewer than two points, repeated consecutive points, non-finite
/// data, `tol` not finite and `> 0`, a bad degree or parameter; `TypeError` for a bad family
/// or parameter kind.
#[wasm_bindgen(js_name = fitCurve, unchecked_return_type = "CurveFit")]
pub fn fit_curve(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] data: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
    degree: f64,
    tol: f64,
    parameter: Option<f64>,
    dim: Option<f64>,
) -> Result<JsValue, Error> {
    let Sequence {
        data,
        family,
        n,
        dim,
    } = Sequence::new(data, &family, degree, parameter, dim)?;
    let f = fit::fit_curve(&data, family, n, tol)?;
    let curve = Curve {
        inner: Shape::from_curve(f.curve, dim),
    };
    object(&[
        ("curve", curve.into()),
        ("maxError", f.max_error.into()),
        ("ts", Float64Array::from(&f.parameters[..]).into()),
    ])
}

/// Fits a G¹ spline of `family` (with `parameter` for `"alpha"`/`"beta"`) and `degree`
/// (≥ 3) to the point sequence `data`, segmenting automatically (Schneider's manner: the
/// longest runs of points one curve fits within `tol`), so that every data point is within
/// `tol` of the spline. Returns `{ spline, maxError }`, `maxError` the largest distance of a
/// data point to the spline. Throws like `fitCurve`, and `RangeError` for a degree below 3.
#[wasm_bindgen(js_name = fitSpline, unchecked_return_type = "SplineFit")]
pub fn fit_spline(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] data: &JsValue,
    #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
    degree: f64,
    tol: f64,
    parameter: Option<f64>,
    dim: Option<f64>,
) -> Result<JsValue, Error> {
    let Sequence {
        data,
        family,
        n,
        dim,
    } = Sequence::new(data, &family, degree, parameter, dim)?;
    let s = fit::fit_spline(&data, family, n, tol)?;
    let mut max_error = 0.0_f64;
    for d in &data {
        max_error = max_error.max(s.nearest(*d, tol * 1e-3)?.1);
    }
    object(&[
        ("spline", Spline::wrap(s, dim).into()),
        ("maxError", max_error.into()),
    ])
}

/// The energy named by `v` (default bending).
fn energy_arg(v: Option<JsValue>) -> Result<Energy, Error> {
    let v = v.unwrap_or(JsValue::UNDEFINED);
    Ok(match choice("energy", &v, ENERGIES, 0)? {
        0 => Energy::Bending,
        _ => Energy::Jerk,
    })
}

/// `energy()` and `withMinEnergy()` on each curve class.
macro_rules! with_min_energy {
    ($($class:ident),*) => {$(
        #[wasm_bindgen]
        impl $class {
            /// A new curve of this class with the same control points and the shape parameter
            /// minimizing the bending energy (`minEnergyParameter(family, points)`). Throws
            /// `TypeError` for a classic family and `RangeError` when no admissible parameter
            /// attains the minimum.
            #[wasm_bindgen(js_name = withMinEnergy)]
            pub fn with_min_energy(&self) -> Result<$class, Error> {
                let c = self.inner.curve().with_min_energy()?;
                Ok($class {
                    inner: Shape::from_curve(c, self.inner.dim()),
                })
            }

            /// The curve's energy in closed form from its Bézier polygon (Bernstein Gram
            /// matrix): `"bending"` (default) `∫₀¹ |p″(t)|² dt` or `"jerk"` `∫₀¹ |p‴(t)|² dt`
            /// (0 below degree 2 or 3). Throws for another `energy` name.
            pub fn energy(
                &self,
                #[wasm_bindgen(unchecked_optional_param_type = "Energy")] energy: Option<JsValue>,
            ) -> Result<f64, Error> {
                Ok(energy_arg(energy)?.of(self.inner.curve()))
            }
        }
    )*};
}

with_min_energy!(AlphaCurve, BetaCurve, Curve);
