//! The terminal app's configuration file: the scenario it opens on and how it draws.
//!
//! `config.toml` in the platform's config directory (`~/.config/bumpsim/config.toml` on Linux),
//! or the file given with `--config FILE` (or in `BUMPSIM_CONFIG`). Every key is optional; an
//! unknown key is an error that names it and its line, so that a typo never passes for a
//! setting, and a value out of range names the key and the range. The command line wins over
//! the file (`--ascii`, `--mouse`), and the last session, when it is restored, wins over the
//! file's scenario.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::bumps::{self, BumpPreset};
use crate::error::{Error, Result};
use crate::model::vehicle::Vehicle;
use crate::presets;
use crate::tui::theme::Palette;

/// The environment variable that names the configuration file instead of the platform's.
pub const CONFIG_ENV: &str = "BUMPSIM_CONFIG";

/// The configuration file as written.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// The vehicle selected on start: a category (`C`), the name of a vehicle in the vehicles
    /// directory, or a vehicle file's path.
    pub vehicle: Option<String>,
    /// The bump on start: a preset (`es-crossing-30`) or a bump file's path.
    pub bump: Option<String>,
    /// The speed on start: a number (km/h) or a text with its unit (`13.9 m/s`, `30 mph`).
    pub speed: Option<Speed>,
    /// The palette: `dark` (the default) or `light`, for the terminal's background.
    pub theme: Option<Palette>,
    /// Draw with ASCII only (`true`), or with Unicode (`false`); unset: as the locale and
    /// terminal allow.
    pub ascii: Option<bool>,
    /// Take mouse clicks and the wheel (the terminal's own text selection then needs Shift).
    pub mouse: Option<bool>,
    /// Where the app exports files (a bump saved with `b`, a view exported with `o`): a
    /// directory, relative to the configuration file's directory; unset: the current directory.
    pub export_dir: Option<PathBuf>,
    /// The units speeds and lengths are shown and typed in: `metric` (the default) or
    /// `imperial` (read as any value, so that a wrong type is refused naming the key).
    pub units: Option<toml::Value>,
}

/// The units the app shows speeds and lengths in, and reads a plain number typed in. What is
/// computed is the same either way: every value is kept in SI units, and a value typed with
/// its unit (`6cm`, `30km/h`, `2in`) is read in that unit whatever the setting.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Units {
    /// km/h; metres, and centimetres for heights and compressions.
    #[default]
    Metric,
    /// mph; feet for lengths along the road, inches for heights and compressions.
    Imperial,
}

/// The names `units` takes in the configuration file.
pub const UNITS_NAMES: [&str; 2] = ["metric", "imperial"];

impl Units {
    /// The unit system of its name in the configuration file.
    pub fn from_name(name: &str) -> Result<Units> {
        match name.trim() {
            "metric" => Ok(Units::Metric),
            "imperial" => Ok(Units::Imperial),
            other => Err(Error::input(
                "units",
                format!(
                    "`{}` is not a unit system; use {}",
                    crate::format::printable(other),
                    UNITS_NAMES.join(" or ")
                ),
            )),
        }
    }

