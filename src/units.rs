//! Quantities typed by a user: a number with an optional unit suffix.
//!
//! Plain numbers are metres (lengths), km/h (speeds) and seconds (times), as on the paper's
//! GUI; lengths may also be written in mm, cm, in and ft, speeds in m/s and mph. [`parse_length`]
//! and [`parse_speed`] keep the unit typed, so that a value refused is shown in it.
//!
//! Every parser rejects text, NaN and infinities with a message that names the field.

use crate::error::{Error, Result};

/// One inch, exactly (m).
pub const INCH_M: f64 = 0.0254;
/// One foot, exactly (m).
pub const FOOT_M: f64 = 0.3048;
/// One mile per hour, exactly (m/s).
pub const MILE_PER_HOUR_MPS: f64 = 0.447_04;

/// A unit a quantity may be written in, with its factor to the SI base unit.
struct Unit {
    suffixes: &'static [&'static str],
    to_base: f64,
}

const LENGTH_UNITS: &[Unit] = &[
    Unit {
        suffixes: &["in", "inch", "inches"],
        to_base: INCH_M,
    },
    Unit {
        suffixes: &["ft", "foot", "feet"],
        to_base: FOOT_M,
    },
    Unit {
        suffixes: &["mm"],
        to_base: 1e-3,
    },
    Unit {
        suffixes: &["cm"],
        to_base: 1e-2,
    },
    Unit {
        suffixes: &["m", ""],
        to_base: 1.0,
    },
];

const SPEED_UNITS: &[Unit] = &[
    Unit {
        suffixes: &["km/h", "kmh", "kph", ""],
        to_base: 1.0 / 3.6,
    },
    Unit {
        suffixes: &["m/s", "mps"],
        to_base: 1.0,
    },
    Unit {
        suffixes: &["mph"],
        to_base: MILE_PER_HOUR_MPS,
    },
];

const TIME_UNITS: &[Unit] = &[
    Unit {
        suffixes: &["us", "µs"],
        to_base: 1e-6,
    },
    Unit {
        suffixes: &["ms"],
        to_base: 1e-3,
    },
    Unit {
        suffixes: &["s", ""],
        to_base: 1.0,
    },
];

const FREQUENCY_UNITS: &[Unit] = &[
    Unit {
        suffixes: &["hz", ""],
        to_base: 1.0,
    },
    Unit {
        suffixes: &["khz"],
        to_base: 1e3,
    },
];

const ACCELERATION_UNITS: &[Unit] = &[
    Unit {
        suffixes: &["m/s²", "m/s2", "mps2", ""],
        to_base: 1.0,
    },
    Unit {
        suffixes: &["g"],
        to_base: crate::model::vehicle::GRAVITY_MPS2,
    },
];

fn parse_with(field: &str, text: &str, units: &[Unit], kind: &str, example: &str) -> Result<f64> {
    parse_unit(field, text, units, kind, example).map(|(value, _, _)| value)
}

/// [`parse_with`], with the unit the value was typed in.
fn parse_unit<'u>(
    field: &str,
    text: &str,
    units: &'u [Unit],
    kind: &str,
    example: &str,
) -> Result<(f64, f64, &'u Unit)> {
    let trimmed = text.trim();
    // Split at the first character that cannot be part of a number (keeping exponents: 1e-3).
    let split = trimmed
        .char_indices()
        .find(|&(i, c)| {
            !(c.is_ascii_digit()
                || c == '.'
                || ((c == '-' || c == '+')
                    && (i == 0 || matches!(trimmed.as_bytes()[i - 1], b'e' | b'E')))
                || ((c == 'e' || c == 'E')
                    && i > 0
                    && trimmed[i + 1..]
                        .starts_with(|n: char| n.is_ascii_digit() || n == '-' || n == '+')))
        })
        .map_or(trimmed.len(), |(i, _)| i);
    let (number, suffix) = trimmed.split_at(split);
    let suffix = suffix.trim().to_ascii_lowercase();
    let not_a_quantity = || {
        Error::input(
            field,
            format!(
                "`{text}` is not {} {kind}; write a number, optionally with a unit ({example})",
                if kind.starts_with(['a', 'e', 'i', 'o', 'u']) {
                    "an"
                } else {
                    "a"
                }
            ),
        )
    };
    let value: f64 = number.parse().map_err(|_| not_a_quantity())?;
    let unit = units
        .iter()
        .find(|u| u.suffixes.contains(&suffix.as_str()))
        .ok_or_else(not_a_quantity)?;
    let typed = value;
    let value = value * unit.to_base;
    if !value.is_finite() {
        return Err(Error::input(
            field,
            format!("`{text}` is not a finite number"),
        ));
    }
    Ok((value, typed, unit))
}

