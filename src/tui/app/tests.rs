//! The app driven by keys: dispatch to the components, the requests it makes and what it
//! does with the worker's answers.

use super::*;
use crate::model::road::Bump;
use crate::model::road::InputKey;
use crate::model::road::Shape;
use crate::model::simulate::Simulator;
use crate::model::studies::sweep::SweepVariable;
use crate::model::vehicle::PARAMETERS;
use crate::presets;
use crate::tui::worker::{Analysis, AnalysisResult};
use crate::tui::worker::{compute, run_request};
use ratatui::crossterm::event::KeyEventState;

fn press(code: KeyCode) -> KeyEvent {
    KeyEvent {
        code,
        modifiers: KeyModifiers::NONE,
        kind: KeyEventKind::Press,
        state: KeyEventState::NONE,
    }
}

fn app() -> App {
    App::new(Options::default())
}

fn type_text(app: &mut App, text: &str) {
    for c in text.chars() {
        app.handle_key(press(KeyCode::Char(c)));
    }
}

#[test]
fn starts_on_the_default_scenario() {
    let mut app = app();
    assert_eq!(app.vehicle().name, "C");
    let request = app.request().unwrap();
    let scenarios = &request.job.scenarios;
    assert_eq!(scenarios.len(), 1);
    assert_eq!(request.job.analysis, None);
    assert_eq!(scenarios[0].bump, Bump::PAPER_EXAMPLE);
    assert!((scenarios[0].speed_kmh() - 50.0).abs() < 1e-12);
    assert_eq!(app.vehicles.entries.last().unwrap().origin, Origin::Custom);
}

#[test]
fn q_quits_but_is_text_while_typing() {
    let mut app = app();
    app.focus = Focus::Inputs;
    app.handle_key(press(KeyCode::Enter));
    assert!(app.inputs.editor.is_some());
    type_text(&mut app, "q");
    assert!(!app.should_quit);
    // The value opens selected: the first key typed replaces it.
    assert_eq!(app.inputs.editor.as_ref().unwrap().text, "q");
    app.handle_key(press(KeyCode::Esc));
    assert!(
        app.inputs.editor.is_none() && !app.should_quit,
        "Esc cancels the edit first"
    );
    app.handle_key(press(KeyCode::Char('q')));
    assert!(app.should_quit);
}

#[test]
fn an_invalid_typed_value_keeps_the_previous_one_and_says_why() {
    let mut app = app();
    app.focus = Focus::Inputs;
    app.inputs.field = Field::Dimension(InputKey::HeightM);
    app.handle_key(press(KeyCode::Enter));
    app.handle_key(press(KeyCode::Backspace));
    app.handle_key(press(KeyCode::Backspace));
    app.handle_key(press(KeyCode::Backspace));
    app.handle_key(press(KeyCode::Backspace));
    type_text(&mut app, "3m");
    assert_eq!(app.handle_key(press(KeyCode::Enter)), None);
    let error = app.inputs.editor.as_ref().unwrap().error.clone().unwrap();
    assert!(
        error.contains("height") && error.contains("length/2"),
        "{error}"
    );
    assert_eq!(app.inputs.values.bump.height_m(), 0.06);
    // Units are accepted.
    for _ in 0..2 {
        app.handle_key(press(KeyCode::Backspace));
    }
    type_text(&mut app, "8cm");
    assert!(app.handle_key(press(KeyCode::Enter)).is_some());
    assert!(app.inputs.editor.is_none());
    assert!((app.inputs.values.bump.height_m() - 0.08).abs() < 1e-12);
}

#[test]
fn steps_are_per_field_and_refused_out_of_range() {
    let mut app = app();
    app.focus = Focus::Inputs;
    app.inputs.field = Field::Speed;
    assert!(app.handle_key(press(KeyCode::Right)).is_some());
    assert_eq!(app.inputs.values.speed_kmh, 55.0);
    app.handle_key(KeyEvent {
        code: KeyCode::Left,
        modifiers: KeyModifiers::SHIFT,
        kind: KeyEventKind::Press,
        state: KeyEventState::NONE,
    });
    assert_eq!(app.inputs.values.speed_kmh, 54.0);
    app.inputs.field = Field::Dimension(InputKey::HeightM);
    app.handle_key(press(KeyCode::Char('+')));
    assert!((app.inputs.values.bump.height_m() - 0.07).abs() < 1e-12);
    for _ in 0..10 {
        app.handle_key(press(KeyCode::Char('-')));
    }
    assert!(
        (app.inputs.values.bump.height_m() - 0.01).abs() < 1e-12,
        "stops above zero: {}",
        app.inputs.values.bump.height_m()
    );
    assert!(app.inputs.error.as_ref().unwrap().contains("height"));
}

