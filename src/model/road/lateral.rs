//! A bump across the road: how its height varies from side to side, and the profile along one
//! wheel's track line.
//!
//! A [`Bump`](crate::model::road::Bump) is a profile along the road. [`Lateral`] gives it a
//! width: across the whole road (every bump until now, and the default), a speed cushion (the
//! profile cut by a plateau width and side ramps), or one side of a line only (a bump across
//! one lane, a bump one wheel meets and the other misses). A wheel reads the bump along its own
//! track line at lateral position `y` from the bump's centre line (y to the left, as the
//! vehicle's axes): [`Lateral::line`].
//!
//! A cushion's surface is `h(s, y) = min(p(s), cap(y))`, with `p` the profile along the road
//! and `cap(y) = H − (|y| − W/2)/n` the side ramps (plateau width W, side ramps 1:n, H the
//! profile's crest) clamped to `[0, H]`. Over a flat-top with straight ramps this is the
//! truncated pyramid of a cushion: on/off ramps, plateau and side ramps meet along straight
//! edges. A wheel on a side ramp meets a lower flat-top with the same on/off gradient; a wheel
//! outside the cushion's base meets nothing.

use serde::Serialize;

use crate::error::{Error, Result, num, require_range};
use crate::model::road::surface::RoadProfile;

/// Narrowest cushion plateau accepted (m).
pub const MIN_PLATEAU_WIDTH_M: f64 = 0.1;
/// Widest cushion plateau accepted (m): wider than any lane, at which point the bump is a
/// full-width one.
pub const MAX_PLATEAU_WIDTH_M: f64 = 10.0;
/// Steepest side ramp accepted, as horizontal run per unit rise (1:1).
pub const MIN_SIDE_RAMP_RATIO: f64 = 1.0;
/// Gentlest side ramp accepted, as horizontal run per unit rise (1:100).
pub const MAX_SIDE_RAMP_RATIO: f64 = 100.0;
/// Largest lateral offset of a vehicle from the bump's centre line accepted (m): several lanes.
pub const MAX_OFFSET_M: f64 = 10.0;

/// Which side of its centre line a one-sided bump covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The bump covers the road left of its centre line (y ≥ 0).
    Left,
    /// The bump covers the road right of its centre line (y ≤ 0).
    Right,
}

impl Side {
    /// Both sides.
    pub const ALL: [Side; 2] = [Side::Left, Side::Right];

    /// `left` or `right`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }

    /// A side by name (case-insensitive).
    pub fn from_name(name: &str) -> Result<Side> {
        Side::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(name.trim()))
            .ok_or_else(|| {
                Error::input("side", format!("`{name}` is not a side; use left or right"))
            })
    }
}

/// How a bump extends across the road.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
#[serde(tag = "width", rename_all = "kebab-case")]
pub enum Lateral {
    /// Across the whole road: every wheel meets the same profile (every bump of the paper).
    #[default]
    FullWidth,
    /// A speed cushion: the profile on a plateau `plateau_width_m` wide, falling to the road
    /// on each side along side ramps of gradient 1:`side_ramp_ratio`.
    Cushion {
        /// Width of the plateau (full height) across the road (m).
        plateau_width_m: f64,
        /// Side ramp gradient as horizontal run per unit rise (4 for 1:4).
        side_ramp_ratio: f64,
    },
    /// The profile on one side of the bump's centre line only, the other side flat (a bump
    /// across one lane, or met by one wheel of an axle): the edge is a vertical step.
    OneSided {
        /// The side the bump covers.
        side: Side,
    },
}

