//! The bump and speed inputs pane: the values (bump, preset, speed, profile, enveloping,
//! contact), the selected row, and stepping or typing a value, each checked before it is taken.

use crate::bumps::BumpPreset;
use crate::config::Units;
use crate::error::Error;
use crate::model::contact::TyreContact;
use crate::model::road::InputKey;
use crate::model::road::{Bump, Lateral, ProfileMode};
use crate::model::road::{InputKind, InputValue, Shape, ShapeInput};
use crate::model::scenario::{Scenario, mps_to_kmh};
use crate::model::suspension::SuspensionModel;
use crate::model::vehicle::Vehicle;
use crate::tui::app::editor::{Editor, Typed};
use crate::tui::app::{Effect, position, step_index};
use crate::tui::keys::Action;
use crate::units;

use ratatui::crossterm::event::KeyEvent;

/// A row of the inputs pane. The bump's rows depend on its shape (see [`Inputs::fields`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// A built-in bump preset (or a bump file, typed).
    Preset,
    /// The bump's shape (or a CSV profile, typed).
    Shape,
    /// One of the shape's own inputs, by key (`length_m`, `height_m`, `ramp_length_m`, …).
    Dimension(InputKey),
    /// A speed cushion's plateau width across the road (shown for a cushion).
    PlateauWidth,
    /// A speed cushion's side ramp gradient, 1:N (shown for a cushion).
    SideRamp,
    /// Vehicle speed.
    Speed,
    /// Exact arc or the paper's discretization (circular bumps).
    Profile,
    /// Segments per half for the paper profile.
    Points,
    /// Point contact or the rolling rigid tyre.
    Enveloping,
    /// The paper's linear tyre, or one that never pulls (the wheel can leave the road).
    Contact,
    /// The non-linear suspension (stops, asymmetric damper, tables), shown while it is on
    /// (see [`crate::tui::app::suspension`]).
    Suspension,
}

impl Field {
    /// Label shown in the pane.
    pub fn label(self) -> &'static str {
        match self {
            Field::Preset => "preset",
            Field::Shape => "shape",
            Field::Dimension(key) => shape_input(key).map_or(key.as_str(), |input| input.field),
            Field::PlateauWidth => "plateau width",
            Field::SideRamp => "side ramp",
            Field::Speed => "speed",
            Field::Profile => "profile",
            Field::Points => "points",
            Field::Enveloping => "tyre",
            Field::Contact => "contact",
            Field::Suspension => "susp.",
        }
    }

    /// (coarse, fine) step of a numeric field.
    fn steps(self) -> (f64, f64) {
        match self {
            Field::Dimension(InputKey::HeightM) => (0.01, 0.001),
            Field::Dimension(_) | Field::PlateauWidth => (0.1, 0.01),
            Field::SideRamp => (1.0, 0.5),
            Field::Speed => (5.0, 1.0),
            _ => (1.0, 1.0),
        }
    }

    /// Whether Enter steps to the next choice instead of opening an editor.
    /// Whether the field holds a number that can be typed straight away (a digit opens its
    /// editor with that digit).
    pub fn takes_digits(self) -> bool {
        matches!(
            self,
            Field::Speed | Field::Points | Field::PlateauWidth | Field::SideRamp
        ) || matches!(self, Field::Dimension(key) if matches!(
            shape_input(key).map(|i| i.kind),
            Some(InputKind::Length { .. })
        ))
    }

    fn cycles(self) -> bool {
        match self {
            Field::Profile | Field::Enveloping | Field::Contact | Field::Suspension => true,
            Field::Dimension(key) => matches!(
                shape_input(key).map(|i| i.kind),
                Some(InputKind::Choice { .. })
            ),
            _ => false,
        }
    }
}

/// The description of a shape input by key (the same key means the same input in every shape).
fn shape_input(key: InputKey) -> Option<&'static ShapeInput> {
    Shape::ALL.iter().find_map(|shape| shape.input(key))
}

