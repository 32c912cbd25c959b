//! Bump files: the built-in presets (`presets/bumps/*.toml`, embedded in the binary), user bump
//! files in the same format, and bump profiles read from CSV files of `x,height` pairs.
//!
//! A bump file names the shape and gives exactly that shape's inputs (the keys of
//! [`Shape::inputs`]), with a description and where its numbers come from:
//!
//! ```toml
//! name = "es-crossing-50"
//! description = "Spanish raised crossing for 50 km/h"
//! source = "Orden FOM/3053/2008, Anejo 3.3.2.1"
//! design_speed_kmh = 50.0     # optional
//! shape = "flat-top"
//! height_m = 0.10
//! ramp_length_m = 2.5
//! plateau_length_m = 4.0
//! ramp_shape = "straight"
//! ```
//!
//! A `profile` bump names its CSV with `file = "bump.csv"`, relative to the bump file.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::error::{Error, Result};
use crate::model::road::{Bump, Lateral, Side};
use crate::model::road::{InputKey, InputKind, InputValue, RampShape, Shape};
use crate::presets::{line_of_key, toml_error};
use crate::profile_csv::{CsvOptions, ProfileCsv, read_profile_csv};

/// The built-in bump presets, in listing order, with the text of their files.
pub const BUILTIN_BUMPS: &[(&str, &str)] = &[
    (
        "paper-4m-6cm",
        include_str!("../presets/bumps/paper-4m-6cm.toml"),
    ),
    (
        "paper-10x90",
        include_str!("../presets/bumps/paper-10x90.toml"),
    ),
    (
        "paper-5x60",
        include_str!("../presets/bumps/paper-5x60.toml"),
    ),
    (
        "paper-7x60",
        include_str!("../presets/bumps/paper-7x60.toml"),
    ),
    (
        "es-crossing-30",
        include_str!("../presets/bumps/es-crossing-30.toml"),
    ),
    (
        "es-crossing-40",
        include_str!("../presets/bumps/es-crossing-40.toml"),
    ),
    (
        "es-crossing-50",
        include_str!("../presets/bumps/es-crossing-50.toml"),
    ),
    ("watts-75", include_str!("../presets/bumps/watts-75.toml")),
    ("watts-100", include_str!("../presets/bumps/watts-100.toml")),
    (
        "us-hump-12ft",
        include_str!("../presets/bumps/us-hump-12ft.toml"),
    ),
    (
        "seminole-flat-top",
        include_str!("../presets/bumps/seminole-flat-top.toml"),
    ),
    (
        "flat-top-75mm",
        include_str!("../presets/bumps/flat-top-75mm.toml"),
    ),
    (
        "pr32-bus-cushion",
        include_str!("../presets/bumps/pr32-bus-cushion.toml"),
    ),
    (
        "berlin-cushion",
        include_str!("../presets/bumps/berlin-cushion.toml"),
    ),
    (
        "uk-cushion-1900",
        include_str!("../presets/bumps/uk-cushion-1900.toml"),
    ),
];

/// A named bump with what it is and where its numbers come from.
#[derive(Debug, Clone, PartialEq)]
pub struct BumpPreset {
    /// Short name (`watts-75`), what `--bump` takes.
    pub name: String,
    /// One line saying what the bump is.
    pub description: String,
    /// Where the numbers come from.
    pub source: String,
    /// The speed the bump is designed for, when its source gives one (km/h).
    pub design_speed_kmh: Option<f64>,
    /// The bump itself: its profile along the road.
    pub bump: Bump,
    /// How it extends across the road: full width (every bump of the paper, and the default
    /// when a file does not say), a cushion or one side. Only the full-vehicle model can
    /// cross a bump that is not full width.
    pub lateral: Lateral,
}

impl BumpPreset {
    /// The bump for the half-car, which needs a full-width bump: a cushion or a one-sided bump
    /// is refused with a message naming the full-vehicle model, never run as full width.
    pub fn full_width_bump(&self) -> Result<Bump> {
        if self.lateral.is_full_width() {
            Ok(self.bump.clone())
        } else {
            Err(Error::input(
                "bump",
                format!(
                    "`{}` is a {} bump, narrower than the road: the half-car cannot cross it; use the full-vehicle model (--model full)",
                    self.name,
                    self.lateral.name()
                ),
            ))
        }
    }
}

