//! The terminal UI's state and how keys and simulator results change it. Nothing here draws
//! or computes physics: the state says what to simulate, the worker simulates, and the views
//! draw what the state holds.
//!
//! [`App`] only composes the components and dispatches to them. Each pane, tab and overlay has
//! its own state struct in its own file, which takes the actions of its binding scope
//! ([`keys::Scope`]) in a `handle` method and answers with an [`Effect`]: whether what is on
//! screen must be computed again, whether its overlay closes, and a notice for the status
//! line. The app follows the effect (asking the worker through [`WorkerSync`] when told to
//! recompute); a component never reaches into another one, and what it needs from one (the
//! selected vehicle, the bump) it is handed as an argument.
//!
//! ```text
//! ┌ Vehicle ─────────────┐┌ the tab shown (1–5) ────────────────────────────────────────┐
//! │ vehicles::Vehicles   ││ 1 simulation::Simulation   responses on screen, tyre loads  │
//! │ list, marks, dir     ││ 2 sweep::Sweep             the swept input                  │
//! ├ Bump and speed ──────┤│ 3 sensitivity::Sensitivity the step                         │
//! │ inputs::InputsPane   ││ 4 validation::Validation   Table 3, the case, the low-pass  │
//! │                      ││ 5 design::Design           the grid, the cursor, the metric │
//! │ values, row, editor  ││   studies::Studies         the analysis on screen and the   │
//! ├ Peaks ───────────────┤│                            peak the tabs 2 and 3 show       │
//! │ reads Simulation     ││                                                             │
//! └──────────────────────┘└─────────────────────────────────────────────────────────────┘
//!  status: sync::WorkerSync (generations, status, progress, overdue) · notice · tabs
//!  keys:   keys::hints(App::scopes())
//!  over it: help::Help (scroll) or form::Form (row, editor, overwrite prompt), which edits
//!           and saves the custom vehicle of Vehicles
//! ```
//!
//! | scope                    | taken by                                      | file            |
//! |--------------------------|-----------------------------------------------|-----------------|
//! | `Global`                 | [`App`] (quit, help, focus, tabs, compare)    | `mod.rs`        |
//! | `Vehicles`               | [`Vehicles::handle`]                          | `vehicles.rs`   |
//! | `Inputs`                 | [`InputsPane::handle`]                        | `inputs.rs`     |
//! | `Editing`                | [`editor::Editor`], of the pane or the form   | `editor.rs`     |
//! | `Simulation`             | [`Simulation::handle`]                        | `simulation.rs` |
//! | `Sweep`                  | [`Sweep::handle`]; `p` [`Studies::next_peak`] | `sweep.rs`      |
//! | `Sensitivity`            | [`Sensitivity::handle`]; `p` likewise         | `sensitivity.rs`|
//! | `Validation`             | [`Validation::handle`]                        | `validation.rs` |
//! | `Design`, `Map`          | [`Design::handle`]; Enter `App::take_design`  | `design.rs`     |
//! | `Form`, `Overwrite`      | [`Form::handle`]                              | `form.rs`       |
//! | `Help`                   | [`Help::handle`]                              | `help.rs`       |
//!
//! A key goes: typing (an open [`editor::Editor`] takes every key but Ctrl-C) → the binding
//! that matches in [`App::scopes`] → the component of that binding's scope → its effect. The
//! recipe for a new pane is in `docs/recipes-tui.md`.

pub mod design;
pub mod editor;
pub mod export;
pub mod form;
pub mod fullcar;
pub mod help;
pub mod inputs;
mod mouse;
mod persist;
pub mod quit;
pub mod sensitivity;
pub mod simulation;
pub mod studies;
pub mod suspension;
pub mod sweep;
pub mod sync;
pub mod validation;
pub mod vehicles;

use std::path::PathBuf;

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyModifiers};

use crate::config::{Settings, VehicleSource};
use crate::error::Error;
use crate::model::scenario::Scenario;
use crate::model::vehicle::Vehicle;
use crate::tui::keys::{self, Action, Scope};
use crate::tui::session::{self, VehicleRef};
use crate::tui::theme::{Palette, Theme};
use crate::tui::worker::{Message, Outcome, Request};

