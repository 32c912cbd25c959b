//! The checks behind the fuzz targets in `fuzz/` and the corpus replay in `tests/fuzz_corpus.rs`,
//! kept here so that both run exactly the same code. Not part of the API.
//!
//! Each check feeds arbitrary bytes (as text, invalid UTF-8 replaced) to one reader of user
//! text and panics when the reader panics or when what it accepted breaks a promise the rest of
//! bumpsim relies on: an accepted vehicle passes [`Vehicle::validate`] and reads back from what
//! is written for it, an accepted bump's road profile is finite over its extent, a parsed
//! quantity is finite, and a refusal is one line. Bounds are never restated here: the checks
//! call the library's own validation, so they follow it when the bounds change.

use std::borrow::Cow;
use std::path::{Component, Path};

use crate::bumps::{parse_bump, parse_profile_csv};
use crate::error::{Error, Result};
use crate::model::road::{Bump, ProfileMode, RoadProfile};
use crate::model::vehicle::Vehicle;
use crate::presets::{parse_validation_table, parse_vehicle, vehicle_to_toml};
use crate::units;

/// A check: panics when the reader it feeds misbehaves on these bytes.
pub type Check = fn(&[u8]);

/// Every fuzz target by name (its `fuzz/fuzz_targets/NAME.rs` and `fuzz/corpus/NAME/`), with its
/// check.
pub const TARGETS: &[(&str, Check)] = &[
    ("units", check_units),
    ("vehicle_toml", check_vehicle_toml),
    ("bump_toml", check_bump_toml),
    ("profile_csv", check_profile_csv),
    ("validation_toml", check_validation_toml),
];

/// The directory a fuzzed bump file claims to be in, so that `shape = "profile"` with
/// `file = "hump.csv"` finds a real profile. Only plain names below it are read (see
/// [`check_bump_toml`]).
const BUMP_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/profiles");

fn text(data: &[u8]) -> Cow<'_, str> {
    String::from_utf8_lossy(data)
}

/// A refusal is one line (what [`Error`] promises), whatever the input held.
fn assert_one_line(error: &Error) {
    let message = error.to_string();
    assert!(
        !message.contains(['\n', '\r']),
        "the message is not one line: {message:?}"
    );
}

fn assert_ok_or_one_line<T>(result: &Result<T>) {
    if let Err(error) = result {
        assert_one_line(error);
    }
}

/// The quantity parsers, each with a suffix of its base unit (whose factor is exactly 1).
type QuantityParser = fn(&str, &str) -> Result<f64>;
const QUANTITIES: &[(&str, QuantityParser, &str)] = &[
    ("length", units::parse_length_m, "m"),
    ("speed", units::parse_speed_mps, "m/s"),
    ("time", units::parse_time_s, "s"),
    ("frequency", units::parse_frequency_hz, "Hz"),
    ("acceleration", units::parse_acceleration_mps2, "m/s2"),
    ("number", units::parse_number, ""),
];

/// Every unit parser on the same text: a value is finite and reads back from its own shortest
/// form in the base unit; a refusal names the field; a count is within its range.
pub fn check_units(data: &[u8]) {
    let text = text(data);
    for &(field, parse, base_unit) in QUANTITIES {
        match parse(field, &text) {
            Ok(value) => {
                assert!(value.is_finite(), "{field} `{text}` gave {value}");
                let written = format!("{value}{base_unit}");
                let again = parse(field, &written);
                assert!(
                    again.as_ref().is_ok_and(|v| v.to_bits() == value.to_bits()),
                    "{field} `{text}` gave {value}, but `{written}` gives {again:?}"
                );
            }
            Err(error) => {
                assert_one_line(&error);
                assert!(
                    matches!(&error, Error::Input { field: f, .. } if f == field),
                    "{field} `{text}`: the refusal does not name the field: {error}"
                );
            }
        }
    }
    for (min, max) in [(1, 10), (0, u32::MAX), (7, 7)] {
        match units::parse_count("count", &text, min, max) {
            Ok(count) => {
                assert!((min..=max).contains(&count), "`{text}` gave {count}");
                assert_eq!(
                    units::parse_count("count", &count.to_string(), min, max),
                    Ok(count)
                );
            }
            Err(error) => assert_one_line(&error),
        }
    }
}

