//! The full vehicle with unilateral tyres: each of the four wheels pushes on the road but never
//! pulls, so each can leave it and land again on its own.
//!
//! The same method as the half-car's (`model::contact`): sixteen contact states (each
//! wheel on or off the road), each a linear system integrated exactly by the first-order hold
//! with a constant fifth input carrying the static load an airborne tyre no longer supports; a
//! switch is located inside the step by a safeguarded Newton iteration on the exact flow,
//! started from the cubic Hermite interpolant of the load, and the step continued in the new
//! state. The load is continuous across a switch.

use nalgebra::{SMatrix, SVector};
use serde::Serialize;

use crate::error::Result;
use crate::model::contact::{
    ContactChange, Hermite, MAX_LOCATE_ITERATIONS, MAX_SWITCHES_PER_STEP, SWITCH_TOLERANCE,
};
use crate::model::discretization::FohStep;
use crate::model::fullcar::model::{
    Corner, DOF, FullCar, INPUTS, STATES, State, StateMatrix, TRACKED, TrackedMatrix,
    static_wheel_loads,
};
use crate::model::vehicle::Vehicle;

/// A wheel leaving or regaining the road (unilateral contact).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CornerEvent {
    /// Which wheel.
    pub wheel: Corner,
    /// Leaving or landing.
    pub change: ContactChange,
    /// When (s from the start of the run).
    pub time_s: f64,
}

const MODE_INPUTS: usize = INPUTS + 1;
const MODE_AUGMENTED: usize = STATES + 2 * MODE_INPUTS;
const MODES: usize = 1 << INPUTS;
type ModeInputMatrix = SMatrix<f64, STATES, MODE_INPUTS>;
type ModeInput = SVector<f64, MODE_INPUTS>;
type ModeStep = FohStep<MODE_INPUTS, STATES>;
type Road = [f64; INPUTS];

fn airborne(mode: usize, corner: Corner) -> bool {
    mode & (1 << corner.index()) != 0
}

fn input(road: Road) -> ModeInput {
    ModeInput::new(road[0], road[1], road[2], road[3], 1.0)
}

#[derive(Debug, Clone, PartialEq)]
struct Mode {
    a: StateMatrix,
    b: ModeInputMatrix,
    step: ModeStep,
}

/// The full vehicle with unilateral tyres, discretized for one time step in each of the
/// sixteen contact states.
#[derive(Debug, Clone, PartialEq)]
pub struct FullUnilateral {
    time_step_s: f64,
    modes: Vec<Mode>,
    output: TrackedMatrix,
    static_load_n: [f64; INPUTS],
    tyre_stiffness_n_per_m: [f64; INPUTS],
}

struct Switch {
    wheel: Corner,
    after_s: f64,
    state: State,
}

impl FullUnilateral {
    /// Builds the contact states of a (valid) vehicle for a time step; each state's exponent
    /// is checked before its exponential is taken.
    pub fn new(vehicle: &Vehicle, time_step_s: f64) -> Result<Self> {
        let base = FullCar::new(vehicle);
        let static_load_n = static_wheel_loads(vehicle);
        let tyre_stiffness_n_per_m =
            Corner::ALL.map(|c| c.axle_of(vehicle).tyre_stiffness_n_per_m / 2.0);
        let (a_linear, _) = base.state_space();
        let output = base.tracked_matrix(&a_linear);
        let mut modes = Vec::with_capacity(MODES);
        for mode in 0..MODES {
            let mut car = base.clone();
            let mut constant_force = [0.0; DOF];
            for corner in Corner::ALL {
                if airborne(mode, corner) {
                    let (i, c) = (corner.index(), corner.coordinate());
                    car.stiffness[(c, c)] -= tyre_stiffness_n_per_m[i];
                    car.input[(c, i)] = 0.0;
                    constant_force[c] = -static_load_n[i];
                }
            }
            let (a, b_road) = car.state_space();
            let mut b = ModeInputMatrix::zeros();
            b.fixed_view_mut::<STATES, INPUTS>(0, 0).copy_from(&b_road);
            for (c, force) in constant_force.iter().enumerate() {
                b[(DOF + c, INPUTS)] = force / car.mass[(c, c)];
            }
            let step = ModeStep::checked::<MODE_AUGMENTED>(&a, &b, time_step_s)?;
            modes.push(Mode { a, b, step });
        }
        Ok(FullUnilateral {
            time_step_s,
            modes,
            output,
            static_load_n,
            tyre_stiffness_n_per_m,
        })
    }

