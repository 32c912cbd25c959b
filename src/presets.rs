//! Vehicle files: the built-in categories (embedded in the binary, so bumpsim works from any
//! directory) and user files in the same TOML format. Bump files are in [`crate::bumps`].

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::files::{self, IfExists, Saved};
use crate::model::studies::validation::ValidationTable;
use crate::model::vehicle::Vehicle;

/// The paper's categories (Table 1), in its order, with the text of their files.
pub const BUILTIN_VEHICLES: &[(&str, &str)] = &[
    ("A", include_str!("../presets/vehicles/A.toml")),
    ("C", include_str!("../presets/vehicles/C.toml")),
    ("D", include_str!("../presets/vehicles/D.toml")),
    ("E", include_str!("../presets/vehicles/E.toml")),
];

/// The fleet beyond the paper's categories, for the full-vehicle model (`--model full`) and
/// the half-car alike: each file names its sources and marks its estimates.
pub const FLEET_VEHICLES: &[(&str, &str)] = &[
    (
        "city-bus",
        include_str!("../presets/vehicles/city-bus.toml"),
    ),
    (
        "ambulance",
        include_str!("../presets/vehicles/ambulance.toml"),
    ),
    (
        "fire-engine",
        include_str!("../presets/vehicles/fire-engine.toml"),
    ),
    (
        "delivery-van",
        include_str!("../presets/vehicles/delivery-van.toml"),
    ),
    ("pickup", include_str!("../presets/vehicles/pickup.toml")),
];

/// Names of the fleet presets.
pub fn fleet_names() -> Vec<&'static str> {
    FLEET_VEHICLES.iter().map(|&(name, _)| name).collect()
}

/// Every fleet preset, parsed.
pub fn fleet_vehicles() -> Vec<Vehicle> {
    FLEET_VEHICLES
        .iter()
        .map(|&(name, text)| {
            parse_vehicle(text, &builtin_path(name)).expect("built-in vehicle files are tested")
        })
        .collect()
}

/// Names of the built-in categories.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN_VEHICLES.iter().map(|&(name, _)| name).collect()
}

/// Every built-in vehicle, parsed.
pub fn builtin_vehicles() -> Vec<Vehicle> {
    BUILTIN_VEHICLES
        .iter()
        .map(|&(name, text)| {
            parse_vehicle(text, &builtin_path(name)).expect("built-in vehicle files are tested")
        })
        .collect()
}

fn builtin_path(name: &str) -> PathBuf {
    PathBuf::from(format!("presets/vehicles/{name}.toml"))
}

/// A built-in category or fleet preset by name (case-insensitive).
pub fn vehicle(name: &str) -> Result<Vehicle> {
    BUILTIN_VEHICLES
        .iter()
        .chain(FLEET_VEHICLES)
        .find(|(n, _)| n.eq_ignore_ascii_case(name))
        .map(|&(n, text)| parse_vehicle(text, &builtin_path(n)))
        .unwrap_or_else(|| {
            Err(Error::input(
                "vehicle",
                format!(
                    "unknown category `{name}`; use one of {}, a fleet preset ({}) or a path to a vehicle .toml file",
                    builtin_names().join(", "),
                    fleet_names().join(", ")
                ),
            ))
        })
}

/// A category name or a path to a vehicle file. A value that names an existing file, or
/// looks like a path (has a separator or ends in `.toml`), is read as a file.
pub fn resolve_vehicle(spec: &str) -> Result<Vehicle> {
    let path = Path::new(spec);
    let looks_like_path = spec.contains(std::path::MAIN_SEPARATOR)
        || spec.contains('/')
        || path.extension().is_some_and(|e| e == "toml");
    if looks_like_path || (path.is_file() && !is_builtin(spec)) {
        load_vehicle_file(path)
    } else {
        vehicle(spec)
    }
}

/// [`resolve_vehicle`], and then a vehicle saved in `dir` (the vehicles directory the terminal
/// UI saves to) by its name or its file's stem, for a `spec` that is neither a category nor a
/// file. A name that matches nothing is an error that lists what the directory holds.
pub fn resolve_vehicle_in(spec: &str, dir: Option<&Path>) -> Result<Vehicle> {
    let path = Path::new(spec);
    let looks_like_path = spec.contains(std::path::MAIN_SEPARATOR)
        || spec.contains('/')
        || path.extension().is_some_and(|e| e == "toml");
    let Some(dir) = dir else {
        return resolve_vehicle(spec);
    };
    if looks_like_path || is_builtin(spec) || path.is_file() {
        return resolve_vehicle(spec);
    }
    let (saved, _) = load_vehicle_dir(dir);
    let by_stem = |p: &PathBuf| p.file_stem().is_some_and(|s| s.to_string_lossy() == spec);
    // The exact name first, then the file name, then the name in any case.
    let found = saved
        .iter()
        .find(|(_, v)| v.name == spec)
        .or_else(|| saved.iter().find(|(p, _)| by_stem(p)))
        .or_else(|| {
            saved
                .iter()
                .find(|(_, v)| v.name.eq_ignore_ascii_case(spec))
        });
    if let Some((_, vehicle)) = found {
        return Ok(vehicle.clone());
    }
    let names: Vec<&str> = saved.iter().map(|(_, v)| v.name.as_str()).collect();
    let held = if names.is_empty() {
        "holds no vehicle files".to_string()
    } else {
        format!("holds {}", names.join(", "))
    };
    Err(Error::input(
        "vehicle",
        format!(
            "unknown vehicle `{spec}`: not a category ({}), not a file, and the vehicles directory {} {held}",
            builtin_names().join(", "),
            dir.display()
        ),
    ))
}

