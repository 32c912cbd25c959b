//! A full-vehicle run: a [`FullScenario`] (the half-car's [`Scenario`] with the bump's width
//! and the vehicle's lateral offset) in, a [`FullResponse`] out.
//!
//! Each wheel reads the bump along its own track line ([`Lateral::line`]), seen through its
//! tyre when enveloping is on, at the time its axle reaches it. The run's timing (time step,
//! samples, wheel events) is the half-car's for the same bump and speed, so the two models'
//! series share one time axis.

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::Arc;

use serde::Serialize;

use crate::error::{Error, Result, num};
use crate::model::contact::TyreContact;
pub use crate::model::fullcar::contact::CornerEvent;
use crate::model::fullcar::contact::FullUnilateral;
use crate::model::fullcar::model::{
    Corner, FullCar, INPUTS, State, TRACKED, Tracked, wheel_positions,
};
use crate::model::fullcar::nonlinear::{FullNonlinear, FullSuspensionForces};
use crate::model::fullcar::split::SplitDiscretization;
use crate::model::metrics::{self, Peak, Peaks};
use crate::model::response::Response;
use crate::model::road::envelope::EnvelopedProfile;
use crate::model::road::lateral::{Lateral, MAX_OFFSET_M};
use crate::model::road::surface::RoadProfile;
use crate::model::scenario::{LEAD_IN_M, Scenario};
use crate::model::suspension::SuspensionModel;
use crate::model::vehicle::{AxleSide, PARAMETERS, Vehicle};

/// A full-vehicle scenario: the half-car's inputs, how the bump extends across the road, and
/// where the vehicle crosses it.
#[derive(Debug, Clone, PartialEq)]
pub struct FullScenario {
    /// Vehicle, bump (its profile along the road), profile mode, enveloping, speed, time step
    /// and tyre model, as for the half-car.
    pub scenario: Scenario,
    /// The bump across the road.
    pub lateral: Lateral,
    /// The vehicle's centre line minus the bump's, positive to the left (m).
    pub offset_m: f64,
}

impl FullScenario {
    /// A full-width bump crossed centred: the half-car's scenario on four wheels.
    pub fn new(scenario: Scenario) -> Self {
        FullScenario {
            scenario,
            lateral: Lateral::FullWidth,
            offset_m: 0.0,
        }
    }

    /// Checks every input; the first problem found is returned.
    pub fn validate(&self) -> Result<()> {
        self.scenario.validate()?;
        self.lateral.validate()?;
        check_offset(self.offset_m)
    }

    /// Each wheel's lateral position from the bump's centre line (m), in [`Corner`] order.
    pub fn wheel_lateral_positions_m(&self) -> [f64; 4] {
        wheel_positions(&self.scenario.vehicle).map(|w| self.offset_m + w.y_m)
    }

    /// The road input of each wheel: the bump along its track line, seen through the tyre when
    /// enveloping is on.
    pub fn wheel_profiles(&self) -> Result<[Box<dyn RoadProfile>; INPUTS]> {
        let s = &self.scenario;
        let crest = s.bump.height_m();
        let lines = self
            .wheel_lateral_positions_m()
            .map(|y| -> Result<Box<dyn RoadProfile>> {
                let line = self.lateral.line(s.bump.profile(s.profile)?, crest, y);
                Ok(if s.enveloping {
                    Box::new(EnvelopedProfile::new(line, s.vehicle.tyre_radius_m)?)
                } else {
                    line
                })
            });
        let [fl, fr, rl, rr] = lines;
        Ok([fl?, fr?, rl?, rr?])
    }

    /// The bump's own profile (before enveloping) under each wheel at the times `t_s`, on the
    /// time axis of [`FullResponse::road_m`].
    pub fn raw_road_at(&self, t_s: &[f64]) -> Result<[Vec<f64>; INPUTS]> {
        let s = &self.scenario;
        let crest = s.bump.height_m();
        let lead = if s.enveloping {
            s.vehicle.tyre_radius_m
        } else {
            0.0
        };
        let v = s.speed_mps;
        let ys = self.wheel_lateral_positions_m();
        let mut out: [Vec<f64>; INPUTS] = Default::default();
        for corner in Corner::ALL {
            let line = self
                .lateral
                .line(s.bump.profile(s.profile)?, crest, ys[corner.index()]);
            let behind = behind_m(&s.vehicle, corner) + lead;
            out[corner.index()] = t_s.iter().map(|&t| line.height_m(v * t - behind)).collect();
        }
        Ok(out)
    }
}

