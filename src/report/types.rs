//! The machine interface as types: what `bumpsim run`, `compare`, `sweep`, `sensitivity`,
//! `check` and `validate` print with `--format json` (SPEC §6), one `#[derive(Serialize)]`
//! struct per object.
//!
//! Fields are in the order the keys are printed (serde keeps a struct's order), so the order
//! of a struct is part of the interface: add fields, never reorder or rename them. A key that
//! is printed as `null` is an `Option` without `skip_serializing_if`; a key that some reports
//! omit has `skip_serializing_if`.

use std::borrow::Cow;

use crate::model::forces::{StopRecord, SuspensionForces};
use crate::model::suspension::SuspensionModel;
use serde::Serialize;

use crate::model::assess::Assessment;
use crate::model::comfort::ComfortReaction;
use crate::model::halfcar::Signal;
use crate::model::metrics::{Oscillation, Peaks};
use crate::model::response::Response;
use crate::model::road::{Bump, Geometry, ProfileMode};
use crate::model::safety::{Interval, TravelLimit, WarningKind, WheelSafety};
use crate::model::scenario::{Scenario, WheelEvents};
use crate::model::studies::check::{DesignCriteria, SafetySpeed, SpeedResult, VehicleCheck};
use crate::model::studies::crossing::{Crossing, CrossingSpeeds};
use crate::model::studies::sensitivity::Sensitivity;
use crate::model::studies::sweep::{SweepPoint, SweepVariable};
use crate::model::studies::validation::{CaseResult, ValidationReport, ValidationTable};
use crate::model::vehicle::Vehicle;
use crate::reference::Table2Row;
use crate::report::check::DesignSpeedFrom;

/// One value per peak signal, under the signal's key (`peaks`, `peak_times_s`,
/// `paper_table2`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SignalValues {
    pub vertical_acceleration_mps2: f64,
    pub pitch_deg: f64,
    pub front_compression_m: f64,
    pub rear_compression_m: f64,
}

impl SignalValues {
    /// The four peak values.
    pub fn peaks(p: &Peaks) -> SignalValues {
        SignalValues {
            vertical_acceleration_mps2: p.vertical_acceleration.value,
            pitch_deg: p.pitch.value,
            front_compression_m: p.front_compression.value,
            rear_compression_m: p.rear_compression.value,
        }
    }

    /// The times of the four peaks (s).
    pub fn peak_times(p: &Peaks) -> SignalValues {
        SignalValues {
            vertical_acceleration_mps2: p.vertical_acceleration.time_s,
            pitch_deg: p.pitch.time_s,
            front_compression_m: p.front_compression.time_s,
            rear_compression_m: p.rear_compression.time_s,
        }
    }

    /// Four values in [`Signal::ALL`] order.
    pub fn of(values: [f64; 4]) -> SignalValues {
        SignalValues {
            vertical_acceleration_mps2: values[0],
            pitch_deg: values[1],
            front_compression_m: values[2],
            rear_compression_m: values[3],
        }
    }

    /// The paper's Table 2 row.
    pub fn table2(row: &Table2Row) -> SignalValues {
        SignalValues {
            vertical_acceleration_mps2: row.vertical_acceleration_mps2,
            pitch_deg: row.pitch_deg,
            front_compression_m: row.front_compression_m,
            rear_compression_m: row.rear_compression_m,
        }
    }
}

/// The vehicle as reports show it: its `[suspension]` section only when the non-linear model
/// is asked for, so that a run of the paper's linear model reports what it always did.
pub fn as_reported(vehicle: &Vehicle) -> Cow<'_, Vehicle> {
    if vehicle.suspension.is_some() && vehicle.preferred_suspension() == SuspensionModel::Linear {
        Cow::Owned(Vehicle {
            suspension: None,
            ..vehicle.clone()
        })
    } else {
        Cow::Borrowed(vehicle)
    }
}

/// The vehicle with its derived axle positions beside every parameter.
#[derive(Debug, Clone, Serialize)]
pub struct VehicleReport<'a> {
    #[serde(flatten)]
    pub vehicle: Cow<'a, Vehicle>,
    pub cg_to_front_axle_m: f64,
    pub cg_to_rear_axle_m: f64,
}

