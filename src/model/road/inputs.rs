//! The shapes a bump can take and the inputs of each, as a form (the terminal UI, the command
//! line, a bump file) is generated from them: one [`ShapeInput`] per field, keyed by an
//! [`InputKey`].

use std::fmt;

use serde::Serialize;

use crate::error::{Error, Result, at_least, at_most, require_finite};
use crate::model::road::flat_top::{MIN_RAMP_LENGTH_M, RampShape};
use crate::model::road::limits::{
    MAX_BUMP_HEIGHT_M, MAX_BUMP_LENGTH_M, MIN_BUMP_HEIGHT_M, MIN_BUMP_LENGTH_M,
};

/// The shapes a bump can take, in the order forms list them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Shape {
    /// The paper's circular segment.
    Circular,
    /// `z = 4H·x(L − x)/L²`.
    Parabolic,
    /// `z = H/2·(1 − cos 2πx/L)`.
    Cosine,
    /// Ramp, plateau, ramp.
    FlatTop,
    /// Points read from a file.
    Profile,
}

/// The key of a shape input: how the model, bump files and JSON name it. Written as text in
/// one place only, [`InputKey::as_str`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum InputKey {
    /// The length along the road of a hump (m).
    LengthM,
    /// The height of a hump's crest or a flat-top's plateau (m).
    HeightM,
    /// The length of each of a flat-top's ramps (m).
    RampLengthM,
    /// The length of a flat-top's plateau (m).
    PlateauLengthM,
    /// How a flat-top's ramps rise.
    RampShape,
    /// The file a profile's points come from.
    File,
}

impl InputKey {
    /// Every key, in the order the shapes list their inputs.
    pub const ALL: [InputKey; 6] = [
        InputKey::LengthM,
        InputKey::HeightM,
        InputKey::RampLengthM,
        InputKey::PlateauLengthM,
        InputKey::RampShape,
        InputKey::File,
    ];

    /// The key as bump files and JSON reports write it (`ramp_length_m`).
    pub const fn as_str(self) -> &'static str {
        match self {
            InputKey::LengthM => "length_m",
            InputKey::HeightM => "height_m",
            InputKey::RampLengthM => "ramp_length_m",
            InputKey::PlateauLengthM => "plateau_length_m",
            InputKey::RampShape => "ramp_shape",
            InputKey::File => "file",
        }
    }

    /// The key written as `text` ([`InputKey::as_str`]), exactly.
    pub fn from_text(text: &str) -> Option<InputKey> {
        InputKey::ALL.into_iter().find(|key| key.as_str() == text)
    }
}

impl fmt::Display for InputKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Serialize for InputKey {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

/// What a form field holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InputKind {
    /// A length in metres: at least (or above, when `min_inclusive` is false) `min_m`, at most
    /// `max_m` (infinite when the only upper limit depends on other fields; see
    /// [`ShapeInput::range`]).
    Length {
        /// The default value (m).
        default_m: f64,
        /// Lower limit (m).
        min_m: f64,
        /// Whether `min_m` itself is allowed.
        min_inclusive: bool,
        /// Upper limit (m).
        max_m: f64,
    },
    /// One of a fixed list of names.
    Choice {
        /// The names allowed.
        options: &'static [&'static str],
        /// The default name.
        default: &'static str,
    },
    /// A path to a CSV file of `x,height` pairs in metres (load it with
    /// [`crate::bumps::load_profile_csv`]).
    File,
}

/// One input of a shape, as a form shows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeInput {
    /// Key in JSON reports and bump files (`ramp_length_m`), and for
    /// [`Bump::input`](crate::model::road::bump::Bump::input).
    pub key: InputKey,
    /// Name in messages and forms (`ramp length`); a front end maps it to its own words (the
    /// command line to its flag, `--ramp-length`).
    pub field: &'static str,
    /// Unit for display (`m`, or empty).
    pub unit: &'static str,
    /// What the field holds, its default and its static range.
    pub kind: InputKind,
    /// The allowed range in words, including limits that depend on other fields.
    pub range: &'static str,
}

impl ShapeInput {
    /// Checks a candidate length against this input's static range (limits that depend on other
    /// fields are checked by [`Bump::validate`](crate::model::road::bump::Bump::validate)).
    pub fn check_length(&self, value_m: f64) -> Result<f64> {
        require_finite(self.field, value_m)?;
        if let InputKind::Length { min_m, max_m, .. } = self.kind
            && !(at_least(value_m, min_m) && at_most(value_m, max_m))
        {
            let nearest = if value_m < min_m { min_m } else { max_m };
            return Err(Error::input(
                self.field,
                format!(
                    "{} m is not allowed; it must be {}",
                    crate::error::num_apart(value_m, nearest),
                    self.range
                ),
            ));
        }
        Ok(value_m)
    }
}

