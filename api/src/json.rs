//! What the generated proto3 JSON mapping needs beyond pbjson.

use std::fmt;
use std::marker::PhantomData;
use std::str::FromStr;

use serde::de::{self, IntoDeserializer, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A double as proto3 JSON writes it: a number, or "NaN", "Infinity", "-Infinity" (JSON has
/// no number for them, and serde_json would write `null`). Reading needs no help: [`Number`]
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

/// A number as proto3 JSON may write it: a JSON number, or a string of one (64-bit integers
/// are written as strings; "NaN", "Infinity" and "-Infinity" for doubles). Read in place of
/// pbjson's `NumberDeserialize` (see build.rs): the same two forms, one visitor, nothing
/// buffered. A JSON number is handed to `T`'s own `Deserialize`, so range and type rules are
/// serde's (`3000000000` is no `int32`, `1.5` no `uint32`).
pub(crate) struct Number<T>(pub T);

impl<'de, T> Deserialize<'de> for Number<T>
where
    T: FromStr + Deserialize<'de>,
    T::Err: fmt::Display,
{
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NumberVisitor(PhantomData)).map(Number)
    }
}

struct NumberVisitor<T>(PhantomData<T>);

impl<'de, T> Visitor<'de> for NumberVisitor<T>
where
    T: FromStr + Deserialize<'de>,
    T::Err: fmt::Display,
{
    type Value = T;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number, or a string holding one")
    }

    fn visit_str<E: de::Error>(self, s: &str) -> Result<T, E> {
        s.parse()
            .map_err(|e| E::custom(format_args!("{s:?} is not a number: {e}")))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<T, E> {
        T::deserialize(v.into_deserializer())
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<T, E> {
        T::deserialize(v.into_deserializer())
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<T, E> {
        T::deserialize(v.into_deserializer())
    }
}