/// The bump, speed and model options as the user set them.
#[derive(Debug, Clone, PartialEq)]
pub struct Inputs {
    /// The bump, of any shape.
    pub bump: Bump,
    /// The preset the bump came from, until it is edited.
    pub preset: Option<String>,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// The paper's discretization instead of the exact arc (circular bumps only).
    pub paper_profile: bool,
    /// Segments per half for the paper profile.
    pub points: u32,
    /// See the road through the tyre (rolling rigid circle) instead of a point contact.
    pub enveloping: bool,
    /// The tyre model.
    pub tyre_contact: TyreContact,
    /// The non-linear suspension for every vehicle (`Linear`: each vehicle's own choice).
    pub suspension: SuspensionModel,
    /// How the bump extends across the road, for the full vehicle: a preset's layout (a
    /// cushion, a one-sided bump) when one is chosen, kept while the bump's dimensions are
    /// edited; the full width otherwise. The half-car reads the bump across the whole road.
    pub lateral: Lateral,
}

impl Default for Inputs {
    /// The default scenario's bump and speed: 4 m × 6 cm at 50 km/h.
    fn default() -> Self {
        Inputs {
            bump: Bump::PAPER_EXAMPLE,
            preset: None,
            speed_kmh: 50.0,
            paper_profile: false,
            points: ProfileMode::DEFAULT_POINTS,
            enveloping: false,
            tyre_contact: TyreContact::Linear,
            suspension: SuspensionModel::Linear,
            lateral: Lateral::FullWidth,
        }
    }
}

impl Inputs {
    /// The rows of the inputs pane for this bump: preset and shape, the shape's own inputs,
    /// the speed, the profile mode (circular bumps), and the tyre.
    pub fn fields(&self) -> Vec<Field> {
        let mut fields = vec![Field::Preset, Field::Shape];
        fields.extend(
            self.bump
                .shape()
                .inputs()
                .iter()
                .map(|input| Field::Dimension(input.key)),
        );
        if matches!(self.lateral, Lateral::Cushion { .. }) {
            fields.extend([Field::PlateauWidth, Field::SideRamp]);
        }
        fields.push(Field::Speed);
        if self.bump.shape() == Shape::Circular {
            fields.push(Field::Profile);
            if self.paper_profile {
                fields.push(Field::Points);
            }
        }
        fields.push(Field::Enveloping);
        fields.push(Field::Contact);
        if self.suspension == SuspensionModel::Nonlinear {
            fields.push(Field::Suspension);
        }
        fields
    }

    /// The profile mode these inputs select (the paper's only applies to a circular bump).
    pub fn profile(&self) -> ProfileMode {
        if self.paper_profile && self.bump.shape() == Shape::Circular {
            ProfileMode::Paper {
                points_per_half: self.points,
            }
        } else {
            ProfileMode::Exact
        }
    }

    /// The value of a field as shown.
    pub fn text(&self, field: Field) -> String {
        use crate::format::trim_float;
        match field {
            Field::Preset => self.preset.clone().unwrap_or_else(|| "–".to_string()),
            Field::Shape => self.bump.shape().name().to_string(),
            Field::Dimension(key) => match self.bump.input(key) {
                Some(InputValue::Length(v)) => format!("{} m", trim_float(v)),
                Some(InputValue::Choice(c)) => c.to_string(),
                Some(InputValue::File(f)) => f,
                None => String::new(),
            },
            Field::PlateauWidth => match self.lateral {
                Lateral::Cushion {
                    plateau_width_m, ..
                } => format!("{} m", trim_float(plateau_width_m)),
                _ => String::new(),
            },
            Field::SideRamp => match self.lateral {
                Lateral::Cushion {
                    side_ramp_ratio, ..
                } => format!("1:{}", trim_float(side_ramp_ratio)),
                _ => String::new(),
            },
            Field::Speed => format!("{} km/h", trim_float(self.speed_kmh)),
            Field::Profile => if self.paper_profile { "paper" } else { "exact" }.to_string(),
            Field::Points => self.points.to_string(),
            Field::Enveloping => if self.enveloping {
                "rolling (enveloping)"
            } else {
                "point contact"
            }
            .to_string(),
            Field::Contact => match self.tyre_contact {
                TyreContact::Linear => "linear (may pull)",
                TyreContact::Unilateral => "unilateral (can lift)",
            }
            .to_string(),
            Field::Suspension => crate::tui::app::suspension::text(self.suspension).to_string(),
        }
    }

