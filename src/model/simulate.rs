//! The simulator: a [`Scenario`] in, a [`Response`] out.
//!
//! The half-car model is linear, so it is integrated exactly ([`Discretization`]); the only
//! error left is the piecewise-linear reading of the road between samples. The [`Simulator`]
//! keeps the discretizations it has computed, so a sweep computes each matrix exponential once.

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::Arc;

use crate::error::Result;
use crate::model::comfort::WkFilter;
use crate::model::contact::{TyreContact, Unilateral};
use crate::model::discretization::Discretization;
use crate::model::discretization::FREE_BLOCK;
use crate::model::forces::SuspensionForces;
use crate::model::halfcar::TRACKED;
use crate::model::halfcar::{HalfCar, State};
use crate::model::metrics::{self, Peaks};
use crate::model::nonlinear::Nonlinear;
use crate::model::response::{CoarseTail, Response, RoadCorners};
use crate::model::road::bump::{Bump, ProfileMode};
use crate::model::road::surface::RoadProfile;
use crate::model::scenario::{DEFAULT_TIME_STEP_S, LEAD_IN_M, Scenario};
use crate::model::suspension::SuspensionModel;
use crate::model::vehicle::Vehicle;

/// Runs scenarios and keeps the discretization of each (vehicle, time step) it has seen, so
/// that a sweep over speed or bump size computes each matrix exponential once.
#[derive(Debug, Default)]
pub struct Simulator {
    cache: HashMap<CacheKey, Arc<Discretization>>,
    /// The unilateral-tyre model per (vehicle, time step), built on first use.
    unilateral: HashMap<CacheKey, Arc<Unilateral>>,
    /// The Wk filter of the last time step assessed.
    pub(crate) weighting: Option<WkFilter>,
    /// The longest time axis built so far and its step, copied rather than recomputed.
    time_axis: (f64, Vec<f64>),
    /// The same at the output rate, for the tails of two-rate runs.
    coarse_axis: (f64, Vec<f64>),
    /// The Wk filter at the output rate, for the tails of two-rate runs.
    pub(crate) coarse_weighting: Option<WkFilter>,
    /// The road profile of the last run and what it was built from, so that runs over the same
    /// bump (a sweep over speed or vehicles, the interface's edits of anything but the bump)
    /// build it once: for an enveloped profile that is its envelope (a thousand evaluations
    /// of the raw profile and the upper envelope of as many tyre circles).
    road: Option<(RoadKey, Arc<dyn RoadProfile>)>,
}

/// What a scenario's road profile is built from: the bump, its mode, and the tyre radius when
/// the road is seen through the tyre.
#[derive(Debug, Clone, PartialEq)]
struct RoadKey {
    bump: Bump,
    mode: ProfileMode,
    enveloping_radius_m: Option<f64>,
}

type CacheKey = ([u64; crate::model::vehicle::PARAMETERS.len()], u64);

impl Simulator {
    /// Entries kept before the cache is emptied and refilled; a sweep over one parameter of
    /// four vehicles stays far below this.
    const CACHE_LIMIT: usize = 4096;

    /// An empty simulator.
    pub fn new() -> Self {
        Self::default()
    }

    /// [`Scenario::road_profile`], kept for the next run over the same bump.
    fn road_profile(&mut self, scenario: &Scenario) -> Result<Arc<dyn RoadProfile>> {
        let enveloping_radius_m = scenario
            .enveloping
            .then_some(scenario.vehicle.tyre_radius_m);
        if let Some((key, profile)) = &self.road
            && key.bump == scenario.bump
            && key.mode == scenario.profile
            && key.enveloping_radius_m == enveloping_radius_m
        {
            return Ok(profile.clone());
        }
        let profile: Arc<dyn RoadProfile> = Arc::from(scenario.road_profile()?);
        let key = RoadKey {
            bump: scenario.bump.clone(),
            mode: scenario.profile,
            enveloping_radius_m,
        };
        self.road = Some((key, profile.clone()));
        Ok(profile)
    }

