//! `check`, `sweep`, `sensitivity` and `--lowpass` with `--model full`: over a full-width bump
//! the full vehicle's verdicts are the half-car's; over a cushion the wheels that touch it are
//! the ones that fail; the half-car's reports are unchanged and refuse the full vehicle's
//! options.

mod common;

use common::{assert_rejected, bumpsim, json_of, stdout_of, verdict_json as check_json};
use serde_json::Value;

fn close(a: &Value, b: &Value, tolerance: f64, what: &str) {
    let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
    assert!(
        (a - b).abs() <= tolerance * (1.0 + b.abs()),
        "{what}: {a} against {b}"
    );
}

const CHECK: &[&str] = &[
    "check",
    "--length",
    "60cm",
    "--height",
    "7cm",
    "--design-speed",
    "30",
    "--vehicles",
    "D,E",
    "--speed-step",
    "5",
    "--format",
    "json",
];

#[test]
fn a_full_vehicle_over_a_full_width_bump_gets_the_half_cars_check_verdict() {
    let (half, half_code) = check_json(CHECK);
    let mut args = CHECK.to_vec();
    args.extend(["--model", "full"]);
    let (full, full_code) = check_json(&args);
    assert_eq!(half_code, full_code);
    assert_eq!(full["model"], "full");
    assert_eq!(half["pass"], full["pass"]);
    let (hv, fv) = (
        half["vehicles"].as_array().unwrap(),
        full["vehicles"].as_array().unwrap(),
    );
    assert_eq!(hv.len(), 2);
    // The bump makes the check fail somewhere, so the comparison is not of two clean passes.
    assert!(
        hv.iter().any(|v| !v["lift_off_from_kmh"].is_null()),
        "{half}"
    );
    for (h, f) in hv.iter().zip(fv) {
        for key in [
            "pass",
            "comfortable_at_design_speed",
            "unpleasant_at_legal_speed",
            "wheels_stay_on_the_road",
            "suspension_within_travel",
            "discomfort_from_kmh",
            "lift_off_from_kmh",
            "stop_strike_from_kmh",
        ] {
            assert_eq!(h[key], f[key], "{key} of {}", h["name"]);
        }
        close(
            &h["comfortable_up_to_kmh"]
                .as_f64()
                .map_or(Value::from(-1.0), Value::from),
            &f["comfortable_up_to_kmh"]
                .as_f64()
                .map_or(Value::from(-1.0), Value::from),
            1e-9,
            "comfortable up to",
        );
        for (hs, fs) in h["speeds"]
            .as_array()
            .unwrap()
            .iter()
            .zip(f["speeds"].as_array().unwrap())
        {
            for key in ["peak_vertical_acceleration_mps2", "mtvv_mps2"] {
                close(&hs[key], &fs[key], 1e-7, key);
            }
        }
        // Each wheel's lift-off speed is its axle's: left and right alike, the half-car's
        // first speed with that axle off the road.
        let wheels = f["wheels"].as_array().unwrap();
        assert_eq!(wheels.len(), 4);
        assert_eq!(
            wheels[0]["lift_off_from_kmh"],
            wheels[1]["lift_off_from_kmh"]
        );
        assert_eq!(
            wheels[2]["lift_off_from_kmh"],
            wheels[3]["lift_off_from_kmh"]
        );
        let first: Vec<f64> = wheels
            .iter()
            .filter_map(|w| w["lift_off_from_kmh"].as_f64())
            .collect();
        assert_eq!(
            first.iter().copied().reduce(f64::min),
            h["lift_off_from_kmh"].as_f64()
        );
        let design = &f["full_at_design_speed"];
        assert!(design["roll_deg"].as_f64().unwrap() < 1e-9, "{design}");
        assert_eq!(
            f["full_speeds"].as_array().unwrap().len(),
            h["speeds"].as_array().unwrap().len()
        );
    }
}

