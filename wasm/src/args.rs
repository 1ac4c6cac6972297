//! Validation of JavaScript arguments: family names, degrees, parameters `t`, flat coordinate
//! arrays.

use ballcurve::basis::{MAX_DEGREE, MIN_DEGREE};
use ballcurve::Family;
use js_sys::{Array, Float64Array};
use wasm_bindgen::{JsCast, JsValue};

use crate::error::Error;

/// The families by their JavaScript names ([`Family::name`]); the parameters are placeholders.
pub(crate) const FAMILIES: [Family; 5] = [
    Family::Bernstein,
    Family::SaidBall,
    Family::WangBall,
    Family::Alpha(0.0),
    Family::Beta(0.0),
];

/// The family named by `v` (a string), with a placeholder parameter.
pub(crate) fn family_kind(v: &JsValue) -> Result<Family, Error> {
    let s = v.as_string().ok_or(Error::FamilyType)?;
    match FAMILIES.iter().find(|f| f.name() == s) {
        Some(f) => Ok(*f),
        None => Err(Error::UnknownFamily(s)),
    }
}

/// The family named by `v` with its shape parameter: `"alpha"` and `"beta"` need one,
/// the classic families take none. The parameter itself is validated by the core.
pub(crate) fn family_arg(
    v: &JsValue,
    degree: usize,
    parameter: Option<f64>,
) -> Result<Family, Error> {
    let kind = family_kind(v)?;
    match (kind.parameter(), parameter) {
        (None, None) => Ok(kind),
        (Some(_), Some(p)) => Ok(kind.with_parameter(p)),
        (Some(_), None) => Err(Error::MissingParameter {
            family: kind.name(),
            degree,
        }),
        (None, Some(_)) => Err(Error::NoParameter(kind.name())),
    }
}

/// A degree: an integer in `1..=24`.
pub(crate) fn degree_arg(d: f64) -> Result<usize, Error> {
    if d.fract() == 0.0 && (MIN_DEGREE as f64..=MAX_DEGREE as f64).contains(&d) {
        Ok(d as usize)
    } else {
        Err(Error::Degree(d))
    }
}

/// A curve parameter `t`: any finite number (outside `[0, 1]` the curve is extrapolated).
pub(crate) fn check_t(t: f64) -> Result<(), Error> {
    if t.is_finite() {
        Ok(())
    } else {
        Err(ballcurve::Error::Range {
            name: "t",
            value: t,
            allowed: "a finite number",
        }
        .into())
    }
}

/// Every entry of `values` is finite.
pub(crate) fn check_finite(name: &'static str, values: &[f64]) -> Result<(), Error> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(index) => Err(ballcurve::Error::NonFinite { name, index }.into()),
    }
}

/// The dimension of a flat array of `count` points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Space {
    /// `[x0, y0, x1, y1, …]`.
    D2,
    /// `[x0, y0, z0, x1, …]`.
    D3,
}

/// The dimension of `flat` as `count` points; checks that all coordinates are finite.
pub(crate) fn space_of(name: &'static str, count: usize, flat: &[f64]) -> Result<Space, Error> {
    let space = if flat.len() == 2 * count {
        Space::D2
    } else if flat.len() == 3 * count {
        Space::D3
    } else {
        return Err(Error::Dimension {
            name,
            count,
            actual: flat.len(),
        });
    };
    check_finite(name, flat)?;
    Ok(space)
}

/// The numbers of a `Float64Array` or of a plain array (converted as by `new Float64Array(v)`,
/// so non-numbers become NaN and are refused later as non-finite).
pub(crate) fn numbers(name: &'static str, v: &JsValue) -> Result<Vec<f64>, Error> {
    if let Some(a) = v.dyn_ref::<Float64Array>() {
        Ok(a.to_vec())
    } else if Array::is_array(v) {
        Ok(Float64Array::new(v).to_vec())
    } else {
        Err(Error::ArrayType(name))
    }
}
