//! The terminal UI driven by key events, with the real simulator run synchronously so that
//! frames are deterministic, rendered into a `TestBackend` and compared with committed
//! snapshots (`tests/snapshots/`).

mod common;

use std::time::Duration;

use bumpsim::Simulator;
use bumpsim::tui::app::{Options, Status};
use bumpsim::tui::view;
use bumpsim::tui::worker::{self, Job, JobResult};
use common::tui::Harness;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyModifiers};
use ratatui::style::Modifier;

#[test]
fn default_screen_80x24() {
    let mut h = Harness::new(80, 24);
    insta::assert_snapshot!("default_80x24", h.frame());
}

#[test]
fn default_screen_120x40() {
    let mut h = Harness::new(120, 40);
    insta::assert_snapshot!("default_120x40", h.frame());
}

#[test]
fn after_selecting_d_and_raising_the_speed() {
    let mut h = Harness::new(120, 40);
    h.press(KeyCode::Down); // C → D
    h.press(KeyCode::Tab); // focus the inputs
    h.press(KeyCode::Down);
    h.press(KeyCode::Down); // speed
    h.press(KeyCode::Right);
    h.press(KeyCode::Right);
    h.press(KeyCode::Char('+')); // 65 km/h
    assert_eq!(h.app.vehicle().name, "D");
    assert_eq!(h.app.inputs.values.speed_kmh, 65.0);
    let (scenario, response) = h.app.simulation.selected().cloned().unwrap();
    assert!((scenario.speed_kmh() - 65.0).abs() < 1e-9);
    // The numbers on screen are the library's numbers for that scenario.
    assert_eq!(response, bumpsim::simulate(&scenario).unwrap());
    let text = h.text();
    assert!(
        text.contains(&format!(
            "{:.3} m/s²",
            response.peaks.vertical_acceleration.value
        )),
        "{text}"
    );
    insta::assert_snapshot!("d_at_65kmh_120x40", h.frame());
}

#[test]
fn help_overlay_lists_every_binding() {
    let mut h = Harness::new(120, 40);
    h.press(KeyCode::Char('?'));
    // Everything there is to see, scrolling down to the end.
    let mut text = h.text();
    for _ in 0..80 {
        h.press(KeyCode::Down);
        text.push_str(&h.text());
    }
    // Long descriptions wrap: their first three words share a line with the keys.
    // The key column is as wide as the widest key label, plus two spaces.
    let width = bumpsim::tui::keys::BINDINGS
        .iter()
        .map(|b| b.keys_label().chars().count())
        .max()
        .unwrap()
        + 2;
    for binding in bumpsim::tui::keys::BINDINGS {
        let start: Vec<&str> = binding.help.split_whitespace().take(3).collect();
        let line = format!("{:<width$}{}", binding.keys_label(), start.join(" "));
        assert!(text.contains(&line), "help lacks `{line}`:\n{text}");
    }
    for _ in 0..80 {
        h.press(KeyCode::Up);
    }
    insta::assert_snapshot!("help_120x40", h.frame());
    h.press(KeyCode::Esc);
    assert!(h.app.overlay.is_none());
    assert!(!h.app.should_quit, "Esc closes the help, it does not quit");
}

#[test]
fn help_overlay_scrolls_at_80x24() {
    let mut h = Harness::new(80, 24);
    h.press(KeyCode::Char('?'));
    let first = h.text();
    assert!(first.contains("Anywhere") && first.contains("scroll"));
    for _ in 0..200 {
        h.press(KeyCode::Down);
    }
    let last = h.text();
    assert!(
        last.contains("Help") && last.contains("close the help"),
        "{last}"
    );
    insta::assert_snapshot!("help_scrolled_80x24", h.frame());
}

#[test]
fn vehicle_form() {
    let mut h = Harness::new(100, 30);
    h.press(KeyCode::Char('e'));
    let row = bumpsim::tui::app::Form::TEXT_ROWS
        + bumpsim::PARAMETERS
            .iter()
            .position(|p| p.key == "front.damping_ns_per_m")
            .unwrap();
    for _ in 0..row {
        h.press(KeyCode::Down);
    }
    h.press(KeyCode::Enter);
    for _ in 0..4 {
        h.press(KeyCode::Backspace);
    }
    h.type_text("2500");
    h.press(KeyCode::Enter);
    assert_eq!(h.app.vehicle().front.damping_ns_per_m, 2500.0);
    let (scenario, _) = h.app.simulation.selected().unwrap();
    assert_eq!(
        scenario.vehicle.front.damping_ns_per_m, 2500.0,
        "the edit is simulated"
    );
    insta::assert_snapshot!("vehicle_form_100x30", h.frame());
}

#[test]
fn a_refused_form_value_is_shown_in_the_form_only() {
    let mut h = Harness::new(100, 30);
    h.press(KeyCode::Char('e'));
    h.press(KeyCode::Down);
    h.press(KeyCode::Down); // the first parameter
    h.press(KeyCode::Enter);
    h.type_text("x");
    h.press(KeyCode::Enter);
    let text = h.text();
    assert!(text.contains("is not a number"), "{text}");
    // Once, at the form's foot: the inputs pane beside the form keeps its own rows.
    assert_eq!(text.matches("invalid").count(), 1, "{text}");
}

#[test]
fn an_invalid_entry_shows_its_message_in_place() {
    let mut h = Harness::new(100, 30);
    h.press(KeyCode::Tab);
    h.press(KeyCode::Down); // height
    h.press(KeyCode::Enter);
    for _ in 0..4 {
        h.press(KeyCode::Backspace);
    }
    h.type_text("3m");
    h.press(KeyCode::Enter);
    assert_eq!(
        h.app.inputs.values.bump.height_m(),
        0.06,
        "the previous value stays"
    );
    let text = h.text();
    assert!(text.contains("3m"), "{text}");
    assert!(text.contains("invalid height"), "{text}");
    insta::assert_snapshot!("invalid_height_100x30", h.frame());
}

#[test]
fn a_too_small_terminal_says_how_big_it_must_be() {
    let mut h = Harness::new(50, 15);
    let text = h.text();
    assert!(text.contains("terminal too small"));
    assert!(text.contains("60×20"));
    insta::assert_snapshot!("too_small_50x15", h.frame());
}

fn failing(_: &mut Simulator, _: &Job, _: worker::Progress) -> Result<Option<JobResult>, String> {
    panic!("singular matrix")
}

#[test]
fn a_simulator_failure_shows_in_the_status_line_and_the_app_goes_on() {
    let mut h = Harness::new(100, 30);
    h.compute = failing;
    h.press(KeyCode::Down); // select D: its simulation fails
    assert!(matches!(&h.app.sync.status, Status::Failed(m) if m.contains("singular matrix")));
    let text = h.text();
    assert!(
        text.contains("the simulator failed: singular matrix"),
        "{text}"
    );
    insta::assert_snapshot!("simulator_error_100x30", h.frame());
    // The previous result stays on screen and the next request works again.
    h.compute = worker::compute;
    h.press(KeyCode::Down);
    assert_eq!(
        h.app.sync.status,
        Status::Done {
            elapsed: Duration::from_micros(250)
        }
    );
    assert_eq!(h.app.vehicle().name, "E");
}

#[test]
fn ascii_mode_draws_only_ascii() {
    let mut h = Harness::with_options(
        100,
        30,
        Options {
            ascii: true,
            ..Options::default()
        },
    );
    let text = h.text();
    assert!(text.is_ascii(), "{text}");
    assert!(text.contains('*'), "the curves are drawn");
    h.press(KeyCode::Char('?'));
    assert!(h.text().is_ascii());
}

#[test]
fn without_colour_focus_and_selection_stay_visible() {
    let mut h = Harness::with_options(
        100,
        30,
        Options {
            no_color: true,
            ..Options::default()
        },
    );
    let buffer = h.frame().buffer().clone();
    // The selected vehicle (C, second row of the list) is drawn in reverse video.
    let row: String = (1..30)
        .map(|x| buffer[(x, 2)].symbol().to_string())
        .collect();
    assert!(row.contains("C   compact"), "{row}");
    assert!(buffer[(3, 2)].modifier.contains(Modifier::REVERSED));
    assert!(
        buffer
            .content
            .iter()
            .all(|cell| cell.fg == ratatui::style::Color::Reset)
    );
    // The focused pane's border is bold.
    assert!(buffer[(0, 0)].modifier.contains(Modifier::BOLD));
}

#[test]
fn rendering_every_size_from_tiny_to_large_never_panics() {
    let mut h = Harness::new(20, 5);
    for (w, h_) in [
        (1, 1),
        (20, 5),
        (59, 19),
        (60, 20),
        (61, 21),
        (80, 24),
        (100, 30),
        (200, 60),
    ] {
        h.terminal.backend_mut().resize(w, h_);
        h.terminal
            .resize(ratatui::layout::Rect::new(0, 0, w, h_))
            .unwrap();
        let _ = h.text();
        h.press(KeyCode::Char('?'));
        let _ = h.text();
        h.press(KeyCode::Esc);
        h.press(KeyCode::Char('e'));
        let _ = h.text();
        h.press(KeyCode::Esc);
    }
}

#[test]
fn the_key_table_in_docs_tui_lists_every_binding() {
    let page =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/tui.md")).unwrap();
    for binding in bumpsim::tui::keys::BINDINGS {
        let row = format!("| `{}` | {} |", binding.keys_label(), binding.help);
        assert!(page.contains(&row), "docs/tui.md lacks the row {row}");
    }
}

#[test]
fn the_front_page_shows_ten_keys_each_a_binding() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let rows: Vec<String> = bumpsim::tui::keys::BINDINGS
        .iter()
        .map(|binding| format!("| `{}` | {} |", binding.keys_label(), binding.help))
        .collect();
    let shown: Vec<&str> = readme
        .lines()
        .filter(|line| line.starts_with("| `"))
        .collect();
    assert_eq!(shown.len(), 10, "{shown:#?}");
    for line in shown {
        assert!(rows.iter().any(|row| row == line), "not a binding: {line}");
    }
}

/// Marks A and E beside the selected C.
fn three_vehicles(h: &mut Harness) {
    h.press(KeyCode::Up); // A
    h.press(KeyCode::Char(' '));
    h.press(KeyCode::Down);
    h.press(KeyCode::Down);
    h.press(KeyCode::Down); // E
    h.press(KeyCode::Char(' '));
    h.press(KeyCode::Up);
    h.press(KeyCode::Up); // back to C
    assert_eq!(h.app.vehicle().name, "C");
    let names: Vec<&str> = h
        .app
        .simulation
        .shown
        .iter()
        .map(|(s, _)| s.vehicle.name.as_str())
        .collect();
    assert_eq!(
        names,
        ["A", "E", "C"],
        "marked vehicles first, the selected one last"
    );
}

/// The comparison table's row of a vehicle: a mark (✗ for a vehicle off the road or on a
/// stop, else blank), the name, the numbers.
fn table_row<'a>(text: &'a str, name: &str) -> Option<&'a str> {
    text.lines().flat_map(|l| l.split('│')).find(|cell| {
        ["  ", "✗ "]
            .iter()
            .any(|mark| cell.starts_with(&format!("{mark}{name} ")))
            && cell.contains('.')
    })
}

