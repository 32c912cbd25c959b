//! Sensitivity: how much each peak moves when one input at a time moves by ±step.
//!
//! The inputs are every vehicle parameter, the speed and the bump's length and height. The
//! changes are one-sided finite differences of the peaks, reported as percentages of the base
//! peak, so inputs with different units compare directly.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::model::scenario::Scenario;
use crate::model::simulate::Simulator;
use crate::model::studies::sweep::SweepVariable;
use crate::model::vehicle::PARAMETERS;

/// Largest relative step accepted (a parameter may move by at most ±90 %).
pub const MAX_STEP: f64 = 0.9;

/// How one input's change moves the four peaks.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityRow {
    /// Key of the input (`front.damping_ns_per_m`, `speed`, `length`, `height`).
    pub key: String,
    /// Human label.
    pub label: String,
    /// Unit of the input.
    pub unit: String,
    /// The input's value in the base scenario.
    pub base_value: f64,
    /// Change of each peak (in [`Signal::ALL`] order, % of the base peak) when the input is
    /// lowered by the step; `None` when the lowered value is not allowed.
    pub minus_pct: Option<[f64; 4]>,
    /// The same for the raised input.
    pub plus_pct: Option<[f64; 4]>,
}

impl SensitivityRow {
    /// The larger of the two changes of one peak, in absolute value (0 when neither exists).
    pub fn influence(&self, signal: Signal) -> f64 {
        let i = signal as usize;
        [self.minus_pct, self.plus_pct]
            .iter()
            .flatten()
            .map(|changes| changes[i].abs())
            .fold(0.0, f64::max)
    }
}

/// A sensitivity analysis of one scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    /// Relative step (0.1 = ±10 %).
    pub step: f64,
    /// The base scenario's peaks, in [`Signal::ALL`] order.
    pub base_peaks: [f64; 4],
    /// One row per input, in input order (see [`Sensitivity::sorted_by`]).
    pub rows: Vec<SensitivityRow>,
    /// The same scenario with worn dampers: every damping coefficient × [`WORN_DAMPING_FACTOR`].
    pub worn_damper: WornDamper,
}

/// Damping left in a worn damper: −40 %, about where periodic inspection rejects a damper
/// (EUSAMA-type test benches and the German §29 inspection flag dampers well below new).
pub const WORN_DAMPING_FACTOR: f64 = 0.6;

/// What worn dampers do to the scenario: the change of each peak, and with the non-linear
/// suspension the bump stops' peak forces before and after.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WornDamper {
    /// Damping kept (0.6: −40 %).
    pub damping_factor: f64,
    /// Change of each peak (in [`Signal::ALL`] order, % of the base peak).
    pub change_pct: [f64; 4],
    /// With the non-linear suspension: the largest bump-stop force, front and rear (N), new
    /// then worn.
    pub bump_stop_force_n: Option<[[f64; 2]; 2]>,
}

impl Sensitivity {
    /// The rows by decreasing influence on one peak.
    pub fn sorted_by(&self, signal: Signal) -> Vec<&SensitivityRow> {
        let mut rows: Vec<&SensitivityRow> = self.rows.iter().collect();
        rows.sort_by(|a, b| b.influence(signal).total_cmp(&a.influence(signal)));
        rows
    }
}

/// Checks a relative step: above 0 and at most [`MAX_STEP`].
pub fn check_step(step: f64) -> Result<f64> {
    if step.is_finite() && step > 0.0 && step <= MAX_STEP {
        Ok(step)
    } else {
        Err(Error::input(
            "step",
            format!(
                "{}% is not allowed; the step must be above 0 % and at most {} %",
                step * 100.0,
                MAX_STEP * 100.0
            ),
        ))
    }
}

/// One input of the analysis and how to move it.
enum Input {
    Vehicle(usize),
    Scenario(SweepVariable),
}

impl Input {
    fn all() -> impl Iterator<Item = Input> {
        (0..PARAMETERS.len())
            .map(Input::Vehicle)
            .chain(SweepVariable::ALL.into_iter().map(Input::Scenario))
    }

    fn describe(&self, base: &Scenario) -> (String, String, String, f64) {
        match self {
            Input::Vehicle(i) => {
                let p = &PARAMETERS[*i];
                (
                    p.key.to_string(),
                    p.label.to_string(),
                    p.unit.to_string(),
                    (p.get)(&base.vehicle),
                )
            }
            Input::Scenario(v) => {
                let label = match v {
                    SweepVariable::Speed => "speed",
                    SweepVariable::Height => "bump height",
                    SweepVariable::Length => "bump length",
                };
                (
                    v.name().to_string(),
                    label.to_string(),
                    v.unit().to_string(),
                    v.value_of(base),
                )
            }
        }
    }

