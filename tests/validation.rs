//! Validation against the paper's Table 3 (`bumpsim validate`) and the low-pass on the simulated
//! acceleration (`--lowpass`): the library and the command line.

use bumpsim::model::studies::validation::{self, ModelOptions};
use bumpsim::{Bump, Lowpass, ProfileMode, Response, Scenario, Simulator, presets, simulate};
use serde_json::Value;

mod common;
use common::{assert_rejected, bumpsim, json_of, stdout_of};

/// A number read back from JSON equals `expected` (serde_json's default float parser can be one
/// unit in the last place off the shortest text it prints).
#[track_caller]
fn assert_number(json: &Value, expected: f64) {
    let value = json
        .as_f64()
        .unwrap_or_else(|| panic!("{json} is not a number"));
    assert!(
        (value - expected).abs() <= 4.0 * f64::EPSILON * expected.abs(),
        "{value} vs {expected}"
    );
}

fn report(options: &ModelOptions) -> bumpsim::ValidationReport {
    let table = presets::paper_table3().unwrap();
    let vehicle = presets::vehicle(&table.vehicle).unwrap();
    validation::evaluate(&table.rows, &vehicle, options, &mut Simulator::new()).unwrap()
}

/// The scenario of a case built here from its numbers, independently of the validation module.
fn direct_scenario(case: &bumpsim::MeasuredCase, profile: ProfileMode) -> Scenario {
    Scenario::new(
        presets::vehicle("D").unwrap(),
        Bump::Circular {
            length_m: case.length_cm.unwrap() / 100.0,
            height_m: case.height_cm.unwrap() / 100.0,
        },
        profile,
        case.speed_kmh,
    )
}

#[test]
fn every_row_is_simulated_exactly_as_a_direct_library_call() {
    let report = report(&ModelOptions::default());
    let table = presets::paper_table3().unwrap();
    assert_eq!(report.rows.len(), table.rows.len());
    for (row, case) in report.rows.iter().zip(&table.rows) {
        assert_eq!(&row.case, case);
        // The paper's naming: "10 × 90" is 10 cm high and 90 cm long.
        let (h, l) = case.bump.split_once(" × ").unwrap();
        assert_eq!(
            Some(h.parse::<f64>().unwrap()),
            case.height_cm,
            "{}",
            case.bump
        );
        assert_eq!(
            Some(l.parse::<f64>().unwrap()),
            case.length_cm,
            "{}",
            case.bump
        );
        let direct = simulate(&direct_scenario(case, ProfileMode::Exact)).unwrap();
        assert_eq!(row.response, direct, "{}", case.label());
        assert_eq!(
            row.simulated_mps2,
            direct.peaks.vertical_acceleration.value,
            "{}",
            case.label()
        );
        assert!(row.response.lowpass.is_none());
    }
}

#[test]
fn errors_are_signed_and_computed_from_the_simulated_values() {
    let report = report(&ModelOptions::default());
    for row in &report.rows {
        let (sim, meas, paper) = (
            row.simulated_mps2,
            row.case.measured_mps2,
            row.case.paper_simulated_mps2.unwrap(),
        );
        let paper_error = row.paper_error_pct.unwrap();
        assert!((row.error_pct - 100.0 * (sim - meas) / meas).abs() < 1e-12);
        assert!((paper_error - 100.0 * (paper - meas) / meas).abs() < 1e-12);
        assert_eq!(row.error_pct > 0.0, sim > meas, "{}", row.case.label());
        // The paper's model sits below every measurement; its printed errors are magnitudes
        // that agree with its own values to within a few tenths of a per cent.
        assert!(paper_error < 0.0);
        assert!(
            (row.case.paper_printed_error_pct.unwrap() - paper_error.abs()).abs() < 0.5,
            "{}",
            row.case.label()
        );
    }
}