    /// The discretization for a vehicle and time step, computed once per pair.
    pub fn discretization(
        &mut self,
        vehicle: &Vehicle,
        time_step_s: f64,
    ) -> Result<Arc<Discretization>> {
        let key = (
            vehicle.parameter_values().map(f64::to_bits),
            time_step_s.to_bits(),
        );
        if let Some(found) = self.cache.get(&key) {
            return Ok(found.clone());
        }
        if self.cache.len() >= Self::CACHE_LIMIT {
            self.cache.clear();
        }
        let made = Arc::new(Discretization::new(&HalfCar::new(vehicle), time_step_s)?);
        self.cache.insert(key, made.clone());
        Ok(made)
    }

    /// The unilateral-tyre model for a vehicle and time step, built once per pair.
    pub fn unilateral(&mut self, vehicle: &Vehicle, time_step_s: f64) -> Result<Arc<Unilateral>> {
        let key = (
            vehicle.parameter_values().map(f64::to_bits),
            time_step_s.to_bits(),
        );
        if let Some(found) = self.unilateral.get(&key) {
            return Ok(found.clone());
        }
        if self.unilateral.len() >= Self::CACHE_LIMIT {
            self.unilateral.clear();
        }
        let made = Arc::new(Unilateral::new(vehicle, time_step_s)?);
        self.unilateral.insert(key, made.clone());
        Ok(made)
    }

    /// The ISO 2631-1 Wk filter for a time step, kept while the step stays the same.
    pub fn weighting(&mut self, time_step_s: f64) -> &WkFilter {
        if self
            .weighting
            .as_ref()
            .is_none_or(|filter| filter.time_step_s() != time_step_s)
        {
            self.weighting = Some(WkFilter::new(time_step_s));
        }
        self.weighting.as_ref().expect("set above")
    }

    /// Simulates one scenario.
    pub fn simulate(&mut self, scenario: &Scenario) -> Result<Response> {
        let mut response = Response::default();
        self.simulate_into(scenario, &mut response)?;
        Ok(response)
    }

    /// Simulates one scenario into an existing response, reusing its buffers: a sweep that
    /// keeps one `Response` allocates nothing per scenario. On an input error `response` is
    /// untouched; when the motion comes out non-finite (which the parameter bounds are there to
    /// prevent) it is emptied and the error says which signal failed.
    pub fn simulate_into(&mut self, scenario: &Scenario, response: &mut Response) -> Result<()> {
        self.simulate_sampled_into(scenario, response, false)
    }

    /// [`Simulator::simulate_into`] with the free motion after the bump sampled at the output
    /// rate: where the bump made the automatic step finer than 1 ms (a short bump, a high
    /// speed), the samples after the rear wheel has left it are 1 ms apart, each one the fine
    /// run's sample at that time (see [`CoarseTail`](crate::model::response::CoarseTail)).
    /// The peaks and oscillation are the fine run's (the fine samples between two tail samples
    /// are recomputed exactly wherever they could matter), and so are the safety readings of
    /// [`Simulator::assess_into`]; the comfort measures weight the tail at the output rate.
    /// Only the paper's model (linear tyre and suspension) with the automatic step runs at two
    /// rates; every other scenario is simulated as [`Simulator::simulate_into`] does it. This
    /// is what a sweep runs; [`Response::make_uniform`] gives the uniform run back.
    pub fn simulate_two_rate_into(
        &mut self,
        scenario: &Scenario,
        response: &mut Response,
    ) -> Result<()> {
        self.simulate_sampled_into(scenario, response, true)
    }

