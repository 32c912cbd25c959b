//! The figure of each command, built from the results its table prints.

use crate::model::assess::Assessment;
use crate::model::fullcar::{Corner, FullAssessment, FullResponse, FullScenario};
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::model::safety::Safety;
use crate::model::scenario::Scenario;
use crate::model::studies::check::{DesignCriteria, VehicleCheck};
use crate::model::studies::full::FullSweepPoint;
use crate::model::studies::run::RunOutcome;
use crate::model::studies::sensitivity::Sensitivity;
use crate::model::studies::sweep::{SweepPoint, SweepVariable};
use crate::model::studies::validation::ValidationReport;
use crate::plot::{Figure, Level, Mark, Panel, Series};
use crate::report::{describe_bump, trim_float};

/// A signal's series in the unit a figure shows it in: compressions in mm.
fn shown(signal: Signal) -> (f64, &'static str) {
    match signal {
        Signal::VerticalAcceleration => (1.0, "m/s²"),
        Signal::Pitch => (1.0, "deg"),
        Signal::FrontCompression | Signal::RearCompression => (1e3, "mm"),
    }
}

fn axis_label(signal: Signal) -> String {
    let (_, unit) = shown(signal);
    let name = match signal {
        Signal::VerticalAcceleration => "vertical acceleration",
        Signal::Pitch => "pitch, nose down",
        Signal::FrontCompression => "front compression",
        Signal::RearCompression => "rear compression",
    };
    format!("{name} ({unit})")
}

fn panel_title(signal: Signal) -> &'static str {
    match signal {
        Signal::VerticalAcceleration => "vertical acceleration at the centre of gravity",
        Signal::Pitch => "pitch angle",
        Signal::FrontCompression => "front suspension compression",
        Signal::RearCompression => "rear suspension compression",
    }
}

/// The verdict of one run in words: each safety warning, or that there is none.
pub fn safety_verdict(safety: &Safety) -> Vec<String> {
    let warnings = safety.warnings();
    if warnings.is_empty() {
        vec!["both wheels stay on the road and both suspensions within their travel".to_string()]
    } else {
        warnings.iter().map(ToString::to_string).collect()
    }
}

fn run_title(outcome: &RunOutcome) -> String {
    let s = &outcome.scenario;
    format!(
        "{} over {} at {} km/h",
        s.vehicle.name,
        describe_bump(&s.bump, s.profile),
        trim_float(s.speed_kmh())
    )
}

/// `bumpsim run`: the four signals against time, the road under the wheels beneath each, the
/// wheel events marked, and the verdict in the caption.
pub fn run_figure(outcome: &RunOutcome) -> Figure {
    let r = &outcome.response;
    let a = &outcome.assessment;
    let road = |values: &[f64], label: &str| {
        Series::line(
            label,
            r.t_s
                .iter()
                .zip(values)
                .map(|(&t, &z)| (t, z * 1e3))
                .collect(),
        )
    };
    let e = r.events;
    let marks = vec![
        Mark {
            x: e.front_on_s,
            label: "front on".into(),
        },
        Mark {
            x: e.rear_on_s,
            label: "rear on".into(),
        },
    ];
    let panels = Signal::ALL
        .into_iter()
        .map(|signal| {
            let values = r.signal(signal);
            let (scale, unit) = shown(signal);
            let peak = r.peaks.of(signal);
            let series = Series::line(
                format!(
                    "{} (peak {} {} at {} s)",
                    outcome.scenario.vehicle.name,
                    trim_float(round_to(peak.value * scale, 4)),
                    unit,
                    trim_float(round_to(peak.time_s, 3))
                ),
                r.t_s
                    .iter()
                    .zip(values)
                    .map(|(&t, &v)| (t, v * scale))
                    .collect(),
            );
            let secondary = match signal {
                Signal::FrontCompression => {
                    vec![road(&r.road_front_m, "road under the front wheel")]
                }
                Signal::RearCompression => vec![road(&r.road_rear_m, "road under the rear wheel")],
                _ => vec![
                    road(&r.road_front_m, "road under the front wheel"),
                    road(&r.road_rear_m, "road under the rear wheel"),
                ],
            };
            Panel {
                title: panel_title(signal).to_string(),
                y_label: axis_label(signal),
                series: vec![series],
                secondary,
                secondary_label: "road (mm)".to_string(),
                marks: marks.clone(),
                levels: Vec::new(),
            }
        })
        .collect();
    let c = &a.comfort;
    Figure {
        title: run_title(outcome),
        x_label: "time (s)".to_string(),
        panels,
        caption: safety_verdict(&a.safety)
            .into_iter()
            .enumerate()
            .map(|(i, line)| {
                if i == 0 {
                    format!("verdict: {line}")
                } else {
                    line
                }
            })
            .chain(std::iter::once(format!(
                "comfort (ISO 2631-1): {}, MTVV {} m/s²; smallest tyre load front {} × static, rear {} × static ({} tyre)",
                c.band,
                trim_float(round_to(c.mtvv.value, 3)),
                trim_float(round_to(a.safety.front.min_load_ratio, 2)),
                trim_float(round_to(a.safety.rear.min_load_ratio, 2)),
                a.safety.tyre_contact.name()
            )))
            .collect(),
    }
}

