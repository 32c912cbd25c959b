//! The command line's tyre contact, safety, comfort and design check.

mod common;

use bumpsim::{Bump, ProfileMode, Scenario, TyreContact, assess, presets, simulate};
use common::{json_of, outcome as output, stdout_of};
use serde_json::Value;

/// The command line and the library parse speeds by different (equally correct) roundings, so
/// their numbers may differ in the last bit.
fn close(json: &Value, library: f64) -> bool {
    (json.as_f64().unwrap() - library).abs() <= 1e-12 * library.abs().max(1e-300)
}

fn library(
    name: &str,
    length_m: f64,
    height_m: f64,
    kmh: f64,
    contact: TyreContact,
) -> bumpsim::Assessment {
    let mut s = Scenario::new(
        presets::vehicle(name).unwrap(),
        Bump::Circular { length_m, height_m },
        ProfileMode::Exact,
        kmh,
    );
    s.tyre_contact = contact;
    assess(&s.vehicle, &simulate(&s).unwrap())
}

const D_90_10_AT_50: [&str; 9] = [
    "run",
    "--vehicle",
    "D",
    "--length",
    "90cm",
    "--height",
    "10cm",
    "--speed",
    "50",
];

#[test]
fn run_json_gains_safety_and_comfort_with_the_library_numbers() {
    let mut args = D_90_10_AT_50.to_vec();
    args.extend(["--format", "json"]);
    let v = json_of(&args);
    let a = library("D", 0.9, 0.1, 50.0, TyreContact::Linear);
    assert_eq!(v["tyre_contact"], "linear");
    let s = &v["safety"];
    for key in [
        "front_min_load_ratio",
        "rear_min_load_ratio",
        "front_airborne_s",
        "rear_airborne_s",
        "front_static_load_n",
        "front_max_load_ratio",
    ] {
        assert!(s[key].is_f64(), "{key}: {s}");
    }
    for key in [
        "front_bump_stop",
        "rear_bump_stop",
        "front_rebound_stop",
        "rear_rebound_stop",
    ] {
        assert!(s[key]["hit"].is_boolean(), "{key}");
        assert!(s[key]["margin_m"].is_f64(), "{key}");
    }
    assert!(close(
        &s["front_min_load_ratio"],
        a.safety.front.min_load_ratio
    ));
    assert!(close(&s["rear_airborne_s"], a.safety.rear.airborne_s));
    assert!(s["front_airborne_s"].as_f64().unwrap() > 0.0);
    assert_eq!(s["front_bump_stop"]["hit"], true);
    assert!(close(
        &s["front_airborne_intervals_s"][0][0],
        a.safety.front.airborne[0].start_s
    ));
    assert!(s["warnings"].as_array().unwrap().len() >= 3);
    let c = &v["comfort"];
    assert!(close(&c["weighted_rms_mps2"], a.comfort.weighted_rms_mps2));
    assert!(close(&c["mtvv_mps2"], a.comfort.mtvv.value));
    assert!(close(&c["vdv"], a.comfort.vdv));
    assert!(close(&c["crest_factor"], a.comfort.crest_factor));
    assert_eq!(c["band"], a.comfort.band.to_string());
    // The vehicle reports its travel, defaulted for the built-in files.
    assert_eq!(v["vehicle"]["front"]["bump_travel_m"], 0.08);
    assert_eq!(v["vehicle"]["rear"]["rebound_travel_m"], 0.1);
}

#[test]
fn the_unilateral_tyre_is_selectable_and_never_pulls() {
    let mut args = D_90_10_AT_50.to_vec();
    args.extend(["--tyre-contact", "unilateral", "--format", "json"]);
    let v = json_of(&args);
    assert_eq!(v["tyre_contact"], "unilateral");
    assert_eq!(v["safety"]["tyre_contact"], "unilateral");
    assert_eq!(v["safety"]["front_min_load_ratio"], 0.0);
    let a = library("D", 0.9, 0.1, 50.0, TyreContact::Unilateral);
    assert!(close(
        &v["safety"]["rear_airborne_s"],
        a.safety.rear.airborne_s
    ));
    let (code, _, stderr) = output(&["run", "--tyre-contact", "sticky"]);
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("tyre-contact") && !stderr.contains("panicked"),
        "{stderr}"
    );
}

#[test]
fn run_table_shows_loads_warnings_and_comfort() {
    let calm = stdout_of(&["run"]);
    assert!(calm.contains("both wheels stay on the road"), "{calm}");
    assert!(calm.contains("MTVV") && calm.contains("VDV") && calm.contains("Annex C"));
    let rough = stdout_of(&D_90_10_AT_50);
    assert!(
        rough.contains("WARNING front wheel off the road"),
        "{rough}"
    );
    assert!(rough.contains("WARNING rear wheel off the road"), "{rough}");
    assert!(rough.contains("WARNING front bump stop struck"), "{rough}");
    assert!(rough.contains("--tyre-contact unilateral"), "{rough}");
    // The paper's part of the table is unchanged: it still comes first.
    assert!(rough.starts_with("vehicle D"));
}

