//! The terminal UI with the full vehicle: `B` puts a city bus, a fire engine and car C over the
//! TRL PR32 bus cushion, crossed centred; which wheels meet the cushion follows from the track
//! widths and is shown, and every number is the library's (`bumpsim run --model full`).

mod common;

use common::tui::Harness;

impl Harness {
    /// `B`, then the fire engine unmarked: the bus and the car over the cushion.
    fn bus_and_car(width: u16, height: u16) -> Harness {
        let mut h = Harness::new(width, height);
        h.key('B');
        let fire = h
            .app
            .vehicles
            .entries
            .iter()
            .position(|e| e.vehicle.name == "fire-engine")
            .expect("the fleet is in the vehicle list");
        h.app.vehicles.marked[fire] = false;
        h.refresh();
        h
    }
}

/// The line of the key that names a vehicle.
fn key_line<'a>(text: &'a str, name: &str) -> &'a str {
    text.lines()
        .find(|l| l.contains(&format!(" {name} ")) && l.contains("FL "))
        .unwrap_or_else(|| panic!("no key line for {name} in\n{text}"))
}

#[test]
fn a_bus_and_a_car_over_the_pr32_cushion_at_80x24_and_100x30() {
    for (w, h, name) in [
        (80, 24, "pr32_bus_and_car_80x24"),
        (100, 30, "pr32_bus_and_car_100x30"),
    ] {
        let mut harness = Harness::bus_and_car(w, h);
        let text = harness.text();
        // The bus's 2.1 m front track straddles the 1.4 m plateau and its side ramps; its rear
        // twin wheels (1.8 m) ride the side ramps; the car's wheels all ride the cushion.
        let bus = key_line(&text, "city-bus");
        assert!(bus.contains("FL –") && bus.contains("FR –"), "{bus}");
        assert!(!bus.contains("RL –") && !bus.contains("RR –"), "{bus}");
        let car = key_line(&text, "C");
        assert!(!car.contains('–'), "{car}");
        assert!(text.contains("cushion 1.4"), "{text}");
        // The peaks pane has no room for four wheel rows: one line keeps their verdict.
        assert!(text.contains("4 wheels ok · least 0.13"), "{text}");
        insta::assert_snapshot!(name, text);
    }
}

#[test]
fn the_screen_shows_the_librarys_numbers() {
    use bumpsim::{FullScenario, Scenario, bumps, presets};
    let mut h = Harness::bus_and_car(100, 30);
    let text = h.text();
    let preset = bumps::bump_preset("pr32-bus-cushion").unwrap();
    let mut full = FullScenario::new(Scenario::new(
        presets::vehicle("C").unwrap(),
        preset.bump.clone(),
        bumpsim::ProfileMode::Exact,
        25.0,
    ));
    full.lateral = preset.lateral;
    let response = bumpsim::FullSimulator::new().simulate(&full).unwrap();
    let shown = format!(
        "accel {:.2} m/s²",
        response.response.peaks.vertical_acceleration.value
    );
    assert!(text.contains(&shown), "{shown} not in\n{text}");
    let top = response.road_m[0].iter().fold(0.0f64, |m, &v| m.max(v));
    assert!(
        key_line(&text, "C").contains(&format!("FL {:.0} mm", top * 1e3)),
        "{text}"
    );
}

#[test]
fn m_switches_the_model_and_the_wheel_and_offset_keys_follow() {
    let mut h = Harness::new(100, 30);
    assert!(h.text().contains("R 33.363 m") || !h.app.fullcar.full);
    h.key('M');
    assert!(h.app.fullcar.full);
    let text = h.text();
    assert!(text.contains("full · full width · off 0 m"), "{text}");
    assert!(text.contains("FL compression (mm)"), "{text}");
    h.key('w');
    assert!(h.text().contains("FR compression (mm)"));
    h.key('(');
    assert!(h.text().contains("off 0.1 m"));
    assert_eq!(h.app.fullcar.offset_m, 0.1);
    h.key('M');
    assert!(!h.app.fullcar.full);
    assert!(!h.text().contains("FR compression"));
}

/// The sensitivity, validation and design views run the half-car: with the full vehicle on,
/// each says so on its first line, at the smallest size too, and the note goes with the full
/// vehicle; the sweep runs the full vehicle.
#[test]
fn the_study_views_say_they_run_the_half_car_while_the_full_vehicle_is_on() {
    for (width, height) in [(80, 24), (100, 30)] {
        let mut h = Harness::new(width, height);
        h.key('B');
        assert!(!h.text().contains("half-car here"));
        // The sweep runs the full vehicle itself.
        h.key('2');
        let text = h.text();
        assert!(
            !text.contains("half-car here") && !text.contains("half-car in this view"),
            "{text}"
        );
        assert!(text.contains("· full"), "the sweep's title says so: {text}");
        // The peaks pane beside it is the selected vehicle's half-car run, and says so.
        assert!(text.contains("· half-car"), "{text}");
        for tab in ['3', '4', '5'] {
            h.key(tab);
            let text = h.text();
            assert!(
                text.contains("half-car here") || text.contains("half-car in this view"),
                "tab {tab} at {width}x{height}:\n{text}"
            );
        }
        h.key('M');
        assert!(!h.text().contains("half-car"), "{}", h.text());
    }
}

/// `a` steps the acceleration chart through the occupant points of the vehicles on screen (the
/// selected vehicle's first), then back to the centre of gravity; a vehicle without the point
/// is left off the chart and named in the notice.
#[test]
fn a_steps_the_acceleration_chart_through_the_seats() {
    let mut h = Harness::bus_and_car(100, 30);
    assert!(h.text().contains("vertical acceleration (m/s²)"));
    // The bus (its seats) is on screen; the selected vehicle is car C, which has none.
    h.key('a');
    assert_eq!(h.app.fullcar.seat.as_deref(), Some("driver"));
    let text = h.text();
    assert!(text.contains("driver: acceleration (m/s²)"), "{text}");
    assert!(
        text.contains("not drawn for C: no such point"),
        "the notice names the vehicle left off: {text}"
    );
    insta::assert_snapshot!("pr32_bus_and_car_driver_seat_100x30", text);
    h.key('a');
    assert_eq!(h.app.fullcar.seat.as_deref(), Some("standing, centre"));
    h.key('a');
    assert_eq!(h.app.fullcar.seat.as_deref(), Some("rear bench"));
    h.key('a');
    assert_eq!(h.app.fullcar.seat, None);
    assert!(h.text().contains("vertical acceleration (m/s²)"));
    // The half-car has no occupant points: refused, nothing changes.
    h.key('M');
    h.key('a');
    assert_eq!(h.app.fullcar.seat, None);
    assert!(h.text().contains("press M"));
}