/// `value` to `digits` significant digits, for labels.
fn round_to(value: f64, digits: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let scale = 10f64.powi(digits - 1 - value.abs().log10().floor() as i32);
    (value * scale).round() / scale
}

/// `bumpsim compare`: the four signals of several vehicles over the same bump, one colour per
/// vehicle, the road under the first vehicle's wheels, each vehicle's verdict in the caption.
pub fn compare_figure(outcomes: &[(&Scenario, &Response, &Assessment)]) -> Figure {
    let Some(&(first_scenario, r0, _)) = outcomes.first() else {
        return Figure::default();
    };
    let road = |values: &[f64], label: &str| {
        Series::line(
            label,
            r0.t_s
                .iter()
                .zip(values)
                .map(|(&t, &z)| (t, z * 1e3))
                .collect(),
        )
    };
    let panels = Signal::ALL
        .into_iter()
        .map(|signal| {
            let series = outcomes
                .iter()
                .map(|&(s, r, _)| {
                    let values = r.signal(signal);
                    let (scale, unit) = shown(signal);
                    Series::line(
                        format!(
                            "{} (peak {} {unit})",
                            s.vehicle.name,
                            trim_float(round_to(r.peaks.of(signal).value * scale, 4))
                        ),
                        r.t_s
                            .iter()
                            .zip(values)
                            .map(|(&t, &v)| (t, v * scale))
                            .collect(),
                    )
                })
                .collect();
            let name = &first_scenario.vehicle.name;
            let secondary = match signal {
                Signal::RearCompression => {
                    vec![road(
                        &r0.road_rear_m,
                        &format!("road under {name}'s rear wheel"),
                    )]
                }
                _ => vec![road(
                    &r0.road_front_m,
                    &format!("road under {name}'s front wheel"),
                )],
            };
            Panel {
                title: panel_title(signal).to_string(),
                y_label: axis_label(signal),
                series,
                secondary,
                secondary_label: "road (mm)".to_string(),
                marks: Vec::new(),
                levels: Vec::new(),
            }
        })
        .collect();
    let s = first_scenario;
    Figure {
        title: format!(
            "{} at {} km/h",
            describe_bump(&s.bump, s.profile),
            trim_float(s.speed_kmh())
        ),
        x_label: "time (s)".to_string(),
        panels,
        caption: outcomes
            .iter()
            .map(|&(s, _, a)| {
                let safety = &a.safety;
                let verdict = if safety.warnings().is_empty() {
                    "stays on the road and within its travel".to_string()
                } else {
                    let mut what = Vec::new();
                    if safety.front.airborne_s > 0.0 {
                        what.push("front wheel leaves the road");
                    }
                    if safety.rear.airborne_s > 0.0 {
                        what.push("rear wheel leaves the road");
                    }
                    if safety.any_stop_hit() {
                        what.push("a suspension stop is struck");
                    }
                    what.join(", ")
                };
                format!("{}: {verdict}; comfort {}", s.vehicle.name, a.comfort.band)
            })
            .collect(),
    }
}

/// A speed at which a criterion first fails for one vehicle, to be marked on a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    /// The vehicle.
    pub vehicle: String,
    /// What fails there (`front wheel lifts off`).
    pub what: String,
    /// The swept value (km/h or m).
    pub value: f64,
}

