//! The reports of a full-vehicle run (`bumpsim run --model full`): the JSON object, the table
//! and the CSV time series. They keep the half-car report's keys and meanings where the two
//! models share them and add roll and one entry per wheel.

use crate::model::comfort::ComfortReaction;
use crate::model::studies::check::SafetySpeed;
use std::fmt::Write as _;

use serde::Serialize;

use crate::model::comfort::Comfort;
use crate::model::fullcar::{Corner, FullAssessment, FullResponse, FullScenario};
use crate::model::metrics::Oscillation;
use crate::model::road::Lateral;
use crate::model::safety::WheelSafety;
use crate::model::scenario::WheelEvents;
use crate::model::studies::check::{DesignCriteria, VehicleCheck};
use crate::model::studies::full::{
    FULL_OUTPUTS, FullSensitivity, FullSweepPoint, FullVehicleCheck, FullVerdict, OccupantVerdict,
};
use crate::model::studies::sensitivity::WORN_DAMPING_FACTOR;
use crate::model::studies::sweep::{SweepPoint, SweepVariable};
use crate::report::check::DesignSpeedFrom;
use crate::report::types::{BumpReport, RoadReport, SignalValues, VehicleReport};
use crate::report::types::{CheckReport, SweepReport, SweepRowReport, VehicleCheckReport};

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
    /// max |z̈ − x·θ̈ + y·φ̈| of the body at the point (m/s²): the maximum above without a seat
    /// cushion.
    pub point_max_abs_acceleration_mps2: f64,
    /// The point's seat cushion, `null` without one; with one, the maximum and the comfort
    /// above are the occupant's on the cushion.
    pub seat_cushion: Option<SeatCushionReport>,
}

/// A seat cushion in a full-vehicle run's JSON.
#[derive(Debug, Clone, Serialize)]
pub struct SeatCushionReport {
    pub mass_kg: f64,
    pub stiffness_n_per_m: f64,
    pub damping_n_s_per_m: f64,
    /// √(k/m)/2π (Hz).
    pub natural_frequency_hz: f64,
    /// c / (2·√(k·m)).
    pub damping_ratio: f64,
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
    /// With `--lowpass`, as the half-car's `lowpass`; `null` without.
    pub lowpass: Option<crate::report::types::LowpassReport>,
    /// `"nonlinear"` with the non-linear suspension; absent with the paper's linear one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub suspension: Option<&'static str>,
    /// With the non-linear suspension, each wheel's stops and damper; absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub suspension_forces: Option<FullForcesReport<'a>>,
}

/// Each wheel's stops and damper over a non-linear full-vehicle run, as the half-car's
/// `suspension_forces` has them per axle.
#[derive(Debug, Clone, Serialize)]
pub struct FullForcesReport<'a> {
    pub front_left: &'a crate::model::forces::AxleForces,
    pub front_right: &'a crate::model::forces::AxleForces,
    pub rear_left: &'a crate::model::forces::AxleForces,
    pub rear_right: &'a crate::model::forces::AxleForces,
    /// Integrator steps taken.
    pub steps: usize,
    /// Element switches located.
    pub switches: usize,
}

