//! The paper's bump (§3): the circular segment built from length and height, its exact profile,
//! and the paper's N-segments-per-half discretization.

use serde::Serialize;

use crate::error::Result;
use crate::model::road::limits::check_hump;
use crate::model::road::polyline::Polyline;
use crate::model::road::surface::RoadProfile;

/// The geometry of a circular bump (paper Fig. 1): a circle of radius R cut by a chord of
/// length L, leaving a segment of height H; α is the half-angle the chord subtends at the centre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CircularSegment {
    /// Chord length L (m).
    pub length_m: f64,
    /// Height H (m).
    pub height_m: f64,
    /// cos α, the non-trivial root of the paper's quadratic (eq. 7–8).
    pub cos_alpha: f64,
    /// α (rad).
    pub alpha_rad: f64,
    /// Radius R of the circle (m).
    pub radius_m: f64,
}

impl CircularSegment {
    /// Builds the segment; `H ≤ L/2` (at most a semicircle), and both within the bump bounds
    /// ([`MIN_BUMP_HEIGHT_M`](crate::model::road::limits::MIN_BUMP_HEIGHT_M) …).
    pub fn new(length_m: f64, height_m: f64) -> Result<Self> {
        check_hump("circular", length_m, height_m)?;
        Ok(Self::from_checked(length_m, height_m))
    }

    /// The segment for a length and height already checked to be positive and finite with
    /// `H ≤ L/2` (up to rounding), outside the bounds of a bump of its own: a flat-top's
    /// circular ramps are halves of such a segment, and may be shorter than any hump.
    pub(crate) fn from_checked(length_m: f64, height_m: f64) -> Self {
        // A height a rounding step above L/2 is the semicircle.
        let height_m = height_m.min(length_m / 2.0);
        let cos_alpha = Self::cos_alpha_root(length_m, height_m);
        // α itself from the half-angle identity tan(α/2) = H / (L/2): the same angle as
        // acos(cos_alpha), without acos's loss of precision near α = 0.
        let alpha_rad = 2.0 * (2.0 * height_m).atan2(length_m);
        let quarter = length_m * length_m / 4.0;
        let radius_m = (quarter + height_m * height_m) / (2.0 * height_m);
        CircularSegment {
            length_m,
            height_m,
            cos_alpha,
            alpha_rad,
            radius_m,
        }
    }

    /// The non-trivial root x = cos α of the paper's quadratic (eq. 7–8)
    /// `(L²/4 + H²)·x² − (L²/2)·x + (L²/4 − H²) = 0`.
    ///
    /// One root is always x = 1 (α = 0, no bump); by Vieta the other is the ratio of the constant
    /// and leading coefficients, which avoids the cancellation the textbook formula suffers when
    /// H ≪ L.
    pub fn cos_alpha_root(length_m: f64, height_m: f64) -> f64 {
        let quarter = length_m * length_m / 4.0;
        let h2 = height_m * height_m;
        (quarter - h2) / (quarter + h2)
    }

    /// R from the length, eq. 9: `R = L / (2 sin α)`.
    pub fn radius_from_length(&self) -> f64 {
        self.length_m / (2.0 * self.alpha_rad.sin())
    }

    /// R from the height, eq. 10: `R = H / (1 − cos α)`.
    pub fn radius_from_height(&self) -> f64 {
        self.height_m / (1.0 - self.cos_alpha)
    }

    /// α in degrees.
    pub fn alpha_deg(&self) -> f64 {
        self.alpha_rad.to_degrees()
    }

    /// Exact profile `y(x) = √(R² − (x − L/2)²) − (R − H)` for `0 ≤ x ≤ L`, zero elsewhere.
    ///
    /// Written as `H − d²/(R + √(R² − d²))` (d = x − L/2), algebraically the same, because a flat
    /// bump has R ≫ H and the direct form would subtract two nearly equal numbers.
    pub fn height_at(&self, x: f64) -> f64 {
        if !(0.0..=self.length_m).contains(&x) {
            return 0.0;
        }
        let d = x - self.length_m / 2.0;
        let r = self.radius_m;
        let root = (r * r - d * d).max(0.0).sqrt();
        (self.height_m - d * d / (r + root)).max(0.0)
    }