impl<'a> VehicleReport<'a> {
    pub fn new(vehicle: &'a Vehicle) -> VehicleReport<'a> {
        VehicleReport {
            vehicle: as_reported(vehicle),
            cg_to_front_axle_m: vehicle.cg_to_front_axle_m(),
            cg_to_rear_axle_m: vehicle.cg_to_rear_axle_m(),
        }
    }
}

/// The bump's shape and dimensions (its own keys, `"shape"` first), with the derived geometry
/// and the profile mode. Every shape has `length_m` and `height_m`, `area_m2` and `max_slope`;
/// the circular bump adds `radius_m` and `alpha_deg`.
#[derive(Debug, Clone, Serialize)]
pub struct BumpReport<'a> {
    #[serde(flatten)]
    pub bump: &'a Bump,
    /// Only for shapes whose own keys do not include it (a flat-top, a profile).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// Only for shapes whose own keys do not include it (a profile).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha_deg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub area_m2: Option<f64>,
    /// `"exact"` or `"paper"`.
    pub profile: &'static str,
    /// The paper's segments per half; `null` for the exact profile.
    pub points_per_half: Option<u32>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_slope: Option<f64>,
}

impl<'a> BumpReport<'a> {
    pub fn new(bump: &'a Bump, profile: ProfileMode) -> BumpReport<'a> {
        let (has_length, has_height) = match bump {
            Bump::Circular { .. } | Bump::Parabolic { .. } | Bump::Cosine { .. } => (true, true),
            Bump::FlatTop { .. } => (false, true),
            Bump::Profile(_) => (false, false),
        };
        let geometry = bump.geometry().ok();
        let circular = match &geometry {
            Some(Geometry::Circular(g)) => Some(g),
            _ => None,
        };
        let (profile, points_per_half) = profile_mode(profile);
        BumpReport {
            bump,
            length_m: (!has_length).then(|| bump.length_m()),
            height_m: (!has_height).then(|| bump.height_m()),
            radius_m: circular.map(|g| g.radius_m),
            alpha_deg: circular.map(|g| g.alpha_deg()),
            area_m2: geometry.as_ref().map(Geometry::area_m2),
            profile,
            points_per_half,
            max_slope: geometry.as_ref().map(Geometry::max_slope),
        }
    }
}

/// A profile mode as its JSON name and its segments per half (`None` for the exact profile).
pub fn profile_mode(profile: ProfileMode) -> (&'static str, Option<u32>) {
    match profile {
        ProfileMode::Exact => ("exact", None),
        ProfileMode::Paper { points_per_half } => ("paper", Some(points_per_half)),
    }
}

/// The `bump` object of a run: the [`BumpReport`], whether the tyre enveloping filter is on
/// (with the tyre radius when it is), and the preset the bump came from.
#[derive(Debug, Clone, Serialize)]
pub struct RoadReport<'a> {
    #[serde(flatten)]
    pub bump: BumpReport<'a>,
    pub enveloping: bool,
    pub tyre_radius_m: Option<f64>,
    /// The `--bump` name or file; `null` without one.
    pub preset: Option<&'a str>,
}

/// The low-pass applied to the vertical acceleration: its cutoff, and the peak as simulated,
/// before filtering. `peaks`, `peak_times_s` and `oscillation` then describe the filtered
/// acceleration.
#[derive(Debug, Clone, Serialize)]
pub struct LowpassReport {
    pub cutoff_hz: f64,
    pub filter: &'static str,
    pub signal: &'static str,
    pub unfiltered_vertical_acceleration_mps2: f64,
    pub unfiltered_peak_time_s: f64,
}

impl LowpassReport {
    /// The low-pass of a response, `None` when there is none.
    pub fn new(response: &Response) -> Option<LowpassReport> {
        response.lowpass.as_ref().map(|applied| LowpassReport {
            cutoff_hz: applied.cutoff_hz,
            filter: crate::model::filter::LOWPASS_DESCRIPTION,
            signal: "vertical_acceleration_mps2",
            unfiltered_vertical_acceleration_mps2: applied.unfiltered_peak.value,
            unfiltered_peak_time_s: applied.unfiltered_peak.time_s,
        })
    }
}

/// Stretches of time as `[start_s, end_s]` pairs.
#[derive(Debug, Clone)]
pub struct Intervals<'a>(pub &'a [Interval]);

impl Serialize for Intervals<'_> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.0.iter().map(|i| [i.start_s, i.end_s]))
    }
}

/// A suspension stop: whether it was struck, the travel to it and how close the wheel came.
#[derive(Debug, Clone, Serialize)]
pub struct TravelReport<'a> {
    pub hit: bool,
    pub travel_m: f64,
    pub peak_m: f64,
    pub peak_time_s: f64,
    pub margin_m: f64,
    pub first_hit_s: Option<f64>,
    pub intervals_s: Intervals<'a>,
    /// With the non-linear suspension only: the elastic stop (peak force, contact, energy).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop: Option<&'a StopRecord>,
}

