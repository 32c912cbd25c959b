//! Crossing speeds: for one vehicle over one bump, the speed at which each criterion first
//! fails — a wheel leaves the road, a suspension stop is struck, the peak acceleration passes
//! the discomfort limit, the ISO 2631-1 MTVV passes each boundary of the Annex C comfort
//! reactions — found by a coarse scan over a range of speeds and then bisection of the first
//! interval where the criterion turns from passing to failing, to a set tolerance (0.1 km/h by
//! default).
//!
//! A criterion that passes at every speed of the range is reported as never failing in it, one
//! that fails already at the lowest speed as failing from below the range: never as a made-up
//! number. The responses are not monotonic in speed (a wheel can lift off in a window of
//! speeds and stay on above it), so the result is the *first* failure the scan sees: a window
//! narrower than the scan's step can be missed, which is why the step is the caller's choice.
//!
//! [`CrossingSpeeds::comfortable_up_to`] folds the answer into the one number a traffic
//! simulator or a routing engine needs: the speed up to which the crossing is comfortable (the
//! peak acceleration within the discomfort limit) and safe (no wheel off the road, no stop
//! struck).

use std::collections::HashMap;

use serde::Serialize;

use crate::error::{Error, Result, require_positive};
use crate::model::comfort::ComfortReaction;
use crate::model::contact::Wheel;
use crate::model::scenario::{Scenario, check_speed_kmh, kmh_to_mps};
use crate::model::simulate::Simulator;
use crate::model::studies::run::Run;

/// Bisection tolerance (km/h): the crossing speed is known to within this.
pub const DEFAULT_TOLERANCE_KMH: f64 = 0.1;
/// Most speeds a coarse scan may have.
pub const MAX_SCAN_SPEEDS: usize = 3000;

/// What one speed did, as far as the crossing criteria need it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedSample {
    /// The speed (km/h).
    pub speed_kmh: f64,
    /// Peak |vertical acceleration| at the centre of gravity (m/s²), low-passed when asked.
    pub peak_acceleration_mps2: f64,
    /// ISO 2631-1 MTVV of the Wk-weighted acceleration (m/s²).
    pub mtvv_mps2: f64,
    /// Time off the road, front and rear (s).
    pub airborne_s: [f64; 2],
    /// How far beyond its bump or rebound stop each suspension went, front and rear (m); 0
    /// when within its travel.
    pub stop_excess_m: [f64; 2],
}

/// A boundary between the comfort reactions of ISO 2631-1 Annex C, on the MTVV: where one
/// reaction's range starts or another's ends (the ranges overlap, as the standard prints them).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComfortBoundary {
    /// The MTVV at the boundary (m/s²).
    pub mtvv_mps2: f64,
    /// The reaction whose range starts here, if any.
    pub starts: Option<ComfortReaction>,
    /// The reaction whose range ends here, if any.
    pub ends: Option<ComfortReaction>,
}

impl ComfortBoundary {
    /// Every boundary of the Annex C ranges above 0, in rising order.
    pub fn all() -> Vec<ComfortBoundary> {
        let mut values: Vec<f64> = ComfortReaction::ALL
            .iter()
            .flat_map(|r| {
                let (lo, hi) = r.range_mps2();
                [lo, hi]
            })
            .filter(|v| v.is_finite() && *v > 0.0)
            .collect();
        values.sort_by(f64::total_cmp);
        values.dedup();
        values
            .into_iter()
            .map(|v| ComfortBoundary {
                mtvv_mps2: v,
                starts: ComfortReaction::ALL
                    .into_iter()
                    .find(|r| r.range_mps2().0 == v),
                ends: ComfortReaction::ALL
                    .into_iter()
                    .find(|r| r.range_mps2().1 == v),
            })
            .collect()
    }
}

/// A pass/fail criterion of a crossing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Criterion {
    /// The wheel leaves the road (airborne time above 0).
    LiftOff(Wheel),
    /// The suspension goes beyond its bump or rebound stop.
    StopStrike(Wheel),
    /// Peak |vertical acceleration| above the discomfort limit (m/s²).
    Discomfort(f64),
    /// The MTVV reaches the boundary (a value on the boundary belongs to the range above it,
    /// as in [`crate::model::comfort::ComfortBand::of`]).
    Comfort(ComfortBoundary),
}