#[test]
fn three_vehicles_overlaid_at_120x40_and_80x24() {
    for (w, hgt) in [(120, 40), (80, 24)] {
        let mut h = Harness::new(w, hgt);
        three_vehicles(&mut h);
        let text = h.text();
        // The comparison table holds every vehicle's numbers, from the library.
        for (scenario, response) in &h.app.simulation.shown {
            let p = response.peaks;
            let row = table_row(&text, &scenario.vehicle.name).unwrap_or_else(|| panic!("{text}"));
            assert!(
                row.contains(&format!("{:.2}", p.vertical_acceleration.value)),
                "{row}"
            );
            assert!(
                row.contains(&format!("{:.1}", p.rear_compression.value * 1e3)),
                "{row}"
            );
        }
        // The list marks the compared vehicles (A and E) with a dot in their chart colour (at
        // 80×24 the list scrolls and shows A only).
        let names: &[&str] = if w == 120 { &["A", "E"] } else { &["A"] };
        for name in names {
            assert!(text.contains(&format!("│• {name}   ")), "{text}");
        }
        insta::assert_snapshot!(format!("three_vehicles_{w}x{hgt}"), h.frame());
    }
}

#[test]
fn the_worst_value_of_each_column_is_highlighted() {
    let mut h = Harness::with_options(
        120,
        40,
        Options {
            no_color: true,
            ..Options::default()
        },
    );
    three_vehicles(&mut h);
    let buffer = h.frame().buffer().clone();
    let values: Vec<[f64; 4]> = h
        .app
        .simulation
        .shown
        .iter()
        .map(|(_, r)| r.peaks.values())
        .collect();
    // Find the table row of each vehicle and check the emphasis of its acceleration cell.
    let worst_accel = values
        .iter()
        .map(|v| v[0])
        .fold(f64::NEG_INFINITY, f64::max);
    for ((scenario, _), v) in h.app.simulation.shown.iter().zip(&values) {
        let value = format!("{:.2}", v[0]);
        let (x, y) = (0..40u16)
            .find_map(|y| {
                let row: Vec<String> = (0..120u16)
                    .map(|x| buffer[(x, y)].symbol().to_string())
                    .collect();
                let line = row.concat();
                let cell = table_row(&line, &scenario.vehicle.name)?;
                // The column of the acceleration in the row, in cells.
                let start = line.find(cell)?;
                let at = start + cell.find(&value)?;
                Some((line[..at].chars().count() as u16, y))
            })
            .expect("a table row");
        let cell = &buffer[(x + 1, y)]; // inside the acceleration column
        assert_eq!(
            cell.modifier.contains(Modifier::UNDERLINED),
            v[0] == worst_accel,
            "{}",
            scenario.vehicle.name
        );
    }
}

#[test]
fn sweep_view_at_120x40() {
    let mut h = Harness::new(120, 40);
    three_vehicles(&mut h);
    h.press(KeyCode::Char('2'));
    let Some((_, bumpsim::tui::worker::AnalysisResult::Sweep(series, _, _))) = &h.app.studies.shown
    else {
        panic!()
    };
    assert_eq!(series.len(), 3);
    assert_eq!(series[0].len(), 91);
    // Each point is the library's peak for that speed.
    let (scenario, _) = &h.app.simulation.shown[0];
    let mut at_70 = scenario.clone();
    at_70.speed_mps = 70.0 / 3.6;
    assert_eq!(series[0][60].value, 70.0);
    assert_eq!(
        series[0][60].peaks,
        bumpsim::simulate(&at_70).unwrap().peaks
    );
    insta::assert_snapshot!("sweep_speed_120x40", h.frame());
    h.press(KeyCode::Char('v')); // bump height
    h.press(KeyCode::Char('p')); // pitch
    let text = h.text();
    assert!(
        text.contains("max |pitch| (deg) against height (m)"),
        "{text}"
    );
    insta::assert_snapshot!("sweep_height_pitch_120x40", h.frame());
}

#[test]
fn sweep_view_at_80x24() {
    let mut h = Harness::new(80, 24);
    h.press(KeyCode::Char('2'));
    insta::assert_snapshot!("sweep_speed_80x24", h.frame());
}

#[test]
fn sensitivity_view_at_120x40_and_80x24() {
    for (w, hgt) in [(120, 40), (80, 24)] {
        let mut h = Harness::new(w, hgt);
        h.press(KeyCode::Char('3'));
        let Some((_, bumpsim::tui::worker::AnalysisResult::Sensitivity(analysis))) =
            &h.app.studies.shown
        else {
            panic!()
        };
        let top = analysis.sorted_by(bumpsim::Signal::VerticalAcceleration)[0].clone();
        let text = h.text();
        assert!(
            text.contains(&format!("{:+.2}", top.plus_pct.unwrap()[0])),
            "{text}"
        );
        insta::assert_snapshot!(format!("sensitivity_{w}x{hgt}"), h.frame());
    }
}

#[test]
fn validation_view_shows_table_3_and_the_selected_case() {
    let mut h = Harness::new(120, 40);
    h.press(KeyCode::Char('4'));
    assert_eq!(
        h.app.vehicle().name,
        "D",
        "the measured car's category is selected"
    );
    let Some((_, bumpsim::tui::worker::AnalysisResult::Validation(report))) = &h.app.studies.shown
    else {
        panic!()
    };
    // The same numbers as the library's evaluation of the embedded table.
    let table = bumpsim::presets::paper_table3().unwrap();
    let expected = bumpsim::model::studies::validation::evaluate(
        &table.rows,
        &bumpsim::presets::vehicle("D").unwrap(),
        &Default::default(),
        &mut Simulator::new(),
    )
    .unwrap();
    assert_eq!(report.summary, expected.summary);
    let first = expected.rows[0].simulated_mps2;
    assert!(h.text().contains(&format!("{first:.3}")));
    h.press(KeyCode::Char(']'));
    h.press(KeyCode::Char(']'));
    assert_eq!(h.app.validation.row, 2);
    let text = h.text();
    assert!(text.contains("10 × 90 cm at 70 km/h"), "{text}");
    insta::assert_snapshot!("validation_120x40", h.frame());
    // The filter key re-runs the table with the low-pass.
    h.press(KeyCode::Char('f'));
    assert_eq!(h.app.validation.lowpass, Some(30.0));
    let Some((_, bumpsim::tui::worker::AnalysisResult::Validation(filtered))) =
        &h.app.studies.shown
    else {
        panic!()
    };
    assert_eq!(filtered.options.lowpass_hz, Some(30.0));
    assert!(filtered.rows[0].simulated_mps2 < first);
}

#[test]
fn validation_view_at_80x24() {
    let mut h = Harness::new(80, 24);
    h.press(KeyCode::Char('4'));
    insta::assert_snapshot!("validation_80x24", h.frame());
}

#[test]
fn a_flat_top_with_enveloping_shows_the_bump_and_the_tyre_profile() {
    let mut h = Harness::new(120, 40);
    h.press(KeyCode::Tab); // inputs
    h.press(KeyCode::Up); // from length up to shape
    for _ in 0..3 {
        h.press(KeyCode::Right); // parabolic, cosine, flat-top
    }
    assert_eq!(h.app.inputs.values.bump.shape(), bumpsim::Shape::FlatTop);
    while h.app.inputs.field != bumpsim::tui::app::Field::Enveloping {
        h.press(KeyCode::Down);
    }
    h.press(KeyCode::Enter);
    let (scenario, response) = h.app.simulation.selected().cloned().unwrap();
    assert!(scenario.enveloping);
    assert_eq!(response, bumpsim::simulate(&scenario).unwrap());
    // The bump itself is drawn beside the profile the tyre sees.
    let (raw_front, _) = h.app.simulation.raw_road.clone().expect("the raw profile");
    assert_eq!(raw_front, scenario.raw_road_at(&response.t_s).unwrap().0);
    let text = h.text();
    assert!(
        text.contains("flat-top") && text.contains("rolling"),
        "{text}"
    );
    insta::assert_snapshot!("flat_top_enveloping_120x40", h.frame());
}

/// Selects D and types the 10 × 90 cm module at 50 km/h, on which its wheels leave the road.
fn d_on_the_90cm_module(h: &mut Harness) {
    h.press(KeyCode::Down); // D
    h.press(KeyCode::Tab);
    use bumpsim::tui::app::Field::Dimension;
    h.set(Dimension(bumpsim::InputKey::LengthM), "90cm");
    h.set(Dimension(bumpsim::InputKey::HeightM), "10cm");
    assert_eq!(
        (
            h.app.inputs.values.bump.length_m(),
            h.app.inputs.values.bump.height_m()
        ),
        (0.9, 0.1)
    );
}

#[test]
fn a_lift_off_warning_is_shown_and_marked_on_the_charts() {
    let mut h = Harness::new(120, 40);
    d_on_the_90cm_module(&mut h);
    let assessment = h.app.simulation.selected_assessment().cloned().unwrap();
    let (scenario, response) = h.app.simulation.selected().cloned().unwrap();
    assert_eq!(
        assessment,
        bumpsim::assess(&scenario.vehicle, &response),
        "the library's assessment"
    );
    let front = &assessment.safety.front;
    assert!(front.airborne_s > 0.0 && !front.airborne.is_empty());
    let text = h.text();
    assert!(
        text.contains(&format!(
            "! front wheel off road {:.0} ms",
            front.airborne_s * 1e3
        )),
        "{text}"
    );
    let band = assessment.comfort.band.to_string();
    let first_words: Vec<&str> = band.split_whitespace().take(2).collect();
    assert!(
        text.contains(&first_words.join(" ")),
        "the comfort band {band}: {text}"
    );
    // The stretches are drawn in the theme's error colour on the front compression chart.
    let buffer = h.frame().buffer().clone();
    let red = buffer
        .content
        .iter()
        .filter(|c| c.fg == ratatui::style::Color::Red)
        .count();
    assert!(red > 0);
    insta::assert_snapshot!("lift_off_warning_120x40", h.frame());
}

#[test]
fn the_tyre_load_charts_are_one_key_away() {
    let mut h = Harness::new(100, 30);
    d_on_the_90cm_module(&mut h);
    h.press(KeyCode::Char('t'));
    let text = h.text();
    assert!(
        text.contains("Front tyre load (× static)") && text.contains("Rear tyre load"),
        "{text}"
    );
    insta::assert_snapshot!("tyre_loads_100x30", h.frame());
    h.press(KeyCode::Char('t'));
    assert!(h.text().contains("Front compression"));
}

#[test]
fn the_contact_mode_is_a_toggle() {
    let mut h = Harness::new(100, 30);
    d_on_the_90cm_module(&mut h);
    while h.app.inputs.field != bumpsim::tui::app::Field::Contact {
        h.press(KeyCode::Down);
    }
    h.press(KeyCode::Enter);
    let (scenario, response) = h.app.simulation.selected().cloned().unwrap();
    assert_eq!(scenario.tyre_contact, bumpsim::TyreContact::Unilateral);
    assert!(
        !response.contact_events.is_empty(),
        "the wheels fly and land"
    );
    assert!(h.text().contains("unilateral"));
}

fn with_vehicles_dir(width: u16, height: u16, dir: &std::path::Path) -> Harness {
    Harness::with_options(
        width,
        height,
        Options {
            vehicles_dir: Some(dir.to_path_buf()),
            ..Options::default()
        },
    )
}

fn ctrl_s(h: &mut Harness) {
    h.press_with(KeyCode::Char('s'), KeyModifiers::CONTROL);
}

/// A file named like the custom vehicle's, already in the directory.
fn plant_c_custom(dir: &std::path::Path) -> String {
    let mut other = bumpsim::presets::vehicle("D").unwrap();
    other.name = "C-custom".into();
    other.description = "someone else's car".into();
    let text = bumpsim::presets::vehicle_to_toml(&other);
    std::fs::write(dir.join("C-custom.toml"), &text).unwrap();
    text
}

