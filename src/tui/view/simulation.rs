//! The simulation view: the paper's four response charts (its Fig. 8), with the road profile
//! under the wheels drawn beneath each curve as the paper does.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Dataset, GraphType, Paragraph};

use crate::model::assess::Assessment;
use crate::model::contact::Wheel;
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::tui::app::{Simulation, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::plot::{
    LegendEntry, NiceAxis, decimate, draw_chart, finite_range, graph_width, line, marker_symbol,
    plot_rect, render_legend, time_chart, y_ticks,
};
use crate::tui::view::{pane, short_names, vehicle_marker, vehicle_style};

/// Chart titles (full and short, for narrow charts), units and the signal each shows.
const CHARTS: [(Signal, &str, &str, &str); 4] = [
    (
        Signal::VerticalAcceleration,
        "Vertical acceleration",
        "Vert. accel.",
        "m/s²",
    ),
    (Signal::Pitch, "Pitch", "Pitch", "deg"),
    (
        Signal::FrontCompression,
        "Front compression",
        "Front compr.",
        "m",
    ),
    (
        Signal::RearCompression,
        "Rear compression",
        "Rear compr.",
        "m",
    ),
];

/// Draws the scenario's name, the key to the compared vehicles, the four charts in a 2 × 2
/// grid and the readout at the time cursor.
pub fn render(
    frame: &mut Frame,
    simulation: &Simulation,
    vehicles: &Vehicles,
    preset: Option<&str>,
    (theme, units): (&Theme, crate::config::Units),
    area: Rect,
) {
    let width = usize::from(area.width);
    let title = simulation
        .selected()
        .map(|(scenario, _)| {
            super::scenario_title(scenario, preset, units, width.saturating_sub(1))
        })
        .unwrap_or_default();
    let key = key_lines(simulation, vehicles, theme, width);
    let readout = readout_lines(simulation, theme, width);
    let layout = layout(simulation, vehicles, theme, area);
    if simulation.shown.len() > 1 {
        super::peaks::render_comparison(frame, simulation, vehicles, theme, layout.table);
    }
    frame.render_widget(
        Paragraph::new(Line::styled(format!(" {title}"), theme.title)),
        layout.title,
    );
    frame.render_widget(Paragraph::new(key), layout.key);
    frame.render_widget(Paragraph::new(readout), layout.readout);
    let areas = layout.charts;
    for ((signal, title, short, unit), area) in CHARTS.into_iter().zip(areas) {
        let full = format!("{title} ({unit})");
        // Border corners and the spaces around the title take four columns.
        let title = if full.chars().count() + 4 <= usize::from(area.width) {
            full
        } else {
            format!("{short} ({unit})")
        };
        let wheel = match signal {
            Signal::FrontCompression => Some(Wheel::Front),
            Signal::RearCompression => Some(Wheel::Rear),
            _ => None,
        };
        match wheel {
            Some(wheel) if simulation.show_loads => {
                render_load_chart(frame, simulation, theme, area, wheel)
            }
            _ => render_chart(frame, simulation, vehicles, theme, area, signal, &title),
        }
    }
}

/// Where the parts of the simulation view go in `area`.
struct ViewLayout {
    title: Rect,
    key: Rect,
    table: Rect,
    readout: Rect,
    /// The charts in the order of [`CHARTS`]: four, or the top two when a comparison table
    /// takes the place of the lower ones on a short screen.
    charts: Vec<Rect>,
}

/// The layout of the view: the scenario's name, the key to the compared vehicles, the charts,
/// the comparison table and the readout at the time cursor.
fn layout(simulation: &Simulation, vehicles: &Vehicles, theme: &Theme, area: Rect) -> ViewLayout {
    let width = usize::from(area.width);
    let key_rows = key_lines(simulation, vehicles, theme, width).len() as u16;
    let readout_rows = readout_lines(simulation, theme, width).len() as u16;
    // With several vehicles, their comparison under the charts; on a short screen it takes
    // the place of the compression charts (the body's charts stay).
    let comparing = simulation.shown.len() > 1;
    let table_rows = if comparing {
        super::peaks::comparison_height(simulation.shown.len())
    } else {
        0
    };
    let short = area.height < 28;
    let [title, key, charts, table, readout] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Length(key_rows),
        Constraint::Min(0),
        Constraint::Length(table_rows),
        Constraint::Length(readout_rows),
    ])
    .areas(area);
    let rows = if comparing && short { 1 } else { 2 };
    let halves = Layout::vertical(vec![Constraint::Ratio(1, rows); rows as usize]).split(charts);
    let mut areas = Vec::new();
    for half in halves.iter() {
        let [left, right] =
            Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(*half);
        areas.extend([left, right]);
    }
    ViewLayout {
        title,
        key,
        table,
        readout,
        charts: areas,
    }
}

