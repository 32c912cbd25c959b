//! Property tests over the whole accepted input space: every vehicle, bump and speed that the
//! checks accept gives finite outputs (motion, tyre loads, safety and comfort) in bounded time,
//! or a clean one-line refusal; every range's ends are accepted.

use std::sync::mpsc;
use std::thread;
use std::time::Duration;

use bumpsim::model::road::MIN_RAMP_LENGTH_M;
use bumpsim::model::road::{
    MAX_BUMP_HEIGHT_M, MAX_BUMP_LENGTH_M, MIN_BUMP_HEIGHT_M, MIN_BUMP_LENGTH_M,
};
use bumpsim::model::scenario::MAX_SPEED_KMH;
use bumpsim::{
    Bump, Error, PARAMETERS, ProfileMode, RampShape, Scenario, Simulator, TyreContact, Vehicle,
    presets,
};
use proptest::prelude::*;

/// A hang detector, not a speed target: a debug build takes well under a second for the
/// longest accepted run; a run that takes this long has stopped making progress.
const HANG_S: u64 = 120;

/// A value in `[min, max]`, spread evenly in log space when the range spans decades (so that
/// 1 kg and 100 t are both reached), and the two ends themselves now and then.
fn in_range(min: f64, max: f64) -> BoxedStrategy<f64> {
    let spread = if min > 0.0 && max / min > 100.0 {
        (min.ln()..=max.ln()).prop_map(f64::exp).boxed()
    } else {
        (min..=max).boxed()
    };
    prop_oneof![1 => Just(min), 1 => Just(max), 8 => spread].boxed()
}

fn vehicle() -> impl Strategy<Value = Vehicle> {
    let values: Vec<BoxedStrategy<f64>> = PARAMETERS
        .iter()
        .map(|p| in_range(p.bound.min, p.bound.max))
        .collect();
    values.prop_map(|values| {
        let mut vehicle = presets::vehicle("C").unwrap();
        for (parameter, value) in PARAMETERS.iter().zip(values) {
            vehicle.set(parameter.key, value).unwrap();
        }
        vehicle
    })
}

fn ramp_shape() -> impl Strategy<Value = RampShape> {
    prop_oneof![
        Just(RampShape::Straight),
        Just(RampShape::Circular),
        Just(RampShape::Parabolic),
        Just(RampShape::Cosine),
    ]
}

/// Every accepted bump: a hump with `H ≤ L/2`, or a flat-top with `H ≤ ramp` and its whole
/// length within the limit.
fn bump() -> impl Strategy<Value = Bump> {
    let hump = (
        0..3usize,
        in_range(MIN_BUMP_LENGTH_M, MAX_BUMP_LENGTH_M),
        0.0..=1.0f64,
    )
        .prop_map(|(family, length_m, share)| {
            let highest = MAX_BUMP_HEIGHT_M.min(length_m / 2.0);
            let height_m = MIN_BUMP_HEIGHT_M * (highest / MIN_BUMP_HEIGHT_M).powf(share);
            match family {
                0 => Bump::Circular { length_m, height_m },
                1 => Bump::Parabolic { length_m, height_m },
                _ => Bump::Cosine { length_m, height_m },
            }
        });
    let flat_top = (
        in_range(MIN_RAMP_LENGTH_M, MAX_BUMP_LENGTH_M / 2.0),
        0.0..=1.0f64,
        0.0..=1.0f64,
        ramp_shape(),
    )
        .prop_map(|(ramp_length_m, share, plateau_share, ramp_shape)| {
            let highest = MAX_BUMP_HEIGHT_M.min(ramp_length_m);
            let height_m = MIN_BUMP_HEIGHT_M * (highest / MIN_BUMP_HEIGHT_M).powf(share);
            let plateau_length_m = (MAX_BUMP_LENGTH_M - 2.0 * ramp_length_m) * plateau_share;
            Bump::FlatTop {
                height_m,
                ramp_length_m,
                plateau_length_m,
                ramp_shape,
            }
        });
    prop_oneof![3 => hump, 1 => flat_top]
}

