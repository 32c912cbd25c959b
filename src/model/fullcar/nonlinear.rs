//! The full vehicle with the non-linear suspension: each of the four wheels has its axle's
//! `[suspension]` elements (spring table, asymmetric or tabulated damper, elastic progressive
//! bump and rebound stops past its own travel, tyre table), the anti-roll bars stay linear.
//!
//! # Equations
//!
//! Coordinates, signs and outputs are the linear full vehicle's ([`crate::model::fullcar::model`]):
//! `q = [z, θ, φ, z_FL, z_FR, z_RL, z_RR]`, the wheel at `(x_i, y_i)` under the body point
//! `z − x_i·θ + y_i·φ`, its compression `c_i = z_ui − (z − x_i·θ + y_i·φ)`. Each wheel's
//! suspension pushes body and wheel apart with
//!
//! `P_i = ΔF_spring(c_i) + F_damper(ċ_i) + F_bump(c_i − T_b) − F_rebound(−c_i − T_r) ± k_b/t²·(c_L − c_R)`
//!
//! (the last term the axle's anti-roll bar, `+` on the left wheel, `−` on the right), and its
//! tyre pushes the wheel up with `F₀ + ΔF_tyre(z_r − z_u)`, clipped at 0 with the unilateral
//! tyre. Then `m_s·z̈ = Σ P_i`, `J_y·θ̈ = −Σ x_i·P_i`, `J_x·φ̈ = Σ y_i·P_i` and
//! `m_ui·z̈_ui = ΔF_tyre,i − P_i`. The vehicle file's `[suspension.front]`/`[suspension.rear]`
//! values are whole-axle values, as the half-car uses them: each wheel gets half of every force
//! (spring and tyre tables, damper coefficients or table, stop stiffness or table, strike force)
//! and the axle's own travels, knee velocities, exponents and stop damping, so that with equal
//! left and right road inputs the two wheels of an axle move as the half-car's one. The element
//! curves are the half-car's own ([`crate::model::nonlinear`], through its `corner` adapter).
//!
//! # Integration
//!
//! The half-car's method, on the 14 states of the full vehicle: where every element is linear
//! in its region and no stop pushes, a sample interval is stepped exactly with that region's
//! first-order-hold exponential (the linear full vehicle's step with the region's rates and an
//! input carrying the lines' intercepts), kept when every element's argument stays in its
//! region at the end and on its cubic Hermite interpolant. Where an element leaves its linear
//! region within the interval (a damper reversing or passing its knee, a table's breakpoint, a
//! stop's first touch, a lift-off), the crossing is located on the region's exact flow (its
//! Taylor series, `nonlinear/flow.rs`, shared with the half-car), the run moves there exactly
//! and goes on in the new region. Only where a stop pushes (or a region has no finite
//! exponential) does the interval go to an embedded Dormand–Prince 5(4) pair under error
//! control (relative tolerance [`RELATIVE_TOLERANCE`]) with *region locking*: within a step
//! each element keeps the formula of the region it started in, a region left during the step
//! is located on the continuous extension (regula falsi, Illinois), the step is retaken to
//! just past it and the element switches. So the error estimate is honest across every table
//! breakpoint, damper reversal and knee, stop touch and release, and lift-off; no step crosses a sample time and the road is
//! read linearly between samples, as in the linear model. Energies are extra quadrature states.
//!
//! Why this and not one fixed-step method: a stop's power law is not piecewise linear, so the
//! exact per-state exponentials of the unilateral tyre do not extend to it, and a fixed step
//! would either be far too fine for the free motion or lose its order at each kink. With every
//! element linear and no stop reached each interval is the exact step, so the run equals the
//! linear full vehicle to rounding (a test asks 1e-9 of each peak).

use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;

use nalgebra::SMatrix;
use serde::Serialize;

use crate::error::{Error, Result, num};
use crate::model::contact::{ContactChange, TyreContact};
use crate::model::discretization::{FohStep, accumulate};
use crate::model::forces::{AxleForces, Span};
use crate::model::fullcar::contact::CornerEvent;
use crate::model::fullcar::model::{
    Corner, DOF, STATES, StateMatrix, TRACKED, static_wheel_loads, wheel_positions,
};
use crate::model::nonlinear::corner::{
    self, BUMP, CROSSING_TOLERANCE, CornerElements, DAMPER, GAUSS_HERMITE, REBOUND, SPRING, TYRE,
    hermite_within,
};
use crate::model::nonlinear::flow::{Exact, Flow, MAX_FLOW_CROSSINGS};
use crate::model::nonlinear::{AxleState as WheelState, note_peaks};
use crate::model::suspension::{AxleSuspension, Damper, Stop, Suspension, TableCurve};
use crate::model::vehicle::{Axle, AxleSide, GRAVITY_MPS2, Vehicle};

/// Mechanical states.
const N: usize = STATES;
/// Elements per wheel.
const PER: usize = corner::ELEMENTS;
/// Every element of the vehicle.
const ELEMENTS: usize = 4 * PER;
/// Quadratures per wheel: bump absorbed, bump net, rebound absorbed, rebound net, damper.
const Q_WHEEL: usize = 5;
/// Every integrated component.
const DIM: usize = N + 4 * Q_WHEEL;
type Vector = [f64; DIM];
type Road = [f64; 4];

/// Relative tolerance of the error control (the half-car's).
pub const RELATIVE_TOLERANCE: f64 = 1e-10;
/// Absolute tolerance on displacements (m, rad) and on velocities (m/s, rad/s).
const ABSOLUTE_TOLERANCE: [f64; 2] = [1e-12, 1e-11];
/// Most steps (accepted or not) in one sample interval.
const MAX_STEPS_PER_SAMPLE: usize = 10_000;
/// Most steps in a run: this many per sample on average plus [`STEP_ALLOWANCE`] (as the
/// half-car: an explicit step needs about 3/ω of the fastest motion, and a vehicle inside the
/// bounds whose fastest motion is microseconds is refused rather than left to run for hours).
const MAX_STEPS_PER_SAMPLE_ON_AVERAGE: usize = 20;
const STEP_ALLOWANCE: usize = 100_000;
/// Longest step (s), as the half-car's: a damper cannot reverse twice within one step unseen.
const MAX_STEP_S: f64 = 0.01;
/// Inputs of a region's linear system: the road under each wheel and a constant 1.
const REGION_INPUTS: usize = 5;
const REGION_AUGMENTED: usize = N + 2 * REGION_INPUTS;
type RegionStep = FohStep<REGION_INPUTS, N>;
type RegionInput = SMatrix<f64, N, REGION_INPUTS>;