#[test]
fn key_releases_are_ignored() {
    let mut app = app();
    let release = KeyEvent {
        code: KeyCode::Char('q'),
        modifiers: KeyModifiers::NONE,
        kind: KeyEventKind::Release,
        state: KeyEventState::NONE,
    };
    app.handle_key(release);
    assert!(!app.should_quit);
}

#[test]
fn stale_outcomes_are_dropped() {
    let mut app = app();
    let first = app.request().unwrap();
    app.handle_key(press(KeyCode::Down)); // select D: a newer request
    let mut simulator = Simulator::new();
    let stale = run_request(&mut simulator, compute, &first, &mut |_, _| true).unwrap();
    app.apply(stale);
    assert!(
        app.simulation.shown.is_empty(),
        "an old generation must not be shown"
    );
    assert_eq!(app.sync.status, Status::Computing);
}

#[test]
fn marked_vehicles_are_simulated_with_the_selected_one_last() {
    let mut app = app();
    app.request();
    app.handle_key(press(KeyCode::Up)); // A
    app.handle_key(press(KeyCode::Char(' '))); // mark A
    app.handle_key(press(KeyCode::Down)); // C
    let request = app.handle_key(press(KeyCode::Down)).unwrap(); // D selected, A marked
    let names: Vec<&str> = request
        .job
        .scenarios
        .iter()
        .map(|s| s.vehicle.name.as_str())
        .collect();
    assert_eq!(names, ["A", "D"]);
    let request = app.handle_key(press(KeyCode::Char('c'))).unwrap();
    let names: Vec<&str> = request
        .job
        .scenarios
        .iter()
        .map(|s| s.vehicle.name.as_str())
        .collect();
    assert_eq!(
        names,
        ["A", "C", "E", "D"],
        "all categories, the selected one last"
    );
    let request = app.handle_key(press(KeyCode::Char('c'))).unwrap();
    assert_eq!(request.job.scenarios.len(), 1, "c again unmarks them");
}

#[test]
fn tabs_ask_for_their_analysis_once() {
    let mut app = app();
    let first = app.request().unwrap();
    let mut simulator = Simulator::new();
    app.apply(run_request(&mut simulator, compute, &first, &mut |_, _| true).unwrap());
    let sweep = app.handle_key(press(KeyCode::Char('2'))).unwrap();
    let Some(Analysis::Sweep {
        variable,
        cases,
        full: None,
    }) = &sweep.job.analysis
    else {
        panic!()
    };
    assert_eq!(*variable, SweepVariable::Speed);
    assert_eq!(cases[0].len(), 91);
    app.apply(run_request(&mut simulator, compute, &sweep, &mut |_, _| true).unwrap());
    assert!(matches!(
        app.studies.shown,
        Some((_, AnalysisResult::Sweep(..)))
    ));
    // A new speed moves the operating point only: the speed sweep is not recomputed.
    app.focus = Focus::Inputs;
    app.inputs.field = Field::Speed;
    let step = app.handle_key(press(KeyCode::Right)).unwrap();
    assert_eq!(step.job.analysis, None);
    // A new height changes the sweep.
    app.inputs.field = Field::Dimension(InputKey::HeightM);
    let step = app.handle_key(press(KeyCode::Right)).unwrap();
    assert!(step.job.analysis.is_some());
    // A digit on a numeric field is typed, not a view switch; from the vehicle list it is.
    assert_eq!(app.handle_key(press(KeyCode::Char('3'))), None);
    assert_eq!(app.inputs.editor.as_ref().unwrap().text, "3");
    app.handle_key(press(KeyCode::Esc));
    app.focus = Focus::Vehicles;
    let sensitivity = app.handle_key(press(KeyCode::Char('3'))).unwrap();
    assert!(
        matches!(sensitivity.job.analysis, Some(Analysis::Sensitivity { step, .. }) if step == 0.1)
    );
    let smaller = app.handle_key(press(KeyCode::Char('['))).unwrap();
    assert!(
        matches!(smaller.job.analysis, Some(Analysis::Sensitivity { step, .. }) if step == 0.05)
    );
}