impl Criterion {
    /// True when the sample fails the criterion.
    pub fn fails(&self, s: &SpeedSample) -> bool {
        match *self {
            Criterion::LiftOff(wheel) => s.airborne_s[wheel as usize] > 0.0,
            Criterion::StopStrike(wheel) => s.stop_excess_m[wheel as usize] > 0.0,
            Criterion::Discomfort(limit) => s.peak_acceleration_mps2 > limit,
            Criterion::Comfort(b) => s.mtvv_mps2 >= b.mtvv_mps2,
        }
    }

    /// A short name in the problem's words, for keys and messages (`front_lift_off`).
    pub fn key(&self) -> String {
        match self {
            Criterion::LiftOff(wheel) => format!("{}_lift_off", wheel.name()),
            Criterion::StopStrike(wheel) => format!("{}_stop_strike", wheel.name()),
            Criterion::Discomfort(_) => "discomfort".to_string(),
            Criterion::Comfort(b) => format!("mtvv_{}", b.mtvv_mps2),
        }
    }
}

/// Where a criterion first fails in the range.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Crossing {
    /// It passes at every speed of the scan.
    NeverInRange,
    /// It fails already at the lowest speed of the scan.
    BelowRange,
    /// It first fails between two speeds at most the tolerance apart.
    At {
        /// The lowest speed found to fail (km/h): the crossing speed.
        from_kmh: f64,
        /// The highest speed below it found to pass (km/h).
        passes_at_kmh: f64,
    },
}

impl Crossing {
    /// The crossing speed, when the criterion first fails inside the range.
    pub fn speed_kmh(&self) -> Option<f64> {
        match self {
            Crossing::At { from_kmh, .. } => Some(*from_kmh),
            _ => None,
        }
    }

    /// Its JSON status: `"at"`, `"never_in_range"` or `"below_range"`.
    pub fn status(&self) -> &'static str {
        match self {
            Crossing::NeverInRange => "never_in_range",
            Crossing::BelowRange => "below_range",
            Crossing::At { .. } => "at",
        }
    }

    /// Ordering by how early the criterion fails: below the range first, then by speed, never
    /// in range last.
    fn earliness(&self) -> f64 {
        match self {
            Crossing::BelowRange => f64::NEG_INFINITY,
            Crossing::At { from_kmh, .. } => *from_kmh,
            Crossing::NeverInRange => f64::INFINITY,
        }
    }
}

/// The crossing of one comfort boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComfortCrossing {
    /// The boundary.
    pub boundary: ComfortBoundary,
    /// Where the MTVV first reaches it.
    pub crossing: Crossing,
}

/// The speed up to which a crossing is comfortable and safe, and what limits it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComfortableUpTo {
    /// The first of the discomfort, lift-off and stop-strike crossings.
    pub crossing: Crossing,
    /// The criterion that fails first; `None` when none fails in the range.
    pub limited_by: Option<Criterion>,
}

/// Every crossing speed of one vehicle over one bump.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrossingSpeeds {
    /// The lowest and highest speed scanned (km/h).
    pub range_kmh: [f64; 2],
    /// The bisection tolerance (km/h).
    pub tolerance_kmh: f64,
    /// First lift-off of the front and the rear wheel.
    pub lift_off: [Crossing; 2],
    /// First stop strike (bump or rebound) of the front and the rear suspension.
    pub stop_strike: [Crossing; 2],
    /// The discomfort limit on the peak acceleration (m/s²) and where it is first passed.
    pub discomfort_limit_mps2: f64,
    /// Where the peak acceleration first passes the discomfort limit.
    pub discomfort: Crossing,
    /// Where the MTVV first reaches each Annex C boundary, in rising order of the boundary.
    pub comfort: Vec<ComfortCrossing>,
    /// The speed up to which the crossing is comfortable and safe.
    pub comfortable_up_to: ComfortableUpTo,
    /// Speeds simulated in all (the scan and the bisections).
    pub simulated_speeds: usize,
}

