//! The terminal UI's `o` key: the command line it writes, run through the command line,
//! computes the same numbers as the CSV it writes beside it, in every view.

mod common;

use bumpsim::tui::app::Options;
use bumpsim::tui::worker;
use common::tui::Harness;

/// The app with its exports going to a temporary directory.
struct Driven {
    h: Harness,
    dir: tempfile::TempDir,
}

impl Driven {
    fn new() -> Driven {
        let dir = tempfile::tempdir().unwrap();
        let h = Harness::with_options(
            80,
            24,
            Options {
                export_dir: Some(dir.path().to_path_buf()),
                ..Options::default()
            },
        );
        Driven { h, dir }
    }

    fn press(&mut self, c: char) {
        self.h.key(c);
    }

    /// Presses `o`; returns the stem of the files written.
    fn export(&mut self) -> String {
        let before: Vec<_> = self.names();
        self.press('o');
        let notice = self.h.app.notice.clone().unwrap();
        assert!(!notice.is_error, "{}", notice.text);
        let txt = self
            .names()
            .into_iter()
            .find(|n| n.ends_with(".txt") && !before.contains(n))
            .expect("a new command file");
        txt.trim_end_matches(".txt").to_string()
    }

    fn names(&self) -> Vec<String> {
        std::fs::read_dir(self.dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect()
    }

    fn read(&self, name: &str) -> String {
        std::fs::read_to_string(self.dir.path().join(name)).unwrap()
    }

    /// The words of the command line of an export, `bumpsim` left out (the command lines
    /// of these tests need no quoting).
    fn words(&self, stem: &str) -> Vec<String> {
        let line = self.read(&format!("{stem}.txt"));
        let mut words: Vec<String> = line.split_whitespace().map(String::from).collect();
        assert_eq!(words.remove(0), "bumpsim");
        words
    }

    /// Runs the exported command line with `extra` arguments and returns its standard output.
    fn run_command(&self, stem: &str, extra: &[&str]) -> String {
        let mut words = self.words(stem);
        words.extend(extra.iter().map(|s| s.to_string()));
        let refs: Vec<&str> = words.iter().map(String::as_str).collect();
        common::stdout_of(&refs)
    }
}

/// The largest absolute value of each numeric column of a CSV after the first `skip`.
fn column_peaks(csv: &str, skip: usize) -> Vec<f64> {
    let mut peaks: Vec<f64> = Vec::new();
    for line in csv.lines().skip(1) {
        for (i, cell) in line.split(',').skip(skip).enumerate() {
            let v: f64 = cell.parse().unwrap_or(0.0);
            if peaks.len() <= i {
                peaks.push(0.0);
            }
            peaks[i] = peaks[i].max(v.abs());
        }
    }
    peaks
}

#[test]
fn the_simulation_views_command_line_computes_its_csv() {
    let mut d = Driven::new();
    let stem = d.export();
    let csv = d.read(&format!("{stem}.csv"));
    let cli = d.run_command(&stem, &["--format", "csv"]);
    assert_eq!(column_peaks(&cli, 1), column_peaks(&csv, 1));
    assert_eq!(cli, csv);
    // The peaks the TUI shows are those of the command line.
    let peaks = d.h.app.simulation.selected().unwrap().1.peaks;
    let json = common::json_of(
        &d.words(&stem)
            .iter()
            .map(String::as_str)
            .chain(["--format", "json"])
            .collect::<Vec<_>>(),
    );
    let acceleration = json["peaks"]["vertical_acceleration_mps2"]["value"]
        .as_f64()
        .or_else(|| json["peaks"]["vertical_acceleration_mps2"].as_f64())
        .unwrap_or_else(|| panic!("{:#}", json["peaks"]));
    assert_eq!(acceleration, peaks.vertical_acceleration.value);
}

#[test]
fn a_comparison_with_tyre_loads_computes_its_csv() {
    let mut d = Driven::new();
    d.press('c');
    d.press('t');
    let stem = d.export();
    let csv = d.read(&format!("{stem}.csv"));
    let out = d.dir.path().join("cli.csv");
    d.run_command(&stem, &["--csv", &out.display().to_string()]);
    let cli = std::fs::read_to_string(&out).unwrap();
    assert_eq!(column_peaks(&cli, 1), column_peaks(&csv, 1));
    assert_eq!(cli, csv);
}

#[test]
fn the_study_views_command_lines_compute_their_csv() {
    let mut d = Driven::new();
    // Sweep, sensitivity, validation, design map: each view's CSV is its command's.
    for (key, skip) in [('2', 1), ('3', 1), ('4', 0), ('5', 0)] {
        d.press(key);
        let stem = d.export();
        let csv = d.read(&format!("{stem}.csv"));
        let cli = d.run_command(&stem, &["--format", "csv"]);
        if skip > 0 {
            assert_eq!(column_peaks(&cli, skip), column_peaks(&csv, skip), "{stem}");
        }
        assert_eq!(cli, csv, "{stem}");
    }
}

#[test]
fn a_preset_with_the_unilateral_tyre_and_a_typed_range_export_commands_that_compute_the_same() {
    use bumpsim::TyreContact;
    use bumpsim::model::studies::sweep::SweepRange;
    let mut d = Driven::new();
    let preset = bumpsim::bumps::resolve_bump("es-crossing-30").unwrap();
    d.h.app.inputs.values.bump = preset.bump.clone();
    d.h.app.inputs.values.preset = Some(preset.name.clone());
    d.h.app.inputs.values.tyre_contact = TyreContact::Unilateral;
    d.h.app.inputs.values.speed_kmh = 30.0;
    d.h.refresh();
    let stem = d.export();
    let line = d.read(&format!("{stem}.txt"));
    assert!(line.contains("--bump es-crossing-30"), "{line}");
    assert!(line.contains("--tyre-contact unilateral"), "{line}");
    let csv = d.read(&format!("{stem}.csv"));
    assert_eq!(d.run_command(&stem, &["--format", "csv"]), csv);
    // The sweep over a typed range of speeds.
    d.press('2');
    d.h.app.sweep.ranges[0] = Some(SweepRange {
        start: 20.0,
        stop: 60.0,
        step: 5.0,
    });
    d.h.refresh();
    let stem = d.export();
    let line = d.read(&format!("{stem}.txt"));
    assert!(line.contains("--speed 20:60:5"), "{line}");
    let csv = d.read(&format!("{stem}.csv"));
    assert_eq!(csv.lines().count(), 1 + 9);
    assert_eq!(d.run_command(&stem, &["--format", "csv"]), csv);
}

/// With the full vehicle (`B`: a bus, a fire engine and car C over the PR32 cushion), `o`
/// exports the full vehicle on screen, not the half-car behind it: `compare --model full` over
/// the cushion preset, whose CSV is the one written; an offset crossing carries `--offset`.
#[test]
fn the_full_vehicle_on_screen_exports_as_the_full_vehicle() {
    let mut d = Driven::new();
    d.press('B');
    let stem = d.export();
    let line = d.read(&format!("{stem}.txt"));
    for fragment in [
        "compare --model full",
        "--bump pr32-bus-cushion",
        "city-bus",
        "fire-engine",
    ] {
        assert!(line.contains(fragment), "{fragment} in {line}");
    }
    let csv = d.read(&format!("{stem}.csv"));
    assert!(csv.starts_with("t_s,"), "{}", &csv[..80.min(csv.len())]);
    assert!(csv.lines().next().unwrap().contains("city-bus.roll_deg"));
    let out = d.dir.path().join("cli.csv");
    d.run_command(&stem, &["--csv", &out.display().to_string()]);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), csv);
    let svg = d.read(&format!("{stem}.svg"));
    let document = roxmltree::Document::parse(&svg).expect("well-formed SVG");
    assert!(
        document
            .descendants()
            .any(|n| n.has_tag_name("text") && n.text().map(str::trim) == Some("Roll angle"))
    );
    // Off-centre: the crossing's offset is on the command line and computes the same numbers.
    d.press(')');
    d.press(')');
    let stem = d.export();
    let line = d.read(&format!("{stem}.txt"));
    assert!(line.contains("--offset -0.2"), "{line}");
    let out = d.dir.path().join("cli-offset.csv");
    d.run_command(&stem, &["--csv", &out.display().to_string()]);
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        d.read(&format!("{stem}.csv"))
    );
}

