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

/// Result alias used across the crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Rejects NaN and infinities before any range check, so that the message is about the real problem.
pub(crate) fn require_finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::input(
            field,
            format!("{value} is not a finite number"),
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
            format!("{value} {unit} is not allowed; it must be greater than 0 {unit}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_in_a_message_are_shown_escaped_on_one_line() {
        // Found by fuzzing the unit parser: `50 k` followed by a newline and a NUL.
        let err = crate::units::parse_length_m("length", "50 k\n\0").unwrap_err();
        assert_eq!(
            err.to_string(),
            "invalid length: `50 k\\n\\u{0}` is not a length; write a number, optionally with a unit (4, 4m, 60cm, 600mm)"
        );
        let err = Error::File {
            path: PathBuf::from("a\rb.toml"),
            line: Some(3),
            message: "key `x\u{1b}[2J`: é\tbad".into(),
        };
        assert_eq!(err.to_string(), "a\\rb.toml:3: key `x\\u{1b}[2J`: é\\tbad");
    }
}