/// What the non-linear full vehicle records beyond the motion, per wheel.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct FullSuspensionForces {
    /// Front left, front right, rear left, rear right: each wheel's stops (peak force and
    /// deflection, contact time and stretches, energy, strike threshold), damper (peak forces,
    /// energy) and the sampled stop, damper and tyre forces.
    pub wheels: [AxleForces; 4],
    /// Integrator steps taken (accepted).
    pub steps: usize,
    /// Element switches located (stop contacts, damper direction, knees, table breakpoints,
    /// lift-offs).
    pub switches: usize,
}

impl FullSuspensionForces {
    /// One wheel's record.
    pub fn wheel(&self, corner: Corner) -> &AxleForces {
        &self.wheels[corner.index()]
    }

    /// Checks that every number is finite; the error names the first that is not.
    pub fn check_finite(&self) -> Result<()> {
        for corner in Corner::ALL {
            let w = self.wheel(corner);
            let name = corner.name();
            crate::finite::ensure_finite_series(
                &format!("the {name} stop force"),
                &w.stop_force_n,
            )?;
            crate::finite::ensure_finite_series(
                &format!("the {name} damper force"),
                &w.damper_force_n,
            )?;
            crate::finite::ensure_finite_series(&format!("the {name} tyre load"), &w.tyre_load_n)?;
            crate::finite::ensure_finite(&format!("the {name} suspension summary"), w)?;
        }
        Ok(())
    }
}

/// Half of every force of an axle's `[suspension]` part: what one of its two wheels carries.
fn halved(part: &AxleSuspension) -> AxleSuspension {
    let half = |v: Option<f64>| v.map(|v| 0.5 * v);
    let points = |t: &Vec<[f64; 2]>| t.iter().map(|&[x, f]| [x, 0.5 * f]).collect::<Vec<_>>();
    let stop = |s: &Stop| Stop {
        stiffness_n_per_m: half(s.stiffness_n_per_m),
        exponent: s.exponent,
        table: s.table.as_ref().map(points),
        damping_s_per_m: s.damping_s_per_m,
    };
    AxleSuspension {
        damper: part.damper.as_ref().map(|d| Damper {
            compression_ns_per_m: half(d.compression_ns_per_m),
            rebound_ns_per_m: half(d.rebound_ns_per_m),
            knee_mps: d.knee_mps,
            compression_high_ns_per_m: half(d.compression_high_ns_per_m),
            rebound_high_ns_per_m: half(d.rebound_high_ns_per_m),
            table: d.table.as_ref().map(points),
        }),
        spring: part.spring.as_ref().map(|s| TableCurve {
            table: points(&s.table),
        }),
        bump_stop: part.bump_stop.as_ref().map(stop),
        rebound_stop: part.rebound_stop.as_ref().map(stop),
        tyre: part.tyre.as_ref().map(|s| TableCurve {
            table: points(&s.table),
        }),
        strike_force_n: half(part.strike_force_n),
    }
}

/// Half of an axle's linear values: one wheel's.
fn half_axle(axle: &Axle) -> Axle {
    Axle {
        unsprung_mass_kg: 0.5 * axle.unsprung_mass_kg,
        suspension_stiffness_n_per_m: 0.5 * axle.suspension_stiffness_n_per_m,
        damping_ns_per_m: 0.5 * axle.damping_ns_per_m,
        tyre_stiffness_n_per_m: 0.5 * axle.tyre_stiffness_n_per_m,
        ..*axle
    }
}

/// The full vehicle with the non-linear suspension, ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct FullNonlinear {
    wheels: [CornerElements; 4],
    /// Each wheel's `(x, y)` from the centre of gravity (m).
    positions: [(f64, f64); 4],
    /// Per axle, the anti-roll bar's `k_b/t²` (N/m).
    bars: [f64; 2],
    /// `m_s, J_y, J_x` and the four unsprung masses (half the axle's each).
    masses: [f64; DOF],
}

/// Where a run stands.
struct Run {
    t: f64,
    x: Vector,
    k1: Vector,
    forces: [WheelState; 4],
    locked: [usize; ELEMENTS],
    h: f64,
    steps: usize,
    tried: usize,
    budget: usize,
    switches: usize,
    touching: [[Option<f64>; 2]; 4],
    /// Finished contacts: wheel, stop (0 bump, 1 rebound), when.
    touched: Vec<(usize, usize, Span)>,
    /// The elements' arguments and rates at `x` where the last exact step ended there (the
    /// next one starts from them); `None` once anything else has moved the run.
    ends: Option<([f64; ELEMENTS], [f64; ELEMENTS])>,
}

/// One region's exact step and what checking it needs.
struct Region {
    step: Rc<RegionStep>,
    a: StateMatrix,
    b: RegionInput,
    lines: [(f64, f64); ELEMENTS],
    groups: [(f64, f64); ELEMENTS],
    /// The elements whose segment has a finite bound, the first `bounded_count`: only they
    /// can leave their segment (a constant spring or a bilateral linear tyre cannot).
    bounded: [usize; ELEMENTS],
    bounded_count: usize,
    /// Per element its group's bounds widened by the crossing tolerance, `±∞` where the
    /// group has none (the exact step's quick test).
    widened: [(f64, f64); ELEMENTS],
    /// The free motion's constant: the intercepts' part of the step on the flat road,
    /// `Γ₀·e₅` and `Γ₁·e₅`, added in that order (as the general step adds them).
    flat: [[f64; N]; 2],
}

impl Region {
    fn bounded(&self) -> &[usize] {
        &self.bounded[..self.bounded_count]
    }
}

