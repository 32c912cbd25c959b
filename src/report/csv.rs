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

/// The per-vehicle columns of `bumpsim compare --csv FILE`, each prefixed with the vehicle's
/// name and a dot (`C.vertical_acceleration_mps2`), after the time column `t_s`.
pub const COMPARE_SERIES_COLUMNS: [&str; 11] = [
    "vertical_acceleration_mps2",
    "pitch_deg",
    "front_compression_m",
    "rear_compression_m",
    "front_tyre_load_n",
    "rear_tyre_load_n",
    "bounce_m",
    "front_wheel_m",
    "rear_wheel_m",
    "road_front_m",
    "road_rear_m",
];

/// Refuses series that do not line up: every run of a side-by-side CSV must share the first
/// one's time step. `runs` holds each vehicle's name and time step (s).
pub fn check_same_step(runs: &[(&str, f64)]) -> crate::error::Result<()> {
    let Some(&(first_name, first_step)) = runs.first() else {
        return Ok(());
    };
    match runs.iter().find(|(_, step)| *step != first_step) {
        None => Ok(()),
        Some(&(name, step)) => Err(crate::error::Error::input(
            "csv",
            format!(
                "{first_name} runs at a time step of {} ms and {name} at {} ms, so their samples do not line up; give one with --time-step",
                crate::error::num(first_step * 1e3),
                crate::error::num(step * 1e3)
            ),
        )),
    }
}

/// The names of the vehicles of a side-by-side CSV, two of one name told apart as `C`, `C#2`.
pub fn unique_names<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut unique: Vec<String> = Vec::new();
    for base in names {
        let (mut name, mut n) = (base.to_string(), 1);
        while unique.contains(&name) {
            n += 1;
            name = format!("{base}#{n}");
        }
        unique.push(name);
    }
    unique
}

/// The time series of several vehicles over one bump, side by side: `t_s`, then for each
/// vehicle, in order, the columns of [`COMPARE_SERIES_COLUMNS`]. The runs must share their
/// time step (they do unless enveloping with different tyre radii changes the road); a
/// shorter run (a shorter wheelbase ends sooner) leaves its cells empty after its last sample.
/// Two vehicles of the same name are told apart as `C`, `C#2`.
pub fn compare_series(
    runs: &[(&Scenario, &Response, &crate::model::assess::Assessment)],
) -> crate::error::Result<String> {
    let Some((_, first, _)) = runs.first() else {
        return Ok(String::new());
    };
    let steps: Vec<(&str, f64)> = runs
        .iter()
        .map(|(s, r, _)| (s.vehicle.name.as_str(), r.time_step_s))
        .collect();
    check_same_step(&steps)?;
    let names = unique_names(steps.iter().map(|(name, _)| *name));
    let longest = runs.iter().map(|(_, r, _)| r.len()).max().unwrap_or(0);
    let t_s = &runs
        .iter()
        .find(|(_, r, _)| r.len() == longest)
        .map_or(first, |(_, r, _)| r)
        .t_s;
    let mut out = String::with_capacity(longest * runs.len() * 200);
    out.push_str("t_s");
    for name in &names {
        for column in COMPARE_SERIES_COLUMNS {
            out.push(',');
            out.push_str(&csv_text(&format!("{name}.{column}")));
        }
    }
    out.push('\n');
    let arms: Vec<[f64; 2]> = runs
        .iter()
        .map(|(s, _, _)| {
            let [f, r] = crate::model::tyre::tyre_axles(&s.vehicle);
            let to_rad = std::f64::consts::PI / 180.0;
            [f.arm_m * to_rad, r.arm_m * to_rad]
        })
        .collect();
    for (k, t) in t_s.iter().enumerate().take(longest) {
        let _ = write!(out, "{t}");
        for ((_, r, a), arm) in runs.iter().zip(&arms) {
            if k >= r.len() {
                out.push_str(&",".repeat(COMPARE_SERIES_COLUMNS.len()));
                continue;
            }
            let body = r.bounce_m[k];
            let pitch = r.pitch_deg[k];
            let _ = write!(
                out,
                ",{},{},{},{},{},{},{},{},{},{},{}",
                r.vertical_acceleration_mps2[k],
                pitch,
                r.front_compression_m[k],
                r.rear_compression_m[k],
                a.front_tyre_load_n[k],
                a.rear_tyre_load_n[k],
                body,
                r.front_compression_m[k] + body + arm[0] * pitch,
                r.rear_compression_m[k] + body + arm[1] * pitch,
                r.road_front_m[k],
                r.road_rear_m[k],
            );
        }
        out.push('\n');
    }
    Ok(out)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::{Bump, ProfileMode};
    use crate::presets;

    #[test]
    fn the_compare_series_lines_up_the_vehicles_and_places_the_wheels_where_the_loads_say() {
        let runs: Vec<_> = ["A", "D", "A"]
            .iter()
            .map(|v| {
                let s = Scenario::new(
                    presets::vehicle(v).unwrap(),
                    Bump::Circular {
                        length_m: 0.9,
                        height_m: 0.1,
                    },
                    ProfileMode::Exact,
                    30.0,
                );
                let r = crate::simulate(&s).unwrap();
                let a = crate::assess(&s.vehicle, &r);
                (s, r, a)
            })
            .collect();
        let refs: Vec<_> = runs.iter().map(|(s, r, a)| (s, r, a)).collect();
        let text = compare_series(&refs).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        assert_eq!(header.len(), 1 + 3 * COMPARE_SERIES_COLUMNS.len());
        assert_eq!(header[1], "A.vertical_acceleration_mps2");
        assert_eq!(header[12], "D.vertical_acceleration_mps2");
        assert_eq!(header[23], "A#2.vertical_acceleration_mps2");
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        let longest = runs.iter().map(|(_, r, _)| r.len()).max().unwrap();
        assert_eq!(rows.len(), longest);
        // The wheel is where the tyre's deflection puts it: z_u = road − (F − F₀)/k₂.
        let (s, r, _) = &runs[1];
        let [front, rear] = crate::model::tyre::tyre_axles(&s.vehicle);
        let col = |name: &str| {
            header
                .iter()
                .position(|h| *h == format!("D.{name}"))
                .unwrap()
        };
        for k in (0..r.len()).step_by(97) {
            let cell = |name: &str| rows[k][col(name)].parse::<f64>().unwrap();
            for (axle, wheel, load, road) in [
                (front, "front_wheel_m", "front_tyre_load_n", "road_front_m"),
                (rear, "rear_wheel_m", "rear_tyre_load_n", "road_rear_m"),
            ] {
                let from_load =
                    cell(road) - (cell(load) - axle.static_load_n) / axle.tyre_stiffness_n_per_m;
                assert!((cell(wheel) - from_load).abs() < 1e-12, "{k} {wheel}");
            }
            assert_eq!(rows[k][0].parse::<f64>().unwrap(), r.t_s[k]);
        }
        // A's run is shorter (shorter wheelbase): empty cells after its end.
        let a_len = runs[0].1.len();
        if a_len < longest {
            assert_eq!(rows[a_len][1], "");
        }
    }
}
