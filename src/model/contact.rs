//! Tyre–road contact: the paper's linear tyre, and a unilateral tyre that pushes but never pulls.
//!
//! The paper's point-contact tyre is a linear spring, so its load `F₀ + k₂·(z_r − z_u)` goes
//! negative when the wheel rises off the road faster than the road falls away: the model then
//! pulls the wheel down as if glued to the road. With [`TyreContact::Unilateral`] the tyre load
//! is `max(0, F₀ + k₂·(z_r − z_u))` instead: the wheel flies and lands.
//!
//! The unilateral model is piecewise linear with four contact states (each wheel on or off the
//! road). In each state it is a linear system, with the airborne tyre's spring removed and its
//! static load `F₀` acting on the wheel as a constant force (coordinates are measured from static
//! equilibrium, and an airborne tyre no longer carries that load). Each state is integrated
//! exactly, like the linear model (first-order-hold exponential, see
//! [`crate::model::discretization::Discretization`], one shared [`FohStep`]). A switch happens where a tyre's linear load
//! crosses zero; it is located inside the time step by a safeguarded Newton iteration on the
//! exact flow (started from the cubic Hermite interpolant of the load over the step), and the
//! step is continued from there in the new state. The load is continuous across a switch, so
//! nothing jumps.
//!
//! The method is written once, in `ContactModes`, for any number of wheels and states: the
//! half-car's two wheels here, the full vehicle's four in `fullcar::contact`.

use nalgebra::{Const, DimMin, SMatrix, SVector};
use serde::Serialize;

use crate::error::Result;
use crate::model::discretization::{Discretization, FohStep, RunWork, flat_after};
use crate::model::halfcar::{DOF, HalfCar, Matrix4, STATES, State, TRACKED, TrackedMatrix};
use crate::model::vehicle::{StaticLoads, Vehicle};

/// How the tyre meets the road.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TyreContact {
    /// The paper's linear point-contact tyre; intervals where its load would be negative (the
    /// wheel would have left the road) are flagged, since the model is not valid there.
    #[default]
    Linear,
    /// A tyre that pushes but never pulls: the wheel leaves the road and lands again.
    Unilateral,
}

impl TyreContact {
    /// Both modes, the default first.
    pub const ALL: [TyreContact; 2] = [TyreContact::Linear, TyreContact::Unilateral];

    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            TyreContact::Linear => "linear",
            TyreContact::Unilateral => "unilateral",
        }
    }
}

/// One of the half-car's two wheels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Wheel {
    /// The front wheel.
    Front,
    /// The rear wheel.
    Rear,
}

impl Wheel {
    /// Both wheels, front first.
    pub const BOTH: [Wheel; 2] = [Wheel::Front, Wheel::Rear];

    /// `front` or `rear`.
    pub fn name(self) -> &'static str {
        match self {
            Wheel::Front => "front",
            Wheel::Rear => "rear",
        }
    }

    fn index(self) -> usize {
        self as usize
    }

    /// Index of the wheel's coordinate in `q = [z_s, θ, z_uf, z_ur]`.
    fn coordinate(self) -> usize {
        2 + self.index()
    }
}

/// A wheel leaving or regaining the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactChange {
    /// The tyre load fell to zero and the wheel left the road.
    LiftOff,
    /// The wheel came back down onto the road.
    Landing,
}

/// When a wheel left or regained the road (unilateral contact).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactEvent {
    /// Which wheel.
    pub wheel: Wheel,
    /// Leaving or landing.
    pub change: ContactChange,
    /// When (s from the start of the run).
    pub time_s: f64,
}

/// Largest number of contact switches within one time step before the step is finished in the
/// state reached (a wheel grazing the road could otherwise switch without end).
const MAX_SWITCHES_PER_STEP: usize = 8;
/// A switch is located to within this share of the wheel's static load (N/N): about 4 µN for a
/// car, which places it to well under a nanosecond.
const SWITCH_TOLERANCE: f64 = 1e-9;
/// Newton iterations allowed when locating one switch (it converges in two or three).
const MAX_LOCATE_ITERATIONS: usize = 60;

