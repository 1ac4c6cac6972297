//! [`serde`] (feature `serde`): `Serialize` and `Deserialize` for [`Family`], [`Curve`],
//! [`AlphaCurve`] and [`BetaCurve`].
//!
//! **The shape** (JSON shown; any self-describing format):
//!
//! ```text
//! {"family": "alpha", "parameter": 0.25, "points": [[0.0, 0.0], [1.0, 2.0], …]}
//! {"family": "bernstein", "points": [[0.0, 0.0, 1.0], …]}
//! ```
//!
//! - `family`: [`Family::name`] — `"bernstein"`, `"said-ball"`, `"wang-ball"`, `"alpha"`,
//!   `"beta"`; an [`AlphaCurve`] is always `"alpha"`, a [`BetaCurve`] always `"beta"`.
//! - `parameter`: `α` or `β`, present exactly for `"alpha"` and `"beta"` (required there,
//!   refused for the classic families).
//! - `points`: the control points `P₀ … Pₙ` (not the Bézier polygon), each as its point
//!   type serializes with glam's `serde` feature (which this feature enables): `[x, y]`,
//!   `[x, y, z]`, …, or a bare number for `f64`/`f32` points. Degree `n` = number − 1.
//! - A [`Family`] alone is the same object without `points`.
//!
//! Fields are written in this order; on reading, order does not matter and unknown fields
//! are refused.
//!
//! **Validation**: reading runs the constructor ([`Curve::new`], [`AlphaCurve::new`],
//! [`BetaCurve::new`]), so a value read is a value the constructor accepts, and a refused one
//! is a deserialization error whose message is the constructor's [`Error`]
//! message: a parameter outside the admissible interval of the degree (or NaN/±∞), a
//! non-finite coordinate (possible in formats that carry NaN; JSON has no NaN, and
//! `null`, strings or `1e999` are refused by the number parser first), no points or more than
//! 25, and for the sextic types a number of points other than 7. A [`Family`] read alone has no
//! degree to check its parameter against; it is checked when a curve is built with it.
//!
//! Floats are written as the format writes `f64`: `serde_json` writes the shortest decimal
//! that reads back to the same `f64`. Reading it back is bit for bit only with serde_json's
//! **`float_roundtrip`** feature: its default parser is faster but reads some numbers one ulp
//! off (`937.5245441013425` is read as the next `f64`). With the feature, Rust → JSON → Rust
//! is exact for every finite `f64` (property test in `tests/serde.rs`).
//!
//! ```
//! use ballcurve::{AlphaCurve, Curve, Family, glam::DVec2};
//! let p = [0., 1., 2., 3., 4., 5., 6.].map(|x| DVec2::new(x, x * x));
//! let c = AlphaCurve::new(p, 0.25)?;
//! let json = serde_json::to_string(&c).unwrap();
//! assert!(json.starts_with(r#"{"family":"alpha","parameter":0.25,"points":[[0.0,0.0],[1.0,1.0],"#));
//! assert_eq!(serde_json::from_str::<AlphaCurve<DVec2>>(&json).unwrap(), c);
//! // The same object is a runtime-degree Curve.
//! assert_eq!(serde_json::from_str::<Curve<DVec2>>(&json).unwrap(), c.to_curve());
//! // Validated like AlphaCurve::new: α = 2 is outside (−2/3, 1].
//! let bad = json.replace("0.25", "2");
//! let e = serde_json::from_str::<AlphaCurve<DVec2>>(&bad).unwrap_err().to_string();
//! assert!(e.starts_with("alpha = 2 is outside the admissible interval"), "{e}");
//! # Ok::<(), ballcurve::Error>(())
//! ```

use core::fmt;
use core::marker::PhantomData;

use serde::de::{self, Deserialize, Deserializer, IgnoredAny, SeqAccess, Visitor};
use serde::ser::{Serialize, SerializeStruct, Serializer};

use crate::basis::{Family, MAX_POINTS};
use crate::curve::{AlphaCurve, BetaCurve, Curve};
use crate::error::Error;
use crate::point::Point;

// ------------------------------------------------------------------------------- writing

/// Writes `family` (and `parameter` where there is one) and, if given, `points`.
fn serialize<S: Serializer, P: Serialize>(
    s: S,
    family: Family,
    points: Option<&[P]>,
) -> Result<S::Ok, S::Error> {
    let len = 1 + usize::from(family.parameter().is_some()) + usize::from(points.is_some());
    let mut st = s.serialize_struct(if points.is_some() { "Curve" } else { "Family" }, len)?;
    st.serialize_field("family", family.name())?;
    match family.parameter() {
        Some(p) => st.serialize_field("parameter", &p)?,
        None => st.skip_field("parameter")?,
    }
    if let Some(points) = points {
        st.serialize_field("points", points)?;
    }
    st.end()
}

impl Serialize for Family {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize::<S, f64>(s, *self, None)
    }
}