#[test]
fn the_summary_is_the_mean_and_maximum_over_the_rows() {
    for options in [
        ModelOptions::default(),
        ModelOptions {
            lowpass_hz: Some(20.0),
            ..ModelOptions::default()
        },
    ] {
        let report = report(&options);
        let n = report.rows.len() as f64;
        let ours: Vec<f64> = report.rows.iter().map(|r| r.error_pct.abs()).collect();
        let paper: Vec<f64> = report
            .rows
            .iter()
            .map(|r| r.paper_error_pct.unwrap().abs())
            .collect();
        let s = report.summary;
        assert!((s.mean_abs_error_pct - ours.iter().sum::<f64>() / n).abs() < 1e-12);
        assert!(
            (s.paper_mean_abs_error_pct.unwrap() - paper.iter().sum::<f64>() / n).abs() < 1e-12
        );
        assert_eq!(
            s.max_abs_error_pct,
            ours.iter().cloned().fold(0.0, f64::max)
        );
        assert_eq!(
            s.paper_max_abs_error_pct,
            Some(paper.iter().cloned().fold(0.0, f64::max))
        );
    }
}

#[test]
fn model_options_reach_every_row() {
    let options = ModelOptions {
        profile: ProfileMode::Paper { points_per_half: 5 },
        time_step_s: Some(1.25e-4),
        lowpass_hz: Some(25.0),
        ..ModelOptions::default()
    };
    let table = presets::paper_table3().unwrap();
    let mut vehicle = presets::vehicle("D").unwrap();
    vehicle.front.damping_ns_per_m = 2800.0;
    let report =
        validation::evaluate(&table.rows, &vehicle, &options, &mut Simulator::new()).unwrap();
    for (row, case) in report.rows.iter().zip(&table.rows) {
        let mut scenario = direct_scenario(case, options.profile);
        scenario.vehicle = vehicle.clone();
        scenario.time_step_s = Some(1.25e-4);
        let raw = simulate(&scenario).unwrap();
        assert_eq!(raw.time_step_s, 1.25e-4);
        let filtered = Lowpass::new(25.0, raw.time_step_s)
            .unwrap()
            .filtfilt(&raw.vertical_acceleration_mps2);
        let peak = filtered.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert_eq!(row.simulated_mps2, peak, "{}", case.label());
        assert_eq!(row.response.vertical_acceleration_mps2, filtered);
        assert_eq!(
            row.response.unfiltered_vertical_acceleration_mps2(),
            &raw.vertical_acceleration_mps2[..]
        );
        assert_eq!(
            row.response.lowpass.as_ref().unwrap().unfiltered_peak,
            raw.peaks.vertical_acceleration
        );
    }
}

/// Peaks counted from the definition in docs/model-and-validation.md, written out plainly: split the signal
/// (zeros dropped) into runs of one sign; a run whose largest |value| exceeds 5 % of the overall
/// peak is one peak, the front wheel's if that value comes before the rear wheel reaches the bump.
fn count_lobes(response: &Response) -> (usize, usize) {
    let a = &response.vertical_acceleration_mps2;
    let band = 0.05 * a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let nonzero: Vec<(usize, f64)> = a
        .iter()
        .copied()
        .enumerate()
        .filter(|&(_, v)| v != 0.0)
        .collect();
    let (mut front, mut rear) = (0, 0);
    for run in nonzero.chunk_by(|x, y| (x.1 > 0.0) == (y.1 > 0.0)) {
        let &(at, value) = run
            .iter()
            .max_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
            .unwrap();
        if value.abs() > band {
            if response.t_s[at] < response.events.rear_on_s {
                front += 1;
            } else {
                rear += 1;
            }
        }
    }
    (front, rear)
}

#[test]
fn peak_counts_follow_the_written_definition_with_and_without_the_filter() {
    for options in [
        ModelOptions::default(),
        ModelOptions {
            lowpass_hz: Some(10.0),
            ..ModelOptions::default()
        },
    ] {
        for row in report(&options).rows {
            let (front, rear) = count_lobes(&row.response);
            assert_eq!(
                (row.front_peak_count(), row.rear_peak_count()),
                (front, rear),
                "{}",
                row.case.label()
            );
            assert_eq!(row.response.oscillation.peak_count, front + rear);
        }
    }
}