/// A vehicle named in a file (`vehicle = "..."` of a validation file): a category, or a path
/// read relative to the directory of `file` when it is relative.
pub fn resolve_table_vehicle(spec: &str, file: &Path) -> Result<Vehicle> {
    let path = Path::new(spec);
    let looks_like_path = spec.contains(std::path::MAIN_SEPARATOR)
        || spec.contains('/')
        || path.extension().is_some_and(|e| e == "toml");
    if looks_like_path && path.is_relative() {
        let beside = file.parent().unwrap_or(Path::new("")).join(path);
        return load_vehicle_file(&beside);
    }
    resolve_vehicle(spec)
}

fn is_builtin(name: &str) -> bool {
    BUILTIN_VEHICLES
        .iter()
        .chain(FLEET_VEHICLES)
        .any(|(n, _)| n.eq_ignore_ascii_case(name))
}

/// Reads and checks a vehicle file (a regular file of at most [`files::MAX_FILE_BYTES`]).
pub fn load_vehicle_file(path: &Path) -> Result<Vehicle> {
    let text = files::read_text(path, "vehicle file")?;
    parse_vehicle(&text, path)
}

/// Parses and checks the text of a vehicle file; `path` is only used in messages.
///
/// Every key of the format is required and unknown keys are rejected, so a typo cannot
/// silently leave a parameter at some other value.
pub fn parse_vehicle(text: &str, path: &Path) -> Result<Vehicle> {
    let vehicle: Vehicle = match lengths_with_units(text, path)? {
        // Lengths written with a unit (`wheelbase_m = "97in"`) are converted first; the file is
        // then read from the converted table.
        Some(table) => {
            use serde::Deserialize;
            Vehicle::deserialize(table).map_err(|e| Error::File {
                path: path.to_path_buf(),
                line: None,
                message: e.message().trim().replace('\n', " "),
            })?
        }
        None => toml::from_str(text).map_err(|e| toml_error(text, path, &e))?,
    };
    vehicle.validate().map_err(|e| match e {
        Error::Input { field, message } => Error::File {
            path: path.to_path_buf(),
            line: line_of_key(text, &field),
            message: format!("key `{field}`: {message}"),
        },
        other => other,
    })?;
    Ok(vehicle)
}

/// A vehicle file's table with every length key (`…_m`) written as text with a unit
/// (`"97in"`, `"250mm"`) replaced by its value in metres; `None` when there is none, so that the
/// file is read as it is (with the line of any error).
fn lengths_with_units(text: &str, path: &Path) -> Result<Option<toml::Table>> {
    let Ok(mut table) = toml::from_str::<toml::Table>(text) else {
        return Ok(None);
    };
    let mut changed = false;
    let mut convert = |table: &mut toml::Table, prefix: &str| -> Result<()> {
        for (key, value) in table.iter_mut() {
            if let (true, toml::Value::String(typed)) = (key.ends_with("_m"), &*value) {
                let dotted = format!("{prefix}{key}");
                let q = crate::units::parse_length(&dotted, typed).map_err(|e| match e {
                    Error::Input { message, .. } => Error::File {
                        path: path.to_path_buf(),
                        line: line_of_key(text, &dotted),
                        message: format!("key `{dotted}`: {message}"),
                    },
                    other => other,
                })?;
                *value = toml::Value::Float(q.si);
                changed = true;
            }
        }
        Ok(())
    };
    convert(&mut table, "")?;
    for axle in ["front", "rear"] {
        if let Some(toml::Value::Table(t)) = table.get_mut(axle) {
            convert(t, &format!("{axle}."))?;
        }
    }
    Ok(changed.then_some(table))
}

/// Turns a TOML or schema error into a one-line message with the file and line.
pub(crate) fn toml_error(text: &str, path: &Path, error: &toml::de::Error) -> Error {
    let line = error
        .span()
        .map(|span| text[..span.start.min(text.len())].matches('\n').count() + 1);
    let message = error.message().trim().replace('\n', " ");
    Error::File {
        path: path.to_path_buf(),
        line,
        message,
    }
}

