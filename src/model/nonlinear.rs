//! The half-car with the non-linear suspension of [`crate::model::suspension`]: elastic
//! progressive stops, asymmetric or tabulated dampers, tabulated springs and tyres.
//!
//! # Equations
//!
//! The coordinates, signs and outputs are those of the linear model
//! ([`crate::model::halfcar`]); only the forces change. With the compression
//! `s = z_u − (z_s + a·θ)` of an axle (`a = −l_f` front, `+l_r` rear) and its rate `ṡ`, the
//! suspension pushes body and wheel apart with
//!
//! `P = ΔF_spring(s) + F_damper(ṡ) + F_bump(s − T_b) − F_rebound(−s − T_r)`
//!
//! and the tyre pushes the wheel up with `F_tyre = F₀ + ΔF_tyre(z_r − z_u)`, clipped at 0 with
//! the unilateral tyre (then the wheel flies). The stops touch after the travels `T_b`,
//! `T_r`. Then `m_s·z̈_s = P_f + P_r`, `J·θ̈ = l_f·P_f − … = −l_f·P_f + l_r·P_r`,
//! `m_u·z̈_u = −P + F_tyre − F₀`. With every element linear and no stop touched this is
//! exactly `M q̈ + C q̇ + K q = F u` of the paper.
//!
//! # Integration, and why this way
//!
//! The forces are smooth within *regions* and have kinks (or, for a damper table, changes of
//! slope) between them: a table's breakpoints, a stop's first touch, a damper's change of
//! direction (its compression and rebound coefficients differ), a tyre leaving the road. Inside
//! a stop the force is a power law `k·δ₀·(δ/δ₀)ⁿ`, which is not piecewise linear, so the exact
//! per-state exponentials of the unilateral tyre (`model::contact`) do not extend to
//! it. bumpsim therefore integrates with an embedded Runge–Kutta pair of orders 5 and 4
//! (Dormand–Prince, with its continuous extension), with *region locking*: during a step every
//! element keeps the formula of the region it started in (extended smoothly past its bounds),
//! so the right-hand side the step sees is smooth and the error estimate is honest. When an
//! element's argument leaves its region during a step, the crossing is located on the
//! continuous extension (regula falsi, Illinois variant), the step is retaken to just past it,
//! and the element switches region. High order is kept across every kink, and the error is
//! controlled everywhere (relative tolerance [`RELATIVE_TOLERANCE`]). The road is read linearly
//! between its samples, as in the linear model, and no step crosses a sample time, so the
//! outputs fall on the same sample times. Energies are integrated as extra (quadrature) states
//! of the same steps.
//!
//! Most of a run needs none of that: where no stop pushes and every element's formula in its
//! region is a line (the springs, the tyres, a damper on one side of its direction change and
//! its knee, a wheel in the air), the motion is a linear system `ẋ = A·x + B·[z_rf, z_rr, 1]`
//! and each sample interval is stepped *exactly*, with that region's first-order-hold
//! exponential as in the linear model ([`FohStep`]). The step is kept when every element's
//! argument stays inside its region over the interval: at its end, and on the cubic Hermite
//! interpolant through both ends' values and rates (its extrema checked), up to the crossing
//! tolerance. Where an element leaves its region in the interval (a damper reversing or
//! passing its knee, a table's breakpoint, a tyre leaving the road, a stop touched), the
//! crossing is located on the region's exact flow, summed as its Taylor series from the
//! interval's start (`Flow`; each argument is then a scalar series, and the crossing its
//! root, by regula falsi), the run moves there exactly, the element switches, and the interval
//! goes on from there on the new region's flow. Only where a stop pushes (a power law) does the
//! Dormand–Prince pair above integrate, from the touch on. A breakpoint between two equal lines (a linear
//! table's points, the damper's direction change when its coefficients are equal) is no kink:
//! the element changes segment within the exact step. The damper's energy in an exact step is
//! the 3-point Gauss–Legendre quadrature of `F·ṡ` on the same Hermite interpolant (the stops'
//! are 0 there). Each region's exponential is taken once per vehicle, region and time step and
//! kept in a per-thread cache ([`clear_region_cache`]), so a sweep, a study or the interface
//! pays for it once.
//!
//! On the flat road after the bump the exact steps are taken in blocks: the states and
//! accelerations of up to 32 samples are one lifted product per region (as the linear model's
//! free motion), each interval of the block is checked as the single exact step checks it,
//! and the block ends before the first interval that fails, which then goes to the single
//! exact step or the Dormand–Prince pair: a region change is never stepped over.
//!
//! The tolerance is tight enough that a run with stops agrees with an independent fine-step
//! RK4 to 10⁻⁶ of the peak (a test; about 4·10⁻⁹ in it), and with every element linear the run
//! is the linear model's exact step in every interval, equal to it to about 10⁻¹³ (a test asks
//! for 10⁻⁹).

use std::cell::{OnceCell, RefCell};
use std::collections::HashMap;
use std::rc::Rc;

use nalgebra::SMatrix;

use crate::model::contact::{ContactChange, ContactEvent, TyreContact, Wheel};
use crate::model::discretization::{FREE_BLOCK, FohStep, accumulate};
use crate::model::forces::{AxleForces, Span, SuspensionForces};
use crate::model::halfcar::{StateMatrix, TRACKED};
use crate::model::suspension::{self, AxleSuspension, STOP_REFERENCE_M, Stop, Suspension, Table};
use crate::model::vehicle::{Axle, GRAVITY_MPS2, StaticLoads, Vehicle};

pub(crate) mod corner;
pub(crate) mod dopri;
pub(crate) mod flow;
pub(crate) mod illinois;

/// Mechanical states `[z_s, θ, z_uf, z_ur, ż_s, θ̇, ż_uf, ż_ur]`.
const N: usize = 8;
/// Quadratures per axle: bump absorbed, bump net, rebound absorbed, rebound net, damper.
const Q_AXLE: usize = 5;
/// Every integrated component.
const DIM: usize = N + 2 * Q_AXLE;
type Vector = [f64; DIM];

/// Elements per axle, in the order of [`Kind`].
const PER_AXLE: usize = 5;
const ELEMENTS: usize = 2 * PER_AXLE;

#[derive(Debug, Clone, Copy)]
enum Kind {
    Spring = 0,
    Damper = 1,
    Bump = 2,
    Rebound = 3,
    Tyre = 4,
}

/// Relative tolerance of the error control.
pub const RELATIVE_TOLERANCE: f64 = 1e-10;
/// Absolute tolerance on displacements (m, rad) and on velocities (m/s, rad/s).
const ABSOLUTE_TOLERANCE: [f64; 2] = [1e-12, 1e-11];
/// How far past a region boundary an element's argument may be before it counts as crossed
/// (m for deflections, m/s for the damper's velocity).
const CROSSING_TOLERANCE: f64 = 1e-11;
/// Most iterations locating a crossing on the continuous extension.
const LOCATE_ITERATIONS: usize = 60;
/// The smallest bracket of a located crossing, as a share of the step.
const LOCATE_BRACKET: f64 = 1.0 / (1u64 << 45) as f64;
/// Most steps (accepted or not) in one sample interval before the run is refused.
const MAX_STEPS_PER_SAMPLE: usize = 10_000;
/// Most steps (accepted or not) in a whole run: this many per sample on average, plus
/// [`STEP_ALLOWANCE`]. An explicit integrator needs steps below about 3/ω of the fastest motion;
/// inside the parameter bounds that can be microseconds (a 1 kg wheel with 10⁶ N·s/m of
/// damping), and such a run is refused rather than left to take hours.
const MAX_STEPS_PER_SAMPLE_ON_AVERAGE: usize = 20;
/// See [`MAX_STEPS_PER_SAMPLE_ON_AVERAGE`].
const STEP_ALLOWANCE: usize = 100_000;

/// A force curve of one argument, smooth within each of its regions.
#[derive(Debug, Clone, PartialEq)]
enum Curve {
    /// Piecewise linear: per segment slope and intercept.
    Table {
        table: Table,
        lines: Vec<(f64, f64)>,
    },
    /// `0` below 0, `k·δ₀·(δ/δ₀)ⁿ` above (two regions), extended oddly below 0.
    Power {
        stiffness: f64,
        exponent: f64,
        /// `2·n` where that is a whole number up to [`MAX_HALVES`]: the power is then formed
        /// by products (and one square root for a half-integer `n`) rather than `powf`.
        halves: Option<u32>,
    },
}

impl Curve {
    fn table(table: Table) -> Curve {
        let lines = (0..table.segments()).map(|s| table.line_of(s)).collect();
        Curve::Table { table, lines }
    }

    fn segment(&self, x: f64) -> usize {
        match self {
            Curve::Table { table, .. } => table.segment(x),
            Curve::Power { .. } => usize::from(x >= 0.0),
        }
    }

    fn segments(&self) -> usize {
        match self {
            Curve::Table { table, .. } => table.segments(),
            Curve::Power { .. } => 2,
        }
    }

    fn bounds(&self, segment: usize) -> (f64, f64) {
        match self {
            Curve::Table { table, .. } => table.bounds(segment),
            Curve::Power { .. } if segment == 0 => (f64::NEG_INFINITY, 0.0),
            Curve::Power { .. } => (0.0, f64::INFINITY),
        }
    }

    /// The segment's line `(slope, intercept)` where the curve is linear there.
    fn line(&self, segment: usize) -> Option<(f64, f64)> {
        match self {
            Curve::Table { lines, .. } => Some(lines[segment]),
            Curve::Power { .. } if segment == 0 => Some((0.0, 0.0)),
            Curve::Power { .. } => None,
        }
    }

    /// Per segment, the bounds of the run of neighbouring segments that share its formula
    /// (a breakpoint between equal lines is no kink), and that run's number.
    fn groups(&self) -> Vec<Group> {
        let n = self.segments();
        let mut groups: Vec<Group> = Vec::with_capacity(n);
        for segment in 0..n {
            let same = segment > 0
                && self.line(segment).is_some()
                && self.line(segment) == self.line(segment - 1);
            if same {
                let id = groups[segment - 1].id;
                groups.push(Group {
                    id,
                    bounds: groups[segment - 1].bounds,
                });
                let hi = self.bounds(segment).1;
                for g in groups.iter_mut().filter(|g| g.id == id) {
                    g.bounds.1 = hi;
                }
            } else {
                let id = groups.last().map_or(0, |g| g.id + 1);
                groups.push(Group {
                    id,
                    bounds: self.bounds(segment),
                });
            }
        }
        groups
    }

