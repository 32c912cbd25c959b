//! The validation tab: the paper's Table 3 road measurements, the case on the chart and the
//! low-pass applied to the simulated acceleration.

use crate::error::Error;
use crate::model::road::ProfileMode;
use crate::model::studies::validation::{ModelOptions, ValidationTable};
use crate::model::vehicle::Vehicle;
use crate::presets;
use crate::tui::app::{Effect, next, step_index};
use crate::tui::keys::Action;
use crate::tui::worker::Analysis;

/// Low-pass cutoffs the validation view cycles through with `f` (Hz; `None` is off).
pub const VALIDATION_LOWPASS: [Option<f64>; 4] = [None, Some(30.0), Some(20.0), Some(10.0)];

/// The measurements and the validation tab's choices.
#[derive(Debug)]
pub struct Validation {
    /// The paper's Table 3 (or why it could not be read).
    pub table: Result<ValidationTable, String>,
    /// The case shown on the chart.
    pub row: usize,
    /// Low-pass of the simulated acceleration (Hz).
    pub lowpass: Option<f64>,
}

impl Validation {
    /// The tab on the paper's Table 3, first case, no filter.
    pub fn load() -> Validation {
        Validation {
            table: presets::paper_table3().map_err(|e| e.to_string()),
            row: 0,
            lowpass: None,
        }
    }

    /// The vehicle the measurements were made with, if the table could be read.
    pub fn measured_vehicle(&self) -> Option<&str> {
        self.table.as_ref().ok().map(|table| table.vehicle.as_str())
    }

    /// Applies an action of the validation tab's scope.
    pub fn handle(&mut self, action: Action) -> Effect {
        match action {
            Action::PreviousCase | Action::NextCase => {
                let rows = self.table.as_ref().map_or(0, |t| t.rows.len());
                self.row = step_index(self.row, rows, action == Action::NextCase);
                Effect::NONE
            }
            Action::CycleLowpass => {
                self.lowpass = next(&VALIDATION_LOWPASS, self.lowpass);
                Effect::RECOMPUTE
            }
            _ => Effect::NONE,
        }
    }

    /// Every measured case simulated with `vehicle` and the inputs' `profile`.
    pub fn analysis(&self, vehicle: &Vehicle, profile: ProfileMode) -> Result<Analysis, Error> {
        match &self.table {
            Ok(table) => Ok(Analysis::Validation {
                cases: table.rows.clone(),
                vehicle: vehicle.clone(),
                options: ModelOptions {
                    profile,
                    time_step_s: None,
                    lowpass_hz: self.lowpass,
                    ..ModelOptions::default()
                },
            }),
            Err(message) => Err(Error::input("validation", message.clone())),
        }
    }
}
