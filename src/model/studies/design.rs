//! Inverse design: which bumps of a family meet every criterion of the design check for every
//! vehicle of a fleet, with their margins, the trade-offs between them and a recommendation.
//!
//! The road engineer's question is not "does this bump pass?" but "what do I build so that cars
//! cross comfortably at the design speed, are punished at the legal speed, and the bus and the
//! fire engine still get through?". Optimisation studies answer it offline with goal attainment
//! over vehicle classes (Başlamışlı & Ünlüsoy, *Optimization of speed control hump profiles*,
//! J. Transp. Eng. 135, 2009). bumpsim answers it by search: every design of a grid over the
//! free dimensions (one or two of length, height, ramp and plateau length) is checked with the
//! same [`check_scenario`] that `bumpsim check` runs, for every vehicle, on every core. A grid
//! and not a local optimiser, because the feasible set is what the engineer needs (it is often
//! not connected: a short bump can pass by being too short to excite the body, a long one by
//! being gentle), and because the criteria are step functions of the scan (lift-off "from 43
//! km/h") that defeat gradient methods.
//!
//! Each vehicle has a role:
//! - **calmed** (cars, the default): comfortable at the design speed, unpleasant at the legal
//!   speed, safe (no wheel off the road, no stop struck) at every speed up to the legal one;
//! - **through** (a bus on a bus route, a lorry): comfortable at a given crossing speed (the
//!   design speed unless given) and safe up to the legal speed, never required to be punished;
//! - **emergency** (fire engine, ambulance): comfortable up to its response speed, so that the
//!   delay per bump stays small, and safe up to the larger of that and the legal speed.
//!
//! A design is feasible when every vehicle meets its role. The feasible designs are ranked by
//! their smallest margin, each margin a fraction: comfort (how far the peak acceleration at the
//! comfort speed stays below the limit, over the limit), effect (how far the calmed vehicles'
//! peak at the legal speed exceeds the limit, over the limit) and grip (the smallest tyre load
//! over its static load up to the legal speed). The recommendation is the feasible design whose
//! smallest margin is largest (goal attainment's criterion); on a tie the lower bump, which does
//! less harm to a vehicle driven too fast.

use rayon::prelude::*;
use serde::Serialize;

use crate::error::{Error, Result, num};
use crate::model::comfort::ComfortReaction;
use crate::model::fullcar::{Corner, FullScenario, FullSimulator};
use crate::model::road::Lateral;
use crate::model::road::bump::Bump;
use crate::model::road::flat_top::RampShape;
use crate::model::road::inputs::{InputKey, InputValue, Shape};
use crate::model::scenario::{Scenario, check_speed_kmh};
use crate::model::simulate::Simulator;
use crate::model::studies::check::{DesignCriteria, SafetySpeed, VehicleCheck, check_scenario};
use crate::model::studies::crossing::{self, CrossingSpeeds, SpeedRange};
use crate::model::studies::full::{self, FullVehicleCheck};
use crate::model::vehicle::Vehicle;

/// The reaction a calmed vehicle must reach at the legal speed by default: "uncomfortable"
/// (ISO 2631-1 Annex C, 0.8 to 1.6 m/s²). The peak-acceleration criterion of `check` (0.5 g)
/// is rarely met by every car of a fleet at once over a bump that is also comfortable at the
/// design speed: over flat-tops the large, softly sprung cars stay below it (category E over a
/// 10 cm × 1.5 m-ramp table: 4.1 m/s² at 60 km/h), while the ISO reaction, a 1 s measure,
/// separates design and legal speeds for all of them.
pub const DEFAULT_LEGAL_REACTION: ComfortReaction = ComfortReaction::Uncomfortable;

/// Most values one free dimension may take.
pub const MAX_STEPS_PER_DIMENSION: usize = 200;
/// Most designs one search may check.
pub const MAX_DESIGNS: usize = 10_000;

/// What a vehicle of the fleet must get from the bump.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "role", rename_all = "lowercase")]
pub enum Role {
    /// Comfortable at the design speed, unpleasant at the legal speed, safe up to it.
    Calmed,
    /// Comfortable at `comfortable_kmh` (the design speed when `None`), safe up to the legal
    /// speed; never required to be unpleasant.
    Through {
        /// The speed it must cross comfortably (km/h).
        comfortable_kmh: Option<f64>,
    },
    /// Comfortable at its response speed and safe up to the larger of that and the legal speed.
    Emergency {
        /// The speed it must cross comfortably to keep the response delay small (km/h).
        response_kmh: f64,
    },
}

impl Role {
    /// The role's name as the command line and reports write it.
    pub fn name(self) -> &'static str {
        match self {
            Role::Calmed => "calmed",
            Role::Through { .. } => "through",
            Role::Emergency { .. } => "emergency",
        }
    }
}

/// One vehicle of the fleet and its role.
#[derive(Debug, Clone, PartialEq)]
pub struct Member {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// What it must get from the bump.
    pub role: Role,
    /// With the full vehicle over a cushion: its front wheels must straddle it (neither front
    /// track line meets the cushion), as a bus's and a fire engine's do over a bus cushion.
    pub straddle: bool,
}

/// A dimension of a design: one of the bump's inputs along the road, or, for a speed cushion
/// crossed by the full vehicle, its width or side ramps across it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DesignKey {
    /// One of the bump's own inputs (a length in metres).
    Bump(InputKey),
    /// A cushion's plateau width across the road (m).
    CushionWidth,
    /// A cushion's side ramp gradient, as horizontal run per unit rise (4 for 1:4).
    SideRamp,
}

impl DesignKey {
    /// The key as reports write it: the bump's key (`height_m`), `plateau_width_m` or
    /// `side_ramp_ratio` (the keys of a cushion in bump files).
    pub const fn as_str(self) -> &'static str {
        match self {
            DesignKey::Bump(key) => key.as_str(),
            DesignKey::CushionWidth => "plateau_width_m",
            DesignKey::SideRamp => "side_ramp_ratio",
        }
    }

    /// The bump input, for a dimension along the road.
    pub const fn input(self) -> Option<InputKey> {
        match self {
            DesignKey::Bump(key) => Some(key),
            _ => None,
        }
    }

    /// True for a cushion's dimension across the road.
    pub const fn is_lateral(self) -> bool {
        !matches!(self, DesignKey::Bump(_))
    }

    /// The dimension in words (`ramp length`, `cushion width`, `side ramp`).
    pub fn name(self) -> String {
        match self {
            DesignKey::Bump(key) => key.as_str().trim_end_matches("_m").replace('_', " "),
            DesignKey::CushionWidth => "cushion width".to_string(),
            DesignKey::SideRamp => "side ramp".to_string(),
        }
    }

    /// The unit of its values: `m`, or `1:N` for the side ramp's run per rise.
    pub const fn unit(self) -> &'static str {
        match self {
            DesignKey::SideRamp => "1:N",
            _ => "m",
        }
    }
}