/// The figure of `bumpsim sweep --model full`: the peaks of each vehicle against the swept
/// input, and where each wheel first leaves the road or strikes a stop. `rows` holds each
/// point with the index of its vehicle in `bases`.
pub fn full_sweep_figure(
    variable: SweepVariable,
    bases: &[FullScenario],
    rows: &[(usize, FullSweepPoint)],
) -> Figure {
    use crate::model::studies::full::WheelVerdict;
    let mut vehicles = Vec::new();
    let mut crossings = Vec::new();
    for (i, base) in bases.iter().enumerate() {
        let name = base.scenario.vehicle.name.clone();
        let points: Vec<&FullSweepPoint> = rows
            .iter()
            .filter(|(v, _)| *v == i)
            .map(|(_, p)| p)
            .collect();
        for corner in Corner::ALL {
            for (what, fails) in [
                (
                    "leaves the road",
                    WheelVerdict::lift_off as fn(&WheelVerdict) -> bool,
                ),
                ("strikes a stop", WheelVerdict::stop_struck),
            ] {
                if let Some(p) = points.iter().find(|p| fails(p.full.wheel(corner))) {
                    crossings.push(Crossing {
                        vehicle: name.clone(),
                        what: format!("{} wheel {what}", corner.name()),
                        value: p.value,
                    });
                }
            }
        }
        let points = points
            .iter()
            .map(|p| crate::model::studies::sweep::SweepPoint {
                value: p.value,
                peaks: p.peaks,
                verdict: p.verdict,
            })
            .collect();
        vehicles.push((name, points));
    }
    let Some(base) = bases.first() else {
        return Figure::default();
    };
    let title = format!(
        "peaks against {} over {}, {}",
        variable.name(),
        describe_bump(&base.scenario.bump, base.scenario.profile),
        crate::report::full::describe_layout(base)
    );
    sweep_figure(&title, variable, &vehicles, &crossings)
}

/// `bumpsim sweep`: each peak against the swept variable, one curve per vehicle, with the
/// values where a safety criterion first fails marked.
pub fn sweep_figure(
    title: &str,
    variable: SweepVariable,
    vehicles: &[(String, Vec<SweepPoint>)],
    crossings: &[Crossing],
) -> Figure {
    let panels = Signal::ALL
        .into_iter()
        .map(|signal| {
            let (scale, _) = shown(signal);
            Panel {
                title: signal.peak_label().to_string(),
                y_label: axis_label(signal),
                series: vehicles
                    .iter()
                    .map(|(name, points)| {
                        Series::line(
                            name.clone(),
                            points
                                .iter()
                                .map(|p| (p.value, p.peaks.of(signal).value * scale))
                                .collect(),
                        )
                    })
                    .collect(),
                marks: crossings
                    .iter()
                    .map(|c| Mark {
                        x: c.value,
                        label: format!("{}: {}", c.vehicle, c.what),
                    })
                    .collect(),
                ..Panel::default()
            }
        })
        .collect();
    let mut caption: Vec<String> = crossings
        .iter()
        .map(|c| {
            format!(
                "{}: {} from {} {}",
                c.vehicle,
                c.what,
                trim_float(c.value),
                variable.unit()
            )
        })
        .collect();
    if caption.is_empty() {
        caption.push(format!(
            "verdict: no wheel leaves the road and no suspension stop is struck over the swept {}",
            variable.name()
        ));
    } else {
        caption.insert(0, "verdict: where each criterion first fails".to_string());
    }
    Figure {
        title: title.to_string(),
        x_label: format!("{} ({})", variable.name(), variable.unit()),
        panels,
        caption,
    }
}

/// The safety crossings of a sweep over speed read from its points' runs: the first swept value
/// at which each wheel leaves the road and at which a stop is struck, per vehicle.
pub fn crossings_from_safety(vehicle: &str, points: &[(f64, &Safety)]) -> Vec<Crossing> {
    let mut out = Vec::new();
    let first = |what: &str, fails: &dyn Fn(&Safety) -> bool| {
        points
            .iter()
            .find(|(_, s)| fails(s))
            .map(|&(value, _)| Crossing {
                vehicle: vehicle.to_string(),
                what: what.to_string(),
                value,
            })
    };
    out.extend(first("front wheel leaves the road", &|s| {
        s.front.airborne_s > 0.0
    }));
    out.extend(first("rear wheel leaves the road", &|s| {
        s.rear.airborne_s > 0.0
    }));
    out.extend(first("a suspension stop is struck", &|s| s.any_stop_hit()));
    out
}