#[test]
fn the_lowpass_replaces_only_the_acceleration_and_never_stacks() {
    let scenario = direct_scenario(
        &presets::paper_table3().unwrap().rows[0],
        ProfileMode::Exact,
    );
    let raw = simulate(&scenario).unwrap();
    let mut once = raw.clone();
    once.apply_lowpass(20.0).unwrap();
    assert_eq!(once.pitch_deg, raw.pitch_deg);
    assert_eq!(once.front_compression_m, raw.front_compression_m);
    assert_eq!(once.peaks.pitch, raw.peaks.pitch);
    assert_ne!(
        once.vertical_acceleration_mps2,
        raw.vertical_acceleration_mps2
    );
    assert_eq!(once.lowpass.as_ref().unwrap().cutoff_hz, 20.0);
    assert_eq!(
        once.lowpass.as_ref().unwrap().unfiltered_oscillation,
        raw.oscillation
    );
    // A second cutoff filters the series as simulated, not the filtered one.
    let mut twice = once.clone();
    twice.apply_lowpass(30.0).unwrap();
    let mut direct = raw.clone();
    direct.apply_lowpass(30.0).unwrap();
    assert_eq!(twice, direct);
    // A refused cutoff leaves the response as it was.
    let mut refused = once.clone();
    assert!(refused.apply_lowpass(1000.0).is_err());
    assert_eq!(refused, once);
    // A response reused for the next scenario starts unfiltered.
    let mut simulator = Simulator::new();
    let mut reused = once;
    simulator.simulate_into(&scenario, &mut reused).unwrap();
    assert_eq!(reused, raw);
}

// ---- the command line ----

#[test]
fn validate_prints_every_row_the_summary_and_the_peak_counts() {
    let text = stdout_of(&["validate"]);
    let report = report(&ModelOptions::default());
    for row in &report.rows {
        let start = format!("{:<11}{} km/h", row.case.bump, row.case.speed_kmh);
        let line = text
            .lines()
            .find(|l| l.starts_with(&start))
            .unwrap_or_else(|| panic!("{start}: {text}"));
        for cell in [
            format!("{:.3}", row.simulated_mps2),
            format!("{:.1}", row.case.paper_simulated_mps2.unwrap()),
            format!("{:.1}", row.case.measured_mps2),
            format!("{:+.1}%", row.error_pct),
            format!("{:+.1}%", row.paper_error_pct.unwrap()),
            format!("{}/{}", row.front_peak_count(), row.rear_peak_count()),
        ] {
            assert!(line.contains(&cell), "{cell} missing from {line}");
        }
    }
    // The paper's §6 count beside ours on the first row.
    let first = text
        .lines()
        .find(|l| l.starts_with("10 × 90    30"))
        .unwrap();
    assert!(first.trim_end().ends_with("6/4"), "{first}");
    let s = report.summary;
    let mean = text
        .lines()
        .find(|l| l.starts_with("mean |error|"))
        .unwrap();
    assert!(
        mean.contains(&format!("{:.1}%", s.mean_abs_error_pct))
            && mean.contains(&format!("{:.1}%", s.paper_mean_abs_error_pct.unwrap())),
        "{mean}"
    );
    let max = text.lines().find(|l| l.starts_with("max |error|")).unwrap();
    assert!(
        max.contains(&format!("{:.1}%", s.max_abs_error_pct)),
        "{max}"
    );
    assert!(text.contains("(simulated − measured) / measured"));
    assert!(text.contains("filter  none"));
}

#[test]
fn validate_json_holds_rows_and_summary_with_the_library_numbers() {
    let v = json_of(&["validate", "--format", "json"]);
    let report = report(&ModelOptions::default());
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), report.rows.len());
    for (json, row) in rows.iter().zip(&report.rows) {
        assert_eq!(json["bump"], row.case.bump.as_str());
        assert_number(&json["speed_kmh"], row.case.speed_kmh);
        assert_number(&json["simulated_mps2"], row.simulated_mps2);
        assert_number(
            &json["paper_simulated_mps2"],
            row.case.paper_simulated_mps2.unwrap(),
        );
        assert_number(&json["measured_mps2"], row.case.measured_mps2);
        assert_number(&json["error_pct"], row.error_pct);
        assert_number(&json["paper_error_pct"], row.paper_error_pct.unwrap());
        assert_eq!(json["front_peak_count"], row.front_peak_count());
        assert_eq!(json["rear_peak_count"], row.rear_peak_count());
        assert_number(&json["time_step_s"], row.response.time_step_s);
        assert!(json["unfiltered_simulated_mps2"].is_null());
    }
    assert_eq!(rows[0]["paper_front_peak_count"], 6);
    assert_eq!(rows[0]["paper_rear_peak_count"], 4);
    assert!(rows[1]["paper_front_peak_count"].is_null());
    let s = &v["summary"];
    assert_number(&s["mean_abs_error_pct"], report.summary.mean_abs_error_pct);
    assert_number(&s["max_abs_error_pct"], report.summary.max_abs_error_pct);
    assert_number(
        &s["paper_mean_abs_error_pct"],
        report.summary.paper_mean_abs_error_pct.unwrap(),
    );
    assert_number(
        &s["paper_max_abs_error_pct"],
        report.summary.paper_max_abs_error_pct.unwrap(),
    );
    assert_eq!(v["vehicle"]["name"], "D");
    assert!(v["lowpass"].is_null());
    assert_eq!(v["profile"], "exact");
    assert!(v["table"]["source"].as_str().unwrap().contains("Table 3"));
}

