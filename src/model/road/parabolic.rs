//! A parabolic hump (the US 12 ft speed hump's profile).

use crate::error::Result;
use crate::model::road::limits::check_hump;
use crate::model::road::surface::RoadProfile;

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