/// A vehicle file: an accepted vehicle validates, and the file bumpsim writes for it reads back
/// as the same vehicle.
pub fn check_vehicle_toml(data: &[u8]) {
    let text = text(data);
    let path = Path::new("fuzz.toml");
    let vehicle = match parse_vehicle(&text, path) {
        Ok(vehicle) => vehicle,
        Err(error) => return assert_one_line(&error),
    };
    if let Err(error) = vehicle.validate() {
        panic!("an accepted vehicle does not validate: {error}");
    }
    let written = vehicle_to_toml(&vehicle);
    match parse_vehicle(&written, path) {
        Ok(again) => assert!(
            same_vehicle(&again, &vehicle),
            "the vehicle changed on writing and reading back:\n{written}"
        ),
        Err(error) => panic!("the file written for an accepted vehicle is refused: {error}"),
    }
}

/// Equal, and with the same sign of every zero (a `-0.0` damping must stay as given).
fn same_vehicle(a: &Vehicle, b: &Vehicle) -> bool {
    a == b
        && a.parameter_values()
            .iter()
            .zip(b.parameter_values())
            .all(|(x, y)| x.to_bits() == y.to_bits())
}

/// A bump file: an accepted bump validates and its road profile is finite over its extent.
///
/// A profile bump reads its CSV from beside the file; only names that stay in `BUMP_DIR`
/// are tried, so the fuzzer cannot make the check read `/dev/zero` or a FIFO.
pub fn check_bump_toml(data: &[u8]) {
    let text = text(data);
    let stays_in_dir = |name: &str| {
        Path::new(name)
            .components()
            .all(|c| matches!(c, Component::Normal(_)))
    };
    let reads_elsewhere = toml::from_str::<toml::Table>(&text)
        .ok()
        .and_then(|table| table.get("file").cloned())
        .is_some_and(|file| file.as_str().is_none_or(|name| !stays_in_dir(name)));
    if reads_elsewhere {
        return;
    }
    let path = Path::new(BUMP_DIR).join("fuzz.toml");
    match parse_bump(&text, &path) {
        Ok(preset) => {
            if let Some(speed) = preset.design_speed_kmh {
                assert!(speed.is_finite() && speed > 0.0, "design speed {speed}");
            }
            check_bump(&preset.bump);
        }
        Err(error) => assert_one_line(&error),
    }
}

/// A profile CSV: an accepted profile validates and is finite over its extent.
pub fn check_profile_csv(data: &[u8]) {
    let text = text(data);
    let result = parse_profile_csv(&text, Path::new("fuzz.csv"));
    assert_ok_or_one_line(&result);
    if let Ok(bump) = result {
        check_bump(&bump);
    }
}

/// A validation file: every accepted row validates, and so does its bump.
pub fn check_validation_toml(data: &[u8]) {
    let text = text(data);
    let result = parse_validation_table(&text, Path::new("fuzz.toml"));
    assert_ok_or_one_line(&result);
    let Ok(table) = result else { return };
    assert!(!table.rows.is_empty(), "an accepted table has no rows");
    for row in &table.rows {
        if let Err(error) = row.validate() {
            panic!("an accepted row does not validate: {error}");
        }
        check_bump(&row.bump_geometry());
    }
}