    #[inline]
    fn eval(&self, x: f64, segment: usize) -> f64 {
        match self {
            Curve::Table { lines, .. } => {
                let (s, c) = lines[segment];
                s * x + c
            }
            Curve::Power { .. } if segment == 0 => 0.0,
            Curve::Power {
                stiffness,
                exponent,
                halves,
            } => {
                let r = x / STOP_REFERENCE_M;
                let a = r.abs();
                let power = match halves {
                    Some(m) => power_of_halves(a, *m),
                    None => a.powf(*exponent),
                };
                stiffness * STOP_REFERENCE_M * r.signum() * power
            }
        }
    }
}

/// The largest `2·n` of a stop's exponent `n` formed by products ([`power_of_halves`]).
const MAX_HALVES: u32 = 10;

/// `2·n` when the exponent `n` is a whole or half number from 1/2 to [`MAX_HALVES`]/2.
fn halves_of(exponent: f64) -> Option<u32> {
    let m = 2.0 * exponent;
    (m.fract() == 0.0 && m >= 1.0 && m <= f64::from(MAX_HALVES)).then_some(m as u32)
}

/// `a^(m/2)` for `a ≥ 0` by products and, for odd `m`, one square root: within a few units in
/// the last place of `powf`, several times cheaper in the stops' force.
#[inline]
fn power_of_halves(a: f64, m: u32) -> f64 {
    let mut p = if m % 2 == 1 { a.sqrt() } else { 1.0 };
    for _ in 0..m / 2 {
        p *= a;
    }
    p
}

/// A run of neighbouring segments of a curve with one formula.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Group {
    id: usize,
    bounds: (f64, f64),
}

/// One axle's elements, built from the vehicle and its `[suspension]` section.
#[derive(Debug, Clone, PartialEq)]
struct AxleModel {
    curves: [Curve; PER_AXLE],
    /// Per element and segment, its group of equal formulas ([`Curve::groups`]).
    groups: [Vec<Group>; PER_AXLE],
    bump_travel_m: f64,
    rebound_travel_m: f64,
    bump_damping: f64,
    rebound_damping: f64,
    unsprung_mass_kg: f64,
    /// Pitch lever of the axle's body point: `−l_f` front, `+l_r` rear.
    arm_m: f64,
    static_load_n: f64,
    /// With the unilateral tyre, the tyre's region 0 is the wheel off the road.
    unilateral: bool,
    strike_force_n: f64,
}

fn stop_curve(stop: &Stop) -> Curve {
    match (&stop.table, stop.stiffness_n_per_m) {
        (Some(points), _) => {
            let mut table = Table::from_points(points);
            table.left_slope = 0.0;
            Curve::table(table)
        }
        (None, stiffness) => Curve::Power {
            stiffness: stiffness.unwrap_or(0.0),
            exponent: stop.exponent,
            halves: halves_of(stop.exponent),
        },
    }
}

impl AxleModel {
    fn new(
        axle: &Axle,
        part: &AxleSuspension,
        arm_m: f64,
        static_load_n: f64,
        static_sprung_n: f64,
        contact: TyreContact,
    ) -> AxleModel {
        let spring = part.spring.as_ref().map_or_else(
            || Table::line(axle.suspension_stiffness_n_per_m),
            |s| Table::from_points(&s.table).relative(),
        );
        let damper = match &part.damper {
            None => Table::line(axle.damping_ns_per_m),
            Some(d) => match &d.table {
                Some(points) => Table::from_points(points),
                None => {
                    let c = d.compression_ns_per_m.unwrap_or(axle.damping_ns_per_m);
                    let r = d.rebound_ns_per_m.unwrap_or(axle.damping_ns_per_m);
                    match d.knee_mps {
                        None => Table {
                            x: vec![0.0],
                            y: vec![0.0],
                            left_slope: r,
                            right_slope: c,
                        },
                        Some(knee) => Table {
                            x: vec![-knee, 0.0, knee],
                            y: vec![-r * knee, 0.0, c * knee],
                            left_slope: d.rebound_high_ns_per_m.unwrap_or(r),
                            right_slope: d.compression_high_ns_per_m.unwrap_or(c),
                        },
                    }
                }
            },
        }
        // The stops' energy integrands change form where the motion reverses.
        .with_breakpoint(0.0);
        let mut tyre = part.tyre.as_ref().map_or_else(
            || Table::line(axle.tyre_stiffness_n_per_m),
            |t| Table::from_points(&t.table).relative(),
        );
        let unilateral = contact == TyreContact::Unilateral;
        if unilateral {
            tyre = with_lift_off(tyre, static_load_n);
        }
        let default_stop = suspension::default_stop(axle.suspension_stiffness_n_per_m);
        let bump = part.bump_stop.as_ref().unwrap_or(&default_stop);
        let rebound = part.rebound_stop.as_ref().unwrap_or(&default_stop);
        let curves = [
            Curve::table(spring),
            Curve::table(damper),
            stop_curve(bump),
            stop_curve(rebound),
            Curve::table(tyre),
        ];
        AxleModel {
            groups: std::array::from_fn(|k| curves[k].groups()),
            curves,
            bump_travel_m: axle.bump_travel_m,
            rebound_travel_m: axle.rebound_travel_m,
            bump_damping: bump.damping_s_per_m,
            rebound_damping: rebound.damping_s_per_m,
            unsprung_mass_kg: axle.unsprung_mass_kg,
            arm_m,
            static_load_n,
            unilateral,
            strike_force_n: part
                .strike_force_n
                .unwrap_or_else(|| suspension::default_strike_force_n(static_sprung_n)),
        }
    }
}

/// The tyre's load change with a region below the compression where the load reaches 0: there
/// the wheel is off the road and the change is `−F₀`.
fn with_lift_off(tyre: Table, static_load_n: f64) -> Table {
    // The compression where F₀ + ΔF = 0, on the (non-decreasing) table.
    let target = -static_load_n;
    let mut at = None;
    for segment in 0..tyre.segments() {
        let (s, c) = tyre.line_of(segment);
        if s <= 0.0 {
            continue;
        }
        let x = (target - c) / s;
        let (lo, hi) = tyre.bounds(segment);
        if x >= lo && x < hi {
            at = Some(x);
            break;
        }
    }
    let Some(at) = at else {
        // The table never falls to −F₀: the tyre never unloads fully.
        return tyre;
    };
    let mut x = vec![at];
    let mut y = vec![target];
    for (&bx, &by) in tyre.x.iter().zip(&tyre.y) {
        if bx > at {
            x.push(bx);
            y.push(by);
        }
    }
    Table {
        x,
        y,
        left_slope: 0.0,
        right_slope: tyre.right_slope,
    }
}

/// The half-car with the non-linear suspension, ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct Nonlinear {
    axles: [AxleModel; 2],
    sprung_mass_kg: f64,
    pitch_inertia_kgm2: f64,
}

/// Forces of one axle (in the full vehicle, of one wheel) at one instant.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct AxleState {
    /// Suspension force pushing body and wheel apart (N; in the full vehicle the anti-roll
    /// bar's share included).
    pub(crate) push: f64,
    /// Tyre load change from static (N).
    pub(crate) tyre: f64,
    /// The bump stop's force (N).
    pub(crate) bump: f64,
    /// The rebound stop's force (N).
    pub(crate) rebound: f64,
    /// The damper's force (N, positive in compression).
    pub(crate) damper: f64,
    /// The compression's rate (m/s).
    pub(crate) velocity: f64,
    /// How far the compression is past the bump stop's travel (m; negative short of it).
    pub(crate) bump_deflection: f64,
    /// How far the extension is past the rebound stop's travel (m).
    pub(crate) rebound_deflection: f64,
}

/// The road under both wheels (m).
type Road = [f64; 2];

/// Where a run stands.
struct Run {
    t: f64,
    x: Vector,
    k1: Vector,
    forces: [AxleState; 2],
    locked: [usize; ELEMENTS],
    h: f64,
    steps: usize,
    /// Steps tried, accepted or not, and how many the run may try.
    tried: usize,
    budget: usize,
    switches: usize,
    touching: [[Option<f64>; 2]; 2],
    /// Finished contacts: axle, stop (0 bump, 1 rebound), when.
    touched: Vec<(usize, usize, Span)>,
    work: NonlinearWork,
}

/// The work of one non-linear run by kind ([`Nonlinear::run_counted`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NonlinearWork {
    /// Sample intervals stepped by one region's exponential, one at a time.
    pub exact_steps: usize,
    /// Blocks of free motion after the bump.
    pub free_blocks: usize,
    /// Sample intervals the blocks of free motion covered.
    pub free_block_samples: usize,
    /// Sample intervals in which an element left its linear region, stepped on the region's
    /// exact flow.
    pub flow_intervals: usize,
    /// Crossings located on a region's exact flow.
    pub flow_crossings: usize,
    /// Sample intervals (or their rest after a crossing located on the exact flow) integrated
    /// by the Dormand–Prince pair.
    pub integrated_intervals: usize,
    /// The Dormand–Prince pair's accepted steps.
    pub integrator_steps: usize,
}

impl Nonlinear {
    /// The model of a vehicle (assumed valid, its section too) with a tyre model.
    pub fn new(vehicle: &Vehicle, contact: TyreContact) -> Nonlinear {
        let default = Suspension::default();
        let section = vehicle.suspension.as_ref().unwrap_or(&default);
        let loads = StaticLoads::of(vehicle);
        let w_f = vehicle.front_weight_fraction;
        let sprung_n = [
            w_f * vehicle.sprung_mass_kg * GRAVITY_MPS2,
            (1.0 - w_f) * vehicle.sprung_mass_kg * GRAVITY_MPS2,
        ];
        Nonlinear {
            axles: [
                AxleModel::new(
                    &vehicle.front,
                    &section.front,
                    -vehicle.cg_to_front_axle_m(),
                    loads.front_n,
                    sprung_n[0],
                    contact,
                ),
                AxleModel::new(
                    &vehicle.rear,
                    &section.rear,
                    vehicle.cg_to_rear_axle_m(),
                    loads.rear_n,
                    sprung_n[1],
                    contact,
                ),
            ],
            sprung_mass_kg: vehicle.sprung_mass_kg,
            pitch_inertia_kgm2: vehicle.pitch_inertia_kgm2,
        }
    }