/// A quantity as typed: its value in the SI unit (m, m/s) and the unit it was written in, so
/// that a message about it can speak the user's unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// The value in the SI unit: metres for a length, m/s for a speed.
    pub si: f64,
    /// The unit typed, as bumpsim writes it (`ft`, `mph`); the default unit when none was typed
    /// (`m` for a length, `km/h` for a speed).
    pub unit: &'static str,
    /// How many SI units one `unit` is.
    pub factor: f64,
    /// The number as typed, in `unit` (`12` of `12ft`).
    pub typed: f64,
}

impl std::fmt::Display for Quantity {
    /// The quantity as it was typed, normalised: `12ft`, `30mph`, `0.06m`. Parsing this text
    /// gives the same quantity back.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}{}", self.typed, self.unit)
    }
}

impl Quantity {
    /// The value in the unit typed.
    pub fn in_unit(&self) -> f64 {
        self.typed
    }

    /// `value_si` in this quantity's unit, for a message: `12 ft`.
    pub fn show(&self, value_si: f64) -> String {
        format!(
            "{} {}",
            crate::error::num(value_si / self.factor),
            self.unit
        )
    }

    /// Checks `min_si ≤ si ≤ max_si` (both ends included, to the usual tolerance); the message
    /// gives the value and the range in the unit typed, and in SI beside it when that differs.
    pub fn check_range(&self, field: &str, min_si: f64, max_si: f64) -> Result<f64> {
        use crate::error::{at_least, at_most, num, num_apart};
        if at_least(self.si, min_si) && at_most(self.si, max_si) {
            return Ok(self.si);
        }
        let nearest = if self.si < min_si { min_si } else { max_si };
        let u = self.unit;
        let f = self.factor;
        let range = if max_si.is_finite() {
            format!("from {} {u} to {} {u}", num(min_si / f), num(max_si / f))
        } else {
            format!("at least {} {u}", num(min_si / f))
        };
        Err(Error::input(
            field,
            format!(
                "{} {u} is not allowed; it must be {range}",
                num_apart(self.si / f, nearest / f)
            ),
        ))
    }
}

/// The canonical name of each length unit, in the order of [`LENGTH_UNITS`].
const LENGTH_NAMES: &[&str] = &["in", "ft", "mm", "cm", "m"];
/// The canonical name of each speed unit, in the order of [`SPEED_UNITS`].
const SPEED_NAMES: &[&str] = &["km/h", "m/s", "mph"];

