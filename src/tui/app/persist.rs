//! The app's state to and from a [`Session`]: what is kept between runs and how it is put back.
//! Every value is checked as it is restored; one that no longer fits is left at its default
//! and named in the notice, and the rest is restored.

use crate::model::contact::TyreContact;
use crate::model::halfcar::Signal;
use crate::model::road::{Bump, InputKey, InputKind, InputValue, Shape};
use crate::model::studies::sweep::SweepVariable;
use crate::tui::app::{App, Focus, Inputs, SENSITIVITY_STEPS, Tab, VALIDATION_LOWPASS};
use crate::tui::session::{ScenarioState, Session, VERSION, ViewState};

impl App {
    /// The state a session keeps.
    pub fn session(&self) -> Session {
        let vehicles = &self.vehicles;
        let values = &self.inputs.values;
        let custom = vehicles.custom();
        Session {
            version: VERSION,
            selected: vehicles.reference(vehicles.selected),
            marked: (0..vehicles.entries.len())
                .filter(|&i| vehicles.marked[i])
                .map(|i| vehicles.reference(i))
                .collect(),
            custom_unsaved: vehicles.custom_unsaved(),
            scenario: scenario_state(values),
            view: ViewState {
                tab: self.tab.title().to_lowercase(),
                focus: match self.focus {
                    Focus::Vehicles => "vehicles",
                    Focus::Inputs => "inputs",
                    Focus::Map => "map",
                }
                .to_string(),
                field: self.inputs.field.label().to_string(),
                show_loads: self.simulation.show_loads,
                sweep: self.sweep.variable.name().to_string(),
                peak: self.studies.peak.key().to_string(),
                sensitivity_step: self.sensitivity.step,
                validation_case: self.validation.row,
                validation_lowpass_hz: self.validation.lowpass,
            },
            custom: vehicles.entries[custom].vehicle.clone(),
        }
    }

    /// Puts a session's state back; returns what could not be restored, in words.
    pub fn restore(&mut self, session: Session) -> Vec<String> {
        let mut problems = Vec::new();
        // The custom vehicle first: the selection and the marks may name it.
        match session.custom.validate() {
            Ok(()) => {
                let custom = self.vehicles.custom();
                self.vehicles.custom_baseline =
                    (!session.custom_unsaved).then(|| session.custom.clone());
                self.vehicles.entries[custom].vehicle = session.custom;
            }
            Err(error) => problems.push(format!("the custom vehicle ({error})")),
        }
        match self.vehicles.find(&session.selected) {
            Some(i) => self.vehicles.selected = i,
            None => problems.push(format!("the vehicle {}", describe(&session.selected))),
        }
        for reference in &session.marked {
            match self.vehicles.find(reference) {
                Some(i) => self.vehicles.marked[i] = true,
                None => problems.push(format!("the marked vehicle {}", describe(reference))),
            }
        }
        match inputs_from(&session.scenario, &self.inputs.presets) {
            Ok(inputs) => match inputs.scenario(self.vehicle().clone()) {
                Ok(_) => self.inputs.values = inputs,
                Err(error) => problems.push(format!("the scenario ({error})")),
            },
            Err(message) => problems.push(format!("the bump ({message})")),
        }
        self.restore_view(&session.view, &mut problems);
        problems
    }

    fn restore_view(&mut self, view: &ViewState, problems: &mut Vec<String>) {
        match Tab::ALL
            .into_iter()
            .find(|tab| tab.title().eq_ignore_ascii_case(&view.tab))
        {
            Some(tab) => self.tab = tab,
            None => problems.push(format!("the view `{}`", view.tab)),
        }
        self.focus = match view.focus.as_str() {
            "inputs" => Focus::Inputs,
            "map" if self.tab == Tab::Design => Focus::Map,
            _ => Focus::Vehicles,
        };
        if let Some(field) = self
            .inputs
            .values
            .fields()
            .into_iter()
            .find(|f| f.label() == view.field)
        {
            self.inputs.field = field;
        }
        self.simulation.show_loads = view.show_loads;
        if let Some(variable) = SweepVariable::ALL
            .into_iter()
            .find(|v| v.name() == view.sweep)
        {
            self.sweep.variable = variable;
        }
        if let Some(peak) = Signal::ALL.into_iter().find(|s| s.key() == view.peak) {
            self.studies.peak = peak;
        }
        if let Some(&step) = SENSITIVITY_STEPS
            .iter()
            .find(|&&s| (s - view.sensitivity_step).abs() < 1e-12)
        {
            self.sensitivity.step = step;
        }
        let cases = self.validation.table.as_ref().map_or(0, |t| t.rows.len());
        if view.validation_case < cases {
            self.validation.row = view.validation_case;
        }
        if let Some(&lowpass) = VALIDATION_LOWPASS
            .iter()
            .find(|l| **l == view.validation_lowpass_hz)
        {
            self.validation.lowpass = lowpass;
        }
    }
}