    /// Every element's argument: per axle compression, its rate, the two stop deflections and
    /// the tyre compression.
    #[inline]
    fn arguments(&self, x: &Vector, road: Road) -> [f64; ELEMENTS] {
        let mut args = [0.0; ELEMENTS];
        for (i, a) in self.axles.iter().enumerate() {
            let s = x[2 + i] - x[0] - a.arm_m * x[1];
            let v = x[6 + i] - x[4] - a.arm_m * x[5];
            let e = &mut args[i * PER_AXLE..(i + 1) * PER_AXLE];
            e[Kind::Spring as usize] = s;
            e[Kind::Damper as usize] = v;
            e[Kind::Bump as usize] = s - a.bump_travel_m;
            e[Kind::Rebound as usize] = -s - a.rebound_travel_m;
            e[Kind::Tyre as usize] = road[i] - x[2 + i];
        }
        args
    }

    /// The regions every element is in.
    fn regions(&self, x: &Vector, road: Road) -> [usize; ELEMENTS] {
        let args = self.arguments(x, road);
        let mut regions = [0; ELEMENTS];
        for (e, region) in regions.iter_mut().enumerate() {
            *region = self.curve(e).segment(args[e]);
        }
        regions
    }

    fn curve(&self, element: usize) -> &Curve {
        &self.axles[element / PER_AXLE].curves[element % PER_AXLE]
    }

    /// The derivative of the state, with every element in its locked region.
    #[inline]
    fn derivative(
        &self,
        x: &Vector,
        road: Road,
        locked: &[usize; ELEMENTS],
    ) -> (Vector, [AxleState; 2]) {
        let args = self.arguments(x, road);
        let mut forces = [AxleState::default(); 2];
        for (i, a) in self.axles.iter().enumerate() {
            let e = &args[i * PER_AXLE..(i + 1) * PER_AXLE];
            let r = &locked[i * PER_AXLE..(i + 1) * PER_AXLE];
            let v = e[Kind::Damper as usize];
            let stop = |kind: Kind, damping: f64, rate: f64| {
                let k = kind as usize;
                let elastic = a.curves[k].eval(e[k], r[k]);
                (elastic * (1.0 + damping * rate)).max(0.0)
            };
            let bump = stop(Kind::Bump, a.bump_damping, v);
            let rebound = stop(Kind::Rebound, a.rebound_damping, -v);
            let damper = a.curves[1].eval(v, r[1]);
            let spring = a.curves[0].eval(e[0], r[0]);
            forces[i] = AxleState {
                push: spring + damper + bump - rebound,
                tyre: a.curves[4].eval(e[4], r[4]),
                bump,
                rebound,
                damper,
                velocity: v,
                bump_deflection: e[Kind::Bump as usize],
                rebound_deflection: e[Kind::Rebound as usize],
            };
        }
        let (pf, pr) = (forces[0].push, forces[1].push);
        let (af, ar) = (&self.axles[0], &self.axles[1]);
        let mut d = [0.0; DIM];
        d[..4].copy_from_slice(&x[4..8]);
        d[4] = (pf + pr) / self.sprung_mass_kg;
        // The body point of an axle moves z_s + arm·θ, so its force has moment arm·P.
        d[5] = (af.arm_m * pf + ar.arm_m * pr) / self.pitch_inertia_kgm2;
        d[6] = (forces[0].tyre - pf) / af.unsprung_mass_kg;
        d[7] = (forces[1].tyre - pr) / ar.unsprung_mass_kg;
        for (i, f) in forces.iter().enumerate() {
            let q = N + i * Q_AXLE;
            let (pb, prb) = (f.bump * f.velocity, -f.rebound * f.velocity);
            d[q] = pb.max(0.0);
            d[q + 1] = pb;
            d[q + 2] = prb.max(0.0);
            d[q + 3] = prb;
            d[q + 4] = f.damper * f.velocity;
        }
        (d, forces)
    }

    /// Runs from rest over the sampled road (sample times `t_s`, one road sample per wheel and
    /// time) and fills the tracked series (as the linear model), the contact switches and the
    /// suspension forces.
    pub fn run_into(
        &self,
        t_s: &[f64],
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
        events: &mut Vec<ContactEvent>,
        record: &mut SuspensionForces,
    ) -> crate::error::Result<()> {
        self.run_counted(t_s, road_front, road_rear, outputs, events, record)
            .map(|_| ())
    }

    /// [`Nonlinear::run_into`], returning the work the run took by kind (counted, not timed,
    /// so that a test can hold it in place).
    pub fn run_counted(
        &self,
        t_s: &[f64],
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
        events: &mut Vec<ContactEvent>,
        record: &mut SuspensionForces,
    ) -> crate::error::Result<NonlinearWork> {
        assert!(
            road_front.len() == road_rear.len() && t_s.len() == road_front.len(),
            "one road sample per wheel and time"
        );
        let n = t_s.len();
        for series in outputs.iter_mut() {
            series.clear();
            series.reserve(n);
        }
        events.clear();
        *record = SuspensionForces::default();
        for (axle, model) in [&mut record.front, &mut record.rear]
            .into_iter()
            .zip(&self.axles)
        {
            for stop in [&mut axle.bump_stop, &mut axle.rebound_stop] {
                stop.strike_force_n = model.strike_force_n;
            }
            for series in [
                &mut axle.stop_force_n,
                &mut axle.damper_force_n,
                &mut axle.tyre_load_n,
            ] {
                series.reserve(n);
            }
        }
        let first_input = road_front
            .iter()
            .zip(road_rear)
            .position(|(&f, &r)| f != 0.0 || r != 0.0)
            .unwrap_or(n);
        let start = first_input.saturating_sub(1);
        let x = [0.0; DIM];
        let zero_road = [0.0; 2];
        let locked = self.regions(&x, zero_road);
        let (k1, forces) = self.derivative(&x, zero_road, &locked);
        let dt = t_s.get(1).map_or(1.0, |t1| t1 - t_s[0]);
        let mut run = Run {
            t: t_s.get(start).copied().unwrap_or(0.0),
            x,
            k1,
            forces,
            locked,
            h: dt,
            steps: 0,
            tried: 0,
            budget: MAX_STEPS_PER_SAMPLE_ON_AVERAGE * n + STEP_ALLOWANCE,
            switches: 0,
            touching: [[None; 2]; 2],
            touched: Vec::new(),
            work: NonlinearWork::default(),
        };
        // At rest before the road rises: the static forces.
        for &t in &t_s[..start] {
            self.push_sample(&run, outputs, record, t);
        }
        // After the last road sample that is not zero the road is flat under both wheels.
        let flat_from = road_front
            .iter()
            .zip(road_rear)
            .rposition(|(&f, &r)| f != 0.0 || r != 0.0)
            .map_or(0, |i| i + 1);
        let mut exact = ExactSteps::default();
        let mut k = start;
        // The free block ended before an interval that leaves its region: that interval goes
        // straight to the crossing search on the exact flow.
        let mut leaves = false;
        // A free block pushes its samples itself, the last one (where the run stands) too.
        let mut pushed = false;
        while k < n {
            if !pushed {
                self.push_sample(&run, outputs, record, t_s[k]);
            }
            pushed = false;
            if k + 1 == n {
                break;
            }
            if k >= flat_from && !leaves {
                let (advanced, ended) =
                    self.free_block(&mut run, &mut exact, dt, &t_s[k..], outputs, record);
                leaves = ended;
                if advanced > 0 {
                    k += advanced;
                    pushed = true;
                    continue;
                }
            }
            let (u0, u1) = if k >= flat_from {
                ([0.0; 2], [0.0; 2])
            } else {
                (
                    [road_front[k], road_rear[k]],
                    [road_front[k + 1], road_rear[k + 1]],
                )
            };
            let (t0, t1) = (t_s[k], t_s[k + 1]);
            let outcome = if leaves {
                Exact::Leaves
            } else {
                self.exact_interval(&mut run, &mut exact, dt, t0, t1, u0, u1)
            };
            leaves = false;
            match outcome {
                Exact::Stepped => {}
                Exact::Leaves => {
                    self.flow_interval(
                        &mut run,
                        &mut exact,
                        dt,
                        (t0, t1),
                        (u0, u1),
                        events,
                        record,
                    )?;
                }
                Exact::NotLinear => {
                    run.work.integrated_intervals += 1;
                    self.interval(&mut run, t0, t1, u0, u1, events, record)?;
                }
            }
            k += 1;
        }
        let end = t_s.last().copied().unwrap_or(0.0);
        for &(axle, which, span) in &run.touched {
            let axle = if axle == 0 {
                &mut record.front
            } else {
                &mut record.rear
            };
            let stop = if which == 0 {
                &mut axle.bump_stop
            } else {
                &mut axle.rebound_stop
            };
            stop.contacts.push(span);
        }
        for (axle, touching) in [&mut record.front, &mut record.rear]
            .into_iter()
            .zip(run.touching)
        {
            for (stop, since) in [&mut axle.bump_stop, &mut axle.rebound_stop]
                .into_iter()
                .zip(touching)
            {
                if let Some(start_s) = since {
                    stop.contacts.push(Span {
                        start_s,
                        end_s: end,
                    });
                }
                stop.contact_s = stop
                    .contacts
                    .iter()
                    .fold(0.0, |sum, s| sum + (s.end_s - s.start_s));
            }
        }
        for (i, axle) in [&mut record.front, &mut record.rear]
            .into_iter()
            .enumerate()
        {
            let q = N + i * Q_AXLE;
            axle.bump_stop.energy_absorbed_j = run.x[q];
            axle.bump_stop.energy_dissipated_j = run.x[q + 1];
            axle.rebound_stop.energy_absorbed_j = run.x[q + 2];
            axle.rebound_stop.energy_dissipated_j = run.x[q + 3];
            axle.damper.energy_dissipated_j = run.x[q + 4];
        }
        record.steps = run.steps;
        record.switches = run.switches;
        Ok(run.work)
    }

    fn push_sample(
        &self,
        run: &Run,
        outputs: &mut [Vec<f64>; TRACKED],
        record: &mut SuspensionForces,
        t: f64,
    ) {
        self.push_state(&run.x, run.k1[4], &run.forces, outputs, record, t);
    }

    /// Appends one sample: the tracked signals of state `x` (with the body's acceleration) and
    /// the forces.
    #[inline]
    fn push_state(
        &self,
        x: &[f64],
        body_acceleration: f64,
        forces: &[AxleState; 2],
        outputs: &mut [Vec<f64>; TRACKED],
        record: &mut SuspensionForces,
        t: f64,
    ) {
        let lf = -self.axles[0].arm_m;
        let lr = self.axles[1].arm_m;
        outputs[0].push(body_acceleration);
        outputs[1].push(x[1].to_degrees());
        outputs[2].push(x[2] - x[0] + lf * x[1]);
        outputs[3].push(x[3] - x[0] - lr * x[1]);
        outputs[4].push(x[0]);
        for (i, axle) in [&mut record.front, &mut record.rear]
            .into_iter()
            .enumerate()
        {
            let f = &forces[i];
            axle.stop_force_n.push(f.bump - f.rebound);
            axle.damper_force_n.push(f.damper);
            axle.tyre_load_n.push(self.axles[i].static_load_n + f.tyre);
            note_peaks(axle, f, t);
        }
    }

