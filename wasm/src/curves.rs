//! The curve classes `AlphaCurve`, `BetaCurve` (the paper's sextic curves) and `Curve` (any
//! family, any degree 1..=24), all three over the one internal [`Shape`].

use ballcurve::Family;
use wasm_bindgen::prelude::*;

use js_sys::{Array, Float64Array};

use crate::args::{degree_arg, family_arg, numbers};
use crate::error::Error;
use crate::flat::Shape;
use crate::json::{from_json, to_json};
use crate::many::{many, many_into};
use crate::samples::{eval_samples, Samples};

/// The methods every curve class shares, documented once.
macro_rules! curve_methods {
    ($class:ident) => {
        #[wasm_bindgen]
        impl $class {
            /// The point `p(t) = Σ Pᵢ fᵢ(t)`, as `Float64Array(dim)`.
            ///
            /// Computed on the cached equivalent Bézier polygon `V` by the Volk–Schumaker
            /// Horner scheme, accurate to a few ulps of the polygon's size. Any finite `t` is
            /// accepted; outside `[0, 1]` the polynomial is extrapolated. Throws `RangeError`
            /// if `t` is NaN or infinite.
            pub fn eval(&self, t: f64) -> Result<Float64Array, Error> {
                self.inner.eval(t)
            }

            /// The first derivative `p'(t) = Σ Pᵢ fᵢ'(t)`, as `Float64Array(dim)` (the
            /// hodograph `n Σ (Vᵢ₊₁ − Vᵢ) Bᵢⁿ⁻¹(t)`). Throws `RangeError` for a non-finite `t`.
            pub fn deriv(&self, t: f64) -> Result<Float64Array, Error> {
                self.inner.deriv(t)
            }

            /// The point `p(t)` as if computed in twice the working precision and rounded
            /// (compensated Volk–Schumaker on the cached double-double Bézier polygon,
            /// `ballcurve::accurate`), as `Float64Array(dim)`: relative error
            /// `≤ u + c·u²·cond` (`u = 2⁻⁵³`, `c ≈ 6 (n + 2)²`), so faithfully
            /// rounded unless the point is extremely ill-conditioned (e.g. within `10⁻⁹` of a
            /// triple root). Bit for bit the native Rust `Curve::eval_accurate`. Throws
            /// `RangeError` if `t` is NaN or infinite.
            #[wasm_bindgen(js_name = evalAccurate)]
            pub fn eval_accurate(&self, t: f64) -> Result<Float64Array, Error> {
                self.inner.accurate(t, false)
            }

            /// `[point, bound, faithful]`: `evalAccurate(t)`, a certified bound on the
            /// absolute error of each coordinate (`|point[k] − exact[k]| ≤ bound[k]`, running
            /// error analysis), and whether every coordinate is certified faithfully rounded
            /// (`false` means "not certified"; an exact 0 is never certified). Throws
            /// `RangeError` for a non-finite `t`.
            #[wasm_bindgen(
                                js_name = evalWithErrorBound,
                                unchecked_return_type = "[Float64Array, Float64Array, boolean]"
                            )]
            pub fn eval_with_error_bound(&self, t: f64) -> Result<Array, Error> {
                self.inner.accurate_with_bound(t)
            }

            /// The first derivative `p'(t)` compensated like `evalAccurate`, as
            /// `Float64Array(dim)`. Throws `RangeError` for a non-finite `t`.
            #[wasm_bindgen(js_name = derivAccurate)]
            pub fn deriv_accurate(&self, t: f64) -> Result<Float64Array, Error> {
                self.inner.accurate(t, true)
            }

            /// The points at every parameter of `ts`, as one flat
            /// `Float64Array(ts.length * dim)`: `[x(t₀), y(t₀), (z(t₀),) x(t₁), …]`. Equal to
            /// calling `eval` for each `t` up to rounding (it runs the core's vectorised batch
            /// kernel, `ballcurve::batch`: within a few `10⁻¹⁵` of the polygon's size), in one
            /// call. Throws `RangeError` naming the first non-finite entry of `ts`.
            #[wasm_bindgen(js_name = evalMany)]
            pub fn eval_many(
                &self,
                #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] ts: &JsValue,
            ) -> Result<Float64Array, Error> {
                many(&self.inner, false, ts)
            }

            /// The first derivatives at every parameter of `ts`, flat like `evalMany`.
            #[wasm_bindgen(js_name = derivMany)]
            pub fn deriv_many(
                &self,
                #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] ts: &JsValue,
            ) -> Result<Float64Array, Error> {
                many(&self.inner, true, ts)
            }

            /// `evalMany(ts)` written into `out`, a `Float64Array(ts.length * dim)` the caller
            /// owns and may reuse between calls (no result array is created). Throws
            /// `RangeError` naming the first non-finite entry of `ts`, or if `out.length` is not
            /// `ts.length * dim`; `out` is then unchanged.
            #[wasm_bindgen(js_name = evalManyInto)]
            pub fn eval_many_into(
                &self,
                #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] ts: &JsValue,
                #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: &JsValue,
            ) -> Result<(), Error> {
                many_into(&self.inner, false, ts, out)
            }

            /// `derivMany(ts)` written into `out`, like `evalManyInto`.
            #[wasm_bindgen(js_name = derivManyInto)]
            pub fn deriv_many_into(
                &self,
                #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] ts: &JsValue,
                #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: &JsValue,
            ) -> Result<(), Error> {
                many_into(&self.inner, true, ts, out)
            }

            /// `samples.points` = the points at `samples.ts` (a [`Samples`] of this curve's
            /// `dim`), computed in the module's memory with no copy in or out: the fastest
            /// batch evaluation, bit for bit `evalMany(samples.ts)`. Throws `RangeError`
            /// naming the first non-finite entry of `samples.ts`, or if `samples.dim` is not
            /// the curve's; `samples.points` is then unchanged.
            #[wasm_bindgen(js_name = evalSamples)]
            pub fn eval_samples(&self, samples: &mut Samples) -> Result<(), Error> {
                eval_samples(&self.inner, false, samples)
            }

            /// `samples.points` = the first derivatives at `samples.ts`, like `evalSamples`.
            #[wasm_bindgen(js_name = derivSamples)]
            pub fn deriv_samples(&self, samples: &mut Samples) -> Result<(), Error> {
                eval_samples(&self.inner, true, samples)
            }

            /// The equivalent Bézier control points `V = P·M` (paper eq. 6 and 14 for the sextic
            /// families), as `Float64Array((degree + 1) * dim)`.
            #[wasm_bindgen(js_name = toBezier)]
            pub fn to_bezier(&self) -> Float64Array {
                self.inner.to_bezier()
            }

            /// The paper's geometric drawing method: the whole de Casteljau triangle on the
            /// Bézier polygon at `t`, level by level, flat. Level 0 is `V` (`n + 1` points),
            /// level `k` holds the `n + 1 − k` points
            /// `Vᵢᵏ = (1 − t) Vᵢᵏ⁻¹ + t Vᵢ₊₁ᵏ⁻¹`, and the last point (level `n`) is the curve
            /// point `p(t)`: `(n + 1)(n + 2)/2` points, 28 for a sextic curve. Throws
            /// `RangeError` for a non-finite `t`.
            pub fn construction(&self, t: f64) -> Result<Float64Array, Error> {
                self.inner.construction(t)
            }

            /// `bbox()` (scripts/glue.js): the box into the scratch buffer; returns `dim`.
            #[wasm_bindgen(js_name = "__bbox", skip_typescript)]
            pub fn bbox_raw(&self) -> usize {
                self.inner.bbox_raw()
            }

            /// `project(q, tol)` (scripts/glue.js): `q` as its length and first three entries,
            /// `tol` as a number ([`crate::geometry::Tol`]).
            #[wasm_bindgen(js_name = "__project", skip_typescript)]
            pub fn project_raw(
                &self,
                len: f64,
                x: f64,
                y: f64,
                z: f64,
                tol: f64,
                tol_kind: u32,
            ) -> Result<usize, Error> {
                self.inner.project_raw([len, x, y, z], crate::geometry::Tol(tol, tol_kind))
            }

            /// `intersectLine(a, b)` (scripts/glue.js): each point as its length and first
            /// two entries.
            #[wasm_bindgen(js_name = "__intersectLine", skip_typescript)]
            pub fn intersect_line_raw(
                &self,
                la: f64,
                ax: f64,
                ay: f64,
                lb: f64,
                bx: f64,
                by: f64,
            ) -> Result<usize, Error> {
                self.inner
                    .intersect_line_raw([la, ax, ay, 0.0], [lb, bx, by, 0.0])
            }

            /// The parameters in `(0, 1)` where the derivative of a coordinate vanishes (the
            /// candidates of the box's faces), ascending, as `Float64Array`.
            pub fn extrema(&self) -> Float64Array {
                self.inner.extrema()
            }

            /// `length(tol)` (scripts/glue.js), `tol` as a number ([`crate::geometry::Tol`]).
            #[wasm_bindgen(js_name = "__length", skip_typescript)]
            pub fn length(&self, tol: f64, tol_kind: u32) -> Result<f64, Error> {
                self.inner.length(None, crate::geometry::Tol(tol, tol_kind))
            }

            /// `lengthRange(t0, t1, tol)` (scripts/glue.js).
            #[wasm_bindgen(js_name = "__lengthRange", skip_typescript)]
            pub fn length_range(&self, t0: f64, t1: f64, tol: f64, tol_kind: u32) -> Result<f64, Error> {
                self.inner.length(Some((t0, t1)), crate::geometry::Tol(tol, tol_kind))
            }

            /// `tAtLength(s, tol)` (scripts/glue.js).
            #[wasm_bindgen(js_name = "__tAtLength", skip_typescript)]
            pub fn t_at_length(&self, s: f64, tol: f64, tol_kind: u32) -> Result<f64, Error> {
                self.inner.t_at_length(s, crate::geometry::Tol(tol, tol_kind))
            }

            /// The signed area between the curve and its chord from `p(1)` back to `p(0)`
            /// (positive counter-clockwise; exact from the Bézier polygon, Green's theorem).
            /// 2D only: throws `TypeError` for a 3D curve.
            pub fn area(&self) -> Result<f64, Error> {
                self.inner.area()
            }

            /// The curvature at `t`: signed `(x′y″ − y′x″) / |p′|³` in 2D (positive turning
            /// left), `|p′ × p″| / |p′|³` in 3D. Throws `RangeError` for a non-finite `t`.
            pub fn curvature(&self, t: f64) -> Result<f64, Error> {
                self.inner.curvature(t)
            }

            /// The parameters in `(0, 1)` where the curvature changes sign, ascending. 2D
            /// only: throws `TypeError` for a 3D curve.
            pub fn inflections(&self) -> Result<Float64Array, Error> {
                self.inner.inflections()
            }

            /// The intersections with `other` (any curve of this package, any family and
            /// degree): `Float64Array [t0, u0, t1, u1, …]` with `this.eval(tₖ) = other.eval(uₖ)`,
            /// each point within `tol` on both curves (default `1e-9`). 2D only: throws
            /// `TypeError` if either curve is 3D, `other` is not a curve or has been freed.
            pub fn intersect(
                &self,
                #[wasm_bindgen(unchecked_param_type = "AlphaCurve | BetaCurve | Curve")]
                other: &JsValue,
                #[wasm_bindgen(unchecked_optional_param_type = "number")] tol: JsValue,
            ) -> Result<Float64Array, Error> {
                self.inner.intersect(other, tol)
            }

            /// The self-intersections: `Float64Array [t0, u0, …]` with `tₖ < uₖ` and
            /// `eval(tₖ) = eval(uₖ)` within `tol` (default `1e-9`). 2D only.
            #[wasm_bindgen(js_name = selfIntersections)]
            pub fn self_intersections(&self, #[wasm_bindgen(unchecked_optional_param_type = "number")] tol: JsValue) -> Result<Float64Array, Error> {
                self.inner.self_intersections(tol)
            }

            /// The control points, flat, as given to the constructor (or produced by `split`).
            #[wasm_bindgen(getter)]
            pub fn points(&self) -> Float64Array {
                self.inner.points()
            }

            /// The curve as a plain object `{family, parameter, points}`: the family name, the
            /// shape parameter (only for `"alpha"` and `"beta"`) and the control points as
            /// arrays `[x, y]` or `[x, y, z]` — the JSON shape of the Rust crate's `serde`
            /// feature. `JSON.stringify(curve)` calls it; `fromJSON` reads it back.
            #[wasm_bindgen(js_name = toJSON, unchecked_return_type = "CurveJSON")]
            pub fn to_json(&self) -> Result<JsValue, Error> {
                to_json(&self.inner)
            }

            /// The dimension of the points: 2 or 3.
            #[wasm_bindgen(getter)]
            pub fn dim(&self) -> usize {
                self.inner.dim()
            }

            /// The polynomial degree `n` (the number of control points minus one).
            #[wasm_bindgen(getter)]
            pub fn degree(&self) -> usize {
                self.inner.degree()
            }
        }
    };
}

