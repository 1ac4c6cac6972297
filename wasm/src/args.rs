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
    check_finite_at(name, values, 0)
}

/// Every entry of `values` is finite; the error names the first bad one as
/// `name[offset + index]`. Blocks of 256 are tested branch-free (a fold that vectorises: about
/// 0.1 ns a number in wasm), the position searched only in a block that fails.
pub(crate) fn check_finite_at(
    name: &'static str,
    values: &[f64],
    offset: usize,
) -> Result<(), Error> {
    for (b, block) in values.chunks(256).enumerate() {
        if block.iter().fold(true, |ok, v| ok & v.is_finite()) {
            continue;
        }
        let i = block.iter().position(|v| !v.is_finite()).unwrap_or(0);
        return Err(ballcurve::Error::NonFinite {
            name,
            index: offset + 256 * b + i,
        }
        .into());
    }
    Ok(())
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

#[wasm_bindgen::prelude::wasm_bindgen]
extern "C" {
    /// `Float64Array.from(v)`, with JavaScript exceptions caught. Converting a caller's array
    /// can run code that throws (a `Symbol` or `BigInt` element, a throwing `valueOf`, a
    /// detached buffer). Such an exception must never unwind through Rust frames: it would
    /// skip restoring the wasm stack pointer and releasing `RefCell` borrows, and after a
    /// few hundred of them the module traps (`RuntimeError: memory access out of bounds`).
    #[wasm_bindgen(catch, js_namespace = Float64Array, js_name = from)]
    pub(crate) fn float64_array_from(v: &JsValue) -> Result<Float64Array, JsValue>;
}

/// The numbers of a `Float64Array` or of a plain array (converted as by
/// `Float64Array.from(v)`, so non-numbers become NaN and are refused later as non-finite;
/// an array whose conversion throws, e.g. with a `Symbol` element or a detached buffer, is
/// refused with the `TypeError` of a wrong argument type).
pub(crate) fn numbers(name: &'static str, v: &JsValue) -> Result<Vec<f64>, Error> {
    if v.dyn_ref::<Float64Array>().is_none() && !Array::is_array(v) {
        return Err(Error::ArrayType(name));
    }
    match float64_array_from(v) {
        // A fresh array of our own: copying it out cannot throw.
        Ok(a) => Ok(a.to_vec()),
        Err(_) => Err(Error::ArrayType(name)),
    }
}
