//! The profile CSV reader on the files people have: every case is a fixture in
//! tests/fixtures/profiles.

use std::path::{Path, PathBuf};

use bumpsim::profile_csv::{Column, CsvOptions, Decimal, ProfileCsv, Separator, read_profile_csv};

/// The profile every accepted fixture holds: 2 m long, 6 cm high.
const POINTS: [(f64, f64); 5] = [
    (0.0, 0.0),
    (0.5, 0.035),
    (1.0, 0.06),
    (1.5, 0.035),
    (2.0, 0.0),
];

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/profiles")
        .join(name)
}

fn read(name: &str, options: &CsvOptions) -> bumpsim::Result<ProfileCsv> {
    let path = fixture(name);
    let text = std::fs::read_to_string(&path).unwrap();
    read_profile_csv(&text, Path::new(name), options)
}

fn refusal(name: &str, options: &CsvOptions) -> String {
    match read(name, options) {
        Ok(read) => panic!("{name} was accepted: {:?}", read.assumed),
        Err(e) => e.to_string(),
    }
}

fn assert_points(name: &str, read: &ProfileCsv, tolerance_m: f64) {
    let points = read.table.points();
    assert_eq!(points.len(), POINTS.len(), "{name}");
    for (&(x, h), &(ex, eh)) in points.iter().zip(&POINTS) {
        assert!(
            (x - ex).abs() <= tolerance_m && (h - eh).abs() <= tolerance_m,
            "{name}: ({x}, {h}) against ({ex}, {eh})"
        );
    }
}

#[test]
fn plain_files_are_read_with_nothing_assumed() {
    for name in ["bom.csv", "crlf.csv", "quoted.csv", "no-header.csv"] {
        let read = read(name, &CsvOptions::default()).unwrap();
        assert_points(name, &read, 0.0);
        assert!(read.assumed.is_empty(), "{name}: {:?}", read.assumed);
    }
}

#[test]
fn semicolons_with_decimal_commas_and_tabs_are_read_and_said() {
    let read = read("semicolon-decimal-comma.csv", &CsvOptions::default()).unwrap();
    assert_points("semicolon", &read, 0.0);
    assert_eq!(
        read.assumed,
        [
            "columns separated by `;` (from line 2)",
            "decimal commas (from `0,5` on line 4)"
        ]
    );
    let read = read_tab();
    assert_points("tab", &read, 0.0);
    assert_eq!(read.assumed, ["columns separated by tabs (from line 1)"]);
}

fn read_tab() -> ProfileCsv {
    read("tab.csv", &CsvOptions::default()).unwrap()
}

#[test]
fn extra_columns_are_chosen_by_name_with_the_unit_of_the_name() {
    let read = read("extra-columns-named.csv", &CsvOptions::default()).unwrap();
    assert_points("named", &read, 1e-15);
    assert_eq!(
        read.assumed,
        [
            "x from column 2 (`x_mm`) and height from column 4 (`z_mm`), by their names",
            "x in mm (from the column name `x_mm`)",
            "height in mm (from the column name `z_mm`)"
        ]
    );
    // The same columns asked for by name or number.
    for (x, h) in [("x_mm", "z_mm"), ("x", "z"), ("2", "4")] {
        let options = CsvOptions {
            x_column: Some(Column::parse(x).unwrap()),
            height_column: Some(Column::parse(h).unwrap()),
            ..CsvOptions::default()
        };
        let read = read_profile_csv(
            &std::fs::read_to_string(fixture("extra-columns-named.csv")).unwrap(),
            Path::new("n.csv"),
            &options,
        )
        .unwrap();
        assert_points(x, &read, 1e-15);
    }
}

#[test]
fn extra_columns_without_a_header_need_to_be_named_by_number() {
    let message = refusal("extra-columns-no-header.csv", &CsvOptions::default());
    assert_eq!(
        message,
        "extra-columns-no-header.csv:1: 4 columns, and bumpsim cannot tell which hold x and height (if commas are decimal marks here, separate the columns with `;` or tabs); name them with --profile-columns X,HEIGHT (header names or 1-based numbers, e.g. 1,3)"
    );
    let (x, h) = CsvOptions::parse_columns("2,3").unwrap();
    let options = CsvOptions {
        x_column: Some(x),
        height_column: Some(h),
        ..CsvOptions::default()
    };
    let read = read("extra-columns-no-header.csv", &options).unwrap();
    assert_points("by number", &read, 0.0);
    let options = CsvOptions {
        x_column: Some(Column::Name("x".into())),
        height_column: Some(Column::Index(3)),
        ..CsvOptions::default()
    };
    assert!(refusal("extra-columns-no-header.csv", &options).contains("no header line"));
    let options = CsvOptions {
        x_column: Some(Column::Index(2)),
        height_column: Some(Column::Index(7)),
        ..CsvOptions::default()
    };
    assert!(
        refusal("extra-columns-no-header.csv", &options)
            .contains("the height column is 7, but the lines have 4 column(s)")
    );
}

