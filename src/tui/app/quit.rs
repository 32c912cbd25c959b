//! Never losing what was typed: `q` and Ctrl-C ask first when a typed value is not applied or
//! the custom vehicle has edits that are in no file, and `e` on another vehicle asks before it
//! replaces a custom vehicle with unsaved edits; the prompt saves them, lets them go, or stays.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use crate::tui::app::{App, Effect, Form, Notice, Overlay};
use crate::tui::keys::{Action, Scope};

/// "Quit with unsaved edits?" (or "replace the edited custom vehicle?"), waiting for an answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct QuitPrompt {
    /// What would be lost, one line each.
    pub unsaved: Vec<String>,
    /// What the answer goes on to do.
    pub then: Then,
}

/// What the prompt goes on to do once the edits are saved or let go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Then {
    /// Quit.
    Quit,
    /// Copy the selected vehicle into the custom one and open the form on it (`e`).
    EditVehicle,
}

impl QuitPrompt {
    /// The scope of the keys that answer it.
    pub fn scope(&self) -> Scope {
        match self.then {
            Then::Quit => Scope::Quit,
            Then::EditVehicle => Scope::ReplaceCustom,
        }
    }

    /// The prompt's title.
    pub fn title(&self) -> &'static str {
        match self.then {
            Then::Quit => "Quit with unsaved edits?",
            Then::EditVehicle => "Replace the edited custom vehicle?",
        }
    }
}

impl App {
    /// What quitting now would lose, in words (nothing: quit at once).
    pub fn unsaved(&self) -> Vec<String> {
        let mut unsaved = Vec::new();
        if let Some(editor) = self.inputs.editor.as_ref().filter(|e| e.changed()) {
            unsaved.push(format!(
                "the {} typed, `{}`, is not applied",
                self.inputs.field.label(),
                crate::format::printable(&editor.text)
            ));
        }
        if let Some(editor) = self
            .form()
            .and_then(|form| form.editor.as_ref())
            .filter(|e| e.changed())
        {
            unsaved.push(format!(
                "the value typed in the vehicle form, `{}`, is not applied",
                crate::format::printable(&editor.text)
            ));
        }
        if self.vehicles.custom_unsaved() {
            let custom = &self.vehicles.entries[self.vehicles.custom()].vehicle;
            unsaved.push(format!(
                "the custom vehicle {} has edits that are in no file",
                crate::format::printable(&custom.name)
            ));
        }
        unsaved
    }

    /// `q` or Ctrl-C: quits at once when nothing would be lost, else asks; asked already
    /// (Ctrl-C twice), quits.
    pub(super) fn request_quit(&mut self) {
        if self.quit.is_some() {
            self.should_quit = true;
            return;
        }
        let unsaved = self.unsaved();
        if unsaved.is_empty() {
            self.should_quit = true;
        } else {
            self.quit = Some(QuitPrompt {
                unsaved,
                then: Then::Quit,
            });
        }
    }

    /// `e`: opens the form on a copy of the selected vehicle, asking first when that would
    /// replace a custom vehicle with unsaved edits.
    pub(super) fn request_edit_vehicle(&mut self) -> Effect {
        let custom = self.vehicles.custom();
        if self.vehicles.selected != custom && self.vehicles.custom_unsaved() {
            let name = &self.vehicles.entries[custom].vehicle.name;
            self.quit = Some(QuitPrompt {
                unsaved: vec![format!(
                    "the custom vehicle {} has edits that are in no file; a copy of {} would replace it",
                    crate::format::printable(name),
                    crate::format::printable(&self.vehicle().name)
                )],
                then: Then::EditVehicle,
            });
            return Effect::NONE;
        }
        self.edit_vehicle()
    }

    /// Copies the selected vehicle into the custom one and opens the form on it.
    fn edit_vehicle(&mut self) -> Effect {
        self.vehicles.select_custom_copy();
        self.overlay = Some(Overlay::Form(Form::default()));
        Effect::RECOMPUTE
    }

    /// The answer to the prompt.
    pub(super) fn answer_quit(&mut self, action: Action) -> Effect {
        let Some(prompt) = self.quit.take() else {
            return Effect::NONE;
        };
        let go_on = |app: &mut App| match prompt.then {
            Then::Quit => {
                app.should_quit = true;
                Effect::NONE
            }
            Then::EditVehicle => app.edit_vehicle(),
        };
        match action {
            Action::SaveAndQuit | Action::SaveFirst => match self.save_unsaved(prompt.then) {
                Ok(()) => go_on(self),
                Err(refused) => refused,
            },
            Action::QuitDiscarding | Action::Discard => go_on(self),
            Action::Close => Effect::NONE,
            _ => {
                self.quit = Some(prompt);
                Effect::NONE
            }
        }
    }

    /// Applies the typed values and saves the custom vehicle; anything refused (a value out of
    /// range, a file that exists, no directory to save to) is an effect that says why, and
    /// nothing goes on.
    fn save_unsaved(&mut self, then: Then) -> Result<(), Effect> {
        let not = |why: &str| not_done(then, why);
        let enter = KeyEvent::new(KeyCode::Enter, KeyModifiers::NONE);
        if self.inputs.editor.as_ref().is_some_and(|e| e.changed()) {
            let _ = self.inputs.type_key(enter, self.vehicles.selected());
            if self.inputs.editor.is_some() {
                return Err(not("the value typed is refused (the inputs pane says why)"));
            }
        }
        if let Some(Overlay::Form(form)) = &mut self.overlay
            && form.editor.as_ref().is_some_and(|e| e.changed())
        {
            let _ = form.type_key(enter, &mut self.vehicles);
            if form.editor.is_some() {
                return Err(not("the value typed is refused (the form says why)"));
            }
        }
        if self.vehicles.custom_unsaved() {
            // The form saves the selected vehicle: the custom one, for the time of the save.
            let previous = self.vehicles.selected;
            let custom = self.vehicles.custom();
            self.vehicles.selected = custom;
            let (mut form, opened) = match self.overlay.take() {
                Some(Overlay::Form(form)) => (form, false),
                other => {
                    self.overlay = other;
                    (Form::default(), true)
                }
            };
            let effect = form.handle(Action::Save, &mut self.vehicles);
            if form.prompt.is_some() {
                // The file exists: the form asks overwrite, save as new or cancel.
                self.overlay = Some(Overlay::Form(form));
                return Err(not("its file exists; answer the form, then try again"));
            }
            // A new file is listed before the custom vehicle, which moves down by one.
            self.vehicles.selected = if previous == custom {
                self.vehicles.custom()
            } else {
                previous
            };
            if !opened {
                self.overlay = Some(Overlay::Form(form));
            }
            if self.vehicles.custom_unsaved() {
                let why = effect
                    .notice
                    .map_or_else(|| "it could not be saved".to_string(), |n| n.text);
                return Err(not(&format!("the custom vehicle is not saved: {why}")));
            }
        }
        Ok(())
    }
}

fn not_done(then: Then, why: &str) -> Effect {
    let what = match then {
        Then::Quit => "not quit",
        Then::EditVehicle => "not replaced",
    };
    Effect::notice(Notice {
        text: format!("{what}: {why}"),
        is_error: true,
    })
}