/// `bumpsim sensitivity`: the change of each peak when each input moves by −step and +step,
/// one panel per peak, one curve per direction over the inputs in order of influence.
pub fn sensitivity_figure(title: &str, sensitivity: &Sensitivity, sort_by: Signal) -> Figure {
    let rows = sensitivity.sorted_by(sort_by);
    let panels = Signal::ALL
        .into_iter()
        .map(|signal| {
            let i = signal as usize;
            let dots = |pick: &dyn Fn(
                &crate::model::studies::sensitivity::SensitivityRow,
            ) -> Option<[f64; 4]>,
                        label: &str| Series {
                label: label.to_string(),
                points: rows
                    .iter()
                    .enumerate()
                    .filter_map(|(k, row)| pick(row).map(|v| ((k + 1) as f64, v[i])))
                    .collect(),
                dots: true,
            };
            let step = trim_float(sensitivity.step * 100.0);
            Panel {
                title: format!("change of the {}", signal.peak_label()),
                y_label: "change (%)".to_string(),
                series: vec![
                    dots(&|r| r.minus_pct, &format!("input −{step} %")),
                    dots(&|r| r.plus_pct, &format!("input +{step} %")),
                ],
                levels: vec![Level {
                    y: 0.0,
                    label: "no change".to_string(),
                }],
                ..Panel::default()
            }
        })
        .collect();
    let mut caption = Vec::new();
    if let Some(top) = rows.first() {
        let i = sort_by as usize;
        let pct = |v: Option<[f64; 4]>| {
            v.map_or("–".to_string(), |v| format!("{:+} %", round_to(v[i], 3)))
        };
        caption.push(format!(
            "verdict: the {} is most sensitive to the {} ({} for −{} %, {} for +{} %)",
            sort_by.peak_label(),
            top.label,
            pct(top.minus_pct),
            trim_float(sensitivity.step * 100.0),
            pct(top.plus_pct),
            trim_float(sensitivity.step * 100.0)
        ));
    }
    caption.push(format!(
        "inputs by influence on the {} (x = rank): {}",
        sort_by.peak_label(),
        rows.iter()
            .enumerate()
            .take(12)
            .map(|(k, r)| format!("{} {}", k + 1, r.label))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    Figure {
        title: title.to_string(),
        x_label: "input, by rank of influence".to_string(),
        panels,
        caption,
    }
}

/// `bumpsim validate`: our peak and the paper's model's against the measured peak, case by case,
/// with the line of perfect agreement.
pub fn validate_figure(report: &ValidationReport) -> Figure {
    let measured: Vec<f64> = report.rows.iter().map(|r| r.case.measured_mps2).collect();
    let top = measured
        .iter()
        .chain(report.rows.iter().map(|r| &r.simulated_mps2))
        .fold(0.0_f64, |m, &v| m.max(v));
    let panel = Panel {
        title: "peak vertical acceleration, simulated against measured".to_string(),
        y_label: "simulated (m/s²)".to_string(),
        series: vec![
            Series {
                label: "bumpsim".to_string(),
                points: report
                    .rows
                    .iter()
                    .map(|r| (r.case.measured_mps2, r.simulated_mps2))
                    .collect(),
                dots: true,
            },
            Series {
                label: "the paper's model".to_string(),
                points: report
                    .rows
                    .iter()
                    .filter_map(|r| {
                        r.case
                            .paper_simulated_mps2
                            .map(|p| (r.case.measured_mps2, p))
                    })
                    .collect(),
                dots: true,
            },
            Series::line("agreement", vec![(0.0, 0.0), (top * 1.05, top * 1.05)]),
        ],
        ..Panel::default()
    };
    let s = &report.summary;
    Figure {
        title: format!(
            "validation against road measurements, vehicle {}",
            report.vehicle.name
        ),
        x_label: "measured (m/s²)".to_string(),
        panels: vec![panel],
        caption: vec![format!(
            "verdict: mean |error| {} % (largest {} %){}, over {} cases",
            trim_float(round_to(s.mean_abs_error_pct, 3)),
            trim_float(round_to(s.max_abs_error_pct, 3)),
            match (s.paper_mean_abs_error_pct, s.paper_max_abs_error_pct) {
                (Some(mean), Some(max)) => format!(
                    "; the paper's model {} % (largest {} %)",
                    trim_float(round_to(mean, 3)),
                    trim_float(round_to(max, 3))
                ),
                _ => String::new(),
            },
            report.rows.len()
        )],
    }
}

/// `bumpsim check`: peak acceleration and smallest tyre load against speed for every vehicle,
/// with the discomfort limit, the design and legal speeds and the speeds where a check fails.
pub fn check_figure(
    title: &str,
    criteria: &DesignCriteria,
    discomfort_limit_mps2: f64,
    checks: &[VehicleCheck],
) -> Figure {
    let mut marks = vec![
        Mark {
            x: criteria.design_speed_kmh,
            label: "design speed".to_string(),
        },
        Mark {
            x: criteria.legal_speed_kmh,
            label: "legal speed".to_string(),
        },
    ];
    for c in checks {
        if let Some(v) = c.lift_off_from_kmh {
            marks.push(Mark {
                x: v,
                label: format!("{}: lift-off", c.vehicle),
            });
        }
        if let Some(v) = c.stop_strike_from_kmh {
            marks.push(Mark {
                x: v,
                label: format!("{}: stop struck", c.vehicle),
            });
        }
    }
    let acceleration = Panel {
        title: "peak vertical acceleration at the centre of gravity".to_string(),
        y_label: "vertical acceleration (m/s²)".to_string(),
        series: checks
            .iter()
            .map(|c| {
                Series::line(
                    c.vehicle.clone(),
                    c.speeds
                        .iter()
                        .map(|s| (s.speed_kmh, s.peak_acceleration_mps2))
                        .collect(),
                )
            })
            .collect(),
        marks: marks.clone(),
        levels: vec![Level {
            y: discomfort_limit_mps2,
            label: format!(
                "discomfort limit {} m/s²",
                trim_float(round_to(discomfort_limit_mps2, 3))
            ),
        }],
        ..Panel::default()
    };
    let loads = Panel {
        title: "smallest tyre load over the static load (below 0: the wheel leaves the road)"
            .to_string(),
        y_label: "smallest load / static".to_string(),
        series: checks
            .iter()
            .flat_map(|c| {
                [("front", 0), ("rear", 1)].map(|(axle, i)| {
                    Series::line(
                        format!("{} {axle}", c.vehicle),
                        c.speeds
                            .iter()
                            .map(|s| (s.speed_kmh, s.min_load_ratio[i]))
                            .collect(),
                    )
                })
            })
            .collect(),
        marks,
        levels: vec![Level {
            y: 0.0,
            label: "lift-off".to_string(),
        }],
        ..Panel::default()
    };
    let caption = checks
        .iter()
        .map(|c| {
            let pass = c.passes();
            format!(
                "{}: {} (comfortable at the design speed: {}, unpleasant at the legal speed: {}, lift-off {}, stop strike {})",
                c.vehicle,
                if pass { "PASS" } else { "FAIL" },
                yes_no(c.comfortable_at_design_speed),
                yes_no(c.unpleasant_at_legal_speed),
                from_kmh(c.lift_off_from_kmh),
                from_kmh(c.stop_strike_from_kmh)
            )
        })
        .collect();
    Figure {
        title: title.to_string(),
        x_label: "speed (km/h)".to_string(),
        panels: vec![acceleration, loads],
        caption,
    }
}

fn yes_no(v: bool) -> &'static str {
    if v { "yes" } else { "no" }
}

fn from_kmh(v: Option<f64>) -> String {
    v.map_or("never".to_string(), |v| {
        format!("from {} km/h", trim_float(v))
    })
}

/// `bumpsim run --model full` and `compare --model full`: each vehicle's vertical acceleration,
/// pitch and roll, then each wheel's compression with the road under that wheel of the first
/// vehicle; the caption says which wheels of each vehicle leave the road or strike a stop, and
/// its comfort band.
pub fn full_figure(runs: &[(&FullScenario, &FullResponse, &FullAssessment)]) -> Figure {
    let Some(&(first, r0, _)) = runs.first() else {
        return Figure::default();
    };
    let curve = |t: &[f64], values: &[f64], scale: f64| -> Vec<(f64, f64)> {
        t.iter()
            .zip(values)
            .map(|(&t, &v)| (t, v * scale))
            .collect()
    };
    let peak_of = |values: &[f64]| values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let body = |title: &str,
                y_label: &str,
                scale: f64,
                unit: &str,
                pick: &dyn Fn(&FullResponse) -> &[f64]| {
        Panel {
            title: title.to_string(),
            y_label: y_label.to_string(),
            series: runs
                .iter()
                .map(|&(f, r, _)| {
                    let values = pick(r);
                    Series::line(
                        format!(
                            "{} (peak {} {unit})",
                            f.scenario.vehicle.name,
                            trim_float(round_to(peak_of(values) * scale, 4))
                        ),
                        curve(&r.response.t_s, values, scale),
                    )
                })
                .collect(),
            secondary: Vec::new(),
            secondary_label: String::new(),
            marks: Vec::new(),
            levels: Vec::new(),
        }
    };
    let mut panels = vec![
        body(
            "Vertical acceleration at the centre of gravity",
            "m/s²",
            1.0,
            "m/s²",
            &|r| &r.response.vertical_acceleration_mps2,
        ),
        body("Pitch angle", "deg", 1.0, "deg", &|r| &r.response.pitch_deg),
        body("Roll angle", "deg", 1.0, "deg", &|r| &r.roll_deg),
    ];
    // Each vehicle's occupant points (the seats the TUI's `a` steps through), when any has.
    let seats: Vec<Series> = runs
        .iter()
        .flat_map(|&(f, r, a)| {
            a.occupants.iter().map(move |ride| {
                Series::line(
                    format!(
                        "{} {} (peak {} m/s², MTVV {} m/s²)",
                        f.scenario.vehicle.name,
                        ride.occupant.name,
                        trim_float(round_to(ride.peak.value, 4)),
                        trim_float(round_to(ride.comfort.mtvv.value, 4))
                    ),
                    curve(&r.response.t_s, &ride.acceleration_mps2, 1.0),
                )
            })
        })
        .collect();
    if !seats.is_empty() {
        panels.push(Panel {
            title: "Vertical acceleration at the occupant points".to_string(),
            y_label: "m/s²".to_string(),
            series: seats,
            secondary: Vec::new(),
            secondary_label: String::new(),
            marks: Vec::new(),
            levels: Vec::new(),
        });
    }
    let name = &first.scenario.vehicle.name;
    for corner in Corner::ALL {
        let i = corner.index();
        let mut panel = body(
            &format!("{} suspension compression", corner.name()),
            "mm",
            1e3,
            "mm",
            &|r| &r.compression_m[i],
        );
        panel.secondary = vec![Series::line(
            format!("road under {name}'s {} wheel", corner.name()),
            curve(&r0.response.t_s, &r0.road_m[i], 1e3),
        )];
        panel.secondary_label = "road (mm)".to_string();
        panels.push(panel);
    }
    let s = &first.scenario;
    Figure {
        title: format!(
            "{} ({}) at {} km/h, full vehicle",
            describe_bump(&s.bump, s.profile),
            crate::report::full::describe_layout(first),
            trim_float(s.speed_kmh())
        ),
        x_label: "time (s)".to_string(),
        panels,
        caption: runs
            .iter()
            .map(|&(f, _, a)| {
                let wheels = |test: &dyn Fn(&crate::model::safety::WheelSafety) -> bool| {
                    Corner::ALL
                        .iter()
                        .filter(|c| test(a.safety.wheel(**c)))
                        .map(|c| c.short().to_uppercase())
                        .collect::<Vec<_>>()
                };
                let lifted = wheels(&|w| w.airborne_s > 0.0);
                let struck = wheels(&|w| w.bump_stop.hit() || w.rebound_stop.hit());
                let mut what = Vec::new();
                if !lifted.is_empty() {
                    what.push(format!("{} off the road", lifted.join(", ")));
                }
                if !struck.is_empty() {
                    what.push(format!("stop struck at {}", struck.join(", ")));
                }
                if what.is_empty() {
                    what.push("every wheel on the road and within its travel".to_string());
                }
                format!(
                    "{}: {}; comfort {}",
                    f.scenario.vehicle.name,
                    what.join("; "),
                    a.comfort.band
                )
            })
            .collect(),
    }
}