impl From<InputKey> for DesignKey {
    fn from(key: InputKey) -> Self {
        DesignKey::Bump(key)
    }
}

impl Serialize for DesignKey {
    fn serialize<S: serde::Serializer>(
        &self,
        serializer: S,
    ) -> std::result::Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

/// The vehicle model a search runs, and for the full vehicle how the bump lies across the road.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
#[serde(tag = "model", rename_all = "lowercase")]
pub enum DesignModel {
    /// The paper's half-car (the default): a full-width bump, the verdict per axle.
    #[default]
    Half,
    /// The full vehicle: each wheel reads the bump along its own track line; the half-car's
    /// criteria are read per axle from the worse wheel, as `check --model full` does.
    Full {
        /// The bump across the road: its width and side ramps, for a cushion, unless searched
        /// (a free [`DesignKey::CushionWidth`] or [`DesignKey::SideRamp`] replaces them).
        lateral: Lateral,
        /// The vehicles' centre line minus the bump's, left positive (m).
        offset_m: f64,
    },
}

impl DesignModel {
    /// `half` or `full`.
    pub fn name(&self) -> &'static str {
        match self {
            DesignModel::Half => "half",
            DesignModel::Full { .. } => "full",
        }
    }
}

/// One dimension the search varies: `steps` values evenly from `min` to `max` inclusive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FreeDimension {
    /// The dimension varied (a length in metres, or a cushion's side ramp as run per rise).
    pub key: DesignKey,
    /// Smallest value (m).
    pub min: f64,
    /// Largest value (m).
    pub max: f64,
    /// Number of values, 1 or more (2 or more when `min < max`).
    pub steps: usize,
}

impl FreeDimension {
    /// The values tried, rising.
    pub fn values(&self) -> Vec<f64> {
        if self.steps <= 1 {
            return vec![self.min];
        }
        let last = (self.steps - 1) as f64;
        // Snapped to the nanometre, so that 0.05..0.12 in 8 steps reads 0.11, not
        // 0.10999999999999999, in every report.
        (0..self.steps)
            .map(|i| {
                let v = self.min + (self.max - self.min) * i as f64 / last;
                ((v * 1e9).round() / 1e9).clamp(self.min, self.max)
            })
            .collect()
    }
}

/// A design search.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignRequest {
    /// The bump family (not a measured profile).
    pub shape: Shape,
    /// A flat-top's ramp shape.
    pub ramp_shape: RampShape,
    /// The dimensions held fixed (metres), e.g. a flat-top's plateau length.
    pub fixed: Vec<(InputKey, f64)>,
    /// The dimensions searched, one or two.
    pub free: Vec<FreeDimension>,
    /// The fleet, at least one vehicle.
    pub fleet: Vec<Member>,
    /// Design and legal speeds, speed step, discomfort limit and the speed safety is demanded
    /// up to, as for `check`. [`DesignRequest::criteria_for`] gives the defaults.
    pub criteria: DesignCriteria,
    /// The model options of every run (profile mode, tyre contact, enveloping, time step):
    /// its vehicle, bump and speed are replaced by each member, design and speed checked.
    pub template: Scenario,
    /// The half-car, or the full vehicle with the bump's layout across the road.
    pub model: DesignModel,
}

/// A criterion of the design, in the order reports list them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Criterion {
    /// Peak acceleration within the limit at the vehicle's comfort speed.
    Comfort,
    /// A calmed vehicle's peak above the limit at the legal speed.
    Effect,
    /// No wheel leaves the road up to the checked speed.
    WheelsOnRoad,
    /// No suspension stop is struck up to the checked speed.
    WithinTravel,
    /// The front wheels straddle the cushion (asked of a member with [`Member::straddle`]).
    Straddle,
}

impl Criterion {
    /// Every criterion, in report order.
    pub const ALL: [Criterion; 4] = [
        Criterion::Comfort,
        Criterion::Effect,
        Criterion::WheelsOnRoad,
        Criterion::WithinTravel,
    ];

    /// What the criterion asks, in words.
    pub fn describe(self) -> &'static str {
        match self {
            Criterion::Comfort => "comfortable at the comfort speed",
            Criterion::Effect => "unpleasant at the legal speed",
            Criterion::WheelsOnRoad => "no wheel off the road",
            Criterion::WithinTravel => "no suspension stop struck",
            Criterion::Straddle => "front wheels straddle the cushion",
        }
    }
}

/// How one vehicle fared over one design.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MemberResult {
    /// The vehicle's name.
    pub vehicle: String,
    /// Its role.
    #[serde(flatten)]
    pub role: Role,
    /// The speed at which it must be comfortable (km/h).
    pub comfort_speed_kmh: f64,
    /// Peak |vertical acceleration| at the comfort speed (m/s²).
    pub peak_at_comfort_speed_mps2: f64,
    /// Peak |vertical acceleration| at the legal speed (m/s²).
    pub peak_at_legal_speed_mps2: f64,
    /// ISO 2631-1 MTVV at the legal speed (m/s²).
    pub mtvv_at_legal_speed_mps2: f64,
    /// ISO 2631-1 Annex C reaction to it.
    pub reaction_at_legal_speed: crate::model::comfort::ComfortBand,
    /// The lowest speed checked, up to the safety limit, at which a wheel left the road (km/h).
    pub lift_off_from_kmh: Option<f64>,
    /// The lowest speed checked, up to the safety limit, at which a stop was struck (km/h).
    pub stop_strike_from_kmh: Option<f64>,
    /// Smallest tyre load over its static load, both axles, every speed checked up to the
    /// safety limit.
    pub min_load_ratio: f64,
    /// The criteria this vehicle fails.
    pub fails: Vec<Criterion>,
    /// With the full vehicle, each wheel in [`Corner`] order: where it crosses the bump and how
    /// it fared (the axle's criteria fail on the worse of its two wheels); `None` for the
    /// half-car.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wheels: Option<Vec<WheelResult>>,
    /// The speeds at which each criterion first fails, bisected to 0.1 km/h over
    /// [`crossing_range`]; for the designs on the Pareto front only (`None` for the others).
    /// Reports write it in the form `check` does.
    #[serde(skip)]
    pub crossings: Option<CrossingSpeeds>,
}

