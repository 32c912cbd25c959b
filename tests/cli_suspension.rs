//! The non-linear suspension on the command line and in vehicle files: the option, the outputs,
//! the verdict by force, the Table 3 comparison, and refusals with file and line.

mod common;

use common::{assert_rejected, bumpsim, json_of, stdout_of};

const CASE: [&str; 8] = [
    "--vehicle",
    "D",
    "--length",
    "90cm",
    "--height",
    "10cm",
    "--speed",
    "30",
];

fn with(extra: &[&'static str]) -> Vec<&'static str> {
    let mut args = vec!["run"];
    args.extend(CASE);
    args.extend(extra);
    args
}

#[test]
fn the_linear_model_stays_the_default_and_its_json_and_csv_are_unchanged() {
    let json = json_of(&with(&["--format", "json"]));
    assert!(json.get("suspension").is_none());
    assert!(json.get("suspension_forces").is_none());
    assert!(json["safety"]["front_bump_stop"].get("stop").is_none());
    let explicit = json_of(&with(&["--format", "json", "--suspension", "linear"]));
    assert_eq!(json, explicit);
    let csv = stdout_of(&with(&["--format", "csv"]));
    assert_eq!(
        csv.lines().next().unwrap(),
        "t_s,vertical_acceleration_mps2,pitch_deg,front_compression_m,rear_compression_m,road_front_m,road_rear_m"
    );
}

#[test]
fn the_nonlinear_run_reports_stop_forces_contact_energy_and_damper_peaks() {
    let json = json_of(&with(&["--format", "json", "--suspension", "nonlinear"]));
    assert_eq!(json["suspension"], "nonlinear");
    let front = &json["suspension_forces"]["front"];
    let stop = &front["bump_stop"];
    let force = stop["peak_force"]["value"].as_f64().unwrap();
    assert!(
        force > 10_000.0,
        "the paper's case strikes the front stop: {force} N"
    );
    assert!(stop["contact_s"].as_f64().unwrap() > 0.005);
    let absorbed = stop["energy_absorbed_j"].as_f64().unwrap();
    let dissipated = stop["energy_dissipated_j"].as_f64().unwrap();
    assert!(absorbed > 0.0 && dissipated > 0.0 && dissipated < absorbed);
    let rebound = front["damper"]["peak_rebound_force"]["value"]
        .as_f64()
        .unwrap();
    let compression = front["damper"]["peak_compression_force"]["value"]
        .as_f64()
        .unwrap();
    assert!(rebound > compression, "rebound damping is 3 × compression");
    let safety = &json["safety"]["front_bump_stop"];
    assert_eq!(safety["hit"], true);
    assert_eq!(
        safety["stop"]["peak_force"]["value"].as_f64().unwrap(),
        force
    );
    let warnings = json["safety"]["warnings"].as_array().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().unwrap().contains("front bump stop struck")
                && w.as_str().unwrap().contains("kN")),
        "{warnings:?}"
    );
    let csv = stdout_of(&with(&["--format", "csv", "--suspension", "nonlinear"]));
    let header = csv.lines().next().unwrap();
    assert!(header.ends_with(",front_stop_force_n,rear_stop_force_n,front_damper_force_n,rear_damper_force_n,front_tyre_load_n,rear_tyre_load_n"));
    let largest = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(7).unwrap().parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    // Sampled at 0.5 ms, the series' largest value is close below the located peak.
    assert!(
        largest <= force && largest > 0.9 * force,
        "{largest} vs {force}"
    );
    let table = stdout_of(&with(&["--suspension", "nonlinear"]));
    assert!(table.contains("bump stop (peak, contact, in)"), "{table}");
    assert!(!table.contains("the model has no stops"), "{table}");
}

#[test]
fn a_stop_counts_as_struck_by_force_with_the_threshold_of_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let text = bumpsim::presets::BUILTIN_VEHICLES[2].1.replace(
        "[suspension.front.damper]",
        "[suspension.front]\nstrike_force_n = 1000000.0\n\n[suspension.front.damper]",
    );
    let path = dir.path().join("D-strong.toml");
    std::fs::write(&path, text).unwrap();
    let path = path.to_str().unwrap();
    let json = json_of(&[
        "run",
        "--vehicle",
        path,
        "--length",
        "90cm",
        "--height",
        "10cm",
        "--speed",
        "30",
        "--suspension",
        "nonlinear",
        "--format",
        "json",
    ]);
    let front = &json["safety"]["front_bump_stop"];
    assert_eq!(front["hit"], false, "1 MN is never reached");
    assert!(
        front["margin_m"].as_f64().unwrap() < 0.0,
        "the stop is touched"
    );
    assert_eq!(json["safety"]["rear_bump_stop"]["hit"], true);
}

