//! The command line's bump options: shapes, presets, profiles from files, tyre enveloping and
//! their reports.

use bumpsim::{EnvelopedProfile, ProfileMode, bumps, presets};
use serde_json::Value;

mod common;
use common::{assert_rejected, json_of, stdout_of};

#[test]
fn json_reports_each_shape_and_all_its_dimensions() {
    let v = json_of(&[
        "run",
        "--shape",
        "flat-top",
        "--height",
        "8cm",
        "--ramp-length",
        "1.2",
        "--plateau-length",
        "3",
        "--ramp-shape",
        "circular",
        "--format",
        "json",
    ]);
    let b = &v["bump"];
    assert_eq!(b["shape"], "flat-top");
    assert_eq!(b["height_m"], 0.08);
    assert_eq!(b["ramp_length_m"], 1.2);
    assert_eq!(b["plateau_length_m"], 3.0);
    assert_eq!(b["ramp_shape"], "circular");
    assert_eq!(b["length_m"], 5.4);
    assert!(b["area_m2"].as_f64().unwrap() > 0.08 * 3.0);
    assert!(b["max_slope"].as_f64().unwrap() > 0.08 / 1.2);
    assert_eq!(b["enveloping"], false);
    assert_eq!(b["preset"], Value::Null);

    for (shape, area) in [("parabolic", 2.0 / 3.0 * 0.24), ("cosine", 0.12)] {
        let v = json_of(&["run", "--shape", shape, "--format", "json"]);
        assert_eq!(v["bump"]["shape"], shape);
        assert_eq!(v["bump"]["length_m"], 4.0);
        assert_eq!(v["bump"]["height_m"], 0.06);
        assert!((v["bump"]["area_m2"].as_f64().unwrap() - area).abs() < 1e-15);
        assert!(v["paper_table2"].is_null(), "not the paper's bump");
    }
    // Defaults of the flat-top: the Spanish raised crossing for 50 km/h.
    let v = json_of(&["run", "--shape", "flat-top", "--format", "json"]);
    assert_eq!(v["bump"]["height_m"], 0.1);
    assert_eq!(v["bump"]["ramp_length_m"], 2.5);
    assert_eq!(v["bump"]["plateau_length_m"], 4.0);
    assert_eq!(v["bump"]["ramp_shape"], "straight");
}

#[test]
fn a_preset_by_name_equals_its_dimensions_given_by_hand() {
    let preset = json_of(&["run", "--bump", "es-crossing-40", "--format", "json"]);
    assert_eq!(preset["bump"]["preset"], "es-crossing-40");
    let by_hand = json_of(&[
        "run",
        "--shape",
        "flat-top",
        "--height",
        "0.1",
        "--ramp-length",
        "1.5",
        "--plateau-length",
        "4",
        "--format",
        "json",
    ]);
    assert_eq!(preset["peaks"], by_hand["peaks"]);
    let paper = json_of(&["run", "--bump", "paper-4m-6cm", "--format", "json"]);
    let default = json_of(&["run", "--format", "json"]);
    assert_eq!(paper["peaks"], default["peaks"]);
    assert_eq!(paper["paper_table2"], default["paper_table2"]);
    let compare = json_of(&["compare", "--bump", "watts-75", "--format", "json"]);
    assert_eq!(compare.as_array().unwrap().len(), 4);
    assert_eq!(compare[0]["bump"]["preset"], "watts-75");
    assert_eq!(compare[0]["bump"]["length_m"], 3.7);
}

#[test]
fn a_profile_file_is_simulated_and_reported_point_by_point() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hump.csv");
    std::fs::write(&path, "x_m,height_m\n0,0\n0.3,0.05\n0.6,0\n").unwrap();
    let p = path.to_str().unwrap();
    let v = json_of(&["run", "--profile-file", p, "--format", "json"]);
    assert_eq!(v["bump"]["shape"], "profile");
    assert_eq!(v["bump"]["source"], p);
    assert_eq!(v["bump"]["points_m"][1][1], 0.05);
    assert_eq!(v["bump"]["length_m"], 0.6);
    assert_eq!(v["bump"]["height_m"], 0.05);
    let explicit = json_of(&[
        "run",
        "--shape",
        "profile",
        "--profile-file",
        p,
        "--format",
        "json",
    ]);
    assert_eq!(explicit["peaks"], v["peaks"]);
    let table = stdout_of(&["run", "--profile-file", p]);
    assert!(
        table.contains("profile") && table.contains("3 points"),
        "{table}"
    );

    std::fs::write(&path, "0,0\n0.3,0.05\n0.2,0\n").unwrap();
    assert_rejected(&["run", "--profile-file", p], &["hump.csv:3:", "increase"]);
    std::fs::write(&path, "0,0\n0.3,zero\n0.6,0\n").unwrap();
    assert_rejected(
        &["run", "--profile-file", p],
        &["hump.csv:2:", "not a number"],
    );
    assert_rejected(
        &["run", "--profile-file", "no-such.csv"],
        &["no-such.csv", "cannot read"],
    );
}

