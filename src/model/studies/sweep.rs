//! Sweeps: the peaks of one scenario as one input (speed, bump height or bump length) runs
//! over a range, the others fixed.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::model::assess::Assessment;
use crate::model::comfort::ComfortBand;
use crate::model::metrics::Peaks;
use crate::model::response::Response;
use crate::model::road::inputs::{InputKey, InputValue};
use crate::model::safety::{Safety, WheelSafety};
use crate::model::scenario::{Scenario, kmh_to_mps};
use crate::model::simulate::Simulator;

/// The input a sweep varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SweepVariable {
    /// Vehicle speed (km/h).
    Speed,
    /// Bump height (m).
    Height,
    /// Bump length (m).
    Length,
}

impl SweepVariable {
    /// Every variable, in the order the UI cycles through them.
    pub const ALL: [SweepVariable; 3] = [
        SweepVariable::Speed,
        SweepVariable::Height,
        SweepVariable::Length,
    ];

    /// Name as on the command line.
    pub fn name(self) -> &'static str {
        match self {
            SweepVariable::Speed => "speed",
            SweepVariable::Height => "height",
            SweepVariable::Length => "length",
        }
    }

    /// The bump input this variable sets; `None` for the speed.
    pub fn input(self) -> Option<InputKey> {
        match self {
            SweepVariable::Speed => None,
            SweepVariable::Height => Some(InputKey::HeightM),
            SweepVariable::Length => Some(InputKey::LengthM),
        }
    }

    /// Unit of the swept values.
    pub fn unit(self) -> &'static str {
        match self {
            SweepVariable::Speed => "km/h",
            SweepVariable::Height | SweepVariable::Length => "m",
        }
    }

    /// The variable's value in a scenario (km/h or m).
    pub fn value_of(self, scenario: &Scenario) -> f64 {
        match self {
            SweepVariable::Speed => scenario.speed_kmh(),
            SweepVariable::Height => scenario.bump.height_m(),
            SweepVariable::Length => scenario.bump.length_m(),
        }
    }

    /// A copy of the scenario with the variable set to `value` (km/h or m), checked.
    pub fn apply(self, scenario: &Scenario, value: f64) -> Result<Scenario> {
        let mut out = scenario.clone();
        match self.input() {
            None => out.speed_mps = kmh_to_mps(value),
            // The shape checks the new dimension (a flat-top has no single length to set, a
            // measured profile neither length nor height).
            Some(key) => out.bump.set_input(key, InputValue::Length(value))?,
        }
        out.validate()?;
        Ok(out)
    }
}

/// An inclusive range `start:stop:step`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepRange {
    /// First value.
    pub start: f64,
    /// Last value (included when the steps land on it).
    pub stop: f64,
    /// Spacing, positive.
    pub step: f64,
}

impl SweepRange {
    /// Most values a sweep may have.
    pub const MAX_POINTS: usize = 100_000;

    /// The values `start, start + step, …` up to `stop` inclusive (a last value within a
    /// millionth of a step of `stop` counts as `stop`, so 10:100:0.1 ends at 100).
    pub fn values(&self, field: &str) -> Result<Vec<f64>> {
        let SweepRange { start, stop, step } = *self;
        if !(start.is_finite() && stop.is_finite() && step.is_finite()) {
            return Err(Error::input(
                field,
                "the range's start, stop and step must be finite numbers",
            ));
        }
        if step <= 0.0 {
            return Err(Error::input(
                field,
                format!(
                    "the step {} is not allowed; it must be greater than 0",
                    crate::error::num(step)
                ),
            ));
        }
        if stop < start {
            return Err(Error::input(
                field,
                format!("the range ends ({stop}) before it starts ({start})"),
            ));
        }
        let intervals = ((stop - start) / step + 1e-6).floor();
        if intervals + 1.0 > Self::MAX_POINTS as f64 {
            return Err(Error::input(
                field,
                format!(
                    "the range has {} values, more than the limit of {}",
                    intervals + 1.0,
                    Self::MAX_POINTS
                ),
            ));
        }
        let n = intervals as usize + 1;
        Ok((0..n)
            .map(|i| {
                let v = start + i as f64 * step;
                // Snap away the last-bit error of the sum, so that values read as typed (0.3,
                // not 0.30000000000000004); anything larger than rounding noise is kept.
                let snapped = (v * 1e9).round() / 1e9;
                if (snapped - v).abs() <= 1e-12 * v.abs().max(1.0) {
                    snapped
                } else {
                    v
                }
            })
            .collect())
    }
}