#[test]
fn a_file_may_ask_for_the_nonlinear_model_and_the_option_overrides_it() {
    let dir = tempfile::tempdir().unwrap();
    let text = bumpsim::presets::BUILTIN_VEHICLES[2]
        .1
        .replace("model = \"linear\"", "model = \"nonlinear\"");
    let path = dir.path().join("D-nl.toml");
    std::fs::write(&path, text).unwrap();
    let path = path.to_str().unwrap();
    let base = [
        "run",
        "--vehicle",
        path,
        "--length",
        "90cm",
        "--height",
        "10cm",
        "--speed",
        "30",
        "--format",
        "json",
    ];
    assert_eq!(json_of(&base)["suspension"], "nonlinear");
    let mut linear = base.to_vec();
    linear.extend(["--suspension", "linear"]);
    assert!(json_of(&linear).get("suspension").is_none());
}

#[test]
fn check_counts_strikes_by_force_with_the_nonlinear_model() {
    let args = [
        "check",
        "--length",
        "90cm",
        "--height",
        "10cm",
        "--design-speed",
        "20",
        "--legal-speed",
        "30",
        "--speed-step",
        "10",
        "--vehicles",
        "D",
        "--format",
        "json",
    ];
    let linear = bumpsim().args(args).output().unwrap();
    let mut nonlinear_args = args.to_vec();
    nonlinear_args.extend(["--suspension", "nonlinear"]);
    let nonlinear = bumpsim().args(&nonlinear_args).output().unwrap();
    assert!(matches!(nonlinear.status.code(), Some(0 | 1)));
    let a: serde_json::Value = serde_json::from_slice(&linear.stdout).unwrap();
    let b: serde_json::Value = serde_json::from_slice(&nonlinear.stdout).unwrap();
    assert_ne!(a, b, "the models differ");
}

#[test]
fn validate_prints_table_3_with_both_models_and_the_stop_forces() {
    let out = stdout_of(&["validate", "--suspension", "nonlinear"]);
    assert!(
        out.contains("Table 3 with the non-linear suspension"),
        "{out}"
    );
    let row = out
        .lines()
        .filter(|l| l.starts_with("10 × 90    30 km/h"))
        .nth(1)
        .unwrap();
    let cells: Vec<&str> = row.split_whitespace().collect();
    let front_kn: f64 = cells[cells.len() - 2].parse().unwrap();
    assert!(front_kn > 10.0, "{row}");
    let linear = stdout_of(&["validate"]);
    assert!(
        out.starts_with(&linear),
        "the linear table comes first, unchanged"
    );
}

#[test]
fn bad_suspension_values_name_the_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let original = bumpsim::presets::BUILTIN_VEHICLES[1].1;
    for (from, to, fragments) in [
        (
            "knee_mps = 0.25",
            "knee_mps = -1",
            vec!["suspension.front.damper.knee_mps", "-1 m/s is not allowed"],
        ),
        (
            "exponent = 2.5",
            "exponent = 9",
            vec!["suspension.front.bump_stop.exponent", "1 to 5"],
        ),
        (
            "stiffness_n_per_m = 300000.0",
            "table = [[0.0, 0.0], [0.02, 100.0], [0.01, 300.0]]",
            vec!["suspension.front.bump_stop.table", "increase strictly"],
        ),
        (
            "rebound_ns_per_m = 2550.0",
            "rebound_ns_per_m = 2550.0\nwobble = 1",
            vec!["unknown field `wobble`"],
        ),
    ] {
        assert!(original.contains(from), "{from}");
        let text = original.replacen(from, to, 1);
        // The line of the value the case changed (its last line).
        let marker = to.lines().last().unwrap();
        let line = text.lines().position(|l| l == marker).unwrap() + 1;
        let path = dir.path().join("bad.toml");
        std::fs::write(&path, &text).unwrap();
        let shown = format!("bad.toml:{line}");
        let mut expected: Vec<&str> = fragments.clone();
        expected.push(&shown);
        assert_rejected(
            &[
                "run",
                "--vehicle",
                path.to_str().unwrap(),
                "--suspension",
                "nonlinear",
            ],
            &expected,
        );
    }
    let output = bumpsim()
        .args(["run", "--suspension", "stiff"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("--suspension") && stderr.contains("linear, nonlinear"),
        "{stderr}"
    );
}
