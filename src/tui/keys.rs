//! Every key binding of the terminal UI, in one table. Key handling, the footer's hints and
//! the `?` help overlay are all derived from [`BINDINGS`], so they cannot disagree.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// What a key does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Leave the app.
    Quit,
    /// Show or hide the help overlay.
    Help,
    /// Move focus to the next pane.
    FocusNext,
    /// Move focus to the previous pane.
    FocusPrevious,
    /// Select the item above.
    Up,
    /// Select the item below.
    Down,
    /// Step the selected value up.
    Increase,
    /// Step the selected value down.
    Decrease,
    /// Step the selected value up by a fine step.
    IncreaseFine,
    /// Step the selected value down by a fine step.
    DecreaseFine,
    /// Type a new value for the selected field.
    Edit,
    /// Open the vehicle form on a copy of the selected vehicle.
    EditVehicle,
    /// Save the custom vehicle as a file (vehicle form).
    Save,
    /// Replace the existing file the save would have written over.
    Overwrite,
    /// Save under the free name offered instead (`C-custom-2`).
    SaveRenamed,
    /// Close the overlay or cancel the edit.
    Close,
    /// Apply the typed value.
    Apply,
    /// Show the simulation view (charts of the response).
    ShowSimulation,
    /// Show the sweep view.
    ShowSweep,
    /// Show the sensitivity view.
    ShowSensitivity,
    /// Show the validation view.
    ShowValidation,
    /// Select the previous validation case.
    PreviousCase,
    /// Select the next validation case.
    NextCase,
    /// Cycle the low-pass filter of the validation (off, 30, 20, 10 Hz).
    CycleLowpass,
    /// Show the tyre loads instead of the suspension compressions.
    ToggleLoads,
    /// Mark or unmark the selected vehicle for comparison.
    ToggleMark,
    /// Mark every built-in category (or unmark them when all are marked).
    MarkCategories,
    /// Show the next of the four peaks (sweep and sensitivity views).
    NextPeak,
    /// Sweep the next input (speed, height, length).
    NextSweepVariable,
    /// Smaller sensitivity step.
    SmallerStep,
    /// Larger sensitivity step.
    LargerStep,
    /// Go back: return the focus to the vehicle list (Esc outside text entry and overlays;
    /// it never quits).
    Back,
    /// Move the typing cursor one character left.
    CursorLeft,
    /// Move the typing cursor one character right.
    CursorRight,
    /// Move the typing cursor to the start.
    CursorStart,
    /// Move the typing cursor to the end.
    CursorEnd,
    /// Delete the character under the cursor.
    DeleteForward,
    /// Delete everything before the cursor.
    DeleteToStart,
    /// Delete the word before the cursor.
    DeleteWord,
    /// Set the speed to the design speed of the preset the bump came from.
    DesignSpeed,
    /// Set the selected input back to its default.
    ResetField,
    /// Set the whole scenario back to the defaults: vehicle, bump, speed, model options, no
    /// marks.
    ResetScenario,
    /// Keep what is unsaved (apply the typed value, save the custom vehicle), then quit.
    SaveAndQuit,
    /// Quit and let the unsaved edits go.
    QuitDiscarding,
    /// Save the custom vehicle, then replace it with a new copy.
    SaveFirst,
    /// Let the custom vehicle's unsaved edits go and replace it with a new copy.
    Discard,
    /// Move the time cursor of the simulation charts later (a fiftieth of the time axis).
    TimeLater,
    /// Move the time cursor earlier.
    TimeEarlier,
    /// Move the time cursor later by a fine step (a five-hundredth of the time axis).
    TimeLaterFine,
    /// Move the time cursor earlier by a fine step.
    TimeEarlierFine,
    /// Hide the time cursor and its readout.
    HideTimeCursor,
    /// Type the sweep's range (from, to, step).
    EditSweepRange,
    /// Show the design view (a map of one metric over two bump dimensions).
    ShowDesign,
    /// Draw the design map in the next metric.
    NextMetric,
    /// Raise the design view's legal speed (the speed that must be punished) by 5 km/h.
    LegalFaster,
    /// Lower it by 5 km/h.
    LegalSlower,
    /// The next rule for "unpleasant at the legal speed": ISO reactions, then the 0.5 g peak.
    NextPunishment,
    /// Move the design map's cursor one cell left (a smaller horizontal dimension).
    MapLeft,
    /// Move the design map's cursor one cell right.
    MapRight,
    /// Move the design map's cursor one cell up (a higher bump).
    MapUp,
    /// Move the design map's cursor one cell down.
    MapDown,
    /// Take the design under the map's cursor into the simulation view.
    TakeDesign,
    /// Save the bump of the inputs as a bump file in the export directory.
    SaveBump,
    /// Switch the non-linear suspension (stops, asymmetric damper) on or off.
    ToggleSuspension,
    /// Export the view on screen: an SVG figure, a CSV of its data and the `bumpsim` command
    /// line that reproduces it, in the export directory.
    Export,
    /// Switch the vehicle model: the paper's half-car or the full vehicle (roll, four wheels).
    ToggleModel,
    /// Full vehicle: show the next wheel's compression or load on the charts.
    NextWheel,
    /// Full vehicle: show the next occupant point's acceleration (then the centre of
    /// gravity's again) on the acceleration chart.
    NextSeat,
    /// Full vehicle: move the crossing 0.1 m to the left of the bump's centre line.
    OffsetLeft,
    /// Full vehicle: move the crossing 0.1 m to the right.
    OffsetRight,
    /// Full vehicle: a city bus, a fire engine and a car over the TRL PR32 bus cushion.
    FleetOverCushion,
}