/// Checks a lateral offset: finite and at most [`MAX_OFFSET_M`] either way.
pub fn check_offset(offset_m: f64) -> Result<()> {
    if offset_m.is_finite() && offset_m.abs() <= MAX_OFFSET_M {
        Ok(())
    } else {
        Err(Error::input(
            "offset",
            format!(
                "{} m is not allowed; the lateral offset must be from -{max} m to {max} m",
                num(offset_m),
                max = num(MAX_OFFSET_M)
            ),
        ))
    }
}

/// How far short of the bump's start a wheel is at t = 0 (m).
fn behind_m(vehicle: &Vehicle, corner: Corner) -> f64 {
    match corner.axle() {
        AxleSide::Front => LEAD_IN_M,
        AxleSide::Rear => LEAD_IN_M + vehicle.wheelbase_m,
    }
}

/// The peaks the full vehicle adds to the half-car's.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct FullPeaks {
    /// max |roll| (deg).
    pub roll_deg: Peak,
    /// max |roll rate| (deg/s).
    pub roll_rate_deg_per_s: Peak,
    /// Largest compression of each wheel's suspension (m), in [`Corner`] order.
    pub compression_m: [Peak; 4],
}

/// The simulated motion of the full vehicle.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FullResponse {
    /// The half-car's signals as the full vehicle gives them: vertical acceleration, pitch and
    /// bounce at the centre of gravity; front and rear compression and road as the means of
    /// each axle's two wheels (equal to the half-car's with equal left and right inputs); the
    /// paper's peaks and the oscillation read off them.
    pub response: Response,
    /// Roll angle, positive when the left side rises (deg).
    pub roll_deg: Vec<f64>,
    /// Roll rate (deg/s).
    pub roll_rate_deg_per_s: Vec<f64>,
    /// Pitch acceleration θ̈ (rad/s²): with the roll acceleration and the vertical
    /// acceleration it gives an occupant point's `z̈ − x·θ̈ + y·φ̈`. Empty, with the linear tyre,
    /// for a vehicle without occupant points (nothing reads it).
    pub pitch_acceleration_rad_per_s2: Vec<f64>,
    /// Roll acceleration φ̈ (rad/s²); empty as the pitch acceleration is.
    pub roll_acceleration_rad_per_s2: Vec<f64>,
    /// Each wheel's suspension compression, positive when compressed (m), [`Corner`] order.
    pub compression_m: [Vec<f64>; 4],
    /// The road under each wheel as the model is fed it (m).
    pub road_m: [Vec<f64>; 4],
    /// Each wheel's lateral position from the bump's centre line (m).
    pub wheel_lateral_m: [f64; 4],
    /// With the unilateral tyre, every instant a wheel left or regained the road.
    pub contact_events: Vec<CornerEvent>,
    /// Roll and per-wheel peaks.
    pub peaks: FullPeaks,
    /// The suspension model the run used.
    pub suspension: SuspensionModel,
    /// With the non-linear suspension, each wheel's stop, damper and tyre forces; `None` with
    /// the linear one.
    pub forces: Option<FullSuspensionForces>,
}

impl FullResponse {
    /// Checks that every series and peak is finite; the error names the first that is not.
    pub fn check_finite(&self) -> Result<()> {
        use crate::finite::ensure_finite;
        self.response.check_finite()?;
        ensure_finite_series("the simulated roll", &self.roll_deg)?;
        ensure_finite_series("the simulated roll rate", &self.roll_rate_deg_per_s)?;
        ensure_finite_series(
            "the simulated pitch acceleration",
            &self.pitch_acceleration_rad_per_s2,
        )?;
        ensure_finite_series(
            "the simulated roll acceleration",
            &self.roll_acceleration_rad_per_s2,
        )?;
        for corner in Corner::ALL {
            ensure_finite_series(
                &format!("the simulated {} compression", corner.name()),
                &self.compression_m[corner.index()],
            )?;
        }
        if let Some(forces) = &self.forces {
            forces.check_finite()?;
        }
        ensure_finite("the full-vehicle peaks", &self.peaks)
    }
}

/// [`crate::finite::ensure_finite_series`], its error and all, with the common case (every
/// sample finite) found by an OR over the whole series, which vectorises, rather than a search
/// that stops early.
pub(crate) fn ensure_finite_series(what: &str, series: &[f64]) -> Result<()> {
    if series.iter().fold(false, |bad, v| bad | !v.is_finite()) {
        crate::finite::ensure_finite_series(what, series)
    } else {
        Ok(())
    }
}