/// The export methods every curve class shares (`export.rs`).
macro_rules! export_methods {
    ($class:ident) => {
        #[wasm_bindgen]
        impl $class {
            /// A polyline from `p(0)` to `p(1)` within Hausdorff distance `tol` of the curve,
            /// its points flat (`dim` numbers each). Throws `RangeError` if `tol` is not a
            /// finite number `> 0` or would need more than 2²⁴ numbers.
            pub fn flatten(&self, tol: f64) -> Result<Float64Array, Error> {
                self.inner.flatten(tol)
            }

            /// Cubic Bézier pieces within Hausdorff distance `tol` of the curve, G1 where it is
            /// smooth: flat, 4 control points per piece (`4 · dim` numbers; each piece starts
            /// where the previous ends). Throws `RangeError` for a bad `tol`.
            #[wasm_bindgen(js_name = toCubics)]
            pub fn to_cubics(&self, tol: f64) -> Result<Float64Array, Error> {
                self.inner.to_cubics(tol)
            }

            /// The SVG path data of `toCubics(tol)`: `"M x0 y0 C x1 y1 x2 y2 x3 y3 …"`, usable
            /// as `<path d>` and `new Path2D(d)`; coordinates rounded to `digits` decimals (an
            /// integer 0..=15; default: the shortest text that reads back as the exact number).
            /// 2D only: throws `TypeError` for a 3D curve, `RangeError` for bad `tol`/`digits`.
            #[wasm_bindgen(js_name = toSVGPath)]
            pub fn to_svg_path(
                &self,
                tol: f64,
                digits: Option<f64>,
            ) -> Result<js_sys::JsString, Error> {
                self.inner.to_svg_path(tol, digits)
            }
        }
    };
}

