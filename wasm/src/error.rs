//! The errors the bindings throw to JavaScript.

use core::fmt;

use ballcurve::basis::{MAX_DEGREE, MIN_DEGREE};
use wasm_bindgen::prelude::*;

use crate::args::FAMILIES;
use crate::interval::write_interval;

/// Why a call from JavaScript was refused.
///
/// Converted to a thrown JavaScript `RangeError` (a value out of range: lengths, degrees,
/// shape parameters, non-finite numbers, unknown family names) or `TypeError` (an argument of
/// the wrong kind: a family that is not a string, a missing or superfluous shape parameter).
/// The message names the argument and the allowed values; for refusals of the core it is the
/// core's [`ballcurve::Error`] message.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// Refused by the core crate.
    Core(ballcurve::Error),
    /// A flat coordinate array whose length is neither `2 · count` nor `3 · count`.
    Dimension {
        /// The argument's name.
        name: &'static str,
        /// The number of points required.
        count: usize,
        /// The length given.
        actual: usize,
    },
    /// A degree that is not an integer in `1..=24`.
    Degree(f64),
    /// A coordinate or parameter argument that is neither a `Float64Array` nor an array.
    ArrayType(&'static str),
    /// An `out` argument that is not a `Float64Array`.
    OutType,
    /// A family argument that is not a string.
    FamilyType,
    /// A family name that is not one of `FAMILIES`.
    UnknownFamily(String),
    /// A shape-parameter family (`"alpha"`, `"beta"`) given without its parameter.
    MissingParameter {
        /// `"alpha"` or `"beta"`.
        family: &'static str,
        /// The degree, for the admissible interval in the message.
        degree: usize,
    },
    /// A shape parameter given to, or asked of, a classic family.
    NoParameter(&'static str),
    /// A 2D-only operation on a 3D curve (`this` or the argument named).
    NotPlanar(&'static str),
    /// An argument that is not a curve of this package.
    CurveType(&'static str),
    /// A curve argument that has been freed.
    Freed(&'static str),
    /// An optional numeric argument (a tolerance) that is neither omitted nor a number.
    NumberType(&'static str),
    /// An output array of this many numbers could not be allocated.
    OutOfMemory(usize),
    /// A `fromJSON` argument of the wrong shape.
    Json(JsonError),
    /// An exception raised by a JavaScript built-in.
    Js(JsValue),
    #[cfg(feature = "fit")]
    /// A name argument (continuity, energy, ends) that is not one of `allowed`: `value` is
    /// the string given (`RangeError`), `None` when it is not a string (`TypeError`).
    Choice {
        /// The argument's name.
        name: &'static str,
        /// The string given, if it is one.
        value: Option<String>,
        /// The allowed names.
        allowed: &'static [&'static str],
    },
    #[cfg(feature = "fit")]
    /// A flat point sequence whose length is not a multiple of its stride (`dim`, or
    /// `dim + 1` for `[t, x, y, …]` samples).
    Stride {
        /// The argument's name.
        name: &'static str,
        /// The numbers per entry.
        stride: usize,
        /// The length given.
        actual: usize,
    },
    #[cfg(feature = "fit")]
    /// A `dim` argument other than 2 or 3.
    Dim(f64),
}

/// What is wrong with the object given to a class's `fromJSON` (beyond what the constructors
/// check: those errors are the constructors' own).
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum JsonError {
    /// Neither an object (not an array) nor the JSON text of one.
    NotAnObject,
    /// A field other than `family`, `parameter`, `points`.
    UnknownField(String),
    /// A sextic class given another family.
    Family {
        /// The class: `"AlphaCurve"` or `"BetaCurve"`.
        class: &'static str,
        /// The class's family.
        expected: &'static str,
        /// The family given.
        actual: &'static str,
    },
    /// `parameter` present but not a number.
    ParameterType,
    /// `points` not an array.
    PointsType,
    /// `points[i]` not an array.
    PointType(usize),
    /// `points[i]` with a length other than 2 or 3 (`expected = 0`), or other than the first
    /// point's.
    PointLength {
        /// The point's index.
        index: usize,
        /// Its length.
        actual: usize,
        /// The first point's length (0: this is the first point).
        expected: usize,
    },
    /// `points[i][k]` not a number.
    CoordinateType(usize, usize),
}

impl From<JsonError> for Error {
    fn from(e: JsonError) -> Self {
        Error::Json(e)
    }
}

impl fmt::Display for JsonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            JsonError::NotAnObject => f.write_str(
                "json must be an object {family, parameter, points} or the JSON text of one",
            ),
            JsonError::UnknownField(key) => write!(
                f,
                "json has an unknown field \"{key}\"; allowed: \"family\", \"parameter\", \"points\""
            ),
            JsonError::Family {
                class,
                expected,
                actual,
            } => write!(
                f,
                "family = \"{actual}\" is not supported by {class}; allowed: \"{expected}\""
            ),
            JsonError::ParameterType => f.write_str("parameter must be a number"),
            JsonError::PointsType => f.write_str(
                "points must be an array of points, each an array of 2 or 3 numbers",
            ),
            JsonError::PointType(i) => {
                write!(f, "points[{i}] must be an array of 2 or 3 numbers")
            }
            JsonError::PointLength {
                index,
                actual,
                expected: 0,
            } => write!(f, "points[{index}] has length {actual}; expected 2 or 3"),
            JsonError::PointLength {
                index,
                actual,
                expected,
            } => write!(
                f,
                "points[{index}] has length {actual}; expected {expected} (the length of points[0])"
            ),
            JsonError::CoordinateType(i, k) => write!(f, "points[{i}][{k}] must be a number"),
        }
    }
}

impl From<ballcurve::Error> for Error {
    fn from(e: ballcurve::Error) -> Self {
        Error::Core(e)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Core(e) => e.write_message(f, write_f64),
            Error::Dimension {
                name,
                count,
                actual,
            } => write!(
                f,
                "{name} has length {actual}; expected {} ({count} points in 2D) or {} \
                 ({count} points in 3D)",
                2 * count,
                3 * count
            ),
            Error::Degree(d) => {
                f.write_str("degree = ")?;
                write_f64(f, *d)?;
                write!(
                    f,
                    " is not supported; allowed: an integer in {MIN_DEGREE}..={MAX_DEGREE}"
                )
            }
            Error::ArrayType(name) => {
                write!(f, "{name} must be a Float64Array or an array of numbers")
            }
            Error::OutType => f.write_str("out must be a Float64Array"),
            Error::FamilyType => {
                f.write_str("family must be a string; allowed: ")?;
                family_list(f)
            }
            Error::UnknownFamily(s) => {
                write!(f, "family = \"{s}\" is not supported; allowed: ")?;
                family_list(f)
            }
            Error::MissingParameter { family, degree } => {
                let interval = match *family {
                    "alpha" => ballcurve::domain::alpha(*degree),
                    _ => ballcurve::domain::beta(*degree),
                };
                write!(
                    f,
                    "parameter is required for family \"{family}\"; allowed: a number in "
                )?;
                write_interval(f, &interval)?;
                write!(f, " for degree {degree}")
            }
            Error::NoParameter(family) => write!(
                f,
                "family \"{family}\" has no shape parameter; only \"alpha\" and \"beta\" have one"
            ),
            Error::Json(e) => e.fmt(f),
            Error::NotPlanar(name) => {
                write!(f, "{name} is a 3D curve; allowed: a 2D curve (dim = 2)")
            }
            Error::CurveType(name) => {
                write!(f, "{name} must be an AlphaCurve, BetaCurve or Curve")
            }
            Error::Freed(name) => write!(f, "{name} has been freed (free() was called)"),
            Error::NumberType(name) => {
                write!(f, "{name} must be a number (or omitted for the default)")
            }
            Error::OutOfMemory(len) => {
                write!(f, "cannot allocate an output array of {len} numbers")
            }
            #[cfg(feature = "fit")]
            Error::Choice {
                name,
                value,
                allowed,
            } => {
                match value {
                    Some(v) => write!(f, "{name} = \"{v}\" is not supported; allowed: ")?,
                    None => write!(f, "{name} must be a string; allowed: ")?,
                }
                for (i, a) in allowed.iter().enumerate() {
                    let sep = if i == 0 { "" } else { ", " };
                    write!(f, "{sep}\"{a}\"")?;
                }
                Ok(())
            }
            #[cfg(feature = "fit")]
            Error::Stride {
                name,
                stride,
                actual,
            } => write!(
                f,
                "{name} has length {actual}; expected a multiple of {stride} (flat entries of \
                 {stride} numbers)"
            ),
            #[cfg(feature = "fit")]
            Error::Dim(d) => {
                f.write_str("dim = ")?;
                write_f64(f, *d)?;
                f.write_str(" is not supported; allowed: 2 or 3")
            }
            // Thrown as the exception itself (`From<Error> for JsValue`); never formatted there.
            Error::Js(_) => f.write_str("a JavaScript built-in threw an exception"),
        }
    }
}