/// The regions a run has met, by their segments (the step is the run's sample step), and the
/// one it is in: most samples stay in the region of the sample before, found without hashing.
#[derive(Default)]
struct Regions {
    seen: HashMap<[usize; ELEMENTS], Option<Rc<Region>>>,
    current: Option<([usize; ELEMENTS], Option<Rc<Region>>)>,
    /// The exact flow's series, filled where an element leaves its region in an interval.
    flow: Box<Flow<N, ELEMENTS>>,
}

/// Entries in this thread's cache of region steps before it is emptied.
const REGION_CACHE_CAPACITY: usize = 512;

/// The cache key: the region's system matrix, its input matrix and the step, bit for bit.
type RegionKey = [u64; N * N + N * REGION_INPUTS + 1];

thread_local! {
    /// Region steps by content, as the half-car keeps them: a sweep, a study or the interface
    /// re-running one vehicle at one time step meets the same regions every run, and each
    /// costs a matrix exponential of order [`REGION_AUGMENTED`].
    static REGION_STEPS: RefCell<HashMap<RegionKey, Option<Rc<RegionStep>>>> =
        RefCell::new(HashMap::new());
}

/// Forgets this thread's cached region steps of the full vehicle (a benchmark of a first run
/// calls it before each run).
pub fn clear_region_cache() {
    REGION_STEPS.with(|cache| cache.borrow_mut().clear());
}

/// The region step of `ẋ = A·x + B·v` over `h`, from this thread's cache or computed (and
/// kept); `None` where its exponential is not finite.
fn cached_step(a: &StateMatrix, b: &RegionInput, h: f64) -> Option<Rc<RegionStep>> {
    let mut key: RegionKey = [0; N * N + N * REGION_INPUTS + 1];
    for (k, v) in key.iter_mut().zip(
        a.iter()
            .chain(b.iter())
            .map(|v| v.to_bits())
            .chain([h.to_bits()]),
    ) {
        *k = v;
    }
    REGION_STEPS.with(|cache| {
        let mut cache = cache.borrow_mut();
        if let Some(step) = cache.get(&key) {
            return step.clone();
        }
        if cache.len() >= REGION_CACHE_CAPACITY {
            cache.clear();
        }
        let step = RegionStep::checked::<REGION_AUGMENTED>(a, b, h)
            .ok()
            .map(Rc::new);
        cache.insert(key, step.clone());
        step
    })
}

impl FullNonlinear {
    /// The model of a (valid) vehicle, its `[suspension]` section (or the defaults) on every
    /// wheel, with a tyre model.
    pub fn new(vehicle: &Vehicle, contact: TyreContact) -> FullNonlinear {
        let default = Suspension::default();
        let section = vehicle.suspension.as_ref().unwrap_or(&default);
        let loads = static_wheel_loads(vehicle);
        let w_f = vehicle.front_weight_fraction;
        let sprung = vehicle.sprung_mass_kg * GRAVITY_MPS2;
        let wheels = Corner::ALL.map(|corner| {
            let (part, sprung_n) = match corner.axle() {
                AxleSide::Front => (&section.front, w_f * sprung),
                AxleSide::Rear => (&section.rear, (1.0 - w_f) * sprung),
            };
            CornerElements::new(
                &half_axle(corner.axle_of(vehicle)),
                &halved(part),
                loads[corner.index()],
                0.5 * sprung_n,
                contact,
            )
        });
        let positions = wheel_positions(vehicle).map(|p| (p.x_m, p.y_m));
        let bar = |axle: &Axle| {
            let t = axle.track_width_m;
            axle.anti_roll_stiffness_nm_per_rad / (t * t)
        };
        let mut masses = [0.0; DOF];
        masses[0] = vehicle.sprung_mass_kg;
        masses[1] = vehicle.pitch_inertia_kgm2;
        masses[2] = vehicle.roll_inertia_kgm2;
        for corner in Corner::ALL {
            masses[corner.coordinate()] = 0.5 * corner.axle_of(vehicle).unsprung_mass_kg;
        }
        FullNonlinear {
            wheels,
            positions,
            bars: [bar(&vehicle.front), bar(&vehicle.rear)],
            masses,
        }
    }

    /// The gradient of wheel `i`'s compression in `q`.
    fn gradient(&self, i: usize) -> [f64; DOF] {
        let (x, y) = self.positions[i];
        let mut g = [0.0; DOF];
        g[0] = -1.0;
        g[1] = x;
        g[2] = -y;
        g[3 + i] = 1.0;
        g
    }

    /// Every element's argument: per wheel compression, its rate, the stop deflections and
    /// the tyre compression.
    #[inline]
    fn arguments(&self, x: &[f64], road: Road) -> [f64; ELEMENTS] {
        let mut args = [0.0; ELEMENTS];
        for (i, w) in self.wheels.iter().enumerate() {
            let (px, py) = self.positions[i];
            let s = x[3 + i] - x[0] + px * x[1] - py * x[2];
            let v = x[DOF + 3 + i] - x[DOF] + px * x[DOF + 1] - py * x[DOF + 2];
            let e = &mut args[i * PER..(i + 1) * PER];
            e[SPRING] = s;
            e[DAMPER] = v;
            e[BUMP] = s - w.bump_travel_m();
            e[REBOUND] = -s - w.rebound_travel_m();
            e[TYRE] = road[i] - x[3 + i];
        }
        args
    }

    fn regions(&self, x: &[f64], road: Road) -> [usize; ELEMENTS] {
        let args = self.arguments(x, road);
        std::array::from_fn(|e| self.wheels[e / PER].segment(e % PER, args[e]))
    }

    /// The bars' push on each wheel, from the compressions in `args`.
    #[inline]
    fn bar_push(&self, args: &[f64; ELEMENTS]) -> [f64; 4] {
        let c = |i: usize| args[i * PER + SPRING];
        let front = self.bars[0] * (c(0) - c(1));
        let rear = self.bars[1] * (c(2) - c(3));
        [front, -front, rear, -rear]
    }