    /// The scenario for a vehicle and these inputs, checked.
    pub fn scenario(&self, vehicle: Vehicle) -> Result<Scenario, Error> {
        let mut scenario =
            Scenario::new(vehicle, self.bump.clone(), self.profile(), self.speed_kmh);
        scenario.enveloping = self.enveloping;
        scenario.tyre_contact = self.tyre_contact;
        if self.suspension == SuspensionModel::Nonlinear {
            scenario.suspension = SuspensionModel::Nonlinear;
        }
        scenario.validate()?;
        self.lateral.validate()?;
        Ok(scenario)
    }

    /// The text an editor starts with: the number in the shown unit (metric: bare, in km/h
    /// or metres; imperial: with its unit), or the name or path as shown.
    fn edit_text(&self, field: Field, units: Units) -> String {
        match field {
            Field::Dimension(key) => match self.bump.input(key) {
                Some(InputValue::Length(v)) => units.edit_length(v, key == InputKey::HeightM),
                _ => self.text(field),
            },
            Field::Speed => units.edit_speed(self.speed_kmh),
            Field::PlateauWidth => match self.lateral {
                Lateral::Cushion {
                    plateau_width_m, ..
                } => units.edit_length(plateau_width_m, false),
                _ => String::new(),
            },
            Field::SideRamp => match self.lateral {
                Lateral::Cushion {
                    side_ramp_ratio, ..
                } => crate::format::trim_float(side_ramp_ratio),
                _ => String::new(),
            },
            Field::Preset if self.preset.is_none() => String::new(),
            _ => self.text(field),
        }
    }
}

/// The inputs pane: the values, the selected row, the value being typed and the last refusal.
#[derive(Debug)]
pub struct InputsPane {
    /// Bump, speed and profile.
    pub values: Inputs,
    /// The selected row.
    pub field: Field,
    /// The selected row's value being typed, if any.
    pub editor: Option<Editor>,
    /// Why the last step of an input was refused (shown in the pane).
    pub error: Option<String>,
    /// The built-in bump presets, in the order the preset row cycles through them.
    pub presets: Vec<BumpPreset>,
    /// What a reset goes back to: the default scenario, or the configuration's.
    pub defaults: Inputs,
    /// The units speeds and lengths are shown in, and a plain number typed is read in.
    pub units: Units,
}

impl Default for InputsPane {
    /// The default scenario's inputs with the bump's length selected.
    fn default() -> Self {
        InputsPane {
            values: Inputs::default(),
            field: Field::Dimension(InputKey::LengthM),
            editor: None,
            error: None,
            presets: crate::bumps::builtin_bumps(),
            defaults: Inputs::default(),
            units: Units::Metric,
        }
    }
}

impl InputsPane {
    /// The value of a field as the pane shows it: speeds and bump lengths in the pane's
    /// units, the rest as [`Inputs::text`] gives it.
    pub fn shown(&self, field: Field) -> String {
        match field {
            Field::Speed => self.units.speed(self.values.speed_kmh),
            Field::PlateauWidth => match self.values.lateral {
                Lateral::Cushion {
                    plateau_width_m, ..
                } => self.units.length(plateau_width_m, false),
                _ => String::new(),
            },
            Field::Dimension(key) => match self.values.bump.input(key) {
                Some(InputValue::Length(v)) => self.units.length(v, key == InputKey::HeightM),
                _ => self.values.text(field),
            },
            _ => self.values.text(field),
        }
    }

    /// The design speed of the preset the bump came from, if it has one.
    pub fn preset_design_speed(&self) -> Option<f64> {
        let name = self.values.preset.as_ref()?;
        self.presets
            .iter()
            .find(|p| &p.name == name)?
            .design_speed_kmh
    }

    /// Why the pane shows a refusal: the editor's last Enter, else the last step.
    pub fn message(&self) -> Option<String> {
        self.editor
            .as_ref()
            .and_then(|e| e.error.clone())
            .or_else(|| self.error.clone())
    }