impl<'a> TravelReport<'a> {
    pub fn new(limit: &'a TravelLimit) -> TravelReport<'a> {
        TravelReport {
            hit: limit.hit(),
            travel_m: limit.travel_m,
            peak_m: limit.peak.value,
            peak_time_s: limit.peak.time_s,
            margin_m: limit.margin_m,
            first_hit_s: limit.first_hit_s(),
            intervals_s: Intervals(&limit.exceeded),
            stop: limit.stop.as_ref(),
        }
    }
}

/// The `safety` object: tyre loads, wheels off the road and suspension stops, front and rear.
#[derive(Debug, Clone, Serialize)]
pub struct SafetyReport<'a> {
    pub tyre_contact: &'static str,
    pub front_static_load_n: f64,
    pub rear_static_load_n: f64,
    pub front_min_load_n: f64,
    pub rear_min_load_n: f64,
    pub front_min_load_time_s: f64,
    pub rear_min_load_time_s: f64,
    pub front_max_load_n: f64,
    pub rear_max_load_n: f64,
    pub front_min_load_ratio: f64,
    pub rear_min_load_ratio: f64,
    pub front_max_load_ratio: f64,
    pub rear_max_load_ratio: f64,
    pub front_airborne_s: f64,
    pub rear_airborne_s: f64,
    pub front_airborne_intervals_s: Intervals<'a>,
    pub rear_airborne_intervals_s: Intervals<'a>,
    pub front_bump_stop: TravelReport<'a>,
    pub rear_bump_stop: TravelReport<'a>,
    pub front_rebound_stop: TravelReport<'a>,
    pub rear_rebound_stop: TravelReport<'a>,
    pub warnings: Vec<String>,
}

impl<'a> SafetyReport<'a> {
    pub fn new(assessment: &'a Assessment) -> SafetyReport<'a> {
        let s = &assessment.safety;
        let (f, r): (&WheelSafety, &WheelSafety) = (&s.front, &s.rear);
        SafetyReport {
            tyre_contact: s.tyre_contact.name(),
            front_static_load_n: f.static_load_n,
            rear_static_load_n: r.static_load_n,
            front_min_load_n: f.min_load.value,
            rear_min_load_n: r.min_load.value,
            front_min_load_time_s: f.min_load.time_s,
            rear_min_load_time_s: r.min_load.time_s,
            front_max_load_n: f.max_load.value,
            rear_max_load_n: r.max_load.value,
            front_min_load_ratio: f.min_load_ratio,
            rear_min_load_ratio: r.min_load_ratio,
            front_max_load_ratio: f.max_load_ratio,
            rear_max_load_ratio: r.max_load_ratio,
            front_airborne_s: f.airborne_s,
            rear_airborne_s: r.airborne_s,
            front_airborne_intervals_s: Intervals(&f.airborne),
            rear_airborne_intervals_s: Intervals(&r.airborne),
            front_bump_stop: TravelReport::new(&f.bump_stop),
            rear_bump_stop: TravelReport::new(&r.bump_stop),
            front_rebound_stop: TravelReport::new(&f.rebound_stop),
            rear_rebound_stop: TravelReport::new(&r.rebound_stop),
            warnings: s.warnings().iter().map(|w| w.to_string()).collect(),
        }
    }
}

/// The `comfort` object: ISO 2631-1 measures of the weighted vertical acceleration.
#[derive(Debug, Clone, Serialize)]
pub struct ComfortReport {
    pub weighted_rms_mps2: f64,
    pub mtvv_mps2: f64,
    pub mtvv_time_s: f64,
    pub vdv: f64,
    pub crest_factor: f64,
    pub weighted_peak_mps2: f64,
    pub duration_s: f64,
    pub band: String,
    /// The measure the band is read from: `"mtvv"`.
    pub band_measure: &'static str,
}

impl ComfortReport {
    pub fn new(assessment: &Assessment) -> ComfortReport {
        let c = &assessment.comfort;
        ComfortReport {
            weighted_rms_mps2: c.weighted_rms_mps2,
            mtvv_mps2: c.mtvv.value,
            mtvv_time_s: c.mtvv.time_s,
            vdv: c.vdv,
            crest_factor: c.crest_factor,
            weighted_peak_mps2: c.weighted_peak.value,
            duration_s: c.duration_s,
            band: c.band.to_string(),
            band_measure: "mtvv",
        }
    }
}

/// What `bumpsim run --format json` prints for one simulated scenario (and `bumpsim compare
/// --format json` for each vehicle, in an array).
#[derive(Debug, Clone, Serialize)]
pub struct RunReport<'a> {
    pub vehicle: VehicleReport<'a>,
    pub bump: RoadReport<'a>,
    pub speed_kmh: f64,
    pub speed_mps: f64,
    pub time_step_s: f64,
    pub samples: usize,
    pub duration_s: f64,
    pub wheel_events_s: &'a WheelEvents,
    pub peaks: SignalValues,
    pub peak_times_s: SignalValues,
    /// `null` when no low-pass was applied.
    pub lowpass: Option<LowpassReport>,
    pub oscillation: &'a Oscillation,
    /// The paper's values, when the scenario is the one its Table 2 was computed for.
    pub paper_table2: Option<SignalValues>,
    pub tyre_contact: &'static str,
    pub safety: SafetyReport<'a>,
    pub comfort: ComfortReport,
    /// `"nonlinear"` with the non-linear suspension; absent with the paper's linear model.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub suspension: Option<&'static str>,
    /// With the non-linear suspension: per axle its stops and damper.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub suspension_forces: Option<&'a SuspensionForces>,
}