/// The line on which a dotted key (`front.damping_ns_per_m`) is written, if it can be found.
pub(crate) fn line_of_key(text: &str, dotted: &str) -> Option<usize> {
    // `suspension.front.damper.table[2][1]` is the key `table` of `[suspension.front.damper]`.
    let dotted = dotted.split(['[', ' ']).next().unwrap_or(dotted);
    let (table, key) = match dotted.rsplit_once('.') {
        Some((table, key)) => (Some(table), key),
        None => (None, dotted),
    };
    let mut current: Option<&str> = None;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if let Some(header) = line.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            current = Some(header.trim());
        } else if current == table && line.split('=').next().is_some_and(|lhs| lhs.trim() == key) {
            return Some(i + 1);
        }
    }
    None
}

/// Serializes a vehicle in the file format (the inverse of [`parse_vehicle`]).
pub fn vehicle_to_toml(vehicle: &Vehicle) -> String {
    toml::to_string(vehicle).expect("a vehicle is plain data and always serializes")
}

/// Every `*.toml` vehicle file in a directory, sorted by file name, and a message for each file
/// that could not be used (anything but a regular file among them too: a named pipe there is
/// reported, never waited for). A missing directory holds no vehicles.
pub fn load_vehicle_dir(dir: &Path) -> (Vec<(PathBuf, Vehicle)>, Vec<Error>) {
    let mut vehicles = Vec::new();
    let mut problems = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return (vehicles, problems);
    };
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml") && !p.is_dir())
        .collect();
    paths.sort();
    for path in paths {
        match load_vehicle_file(&path) {
            Ok(vehicle) => vehicles.push((path, vehicle)),
            Err(error) => problems.push(error),
        }
    }
    (vehicles, problems)
}

/// Characters no common file system takes in a name (Windows refuses all of these; `/` and
/// `\` separate directories).
const UNSAFE_IN_FILE_NAMES: [char; 9] = ['/', '\\', ':', '*', '?', '"', '<', '>', '|'];

/// Characters that reorder the text around them: legal in a file name, but they make one name
/// look like another.
const BIDI_CONTROLS: [char; 12] = [
    '\u{200e}', '\u{200f}', '\u{202a}', '\u{202b}', '\u{202c}', '\u{202d}', '\u{202e}', '\u{2066}',
    '\u{2067}', '\u{2068}', '\u{2069}', '\u{feff}',
];

/// Longest file stem written, in bytes (file systems allow 255 bytes for the whole name).
const MAX_STEM_BYTES: usize = 200;

/// File name for a vehicle: its name as typed, Unicode letters and spaces included (`名前` →
/// `名前.toml`), with only what a file name cannot safely hold replaced by `_`: path
/// separators, control characters, the characters Windows refuses and text-direction
/// controls. Leading and trailing dots and spaces are dropped (no hidden file, no `.` or
/// `..`), a Windows device name (`con`, `lpt1`) gets a `_`, a very long name is cut, and a name
/// with nothing readable left is `vehicle`.
///
/// Different names can give the same file name (`my/car` and `my_car`): [`save_vehicle_file`]
/// never replaces an existing file unless asked to.
pub fn vehicle_file_name(vehicle: &Vehicle) -> String {
    format!("{}.toml", file_stem(&vehicle.name))
}

fn file_stem(name: &str) -> String {
    let replaced: String = name
        .chars()
        .map(|c| {
            if c.is_control() || UNSAFE_IN_FILE_NAMES.contains(&c) || BIDI_CONTROLS.contains(&c) {
                '_'
            } else {
                c
            }
        })
        .collect();
    let mut stem = replaced.trim_matches(['.', ' ']);
    if stem.len() > MAX_STEM_BYTES {
        let mut end = MAX_STEM_BYTES;
        while !stem.is_char_boundary(end) {
            end -= 1;
        }
        stem = stem[..end].trim_end_matches(['.', ' ']);
    }
    if stem.chars().all(|c| c == '_') {
        return "vehicle".to_string();
    }
    // Windows reserves these device names, with any extension.
    let device = stem.split('.').next().unwrap_or(stem).to_ascii_uppercase();
    let reserved = matches!(device.as_str(), "CON" | "PRN" | "AUX" | "NUL")
        || ((device.starts_with("COM") || device.starts_with("LPT"))
            && device.len() == 4
            && device.as_bytes()[3].is_ascii_digit()
            && device.as_bytes()[3] != b'0');
    if reserved {
        format!("{stem}_")
    } else {
        stem.to_string()
    }
}

