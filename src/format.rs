//! Numbers and names written for people: the shared formatting of the command line's tables
//! and messages and of the terminal UI. Nothing here knows about either front end.

use std::borrow::Cow;

/// Text from a file or the user (a vehicle's name and description, a bump preset's name, a
/// file name) made safe to print in a table, a message or the terminal UI: control characters
/// (ESC, BEL, newline, …) and other invisible ones (text-direction controls, unassigned code
/// points) are written as Rust escapes (`\u{1b}`, `\u{7}`, `\n`), so a name cannot clear the
/// screen, ring the bell, start a new line or hide among other names. Printable Unicode, quotes
/// and backslashes stay as they are. JSON needs none of this (serde escapes it).
pub fn printable(text: &str) -> Cow<'_, str> {
    if text.chars().all(is_printable) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if is_printable(c) {
            out.push(c);
        } else {
            out.extend(c.escape_debug());
        }
    }
    Cow::Owned(out)
}

/// Whether Rust's `escape_debug` leaves `c` as it is (quotes and the backslash aside, which it
/// escapes for string literals only). A combining mark is printable here: it belongs to the
/// letter before it.
fn is_printable(c: char) -> bool {
    if matches!(c, '\\' | '\'' | '"') {
        return true;
    }
    // `str::escape_debug` escapes a combining mark only at the start of the string: put one
    // space in front and see whether `c` comes out as itself.
    let mut buffer = [0u8; 5];
    buffer[0] = b' ';
    let len = 1 + c.encode_utf8(&mut buffer[1..]).len();
    std::str::from_utf8(&buffer[..len]).is_ok_and(|pair| pair.escape_debug().count() == 2)
}

/// A number with at most 6 decimals and no trailing zeros (`4`, `0.06`, `13.889`).
pub fn trim_float(value: f64) -> String {
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_and_invisible_characters_are_escaped_and_the_rest_kept() {
        assert_eq!(printable("C-custom"), "C-custom");
        assert!(matches!(printable("名前 Citroën"), Cow::Borrowed(_)));
        assert_eq!(printable("a\u{1b}[2Jb\u{7}"), "a\\u{1b}[2Jb\\u{7}");
        assert_eq!(printable("one\ntwo\tthree\r"), "one\\ntwo\\tthree\\r");
        assert_eq!(printable("\u{9b}31m"), "\\u{9b}31m", "the 8-bit CSI too");
        assert_eq!(printable("abc\u{202e}fed"), "abc\\u{202e}fed");
        assert_eq!(
            printable("it's \"quoted\" \\ here"),
            "it's \"quoted\" \\ here"
        );
        // A combining accent stays with its letter (e + U+0301), even first.
        assert_eq!(printable("e\u{301}"), "e\u{301}");
        assert_eq!(printable("\u{301}"), "\u{301}");
        assert_eq!(printable("🚗 ü ß"), "🚗 ü ß");
    }

    #[test]
    fn numbers_lose_trailing_zeros_and_the_sign_of_zero() {
        assert_eq!(trim_float(4.0), "4");
        assert_eq!(trim_float(0.06), "0.06");
        assert_eq!(trim_float(13.888_888_9), "13.888889");
        assert_eq!(trim_float(-0.000_000_1), "0");
        assert_eq!(trim_float(-2.5), "-2.5");
    }
}
