//! The studies of the full vehicle: one run read (with the low-pass of `--lowpass`), the
//! design check, a sweep and the sensitivity, each as the half-car's study is and with each
//! wheel's verdict, the roll and the worst occupant point beside it.
//!
//! A study reads its criteria per axle as the half-car's does (a wheel of the axle off the
//! road, a suspension of the axle beyond a stop, the smaller load of the two), so that a full
//! vehicle with equal left and right wheels over a full-width bump gives the half-car's
//! verdict; the per-wheel records say which wheel it was.

use serde::Serialize;

use crate::error::Result;
use crate::model::comfort::ComfortBand;
use crate::model::contact::Wheel;
use crate::model::filter::Lowpass;
use crate::model::fullcar::{
    Corner, FullAssessment, FullResponse, FullScenario, FullSimulator, assess_full,
};
use crate::model::metrics::{self, Peaks};
use crate::model::safety::{WarningKind, WheelSafety};
use crate::model::scenario::kmh_to_mps;
use crate::model::studies::check::{self, DesignCriteria, SpeedResult, VehicleCheck};
use crate::model::studies::crossing::{self, SpeedSample};
use crate::model::studies::sensitivity::{WORN_DAMPING_FACTOR, check_step};
use crate::model::studies::sweep::{SweepVariable, Verdict};
use crate::model::vehicle::{AxleSide, PARAMETERS};

/// A full-vehicle run costs about this many half-car runs of the same scenario, for the work
/// limits of the commands (`benches/fullcar.rs` measures 2.6–2.9× for the default scenario,
/// simulated and assessed; seats, a cushion's short time step and the unilateral tyre cost
/// more, so the limit counts with a margin).
pub const FULL_WORK_FACTOR: f64 = 4.0;

/// The non-linear suspension on four wheels costs about this many linear full-vehicle runs
/// of the same scenario (measured 6–9× with D's asymmetric damper, over the paper's example
/// and the 10 × 90 cm module under the left wheels: docs/performance.md; counted with a
/// margin).
pub const FULL_NONLINEAR_WORK_FACTOR: f64 = 12.0;

/// A full-vehicle scenario to run, with the low-pass cutoff (Hz) its peaks are read through.
#[derive(Debug, Clone, PartialEq)]
pub struct FullRun {
    /// The scenario.
    pub full: FullScenario,
    /// Low-pass the vertical accelerations (at the centre of gravity and at each occupant
    /// point) at this cutoff before their peaks are taken.
    pub lowpass_hz: Option<f64>,
}

/// What a [`FullRun`] produces, every number finite.
#[derive(Debug, Clone, PartialEq)]
pub struct FullRunOutcome {
    /// The scenario run.
    pub full: FullScenario,
    /// The response, its vertical acceleration at the centre of gravity low-passed when asked.
    pub response: FullResponse,
    /// Safety and comfort from the response before any low-pass; with a low-pass, each
    /// occupant point's peak is read from its low-passed acceleration (its ISO 2631-1 measures
    /// from the acceleration as simulated).
    pub assessment: FullAssessment,
}

impl FullRun {
    /// Simulates, assesses and low-passes, in that order, as the half-car's `Run` does.
    pub fn run(self, simulator: &mut FullSimulator) -> Result<FullRunOutcome> {
        let mut response = simulator.simulate(&self.full)?;
        let mut assessment = assess_full(&self.full.scenario.vehicle, &response);
        assessment.check_finite()?;
        if let Some(cutoff_hz) = self.lowpass_hz {
            let r = &mut response.response;
            r.apply_lowpass(cutoff_hz)?;
            let filter = Lowpass::new(cutoff_hz, r.time_step_s)?;
            let mut filtered = Vec::new();
            for ride in &mut assessment.occupants {
                filter.filtfilt_into(&ride.acceleration_mps2, &mut filtered);
                crate::finite::ensure_finite_series(
                    &format!("the low-passed acceleration at `{}`", ride.occupant.name),
                    &filtered,
                )?;
                ride.peak = metrics::max_abs(&r.t_s, &filtered);
            }
        }
        response.check_finite()?;
        Ok(FullRunOutcome {
            full: self.full,
            response,
            assessment,
        })
    }
}

