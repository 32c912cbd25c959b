//! The simulation view and the peaks pane with the full vehicle (`M`): the vertical
//! acceleration, pitch and roll of each shown vehicle, and one wheel's compression or tyre load
//! (`w` picks the wheel, `t` the load); the peaks pane holds each wheel's verdict (what road it
//! met, its least load, time off the road, stop) and the worst occupant point.
//!
//! Every number is read off the worker's `studies::full::FullRunOutcome`, the same run as
//! `bumpsim run --model full`.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Dataset, Paragraph};

use super::suspension::{StopMarks, stop_marks_of};
use crate::model::fullcar::assess::OccupantRide;
use crate::model::fullcar::{Corner, FullScenario};
use crate::model::studies::full::{FullRunOutcome, ROLL_NOISE_DEG};
use crate::tui::app::App;
use crate::tui::theme::Theme;
use crate::tui::view::plot::{
    NiceAxis, decimate, draw_chart, graph_width, line, time_chart, y_ticks,
};
use crate::tui::view::{pane, vehicle_marker, vehicle_style};
use crate::tui::worker::{Analysis, AnalysisResult};

/// The full-vehicle runs on screen, the selected vehicle's last; `None` until they are
/// computed.
pub fn runs(app: &App) -> Option<&[FullRunOutcome]> {
    match &app.studies.shown {
        Some((Analysis::Full(_), AnalysisResult::Full(runs))) if !runs.is_empty() => Some(runs),
        _ => None,
    }
}

/// The highest road a wheel met (m).
fn met(road: &[f64]) -> f64 {
    road.iter().fold(0.0, |m: f64, &v| m.max(v))
}

/// `FL`, `FR`, `RL`, `RR`.
fn short(corner: Corner) -> String {
    corner.short().to_uppercase()
}

/// One chart's values of a run; `None` where its vehicle has no such signal (a seat).
type Series<'a> = dyn Fn(&FullRunOutcome) -> Option<Vec<f64>> + 'a;