    fn simulate_sampled_into(
        &mut self,
        scenario: &Scenario,
        response: &mut Response,
        two_rate: bool,
    ) -> Result<()> {
        scenario.vehicle.validate()?;
        let profile = self.road_profile(scenario)?;
        let timing = scenario.timing(profile.as_ref())?;
        let dt = timing.time_step_s;
        let discretization = self.discretization(&scenario.vehicle, dt)?;

        let v = scenario.speed_mps;
        let wheelbase = scenario.vehicle.wheelbase_m;
        let plan = if two_rate
            && scenario.suspension == SuspensionModel::Linear
            && scenario.tyre_contact == TyreContact::Linear
            && scenario.time_step_s.is_none()
        {
            two_rate_plan(profile.as_ref(), v, wheelbase, dt, timing.samples)
        } else {
            None
        };
        // The output-rate step of a vehicle whose fastest motion it cannot resolve leaves the
        // run uniform.
        let tail_discretization = match plan {
            Some(_) => self
                .discretization(&scenario.vehicle, DEFAULT_TIME_STEP_S)
                .ok(),
            None => None,
        };
        let plan = plan.filter(|_| tail_discretization.is_some());
        let r = response;
        let (axis_step, axis) = &mut self.time_axis;
        if *axis_step != dt || axis.len() < timing.samples {
            // k / rate rather than k · dt: for the default steps (1 ms / 2^j) the rate is an
            // exact integer, so every time stamp is correctly rounded (0.35, not 0.35000000000000003).
            let rate = 1.0 / dt;
            *axis_step = dt;
            axis.clear();
            axis.extend((0..timing.samples).map(|k| k as f64 / rate));
        }
        r.t_s.clear();
        match plan {
            None => r.t_s.extend_from_slice(&axis[..timing.samples]),
            Some(plan) => {
                r.t_s.extend_from_slice(&axis[..plan.from]);
                let (coarse_step, coarse_axis) = &mut self.coarse_axis;
                let last = plan.from / plan.ratio + plan.tail;
                if *coarse_step != DEFAULT_TIME_STEP_S || coarse_axis.len() <= last {
                    let rate = 1.0 / DEFAULT_TIME_STEP_S;
                    *coarse_step = DEFAULT_TIME_STEP_S;
                    coarse_axis.clear();
                    coarse_axis.extend((0..=last).map(|k| k as f64 / rate));
                }
                r.t_s
                    .extend_from_slice(&coarse_axis[plan.from / plan.ratio..=last]);
            }
        }
        // Distance travelled past the bump's start: front wheel s = v·t − L0, the rear wheel
        // one wheelbase (wheelbase/v seconds) behind.
        sample_road(profile.as_ref(), &r.t_s, v, LEAD_IN_M, &mut r.road_front_m);
        sample_road(
            profile.as_ref(),
            &r.t_s,
            v,
            LEAD_IN_M + wheelbase,
            &mut r.road_rear_m,
        );

        let mut outputs = [
            std::mem::take(&mut r.vertical_acceleration_mps2),
            std::mem::take(&mut r.pitch_deg),
            std::mem::take(&mut r.front_compression_m),
            std::mem::take(&mut r.rear_compression_m),
            std::mem::take(&mut r.bounce_m),
        ];
        r.contact_events.clear();
        r.tyre_contact = scenario.tyre_contact;
        r.suspension = scenario.suspension;
        let mut forces = r.forces.take();
        let (mut states, energy) = r
            .tail
            .take()
            .map(CoarseTail::into_buffers)
            .unwrap_or_default();
        let mut coarse = None;
        let run = match (scenario.suspension, scenario.tyre_contact) {
            (SuspensionModel::Linear, TyreContact::Linear) if plan.is_some() => {
                let plan = plan.expect("matched above");
                let tail = tail_discretization
                    .clone()
                    .expect("a plan has its tail's step");
                forces = None;
                discretization.run_two_rate_into(
                    &tail,
                    &r.road_front_m,
                    &r.road_rear_m,
                    plan.from,
                    plan.tail,
                    &mut outputs,
                    &mut states,
                );
                coarse = Some((plan, tail));
                Ok(())
            }
            (SuspensionModel::Nonlinear, contact) => {
                let record = forces.get_or_insert_with(SuspensionForces::default);
                Nonlinear::new(&scenario.vehicle, contact).run_into(
                    &r.t_s,
                    &r.road_front_m,
                    &r.road_rear_m,
                    &mut outputs,
                    &mut r.contact_events,
                    record,
                )
            }
            (SuspensionModel::Linear, TyreContact::Linear) => {
                forces = None;
                discretization.run_into(
                    State::zeros(),
                    &r.road_front_m,
                    &r.road_rear_m,
                    &mut outputs,
                );
                Ok(())
            }
            (SuspensionModel::Linear, TyreContact::Unilateral) => {
                forces = None;
                self.unilateral(&scenario.vehicle, dt)?.run_into(
                    &r.t_s,
                    &r.road_front_m,
                    &r.road_rear_m,
                    &mut outputs,
                    &mut r.contact_events,
                );
                Ok(())
            }
        };
        r.forces = forces;
        [
            r.vertical_acceleration_mps2,
            r.pitch_deg,
            r.front_compression_m,
            r.rear_compression_m,
            r.bounce_m,
        ] = outputs;

        // The peaks and the check that every series is finite, in one pass; the series'
        // own check runs only to name the one that is not.
        let scanned = run.and_then(|()| match scan(r) {
            Some(peaks) => Ok(peaks),
            None => r.check_finite_series().and_then(|()| {
                Err(crate::error::Error::numerical(
                    "the simulated motion is not finite",
                ))
            }),
        });
        let mut peaks = match scanned {
            Ok(peaks) => peaks,
            Err(error) => {
                *r = Response::default();
                return Err(error);
            }
        };
        r.time_step_s = dt;
        corners_into(profile.as_ref(), v, wheelbase, &mut r.road_corners);
        r.events = timing.events;
        r.lowpass = None;
        r.tail = coarse.map(|(plan, tail)| {
            CoarseTail::new(
                plan.from,
                plan.ratio,
                discretization.clone(),
                tail,
                states,
                energy,
            )
        });
        match &r.tail {
            None => {
                r.oscillation = metrics::oscillation_with_peak(
                    &r.t_s,
                    &r.vertical_acceleration_mps2,
                    peaks.vertical_acceleration.value,
                    &timing.events,
                );
            }
            Some(tail) => {
                refine_peaks(tail, r, &mut peaks);
                r.oscillation = tail_oscillation(tail, r, peaks.vertical_acceleration.value);
            }
        }
        r.peaks = peaks;

        Ok(())
    }
}

