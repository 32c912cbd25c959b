//! The reports of a full-vehicle run (`bumpsim run --model full`): the JSON object, the table
//! and the CSV time series. They keep the half-car report's keys and meanings where the two
//! models share them and add roll and one entry per wheel.

use std::fmt::Write as _;

use serde::Serialize;

use crate::model::comfort::Comfort;
use crate::model::fullcar::{Corner, FullAssessment, FullResponse, FullScenario};
use crate::model::metrics::Oscillation;
use crate::model::road::Lateral;
use crate::model::safety::WheelSafety;
use crate::model::scenario::WheelEvents;
use crate::report::types::{BumpReport, RoadReport, SignalValues, VehicleReport};

/// The roll of the body: its largest angle and rate, with their times.
#[derive(Debug, Clone, Serialize)]
pub struct RollReport {
    pub max_abs_deg: f64,
    pub max_abs_time_s: f64,
    pub max_abs_rate_deg_per_s: f64,
    pub max_abs_rate_time_s: f64,
}

/// One wheel of a full-vehicle run.
#[derive(Debug, Clone, Serialize)]
pub struct WheelReport<'a> {
    /// `front-left`, `front-right`, `rear-left`, `rear-right`.
    pub wheel: &'static str,
    /// The wheel's lateral position from the bump's centre line, left positive (m).
    pub lateral_position_m: f64,
    /// The highest road the wheel met (m): 0 when it missed the bump.
    pub max_road_m: f64,
    /// Its largest suspension compression (m) and when.
    pub max_compression_m: f64,
    pub max_compression_time_s: f64,
    /// Loads, lift-off and stops, as the half-car's `safety.front`.
    #[serde(flatten)]
    pub safety: &'a WheelSafety,
}

/// One occupant point of a full-vehicle run.
#[derive(Debug, Clone, Serialize)]
pub struct OccupantReport<'a> {
    pub name: &'a str,
    pub x_m: f64,
    pub y_m: f64,
    pub z_m: f64,
    /// max |z̈ − x·θ̈ + y·φ̈| at the point (m/s²) and when.
    pub max_abs_acceleration_mps2: f64,
    pub max_abs_time_s: f64,
    /// ISO 2631-1 at the point, as the run's `comfort`.
    pub comfort: &'a Comfort,
}

/// What `bumpsim run --model full --format json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct FullRunReport<'a> {
    pub model: &'static str,
    pub vehicle: VehicleReport<'a>,
    pub bump: RoadReport<'a>,
    /// How the bump extends across the road.
    pub lateral: &'a Lateral,
    /// The vehicle's centre line minus the bump's, left positive (m).
    pub offset_m: f64,
    pub speed_kmh: f64,
    pub speed_mps: f64,
    pub time_step_s: f64,
    pub samples: usize,
    pub duration_s: f64,
    pub wheel_events_s: &'a WheelEvents,
    /// The half-car's four peaks; front and rear compression of the axle means.
    pub peaks: SignalValues,
    pub peak_times_s: SignalValues,
    pub oscillation: &'a Oscillation,
    pub roll: RollReport,
    pub tyre_contact: &'static str,
    pub wheels: Vec<WheelReport<'a>>,
    /// Every lift-off and stop strike, in words, in time order.
    pub warnings: Vec<String>,
    pub comfort: &'a Comfort,
    /// The vehicle's occupant points (empty when its file has none).
    pub occupants: Vec<OccupantReport<'a>>,
    /// The name of the point with the largest MTVV; `null` without points.
    pub worst_occupant: Option<&'a str>,
}