/// The simulation view with the full vehicle.
pub fn render(frame: &mut Frame, app: &App, area: Rect) {
    let theme = &app.theme;
    let Some(runs) = runs(app) else {
        frame.render_widget(
            Paragraph::new(Line::styled(" full vehicle: computing…", theme.dim)),
            area,
        );
        return;
    };
    let selected = &runs[runs.len() - 1];
    let full = &selected.full;
    let width = usize::from(area.width);
    let title = format!(
        " full vehicle · {} · {}",
        describe(full),
        super::scenario_title(
            &full.scenario,
            app.inputs.values.preset.as_deref(),
            app.units,
            width.saturating_sub(30)
        )
    );
    // Which wheels meet the bump (the highest road each met, – where it missed it), one line
    // per vehicle beside its curve's symbol: it follows from the track widths, the bump's
    // width and the offset.
    let names = runs
        .iter()
        .map(|r| r.full.scenario.vehicle.name.chars().count())
        .max()
        .unwrap_or(0);
    let mut key: Vec<Line> = runs
        .iter()
        .enumerate()
        .map(|(i, run)| {
            let s = &run.full.scenario;
            let style = vehicle_style(theme, &app.vehicles, s);
            let symbol = super::plot::marker_symbol(vehicle_marker(
                theme,
                &app.vehicles,
                s,
                i == runs.len() - 1,
            ));
            let mut spans = vec![Span::styled(
                format!(
                    " {symbol} {:<names$}",
                    crate::format::printable(&s.vehicle.name)
                ),
                style,
            )];
            for corner in Corner::ALL {
                let top = met(&run.response.road_m[corner.index()]);
                let text = if top > 0.0 {
                    format!("  {} {:.0} mm", short(corner), top * 1e3)
                } else {
                    format!("  {} –", short(corner))
                };
                let chosen = corner == app.fullcar.wheel;
                spans.push(Span::styled(
                    text,
                    if chosen { theme.title } else { theme.dim },
                ));
            }
            Line::from(spans)
        })
        .collect();
    // On a short screen the selected vehicle's line (the last) is kept.
    let room = usize::from(area.height / 4).max(1);
    key.drain(..key.len().saturating_sub(room));
    let [title_area, key_area, charts] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(key.len() as u16),
        Constraint::Min(0),
    ])
    .areas(area);
    frame.render_widget(
        Paragraph::new(Line::styled(
            crate::format::printable(&title)
                .chars()
                .take(width)
                .collect::<String>(),
            theme.title,
        )),
        title_area,
    );
    frame.render_widget(Paragraph::new(key), key_area);
    let halves = Layout::vertical([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).split(charts);
    let mut areas = Vec::new();
    for half in halves.iter() {
        let [l, r] =
            Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(*half);
        areas.extend([l, r]);
    }
    let wheel = app.fullcar.wheel;
    let loads = app.simulation.show_loads;
    // The occupant point chosen with `a`, if a vehicle on screen has it: the others are left
    // off that chart rather than drawn at another point.
    let seat = app
        .fullcar
        .seat
        .as_deref()
        .filter(|name| runs.iter().any(|r| seat_ride(r, name).is_some()));
    let acceleration_title = match seat {
        Some(name) => format!("{}: acceleration (m/s²)", crate::format::printable(name)),
        None => "vertical acceleration (m/s²)".to_string(),
    };
    let charts: [(String, &Series<'_>); 4] = [
        (acceleration_title, &|r| match seat {
            Some(name) => seat_ride(r, name).map(|ride| ride.acceleration_mps2.clone()),
            None => Some(r.response.response.vertical_acceleration_mps2.clone()),
        }),
        ("pitch (deg)".to_string(), &|r| {
            Some(r.response.response.pitch_deg.clone())
        }),
        // A symmetric crossing rolls by rounding error only: drawn as none.
        ("roll (deg)".to_string(), &|r| {
            let noise = r.response.peaks.roll_deg.value < ROLL_NOISE_DEG;
            Some(
                r.response
                    .roll_deg
                    .iter()
                    .map(|&v| if noise { 0.0 } else { v })
                    .collect(),
            )
        }),
        if loads {
            (format!("{} tyre load (kN)", short(wheel)), &|r| {
                Some(
                    r.assessment.tyre_load_n[wheel.index()]
                        .iter()
                        .map(|v| v / 1e3)
                        .collect(),
                )
            })
        } else {
            (format!("{} compression (mm)", short(wheel)), &|r| {
                Some(
                    r.response.compression_m[wheel.index()]
                        .iter()
                        .map(|v| v * 1e3)
                        .collect(),
                )
            })
        },
    ];
    for (i, ((title, values), area)) in charts.into_iter().zip(areas).enumerate() {
        // The compression chart: the selected vehicle's bump stop at its travel when struck,
        // and with the non-linear suspension where it pushed and its peak force.
        let stop = if i == 3 && !loads {
            wheel_stop(selected, wheel)
        } else {
            None
        };
        chart(frame, app, theme, runs, &title, values, stop, area);
    }
}

/// The occupant point of that name in a run, if its vehicle has one.
fn seat_ride<'a>(run: &'a FullRunOutcome, name: &str) -> Option<&'a OccupantRide> {
    run.assessment
        .occupants
        .iter()
        .find(|ride| ride.occupant.name == name)
}

/// A wheel's bump stop on its compression chart (mm): its travel when the run reached it, and
/// the stretches and peak force where the non-linear suspension's stop pushed.
fn wheel_stop(run: &FullRunOutcome, wheel: Corner) -> Option<(f64, Option<StopMarks>)> {
    let limit = &run.assessment.safety.wheel(wheel).bump_stop;
    let marks = run
        .response
        .forces
        .as_ref()
        .and_then(|f| stop_marks_of(f.wheel(wheel), limit.travel_m));
    (limit.hit() || marks.is_some()).then_some((limit.travel_m, marks))
}

