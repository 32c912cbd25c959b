//! The bump shapes against their closed forms: crest height, extent, symmetry, continuity,
//! steepest slope and area; and the checks on their inputs.

use bumpsim::model::road::{CosineHump, FlatTop, Parabola, PointError, ProfileTable};
use bumpsim::{
    Bump, CircularSegment, InputKey, InputKind, InputValue, ProfileMode, RampShape, RoadProfile,
    Shape,
};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// Composite Simpson rule with n (even) intervals on each piece between `breaks`, so that
/// corners fall on piece ends.
fn simpson_pieces(f: &dyn Fn(f64) -> f64, breaks: &[f64], n: usize) -> f64 {
    breaks
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let h = (b - a) / n as f64;
            let inner: f64 = (1..n)
                .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
                .sum();
            (f(a) + f(b) + inner) * h / 3.0
        })
        .sum()
}

/// A shape with its crest height, and its area and steepest slope as the shape computes them.
type Example = (String, Box<dyn RoadProfile>, f64, f64, f64);

/// Every shape in a range of sizes.
fn examples() -> Vec<Example> {
    let mut out: Vec<Example> = Vec::new();
    for (l, h) in [(4.0, 0.06), (0.9, 0.1), (3.6576, 0.0762), (1.0, 0.5)] {
        let p = Parabola::new(l, h).unwrap();
        out.push((
            format!("parabolic {l}×{h}"),
            Box::new(p),
            h,
            p.area_m2(),
            p.max_slope(),
        ));
        let c = CosineHump::new(l, h).unwrap();
        out.push((
            format!("cosine {l}×{h}"),
            Box::new(c),
            h,
            c.area_m2(),
            c.max_slope(),
        ));
    }
    for ramp in RampShape::ALL {
        for (h, lr, lp) in [
            (0.1, 1.0, 4.0),
            (0.1, 2.5, 4.0),
            (0.0762, 1.85, 3.0),
            (0.1, 0.3, 0.0),
        ] {
            let f = FlatTop::new(h, lr, lp, ramp).unwrap();
            out.push((
                format!("flat-top {} {h}/{lr}/{lp}", ramp.name()),
                Box::new(f),
                h,
                f.area_m2(),
                f.max_slope(),
            ));
        }
    }
    out
}

#[test]
fn every_shape_starts_and_ends_at_road_level_and_peaks_at_its_height() {
    for (name, p, h, _, _) in examples() {
        let l = p.extent_m();
        assert!(p.height_m(0.0).abs() < 1e-15, "{name}");
        assert!(p.height_m(l).abs() < 1e-15, "{name}");
        assert_eq!(p.height_m(-1e-9), 0.0, "{name}");
        assert_eq!(p.height_m(l + 1e-9), 0.0, "{name}");
        assert!(rel(p.height_m(l / 2.0), h) < 1e-15, "{name}: crest");
        let top = (0..=10_000)
            .map(|i| p.height_m(l * i as f64 / 10_000.0))
            .fold(0.0, f64::max);
        assert!(rel(top, h) < 1e-15, "{name}: nothing above the crest");
    }
}

#[test]
fn every_shape_is_symmetric_and_never_below_the_road() {
    for (name, p, h, _, _) in examples() {
        let l = p.extent_m();
        for i in 0..=1000 {
            let x = l * i as f64 / 1000.0;
            let (y, mirror) = (p.height_m(x), p.height_m(l - x));
            assert!((y - mirror).abs() < 1e-14 * h.max(1.0), "{name} at x={x}");
            assert!((0.0..=h).contains(&y), "{name} at x={x}: {y}");
        }
    }
}

#[test]
fn every_shape_is_continuous_with_its_steepest_slope_as_bound() {
    for (name, p, _, _, slope) in examples() {
        let l = p.extent_m();
        let step = l * 1e-5;
        let mut steepest: f64 = 0.0;
        let mut x = -step;
        let mut previous = p.height_m(x);
        while x < l + step {
            x += step;
            let y = p.height_m(x);
            let s = (y - previous).abs() / step;
            steepest = steepest.max(s);
            assert!(
                s <= slope * (1.0 + 1e-6) + 1e-9,
                "{name}: slope {s} at x={x} beyond the stated {slope}"
            );
            previous = y;
        }
        // The bound is the slope itself, not just an upper bound.
        assert!(steepest >= slope * 0.999, "{name}: {steepest} vs {slope}");
    }
}

