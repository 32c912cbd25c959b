//! The vehicle list: the paper's categories, the user's files and the custom vehicle (always
//! last), the selection, the vehicles marked for comparison and the directory files are read
//! from and saved to.

use std::path::PathBuf;

use crate::model::vehicle::Vehicle;
use crate::presets;
use crate::tui::app::{Effect, Notice, step_index};
use crate::tui::keys::Action;
use crate::tui::session::VehicleRef;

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
    /// The custom vehicle as it was last copied, saved or restored: it has unsaved edits when
    /// it differs from this (`None`: edits that are in no file, restored from a session).
    pub custom_baseline: Option<Vehicle>,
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
        let custom_baseline = entries.last().map(|e| e.vehicle.clone());
        let vehicles = Vehicles {
            entries,
            selected: default_index,
            marked,
            dir,
            custom_baseline,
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

    /// Lists the fleet presets (bus, emergency vehicles, van, pick-up) after the categories,
    /// once: the full vehicle adds them (`M`, `B`). Selection and marks stay on their vehicles.
    pub fn add_fleet(&mut self) {
        let fleet = presets::fleet_vehicles();
        if self
            .entries
            .iter()
            .any(|e| e.origin == Origin::Builtin && fleet.iter().any(|f| f.name == e.vehicle.name))
        {
            return;
        }
        let at = self
            .entries
            .iter()
            .take_while(|e| e.origin == Origin::Builtin)
            .count();
        let n = fleet.len();
        for (k, vehicle) in fleet.into_iter().enumerate() {
            self.entries.insert(
                at + k,
                VehicleEntry {
                    vehicle,
                    origin: Origin::Builtin,
                },
            );
            self.marked.insert(at + k, false);
        }
        if self.selected >= at {
            self.selected += n;
        }
    }

    /// Marks every built-in category, or unmarks them when all are marked.
    pub fn mark_categories(&mut self) -> Effect {
        let names = presets::builtin_names();
        let categories: Vec<usize> = (0..self.entries.len())
            .filter(|&i| {
                self.entries[i].origin == Origin::Builtin
                    && names.contains(&self.entries[i].vehicle.name.as_str())
            })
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
            self.custom_baseline = Some(copy.clone());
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
        if self.entries[self.custom_index()].vehicle == vehicle {
            self.custom_baseline = Some(vehicle.clone());
        }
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

/// Naming and finding entries across runs (the session, the configuration), and the custom
/// vehicle's unsaved edits.
impl Vehicles {
    /// The index of the custom vehicle (always the last entry).
    pub fn custom(&self) -> usize {
        self.custom_index()
    }

    /// Whether the custom vehicle has edits that are in no file.
    pub fn custom_unsaved(&self) -> bool {
        self.custom_baseline.as_ref() != Some(&self.entries[self.custom_index()].vehicle)
    }

    /// A vehicle's name in the list. The custom vehicle is marked `(edited)` while it has
    /// unsaved edits, and `(copy)` when another entry has its name (the file it was just saved
    /// to), so that the working copy never reads like a file.
    pub fn display_name(&self, index: usize) -> String {
        let entry = &self.entries[index];
        let name = &entry.vehicle.name;
        if entry.origin != Origin::Custom {
            return name.clone();
        }
        if self.custom_unsaved() {
            format!("{name} (edited)")
        } else if self
            .entries
            .iter()
            .any(|e| e.origin != Origin::Custom && e.vehicle.name == *name)
        {
            format!("{name} (copy)")
        } else {
            name.clone()
        }
    }

    /// How a session names the entry at `index`.
    pub fn reference(&self, index: usize) -> VehicleRef {
        let entry = &self.entries[index];
        match &entry.origin {
            Origin::Builtin => VehicleRef::Category(entry.vehicle.name.clone()),
            Origin::File(path) => VehicleRef::File(path.clone()),
            Origin::Custom => VehicleRef::Custom,
        }
    }

    /// The entry a session's reference names, if it is in the list.
    pub fn find(&self, reference: &VehicleRef) -> Option<usize> {
        self.entries
            .iter()
            .position(|entry| match (reference, &entry.origin) {
                (VehicleRef::Category(name), Origin::Builtin) => entry.vehicle.name == *name,
                (VehicleRef::File(path), Origin::File(own)) => path == own,
                (VehicleRef::Custom, Origin::Custom) => true,
                _ => false,
            })
    }

    /// The entry of a vehicle file, listed before the custom vehicle if it is not yet (a file
    /// outside the vehicles directory, named in the configuration).
    pub fn file_entry(&mut self, path: PathBuf, vehicle: Vehicle) -> usize {
        if let Some(i) = self.find(&VehicleRef::File(path.clone())) {
            return i;
        }
        let at = self.custom_index();
        let selected_custom = self.selected == at;
        self.entries.insert(
            at,
            VehicleEntry {
                vehicle,
                origin: Origin::File(path),
            },
        );
        self.marked.insert(at, false);
        if selected_custom || self.selected > at {
            self.selected += 1;
        }
        at
    }
}