/// One chart: a curve per vehicle that has the signal, the selected one last; a struck stop
/// (travel, and where it pushed) in red.
#[allow(clippy::too_many_arguments)]
fn chart(
    frame: &mut Frame,
    app: &App,
    theme: &Theme,
    runs: &[FullRunOutcome],
    title: &str,
    values: &Series<'_>,
    stop: Option<(f64, Option<StopMarks>)>,
    area: Rect,
) {
    let columns = usize::from(area.width.saturating_sub(8)).max(1) * 2;
    let t_end = runs
        .iter()
        .filter_map(|r| r.response.response.t_s.last().copied())
        .fold(0.0, f64::max);
    let x = NiceAxis::fitting(0.0, t_end.max(1e-3), graph_width(area));
    let last = runs.len() - 1;
    let curves: Vec<(usize, Vec<(f64, f64)>)> = runs
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            values(r).map(|v| (i, decimate(&r.response.response.t_s, &v, columns, x.hi)))
        })
        .collect();
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for &(_, v) in curves.iter().flat_map(|(_, c)| c) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    // The stop's travel, in the chart's millimetres.
    let travel_mm = stop.as_ref().map(|(travel, _)| travel * 1e3);
    if let Some(travel) = travel_mm {
        hi = hi.max(travel);
    }
    let y = NiceAxis::new(lo, hi, y_ticks(area));
    let marks = stop.and_then(|(_, marks)| marks);
    let titled = marks
        .as_ref()
        .map(|m| m.title(title, usize::from(area.width.saturating_sub(4))));
    let stop_line = travel_mm.map(|travel| [(0.0, travel), (x.hi, travel)]);
    let stretches: Vec<[(f64, f64); 2]> = marks
        .iter()
        .flat_map(|m| &m.stretches)
        .map(|s| s.map(|(t, v)| (t, v * 1e3)))
        .collect();
    let mut datasets: Vec<Dataset> = Vec::new();
    if let Some(stop) = &stop_line {
        datasets.push(line(theme.other_marker, theme.error, stop));
    }
    datasets.extend(
        stretches
            .iter()
            .map(|mark| line(theme.marker, theme.error, mark)),
    );
    datasets.extend(curves.iter().map(|(i, curve)| {
        let s = &runs[*i].full.scenario;
        line(
            vehicle_marker(theme, &app.vehicles, s, *i == last),
            vehicle_style(theme, &app.vehicles, s),
            curve,
        )
    }));
    let chart = time_chart(
        theme,
        pane(theme, titled.as_deref().unwrap_or(title), false),
        datasets,
        &x,
        &y,
    );
    draw_chart(frame, theme, chart, area, &x, &y);
}

/// How the bump lies across the road for this run, in a few words.
fn describe(full: &FullScenario) -> String {
    use crate::model::road::Lateral;
    let across = match full.lateral {
        Lateral::FullWidth => "full width".to_string(),
        Lateral::Cushion {
            plateau_width_m, ..
        } => format!("cushion {} m", crate::format::trim_float(plateau_width_m)),
        Lateral::OneSided { side } => format!("{} side", side.name()),
    };
    format!(
        "{across}, offset {} m",
        crate::format::trim_float(full.offset_m)
    )
}