/// Where a binding applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// Anywhere outside text entry and overlays.
    Global,
    /// The vehicle list has focus.
    Vehicles,
    /// The bump and speed inputs have focus.
    Inputs,
    /// A value is being typed.
    Editing,
    /// The vehicle form is open.
    Form,
    /// A save would replace an existing file: the form asks first.
    Overwrite,
    /// The help overlay is open.
    Help,
    /// The sweep view is shown.
    Sweep,
    /// The sensitivity view is shown.
    Sensitivity,
    /// The validation view is shown.
    Validation,
    /// The simulation view is shown.
    Simulation,
    /// The design view is shown.
    Design,
    /// The design view's map has focus.
    Map,
    /// Quitting would lose unsaved edits: the app asks first.
    Quit,
    /// A new copy would replace the custom vehicle's unsaved edits: the app asks first.
    ReplaceCustom,
}

impl Scope {
    /// Heading of the scope in the help overlay.
    pub fn title(self) -> &'static str {
        match self {
            Scope::Global => "Anywhere",
            Scope::Vehicles => "Vehicle list",
            Scope::Inputs => "Bump and speed inputs",
            Scope::Editing => "Typing a value",
            Scope::Form => "Vehicle form",
            Scope::Overwrite => "Saving over an existing file",
            Scope::Help => "Help",
            Scope::Sweep => "Sweep view",
            Scope::Sensitivity => "Sensitivity view",
            Scope::Validation => "Validation view",
            Scope::Simulation => "Simulation view",
            Scope::Design => "Design view",
            Scope::Map => "Design map (focused with Tab)",
            Scope::Quit => "Quitting with unsaved edits",
            Scope::ReplaceCustom => "Editing another vehicle over unsaved edits",
        }
    }

    /// Every scope, in the order the help lists them.
    pub const ALL: [Scope; 15] = [
        Scope::Global,
        Scope::Vehicles,
        Scope::Inputs,
        Scope::Editing,
        Scope::Simulation,
        Scope::Sweep,
        Scope::Sensitivity,
        Scope::Validation,
        Scope::Design,
        Scope::Map,
        Scope::Form,
        Scope::Overwrite,
        Scope::Quit,
        Scope::ReplaceCustom,
        Scope::Help,
    ];
}

/// One key combination.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// The key.
    pub code: KeyCode,
    /// Modifiers that must be held (Shift is implied by an upper-case character).
    pub modifiers: KeyModifiers,
}

const fn key(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::NONE,
    }
}

const fn ch(c: char) -> Key {
    key(KeyCode::Char(c))
}

const fn shift(code: KeyCode) -> Key {
    Key {
        code,
        modifiers: KeyModifiers::SHIFT,
    }
}

const fn ctrl(c: char) -> Key {
    Key {
        code: KeyCode::Char(c),
        modifiers: KeyModifiers::CONTROL,
    }
}

/// A binding: the keys, what they do, where, and how the help describes it.
#[derive(Debug, Clone, Copy)]
pub struct Binding {
    /// The keys, any of which triggers the action.
    pub keys: &'static [Key],
    /// The action.
    pub action: Action,
    /// Where the binding applies.
    pub scope: Scope,
    /// One line for the help overlay.
    pub help: &'static str,
    /// A short hint for the footer, if the binding is shown there.
    pub hint: Option<&'static str>,
}

