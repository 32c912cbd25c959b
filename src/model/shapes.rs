//! Bump shapes beyond the paper's circular segment: the parabolic and cosine humps, the flat-top
//! (speed table, raised crossing) and a profile given point by point, with the list of shapes and
//! their inputs that a form (the terminal UI, the command line's help) is generated from.
//!
//! Every shape is a [`RoadProfile`]: the simulator needs nothing else. Heights are in metres
//! above the road, `x` in metres from where the bump starts.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, at_least, at_most, num, require_finite, require_range};
use crate::model::bump::{
    Bump, CircularSegment, MAX_BUMP_HEIGHT_M, MAX_BUMP_LENGTH_M, MIN_BUMP_HEIGHT_M,
    MIN_BUMP_LENGTH_M, Polyline, RoadProfile, check_hump,
};

/// A parabolic hump `z = 4H·x(L − x)/L²` for `0 ≤ x ≤ L` (the US 12 ft speed hump's profile).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parabola {
    /// Length L along the road (m).
    pub length_m: f64,
    /// Height H at the crest (m).
    pub height_m: f64,
}

impl Parabola {
    /// Builds the hump; `L > 0`, `0 < H ≤ L/2`.
    pub fn new(length_m: f64, height_m: f64) -> Result<Self> {
        check_hump("parabolic", length_m, height_m)?;
        Ok(Parabola { length_m, height_m })
    }

    /// Height at `x`, zero off the hump.
    pub fn height_at(&self, x: f64) -> f64 {
        let l = self.length_m;
        if !(0.0..=l).contains(&x) {
            return 0.0;
        }
        // At most H: at the crest the product can round one unit above it.
        (4.0 * self.height_m * x * (l - x) / (l * l)).min(self.height_m)
    }

    /// Area under the profile, `2HL/3` (m²).
    pub fn area_m2(&self) -> f64 {
        2.0 * self.height_m * self.length_m / 3.0
    }

    /// Steepest slope, at the edges: `4H/L`.
    pub fn max_slope(&self) -> f64 {
        4.0 * self.height_m / self.length_m
    }
}

impl RoadProfile for Parabola {
    fn extent_m(&self) -> f64 {
        self.length_m
    }

    fn height_m(&self, s: f64) -> f64 {
        self.height_at(s)
    }

    fn max_slope(&self) -> f64 {
        Parabola::max_slope(self)
    }

    fn corners_m(&self) -> Vec<f64> {
        vec![0.0, self.length_m]
    }
}

/// A cosine (sinusoidal) hump `z = H/2·(1 − cos 2πx/L)` for `0 ≤ x ≤ L`: it leaves and rejoins
/// the road without a change of slope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CosineHump {
    /// Length L along the road (m).
    pub length_m: f64,
    /// Height H at the crest (m).
    pub height_m: f64,
}

impl CosineHump {
    /// Builds the hump; `L > 0`, `0 < H ≤ L/2`.
    pub fn new(length_m: f64, height_m: f64) -> Result<Self> {
        check_hump("cosine", length_m, height_m)?;
        Ok(CosineHump { length_m, height_m })
    }

    /// Height at `x`, zero off the hump.
    pub fn height_at(&self, x: f64) -> f64 {
        let l = self.length_m;
        if !(0.0..=l).contains(&x) {
            return 0.0;
        }
        // H sin²(πx/L), the same function without the cancellation of 1 − cos near the edges.
        let s = (PI * x / l).sin();
        self.height_m * s * s
    }

    /// Area under the profile, `HL/2` (m²).
    pub fn area_m2(&self) -> f64 {
        self.height_m * self.length_m / 2.0
    }

    /// Steepest slope, at the quarter points: `πH/L`.
    pub fn max_slope(&self) -> f64 {
        PI * self.height_m / self.length_m
    }
}

impl RoadProfile for CosineHump {
    fn extent_m(&self) -> f64 {
        self.length_m
    }

    fn height_m(&self, s: f64) -> f64 {
        self.height_at(s)
    }

