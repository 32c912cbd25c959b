//! The terminal app's last state, kept between runs: the scenario (vehicle, bump, speed, model
//! options), the custom vehicle, the vehicles marked for comparison, and the view. It is
//! written on quit to `session.toml` in the platform's state directory
//! (`~/.local/state/bumpsim/session.toml` on Linux; `BUMPSIM_STATE_DIR` names another
//! directory) with the same atomic save as every other file, and read on start unless the app
//! is started with `--fresh`.
//!
//! The file is plain TOML that a user may read; a file that cannot be read or is not a
//! session of this version is reported in the status line and ignored, and a value in it that
//! no longer fits (a vehicle file since deleted, a speed out of range) is dropped with a
//! notice, the rest restored.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::files::{IfExists, Saved};
use crate::model::vehicle::Vehicle;

/// The environment variable that names the directory of the session file instead of the
/// platform's state directory.
pub const STATE_DIR_ENV: &str = "BUMPSIM_STATE_DIR";

/// The session file's name in its directory.
pub const FILE_NAME: &str = "session.toml";

/// The version written; another one is ignored (with a notice).
pub const VERSION: u32 = 1;

/// The directory of the session file: [`STATE_DIR_ENV`], else `bumpsim` in the platform's
/// state directory (or, where there is none, its local data directory).
pub fn default_dir() -> Option<PathBuf> {
    match std::env::var_os(STATE_DIR_ENV) {
        Some(dir) if !dir.is_empty() => Some(PathBuf::from(dir)),
        _ => dirs::state_dir()
            .or_else(dirs::data_local_dir)
            .map(|dir| dir.join("bumpsim")),
    }
}

/// A vehicle of the list, as the session names it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VehicleRef {
    /// One of the paper's categories, by name.
    Category(String),
    /// A vehicle file, by path.
    File(PathBuf),
    /// The custom vehicle (the form's working copy).
    Custom,
}

/// The bump, speed and model options.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioState {
    /// The preset the bump came from, while it is unedited.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// The bump's shape (`circular`, `flat-top`, `profile`, …).
    pub shape: String,
    /// The shape's inputs by key (`length_m = 4.0`, `ramp_shape = "linear"`, `file = "…"`).
    pub inputs: toml::Table,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// The paper's discretization of a circular bump instead of the exact arc.
    pub paper_profile: bool,
    /// Segments per half of the paper profile.
    pub points: u32,
    /// The rolling rigid tyre instead of a point contact.
    pub enveloping: bool,
    /// `linear` or `unilateral`.
    pub tyre_contact: String,
}

/// What is on screen besides the scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViewState {
    /// The tab: `simulation`, `sweep`, `sensitivity`, `validation` or `design`.
    pub tab: String,
    /// The pane with focus: `vehicles`, `inputs` or `map` (the design view's).
    pub focus: String,
    /// The selected row of the inputs pane, by label (`speed`, `height`, …).
    pub field: String,
    /// Tyre loads instead of compressions on the simulation view.
    pub show_loads: bool,
    /// The swept input: `speed`, `height` or `length`.
    pub sweep: String,
    /// The peak of the sweep and sensitivity views (`vertical_acceleration`, `pitch`, …).
    pub peak: String,
    /// The sensitivity step (a fraction: 0.1 is 10 %).
    pub sensitivity_step: f64,
    /// The selected case of the validation view (from 0).
    pub validation_case: usize,
    /// The low-pass of the validation view (Hz); none when off.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub validation_lowpass_hz: Option<f64>,
}

/// Everything a session keeps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Session {
    /// [`VERSION`].
    pub version: u32,
    /// The selected vehicle.
    pub selected: VehicleRef,
    /// The vehicles marked for comparison.
    pub marked: Vec<VehicleRef>,
    /// The custom vehicle has edits that are in no file.
    pub custom_unsaved: bool,
    /// The bump, speed and model options.
    pub scenario: ScenarioState,
    /// The view.
    pub view: ViewState,
    /// The custom vehicle (the form's working copy), in the vehicle-file format.
    pub custom: Vehicle,
}

impl Session {
    /// The session as the file holds it.
    pub fn to_toml(&self) -> String {
        let mut text = String::from(
            "# bumpsim: the terminal app's last session, written on quit and restored on start\n\
             # (start with `bumpsim --fresh` to ignore it).\n",
        );
        text.push_str(&toml::to_string(self).expect("a session is plain data"));
        text
    }

    /// Parses the text of a session file; `path` names it in messages.
    pub fn parse(text: &str, path: &Path) -> Result<Session> {
        let session: Session =
            toml::from_str(text).map_err(|e| crate::presets::toml_error(text, path, &e))?;
        if session.version != VERSION {
            return Err(Error::File {
                path: path.to_path_buf(),
                line: crate::presets::line_of_key(text, "version"),
                message: format!(
                    "version {} is not the version {VERSION} this bumpsim writes",
                    session.version
                ),
            });
        }
        Ok(session)
    }
}

/// Reads the session file in `dir`: `Ok(None)` when there is none, an error (naming the file)
/// when it cannot be read or parsed.
pub fn load(dir: &Path) -> Result<Option<Session>> {
    let path = dir.join(FILE_NAME);
    if std::fs::symlink_metadata(&path).is_err() {
        return Ok(None);
    }
    let text = crate::files::read_text(&path, "session file")?;
    Session::parse(&text, &path).map(Some)
}

/// Writes the session file into `dir` atomically (the old file or the new one, never half).
pub fn save(dir: &Path, session: &Session) -> Result<PathBuf> {
    match crate::files::save(dir, FILE_NAME, &session.to_toml(), IfExists::Replace)? {
        Saved::Written(path) | Saved::Exists(path) => Ok(path),
    }
}
