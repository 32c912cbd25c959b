//! A bump given point by point (a measured profile): `(x, height)` pairs joined by straight
//! lines.

use std::sync::Arc;

use serde::Serialize;

use crate::error::{Error, Result, at_least, at_most, num};
use crate::model::road::limits::{
    MAX_BUMP_HEIGHT_M, MAX_BUMP_LENGTH_M, MIN_BUMP_HEIGHT_M, MIN_BUMP_LENGTH_M,
};
use crate::model::road::polyline::Polyline;
use crate::model::road::surface::{RoadProfile, Segment};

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

    /// The shortest segment between two points (the first when several are as short).
    pub fn shortest_segment(&self) -> Option<Segment> {
        self.points
            .windows(2)
            .zip(self.polyline.distance_m.windows(2))
            .map(|(p, d)| Segment {
                start_m: p[0].0,
                length_m: d[1] - d[0],
            })
            .reduce(|a, b| if b.length_m < a.length_m { b } else { a })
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

/// A profile table as a road input, without copying its points.
#[derive(Debug)]
pub(crate) struct SharedTable(pub(crate) Arc<ProfileTable>);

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

    fn shortest_segment_m(&self) -> Option<Segment> {
        self.0.shortest_segment()
    }
}