impl<'a> RunReport<'a> {
    /// The report of one run: its scenario, the response (low-passed when asked for), the
    /// assessment of the response as simulated, and the preset the bump came from.
    pub fn new(
        scenario: &'a Scenario,
        response: &'a Response,
        assessment: &'a Assessment,
        preset: Option<&'a str>,
    ) -> RunReport<'a> {
        RunReport {
            vehicle: VehicleReport::new(&scenario.vehicle),
            bump: RoadReport {
                bump: BumpReport::new(&scenario.bump, scenario.profile),
                enveloping: scenario.enveloping,
                tyre_radius_m: scenario
                    .enveloping
                    .then_some(scenario.vehicle.tyre_radius_m),
                preset,
            },
            speed_kmh: scenario.speed_kmh(),
            speed_mps: scenario.speed_mps,
            time_step_s: response.time_step_s,
            samples: response.len(),
            duration_s: response.t_s.last().copied().unwrap_or(0.0),
            wheel_events_s: &response.events,
            peaks: SignalValues::peaks(&response.peaks),
            peak_times_s: SignalValues::peak_times(&response.peaks),
            lowpass: LowpassReport::new(response),
            oscillation: &response.oscillation,
            paper_table2: super::paper_table2_row(scenario).map(|row| SignalValues::table2(&row)),
            tyre_contact: response.tyre_contact.name(),
            safety: SafetyReport::new(assessment),
            comfort: ComfortReport::new(assessment),
            suspension: response.forces.as_ref().map(|_| response.suspension.name()),
            suspension_forces: response.forces.as_ref(),
        }
    }
}

/// What `bumpsim check --format json` prints: the bump, the criteria, the overall verdict and
/// one [`VehicleCheckReport`] per vehicle.
#[derive(Debug, Clone, Serialize)]
pub struct CheckReport<'a> {
    pub bump: BumpReport<'a>,
    pub design_speed_kmh: f64,
    pub legal_speed_kmh: f64,
    pub speed_step_kmh: f64,
    pub discomfort_limit_mps2: f64,
    /// Up to which speed no wheel may leave the road and no stop be struck: `"legal"` or
    /// `"design"` (`--safe-up-to`).
    pub safety_speed: SafetySpeed,
    /// The ISO 2631-1 reaction the MTVV must reach at the legal speed, or `null` for the peak
    /// beyond the discomfort limit (`--legal-reaction`).
    pub legal_reaction: Option<ComfortReaction>,
    pub tyre_contact: &'static str,
    /// Every check passes for every vehicle.
    pub pass: bool,
    pub vehicles: Vec<VehicleCheckReport<'a>>,
    /// Where the design speed came from: `"option"` (`--design-speed`) or `"preset"` (the
    /// `--bump` preset's own).
    pub design_speed_from: &'static str,
    /// The `--bump` name or file; `null` without one.
    pub preset: Option<&'a str>,
    pub enveloping: bool,
    pub lowpass_hz: Option<f64>,
}

impl<'a> CheckReport<'a> {
    pub fn new(
        base: &'a Scenario,
        criteria: &DesignCriteria,
        design_speed_from: &DesignSpeedFrom,
        preset: Option<&'a str>,
        checks: &'a [VehicleCheck],
    ) -> CheckReport<'a> {
        CheckReport {
            bump: BumpReport::new(&base.bump, base.profile),
            design_speed_kmh: criteria.design_speed_kmh,
            legal_speed_kmh: criteria.legal_speed_kmh,
            speed_step_kmh: criteria.speed_step_kmh,
            discomfort_limit_mps2: criteria.discomfort_limit_mps2,
            safety_speed: criteria.safety_speed,
            legal_reaction: criteria.legal_reaction,
            tyre_contact: base.tyre_contact.name(),
            pass: checks.iter().all(VehicleCheck::passes),
            vehicles: checks.iter().map(VehicleCheckReport::new).collect(),
            design_speed_from: design_speed_from.key(),
            preset,
            enveloping: base.enveloping,
            lowpass_hz: criteria.lowpass_hz,
        }
    }
}