/// One wheel of a full vehicle over one design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelResult {
    /// The wheel.
    pub wheel: Corner,
    /// Its track line's lateral position from the bump's centre line, left positive (m).
    pub lateral_position_m: f64,
    /// The highest the bump rises along its track line (m), from the geometry: the crest on
    /// a cushion's plateau, less on a side ramp, 0 where the wheel straddles or misses it.
    pub bump_height_m: f64,
    /// Smallest tyre load over its static load, every speed checked up to the safety limit.
    pub min_load_ratio: f64,
    /// The lowest speed checked, up to the safety limit, at which this wheel left the road.
    pub lift_off_from_kmh: Option<f64>,
    /// The lowest speed checked, up to the safety limit, at which its suspension struck a stop.
    pub stop_strike_from_kmh: Option<f64>,
}

impl WheelResult {
    /// True when the wheel's track line misses the bump (straddles a cushion).
    pub fn misses_bump(&self) -> bool {
        self.bump_height_m <= 0.0
    }
}

impl MemberResult {
    /// The wheels behind a failed criterion, with the full vehicle: `(criterion, wheels)` for
    /// each wheel criterion failed (lift-off, stop strike: the wheels that failed it; straddling:
    /// the front wheels that meet the cushion), the wheels in [`Corner`] order.
    pub fn wheel_reasons(&self) -> Vec<(Criterion, Vec<Corner>)> {
        let Some(wheels) = &self.wheels else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for (criterion, failed) in [
            (
                Criterion::WheelsOnRoad,
                &(|w: &WheelResult| w.lift_off_from_kmh.is_some()) as &dyn Fn(&WheelResult) -> bool,
            ),
            (Criterion::WithinTravel, &|w: &WheelResult| {
                w.stop_strike_from_kmh.is_some()
            }),
            (Criterion::Straddle, &|w: &WheelResult| {
                w.wheel.axle() == crate::model::vehicle::AxleSide::Front && !w.misses_bump()
            }),
        ] {
            if self.fails.contains(&criterion) {
                out.push((
                    criterion,
                    wheels
                        .iter()
                        .filter(|w| failed(w))
                        .map(|w| w.wheel)
                        .collect(),
                ));
            }
        }
        out
    }
}

/// The margins of a design: each a fraction, positive when met.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Margins {
    /// Smallest `(limit − peak at the comfort speed) / limit` over the fleet.
    pub comfort: f64,
    /// Smallest `(peak at the legal speed − limit) / limit` over the calmed vehicles, or with a
    /// legal reaction `(MTVV − the reaction's lower bound) / that bound`; `None` when the fleet
    /// has no calmed vehicle.
    pub effect: Option<f64>,
    /// Smallest tyre load over its static load, every vehicle, every speed checked.
    pub grip: f64,
}

impl Margins {
    /// The smallest of the margins: what the recommendation maximises.
    pub fn smallest(&self) -> f64 {
        let m = self.comfort.min(self.grip);
        self.effect.map_or(m, |e| m.min(e))
    }
}

/// One design checked.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignResult {
    /// The bump.
    pub bump: Bump,
    /// How it lies across the road (the full width for the half-car).
    pub lateral: Lateral,
    /// The free dimensions' values, in the request's order (m, or 1:N for a side ramp).
    pub values: Vec<f64>,
    /// Whether every vehicle meets its role.
    pub feasible: bool,
    /// The margins.
    pub margins: Margins,
    /// Whether no other feasible design is at least as good in every margin and better in one.
    pub pareto: bool,
    /// Each vehicle, in the fleet's order.
    pub vehicles: Vec<MemberResult>,
}

/// Why nothing is feasible: per criterion, whether any design met it, and the vehicles that
/// fail it over the design closest to meeting it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Blocker {
    /// The criterion.
    pub criterion: Criterion,
    /// Designs (of those checked) that meet it for every vehicle.
    pub designs_meeting: usize,
    /// The vehicles that fail it over every design, if any.
    pub always_failed_by: Vec<String>,
}

/// The outcome of a search.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignOutcome {
    /// The free dimensions searched.
    pub free: Vec<FreeDimension>,
    /// Every design checked, in grid order (the last free dimension varying fastest).
    pub designs: Vec<DesignResult>,
    /// Combinations of the grid the shape does not allow (e.g. a height above L/2), skipped.
    pub skipped: usize,
    /// Index in `designs` of the recommended design, if any is feasible.
    pub recommended: Option<usize>,
    /// Why it was recommended, in words; or, when nothing is feasible, what stands in the way.
    pub reason: String,
    /// Per criterion, how many designs meet it (all four listed even when feasible, and the
    /// straddling when a member must straddle).
    pub blockers: Vec<Blocker>,
}

impl DesignOutcome {
    /// The feasible designs, best (largest smallest margin) first.
    pub fn feasible_ranked(&self) -> Vec<&DesignResult> {
        let mut out: Vec<&DesignResult> = self.designs.iter().filter(|d| d.feasible).collect();
        out.sort_by(|a, b| {
            b.margins
                .smallest()
                .total_cmp(&a.margins.smallest())
                .then(a.bump.height_m().total_cmp(&b.bump.height_m()))
        });
        out
    }

    /// The recommended design.
    pub fn recommendation(&self) -> Option<&DesignResult> {
        self.recommended.map(|i| &self.designs[i])
    }
}

impl DesignRequest {
    /// The default criteria of a design: those of `check` for the design speed, with safety
    /// demanded at each vehicle's comfort speed (drivers above it are meant to be punished) and
    /// the legal speed's discomfort judged as an ISO 2631-1 reaction of at least
    /// [`DEFAULT_LEGAL_REACTION`].
    pub fn criteria_for(design_speed_kmh: f64) -> DesignCriteria {
        DesignCriteria {
            safety_speed: SafetySpeed::Design,
            legal_reaction: Some(DEFAULT_LEGAL_REACTION),
            ..DesignCriteria::new(design_speed_kmh)
        }
    }

