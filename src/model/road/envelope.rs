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

use std::sync::OnceLock;

use crate::error::{Error, Result, require_positive};
use crate::model::road::surface::RoadProfile;

/// Largest tyre radius the filter accepts (m): the largest car, truck and agricultural tyres
/// stay below it.
pub const MAX_TYRE_RADIUS_M: f64 = 1.0;

/// Samples of the search window in the reference filter (tests only).
#[cfg(test)]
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
    /// The upper envelope of the tyre circles over a grid of the raw profile, built on the
    /// first evaluation (a scenario builds its profile for checks that never evaluate it).
    envelope: OnceLock<Envelope>,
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
            envelope: OnceLock::new(),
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
    ///
    /// The maximum over the contact points is found in O(log n): the circles of radius r
    /// standing on a grid of the raw profile (its corners and ends included) have an upper
    /// envelope, built once in O(n) (any two such circles cross at most once, so a stack
    /// suffices). The grid point owning the envelope at `x` is the grid's best contact, and
    /// the exact one lies on the grid interval either side of it, where the profile is smooth:
    /// each is searched by Brent's method. The neighbouring pieces of the envelope are searched
    /// too when their grid contact comes within the grid's resolution of the best, so that a
    /// contact jumping from one part of the profile to another is not misread.
    ///
    /// A shape with a closed form ([`RoadProfile::enveloped_height_m`], the circular segment)
    /// gives its height directly.
    pub fn height_at(&self, x: f64) -> f64 {
        match self.raw.enveloped_height_m(x, self.radius_m) {
            Some(height) => height,
            None => self.height_at_searched(x),
        }
    }

    /// [`EnvelopedProfile::height_at`] by the envelope's search, whatever the shape.
    fn height_at_searched(&self, x: f64) -> f64 {
        let r = self.radius_m;
        let raw = self.raw.as_ref();
        let centre = |xi: f64| {
            let u = xi - x;
            raw.height_m(xi) + (r * r - u * u).max(0.0).sqrt()
        };
        // The contact straight below the centre: the wheel never sinks below the road.
        let below = centre(x);
        // Off the raw profile the road is flat, and a flat contact never beats `below`.
        let lo = (x - self.window_m).max(0.0);
        let hi = (x + self.window_m).min(raw.extent_m());
        // Also when x is NaN: no window, nothing to search.
        if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
            return below - r;
        }
        let envelope = self
            .envelope
            .get_or_init(|| Envelope::new(raw, r, &self.corners_m));
        envelope.best(x, lo, hi, &centre).max(below) - r
    }

    /// The filter as it was first written (64 samples of the window and its corners, each
    /// sampled local maximum refined by golden-section search): the reference the envelope is
    /// checked against.
    #[cfg(test)]
    fn height_at_sampled(&self, x: f64) -> f64 {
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

/// How far from a grid contact the contact height is probed for the side on which it rises
/// (m): far enough for the difference to stand above rounding, close enough that a best
/// contact within it is the grid contact to 1e-13 m.
const PROBE_M: f64 = 1e-7;

/// Grid intervals over the raw profile's extent for the envelope (its corners are added).
const ENVELOPE_GRID: usize = 1024;

/// The upper envelope of the circles of radius r centred on a grid of the raw profile: piece
/// `p` is owned by grid point `owners[p]` from `starts[p]` until the next piece starts.
#[derive(Debug)]
struct Envelope {
    xi: Vec<f64>,
    h: Vec<f64>,
    /// The raw heights a probe's distance ([`PROBE_M`]) before and after each grid point,
    /// where [`Envelope::best`] asks on which side of it the contact rises: they do not
    /// depend on the tyre's centre, so each is evaluated once per profile, not once per height.
    probes: Vec<[f64; 2]>,
    owners: Vec<usize>,
    starts: Vec<f64>,
    radius_m: f64,
    /// How far the best grid contact can fall short of the best contact on a neighbouring
    /// piece: the widest grid interval times a bound on the contact height's slope.
    resolution_m: f64,
}

impl Envelope {
    fn new(raw: &dyn RoadProfile, r: f64, corners_m: &[f64]) -> Self {
        let extent = raw.extent_m();
        let mut xi: Vec<f64> = (0..=ENVELOPE_GRID)
            .map(|i| extent * i as f64 / ENVELOPE_GRID as f64)
            .collect();
        xi.extend(
            corners_m
                .iter()
                .copied()
                .filter(|c| *c > 0.0 && *c < extent),
        );
        xi.sort_by(f64::total_cmp);
        xi.dedup();
        let h: Vec<f64> = xi.iter().map(|&x| raw.height_m(x)).collect();
        let probes: Vec<[f64; 2]> = xi
            .iter()
            .map(|&x| [raw.height_m(x - PROBE_M), raw.height_m(x + PROBE_M)])
            .collect();
        let widest = xi.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        // The contact height h(ξ) + √(r² − u²) changes along ξ by at most the profile's slope
        // plus the circle's, which a window narrower than r bounds; at the full radius it is
        // unbounded and the neighbours are always searched.
        let slope = raw.max_slope();
        let resolution_m = if slope < 1.0 {
            let u = 2.0 * r * slope / (1.0 + slope * slope);
            let circle = u / (r * r - u * u).max(0.0).sqrt();
            (slope + circle) * widest * 2.0
        } else {
            f64::INFINITY
        };
        let mut owners: Vec<usize> = Vec::with_capacity(xi.len());
        let mut starts: Vec<f64> = Vec::with_capacity(xi.len());
        for j in 0..xi.len() {
            loop {
                let Some(&i) = owners.last() else {
                    owners.push(j);
                    starts.push(f64::NEG_INFINITY);
                    break;
                };
                let from = crossing(xi[i], h[i], xi[j], h[j], r);
                if from <= *starts.last().expect("one start per owner") {
                    owners.pop();
                    starts.pop();
                    continue;
                }
                owners.push(j);
                starts.push(from);
                break;
            }
        }
        Envelope {
            xi,
            h,
            probes,
            owners,
            starts,
            radius_m: r,
            resolution_m,
        }
    }

    /// The grid contact of grid point `i` for the centre above `x`.
    fn grid_contact(&self, i: usize, x: f64) -> f64 {
        let (r, u) = (self.radius_m, self.xi[i] - x);
        self.h[i] + (r * r - u * u).max(0.0).sqrt()
    }

    /// The best contact for the centre above `x` among contacts in `[lo, hi]` (the window),
    /// `centre` the exact contact height at a point. A neighbouring piece owned by a grid point
    /// next to the owner's is the same contact, already searched.
    fn best(&self, x: f64, lo: f64, hi: f64, centre: &impl Fn(f64) -> f64) -> f64 {
        let piece = self.starts.partition_point(|&s| s <= x).saturating_sub(1);
        let owner = self.owners[piece];
        let mut best = f64::NEG_INFINITY;
        let search = |i: usize, best: &mut f64| {
            let (xi, n) = (&self.xi, self.xi.len());
            let sides = [(i.saturating_sub(1), i), (i, (i + 1).min(n - 1))];
            if xi[i] >= lo && xi[i] <= hi {
                // The grid contact, and on which side of it the contact rises: the profile
                // is smooth on each side, so the best contact is on a side where it rises.
                let here = self.grid_contact(i, x);
                *best = best.max(here);
                for (side, (ia, ib)) in sides.into_iter().enumerate() {
                    let (a, b) = (xi[ia].max(lo), xi[ib].min(hi));
                    let (end, probe) = if side == 0 {
                        (b, b - PROBE_M)
                    } else {
                        (a, a + PROBE_M)
                    };
                    if !(a < b && probe > a && probe < b) {
                        continue;
                    }
                    // The contact at the probe: from the kept raw height where the interval
                    // ends at the grid point (not cut by the window), the same sum as
                    // `centre(probe)`.
                    let rising = if end == xi[i] {
                        let (r, u) = (self.radius_m, probe - x);
                        self.probes[i][side] + (r * r - u * u).max(0.0).sqrt()
                    } else {
                        centre(probe)
                    };
                    if rising > here {
                        // Three points of the contact on the interval are known: the probe,
                        // the grid point and the far end (its grid contact when it is a grid
                        // point inside the window), so Brent's method starts with a
                        // parabolic step instead of golden sections.
                        let (j, far) = if side == 0 { (ia, a) } else { (ib, b) };
                        let far_contact = (xi[j] == far).then(|| self.grid_contact(j, x));
                        let seeds = Seeds {
                            x: (probe, rising),
                            w: (end, here),
                            v: far_contact.map_or((end, here), |c| (far, c)),
                        };
                        *best = best.max(brent_from(centre, a, b, Some(seeds)));
                    }
                }
            } else {
                for (a, b) in sides {
                    let (a, b) = (xi[a].max(lo), xi[b].min(hi));
                    if a < b {
                        *best = best.max(brent_max(centre, a, b));
                    }
                }
            }
        };
        search(owner, &mut best);
        let level = self.grid_contact(owner, x) - self.resolution_m;
        for p in [piece.wrapping_sub(1), piece + 1] {
            if let Some(&i) = self.owners.get(p)
                && i.abs_diff(owner) > 2
                && self.grid_contact(i, x) >= level
            {
                search(i, &mut best);
            }
        }
        best
    }
}

/// Where the circle of radius r centred at `(xj, hj)` starts to lie above the one centred at
/// `(xi, hi)`, `xi < xj`: the upper arcs of two equal circles cross at most once on their
/// common span `[xj − r, xi + r]`, the later one above to the right of the crossing.
fn crossing(xi: f64, hi: f64, xj: f64, hj: f64, r: f64) -> f64 {
    let arc = |x0: f64, h0: f64, x: f64| {
        let u = x - x0;
        h0 + (r * r - u * u).max(0.0).sqrt()
    };
    let (lo, hi_x) = (xj - r, xi + r);
    if lo >= hi_x || arc(xj, hj, lo) >= arc(xi, hi, lo) {
        return lo;
    }
    if arc(xj, hj, hi_x) <= arc(xi, hi, hi_x) {
        return hi_x;
    }
    // The upper meeting point of the two circles, on the perpendicular bisector of their
    // centres, clamped into the span against rounding.
    let (dx, dh) = (xj - xi, hj - hi);
    let d = dx.hypot(dh);
    let t = (r * r - 0.25 * d * d).max(0.0).sqrt();
    (0.5 * (xi + xj) - t * dh / d).clamp(lo, hi_x)
}

/// The largest value of `f` on `[a, b]` by Brent's method (golden sections and parabolic
/// steps), to 1e-8 m: `f` is smooth there, so a handful of evaluations suffice where golden
/// sections alone take about forty. An interior maximum is then missed by at most
/// `|f''|·δ²/2`, below 1e-13 m even for the sharpest arc of the tests (a semicircle's edge
/// under a 5 cm tyre, `|f''|` near 800 /m); a maximum at a corner or a grid point is its own
/// grid contact, taken exactly. (At 1e-9 m a height took 12.7 evaluations of the profile, at
/// 1e-8 m 7.7, for no difference above 1e-12 m; the kept probes and the seeds of
/// [`brent_from`] brought it to 4.8.)
fn brent_max(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    brent_from(f, a, b, None)
}

/// Three points of `f` already known when a search starts (abscissa, value), all in the
/// bracket; the search takes the best of them as its `x`, the next as `w`.
#[derive(Debug, Clone, Copy)]
struct Seeds {
    x: (f64, f64),
    w: (f64, f64),
    v: (f64, f64),
}

/// [`brent_max`], starting from `seeds` where given: its first step is then the parabola
/// through them, not a golden section.
fn brent_from(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64, seeds: Option<Seeds>) -> f64 {
    const GOLDEN: f64 = 0.381_966_011_250_105_1;
    const TOLERANCE: f64 = 1e-8;
    let (mut x, mut fx, mut w, mut fw, mut v, mut fv, mut e);
    match seeds {
        Some(Seeds {
            x: sx,
            w: sw,
            v: sv,
        }) => {
            // Best first, as the method keeps them.
            let mut known = [sx, sw, sv];
            known.sort_by(|p, q| q.1.total_cmp(&p.1));
            let [sx, sw, sv] = known;
            (x, fx, w, fw, v, fv) = (sx.0, -sx.1, sw.0, -sw.1, sv.0, -sv.1);
            // A step before last as wide as the bracket lets the first parabola be taken.
            e = b - a;
        }
        None => {
            x = a + GOLDEN * (b - a);
            fx = -f(x);
            (w, fw, v, fv) = (x, fx, x, fx);
            e = 0.0;
        }
    }
    let mut d: f64 = 0.0;
    for _ in 0..100 {
        let middle = 0.5 * (a + b);
        let tol1 = TOLERANCE + 1e-15 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - middle).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let previous = e;
            if p.abs() < (0.5 * q * previous).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(middle - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= middle { a - x } else { b - x };
            d = GOLDEN * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = -f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    -fx
}

/// The largest value of `f` found by golden-section search on `[a, b]` (exact for a unimodal
/// `f` up to the bracket's final width of 1e-10 m).
#[cfg(test)]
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

#[cfg(test)]
mod tests {
    use std::sync::atomic::{AtomicUsize, Ordering};

    use super::*;
    use crate::model::road::{CircularSegment, CosineHump, FlatTop, Parabola, RampShape};

    fn profiles() -> Vec<Box<dyn RoadProfile>> {
        let table = crate::model::road::ProfileTable::new(
            "spiky",
            vec![
                (0.0, 0.0),
                (0.05, 0.03),
                (0.1, 0.0),
                (0.3, 0.02),
                (0.32, 0.06),
                (0.4, 0.06),
                (0.45, -0.01),
                (0.6, 0.0),
            ],
        )
        .unwrap();
        vec![
            Box::new(CircularSegment::new(0.3, 0.1).unwrap()),
            Box::new(CircularSegment::new(0.9, 0.1).unwrap()),
            Box::new(CircularSegment::new(4.0, 0.06).unwrap()),
            Box::new(FlatTop::new(0.1, 1.0, 4.0, RampShape::Straight).unwrap()),
            Box::new(FlatTop::new(0.1, 0.15, 0.2, RampShape::Straight).unwrap()),
            Box::new(FlatTop::new(0.0762, 1.85, 3.0, RampShape::Circular).unwrap()),
            Box::new(CosineHump::new(0.5, 0.08).unwrap()),
            Box::new(Parabola::new(3.6576, 0.0762).unwrap()),
            Box::new(CircularSegment::new(0.9, 0.1).unwrap().paper_polyline(3)),
            crate::model::road::Bump::profile_table(table)
                .profile(crate::model::road::ProfileMode::Exact)
                .unwrap(),
        ]
    }

    #[test]
    fn the_envelope_gives_the_sampled_filters_heights() {
        for r in [0.3, 0.05, 0.6] {
            for raw in profiles() {
                let name = format!("{raw:?}");
                let extent = raw.extent_m();
                let enveloped = EnvelopedProfile::new(raw, r).unwrap();
                for i in 0..=1500 {
                    let x = -r + (extent + 2.0 * r) * i as f64 / 1500.0;
                    let (fast, reference) =
                        (enveloped.height_at(x), enveloped.height_at_sampled(x));
                    assert!(
                        (fast - reference).abs() <= 1e-12,
                        "{name}, r = {r}, x = {x}: {fast} against {reference}"
                    );
                }
            }
        }
    }

    /// The circular segment's closed form is the envelope's search, over segments from a
    /// shallow hump to the semicircle, tyres from 5 cm to 1 m, and centres from a radius
    /// before the segment to a radius after it (the edges and the arc's ends included).
    #[test]
    fn the_circular_segments_closed_form_is_the_searched_envelope() {
        let mut compared = 0;
        for (length, height) in [
            (0.3, 0.1),
            (0.9, 0.1),
            (4.0, 0.06),
            (3.7, 0.1),
            (0.5, 0.25),
            (1.2, 0.02),
        ] {
            let segment = CircularSegment::new(length, height).unwrap();
            for r in [0.05, 0.3, 0.6, 1.0] {
                let enveloped = EnvelopedProfile::new(Box::new(segment), r).unwrap();
                let big = segment.radius_m + r;
                // Where the arc's foot point reaches the edges.
                let reach = length / 2.0 * big / segment.radius_m;
                let mut xs: Vec<f64> = (0..=2000)
                    .map(|i| -r + (length + 2.0 * r) * i as f64 / 2000.0)
                    .collect();
                xs.extend([0.0, length, length / 2.0 - reach, length / 2.0 + reach]);
                for x in xs {
                    let (closed, searched) =
                        (enveloped.height_at(x), enveloped.height_at_searched(x));
                    assert!(
                        (closed - searched).abs() <= 1e-12,
                        "{length} x {height} m, r = {r}, x = {x}: {closed} against {searched}"
                    );
                    compared += 1;
                }
            }
        }
        assert!(compared > 40_000);
        assert!(
            EnvelopedProfile::new(Box::new(CircularSegment::new(0.9, 0.1).unwrap()), 0.3)
                .unwrap()
                .height_at(f64::NAN)
                .is_nan()
        );
    }

    /// A profile that counts its evaluations.
    #[derive(Debug)]
    struct Counted(CircularSegment, std::sync::Arc<AtomicUsize>);

    impl RoadProfile for Counted {
        fn extent_m(&self) -> f64 {
            self.0.extent_m()
        }
        fn height_m(&self, s: f64) -> f64 {
            self.1.fetch_add(1, Ordering::Relaxed);
            self.0.height_m(s)
        }
        fn max_slope(&self) -> f64 {
            self.0.max_slope()
        }
        fn corners_m(&self) -> Vec<f64> {
            self.0.corners_m()
        }
    }

    /// The work of the filter, counted in evaluations of the raw profile: the grid once, then
    /// about a dozen per height (at most twenty here). The sampled filter took about 150 per
    /// height.
    #[test]
    fn a_run_over_an_enveloped_bump_evaluates_the_raw_profile_a_few_times_per_sample() {
        let count = std::sync::Arc::new(AtomicUsize::new(0));
        let raw = Counted(CircularSegment::new(0.9, 0.1).unwrap(), count.clone());
        let enveloped = EnvelopedProfile::new(Box::new(raw), 0.3).unwrap();
        let samples = 720;
        let extent = enveloped.extent_m();
        for i in 0..samples {
            enveloped.height_m(extent * i as f64 / samples as f64);
        }
        let evaluations = count.load(Ordering::Relaxed);
        assert!(
            evaluations <= 3 * (ENVELOPE_GRID + 3) + 6 * samples,
            "{evaluations} evaluations for {samples} heights"
        );
    }
}
