//! CSV output: the time series of a run, and one row per vehicle for a comparison.

use std::fmt::Write;

use crate::model::response::Response;
use crate::model::scenario::Scenario;

/// Columns of `bumpsim run --format csv`, in order (SPEC §6).
pub const SERIES_HEADER: &str = "t_s,vertical_acceleration_mps2,pitch_deg,front_compression_m,rear_compression_m,road_front_m,road_rear_m";

/// Columns added after [`SERIES_HEADER`] with the non-linear suspension.
pub const SUSPENSION_HEADER: &str = ",front_stop_force_n,rear_stop_force_n,front_damper_force_n,rear_damper_force_n,front_tyre_load_n,rear_tyre_load_n";

/// The time series, one row per sample. Numbers use the shortest text that reads back to the
/// same `f64`. With the non-linear suspension each row goes on with the stop, damper and tyre
/// forces ([`SUSPENSION_HEADER`]).
pub fn series(response: &Response) -> String {
    let mut out = String::with_capacity(response.len() * 96);
    out.push_str(SERIES_HEADER);
    if response.forces.is_some() {
        out.push_str(SUSPENSION_HEADER);
    }
    out.push('\n');
    for k in 0..response.len() {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{}",
            response.t_s[k],
            response.vertical_acceleration_mps2[k],
            response.pitch_deg[k],
            response.front_compression_m[k],
            response.rear_compression_m[k],
            response.road_front_m[k],
            response.road_rear_m[k],
        );
        if let Some(f) = &response.forces {
            out.pop();
            let _ = writeln!(
                out,
                ",{},{},{},{},{},{}",
                f.front.stop_force_n[k],
                f.rear.stop_force_n[k],
                f.front.damper_force_n[k],
                f.rear.damper_force_n[k],
                f.front.tyre_load_n[k],
                f.rear.tyre_load_n[k],
            );
        }
    }
    out
}

/// Columns of `bumpsim compare --format csv`.
pub const PEAKS_HEADER: &str = "vehicle,length_m,height_m,speed_kmh,vertical_acceleration_mps2,pitch_deg,front_compression_m,rear_compression_m,peak_count,settling_time_s,paper_vertical_acceleration_mps2,paper_pitch_deg,paper_front_compression_m,paper_rear_compression_m";

/// One row per scenario with its peaks and, where the paper has them, the paper's values.
pub fn peaks(results: &[(Scenario, Response)]) -> String {
    let mut out = String::new();
    out.push_str(PEAKS_HEADER);
    out.push('\n');
    for (scenario, response) in results {
        let p = &response.peaks;
        let paper = super::paper_table2_row(scenario);
        let paper_cells = paper.map_or_else(
            || ",,,".to_string(),
            |row| {
                format!(
                    "{},{},{},{}",
                    row.vertical_acceleration_mps2,
                    row.pitch_deg,
                    row.front_compression_m,
                    row.rear_compression_m
                )
            },
        );
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{}",
            csv_text(&scenario.vehicle.name),
            scenario.bump.length_m(),
            scenario.bump.height_m(),
            scenario.speed_kmh(),
            p.vertical_acceleration.value,
            p.pitch.value,
            p.front_compression.value,
            p.rear_compression.value,
            response.oscillation.peak_count,
            response
                .oscillation
                .settling_time_s
                .map(|s| s.to_string())
                .unwrap_or_default(),
            paper_cells,
        );
    }
    out
}

/// Quotes a text cell when it holds a comma, quote or newline (RFC 4180).
pub fn csv_text(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}