/// Runs full-vehicle scenarios and keeps the discretization of each (vehicle, time step).
#[derive(Debug, Default)]
pub struct FullSimulator {
    cache: HashMap<CacheKey, Arc<SplitDiscretization>>,
    unilateral: HashMap<CacheKey, Arc<FullUnilateral>>,
}

type CacheKey = ([u64; PARAMETERS.len()], u64);

fn key(vehicle: &Vehicle, time_step_s: f64) -> CacheKey {
    (
        vehicle.parameter_values().map(f64::to_bits),
        time_step_s.to_bits(),
    )
}

impl FullSimulator {
    const CACHE_LIMIT: usize = 1024;

    /// An empty simulator.
    pub fn new() -> Self {
        Self::default()
    }

    /// The discretization for a vehicle and time step, computed once per pair.
    pub fn discretization(
        &mut self,
        vehicle: &Vehicle,
        time_step_s: f64,
    ) -> Result<Arc<SplitDiscretization>> {
        let k = key(vehicle, time_step_s);
        if let Some(found) = self.cache.get(&k) {
            return Ok(found.clone());
        }
        if self.cache.len() >= Self::CACHE_LIMIT {
            self.cache.clear();
        }
        let made = Arc::new(SplitDiscretization::new(
            &FullCar::new(vehicle),
            time_step_s,
        )?);
        self.cache.insert(k, made.clone());
        Ok(made)
    }

    /// The unilateral-tyre model for a vehicle and time step, built once per pair.
    pub fn unilateral(
        &mut self,
        vehicle: &Vehicle,
        time_step_s: f64,
    ) -> Result<Arc<FullUnilateral>> {
        let k = key(vehicle, time_step_s);
        if let Some(found) = self.unilateral.get(&k) {
            return Ok(found.clone());
        }
        if self.unilateral.len() >= Self::CACHE_LIMIT {
            self.unilateral.clear();
        }
        let made = Arc::new(FullUnilateral::new(vehicle, time_step_s)?);
        self.unilateral.insert(k, made.clone());
        Ok(made)
    }