    /// Starts typing a new value for the selected field with `first` (a digit or a decimal
    /// point typed while the field is selected): the number typed replaces the value, and the
    /// key never reaches a binding (so `3` here is text, not the sensitivity view). False when
    /// the field does not take numbers.
    pub fn begin_typing(&mut self, first: char) -> bool {
        if self.editor.is_some() || !self.field.takes_digits() {
            return false;
        }
        self.editor = Some(Editor::typed(first));
        true
    }

    /// Applies an action of the inputs scope. Every new value is checked as a scenario with
    /// the selected `vehicle`; a refused one leaves the values as they were.
    pub fn handle(&mut self, action: Action, vehicle: &Vehicle) -> Effect {
        match action {
            Action::Up | Action::Down => {
                let fields = self.values.fields();
                let i = position(&fields, self.field);
                self.field = fields[step_index(i, fields.len(), action == Action::Down)];
                Effect::NONE
            }
            Action::Increase | Action::Decrease | Action::IncreaseFine | Action::DecreaseFine => {
                let (coarse, fine) = self.field.steps();
                let step = match action {
                    Action::Increase => coarse,
                    Action::Decrease => -coarse,
                    Action::IncreaseFine => fine,
                    _ => -fine,
                };
                self.step_field(step, vehicle)
            }
            Action::ResetField => self.reset_field(vehicle),
            Action::DesignSpeed => self.go_to_design_speed(vehicle),
            Action::Edit if self.field.cycles() => self.step_field(1.0, vehicle),
            Action::Edit => {
                self.editor = Some(Editor::new(self.values.edit_text(self.field, self.units)));
                Effect::NONE
            }
            _ => Effect::NONE,
        }
    }

    /// Takes a key while the selected row's value is typed; Enter applies it if it parses and
    /// makes a valid scenario, else the editor stays open and says why.
    pub fn type_key(&mut self, key: KeyEvent, vehicle: &Vehicle) -> Effect {
        let Some(editor) = self.editor.as_mut() else {
            return Effect::NONE;
        };
        match editor.key(key) {
            Typed::Text => Effect::NONE,
            Typed::Cancel => {
                self.editor = None;
                Effect::NONE
            }
            Typed::Apply
                if !editor.changed()
                    && !editor.original.is_empty()
                    && matches!(self.field, Field::Speed | Field::Dimension(_))
                    && self.field.takes_digits() =>
            {
                // A number applied as it opened: the value stays exactly as it is (the text
                // shown may be rounded, in another unit).
                self.editor = None;
                Effect::NONE
            }
            Typed::Apply => {
                let text = editor.text.clone();
                let outcome = self
                    .parse(self.field, &text)
                    .and_then(|candidate| self.adopt(candidate, vehicle));
                match outcome {
                    Ok(()) => {
                        self.editor = None;
                        self.error = None;
                        Effect::RECOMPUTE
                    }
                    Err(message) => {
                        if let Some(editor) = self.editor.as_mut() {
                            editor.error = Some(message);
                        }
                        Effect::NONE
                    }
                }
            }
        }
    }