impl<'a> FullForcesReport<'a> {
    fn new(forces: &'a crate::model::fullcar::FullSuspensionForces) -> FullForcesReport<'a> {
        let [front_left, front_right, rear_left, rear_right] = &forces.wheels;
        FullForcesReport {
            front_left,
            front_right,
            rear_left,
            rear_right,
            steps: forces.steps,
            switches: forces.switches,
        }
    }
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
                    point_max_abs_acceleration_mps2: ride.point_peak.value,
                    seat_cushion: ride.occupant.cushion().map(|c| SeatCushionReport {
                        mass_kg: c.mass_kg,
                        stiffness_n_per_m: c.stiffness_n_per_m,
                        damping_n_s_per_m: c.damping_n_s_per_m,
                        natural_frequency_hz: c.natural_frequency_hz(),
                        damping_ratio: c.damping_ratio(),
                    }),
                })
                .collect(),
            worst_occupant: assessment
                .worst_occupant()
                .map(|ride| ride.occupant.name.as_str()),
            lowpass: crate::report::types::LowpassReport::new(r),
            suspension: response.forces.as_ref().map(|_| "nonlinear"),
            suspension_forces: response.forces.as_ref().map(FullForcesReport::new),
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
    // Over a full-width bump the roll is zero up to rounding: the time of its largest
    // rounding error says nothing, so a roll that prints as 0.000 goes without one.
    let roll = &response.peaks.roll_deg;
    let roll_text = if roll.value.abs() < 5e-4 {
        format!("{:.3} deg", roll.value)
    } else {
        format!("{:.3} deg at {:.3} s", roll.value, roll.time_s)
    };
    let _ = writeln!(
        out,
        "max |vertical acceleration| {:.3} m/s² at {:.3} s; max |pitch| {:.3} deg; max |roll| {roll_text}; max |roll rate| {:.2} deg/s",
        p.vertical_acceleration.value,
        p.vertical_acceleration.time_s,
        p.pitch.value,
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
    if let Some(forces) = &response.forces {
        let _ = writeln!(
            out,
            "\nnon-linear suspension per wheel (elastic stops, damper, tables of the vehicle file)\n{:<12} {:>10} {:>10} {:>9} {:>10} {:>10} {:>9}  struck",
            "wheel", "bump stop", "contact", "energy", "rebound st", "contact", "damper"
        );
        for corner in Corner::ALL {
            let w = forces.wheel(corner);
            let (b, r) = (&w.bump_stop, &w.rebound_stop);
            let struck = match (b.struck(), r.struck()) {
                (false, false) => "no",
                (true, false) => "bump stop",
                (false, true) => "rebound stop",
                (true, true) => "both stops",
            };
            let _ = writeln!(
                out,
                "{:<12} {:>7.2} kN {:>7.1} ms {:>7.1} J {:>7.2} kN {:>7.1} ms {:>6.2} kN  {}",
                corner.name(),
                b.peak_force.value * 1e-3,
                b.contact_s * 1e3,
                b.energy_absorbed_j,
                r.peak_force.value * 1e-3,
                r.contact_s * 1e3,
                w.damper.peak_force_n() * 1e-3,
                struck,
            );
        }
        let strike = forces.wheels[0].bump_stop.strike_force_n;
        let _ = writeln!(
            out,
            "a stop counts as struck above its strike force ({:.2} kN on a front wheel, {:.2} kN on a rear one); energy: taken in while compressed",
            strike * 1e-3,
            forces.wheels[2].bump_stop.strike_force_n * 1e-3,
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
        if let Some(c) = o.cushion() {
            let _ = writeln!(
                out,
                "         on its seat cushion ({:.1} Hz, damping ratio {:.2}); the body at the point: max |acceleration| {:.3} m/s²",
                c.natural_frequency_hz(),
                c.damping_ratio(),
                ride.point_peak.value
            );
        }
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

/// The time series of a full-vehicle run as CSV; with the non-linear suspension each wheel's
/// stop and damper forces follow ([`FORCE_COLUMNS`]).
pub fn series(response: &FullResponse, assessment: &FullAssessment) -> String {
    let r = &response.response;
    let mut out = String::with_capacity(r.len() * 256);
    out.push_str(&series_header());
    if response.forces.is_some() {
        for kind in FORCE_COLUMNS {
            for corner in Corner::ALL {
                let _ = write!(out, ",{}_{}", kind, corner.short());
            }
        }
    }
    out.push('\n');
    for k in 0..r.len() {
        let _ = write!(out, "{}", r.t_s[k]);
        series_cells(&mut out, response, assessment, k);
        if let Some(forces) = &response.forces {
            for w in &forces.wheels {
                let _ = write!(out, ",{}", w.stop_force_n[k]);
            }
            for w in &forces.wheels {
                let _ = write!(out, ",{}", w.damper_force_n[k]);
            }
        }
        out.push('\n');
    }
    out
}

/// The columns the non-linear suspension adds to the full vehicle's CSV, each per wheel
/// (`_fl`, `_fr`, `_rl`, `_rr`): the net stop force (bump stop positive, rebound negative)
/// and the damper force (positive resisting compression), N.
pub const FORCE_COLUMNS: [&str; 2] = ["stop_force_n", "damper_force_n"];

/// One sample of a full-vehicle run: the cells after `t_s` of [`series_header`], each after a
/// comma.
fn series_cells(out: &mut String, response: &FullResponse, assessment: &FullAssessment, k: usize) {
    let r = &response.response;
    let _ = write!(
        out,
        ",{},{},{},{},{},{},{},{}",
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
}

/// The time series of several full-vehicle runs side by side (`compare --model full --csv
/// FILE`): `t_s`, then for each vehicle, in order, the columns of [`series_header`] after
/// `t_s`, named `VEHICLE.column` (`C`, `C#2` for two of one name). The runs must share their
/// time step; a shorter run leaves its cells empty after its last sample.
pub fn compare_series(
    runs: &[(&FullScenario, &FullResponse, &FullAssessment)],
) -> crate::error::Result<String> {
    let Some((_, first, _)) = runs.first() else {
        return Ok(String::new());
    };
    let steps: Vec<(&str, f64)> = runs
        .iter()
        .map(|(f, r, _)| (f.scenario.vehicle.name.as_str(), r.response.time_step_s))
        .collect();
    crate::report::csv::check_same_step(&steps)?;
    let names = crate::report::csv::unique_names(steps.iter().map(|(name, _)| *name));
    let header = series_header();
    let columns: Vec<&str> = header.split(',').skip(1).collect();
    let longest = runs
        .iter()
        .map(|(_, r, _)| r.response.len())
        .max()
        .unwrap_or(0);
    let t_s = &runs
        .iter()
        .find(|(_, r, _)| r.response.len() == longest)
        .map_or(*first, |(_, r, _)| *r)
        .response
        .t_s;
    let mut out = String::with_capacity(longest * runs.len() * 256);
    out.push_str("t_s");
    for name in &names {
        for column in &columns {
            out.push(',');
            out.push_str(&crate::report::csv::csv_text(&format!("{name}.{column}")));
        }
    }
    out.push('\n');
    for (k, t) in t_s.iter().enumerate().take(longest) {
        let _ = write!(out, "{t}");
        for (_, r, a) in runs {
            if k >= r.response.len() {
                out.push_str(&",".repeat(columns.len()));
            } else {
                series_cells(&mut out, r, a, k);
            }
        }
        out.push('\n');
    }
    Ok(out)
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

/// How the full vehicle meets the bump, for a study's heading: `cushion 1.4 m wide (side ramps
/// 1:4), offset 0 m`.
pub fn describe_layout(full: &FullScenario) -> String {
    let across = match full.lateral {
        Lateral::FullWidth => "full-width bump".to_string(),
        Lateral::Cushion {
            plateau_width_m,
            side_ramp_ratio,
        } => format!(
            "cushion {} m wide (side ramps 1:{})",
            crate::format::trim_float(plateau_width_m),
            crate::format::trim_float(side_ramp_ratio)
        ),
        Lateral::OneSided { side } => format!("one-sided bump ({} side)", side.name()),
    };
    format!(
        "full vehicle over a {across}, offset {} m",
        crate::format::trim_float(full.offset_m)
    )
}

/// `0.82/0.82/0.79/0.79`: one value per wheel.
fn per_wheel(values: [f64; 4], digits: usize) -> String {
    values
        .iter()
        .map(|v| format!("{v:.digits$}"))
        .collect::<Vec<_>>()
        .join("/")
}

/// The wheels named, or `none`.
fn wheel_list(corners: &[Corner]) -> String {
    if corners.is_empty() {
        "none".to_string()
    } else {
        corners
            .iter()
            .map(|c| c.name())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The worst occupant of a verdict in words.
fn occupant_text(o: &Option<OccupantVerdict>) -> String {
    match o {
        Some(o) => format!(
            "{}: peak {:.3} m/s², MTVV {:.3} m/s² ({})",
            o.name, o.peak_acceleration_mps2, o.mtvv_mps2, o.band
        ),
        None => "no occupant points".to_string(),
    }
}

/// One wheel's verdict in JSON.
#[derive(Debug, Clone, Serialize)]
pub struct WheelVerdictReport {
    /// `front-left`, …
    pub wheel: &'static str,
    pub min_load_ratio: f64,
    pub airborne_s: f64,
    pub stop_excess_m: f64,
    /// With the non-linear suspension: the larger peak force of the wheel's two stops (N).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop_force_n: Option<f64>,
    /// With the non-linear suspension: a stop's force above its strike threshold.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop_struck: Option<bool>,
}

fn wheel_reports(v: &FullVerdict) -> Vec<WheelVerdictReport> {
    Corner::ALL
        .iter()
        .map(|&c| {
            let w = v.wheel(c);
            WheelVerdictReport {
                wheel: c.name(),
                min_load_ratio: w.min_load_ratio,
                airborne_s: w.airborne_s,
                stop_excess_m: w.stop_excess_m,
                stop_force_n: w.stop_force_n,
                stop_struck: w.stop_force_n.map(|_| w.stop_hit),
            }
        })
        .collect()
}

/// The full vehicle's verdict of one run in JSON: roll, each wheel, the worst occupant.
#[derive(Debug, Clone, Serialize)]
pub struct FullVerdictReport<'a> {
    pub roll_deg: f64,
    pub roll_rate_deg_per_s: f64,
    pub wheels: Vec<WheelVerdictReport>,
    pub worst_occupant: Option<&'a OccupantVerdict>,
}

impl<'a> FullVerdictReport<'a> {
    pub fn new(v: &'a FullVerdict) -> FullVerdictReport<'a> {
        FullVerdictReport {
            roll_deg: v.roll_deg,
            roll_rate_deg_per_s: v.roll_rate_deg_per_s,
            wheels: wheel_reports(v),
            worst_occupant: v.worst_occupant.as_ref(),
        }
    }
}

/// One speed of a full-vehicle check in JSON.
#[derive(Debug, Clone, Serialize)]
pub struct FullSpeedReport<'a> {
    pub speed_kmh: f64,
    #[serde(flatten)]
    pub verdict: FullVerdictReport<'a>,
}

/// One wheel's crossing speeds in a full-vehicle check.
#[derive(Debug, Clone, Serialize)]
pub struct WheelCheckReport {
    pub wheel: &'static str,
    /// The lowest speed checked, up to the safety limit, with the wheel off the road; `null`
    /// when it stays on.
    pub lift_off_from_kmh: Option<f64>,
    /// The same for its suspension beyond a stop.
    pub stop_strike_from_kmh: Option<f64>,
}

/// One vehicle of `bumpsim check --model full --format json`: the half-car's keys (each axle's
/// wheels read together), then the wheels' own.
#[derive(Debug, Clone, Serialize)]
pub struct FullVehicleCheckReport<'a> {
    #[serde(flatten)]
    pub check: VehicleCheckReport<'a>,
    pub wheels: Vec<WheelCheckReport>,
    pub full_at_design_speed: Option<FullVerdictReport<'a>>,
    pub full_at_legal_speed: Option<FullVerdictReport<'a>>,
    /// Every speed checked, as `speeds`.
    pub full_speeds: Vec<FullSpeedReport<'a>>,
}

/// What `bumpsim check --model full --format json` prints: the half-car check's keys, `model`,
/// `lateral` and `offset_m`, and per vehicle the wheels' verdicts.
#[derive(Debug, Clone, Serialize)]
pub struct FullCheckReport<'a> {
    pub model: &'static str,
    pub lateral: &'a Lateral,
    pub offset_m: f64,
    pub bump: BumpReport<'a>,
    pub design_speed_kmh: f64,
    pub legal_speed_kmh: f64,
    pub speed_step_kmh: f64,
    pub discomfort_limit_mps2: f64,
    pub safety_speed: SafetySpeed,
    pub legal_reaction: Option<ComfortReaction>,
    pub tyre_contact: &'static str,
    pub pass: bool,
    pub vehicles: Vec<FullVehicleCheckReport<'a>>,
    pub design_speed_from: &'static str,
    pub preset: Option<&'a str>,
    pub enveloping: bool,
    pub lowpass_hz: Option<f64>,
}

impl<'a> FullCheckReport<'a> {
    pub fn new(
        base: &'a FullScenario,
        criteria: &DesignCriteria,
        design_speed_from: &DesignSpeedFrom,
        preset: Option<&'a str>,
        half: &'a [VehicleCheck],
        checks: &'a [FullVehicleCheck],
    ) -> FullCheckReport<'a> {
        let CheckReport {
            bump,
            design_speed_kmh,
            legal_speed_kmh,
            speed_step_kmh,
            discomfort_limit_mps2,
            safety_speed,
            legal_reaction,
            tyre_contact,
            pass,
            vehicles,
            design_speed_from,
            preset,
            enveloping,
            lowpass_hz,
        } = CheckReport::new(&base.scenario, criteria, design_speed_from, preset, half);
        FullCheckReport {
            model: "full",
            lateral: &base.lateral,
            offset_m: base.offset_m,
            bump,
            design_speed_kmh,
            legal_speed_kmh,
            speed_step_kmh,
            discomfort_limit_mps2,
            safety_speed,
            legal_reaction,
            tyre_contact,
            pass,
            vehicles: vehicles
                .into_iter()
                .zip(checks)
                .map(|(check, full)| FullVehicleCheckReport {
                    check,
                    wheels: Corner::ALL
                        .iter()
                        .map(|&c| WheelCheckReport {
                            wheel: c.name(),
                            lift_off_from_kmh: full.lift_off_from_kmh[c.index()],
                            stop_strike_from_kmh: full.stop_strike_from_kmh[c.index()],
                        })
                        .collect(),
                    full_at_design_speed: full
                        .at(criteria.design_speed_kmh)
                        .map(FullVerdictReport::new),
                    full_at_legal_speed: full
                        .at(criteria.legal_speed_kmh)
                        .map(FullVerdictReport::new),
                    full_speeds: full
                        .check
                        .speeds
                        .iter()
                        .zip(&full.speeds)
                        .map(|(s, v)| FullSpeedReport {
                            speed_kmh: s.speed_kmh,
                            verdict: FullVerdictReport::new(v),
                        })
                        .collect(),
                })
                .collect(),
            design_speed_from,
            preset,
            enveloping,
            lowpass_hz,
        }
    }
}

/// The readable report of `bumpsim check --model full`: the half-car's report (each axle's
/// wheels read together), then each vehicle's wheels at the design and legal speeds.
pub fn check_table(
    base: &FullScenario,
    criteria: &DesignCriteria,
    design_speed_from: &DesignSpeedFrom,
    preset: Option<&str>,
    checks: &[FullVehicleCheck],
) -> String {
    let half: Vec<VehicleCheck> = checks.iter().map(|c| c.check.clone()).collect();
    let mut out = format!("model   {}\n", describe_layout(base));
    out.push_str(&crate::report::check::table(
        &base.scenario,
        criteria,
        design_speed_from,
        preset,
        &half,
    ));
    out.push_str("\nper wheel (FL/FR/RL/RR: front-left, front-right, rear-left, rear-right)\n");
    for check in checks {
        let _ = writeln!(out, "\nvehicle {}", check.check.vehicle);
        for (label, kmh) in [
            ("design", criteria.design_speed_kmh),
            ("legal", criteria.legal_speed_kmh),
        ] {
            let Some(v) = check.at(kmh) else { continue };
            let loads = v.wheels.map(|w| w.min_load_ratio);
            let _ = writeln!(
                out,
                "  at {} km/h ({label})  min load / static {}; off the road: {}; beyond a stop: {}; roll {:.3} deg",
                crate::format::trim_float(kmh),
                per_wheel(loads, 2),
                wheel_list(&v.lifted_wheels()),
                wheel_list(&v.struck_wheels()),
                v.roll_deg,
            );
            let _ = writeln!(
                out,
                "      worst occupant  {}",
                occupant_text(&v.worst_occupant)
            );
        }
        let from = |speeds: [Option<f64>; 4]| {
            Corner::ALL
                .iter()
                .map(|c| match speeds[c.index()] {
                    Some(kmh) => format!(
                        "{} {} km/h",
                        c.short().to_uppercase(),
                        crate::format::trim_float(kmh)
                    ),
                    None => format!("{} never", c.short().to_uppercase()),
                })
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(
            out,
            "  leaves the road from     {}",
            from(check.lift_off_from_kmh)
        );
        let _ = writeln!(
            out,
            "  strikes a stop from      {}",
            from(check.stop_strike_from_kmh)
        );
    }
    out
}

/// The readable table of `bumpsim sweep --model full`: one row per point.
pub fn sweep_table(
    variable: SweepVariable,
    bases: &[FullScenario],
    rows: &[(usize, FullSweepPoint)],
) -> String {
    let mut out = String::new();
    let Some(first) = bases.first() else {
        return out;
    };
    let _ = writeln!(
        out,
        "sweep of {} ({}), {}",
        variable.name(),
        variable.unit(),
        describe_layout(first)
    );
    let _ = writeln!(
        out,
        "bump  {}",
        crate::report::describe_road(&first.scenario)
    );
    let width = bases
        .iter()
        .map(|b| b.scenario.vehicle.name.len())
        .max()
        .unwrap_or(7)
        .max(7);
    let _ = writeln!(
        out,
        "\n{:<width$} {:>10} {:>10} {:>8} {:>8}  {:>23}  {:>13}  {:>13}  worst seat",
        "vehicle",
        format!("{} {}", variable.name(), variable.unit()),
        "accel m/s²",
        "pitch °",
        "roll °",
        "min load FL/FR/RL/RR",
        "off the road",
        "beyond a stop"
    );
    for (vehicle, p) in rows {
        let v = &p.full;
        let short = |corners: Vec<Corner>| {
            if corners.is_empty() {
                "–".to_string()
            } else {
                corners
                    .iter()
                    .map(|c| c.short().to_uppercase())
                    .collect::<Vec<_>>()
                    .join(",")
            }
        };
        let seat = v.worst_occupant.as_ref().map_or("–".to_string(), |o| {
            format!("{} {:.3} m/s²", o.name, o.mtvv_mps2)
        });
        let _ = writeln!(
            out,
            "{:<width$} {:>10} {:>10.3} {:>8.3} {:>8.3}  {:>23}  {:>13}  {:>13}  {seat}",
            bases[*vehicle].scenario.vehicle.name,
            crate::format::trim_float(p.value),
            p.peaks.vertical_acceleration.value,
            p.peaks.pitch.value,
            v.roll_deg,
            per_wheel(v.wheels.map(|w| w.min_load_ratio), 2),
            short(v.lifted_wheels()),
            short(v.struck_wheels()),
        );
    }
    out.push_str(
        "\nworst seat: the occupant point with the largest MTVV (– for a vehicle without seats)\n",
    );
    out
}

/// One point of `bumpsim sweep --model full --format json`: the half-car's row keys (each
/// axle's wheels read together), then roll, the wheels and the worst occupant.
#[derive(Debug, Clone, Serialize)]
pub struct FullSweepRowReport<'a> {
    #[serde(flatten)]
    pub row: SweepRowReport<'a>,
    #[serde(flatten)]
    pub full: FullVerdictReport<'a>,
}

/// What `bumpsim sweep --model full --format json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct FullSweepReport<'a> {
    pub model: &'static str,
    pub lateral: &'a Lateral,
    pub offset_m: f64,
    #[serde(flatten)]
    pub sweep: SweepReport<'a, Vec<FullSweepRowReport<'a>>>,
}

impl<'a> FullSweepReport<'a> {
    pub fn new(
        variable: SweepVariable,
        bases: &'a [FullScenario],
        rows: &'a [(usize, FullSweepPoint)],
        lowpass_hz: Option<f64>,
    ) -> FullSweepReport<'a> {
        let first = &bases[0];
        let s = &first.scenario;
        FullSweepReport {
            model: "full",
            lateral: &first.lateral,
            offset_m: first.offset_m,
            sweep: SweepReport {
                variable: variable.name(),
                unit: variable.unit(),
                bump: (variable == SweepVariable::Speed)
                    .then(|| BumpReport::new(&s.bump, s.profile)),
                speed_kmh: (variable != SweepVariable::Speed).then(|| s.speed_kmh()),
                vehicles: bases
                    .iter()
                    .map(|b| b.scenario.vehicle.name.as_str())
                    .collect(),
                rows: rows
                    .iter()
                    .map(|(vehicle, p)| FullSweepRowReport {
                        row: SweepRowReport::new(
                            variable,
                            &bases[*vehicle].scenario.vehicle.name,
                            &SweepPoint {
                                value: p.value,
                                peaks: p.peaks,
                                verdict: p.verdict,
                            },
                        ),
                        full: FullVerdictReport::new(&p.full),
                    })
                    .collect(),
                lowpass_hz,
            },
        }
    }
}

/// Columns of `bumpsim sweep --model full --format csv`: the half-car sweep's, then roll, each
/// wheel's verdict and the worst occupant.
pub fn sweep_csv_header(variable: SweepVariable) -> String {
    let mut header = format!("vehicle,{}", crate::report::sweep::value_key(variable));
    for signal in crate::model::halfcar::Signal::ALL {
        header.push(',');
        header.push_str(signal.peak_key());
    }
    for key in crate::report::sweep::VERDICT_KEYS {
        header.push(',');
        header.push_str(key);
    }
    header.push_str(",roll_deg,roll_rate_deg_per_s");
    for kind in ["min_load_ratio", "airborne_s", "stop_excess_m"] {
        for corner in Corner::ALL {
            let _ = write!(header, ",{}_{}", kind, corner.short());
        }
    }
    header.push_str(",worst_occupant,worst_occupant_mtvv_mps2");
    header
}

/// `bumpsim sweep --model full --format csv`: one row per point.
pub fn sweep_csv(
    variable: SweepVariable,
    bases: &[FullScenario],
    rows: &[(usize, FullSweepPoint)],
) -> String {
    let mut out = sweep_csv_header(variable);
    out.push('\n');
    for (vehicle, p) in rows {
        let d = &p.verdict;
        let k = &p.peaks;
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            crate::report::csv::csv_text(&bases[*vehicle].scenario.vehicle.name),
            p.value,
            k.vertical_acceleration.value,
            k.pitch.value,
            k.front_compression.value,
            k.rear_compression.value,
            d.min_load_ratio[0],
            d.min_load_ratio[1],
            d.airborne_s[0],
            d.airborne_s[1],
            d.stop_excess_m[0],
            d.stop_excess_m[1],
            d.mtvv_mps2,
            crate::report::csv::csv_text(&d.band.to_string()),
        );
        let v = &p.full;
        let _ = write!(out, ",{},{}", v.roll_deg, v.roll_rate_deg_per_s);
        for w in &v.wheels {
            let _ = write!(out, ",{}", w.min_load_ratio);
        }
        for w in &v.wheels {
            let _ = write!(out, ",{}", w.airborne_s);
        }
        for w in &v.wheels {
            let _ = write!(out, ",{}", w.stop_excess_m);
        }
        match &v.worst_occupant {
            Some(o) => {
                let _ = writeln!(
                    out,
                    ",{},{}",
                    crate::report::csv::csv_text(&o.name),
                    o.mtvv_mps2
                );
            }
            None => out.push_str(",,\n"),
        }
    }
    out
}

