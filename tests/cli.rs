//! The command line as scripts use it (SPEC §6): formats, units and bad input.

use bumpsim::{Bump, ProfileMode, Scenario, presets, simulate};

mod common;
use common::{assert_rejected, bumpsim, json_of, stdout_of};

fn library_peaks(name: &str, bump: Bump, kmh: f64) -> bumpsim::Peaks {
    let scenario = Scenario::new(
        presets::vehicle(name).unwrap(),
        bump,
        ProfileMode::Exact,
        kmh,
    );
    simulate(&scenario).unwrap().peaks
}

#[test]
fn run_json_holds_the_specified_keys_and_the_library_numbers() {
    let v = json_of(&[
        "run",
        "--vehicle",
        "C",
        "--length",
        "4",
        "--height",
        "0.06",
        "--speed",
        "50",
        "--format",
        "json",
    ]);
    assert_eq!(v["vehicle"]["name"], "C");
    for key in [
        "front_weight_fraction",
        "wheelbase_m",
        "sprung_mass_kg",
        "pitch_inertia_kgm2",
    ] {
        assert!(v["vehicle"][key].is_f64(), "{key}");
    }
    assert_eq!(v["vehicle"]["front"]["damping_ns_per_m"], 1700.0);
    assert_eq!(v["vehicle"]["rear"]["tyre_stiffness_n_per_m"], 200000.0);
    assert_eq!(v["bump"]["shape"], "circular");
    assert_eq!(v["bump"]["length_m"], 4.0);
    assert_eq!(v["bump"]["height_m"], 0.06);
    assert!((v["bump"]["radius_m"].as_f64().unwrap() - 33.363_333).abs() < 1e-5);
    assert!((v["bump"]["alpha_deg"].as_f64().unwrap() - 3.4367).abs() < 1e-3);
    assert_eq!(v["speed_kmh"], 50.0);
    let p = library_peaks("C", Bump::PAPER_EXAMPLE, 50.0);
    assert_eq!(
        v["peaks"]["vertical_acceleration_mps2"].as_f64().unwrap(),
        p.vertical_acceleration.value
    );
    assert_eq!(v["peaks"]["pitch_deg"].as_f64().unwrap(), p.pitch.value);
    assert_eq!(
        v["peaks"]["front_compression_m"].as_f64().unwrap(),
        p.front_compression.value
    );
    assert_eq!(
        v["peaks"]["rear_compression_m"].as_f64().unwrap(),
        p.rear_compression.value
    );
    assert_eq!(v["paper_table2"]["vertical_acceleration_mps2"], 2.049);
    assert!(v["oscillation"]["peak_count"].as_u64().unwrap() >= 1);
}

#[test]
fn units_on_the_command_line_mean_what_they_say() {
    let plain = json_of(&[
        "run",
        "--vehicle",
        "D",
        "--length",
        "0.9",
        "--height",
        "0.1",
        "--speed",
        "30",
        "--format",
        "json",
    ]);
    let units = json_of(&[
        "run",
        "--vehicle",
        "d",
        "--length",
        "90cm",
        "--height",
        "100mm",
        "--speed",
        "30km/h",
        "--format",
        "json",
    ]);
    assert_eq!(plain["peaks"], units["peaks"]);
    let mps = json_of(&["run", "--speed", "13.9m/s", "--format", "json"]);
    assert!((mps["speed_kmh"].as_f64().unwrap() - 50.04).abs() < 1e-9);
    let mph = json_of(&["run", "--speed", "30mph", "--format", "json"]);
    assert!((mph["speed_kmh"].as_f64().unwrap() - 48.280_32).abs() < 1e-6);
}

#[test]
fn run_csv_prints_the_header_and_one_row_per_sample() {
    let text = stdout_of(&["run", "--format", "csv"]);
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,vertical_acceleration_mps2,pitch_deg,front_compression_m,rear_compression_m,road_front_m,road_rear_m"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    let json = json_of(&["run", "--format", "json"]);
    assert_eq!(rows.len() as u64, json["samples"].as_u64().unwrap());
    assert!(rows.iter().all(|r| r.len() == 7));
    // The series carries the peaks the JSON reports, and the bump's crest under each wheel.
    let peak = rows.iter().map(|r| r[1].abs()).fold(0.0, f64::max);
    assert_eq!(
        peak,
        json["peaks"]["vertical_acceleration_mps2"]
            .as_f64()
            .unwrap()
    );
    let crest = rows.iter().map(|r| r[5]).fold(0.0, f64::max);
    assert!((crest - 0.06).abs() < 1e-4);
    let dt = rows[1][0] - rows[0][0];
    assert!((dt - 1e-3).abs() < 1e-15);
}

