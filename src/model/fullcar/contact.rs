//! The full vehicle with unilateral tyres: each of the four wheels pushes on the road but never
//! pulls, so each can leave it and land again on its own.
//!
//! The half-car's method and code (`model::contact`, its contact states written once for any
//! number of wheels): sixteen contact states (each wheel on or off the road), each a linear
//! system integrated exactly by the first-order hold with a constant fifth input carrying the
//! static load an airborne tyre no longer supports; a switch is located inside the step by a
//! safeguarded Newton iteration on the exact flow, started from the cubic Hermite interpolant
//! of the load, and the step continued in the new state. The load is continuous across a
//! switch.

use nalgebra::SMatrix;
use serde::Serialize;

use crate::error::Result;
use crate::model::contact::{ContactChange, ContactModes, TyreSprings};
use crate::model::fullcar::model::{
    Corner, FullCar, INPUTS, STATES, TRACKED, TrackedMatrix, static_wheel_loads,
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

/// Inputs of one contact state: the road under each wheel and the constant 1.
const MODE_INPUTS: usize = INPUTS + 1;
const MODE_AUGMENTED: usize = STATES + 2 * MODE_INPUTS;
/// The sixteen contact states: bit `i` set when wheel `i` (in [`Corner`] order) is airborne.
type FullCarModes = ContactModes<STATES, INPUTS, MODE_INPUTS, MODE_AUGMENTED>;

impl TyreSprings<STATES, INPUTS> for FullCar {
    fn remove_tyre(&mut self, wheel: usize, coordinate: usize, stiffness_n_per_m: f64) {
        self.stiffness[(coordinate, coordinate)] -= stiffness_n_per_m;
        self.input[(coordinate, wheel)] = 0.0;
    }

    fn matrices(&self) -> (SMatrix<f64, STATES, STATES>, SMatrix<f64, STATES, INPUTS>) {
        self.state_space()
    }

    fn mass_of(&self, coordinate: usize) -> f64 {
        self.mass[(coordinate, coordinate)]
    }
}

/// The full vehicle with unilateral tyres, discretized for one time step in each of the
/// sixteen contact states.
#[derive(Debug, Clone, PartialEq)]
pub struct FullUnilateral {
    modes: FullCarModes,
    output: TrackedMatrix,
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
        let modes = FullCarModes::new(
            &base,
            static_load_n,
            tyre_stiffness_n_per_m,
            Corner::ALL.map(Corner::coordinate),
            time_step_s,
        )?;
        Ok(FullUnilateral { modes, output })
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
        events.clear();
        self.modes.run_into(
            t_s,
            roads,
            &self.output,
            outputs,
            |i, change, time_s| {
                events.push(CornerEvent {
                    wheel: Corner::ALL[i],
                    change,
                    time_s,
                })
            },
            |_, _, _| false,
        );
    }
}