    /// The accelerations of the coordinates from each wheel's push and tyre force.
    #[inline]
    fn accelerations(&self, forces: &[WheelState; 4], d: &mut [f64]) {
        let m = &self.masses;
        let (mut fz, mut mt, mut mp) = (0.0, 0.0, 0.0);
        for (i, f) in forces.iter().enumerate() {
            let (px, py) = self.positions[i];
            fz += f.push;
            mt -= px * f.push;
            mp += py * f.push;
            d[DOF + 3 + i] = (f.tyre - f.push) / m[3 + i];
        }
        d[DOF] = fz / m[0];
        d[DOF + 1] = mt / m[1];
        d[DOF + 2] = mp / m[2];
    }

    /// The derivative of the state with every element in its locked region.
    #[inline]
    fn derivative(
        &self,
        x: &Vector,
        road: Road,
        locked: &[usize; ELEMENTS],
    ) -> (Vector, [WheelState; 4]) {
        let args = self.arguments(x, road);
        let bars = self.bar_push(&args);
        let mut forces = [WheelState::default(); 4];
        for (i, w) in self.wheels.iter().enumerate() {
            let e = &args[i * PER..(i + 1) * PER];
            let r = &locked[i * PER..(i + 1) * PER];
            let v = e[DAMPER];
            let [bump_damping, rebound_damping] = w.stop_damping();
            let stop = |k: usize, damping: f64, rate: f64| {
                (w.eval(k, e[k], r[k]) * (1.0 + damping * rate)).max(0.0)
            };
            let bump = stop(BUMP, bump_damping, v);
            let rebound = stop(REBOUND, rebound_damping, -v);
            let damper = w.eval(DAMPER, v, r[DAMPER]);
            let spring = w.eval(SPRING, e[SPRING], r[SPRING]);
            forces[i] = WheelState {
                push: spring + damper + bump - rebound + bars[i],
                tyre: w.eval(TYRE, e[TYRE], r[TYRE]),
                bump,
                rebound,
                damper,
                velocity: v,
                bump_deflection: e[BUMP],
                rebound_deflection: e[REBOUND],
            };
        }
        let mut d = [0.0; DIM];
        d[..DOF].copy_from_slice(&x[DOF..N]);
        self.accelerations(&forces, &mut d);
        for (i, f) in forces.iter().enumerate() {
            let q = N + i * Q_WHEEL;
            let (pb, prb) = (f.bump * f.velocity, -f.rebound * f.velocity);
            d[q] = pb.max(0.0);
            d[q + 1] = pb;
            d[q + 2] = prb.max(0.0);
            d[q + 3] = prb;
            d[q + 4] = f.damper * f.velocity;
        }
        (d, forces)
    }