#[test]
fn saving_over_an_existing_file_asks_first() {
    let dir = tempfile::tempdir().unwrap();
    let planted = plant_c_custom(dir.path());
    let existing = dir.path().join("C-custom.toml");
    // 40 rows: the form's parameter rows (with the full vehicle's) and the status line below.
    let mut h = with_vehicles_dir(100, 40, dir.path());
    h.press(KeyCode::Char('e'));
    ctrl_s(&mut h);
    let prompt = h
        .app
        .form()
        .and_then(|f| f.prompt.clone())
        .expect("the form asks");
    assert_eq!(prompt.path, existing);
    assert_eq!(std::fs::read_to_string(&existing).unwrap(), planted);
    let text = h.text();
    assert!(
        text.contains("C-custom.toml exists in the vehicles directory: replace it?"),
        "{text}"
    );
    assert!(
        text.contains("o overwrite · r save as C-custom-2.toml · Esc cancel"),
        "{text}"
    );
    assert!(
        text.contains("o overwrite  r save as new  Esc/n cancel"),
        "the footer has the same keys: {text}"
    );
    insta::assert_snapshot!("overwrite_prompt_100x40", h.frame());

    // Keys that mean something elsewhere do nothing here; Esc cancels and writes nothing.
    h.press(KeyCode::Char('q'));
    h.press(KeyCode::Down);
    assert!(h.app.form().is_some_and(|f| f.prompt.is_some()) && !h.app.should_quit);
    h.press(KeyCode::Esc);
    assert!(h.app.form().is_none_or(|f| f.prompt.is_none()));
    assert!(h.app.overlay.is_some(), "the form stays open");
    assert_eq!(std::fs::read_to_string(&existing).unwrap(), planted);
    assert!(
        h.text()
            .contains("not saved: C-custom.toml is kept as it was")
    );

    // r: the vehicle takes the free name and its own file.
    ctrl_s(&mut h);
    h.press(KeyCode::Char('r'));
    assert!(h.app.form().is_none_or(|f| f.prompt.is_none()));
    assert_eq!(h.app.vehicle().name, "C-custom-2");
    let renamed = dir.path().join("C-custom-2.toml");
    assert_eq!(
        bumpsim::presets::load_vehicle_file(&renamed).unwrap(),
        *h.app.vehicle()
    );
    assert_eq!(std::fs::read_to_string(&existing).unwrap(), planted);
    let notice = h.app.notice.clone().unwrap();
    assert!(
        !notice.is_error && notice.text == format!("saved {}", renamed.display()),
        "{notice:?}"
    );
    assert!(
        h.text().contains("C-custom-2.toml"),
        "the file name is shown"
    );

    // Saving again asks again (the file is there now); o replaces it.
    let row = bumpsim::tui::app::Form::TEXT_ROWS
        + bumpsim::PARAMETERS
            .iter()
            .position(|p| p.key == "sprung_mass_kg")
            .unwrap();
    for _ in 0..row {
        h.press(KeyCode::Down);
    }
    h.press(KeyCode::Enter);
    for _ in 0..6 {
        h.press(KeyCode::Backspace);
    }
    h.type_text("1000");
    h.press(KeyCode::Enter);
    ctrl_s(&mut h);
    let prompt = h.app.form().and_then(|f| f.prompt.clone()).unwrap();
    assert_eq!(prompt.path, renamed);
    assert_eq!(
        prompt.alternative.as_ref().map(|(_, file)| file.as_str()),
        Some("C-custom-3.toml")
    );
    h.press(KeyCode::Char('o'));
    assert!(h.app.form().is_none_or(|f| f.prompt.is_none()));
    let reloaded = bumpsim::presets::load_vehicle_file(&renamed).unwrap();
    assert_eq!(reloaded.sprung_mass_kg, 1000.0);
    assert_eq!(reloaded, *h.app.vehicle());
    assert_eq!(std::fs::read_to_string(&existing).unwrap(), planted);
    // One list entry per file.
    let files: Vec<_> = h
        .app
        .vehicles
        .entries
        .iter()
        .filter(|e| matches!(&e.origin, bumpsim::tui::app::Origin::File(p) if *p == renamed))
        .collect();
    assert_eq!(files.len(), 1);
    let mut names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["C-custom-2.toml", "C-custom.toml"],
        "no temporary file"
    );
}

#[test]
fn the_overwrite_question_is_visible_on_a_small_screen() {
    let dir = tempfile::tempdir().unwrap();
    plant_c_custom(dir.path());
    let mut h = with_vehicles_dir(80, 24, dir.path());
    h.press(KeyCode::Char('e'));
    ctrl_s(&mut h);
    let text = h.text();
    assert!(
        text.contains("C-custom.toml exists in the vehicles directory"),
        "{text}"
    );
    assert!(
        text.contains("o overwrite · r save as C-custom-2.toml"),
        "{text}"
    );
}

#[test]
fn a_unicode_name_is_saved_under_a_readable_file_name() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = with_vehicles_dir(100, 40, dir.path());
    h.press(KeyCode::Char('e'));
    h.press(KeyCode::Enter); // the name row
    for _ in 0..20 {
        h.press(KeyCode::Backspace);
    }
    h.type_text("名前");
    h.press(KeyCode::Enter);
    ctrl_s(&mut h);
    let path = dir.path().join("名前.toml");
    assert_eq!(
        bumpsim::presets::load_vehicle_file(&path).unwrap(),
        *h.app.vehicle()
    );
    assert!(h.text().contains("名前.toml"));
}

#[test]
fn control_characters_in_a_vehicle_file_are_shown_escaped() {
    let dir = tempfile::tempdir().unwrap();
    let mut v = bumpsim::presets::vehicle("E").unwrap();
    v.name = "bad\u{1b}[2J\u{7}".into();
    v.description = "rings\u{7} the bell".into();
    std::fs::write(
        dir.path().join("bad.toml"),
        bumpsim::presets::vehicle_to_toml(&v),
    )
    .unwrap();
    let mut h = with_vehicles_dir(120, 40, dir.path());
    let text = h.text();
    assert!(text.contains("+bad\\u{1b}[2J\\u{7} "), "{text}");
    assert!(text.contains("rings\\u{7} the"), "{text}");
    // Selected, its name heads the peaks.
    while h.app.vehicle().name != v.name {
        h.press(KeyCode::Down);
    }
    let text = h.text();
    assert!(
        text.contains("safe · bad\\u{1b}[2J\\u{7} at 50 km/h"),
        "{text}"
    );
    assert!(!text.contains('\u{1b}') && !text.contains('\u{7}'));
}

/// The inputs pane's preset field stepped with → until the named bump preset is chosen.
fn choose_preset(h: &mut Harness, name: &str) {
    h.app.focus = bumpsim::tui::app::Focus::Inputs;
    while h.app.inputs.field != bumpsim::tui::app::Field::Preset {
        h.press(KeyCode::Up);
    }
    for _ in 0..40 {
        if h.app.inputs.values.preset.as_deref() == Some(name) {
            return;
        }
        h.press(KeyCode::Right);
    }
    panic!("no preset {name}");
}

#[test]
fn the_verdict_is_never_hidden_at_80x24() {
    // es-crossing-30 driven at 50 km/h: the safety warnings come first, folded into
    // "+N more" when they do not all fit, and the title carries the verdict.
    let mut h = Harness::new(80, 24);
    choose_preset(&mut h, "es-crossing-30");
    let assessment = h.app.simulation.selected_assessment().cloned().unwrap();
    // One warning per wheel and kind (off the road, bump stop, rebound stop), however many
    // times it happened.
    let mut kinds: Vec<String> = assessment
        .safety
        .warnings()
        .iter()
        .map(|w| format!("{:?}{:?}", w.wheel, w.kind))
        .collect();
    kinds.sort();
    kinds.dedup();
    let warnings = kinds.len();
    assert!(
        warnings >= 2,
        "the preset at 50 km/h strikes stops or lifts wheels"
    );
    let text = h.text();
    let title = format!("✗ {warnings} warnings ·");
    assert!(text.contains(&title), "{text}");
    assert!(
        text.contains("! front") || text.contains("! rear"),
        "{text}"
    );
    insta::assert_snapshot!("es_crossing_30_at_50_80x24", h.frame());
}

#[test]
fn six_compared_vehicles_each_show_their_verdict() {
    // D over the 90 cm module lifts a wheel; with five others marked, the comparison's title
    // counts the unsafe ones and each unsafe row is marked ✗.
    let mut h = Harness::new(120, 40);
    d_on_the_90cm_module(&mut h);
    h.app.focus = bumpsim::tui::app::Focus::Vehicles;
    for _ in 0..6 {
        h.press(KeyCode::Up);
    }
    // A, C, E and the custom copy marked beside the selected D.
    for _ in 0..5 {
        if h.app.vehicle().name != "D" {
            h.press(KeyCode::Char(' '));
        }
        h.press(KeyCode::Down);
    }
    while h.app.vehicle().name != "D" {
        h.press(KeyCode::Up);
    }
    let shown = h.app.simulation.shown.len();
    assert!(shown >= 4, "{shown} vehicles compared");
    let unsafe_count = h
        .app
        .simulation
        .assessments
        .iter()
        .filter(|a| !a.safety.warnings().is_empty())
        .count();
    assert!(unsafe_count >= 1);
    let text = h.text();
    assert!(
        text.contains(&format!("✗ {unsafe_count} of {shown} unsafe")),
        "{text}"
    );
    assert!(
        table_row(&text, "D").is_some_and(|r| r.starts_with('✗')),
        "{text}"
    );
    insta::assert_snapshot!("compare_with_lift_off_120x40", h.frame());
}

// Quitting, resetting, the session, the mouse and the ASCII fallback.

use bumpsim::tui::app::Focus;
use bumpsim::tui::session::{self, Session};
use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};
use ratatui::layout::Rect;

/// The app with a session directory of its own (never the user's).
fn with_state_dir(width: u16, height: u16, state: &std::path::Path, fresh: bool) -> Harness {
    Harness::with_options(
        width,
        height,
        Options {
            state_dir: Some(state.to_path_buf()),
            fresh,
            ..Options::default()
        },
    )
}

/// Opens the form on a copy of C and types a new sprung mass, applied.
fn edit_custom(h: &mut Harness) {
    h.press(KeyCode::Char('e'));
    for _ in 0..4 {
        h.press(KeyCode::Down); // sprung mass
    }
    h.press(KeyCode::Enter);
    h.type_text("1200");
    h.press(KeyCode::Enter);
    assert_eq!(h.app.vehicle().sprung_mass_kg, 1200.0);
}

#[test]
fn quitting_with_nothing_unsaved_is_immediate() {
    let mut h = Harness::new(80, 24);
    h.press(KeyCode::Char('q'));
    assert!(h.app.should_quit && h.app.quit.is_none());
    let mut h = Harness::new(80, 24);
    // A field opened for typing but left as it was loses nothing either.
    h.press(KeyCode::Tab);
    h.press(KeyCode::Enter);
    h.press_with(KeyCode::Char('c'), KeyModifiers::CONTROL);
    assert!(h.app.should_quit);
}

#[test]
fn a_typed_value_not_applied_is_asked_about_and_can_be_kept() {
    for size in [(80, 24), (100, 30)] {
        let mut h = Harness::new(size.0, size.1);
        h.press(KeyCode::Tab);
        h.press(KeyCode::Down);
        h.press(KeyCode::Down); // speed
        h.type_text("35");
        h.press_with(KeyCode::Char('c'), KeyModifiers::CONTROL);
        assert!(!h.app.should_quit, "Ctrl-C asks first");
        let prompt = h.app.quit.clone().expect("the prompt");
        assert_eq!(prompt.unsaved.len(), 1);
        assert!(prompt.unsaved[0].contains("`35`"), "{prompt:?}");
        let name = format!("quit_prompt_typed_{}x{}", size.0, size.1);
        insta::assert_snapshot!(name, h.frame());
        // Esc stays, with the typing intact; `s` applies it and quits.
        h.press(KeyCode::Esc);
        assert!(h.app.quit.is_none() && !h.app.should_quit);
        assert_eq!(h.app.inputs.editor.as_ref().unwrap().text, "35");
        h.press_with(KeyCode::Char('c'), KeyModifiers::CONTROL);
        h.press(KeyCode::Char('s'));
        assert!(h.app.should_quit);
        assert!((h.app.inputs.values.speed_kmh - 35.0).abs() < 1e-9);
    }
}