/// One vehicle's design check: each verdict, the speeds where a limit is first crossed, and the
/// record of every speed checked.
#[derive(Debug, Clone, Serialize)]
pub struct VehicleCheckReport<'a> {
    pub name: &'a str,
    pub pass: bool,
    pub comfortable_at_design_speed: bool,
    pub unpleasant_at_legal_speed: bool,
    pub wheels_stay_on_the_road: bool,
    pub suspension_within_travel: bool,
    pub discomfort_from_kmh: Option<f64>,
    pub lift_off_from_kmh: Option<f64>,
    pub stop_strike_from_kmh: Option<f64>,
    pub at_design_speed: SpeedCheckReport,
    pub at_legal_speed: SpeedCheckReport,
    pub speeds: Vec<SpeedCheckReport>,
    /// The speed up to which the crossing is comfortable and safe (km/h); `null` when nothing
    /// fails in the range or its lowest speed already fails (see `crossing_speeds`).
    pub comfortable_up_to_kmh: Option<f64>,
    /// `null` when the check computed none (a library caller's choice; `bumpsim check` always
    /// does).
    pub crossing_speeds: Option<CrossingSpeedsReport>,
}

impl<'a> VehicleCheckReport<'a> {
    pub fn new(c: &'a VehicleCheck) -> VehicleCheckReport<'a> {
        VehicleCheckReport {
            name: &c.vehicle,
            pass: c.passes(),
            comfortable_at_design_speed: c.comfortable_at_design_speed,
            unpleasant_at_legal_speed: c.unpleasant_at_legal_speed,
            wheels_stay_on_the_road: c.wheels_stay_on_the_road(),
            suspension_within_travel: c.suspension_within_travel(),
            discomfort_from_kmh: c.discomfort_from_kmh,
            lift_off_from_kmh: c.lift_off_from_kmh,
            stop_strike_from_kmh: c.stop_strike_from_kmh,
            at_design_speed: SpeedCheckReport::new(&c.at_design_speed),
            at_legal_speed: SpeedCheckReport::new(&c.at_legal_speed),
            speeds: c.speeds.iter().map(SpeedCheckReport::new).collect(),
            comfortable_up_to_kmh: c
                .crossings
                .as_ref()
                .and_then(CrossingSpeeds::comfortable_up_to_kmh),
            crossing_speeds: c.crossings.as_ref().map(CrossingSpeedsReport::new),
        }
    }
}

/// Where one criterion first fails: `status` `"at"` (with `speed_kmh`, the lowest speed found
/// to fail, and `passes_at_kmh`, the highest below it found to pass), `"never_in_range"` or
/// `"below_range"` (both speeds `null`).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct CrossingReport {
    pub status: &'static str,
    pub speed_kmh: Option<f64>,
    pub passes_at_kmh: Option<f64>,
}

impl CrossingReport {
    pub fn new(c: &Crossing) -> CrossingReport {
        CrossingReport {
            status: c.status(),
            speed_kmh: c.speed_kmh(),
            passes_at_kmh: match c {
                Crossing::At { passes_at_kmh, .. } => Some(*passes_at_kmh),
                _ => None,
            },
        }
    }
}

/// Where the MTVV first reaches one ISO 2631-1 Annex C boundary.
#[derive(Debug, Clone, Serialize)]
pub struct ComfortCrossingReport {
    pub mtvv_mps2: f64,
    /// The reaction whose range starts at this value (`null` if none).
    pub starts: Option<&'static str>,
    /// The reaction whose range ends at this value (`null` if none).
    pub ends: Option<&'static str>,
    #[serde(flatten)]
    pub crossing: CrossingReport,
}

/// The crossing speeds of one vehicle (see `model::studies::crossing`).
#[derive(Debug, Clone, Serialize)]
pub struct CrossingSpeedsReport {
    pub range_kmh: [f64; 2],
    pub tolerance_kmh: f64,
    pub comfortable_up_to: CrossingReport,
    /// What limits `comfortable_up_to`: `"discomfort"`, `"front_lift_off"`, `"rear_lift_off"`,
    /// `"front_stop_strike"`, `"rear_stop_strike"`; `null` when nothing fails in the range.
    pub comfortable_limited_by: Option<String>,
    pub front_lift_off: CrossingReport,
    pub rear_lift_off: CrossingReport,
    pub front_stop_strike: CrossingReport,
    pub rear_stop_strike: CrossingReport,
    pub discomfort_limit_mps2: f64,
    pub discomfort: CrossingReport,
    pub comfort: Vec<ComfortCrossingReport>,
    pub simulated_speeds: usize,
}