/// One wheel's verdict over a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct WheelVerdict {
    /// Smallest tyre load over the static load; below 0 with the linear tyre where the wheel
    /// would have left the road.
    pub min_load_ratio: f64,
    /// Time off the road (s).
    pub airborne_s: f64,
    /// How far beyond its bump or rebound stop the suspension went (m); 0 within the travel.
    pub stop_excess_m: f64,
    /// A stop struck: beyond the travel with the linear suspension (which has no stop), the
    /// stop's force above its strike threshold with the non-linear one, as the half-car's
    /// verdict counts it.
    pub stop_hit: bool,
    /// With the non-linear suspension, the larger peak force of the wheel's two stops (N).
    pub stop_force_n: Option<f64>,
}

impl WheelVerdict {
    /// The verdict of one wheel's safety record.
    pub fn of(w: &WheelSafety) -> WheelVerdict {
        WheelVerdict {
            min_load_ratio: w.min_load_ratio,
            airborne_s: w.airborne_s,
            stop_excess_m: (-w.bump_stop.margin_m)
                .max(-w.rebound_stop.margin_m)
                .max(0.0),
            stop_hit: w.bump_stop.hit() || w.rebound_stop.hit(),
            stop_force_n: match (&w.bump_stop.stop, &w.rebound_stop.stop) {
                (Some(b), Some(r)) => Some(b.peak_force.value.max(r.peak_force.value)),
                _ => None,
            },
        }
    }

    /// True when the wheel left the road.
    pub fn lift_off(&self) -> bool {
        self.airborne_s > 0.0
    }

    /// True when its suspension struck a stop: beyond the travel with the linear suspension,
    /// by the stop's force with the non-linear one.
    pub fn stop_struck(&self) -> bool {
        self.stop_hit
    }
}

/// The occupant point that fared worst (the largest MTVV) in a run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OccupantVerdict {
    /// The point's name (`driver`, `rear seat`).
    pub name: String,
    /// max |vertical acceleration| at the point (m/s²), low-passed when the study asks.
    pub peak_acceleration_mps2: f64,
    /// ISO 2631-1 MTVV at the point (m/s²).
    pub mtvv_mps2: f64,
    /// ISO 2631-1 Annex C reaction to it.
    pub band: ComfortBand,
}

/// What a study reads off one full-vehicle run beyond the half-car's verdict.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct FullVerdict {
    /// Each wheel, in [`Corner`] order.
    pub wheels: [WheelVerdict; 4],
    /// max |roll| (deg).
    pub roll_deg: f64,
    /// max |roll rate| (deg/s).
    pub roll_rate_deg_per_s: f64,
    /// The worst occupant point; `None` for a vehicle without any.
    pub worst_occupant: Option<OccupantVerdict>,
}

impl FullVerdict {
    /// The verdict of one run.
    pub fn of(response: &FullResponse, assessment: &FullAssessment) -> FullVerdict {
        FullVerdict {
            wheels: assessment.safety.wheels.each_ref().map(WheelVerdict::of),
            roll_deg: response.peaks.roll_deg.value,
            roll_rate_deg_per_s: response.peaks.roll_rate_deg_per_s.value,
            worst_occupant: assessment.worst_occupant().map(|ride| OccupantVerdict {
                name: ride.occupant.name.clone(),
                peak_acceleration_mps2: ride.peak.value,
                mtvv_mps2: ride.comfort.mtvv.value,
                band: ride.comfort.band,
            }),
        }
    }

    /// One wheel's verdict.
    pub fn wheel(&self, corner: Corner) -> &WheelVerdict {
        &self.wheels[corner.index()]
    }

    /// The wheels of an axle: left, then right.
    fn axle(&self, axle: Wheel) -> [&WheelVerdict; 2] {
        match axle {
            Wheel::Front => [&self.wheels[0], &self.wheels[1]],
            Wheel::Rear => [&self.wheels[2], &self.wheels[3]],
        }
    }