fn describe(reference: &crate::tui::session::VehicleRef) -> String {
    use crate::tui::session::VehicleRef;
    match reference {
        VehicleRef::Category(name) => format!("`{name}`"),
        VehicleRef::File(path) => path.display().to_string(),
        VehicleRef::Custom => "custom".into(),
    }
}

/// The inputs as a session writes them.
fn scenario_state(values: &Inputs) -> ScenarioState {
    let mut inputs = toml::Table::new();
    for input in values.bump.shape().inputs() {
        let value = match values.bump.input(input.key) {
            Some(InputValue::Length(v)) => toml::Value::Float(v),
            Some(InputValue::Choice(c)) => toml::Value::String(c.to_string()),
            // Absolute, so that the next start finds it from any directory.
            Some(InputValue::File(f)) => toml::Value::String(
                std::fs::canonicalize(&f).map_or(f, |p| p.display().to_string()),
            ),
            None => continue,
        };
        inputs.insert(input.key.as_str().to_string(), value);
    }
    ScenarioState {
        preset: values.preset.clone(),
        shape: values.bump.shape().name().to_string(),
        inputs,
        speed_kmh: values.speed_kmh,
        paper_profile: values.paper_profile,
        points: values.points,
        enveloping: values.enveloping,
        tyre_contact: values.tyre_contact.name().to_string(),
    }
}

/// The inputs a session wrote, each checked (a profile is read again from its file).
fn inputs_from(
    state: &ScenarioState,
    presets: &[crate::bumps::BumpPreset],
) -> Result<Inputs, String> {
    let shape = Shape::from_name(&state.shape).map_err(|e| e.to_string())?;
    let bump = if shape == Shape::Profile {
        let file = state
            .inputs
            .get(InputKey::File.as_str())
            .and_then(toml::Value::as_str)
            .ok_or("a profile without its file")?;
        crate::bumps::load_profile_csv(std::path::Path::new(file)).map_err(|e| e.to_string())?
    } else {
        let mut values = Vec::new();
        for (key, value) in &state.inputs {
            let key = InputKey::from_text(key).ok_or_else(|| format!("no input `{key}`"))?;
            let kind = shape
                .input(key)
                .map(|input| input.kind)
                .ok_or_else(|| format!("a {} bump has no input `{key}`", shape.name()))?;
            let value = match (kind, value) {
                (InputKind::Length { .. }, toml::Value::Float(v)) => InputValue::Length(*v),
                (InputKind::Length { .. }, toml::Value::Integer(v)) => {
                    InputValue::Length(*v as f64)
                }
                (InputKind::Choice { options, .. }, toml::Value::String(name)) => options
                    .iter()
                    .find(|o| **o == name.as_str())
                    .map(|o| InputValue::Choice(o))
                    .ok_or_else(|| format!("`{name}` is not one of {}", options.join(", ")))?,
                _ => return Err(format!("`{key}` = {value} does not fit the input")),
            };
            values.push((key, value));
        }
        Bump::from_inputs(shape, &values).map_err(|e| e.to_string())?
    };
    // The preset's name is kept only while the bump is still that preset, and with it its
    // layout across the road (a cushion's edited width is not kept between sessions).
    let preset = state
        .preset
        .as_ref()
        .filter(|name| presets.iter().any(|p| &p.name == *name && p.bump == bump))
        .cloned();
    let lateral = preset
        .as_ref()
        .and_then(|name| presets.iter().find(|p| &p.name == name))
        .map_or(crate::model::road::Lateral::FullWidth, |p| p.lateral);
    let tyre_contact = TyreContact::ALL
        .into_iter()
        .find(|c| c.name() == state.tyre_contact)
        .ok_or_else(|| format!("no tyre contact `{}`", state.tyre_contact))?;
    Ok(Inputs {
        bump,
        preset,
        speed_kmh: state.speed_kmh,
        paper_profile: state.paper_profile,
        points: state.points,
        enveloping: state.enveloping,
        tyre_contact,
        // Not kept between sessions: a session starts with each vehicle's own model.
        suspension: crate::model::suspension::SuspensionModel::Linear,
        lateral,
    })
}
