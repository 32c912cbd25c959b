//! The road: what a bump is and what a wheel meets. One file per shape (circular, parabolic,
//! cosine, flat-top, a profile from points), the [`RoadProfile`] the simulator sees, the
//! polyline, the bounds every bump is checked against, the shapes' inputs that forms are
//! generated from, and tyre enveloping.
//!
//! Nothing here knows about vehicles, time or the simulator: the road is the bottom layer of the
//! model. Inside it the files depend one way: `surface`, `limits` and `polyline` below the
//! shapes, the shapes below `inputs`, and `bump` (the [`Bump`] enum over every shape) on top.
//! The re-exports below are the door for the rest of the crate; files inside `road/` import each
//! other by their own paths.

pub mod bump;
pub mod circular;
pub mod cosine;
pub mod envelope;
pub mod flat_top;
pub mod inputs;
pub mod lateral;
pub mod limits;
pub mod parabolic;
pub mod polyline;
pub mod profile;
pub mod surface;

pub use bump::{Bump, Geometry, ProfileMode};
pub use circular::CircularSegment;
pub use cosine::CosineHump;
pub use envelope::{EnvelopedProfile, MAX_TYRE_RADIUS_M};
pub use flat_top::{FlatTop, MIN_RAMP_LENGTH_M, RampShape};
pub use inputs::{InputKey, InputKind, InputValue, Shape, ShapeInput};
pub use lateral::{CappedLine, Lateral, Side};
pub use limits::{
    MAX_BUMP_HEIGHT_M, MAX_BUMP_LENGTH_M, MIN_BUMP_HEIGHT_M, MIN_BUMP_LENGTH_M, VERTICAL_SLOPE,
};
pub use parabolic::Parabola;
pub use polyline::Polyline;
pub use profile::{MAX_PROFILE_POINTS, PointError, ProfileTable};
pub use surface::{RoadProfile, Segment};