fn scenario() -> impl Strategy<Value = Scenario> {
    (
        vehicle(),
        bump(),
        in_range(1.0, MAX_SPEED_KMH),
        any::<bool>(),
        0..8u8,
    )
        .prop_map(|(vehicle, bump, speed_kmh, unilateral, enveloping)| {
            let mut scenario = Scenario::new(vehicle, bump, ProfileMode::Exact, speed_kmh);
            if unilateral {
                scenario.tyre_contact = TyreContact::Unilateral;
            }
            // The rigid-tyre filter is the slow path in a debug build: one case in eight.
            scenario.enveloping = enveloping == 0;
            scenario
        })
}

/// What a scenario gives: `Ok` with its outputs checked finite, or the refusal.
fn outcome(scenario: Scenario) -> Result<(), Error> {
    let mut simulator = Simulator::new();
    let response = simulator.simulate(&scenario)?;
    response.check_finite()?;
    let assessment = simulator.assess(&scenario.vehicle, &response);
    assessment.check_finite()?;
    assert!(response.peaks.vertical_acceleration.value.is_finite());
    Ok(())
}

/// Runs `outcome` on another thread and fails the test if it does not return.
fn bounded(scenario: Scenario) -> Result<(), Error> {
    let (tx, rx) = mpsc::channel();
    let described = format!(
        "{:?} {:?} at {} km/h",
        scenario.vehicle,
        scenario.bump,
        scenario.speed_kmh()
    );
    thread::spawn(move || {
        let _ = tx.send(outcome(scenario));
    });
    match rx.recv_timeout(Duration::from_secs(HANG_S)) {
        Ok(result) => result,
        Err(_) => panic!("no result after {HANG_S} s for {described}"),
    }
}

/// A refusal is one line, names a field or the computation, and prints only finite numbers.
fn assert_clean(error: &Error) {
    let message = error.to_string();
    assert!(!message.contains('\n'), "{message}");
    for word in message.split(|c: char| c.is_whitespace() || c == '(' || c == ')') {
        assert!(!["NaN", "inf", "-inf", "null"].contains(&word), "{message}");
        assert!(word.len() < 40, "{message}");
    }
    assert!(
        matches!(error, Error::Input { .. } | Error::Numerical(_)),
        "{message}"
    );
}