    /// Per axle, as the half-car reads its wheels: the smaller load ratio of the axle's two
    /// wheels, the longer time off the road, the larger excess beyond a stop.
    pub fn per_axle(&self) -> ([f64; 2], [f64; 2], [f64; 2]) {
        let read = |f: &dyn Fn(&WheelVerdict) -> f64, combine: fn(f64, f64) -> f64| {
            Wheel::BOTH.map(|axle| {
                let [l, r] = self.axle(axle);
                combine(f(l), f(r))
            })
        };
        (
            read(&|w| w.min_load_ratio, f64::min),
            read(&|w| w.airborne_s, f64::max),
            read(&|w| w.stop_excess_m, f64::max),
        )
    }

    /// The wheels that left the road.
    pub fn lifted_wheels(&self) -> Vec<Corner> {
        Corner::ALL
            .into_iter()
            .filter(|c| self.wheel(*c).lift_off())
            .collect()
    }

    /// The wheels whose suspension went beyond a stop.
    pub fn struck_wheels(&self) -> Vec<Corner> {
        Corner::ALL
            .into_iter()
            .filter(|c| self.wheel(*c).stop_struck())
            .collect()
    }
}

/// The half-car's verdict of a full-vehicle run, read per axle ([`FullVerdict::per_axle`]).
pub fn axle_verdict(full: &FullVerdict, assessment: &FullAssessment) -> Verdict {
    let (min_load_ratio, airborne_s, stop_excess_m) = full.per_axle();
    Verdict {
        min_load_ratio,
        airborne_s,
        stop_excess_m,
        mtvv_mps2: assessment.comfort.mtvv.value,
        band: assessment.comfort.band,
    }
}

fn axle_of(corner: Corner) -> Wheel {
    match corner.axle() {
        AxleSide::Front => Wheel::Front,
        AxleSide::Rear => Wheel::Rear,
    }
}

/// One speed of a full-vehicle check: the half-car's record, read per axle, and the wheels'.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullSpeedResult {
    /// The half-car's record of the speed, each axle's wheels read together.
    pub axles: SpeedResult,
    /// Each wheel, the roll and the worst occupant.
    pub full: FullVerdict,
}

/// Reads one speed of a check from a full-vehicle run.
fn speed_result(speed_kmh: f64, outcome: &FullRunOutcome) -> FullSpeedResult {
    let (response, assessment) = (&outcome.response, &outcome.assessment);
    let full = FullVerdict::of(response, assessment);
    let (min_load_ratio, airborne_s, stop_excess_m) = full.per_axle();
    let worst_stop = assessment
        .safety
        .warnings()
        .into_iter()
        .filter(|w| w.kind != WarningKind::Airborne)
        .max_by(|a, b| a.excess_m.total_cmp(&b.excess_m))
        .map(|w| (axle_of(w.wheel), w.kind, w.excess_m));
    let stop_margin_m = assessment
        .safety
        .wheels
        .iter()
        .flat_map(|w| [w.bump_stop.margin_m, w.rebound_stop.margin_m])
        .fold(f64::INFINITY, f64::min);
    FullSpeedResult {
        axles: SpeedResult {
            speed_kmh,
            peak_acceleration_mps2: response.response.peaks.vertical_acceleration.value,
            mtvv_mps2: assessment.comfort.mtvv.value,
            band: assessment.comfort.band,
            airborne_s,
            min_load_ratio,
            worst_stop,
            stop_margin_m,
            stop_excess_m,
        },
        full,
    }
}

/// The design check of one full vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullVehicleCheck {
    /// The half-car's check, each axle's two wheels read together: the same criteria and
    /// verdicts.
    pub check: VehicleCheck,
    /// Each speed checked (as `check.speeds`): the wheels, the roll and the worst occupant.
    pub speeds: Vec<FullVerdict>,
    /// The lowest speed, up to the safety limit, at which each wheel left the road.
    pub lift_off_from_kmh: [Option<f64>; 4],
    /// The lowest speed, up to the safety limit, at which each wheel's suspension struck a stop.
    pub stop_strike_from_kmh: [Option<f64>; 4],
}

impl FullVehicleCheck {
    /// True when every check passes.
    pub fn passes(&self) -> bool {
        self.check.passes()
    }

    /// The wheels, the roll and the worst occupant at one of the speeds checked.
    pub fn at(&self, speed_kmh: f64) -> Option<&FullVerdict> {
        self.check
            .speeds
            .iter()
            .position(|s| (s.speed_kmh - speed_kmh).abs() < 1e-9)
            .map(|i| &self.speeds[i])
    }
}