/// The peaks pane with the full vehicle: the selected vehicle's wheels and worst seat.
pub fn render_peaks(frame: &mut Frame, app: &App, area: Rect) {
    let theme = &app.theme;
    let Some(runs) = runs(app) else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", theme.dim))
                .block(pane(theme, "Peaks", false)),
            area,
        );
        return;
    };
    let run = &runs[runs.len() - 1];
    let (r, a) = (&run.response, &run.assessment);
    let warnings = a.safety.warnings().len();
    let title = format!(
        "{} {} at {} km/h",
        if warnings == 0 {
            "ok".to_string()
        } else {
            format!("✗ {warnings}")
        },
        crate::format::printable(&run.full.scenario.vehicle.name),
        crate::format::trim_float(run.full.scenario.speed_kmh())
    );
    let p = &r.response.peaks;
    // Each wheel first (what road it met in mm, its least load over static, ms off the road,
    // a stop struck), then the body and the worst seat, as far as the pane has rows.
    let mut lines = Vec::new();
    for corner in Corner::ALL {
        let i = corner.index();
        let w = a.safety.wheel(corner);
        let top = met(&r.road_m[i]);
        let road = if top > 0.0 {
            format!("{:>3.0}mm", top * 1e3)
        } else {
            "  –mm".to_string()
        };
        let stop = w.bump_stop.hit() || w.rebound_stop.hit();
        let text = format!(
            "{} {road} {:>5.2} {:>3.0}ms{}",
            short(corner),
            w.min_load_ratio,
            w.airborne_s * 1e3,
            if stop { " stop" } else { "" }
        );
        lines.push(if !w.airborne.is_empty() || stop {
            Line::styled(text, theme.error)
        } else {
            Line::from(text)
        });
    }
    let roll = if r.peaks.roll_deg.value < ROLL_NOISE_DEG {
        0.0
    } else {
        r.peaks.roll_deg.value
    };
    let peaks = Line::from(format!(
        "accel {:.2} m/s²  pitch {:.2}°  roll {roll:.2}°",
        p.vertical_acceleration.value, p.pitch.value
    ));
    let seat = a.worst_occupant().map(|o| {
        Line::from(format!(
            "worst seat {} MTVV {:.2} m/s²",
            crate::format::printable(&o.occupant.name),
            o.comfort.mtvv.value
        ))
    });
    let block = pane(theme, &title, false);
    let inner = usize::from(block.inner(area).height);
    if inner >= lines.len() + 2 {
        lines.push(peaks);
        lines.push(seat.unwrap_or_else(|| Line::from("no occupant points")));
    } else {
        // Where the four wheel rows do not fit, one line keeps every wheel's verdict (the
        // wheels off the road or at a stop, or the least load of the four), then the worst
        // seat's comfort, then the peaks (which the charts also show).
        lines = vec![wheels_line(theme, a)];
        lines.extend(seat);
        lines.push(peaks);
    }
    lines.truncate(inner);
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// The four wheels' verdict in one line: `✗ off FL,FR · stop all` in red, or
/// `4 wheels ok · least 0.37 FL` (the least load over the static one).
fn wheels_line(theme: &Theme, a: &crate::model::fullcar::FullAssessment) -> Line<'static> {
    let named = |test: &dyn Fn(&crate::model::safety::WheelSafety) -> bool| -> Vec<String> {
        Corner::ALL
            .iter()
            .filter(|&&c| test(a.safety.wheel(c)))
            .map(|&c| short(c))
            .collect()
    };
    let list = |wheels: &[String]| {
        if wheels.len() == Corner::ALL.len() {
            "all".to_string()
        } else {
            wheels.join(",")
        }
    };
    let off = named(&|w| !w.airborne.is_empty());
    let stop = named(&|w| w.bump_stop.hit() || w.rebound_stop.hit());
    if off.is_empty() && stop.is_empty() {
        let (corner, least) = Corner::ALL
            .iter()
            .map(|&c| (c, a.safety.wheel(c).min_load_ratio))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap_or((Corner::FrontLeft, 1.0));
        return Line::from(format!("4 wheels ok · least {least:.2} {}", short(corner)));
    }
    let mut parts = Vec::new();
    if !off.is_empty() {
        parts.push(format!("off {}", list(&off)));
    }
    if !stop.is_empty() {
        parts.push(format!("stop {}", list(&stop)));
    }
    Line::styled(format!("✗ {}", parts.join(" · ")), theme.error)
}
