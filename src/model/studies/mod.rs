//! Studies: many runs read together. A sweep over speed, height or length, the sensitivity of
//! the peaks to each vehicle parameter, the validation against measurements, and the design
//! check of a bump over a range of speeds.
//!
//! The top layer of the model: a study builds scenarios and calls the simulator; nothing below
//! imports a study.

pub mod check;
pub mod crossing;
pub mod design;
pub mod full;
pub mod map;
pub mod run;
pub mod sensitivity;
pub mod sweep;
pub mod validation;