impl CrossingSpeedsReport {
    pub fn new(c: &CrossingSpeeds) -> CrossingSpeedsReport {
        CrossingSpeedsReport {
            range_kmh: c.range_kmh,
            tolerance_kmh: c.tolerance_kmh,
            comfortable_up_to: CrossingReport::new(&c.comfortable_up_to.crossing),
            comfortable_limited_by: c.comfortable_up_to.limited_by.map(|k| k.key()),
            front_lift_off: CrossingReport::new(&c.lift_off[0]),
            rear_lift_off: CrossingReport::new(&c.lift_off[1]),
            front_stop_strike: CrossingReport::new(&c.stop_strike[0]),
            rear_stop_strike: CrossingReport::new(&c.stop_strike[1]),
            discomfort_limit_mps2: c.discomfort_limit_mps2,
            discomfort: CrossingReport::new(&c.discomfort),
            comfort: c
                .comfort
                .iter()
                .map(|cc| ComfortCrossingReport {
                    mtvv_mps2: cc.boundary.mtvv_mps2,
                    starts: cc.boundary.starts.map(ComfortReaction::label),
                    ends: cc.boundary.ends.map(ComfortReaction::label),
                    crossing: CrossingReport::new(&cc.crossing),
                })
                .collect(),
            simulated_speeds: c.simulated_speeds,
        }
    }
}

/// One speed of a design check.
#[derive(Debug, Clone, Serialize)]
pub struct SpeedCheckReport {
    pub speed_kmh: f64,
    pub peak_vertical_acceleration_mps2: f64,
    pub mtvv_mps2: f64,
    pub comfort_band: String,
    pub front_airborne_s: f64,
    pub rear_airborne_s: f64,
    pub front_min_load_ratio: f64,
    pub rear_min_load_ratio: f64,
    pub stop_margin_m: f64,
    /// The worst stop struck; `null` when none is.
    pub stop_strike: Option<StopStrikeReport>,
}

impl SpeedCheckReport {
    pub fn new(s: &SpeedResult) -> SpeedCheckReport {
        SpeedCheckReport {
            speed_kmh: s.speed_kmh,
            peak_vertical_acceleration_mps2: s.peak_acceleration_mps2,
            mtvv_mps2: s.mtvv_mps2,
            comfort_band: s.band.to_string(),
            front_airborne_s: s.airborne_s[0],
            rear_airborne_s: s.airborne_s[1],
            front_min_load_ratio: s.min_load_ratio[0],
            rear_min_load_ratio: s.min_load_ratio[1],
            stop_margin_m: s.stop_margin_m,
            stop_strike: s.worst_stop.map(|(wheel, kind, excess)| StopStrikeReport {
                wheel: wheel.name(),
                stop: match kind {
                    WarningKind::ReboundStop => "rebound",
                    _ => "bump",
                },
                beyond_m: excess,
            }),
        }
    }
}

/// A suspension stop struck: which wheel, which stop (`"bump"` or `"rebound"`), how far beyond.
#[derive(Debug, Clone, Serialize)]
pub struct StopStrikeReport {
    pub wheel: &'static str,
    pub stop: &'static str,
    pub beyond_m: f64,
}

/// What `bumpsim validate --format json` prints: the table's provenance, the vehicle and
/// options, one [`CaseReport`] per case and the summary.
#[derive(Debug, Clone, Serialize)]
pub struct ValidationJson<'a> {
    pub table: TableSource<'a>,
    pub vehicle: Cow<'a, Vehicle>,
    pub profile: &'static str,
    pub points_per_half: Option<u32>,
    pub time_step_s: Option<f64>,
    pub lowpass: Option<LowpassSetting>,
    pub error_definition: &'static str,
    pub peak_count_definition: String,
    pub rows: Vec<CaseReport>,
    pub summary: SummaryReport,
}

