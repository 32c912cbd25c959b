//! Crossing speeds: the bisection agrees with a fine brute-force scan, and the answers are
//! ordered as physics and their definitions demand.

use bumpsim::batch::sweep_points;
use bumpsim::model::studies::crossing::{
    ComfortBoundary, Criterion, DEFAULT_TOLERANCE_KMH, SpeedSample,
};
use bumpsim::model::studies::sweep::{self, SweepVariable};
use bumpsim::{
    Bump, Crossing, CrossingSpeeds, ProfileMode, RampShape, Scenario, Simulator, SpeedRange,
    TyreContact, Wheel, crossing_speeds, presets,
};

fn scenario(vehicle: &str, bump: Bump) -> Scenario {
    Scenario::new(
        presets::vehicle(vehicle).unwrap(),
        bump,
        ProfileMode::Exact,
        30.0,
    )
}

fn crossings(base: &Scenario, range: SpeedRange) -> CrossingSpeeds {
    crossing_speeds(
        &mut Simulator::new(),
        base,
        None,
        &range,
        0.5 * 9.81,
        DEFAULT_TOLERANCE_KMH,
        &mut || {},
    )
    .unwrap()
}

/// The first speed of a scan every `step_kmh` over the range where `criterion` fails, computed
/// through the sweep (its own path: simulate, assess, read the verdict of each point).
fn brute_force(
    base: &Scenario,
    range: SpeedRange,
    step_kmh: f64,
    criterion: Criterion,
) -> Option<f64> {
    let n = ((range.to_kmh - range.from_kmh) / step_kmh).round() as usize;
    let speeds: Vec<f64> = (0..=n)
        .map(|i| range.from_kmh + i as f64 * step_kmh)
        .collect();
    let cases = sweep::scenarios(base, SweepVariable::Speed, &speeds).unwrap();
    sweep_points(&cases, None)
        .unwrap()
        .into_iter()
        .map(|p| SpeedSample {
            speed_kmh: p.value,
            peak_acceleration_mps2: p.peaks.vertical_acceleration.value,
            mtvv_mps2: p.verdict.mtvv_mps2,
            airborne_s: p.verdict.airborne_s,
            stop_excess_m: p.verdict.stop_excess_m,
        })
        .find(|s| criterion.fails(s))
        .map(|s| s.speed_kmh)
}

#[track_caller]
fn agrees(found: Crossing, brute: Option<f64>, what: &str) {
    match (found, brute) {
        (
            Crossing::At {
                from_kmh,
                passes_at_kmh,
            },
            Some(b),
        ) => {
            assert!(
                (from_kmh - b).abs() <= 0.1 + 1e-9,
                "{what}: bisection {from_kmh} vs scan {b}"
            );
            assert!(from_kmh - passes_at_kmh <= 0.1 + 1e-12, "{what}");
        }
        (Crossing::NeverInRange, None) => {}
        other => panic!("{what}: {other:?}"),
    }
}

#[test]
fn bisection_agrees_with_a_fine_scan_within_a_tenth_of_a_kmh() {
    let range = |from_kmh, to_kmh, step_kmh| SpeedRange {
        from_kmh,
        to_kmh,
        step_kmh,
    };
    let flat_top = Bump::FlatTop {
        height_m: 0.1,
        ramp_length_m: 1.0,
        plateau_length_m: 4.0,
        ramp_shape: RampShape::Straight,
    };
    let mut unilateral = scenario(
        "E",
        Bump::Circular {
            length_m: 3.7,
            height_m: 0.1,
        },
    );
    unilateral.tyre_contact = TyreContact::Unilateral;
    let cases = [
        (
            scenario(
                "D",
                Bump::Circular {
                    length_m: 0.6,
                    height_m: 0.07,
                },
            ),
            range(6.0, 30.0, 3.0),
            Criterion::LiftOff(Wheel::Rear),
        ),
        (
            scenario("C", flat_top),
            range(10.0, 40.0, 2.0),
            Criterion::StopStrike(Wheel::Front),
        ),
        (
            scenario("A", Bump::PAPER_EXAMPLE),
            range(10.0, 70.0, 5.0),
            Criterion::Discomfort(0.2 * 9.81),
        ),
        (
            scenario("A", Bump::PAPER_EXAMPLE),
            range(10.0, 70.0, 5.0),
            Criterion::Comfort(ComfortBoundary::all()[2]),
        ),
        (
            unilateral,
            range(20.0, 60.0, 4.0),
            Criterion::LiftOff(Wheel::Rear),
        ),
    ];
    let mut found_any = 0;
    for (base, scan, criterion) in cases {
        let limit = match criterion {
            Criterion::Discomfort(limit) => limit,
            _ => 0.5 * 9.81,
        };
        let c = crossing_speeds(
            &mut Simulator::new(),
            &base,
            None,
            &scan,
            limit,
            DEFAULT_TOLERANCE_KMH,
            &mut || {},
        )
        .unwrap();
        let found = match criterion {
            Criterion::LiftOff(w) => c.lift_off[w as usize],
            Criterion::StopStrike(w) => c.stop_strike[w as usize],
            Criterion::Discomfort(_) => c.discomfort,
            Criterion::Comfort(b) => {
                c.comfort
                    .iter()
                    .find(|cc| cc.boundary == b)
                    .unwrap()
                    .crossing
            }
        };
        let what = format!("{} {}", base.vehicle.name, criterion.key());
        agrees(found, brute_force(&base, scan, 0.02, criterion), &what);
        found_any += usize::from(found.speed_kmh().is_some());
    }
    assert_eq!(found_any, 5, "every case crosses inside its range");
}

