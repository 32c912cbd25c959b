//! The sweep tab: which input its peak is drawn against, over which range, and the cases that
//! sweep needs.

use crate::error::Error;
use crate::model::road::Bump;
use crate::model::road::InputKey;
use crate::model::road::InputValue;
use crate::model::scenario::Scenario;
use crate::model::studies::sweep::{self, SweepRange, SweepVariable};
use crate::model::vehicle::Vehicle;
use crate::tui::app::editor::{Editor, Typed};
use crate::tui::app::inputs::Inputs;
use crate::tui::app::{Effect, next, position};
use crate::tui::keys::Action;
use crate::tui::worker::{Analysis, FullLayout};
use ratatui::crossterm::event::KeyEvent;

/// Most values the sweep view computes per vehicle: more than a chart has columns.
pub const MAX_VIEW_POINTS: usize = 1000;

/// The sweep tab's choices (the peak is shared with the sensitivity tab: see
/// [`super::studies::Studies`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The input the sweep varies.
    pub variable: SweepVariable,
    /// A range typed for each swept input (in [`SweepVariable::ALL`] order), in place of the
    /// default one until it is cleared.
    pub ranges: [Option<SweepRange>; 3],
    /// The range being typed, if any.
    pub editor: Option<Editor>,
}

impl Default for Sweep {
    /// A sweep over speed, on the default ranges.
    fn default() -> Self {
        Sweep {
            variable: SweepVariable::Speed,
            ranges: [None; 3],
            editor: None,
        }
    }
}

impl Sweep {
    /// The range typed for the swept input, if any.
    pub fn typed_range(&self) -> Option<SweepRange> {
        self.ranges[position(&SweepVariable::ALL, self.variable)]
    }

    /// The range the view sweeps for these inputs: the typed one, else the default one.
    pub fn range(&self, inputs: &Inputs) -> SweepRange {
        self.typed_range()
            .unwrap_or_else(|| default_range(self.variable, inputs))
    }

