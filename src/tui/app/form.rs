//! The vehicle form: every parameter of the custom vehicle, edited in place, and saving it as a
//! file, which asks before it replaces one.

use std::path::PathBuf;

use ratatui::crossterm::event::KeyEvent;

use crate::files::{IfExists, Saved};
use crate::model::vehicle::{PARAMETERS, Vehicle};
use crate::presets;
use crate::tui::app::editor::{Editor, Typed};
use crate::tui::app::vehicles::Vehicles;
use crate::tui::app::{Effect, Notice, step_index};
use crate::tui::keys::Action;
use crate::units;

/// A save that would replace an existing file, waiting for the user's answer (shown in the
/// vehicle form).
#[derive(Debug, Clone, PartialEq)]
pub struct OverwritePrompt {
    /// The file that exists.
    pub path: PathBuf,
    /// A vehicle name whose file is free, offered instead (`C-custom-2`), with that file's name.
    pub alternative: Option<(String, String)>,
}

/// The vehicle form: the selected row (0 name, 1 description, then every parameter), the
/// row's value being typed, and a save waiting for "overwrite, rename or cancel".
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Form {
    /// Selected row.
    pub row: usize,
    /// The selected row's value being typed, if any.
    pub editor: Option<Editor>,
    /// A save that would replace a file, waiting for an answer.
    pub prompt: Option<OverwritePrompt>,
}

impl Form {
    /// Rows before the numeric parameters.
    pub const TEXT_ROWS: usize = 2;
    /// Number of rows.
    pub const ROWS: usize = Self::TEXT_ROWS + PARAMETERS.len();

    /// Applies an action of the form's scope (or, while a save asks, of the overwrite scope)
    /// to the custom vehicle in `vehicles`.
    pub fn handle(&mut self, action: Action, vehicles: &mut Vehicles) -> Effect {
        if let Some(prompt) = self.prompt.take() {
            return self.answer(action, prompt, vehicles);
        }
        match action {
            Action::Close => Effect::CLOSE,
            Action::Up | Action::Down => {
                self.row = step_index(self.row, Form::ROWS, action == Action::Down);
                Effect::NONE
            }
            Action::Edit => {
                self.editor = Some(Editor::new(row_text(vehicles.selected(), self.row)));
                Effect::NONE
            }
            Action::Save => self.save(vehicles, IfExists::Keep),
            Action::ResetField => reset_row(vehicles, self.row),
            _ => Effect::NONE,
        }
    }

    /// Takes a key while a row's value is typed; Enter sets it on the custom vehicle if it is
    /// valid, else the editor stays open and says why.
    pub fn type_key(&mut self, key: KeyEvent, vehicles: &mut Vehicles) -> Effect {
        let Some(editor) = self.editor.as_mut() else {
            return Effect::NONE;
        };
        match editor.key(key) {
            Typed::Text => Effect::NONE,
            Typed::Cancel => {
                self.editor = None;
                Effect::NONE
            }
            Typed::Apply => match set_row(vehicles.custom_mut(), self.row, &editor.text) {
                Ok(()) => {
                    self.editor = None;
                    Effect::RECOMPUTE
                }
                Err(message) => {
                    editor.error = Some(message);
                    Effect::NONE
                }
            },
        }
    }

    /// The answer to "this file exists": replace it, save under the free name, or leave it.
    fn answer(
        &mut self,
        action: Action,
        prompt: OverwritePrompt,
        vehicles: &mut Vehicles,
    ) -> Effect {
        match action {
            Action::Overwrite => self.save(vehicles, IfExists::Replace),
            Action::SaveRenamed => match prompt.alternative {
                Some((name, _)) => {
                    vehicles.custom_mut().name = name;
                    Effect {
                        recompute: true,
                        ..self.save(vehicles, IfExists::Keep)
                    }
                }
                None => {
                    self.prompt = Some(prompt);
                    Effect::NONE
                }
            },
            Action::Close => Effect::notice(Notice {
                text: format!("not saved: {} is kept as it was", file_name(&prompt.path)),
                is_error: false,
            }),
            _ => {
                self.prompt = Some(prompt);
                Effect::NONE
            }
        }
    }

    /// Saves the custom vehicle into the vehicles directory. An existing file is replaced only
    /// with [`IfExists::Replace`]; otherwise the form asks ([`OverwritePrompt`]).
    fn save(&mut self, vehicles: &mut Vehicles, if_exists: IfExists) -> Effect {
        let Some(dir) = vehicles.dir.clone() else {
            return Effect::notice(Notice {
                text: "no vehicles directory to save to; start bumpsim with --vehicles-dir DIR"
                    .into(),
                is_error: true,
            });
        };
        let vehicle = vehicles.selected().clone();
        match presets::save_vehicle_file(&dir, &vehicle, if_exists) {
            Ok(Saved::Exists(path)) => {
                let alternative = presets::unused_vehicle_name(&dir, &vehicle).map(|name| {
                    let mut renamed = vehicle.clone();
                    renamed.name = name.clone();
                    (name, presets::vehicle_file_name(&renamed))
                });
                self.prompt = Some(OverwritePrompt { path, alternative });
                Effect::NONE
            }
            Ok(Saved::Written(path)) => {
                let text = format!("saved {}", path.display());
                vehicles.add_saved(path, vehicle);
                Effect::notice(Notice {
                    text,
                    is_error: false,
                })
            }
            Err(error) => Effect::notice(Notice {
                text: error.to_string(),
                is_error: true,
            }),
        }
    }
}

/// Sets a row of the custom vehicle back to the vehicle it was copied from (or last saved as).
fn reset_row(vehicles: &mut Vehicles, row: usize) -> Effect {
    let Some(baseline) = vehicles.custom_baseline.clone() else {
        return Effect::notice(Notice {
            text: "nothing to reset to: the custom vehicle was restored with unsaved edits".into(),
            is_error: true,
        });
    };
    match set_row(vehicles.custom_mut(), row, &row_text(&baseline, row)) {
        Ok(()) => Effect::RECOMPUTE,
        Err(message) => Effect::notice(Notice {
            text: message,
            is_error: true,
        }),
    }
}

/// The value of a form row as text to edit.
pub fn row_text(vehicle: &Vehicle, row: usize) -> String {
    match row {
        0 => vehicle.name.clone(),
        1 => vehicle.description.clone(),
        _ => crate::format::trim_float((PARAMETERS[row - Form::TEXT_ROWS].get)(vehicle)),
    }
}

/// Sets a form row of `vehicle` from typed text, or says why it cannot be.
fn set_row(vehicle: &mut Vehicle, row: usize, text: &str) -> Result<(), String> {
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

/// The last component of a path, for messages.
pub fn file_name(path: &std::path::Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}
