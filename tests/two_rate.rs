//! The two-rate run (`Simulator::simulate_two_rate_into`: the fine step over the bump, the
//! free motion after it at the output rate) against the uniform fine run it stands for.

use bumpsim::{Assessment, Bump, ProfileMode, Response, Scenario, Simulator, presets};
use proptest::prelude::*;

/// Relative agreement of everything but the comfort measures and the samples.
const EXACT: f64 = 1e-12;
/// The samples' agreement, relative to their series' peak: the tail's 1 ms steps and the fine
/// run's sub-steps round differently, most where the peak is small beside the road (the
/// worst of 2 800 scenarios of the four vehicles, 0.3–2 m × 2–14 cm at 15–120 km/h, was
/// 1.19e-12: E over 0.3 m × 2.5 cm at 120 km/h; the property test once found 1.13e-12).
const SAMPLE: f64 = 2e-12;
/// The comfort measures weight the tail at the output rate; over the scenarios of
/// `comfort_moves_little` they move by at most this share (docs/performance.md).
const COMFORT: f64 = 0.01;

fn scenario(vehicle: &str, length_m: f64, height_m: f64, kmh: f64) -> Scenario {
    Scenario::new(
        presets::vehicle(vehicle).unwrap(),
        Bump::Circular { length_m, height_m },
        ProfileMode::Exact,
        kmh,
    )
}

fn both(scenario: &Scenario) -> (Response, Assessment, Response, Assessment) {
    let mut simulator = Simulator::new();
    let mut uniform = Response::default();
    simulator.simulate_into(scenario, &mut uniform).unwrap();
    let uniform_assessment = simulator.assess(&scenario.vehicle, &uniform);
    let mut two_rate = Response::default();
    simulator
        .simulate_two_rate_into(scenario, &mut two_rate)
        .unwrap();
    let two_rate_assessment = simulator.assess(&scenario.vehicle, &two_rate);
    (uniform, uniform_assessment, two_rate, two_rate_assessment)
}

fn close(a: f64, b: f64, scale: f64, what: &str) {
    assert!(
        (a - b).abs() <= EXACT * scale.abs().max(1e-300),
        "{what}: {a} against {b}"
    );
}

