//! The tyre enveloping filter against brute force and closed forms, its limits, and its use
//! by the simulator.

use bumpsim::model::road::{CosineHump, FlatTop, Parabola, ProfileTable};
use bumpsim::model::scenario::LEAD_IN_M;
use bumpsim::{
    Bump, CircularSegment, EnvelopedProfile, ProfileMode, RampShape, RoadProfile, Scenario,
    presets, simulate,
};

/// The definition itself, evaluated on a fine grid of contact points plus the profile's
/// corners: max over |ξ − x| ≤ r of h(ξ) + √(r² − (ξ − x)²), minus r.
fn brute_force(raw: &dyn RoadProfile, r: f64, x: f64, step: f64) -> f64 {
    let n = (2.0 * r / step).ceil() as usize;
    let centre = |xi: f64| {
        let u = xi - x;
        raw.height_m(xi) + (r * r - u * u).max(0.0).sqrt()
    };
    let grid = (0..=n)
        .map(|i| centre(x - r + 2.0 * r * i as f64 / n as f64))
        .fold(f64::NEG_INFINITY, f64::max);
    let corners = raw
        .corners_m()
        .into_iter()
        .filter(|c| (c - x).abs() <= r)
        .map(centre)
        .fold(f64::NEG_INFINITY, f64::max);
    grid.max(corners) - r
}

fn profiles() -> Vec<(&'static str, Box<dyn RoadProfile>)> {
    let spiky = ProfileTable::new(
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
        (
            "module 10 × 30",
            Box::new(CircularSegment::new(0.3, 0.1).unwrap()),
        ),
        (
            "module 10 × 90",
            Box::new(CircularSegment::new(0.9, 0.1).unwrap()),
        ),
        (
            "paper 4 m × 6 cm",
            Box::new(CircularSegment::new(4.0, 0.06).unwrap()),
        ),
        (
            "crossing, 1 m straight ramps",
            Box::new(FlatTop::new(0.1, 1.0, 4.0, RampShape::Straight).unwrap()),
        ),
        (
            "short straight-ramp table",
            Box::new(FlatTop::new(0.1, 0.15, 0.2, RampShape::Straight).unwrap()),
        ),
        (
            "Seminole-style table",
            Box::new(FlatTop::new(0.0762, 1.85, 3.0, RampShape::Circular).unwrap()),
        ),
        (
            "cosine 0.5 m",
            Box::new(CosineHump::new(0.5, 0.08).unwrap()),
        ),
        (
            "parabolic 12 ft",
            Box::new(Parabola::new(3.6576, 0.0762).unwrap()),
        ),
        (
            "paper polyline N = 3",
            Box::new(CircularSegment::new(0.9, 0.1).unwrap().paper_polyline(3)),
        ),
        ("measured-looking polyline", {
            let bump = Bump::profile_table(spiky);
            bump.profile(ProfileMode::Exact).unwrap()
        }),
    ]
}

#[test]
fn the_filter_matches_a_brute_force_maximum_over_the_tyre() {
    for r in [0.3, 0.05] {
        for ((name, raw), (_, copy)) in profiles().into_iter().zip(profiles()) {
            let extent = raw.extent_m();
            let enveloped = EnvelopedProfile::new(copy, r).unwrap();
            let mut worst: f64 = 0.0;
            for i in 0..=120 {
                let x = -r + (extent + 2.0 * r) * i as f64 / 120.0;
                let fast = enveloped.height_at(x);
                let truth = brute_force(raw.as_ref(), r, x, 1e-5);
                worst = worst.max((fast - truth).abs());
            }
            assert!(worst < 1e-8, "{name}, r = {r}: off by {worst} m");
        }
    }
}

#[test]
fn a_circular_bump_seen_through_a_tyre_is_the_circle_of_radius_r_plus_r_tyre() {
    // Over a convex arc the wheel centre runs on the concentric circle of radius R + r, and
    // off the arc on the road: the effective bump is the segment of radius R + r and height H.
    for (l, h) in [(0.3, 0.1), (0.9, 0.1), (0.6, 0.05), (3.7, 0.1), (4.0, 0.06)] {
        for r in [0.05, 0.3, 0.5] {
            let g = CircularSegment::new(l, h).unwrap();
            let big_r = g.radius_m + r;
            let wider = 2.0 * (h * (2.0 * big_r - h)).sqrt();
            let closed = CircularSegment::new(wider, h).unwrap();
            assert!((closed.radius_m - big_r).abs() < 1e-12 * big_r);
            let enveloped = EnvelopedProfile::new(Box::new(g), r).unwrap();
            for i in 0..=400 {
                let x = -r + (l + 2.0 * r) * i as f64 / 400.0;
                let expected = closed.height_at(x + (wider - l) / 2.0);
                let got = enveloped.height_at(x);
                assert!(
                    (got - expected).abs() < 1e-12,
                    "{l}×{h}, r={r}, x={x}: {got} vs {expected}"
                );
            }
        }
    }
}