impl CrossingSpeeds {
    /// The comfortable crossing speed (km/h) when it lies in the range; `None` when nothing
    /// fails in it (comfortable throughout) or already its lowest speed fails.
    pub fn comfortable_up_to_kmh(&self) -> Option<f64> {
        self.comfortable_up_to.crossing.speed_kmh()
    }
}

/// The coarse scan: `from_kmh`, `from_kmh + step_kmh`, … up to `to_kmh` (included).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedRange {
    /// Lowest speed (km/h).
    pub from_kmh: f64,
    /// Highest speed (km/h).
    pub to_kmh: f64,
    /// Step of the coarse scan (km/h).
    pub step_kmh: f64,
}

impl Default for SpeedRange {
    /// 5 to 120 km/h in steps of 1 km/h.
    fn default() -> Self {
        SpeedRange {
            from_kmh: 5.0,
            to_kmh: 120.0,
            step_kmh: 1.0,
        }
    }
}

impl SpeedRange {
    /// Checks the range: speeds allowed for a scenario, `to ≥ from`, a positive step and at
    /// most [`MAX_SCAN_SPEEDS`] speeds.
    pub fn validate(&self) -> Result<()> {
        check_speed_kmh("crossing range start", self.from_kmh)?;
        check_speed_kmh("crossing range end", self.to_kmh)?;
        if self.to_kmh < self.from_kmh {
            return Err(Error::input(
                "crossing range end",
                format!(
                    "{} km/h is below the start {} km/h",
                    crate::error::num(self.to_kmh),
                    crate::error::num(self.from_kmh)
                ),
            ));
        }
        require_positive("crossing range step", self.step_kmh, "km/h")?;
        let count = (self.to_kmh - self.from_kmh) / self.step_kmh + 1.0;
        if count > MAX_SCAN_SPEEDS as f64 {
            return Err(Error::input(
                "crossing range step",
                format!(
                    "{} km/h would scan {count:.0} speeds, more than the limit of {MAX_SCAN_SPEEDS}",
                    crate::error::num(self.step_kmh)
                ),
            ));
        }
        Ok(())
    }

    /// The speeds of the scan, in rising order, the last one `to_kmh`.
    pub fn speeds_kmh(&self) -> Vec<f64> {
        let mut speeds: Vec<f64> = (0..)
            .map(|i| self.from_kmh + f64::from(i) * self.step_kmh)
            .take_while(|&v| v < self.to_kmh - 1e-9)
            .collect();
        speeds.push(self.to_kmh);
        speeds
    }
}

/// Simulates `base` at `speed_kmh` (its vertical acceleration low-passed at `lowpass_hz` when
/// given, as `bumpsim run --lowpass` does) and reads what the criteria need.
pub fn sample(
    simulator: &mut Simulator,
    base: &Scenario,
    lowpass_hz: Option<f64>,
    speed_kmh: f64,
) -> Result<SpeedSample> {
    let mut scenario = base.clone();
    scenario.speed_mps = kmh_to_mps(speed_kmh);
    let outcome = Run {
        scenario,
        lowpass_hz,
    }
    .run(simulator)?;
    let safety = &outcome.assessment.safety;
    let excess = |w: &crate::model::safety::WheelSafety| {
        (-w.bump_stop.margin_m)
            .max(-w.rebound_stop.margin_m)
            .max(0.0)
    };
    Ok(SpeedSample {
        speed_kmh,
        peak_acceleration_mps2: outcome.response.peaks.vertical_acceleration.value,
        mtvv_mps2: outcome.assessment.comfort.mtvv.value,
        airborne_s: [safety.front.airborne_s, safety.rear.airborne_s],
        stop_excess_m: [excess(&safety.front), excess(&safety.rear)],
    })
}