fn quantity(
    units: &[Unit],
    names: &[&'static str],
    (value, typed): (f64, f64),
    unit: &Unit,
) -> Quantity {
    let index = units
        .iter()
        .position(|u| std::ptr::eq(u, unit))
        .unwrap_or(0);
    Quantity {
        si: value,
        unit: names[index],
        factor: unit.to_base,
        typed,
    }
}

/// A length as typed: `4`, `4m`, `60cm`, `600mm`, `3in`, `12ft` (plain numbers are metres).
/// The terminal UI's form and the command line both read lengths with this.
pub fn parse_length(field: &str, text: &str) -> Result<Quantity> {
    let (value, typed, unit) = parse_unit(field, text, LENGTH_UNITS, "length", LENGTH_EXAMPLE)?;
    Ok(quantity(LENGTH_UNITS, LENGTH_NAMES, (value, typed), unit))
}

/// A speed as typed: `50` (km/h), `50km/h`, `13.9m/s`, `30mph`; `si` is in m/s.
pub fn parse_speed(field: &str, text: &str) -> Result<Quantity> {
    let (value, typed, unit) = parse_unit(field, text, SPEED_UNITS, "speed", SPEED_EXAMPLE)?;
    Ok(quantity(SPEED_UNITS, SPEED_NAMES, (value, typed), unit))
}

/// Writes `value_si` in `unit` (one of the names [`parse_length`] or [`parse_speed`] gives) so
/// that parsing the text gives the value back: the shortest decimal that round-trips in the
/// unit, then the unit.
pub fn format_in(value_si: f64, unit: &str) -> String {
    let factor = LENGTH_NAMES
        .iter()
        .position(|&n| n == unit)
        .map(|i| LENGTH_UNITS[i].to_base)
        .or_else(|| {
            SPEED_NAMES
                .iter()
                .position(|&n| n == unit)
                .map(|i| SPEED_UNITS[i].to_base)
        })
        .unwrap_or(1.0);
    format!("{}{unit}", value_si / factor)
}

const LENGTH_EXAMPLE: &str = "4, 4m, 60cm, 600mm, 3in, 12ft";
const SPEED_EXAMPLE: &str = "50, 50km/h, 13.9m/s, 30mph";

/// A length in metres: `4`, `4m`, `60cm`, `600mm`.
pub fn parse_length_m(field: &str, text: &str) -> Result<f64> {
    parse_with(field, text, LENGTH_UNITS, "length", LENGTH_EXAMPLE)
}

/// A speed in m/s from `50` (km/h), `50km/h`, `13.9m/s`, `30mph`.
pub fn parse_speed_mps(field: &str, text: &str) -> Result<f64> {
    parse_with(field, text, SPEED_UNITS, "speed", SPEED_EXAMPLE)
}

/// A duration in seconds: `0.001`, `1ms`, `500us`.
pub fn parse_time_s(field: &str, text: &str) -> Result<f64> {
    parse_with(field, text, TIME_UNITS, "time", "0.001, 1ms, 500us")
}

/// A frequency in Hz: `20`, `20Hz`, `0.5kHz`.
pub fn parse_frequency_hz(field: &str, text: &str) -> Result<f64> {
    parse_with(
        field,
        text,
        FREQUENCY_UNITS,
        "frequency",
        "20, 20Hz, 0.5kHz",
    )
}

/// An acceleration in m/s² from `4.9` (m/s²), `4.9m/s2` or `0.5g` (g = 9.81 m/s²).
pub fn parse_acceleration_mps2(field: &str, text: &str) -> Result<f64> {
    parse_with(
        field,
        text,
        ACCELERATION_UNITS,
        "acceleration",
        "4.9, 4.9m/s2, 0.5g",
    )
}

/// A plain number without a unit (vehicle parameters, which carry their unit in the key).
pub fn parse_number(field: &str, text: &str) -> Result<f64> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| Error::input(field, format!("`{text}` is not a number")))?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::input(
            field,
            format!("`{text}` is not a finite number"),
        ))
    }
}