/// The sweep view with the full vehicle runs every point on four wheels over the cushion, and
/// `o` exports `bumpsim sweep --model full` with the cushion's layout: the exported CSV is the
/// one the command prints, each point's peaks and wheels the library's `sweep_point`, and the
/// SVG marks where a wheel first leaves the road.
#[test]
fn the_full_vehicle_sweep_view_is_the_full_vehicle_sweep_command() {
    use bumpsim::model::studies::full as study;
    let mut d = Driven::new();
    d.press('B');
    d.press('2');
    let Some((
        worker::Analysis::Sweep {
            cases,
            full: Some(layout),
            ..
        },
        worker::AnalysisResult::Sweep(series, _, Some(wheels)),
    )) = &d.h.app.studies.shown
    else {
        panic!("a full-vehicle sweep on screen");
    };
    assert_eq!(cases.len(), 3, "bus, fire engine and car C");
    // Every 20th point of the bus against the library's own full-vehicle sweep point.
    let mut simulator = bumpsim::FullSimulator::new();
    for (case, (point, wheel)) in cases[0]
        .iter()
        .zip(series[0].iter().zip(&wheels[0]))
        .step_by(20)
    {
        let full = bumpsim::FullScenario {
            scenario: case.scenario.clone(),
            lateral: layout.lateral,
            offset_m: layout.offset_m,
        };
        let expected = study::sweep_point(&mut simulator, full, case.value, None).unwrap();
        assert_eq!(point.peaks, expected.peaks);
        assert_eq!(point.verdict, expected.verdict);
        assert_eq!(wheel, &expected);
    }
    let stem = d.export();
    let line = d.read(&format!("{stem}.txt"));
    for fragment in [
        "sweep --vehicles city-bus,fire-engine,C",
        "--model full",
        "--cushion-width 1.4 --side-ramp 1:4",
    ] {
        assert!(line.contains(fragment), "{fragment} in {line}");
    }
    let csv = d.read(&format!("{stem}.csv"));
    assert!(
        csv.lines().next().unwrap().contains("min_load_ratio_fl"),
        "{csv}"
    );
    assert_eq!(d.run_command(&stem, &["--format", "csv"]), csv);
    let svg = d.read(&format!("{stem}.svg"));
    assert!(
        svg.contains("wheel leaves the road"),
        "a crossing is marked"
    );
}