/// A vehicle model whose tyres can leave the road, as [`ContactModes`] needs it: `S` states
/// (the coordinates, then their rates) and `W` tyres, each the spring of one road input.
pub(crate) trait TyreSprings<const S: usize, const W: usize>: Clone {
    /// Removes the tyre spring of the road input `wheel`, which acts on `coordinate`.
    fn remove_tyre(&mut self, wheel: usize, coordinate: usize, stiffness_n_per_m: f64);
    /// The state-space matrices A and B, the inputs the road under each wheel.
    fn matrices(&self) -> (SMatrix<f64, S, S>, SMatrix<f64, S, W>);
    /// The mass (or inertia) of a coordinate: its entry on the diagonal of M.
    fn mass_of(&self, coordinate: usize) -> f64;
}

/// One contact state: its continuous-time matrices and its discretization for the full step.
#[derive(Debug, Clone, PartialEq)]
struct Mode<const S: usize, const I: usize> {
    a: SMatrix<f64, S, S>,
    b: SMatrix<f64, S, I>,
    step: FohStep<I, S>,
}

/// The contact states of a vehicle with `W` tyres and `S` states, each discretized for one time
/// step; in state `mode`, wheel `i` is airborne where bit `i` is set. A state's `I` = `W` + 1
/// inputs are the road under each wheel and a constant 1 that carries the static load an
/// airborne tyre no longer supports; `AUG` = `S` + 2·`I` is the size of its augmented exponent.
/// The half-car ([`Unilateral`]) and the full vehicle run on it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ContactModes<const S: usize, const W: usize, const I: usize, const AUG: usize> {
    time_step_s: f64,
    modes: Vec<Mode<S, I>>,
    static_load_n: [f64; W],
    tyre_stiffness_n_per_m: [f64; W],
    /// Each wheel's coordinate in `q` (its rate is `S/2` further on in the state).
    coordinates: [usize; W],
}

/// A located contact switch: which wheel, how long after the sub-step's start, and the state
/// there.
struct Switch<const S: usize> {
    wheel: usize,
    after_s: f64,
    state: SVector<f64, S>,
}

fn airborne(mode: usize, wheel: usize) -> bool {
    mode & (1 << wheel) != 0
}