/// Every binding. Earlier entries win when two match in the same scope.
pub const BINDINGS: &[Binding] = &[
    Binding {
        keys: &[ctrl('c')],
        action: Action::Quit,
        scope: Scope::Global,
        help: "quit (also while typing); asks first when there are unsaved edits",
        hint: None,
    },
    Binding {
        keys: &[ch('q')],
        action: Action::Quit,
        scope: Scope::Global,
        help: "quit; asks first when there are unsaved edits",
        hint: Some("quit"),
    },
    Binding {
        keys: &[key(KeyCode::Esc)],
        action: Action::Back,
        scope: Scope::Global,
        help: "back to the vehicle list (Esc closes and cancels; it never quits)",
        hint: None,
    },
    Binding {
        keys: &[ch('?')],
        action: Action::Help,
        scope: Scope::Global,
        help: "show or hide this help",
        hint: Some("help"),
    },
    Binding {
        keys: &[key(KeyCode::Tab)],
        action: Action::FocusNext,
        scope: Scope::Global,
        help: "focus the next pane",
        hint: Some("focus"),
    },
    Binding {
        keys: &[shift(KeyCode::BackTab), key(KeyCode::BackTab)],
        action: Action::FocusPrevious,
        scope: Scope::Global,
        help: "focus the previous pane",
        hint: None,
    },
    Binding {
        keys: &[ch('e')],
        action: Action::EditVehicle,
        scope: Scope::Global,
        help: "edit every parameter of the selected vehicle (as a custom copy)",
        hint: Some("edit vehicle"),
    },
    Binding {
        keys: &[ch('1')],
        action: Action::ShowSimulation,
        scope: Scope::Global,
        help: "simulation view: the four responses over time",
        hint: None,
    },
    Binding {
        keys: &[ch('2')],
        action: Action::ShowSweep,
        scope: Scope::Global,
        help: "sweep view: a peak against speed, bump height or length",
        hint: None,
    },
    Binding {
        keys: &[ch('3')],
        action: Action::ShowSensitivity,
        scope: Scope::Global,
        help: "sensitivity view: each input moved by ±step",
        hint: None,
    },
    Binding {
        keys: &[ch('4')],
        action: Action::ShowValidation,
        scope: Scope::Global,
        help: "validation view: the paper's road measurements (Table 3)",
        hint: None,
    },
    Binding {
        keys: &[ch('5')],
        action: Action::ShowDesign,
        scope: Scope::Global,
        help: "design view: a metric over two bump dimensions, the feasible designs marked",
        hint: None,
    },
    Binding {
        keys: &[ch('b')],
        action: Action::SaveBump,
        scope: Scope::Global,
        help: "save the bump as a bump file (.toml, for --bump FILE) in the export directory; never over an existing file",
        hint: None,
    },
    Binding {
        keys: &[ch('n')],
        action: Action::ToggleSuspension,
        scope: Scope::Global,
        help: "non-linear suspension on or off: elastic bump and rebound stops, asymmetric damper (off: each vehicle file's choice, linear for the presets)",
        hint: None,
    },
    Binding {
        keys: &[ch('M')],
        action: Action::ToggleModel,
        scope: Scope::Global,
        help: "vehicle model: the paper's half-car or the full vehicle (roll, four wheels, cushions)",
        hint: None,
    },
    Binding {
        keys: &[ch('B')],
        action: Action::FleetOverCushion,
        scope: Scope::Global,
        help: "full vehicle: a city bus, a fire engine and car C over the TRL PR32 bus cushion",
        hint: None,
    },
    Binding {
        keys: &[ch('c')],
        action: Action::MarkCategories,
        scope: Scope::Global,
        help: "compare: mark all categories A, C, D, E (again: unmark them)",
        hint: Some("compare all"),
    },
    Binding {
        keys: &[ch('o')],
        action: Action::Export,
        scope: Scope::Global,
        help: "export the view: an SVG figure, a CSV of its data and the bumpsim command line that reproduces it, in the export directory",
        hint: Some("export"),
    },
    Binding {
        keys: &[ch('R')],
        action: Action::ResetScenario,
        scope: Scope::Global,
        help: "reset the scenario: the default vehicle, bump, speed and model options, no marks (the custom vehicle stays)",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Up), ch('k')],
        action: Action::Up,
        scope: Scope::Vehicles,
        help: "select the vehicle above",
        hint: Some("select"),
    },
    Binding {
        keys: &[key(KeyCode::Down), ch('j')],
        action: Action::Down,
        scope: Scope::Vehicles,
        help: "select the vehicle below",
        hint: None,
    },
    Binding {
        keys: &[ch(' ')],
        action: Action::ToggleMark,
        scope: Scope::Vehicles,
        help: "compare: mark or unmark the vehicle (the selected one is always shown)",
        hint: Some("mark"),
    },
    Binding {
        keys: &[key(KeyCode::Up), ch('k')],
        action: Action::Up,
        scope: Scope::Inputs,
        help: "select the field above",
        hint: Some("field"),
    },
    Binding {
        keys: &[key(KeyCode::Down), ch('j')],
        action: Action::Down,
        scope: Scope::Inputs,
        help: "select the field below",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Right), ch('l'), ch('+'), ch('=')],
        action: Action::Increase,
        scope: Scope::Inputs,
        help: "step the value up (presets, shapes and choices: the next one)",
        hint: Some("step"),
    },
    Binding {
        keys: &[key(KeyCode::Left), ch('h'), ch('-')],
        action: Action::Decrease,
        scope: Scope::Inputs,
        help: "step the value down",
        hint: None,
    },
    Binding {
        keys: &[shift(KeyCode::Right), ch('L')],
        action: Action::IncreaseFine,
        scope: Scope::Inputs,
        help: "fine step up",
        hint: Some("fine"),
    },
    Binding {
        keys: &[shift(KeyCode::Left), ch('H')],
        action: Action::DecreaseFine,
        scope: Scope::Inputs,
        help: "fine step down",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Enter)],
        action: Action::Edit,
        scope: Scope::Inputs,
        help: "type a value (6cm, 30km/h, 13.9m/s; a preset or file name on preset and shape); toggles profile, tyre, ramp shape",
        hint: Some("type"),
    },
    Binding {
        keys: &[ch('g')],
        action: Action::DesignSpeed,
        scope: Scope::Inputs,
        help: "go to the design speed of the bump's preset (shown beside its name)",
        hint: None,
    },
    Binding {
        keys: &[ch('r')],
        action: Action::ResetField,
        scope: Scope::Inputs,
        help: "reset the field to its default (preset or shape: the default bump)",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Enter)],
        action: Action::Apply,
        scope: Scope::Editing,
        help: "apply the typed value",
        hint: Some("apply"),
    },
    Binding {
        keys: &[key(KeyCode::Esc)],
        action: Action::Close,
        scope: Scope::Editing,
        help: "cancel; the previous value stays",
        hint: Some("cancel"),
    },
    Binding {
        keys: &[key(KeyCode::Left)],
        action: Action::CursorLeft,
        scope: Scope::Editing,
        help: "move the cursor left (the first key typed replaces the whole value)",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Right)],
        action: Action::CursorRight,
        scope: Scope::Editing,
        help: "move the cursor right",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Home), ctrl('a')],
        action: Action::CursorStart,
        scope: Scope::Editing,
        help: "move the cursor to the start",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::End), ctrl('e')],
        action: Action::CursorEnd,
        scope: Scope::Editing,
        help: "move the cursor to the end",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Delete)],
        action: Action::DeleteForward,
        scope: Scope::Editing,
        help: "delete the character under the cursor",
        hint: None,
    },
    Binding {
        keys: &[ctrl('u')],
        action: Action::DeleteToStart,
        scope: Scope::Editing,
        help: "delete everything before the cursor",
        hint: None,
    },
    Binding {
        keys: &[ctrl('w')],
        action: Action::DeleteWord,
        scope: Scope::Editing,
        help: "delete the word before the cursor",
        hint: None,
    },
    Binding {
        keys: &[ctrl('s')],
        action: Action::Save,
        scope: Scope::Form,
        help: "save the custom vehicle as a file in the vehicles directory",
        hint: Some("save"),
    },
    Binding {
        keys: &[key(KeyCode::Up), ch('k')],
        action: Action::Up,
        scope: Scope::Form,
        help: "select the parameter above",
        hint: Some("select"),
    },
    Binding {
        keys: &[key(KeyCode::Down), ch('j')],
        action: Action::Down,
        scope: Scope::Form,
        help: "select the parameter below",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Enter)],
        action: Action::Edit,
        scope: Scope::Form,
        help: "type a new value for the parameter",
        hint: Some("type"),
    },
    Binding {
        keys: &[ch('r')],
        action: Action::ResetField,
        scope: Scope::Form,
        help: "reset the parameter to the vehicle the copy was made of (or last saved as)",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Esc), ch('q'), ch('e')],
        action: Action::Close,
        scope: Scope::Form,
        help: "close the form (the custom vehicle stays selected)",
        hint: Some("close"),
    },
    Binding {
        keys: &[ch('o')],
        action: Action::Overwrite,
        scope: Scope::Overwrite,
        help: "overwrite: replace the existing file with the custom vehicle",
        hint: Some("overwrite"),
    },
    Binding {
        keys: &[ch('r')],
        action: Action::SaveRenamed,
        scope: Scope::Overwrite,
        help: "rename the vehicle to the free name offered (name-2) and save",
        hint: Some("save as new"),
    },
    Binding {
        keys: &[key(KeyCode::Esc), ch('n')],
        action: Action::Close,
        scope: Scope::Overwrite,
        help: "cancel: nothing is written",
        hint: Some("cancel"),
    },
    Binding {
        keys: &[ch('t')],
        action: Action::ToggleLoads,
        scope: Scope::Simulation,
        help: "tyre loads (× static) instead of the suspension compressions, and back",
        hint: Some("tyre loads"),
    },
    Binding {
        keys: &[ch('w')],
        action: Action::NextWheel,
        scope: Scope::Simulation,
        help: "full vehicle: the next wheel on the compression and load charts",
        hint: None,
    },
    Binding {
        keys: &[ch('a')],
        action: Action::NextSeat,
        scope: Scope::Simulation,
        help: "full vehicle: the acceleration at the next seat (occupant point), then the CG's",
        hint: None,
    },
    Binding {
        keys: &[ch('(')],
        action: Action::OffsetLeft,
        scope: Scope::Simulation,
        help: "full vehicle: cross 0.1 m further left of the bump's centre line",
        hint: None,
    },
    Binding {
        keys: &[ch(')')],
        action: Action::OffsetRight,
        scope: Scope::Simulation,
        help: "full vehicle: cross 0.1 m further right",
        hint: None,
    },
    Binding {
        keys: &[ch(']')],
        action: Action::TimeLater,
        scope: Scope::Simulation,
        help: "time cursor later; the charts' readout shows every signal, the tyre loads and the road at it",
        hint: Some("time cursor"),
    },
    Binding {
        keys: &[ch('[')],
        action: Action::TimeEarlier,
        scope: Scope::Simulation,
        help: "time cursor earlier",
        hint: None,
    },
    Binding {
        keys: &[ch('}')],
        action: Action::TimeLaterFine,
        scope: Scope::Simulation,
        help: "time cursor later by a fine step",
        hint: None,
    },
    Binding {
        keys: &[ch('{')],
        action: Action::TimeEarlierFine,
        scope: Scope::Simulation,
        help: "time cursor earlier by a fine step",
        hint: None,
    },
    Binding {
        keys: &[ch('x')],
        action: Action::HideTimeCursor,
        scope: Scope::Simulation,
        help: "hide the time cursor",
        hint: None,
    },
    Binding {
        keys: &[ch('p')],
        action: Action::NextPeak,
        scope: Scope::Sweep,
        help: "show the next peak (acceleration, pitch, front, rear)",
        hint: Some("peak"),
    },
    Binding {
        keys: &[ch('v')],
        action: Action::NextSweepVariable,
        scope: Scope::Sweep,
        help: "sweep the next input (speed, bump height, bump length)",
        hint: Some("variable"),
    },
    Binding {
        keys: &[ch('r')],
        action: Action::EditSweepRange,
        scope: Scope::Sweep,
        help: "type the swept range: from, to and step (20 150 5; units as in the inputs, 2cm 20cm 5mm); an empty value restores the default range",
        hint: Some("range"),
    },
    Binding {
        keys: &[ch('p')],
        action: Action::NextPeak,
        scope: Scope::Sensitivity,
        help: "rank by the next peak (acceleration, pitch, front, rear)",
        hint: Some("peak"),
    },
    Binding {
        keys: &[ch('[')],
        action: Action::SmallerStep,
        scope: Scope::Sensitivity,
        help: "smaller step (1, 2, 5, 10, 20, 50 %)",
        hint: Some("step"),
    },
    Binding {
        keys: &[ch(']')],
        action: Action::LargerStep,
        scope: Scope::Sensitivity,
        help: "larger step",
        hint: None,
    },
    Binding {
        keys: &[ch('[')],
        action: Action::PreviousCase,
        scope: Scope::Validation,
        help: "previous measured case",
        hint: Some("case"),
    },
    Binding {
        keys: &[ch(']')],
        action: Action::NextCase,
        scope: Scope::Validation,
        help: "next measured case",
        hint: None,
    },
    Binding {
        keys: &[ch('f')],
        action: Action::CycleLowpass,
        scope: Scope::Validation,
        help: "low-pass the simulated acceleration: off, 30, 20, 10 Hz",
        hint: Some("filter"),
    },
    Binding {
        keys: &[ch('>')],
        action: Action::LegalFaster,
        scope: Scope::Design,
        help: "criteria: legal speed 5 km/h higher (the design speed is the speed input)",
        hint: Some("legal"),
    },
    Binding {
        keys: &[ch('<')],
        action: Action::LegalSlower,
        scope: Scope::Design,
        help: "criteria: legal speed 5 km/h lower (at least 5 km/h above the design speed)",
        hint: None,
    },
    Binding {
        keys: &[ch('u')],
        action: Action::NextPunishment,
        scope: Scope::Design,
        help: "criteria: how the legal speed must punish (ISO reaction fairly, uncomfortable, very; or the 0.5 g peak)",
        hint: Some("punish"),
    },
    Binding {
        keys: &[ch('m')],
        action: Action::NextMetric,
        scope: Scope::Design,
        help: "draw the next metric (acceleration, pitch, compressions, MTVV, reaction, least tyre load, time off the road)",
        hint: Some("metric"),
    },
    Binding {
        keys: &[key(KeyCode::Up), ch('k')],
        action: Action::MapUp,
        scope: Scope::Map,
        help: "cursor to the higher bump above",
        hint: Some("cursor"),
    },
    Binding {
        keys: &[key(KeyCode::Down), ch('j')],
        action: Action::MapDown,
        scope: Scope::Map,
        help: "cursor to the lower bump below",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Right), ch('l')],
        action: Action::MapRight,
        scope: Scope::Map,
        help: "cursor to the longer bump on the right (a flat-top: the longer ramp)",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Left), ch('h')],
        action: Action::MapLeft,
        scope: Scope::Map,
        help: "cursor to the shorter bump on the left",
        hint: None,
    },
    Binding {
        keys: &[key(KeyCode::Enter)],
        action: Action::TakeDesign,
        scope: Scope::Map,
        help: "take the design under the cursor into the bump inputs and show it in the simulation view",
        hint: Some("simulate it"),
    },
    Binding {
        keys: &[ch('s'), ch('y')],
        action: Action::SaveAndQuit,
        scope: Scope::Quit,
        help: "save and quit: apply the typed value, save the custom vehicle to its file",
        hint: Some("save and quit"),
    },
    Binding {
        keys: &[ch('d'), ctrl('c')],
        action: Action::QuitDiscarding,
        scope: Scope::Quit,
        help: "discard and quit: the unsaved edits are lost (Ctrl-C twice quits at once)",
        hint: Some("discard and quit"),
    },
    Binding {
        keys: &[key(KeyCode::Esc), ch('n')],
        action: Action::Close,
        scope: Scope::Quit,
        help: "cancel: stay in bumpsim",
        hint: Some("cancel"),
    },
    Binding {
        keys: &[ch('s'), ch('y')],
        action: Action::SaveFirst,
        scope: Scope::ReplaceCustom,
        help: "save the custom vehicle to its file first, then edit the copy",
        hint: Some("save it first"),
    },
    Binding {
        keys: &[ch('d')],
        action: Action::Discard,
        scope: Scope::ReplaceCustom,
        help: "discard its edits and edit the copy",
        hint: Some("discard it"),
    },
    Binding {
        keys: &[key(KeyCode::Esc), ch('n')],
        action: Action::Close,
        scope: Scope::ReplaceCustom,
        help: "cancel: the custom vehicle stays as it is",
        hint: Some("cancel"),
    },
    Binding {
        keys: &[key(KeyCode::Esc), ch('q'), ch('?')],
        action: Action::Close,
        scope: Scope::Help,
        help: "close the help",
        hint: Some("close"),
    },
    Binding {
        keys: &[key(KeyCode::Up), ch('k')],
        action: Action::Up,
        scope: Scope::Help,
        help: "scroll up",
        hint: Some("scroll"),
    },
    Binding {
        keys: &[key(KeyCode::Down), ch('j')],
        action: Action::Down,
        scope: Scope::Help,
        help: "scroll down",
        hint: None,
    },
];

