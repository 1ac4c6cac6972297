//! Integration with other crates, each behind the feature of the same name.

#[cfg(feature = "kurbo")]
pub mod kurbo;