#[test]
fn an_edited_vehicle_is_asked_about_then_saved_or_discarded() {
    let dir = tempfile::tempdir().unwrap();
    for size in [(80, 24), (100, 30)] {
        let mut h = with_vehicles_dir(size.0, size.1, dir.path());
        edit_custom(&mut h);
        h.press(KeyCode::Esc); // close the form
        h.press(KeyCode::Char('q'));
        let prompt = h.app.quit.clone().expect("q asks first");
        assert!(prompt.unsaved[0].contains("C-custom"), "{prompt:?}");
        let name = format!("quit_prompt_vehicle_{}x{}", size.0, size.1);
        insta::assert_snapshot!(name, h.frame());
        // Keys of the main screen do nothing while it asks.
        h.press(KeyCode::Char('2'));
        assert_eq!(h.app.tab, bumpsim::tui::app::Tab::Simulation);
        h.press(KeyCode::Char('d'));
        assert!(h.app.should_quit, "d discards and quits");
        assert!(!dir.path().join("C-custom.toml").exists());
    }
    let mut h = with_vehicles_dir(100, 30, dir.path());
    edit_custom(&mut h);
    h.press(KeyCode::Char('q')); // closes the form
    h.press(KeyCode::Char('q'));
    h.press(KeyCode::Char('s'));
    assert!(h.app.should_quit, "s saves and quits");
    let saved = bumpsim::presets::load_vehicle_file(&dir.path().join("C-custom.toml")).unwrap();
    assert_eq!(saved.sprung_mass_kg, 1200.0);
    // Ctrl-C twice quits at once.
    let mut h = with_vehicles_dir(100, 30, tempfile::tempdir().unwrap().path());
    edit_custom(&mut h);
    h.press_with(KeyCode::Char('c'), KeyModifiers::CONTROL);
    assert!(!h.app.should_quit);
    h.press_with(KeyCode::Char('c'), KeyModifiers::CONTROL);
    assert!(h.app.should_quit);
}

#[test]
fn save_and_quit_stays_when_the_file_exists_or_cannot_be_written() {
    let dir = tempfile::tempdir().unwrap();
    plant_c_custom(dir.path());
    let mut h = with_vehicles_dir(100, 30, dir.path());
    edit_custom(&mut h);
    h.press(KeyCode::Char('q')); // closes the form
    h.press(KeyCode::Char('q'));
    h.press(KeyCode::Char('s'));
    assert!(
        !h.app.should_quit,
        "an existing file is never replaced unasked"
    );
    assert!(h.app.form().and_then(|f| f.prompt.as_ref()).is_some());
    assert!(h.app.notice.as_ref().unwrap().text.starts_with("not quit"));
    // No vehicles directory: nothing to save to, so it says so and stays.
    let mut h = Harness::new(100, 30);
    edit_custom(&mut h);
    h.press(KeyCode::Esc);
    h.press(KeyCode::Char('q'));
    h.press(KeyCode::Char('s'));
    assert!(!h.app.should_quit);
    let notice = h.app.notice.clone().unwrap();
    assert!(
        notice.is_error && notice.text.contains("vehicles directory"),
        "{notice:?}"
    );
}

#[test]
fn the_working_copy_never_reads_like_its_saved_file() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = with_vehicles_dir(100, 30, dir.path());
    edit_custom(&mut h);
    h.press(KeyCode::Esc);
    assert!(h.text().contains("*C-custom (edited)"), "{}", h.text());
    h.press(KeyCode::Char('e'));
    ctrl_s(&mut h);
    h.press(KeyCode::Esc);
    let text = h.text();
    assert!(text.contains("+C-custom compact"), "{text}");
    assert!(text.contains("*C-custom (copy)"), "{text}");
    assert!(h.app.unsaved().is_empty(), "saved: nothing to ask about");
}

#[test]
fn r_resets_a_field_and_shift_r_the_scenario() {
    let mut h = Harness::new(100, 30);
    h.press(KeyCode::Down); // D
    h.press(KeyCode::Char(' ')); // mark D
    h.press(KeyCode::Tab);
    h.press(KeyCode::Right); // length 4.1 m
    h.press(KeyCode::Down);
    h.press(KeyCode::Right); // height 7 cm
    h.press(KeyCode::Char('r'));
    let values = &h.app.inputs.values;
    assert_eq!(values.bump.height_m(), 0.06, "the height is back");
    assert!(
        (values.bump.length_m() - 4.1).abs() < 1e-9,
        "the length stays"
    );
    h.press(KeyCode::Down); // speed
    h.press(KeyCode::Left);
    h.press(KeyCode::Char('R'));
    assert_eq!(h.app.inputs.values, bumpsim::tui::app::Inputs::default());
    assert_eq!(h.app.vehicle().name, "C");
    assert!(h.app.vehicles.marked.iter().all(|m| !m));
    assert_eq!(h.app.simulation.shown.len(), 1, "recomputed");
}

#[test]
fn the_session_is_restored_as_it_was_left() {
    let state = tempfile::tempdir().unwrap();
    let mut h = with_state_dir(100, 30, state.path(), false);
    edit_custom(&mut h);
    h.press(KeyCode::Esc);
    h.press(KeyCode::Up); // E
    h.press(KeyCode::Char(' '));
    h.press(KeyCode::Up); // D
    h.press(KeyCode::Tab);
    h.press(KeyCode::Up); // shape
    h.press(KeyCode::Right); // parabolic
    h.press(KeyCode::Down);
    h.press(KeyCode::Down);
    h.press(KeyCode::Down); // speed
    h.type_text("42");
    h.press(KeyCode::Enter);
    h.press(KeyCode::Esc); // back to the list: digits switch views there
    h.press(KeyCode::Char('3'));
    h.press(KeyCode::Char(']'));
    h.press(KeyCode::Tab);
    let before = h.app.session();
    let path = h.app.save_session().unwrap().unwrap();
    assert_eq!(path, state.path().join(session::FILE_NAME));
    let h2 = with_state_dir(100, 30, state.path(), false);
    assert_eq!(h2.app.notice, None, "restored without a complaint");
    assert_eq!(h2.app.session(), before);
    assert_eq!(h2.app.vehicle().name, "D");
    assert!((h2.app.inputs.values.speed_kmh - 42.0).abs() < 1e-9);
    assert_eq!(h2.app.tab, bumpsim::tui::app::Tab::Sensitivity);
    assert_eq!(h2.app.focus, Focus::Inputs);
    assert!(
        h2.app.vehicles.custom_unsaved(),
        "the unsaved edits are still unsaved"
    );
    // --fresh starts from the defaults, and the file stays for the next start.
    let fresh = with_state_dir(100, 30, state.path(), true);
    assert_eq!(fresh.app.vehicle().name, "C");
    assert_eq!(
        fresh.app.inputs.values,
        bumpsim::tui::app::Inputs::default()
    );
    let text = std::fs::read_to_string(&path).unwrap();
    assert_eq!(Session::parse(&text, &path).unwrap(), before);
}

#[test]
fn a_corrupt_or_unreadable_session_is_reported_and_ignored() {
    let state = tempfile::tempdir().unwrap();
    let path = state.path().join(session::FILE_NAME);
    for text in [
        "version = 1\nselected = [",
        "version = 99\n",
        "\u{0}\u{1}garbage",
        "",
    ] {
        std::fs::write(&path, text).unwrap();
        let mut h = with_state_dir(100, 30, state.path(), false);
        let notice = h.app.notice.clone().expect("said in the status line");
        assert!(notice.is_error, "{notice:?}");
        assert!(notice.text.contains("session.toml"), "{notice:?}");
        assert_eq!(h.app.inputs.values, bumpsim::tui::app::Inputs::default());
        assert!(h.text().contains("last session ignored"));
    }
    // A directory where the file should be is unreadable too; quitting still works.
    std::fs::remove_file(&path).unwrap();
    std::fs::create_dir(&path).unwrap();
    let mut h = with_state_dir(80, 24, state.path(), false);
    assert!(
        h.app
            .notice
            .as_ref()
            .unwrap()
            .text
            .contains("not a regular file")
    );
    h.press(KeyCode::Char('q'));
    assert!(h.app.should_quit);
    assert!(
        h.app.save_session().unwrap().is_err(),
        "reported, not a panic"
    );
}

#[test]
fn a_session_value_that_no_longer_fits_is_dropped_and_the_rest_restored() {
    let state = tempfile::tempdir().unwrap();
    let h = with_state_dir(100, 30, state.path(), false);
    let mut stale = h.app.session();
    stale.selected = session::VehicleRef::File("/nowhere/gone.toml".into());
    stale.scenario.speed_kmh = 900.0;
    stale.view.tab = "sweep".into();
    session::save(state.path(), &stale).unwrap();
    let h = with_state_dir(100, 30, state.path(), false);
    let notice = h.app.notice.clone().unwrap();
    assert!(notice.text.contains("gone.toml"), "{notice:?}");
    assert!(notice.text.contains("speed"), "{notice:?}");
    assert_eq!(h.app.vehicle().name, "C");
    assert_eq!(h.app.inputs.values.speed_kmh, 50.0);
    assert_eq!(
        h.app.tab,
        bumpsim::tui::app::Tab::Sweep,
        "the rest is restored"
    );
}

#[test]
fn the_configuration_sets_the_start_and_what_a_reset_goes_back_to() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("config.toml");
    let settings = bumpsim::config::parse(
        "vehicle = \"E\"\nbump = \"es-crossing-30\"\nspeed = \"20 km/h\"\n",
        &config,
        None,
    )
    .unwrap();
    let mut h = Harness::with_options(
        100,
        30,
        Options {
            settings,
            ..Options::default()
        },
    );
    assert_eq!(h.app.vehicle().name, "E");
    assert_eq!(
        h.app.inputs.values.preset.as_deref(),
        Some("es-crossing-30")
    );
    assert_eq!(h.app.inputs.values.speed_kmh, 20.0);
    h.press(KeyCode::Up);
    h.press(KeyCode::Tab);
    h.press(KeyCode::Right);
    h.press(KeyCode::Char('R'));
    assert_eq!(h.app.vehicle().name, "E");
    assert_eq!(h.app.inputs.values.speed_kmh, 20.0);
    assert_eq!(
        h.app.inputs.values.preset.as_deref(),
        Some("es-crossing-30")
    );
}

fn mouse(kind: MouseEventKind, column: u16, row: u16) -> MouseEvent {
    MouseEvent {
        kind,
        column,
        row,
        modifiers: KeyModifiers::NONE,
    }
}

fn with_mouse(width: u16, height: u16) -> Harness {
    Harness::with_options(
        width,
        height,
        Options {
            mouse: true,
            ..Options::default()
        },
    )
}

impl Harness {
    fn areas(&self) -> view::Areas {
        let size = self.terminal.backend().buffer().area;
        view::Areas::new(Rect::new(0, 0, size.width, size.height), &self.app).unwrap()
    }

    fn mouse(&mut self, kind: MouseEventKind, column: u16, row: u16) -> bool {
        let areas = self.areas();
        let (changed, request) = self.app.handle_mouse(mouse(kind, column, row), &areas);
        self.run(request);
        changed
    }

    fn click(&mut self, column: u16, row: u16) -> bool {
        self.mouse(MouseEventKind::Down(MouseButton::Left), column, row)
    }
}