/// Where a two-rate run changes its spacing (see [`Simulator::simulate_two_rate_into`]).
#[derive(Debug, Clone, Copy)]
struct TwoRatePlan {
    /// Index of the first tail sample (a multiple of `ratio`).
    from: usize,
    /// Fine steps per output step.
    ratio: usize,
    /// Tail samples after the first.
    tail: usize,
}

/// The two-rate plan of a run at step `dt` with `samples` fine samples, `None` when the step
/// is the output rate already or the tail would be too short to gain anything. The tail starts
/// at the first output-rate sample at least three fine samples after the last one at which the
/// rear wheel can be on the bump (so that the cubic read at a road corner, four samples wide,
/// stays on the fine samples), and ends at the first output-rate sample at or after the fine
/// run's last.
fn two_rate_plan(
    profile: &dyn RoadProfile,
    speed_mps: f64,
    wheelbase_m: f64,
    dt: f64,
    samples: usize,
) -> Option<TwoRatePlan> {
    if dt >= DEFAULT_TIME_STEP_S {
        return None;
    }
    let ratio = (DEFAULT_TIME_STEP_S / dt).round() as usize;
    if ratio < 2 || (ratio as f64 * dt - DEFAULT_TIME_STEP_S).abs() > 1e-9 * DEFAULT_TIME_STEP_S {
        return None;
    }
    // The last sample `sample_road` can make non-zero under the rear wheel, plus one.
    let behind = LEAD_IN_M + wheelbase_m;
    let last_road = ((behind + profile.extent_m()) / speed_mps / dt).ceil() as usize + 1;
    let from = (last_road + 3).div_ceil(ratio) * ratio;
    let end = (samples - 1).div_ceil(ratio);
    if from / ratio + 2 * FREE_BLOCK > end {
        return None;
    }
    Some(TwoRatePlan {
        from,
        ratio,
        tail: end - from / ratio,
    })
}

/// The four peaks of a two-rate response, refined over the fine samples of its tail.
fn refine_peaks(tail: &CoarseTail, r: &Response, peaks: &mut Peaks) {
    for (signal, peak, absolute) in [
        (0, &mut peaks.vertical_acceleration, true),
        (1, &mut peaks.pitch, true),
        (2, &mut peaks.front_compression, false),
        (3, &mut peaks.rear_compression, false),
    ] {
        let mut coefficients = [0.0; TRACKED];
        coefficients[signal] = 1.0;
        let probe = tail.probe(coefficients, 0.0);
        let series = [
            &r.vertical_acceleration_mps2,
            &r.pitch_deg,
            &r.front_compression_m,
            &r.rear_compression_m,
        ][signal];
        let best = (peak.value, peak.value, peak.time_s);
        let (value, _, time_s) = if absolute {
            tail.refine_max(&probe, series, f64::abs, best)
        } else {
            tail.refine_max(&probe, series, |v| v, best)
        };
        *peak = metrics::Peak { value, time_s };
    }
}