    /// Steps or cycles the selected field; an out-of-range result is refused with its message.
    fn step_field(&mut self, step: f64, vehicle: &Vehicle) -> Effect {
        let mut candidate = self.values.clone();
        let round = |v: f64| (v * 1e9).round() / 1e9;
        let forward = step > 0.0;
        let changed: Result<(), Error> = match self.field {
            Field::Preset => {
                let presets = &self.presets;
                let at = candidate
                    .preset
                    .as_ref()
                    .and_then(|name| presets.iter().position(|p| &p.name == name));
                let next = match (at, forward) {
                    (None, true) => 0,
                    (None, false) => presets.len() - 1,
                    (Some(i), true) => (i + 1) % presets.len(),
                    (Some(i), false) => (i + presets.len() - 1) % presets.len(),
                };
                candidate.bump = presets[next].bump.clone();
                candidate.preset = Some(presets[next].name.clone());
                candidate.lateral = presets[next].lateral;
                Ok(())
            }
            Field::Shape => {
                // The analytic shapes; a measured profile is typed in (Enter).
                let shapes: Vec<Shape> = Shape::ALL
                    .into_iter()
                    .filter(|s| *s != Shape::Profile)
                    .collect();
                let at = position(&shapes, candidate.bump.shape());
                let next = if forward {
                    (at + 1) % shapes.len()
                } else {
                    (at + shapes.len() - 1) % shapes.len()
                };
                match candidate.bump.with_shape(shapes[next]) {
                    Some(bump) => {
                        candidate.bump = bump;
                        candidate.preset = None;
                        Ok(())
                    }
                    None => Err(Error::input("shape", "this shape needs a profile file")),
                }
            }
            Field::Dimension(key) => {
                match (candidate.bump.input(key), shape_input(key).map(|i| i.kind)) {
                    (Some(InputValue::Length(v)), _) => {
                        candidate.preset = None;
                        candidate
                            .bump
                            .set_input(key, InputValue::Length(round(v + step)))
                    }
                    (
                        Some(InputValue::Choice(current)),
                        Some(InputKind::Choice { options, .. }),
                    ) => {
                        let at = options.iter().position(|o| *o == current).unwrap_or(0);
                        let next = if forward {
                            (at + 1) % options.len()
                        } else {
                            (at + options.len() - 1) % options.len()
                        };
                        candidate.preset = None;
                        candidate
                            .bump
                            .set_input(key, InputValue::Choice(options[next]))
                    }
                    // A file is typed (Enter).
                    _ => return Effect::NONE,
                }
            }
            Field::Speed => {
                candidate.speed_kmh = round(candidate.speed_kmh + step);
                Ok(())
            }
            Field::PlateauWidth | Field::SideRamp => {
                let field = self.field;
                match &mut candidate.lateral {
                    Lateral::Cushion {
                        plateau_width_m,
                        side_ramp_ratio,
                    } => {
                        let value = if field == Field::PlateauWidth {
                            plateau_width_m
                        } else {
                            side_ramp_ratio
                        };
                        *value = round(*value + step);
                        candidate.preset = None;
                        candidate.lateral.validate()
                    }
                    _ => return Effect::NONE,
                }
            }
            Field::Profile => {
                candidate.paper_profile = !candidate.paper_profile;
                Ok(())
            }
            Field::Enveloping => {
                candidate.enveloping = !candidate.enveloping;
                Ok(())
            }
            Field::Contact => {
                candidate.tyre_contact = match candidate.tyre_contact {
                    TyreContact::Linear => TyreContact::Unilateral,
                    TyreContact::Unilateral => TyreContact::Linear,
                };
                Ok(())
            }
            Field::Suspension => {
                candidate.suspension = crate::tui::app::suspension::other(candidate.suspension);
                Ok(())
            }
            Field::Points => {
                let value = i64::from(candidate.points) + step as i64;
                match u32::try_from(value)
                    .ok()
                    .filter(|v| (1..=ProfileMode::MAX_POINTS).contains(v))
                {
                    Some(points) => {
                        candidate.points = points;
                        Ok(())
                    }
                    None => Err(Error::input(
                        "points",
                        format!(
                            "{value} is not allowed; it must be a whole number from 1 to {}",
                            ProfileMode::MAX_POINTS
                        ),
                    )),
                }
            }
        };
        if let Err(error) = changed {
            self.error = Some(error.to_string());
            return Effect::NONE;
        }
        match self.adopt(candidate, vehicle) {
            Ok(()) => Effect::RECOMPUTE,
            Err(_) => Effect::NONE,
        }
    }

    /// Sets the selected field back to its default ([`InputsPane::defaults`], else the shape's
    /// own default); the preset and shape rows take the default bump. Refused, with its
    /// message, when the default does not fit the other inputs (a default height on a short
    /// bump).
    /// Sets the speed to the design speed of the bump's preset; says so when it has none.
    fn go_to_design_speed(&mut self, vehicle: &Vehicle) -> Effect {
        let Some(speed_kmh) = self.preset_design_speed() else {
            self.error = Some(match &self.values.preset {
                Some(name) => format!("the preset {name} gives no design speed"),
                None => "the bump is not a preset: it has no design speed".to_string(),
            });
            return Effect::NONE;
        };
        let mut candidate = self.values.clone();
        candidate.speed_kmh = speed_kmh;
        self.field = Field::Speed;
        match self.adopt(candidate, vehicle) {
            Ok(()) => Effect::RECOMPUTE,
            Err(_) => Effect::NONE,
        }
    }