    /// Checks the request: the family is a shape with dimensions, one or two free dimensions
    /// that the shape has, each with sensible bounds and steps, a fleet, valid criteria and a
    /// response speed within the accepted speeds.
    pub fn validate(&self) -> Result<()> {
        if self.shape == Shape::Profile {
            return Err(Error::input(
                "shape",
                "a measured profile has no dimensions to design; choose circular, parabolic, cosine or flat-top",
            ));
        }
        if self.free.is_empty() || self.free.len() > 2 {
            return Err(Error::input(
                "free dimensions",
                format!(
                    "{} given; a design varies one or two dimensions",
                    self.free.len()
                ),
            ));
        }
        self.validate_model()?;
        for (i, dim) in self.free.iter().enumerate() {
            let field = self.check_dimension(dim.key, dim.min)?;
            self.check_dimension(dim.key, dim.max)?;
            if dim.max < dim.min {
                return Err(Error::input(
                    field,
                    format!(
                        "the range {}..{} {} runs backwards; give the smaller value first",
                        num(dim.min),
                        num(dim.max),
                        dim.key.unit()
                    ),
                ));
            }
            if dim.steps == 0 || dim.steps > MAX_STEPS_PER_DIMENSION {
                return Err(Error::input(
                    field,
                    format!(
                        "{} steps; it must be 1 to {MAX_STEPS_PER_DIMENSION}",
                        dim.steps
                    ),
                ));
            }
            if dim.steps == 1 && dim.max > dim.min {
                return Err(Error::input(
                    field,
                    "a range needs at least 2 steps (or give one value)",
                ));
            }
            let fixed = dim.key.input().is_some_and(|key| self.fixed_has(key));
            if self.free[..i].iter().any(|d| d.key == dim.key) || fixed {
                return Err(Error::input(
                    field,
                    "is given twice (free and fixed, or free twice)",
                ));
            }
        }
        for (key, value) in &self.fixed {
            let input = self.shape.input(*key).ok_or_else(|| {
                Error::input(
                    key.as_str(),
                    format!("a {} bump has no such dimension", self.shape.name()),
                )
            })?;
            input.check_length(*value)?;
        }
        let count = self.design_count();
        if count > MAX_DESIGNS {
            return Err(Error::input(
                "free dimensions",
                format!("{count} designs; at most {MAX_DESIGNS} (use fewer steps)"),
            ));
        }
        if self.fleet.is_empty() {
            return Err(Error::input("fleet", "no vehicle given"));
        }
        self.criteria.validate()?;
        let cushion = matches!(
            self.model,
            DesignModel::Full {
                lateral: Lateral::Cushion { .. },
                ..
            }
        );
        if let Some(member) = self.fleet.iter().find(|m| m.straddle)
            && !cushion
        {
            return Err(Error::input(
                "straddle",
                format!(
                    "{} cannot straddle a bump that is not a speed cushion crossed by the full vehicle (--model full --cushion-width)",
                    member.vehicle.name
                ),
            ));
        }
        for member in &self.fleet {
            match member.role {
                Role::Calmed => {}
                Role::Through {
                    comfortable_kmh: Some(kmh),
                } => check_speed_kmh("comfortable speed", kmh)?,
                Role::Through { .. } => {}
                Role::Emergency { response_kmh } => {
                    check_speed_kmh("response speed", response_kmh)?
                }
            }
        }
        Ok(())
    }

    /// The model's own checks: the full vehicle's layout and offset; the half-car's bump is the
    /// full width.
    fn validate_model(&self) -> Result<()> {
        if let DesignModel::Full { lateral, offset_m } = self.model {
            lateral.validate()?;
            crate::model::fullcar::check_offset(offset_m)?;
        }
        Ok(())
    }