/// Names of the built-in presets.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN_BUMPS.iter().map(|&(name, _)| name).collect()
}

fn builtin_path(name: &str) -> PathBuf {
    PathBuf::from(format!("presets/bumps/{name}.toml"))
}

/// Every built-in preset, parsed.
pub fn builtin_bumps() -> Vec<BumpPreset> {
    BUILTIN_BUMPS
        .iter()
        .map(|&(name, text)| {
            parse_bump(text, &builtin_path(name)).expect("built-in bump files are tested")
        })
        .collect()
}

/// A built-in preset by name (case-insensitive).
pub fn bump_preset(name: &str) -> Result<BumpPreset> {
    BUILTIN_BUMPS
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(name.trim()))
        .map(|&(n, text)| parse_bump(text, &builtin_path(n)))
        .unwrap_or_else(|| {
            Err(Error::input(
                "bump",
                format!(
                    "unknown bump `{name}`; use one of {} or a path to a bump .toml file",
                    builtin_names().join(", ")
                ),
            ))
        })
}

/// A preset name or a path to a bump file: a value that looks like a path (has a separator or
/// ends in `.toml`) is read as a file.
pub fn resolve_bump(spec: &str) -> Result<BumpPreset> {
    let path = Path::new(spec);
    let looks_like_path = spec.contains(std::path::MAIN_SEPARATOR)
        || spec.contains('/')
        || path.extension().is_some_and(|e| e == "toml");
    if looks_like_path {
        load_bump_file(path)
    } else {
        bump_preset(spec)
    }
}

/// A bump file's text for `bump` (a shape with dimensions, not a measured profile), in the
/// form [`parse_bump`] reads: `name`, `description`, `source`, `shape` and the shape's inputs
/// in metres, so that `--bump FILE` gives the same bump back. `None` for a profile, whose
/// points are in their own CSV file.
pub fn bump_to_toml(name: &str, description: &str, source: &str, bump: &Bump) -> Option<String> {
    let shape = bump.shape();
    if shape == crate::model::road::Shape::Profile {
        return None;
    }
    let quoted = |text: &str| toml::Value::String(text.to_string()).to_string();
    let mut text = format!(
        "name = {}\ndescription = {}\nsource = {}\nshape = {}\n",
        quoted(name),
        quoted(description),
        quoted(source),
        quoted(shape.name())
    );
    for input in shape.inputs() {
        match bump.input(input.key)? {
            InputValue::Length(v) => text.push_str(&format!(
                "{} = {}\n",
                input.key.as_str(),
                toml::Value::Float(v)
            )),
            InputValue::Choice(choice) => {
                text.push_str(&format!("{} = {}\n", input.key.as_str(), quoted(choice)))
            }
            InputValue::File(_) => return None,
        }
    }
    Some(text)
}

/// Reads and checks a bump file.
pub fn load_bump_file(path: &Path) -> Result<BumpPreset> {
    let text = crate::files::read_text(path, "bump file")?;
    parse_bump(&text, path)
}

/// The keys of a bump file, every shape's inputs optional here: which are required depends on
/// the shape, checked in [`parse_bump`].
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BumpFile {
    name: String,
    description: String,
    source: String,
    design_speed_kmh: Option<Typed>,
    shape: String,
    length_m: Option<Typed>,
    height_m: Option<Typed>,
    ramp_length_m: Option<Typed>,
    plateau_length_m: Option<Typed>,
    ramp_shape: Option<String>,
    file: Option<String>,
    width: Option<String>,
    plateau_width_m: Option<f64>,
    side_ramp_ratio: Option<f64>,
    side: Option<String>,
}

/// A length or speed in a bump file: a number in the key's unit (`height_m = 0.1`,
/// `design_speed_kmh = 30`) or text with a unit (`height_m = "4in"`, `design_speed_kmh =
/// "20mph"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum Typed {
    Number(f64),
    Text(String),
}

