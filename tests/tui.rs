//! The terminal UI driven by key events, with the real simulator run synchronously so that
//! frames are deterministic, rendered into a `TestBackend` and compared with committed
//! snapshots (`tests/snapshots/`).

use std::time::Duration;

use bumpsim::Simulator;
use bumpsim::tui::app::{App, Options, Status};
use bumpsim::tui::view;
use bumpsim::tui::worker::{self, Job, JobResult, Outcome};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers};
use ratatui::style::Modifier;

struct Harness {
    app: App,
    simulator: Simulator,
    terminal: Terminal<TestBackend>,
    compute: worker::Compute,
}

impl Harness {
    fn new(width: u16, height: u16) -> Harness {
        Harness::with_options(width, height, Options::default())
    }

    fn with_options(width: u16, height: u16, options: Options) -> Harness {
        let mut harness = Harness {
            app: App::new(options),
            simulator: Simulator::new(),
            terminal: Terminal::new(TestBackend::new(width, height)).unwrap(),
            compute: worker::compute,
        };
        let request = harness.app.request();
        harness.run(request);
        harness
    }

    /// Computes a request at once, as the worker would, with a fixed duration so that the
    /// status line is the same on every machine.
    fn run(&mut self, request: Option<worker::Request>) {
        if let Some(request) = request {
            let outcome =
                worker::run_request(&mut self.simulator, self.compute, &request, &mut |_, _| {
                    true
                })
                .expect("nothing stops a synchronous run");
            self.app.apply(Outcome {
                elapsed: Duration::from_micros(250),
                ..outcome
            });
        }
    }

    fn press_with(&mut self, code: KeyCode, modifiers: KeyModifiers) {
        let request = self.app.handle_key(KeyEvent {
            code,
            modifiers,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        });
        self.run(request);
    }

    fn press(&mut self, code: KeyCode) {
        self.press_with(code, KeyModifiers::NONE);
    }

    fn type_text(&mut self, text: &str) {
        for c in text.chars() {
            self.press(KeyCode::Char(c));
        }
    }

    fn frame(&mut self) -> &TestBackend {
        let app = &self.app;
        self.terminal
            .draw(|frame| view::render(frame, app))
            .unwrap();
        self.terminal.backend()
    }

    fn text(&mut self) -> String {
        self.frame().to_string()
    }
}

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
    for _ in 0..40 {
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
    for _ in 0..40 {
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
    for _ in 0..60 {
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

#[test]
fn three_vehicles_overlaid_at_120x40_and_80x24() {
    for (w, hgt) in [(120, 40), (80, 24)] {
        let mut h = Harness::new(w, hgt);
        three_vehicles(&mut h);
        let text = h.text();
        // The comparison table holds every vehicle's numbers, from the library.
        for (scenario, response) in &h.app.simulation.shown {
            let p = response.peaks;
            let row = text
                .lines()
                .map(|l| l.split('│').nth(1).unwrap_or_default())
                .find(|left| {
                    // In the left pane: a mark (✗ for a vehicle off the road or on a stop, else
                    // blank), the name, the numbers.
                    [' ', '✗'].iter().any(|mark| {
                        left.starts_with(&format!("{mark}{:<3}", scenario.vehicle.name))
                    }) && left.contains('.')
                })
                .unwrap_or_else(|| panic!("{text}"));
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
        let y = (0..40)
            .find(|&y| {
                let row: String = (1..7)
                    .map(|x| buffer[(x, y)].symbol().to_string())
                    .collect();
                row.chars()
                    .skip(1)
                    .collect::<String>()
                    .starts_with(&format!("{:<3}", scenario.vehicle.name))
                    && y > 10
            })
            .expect("a table row");
        let cell = &buffer[(8, y)]; // inside the acceleration column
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
    let Some((_, bumpsim::tui::worker::AnalysisResult::Sweep(series))) = &h.app.studies.shown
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
    for (field, value) in [
        (bumpsim::InputKey::LengthM, "90cm"),
        (bumpsim::InputKey::HeightM, "10cm"),
    ] {
        while h.app.inputs.field != bumpsim::tui::app::Field::Dimension(field) {
            h.press(KeyCode::Down);
        }
        h.press(KeyCode::Enter);
        for _ in 0..10 {
            h.press(KeyCode::Backspace);
        }
        h.type_text(value);
        h.press(KeyCode::Enter);
    }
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
    assert!(text.contains("│✗D  "), "{text}");
    insta::assert_snapshot!("compare_with_lift_off_120x40", h.frame());
}
