//! A cosine (sinusoidal) hump.

use std::f64::consts::PI;

use crate::error::Result;
use crate::model::road::limits::check_hump;
use crate::model::road::surface::RoadProfile;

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
