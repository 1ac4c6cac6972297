//! The one error type of the public API.

use core::fmt;

use crate::domain::Interval;

/// Why a call was refused. Every variant names the offending input and what is allowed.
///
/// Implements [`core::error::Error`] and [`Display`](fmt::Display); the message is meant to be
/// shown to a user as is (the wasm wrapper throws it as a JavaScript `Error`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A shape parameter is NaN, infinite, or outside the admissible interval of its degree.
    Parameter {
        /// `"alpha"` or `"beta"`.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The degree the parameter is for.
        degree: usize,
        /// The admissible interval for that degree (see [`crate::domain`]).
        interval: Interval,
    },
    /// A degree outside `min..=max`.
    Degree {
        /// The degree given.
        degree: usize,
        /// Smallest supported degree.
        min: usize,
        /// Largest supported degree.
        max: usize,
    },
    /// A slice has the wrong length.
    Length {
        /// The argument's name.
        name: &'static str,
        /// The length required.
        expected: usize,
        /// The length given.
        actual: usize,
    },
    /// A control point (or other input value) is NaN or infinite.
    NonFinite {
        /// The argument's name.
        name: &'static str,
        /// Index of the first non-finite entry.
        index: usize,
    },
    /// A scalar argument other than a shape parameter is out of range (e.g. a sample count).
    Range {
        /// The argument's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Human-readable allowed range.
        allowed: &'static str,
    },
    /// An argument of a kind the operation does not accept (e.g. a classic family where a
    /// shape-parameter family is needed, or a continuity an operation does not construct).
    Unsupported {
        /// The argument's name.
        name: &'static str,
        /// What was given.
        given: &'static str,
        /// Human-readable list of what is accepted.
        allowed: &'static str,
    },
    /// An optimal shape parameter does not exist: the objective's minimizer (the vertex of the
    /// quadratic) lies at or beyond the open lower end of the admissible interval, so the
    /// infimum is not attained (`vertex: Some(v)`), or the objective does not depend on the
    /// parameter at all, so every parameter is optimal (`vertex: None`).
    NoOptimum {
        /// `"alpha"` or `"beta"`.
        name: &'static str,
        /// The degree.
        degree: usize,
        /// The unconstrained minimizer, if the objective has one.
        vertex: Option<f64>,
        /// The admissible interval for that degree.
        interval: Interval,
    },
    /// A point equals the one before it (`data[index] == data[index − 1]`), where
    /// consecutive points must differ.
    Repeated {
        /// The argument's name.
        name: &'static str,
        /// Index of the repeated point.
        index: usize,
    },
    /// An element differs from the first in a property they must share (e.g. a spline
    /// segment of another degree or family).
    Mismatch {
        /// The argument's name.
        name: &'static str,
        /// Index of the first element that differs.
        index: usize,
        /// What differs (`"degree"`, `"family"`).
        what: &'static str,
    },
    /// Two spline segments do not join with the required continuity.
    Continuity {
        /// The join: between segment `join` and segment `join + 1` (for a closed spline, the
        /// last join is between the last and the first segment).
        join: usize,
        /// The continuity required (`"G0"`, `"G1"`, `"C1"`, `"G2"`, `"C2"`).
        continuity: &'static str,
        /// The measured relative mismatch (defined in the `spline` module docs).
        mismatch: f64,
        /// The relative tolerance it exceeds.
        tolerance: f64,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_message(f, |f, x| write!(f, "{x}"))
    }
}

impl Error {
    /// Writes the [`Display`](fmt::Display) message to `w`, with every `f64` in it (the
    /// `value` of [`Error::Parameter`] and [`Error::Range`]) written by `num`; `Display` is
    /// `write_message(f, |f, x| write!(f, "{x}"))`. A caller with its own number formatting
    /// (the wasm wrapper uses JavaScript's, so that no Rust float formatting is linked into
    /// the `.wasm`) gets the same message text without retyping it.
    ///
    /// ```
    /// use std::fmt::Write;
    /// let e = ballcurve::AlphaCurve::new([ballcurve::glam::DVec2::ZERO; 7], 2.0).unwrap_err();
    /// let mut s = String::new();
    /// e.write_message(&mut s, |w, x| write!(w, "<{x}>")).unwrap();
    /// assert!(s.starts_with("alpha = <2> is outside the admissible interval"), "{s}");
    /// assert_eq!(s.replace("<2>", "2"), e.to_string());
    /// ```
    pub fn write_message<W: fmt::Write + ?Sized>(
        &self,
        f: &mut W,
        mut num: impl FnMut(&mut W, f64) -> fmt::Result,
    ) -> fmt::Result {
        match *self {
            Error::Parameter {
                name,
                value,
                degree,
                interval,
            } => {
                write!(f, "{name} = ")?;
                num(f, value)?;
                write!(
                    f,
                    " is outside the admissible interval {interval} for degree {degree}"
                )
            }
            Error::Degree { degree, min, max } => {
                write!(
                    f,
                    "degree = {degree} is not supported; allowed: {min}..={max}"
                )
            }
            Error::Length {
                name,
                expected,
                actual,
            } => write!(f, "{name} has length {actual}; expected {expected}"),
            Error::NonFinite { name, index } => {
                write!(
                    f,
                    "{name}[{index}] is not finite (NaN or infinite); all entries must be finite"
                )
            }
            Error::Range {
                name,
                value,
                allowed,
            } => {
                write!(f, "{name} = ")?;
                num(f, value)?;
                write!(f, " is out of range; allowed: {allowed}")
            }
            Error::Unsupported {
                name,
                given,
                allowed,
            } => write!(
                f,
                "{name} = {given} is not supported here; allowed: {allowed}"
            ),
            Error::NoOptimum {
                name,
                degree,
                vertex,
                interval,
            } => match vertex {
                Some(v) => {
                    write!(f, "the objective is smallest at {name} = ")?;
                    num(f, v)?;
                    write!(
                        f,
                        ", at or beyond the open end of the admissible interval {interval} \
                         for degree {degree}: no admissible {name} attains the minimum"
                    )
                }
                None => write!(
                    f,
                    "the objective does not depend on {name} for these points (degree \
                     {degree}): every {name} in {interval} is optimal"
                ),
            },
            Error::Repeated { name, index } => write!(
                f,
                "{name}[{index}] equals {name}[{}]; consecutive points must differ",
                index.wrapping_sub(1)
            ),
            Error::Mismatch { name, index, what } => write!(
                f,
                "{name}[{index}] has another {what} than {name}[0]; all must have the same {what}"
            ),
            Error::Continuity {
                join,
                continuity,
                mismatch,
                tolerance,
            } => {
                write!(
                    f,
                    "segments {join} and {} do not join with {continuity} continuity: relative \
                     mismatch ",
                    join.wrapping_add(1)
                )?;
                num(f, mismatch)?;
                write!(f, " > tolerance ")?;
                num(f, tolerance)
            }
        }
    }
}

impl core::error::Error for Error {}

/// Checks a slice length.
#[inline]
pub(crate) fn check_len(name: &'static str, expected: usize, actual: usize) -> Result<(), Error> {
    if expected == actual {
        Ok(())
    } else {
        Err(Error::Length {
            name,
            expected,
            actual,
        })
    }
}

/// Checks that all points are finite.
#[inline]
pub(crate) fn check_finite<P: crate::Point>(name: &'static str, pts: &[P]) -> Result<(), Error> {
    match pts.iter().position(|p| !p.is_finite_point()) {
        None => Ok(()),
        Some(index) => Err(Error::NonFinite { name, index }),
    }
}