#[test]
fn every_shapes_area_matches_its_closed_form() {
    for (name, p, _, area, _) in examples() {
        let mut breaks = p.corners_m();
        breaks.extend([0.0, p.extent_m()]);
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        let numeric = simpson_pieces(&|x| p.height_m(x), &breaks, 20_000);
        assert!(
            rel(numeric, area) < 1e-7,
            "{name}: Simpson {numeric}, closed form {area}"
        );
    }
    // The closed forms themselves, against their textbook values.
    assert!(
        rel(
            Parabola::new(3.0, 0.09).unwrap().area_m2(),
            2.0 / 3.0 * 0.27
        ) < 1e-15
    );
    assert!(rel(CosineHump::new(3.0, 0.09).unwrap().area_m2(), 0.135) < 1e-15);
    let table = FlatTop::new(0.1, 1.0, 4.0, RampShape::Straight).unwrap();
    assert!(
        rel(table.area_m2(), 0.1 * 5.0) < 1e-15,
        "trapezoid (a + b)/2 · h"
    );
}

#[test]
fn parabola_and_cosine_follow_their_formulas() {
    let (l, h) = (3.6576, 0.0762);
    let p = Parabola::new(l, h).unwrap();
    let c = CosineHump::new(l, h).unwrap();
    for i in 0..=200 {
        let x = l * i as f64 / 200.0;
        let parabola = 4.0 * h * x * (l - x) / (l * l);
        let cosine = h / 2.0 * (1.0 - (2.0 * std::f64::consts::PI * x / l).cos());
        assert!((p.height_at(x) - parabola).abs() < 1e-16);
        assert!((c.height_at(x) - cosine).abs() < 1e-15);
    }
}

#[test]
fn rounded_ramps_are_halves_of_their_hump_and_without_plateau_make_it_whole() {
    let (h, lr) = (0.0762, 1.85);
    let humps: [(RampShape, Box<dyn RoadProfile>); 3] = [
        (
            RampShape::Circular,
            Box::new(CircularSegment::new(2.0 * lr, h).unwrap()),
        ),
        (
            RampShape::Parabolic,
            Box::new(Parabola::new(2.0 * lr, h).unwrap()),
        ),
        (
            RampShape::Cosine,
            Box::new(CosineHump::new(2.0 * lr, h).unwrap()),
        ),
    ];
    for (ramp, hump) in humps {
        let whole = FlatTop::new(h, lr, 0.0, ramp).unwrap();
        let table = FlatTop::new(h, lr, 3.0, ramp).unwrap();
        for i in 0..=400 {
            let x = 2.0 * lr * i as f64 / 400.0;
            assert!(
                (whole.height_at(x) - hump.height_m(x)).abs() < 1e-15,
                "{ramp:?} at {x}"
            );
            // The up-ramp of the table is the hump's left half, the down-ramp its right half
            // moved past the plateau.
            let table_x = if x <= lr { x } else { x + 3.0 };
            assert!(
                (table.height_at(table_x) - hump.height_m(x)).abs() < 1e-15,
                "{ramp:?} at {x}"
            );
        }
        assert!(rel(whole.area_m2(), table.area_m2() - h * 3.0) < 1e-14);
        assert!(rel(whole.max_slope(), hump.max_slope()) < 1e-12);
    }
    // Straight ramps: the slope is height over ramp length, the plateau flat.
    let crossing = FlatTop::new(0.1, 1.5, 4.0, RampShape::Straight).unwrap();
    assert!(rel(crossing.height_at(0.75), 0.05) < 1e-15);
    assert!(rel(crossing.height_at(3.0), 0.1) < 1e-15);
    assert!(rel(crossing.height_at(7.0 - 0.3), 0.02) < 1e-13);
    assert_eq!(crossing.length_m(), 7.0);
    assert_eq!(crossing.max_slope(), 0.1 / 1.5);
}

#[test]
fn a_flat_tops_shortest_feature_is_its_ramp_and_a_humps_its_length() {
    let crossing = FlatTop::new(0.1, 1.0, 4.0, RampShape::Straight).unwrap();
    assert_eq!(crossing.shortest_feature_m(), 1.0);
    let narrow = FlatTop::new(0.1, 1.0, 0.5, RampShape::Circular).unwrap();
    assert_eq!(narrow.shortest_feature_m(), 0.5);
    let ramps_only = FlatTop::new(0.1, 1.0, 0.0, RampShape::Cosine).unwrap();
    assert_eq!(ramps_only.shortest_feature_m(), 1.0);
    let hump = Parabola::new(3.0, 0.07).unwrap();
    assert_eq!(hump.shortest_feature_m(), 3.0);
    let segment = CircularSegment::new(0.9, 0.1).unwrap();
    assert_eq!(segment.shortest_feature_m(), 0.9);
}

