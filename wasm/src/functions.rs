//! Basis functions, conversion matrices and the geometric meaning of the shape parameters.

use ballcurve::basis::{self, AlphaBasis, BetaBasis};
use ballcurve::glam::{DVec2, DVec3};
use ballcurve::{AlphaCurve, BetaCurve};
use wasm_bindgen::prelude::*;

use crate::args::{check_t, degree_arg, family_arg, numbers, space_of, Space};
use crate::error::Error;
use crate::flat::{read_sextic, to_flat, Flat};
use crate::object::{f64_array, object};

/// The seven α-B basis functions at `t` (paper Definition 1, eq. 1, SPEC errata applied),
/// `bᵢ(t) = (1 − α) Wᵢ(t) + α Sᵢ(t)`, as `Float64Array(7)`; e.g.
/// `b₀ = (1 − 2αt + αt²)(1 − t)²`, `b₃ = (8 + 12α) t³ (1 − t)³`.
///
/// `alpha` must lie in `(−2/3, 1]`, `t` must be finite (outside `[0, 1]` the polynomials are
/// extrapolated); otherwise throws `RangeError`.
#[wasm_bindgen(js_name = alphaBasis)]
pub fn alpha_basis(alpha: f64, t: f64) -> Result<Vec<f64>, Error> {
    check_t(t)?;
    Ok(AlphaBasis::new(alpha)?.eval(t).to_vec())
}

/// The seven β-B basis functions at `t` (paper Definition 3, eq. 9),
/// `cᵢ(t) = (1 − β) Sᵢ(t) + β Bᵢ(t)`, as `Float64Array(7)`; e.g.
/// `c₀ = (1 − 2βt + βt²)(1 − t)⁴`, `c₃ = 20 t³ (1 − t)³`.
///
/// `beta` must lie in `(−2, 1]`, `t` must be finite; otherwise throws `RangeError`.
#[wasm_bindgen(js_name = betaBasis)]
pub fn beta_basis(beta: f64, t: f64) -> Result<Vec<f64>, Error> {
    check_t(t)?;
    Ok(BetaBasis::new(beta)?.eval(t).to_vec())
}

/// The paper's conversion matrix `M(α)` (eq. 3) to the sextic Bernstein basis, row-major as
/// `Float64Array(49)`: entry `7i + j` is the coefficient of `Bⱼ` in `bᵢ` (`b = M·B`, so the
/// Bézier points are `V = P·M`). Throws `RangeError` unless `alpha ∈ (−2/3, 1]`.
#[wasm_bindgen(js_name = alphaMatrix)]
pub fn alpha_matrix(alpha: f64) -> Result<Vec<f64>, Error> {
    Ok(AlphaBasis::new(alpha)?
        .bernstein_matrix()
        .iter()
        .flatten()
        .copied()
        .collect())
}

/// The paper's conversion matrix `N(β)` (eq. 11) to the sextic Bernstein basis, row-major as
/// `Float64Array(49)`: entry `7i + j` is the coefficient of `Bⱼ` in `cᵢ`. Throws `RangeError`
/// unless `beta ∈ (−2, 1]`.
#[wasm_bindgen(js_name = betaMatrix)]
pub fn beta_matrix(beta: f64) -> Result<Vec<f64>, Error> {
    Ok(BetaBasis::new(beta)?
        .bernstein_matrix()
        .iter()
        .flatten()
        .copied()
        .collect())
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
) -> Result<Vec<f64>, Error> {
    let n = degree_arg(degree)?;
    let family = family_arg(&family, n, parameter)?;
    check_t(t)?;
    let mut out = vec![0.0; n + 1];
    basis::eval(family, n, t, &mut out)?;
    Ok(out)
}

/// The first derivatives `fᵢ'(t)` of the `degree + 1` basis functions of `family`, as
/// `Float64Array(degree + 1)`; arguments as for `basis`.
#[wasm_bindgen(js_name = basisDeriv)]
pub fn basis_deriv(
    #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
    degree: f64,
    t: f64,
    parameter: Option<f64>,
) -> Result<Vec<f64>, Error> {
    let n = degree_arg(degree)?;
    let family = family_arg(&family, n, parameter)?;
    check_t(t)?;
    let mut out = vec![0.0; n + 1];
    basis::deriv(family, n, t, &mut out)?;
    Ok(out)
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
) -> Result<Vec<f64>, Error> {
    let n = degree_arg(degree)?;
    let family = family_arg(&family, n, parameter)?;
    let mut out = vec![0.0; (n + 1) * (n + 1)];
    basis::bernstein_matrix(family, n, &mut out)?;
    Ok(out)
}

fn point<P: Flat>(p: P) -> JsValue {
    f64_array(&to_flat(&[p]))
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
    let points = &numbers("points", points)?;
    match space_of("points", 7, points)? {
        Space::D2 => alpha_geometry_in::<DVec2>(points, alpha),
        Space::D3 => alpha_geometry_in::<DVec3>(points, alpha),
    }
}

fn alpha_geometry_in<P: Flat>(points: &[f64], alpha: f64) -> Result<JsValue, Error> {
    let g = AlphaCurve::<P>::new(read_sextic(points), alpha)?.geometry();
    object(&[
        ("v1", point(g.v1)),
        ("v3", point(g.v3)),
        ("v5", point(g.v5)),
        ("q1", point(g.q1)),
        ("q2", point(g.q2)),
        ("ratio", f64_array(&[g.ratio.0, g.ratio.1])),
    ])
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
    let points = &numbers("points", points)?;
    match space_of("points", 7, points)? {
        Space::D2 => beta_geometry_in::<DVec2>(points, beta),
        Space::D3 => beta_geometry_in::<DVec3>(points, beta),
    }
}

fn beta_geometry_in<P: Flat>(points: &[f64], beta: f64) -> Result<JsValue, Error> {
    let g = BetaCurve::<P>::new(read_sextic(points), beta)?.geometry();
    object(&[
        ("v1", point(g.v1)),
        ("v2", point(g.v2)),
        ("v4", point(g.v4)),
        ("v5", point(g.v5)),
        ("ratio", f64_array(&[g.ratio.0, g.ratio.1])),
    ])
}