#[test]
fn compare_shows_safety_and_comfort_for_every_vehicle() {
    let text = stdout_of(&["compare"]);
    assert!(text.contains("safety and comfort, linear tyre"), "{text}");
    let block = text.split("safety and comfort").nth(1).unwrap();
    for name in ["A", "C", "D", "E"] {
        assert!(
            block.lines().any(|l| l.starts_with(&format!("{name} "))),
            "{block}"
        );
    }
    let v = json_of(&["compare", "--vehicles", "A,E", "--format", "json"]);
    assert!(v[1]["safety"]["rear_min_load_ratio"].is_f64());
    assert!(v[0]["comfort"]["band"].is_string());
}

#[test]
fn a_shorter_travel_on_the_command_line_strikes_the_stop() {
    let v = json_of(&[
        "run",
        "--set",
        "rear.bump_travel_m=0.04",
        "--format",
        "json",
    ]);
    assert_eq!(v["vehicle"]["rear"]["bump_travel_m"], 0.04);
    assert_eq!(v["safety"]["rear_bump_stop"]["hit"], true);
    assert!(v["safety"]["rear_bump_stop"]["first_hit_s"].is_f64());
    let (code, _, stderr) = output(&["run", "--set", "front.rebound_travel_m=0"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("front.rebound_travel_m") && stderr.contains("from 0.001 m to 1 m"));
}

#[test]
fn check_exits_0_when_every_check_passes_and_1_when_one_fails() {
    let pass = [
        "check",
        "--length",
        "6",
        "--height",
        "0.12",
        "--design-speed",
        "30",
        "--vehicles",
        "D",
    ];
    let (code, stdout, stderr) = output(&pass);
    assert_eq!(code, Some(0), "{stdout}{stderr}");
    assert!(stdout.contains("every check passes"), "{stdout}");
    let (code, stdout, _) = output(&[
        "check",
        "--length",
        "4",
        "--height",
        "0.06",
        "--design-speed",
        "30",
    ]);
    assert_eq!(code, Some(1), "{stdout}");
    assert!(stdout.contains("FAIL"), "{stdout}");
    // The same verdict as JSON, with the thresholds it used.
    let mut args = pass.to_vec();
    args.extend(["--format", "json"]);
    let (code, stdout, _) = output(&args);
    assert_eq!(code, Some(0));
    let v: Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["pass"], true);
    assert_eq!(v["legal_speed_kmh"], 50.0);
    assert!((v["discomfort_limit_mps2"].as_f64().unwrap() - 4.905).abs() < 1e-12);
    let d = &v["vehicles"][0];
    assert_eq!(d["name"], "D");
    for key in [
        "comfortable_at_design_speed",
        "unpleasant_at_legal_speed",
        "wheels_stay_on_the_road",
        "suspension_within_travel",
    ] {
        assert_eq!(d[key], true, "{key}");
    }
    assert_eq!(d["speeds"].as_array().unwrap().len(), 50);
    // Thresholds are options: a stricter limit makes the same bump fail.
    let mut strict = pass.to_vec();
    strict.extend(["--discomfort-limit", "0.2g"]);
    assert_eq!(output(&strict).0, Some(1));
}

