//! `bumpsim design --model full`: over a full-width bump the full vehicle finds the half-car's
//! designs; over a cushion the width is searched like any dimension, the wheels that straddle it
//! follow from the track widths, and every verdict is the one `check --model full` gives at the
//! dimensions found.

mod common;

use common::{assert_rejected, bumpsim, verdict_json};
use serde_json::Value;

/// The JSON a `design` or `check` prints, whatever its verdict (exit status 0 or 1).
fn json(args: &[&str]) -> Value {
    verdict_json(args).0
}

fn with<'a>(base: &[&'a str], more: &[&'a str]) -> Vec<&'a str> {
    base.iter().chain(more).copied().collect()
}

#[test]
fn over_a_full_width_bump_the_full_vehicle_finds_the_half_cars_designs() {
    let base = [
        "design",
        "--height",
        "0.06:0.10:0.02",
        "--ramp-length",
        "1:3:1",
        "--plateau-length",
        "4",
        "--design-speed",
        "30",
        "--vehicles",
        "C,D",
        "--speed-step",
        "5",
        "--format",
        "json",
    ];
    let half = json(&base);
    let full = json(&with(&base, &["--model", "full"]));
    assert!(
        half.get("model").is_none(),
        "the half-car's report is unchanged"
    );
    assert_eq!(full["model"], "full");
    assert_eq!(full["lateral"]["width"], "full-width");
    assert!(half["recommended"].is_u64(), "{}", half["reason"]);
    assert_eq!(full["recommended"], half["recommended"]);
    let (h, f) = (
        half["designs"].as_array().unwrap(),
        full["designs"].as_array().unwrap(),
    );
    assert_eq!(h.len(), 9);
    assert_eq!(h.len(), f.len());
    for (h, f) in h.iter().zip(f) {
        for key in ["values", "feasible", "pareto"] {
            assert_eq!(h[key], f[key], "{key} of {}", h["values"]);
        }
        for key in ["comfort", "grip", "effect"] {
            let (a, b) = (
                h["margins"][key].as_f64().unwrap(),
                f["margins"][key].as_f64().unwrap(),
            );
            assert!((a - b).abs() < 1e-6, "{key} margin {a} against {b}");
        }
        for (hv, fv) in h["vehicles"]
            .as_array()
            .unwrap()
            .iter()
            .zip(f["vehicles"].as_array().unwrap())
        {
            assert_eq!(hv["fails"], fv["fails"]);
            assert!(hv.get("wheels").is_none());
            // Every wheel meets a full-width bump at its crest.
            for w in fv["wheels"].as_array().unwrap() {
                assert_eq!(w["bump_height_m"], f["bump"]["height_m"]);
            }
        }
    }
}

const CUSHION: &[&str] = &[
    "design",
    "--model",
    "full",
    "--height",
    "0.075",
    "--ramp-length",
    "1.2",
    "--plateau-length",
    "2.5",
    "--cushion-width",
    "1.2:2.0:0.2",
    "--design-speed",
    "30",
    "--vehicles",
    "C",
    "--through",
    "city-bus@25",
    "--speed-step",
    "5",
];

/// Where a wheel's track line meets a cushion `width` wide with side ramps 1:`ratio` and a
/// crest `height` high, from the geometry alone: the height under it, 0 when it misses.
fn height_under(y: f64, width: f64, ratio: f64, height: f64) -> f64 {
    let outside = y.abs() - width / 2.0;
    if outside <= 0.0 {
        height
    } else {
        (height - outside / ratio).clamp(0.0, height)
    }
}

#[test]
fn a_cushion_for_a_bus_and_a_car_lets_the_bus_straddle_and_agrees_with_check() {
    let report = json(&with(CUSHION, &["--format", "json"]));
    let best = report["recommended"].as_u64().expect("a feasible design") as usize;
    let design = &report["designs"][best];
    let width = design["lateral"]["plateau_width_m"].as_f64().unwrap();
    let ratio = design["lateral"]["side_ramp_ratio"].as_f64().unwrap();
    assert_eq!(design["values"][0].as_f64().unwrap(), width);
    let bus = bumpsim::presets::vehicle("city-bus").unwrap();
    let car = bumpsim::presets::vehicle("C").unwrap();
    // The geometry: the bus's front track (2.1 m) clears the cushion's base, its rear twin
    // wheels (1.8 m) ride its side ramps, every wheel of the car rides it.
    let base = width + 2.0 * ratio * 0.075;
    assert!(
        bus.front.track_width_m > base,
        "{width} m: the bus cannot straddle"
    );
    for (vehicle, result) in [
        (&car, &design["vehicles"][0]),
        (&bus, &design["vehicles"][1]),
    ] {
        assert_eq!(result["vehicle"], vehicle.name.as_str());
        let wheels = result["wheels"].as_array().unwrap();
        let tracks = [
            vehicle.front.track_width_m,
            vehicle.front.track_width_m,
            vehicle.rear.track_width_m,
            vehicle.rear.track_width_m,
        ];
        for (w, track) in wheels.iter().zip(tracks) {
            let y = w["lateral_position_m"].as_f64().unwrap();
            assert!((y.abs() - track / 2.0).abs() < 1e-12);
            let expected = height_under(y, width, ratio, 0.075);
            let got = w["bump_height_m"].as_f64().unwrap();
            assert!((got - expected).abs() < 1e-12, "{w}: {expected}");
        }
    }
    let bus_wheels = design["vehicles"][1]["wheels"].as_array().unwrap();
    assert_eq!(bus_wheels[0]["bump_height_m"], 0.0);
    assert_eq!(bus_wheels[1]["bump_height_m"], 0.0);
    assert!(
        design["vehicles"][0]["wheels"]
            .as_array()
            .unwrap()
            .iter()
            .all(|w| w["bump_height_m"].as_f64().unwrap() > 0.0)
    );
    assert!(
        report["reason"]
            .as_str()
            .unwrap()
            .contains("straddling the cushion: city-bus FL/FR"),
        "{}",
        report["reason"]
    );

    // Every design's verdicts are `check --model full`'s at its dimensions, criterion by
    // criterion and wheel by wheel: the car calmed at 30 km/h (legal 50), the bus through at
    // 25 km/h.
    for d in report["designs"].as_array().unwrap() {
        let width = d["values"][0].as_f64().unwrap().to_string();
        for (member, speed, legal_rule) in [(0, "30", true), (1, "25", false)] {
            let result = &d["vehicles"][member];
            let name = result["vehicle"].as_str().unwrap();
            let check = json(&[
                "check",
                "--model",
                "full",
                "--shape",
                "flat-top",
                "--height",
                "0.075",
                "--ramp-length",
                "1.2",
                "--plateau-length",
                "2.5",
                "--cushion-width",
                &width,
                "--design-speed",
                speed,
                "--legal-speed",
                "50",
                "--vehicles",
                name,
                "--speed-step",
                "5",
                "--legal-reaction",
                "uncomfortable",
                "--safe-up-to",
                "design",
                "--format",
                "json",
            ]);
            let c = &check["vehicles"][0];
            let fails: Vec<&str> = result["fails"]
                .as_array()
                .unwrap()
                .iter()
                .map(|f| f.as_str().unwrap())
                .collect();
            let verdicts = [
                ("comfort", "comfortable_at_design_speed"),
                ("wheels-on-road", "wheels_stay_on_the_road"),
                ("within-travel", "suspension_within_travel"),
            ];
            for (criterion, key) in verdicts {
                assert_eq!(
                    !fails.contains(&criterion),
                    c[key].as_bool().unwrap(),
                    "{name} over {width} m: {criterion}"
                );
            }
            if legal_rule {
                assert_eq!(
                    !fails.contains(&"effect"),
                    c["unpleasant_at_legal_speed"].as_bool().unwrap()
                );
                assert_eq!(fails.is_empty(), c["pass"].as_bool().unwrap());
            }
            assert_eq!(
                result["peak_at_comfort_speed_mps2"],
                c["at_design_speed"]["peak_vertical_acceleration_mps2"]
            );
            for (w, cw) in result["wheels"]
                .as_array()
                .unwrap()
                .iter()
                .zip(c["wheels"].as_array().unwrap())
            {
                assert_eq!(w["wheel"], cw["wheel"]);
                assert_eq!(w["lift_off_from_kmh"], cw["lift_off_from_kmh"]);
                assert_eq!(w["stop_strike_from_kmh"], cw["stop_strike_from_kmh"]);
            }
        }
    }
}

#[test]
fn straddling_is_a_criterion_the_wider_cushions_fail_wheel_by_wheel() {
    let report = json(&with(
        CUSHION,
        &["--straddle", "city-bus", "--format", "json"],
    ));
    assert_eq!(report["fleet"][1]["straddle"], true);
    assert!(report["fleet"][0].get("straddle").is_none());
    for d in report["designs"].as_array().unwrap() {
        let width = d["values"][0].as_f64().unwrap();
        let bus = &d["vehicles"][1];
        let front_misses = bus["wheels"].as_array().unwrap()[..2]
            .iter()
            .all(|w| w["bump_height_m"] == 0.0);
        // 2.1 m of front track clears a base of width + 2 × 4 × 0.075 m below 2.1 m.
        assert_eq!(front_misses, width + 0.6 < 2.1, "{width}");
        let fails_straddle = bus["fails"]
            .as_array()
            .unwrap()
            .iter()
            .any(|f| f == "straddle");
        assert_eq!(fails_straddle, !front_misses, "{width}");
    }
    let table = String::from_utf8(
        bumpsim()
            .args(with(CUSHION, &["--straddle", "city-bus", "--top", "0"]))
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    assert!(
        table.contains("city-bus (through at 25 km/h, straddling)"),
        "{table}"
    );
    assert!(table.contains("wheels: bump met FL –, FR –"), "{table}");
    let csv = String::from_utf8(
        bumpsim()
            .args(with(
                CUSHION,
                &["--straddle", "city-bus", "--format", "csv"],
            ))
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .ends_with(",fails,model,wheel_fails,straddling")
    );
    // The widest cushion: the bus's front wheels meet it.
    let widest = lines.last().unwrap();
    assert!(widest.starts_with("2,false,"), "{widest}");
    assert!(
        widest.contains("city-bus:front-left:straddle;city-bus:front-right:straddle"),
        "{widest}"
    );
}

#[test]
fn a_side_ramp_can_be_searched_and_bad_layouts_are_refused_by_name() {
    let report = json(&[
        "design",
        "--model",
        "full",
        "--height",
        "0.075",
        "--ramp-length",
        "1.2",
        "--plateau-length",
        "2.5",
        "--cushion-width",
        "1.4",
        "--side-ramp",
        "4:8:2",
        "--design-speed",
        "30",
        "--vehicles",
        "C",
        "--speed-step",
        "10",
        "--format",
        "json",
    ]);
    assert_eq!(report["free"][0]["key"], "side_ramp_ratio");
    let ratios: Vec<f64> = report["designs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["lateral"]["side_ramp_ratio"].as_f64().unwrap())
        .collect();
    assert_eq!(ratios, [4.0, 6.0, 8.0]);
    let base = [
        "design",
        "--height",
        "0.075",
        "--ramp-length",
        "1:1.2:0.2",
        "--plateau-length",
        "2.5",
        "--design-speed",
        "30",
        "--vehicles",
        "C",
    ];
    assert_rejected(
        &with(&base, &["--cushion-width", "1.2:2:0.2"]),
        &["--cushion-width needs the full vehicle", "--model full"],
    );
    assert_rejected(
        &with(
            &base,
            &["--model", "full", "--cushion-width", "0.05:1:0.05"],
        ),
        &["plateau width", "0.1"],
    );
    assert_rejected(
        &with(
            &base,
            &[
                "--model",
                "full",
                "--cushion-width",
                "1.4",
                "--side-ramp",
                "0.5:2:0.5",
            ],
        ),
        &["side ramp", "1:1 to 1:100"],
    );
    assert_rejected(
        &with(&base, &["--model", "full", "--side-ramp", "1:4"]),
        &["side ramp", "--cushion-width"],
    );
    assert_rejected(
        &with(&base, &["--model", "full", "--straddle", "C"]),
        &["straddle", "speed cushion"],
    );
    assert_rejected(
        &with(
            &base,
            &[
                "--model",
                "full",
                "--cushion-width",
                "1.4",
                "--straddle",
                "bus",
            ],
        ),
        &["straddle", "`bus` is not a vehicle of the fleet", "C"],
    );
    assert_rejected(
        &with(
            &base,
            &[
                "--model",
                "full",
                "--cushion-width",
                "1.4",
                "--one-sided",
                "left",
            ],
        ),
        &["one-sided", "not both"],
    );
}