/// The oscillation of a two-rate response, read off its acceleration with every tail interval
/// where a lobe could end or the band be crossed recomputed at the fine step: the count and
/// the settling time of the fine run.
fn tail_oscillation(tail: &CoarseTail, r: &Response, overall: f64) -> metrics::Oscillation {
    let band = metrics::SETTLING_BAND * overall;
    let mut coefficients = [0.0; TRACKED];
    coefficients[0] = 1.0;
    let probe = tail.probe(coefficients, 0.0);
    let (t, a) = tail.expanded(
        &probe,
        &r.t_s,
        &r.vertical_acceleration_mps2,
        |left, right, slack| {
            left.abs() <= slack
                || (left < 0.0) != (right < 0.0)
                || (left.abs() - band).abs() <= slack
                || (left.abs() > band) != (right.abs() > band)
        },
        |deviation| deviation <= band,
    );
    metrics::oscillation_with_peak(&t, &a, overall, &r.events)
}

/// The peaks of the paper's four signals, `None` when a tracked series is not finite: one
/// pass over each series for its largest key and its finiteness (`v · 0` is NaN for a value
/// that is not finite, and a NaN stays in a sum), in independent lanes that vectorize, compiled
/// for AVX2 where the CPU has it. The peaks are [`metrics::max_abs`] and [`metrics::max`]: the
/// largest key, at its first occurrence.
fn scan(r: &Response) -> Option<Peaks> {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        fn wide(r: &Response) -> Option<Peaks> {
            scan_inline(r)
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, as checked on the line above.
            return unsafe { wide(r) };
        }
    }
    scan_inline(r)
}

#[inline(always)]
fn scan_inline(r: &Response) -> Option<Peaks> {
    let finite = {
        let mut lanes = [0.0; 8];
        let chunks = r.bounce_m.chunks_exact(8);
        let tail: f64 = chunks.remainder().iter().map(|&v| v * 0.0).sum();
        for chunk in chunks {
            for (lane, &v) in lanes.iter_mut().zip(chunk) {
                *lane += v * 0.0;
            }
        }
        lanes.iter().sum::<f64>() + tail == 0.0
    };
    let peaks = Peaks {
        vertical_acceleration: peak(&r.t_s, &r.vertical_acceleration_mps2, true)?,
        pitch: peak(&r.t_s, &r.pitch_deg, true)?,
        front_compression: peak(&r.t_s, &r.front_compression_m, false)?,
        rear_compression: peak(&r.t_s, &r.rear_compression_m, false)?,
    };
    finite.then_some(peaks)
}

/// The largest |value| (`absolute`) or value of a series at its first occurrence, `None` when
/// a value is not finite. A function rather than a closure, so that it is inlined into the
/// wide build.
#[inline(always)]
fn peak(t_s: &[f64], values: &[f64], absolute: bool) -> Option<metrics::Peak> {
    const LANES: usize = 8;
    let key = |v: f64| if absolute { v.abs() } else { v };
    let mut best = [f64::NEG_INFINITY; LANES];
    let mut nan = [0.0; LANES];
    let chunks = values.chunks_exact(LANES);
    let tail = chunks.remainder();
    for chunk in chunks {
        for ((b, n), &v) in best.iter_mut().zip(nan.iter_mut()).zip(chunk) {
            let k = key(v);
            *b = if k > *b { k } else { *b };
            *n += v * 0.0;
        }
    }
    let mut top = f64::NEG_INFINITY;
    let mut sum = 0.0;
    for (&b, &n) in best.iter().zip(&nan) {
        top = if b > top { b } else { top };
        sum += n;
    }
    for &v in tail {
        let k = key(v);
        top = if k > top { k } else { top };
        sum += v * 0.0;
    }
    if sum != 0.0 {
        return None;
    }
    Some(match values.iter().position(|&v| key(v) == top) {
        Some(index) => metrics::Peak {
            value: top,
            time_s: t_s[index],
        },
        None => metrics::Peak::default(),
    })
}

/// The road height under a wheel that is `behind_m` short of the bump at t = 0. Only the
/// samples where the wheel can be on the bump are evaluated; the road is flat elsewhere.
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
    // One sample of margin each side; `height_m` is zero off the bump anyway.
    let first = ((behind_m / speed_mps / dt).floor() as usize).saturating_sub(1);
    let last =
        (((behind_m + profile.extent_m()) / speed_mps / dt).ceil() as usize + 1).min(t_s.len());
    for k in first.min(last)..last {
        heights[k] = profile.height_m(speed_mps * t_s[k] - behind_m);
    }
}

