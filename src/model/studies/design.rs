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
use crate::model::road::bump::Bump;
use crate::model::road::flat_top::RampShape;
use crate::model::road::inputs::{InputKey, InputValue, Shape};
use crate::model::scenario::{Scenario, check_speed_kmh};
use crate::model::simulate::Simulator;
use crate::model::studies::check::{DesignCriteria, SafetySpeed, VehicleCheck, check_scenario};
use crate::model::studies::crossing::{self, CrossingSpeeds, SpeedRange};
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
}

/// One dimension the search varies: `steps` values evenly from `min` to `max` inclusive.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FreeDimension {
    /// The bump input varied (a length in metres).
    pub key: InputKey,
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
    /// The speeds at which each criterion first fails, bisected to 0.1 km/h over
    /// [`crossing_range`]; for the designs on the Pareto front only (`None` for the others).
    /// Reports write it in the form `check` does.
    #[serde(skip)]
    pub crossings: Option<CrossingSpeeds>,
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
    /// The free dimensions' values, in the request's order (m).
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
    /// Per criterion, how many designs meet it (all four listed even when feasible).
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
        for (i, dim) in self.free.iter().enumerate() {
            let input = self.shape.input(dim.key).ok_or_else(|| {
                Error::input(
                    dim.key.as_str(),
                    format!("a {} bump has no such dimension", self.shape.name()),
                )
            })?;
            input.check_length(dim.min)?;
            input.check_length(dim.max)?;
            if dim.max < dim.min {
                return Err(Error::input(
                    input.field,
                    format!(
                        "the range {}..{} m runs backwards; give the smaller value first",
                        num(dim.min),
                        num(dim.max)
                    ),
                ));
            }
            if dim.steps == 0 || dim.steps > MAX_STEPS_PER_DIMENSION {
                return Err(Error::input(
                    input.field,
                    format!(
                        "{} steps; it must be 1 to {MAX_STEPS_PER_DIMENSION}",
                        dim.steps
                    ),
                ));
            }
            if dim.steps == 1 && dim.max > dim.min {
                return Err(Error::input(
                    input.field,
                    "a range needs at least 2 steps (or give one value)",
                ));
            }
            if self.free[..i].iter().any(|d| d.key == dim.key) || self.fixed_has(dim.key) {
                return Err(Error::input(
                    input.field,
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

    fn fixed_has(&self, key: InputKey) -> bool {
        self.fixed.iter().any(|(k, _)| *k == key)
    }

    /// The bump of one combination of free values, or `None` when the shape does not allow it
    /// (any other error is the request's and is returned).
    fn bump_at(&self, values: &[f64]) -> Option<Bump> {
        let mut inputs: Vec<(InputKey, InputValue)> = self
            .fixed
            .iter()
            .map(|(k, v)| (*k, InputValue::Length(*v)))
            .collect();
        inputs.extend(
            self.free
                .iter()
                .zip(values)
                .map(|(d, v)| (d.key, InputValue::Length(*v))),
        );
        if self.shape == Shape::FlatTop {
            inputs.push((
                InputKey::RampShape,
                InputValue::Choice(self.ramp_shape.name()),
            ));
        }
        Bump::from_inputs(self.shape, &inputs).ok()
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
            .find_map(|values| self.bump_at(values))
    }

    /// The combinations of the grid (valid bumps or not): what a front end uses, with
    /// [`DesignRequest::member_speeds_kmh`], to estimate the work before starting.
    pub fn design_count(&self) -> usize {
        self.free.iter().map(|d| d.steps).product()
    }
}

fn member_result(member: &Member, criteria: &DesignCriteria, check: &VehicleCheck) -> MemberResult {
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
    let candidates: Vec<(Vec<f64>, Bump)> = grid
        .into_iter()
        .filter_map(|values| request.bump_at(&values).map(|b| (values, b)))
        .collect();
    let skipped = request.design_count() - candidates.len();
    let jobs: Vec<(usize, usize)> = (0..candidates.len())
        .flat_map(|d| (0..request.fleet.len()).map(move |m| (d, m)))
        .collect();
    let results = jobs
        .par_iter()
        .map_init(Simulator::new, |simulator, &(d, m)| {
            let member = &request.fleet[m];
            let mut criteria = request.member_criteria(member.role);
            // The scan is enough to judge; the crossing speeds of the designs on the Pareto
            // front are found below.
            criteria.crossing_tolerance_kmh = None;
            let check = check_scenario(
                simulator,
                &request.scenario(member, candidates[d].1.clone()),
                &criteria,
            );
            on_check();
            check.map(|c| member_result(member, &criteria, &c))
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
    let fleet = request.fleet.len();
    let mut designs: Vec<DesignResult> = candidates
        .into_iter()
        .zip(results.chunks(fleet.max(1)))
        .map(|((values, bump), vehicles)| {
            let vehicles = vehicles.to_vec();
            DesignResult {
                bump,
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
    let found = refine
        .par_iter()
        .map_init(Simulator::new, |simulator, &(d, m)| {
            crossing::crossing_speeds(
                simulator,
                &request.scenario(&request.fleet[m], designs[d].bump.clone()),
                request.criteria.lowpass_hz,
                &range,
                request.criteria.discomfort_limit_mps2,
                request
                    .criteria
                    .crossing_tolerance_kmh
                    .unwrap_or(crossing::DEFAULT_TOLERANCE_KMH),
                &mut || {},
            )
        })
        .collect::<Vec<_>>();
    for (&(d, m), crossings) in refine.iter().zip(found) {
        designs[d].vehicles[m].crossings = Some(crossings?);
    }
    let blockers: Vec<Blocker> = Criterion::ALL
        .into_iter()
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
                    key: InputKey::HeightM,
                    min: 0.06,
                    max: 0.10,
                    steps: 3,
                },
                FreeDimension {
                    key: InputKey::RampLengthM,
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
                },
                Member {
                    vehicle: car("E"),
                    role: Role::Emergency { response_kmh: 60.0 },
                },
            ],
        );
        request.free = vec![
            FreeDimension {
                key: InputKey::HeightM,
                min: 0.10,
                max: 0.12,
                steps: 2,
            },
            FreeDimension {
                key: InputKey::RampLengthM,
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
        });
        r.free[0].steps = 1;
        assert!(r.validate().unwrap_err().to_string().contains("height"));
        r.free[0].steps = 3;
        r.free[1].key = InputKey::PlateauLengthM;
        assert!(r.validate().unwrap_err().to_string().contains("twice"));
        r.free[1].key = InputKey::LengthM;
        assert!(
            r.validate()
                .unwrap_err()
                .to_string()
                .contains("no such dimension")
        );
        r.free[1] = FreeDimension {
            key: InputKey::RampLengthM,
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
                key: InputKey::HeightM,
                min: 0.02,
                max: 0.2,
                steps: 4,
            }],
            fleet: vec![Member {
                vehicle: car("C"),
                role: Role::Calmed,
            }],
            criteria: DesignRequest::criteria_for(30.0),
            template: template(),
        };
        let outcome = design(&request, &|| {}).unwrap();
        assert_eq!(outcome.designs.len() + outcome.skipped, 4);
        assert!(outcome.skipped >= 2);
    }
}
