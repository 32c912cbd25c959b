//! `bumpsim design`: the Spanish raised crossings at their design speeds, every returned design
//! passing the check it was found with, infeasible requests naming what stands in the way, and
//! bad input refused.

mod common;

use bumpsim::model::studies::check::check_scenario;
use bumpsim::model::studies::design::{DesignRequest, FreeDimension, Member, Role, design};
use bumpsim::{Bump, ProfileMode, RampShape, Scenario, Simulator, presets};
use common::{assert_rejected, bumpsim};
use serde_json::Value;

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let out = bumpsim()
        .args(args)
        .timeout(common::HANG_GUARD * 4)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// The Spanish Orden FOM/3053/2008 raised crossing: a trapezoid at most 10 cm high with a 4 m
/// plateau, ramps of 1 / 1.5 / 2.5 m for 30 / 40 / 50 km/h. Searched over height 5–10 cm and
/// ramps 0.5–4 m for the four paper cars, the legal speed 20 km/h above the design speed.
fn spanish(design_speed: &str) -> Value {
    let (code, stdout, stderr) = run(&[
        "design",
        "--shape",
        "flat-top",
        "--height",
        "5cm:10cm:1cm",
        "--ramp-length",
        "0.5:4:0.5",
        "--plateau-length",
        "4",
        "--design-speed",
        design_speed,
        "--speed-step",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    serde_json::from_str(&stdout).unwrap()
}

#[test]
fn the_spanish_crossings_have_feasible_designs_and_longer_ramps_for_higher_speeds() {
    let mut best_ramps = Vec::new();
    for speed in ["30", "40", "50"] {
        let report = spanish(speed);
        assert!(
            report["feasible"].as_u64().unwrap() > 0,
            "{speed}: {report}"
        );
        let best = &report["designs"][report["recommended"].as_u64().unwrap() as usize];
        assert_eq!(best["feasible"], true);
        assert_eq!(best["pareto"], true);
        assert!(best["smallest_margin"].as_f64().unwrap() >= 0.0);
        for v in best["vehicles"].as_array().unwrap() {
            assert!(v["fails"].as_array().unwrap().is_empty(), "{v}");
        }
        best_ramps.push(best["bump"]["ramp_length_m"].as_f64().unwrap());
    }
    // The norm's trend: the faster the design speed, the longer the ramp (1 / 1.5 / 2.5 m).
    assert!(
        best_ramps[0] <= best_ramps[1]
            && best_ramps[1] <= best_ramps[2]
            && best_ramps[0] < best_ramps[2],
        "{best_ramps:?}"
    );
}

#[test]
fn every_feasible_design_passes_the_check_it_was_found_with() {
    let fleet: Vec<Member> = ["A", "C", "D", "E"]
        .iter()
        .map(|n| Member {
            vehicle: presets::vehicle(n).unwrap(),
            role: Role::Calmed,
            straddle: false,
        })
        .chain(std::iter::once(Member {
            vehicle: presets::vehicle("E").unwrap(),
            role: Role::Emergency { response_kmh: 40.0 },
            straddle: false,
        }))
        .collect();
    let mut criteria = DesignRequest::criteria_for(40.0);
    criteria.speed_step_kmh = 5.0;
    let request = DesignRequest {
        shape: bumpsim::Shape::FlatTop,
        ramp_shape: RampShape::Cosine,
        fixed: vec![(bumpsim::InputKey::PlateauLengthM, 4.0)],
        free: vec![
            FreeDimension {
                key: bumpsim::InputKey::HeightM.into(),
                min: 0.06,
                max: 0.10,
                steps: 3,
            },
            FreeDimension {
                key: bumpsim::InputKey::RampLengthM.into(),
                min: 1.0,
                max: 3.0,
                steps: 5,
            },
        ],
        fleet,
        criteria,
        template: Scenario::new(
            presets::vehicle("C").unwrap(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            40.0,
        ),
        model: bumpsim::model::studies::design::DesignModel::Half,
    };
    let outcome = design(&request, &|| {}).unwrap();
    assert!(outcome.recommended.is_some(), "{}", outcome.reason);
    let mut simulator = Simulator::new();
    for d in &outcome.designs {
        let passes_all = request.fleet.iter().all(|m| {
            let mut c = request.criteria;
            if let Role::Emergency { response_kmh } = m.role {
                c.design_speed_kmh = response_kmh;
                c.legal_speed_kmh = c.legal_speed_kmh.max(response_kmh);
            }
            let check =
                check_scenario(&mut simulator, &request.scenario(m, d.bump.clone()), &c).unwrap();
            match m.role {
                Role::Calmed => check.passes(),
                _ => {
                    check.comfortable_at_design_speed
                        && check.wheels_stay_on_the_road()
                        && check.suspension_within_travel()
                }
            }
        });
        assert_eq!(d.feasible, passes_all, "{:?}", d.bump);
        assert!(matches!(d.bump, Bump::FlatTop { .. }));
    }
}

#[test]
fn an_infeasible_request_exits_1_and_names_the_criterion_and_vehicle() {
    let (code, stdout, stderr) = run(&[
        "design",
        "--height",
        "0.10:0.12:0.02",
        "--ramp-length",
        "0.3:0.5:0.2",
        "--plateau-length",
        "4",
        "--design-speed",
        "30",
        "--vehicles",
        "C",
        "--emergency",
        "E@60",
    ]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stdout.contains(
            "no feasible design: no design in the bounds can meet: comfortable at the comfort speed (failed by C, E over every design)"
        ),
        "{stdout}"
    );
    assert!(stdout.contains("never met by C, E"), "{stdout}");
}

#[test]
fn the_csv_has_one_row_per_design_and_marks_the_recommendation() {
    let (code, stdout, stderr) = run(&[
        "design",
        "--shape",
        "cosine",
        "--length",
        "3:5:1",
        "--height",
        "0.08:0.12:0.02",
        "--design-speed",
        "30",
        "--vehicles",
        "C,D",
        "--format",
        "csv",
    ]);
    assert!(code == Some(0) || code == Some(1), "{stderr}");
    let lines: Vec<&str> = stdout.lines().collect();
    assert!(
        lines[0].starts_with(
            "height_m,length_m,feasible,pareto,recommended,comfort_margin,effect_margin,grip_margin"
        ) || lines[0].starts_with(
            "length_m,height_m,feasible,pareto,recommended,comfort_margin,effect_margin,grip_margin"
        ),
        "{}",
        lines[0]
    );
    assert_eq!(lines.len(), 1 + 9);
    let recommended = lines[1..]
        .iter()
        .filter(|l| l.split(',').nth(4) == Some("true"))
        .count();
    assert_eq!(recommended, usize::from(code == Some(0)));
}

#[test]
fn bad_design_input_is_refused_with_the_field() {
    let base = ["design", "--plateau-length", "4", "--design-speed", "30"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        base.iter().copied().chain(extra.iter().copied()).collect()
    };
    assert_rejected(&with(&["--height", "0.06"]), &["design", "one or two"]);
    assert_rejected(
        &with(&["--height", "0.1:0.05:0.01", "--ramp-length", "1"]),
        &["height"],
    );
    assert_rejected(
        &with(&["--height", "0.05:0.1", "--ramp-length", "1"]),
        &["height", "min:max:step"],
    );
    assert_rejected(
        &with(&["--height", "0.05:0.1:0.01", "--length", "3"]),
        &["length", "flat-top bump has no length"],
    );
    assert_rejected(
        &with(&["--height", "0.05:0.1:0.01", "--legal-reaction", "awful"]),
        &["legal-reaction", "very-uncomfortable"],
    );
    assert_rejected(
        &with(&["--height", "0.05:0.1:0.01", "--emergency", "E"]),
        &["emergency", "VEHICLE@SPEED"],
    );
    assert_rejected(
        &with(&["--height", "0.05:0.1:0.0001"]),
        &["height", "at most 200"],
    );
}

/// A bus route (Australian guidance for humps on bus routes: a 100 mm raised platform 8 m long,
/// 2.0 m and 2.5 m ramps acceptable for buses up to 24 km/h, the 2.5 m ramps letting cars go
/// too fast): the search finds ramps that carry the city bus comfortably at 24 km/h while the
/// cars are punished at 45 km/h, and the longest ramps fail only on the cars' punishment.
#[test]
fn a_bus_route_platform_carries_the_bus_and_still_calms_the_cars() {
    let (code, stdout, stderr) = run(&[
        "design",
        "--height",
        "0.1",
        "--ramp-length",
        "1:3:0.5",
        "--plateau-length",
        "8",
        "--design-speed",
        "25",
        "--vehicles",
        "A,C,D,E",
        "--through",
        "city-bus@24",
        "--speed-step",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    let report: Value = serde_json::from_str(&stdout).unwrap();
    let designs = report["designs"].as_array().unwrap();
    let bus = |d: &Value| -> Value {
        d["vehicles"]
            .as_array()
            .unwrap()
            .iter()
            .find(|v| v["vehicle"] == "city-bus")
            .unwrap()
            .clone()
    };
    let feasible: Vec<&Value> = designs.iter().filter(|d| d["feasible"] == true).collect();
    assert!(!feasible.is_empty());
    for d in &feasible {
        let b = bus(d);
        assert_eq!(b["role"], "through");
        assert!(b["peak_at_comfort_speed_mps2"].as_f64().unwrap() <= 4.905);
    }
    let longest = designs.last().unwrap();
    assert_eq!(longest["values"][0], 3.0);
    assert_eq!(longest["feasible"], false);
    assert!(bus(longest)["fails"].as_array().unwrap().is_empty());
    for v in longest["vehicles"].as_array().unwrap() {
        for f in v["fails"].as_array().unwrap() {
            assert_eq!(f, "effect", "{v}");
        }
    }
}
