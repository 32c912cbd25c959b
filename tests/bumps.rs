//! Bump presets, bump files and CSV profiles: what the files hold, and every way they can be
//! wrong; and bumps of every shape through the simulator.

use std::path::Path;

use bumpsim::bumps::{self, BUILTIN_BUMPS};
use bumpsim::{Bump, ProfileMode, RampShape, Scenario, Shape, presets, simulate};

fn preset(name: &str) -> Bump {
    bumps::bump_preset(name).unwrap().bump
}

#[test]
fn the_presets_hold_the_numbers_of_their_sources() {
    let circular = |l, h| Bump::Circular {
        length_m: l,
        height_m: h,
    };
    let crossing = |ramp| Bump::FlatTop {
        height_m: 0.10,
        ramp_length_m: ramp,
        plateau_length_m: 4.0,
        ramp_shape: RampShape::Straight,
    };
    // The cushions' profiles along the road, their on/off ramps 1:8; their widths are checked
    // in src/bumps.rs.
    let cushion = |h, ramp, plateau| Bump::FlatTop {
        height_m: h,
        ramp_length_m: ramp,
        plateau_length_m: plateau,
        ramp_shape: RampShape::Straight,
    };
    let expected = [
        ("paper-4m-6cm", circular(4.0, 0.06)),
        ("paper-10x90", circular(0.9, 0.10)),
        ("paper-5x60", circular(0.6, 0.05)),
        ("paper-7x60", circular(0.6, 0.07)),
        ("es-crossing-30", crossing(1.0)),
        ("es-crossing-40", crossing(1.5)),
        ("es-crossing-50", crossing(2.5)),
        ("watts-75", circular(3.7, 0.075)),
        ("watts-100", circular(3.7, 0.100)),
        (
            "us-hump-12ft",
            Bump::Parabolic {
                length_m: 12.0 * 0.3048,
                height_m: 3.0 * 0.0254,
            },
        ),
        (
            "seminole-flat-top",
            Bump::FlatTop {
                height_m: 3.0 * 0.0254,
                ramp_length_m: 3.7 / 2.0,
                plateau_length_m: 3.0,
                ramp_shape: RampShape::Circular,
            },
        ),
        ("flat-top-75mm", cushion(0.075, 0.6, 2.5)),
        ("pr32-bus-cushion", cushion(0.075, 0.6, 2.5)),
        ("berlin-cushion", cushion(0.065, 0.52, 1.96)),
        ("uk-cushion-1900", cushion(0.075, 0.6, 2.5)),
    ];
    assert_eq!(expected.len(), BUILTIN_BUMPS.len());
    for (name, bump) in expected {
        let got = preset(name);
        assert_eq!(got.shape(), bump.shape(), "{name}");
        for input in got.shape().inputs() {
            match (got.input(input.key), bump.input(input.key)) {
                (Some(bumpsim::InputValue::Length(a)), Some(bumpsim::InputValue::Length(b))) => {
                    assert!((a - b).abs() < 1e-12, "{name} {}: {a} vs {b}", input.key)
                }
                (a, b) => assert_eq!(a, b, "{name} {}", input.key),
            }
        }
    }
    // The paper's example is the bump of Table 2, the crossings are made for their speeds, and
    // the Seminole-style table is 22 ft long.
    assert_eq!(preset("paper-4m-6cm"), Bump::PAPER_EXAMPLE);
    for speed in [30.0, 40.0, 50.0] {
        let p = bumps::bump_preset(&format!("es-crossing-{speed}")).unwrap();
        assert_eq!(p.design_speed_kmh, Some(speed));
        assert!(p.source.contains("FOM/3053/2008"));
    }
    assert!((preset("seminole-flat-top").length_m() - 22.0 * 0.3048).abs() < 0.01);
}

#[test]
fn presets_are_found_by_name_and_unknown_ones_listed() {
    assert_eq!(bumps::bump_preset("WATTS-75").unwrap().name, "watts-75");
    let message = bumps::bump_preset("watts-50").unwrap_err().to_string();
    assert!(
        message.starts_with("invalid bump:") && message.contains("watts-100"),
        "{message}"
    );
}

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn line_of(text: &str, start: &str) -> usize {
    text.lines().position(|l| l.starts_with(start)).unwrap() + 1
}