    /// The unit a speed is shown in (`km/h`, `mph`).
    pub fn speed_unit(self) -> &'static str {
        match self {
            Units::Metric => "km/h",
            Units::Imperial => "mph",
        }
    }

    /// The unit a length of a bump is shown in: a height (`height`) in cm or in, a length
    /// along the road in m or ft.
    pub fn length_unit(self, height: bool) -> &'static str {
        match (self, height) {
            (Units::Metric, _) => "m",
            (Units::Imperial, true) => "in",
            (Units::Imperial, false) => "ft",
        }
    }

    /// A speed given in km/h, shown: `50 km/h`, `31.07 mph`.
    pub fn speed(self, kmh: f64) -> String {
        match self {
            Units::Metric => format!("{} km/h", crate::format::trim_float(kmh)),
            Units::Imperial => format!("{} mph", round_shown(kmh / 1.609344, 2)),
        }
    }

    /// A bump length in metres, shown: `4 m`, `13.12 ft`; a height (`height`) `0.06 m`,
    /// `2.36 in`.
    pub fn length(self, m: f64, height: bool) -> String {
        match (self, height) {
            (Units::Metric, _) => format!("{} m", crate::format::trim_float(m)),
            (Units::Imperial, true) => format!("{} in", round_shown(m / 0.0254, 2)),
            (Units::Imperial, false) => format!("{} ft", round_shown(m / 0.3048, 2)),
        }
    }

    /// A suspension compression in metres as the peaks show it: `0.0123 m`, `0.484 in`.
    pub fn compression(self, m: f64) -> String {
        match self {
            Units::Metric => format!("{m:.4} m"),
            Units::Imperial => format!("{:.3} in", m / 0.0254),
        }
    }

    /// The text a speed is typed over: the bare number of km/h, or the speed in mph to four
    /// decimals with its unit (`31.0686mph`). An edit applied as it opened changes nothing
    /// (the app keeps the exact value), so the rounding never creeps into the value.
    pub fn edit_speed(self, kmh: f64) -> String {
        match self {
            Units::Metric => crate::format::trim_float(kmh),
            Units::Imperial => format!("{}mph", round_shown(kmh / 1.609344, 4)),
        }
    }

    /// The text a bump length is typed over (see [`Units::edit_speed`]): the bare number of
    /// metres, or feet or inches to four decimals with the unit.
    pub fn edit_length(self, m: f64, height: bool) -> String {
        match (self, height) {
            (Units::Metric, _) => crate::format::trim_float(m),
            (Units::Imperial, true) => format!("{}in", round_shown(m / 0.0254, 4)),
            (Units::Imperial, false) => format!("{}ft", round_shown(m / 0.3048, 4)),
        }
    }

    /// A plain number typed for a speed or length, with the shown unit added (`30` reads
    /// `30mph` in imperial units); text with a unit of its own, or in metric units, as it is.
    pub fn typed(self, text: &str, unit: &str) -> String {
        let trimmed = text.trim();
        if self == Units::Metric || trimmed.parse::<f64>().is_err() {
            text.to_string()
        } else {
            format!("{trimmed}{unit}")
        }
    }
}

/// `value` to `decimals` decimals, without trailing zeros.
fn round_shown(value: f64, decimals: i32) -> String {
    let scale = 10f64.powi(decimals);
    crate::format::trim_float((value * scale).round() / scale)
}

/// A speed as a number of km/h or a text with a unit.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Speed {
    /// km/h.
    Number(f64),
    /// A quantity with its unit, as typed in the app.
    Text(String),
}

/// Where a vehicle of the configuration comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum VehicleSource {
    /// One of the paper's categories, by name.
    Category(String),
    /// A vehicle file.
    File(PathBuf),
}

/// The configuration, read and checked: what the app starts with.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Settings {
    /// The vehicle selected on start, and where it comes from.
    pub vehicle: Option<(VehicleSource, Vehicle)>,
    /// The bump on start.
    pub bump: Option<BumpPreset>,
    /// The speed on start (km/h).
    pub speed_kmh: Option<f64>,
    /// The palette.
    pub palette: Palette,
    /// ASCII or Unicode, when the file says.
    pub ascii: Option<bool>,
    /// Mouse input.
    pub mouse: bool,
    /// Where the app exports files, when the file says.
    pub export_dir: Option<PathBuf>,
    /// The units speeds and lengths are shown in.
    pub units: Units,
}

/// `config.toml` in the platform's config directory, or the file named by [`CONFIG_ENV`].
pub fn default_path() -> Option<PathBuf> {
    match std::env::var_os(CONFIG_ENV) {
        Some(path) if !path.is_empty() => Some(PathBuf::from(path)),
        _ => dirs::config_dir().map(|dir| dir.join("bumpsim").join("config.toml")),
    }
}

