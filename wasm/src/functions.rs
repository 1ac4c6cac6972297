//! Basis functions, conversion matrices and the geometric meaning of the shape parameters.

use ballcurve::basis::{self, MAX_POINTS};
use ballcurve::glam::DVec3;
use ballcurve::Family;
use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use crate::args::{check_t, degree_arg, family_arg, numbers};
use crate::error::Error;
use crate::flat::{point_flat, points_arg};

/// The seven α-B basis functions at `t` (paper Definition 1, eq. 1, SPEC errata applied),
/// `bᵢ(t) = (1 − α) Wᵢ(t) + α Sᵢ(t)`, as `Float64Array(7)`; e.g.
/// `b₀ = (1 − 2αt + αt²)(1 − t)²`, `b₃ = (8 + 12α) t³ (1 − t)³`.
///
/// `alpha` must lie in `(−2/3, 1]`, `t` must be finite (outside `[0, 1]` the polynomials are
/// extrapolated); otherwise throws `RangeError`.
#[wasm_bindgen(js_name = alphaBasis)]
pub fn alpha_basis(alpha: f64, t: f64) -> Result<Float64Array, Error> {
    values(Family::Alpha(alpha), 6, t, false)
}

/// The seven β-B basis functions at `t` (paper Definition 3, eq. 9),
/// `cᵢ(t) = (1 − β) Sᵢ(t) + β Bᵢ(t)`, as `Float64Array(7)`; e.g.
/// `c₀ = (1 − 2βt + βt²)(1 − t)⁴`, `c₃ = 20 t³ (1 − t)³`.
///
/// `beta` must lie in `(−2, 1]`, `t` must be finite; otherwise throws `RangeError`.
#[wasm_bindgen(js_name = betaBasis)]
pub fn beta_basis(beta: f64, t: f64) -> Result<Float64Array, Error> {
    values(Family::Beta(beta), 6, t, false)
}

/// The paper's conversion matrix `M(α)` (eq. 3) to the sextic Bernstein basis, row-major as
/// `Float64Array(49)`: entry `7i + j` is the coefficient of `Bⱼ` in `bᵢ` (`b = M·B`, so the
/// Bézier points are `V = P·M`). Throws `RangeError` unless `alpha ∈ (−2/3, 1]`.
#[wasm_bindgen(js_name = alphaMatrix)]
pub fn alpha_matrix(alpha: f64) -> Result<Float64Array, Error> {
    matrix(Family::Alpha(alpha), 6)
}

/// The paper's conversion matrix `N(β)` (eq. 11) to the sextic Bernstein basis, row-major as
/// `Float64Array(49)`: entry `7i + j` is the coefficient of `Bⱼ` in `cᵢ`. Throws `RangeError`
/// unless `beta ∈ (−2, 1]`.
#[wasm_bindgen(js_name = betaMatrix)]
pub fn beta_matrix(beta: f64) -> Result<Float64Array, Error> {
    matrix(Family::Beta(beta), 6)
}

/// The `n + 1` basis functions of `family` (validated for degree `n`) or, with `derivative`,
/// their first derivatives, at `t`: the body of `basis`, `basisDeriv`, `alphaBasis`,
/// `betaBasis` (the sextic classes' bases are the families at degree 6, bit for bit).
#[inline(never)]
fn values(family: Family, n: usize, t: f64, derivative: bool) -> Result<Float64Array, Error> {
    check_t(t)?;
    let mut out = [0.0; MAX_POINTS];
    let out = out.get_mut(..=n).ok_or(Error::Degree(n as f64))?;
    if derivative {
        basis::deriv(family, n, t, out)?;
    } else {
        basis::eval(family, n, t, out)?;
    }
    Ok(Float64Array::from(&*out))
}

/// The conversion matrix of `family` at degree `n`, row-major: the body of `basisMatrix`,
/// `alphaMatrix`, `betaMatrix`.
#[inline(never)]
fn matrix(family: Family, n: usize) -> Result<Float64Array, Error> {
    let mut out = [0.0; MAX_POINTS * MAX_POINTS];
    let out = out
        .get_mut(..(n + 1) * (n + 1))
        .ok_or(Error::Degree(n as f64))?;
    basis::bernstein_matrix(family, n, out)?;
    Ok(Float64Array::from(&*out))
}

/// The `degree + 1` basis functions of `family` at `t`, as `Float64Array(degree + 1)`:
/// Bernstein `C(n,i) tⁱ (1−t)ⁿ⁻ⁱ`, Said-Ball, Wang-Ball, or the blends
/// `"alpha"`: `(1 − α) W + α S`, `"beta"`: `(1 − β) S + β B`.
///
/// `degree` is an integer 1..=24; `parameter` is required for `"alpha"`/`"beta"` (within
/// `admissibleInterval(family, degree)`) and must be omitted otherwise; `t` must be finite.
/// Throws `RangeError`/`TypeError` naming the argument otherwise.
#[wasm_bindgen]
pub fn basis(
    #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
    degree: f64,
    t: f64,
    parameter: Option<f64>,
) -> Result<Float64Array, Error> {
    let n = degree_arg(degree)?;
    values(family_arg(&family, n, parameter)?, n, t, false)
}

