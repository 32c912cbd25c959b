//! Bump geometry (paper §3): the circular segment built from length and height, its exact profile,
//! and the paper's N-segments-per-half discretization; the other shapes live in
//! [`crate::model::shapes`].
//!
//! The simulator never looks at a bump's shape. It sees a [`RoadProfile`]: a height as a function
//! of the distance a wheel has travelled since it reached the bump. A new shape is a new
//! [`Bump`] variant that can build such a profile; nothing else changes.

use std::fmt::Debug;
use std::sync::Arc;

use serde::Serialize;

use crate::error::{Error, Result, at_most, num, require_range};
use crate::model::shapes::{
    CosineHump, FlatTop, InputKind, InputValue, Parabola, ProfileTable, RampShape, Shape,
};

/// A road profile as a wheel meets it: height above the road as a function of the distance `s`
/// travelled along it, with `s = 0` where the wheel first touches the bump.
pub trait RoadProfile: Debug + Send + Sync {
    /// Distance over which the profile can be non-zero (m); the wheel is on the bump for
    /// `extent_m() / v` seconds. Heights are zero for `s < 0` and `s > extent_m()`.
    fn extent_m(&self) -> f64;
    /// Height of the road surface under the wheel (m), zero off the bump.
    fn height_m(&self, s: f64) -> f64;
    /// The shortest stretch of the profile the time step must resolve (m): the simulator makes
    /// a wheel's passage over it span at least
    /// [`MIN_STEPS_ON_BUMP`](crate::model::simulate::MIN_STEPS_ON_BUMP) steps. The whole extent
    /// for a single hump (the default); a flat-top's ramp.
    fn shortest_feature_m(&self) -> f64 {
        self.extent_m()
    }
    /// An upper bound on the slope |dh/ds| (infinite when unknown, the default). The tyre
    /// enveloping filter uses it to narrow its search.
    fn max_slope(&self) -> f64 {
        f64::INFINITY
    }
    /// Distances where the slope jumps (corners), in increasing order; none by default. The
    /// tyre enveloping filter evaluates the profile exactly there.
    fn corners_m(&self) -> Vec<f64> {
        Vec::new()
    }
}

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

/// A profile table as a road input, without copying its points.
#[derive(Debug)]
struct SharedTable(Arc<ProfileTable>);

impl RoadProfile for SharedTable {
    fn extent_m(&self) -> f64 {
        self.0.polyline().extent_m()
    }

    fn height_m(&self, s: f64) -> f64 {
        self.0.polyline().height_m(s)
    }

    fn max_slope(&self) -> f64 {
        self.0.polyline().max_slope()
    }

    fn corners_m(&self) -> Vec<f64> {
        self.0.polyline().corners_m()
    }
}

impl Bump {
    /// The paper's worked example: 4 m long, 6 cm high, for a 50 km/h road.
    pub const PAPER_EXAMPLE: Bump = Bump::Circular {
        length_m: 4.0,
        height_m: 0.06,
    };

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
    pub fn input(&self, key: &str) -> Option<InputValue> {
        use InputValue::{Choice, File, Length};
        match (self, key) {
            (
                Bump::Circular { length_m, .. }
                | Bump::Parabolic { length_m, .. }
                | Bump::Cosine { length_m, .. },
                "length_m",
            ) => Some(Length(*length_m)),
            (
                Bump::Circular { height_m, .. }
                | Bump::Parabolic { height_m, .. }
                | Bump::Cosine { height_m, .. }
                | Bump::FlatTop { height_m, .. },
                "height_m",
            ) => Some(Length(*height_m)),
            (Bump::FlatTop { ramp_length_m, .. }, "ramp_length_m") => Some(Length(*ramp_length_m)),
            (
                Bump::FlatTop {
                    plateau_length_m, ..
                },
                "plateau_length_m",
            ) => Some(Length(*plateau_length_m)),
            (Bump::FlatTop { ramp_shape, .. }, "ramp_shape") => Some(Choice(ramp_shape.name())),
            (Bump::Profile(table), "file") => Some(File(table.source.clone())),
            _ => None,
        }
    }