pub use design::Design;
pub use form::{Form, OverwritePrompt};
pub use help::Help;
pub use inputs::{Field, Inputs, InputsPane};
pub use quit::{QuitPrompt, Then};
pub use sensitivity::{SENSITIVITY_STEPS, Sensitivity};
pub use simulation::Simulation;
pub use studies::Studies;
pub use sweep::Sweep;
pub use sync::{Status, WorkerSync, seconds};
pub use validation::{VALIDATION_LOWPASS, Validation};
pub use vehicles::{Origin, VehicleEntry, Vehicles};

/// Start-up options of the UI.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// Where user vehicle files are read from and saved to; `None` disables both.
    pub vehicles_dir: Option<PathBuf>,
    /// Plain ASCII output for terminals without UTF-8.
    pub ascii: bool,
    /// Monochrome theme.
    pub no_color: bool,
    /// The colour palette (dark or light background).
    pub palette: Palette,
    /// Take mouse clicks and the wheel.
    pub mouse: bool,
    /// The configuration file's scenario (its vehicle, bump and speed): what the app starts on
    /// without a session and what a reset goes back to. Its other settings are the caller's.
    pub settings: Settings,
    /// The directory of the session file, restored on start (unless `fresh`) and written on
    /// quit; `None` does neither.
    pub state_dir: Option<PathBuf>,
    /// Start from the defaults and the configuration, not from the last session.
    pub fresh: bool,
    /// Where files are exported (the bump file of `b`); `None` is the current directory.
    pub export_dir: Option<PathBuf>,
}

/// The pane that has keyboard focus.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Focus {
    /// The vehicle list.
    Vehicles,
    /// The bump and speed inputs.
    Inputs,
    /// The design view's map (only while the design view is shown).
    Map,
}

impl Focus {
    /// The scope of the pane's bindings.
    pub fn scope(self) -> Scope {
        match self {
            Focus::Vehicles => Scope::Vehicles,
            Focus::Inputs => Scope::Inputs,
            Focus::Map => Scope::Map,
        }
    }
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
    /// A metric over two bump dimensions, with the feasible designs.
    Design,
}

impl Tab {
    /// Every tab, in key order (1, 2, 3, 4, 5).
    pub const ALL: [Tab; 5] = [
        Tab::Simulation,
        Tab::Sweep,
        Tab::Sensitivity,
        Tab::Validation,
        Tab::Design,
    ];

    /// Name in the tab bar.
    pub fn title(self) -> &'static str {
        match self {
            Tab::Simulation => "Simulation",
            Tab::Sweep => "Sweep",
            Tab::Sensitivity => "Sensitivity",
            Tab::Validation => "Validation",
            Tab::Design => "Design",
        }
    }

    /// The scope of the tab's bindings.
    pub fn scope(self) -> Scope {
        match self {
            Tab::Simulation => Scope::Simulation,
            Tab::Sweep => Scope::Sweep,
            Tab::Sensitivity => Scope::Sensitivity,
            Tab::Validation => Scope::Validation,
            Tab::Design => Scope::Design,
        }
    }
}

/// An overlay drawn over the main screen.
#[derive(Debug, Clone, PartialEq)]
pub enum Overlay {
    /// The key help.
    Help(Help),
    /// The vehicle form.
    Form(Form),
}

/// A one-off message for the status line (saved a file, skipped a bad file).
#[derive(Debug, Clone, PartialEq)]
pub struct Notice {
    /// The text.
    pub text: String,
    /// Shown as an error.
    pub is_error: bool,
}

/// What a component's action asks of the rest of the app.
#[derive(Debug, Default, PartialEq)]
#[must_use]
pub struct Effect {
    /// What is on screen may have changed (scenarios or the tab's analysis): bring it up to
    /// date with a request to the worker.
    pub recompute: bool,
    /// Close the overlay the action came from.
    pub close: bool,
    /// A message for the status line.
    pub notice: Option<Notice>,
}

impl Effect {
    /// Nothing beyond the component's own state changed.
    pub const NONE: Effect = Effect {
        recompute: false,
        close: false,
        notice: None,
    };
    /// Ask for what is now on screen.
    pub const RECOMPUTE: Effect = Effect {
        recompute: true,
        close: false,
        notice: None,
    };
    /// Close the overlay.
    pub const CLOSE: Effect = Effect {
        recompute: false,
        close: true,
        notice: None,
    };

    /// Say something in the status line.
    pub fn notice(notice: Notice) -> Effect {
        Effect {
            notice: Some(notice),
            ..Effect::NONE
        }
    }
}

