//! A speed bump: its shape and dimensions ([`Bump`]), its checked geometry ([`Geometry`]), the
//! inputs a form edits ([`Bump::input`], [`Bump::set_input`]) and the road input it gives in each
//! [`ProfileMode`].

use std::sync::Arc;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::model::road::circular::CircularSegment;
use crate::model::road::cosine::CosineHump;
use crate::model::road::flat_top::{FlatTop, RampShape};
use crate::model::road::inputs::{InputKey, InputKind, InputValue, Shape};
use crate::model::road::limits::VERTICAL_SLOPE;
use crate::model::road::parabolic::Parabola;
use crate::model::road::profile::{ProfileTable, SharedTable};
use crate::model::road::surface::RoadProfile;

/// How a circular bump is turned into a road input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(tag = "mode", rename_all = "lowercase")]
pub enum ProfileMode {
    /// The exact circular arc, sampled at every time step (the default).
    Exact,
    /// The paper's Simulink discretization: `points_per_half` chords per half of the bump, the
    /// wheel moving along each chord at the vehicle speed (paper eq. 11–12).
    Paper {
        /// Number of chords per half (the paper's N), at least 1.
        points_per_half: u32,
    },
}

impl ProfileMode {
    /// Largest N accepted for the paper profile; beyond this the polyline is indistinguishable
    /// from the arc at any time step the simulator uses.
    pub const MAX_POINTS: u32 = 10_000;

    /// Default segments per half for the paper profile: the paper's Fig. 2 example.
    pub const DEFAULT_POINTS: u32 = 3;

    /// Checks the mode's own parameters.
    pub fn validate(&self) -> Result<()> {
        match *self {
            ProfileMode::Exact => Ok(()),
            ProfileMode::Paper { points_per_half } => {
                if (1..=Self::MAX_POINTS).contains(&points_per_half) {
                    Ok(())
                } else {
                    Err(Error::input(
                        "points",
                        format!(
                            "{points_per_half} is not allowed; the paper profile needs 1 to {} segments per half",
                            Self::MAX_POINTS
                        ),
                    ))
                }
            }
        }
    }
}

/// A speed bump. Dimensions are in metres.
///
/// Serialized with its shape's name under `"shape"` and its dimensions beside it, as in the JSON
/// report.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "shape", rename_all = "kebab-case")]
pub enum Bump {
    /// A circular segment of chord `length_m` and height `height_m` (the paper's prefabricated
    /// modules and its 4 m × 6 cm example).
    Circular {
        /// Chord length L along the road (m).
        length_m: f64,
        /// Height H at the crest (m), at most L/2 (a semicircle).
        height_m: f64,
    },
    /// A parabolic hump, `z = 4H·x(L − x)/L²` (see [`Parabola`]).
    Parabolic {
        /// Length L along the road (m).
        length_m: f64,
        /// Height H at the crest (m), at most L/2.
        height_m: f64,
    },
    /// A cosine hump, `z = H/2·(1 − cos 2πx/L)` (see [`CosineHump`]).
    Cosine {
        /// Length L along the road (m).
        length_m: f64,
        /// Height H at the crest (m), at most L/2.
        height_m: f64,
    },
    /// A flat-top: ramp, plateau, ramp (see [`FlatTop`]); its length is `2 × ramp + plateau`.
    FlatTop {
        /// Plateau height H (m), at most the ramp length.
        height_m: f64,
        /// Length of each ramp (m).
        ramp_length_m: f64,
        /// Length of the plateau (m), 0 or more.
        plateau_length_m: f64,
        /// How the ramps rise.
        ramp_shape: RampShape,
    },
    /// A profile given point by point (see [`ProfileTable`]); shared, so cloning is cheap.
    #[serde(serialize_with = "serialize_table")]
    Profile(Arc<ProfileTable>),
}

fn serialize_table<S: serde::Serializer>(
    table: &Arc<ProfileTable>,
    serializer: S,
) -> Result<S::Ok, S::Error> {
    table.as_ref().serialize(serializer)
}

/// The geometry of any bump, built and checked: what [`Bump::geometry`] returns.
#[derive(Debug, Clone)]
pub enum Geometry {
    /// The paper's circular segment.
    Circular(CircularSegment),
    /// A parabolic hump.
    Parabolic(Parabola),
    /// A cosine hump.
    Cosine(CosineHump),
    /// A flat-top.
    FlatTop(FlatTop),
    /// A profile from points.
    Profile(Arc<ProfileTable>),
}