#[test]
fn check_reports_lift_off_below_the_legal_speed() {
    let (code, stdout, _) = output(&[
        "check",
        "--length",
        "0.6",
        "--height",
        "0.07",
        "--design-speed",
        "20",
        "--legal-speed",
        "50",
        "--vehicles",
        "D",
        "--speed-step",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(1));
    let v: Value = serde_json::from_str(&stdout).unwrap();
    let d = &v["vehicles"][0];
    assert_eq!(d["wheels_stay_on_the_road"], false);
    let from = d["lift_off_from_kmh"].as_f64().unwrap();
    assert!(from <= 50.0 && from % 5.0 == 0.0, "{from}");
    // The library agrees at that speed.
    assert!(
        library("D", 0.6, 0.07, from, TyreContact::Linear)
            .safety
            .any_airborne()
    );
}

#[test]
fn bad_check_input_is_one_line_naming_the_option_and_exit_status_2() {
    let base = ["check", "--length", "4", "--height", "0.06"];
    for (extra, fragments) in [
        (
            vec!["--design-speed", "0"],
            vec!["design-speed", "greater than 0"],
        ),
        (
            vec!["--design-speed", "fast"],
            vec!["design-speed", "not a speed"],
        ),
        (
            vec!["--design-speed", "30", "--legal-speed", "20"],
            vec!["legal-speed", "at least 30"],
        ),
        (
            vec!["--design-speed", "30", "--speed-step", "0"],
            vec!["speed-step"],
        ),
        (
            vec!["--design-speed", "30", "--discomfort-limit", "-1"],
            vec!["discomfort-limit", "greater than 0"],
        ),
        (
            vec!["--design-speed", "30", "--discomfort-limit", "2km"],
            vec!["discomfort-limit", "not an acceleration"],
        ),
        (
            vec!["--design-speed", "30", "--vehicles", "A,X"],
            vec!["vehicle", "X"],
        ),
    ] {
        let mut args = base.to_vec();
        args.extend(extra.iter().copied());
        let (code, stdout, stderr) = output(&args);
        assert_eq!(code, Some(2), "{args:?}: {stderr}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(!stderr.contains("panicked"));
        for f in fragments {
            assert!(stderr.contains(f), "{args:?}: `{f}` missing from {stderr}");
        }
    }
    let (code, _, stderr) = output(&[
        "check",
        "--length",
        "4",
        "--height",
        "3",
        "--design-speed",
        "30",
    ]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("height"), "{stderr}");
    // --design-speed is required.
    assert_eq!(
        output(&["check", "--length", "4", "--height", "0.06"]).0,
        Some(2)
    );
}

#[test]
fn help_describes_the_new_options() {
    let top = stdout_of(&["--help"]);
    assert!(top.contains("check"), "{top}");
    let run = stdout_of(&["run", "--help"]);
    assert!(run.contains("--tyre-contact"), "{run}");
    let check = stdout_of(&["check", "--help"]);
    for flag in [
        "--length",
        "--height",
        "--design-speed",
        "--legal-speed",
        "--vehicles",
        "--discomfort-limit",
        "--speed-step",
        "--tyre-contact",
        "--format",
    ] {
        assert!(check.contains(flag), "{flag}: {check}");
    }
}

/// `check` and `design` read their criteria through one definition: the same options with the
/// same words, and `check` takes `design`'s two rules (`--safe-up-to`, `--legal-reaction`).
#[test]
fn check_takes_designs_criteria_options_and_reports_them() {
    let base = [
        "check",
        "--length",
        "0.6",
        "--height",
        "0.07",
        "--design-speed",
        "10",
        "--legal-speed",
        "50",
        "--vehicles",
        "D",
        "--speed-step",
        "5",
        "--format",
        "json",
    ];
    let default: Value = serde_json::from_str(&output(&base).1).unwrap();
    assert_eq!(default["safety_speed"], "legal");
    assert_eq!(default["legal_reaction"], Value::Null);
    let from = default["vehicles"][0]["lift_off_from_kmh"]
        .as_f64()
        .unwrap();
    assert!(
        from > 10.0,
        "lift-off from {from} km/h, above the design speed"
    );

    // Safe up to the design speed: the lift-off above it no longer fails the check.
    let mut args = base.to_vec();
    args.extend(["--safe-up-to", "design"]);
    let design: Value = serde_json::from_str(&output(&args).1).unwrap();
    assert_eq!(design["safety_speed"], "design");
    assert_eq!(design["vehicles"][0]["wheels_stay_on_the_road"], true);
    assert_eq!(design["vehicles"][0]["lift_off_from_kmh"], Value::Null);

    // The legal speed judged by the ISO reaction: the verdict follows the MTVV's band.
    let mut args = base.to_vec();
    args.extend(["--legal-reaction", "extremely-uncomfortable"]);
    let reaction: Value = serde_json::from_str(&output(&args).1).unwrap();
    assert_eq!(reaction["legal_reaction"], "extremely_uncomfortable");
    let mtvv = reaction["vehicles"][0]["at_legal_speed"]["mtvv_mps2"]
        .as_f64()
        .unwrap();
    assert_eq!(
        reaction["vehicles"][0]["unpleasant_at_legal_speed"],
        mtvv > 2.0,
        "MTVV {mtvv} m/s² against the 2 m/s² of extremely uncomfortable"
    );
    // The table says the rule it applied.
    let mut args = base[..base.len() - 2].to_vec();
    args.extend([
        "--legal-reaction",
        "uncomfortable",
        "--safe-up-to",
        "design",
    ]);
    let table = output(&args).1;
    assert!(
        table.contains("reaction at least \"uncomfortable\""),
        "{table}"
    );
    assert!(
        table.contains("wheels on the road up to 10 km/h"),
        "{table}"
    );

    let mut args = base.to_vec();
    args.extend(["--legal-reaction", "grumpy"]);
    let (code, _, stderr) = output(&args);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("legal-reaction"), "{stderr}");

    // One definition: both commands' help describe the criteria options in the same words.
    let option_text = |help: &str, flag: &str| -> String {
        let start = help
            .find(&format!("      {flag}"))
            .unwrap_or_else(|| panic!("{flag}"));
        help[start..].lines().take(3).collect::<Vec<_>>().join("\n")
    };
    let check = stdout_of(&["check", "--help"]);
    let design = stdout_of(&["design", "--help"]);
    for flag in [
        "--design-speed",
        "--legal-speed",
        "--discomfort-limit",
        "--legal-reaction",
        "--safe-up-to",
        "--speed-step",
    ] {
        assert_eq!(
            option_text(&check, flag),
            option_text(&design, flag),
            "{flag}"
        );
    }
}
