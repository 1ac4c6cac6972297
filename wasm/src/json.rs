//! `toJSON()` / `fromJSON()` of the curve classes: the core's serde shape
//! `{"family": "alpha", "parameter": 0.25, "points": [[x, y], …]}` (`ballcurve::interop::serde`)
//! as plain JavaScript objects and arrays.
//!
//! No number is formatted or parsed here: `toJSON` builds objects of JavaScript numbers
//! (`JSON.stringify` writes the text, with JavaScript's shortest round-trip digits) and
//! `fromJSON` reads numbers that `JSON.parse` (or the caller) made, so the `.wasm` links no
//! float formatting and a curve moves Rust → JSON → JavaScript → JSON → Rust bit for bit
//! (except `-0`, which `JSON.stringify` writes as `0`).

use ballcurve::basis::MAX_POINTS;
use ballcurve::glam::DVec3;
use ballcurve::{Family, Point};
use js_sys::{Array, Object, Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};

use crate::args::{family_arg, family_kind};
use crate::error::{Error, JsonError};
use crate::flat::Shape;
use crate::object::object;

/// The fields of the JSON object, in the order `toJSON` writes them.
pub(crate) const FIELDS: [&str; 3] = ["family", "parameter", "points"];

/// `{family, parameter (alpha/beta only), points: [[x, y(, z)], …]}` of `shape`.
#[inline(never)]
pub(crate) fn to_json(shape: &Shape) -> Result<JsValue, Error> {
    let dim = shape.dim();
    let points = Array::new();
    for p in shape.curve().points() {
        let q = Array::new();
        for k in 0..dim {
            q.push(&JsValue::from_f64(p.coord(k)));
        }
        points.push(&q);
    }
    let family = shape.family();
    let name = JsValue::from_str(family.name());
    match family.parameter() {
        Some(p) => object(&[
            (FIELDS[0], name),
            (FIELDS[1], JsValue::from_f64(p)),
            (FIELDS[2], points.into()),
        ]),
        None => object(&[(FIELDS[0], name), (FIELDS[2], points.into())]),
    }
}

/// The curve described by `json` (such an object, or its JSON text), validated like the
/// constructors; `sextic` names a sextic class and the only family it accepts (then exactly
/// 7 points are required).
#[inline(never)]
pub(crate) fn from_json(
    json: &JsValue,
    sextic: Option<(&'static str, Family)>,
) -> Result<Shape, Error> {
    let parsed;
    let obj = match json.as_string() {
        Some(text) => {
            parsed = JSON::parse(&text).map_err(Error::Js)?;
            &parsed
        }
        None => json,
    };
    if !obj.is_object() || Array::is_array(obj) {
        return Err(JsonError::NotAnObject.into());
    }
    let keys = Object::keys(obj.unchecked_ref::<Object>());
    for j in 0..keys.length() {
        let key = keys.get(j).as_string().unwrap_or_default();
        if !FIELDS.contains(&key.as_str()) {
            return Err(JsonError::UnknownField(key).into());
        }
    }
    let field = |name: &str| Reflect::get(obj, &JsValue::from_str(name)).map_err(Error::Js);
    let family = field(FIELDS[0])?;
    let kind = family_kind(&family)?;
    if let Some((class, only)) = sextic {
        if kind.name() != only.name() {
            return Err(JsonError::Family {
                class,
                expected: only.name(),
                actual: kind.name(),
            }
            .into());
        }
    }
    let parameter = match field(FIELDS[1])? {
        p if p.is_undefined() || p.is_null() => None,
        p => Some(p.as_f64().ok_or(JsonError::ParameterType)?),
    };
    let points = field(FIELDS[2])?;
    let points: &Array = points.dyn_ref().ok_or(JsonError::PointsType)?;
    let count = points.length() as usize;
    if sextic.is_some() && count != 7 {
        return Err(ballcurve::Error::Length {
            name: "points",
            expected: 7,
            actual: count,
        }
        .into());
    }
    if count == 0 {
        return Err(ballcurve::Error::Length {
            name: "points",
            expected: 2,
            actual: 0,
        }
        .into());
    }
    Family::Bernstein.validate(count - 1)?; // the degree, as Curve::new checks it
    let n = count - 1;
    let family = family_arg(&family, n, parameter)?;
    let (flat, dim, non_finite) = read_points(points)?;
    family.validate(n)?;
    if let Some(index) = non_finite {
        return Err(ballcurve::Error::NonFinite {
            name: "points",
            index,
        }
        .into());
    }
    Shape::new(family, n, &flat[..count * dim])
}

/// The points of `points` (at most 25, each an array of 2 or 3 numbers, all of the first
/// one's length) flat, their dimension, and the index of the first point with a non-finite
/// coordinate.
fn read_points(points: &Array) -> Result<([f64; 3 * MAX_POINTS], usize, Option<usize>), Error> {
    let mut flat = [0.0; 3 * MAX_POINTS];
    let (mut dim, mut non_finite) = (0, None);
    for i in 0..(points.length() as usize).min(MAX_POINTS) {
        let p = points.get(i as u32);
        let p: &Array = p.dyn_ref().ok_or(JsonError::PointType(i))?;
        let len = p.length() as usize;
        if i == 0 && (len == 2 || len == 3) {
            dim = len;
        }
        if len != dim {
            return Err(JsonError::PointLength {
                index: i,
                actual: len,
                expected: dim,
            }
            .into());
        }
        let mut q = DVec3::ZERO;
        for k in 0..len {
            let c = p.get(k as u32).as_f64();
            q.set_coord(k, c.ok_or(JsonError::CoordinateType(i, k))?);
        }
        if !q.is_finite() && non_finite.is_none() {
            non_finite = Some(i);
        }
        flat[i * dim..(i + 1) * dim].copy_from_slice(&q.to_array()[..dim]);
    }
    Ok((flat, dim, non_finite))
}