/// One point of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SweepPoint {
    /// The swept variable's value (km/h or m).
    pub value: f64,
    /// The peaks at that value.
    pub peaks: Peaks,
    /// The safety and comfort verdict at that value.
    pub verdict: Verdict,
}

/// The safety and comfort of one run, as a sweep reports it per point: read from the motion as
/// simulated (before any low-pass), like the `safety` and `comfort` of `bumpsim run`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Verdict {
    /// Smallest tyre load over the static load, front and rear; below 0 with the linear tyre
    /// where the wheel would have left the road.
    pub min_load_ratio: [f64; 2],
    /// Time off the road, front and rear (s).
    pub airborne_s: [f64; 2],
    /// How far beyond its bump or rebound stop each suspension went, front and rear (m); 0
    /// within the travel.
    pub stop_excess_m: [f64; 2],
    /// ISO 2631-1 MTVV of the Wk-weighted vertical acceleration (m/s²), the measure the band
    /// is read from.
    pub mtvv_mps2: f64,
    /// ISO 2631-1 Annex C reaction to the MTVV.
    pub band: ComfortBand,
}

impl Verdict {
    /// The verdict of an assessment.
    pub fn of(assessment: &Assessment) -> Verdict {
        let s = &assessment.safety;
        let excess = |w: &WheelSafety| {
            (-w.bump_stop.margin_m)
                .max(-w.rebound_stop.margin_m)
                .max(0.0)
        };
        Verdict {
            min_load_ratio: [s.front.min_load_ratio, s.rear.min_load_ratio],
            airborne_s: [s.front.airborne_s, s.rear.airborne_s],
            stop_excess_m: [excess(&s.front), excess(&s.rear)],
            mtvv_mps2: assessment.comfort.mtvv.value,
            band: assessment.comfort.band,
        }
    }
}

/// One point of a sweep to run: the swept value as requested and its scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepCase {
    /// The swept variable's value (km/h or m), exactly as requested.
    pub value: f64,
    /// The scenario with that value.
    pub scenario: Scenario,
}

/// Checks every point of a sweep before anything is simulated, so that a bad range fails at
/// once with the offending value.
pub fn scenarios(
    base: &Scenario,
    variable: SweepVariable,
    values: &[f64],
) -> Result<Vec<SweepCase>> {
    values
        .iter()
        .map(|&value| case(base, variable, value))
        .collect()
}

/// One point of a sweep, checked; a value out of range is an error that names it.
pub fn case(base: &Scenario, variable: SweepVariable, value: f64) -> Result<SweepCase> {
    let scenario = variable.apply(base, value).map_err(|e| match e {
        Error::Input { field, message } => Error::input(
            variable.name(),
            format!(
                "at {} {} in the sweep: {field}: {message}",
                crate::error::num(value),
                variable.unit()
            ),
        ),
        other => other,
    })?;
    Ok(SweepCase { value, scenario })
}

/// Whether a wheel left the road (or, with the paper's linear tyre, would have: its load went
/// negative) and whether a suspension stop was struck at one point of a sweep.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct PointSafety {
    /// A wheel left the road.
    pub lift_off: bool,
    /// A bump or rebound stop was struck.
    pub stop_struck: bool,
}

impl PointSafety {
    /// The verdict of one run's safety assessment.
    pub fn of(safety: &Safety) -> PointSafety {
        PointSafety {
            lift_off: safety.any_airborne(),
            stop_struck: safety.any_stop_hit(),
        }
    }