#[test]
fn without_mouse_the_mouse_does_nothing() {
    let mut h = Harness::new(100, 30);
    let areas = h.areas();
    assert!(!h.click(areas.vehicles.x + 3, areas.vehicles.y + 1));
    assert_eq!(h.app.vehicle().name, "C");
}

#[test]
fn a_click_selects_a_vehicle_a_field_and_a_tab() {
    for (width, height) in [(80, 24), (100, 30)] {
        let mut h = with_mouse(width, height);
        let areas = h.areas();
        // The first row inside the list's border is A.
        assert!(h.click(areas.vehicles.x + 3, areas.vehicles.y + 1));
        assert_eq!(h.app.vehicle().name, "A");
        assert_eq!(h.app.simulation.selected().unwrap().0.vehicle.name, "A");
        // A click on the border or below the last entry selects nothing new.
        h.click(areas.vehicles.x + 3, areas.vehicles.y);
        assert_eq!(h.app.vehicle().name, "A");
        // The inputs: the row of the speed.
        let fields = h.app.inputs.values.fields();
        let speed = fields
            .iter()
            .position(|f| *f == bumpsim::tui::app::Field::Speed)
            .unwrap();
        h.click(areas.inputs.x + 2, areas.inputs.y + 1 + speed as u16);
        assert_eq!(h.app.focus, Focus::Inputs);
        assert_eq!(h.app.inputs.field, bumpsim::tui::app::Field::Speed);
        // The wheel steps the selected value.
        h.mouse(
            MouseEventKind::ScrollUp,
            areas.inputs.x + 2,
            areas.inputs.y + 2,
        );
        assert_eq!(h.app.inputs.values.speed_kmh, 55.0);
        h.mouse(
            MouseEventKind::ScrollDown,
            areas.inputs.x + 2,
            areas.inputs.y + 2,
        );
        h.mouse(
            MouseEventKind::ScrollDown,
            areas.inputs.x + 2,
            areas.inputs.y + 2,
        );
        assert_eq!(h.app.inputs.values.speed_kmh, 45.0);
        // The wheel over the list moves the selection.
        h.mouse(
            MouseEventKind::ScrollDown,
            areas.vehicles.x + 2,
            areas.vehicles.y + 2,
        );
        assert_eq!(h.app.vehicle().name, "C");
        assert_eq!(h.app.focus, Focus::Vehicles);
        // The tabs at the right of the status line: find "Sweep" (or its number) on screen.
        let buffer = h.frame().buffer().clone();
        let status: String = (0..width)
            .map(|x| buffer[(x, areas.status.y)].symbol().to_string())
            .collect();
        let at = status.find("2 Sw").expect("the tabs are shown") as u16;
        h.click(at + 2, areas.status.y);
        assert_eq!(h.app.tab, bumpsim::tui::app::Tab::Sweep);
        h.click(0, areas.status.y);
        assert_eq!(h.app.tab, bumpsim::tui::app::Tab::Sweep, "not on a tab");
    }
}

#[test]
fn a_click_on_a_scrolled_list_picks_the_row_drawn_there() {
    // At 80×24 the list shows two vehicles at a time; with the custom one selected the list
    // is scrolled to its end.
    let mut h = with_mouse(80, 24);
    h.press(KeyCode::Down);
    h.press(KeyCode::Down);
    h.press(KeyCode::Down); // custom
    let areas = h.areas();
    let visible = (areas.vehicles.height - 2) as usize;
    let text = h.text();
    let first_shown = h.app.vehicles.entries.len() - visible;
    let name = &h.app.vehicles.entries[first_shown].vehicle.name.clone();
    assert!(text.contains(&format!("  {name}  ")), "{text}");
    h.click(areas.vehicles.x + 3, areas.vehicles.y + 1);
    assert_eq!(&h.app.vehicle().name, name);
}

#[test]
fn the_wheel_scrolls_the_help_and_clicks_never_drop_typing() {
    let mut h = with_mouse(80, 24);
    h.press(KeyCode::Char('?'));
    h.mouse(MouseEventKind::ScrollDown, 40, 12);
    h.mouse(MouseEventKind::ScrollDown, 40, 12);
    match &h.app.overlay {
        Some(bumpsim::tui::app::Overlay::Help(help)) => assert_eq!(help.offset, 2),
        other => panic!("{other:?}"),
    }
    h.press(KeyCode::Esc);
    h.press(KeyCode::Tab);
    h.type_text("7");
    let areas = h.areas();
    assert!(!h.click(areas.vehicles.x + 3, areas.vehicles.y + 1));
    assert_eq!(h.app.inputs.editor.as_ref().unwrap().text, "7");
    assert_eq!(h.app.vehicle().name, "C");
}

#[test]
fn a_click_on_a_chart_places_the_time_cursor_in_the_column_clicked() {
    for (width, height) in [(80, 24), (100, 30), (120, 40)] {
        let mut h = with_mouse(width, height);
        h.frame();
        let areas = h.areas();
        let charts = areas.charts;
        // The four charts tile the right of the screen under the scenario's name.
        assert_eq!(charts[0].chart.x, areas.right.x);
        assert_eq!(charts[3].chart.right(), areas.right.right());
        assert_eq!(charts[3].chart.bottom(), areas.right.bottom());
        // Each plot is where the chart draws: its vertical axis just left of it, its
        // horizontal axis just under it, their corner at the bottom left.
        let buffer = h.frame().buffer().clone();
        let cell = |x: u16, y: u16| buffer[(x, y)].symbol().to_string();
        for c in &charts {
            let p = c.plot;
            assert!(p.width > 10 && p.height > 2, "{p:?} at {width}×{height}");
            assert_eq!(cell(p.x - 1, p.y), "│", "y axis of {c:?}");
            assert_eq!(cell(p.x - 1, p.bottom()), "└", "corner of {c:?}");
            assert_eq!(cell(p.right() - 1, p.bottom()), "─", "x axis of {c:?}");
        }
        assert!(h.app.simulation.cursor_s.is_none());
        // A first click shows the cursor, and its readout under the charts (which makes them
        // shorter); a click on the pitch chart, a third of the way along its plot.
        let first = charts[0];
        assert!(h.click(first.plot.x + 1, first.plot.y + 1));
        assert!(h.app.simulation.cursor_s.is_some());
        h.frame();
        let charts = h.areas().charts;
        let pitch = charts[1];
        let column = pitch.plot.x + pitch.plot.width / 3;
        assert!(h.click(column, pitch.plot.y + 1));
        let t = h.app.simulation.cursor_s.expect("the cursor is placed");
        assert!(t > 0.0 && t < h.app.simulation.t_end(), "{t}");
        assert_eq!(h.app.vehicle().name, "C", "a chart is not a list");
        assert_eq!(h.app.focus, Focus::Vehicles);
        // The cursor is drawn in the column clicked, and on every other chart.
        let buffer = h.frame().buffer().clone();
        let cursor_rows = |x: u16, c: &view::simulation::ChartArea| {
            (c.plot.y..c.plot.bottom())
                .filter(|&y| buffer[(x, y)].symbol() == "│")
                .count()
        };
        assert!(
            cursor_rows(column, &pitch) * 2 >= usize::from(pitch.plot.height),
            "cursor in {column} of {pitch:?}"
        );
        for c in &charts {
            assert!(
                (c.plot.x..c.plot.right())
                    .any(|x| cursor_rows(x, c) * 2 >= usize::from(c.plot.height)),
                "a cursor in {c:?}"
            );
        }
        assert!(h.text().contains(&format!("t {t:.3} s")));
        // The last column is the end of the axis; the axis labels place nothing.
        let last = pitch.plot.right() - 1;
        h.click(last, pitch.plot.y + 1);
        assert_eq!(h.app.simulation.cursor_s, Some(h.app.simulation.t_end()));
        let before = h.app.simulation.cursor_s;
        assert!(!h.click(pitch.plot.x - 2, pitch.plot.y + 1));
        assert_eq!(h.app.simulation.cursor_s, before);
        // The keys move it from there.
        h.press(KeyCode::Char('['));
        assert!(h.app.simulation.cursor_s < before);
    }
}

#[test]
fn a_click_on_the_tyre_load_chart_and_in_a_comparison_places_the_cursor_too() {
    let mut h = with_mouse(80, 24);
    h.press(KeyCode::Char('c'));
    h.press(KeyCode::Char('t'));
    let areas = h.areas();
    // At 80×24 the comparison table takes the place of the lower charts.
    assert!(areas.charts[2].chart.is_empty() && areas.charts[3].chart.is_empty());
    let acc = areas.charts[0];
    assert!(h.click(acc.plot.x, acc.plot.y));
    assert_eq!(h.app.simulation.cursor_s, Some(0.0));
    let mut h = with_mouse(120, 40);
    h.press(KeyCode::Char('t'));
    let areas = h.areas();
    let rear = areas.charts[3];
    let buffer = h.frame().buffer().clone();
    assert_eq!(buffer[(rear.plot.x - 1, rear.plot.bottom())].symbol(), "└");
    let column = rear.plot.x + rear.plot.width / 2;
    assert!(h.click(column, rear.plot.y + 2));
    let buffer = h.frame().buffer().clone();
    assert!((rear.plot.y..rear.plot.bottom()).any(|y| buffer[(column, y)].symbol() == "│"));
}

/// A locale without UTF-8 draws in ASCII: the detection, then the frames.
#[test]
fn ascii_fallback_80x24_and_100x30() {
    use bumpsim::tui::theme::ascii_from_env;
    assert!(ascii_from_env(None, None, Some("C"), Some("xterm")));
    assert!(ascii_from_env(
        None,
        None,
        Some("en_GB.UTF-8"),
        Some("linux")
    ));
    assert!(!ascii_from_env(
        None,
        None,
        Some("en_GB.UTF-8"),
        Some("xterm")
    ));
    for (width, height) in [(80, 24), (100, 30)] {
        let mut h = Harness::with_options(
            width,
            height,
            Options {
                ascii: ascii_from_env(None, None, Some("POSIX"), Some("vt100")),
                ..Options::default()
            },
        );
        three_vehicles(&mut h);
        let text = h.text();
        assert!(text.is_ascii(), "{text}");
        insta::assert_snapshot!(format!("ascii_three_vehicles_{width}x{height}"), h.frame());
        h.press(KeyCode::Char('q'));
        assert!(h.app.should_quit);
    }
}