    /// The scenario with this input scaled by `factor`, or `None` when that is not allowed.
    fn scaled(&self, base: &Scenario, factor: f64) -> Option<Scenario> {
        match self {
            Input::Vehicle(i) => {
                let p = &PARAMETERS[*i];
                let mut s = base.clone();
                s.vehicle.set(p.key, (p.get)(&base.vehicle) * factor).ok()?;
                s.validate().ok()?;
                Some(s)
            }
            Input::Scenario(v) => v.apply(base, v.value_of(base) * factor).ok(),
        }
    }
}

/// Runs the analysis: two simulations per input, each with one input moved by ∓`step`.
pub fn analyse(simulator: &mut Simulator, base: &Scenario, step: f64) -> Result<Sensitivity> {
    analyse_filtered(simulator, base, step, None)
}

/// [`analyse`] with the acceleration low-passed at `lowpass_hz` before its peak is taken.
pub fn analyse_filtered(
    simulator: &mut Simulator,
    base: &Scenario,
    step: f64,
    lowpass_hz: Option<f64>,
) -> Result<Sensitivity> {
    analyse_with_progress(simulator, base, step, lowpass_hz, &mut || {})
}

/// Scenarios one analysis runs, or skips when a moved input is not allowed: the base, two per
/// input and the worn dampers.
pub fn scenario_count() -> usize {
    2 + 2 * (PARAMETERS.len() + SweepVariable::ALL.len())
}

/// [`analyse_filtered`], calling `on_scenario` after each of its [`scenario_count`] scenarios
/// (skipped ones included).
pub fn analyse_with_progress(
    simulator: &mut Simulator,
    base: &Scenario,
    step: f64,
    lowpass_hz: Option<f64>,
    on_scenario: &mut dyn FnMut(),
) -> Result<Sensitivity> {
    let step = check_step(step)?;
    let mut response = Response::default();
    let mut peaks_of = |scenario: &Scenario, response: &mut Response| -> Result<[f64; 4]> {
        // Only the peaks are read: the two-rate run gives the fine run's.
        match lowpass_hz {
            Some(cutoff_hz) => {
                simulator.simulate_into(scenario, response)?;
                response.apply_lowpass(cutoff_hz)?;
            }
            None => simulator.simulate_two_rate_into(scenario, response)?,
        }
        Ok(response.peaks.values())
    };
    let base_peaks = peaks_of(base, &mut response)?;
    let stop_forces = |response: &Response| {
        response.forces.as_ref().map(|f| {
            [
                f.front.bump_stop.peak_force.value,
                f.rear.bump_stop.peak_force.value,
            ]
        })
    };
    let base_stops = stop_forces(&response);
    on_scenario();
    let mut changes = |scenario: Option<Scenario>| -> Result<Option<[f64; 4]>> {
        let Some(scenario) = scenario else {
            on_scenario();
            return Ok(None);
        };
        let moved = peaks_of(&scenario, &mut response)?;
        on_scenario();
        Ok(Some(std::array::from_fn(|i| {
            if base_peaks[i] == 0.0 {
                0.0
            } else {
                (moved[i] - base_peaks[i]) / base_peaks[i].abs() * 100.0
            }
        })))
    };
    let mut rows = Vec::new();
    for input in Input::all() {
        let (key, label, unit, base_value) = input.describe(base);
        let minus_pct = changes(input.scaled(base, 1.0 - step))?;
        let plus_pct = changes(input.scaled(base, 1.0 + step))?;
        rows.push(SensitivityRow {
            key,
            label,
            unit,
            base_value,
            minus_pct,
            plus_pct,
        });
    }
    let worn = Scenario {
        vehicle: base.vehicle.with_damping_scaled(WORN_DAMPING_FACTOR),
        ..base.clone()
    };
    let change_pct = changes(Some(worn))?.unwrap_or_default();
    let worn_damper = WornDamper {
        damping_factor: WORN_DAMPING_FACTOR,
        change_pct,
        bump_stop_force_n: base_stops.zip(stop_forces(&response)).map(|(a, b)| [a, b]),
    };
    Ok(Sensitivity {
        step,
        base_peaks,
        rows,
        worn_damper,
    })
}