/// Every reading of the two-rate run against the uniform run's; returns the largest relative
/// change of the comfort measures.
fn compare(scenario: &Scenario) -> f64 {
    let (u, ua, t, ta) = both(scenario);
    let Some(tail) = &t.tail else {
        // Not halved: the very same run.
        assert_eq!(u, t);
        assert_eq!(ua, ta);
        return 0.0;
    };
    assert!(tail.ratio >= 2 && tail.from % tail.ratio == 0);
    assert_eq!(tail.step_s, 1e-3);
    assert!(t.len() < u.len());
    // The samples: the same times, the same values.
    let series = |r: &Response| {
        [
            r.vertical_acceleration_mps2.clone(),
            r.pitch_deg.clone(),
            r.front_compression_m.clone(),
            r.rear_compression_m.clone(),
            r.bounce_m.clone(),
        ]
    };
    let (su, st) = (series(&u), series(&t));
    let scales = su
        .each_ref()
        .map(|a| a.iter().fold(0.0f64, |m, v| m.max(v.abs())));
    for k in 0..t.len() {
        let fine = if k <= tail.from {
            k
        } else {
            tail.from + (k - tail.from) * tail.ratio
        };
        if fine >= u.len() {
            // The tail ends on the first output sample at or after the fine run's last.
            assert_eq!(k, t.len() - 1);
            break;
        }
        assert_eq!(
            t.t_s[k].to_bits(),
            u.t_s[fine].to_bits(),
            "time of sample {k}"
        );
        for ((a, b), scale) in su.iter().zip(&st).zip(scales) {
            assert!(
                (b[k] - a[fine]).abs() <= SAMPLE * scale.max(1e-300),
                "sample: {} against {}",
                b[k],
                a[fine]
            );
        }
    }
    assert!(*t.t_s.last().unwrap() >= *u.t_s.last().unwrap());
    // The peaks and the oscillation: the fine run's.
    for (a, b) in u.peaks.values().iter().zip(t.peaks.values()) {
        close(b, *a, *a, "peak");
    }
    for signal in bumpsim::Signal::ALL {
        assert_eq!(
            u.peaks.of(signal).time_s,
            t.peaks.of(signal).time_s,
            "{signal:?}"
        );
    }
    assert_eq!(u.oscillation.peak_count, t.oscillation.peak_count);
    assert_eq!(
        u.oscillation.front_peak_count,
        t.oscillation.front_peak_count
    );
    assert_eq!(
        u.oscillation.settling_time_s.is_some(),
        t.oscillation.settling_time_s.is_some()
    );
    if let (Some(a), Some(b)) = (u.oscillation.settling_time_s, t.oscillation.settling_time_s) {
        close(b, a, 1.0, "settling time");
    }
    // Safety: loads, flights, stops.
    for wheel in bumpsim::Wheel::BOTH {
        let (a, b) = (ua.safety.wheel(wheel), ta.safety.wheel(wheel));
        for (x, y) in [(a.min_load, b.min_load), (a.max_load, b.max_load)] {
            close(y.value, x.value, a.static_load_n, "tyre load");
            assert_eq!(x.time_s, y.time_s, "time of a tyre-load extreme");
        }
        assert_eq!(a.airborne.len(), b.airborne.len(), "flights");
        for (x, y) in a.airborne.iter().zip(&b.airborne) {
            close(y.start_s, x.start_s, 1.0, "lift-off");
            close(y.end_s, x.end_s, 1.0, "landing");
        }
        for (x, y) in [
            (&a.bump_stop, &b.bump_stop),
            (&a.rebound_stop, &b.rebound_stop),
        ] {
            close(y.peak.value, x.peak.value, x.travel_m, "travel");
            close(y.margin_m, x.margin_m, x.travel_m, "stop margin");
            assert_eq!(x.hit(), y.hit());
            assert_eq!(x.exceeded.len(), y.exceeded.len(), "stop strikes");
            for (p, q) in x.exceeded.iter().zip(&y.exceeded) {
                close(q.start_s, p.start_s, 1.0, "strike");
                close(q.end_s, p.end_s, 1.0, "strike end");
            }
        }
    }
    assert_eq!(ua.safety.any_airborne(), ta.safety.any_airborne());
    ta.check_finite().unwrap();
    t.check_finite().unwrap();
    let (a, b) = (&ua.comfort, &ta.comfort);
    let relative = |x: f64, y: f64| ((x - y) / x).abs();
    [
        relative(a.weighted_rms_mps2, b.weighted_rms_mps2),
        relative(a.mtvv.value, b.mtvv.value),
        relative(a.vdv, b.vdv),
    ]
    .into_iter()
    .fold(0.0, f64::max)
}

#[test]
fn the_two_rate_run_reads_as_the_fine_run_does() {
    let mut worst: f64 = 0.0;
    for vehicle in ["A", "C", "D", "E"] {
        for (length, height) in [(0.9, 0.1), (0.5, 0.08), (4.0, 0.06)] {
            for kmh in [12.0, 27.5, 50.0, 63.3, 86.2, 109.8] {
                worst = worst.max(compare(&scenario(vehicle, length, height, kmh)));
            }
        }
    }
    eprintln!("largest relative change of a comfort measure: {worst:e}");
    assert!(worst <= COMFORT, "comfort moved by {worst}");
}

#[test]
fn an_unhalved_run_is_the_uniform_run_bit_for_bit() {
    let s = Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    );
    let (u, ua, t, ta) = both(&s);
    assert!(t.tail.is_none());
    assert_eq!(u, t);
    assert_eq!(ua, ta);
}