impl Geometry {
    /// Area between the bump and the road (m²).
    pub fn area_m2(&self) -> f64 {
        match self {
            Geometry::Circular(g) => g.area_m2(),
            Geometry::Parabolic(g) => g.area_m2(),
            Geometry::Cosine(g) => g.area_m2(),
            Geometry::FlatTop(g) => g.area_m2(),
            Geometry::Profile(g) => g.area_m2(),
        }
    }

    /// The steepest slope of the profile (rise over run) as reported: at most
    /// [`VERTICAL_SLOPE`], which stands for a vertical edge (a semicircle's, a circular
    /// ramp's of height equal to its length) or anything steeper than 1000:1.
    pub fn max_slope(&self) -> f64 {
        let slope = match self {
            Geometry::Circular(g) => g.max_slope(),
            Geometry::Parabolic(g) => g.max_slope(),
            Geometry::Cosine(g) => g.max_slope(),
            Geometry::FlatTop(g) => g.max_slope(),
            Geometry::Profile(g) => g.max_slope(),
        };
        // `min` also maps a NaN (0/0 at a semicircle's edge) to the vertical.
        slope.min(VERTICAL_SLOPE)
    }

    /// [`Geometry::max_slope`] in words: `12.0 %`, or `vertical` at [`VERTICAL_SLOPE`].
    pub fn max_slope_text(&self) -> String {
        let slope = self.max_slope();
        if slope >= VERTICAL_SLOPE {
            "vertical".to_string()
        } else {
            format!("{:.1} %", slope * 100.0)
        }
    }

    /// The exact profile as a road input.
    pub fn road_profile(&self) -> Box<dyn RoadProfile> {
        match self {
            Geometry::Circular(g) => Box::new(*g),
            Geometry::Parabolic(g) => Box::new(*g),
            Geometry::Cosine(g) => Box::new(*g),
            Geometry::FlatTop(g) => Box::new(*g),
            Geometry::Profile(g) => Box::new(SharedTable(g.clone())),
        }
    }
}

impl Bump {
    /// The paper's worked example: 4 m long, 6 cm high, for a 50 km/h road.
    pub const PAPER_EXAMPLE: Bump = Bump::Circular {
        length_m: 4.0,
        height_m: 0.06,
    };

    /// The bump of a shape with every input at its default; `None` for a profile, which needs a file.
    pub fn default_of(shape: Shape) -> Option<Bump> {
        let length = |key: InputKey| match shape.input(key).map(|i| i.kind) {
            Some(InputKind::Length { default_m, .. }) => default_m,
            _ => f64::NAN,
        };
        match shape {
            Shape::Circular => Some(Bump::Circular {
                length_m: length(InputKey::LengthM),
                height_m: length(InputKey::HeightM),
            }),
            Shape::Parabolic => Some(Bump::Parabolic {
                length_m: length(InputKey::LengthM),
                height_m: length(InputKey::HeightM),
            }),
            Shape::Cosine => Some(Bump::Cosine {
                length_m: length(InputKey::LengthM),
                height_m: length(InputKey::HeightM),
            }),
            Shape::FlatTop => Some(Bump::FlatTop {
                height_m: length(InputKey::HeightM),
                ramp_length_m: length(InputKey::RampLengthM),
                plateau_length_m: length(InputKey::PlateauLengthM),
                ramp_shape: RampShape::Straight,
            }),
            Shape::Profile => None,
        }
    }

    /// A bump from a checked profile table.
    pub fn profile_table(table: ProfileTable) -> Bump {
        Bump::Profile(Arc::new(table))
    }

    /// The shape of this bump.
    pub fn shape(&self) -> Shape {
        match self {
            Bump::Circular { .. } => Shape::Circular,
            Bump::Parabolic { .. } => Shape::Parabolic,
            Bump::Cosine { .. } => Shape::Cosine,
            Bump::FlatTop { .. } => Shape::FlatTop,
            Bump::Profile(_) => Shape::Profile,
        }
    }

    /// Builds and checks the geometry, naming the offending field and its allowed range.
    pub fn geometry(&self) -> Result<Geometry> {
        Ok(match *self {
            Bump::Circular { length_m, height_m } => {
                Geometry::Circular(CircularSegment::new(length_m, height_m)?)
            }
            Bump::Parabolic { length_m, height_m } => {
                Geometry::Parabolic(Parabola::new(length_m, height_m)?)
            }
            Bump::Cosine { length_m, height_m } => {
                Geometry::Cosine(CosineHump::new(length_m, height_m)?)
            }
            Bump::FlatTop {
                height_m,
                ramp_length_m,
                plateau_length_m,
                ramp_shape,
            } => Geometry::FlatTop(FlatTop::new(
                height_m,
                ramp_length_m,
                plateau_length_m,
                ramp_shape,
            )?),
            Bump::Profile(ref table) => Geometry::Profile(table.clone()),
        })
    }