    /// Sets one input by key after checking it and the whole bump; on error the bump is
    /// unchanged. A profile's points cannot be set here: load a file with
    /// [`crate::bumps::load_profile_csv`].
    pub fn set_input(&mut self, key: &str, value: InputValue) -> Result<()> {
        let mut next = self.clone();
        next.write_input(key, value)?;
        next.validate()?;
        *self = next;
        Ok(())
    }

    /// A bump of the given shape from its inputs by key; inputs not given keep their defaults.
    /// The whole bump is checked once every input is in place, so the order does not matter.
    /// Not for a profile (load a file with [`crate::bumps::load_profile_csv`]).
    pub fn from_inputs(shape: Shape, values: &[(&str, InputValue)]) -> Result<Bump> {
        let mut bump = shape.default_bump().ok_or_else(|| {
            Error::input(
                "shape",
                "a profile bump is read from a file, not built from inputs",
            )
        })?;
        for (key, value) in values {
            bump.write_input(key, value.clone())?;
        }
        bump.validate()?;
        Ok(bump)
    }

    /// Writes one input after checking it against its own range; limits that depend on other
    /// inputs are left to [`Bump::validate`].
    fn write_input(&mut self, key: &str, value: InputValue) -> Result<()> {
        let shape = self.shape();
        let input = shape.input(key).ok_or_else(|| {
            let keys: Vec<&str> = shape.inputs().iter().map(|i| i.key).collect();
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
                        "length_m",
                    ) => *length_m = v,
                    (
                        Bump::Circular { height_m, .. }
                        | Bump::Parabolic { height_m, .. }
                        | Bump::Cosine { height_m, .. }
                        | Bump::FlatTop { height_m, .. },
                        "height_m",
                    ) => *height_m = v,
                    (Bump::FlatTop { ramp_length_m, .. }, "ramp_length_m") => *ramp_length_m = v,
                    (
                        Bump::FlatTop {
                            plateau_length_m, ..
                        },
                        "plateau_length_m",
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
        let default = shape.default_bump()?;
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

/// The geometry of a circular bump (paper Fig. 1): a circle of radius R cut by a chord of
/// length L, leaving a segment of height H; α is the half-angle the chord subtends at the centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CircularSegment {
    /// Chord length L (m).
    pub length_m: f64,
    /// Height H (m).
    pub height_m: f64,
    /// cos α, the non-trivial root of the paper's quadratic (eq. 7–8).
    pub cos_alpha: f64,
    /// α (rad).
    pub alpha_rad: f64,
    /// Radius R of the circle (m).
    pub radius_m: f64,
}

/// The steepest slope reported (rise over run): 1000, 89.94°. A semicircle's edges and a
/// profile's steps are vertical, an infinite slope, which is reported as this.
pub const VERTICAL_SLOPE: f64 = 1000.0;

/// Lowest bump accepted (m): below a millimetre the road's own texture is larger.
pub const MIN_BUMP_HEIGHT_M: f64 = 0.001;
/// Highest bump accepted (m): far above any traffic-calming device (they stay under 0.2 m), and
/// still an obstacle a wheel can meet.
pub const MAX_BUMP_HEIGHT_M: f64 = 1.0;
/// Shortest bump accepted along the road (m): a 5 cm cable protector or rumble strip.
pub const MIN_BUMP_LENGTH_M: f64 = 0.05;
/// Longest bump accepted along the road (m), a flat-top's ramps and plateau together or a
/// measured profile's whole extent.
pub const MAX_BUMP_LENGTH_M: f64 = 200.0;

/// Checks a hump's length and height against the bounds above and `H ≤ L/2` (both ends
/// included); `family` names the shape in the message.
pub(crate) fn check_hump(family: &str, length_m: f64, height_m: f64) -> Result<()> {
    require_range(
        "length",
        length_m,
        "m",
        MIN_BUMP_LENGTH_M,
        MAX_BUMP_LENGTH_M,
    )?;
    require_range(
        "height",
        height_m,
        "m",
        MIN_BUMP_HEIGHT_M,
        MAX_BUMP_HEIGHT_M,
    )?;
    if !at_most(height_m, length_m / 2.0) {
        return Err(Error::input(
            "height",
            format!(
                "{} m is more than half the length ({} m); a {family} bump is at most half as high as it is long, so height ≤ length/2",
                crate::error::num_apart(height_m, length_m / 2.0),
                num(length_m / 2.0)
            ),
        ));
    }
    Ok(())
}

impl CircularSegment {
    /// Builds the segment; `H ≤ L/2` (at most a semicircle), and both within the bump bounds
    /// ([`MIN_BUMP_HEIGHT_M`] …).
    pub fn new(length_m: f64, height_m: f64) -> Result<Self> {
        check_hump("circular", length_m, height_m)?;
        Ok(Self::from_checked(length_m, height_m))
    }

    /// The segment for a length and height already checked to be positive and finite with
    /// `H ≤ L/2` (up to rounding), outside the bounds of a bump of its own: a flat-top's
    /// circular ramps are halves of such a segment, and may be shorter than any hump.
    pub(crate) fn from_checked(length_m: f64, height_m: f64) -> Self {
        // A height a rounding step above L/2 is the semicircle.
        let height_m = height_m.min(length_m / 2.0);
        let cos_alpha = Self::cos_alpha_root(length_m, height_m);
        // α itself from the half-angle identity tan(α/2) = H / (L/2): the same angle as
        // acos(cos_alpha), without acos's loss of precision near α = 0.
        let alpha_rad = 2.0 * (2.0 * height_m).atan2(length_m);
        let quarter = length_m * length_m / 4.0;
        let radius_m = (quarter + height_m * height_m) / (2.0 * height_m);
        CircularSegment {
            length_m,
            height_m,
            cos_alpha,
            alpha_rad,
            radius_m,
        }
    }

    /// The non-trivial root x = cos α of the paper's quadratic (eq. 7–8)
    /// `(L²/4 + H²)·x² − (L²/2)·x + (L²/4 − H²) = 0`.
    ///
    /// One root is always x = 1 (α = 0, no bump); by Vieta the other is the ratio of the constant
    /// and leading coefficients, which avoids the cancellation the textbook formula suffers when
    /// H ≪ L.
    pub fn cos_alpha_root(length_m: f64, height_m: f64) -> f64 {
        let quarter = length_m * length_m / 4.0;
        let h2 = height_m * height_m;
        (quarter - h2) / (quarter + h2)
    }

    /// R from the length, eq. 9: `R = L / (2 sin α)`.
    pub fn radius_from_length(&self) -> f64 {
        self.length_m / (2.0 * self.alpha_rad.sin())
    }

    /// R from the height, eq. 10: `R = H / (1 − cos α)`.
    pub fn radius_from_height(&self) -> f64 {
        self.height_m / (1.0 - self.cos_alpha)
    }

    /// α in degrees.
    pub fn alpha_deg(&self) -> f64 {
        self.alpha_rad.to_degrees()
    }

    /// Exact profile `y(x) = √(R² − (x − L/2)²) − (R − H)` for `0 ≤ x ≤ L`, zero elsewhere.
    ///
    /// Written as `H − d²/(R + √(R² − d²))` (d = x − L/2), algebraically the same, because a flat
    /// bump has R ≫ H and the direct form would subtract two nearly equal numbers.
    pub fn height_at(&self, x: f64) -> f64 {
        if !(0.0..=self.length_m).contains(&x) {
            return 0.0;
        }
        let d = x - self.length_m / 2.0;
        let r = self.radius_m;
        let root = (r * r - d * d).max(0.0).sqrt();
        (self.height_m - d * d / (r + root)).max(0.0)
    }

    /// Steepest slope, at the edges: `tan α = (L/2)/(R − H)` (infinite for a semicircle; the
    /// reports show it as [`VERTICAL_SLOPE`], see [`Geometry::max_slope`]).
    pub fn max_slope(&self) -> f64 {
        self.length_m / 2.0 / (self.radius_m - self.height_m)
    }

    /// Area between the arc and the road (m²), closed form `R²/2 · (2α − sin 2α)`.
    ///
    /// For a flat bump `2α − sin 2α` is a difference of nearly equal numbers, so below 0.1 it is
    /// taken from its series, which loses nothing.
    pub fn area_m2(&self) -> f64 {
        let x = 2.0 * self.alpha_rad;
        let x_minus_sin = if x < 0.1 {
            // x³/3! − x⁵/5! + x⁷/7! − x⁹/9! + x¹¹/11!; the next term is below 1e-19 of the first.
            let x2 = x * x;
            x * x2 / 6.0
                * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0 * (1.0 - x2 / 110.0))))
        } else {
            x - x.sin()
        };
        self.radius_m * self.radius_m / 2.0 * x_minus_sin
    }