#[test]
fn a_number_that_reads_two_ways_is_refused_with_what_to_pass() {
    let message = refusal("ambiguous-comma.csv", &CsvOptions::default());
    assert_eq!(
        message,
        "ambiguous-comma.csv:3: column 1: `0,5` has a comma (a decimal comma, 0.5?); in a comma-separated file bumpsim does not guess: pass --profile-decimal comma if commas are decimal marks, or write the number without a thousands separator"
    );
    assert!(
        refusal("thousands-or-decimal.csv", &CsvOptions::default())
            .starts_with("thousands-or-decimal.csv:3: column 1: `1,234` could be 1.234 or 1234;")
    );
    let options = CsvOptions {
        decimal: Some(Decimal::Comma),
        ..CsvOptions::default()
    };
    assert_points("told", &read("ambiguous-comma.csv", &options).unwrap(), 0.0);
}

#[test]
fn mixed_decimal_marks_and_stray_separators_are_refused() {
    let message = refusal("mixed-decimal.csv", &CsvOptions::default());
    assert!(
        message.starts_with("mixed-decimal.csv:3: the numbers mix decimal points (`0.5`, line 3 column 1) and commas (`0,035`, line 3 column 2)"),
        "{message}"
    );
    let message = refusal("decimal-comma-in-comma-file.csv", &CsvOptions::default());
    assert_eq!(
        message,
        "decimal-comma-in-comma-file.csv:2: 4 field(s) where line 1 has 2; if commas are decimal marks here, separate the columns with `;` or tabs"
    );
}

#[test]
fn errors_name_the_line_and_the_column() {
    assert_eq!(
        refusal("bad-number.csv", &CsvOptions::default()),
        "bad-number.csv:4: column 2 (height): `six` is not a number (metres unless a unit is given, e.g. 0.05)"
    );
    assert_eq!(
        refusal("x-not-increasing.csv", &CsvOptions::default()),
        "x-not-increasing.csv:4: column 1: x = 0.4 m does not increase (the point before has x = 0.5 m); x must increase strictly from point to point"
    );
    // CRLF line ends count lines as LF does.
    let text = "x,height\r\n0,0\r\n0.5,abc\r\n";
    let message = read_profile_csv(text, Path::new("c.csv"), &CsvOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with("c.csv:3: column 2 (height):"),
        "{message}"
    );
}

#[test]
fn a_unit_is_read_from_the_names_or_given_and_a_disagreement_is_refused() {
    let inches = read("inches-semicolon.csv", &CsvOptions::default()).unwrap();
    assert_points("inches", &inches, 5e-5);
    assert!(
        inches
            .assumed
            .iter()
            .any(|a| a == "x in in (from the column name `x_in`)")
    );
    let options = CsvOptions {
        unit: Some("mm".into()),
        ..CsvOptions::default()
    };
    assert_points(
        "mm asked",
        &read("extra-columns-named.csv", &options).unwrap(),
        1e-15,
    );
    let options = CsvOptions {
        unit: Some("m".into()),
        ..CsvOptions::default()
    };
    assert!(
        refusal("extra-columns-named.csv", &options)
            .contains("column 2 (`x_mm`) says mm, but the unit asked for is m"),
    );
    let options = CsvOptions {
        unit: Some("cm".into()),
        separator: Some(Separator::Comma),
        header: Some(false),
        ..CsvOptions::default()
    };
    let cm = read_profile_csv(
        "0,0\n50,3.5\n100,6\n150,3.5\n200,0\n",
        Path::new("cm.csv"),
        &options,
    )
    .unwrap();
    assert_points("cm", &cm, 1e-15);
}

#[test]
fn options_are_parsed_with_messages() {
    assert_eq!(Separator::parse("tab").unwrap(), Separator::Tab);
    assert_eq!(Separator::parse(";").unwrap(), Separator::Semicolon);
    assert!(Separator::parse("pipe").is_err());
    assert_eq!(Decimal::parse("comma").unwrap(), Decimal::Comma);
    assert!(CsvOptions::parse_columns("1").is_err());
    assert!(
        CsvOptions::parse_columns("0,2")
            .unwrap_err()
            .to_string()
            .contains("numbered from 1")
    );
    assert!(read_profile_csv("# only\n\n", Path::new("e.csv"), &CsvOptions::default()).is_err());
    let message = read_profile_csv("0\n1\n", Path::new("one.csv"), &CsvOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("one value (`0`) where x and height are needed"),
        "{message}"
    );
}