    /// Takes one accepted step from `run.t` of at most `max_h` (shorter where an element
    /// leaves its region: the step then ends just past the crossing and the element switches).
    /// `span` scales the tolerances on time.
    fn step(
        &self,
        run: &mut Run,
        max_h: f64,
        span: f64,
        road: &impl Fn(f64) -> Road,
        events: &mut Vec<ContactEvent>,
    ) -> crate::error::Result<()> {
        for _ in 0..MAX_STEPS_PER_SAMPLE {
            run.tried += 1;
            if run.tried > run.budget {
                return Err(crate::error::Error::numerical(format!(
                    "the non-linear suspension of this vehicle moves too fast for its integrator ({} steps by {:.4} s, steps of {} µs); its stiffest element (a stop, the tyre, or strong damping on a light wheel) needs a softer value, or use the linear suspension",
                    run.tried - 1,
                    run.t,
                    crate::error::num(run.h * 1e6)
                )));
            }
            let mut h = run.h.min(max_h);
            if max_h - h < 1e-9 * span {
                h = max_h;
            }
            let trial = self.trial(run, h, road);
            let err = error_norm((&run.x, &trial.x, &trial.err), N, RELATIVE_TOLERANCE, |i| {
                ABSOLUTE_TOLERANCE[i / 4]
            });
            if !err.is_finite() || err > 1.0 {
                let factor = if err.is_finite() {
                    (0.9 * err.powf(-0.2)).clamp(0.1, 0.9)
                } else {
                    0.1
                };
                run.h = h * factor;
                continue;
            }
            let grow = if err == 0.0 {
                5.0
            } else {
                (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
            };
            // A region left during the step?
            if let Some((element, sigma)) = self.first_crossing(run, &trial, h, road) {
                let hs = (sigma * h).max(1e-15 * span).min(h);
                let retaken;
                let cut = if hs < h {
                    retaken = self.trial(run, hs, road);
                    &retaken
                } else {
                    &trial
                };
                self.accept(run, cut, hs);
                let t_new = run.t;
                self.switch(run, element, road(t_new), events, t_new);
                let (k1, forces) = self.derivative(&run.x, road(t_new), &run.locked);
                run.k1 = k1;
                run.forces = forces;
                run.switches += 1;
                // Keep the step size the error control chose.
                run.h = h.max(hs);
            } else {
                self.accept(run, &trial, h);
                run.h = (h * grow).min(MAX_STEP_S);
            }
            return Ok(());
        }
        Err(crate::error::Error::numerical(format!(
            "the non-linear suspension's step fell below any useful size near {:.4} s; check the vehicle's suspension tables and stops",
            run.t
        )))
    }

    /// Advances over one sample interval from where the run stands (its start, or a crossing
    /// located on the exact flow within it) to its end, the road linear from `u0` at `t0` to
    /// `u1` at `t1`.
    #[allow(clippy::too_many_arguments)]
    fn interval(
        &self,
        run: &mut Run,
        t0: f64,
        t1: f64,
        u0: Road,
        u1: Road,
        events: &mut Vec<ContactEvent>,
        record: &mut SuspensionForces,
    ) -> crate::error::Result<()> {
        let span = t1 - t0;
        let rate = [(u1[0] - u0[0]) / span, (u1[1] - u0[1]) / span];
        let road = |t: f64| {
            let tau = t - t0;
            [u0[0] + rate[0] * tau, u0[1] + rate[1] * tau]
        };
        let mut steps = 0;
        while t1 - run.t > 1e-12 * span {
            steps += 1;
            if steps > MAX_STEPS_PER_SAMPLE {
                return Err(crate::error::Error::numerical(format!(
                    "the non-linear suspension needed more than {MAX_STEPS_PER_SAMPLE} steps between two samples near {t0:.4} s; check the vehicle's suspension tables and stops"
                )));
            }
            self.step(run, t1 - run.t, span, &road, events)?;
            note_all_peaks(record, &run.forces, run.t);
        }
        run.t = t1;
        Ok(())
    }

    fn accept(&self, run: &mut Run, trial: &Trial, h: f64) {
        run.x = trial.x;
        run.k1 = trial.k[6];
        run.forces = trial.forces;
        run.t += h;
        run.steps += 1;
        run.work.integrator_steps += 1;
    }

    /// Moves `element` into the region it has crossed into, recording a stop touch or release
    /// and a tyre leaving or regaining the road.
    fn switch(
        &self,
        run: &mut Run,
        element: usize,
        road: Road,
        events: &mut Vec<ContactEvent>,
        t: f64,
    ) {
        let args = self.arguments(&run.x, road);
        let curve = self.curve(element);
        let old = run.locked[element];
        let (lo, hi) = curve.bounds(old);
        let mut new = curve.segment(args[element]);
        if new == old {
            // The argument sits on the boundary (within the tolerance): cross the nearer one.
            let arg = args[element];
            new = if arg - lo < hi - arg {
                old.saturating_sub(1)
            } else {
                (old + 1).min(curve.segments() - 1)
            };
        }
        run.locked[element] = new;
        let (axle, kind) = (element / PER_AXLE, element % PER_AXLE);
        let wheel = Wheel::BOTH[axle];
        if kind == Kind::Tyre as usize && self.axles[axle].unilateral && (old == 0) != (new == 0) {
            events.push(ContactEvent {
                wheel,
                change: if new == 0 {
                    ContactChange::LiftOff
                } else {
                    ContactChange::Landing
                },
                time_s: t,
            });
        }
        if kind == Kind::Bump as usize || kind == Kind::Rebound as usize {
            let which = usize::from(kind == Kind::Rebound as usize);
            let slot = &mut run.touching[axle][which];
            match (old == 0, new == 0) {
                (true, false) => *slot = Some(t),
                (false, true) => {
                    if let Some(start_s) = slot.take() {
                        run.touched.push((axle, which, Span { start_s, end_s: t }));
                    }
                }
                _ => {}
            }
        }
    }
}

/// Longest step (s): short enough that a damper cannot reverse twice within one step unseen
/// (a wheel-hop period is 60–100 ms; crossings are checked at the quarter points).
const MAX_STEP_S: f64 = 0.01;

fn note_all_peaks(record: &mut SuspensionForces, forces: &[AxleState; 2], t: f64) {
    for (axle, f) in [&mut record.front, &mut record.rear]
        .into_iter()
        .zip(forces)
    {
        note_peaks(axle, f, t);
    }
}

/// One Dormand–Prince step, not yet accepted.
type Trial = dopri::Trial<DIM, [AxleState; 2]>;

use crate::model::nonlinear::dopri::error_norm;
use crate::model::nonlinear::flow::{Exact, MAX_FLOW_CROSSINGS};

impl Nonlinear {
    fn trial(&self, run: &Run, h: f64, road: &impl Fn(f64) -> Road) -> Trial {
        dopri::trial(&run.x, run.k1, run.t, h, |y: &Vector, tt: f64| {
            self.derivative(y, road(tt), &run.locked)
        })
    }

