//! The sweep tab: which input its peak is drawn against, and the cases that sweep needs.

use crate::error::Error;
use crate::model::road::Bump;
use crate::model::road::InputKey;
use crate::model::road::InputValue;
use crate::model::scenario::Scenario;
use crate::model::studies::sweep::{self, SweepRange, SweepVariable};
use crate::tui::app::inputs::Inputs;
use crate::tui::app::{Effect, next};
use crate::tui::keys::Action;
use crate::tui::worker::Analysis;

/// The sweep tab's choices (the peak is shared with the sensitivity tab: see
/// [`super::studies::Studies`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sweep {
    /// The input the sweep varies.
    pub variable: SweepVariable,
}

impl Default for Sweep {
    /// A sweep over speed.
    fn default() -> Self {
        Sweep {
            variable: SweepVariable::Speed,
        }
    }
}

impl Sweep {
    /// Applies an action of the sweep tab's scope (`bump` decides which inputs it can vary).
    pub fn handle(&mut self, action: Action, bump: &Bump) -> Effect {
        if action != Action::NextSweepVariable {
            return Effect::NONE;
        }
        let mut variable = next(&SweepVariable::ALL, self.variable);
        while !sweepable(variable, bump) {
            variable = next(&SweepVariable::ALL, variable);
        }
        self.variable = variable;
        Effect::RECOMPUTE
    }

    /// The sweep of each scenario on screen over the tab's range for these inputs.
    pub fn analysis(&self, inputs: &Inputs, scenarios: &[Scenario]) -> Result<Analysis, Error> {
        let values = sweep_values(self.variable, inputs)?;
        let cases = scenarios
            .iter()
            .map(|s| sweep::scenarios(s, self.variable, &values))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Analysis::Sweep {
            variable: self.variable,
            cases,
        })
    }

    /// The current value of the swept input (the operating point marked on the chart).
    pub fn operating_point(&self, inputs: &Inputs) -> f64 {
        match self.variable {
            SweepVariable::Speed => inputs.speed_kmh,
            SweepVariable::Height => inputs.bump.height_m(),
            SweepVariable::Length => inputs.bump.length_m(),
        }
    }
}

/// Whether the sweep view can vary this input of the bump (a flat-top has no single length;
/// a measured profile neither length nor height).
pub fn sweepable(variable: SweepVariable, bump: &Bump) -> bool {
    match variable {
        SweepVariable::Speed => true,
        SweepVariable::Height => bump.input(InputKey::HeightM).is_some(),
        SweepVariable::Length => bump.input(InputKey::LengthM).is_some(),
    }
}

/// The values the sweep view runs over, for the current inputs: speed 10–100 km/h in 1 km/h
/// steps (91 points); height from 0.5 cm up to the smaller of 25 cm and the shape's limit
/// (half the length, or the ramp length of a flat-top), in 0.5 cm steps; length from twice
/// the height (at least 0.2 m) to 10 m in 0.1 m steps.
pub fn sweep_values(variable: SweepVariable, inputs: &Inputs) -> Result<Vec<f64>, Error> {
    if !sweepable(variable, &inputs.bump) {
        return Err(Error::input(
            variable.name(),
            format!(
                "a {} bump has no {} to sweep",
                inputs.bump.shape().name(),
                variable.name()
            ),
        ));
    }
    let limit = match inputs.bump.input(InputKey::RampLengthM) {
        Some(InputValue::Length(ramp)) => ramp,
        _ => inputs.bump.length_m() / 2.0,
    };
    let range = match variable {
        SweepVariable::Speed => SweepRange {
            start: 10.0,
            stop: 100.0,
            step: 1.0,
        },
        SweepVariable::Height => SweepRange {
            start: 0.005,
            stop: limit.min(0.25),
            step: 0.005,
        },
        SweepVariable::Length => {
            let start = ((2.0 * inputs.bump.height_m()).max(0.2) / 0.1).ceil() * 0.1;
            SweepRange {
                start,
                stop: 10.0_f64.max(start),
                step: 0.1,
            }
        }
    };
    range.values(variable.name())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sweep_ranges_follow_the_inputs() {
        let inputs = Inputs {
            bump: Bump::Circular {
                length_m: 0.3,
                height_m: 0.1,
            },
            ..Inputs::default()
        };
        let heights = sweep_values(SweepVariable::Height, &inputs).unwrap();
        assert_eq!((heights[0], *heights.last().unwrap()), (0.005, 0.15));
        let lengths = sweep_values(SweepVariable::Length, &inputs).unwrap();
        assert!((lengths[0] - 0.2).abs() < 1e-12 && (*lengths.last().unwrap() - 10.0).abs() < 1e-9);
        assert_eq!(
            sweep_values(SweepVariable::Speed, &inputs).unwrap().len(),
            91
        );
    }

    #[test]
    fn the_next_variable_skips_what_the_bump_lacks() {
        let flat_top = Bump::PAPER_EXAMPLE
            .with_shape(crate::model::road::Shape::FlatTop)
            .unwrap();
        let mut sweep = Sweep::default();
        assert_eq!(
            sweep.handle(Action::NextSweepVariable, &flat_top),
            Effect::RECOMPUTE
        );
        assert_eq!(sweep.variable, SweepVariable::Height);
        let _ = sweep.handle(Action::NextSweepVariable, &flat_top);
        assert_eq!(
            sweep.variable,
            SweepVariable::Speed,
            "a flat-top has no single length"
        );
    }
}
