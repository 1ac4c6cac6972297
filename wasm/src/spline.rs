//! The `Spline` class: the core's [`ballcurve::spline::Spline`] (over `DVec3`, 2D stored
//! with `z = 0`, like [`Shape`]) and its dimension.

use ballcurve::glam::DVec3;
use ballcurve::spline::{self, Continuity, Ends};
use js_sys::{Array, Float64Array};
use wasm_bindgen::prelude::*;

use crate::args::{check_t, numbers};
use crate::curves::Curve;
use crate::error::Error;
use crate::export::{cubics_flat, polyline, svg_path, svg_scale};
use crate::flat::{read3, Shape};
use crate::geometry::tol_arg;
use crate::object::object;
use crate::seq::{choice, flat_seq, index_arg, points_seq, Sequence};

#[wasm_bindgen(typescript_custom_section)]
const TS_SPLINE: &'static str = r#"
/** The continuity at the joins of a `Spline`: positions (`"G0"`), unit tangents (`"G1"`),
 *  first derivatives (`"C1"`), tangents and curvature vectors (`"G2"`), first and second
 *  derivatives (`"C2"`). */
export type Continuity = "G0" | "G1" | "C1" | "G2" | "C2";

/** End conditions of `Spline.interpolate`: `"natural"` (the energy minimizer's own),
 *  `"periodic"` (closed), or the clamped end derivatives `[s′(u₀)…, s′(u_k)…]` (`2 · dim` numbers). */
export type Ends = "natural" | "periodic" | Float64Array | number[];

/** The point of a spline nearest to a query point (see `Spline.nearest`). */
export interface SplineNearest {
  /** The global parameter. */
  u: number;
  /** The distance. */
  distance: number;
  /** The spline point `s(u)`, `Float64Array(dim)`. */
  point: Float64Array;
}
"#;

const CONTINUITIES: &[&str] = &["G0", "G1", "C1", "G2", "C2"];
const CONTINUITY: [Continuity; 5] = [
    Continuity::G0,
    Continuity::G1,
    Continuity::C1,
    Continuity::G2,
    Continuity::C2,
];
const ENDS: &[&str] = &["natural", "periodic"];

/// A spline: a sequence of curves of one family and degree (each segment with its own shape
/// parameter) on the knots `0, 1, …, k`, `s(u) = cᵢ(u − i)` on `[i, i + 1]`, joined with the
/// continuity it was built with. Made by `Spline.interpolate` or `fitSpline`.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Spline {
    inner: spline::Spline<DVec3>,
    dim: usize,
}

impl Spline {
    pub(crate) fn wrap(inner: spline::Spline<DVec3>, dim: usize) -> Spline {
        Spline { inner, dim }
    }

    fn curve(&self, c: &ballcurve::Curve<DVec3>) -> Curve {
        Curve {
            inner: Shape::from_curve(*c, self.dim),
        }
    }

    fn flat(&self, p: DVec3) -> Float64Array {
        flat_seq([p], self.dim)
    }
}