#[test]
fn run_table_shows_the_peaks_and_the_papers_values() {
    let text = stdout_of(&["run"]);
    assert!(
        text.contains("vehicle C (compact car (segment C))"),
        "{text}"
    );
    assert!(text.contains("max |vertical acceleration|"));
    let p = library_peaks("C", Bump::PAPER_EXAMPLE, 50.0);
    assert!(
        text.contains(&format!("{:.3} m/s²", p.vertical_acceleration.value)),
        "{text}"
    );
    assert!(text.contains("2.049"), "paper value beside ours: {text}");
    // No arguments at all: the default scenario's table.
    let default = stdout_of(&[]);
    assert_eq!(default, text);
}

#[test]
fn compare_prints_table_2_with_the_papers_values_and_differences() {
    let text = stdout_of(&[
        "compare",
        "--vehicles",
        "A,C,D,E",
        "--length",
        "4",
        "--height",
        "0.06",
        "--speed",
        "50",
    ]);
    for (name, paper) in [
        ("A", "2.43"),
        ("C", "2.049"),
        ("D", "2.309"),
        ("E", "2.2461"),
    ] {
        let row = text
            .lines()
            .find(|l| l.starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("{text}"));
        let p = library_peaks(name, Bump::PAPER_EXAMPLE, 50.0);
        assert!(
            row.contains(&format!("{:.3}", p.vertical_acceleration.value)),
            "{row}"
        );
        assert!(row.contains(paper), "{row}");
        assert!(row.contains('%'), "{row}");
    }
    // Away from the paper's scenario there is nothing to compare with.
    let other = stdout_of(&["compare", "--speed", "30"]);
    assert!(
        !other.contains("2.049") && other.contains("none applies"),
        "{other}"
    );
}

#[test]
fn compare_json_is_an_array_of_run_reports_and_csv_one_row_per_vehicle() {
    let v = json_of(&["compare", "--vehicles", "A,E", "--format", "json"]);
    let array = v.as_array().unwrap();
    assert_eq!(array.len(), 2);
    assert_eq!(array[1]["vehicle"]["name"], "E");
    assert!(array[1]["peaks"]["pitch_deg"].is_f64());
    let csv = stdout_of(&["compare", "--format", "csv"]);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 5);
    assert!(lines[0].starts_with("vehicle,length_m,height_m,speed_kmh,vertical_acceleration_mps2"));
    assert!(lines[4].starts_with("E,4,0.06,50,"));
}