impl<const S: usize, const W: usize, const I: usize, const AUG: usize> ContactModes<S, W, I, AUG>
where
    Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
{
    /// Builds every contact state of `base` for a time step, each state's exponent checked
    /// before its exponential is taken (see
    /// [`crate::model::discretization::MAX_EXPONENT_NORM`]); the partial steps taken to locate
    /// a switch are shorter, so their exponents are smaller still.
    pub(crate) fn new(
        base: &impl TyreSprings<S, W>,
        static_load_n: [f64; W],
        tyre_stiffness_n_per_m: [f64; W],
        coordinates: [usize; W],
        time_step_s: f64,
    ) -> Result<Self> {
        const { assert!(I == W + 1, "the inputs are the roads and the constant") };
        let dof = S / 2;
        let mut modes = Vec::with_capacity(1 << W);
        for mode in 0..1usize << W {
            let mut car = base.clone();
            let mut constant_force = [0.0; S];
            for (i, &c) in coordinates.iter().enumerate() {
                if airborne(mode, i) {
                    car.remove_tyre(i, c, tyre_stiffness_n_per_m[i]);
                    // Measured from equilibrium, a tyre that carries nothing has lost −F₀.
                    constant_force[c] = -static_load_n[i];
                }
            }
            let (a, b_road) = car.matrices();
            let mut b = SMatrix::<f64, S, I>::zeros();
            b.fixed_view_mut::<S, W>(0, 0).copy_from(&b_road);
            for (c, force) in constant_force[..dof].iter().enumerate() {
                b[(dof + c, W)] = force / car.mass_of(c);
            }
            let step = FohStep::checked::<AUG>(&a, &b, time_step_s)?;
            modes.push(Mode { a, b, step });
        }
        Ok(ContactModes {
            time_step_s,
            modes,
            static_load_n,
            tyre_stiffness_n_per_m,
            coordinates,
        })
    }

    /// Runs from rest over the sampled road under each wheel (sample times `t_s`): fills
    /// `outputs` with `output · x` at every sample and tells `on_switch` each contact switch
    /// (wheel, change, time), in time order. At a sample with every wheel on the road,
    /// `hand_over(k, x, outputs)` may finish the run from there itself, returning true.
    /// Returns the steps taken in the contact states.
    pub(crate) fn run_into<const T: usize>(
        &self,
        t_s: &[f64],
        roads: [&[f64]; W],
        output: &SMatrix<f64, T, S>,
        outputs: &mut [Vec<f64>; T],
        mut on_switch: impl FnMut(usize, ContactChange, f64),
        mut hand_over: impl FnMut(usize, &SVector<f64, S>, &mut [Vec<f64>; T]) -> bool,
    ) -> usize {
        let n = t_s.len();
        assert!(
            roads.iter().all(|r| r.len() == n),
            "one road sample per wheel and time"
        );
        for series in outputs.iter_mut() {
            series.clear();
            series.reserve(n);
        }
        // At rest, every tyre loaded, until the step that ends on the first input sample.
        let first_input = (0..n)
            .position(|k| roads.iter().any(|r| r[k] != 0.0))
            .unwrap_or(n);
        let start = first_input.saturating_sub(1);
        for series in outputs.iter_mut() {
            series.resize(start, 0.0);
        }
        let mut x = SVector::<f64, S>::zeros();
        let mut mode = 0;
        let mut steps = 0;
        for k in start..n {
            if mode == 0 && hand_over(k, &x, outputs) {
                return steps;
            }
            let y = output * x;
            for (series, value) in outputs.iter_mut().zip(y.iter()) {
                series.push(*value);
            }
            if k + 1 == n {
                break;
            }
            let u0 = roads.map(|r| r[k]);
            let u1 = roads.map(|r| r[k + 1]);
            (x, mode) = self.step(x, mode, u0, u1, t_s[k], &mut on_switch);
            steps += 1;
        }
        steps
    }

    /// A contact state's inputs: the road under each wheel, then the constant 1.
    fn input(road: [f64; W]) -> SVector<f64, I> {
        SVector::from_fn(|i, _| if i < W { road[i] } else { 1.0 })
    }

    /// The linear tyre load of a wheel, `F₀ + k₂·(z_r − z_u)` (N): the actual load while it is
    /// positive, the contact condition's margin when it is not.
    fn linear_load(&self, wheel: usize, x: &SVector<f64, S>, road: f64) -> f64 {
        self.static_load_n[wheel]
            + self.tyre_stiffness_n_per_m[wheel] * (road - x[self.coordinates[wheel]])
    }

    /// Time derivative of [`ContactModes::linear_load`] (N/s).
    fn linear_load_rate(&self, wheel: usize, x: &SVector<f64, S>, road_rate: f64) -> f64 {
        self.tyre_stiffness_n_per_m[wheel] * (road_rate - x[S / 2 + self.coordinates[wheel]])
    }

    /// The exact state `h` seconds into the state `mode`, from `x` with the road at `road` and
    /// changing at `rate` (m/s).
    fn propagate(
        &self,
        mode: usize,
        x: &SVector<f64, S>,
        road: [f64; W],
        rate: [f64; W],
        h: f64,
    ) -> SVector<f64, S> {
        let m = &self.modes[mode];
        let end = std::array::from_fn(|i| road[i] + rate[i] * h);
        FohStep::new::<AUG>(&m.a, &m.b, h).apply(x, &Self::input(road), &Self::input(end))
    }

    /// Advances one time step from `x` in contact state `mode`, switching state wherever a
    /// tyre's load crosses zero; returns the state and contact state at the end of the step.
    fn step(
        &self,
        x: SVector<f64, S>,
        mut mode: usize,
        u0: [f64; W],
        u1: [f64; W],
        t0_s: f64,
        on_switch: &mut impl FnMut(usize, ContactChange, f64),
    ) -> (SVector<f64, S>, usize) {
        let dt = self.time_step_s;
        let rate: [f64; W] = std::array::from_fn(|i| (u1[i] - u0[i]) / dt);
        let road_at = |tau: f64| -> [f64; W] { std::array::from_fn(|i| u0[i] + rate[i] * tau) };
        let mut tau = 0.0;
        let mut xs = x;
        for _ in 0..MAX_SWITCHES_PER_STEP {
            let h = dt - tau;
            let us = road_at(tau);
            let xe = if tau == 0.0 {
                self.modes[mode]
                    .step
                    .apply(&xs, &Self::input(u0), &Self::input(u1))
            } else {
                self.propagate(mode, &xs, us, rate, h)
            };
            let Some(switch) = self.first_switch(mode, &xs, us, &xe, u1, rate, h) else {
                return (xe, mode);
            };
            tau = (tau + switch.after_s).min(dt);
            xs = switch.state;
            mode ^= 1 << switch.wheel;
            let change = if airborne(mode, switch.wheel) {
                ContactChange::LiftOff
            } else {
                ContactChange::Landing
            };
            on_switch(switch.wheel, change, t0_s + tau);
            if dt - tau <= 1e-12 * dt {
                return (xs, mode);
            }
        }
        // A wheel grazing the road: finish the step in the state reached.
        let (h, us) = (dt - tau, road_at(tau));
        (self.propagate(mode, &xs, us, rate, h), mode)
    }

    /// The earliest contact switch within a sub-step of length `h` that runs from `(xs, us)` to
    /// `(xe, ue)` in state `mode`, if any.
    #[allow(clippy::too_many_arguments)]
    fn first_switch(
        &self,
        mode: usize,
        xs: &SVector<f64, S>,
        us: [f64; W],
        xe: &SVector<f64, S>,
        ue: [f64; W],
        rate: [f64; W],
        h: f64,
    ) -> Option<Switch<S>> {
        let mut best: Option<Switch<S>> = None;
        for wheel in 0..W {
            let i = wheel;
            // φ ≥ 0 is the condition for staying in the current state: the load of a wheel on
            // the road, minus the load of an airborne one.
            let sign = if airborne(mode, wheel) { -1.0 } else { 1.0 };
            let phi = |x: &SVector<f64, S>, road: f64| sign * self.linear_load(wheel, x, road);
            let tol = SWITCH_TOLERANCE * self.static_load_n[i];
            let (phi0, phi1) = (phi(xs, us[i]), phi(xe, ue[i]));
            let slope = |x: &SVector<f64, S>| sign * self.linear_load_rate(wheel, x, rate[i]) * h;
            let cubic = Hermite::new(phi0, slope(xs), phi1, slope(xe));
            // A point of the sub-step known to be past a switch: its end, or a dip of the
            // interpolant inside it that the exact flow confirms.
            let beyond = if phi1 < -tol {
                Some(1.0)
            } else {
                cubic.interior_min_below(-tol).filter(|&sigma| {
                    let x = self.propagate(mode, xs, us, rate, sigma * h);
                    phi(&x, us[i] + rate[i] * sigma * h) < -tol
                })
            };
            let Some(beyond) = beyond else {
                continue;
            };
            if best.as_ref().is_some_and(|b| b.after_s <= 0.0) {
                continue;
            }
            // Safeguarded Newton on the exact flow, bracketed by [lo, hi].
            let (mut lo, mut hi) = (0.0, beyond);
            let mut sigma = cubic.root_in(hi);
            let mut iterations = 0;
            let state = loop {
                let state = self.propagate(mode, xs, us, rate, sigma * h);
                let value = phi(&state, us[i] + rate[i] * sigma * h);
                iterations += 1;
                if value.abs() <= tol || iterations == MAX_LOCATE_ITERATIONS {
                    break state;
                }
                if value > 0.0 {
                    lo = sigma;
                } else {
                    hi = sigma;
                }
                let derivative = slope(&state);
                let newton = sigma - value / derivative;
                let next = if derivative != 0.0 && newton > lo && newton < hi {
                    newton
                } else {
                    0.5 * (lo + hi)
                };
                if hi - lo <= 4.0 * f64::EPSILON || next == sigma {
                    sigma = next;
                    break self.propagate(mode, xs, us, rate, sigma * h);
                }
                sigma = next;
            };
            let after_s = sigma * h;
            if best.as_ref().is_none_or(|b| after_s < b.after_s) {
                best = Some(Switch {
                    wheel,
                    after_s,
                    state,
                });
            }
        }
        best
    }
}