    /// The same verdict from a sweep point's [`Verdict`]: time off the road, or a suspension
    /// beyond a stop.
    pub fn of_verdict(verdict: &Verdict) -> PointSafety {
        PointSafety {
            lift_off: verdict.airborne_s.iter().any(|&t| t > 0.0),
            stop_struck: verdict.stop_excess_m.iter().any(|&e| e > 0.0),
        }
    }
}

/// The lowest swept values at which a wheel first leaves the road and a stop is first struck
/// (`None`: not anywhere in the sweep).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct FirstCrossings {
    /// The lowest value with a wheel off the road.
    pub lift_off: Option<f64>,
    /// The lowest value with a stop struck.
    pub stop_struck: Option<f64>,
}

/// Where a sweep first becomes unsafe, from its points' values and verdicts (in any order;
/// non-finite values are skipped).
pub fn first_crossings(points: impl IntoIterator<Item = (f64, PointSafety)>) -> FirstCrossings {
    let lowest = |current: Option<f64>, value: f64| Some(current.map_or(value, |c| c.min(value)));
    points
        .into_iter()
        .filter(|(value, _)| value.is_finite())
        .fold(FirstCrossings::default(), |mut first, (value, safety)| {
            if safety.lift_off {
                first.lift_off = lowest(first.lift_off, value);
            }
            if safety.stop_struck {
                first.stop_struck = lowest(first.stop_struck, value);
            }
            first
        })
}

/// Runs a sweep on one thread. `keep_going(done)` is asked before each point; when it says
/// no, the sweep stops and `Ok(None)` is returned (a newer request has made it moot).
pub fn run(
    simulator: &mut Simulator,
    cases: &[SweepCase],
    mut keep_going: impl FnMut(usize) -> bool,
) -> Result<Option<Vec<SweepPoint>>> {
    let mut response = Response::default();
    let mut assessment = Assessment::default();
    let mut points = Vec::with_capacity(cases.len());
    for (done, case) in cases.iter().enumerate() {
        if !keep_going(done) {
            return Ok(None);
        }
        points.push(point(
            simulator,
            &mut response,
            &mut assessment,
            case,
            None,
        )?);
    }
    Ok(Some(points))
}

