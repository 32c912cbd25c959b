//! Sweeps and sensitivity against single runs and finite differences computed here.

use bumpsim::model::studies::sensitivity;
use bumpsim::model::studies::sweep::{self, SweepRange, SweepVariable};
use bumpsim::{Bump, ProfileMode, Scenario, Signal, Simulator, presets, simulate};

mod common;
use common::{bumpsim, json_of};

fn scenario(name: &str, length_m: f64, height_m: f64, kmh: f64) -> Scenario {
    Scenario::new(
        presets::vehicle(name).unwrap(),
        Bump::Circular { length_m, height_m },
        ProfileMode::Exact,
        kmh,
    )
}

#[test]
fn sweep_values_equal_single_runs_at_the_same_points() {
    let v = json_of(&[
        "sweep",
        "--vehicles",
        "A,D",
        "--length",
        "0.9",
        "--height",
        "0.10",
        "--speed",
        "10:100:15",
        "--format",
        "json",
    ]);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2 * 7);
    assert_eq!(v["variable"], "speed");
    for row in rows {
        let kmh = row["speed_kmh"].as_f64().unwrap();
        let name = row["vehicle"].as_str().unwrap();
        let single = simulate(&scenario(name, 0.9, 0.1, kmh)).unwrap().peaks;
        for signal in Signal::ALL {
            // A sweep point over a short bump runs at two rates (docs/performance.md): the
            // fine run's peaks to 1e-12.
            let (got, want) = (
                row[signal.peak_key()].as_f64().unwrap(),
                single.of(signal).value,
            );
            assert!(
                (got - want).abs() <= 1e-12 * want.abs(),
                "{name} at {kmh}: {} {got} against {want}",
                signal.key()
            );
        }
    }
    let speeds: Vec<f64> = rows
        .iter()
        .take(7)
        .map(|r| r["speed_kmh"].as_f64().unwrap())
        .collect();
    assert_eq!(speeds, vec![10.0, 25.0, 40.0, 55.0, 70.0, 85.0, 100.0]);
}

#[test]
fn height_and_length_sweeps_match_single_runs_too() {
    for (args, variable) in [
        (
            ["--height", "0.02:0.10:0.04", "--length", "0.9"],
            SweepVariable::Height,
        ),
        (
            ["--length", "0.6:1.8:0.6", "--height", "0.07"],
            SweepVariable::Length,
        ),
    ] {
        let mut all = vec![
            "sweep",
            "--vehicle",
            "C",
            "--speed",
            "30",
            "--format",
            "json",
        ];
        all.extend(args);
        let v = json_of(&all);
        assert_eq!(v["variable"], variable.name());
        for row in v["rows"].as_array().unwrap() {
            let value = row["value"].as_f64().unwrap();
            let (l, h) = match variable {
                SweepVariable::Height => (0.9, value),
                _ => (value, 0.07),
            };
            let single = simulate(&scenario("C", l, h, 30.0)).unwrap().peaks;
            let (got, want) = (
                row["vertical_acceleration_mps2"].as_f64().unwrap(),
                single.vertical_acceleration.value,
            );
            assert!(
                (got - want).abs() <= 1e-12 * want.abs(),
                "{got} against {want}"
            );
        }
    }
}

#[test]
fn the_library_sweep_equals_the_parallel_one() {
    let base = scenario("E", 4.0, 0.06, 50.0);
    let values = SweepRange {
        start: 10.0,
        stop: 100.0,
        step: 10.0,
    }
    .values("speed")
    .unwrap();
    let list = sweep::scenarios(&base, SweepVariable::Speed, &values).unwrap();
    let sequential = sweep::run(&mut Simulator::new(), &list, |_| true)
        .unwrap()
        .unwrap();
    let parallel = bumpsim::batch::sweep_points(&list, None).unwrap();
    assert_eq!(sequential, parallel);
}

