//! Integration with other crates of the ecosystem, each behind its feature:
//!
//! - `approx` ([`approx`](mod@self::approx)): `AbsDiffEq`, `RelativeEq`, `UlpsEq` for curves,
//!   bases and families.
//! - `serde` ([`serde`](mod@self::serde)): `Serialize`/`Deserialize` of curves and families as
//!   `{"family": "alpha", "parameter": 0.25, "points": [[x, y], …]}`, validated like the
//!   constructors.
//! - `kurbo` ([`kurbo`](mod@self::kurbo)): kurbo's curve traits and `Shape` for 2D `f64`
//!   curves, and `Curve::to_bezpath`.

#[cfg(feature = "approx")]
pub mod approx;
#[cfg(feature = "kurbo")]
pub mod kurbo;
#[cfg(feature = "serde")]
pub mod serde;
