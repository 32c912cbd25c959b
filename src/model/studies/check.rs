//! The design check of `bumpsim check`: is a bump comfortable at its design speed, unpleasant
//! at the legal speed (so that it calms traffic), and safe (no wheel off the road, no
//! suspension stop struck) at every speed up to the legal one?
//!
//! Comfort is judged, as the Belgian Road Research Centre does for road humps, on the peak
//! vertical acceleration: a hump should cause little discomfort at its design speed and
//! enough at higher speeds that drivers slow down, with 0.5 g as the discomfort limit
//! (BRRC, "The comfort and effectiveness of road humps", <http://crr.be/en/item/e223_02>).
//! The ISO 2631-1 measures are reported beside it.

use serde::Serialize;

use crate::error::{Error, Result, at_least, num, require_positive};
use crate::model::comfort::{ComfortBand, ComfortReaction};
use crate::model::contact::{TyreContact, Wheel};
use crate::model::road::bump::{Bump, ProfileMode};
use crate::model::safety::WarningKind;
use crate::model::scenario::{MAX_SPEED_KMH, Scenario, check_speed_kmh};
use crate::model::simulate::Simulator;
use crate::model::studies::crossing::{self, CrossingSpeeds, SpeedSample};
use crate::model::studies::run::Run;
use crate::model::vehicle::{GRAVITY_MPS2, Vehicle};

/// Discomfort limit on the peak vertical acceleration, in g (BRRC).
pub const DEFAULT_DISCOMFORT_LIMIT_G: f64 = 0.5;
/// The legal speed, when not given, is the design speed plus this (km/h).
pub const DEFAULT_LEGAL_MARGIN_KMH: f64 = 20.0;
/// Spacing of the speeds checked for lift-off and stop strikes (km/h).
pub const DEFAULT_SPEED_STEP_KMH: f64 = 1.0;
/// Most speeds one check may simulate per vehicle.
pub const MAX_CHECKED_SPEEDS: usize = 2000;

/// Up to which speed the check demands that no wheel leaves the road and no stop is struck.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SafetySpeed {
    /// At every speed up to the legal speed: a driver at the legal speed keeps grip (the
    /// default of `check`).
    Legal,
    /// At the design speed only: drivers above it are meant to be punished, and the design is
    /// judged where it is meant to be crossed (the default of `design`).
    Design,
}

/// What the check demands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DesignCriteria {
    /// The speed the bump is designed for (km/h).
    pub design_speed_kmh: f64,
    /// The legal speed of the road (km/h); safety is checked at every speed up to it.
    pub legal_speed_kmh: f64,
    /// Spacing of the speeds checked for safety (km/h), from this value up.
    pub speed_step_kmh: f64,
    /// Discomfort limit on the peak |vertical acceleration| at the centre of gravity (m/s²).
    pub discomfort_limit_mps2: f64,
    /// The tyre model of [`check_vehicle`]; [`check_scenario`] takes its scenario's.
    pub tyre_contact: TyreContact,
    /// Up to which speed safety is demanded.
    pub safety_speed: SafetySpeed,
    /// How "unpleasant at the legal speed" is judged: `None`, the peak acceleration beyond the
    /// discomfort limit (BRRC); a reaction, the ISO 2631-1 Annex C reaction to the MTVV at the
    /// legal speed reaching at least it.
    pub legal_reaction: Option<ComfortReaction>,
    /// Low-pass cutoff (Hz) the peak acceleration is read through, as `run --lowpass` does;
    /// safety and the ISO measures are read from the motion as simulated.
    pub lowpass_hz: Option<f64>,
    /// Bisection tolerance (km/h) of the crossing speeds, bisected from the check's speeds;
    /// `None` for no crossing speeds (a study that runs many checks, like `design`, spares
    /// their simulations).
    pub crossing_tolerance_kmh: Option<f64>,
}

impl DesignCriteria {
    /// The defaults for a design speed: legal speed 20 km/h above it, 1 km/h steps, 0.5 g.
    pub fn new(design_speed_kmh: f64) -> Self {
        DesignCriteria {
            design_speed_kmh,
            legal_speed_kmh: design_speed_kmh + DEFAULT_LEGAL_MARGIN_KMH,
            speed_step_kmh: DEFAULT_SPEED_STEP_KMH,
            discomfort_limit_mps2: DEFAULT_DISCOMFORT_LIMIT_G * GRAVITY_MPS2,
            tyre_contact: TyreContact::Linear,
            safety_speed: SafetySpeed::Legal,
            legal_reaction: None,
            lowpass_hz: None,
            crossing_tolerance_kmh: None,
        }
    }

    /// The highest speed at which safety is demanded (km/h).
    pub fn safety_limit_kmh(&self) -> f64 {
        match self.safety_speed {
            SafetySpeed::Legal => self.legal_speed_kmh,
            SafetySpeed::Design => self.design_speed_kmh,
        }
    }