    fn max_slope(&self) -> f64 {
        CosineHump::max_slope(self)
    }
}

/// How a flat-top's ramps rise from the road to the plateau. A rounded ramp is one half of the
/// hump of that family that is twice as long as the ramp and as high as the plateau, so it meets
/// the plateau without a change of slope.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RampShape {
    /// A straight slope (the Spanish raised crossing's ramp).
    Straight,
    /// Half a circular segment (a Watts hump's half, as on a Seminole-County-style table).
    Circular,
    /// Half a parabola.
    Parabolic,
    /// Half a cosine wave (a sinusoidal ramp).
    Cosine,
}

impl RampShape {
    /// Every ramp shape, in the order forms list them.
    pub const ALL: [RampShape; 4] = [
        RampShape::Straight,
        RampShape::Circular,
        RampShape::Parabolic,
        RampShape::Cosine,
    ];
    /// Their names, as typed on the command line and written in files.
    pub const NAMES: &'static [&'static str] = &["straight", "circular", "parabolic", "cosine"];

    /// The name of this ramp shape.
    pub fn name(self) -> &'static str {
        match self {
            RampShape::Straight => "straight",
            RampShape::Circular => "circular",
            RampShape::Parabolic => "parabolic",
            RampShape::Cosine => "cosine",
        }
    }

    /// A ramp shape by name (case-insensitive).
    pub fn from_name(name: &str) -> Result<RampShape> {
        RampShape::ALL
            .into_iter()
            .find(|r| r.name().eq_ignore_ascii_case(name.trim()))
            .ok_or_else(|| {
                Error::input(
                    "ramp shape",
                    format!(
                        "`{name}` is not a ramp shape; use one of {}",
                        RampShape::NAMES.join(", ")
                    ),
                )
            })
    }
}

/// Shortest flat-top ramp accepted (m).
pub const MIN_RAMP_LENGTH_M: f64 = 0.01;

/// A flat-top bump: a ramp up, a plateau at height H, a ramp down, each ramp of length
/// `ramp_length_m` (a speed table or raised pedestrian crossing).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatTop {
    /// Plateau height H (m), at most the ramp length.
    pub height_m: f64,
    /// Length of each ramp along the road (m).
    pub ramp_length_m: f64,
    /// Length of the plateau (m), 0 or more.
    pub plateau_length_m: f64,
    /// How the ramps rise.
    pub ramp_shape: RampShape,
    /// For circular ramps, the circular segment of chord 2 × ramp whose halves they are.
    arc: Option<CircularSegment>,
}

impl FlatTop {
    /// Builds the flat-top; `0 < H ≤ ramp length`, ramp length > 0, plateau ≥ 0.
    pub fn new(
        height_m: f64,
        ramp_length_m: f64,
        plateau_length_m: f64,
        ramp_shape: RampShape,
    ) -> Result<Self> {
        require_range(
            "height",
            height_m,
            "m",
            MIN_BUMP_HEIGHT_M,
            MAX_BUMP_HEIGHT_M,
        )?;
        require_range(
            "ramp length",
            ramp_length_m,
            "m",
            MIN_RAMP_LENGTH_M,
            MAX_BUMP_LENGTH_M / 2.0,
        )?;
        require_range(
            "plateau length",
            plateau_length_m,
            "m",
            0.0,
            MAX_BUMP_LENGTH_M,
        )?;
        if !at_most(height_m, ramp_length_m) {
            return Err(Error::input(
                "height",
                format!(
                    "{} m is more than the ramp length ({} m); a flat-top's ramps rise at most as much as they are long, so height ≤ ramp length",
                    crate::error::num_apart(height_m, ramp_length_m),
                    num(ramp_length_m)
                ),
            ));
        }
        let height_m = height_m.min(ramp_length_m);
        let total_m = 2.0 * ramp_length_m + plateau_length_m;
        if !at_most(total_m, MAX_BUMP_LENGTH_M) {
            return Err(Error::input(
                "plateau length",
                format!(
                    "the flat-top is {} m long (two ramps and the plateau), more than the {} m allowed",
                    num(total_m),
                    num(MAX_BUMP_LENGTH_M)
                ),
            ));
        }
        let arc = match ramp_shape {
            RampShape::Circular => {
                Some(CircularSegment::from_checked(2.0 * ramp_length_m, height_m))
            }
            _ => None,
        };
        Ok(FlatTop {
            height_m,
            ramp_length_m,
            plateau_length_m,
            ramp_shape,
            arc,
        })
    }

