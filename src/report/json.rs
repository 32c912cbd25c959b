//! The JSON interface of `bumpsim run` and `bumpsim compare` (SPEC §6). Keys are stable:
//! scripts rely on them, so add keys rather than rename them.

use serde::Serialize;
use serde_json::{Value, json};

use crate::model::response::Response;
use crate::model::road::{Bump, Geometry, ProfileMode};
use crate::model::scenario::Scenario;
use crate::model::vehicle::Vehicle;
use crate::report::paper_table2_row;

/// The vehicle with its derived axle positions beside every parameter.
#[derive(Serialize)]
struct VehicleReport<'a> {
    #[serde(flatten)]
    vehicle: &'a Vehicle,
    cg_to_front_axle_m: f64,
    cg_to_rear_axle_m: f64,
}

/// The bump's shape and dimensions, with the derived geometry and the profile mode. Every
/// shape has `length_m` (along the road) and `height_m` (the crest), `area_m2` and
/// `max_slope`; the circular bump adds `radius_m` and `alpha_deg`.
pub fn bump_value(bump: &Bump, profile: ProfileMode) -> Value {
    let mut value = serde_json::to_value(bump).expect("a bump is plain data");
    let object = value
        .as_object_mut()
        .expect("a bump serializes as an object");
    if !object.contains_key("length_m") {
        object.insert("length_m".into(), json!(bump.length_m()));
    }
    if !object.contains_key("height_m") {
        object.insert("height_m".into(), json!(bump.height_m()));
    }
    let geometry = bump.geometry().ok();
    if let Some(geometry) = &geometry {
        if let Geometry::Circular(g) = geometry {
            object.insert("radius_m".into(), json!(g.radius_m));
            object.insert("alpha_deg".into(), json!(g.alpha_deg()));
        }
        object.insert("area_m2".into(), json!(geometry.area_m2()));
    }
    let (mode, points) = match profile {
        ProfileMode::Exact => ("exact", None),
        ProfileMode::Paper { points_per_half } => ("paper", Some(points_per_half)),
    };
    object.insert("profile".into(), json!(mode));
    object.insert("points_per_half".into(), json!(points));
    if let Some(geometry) = &geometry {
        object.insert("max_slope".into(), json!(geometry.max_slope()));
    }
    value
}

/// [`bump_value`] with `enveloping` (whether the tyre enveloping filter is on) and, when it is,
/// `tyre_radius_m`.
pub fn road_value(scenario: &Scenario) -> Value {
    let mut value = bump_value(&scenario.bump, scenario.profile);
    if let Some(object) = value.as_object_mut() {
        object.insert("enveloping".into(), json!(scenario.enveloping));
        object.insert(
            "tyre_radius_m".into(),
            json!(
                scenario
                    .enveloping
                    .then_some(scenario.vehicle.tyre_radius_m)
            ),
        );
    }
    value
}

/// The object `bumpsim run --format json` prints for one simulated scenario.
pub fn run_value(scenario: &Scenario, response: &Response) -> Value {
    let p = &response.peaks;
    let o = &response.oscillation;
    let paper = paper_table2_row(scenario).map(|row| {
        json!({
            "vertical_acceleration_mps2": row.vertical_acceleration_mps2,
            "pitch_deg": row.pitch_deg,
            "front_compression_m": row.front_compression_m,
            "rear_compression_m": row.rear_compression_m,
        })
    });
    json!({
        "vehicle": VehicleReport {
            vehicle: &scenario.vehicle,
            cg_to_front_axle_m: scenario.vehicle.cg_to_front_axle_m(),
            cg_to_rear_axle_m: scenario.vehicle.cg_to_rear_axle_m(),
        },
        "bump": road_value(scenario),
        "speed_kmh": scenario.speed_kmh(),
        "speed_mps": scenario.speed_mps,
        "time_step_s": response.time_step_s,
        "samples": response.len(),
        "duration_s": response.t_s.last().copied().unwrap_or(0.0),
        "wheel_events_s": response.events,
        "peaks": {
            "vertical_acceleration_mps2": p.vertical_acceleration.value,
            "pitch_deg": p.pitch.value,
            "front_compression_m": p.front_compression.value,
            "rear_compression_m": p.rear_compression.value,
        },
        "peak_times_s": {
            "vertical_acceleration_mps2": p.vertical_acceleration.time_s,
            "pitch_deg": p.pitch.time_s,
            "front_compression_m": p.front_compression.time_s,
            "rear_compression_m": p.rear_compression.time_s,
        },
        "lowpass": lowpass_value(response),
        "oscillation": {
            "band_mps2": o.band_mps2,
            "peak_count": o.peak_count,
            "front_peak_count": o.front_peak_count,
            "rear_peak_count": o.rear_peak_count,
            "settling_time_s": o.settling_time_s,
        },
        "paper_table2": paper,
    })
}

/// The low-pass applied to the vertical acceleration (`null` when none): its cutoff, and the
/// peak as simulated, before filtering. `peaks`, `peak_times_s` and `oscillation` then describe
/// the filtered acceleration.
pub fn lowpass_value(response: &Response) -> Value {
    match &response.lowpass {
        None => Value::Null,
        Some(applied) => json!({
            "cutoff_hz": applied.cutoff_hz,
            "filter": crate::model::filter::LOWPASS_DESCRIPTION,
            "signal": "vertical_acceleration_mps2",
            "unfiltered_vertical_acceleration_mps2": applied.unfiltered_peak.value,
            "unfiltered_peak_time_s": applied.unfiltered_peak.time_s,
        }),
    }
}

/// Pretty-printed JSON text with a trailing newline.
pub fn to_text(value: &Value) -> String {
    let mut text = serde_json::to_string_pretty(value).expect("JSON values always serialize");
    text.push('\n');
    text
}
