//! The second validation set: cases from the literature beyond the paper, run through
//! `validate --cases` as a user's own file would be. The agreement is what the docs report
//! (docs/model-and-validation.md, "A second validation set"); a change of model that moves it
//! fails here first.

mod common;

use common::json_of;

const CRR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/presets/validation/literature-crr-sinusoidal.toml"
);

#[test]
fn the_brrc_sinusoidal_hump_is_felt_at_about_half_the_published_level() {
    for (vehicle, low, high) in [("C", -0.60, -0.45), ("D", -0.65, -0.55)] {
        let report = json_of(&[
            "validate",
            "--cases",
            CRR,
            "--vehicle",
            vehicle,
            "--format",
            "json",
        ]);
        let row = &report["rows"][0];
        let simulated = row["simulated_mps2"]
            .as_f64()
            .unwrap_or_else(|| panic!("{row}"));
        let measured = row["measured_mps2"].as_f64().unwrap();
        assert_eq!(measured, 4.905);
        let error = (simulated - measured) / measured;
        assert!((low..high).contains(&error), "{vehicle}: {error}");
    }
}

#[test]
fn the_model_reaches_the_brrc_discomfort_limit_only_near_twice_its_v85() {
    // Where the centre-of-gravity peak reaches 0.5 g over the 12 cm × 4.8 m sinusoid.
    // `check` exits with 1 (the hump is not unpleasant enough at 30 km/h's legal speed); its
    // report is printed all the same.
    let output = common::bumpsim()
        .args([
            "check",
            "--shape",
            "cosine",
            "--length",
            "4.8",
            "--height",
            "0.12",
            "--design-speed",
            "30",
            "--legal-speed",
            "90",
            "--vehicles",
            "C",
            "--format",
            "json",
        ])
        .output()
        .unwrap();
    assert_ne!(output.status.code(), Some(2));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let from = report["vehicles"][0]["discomfort_from_kmh"]
        .as_f64()
        .unwrap();
    assert!((55.0..=70.0).contains(&from), "{from}");
}
