//! The full vehicle: bounce, pitch and roll of the body on four wheels, beside the paper's
//! half-car (which stays the default). Its road input is the bump along each wheel's own track
//! line, so it can cross a speed cushion, a one-sided bump, or a bump off-centre.
//!
//! `model` (the matrices), `discretization` (the exact first-order-hold step, shared with the
//! half-car), `split` (the same step for the vehicle's symmetric and antisymmetric motion,
//! which the simulator runs), `contact` (unilateral tyres and their contact events),
//! `nonlinear` (the non-linear suspension on every wheel), `simulate`
//! (scenario → response) and `assess` (loads, lift-off, stops, comfort), each importing only
//! the ones before it.

pub mod assess;
pub mod contact;
pub mod discretization;
pub mod model;
pub mod nonlinear;
pub mod seat;
pub mod simulate;
pub mod split;

pub use assess::{CornerWarning, FullAssessment, FullSafety, OccupantRide, assess_full};
pub use model::{Corner, FullCar, WheelPosition, static_wheel_loads, wheel_positions};
pub use nonlinear::{FullNonlinear, FullSuspensionForces};
pub use simulate::{
    CornerEvent, FullPeaks, FullResponse, FullScenario, FullSimulator, check_offset, simulate_full,
};