#[test]
fn the_filter_tends_to_the_raw_profile_as_the_radius_shrinks() {
    for (name, _) in profiles() {
        let mut previous = f64::INFINITY;
        for r in [1e-2, 1e-3, 1e-4, 1e-6] {
            let raw = profiles()
                .into_iter()
                .find(|(n, _)| *n == name)
                .map(|(_, p)| p)
                .unwrap();
            let slope = raw.max_slope();
            let extent = raw.extent_m();
            let enveloped = EnvelopedProfile::new(raw, r).unwrap();
            // h ≤ z_eff ≤ h + r(√(1 + S²) − 1): the wheel never sinks below the road under its
            // centre, and a slope-S road lifts it at most that much.
            let bound = if slope.is_finite() {
                r * ((1.0 + slope * slope).sqrt() - 1.0)
            } else {
                r
            };
            let mut worst: f64 = 0.0;
            for i in 0..=2000 {
                let x = extent * i as f64 / 2000.0;
                let h = enveloped.raw().height_m(x);
                let z = enveloped.height_at(x);
                assert!(z >= h - 1e-15, "{name}, r={r}, x={x}: {z} < {h}");
                assert!(z <= h + bound + 1e-15, "{name}, r={r}, x={x}");
                worst = worst.max(z - h);
            }
            assert!(worst <= previous, "{name}: {worst} after {previous}");
            previous = worst;
        }
        // Linear in r: at r = 1 µm even the steepest profile here (slope 2.4) is within 2 µm.
        assert!(previous < 2e-6, "{name}: r = 1 µm still off by {previous}");
    }
}

#[test]
fn a_flat_road_stays_flat() {
    #[derive(Debug)]
    struct Flat;
    impl RoadProfile for Flat {
        fn extent_m(&self) -> f64 {
            5.0
        }
        fn height_m(&self, _s: f64) -> f64 {
            0.0
        }
    }
    for r in [0.01, 0.3, 1.0] {
        let enveloped = EnvelopedProfile::new(Box::new(Flat), r).unwrap();
        for i in -100..=600 {
            let x = i as f64 / 100.0;
            assert_eq!(enveloped.height_at(x), 0.0, "r={r}, x={x}");
        }
    }
}

#[test]
fn a_long_gentle_bump_is_almost_unchanged() {
    // 20 m × 5 cm: slope π·0.05/20 ≈ 0.008. A slope-S road lifts a wheel of radius r by at most
    // r(√(1 + S²) − 1) ≈ rS²/2 ≈ 9 µm, 0.02 % of the height.
    let raw = CosineHump::new(20.0, 0.05).unwrap();
    let enveloped = EnvelopedProfile::new(Box::new(raw), 0.3).unwrap();
    let mut worst: f64 = 0.0;
    for i in -50..=2050 {
        let x = i as f64 / 100.0;
        worst = worst.max((enveloped.height_at(x) - raw.height_at(x)).abs());
    }
    let s = raw.max_slope();
    assert!(worst <= 0.3 * ((1.0 + s * s).sqrt() - 1.0) + 1e-15);
    assert!(worst < 2e-4 * 0.05, "{worst}");
}

#[test]
fn the_effective_crest_is_the_raw_crest() {
    // The wheel is highest standing on the highest point: max z_eff = max h.
    for ((name, raw), (_, copy)) in profiles().into_iter().zip(profiles()) {
        let extent = raw.extent_m();
        let mut top = (0..=20_000)
            .map(|i| raw.height_m(extent * i as f64 / 20_000.0))
            .fold(f64::NEG_INFINITY, f64::max);
        top = raw
            .corners_m()
            .into_iter()
            .map(|c| raw.height_m(c))
            .fold(top, f64::max);
        let enveloped = EnvelopedProfile::new(copy, 0.3).unwrap();
        let effective_top = (0..=4000)
            .map(|i| enveloped.height_at(-0.3 + (extent + 0.6) * i as f64 / 4000.0))
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(effective_top <= top + 1e-12, "{name}");
        assert!(
            effective_top >= top - 1e-6,
            "{name}: {effective_top} vs {top}"
        );
    }
}