#[test]
fn validate_csv_has_a_header_and_one_row_per_case() {
    let text = stdout_of(&["validate", "--format", "csv"]);
    let report = report(&ModelOptions::default());
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), report.rows.len());
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    for (cells, row) in rows.iter().zip(&report.rows) {
        assert_eq!(cells.len(), header.len());
        assert_eq!(cells[col("bump")], row.case.bump);
        assert_eq!(
            cells[col("simulated_mps2")].parse::<f64>().unwrap(),
            row.simulated_mps2
        );
        assert_eq!(
            cells[col("error_pct")].parse::<f64>().unwrap(),
            row.error_pct
        );
        assert_eq!(cells[col("lowpass_hz")], "");
    }
    assert_eq!(rows[0][col("paper_front_peak_count")], "6");
}

#[test]
fn validate_takes_the_vehicle_and_model_options_of_run() {
    let default = json_of(&["validate", "--format", "json"]);
    let c = json_of(&["validate", "--vehicle", "C", "--format", "json"]);
    assert_eq!(c["vehicle"]["name"], "C");
    assert_ne!(
        c["rows"][0]["simulated_mps2"],
        default["rows"][0]["simulated_mps2"]
    );
    let set = json_of(&[
        "validate",
        "--set",
        "front.damping_ns_per_m=2500",
        "--format",
        "json",
    ]);
    assert_eq!(set["vehicle"]["front"]["damping_ns_per_m"], 2500.0);
    assert_ne!(
        set["rows"][0]["simulated_mps2"],
        default["rows"][0]["simulated_mps2"]
    );
    let paper = json_of(&[
        "validate",
        "--profile",
        "paper",
        "--points",
        "4",
        "--time-step",
        "0.125ms",
        "--format",
        "json",
    ]);
    assert_eq!(paper["profile"], "paper");
    assert_eq!(paper["points_per_half"], 4);
    for row in paper["rows"].as_array().unwrap() {
        assert_eq!(row["time_step_s"], 1.25e-4);
    }
    let filtered = json_of(&["validate", "--lowpass", "20Hz", "--format", "json"]);
    assert_eq!(filtered["lowpass"]["cutoff_hz"], 20.0);
    let expected = report(&ModelOptions {
        lowpass_hz: Some(20.0),
        ..ModelOptions::default()
    });
    for (json, row) in filtered["rows"]
        .as_array()
        .unwrap()
        .iter()
        .zip(&expected.rows)
    {
        assert_number(&json["simulated_mps2"], row.simulated_mps2);
        assert_number(
            &json["unfiltered_simulated_mps2"],
            row.response.lowpass.as_ref().unwrap().unfiltered_peak.value,
        );
    }
    let table = stdout_of(&["validate", "--lowpass", "20"]);
    assert!(table.contains("low-passed at 20 Hz") && table.contains("unfiltered"));
}

