//! Every command takes every bump and model option from one definition: each subcommand over
//! each kind of bump, the design speed of a preset, the vehicles directory, and measured cases
//! of one's own (`validate --cases`).

use serde_json::Value;

mod common;
use common::{assert_rejected, bumpsim, json_of, stdout_of};

fn fixture(path: &str) -> String {
    format!("{}/tests/fixtures/{path}", env!("CARGO_MANIFEST_DIR"))
}

/// Each kind of bump as command-line flags, with the shape its JSON `bump` object names.
fn bump_kinds() -> Vec<(&'static str, Vec<String>)> {
    let flags = |list: &[&str]| list.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    vec![
        ("circular", flags(&["--length", "0.9", "--height", "0.1"])),
        (
            "flat-top",
            flags(&[
                "--shape",
                "flat-top",
                "--height",
                "10cm",
                "--ramp-length",
                "1.5",
                "--plateau-length",
                "4",
            ]),
        ),
        (
            "cosine",
            flags(&["--shape", "cosine", "--length", "3", "--height", "0.08"]),
        ),
        (
            "parabolic",
            flags(&[
                "--shape",
                "parabolic",
                "--length",
                "3.66",
                "--height",
                "0.076",
            ]),
        ),
        // The Watts profile hump is a preset of the circular shape.
        ("circular", flags(&["--bump", "watts-75"])),
        ("flat-top", flags(&["--bump", "es-crossing-30"])),
        (
            "profile",
            vec!["--profile-file".to_string(), fixture("bumps/ramp.csv")],
        ),
    ]
}

/// The bump object of each command's JSON.
fn bump_of<'a>(command: &str, json: &'a Value) -> &'a Value {
    match command {
        "compare" => &json[0]["bump"],
        _ => &json["bump"],
    }
}

#[test]
fn every_subcommand_takes_every_kind_of_bump() {
    for (shape, bump) in bump_kinds() {
        for (command, extra) in [
            ("run", vec!["--speed", "30"]),
            ("compare", vec!["--vehicles", "A,D", "--speed", "30"]),
            ("sweep", vec!["--vehicle", "C", "--speed", "20:40:10"]),
            ("sensitivity", vec!["--vehicle", "C", "--speed", "30"]),
            (
                "check",
                vec![
                    "--vehicles",
                    "C",
                    "--design-speed",
                    "20",
                    "--legal-speed",
                    "30",
                    "--speed-step",
                    "5",
                ],
            ),
        ] {
            let mut args: Vec<&str> = vec![command];
            args.extend(bump.iter().map(String::as_str));
            args.extend(extra);
            args.extend(["--format", "json"]);
            let output = bumpsim().args(&args).output().unwrap();
            // check exits 1 when a check fails; its report is printed either way.
            let allowed: &[i32] = if command == "check" { &[0, 1] } else { &[0] };
            assert!(
                allowed.contains(&output.status.code().unwrap_or(-1)),
                "{args:?}: {}",
                String::from_utf8_lossy(&output.stderr)
            );
            let json: Value = serde_json::from_slice(&output.stdout).unwrap();
            assert_eq!(bump_of(command, &json)["shape"], shape, "{args:?}");
        }
    }
}

