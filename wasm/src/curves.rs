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
            inner: Shape,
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
    inner: Shape,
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