#[test]
fn over_the_pr32_cushion_the_buss_rear_wheels_on_its_side_ramps_are_the_ones_that_lift() {
    let (report, _) = check_json(&[
        "check",
        "--model",
        "full",
        "--bump",
        "pr32-bus-cushion",
        "--design-speed",
        "25",
        "--vehicles",
        "city-bus,C",
        "--speed-step",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(report["lateral"]["width"], "cushion");
    let bus = &report["vehicles"][0];
    let wheels = bus["wheels"].as_array().unwrap();
    // The bus's front track straddles the cushion: its front wheels never leave the road.
    assert!(wheels[0]["lift_off_from_kmh"].is_null(), "{bus}");
    assert!(wheels[1]["lift_off_from_kmh"].is_null(), "{bus}");
    let rear = wheels[2]["lift_off_from_kmh"]
        .as_f64()
        .expect("the rear lifts by 50 km/h");
    assert_eq!(wheels[3]["lift_off_from_kmh"].as_f64(), Some(rear));
    assert_eq!(bus["lift_off_from_kmh"].as_f64(), Some(rear));
    // At the design speed the bus's rear wheels are loaded less than its straddling front ones.
    let at = &bus["full_at_design_speed"]["wheels"];
    assert!(
        at[2]["min_load_ratio"].as_f64().unwrap() < at[0]["min_load_ratio"].as_f64().unwrap() - 0.3,
        "{at}"
    );
    assert_eq!(
        bus["full_at_design_speed"]["worst_occupant"]["name"],
        "rear bench"
    );
    // The car rides the cushion on all four wheels; it has no occupant points.
    let car = &report["vehicles"][1];
    assert!(car["full_at_design_speed"]["worst_occupant"].is_null());
    assert!(
        car["wheels"][0]["lift_off_from_kmh"].as_f64().is_some(),
        "{car}"
    );
}

#[test]
fn the_check_table_names_each_wheel_and_the_worst_occupant() {
    let output = bumpsim()
        .args([
            "check",
            "--model",
            "full",
            "--bump",
            "pr32-bus-cushion",
            "--design-speed",
            "25",
            "--vehicles",
            "city-bus",
            "--speed-step",
            "5",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8(output.stdout).unwrap();
    assert!(
        text.starts_with("model   full vehicle over a cushion 1.4 m wide"),
        "{text}"
    );
    assert!(text.contains("worst occupant  rear bench"), "{text}");
    assert!(
        text.contains("leaves the road from     FL never, FR never, RL "),
        "{text}"
    );
}

#[test]
fn a_full_vehicle_sweep_over_a_full_width_bump_is_the_half_cars() {
    let args = [
        "sweep",
        "--vehicles",
        "C,E",
        "--length",
        "0.9",
        "--height",
        "0.1",
        "--speed",
        "10:40:10",
        "--format",
        "json",
    ];
    let half = json_of(&args);
    let mut full_args = args.to_vec();
    full_args.extend(["--model", "full"]);
    let full = json_of(&full_args);
    assert_eq!(full["model"], "full");
    let (h, f) = (
        half["rows"].as_array().unwrap(),
        full["rows"].as_array().unwrap(),
    );
    assert_eq!(h.len(), 8);
    assert_eq!(h.len(), f.len());
    for (h, f) in h.iter().zip(f) {
        assert_eq!(h["vehicle"], f["vehicle"]);
        for key in [
            "vertical_acceleration_mps2",
            "pitch_deg",
            "front_compression_m",
            "rear_compression_m",
            "front_stop_excess_m",
            "rear_stop_excess_m",
        ] {
            close(&h[key], &f[key], 1e-7, key);
        }
        // Over this short bump the half-car's sweep weighs the free motion after the bump at
        // the output rate (two-rate runs, docs/performance.md), the full vehicle at the fine
        // step throughout: the MTVV agrees to the two-rate runs' documented bound, 1 %.
        close(&h["mtvv_mps2"], &f["mtvv_mps2"], 1e-2, "mtvv_mps2");
        for key in ["front_airborne_s", "rear_airborne_s"] {
            close(&h[key], &f[key], 1e-6, key);
        }
        assert_eq!(h["comfort_band"], f["comfort_band"]);
        // The half-car reads its load extremes at the road's corners too, the full vehicle at
        // the samples only: they agree to the load's change over one time step.
        for key in ["front_min_load_ratio", "rear_min_load_ratio"] {
            close(&h[key], &f[key], 1e-2, key);
        }
        let wheels = f["wheels"].as_array().unwrap();
        let least = |a: usize, b: usize| {
            wheels[a]["min_load_ratio"]
                .as_f64()
                .unwrap()
                .min(wheels[b]["min_load_ratio"].as_f64().unwrap())
        };
        assert_eq!(Some(least(0, 1)), f["front_min_load_ratio"].as_f64());
        assert_eq!(Some(least(2, 3)), f["rear_min_load_ratio"].as_f64());
        close(
            &wheels[0]["min_load_ratio"],
            &wheels[1]["min_load_ratio"],
            1e-9,
            "left and right",
        );
    }
    let csv = stdout_of(&[
        "sweep",
        "--model",
        "full",
        "--vehicles",
        "C",
        "--speed",
        "10:30:10",
        "--format",
        "csv",
    ]);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..2], &["vehicle", "speed_kmh"]);
    assert!(header.contains(&"min_load_ratio_rl") && header.contains(&"worst_occupant"));
    for line in lines.clone() {
        assert_eq!(line.split(',').count(), header.len(), "{line}");
    }
    assert_eq!(lines.count(), 3);
}

#[test]
fn a_full_vehicle_sweep_over_a_cushion_shows_which_wheels_meet_it() {
    let text = stdout_of(&[
        "sweep",
        "--model",
        "full",
        "--vehicles",
        "C",
        "--bump",
        "pr32-bus-cushion",
        "--speed",
        "40:40:10",
    ]);
    assert!(
        text.contains("cushion 1.4 m wide (side ramps 1:4)"),
        "{text}"
    );
    // The car rides the cushion on all four wheels at 40 km/h: all leave the road, the rears
    // strike a stop.
    let row = text.lines().find(|l| l.starts_with("C ")).unwrap();
    assert!(row.contains("FL,FR,RL,RR"), "{row}");
}

#[test]
fn a_full_vehicle_sensitivity_over_a_full_width_bump_moves_the_half_cars_peaks() {
    let half = json_of(&["sensitivity", "--vehicle", "C", "--format", "json"]);
    let full = json_of(&[
        "sensitivity",
        "--vehicle",
        "C",
        "--model",
        "full",
        "--format",
        "json",
    ]);
    assert_eq!(full["sorted_by"], "vertical_acceleration_mps2");
    assert_eq!(full["base"]["roll_deg"], 0.0);
    for key in ["vertical_acceleration_mps2", "pitch_deg"] {
        close(&half["base_peaks"][key], &full["base"][key], 1e-9, key);
    }
    // Rows are sorted alike by the same peak; the track widths and roll inertia move nothing
    // that the half-car has.
    for h in half["rows"].as_array().unwrap() {
        let f = full["rows"]
            .as_array()
            .unwrap()
            .iter()
            .find(|f| f["input"] == h["input"])
            .unwrap();
        for side in ["minus_change_pct", "plus_change_pct"] {
            if h[side].is_null() {
                assert!(f[side].is_null());
                continue;
            }
            for key in [
                "vertical_acceleration_mps2",
                "pitch_deg",
                "front_compression_m",
            ] {
                let (a, b) = (
                    h[side][key].as_f64().unwrap(),
                    f[side][key].as_f64().unwrap(),
                );
                assert!(
                    (a - b).abs() < 1e-5,
                    "{} {side} {key}: {a} against {b}",
                    h["input"]
                );
            }
        }
    }
    let track = full["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["input"] == "front.track_width_m")
        .expect("the track width is an input");
    assert!(
        track["plus_change_pct"]["vertical_acceleration_mps2"]
            .as_f64()
            .unwrap()
            .abs()
            < 1e-6
    );
}

#[test]
fn lowpass_works_with_the_full_vehicle_as_with_the_half_car() {
    let args = [
        "run",
        "--vehicle",
        "D",
        "--bump",
        "paper-10x90",
        "--speed",
        "30",
        "--lowpass",
        "20",
        "--format",
        "json",
    ];
    let half = json_of(&args);
    let mut full_args = args.to_vec();
    full_args.extend(["--model", "full"]);
    let full = json_of(&full_args);
    close(
        &half["peaks"]["vertical_acceleration_mps2"],
        &full["peaks"]["vertical_acceleration_mps2"],
        1e-9,
        "low-passed peak",
    );
    assert_eq!(full["lowpass"]["cutoff_hz"], 20.0);
    close(
        &half["lowpass"]["unfiltered_vertical_acceleration_mps2"],
        &full["lowpass"]["unfiltered_vertical_acceleration_mps2"],
        1e-9,
        "unfiltered peak",
    );
    // A seat's peak is read through the same filter: lower than the unfiltered one here.
    let bus = |extra: &[&str]| {
        let mut a = vec![
            "run",
            "--model",
            "full",
            "--vehicle",
            "city-bus",
            "--bump",
            "pr32-bus-cushion",
            "--speed",
            "25",
            "--format",
            "json",
        ];
        a.extend(extra);
        json_of(&a)["occupants"][0]["max_abs_acceleration_mps2"]
            .as_f64()
            .unwrap()
    };
    assert!(bus(&["--lowpass", "5"]) < bus(&[]));
    let table = stdout_of(&[
        "compare",
        "--model",
        "full",
        "--vehicles",
        "C",
        "--lowpass",
        "20",
    ]);
    assert!(table.contains("low-passed at 20 Hz"), "{table}");
    assert_rejected(
        &["run", "--model", "full", "--lowpass", "100000"],
        &["lowpass", "Nyquist"],
    );
}

#[test]
fn the_half_car_studies_refuse_the_full_vehicles_options() {
    assert_rejected(
        &["sweep", "--speed", "10:20:10", "--offset", "0.5"],
        &["--offset needs the full vehicle"],
    );
    assert_rejected(
        &["sensitivity", "--cushion-width", "1.4"],
        &["--cushion-width needs the full vehicle"],
    );
    assert_rejected(
        &["check", "--design-speed", "30", "--one-sided", "left"],
        &["--one-sided needs the full vehicle"],
    );
    assert_rejected(
        &[
            "sweep", "--model", "full", "--speed", "10:20:10", "--offset", "20",
        ],
        &["offset", "-10 m to 10 m"],
    );
}

/// The non-linear suspension on four wheels through every command that takes the full
/// vehicle: over a full-width bump `check` gives the non-linear half-car's verdict, and over a
/// one-sided module the JSON names each wheel's stops (the left ones struck by force, the
/// right ones untouched) and the CSV carries each wheel's stop and damper forces.
#[test]
fn the_nonlinear_suspension_runs_on_four_wheels_in_every_command() {
    let check: Vec<&str> = [
        "check",
        "--bump",
        "paper-10x90",
        "--design-speed",
        "30",
        "--vehicles",
        "D",
        "--speed-step",
        "10",
        "--suspension",
        "nonlinear",
        "--format",
        "json",
    ]
    .to_vec();
    let (half, half_code) = check_json(&check);
    let mut full_args = check.clone();
    full_args.extend(["--model", "full"]);
    let (full, full_code) = check_json(&full_args);
    assert_eq!(half_code, full_code);
    let (h, f) = (&half["vehicles"][0], &full["vehicles"][0]);
    assert!(!h["stop_strike_from_kmh"].is_null(), "{half}");
    for key in [
        "pass",
        "wheels_stay_on_the_road",
        "suspension_within_travel",
        "lift_off_from_kmh",
        "stop_strike_from_kmh",
    ] {
        assert_eq!(h[key], f[key], "{key}");
    }
    for wheel in f["wheels"].as_array().unwrap() {
        assert_eq!(wheel["stop_strike_from_kmh"], h["stop_strike_from_kmh"]);
    }
    let design = &f["full_at_design_speed"]["wheels"][0];
    assert_eq!(design["stop_struck"], true, "{design}");
    assert!(design["stop_force_n"].as_f64().unwrap() > 1000.0);

    let run = json_of(&[
        "run",
        "--model",
        "full",
        "--vehicle",
        "D",
        "--bump",
        "paper-10x90",
        "--speed",
        "30",
        "--one-sided",
        "left",
        "--suspension",
        "nonlinear",
        "--format",
        "json",
    ]);
    assert_eq!(run["suspension"], "nonlinear");
    let forces = &run["suspension_forces"];
    for (wheel, key, struck) in [
        ("front-left", "front_left", true),
        ("front-right", "front_right", false),
        ("rear-left", "rear_left", true),
        ("rear-right", "rear_right", false),
    ] {
        let stop = &forces[key]["bump_stop"];
        let force = stop["peak_force"]["value"].as_f64().unwrap();
        let threshold = stop["strike_force_n"].as_f64().unwrap();
        assert_eq!(force > threshold, struck, "{wheel}: {stop}");
        assert_eq!(stop["contact_s"].as_f64().unwrap() > 0.0, struck, "{wheel}");
        assert_eq!(
            stop["energy_absorbed_j"].as_f64().unwrap() > 0.0,
            struck,
            "{wheel}"
        );
        assert!(
            forces[key]["damper"]["energy_dissipated_j"]
                .as_f64()
                .unwrap()
                > 0.0
        );
        let report = run["wheels"]
            .as_array()
            .unwrap()
            .iter()
            .find(|w| w["wheel"] == wheel)
            .unwrap();
        assert_eq!(report["bump_stop"]["stop"], *stop, "{wheel}");
    }
    assert!(forces["steps"].as_u64().unwrap() > 0);
    let warnings = run["warnings"].as_array().unwrap();
    assert!(
        warnings.iter().any(|w| w
            .as_str()
            .unwrap()
            .starts_with("front-left bump stop struck")),
        "{warnings:?}"
    );

    let csv = stdout_of(&[
        "run",
        "--model",
        "full",
        "--vehicle",
        "D",
        "--bump",
        "paper-10x90",
        "--speed",
        "30",
        "--one-sided",
        "left",
        "--suspension",
        "nonlinear",
        "--format",
        "csv",
    ]);
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (fl, fr) = (column("stop_force_n_fl"), column("stop_force_n_fr"));
    column("damper_force_n_rr");
    let (mut most_fl, mut most_fr) = (0.0_f64, 0.0_f64);
    for line in lines {
        let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cells.len(), header.len());
        most_fl = most_fl.max(cells[fl]);
        most_fr = most_fr.max(cells[fr].abs());
    }
    assert!(most_fl > 1000.0 && most_fr == 0.0, "{most_fl} {most_fr}");

    for args in [
        &[
            "sweep",
            "--vehicles",
            "D",
            "--bump",
            "paper-10x90",
            "--speed",
            "20:40:10",
        ][..],
        &[
            "sensitivity",
            "--vehicle",
            "D",
            "--bump",
            "paper-10x90",
            "--speed",
            "30",
        ][..],
        &[
            "compare",
            "--vehicles",
            "C,D",
            "--bump",
            "paper-10x90",
            "--speed",
            "30",
        ][..],
    ] {
        let mut all = args.to_vec();
        all.extend([
            "--model",
            "full",
            "--suspension",
            "nonlinear",
            "--format",
            "json",
        ]);
        let report = json_of(&all);
        assert!(!report.is_null(), "{all:?}");
    }
}

/// The run's summary line gives the roll's time only where there is a roll to time: over a
/// full-width bump the roll is zero up to rounding (the non-linear run's is 1e-16 deg), and the
/// time of that rounding is not printed.
#[test]
fn the_run_summary_times_the_roll_only_where_the_body_rolls() {
    let summary = |args: &[&str]| -> String {
        let out = stdout_of(args);
        out.lines()
            .find(|l| l.starts_with("max |vertical acceleration|"))
            .unwrap_or_else(|| panic!("no summary line in:\n{out}"))
            .to_string()
    };
    for suspension in ["linear", "nonlinear"] {
        let line = summary(&[
            "run",
            "--model",
            "full",
            "--vehicle",
            "C",
            "--suspension",
            suspension,
        ]);
        assert!(
            line.contains("max |roll| 0.000 deg; max |roll rate|"),
            "{suspension}: {line}"
        );
    }
    let line = summary(&[
        "run",
        "--model",
        "full",
        "--vehicle",
        "D",
        "--one-sided",
        "left",
        "--length",
        "0.9",
        "--height",
        "0.1",
        "--speed",
        "30",
    ]);
    assert!(line.contains("max |roll| 1.211 deg at 0.252 s;"), "{line}");
}
