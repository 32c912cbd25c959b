//! A flat-top bump (speed table, raised pedestrian crossing): a ramp up, a plateau, a ramp down,
//! the ramps straight or rounded.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, at_most, num, require_range};
use crate::model::road::circular::CircularSegment;
use crate::model::road::limits::{MAX_BUMP_HEIGHT_M, MAX_BUMP_LENGTH_M, MIN_BUMP_HEIGHT_M};
use crate::model::road::surface::RoadProfile;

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