/// The whole state of the UI: the components, which pane and tab are shown, and the overlay.
#[derive(Debug)]
pub struct App {
    /// The vehicle list, its marks, and the directory of user files.
    pub vehicles: Vehicles,
    /// The bump and speed inputs.
    pub inputs: InputsPane,
    /// The responses on screen and the simulation tab.
    pub simulation: Simulation,
    /// The sweep tab.
    pub sweep: Sweep,
    /// The sensitivity tab.
    pub sensitivity: Sensitivity,
    /// The validation tab.
    pub validation: Validation,
    /// The design tab.
    pub design: Design,
    /// The analysis on screen and the peak the study tabs show.
    pub studies: Studies,
    /// The requests sent to the worker and its status.
    pub sync: WorkerSync,
    /// Which pane has focus.
    pub focus: Focus,
    /// The view on the right.
    pub tab: Tab,
    /// The open overlay, if any.
    pub overlay: Option<Overlay>,
    /// A message for the status line.
    pub notice: Option<Notice>,
    /// Styles.
    pub theme: Theme,
    /// Set when the user asked to quit.
    pub should_quit: bool,
    /// Quitting would lose unsaved edits: the question, until it is answered.
    pub quit: Option<QuitPrompt>,
    /// The vehicle a reset selects: the configuration's, else category C.
    pub default_vehicle: VehicleRef,
    /// Where the session is written on quit.
    pub state_dir: Option<PathBuf>,
    /// Mouse clicks and the wheel are taken.
    pub mouse: bool,
    /// Where files are exported; `None` is the current directory.
    pub export_dir: Option<PathBuf>,
    /// The units speeds and lengths are shown in (the configuration's `units`).
    pub units: crate::config::Units,
    /// The vehicle model (half-car or full vehicle) and the full vehicle's choices.
    pub fullcar: fullcar::FullCarState,
}

impl App {
    /// The app on the last session's state (see [`Options::state_dir`]), else on the
    /// configuration's scenario, else on the default one: category C, 4 m × 6 cm, 50 km/h.
    pub fn new(options: Options) -> App {
        let (mut vehicles, notice) = Vehicles::load(options.vehicles_dir);
        let mut inputs = InputsPane::default();
        let settings = options.settings;
        inputs.units = settings.units;
        if let Some(preset) = settings.bump {
            inputs.values.bump = preset.bump;
            inputs.values.lateral = preset.lateral;
            inputs.values.preset = Some(preset.name);
        }
        if let Some(kmh) = settings.speed_kmh {
            inputs.values.speed_kmh = kmh;
        }
        inputs.defaults = inputs.values.clone();
        inputs.reset_all();
        if let Some((source, vehicle)) = settings.vehicle {
            let index = match source {
                VehicleSource::Category(name) => vehicles.find(&VehicleRef::Category(name)),
                VehicleSource::File(path) => Some(vehicles.file_entry(path, vehicle)),
            };
            if let Some(index) = index {
                vehicles.selected = index;
            }
        }
        let default_vehicle = vehicles.reference(vehicles.selected);
        let mut app = App {
            vehicles,
            inputs,
            simulation: Simulation::default(),
            sweep: Sweep::default(),
            sensitivity: Sensitivity::default(),
            validation: Validation::load(),
            design: Design::default(),
            studies: Studies::default(),
            sync: WorkerSync::default(),
            focus: Focus::Vehicles,
            tab: Tab::Simulation,
            overlay: None,
            notice,
            theme: Theme::with_palette(options.palette, options.no_color, options.ascii),
            should_quit: false,
            quit: None,
            default_vehicle,
            state_dir: options.state_dir,
            mouse: options.mouse,
            export_dir: options.export_dir,
            units: settings.units,
            fullcar: fullcar::FullCarState::default(),
        };
        if let Some(dir) = app.state_dir.clone()
            && !options.fresh
        {
            let restored = match session::load(&dir) {
                Ok(Some(session)) => {
                    let problems = app.restore(session);
                    (!problems.is_empty()).then(|| Notice {
                        text: format!(
                            "last session restored but for {} (no longer valid)",
                            problems.join(", ")
                        ),
                        is_error: true,
                    })
                }
                Ok(None) => None,
                Err(error) => Some(Notice {
                    text: format!("last session ignored: {error}"),
                    is_error: true,
                }),
            };
            app.add_notice(restored);
        }
        app
    }