/// The instants each wheel passes a corner of the road profile, and the height there.
fn corners_into(profile: &dyn RoadProfile, speed_mps: f64, wheelbase_m: f64, c: &mut RoadCorners) {
    c.front_s.clear();
    c.rear_s.clear();
    c.height_m.clear();
    for s in profile.corners_m() {
        c.front_s.push((LEAD_IN_M + s) / speed_mps);
        c.rear_s.push((LEAD_IN_M + wheelbase_m + s) / speed_mps);
        c.height_m.push(profile.height_m(s));
    }
}

thread_local! {
    static SIMULATOR: RefCell<Simulator> = RefCell::new(Simulator::new());
}

/// Simulates one scenario, reusing this thread's cache of discretizations.
pub fn simulate(scenario: &Scenario) -> Result<Response> {
    SIMULATOR.with(|simulator| simulator.borrow_mut().simulate(scenario))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A simulator that kept the road profile of an earlier run gives every run exactly what a
    /// fresh one gives, and builds the profile again when the bump, its mode or the tyre
    /// seeing it changes.
    #[test]
    fn the_kept_road_profile_is_the_scenarios_own() {
        let cosine = Bump::Cosine {
            length_m: 0.9,
            height_m: 0.1,
        };
        let mut enveloped = Scenario::new(
            crate::presets::vehicle("D").unwrap(),
            cosine.clone(),
            ProfileMode::Exact,
            30.0,
        );
        enveloped.enveloping = true;
        let mut bigger_tyre = enveloped.clone();
        bigger_tyre.vehicle.tyre_radius_m = 0.45;
        let plain = Scenario {
            enveloping: false,
            ..enveloped.clone()
        };
        let other_bump = Scenario {
            bump: Bump::PAPER_EXAMPLE,
            ..enveloped.clone()
        };
        let faster = Scenario::new(
            crate::presets::vehicle("C").unwrap(),
            cosine,
            ProfileMode::Exact,
            45.0,
        );
        let faster = Scenario {
            enveloping: true,
            ..faster
        };
        let mut kept = Simulator::new();
        for scenario in [
            &enveloped,
            &enveloped,
            &bigger_tyre,
            &plain,
            &other_bump,
            &enveloped,
            &faster,
        ] {
            let fresh = Simulator::new().simulate(scenario).unwrap();
            assert_eq!(kept.simulate(scenario).unwrap(), fresh);
        }
        // Car C over the same bump through a tyre of D's radius reuses D's envelope.
        assert_eq!(
            faster.vehicle.tyre_radius_m,
            enveloped.vehicle.tyre_radius_m
        );
        let key = &kept.road.as_ref().unwrap().0;
        assert_eq!(key.enveloping_radius_m, Some(faster.vehicle.tyre_radius_m));
    }

    #[test]
    fn the_scan_finds_the_peaks_the_metrics_find_and_refuses_what_is_not_finite() {
        for (vehicle, kmh) in [("A", 10.0), ("C", 50.0), ("D", 97.0)] {
            let scenario = Scenario::new(
                crate::presets::vehicle(vehicle).unwrap(),
                Bump::PAPER_EXAMPLE,
                ProfileMode::Exact,
                kmh,
            );
            let mut r = simulate(&scenario).unwrap();
            let expected = Peaks {
                vertical_acceleration: metrics::max_abs(&r.t_s, &r.vertical_acceleration_mps2),
                pitch: metrics::max_abs(&r.t_s, &r.pitch_deg),
                front_compression: metrics::max(&r.t_s, &r.front_compression_m),
                rear_compression: metrics::max(&r.t_s, &r.rear_compression_m),
            };
            assert_eq!(r.peaks, expected);
            assert_eq!(scan(&r), Some(expected));
            assert_eq!(scan_inline(&r), Some(expected));
            let last = r.len() - 1;
            r.bounce_m[last] = f64::INFINITY;
            assert_eq!(scan(&r), None);
            r.bounce_m[last] = 0.0;
            r.pitch_deg[7] = f64::NAN;
            assert_eq!(scan(&r), None);
            assert!(r.check_finite_series().is_err());
        }
    }
}