    /// Checks the dimensions, naming the offending field and its allowed range.
    pub fn validate(&self) -> Result<()> {
        self.geometry().map(|_| ())
    }

    /// Length of the bump along the road (m).
    pub fn length_m(&self) -> f64 {
        match self {
            Bump::Circular { length_m, .. }
            | Bump::Parabolic { length_m, .. }
            | Bump::Cosine { length_m, .. } => *length_m,
            Bump::FlatTop {
                ramp_length_m,
                plateau_length_m,
                ..
            } => 2.0 * ramp_length_m + plateau_length_m,
            Bump::Profile(table) => table.length_m(),
        }
    }

    /// Height of the bump's crest (m).
    pub fn height_m(&self) -> f64 {
        match self {
            Bump::Circular { height_m, .. }
            | Bump::Parabolic { height_m, .. }
            | Bump::Cosine { height_m, .. }
            | Bump::FlatTop { height_m, .. } => *height_m,
            Bump::Profile(table) => table.height_m(),
        }
    }

    /// The road input a wheel sees, in the given mode. The paper's discretization applies to
    /// the circular bump only.
    pub fn profile(&self, mode: ProfileMode) -> Result<Box<dyn RoadProfile>> {
        mode.validate()?;
        let geometry = self.geometry()?;
        match (geometry, mode) {
            (geometry, ProfileMode::Exact) => Ok(geometry.road_profile()),
            (Geometry::Circular(segment), ProfileMode::Paper { points_per_half }) => {
                Ok(Box::new(segment.paper_polyline(points_per_half)))
            }
            (_, ProfileMode::Paper { .. }) => Err(Error::input(
                "profile",
                format!(
                    "the paper profile discretizes the paper's circular bump; a {} bump takes the exact profile only",
                    self.shape().name()
                ),
            )),
        }
    }

    /// The value of one of the shape's inputs ([`Shape::inputs`]) by key, `None` when the shape
    /// has no such input.
    pub fn input(&self, key: InputKey) -> Option<InputValue> {
        use InputKey::{
            File as FileKey, HeightM, LengthM, PlateauLengthM, RampLengthM,
            RampShape as RampShapeKey,
        };
        use InputValue::{Choice, File, Length};
        match (self, key) {
            (
                Bump::Circular { length_m, .. }
                | Bump::Parabolic { length_m, .. }
                | Bump::Cosine { length_m, .. },
                LengthM,
            ) => Some(Length(*length_m)),
            (
                Bump::Circular { height_m, .. }
                | Bump::Parabolic { height_m, .. }
                | Bump::Cosine { height_m, .. }
                | Bump::FlatTop { height_m, .. },
                HeightM,
            ) => Some(Length(*height_m)),
            (Bump::FlatTop { ramp_length_m, .. }, RampLengthM) => Some(Length(*ramp_length_m)),
            (
                Bump::FlatTop {
                    plateau_length_m, ..
                },
                PlateauLengthM,
            ) => Some(Length(*plateau_length_m)),
            (Bump::FlatTop { ramp_shape, .. }, RampShapeKey) => Some(Choice(ramp_shape.name())),
            (Bump::Profile(table), FileKey) => Some(File(table.source.clone())),
            _ => None,
        }
    }