/// A name for a copy of `vehicle` whose file does not exist in `dir` yet: the name with `-2`,
/// `-3`, … (a name that already ends in `-N` counts on from it). `None` if the first thousand
/// are all taken.
pub fn unused_vehicle_name(dir: &Path, vehicle: &Vehicle) -> Option<String> {
    let name = vehicle.name.as_str();
    let numbered = name
        .rsplit_once('-')
        .and_then(|(base, n)| Some((base, n.parse::<u32>().ok()?)));
    let (base, first) = match numbered {
        Some((base, n)) if !base.is_empty() && (1..1_000_000).contains(&n) => (base, n + 1),
        _ => (name, 2),
    };
    (first..first + 1000)
        .map(|n| format!("{base}-{n}"))
        .find(|candidate| {
            let stem = file_stem(candidate);
            std::fs::symlink_metadata(dir.join(format!("{stem}.toml"))).is_err()
        })
}

/// Writes a vehicle file into `dir` (created if needed), named by [`vehicle_file_name`], through
/// [`files::save`]: a temporary file, synced and renamed into place, so a reader never sees half
/// a file and nothing outside `dir` is written. An existing file of that name is replaced only
/// with [`IfExists::Replace`]; otherwise the outcome is [`Saved::Exists`] and nothing is written.
pub fn save_vehicle_file(dir: &Path, vehicle: &Vehicle, if_exists: IfExists) -> Result<Saved> {
    vehicle.validate()?;
    let text = format!(
        "# Vehicle file written by bumpsim; keys as in presets/vehicles/*.toml.\n{}",
        vehicle_to_toml(vehicle)
    );
    files::save(dir, &vehicle_file_name(vehicle), &text, if_exists)
}

/// Where the paper's Table 3 lives in the source tree (and in messages about it).
pub const PAPER_TABLE3_PATH: &str = "presets/validation/paper-table3.toml";

/// The text of the paper's Table 3 validation file, embedded in the binary.
pub const PAPER_TABLE3: &str = include_str!("../presets/validation/paper-table3.toml");

/// The paper's Table 3: road measurements of a segment D car and the paper's simulated values.
pub fn paper_table3() -> Result<ValidationTable> {
    parse_validation_table(PAPER_TABLE3, Path::new(PAPER_TABLE3_PATH))
}

/// Reads and checks a validation file (same schema as [`PAPER_TABLE3`]).
pub fn load_validation_file(path: &Path) -> Result<ValidationTable> {
    let text = files::read_text(path, "validation file")?;
    parse_validation_table(&text, path)
}

/// Parses and checks the text of a validation file; `path` is only used in messages.
///
/// Unknown keys are rejected and every value is checked, with the file, line and key named.
pub fn parse_validation_table(text: &str, path: &Path) -> Result<ValidationTable> {
    use crate::model::studies::validation::BumpGiven;
    let mut table: ValidationTable =
        toml::from_str(text).map_err(|e| toml_error(text, path, &e))?;
    if table.rows.is_empty() {
        return Err(Error::File {
            path: path.to_path_buf(),
            line: None,
            message: "the table has no [[rows]]; add at least one case".into(),
        });
    }
    let dir = path.parent().unwrap_or(Path::new(""));
    for (index, row) in table.rows.iter_mut().enumerate() {
        let at_key = |e: Error| match e {
            Error::Input { field, message } => Error::File {
                path: path.to_path_buf(),
                line: line_of_row_key(text, "rows", index, &field),
                message: format!("key `{field}` of row {}: {message}", index + 1),
            },
            other => other,
        };
        // A preset, a bump file or a profile is read here, relative to this file.
        match row.bump_given().map_err(at_key)? {
            BumpGiven::Named => {
                let spec = row.bump.trim();
                let beside = dir.join(spec);
                let looks_like_path = spec.contains('/')
                    || spec.contains(std::path::MAIN_SEPARATOR)
                    || spec.ends_with(".toml");
                let preset = if looks_like_path && Path::new(spec).is_relative() {
                    crate::bumps::load_bump_file(&beside)
                } else {
                    crate::bumps::resolve_bump(spec)
                };
                row.resolved = Some(preset.map_err(at_key)?.bump);
            }
            BumpGiven::Shape if row.shape.as_deref() == Some("profile") => {
                let name = row.file.as_deref().ok_or_else(|| {
                    at_key(Error::input(
                        "file",
                        "missing, required for a profile bump (a CSV of x,height pairs in metres)",
                    ))
                })?;
                for key in ["length_m", "height_m", "ramp_length_m", "plateau_length_m"] {
                    let given = match key {
                        "length_m" => row.length_m.is_some(),
                        "height_m" => row.height_m.is_some(),
                        "ramp_length_m" => row.ramp_length_m.is_some(),
                        _ => row.plateau_length_m.is_some(),
                    };
                    if given || (key == "ramp_length_m" && row.ramp_shape.is_some()) {
                        return Err(at_key(Error::input(
                            key,
                            "does not apply to a profile bump, which takes its points from `file`",
                        )));
                    }
                }
                row.resolved = Some(crate::bumps::load_profile_csv(&dir.join(name))?);
            }
            _ => {}
        }
        row.validate().map_err(at_key)?;
    }
    Ok(table)
}