/// The seven outputs of a full-vehicle sensitivity under their keys.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FullOutputsReport {
    pub vertical_acceleration_mps2: f64,
    pub pitch_deg: f64,
    pub front_compression_m: f64,
    pub rear_compression_m: f64,
    pub roll_deg: f64,
    pub min_load_ratio: f64,
    pub worst_occupant_mtvv_mps2: f64,
}

impl FullOutputsReport {
    pub fn of(v: [f64; 7]) -> FullOutputsReport {
        FullOutputsReport {
            vertical_acceleration_mps2: v[0],
            pitch_deg: v[1],
            front_compression_m: v[2],
            rear_compression_m: v[3],
            roll_deg: v[4],
            min_load_ratio: v[5],
            worst_occupant_mtvv_mps2: v[6],
        }
    }
}

/// One input of a full-vehicle sensitivity in JSON.
#[derive(Debug, Clone, Serialize)]
pub struct FullSensitivityRowReport<'a> {
    pub input: &'a str,
    pub label: &'a str,
    pub unit: &'a str,
    pub base_value: f64,
    pub minus_change_pct: Option<FullOutputsReport>,
    pub plus_change_pct: Option<FullOutputsReport>,
}

/// What `bumpsim sensitivity --model full --format json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct FullSensitivityReport<'a> {
    pub model: &'static str,
    pub vehicle: &'a str,
    pub bump: BumpReport<'a>,
    pub lateral: &'a Lateral,
    pub offset_m: f64,
    pub speed_kmh: f64,
    pub step_pct: f64,
    pub sorted_by: &'static str,
    pub base: FullOutputsReport,
    pub rows: Vec<FullSensitivityRowReport<'a>>,
    pub lowpass_hz: Option<f64>,
    pub worn_damper_change_pct: FullOutputsReport,
}