#[test]
fn the_model_options_reach_every_subcommand() {
    let model = [
        "--enveloping",
        "--tyre-contact",
        "unilateral",
        "--time-step",
        "0.25ms",
        "--lowpass",
        "30",
    ];
    let base = ["--bump", "paper-7x60"];
    let run = |command: &str, extra: &[&str]| -> Value {
        let mut args = vec![command];
        args.extend(base);
        args.extend(model);
        args.extend(extra);
        args.extend(["--format", "json"]);
        let output = bumpsim().args(&args).output().unwrap();
        assert!(
            matches!(output.status.code(), Some(0 | 1)),
            "{args:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        serde_json::from_slice(&output.stdout).unwrap()
    };
    let one = run("run", &["--vehicle", "D", "--speed", "30"]);
    assert_eq!(one["bump"]["enveloping"], true);
    assert_eq!(one["tyre_contact"], "unilateral");
    assert_eq!(one["time_step_s"], 0.00025);
    assert_eq!(one["lowpass"]["cutoff_hz"], 30.0);
    let peak = one["peaks"]["vertical_acceleration_mps2"].as_f64().unwrap();
    let compare = run("compare", &["--vehicles", "D", "--speed", "30"]);
    assert_eq!(compare[0]["peaks"], one["peaks"]);
    let sweep = run("sweep", &["--vehicle", "D", "--speed", "30:40:10"]);
    assert_eq!(sweep["rows"][0]["vertical_acceleration_mps2"], peak);
    assert_eq!(sweep["lowpass_hz"], 30.0);
    let sensitivity = run("sensitivity", &["--vehicle", "D", "--speed", "30"]);
    assert_eq!(sensitivity["base_peaks"], one["peaks"]);
    let check = run(
        "check",
        &[
            "--vehicles",
            "D",
            "--design-speed",
            "30",
            "--legal-speed",
            "30",
            "--speed-step",
            "30",
        ],
    );
    assert_eq!(check["enveloping"], true);
    assert_eq!(check["tyre_contact"], "unilateral");
    assert_eq!(check["lowpass_hz"], 30.0);
    let at = &check["vehicles"][0]["at_design_speed"];
    assert_eq!(at["peak_vertical_acceleration_mps2"], peak);
    assert_eq!(at["front_airborne_s"], one["safety"]["front_airborne_s"]);
    // validate takes the model options for every case (not the bump: each case has its own).
    let cases = fixture("validation/own-cases.toml");
    let mut args = vec!["validate", "--cases", cases.as_str()];
    args.extend(model);
    args.extend(["--format", "json"]);
    let validate = json_of(&args);
    for row in validate["rows"].as_array().unwrap() {
        assert_eq!(row["time_step_s"], 0.00025, "{row}");
    }
    assert_rejected(
        &["validate", "--bump", "watts-75"],
        &["--bump does not apply", "--cases"],
    );
    assert_rejected(&["validate", "--length", "2"], &["--length does not apply"]);
}

#[test]
fn check_takes_a_presets_design_speed_and_says_where_it_came_from() {
    let json = |extra: &[&str]| {
        let mut args = vec![
            "check",
            "--vehicles",
            "C",
            "--speed-step",
            "5",
            "--format",
            "json",
        ];
        args.extend(extra);
        let output = bumpsim().args(&args).output().unwrap();
        assert!(matches!(output.status.code(), Some(0 | 1)), "{args:?}");
        serde_json::from_slice::<Value>(&output.stdout).unwrap()
    };
    let preset = json(&["--bump", "es-crossing-30"]);
    assert_eq!(preset["design_speed_kmh"], 30.0);
    assert_eq!(preset["legal_speed_kmh"], 50.0);
    assert_eq!(preset["design_speed_from"], "preset");
    assert_eq!(preset["preset"], "es-crossing-30");
    let given = json(&["--bump", "es-crossing-30", "--design-speed", "25"]);
    assert_eq!(given["design_speed_kmh"], 25.0);
    assert_eq!(given["design_speed_from"], "option");
    let table = bumpsim()
        .args(["check", "--bump", "es-crossing-40", "--vehicles", "D"])
        .output()
        .unwrap();
    let text = String::from_utf8(table.stdout).unwrap();
    assert!(
        text.contains("design 40 km/h (from the design speed of the bump es-crossing-40)"),
        "{text}"
    );
    let table = stdout_of(&[
        "check",
        "--length",
        "6",
        "--height",
        "0.12",
        "--design-speed",
        "30",
        "--vehicles",
        "D",
    ]);
    assert!(
        table.contains("design 30 km/h (from --design-speed)"),
        "{table}"
    );
    // A preset without one, and no bump preset at all, need the option.
    assert_rejected(
        &["check", "--bump", "watts-75"],
        &["design-speed", "watts-75", "no design speed"],
    );
    assert_rejected(
        &["check", "--length", "4"],
        &["design-speed", "--design-speed"],
    );
}

#[test]
fn check_reports_the_crossing_speeds_as_table_and_json() {
    let args = [
        "check",
        "--bump",
        "paper-7x60",
        "--design-speed",
        "20",
        "--legal-speed",
        "60",
        "--vehicles",
        "D",
        "--speed-step",
        "5",
    ];
    let mut json_args = args.to_vec();
    json_args.extend(["--format", "json"]);
    let output = bumpsim().args(&json_args).output().unwrap();
    let v: Value = serde_json::from_slice(&output.stdout).unwrap();
    let d = &v["vehicles"][0];
    let c = &d["crossing_speeds"];
    assert_eq!(c["range_kmh"][0], 5.0);
    assert!((c["range_kmh"][1].as_f64().unwrap() - 60.0).abs() < 1e-9);
    assert_eq!(c["tolerance_kmh"], 0.1);
    // The grid says lift-off from some 5 km/h step; the bisection puts it within the step
    // below, to 0.1 km/h.
    let grid = d["lift_off_from_kmh"].as_f64().unwrap();
    let crossings: Vec<f64> = ["front_lift_off", "rear_lift_off"]
        .iter()
        .filter_map(|k| c[k]["speed_kmh"].as_f64())
        .collect();
    let first = crossings.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(first <= grid && first > grid - 5.0, "{first} vs {grid}");
    for key in [
        "front_lift_off",
        "rear_lift_off",
        "front_stop_strike",
        "rear_stop_strike",
    ] {
        let x = &c[key];
        match x["status"].as_str().unwrap() {
            "at" => {
                let (from, passes) = (
                    x["speed_kmh"].as_f64().unwrap(),
                    x["passes_at_kmh"].as_f64().unwrap(),
                );
                assert!(from > passes && from - passes <= 0.1, "{key}: {x}");
            }
            "never_in_range" | "below_range" => assert!(x["speed_kmh"].is_null(), "{key}"),
            other => panic!("{key}: {other}"),
        }
    }
    assert_eq!(c["comfort"].as_array().unwrap().len(), 9);
    // The one number for a traffic model: the first of discomfort, lift-off and stop strike.
    let up_to = d["comfortable_up_to_kmh"].as_f64().unwrap();
    assert_eq!(c["comfortable_up_to"]["speed_kmh"], up_to);
    assert!(up_to <= first);
    assert!(c["comfortable_limited_by"].is_string());
    let text = String::from_utf8(bumpsim().args(args).output().unwrap().stdout).unwrap();
    assert!(text.contains("comfortable and safe up to"), "{text}");
    assert!(text.contains(&format!("{up_to:.1} km/h")), "{text}");
    assert!(
        text.contains("ISO 2631-1 MTVV reaches         0.315 m/s²"),
        "{text}"
    );
}

fn saved_vehicles_dir() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(format!(
        "{}/presets/vehicles/C.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
    .replace("name = \"C\"", "name = \"C-custom\"")
    .replace("damping_ns_per_m = 1700.0", "damping_ns_per_m = 2600.0");
    std::fs::write(dir.path().join("C-custom.toml"), text).unwrap();
    dir
}

#[test]
fn a_vehicle_saved_in_the_vehicles_directory_is_usable_by_name_before_or_after_the_subcommand() {
    let dir = saved_vehicles_dir();
    let dir = dir.path().to_str().unwrap();
    let before = json_of(&[
        "--vehicles-dir",
        dir,
        "run",
        "--vehicle",
        "C-custom",
        "--format",
        "json",
    ]);
    assert_eq!(before["vehicle"]["name"], "C-custom");
    assert_eq!(before["vehicle"]["front"]["damping_ns_per_m"], 2600.0);
    let after = json_of(&[
        "run",
        "--vehicle",
        "C-custom",
        "--vehicles-dir",
        dir,
        "--format",
        "json",
    ]);
    assert_eq!(after["peaks"], before["peaks"]);
    let plain = json_of(&["run", "--vehicle", "C", "--format", "json"]);
    assert_ne!(plain["peaks"], before["peaks"], "the saved damping acts");
    // Every command that takes vehicles finds it.
    let compare = json_of(&[
        "--vehicles-dir",
        dir,
        "compare",
        "--vehicles",
        "C,C-custom",
        "--format",
        "json",
    ]);
    assert_eq!(compare[1]["peaks"], before["peaks"]);
    let output = bumpsim()
        .args([
            "--vehicles-dir",
            dir,
            "check",
            "--bump",
            "es-crossing-50",
            "--vehicles",
            "C-custom",
            "--speed-step",
            "10",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    let v: Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(v["vehicles"][0]["name"], "C-custom");
    // An unknown name lists what the directory holds.
    assert_rejected(
        &["--vehicles-dir", dir, "run", "--vehicle", "nope"],
        &["unknown vehicle `nope`", "C-custom"],
    );
}

#[test]
fn validate_runs_measured_cases_of_ones_own_with_every_kind_of_bump() {
    let cases = fixture("validation/own-cases.toml");
    let v = json_of(&["validate", "--cases", &cases, "--format", "json"]);
    let rows = v["rows"].as_array().unwrap();
    let shapes: Vec<&str> = rows.iter().map(|r| r["shape"].as_str().unwrap()).collect();
    assert_eq!(
        shapes,
        [
            "circular",
            "flat-top",
            "circular",
            "cosine",
            "parabolic",
            "flat-top",
            "profile"
        ]
    );
    // The vehicle file named beside the cases.
    assert_eq!(v["vehicle"]["name"], "my-d");
    // Without the paper's figures, its columns are null, and so is its summary.
    assert!(rows[1]["paper_simulated_mps2"].is_null());
    assert!(v["summary"]["paper_mean_abs_error_pct"].is_null());
    assert_eq!(v["summary"]["rows"], 7);
    // A case's own filter, and the same scenario through `run` gives the same peak.
    assert_eq!(rows[1]["lowpass_hz"], 20.0);
    assert!(rows[0]["lowpass_hz"].is_null());
    let vehicle = fixture("validation/vehicles/my-d.toml");
    for (i, run_args) in [
        (
            1,
            vec![
                "--bump",
                "es-crossing-30",
                "--speed",
                "30",
                "--lowpass",
                "20",
            ],
        ),
        (
            0,
            vec!["--length", "0.9", "--height", "0.1", "--speed", "30"],
        ),
        (
            3,
            vec![
                "--shape", "cosine", "--length", "3", "--height", "0.08", "--speed", "40",
            ],
        ),
    ] {
        let mut args = vec!["run", "--vehicle", vehicle.as_str(), "--format", "json"];
        args.extend(run_args);
        let run = json_of(&args);
        assert_eq!(
            rows[i]["simulated_mps2"], run["peaks"]["vertical_acceleration_mps2"],
            "row {i}"
        );
        let measured = rows[i]["measured_mps2"].as_f64().unwrap();
        let simulated = rows[i]["simulated_mps2"].as_f64().unwrap();
        let error = rows[i]["error_pct"].as_f64().unwrap();
        assert!((error - 100.0 * (simulated - measured) / measured).abs() < 1e-9);
    }
    // The table and CSV report the same cases.
    let table = stdout_of(&["validate", "--cases", &cases]);
    assert!(
        table.starts_with("test cases: every way to give a bump\n"),
        "{table}"
    );
    assert!(table.contains("es-crossing-30"), "{table}");
    assert!(table.contains("measured spike"), "{table}");
    let csv = stdout_of(&["validate", "--cases", &cases, "--format", "csv"]);
    assert_eq!(csv.lines().count(), 8);
    assert!(csv.lines().nth(2).unwrap().ends_with(",20"), "{csv}");
    // --vehicle overrides the table's.
    let c = json_of(&[
        "validate",
        "--cases",
        &cases,
        "--vehicle",
        "C",
        "--format",
        "json",
    ]);
    assert_eq!(c["vehicle"]["name"], "C");
}

#[test]
fn bad_cases_files_name_the_file_line_and_key() {
    for (file, fragments) in [
        (
            "bad-key.toml",
            &["bad-key.toml:9", "`ramp_shape` of row 2", "missing"][..],
        ),
        (
            "bad-value.toml",
            &[
                "bad-value.toml:7",
                "`height_m` of row 1",
                "2.5 m is not allowed",
            ],
        ),
        (
            "bad-preset.toml",
            &[
                "bad-preset.toml:5",
                "`bump` of row 1",
                "unknown bump `no-such-hump`",
            ],
        ),
        (
            "bad-vehicle.toml",
            &["bad-vehicle.toml:2", "key `vehicle`", "unknown vehicle `Z`"],
        ),
    ] {
        let path = fixture(&format!("validation/{file}"));
        assert_rejected(&["validate", "--cases", &path], fragments);
    }
    assert_rejected(
        &["validate", "--cases", &fixture("validation/missing.toml")],
        &["missing.toml"],
    );
}

#[test]
fn a_cases_file_asking_for_too_much_work_is_refused_before_it_runs() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("slow.toml");
    let mut text = String::from("vehicle = \"C\"\n");
    for _ in 0..300 {
        text.push_str(
            "[[rows]]\nshape = \"circular\"\nlength_m = 200.0\nheight_m = 0.1\nspeed_kmh = 1.5\nmeasured_mps2 = 1.0\n",
        );
    }
    std::fs::write(&path, text).unwrap();
    assert_rejected(
        &[
            "validate",
            "--cases",
            path.to_str().unwrap(),
            "--enveloping",
        ],
        &["invalid validate", "units of work", "limit of 1e10"],
    );
}
