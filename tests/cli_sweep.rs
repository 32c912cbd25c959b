//! Sweeps written as they are computed, and the limits on what one command may ask for.

use bumpsim::batch::{MAX_SCENARIOS, MAX_VEHICLES};
use bumpsim::model::studies::sensitivity;
use bumpsim::{Bump, ProfileMode, Scenario, Simulator, presets};

mod common;
use common::{assert_rejected, stdout_of};

/// Sweeps whose table, CSV and JSON were written by the release before sweeps were streamed
/// (`tests/fixtures/sweep/NAME.FORMAT`): the streamed output must be the same, byte for byte.
const FIXTURES: &[(&str, &[&str])] = &[
    (
        "speed_four_vehicles",
        &[
            "--vehicles",
            "A,C,D,E",
            "--length",
            "0.9",
            "--height",
            "0.1",
            "--speed",
            "10:100:15",
        ],
    ),
    (
        "height_lowpass",
        &[
            "--vehicle",
            "C",
            "--speed",
            "36",
            "--length",
            "0.9",
            "--height",
            "0.02:0.10:0.04",
            "--lowpass",
            "20",
        ],
    ),
    (
        "length_paper_profile",
        &[
            "--vehicles",
            "D,A",
            "--speed",
            "40",
            "--length",
            "0.6:1.8:0.6",
            "--height",
            "0.07",
            "--profile",
            "paper",
            "--points",
            "5",
        ],
    ),
    (
        "preset_bump_speed",
        &[
            "--vehicles",
            "E",
            "--bump",
            "watts-75",
            "--speed",
            "20:40:10",
            "--enveloping",
        ],
    ),
];

/// The output with only the columns and keys the fixtures' release printed: the verdict
/// columns are added after them, the old ones unchanged.
fn old_columns(format: &str, new: &str, old: &str) -> String {
    match format {
        // Each old line is the start of the new one; the verdict columns follow on the right.
        "table" => new
            .lines()
            .zip(old.lines())
            .map(|(n, o)| {
                if n.starts_with(o) {
                    o.to_string()
                } else {
                    n.to_string()
                }
            })
            .chain(new.lines().skip(old.lines().count()).map(str::to_string))
            .map(|l| l + "\n")
            .collect(),
        "csv" => {
            let columns = old.lines().next().unwrap().split(',').count();
            new.lines()
                .map(|l| l.split(',').take(columns).collect::<Vec<_>>().join(",") + "\n")
                .collect()
        }
        _ => {
            let old_doc: serde_json::Value = serde_json::from_str(old).unwrap();
            let old_keys: Vec<String> = old_doc["rows"][0]
                .as_object()
                .unwrap()
                .keys()
                .cloned()
                .collect();
            let mut doc: serde_json::Value = serde_json::from_str(new).unwrap();
            for row in doc["rows"].as_array_mut().unwrap() {
                let object = row.as_object_mut().unwrap();
                let kept: serde_json::Map<String, serde_json::Value> = object
                    .iter()
                    .filter(|(k, _)| old_keys.contains(k))
                    .map(|(k, v)| (k.clone(), v.clone()))
                    .collect();
                *object = kept;
            }
            serde_json::to_string_pretty(&doc).unwrap() + "\n"
        }
    }
}

/// `printed` equals `expected` word for word, except that numbers may differ by 1e-12 of their
/// size: over a short bump the sweep's runs sample the free motion at the output rate (two-rate
/// runs, docs/performance.md), whose peaks equal the fine run's to 1e-12, not bit for bit.
fn assert_same_numbers(printed: &str, expected: &str, what: &str) {
    let split = |s: &str| -> Vec<String> {
        s.split(|c: char| c.is_whitespace() || c == ',' || c == ':')
            .map(|w| {
                w.trim_matches(|c| c == '"' || c == '[' || c == ']' || c == '{' || c == '}')
                    .to_string()
            })
            .collect()
    };
    let (p, e) = (split(printed), split(expected));
    assert_eq!(
        p.len(),
        e.len(),
        "{what}: different shape\n{printed}\n{expected}"
    );
    for (a, b) in p.iter().zip(&e) {
        match (a.parse::<f64>(), b.parse::<f64>()) {
            (Ok(x), Ok(y)) => assert!(
                (x - y).abs() <= 1e-12 * x.abs().max(y.abs()),
                "{what}: {a} against {b}"
            ),
            _ => assert_eq!(a, b, "{what}"),
        }
    }
}

#[test]
fn streamed_sweeps_print_what_the_whole_sweep_printed() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/sweep");
    for (name, args) in FIXTURES {
        for format in ["table", "csv", "json"] {
            let mut all = vec!["sweep"];
            all.extend(*args);
            all.extend(["--format", format]);
            let expected = std::fs::read_to_string(dir.join(format!("{name}.{format}"))).unwrap();
            let printed = stdout_of(&all);
            assert_same_numbers(
                &old_columns(format, &printed, &expected),
                &expected,
                &format!("{name}.{format}"),
            );
            assert_ne!(printed, expected, "{name}.{format} gained the verdict");
        }
    }
}