impl<'a> ValidationJson<'a> {
    pub fn new(table: &'a ValidationTable, report: &'a ValidationReport) -> ValidationJson<'a> {
        let (profile, points_per_half) = profile_mode(report.options.profile);
        let s = &report.summary;
        ValidationJson {
            table: TableSource {
                title: &table.title,
                source: &table.source,
                measurement: &table.measurement,
                vehicle: &table.vehicle,
            },
            vehicle: as_reported(&report.vehicle),
            profile,
            points_per_half,
            time_step_s: report.options.time_step_s,
            lowpass: report.options.lowpass_hz.map(|cutoff_hz| LowpassSetting {
                cutoff_hz,
                filter: crate::model::filter::LOWPASS_DESCRIPTION,
                signal: "vertical_acceleration_mps2",
            }),
            error_definition: super::validation::ERROR_DEFINITION,
            peak_count_definition: super::validation::peak_count_definition(),
            rows: report.rows.iter().map(CaseReport::new).collect(),
            summary: SummaryReport {
                rows: report.rows.len(),
                mean_abs_error_pct: s.mean_abs_error_pct,
                max_abs_error_pct: s.max_abs_error_pct,
                paper_mean_abs_error_pct: s.paper_mean_abs_error_pct,
                paper_max_abs_error_pct: s.paper_max_abs_error_pct,
            },
        }
    }
}

/// Where a validation table comes from.
#[derive(Debug, Clone, Serialize)]
pub struct TableSource<'a> {
    pub title: &'a str,
    pub source: &'a str,
    pub measurement: &'a str,
    pub vehicle: &'a str,
}

/// A low-pass asked for (the cutoff, the filter and the signal it applies to).
#[derive(Debug, Clone, Serialize)]
pub struct LowpassSetting {
    pub cutoff_hz: f64,
    pub filter: &'static str,
    pub signal: &'static str,
}

/// One measured case beside our simulation and the paper's.
#[derive(Debug, Clone, Serialize)]
pub struct CaseReport {
    pub bump: String,
    pub height_cm: f64,
    pub length_cm: f64,
    pub height_m: f64,
    pub length_m: f64,
    pub speed_kmh: f64,
    pub time_step_s: f64,
    pub samples: usize,
    pub simulated_mps2: f64,
    pub simulated_time_s: f64,
    pub unfiltered_simulated_mps2: Option<f64>,
    /// `null` for a case without the paper's figures (a user's own).
    pub paper_simulated_mps2: Option<f64>,
    pub measured_mps2: f64,
    pub error_pct: f64,
    pub paper_error_pct: Option<f64>,
    pub paper_printed_error_pct: Option<f64>,
    pub peak_count: usize,
    pub front_peak_count: usize,
    pub rear_peak_count: usize,
    pub paper_front_peak_count: Option<usize>,
    pub paper_rear_peak_count: Option<usize>,
    pub band_mps2: f64,
    pub settling_time_s: Option<f64>,
    /// The bump's shape (`"circular"` for the paper's cases).
    pub shape: &'static str,
    /// The low-pass applied to this case (Hz): its own `lowpass_hz`, or `--lowpass`.
    pub lowpass_hz: Option<f64>,
}

impl CaseReport {
    pub fn new(row: &CaseResult) -> CaseReport {
        let case = &row.case;
        let response = &row.response;
        let o = &response.oscillation;
        CaseReport {
            bump: case.name(),
            height_cm: case
                .height_cm
                .unwrap_or(row.scenario.bump.height_m() * 100.0),
            length_cm: case
                .length_cm
                .unwrap_or(row.scenario.bump.length_m() * 100.0),
            height_m: row.scenario.bump.height_m(),
            length_m: row.scenario.bump.length_m(),
            speed_kmh: case.speed_kmh,
            time_step_s: response.time_step_s,
            samples: response.len(),
            simulated_mps2: row.simulated_mps2,
            simulated_time_s: response.peaks.vertical_acceleration.time_s,
            unfiltered_simulated_mps2: response.lowpass.as_ref().map(|a| a.unfiltered_peak.value),
            paper_simulated_mps2: case.paper_simulated_mps2,
            measured_mps2: case.measured_mps2,
            error_pct: row.error_pct,
            paper_error_pct: row.paper_error_pct,
            paper_printed_error_pct: case.paper_printed_error_pct,
            peak_count: o.peak_count,
            front_peak_count: o.front_peak_count,
            rear_peak_count: o.rear_peak_count,
            paper_front_peak_count: case.paper_front_peak_count,
            paper_rear_peak_count: case.paper_rear_peak_count,
            band_mps2: o.band_mps2,
            settling_time_s: o.settling_time_s,
            shape: row.scenario.bump.shape().name(),
            lowpass_hz: row.lowpass_hz,
        }
    }
}

/// The errors over every case, ours and the paper's.
#[derive(Debug, Clone, Serialize)]
pub struct SummaryReport {
    pub rows: usize,
    pub mean_abs_error_pct: f64,
    pub max_abs_error_pct: f64,
    /// Over the cases with the paper's figures; `null` when none has them.
    pub paper_mean_abs_error_pct: Option<f64>,
    pub paper_max_abs_error_pct: Option<f64>,
}

