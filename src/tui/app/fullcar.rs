//! The full vehicle in the terminal UI: the model switch (`M`), the crossing's lateral offset,
//! the wheel the compression and load charts show, and the one-keystroke comparison of a bus,
//! a fire engine and a car over the TRL PR32 bus cushion (`B`).
//!
//! With the full vehicle the simulation view asks the worker for
//! [`Analysis::Full`]: each shown vehicle's [`FullScenario`] (the bump across the road from its
//! preset: a cushion, a one-sided bump, else the full width), run by the same
//! `studies::full::FullRun` as `bumpsim run --model full`.

use crate::model::fullcar::{Corner, FullScenario, check_offset};
use crate::model::road::Lateral;
use crate::model::scenario::Scenario;
use crate::model::vehicle::Vehicle;
use crate::tui::app::inputs::Inputs;
use crate::tui::app::{Effect, Notice};
use crate::tui::keys::Action;
use crate::tui::worker::{Analysis, FullLayout};

/// The offset keys' step (m).
pub const OFFSET_STEP_M: f64 = 0.1;

/// The preset `B` puts under the fleet.
pub const FLEET_CUSHION: &str = "pr32-bus-cushion";

/// The speed `B` sets (km/h): a bus's crossing speed over a cushion (PR32 measured buses at
/// about 15–25 km/h).
pub const FLEET_SPEED_KMH: f64 = 25.0;

/// The vehicles `B` compares, the last one selected.
pub const FLEET_COMPARED: [&str; 3] = ["city-bus", "fire-engine", "C"];

/// The vehicle model on screen and the full vehicle's own choices.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCarState {
    /// The full vehicle instead of the paper's half-car.
    pub full: bool,
    /// The wheel the compression and load charts show.
    pub wheel: Corner,
    /// The vehicle's centre line minus the bump's, left positive (m).
    pub offset_m: f64,
    /// The occupant point the acceleration chart shows, by name (`driver`); `None` for the
    /// centre of gravity, the paper's signal.
    pub seat: Option<String>,
}

impl Default for FullCarState {
    /// The half-car; front-left wheel; centred.
    fn default() -> Self {
        FullCarState {
            full: false,
            wheel: Corner::FrontLeft,
            offset_m: 0.0,
            seat: None,
        }
    }
}

impl FullCarState {
    /// How the bump of the inputs extends across the road: its preset's layout, with the
    /// cushion's width and side ramps as edited in the inputs pane (see [`Inputs::lateral`]).
    pub fn lateral(inputs: &Inputs) -> Lateral {
        inputs.lateral
    }

    /// The bump across the road and the offset, when the full vehicle is on (the sweep view
    /// runs its points on four wheels then).
    pub fn layout(&self, inputs: &Inputs) -> Option<FullLayout> {
        self.full.then(|| FullLayout {
            lateral: Self::lateral(inputs),
            offset_m: self.offset_m,
        })
    }

    /// The full-vehicle scenarios of the shown vehicles, when the full vehicle is on.
    pub fn analysis(&self, scenarios: &[Scenario], inputs: &Inputs) -> Option<Analysis> {
        if !self.full {
            return None;
        }
        let lateral = Self::lateral(inputs);
        Some(Analysis::Full(
            scenarios
                .iter()
                .map(|scenario| FullScenario {
                    scenario: scenario.clone(),
                    lateral,
                    offset_m: self.offset_m,
                })
                .collect(),
        ))
    }

    /// The line the inputs pane shows with the full vehicle: `full · cushion 1.4 m · off 0 m`
    /// (the bump across the road and the offset).
    pub fn layout_line(&self, inputs: &Inputs) -> String {
        if !self.full {
            return "half-car".to_string();
        }
        let across = match Self::lateral(inputs) {
            Lateral::FullWidth => "full width".to_string(),
            Lateral::Cushion {
                plateau_width_m, ..
            } => format!("cushion {} m", crate::format::trim_float(plateau_width_m)),
            Lateral::OneSided { side } => format!("{} side only", side.name()),
        };
        format!(
            "full · {across} · off {} m",
            crate::format::trim_float(self.offset_m)
        )
    }

    /// The occupant points of the vehicles on screen, each name once, the selected vehicle's
    /// (the last) first and in file order, then the others' in screen order.
    pub fn seats(vehicles: &[&Vehicle]) -> Vec<String> {
        let mut names: Vec<String> = Vec::new();
        let order = vehicles.iter().rev().take(1).chain(vehicles.iter());
        for vehicle in order {
            for occupant in &vehicle.occupants {
                if !names.contains(&occupant.name) {
                    names.push(occupant.name.clone());
                }
            }
        }
        names
    }