impl Key {
    fn matches(&self, event: &KeyEvent) -> bool {
        let relevant = KeyModifiers::CONTROL | KeyModifiers::ALT | KeyModifiers::SHIFT;
        let mut held = event.modifiers & relevant;
        let mut wanted = self.modifiers;
        if let KeyCode::Char(_) = event.code {
            // An upper-case letter or a symbol already says whether Shift was held.
            held.remove(KeyModifiers::SHIFT);
            wanted.remove(KeyModifiers::SHIFT);
        }
        if event.code == KeyCode::BackTab {
            held.remove(KeyModifiers::SHIFT);
            wanted.remove(KeyModifiers::SHIFT);
        }
        event.code == self.code && held == wanted
    }

    /// How the key is written in hints and help.
    pub fn label(&self) -> String {
        let name = match self.code {
            KeyCode::Up => "↑".to_string(),
            KeyCode::Down => "↓".to_string(),
            KeyCode::Left => "←".to_string(),
            KeyCode::Right => "→".to_string(),
            KeyCode::Enter => "Enter".to_string(),
            KeyCode::Esc => "Esc".to_string(),
            KeyCode::Tab => "Tab".to_string(),
            KeyCode::BackTab => "Shift-Tab".to_string(),
            KeyCode::Char(' ') => "Space".to_string(),
            KeyCode::Char(c) => c.to_string(),
            other => format!("{other:?}"),
        };
        if self.modifiers.contains(KeyModifiers::CONTROL) {
            format!("Ctrl-{}", name.to_uppercase())
        } else if self.modifiers.contains(KeyModifiers::SHIFT) && self.code != KeyCode::BackTab {
            format!("Shift-{name}")
        } else {
            name
        }
    }
}