/// One chart of the simulation view on screen: its whole area and the plot inside it, where
/// its curves are drawn (the columns a time maps onto).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ChartArea {
    /// The chart with its border.
    pub chart: Rect,
    /// The plot: inside the border, right of the vertical axis and its labels, above the
    /// horizontal axis and its labels.
    pub plot: Rect,
}

/// The charts of the simulation view drawn in `area` (in the order acceleration, pitch, front,
/// rear; the lower two absent when a comparison table takes their place) and their plots,
/// by the layout the chart widget uses: the border, the widest label of the vertical axis (or
/// the first of the horizontal axis, less the axis' own column, whichever is wider, at most a
/// third of the width), the axis line; the labels' and the axis' rows at the bottom. Empty
/// before the first response.
pub fn chart_areas(
    simulation: &Simulation,
    vehicles: &Vehicles,
    theme: &Theme,
    area: Rect,
) -> Vec<ChartArea> {
    layout(simulation, vehicles, theme, area)
        .charts
        .into_iter()
        .zip(CHARTS)
        .filter_map(|(chart, (signal, ..))| {
            let (x, y) = chart_axes(simulation, chart, signal)?;
            Some(ChartArea {
                chart,
                plot: plot_rect(chart, &x, &y),
            })
        })
        .collect()
}

/// The axes a chart of `signal` in `area` is drawn with (the tyre loads in place of the
/// compressions when they are shown).
fn chart_axes(simulation: &Simulation, area: Rect, signal: Signal) -> Option<(NiceAxis, NiceAxis)> {
    let wheel = match signal {
        Signal::FrontCompression => Some(Wheel::Front),
        Signal::RearCompression => Some(Wheel::Rear),
        _ => None,
    };
    match wheel {
        Some(wheel) if simulation.show_loads => {
            LoadChart::new(simulation, area, wheel).map(|c| (c.x, c.y))
        }
        _ => SignalChart::new(simulation, area, signal).map(|c| (c.x, c.y)),
    }
}

/// The time at column `column` of a chart's plot: the time the chart draws in that column
/// (its time cursor, a character a cell, is drawn at the nearest column to its time: column
/// `c` of `w` stands for `c / (w − 1)` of the time axis), within the time axis; `None` outside
/// the plot's columns or before the first response.
pub fn time_at(simulation: &Simulation, chart: &ChartArea, column: u16) -> Option<f64> {
    let plot = chart.plot;
    if plot.width == 0 || !(plot.left()..plot.right()).contains(&column) {
        return None;
    }
    let (x, _) = chart_axes(simulation, chart.chart, Signal::VerticalAcceleration)?;
    let last = f64::from(plot.width.saturating_sub(1)).max(1.0);
    let t = x.lo + f64::from(column - plot.x) / last * (x.hi - x.lo);
    Some(t.clamp(0.0, simulation.t_end()))
}

/// Whether a vehicle's run is unsafe: a wheel off the road or a stop struck.
fn is_unsafe(assessment: Option<&Assessment>) -> bool {
    assessment.is_some_and(|a| a.safety.any_airborne() || a.safety.any_stop_hit())
}