    /// Vertices of the paper's discretization of the left half (Fig. 2, eq. 12):
    /// `α_k = α·(N − k)/N`, `x_k = L/2 − R sin α_k`, `y_k = R cos α_k − R cos α`, k = 0..N,
    /// from the edge (y = 0) to the crest (y = H).
    ///
    /// The paper prints y₃ as a difference of neighbours; with y₄ = H absolute that is a typo,
    /// and every height here is absolute.
    pub fn paper_vertices(&self, points_per_half: u32) -> Vec<(f64, f64)> {
        let n = f64::from(points_per_half.max(1));
        let (r, alpha) = (self.radius_m, self.alpha_rad);
        (0..=points_per_half.max(1))
            .map(|k| {
                let alpha_k = alpha * (n - f64::from(k)) / n;
                let x = self.length_m / 2.0 - r * alpha_k.sin();
                // R (cos α_k − cos α) as a product of sines: no cancellation for flat bumps.
                let y = 2.0 * r * ((alpha + alpha_k) / 2.0).sin() * ((alpha - alpha_k) / 2.0).sin();
                (x, y)
            })
            .collect()
    }

    /// The paper's profile as a road input (eq. 11): the wheel moves along each chord at the
    /// vehicle speed, so the distance coordinate is the length travelled along the chords, and
    /// the right half mirrors the left.
    pub fn paper_polyline(&self, points_per_half: u32) -> Polyline {
        let left = self.paper_vertices(points_per_half);
        let mut heights: Vec<f64> = left.iter().map(|&(_, y)| y).collect();
        let mut chords: Vec<f64> = left
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
            .collect();
        // Mirror: the crest is shared, the right half retraces the chords in reverse.
        heights.extend(left.iter().rev().skip(1).map(|&(_, y)| y));
        let mirrored: Vec<f64> = chords.iter().rev().copied().collect();
        chords.extend(mirrored);
        let mut distance = Vec::with_capacity(heights.len());
        let mut s = 0.0;
        distance.push(s);
        for chord in chords {
            s += chord;
            distance.push(s);
        }
        Polyline {
            distance_m: distance,
            height_m: heights,
        }
    }
}

