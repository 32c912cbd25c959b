//! Bump geometry against closed forms (paper §3).

use bumpsim::model::road::Polyline;
use bumpsim::{Bump, CircularSegment, ProfileMode, RoadProfile};

/// Bumps from the paper: its worked example, the prefabricated modules of Table 3, and a
/// semicircle (the largest height allowed).
const BUMPS: [(f64, f64); 6] = [
    (4.0, 0.06),
    (0.9, 0.10),
    (0.6, 0.05),
    (0.6, 0.07),
    (0.3, 0.03),
    (1.0, 0.5),
];

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn both_radius_formulas_of_the_paper_agree() {
    for (l, h) in BUMPS {
        let g = CircularSegment::new(l, h).unwrap();
        let (from_length, from_height) = (g.radius_from_length(), g.radius_from_height());
        assert!(
            rel(from_length, from_height) < 1e-12,
            "L={l} H={h}: {from_length} vs {from_height}"
        );
        // And both equal the chord–sagitta formula R = (L²/4 + H²)/(2H).
        let sagitta = (l * l / 4.0 + h * h) / (2.0 * h);
        assert!(rel(from_length, sagitta) < 1e-12);
        assert!(rel(g.radius_m, sagitta) < 1e-15);
    }
}

#[test]
fn cos_alpha_solves_the_papers_quadratic_and_the_other_root_is_one() {
    for (l, h) in BUMPS {
        let g = CircularSegment::new(l, h).unwrap();
        let (a, b, c) = (l * l / 4.0 + h * h, -l * l / 2.0, l * l / 4.0 - h * h);
        let x = g.cos_alpha;
        assert!(
            (a * x * x + b * x + c).abs() < 1e-13 * a,
            "residual at L={l} H={h}"
        );
        assert!((a + b + c).abs() < 1e-15 * a, "x = 1 is the trivial root");
        // The angle computed from the half-angle identity has the same cosine.
        assert!((g.alpha_rad.cos() - x).abs() < 1e-14);
        // Paper's example: L = 4 m, H = 6 cm gives R ≈ 33.36 m.
        if (l, h) == (4.0, 0.06) {
            assert!((g.radius_m - 33.363_333).abs() < 1e-5);
        }
    }
}

#[test]
fn exact_profile_starts_and_ends_at_road_level_and_peaks_at_h() {
    for (l, h) in BUMPS {
        let g = CircularSegment::new(l, h).unwrap();
        assert_eq!(g.height_at(0.0), 0.0);
        assert!(g.height_at(l).abs() < 1e-15);
        assert!(rel(g.height_at(l / 2.0), h) < 1e-15);
        assert_eq!(g.height_at(-0.1), 0.0);
        assert_eq!(g.height_at(l + 0.1), 0.0);
        for i in 0..=100 {
            let x = l * i as f64 / 100.0;
            let (y, mirror) = (g.height_at(x), g.height_at(l - x));
            assert!((y - mirror).abs() < 1e-14, "symmetry at x={x}");
            assert!((0.0..=h).contains(&y));
            // On the circle: distance to the centre (L/2, H − R) is R.
            let r = (x - l / 2.0).hypot(y - (h - g.radius_m));
            assert!(rel(r, g.radius_m) < 1e-12, "x={x}");
        }
    }
}

#[test]
fn exact_profile_is_continuous() {
    for (l, h) in BUMPS {
        let g = CircularSegment::new(l, h).unwrap();
        // The steepest slope of the arc is tan α at the edges; no jump exceeds slope × step.
        let step = l * 1e-6;
        let bound = g.alpha_rad.tan() * step * 1.0001 + 1e-15;
        let mut x = -step;
        let mut previous = g.height_at(x);
        while x < l + step {
            x += step;
            let y = g.height_at(x);
            if g.alpha_rad < 1.5 {
                assert!((y - previous).abs() <= bound, "jump at x={x}");
            }
            previous = y;
        }
    }
}

/// Composite Simpson rule with n (even) intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n)
        .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + f(b) + inner) * h / 3.0
}

#[test]
fn segment_area_matches_the_closed_form() {
    for (l, h) in BUMPS {
        let g = CircularSegment::new(l, h).unwrap();
        let numeric = simpson(|x| g.height_at(x), 0.0, l, 200_000);
        // Independent closed form: area of a circular segment of chord c and sagitta s,
        // R² acos((R − s)/R) − (R − s) √(2Rs − s²).
        let r = g.radius_m;
        let independent = r * r * ((r - h) / r).acos() - (r - h) * (2.0 * r * h - h * h).sqrt();
        assert!(rel(g.area_m2(), independent) < 1e-9, "L={l} H={h}");
        // A semicircle's vertical tangents limit Simpson's accuracy; flat bumps are far better.
        let tolerance = if h == l / 2.0 { 1e-5 } else { 1e-8 };
        assert!(
            rel(numeric, g.area_m2()) < tolerance,
            "L={l} H={h}: {numeric} vs {}",
            g.area_m2()
        );
    }
}