#[test]
fn ascii_and_unicode_cannot_both_be_forced() {
    let output = assert_cmd::Command::cargo_bin("bumpsim")
        .unwrap()
        .args(["--ascii", "--unicode"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("--ascii") && stderr.contains("--unicode"),
        "{stderr}"
    );
    // Each alone is accepted (without a terminal bumpsim prints the default table).
    for flag in ["--ascii", "--unicode", "--mouse", "--fresh"] {
        assert_cmd::Command::cargo_bin("bumpsim")
            .unwrap()
            .arg(flag)
            .env("BUMPSIM_STATE_DIR", tempfile::tempdir().unwrap().path())
            .assert()
            .success();
    }
}

/// The value a series has at the sample nearest `t`.
fn at(t_s: &[f64], series: &[f64], t: f64) -> f64 {
    let i = (0..t_s.len())
        .min_by(|&a, &b| (t_s[a] - t).abs().total_cmp(&(t_s[b] - t).abs()))
        .unwrap();
    series[i]
}

#[test]
fn the_time_cursor_reads_every_signal_the_loads_and_the_road() {
    for (w, hgt) in [(80, 24), (100, 30), (120, 40)] {
        let mut h = Harness::new(w, hgt);
        // The first press puts the cursor at the acceleration's peak; then two steps later.
        h.press(KeyCode::Char(']'));
        let (scenario, response) = h.app.simulation.selected().cloned().unwrap();
        let peak = response.peaks.vertical_acceleration;
        assert_eq!(h.app.simulation.cursor(), Some(peak.time_s));
        h.press(KeyCode::Char(']'));
        h.press(KeyCode::Char('}'));
        let t_end = h.app.simulation.t_end();
        let t = peak.time_s + t_end / 50.0 + t_end / 500.0;
        assert!((h.app.simulation.cursor().unwrap() - t).abs() < 1e-12);
        let readout = h.app.simulation.readout().unwrap();
        let assessment = bumpsim::assess(&scenario.vehicle, &response);
        let front_static = assessment.safety.front.static_load_n;
        let expected = [
            at(&response.t_s, &response.vertical_acceleration_mps2, t),
            at(&response.t_s, &response.pitch_deg, t),
            at(&response.t_s, &response.front_compression_m, t),
            at(&response.t_s, &response.rear_compression_m, t),
        ];
        assert_eq!(readout.signals, expected);
        assert_eq!(
            readout.load_ratio[0],
            at(&response.t_s, &assessment.front_tyre_load_n, t) / front_static
        );
        assert_eq!(
            readout.road_m[1],
            at(&response.t_s, &response.road_rear_m, t)
        );
        let text = h.text();
        for shown in [
            format!("t {:.3} s", readout.t_s),
            format!("accel {:.2} m/s²", expected[0]),
            format!("pitch {:.2}°", expected[1]),
            format!("front {:.1} mm", expected[2] * 1e3),
            format!(
                "road {:.1} {:.1} mm",
                readout.road_m[0] * 1e3,
                readout.road_m[1] * 1e3
            ),
        ] {
            assert!(text.contains(&shown), "{shown} at {w}×{hgt}:\n{text}");
        }
        insta::assert_snapshot!(format!("time_cursor_{w}x{hgt}"), h.frame());
        // x hides it; the charts get their rows back.
        h.press(KeyCode::Char('x'));
        assert_eq!(h.app.simulation.readout(), None);
        assert!(!h.text().contains("· accel"));
    }
}

#[test]
fn r_in_the_form_takes_the_parameter_back_to_the_copied_vehicle() {
    let mut h = Harness::new(100, 30);
    edit_custom(&mut h);
    assert!(h.app.vehicles.custom_unsaved());
    h.press(KeyCode::Char('r'));
    assert_eq!(h.app.vehicle().sprung_mass_kg, 950.0, "C's sprung mass");
    assert!(!h.app.vehicles.custom_unsaved(), "nothing left to lose");
    assert_eq!(
        h.app
            .simulation
            .selected()
            .unwrap()
            .0
            .vehicle
            .sprung_mass_kg,
        950.0
    );
}

#[test]
fn a_restored_session_wins_over_the_configuration_and_fresh_does_not() {
    let state = tempfile::tempdir().unwrap();
    let settings = || {
        bumpsim::config::parse(
            "vehicle = \"E\"\nspeed = 20\n",
            std::path::Path::new("config.toml"),
            None,
        )
        .unwrap()
    };
    let start = |fresh: bool| {
        Harness::with_options(
            100,
            30,
            Options {
                settings: settings(),
                state_dir: Some(state.path().to_path_buf()),
                fresh,
                ..Options::default()
            },
        )
    };
    let mut h = start(false);
    assert_eq!(
        h.app.vehicle().name,
        "E",
        "no session yet: the configuration"
    );
    h.press(KeyCode::Up); // D
    h.app.save_session().unwrap().unwrap();
    let h = start(false);
    assert_eq!(h.app.vehicle().name, "D", "the session");
    assert_eq!(h.app.inputs.values.speed_kmh, 20.0);
    let h = start(true);
    assert_eq!(h.app.vehicle().name, "E", "--fresh: the configuration");
}

#[test]
fn the_quit_prompt_shows_on_a_screen_too_small_for_the_rest() {
    let mut h = Harness::new(50, 15);
    edit_custom(&mut h);
    h.press(KeyCode::Esc);
    h.press(KeyCode::Char('q'));
    let text = h.text();
    assert!(text.contains("Quit with unsaved"), "{text}");
    assert!(text.contains("d/Ctrl-C discard"), "{text}");
}

#[test]
fn a_measured_profile_is_read_again_from_its_file_on_restore() {
    let state = tempfile::tempdir().unwrap();
    let csv = state.path().join("hump.csv");
    std::fs::write(&csv, "x,h\n0,0\n0.5,0.05\n1,0\n").unwrap();
    let mut h = with_state_dir(100, 30, state.path(), false);
    h.press(KeyCode::Tab);
    h.press(KeyCode::Up); // shape
    h.press(KeyCode::Enter);
    h.press_with(KeyCode::Char('u'), KeyModifiers::CONTROL);
    h.type_text(csv.to_str().unwrap());
    h.press(KeyCode::Enter);
    assert_eq!(h.app.inputs.values.bump.shape(), bumpsim::Shape::Profile);
    h.app.save_session().unwrap().unwrap();
    let restored = with_state_dir(100, 30, state.path(), false);
    assert_eq!(restored.app.notice, None);
    assert_eq!(restored.app.inputs.values.bump, h.app.inputs.values.bump);
    // Gone: named, and the default bump instead.
    std::fs::remove_file(&csv).unwrap();
    let restored = with_state_dir(100, 30, state.path(), false);
    assert!(restored.app.notice.unwrap().text.contains("hump.csv"));
    assert_eq!(
        restored.app.inputs.values.bump,
        bumpsim::Bump::PAPER_EXAMPLE
    );
}

#[test]
fn editing_another_vehicle_asks_before_it_replaces_unsaved_edits() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = with_vehicles_dir(100, 30, dir.path());
    edit_custom(&mut h);
    h.press(KeyCode::Esc); // close the form
    h.press(KeyCode::Up); // E
    h.press(KeyCode::Char('e'));
    let prompt = h.app.quit.clone().expect("asks first");
    assert_eq!(prompt.then, bumpsim::tui::app::Then::EditVehicle);
    let text = h.text();
    assert!(
        text.contains("Replace the edited custom vehicle?"),
        "{text}"
    );
    assert!(text.contains("s/y save it first"), "{text}");
    // Esc keeps the edits; d lets them go.
    h.press(KeyCode::Esc);
    assert!(h.app.form().is_none());
    assert_eq!(
        h.app.vehicles.entries[h.app.vehicles.custom()]
            .vehicle
            .sprung_mass_kg,
        1200.0
    );
    h.press(KeyCode::Char('e'));
    h.press(KeyCode::Char('s'));
    assert!(!h.app.should_quit);
    assert!(dir.path().join("C-custom.toml").is_file(), "saved first");
    assert_eq!(h.app.vehicle().name, "E-custom", "then the copy of E");
    assert!(h.app.form().is_some());
    h.press(KeyCode::Esc);
    // Unedited, the copy replaces the custom vehicle without a question.
    for _ in 0..3 {
        h.press(KeyCode::Up); // the saved C-custom, E, D
    }
    h.press(KeyCode::Char('e'));
    assert!(h.app.quit.is_none());
    assert_eq!(h.app.vehicle().name, "D-custom");
}

#[test]
fn the_charts_have_round_ticks_and_a_zero_line() {
    let mut h = Harness::new(120, 40);
    let text = h.text();
    // Every y label of the acceleration chart (left of its axis) is a multiple of a 1-2-5 step.
    let labels: Vec<f64> = text
        .lines()
        .skip(2)
        .take(15)
        .filter_map(|l| l.split("││").nth(1))
        .filter_map(|r| r.split('│').next())
        .filter_map(|cell| cell.trim().parse::<f64>().ok())
        .collect();
    assert!(labels.len() >= 3, "{text}");
    assert!(labels.contains(&0.0), "zero is labelled: {labels:?}");
    let step = (labels[0] - labels[1]).abs();
    let mantissa = step / 10f64.powf(step.log10().floor());
    assert!(
        [1.0, 2.0, 5.0].iter().any(|m| (m - mantissa).abs() < 1e-6),
        "{labels:?}"
    );
    for l in &labels {
        assert!(((l / step) - (l / step).round()).abs() < 1e-6, "{labels:?}");
    }
}

#[test]
fn legends_are_drawn_on_a_cleared_box() {
    for (w, hgt) in [(80, 24), (100, 30), (120, 40)] {
        let mut h = Harness::new(w, hgt);
        let text = h.text();
        let row = text
            .lines()
            .find(|l| l.contains("━ road"))
            .unwrap_or_else(|| panic!("{text}"));
        for legend in row.split("━ road").skip(1) {
            let inside: String = legend.chars().take_while(|&c| c != '│').collect();
            assert!(
                inside.chars().all(|c| c == ' ' || c.is_ascii()),
                "a curve shows through the legend: {row}"
            );
        }
    }
}

#[test]
fn the_scenario_is_named_over_the_charts() {
    for (w, hgt, expected) in [
        (80, 24, "C · es-crossing-30 · 50 km/h · point, linear"),
        (
            120,
            40,
            "C · es-crossing-30 (flat-top 10 cm × 1+4+1 m) · 50 km/h · point, linear",
        ),
    ] {
        let mut h = Harness::new(w, hgt);
        choose_preset(&mut h, "es-crossing-30");
        let text = h.text();
        assert!(text.contains(expected), "{text}");
    }
    let mut h = Harness::new(100, 30);
    let text = h.text();
    assert!(
        text.contains("C · circular 4 m × 6 cm · 50 km/h · point contact, linear tyre"),
        "{text}"
    );
}

#[test]
fn a_flat_top_preset_keeps_every_field_on_screen_at_80x24() {
    let mut h = Harness::new(80, 24);
    choose_preset(&mut h, "es-crossing-30");
    let text = h.text();
    assert!(text.contains("contact"), "{text}");
    assert!(text.contains("│preset es-crossing-30"), "{text}");
}

#[test]
fn a_form_error_keeps_its_allowed_range_at_80x24() {
    let mut h = Harness::new(80, 24);
    h.press(KeyCode::Char('e'));
    h.press(KeyCode::Down);
    h.press(KeyCode::Down); // the first parameter
    h.press(KeyCode::Enter);
    h.type_text("-5");
    h.press(KeyCode::Enter);
    let error = h
        .app
        .form()
        .and_then(|f| f.editor.as_ref())
        .and_then(|e| e.error.clone())
        .expect("refused");
    let text = h.text();
    // Every word of the message is on screen, the range at its end too.
    let last_word = error.split_whitespace().last().unwrap();
    assert!(text.contains(last_word), "{error}\n{text}");
    insta::assert_snapshot!("form_error_80x24", h.frame());
}

#[test]
fn help_lines_wrap_at_80_and_100_columns() {
    for (w, hgt) in [(80, 24), (100, 30)] {
        let mut h = Harness::new(w, hgt);
        h.press(KeyCode::Char('?'));
        let mut text = h.text();
        for _ in 0..200 {
            h.press(KeyCode::Down);
            text.push_str(&h.text());
        }
        let words: std::collections::HashSet<&str> = text.split_whitespace().collect();
        for binding in bumpsim::tui::keys::BINDINGS {
            for word in binding.help.split_whitespace() {
                assert!(
                    words.contains(word),
                    "`{word}` of `{}` at {w}",
                    binding.help
                );
            }
        }
    }
}