/// The first derivatives `fᵢ'(t)` of the `degree + 1` basis functions of `family`, as
/// `Float64Array(degree + 1)`; arguments as for `basis`.
#[wasm_bindgen(js_name = basisDeriv)]
pub fn basis_deriv(
    #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
    degree: f64,
    t: f64,
    parameter: Option<f64>,
) -> Result<Float64Array, Error> {
    let n = degree_arg(degree)?;
    values(family_arg(&family, n, parameter)?, n, t, true)
}

/// The conversion matrix of `family` at `degree` to the Bernstein basis, row-major as
/// `Float64Array((degree + 1)²)`: entry `(degree + 1) i + j` is the coefficient of `Bⱼ` in
/// basis function `i`. For degree 6 this is `M(α)` (`"alpha"`) or `N(β)` (`"beta"`).
/// Arguments as for `basis`.
#[wasm_bindgen(js_name = basisMatrix)]
pub fn basis_matrix(
    #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
    degree: f64,
    parameter: Option<f64>,
) -> Result<Float64Array, Error> {
    let n = degree_arg(degree)?;
    matrix(family_arg(&family, n, parameter)?, n)
}

/// Seven control points (2D ones with `z = 0`) and their dimension.
fn sextic_arg(points: &JsValue) -> Result<([DVec3; 7], usize), Error> {
    let (p, dim) = points_arg("points", 7, &numbers("points", points)?)?;
    let mut seven = [DVec3::ZERO; 7];
    seven.copy_from_slice(&p[..7]);
    Ok((seven, dim))
}

/// The geometric meaning of `α` for 7 control points (paper §2.3, Figure 1): the Bézier points
/// `v1 = P₀ + (1 + α)/3 (P₁ − P₀)`, `v5 = P₆ + (1 + α)/3 (P₅ − P₆)`, the midpoints
/// `q1 = (P₀ + P₆)/2`, `q2 = (P₁ + P₅)/2`, and
/// `v3 = P₃ + (2 − 2α)/5 (q1 − P₃) + (1 − α)/5 (q2 − P₃)`; each a `Float64Array(dim)`.
/// `ratio` is `[1 + α, 2 − α]`, the ratio in which `v1` divides `P₀P₁`.
///
/// `points` as for `new AlphaCurve`; throws `RangeError` for a bad length, a non-finite value or
/// `alpha ∉ (−2/3, 1]`.
#[wasm_bindgen(js_name = alphaGeometry, unchecked_return_type = "AlphaGeometry")]
pub fn alpha_geometry(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] points: &JsValue,
    alpha: f64,
) -> Result<JsValue, Error> {
    let (points, dim) = sextic_arg(points)?;
    Family::Alpha(alpha).validate(6)?;
    let g = ballcurve::construction::alpha_geometry(&points, alpha);
    points_object(
        &["v1", "v3", "v5", "q1", "q2"],
        &[g.v1, g.v3, g.v5, g.q1, g.q2],
        dim,
        g.ratio,
    )
}

/// The geometric meaning of `β` for 7 control points (paper §3.3, Figure 4): the Bézier points
/// `v1 = Q₀ + (2 + β)/3 (Q₁ − Q₀)`, `v5 = Q₆ + (2 + β)/3 (Q₅ − Q₆)`,
/// `v2 = Q₁ + (1 − β)/15 (Q₀ − Q₁) + (10 + 5β)/15 (Q₂ − Q₁)` and its mirror image `v4`; each a
/// `Float64Array(dim)`. `ratio` is `[2 + β, 1 − β]`, the ratio in which `v1` divides `Q₀Q₁`.
///
/// `points` as for `new BetaCurve`; throws `RangeError` for a bad length, a non-finite value or
/// `beta ∉ (−2, 1]`.
#[wasm_bindgen(js_name = betaGeometry, unchecked_return_type = "BetaGeometry")]
pub fn beta_geometry(
    #[wasm_bindgen(unchecked_param_type = "Float64Array | number[]")] points: &JsValue,
    beta: f64,
) -> Result<JsValue, Error> {
    let (points, dim) = sextic_arg(points)?;
    Family::Beta(beta).validate(6)?;
    let g = ballcurve::construction::beta_geometry(&points, beta);
    points_object(
        &["v1", "v2", "v4", "v5"],
        &[g.v1, g.v2, g.v4, g.v5],
        dim,
        g.ratio,
    )
}

/// The object `{ keys[i]: Float64Array(dim) of pts[i], …, ratio: Float64Array([r.0, r.1]) }`
/// of a geometric construction (shared by `alphaGeometry` and `betaGeometry`).
#[inline(never)]
fn points_object(
    keys: &[&str],
    pts: &[DVec3],
    dim: usize,
    ratio: (f64, f64),
) -> Result<JsValue, Error> {
    let o = js_sys::Object::new();
    let set = |key: &str, value: JsValue| {
        js_sys::Reflect::set(&o, &JsValue::from_str(key), &value).map_err(Error::Js)
    };
    for (key, p) in keys.iter().zip(pts) {
        set(key, point_flat(*p, dim).into())?;
    }
    set("ratio", Float64Array::from(&[ratio.0, ratio.1][..]).into())?;
    Ok(o.into())
}