impl Typed {
    /// The length as typed; plain numbers are metres.
    fn length(&self, field: &str) -> Result<crate::units::Quantity> {
        match self {
            &Typed::Number(v) => Ok(crate::units::Quantity {
                si: v,
                unit: "m",
                factor: 1.0,
                typed: v,
            }),
            Typed::Text(text) => crate::units::parse_length(field, text),
        }
    }

    /// The speed as typed; plain numbers are km/h.
    fn speed(&self, field: &str) -> Result<crate::units::Quantity> {
        match self {
            &Typed::Number(v) => Ok(crate::units::Quantity {
                si: crate::model::scenario::kmh_to_mps(v),
                unit: "km/h",
                factor: crate::model::scenario::kmh_to_mps(1.0),
                typed: v,
            }),
            Typed::Text(text) => crate::units::parse_speed(field, text),
        }
    }
}

impl BumpFile {
    fn length(&self, key: InputKey) -> Option<&Typed> {
        match key {
            InputKey::LengthM => self.length_m.as_ref(),
            InputKey::HeightM => self.height_m.as_ref(),
            InputKey::RampLengthM => self.ramp_length_m.as_ref(),
            InputKey::PlateauLengthM => self.plateau_length_m.as_ref(),
            InputKey::RampShape | InputKey::File => None,
        }
    }

    /// The shape keys that are present.
    fn present_keys(&self) -> Vec<InputKey> {
        let mut keys = Vec::new();
        for (key, present) in [
            (InputKey::LengthM, self.length_m.is_some()),
            (InputKey::HeightM, self.height_m.is_some()),
            (InputKey::RampLengthM, self.ramp_length_m.is_some()),
            (InputKey::PlateauLengthM, self.plateau_length_m.is_some()),
            (InputKey::RampShape, self.ramp_shape.is_some()),
            (InputKey::File, self.file.is_some()),
        ] {
            if present {
                keys.push(key);
            }
        }
        keys
    }
}

/// Parses and checks the text of a bump file; `path` is used in messages and to find a
/// profile's CSV file.
pub fn parse_bump(text: &str, path: &Path) -> Result<BumpPreset> {
    let file: BumpFile = toml::from_str(text).map_err(|e| toml_error(text, path, &e))?;
    let at_key = |key: &str, message: String| Error::File {
        path: path.to_path_buf(),
        line: line_of_key(text, key),
        message: format!("key `{key}`: {message}"),
    };
    let shape = Shape::from_name(&file.shape).map_err(|e| match e {
        Error::Input { message, .. } => at_key("shape", message),
        other => other,
    })?;
    let inputs = shape.inputs();
    for key in file.present_keys() {
        if !inputs.iter().any(|i| i.key == key) {
            return Err(at_key(
                key.as_str(),
                format!("does not apply to a {} bump", shape.name()),
            ));
        }
    }
    let missing = |key: InputKey| Error::File {
        path: path.to_path_buf(),
        line: None,
        message: format!("missing key `{key}`, required for a {} bump", shape.name()),
    };
    // Each input: present, and within its own range; the bump as a whole is checked after.
    let mut values = Vec::new();
    for input in inputs {
        let value = match input.kind {
            InputKind::Length { min_m, max_m, .. } => {
                let key_error = |e: Error| match e {
                    Error::Input { message, .. } => at_key(input.key.as_str(), message),
                    other => other,
                };
                let typed = file.length(input.key).ok_or_else(|| missing(input.key))?;
                let q = typed.length(input.field).map_err(key_error)?;
                // A value typed with a unit is refused in that unit.
                if q.unit != "m" {
                    q.check_range(input.field, min_m, max_m)
                        .map_err(key_error)?;
                }
                InputValue::Length(input.check_length(q.si).map_err(key_error)?)
            }
            InputKind::Choice { .. } => {
                let name = file
                    .ramp_shape
                    .as_deref()
                    .ok_or_else(|| missing(input.key))?;
                let ramp = RampShape::from_name(name).map_err(|e| match e {
                    Error::Input { message, .. } => at_key(input.key.as_str(), message),
                    other => other,
                })?;
                InputValue::Choice(ramp.name())
            }
            InputKind::File => {
                let name = file.file.as_deref().ok_or_else(|| missing(input.key))?;
                InputValue::File(name.to_string())
            }
        };
        values.push((input.key, value));
    }
    let keyed_error = |e: Error| match e {
        Error::Input { field, message } => {
            let key = inputs
                .iter()
                .find(|i| i.field == field)
                .map_or(field.as_str(), |i| i.key.as_str());
            at_key(key, message)
        }
        other => other,
    };
    let bump = if shape == Shape::Profile {
        let name = file.file.as_deref().unwrap_or_default();
        let csv = path.parent().unwrap_or(Path::new("")).join(name);
        load_profile_csv(&csv)?
    } else {
        Bump::from_inputs(shape, &values).map_err(keyed_error)?
    };
    let design_speed_kmh = match &file.design_speed_kmh {
        Some(typed) => {
            let key_error = |e: Error| match e {
                Error::Input { message, .. } => at_key("design_speed_kmh", message),
                other => other,
            };
            let q = typed.speed("design speed").map_err(key_error)?;
            if !(q.typed.is_finite() && q.typed > 0.0) {
                return Err(at_key(
                    "design_speed_kmh",
                    format!(
                        "{} {} is not allowed; it must be greater than 0 {}",
                        crate::error::num(q.typed),
                        q.unit,
                        q.unit
                    ),
                ));
            }
            Some(if q.unit == "km/h" {
                q.typed
            } else {
                crate::model::scenario::tidy(crate::model::scenario::mps_to_kmh(q.si))
            })
        }
        None => None,
    };
    let lateral = lateral_of(&file, &at_key)?;
    Ok(BumpPreset {
        name: file.name,
        description: file.description,
        source: file.source,
        design_speed_kmh,
        bump,
        lateral,
    })
}