/// What `bumpsim sweep --format json` prints (its rows written as they are computed): the
/// variable and its unit, the bump and speed at the sweep's first point (`speed_kmh` `null` in a
/// speed sweep), the vehicles, one [`SweepRowReport`] per point and `lowpass_hz`.
#[derive(Debug, Clone, Serialize)]
pub struct SweepReport<'a, R> {
    pub variable: &'static str,
    pub unit: &'static str,
    pub bump: Option<BumpReport<'a>>,
    pub speed_kmh: Option<f64>,
    pub vehicles: Vec<&'a str>,
    pub rows: R,
    pub lowpass_hz: Option<f64>,
}

/// One point of a sweep: the vehicle, the value (under `value` and under its own key, one of
/// `speed_kmh`, `height_m`, `length_m`), the four peaks, and the point's safety and comfort.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRowReport<'a> {
    pub vehicle: &'a str,
    pub value: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    #[serde(flatten)]
    pub peaks: SignalValues,
    pub front_min_load_ratio: f64,
    pub rear_min_load_ratio: f64,
    pub front_airborne_s: f64,
    pub rear_airborne_s: f64,
    pub front_stop_excess_m: f64,
    pub rear_stop_excess_m: f64,
    pub mtvv_mps2: f64,
    pub comfort_band: String,
}

impl<'a> SweepRowReport<'a> {
    pub fn new(
        variable: SweepVariable,
        vehicle: &'a str,
        point: &SweepPoint,
    ) -> SweepRowReport<'a> {
        let at = |v: SweepVariable| (variable == v).then_some(point.value);
        let d = &point.verdict;
        SweepRowReport {
            vehicle,
            value: point.value,
            speed_kmh: at(SweepVariable::Speed),
            height_m: at(SweepVariable::Height),
            length_m: at(SweepVariable::Length),
            peaks: SignalValues::peaks(&point.peaks),
            front_min_load_ratio: d.min_load_ratio[0],
            rear_min_load_ratio: d.min_load_ratio[1],
            front_airborne_s: d.airborne_s[0],
            rear_airborne_s: d.airborne_s[1],
            front_stop_excess_m: d.stop_excess_m[0],
            rear_stop_excess_m: d.stop_excess_m[1],
            mtvv_mps2: d.mtvv_mps2,
            comfort_band: d.band.to_string(),
        }
    }
}

/// What `bumpsim sensitivity --format json` prints.
#[derive(Debug, Clone, Serialize)]
pub struct SensitivityReport<'a> {
    pub vehicle: &'a str,
    pub bump: BumpReport<'a>,
    pub speed_kmh: f64,
    pub step_pct: f64,
    /// The peak key the rows are sorted by.
    pub sorted_by: &'static str,
    pub base_peaks: SignalValues,
    pub rows: Vec<SensitivityRowReport<'a>>,
    pub lowpass_hz: Option<f64>,
    /// The run with every damping coefficient × 0.6 (a worn damper), beside the base.
    pub worn_damper: &'a crate::model::studies::sensitivity::WornDamper,
}

impl<'a> SensitivityReport<'a> {
    pub fn new(
        scenario: &'a Scenario,
        analysis: &'a Sensitivity,
        signal: Signal,
        lowpass_hz: Option<f64>,
    ) -> SensitivityReport<'a> {
        SensitivityReport {
            vehicle: &scenario.vehicle.name,
            bump: BumpReport::new(&scenario.bump, scenario.profile),
            speed_kmh: scenario.speed_kmh(),
            step_pct: analysis.step * 100.0,
            worn_damper: &analysis.worn_damper,
            sorted_by: signal.peak_key(),
            base_peaks: SignalValues::of(analysis.base_peaks),
            rows: analysis
                .sorted_by(signal)
                .into_iter()
                .map(|row| SensitivityRowReport {
                    input: &row.key,
                    label: &row.label,
                    unit: &row.unit,
                    base_value: row.base_value,
                    minus_change_pct: row.minus_pct.map(SignalValues::of),
                    plus_change_pct: row.plus_pct.map(SignalValues::of),
                })
                .collect(),
            lowpass_hz,
        }
    }
}

/// One input of a sensitivity analysis: its key, label, unit and base value, and the change of
/// each peak (% of its base value) when it is lowered and raised by the step (`null` when the
/// moved value is not allowed).
#[derive(Debug, Clone, Serialize)]
pub struct SensitivityRowReport<'a> {
    pub input: &'a str,
    pub label: &'a str,
    pub unit: &'a str,
    pub base_value: f64,
    pub minus_change_pct: Option<SignalValues>,
    pub plus_change_pct: Option<SignalValues>,
}