/// Simulates one case into `response`, assesses it into `assessment` (both reused), then
/// low-passes the acceleration when asked (the peaks only, as `bumpsim run --lowpass`), and
/// returns the point; every number of it checked to be finite.
pub fn point(
    simulator: &mut Simulator,
    response: &mut Response,
    assessment: &mut Assessment,
    case: &SweepCase,
    lowpass_hz: Option<f64>,
) -> Result<SweepPoint> {
    // A point reads peaks, verdicts and comfort measures, never the series: the free motion
    // after the bump at the output rate is enough (the low-pass needs the uniform run).
    if lowpass_hz.is_some() {
        simulator.simulate_into(&case.scenario, response)?;
    } else {
        simulator.simulate_two_rate_into(&case.scenario, response)?;
    }
    simulator.assess_into(&case.scenario.vehicle, response, assessment);
    let verdict = Verdict::of(assessment);
    if let Some(cutoff_hz) = lowpass_hz {
        response.apply_lowpass(cutoff_hz)?;
    }
    let point = SweepPoint {
        value: case.value,
        peaks: response.peaks,
        verdict,
    };
    // The series were checked by the simulator; the peaks and the verdict are read off them,
    // but a row is printed from these, so they are checked too.
    crate::finite::ensure_finite("the sweep point", &point)?;
    Ok(point)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::bump::{Bump, ProfileMode};
    use crate::presets;

    #[test]
    fn first_crossings_are_the_lowest_unsafe_values() {
        let safe = PointSafety::default();
        let lift = PointSafety {
            lift_off: true,
            stop_struck: false,
        };
        let both = PointSafety {
            lift_off: true,
            stop_struck: true,
        };
        let points = [
            (40.0, both),
            (10.0, safe),
            (20.0, safe),
            (30.0, lift),
            (f64::NAN, both),
            (50.0, both),
        ];
        let first = first_crossings(points);
        assert_eq!(first.lift_off, Some(30.0));
        assert_eq!(first.stop_struck, Some(40.0));
        assert_eq!(first_crossings([(10.0, safe)]), FirstCrossings::default());
    }

    #[test]
    fn a_high_bump_lifts_a_wheel_off_in_the_sweep_where_a_single_run_does() {
        let base = Scenario::new(
            presets::vehicle("C").unwrap(),
            Bump::Circular {
                length_m: 0.9,
                height_m: 0.08,
            },
            ProfileMode::Exact,
            10.0,
        );
        let cases = scenarios(&base, SweepVariable::Speed, &[10.0, 30.0, 60.0]).unwrap();
        let mut simulator = Simulator::new();
        let verdicts: Vec<(f64, PointSafety)> = cases
            .iter()
            .map(|case| {
                let response = simulator.simulate(&case.scenario).unwrap();
                let assessment = simulator.assess(&case.scenario.vehicle, &response);
                (case.value, PointSafety::of(&assessment.safety))
            })
            .collect();
        let first = first_crossings(verdicts.iter().copied());
        let unsafe_values: Vec<f64> = verdicts
            .iter()
            .filter(|(_, s)| s.lift_off)
            .map(|(v, _)| *v)
            .collect();
        assert_eq!(
            first.lift_off,
            unsafe_values.first().copied(),
            "{verdicts:?}"
        );
        assert!(
            first.lift_off.is_some(),
            "8 cm over 0.9 m lifts a wheel by 60 km/h"
        );
    }

    #[test]
    fn ranges_are_inclusive_and_read_as_typed() {
        let r = SweepRange {
            start: 10.0,
            stop: 100.0,
            step: 5.0,
        };
        let v = r.values("speed").unwrap();
        assert_eq!(v.len(), 19);
        assert_eq!((v[0], v[18]), (10.0, 100.0));
        let fine = SweepRange {
            start: 0.1,
            stop: 0.3,
            step: 0.1,
        }
        .values("height")
        .unwrap();
        assert_eq!(fine, vec![0.1, 0.2, 0.3]);
        let odd = SweepRange {
            start: 0.0,
            stop: 1.0,
            step: 0.3,
        }
        .values("x")
        .unwrap();
        assert_eq!(odd.len(), 4, "{odd:?}");
        assert_eq!(
            SweepRange {
                start: 5.0,
                stop: 5.0,
                step: 1.0
            }
            .values("x")
            .unwrap(),
            vec![5.0]
        );
        for bad in [
            SweepRange {
                start: 1.0,
                stop: 0.0,
                step: 1.0,
            },
            SweepRange {
                start: 0.0,
                stop: 1.0,
                step: 0.0,
            },
            SweepRange {
                start: 0.0,
                stop: 1.0,
                step: -1.0,
            },
            SweepRange {
                start: 0.0,
                stop: f64::NAN,
                step: 1.0,
            },
            SweepRange {
                start: 0.0,
                stop: 1e9,
                step: 1.0,
            },
        ] {
            assert!(
                bad.values("speed")
                    .unwrap_err()
                    .to_string()
                    .starts_with("invalid speed:")
            );
        }
    }

    #[test]
    fn a_sweep_point_out_of_range_names_its_value() {
        let base = Scenario::new(
            presets::vehicle("C").unwrap(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            50.0,
        );
        let err = scenarios(&base, SweepVariable::Height, &[0.05, 1.0, 3.0])
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("invalid height: at 3 m in the sweep"),
            "{err}"
        );
        let err = scenarios(&base, SweepVariable::Speed, &[50.0, 400.0])
            .unwrap_err()
            .to_string();
        assert!(err.contains("400 km/h"), "{err}");
    }

    #[test]
    fn a_stopped_sweep_returns_nothing() {
        let base = Scenario::new(
            presets::vehicle("C").unwrap(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            50.0,
        );
        let list = scenarios(&base, SweepVariable::Speed, &[30.0, 40.0, 50.0]).unwrap();
        let mut simulator = Simulator::new();
        assert_eq!(run(&mut simulator, &list, |done| done < 2).unwrap(), None);
        assert_eq!(
            run(&mut simulator, &list, |_| true).unwrap().unwrap().len(),
            3
        );
    }
}
