//! The command line's export (`--plot` on every simulating command, `compare --csv`) and its
//! inputs as people have them: profile CSV options, lengths and speeds in any unit, the time
//! step warning.

use std::path::{Path, PathBuf};

mod common;
use common::{assert_rejected, bumpsim, stdout_of};

fn fixture(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/profiles")
        .join(name)
        .display()
        .to_string()
}

/// The texts of an SVG file, trimmed.
fn svg_texts(path: &Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).unwrap();
    let document = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    document
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or_default().trim().to_string())
        .collect()
}

fn plotted(args: &[&str]) -> (tempfile::TempDir, PathBuf, String) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("figure.svg");
    let mut all: Vec<&str> = args.to_vec();
    let p = path.to_str().unwrap().to_string();
    all.push("--plot");
    all.push(&p);
    let stdout = stdout_of(&all);
    (dir, path, stdout)
}

#[test]
fn every_simulating_command_writes_its_figure_with_the_verdict() {
    let cases: [(&[&str], &[&str]); 6] = [
        (
            &[
                "run",
                "--vehicle",
                "D",
                "--length",
                "90cm",
                "--height",
                "10cm",
                "--speed",
                "30",
            ],
            &["time (s)", "vertical acceleration (m/s²)", "road (mm)"],
        ),
        (
            &[
                "compare",
                "--vehicles",
                "A,E",
                "--length",
                "4",
                "--height",
                "0.06",
            ],
            &["A: stays on the road and within its travel; comfort fairly uncomfortable"],
        ),
        (
            &[
                "sweep",
                "--vehicles",
                "D",
                "--length",
                "0.9",
                "--height",
                "0.1",
                "--speed",
                "10:40:10",
                "--format",
                "csv",
            ],
            &["speed (km/h)", "verdict: where each criterion first fails"],
        ),
        (
            &["sensitivity", "--vehicle", "C", "--speed", "40"],
            &["change (%)", "input, by rank of influence"],
        ),
        (&["validate"], &["measured (m/s²)", "simulated (m/s²)"]),
        (
            &[
                "check",
                "--length",
                "4",
                "--height",
                "0.06",
                "--design-speed",
                "30",
                "--vehicles",
                "C",
            ],
            &["speed (km/h)", "design speed", "legal speed"],
        ),
    ];
    for (args, texts) in cases {
        let (_dir, path, stdout) = if args[0] == "check" {
            // check exits 1 when a check fails; the figure is written all the same.
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("figure.svg");
            let output = bumpsim()
                .args(args)
                .arg("--plot")
                .arg(&path)
                .output()
                .unwrap();
            assert!(matches!(output.status.code(), Some(0 | 1)), "{args:?}");
            (dir, path, String::from_utf8(output.stdout).unwrap())
        } else {
            plotted(args)
        };
        assert!(
            !stdout.is_empty(),
            "{args:?}: the usual output is still printed"
        );
        let found = svg_texts(&path);
        for text in texts {
            assert!(
                found.iter().any(|t| t == text),
                "{args:?}: no `{text}` in {found:?}"
            );
        }
        let caption = found.iter().any(|t| {
            t.starts_with("verdict:")
                || t.contains(": PASS")
                || t.contains(": FAIL")
                || t.contains("comfort")
        });
        assert!(caption, "{args:?}: no verdict in {found:?}");
    }
}

#[test]
fn a_figure_that_cannot_be_written_is_an_input_error() {
    assert_rejected(
        &["run", "--plot", "/proc/no-such-dir/figure.svg"],
        &["/proc/no-such-dir"],
    );
}

