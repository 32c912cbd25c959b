//! The terminal UI's state and how keys and simulator results change it. Nothing here draws
//! or computes physics: the state says what to simulate, the worker simulates, and the views
//! draw what the state holds.

use std::path::PathBuf;
use std::time::Duration;

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

use crate::error::Error;
use crate::files::{IfExists, Saved};
use crate::model::assess::Assessment;
use crate::model::contact::TyreContact;
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::model::road::{Bump, ProfileMode};
use crate::model::road::{InputKey, InputKind, InputValue, Shape, ShapeInput};
use crate::model::scenario::{Scenario, mps_to_kmh};
use crate::model::studies::sweep::{self, SweepRange, SweepVariable};
use crate::model::studies::validation::{ModelOptions, ValidationTable};
use crate::model::vehicle::{PARAMETERS, Vehicle};
use crate::presets;
use crate::tui::keys::{self, Action, Scope};
use crate::tui::theme::Theme;
use crate::tui::worker::{Analysis, AnalysisResult, Job, Message, Outcome, Request};
use crate::units;

/// Start-up options of the UI.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Where user vehicle files are read from and saved to; `None` disables both.
    pub vehicles_dir: Option<PathBuf>,
    /// Plain ASCII output for terminals without UTF-8.
    pub ascii: bool,
    /// Monochrome theme.
    pub no_color: bool,
}

/// Where a vehicle in the list comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum Origin {
    /// One of the paper's categories.
    Builtin,
    /// A file in the vehicles directory.
    File(PathBuf),
    /// The copy edited in the vehicle form.
    Custom,
}

/// A row of the vehicle list.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleEntry {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Where it comes from.
    pub origin: Origin,
}

/// The pane that has keyboard focus.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    /// The vehicle list.
    Vehicles,
    /// The bump and speed inputs.
    Inputs,
}

/// The view on the right of the screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// The four responses over time.
    Simulation,
    /// A peak against speed, bump height or length.
    Sweep,
    /// The change of the peaks when each input moves by ±step.
    Sensitivity,
    /// The paper's road measurements beside the simulation.
    Validation,
}

impl Tab {
    /// Every tab, in key order (1, 2, 3, 4).
    pub const ALL: [Tab; 4] = [
        Tab::Simulation,
        Tab::Sweep,
        Tab::Sensitivity,
        Tab::Validation,
    ];

    /// Name in the tab bar.
    pub fn title(self) -> &'static str {
        match self {
            Tab::Simulation => "Simulation",
            Tab::Sweep => "Sweep",
            Tab::Sensitivity => "Sensitivity",
            Tab::Validation => "Validation",
        }
    }
}

/// Low-pass cutoffs the validation view cycles through with `f` (Hz; `None` is off).
pub const VALIDATION_LOWPASS: [Option<f64>; 4] = [None, Some(30.0), Some(20.0), Some(10.0)];

/// Sensitivity steps offered by `[` and `]`.
pub const SENSITIVITY_STEPS: [f64; 6] = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5];

/// A row of the inputs pane. The bump's rows depend on its shape (see [`Inputs::fields`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// A built-in bump preset (or a bump file, typed).
    Preset,
    /// The bump's shape (or a CSV profile, typed).
    Shape,
    /// One of the shape's own inputs, by key (`length_m`, `height_m`, `ramp_length_m`, …).
    Dimension(InputKey),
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
}

impl Field {
    /// Label shown in the pane.
    pub fn label(self) -> &'static str {
        match self {
            Field::Preset => "preset",
            Field::Shape => "shape",
            Field::Dimension(key) => shape_input(key).map_or(key.as_str(), |input| input.field),
            Field::Speed => "speed",
            Field::Profile => "profile",
            Field::Points => "points",
            Field::Enveloping => "tyre",
            Field::Contact => "contact",
        }
    }

    /// (coarse, fine) step of a numeric field.
    fn steps(self) -> (f64, f64) {
        match self {
            Field::Dimension(InputKey::HeightM) => (0.01, 0.001),
            Field::Dimension(_) => (0.1, 0.01),
            Field::Speed => (5.0, 1.0),
            _ => (1.0, 1.0),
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
}

impl Default for Inputs {
    /// The default scenario's bump and speed: 4 m × 6 cm at 50 km/h.
    fn default() -> Self {
        Inputs {
            bump: Bump::PAPER_EXAMPLE,
            preset: None,
            speed_kmh: 50.0,
            paper_profile: false,
            points: crate::cli::DEFAULT_PAPER_POINTS,
            enveloping: false,
            tyre_contact: TyreContact::Linear,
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
        fields.push(Field::Speed);
        if self.bump.shape() == Shape::Circular {
            fields.push(Field::Profile);
            if self.paper_profile {
                fields.push(Field::Points);
            }
        }
        fields.push(Field::Enveloping);
        fields.push(Field::Contact);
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
        use crate::report::trim_float;
        match field {
            Field::Preset => self.preset.clone().unwrap_or_else(|| "–".to_string()),
            Field::Shape => self.bump.shape().name().to_string(),
            Field::Dimension(key) => match self.bump.input(key) {
                Some(InputValue::Length(v)) => format!("{} m", trim_float(v)),
                Some(InputValue::Choice(c)) => c.to_string(),
                Some(InputValue::File(f)) => f,
                None => String::new(),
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
        }
    }
}

/// What is being typed into.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EditTarget {
    /// A field of the inputs pane.
    Input(Field),
    /// A row of the vehicle form.
    FormRow(usize),
}

/// A value being typed, with the error of the last attempt to apply it.
#[derive(Debug, Clone, PartialEq)]
pub struct Editor {
    /// What the text is for.
    pub target: EditTarget,
    /// The text so far.
    pub text: String,
    /// Why the last Enter was refused.
    pub error: Option<String>,
}

/// The vehicle form: the selected row (0 name, 1 description, then every parameter).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Form {
    /// Selected row.
    pub row: usize,
}

impl Form {
    /// Rows before the numeric parameters.
    pub const TEXT_ROWS: usize = 2;
    /// Number of rows.
    pub const ROWS: usize = Self::TEXT_ROWS + PARAMETERS.len();
}

/// An overlay drawn over the main screen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Overlay {
    /// The key help; the number is the scroll offset.
    Help(usize),
    /// The vehicle form.
    Form(Form),
}