#[test]
fn shapes_presets_and_the_tyre_are_inputs_too() {
    let mut app = app();
    app.request();
    app.focus = Focus::Inputs;
    app.inputs.field = Field::Shape;
    let request = app.handle_key(press(KeyCode::Right)).unwrap();
    assert_eq!(app.inputs.values.bump.shape(), Shape::Parabolic);
    assert_eq!(request.job.scenarios[0].bump.shape(), Shape::Parabolic);
    assert_eq!(
        app.inputs.values.fields()[2..4],
        [
            Field::Dimension(InputKey::LengthM),
            Field::Dimension(InputKey::HeightM)
        ]
    );
    assert!(
        !app.inputs.values.fields().contains(&Field::Profile),
        "the paper's profile is for circles"
    );
    app.handle_key(press(KeyCode::Right)); // cosine
    app.handle_key(press(KeyCode::Right)); // flat-top
    assert_eq!(app.inputs.values.bump.shape(), Shape::FlatTop);
    assert!(
        app.inputs
            .values
            .fields()
            .contains(&Field::Dimension(InputKey::RampShape))
    );
    // A preset by name, typed; then the next one with →.
    app.inputs.field = Field::Preset;
    app.handle_key(press(KeyCode::Enter));
    type_text(&mut app, "watts-75");
    app.handle_key(press(KeyCode::Enter));
    assert_eq!(app.inputs.values.preset.as_deref(), Some("watts-75"));
    app.handle_key(press(KeyCode::Right));
    assert_ne!(app.inputs.values.preset.as_deref(), Some("watts-75"));
    // Editing a dimension leaves the preset.
    app.inputs.field = Field::Shape;
    app.handle_key(press(KeyCode::Enter));
    for _ in 0..20 {
        app.handle_key(press(KeyCode::Backspace));
    }
    type_text(&mut app, "circular");
    app.handle_key(press(KeyCode::Enter));
    assert_eq!(app.inputs.values.bump.shape(), Shape::Circular);
    assert_eq!(app.inputs.values.preset, None);
    // The tyre toggles with Enter.
    app.inputs.field = Field::Enveloping;
    let request = app.handle_key(press(KeyCode::Enter)).unwrap();
    assert!(app.inputs.values.enveloping && request.job.scenarios[0].enveloping);
}

#[test]
fn a_bad_profile_path_is_refused_in_place() {
    let mut app = app();
    app.focus = Focus::Inputs;
    app.inputs.field = Field::Shape;
    app.handle_key(press(KeyCode::Enter));
    for _ in 0..20 {
        app.handle_key(press(KeyCode::Backspace));
    }
    type_text(&mut app, "/no/such/profile.csv");
    assert_eq!(app.handle_key(press(KeyCode::Enter)), None);
    let error = app.inputs.editor.as_ref().unwrap().error.clone().unwrap();
    assert!(error.contains("profile.csv"), "{error}");
    assert_eq!(app.inputs.values.bump, Bump::PAPER_EXAMPLE);
}

#[test]
fn the_form_edits_a_custom_copy() {
    let mut app = app();
    app.handle_key(press(KeyCode::Char('e')));
    assert_eq!(app.vehicle().name, "C-custom");
    assert!(matches!(app.overlay, Some(Overlay::Form(_))));
    // Row of front damping.
    let row = Form::TEXT_ROWS
        + PARAMETERS
            .iter()
            .position(|p| p.key == "front.damping_ns_per_m")
            .unwrap();
    for _ in 0..row {
        app.handle_key(press(KeyCode::Down));
    }
    app.handle_key(press(KeyCode::Enter));
    for _ in 0..6 {
        app.handle_key(press(KeyCode::Backspace));
    }
    type_text(&mut app, "-5");
    app.handle_key(press(KeyCode::Enter));
    assert!(
        app.form()
            .unwrap()
            .editor
            .as_ref()
            .unwrap()
            .error
            .as_ref()
            .unwrap()
            .contains("from 0 N·s/m to 1000000 N·s/m")
    );
    app.handle_key(press(KeyCode::Backspace));
    app.handle_key(press(KeyCode::Backspace));
    type_text(&mut app, "2500");
    assert!(app.handle_key(press(KeyCode::Enter)).is_some());
    assert_eq!(app.vehicle().front.damping_ns_per_m, 2500.0);
    assert_eq!(
        app.vehicles.entries[1].vehicle.front.damping_ns_per_m, 1700.0,
        "the original is untouched"
    );
}

