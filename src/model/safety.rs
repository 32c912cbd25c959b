//! What the bump does to the car's safety: tyre loads (grip), wheels leaving the road (no
//! braking or steering), and suspension travel beyond its stops (damage).

use std::fmt;

use serde::Serialize;

use crate::model::contact::{ContactChange, ContactEvent, TyreContact, Wheel};
use crate::model::forces::{AxleForces, StopRecord};
use crate::model::halfcar::{BOUNCE_ROW, TRACKED};
use crate::model::metrics::Peak;
use crate::model::response::{CoarseTail, Probe, Response};
use crate::model::tyre::{self, Extremes, LoadScan};
use crate::model::vehicle::{Axle, StaticLoads, Vehicle};

/// A stretch of time, `start_s ≤ t ≤ end_s` (s from the start of the run).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Interval {
    /// Start (s).
    pub start_s: f64,
    /// End (s); the end of the run when the condition still holds there.
    pub end_s: f64,
}

impl Interval {
    /// Length (s).
    pub fn duration_s(&self) -> f64 {
        self.end_s - self.start_s
    }
}

/// The stretches where `margin(k)` is negative, with their ends placed where the margin,
/// read linearly between samples, crosses zero. `margin` is evaluated once per sample.
pub fn negative_intervals(t_s: &[f64], margin: impl Fn(usize) -> f64) -> Vec<Interval> {
    let mut intervals = Vec::new();
    let mut start: Option<f64> = None;
    let mut previous = 0.0;
    for (k, &t) in t_s.iter().enumerate() {
        let m = margin(k);
        let negative = m < 0.0;
        match (start, negative) {
            (None, true) => {
                start = Some(if k == 0 {
                    t
                } else {
                    zero_crossing(t_s[k - 1], previous, t, m)
                });
            }
            (Some(s), false) => {
                intervals.push(Interval {
                    start_s: s,
                    end_s: zero_crossing(t_s[k - 1], previous, t, m),
                });
                start = None;
            }
            _ => {}
        }
        previous = m;
    }
    if let (Some(s), Some(&end)) = (start, t_s.last()) {
        intervals.push(Interval {
            start_s: s,
            end_s: end,
        });
    }
    intervals
}

/// Where the straight line through `(t0, m0)` and `(t1, m1)` crosses zero (their signs differ).
fn zero_crossing(t0: f64, m0: f64, t1: f64, m1: f64) -> f64 {
    if m0 == m1 {
        return t1;
    }
    t0 + (t1 - t0) * (m0 / (m0 - m1))
}

/// One suspension travel limit: how close the motion came to the stop.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct TravelLimit {
    /// Travel available from the static ride height to the stop (m).
    pub travel_m: f64,
    /// Largest travel used in that direction (m), with its time.
    pub peak: Peak,
    /// `travel_m − peak` (m): what was left, or, when negative, how far past the stop the
    /// model (which has no stop) went.
    pub margin_m: f64,
    /// The stretches beyond the stop: past the travel with the linear model, with the stop's
    /// force above its strike threshold with the non-linear one.
    pub exceeded: Vec<Interval>,
    /// With the non-linear suspension, the elastic stop's record (force, contact, energy);
    /// the verdict then counts a strike by force, not by travel.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop: Option<StopRecord>,
}

impl TravelLimit {
    /// True when the stop was struck: the travel used up with the linear model (which has no
    /// stop), the stop's force above its strike threshold with the non-linear one (touching
    /// it lightly is part of its normal work).
    pub fn hit(&self) -> bool {
        match &self.stop {
            Some(stop) => stop.struck(),
            None => self.margin_m < 0.0,
        }
    }

    /// When the stop was first reached.
    pub fn first_hit_s(&self) -> Option<f64> {
        self.exceeded.first().map(|i| i.start_s)
    }
}

/// One wheel's loads, contact and suspension travel over a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct WheelSafety {
    /// Static tyre load (N).
    pub static_load_n: f64,
    /// Smallest tyre load (N), with its time; negative with the linear tyre where the wheel
    /// would have left the road.
    pub min_load: Peak,
    /// Largest tyre load (N), with its time.
    pub max_load: Peak,
    /// Smallest load over the static load.
    pub min_load_ratio: f64,
    /// Largest load over the static load.
    pub max_load_ratio: f64,
    /// The stretches with the wheel off the road: where the linear tyre's load is negative, or
    /// where the unilateral tyre carries nothing.
    pub airborne: Vec<Interval>,
    /// Total time off the road (s).
    pub airborne_s: f64,
    /// Compression against the bump travel.
    pub bump_stop: TravelLimit,
    /// Extension against the rebound travel.
    pub rebound_stop: TravelLimit,
}