    /// Checks one value of a dimension, returning the dimension's field name: a bump input
    /// within its shape's range, a cushion's width or side ramp within the layout's (and only
    /// for a cushion crossed by the full vehicle).
    fn check_dimension(&self, key: DesignKey, value: f64) -> Result<&'static str> {
        match key {
            DesignKey::Bump(key) => {
                let input = self.shape.input(key).ok_or_else(|| {
                    Error::input(
                        key.as_str(),
                        format!("a {} bump has no such dimension", self.shape.name()),
                    )
                })?;
                input.check_length(value)?;
                Ok(input.field)
            }
            DesignKey::CushionWidth | DesignKey::SideRamp => {
                let field = if key == DesignKey::CushionWidth {
                    "plateau width"
                } else {
                    "side ramp"
                };
                let DesignModel::Full {
                    lateral: Lateral::Cushion { .. },
                    ..
                } = self.model
                else {
                    return Err(Error::input(
                        field,
                        "belongs to a speed cushion crossed by the full vehicle (--model full --cushion-width)",
                    ));
                };
                self.lateral_with(&[(key, value)]).validate()?;
                Ok(field)
            }
        }
    }

    /// The request's layout across the road with the cushion dimensions of `values` set
    /// (the full width for the half-car).
    fn lateral_with(&self, values: &[(DesignKey, f64)]) -> Lateral {
        let mut lateral = match self.model {
            DesignModel::Half => return Lateral::FullWidth,
            DesignModel::Full { lateral, .. } => lateral,
        };
        if let Lateral::Cushion {
            plateau_width_m,
            side_ramp_ratio,
        } = &mut lateral
        {
            for &(key, value) in values {
                match key {
                    DesignKey::CushionWidth => *plateau_width_m = value,
                    DesignKey::SideRamp => *side_ramp_ratio = value,
                    DesignKey::Bump(_) => {}
                }
            }
        }
        lateral
    }

    fn fixed_has(&self, key: InputKey) -> bool {
        self.fixed.iter().any(|(k, _)| *k == key)
    }

    /// The bump of one combination of free values and its layout across the road, or `None`
    /// when the shape does not allow it (any other error is the request's and is returned).
    fn bump_at(&self, values: &[f64]) -> Option<(Bump, Lateral)> {
        let mut inputs: Vec<(InputKey, InputValue)> = self
            .fixed
            .iter()
            .map(|(k, v)| (*k, InputValue::Length(*v)))
            .collect();
        inputs.extend(
            self.free
                .iter()
                .zip(values)
                .filter_map(|(d, v)| d.key.input().map(|k| (k, InputValue::Length(*v)))),
        );
        if self.shape == Shape::FlatTop {
            inputs.push((
                InputKey::RampShape,
                InputValue::Choice(self.ramp_shape.name()),
            ));
        }
        let lateral: Vec<(DesignKey, f64)> = self
            .free
            .iter()
            .zip(values)
            .map(|(d, v)| (d.key, *v))
            .collect();
        let bump = Bump::from_inputs(self.shape, &inputs).ok()?;
        Some((bump, self.lateral_with(&lateral)))
    }

    /// Every combination of the free values, the last dimension varying fastest.
    fn grid(&self) -> Vec<Vec<f64>> {
        let mut grid: Vec<Vec<f64>> = vec![Vec::new()];
        for dim in &self.free {
            let values = dim.values();
            grid = grid
                .into_iter()
                .flat_map(|prefix| {
                    values.iter().map(move |v| {
                        let mut p = prefix.clone();
                        p.push(*v);
                        p
                    })
                })
                .collect();
        }
        grid
    }

    /// The check criteria for one member: its comfort speed as the design speed, and the
    /// legal speed raised to that speed when it is higher.
    fn member_criteria(&self, role: Role) -> DesignCriteria {
        let mut criteria = self.criteria;
        let comfort = match role {
            Role::Calmed => self.criteria.design_speed_kmh,
            Role::Through { comfortable_kmh } => {
                comfortable_kmh.unwrap_or(self.criteria.design_speed_kmh)
            }
            Role::Emergency { response_kmh } => response_kmh,
        };
        criteria.design_speed_kmh = comfort;
        criteria.legal_speed_kmh = self.criteria.legal_speed_kmh.max(comfort);
        criteria
    }

    /// The run of one member over one design (at the design speed; the check sets each speed).
    pub fn scenario(&self, member: &Member, bump: Bump) -> Scenario {
        Scenario {
            vehicle: member.vehicle.clone(),
            bump,
            speed_mps: crate::model::scenario::kmh_to_mps(self.criteria.design_speed_kmh),
            ..self.template.clone()
        }
    }

    /// The full vehicle's run of one member over one design laid across the road as
    /// `lateral`; `None` for the half-car.
    pub fn full_scenario(
        &self,
        member: &Member,
        bump: Bump,
        lateral: Lateral,
    ) -> Option<FullScenario> {
        match self.model {
            DesignModel::Half => None,
            DesignModel::Full { offset_m, .. } => Some(FullScenario {
                scenario: self.scenario(member, bump),
                lateral,
                offset_m,
            }),
        }
    }

    /// The speeds one member is simulated at over each design (km/h).
    pub fn member_speeds_kmh(&self, role: Role) -> Vec<f64> {
        self.member_criteria(role).speeds_kmh()
    }

    /// The valid design of the grid with the largest free values (the longest, tallest), for
    /// estimating the work of a search; `None` when no combination is a valid bump.
    pub fn largest_bump(&self) -> Option<Bump> {
        self.grid()
            .iter()
            .rev()
            .find_map(|values| self.bump_at(values).map(|(bump, _)| bump))
    }

    /// The combinations of the grid (valid bumps or not): what a front end uses, with
    /// [`DesignRequest::member_speeds_kmh`], to estimate the work before starting.
    pub fn design_count(&self) -> usize {
        self.free.iter().map(|d| d.steps).product()
    }
}

/// A simulator of each model, one set per thread.
struct Simulators {
    half: Simulator,
    full: FullSimulator,
}

impl Simulators {
    fn new() -> Self {
        Simulators {
            half: Simulator::new(),
            full: FullSimulator::new(),
        }
    }
}

/// Each wheel of a full vehicle over a design: where its track line crosses the bump (from the
/// geometry) and what the check found for it up to the safety limit.
fn wheel_results(
    full: &FullScenario,
    criteria: &DesignCriteria,
    check: &FullVehicleCheck,
) -> Vec<WheelResult> {
    let crest = full.scenario.bump.height_m();
    let positions = full.wheel_lateral_positions_m();
    let safety_limit = criteria.safety_limit_kmh() + 1e-9;
    Corner::ALL
        .into_iter()
        .map(|corner| {
            let i = corner.index();
            let y = positions[i];
            WheelResult {
                wheel: corner,
                lateral_position_m: y,
                bump_height_m: full
                    .lateral
                    .cap_m(crest, y)
                    .map_or(crest, |cap| cap.min(crest)),
                min_load_ratio: check
                    .check
                    .speeds
                    .iter()
                    .zip(&check.speeds)
                    .filter(|(s, _)| s.speed_kmh <= safety_limit)
                    .map(|(_, v)| v.wheel(corner).min_load_ratio)
                    .fold(f64::INFINITY, f64::min),
                lift_off_from_kmh: check.lift_off_from_kmh[i],
                stop_strike_from_kmh: check.stop_strike_from_kmh[i],
            }
        })
        .collect()
}

fn member_result(
    member: &Member,
    criteria: &DesignCriteria,
    check: &VehicleCheck,
    wheels: Option<Vec<WheelResult>>,
) -> MemberResult {
    let mut fails = Vec::new();
    if !check.comfortable_at_design_speed {
        fails.push(Criterion::Comfort);
    }
    let band = check.at_legal_speed.band;
    if member.role == Role::Calmed && !check.unpleasant_at_legal_speed {
        fails.push(Criterion::Effect);
    }
    if !check.wheels_stay_on_the_road() {
        fails.push(Criterion::WheelsOnRoad);
    }
    if !check.suspension_within_travel() {
        fails.push(Criterion::WithinTravel);
    }
    if member.straddle
        && !wheels.as_ref().is_some_and(|w| {
            w.iter()
                .filter(|w| w.wheel.axle() == crate::model::vehicle::AxleSide::Front)
                .all(WheelResult::misses_bump)
        })
    {
        fails.push(Criterion::Straddle);
    }
    MemberResult {
        vehicle: member.vehicle.name.clone(),
        role: member.role,
        comfort_speed_kmh: criteria.design_speed_kmh,
        peak_at_comfort_speed_mps2: check.at_design_speed.peak_acceleration_mps2,
        peak_at_legal_speed_mps2: check.at_legal_speed.peak_acceleration_mps2,
        mtvv_at_legal_speed_mps2: check.at_legal_speed.mtvv_mps2,
        reaction_at_legal_speed: band,
        lift_off_from_kmh: check.lift_off_from_kmh,
        stop_strike_from_kmh: check.stop_strike_from_kmh,
        min_load_ratio: check
            .speeds
            .iter()
            .filter(|s| s.speed_kmh <= criteria.safety_limit_kmh() + 1e-9)
            .flat_map(|s| s.min_load_ratio)
            .fold(f64::INFINITY, f64::min),
        fails,
        wheels,
        crossings: None,
    }
}