/// A `[suspension]` section with every value drawn from its accepted range.
fn suspension() -> impl Strategy<Value = bumpsim::model::suspension::Suspension> {
    use bumpsim::model::suspension::{
        AxleSuspension, Damper, Stop, Suspension, SuspensionModel, bounds,
    };
    let range = |(lo, hi): (f64, f64)| in_range(lo.max(1e-3), hi);
    let stop = (
        range(bounds::STOP_STIFFNESS),
        range(bounds::EXPONENT),
        range(bounds::STOP_DAMPING),
    )
        .prop_map(|(k, n, alpha)| Stop {
            stiffness_n_per_m: Some(k),
            exponent: n,
            table: None,
            damping_s_per_m: alpha,
        });
    let axle = (
        range(bounds::DAMPING),
        range(bounds::DAMPING),
        range(bounds::KNEE),
        range(bounds::DAMPING),
        stop.clone(),
        stop,
    )
        .prop_map(|(c, r, knee, high, bump, rebound)| AxleSuspension {
            damper: Some(Damper {
                compression_ns_per_m: Some(c),
                rebound_ns_per_m: Some(r),
                knee_mps: Some(knee),
                compression_high_ns_per_m: Some(high),
                rebound_high_ns_per_m: None,
                table: None,
            }),
            bump_stop: Some(bump),
            rebound_stop: Some(rebound),
            ..AxleSuspension::default()
        });
    (axle.clone(), axle).prop_map(|(front, rear)| Suspension {
        model: SuspensionModel::Nonlinear,
        source: String::new(),
        front,
        rear,
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, ..ProptestConfig::default() })]

    #[test]
    fn every_accepted_nonlinear_suspension_gives_finite_outputs_or_a_clean_refusal(
        scenario in scenario(),
        section in suspension(),
    ) {
        let mut scenario = scenario;
        scenario.vehicle.suspension = Some(section);
        scenario.suspension = bumpsim::model::suspension::SuspensionModel::Nonlinear;
        prop_assert!(scenario.vehicle.validate().is_ok(), "the generator stays inside the bounds");
        if let Err(error) = bounded(scenario) {
            assert_clean(&error);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn every_accepted_scenario_gives_finite_outputs_or_a_clean_refusal(scenario in scenario()) {
        let vehicle_ok = scenario.vehicle.validate().is_ok();
        let bump_ok = scenario.bump.validate().is_ok();
        prop_assert!(vehicle_ok && bump_ok, "the generator stays inside the bounds");
        if let Err(error) = bounded(scenario) {
            assert_clean(&error);
        }
    }

    #[test]
    fn a_value_outside_a_parameter_range_is_refused_and_changes_nothing(
        index in 0..PARAMETERS.len(),
        factor in prop_oneof![0.0..0.999f64, 1.001..1e6f64],
    ) {
        let parameter = &PARAMETERS[index];
        let mut vehicle = presets::vehicle("C").unwrap();
        let before = vehicle.clone();
        let outside = if factor < 1.0 {
            // Below the minimum (or negative where the minimum is 0).
            if parameter.bound.min > 0.0 { parameter.bound.min * factor } else { -1.0 - factor }
        } else {
            parameter.bound.max * factor
        };
        let error = vehicle.set(parameter.key, outside).unwrap_err();
        let message = error.to_string();
        prop_assert!(message.contains(parameter.key), "{}", message);
        prop_assert!(message.contains("it must be from"), "{}", message);
        prop_assert_eq!(vehicle, before);
    }
}

#[test]
fn every_parameter_range_includes_both_ends() {
    for parameter in PARAMETERS {
        for end in [parameter.bound.min, parameter.bound.max] {
            let mut vehicle = presets::vehicle("C").unwrap();
            vehicle
                .set(parameter.key, end)
                .unwrap_or_else(|e| panic!("{}: {e}", parameter.key));
            assert_eq!((parameter.get)(&vehicle), end);
            // The end is a usable vehicle: it simulates, or is refused cleanly (a wheel too
            // light for the step, say), never hangs.
            let scenario = Scenario::new(vehicle, Bump::PAPER_EXAMPLE, ProfileMode::Exact, 50.0);
            if let Err(error) = bounded(scenario) {
                assert_clean(&error);
            }
        }
    }
}

#[test]
fn every_bump_range_includes_both_ends() {
    let ends = [
        Bump::Circular {
            length_m: MIN_BUMP_LENGTH_M,
            height_m: MIN_BUMP_HEIGHT_M,
        },
        Bump::Circular {
            length_m: 1.0,
            height_m: 0.5,
        },
        Bump::Cosine {
            length_m: MAX_BUMP_LENGTH_M,
            height_m: MAX_BUMP_HEIGHT_M,
        },
        Bump::FlatTop {
            height_m: MIN_RAMP_LENGTH_M,
            ramp_length_m: MIN_RAMP_LENGTH_M,
            plateau_length_m: 0.0,
            ramp_shape: RampShape::Circular,
        },
        Bump::FlatTop {
            height_m: MAX_BUMP_HEIGHT_M,
            ramp_length_m: 50.0,
            plateau_length_m: MAX_BUMP_LENGTH_M - 100.0,
            ramp_shape: RampShape::Straight,
        },
    ];
    for bump in ends {
        bump.validate().unwrap_or_else(|e| panic!("{bump:?}: {e}"));
        let geometry = bump.geometry().unwrap();
        assert!(geometry.max_slope().is_finite() && geometry.area_m2().is_finite());
        for speed_kmh in [1.0, 50.0, MAX_SPEED_KMH] {
            let scenario = Scenario::new(
                presets::vehicle("C").unwrap(),
                bump.clone(),
                ProfileMode::Exact,
                speed_kmh,
            );
            if let Err(error) = bounded(scenario) {
                assert_clean(&error);
            }
        }
    }
}

#[test]
fn the_semicircle_is_accepted_and_its_edge_is_reported_vertical() {
    let bump = Bump::Circular {
        length_m: 1.0,
        height_m: 0.5,
    };
    let geometry = bump.geometry().unwrap();
    assert_eq!(geometry.max_slope(), bumpsim::model::road::VERTICAL_SLOPE);
    assert_eq!(geometry.max_slope_text(), "vertical");
}

/// Every accepted bump layout across the road: full width, a cushion of any accepted plateau
/// width and side gradient, or one side.
fn lateral() -> impl Strategy<Value = bumpsim::Lateral> {
    use bumpsim::model::road::lateral::{
        MAX_PLATEAU_WIDTH_M, MAX_SIDE_RAMP_RATIO, MIN_PLATEAU_WIDTH_M, MIN_SIDE_RAMP_RATIO,
    };
    prop_oneof![
        1 => Just(bumpsim::Lateral::FullWidth),
        2 => (
            in_range(MIN_PLATEAU_WIDTH_M, MAX_PLATEAU_WIDTH_M),
            in_range(MIN_SIDE_RAMP_RATIO, MAX_SIDE_RAMP_RATIO)
        )
            .prop_map(|(plateau_width_m, side_ramp_ratio)| bumpsim::Lateral::Cushion {
                plateau_width_m,
                side_ramp_ratio,
            }),
        1 => prop_oneof![Just(bumpsim::Side::Left), Just(bumpsim::Side::Right)]
            .prop_map(|side| bumpsim::Lateral::OneSided { side }),
    ]
}

/// A full-vehicle scenario: what `full_outcome` gives, `Ok` with every output finite.
fn full_outcome(full: bumpsim::FullScenario) -> Result<(), Error> {
    let response = bumpsim::simulate_full(&full)?;
    response.check_finite()?;
    let assessment = bumpsim::assess_full(&full.scenario.vehicle, &response);
    assessment.check_finite()?;
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn every_accepted_full_vehicle_crossing_gives_finite_outputs_or_a_clean_refusal(
        scenario in scenario(),
        lateral in lateral(),
        offset_m in in_range(-bumpsim::model::road::lateral::MAX_OFFSET_M, bumpsim::model::road::lateral::MAX_OFFSET_M),
        unilateral in 0..4u8,
    ) {
        let mut full = bumpsim::FullScenario::new(scenario);
        full.lateral = lateral;
        full.offset_m = offset_m;
        // The unilateral full vehicle is the slow path in a debug build: one case in four.
        if unilateral != 0 {
            full.scenario.tyre_contact = TyreContact::Linear;
        }
        prop_assert!(full.lateral.validate().is_ok(), "the generator stays inside the bounds");
        let (tx, rx) = mpsc::channel();
        thread::spawn(move || {
            let _ = tx.send(full_outcome(full));
        });
        match rx.recv_timeout(Duration::from_secs(HANG_S)) {
            Ok(Err(error)) => assert_clean(&error),
            Ok(Ok(())) => {}
            Err(_) => panic!("no result after {HANG_S} s"),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// A length or speed written in any unit reads back as typed (the same number and unit),
    /// and its SI value written in any unit reads back to within rounding.
    #[test]
    fn quantities_round_trip_through_their_text(
        value in -1e6f64..1e6,
        length_unit in prop::sample::select(vec!["in", "ft", "mm", "cm", "m"]),
        speed_unit in prop::sample::select(vec!["km/h", "m/s", "mph"]),
    ) {
        use bumpsim::units::{format_in, parse_length, parse_speed};
        let length = parse_length("length", &format!("{value}{length_unit}")).unwrap();
        prop_assert_eq!(length.unit, length_unit);
        prop_assert_eq!(parse_length("length", &length.to_string()).unwrap(), length);
        let back = parse_length("length", &format_in(length.si, length_unit)).unwrap();
        prop_assert!((back.si - length.si).abs() <= 4.0 * f64::EPSILON * length.si.abs());
        let speed = parse_speed("speed", &format!("{value}{speed_unit}")).unwrap();
        prop_assert_eq!(speed.unit, speed_unit);
        prop_assert_eq!(parse_speed("speed", &speed.to_string()).unwrap(), speed);
        let back = parse_speed("speed", &format_in(speed.si, speed_unit)).unwrap();
        prop_assert!((back.si - speed.si).abs() <= 4.0 * f64::EPSILON * speed.si.abs());
    }
}