    /// Shows a notice after the one already in the status line.
    fn add_notice(&mut self, notice: Option<Notice>) {
        self.notice = match (self.notice.take(), notice) {
            (Some(first), Some(second)) => Some(Notice {
                text: format!("{} · {}", first.text, second.text),
                is_error: first.is_error || second.is_error,
            }),
            (first, second) => second.or(first),
        };
    }

    /// Writes the session file (when there is a directory for it); returns where, or why not.
    pub fn save_session(&self) -> Option<Result<PathBuf, Error>> {
        let dir = self.state_dir.as_ref()?;
        Some(session::save(dir, &self.session()))
    }

    /// The selected vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        self.vehicles.selected()
    }

    /// The scenario the current state describes, checked.
    pub fn scenario(&self) -> Result<Scenario, Error> {
        self.inputs.values.scenario(self.vehicle().clone())
    }

    /// The vehicle form, when it is open.
    pub fn form(&self) -> Option<&Form> {
        match &self.overlay {
            Some(Overlay::Form(form)) => Some(form),
            _ => None,
        }
    }

    /// Whether a value is being typed (into the inputs pane or the form).
    fn is_typing(&self) -> bool {
        self.inputs.editor.is_some()
            || self.sweep.editor.is_some()
            || self.form().is_some_and(|f| f.editor.is_some())
    }

    /// The scopes whose bindings apply now, most specific first.
    pub fn scopes(&self) -> Vec<Scope> {
        if let Some(prompt) = &self.quit {
            return vec![prompt.scope()];
        }
        if self.is_typing() {
            return vec![Scope::Editing];
        }
        match &self.overlay {
            Some(Overlay::Help(_)) => vec![Scope::Help],
            Some(Overlay::Form(form)) if form.prompt.is_some() => vec![Scope::Overwrite],
            Some(Overlay::Form(_)) => vec![Scope::Form],
            None => vec![self.focus.scope(), self.tab.scope(), Scope::Global],
        }
    }

    /// Applies a key press; returns the simulation request it calls for, if any.
    pub fn handle_key(&mut self, key: KeyEvent) -> Option<Request> {
        if key.kind != KeyEventKind::Press {
            return None;
        }
        // Ctrl-C quits from anywhere, even while typing (asking first if that would lose
        // something; twice, at once).
        if key.code == KeyCode::Char('c') && key.modifiers.contains(KeyModifiers::CONTROL) {
            self.request_quit();
            return None;
        }
        if let Some(prompt) = &self.quit {
            let binding = keys::binding_for(&key, &[prompt.scope()])?;
            let effect = self.answer_quit(binding.action);
            return self.follow(effect);
        }
        let digit = match key.code {
            KeyCode::Char(c)
                if (c.is_ascii_digit() || c == '.')
                    && !key.modifiers.contains(KeyModifiers::CONTROL) =>
            {
                Some(c)
            }
            _ => None,
        };
        let effect = if self.is_typing() {
            self.type_key(key)
        } else if let Some(c) = digit
            && self.overlay.is_none()
            && self.focus == Focus::Inputs
            && self.inputs.begin_typing(c)
        {
            // A number typed on a numeric field is its new value, not a view switch.
            Effect::NONE
        } else {
            let binding = keys::binding_for(&key, &self.scopes())?;
            self.notice = None;
            self.dispatch(binding.scope, binding.action)
        };
        self.follow(effect)
    }

    /// Inserts pasted text into the value being typed; returns whether anything changed (a
    /// paste outside text entry is ignored, never read as keys).
    pub fn paste(&mut self, text: &str) -> bool {
        if let Some(editor) = self.inputs.editor.as_mut() {
            editor.insert(text);
            return true;
        }
        if let Some(editor) = self.sweep.editor.as_mut() {
            editor.insert(text);
            return true;
        }
        if let Some(Overlay::Form(form)) = &mut self.overlay
            && let Some(editor) = form.editor.as_mut()
        {
            editor.insert(text);
            return true;
        }
        false
    }

    /// Gives a key to the editor that is open.
    fn type_key(&mut self, key: KeyEvent) -> Effect {
        if self.inputs.editor.is_some() {
            return self.inputs.type_key(key, self.vehicles.selected());
        }
        if self.sweep.editor.is_some() {
            return self
                .sweep
                .type_key(key, &self.inputs.values, self.vehicles.selected());
        }
        let Some(Overlay::Form(form)) = &mut self.overlay else {
            return Effect::NONE;
        };
        let effect = form.type_key(key, &mut self.vehicles);
        if effect.recompute {
            // A value applied in the form clears the inputs pane's last refusal too, as every
            // applied value does.
            self.inputs.error = None;
        }
        effect
    }

    /// Hands an action to the component of the scope its binding is in.
    fn dispatch(&mut self, scope: Scope, action: Action) -> Effect {
        match scope {
            Scope::Global => self.handle_global(action),
            Scope::Vehicles => self.vehicles.handle(action),
            Scope::Inputs => self.inputs.handle(action, self.vehicles.selected()),
            Scope::Simulation
                if matches!(
                    action,
                    Action::NextWheel | Action::OffsetLeft | Action::OffsetRight
                ) =>
            {
                self.fullcar.handle(action)
            }
            Scope::Simulation if action == Action::NextSeat => {
                let shown: Vec<&crate::model::vehicle::Vehicle> = self
                    .vehicles
                    .displayed()
                    .into_iter()
                    .map(|i| &self.vehicles.entries[i].vehicle)
                    .collect();
                self.fullcar.next_seat(&shown)
            }
            Scope::Simulation => self.simulation.handle(action),
            Scope::Sweep | Scope::Sensitivity if action == Action::NextPeak => {
                self.studies.next_peak()
            }
            Scope::Sweep => {
                self.sweep
                    .handle(action, &self.inputs.values.bump, &self.inputs.values)
            }
            Scope::Sensitivity => self.sensitivity.handle(action),
            Scope::Validation => self.validation.handle(action),
            Scope::Map if action == Action::TakeDesign => self.take_design(),
            Scope::Design | Scope::Map => self.design.handle(action),
            Scope::Form | Scope::Overwrite => match &mut self.overlay {
                Some(Overlay::Form(form)) => form.handle(action, &mut self.vehicles),
                _ => Effect::NONE,
            },
            Scope::Help => match &mut self.overlay {
                Some(Overlay::Help(help)) => help.handle(action),
                _ => Effect::NONE,
            },
            Scope::Quit | Scope::ReplaceCustom => self.answer_quit(action),
            // Typing never reaches the bindings (see `type_key`).
            Scope::Editing => Effect::NONE,
        }
    }

    /// The bindings that work anywhere outside text entry and overlays.
    fn handle_global(&mut self, action: Action) -> Effect {
        match action {
            Action::Quit => self.request_quit(),
            Action::ResetScenario => return self.reset_scenario(),
            Action::Help => self.overlay = Some(Overlay::Help(Help::default())),
            Action::FocusNext | Action::FocusPrevious => {
                // The design view's map is a third pane, after the inputs.
                let mut panes = vec![Focus::Vehicles, Focus::Inputs];
                if self.tab == Tab::Design {
                    panes.push(Focus::Map);
                }
                let at = position(&panes, self.focus);
                let n = panes.len();
                self.focus = if action == Action::FocusNext {
                    panes[(at + 1) % n]
                } else {
                    panes[(at + n - 1) % n]
                };
            }
            Action::EditVehicle => return self.request_edit_vehicle(),
            Action::ShowSimulation
            | Action::ShowSweep
            | Action::ShowSensitivity
            | Action::ShowValidation
            | Action::ShowDesign => {
                self.tab = match action {
                    Action::ShowSimulation => Tab::Simulation,
                    Action::ShowSweep => Tab::Sweep,
                    Action::ShowSensitivity => Tab::Sensitivity,
                    Action::ShowValidation => Tab::Validation,
                    _ => Tab::Design,
                };
                // The design view opens with its map focused, so that the arrows move its
                // cursor; the map is no pane of the other views.
                if self.tab == Tab::Design {
                    self.focus = Focus::Map;
                } else if self.focus == Focus::Map {
                    self.focus = Focus::Vehicles;
                }
                // The validation opens on the category the measurements were made with.
                if self.tab == Tab::Validation
                    && let Some(name) = self.validation.measured_vehicle()
                {
                    self.vehicles.select_builtin(name);
                }
                return Effect::RECOMPUTE;
            }
            Action::MarkCategories => return self.vehicles.mark_categories(),
            Action::SaveBump => return self.save_bump(),
            Action::ToggleSuspension => {
                return suspension::toggle(&mut self.inputs, self.vehicles.selected());
            }
            Action::Export => return self.export_view(),
            Action::ToggleModel => {
                self.fullcar.full = !self.fullcar.full;
                if self.fullcar.full {
                    self.vehicles.add_fleet();
                }
                return Effect::RECOMPUTE;
            }
            Action::FleetOverCushion => return self.fleet_over_cushion(),
            Action::Back => self.focus = Focus::Vehicles,
            _ => {}
        }
        Effect::NONE
    }

    /// `B`: the full vehicle, the TRL PR32 bus cushion crossed centred at 25 km/h, and a city
    /// bus, a fire engine and car C on screen (C selected), in the simulation view.
    fn fleet_over_cushion(&mut self) -> Effect {
        let Ok(preset) = crate::bumps::bump_preset(fullcar::FLEET_CUSHION) else {
            return Effect::NONE;
        };
        self.inputs.values.bump = preset.bump;
        self.inputs.values.lateral = preset.lateral;
        self.inputs.values.preset = Some(preset.name);
        self.inputs.error = None;
        self.inputs.values.speed_kmh = fullcar::FLEET_SPEED_KMH;
        self.fullcar.full = true;
        self.fullcar.offset_m = 0.0;
        self.vehicles.add_fleet();
        let [compared @ .., selected] = fullcar::FLEET_COMPARED;
        let find = |vehicles: &Vehicles, name: &str| {
            vehicles
                .entries
                .iter()
                .position(|e| e.origin == vehicles::Origin::Builtin && e.vehicle.name == name)
        };
        self.vehicles.marked.iter_mut().for_each(|m| *m = false);
        for name in compared {
            if let Some(i) = find(&self.vehicles, name) {
                self.vehicles.marked[i] = true;
            }
        }
        if let Some(i) = find(&self.vehicles, selected) {
            self.vehicles.selected = i;
        }
        self.tab = Tab::Simulation;
        if self.focus == Focus::Map {
            self.focus = Focus::Vehicles;
        }
        Effect::RECOMPUTE
    }

    /// Takes the design under the design map's cursor into the bump inputs and shows it in
    /// the simulation view.
    fn take_design(&mut self) -> Effect {
        let (Some(bump), Some(grid)) = (self.design.selected_bump(), self.design.grid.as_ref())
        else {
            return Effect::notice(Notice {
                text: "no design under the cursor: the shape does not allow this pair".into(),
                is_error: true,
            });
        };
        let text = format!(
            "design taken: {} {}",
            bump.shape().name(),
            grid.describe(self.design.cursor)
        );
        self.inputs.values.bump = bump;
        self.inputs.values.preset = None;
        self.inputs.error = None;
        self.tab = Tab::Simulation;
        self.focus = Focus::Vehicles;
        Effect {
            recompute: true,
            ..Effect::notice(Notice {
                text,
                is_error: false,
            })
        }
    }

    /// Saves the bump of the inputs as a bump file in the export directory, under its preset's
    /// name or its shape and dimensions (`circular-6cm-4m.toml`), with `-2`, `-3`, … when that
    /// file exists: an existing file is never replaced.
    fn save_bump(&mut self) -> Effect {
        let error = |text: String| {
            Effect::notice(Notice {
                text,
                is_error: true,
            })
        };
        let values = &self.inputs.values;
        let bump = &values.bump;
        let shape = bump.shape().name();
        let dims = format!(
            "{}cm-{}m",
            crate::format::trim_float((bump.height_m() * 1e4).round() / 100.0),
            crate::format::trim_float((bump.length_m() * 1e3).round() / 1e3)
        );
        let base: String = values
            .preset
            .clone()
            .unwrap_or_else(|| format!("{shape}-{dims}"))
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '.' || c == '-' || c == '_' {
                    c
                } else {
                    '-'
                }
            })
            .collect();
        let description = format!("{shape} bump, {dims}, saved from the bumpsim terminal app");
        let Some(text) =
            crate::bumps::bump_to_toml(&base, &description, "bumpsim terminal app", bump)
        else {
            return error(
                "a measured profile is already a file: its CSV is the bump (--profile-file)".into(),
            );
        };
        let dir = self
            .export_dir
            .clone()
            .unwrap_or_else(|| PathBuf::from("."));
        for n in 1..=99 {
            let name = if n == 1 {
                base.clone()
            } else {
                format!("{base}-{n}")
            };
            // The name inside the file is the file's, so that the two never disagree.
            let text = text.replacen(
                &format!("name = \"{base}\""),
                &format!("name = \"{name}\""),
                1,
            );
            match crate::files::save(
                &dir,
                &format!("{name}.toml"),
                &text,
                crate::files::IfExists::Keep,
            ) {
                Ok(crate::files::Saved::Written(path)) => {
                    return Effect::notice(Notice {
                        text: format!(
                            "bump saved as {} (bumpsim run --bump FILE)",
                            crate::format::printable(&path.display().to_string())
                        ),
                        is_error: false,
                    });
                }
                Ok(crate::files::Saved::Exists(_)) => continue,
                Err(e) => return error(format!("bump not saved: {e}")),
            }
        }
        error(format!(
            "bump not saved: {base}.toml to {base}-99.toml all exist in {}",
            dir.display()
        ))
    }

    /// Sets the scenario back to the defaults (the configuration's, else the built-in ones):
    /// the vehicle, the inputs, no marks. The custom vehicle and the view stay.
    fn reset_scenario(&mut self) -> Effect {
        self.inputs.reset_all();
        if let Some(index) = self.vehicles.find(&self.default_vehicle) {
            self.vehicles.selected = index;
        }
        self.vehicles.marked.iter_mut().for_each(|m| *m = false);
        Effect {
            recompute: true,
            ..Effect::notice(Notice {
                text: "scenario reset to the defaults".into(),
                is_error: false,
            })
        }
    }

    /// Does what an effect asks; returns the request it calls for, if any.
    fn follow(&mut self, effect: Effect) -> Option<Request> {
        if let Some(notice) = effect.notice {
            self.notice = Some(notice);
        }
        if effect.close {
            self.overlay = None;
        }
        if effect.recompute {
            self.request()
        } else {
            None
        }
    }

    /// The request that brings the screen up to date with the state (or `None` when the
    /// state is already being computed or cannot be).
    pub fn request(&mut self) -> Option<Request> {
        if self.tab == Tab::Design {
            self.design.follow(&self.inputs.values.bump);
        }
        let wanted = self.wanted();
        self.sync.request(wanted, self.studies.analysis())
    }

    /// What the screen shows for the state: the scenarios of the vehicles on screen, and the
    /// analysis the tab needs for them.
    fn wanted(&self) -> Result<sync::Wanted, Error> {
        let scenarios = self
            .vehicles
            .displayed()
            .into_iter()
            .map(|i| {
                let vehicle = self.vehicles.entries[i].vehicle.clone();
                self.inputs.values.scenario(vehicle)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let analysis = match self.tab {
            Tab::Simulation => self.fullcar.analysis(&scenarios, &self.inputs.values),
            Tab::Sweep => Some(self.sweep.analysis(
                &self.inputs.values,
                &scenarios,
                self.fullcar.layout(&self.inputs.values),
            )?),
            Tab::Sensitivity => self.sensitivity.analysis(&scenarios),
            Tab::Validation => Some(
                self.validation
                    .analysis(self.vehicle(), self.inputs.values.profile())?,
            ),
            Tab::Design => Some(
                self.design
                    .analysis(&scenarios, self.inputs.values.speed_kmh)?,
            ),
        };
        Ok((scenarios, analysis))
    }

    /// Takes a message from the worker; anything about an older request than the newest is
    /// dropped.
    pub fn apply_message(&mut self, message: Message) {
        match message {
            Message::Progress {
                generation,
                done,
                total,
            } => self.sync.progress(generation, done, total),
            Message::Finished(outcome) => self.apply(*outcome),
            Message::Overdue { generation, after } => self.sync.overdue(generation, after),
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
        let Some((job, result)) = self.sync.finish(outcome) else {
            return;
        };
        self.simulation
            .show(job.scenarios, result.responses, result.assessments);
        if let (Some(analysis), Some(computed)) = (job.analysis, result.analysis) {
            self.studies.show(analysis, computed);
        }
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

/// One step up or down a list of `len` entries, stopping at either end.
fn step_index(index: usize, len: usize, down: bool) -> usize {
    if down {
        (index + 1).min(len.saturating_sub(1))
    } else {
        index.saturating_sub(1)
    }
}
#[cfg(test)]
mod tests;