impl WheelSafety {
    /// The record of a wheel from its static load, its extreme loads, its stretches off the
    /// road and its two travel limits (bump, rebound); the load ratios and the time off the
    /// road follow from them. The half-car's wheels and the full vehicle's are made by it.
    pub(crate) fn from_parts(
        static_load_n: f64,
        min_load: Peak,
        max_load: Peak,
        airborne: Vec<Interval>,
        [bump_stop, rebound_stop]: [TravelLimit; 2],
    ) -> Self {
        WheelSafety {
            static_load_n,
            min_load,
            max_load,
            min_load_ratio: min_load.value / static_load_n,
            max_load_ratio: max_load.value / static_load_n,
            airborne_s: airborne
                .iter()
                .map(Interval::duration_s)
                .fold(0.0, |a, d| a + d),
            airborne,
            bump_stop,
            rebound_stop,
        }
    }

    /// True when the wheel left the road.
    pub(crate) fn left_the_road(&self) -> bool {
        !self.airborne.is_empty()
    }

    /// True when the wheel's suspension reached a stop.
    pub(crate) fn stop_hit(&self) -> bool {
        self.bump_stop.hit() || self.rebound_stop.hit()
    }

    /// The wheel's lift-offs, then its bump-stop and rebound-stop strikes: each one's kind,
    /// stretch, excess beyond the stop (m, 0 for lift-off) and, with the non-linear suspension,
    /// the stop's peak force (N).
    pub(crate) fn incidents(
        &self,
    ) -> impl Iterator<Item = (WarningKind, Interval, f64, Option<f64>)> + '_ {
        let flights = self
            .airborne
            .iter()
            .map(|&interval| (WarningKind::Airborne, interval, 0.0, None));
        let strikes = [
            (&self.bump_stop, WarningKind::BumpStop),
            (&self.rebound_stop, WarningKind::ReboundStop),
        ]
        .into_iter()
        .flat_map(|(limit, kind)| {
            limit.exceeded.iter().map(move |&interval| {
                (
                    kind,
                    interval,
                    -limit.margin_m,
                    limit.stop.as_ref().map(|s| s.peak_force.value),
                )
            })
        });
        flights.chain(strikes)
    }
}

/// Loads, lift-off and travel for both wheels.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Safety {
    /// The tyre model the run used.
    pub tyre_contact: TyreContact,
    /// The front wheel.
    pub front: WheelSafety,
    /// The rear wheel.
    pub rear: WheelSafety,
}

/// Something a user must be told about, with when it happened.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SafetyWarning {
    /// Which wheel.
    pub wheel: Wheel,
    /// What happened.
    pub kind: WarningKind,
    /// When.
    pub interval: Interval,
    /// How far beyond the stop (m) for a travel warning; 0 for lift-off.
    pub excess_m: f64,
    /// With the non-linear suspension, the stop's peak force (N) for a stop warning.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stop_force_n: Option<f64>,
}

/// The kinds of [`SafetyWarning`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WarningKind {
    /// The wheel left the road: no braking or steering.
    Airborne,
    /// Compression beyond the bump travel: a bump-stop strike.
    BumpStop,
    /// Extension beyond the rebound travel.
    ReboundStop,
}

impl Safety {
    /// One wheel's record.
    pub fn wheel(&self, wheel: Wheel) -> &WheelSafety {
        match wheel {
            Wheel::Front => &self.front,
            Wheel::Rear => &self.rear,
        }
    }

    /// True when a wheel left the road.
    pub fn any_airborne(&self) -> bool {
        [&self.front, &self.rear].iter().any(|w| w.left_the_road())
    }

    /// True when a suspension reached a stop.
    pub fn any_stop_hit(&self) -> bool {
        [&self.front, &self.rear].iter().any(|w| w.stop_hit())
    }

