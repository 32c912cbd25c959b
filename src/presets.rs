//! Vehicle files: the built-in categories (embedded in the binary, so bumpsim works from any
//! directory) and user files in the same TOML format. Bump files are in [`crate::bumps`].

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::model::validation::ValidationTable;
use crate::model::vehicle::Vehicle;

/// The paper's categories (Table 1), in its order, with the text of their files.
pub const BUILTIN_VEHICLES: &[(&str, &str)] = &[
    ("A", include_str!("../presets/vehicles/A.toml")),
    ("C", include_str!("../presets/vehicles/C.toml")),
    ("D", include_str!("../presets/vehicles/D.toml")),
    ("E", include_str!("../presets/vehicles/E.toml")),
];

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

/// A built-in category by name (case-insensitive).
pub fn vehicle(name: &str) -> Result<Vehicle> {
    BUILTIN_VEHICLES
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(name))
        .map(|&(n, text)| parse_vehicle(text, &builtin_path(n)))
        .unwrap_or_else(|| {
            Err(Error::input(
                "vehicle",
                format!(
                    "unknown category `{name}`; use one of {} or a path to a vehicle .toml file",
                    builtin_names().join(", ")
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

fn is_builtin(name: &str) -> bool {
    BUILTIN_VEHICLES
        .iter()
        .any(|(n, _)| n.eq_ignore_ascii_case(name))
}

/// Reads and checks a vehicle file.
pub fn load_vehicle_file(path: &Path) -> Result<Vehicle> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::File {
        path: path.to_path_buf(),
        line: None,
        message: format!("cannot read the vehicle file: {e}"),
    })?;
    parse_vehicle(&text, path)
}

/// Parses and checks the text of a vehicle file; `path` is only used in messages.
///
/// Every key of the format is required and unknown keys are rejected, so a typo cannot
/// silently leave a parameter at some other value.
pub fn parse_vehicle(text: &str, path: &Path) -> Result<Vehicle> {
    let vehicle: Vehicle = toml::from_str(text).map_err(|e| toml_error(text, path, &e))?;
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
    let (table, key) = match dotted.split_once('.') {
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
/// that could not be used. A missing directory holds no vehicles.
pub fn load_vehicle_dir(dir: &Path) -> (Vec<(PathBuf, Vehicle)>, Vec<Error>) {
    let mut vehicles = Vec::new();
    let mut problems = Vec::new();
    let Ok(entries) = std::fs::read_dir(dir) else {
        return (vehicles, problems);
    };
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml") && p.is_file())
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

/// File name for a vehicle: its name with anything but letters, digits, `-` and `_` replaced.
pub fn vehicle_file_name(vehicle: &Vehicle) -> String {
    let stem: String = vehicle
        .name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let stem = if stem.trim_matches('_').is_empty() {
        "vehicle".to_string()
    } else {
        stem
    };
    format!("{stem}.toml")
}

/// Writes a vehicle file into `dir` (created if needed) and returns its path. The text goes to
/// a temporary file first and is renamed into place, so a reader never sees half a file.
pub fn save_vehicle_file(dir: &Path, vehicle: &Vehicle) -> Result<PathBuf> {
    let io_error = |path: &Path, what: &str, e: std::io::Error| Error::File {
        path: path.to_path_buf(),
        line: None,
        message: format!("cannot {what}: {e}"),
    };
    vehicle.validate()?;
    std::fs::create_dir_all(dir).map_err(|e| io_error(dir, "create the vehicles directory", e))?;
    let path = dir.join(vehicle_file_name(vehicle));
    let temporary = dir.join(format!(".{}.tmp", vehicle_file_name(vehicle)));
    let text = format!(
        "# Vehicle file written by bumpsim; keys as in presets/vehicles/*.toml.\n{}",
        vehicle_to_toml(vehicle)
    );
    std::fs::write(&temporary, text)
        .map_err(|e| io_error(&temporary, "write the vehicle file", e))?;
    std::fs::rename(&temporary, &path).map_err(|e| {
        let _ = std::fs::remove_file(&temporary);
        io_error(&path, "move the vehicle file into place", e)
    })?;
    Ok(path)
}

/// Where the paper's Table 3 lives in the source tree (and in messages about it).
pub const PAPER_TABLE3_PATH: &str = "presets/validation/paper-table3.toml";

/// The text of the paper's Table 3 validation file, embedded in the binary.
pub const PAPER_TABLE3: &str = include_str!("../presets/validation/paper-table3.toml");

/// The paper's Table 3: road measurements of a segment D car and the paper's simulated values.
pub fn paper_table3() -> Result<ValidationTable> {
    parse_validation_table(PAPER_TABLE3, Path::new(PAPER_TABLE3_PATH))
}

/// Parses and checks the text of a validation file; `path` is only used in messages.
///
/// Unknown keys are rejected and every value is checked, with the file, line and key named.
pub fn parse_validation_table(text: &str, path: &Path) -> Result<ValidationTable> {
    let table: ValidationTable = toml::from_str(text).map_err(|e| toml_error(text, path, &e))?;
    if table.rows.is_empty() {
        return Err(Error::File {
            path: path.to_path_buf(),
            line: None,
            message: "the table has no [[rows]]; add at least one case".into(),
        });
    }
    for (index, row) in table.rows.iter().enumerate() {
        row.validate().map_err(|e| match e {
            Error::Input { field, message } => Error::File {
                path: path.to_path_buf(),
                line: line_of_row_key(text, "rows", index, &field),
                message: format!("key `{field}` of row {}: {message}", index + 1),
            },
            other => other,
        })?;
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
        let path = save_vehicle_file(dir.path(), &v).unwrap();
        assert_eq!(path.file_name().unwrap(), "my_D_car.toml");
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