#[test]
fn a_vehicle_file_and_overrides_are_used() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("stiff.toml");
    let text = presets::BUILTIN_VEHICLES[1]
        .1
        .replace("name = \"C\"", "name = \"stiff C\"");
    std::fs::write(&path, text).unwrap();
    let from_file = json_of(&[
        "run",
        "--vehicle",
        path.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(from_file["vehicle"]["name"], "stiff C");
    let builtin = json_of(&["run", "--vehicle", "C", "--format", "json"]);
    assert_eq!(from_file["peaks"], builtin["peaks"]);
    let set = json_of(&[
        "run",
        "--set",
        "front.damping_ns_per_m=2500",
        "--set",
        "wheelbase_m=2.6",
        "--format",
        "json",
    ]);
    assert_eq!(set["vehicle"]["front"]["damping_ns_per_m"], 2500.0);
    assert_eq!(set["vehicle"]["wheelbase_m"], 2.6);
    assert_ne!(set["peaks"], builtin["peaks"]);
    assert!(
        set["paper_table2"].is_null(),
        "a modified car is not the paper's"
    );
}

#[test]
fn the_paper_profile_is_selectable() {
    let exact = json_of(&["run", "--format", "json"]);
    let paper = json_of(&[
        "run",
        "--profile",
        "paper",
        "--points",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(paper["bump"]["profile"], "paper");
    assert_eq!(paper["bump"]["points_per_half"], 5);
    let (a, b) = (
        exact["peaks"]["vertical_acceleration_mps2"]
            .as_f64()
            .unwrap(),
        paper["peaks"]["vertical_acceleration_mps2"]
            .as_f64()
            .unwrap(),
    );
    assert!(a != b && (a - b).abs() < 0.1 * a, "{a} vs {b}");
}

#[test]
fn bad_input_is_one_line_naming_the_field_and_exit_status_2() {
    assert_rejected(&["run", "--height", "2.5"], &["height", "length/2"]);
    assert_rejected(
        &["run", "--height", "0"],
        &["height", "from 0.001 m to 1 m"],
    );
    assert_rejected(
        &["run", "--height", "-1cm"],
        &["height: -1 cm is not allowed", "from 0.1 cm to 100 cm"],
    );
    assert_rejected(
        &["run", "--length", "0"],
        &["length", "from 0.05 m to 200 m"],
    );
    assert_rejected(&["run", "--length", "-4"], &["length"]);
    assert_rejected(&["run", "--speed", "0"], &["speed", "greater than 0"]);
    assert_rejected(&["run", "--speed", "-30"], &["speed"]);
    assert_rejected(&["run", "--speed", "301"], &["speed", "at most 300 km/h"]);
    assert_rejected(&["run", "--speed", "NaN"], &["speed", "not a speed"]);
    assert_rejected(&["run", "--height", "abc"], &["height", "not a length"]);
    assert_rejected(&["run", "--length", "inf"], &["length"]);
    assert_rejected(
        &["run", "--profile", "paper", "--points", "0"],
        &["points", "from 1 to 10000"],
    );
    assert_rejected(&["run", "--points", "4"], &["points", "--profile paper"]);
    assert_rejected(&["run", "--vehicle", "B"], &["vehicle", "A, C, D, E"]);
    assert_rejected(
        &["run", "--vehicle", "missing.toml"],
        &["missing.toml", "cannot read"],
    );
    assert_rejected(
        &["run", "--set", "front.dampnig=3"],
        &["front.dampnig", "known keys"],
    );
    assert_rejected(
        &["run", "--set", "front.damping_ns_per_m=-3"],
        &["front.damping_ns_per_m", "from 0 N·s/m to 1000000 N·s/m"],
    );
    assert_rejected(
        &["run", "--set", "front_weight_fraction=x"],
        &["front_weight_fraction", "not a number"],
    );
    assert_rejected(&["run", "--set", "wheelbase_m"], &["--set", "KEY=VALUE"]);
    assert_rejected(&["run", "--time-step", "5ms"], &["time step", "at most"]);
    assert_rejected(&["compare", "--vehicles", "A,X"], &["vehicle", "X"]);
}

#[test]
fn a_malformed_vehicle_file_is_named_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    let text = presets::BUILTIN_VEHICLES[1]
        .1
        .replace("wheelbase_m = 2.47", "wheelbase_m = 2.47\nwheel_base = 2.5");
    std::fs::write(&path, &text).unwrap();
    let line = text
        .lines()
        .position(|l| l.starts_with("wheel_base"))
        .unwrap()
        + 1;
    let path_text = path.to_str().unwrap();
    assert_rejected(
        &["run", "--vehicle", path_text],
        &[&format!("bad.toml:{line}:"), "wheel_base"],
    );
    std::fs::write(&path, "name = \"x\"\n[front\n").unwrap();
    assert_rejected(&["run", "--vehicle", path_text], &["bad.toml:2:"]);
    std::fs::write(&path, "name = \"x\"\n").unwrap();
    assert_rejected(
        &["run", "--vehicle", path_text],
        &["bad.toml", "missing field"],
    );
}

#[test]
fn unknown_arguments_are_usage_errors_with_status_2() {
    let output = bumpsim().args(["run", "--heigth", "1"]).output().unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(!String::from_utf8_lossy(&output.stderr).contains("panicked"));
}

#[test]
fn help_describes_every_subcommand_and_option() {
    let top = stdout_of(&["--help"]);
    for word in ["run", "compare", "Units:", "Examples:"] {
        assert!(top.contains(word), "{word}: {top}");
    }
    let run = stdout_of(&["run", "--help"]);
    for flag in [
        "--vehicle",
        "--length",
        "--height",
        "--speed",
        "--profile",
        "--points",
        "--time-step",
        "--set",
        "--format",
    ] {
        assert!(run.contains(flag), "{flag}: {run}");
    }
    let compare = stdout_of(&["compare", "--help"]);
    assert!(compare.contains("--vehicles"));
}

#[test]
fn a_closed_pipe_is_not_an_error() {
    // `bumpsim run --format csv | head -1`: the reader leaves early; bumpsim must not panic.
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("bumpsim"))
        .args(["run", "--format", "csv"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let output = child.wait_with_output().unwrap();
    assert!(!String::from_utf8_lossy(&output.stderr).contains("panicked"));
}