macro_rules! impl_serialize {
    ($($t:ident),*) => {$(
        impl<P: Point + Serialize> Serialize for $t<P> {
            fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
                serialize(s, self.family(), Some(&self.points()[..]))
            }
        }
    )*};
}
impl_serialize!(Curve, AlphaCurve, BetaCurve);

// ------------------------------------------------------------------------------- reading

/// The family names of the `family` field.
#[derive(serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
enum Name {
    Bernstein,
    SaidBall,
    WangBall,
    Alpha,
    Beta,
}

/// The fields as read, before validation.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
#[serde(bound(deserialize = "P: Point + Deserialize<'de>"))]
struct Raw<P: Point> {
    family: Name,
    #[serde(default)]
    parameter: Option<f64>,
    points: Points<P>,
}

/// [`Raw`] without points: a [`Family`] alone.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFamily {
    family: Name,
    #[serde(default)]
    parameter: Option<f64>,
}

/// `family` and `parameter` as a [`Family`]: the parameter is required for `alpha`/`beta`
/// and refused for the classic families.
fn family<E: de::Error>(name: Name, parameter: Option<f64>) -> Result<Family, E> {
    let with = |f: fn(f64) -> Family, n: &str| {
        parameter
            .map(f)
            .ok_or_else(|| E::custom(format_args!("family {n} needs a `parameter` field")))
    };
    let classic = |f: Family| match parameter {
        None => Ok(f),
        Some(_) => Err(E::custom(format_args!(
            "family {} has no shape parameter; remove the `parameter` field",
            f.name()
        ))),
    };
    match name {
        Name::Alpha => with(Family::Alpha, "alpha"),
        Name::Beta => with(Family::Beta, "beta"),
        Name::Bernstein => classic(Family::Bernstein),
        Name::SaidBall => classic(Family::SaidBall),
        Name::WangBall => classic(Family::WangBall),
    }
}

/// A constructor's error as a deserialization error, with the constructor's message.
fn refused<E: de::Error>(e: Error) -> E {
    E::custom(e)
}

/// The `points` sequence read into a fixed-capacity buffer (no allocation); points past the
/// capacity are skipped and only counted, so that the constructor reports the degree.
struct Points<P> {
    buf: [P; MAX_POINTS],
    len: usize,
}

impl<'de, P: Point + Deserialize<'de>> Deserialize<'de> for Points<P> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<P>(PhantomData<P>);
        impl<'de, P: Point + Deserialize<'de>> Visitor<'de> for V<P> {
            type Value = Points<P>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a sequence of control points")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Points<P>, A::Error> {
                let mut out = Points {
                    buf: [P::ORIGIN; MAX_POINTS],
                    len: 0,
                };
                while out.len < MAX_POINTS {
                    match seq.next_element()? {
                        Some(p) => out.buf[out.len] = p,
                        None => return Ok(out),
                    }
                    out.len += 1;
                }
                while seq.next_element::<IgnoredAny>()?.is_some() {
                    out.len += 1;
                }
                Ok(out)
            }
        }
        d.deserialize_seq(V(PhantomData))
    }
}

impl<P: Point> Points<P> {
    /// The points read, or (more than the capacity) an error naming the degree, as
    /// [`Curve::new`] would.
    fn get<E: de::Error>(&self, family: Family) -> Result<&[P], E> {
        if self.len > MAX_POINTS {
            family.validate(self.len - 1).map_err(refused)?;
        }
        Ok(&self.buf[..self.len])
    }

    /// Exactly seven points (the sextic types).
    fn seven<E: de::Error>(&self) -> Result<[P; 7], E> {
        if self.len != 7 {
            return Err(refused(Error::Length {
                name: "points",
                expected: 7,
                actual: self.len,
            }));
        }
        Ok(core::array::from_fn(|i| self.buf[i]))
    }
}

impl<'de> Deserialize<'de> for Family {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = RawFamily::deserialize(d)?;
        family(raw.family, raw.parameter)
    }
}

impl<'de, P: Point + Deserialize<'de>> Deserialize<'de> for Curve<P> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let raw = Raw::<P>::deserialize(d)?;
        let f = family(raw.family, raw.parameter)?;
        Curve::new(f, raw.points.get(f)?).map_err(refused)
    }
}

macro_rules! impl_deserialize_sextic {
    ($($t:ident: $variant:ident, $name:literal);*) => {$(
        impl<'de, P: Point + Deserialize<'de>> Deserialize<'de> for $t<P> {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                let raw = Raw::<P>::deserialize(d)?;
                match family(raw.family, raw.parameter)? {
                    Family::$variant(p) => $t::new(raw.points.seven()?, p).map_err(refused),
                    f => Err(de::Error::custom(format_args!(
                        "family = \"{}\" is not supported by {}; allowed: \"{}\"",
                        f.name(),
                        stringify!($t),
                        $name
                    ))),
                }
            }
        }
    )*};
}
impl_deserialize_sextic!(AlphaCurve: Alpha, "alpha"; BetaCurve: Beta, "beta");