#[test]
fn paper_vertices_lie_on_the_arc_from_edge_to_crest() {
    let g = CircularSegment::new(4.0, 0.06).unwrap();
    let vertices = g.paper_vertices(3);
    assert_eq!(
        vertices.len(),
        4,
        "N = 3 segments per half has 4 vertices, as in the paper's Fig. 2"
    );
    assert!(vertices[0].0.abs() < 1e-12 && vertices[0].1.abs() < 1e-15);
    assert!((vertices[3].0 - 2.0).abs() < 1e-12 && rel(vertices[3].1, 0.06) < 1e-12);
    for &(x, y) in &vertices {
        assert!(
            (g.height_at(x) - y).abs() < 1e-14,
            "vertex ({x}, {y}) is on the arc"
        );
    }
}

/// Largest vertical gap between the paper's vertices joined by straight lines (in the road's
/// horizontal coordinate) and the arc.
fn max_deviation(g: &CircularSegment, n: u32) -> f64 {
    let left = g.paper_vertices(n);
    let mut vertices = left.clone();
    vertices.extend(left.iter().rev().skip(1).map(|&(x, y)| (g.length_m - x, y)));
    let polyline = Polyline {
        distance_m: vertices.iter().map(|v| v.0).collect(),
        height_m: vertices.iter().map(|v| v.1).collect(),
    };
    (0..=4000)
        .map(|i| {
            let x = g.length_m * i as f64 / 4000.0;
            (polyline.height_m(x) - g.height_at(x)).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn paper_discretization_converges_to_the_exact_profile() {
    for (l, h) in [(4.0, 0.06), (0.9, 0.10)] {
        let g = CircularSegment::new(l, h).unwrap();
        let mut previous = f64::INFINITY;
        for n in [1, 2, 4, 8, 16, 32, 64] {
            let polyline = g.paper_polyline(n);
            let deviation = max_deviation(&g, n);
            assert!(deviation < previous, "N={n}: {deviation} ≥ {previous}");
            previous = deviation;
            // The path along the chords approaches the arc length 2Rα from below.
            let arc = 2.0 * g.radius_m * g.alpha_rad;
            assert!(polyline.extent_m() <= arc * (1.0 + 1e-12));
            assert!(polyline.extent_m() >= l);
        }
        // A chord's gap to its arc, measured square to the chord, is the sagitta
        // R(1 − cos(α/2N)); measured vertically it grows by at most 1/cos of the chord's slope.
        let sagitta = g.radius_m * (1.0 - (g.alpha_rad / 128.0).cos());
        let steepest = sagitta / g.alpha_rad.cos();
        assert!(
            previous >= sagitta * 0.999 && previous <= steepest * 1.001,
            "N=64 deviates {previous} m, sagitta {sagitta} m"
        );
        assert!(previous < 1e-3 * h);
        let fine = g.paper_polyline(4096);
        let arc = 2.0 * g.radius_m * g.alpha_rad;
        assert!(rel(fine.extent_m(), arc) < 1e-6);
    }
}

#[test]
fn paper_profile_is_symmetric_and_reaches_h() {
    let g = CircularSegment::new(0.9, 0.10).unwrap();
    let p = g.paper_polyline(5);
    let e = p.extent_m();
    assert!(rel(p.height_m(e / 2.0), 0.10) < 1e-12);
    for i in 0..=50 {
        let s = e * i as f64 / 50.0;
        assert!((p.height_m(s) - p.height_m(e - s)).abs() < 1e-12);
    }
    assert_eq!(p.height_m(-1e-9), 0.0);
    assert_eq!(p.height_m(e + 1e-9), 0.0);
}

#[test]
fn invalid_bumps_name_the_field_and_the_range() {
    let cases = [
        (1.0, 0.6, "height", "length/2"),
        (4.0, 0.0, "height", "from 0.001 m to 1 m"),
        (4.0, -0.1, "height", "from 0.001 m to 1 m"),
        (0.0, 0.06, "length", "from 0.05 m to 200 m"),
        (-1.0, 0.06, "length", "from 0.05 m to 200 m"),
        (f64::NAN, 0.06, "length", "finite"),
        (4.0, f64::INFINITY, "height", "finite"),
    ];
    for (l, h, field, range) in cases {
        let bump = Bump::Circular {
            length_m: l,
            height_m: h,
        };
        let message = bump.validate().unwrap_err().to_string();
        assert!(
            message.starts_with(&format!("invalid {field}:")),
            "{message}"
        );
        assert!(message.contains(range), "{message}");
        assert!(bump.profile(ProfileMode::Exact).is_err());
    }
    let bump = Bump::PAPER_EXAMPLE;
    assert!(
        bump.profile(ProfileMode::Paper { points_per_half: 0 })
            .is_err()
    );
    assert!(
        bump.profile(ProfileMode::Paper { points_per_half: 1 })
            .is_ok()
    );
}