/// The speeds over which the crossing speeds of the returned designs are found: from 5 km/h to
/// 20 km/h above the legal speed (or the fastest comfort speed), in steps of 2.5 km/h.
pub fn crossing_range(request: &DesignRequest) -> SpeedRange {
    let top = request
        .fleet
        .iter()
        .map(|m| request.member_criteria(m.role).legal_speed_kmh)
        .fold(request.criteria.legal_speed_kmh, f64::max);
    SpeedRange {
        from_kmh: 5.0,
        to_kmh: (top + 20.0).min(crate::model::scenario::MAX_SPEED_KMH),
        step_kmh: 2.5,
    }
}

fn margins(vehicles: &[MemberResult], criteria: &DesignCriteria) -> Margins {
    let limit = criteria.discomfort_limit_mps2;
    let comfort = vehicles
        .iter()
        .map(|v| (limit - v.peak_at_comfort_speed_mps2) / limit)
        .fold(f64::INFINITY, f64::min);
    let effect = vehicles
        .iter()
        .filter(|v| v.role == Role::Calmed)
        .map(|v| match criteria.legal_reaction {
            None => (v.peak_at_legal_speed_mps2 - limit) / limit,
            Some(reaction) => {
                let from = reaction.range_mps2().0;
                (v.mtvv_at_legal_speed_mps2 - from) / from
            }
        })
        .reduce(f64::min);
    let grip = vehicles
        .iter()
        .map(|v| v.min_load_ratio)
        .fold(f64::INFINITY, f64::min);
    Margins {
        comfort,
        effect,
        grip,
    }
}

/// True when `a` is at least as good as `b` in every margin and better in one.
fn dominates(a: &Margins, b: &Margins) -> bool {
    let pairs = [
        (a.comfort, b.comfort),
        (a.grip, b.grip),
        (a.effect.unwrap_or(0.0), b.effect.unwrap_or(0.0)),
    ];
    pairs.iter().all(|(x, y)| x >= y) && pairs.iter().any(|(x, y)| x > y)
}

/// Runs the search on every core, calling `on_check` after each vehicle × design (from any
/// thread). The request must be valid ([`DesignRequest::validate`] is called first).
pub fn design(request: &DesignRequest, on_check: &(dyn Fn() + Sync)) -> Result<DesignOutcome> {
    request.validate()?;
    let grid = request.grid();
    let candidates: Vec<(Vec<f64>, Bump, Lateral)> = grid
        .into_iter()
        .filter_map(|values| {
            request
                .bump_at(&values)
                .map(|(bump, lateral)| (values, bump, lateral))
        })
        .collect();
    let skipped = request.design_count() - candidates.len();
    let jobs: Vec<(usize, usize)> = (0..candidates.len())
        .flat_map(|d| (0..request.fleet.len()).map(move |m| (d, m)))
        .collect();
    let results =
        jobs.par_iter()
            .map_init(Simulators::new, |simulators, &(d, m)| {
                let member = &request.fleet[m];
                let mut criteria = request.member_criteria(member.role);
                // The scan is enough to judge; the crossing speeds of the designs on the Pareto
                // front are found below.
                criteria.crossing_tolerance_kmh = None;
                let (_, bump, lateral) = &candidates[d];
                let result = match request.full_scenario(member, bump.clone(), *lateral) {
                    None => check_scenario(
                        &mut simulators.half,
                        &request.scenario(member, bump.clone()),
                        &criteria,
                    )
                    .map(|c| member_result(member, &criteria, &c, None)),
                    Some(full) => full::check_full(&mut simulators.full, &full, &criteria, &|| {})
                        .map(|c| {
                            let wheels = wheel_results(&full, &criteria, &c);
                            member_result(member, &criteria, &c.check, Some(wheels))
                        }),
                };
                on_check();
                result
            })
            .collect::<Vec<_>>()
            .into_iter()
            .collect::<Result<Vec<_>>>()?;
    let fleet = request.fleet.len();
    let mut designs: Vec<DesignResult> = candidates
        .into_iter()
        .zip(results.chunks(fleet.max(1)))
        .map(|((values, bump, lateral), vehicles)| {
            let vehicles = vehicles.to_vec();
            DesignResult {
                bump,
                lateral,
                values,
                feasible: vehicles.iter().all(|v| v.fails.is_empty()),
                margins: margins(&vehicles, &request.criteria),
                pareto: false,
                vehicles,
            }
        })
        .collect();
    let feasible: Vec<usize> = (0..designs.len())
        .filter(|&i| designs[i].feasible)
        .collect();
    for &i in &feasible {
        let dominated = feasible
            .iter()
            .any(|&j| j != i && dominates(&designs[j].margins, &designs[i].margins));
        designs[i].pareto = !dominated;
    }
    // The crossing speeds of every vehicle over the designs on the Pareto front.
    let range = crossing_range(request);
    let refine: Vec<(usize, usize)> = (0..designs.len())
        .filter(|&d| designs[d].pareto)
        .flat_map(|d| (0..fleet).map(move |m| (d, m)))
        .collect();
    let tolerance_kmh = request
        .criteria
        .crossing_tolerance_kmh
        .unwrap_or(crossing::DEFAULT_TOLERANCE_KMH);
    let found = refine
        .par_iter()
        .map_init(Simulators::new, |simulators, &(d, m)| {
            let (member, design) = (&request.fleet[m], &designs[d]);
            match request.full_scenario(member, design.bump.clone(), design.lateral) {
                None => crossing::crossing_speeds(
                    &mut simulators.half,
                    &request.scenario(member, design.bump.clone()),
                    request.criteria.lowpass_hz,
                    &range,
                    request.criteria.discomfort_limit_mps2,
                    tolerance_kmh,
                    &mut || {},
                ),
                Some(full) => full::crossing_speeds_full(
                    &mut simulators.full,
                    &full,
                    request.criteria.lowpass_hz,
                    &range,
                    request.criteria.discomfort_limit_mps2,
                    tolerance_kmh,
                ),
            }
        })
        .collect::<Vec<_>>();
    for (&(d, m), crossings) in refine.iter().zip(found) {
        designs[d].vehicles[m].crossings = Some(crossings?);
    }
    let straddle = request.fleet.iter().any(|m| m.straddle);
    let blockers: Vec<Blocker> = Criterion::ALL
        .into_iter()
        .chain(straddle.then_some(Criterion::Straddle))
        .map(|criterion| {
            let designs_meeting = designs
                .iter()
                .filter(|d| d.vehicles.iter().all(|v| !v.fails.contains(&criterion)))
                .count();
            let always_failed_by = request
                .fleet
                .iter()
                .enumerate()
                .filter(|(m, _)| {
                    !designs.is_empty()
                        && designs
                            .iter()
                            .all(|d| d.vehicles[*m].fails.contains(&criterion))
                })
                .map(|(_, member)| member.vehicle.name.clone())
                .collect();
            Blocker {
                criterion,
                designs_meeting,
                always_failed_by,
            }
        })
        .collect();
    let recommended = feasible.iter().copied().max_by(|&a, &b| {
        designs[a]
            .margins
            .smallest()
            .total_cmp(&designs[b].margins.smallest())
            // On a tie the lower bump wins: max_by keeps the last maximum, so compare reversed.
            .then(
                designs[b]
                    .bump
                    .height_m()
                    .total_cmp(&designs[a].bump.height_m()),
            )
    });
    let reason = match recommended {
        Some(i) => recommendation_reason(request, &designs[i], feasible.len()),
        None => infeasible_reason(request, &designs, &blockers, skipped),
    };
    Ok(DesignOutcome {
        free: request.free.clone(),
        designs,
        skipped,
        recommended,
        reason,
        blockers,
    })
}