impl Lateral {
    /// The name of the layout (`full-width`, `cushion`, `one-sided`).
    pub fn name(&self) -> &'static str {
        match self {
            Lateral::FullWidth => "full-width",
            Lateral::Cushion { .. } => "cushion",
            Lateral::OneSided { .. } => "one-sided",
        }
    }

    /// Checks the layout's own values, naming the field and its range.
    pub fn validate(&self) -> Result<()> {
        match *self {
            Lateral::FullWidth | Lateral::OneSided { .. } => Ok(()),
            Lateral::Cushion {
                plateau_width_m,
                side_ramp_ratio,
            } => {
                require_range(
                    "plateau width",
                    plateau_width_m,
                    "m",
                    MIN_PLATEAU_WIDTH_M,
                    MAX_PLATEAU_WIDTH_M,
                )?;
                if !(MIN_SIDE_RAMP_RATIO..=MAX_SIDE_RAMP_RATIO).contains(&side_ramp_ratio) {
                    return Err(Error::input(
                        "side ramp",
                        format!(
                            "1:{} is not allowed; the side ramp gradient must be from 1:{} to 1:{}",
                            num(side_ramp_ratio),
                            num(MIN_SIDE_RAMP_RATIO),
                            num(MAX_SIDE_RAMP_RATIO)
                        ),
                    ));
                }
                Ok(())
            }
        }
    }

    /// True for a bump across the whole road.
    pub fn is_full_width(&self) -> bool {
        matches!(self, Lateral::FullWidth)
    }

    /// The width of the bump at the road surface (m): the cushion's base (plateau and both
    /// side ramps) for a crest height `height_m`; `None` when it has no finite width.
    pub fn base_width_m(&self, height_m: f64) -> Option<f64> {
        match *self {
            Lateral::Cushion {
                plateau_width_m,
                side_ramp_ratio,
            } => Some(plateau_width_m + 2.0 * side_ramp_ratio * height_m),
            _ => None,
        }
    }

    /// The largest height of the bump along the line at lateral position `y_m` from its centre
    /// line (left positive), for a bump whose crest is `crest_m` high: the crest where the
    /// line crosses the full profile, less on a cushion's side ramp, 0 where the line misses
    /// the bump. `None` means no cut (the full profile).
    pub fn cap_m(&self, crest_m: f64, y_m: f64) -> Option<f64> {
        match *self {
            Lateral::FullWidth => None,
            Lateral::Cushion {
                plateau_width_m,
                side_ramp_ratio,
            } => {
                let outside = y_m.abs() - plateau_width_m / 2.0;
                if outside <= 0.0 {
                    None
                } else {
                    Some((crest_m - outside / side_ramp_ratio).clamp(0.0, crest_m))
                }
            }
            Lateral::OneSided { side } => {
                let covered = match side {
                    Side::Left => y_m >= 0.0,
                    Side::Right => y_m <= 0.0,
                };
                if covered { None } else { Some(0.0) }
            }
        }
    }

    /// The profile along the track line at lateral position `y_m` from the bump's centre line:
    /// `raw` (the bump's profile along the road, crest `crest_m`) cut at [`Lateral::cap_m`].
    /// The line keeps the raw profile's distance coordinate and extent, so every wheel meets
    /// the bump's start at the same distance whether or not it touches it.
    pub fn line(&self, raw: Box<dyn RoadProfile>, crest_m: f64, y_m: f64) -> Box<dyn RoadProfile> {
        match self.cap_m(crest_m, y_m) {
            None => raw,
            Some(cap_m) => Box::new(CappedLine::new(raw, cap_m)),
        }
    }
}

/// Samples over a profile's extent where [`CappedLine`] looks for the points at which the
/// profile crosses its cap (each crossing then located by bisection).
const CROSSING_SAMPLES: usize = 1024;

/// A profile cut at a height: `min(p(s), cap)`, zero where `cap` is 0.
#[derive(Debug)]
pub struct CappedLine {
    raw: Box<dyn RoadProfile>,
    cap_m: f64,
    /// The raw profile's corners with the points where it crosses the cap.
    corners_m: Vec<f64>,
}

impl CappedLine {
    /// `raw` cut at `cap_m` (≥ 0).
    pub fn new(raw: Box<dyn RoadProfile>, cap_m: f64) -> Self {
        let extent = raw.extent_m();
        let mut corners_m = Vec::new();
        if cap_m > 0.0 {
            corners_m = raw.corners_m();
            let above = |s: f64| raw.height_m(s) > cap_m;
            let at = |i: usize| extent * i as f64 / CROSSING_SAMPLES as f64;
            for i in 0..CROSSING_SAMPLES {
                let (mut lo, mut hi) = (at(i), at(i + 1));
                if above(lo) == above(hi) {
                    continue;
                }
                let rising = !above(lo);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    if above(mid) == rising {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                corners_m.push(0.5 * (lo + hi));
            }
            corners_m.retain(|c| c.is_finite());
            corners_m.sort_by(f64::total_cmp);
            corners_m.dedup();
        }
        CappedLine {
            raw,
            cap_m,
            corners_m,
        }
    }

    /// The height the profile is cut at (m).
    pub fn cap_m(&self) -> f64 {
        self.cap_m
    }
}

impl RoadProfile for CappedLine {
    fn extent_m(&self) -> f64 {
        self.raw.extent_m()
    }