impl RoadProfile for CircularSegment {
    fn extent_m(&self) -> f64 {
        self.length_m
    }

    fn height_m(&self, s: f64) -> f64 {
        self.height_at(s)
    }

    fn max_slope(&self) -> f64 {
        CircularSegment::max_slope(self)
    }

    fn corners_m(&self) -> Vec<f64> {
        vec![0.0, self.length_m]
    }
}

/// A road profile given by vertices joined with straight lines; zero outside its first and last
/// vertex. Distances strictly increase.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// Distance of each vertex along the path (m), strictly increasing, starting at 0.
    pub distance_m: Vec<f64>,
    /// Height of each vertex (m).
    pub height_m: Vec<f64>,
}

impl Polyline {
    /// The steepest segment's slope.
    pub fn max_slope(&self) -> f64 {
        self.distance_m
            .windows(2)
            .zip(self.height_m.windows(2))
            .map(|(d, h)| ((h[1] - h[0]) / (d[1] - d[0])).abs())
            .fold(0.0, f64::max)
    }
}

impl RoadProfile for Polyline {
    fn extent_m(&self) -> f64 {
        self.distance_m.last().copied().unwrap_or(0.0)
    }

    fn max_slope(&self) -> f64 {
        Polyline::max_slope(self)
    }

    fn corners_m(&self) -> Vec<f64> {
        self.distance_m.clone()
    }

    fn height_m(&self, s: f64) -> f64 {
        let d = &self.distance_m;
        if d.len() < 2 || !(d[0]..=d[d.len() - 1]).contains(&s) {
            return 0.0;
        }
        // Index of the first vertex strictly beyond s, so that segment i-1..i contains s.
        let i = d.partition_point(|&di| di <= s).clamp(1, d.len() - 1);
        let (s0, s1) = (d[i - 1], d[i]);
        let (y0, y1) = (self.height_m[i - 1], self.height_m[i]);
        y0 + (y1 - y0) * (s - s0) / (s1 - s0)
    }
}