/// Reads the configuration file. A missing file at the default place is no configuration; one
/// named explicitly (`explicit`) must exist. Every error names the file, and the line and key
/// where it can.
pub fn load(path: &Path, explicit: bool, vehicles_dir: Option<&Path>) -> Result<Settings> {
    if !explicit && std::fs::symlink_metadata(path).is_err() {
        return Ok(Settings::default());
    }
    let text = crate::files::read_text(path, "configuration file")?;
    parse(&text, path, vehicles_dir)
}

/// Parses and checks the text of a configuration file; `path` names it in messages, and
/// relative file names in it are read from its directory.
pub fn parse(text: &str, path: &Path, vehicles_dir: Option<&Path>) -> Result<Settings> {
    let config: Config = toml::from_str(text).map_err(|e| presets::toml_error(text, path, &e))?;
    let at_key = |key: &str, error: Error| {
        let message = match error {
            Error::Input { message, .. } => message,
            Error::File {
                path: file,
                line,
                message,
            } => match line {
                Some(line) => format!("{}:{line}: {message}", file.display()),
                None => format!("{}: {message}", file.display()),
            },
            other => other.to_string(),
        };
        Error::File {
            path: path.to_path_buf(),
            line: presets::line_of_key(text, key),
            message: format!("key `{key}`: {message}"),
        }
    };
    let base = path.parent().unwrap_or(Path::new("."));
    let vehicle = match &config.vehicle {
        Some(spec) => {
            Some(resolve_vehicle(spec, base, vehicles_dir).map_err(|e| at_key("vehicle", e))?)
        }
        None => None,
    };
    let bump = match &config.bump {
        Some(spec) => Some(resolve_bump(spec, base).map_err(|e| at_key("bump", e))?),
        None => None,
    };
    let speed_kmh = match &config.speed {
        Some(speed) => Some(speed_kmh(speed).map_err(|e| at_key("speed", e))?),
        None => None,
    };
    let units = match &config.units {
        Some(toml::Value::String(name)) => {
            Units::from_name(name).map_err(|e| at_key("units", e))?
        }
        Some(other) => {
            return Err(at_key(
                "units",
                Error::input(
                    "units",
                    format!(
                        "{other} is not a unit system; use \"{}\"",
                        UNITS_NAMES.join("\" or \"")
                    ),
                ),
            ));
        }
        None => Units::Metric,
    };
    Ok(Settings {
        units,
        vehicle,
        bump,
        speed_kmh,
        palette: config.theme.unwrap_or_default(),
        ascii: config.ascii,
        mouse: config.mouse.unwrap_or(false),
        export_dir: config.export_dir.as_ref().map(|dir| base.join(dir)),
    })
}

/// A vehicle by category, by name in the vehicles directory, or by path (relative to the
/// configuration file's directory).
fn resolve_vehicle(
    spec: &str,
    base: &Path,
    vehicles_dir: Option<&Path>,
) -> Result<(VehicleSource, Vehicle)> {
    if let Ok(vehicle) = presets::vehicle(spec) {
        return Ok((VehicleSource::Category(vehicle.name.clone()), vehicle));
    }
    if let Some(dir) = vehicles_dir {
        let (files, _) = presets::load_vehicle_dir(dir);
        if let Some((path, vehicle)) = files.into_iter().find(|(_, v)| v.name == spec) {
            return Ok((VehicleSource::File(path), vehicle));
        }
    }
    let path = base.join(spec);
    if path.extension().is_some_and(|e| e == "toml") || std::fs::metadata(&path).is_ok() {
        let vehicle = presets::load_vehicle_file(&path)?;
        return Ok((VehicleSource::File(path), vehicle));
    }
    Err(Error::input(
        "vehicle",
        format!(
            "`{spec}` is neither a category ({}), a vehicle in the vehicles directory, nor a vehicle file",
            presets::builtin_names().join(", ")
        ),
    ))
}