    /// The rolling rigid circle of radius `r` over this segment, in closed form: the centre's
    /// height above its height on the flat road, the centre above `x` (x = 0 at the segment's
    /// start). The contact height `h(ξ) + √(r² − (ξ − x)²)` is concave on the arc (a sum of
    /// two concave arcs), so its largest value there is where the arc's normal passes through
    /// the centre, at `ξ* = L/2 + (x − L/2)·R/(R + r)`, with the centre on the circle of radius
    /// `R + r` about the arc's centre, at least `r` above the road. `ξ*` is off the arc only
    /// when the centre is off the segment, where the arc's best is at an edge (height 0) and
    /// the flat road directly below holds the wheel at `r`. So the height is that arc's above
    /// `r`, or 0. The arc's height is written as `H + r − d²/((R + r) + √((R + r)² − d²))`
    /// (d = x − L/2), as [`CircularSegment::height_at`] avoids the difference of two nearly
    /// equal numbers.
    pub fn enveloped_height_at(&self, x: f64, r: f64) -> f64 {
        if x.is_nan() {
            return x;
        }
        let length = self.length_m;
        let d = x - length / 2.0;
        let big = self.radius_m + r;
        let foot = length / 2.0 + d * (self.radius_m / big);
        if !(0.0..=length).contains(&foot) {
            return 0.0;
        }
        let root = (big * big - d * d).max(0.0).sqrt();
        (self.height_m + r - d * d / (big + root)).max(r) - r
    }

    /// Steepest slope, at the edges: `tan α = (L/2)/(R − H)` (infinite for a semicircle; the
    /// reports show it as [`VERTICAL_SLOPE`](crate::model::road::limits::VERTICAL_SLOPE), see
    /// [`Geometry::max_slope`](crate::model::road::bump::Geometry::max_slope)).
    pub fn max_slope(&self) -> f64 {
        self.length_m / 2.0 / (self.radius_m - self.height_m)
    }

    /// Area between the arc and the road (m²), closed form `R²/2 · (2α − sin 2α)`.
    ///
    /// For a flat bump `2α − sin 2α` is a difference of nearly equal numbers, so below 0.1 it is
    /// taken from its series, which loses nothing.
    pub fn area_m2(&self) -> f64 {
        let x = 2.0 * self.alpha_rad;
        let x_minus_sin = if x < 0.1 {
            // x³/3! − x⁵/5! + x⁷/7! − x⁹/9! + x¹¹/11!; the next term is below 1e-19 of the first.
            let x2 = x * x;
            x * x2 / 6.0
                * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0 * (1.0 - x2 / 110.0))))
        } else {
            x - x.sin()
        };
        self.radius_m * self.radius_m / 2.0 * x_minus_sin
    }

    /// Vertices of the paper's discretization of the left half (Fig. 2, eq. 12):
    /// `α_k = α·(N − k)/N`, `x_k = L/2 − R sin α_k`, `y_k = R cos α_k − R cos α`, k = 0..N,
    /// from the edge (y = 0) to the crest (y = H).
    ///
    /// The paper prints y₃ as a difference of neighbours; with y₄ = H absolute that is a typo,
    /// and every height here is absolute.
    pub fn paper_vertices(&self, points_per_half: u32) -> Vec<(f64, f64)> {
        let n = f64::from(points_per_half.max(1));
        let (r, alpha) = (self.radius_m, self.alpha_rad);
        (0..=points_per_half.max(1))
            .map(|k| {
                let alpha_k = alpha * (n - f64::from(k)) / n;
                let x = self.length_m / 2.0 - r * alpha_k.sin();
                // R (cos α_k − cos α) as a product of sines: no cancellation for flat bumps.
                let y = 2.0 * r * ((alpha + alpha_k) / 2.0).sin() * ((alpha - alpha_k) / 2.0).sin();
                (x, y)
            })
            .collect()
    }

    /// The paper's profile as a road input (eq. 11): the wheel moves along each chord at the
    /// vehicle speed, so the distance coordinate is the length travelled along the chords, and
    /// the right half mirrors the left.
    pub fn paper_polyline(&self, points_per_half: u32) -> Polyline {
        let left = self.paper_vertices(points_per_half);
        let mut heights: Vec<f64> = left.iter().map(|&(_, y)| y).collect();
        let mut chords: Vec<f64> = left
            .windows(2)
            .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
            .collect();
        // Mirror: the crest is shared, the right half retraces the chords in reverse.
        heights.extend(left.iter().rev().skip(1).map(|&(_, y)| y));
        let mirrored: Vec<f64> = chords.iter().rev().copied().collect();
        chords.extend(mirrored);
        let mut distance = Vec::with_capacity(heights.len());
        let mut s = 0.0;
        distance.push(s);
        for chord in chords {
            s += chord;
            distance.push(s);
        }
        Polyline {
            distance_m: distance,
            height_m: heights,
        }
    }
}

impl RoadProfile for CircularSegment {
    fn extent_m(&self) -> f64 {
        self.length_m
    }

    fn height_m(&self, s: f64) -> f64 {
        self.height_at(s)
    }

    fn max_slope(&self) -> f64 {
        CircularSegment::max_slope(self)
    }

    fn corners_m(&self) -> Vec<f64> {
        vec![0.0, self.length_m]
    }

    fn enveloped_height_m(&self, s: f64, radius_m: f64) -> Option<f64> {
        Some(self.enveloped_height_at(s, radius_m))
    }
}