impl<'a> FullRunReport<'a> {
    pub fn new(
        full: &'a FullScenario,
        response: &'a FullResponse,
        assessment: &'a FullAssessment,
        preset: Option<&'a str>,
    ) -> FullRunReport<'a> {
        let scenario = &full.scenario;
        let r = &response.response;
        let p = &response.peaks;
        FullRunReport {
            model: "full",
            vehicle: VehicleReport::new(&scenario.vehicle),
            bump: RoadReport {
                bump: BumpReport::new(&scenario.bump, scenario.profile),
                enveloping: scenario.enveloping,
                tyre_radius_m: scenario
                    .enveloping
                    .then_some(scenario.vehicle.tyre_radius_m),
                preset,
            },
            lateral: &full.lateral,
            offset_m: full.offset_m,
            speed_kmh: scenario.speed_kmh(),
            speed_mps: scenario.speed_mps,
            time_step_s: r.time_step_s,
            samples: r.len(),
            duration_s: r.t_s.last().copied().unwrap_or(0.0),
            wheel_events_s: &r.events,
            peaks: SignalValues::peaks(&r.peaks),
            peak_times_s: SignalValues::peak_times(&r.peaks),
            oscillation: &r.oscillation,
            roll: RollReport {
                max_abs_deg: p.roll_deg.value,
                max_abs_time_s: p.roll_deg.time_s,
                max_abs_rate_deg_per_s: p.roll_rate_deg_per_s.value,
                max_abs_rate_time_s: p.roll_rate_deg_per_s.time_s,
            },
            tyre_contact: r.tyre_contact.name(),
            wheels: Corner::ALL
                .iter()
                .map(|&c| {
                    let i = c.index();
                    WheelReport {
                        wheel: c.name(),
                        lateral_position_m: response.wheel_lateral_m[i],
                        max_road_m: response.road_m[i].iter().fold(0.0, |m: f64, &v| m.max(v)),
                        max_compression_m: p.compression_m[i].value,
                        max_compression_time_s: p.compression_m[i].time_s,
                        safety: assessment.safety.wheel(c),
                    }
                })
                .collect(),
            warnings: assessment
                .safety
                .warnings()
                .iter()
                .map(|w| w.to_string())
                .collect(),
            comfort: &assessment.comfort,
            occupants: assessment
                .occupants
                .iter()
                .map(|ride| OccupantReport {
                    name: &ride.occupant.name,
                    x_m: ride.occupant.x_m,
                    y_m: ride.occupant.y_m,
                    z_m: ride.occupant.z_m,
                    max_abs_acceleration_mps2: ride.peak.value,
                    max_abs_time_s: ride.peak.time_s,
                    comfort: &ride.comfort,
                })
                .collect(),
            worst_occupant: assessment
                .worst_occupant()
                .map(|ride| ride.occupant.name.as_str()),
        }
    }
}