/// The key to the compared curves, over the charts: each vehicle's symbol and name in its
/// style (names shortened only as far as needed to tell them apart), `✗` before those that
/// leave the road or strike a stop; wrapped, at most three rows. Empty for one vehicle.
fn key_lines(
    simulation: &Simulation,
    vehicles: &Vehicles,
    theme: &Theme,
    width: usize,
) -> Vec<Line<'static>> {
    if simulation.shown.len() < 2 {
        return Vec::new();
    }
    let names: Vec<String> = simulation
        .shown
        .iter()
        .map(|(s, _)| crate::format::printable(&s.vehicle.name).into_owned())
        .collect();
    let last = simulation.shown.len() - 1;
    // Whole names when the entries fit in three rows; else shorter ones.
    let entry_width = |names: &[String]| names.iter().map(|n| n.chars().count() + 5).sum::<usize>();
    let mut short = names.clone();
    for cut in [12, 8, 6, 4] {
        if entry_width(&short) < width * 3 {
            break;
        }
        short = short_names(&names, cut);
    }
    let mut lines: Vec<Line<'static>> = vec![Line::from(Span::styled(" ", theme.dim))];
    let mut used = 1;
    for (i, ((scenario, _), name)) in simulation.shown.iter().zip(short).enumerate() {
        let style = vehicle_style(theme, vehicles, scenario);
        let symbol = marker_symbol(vehicle_marker(theme, vehicles, scenario, i == last));
        let danger = is_unsafe(simulation.assessments.get(i));
        let entry_len = name.chars().count() + 5;
        if used + entry_len > width && used > 1 {
            lines.push(Line::from(Span::raw(" ")));
            used = 1;
        }
        used += entry_len;
        let line = lines.last_mut().expect("never empty");
        line.push_span(Span::styled(if danger { "✗" } else { " " }, theme.error));
        line.push_span(Span::styled(symbol, style));
        line.push_span(Span::raw(" "));
        line.push_span(Span::styled(name, style));
        line.push_span(Span::raw("  "));
    }
    let single_row = lines.len() == 1;
    if let Some(first) = lines.first_mut()
        && simulation.assessments.iter().any(|a| is_unsafe(Some(a)))
        && used + 22 <= width
        && single_row
    {
        first.push_span(Span::styled("✗ off road or stop", theme.error));
    }
    lines.truncate(3);
    lines
}

/// The readout at the time cursor: every signal, the tyre loads and the road under each
/// wheel at that instant, wrapped between its items; empty when the cursor is hidden.
fn readout_lines(simulation: &Simulation, theme: &Theme, width: usize) -> Vec<Line<'static>> {
    let Some(r) = simulation.readout() else {
        return Vec::new();
    };
    let [acc, pitch, front, rear] = r.signals;
    let items = [
        format!("t {:.3} s", r.t_s),
        format!("accel {acc:.2} m/s²"),
        format!("pitch {pitch:.2}°"),
        format!("front {:.1} mm", front * 1e3),
        format!("rear {:.1} mm", rear * 1e3),
        format!(
            "loads {:.2} {:.2} × static",
            r.load_ratio[0], r.load_ratio[1]
        ),
        format!("road {:.1} {:.1} mm", r.road_m[0] * 1e3, r.road_m[1] * 1e3),
    ];
    let mut lines: Vec<String> = vec![String::new()];
    for item in items {
        let current = lines.last_mut().expect("never empty");
        if !current.is_empty() && current.chars().count() + 3 + item.chars().count() > width {
            lines.push(String::new());
        }
        let current = lines.last_mut().expect("never empty");
        current.push_str(if current.is_empty() { " " } else { " · " });
        current.push_str(&item);
    }
    lines
        .into_iter()
        .take(3)
        .map(|l| Line::styled(l, theme.key))
        .collect()
}

/// A straight line from one point to another.
type Segment = [(f64, f64); 2];

/// The time cursor's marker: a solid vertical line, drawn over the curves.
const CURSOR: ratatui::symbols::Marker = ratatui::symbols::Marker::Custom('│');

/// The time cursor as a vertical line over a chart's height.
fn cursor_line(simulation: &Simulation, y: &NiceAxis) -> Option<[(f64, f64); 2]> {
    simulation.cursor().map(|t| [(t, y.lo), (t, y.hi)])
}

/// The wheels whose airborne stretches a chart marks.
fn marked_wheels(signal: Signal) -> &'static [Wheel] {
    match signal {
        Signal::FrontCompression => &[Wheel::Front],
        Signal::RearCompression => &[Wheel::Rear],
        _ => &[Wheel::Front, Wheel::Rear],
    }
}

/// Red marks along the bottom of a chart where a wheel is off the road (or, with the
/// paper's linear tyre, would be: its load is negative), one dataset per stretch.
fn airborne_marks(
    assessment: Option<&Assessment>,
    wheels: &[Wheel],
    y: f64,
    t_end: f64,
) -> Vec<[(f64, f64); 2]> {
    let Some(assessment) = assessment else {
        return Vec::new();
    };
    wheels
        .iter()
        .flat_map(|&w| assessment.safety.wheel(w).airborne.iter())
        .filter(|i| i.start_s < t_end)
        .map(|i| [(i.start_s, y), (i.end_s.min(t_end), y)])
        .collect()
}

