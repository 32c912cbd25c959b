//! The sensitivity tab: the relative step each input of the selected scenario moves by.

use crate::model::scenario::Scenario;
use crate::tui::app::Effect;
use crate::tui::keys::Action;
use crate::tui::worker::Analysis;

/// Sensitivity steps offered by `[` and `]`.
pub const SENSITIVITY_STEPS: [f64; 6] = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5];

/// The sensitivity tab's choices (the peak is shared with the sweep tab: see
/// [`super::studies::Studies`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sensitivity {
    /// Relative step, one of [`SENSITIVITY_STEPS`].
    pub step: f64,
}

impl Default for Sensitivity {
    /// A step of 10 %.
    fn default() -> Self {
        Sensitivity { step: 0.1 }
    }
}

impl Sensitivity {
    /// Applies an action of the sensitivity tab's scope.
    pub fn handle(&mut self, action: Action) -> Effect {
        if !matches!(action, Action::SmallerStep | Action::LargerStep) {
            return Effect::NONE;
        }
        let i = SENSITIVITY_STEPS
            .iter()
            .position(|&s| s == self.step)
            .unwrap_or(3);
        let next = if action == Action::SmallerStep {
            i.saturating_sub(1)
        } else {
            (i + 1).min(SENSITIVITY_STEPS.len() - 1)
        };
        self.step = SENSITIVITY_STEPS[next];
        Effect::RECOMPUTE
    }

    /// The sensitivity of the selected vehicle's scenario (the last on screen).
    pub fn analysis(&self, scenarios: &[Scenario]) -> Option<Analysis> {
        scenarios.last().map(|scenario| Analysis::Sensitivity {
            scenario: scenario.clone(),
            step: self.step,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_step_moves_along_the_offered_steps_and_stops_at_either_end() {
        let mut sensitivity = Sensitivity::default();
        assert_eq!(sensitivity.handle(Action::LargerStep), Effect::RECOMPUTE);
        assert_eq!(sensitivity.step, 0.2);
        for _ in 0..10 {
            let _ = sensitivity.handle(Action::SmallerStep);
        }
        assert_eq!(sensitivity.step, SENSITIVITY_STEPS[0]);
        assert_eq!(sensitivity.handle(Action::NextPeak), Effect::NONE);
        assert_eq!(sensitivity.step, SENSITIVITY_STEPS[0]);
    }
}