/// A save that would replace an existing file, waiting for the user's answer (shown in the
/// vehicle form).
#[derive(Debug, Clone, PartialEq)]
pub struct OverwritePrompt {
    /// The file that exists.
    pub path: PathBuf,
    /// A vehicle name whose file is free, offered instead (`C-custom-2`), with that file's name.
    pub alternative: Option<(String, String)>,
}

/// A duration for the status line, in seconds to a tenth: "2", "0.2", "12.5".
pub fn seconds(duration: Duration) -> String {
    crate::report::trim_float((duration.as_secs_f64() * 10.0).round() / 10.0)
}

/// The simulator's state as the status line reports it.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// A request is on its way.
    Computing,
    /// The shown result took this long.
    Done {
        /// Time the worker spent.
        elapsed: Duration,
    },
    /// The last request failed.
    Failed(String),
}

/// A one-off message for the status line (saved a file, skipped a bad file).
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    /// The text.
    pub text: String,
    /// Shown as an error.
    pub is_error: bool,
}

/// The whole state of the UI.
#[derive(Debug)]
pub struct App {
    /// The vehicle list: built-in categories, user files, and the custom vehicle last.
    pub vehicles: Vec<VehicleEntry>,
    /// Index of the selected vehicle.
    pub selected: usize,
    /// Bump, speed and profile.
    pub inputs: Inputs,
    /// The selected input field.
    pub field: Field,
    /// Which pane has focus.
    pub focus: Focus,
    /// A value being typed, if any.
    pub editor: Option<Editor>,
    /// Why the last step of an input was refused (shown in the inputs pane).
    pub field_error: Option<String>,
    /// The open overlay, if any.
    pub overlay: Option<Overlay>,
    /// A save waiting for "overwrite, rename or cancel" (the vehicle form is open under it).
    pub overwrite_prompt: Option<OverwritePrompt>,
    /// Simulator status.
    pub status: Status,
    /// A message for the status line.
    pub notice: Option<Notice>,
    /// Vehicles marked for comparison (parallel to `vehicles`).
    pub marked: Vec<bool>,
    /// The view on the right.
    pub tab: Tab,
    /// The input the sweep view varies.
    pub sweep_variable: SweepVariable,
    /// The peak the sweep and sensitivity views show.
    pub peak: Signal,
    /// Relative step of the sensitivity view.
    pub sensitivity_step: f64,
    /// The built-in bump presets, in the order the preset field cycles through them.
    pub bump_presets: Vec<crate::bumps::BumpPreset>,
    /// The paper's Table 3 (or why it could not be read).
    pub validation_table: Result<ValidationTable, String>,
    /// The validation case shown on the chart.
    pub validation_row: usize,
    /// Low-pass of the validation view (Hz).
    pub validation_lowpass: Option<f64>,
    /// The scenarios and responses on screen: the marked vehicles in list order, then the
    /// selected one (drawn last, so on top).
    pub shown: Vec<(Scenario, Response)>,
    /// With enveloping on, the bump's own profile under the selected vehicle's front and rear
    /// wheel, on the time axis of its response (whose road is the effective profile).
    pub raw_road: Option<(Vec<f64>, Vec<f64>)>,
    /// The tyre loads, safety and comfort of each response on screen, in the same order.
    pub assessments: Vec<Assessment>,
    /// The lower charts show the tyre loads instead of the compressions.
    pub show_loads: bool,
    /// The analysis on screen and what it was computed for.
    pub analysis: Option<(Analysis, AnalysisResult)>,
    /// Progress of a long job: (done, total).
    pub progress: Option<(usize, usize)>,
    /// The job being computed has been running this long, past the worker's deadline.
    pub overdue: Option<Duration>,
    /// Directory of user vehicle files.
    pub vehicles_dir: Option<PathBuf>,
    /// Styles.
    pub theme: Theme,
    /// Plain ASCII output.
    pub ascii: bool,
    /// Set when the user asked to quit.
    pub should_quit: bool,
    /// Generation of the newest request sent.
    latest_generation: u64,
    /// What the newest request was made for: the scenarios and the analysis wanted.
    requested: Option<(Vec<Scenario>, Option<Analysis>)>,
    /// The newest request's job as sent (its analysis is left out when already on screen).
    pending: Option<Job>,
}

impl App {
    /// The app on the default scenario: category C, 4 m × 6 cm, 50 km/h.
    pub fn new(options: Options) -> App {
        let mut vehicles: Vec<VehicleEntry> = presets::builtin_vehicles()
            .into_iter()
            .map(|vehicle| VehicleEntry {
                vehicle,
                origin: Origin::Builtin,
            })
            .collect();
        let mut notice = None;
        if let Some(dir) = &options.vehicles_dir {
            let (files, problems) = presets::load_vehicle_dir(dir);
            vehicles.extend(files.into_iter().map(|(path, vehicle)| VehicleEntry {
                vehicle,
                origin: Origin::File(path),
            }));
            if let Some(first) = problems.first() {
                let more = if problems.len() > 1 {
                    format!(" (and {} more)", problems.len() - 1)
                } else {
                    String::new()
                };
                notice = Some(Notice {
                    text: format!("skipped {first}{more}"),
                    is_error: true,
                });
            }
        }
        let default_index = vehicles
            .iter()
            .position(|e| e.vehicle.name == "C")
            .unwrap_or(0);
        let mut custom = vehicles[default_index].vehicle.clone();
        custom.name = "custom".into();
        custom.description = format!("editable copy of {}", vehicles[default_index].vehicle.name);
        vehicles.push(VehicleEntry {
            vehicle: custom,
            origin: Origin::Custom,
        });
        let marked = vec![false; vehicles.len()];
        App {
            vehicles,
            selected: default_index,
            inputs: Inputs::default(),
            field: Field::Dimension(InputKey::LengthM),
            focus: Focus::Vehicles,
            editor: None,
            field_error: None,
            overlay: None,
            overwrite_prompt: None,
            status: Status::Computing,
            notice,
            marked,
            tab: Tab::Simulation,
            sweep_variable: SweepVariable::Speed,
            peak: Signal::VerticalAcceleration,
            sensitivity_step: 0.1,
            bump_presets: crate::bumps::builtin_bumps(),
            validation_table: presets::paper_table3().map_err(|e| e.to_string()),
            validation_row: 0,
            validation_lowpass: None,
            shown: Vec::new(),
            analysis: None,
            assessments: Vec::new(),
            show_loads: false,
            raw_road: None,
            progress: None,
            overdue: None,
            vehicles_dir: options.vehicles_dir,
            theme: Theme::new(options.no_color, options.ascii),
            ascii: options.ascii,
            should_quit: false,
            latest_generation: 0,
            requested: None,
            pending: None,
        }
    }