    /// Checks every value; the first problem is returned, naming the criterion (`design speed`,
    /// `legal speed`, `speed step`, `discomfort limit`).
    pub fn validate(&self) -> Result<()> {
        check_speed_kmh("design speed", self.design_speed_kmh)?;
        check_speed_kmh("legal speed", self.legal_speed_kmh)?;
        if !at_least(self.legal_speed_kmh, self.design_speed_kmh) {
            return Err(Error::input(
                "legal speed",
                format!(
                    "{} km/h is below the design speed; it must be at least {} km/h and at most {MAX_SPEED_KMH} km/h",
                    crate::error::num_apart(self.legal_speed_kmh, self.design_speed_kmh),
                    num(self.design_speed_kmh)
                ),
            ));
        }
        require_positive("speed step", self.speed_step_kmh, "km/h")?;
        let count = self.legal_speed_kmh / self.speed_step_kmh;
        if count > MAX_CHECKED_SPEEDS as f64 {
            return Err(Error::input(
                "speed step",
                format!(
                    "{} km/h would check {count:.0} speeds; it must be at least {} km/h (at most {MAX_CHECKED_SPEEDS} speeds)",
                    self.speed_step_kmh,
                    self.legal_speed_kmh / MAX_CHECKED_SPEEDS as f64
                ),
            ));
        }
        require_positive("discomfort limit", self.discomfort_limit_mps2, "m/s²")?;
        if let Some(tolerance) = self.crossing_tolerance_kmh {
            require_positive("crossing tolerance", tolerance, "km/h")?;
        }
        Ok(())
    }

    /// The speeds checked: every step up to the speed safety is demanded at (the legal speed,
    /// or the design speed with [`SafetySpeed::Design`]), with the design and legal speeds
    /// themselves, in rising order.
    pub fn speeds_kmh(&self) -> Vec<f64> {
        let top = self.safety_limit_kmh();
        let mut speeds: Vec<f64> = (1..)
            .map(|i| i as f64 * self.speed_step_kmh)
            .take_while(|&v| v < top - 1e-9)
            .collect();
        speeds.push(self.design_speed_kmh);
        speeds.push(self.legal_speed_kmh);
        speeds.sort_by(f64::total_cmp);
        speeds.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        speeds
    }
}

/// Most speeds the crossing speeds of one check may add to its grid: for each criterion
/// (lift-off and stop strike per wheel, the discomfort limit, each ISO 2631-1 boundary), the
/// halvings of one grid step down to the tolerance.
pub fn crossing_bisections_at_most(criteria: &DesignCriteria) -> usize {
    let criteria_count = 5 + crossing::ComfortBoundary::all().len();
    let Some(tolerance) = criteria.crossing_tolerance_kmh else {
        return 0;
    };
    let ratio = criteria.speed_step_kmh / tolerance;
    let halvings = ratio.max(1.0).log2().ceil() as usize;
    criteria_count * halvings
}

/// What one speed did to the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedResult {
    /// The speed (km/h).
    pub speed_kmh: f64,
    /// Peak |vertical acceleration| at the centre of gravity (m/s²).
    pub peak_acceleration_mps2: f64,
    /// ISO 2631-1 MTVV of the Wk-weighted acceleration (m/s²).
    pub mtvv_mps2: f64,
    /// ISO 2631-1 Annex C reaction to the MTVV.
    pub band: ComfortBand,
    /// Time off the road, front and rear (s).
    pub airborne_s: [f64; 2],
    /// Smallest tyre load over the static load, front and rear.
    pub min_load_ratio: [f64; 2],
    /// The worst suspension stop strike, if any: wheel, stop, and how far beyond (m).
    pub worst_stop: Option<(Wheel, WarningKind, f64)>,
    /// The smallest margin left to any stop, both wheels, both directions (m); negative when
    /// a stop was struck.
    pub stop_margin_m: f64,
    /// How far beyond either of its stops each suspension went, front and rear (m); 0 within
    /// the travel.
    pub stop_excess_m: [f64; 2],
}

impl SpeedResult {
    /// The wheels that left the road.
    pub fn airborne_wheels(&self) -> Vec<Wheel> {
        Wheel::BOTH
            .into_iter()
            .filter(|w| self.airborne_s[*w as usize] > 0.0)
            .collect()
    }

    /// What the crossing-speed criteria read from this speed.
    pub fn sample(&self) -> SpeedSample {
        SpeedSample {
            speed_kmh: self.speed_kmh,
            peak_acceleration_mps2: self.peak_acceleration_mps2,
            mtvv_mps2: self.mtvv_mps2,
            airborne_s: self.airborne_s,
            stop_excess_m: self.stop_excess_m,
        }
    }
}

