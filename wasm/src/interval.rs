//! `admissibleInterval`: the admissible shape parameters of a family and degree.

use core::fmt;

use ballcurve::domain::{self, Bound, Interval};
use ballcurve::Family;
use wasm_bindgen::prelude::*;

use crate::args::{degree_arg, family_kind};
use crate::error::Error;
use crate::object::object;

/// Writes `"(-2/3, 1]"`: the interval with its exact rational ends (`-Infinity`/`Infinity`
/// when unbounded).
pub(crate) fn write_interval<W: fmt::Write + ?Sized>(w: &mut W, i: &Interval) -> fmt::Result {
    match i.lo {
        Bound::Unbounded => w.write_str("(-Infinity")?,
        Bound::Closed(r) => write!(w, "[{r}")?,
        Bound::Open(r) => write!(w, "({r}")?,
    }
    w.write_str(", ")?;
    match i.hi {
        Bound::Unbounded => w.write_str("Infinity)"),
        Bound::Closed(r) => write!(w, "{r}]"),
        Bound::Open(r) => write!(w, "{r})"),
    }
}

/// The text of [`write_interval`].
fn interval_text(i: &Interval) -> String {
    let mut s = String::new();
    let _ = write_interval(&mut s, i);
    s
}

/// The admissible shape parameters of `family` (`"alpha"` or `"beta"`) at `degree` (1..=24):
/// the parameters for which every basis function is nonnegative on `[0, 1]` and the basis is
/// linearly independent, e.g. `α ∈ (−2/3, 1]` and `β ∈ (−2, 1]` for degree 6.
///
/// Returns `{ lo, hi, loClosed, hiClosed, text }`: the ends as numbers (`lo = -Infinity`,
/// `hi = Infinity` when unbounded, as for `α` at degrees ≤ 3 and `β` at degrees ≤ 2), whether
/// each end belongs to the interval, and the exact interval as text, e.g. `"(-2/3, 1]"`.
///
/// Throws `RangeError` for an unknown family or a degree outside 1..=24, `TypeError` for a
/// classic family (it has no parameter).
#[wasm_bindgen(js_name = admissibleInterval, unchecked_return_type = "AdmissibleInterval")]
pub fn admissible_interval(
    #[wasm_bindgen(unchecked_param_type = "Family")] family: JsValue,
    degree: f64,
) -> Result<JsValue, Error> {
    let kind = family_kind(&family)?;
    let n = degree_arg(degree)?;
    let interval = match kind {
        Family::Alpha(_) => domain::alpha(n),
        Family::Beta(_) => domain::beta(n),
        other => return Err(Error::NoParameter(other.name())),
    };
    object(&[
        ("lo", interval.lo_f64().into()),
        ("hi", interval.hi_f64().into()),
        ("loClosed", interval.lo_closed().into()),
        ("hiClosed", interval.hi_closed().into()),
        ("text", interval_text(&interval).into()),
    ])
}
