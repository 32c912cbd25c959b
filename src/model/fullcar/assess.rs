//! What a full-vehicle response means: each wheel's tyre load, lift-off and suspension stops,
//! read as the half-car's are ([`crate::model::safety`]), and ISO 2631-1 comfort of the vertical
//! acceleration at the centre of gravity (the paper's measuring point).
//!
//! A wheel's load is `F₀ + k_t·(z_r − z_u)` with `F₀` half its axle's static load, `k_t` half
//! the axle's tyre stiffness, `z_r` the road along its track line and
//! `z_u = c + z − x·θ + y·φ` the wheel (its compression plus the body point above it).

use std::fmt;

use serde::Serialize;

use crate::model::comfort::{Comfort, WkFilter};
use crate::model::contact::TyreContact;
use crate::model::fullcar::model::{Corner, static_wheel_loads, wheel_positions};
use crate::model::fullcar::simulate::{CornerEvent, FullResponse};
use crate::model::metrics::{self, Peak};
use crate::model::safety::{
    Interval, WarningKind, WheelSafety, describe_warning, flights_of, negative_intervals, peak_at,
    travel_limits,
};
use crate::model::tyre::extremes;
use crate::model::vehicle::{Occupant, Vehicle};

/// Each wheel's loads, contact and travel over a full-vehicle run.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct FullSafety {
    /// The tyre model the run used.
    pub tyre_contact: TyreContact,
    /// Front left, front right, rear left, rear right.
    pub wheels: [WheelSafety; 4],
}

/// A lift-off or stop strike of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CornerWarning {
    /// Which wheel.
    pub wheel: Corner,
    /// What happened.
    pub kind: WarningKind,
    /// When.
    pub interval: Interval,
    /// How far beyond the stop (m) for a travel warning; 0 for lift-off.
    pub excess_m: f64,
    /// With the non-linear suspension, the stop's peak force (N).
    pub stop_force_n: Option<f64>,
}

impl fmt::Display for CornerWarning {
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

impl FullSafety {
    /// One wheel's record.
    pub fn wheel(&self, corner: Corner) -> &WheelSafety {
        &self.wheels[corner.index()]
    }

    /// True when a wheel left the road.
    pub fn any_airborne(&self) -> bool {
        self.wheels.iter().any(|w| w.left_the_road())
    }

    /// True when a suspension reached a stop.
    pub fn any_stop_hit(&self) -> bool {
        self.wheels.iter().any(|w| w.stop_hit())
    }