#[wasm_bindgen]
extern "C" {
    /// `Number.prototype.toExponential.call(x)`, i.e. `x.toExponential()`: JavaScript's
    /// shortest round-trip decimal digits of `x` (the fewest digits that read back as `x`,
    /// the closest such when several qualify), in exponent form: `"1.5e+0"`, `"1e-7"`,
    /// `"0e+0"`.
    #[wasm_bindgen(js_namespace = ["Number", "prototype", "toExponential"], js_name = call)]
    fn to_exponential(x: f64) -> String;
}

/// Writes `x` as Rust's `{}` does (`NaN`, `inf`, `-inf`, `-0`, `0.1`, `1000000`, `0.0000001`:
/// the shortest round-trip digits, never an exponent), with the digits from JavaScript's
/// `toExponential()`, so that the `.wasm` links no Rust float formatting (some 25 KiB).
/// The messages are the core's, character for character (tests/common: `messages_*`).
pub(crate) fn write_f64<W: fmt::Write + ?Sized>(w: &mut W, x: f64) -> fmt::Result {
    if x.is_nan() {
        return w.write_str("NaN");
    }
    if x.is_sign_negative() {
        w.write_str("-")?;
    }
    if x.is_infinite() {
        return w.write_str("inf");
    }
    // "d.ddde±x" (or "de±x"): the digits (at most 17), then the decimal exponent.
    let (mut digits, mut count, mut exp10) = ([b'0'; 24], 0, 0_i32);
    let (mut in_exp, mut negative) = (false, false);
    for c in to_exponential(x.abs()).bytes() {
        match c {
            b'e' => in_exp = true,
            b'-' => negative = true,
            b'0'..=b'9' if in_exp => {
                exp10 = exp10.wrapping_mul(10).wrapping_add(i32::from(c - b'0'));
            }
            b'0'..=b'9' => {
                if let Some(d) = digits.get_mut(count) {
                    *d = c;
                    count += 1;
                }
            }
            _ => {}
        }
    }
    // The decimal point goes after `point` digits: before all of them (with zeros in
    // between) when `point ≤ 0`, after trailing zeros when there are fewer digits.
    let point = if negative { 1 - exp10 } else { 1 + exp10 };
    if point <= 0 {
        w.write_str("0.")?;
    }
    for k in point.min(0)..point.max(count as i32) {
        if k == point && point > 0 {
            w.write_str(".")?;
        }
        let digit = usize::try_from(k)
            .ok()
            .and_then(|k| digits.get(k).copied())
            .unwrap_or(b'0');
        w.write_char(char::from(digit))?;
    }
    Ok(())
}