/// Checks one full vehicle against the criteria (which must be valid): `base` is the vehicle,
/// the bump, its width and the offset, and every model option; its speed is ignored. The
/// criteria's low-pass applies as in [`check::check_scenario`]; `on_speed` is called after each
/// speed of the grid.
pub fn check_full(
    simulator: &mut FullSimulator,
    base: &FullScenario,
    criteria: &DesignCriteria,
    on_speed: &dyn Fn(),
) -> Result<FullVehicleCheck> {
    let mut full = base.clone();
    let mut results = Vec::new();
    for speed_kmh in criteria.speeds_kmh() {
        full.scenario.speed_mps = kmh_to_mps(speed_kmh);
        let outcome = FullRun {
            full: full.clone(),
            lowpass_hz: criteria.lowpass_hz,
        }
        .run(simulator)?;
        results.push(speed_result(speed_kmh, &outcome));
        on_speed();
    }
    let crossings = match criteria.crossing_tolerance_kmh {
        Some(tolerance) => {
            let grid: Vec<SpeedSample> = results.iter().map(|r| r.axles.sample()).collect();
            Some(crossing::from_scan(
                &grid,
                criteria.discomfort_limit_mps2,
                tolerance,
                &mut |kmh| {
                    let mut at = base.clone();
                    at.scenario.speed_mps = kmh_to_mps(kmh);
                    let outcome = FullRun {
                        full: at,
                        lowpass_hz: criteria.lowpass_hz,
                    }
                    .run(simulator)?;
                    Ok(speed_result(kmh, &outcome).axles.sample())
                },
            )?)
        }
        None => None,
    };
    let safety_limit = criteria.safety_limit_kmh() + 1e-9;
    let first = |test: &dyn Fn(&WheelVerdict) -> bool| {
        Corner::ALL.map(|corner| {
            results
                .iter()
                .find(|r| r.axles.speed_kmh <= safety_limit && test(r.full.wheel(corner)))
                .map(|r| r.axles.speed_kmh)
        })
    };
    let lift_off_from_kmh = first(&WheelVerdict::lift_off);
    let stop_strike_from_kmh = first(&WheelVerdict::stop_struck);
    let (axles, speeds): (Vec<SpeedResult>, Vec<FullVerdict>) =
        results.into_iter().map(|r| (r.axles, r.full)).unzip();
    Ok(FullVehicleCheck {
        check: check::verdicts(
            base.scenario.vehicle.name.clone(),
            axles,
            crossings,
            criteria,
        ),
        speeds,
        lift_off_from_kmh,
        stop_strike_from_kmh,
    })
}

/// One point of a full-vehicle sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullSweepPoint {
    /// The swept variable's value (km/h or m).
    pub value: f64,
    /// The half-car's four peaks (front and rear compression of the axle means).
    pub peaks: Peaks,
    /// The half-car's verdict, each axle's two wheels read together.
    pub verdict: Verdict,
    /// Each wheel, the roll and the worst occupant.
    pub full: FullVerdict,
}

/// The full-vehicle scenario of a sweep's point: the swept value applied to the scenario along
/// the road (speed, bump height or length), the bump's width and the offset kept.
pub fn sweep_case(
    base: &FullScenario,
    variable: SweepVariable,
    value: f64,
) -> Result<FullScenario> {
    let case = crate::model::studies::sweep::case(&base.scenario, variable, value)?;
    Ok(FullScenario {
        scenario: case.scenario,
        ..base.clone()
    })
}

/// Runs one point of a full-vehicle sweep; every number of it checked to be finite.
pub fn sweep_point(
    simulator: &mut FullSimulator,
    full: FullScenario,
    value: f64,
    lowpass_hz: Option<f64>,
) -> Result<FullSweepPoint> {
    let outcome = FullRun { full, lowpass_hz }.run(simulator)?;
    let full = FullVerdict::of(&outcome.response, &outcome.assessment);
    let point = FullSweepPoint {
        value,
        peaks: outcome.response.response.peaks,
        verdict: axle_verdict(&full, &outcome.assessment),
        full,
    };
    crate::finite::ensure_finite("the sweep point", &point)?;
    Ok(point)
}