/// A whole number in `min..=max`.
pub fn parse_count(field: &str, text: &str, min: u32, max: u32) -> Result<u32> {
    let out_of_range = || {
        Error::input(
            field,
            format!("`{text}` is not allowed; it must be a whole number from {min} to {max}"),
        )
    };
    let value: i64 = text.trim().parse().map_err(|_| out_of_range())?;
    u32::try_from(value)
        .ok()
        .filter(|v| (min..=max).contains(v))
        .ok_or_else(out_of_range)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn lengths_accept_metres_and_suffixes() {
        assert!(close(parse_length_m("h", "0.06").unwrap(), 0.06));
        assert!(close(parse_length_m("h", "6cm").unwrap(), 0.06));
        assert!(close(parse_length_m("h", " 6 cm ").unwrap(), 0.06));
        assert!(close(parse_length_m("h", "60mm").unwrap(), 0.06));
        assert!(close(parse_length_m("h", "4m").unwrap(), 4.0));
        assert!(close(parse_length_m("h", "4M").unwrap(), 4.0));
        assert!(close(parse_length_m("h", "6e-2").unwrap(), 0.06));
        assert!(close(parse_length_m("h", "6e-2m").unwrap(), 0.06));
        assert!(close(parse_length_m("h", "-1").unwrap(), -1.0));
    }

    #[test]
    fn lengths_accept_inches_and_feet_and_keep_the_unit_typed() {
        assert!(close(parse_length_m("h", "3in").unwrap(), 0.0762));
        assert!(close(parse_length_m("h", "12ft").unwrap(), 3.6576));
        assert!(close(parse_length_m("h", "12 feet").unwrap(), 3.6576));
        let q = parse_length("length", "12ft").unwrap();
        assert_eq!(
            (q.unit, q.typed, q.to_string()),
            ("ft", 12.0, "12ft".into())
        );
        let q = parse_length("length", "0.06").unwrap();
        assert_eq!((q.unit, q.typed), ("m", 0.06));
        let q = parse_speed("speed", "20 MPH").unwrap();
        assert_eq!((q.unit, q.typed), ("mph", 20.0));
        assert!(close(q.si, 8.9408));
        assert_eq!(parse_speed("speed", "30").unwrap().unit, "km/h");
    }

    #[test]
    fn a_range_refusal_speaks_the_unit_typed() {
        let q = parse_length("length", "700ft").unwrap();
        let err = q
            .check_range("length", 0.05, 200.0)
            .unwrap_err()
            .to_string();
        assert_eq!(
            err,
            "invalid length: 700 ft is not allowed; it must be from 0.164042 ft to 656.168 ft"
        );
        let q = parse_speed("speed", "200mph").unwrap();
        let err = q
            .check_range("speed", 0.0, 300.0 / 3.6)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("200 mph is not allowed") && err.contains("186.411 mph"),
            "{err}"
        );
        assert_eq!(
            parse_length("l", "4in")
                .unwrap()
                .check_range("l", 0.05, 200.0),
            Ok(0.1016)
        );
    }

    #[test]
    fn format_in_parses_back_to_the_value() {
        for (value, unit) in [
            (3.6576, "ft"),
            (0.0762, "in"),
            (8.9408, "mph"),
            (0.06, "mm"),
        ] {
            let text = format_in(value, unit);
            let back = parse_length_m("x", &text).or_else(|_| parse_speed_mps("x", &text));
            assert!(close(back.unwrap(), value), "{text}");
        }
    }

    #[test]
    fn speeds_accept_kmh_and_suffixes() {
        assert!(close(parse_speed_mps("v", "36").unwrap(), 10.0));
        assert!(close(parse_speed_mps("v", "36km/h").unwrap(), 10.0));
        assert!(close(parse_speed_mps("v", "13.9m/s").unwrap(), 13.9));
        assert!(close(parse_speed_mps("v", "10mph").unwrap(), 4.4704));
    }

    #[test]
    fn accelerations_accept_mps2_and_g() {
        assert!(close(parse_acceleration_mps2("a", "4.905").unwrap(), 4.905));
        assert!(close(parse_acceleration_mps2("a", "0.5g").unwrap(), 4.905));
        assert!(close(parse_acceleration_mps2("a", "3m/s²").unwrap(), 3.0));
        assert!(close(parse_acceleration_mps2("a", "3 m/s2").unwrap(), 3.0));
        assert!(parse_acceleration_mps2("a", "3 km").is_err());
    }

    #[test]
    fn times_accept_seconds_and_suffixes() {
        assert!(close(parse_time_s("dt", "0.001").unwrap(), 1e-3));
        assert!(close(parse_time_s("dt", "1ms").unwrap(), 1e-3));
        assert!(close(parse_time_s("dt", "250us").unwrap(), 2.5e-4));
    }

    #[test]
    fn frequencies_accept_hz_and_khz() {
        assert!(close(parse_frequency_hz("f", "20").unwrap(), 20.0));
        assert!(close(parse_frequency_hz("f", "20Hz").unwrap(), 20.0));
        assert!(close(parse_frequency_hz("f", "20 hz").unwrap(), 20.0));
        assert!(close(parse_frequency_hz("f", "0.5kHz").unwrap(), 500.0));
        for bad in ["x", "20s", "nan", "inf", ""] {
            let err = parse_frequency_hz("lowpass", bad).unwrap_err().to_string();
            assert!(err.starts_with("invalid lowpass:"), "{bad}: {err}");
        }
    }

    #[test]
    fn text_nan_and_unknown_units_are_errors_naming_the_field() {
        for bad in [
            "abc",
            "",
            "NaN",
            "inf",
            "4 parsecs",
            "4km",
            "1e999",
            "6cmm",
            "--4",
        ] {
            let err = parse_length_m("height", bad).unwrap_err();
            assert!(
                err.to_string().starts_with("invalid height:"),
                "{bad}: {err}"
            );
        }
        assert!(parse_speed_mps("speed", "50 km").is_err());
        assert!(parse_number("wheelbase_m", "nan").is_err());
        assert_eq!(parse_count("points", "3", 1, 10).unwrap(), 3);
        for bad in ["0", "-2", "2.5", "11", "x"] {
            let err = parse_count("points", bad, 1, 10).unwrap_err();
            assert!(err.to_string().contains("from 1 to 10"), "{err}");
        }
    }
}