    /// Runs from rest over the sampled road under each wheel (sample times `t_s`, one road
    /// sample per wheel and time, [`Corner`] order) and fills the tracked series (as the
    /// linear full vehicle, all [`TRACKED`] of them), the contact switches and the forces.
    pub fn run_into(
        &self,
        t_s: &[f64],
        roads: [&[f64]; 4],
        outputs: &mut [Vec<f64>; TRACKED],
        events: &mut Vec<CornerEvent>,
        record: &mut FullSuspensionForces,
    ) -> Result<()> {
        let n = t_s.len();
        assert!(
            roads.iter().all(|r| r.len() == n),
            "one road sample per wheel and time"
        );
        for series in outputs.iter_mut() {
            series.clear();
            series.reserve(n);
        }
        events.clear();
        *record = FullSuspensionForces::default();
        for (w, model) in record.wheels.iter_mut().zip(&self.wheels) {
            for stop in [&mut w.bump_stop, &mut w.rebound_stop] {
                stop.strike_force_n = model.strike_force_n();
            }
            for series in [
                &mut w.stop_force_n,
                &mut w.damper_force_n,
                &mut w.tyre_load_n,
            ] {
                series.reserve(n);
            }
        }
        let nonzero = |k: usize| roads.iter().any(|r| r[k] != 0.0);
        let first_input = (0..n).position(nonzero).unwrap_or(n);
        let start = first_input.saturating_sub(1);
        let flat_from = (0..n).rposition(nonzero).map_or(0, |i| i + 1);
        let x = [0.0; DIM];
        let zero = [0.0; 4];
        let locked = self.regions(&x, zero);
        let (k1, forces) = self.derivative(&x, zero, &locked);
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
            touching: [[None; 2]; 4],
            touched: Vec::new(),
            ends: None,
        };
        for &t in &t_s[..start] {
            self.push_sample(&run, outputs, record, t);
        }
        let mut regions = Regions::default();
        for k in start..n {
            self.push_sample(&run, outputs, record, t_s[k]);
            if k + 1 == n {
                break;
            }
            let (u0, u1) = if k >= flat_from {
                (zero, zero)
            } else {
                (roads.map(|r| r[k]), roads.map(|r| r[k + 1]))
            };
            let (t0, t1) = (t_s[k], t_s[k + 1]);
            match self.exact_interval(&mut run, &mut regions, dt, t0, t1, u0, u1) {
                Exact::Stepped => {}
                Exact::Leaves => self.flow_interval(
                    &mut run,
                    &mut regions,
                    dt,
                    (t0, t1),
                    (u0, u1),
                    events,
                    record,
                )?,
                Exact::NotLinear => self.interval(&mut run, t0, t1, u0, u1, events, record)?,
            }
        }
        let end = t_s.last().copied().unwrap_or(0.0);
        for &(wheel, which, span) in &run.touched {
            let w = &mut record.wheels[wheel];
            let stop = if which == 0 {
                &mut w.bump_stop
            } else {
                &mut w.rebound_stop
            };
            stop.contacts.push(span);
        }
        for (i, w) in record.wheels.iter_mut().enumerate() {
            for (stop, since) in [&mut w.bump_stop, &mut w.rebound_stop]
                .into_iter()
                .zip(run.touching[i])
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
            let q = N + i * Q_WHEEL;
            w.bump_stop.energy_absorbed_j = run.x[q];
            w.bump_stop.energy_dissipated_j = run.x[q + 1];
            w.rebound_stop.energy_absorbed_j = run.x[q + 2];
            w.rebound_stop.energy_dissipated_j = run.x[q + 3];
            w.damper.energy_dissipated_j = run.x[q + 4];
        }
        record.steps = run.steps;
        record.switches = run.switches;
        Ok(())
    }

    fn push_sample(
        &self,
        run: &Run,
        outputs: &mut [Vec<f64>; TRACKED],
        record: &mut FullSuspensionForces,
        t: f64,
    ) {
        let x = &run.x;
        let d = &run.k1;
        let degrees = 1f64.to_degrees();
        outputs[0].push(d[DOF]);
        outputs[1].push(x[1] * degrees);
        outputs[2].push(x[2] * degrees);
        outputs[3].push(x[DOF + 2] * degrees);
        for i in 0..4 {
            let (px, py) = self.positions[i];
            outputs[4 + i].push(x[3 + i] - x[0] + px * x[1] - py * x[2]);
        }
        outputs[8].push(x[0]);
        outputs[9].push(d[DOF + 1]);
        outputs[10].push(d[DOF + 2]);
        for (i, w) in record.wheels.iter_mut().enumerate() {
            let f = &run.forces[i];
            w.stop_force_n.push(f.bump - f.rebound);
            w.damper_force_n.push(f.damper);
            w.tyre_load_n.push(self.wheels[i].static_load_n() + f.tyre);
            note_peaks(w, f, t);
        }
    }

    /// True when every element's formula in its region is linear and no stop pushes.
    fn linear_region(&self, locked: &[usize; ELEMENTS]) -> bool {
        (0..ELEMENTS).all(|e| {
            let line = self.wheels[e / PER].line(e % PER, locked[e]);
            match e % PER {
                BUMP | REBOUND => line == Some((0.0, 0.0)),
                _ => line.is_some(),
            }
        })
    }

    /// The region's linear system `ẋ = A·x + B·[z_r,FL … z_r,RR, 1]`.
    fn region_system(&self, locked: &[usize; ELEMENTS]) -> (StateMatrix, RegionInput) {
        let mut a = StateMatrix::zeros();
        let mut b = RegionInput::zeros();
        for i in 0..DOF {
            a[(i, DOF + i)] = 1.0;
        }
        let m = &self.masses;
        for (i, w) in self.wheels.iter().enumerate() {
            let line = |k: usize| w.line(k, locked[i * PER + k]).unwrap_or((0.0, 0.0));
            let (ks, cs) = line(SPRING);
            let (kd, cd) = line(DAMPER);
            let (kt, ct) = line(TYRE);
            let g = self.gradient(i);
            // The push ks·c + kd·ċ + cs + cd acts on coordinate j with −g_j.
            for j in 0..DOF {
                if g[j] == 0.0 {
                    continue;
                }
                let scale = -g[j] / m[j];
                for col in 0..DOF {
                    a[(DOF + j, col)] += scale * ks * g[col];
                    a[(DOF + j, DOF + col)] += scale * kd * g[col];
                }
                b[(DOF + j, 4)] += scale * (cs + cd);
            }
            let c = 3 + i;
            a[(DOF + c, c)] -= kt / m[c];
            b[(DOF + c, i)] += kt / m[c];
            b[(DOF + c, 4)] += ct / m[c];
        }
        for (axle, (l, r)) in [(0, 1), (2, 3)].into_iter().enumerate() {
            let bar = self.bars[axle];
            if bar == 0.0 {
                continue;
            }
            let (gl, gr) = (self.gradient(l), self.gradient(r));
            let d: [f64; DOF] = std::array::from_fn(|j| gl[j] - gr[j]);
            for j in 0..DOF {
                for col in 0..DOF {
                    a[(DOF + j, col)] -= d[j] / m[j] * bar * d[col];
                }
            }
        }
        (a, b)
    }

    fn region(
        &self,
        regions: &mut Regions,
        locked: &[usize; ELEMENTS],
        h: f64,
    ) -> Option<Rc<Region>> {
        if let Some((current, region)) = &regions.current
            && current == locked
        {
            return region.clone();
        }
        if let Some(found) = regions.seen.get(locked) {
            regions.current = Some((*locked, found.clone()));
            return found.clone();
        }
        let made = if self.linear_region(locked) {
            let (a, b) = self.region_system(locked);
            cached_step(&a, &b, h).map(|step| {
                let segments: [(f64, f64); ELEMENTS] =
                    std::array::from_fn(|e| self.wheels[e / PER].bounds(e % PER, locked[e]));
                let mut bounded = [0; ELEMENTS];
                let mut bounded_count = 0;
                for (e, &(lo, hi)) in segments.iter().enumerate() {
                    if lo.is_finite() || hi.is_finite() {
                        bounded[bounded_count] = e;
                        bounded_count += 1;
                    }
                }
                let groups: [(f64, f64); ELEMENTS] =
                    std::array::from_fn(|e| self.wheels[e / PER].group(e % PER, locked[e]).1);
                let widened = groups.map(|(lo, hi)| {
                    if lo.is_finite() || hi.is_finite() {
                        (lo - CROSSING_TOLERANCE, hi + CROSSING_TOLERANCE)
                    } else {
                        (f64::NEG_INFINITY, f64::INFINITY)
                    }
                });
                let flat = [&step.gamma0, &step.gamma1]
                    .map(|gamma| std::array::from_fn(|r| gamma[(r, REGION_INPUTS - 1)]));
                Rc::new(Region {
                    step,
                    a,
                    b,
                    lines: std::array::from_fn(|e| {
                        self.wheels[e / PER]
                            .line(e % PER, locked[e])
                            .unwrap_or((0.0, 0.0))
                    }),
                    groups,
                    bounded,
                    bounded_count,
                    widened,
                    flat,
                })
            })
        } else {
            None
        };
        regions.seen.insert(*locked, made.clone());
        regions.current = Some((*locked, made.clone()));
        made
    }

    /// The rates of the elements' arguments at state `x` with derivative `d`.
    #[inline]
    fn rates(&self, x: &[f64], d: &[f64], road_rate: Road) -> [f64; ELEMENTS] {
        let mut rates = [0.0; ELEMENTS];
        for i in 0..4 {
            let (px, py) = self.positions[i];
            let v = x[DOF + 3 + i] - x[DOF] + px * x[DOF + 1] - py * x[DOF + 2];
            let dv = d[DOF + 3 + i] - d[DOF] + px * d[DOF + 1] - py * d[DOF + 2];
            let r = &mut rates[i * PER..(i + 1) * PER];
            r[SPRING] = v;
            r[DAMPER] = dv;
            r[BUMP] = v;
            r[REBOUND] = -v;
            r[TYRE] = road_rate[i] - x[DOF + 3 + i];
        }
        rates
    }

    /// Steps over one sample interval exactly when the run is in a linear region and stays in
    /// it (every element's argument at the end and on its cubic Hermite interpolant within its
    /// region's formula, up to the crossing tolerance); otherwise the run is untouched and the
    /// outcome says whether the region is linear (an element leaves it: [`Exact::Leaves`]).
    /// Compiled for AVX2 where the CPU has it (the same rounding either way: no fused
    /// multiply–add is formed, every sum runs in the same order).
    #[allow(clippy::too_many_arguments)]
    fn exact_interval(
        &self,
        run: &mut Run,
        regions: &mut Regions,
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
                model: &FullNonlinear,
                run: &mut Run,
                regions: &mut Regions,
                dt: f64,
                t0: f64,
                t1: f64,
                u0: Road,
                u1: Road,
            ) -> Exact {
                model.exact_interval_inline(run, regions, dt, t0, t1, u0, u1)
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                return unsafe { avx2(self, run, regions, dt, t0, t1, u0, u1) };
            }
        }
        self.exact_interval_inline(run, regions, dt, t0, t1, u0, u1)
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn exact_interval_inline(
        &self,
        run: &mut Run,
        regions: &mut Regions,
        dt: f64,
        t0: f64,
        t1: f64,
        u0: Road,
        u1: Road,
    ) -> Exact {
        let mut h = t1 - t0;
        if (h - dt).abs() <= 1e-9 * dt {
            h = dt;
        } else {
            return Exact::NotLinear;
        }
        let Some(region) = self.region(regions, &run.locked, h) else {
            return Exact::NotLinear;
        };
        // On the flat road only the intercepts drive the step: `Γ₀·e₅` and `Γ₁·e₅` are added
        // as the general step adds them (its other inputs are zeros), so the sums are the same.
        let flat = u0 == [0.0; 4] && u1 == [0.0; 4];
        let v0 = [u0[0], u0[1], u0[2], u0[3], 1.0];
        let v1 = [u1[0], u1[1], u1[2], u1[3], 1.0];
        let mut x1 = run.x;
        {
            let mut next = [0.0; N];
            accumulate(&mut next, region.step.phi.as_slice(), &run.x[..N]);
            if flat {
                for (n, (g0, g1)) in next
                    .iter_mut()
                    .zip(region.flat[0].iter().zip(&region.flat[1]))
                {
                    *n = *n + g0 + g1;
                }
            } else {
                accumulate(&mut next, region.step.gamma0.as_slice(), &v0);
                accumulate(&mut next, region.step.gamma1.as_slice(), &v1);
            }
            x1[..N].copy_from_slice(&next);
        }
        let args1 = self.arguments(&x1, u1);
        // The accelerations: rows DOF.. of `A·x₁ + B·v₁` (the rows above are the velocities).
        let mut d1 = [0.0; DIM];
        d1[..DOF].copy_from_slice(&x1[DOF..N]);
        {
            let mut acc = [0.0; DOF];
            let lower = |acc: &mut [f64; DOF], matrix: &[f64], x: &[f64]| {
                for (column, &xc) in matrix.chunks_exact(N).zip(x) {
                    for (a, &m) in acc.iter_mut().zip(&column[DOF..]) {
                        *a += m * xc;
                    }
                }
            };
            lower(&mut acc, region.a.as_slice(), &x1[..N]);
            lower(&mut acc, region.b.as_slice(), &v1);
            d1[DOF..N].copy_from_slice(&acc);
        }
        let bars = self.bar_push(&args1);
        let mut forces = [WheelState::default(); 4];
        for (i, f) in forces.iter_mut().enumerate() {
            let base = i * PER;
            let line = |k: usize| {
                let (slope, c) = region.lines[base + k];
                slope * args1[base + k] + c
            };
            let damper = line(DAMPER);
            let v = args1[base + DAMPER];
            *f = WheelState {
                push: line(SPRING) + damper + bars[i],
                tyre: line(TYRE),
                bump: 0.0,
                rebound: 0.0,
                damper,
                velocity: v,
                bump_deflection: args1[base + BUMP],
                rebound_deflection: args1[base + REBOUND],
            };
            d1[N + i * Q_WHEEL + 4] = damper * v;
        }
        let road_rate: Road = std::array::from_fn(|i| (u1[i] - u0[i]) / h);
        // The arguments and rates at the start: the last exact step's end where the run has
        // not moved since (the tyres' rates then read this interval's road).
        let (args0, rates0) = match run.ends {
            Some((args, mut rates)) => {
                for i in 0..4 {
                    rates[i * PER + TYRE] = road_rate[i] - run.x[DOF + 3 + i];
                }
                (args, rates)
            }
            None => (
                self.arguments(&run.x, u0),
                self.rates(&run.x, &run.k1, road_rate),
            ),
        };
        let rates1 = self.rates(&x1, &d1, road_rate);
        // Every element inside its group at the end and on the cubic Hermite interpolant:
        // first the interpolant's quick test for all elements at once, without branches
        // ([`hermite_within`]'s, on the widened bounds; an unbounded group passes, a NaN
        // fails), and only where it fails the test element by element.
        let mut quick = true;
        for e in 0..ELEMENTS {
            let (lo, hi) = region.widened[e];
            let (a0, a1) = (args0[e], args1[e]);
            let slack = 4.0 / 27.0 * ((h * rates0[e]).abs() + (h * rates1[e]).abs());
            quick &=
                (a0 - slack >= lo) & (a1 - slack >= lo) & (a0 + slack <= hi) & (a1 + slack <= hi);
        }
        if !quick {
            for &e in region.bounded() {
                let arg = args1[e];
                let (lo, hi) = region.groups[e];
                if arg < lo - CROSSING_TOLERANCE || arg > hi + CROSSING_TOLERANCE {
                    return Exact::Leaves;
                }
            }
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
        }
        // A breakpoint between equal formulas passed: the element moves to that segment.
        let mut locked = run.locked;
        let changes =
            self.move_within_groups(&mut locked, &args1, region.bounded().iter().copied());
        for i in 0..4 {
            let e = i * PER + DAMPER;
            let (k, c) = region.lines[e];
            let (s0, s1) = (args0[e], args1[e]);
            let (m0, m1) = (h * rates0[e], h * rates1[e]);
            let mut energy = 0.0;
            for (w, h00, h10, h01, h11) in GAUSS_HERMITE {
                let v = h00 * s0 + h10 * m0 + h01 * s1 + h11 * m1;
                energy += w * (k * v + c) * v;
            }
            x1[N + i * Q_WHEEL + 4] += h * energy;
        }
        run.x = x1;
        run.k1 = d1;
        run.forces = forces;
        run.locked = locked;
        run.t = t1;
        run.steps += 1;
        run.switches += changes;
        run.ends = Some((args1, rates1));
        Exact::Stepped
    }

    /// Steps a sample interval in which an element leaves its linear region on the region's
    /// exact flow, as the half-car does ([`Flow`]): the earliest crossing of any element is
    /// located on the flow, the run moves there exactly, the element switches region and the
    /// interval goes on on the new region's flow; where the new region is not linear (a stop
    /// touched) the rest goes to the Dormand–Prince pair from the touch on. The dampers'
    /// energy on each piece is the 3-point Gauss–Legendre quadrature of `F·ċ` on the flow.
    #[allow(clippy::too_many_arguments)]
    fn flow_interval(
        &self,
        run: &mut Run,
        regions: &mut Regions,
        dt: f64,
        (t0, t1): (f64, f64),
        (u0, u1): (Road, Road),
        events: &mut Vec<CornerEvent>,
        record: &mut FullSuspensionForces,
    ) -> Result<()> {
        let mut h = t1 - t0;
        if (h - dt).abs() <= 1e-9 * dt {
            h = dt;
        }
        let road_rate: Road = std::array::from_fn(|i| (u1[i] - u0[i]) / (t1 - t0));
        let road = |t: f64| -> Road {
            let tau = t - t0;
            std::array::from_fn(|i| u0[i] + road_rate[i] * tau)
        };
        // Time from the interval's start, where the run stands.
        let mut at = 0.0;
        run.ends = None;
        for _ in 0..=MAX_FLOW_CROSSINGS {
            let Some(region) = self.region(regions, &run.locked, h) else {
                break;
            };
            let span = h - at;
            let here = if at == 0.0 { u0 } else { road(t0 + at) };
            let flow = &mut *regions.flow;
            if !flow.fill(self, &region, &run.x, here, road_rate, span) {
                break;
            }
            let flow = &*flow;
            let first = flow.first_crossing(region.bounded(), &region.groups, span);
            let sigma = first.map_or(span, |(_, s)| s);
            // Move along the flow to the crossing (or the interval's end).
            let x = flow.at(sigma);
            for i in 0..4 {
                let e = i * PER + DAMPER;
                run.x[N + i * Q_WHEEL + 4] += flow.damper_energy(e, region.lines[e], sigma);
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
            for (w, f) in record.wheels.iter_mut().zip(&run.forces) {
                note_peaks(w, f, t);
            }
        }
        // The rest of the interval in a region that is not linear (or too fast for the series).
        self.interval(run, t0, t1, u0, u1, events, record)
    }

    /// Moves every element but `except` whose argument has passed into another segment of
    /// its group of equal formulas (a breakpoint between equal lines) into that segment.
    fn resegment(&self, run: &mut Run, road: Road, except: usize) {
        let args = self.arguments(&run.x, road);
        run.switches += self.move_within_groups(
            &mut run.locked,
            &args,
            (0..ELEMENTS).filter(|&e| e != except),
        );
    }

    /// Moves each of `elements` whose argument in `args` has left its segment in `locked` into
    /// the segment it is in, where that has the same formula (a breakpoint between equal
    /// lines); how many moved.
    fn move_within_groups(
        &self,
        locked: &mut [usize; ELEMENTS],
        args: &[f64; ELEMENTS],
        elements: impl Iterator<Item = usize>,
    ) -> usize {
        let mut moved = 0;
        for e in elements {
            let (w, kind, arg) = (&self.wheels[e / PER], e % PER, args[e]);
            let (lo, hi) = w.bounds(kind, locked[e]);
            if arg < lo || arg >= hi {
                let segment = w.segment(kind, arg);
                if w.group(kind, segment).0 == w.group(kind, locked[e]).0 {
                    locked[e] = segment;
                    moved += 1;
                }
            }
        }
        moved
    }

    /// Advances over one sample interval with the Dormand–Prince pair, from where the run
    /// stands (the interval's start, or a crossing located on the exact flow) to its end, the
    /// road linear from `u0` at `t0` to `u1` at `t1`.
    #[allow(clippy::too_many_arguments)]
    fn interval(
        &self,
        run: &mut Run,
        t0: f64,
        t1: f64,
        u0: Road,
        u1: Road,
        events: &mut Vec<CornerEvent>,
        record: &mut FullSuspensionForces,
    ) -> Result<()> {
        let span = t1 - t0;
        let rate: Road = std::array::from_fn(|i| (u1[i] - u0[i]) / span);
        let road = |t: f64| -> Road {
            let tau = t - t0;
            std::array::from_fn(|i| u0[i] + rate[i] * tau)
        };
        let mut steps = 0;
        while t1 - run.t > 1e-12 * span {
            steps += 1;
            if steps > MAX_STEPS_PER_SAMPLE {
                return Err(Error::numerical(format!(
                    "the non-linear suspension needed more than {MAX_STEPS_PER_SAMPLE} steps between two samples near {t0:.4} s; check the vehicle's suspension tables and stops"
                )));
            }
            self.step(run, t1 - run.t, span, &road, events)?;
            for (w, f) in record.wheels.iter_mut().zip(&run.forces) {
                note_peaks(w, f, run.t);
            }
        }
        run.t = t1;
        Ok(())
    }

    /// One accepted step of at most `max_h` (shorter where an element leaves its region).
    fn step(
        &self,
        run: &mut Run,
        max_h: f64,
        span: f64,
        road: &impl Fn(f64) -> Road,
        events: &mut Vec<CornerEvent>,
    ) -> Result<()> {
        for _ in 0..MAX_STEPS_PER_SAMPLE {
            run.tried += 1;
            if run.tried > run.budget {
                return Err(Error::numerical(format!(
                    "the non-linear suspension of this vehicle moves too fast for its integrator ({} steps by {:.4} s, steps of {} µs); its stiffest element (a stop, the tyre, or strong damping on a light wheel) needs a softer value, or use the linear suspension",
                    run.tried - 1,
                    run.t,
                    num(run.h * 1e6)
                )));
            }
            let mut h = run.h.min(max_h);
            if max_h - h < 1e-9 * span {
                h = max_h;
            }
            let trial = self.trial(run, h, road);
            let err = error_norm((&run.x, &trial.x, &trial.err), N, RELATIVE_TOLERANCE, |i| {
                ABSOLUTE_TOLERANCE[i / DOF]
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
            if let Some((element, sigma)) = self.first_crossing(run, &trial, h, road) {
                let hs = (sigma * h).max(1e-15 * span).min(h);
                let retaken;
                let cut = if hs < h {
                    retaken = self.trial(run, hs, road);
                    &retaken
                } else {
                    &trial
                };
                accept(run, cut, hs);
                let t_new = run.t;
                self.switch(run, element, road(t_new), events, t_new);
                let (k1, forces) = self.derivative(&run.x, road(t_new), &run.locked);
                run.k1 = k1;
                run.forces = forces;
                run.switches += 1;
                run.h = h.max(hs);
            } else {
                accept(run, &trial, h);
                run.h = (h * grow).min(MAX_STEP_S);
            }
            return Ok(());
        }
        Err(Error::numerical(format!(
            "the non-linear suspension's step fell below any useful size near {:.4} s; check the vehicle's suspension tables and stops",
            run.t
        )))
    }

    /// Moves `element` into the region it has crossed into, recording a stop touch or release
    /// and a tyre leaving or regaining the road.
    fn switch(
        &self,
        run: &mut Run,
        element: usize,
        road: Road,
        events: &mut Vec<CornerEvent>,
        t: f64,
    ) {
        let args = self.arguments(&run.x, road);
        let (wheel, kind) = (element / PER, element % PER);
        let w = &self.wheels[wheel];
        let old = run.locked[element];
        let (lo, hi) = w.bounds(kind, old);
        let mut new = w.segment(kind, args[element]);
        if new == old {
            let arg = args[element];
            new = if arg - lo < hi - arg {
                old.saturating_sub(1)
            } else {
                (old + 1).min(w.segments(kind) - 1)
            };
        }
        run.locked[element] = new;
        if kind == TYRE && w.unilateral() && (old == 0) != (new == 0) {
            events.push(CornerEvent {
                wheel: Corner::ALL[wheel],
                change: if new == 0 {
                    ContactChange::LiftOff
                } else {
                    ContactChange::Landing
                },
                time_s: t,
            });
        }
        if kind == BUMP || kind == REBOUND {
            let which = usize::from(kind == REBOUND);
            let slot = &mut run.touching[wheel][which];
            match (old == 0, new == 0) {
                (true, false) => *slot = Some(t),
                (false, true) => {
                    if let Some(start_s) = slot.take() {
                        run.touched.push((wheel, which, Span { start_s, end_s: t }));
                    }
                }
                _ => {}
            }
        }
    }

    fn trial(&self, run: &Run, h: f64, road: &impl Fn(f64) -> Road) -> Trial {
        dopri::trial(&run.x, run.k1, run.t, h, |y: &Vector, tt: f64| {
            self.derivative(y, road(tt), &run.locked)
        })
    }

    /// The earliest element to leave its region during the step, and the share of the step
    /// just past where it does.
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
                let (lo, hi) = self.wheels[e / PER].bounds(e % PER, run.locked[e]);
                (args[e] - lo).min(hi - args[e])
            },
        )
    }
}

