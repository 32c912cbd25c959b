//! Tyre enveloping: a point contact follows every corner of a short bump, a real tyre bridges
//! it. bumpsim offers the simplest filter that captures this, the rolling rigid circle: a wheel
//! of radius r rolling over the raw profile h keeps its centre at the highest point where the
//! circle still touches the road, so the road input becomes
//!
//! ```text
//! z_eff(x) = max over |ξ − x| ≤ r of [ h(ξ) + √(r² − (ξ − x)²) ] − r
//! ```
//!
//! (a grey-scale dilation of h by a half-disc). It is off by default: the paper's model has a
//! point contact.
//!
//! A scenario turns it on with `enveloping` ([`crate::model::scenario::Scenario::road_profile`]).

use crate::error::{Error, Result, require_positive};
use crate::model::road::surface::RoadProfile;

/// Largest tyre radius the filter accepts (m): the largest car, truck and agricultural tyres
/// stay below it.
pub const MAX_TYRE_RADIUS_M: f64 = 1.0;

/// Samples of the search window between the candidate corners; the maximum is then refined
/// around every sampled local maximum.
const WINDOW_SAMPLES: usize = 64;

/// A raw profile seen through a rigid tyre of radius r. As a [`RoadProfile`] its distance
/// coordinate starts one radius before the raw profile (`s = x + r`), where the tyre can first
/// touch the bump, and its extent is the raw extent plus 2r.
#[derive(Debug)]
pub struct EnvelopedProfile {
    raw: Box<dyn RoadProfile>,
    radius_m: f64,
    /// Half-width of the stretch around the wheel centre where a contact can lift the wheel.
    window_m: f64,
    /// The raw profile's corners, evaluated exactly.
    corners_m: Vec<f64>,
}

impl EnvelopedProfile {
    /// The raw profile seen through a tyre of radius `radius_m`, `0 < r ≤ MAX_TYRE_RADIUS_M`.
    pub fn new(raw: Box<dyn RoadProfile>, radius_m: f64) -> Result<Self> {
        require_positive("tyre_radius_m", radius_m, "m")?;
        if radius_m > MAX_TYRE_RADIUS_M {
            return Err(Error::input(
                "tyre_radius_m",
                format!(
                    "{} m is not allowed for tyre enveloping; it must be greater than 0 m and at most {MAX_TYRE_RADIUS_M} m",
                    crate::error::num(radius_m)
                ),
            ));
        }
        // A contact at distance u from the centre lifts the wheel above the contact straight
        // below it only if h(ξ) + √(r² − u²) > h(x) + r. With |h(ξ) − h(x)| ≤ S|u| that needs
        // S|u| > r − √(r² − u²), which for S < 1 means |u| < 2rS/(1 + S²); for S ≥ 1 the whole
        // radius can matter.
        let slope = raw.max_slope();
        let window_m = if slope < 1.0 {
            (2.0 * radius_m * slope / (1.0 + slope * slope) * (1.0 + 1e-9)).min(radius_m)
        } else {
            radius_m
        };
        let mut corners_m = raw.corners_m();
        corners_m.retain(|c| c.is_finite());
        corners_m.sort_by(f64::total_cmp);
        Ok(EnvelopedProfile {
            raw,
            radius_m,
            window_m,
            corners_m,
        })
    }

    /// The raw profile.
    pub fn raw(&self) -> &dyn RoadProfile {
        self.raw.as_ref()
    }

    /// The tyre radius (m).
    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    /// How far before the raw profile's start this profile's distance coordinate starts (m):
    /// `s = x + lead_m()`. It is the tyre radius.
    pub fn lead_m(&self) -> f64 {
        self.radius_m
    }

    /// The effective height with the wheel centre above raw position `x` (x = 0 where the raw
    /// profile starts): the centre's height above its height on a flat road.
    pub fn height_at(&self, x: f64) -> f64 {
        let r = self.radius_m;
        let raw = self.raw.as_ref();
        let centre = |xi: f64| {
            let u = xi - x;
            raw.height_m(xi) + (r * r - u * u).max(0.0).sqrt()
        };
        // The contact straight below the centre: the wheel never sinks below the road.
        let below = centre(x);
        // Off the raw profile the road is flat, and a flat contact never beats `below`; the
        // profile's ends (height 0) are inside [0, extent] and get sampled there.
        let lo = (x - self.window_m).max(0.0);
        let hi = (x + self.window_m).min(raw.extent_m());
        // Also when x is NaN: no window, nothing to search.
        if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
            return below - r;
        }
        let mut candidates: Vec<f64> = Vec::with_capacity(WINDOW_SAMPLES + 8);
        let step = (hi - lo) / WINDOW_SAMPLES as f64;
        candidates.extend((0..=WINDOW_SAMPLES).map(|i| lo + step * i as f64));
        candidates.push(hi);
        if (lo..=hi).contains(&x) {
            candidates.push(x);
        }
        let first = self.corners_m.partition_point(|&c| c < lo);
        let last = self.corners_m.partition_point(|&c| c <= hi);
        candidates.extend_from_slice(&self.corners_m[first..last]);
        candidates.sort_by(f64::total_cmp);
        candidates.dedup();
        let values: Vec<f64> = candidates.iter().map(|&xi| centre(xi)).collect();
        let mut best = values.iter().copied().fold(below, f64::max);
        // Refine each sampled local maximum on both neighbouring intervals: between candidates
        // the profile has no corner, so each interval holds at most a smooth peak.
        let n = candidates.len();
        for i in 0..n {
            let left_ok = i == 0 || values[i] >= values[i - 1];
            let right_ok = i + 1 == n || values[i] >= values[i + 1];
            if !(left_ok && right_ok) {
                continue;
            }
            if i > 0 {
                best = best.max(golden_max(&centre, candidates[i - 1], candidates[i]));
            }
            if i + 1 < n {
                best = best.max(golden_max(&centre, candidates[i], candidates[i + 1]));
            }
        }
        best - r
    }
}

/// The largest value of `f` found by golden-section search on `[a, b]` (exact for a unimodal
/// `f` up to the bracket's final width of 1e-10 m).
fn golden_max(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let mut c = b - (b - a) * INV_PHI;
    let mut d = a + (b - a) * INV_PHI;
    let (mut fc, mut fd) = (f(c), f(d));
    let mut best = fc.max(fd);
    for _ in 0..100 {
        if b - a <= 1e-10 {
            break;
        }
        if fc >= fd {
            b = d;
            d = c;
            fd = fc;
            c = b - (b - a) * INV_PHI;
            fc = f(c);
            best = best.max(fc);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + (b - a) * INV_PHI;
            fd = f(d);
            best = best.max(fd);
        }
    }
    best
}

impl RoadProfile for EnvelopedProfile {
    fn extent_m(&self) -> f64 {
        self.raw.extent_m() + 2.0 * self.radius_m
    }

    fn height_m(&self, s: f64) -> f64 {
        let x = s - self.radius_m;
        if x < -self.radius_m || x > self.raw.extent_m() + self.radius_m {
            return 0.0;
        }
        self.height_at(x)
    }

    /// The raw profile's features: turning enveloping on never coarsens the time step.
    fn shortest_feature_m(&self) -> f64 {
        self.raw.shortest_feature_m().min(self.raw.extent_m())
    }

    /// The raw profile's segments, for the same reason.
    fn shortest_segment_m(&self) -> Option<crate::model::road::surface::Segment> {
        self.raw.shortest_segment_m()
    }

    /// A maximum of slope-S functions has slope at most S.
    fn max_slope(&self) -> f64 {
        self.raw.max_slope()
    }
}