#[test]
fn sensitivity_matches_finite_differences_computed_here() {
    let base = scenario("C", 4.0, 0.06, 50.0);
    let analysis = sensitivity::analyse(&mut Simulator::new(), &base, 0.1).unwrap();
    let base_peaks = simulate(&base).unwrap().peaks.values();
    assert_eq!(analysis.base_peaks, base_peaks);
    let change = |scenario: Scenario| -> [f64; 4] {
        let moved = simulate(&scenario).unwrap().peaks.values();
        std::array::from_fn(|i| (moved[i] - base_peaks[i]) / base_peaks[i] * 100.0)
    };
    for row in &analysis.rows {
        let (minus, plus) = match row.key.as_str() {
            "speed" => (
                scenario("C", 4.0, 0.06, 45.0),
                scenario("C", 4.0, 0.06, 55.0),
            ),
            "height" => (
                scenario("C", 4.0, 0.054, 50.0),
                scenario("C", 4.0, 0.066, 50.0),
            ),
            "length" => (
                scenario("C", 3.6, 0.06, 50.0),
                scenario("C", 4.4, 0.06, 50.0),
            ),
            key => {
                let mut lo = base.clone();
                let mut hi = base.clone();
                let value = row.base_value;
                lo.vehicle.set(key, value * 0.9).unwrap();
                hi.vehicle.set(key, value * 1.1).unwrap();
                (lo, hi)
            }
        };
        let (expected_minus, expected_plus) = (change(minus), change(plus));
        for i in 0..4 {
            let (got_minus, got_plus) = (row.minus_pct.unwrap()[i], row.plus_pct.unwrap()[i]);
            assert!(
                (got_minus - expected_minus[i]).abs() < 1e-9,
                "{} peak {i}: {got_minus} vs {}",
                row.key,
                expected_minus[i]
            );
            assert!(
                (got_plus - expected_plus[i]).abs() < 1e-9,
                "{} peak {i}: {got_plus} vs {}",
                row.key,
                expected_plus[i]
            );
        }
    }
    // Signs a vehicle engineer expects: a faster car and a higher bump shake the body more;
    // a stiffer front spring pitches it more.
    let row = |key: &str| analysis.rows.iter().find(|r| r.key == key).unwrap();
    assert!(row("speed").plus_pct.unwrap()[0] > 0.0);
    assert!(row("height").plus_pct.unwrap()[0] > 0.0 && row("height").minus_pct.unwrap()[0] < 0.0);
    assert!(row("front.suspension_stiffness_n_per_m").plus_pct.unwrap()[1] > 0.0);
    // Sorted by influence, largest first.
    let sorted = analysis.sorted_by(Signal::VerticalAcceleration);
    assert!(
        sorted
            .windows(2)
            .all(|w| w[0].influence(Signal::VerticalAcceleration)
                >= w[1].influence(Signal::VerticalAcceleration))
    );
    assert_eq!(analysis.rows.len(), bumpsim::PARAMETERS.len() + 3);
}

#[test]
fn a_step_that_would_break_a_limit_is_left_out_not_forced() {
    // A semicircle cannot get 10 % higher, and a fraction of 0.95 cannot grow by 10 %.
    let mut base = scenario("C", 0.2, 0.1, 20.0);
    base.vehicle.front_weight_fraction = 0.95;
    let analysis = sensitivity::analyse(&mut Simulator::new(), &base, 0.1).unwrap();
    let height = analysis.rows.iter().find(|r| r.key == "height").unwrap();
    assert!(height.plus_pct.is_none() && height.minus_pct.is_some());
    let fraction = analysis
        .rows
        .iter()
        .find(|r| r.key == "front_weight_fraction")
        .unwrap();
    assert!(fraction.plus_pct.is_none() && fraction.minus_pct.is_some());
}

