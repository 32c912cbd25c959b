//! The suspension switch: the paper's linear suspension, or the non-linear one (elastic
//! bump and rebound stops, asymmetric digressive damper, tables; see
//! [`crate::model::suspension`]) for every vehicle on screen.
//!
//! `n` switches it from anywhere outside text entry and overlays. While it is on, the inputs
//! pane shows a `susp.` row (which `Enter` and the arrows switch too), the scenario line says
//! so, the compression charts mark where a bump stop pushes with its peak force, and the peaks
//! pane lists the stops and dampers. Off, each vehicle runs the model its file asks for
//! (`[suspension] model`, linear for every preset). The stops, damper and tables are edited
//! in the vehicle file's `[suspension]` section, not in the form: the form says so and names
//! the parameters it will use (see [`form_note`]).

use crate::model::suspension::SuspensionModel;
use crate::model::vehicle::Vehicle;
use crate::tui::app::inputs::{Field, InputsPane};
use crate::tui::app::{Effect, Notice};

/// The other model.
pub fn other(model: SuspensionModel) -> SuspensionModel {
    match model {
        SuspensionModel::Linear => SuspensionModel::Nonlinear,
        SuspensionModel::Nonlinear => SuspensionModel::Linear,
    }
}

/// The value of the inputs pane's row.
pub fn text(model: SuspensionModel) -> &'static str {
    match model {
        SuspensionModel::Linear => "linear (paper)",
        SuspensionModel::Nonlinear => "non-linear (stops)",
    }
}

/// Switches the suspension model of the inputs, if the scenario stays valid with it.
pub fn toggle(pane: &mut InputsPane, vehicle: &Vehicle) -> Effect {
    let mut candidate = pane.values.clone();
    candidate.suspension = other(candidate.suspension);
    match candidate.scenario(vehicle.clone()) {
        Ok(_) => {
            let on = candidate.suspension == SuspensionModel::Nonlinear;
            pane.values = candidate;
            pane.error = None;
            keep_selection(pane);
            Effect {
                recompute: true,
                ..Effect::notice(Notice {
                    text: if on {
                        "non-linear suspension: elastic stops, asymmetric damper (n: back to linear)"
                    } else {
                        "linear suspension (the paper's)"
                    }
                    .into(),
                    is_error: false,
                })
            }
        }
        Err(error) => Effect::notice(Notice {
            text: error.to_string(),
            is_error: true,
        }),
    }
}

/// Moves the selection off the suspension row once that row is gone (switched off).
pub fn keep_selection(pane: &mut InputsPane) {
    if pane.field == Field::Suspension && !pane.values.fields().contains(&Field::Suspension) {
        pane.field = Field::Contact;
    }
}

/// What the vehicle form says about the non-linear parameters: where they are edited, and
/// the values a run will use, compactly (`damper 1750/5250 N·s/m · stops 600/1200 kN/m`).
pub fn form_note(vehicle: &Vehicle) -> String {
    let Some(section) = &vehicle.suspension else {
        return "non-linear suspension: the default stops; add a [suspension] section to the vehicle file to change them".into();
    };
    let axle = &section.front;
    let mut parts = Vec::new();
    if let Some(d) = &axle.damper {
        match (&d.table, d.compression_ns_per_m, d.rebound_ns_per_m) {
            (Some(t), _, _) => parts.push(format!("damper table of {} points", t.len())),
            (None, c, r) => {
                let c = c.unwrap_or(vehicle.front.damping_ns_per_m);
                let r = r.unwrap_or(vehicle.front.damping_ns_per_m);
                parts.push(format!("damper {c:.0}/{r:.0} N·s/m"));
            }
        }
    }
    let stop = |s: &Option<crate::model::suspension::Stop>| match s {
        Some(s) => match (&s.table, s.stiffness_n_per_m) {
            (Some(t), _) => format!("table {}", t.len()),
            (None, Some(k)) => format!("{:.0}", k / 1e3),
            (None, None) => "–".into(),
        },
        None => "default".into(),
    };
    parts.push(format!(
        "stops {}/{} kN/m",
        stop(&axle.bump_stop),
        stop(&axle.rebound_stop)
    ));
    format!(
        "suspension (front): {}; edited in the vehicle file's [suspension] section",
        parts.join(" · ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tui::app::inputs::Inputs;

    #[test]
    fn the_switch_turns_the_non_linear_suspension_on_and_off_with_its_row() {
        let vehicle = crate::presets::vehicle("D").unwrap();
        let mut pane = InputsPane::default();
        assert!(!pane.values.fields().contains(&Field::Suspension));
        let effect = toggle(&mut pane, &vehicle);
        assert!(effect.recompute);
        assert_eq!(pane.values.suspension, SuspensionModel::Nonlinear);
        assert!(pane.values.fields().contains(&Field::Suspension));
        let scenario = pane.values.scenario(vehicle.clone()).unwrap();
        assert_eq!(scenario.suspension, SuspensionModel::Nonlinear);
        pane.field = Field::Suspension;
        assert!(toggle(&mut pane, &vehicle).recompute);
        assert_eq!(pane.values.suspension, SuspensionModel::Linear);
        assert_eq!(
            pane.field,
            Field::Contact,
            "the selection leaves the vanished row"
        );
        // Off, the vehicle's own choice stands.
        let mut own = vehicle.clone();
        own.suspension.as_mut().unwrap().model = SuspensionModel::Nonlinear;
        let scenario = Inputs::default().scenario(own).unwrap();
        assert_eq!(scenario.suspension, SuspensionModel::Nonlinear);
    }

    /// With the full vehicle on (`M`), the switch runs the non-linear suspension on its four
    /// wheels: the scenarios it hands the simulator carry it, and their runs record each
    /// wheel's stops.
    #[test]
    fn the_switch_reaches_the_full_vehicle_on_every_wheel() {
        use crate::model::road::bump::Bump;
        use crate::tui::app::fullcar::FullCarState;
        use crate::tui::worker::Analysis;
        let vehicle = crate::presets::vehicle("D").unwrap();
        let mut pane = InputsPane::default();
        pane.values.bump = Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        };
        pane.values.speed_kmh = 30.0;
        let _ = toggle(&mut pane, &vehicle);
        let scenario = pane.values.scenario(vehicle).unwrap();
        let full = FullCarState {
            full: true,
            ..FullCarState::default()
        };
        let Some(Analysis::Full(runs)) = full.analysis(&[scenario], &pane.values) else {
            panic!("the full vehicle's analysis");
        };
        assert_eq!(runs[0].scenario.suspension, SuspensionModel::Nonlinear);
        let response = crate::model::fullcar::simulate_full(&runs[0]).unwrap();
        let forces = response.forces.expect("the non-linear run's forces");
        assert!(forces.wheels.iter().all(|w| w.bump_stop.struck()));
    }

    #[test]
    fn the_form_note_names_the_file_section_and_the_values() {
        let note = form_note(&crate::presets::vehicle("D").unwrap());
        assert!(note.contains("[suspension]"), "{note}");
        assert!(note.contains("1750/5250"), "{note}");
        assert!(note.contains("600/1200 kN/m"), "{note}");
    }
}
