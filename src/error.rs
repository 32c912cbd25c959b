//! Errors are values: every failure names what was wrong and, for a number, the allowed range.

use std::path::PathBuf;

/// Everything that can go wrong while building or running a scenario.
///
/// Each variant displays as a single line suitable for stderr or a status bar: control
/// characters that came in with the user's text (a newline, an escape sequence) are shown
/// escaped (`\n`, `\u{1b}`), never sent raw to the terminal.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A value outside its allowed range, or text where a number belongs.
    #[error("invalid {}: {}", Escaped(field), Escaped(message))]
    Input {
        /// The name of the field as the user typed or saw it (`height`, `front.damping_ns_per_m`).
        field: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// A vehicle, bump or validation file that cannot be used.
    #[error(
        "{}{}: {}",
        Escaped(&path.display().to_string()),
        line.map(|l| format!(":{l}")).unwrap_or_default(),
        Escaped(message)
    )]
    File {
        /// The file that was read.
        path: PathBuf,
        /// The 1-based line the problem is on, when known.
        line: Option<usize>,
        /// What is wrong (names the key when one is to blame).
        message: String,
    },
    /// A computation whose result would not be a finite number (an overflowing matrix
    /// exponential, a NaN in a series): reported instead of a wrong value.
    #[error("cannot compute a result: {0}")]
    Numerical(String),
}

/// Text with its control characters escaped as Rust writes them (`\n`, `\t`, `\u{0}`).
struct Escaped<'a>(&'a str);

impl std::fmt::Display for Escaped<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use std::fmt::Write;
        for c in self.0.chars() {
            if c.is_control() {
                write!(f, "{}", c.escape_default())?;
            } else {
                f.write_char(c)?;
            }
        }
        Ok(())
    }
}

impl Error {
    /// An out-of-range or unparsable input value.
    pub fn input(field: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Input {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl Error {
    /// A computation that did not give a finite result.
    pub fn numerical(message: impl Into<String>) -> Self {
        Error::Numerical(message.into())
    }
}

/// Result alias used across the crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Rejects NaN and infinities before any range check, so that the message is about the real problem.
pub(crate) fn require_finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::input(
            field,
            format!("{} is not a finite number", num(value)),
        ))
    }
}

/// `value > 0` and finite.
pub(crate) fn require_positive(field: &str, value: f64, unit: &str) -> Result<f64> {
    require_finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::input(
            field,
            format!(
                "{} {unit} is not allowed; it must be greater than 0 {unit}",
                num(value)
            ),
        ))
    }
}

/// `min ≤ value ≤ max` (both ends included, see [`at_most`]) and finite; the message names the
/// field, the value and the range in `unit`.
pub(crate) fn require_range(
    field: &str,
    value: f64,
    unit: &str,
    min: f64,
    max: f64,
) -> Result<f64> {
    require_finite(field, value)?;
    if at_least(value, min) && at_most(value, max) {
        Ok(value)
    } else {
        let nearest = if value < min { min } else { max };
        Err(Error::input(
            field,
            format!(
                "{} {unit} is not allowed; it must be from {} {unit} to {} {unit}",
                num_apart(value, nearest),
                num(min),
                num(max)
            ),
        ))
    }
}

/// A number for a message: at most six significant digits, no trailing zeros, and scientific
/// notation outside 0.001–10⁷ (`30`, `0.0625`, `1e-50`, `2.5e+20`), so that a message never
/// prints 300 digits or `30.000000000000004`.
pub fn num(value: f64) -> String {
    num_to(value, 6)
}

/// [`num`] for a value refused against a limit: with as many more digits (up to 15) as it takes
/// for the two to read differently, so that "300.0001 km/h is not allowed; … at most 300 km/h"
/// never reads "300 km/h is not allowed".
pub fn num_apart(value: f64, limit: f64) -> String {
    let limit_text = num(limit);
    (6..=15)
        .map(|digits| num_to(value, digits))
        .find(|text| *text != limit_text)
        .unwrap_or_else(|| num_to(value, 17))
}

/// [`num`] with `digits` significant digits.
fn num_to(value: f64, digits: i32) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    if value == 0.0 {
        return "0".to_string();
    }
    let magnitude = value.abs();
    if (1e-3..1e7).contains(&magnitude) {
        // Six significant digits: the decimals left after the integer digits.
        let integer_digits = magnitude.log10().floor() as i32 + 1;
        let decimals = (digits - integer_digits).clamp(0, 20) as usize;
        let text = format!("{value:.decimals$}");
        let text = if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.')
        } else {
            &text
        };
        if text == "-0" {
            "0".into()
        } else {
            text.into()
        }
    } else {
        let text = format!("{value:.*e}", (digits - 1) as usize);
        let (mantissa, exponent) = text
            .split_once('e')
            .expect("`e` formatting has an exponent");
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        let exponent: i32 = exponent
            .parse()
            .expect("`e` formatting has an integer exponent");
        if exponent > 0 {
            format!("{mantissa}e+{exponent}")
        } else {
            format!("{mantissa}e{exponent}")
        }
    }
}

/// `value ≤ limit`, allowing for the last-digit rounding of a unit conversion, so that a bound
/// is inclusive in the unit the user typed (300 km/h → m/s → km/h is 300.00000000000006).
pub fn at_most(value: f64, limit: f64) -> bool {
    value <= limit + limit.abs() * 1e-12
}

/// `value ≥ limit`, with the same allowance as [`at_most`].
pub fn at_least(value: f64, limit: f64) -> bool {
    value >= limit - limit.abs() * 1e-12
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(num(30.000000000000004), "30");
        assert_eq!(num(0.0625), "0.0625");
        assert_eq!(num(1e-50), "1e-50");
        assert_eq!(num(-2.5e20), "-2.5e+20");
        assert_eq!(num(1e300), "1e+300");
        assert_eq!(num(0.108), "0.108");
        assert_eq!(num(123456.7), "123457");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(4.9e-324), "4.94066e-324");
        assert_eq!(num(f64::INFINITY), "inf");
        assert_eq!(num_apart(300.0001, 300.0), "300.0001");
        assert_eq!(num_apart(1.0000000001, 1.0), "1.0000000001");
        assert_eq!(num_apart(0.04999999, 0.05), "0.04999999");
        assert_eq!(num_apart(1e-50, 10.0), "1e-50");
    }

    #[test]
    fn bounds_are_inclusive_through_a_unit_conversion() {
        let kmh = 300.0 * (1.0 / 3.6) * 3.6;
        assert!(kmh > 300.0);
        assert!(at_most(kmh, 300.0));
        assert!(!at_most(300.001, 300.0));
        assert!(at_least(0.1 * 3.0, 0.3));
        assert!(!at_least(0.29, 0.3));
    }

    #[test]
    fn control_characters_in_a_message_are_shown_escaped_on_one_line() {
        // Found by fuzzing the unit parser: `50 k` followed by a newline and a NUL.
        let err = crate::units::parse_length_m("length", "50 k\n\0").unwrap_err();
        assert_eq!(
            err.to_string(),
            "invalid length: `50 k\\n\\u{0}` is not a length; write a number, optionally with a unit (4, 4m, 60cm, 600mm, 3in, 12ft)"
        );
        let err = Error::File {
            path: PathBuf::from("a\rb.toml"),
            line: Some(3),
            message: "key `x\u{1b}[2J`: é\tbad".into(),
        };
        assert_eq!(err.to_string(), "a\\rb.toml:3: key `x\\u{1b}[2J`: é\\tbad");
    }
}
