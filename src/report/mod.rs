//! Results as text for the command line: readable tables, JSON objects and CSV series.
//!
//! Every function here formats numbers that [`crate::simulate`] computed; none computes physics.

pub mod bumps;
pub mod check;
pub mod csv;
pub mod design;
pub mod full;
pub mod json;
pub mod map;
pub mod safety;
pub mod sweep;
pub mod table;
pub mod types;
pub mod validation;

pub use crate::format::{printable, trim_float};

use crate::model::road::{Bump, ProfileMode};
use crate::model::scenario::Scenario;
use crate::presets;
use crate::reference::{self, Table2Row};

/// A closing line for tables computed with `--lowpass`.
pub fn lowpass_note(lowpass_hz: Option<f64>) -> String {
    lowpass_hz.map_or(String::new(), |hz| {
        format!(
            "\nvertical acceleration low-passed at {} Hz (zero-phase 2nd-order Butterworth) before its peak\n",
            trim_float(hz)
        )
    })
}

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