#[test]
fn a_peak_of_the_free_tail_between_output_samples_is_found() {
    // Scenarios whose peak lies in the tail, between two of its samples: the samples alone
    // would miss it; the refinement must not.
    let mut found = 0;
    for vehicle in ["A", "C", "D", "E"] {
        for kmh in (20..=110).step_by(3) {
            let s = scenario(vehicle, 0.9, 0.1, f64::from(kmh));
            let (u, _, t, _) = both(&s);
            let Some(tail) = &t.tail else { continue };
            let start = t.t_s[tail.from];
            let series = [
                &t.vertical_acceleration_mps2,
                &t.pitch_deg,
                &t.front_compression_m,
                &t.rear_compression_m,
            ];
            for (signal, values) in bumpsim::Signal::ALL.iter().zip(series) {
                let peak = u.peaks.of(*signal);
                let on_sample = t.t_s.contains(&peak.time_s);
                if peak.time_s > start && !on_sample {
                    let absolute = matches!(
                        signal,
                        bumpsim::Signal::VerticalAcceleration | bumpsim::Signal::Pitch
                    );
                    let sampled = values[tail.from..]
                        .iter()
                        .fold(0.0f64, |m, &v| m.max(if absolute { v.abs() } else { v }));
                    let refined = t.peaks.of(*signal);
                    assert!(sampled < refined.value, "{vehicle} {kmh} {signal:?}");
                    assert_eq!(refined.time_s, peak.time_s);
                    close(refined.value, peak.value, peak.value, "tail peak");
                    found += 1;
                }
            }
        }
    }
    assert!(found > 0, "no scenario had its peak between tail samples");
}

#[test]
fn make_uniform_gives_the_fine_run_back() {
    let s = scenario("D", 0.9, 0.1, 80.0);
    let (u, _, mut t, _) = both(&s);
    assert!(t.tail.is_some());
    t.make_uniform();
    assert!(t.tail.is_none());
    assert!(t.len() >= u.len() && t.len() - u.len() < 8);
    for k in 0..u.len() {
        assert_eq!(t.t_s[k].to_bits(), u.t_s[k].to_bits());
        close(
            t.vertical_acceleration_mps2[k],
            u.vertical_acceleration_mps2[k],
            u.peaks.vertical_acceleration.value,
            "acceleration",
        );
    }
    // The low-pass, which needs one spacing, runs on a two-rate response too.
    let (_, _, mut t, _) = both(&s);
    let mut u = u;
    t.apply_lowpass(20.0).unwrap();
    u.apply_lowpass(20.0).unwrap();
    close(
        t.peaks.vertical_acceleration.value,
        u.peaks.vertical_acceleration.value,
        u.peaks.vertical_acceleration.value,
        "low-passed peak",
    );
}

#[test]
fn the_tail_is_produced_at_the_output_rate() {
    // The regression check of the cost: D over 0.9 m × 10 cm at 100 km/h runs at 0.125 ms;
    // the two-rate run holds the bump at that step and the 3 s after it at 1 ms.
    let s = scenario("D", 0.9, 0.1, 100.0);
    let (u, _, t, _) = both(&s);
    let tail = t.tail.as_ref().unwrap();
    assert_eq!(tail.ratio, 8);
    assert!(u.len() > 25_000, "{}", u.len());
    assert!(t.len() < 4_500, "{}", t.len());
    assert!(t.len() - tail.from > 3_000);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn any_short_bump_reads_the_same_at_two_rates(
        vehicle in prop::sample::select(vec!["A", "C", "D", "E"]),
        length in 0.3f64..2.0,
        height in 0.02f64..0.14,
        kmh in 15.0f64..120.0,
    ) {
        let worst = compare(&scenario(vehicle, length, height, kmh));
        prop_assert!(worst <= COMFORT, "comfort moved by {}", worst);
    }
}
