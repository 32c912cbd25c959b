//! One scenario run and read: the study behind `bumpsim run`, each vehicle of `bumpsim
//! compare` and the terminal UI's simulation pane.
//!
//! It owns the order the reports rely on: simulate, assess the motion as simulated (ISO 2631-1
//! weights the acceleration itself), refuse an assessment that is not finite, then low-pass the
//! vertical acceleration when asked (the peaks only), and refuse a response that is not finite.

use crate::error::Result;
use crate::model::assess::Assessment;
use crate::model::response::Response;
use crate::model::scenario::Scenario;
use crate::model::simulate::Simulator;

/// A scenario to run, with the low-pass cutoff (Hz) its peaks are read through, if any.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The scenario.
    pub scenario: Scenario,
    /// Low-pass the vertical acceleration at this cutoff before its peak is taken.
    pub lowpass_hz: Option<f64>,
}

/// What a [`Run`] produces: its scenario, the response (low-passed when asked) and the
/// assessment of the response as simulated; every number finite.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// The scenario run.
    pub scenario: Scenario,
    /// The response, its vertical acceleration low-passed when asked.
    pub response: Response,
    /// Safety and comfort from the response before any low-pass.
    pub assessment: Assessment,
}

impl Run {
    /// Simulates, assesses and low-passes, in that order.
    pub fn run(self, simulator: &mut Simulator) -> Result<RunOutcome> {
        let mut response = simulator.simulate(&self.scenario)?;
        let assessment = simulator.assess(&self.scenario.vehicle, &response);
        assessment.check_finite()?;
        if let Some(cutoff_hz) = self.lowpass_hz {
            response.apply_lowpass(cutoff_hz)?;
        }
        response.check_finite()?;
        Ok(RunOutcome {
            scenario: self.scenario,
            response,
            assessment,
        })
    }
}
