//! Quitting without losing what was typed: `q` and Ctrl-C ask first when a typed value is not
//! applied or the custom vehicle has edits that are in no file, and the prompt saves them,
//! lets them go, or stays.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use crate::tui::app::{App, Effect, Form, Notice, Overlay};
use crate::tui::keys::Action;

/// "Quit with unsaved edits?", waiting for an answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct QuitPrompt {
    /// What quitting now would lose, one line each.
    pub unsaved: Vec<String>,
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
            self.quit = Some(QuitPrompt { unsaved });
        }
    }

    /// The answer to the quit prompt.
    pub(super) fn answer_quit(&mut self, action: Action) -> Effect {
        match action {
            Action::SaveAndQuit => {
                self.quit = None;
                self.save_and_quit()
            }
            Action::QuitDiscarding => {
                self.should_quit = true;
                Effect::NONE
            }
            Action::Close => {
                self.quit = None;
                Effect::NONE
            }
            _ => Effect::NONE,
        }
    }

    /// Applies the typed values and saves the custom vehicle, then quits; anything refused (a
    /// value out of range, a file that exists, no directory to save to) keeps the app open
    /// and says why.
    fn save_and_quit(&mut self) -> Effect {
        let enter = KeyEvent::new(KeyCode::Enter, KeyModifiers::NONE);
        if self.inputs.editor.as_ref().is_some_and(|e| e.changed()) {
            let _ = self.inputs.type_key(enter, self.vehicles.selected());
            if self.inputs.editor.is_some() {
                return not_quit("the value typed is refused (the inputs pane says why)");
            }
        }
        if let Some(Overlay::Form(form)) = &mut self.overlay
            && form.editor.as_ref().is_some_and(|e| e.changed())
        {
            let _ = form.type_key(enter, &mut self.vehicles);
            if form.editor.is_some() {
                return not_quit("the value typed is refused (the form says why)");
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
                return not_quit("its file exists; answer the form, then quit again");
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
                return not_quit(&format!("the custom vehicle is not saved: {why}"));
            }
        }
        self.should_quit = true;
        Effect::NONE
    }
}

fn not_quit(why: &str) -> Effect {
    Effect::notice(Notice {
        text: format!("not quit: {why}"),
        is_error: true,
    })
}