/// What an accepted bump promises the simulator and the reports: it validates, its dimensions
/// and area are finite, and its road profile is finite, within its own lowest and highest point,
/// over an extent that is finite and positive, and zero off it. A shape also still has its shape:
/// it reaches its height at the middle and is low near its foot (a computation that overflows
/// can turn a hump into a block without any number becoming infinite).
fn check_bump(bump: &Bump) {
    let geometry = match bump.geometry() {
        Ok(geometry) => geometry,
        Err(error) => panic!("an accepted bump does not validate: {error}"),
    };
    let (length, height, area) = (bump.length_m(), bump.height_m(), geometry.area_m2());
    assert!(
        length.is_finite() && height.is_finite() && area.is_finite(),
        "length {length} m, height {height} m, area {area} m²: {bump:?}"
    );
    assert!(!geometry.max_slope().is_nan(), "max slope NaN: {bump:?}");
    if !matches!(bump, Bump::Profile(_)) {
        // A hump fills part of its bounding box; a circular segment between a parabola's
        // share (2/3, when flat) and a semicircle's (π/4).
        let share = area / (length * height);
        let (least, most) = match bump {
            Bump::Circular { .. } => (2.0 / 3.0, std::f64::consts::FRAC_PI_4),
            _ => (0.0, 1.0),
        };
        assert!(
            share > least * (1.0 - 1e-6) && share <= most * (1.0 + 1e-9),
            "area {area} m² is {share} of length × height: {bump:?}"
        );
    }
    let (low, high) = match bump {
        Bump::Profile(table) => table
            .points()
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(_, h)| {
                (lo.min(h), hi.max(h))
            }),
        _ => (0.0, height),
    };
    let profile = match bump.profile(ProfileMode::Exact) {
        Ok(profile) => profile,
        Err(error) => panic!("a valid bump has no profile: {error}"),
    };
    check_profile(profile.as_ref(), low, high, bump);
    let rise_m = match *bump {
        Bump::Profile(_) => None,
        Bump::FlatTop { ramp_length_m, .. } => Some(ramp_length_m),
        _ => Some(length / 2.0),
    };
    if let Some(rise_m) = rise_m {
        let crest = profile.height_m(length / 2.0);
        assert!(
            crest >= height * (1.0 - 1e-9),
            "height {crest} m at the middle, not the crest: {bump:?}"
        );
        let foot = profile.height_m(rise_m / 32.0);
        assert!(
            foot < height / 2.0,
            "height {foot} m at 1/32 of the rise, not near the road: {bump:?}"
        );
    }
    if bump.shape() == crate::model::road::Shape::Circular {
        match bump.profile(ProfileMode::Paper { points_per_half: 8 }) {
            Ok(paper) => check_profile(paper.as_ref(), low, high, bump),
            Err(error) => panic!("a valid circular bump has no paper profile: {error}"),
        }
    }
}

fn check_profile(profile: &dyn RoadProfile, low: f64, high: f64, bump: &Bump) {
    let extent = profile.extent_m();
    assert!(
        extent.is_finite() && extent > 0.0,
        "extent {extent} m: {bump:?}"
    );
    let feature = profile.shortest_feature_m();
    assert!(
        feature.is_finite() && feature > 0.0,
        "shortest feature {feature} m: {bump:?}"
    );
    assert!(!profile.max_slope().is_nan(), "max slope is NaN: {bump:?}");
    // Interpolation and the paper's chords may round past the extreme points by an ulp or two
    // (an absolute ulp for subnormal heights).
    let slack = 1e-12 * low.abs().max(high.abs()) + f64::MIN_POSITIVE;
    let (low, high) = (low - slack, high + slack);
    const SAMPLES: u32 = 64;
    let corners = profile.corners_m();
    let samples = (0..=SAMPLES).map(|i| extent * f64::from(i) / f64::from(SAMPLES));
    for s in samples.chain(corners) {
        let h = profile.height_m(s);
        assert!(
            h.is_finite() && (low..=high).contains(&h),
            "height {h} m at {s} m, outside {low}..={high} m: {bump:?}"
        );
    }
    for s in [-1.0, -f64::MIN_POSITIVE, extent * 2.0 + 1.0] {
        let h = profile.height_m(s);
        assert!(h == 0.0, "height {h} m at {s} m, off the bump: {bump:?}");
    }
}