/// The sextic classes of the paper, which differ only in the family and parameter name.
macro_rules! sextic_class {
    (
        $class:ident, $variant:ident, $param:ident, $set:ident,
        class: [$($class_doc:literal),*], ctor: [$($ctor_doc:literal),*],
        get: $get_doc:literal, set: [$($set_doc:literal),*], split: $split_ty:literal
    ) => {
        $(#[doc = $class_doc])*
        #[wasm_bindgen]
        #[derive(Clone, Debug)]
        pub struct $class {
            pub(crate) inner: Shape,
        }

        #[wasm_bindgen]
        impl $class {
            $(#[doc = $ctor_doc])*
            #[wasm_bindgen(constructor)]
            pub fn new(
                #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] points: &JsValue,
                $param: f64,
            ) -> Result<$class, Error> {
                let points = &numbers("points", points)?;
                let inner = Shape::new(Family::$variant($param), 6, points)?;
                Ok($class { inner })
            }

            #[doc = $get_doc]
            #[wasm_bindgen(getter)]
            pub fn $param(&self) -> f64 {
                self.inner.family().parameter().unwrap_or(f64::NAN)
            }

            $(#[doc = $set_doc])*
            #[wasm_bindgen(setter)]
            pub fn $set(&mut self, value: f64) -> Result<(), Error> {
                self.inner = self.inner.with_parameter(value)?;
                Ok(())
            }

            /// The curve described by `json`, a `{family, parameter, points}` object as
            /// `toJSON` returns it, or its JSON text (parsed with `JSON.parse`). Validated like
            /// the constructor: `family` must be the class's, `points` 7 arrays of 2 or 3
            /// numbers (all of one length), the parameter in its admissible interval, every
            /// coordinate finite; no other fields. Throws `TypeError` (a field of the wrong
            /// type, missing or unknown) or `RangeError` (a wrong value or length) naming the
            /// field, or the `SyntaxError` of `JSON.parse`.
            #[wasm_bindgen(js_name = fromJSON)]
            pub fn from_json(
                #[wasm_bindgen(unchecked_param_type = "CurveJSON | string")] json: &JsValue,
            ) -> Result<$class, Error> {
                let inner = from_json(json, Some((stringify!($class), Family::$variant(0.0))))?;
                Ok($class { inner })
            }

            /// Subdivides at `t` into `[left, right]`, two curves of the same class and
            /// parameter that trace `p` on `[0, t]` and `[t, 1]` (the outer edges of the de
            /// Casteljau triangle, converted back to this basis). Throws `RangeError` for a
            /// non-finite `t`.
            #[wasm_bindgen(unchecked_return_type = $split_ty)]
            pub fn split(&self, t: f64) -> Result<Array, Error> {
                self.inner.split(t, |inner| $class { inner }.into())
            }
        }

        curve_methods!($class);
        export_methods!($class);
    };
}

sextic_class!(
    AlphaCurve, Alpha, alpha, set_alpha,
    class: [
        "The paper's sextic α-B curve `p(t) = Σᵢ₌₀⁶ Pᵢ bᵢ(t)` (Tu & Yan 2022, eq. 2), with the",
        "α-B basis `bᵢ = (1 − α) Wᵢ + α Sᵢ` (Definition 1): Wang-Ball at `α = 0`, Said-Ball",
        "at `α = 1`."
    ],
    ctor: [
        "A curve from 7 control points, flat: `points.length` is 14 (2D, `[x0, y0, x1, …]`)",
        "or 21 (3D), all finite; `alpha` must lie in the admissible interval `(−2/3, 1]`",
        "(the paper uses `[0, 1]`). Throws `RangeError` naming the argument otherwise."
    ],
    get: "The shape parameter `α`.",
    set: [
        "Sets `α` (the control points stay, the curve changes). Throws `RangeError` if `α` is",
        "outside `(−2/3, 1]` or not finite; the curve is then unchanged."
    ],
    split: "[AlphaCurve, AlphaCurve]"
);

sextic_class!(
    BetaCurve, Beta, beta, set_beta,
    class: [
        "The paper's sextic β-B curve `q(t) = Σᵢ₌₀⁶ Qᵢ cᵢ(t)` (Tu & Yan 2022, eq. 10), with",
        "the β-B basis `cᵢ = (1 − β) Sᵢ + β Bᵢ` (Definition 3): Said-Ball at `β = 0`, Bézier",
        "at `β = 1`."
    ],
    ctor: [
        "A curve from 7 control points, flat: `points.length` is 14 (2D, `[x0, y0, x1, …]`)",
        "or 21 (3D), all finite; `beta` must lie in the admissible interval `(−2, 1]` (the",
        "paper uses `[0, 1]`). Throws `RangeError` naming the argument otherwise."
    ],
    get: "The shape parameter `β`.",
    set: [
        "Sets `β` (the control points stay, the curve changes). Throws `RangeError` if `β` is",
        "outside `(−2, 1]` or not finite; the curve is then unchanged."
    ],
    split: "[BetaCurve, BetaCurve]"
);

/// A curve `Σᵢ₌₀ⁿ Pᵢ fᵢ(t)` of any degree `1 ≤ n ≤ 24` in any basis family: `"bernstein"`
/// (Bézier), `"said-ball"`, `"wang-ball"`, `"alpha"` (`(1 − α) W + α S`) or `"beta"`
/// (`(1 − β) S + β B`).
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct Curve {
    pub(crate) inner: Shape,
}

#[wasm_bindgen]
impl Curve {
    /// A curve of `degree` (an integer 1..=24) in `family` from `degree + 1` control points,
    /// flat: `points.length` is `2 (degree + 1)` (2D) or `3 (degree + 1)` (3D), all finite.
    /// `parameter` is required for `"alpha"` and `"beta"` (see `admissibleInterval`) and must
    /// be omitted for the classic families. Throws `RangeError` (bad length, degree, value,
    /// unknown family) or `TypeError` (family not a string, parameter missing or superfluous).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
        degree: f64,
        #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] points: &JsValue,
        parameter: Option<f64>,
    ) -> Result<Curve, Error> {
        let n = degree_arg(degree)?;
        let points = &numbers("points", points)?;
        let family = family_arg(&family, n, parameter)?;
        let inner = Shape::new(family, n, points)?;
        Ok(Curve { inner })
    }

    /// The curve described by `json`, a `{family, parameter, points}` object as `toJSON`
    /// returns it, or its JSON text (parsed with `JSON.parse`). Validated like the
    /// constructor: a known `family`, `parameter` exactly for `"alpha"` and `"beta"` (in its
    /// admissible interval), `points` 2..=25 arrays of 2 or 3 numbers (all of one length, all
    /// finite; the degree is their number minus one); no other fields. Throws `TypeError` (a
    /// field of the wrong type, missing or unknown) or `RangeError` (a wrong value or length)
    /// naming the field, or the `SyntaxError` of `JSON.parse`.
    #[wasm_bindgen(js_name = fromJSON)]
    pub fn from_json(
        #[wasm_bindgen(unchecked_param_type = "CurveJSON | string")] json: &JsValue,
    ) -> Result<Curve, Error> {
        let inner = from_json(json, None)?;
        Ok(Curve { inner })
    }

    fn core_family(&self) -> Family {
        self.inner.family()
    }

    /// The family name: `"bernstein"`, `"said-ball"`, `"wang-ball"`, `"alpha"` or `"beta"`.
    #[wasm_bindgen(getter, unchecked_return_type = "Family")]
    pub fn family(&self) -> String {
        self.core_family().name().to_string()
    }

    /// The shape parameter (`α` or `β`), or `undefined` for a classic family.
    #[wasm_bindgen(getter)]
    pub fn parameter(&self) -> Option<f64> {
        self.core_family().parameter()
    }

    /// Sets the shape parameter (the control points stay, the curve changes). Throws
    /// `RangeError` if it is outside the admissible interval of the family and degree, and
    /// `TypeError` for a classic family; the curve is then unchanged.
    #[wasm_bindgen(setter)]
    pub fn set_parameter(&mut self, value: f64) -> Result<(), Error> {
        let family = self.core_family();
        if family.parameter().is_none() {
            return Err(Error::NoParameter(family.name()));
        }
        self.inner = self.inner.with_parameter(value)?;
        Ok(())
    }

    /// Subdivides at `t` into `[left, right]`, two curves of the same family, degree and
    /// parameter that trace the curve on `[0, t]` and `[t, 1]`. Throws `RangeError` for a
    /// non-finite `t`.
    #[wasm_bindgen(unchecked_return_type = "[Curve, Curve]")]
    pub fn split(&self, t: f64) -> Result<Array, Error> {
        self.inner.split(t, |inner| Curve { inner }.into())
    }
}

curve_methods!(Curve);
export_methods!(Curve);
