//! What the generated proto3 JSON mapping needs beyond pbjson.

use serde::{Serialize, Serializer};

/// A double as proto3 JSON writes it: a number, or "NaN", "Infinity", "-Infinity" (JSON has
/// no number for them, and serde_json would write `null`). Reading needs no help: pbjson
/// parses a string with `f64::from_str`, which takes those three.
pub(crate) struct Double(pub f64);

impl Serialize for Double {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let v = self.0;
        if v.is_finite() {
            s.serialize_f64(v)
        } else if v.is_nan() {
            s.serialize_str("NaN")
        } else if v > 0.0 {
            s.serialize_str("Infinity")
        } else {
            s.serialize_str("-Infinity")
        }
    }
}