    /// The selected vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicles[self.selected].vehicle
    }

    fn custom_index(&self) -> usize {
        self.vehicles.len() - 1
    }

    /// The scenario the current state describes, checked.
    pub fn scenario(&self) -> Result<Scenario, Error> {
        scenario_for(self.vehicle().clone(), &self.inputs)
    }

    /// Indices of the vehicles on screen: the marked ones in list order, the selected last.
    pub fn displayed(&self) -> Vec<usize> {
        let mut indices: Vec<usize> = (0..self.vehicles.len())
            .filter(|&i| self.marked[i] && i != self.selected)
            .collect();
        indices.push(self.selected);
        indices
    }

    /// The selected vehicle's assessment (the last one shown).
    pub fn selected_assessment(&self) -> Option<&Assessment> {
        self.assessments.last()
    }

    /// The selected vehicle's scenario and response on screen (the last one shown).
    pub fn shown_selected(&self) -> Option<&(Scenario, Response)> {
        self.shown.last()
    }

    /// The analysis the current tab needs, for the given displayed scenarios.
    fn wanted_analysis(&self, scenarios: &[Scenario]) -> Result<Option<Analysis>, Error> {
        Ok(match self.tab {
            Tab::Simulation => None,
            Tab::Sweep => {
                let values = sweep_values(self.sweep_variable, &self.inputs)?;
                let cases = scenarios
                    .iter()
                    .map(|s| sweep::scenarios(s, self.sweep_variable, &values))
                    .collect::<Result<Vec<_>, _>>()?;
                Some(Analysis::Sweep {
                    variable: self.sweep_variable,
                    cases,
                })
            }
            Tab::Sensitivity => scenarios.last().map(|scenario| Analysis::Sensitivity {
                scenario: scenario.clone(),
                step: self.sensitivity_step,
            }),
            Tab::Validation => match &self.validation_table {
                Ok(table) => Some(Analysis::Validation {
                    cases: table.rows.clone(),
                    vehicle: self.vehicle().clone(),
                    options: ModelOptions {
                        profile: self.inputs.profile(),
                        time_step_s: None,
                        lowpass_hz: self.validation_lowpass,
                    },
                }),
                Err(message) => return Err(Error::input("validation", message.clone())),
            },
        })
    }

    /// The request that brings the screen up to date with the state (or `None` when the
    /// state is already being computed or cannot be).
    pub fn request(&mut self) -> Option<Request> {
        let wanted = self
            .displayed()
            .into_iter()
            .map(|i| scenario_for(self.vehicles[i].vehicle.clone(), &self.inputs))
            .collect::<Result<Vec<_>, _>>()
            .and_then(|scenarios| Ok((self.wanted_analysis(&scenarios)?, scenarios)));
        let (analysis, scenarios) = match wanted {
            Ok(wanted) => wanted,
            Err(error) => {
                self.status = Status::Failed(error.to_string());
                return None;
            }
        };
        let desired = (scenarios, analysis);
        if self.requested.as_ref() == Some(&desired) {
            return None;
        }
        // An analysis already on screen is not computed again (a speed sweep does not depend
        // on the current speed, for instance).
        let analysis = desired
            .1
            .clone()
            .filter(|a| self.analysis.as_ref().map(|(shown, _)| shown) != Some(a));
        let job = Job {
            scenarios: desired.0.clone(),
            analysis,
        };
        self.requested = Some(desired);
        self.latest_generation += 1;
        self.pending = Some(job.clone());
        self.status = Status::Computing;
        self.progress = None;
        self.overdue = None;
        Some(Request {
            generation: self.latest_generation,
            job,
        })
    }

    /// Takes a message from the worker; anything about an older request than the newest is
    /// dropped.
    pub fn apply_message(&mut self, message: Message) {
        match message {
            Message::Progress {
                generation,
                done,
                total,
            } => {
                if generation == self.latest_generation {
                    self.progress = Some((done, total));
                }
            }
            Message::Finished(outcome) => self.apply(*outcome),
            Message::Overdue { generation, after } => {
                if generation == self.latest_generation && self.status == Status::Computing {
                    self.overdue = Some(after);
                }
            }
            Message::Abandoned { after, .. } => {
                self.notice = Some(Notice {
                    text: format!(
                        "the previous computation did not finish in {} s and was abandoned",
                        seconds(after)
                    ),
                    is_error: true,
                });
            }
        }
    }

    /// Takes a finished request; outcomes older than the newest request are dropped.
    pub fn apply(&mut self, outcome: Outcome) {
        if outcome.generation != self.latest_generation {
            return;
        }
        self.progress = None;
        self.overdue = None;
        let Some(job) = self.pending.clone() else {
            return;
        };
        match outcome.result {
            Ok(result) => {
                self.shown = job.scenarios.into_iter().zip(result.responses).collect();
                self.assessments = result.assessments;
                self.raw_road = self
                    .shown
                    .last()
                    .filter(|(scenario, _)| scenario.enveloping)
                    .and_then(|(scenario, response)| scenario.raw_road_at(&response.t_s).ok());
                if let (Some(analysis), Some(computed)) = (job.analysis, result.analysis) {
                    self.analysis = Some((analysis, computed));
                }
                self.status = Status::Done {
                    elapsed: outcome.elapsed,
                };
            }
            Err(message) => {
                self.status = Status::Failed(message);
                // Let the same state be asked for again.
                self.requested = None;
            }
        }
    }

    /// The design speed of the preset the bump came from, if it has one.
    pub fn preset_design_speed(&self) -> Option<f64> {
        let name = self.inputs.preset.as_ref()?;
        self.bump_presets
            .iter()
            .find(|p| &p.name == name)?
            .design_speed_kmh
    }

    /// Opening the validation view on another built-in category switches to the category the
    /// measurements were made with (a user's own vehicle stays selected: it may be a variant).
    fn select_validation_vehicle(&mut self) {
        let Ok(table) = &self.validation_table else {
            return;
        };
        let entry = &self.vehicles[self.selected];
        if entry.origin == Origin::Builtin
            && entry.vehicle.name != table.vehicle
            && let Some(i) = self
                .vehicles
                .iter()
                .position(|e| e.origin == Origin::Builtin && e.vehicle.name == table.vehicle)
        {
            self.selected = i;
        }
    }

    /// The scopes whose bindings apply now, most specific first.
    pub fn scopes(&self) -> Vec<Scope> {
        if self.editor.is_some() {
            return vec![Scope::Editing];
        }
        if self.overwrite_prompt.is_some() {
            return vec![Scope::Overwrite];
        }
        match self.overlay {
            Some(Overlay::Help(_)) => vec![Scope::Help],
            Some(Overlay::Form(_)) => vec![Scope::Form],
            None => {
                let pane = match self.focus {
                    Focus::Vehicles => Scope::Vehicles,
                    Focus::Inputs => Scope::Inputs,
                };
                match self.tab {
                    Tab::Simulation => vec![pane, Scope::Simulation, Scope::Global],
                    Tab::Sweep => vec![pane, Scope::Sweep, Scope::Global],
                    Tab::Sensitivity => vec![pane, Scope::Sensitivity, Scope::Global],
                    Tab::Validation => vec![pane, Scope::Validation, Scope::Global],
                }
            }
        }
    }

    /// Applies a key press; returns the simulation request it calls for, if any.
    pub fn handle_key(&mut self, key: KeyEvent) -> Option<Request> {
        if key.kind != KeyEventKind::Press {
            return None;
        }
        // Ctrl-C quits from anywhere, even while typing.
        if key.code == KeyCode::Char('c') && key.modifiers.contains(KeyModifiers::CONTROL) {
            self.should_quit = true;
            return None;
        }
        if self.editor.is_some() {
            return self.handle_editor_key(key);
        }
        let action = keys::action_for(&key, &self.scopes())?;
        self.notice = None;
        if let Some(prompt) = self.overwrite_prompt.take() {
            return self.handle_overwrite(action, prompt);
        }
        match self.overlay {
            Some(Overlay::Help(offset)) => {
                self.handle_help(action, offset);
                None
            }
            Some(Overlay::Form(form)) => self.handle_form(action, form),
            None => self.handle_main(action),
        }
    }

    fn handle_help(&mut self, action: Action, offset: usize) {
        match action {
            Action::Close | Action::Help => self.overlay = None,
            Action::Up => self.overlay = Some(Overlay::Help(offset.saturating_sub(1))),
            Action::Down => self.overlay = Some(Overlay::Help(offset + 1)),
            _ => {}
        }
    }

    fn handle_main(&mut self, action: Action) -> Option<Request> {
        match action {
            Action::Quit => {
                self.should_quit = true;
                None
            }
            Action::Help => {
                self.overlay = Some(Overlay::Help(0));
                None
            }
            Action::FocusNext | Action::FocusPrevious => {
                self.focus = match self.focus {
                    Focus::Vehicles => Focus::Inputs,
                    Focus::Inputs => Focus::Vehicles,
                };
                None
            }
            Action::EditVehicle => {
                self.open_form();
                self.request()
            }
            Action::Up | Action::Down => {
                let down = action == Action::Down;
                match self.focus {
                    Focus::Vehicles => {
                        self.selected = step_index(self.selected, self.vehicles.len(), down);
                        self.request()
                    }
                    Focus::Inputs => {
                        let fields = self.inputs.fields();
                        let i = position(&fields, self.field);
                        self.field = fields[step_index(i, fields.len(), down)];
                        None
                    }
                }
            }
            Action::Increase | Action::Decrease | Action::IncreaseFine | Action::DecreaseFine => {
                let (coarse, fine) = self.field.steps();
                let step = match action {
                    Action::Increase => coarse,
                    Action::Decrease => -coarse,
                    Action::IncreaseFine => fine,
                    _ => -fine,
                };
                self.step_field(step)
            }
            Action::Edit => {
                let cycles = matches!(
                    self.field,
                    Field::Profile | Field::Enveloping | Field::Contact
                ) || matches!(self.field, Field::Dimension(key) if matches!(shape_input(key).map(|i| i.kind), Some(InputKind::Choice { .. })));
                if cycles {
                    return self.step_field(1.0);
                }
                self.editor = Some(Editor {
                    target: EditTarget::Input(self.field),
                    text: edit_text(&self.inputs, self.field),
                    error: None,
                });
                None
            }
            Action::ShowSimulation
            | Action::ShowSweep
            | Action::ShowSensitivity
            | Action::ShowValidation => {
                self.tab = match action {
                    Action::ShowSimulation => Tab::Simulation,
                    Action::ShowSweep => Tab::Sweep,
                    Action::ShowSensitivity => Tab::Sensitivity,
                    _ => Tab::Validation,
                };
                if self.tab == Tab::Validation {
                    self.select_validation_vehicle();
                }
                self.request()
            }
            Action::PreviousCase | Action::NextCase => {
                let rows = self.validation_table.as_ref().map_or(0, |t| t.rows.len());
                self.validation_row =
                    step_index(self.validation_row, rows, action == Action::NextCase);
                None
            }
            Action::ToggleLoads => {
                self.show_loads = !self.show_loads;
                None
            }
            Action::CycleLowpass => {
                self.validation_lowpass = next(&VALIDATION_LOWPASS, self.validation_lowpass);
                self.request()
            }
            Action::ToggleMark => {
                self.marked[self.selected] = !self.marked[self.selected];
                self.request()
            }
            Action::MarkCategories => {
                let categories: Vec<usize> = (0..self.vehicles.len())
                    .filter(|&i| self.vehicles[i].origin == Origin::Builtin)
                    .collect();
                let all = categories.iter().all(|&i| self.marked[i]);
                for i in categories {
                    self.marked[i] = !all;
                }
                self.request()
            }
            Action::NextPeak => {
                self.peak = next(&Signal::ALL, self.peak);
                None
            }
            Action::NextSweepVariable => {
                let mut variable = next(&SweepVariable::ALL, self.sweep_variable);
                while !sweepable(variable, &self.inputs.bump) {
                    variable = next(&SweepVariable::ALL, variable);
                }
                self.sweep_variable = variable;
                self.request()
            }
            Action::SmallerStep | Action::LargerStep => {
                let i = SENSITIVITY_STEPS
                    .iter()
                    .position(|&s| s == self.sensitivity_step)
                    .unwrap_or(3);
                let next = if action == Action::SmallerStep {
                    i.saturating_sub(1)
                } else {
                    (i + 1).min(SENSITIVITY_STEPS.len() - 1)
                };
                self.sensitivity_step = SENSITIVITY_STEPS[next];
                self.request()
            }
            Action::Save
            | Action::Close
            | Action::Apply
            | Action::Overwrite
            | Action::SaveRenamed => None,
        }
    }

    /// Steps or cycles the selected field; an out-of-range result is refused with its message.
    fn step_field(&mut self, step: f64) -> Option<Request> {
        let mut candidate = self.inputs.clone();
        let round = |v: f64| (v * 1e9).round() / 1e9;
        let forward = step > 0.0;
        let changed: Result<(), Error> = match self.field {
            Field::Preset => {
                let presets = &self.bump_presets;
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
                    _ => return None,
                }
            }
            Field::Speed => {
                candidate.speed_kmh = round(candidate.speed_kmh + step);
                Ok(())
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
            self.field_error = Some(error.to_string());
            return None;
        }
        self.try_inputs(candidate)
            .err()
            .map_or_else(|| self.request(), |_| None)
    }

    /// Adopts new inputs if they make a valid scenario; otherwise keeps the old ones and
    /// records why.
    fn try_inputs(&mut self, candidate: Inputs) -> Result<(), String> {
        match scenario_for(self.vehicle().clone(), &candidate) {
            Ok(_) => {
                self.inputs = candidate;
                self.field_error = None;
                Ok(())
            }
            Err(error) => {
                let message = error.to_string();
                self.field_error = Some(message.clone());
                Err(message)
            }
        }
    }

    fn handle_editor_key(&mut self, key: KeyEvent) -> Option<Request> {
        let action = keys::action_for(&key, &[Scope::Editing]);
        let editor = self.editor.as_mut()?;
        match (action, key.code) {
            (Some(Action::Close), _) => {
                self.editor = None;
                None
            }
            (Some(Action::Apply), _) => self.apply_editor(),
            (_, KeyCode::Backspace) => {
                editor.text.pop();
                None
            }
            (_, KeyCode::Char(c)) if !key.modifiers.contains(KeyModifiers::CONTROL) => {
                if editor.text.chars().count() < 40 {
                    editor.text.push(c);
                }
                None
            }
            _ => None,
        }
    }

    fn apply_editor(&mut self) -> Option<Request> {
        let editor = self.editor.clone()?;
        let outcome = match editor.target {
            EditTarget::Input(field) => self
                .parse_input(field, &editor.text)
                .and_then(|candidate| self.try_inputs(candidate)),
            EditTarget::FormRow(row) => self.set_form_row(row, &editor.text),
        };
        match outcome {
            Ok(()) => {
                self.editor = None;
                self.field_error = None;
                self.request()
            }
            Err(message) => {
                if let Some(editor) = self.editor.as_mut() {
                    editor.error = Some(message);
                }
                None
            }
        }
    }

    fn parse_input(&self, field: Field, text: &str) -> Result<Inputs, String> {
        let mut candidate = self.inputs.clone();
        let label = field.label();
        let trimmed = text.trim();
        let parsed: Result<(), Error> = match field {
            // A preset's name or a bump file.
            Field::Preset => crate::bumps::resolve_bump(trimmed).map(|preset| {
                candidate.bump = preset.bump;
                candidate.preset = Some(preset.name);
            }),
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
                _ => units::parse_length_m(label, text)
                    .and_then(|v| candidate.bump.set_input(key, InputValue::Length(v))),
            }
            .map(|()| candidate.preset = None),
            Field::Speed => {
                units::parse_speed_mps(label, text).map(|v| candidate.speed_kmh = mps_to_kmh(v))
            }
            Field::Points => units::parse_count(label, text, 1, ProfileMode::MAX_POINTS)
                .map(|v| candidate.points = v),
            Field::Profile | Field::Enveloping | Field::Contact => Ok(()),
        };
        parsed.map(|()| candidate).map_err(|e| e.to_string())
    }

    fn open_form(&mut self) {
        let custom = self.custom_index();
        if self.selected != custom {
            let source = &self.vehicles[self.selected].vehicle;
            let mut copy = source.clone();
            copy.name = format!("{}-custom", source.name);
            copy.description = format!("{}, edited", source.description);
            self.vehicles[custom].vehicle = copy;
            self.selected = custom;
        }
        self.overlay = Some(Overlay::Form(Form { row: 0 }));
    }

    fn handle_form(&mut self, action: Action, form: Form) -> Option<Request> {
        match action {
            Action::Close => {
                self.overlay = None;
                None
            }
            Action::Up | Action::Down => {
                let row = step_index(form.row, Form::ROWS, action == Action::Down);
                self.overlay = Some(Overlay::Form(Form { row }));
                None
            }
            Action::Edit => {
                self.editor = Some(Editor {
                    target: EditTarget::FormRow(form.row),
                    text: form_row_text(self.vehicle(), form.row),
                    error: None,
                });
                None
            }
            Action::Save => {
                self.save_custom(IfExists::Keep);
                None
            }
            _ => None,
        }
    }

    /// The answer to "this file exists": replace it, save under the free name, or leave it.
    fn handle_overwrite(&mut self, action: Action, prompt: OverwritePrompt) -> Option<Request> {
        match action {
            Action::Overwrite => {
                self.save_custom(IfExists::Replace);
                None
            }
            Action::SaveRenamed => match prompt.alternative {
                Some((name, _)) => {
                    let custom = self.custom_index();
                    self.vehicles[custom].vehicle.name = name;
                    self.save_custom(IfExists::Keep);
                    self.request()
                }
                None => {
                    self.overwrite_prompt = Some(prompt);
                    None
                }
            },
            Action::Close => {
                self.notice = Some(Notice {
                    text: format!("not saved: {} is kept as it was", file_name(&prompt.path)),
                    is_error: false,
                });
                None
            }
            _ => {
                self.overwrite_prompt = Some(prompt);
                None
            }
        }
    }

    fn set_form_row(&mut self, row: usize, text: &str) -> Result<(), String> {
        let custom = self.custom_index();
        let vehicle = &mut self.vehicles[custom].vehicle;
        match row {
            0 => {
                let name = text.trim();
                if name.is_empty() {
                    return Err("invalid name: it must not be empty".into());
                }
                vehicle.name = name.to_string();
            }
            1 => vehicle.description = text.trim().to_string(),
            _ => {
                let parameter = &PARAMETERS[row - Form::TEXT_ROWS];
                let value = units::parse_number(parameter.key, text).map_err(|e| e.to_string())?;
                vehicle
                    .set(parameter.key, value)
                    .map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    }

    /// Saves the custom vehicle into the vehicles directory. An existing file is replaced only
    /// with [`IfExists::Replace`]; otherwise the form asks ([`OverwritePrompt`]).
    fn save_custom(&mut self, if_exists: IfExists) {
        let Some(dir) = self.vehicles_dir.clone() else {
            self.notice = Some(Notice {
                text: "no vehicles directory to save to; start bumpsim with --vehicles-dir DIR"
                    .into(),
                is_error: true,
            });
            return;
        };
        let vehicle = self.vehicle().clone();
        match presets::save_vehicle_file(&dir, &vehicle, if_exists) {
            Ok(Saved::Exists(path)) => {
                let alternative = presets::unused_vehicle_name(&dir, &vehicle).map(|name| {
                    let mut renamed = vehicle.clone();
                    renamed.name = name.clone();
                    (name, presets::vehicle_file_name(&renamed))
                });
                self.overwrite_prompt = Some(OverwritePrompt { path, alternative });
            }
            Ok(Saved::Written(path)) => {
                let entry = VehicleEntry {
                    vehicle,
                    origin: Origin::File(path.clone()),
                };
                match self.vehicles.iter().position(|e| e.origin == entry.origin) {
                    Some(i) => self.vehicles[i] = entry,
                    None => {
                        let at = self.custom_index();
                        self.vehicles.insert(at, entry);
                        self.marked.insert(at, false);
                        self.selected = self.custom_index();
                    }
                }
                self.notice = Some(Notice {
                    text: format!("saved {}", path.display()),
                    is_error: false,
                });
            }
            Err(error) => {
                self.notice = Some(Notice {
                    text: error.to_string(),
                    is_error: true,
                })
            }
        }
    }
}

/// The last component of a path, for messages.
pub fn file_name(path: &std::path::Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// The scenario for a vehicle and inputs, checked.
pub fn scenario_for(vehicle: Vehicle, inputs: &Inputs) -> Result<Scenario, Error> {
    let mut scenario = Scenario::new(
        vehicle,
        inputs.bump.clone(),
        inputs.profile(),
        inputs.speed_kmh,
    );
    scenario.enveloping = inputs.enveloping;
    scenario.tyre_contact = inputs.tyre_contact;
    scenario.validate()?;
    Ok(scenario)
}

/// Whether the sweep view can vary this input of the bump (a flat-top has no single length;
/// a measured profile neither length nor height).
pub fn sweepable(variable: SweepVariable, bump: &Bump) -> bool {
    variable.input().is_none_or(|key| bump.input(key).is_some())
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

/// The value of a form row as text to edit.
pub fn form_row_text(vehicle: &Vehicle, row: usize) -> String {
    match row {
        0 => vehicle.name.clone(),
        1 => vehicle.description.clone(),
        _ => crate::report::trim_float((PARAMETERS[row - Form::TEXT_ROWS].get)(vehicle)),
    }
}

/// The text an input editor starts with: the bare number in the field's base unit, or the
/// name or path as shown.
fn edit_text(inputs: &Inputs, field: Field) -> String {
    use crate::report::trim_float;
    match field {
        Field::Dimension(key) => match inputs.bump.input(key) {
            Some(InputValue::Length(v)) => trim_float(v),
            _ => inputs.text(field),
        },
        Field::Speed => trim_float(inputs.speed_kmh),
        Field::Preset if inputs.preset.is_none() => String::new(),
        _ => inputs.text(field),
    }
}

/// Where `item` is in `all` (0 if it is not).
fn position<T: PartialEq>(all: &[T], item: T) -> usize {
    all.iter().position(|x| *x == item).unwrap_or(0)
}

/// The entry after `item` in `all`, wrapping around.
fn next<T: PartialEq + Copy>(all: &[T], item: T) -> T {
    all[(position(all, item) + 1) % all.len()]
}

fn step_index(index: usize, len: usize, down: bool) -> usize {
    if down {
        (index + 1).min(len.saturating_sub(1))
    } else {
        index.saturating_sub(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::simulate::Simulator;
    use crate::tui::worker::{compute, run_request};
    use ratatui::crossterm::event::KeyEventState;

    fn press(code: KeyCode) -> KeyEvent {
        KeyEvent {
            code,
            modifiers: KeyModifiers::NONE,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        }
    }

    fn app() -> App {
        App::new(Options::default())
    }

    fn type_text(app: &mut App, text: &str) {
        for c in text.chars() {
            app.handle_key(press(KeyCode::Char(c)));
        }
    }

    #[test]
    fn starts_on_the_default_scenario() {
        let mut app = app();
        assert_eq!(app.vehicle().name, "C");
        let request = app.request().unwrap();
        let scenarios = &request.job.scenarios;
        assert_eq!(scenarios.len(), 1);
        assert_eq!(request.job.analysis, None);
        assert_eq!(scenarios[0].bump, Bump::PAPER_EXAMPLE);
        assert!((scenarios[0].speed_kmh() - 50.0).abs() < 1e-12);
        assert_eq!(app.vehicles.last().unwrap().origin, Origin::Custom);
    }

    #[test]
    fn q_quits_but_is_text_while_typing() {
        let mut app = app();
        app.focus = Focus::Inputs;
        app.handle_key(press(KeyCode::Enter));
        assert!(app.editor.is_some());
        type_text(&mut app, "q");
        assert!(!app.should_quit);
        assert_eq!(app.editor.as_ref().unwrap().text, "4q");
        app.handle_key(press(KeyCode::Esc));
        assert!(
            app.editor.is_none() && !app.should_quit,
            "Esc cancels the edit first"
        );
        app.handle_key(press(KeyCode::Char('q')));
        assert!(app.should_quit);
    }

    #[test]
    fn an_invalid_typed_value_keeps_the_previous_one_and_says_why() {
        let mut app = app();
        app.focus = Focus::Inputs;
        app.field = Field::Dimension(InputKey::HeightM);
        app.handle_key(press(KeyCode::Enter));
        app.handle_key(press(KeyCode::Backspace));
        app.handle_key(press(KeyCode::Backspace));
        app.handle_key(press(KeyCode::Backspace));
        app.handle_key(press(KeyCode::Backspace));
        type_text(&mut app, "3m");
        assert_eq!(app.handle_key(press(KeyCode::Enter)), None);
        let error = app.editor.as_ref().unwrap().error.clone().unwrap();
        assert!(
            error.contains("height") && error.contains("length/2"),
            "{error}"
        );
        assert_eq!(app.inputs.bump.height_m(), 0.06);
        // Units are accepted.
        for _ in 0..2 {
            app.handle_key(press(KeyCode::Backspace));
        }
        type_text(&mut app, "8cm");
        assert!(app.handle_key(press(KeyCode::Enter)).is_some());
        assert!(app.editor.is_none());
        assert!((app.inputs.bump.height_m() - 0.08).abs() < 1e-12);
    }

    #[test]
    fn steps_are_per_field_and_refused_out_of_range() {
        let mut app = app();
        app.focus = Focus::Inputs;
        app.field = Field::Speed;
        assert!(app.handle_key(press(KeyCode::Right)).is_some());
        assert_eq!(app.inputs.speed_kmh, 55.0);
        app.handle_key(KeyEvent {
            code: KeyCode::Left,
            modifiers: KeyModifiers::SHIFT,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        });
        assert_eq!(app.inputs.speed_kmh, 54.0);
        app.field = Field::Dimension(InputKey::HeightM);
        app.handle_key(press(KeyCode::Char('+')));
        assert!((app.inputs.bump.height_m() - 0.07).abs() < 1e-12);
        for _ in 0..10 {
            app.handle_key(press(KeyCode::Char('-')));
        }
        assert!(
            (app.inputs.bump.height_m() - 0.01).abs() < 1e-12,
            "stops above zero: {}",
            app.inputs.bump.height_m()
        );
        assert!(app.field_error.as_ref().unwrap().contains("height"));
    }

    #[test]
    fn key_releases_are_ignored() {
        let mut app = app();
        let release = KeyEvent {
            code: KeyCode::Char('q'),
            modifiers: KeyModifiers::NONE,
            kind: KeyEventKind::Release,
            state: KeyEventState::NONE,
        };
        app.handle_key(release);
        assert!(!app.should_quit);
    }

    #[test]
    fn stale_outcomes_are_dropped() {
        let mut app = app();
        let first = app.request().unwrap();
        app.handle_key(press(KeyCode::Down)); // select D: a newer request
        let mut simulator = Simulator::new();
        let stale = run_request(&mut simulator, compute, &first, &mut |_, _| true).unwrap();
        app.apply(stale);
        assert!(app.shown.is_empty(), "an old generation must not be shown");
        assert_eq!(app.status, Status::Computing);
    }

    #[test]
    fn marked_vehicles_are_simulated_with_the_selected_one_last() {
        let mut app = app();
        app.request();
        app.handle_key(press(KeyCode::Up)); // A
        app.handle_key(press(KeyCode::Char(' '))); // mark A
        app.handle_key(press(KeyCode::Down)); // C
        let request = app.handle_key(press(KeyCode::Down)).unwrap(); // D selected, A marked
        let names: Vec<&str> = request
            .job
            .scenarios
            .iter()
            .map(|s| s.vehicle.name.as_str())
            .collect();
        assert_eq!(names, ["A", "D"]);
        let request = app.handle_key(press(KeyCode::Char('c'))).unwrap();
        let names: Vec<&str> = request
            .job
            .scenarios
            .iter()
            .map(|s| s.vehicle.name.as_str())
            .collect();
        assert_eq!(
            names,
            ["A", "C", "E", "D"],
            "all categories, the selected one last"
        );
        let request = app.handle_key(press(KeyCode::Char('c'))).unwrap();
        assert_eq!(request.job.scenarios.len(), 1, "c again unmarks them");
    }

    #[test]
    fn tabs_ask_for_their_analysis_once() {
        let mut app = app();
        let first = app.request().unwrap();
        let mut simulator = Simulator::new();
        app.apply(run_request(&mut simulator, compute, &first, &mut |_, _| true).unwrap());
        let sweep = app.handle_key(press(KeyCode::Char('2'))).unwrap();
        let Some(Analysis::Sweep { variable, cases }) = &sweep.job.analysis else {
            panic!()
        };
        assert_eq!(*variable, SweepVariable::Speed);
        assert_eq!(cases[0].len(), 91);
        app.apply(run_request(&mut simulator, compute, &sweep, &mut |_, _| true).unwrap());
        assert!(matches!(app.analysis, Some((_, AnalysisResult::Sweep(_)))));
        // A new speed moves the operating point only: the speed sweep is not recomputed.
        app.focus = Focus::Inputs;
        app.field = Field::Speed;
        let step = app.handle_key(press(KeyCode::Right)).unwrap();
        assert_eq!(step.job.analysis, None);
        // A new height changes the sweep.
        app.field = Field::Dimension(InputKey::HeightM);
        let step = app.handle_key(press(KeyCode::Right)).unwrap();
        assert!(step.job.analysis.is_some());
        let sensitivity = app.handle_key(press(KeyCode::Char('3'))).unwrap();
        assert!(
            matches!(sensitivity.job.analysis, Some(Analysis::Sensitivity { step, .. }) if step == 0.1)
        );
        let smaller = app.handle_key(press(KeyCode::Char('['))).unwrap();
        assert!(
            matches!(smaller.job.analysis, Some(Analysis::Sensitivity { step, .. }) if step == 0.05)
        );
    }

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
    fn shapes_presets_and_the_tyre_are_inputs_too() {
        let mut app = app();
        app.request();
        app.focus = Focus::Inputs;
        app.field = Field::Shape;
        let request = app.handle_key(press(KeyCode::Right)).unwrap();
        assert_eq!(app.inputs.bump.shape(), Shape::Parabolic);
        assert_eq!(request.job.scenarios[0].bump.shape(), Shape::Parabolic);
        assert_eq!(
            app.inputs.fields()[2..4],
            [
                Field::Dimension(InputKey::LengthM),
                Field::Dimension(InputKey::HeightM)
            ]
        );
        assert!(
            !app.inputs.fields().contains(&Field::Profile),
            "the paper's profile is for circles"
        );
        app.handle_key(press(KeyCode::Right)); // cosine
        app.handle_key(press(KeyCode::Right)); // flat-top
        assert_eq!(app.inputs.bump.shape(), Shape::FlatTop);
        assert!(
            app.inputs
                .fields()
                .contains(&Field::Dimension(InputKey::RampShape))
        );
        // A preset by name, typed; then the next one with →.
        app.field = Field::Preset;
        app.handle_key(press(KeyCode::Enter));
        type_text(&mut app, "watts-75");
        app.handle_key(press(KeyCode::Enter));
        assert_eq!(app.inputs.preset.as_deref(), Some("watts-75"));
        app.handle_key(press(KeyCode::Right));
        assert_ne!(app.inputs.preset.as_deref(), Some("watts-75"));
        // Editing a dimension leaves the preset.
        app.field = Field::Shape;
        app.handle_key(press(KeyCode::Enter));
        for _ in 0..20 {
            app.handle_key(press(KeyCode::Backspace));
        }
        type_text(&mut app, "circular");
        app.handle_key(press(KeyCode::Enter));
        assert_eq!(app.inputs.bump.shape(), Shape::Circular);
        assert_eq!(app.inputs.preset, None);
        // The tyre toggles with Enter.
        app.field = Field::Enveloping;
        let request = app.handle_key(press(KeyCode::Enter)).unwrap();
        assert!(app.inputs.enveloping && request.job.scenarios[0].enveloping);
    }

    #[test]
    fn a_bad_profile_path_is_refused_in_place() {
        let mut app = app();
        app.focus = Focus::Inputs;
        app.field = Field::Shape;
        app.handle_key(press(KeyCode::Enter));
        for _ in 0..20 {
            app.handle_key(press(KeyCode::Backspace));
        }
        type_text(&mut app, "/no/such/profile.csv");
        assert_eq!(app.handle_key(press(KeyCode::Enter)), None);
        let error = app.editor.as_ref().unwrap().error.clone().unwrap();
        assert!(error.contains("profile.csv"), "{error}");
        assert_eq!(app.inputs.bump, Bump::PAPER_EXAMPLE);
    }

    #[test]
    fn the_form_edits_a_custom_copy() {
        let mut app = app();
        app.handle_key(press(KeyCode::Char('e')));
        assert_eq!(app.vehicle().name, "C-custom");
        assert!(matches!(app.overlay, Some(Overlay::Form(_))));
        // Row of front damping.
        let row = Form::TEXT_ROWS
            + PARAMETERS
                .iter()
                .position(|p| p.key == "front.damping_ns_per_m")
                .unwrap();
        for _ in 0..row {
            app.handle_key(press(KeyCode::Down));
        }
        app.handle_key(press(KeyCode::Enter));
        for _ in 0..6 {
            app.handle_key(press(KeyCode::Backspace));
        }
        type_text(&mut app, "-5");
        app.handle_key(press(KeyCode::Enter));
        assert!(
            app.editor
                .as_ref()
                .unwrap()
                .error
                .as_ref()
                .unwrap()
                .contains("from 0 N·s/m to 1000000 N·s/m")
        );
        app.handle_key(press(KeyCode::Backspace));
        app.handle_key(press(KeyCode::Backspace));
        type_text(&mut app, "2500");
        assert!(app.handle_key(press(KeyCode::Enter)).is_some());
        assert_eq!(app.vehicle().front.damping_ns_per_m, 2500.0);
        assert_eq!(
            app.vehicles[1].vehicle.front.damping_ns_per_m, 1700.0,
            "the original is untouched"
        );
    }

    #[test]
    fn ctrl_s_saves_the_custom_vehicle_into_the_directory() {
        let dir = tempfile::tempdir().unwrap();
        let mut app = App::new(Options {
            vehicles_dir: Some(dir.path().to_path_buf()),
            ..Options::default()
        });
        app.handle_key(press(KeyCode::Char('e')));
        app.handle_key(KeyEvent {
            code: KeyCode::Char('s'),
            modifiers: KeyModifiers::CONTROL,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        });
        let path = dir.path().join("C-custom.toml");
        assert!(path.is_file(), "{:?}", app.notice);
        assert_eq!(presets::load_vehicle_file(&path).unwrap(), *app.vehicle());
        assert!(
            app.vehicles
                .iter()
                .any(|e| e.origin == Origin::File(path.clone()))
        );
        // The saved file is listed by the next start too.
        let again = App::new(Options {
            vehicles_dir: Some(dir.path().to_path_buf()),
            ..Options::default()
        });
        assert!(
            again
                .vehicles
                .iter()
                .any(|e| e.vehicle.name == "C-custom" && e.origin == Origin::File(path.clone()))
        );
    }
}
