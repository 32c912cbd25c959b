//! A road profile of straight segments between vertices: the paper's discretization of the
//! circular bump, and a profile given point by point.

use crate::model::road::surface::RoadProfile;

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