#[wasm_bindgen]
impl Spline {
    /// The spline of `family` (with `parameter` for `"alpha"`/`"beta"`, given to every
    /// segment) and `degree` through every point of `data` (flat, `dim` 2 or 3), one segment
    /// per consecutive pair, with the free control points minimizing the total bending
    /// energy under `continuity`: `"C2"`/`"G2"` (one banded system; degree ≥ 3), `"C1"`/`"G1"`
    /// (local Bessel / Catmull–Rom tangents; degree ≥ 3), `"G0"` (straight segments).
    /// `ends`: `"natural"` (default), `"periodic"` (closes the curve), or the clamped end
    /// derivatives as `2 · dim` numbers.
    ///
    /// Throws `RangeError` for fewer than two points, repeated consecutive points, non-finite
    /// numbers, a degree too low for the continuity, an unknown continuity or ends name;
    /// `TypeError` for arguments of the wrong kind.
    pub fn interpolate(
        #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
        degree: f64,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] data: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "Continuity")] continuity: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Ends")] ends: Option<JsValue>,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] parameter: Option<f64>,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] dim: Option<f64>,
    ) -> Result<Spline, Error> {
        let Sequence {
            data,
            family,
            n,
            dim,
        } = Sequence::new(data, &family, degree, parameter, dim)?;
        let continuity = continuity_arg(&continuity)?;
        let ends = ends.unwrap_or(JsValue::UNDEFINED);
        let ends = if ends.is_string() || ends.is_undefined() {
            match choice("ends", &ends, ENDS, 0)? {
                0 => Ends::Natural,
                _ => Ends::Periodic,
            }
        } else {
            let d = numbers("ends", &ends)?;
            if d.len() != 2 * dim {
                return Err(ballcurve::Error::Length {
                    name: "ends",
                    expected: 2 * dim,
                    actual: d.len(),
                }
                .into());
            }
            Ends::Clamped(read3(&d[..dim]), read3(&d[dim..]))
        };
        let s = spline::Spline::interpolate(family, n, &data, continuity, ends)?;
        Ok(Spline { inner: s, dim })
    }

    /// The point `s(u)`, `Float64Array(dim)`; outside `[0, k]` the end segments are
    /// extrapolated. Throws `RangeError` for a non-finite `u`.
    pub fn eval(&self, u: f64) -> Result<Float64Array, Error> {
        check_t(u)?;
        Ok(self.flat(self.inner.eval(u)))
    }

    /// The first derivative `ds/du`, `Float64Array(dim)`. Throws `RangeError` for a
    /// non-finite `u`.
    pub fn deriv(&self, u: f64) -> Result<Float64Array, Error> {
        check_t(u)?;
        Ok(self.flat(self.inner.deriv(u)))
    }

    /// The points at every parameter of `us`, flat: `Float64Array(us.length * dim)`. Throws
    /// `RangeError` naming the first non-finite entry.
    #[wasm_bindgen(js_name = evalMany)]
    pub fn eval_many(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] us: &JsValue,
    ) -> Result<Float64Array, Error> {
        let us = crate::seq::entries("us", us, 1)?;
        Ok(flat_seq(us.iter().map(|&u| self.inner.eval(u)), self.dim))
    }

    /// The number of segments `k`.
    #[wasm_bindgen(getter, js_name = segmentCount)]
    pub fn segment_count(&self) -> usize {
        self.inner.len()
    }

    /// Segment `index` as a new `Curve` (its own parameter `t ∈ [0, 1]`). Throws `RangeError`
    /// unless `index` is an integer below `segmentCount`.
    pub fn segment(&self, index: f64) -> Result<Curve, Error> {
        let i = index_arg(index, self.inner.len())?;
        Ok(self.curve(&self.inner.segments()[i]))
    }

    /// All segments as new `Curve`s.
    #[wasm_bindgen(js_name = toCurves, unchecked_return_type = "Curve[]")]
    pub fn to_curves(&self) -> Array {
        self.inner
            .segments()
            .iter()
            .map(|c| JsValue::from(self.curve(c)))
            .collect()
    }

    /// The shape parameter of every segment, `Float64Array(segmentCount)` (NaN for a classic
    /// family).
    #[wasm_bindgen(getter)]
    pub fn parameters(&self) -> Float64Array {
        let p: Vec<f64> = self
            .inner
            .segments()
            .iter()
            .map(|c| c.family().parameter().unwrap_or(f64::NAN))
            .collect();
        Float64Array::from(&p[..])
    }

    /// Gives segment `index` the shape parameter `value` and moves its inner control points
    /// so that its end derivatives — and with them the spline's continuity — stay as they
    /// were (local tension). Throws `RangeError` for an index out of range, an inadmissible
    /// parameter or a degree too low for the continuity, `TypeError` for a classic family;
    /// the spline is then unchanged.
    #[wasm_bindgen(js_name = setParameter)]
    pub fn set_parameter(&mut self, index: f64, value: f64) -> Result<(), Error> {
        let i = index_arg(index, self.inner.len())?;
        Ok(self.inner.set_parameter(i, value)?)
    }

    /// The knots `0, 1, …, k`, `Float64Array(segmentCount + 1)`.
    #[wasm_bindgen(getter)]
    pub fn knots(&self) -> Float64Array {
        Float64Array::from(self.inner.knots())
    }

    /// The continuity at the joins: `"G0"`, `"G1"`, `"C1"`, `"G2"` or `"C2"`.
    #[wasm_bindgen(getter, unchecked_return_type = "Continuity")]
    pub fn continuity(&self) -> String {
        self.inner.continuity().name().to_string()
    }

    /// Whether the last segment joins the first (periodic ends).
    #[wasm_bindgen(getter)]
    pub fn closed(&self) -> bool {
        self.inner.is_closed()
    }

    /// The degree shared by all segments.
    #[wasm_bindgen(getter)]
    pub fn degree(&self) -> usize {
        self.inner.degree()
    }

    /// The dimension of the points: 2 or 3.
    #[wasm_bindgen(getter)]
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The family name shared by all segments.
    #[wasm_bindgen(getter, unchecked_return_type = "Family")]
    pub fn family(&self) -> String {
        self.inner.segments()[0].family().name().to_string()
    }

    /// The axis-aligned bounding box `[lo…, hi…]`, `Float64Array(2 · dim)`: the union of the
    /// segments' tight boxes.
    #[wasm_bindgen(js_name = boundingBox)]
    pub fn bounding_box(&self) -> Float64Array {
        flat_seq(self.inner.bounding_box(), self.dim)
    }

    /// The point of the spline nearest to `q` (`Float64Array(dim)`), `{ u, distance, point }`,
    /// the distance within `tol` (default `1e-9`) of the true minimum over all segments.
    /// Throws `RangeError` for a bad `q` or a `tol` that is not finite and `> 0`.
    #[wasm_bindgen(unchecked_return_type = "SplineNearest")]
    pub fn nearest(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] q: &JsValue,
        tol: Option<f64>,
    ) -> Result<JsValue, Error> {
        let q = points_seq("q", q, self.dim)?;
        let [q] = q[..] else {
            return Err(ballcurve::Error::Length {
                name: "q",
                expected: self.dim,
                actual: q.len() * self.dim,
            }
            .into());
        };
        let (u, d) = self.inner.nearest(q, tol.unwrap_or(1e-9))?;
        object(&[
            ("u", u.into()),
            ("distance", d.into()),
            ("point", self.flat(self.inner.eval(u)).into()),
        ])
    }

    /// The arc length of the whole spline within `tol` (absolute, length units; default
    /// `1e-9`): the segments' lengths, each within `tol / segmentCount`. Throws `RangeError`
    /// if `tol` is not a finite number `> 0`, `TypeError` if it is not a number.
    pub fn length(
        &self,
        #[wasm_bindgen(unchecked_optional_param_type = "number")] tol: JsValue,
    ) -> Result<f64, Error> {
        Ok(self.inner.arc_length(tol_arg(tol)?)?)
    }

    /// A polyline from `s(u₀)` to `s(u_k)` within Hausdorff distance `tol` of the spline, its
    /// points flat (`dim` numbers each; a join given once where the segments meet exactly).
    /// Throws `RangeError` if `tol` is not a finite number `> 0` or would need more than 2²⁴
    /// numbers.
    pub fn flatten(&self, tol: f64) -> Result<Float64Array, Error> {
        polyline(self.dim, |f| self.inner.flatten(tol, f))
    }

    /// Cubic Bézier pieces within Hausdorff distance `tol` of the spline: flat, 4 control
    /// points per piece (`4 · dim` numbers; each piece starts where the previous ends).
    /// Throws `RangeError` for a bad `tol`.
    #[wasm_bindgen(js_name = toCubics)]
    pub fn to_cubics(&self, tol: f64) -> Result<Float64Array, Error> {
        let c = cubics_flat(self.dim, |f| self.inner.to_cubics(tol, f))?;
        Ok(Float64Array::from(&c[..]))
    }

    /// The SVG path data of `toCubics(tol)`: `"M x0 y0 C x1 y1 x2 y2 x3 y3 …"`, coordinates
    /// rounded to `digits` decimals (an integer 0..=15; default: the shortest text that reads
    /// back as the exact number). 2D only: throws `TypeError` for a 3D spline, `RangeError`
    /// for bad `tol`/`digits`.
    #[wasm_bindgen(js_name = toSVGPath)]
    pub fn to_svg_path(&self, tol: f64, digits: Option<f64>) -> Result<js_sys::JsString, Error> {
        if self.dim != 2 {
            return Err(Error::NotPlanar("this"));
        }
        let scale = svg_scale(digits)?;
        svg_path(cubics_flat(2, |f| self.inner.to_cubics(tol, f))?, scale)
    }
}

/// The continuity named by `v`.
fn continuity_arg(v: &JsValue) -> Result<Continuity, Error> {
    if v.is_undefined() {
        return Err(Error::Choice {
            name: "continuity",
            value: None,
            allowed: CONTINUITIES,
        });
    }
    Ok(CONTINUITY[choice("continuity", v, CONTINUITIES, 0)?])
}