    /// Total length along the road: `2 × ramp + plateau` (m).
    pub fn length_m(&self) -> f64 {
        2.0 * self.ramp_length_m + self.plateau_length_m
    }

    /// Height of a ramp at distance `u` from its foot, `0 ≤ u ≤ ramp length`.
    fn ramp_height(&self, u: f64) -> f64 {
        let (h, lr) = (self.height_m, self.ramp_length_m);
        match self.ramp_shape {
            RampShape::Straight => h * u / lr,
            RampShape::Circular => self.arc.map_or(0.0, |arc| arc.height_at(u)),
            RampShape::Parabolic => (h * u * (2.0 * lr - u) / (lr * lr)).min(h),
            RampShape::Cosine => {
                let s = (PI * u / (2.0 * lr)).sin();
                h * s * s
            }
        }
    }

    /// Height at `x`, zero off the bump.
    pub fn height_at(&self, x: f64) -> f64 {
        let total = self.length_m();
        if !(0.0..=total).contains(&x) {
            return 0.0;
        }
        let lr = self.ramp_length_m;
        let down_foot = total - x;
        if x < lr {
            self.ramp_height(x)
        } else if down_foot < lr {
            self.ramp_height(down_foot)
        } else {
            self.height_m
        }
    }

    /// Area of one ramp (m²).
    fn ramp_area_m2(&self) -> f64 {
        let (h, lr) = (self.height_m, self.ramp_length_m);
        match self.ramp_shape {
            RampShape::Straight | RampShape::Cosine => h * lr / 2.0,
            RampShape::Circular => self.arc.map_or(0.0, |arc| arc.area_m2() / 2.0),
            RampShape::Parabolic => 2.0 * h * lr / 3.0,
        }
    }

    /// Area under the profile: the plateau's `H × plateau` and the two ramps (m²).
    pub fn area_m2(&self) -> f64 {
        self.height_m * self.plateau_length_m + 2.0 * self.ramp_area_m2()
    }

    /// Steepest slope of the ramps.
    pub fn max_slope(&self) -> f64 {
        let (h, lr) = (self.height_m, self.ramp_length_m);
        match self.ramp_shape {
            RampShape::Straight => h / lr,
            // tan α of the segment: its slope at the foot.
            RampShape::Circular => self.arc.map_or(f64::INFINITY, |arc| arc.max_slope()),
            RampShape::Parabolic => 2.0 * h / lr,
            RampShape::Cosine => PI * h / (2.0 * lr),
        }
    }
}

impl RoadProfile for FlatTop {
    fn extent_m(&self) -> f64 {
        self.length_m()
    }

    fn height_m(&self, s: f64) -> f64 {
        self.height_at(s)
    }

    /// A ramp, or the plateau when it is shorter: a flat-top's ramps can be short beside its
    /// whole length, and the time step must resolve them.
    fn shortest_feature_m(&self) -> f64 {
        if self.plateau_length_m > 0.0 {
            self.ramp_length_m.min(self.plateau_length_m)
        } else {
            self.ramp_length_m
        }
    }

    fn max_slope(&self) -> f64 {
        FlatTop::max_slope(self)
    }

    fn corners_m(&self) -> Vec<f64> {
        let total = self.length_m();
        match self.ramp_shape {
            RampShape::Straight => {
                let mut corners = vec![0.0, self.ramp_length_m, total - self.ramp_length_m, total];
                corners.dedup();
                corners
            }
            RampShape::Circular | RampShape::Parabolic => vec![0.0, total],
            RampShape::Cosine => Vec::new(),
        }
    }
}