const TABLE: &str = "name = \"my table\"
description = \"a test table\"
source = \"made up\"
shape = \"flat-top\"
height_m = 0.08
ramp_length_m = 1.2
plateau_length_m = 3.0
ramp_shape = \"cosine\"
";

#[test]
fn a_user_bump_file_is_read_and_its_errors_name_the_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(dir.path(), "table.toml", TABLE);
    let p = bumps::resolve_bump(path.to_str().unwrap()).unwrap();
    assert_eq!(p.name, "my table");
    assert_eq!(p.design_speed_kmh, None);
    assert_eq!(
        p.bump,
        Bump::FlatTop {
            height_m: 0.08,
            ramp_length_m: 1.2,
            plateau_length_m: 3.0,
            ramp_shape: RampShape::Cosine
        }
    );

    let cases: Vec<(String, &str, Vec<&str>)> = vec![
        (
            TABLE.replace("plateau_length_m = 3.0", "plateau_lenght_m = 3.0"),
            "plateau_lenght_m",
            vec!["plateau_lenght_m"],
        ),
        (
            TABLE.replace(
                "ramp_shape = \"cosine\"",
                "ramp_shape = \"cosine\"\nlength_m = 5.0",
            ),
            "length_m",
            vec!["length_m", "does not apply to a flat-top"],
        ),
        (
            TABLE.replace("height_m = 0.08", "height_m = 1.5"),
            "height_m",
            vec!["key `height_m`", "ramp length"],
        ),
        (
            TABLE.replace("plateau_length_m = 3.0", "plateau_length_m = -3.0"),
            "plateau_length_m",
            vec!["key `plateau_length_m`", "from 0 m to 200 m"],
        ),
        (
            TABLE.replace("\"cosine\"", "\"wavy\""),
            "ramp_shape",
            vec!["ramp_shape", "straight, circular, parabolic, cosine"],
        ),
        (
            TABLE.replace("\"flat-top\"", "\"square\""),
            "shape",
            vec!["shape", "flat-top"],
        ),
        (
            TABLE.replace("height_m = 0.08", "height_m = \"high\""),
            "height_m",
            vec![],
        ),
    ];
    for (text, key, fragments) in cases {
        let path = write(dir.path(), "bad.toml", &text);
        let message = bumps::load_bump_file(&path).unwrap_err().to_string();
        let line = line_of(&text, key);
        assert!(
            message.contains(&format!("bad.toml:{line}:")),
            "{key}: {message}"
        );
        for f in fragments {
            assert!(message.contains(f), "{key}: `{f}` missing from {message}");
        }
        assert!(!message.contains('\n'));
    }
    let text = TABLE.replace("ramp_length_m = 1.2\n", "");
    let path = write(dir.path(), "bad.toml", &text);
    let message = bumps::load_bump_file(&path).unwrap_err().to_string();
    assert!(message.contains("missing key `ramp_length_m`"), "{message}");
    let message = bumps::resolve_bump("no/such/bump.toml")
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with("no/such/bump.toml: cannot read"),
        "{message}"
    );
}

const CSV: &str =
    "# a hand-measured hump\nx_m,height_m\n0,0\n0.5, 0.04\n\n1.0,0.07\n1.5,0.04\n2.0,0\n";

#[test]
fn a_csv_profile_is_read_with_header_comments_and_blank_lines() {
    let bump = bumps::parse_profile_csv(CSV, Path::new("hump.csv")).unwrap();
    assert_eq!(bump.shape(), Shape::Profile);
    assert_eq!(bump.length_m(), 2.0);
    assert_eq!(bump.height_m(), 0.07);
    let road = bump.profile(ProfileMode::Exact).unwrap();
    assert!((road.height_m(0.75) - 0.055).abs() < 1e-15);
    // x need not start at 0: the bump starts at the first point.
    let shifted = bumps::parse_profile_csv("10,0\n10.5,0.04\n11,0\n", Path::new("s.csv")).unwrap();
    assert_eq!(shifted.length_m(), 1.0);
    // Also from a bump file, relative to it.
    let dir = tempfile::tempdir().unwrap();
    write(dir.path(), "hump.csv", CSV);
    let toml = write(
        dir.path(),
        "hump.toml",
        "name = \"h\"\ndescription = \"d\"\nsource = \"s\"\nshape = \"profile\"\nfile = \"hump.csv\"\n",
    );
    let from_file = bumps::load_bump_file(&toml).unwrap();
    assert_eq!(from_file.bump.height_m(), 0.07);
}

