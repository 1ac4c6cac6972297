//! Arguments of the fitting and spline exports: flat point sequences of any length, their
//! dimension, and name arguments (continuity, energy, end conditions).

use ballcurve::glam::DVec3;
use js_sys::Float64Array;
use wasm_bindgen::JsValue;

use crate::args::{check_finite, degree_arg, family_arg, numbers};
use crate::error::Error;
use crate::flat::read3;

/// The `dim` argument: 2 (default) or 3.
pub(crate) fn dim_arg(dim: Option<f64>) -> Result<usize, Error> {
    match dim {
        None => Ok(2),
        Some(d) if d == 2.0 || d == 3.0 => Ok(d as usize),
        Some(d) => Err(Error::Dim(d)),
    }
}

/// The numbers of `v` (argument `name`) as entries of `stride` numbers, all finite.
pub(crate) fn entries(name: &'static str, v: &JsValue, stride: usize) -> Result<Vec<f64>, Error> {
    let flat = numbers(name, v)?;
    if flat.len() % stride != 0 {
        return Err(Error::Stride {
            name,
            stride,
            actual: flat.len(),
        });
    }
    check_finite(name, &flat)?;
    Ok(flat)
}

/// The points of the flat sequence `v` (argument `name`) in `dim` dimensions.
pub(crate) fn points_seq(name: &'static str, v: &JsValue, dim: usize) -> Result<Vec<DVec3>, Error> {
    Ok(entries(name, v, dim)?
        .chunks_exact(dim)
        .map(read3)
        .collect())
}

/// The first `dim` coordinates of every point, flat, as a new `Float64Array` (any count).
pub(crate) fn flat_seq(pts: impl IntoIterator<Item = DVec3>, dim: usize) -> Float64Array {
    let mut out = Vec::new();
    for p in pts {
        out.extend_from_slice(&p.to_array()[..dim]);
    }
    Float64Array::from(&out[..])
}

/// The index of `v` in `allowed` (argument `name`); `undefined` is `default`.
pub(crate) fn choice(
    name: &'static str,
    v: &JsValue,
    allowed: &'static [&'static str],
    default: usize,
) -> Result<usize, Error> {
    if v.is_undefined() {
        return Ok(default);
    }
    let s = v.as_string().ok_or(Error::Choice {
        name,
        value: None,
        allowed,
    })?;
    allowed.iter().position(|a| *a == s).ok_or(Error::Choice {
        name,
        value: Some(s),
        allowed,
    })
}

/// An index below `len` (argument `index`).
pub(crate) fn index_arg(i: f64, len: usize) -> Result<usize, Error> {
    if i.fract() == 0.0 && i >= 0.0 && i < len as f64 {
        Ok(i as usize)
    } else {
        Err(ballcurve::Error::Range {
            name: "index",
            value: i,
            allowed: "an integer segment index below segmentCount",
        }
        .into())
    }
}

/// The arguments `data, family, degree, …, parameter, dim` of `fitCurve`, `fitSpline` and
/// `Spline.interpolate`: the points, the family with its parameter, the degree, the dimension.
pub(crate) struct Sequence {
    pub(crate) data: Vec<DVec3>,
    pub(crate) family: ballcurve::Family,
    pub(crate) n: usize,
    pub(crate) dim: usize,
}

impl Sequence {
    pub(crate) fn new(
        data: &JsValue,
        family: &JsValue,
        degree: f64,
        parameter: Option<f64>,
        dim: Option<f64>,
    ) -> Result<Sequence, Error> {
        let n = degree_arg(degree)?;
        let family = family_arg(family, n, parameter)?;
        let dim = dim_arg(dim)?;
        let data = points_seq("data", data, dim)?;
        Ok(Sequence {
            data,
            family,
            n,
            dim,
        })
    }
}