    /// Applies an action of the sweep tab's scope (`bump` decides which inputs it can vary).
    pub fn handle(&mut self, action: Action, bump: &Bump, inputs: &Inputs) -> Effect {
        if action == Action::EditSweepRange {
            self.editor = Some(Editor::new(range_text(self.variable, self.range(inputs))));
            return Effect::NONE;
        }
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

    /// Takes a key while the range is typed: Enter applies it when every value of it is a
    /// valid scenario for `vehicle` and these inputs (else the message says why, naming the
    /// value and its allowed range), Esc cancels; an empty range restores the default one.
    pub fn type_key(&mut self, key: KeyEvent, inputs: &Inputs, vehicle: &Vehicle) -> Effect {
        let Some(editor) = self.editor.as_mut() else {
            return Effect::NONE;
        };
        match editor.key(key) {
            Typed::Text => Effect::NONE,
            Typed::Cancel => {
                self.editor = None;
                Effect::NONE
            }
            Typed::Apply => {
                let text = editor.text.clone();
                match self.check_range(&text, inputs, vehicle) {
                    Ok(range) => {
                        self.ranges[position(&SweepVariable::ALL, self.variable)] = range;
                        self.editor = None;
                        Effect::RECOMPUTE
                    }
                    Err(error) => {
                        if let Some(editor) = self.editor.as_mut() {
                            editor.error = Some(error.to_string());
                        }
                        Effect::NONE
                    }
                }
            }
        }
    }

    /// The range typed, checked: read, at most [`MAX_VIEW_POINTS`] values, each a valid
    /// scenario. `None` for an empty text (the default range).
    fn check_range(
        &self,
        text: &str,
        inputs: &Inputs,
        vehicle: &Vehicle,
    ) -> Result<Option<SweepRange>, Error> {
        let Some(range) = parse_range(self.variable, text)? else {
            return Ok(None);
        };
        let values = checked_values(self.variable, range)?;
        let scenario = inputs.scenario(vehicle.clone())?;
        sweep::scenarios(&scenario, self.variable, &values)?;
        Ok(Some(range))
    }

    /// The sweep of each scenario on screen over the tab's range for these inputs; on the
    /// full vehicle when `full` gives its layout.
    pub fn analysis(
        &self,
        inputs: &Inputs,
        scenarios: &[Scenario],
        full: Option<FullLayout>,
    ) -> Result<Analysis, Error> {
        if !sweepable(self.variable, &inputs.bump) {
            return Err(not_sweepable(self.variable, &inputs.bump));
        }
        let values = match self.typed_range() {
            Some(range) => checked_values(self.variable, range)?,
            None => sweep_values(self.variable, inputs)?,
        };
        let cases = scenarios
            .iter()
            .map(|s| sweep::scenarios(s, self.variable, &values))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Analysis::Sweep {
            variable: self.variable,
            cases,
            full,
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

fn not_sweepable(variable: SweepVariable, bump: &Bump) -> Error {
    Error::input(
        variable.name(),
        format!(
            "a {} bump has no {} to sweep",
            bump.shape().name(),
            variable.name()
        ),
    )
}

/// The values of a typed range, refused when there are more than the view computes.
fn checked_values(variable: SweepVariable, range: SweepRange) -> Result<Vec<f64>, Error> {
    let field = format!("{} range", variable.name());
    let values = range.values(&field)?;
    if values.len() > MAX_VIEW_POINTS {
        return Err(Error::input(
            &field,
            format!(
                "{} values is more than the sweep view's {MAX_VIEW_POINTS}; use a coarser step",
                values.len()
            ),
        ));
    }
    Ok(values)
}

/// The text an edit of the range starts from: `from to step` in the input's unit.
pub fn range_text(variable: SweepVariable, range: SweepRange) -> String {
    let unit = variable.unit();
    let t = crate::format::trim_float;
    format!(
        "{}{unit} {}{unit} {}{unit}",
        t(range.start),
        t(range.stop),
        t(range.step)
    )
}

/// Reads a typed range, `from to [step]` (separated by spaces, commas or semicolons), each
/// value with an optional unit as the inputs take it (`20 150 5`, `30km/h 120km/h`, `2cm 20cm
/// 5mm`); a missing step is the default one. An empty text is `None`: the default range.
pub fn parse_range(variable: SweepVariable, text: &str) -> Result<Option<SweepRange>, Error> {
    let parts: Vec<&str> = text
        .split(|c: char| c.is_whitespace() || c == ',' || c == ';')
        .filter(|p| !p.is_empty())
        .collect();
    if parts.is_empty() {
        return Ok(None);
    }
    let field = format!("{} range", variable.name());
    let read = |name: &str, text: &str| -> Result<f64, Error> {
        let field = format!("{} {name}", variable.name());
        match variable {
            SweepVariable::Speed => {
                crate::units::parse_speed_mps(&field, text).map(|mps| mps * 3.6)
            }
            _ => crate::units::parse_length_m(&field, text),
        }
        .map(|v| (v * 1e9).round() / 1e9)
    };
    let (start, stop, step) = match parts.as_slice() {
        [from, to] => (read("from", from)?, read("to", to)?, default_step(variable)),
        [from, to, step] => (read("from", from)?, read("to", to)?, read("step", step)?),
        _ => {
            return Err(Error::input(
                &field,
                format!(
                    "type from, to and an optional step, e.g. {}",
                    match variable {
                        SweepVariable::Speed => "20 150 5",
                        SweepVariable::Height => "2cm 20cm 5mm",
                        SweepVariable::Length => "1 8 0.5",
                    }
                ),
            ));
        }
    };
    Ok(Some(SweepRange { start, stop, step }))
}

/// The step of the default range.
fn default_step(variable: SweepVariable) -> f64 {
    match variable {
        SweepVariable::Speed => 1.0,
        SweepVariable::Height => 0.005,
        SweepVariable::Length => 0.1,
    }
}

/// The values the sweep view runs over by default, for the current inputs.
pub fn sweep_values(variable: SweepVariable, inputs: &Inputs) -> Result<Vec<f64>, Error> {
    if !sweepable(variable, &inputs.bump) {
        return Err(not_sweepable(variable, &inputs.bump));
    }
    default_range(variable, inputs).values(variable.name())
}

/// The default range for the current inputs: speed 10–100 km/h in 1 km/h steps (91 points),
/// reaching further, to the next 10 km/h, when the speed in the inputs is higher; height from
/// 0.5 cm up to the smaller of 25 cm and the shape's limit (half the length, or the ramp
/// length of a flat-top), in 0.5 cm steps; length from twice the height (at least 0.2 m) to
/// 10 m in 0.1 m steps.
pub fn default_range(variable: SweepVariable, inputs: &Inputs) -> SweepRange {
    let limit = match inputs.bump.input(InputKey::RampLengthM) {
        Some(InputValue::Length(ramp)) => ramp,
        _ => inputs.bump.length_m() / 2.0,
    };
    match variable {
        SweepVariable::Speed => SweepRange {
            start: 10.0,
            stop: ((inputs.speed_kmh / 10.0).ceil() * 10.0).clamp(100.0, 300.0),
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
    }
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
    fn the_default_speed_range_reaches_the_speed_typed() {
        let inputs = Inputs {
            speed_kmh: 150.0,
            ..Inputs::default()
        };
        let speeds = sweep_values(SweepVariable::Speed, &inputs).unwrap();
        assert_eq!((speeds[0], *speeds.last().unwrap()), (10.0, 150.0));
    }

    #[test]
    fn typed_ranges_are_read_with_units_and_checked() {
        let speed = parse_range(SweepVariable::Speed, "20 150 5")
            .unwrap()
            .unwrap();
        assert_eq!((speed.start, speed.stop, speed.step), (20.0, 150.0, 5.0));
        let speed = parse_range(SweepVariable::Speed, "36km/h, 20m/s")
            .unwrap()
            .unwrap();
        assert_eq!((speed.start, speed.stop, speed.step), (36.0, 72.0, 1.0));
        let height = parse_range(SweepVariable::Height, "2cm 20cm 5mm")
            .unwrap()
            .unwrap();
        assert_eq!((height.start, height.stop, height.step), (0.02, 0.2, 0.005));
        assert_eq!(parse_range(SweepVariable::Speed, "  ").unwrap(), None);
        for bad in ["20", "1 2 3 4", "fast 100", "20 100 -1"] {
            let refused = parse_range(SweepVariable::Speed, bad)
                .and_then(|r| checked_values(SweepVariable::Speed, r.unwrap()).map(|_| ()));
            assert!(refused.is_err(), "{bad}");
        }
        let too_many = parse_range(SweepVariable::Speed, "1 300 0.1")
            .unwrap()
            .unwrap();
        let message = checked_values(SweepVariable::Speed, too_many)
            .unwrap_err()
            .to_string();
        assert!(message.contains("1000"), "{message}");
        // A speed past the model's limit is refused with its allowed range, at Enter.
        let mut sweep = Sweep {
            editor: Some(Editor::new("100 400 10".to_string())),
            ..Sweep::default()
        };
        let enter = KeyEvent::from(ratatui::crossterm::event::KeyCode::Enter);
        let vehicle = crate::presets::vehicle("C").unwrap();
        assert_eq!(
            sweep.type_key(enter, &Inputs::default(), &vehicle),
            Effect::NONE
        );
        let error = sweep.editor.as_ref().and_then(|e| e.error.clone()).unwrap();
        assert!(error.contains("300 km/h"), "{error}");
        assert_eq!(sweep.typed_range(), None);
        sweep.editor = Some(Editor::new("20 150 5".to_string()));
        assert_eq!(
            sweep.type_key(enter, &Inputs::default(), &vehicle),
            Effect::RECOMPUTE
        );
        assert_eq!(sweep.range(&Inputs::default()).stop, 150.0);
    }

    #[test]
    fn the_next_variable_skips_what_the_bump_lacks() {
        let flat_top = Bump::PAPER_EXAMPLE
            .with_shape(crate::model::road::Shape::FlatTop)
            .unwrap();
        let mut sweep = Sweep::default();
        assert_eq!(
            sweep.handle(Action::NextSweepVariable, &flat_top, &Inputs::default()),
            Effect::RECOMPUTE
        );
        assert_eq!(sweep.variable, SweepVariable::Height);
        let _ = sweep.handle(Action::NextSweepVariable, &flat_top, &Inputs::default());
        assert_eq!(
            sweep.variable,
            SweepVariable::Speed,
            "a flat-top has no single length"
        );
    }
}