#[test]
fn the_sweep_range_is_typed_and_checked() {
    for (w, hgt) in [(80, 24), (100, 30), (120, 40)] {
        let mut h = Harness::new(w, hgt);
        h.press(KeyCode::Char('2'));
        // Beyond the model's speed limit: refused, the message with the allowed range kept.
        h.press(KeyCode::Char('r'));
        h.type_text("100 400 10");
        h.press(KeyCode::Enter);
        let text = h.text();
        assert!(text.contains("300 km/h"), "{text}");
        assert_eq!(h.app.sweep.typed_range(), None, "the default range stays");
        insta::assert_snapshot!(format!("sweep_range_refused_{w}x{hgt}"), h.frame());
        h.press(KeyCode::Esc);
        h.press(KeyCode::Char('r'));
        h.type_text("20 150 5");
        h.press(KeyCode::Enter);
        let Some((bumpsim::tui::worker::Analysis::Sweep { cases, .. }, _)) = &h.app.studies.shown
        else {
            panic!("a sweep on screen");
        };
        let values: Vec<f64> = cases[0].iter().map(|c| c.value).collect();
        assert_eq!((values.len(), values[0], values[26]), (27, 20.0, 150.0));
        let text = h.text();
        assert!(text.contains("20 km/h to 150 km/h, step 5 km/h"), "{text}");
        insta::assert_snapshot!(format!("sweep_range_20_150_{w}x{hgt}"), h.frame());
    }
}

#[test]
fn a_typed_speed_above_the_default_sweep_is_in_it() {
    let mut h = Harness::new(100, 30);
    h.app.inputs.values.speed_kmh = 150.0;
    h.press(KeyCode::Char('2'));
    let Some((bumpsim::tui::worker::Analysis::Sweep { cases, .. }, _)) = &h.app.studies.shown
    else {
        panic!("a sweep on screen");
    };
    assert_eq!(cases[0].last().map(|c| c.value), Some(150.0));
}

#[test]
fn the_sweep_marks_where_a_wheel_first_leaves_the_road() {
    for (w, hgt) in [(80, 24), (100, 30), (120, 40)] {
        let mut h = Harness::new(w, hgt);
        d_on_the_90cm_module(&mut h);
        h.app.focus = bumpsim::tui::app::Focus::Vehicles;
        h.press(KeyCode::Char('2'));
        let Some((
            bumpsim::tui::worker::Analysis::Sweep { cases, .. },
            bumpsim::tui::worker::AnalysisResult::Sweep(_, crossings, _),
        )) = h.app.studies.shown.clone()
        else {
            panic!("a sweep on screen");
        };
        // Independently: the lowest speed of the sweep at which a run of the library says a
        // wheel leaves the road.
        let first = cases[0]
            .iter()
            .find(|case| {
                let response = bumpsim::simulate(&case.scenario).unwrap();
                bumpsim::assess(&case.scenario.vehicle, &response)
                    .safety
                    .any_airborne()
            })
            .map(|case| case.value);
        assert!(first.is_some(), "D on the 90 cm module lifts a wheel");
        assert_eq!(crossings[0].lift_off, first);
        let text = h.text();
        let shown = format!("off road from {} km/h", first.unwrap());
        assert!(text.contains(&shown), "{shown}\n{text}");
        assert!(text.contains("first off road") || w < 100, "{text}");
        insta::assert_snapshot!(format!("sweep_crossings_{w}x{hgt}"), h.frame());
    }
}

/// A vehicles directory with car01…car06, copies of C with a little more mass each.
fn six_cars() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    for i in 1..=6 {
        let mut car = bumpsim::presets::vehicle("C").unwrap();
        car.name = format!("car0{i}");
        car.description = format!("variant {i}");
        car.sprung_mass_kg *= 1.0 + 0.05 * i as f64;
        std::fs::write(
            dir.path().join(format!("car0{i}.toml")),
            bumpsim::presets::vehicle_to_toml(&car),
        )
        .unwrap();
    }
    dir
}

/// Marks car01…car05 and selects car06, over the 90 cm module (where wheels leave the road).
fn compare_six_cars(h: &mut Harness) {
    d_on_the_90cm_module(h);
    h.app.focus = bumpsim::tui::app::Focus::Vehicles;
    while !h.app.vehicle().name.starts_with("car01") {
        h.press(KeyCode::Down);
    }
    for _ in 0..5 {
        h.press(KeyCode::Char(' '));
        h.press(KeyCode::Down);
    }
    assert_eq!(h.app.vehicle().name, "car06");
    assert_eq!(h.app.simulation.shown.len(), 6);
}

#[test]
fn six_compared_cars_are_told_apart_at_every_size() {
    let dir = six_cars();
    for (w, hgt) in [(80, 24), (100, 30), (120, 40)] {
        let mut h = with_vehicles_dir(w, hgt, dir.path());
        compare_six_cars(&mut h);
        let text = h.text();
        let unsafe_count = h
            .app
            .simulation
            .assessments
            .iter()
            .filter(|a| a.safety.any_airborne() || a.safety.any_stop_hit())
            .count();
        assert!(unsafe_count >= 1, "the module lifts a wheel");
        assert!(
            text.contains(&format!("✗ {unsafe_count} of 6 unsafe")),
            "{text}"
        );
        for ((scenario, response), assessment) in h
            .app
            .simulation
            .shown
            .iter()
            .zip(&h.app.simulation.assessments)
        {
            // Each car's row, by its whole name, with its peak and a comfort word.
            let row = table_row(&text, &scenario.vehicle.name)
                .unwrap_or_else(|| panic!("{} at {w}×{hgt}:\n{text}", scenario.vehicle.name));
            assert!(
                row.contains(&format!(
                    "{:.2}",
                    response.peaks.vertical_acceleration.value
                )),
                "{row}"
            );
            let band = assessment.comfort.band;
            let word = match band.from {
                bumpsim::ComfortReaction::NotUncomfortable => "not",
                bumpsim::ComfortReaction::ALittleUncomfortable => "a little",
                bumpsim::ComfortReaction::FairlyUncomfortable => "fairly",
                bumpsim::ComfortReaction::Uncomfortable => "uncomf.",
                bumpsim::ComfortReaction::VeryUncomfortable => "very",
                bumpsim::ComfortReaction::ExtremelyUncomfortable => "extremely",
            };
            assert!(row.contains(word), "{row}");
            let unsafe_run = assessment.safety.any_airborne() || assessment.safety.any_stop_hit();
            assert_eq!(row.starts_with('✗'), unsafe_run, "{row}");
        }
        insta::assert_snapshot!(format!("six_cars_compared_{w}x{hgt}"), h.frame());
    }
}

#[test]
fn without_colour_compared_curves_differ_by_marker() {
    let dir = six_cars();
    let mut h = Harness::with_options(
        120,
        40,
        Options {
            vehicles_dir: Some(dir.path().to_path_buf()),
            no_color: true,
            ..Options::default()
        },
    );
    compare_six_cars(&mut h);
    let text = h.text();
    // The key over the charts shows each marker with its car, and the charts use them.
    // Markers follow the place in the list, as colours do: car01 is the fifth entry.
    for (marker, name) in [("%", "car01"), ("@", "car02"), ("=", "car03")] {
        assert!(text.contains(&format!("{marker} {name}")), "{text}");
    }
    let chart_rows: String = text
        .lines()
        .skip(3)
        .take(15)
        .map(|l| l.chars().skip(41).collect::<String>())
        .collect();
    // Curves hide each other where they cross; most still show their marker.
    let seen = ['%', '@', '=', '~', 'o']
        .iter()
        .filter(|&&m| chart_rows.contains(m))
        .count();
    assert!(seen >= 3, "{text}");
    insta::assert_snapshot!("six_cars_no_colour_120x40", h.frame());
}

#[test]
fn short_names_tell_every_vehicle_apart() {
    use bumpsim::tui::view::short_names;
    let cars: Vec<String> = (1..=6).map(|i| format!("car0{i}")).collect();
    let short = short_names(&cars, 4);
    assert_eq!(short, ["ca…1", "ca…2", "ca…3", "ca…4", "ca…5", "ca…6"]);
    assert_eq!(short_names(&cars, 8), cars);
    let customs = ["C".to_string(), "C-custom".into(), "C-custom-2".into()];
    let short = short_names(&customs, 5);
    assert_eq!(short, ["C", "C-c…m", "C-c…2"]);
}

#[test]
fn eight_compared_vehicles_all_keep_their_key_and_row_at_80x24() {
    let dir = six_cars();
    let mut h = with_vehicles_dir(80, 24, dir.path());
    // A, C (selected), D, E and car01…car04.
    h.press(KeyCode::Char('c'));
    while !h.app.vehicle().name.starts_with("car01") {
        h.press(KeyCode::Down);
    }
    for _ in 0..4 {
        h.press(KeyCode::Char(' '));
        h.press(KeyCode::Down);
    }
    while h.app.vehicle().name != "C" {
        h.press(KeyCode::Up);
    }
    assert_eq!(h.app.simulation.shown.len(), 8);
    let text = h.text();
    for (scenario, _) in &h.app.simulation.shown {
        let name = &scenario.vehicle.name;
        assert!(table_row(&text, name).is_some(), "{name}:\n{text}");
        assert!(
            text.contains(&format!("━ {name} ")),
            "the key names {name}:\n{text}"
        );
    }
    insta::assert_snapshot!("eight_vehicles_80x24", h.frame());
}

/// The design view of the default scenario (C, 4 m × 6 cm at 50 km/h), computed at once.
fn design_view(width: u16, height: u16, options: Options) -> Harness {
    let mut h = Harness::with_options(width, height, options);
    h.press(KeyCode::Char('5'));
    h
}

#[test]
fn design_view_at_120x40_and_80x24() {
    let mut h = design_view(120, 40, Options::default());
    let text = h.text();
    assert!(
        text.contains("height 3–12 cm ↑ × length 2–8 m → (13×13), 50 km/h"),
        "{text}"
    );
    assert!(
        text.contains("47 of 169 feasible for C at 50/70 km/h"),
        "{text}"
    );
    assert!(text.contains("[ ] 6 cm × 4 m: 2.17 m/s²"), "{text}");
    insta::assert_snapshot!("design_120x40", h.frame());
    // The same state on a small screen: the map, its axis and the cursor's numbers stay.
    h.terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
    let text = h.text();
    assert!(text.contains("[ ] 6 cm × 4 m"), "{text}");
    insta::assert_snapshot!("design_80x24", h.frame());
    // Every size from the smallest laid out to a large one draws without a panic, the map's
    // rows whole.
    for (w, hgt) in [(60, 20), (61, 21), (70, 22), (100, 30), (200, 60), (30, 10)] {
        h.terminal = Terminal::new(TestBackend::new(w, hgt)).unwrap();
        let text = h.text();
        if w >= 60 && hgt >= 20 {
            assert!(text.contains("3 cm"), "{w}x{hgt}: {text}");
        }
    }
}

#[test]
fn every_number_of_the_design_view_is_the_library_s() {
    use bumpsim::model::studies::design;
    use bumpsim::model::studies::map;
    use bumpsim::tui::worker::{Analysis, AnalysisResult};
    let h = design_view(100, 30, Options::default());
    let Some((
        Analysis::Design {
            scenario,
            x,
            y,
            request,
        },
        AnalysisResult::Design(shown_map, shown_outcome),
    )) = &h.app.studies.shown
    else {
        panic!("no design on screen")
    };
    // The map computed whole, as `bumpsim map` does, equals the one on screen (computed a row
    // at a time).
    let whole = map::map(scenario, None, x.clone(), y.clone(), &|| {}).unwrap();
    assert_eq!(**shown_map, whole);
    // The cursor's cell is the run of the scenario on screen.
    let (i, j) = h.app.design.cursor;
    let cell = whole.cells[j][i].unwrap();
    let (on_screen, _) = &h.app.simulation.shown[0];
    assert_eq!(
        cell.vertical_acceleration_mps2,
        bumpsim::simulate(on_screen)
            .unwrap()
            .peaks
            .vertical_acceleration
            .value
    );
    // The design search as `bumpsim design` runs it.
    assert_eq!(**shown_outcome, design::design(request, &|| {}).unwrap());
}