/// A wheel's tyre load as a multiple of its static load, with zero (the wheel leaves the road
/// below it) and one (at rest) marked.
/// The tyre-load chart of one wheel: its curve and axes (see [`SignalChart`]).
struct LoadChart {
    curve: Vec<(f64, f64)>,
    x: NiceAxis,
    t_end: f64,
    y: NiceAxis,
}

impl LoadChart {
    /// The chart of `wheel`'s load in `area`; `None` before the first response.
    fn new(simulation: &Simulation, area: Rect, wheel: Wheel) -> Option<LoadChart> {
        let (_, response) = simulation.selected()?;
        let assessment = simulation.selected_assessment()?;
        let safety = assessment.safety.wheel(wheel);
        let loads = match wheel {
            Wheel::Front => &assessment.front_tyre_load_n,
            Wheel::Rear => &assessment.rear_tyre_load_n,
        };
        let ratio: Vec<f64> = loads.iter().map(|l| l / safety.static_load_n).collect();
        let x = NiceAxis::fitting(0.0, simulation.t_end(), graph_width(area));
        let t_end = x.hi;
        let n = response
            .t_s
            .partition_point(|&t| t <= t_end)
            .min(ratio.len());
        let columns = usize::from(area.width.saturating_sub(8)).max(1) * 2;
        let curve = decimate(&response.t_s[..n], &ratio[..n], columns, t_end);
        let (lo, hi) = curve
            .iter()
            .fold((0.0f64, 1.0f64), |(lo, hi), &(_, y)| (lo.min(y), hi.max(y)));
        let y = NiceAxis::new(lo, hi, y_ticks(area));
        Some(LoadChart { curve, x, t_end, y })
    }
}

fn render_load_chart(
    frame: &mut Frame,
    simulation: &Simulation,
    theme: &Theme,
    area: Rect,
    wheel: Wheel,
) {
    let title = format!(
        "{} tyre load (× static)",
        if wheel == Wheel::Front {
            "Front"
        } else {
            "Rear"
        }
    );
    let block = pane(theme, &title, false);
    let Some(LoadChart { curve, x, t_end, y }) = LoadChart::new(simulation, area, wheel) else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", theme.dim)).block(block),
            area,
        );
        return;
    };
    let zero = [(0.0, 0.0), (t_end, 0.0)];
    let one = [(0.0, 1.0), (t_end, 1.0)];
    let marks = airborne_marks(simulation.selected_assessment(), &[wheel], y.lo, t_end);
    let cursor = cursor_line(simulation, &y);
    let mut datasets = vec![
        line(theme.other_marker, theme.error, &zero),
        line(theme.other_marker, theme.dim, &one),
    ];
    let mut legend = vec![
        LegendEntry {
            symbol: marker_symbol(theme.other_marker),
            name: "no load".into(),
            style: theme.error,
        },
        LegendEntry {
            symbol: marker_symbol(theme.other_marker),
            name: "static".into(),
            style: theme.dim,
        },
    ];
    if !marks.is_empty() {
        legend.push(LegendEntry {
            symbol: marker_symbol(theme.marker),
            name: "off road".into(),
            style: theme.error,
        });
    }
    datasets.extend(
        marks
            .iter()
            .map(|mark| line(theme.marker, theme.error, mark)),
    );
    datasets.push(line(theme.marker, theme.signals[2], &curve));
    if let Some(cursor) = &cursor {
        datasets.push(line(CURSOR, theme.key, cursor));
    }
    let chart = time_chart(theme, block, datasets, &x, &y);
    draw_chart(frame, theme, chart, area, &x, &y);
    render_legend(frame, theme, area, &legend, 3);
}

/// What a chart of one signal draws, and its axes: computed alike for drawing it and for
/// finding where its curves are (a click on it).
struct SignalChart<'a> {
    selected: &'a Response,
    comparing: bool,
    columns: usize,
    x: NiceAxis,
    t_end: f64,
    n: usize,
    curves: Vec<Vec<(f64, f64)>>,
    road_curves: Vec<Vec<(f64, f64)>>,
    to_scale: bool,
    stop: Option<f64>,
    /// Where a stop of the non-linear suspension pushed, and its peak force.
    stop_marks: Option<super::suspension::StopMarks>,
    y: NiceAxis,
}