#[test]
fn invalid_shapes_name_the_field_and_the_range() {
    let cases: Vec<(Bump, &str, &str)> = vec![
        (
            Bump::Parabolic {
                length_m: 1.0,
                height_m: 0.6,
            },
            "height",
            "length/2",
        ),
        (
            Bump::Cosine {
                length_m: 0.0,
                height_m: 0.06,
            },
            "length",
            "from 0.05 m to 200 m",
        ),
        (
            Bump::Cosine {
                length_m: 4.0,
                height_m: f64::NAN,
            },
            "height",
            "finite",
        ),
        (
            Bump::FlatTop {
                height_m: 0.1,
                ramp_length_m: 0.0,
                plateau_length_m: 4.0,
                ramp_shape: RampShape::Straight,
            },
            "ramp length",
            "from 0.01 m to 100 m",
        ),
        (
            Bump::FlatTop {
                height_m: 0.1,
                ramp_length_m: 1.0,
                plateau_length_m: -1.0,
                ramp_shape: RampShape::Straight,
            },
            "plateau length",
            "from 0 m to 200 m",
        ),
        (
            Bump::FlatTop {
                height_m: 0.8,
                ramp_length_m: 0.5,
                plateau_length_m: 1.0,
                ramp_shape: RampShape::Circular,
            },
            "height",
            "ramp length",
        ),
        (
            Bump::FlatTop {
                height_m: -0.1,
                ramp_length_m: 1.0,
                plateau_length_m: 1.0,
                ramp_shape: RampShape::Straight,
            },
            "height",
            "from 0.001 m to 1 m",
        ),
    ];
    for (bump, field, range) in cases {
        let message = bump.validate().unwrap_err().to_string();
        assert!(
            message.starts_with(&format!("invalid {field}:")),
            "{bump:?}: {message}"
        );
        assert!(message.contains(range), "{message}");
        assert!(!message.contains('\n'));
        assert!(bump.profile(ProfileMode::Exact).is_err());
    }
}

#[test]
fn the_paper_profile_applies_to_the_circular_bump_only() {
    let cosine = Bump::default_of(Shape::Cosine).unwrap();
    let message = cosine
        .profile(ProfileMode::Paper { points_per_half: 3 })
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with("invalid profile:") && message.contains("circular"),
        "{message}"
    );
    assert!(cosine.profile(ProfileMode::Exact).is_ok());
}