#[test]
fn csv_errors_name_the_file_and_the_line() {
    let cases: [(&str, usize, &str); 9] = [
        ("0,0\n0.5,0.04,1\n1,0\n", 2, "3 field(s) where line 1 has 2"),
        ("0,0\n0.5;0.04\n1,0\n", 2, "1 field(s) where line 1 has 2"),
        (
            "x,h\n0,0\n0.5,abc\n1,0\n",
            3,
            "column 2 (height): `abc` is not a number",
        ),
        (
            "0,0\nhalf,0.04\n1,0\n",
            2,
            "column 1 (x): `half` is not a number",
        ),
        ("0,0\n0.5,0.04\n0.4,0.02\n1,0\n", 3, "increase"),
        ("0,0.01\n0.5,0.04\n1,0\n", 1, "start at road level"),
        ("0,0\n0.5,0.04\n1,0.002\n", 3, "end at road level"),
        ("0,0\n0.5,NaN\n1,0\n", 2, "finite"),
        ("0,0\n0.5,0.04\ninf,0\n", 3, "finite"),
    ];
    for (text, line, fragment) in cases {
        let message = bumps::parse_profile_csv(text, Path::new("p.csv"))
            .unwrap_err()
            .to_string();
        assert!(
            message.starts_with(&format!("p.csv:{line}:")),
            "{text:?}: {message}"
        );
        assert!(message.contains(fragment), "{text:?}: {message}");
        assert!(!message.contains('\n'));
    }
    for (text, fragment) in [
        ("", "at least 3"),
        ("x,h\n0,0\n1,0\n", "at least 3"),
        ("0,0\n1,0\n2,0\n", "no bump"),
    ] {
        let message = bumps::parse_profile_csv(text, Path::new("p.csv"))
            .unwrap_err()
            .to_string();
        assert!(message.starts_with("p.csv:"), "{message}");
        assert!(message.contains(fragment), "{text:?}: {message}");
    }
    let message = bumps::load_profile_csv(Path::new("missing.csv"))
        .unwrap_err()
        .to_string();
    assert!(message.starts_with("missing.csv: cannot read"), "{message}");
}

fn scenario(bump: Bump, kmh: f64) -> Scenario {
    Scenario::new(
        presets::vehicle("C").unwrap(),
        bump,
        ProfileMode::Exact,
        kmh,
    )
}

#[test]
fn a_flat_tops_time_step_resolves_each_ramp_with_200_steps() {
    for (name, kmh) in [
        ("es-crossing-30", 50.0),
        ("es-crossing-30", 30.0),
        ("es-crossing-50", 70.0),
        ("seminole-flat-top", 40.0),
    ] {
        let s = scenario(preset(name), kmh);
        let r = simulate(&s).unwrap();
        let Bump::FlatTop { ramp_length_m, .. } = s.bump else {
            unreachable!()
        };
        let on_ramp = ramp_length_m / s.speed_mps;
        assert!(r.time_step_s <= on_ramp / 200.0, "{name} at {kmh}");
        assert!(
            r.time_step_s == 1e-3 || 2.0 * r.time_step_s > on_ramp / 200.0,
            "{name} at {kmh}: the coarsest halving"
        );
    }
    // A 1 m ramp at 50 km/h takes 72 ms: 0.25 ms, where the whole 6 m would allow 1 ms.
    assert_eq!(
        scenario(preset("es-crossing-30"), 50.0)
            .time_step_s()
            .unwrap(),
        2.5e-4
    );
    let mut coarse = scenario(preset("es-crossing-30"), 50.0);
    coarse.time_step_s = Some(1e-3);
    let message = simulate(&coarse).unwrap_err().to_string();
    assert!(
        message.contains("shortest feature") && message.contains("at most 0.36 ms"),
        "{message}"
    );
}