impl<'a> SignalChart<'a> {
    /// The chart of `signal` in `area`; `None` before the first response.
    fn new(simulation: &'a Simulation, area: Rect, signal: Signal) -> Option<SignalChart<'a>> {
        let (_, selected) = simulation.selected()?;
        let comparing = simulation.shown.len() > 1;
        // Braille packs 2 × 4 dots in a cell; one column of points per dot column is all the
        // detail the chart can show. The y-axis labels take a few columns; the exact width does
        // not matter for the decimation.
        let columns = usize::from(area.width.saturating_sub(8)).max(1) * 2;
        let x = NiceAxis::fitting(0.0, simulation.t_end(), graph_width(area));
        let t_end = x.hi;
        let visible = |r: &Response| r.t_s.partition_point(|&t| t <= t_end);

        // One curve per vehicle on screen; the selected one is last.
        let curves: Vec<Vec<(f64, f64)>> = simulation
            .shown
            .iter()
            .map(|(_, r)| {
                let n = visible(r);
                decimate(&r.t_s[..n], &r.signal(signal)[..n], columns, t_end)
            })
            .collect();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for curve in &curves {
            for &(_, y) in curve {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if lo > hi {
            (lo, hi) = (0.0, 0.0);
        }
        let to_scale = matches!(signal, Signal::FrontCompression | Signal::RearCompression);
        if !to_scale {
            // The zero line is drawn on the acceleration and pitch charts: keep it in view.
            (lo, hi) = (lo.min(0.0), hi.max(0.0));
        }

        // The road under the selected vehicle's wheel(s): to scale on the compression charts (also
        // metres), scaled into the lower third of the range on the others.
        let n = visible(selected);
        let roads: Vec<&[f64]> = match signal {
            Signal::FrontCompression => vec![&selected.road_front_m[..n]],
            Signal::RearCompression => vec![&selected.road_rear_m[..n]],
            _ => vec![&selected.road_front_m[..n], &selected.road_rear_m[..n]],
        };
        let bump_height = finite_range(&selected.road_front_m)
            .1
            .max(finite_range(&selected.road_rear_m).1);
        let road_curves: Vec<Vec<(f64, f64)>> = roads
            .iter()
            .map(|road| {
                let raw = decimate(&selected.t_s[..n], road, columns, t_end);
                if to_scale || bump_height <= 0.0 {
                    raw
                } else {
                    let span = (hi - lo).max(f64::EPSILON);
                    raw.into_iter()
                        .map(|(t, h)| (t, lo + h / bump_height * span / 3.0))
                        .collect()
                }
            })
            .collect();
        let (mut y_lo, mut y_hi) = (lo, hi);
        for curve in &road_curves {
            for &(_, y) in curve {
                y_lo = y_lo.min(y);
                y_hi = y_hi.max(y);
            }
        }
        // A struck bump stop is drawn, in red, at its travel (compression charts).
        let stop = simulation.selected_assessment().and_then(|a| {
            let limit = match signal {
                Signal::FrontCompression => &a.safety.front.bump_stop,
                Signal::RearCompression => &a.safety.rear.bump_stop,
                _ => return None,
            };
            limit.hit().then_some(limit.travel_m)
        });
        // With the non-linear suspension, where the stop pushed, along its travel.
        let stop_marks = simulation.selected().and_then(|(scenario, response)| {
            super::suspension::stop_marks(scenario, response, signal)
        });
        let stop = stop.or(stop_marks.as_ref().map(|m| m.travel_m));
        if let Some(travel) = stop {
            y_hi = y_hi.max(travel);
        }
        let y = NiceAxis::new(y_lo, y_hi, y_ticks(area));
        Some(SignalChart {
            selected,
            comparing,
            columns,
            x,
            t_end,
            n,
            curves,
            road_curves,
            to_scale,
            stop,
            stop_marks,
            y,
        })
    }
}

fn render_chart(
    frame: &mut Frame,
    simulation: &Simulation,
    vehicles: &Vehicles,
    theme: &Theme,
    area: Rect,
    signal: Signal,
    title: &str,
) {
    let Some(chart) = SignalChart::new(simulation, area, signal) else {
        let block = pane(theme, title, false);
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", theme.dim)).block(block),
            area,
        );
        return;
    };
    let SignalChart {
        selected,
        comparing,
        columns,
        x,
        t_end,
        n,
        curves,
        road_curves,
        to_scale,
        stop,
        stop_marks,
        y,
    } = chart;
    // A struck stop's peak force in the title, where the legend may have no room.
    let titled = stop_marks
        .as_ref()
        .map(|marks| marks.title(title, usize::from(area.width.saturating_sub(4))));
    let block = pane(theme, titled.as_deref().unwrap_or(title), false);
    let stop_line = stop.map(|travel| [(0.0, travel), (t_end, travel)]);
    let zero_line = (!to_scale).then_some([(0.0, 0.0), (t_end, 0.0)]);
    let cursor = cursor_line(simulation, &y);
    // Where each vehicle's wheels leave the road, along the bottom: the selected vehicle's in
    // red; with several vehicles each one's in its own colour and marker, a dot row higher.
    let dot = (y.hi - y.lo) / (f64::from(area.height.saturating_sub(4)).max(1.0) * 4.0);
    let last = simulation.shown.len() - 1;
    let marks: Vec<(usize, Vec<Segment>)> = (0..simulation.shown.len())
        .filter(|&i| i == last || comparing)
        .map(|i| {
            let row = if i == last { 0 } else { i + 1 };
            let level = y.lo + dot * row as f64;
            let wheels = marked_wheels(signal);
            (
                i,
                airborne_marks(simulation.assessments.get(i), wheels, level, t_end),
            )
        })
        .collect();

    // With enveloping, the bump itself beside the profile the tyre sees (compression charts).
    let raw_curve: Option<Vec<(f64, f64)>> = match (&simulation.raw_road, signal) {
        (Some((front, _)), Signal::FrontCompression) => {
            Some(decimate(&selected.t_s[..n], &front[..n], columns, t_end))
        }
        (Some((_, rear)), Signal::RearCompression) => {
            Some(decimate(&selected.t_s[..n], &rear[..n], columns, t_end))
        }
        _ => None,
    };
    let mut legend: Vec<LegendEntry> = Vec::new();
    let mut datasets: Vec<Dataset> = Vec::new();
    if let Some(zero) = &zero_line {
        datasets.push(line(theme.other_marker, theme.dim, zero));
    }
    if let Some(points) = &raw_curve {
        datasets.push(line(theme.other_marker, theme.dim, points));
        legend.push(LegendEntry {
            symbol: marker_symbol(theme.other_marker),
            name: "bump".into(),
            style: theme.dim,
        });
    }
    for points in &road_curves {
        datasets.push(line(theme.marker, theme.road, points));
    }
    legend.push(LegendEntry {
        symbol: marker_symbol(theme.marker),
        name: match (to_scale, simulation.raw_road.is_some()) {
            (true, true) => "road (tyre)",
            (true, false) => "road",
            (false, _) => "road, scaled",
        }
        .into(),
        style: theme.road,
    });
    if let Some(stop) = &stop_line {
        datasets.push(line(theme.other_marker, theme.error, stop));
        legend.push(LegendEntry {
            symbol: marker_symbol(theme.other_marker),
            name: stop_marks
                .as_ref()
                .map_or_else(|| "bump stop".into(), |m| m.name.clone()),
            style: theme.error,
        });
    }
    if let Some(marks) = &stop_marks {
        datasets.extend(
            marks
                .stretches
                .iter()
                .map(|mark| line(theme.marker, theme.error, mark)),
        );
    }
    for (i, stretches) in &marks {
        let (scenario, _) = &simulation.shown[*i];
        let (marker, style) = if *i == last {
            (theme.marker, theme.error)
        } else {
            (
                vehicle_marker(theme, vehicles, scenario, false),
                vehicle_style(theme, vehicles, scenario),
            )
        };
        datasets.extend(stretches.iter().map(|mark| line(marker, style, mark)));
    }
    if marks.iter().any(|(_, m)| !m.is_empty()) {
        legend.push(LegendEntry {
            symbol: marker_symbol(theme.marker),
            name: "off road".into(),
            style: theme.error,
        });
    }
    // Drawn after the road, and the selected vehicle last, so that it stays on top where the
    // curves cross (a braille cell shows only the last dataset drawn into it).
    for (i, ((scenario, _), curve)) in simulation.shown.iter().zip(&curves).enumerate() {
        let dataset = Dataset::default().graph_type(GraphType::Line).data(curve);
        datasets.push(if comparing {
            dataset
                .style(vehicle_style(theme, vehicles, scenario))
                .marker(vehicle_marker(theme, vehicles, scenario, i == last))
        } else {
            dataset
                .marker(theme.marker)
                .style(theme.signals[signal as usize])
        });
    }
    // The cursor last, on top of every curve.
    if let Some(cursor) = &cursor {
        datasets.push(line(CURSOR, theme.key, cursor));
    }
    let chart = time_chart(theme, block, datasets, &x, &y);
    draw_chart(frame, theme, chart, area, &x, &y);
    render_legend(frame, theme, area, &legend, 2);
}