/// Inputs of one half-car contact state: the road under the front and rear wheels, and the
/// constant 1.
const MODE_INPUTS: usize = 3;
const MODE_AUGMENTED: usize = STATES + 2 * MODE_INPUTS;
/// The half-car's four contact states: bit 0 set when the front wheel is airborne, bit 1 when
/// the rear one is.
type HalfCarModes = ContactModes<STATES, 2, MODE_INPUTS, MODE_AUGMENTED>;

impl TyreSprings<STATES, 2> for HalfCar {
    fn remove_tyre(&mut self, wheel: usize, coordinate: usize, stiffness_n_per_m: f64) {
        self.stiffness[(coordinate, coordinate)] -= stiffness_n_per_m;
        self.input[(coordinate, wheel)] = 0.0;
    }

    fn matrices(&self) -> (SMatrix<f64, STATES, STATES>, SMatrix<f64, STATES, 2>) {
        self.state_space()
    }

    fn mass_of(&self, coordinate: usize) -> f64 {
        self.mass[(coordinate, coordinate)]
    }
}

/// The half-car with unilateral tyres, discretized for one time step in each contact state.
#[derive(Debug, Clone, PartialEq)]
pub struct Unilateral {
    modes: HalfCarModes,
    output: TrackedMatrix,
    /// The linear model (both wheels on the road) for the free motion once no wheel can leave
    /// the road again.
    linear: Discretization,
    /// Mass and stiffness of the linear model, for its energy.
    mass: Matrix4,
    stiffness: Matrix4,
    /// `(K⁻¹)_cc` for each wheel's coordinate c: with the energy E, |z_c| ≤ √(2E·(K⁻¹)_cc).
    compliance_m_per_n: [f64; 2],
}