    /// The earliest element to leave its region during the step `trial` of length `h`, and
    /// the share of the step just past where it does.
    fn first_crossing(
        &self,
        run: &Run,
        trial: &Trial,
        h: f64,
        road: &impl Fn(f64) -> Road,
    ) -> Option<(usize, f64)> {
        dopri::first_crossing_in_step::<N, DIM, ELEMENTS, _>(
            (&run.x, run.t, h),
            trial,
            |x: &Vector, t: f64| self.arguments(x, road(t)),
            |args: &[f64; ELEMENTS], e: usize| {
                let (lo, hi) = self.curve(e).bounds(run.locked[e]);
                (args[e] - lo).min(hi - args[e])
            },
        )
    }
}

/// Inputs of a region's linear system: the road under each wheel and a constant 1 that
/// carries the intercepts of the elements' lines.
const REGION_INPUTS: usize = 3;
const REGION_AUGMENTED: usize = N + 2 * REGION_INPUTS;

/// The exact first-order-hold step of one region over one sample interval.
type RegionStep = FohStep<REGION_INPUTS>;

/// A region's step as the cache holds it: `None` when the region's exponential cannot be
/// taken (the run then integrates that region with the Dormand–Prince pair).
type CachedStep = Option<Rc<CachedRegion>>;

/// A region's exact step, and (taken the first time the flat road after the bump meets the
/// region) its lifted free motion: the states and accelerations of [`FREE_BLOCK`] samples,
/// `[C; C·Φ̃; …] · [x; 1]`, column-major over the [`FREE_COLUMNS`] columns, in chunks of
/// [`FREE_CHUNK`] samples, signal by signal within a chunk (row
/// `chunk·FREE_CHUNK_ROWS + signal·FREE_CHUNK + sample`), so that a chunk's product holds
/// each signal's samples side by side. `None` inside when a power of the step is not finite.
struct CachedRegion {
    foh: RegionStep,
    free: OnceCell<Option<Box<[f64]>>>,
}

/// Signals of one free sample: the mechanical states and the accelerations `ẋ[4..8]`.
const FREE_SIGNALS: usize = N + 4;
/// Rows of the lifted free motion.
const FREE_ROWS: usize = FREE_SIGNALS * FREE_BLOCK;
/// Columns of the lifted free motion: the states and the constant 1 of the intercepts.
const FREE_COLUMNS: usize = N + 1;

impl CachedRegion {
    /// The lifted free motion of the region (road flat at 0): sample `j` (1 to
    /// [`FREE_BLOCK`]) after `x` is `C·Φ̃ʲ·[x; 1]` with `Φ̃ = [[Φ, Γ₀·e₃ + Γ₁·e₃], [0, 1]]`
    /// and `C` the states and the rows 4–7 of `[A, B·e₃]`.
    fn lifted(
        foh: &RegionStep,
        a: &StateMatrix,
        b: &SMatrix<f64, N, REGION_INPUTS>,
    ) -> Option<Box<[f64]>> {
        let mut phi = SMatrix::<f64, FREE_COLUMNS, FREE_COLUMNS>::zeros();
        phi.fixed_view_mut::<N, N>(0, 0).copy_from(&foh.phi);
        for r in 0..N {
            phi[(r, N)] = foh.gamma0[(r, 2)] + foh.gamma1[(r, 2)];
        }
        phi[(N, N)] = 1.0;
        let mut c = SMatrix::<f64, FREE_SIGNALS, FREE_COLUMNS>::zeros();
        for r in 0..N {
            c[(r, r)] = 1.0;
        }
        for r in 0..4 {
            for col in 0..N {
                c[(N + r, col)] = a[(4 + r, col)];
            }
            c[(N + r, N)] = b[(4 + r, 2)];
        }
        let mut lifted = vec![0.0; FREE_COLUMNS * FREE_ROWS].into_boxed_slice();
        let mut power = phi;
        for j in 0..FREE_BLOCK {
            let rows = c * power;
            for col in 0..FREE_COLUMNS {
                for r in 0..FREE_SIGNALS {
                    let row = (j / FREE_CHUNK) * FREE_CHUNK_ROWS + r * FREE_CHUNK + j % FREE_CHUNK;
                    lifted[col * FREE_ROWS + row] = rows[(r, col)];
                }
            }
            power = phi * power;
        }
        lifted.iter().all(|v| v.is_finite()).then_some(lifted)
    }
}

/// Samples of the lifted free motion taken at once: a block that ends early (a region change)
/// has paid for at most this many samples past it.
const FREE_CHUNK: usize = 8;
const FREE_CHUNK_ROWS: usize = FREE_SIGNALS * FREE_CHUNK;
const _: () = assert!(
    FREE_BLOCK.is_multiple_of(FREE_CHUNK),
    "a block is whole chunks"
);

/// Rows of the lifted free motion summed at once: four AVX2 registers, so that the sums stay
/// in registers over the columns (a whole chunk's 96 rows do not fit, and were stored and
/// loaded again for every column).
const FREE_TILE: usize = 16;
const _: () = assert!(
    FREE_CHUNK_ROWS.is_multiple_of(FREE_TILE),
    "a chunk is whole tiles"
);

/// `y = M·x` for the samples `chunk·FREE_CHUNK …` of the lifted free motion `M`
/// ([`FREE_ROWS`] × [`FREE_COLUMNS`], column-major). Each row is summed over the columns in
/// their order, from 0, whatever the tiling.
#[inline(always)]
fn lifted_product(
    lifted: &[f64],
    chunk: usize,
    x: &[f64; FREE_COLUMNS],
    y: &mut [f64; FREE_CHUNK_ROWS],
) {
    let first = chunk * FREE_CHUNK_ROWS;
    for (tile, out) in y.chunks_exact_mut(FREE_TILE).enumerate() {
        let from = first + tile * FREE_TILE;
        let mut acc = [0.0; FREE_TILE];
        for (column, &xc) in lifted.chunks_exact(FREE_ROWS).zip(x) {
            for (a, &m) in acc.iter_mut().zip(&column[from..from + FREE_TILE]) {
                *a += m * xc;
            }
        }
        out.copy_from_slice(&acc);
    }
}

/// Entries in this thread's cache of region steps before it is emptied.
const REGION_CACHE_CAPACITY: usize = 512;

/// The cache key: the region's system matrix, its input matrix and the step, bit for bit.
type RegionKey = [u64; N * N + N * REGION_INPUTS + 1];

thread_local! {
    /// Region steps by content: a sweep, a study or the interface re-running one vehicle at
    /// one time step meets the same few regions every run.
    static REGION_STEPS: RefCell<HashMap<RegionKey, CachedStep>> = RefCell::new(HashMap::new());
}

/// Forgets this thread's cached region steps (the exponentials of the piecewise-linear
/// regions): a benchmark of a first run calls it before each run.
pub fn clear_region_cache() {
    REGION_STEPS.with(|cache| cache.borrow_mut().clear());
}

/// Everything an exact step of one region needs, for one run.
struct RegionData {
    step: Rc<CachedRegion>,
    /// The region's system `ẋ = A·x + B·[z_rf, z_rr, 1]`.
    a: StateMatrix,
    b: SMatrix<f64, N, REGION_INPUTS>,
    /// Each element's line in the region (the stops' is 0).
    lines: [(f64, f64); ELEMENTS],
    /// Each element's segment bounds, and the bounds of its group of equal formulas.
    segments: [(f64, f64); ELEMENTS],
    groups: [(f64, f64); ELEMENTS],
    /// The elements whose segment has a finite bound, first `bounded_count` entries: only
    /// they can leave their segment or group (a spring or a bilateral tyre on one line
    /// cannot), so only they are checked step by step.
    bounded: [usize; ELEMENTS],
    bounded_count: usize,
}

impl RegionData {
    /// The elements whose segment has a finite bound.
    #[inline(always)]
    fn bounded(&self) -> &[usize] {
        &self.bounded[..self.bounded_count]
    }
}

/// The regions one run has met, by their segments and step, and the one it is in.
#[derive(Default)]
struct ExactSteps {
    seen: Vec<([usize; ELEMENTS], u64, Option<Rc<RegionData>>)>,
    current: Option<usize>,
    /// The flow of the interval being stepped on the exact flow, filled in place (its
    /// series is a few kilobytes, which were zeroed and moved for every piece).
    flow: Box<Flow>,
}

/// Hermite basis weights of the cubic on a step at the 3-point Gauss–Legendre nodes, for the
/// damper's energy: `(node weight, h00, h10, h01, h11)`.
const GAUSS_HERMITE: [(f64, f64, f64, f64, f64); 3] = {
    // Nodes 1/2 ∓ √15/10 and 1/2, weights 5/18, 5/18, 8/18 (on [0, 1]).
    const D: f64 = 0.387_298_334_620_741_7; // √15 / 10
    const fn basis(t: f64, w: f64) -> (f64, f64, f64, f64, f64) {
        let t2 = t * t;
        let t3 = t2 * t;
        (
            w,
            2.0 * t3 - 3.0 * t2 + 1.0,
            t3 - 2.0 * t2 + t,
            -2.0 * t3 + 3.0 * t2,
            t3 - t2,
        )
    }
    [
        basis(0.5 - D, 5.0 / 18.0),
        basis(0.5, 8.0 / 18.0),
        basis(0.5 + D, 5.0 / 18.0),
    ]
};

/// True when the cubic Hermite interpolant from `a0` (slope `m0`, per unit step) to `a1`
/// (slope `m1`) stays within `[lo − tol, hi + tol]` on the step.
///
/// The common case, both ends farther inside than the slopes can carry the cubic (the Hermite
/// weights of the slopes are at most 4/27 in size), is decided here, inline; only an
/// interpolant that may reach a bound has its extrema located ([`hermite_extrema_within`]).
#[inline(always)]
fn hermite_within(a0: f64, a1: f64, m0: f64, m1: f64, (lo, hi): (f64, f64), tol: f64) -> bool {
    let (lo, hi) = (lo - tol, hi + tol);
    let slack = 4.0 / 27.0 * (m0.abs() + m1.abs());
    // Each comparison false for a NaN, which then goes to the full check (and fails there).
    if a0 - slack >= lo && a1 - slack >= lo && a0 + slack <= hi && a1 + slack <= hi {
        return true;
    }
    hermite_extrema_within(a0, a1, m0, m1, lo, hi)
}

/// [`hermite_within`] past its quick test, with the widened bounds `[lo, hi]`: both ends
/// inside, and the cubic's extrema within the step too.
#[inline(never)]
fn hermite_extrema_within(a0: f64, a1: f64, m0: f64, m1: f64, lo: f64, hi: f64) -> bool {
    let inside = |v: f64| v >= lo && v <= hi;
    if !inside(a0) || !inside(a1) {
        return false;
    }
    // p(τ) = a0 + m0·τ + c2·τ² + c3·τ³: check its extrema inside the step.
    let c2 = 3.0 * (a1 - a0) - 2.0 * m0 - m1;
    let c3 = 2.0 * (a0 - a1) + m0 + m1;
    let p = |t: f64| a0 + t * (m0 + t * (c2 + t * c3));
    // p'(τ) = m0 + 2·c2·τ + 3·c3·τ².
    let (qa, qb, qc) = (3.0 * c3, 2.0 * c2, m0);
    flow::quadratic_roots((qa, qb, qc), qa.abs() <= 1e-14 * (qb.abs() + qc.abs()))
        .iter()
        .filter(|t| **t > 0.0 && **t < 1.0)
        .all(|&t| inside(p(t)))
}

impl Nonlinear {
    /// True when every element's formula in its region is linear and no stop pushes: then
    /// the motion is a linear system and is stepped exactly.
    fn linear_region(&self, locked: &[usize; ELEMENTS]) -> bool {
        (0..ELEMENTS).all(|e| {
            let line = self.curve(e).line(locked[e]);
            match e % PER_AXLE {
                k if k == Kind::Bump as usize || k == Kind::Rebound as usize => {
                    line == Some((0.0, 0.0))
                }
                _ => line.is_some(),
            }
        })
    }

    fn group(&self, element: usize, segment: usize) -> Group {
        self.axles[element / PER_AXLE].groups[element % PER_AXLE][segment]
    }

    /// The region's linear system `ẋ = A·x + B·[z_rf, z_rr, 1]` (the mechanical states).
    fn region_system(&self, locked: &[usize; ELEMENTS]) -> (StateMatrix, SMatrix<f64, N, 3>) {
        let mut a = StateMatrix::zeros();
        let mut b = SMatrix::<f64, N, REGION_INPUTS>::zeros();
        for i in 0..4 {
            a[(i, 4 + i)] = 1.0;
        }
        let line = |e: usize| self.curve(e).line(locked[e]).unwrap_or((0.0, 0.0));
        let (ms, j) = (self.sprung_mass_kg, self.pitch_inertia_kgm2);
        for (i, axle) in self.axles.iter().enumerate() {
            let base = i * PER_AXLE;
            let (ks, cs) = line(base + Kind::Spring as usize);
            let (kd, cd) = line(base + Kind::Damper as usize);
            let (kt, ct) = line(base + Kind::Tyre as usize);
            let arm = axle.arm_m;
            // The push P = ks·s + kd·ṡ + cs + cd, s = z_u − z_s − arm·θ.
            let mut grad = [0.0; N];
            grad[0] = -ks;
            grad[1] = -ks * arm;
            grad[2 + i] = ks;
            grad[4] = -kd;
            grad[5] = -kd * arm;
            grad[6 + i] = kd;
            let c = cs + cd;
            let mu = axle.unsprung_mass_kg;
            for (col, g) in grad.iter().enumerate() {
                a[(4, col)] += g / ms;
                a[(5, col)] += arm * g / j;
                a[(6 + i, col)] -= g / mu;
            }
            // The tyre pushes the wheel up with kt·(z_r − z_u) + ct.
            a[(6 + i, 2 + i)] -= kt / mu;
            b[(6 + i, i)] = kt / mu;
            b[(4, 2)] += c / ms;
            b[(5, 2)] += arm * c / j;
            b[(6 + i, 2)] = (ct - c) / mu;
        }
        (a, b)
    }