impl Binding {
    /// All keys of the binding, e.g. `↑/k`.
    pub fn keys_label(&self) -> String {
        let mut labels: Vec<String> = self.keys.iter().map(Key::label).collect();
        labels.dedup();
        labels.join("/")
    }
}

/// The binding a key triggers in the given scopes (searched in order), if any. Its scope says
/// which part of the app takes the action.
pub fn binding_for(event: &KeyEvent, scopes: &[Scope]) -> Option<&'static Binding> {
    scopes.iter().find_map(|&scope| {
        BINDINGS
            .iter()
            .filter(|b| b.scope == scope)
            .find(|b| b.keys.iter().any(|k| k.matches(event)))
    })
}

/// The action a key triggers in the given scopes (searched in order), if any.
pub fn action_for(event: &KeyEvent, scopes: &[Scope]) -> Option<Action> {
    binding_for(event, scopes).map(|b| b.action)
}

/// Footer hints for the given scopes: `(keys, hint)` pairs in table order. Bindings with the
/// same hint text in a row (↑ and ↓ share "select") are merged into one entry.
pub fn hints(scopes: &[Scope]) -> Vec<(String, &'static str)> {
    let mut out: Vec<(String, &'static str)> = Vec::new();
    for &scope in scopes {
        let mut previous_action: Option<Action> = None;
        for binding in BINDINGS.iter().filter(|b| b.scope == scope) {
            match binding.hint {
                Some(hint) => {
                    out.push((binding.keys_label(), hint));
                    previous_action = Some(binding.action);
                }
                // A hint-less binding right after a hinted one extends its keys (↑/k + ↓/j).
                None => {
                    if let (Some(_), Some(last)) = (previous_action, out.last_mut())
                        && is_pair(previous_action, binding.action)
                    {
                        last.0 = format!("{} {}", last.0, binding.keys_label());
                    }
                    previous_action = None;
                }
            }
        }
    }
    out
}

fn is_pair(first: Option<Action>, second: Action) -> bool {
    matches!(
        (first, second),
        (Some(Action::Up), Action::Down)
            | (Some(Action::Increase), Action::Decrease)
            | (Some(Action::IncreaseFine), Action::DecreaseFine)
            | (Some(Action::SmallerStep), Action::LargerStep)
            | (Some(Action::PreviousCase), Action::NextCase)
            | (Some(Action::TimeLater), Action::TimeEarlier)
            | (Some(Action::MapUp), Action::MapDown)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::crossterm::event::{KeyEventKind, KeyEventState};

    fn press(code: KeyCode, modifiers: KeyModifiers) -> KeyEvent {
        KeyEvent {
            code,
            modifiers,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        }
    }

    #[test]
    fn keys_map_to_actions_by_scope() {
        let k = press(KeyCode::Char('k'), KeyModifiers::NONE);
        assert_eq!(
            action_for(&k, &[Scope::Inputs, Scope::Global]),
            Some(Action::Up)
        );
        let plus = press(KeyCode::Char('+'), KeyModifiers::SHIFT);
        assert_eq!(
            action_for(&plus, &[Scope::Inputs, Scope::Global]),
            Some(Action::Increase)
        );
        let fine = press(KeyCode::Right, KeyModifiers::SHIFT);
        assert_eq!(
            action_for(&fine, &[Scope::Inputs]),
            Some(Action::IncreaseFine)
        );
        let upper_l = press(KeyCode::Char('L'), KeyModifiers::SHIFT);
        assert_eq!(
            action_for(&upper_l, &[Scope::Inputs]),
            Some(Action::IncreaseFine)
        );
        let back = press(KeyCode::BackTab, KeyModifiers::SHIFT);
        assert_eq!(
            action_for(&back, &[Scope::Global]),
            Some(Action::FocusPrevious)
        );
        let ctrl_c = press(KeyCode::Char('c'), KeyModifiers::CONTROL);
        assert_eq!(action_for(&ctrl_c, &[Scope::Global]), Some(Action::Quit));
        let plain_c = press(KeyCode::Char('c'), KeyModifiers::NONE);
        assert_eq!(
            action_for(&plain_c, &[Scope::Global]),
            Some(Action::MarkCategories)
        );
        let alt_c = press(KeyCode::Char('c'), KeyModifiers::ALT);
        assert_eq!(action_for(&alt_c, &[Scope::Global]), None);
        // q is text while typing: the editing scope has no binding for it.
        let q = press(KeyCode::Char('q'), KeyModifiers::NONE);
        assert_eq!(action_for(&q, &[Scope::Editing]), None);
    }

    #[test]
    fn every_action_reachable_from_a_scope_has_help_text() {
        for binding in BINDINGS {
            assert!(!binding.help.is_empty());
            assert!(!binding.keys.is_empty());
        }
    }

    #[test]
    fn the_design_view_and_its_map_have_their_keys() {
        let none = KeyModifiers::NONE;
        let five = press(KeyCode::Char('5'), none);
        assert_eq!(
            action_for(&five, &[Scope::Global]),
            Some(Action::ShowDesign)
        );
        let map = [Scope::Map, Scope::Design, Scope::Global];
        for (code, action) in [
            (KeyCode::Up, Action::MapUp),
            (KeyCode::Char('k'), Action::MapUp),
            (KeyCode::Down, Action::MapDown),
            (KeyCode::Char('j'), Action::MapDown),
            (KeyCode::Left, Action::MapLeft),
            (KeyCode::Char('h'), Action::MapLeft),
            (KeyCode::Right, Action::MapRight),
            (KeyCode::Char('l'), Action::MapRight),
            (KeyCode::Enter, Action::TakeDesign),
            (KeyCode::Char('m'), Action::NextMetric),
        ] {
            assert_eq!(
                action_for(&press(code, none), &map),
                Some(action),
                "{code:?}"
            );
        }
        // With the vehicle list focused the arrows stay the list's; the metric key works.
        let list = [Scope::Vehicles, Scope::Design, Scope::Global];
        assert_eq!(
            action_for(&press(KeyCode::Up, none), &list),
            Some(Action::Up)
        );
        assert_eq!(
            action_for(&press(KeyCode::Char('m'), none), &list),
            Some(Action::NextMetric)
        );
        // `m` means nothing outside the design view.
        assert_eq!(
            action_for(
                &press(KeyCode::Char('m'), none),
                &[Scope::Sweep, Scope::Global]
            ),
            None
        );
        assert_eq!(hints(&[Scope::Map])[0], ("↑/k ↓/j".to_string(), "cursor"));
    }

    #[test]
    fn footer_hints_merge_paired_keys() {
        let hints = hints(&[Scope::Inputs]);
        assert_eq!(hints[0], ("↑/k ↓/j".to_string(), "field"));
        assert_eq!(hints[1].1, "step");
        assert!(hints[1].0.starts_with("→/l/+/="), "{:?}", hints[1]);
    }
}