/// The `width` keys of a bump file: `width = "full-width"` (the default), `"cushion"` with
/// `plateau_width_m` and `side_ramp_ratio`, or `"one-sided"` with `side`.
fn lateral_of(file: &BumpFile, at_key: &dyn Fn(&str, String) -> Error) -> Result<Lateral> {
    let width = file.width.as_deref().unwrap_or("full-width").trim();
    let not_for = |key: &str, present: bool| -> Result<()> {
        if present {
            Err(at_key(key, format!("does not apply to a {width} bump")))
        } else {
            Ok(())
        }
    };
    let lateral = match width {
        "full-width" => {
            not_for("plateau_width_m", file.plateau_width_m.is_some())?;
            not_for("side_ramp_ratio", file.side_ramp_ratio.is_some())?;
            not_for("side", file.side.is_some())?;
            Lateral::FullWidth
        }
        "cushion" => {
            not_for("side", file.side.is_some())?;
            let missing = |key: &str| at_key(key, "missing, required for a cushion".to_string());
            Lateral::Cushion {
                plateau_width_m: file
                    .plateau_width_m
                    .ok_or_else(|| missing("plateau_width_m"))?,
                side_ramp_ratio: file
                    .side_ramp_ratio
                    .ok_or_else(|| missing("side_ramp_ratio"))?,
            }
        }
        "one-sided" => {
            not_for("plateau_width_m", file.plateau_width_m.is_some())?;
            not_for("side_ramp_ratio", file.side_ramp_ratio.is_some())?;
            let side = file.side.as_deref().ok_or_else(|| {
                at_key("side", "missing, required for a one-sided bump".to_string())
            })?;
            Lateral::OneSided {
                side: Side::from_name(side).map_err(|e| at_key("side", e.to_string()))?,
            }
        }
        other => {
            return Err(at_key(
                "width",
                format!("`{other}` is not a width; use full-width, cushion or one-sided"),
            ));
        }
    };
    lateral.validate().map_err(|e| match e {
        Error::Input { field, message } => {
            let key = if field == "plateau width" {
                "plateau_width_m"
            } else {
                "side_ramp_ratio"
            };
            at_key(key, message)
        }
        other => other,
    })?;
    Ok(lateral)
}