    /// The exact step of the locked region over `h`, from the run's own list or this
    /// thread's cache; `None` where the region is not linear (or its exponential cannot be
    /// taken).
    fn region_data(
        &self,
        seen: &mut ExactSteps,
        locked: &[usize; ELEMENTS],
        h: f64,
    ) -> Option<Rc<RegionData>> {
        let bits = h.to_bits();
        if let Some(i) = seen.current
            && seen.seen[i].0 == *locked
            && seen.seen[i].1 == bits
        {
            return seen.seen[i].2.clone();
        }
        if let Some(i) = seen
            .seen
            .iter()
            .position(|(l, b, _)| *b == bits && l == locked)
        {
            seen.current = Some(i);
            return seen.seen[i].2.clone();
        }
        if !self.linear_region(locked) {
            seen.seen.push((*locked, bits, None));
            seen.current = Some(seen.seen.len() - 1);
            return None;
        }
        let (a, b) = self.region_system(locked);
        let mut key: RegionKey = [0; N * N + N * REGION_INPUTS + 1];
        for (k, v) in key
            .iter_mut()
            .zip(a.iter().chain(b.iter()).map(|v| v.to_bits()).chain([bits]))
        {
            *k = v;
        }
        let step = REGION_STEPS.with(|cache| {
            let mut cache = cache.borrow_mut();
            if let Some(step) = cache.get(&key) {
                return step.clone();
            }
            if cache.len() >= REGION_CACHE_CAPACITY {
                cache.clear();
            }
            let step = RegionStep::checked::<REGION_AUGMENTED>(&a, &b, h)
                .ok()
                .map(|foh| {
                    Rc::new(CachedRegion {
                        foh,
                        free: OnceCell::new(),
                    })
                });
            cache.insert(key, step.clone());
            step
        });
        let data = step.map(|step| {
            let segments: [(f64, f64); ELEMENTS] =
                std::array::from_fn(|e| self.curve(e).bounds(locked[e]));
            let mut bounded = [0; ELEMENTS];
            let mut bounded_count = 0;
            for (e, &(lo, hi)) in segments.iter().enumerate() {
                if lo.is_finite() || hi.is_finite() {
                    bounded[bounded_count] = e;
                    bounded_count += 1;
                }
            }
            Rc::new(RegionData {
                step,
                a,
                b,
                lines: std::array::from_fn(|e| self.curve(e).line(locked[e]).unwrap_or((0.0, 0.0))),
                segments,
                groups: std::array::from_fn(|e| self.group(e, locked[e]).bounds),
                bounded,
                bounded_count,
            })
        });
        seen.seen.push((*locked, bits, data.clone()));
        seen.current = Some(seen.seen.len() - 1);
        data
    }

    /// The rates of the elements' arguments at state `x` with derivative `d`, the road rising
    /// at `road_rate`.
    #[inline]
    fn rates(&self, x: &Vector, d: &Vector, road_rate: Road) -> [f64; ELEMENTS] {
        let mut rates = [0.0; ELEMENTS];
        for (i, a) in self.axles.iter().enumerate() {
            let v = x[6 + i] - x[4] - a.arm_m * x[5];
            let dv = d[6 + i] - d[4] - a.arm_m * d[5];
            let r = &mut rates[i * PER_AXLE..(i + 1) * PER_AXLE];
            r[Kind::Spring as usize] = v;
            r[Kind::Damper as usize] = dv;
            r[Kind::Bump as usize] = v;
            r[Kind::Rebound as usize] = -v;
            r[Kind::Tyre as usize] = road_rate[i] - x[6 + i];
        }
        rates
    }

    /// Steps over one sample interval exactly when the run is in a linear region and stays
    /// in it (its elements' arguments, on their cubic Hermite interpolants over the interval,
    /// keep within their regions' bounds up to the crossing tolerance). Otherwise the run is
    /// left untouched and the answer says why: an element leaves the region in the interval
    /// ([`Nonlinear::flow_interval`] then locates where), or the region is not linear (a stop
    /// pushing, a power law: the Dormand–Prince pair steps it).
    /// An interval that is the run's sample step `dt` up to rounding is stepped by `dt`'s
    /// step, so that one exponential serves each region.
    /// Compiled for AVX2 where the CPU has it (the same rounding either way).
    #[allow(clippy::too_many_arguments)]
    fn exact_interval(
        &self,
        run: &mut Run,
        seen: &mut ExactSteps,
        dt: f64,
        t0: f64,
        t1: f64,
        u0: Road,
        u1: Road,
    ) -> Exact {
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            #[allow(clippy::too_many_arguments)]
            fn avx2(
                model: &Nonlinear,
                run: &mut Run,
                seen: &mut ExactSteps,
                dt: f64,
                t0: f64,
                t1: f64,
                u0: Road,
                u1: Road,
            ) -> Exact {
                model.exact_interval_inline(run, seen, dt, t0, t1, u0, u1)
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                return unsafe { avx2(self, run, seen, dt, t0, t1, u0, u1) };
            }
        }
        self.exact_interval_inline(run, seen, dt, t0, t1, u0, u1)
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn exact_interval_inline(
        &self,
        run: &mut Run,
        seen: &mut ExactSteps,
        dt: f64,
        t0: f64,
        t1: f64,
        u0: Road,
        u1: Road,
    ) -> Exact {
        let mut h = t1 - t0;
        if (h - dt).abs() <= 1e-9 * dt {
            h = dt;
        }
        let Some(region) = self.region_data(seen, &run.locked, h) else {
            return Exact::NotLinear;
        };
        let (v0, v1) = ([u0[0], u0[1], 1.0], [u1[0], u1[1], 1.0]);
        let mut x1 = run.x;
        {
            let step = &region.step.foh;
            let mut next = [0.0; N];
            accumulate(&mut next, step.phi.as_slice(), &run.x[..N]);
            accumulate(&mut next, step.gamma0.as_slice(), &v0);
            accumulate(&mut next, step.gamma1.as_slice(), &v1);
            x1[..N].copy_from_slice(&next);
        }
        let args1 = self.arguments(&x1, u1);
        let mut locked = run.locked;
        let mut changes = 0;
        // An element whose segment is unbounded has an unbounded group too: it stays.
        for &e in region.bounded() {
            let arg = args1[e];
            let (lo, hi) = region.groups[e];
            if arg < lo - CROSSING_TOLERANCE || arg > hi + CROSSING_TOLERANCE {
                return Exact::Leaves;
            }
            let (lo, hi) = region.segments[e];
            if arg < lo || arg >= hi {
                // A breakpoint between equal lines: the element changes segment, not formula.
                let segment = self.curve(e).segment(arg);
                if self.group(e, segment).id == self.group(e, locked[e]).id {
                    locked[e] = segment;
                    changes += 1;
                }
            }
        }
        // The derivative and the forces at the end, from the region's lines.
        let mut d1 = [0.0; DIM];
        d1[..4].copy_from_slice(&x1[4..N]);
        {
            let mut acc = [0.0; N];
            accumulate(&mut acc, region.a.as_slice(), &x1[..N]);
            accumulate(&mut acc, region.b.as_slice(), &v1);
            d1[4..N].copy_from_slice(&acc[4..N]);
        }
        let mut forces = [AxleState::default(); 2];
        for (i, f) in forces.iter_mut().enumerate() {
            let base = i * PER_AXLE;
            let line = |k: Kind, x: f64| {
                let (slope, c) = region.lines[base + k as usize];
                slope * x + c
            };
            let e = &args1[base..base + PER_AXLE];
            let v = e[Kind::Damper as usize];
            let damper = line(Kind::Damper, v);
            *f = AxleState {
                push: line(Kind::Spring, e[Kind::Spring as usize]) + damper,
                tyre: line(Kind::Tyre, e[Kind::Tyre as usize]),
                bump: 0.0,
                rebound: 0.0,
                damper,
                velocity: v,
                bump_deflection: e[Kind::Bump as usize],
                rebound_deflection: e[Kind::Rebound as usize],
            };
            d1[N + i * Q_AXLE + 4] = damper * v;
        }
        let args0 = self.arguments(&run.x, u0);
        let road_rate = [(u1[0] - u0[0]) / h, (u1[1] - u0[1]) / h];
        let rates0 = self.rates(&run.x, &run.k1, road_rate);
        let rates1 = self.rates(&x1, &d1, road_rate);
        for &e in region.bounded() {
            let bounds = region.groups[e];
            if (bounds.0.is_finite() || bounds.1.is_finite())
                && !hermite_within(
                    args0[e],
                    args1[e],
                    h * rates0[e],
                    h * rates1[e],
                    bounds,
                    CROSSING_TOLERANCE,
                )
            {
                return Exact::Leaves;
            }
        }
        // The damper's energy, ∫ F·ṡ dt with F = k·ṡ + c, on the Hermite interpolant of ṡ.
        for i in 0..2 {
            let e = i * PER_AXLE + Kind::Damper as usize;
            let (k, c) = region.lines[e];
            let (s0, s1) = (args0[e], args1[e]);
            let (m0, m1) = (h * rates0[e], h * rates1[e]);
            let mut energy = 0.0;
            for (w, h00, h10, h01, h11) in GAUSS_HERMITE {
                let v = h00 * s0 + h10 * m0 + h01 * s1 + h11 * m1;
                energy += w * (k * v + c) * v;
            }
            x1[N + i * Q_AXLE + 4] += h * energy;
        }
        run.x = x1;
        run.k1 = d1;
        run.forces = forces;
        run.locked = locked;
        run.t = t1;
        run.steps += 1;
        run.switches += changes;
        run.work.exact_steps += 1;
        Exact::Stepped
    }
}

/// The half-car's flow: its 8 states and 10 elements.
type Flow = flow::Flow<N, ELEMENTS>;

impl Flow {
    /// Sets this to the flow of the region `ẋ = A·x + B·v` from `x0` with `v0`, `rate` over
    /// `span`; false (and this not to be read) where its series does not converge in
    /// [`flow::FLOW_TERMS`] terms. Only the first `terms` terms are written and read.
    fn fill(
        &mut self,
        model: &Nonlinear,
        region: &RegionData,
        x0: &[f64],
        road: Road,
        road_rate: Road,
        span: f64,
    ) -> bool {
        let (a, b) = (region.a.as_slice(), region.b.as_slice());
        let v0 = [road[0], road[1], 1.0];
        let dv = [road_rate[0], road_rate[1], 0.0];
        if !self.fill_states(a, b, x0, &v0, &dv, span) {
            return false;
        }
        let (c, terms) = (&self.c, self.terms);
        let p = &mut self.p;
        for (i, axle) in model.axles.iter().enumerate() {
            let base = i * PER_AXLE;
            for (k, ck) in c.iter().enumerate().take(terms) {
                let s = ck[2 + i] - ck[0] - axle.arm_m * ck[1];
                let v = ck[6 + i] - ck[4] - axle.arm_m * ck[5];
                p[base + Kind::Spring as usize][k] = s;
                p[base + Kind::Damper as usize][k] = v;
                p[base + Kind::Bump as usize][k] = s;
                p[base + Kind::Rebound as usize][k] = -s;
                p[base + Kind::Tyre as usize][k] = -ck[2 + i];
            }
            p[base + Kind::Bump as usize][0] -= axle.bump_travel_m;
            p[base + Kind::Rebound as usize][0] -= axle.rebound_travel_m;
            p[base + Kind::Tyre as usize][0] += road[i];
            p[base + Kind::Tyre as usize][1] += road_rate[i];
        }
        true
    }
}

impl Nonlinear {
    /// Steps a sample interval in which an element leaves its linear region, on the region's
    /// exact flow ([`Flow`]): the earliest crossing of any element is located on the flow
    /// (a root of its argument's series), the run moves there exactly, the element switches
    /// region, and the rest of the interval goes on from there on the new region's flow, until
    /// the interval's end. Where the new region is not linear (a stop touched) the rest goes
    /// to the Dormand–Prince pair, which then starts at the touch. The damper's energy on each
    /// piece is the 3-point Gauss–Legendre quadrature of `F·ṡ` on the flow.
    #[allow(clippy::too_many_arguments)]
    fn flow_interval(
        &self,
        run: &mut Run,
        seen: &mut ExactSteps,
        dt: f64,
        (t0, t1): (f64, f64),
        (u0, u1): (Road, Road),
        events: &mut Vec<ContactEvent>,
        record: &mut SuspensionForces,
    ) -> crate::error::Result<()> {
        let mut h = t1 - t0;
        if (h - dt).abs() <= 1e-9 * dt {
            h = dt;
        }
        let road_rate = [(u1[0] - u0[0]) / (t1 - t0), (u1[1] - u0[1]) / (t1 - t0)];
        let road = |t: f64| {
            let tau = t - t0;
            [u0[0] + road_rate[0] * tau, u0[1] + road_rate[1] * tau]
        };
        // Time from the interval's start, where the run stands.
        let mut at = 0.0;
        run.work.flow_intervals += 1;
        for _ in 0..=MAX_FLOW_CROSSINGS {
            let Some(region) = self.region_data(seen, &run.locked, h) else {
                break;
            };
            let span = h - at;
            let here = if at == 0.0 { u0 } else { road(t0 + at) };
            let flow = &mut *seen.flow;
            if !flow.fill(self, &region, &run.x, here, road_rate, span) {
                break;
            }
            let flow = &*flow;
            let first = flow.first_crossing(region.bounded(), &region.groups, span);
            let sigma = first.map_or(span, |(_, s)| s);
            // Move along the flow to the crossing (or the interval's end).
            let x = flow.at(sigma);
            for i in 0..2 {
                let e = i * PER_AXLE + Kind::Damper as usize;
                run.x[N + i * Q_AXLE + 4] += flow.damper_energy(e, region.lines[e], sigma);
            }
            run.x[..N].copy_from_slice(&x);
            let Some((element, _)) = first else {
                self.resegment(run, u1, usize::MAX);
                let (k1, forces) = self.derivative(&run.x, u1, &run.locked);
                run.k1 = k1;
                run.forces = forces;
                run.t = t1;
                run.steps += 1;
                return Ok(());
            };
            at += sigma;
            let t = t0 + at;
            run.t = t;
            let there = road(t);
            self.resegment(run, there, element);
            self.switch(run, element, there, events, t);
            let (k1, forces) = self.derivative(&run.x, there, &run.locked);
            run.k1 = k1;
            run.forces = forces;
            run.switches += 1;
            run.work.flow_crossings += 1;
            note_all_peaks(record, &run.forces, t);
        }
        // The rest of the interval in a region that is not linear (or too fast for the series).
        run.work.integrated_intervals += 1;
        self.interval(run, t0, t1, u0, u1, events, record)
    }