fn family_list(f: &mut fmt::Formatter<'_>) -> fmt::Result {
    for (i, fam) in FAMILIES.iter().enumerate() {
        let sep = if i == 0 { "" } else { ", " };
        write!(f, "{sep}\"{}\"", fam.name())?;
    }
    Ok(())
}

/// The JavaScript class of the thrown error.
enum Kind {
    Range,
    Type,
}

impl Error {
    fn kind(&self) -> Kind {
        match self {
            Error::ArrayType(_)
            | Error::OutType
            | Error::FamilyType
            | Error::MissingParameter { .. }
            | Error::NoParameter(_)
            // an argument of the wrong kind (a classic family where α or β is needed)
            | Error::Core(ballcurve::Error::Unsupported { .. })
            | Error::NotPlanar(_)
            | Error::CurveType(_)
            | Error::Freed(_)
            | Error::NumberType(_) => Kind::Type,
            #[cfg(feature = "fit")]
            Error::Choice { value: None, .. } => Kind::Type,
            Error::Json(JsonError::Family { .. } | JsonError::PointLength { .. }) => Kind::Range,
            Error::Json(_) => Kind::Type,
            _ => Kind::Range,
        }
    }
}

impl From<Error> for JsValue {
    fn from(e: Error) -> JsValue {
        if let Error::Js(v) = e {
            return v;
        }
        let msg = e.to_string();
        match e.kind() {
            Kind::Range => js_sys::RangeError::new(&msg).into(),
            Kind::Type => js_sys::TypeError::new(&msg).into(),
        }
    }
}