fn pct(fraction: f64) -> String {
    format!("{:.0} %", fraction * 100.0)
}

fn recommendation_reason(request: &DesignRequest, d: &DesignResult, feasible: usize) -> String {
    let worst_comfort = d
        .vehicles
        .iter()
        .max_by(|a, b| {
            a.peak_at_comfort_speed_mps2
                .total_cmp(&b.peak_at_comfort_speed_mps2)
        })
        .expect("a fleet has a vehicle");
    let mut parts = vec![format!(
        "of {feasible} feasible designs, its smallest margin is the largest: every vehicle \
         {} below the discomfort limit at its comfort speed (least: {} at {} km/h)",
        pct(d.margins.comfort),
        worst_comfort.vehicle,
        num(worst_comfort.comfort_speed_kmh)
    )];
    if let Some(effect) = d.margins.effect {
        let calmed = d.vehicles.iter().filter(|v| v.role == Role::Calmed);
        let legal = num(request.criteria.legal_speed_kmh);
        parts.push(match request.criteria.legal_reaction {
            None => format!(
                "calmed vehicles {} above it at {legal} km/h (least: {})",
                pct(effect),
                calmed
                    .min_by(|a, b| {
                        a.peak_at_legal_speed_mps2
                            .total_cmp(&b.peak_at_legal_speed_mps2)
                    })
                    .map_or("", |v| v.vehicle.as_str())
            ),
            Some(reaction) => format!(
                "calmed vehicles' MTVV at {legal} km/h {} above the start of \"{}\" ({} m/s²; least: {})",
                pct(effect),
                reaction.label(),
                num(reaction.range_mps2().0),
                calmed
                    .min_by(|a, b| {
                        a.mtvv_at_legal_speed_mps2
                            .total_cmp(&b.mtvv_at_legal_speed_mps2)
                    })
                    .map_or("", |v| v.vehicle.as_str())
            ),
        });
    }
    parts.push(format!(
        "tyre loads stay at {} of static or more",
        pct(d.margins.grip)
    ));
    if matches!(d.lateral, Lateral::Cushion { .. }) {
        let straddling: Vec<String> = d
            .vehicles
            .iter()
            .filter_map(|v| {
                let missed: Vec<&str> = v
                    .wheels
                    .iter()
                    .flatten()
                    .filter(|w| w.misses_bump())
                    .map(|w| w.wheel.short())
                    .collect();
                (!missed.is_empty())
                    .then(|| format!("{} {}", v.vehicle, missed.join("/").to_uppercase()))
            })
            .collect();
        parts.push(if straddling.is_empty() {
            "every wheel meets the cushion".to_string()
        } else {
            format!("straddling the cushion: {}", straddling.join(", "))
        });
    }
    parts.join("; ")
}