impl<'a> FullSensitivityReport<'a> {
    pub fn new(
        full: &'a FullScenario,
        analysis: &'a FullSensitivity,
        output: usize,
        lowpass_hz: Option<f64>,
    ) -> FullSensitivityReport<'a> {
        let s = &full.scenario;
        FullSensitivityReport {
            model: "full",
            vehicle: &s.vehicle.name,
            bump: BumpReport::new(&s.bump, s.profile),
            lateral: &full.lateral,
            offset_m: full.offset_m,
            speed_kmh: s.speed_kmh(),
            step_pct: analysis.step * 100.0,
            sorted_by: FULL_OUTPUTS[output],
            base: FullOutputsReport::of(analysis.base),
            rows: analysis
                .sorted_by(output)
                .into_iter()
                .map(|row| FullSensitivityRowReport {
                    input: &row.key,
                    label: &row.label,
                    unit: &row.unit,
                    base_value: row.base_value,
                    minus_change_pct: row.minus_pct.map(FullOutputsReport::of),
                    plus_change_pct: row.plus_pct.map(FullOutputsReport::of),
                })
                .collect(),
            lowpass_hz,
            worn_damper_change_pct: FullOutputsReport::of(analysis.worn_damper_pct),
        }
    }
}

/// The readable table of `bumpsim sensitivity --model full`: acceleration, pitch, roll, the
/// smallest wheel load and the worst seat's MTVV (the compressions are in the JSON and CSV).
pub fn sensitivity_table(full: &FullScenario, analysis: &FullSensitivity, output: usize) -> String {
    let s = &full.scenario;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "sensitivity of vehicle {} — {}, {}, {} km/h",
        s.vehicle.name,
        crate::report::describe_road(s),
        describe_layout(full),
        crate::format::trim_float(s.speed_kmh())
    );
    let _ = writeln!(
        out,
        "each input moved by −{p} % and +{p} %; change of each output in % of its base value; sorted by {}\n",
        FULL_OUTPUTS[output],
        p = crate::format::trim_float(analysis.step * 100.0)
    );
    const SHOWN: [usize; 5] = [0, 1, 4, 5, 6];
    let _ = writeln!(
        out,
        "{:<36} {:>9} {:>16} {:>16} {:>16} {:>16} {:>16}",
        "input", "base", "accel −/+", "pitch −/+", "roll −/+", "min load −/+", "worst seat −/+"
    );
    let base = analysis.base;
    let _ = writeln!(
        out,
        "{:<36} {:>9} {:>12.4} m/s² {:>12.4} deg {:>12.4} deg {:>16.4} {:>12.4} m/s²",
        "base values", "", base[0], base[1], base[4], base[5], base[6]
    );
    let cell = |changes: Option<[f64; 7]>, i: usize| {
        changes.map_or("–".to_string(), |c| format!("{:+.2}", c[i]))
    };
    for row in analysis.sorted_by(output) {
        let mut line = format!(
            "{:<36} {:>9}",
            format!("{} ({})", row.label, row.unit),
            crate::format::trim_float(row.base_value)
        );
        for i in SHOWN {
            let _ = write!(
                line,
                " {:>16}",
                format!("{} {}", cell(row.minus_pct, i), cell(row.plus_pct, i))
            );
        }
        out.push_str(line.trim_end());
        out.push('\n');
    }
    let mut line = format!(
        "{:<36} {:>9}",
        format!("worn dampers (damping × {})", WORN_DAMPING_FACTOR),
        ""
    );
    for i in SHOWN {
        let _ = write!(
            line,
            " {:>16}",
            format!("{:+.2}", analysis.worn_damper_pct[i])
        );
    }
    out.push_str(line.trim_end());
    out.push('\n');
    out
}

/// `bumpsim sensitivity --model full --format csv`: one row per input, the change of each
/// output lowered and raised.
pub fn sensitivity_csv(analysis: &FullSensitivity, output: usize) -> String {
    let mut out = String::from("input,base_value");
    for side in ["minus", "plus"] {
        for key in FULL_OUTPUTS {
            let _ = write!(out, ",{side}_{key}_change_pct");
        }
    }
    out.push('\n');
    for row in analysis.sorted_by(output) {
        let _ = write!(
            out,
            "{},{}",
            crate::report::csv::csv_text(&row.key),
            row.base_value
        );
        for changes in [row.minus_pct, row.plus_pct] {
            for i in 0..FULL_OUTPUTS.len() {
                match changes {
                    Some(c) => {
                        let _ = write!(out, ",{}", c[i]);
                    }
                    None => out.push(','),
                }
            }
        }
        out.push('\n');
    }
    out
}
