//! Results as text for the command line: readable tables, JSON objects and CSV series.
//!
//! Every function here formats numbers that [`crate::simulate`] computed; none computes physics.

pub mod bumps;
pub mod check;
pub mod csv;
pub mod json;
pub mod safety;
pub mod sweep;
pub mod table;
pub mod validation;

use std::borrow::Cow;

use crate::model::road::{Bump, ProfileMode};
use crate::model::scenario::Scenario;
use crate::presets;
use crate::reference::{self, Table2Row};

/// A short description of the bump and how it is fed to the model, e.g.
/// `circular 4 m × 0.06 m (R 33.363 m, α 3.436°), exact profile`.
pub fn describe_bump(bump: &Bump, profile: ProfileMode) -> String {
    let slope = bump
        .geometry()
        .map(|g| format!("steepest slope {}", g.max_slope_text()))
        .unwrap_or_default();
    let shape = match bump {
        &Bump::Circular { length_m, height_m } => {
            let geometry = crate::CircularSegment::new(length_m, height_m)
                .map(|g| format!(" (R {:.3} m, α {:.3}°)", g.radius_m, g.alpha_deg()))
                .unwrap_or_default();
            format!(
                "circular {} m × {} m{geometry}",
                trim_float(length_m),
                trim_float(height_m)
            )
        }
        &Bump::Parabolic { length_m, height_m } | &Bump::Cosine { length_m, height_m } => {
            format!(
                "{} {} m × {} m ({slope})",
                bump.shape().name(),
                trim_float(length_m),
                trim_float(height_m)
            )
        }
        &Bump::FlatTop {
            height_m,
            ramp_length_m,
            plateau_length_m,
            ramp_shape,
        } => format!(
            "flat-top {} m high, {} ramps {} m ({slope}), plateau {} m, {} m long",
            trim_float(height_m),
            ramp_shape.name(),
            trim_float(ramp_length_m),
            trim_float(plateau_length_m),
            trim_float(bump.length_m())
        ),
        Bump::Profile(table) => format!(
            "profile {} ({} points), {} m × {} m ({slope})",
            printable(&table.source),
            table.points().len(),
            trim_float(table.length_m()),
            trim_float(table.height_m())
        ),
    };
    if !matches!(bump, Bump::Circular { .. }) && profile == ProfileMode::Exact {
        return shape;
    }
    let mode = match profile {
        ProfileMode::Exact => "exact profile".to_string(),
        ProfileMode::Paper { points_per_half } => {
            format!("paper profile, {points_per_half} segments per half")
        }
    };
    format!("{shape}, {mode}")
}

/// [`describe_bump`] for a scenario, with the tyre enveloping when it is on.
pub fn describe_road(scenario: &Scenario) -> String {
    let mut text = describe_bump(&scenario.bump, scenario.profile);
    if scenario.enveloping {
        text.push_str(&format!(
            ", tyre enveloping (r {} m)",
            trim_float(scenario.vehicle.tyre_radius_m)
        ));
    }
    text
}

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

/// The paper's Table 2 row for this scenario's vehicle, when the scenario is the one the table
/// was computed for: the 4 m × 6 cm bump at 50 km/h and an unmodified built-in category.
pub fn paper_table2_row(scenario: &Scenario) -> Option<Table2Row> {
    // The paper's model has a point contact: an enveloping tyre is not its scenario.
    let same_bump = scenario.bump == reference::TABLE_2_BUMP && !scenario.enveloping;
    let same_speed = (scenario.speed_kmh() - reference::TABLE_2_SPEED_KMH).abs() < 1e-9;
    if !(same_bump && same_speed) {
        return None;
    }
    let preset = presets::vehicle(&scenario.vehicle.name).ok()?;
    if preset != scenario.vehicle {
        return None;
    }
    reference::TABLE_2
        .iter()
        .copied()
        .find(|row| row.category == preset.name)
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
}