impl Flow<N, ELEMENTS> {
    /// Sets this to the flow of `region` from `x0` with the road under the wheels at `road`,
    /// rising at `road_rate`, over `span` ([`Flow::fill_states`]), and each element's argument
    /// series from it with the wheels' positions, travels and the road (as
    /// [`FullNonlinear::arguments`] forms them); false where the series does not converge.
    fn fill(
        &mut self,
        model: &FullNonlinear,
        region: &Region,
        x0: &[f64],
        road: Road,
        road_rate: Road,
        span: f64,
    ) -> bool {
        let v0 = [road[0], road[1], road[2], road[3], 1.0];
        let dv = [road_rate[0], road_rate[1], road_rate[2], road_rate[3], 0.0];
        if !self.fill_states(region.a.as_slice(), region.b.as_slice(), x0, &v0, &dv, span) {
            return false;
        }
        let (c, terms) = (&self.c, self.terms);
        let p = &mut self.p;
        for (i, w) in model.wheels.iter().enumerate() {
            let (px, py) = model.positions[i];
            let base = i * PER;
            for (k, ck) in c.iter().enumerate().take(terms) {
                let s = ck[3 + i] - ck[0] + px * ck[1] - py * ck[2];
                let v = ck[DOF + 3 + i] - ck[DOF] + px * ck[DOF + 1] - py * ck[DOF + 2];
                p[base + SPRING][k] = s;
                p[base + DAMPER][k] = v;
                p[base + BUMP][k] = s;
                p[base + REBOUND][k] = -s;
                p[base + TYRE][k] = -ck[3 + i];
            }
            p[base + BUMP][0] -= w.bump_travel_m();
            p[base + REBOUND][0] -= w.rebound_travel_m();
            p[base + TYRE][0] += road[i];
            p[base + TYRE][1] += road_rate[i];
        }
        true
    }
}

fn accept(run: &mut Run, trial: &Trial, h: f64) {
    run.x = trial.x;
    run.ends = None;
    run.k1 = trial.k[6];
    run.forces = trial.forces;
    run.t += h;
    run.steps += 1;
}

/// One Dormand–Prince step, not yet accepted.
type Trial = dopri::Trial<DIM, [WheelState; 4]>;

use crate::model::nonlinear::dopri::{self, error_norm};