/// The outputs the full vehicle's sensitivity reports, in this order.
/// (their JSON keys): the half-car's four peaks, the largest roll, the smallest tyre load over
/// its static load of any wheel, and the worst occupant point's MTVV.
pub const FULL_OUTPUTS: [&str; 7] = [
    "vertical_acceleration_mps2",
    "pitch_deg",
    "front_compression_m",
    "rear_compression_m",
    "roll_deg",
    "min_load_ratio",
    "worst_occupant_mtvv_mps2",
];

/// How one input's change moves the full vehicle's outputs ([`FULL_OUTPUTS`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullSensitivityRow {
    /// Key of the input (`front.damping_ns_per_m`, `speed`, `length`, `height`).
    pub key: String,
    /// Human label.
    pub label: String,
    /// Unit of the input.
    pub unit: String,
    /// The input's value in the base scenario.
    pub base_value: f64,
    /// Change of each output (% of its base value) with the input lowered by the step;
    /// `None` when the lowered value is not allowed.
    pub minus_pct: Option<[f64; 7]>,
    /// The same for the raised input.
    pub plus_pct: Option<[f64; 7]>,
}

impl FullSensitivityRow {
    /// The larger of the two changes of one output (an index of [`FULL_OUTPUTS`]), in absolute
    /// value (0 when neither exists).
    pub fn influence(&self, output: usize) -> f64 {
        [self.minus_pct, self.plus_pct]
            .iter()
            .flatten()
            .map(|changes| changes[output].abs())
            .fold(0.0, f64::max)
    }
}

/// A sensitivity analysis of one full-vehicle scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FullSensitivity {
    /// Relative step (0.1 = ±10 %).
    pub step: f64,
    /// The base scenario's outputs, in [`FULL_OUTPUTS`] order (the worst occupant's MTVV 0
    /// without occupant points).
    pub base: [f64; 7],
    /// One row per input: every vehicle parameter, then speed, height and length.
    pub rows: Vec<FullSensitivityRow>,
    /// Change of each output (%) with every damping coefficient × [`WORN_DAMPING_FACTOR`].
    pub worn_damper_pct: [f64; 7],
}

impl FullSensitivity {
    /// The rows by decreasing influence on one output (an index of [`FULL_OUTPUTS`]).
    pub fn sorted_by(&self, output: usize) -> Vec<&FullSensitivityRow> {
        let mut rows: Vec<&FullSensitivityRow> = self.rows.iter().collect();
        rows.sort_by(|a, b| b.influence(output).total_cmp(&a.influence(output)));
        rows
    }
}

/// Scenarios one full-vehicle analysis runs (as the half-car's): the base, two per input, the
/// worn dampers.
pub fn sensitivity_count() -> usize {
    crate::model::studies::sensitivity::scenario_count()
}

fn outputs(outcome: &FullRunOutcome) -> [f64; 7] {
    let r = &outcome.response;
    let [a, p, f, rr] = r.response.peaks.values();
    let min_load = outcome
        .assessment
        .safety
        .wheels
        .iter()
        .map(|w| w.min_load_ratio)
        .fold(f64::INFINITY, f64::min);
    let occupant = outcome
        .assessment
        .worst_occupant()
        .map_or(0.0, |w| w.comfort.mtvv.value);
    // A vehicle symmetric over a symmetric bump rolls by rounding error only; its changes
    // would be noise over noise, so that roll counts as none.
    let roll = r.peaks.roll_deg.value;
    let roll = if roll < ROLL_NOISE_DEG { 0.0 } else { roll };
    [a, p, f, rr, roll, min_load, occupant]
}

/// Below this the largest roll of a run is rounding error (deg), for the sensitivity's changes.
pub const ROLL_NOISE_DEG: f64 = 1e-9;