#[test]
fn ctrl_s_saves_the_custom_vehicle_into_the_directory() {
    let dir = tempfile::tempdir().unwrap();
    let mut app = App::new(Options {
        vehicles_dir: Some(dir.path().to_path_buf()),
        ..Options::default()
    });
    app.handle_key(press(KeyCode::Char('e')));
    app.handle_key(KeyEvent {
        code: KeyCode::Char('s'),
        modifiers: KeyModifiers::CONTROL,
        kind: KeyEventKind::Press,
        state: KeyEventState::NONE,
    });
    let path = dir.path().join("C-custom.toml");
    assert!(path.is_file(), "{:?}", app.notice);
    assert_eq!(presets::load_vehicle_file(&path).unwrap(), *app.vehicle());
    assert!(
        app.vehicles
            .entries
            .iter()
            .any(|e| e.origin == Origin::File(path.clone()))
    );
    // The saved file is listed by the next start too.
    let again = App::new(Options {
        vehicles_dir: Some(dir.path().to_path_buf()),
        ..Options::default()
    });
    assert!(
        again
            .vehicles
            .entries
            .iter()
            .any(|e| e.vehicle.name == "C-custom" && e.origin == Origin::File(path.clone()))
    );
}

#[test]
fn esc_goes_back_and_never_quits() {
    // Tab Enter Esc Esc used to leave the app: Esc cancels the edit, then returns to the list.
    let mut app = app();
    app.handle_key(press(KeyCode::Tab));
    assert_eq!(app.focus, Focus::Inputs);
    app.handle_key(press(KeyCode::Enter));
    app.handle_key(press(KeyCode::Esc));
    assert!(app.inputs.editor.is_none() && !app.should_quit);
    app.handle_key(press(KeyCode::Esc));
    assert!(!app.should_quit);
    assert_eq!(app.focus, Focus::Vehicles);
    app.handle_key(press(KeyCode::Esc));
    assert!(!app.should_quit);
    app.handle_key(press(KeyCode::Char('q')));
    assert!(app.should_quit);
}

#[test]
fn typing_over_the_speed_replaces_it() {
    let mut app = app();
    app.focus = Focus::Inputs;
    app.inputs.field = Field::Speed;
    // `30` typed on the speed field: 30 km/h, not 5030 and not the sensitivity view.
    type_text(&mut app, "30");
    let request = app.handle_key(press(KeyCode::Enter)).unwrap();
    assert!((request.job.scenarios[0].speed_kmh() - 30.0).abs() < 1e-9);
    assert_eq!(app.tab, crate::tui::app::Tab::Simulation);
    // Enter on the field opens its value selected: typing replaces it too.
    app.handle_key(press(KeyCode::Enter));
    type_text(&mut app, "45");
    let request = app.handle_key(press(KeyCode::Enter)).unwrap();
    assert!((request.job.scenarios[0].speed_kmh() - 45.0).abs() < 1e-9);
    assert_eq!(app.tab, crate::tui::app::Tab::Simulation);
}

#[test]
fn the_design_view_asks_for_a_map_and_a_design_search_around_the_bump() {
    let mut app = app();
    let _ = app.request();
    let request = app.handle_key(press(KeyCode::Char('5'))).unwrap();
    assert_eq!(app.tab, Tab::Design);
    assert_eq!(app.focus, Focus::Map, "the arrows move the map's cursor");
    let Some(Analysis::Design {
        scenario,
        x,
        y,
        request: search,
    }) = &request.job.analysis
    else {
        panic!("{:?}", request.job.analysis)
    };
    assert_eq!(scenario.bump, Bump::PAPER_EXAMPLE);
    assert_eq!(x.values.first(), Some(&2.0));
    assert_eq!(x.values.last(), Some(&8.0));
    assert_eq!(y.values.len(), 13);
    assert_eq!(search.criteria.design_speed_kmh, 50.0);
    assert_eq!(search.criteria.legal_speed_kmh, 70.0);
    assert_eq!(search.fleet.len(), 1);
    assert_eq!(search.fleet[0].vehicle.name, "C");
    // Moving the cursor or changing the metric needs nothing computed.
    assert!(app.handle_key(press(KeyCode::Left)).is_none());
    assert!(app.handle_key(press(KeyCode::Char('m'))).is_none());
    assert_eq!(app.design.cursor, (3, 4));
}

#[test]
fn tab_reaches_the_map_only_in_the_design_view_and_leaving_it_moves_the_focus() {
    let mut app = app();
    let _ = app.handle_key(press(KeyCode::Tab));
    let _ = app.handle_key(press(KeyCode::Tab));
    assert_eq!(app.focus, Focus::Vehicles, "no map outside the design view");
    let _ = app.handle_key(press(KeyCode::Char('5')));
    let _ = app.handle_key(press(KeyCode::Tab));
    assert_eq!(app.focus, Focus::Vehicles);
    let _ = app.handle_key(press(KeyCode::Tab));
    assert_eq!(app.focus, Focus::Inputs);
    let _ = app.handle_key(press(KeyCode::Tab));
    assert_eq!(app.focus, Focus::Map);
    let _ = app.handle_key(press(KeyCode::Char('2')));
    assert_eq!(app.focus, Focus::Vehicles);
}