/// Largest number of points a profile may have.
pub const MAX_PROFILE_POINTS: usize = 1_000_000;

/// What is wrong with a list of profile points: the index of the point to blame (0-based), when
/// there is one, and the message. File loaders turn the index into a line number.
#[derive(Debug, Clone, PartialEq)]
pub struct PointError {
    /// The point to blame, 0-based.
    pub index: Option<usize>,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl PointError {
    fn at(index: usize, message: String) -> Self {
        PointError {
            index: Some(index),
            message,
        }
    }
}

impl From<PointError> for Error {
    fn from(e: PointError) -> Self {
        let message = match e.index {
            Some(i) => format!("point {}: {}", i + 1, e.message),
            None => e.message,
        };
        Error::input("profile", message)
    }
}

/// A bump given point by point: `(x, height)` pairs joined by straight lines, x strictly
/// increasing, starting and ending at road level (height 0). The bump starts at the first x.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileTable {
    /// Where the points came from (a file name), for reports.
    pub source: String,
    points: Vec<(f64, f64)>,
    polyline: Polyline,
}

impl ProfileTable {
    /// Checks the points: at least three, finite, x strictly increasing, the first and last at
    /// height 0, and not all at height 0.
    pub fn new(source: impl Into<String>, points: Vec<(f64, f64)>) -> Result<Self, PointError> {
        if points.len() < 3 {
            return Err(PointError {
                index: None,
                message: format!(
                    "{} point(s) given; a profile needs at least 3 (road level, the bump, road level)",
                    points.len()
                ),
            });
        }
        if points.len() > MAX_PROFILE_POINTS {
            return Err(PointError {
                index: None,
                message: format!(
                    "{} points given; at most {MAX_PROFILE_POINTS} are accepted",
                    points.len()
                ),
            });
        }
        for (i, &(x, h)) in points.iter().enumerate() {
            if !x.is_finite() {
                return Err(PointError::at(i, format!("x = {x} is not a finite number")));
            }
            if !h.is_finite() {
                return Err(PointError::at(
                    i,
                    format!("height = {h} is not a finite number"),
                ));
            }
            if i > 0 && x <= points[i - 1].0 {
                return Err(PointError::at(
                    i,
                    format!(
                        "x = {} m does not increase (the point before has x = {} m); x must increase strictly from point to point",
                        num(x),
                        num(points[i - 1].0)
                    ),
                ));
            }
        }
        let last = points.len() - 1;
        for i in [0, last] {
            if points[i].1 != 0.0 {
                let end = if i == 0 { "start" } else { "end" };
                return Err(PointError::at(
                    i,
                    format!(
                        "height = {} m; a profile must {end} at road level (height 0), so add a point at height 0",
                        points[i].1
                    ),
                ));
            }
        }
        if points.iter().all(|&(_, h)| h == 0.0) {
            return Err(PointError {
                index: None,
                message: "every height is 0: there is no bump".to_string(),
            });
        }
        if let Some(i) = points
            .iter()
            .position(|&(_, h)| !at_most(h.abs(), MAX_BUMP_HEIGHT_M))
        {
            return Err(PointError::at(
                i,
                format!(
                    "height = {} m; a profile's heights must be from -{max} m to {max} m",
                    num(points[i].1),
                    max = num(MAX_BUMP_HEIGHT_M)
                ),
            ));
        }
        let rise = points.iter().fold(0.0_f64, |m, &(_, h)| m.max(h.abs()));
        if !at_least(rise, MIN_BUMP_HEIGHT_M) {
            return Err(PointError {
                index: None,
                message: format!(
                    "the profile rises at most {} m from the road; a bump must rise at least {} m",
                    num(rise),
                    num(MIN_BUMP_HEIGHT_M)
                ),
            });
        }
        let extent = points[last].0 - points[0].0;
        if !(at_least(extent, MIN_BUMP_LENGTH_M) && at_most(extent, MAX_BUMP_LENGTH_M)) {
            return Err(PointError {
                index: None,
                message: format!(
                    "the profile is {} m long (first to last x); it must be from {} m to {} m",
                    num(extent),
                    num(MIN_BUMP_LENGTH_M),
                    num(MAX_BUMP_LENGTH_M)
                ),
            });
        }
        let x0 = points[0].0;
        let polyline = Polyline {
            distance_m: points.iter().map(|&(x, _)| x - x0).collect(),
            height_m: points.iter().map(|&(_, h)| h).collect(),
        };
        if polyline.distance_m.windows(2).any(|w| w[1] <= w[0]) {
            return Err(PointError {
                index: None,
                message: format!(
                    "the x values are too close together to be told apart once measured from the first one ({x0} m)"
                ),
            });
        }
        // What the profile is computed with must stay finite: its extent, the height change of a
        // segment times the distance into it (the interpolation) and its area.
        let extent_m = polyline.extent_m();
        if !extent_m.is_finite() {
            return Err(PointError::at(
                last,
                format!(
                    "x = {} m is too far from the first point ({x0} m) to compute with; x is in metres",
                    points[last].0
                ),
            ));
        }
        for i in 1..points.len() {
            let (before, h) = (points[i - 1].1, points[i].1);
            if !((h - before) * extent_m).is_finite() {
                return Err(PointError::at(
                    i,
                    format!(
                        "height = {h} m is too far from the height before ({before} m) to compute with; heights are in metres"
                    ),
                ));
            }
        }
        let table = ProfileTable {
            source: source.into(),
            points,
            polyline,
        };
        if !table.area_m2().is_finite() {
            return Err(PointError {
                index: None,
                message: "the area under the profile is too large to compute with; x and heights are in metres".to_string(),
            });
        }
        Ok(table)
    }