/// The readable table of a full-vehicle run.
pub fn table(full: &FullScenario, response: &FullResponse, assessment: &FullAssessment) -> String {
    let s = &full.scenario;
    let r = &response.response;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "full vehicle {} ({}) over a {} {} bump, {} m × {} m, at {:.1} km/h, offset {} m",
        s.vehicle.name,
        s.vehicle.description,
        full.lateral.name(),
        s.bump.shape().name(),
        crate::format::trim_float((s.bump.length_m() * 1e3).round() / 1e3),
        crate::format::trim_float((s.bump.height_m() * 1e4).round() / 1e4),
        s.speed_kmh(),
        crate::format::trim_float(full.offset_m),
    );
    let p = &r.peaks;
    let _ = writeln!(
        out,
        "max |vertical acceleration| {:.3} m/s² at {:.3} s; max |pitch| {:.3} deg; max |roll| {:.3} deg at {:.3} s; max |roll rate| {:.2} deg/s",
        p.vertical_acceleration.value,
        p.vertical_acceleration.time_s,
        p.pitch.value,
        response.peaks.roll_deg.value,
        response.peaks.roll_deg.time_s,
        response.peaks.roll_rate_deg_per_s.value,
    );
    let _ = writeln!(
        out,
        "\n{:<12} {:>9} {:>9} {:>11} {:>10} {:>10} {:>9}",
        "wheel", "y (m)", "road (m)", "compr. (m)", "min load", "max load", "airborne"
    );
    for corner in Corner::ALL {
        let i = corner.index();
        let w = assessment.safety.wheel(corner);
        let _ = writeln!(
            out,
            "{:<12} {:>9.3} {:>9.4} {:>11.4} {:>8.0} N {:>8.0} N {:>7.1} ms",
            corner.name(),
            response.wheel_lateral_m[i],
            response.road_m[i].iter().fold(0.0, |m: f64, &v| m.max(v)),
            response.peaks.compression_m[i].value,
            w.min_load.value,
            w.max_load.value,
            w.airborne_s * 1e3,
        );
    }
    let warnings = assessment.safety.warnings();
    if warnings.is_empty() {
        out.push_str("\nno wheel leaves the road and no suspension reaches a stop\n");
    } else {
        out.push('\n');
        for w in warnings {
            let _ = writeln!(out, "warning: {w}");
        }
    }
    let _ = writeln!(
        out,
        "comfort at the centre of gravity (ISO 2631-1 Wk): {}",
        assessment.comfort.band
    );
    let worst = assessment
        .worst_occupant()
        .map(|w| w.occupant.name.as_str());
    for ride in &assessment.occupants {
        let o = &ride.occupant;
        let _ = writeln!(
            out,
            "{}{} at ({}, {}, {}) m: max |acceleration| {:.3} m/s², MTVV {:.3} m/s², {}",
            if Some(o.name.as_str()) == worst {
                "worst: "
            } else {
                "       "
            },
            o.name,
            crate::format::trim_float(o.x_m),
            crate::format::trim_float(o.y_m),
            crate::format::trim_float(o.z_m),
            ride.peak.value,
            ride.comfort.mtvv.value,
            ride.comfort.band
        );
    }
    out
}

/// Columns of `bumpsim run --model full --format csv`: the half-car's, then roll and each
/// wheel's compression, road and tyre load.
pub fn series_header() -> String {
    let mut header = crate::report::csv::SERIES_HEADER.to_string();
    header.push_str(",roll_deg,roll_rate_deg_per_s");
    for kind in ["compression_m", "road_m", "tyre_load_n"] {
        for corner in Corner::ALL {
            let _ = write!(header, ",{}_{}", kind, corner.short());
        }
    }
    header
}

/// The time series of a full-vehicle run as CSV.
pub fn series(response: &FullResponse, assessment: &FullAssessment) -> String {
    let r = &response.response;
    let mut out = String::with_capacity(r.len() * 256);
    out.push_str(&series_header());
    out.push('\n');
    for k in 0..r.len() {
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{}",
            r.t_s[k],
            r.vertical_acceleration_mps2[k],
            r.pitch_deg[k],
            r.front_compression_m[k],
            r.rear_compression_m[k],
            r.road_front_m[k],
            r.road_rear_m[k],
            response.roll_deg[k],
            response.roll_rate_deg_per_s[k],
        );
        for series in response
            .compression_m
            .iter()
            .chain(&response.road_m)
            .chain(&assessment.tyre_load_n)
        {
            let _ = write!(out, ",{}", series[k]);
        }
        out.push('\n');
    }
    out
}

/// What a wheel met, for a compare row: its highest road in mm, `–` when it missed the bump.
fn met(road: &[f64]) -> String {
    let top = road.iter().fold(0.0, |m: f64, &v| m.max(v));
    if top > 0.0 {
        format!("{:.0}", top * 1e3)
    } else {
        "–".to_string()
    }
}