    fn reset_field(&mut self, vehicle: &Vehicle) -> Effect {
        let mut candidate = self.values.clone();
        let defaults = &self.defaults;
        match self.field {
            Field::Preset | Field::Shape => candidate.bump = defaults.bump.clone(),
            Field::Dimension(key) => {
                let shape = candidate.bump.shape();
                let value = if defaults.bump.shape() == shape {
                    defaults.bump.input(key)
                } else {
                    match shape.input(key).map(|input| input.kind) {
                        Some(InputKind::Length { default_m, .. }) => {
                            Some(InputValue::Length(default_m))
                        }
                        Some(InputKind::Choice { default, .. }) => {
                            Some(InputValue::Choice(default))
                        }
                        _ => None,
                    }
                };
                // A profile's file has no default: pick another preset or shape instead.
                let Some(value) = value.filter(|v| !matches!(v, InputValue::File(_))) else {
                    return Effect::NONE;
                };
                if let Err(error) = candidate.bump.set_input(key, value) {
                    self.error = Some(error.to_string());
                    return Effect::NONE;
                }
            }
            Field::PlateauWidth | Field::SideRamp => {
                // The cushion's own values: the preset whose bump this is, else the defaults'.
                let origin = self
                    .presets
                    .iter()
                    .find(|p| {
                        p.bump == candidate.bump && matches!(p.lateral, Lateral::Cushion { .. })
                    })
                    .map(|p| p.lateral)
                    .or_else(|| {
                        matches!(defaults.lateral, Lateral::Cushion { .. })
                            .then_some(defaults.lateral)
                    });
                let (
                    Some(Lateral::Cushion {
                        plateau_width_m: w0,
                        side_ramp_ratio: n0,
                    }),
                    Lateral::Cushion {
                        plateau_width_m,
                        side_ramp_ratio,
                    },
                ) = (origin, &mut candidate.lateral)
                else {
                    self.error = Some(format!(
                        "{}: this cushion has no default; choose a cushion preset",
                        self.field.label()
                    ));
                    return Effect::NONE;
                };
                if self.field == Field::PlateauWidth {
                    *plateau_width_m = w0;
                } else {
                    *side_ramp_ratio = n0;
                }
            }
            Field::Speed => candidate.speed_kmh = defaults.speed_kmh,
            Field::Profile => candidate.paper_profile = defaults.paper_profile,
            Field::Points => candidate.points = defaults.points,
            Field::Enveloping => candidate.enveloping = defaults.enveloping,
            Field::Contact => candidate.tyre_contact = defaults.tyre_contact,
            Field::Suspension => candidate.suspension = defaults.suspension,
        }
        if matches!(self.field, Field::Preset | Field::Shape) {
            candidate.lateral = defaults.lateral;
        }
        candidate.preset =
            if candidate.bump == defaults.bump && candidate.lateral == defaults.lateral {
                defaults.preset.clone()
            } else if candidate.bump == self.values.bump {
                candidate.preset.clone()
            } else {
                None
            };
        match self.adopt(candidate, vehicle) {
            Ok(()) => Effect::RECOMPUTE,
            Err(_) => Effect::NONE,
        }
    }

    /// Sets every input back to its default, closing an editor.
    pub fn reset_all(&mut self) {
        self.values = self.defaults.clone();
        self.editor = None;
        self.error = None;
        let fields = self.values.fields();
        if !fields.contains(&self.field) {
            // The first of the bump's own inputs (fields start with preset and shape).
            self.field = fields.get(2).copied().unwrap_or(Field::Preset);
        }
    }

    /// Takes new values if they make a valid scenario; otherwise keeps the old ones and
    /// records why.
    fn adopt(&mut self, candidate: Inputs, vehicle: &Vehicle) -> Result<(), String> {
        match candidate.scenario(vehicle.clone()) {
            Ok(_) => {
                self.values = candidate;
                self.error = None;
                crate::tui::app::suspension::keep_selection(self);
                Ok(())
            }
            Err(error) => {
                let message = error.to_string();
                self.error = Some(message.clone());
                Err(message)
            }
        }
    }