/// The sensitivity of a full-vehicle scenario: two runs per input, each with one input moved by
/// ∓`step`, as [`crate::model::studies::sensitivity::analyse_with_progress`] does for the
/// half-car; `on_scenario` is called after each of [`sensitivity_count`] scenarios.
pub fn sensitivity_full(
    simulator: &mut FullSimulator,
    base: &FullScenario,
    step: f64,
    lowpass_hz: Option<f64>,
    on_scenario: &mut dyn FnMut(),
) -> Result<FullSensitivity> {
    let step = check_step(step)?;
    let mut run = |full: &FullScenario| -> Result<[f64; 7]> {
        Ok(outputs(
            &FullRun {
                full: full.clone(),
                lowpass_hz,
            }
            .run(simulator)?,
        ))
    };
    let base_outputs = run(base)?;
    on_scenario();
    let mut changes = |full: Option<FullScenario>| -> Result<Option<[f64; 7]>> {
        let Some(full) = full else {
            on_scenario();
            return Ok(None);
        };
        let moved = run(&full)?;
        on_scenario();
        Ok(Some(std::array::from_fn(|i| {
            if base_outputs[i] == 0.0 {
                0.0
            } else {
                (moved[i] - base_outputs[i]) / base_outputs[i].abs() * 100.0
            }
        })))
    };
    let mut rows = Vec::new();
    for p in PARAMETERS {
        let value = (p.get)(&base.scenario.vehicle);
        let moved = |factor: f64| {
            let mut full = base.clone();
            full.scenario.vehicle.set(p.key, value * factor).ok()?;
            full.validate().ok()?;
            Some(full)
        };
        rows.push(FullSensitivityRow {
            key: p.key.to_string(),
            label: p.label.to_string(),
            unit: p.unit.to_string(),
            base_value: value,
            minus_pct: changes(moved(1.0 - step))?,
            plus_pct: changes(moved(1.0 + step))?,
        });
    }
    for v in SweepVariable::ALL {
        let value = v.value_of(&base.scenario);
        let moved = |factor: f64| sweep_case(base, v, value * factor).ok();
        let label = match v {
            SweepVariable::Speed => "speed",
            SweepVariable::Height => "bump height",
            SweepVariable::Length => "bump length",
        };
        rows.push(FullSensitivityRow {
            key: v.name().to_string(),
            label: label.to_string(),
            unit: v.unit().to_string(),
            base_value: value,
            minus_pct: changes(moved(1.0 - step))?,
            plus_pct: changes(moved(1.0 + step))?,
        });
    }
    let mut worn = base.clone();
    worn.scenario.vehicle = base
        .scenario
        .vehicle
        .with_damping_scaled(WORN_DAMPING_FACTOR);
    let worn_damper_pct = changes(Some(worn))?.unwrap_or_default();
    Ok(FullSensitivity {
        step,
        base: base_outputs,
        rows,
        worn_damper_pct,
    })
}

/// Simulates `base` at `speed_kmh` on four wheels and reads what the crossing-speed criteria
/// need, each axle's two wheels read together (as [`check_full`] reads its speeds).
pub fn sample_full(
    simulator: &mut FullSimulator,
    base: &FullScenario,
    lowpass_hz: Option<f64>,
    speed_kmh: f64,
) -> Result<SpeedSample> {
    let mut at = base.clone();
    at.scenario.speed_mps = kmh_to_mps(speed_kmh);
    let outcome = FullRun {
        full: at,
        lowpass_hz,
    }
    .run(simulator)?;
    Ok(speed_result(speed_kmh, &outcome).axles.sample())
}

/// The crossing speeds of a full vehicle (its speed ignored) over `range`, bisected to
/// `tolerance_kmh`, as [`crossing::crossing_speeds`] finds the half-car's.
pub fn crossing_speeds_full(
    simulator: &mut FullSimulator,
    base: &FullScenario,
    lowpass_hz: Option<f64>,
    range: &crossing::SpeedRange,
    discomfort_limit_mps2: f64,
    tolerance_kmh: f64,
) -> Result<crossing::CrossingSpeeds> {
    range.validate()?;
    let mut evaluate = |kmh: f64| sample_full(simulator, base, lowpass_hz, kmh);
    let grid = range
        .speeds_kmh()
        .into_iter()
        .map(&mut evaluate)
        .collect::<Result<Vec<_>>>()?;
    crossing::from_scan(&grid, discomfort_limit_mps2, tolerance_kmh, &mut evaluate)
}