    /// Moves every element but `except` whose argument has passed into another segment of
    /// its group of equal formulas (a breakpoint between equal lines) into that segment.
    fn resegment(&self, run: &mut Run, road: Road, except: usize) {
        let args = self.arguments(&run.x, road);
        for (e, &arg) in args.iter().enumerate() {
            if e == except {
                continue;
            }
            let (lo, hi) = self.curve(e).bounds(run.locked[e]);
            if arg < lo || arg >= hi {
                let segment = self.curve(e).segment(arg);
                if self.group(e, segment).id == self.group(e, run.locked[e]).id {
                    run.locked[e] = segment;
                    run.switches += 1;
                }
            }
        }
    }
}

impl Nonlinear {
    /// Steps the free motion on the flat road after the bump (the road at 0 under both
    /// wheels) from the sample `times[0]`, where the run stands, up to [`FREE_BLOCK`] samples
    /// at once while the run stays in its linear region: the states and accelerations of the
    /// whole block are one lifted product ([`CachedRegion::lifted`]), and each interval is
    /// checked as [`Nonlinear::exact_interval`] checks it (every element's argument inside its
    /// segment at the sample, and on the cubic Hermite interpolant between two samples inside
    /// its group up to the crossing tolerance). The block ends before the first interval that
    /// fails (a damper's reversal, a stop's clearance, a tyre leaving the road, a table's
    /// breakpoint): the run stands at the last good sample and that interval is left to the
    /// single exact step or the Dormand–Prince pair, so no region change is stepped over.
    /// Pushes the samples after `times[0]` up to and including the one the run then stands
    /// at, and returns how many intervals it advanced (0 when the region is not linear or the
    /// first interval already fails), and whether it ended before an interval that fails the
    /// check (which then goes to [`Nonlinear::flow_interval`]).
    ///
    /// The work goes [`FREE_CHUNK`] samples at a time, each signal's samples side by side: the
    /// product, the arguments of the elements with a bound, the quick test of every interval
    /// ([`hermite_within`]'s, for all of them at once), and the pushes of the samples and
    /// forces. An interval that fails the quick test is checked in full, as the single step
    /// checks it. Compiled for AVX2 where the CPU has it.
    fn free_block(
        &self,
        run: &mut Run,
        seen: &mut ExactSteps,
        dt: f64,
        times: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
        record: &mut SuspensionForces,
    ) -> (usize, bool) {
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            fn avx2(
                model: &Nonlinear,
                run: &mut Run,
                seen: &mut ExactSteps,
                dt: f64,
                times: &[f64],
                outputs: &mut [Vec<f64>; TRACKED],
                record: &mut SuspensionForces,
            ) -> (usize, bool) {
                model.free_block_inline(run, seen, dt, times, outputs, record)
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                return unsafe { avx2(self, run, seen, dt, times, outputs, record) };
            }
        }
        self.free_block_inline(run, seen, dt, times, outputs, record)
    }