/// Reads a bump profile from a CSV file (see [`parse_profile_csv`]).
pub fn load_profile_csv(path: &Path) -> Result<Bump> {
    Ok(Bump::profile_table(
        load_profile_csv_with(path, &CsvOptions::default())?.table,
    ))
}

/// Reads a bump profile from a CSV file as `options` say, with what was assumed to read it
/// (see [`crate::profile_csv`]).
pub fn load_profile_csv_with(path: &Path, options: &CsvOptions) -> Result<ProfileCsv> {
    let text = crate::files::read_text(path, "profile file")?;
    read_profile_csv(&text, path, options)
}

/// Parses a bump profile: one `x,height` pair per line, in metres, x strictly increasing, the
/// first and last height 0. Blank lines and lines starting with `#` are skipped, and so is a
/// first line that is not numbers (a header such as `x_m,height_m`); the separator, decimal
/// mark, columns and unit are found as [`crate::profile_csv`] describes. Errors name the file,
/// the line and the column.
pub fn parse_profile_csv(text: &str, path: &Path) -> Result<Bump> {
    Ok(Bump::profile_table(
        read_profile_csv(text, path, &CsvOptions::default())?.table,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_preset_parses_and_is_named_after_its_file() {
        let presets = builtin_bumps();
        assert_eq!(presets.len(), BUILTIN_BUMPS.len());
        for (preset, (name, _)) in presets.iter().zip(BUILTIN_BUMPS) {
            assert_eq!(&preset.name, name);
            assert!(!preset.source.is_empty() && !preset.description.is_empty());
            preset.bump.validate().unwrap();
        }
    }

    #[test]
    fn the_cushion_presets_have_the_widths_their_sources_give() {
        let pr32 = bump_preset("pr32-bus-cushion").unwrap();
        assert_eq!(
            pr32.lateral,
            Lateral::Cushion {
                plateau_width_m: 1.4,
                side_ramp_ratio: 4.0
            }
        );
        assert_eq!(pr32.bump.height_m(), 0.075);
        // On/off ramps 1:8.
        assert!((pr32.bump.length_m() - 2.0 * 0.6 - 2.5).abs() < 1e-12);
        let base = |name: &str| {
            let p = bump_preset(name).unwrap();
            p.lateral.base_width_m(p.bump.height_m()).unwrap()
        };
        assert!((base("pr32-bus-cushion") - 2.0).abs() < 1e-12);
        assert!((base("berlin-cushion") - 1.8).abs() < 1e-12);
        assert!((base("uk-cushion-1900") - 1.9).abs() < 1e-12);
        assert!((bump_preset("berlin-cushion").unwrap().bump.height_m() - 0.065).abs() < 1e-12);
        let flat = bump_preset("flat-top-75mm").unwrap();
        assert!(flat.lateral.is_full_width());
        assert_eq!(flat.bump, pr32.bump);
        // The half-car refuses a cushion rather than running it across the road.
        let message = pr32.full_width_bump().unwrap_err().to_string();
        assert!(message.contains("--model full"), "{message}");
        assert_eq!(flat.full_width_bump().unwrap(), flat.bump);
    }

    #[test]
    fn width_keys_are_checked_by_name() {
        let flat = "shape = \"flat-top\"\nheight_m = 0.075\nramp_length_m = 0.6\nplateau_length_m = 2.5\nramp_shape = \"straight\"\n";
        let parse =
            |extra: &str| parse_bump(&bump_file(&format!("{flat}{extra}")), Path::new("b.toml"));
        let message = parse("width = \"cushion\"\nplateau_width_m = 1.4\n")
            .unwrap_err()
            .to_string();
        assert!(message.contains("side_ramp_ratio"), "{message}");
        let message = parse("width = \"cushion\"\nplateau_width_m = 0.01\nside_ramp_ratio = 4\n")
            .unwrap_err()
            .to_string();
        assert!(message.contains("plateau_width_m"), "{message}");
        let message = parse("side = \"left\"\n").unwrap_err().to_string();
        assert!(message.contains("side"), "{message}");
        let message = parse("width = \"round\"\n").unwrap_err().to_string();
        assert!(message.contains("width"), "{message}");
        let one = parse("width = \"one-sided\"\nside = \"right\"\n").unwrap();
        assert_eq!(one.lateral, Lateral::OneSided { side: Side::Right });
    }

    fn bump_file(shape_keys: &str) -> String {
        format!("name = \"n\"\ndescription = \"d\"\nsource = \"s\"\n{shape_keys}")
    }

    #[test]
    fn dimensions_too_large_or_small_to_compute_with_are_refused_at_their_key() {
        // Found by the bump_toml fuzz checks on edge-case seeds: the circle of a 1e200 m bump
        // overflowed (NaN extent and area), a 1e200 m parabola became a block, a 1e-300 m cosine
        // hump had no area.
        let cases = [
            (
                "shape = \"circular\"\nlength_m = 1e200\nheight_m = 1.0\n",
                "length_m",
            ),
            (
                "shape = \"parabolic\"\nlength_m = 1e200\nheight_m = 1.0\n",
                "length_m",
            ),
            (
                "shape = \"cosine\"\nlength_m = 1e-300\nheight_m = 1e-301\n",
                "length_m",
            ),
            (
                "shape = \"flat-top\"\nheight_m = 0.1\nramp_length_m = 1.0\nplateau_length_m = 1e300\nramp_shape = \"straight\"\n",
                "plateau_length_m",
            ),
        ];
        for (keys, key) in cases {
            let text = bump_file(keys);
            let message = parse_bump(&text, Path::new("b.toml"))
                .unwrap_err()
                .to_string();
            let line = text.lines().position(|l| l.starts_with(key)).unwrap() + 1;
            assert!(
                message.starts_with(&format!("b.toml:{line}: key `{key}`:"))
                    && message.contains("it must be from"),
                "{keys}: {message}"
            );
        }
        let edge = bump_file("shape = \"circular\"\nlength_m = 200\nheight_m = 0.001\n");
        assert!(parse_bump(&edge, Path::new("b.toml")).is_ok());
    }

    #[test]
    fn a_flat_circular_bump_keeps_its_area() {
        // Found by the bump_toml fuzz checks: 2α − sin 2α cancelled to 0 for a 1 m × 1 nm bump.
        for (length_m, height_m) in [(1.0, 1e-3), (50.0, 1e-3), (200.0, 1e-3)] {
            let text = bump_file(&format!(
                "shape = \"circular\"\nlength_m = {length_m}\nheight_m = {height_m}\n"
            ));
            let bump = parse_bump(&text, Path::new("b.toml")).unwrap().bump;
            let area = bump.geometry().unwrap().area_m2();
            // A flat segment is a parabola to first order: 2/3 of length × height.
            let share = area / (length_m * height_m);
            assert!((share - 2.0 / 3.0).abs() < 1e-6, "{height_m}: {share}");
        }
    }

    #[test]
    fn a_profile_too_large_to_compute_with_is_refused_at_its_line() {
        // Found by the profile_csv fuzz target: 1e308 m then 0 m made the interpolation
        // overflow to -inf. Such heights are now outside the bounds, and refused at their line.
        let cases = [
            ("0.4,0\n1,0.5\n1.5,1e308\n5,0\n", 3),
            ("0,0\n1e-10,1e308\n2e-10,-1e308\n3e-10,0\n", 2),
        ];
        for (text, line) in cases {
            let message = parse_profile_csv(text, Path::new("p.csv"))
                .unwrap_err()
                .to_string();
            assert!(
                message.starts_with(&format!("p.csv:{line}:"))
                    && message.contains("heights must be from -1 m to 1 m"),
                "{text:?}: {message}"
            );
        }
        let message = parse_profile_csv("-1e308,0\n0,1\n1e308,0\n", Path::new("p.csv"))
            .unwrap_err()
            .to_string();
        assert!(message.starts_with("p.csv:"), "{message}");
        // The largest accepted profile is accepted.
        let bump = parse_profile_csv("0,0\n100,1\n200,0\n", Path::new("p.csv")).unwrap();
        assert_eq!(bump.length_m(), 200.0);
    }
}