    /// `a`: the acceleration chart shows the next occupant point of the vehicles on screen,
    /// after the last the centre of gravity again. A notice names the point and the vehicles
    /// that have none of that name (they are left off the chart rather than drawn at another
    /// point).
    pub fn next_seat(&mut self, vehicles: &[&Vehicle]) -> Effect {
        if !self.full {
            return Effect::notice(Notice {
                text: "the occupant points need the full vehicle: press M".into(),
                is_error: true,
            });
        }
        let seats = Self::seats(vehicles);
        if seats.is_empty() {
            self.seat = None;
            return Effect::notice(Notice {
                text: "no vehicle on screen has occupant points ([[occupant]] in its file): \
                       the chart shows the centre of gravity"
                    .into(),
                is_error: false,
            });
        }
        let next = match &self.seat {
            None => Some(0),
            Some(name) => seats
                .iter()
                .position(|s| s == name)
                .map_or(Some(0), |i| (i + 1 < seats.len()).then_some(i + 1)),
        };
        self.seat = next.map(|i| seats[i].clone());
        let text = match &self.seat {
            None => "acceleration at the centre of gravity".to_string(),
            Some(name) => {
                let without: Vec<String> = vehicles
                    .iter()
                    .filter(|v| !v.occupants.iter().any(|o| &o.name == name))
                    .map(|v| crate::format::printable(&v.name).into_owned())
                    .collect();
                let mut text = format!(
                    "acceleration at the seat `{}`",
                    crate::format::printable(name)
                );
                if !without.is_empty() {
                    text.push_str(&format!(
                        " (not drawn for {}: no such point)",
                        without.join(", ")
                    ));
                }
                text
            }
        };
        Effect::notice(Notice {
            text,
            is_error: false,
        })
    }

    /// The full vehicle's keys of the simulation view.
    pub fn handle(&mut self, action: Action) -> Effect {
        if !self.full {
            return Effect::notice(Notice {
                text: "the full vehicle's keys need the full vehicle: press M".into(),
                is_error: true,
            });
        }
        match action {
            Action::NextWheel => {
                let i = (self.wheel.index() + 1) % Corner::ALL.len();
                self.wheel = Corner::ALL[i];
                Effect::NONE
            }
            Action::OffsetLeft | Action::OffsetRight => {
                let step = if action == Action::OffsetLeft {
                    OFFSET_STEP_M
                } else {
                    -OFFSET_STEP_M
                };
                let moved = ((self.offset_m + step) * 1e6).round() / 1e6;
                match check_offset(moved) {
                    Ok(()) => {
                        self.offset_m = moved;
                        Effect::RECOMPUTE
                    }
                    Err(e) => Effect::notice(Notice {
                        text: e.to_string(),
                        is_error: true,
                    }),
                }
            }
            _ => Effect::NONE,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cushion_presets_layout_is_kept_and_its_width_edited_with_the_other_inputs() {
        use crate::tui::app::inputs::{Field, InputsPane};
        let mut pane = InputsPane::default();
        let vehicle = crate::presets::vehicle("C").unwrap();
        assert_eq!(FullCarState::lateral(&pane.values), Lateral::FullWidth);
        assert!(!pane.values.fields().contains(&Field::PlateauWidth));
        pane.field = Field::Preset;
        while pane.values.preset.as_deref() != Some(FLEET_CUSHION) {
            let _ = pane.handle(Action::Increase, &vehicle);
        }
        assert!(pane.values.fields().contains(&Field::PlateauWidth));
        pane.field = Field::PlateauWidth;
        assert!(pane.handle(Action::Increase, &vehicle).recompute);
        let Lateral::Cushion {
            plateau_width_m, ..
        } = FullCarState::lateral(&pane.values)
        else {
            panic!("a cushion");
        };
        assert!((plateau_width_m - 1.5).abs() < 1e-12);
        // The reset takes the preset's value back.
        assert!(pane.handle(Action::ResetField, &vehicle).recompute);
        assert!(matches!(
            pane.values.lateral,
            Lateral::Cushion { plateau_width_m, .. } if (plateau_width_m - 1.4).abs() < 1e-12
        ));
        // A dimension along the road edited: still a cushion.
        pane.field = Field::Dimension(crate::model::road::InputKey::HeightM);
        let _ = pane.handle(Action::Increase, &vehicle);
        assert!(matches!(pane.values.lateral, Lateral::Cushion { .. }));
        // Below the narrowest plateau: refused, naming the field and the range; kept.
        pane.field = Field::PlateauWidth;
        for _ in 0..20 {
            let _ = pane.handle(Action::Decrease, &vehicle);
        }
        let message = pane.error.clone().unwrap_or_default();
        assert!(
            message.contains("plateau width") && message.contains("0.1"),
            "{message}"
        );
        assert!(matches!(
            pane.values.lateral,
            Lateral::Cushion { plateau_width_m, .. } if plateau_width_m >= 0.1
        ));
    }

    #[test]
    fn the_offset_steps_and_stops_at_its_limit() {
        let mut state = FullCarState {
            full: true,
            ..FullCarState::default()
        };
        assert!(state.handle(Action::OffsetLeft).recompute);
        assert_eq!(state.offset_m, 0.1);
        state.offset_m = 10.0;
        let refused = state.handle(Action::OffsetLeft);
        assert!(
            refused
                .notice
                .is_some_and(|n| n.is_error && n.text.contains("offset"))
        );
        assert_eq!(state.offset_m, 10.0);
        assert!(!state.handle(Action::NextWheel).recompute);
        assert_eq!(state.wheel, Corner::FrontRight);
    }
}
