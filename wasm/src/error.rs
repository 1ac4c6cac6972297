//! The errors the bindings throw to JavaScript.

use core::fmt;

use ballcurve::basis::{MAX_DEGREE, MIN_DEGREE};
use wasm_bindgen::JsValue;

use crate::args::FAMILIES;
use crate::interval::interval_text;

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
    /// An output array of this many numbers could not be allocated.
    OutOfMemory(usize),
    /// An exception raised by a JavaScript built-in.
    Js(JsValue),
}

impl From<ballcurve::Error> for Error {
    fn from(e: ballcurve::Error) -> Self {
        Error::Core(e)
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Core(e) => fmt::Display::fmt(e, f),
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
            Error::Degree(d) => write!(
                f,
                "degree = {d} is not supported; allowed: an integer in {MIN_DEGREE}..={MAX_DEGREE}"
            ),
            Error::ArrayType(name) => {
                write!(f, "{name} must be a Float64Array or an array of numbers")
            }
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
                    "parameter is required for family \"{family}\"; allowed: a number in {} \
                     for degree {degree}",
                    interval_text(&interval)
                )
            }
            Error::NoParameter(family) => write!(
                f,
                "family \"{family}\" has no shape parameter; only \"alpha\" and \"beta\" have one"
            ),
            Error::OutOfMemory(len) => {
                write!(f, "cannot allocate an output array of {len} numbers")
            }
            Error::Js(v) => write!(f, "{v:?}"),
        }
    }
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
            | Error::FamilyType
            | Error::MissingParameter { .. }
            | Error::NoParameter(_) => Kind::Type,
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