/// The check of one vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VehicleCheck {
    /// The vehicle's name.
    pub vehicle: String,
    /// At the design speed.
    pub at_design_speed: SpeedResult,
    /// At the legal speed.
    pub at_legal_speed: SpeedResult,
    /// Peak acceleration at the design speed within the discomfort limit.
    pub comfortable_at_design_speed: bool,
    /// Peak acceleration at the legal speed beyond the discomfort limit (or, with
    /// [`DesignCriteria::legal_reaction`], the MTVV's reaction reaching it).
    pub unpleasant_at_legal_speed: bool,
    /// The lowest speed checked above the design speed whose peak exceeds the limit.
    pub discomfort_from_kmh: Option<f64>,
    /// The lowest speed, up to the safety limit, at which a wheel left the road.
    pub lift_off_from_kmh: Option<f64>,
    /// The lowest speed, up to the safety limit, at which a suspension stop was struck.
    pub stop_strike_from_kmh: Option<f64>,
    /// Every speed checked, in rising order.
    pub speeds: Vec<SpeedResult>,
    /// The speed at which each criterion first fails, bisected from the speeds checked; `None`
    /// when the criteria ask for none.
    pub crossings: Option<CrossingSpeeds>,
}

impl VehicleCheck {
    /// True when no wheel left the road up to the safety limit.
    pub fn wheels_stay_on_the_road(&self) -> bool {
        self.lift_off_from_kmh.is_none()
    }

    /// True when no stop was struck up to the safety limit.
    pub fn suspension_within_travel(&self) -> bool {
        self.stop_strike_from_kmh.is_none()
    }

    /// True when every check passes.
    pub fn passes(&self) -> bool {
        self.comfortable_at_design_speed
            && self.unpleasant_at_legal_speed
            && self.wheels_stay_on_the_road()
            && self.suspension_within_travel()
    }
}

/// Checks one vehicle over a bump against the criteria (which must be valid), with the
/// criteria's tyre model and the other model options at their defaults.
pub fn check_vehicle(
    simulator: &mut Simulator,
    vehicle: &Vehicle,
    bump: Bump,
    profile: ProfileMode,
    criteria: &DesignCriteria,
) -> Result<VehicleCheck> {
    check_vehicle_with_progress(simulator, vehicle, bump, profile, criteria, &|| {})
}

/// [`check_vehicle`], calling `on_speed` after each speed of the check's grid is simulated.
pub fn check_vehicle_with_progress(
    simulator: &mut Simulator,
    vehicle: &Vehicle,
    bump: Bump,
    profile: ProfileMode,
    criteria: &DesignCriteria,
    on_speed: &dyn Fn(),
) -> Result<VehicleCheck> {
    let mut base = Scenario::new(vehicle.clone(), bump, profile, criteria.design_speed_kmh);
    base.tyre_contact = criteria.tyre_contact;
    check_scenario_with_progress(simulator, &base, criteria, on_speed)
}

/// Checks one vehicle over a bump against the criteria (which must be valid): `base` is the
/// vehicle, the bump and every model option (tyre model, enveloping, time step); its speed is
/// ignored.
pub fn check_scenario(
    simulator: &mut Simulator,
    base: &Scenario,
    criteria: &DesignCriteria,
) -> Result<VehicleCheck> {
    check_scenario_with_progress(simulator, base, criteria, &|| {})
}

/// [`check_scenario`], calling `on_speed` after each speed of the check's grid is simulated.
pub fn check_scenario_with_progress(
    simulator: &mut Simulator,
    base: &Scenario,
    criteria: &DesignCriteria,
    on_speed: &dyn Fn(),
) -> Result<VehicleCheck> {
    let mut scenario = base.clone();
    let mut speeds = Vec::new();
    for speed_kmh in criteria.speeds_kmh() {
        scenario.speed_mps = crate::model::scenario::kmh_to_mps(speed_kmh);
        let outcome = Run {
            scenario: scenario.clone(),
            lowpass_hz: criteria.lowpass_hz,
        }
        .run(simulator)?;
        let (response, assessment) = (&outcome.response, &outcome.assessment);
        let safety = &assessment.safety;
        let worst_stop = safety
            .warnings()
            .into_iter()
            .filter(|w| w.kind != WarningKind::Airborne)
            .max_by(|a, b| a.excess_m.total_cmp(&b.excess_m))
            .map(|w| (w.wheel, w.kind, w.excess_m));
        let excess = |w: &crate::model::safety::WheelSafety| {
            (-w.bump_stop.margin_m)
                .max(-w.rebound_stop.margin_m)
                .max(0.0)
        };
        speeds.push(SpeedResult {
            speed_kmh,
            peak_acceleration_mps2: response.peaks.vertical_acceleration.value,
            mtvv_mps2: assessment.comfort.mtvv.value,
            band: assessment.comfort.band,
            airborne_s: [safety.front.airborne_s, safety.rear.airborne_s],
            min_load_ratio: [safety.front.min_load_ratio, safety.rear.min_load_ratio],
            worst_stop,
            stop_margin_m: [&safety.front, &safety.rear]
                .iter()
                .flat_map(|w| [w.bump_stop.margin_m, w.rebound_stop.margin_m])
                .fold(f64::INFINITY, f64::min),
            stop_excess_m: [excess(&safety.front), excess(&safety.rear)],
        });
        on_speed();
    }
    let crossings = match criteria.crossing_tolerance_kmh {
        Some(tolerance) => {
            let grid: Vec<SpeedSample> = speeds.iter().map(SpeedResult::sample).collect();
            Some(crossing::from_scan(
                &grid,
                criteria.discomfort_limit_mps2,
                tolerance,
                &mut |kmh| crossing::sample(simulator, base, criteria.lowpass_hz, kmh),
            )?)
        }
        None => None,
    };
    Ok(verdicts(
        base.vehicle.name.clone(),
        speeds,
        crossings,
        criteria,
    ))
}