    /// Every lift-off and stop strike, in time order.
    pub fn warnings(&self) -> Vec<SafetyWarning> {
        let mut warnings: Vec<SafetyWarning> = Wheel::BOTH
            .into_iter()
            .flat_map(|wheel| {
                self.wheel(wheel).incidents().map(
                    move |(kind, interval, excess_m, stop_force_n)| SafetyWarning {
                        wheel,
                        kind,
                        interval,
                        excess_m,
                        stop_force_n,
                    },
                )
            })
            .collect();
        warnings.sort_by(|a, b| a.interval.start_s.total_cmp(&b.interval.start_s));
        warnings
    }
}

/// A warning in words: the wheel's name, what happened, when and how far beyond the stop; the
/// half-car's [`SafetyWarning`] and the full vehicle's alike.
pub(crate) fn describe_warning(
    f: &mut fmt::Formatter<'_>,
    wheel: &str,
    kind: WarningKind,
    interval: Interval,
    excess_m: f64,
    stop_force_n: Option<f64>,
) -> fmt::Result {
    let (start, end) = (interval.start_s, interval.end_s);
    match (kind, stop_force_n) {
        (WarningKind::Airborne, _) => write!(
            f,
            "{wheel} wheel off the road {start:.3}–{end:.3} s ({:.1} ms): no braking or steering",
            interval.duration_s() * 1e3
        ),
        (WarningKind::BumpStop | WarningKind::ReboundStop, Some(force_n)) => write!(
            f,
            "{wheel} {} stop struck {start:.3}–{end:.3} s: up to {:.1} kN, {:.1} mm into the stop",
            if kind == WarningKind::BumpStop {
                "bump"
            } else {
                "rebound"
            },
            force_n * 1e-3,
            excess_m * 1e3
        ),
        (WarningKind::BumpStop, None) => write!(
            f,
            "{wheel} bump stop struck {start:.3}–{end:.3} s, up to {:.1} mm beyond the travel",
            excess_m * 1e3
        ),
        (WarningKind::ReboundStop, None) => write!(
            f,
            "{wheel} rebound stop reached {start:.3}–{end:.3} s, up to {:.1} mm beyond the travel",
            excess_m * 1e3
        ),
    }
}

impl fmt::Display for SafetyWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        describe_warning(
            f,
            self.wheel.name(),
            self.kind,
            self.interval,
            self.excess_m,
            self.stop_force_n,
        )
    }
}

/// Airborne stretches shorter than this are a wheel grazing the road, not a flight (s).
const MIN_FLIGHT_S: f64 = 1e-9;

/// The airborne stretches of one wheel from the unilateral model's contact switches.
pub fn flights(events: &[ContactEvent], wheel: Wheel, end_s: f64) -> Vec<Interval> {
    flights_of(
        events
            .iter()
            .filter(|e| e.wheel == wheel)
            .map(|e| (e.change, e.time_s)),
        end_s,
    )
}