#[test]
fn bad_tyre_radii_are_refused() {
    for r in [0.0, -0.3, f64::NAN, 1.5] {
        let raw = Box::new(CircularSegment::new(0.9, 0.1).unwrap());
        let message = EnvelopedProfile::new(raw, r).unwrap_err().to_string();
        assert!(message.starts_with("invalid tyre_radius_m:"), "{message}");
    }
}

fn module_scenario(enveloping: bool) -> Scenario {
    let mut s = Scenario::new(
        presets::vehicle("D").unwrap(),
        Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        },
        ProfileMode::Exact,
        30.0,
    );
    s.enveloping = enveloping;
    s
}

#[test]
fn the_simulator_is_fed_the_effective_profile_and_keeps_the_time_step() {
    let (point, tyre) = (module_scenario(false), module_scenario(true));
    let (a, b) = (simulate(&point).unwrap(), simulate(&tyre).unwrap());
    assert_eq!(
        a.time_step_s, b.time_step_s,
        "enveloping never coarsens the step"
    );
    let r = tyre.vehicle.tyre_radius_m;
    let enveloped =
        EnvelopedProfile::new(tyre.bump.profile(ProfileMode::Exact).unwrap(), r).unwrap();
    let v = tyre.speed_mps;
    for (k, &t) in b.t_s.iter().enumerate() {
        // The road input starts where the tyre can first touch the bump.
        assert_eq!(b.road_front_m[k], enveloped.height_m(v * t - LEAD_IN_M));
        assert_eq!(
            b.road_rear_m[k],
            enveloped.height_m(v * t - LEAD_IN_M - tyre.vehicle.wheelbase_m)
        );
    }
    assert!((b.events.front_off_s - b.events.front_on_s - (0.9 + 2.0 * r) / v).abs() < 1e-12);
    assert!(
        b.peaks.vertical_acceleration.value < a.peaks.vertical_acceleration.value,
        "the tyre smooths the 90 cm module"
    );
}

#[test]
fn an_enveloped_module_drives_like_the_wider_circular_bump_it_becomes() {
    // End to end: the enveloped 10 × 90 module is the circular bump of radius R + r and the same
    // height, with a point contact, only shifted in time.
    let tyre = module_scenario(true);
    let r = tyre.vehicle.tyre_radius_m;
    let g = CircularSegment::new(0.9, 0.1).unwrap();
    let wider = 2.0 * (0.1 * (2.0 * (g.radius_m + r) - 0.1)).sqrt();
    let mut equivalent = module_scenario(false);
    equivalent.bump = Bump::Circular {
        length_m: wider,
        height_m: 0.1,
    };
    let dt = 1.0 / 16_000.0;
    let mut tyre = tyre;
    tyre.time_step_s = Some(dt);
    equivalent.time_step_s = Some(dt);
    let (a, b) = (simulate(&tyre).unwrap(), simulate(&equivalent).unwrap());
    for (x, y) in [
        (a.peaks.vertical_acceleration, b.peaks.vertical_acceleration),
        (a.peaks.pitch, b.peaks.pitch),
        (a.peaks.front_compression, b.peaks.front_compression),
        (a.peaks.rear_compression, b.peaks.rear_compression),
    ] {
        assert!(
            (x.value - y.value).abs() < 1e-4 * y.value.abs(),
            "{} vs {}",
            x.value,
            y.value
        );
    }
}

#[test]
fn the_plot_holds_raw_and_effective_profiles_on_one_grid() {
    let tyre = module_scenario(true);
    let plot = tyre.profile_plot(241).unwrap();
    let r = tyre.vehicle.tyre_radius_m;
    assert_eq!(plot.tyre_radius_m, Some(r));
    assert_eq!(plot.x_m.len(), 241);
    assert_eq!(plot.raw_m.len(), 241);
    assert_eq!(plot.effective_m.len(), 241);
    assert!((plot.x_m[0] + r).abs() < 1e-15 && (plot.x_m[240] - 0.9 - r).abs() < 1e-12);
    let g = CircularSegment::new(0.9, 0.1).unwrap();
    for i in 0..241 {
        let x = plot.x_m[i];
        assert!(plot.raw_m[i].is_finite() && plot.effective_m[i].is_finite());
        assert_eq!(plot.raw_m[i], g.height_at(x));
        assert!(plot.effective_m[i] >= plot.raw_m[i]);
    }
    let point = module_scenario(false).profile_plot(11).unwrap();
    assert_eq!(point.tyre_radius_m, None);
    assert_eq!(point.raw_m, point.effective_m);
    assert_eq!(point.x_m[0], 0.0);
}
