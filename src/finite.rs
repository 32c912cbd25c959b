//! The last guard before anything is printed: every number in a result is finite.
//!
//! serde_json writes NaN and the infinities as `null`, and `format!` writes them as `NaN` and
//! `inf`; either would let a failed computation pass as a result (a `null` peak read as 0, a
//! "pass" computed from NaN). [`ensure_finite`] walks any [`Serialize`] value — a report, a
//! safety or comfort summary, a sweep row — without building anything, and names the first
//! field that is not a finite number.

use std::fmt::Display;

use serde::ser::{self, Serialize};

use crate::error::{Error, Result};

/// Checks that every floating-point number in `value` is finite; `what` names the result in the
/// error (`"the safety report of C"`), followed by the path of the offending field.
pub fn ensure_finite<T: Serialize + ?Sized>(what: &str, value: &T) -> Result<()> {
    let mut checker = Checker { path: Vec::new() };
    match value.serialize(&mut checker) {
        Ok(()) => Ok(()),
        Err(NotFinite(message)) => Err(Error::numerical(format!(
            "{what} is not a finite number at `{message}`; nothing is reported rather than a wrong value"
        ))),
    }
}

/// Checks a series: every sample finite. Cheaper than [`ensure_finite`] for long `Vec<f64>`.
pub fn ensure_finite_series(what: &str, series: &[f64]) -> Result<()> {
    match series.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(index) => Err(Error::numerical(format!(
            "{what} is {} at sample {index}; nothing is reported rather than a wrong value",
            in_words(series[index])
        ))),
    }
}

/// "not a number", "infinite" or "minus infinite": a message says what went wrong without
/// printing a token that a script could read as a value.
fn in_words(value: f64) -> &'static str {
    if value.is_nan() {
        "not a number"
    } else if value > 0.0 {
        "infinite"
    } else {
        "minus infinite"
    }
}

struct Checker {
    path: Vec<String>,
}

#[derive(Debug)]
struct NotFinite(String);

impl Display for NotFinite {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NotFinite {}

impl ser::Error for NotFinite {
    fn custom<T: Display>(msg: T) -> Self {
        NotFinite(msg.to_string())
    }
}

impl Checker {
    fn float(&self, value: f64) -> Result<(), NotFinite> {
        if value.is_finite() {
            Ok(())
        } else {
            let path = if self.path.is_empty() {
                "(the value itself)".to_string()
            } else {
                self.path.join(".")
            };
            Err(NotFinite(format!("{path}` (it is {})", in_words(value))))
        }
    }

    fn nested<T: Serialize + ?Sized>(&mut self, name: String, value: &T) -> Result<(), NotFinite> {
        self.path.push(name);
        let result = value.serialize(&mut *self);
        self.path.pop();
        result
    }
}

/// A compound being walked: sequences count their elements for the path.
struct Compound<'a> {
    checker: &'a mut Checker,
    index: usize,
}

impl<'a> ser::Serializer for &'a mut Checker {
    type Ok = ();
    type Error = NotFinite;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Compound<'a>;
    type SerializeTupleStruct = Compound<'a>;
    type SerializeTupleVariant = Compound<'a>;
    type SerializeMap = Compound<'a>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Compound<'a>;

    fn serialize_bool(self, _: bool) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i8(self, _: i8) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i16(self, _: i16) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i32(self, _: i32) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_i64(self, _: i64) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u8(self, _: u8) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u16(self, _: u16) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u32(self, _: u32) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_u64(self, _: u64) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_f32(self, value: f32) -> Result<(), NotFinite> {
        self.float(f64::from(value))
    }
    fn serialize_f64(self, value: f64) -> Result<(), NotFinite> {
        self.float(value)
    }
    fn serialize_char(self, _: char) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_str(self, _: &str) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_none(self) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), NotFinite> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        self.nested(variant.to_string(), value)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Compound<'a>, NotFinite> {
        Ok(Compound {
            checker: self,
            index: 0,
        })
    }
    fn serialize_tuple(self, _: usize) -> Result<Compound<'a>, NotFinite> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, NotFinite> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, NotFinite> {
        self.serialize_seq(None)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Compound<'a>, NotFinite> {
        self.serialize_seq(None)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Compound<'a>, NotFinite> {
        self.serialize_seq(None)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Compound<'a>, NotFinite> {
        self.serialize_seq(None)
    }
}

impl Compound<'_> {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        let name = format!("[{}]", self.index);
        self.index += 1;
        self.checker.nested(name, value)
    }
}

impl ser::SerializeSeq for Compound<'_> {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeTuple for Compound<'_> {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeTupleStruct for Compound<'_> {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeTupleVariant for Compound<'_> {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeMap for Compound<'_> {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, _: &T) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeStruct for Compound<'_> {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        self.checker.nested(key.to_string(), value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

impl ser::SerializeStructVariant for Compound<'_> {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        self.checker.nested(key.to_string(), value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Inner {
        value: f64,
        at: Option<f64>,
    }

    #[derive(Serialize)]
    struct Outer {
        name: &'static str,
        peaks: Vec<Inner>,
    }

    #[test]
    fn finite_values_pass() {
        let outer = Outer {
            name: "C",
            peaks: vec![Inner {
                value: 1.0,
                at: None,
            }],
        };
        ensure_finite("the report", &outer).unwrap();
        ensure_finite_series("the series", &[0.0, -1.0, 1e300]).unwrap();
    }

    #[test]
    fn a_nan_deep_inside_is_named_by_its_path() {
        let outer = Outer {
            name: "C",
            peaks: vec![
                Inner {
                    value: 1.0,
                    at: Some(0.5),
                },
                Inner {
                    value: 2.0,
                    at: Some(f64::NAN),
                },
            ],
        };
        let message = ensure_finite("the report", &outer).unwrap_err().to_string();
        assert!(message.contains("peaks.[1].at"), "{message}");
        assert!(message.contains("not a number"), "{message}");
        let message = ensure_finite_series("the pitch", &[0.0, f64::INFINITY])
            .unwrap_err()
            .to_string();
        assert!(message.contains("sample 1"), "{message}");
    }

    #[test]
    fn an_infinite_top_level_number_fails() {
        assert!(ensure_finite("x", &f64::NEG_INFINITY).is_err());
        assert!(ensure_finite("x", &[1.0f32, f32::NAN]).is_err());
    }
}