    #[inline(always)]
    fn free_block_inline(
        &self,
        run: &mut Run,
        seen: &mut ExactSteps,
        dt: f64,
        times: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
        record: &mut SuspensionForces,
    ) -> (usize, bool) {
        const W: usize = FREE_CHUNK;
        // The intervals of the block: up to the first that is not the run's step.
        let count = (times.len() - 1).min(FREE_BLOCK);
        let count = (0..count)
            .find(|&j| ((times[j + 1] - times[j]) - dt).abs() > 1e-9 * dt)
            .unwrap_or(count);
        if count == 0 {
            return (0, false);
        }
        let Some(region) = self.region_data(seen, &run.locked, dt) else {
            return (0, false);
        };
        let Some(lifted) = region
            .step
            .free
            .get_or_init(|| CachedRegion::lifted(&region.step.foh, &region.a, &region.b))
            .as_deref()
        else {
            return (0, false);
        };
        let mut x0 = [1.0; FREE_COLUMNS];
        x0[..N].copy_from_slice(&run.x[..N]);
        let mut y = [0.0; FREE_CHUNK_ROWS];
        let h = dt;
        let arms = [self.axles[0].arm_m, self.axles[1].arm_m];
        let travels = [
            [self.axles[0].bump_travel_m, self.axles[0].rebound_travel_m],
            [self.axles[1].bump_travel_m, self.axles[1].rebound_travel_m],
        ];
        // Every element's argument and its rate at a sample, from its states `x` and
        // accelerations `d` (of `ż_s, θ̇, ż_uf, ż_ur`).
        let arguments = |x: &[f64], d: &[f64]| {
            let mut args = [0.0; ELEMENTS];
            let mut rates = [0.0; ELEMENTS];
            for i in 0..2 {
                let arm = arms[i];
                let s = x[2 + i] - x[0] - arm * x[1];
                let v = x[6 + i] - x[4] - arm * x[5];
                let dv = d[2 + i] - d[0] - arm * d[1];
                let base = i * PER_AXLE;
                args[base + Kind::Spring as usize] = s;
                args[base + Kind::Damper as usize] = v;
                args[base + Kind::Bump as usize] = s - travels[i][0];
                args[base + Kind::Rebound as usize] = -s - travels[i][1];
                args[base + Kind::Tyre as usize] = -x[2 + i];
                rates[base + Kind::Spring as usize] = v;
                rates[base + Kind::Damper as usize] = dv;
                rates[base + Kind::Bump as usize] = v;
                rates[base + Kind::Rebound as usize] = -v;
                rates[base + Kind::Tyre as usize] = -x[6 + i];
            }
            (args, rates)
        };
        // Where each interval starts: the argument and rate of every element at the sample
        // before it (the run's own for the block's first interval).
        let (mut args0, mut rates0) = arguments(&run.x[..N], &run.k1[4..N]);
        // The elements with a bound, their quick-test bounds and whether their group has one.
        let bounded = region.bounded();
        let widened: [(f64, f64); ELEMENTS] = std::array::from_fn(|e| {
            let (lo, hi) = region.groups[e];
            (lo - CROSSING_TOLERANCE, hi + CROSSING_TOLERANCE)
        });
        let grouped: [bool; ELEMENTS] = std::array::from_fn(|e| {
            let (lo, hi) = region.groups[e];
            lo.is_finite() || hi.is_finite()
        });
        let mut energy = [0.0; 2];
        let mut advanced = 0;
        let mut ended = false;
        // The last good sample: its states and accelerations.
        let mut last = [0.0; FREE_SIGNALS];
        // A chunk's arguments and rates of the elements with a bound (only theirs are set).
        let mut args = [[0.0; W]; ELEMENTS];
        let mut rates = [[0.0; W]; ELEMENTS];
        for chunk in 0..count.div_ceil(W) {
            let lanes = (count - chunk * W).min(W);
            lifted_product(lifted, chunk, &x0, &mut y);
            let signal = |r: usize| -> &[f64; W] {
                (&y[r * W..(r + 1) * W])
                    .try_into()
                    .expect("a chunk's signal has FREE_CHUNK samples")
            };
            // Per axle the compression, its rate and its acceleration, sample by sample.
            let mut s = [[0.0; W]; 2];
            let mut v = [[0.0; W]; 2];
            let mut dv = [[0.0; W]; 2];
            for i in 0..2 {
                let arm = arms[i];
                let (zs, th, zu) = (signal(0), signal(1), signal(2 + i));
                let (vs, om, vu) = (signal(4), signal(5), signal(6 + i));
                let (az, al, au) = (signal(N), signal(N + 1), signal(N + 2 + i));
                for w in 0..W {
                    s[i][w] = zu[w] - zs[w] - arm * th[w];
                    v[i][w] = vu[w] - vs[w] - arm * om[w];
                    dv[i][w] = au[w] - az[w] - arm * al[w];
                }
            }
            // The arguments and rates of the elements with a bound, and the quick test of
            // every interval of the chunk.
            let mut quick = [true; W];
            for &e in bounded {
                let i = e / PER_AXLE;
                let (arg, rate) = (&mut args[e], &mut rates[e]);
                match e % PER_AXLE {
                    k if k == Kind::Spring as usize => {
                        *arg = s[i];
                        *rate = v[i];
                    }
                    k if k == Kind::Damper as usize => {
                        *arg = v[i];
                        *rate = dv[i];
                    }
                    k if k == Kind::Bump as usize => {
                        *arg = s[i].map(|s| s - travels[i][0]);
                        *rate = v[i];
                    }
                    k if k == Kind::Rebound as usize => {
                        *arg = s[i].map(|s| -s - travels[i][1]);
                        *rate = v[i].map(|v| -v);
                    }
                    _ => {
                        *arg = signal(2 + i).map(|z| -z);
                        *rate = signal(6 + i).map(|z| -z);
                    }
                }
                let (seg_lo, seg_hi) = region.segments[e];
                let (lo, hi) = widened[e];
                let check_group = grouped[e];
                let mut a0 = [0.0; W];
                let mut m0 = [0.0; W];
                a0[0] = args0[e];
                m0[0] = rates0[e];
                a0[1..].copy_from_slice(&arg[..W - 1]);
                m0[1..].copy_from_slice(&rate[..W - 1]);
                for w in 0..W {
                    let (a0, a1) = (a0[w], arg[w]);
                    let slack = 4.0 / 27.0 * ((h * m0[w]).abs() + (h * rate[w]).abs());
                    // Without short cuts (`&`, not `&&`), so that the lanes run side by side.
                    let in_segment = (a1 >= seg_lo) & (a1 < seg_hi);
                    let in_group = !check_group
                        | ((a0 - slack >= lo)
                            & (a1 - slack >= lo)
                            & (a0 + slack <= hi)
                            & (a1 + slack <= hi));
                    quick[w] &= in_segment & in_group;
                }
            }
            // The intervals that pass: up to the first that fails the full check.
            let mut good = lanes;
            for (w, &passed) in quick.iter().enumerate().take(lanes) {
                if passed {
                    continue;
                }
                let holds = bounded.iter().all(|&e| {
                    let (a0, m0) = if w == 0 {
                        (args0[e], rates0[e])
                    } else {
                        (args[e][w - 1], rates[e][w - 1])
                    };
                    let (seg_lo, seg_hi) = region.segments[e];
                    let a1 = args[e][w];
                    if a1 < seg_lo || a1 >= seg_hi {
                        return false;
                    }
                    !grouped[e]
                        || hermite_within(
                            a0,
                            a1,
                            h * m0,
                            h * rates[e][w],
                            region.groups[e],
                            CROSSING_TOLERANCE,
                        )
                });
                if !holds {
                    good = w;
                    ended = true;
                    break;
                }
            }
            if good > 0 {
                let t = &times[chunk * W + 1..chunk * W + 1 + good];
                self.push_free(&y, &s, &v, good, t, &region.lines, outputs, record);
                // The damper's energy on each interval, as in the single exact step.
                for (i, energy) in energy.iter_mut().enumerate() {
                    let e = i * PER_AXLE + Kind::Damper as usize;
                    let (kd, cd) = region.lines[e];
                    let (mut s0, mut m0) = (args0[e], h * rates0[e]);
                    for w in 0..good {
                        let (s1, m1) = (v[i][w], h * dv[i][w]);
                        let mut sum = 0.0;
                        for (wt, h00, h10, h01, h11) in GAUSS_HERMITE {
                            let v = h00 * s0 + h10 * m0 + h01 * s1 + h11 * m1;
                            sum += wt * (kd * v + cd) * v;
                        }
                        *energy += h * sum;
                        (s0, m0) = (s1, m1);
                    }
                }
                for (r, value) in last.iter_mut().enumerate() {
                    *value = y[r * W + good - 1];
                }
                (args0, rates0) = arguments(&last[..N], &last[N..]);
                advanced += good;
            }
            if ended {
                break;
            }
        }
        if advanced == 0 {
            return (0, ended);
        }
        let args1 = args0;
        let mut forces = [AxleState::default(); 2];
        for (i, f) in forces.iter_mut().enumerate() {
            let base = i * PER_AXLE;
            let line = |k: Kind| {
                let (slope, c) = region.lines[base + k as usize];
                slope * args1[base + k as usize] + c
            };
            let damper = line(Kind::Damper);
            *f = AxleState {
                push: line(Kind::Spring) + damper,
                tyre: line(Kind::Tyre),
                bump: 0.0,
                rebound: 0.0,
                damper,
                velocity: args1[base + Kind::Damper as usize],
                bump_deflection: args1[base + Kind::Bump as usize],
                rebound_deflection: args1[base + Kind::Rebound as usize],
            };
        }
        run.x[..N].copy_from_slice(&last[..N]);
        for (i, e) in energy.iter().enumerate() {
            run.x[N + i * Q_AXLE + 4] += e;
        }
        let mut d = [0.0; DIM];
        d[..4].copy_from_slice(&last[4..N]);
        d[4..N].copy_from_slice(&last[N..]);
        for (i, f) in forces.iter().enumerate() {
            d[N + i * Q_AXLE + 4] = f.damper * f.velocity;
        }
        run.k1 = d;
        run.forces = forces;
        run.t = times[advanced];
        run.steps += advanced;
        run.work.free_blocks += 1;
        run.work.free_block_samples += advanced;
        (advanced, ended)
    }

    /// Appends the first `good` samples of a chunk of free motion (`y` signal by signal, with
    /// each axle's compression `s` and its rate `v`) at the times `t`: the tracked signals
    /// and the forces (no stop pushes in a linear region), as [`Nonlinear::push_state`] would
    /// one by one.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn push_free(
        &self,
        y: &[f64; FREE_CHUNK_ROWS],
        s: &[[f64; FREE_CHUNK]; 2],
        v: &[[f64; FREE_CHUNK]; 2],
        good: usize,
        t: &[f64],
        lines: &[(f64, f64); ELEMENTS],
        outputs: &mut [Vec<f64>; TRACKED],
        record: &mut SuspensionForces,
    ) {
        const W: usize = FREE_CHUNK;
        let signal = |r: usize| &y[r * W..r * W + good];
        let lf = -self.axles[0].arm_m;
        let lr = self.axles[1].arm_m;
        let (zs, th) = (signal(0), signal(1));
        outputs[0].extend_from_slice(signal(N));
        outputs[1].extend(th.iter().map(|th| th.to_degrees()));
        outputs[2].extend((0..good).map(|w| signal(2)[w] - zs[w] + lf * th[w]));
        outputs[3].extend((0..good).map(|w| signal(3)[w] - zs[w] - lr * th[w]));
        outputs[4].extend_from_slice(zs);
        for (i, axle) in [&mut record.front, &mut record.rear]
            .into_iter()
            .enumerate()
        {
            let base = i * PER_AXLE;
            let (kd, cd) = lines[base + Kind::Damper as usize];
            let (kt, ct) = lines[base + Kind::Tyre as usize];
            let static_load = self.axles[i].static_load_n;
            let mut damper = [0.0; W];
            for w in 0..good {
                damper[w] = kd * v[i][w] + cd;
            }
            let damper = &damper[..good];
            axle.stop_force_n.extend(std::iter::repeat_n(0.0, good));
            axle.damper_force_n.extend_from_slice(damper);
            axle.tyre_load_n
                .extend(signal(2 + i).iter().map(|z| static_load + (kt * -z + ct)));
            // The peaks, sample by sample as `note_peaks` raises them (the stops' forces are 0).
            let (travel_b, travel_r) =
                (self.axles[i].bump_travel_m, self.axles[i].rebound_travel_m);
            for w in 0..good {
                let t = t[w];
                axle.bump_stop.peak_force.raise(0.0, t);
                axle.rebound_stop.peak_force.raise(0.0, t);
                axle.bump_stop.peak_deflection.raise(s[i][w] - travel_b, t);
                axle.rebound_stop
                    .peak_deflection
                    .raise(-s[i][w] - travel_r, t);
                let f = damper[w];
                if f >= 0.0 {
                    axle.damper.peak_compression_force.raise(f, t);
                } else {
                    axle.damper.peak_rebound_force.raise(-f, t);
                }
            }
        }
    }
}

/// Raises the stops' and the damper's peaks of `axle` with its forces `f` at `t`.
pub(crate) fn note_peaks(axle: &mut AxleForces, f: &AxleState, t: f64) {
    axle.bump_stop.peak_force.raise(f.bump, t);
    axle.rebound_stop.peak_force.raise(f.rebound, t);
    axle.bump_stop.peak_deflection.raise(f.bump_deflection, t);
    axle.rebound_stop
        .peak_deflection
        .raise(f.rebound_deflection, t);
    if f.damper >= 0.0 {
        axle.damper.peak_compression_force.raise(f.damper, t);
    } else {
        axle.damper.peak_rebound_force.raise(-f.damper, t);
    }
}
