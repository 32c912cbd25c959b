//! JSON text for the command line. The objects themselves are the types of
//! [`crate::report::types`]; keys are stable (SPEC §6): scripts rely on them, so add keys
//! rather than rename them.

use serde::Serialize;

/// Pretty-printed JSON text with a trailing newline.
pub fn to_text<T: Serialize + ?Sized>(value: &T) -> String {
    let mut text = serde_json::to_string_pretty(value).expect("report types always serialize");
    text.push('\n');
    text
}