/// The crossing speeds of `base` (its speed ignored) over `range`, bisected to `tolerance_kmh`;
/// `on_speed` is called after each speed simulated.
pub fn crossing_speeds(
    simulator: &mut Simulator,
    base: &Scenario,
    lowpass_hz: Option<f64>,
    range: &SpeedRange,
    discomfort_limit_mps2: f64,
    tolerance_kmh: f64,
    on_speed: &mut dyn FnMut(),
) -> Result<CrossingSpeeds> {
    range.validate()?;
    let mut evaluate = |kmh: f64| {
        let s = sample(simulator, base, lowpass_hz, kmh);
        on_speed();
        s
    };
    let grid = range
        .speeds_kmh()
        .into_iter()
        .map(&mut evaluate)
        .collect::<Result<Vec<_>>>()?;
    from_scan(&grid, discomfort_limit_mps2, tolerance_kmh, &mut evaluate)
}

/// The crossing speeds from a coarse scan already simulated (`grid`, rising speeds), bisecting
/// with `evaluate` (which simulates one speed) where a criterion turns from passing to failing.
pub fn from_scan(
    grid: &[SpeedSample],
    discomfort_limit_mps2: f64,
    tolerance_kmh: f64,
    evaluate: &mut dyn FnMut(f64) -> Result<SpeedSample>,
) -> Result<CrossingSpeeds> {
    let (Some(first), Some(last)) = (grid.first(), grid.last()) else {
        return Err(Error::input("crossing speeds", "the scan has no speed"));
    };
    require_positive("crossing tolerance", tolerance_kmh, "km/h")?;
    require_positive("discomfort limit", discomfort_limit_mps2, "m/s²")?;
    let mut memo: HashMap<u64, SpeedSample> = HashMap::new();
    let mut bisections = 0usize;
    let mut find = |criterion: Criterion| -> Result<Crossing> {
        let Some(index) = grid.iter().position(|s| criterion.fails(s)) else {
            return Ok(Crossing::NeverInRange);
        };
        if index == 0 {
            return Ok(Crossing::BelowRange);
        }
        let (mut lo, mut hi) = (grid[index - 1].speed_kmh, grid[index].speed_kmh);
        while hi - lo > tolerance_kmh {
            let mid = 0.5 * (lo + hi);
            let s = match memo.get(&mid.to_bits()) {
                Some(s) => *s,
                None => {
                    let s = evaluate(mid)?;
                    bisections += 1;
                    memo.insert(mid.to_bits(), s);
                    s
                }
            };
            if criterion.fails(&s) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Ok(Crossing::At {
            from_kmh: hi,
            passes_at_kmh: lo,
        })
    };
    let lift_off = [
        find(Criterion::LiftOff(Wheel::Front))?,
        find(Criterion::LiftOff(Wheel::Rear))?,
    ];
    let stop_strike = [
        find(Criterion::StopStrike(Wheel::Front))?,
        find(Criterion::StopStrike(Wheel::Rear))?,
    ];
    let discomfort = find(Criterion::Discomfort(discomfort_limit_mps2))?;
    let comfort = ComfortBoundary::all()
        .into_iter()
        .map(|boundary| {
            Ok(ComfortCrossing {
                boundary,
                crossing: find(Criterion::Comfort(boundary))?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let limiting = [
        (Criterion::Discomfort(discomfort_limit_mps2), discomfort),
        (Criterion::LiftOff(Wheel::Front), lift_off[0]),
        (Criterion::LiftOff(Wheel::Rear), lift_off[1]),
        (Criterion::StopStrike(Wheel::Front), stop_strike[0]),
        (Criterion::StopStrike(Wheel::Rear), stop_strike[1]),
    ];
    // The earliest failure; on a tie the first listed (discomfort before safety).
    let earliest = limiting
        .iter()
        .copied()
        .reduce(|a, b| {
            if b.1.earliness() < a.1.earliness() {
                b
            } else {
                a
            }
        })
        .expect("five criteria");
    let comfortable_up_to = ComfortableUpTo {
        crossing: earliest.1,
        limited_by: (earliest.1 != Crossing::NeverInRange).then_some(earliest.0),
    };
    Ok(CrossingSpeeds {
        range_kmh: [first.speed_kmh, last.speed_kmh],
        tolerance_kmh,
        lift_off,
        stop_strike,
        discomfort_limit_mps2,
        discomfort,
        comfort,
        comfortable_up_to,
        simulated_speeds: grid.len() + bisections,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_at(kmh: f64) -> SpeedSample {
        // A made-up vehicle whose responses grow with speed: lift-off from 23.45 km/h, front
        // stop from 40.02, MTVV = speed / 20.
        SpeedSample {
            speed_kmh: kmh,
            peak_acceleration_mps2: kmh / 5.0,
            mtvv_mps2: kmh / 20.0,
            airborne_s: [if kmh >= 23.45 { 0.01 } else { 0.0 }, 0.0],
            stop_excess_m: [if kmh > 40.02 { 0.001 } else { 0.0 }, 0.0],
        }
    }

    #[test]
    fn bisection_lands_within_the_tolerance_above_each_boundary() {
        let grid: Vec<SpeedSample> = SpeedRange {
            from_kmh: 10.0,
            to_kmh: 50.0,
            step_kmh: 5.0,
        }
        .speeds_kmh()
        .into_iter()
        .map(sample_at)
        .collect();
        let found = from_scan(&grid, 6.0, 0.1, &mut |kmh| Ok(sample_at(kmh))).unwrap();
        let at = |c: Crossing| c.speed_kmh().unwrap();
        let lift = at(found.lift_off[0]);
        assert!((23.45..=23.55).contains(&lift), "{lift}");
        assert_eq!(found.lift_off[1], Crossing::NeverInRange);
        let stop = at(found.stop_strike[0]);
        assert!(stop > 40.02 && stop <= 40.12 + 1e-12, "{stop}");
        // Peak above 6 m/s² from 30 km/h (exclusive).
        let discomfort = at(found.discomfort);
        assert!(
            discomfort > 30.0 && discomfort <= 30.1 + 1e-12,
            "{discomfort}"
        );
        // MTVV ≥ 0.315 from 6.3 km/h: already at 10, below the range.
        assert_eq!(found.comfort[0].crossing, Crossing::BelowRange);
        // MTVV ≥ 2.5 from 50 km/h: the last grid speed, reached exactly.
        let top = found.comfort.last().unwrap();
        assert_eq!(top.boundary.mtvv_mps2, 2.5);
        assert!(at(top.crossing) <= 50.0 && at(top.crossing) > 49.9);
        assert_eq!(found.comfortable_up_to_kmh(), Some(lift));
        assert_eq!(
            found.comfortable_up_to.limited_by,
            Some(Criterion::LiftOff(Wheel::Front))
        );
    }

    #[test]
    fn the_comfort_boundaries_are_the_annex_c_range_ends() {
        let values: Vec<f64> = ComfortBoundary::all().iter().map(|b| b.mtvv_mps2).collect();
        assert_eq!(values, [0.315, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5]);
        let all = ComfortBoundary::all();
        assert_eq!(all[0].starts, Some(ComfortReaction::ALittleUncomfortable));
        assert_eq!(all[0].ends, Some(ComfortReaction::NotUncomfortable));
        assert_eq!(all[2].ends, Some(ComfortReaction::ALittleUncomfortable));
        assert_eq!(all[2].starts, None);
    }

    #[test]
    fn nothing_failing_is_never_in_range_not_a_number() {
        let grid = vec![sample_at(1.0), sample_at(2.0)];
        let found = from_scan(&grid, 100.0, 0.1, &mut |kmh| Ok(sample_at(kmh))).unwrap();
        assert_eq!(found.comfortable_up_to.crossing, Crossing::NeverInRange);
        assert_eq!(found.comfortable_up_to.limited_by, None);
        assert_eq!(found.comfortable_up_to_kmh(), None);
    }

    #[test]
    fn bad_ranges_name_the_field() {
        let bad = SpeedRange {
            from_kmh: 50.0,
            to_kmh: 20.0,
            step_kmh: 1.0,
        };
        assert!(
            bad.validate()
                .unwrap_err()
                .to_string()
                .contains("crossing range end")
        );
        let fine = SpeedRange {
            from_kmh: 20.0,
            to_kmh: 21.0,
            step_kmh: 0.3,
        };
        assert_eq!(fine.speeds_kmh().len(), 5);
        assert_eq!(*fine.speeds_kmh().last().unwrap(), 21.0);
    }
}