/// Samples between two checks, in the free motion, of whether a wheel can still leave the road.
const HANDOVER_CHECK_SAMPLES: usize = 32;

/// The work of a unilateral run: its steps sample by sample (each with its switch check) and
/// the free motion handed to the linear model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct UnilateralWork {
    /// Steps taken sample by sample in a contact state.
    pub contact_steps: usize,
    /// The linear model's free motion after the hand-over.
    pub free: RunWork,
}

impl Unilateral {
    /// Builds the four contact states of a (valid) vehicle for a time step.
    ///
    /// Each state's exponent is checked before its exponential is taken (see
    /// [`crate::model::discretization::MAX_EXPONENT_NORM`]); the partial steps taken to locate a
    /// switch are shorter, so their exponents are smaller still.
    pub fn new(vehicle: &Vehicle, time_step_s: f64) -> Result<Self> {
        let base = HalfCar::new(vehicle);
        let loads = StaticLoads::of(vehicle);
        let static_load_n = [loads.front_n, loads.rear_n];
        let tyre_stiffness_n_per_m = [
            vehicle.front.tyre_stiffness_n_per_m,
            vehicle.rear.tyre_stiffness_n_per_m,
        ];
        let (a_linear, _) = base.state_space();
        // The body's rows do not involve the tyres, so one output matrix serves every state.
        let output = base.tracked_matrix(&a_linear);
        let linear = Discretization::new(&base, time_step_s)?;
        let compliance = base.stiffness.try_inverse().unwrap_or_else(Matrix4::zeros);
        let compliance_m_per_n = Wheel::BOTH.map(|w| compliance[(w.coordinate(), w.coordinate())]);
        let modes = HalfCarModes::new(
            &base,
            static_load_n,
            tyre_stiffness_n_per_m,
            Wheel::BOTH.map(Wheel::coordinate),
            time_step_s,
        )?;
        Ok(Unilateral {
            modes,
            output,
            mass: base.mass,
            stiffness: base.stiffness,
            compliance_m_per_n,
            linear,
        })
    }

