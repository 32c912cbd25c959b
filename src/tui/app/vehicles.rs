//! The vehicle list: the paper's categories, the user's files and the custom vehicle (always
//! last), the selection, the vehicles marked for comparison and the directory files are read
//! from and saved to.

use std::path::PathBuf;

use crate::model::vehicle::Vehicle;
use crate::presets;
use crate::tui::app::{Effect, Notice, step_index};
use crate::tui::keys::Action;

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

/// The vehicle list and what is chosen in it.
#[derive(Debug)]
pub struct Vehicles {
    /// Built-in categories, user files, and the custom vehicle last.
    pub entries: Vec<VehicleEntry>,
    /// Index of the selected vehicle.
    pub selected: usize,
    /// Vehicles marked for comparison (parallel to `entries`).
    pub marked: Vec<bool>,
    /// Directory of user vehicle files; `None` disables reading and saving them.
    pub dir: Option<PathBuf>,
}

impl Vehicles {
    /// The built-in categories, the files of `dir` and a custom copy of category C, with C
    /// selected; a notice names the files that could not be read.
    pub fn load(dir: Option<PathBuf>) -> (Vehicles, Option<Notice>) {
        let mut entries: Vec<VehicleEntry> = presets::builtin_vehicles()
            .into_iter()
            .map(|vehicle| VehicleEntry {
                vehicle,
                origin: Origin::Builtin,
            })
            .collect();
        let mut notice = None;
        if let Some(dir) = &dir {
            let (files, problems) = presets::load_vehicle_dir(dir);
            entries.extend(files.into_iter().map(|(path, vehicle)| VehicleEntry {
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
        let default_index = entries
            .iter()
            .position(|e| e.vehicle.name == "C")
            .unwrap_or(0);
        let mut custom = entries[default_index].vehicle.clone();
        custom.name = "custom".into();
        custom.description = format!("editable copy of {}", entries[default_index].vehicle.name);
        entries.push(VehicleEntry {
            vehicle: custom,
            origin: Origin::Custom,
        });
        let marked = vec![false; entries.len()];
        let vehicles = Vehicles {
            entries,
            selected: default_index,
            marked,
            dir,
        };
        (vehicles, notice)
    }

    /// The selected vehicle.
    pub fn selected(&self) -> &Vehicle {
        &self.entries[self.selected].vehicle
    }

    fn custom_index(&self) -> usize {
        self.entries.len() - 1
    }

    /// The custom vehicle, which the form edits.
    pub fn custom_mut(&mut self) -> &mut Vehicle {
        let custom = self.custom_index();
        &mut self.entries[custom].vehicle
    }

    /// Indices of the vehicles on screen: the marked ones in list order, the selected last.
    pub fn displayed(&self) -> Vec<usize> {
        let mut indices: Vec<usize> = (0..self.entries.len())
            .filter(|&i| self.marked[i] && i != self.selected)
            .collect();
        indices.push(self.selected);
        indices
    }

    /// Where a vehicle is in the list (the list's length if it is in none), which gives it its
    /// colour on the charts whichever others are marked.
    pub fn colour_index(&self, vehicle: &Vehicle) -> usize {
        self.entries
            .iter()
            .position(|e| e.vehicle == *vehicle)
            .unwrap_or(self.entries.len())
    }

    /// Applies an action of the vehicle list's scope.
    pub fn handle(&mut self, action: Action) -> Effect {
        match action {
            Action::Up | Action::Down => {
                self.selected =
                    step_index(self.selected, self.entries.len(), action == Action::Down);
                Effect::RECOMPUTE
            }
            Action::ToggleMark => {
                self.marked[self.selected] = !self.marked[self.selected];
                Effect::RECOMPUTE
            }
            _ => Effect::NONE,
        }
    }

    /// Marks every built-in category, or unmarks them when all are marked.
    pub fn mark_categories(&mut self) -> Effect {
        let categories: Vec<usize> = (0..self.entries.len())
            .filter(|&i| self.entries[i].origin == Origin::Builtin)
            .collect();
        let all = categories.iter().all(|&i| self.marked[i]);
        for i in categories {
            self.marked[i] = !all;
        }
        Effect::RECOMPUTE
    }

    /// Selects the custom vehicle, made a copy of the selected one first (unless the custom
    /// one is selected already), for the form to edit.
    pub fn select_custom_copy(&mut self) {
        let custom = self.custom_index();
        if self.selected != custom {
            let source = &self.entries[self.selected].vehicle;
            let mut copy = source.clone();
            copy.name = format!("{}-custom", source.name);
            copy.description = format!("{}, edited", source.description);
            self.entries[custom].vehicle = copy;
            self.selected = custom;
        }
    }

    /// Switches a selected built-in category to the built-in `name` (a user's own vehicle
    /// stays selected: it may be a variant of it).
    pub fn select_builtin(&mut self, name: &str) {
        let entry = &self.entries[self.selected];
        if entry.origin == Origin::Builtin
            && entry.vehicle.name != name
            && let Some(i) = self
                .entries
                .iter()
                .position(|e| e.origin == Origin::Builtin && e.vehicle.name == name)
        {
            self.selected = i;
        }
    }

    /// Lists a vehicle just written to `path`: in place of the entry of that file, or as a new
    /// one before the custom vehicle, which stays selected.
    pub fn add_saved(&mut self, path: PathBuf, vehicle: Vehicle) {
        let entry = VehicleEntry {
            vehicle,
            origin: Origin::File(path),
        };
        match self.entries.iter().position(|e| e.origin == entry.origin) {
            Some(i) => self.entries[i] = entry,
            None => {
                let at = self.custom_index();
                self.entries.insert(at, entry);
                self.marked.insert(at, false);
                self.selected = self.custom_index();
            }
        }
    }
}