#[test]
fn crossings_are_ordered_as_their_definitions_and_the_physics_demand() {
    let range = SpeedRange {
        from_kmh: 5.0,
        to_kmh: 60.0,
        step_kmh: 2.5,
    };
    let lower = crossings(
        &scenario(
            "D",
            Bump::Circular {
                length_m: 0.6,
                height_m: 0.05,
            },
        ),
        range,
    );
    let higher = crossings(
        &scenario(
            "D",
            Bump::Circular {
                length_m: 0.6,
                height_m: 0.07,
            },
        ),
        range,
    );
    for c in [&lower, &higher] {
        // A higher MTVV boundary is never reached at a lower speed than a lower one.
        let speeds: Vec<f64> = c
            .comfort
            .iter()
            .map(|cc| match cc.crossing {
                Crossing::BelowRange => f64::NEG_INFINITY,
                Crossing::At { from_kmh, .. } => from_kmh,
                Crossing::NeverInRange => f64::INFINITY,
            })
            .collect();
        assert!(speeds.windows(2).all(|w| w[0] <= w[1]), "{speeds:?}");
        // The comfortable speed is at or below every discomfort and safety crossing.
        let up_to = c.comfortable_up_to_kmh().unwrap();
        for x in [
            c.discomfort,
            c.lift_off[0],
            c.lift_off[1],
            c.stop_strike[0],
            c.stop_strike[1],
        ] {
            if let Some(v) = x.speed_kmh() {
                assert!(up_to <= v, "{up_to} vs {v}");
            }
        }
    }
    // A higher bump lifts the wheel off at a lower speed.
    let lift = |c: &CrossingSpeeds| {
        c.lift_off
            .iter()
            .filter_map(Crossing::speed_kmh)
            .fold(f64::INFINITY, f64::min)
    };
    assert!(
        lift(&higher) < lift(&lower),
        "{} vs {}",
        lift(&higher),
        lift(&lower)
    );
    assert!(higher.comfortable_up_to_kmh() <= lower.comfortable_up_to_kmh());
}

#[test]
fn a_gentle_bump_never_fails_in_range_and_is_reported_so() {
    let c = crossings(
        &scenario(
            "E",
            Bump::Circular {
                length_m: 4.0,
                height_m: 0.02,
            },
        ),
        SpeedRange {
            from_kmh: 5.0,
            to_kmh: 30.0,
            step_kmh: 5.0,
        },
    );
    assert_eq!(c.lift_off, [Crossing::NeverInRange; 2]);
    assert_eq!(c.stop_strike, [Crossing::NeverInRange; 2]);
    assert_eq!(c.comfortable_up_to.crossing, Crossing::NeverInRange);
    assert_eq!(c.comfortable_up_to_kmh(), None);
    assert_eq!(c.comfortable_up_to.limited_by, None);
    assert_eq!(c.range_kmh, [5.0, 30.0]);
}

proptest::proptest! {
    /// For a criterion that fails from a threshold on (a step in speed), the bisection lands in
    /// the tolerance above the threshold, whatever the threshold, the scan's step and range.
    #[test]
    fn bisection_brackets_any_threshold(
        from in 1.0f64..100.0,
        span in 1.0f64..100.0,
        step in 0.2f64..20.0,
        at in 0.0f64..1.0,
    ) {
        let range = SpeedRange { from_kmh: from, to_kmh: from + span, step_kmh: step };
        let threshold = from + at * span;
        let sample = |kmh: f64| SpeedSample {
            speed_kmh: kmh,
            peak_acceleration_mps2: 0.0,
            mtvv_mps2: 0.0,
            airborne_s: [if kmh >= threshold { 0.01 } else { 0.0 }, 0.0],
            stop_excess_m: [0.0; 2],
        };
        let grid: Vec<SpeedSample> = range.speeds_kmh().into_iter().map(sample).collect();
        let found = bumpsim::model::studies::crossing::from_scan(
            &grid, 1.0, DEFAULT_TOLERANCE_KMH, &mut |kmh| Ok(sample(kmh)),
        ).unwrap();
        match found.lift_off[0] {
            Crossing::BelowRange => proptest::prop_assert!(threshold <= from),
            Crossing::At { from_kmh, passes_at_kmh } => {
                proptest::prop_assert!(passes_at_kmh < threshold && threshold <= from_kmh);
                proptest::prop_assert!(from_kmh - passes_at_kmh <= DEFAULT_TOLERANCE_KMH);
            }
            Crossing::NeverInRange => proptest::prop_assert!(threshold > from + span - 1e-9),
        }
        proptest::prop_assert_eq!(found.lift_off[1], Crossing::NeverInRange);
    }
}