#[test]
fn compare_writes_every_vehicles_time_series_side_by_side() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("series.csv");
    stdout_of(&[
        "compare",
        "--vehicles",
        "A,D",
        "--length",
        "0.9",
        "--height",
        "0.1",
        "--speed",
        "30",
        "--csv",
        path.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&path).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(header[0], "t_s");
    for vehicle in ["A", "D"] {
        for column in [
            "vertical_acceleration_mps2",
            "pitch_deg",
            "front_compression_m",
            "rear_compression_m",
            "front_tyre_load_n",
            "rear_tyre_load_n",
            "bounce_m",
            "front_wheel_m",
            "rear_wheel_m",
            "road_front_m",
            "road_rear_m",
        ] {
            let name = format!("{vehicle}.{column}");
            assert!(header.contains(&name.as_str()), "{name}");
        }
    }
    // The tyre loads match the run report's extremes.
    let d_rear = header
        .iter()
        .position(|h| *h == "D.rear_tyre_load_n")
        .unwrap();
    let lowest = text
        .lines()
        .skip(1)
        .filter_map(|l| l.split(',').nth(d_rear)?.parse::<f64>().ok())
        .fold(f64::INFINITY, f64::min);
    let json = common::json_of(&[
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
    let reported = json["safety"]["rear_min_load_n"].as_f64().unwrap();
    // The report reads the minimum at the road's corner, at most 0.7 % below the samples'.
    assert!(
        reported <= lowest && (lowest - reported) / reported.abs() < 0.01,
        "{lowest} {reported}"
    );
}

#[test]
fn profile_options_read_the_files_people_have_and_say_what_was_assumed() {
    let output = bumpsim()
        .args([
            "run",
            "--profile-file",
            &fixture("semicolon-decimal-comma.csv"),
        ])
        .output()
        .unwrap();
    assert!(output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("read with columns separated by `;`"),
        "{stderr}"
    );
    assert!(stderr.contains("read with decimal commas"), "{stderr}");
    assert!(String::from_utf8_lossy(&output.stdout).contains("2 m × 0.06 m"));
    let table = stdout_of(&[
        "run",
        "--profile-file",
        &fixture("extra-columns-no-header.csv"),
        "--profile-columns",
        "2,3",
    ]);
    assert!(table.contains("2 m × 0.06 m"), "{table}");
    let table = stdout_of(&[
        "run",
        "--profile-file",
        &fixture("ambiguous-comma.csv"),
        "--profile-decimal",
        "comma",
    ]);
    assert!(table.contains("2 m × 0.06 m"), "{table}");
    assert_rejected(
        &["run", "--profile-file", &fixture("ambiguous-comma.csv")],
        &[
            "ambiguous-comma.csv:3: column 1: `0,5` has a comma",
            "--profile-decimal comma",
        ],
    );
    assert_rejected(
        &[
            "run",
            "--profile-file",
            &fixture("extra-columns-no-header.csv"),
        ],
        &["4 columns", "--profile-columns"],
    );
    assert_rejected(
        &["run", "--length", "4", "--profile-separator", "tab"],
        &["--profile-separator applies to --profile-file only"],
    );
    assert_rejected(
        &[
            "run",
            "--profile-file",
            &fixture("tab.csv"),
            "--profile-separator",
            "pipe",
        ],
        &["`pipe` is not a separator"],
    );
}

#[test]
fn lengths_and_speeds_in_any_unit_and_refusals_in_the_unit_typed() {
    let feet = common::json_of(&[
        "run", "--length", "12ft", "--height", "3in", "--speed", "20mph", "--format", "json",
    ]);
    assert!((feet["bump"]["length_m"].as_f64().unwrap() - 3.6576).abs() < 1e-12);
    assert_eq!(feet["speed_kmh"], 32.18688);
    let typed = common::json_of(&["run", "--speed", "30", "--format", "json"]);
    assert_eq!(typed["speed_kmh"].to_string(), "30.0");
    assert_eq!(typed["duration_s"], typed["comfort"]["duration_s"]);
    assert_rejected(
        &["run", "--length", "700ft"],
        &["invalid length: 700 ft is not allowed; it must be from 0.164042 ft to 656.168 ft"],
    );
    assert_rejected(
        &["run", "--speed", "200mph"],
        &["200 mph is not allowed; the speed must be above 0 and at most 186.411 mph (300 km/h)"],
    );
    assert_rejected(&["run", "--speed", "0mph"], &["0 mph is not allowed"]);
    // A range takes one unit for all its parts.
    let csv = stdout_of(&[
        "sweep",
        "--vehicle",
        "C",
        "--speed",
        "10:30:10mph",
        "--format",
        "csv",
    ]);
    let speeds: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert_eq!(speeds, ["16.09344", "32.18688", "48.28032"]);
    assert_rejected(
        &["sweep", "--vehicle", "C", "--speed", "10km/h:30mph:10"],
        &["mixes units (km/h, mph)"],
    );
    let check = bumpsim()
        .args([
            "check",
            "--length",
            "12ft",
            "--height",
            "3in",
            "--design-speed",
            "15mph",
            "--vehicles",
            "C",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&check.stdout).unwrap();
    assert_eq!(v["design_speed_kmh"], 24.14016);
}

#[test]
fn a_user_step_that_under_resolves_a_profile_is_run_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("spike.csv");
    std::fs::write(&path, "0,0\n2,0\n2.01,0.03\n2.02,0\n4,0\n").unwrap();
    let output = bumpsim()
        .args([
            "run",
            "--profile-file",
            path.to_str().unwrap(),
            "--time-step",
            "1ms",
        ])
        .output()
        .unwrap();
    assert!(output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("bumpsim: warning: a time step of 1 ms under-resolves the profile's shortest segment (0.01 m long at x = 2 m")
            && stderr.contains("a time step of 0.03125 ms resolves it"),
        "{stderr}"
    );
    let output = bumpsim()
        .args(["run", "--profile-file", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(output.status.success() && output.stderr.is_empty());
}

#[test]
fn a_vehicle_file_takes_lengths_with_units() {
    let base = bumpsim::presets::vehicle_to_toml(&bumpsim::presets::vehicle("C").unwrap());
    let text = base
        .replace("wheelbase_m = 2.47", "wheelbase_m = \"97.24in\"")
        .replace("bump_travel_m = 0.08", "bump_travel_m = \"80mm\"");
    assert_ne!(text, base, "{base}");
    let v = bumpsim::presets::parse_vehicle(&text, Path::new("c.toml")).unwrap();
    assert!((v.wheelbase_m - 2.469_896).abs() < 1e-9);
    assert!((v.front.bump_travel_m - 0.08).abs() < 1e-12);
    let bad = base.replace("wheelbase_m = 2.47", "wheelbase_m = \"97 parsecs\"");
    let message = bumpsim::presets::parse_vehicle(&bad, Path::new("c.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with("c.toml:")
            && message.contains("key `wheelbase_m`: `97 parsecs` is not a length"),
        "{message}"
    );
}

/// `--plot` and `compare --csv FILE` with `--model full`: the full vehicle's figure (roll and
/// each wheel's compression, which wheels touch the cushion in the caption) and the same CSV as
/// `--format csv` prints; neither is silently dropped.
#[test]
fn the_full_vehicle_writes_its_figure_and_its_time_series() {
    let (_dir, path, _) = plotted(&[
        "compare",
        "--model",
        "full",
        "--bump",
        "pr32-bus-cushion",
        "--vehicles",
        "city-bus,C",
        "--speed",
        "25",
    ]);
    let texts = svg_texts(&path);
    for wanted in [
        "Roll angle",
        "front-left suspension compression",
        "rear-right suspension compression",
        "road (mm)",
        "time (s)",
    ] {
        assert!(texts.iter().any(|t| t == wanted), "{wanted} in {texts:?}");
    }
    let caption = |name: &str| {
        texts
            .iter()
            .find(|t| t.starts_with(&format!("{name}:")))
            .unwrap_or_else(|| panic!("{name}'s verdict in {texts:?}"))
            .clone()
    };
    assert!(
        caption("city-bus").contains("comfort"),
        "{}",
        caption("city-bus")
    );
    assert!(caption("C").contains("comfort"), "{}", caption("C"));

    let (_run_dir, run_path, _) = plotted(&[
        "run",
        "--model",
        "full",
        "--bump",
        "pr32-bus-cushion",
        "--vehicle",
        "city-bus",
        "--speed",
        "25",
    ]);
    assert!(svg_texts(&run_path).iter().any(|t| t == "Roll angle"));

    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("series.csv");
    let args = [
        "compare",
        "--model",
        "full",
        "--bump",
        "pr32-bus-cushion",
        "--vehicles",
        "city-bus,C",
        "--speed",
        "25",
    ];
    let mut with_file: Vec<&str> = args.to_vec();
    with_file.extend(["--csv", csv.to_str().unwrap()]);
    stdout_of(&with_file);
    // The bus's columns are the bus's own run, sample by sample.
    let both = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = both.lines().next().unwrap().split(',').collect();
    assert!(header.contains(&"city-bus.roll_deg") && header.contains(&"C.tyre_load_n_rr"));
    let alone = stdout_of(&[
        "run",
        "--model",
        "full",
        "--bump",
        "pr32-bus-cushion",
        "--vehicle",
        "city-bus",
        "--speed",
        "25",
        "--format",
        "csv",
    ]);
    let per_vehicle = header.len() / 2;
    for (mine, own) in both.lines().zip(alone.lines()).skip(1) {
        let cells: Vec<&str> = mine.split(',').collect();
        let expected: Vec<&str> = own.split(',').collect();
        assert_eq!(cells[0], expected[0]);
        assert_eq!(&cells[1..=per_vehicle], &expected[1..], "{mine}");
    }
}