#[test]
fn profile_tables_are_checked_point_by_point() {
    let good = vec![(1.0, 0.0), (1.5, 0.05), (2.0, 0.08), (3.0, 0.0)];
    let table = ProfileTable::new("t.csv", good.clone()).unwrap();
    assert_eq!(table.length_m(), 2.0);
    assert_eq!(table.height_m(), 0.08);
    // Trapezoids: 0.5·0.025 + 0.5·0.065 + 1·0.04.
    assert!(rel(table.area_m2(), 0.0125 + 0.0325 + 0.04) < 1e-15);
    assert!(rel(table.max_slope(), 0.1) < 1e-15);
    // As a road input it starts at its first point.
    let bump = Bump::profile_table(table);
    let road = bump.profile(ProfileMode::Exact).unwrap();
    assert_eq!(road.extent_m(), 2.0);
    assert!(rel(road.height_m(1.0), 0.08) < 1e-15);
    assert!(rel(road.height_m(0.25), 0.025) < 1e-15);

    let index_of =
        |points: Vec<(f64, f64)>| -> PointError { ProfileTable::new("t.csv", points).unwrap_err() };
    let e = index_of(vec![(0.0, 0.0), (1.0, 0.1)]);
    assert!(
        e.index.is_none() && e.message.contains("at least 3"),
        "{e:?}"
    );
    let e = index_of(vec![(0.0, 0.0), (1.0, 0.1), (1.0, 0.05), (2.0, 0.0)]);
    assert_eq!(e.index, Some(2));
    assert!(e.message.contains("increase"), "{e:?}");
    let e = index_of(vec![(0.0, 0.01), (1.0, 0.1), (2.0, 0.0)]);
    assert_eq!(e.index, Some(0));
    assert!(e.message.contains("start at road level"), "{e:?}");
    let e = index_of(vec![(0.0, 0.0), (1.0, 0.1), (2.0, 0.02)]);
    assert_eq!(e.index, Some(2));
    assert!(e.message.contains("end at road level"), "{e:?}");
    let e = index_of(vec![(0.0, 0.0), (1.0, f64::NAN), (2.0, 0.0)]);
    assert_eq!(e.index, Some(1));
    assert!(e.message.contains("finite"), "{e:?}");
    let e = index_of(vec![(0.0, 0.0), (f64::INFINITY, 0.1), (2.0, 0.0)]);
    assert_eq!(e.index, Some(1));
    let e = index_of(vec![(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]);
    assert!(e.message.contains("no bump"), "{e:?}");
    // In the library's error type the point is named.
    let error: bumpsim::Error = index_of(vec![(0.0, 0.0), (1.0, 0.1), (0.5, 0.0)]).into();
    assert!(
        error.to_string().starts_with("invalid profile: point 3:"),
        "{error}"
    );
}

#[test]
fn inputs_are_read_and_set_by_key_with_every_check() {
    let mut bump = Bump::default_of(Shape::FlatTop).unwrap();
    assert_eq!(
        bump.input(InputKey::RampLengthM),
        Some(InputValue::Length(2.5))
    );
    assert_eq!(
        bump.input(InputKey::RampShape),
        Some(InputValue::Choice("straight"))
    );
    assert_eq!(bump.input(InputKey::LengthM), None);
    bump.set_input(InputKey::RampShape, InputValue::Choice("cosine"))
        .unwrap();
    bump.set_input(InputKey::RampLengthM, InputValue::Length(1.0))
        .unwrap();
    assert_eq!(
        bump,
        Bump::FlatTop {
            height_m: 0.1,
            ramp_length_m: 1.0,
            plateau_length_m: 4.0,
            ramp_shape: RampShape::Cosine
        }
    );
    // A value that breaks a limit involving another input leaves the bump unchanged.
    let before = bump.clone();
    let err = bump
        .set_input(InputKey::RampLengthM, InputValue::Length(0.05))
        .unwrap_err();
    assert!(err.to_string().contains("ramp length"), "{err}");
    assert_eq!(bump, before);
    assert!(
        bump.set_input(InputKey::LengthM, InputValue::Length(3.0))
            .is_err()
    );
    assert!(
        bump.set_input(InputKey::RampShape, InputValue::Choice("square"))
            .is_err()
    );
    assert!(
        bump.set_input(InputKey::PlateauLengthM, InputValue::Length(-1.0))
            .is_err()
    );
    assert_eq!(bump, before);

    // From inputs in any order: the cross checks wait for the last one.
    let short = Bump::from_inputs(
        Shape::Circular,
        &[
            (InputKey::LengthM, InputValue::Length(0.1)),
            (InputKey::HeightM, InputValue::Length(0.05)),
        ],
    )
    .unwrap();
    assert_eq!(
        short,
        Bump::Circular {
            length_m: 0.1,
            height_m: 0.05
        }
    );
    assert!(Bump::from_inputs(Shape::Profile, &[]).is_err());

    // Every declared input of every shape is readable, and ranges are stated.
    for shape in Shape::ALL {
        for input in shape.inputs() {
            assert!(!input.range.is_empty() && bumpsim::cli::flag(input.key).starts_with("--"));
            if let Some(bump) = Bump::default_of(shape) {
                assert!(bump.input(input.key).is_some(), "{}", input.key);
            } else {
                assert_eq!(input.kind, InputKind::File);
            }
        }
    }
}

#[test]
fn changing_shape_keeps_length_and_height_where_they_carry_over() {
    let watts = Bump::Circular {
        length_m: 3.7,
        height_m: 0.1,
    };
    assert_eq!(
        watts.with_shape(Shape::Cosine),
        Some(Bump::Cosine {
            length_m: 3.7,
            height_m: 0.1
        })
    );
    let table = watts.with_shape(Shape::FlatTop).unwrap();
    assert_eq!(table.height_m(), 0.1);
    let back = table.with_shape(Shape::Parabolic).unwrap();
    assert_eq!(back.length_m(), table.length_m());
    assert_eq!(watts.with_shape(Shape::Profile), None);
    // A height that cannot carry over falls back to the shape's defaults.
    let tall = Bump::Circular {
        length_m: 1.0,
        height_m: 0.5,
    };
    let flat = tall
        .with_shape(Shape::FlatTop)
        .map(|b| b.validate().is_ok());
    assert_eq!(flat, Some(true));
}