#[test]
fn sensitivity_cli_prints_every_input_in_every_format() {
    let v = json_of(&[
        "sensitivity",
        "--vehicle",
        "C",
        "--length",
        "4",
        "--height",
        "0.06",
        "--speed",
        "50",
        "--step",
        "10%",
        "--format",
        "json",
    ]);
    assert_eq!(v["step_pct"], 10.0);
    assert_eq!(
        v["rows"].as_array().unwrap().len(),
        bumpsim::PARAMETERS.len() + 3
    );
    let fraction = json_of(&["sensitivity", "--step", "0.1", "--format", "json"]);
    assert_eq!(fraction["rows"], v["rows"]);
    let table = bumpsim().args(["sensitivity"]).output().unwrap();
    let text = String::from_utf8(table.stdout).unwrap();
    assert!(
        text.contains("front damping") && text.contains("speed (km/h)"),
        "{text}"
    );
    let csv = bumpsim()
        .args(["sensitivity", "--format", "csv"])
        .output()
        .unwrap();
    assert_eq!(
        String::from_utf8(csv.stdout).unwrap().lines().count(),
        bumpsim::PARAMETERS.len() + 4
    );
}

#[test]
fn bad_sweeps_and_steps_are_one_line_errors_with_status_2() {
    for (args, fragment) in [
        (vec!["sweep", "--speed", "50"], "start:stop:step"),
        (vec!["sweep", "--speed", "10:100"], "start:stop:step"),
        (vec!["sweep", "--speed", "100:10:5"], "before it starts"),
        (vec!["sweep", "--speed", "10:100:0"], "greater than 0"),
        (vec!["sweep", "--speed", "10:400:10"], "at most 300 km/h"),
        (
            vec!["sweep", "--speed", "10:100:10", "--height", "0.05:0.1:0.01"],
            "only one",
        ),
        (vec!["sweep", "--height", "0.05:3:0.5"], "length/2"),
        (vec!["sweep", "--speed", "0:1e9:0.001"], "limit"),
        (vec!["sensitivity", "--step", "0"], "above 0 %"),
        (vec!["sensitivity", "--step", "150%"], "at most 90 %"),
        (vec!["sensitivity", "--step", "x"], "not a number"),
        (vec!["run", "--speed", "10:20:5"], "bumpsim sweep"),
    ] {
        let output = bumpsim().args(&args).output().unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(fragment), "{args:?}: {stderr}");
    }
}

#[test]
fn sweep_and_sensitivity_honour_the_lowpass() {
    let swept = json_of(&[
        "sweep",
        "--vehicle",
        "D",
        "--length",
        "0.9",
        "--height",
        "0.1",
        "--speed",
        "30:50:20",
        "--lowpass",
        "20",
        "--format",
        "json",
    ]);
    assert_eq!(swept["lowpass_hz"], 20.0);
    for row in swept["rows"].as_array().unwrap() {
        let kmh = row["speed_kmh"].as_f64().unwrap();
        let run = json_of(&[
            "run",
            "--vehicle",
            "D",
            "--length",
            "0.9",
            "--height",
            "0.1",
            "--speed",
            &kmh.to_string(),
            "--lowpass",
            "20",
            "--format",
            "json",
        ]);
        assert_eq!(
            row["vertical_acceleration_mps2"], run["peaks"]["vertical_acceleration_mps2"],
            "at {kmh} km/h"
        );
        let unfiltered = simulate(&scenario("D", 0.9, 0.1, kmh))
            .unwrap()
            .peaks
            .vertical_acceleration
            .value;
        assert!(
            row["vertical_acceleration_mps2"].as_f64().unwrap() < unfiltered,
            "the filter lowers the peak"
        );
    }
    let filtered = json_of(&[
        "sensitivity",
        "--vehicle",
        "D",
        "--lowpass",
        "20",
        "--format",
        "json",
    ]);
    let plain = json_of(&["sensitivity", "--vehicle", "D", "--format", "json"]);
    assert_eq!(filtered["lowpass_hz"], 20.0);
    assert_ne!(
        filtered["base_peaks"]["vertical_acceleration_mps2"],
        plain["base_peaks"]["vertical_acceleration_mps2"]
    );
    assert_eq!(
        filtered["base_peaks"]["pitch_deg"], plain["base_peaks"]["pitch_deg"],
        "only the acceleration is filtered"
    );
}