    /// Whether, from the state `x` with both wheels on a flat road, no wheel can leave it
    /// again: the free motion of the linear model then never loses energy's bound, since the
    /// dampers only take energy out, and a wheel's displacement is bounded by the energy,
    /// `|z_c| ≤ √(2E·(K⁻¹)_cc)` (Cauchy–Schwarz in the norm of K). Each wheel stays loaded while
    /// `z_c < F₀/k_t`; the bound is asked to keep within 90 % of that.
    fn stays_on_the_road(&self, x: &State) -> bool {
        let q = x.fixed_rows::<DOF>(0);
        let v = x.fixed_rows::<DOF>(DOF);
        let twice_energy =
            (v.transpose() * self.mass * v)[0] + (q.transpose() * self.stiffness * q)[0];
        if !twice_energy.is_finite() {
            return false;
        }
        Wheel::BOTH.into_iter().all(|wheel| {
            let i = wheel.index();
            let deflection = self.modes.static_load_n[i] / self.modes.tyre_stiffness_n_per_m[i];
            let compliance = self.compliance_m_per_n[i];
            compliance > 0.0 && twice_energy * compliance < (0.9 * deflection).powi(2)
        })
    }

    /// The time step this model was discretized for (s).
    pub fn time_step_s(&self) -> f64 {
        self.modes.time_step_s
    }

    /// Runs from rest over the sampled road (equal lengths, sample times `t_s`) and fills the
    /// tracked series (as `Discretization::run_into`) and the contact switches, in time order.
    ///
    /// Sample by sample in the contact states while a wheel can still leave the road; once the
    /// road is flat, both wheels are on it and the energy left cannot lift one (checked every
    /// 32 samples), the linear model's free motion in blocks. Returns the work done.
    pub fn run_into(
        &self,
        t_s: &[f64],
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
        events: &mut Vec<ContactEvent>,
    ) -> UnilateralWork {
        events.clear();
        let n = t_s.len();
        let flat_from = flat_after(road_front).max(flat_after(road_rear));
        let mut free = RunWork::default();
        let contact_steps = self.modes.run_into(
            t_s,
            [road_front, road_rear],
            &self.output,
            outputs,
            |i, change, time_s| {
                events.push(ContactEvent {
                    wheel: Wheel::BOTH[i],
                    change,
                    time_s,
                })
            },
            |k, x, outputs| {
                // Once the road is flat, both wheels are on it and the motion can no longer
                // lift one, the rest is the linear model's free motion, in blocks.
                let done = k >= flat_from
                    && (k - flat_from).is_multiple_of(HANDOVER_CHECK_SAMPLES)
                    && self.stays_on_the_road(x);
                if done {
                    free = self.linear.free_into(x, n - k, outputs);
                }
                done
            },
        );
        UnilateralWork {
            contact_steps,
            free,
        }
    }
}

/// The cubic Hermite interpolant on σ ∈ [0, 1] of values `p0`, `p1` and slopes `d0`, `d1`
/// (per unit σ): `p(σ) = ((a σ + b) σ + c) σ + d`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Hermite {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    /// The largest possible departure of the interpolant below min(p0, p1): the Hermite
    /// slope basis functions peak at 4/27.
    dip_bound: f64,
    ends_min: f64,
}

impl Hermite {
    pub(crate) fn new(p0: f64, d0: f64, p1: f64, d1: f64) -> Self {
        Hermite {
            a: 2.0 * (p0 - p1) + d0 + d1,
            b: 3.0 * (p1 - p0) - 2.0 * d0 - d1,
            c: d0,
            d: p0,
            dip_bound: 4.0 / 27.0 * (d0.abs() + d1.abs()),
            ends_min: p0.min(p1),
        }
    }

