//! The terminal UI with the non-linear suspension: the switch, the struck stop on the
//! compression charts and the stop and damper figures in the peaks pane, driven by key events
//! with the real simulator run synchronously and snapshotted (`tests/snapshots/`).

mod common;

use bumpsim::model::suspension::SuspensionModel;
use bumpsim::tui::app::Field;
use common::tui::Harness;
use ratatui::crossterm::event::KeyCode;

/// D over the paper's 10 × 90 cm module at 30 km/h (Table 3), the non-linear suspension on.
fn d_on_the_module_with_stops(h: &mut Harness) {
    h.press(KeyCode::Down); // D
    h.press(KeyCode::Tab);
    h.set(Field::Dimension(bumpsim::InputKey::LengthM), "90cm");
    h.set(Field::Dimension(bumpsim::InputKey::HeightM), "10cm");
    h.set(Field::Speed, "30");
    h.press(KeyCode::Char('n'));
}

#[test]
fn the_switch_runs_the_non_linear_suspension_and_shows_the_struck_stop() {
    let mut h = Harness::new(100, 30);
    d_on_the_module_with_stops(&mut h);
    let (scenario, response) = h.app.simulation.selected().cloned().unwrap();
    assert_eq!(scenario.suspension, SuspensionModel::Nonlinear);
    assert_eq!(scenario.speed_kmh().round(), 30.0);
    assert_eq!(response, bumpsim::simulate(&scenario).unwrap());
    let forces = response
        .forces
        .as_ref()
        .expect("the non-linear run's forces");
    let peak = forces.front.bump_stop.peak_force.value;
    assert!(peak > 1000.0, "the front stop is struck: {peak} N");
    let text = h.text();
    assert!(
        text.contains("susp."),
        "the inputs pane shows the switch: {text}"
    );
    assert!(
        text.contains("F bump "),
        "the peaks pane lists the stop: {text}"
    );
    let kn = if peak >= 10e3 {
        format!("stop {:.1} kN", peak / 1e3)
    } else {
        format!("stop {:.2} kN", peak / 1e3)
    };
    assert!(
        text.contains(&format!("{kn} · Front compr")),
        "the chart's title gives {kn}: {text}"
    );
    insta::assert_snapshot!("nonlinear_d_10x90_30kmh_100x30", h.frame());
    // And off again: the paper's linear model, no forces.
    h.press(KeyCode::Char('n'));
    let (scenario, response) = h.app.simulation.selected().cloned().unwrap();
    assert_eq!(scenario.suspension, SuspensionModel::Linear);
    assert!(response.forces.is_none());
    assert!(!h.text().contains("susp."));
}

#[test]
fn the_non_linear_suspension_at_80x24() {
    let mut h = Harness::new(80, 24);
    d_on_the_module_with_stops(&mut h);
    let text = h.text();
    assert!(
        text.contains("F bump ") && text.contains(" kN · Front"),
        "{text}"
    );
    insta::assert_snapshot!("nonlinear_d_10x90_30kmh_80x24", h.frame());
}

/// With the full vehicle too, a struck bump stop is drawn on the wheel's compression chart and
/// its peak force, the full run's own, is in the chart's title.
#[test]
fn the_full_vehicle_shows_each_wheels_struck_stop_on_its_compression_chart() {
    let mut h = Harness::new(100, 30);
    d_on_the_module_with_stops(&mut h);
    h.press(KeyCode::Char('M'));
    let (scenario, _) = h.app.simulation.selected().cloned().unwrap();
    let full = bumpsim::FullScenario::new(scenario);
    let response = bumpsim::FullSimulator::new().simulate(&full).unwrap();
    let forces = response
        .forces
        .as_ref()
        .expect("the non-linear run's forces");
    let peak = forces.wheels[0].bump_stop.peak_force.value;
    assert!(peak > 500.0, "the front left stop is struck: {peak} N");
    let kn = if peak >= 10e3 {
        format!("stop {:.1} kN", peak / 1e3)
    } else {
        format!("stop {:.2} kN", peak / 1e3)
    };
    let text = h.text();
    assert!(
        // At 100×30 the title is longer than the chart: the force comes first.
        text.contains(&format!("{kn} · FL compression")),
        "the chart's title gives {kn}: {text}"
    );
    insta::assert_snapshot!("nonlinear_full_d_10x90_30kmh_100x30", text);
}
