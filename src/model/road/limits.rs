//! The bounds every bump is checked against: what bumpsim can compute with, and what is still a
//! road obstacle.

use crate::error::{Error, Result, at_most, num, require_range};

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