    fn at(&self, sigma: f64) -> f64 {
        ((self.a * sigma + self.b) * sigma + self.c) * sigma + self.d
    }

    /// The interior point where the interpolant is lowest, if it is below `level` there.
    pub(crate) fn interior_min_below(&self, level: f64) -> Option<f64> {
        if self.ends_min - self.dip_bound >= level {
            return None;
        }
        // Stationary points: 3a σ² + 2b σ + c = 0.
        let (qa, qb, qc) = (3.0 * self.a, 2.0 * self.b, self.c);
        let mut candidates = [f64::NAN; 2];
        if qa.abs() <= 1e-300 {
            if qb != 0.0 {
                candidates[0] = -qc / qb;
            }
        } else {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let root = disc.sqrt();
                candidates = [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)];
            }
        }
        candidates
            .into_iter()
            .filter(|s| *s > 0.0 && *s < 1.0)
            .map(|s| (s, self.at(s)))
            .filter(|&(_, p)| p < level)
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .map(|(s, _)| s)
    }

    /// A zero of the interpolant in [0, hi] by bisection, where `p(hi)` is taken as negative;
    /// the start guess for the exact search.
    pub(crate) fn root_in(&self, hi: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, hi);
        if self.at(lo) <= 0.0 {
            return lo;
        }
        if self.at(hi) >= 0.0 {
            return hi;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.at(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hermite_interpolant_matches_its_end_values_and_slopes() {
        let h = Hermite::new(1.0, -6.0, 0.5, 2.0);
        assert!((h.at(0.0) - 1.0).abs() < 1e-15);
        assert!((h.at(1.0) - 0.5).abs() < 1e-15);
        let eps = 1e-7;
        assert!(((h.at(eps) - h.at(0.0)) / eps + 6.0).abs() < 1e-5);
        assert!(((h.at(1.0) - h.at(1.0 - eps)) / eps - 2.0).abs() < 1e-5);
        // It dips below zero inside, and the dip is found.
        let sigma = h.interior_min_below(0.0).expect("a dip");
        assert!(h.at(sigma) < 0.0 && sigma > 0.0 && sigma < 1.0);
        let root = h.root_in(sigma);
        assert!(h.at(root).abs() < 1e-12 && root < sigma);
        // A monotone interpolant that stays positive has no dip.
        assert_eq!(
            Hermite::new(1.0, 0.1, 2.0, 0.1).interior_min_below(0.0),
            None
        );
    }

    /// The run as it was before the hand-over to the linear model: every sample stepped in its
    /// contact state.
    fn reference_run(
        u: &Unilateral,
        t_s: &[f64],
        road_front: &[f64],
        road_rear: &[f64],
    ) -> ([Vec<f64>; TRACKED], Vec<ContactEvent>) {
        let n = road_front.len();
        let mut outputs: [Vec<f64>; TRACKED] = Default::default();
        let mut events = Vec::new();
        let first_input = road_front
            .iter()
            .zip(road_rear)
            .position(|(&f, &r)| f != 0.0 || r != 0.0)
            .unwrap_or(n);
        let start = first_input.saturating_sub(1);
        for series in outputs.iter_mut() {
            series.resize(start, 0.0);
        }
        let (mut x, mut mode) = (State::zeros(), 0);
        for k in start..n {
            let y = u.output * x;
            for (series, value) in outputs.iter_mut().zip(y.iter()) {
                series.push(*value);
            }
            if k + 1 == n {
                break;
            }
            let (u0, u1) = (
                [road_front[k], road_rear[k]],
                [road_front[k + 1], road_rear[k + 1]],
            );
            let mut on_switch = |i: usize, change, time_s| {
                events.push(ContactEvent {
                    wheel: Wheel::BOTH[i],
                    change,
                    time_s,
                })
            };
            (x, mode) = u.modes.step(x, mode, u0, u1, t_s[k], &mut on_switch);
        }
        (outputs, events)
    }

    #[test]
    fn the_hand_over_to_the_linear_model_keeps_the_run_and_does_most_of_it() {
        use crate::model::road::bump::{Bump, ProfileMode};
        use crate::model::scenario::Scenario;
        let cases = [
            ("C", Bump::PAPER_EXAMPLE, 50.0, false),
            ("C", Bump::PAPER_EXAMPLE, 97.0, false),
            (
                "D",
                Bump::Circular {
                    length_m: 0.9,
                    height_m: 0.1,
                },
                50.0,
                true,
            ),
            (
                "A",
                Bump::Circular {
                    length_m: 0.9,
                    height_m: 0.1,
                },
                30.0,
                true,
            ),
            (
                "E",
                Bump::Circular {
                    length_m: 0.3,
                    height_m: 0.1,
                },
                20.0,
                true,
            ),
        ];
        for (vehicle, bump, kmh, lifts) in cases {
            let mut scenario = Scenario::new(
                crate::presets::vehicle(vehicle).unwrap(),
                bump,
                ProfileMode::Exact,
                kmh,
            );
            scenario.tyre_contact = TyreContact::Unilateral;
            let r = crate::simulate(&scenario).unwrap();
            let u = Unilateral::new(&scenario.vehicle, r.time_step_s).unwrap();
            let (expected, expected_events) =
                reference_run(&u, &r.t_s, &r.road_front_m, &r.road_rear_m);
            let mut got: [Vec<f64>; TRACKED] = Default::default();
            let mut events = Vec::new();
            let work = u.run_into(
                &r.t_s,
                &r.road_front_m,
                &r.road_rear_m,
                &mut got,
                &mut events,
            );
            assert_eq!(events, expected_events, "{vehicle} {kmh}");
            assert_eq!(!events.is_empty(), lifts, "{vehicle} {kmh}");
            for (e, g) in expected.iter().zip(&got) {
                assert_eq!(e.len(), g.len());
                let scale = e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (a, b) in e.iter().zip(g) {
                    assert!(
                        (a - b).abs() <= 1e-12 * scale,
                        "{vehicle} {kmh}: {a} against {b}"
                    );
                }
            }
            // Most of the 3 s after the bump goes to the linear model's blocks.
            let free = work.free.free_blocks * crate::model::discretization::FREE_BLOCK;
            assert!(
                free > r.len() / 2,
                "{vehicle} {kmh}: {work:?} of {} samples",
                r.len()
            );
        }
    }

    #[test]
    fn every_contact_state_is_an_exact_discretization_of_its_own_matrices() {
        // Over a step, Φ of the state with both wheels on the road equals the linear model's.
        let vehicle = crate::presets::vehicle("D").unwrap();
        let unilateral = Unilateral::new(&vehicle, 1e-3).unwrap();
        let linear =
            crate::model::discretization::Discretization::new(&HalfCar::new(&vehicle), 1e-3)
                .unwrap();
        let both_on = &unilateral.modes.modes[0].step;
        assert!((both_on.phi - linear.phi).abs().max() < 1e-12);
        assert!(
            (both_on.gamma0.fixed_view::<STATES, 2>(0, 0) - linear.gamma0)
                .abs()
                .max()
                < 1e-12
        );
        // Nothing is airborne there, so the constant input does nothing.
        assert!(both_on.gamma0.column(2).abs().max() < 1e-300);
        // A wheel in the air falls under its static load: one step from rest, the front wheel
        // has dropped by (F₀/m)·dt²/2·(1 − (c/m)·dt/3) to second order, the damper (rate c/m)
        // being the first to resist.
        let front_off = &unilateral.modes.modes[1].step;
        let rest = HalfCarModes::input([0.0; 2]);
        let x = front_off.apply(&State::zeros(), &rest, &rest);
        let (m, c, dt) = (
            vehicle.front.unsprung_mass_kg,
            vehicle.front.damping_ns_per_m,
            1e-3,
        );
        let expected =
            -unilateral.modes.static_load_n[0] / m * dt * dt / 2.0 * (1.0 - c / m * dt / 3.0);
        assert!(
            ((x[2] - expected) / expected).abs() < 1e-3,
            "{} vs {expected}",
            x[2]
        );
    }
}