#[test]
fn bad_validate_and_lowpass_input_is_one_line_with_status_2() {
    assert_rejected(&["validate", "--lowpass", "0"], &["lowpass", "above 0 Hz"]);
    assert_rejected(&["validate", "--lowpass", "-5"], &["lowpass", "above 0 Hz"]);
    assert_rejected(
        &["validate", "--lowpass", "abc"],
        &["lowpass", "not a frequency"],
    );
    assert_rejected(&["validate", "--lowpass", "NaN"], &["lowpass"]);
    assert_rejected(&["validate", "--lowpass", "inf"], &["lowpass"]);
    // The first case runs at 0.5 ms: its Nyquist frequency is 1000 Hz.
    assert_rejected(
        &["validate", "--lowpass", "5000"],
        &["lowpass", "below 1000 Hz", "10 × 90 at 30 km/h"],
    );
    assert_rejected(
        &["validate", "--time-step", "5ms"],
        &["time step", "at most", "10 × 90 at 30 km/h"],
    );
    assert_rejected(&["validate", "--vehicle", "B"], &["vehicle", "A, C, D, E"]);
    assert_rejected(
        &["validate", "--set", "front.dampnig=3"],
        &["front.dampnig", "known keys"],
    );
    assert_rejected(
        &["validate", "--points", "4"],
        &["points", "--profile paper"],
    );
    assert_rejected(
        &["run", "--lowpass", "600"],
        &["lowpass", "below 500 Hz", "1 ms time step"],
    );
    assert_rejected(&["run", "--lowpass", "0Hz"], &["lowpass", "above 0 Hz"]);
    assert_rejected(&["compare", "--lowpass", "20 s"], &["lowpass"]);
    let output = bumpsim()
        .args(["validate", "--format", "xml"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
}

#[test]
fn run_and_compare_report_the_lowpass_and_keep_the_default_unfiltered() {
    let plain = json_of(&["run", "--format", "json"]);
    assert!(plain["lowpass"].is_null());
    let scenario = Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    );
    let raw = simulate(&scenario).unwrap();
    assert_number(
        &plain["peaks"]["vertical_acceleration_mps2"],
        raw.peaks.vertical_acceleration.value,
    );
    let filtered = json_of(&["run", "--lowpass", "15", "--format", "json"]);
    let mut expected = raw.clone();
    expected.apply_lowpass(15.0).unwrap();
    assert_eq!(filtered["lowpass"]["cutoff_hz"], 15.0);
    assert_number(
        &filtered["lowpass"]["unfiltered_vertical_acceleration_mps2"],
        raw.peaks.vertical_acceleration.value,
    );
    assert_number(
        &filtered["peaks"]["vertical_acceleration_mps2"],
        expected.peaks.vertical_acceleration.value,
    );
    assert_eq!(filtered["peaks"]["pitch_deg"], plain["peaks"]["pitch_deg"]);
    assert_eq!(
        filtered["oscillation"]["peak_count"],
        expected.oscillation.peak_count
    );
    // The CSV series carries the filtered acceleration.
    let csv = stdout_of(&["run", "--lowpass", "15", "--format", "csv"]);
    let peak = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse::<f64>().unwrap().abs())
        .fold(0.0, f64::max);
    assert_eq!(peak, expected.peaks.vertical_acceleration.value);
    // Tables say so only when a filter is applied.
    assert!(!stdout_of(&["run"]).contains("low-passed"));
    assert!(stdout_of(&["run", "--lowpass", "15"]).contains("low-passed at 15 Hz"));
    let compare = stdout_of(&["compare", "--lowpass", "15"]);
    assert!(compare.contains("low-passed at 15 Hz"), "{compare}");
    let compare_json = json_of(&["compare", "--lowpass", "15", "--format", "json"]);
    assert_eq!(compare_json[1]["lowpass"]["cutoff_hz"], 15.0);
    assert_number(
        &compare_json[1]["peaks"]["vertical_acceleration_mps2"],
        expected.peaks.vertical_acceleration.value,
    );
}

#[test]
fn help_lists_validate_and_the_lowpass() {
    assert!(stdout_of(&["--help"]).contains("validate"));
    for command in ["run", "compare", "validate"] {
        let help = stdout_of(&[command, "--help"]);
        assert!(help.contains("--lowpass"), "{command}: {help}");
    }
    let help = stdout_of(&["validate", "--help"]);
    for flag in [
        "--vehicle",
        "--profile",
        "--points",
        "--time-step",
        "--set",
        "--format",
    ] {
        assert!(help.contains(flag), "{flag}: {help}");
    }
}

#[test]
fn the_model_page_shows_the_validation_table_as_printed() {
    let readme = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/model-and-validation.md"
    ))
    .unwrap();
    let marker = "$ bumpsim validate\n";
    let start = readme
        .find(marker)
        .expect("docs/model-and-validation.md shows `bumpsim validate`")
        + marker.len();
    let end = start + readme[start..].find("```").unwrap();
    assert_eq!(&readme[start..end], stdout_of(&["validate"]));
}