#[test]
fn a_csv_trapezoid_drives_exactly_like_the_flat_top_it_describes() {
    let csv = bumps::parse_profile_csv("0,0\n1,0.1\n5,0.1\n6,0\n", Path::new("t.csv")).unwrap();
    let mut a = scenario(preset("es-crossing-30"), 50.0);
    let mut b = scenario(csv, 50.0);
    a.time_step_s = Some(2.5e-4);
    b.time_step_s = Some(2.5e-4);
    let (ra, rb) = (simulate(&a).unwrap(), simulate(&b).unwrap());
    assert_eq!(ra.len(), rb.len());
    for (x, y) in ra.road_front_m.iter().zip(&rb.road_front_m) {
        assert!((x - y).abs() < 1e-15);
    }
    let rel = |x: f64, y: f64| (x - y).abs() / y.abs();
    assert!(
        rel(
            ra.peaks.vertical_acceleration.value,
            rb.peaks.vertical_acceleration.value
        ) < 1e-9
    );
    assert!(
        rel(
            ra.peaks.rear_compression.value,
            rb.peaks.rear_compression.value
        ) < 1e-9
    );
}

#[test]
fn every_preset_runs_for_every_vehicle_with_and_without_enveloping() {
    for preset in bumps::builtin_bumps() {
        for vehicle in presets::builtin_vehicles() {
            for enveloping in [false, true] {
                let mut s = Scenario::new(
                    vehicle.clone(),
                    preset.bump.clone(),
                    ProfileMode::Exact,
                    40.0,
                );
                s.enveloping = enveloping;
                let r = simulate(&s).unwrap();
                let crest = r.road_front_m.iter().copied().fold(0.0, f64::max);
                // The wheel reaches the crest (a point contact samples it up to a time step away).
                assert!(
                    (crest - preset.bump.height_m()).abs() < 2e-3 * preset.bump.height_m(),
                    "{} {}: {crest}",
                    preset.name,
                    vehicle.name
                );
                assert!(r.peaks.vertical_acceleration.value.is_finite());
            }
        }
    }
}

#[test]
fn a_bump_file_takes_lengths_and_speeds_with_units_and_refuses_in_them() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("hump.toml");
    let file = |keys: &str| {
        format!(
            "name = \"us-hump\"\ndescription = \"12 ft hump\"\nsource = \"ITE\"\nshape = \"parabolic\"\n{keys}"
        )
    };
    std::fs::write(
        &path,
        file("length_m = \"12ft\"\nheight_m = \"3in\"\ndesign_speed_kmh = \"20mph\"\n"),
    )
    .unwrap();
    let preset = bumps::load_bump_file(&path).unwrap();
    assert!((preset.bump.length_m() - 3.6576).abs() < 1e-12);
    assert!((preset.bump.height_m() - 0.0762).abs() < 1e-12);
    assert_eq!(preset.design_speed_kmh, Some(32.18688));
    // Plain numbers keep their keys' units.
    std::fs::write(
        &path,
        file("length_m = 3.6576\nheight_m = 0.0762\ndesign_speed_kmh = 30\n"),
    )
    .unwrap();
    assert_eq!(
        bumps::load_bump_file(&path).unwrap().design_speed_kmh,
        Some(30.0)
    );
    // Out of range in the unit typed, at its key.
    std::fs::write(&path, file("length_m = \"700ft\"\nheight_m = \"3in\"\n")).unwrap();
    let message = bumps::load_bump_file(&path).unwrap_err().to_string();
    assert!(
        message.ends_with(
            ":5: key `length_m`: 700 ft is not allowed; it must be from 0.164042 ft to 656.168 ft"
        ),
        "{message}"
    );
    std::fs::write(
        &path,
        file("length_m = \"12 parsecs\"\nheight_m = \"3in\"\n"),
    )
    .unwrap();
    let message = bumps::load_bump_file(&path).unwrap_err().to_string();
    assert!(
        message.contains("key `length_m`: `12 parsecs` is not a length"),
        "{message}"
    );
}