/// The airborne stretches from one wheel's contact switches, `(change, time)` in time order:
/// each lift-off to the next landing, the last flight to `end_s`; grazes shorter than
/// [`MIN_FLIGHT_S`] are dropped. The half-car's wheels and the full vehicle's are read by it.
pub(crate) fn flights_of(
    switches: impl IntoIterator<Item = (ContactChange, f64)>,
    end_s: f64,
) -> Vec<Interval> {
    let mut flights = Vec::new();
    let mut start = None;
    for (change, time_s) in switches {
        match (change, start) {
            (ContactChange::LiftOff, None) => start = Some(time_s),
            (ContactChange::Landing, Some(s)) => {
                flights.push(Interval {
                    start_s: s,
                    end_s: time_s,
                });
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        flights.push(Interval {
            start_s: s,
            end_s: end_s.max(s),
        });
    }
    flights.retain(|i| i.duration_s() > MIN_FLIGHT_S);
    flights
}

pub(crate) fn peak_at(t_s: &[f64], (value, at): (f64, usize)) -> Peak {
    Peak {
        value,
        time_s: t_s.get(at).copied().unwrap_or(0.0),
    }
}

/// The stretches where a stop's force is above its strike threshold.
fn struck_intervals(t_s: &[f64], stop: &StopRecord, force_n: &[f64], sign: f64) -> Vec<Interval> {
    if !stop.struck() {
        return Vec::new();
    }
    negative_intervals(t_s, |k| stop.strike_force_n - sign * force_n[k])
}

#[inline(always)]
pub(crate) fn travel_limits(
    axle: &Axle,
    t_s: &[f64],
    compression_m: &[f64],
    compression: &Extremes,
    forces: Option<&AxleForces>,
) -> [TravelLimit; 2] {
    let bump = axle.bump_travel_m;
    let most = peak_at(t_s, compression.max);
    let bump_stop = TravelLimit {
        travel_m: bump,
        peak: most,
        margin_m: bump - most.value,
        exceeded: if most.value > bump {
            negative_intervals(t_s, |k| bump - compression_m[k])
        } else {
            Vec::new()
        },
        stop: None,
    };
    let rebound = axle.rebound_travel_m;
    let extension = Peak {
        value: -compression.min.0,
        time_s: peak_at(t_s, compression.min).time_s,
    };
    let rebound_stop = TravelLimit {
        travel_m: rebound,
        peak: extension,
        margin_m: rebound - extension.value,
        exceeded: if extension.value > rebound {
            negative_intervals(t_s, |k| rebound + compression_m[k])
        } else {
            Vec::new()
        },
        stop: None,
    };
    let mut limits = [bump_stop, rebound_stop];
    if let Some(forces) = forces {
        // The stop's net force series is the bump stop's force positive, the rebound's negative.
        for (limit, (record, sign)) in limits
            .iter_mut()
            .zip([(&forces.bump_stop, 1.0), (&forces.rebound_stop, -1.0)])
        {
            limit.exceeded = struck_intervals(t_s, record, &forces.stop_force_n, sign);
            limit.stop = Some(record.clone());
        }
    }
    limits
}

/// The safety record of a response of `vehicle` with its tyre-load series (from
/// [`tyre::load_series`]).
pub fn assess(
    vehicle: &Vehicle,
    response: &Response,
    front_loads_n: &[f64],
    rear_loads_n: &[f64],
) -> Safety {
    let scan = LoadScan {
        front_load: tyre::extremes(front_loads_n),
        rear_load: tyre::extremes(rear_loads_n),
        front_compression: tyre::extremes(&response.front_compression_m),
        rear_compression: tyre::extremes(&response.rear_compression_m),
    };
    assess_scanned(vehicle, response, front_loads_n, rear_loads_n, &scan)
}

/// [`assess`] with the extremes of the series already found.
#[inline(always)]
pub(crate) fn assess_scanned(
    vehicle: &Vehicle,
    response: &Response,
    front_loads_n: &[f64],
    rear_loads_n: &[f64],
    scan: &LoadScan,
) -> Safety {
    let loads = StaticLoads::of(vehicle);
    let t = &response.t_s;
    let end_s = t.last().copied().unwrap_or(0.0);
    let tyre_contact = response.tyre_contact;
    let wheel = |wheel: Wheel| {
        let (static_load_n, load, axle, compression, load_scan, compression_scan) = match wheel {
            Wheel::Front => (
                loads.front_n,
                front_loads_n,
                &vehicle.front,
                &response.front_compression_m,
                &scan.front_load,
                &scan.front_compression,
            ),
            Wheel::Rear => (
                loads.rear_n,
                rear_loads_n,
                &vehicle.rear,
                &response.rear_compression_m,
                &scan.rear_load,
                &scan.rear_compression,
            ),
        };
        let (min_load, max_load) = match tyre_contact {
            // The linear tyre's load is the road less the wheel, and the road has corners:
            // an extreme there falls between samples.
            TyreContact::Linear => {
                let axle = &tyre::tyre_axles(vehicle)[wheel as usize];
                (
                    refine_at_corners(response, wheel, axle, load_scan.min, Extreme::Lowest),
                    refine_at_corners(response, wheel, axle, load_scan.max, Extreme::Highest),
                )
            }
            TyreContact::Unilateral => (peak_at(t, load_scan.min), peak_at(t, load_scan.max)),
        };
        // A two-rate response's tail is read at the fine step wherever it could matter.
        let tail = response.tail.as_ref().map(|tail| {
            let axle = &tyre::tyre_axles(vehicle)[wheel as usize];
            let k2 = axle.tyre_stiffness_n_per_m;
            let arm = axle.arm_m * std::f64::consts::PI / 180.0;
            let compression_row = 2 + wheel as usize;
            let mut load = [0.0; TRACKED];
            load[compression_row] = -k2;
            load[BOUNCE_ROW] = -k2;
            load[1] = -k2 * arm;
            let mut travel = [0.0; TRACKED];
            travel[compression_row] = 1.0;
            (
                tail,
                tail.probe(load, axle.static_load_n),
                tail.probe(travel, 0.0),
            )
        });
        let (min_load, max_load) = match &tail {
            Some((tail, probe, _)) => {
                let low = tail.refine_max(
                    probe,
                    load,
                    |v| -v,
                    (-min_load.value, min_load.value, min_load.time_s),
                );
                let high = tail.refine_max(
                    probe,
                    load,
                    |v| v,
                    (max_load.value, max_load.value, max_load.time_s),
                );
                (
                    Peak {
                        value: low.1,
                        time_s: low.2,
                    },
                    Peak {
                        value: high.1,
                        time_s: high.2,
                    },
                )
            }
            None => (min_load, max_load),
        };
        let airborne = match tyre_contact {
            TyreContact::Linear if min_load.value < 0.0 => {
                let expanded = tail.as_ref().map(|(tail, probe, _)| {
                    let static_load = probe.offset();
                    tail.expanded(
                        probe,
                        t,
                        load,
                        |left, right, slack| left.abs() <= slack || (left < 0.0) != (right < 0.0),
                        |deviation| deviation < static_load,
                    )
                });
                let (t, load) = match &expanded {
                    Some((t, load)) => (&t[..], &load[..]),
                    None => (&t[..], load),
                };
                let mut airborne = negative_intervals(t, |k| load[k]);
                if airborne.is_empty() {
                    // Only the corner itself pulls: the stretch around it, read linearly
                    // between it and the samples either side.
                    airborne.push(corner_interval(t, load, min_load));
                }
                airborne
            }
            TyreContact::Linear => Vec::new(),
            TyreContact::Unilateral => flights(&response.contact_events, wheel, end_s),
        };
        let forces = response.forces.as_ref().map(|f| match wheel {
            Wheel::Front => &f.front,
            Wheel::Rear => &f.rear,
        });
        let mut limits = travel_limits(axle, t, compression, compression_scan, forces);
        if let Some((tail, _, probe)) = &tail {
            let [bump_stop, rebound_stop] = &mut limits;
            refine_travel(tail, probe, t, compression, bump_stop, 1.0);
            refine_travel(tail, probe, t, compression, rebound_stop, -1.0);
        }
        WheelSafety::from_parts(static_load_n, min_load, max_load, airborne, limits)
    };
    Safety {
        tyre_contact,
        front: wheel(Wheel::Front),
        rear: wheel(Wheel::Rear),
    }
}

/// A travel limit of a two-rate response (the linear suspension's) with its peak and its
/// stretches beyond the stop read at the fine step over the tail: `sign` 1 for the bump stop
/// (compression), −1 for the rebound stop (extension).
fn refine_travel(
    tail: &CoarseTail,
    probe: &Probe,
    t: &[f64],
    compression: &[f64],
    limit: &mut TravelLimit,
    sign: f64,
) {
    let peak = limit.peak;
    let (value, _, time_s) = tail.refine_max(
        probe,
        compression,
        |v| sign * v,
        (peak.value, sign * peak.value, peak.time_s),
    );
    limit.peak = Peak { value, time_s };
    limit.margin_m = limit.travel_m - value;
    if value > limit.travel_m {
        let travel = limit.travel_m;
        let (t, used) = tail.expanded(
            probe,
            t,
            compression,
            |left, right, slack| {
                (travel - sign * left).abs() <= slack
                    || (travel - sign * left < 0.0) != (travel - sign * right < 0.0)
            },
            |deviation| deviation < travel,
        );
        limit.exceeded = negative_intervals(&t, |k| travel - sign * used[k]);
    }
}

/// Which extreme [`refine_at_corners`] looks for.
#[derive(Clone, Copy, PartialEq)]
enum Extreme {
    Lowest,
    Highest,
}

/// The sampled extreme `(value, at)` of a wheel's linear tyre load, or the load at a corner of
/// the road within a sample of it when that is more extreme.
///
/// The load `F₀ + k₂·(z_r − z_u)` has a corner wherever the road `z_r` has one, and its
/// extreme is often there (the rear tyre's lightest instant over a circular bump is where the
/// wheel runs off the bump's far edge); samples straddle the corner and miss it by up to a
/// slope times a step. At the corner the road height is known exactly and the wheel's height
/// `z_u` (smooth there: the road enters its acceleration, not its position) is interpolated by
/// a cubic through the four samples around it.
fn refine_at_corners(
    response: &Response,
    wheel: Wheel,
    axle: &tyre::TyreAxle,
    (value, at): (f64, usize),
    extreme: Extreme,
) -> Peak {
    let t = &response.t_s;
    let mut best = peak_at(t, (value, at));
    let corners = &response.road_corners;
    let (times, compression) = match wheel {
        Wheel::Front => (&corners.front_s, &response.front_compression_m),
        Wheel::Rear => (&corners.rear_s, &response.rear_compression_m),
    };
    let n = t.len();
    let dt = response.time_step_s;
    if n < 4 || times.is_empty() || dt.is_nan() || dt <= 0.0 {
        return best;
    }
    let (lo, hi) = (t[at.saturating_sub(1)], t[(at + 1).min(n - 1)]);
    let arm = axle.arm_m * std::f64::consts::PI / 180.0;
    let wheel_height =
        |k: usize| compression[k] + response.bounce_m[k] + arm * response.pitch_deg[k];
    let first = times.partition_point(|&c| c < lo);
    for (i, &tc) in times.iter().enumerate().skip(first) {
        if tc > hi {
            break;
        }
        let k0 = ((tc / dt).floor() as usize).clamp(1, n - 3);
        let u = (tc - t[k0]) / dt;
        // Lagrange weights of the samples k0 − 1 … k0 + 2 at k0 + u.
        let w = [
            -u * (u - 1.0) * (u - 2.0) / 6.0,
            (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0,
            -(u + 1.0) * u * (u - 2.0) / 2.0,
            (u + 1.0) * u * (u - 1.0) / 6.0,
        ];
        let z_u: f64 = (0..4).map(|j| w[j] * wheel_height(k0 - 1 + j)).sum();
        let load = axle.static_load_n + axle.tyre_stiffness_n_per_m * (corners.height_m[i] - z_u);
        let better = match extreme {
            Extreme::Lowest => load < best.value,
            Extreme::Highest => load > best.value,
        };
        if better && load.is_finite() {
            best = Peak {
                value: load,
                time_s: tc,
            };
        }
    }
    best
}

/// The stretch around a corner where the load is negative while no sample is: read linearly
/// from the corner's load to the samples either side.
fn corner_interval(t: &[f64], load: &[f64], corner: Peak) -> Interval {
    let n = t.len();
    let dt = t.get(1).copied().unwrap_or(1.0);
    let k = ((corner.time_s / dt).floor() as usize).min(n.saturating_sub(2));
    let (t0, l0, t1, l1) = (t[k], load[k], t[k + 1], load[k + 1]);
    Interval {
        start_s: zero_crossing(t0, l0, corner.time_s, corner.value),
        end_s: zero_crossing(corner.time_s, corner.value, t1, l1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn negative_stretches_end_where_the_line_between_samples_crosses_zero() {
        let t = [0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let m = [1.0, -1.0, -3.0, 1.0, 2.0, -2.0];
        let intervals = negative_intervals(&t, |k| m[k]);
        assert_eq!(
            intervals,
            vec![
                Interval {
                    start_s: 0.5,
                    end_s: 2.75
                },
                Interval {
                    start_s: 4.5,
                    end_s: 5.0
                },
            ]
        );
        assert!(negative_intervals(&t, |_| 0.0).is_empty());
    }

    #[test]
    fn flights_pair_lift_offs_with_landings() {
        let event = |wheel, change, time_s| ContactEvent {
            wheel,
            change,
            time_s,
        };
        let events = [
            event(Wheel::Front, ContactChange::LiftOff, 0.10),
            event(Wheel::Rear, ContactChange::LiftOff, 0.12),
            event(Wheel::Front, ContactChange::Landing, 0.15),
            event(Wheel::Front, ContactChange::LiftOff, 0.30),
        ];
        let front = flights(&events, Wheel::Front, 1.0);
        assert_eq!(front.len(), 2);
        assert!((front[0].duration_s() - 0.05).abs() < 1e-12);
        assert_eq!(front[1].end_s, 1.0);
        assert_eq!(flights(&events, Wheel::Rear, 1.0)[0].end_s, 1.0);
    }
}