#[test]
fn the_design_view_reads_in_ascii_and_without_colour() {
    let mut h = design_view(
        100,
        30,
        Options {
            ascii: true,
            no_color: true,
            ..Options::default()
        },
    );
    let text = h.text();
    assert!(text.is_ascii(), "{text}");
    // Shades and marks are characters: feasible `+`, the recommendation `*`, lift-off `x`,
    // a stop `!`, the cursor bracketed.
    for mark in ["+", "*", "x", "!", "#", "[", "]"] {
        assert!(text.contains(mark), "{mark} in {text}");
    }
    // Nothing in the view was asciified into `?` (the footer's `? help` is the only one).
    assert_eq!(text.matches('?').count(), 1, "{text}");
}

#[test]
fn enter_on_the_design_map_simulates_the_design() {
    let mut h = design_view(100, 30, Options::default());
    h.press(KeyCode::Left);
    h.press(KeyCode::Left);
    h.press(KeyCode::Down);
    h.press(KeyCode::Enter);
    let text = h.text();
    assert!(
        text.contains("design taken: circular height 5.25 cm × length 3 m"),
        "{text}"
    );
    let (scenario, response) = &h.app.simulation.shown[0];
    assert_eq!(
        (scenario.bump.length_m(), scenario.bump.height_m()),
        (3.0, 0.0525)
    );
    assert_eq!(response.peaks, bumpsim::simulate(scenario).unwrap().peaks);
}

#[test]
fn b_saves_the_bump_as_a_file_that_bump_reads_back_and_never_over_another() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = Harness::with_options(
        100,
        30,
        Options {
            export_dir: Some(dir.path().to_path_buf()),
            ..Options::default()
        },
    );
    // A design of the design view, taken into the simulation view.
    h.press(KeyCode::Char('5'));
    h.press(KeyCode::Right);
    h.press(KeyCode::Down);
    h.press(KeyCode::Enter);
    h.press(KeyCode::Char('b'));
    let path = dir.path().join("circular-5.25cm-4.5m.toml");
    let text = h.text();
    assert!(text.contains("bump saved as"), "{text}");
    let saved = bumpsim::bumps::load_bump_file(&path).unwrap();
    assert_eq!(saved.bump, h.app.inputs.values.bump);
    assert_eq!(saved.name, "circular-5.25cm-4.5m");
    // `bumpsim run --bump FILE` gives the peaks on screen.
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_bumpsim"))
        .args([
            "run",
            "--vehicle",
            "C",
            "--speed",
            "50",
            "--format",
            "json",
            "--bump",
        ])
        .arg(&path)
        .output()
        .unwrap();
    assert!(output.status.success(), "{output:?}");
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let (_, response) = &h.app.simulation.shown[0];
    assert_eq!(
        json["peaks"]["vertical_acceleration_mps2"]
            .as_f64()
            .unwrap(),
        response.peaks.vertical_acceleration.value
    );
    assert_eq!(
        json["peaks"]["rear_compression_m"].as_f64().unwrap(),
        response.peaks.rear_compression.value
    );
    // Again: a new name, the first file untouched.
    let before = std::fs::read_to_string(&path).unwrap();
    h.press(KeyCode::Char('b'));
    let second = dir.path().join("circular-5.25cm-4.5m-2.toml");
    assert_eq!(
        bumpsim::bumps::load_bump_file(&second).unwrap().name,
        "circular-5.25cm-4.5m-2"
    );
    assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
    // A flat-top keeps its ramp shape and plateau.
    let flat =
        bumpsim::model::road::Bump::default_of(bumpsim::model::road::Shape::FlatTop).unwrap();
    let text = bumpsim::bumps::bump_to_toml("t", "d", "s", &flat).unwrap();
    let read = bumpsim::bumps::parse_bump(&text, std::path::Path::new("t.toml")).unwrap();
    assert_eq!(read.bump, flat);
}

#[test]
fn g_goes_to_the_design_speed_of_the_bump_preset() {
    let mut h = Harness::new(100, 30);
    choose_preset(&mut h, "es-crossing-40");
    assert_eq!(h.app.inputs.values.speed_kmh, 50.0);
    h.press(KeyCode::Char('g'));
    assert_eq!(h.app.inputs.values.speed_kmh, 40.0);
    assert_eq!(h.app.inputs.field, bumpsim::tui::app::Field::Speed);
    // The run follows: the simulation is of the new speed.
    let (scenario, _) = h.app.simulation.selected().unwrap();
    assert!((scenario.speed_kmh() - 40.0).abs() < 1e-9);
    // A bump that is not a preset has no design speed: the speed stays, and the pane says why.
    h.press(KeyCode::Up);
    while h.app.inputs.field != bumpsim::tui::app::Field::Preset {
        h.press(KeyCode::Up);
    }
    h.press(KeyCode::Down);
    h.press(KeyCode::Down);
    h.press(KeyCode::Right); // a dimension changed: the bump is no preset any more
    h.press(KeyCode::Char('g'));
    assert_eq!(h.app.inputs.values.speed_kmh, 40.0);
    assert!(h.text().contains("no design speed"), "{}", h.text());
}

#[test]
fn o_says_in_the_status_line_what_it_exported_and_where_at_80x24() {
    let dir = tempfile::tempdir().unwrap();
    let mut h = Harness::with_options(
        80,
        24,
        Options {
            export_dir: Some(dir.path().to_path_buf()),
            ..Options::default()
        },
    );
    h.press(KeyCode::Char('o'));
    let text = h.text();
    let status = text.lines().nth(22).unwrap();
    let expected = format!(
        " exported bumpsim-sim-C-50kmh.svg, .csv, .txt to {}",
        dir.path().display()
    );
    assert!(status.contains(&expected), "{status}");
    for ext in ["svg", "csv", "txt"] {
        assert!(
            dir.path()
                .join(format!("bumpsim-sim-C-50kmh.{ext}"))
                .is_file()
        );
    }
    // The next key brings the timing back.
    h.press(KeyCode::Char('j'));
    assert!(h.text().lines().nth(22).unwrap().contains("done in"));
}

/// `units = "imperial"`: speeds in mph, bump lengths in ft and heights in in, in the inputs,
/// the peaks and the scenario's name; the numbers computed are the metric ones.
#[test]
fn imperial_units_at_100x30() {
    let options = Options {
        settings: bumpsim::config::Settings {
            units: bumpsim::config::Units::Imperial,
            ..Default::default()
        },
        ..Options::default()
    };
    let mut h = Harness::with_options(100, 30, options);
    let metric = Harness::new(100, 30);
    assert_eq!(
        h.app.simulation.selected().unwrap().1.peaks,
        metric.app.simulation.selected().unwrap().1.peaks
    );
    let text = h.text();
    assert!(text.contains("31.07 mph"), "{text}");
    assert!(
        text.contains("13.12 ft") && text.contains("2.36 in"),
        "{text}"
    );
    insta::assert_snapshot!("imperial_100x30", text);
    // A plain number typed is in the shown unit; one with its unit is read in that unit.
    h.press(KeyCode::Tab);
    h.press(KeyCode::Down);
    h.press(KeyCode::Down);
    assert_eq!(h.app.inputs.field, bumpsim::tui::app::Field::Speed);
    h.press(KeyCode::Enter);
    assert_eq!(h.app.inputs.editor.as_ref().unwrap().text, "31.0686mph");
    // Applied as it opened, the speed stays exactly 50 km/h.
    h.press(KeyCode::Enter);
    assert_eq!(h.app.inputs.values.speed_kmh, 50.0);
    h.type_text("20");
    h.press(KeyCode::Enter);
    assert!((h.app.inputs.values.speed_kmh - 32.18688).abs() < 1e-9);
    h.press(KeyCode::Enter);
    h.press_with(KeyCode::Char('u'), KeyModifiers::CONTROL);
    h.type_text("30km/h");
    h.press(KeyCode::Enter);
    assert!((h.app.inputs.values.speed_kmh - 30.0).abs() < 1e-9);
    // The height, in inches.
    h.press(KeyCode::Up);
    h.press(KeyCode::Enter);
    assert_eq!(h.app.inputs.editor.as_ref().unwrap().text, "2.3622in");
    h.type_text("3");
    h.press(KeyCode::Enter);
    assert!((h.app.inputs.values.bump.height_m() - 0.0762).abs() < 1e-12);
}

/// `B` (a city bus, a fire engine and car C over the TRL PR32 bus cushion, full vehicle), then
/// the fire engine unmarked: the bus and the car.
fn bus_and_car(width: u16, height: u16) -> Harness {
    let mut h = Harness::new(width, height);
    h.type_text("B");
    let fire = h
        .app
        .vehicles
        .entries
        .iter()
        .position(|e| e.vehicle.name == "fire-engine")
        .expect("the fleet is in the vehicle list");
    h.app.vehicles.marked[fire] = false;
    let request = h.app.request();
    h.run(request);
    h
}

/// The full vehicle's key line of a vehicle (its wheels and the road each met).
fn wheel_line<'a>(text: &'a str, name: &str) -> &'a str {
    text.lines()
        .find(|l| l.contains(&format!(" {name} ")) && l.contains("FL "))
        .unwrap_or_else(|| panic!("no key line for {name} in\n{text}"))
}

/// The cushion's plateau width is an input like the bump's own: typed in the inputs pane, it
/// changes which wheels meet the cushion (from the track widths and the side ramps); a width
/// out of range is refused with the field and the range named, the previous width kept.
#[test]
fn the_cushion_width_edited_in_the_inputs_decides_which_wheels_meet_it() {
    for (w, h, name) in [
        (80, 24, "cushion_width_2m_80x24"),
        (100, 30, "cushion_width_2m_100x30"),
    ] {
        let mut harness = bus_and_car(w, h);
        let before = harness.text();
        // 1.4 m plateau, 1:4 side ramps, 75 mm: 2 m at the road; the bus's 2.1 m front track
        // straddles it.
        assert!(wheel_line(&before, "city-bus").contains("FL –"), "{before}");
        harness.app.focus = bumpsim::tui::app::Focus::Inputs;
        while harness.app.inputs.field != bumpsim::tui::app::Field::PlateauWidth {
            harness.press(KeyCode::Down);
        }
        // Out of range: refused, the field and the range named, 1.4 m kept.
        harness.type_text("0.05");
        harness.press(KeyCode::Enter);
        let refused = harness.text();
        assert!(
            refused.contains("plateau width") && refused.contains("0.1"),
            "{refused}"
        );
        harness.press(KeyCode::Esc);
        assert!(matches!(
            harness.app.inputs.values.lateral,
            bumpsim::Lateral::Cushion { plateau_width_m, .. } if plateau_width_m == 1.4
        ));
        // 2 m: the base is 2.6 m wide; the bus's front wheels (±1.05 m) ride the side ramps
        // 5 cm beyond the plateau: 75 mm − 50 mm / 4 = 62.5 mm.
        harness.app.focus = bumpsim::tui::app::Focus::Inputs;
        harness.type_text("2");
        harness.press(KeyCode::Enter);
        let text = harness.text();
        let bus = wheel_line(&text, "city-bus");
        assert!(!bus.contains("FL –") && !bus.contains("FR –"), "{text}");
        let met: f64 = bus
            .split("FL ")
            .nth(1)
            .and_then(|rest| rest.split(" mm").next())
            .and_then(|n| n.trim().parse().ok())
            .unwrap_or_else(|| panic!("no FL height in {bus}"));
        assert!((met - 62.5).abs() <= 0.5, "{bus}");
        assert!(text.contains("cushion 2 m"), "{text}");
        insta::assert_snapshot!(name, text);
    }
}