    /// Sets one input by key after checking it and the whole bump; on error the bump is
    /// unchanged. A profile's points cannot be set here: load a file with
    /// [`crate::bumps::load_profile_csv`].
    pub fn set_input(&mut self, key: InputKey, value: InputValue) -> Result<()> {
        let mut next = self.clone();
        next.write_input(key, value)?;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// A bump of the given shape from its inputs by key; inputs not given keep their defaults.
    /// The whole bump is checked once every input is in place, so the order does not matter.
    /// Not for a profile (load a file with [`crate::bumps::load_profile_csv`]).
    pub fn from_inputs(shape: Shape, values: &[(InputKey, InputValue)]) -> Result<Bump> {
        let mut bump = Bump::default_of(shape).ok_or_else(|| {
            Error::input(
                "shape",
                "a profile bump is read from a file, not built from inputs",
            )
        })?;
        for (key, value) in values {
            bump.write_input(*key, value.clone())?;
        }
        bump.validate()?;
        Ok(bump)
    }

    /// Writes one input after checking it against its own range; limits that depend on other
    /// inputs are left to [`Bump::validate`].
    fn write_input(&mut self, key: InputKey, value: InputValue) -> Result<()> {
        let shape = self.shape();
        let input = shape.input(key).ok_or_else(|| {
            let keys: Vec<&str> = shape.inputs().iter().map(|i| i.key.as_str()).collect();
            Error::input(
                "bump",
                format!(
                    "a {} bump has no input `{key}`; its inputs are {}",
                    shape.name(),
                    keys.join(", ")
                ),
            )
        })?;
        match (input.kind, value, self) {
            (InputKind::Length { .. }, InputValue::Length(v), bump) => {
                let v = input.check_length(v)?;
                match (bump, key) {
                    (
                        Bump::Circular { length_m, .. }
                        | Bump::Parabolic { length_m, .. }
                        | Bump::Cosine { length_m, .. },
                        InputKey::LengthM,
                    ) => *length_m = v,
                    (
                        Bump::Circular { height_m, .. }
                        | Bump::Parabolic { height_m, .. }
                        | Bump::Cosine { height_m, .. }
                        | Bump::FlatTop { height_m, .. },
                        InputKey::HeightM,
                    ) => *height_m = v,
                    (Bump::FlatTop { ramp_length_m, .. }, InputKey::RampLengthM) => {
                        *ramp_length_m = v
                    }
                    (
                        Bump::FlatTop {
                            plateau_length_m, ..
                        },
                        InputKey::PlateauLengthM,
                    ) => *plateau_length_m = v,
                    _ => unreachable!("every length input of a shape is matched above"),
                }
            }
            (
                InputKind::Choice { .. },
                InputValue::Choice(name),
                Bump::FlatTop { ramp_shape, .. },
            ) => {
                *ramp_shape = RampShape::from_name(name)?;
            }
            (kind, value, _) => {
                return Err(Error::input(
                    input.field,
                    format!("{value:?} does not fit this input ({kind:?})"),
                ));
            }
        }
        Ok(())
    }

    /// This bump turned into another shape, keeping what carries over (length and height between
    /// the humps, the height into a flat-top, the total length and height out of one) and
    /// taking the shape's defaults for the rest, or the shape's default bump when the result
    /// would not be valid. `None` for a profile, which needs a file.
    pub fn with_shape(&self, shape: Shape) -> Option<Bump> {
        if shape == self.shape() {
            return Some(self.clone());
        }
        let default = Bump::default_of(shape)?;
        let (length_m, height_m) = (self.length_m(), self.height_m());
        let converted = match default {
            Bump::Circular { .. } => Bump::Circular { length_m, height_m },
            Bump::Parabolic { .. } => Bump::Parabolic { length_m, height_m },
            Bump::Cosine { .. } => Bump::Cosine { length_m, height_m },
            Bump::FlatTop {
                ramp_length_m,
                plateau_length_m,
                ramp_shape,
                ..
            } => Bump::FlatTop {
                height_m,
                ramp_length_m,
                plateau_length_m,
                ramp_shape,
            },
            Bump::Profile(_) => return None,
        };
        Some(if converted.validate().is_ok() {
            converted
        } else {
            default
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_bumps_hold_the_declared_defaults_and_are_valid() {
        for shape in Shape::ALL {
            let Some(bump) = Bump::default_of(shape) else {
                assert_eq!(shape, Shape::Profile);
                continue;
            };
            bump.validate().unwrap();
            assert_eq!(bump.shape(), shape);
            for input in shape.inputs() {
                let expected = match input.kind {
                    InputKind::Length { default_m, .. } => InputValue::Length(default_m),
                    InputKind::Choice { default, .. } => InputValue::Choice(default),
                    InputKind::File => unreachable!(),
                };
                assert_eq!(bump.input(input.key), Some(expected), "{}", input.key);
            }
        }
        assert_eq!(Bump::default_of(Shape::Circular), Some(Bump::PAPER_EXAMPLE));
    }

    #[test]
    fn names_round_trip() {
        for shape in Shape::ALL {
            assert_eq!(Shape::from_name(shape.name()).unwrap(), shape);
        }
        for ramp in RampShape::ALL {
            assert_eq!(RampShape::from_name(ramp.name()).unwrap(), ramp);
        }
        assert!(
            Shape::from_name("square")
                .unwrap_err()
                .to_string()
                .contains("flat-top")
        );
    }
}