/// A bump preset, or a bump file (relative to the configuration file's directory).
fn resolve_bump(spec: &str, base: &Path) -> Result<BumpPreset> {
    if let Ok(preset) = bumps::bump_preset(spec) {
        return Ok(preset);
    }
    let path = base.join(spec);
    if std::fs::metadata(&path).is_ok() {
        return bumps::load_bump_file(&path);
    }
    Err(Error::input(
        "bump",
        format!(
            "`{spec}` is neither a bump preset ({}) nor a bump file",
            bumps::builtin_names().join(", ")
        ),
    ))
}

/// The speed in km/h, checked against the model's range.
fn speed_kmh(speed: &Speed) -> Result<f64> {
    let kmh = match speed {
        Speed::Number(kmh) => *kmh,
        Speed::Text(text) => {
            crate::model::scenario::mps_to_kmh(crate::units::parse_speed_mps("speed", text)?)
        }
    };
    crate::model::scenario::check_speed_kmh("speed", kmh)?;
    Ok(kmh)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_text(text: &str) -> Result<Settings> {
        parse(text, Path::new("/home/u/.config/bumpsim/config.toml"), None)
    }

    #[test]
    fn an_empty_file_is_the_defaults() {
        assert_eq!(parse_text("").unwrap(), Settings::default());
    }

    #[test]
    fn the_export_directory_is_relative_to_the_file() {
        let settings = parse_text("export_dir = \"exports\"\n").unwrap();
        assert_eq!(
            settings.export_dir,
            Some(PathBuf::from("/home/u/.config/bumpsim/exports"))
        );
        let absolute = parse_text("export_dir = \"/tmp/out\"\n").unwrap();
        assert_eq!(absolute.export_dir, Some(PathBuf::from("/tmp/out")));
    }

    #[test]
    fn every_key_is_read() {
        let settings = parse_text(
            "vehicle = \"D\"\nbump = \"es-crossing-30\"\nspeed = \"30 mph\"\ntheme = \"light\"\nascii = true\nmouse = true\n",
        )
        .unwrap();
        let (source, vehicle) = settings.vehicle.unwrap();
        assert_eq!(source, VehicleSource::Category("D".into()));
        assert_eq!(vehicle.name, "D");
        assert_eq!(settings.bump.unwrap().name, "es-crossing-30");
        assert!((settings.speed_kmh.unwrap() - 48.28032).abs() < 1e-9);
        assert_eq!(settings.palette, Palette::Light);
        assert_eq!(settings.ascii, Some(true));
        assert!(settings.mouse);
        assert_eq!(
            parse_text("speed = 45").unwrap().speed_kmh,
            Some(45.0),
            "a plain number is km/h"
        );
    }

    #[test]
    fn units_are_metric_or_imperial_and_anything_else_is_named() {
        assert_eq!(parse_text("").unwrap().units, Units::Metric);
        assert_eq!(
            parse_text("units = \"imperial\"").unwrap().units,
            Units::Imperial
        );
        assert_eq!(
            parse_text("units = \"metric\"").unwrap().units,
            Units::Metric
        );
        let error = parse_text("mouse = true\nunits = \"furlongs\"\n")
            .unwrap_err()
            .to_string();
        assert!(error.contains("config.toml:2: key `units`"), "{error}");
        assert!(error.contains("metric or imperial"), "{error}");
        let error = parse_text("units = 3").unwrap_err().to_string();
        assert!(error.contains("config.toml:1: key `units`"), "{error}");
        assert!(error.contains("\"metric\" or \"imperial\""), "{error}");
    }

    #[test]
    fn imperial_units_show_and_read_speeds_and_lengths() {
        let u = Units::Imperial;
        assert_eq!(u.speed(50.0), "31.07 mph");
        assert_eq!(u.length(4.0, false), "13.12 ft");
        assert_eq!(u.length(0.06, true), "2.36 in");
        assert_eq!(u.compression(0.0254), "1.000 in");
        assert_eq!(Units::Metric.speed(50.0), "50 km/h");
        assert_eq!(Units::Metric.length(0.06, true), "0.06 m");
        // What an edit starts from is the value in the shown unit, with it.
        assert_eq!(u.edit_speed(50.0), "31.0686mph");
        let mps = crate::units::parse_speed_mps("speed", &u.edit_speed(50.0)).unwrap();
        assert!((mps * 3.6 - 50.0).abs() < 1e-3);
        assert_eq!(u.edit_length(0.06, true), "2.3622in");
        assert_eq!(u.edit_length(4.0, false), "13.1234ft");
        assert_eq!(Units::Metric.edit_speed(50.0), "50");
        // A plain number is in the shown unit; a unit typed wins.
        assert_eq!(u.typed("30", "mph"), "30mph");
        assert_eq!(u.typed(" 30 ", "mph"), "30mph");
        assert_eq!(u.typed("30km/h", "mph"), "30km/h");
        assert_eq!(Units::Metric.typed("30", "km/h"), "30");
    }

    #[test]
    fn an_unknown_key_is_named_with_its_line() {
        let error = parse_text("mouse = true\n\nvehicel = \"C\"\n")
            .unwrap_err()
            .to_string();
        assert!(
            error.starts_with("/home/u/.config/bumpsim/config.toml:3:"),
            "{error}"
        );
        assert!(error.contains("unknown field `vehicel`"), "{error}");
    }

    #[test]
    fn a_value_out_of_range_names_the_key_and_the_range() {
        let error = parse_text("mouse = true\nspeed = 400\n")
            .unwrap_err()
            .to_string();
        assert!(error.contains("config.toml:2: key `speed`"), "{error}");
        assert!(error.contains("at most 300 km/h"), "{error}");
        let error = parse_text("speed = \"fast\"").unwrap_err().to_string();
        assert!(error.contains("key `speed`"), "{error}");
        let error = parse_text("theme = \"blue\"").unwrap_err().to_string();
        assert!(error.contains("config.toml:1"), "{error}");
        assert!(error.contains("dark") && error.contains("light"), "{error}");
        let error = parse_text("vehicle = \"Z\"").unwrap_err().to_string();
        assert!(
            error.contains("key `vehicle`") && error.contains("A, C, D, E"),
            "{error}"
        );
        let error = parse_text("bump = \"nope\"").unwrap_err().to_string();
        assert!(
            error.contains("key `bump`") && error.contains("es-crossing-30"),
            "{error}"
        );
        let error = parse_text("ascii = \"yes\"").unwrap_err().to_string();
        assert!(error.contains("config.toml:1"), "{error}");
    }

    #[test]
    fn a_missing_default_file_is_no_configuration_but_a_named_one_must_exist() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("config.toml");
        assert_eq!(load(&path, false, None).unwrap(), Settings::default());
        let error = load(&path, true, None).unwrap_err().to_string();
        assert!(error.contains("config.toml"), "{error}");
    }

    #[test]
    fn a_vehicle_is_found_by_name_in_the_vehicles_directory_or_by_path() {
        let dir = tempfile::tempdir().unwrap();
        let mut mine = presets::vehicle("C").unwrap();
        mine.name = "my-car".into();
        let _ =
            presets::save_vehicle_file(dir.path(), &mine, crate::files::IfExists::Keep).unwrap();
        let config = dir.path().join("config.toml");
        let settings = parse("vehicle = \"my-car\"", &config, Some(dir.path())).unwrap();
        let (source, vehicle) = settings.vehicle.unwrap();
        assert_eq!(vehicle, mine);
        assert!(matches!(source, VehicleSource::File(_)));
        let settings = parse("vehicle = \"my-car.toml\"", &config, None).unwrap();
        assert_eq!(settings.vehicle.unwrap().1, mine);
    }
}
