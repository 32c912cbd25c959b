//! What the simulator sees of a road: a [`RoadProfile`], the height under a wheel as a function
//! of the distance it has travelled since it reached the bump. Every shape is one; the simulator
//! never looks at a bump's shape.

use std::fmt::Debug;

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
    /// [`MIN_STEPS_ON_BUMP`](crate::model::scenario::MIN_STEPS_ON_BUMP) steps. The whole extent
    /// for a single hump (the default); a flat-top's ramp.
    fn shortest_feature_m(&self) -> f64 {
        self.extent_m()
    }
    /// The shortest straight segment between two corners of a profile given point by point
    /// (m), which the time step must resolve by
    /// [`MIN_STEPS_ON_SEGMENT`](crate::model::scenario::MIN_STEPS_ON_SEGMENT) steps; `None` (the
    /// default) for a shape whose features [`RoadProfile::shortest_feature_m`] already covers.
    /// A measured profile's spike can be a hundredth of its length.
    fn shortest_segment_m(&self) -> Option<Segment> {
        None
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
    /// The rolling rigid circle's effective height ([`EnvelopedProfile`](crate::model::road::envelope::EnvelopedProfile))
    /// with the centre of a tyre of radius `radius_m` above `s`, in closed form where the
    /// shape has one; `None` (the default) leaves it to the enveloping filter's search.
    fn enveloped_height_m(&self, s: f64, radius_m: f64) -> Option<f64> {
        let _ = (s, radius_m);
        None
    }
}

/// A straight segment of a profile: where it starts along the profile and how long it is (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Where it starts, in the profile's own x (m).
    pub start_m: f64,
    /// Its length (m).
    pub length_m: f64,
}