/// The readable table of `bumpsim compare --model full`: one row per vehicle.
pub fn compare_table(runs: &[(FullScenario, FullResponse, FullAssessment)]) -> String {
    let mut out = String::new();
    if let Some((first, _, _)) = runs.first() {
        let s = &first.scenario;
        let _ = writeln!(
            out,
            "full vehicle over a {} {} bump, {} m × {} m, at {:.1} km/h, offset {} m",
            first.lateral.name(),
            s.bump.shape().name(),
            crate::format::trim_float((s.bump.length_m() * 1e3).round() / 1e3),
            crate::format::trim_float((s.bump.height_m() * 1e4).round() / 1e4),
            s.speed_kmh(),
            crate::format::trim_float(first.offset_m),
        );
    }
    let width = runs
        .iter()
        .map(|(s, _, _)| s.scenario.vehicle.name.len())
        .max()
        .unwrap_or(7)
        .max(7);
    let _ = writeln!(
        out,
        "\n{:<width$} {:>8} {:>7} {:>7}  {:>19}  {:>9}  {:>10}  verdict",
        "vehicle", "accel.", "pitch", "roll", "road FL/FR/RL/RR mm", "min load", "worst seat"
    );
    let _ = writeln!(
        out,
        "{:<width$} {:>8} {:>7} {:>7}  {:>19}  {:>9}  {:>10}",
        "", "m/s²", "deg", "deg", "", "/ static", "MTVV m/s²"
    );
    for (full, response, assessment) in runs {
        let r = &response.response;
        let roads: Vec<String> = response.road_m.iter().map(|road| met(road)).collect();
        let min_ratio = assessment
            .safety
            .wheels
            .iter()
            .map(|w| w.min_load_ratio)
            .fold(f64::INFINITY, f64::min);
        let verdict = match (
            assessment.safety.any_airborne(),
            assessment.safety.any_stop_hit(),
        ) {
            (false, false) => "ok".to_string(),
            (true, false) => "a wheel leaves the road".to_string(),
            (false, true) => "a suspension reaches a stop".to_string(),
            (true, true) => "a wheel leaves the road; a suspension reaches a stop".to_string(),
        };
        let worst = assessment.worst_occupant().map_or("–".to_string(), |w| {
            format!("{:.3}", w.comfort.mtvv.value)
        });
        let _ = writeln!(
            out,
            "{:<width$} {:>8.3} {:>7.3} {:>7.3}  {:>19}  {:>9.2}  {:>10}  {verdict}",
            full.scenario.vehicle.name,
            r.peaks.vertical_acceleration.value,
            r.peaks.pitch.value,
            response.peaks.roll_deg.value,
            roads.join("/"),
            min_ratio,
            worst,
        );
    }
    out.push_str("\nroad: the highest road each wheel met (– where it missed the bump); worst seat: the\noccupant point with the largest MTVV (– for a vehicle without seats)\n");
    out
}

/// Columns of `bumpsim compare --model full --format csv`.
pub const COMPARE_HEADER: &str = "vehicle,speed_kmh,offset_m,vertical_acceleration_mps2,pitch_deg,roll_deg,max_road_m_fl,max_road_m_fr,max_road_m_rl,max_road_m_rr,min_load_ratio_fl,min_load_ratio_fr,min_load_ratio_rl,min_load_ratio_rr,airborne,stop_hit";

/// One CSV row per vehicle of `bumpsim compare --model full`.
pub fn compare_csv(runs: &[(FullScenario, FullResponse, FullAssessment)]) -> String {
    let mut out = String::new();
    out.push_str(COMPARE_HEADER);
    out.push('\n');
    for (full, response, assessment) in runs {
        let r = &response.response;
        let _ = write!(
            out,
            "{},{},{},{},{},{}",
            crate::report::csv::csv_text(&full.scenario.vehicle.name),
            full.scenario.speed_kmh(),
            full.offset_m,
            r.peaks.vertical_acceleration.value,
            r.peaks.pitch.value,
            response.peaks.roll_deg.value,
        );
        for road in &response.road_m {
            let _ = write!(out, ",{}", road.iter().fold(0.0, |m: f64, &v| m.max(v)));
        }
        for w in &assessment.safety.wheels {
            let _ = write!(out, ",{}", w.min_load_ratio);
        }
        let _ = writeln!(
            out,
            ",{},{}",
            assessment.safety.any_airborne(),
            assessment.safety.any_stop_hit()
        );
    }
    out
}