    /// Every lift-off and stop strike, in time order.
    pub fn warnings(&self) -> Vec<CornerWarning> {
        let mut warnings: Vec<CornerWarning> = Corner::ALL
            .into_iter()
            .flat_map(|corner| {
                self.wheel(corner).incidents().map(
                    move |(kind, interval, excess_m, stop_force_n)| CornerWarning {
                        wheel: corner,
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

/// Everything read off a full-vehicle response, sampled like it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FullAssessment {
    /// Each wheel's tyre load on the road (N), [`Corner`] order; negative with the linear tyre
    /// where the wheel would have left the road.
    pub tyre_load_n: [Vec<f64>; 4],
    /// Vertical acceleration at the centre of gravity, weighted with ISO 2631-1 Wk (m/s²).
    pub weighted_acceleration_mps2: Vec<f64>,
    /// Loads, wheels off the road and suspension stops, per wheel.
    pub safety: FullSafety,
    /// ISO 2631-1 comfort at the centre of gravity.
    pub comfort: Comfort,
    /// Each occupant point of the vehicle, in file order.
    pub occupants: Vec<OccupantRide>,
}

/// What an occupant point feels: its vertical acceleration `z̈ − x·θ̈ + y·φ̈` (small angles;
/// x forward, y left, θ nose-down, φ left side up), weighted with ISO 2631-1 Wk.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OccupantRide {
    /// The point.
    pub occupant: Occupant,
    /// The occupant's vertical acceleration (m/s²): the point's, or on its seat cushion the
    /// cushion's response to it.
    pub acceleration_mps2: Vec<f64>,
    /// The same weighted with Wk (m/s²).
    pub weighted_acceleration_mps2: Vec<f64>,
    /// max |acceleration| and when.
    pub peak: Peak,
    /// max |z̈ − x·θ̈ + y·φ̈| of the body at the point and when: `peak` without a cushion.
    pub point_peak: Peak,
    /// ISO 2631-1 measures and comfort band at the point.
    pub comfort: Comfort,
}

impl FullAssessment {
    /// The occupant point with the largest MTVV (the measure the comfort band is read from),
    /// if the vehicle has any.
    pub fn worst_occupant(&self) -> Option<&OccupantRide> {
        self.occupants
            .iter()
            .max_by(|a, b| a.comfort.mtvv.value.total_cmp(&b.comfort.mtvv.value))
    }
}

impl FullAssessment {
    /// Checks that every number is finite; the error names the first that is not.
    pub fn check_finite(&self) -> crate::error::Result<()> {
        use crate::finite::ensure_finite;
        use crate::model::fullcar::simulate::ensure_finite_series;
        for corner in Corner::ALL {
            ensure_finite_series(
                &format!("the {} tyre load", corner.name()),
                &self.tyre_load_n[corner.index()],
            )?;
        }
        ensure_finite_series(
            "the weighted vertical acceleration",
            &self.weighted_acceleration_mps2,
        )?;
        ensure_finite("the safety summary", &self.safety)?;
        for ride in &self.occupants {
            let name = &ride.occupant.name;
            ensure_finite_series(
                &format!("the acceleration at `{name}`"),
                &ride.acceleration_mps2,
            )?;
            ensure_finite(&format!("the comfort at `{name}`"), &ride.comfort)?;
        }
        ensure_finite("the comfort summary", &self.comfort)
    }
}

/// The airborne stretches of one wheel from the unilateral model's contact switches.
fn flights(events: &[CornerEvent], corner: Corner, end_s: f64) -> Vec<Interval> {
    flights_of(
        events
            .iter()
            .filter(|e| e.wheel == corner)
            .map(|e| (e.change, e.time_s)),
        end_s,
    )
}

/// One wheel's tyre load `max(F₀ + k_t·(z_r − (c + z + a_θ·θ + a_φ·φ)), floor)` at every
/// sample, in one pass over equal-length slices (no bounds checks in the loop, so that it
/// vectorises).
#[inline]
fn wheel_loads(
    (f0, kt, floor): (f64, f64, f64),
    (pitch_arm, roll_arm): (f64, f64),
    road: &[f64],
    compression: &[f64],
    bounce: &[f64],
    pitch: &[f64],
    roll: &[f64],
) -> Vec<f64> {
    let n = road.len();
    let (compression, bounce, pitch, roll) =
        (&compression[..n], &bounce[..n], &pitch[..n], &roll[..n]);
    road.iter()
        .zip(compression)
        .zip(bounce)
        .zip(pitch.iter().zip(roll))
        .map(|(((&z_r, &c), &z), (&theta, &phi))| {
            let wheel = c + z + pitch_arm * theta + roll_arm * phi;
            (f0 + kt * (z_r - wheel)).max(floor)
        })
        .collect()
}

/// Assesses a full-vehicle response of `vehicle`.
pub fn assess_full(vehicle: &Vehicle, full: &FullResponse) -> FullAssessment {
    let r = &full.response;
    let t = &r.t_s;
    let end_s = t.last().copied().unwrap_or(0.0);
    let statics = static_wheel_loads(vehicle);
    let positions = wheel_positions(vehicle);
    let floor = match r.tyre_contact {
        TyreContact::Linear => f64::NEG_INFINITY,
        TyreContact::Unilateral => 0.0,
    };
    let roll = &full.roll_deg;
    let mut tyre_load_n: [Vec<f64>; 4] = Default::default();
    let mut wheels: [WheelSafety; 4] = Default::default();
    for corner in Corner::ALL {
        let i = corner.index();
        let axle = corner.axle_of(vehicle);
        let (f0, kt) = (statics[i], axle.tyre_stiffness_n_per_m / 2.0);
        let p = positions[i];
        let (pitch_arm, roll_arm) = (-p.x_m.to_radians(), p.y_m.to_radians());
        let (road, compression) = (&full.road_m[i], &full.compression_m[i]);
        let forces = full.forces.as_ref().map(|f| f.wheel(corner));
        let loads = match forces {
            // The non-linear run knows its tyre loads (a tyre table is not the linear rate).
            Some(forces) => forces.tyre_load_n.clone(),
            None => wheel_loads(
                (f0, kt, floor),
                (pitch_arm, roll_arm),
                road,
                compression,
                &r.bounce_m,
                &r.pitch_deg,
                roll,
            ),
        };
        let load_scan = extremes(&loads);
        let compression_scan = extremes(compression);
        let (min_load, max_load) = (peak_at(t, load_scan.min), peak_at(t, load_scan.max));
        let airborne = match r.tyre_contact {
            TyreContact::Linear if min_load.value < 0.0 => negative_intervals(t, |k| loads[k]),
            TyreContact::Linear => Vec::new(),
            TyreContact::Unilateral => flights(&full.contact_events, corner, end_s),
        };
        let limits = travel_limits(axle, t, compression, &compression_scan, forces);
        wheels[i] = WheelSafety::from_parts(f0, min_load, max_load, airborne, limits);
        tyre_load_n[i] = loads;
    }
    let weighting = WkFilter::new(r.time_step_s);
    let mut weighted = Vec::new();
    let sums = weighting.weigh_inline(&r.vertical_acceleration_mps2, &mut weighted);
    let occupants = vehicle
        .occupants
        .iter()
        .map(|occupant| {
            let (x, y) = (occupant.x_m, occupant.y_m);
            let acceleration: Vec<f64> = r
                .vertical_acceleration_mps2
                .iter()
                .zip(&full.pitch_acceleration_rad_per_s2)
                .zip(&full.roll_acceleration_rad_per_s2)
                .map(|((&z, &theta), &phi)| z - x * theta + y * phi)
                .collect();
            // On a seat cushion the occupant feels the cushion's response to the point.
            let point_peak = metrics::max_abs(t, &acceleration);
            let acceleration = match occupant.cushion() {
                Some(cushion) => {
                    crate::model::fullcar::seat::respond(&cushion, &acceleration, r.time_step_s)
                }
                None => acceleration,
            };
            let mut weighted = Vec::new();
            let sums = weighting.weigh_inline(&acceleration, &mut weighted);
            OccupantRide {
                occupant: occupant.clone(),
                point_peak,
                peak: metrics::max_abs(t, &acceleration),
                comfort: sums.comfort(t, r.time_step_s),
                acceleration_mps2: acceleration,
                weighted_acceleration_mps2: weighted,
            }
        })
        .collect();
    FullAssessment {
        occupants,
        tyre_load_n,
        comfort: sums.comfort(t, r.time_step_s),
        weighted_acceleration_mps2: weighted,
        safety: FullSafety {
            tyre_contact: r.tyre_contact,
            wheels,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_load_pass_is_the_loads_formula_sample_by_sample() {
        let n = 37;
        let series =
            |a: f64, b: f64| -> Vec<f64> { (0..n).map(|k| a * (k as f64 * b).sin()).collect() };
        let (road, c, z, theta, phi) = (
            series(0.05, 0.3),
            series(0.02, 0.7),
            series(0.01, 0.2),
            series(1.5, 0.4),
            series(0.8, 0.9),
        );
        let (f0, kt, arms) = (3000.0, 1e5, (-0.021, 0.013));
        for floor in [f64::NEG_INFINITY, 0.0] {
            let loads = wheel_loads((f0, kt, floor), arms, &road, &c, &z, &theta, &phi);
            for k in 0..n {
                let wheel = c[k] + z[k] + arms.0 * theta[k] + arms.1 * phi[k];
                let expected = (f0 + kt * (road[k] - wheel)).max(floor);
                assert_eq!(loads[k].to_bits(), expected.to_bits(), "sample {k}");
            }
            assert_eq!(loads.len(), n);
        }
    }
}
