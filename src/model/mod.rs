//! The physics: bump geometry, vehicle parameters, the half-car model, its exact integration,
//! tyre contact, and the metrics read off the response (the paper's peaks, tyre loads and
//! safety, ISO 2631-1 comfort). Pure computation: no files, terminals or threads.
//!
//! One concept per file, in layers that import downwards only (a test, `tests/model_layers.rs`,
//! fails on a circle):
//!
//! ```text
//! studies/    sweep, sensitivity, validation, check   many runs read together
//! fullcar/    the full vehicle (matrices to assessment)  beside the half-car, over its layers
//! assess      safety, tyre                            what a response means for car and occupants
//! simulate    nonlinear                               the Simulator: scenario -> response
//! response    metrics, filter, comfort, forces        the motion, its peaks and its filters
//! scenario                                            one run's inputs and its timing
//! contact     discretization, halfcar                 the equations and their exact steps
//! vehicle     road/, suspension                       what is driven over what
//! ```

pub(crate) mod assess;
pub mod comfort;
pub(crate) mod contact;
pub mod discretization;
pub(crate) mod filter;
pub mod forces;
pub mod fullcar;
pub mod halfcar;
pub mod metrics;
pub mod nonlinear;
pub(crate) mod response;
pub mod road;
pub mod safety;
pub mod scenario;
pub(crate) mod simulate;
pub mod studies;
pub mod suspension;
pub mod tyre;
pub mod vehicle;