fn infeasible_reason(
    request: &DesignRequest,
    designs: &[DesignResult],
    blockers: &[Blocker],
    skipped: usize,
) -> String {
    if designs.is_empty() {
        return format!(
            "no design in the bounds is a valid {} bump ({skipped} combinations outside the shape's limits); widen the bounds",
            request.shape.name()
        );
    }
    let never: Vec<String> = blockers
        .iter()
        .filter(|b| b.designs_meeting == 0)
        .map(|b| {
            if b.always_failed_by.is_empty() {
                format!(
                    "{} (no design meets it for every vehicle)",
                    b.criterion.describe()
                )
            } else {
                format!(
                    "{} (failed by {} over every design)",
                    b.criterion.describe(),
                    b.always_failed_by.join(", ")
                )
            }
        })
        .collect();
    if !never.is_empty() {
        return format!("no design in the bounds can meet: {}", never.join("; "));
    }
    let met: Vec<String> = blockers
        .iter()
        .map(|b| format!("{} by {}", b.criterion.describe(), b.designs_meeting))
        .collect();
    format!(
        "each criterion is met by some design ({}), but no design meets them all; the criteria conflict within these bounds",
        met.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::bump::ProfileMode;
    use crate::model::scenario::Scenario;
    use crate::model::scenario::kmh_to_mps;
    use crate::presets;

    fn car(name: &str) -> Vehicle {
        presets::vehicle(name).expect("a preset")
    }

    fn flat_top_request(design: f64, fleet: Vec<Member>) -> DesignRequest {
        DesignRequest {
            shape: Shape::FlatTop,
            ramp_shape: RampShape::Straight,
            fixed: vec![(InputKey::PlateauLengthM, 4.0)],
            free: vec![
                FreeDimension {
                    key: InputKey::HeightM.into(),
                    min: 0.06,
                    max: 0.10,
                    steps: 3,
                },
                FreeDimension {
                    key: InputKey::RampLengthM.into(),
                    min: 0.5,
                    max: 3.0,
                    steps: 6,
                },
            ],
            fleet,
            criteria: DesignCriteria {
                speed_step_kmh: 5.0,
                ..DesignRequest::criteria_for(design)
            },
            template: template(),
            model: DesignModel::Half,
        }
    }

    fn template() -> Scenario {
        Scenario::new(car("C"), Bump::PAPER_EXAMPLE, ProfileMode::Exact, 30.0)
    }

    #[test]
    fn the_grid_covers_both_ends_and_varies_the_last_dimension_fastest() {
        let r = flat_top_request(30.0, vec![]);
        let grid = r.grid();
        assert_eq!(grid.len(), 18);
        assert_eq!(grid[0], vec![0.06, 0.5]);
        assert_eq!(grid[1], vec![0.06, 1.0]);
        assert_eq!(grid[17], vec![0.10, 3.0]);
    }

    #[test]
    fn every_feasible_design_passes_the_check_and_the_recommendation_is_the_best() {
        let fleet = ["A", "C", "D"]
            .iter()
            .map(|n| Member {
                vehicle: car(n),
                role: Role::Calmed,
                straddle: false,
            })
            .collect();
        let request = flat_top_request(30.0, fleet);
        let outcome = design(&request, &|| {}).unwrap();
        let feasible = outcome.feasible_ranked();
        assert!(!feasible.is_empty(), "{}", outcome.reason);
        let mut simulator = Simulator::new();
        for d in &feasible {
            for member in &request.fleet {
                let check = check_scenario(
                    &mut simulator,
                    &request.scenario(member, d.bump.clone()),
                    &request.criteria,
                )
                .unwrap();
                assert!(
                    check.passes(),
                    "{:?} fails for {}",
                    d.bump,
                    member.vehicle.name
                );
            }
        }
        let best = outcome.recommendation().unwrap();
        assert!(best.pareto);
        assert!(
            feasible
                .iter()
                .all(|d| d.margins.smallest() <= best.margins.smallest())
        );
        // Infeasible designs fail something, for some vehicle, that the check also fails.
        for d in outcome.designs.iter().filter(|d| !d.feasible) {
            let member = d.vehicles.iter().position(|v| !v.fails.is_empty()).unwrap();
            let check = check_scenario(
                &mut simulator,
                &request.scenario(&request.fleet[member], d.bump.clone()),
                &request.criteria,
            )
            .unwrap();
            assert!(!check.passes());
        }
    }

    #[test]
    fn an_impossible_request_names_the_criterion_and_the_vehicle() {
        // A fire engine that must cross a steep 10–12 cm table at 60 km/h comfortably: no
        // design in these bounds allows it, whatever the cars get.
        let mut request = flat_top_request(
            30.0,
            vec![
                Member {
                    vehicle: car("C"),
                    role: Role::Calmed,
                    straddle: false,
                },
                Member {
                    vehicle: car("E"),
                    role: Role::Emergency { response_kmh: 60.0 },
                    straddle: false,
                },
            ],
        );
        request.free = vec![
            FreeDimension {
                key: InputKey::HeightM.into(),
                min: 0.10,
                max: 0.12,
                steps: 2,
            },
            FreeDimension {
                key: InputKey::RampLengthM.into(),
                min: 0.3,
                max: 0.5,
                steps: 2,
            },
        ];
        let outcome = design(&request, &|| {}).unwrap();
        assert!(outcome.recommended.is_none());
        assert_eq!(outcome.blockers[0].criterion, Criterion::Comfort);
        assert_eq!(outcome.blockers[0].designs_meeting, 0);
        assert!(
            outcome.reason.starts_with("no design in the bounds can meet: comfortable at the comfort speed (failed by C, E over every design)"),
            "{}",
            outcome.reason
        );
    }

    #[test]
    fn an_emergency_vehicle_is_checked_at_its_response_speed() {
        let request = flat_top_request(
            30.0,
            vec![Member {
                vehicle: car("E"),
                role: Role::Emergency { response_kmh: 60.0 },
                straddle: false,
            }],
        );
        let criteria = request.member_criteria(request.fleet[0].role);
        assert_eq!(criteria.design_speed_kmh, 60.0);
        assert_eq!(criteria.legal_speed_kmh, 60.0);
        let outcome = design(&request, &|| {}).unwrap();
        // Its comfort is read at 60 km/h: the peak equals a run at 60 km/h.
        let d = &outcome.designs[0];
        let mut scenario = Scenario::new(car("E"), d.bump.clone(), ProfileMode::Exact, 60.0);
        scenario.speed_mps = kmh_to_mps(60.0);
        let response = Simulator::new().simulate(&scenario).unwrap();
        assert_eq!(
            d.vehicles[0].peak_at_comfort_speed_mps2,
            response.peaks.vertical_acceleration.value
        );
        assert!(d.margins.effect.is_none());
    }

    #[test]
    fn bad_requests_name_the_field() {
        let mut r = flat_top_request(30.0, vec![]);
        assert!(r.validate().unwrap_err().to_string().contains("fleet"));
        r.fleet.push(Member {
            vehicle: car("C"),
            role: Role::Calmed,
            straddle: false,
        });
        r.free[0].steps = 1;
        assert!(r.validate().unwrap_err().to_string().contains("height"));
        r.free[0].steps = 3;
        r.free[1].key = InputKey::PlateauLengthM.into();
        assert!(r.validate().unwrap_err().to_string().contains("twice"));
        r.free[1].key = InputKey::LengthM.into();
        assert!(
            r.validate()
                .unwrap_err()
                .to_string()
                .contains("no such dimension")
        );
        r.free[1] = FreeDimension {
            key: InputKey::RampLengthM.into(),
            min: 3.0,
            max: 1.0,
            steps: 3,
        };
        assert!(r.validate().unwrap_err().to_string().contains("backwards"));
    }

    #[test]
    fn shape_limits_are_skipped_not_errors() {
        // Circular: a 0.1 m chord cannot carry 0.2 m of height.
        let request = DesignRequest {
            shape: Shape::Circular,
            ramp_shape: RampShape::Straight,
            fixed: vec![(InputKey::LengthM, 0.1)],
            free: vec![FreeDimension {
                key: InputKey::HeightM.into(),
                min: 0.02,
                max: 0.2,
                steps: 4,
            }],
            fleet: vec![Member {
                vehicle: car("C"),
                role: Role::Calmed,
                straddle: false,
            }],
            criteria: DesignRequest::criteria_for(30.0),
            template: template(),
            model: DesignModel::Half,
        };
        let outcome = design(&request, &|| {}).unwrap();
        assert_eq!(outcome.designs.len() + outcome.skipped, 4);
        assert!(outcome.skipped >= 2);
    }
}