    /// Simulates one full-vehicle scenario.
    pub fn simulate(&mut self, full: &FullScenario) -> Result<FullResponse> {
        let s = &full.scenario;
        s.vehicle.validate()?;
        full.lateral.validate()?;
        check_offset(full.offset_m)?;
        let timing = s.timing(s.road_profile()?.as_ref())?;
        let dt = timing.time_step_s;
        let profiles = full.wheel_profiles()?;
        let rate = 1.0 / dt;
        let t_s: Vec<f64> = (0..timing.samples).map(|k| k as f64 / rate).collect();
        let mut road_m: [Vec<f64>; INPUTS] = Default::default();
        for corner in Corner::ALL {
            sample_road(
                profiles[corner.index()].as_ref(),
                &t_s,
                s.speed_mps,
                behind_m(&s.vehicle, corner),
                &mut road_m[corner.index()],
            );
        }
        let mut outputs: [Vec<f64>; TRACKED] = Default::default();
        let mut contact_events = Vec::new();
        let roads = [
            road_m[0].as_slice(),
            road_m[1].as_slice(),
            road_m[2].as_slice(),
            road_m[3].as_slice(),
        ];
        let mut forces = None;
        match (s.suspension, s.tyre_contact) {
            (SuspensionModel::Nonlinear, contact) => {
                let record = forces.insert(FullSuspensionForces::default());
                FullNonlinear::new(&s.vehicle, contact).run_into(
                    &t_s,
                    roads,
                    &mut outputs,
                    &mut contact_events,
                    record,
                )?;
            }
            (SuspensionModel::Linear, TyreContact::Linear) => {
                // The pitch and roll accelerations (the last two series) serve the occupant
                // points only.
                let series = if s.vehicle.occupants.is_empty() {
                    TRACKED - 2
                } else {
                    TRACKED
                };
                self.discretization(&s.vehicle, dt)?.run_first_into(
                    State::zeros(),
                    roads,
                    series,
                    &mut outputs,
                )
            }
            (SuspensionModel::Linear, TyreContact::Unilateral) => self
                .unilateral(&s.vehicle, dt)?
                .run_into(&t_s, roads, &mut outputs, &mut contact_events),
        }
        let [
            accel,
            pitch,
            roll,
            roll_rate,
            c_fl,
            c_fr,
            c_rl,
            c_rr,
            bounce,
            pitch_acceleration,
            roll_acceleration,
        ] = outputs;
        debug_assert_eq!(Tracked::PitchAcceleration as usize, TRACKED - 2);
        debug_assert_eq!(Tracked::RollAcceleration as usize, TRACKED - 1);
        let mean = |a: &[f64], b: &[f64]| -> Vec<f64> {
            a.iter().zip(b).map(|(x, y)| 0.5 * (x + y)).collect()
        };
        let mut response = Response {
            time_step_s: dt,
            front_compression_m: mean(&c_fl, &c_fr),
            rear_compression_m: mean(&c_rl, &c_rr),
            road_front_m: mean(&road_m[0], &road_m[1]),
            road_rear_m: mean(&road_m[2], &road_m[3]),
            t_s,
            vertical_acceleration_mps2: accel,
            pitch_deg: pitch,
            bounce_m: bounce,
            tyre_contact: s.tyre_contact,
            suspension: s.suspension,
            events: timing.events,
            ..Response::default()
        };
        let compression_m = [c_fl, c_fr, c_rl, c_rr];
        let mut full_response = FullResponse {
            pitch_acceleration_rad_per_s2: pitch_acceleration,
            roll_acceleration_rad_per_s2: roll_acceleration,
            roll_deg: roll,
            roll_rate_deg_per_s: roll_rate,
            compression_m,
            road_m,
            wheel_lateral_m: full.wheel_lateral_positions_m(),
            contact_events,
            suspension: s.suspension,
            forces,
            ..FullResponse::default()
        };
        let r = &mut response;
        // The series are checked once, with the peaks, by `check_finite` below: a peak of a
        // series that is not finite is never returned.
        let t = &r.t_s;
        let peaks = Peaks {
            vertical_acceleration: metrics::max_abs(t, &r.vertical_acceleration_mps2),
            pitch: metrics::max_abs(t, &r.pitch_deg),
            front_compression: metrics::max(t, &r.front_compression_m),
            rear_compression: metrics::max(t, &r.rear_compression_m),
        };
        r.oscillation = metrics::oscillation_with_peak(
            t,
            &r.vertical_acceleration_mps2,
            peaks.vertical_acceleration.value,
            &timing.events,
        );
        r.peaks = peaks;
        full_response.peaks = FullPeaks {
            roll_deg: metrics::max_abs(t, &full_response.roll_deg),
            roll_rate_deg_per_s: metrics::max_abs(t, &full_response.roll_rate_deg_per_s),
            compression_m: Corner::ALL
                .map(|c| metrics::max(t, &full_response.compression_m[c.index()])),
        };
        full_response.response = response;
        full_response.check_finite()?;
        Ok(full_response)
    }
}

/// The road height under a wheel that is `behind_m` short of the bump at t = 0 (as the
/// half-car's simulator samples it).
fn sample_road(
    profile: &dyn RoadProfile,
    t_s: &[f64],
    speed_mps: f64,
    behind_m: f64,
    heights: &mut Vec<f64>,
) {
    heights.clear();
    heights.resize(t_s.len(), 0.0);
    let dt = t_s.get(1).copied().unwrap_or(1.0);
    let first = ((behind_m / speed_mps / dt).floor() as usize).saturating_sub(1);
    let last =
        (((behind_m + profile.extent_m()) / speed_mps / dt).ceil() as usize + 1).min(t_s.len());
    for k in first.min(last)..last {
        heights[k] = profile.height_m(speed_mps * t_s[k] - behind_m);
    }
}

thread_local! {
    static SIMULATOR: RefCell<FullSimulator> = RefCell::new(FullSimulator::new());
}