    /// The points as given.
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    /// The profile as a road input: distance measured from the first point.
    pub fn polyline(&self) -> &Polyline {
        &self.polyline
    }

    /// Distance from the first point to the last (m).
    pub fn length_m(&self) -> f64 {
        self.polyline.extent_m()
    }

    /// Highest point (m).
    pub fn height_m(&self) -> f64 {
        self.points
            .iter()
            .map(|&(_, h)| h)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Area between the profile and the road, trapezoid by trapezoid (exact for a polyline; a
    /// part below the road counts negative) (m²).
    pub fn area_m2(&self) -> f64 {
        self.points
            .windows(2)
            .map(|w| (w[1].0 - w[0].0) * (w[0].1 + w[1].1) / 2.0)
            .sum()
    }

    /// Steepest segment.
    pub fn max_slope(&self) -> f64 {
        self.polyline.max_slope()
    }
}

impl Serialize for ProfileTable {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut s = serializer.serialize_struct("ProfileTable", 2)?;
        s.serialize_field("source", &self.source)?;
        let pairs: Vec<[f64; 2]> = self.points.iter().map(|&(x, h)| [x, h]).collect();
        s.serialize_field("points_m", &pairs)?;
        s.end()
    }
}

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
    /// Key in JSON reports and bump files (`ramp_length_m`), and for [`Bump::input`].
    pub key: &'static str,
    /// Name in messages (`ramp length`).
    pub field: &'static str,
    /// The command-line flag (`--ramp-length`).
    pub flag: &'static str,
    /// Unit for display (`m`, or empty).
    pub unit: &'static str,
    /// What the field holds, its default and its static range.
    pub kind: InputKind,
    /// The allowed range in words, including limits that depend on other fields.
    pub range: &'static str,
}