/// The verdict of every sweep point is the library's `run` of that point: tyre loads,
/// airborne time and stop excess per axle, the MTVV and its band.
#[test]
fn every_sweep_point_carries_the_verdict_of_its_run() {
    let args = [
        "sweep",
        "--vehicles",
        "A,D",
        "--length",
        "0.6",
        "--height",
        "0.07",
        "--speed",
        "20:50:15",
        "--tyre-contact",
        "unilateral",
    ];
    let mut json = args.to_vec();
    json.extend(["--format", "json"]);
    let doc: serde_json::Value = serde_json::from_str(&stdout_of(&json)).unwrap();
    let mut csv = args.to_vec();
    csv.extend(["--format", "csv"]);
    let csv = stdout_of(&csv);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header[6..],
        [
            "front_min_load_ratio",
            "rear_min_load_ratio",
            "front_airborne_s",
            "rear_airborne_s",
            "front_stop_excess_m",
            "rear_stop_excess_m",
            "mtvv_mps2",
            "comfort_band"
        ]
    );
    let rows = doc["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 6);
    let mut airborne_seen = false;
    for (row, line) in rows.iter().zip(lines) {
        let name = row["vehicle"].as_str().unwrap();
        let kmh = row["speed_kmh"].as_f64().unwrap();
        let mut scenario = Scenario::new(
            presets::vehicle(name).unwrap(),
            Bump::Circular {
                length_m: 0.6,
                height_m: 0.07,
            },
            ProfileMode::Exact,
            kmh,
        );
        scenario.tyre_contact = bumpsim::TyreContact::Unilateral;
        let response = bumpsim::simulate(&scenario).unwrap();
        let a = bumpsim::assess(&scenario.vehicle, &response);
        let s = &a.safety;
        let excess = |w: &bumpsim::WheelSafety| {
            (-w.bump_stop.margin_m)
                .max(-w.rebound_stop.margin_m)
                .max(0.0)
        };
        let expected = [
            ("front_min_load_ratio", s.front.min_load_ratio),
            ("rear_min_load_ratio", s.rear.min_load_ratio),
            ("front_airborne_s", s.front.airborne_s),
            ("rear_airborne_s", s.rear.airborne_s),
            ("front_stop_excess_m", excess(&s.front)),
            ("rear_stop_excess_m", excess(&s.rear)),
            ("mtvv_mps2", a.comfort.mtvv.value),
        ];
        let cells: Vec<&str> = line.split(',').collect();
        for (i, (key, value)) in expected.iter().enumerate() {
            assert_eq!(row[key].as_f64().unwrap(), *value, "{name} {kmh} {key}");
            assert_eq!(cells[6 + i].parse::<f64>().unwrap(), *value, "{key} csv");
        }
        assert_eq!(row["comfort_band"], a.comfort.band.to_string());
        assert_eq!(cells[13], a.comfort.band.to_string());
        airborne_seen |= s.front.airborne_s > 0.0 || s.rear.airborne_s > 0.0;
    }
    assert!(
        airborne_seen,
        "the case has lift-off, so the columns are not all zero"
    );
}

/// A list of `count` vehicles whose last one does not exist: a refusal that names the count
/// was made before any vehicle was read.
fn vehicles(count: usize) -> String {
    let mut list = vec!["C"; count - 1];
    list.push("no-such-vehicle.toml");
    list.join(",")
}

#[test]
fn too_many_vehicles_are_refused_before_any_is_read() {
    let list = vehicles(MAX_VEHICLES + 1);
    let expected = ["--vehicles lists 65 vehicles", "limit of 64"];
    assert_rejected(
        &["sweep", "--vehicles", &list, "--speed", "10:20:5"],
        &expected,
    );
    assert_rejected(&["compare", "--vehicles", &list], &expected);
    assert_rejected(
        &[
            "check",
            "--length",
            "4",
            "--height",
            "0.06",
            "--design-speed",
            "30",
            "--vehicles",
            &list,
        ],
        &expected,
    );
    let list = vehicles(400);
    assert_rejected(&["compare", "--vehicles", &list], &["400 vehicles"]);
}

#[test]
fn a_sweep_of_too_many_scenarios_is_refused_before_any_is_built() {
    let list = vehicles(50);
    assert_rejected(
        &["sweep", "--vehicles", &list, "--speed", "10:109.999:0.001"],
        &[
            "50 vehicles × 100000 speed values",
            "5000000 scenarios",
            &format!("limit of {MAX_SCENARIOS}"),
            "--vehicles",
            "--speed",
        ],
    );
}

#[test]
fn a_sweep_of_too_much_work_is_refused_before_it_runs() {
    // Few scenarios, but each a long crawl over a 20 m bump through the enveloping tyre.
    assert_rejected(
        &[
            "sweep",
            "--vehicles",
            "A,C,D,E",
            "--length",
            "20",
            "--height",
            "0.1",
            "--speed",
            "1:50:0.01",
            "--enveloping",
        ],
        &[
            "invalid sweep",
            "units of work",
            "limit of 1e10",
            "--vehicles",
            "--speed",
        ],
    );
}

#[test]
fn a_compare_that_would_hold_too_many_samples_is_refused_before_it_runs() {
    // Five crawls over a 20 m bump, each about 1.7 million samples.
    assert_rejected(
        &[
            "compare",
            "--vehicles",
            "C,C,C,C,C",
            "--length",
            "20",
            "--height",
            "0.1",
            "--speed",
            "0.05",
        ],
        &["invalid compare", "limit of 8000000", "--vehicles"],
    );
}

#[test]
fn a_bad_point_late_in_a_long_sweep_prints_nothing() {
    // More points than one chunk: the check of every point comes before the first row.
    assert_rejected(
        &["sweep", "--vehicle", "C", "--speed", "1:300.5:0.05"],
        &["at 300.05 km/h in the sweep", "at most 300 km/h"],
    );
}

#[test]
fn the_sensitivity_progress_counts_each_of_its_scenarios() {
    let base = Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    );
    for step in [0.1, 0.9] {
        let mut count = 0;
        let analysis = sensitivity::analyse_with_progress(
            &mut Simulator::new(),
            &base,
            step,
            None,
            &mut || count += 1,
        )
        .unwrap();
        assert_eq!(count, sensitivity::scenario_count(), "step {step}");
        assert_eq!(
            analysis,
            sensitivity::analyse(&mut Simulator::new(), &base, step).unwrap()
        );
    }
}
