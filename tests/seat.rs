//! Seat cushions under the full vehicle's occupant points: read from a vehicle file, refused
//! with the field and its range named when a value is out of bounds or one of the three is
//! missing, and in the run's JSON and table; the body's acceleration at the point stays what it
//! was without the cushion, and a soft suspension seat passes less of a short bump's jolt.

mod common;

use common::{bumpsim, json_of};
use serde_json::Value;

/// The city bus's file with a suspension seat (60 kg, 1.5 Hz, damping ratio 0.3) under its
/// driver, written into a fresh directory.
fn bus_with_seat(extra: &str) -> (tempfile::TempDir, String) {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/vehicles/city-bus.toml"),
    )
    .unwrap();
    let driver = "name = \"driver\"\n";
    assert!(text.contains(driver));
    let seated = text.replacen(driver, &format!("{driver}{extra}"), 1);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bus-seat.toml");
    std::fs::write(&path, seated).unwrap();
    let path = path.to_str().unwrap().to_string();
    (dir, path)
}

const SUSPENSION_SEAT: &str = "seat_mass_kg = 60\nseat_stiffness_n_per_m = 5330\n\
                               seat_damping_n_s_per_m = 340\n";

fn run(vehicle: &str) -> Value {
    json_of(&[
        "run",
        "--model",
        "full",
        "--vehicle",
        vehicle,
        "--bump",
        "paper-10x90",
        "--speed",
        "25",
        "--format",
        "json",
    ])
}

fn occupant<'a>(report: &'a Value, name: &str) -> &'a Value {
    report["occupants"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["name"] == name)
        .unwrap()
}

#[test]
fn a_suspension_seat_is_read_reported_and_filters_the_jolt_the_body_point_feels() {
    let (_dir, path) = bus_with_seat(SUSPENSION_SEAT);
    let seated = run(&path);
    let plain = run("city-bus");
    let (s, p) = (occupant(&seated, "driver"), occupant(&plain, "driver"));
    let cushion = &s["seat_cushion"];
    assert_eq!(cushion["mass_kg"], 60.0);
    let f = cushion["natural_frequency_hz"].as_f64().unwrap();
    let zeta = cushion["damping_ratio"].as_f64().unwrap();
    assert!((f - 1.5).abs() < 0.01, "{f} Hz");
    assert!((zeta - 0.3).abs() < 0.01, "{zeta}");
    // The body at the point moves as without the cushion (the occupant does not act back).
    assert_eq!(
        s["point_max_abs_acceleration_mps2"],
        p["max_abs_acceleration_mps2"]
    );
    assert_eq!(
        p["point_max_abs_acceleration_mps2"],
        p["max_abs_acceleration_mps2"]
    );
    assert!(p["seat_cushion"].is_null());
    // A 1.5 Hz seat under the jolt of the 10 × 90 cm module: less peak acceleration, less MTVV.
    let (seat_peak, point_peak) = (
        s["max_abs_acceleration_mps2"].as_f64().unwrap(),
        p["max_abs_acceleration_mps2"].as_f64().unwrap(),
    );
    assert!(
        seat_peak < 0.9 * point_peak,
        "{seat_peak} against {point_peak}"
    );
    let (seat_mtvv, point_mtvv) = (
        s["comfort"]["mtvv"]["value"].as_f64().unwrap(),
        p["comfort"]["mtvv"]["value"].as_f64().unwrap(),
    );
    assert!(seat_mtvv < point_mtvv, "{seat_mtvv} against {point_mtvv}");
    // The other points have no cushion and are unchanged.
    assert_eq!(
        occupant(&seated, "rear bench")["comfort"],
        occupant(&plain, "rear bench")["comfort"]
    );
    // The table says which point sits on a cushion.
    let output = bumpsim()
        .args([
            "run",
            "--model",
            "full",
            "--vehicle",
            &path,
            "--bump",
            "paper-10x90",
            "--speed",
            "25",
        ])
        .output()
        .unwrap();
    let table = String::from_utf8_lossy(&output.stdout);
    assert!(
        table.contains("on its seat cushion (1.5 Hz, damping ratio 0.30)"),
        "{table}"
    );
}

#[test]
fn a_seat_cushion_out_of_range_or_incomplete_is_refused_naming_the_field() {
    for (extra, expected) in [
        (
            "seat_mass_kg = 60\nseat_stiffness_n_per_m = 5330\n",
            &["seat_mass_kg", "all three"][..],
        ),
        (
            "seat_mass_kg = 5\nseat_stiffness_n_per_m = 5330\nseat_damping_n_s_per_m = 340\n",
            &["seat_mass_kg", "10", "200 kg"][..],
        ),
        (
            "seat_mass_kg = 60\nseat_stiffness_n_per_m = 5e7\nseat_damping_n_s_per_m = 340\n",
            &["seat_stiffness_n_per_m", "1000", "1000000 N/m"][..],
        ),
        (
            "seat_mass_kg = 60\nseat_stiffness_n_per_m = 5330\nseat_damping_n_s_per_m = -1\n",
            &["seat_damping_n_s_per_m", "0", "20000"][..],
        ),
    ] {
        let (_dir, path) = bus_with_seat(extra);
        let output = bumpsim()
            .args(["run", "--model", "full", "--vehicle", &path])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{extra}: accepted");
        assert!(output.stdout.is_empty(), "{extra}");
        for needle in expected {
            assert!(stderr.contains(needle), "{extra}: {stderr} lacks {needle}");
        }
    }
}