/// The line of `key` in the `index`-th (0-based) `[[array]]` entry, or of the entry's header
/// when the key is not written there.
fn line_of_row_key(text: &str, array: &str, index: usize, key: &str) -> Option<usize> {
    let header = format!("[[{array}]]");
    let mut entries_seen = 0;
    let mut inside = false;
    let mut header_line = None;
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.starts_with('[') {
            if inside {
                // Any header ends the entry.
                break;
            }
            if line.replace(' ', "") == header {
                if entries_seen == index {
                    inside = true;
                    header_line = Some(i + 1);
                }
                entries_seen += 1;
            }
        } else if inside && line.split('=').next().is_some_and(|lhs| lhs.trim() == key) {
            return Some(i + 1);
        }
    }
    header_line
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER_TABLE_1: [(&str, [f64; 12]); 4] = [
        // w_f, k1f, k1r, csf, csr, ms, muf, mur, k2f, k2r, Jy, wheelbase
        (
            "A",
            [
                0.6, 15000.0, 15000.0, 1700.0, 1700.0, 800.0, 70.0, 70.0, 220000.0, 220000.0,
                1000.0, 2.35,
            ],
        ),
        (
            "C",
            [
                0.6, 15000.0, 15000.0, 1700.0, 1700.0, 950.0, 70.0, 70.0, 200000.0, 200000.0,
                1000.0, 2.47,
            ],
        ),
        (
            "D",
            [
                0.6, 30000.0, 30000.0, 3500.0, 3500.0, 1527.0, 100.0, 80.0, 220000.0, 220000.0,
                1000.0, 2.69,
            ],
        ),
        (
            "E",
            [
                0.6, 40000.0, 30000.0, 5000.0, 5000.0, 2210.0, 120.0, 120.0, 250000.0, 250000.0,
                1000.0, 2.85,
            ],
        ),
    ];

    #[test]
    fn builtin_files_hold_the_paper_table_1() {
        let vehicles = builtin_vehicles();
        assert_eq!(vehicles.len(), 4);
        for ((name, p), v) in PAPER_TABLE_1.iter().zip(&vehicles) {
            assert_eq!(&v.name, name);
            let got = [
                v.front_weight_fraction,
                v.front.suspension_stiffness_n_per_m,
                v.rear.suspension_stiffness_n_per_m,
                v.front.damping_ns_per_m,
                v.rear.damping_ns_per_m,
                v.sprung_mass_kg,
                v.front.unsprung_mass_kg,
                v.rear.unsprung_mass_kg,
                v.front.tyre_stiffness_n_per_m,
                v.rear.tyre_stiffness_n_per_m,
                v.pitch_inertia_kgm2,
                v.wheelbase_m,
            ];
            assert_eq!(&got, p, "category {name}");
        }
    }

    #[test]
    fn every_fleet_preset_parses_names_its_sources_and_marks_its_estimates() {
        for (&(name, text), vehicle) in FLEET_VEHICLES.iter().zip(fleet_vehicles()) {
            assert_eq!(vehicle.name, name);
            vehicle.validate().unwrap();
            assert_eq!(vehicle, self::vehicle(&name.to_uppercase()).unwrap());
            // Every value line either cites a source in brackets or says it is an estimate,
            // unless the header says every value is one.
            let all_estimates = text.contains("Every value is an estimate");
            for line in text.lines() {
                let line = line.trim();
                let is_value = !line.starts_with('#')
                    && line.contains(" = ")
                    && !line.starts_with("name")
                    && !line.starts_with("description");
                if is_value && !all_estimates {
                    assert!(
                        line.contains("estimate") || line.contains('['),
                        "{name}: `{line}` names no source and is not marked as an estimate"
                    );
                }
            }
            // Every key of the full vehicle is given, not left at its car default.
            for key in [
                "roll_inertia_kgm2",
                "track_width_m",
                "tyre_radius_m",
                "bump_travel_m",
            ] {
                assert!(text.contains(key), "{name} lacks {key}");
            }
        }
        assert!(fleet_names().len() >= 5);
        let bus = self::vehicle("city-bus").unwrap();
        assert_eq!(bus.wheelbase_m, 5.845);
    }

    #[test]
    fn category_names_are_case_insensitive_and_unknown_ones_fail() {
        assert_eq!(vehicle("d").unwrap().name, "D");
        let err = vehicle("B").unwrap_err().to_string();
        assert!(
            err.contains("vehicle") && err.contains("A, C, D, E"),
            "{err}"
        );
    }

    #[test]
    fn a_vehicle_round_trips_through_its_file_format() {
        for v in builtin_vehicles() {
            let text = vehicle_to_toml(&v);
            assert_eq!(parse_vehicle(&text, Path::new("x.toml")).unwrap(), v);
        }
    }

    fn c_text() -> &'static str {
        BUILTIN_VEHICLES[1].1
    }

    #[test]
    fn an_unknown_key_names_the_file_line_and_key() {
        let text = c_text().replace(
            "damping_ns_per_m = 1700.0\ntyre",
            "damping_ns_per_m = 1700.0\ndampnig = 3.0\ntyre",
        );
        let err = parse_vehicle(&text, Path::new("my.toml"))
            .unwrap_err()
            .to_string();
        let line = text.lines().position(|l| l.starts_with("dampnig")).unwrap() + 1;
        assert!(err.starts_with(&format!("my.toml:{line}:")), "{err}");
        assert!(err.contains("dampnig"), "{err}");
        assert!(!err.contains('\n'));
    }

    #[test]
    fn a_missing_key_is_named() {
        let text = c_text().replace("wheelbase_m = 2.47\n", "");
        let err = parse_vehicle(&text, Path::new("my.toml"))
            .unwrap_err()
            .to_string();
        assert!(err.starts_with("my.toml"), "{err}");
        assert!(err.contains("wheelbase_m"), "{err}");
    }

    #[test]
    fn malformed_toml_and_bad_values_name_the_line() {
        let text = c_text().replace("sprung_mass_kg = 950.0", "sprung_mass_kg = = 950");
        let err = parse_vehicle(&text, Path::new("my.toml"))
            .unwrap_err()
            .to_string();
        let line = text
            .lines()
            .position(|l| l.starts_with("sprung_mass_kg"))
            .unwrap()
            + 1;
        assert!(err.starts_with(&format!("my.toml:{line}:")), "{err}");

        let text = c_text().replacen("damping_ns_per_m = 1700.0", "damping_ns_per_m = -5.0", 2);
        let err = parse_vehicle(&text, Path::new("my.toml"))
            .unwrap_err()
            .to_string();
        let line = text
            .lines()
            .position(|l| l.starts_with("damping_ns_per_m"))
            .unwrap()
            + 1;
        assert!(err.starts_with(&format!("my.toml:{line}:")), "{err}");
        assert!(err.contains("front.damping_ns_per_m"), "{err}");

        let text = c_text().replace("sprung_mass_kg = 950.0", "sprung_mass_kg = \"heavy\"");
        let err = parse_vehicle(&text, Path::new("my.toml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("my.toml:"), "{err}");
    }

    #[test]
    fn a_saved_vehicle_loads_back_from_its_directory() {
        let dir = tempfile::tempdir().unwrap();
        let mut v = vehicle("D").unwrap();
        v.name = "my D/car".into();
        v.front.damping_ns_per_m = 4321.0;
        let Saved::Written(path) = save_vehicle_file(dir.path(), &v, IfExists::Keep).unwrap()
        else {
            panic!("nothing was there")
        };
        assert_eq!(path.file_name().unwrap(), "my D_car.toml");
        std::fs::write(dir.path().join("broken.toml"), "name = 3").unwrap();
        let (vehicles, problems) = load_vehicle_dir(dir.path());
        assert_eq!(vehicles, vec![(path, v)]);
        assert_eq!(problems.len(), 1);
        assert!(problems[0].to_string().contains("broken.toml"));
        // No temporary file is left behind.
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
        // A missing directory is simply empty.
        assert!(load_vehicle_dir(&dir.path().join("nope")).0.is_empty());
    }

    fn named(name: &str) -> Vehicle {
        let mut v = vehicle("C").unwrap();
        v.name = name.into();
        v
    }

    fn file_name_of(name: &str) -> String {
        vehicle_file_name(&named(name))
    }

    #[test]
    fn file_names_keep_the_name_readable_and_replace_only_what_is_unsafe() {
        for (name, file) in [
            ("名前", "名前.toml"),
            ("Citroën C4", "Citroën C4.toml"),
            ("my car", "my car.toml"),
            ("my_car", "my_car.toml"),
            ("my/car", "my_car.toml"),
            ("a\\b:c*d?e\"f<g>h|i", "a_b_c_d_e_f_g_h_i.toml"),
            ("bell\u{7}esc\u{1b}[2J", "bell_esc_[2J.toml"),
            ("rtl\u{202e}lmth.exe", "rtl_lmth.exe.toml"),
            (".hidden", "hidden.toml"),
            ("..", "vehicle.toml"),
            (".", "vehicle.toml"),
            ("*", "vehicle.toml"),
            ("  trailing dot. ", "trailing dot.toml"),
            ("🚗", "🚗.toml"),
            ("con", "con_.toml"),
            ("LPT1.x", "LPT1.x_.toml"),
            ("COM0", "COM0.toml"),
            ("C-custom", "C-custom.toml"),
        ] {
            assert_eq!(file_name_of(name), file, "{name:?}");
        }
        // A very long name is cut at a character boundary, under 255 bytes in all.
        let long = file_name_of(&"é".repeat(300));
        assert!(
            long.len() <= MAX_STEM_BYTES + 5 && long.ends_with("é.toml"),
            "{long}"
        );
    }

    #[test]
    fn names_that_give_the_same_file_never_overwrite_each_other() {
        let dir = tempfile::tempdir().unwrap();
        let first = named("my_car");
        let written = save_vehicle_file(dir.path(), &first, IfExists::Keep).unwrap();
        let path = dir.path().join("my_car.toml");
        assert_eq!(written, Saved::Written(path.clone()));
        let mut second = named("my/car");
        second.sprung_mass_kg = 1234.0;
        assert_eq!(
            save_vehicle_file(dir.path(), &second, IfExists::Keep).unwrap(),
            Saved::Exists(path.clone())
        );
        assert_eq!(load_vehicle_file(&path).unwrap(), first, "untouched");
        // Only when asked.
        assert_eq!(
            save_vehicle_file(dir.path(), &second, IfExists::Replace).unwrap(),
            Saved::Written(path.clone())
        );
        assert_eq!(load_vehicle_file(&path).unwrap(), second);
        // Names made only of unsafe characters all map to vehicle.toml: the second is refused.
        let star = save_vehicle_file(dir.path(), &named("*"), IfExists::Keep).unwrap();
        assert_eq!(star, Saved::Written(dir.path().join("vehicle.toml")));
        assert_eq!(
            save_vehicle_file(dir.path(), &named("."), IfExists::Keep).unwrap(),
            Saved::Exists(dir.path().join("vehicle.toml"))
        );
    }

    #[test]
    fn the_name_offered_instead_has_no_file_yet() {
        let dir = tempfile::tempdir().unwrap();
        let v = named("C-custom");
        assert_eq!(unused_vehicle_name(dir.path(), &v).unwrap(), "C-custom-2");
        for name in ["C-custom", "C-custom-2", "C-custom-3"] {
            let _ = save_vehicle_file(dir.path(), &named(name), IfExists::Keep).unwrap();
        }
        assert_eq!(unused_vehicle_name(dir.path(), &v).unwrap(), "C-custom-4");
        // Counting goes on from a number the name already ends in.
        assert_eq!(
            unused_vehicle_name(dir.path(), &named("C-custom-2")).unwrap(),
            "C-custom-4"
        );
        assert_eq!(
            unused_vehicle_name(dir.path(), &named("-7")).unwrap(),
            "-7-2"
        );
    }

    #[test]
    fn vehicles_with_awkward_names_load_back_as_saved() {
        let dir = tempfile::tempdir().unwrap();
        let mut saved = Vec::new();
        for name in [
            "名前",
            "esc\u{1b}[2J\u{7}",
            "quote \" and \\",
            ".hidden",
            "tab\tname",
        ] {
            let mut v = named(name);
            v.description = format!("line one\nline two {name}");
            let Saved::Written(path) = save_vehicle_file(dir.path(), &v, IfExists::Keep).unwrap()
            else {
                panic!("{name:?} collided")
            };
            saved.push((path, v));
        }
        saved.sort_by(|a, b| a.0.cmp(&b.0));
        let (loaded, problems) = load_vehicle_dir(dir.path());
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!(loaded, saved);
    }

    #[test]
    fn a_validation_file_is_read_through_the_same_checks() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t3.toml");
        std::fs::write(&path, PAPER_TABLE3).unwrap();
        assert_eq!(
            load_validation_file(&path).unwrap(),
            paper_table3().unwrap()
        );
        let err = load_validation_file(dir.path()).unwrap_err().to_string();
        assert!(
            err.contains("cannot read the validation file: it is not a regular file"),
            "{err}"
        );
    }

    #[cfg(unix)]
    #[test]
    fn a_named_pipe_in_the_vehicles_directory_is_reported_not_waited_for() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe.toml");
        let status = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(status.success());
        let (vehicles, problems) = load_vehicle_dir(dir.path());
        assert!(vehicles.is_empty());
        assert_eq!(problems.len(), 1);
        let message = problems[0].to_string();
        assert!(message.contains("pipe.toml"), "{message}");
        assert!(
            message.contains("not a regular file (a named pipe)"),
            "{message}"
        );
    }

    #[test]
    fn a_missing_file_is_an_error_naming_it() {
        let err = resolve_vehicle("no/such/vehicle.toml")
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("no/such/vehicle.toml: cannot read"),
            "{err}"
        );
    }

    #[test]
    fn the_paper_table_3_file_parses_with_every_row() {
        let table = paper_table3().unwrap();
        assert_eq!(table.vehicle, "D");
        assert!(vehicle(&table.vehicle).is_ok());
        assert_eq!(table.rows.len(), 9);
        // Three bumps at 30, 50 and 70 km/h each, in the paper's order.
        let keys: Vec<(String, f64)> = table
            .rows
            .iter()
            .map(|r| (r.bump.clone(), r.speed_kmh))
            .collect();
        let mut expected = Vec::new();
        for bump in ["10 × 90", "5 × 60", "7 × 60"] {
            for speed in [30.0, 50.0, 70.0] {
                expected.push((bump.to_string(), speed));
            }
        }
        assert_eq!(keys, expected);
        // The peak counts of §6 belong to the first row only.
        assert_eq!(table.rows[0].paper_front_peak_count, Some(6));
        assert_eq!(table.rows[0].paper_rear_peak_count, Some(4));
        assert!(
            table.rows[1..]
                .iter()
                .all(|r| r.paper_front_peak_count.is_none())
        );
    }

    #[test]
    fn a_validation_file_with_an_unknown_key_names_the_file_line_and_key() {
        let text = PAPER_TABLE3.replacen("speed_kmh = 50.0", "speed_kmh = 50.0\nsped = 3", 1);
        let err = parse_validation_table(&text, Path::new("t3.toml"))
            .unwrap_err()
            .to_string();
        let line = text.lines().position(|l| l.starts_with("sped")).unwrap() + 1;
        assert!(err.starts_with(&format!("t3.toml:{line}:")), "{err}");
        assert!(err.contains("sped") && !err.contains('\n'), "{err}");

        let text = PAPER_TABLE3.replacen("vehicle = \"D\"", "vehicle = \"D\"\nauthor = 1", 1);
        let err = parse_validation_table(&text, Path::new("t3.toml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("author"), "{err}");
    }

    #[test]
    fn a_bad_value_in_a_row_names_its_line_key_and_row() {
        // The third row's speed (the first `speed_kmh = 70.0`).
        let text = PAPER_TABLE3.replacen("speed_kmh = 70.0", "speed_kmh = -70.0", 1);
        let err = parse_validation_table(&text, Path::new("t3.toml"))
            .unwrap_err()
            .to_string();
        let line = text
            .lines()
            .position(|l| l.starts_with("speed_kmh = -70.0"))
            .unwrap()
            + 1;
        assert!(err.starts_with(&format!("t3.toml:{line}:")), "{err}");
        assert!(err.contains("speed_kmh") && err.contains("row 3"), "{err}");

        // A name that does not match the dimensions.
        let text = PAPER_TABLE3.replacen("bump = \"5 × 60\"", "bump = \"60 × 5\"", 1);
        let err = parse_validation_table(&text, Path::new("t3.toml"))
            .unwrap_err()
            .to_string();
        let line = text.lines().position(|l| l.contains("60 × 5")).unwrap() + 1;
        assert!(err.starts_with(&format!("t3.toml:{line}:")), "{err}");
        assert!(err.contains("row 4"), "{err}");

        // A missing key and an empty table.
        let text = PAPER_TABLE3.replacen("measured_mps2 = 7.1\n", "", 1);
        let err = parse_validation_table(&text, Path::new("t3.toml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("measured_mps2"), "{err}");
        let header: String = PAPER_TABLE3.split("\n[[rows]]").next().unwrap().into();
        let err = parse_validation_table(&(header + "rows = []\n"), Path::new("t3.toml"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("no [[rows]]"), "{err}");
    }

    #[test]
    fn a_row_whose_bump_cannot_be_computed_in_metres_is_refused() {
        // Found by the validation_toml fuzz checks: 1e-100 cm passed the row's checks, and its bump
        // in metres did not.
        let height_cm = 1e-100;
        let text = PAPER_TABLE3
            .replacen(
                "bump = \"10 × 90\"",
                &format!("bump = \"{height_cm} × 90\""),
                1,
            )
            .replacen("height_cm = 10.0", "height_cm = 1e-100", 1);
        let err = parse_validation_table(&text, Path::new("t3.toml"))
            .unwrap_err()
            .to_string();
        let line = text
            .lines()
            .position(|l| l == "height_cm = 1e-100")
            .unwrap()
            + 1;
        assert!(err.starts_with(&format!("t3.toml:{line}:")), "{err}");
        assert!(
            err.contains("key `height_cm` of row 1: as a bump in metres"),
            "{err}"
        );
    }
}