/// The check's verdicts from the speeds checked (every speed of [`DesignCriteria::speeds_kmh`],
/// in rising order) and the crossing speeds: shared by the half-car's check and the full
/// vehicle's, whose speeds are read per axle.
pub fn verdicts(
    vehicle: String,
    speeds: Vec<SpeedResult>,
    crossings: Option<CrossingSpeeds>,
    criteria: &DesignCriteria,
) -> VehicleCheck {
    let at = |kmh: f64| {
        *speeds
            .iter()
            .find(|s| (s.speed_kmh - kmh).abs() < 1e-9)
            .expect("the design and legal speeds are always checked")
    };
    let (at_design_speed, at_legal_speed) =
        (at(criteria.design_speed_kmh), at(criteria.legal_speed_kmh));
    let limit = criteria.discomfort_limit_mps2;
    let first =
        |test: &dyn Fn(&SpeedResult) -> bool| speeds.iter().find(|s| test(s)).map(|s| s.speed_kmh);
    let safety_limit = criteria.safety_limit_kmh() + 1e-9;
    VehicleCheck {
        vehicle,
        at_design_speed,
        at_legal_speed,
        comfortable_at_design_speed: at_design_speed.peak_acceleration_mps2 <= limit,
        unpleasant_at_legal_speed: match criteria.legal_reaction {
            None => at_legal_speed.peak_acceleration_mps2 > limit,
            Some(reaction) => at_legal_speed.band.to >= reaction,
        },
        discomfort_from_kmh: first(&|s| {
            s.speed_kmh > criteria.design_speed_kmh && s.peak_acceleration_mps2 > limit
        }),
        lift_off_from_kmh: first(&|s| {
            s.speed_kmh <= safety_limit && !s.airborne_wheels().is_empty()
        }),
        stop_strike_from_kmh: first(&|s| s.speed_kmh <= safety_limit && s.worst_stop.is_some()),
        speeds,
        crossings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_speeds_cover_the_grid_and_both_named_speeds_once() {
        let mut criteria = DesignCriteria::new(30.0);
        criteria.speed_step_kmh = 7.0;
        assert_eq!(
            criteria.speeds_kmh(),
            vec![7.0, 14.0, 21.0, 28.0, 30.0, 35.0, 42.0, 49.0, 50.0]
        );
        criteria.speed_step_kmh = 10.0;
        assert_eq!(criteria.speeds_kmh(), vec![10.0, 20.0, 30.0, 40.0, 50.0]);
        // Safety at the design speed only: the grid stops there, the legal speed is kept.
        criteria.safety_speed = SafetySpeed::Design;
        assert_eq!(criteria.speeds_kmh(), vec![10.0, 20.0, 30.0, 50.0]);
    }

    #[test]
    fn bad_criteria_name_the_option() {
        let mut criteria = DesignCriteria::new(30.0);
        criteria.legal_speed_kmh = 20.0;
        let err = criteria.validate().unwrap_err().to_string();
        assert!(
            err.contains("legal speed") && err.contains("at least 30"),
            "{err}"
        );
        let mut criteria = DesignCriteria::new(30.0);
        criteria.speed_step_kmh = 0.0;
        assert!(
            criteria
                .validate()
                .unwrap_err()
                .to_string()
                .contains("speed step")
        );
        criteria.speed_step_kmh = 1e-4;
        assert!(
            criteria
                .validate()
                .unwrap_err()
                .to_string()
                .contains("speed step")
        );
        assert!(
            DesignCriteria::new(-5.0)
                .validate()
                .unwrap_err()
                .to_string()
                .contains("design speed")
        );
        assert!(DesignCriteria::new(30.0).validate().is_ok());
    }
}