#[test]
fn enter_on_the_map_takes_the_design_into_the_simulation_view() {
    let mut app = app();
    let _ = app.handle_key(press(KeyCode::Char('5')));
    let _ = app.handle_key(press(KeyCode::Right));
    let _ = app.handle_key(press(KeyCode::Up));
    let request = app.handle_key(press(KeyCode::Enter)).unwrap();
    assert_eq!(app.tab, Tab::Simulation);
    assert_eq!(app.focus, Focus::Vehicles);
    let bump = &request.job.scenarios[0].bump;
    assert_eq!(bump.shape(), Shape::Circular);
    assert_eq!((bump.length_m(), bump.height_m()), (4.5, 0.0675));
    assert_eq!(app.inputs.values.bump, *bump);
    assert_eq!(app.inputs.values.preset, None);
    assert!(
        app.notice
            .as_ref()
            .unwrap()
            .text
            .contains("6.75 cm × length 4.5 m")
    );
    // Back in the design view, the grid is around the design taken.
    let _ = app.handle_key(press(KeyCode::Char('5')));
    assert_eq!(app.design.cursor, (4, 4));
    assert_eq!(app.design.grid.as_ref().unwrap().around, *bump);
}

#[test]
fn the_design_view_of_a_measured_profile_says_why_there_is_no_map() {
    let mut app = app();
    app.inputs.values.bump = Bump::profile_table(
        crate::model::road::ProfileTable::new(
            "test.csv",
            vec![(0.0, 0.0), (1.0, 0.05), (2.0, 0.0)],
        )
        .unwrap(),
    );
    let _ = app.handle_key(press(KeyCode::Char('5')));
    match &app.sync.status {
        Status::Failed(message) => assert!(message.contains("no dimensions"), "{message}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_chart_column_maps_to_a_time_and_a_click_there_places_the_cursor() {
    use crate::tui::view::simulation::{ChartArea, time_at};
    use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};
    use ratatui::layout::Rect;
    let mut app = App::new(Options {
        mouse: true,
        ..Options::default()
    });
    let mut simulator = Simulator::new();
    let request = app.request().unwrap();
    app.apply(run_request(&mut simulator, compute, &request, &mut |_, _| true).unwrap());
    let chart = ChartArea {
        chart: Rect::new(30, 1, 40, 12),
        plot: Rect::new(36, 2, 33, 8),
    };
    let sim = &app.simulation;
    let t_end = sim.t_end();
    // The first column is the axis' start, the last its end (the cursor stays within the
    // response's time); the times rise in equal steps between; outside the plot is nothing.
    assert_eq!(time_at(sim, &chart, 36), Some(0.0));
    assert_eq!(time_at(sim, &chart, 68), Some(t_end));
    let times: Vec<f64> = (36..68).map(|c| time_at(sim, &chart, c).unwrap()).collect();
    let step = times[1] - times[0];
    assert!(step > 0.0);
    for pair in times.windows(2).filter(|p| p[1] < t_end) {
        assert!((pair[1] - pair[0] - step).abs() < 1e-12, "{pair:?}");
    }
    assert_eq!(time_at(sim, &chart, 35), None);
    assert_eq!(time_at(sim, &chart, 69), None);
    // A click on a chart of the screen puts the cursor at the time of its column.
    let areas = crate::tui::view::Areas::new(Rect::new(0, 0, 100, 30), &app).unwrap();
    let pitch = areas.charts[1];
    let column = pitch.plot.x + 5;
    let expected = time_at(&app.simulation, &pitch, column).unwrap();
    let click = MouseEvent {
        kind: MouseEventKind::Down(MouseButton::Left),
        column,
        row: pitch.plot.y + 1,
        modifiers: KeyModifiers::NONE,
    };
    assert_eq!(app.handle_mouse(click, &areas), (true, None));
    assert_eq!(app.simulation.cursor_s, Some(expected));
    // Without the mouse asked for, a click does nothing.
    app.mouse = false;
    app.simulation.cursor_s = None;
    assert_eq!(app.handle_mouse(click, &areas), (false, None));
    assert_eq!(app.simulation.cursor_s, None);
}