    /// The values with `field` set from typed `text` (not yet checked as a scenario).
    fn parse(&self, field: Field, text: &str) -> Result<Inputs, String> {
        let mut candidate = self.values.clone();
        let label = field.label();
        let trimmed = text.trim();
        let parsed: Result<(), Error> = match field {
            // A preset's name or a bump file.
            Field::Preset => crate::bumps::resolve_bump(trimmed).and_then(|preset| {
                candidate.bump = preset.full_width_bump()?;
                candidate.preset = Some(preset.name);
                candidate.lateral = preset.lateral;
                Ok(())
            }),
            Field::PlateauWidth | Field::SideRamp => {
                let value = if field == Field::PlateauWidth {
                    units::parse_length_m(
                        label,
                        &self.units.typed(text, self.units.length_unit(false)),
                    )
                } else {
                    parse_ratio(label, trimmed)
                };
                value.and_then(|v| {
                    if let Lateral::Cushion {
                        plateau_width_m,
                        side_ramp_ratio,
                    } = &mut candidate.lateral
                    {
                        if field == Field::PlateauWidth {
                            *plateau_width_m = v;
                        } else {
                            *side_ramp_ratio = v;
                        }
                        candidate.preset = None;
                    }
                    candidate.lateral.validate()
                })
            }
            // A shape's name, or the path of a CSV profile.
            Field::Shape => match Shape::from_name(trimmed) {
                Ok(shape) => candidate
                    .bump
                    .with_shape(shape)
                    .map(|bump| {
                        candidate.bump = bump;
                        candidate.preset = None;
                    })
                    .ok_or_else(|| {
                        Error::input("shape", "a profile is read from a CSV file: type its path")
                    }),
                Err(_) => {
                    crate::bumps::load_profile_csv(std::path::Path::new(trimmed)).map(|bump| {
                        candidate.bump = bump;
                        candidate.preset = None;
                    })
                }
            },
            Field::Dimension(InputKey::File) => {
                crate::bumps::load_profile_csv(std::path::Path::new(trimmed)).map(|bump| {
                    candidate.bump = bump;
                    candidate.preset = None;
                })
            }
            Field::Dimension(key) => match shape_input(key).map(|i| i.kind) {
                Some(InputKind::Choice { options, .. }) => {
                    match options.iter().find(|o| **o == trimmed) {
                        Some(option) => candidate.bump.set_input(key, InputValue::Choice(option)),
                        None => Err(Error::input(
                            label,
                            format!("`{trimmed}` is not one of {}", options.join(", ")),
                        )),
                    }
                }
                _ => units::parse_length_m(
                    label,
                    &self
                        .units
                        .typed(text, self.units.length_unit(key == InputKey::HeightM)),
                )
                .and_then(|v| candidate.bump.set_input(key, InputValue::Length(v))),
            }
            .map(|()| candidate.preset = None),
            Field::Speed => {
                units::parse_speed_mps(label, &self.units.typed(text, self.units.speed_unit()))
                    .map(|v| candidate.speed_kmh = mps_to_kmh(v))
            }
            Field::Points => units::parse_count(label, text, 1, ProfileMode::MAX_POINTS)
                .map(|v| candidate.points = v),
            Field::Profile | Field::Enveloping | Field::Contact | Field::Suspension => Ok(()),
        };
        parsed.map(|()| candidate).map_err(|e| e.to_string())
    }
}

/// A gradient typed as `1:N` or `N` (horizontal run per unit rise); its range is checked with
/// the layout.
fn parse_ratio(field: &str, text: &str) -> Result<f64, Error> {
    let run = match text.split_once(':') {
        Some((rise, run)) if rise.trim() == "1" => run.trim(),
        Some(_) => "",
        None => text,
    };
    run.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| {
            Error::input(
                field,
                format!("`{text}` is not a gradient; write it as 1:N or N, e.g. 1:4"),
            )
        })
}