/// A value of a [`ShapeInput`].
#[derive(Debug, Clone, PartialEq)]
pub enum InputValue {
    /// A length (m).
    Length(f64),
    /// One of the names of an [`InputKind::Choice`].
    Choice(&'static str),
    /// The source of a profile (its file name); read only.
    File(String),
}

const fn length_input(
    key: InputKey,
    field: &'static str,
    default_m: f64,
    (min_m, max_m): (f64, f64),
    range: &'static str,
) -> ShapeInput {
    ShapeInput {
        key,
        field,
        unit: "m",
        kind: InputKind::Length {
            default_m,
            min_m,
            min_inclusive: true,
            max_m,
        },
        range,
    }
}

/// Length and height of the humps, defaulting to the paper's 4 m × 6 cm example.
const HUMP_INPUTS: &[ShapeInput] = &[
    length_input(
        InputKey::LengthM,
        "length",
        4.0,
        (MIN_BUMP_LENGTH_M, MAX_BUMP_LENGTH_M),
        "from 0.05 m to 200 m",
    ),
    length_input(
        InputKey::HeightM,
        "height",
        0.06,
        (MIN_BUMP_HEIGHT_M, MAX_BUMP_HEIGHT_M),
        "from 0.001 m to 1 m, and at most length/2",
    ),
];

/// The flat-top's inputs, defaulting to the Spanish raised crossing for 50 km/h
/// (Orden FOM/3053/2008: 10 cm high, 4 m plateau, 2.5 m straight ramps).
const FLAT_TOP_INPUTS: &[ShapeInput] = &[
    length_input(
        InputKey::HeightM,
        "height",
        0.10,
        (MIN_BUMP_HEIGHT_M, MAX_BUMP_HEIGHT_M),
        "from 0.001 m to 1 m, and at most the ramp length",
    ),
    length_input(
        InputKey::RampLengthM,
        "ramp length",
        2.5,
        (MIN_RAMP_LENGTH_M, MAX_BUMP_LENGTH_M / 2.0),
        "from 0.01 m to 100 m, and at least the height",
    ),
    length_input(
        InputKey::PlateauLengthM,
        "plateau length",
        4.0,
        (0.0, MAX_BUMP_LENGTH_M),
        "from 0 m to 200 m, the whole flat-top at most 200 m",
    ),
    ShapeInput {
        key: InputKey::RampShape,
        field: "ramp shape",
        unit: "",
        kind: InputKind::Choice {
            options: RampShape::NAMES,
            default: "straight",
        },
        range: "straight, circular, parabolic or cosine",
    },
];

const PROFILE_INPUTS: &[ShapeInput] = &[ShapeInput {
    key: InputKey::File,
    field: "profile file",
    unit: "",
    kind: InputKind::File,
    range: "a CSV file of x,height pairs in metres, x increasing, starting and ending at height 0",
}];

impl Shape {
    /// Every shape, in the order forms list them.
    pub const ALL: [Shape; 5] = [
        Shape::Circular,
        Shape::Parabolic,
        Shape::Cosine,
        Shape::FlatTop,
        Shape::Profile,
    ];

    /// The name used in files, in JSON (`"shape"`) and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Circular => "circular",
            Shape::Parabolic => "parabolic",
            Shape::Cosine => "cosine",
            Shape::FlatTop => "flat-top",
            Shape::Profile => "profile",
        }
    }

    /// A one-line description.
    pub fn description(self) -> &'static str {
        match self {
            Shape::Circular => "circular segment from length and height (the paper's bump)",
            Shape::Parabolic => "parabola z = 4H·x(L − x)/L²",
            Shape::Cosine => "cosine z = H/2·(1 − cos 2πx/L)",
            Shape::FlatTop => "ramp, plateau, ramp (speed table, raised crossing)",
            Shape::Profile => "x,height points from a CSV file, joined by straight lines",
        }
    }

    /// The inputs of this shape, in form order.
    pub fn inputs(self) -> &'static [ShapeInput] {
        match self {
            Shape::Circular | Shape::Parabolic | Shape::Cosine => HUMP_INPUTS,
            Shape::FlatTop => FLAT_TOP_INPUTS,
            Shape::Profile => PROFILE_INPUTS,
        }
    }

    /// One input by key.
    pub fn input(self, key: InputKey) -> Option<&'static ShapeInput> {
        self.inputs().iter().find(|i| i.key == key)
    }

    /// A shape by name (case-insensitive).
    pub fn from_name(name: &str) -> Result<Shape> {
        Shape::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(name.trim()))
            .ok_or_else(|| {
                let names: Vec<&str> = Shape::ALL.iter().map(|s| s.name()).collect();
                Error::input(
                    "shape",
                    format!("`{name}` is not a shape; use one of {}", names.join(", ")),
                )
            })
    }
}