impl ShapeInput {
    /// Checks a candidate length against this input's static range (limits that depend on other
    /// fields are checked by [`Bump::validate`]).
    pub fn check_length(&self, value_m: f64) -> Result<f64> {
        require_finite(self.field, value_m)?;
        if let InputKind::Length { min_m, max_m, .. } = self.kind
            && !(at_least(value_m, min_m) && at_most(value_m, max_m))
        {
            return Err(Error::input(
                self.field,
                format!(
                    "{} m is not allowed; it must be {}",
                    num(value_m),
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
    key: &'static str,
    field: &'static str,
    flag: &'static str,
    default_m: f64,
    (min_m, max_m): (f64, f64),
    range: &'static str,
) -> ShapeInput {
    ShapeInput {
        key,
        field,
        flag,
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
        "length_m",
        "length",
        "--length",
        4.0,
        (MIN_BUMP_LENGTH_M, MAX_BUMP_LENGTH_M),
        "from 0.05 m to 200 m",
    ),
    length_input(
        "height_m",
        "height",
        "--height",
        0.06,
        (MIN_BUMP_HEIGHT_M, MAX_BUMP_HEIGHT_M),
        "from 0.001 m to 1 m, and at most length/2",
    ),
];

/// The flat-top's inputs, defaulting to the Spanish raised crossing for 50 km/h
/// (Orden FOM/3053/2008: 10 cm high, 4 m plateau, 2.5 m straight ramps).
const FLAT_TOP_INPUTS: &[ShapeInput] = &[
    length_input(
        "height_m",
        "height",
        "--height",
        0.10,
        (MIN_BUMP_HEIGHT_M, MAX_BUMP_HEIGHT_M),
        "from 0.001 m to 1 m, and at most the ramp length",
    ),
    length_input(
        "ramp_length_m",
        "ramp length",
        "--ramp-length",
        2.5,
        (MIN_RAMP_LENGTH_M, MAX_BUMP_LENGTH_M / 2.0),
        "from 0.01 m to 100 m, and at least the height",
    ),
    length_input(
        "plateau_length_m",
        "plateau length",
        "--plateau-length",
        4.0,
        (0.0, MAX_BUMP_LENGTH_M),
        "from 0 m to 200 m, the whole flat-top at most 200 m",
    ),
    ShapeInput {
        key: "ramp_shape",
        field: "ramp shape",
        flag: "--ramp-shape",
        unit: "",
        kind: InputKind::Choice {
            options: RampShape::NAMES,
            default: "straight",
        },
        range: "straight, circular, parabolic or cosine",
    },
];

const PROFILE_INPUTS: &[ShapeInput] = &[ShapeInput {
    key: "file",
    field: "profile file",
    flag: "--profile-file",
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

    /// The name used on the command line (`--shape`), in files and in JSON (`"shape"`).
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
    pub fn input(self, key: &str) -> Option<&'static ShapeInput> {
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

    /// The bump with every input at its default; `None` for a profile, which needs a file.
    pub fn default_bump(self) -> Option<Bump> {
        let length = |key: &str| match self.input(key).map(|i| i.kind) {
            Some(InputKind::Length { default_m, .. }) => default_m,
            _ => f64::NAN,
        };
        match self {
            Shape::Circular => Some(Bump::Circular {
                length_m: length("length_m"),
                height_m: length("height_m"),
            }),
            Shape::Parabolic => Some(Bump::Parabolic {
                length_m: length("length_m"),
                height_m: length("height_m"),
            }),
            Shape::Cosine => Some(Bump::Cosine {
                length_m: length("length_m"),
                height_m: length("height_m"),
            }),
            Shape::FlatTop => Some(Bump::FlatTop {
                height_m: length("height_m"),
                ramp_length_m: length("ramp_length_m"),
                plateau_length_m: length("plateau_length_m"),
                ramp_shape: RampShape::Straight,
            }),
            Shape::Profile => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_bumps_hold_the_declared_defaults_and_are_valid() {
        for shape in Shape::ALL {
            let Some(bump) = shape.default_bump() else {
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
        assert_eq!(Shape::Circular.default_bump(), Some(Bump::PAPER_EXAMPLE));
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