    fn height_m(&self, s: f64) -> f64 {
        if self.cap_m <= 0.0 {
            return 0.0;
        }
        self.raw.height_m(s).min(self.cap_m)
    }

    /// The raw profile's: a lower line is sampled as finely as the full one.
    fn shortest_feature_m(&self) -> f64 {
        self.raw.shortest_feature_m()
    }

    fn max_slope(&self) -> f64 {
        if self.cap_m <= 0.0 {
            0.0
        } else {
            self.raw.max_slope()
        }
    }

    fn corners_m(&self) -> Vec<f64> {
        self.corners_m.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::flat_top::{FlatTop, RampShape};

    fn pr32() -> (FlatTop, Lateral) {
        // 75 mm, 1:8 on/off ramps (0.6 m), 1:4 side ramps, 1.4 m plateau width.
        let top = FlatTop::new(0.075, 0.6, 2.5, RampShape::Straight).unwrap();
        let lateral = Lateral::Cushion {
            plateau_width_m: 1.4,
            side_ramp_ratio: 4.0,
        };
        (top, lateral)
    }

    #[test]
    fn a_cushion_line_is_the_flat_top_cut_by_the_side_ramp() {
        let (top, lateral) = pr32();
        assert!((lateral.base_width_m(0.075).unwrap() - 2.0).abs() < 1e-12);
        // On the plateau: the whole profile.
        let on = lateral.line(Box::new(top), 0.075, 0.5);
        assert_eq!(on.height_m(1.0), top.height_at(1.0));
        // Halfway down the side ramp (0.15 m outside the plateau): half the height, reached
        // on the same 1:8 ramp, so 0.3 m from the start.
        let side = lateral.line(Box::new(top), 0.075, -(0.7 + 0.15));
        assert!((side.height_m(2.0) - 0.0375).abs() < 1e-15);
        assert!((side.height_m(0.3) - 0.0375).abs() < 1e-12);
        assert!((side.height_m(0.15) - 0.01875).abs() < 1e-12);
        let corners = side.corners_m();
        assert!(
            corners.iter().any(|c| (c - 0.3).abs() < 1e-9),
            "{corners:?}"
        );
        assert!(
            corners.iter().any(|c| (c - 3.4).abs() < 1e-9),
            "{corners:?}"
        );
        // Outside the base: nothing.
        let off = lateral.line(Box::new(top), 0.075, 1.01);
        assert_eq!(off.height_m(1.0), 0.0);
        assert_eq!(off.extent_m(), top.length_m());
    }

    #[test]
    fn a_one_sided_bump_covers_its_side_only() {
        let (top, _) = pr32();
        let left = Lateral::OneSided { side: Side::Left };
        assert_eq!(left.line(Box::new(top), 0.075, 0.8).height_m(1.0), 0.075);
        assert_eq!(left.line(Box::new(top), 0.075, -0.8).height_m(1.0), 0.0);
        let right = Lateral::OneSided { side: Side::Right };
        assert_eq!(right.line(Box::new(top), 0.075, -0.8).height_m(1.0), 0.075);
        assert_eq!(Side::from_name(" RIGHT ").unwrap(), Side::Right);
        assert!(Side::from_name("up").is_err());
    }

    #[test]
    fn cushion_values_outside_their_range_are_refused_by_name() {
        let narrow = Lateral::Cushion {
            plateau_width_m: 0.01,
            side_ramp_ratio: 4.0,
        };
        assert!(
            narrow
                .validate()
                .unwrap_err()
                .to_string()
                .contains("plateau width")
        );
        let steep = Lateral::Cushion {
            plateau_width_m: 1.4,
            side_ramp_ratio: 0.5,
        };
        assert!(
            steep
                .validate()
                .unwrap_err()
                .to_string()
                .contains("side ramp")
        );
        let nan = Lateral::Cushion {
            plateau_width_m: 1.4,
            side_ramp_ratio: f64::NAN,
        };
        assert!(nan.validate().is_err());
    }
}