#[test]
fn enveloping_feeds_the_effective_profile_to_the_model_and_the_csv() {
    let args = [
        "run",
        "--vehicle",
        "D",
        "--bump",
        "paper-10x90",
        "--speed",
        "30",
        "--format",
        "csv",
    ];
    let raw = stdout_of(&args);
    let mut with_tyre = args.to_vec();
    with_tyre.push("--enveloping");
    let enveloped = stdout_of(&with_tyre);
    let column = |text: &str, c: usize| -> Vec<f64> {
        text.lines()
            .skip(1)
            .map(|l| l.split(',').nth(c).unwrap().parse().unwrap())
            .collect()
    };
    let (t, front) = (column(&enveloped, 0), column(&enveloped, 5));
    let vehicle = presets::vehicle("D").unwrap();
    let profile = EnvelopedProfile::new(
        bumps::bump_preset("paper-10x90")
            .unwrap()
            .bump
            .profile(ProfileMode::Exact)
            .unwrap(),
        vehicle.tyre_radius_m,
    )
    .unwrap();
    let v = 30.0 / 3.6;
    for (t, z) in t.iter().zip(&front) {
        assert_eq!(*z, bumpsim::RoadProfile::height_m(&profile, v * t - 1.0));
    }
    // The tyre meets the module earlier and leaves it later than a point would.
    let touched = |values: &[f64]| values.iter().filter(|&&z| z > 0.0).count();
    assert!(touched(&front) > touched(&column(&raw, 5)));
    let json_args: Vec<&str> = with_tyre
        .iter()
        .map(|&a| if a == "csv" { "json" } else { a })
        .collect();
    let v = json_of(&json_args);
    assert_eq!(v["bump"]["enveloping"], true);
    assert_eq!(v["bump"]["tyre_radius_m"], 0.3);
    assert_eq!(v["vehicle"]["tyre_radius_m"], 0.3);
    let table = stdout_of(&["run", "--enveloping"]);
    assert!(table.contains("tyre enveloping (r 0.3 m)"), "{table}");
    assert!(
        !table.contains("2.049"),
        "an enveloping tyre is not the paper's scenario"
    );
    let bigger = json_of(&[
        "run",
        "--enveloping",
        "--set",
        "tyre_radius_m=0.35",
        "--format",
        "json",
    ]);
    assert_eq!(bigger["bump"]["tyre_radius_m"], 0.35);
}

#[test]
fn bad_bump_options_are_one_line_naming_the_field() {
    assert_rejected(
        &["run", "--bump", "watts-100", "--height", "5cm"],
        &["bump", "drop --height"],
    );
    assert_rejected(&["run", "--bump", "watts-50"], &["bump", "watts-75"]);
    assert_rejected(
        &["run", "--shape", "flat-top", "--length", "4"],
        &["length", "does not apply to a flat-top", "--ramp-length"],
    );
    assert_rejected(
        &["run", "--ramp-length", "1"],
        &["ramp length", "does not apply to a circular"],
    );
    assert_rejected(
        &[
            "run",
            "--shape",
            "flat-top",
            "--height",
            "0.2",
            "--ramp-length",
            "0.1",
        ],
        &["height", "ramp length"],
    );
    assert_rejected(
        &["run", "--shape", "flat-top", "--plateau-length", "-1"],
        &["plateau length", "from 0 m to 200 m"],
    );
    assert_rejected(
        &["run", "--shape", "cosine", "--height", "3", "--length", "4"],
        &["height", "length/2"],
    );
    assert_rejected(
        &["run", "--shape", "parabolic", "--profile", "paper"],
        &["profile", "circular"],
    );
    assert_rejected(
        &["run", "--shape", "profile"],
        &["profile file", "--profile-file"],
    );
    assert_rejected(
        &["run", "--shape", "cosine", "--profile-file", "x.csv"],
        &["profile file", "does not apply to a cosine"],
    );
    assert_rejected(
        &["run", "--enveloping", "--set", "tyre_radius_m=2"],
        &["tyre_radius_m", "from 0.1 m to 1 m"],
    );
    assert_rejected(
        &["run", "--set", "tyre_radius_m=0"],
        &["tyre_radius_m", "from 0.1 m to 1 m"],
    );
}

#[test]
fn bumps_lists_every_preset_and_shape() {
    let text = stdout_of(&["bumps"]);
    for name in bumps::builtin_names() {
        assert!(text.contains(name), "{name}: {text}");
    }
    for flag in [
        "--length",
        "--ramp-length",
        "--plateau-length",
        "--ramp-shape",
        "--profile-file",
    ] {
        assert!(text.contains(flag), "{flag}");
    }
    let v = json_of(&["bumps", "--format", "json"]);
    assert_eq!(
        v["presets"].as_array().unwrap().len(),
        bumps::BUILTIN_BUMPS.len()
    );
    assert_eq!(v["presets"][0]["bump"]["shape"], "circular");
    assert!(
        v["presets"][4]["source"]
            .as_str()
            .unwrap()
            .contains("FOM/3053/2008")
    );
    let flat_top = &v["shapes"][3];
    assert_eq!(flat_top["name"], "flat-top");
    assert_eq!(flat_top["inputs"][1]["key"], "ramp_length_m");
    assert_eq!(flat_top["inputs"][1]["default"], 2.5);
    assert_eq!(flat_top["inputs"][3]["options"][1], "circular");
    let help = stdout_of(&["run", "--help"]);
    for flag in [
        "--bump",
        "--shape",
        "--ramp-length",
        "--plateau-length",
        "--ramp-shape",
        "--profile-file",
        "--enveloping",
    ] {
        assert!(help.contains(flag), "{flag}");
    }
}