    /// Runs from rest over the sampled road under each wheel and fills the tracked series and
    /// the contact switches, in time order.
    pub fn run_into(
        &self,
        t_s: &[f64],
        roads: [&[f64]; INPUTS],
        outputs: &mut [Vec<f64>; TRACKED],
        events: &mut Vec<CornerEvent>,
    ) {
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
        let first_input = (0..n)
            .position(|k| roads.iter().any(|r| r[k] != 0.0))
            .unwrap_or(n);
        let start = first_input.saturating_sub(1);
        for series in outputs.iter_mut() {
            series.resize(start, 0.0);
        }
        let mut x = State::zeros();
        let mut mode = 0;
        for k in start..n {
            let y = self.output * x;
            for (series, value) in outputs.iter_mut().zip(y.iter()) {
                series.push(*value);
            }
            if k + 1 == n {
                break;
            }
            let u0 = roads.map(|r| r[k]);
            let u1 = roads.map(|r| r[k + 1]);
            (x, mode) = self.step(x, mode, u0, u1, t_s[k], events);
        }
    }

    fn linear_load(&self, corner: Corner, x: &State, road: f64) -> f64 {
        let i = corner.index();
        self.static_load_n[i] + self.tyre_stiffness_n_per_m[i] * (road - x[corner.coordinate()])
    }

    fn linear_load_rate(&self, corner: Corner, x: &State, road_rate: f64) -> f64 {
        self.tyre_stiffness_n_per_m[corner.index()] * (road_rate - x[DOF + corner.coordinate()])
    }

    fn propagate(&self, mode: usize, x: &State, road: Road, rate: Road, h: f64) -> State {
        let m = &self.modes[mode];
        let end = std::array::from_fn(|i| road[i] + rate[i] * h);
        ModeStep::new::<MODE_AUGMENTED>(&m.a, &m.b, h).apply(x, &input(road), &input(end))
    }

    fn step(
        &self,
        x: State,
        mut mode: usize,
        u0: Road,
        u1: Road,
        t0_s: f64,
        events: &mut Vec<CornerEvent>,
    ) -> (State, usize) {
        let dt = self.time_step_s;
        let rate: Road = std::array::from_fn(|i| (u1[i] - u0[i]) / dt);
        let road_at = |tau: f64| -> Road { std::array::from_fn(|i| u0[i] + rate[i] * tau) };
        let mut tau = 0.0;
        let mut xs = x;
        for _ in 0..MAX_SWITCHES_PER_STEP {
            let h = dt - tau;
            let us = road_at(tau);
            let xe = if tau == 0.0 {
                self.modes[mode].step.apply(&xs, &input(u0), &input(u1))
            } else {
                self.propagate(mode, &xs, us, rate, h)
            };
            let Some(switch) = self.first_switch(mode, &xs, us, &xe, u1, rate, h) else {
                return (xe, mode);
            };
            tau = (tau + switch.after_s).min(dt);
            xs = switch.state;
            mode ^= 1 << switch.wheel.index();
            events.push(CornerEvent {
                wheel: switch.wheel,
                change: if airborne(mode, switch.wheel) {
                    ContactChange::LiftOff
                } else {
                    ContactChange::Landing
                },
                time_s: t0_s + tau,
            });
            if dt - tau <= 1e-12 * dt {
                return (xs, mode);
            }
        }
        let (h, us) = (dt - tau, road_at(tau));
        (self.propagate(mode, &xs, us, rate, h), mode)
    }

    #[allow(clippy::too_many_arguments)]
    fn first_switch(
        &self,
        mode: usize,
        xs: &State,
        us: Road,
        xe: &State,
        ue: Road,
        rate: Road,
        h: f64,
    ) -> Option<Switch> {
        let mut best: Option<Switch> = None;
        for corner in Corner::ALL {
            let i = corner.index();
            let sign = if airborne(mode, corner) { -1.0 } else { 1.0 };
            let phi = |x: &State, road: f64| sign * self.linear_load(corner, x, road);
            let tol = SWITCH_TOLERANCE * self.static_load_n[i];
            let (phi0, phi1) = (phi(xs, us[i]), phi(xe, ue[i]));
            let slope = |x: &State| sign * self.linear_load_rate(corner, x, rate[i]) * h;
            let cubic = Hermite::new(phi0, slope(xs), phi1, slope(xe));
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
                    wheel: corner,
                    after_s,
                    state,
                });
            }
        }
        best
    }
}
