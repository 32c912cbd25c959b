//! `bumpsim map`: every cell is the run it names, invalid combinations are empty cells, the
//! formats agree, and bad axes are refused.

mod common;

use common::{assert_rejected, json_of, stdout_of};

#[test]
fn each_cell_of_the_json_map_equals_its_own_run() {
    let map = json_of(&[
        "map",
        "--vehicle",
        "D",
        "--x",
        "speed=20:40:10",
        "--y",
        "height=4cm:8cm:2cm",
        "--length",
        "3",
        "--format",
        "json",
    ]);
    let xs = map["x"]["values"].as_array().unwrap();
    let ys = map["y"]["values"].as_array().unwrap();
    assert_eq!((xs.len(), ys.len()), (3, 3));
    for (j, y) in ys.iter().enumerate() {
        for (i, x) in xs.iter().enumerate() {
            let run = json_of(&[
                "run",
                "--vehicle",
                "D",
                "--length",
                "3",
                "--height",
                &y.to_string(),
                "--speed",
                &x.to_string(),
                "--format",
                "json",
            ]);
            let cell = &map["cells"][j][i];
            assert_eq!(
                cell["vertical_acceleration_mps2"], run["peaks"]["vertical_acceleration_mps2"],
                "x {x}, y {y}"
            );
            assert_eq!(
                cell["mtvv_mps2"], run["comfort"]["mtvv_mps2"],
                "x {x}, y {y}"
            );
        }
    }
}

#[test]
fn shapes_refuse_combinations_as_empty_cells_and_the_csv_has_every_cell() {
    let csv = stdout_of(&[
        "map",
        "--x",
        "length=0.1:0.3:0.1",
        "--y",
        "height=0.04:0.16:0.06",
        "--speed",
        "20",
        "--format",
        "csv",
    ]);
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("length_m,height_m,valid,safe,vertical_acceleration_mps2"));
    assert_eq!(lines.len(), 1 + 9);
    // 0.16 m cannot stand on a 0.1 m or 0.3 m... chord below 2H.
    let invalid: Vec<&&str> = lines[1..]
        .iter()
        .filter(|l| l.split(',').nth(2) == Some("false"))
        .collect();
    assert!(!invalid.is_empty());
    assert!(
        invalid
            .iter()
            .all(|l| l.starts_with("0.1,") || l.starts_with("0.2") || l.contains(",0.16,"))
    );
    let table = stdout_of(&[
        "map",
        "--x",
        "length=0.1:0.3:0.1",
        "--y",
        "height=0.04:0.16:0.06",
        "--speed",
        "20",
    ]);
    assert!(table.contains(". "), "{table}");
    assert!(table.contains("y: height (m), x: length (m)"), "{table}");
}

#[test]
fn unsafe_cells_are_marked() {
    let table = stdout_of(&[
        "map",
        "--vehicle",
        "D",
        "--x",
        "speed=10:50:20",
        "--y",
        "height=0.05:0.1:0.05",
        "--length",
        "0.9",
    ]);
    // D over 0.9 m × 0.1 m leaves the road at 30 km/h (the paper's module).
    assert!(table.contains('!'), "{table}");
}

#[test]
fn bad_axes_are_refused_with_the_flag() {
    assert_rejected(
        &["map", "--x", "speed", "--y", "height=1cm:2cm:1cm"],
        &["x", "INPUT=MIN:MAX:STEP"],
    );
    assert_rejected(
        &["map", "--x", "speedy=1:2:1", "--y", "height=1cm:2cm:1cm"],
        &["x", "plateau-length"],
    );
    assert_rejected(
        &["map", "--x", "speed=10:20:5", "--y", "speed=10:20:5"],
        &["map", "both axes"],
    );
    assert_rejected(
        &["map", "--x", "speed=10:20:5", "--y", "ramp-length=1:2:1"],
        &["ramp-length", "no such dimension"],
    );
    assert_rejected(
        &["map", "--x", "speed=10:400:10", "--y", "height=1cm:2cm:1cm"],
        &["speed", "300"],
    );
    assert_rejected(
        &[
            "map",
            "--x",
            "speed=10:20:5",
            "--y",
            "height=1cm:2cm:1cm",
            "--metric",
            "fun",
        ],
        &["metric", "min-load-ratio"],
    );
}

#[test]
fn the_heat_map_is_an_svg_with_a_cell_per_grid_point_and_the_region_outlined() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("map.svg");
    let path_text = path.to_str().unwrap();
    stdout_of(&[
        "map",
        "--vehicle",
        "A",
        "--shape",
        "flat-top",
        "--plateau-length",
        "4",
        "--speed",
        "30",
        "--x",
        "ramp-length=0.5:2:0.5",
        "--y",
        "height=4cm:10cm:2cm",
        "--plot",
        path_text,
    ]);
    let text = std::fs::read_to_string(&path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let rects = doc.descendants().filter(|n| n.has_tag_name("rect")).count();
    // 16 cells, the colour key and the background at least.
    assert!(rects >= 16 + 40, "{rects}");
    let texts: Vec<String> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(|t| t.trim().to_string()))
        .collect();
    let all = texts.join(" ");
    assert!(
        all.contains("ramp-length (m)") && all.contains("height (m)"),
        "{all}"
    );
    assert!(all.contains("black outline: comfortable"), "{all}");
    // The steep, tall corner leaves the road: crossed; the gentle one is comfortable: outlined.
    assert!(texts.iter().any(|t| t == "×"));
    assert!(
        doc.descendants()
            .any(|n| n.has_tag_name("polyline") || n.has_tag_name("path"))
    );
}