/// Simulates one full-vehicle scenario, reusing this thread's cache of discretizations.
pub fn simulate_full(full: &FullScenario) -> Result<FullResponse> {
    SIMULATOR.with(|simulator| simulator.borrow_mut().simulate(full))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fullcar::discretization::FullDiscretization;
    use crate::model::road::bump::{Bump, ProfileMode};
    use crate::model::road::lateral::Side;

    /// Every tracked series of a run, in [`Tracked`] order.
    fn tracked(r: &FullResponse) -> [&[f64]; TRACKED] {
        let [fl, fr, rl, rr] = &r.compression_m;
        [
            &r.response.vertical_acceleration_mps2,
            &r.response.pitch_deg,
            &r.roll_deg,
            &r.roll_rate_deg_per_s,
            fl,
            fr,
            rl,
            rr,
            &r.response.bounce_m,
            &r.pitch_acceleration_rad_per_s2,
            &r.roll_acceleration_rad_per_s2,
        ]
    }

    /// The simulator (the vehicle's symmetric and antisymmetric systems run apart) against the
    /// whole 14-state system run over the same wheel inputs: every series within 1e-12 of its
    /// peak; on the same road left and right the split's roll is zero and the reference's
    /// within 1e-12 of the pitch's peak.
    #[test]
    fn the_split_simulation_is_the_whole_vehicles_to_1e_12_of_each_peak() {
        let pr32 = crate::bumps::bump_preset("pr32-bus-cushion").unwrap();
        let scenario = |name: &str, bump: Bump, kmh: f64| {
            Scenario::new(
                crate::presets::vehicle(name).unwrap(),
                bump,
                ProfileMode::Exact,
                kmh,
            )
        };
        let mut cases = Vec::new();
        cases.push(FullScenario::new(scenario("C", Bump::PAPER_EXAMPLE, 50.0)));
        for (name, offset) in [("city-bus", 0.0), ("city-bus", 0.4), ("C", -0.3)] {
            let mut s = FullScenario::new(scenario(name, pr32.bump.clone(), 25.0));
            s.lateral = pr32.lateral;
            s.offset_m = offset;
            cases.push(s);
        }
        let mut one_sided = FullScenario::new(scenario("city-bus", Bump::PAPER_EXAMPLE, 30.0));
        one_sided.lateral = Lateral::OneSided { side: Side::Left };
        cases.push(one_sided);
        let mut barred = FullScenario::new(scenario("D", Bump::PAPER_EXAMPLE, 40.0));
        barred.scenario.vehicle.front.anti_roll_stiffness_nm_per_rad = 30_000.0;
        barred.scenario.enveloping = true;
        barred.lateral = Lateral::OneSided { side: Side::Right };
        cases.push(barred);
        let mut slow = FullScenario::new(scenario("C", Bump::PAPER_EXAMPLE, 15.0));
        slow.lateral = Lateral::OneSided { side: Side::Left };
        cases.push(slow);
        cases.push(FullScenario::new(scenario(
            "city-bus",
            Bump::PAPER_EXAMPLE,
            60.0,
        )));
        let mut simulator = FullSimulator::new();
        for case in &cases {
            let r = simulator.simulate(case).unwrap();
            let v = &case.scenario.vehicle;
            let series = if v.occupants.is_empty() {
                TRACKED - 2
            } else {
                TRACKED
            };
            let whole = FullDiscretization::new(&FullCar::new(v), r.response.time_step_s).unwrap();
            let mut reference: [Vec<f64>; TRACKED] = Default::default();
            let [fl, fr, rl, rr] = &r.road_m;
            whole.run_first_into(State::zeros(), [fl, fr, rl, rr], series, &mut reference);
            let peak = |s: &[f64]| s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let mirrored = fl == fr && rl == rr;
            // A full-width bump and a cushion crossed centred give the same road left and
            // right: the roll's system is not run.
            let centred = case.offset_m == 0.0 && !matches!(case.lateral, Lateral::OneSided { .. });
            assert_eq!(mirrored, centred, "{} {:?}", v.name, case.lateral);
            for (i, (want, got)) in reference.iter().zip(tracked(&r)).enumerate() {
                assert_eq!(want.len(), got.len(), "{} series {i}", v.name);
                let mut scale = peak(want);
                if mirrored && [2, 3, 10].contains(&i) {
                    // No roll at all: the split's is exactly zero, the reference's is rounding,
                    // held against the pitch's (angle, rate, acceleration) peak.
                    assert!(got.iter().all(|&x| x == 0.0));
                    let pitch = &reference[Tracked::Pitch as usize];
                    scale = match i {
                        2 => peak(pitch),
                        3 => {
                            let dt = r.response.time_step_s;
                            pitch
                                .windows(2)
                                .fold(0.0f64, |m, w| m.max((w[1] - w[0]).abs() / dt))
                        }
                        _ => peak(&reference[Tracked::PitchAcceleration as usize]),
                    };
                }
                if i >= series {
                    assert!(got.is_empty());
                    continue;
                }
                assert!(scale > 0.0, "{} series {i}", v.name);
                let worst = want
                    .iter()
                    .zip(got)
                    .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                assert!(
                    worst <= 1e-12 * scale,
                    "{} {:?} series {i}: {worst:e} of {scale:e}",
                    v.name,
                    case.lateral
                );
            }
        }
        assert!(
            cases
                .iter()
                .any(|c| !c.scenario.vehicle.occupants.is_empty())
        );
    }
}
