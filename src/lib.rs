//! bumpsim predicts what a speed bump does to a vehicle: a circular bump built from its length
//! and height (or a parabolic, cosine, flat-top or measured one, [`model::road`]), driven over
//! at constant speed by a 4-degree-of-freedom half-car model (after "Bump Modeling and Vehicle
//! Vertical Dynamics Prediction"), by a point contact or through a rigid tyre
//! ([`model::road::envelope`]).
//!
//! The library is the one place where anything is computed; the command line and the terminal
//! UI are thin front ends over [`simulate`] (the motion) and its companion [`assess`] (what the
//! motion means: tyre loads, wheels off the road, suspension stops, ISO 2631-1 comfort):
//!
//! ```
//! use bumpsim::{Bump, ProfileMode, Scenario, assess, presets, simulate};
//!
//! let vehicle = presets::vehicle("C").unwrap();
//! let scenario = Scenario::new(vehicle, Bump::PAPER_EXAMPLE, ProfileMode::Exact, 50.0);
//! let response = simulate(&scenario).unwrap();
//! assert!(response.peaks.vertical_acceleration.value > 0.0);
//! let assessment = assess(&scenario.vehicle, &response);
//! assert!(!assessment.safety.any_airborne());
//! ```

//!
//! The root re-exports what a caller needs to build a scenario, run it and read the result; the
//! layers of the model ([`model`]) hold the rest: [`model::road`] (every bump shape and its
//! inputs), [`model::studies`] (sweep, sensitivity, validation, design check), the half-car's
//! equations ([`model::halfcar`], [`model::discretization`]) and their limits
//! ([`model::scenario`]). Running many scenarios on threads ([`batch`]) stays outside the pure
//! model, as do files ([`presets`], [`bumps`], [`files`]) and the two front ends ([`cli`],
//! [`tui`]).

// The pure model.
pub mod error;
mod finite;
pub mod model;

// Files, threads and the front ends over the model.
pub mod batch;
pub mod bumps;
pub mod cli;
pub mod config;
pub mod files;
mod format;
#[doc(hidden)]
pub mod fuzzing;
pub mod plot;
pub mod presets;
pub mod profile_csv;
pub mod progress;
mod reference;
mod report;
pub mod tui;
pub mod units;

// The scenario, its run and its result.
pub use error::{Error, Result};
pub use model::assess::{Assessment, assess};
pub use model::comfort::{Comfort, ComfortBand, ComfortReaction, WkFilter};
pub use model::contact::{ContactChange, ContactEvent, TyreContact, Wheel};
pub use model::discretization::Discretization;
pub use model::filter::Lowpass;
pub use model::fullcar::{
    Corner, CornerWarning, FullAssessment, FullCar, FullResponse, FullSafety, FullScenario,
    FullSimulator, assess_full, simulate_full,
};
pub use model::halfcar::{HalfCar, Signal};
pub use model::metrics::{Oscillation, Peak, Peaks};
pub use model::response::{AppliedLowpass, CoarseTail, Response};
pub use model::road::{
    Bump, CircularSegment, EnvelopedProfile, Geometry, InputKey, InputKind, InputValue, Lateral,
    ProfileMode, RampShape, RoadProfile, Shape, ShapeInput, Side,
};
pub use model::safety::{Interval, Safety, SafetyWarning, TravelLimit, WarningKind, WheelSafety};
pub use model::scenario::{ProfilePlot, ResolutionWarning, Scenario, Timing, WheelEvents};
pub use model::simulate::{Simulator, simulate};
pub use model::studies::crossing::{
    ComfortableUpTo, Crossing, CrossingSpeeds, SpeedRange, crossing_speeds,
};
pub use model::studies::sweep::Verdict;
pub use model::studies::validation::{
    CaseResult, MeasuredCase, ModelOptions, Summary, ValidationReport, ValidationTable,
};
pub use model::vehicle::{Axle, Occupant, PARAMETERS, Parameter, StaticLoads, Vehicle};
