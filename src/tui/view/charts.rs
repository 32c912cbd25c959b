//! The paper's four response charts (its Fig. 8), with the road profile under the wheels drawn
//! beneath each curve as the paper does.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition, Paragraph};

use std::ops::Add;

use crate::model::contact::Wheel;
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::tui::app::App;
use crate::tui::view::pane;

/// Chart titles and the signal each shows.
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

/// Draws the four charts in a 2 × 2 grid.
pub fn render(frame: &mut Frame, app: &App, area: Rect) {
    let [top, bottom] =
        Layout::vertical([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(area);
    let [a, b] = Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(top);
    let [c, d] =
        Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(bottom);
    for ((signal, title, short, unit), area) in CHARTS.into_iter().zip([a, b, c, d]) {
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
            Some(wheel) if app.show_loads => render_load_chart(frame, app, area, wheel),
            _ => render_chart(frame, app, area, signal, &title),
        }
    }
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
fn airborne_marks(app: &App, wheels: &[Wheel], y: f64, t_end: f64) -> Vec<[(f64, f64); 2]> {
    let Some(assessment) = app.selected_assessment() else {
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
fn render_load_chart(frame: &mut Frame, app: &App, area: Rect, wheel: Wheel) {
    let title = format!(
        "{} tyre load (× static)",
        if wheel == Wheel::Front {
            "Front"
        } else {
            "Rear"
        }
    );
    let block = pane(app, &title, false);
    let (Some((_, response)), Some(assessment)) = (app.shown_selected(), app.selected_assessment())
    else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", app.theme.dim)).block(block),
            area,
        );
        return;
    };
    let safety = assessment.safety.wheel(wheel);
    let loads = match wheel {
        Wheel::Front => &assessment.front_tyre_load_n,
        Wheel::Rear => &assessment.rear_tyre_load_n,
    };
    let ratio: Vec<f64> = loads.iter().map(|l| l / safety.static_load_n).collect();
    let t_end = shown_until(response);
    let n = response
        .t_s
        .partition_point(|&t| t <= t_end)
        .min(ratio.len());
    let columns = usize::from(area.width.saturating_sub(8)).max(1) * 2;
    let curve = decimate(&response.t_s[..n], &ratio[..n], columns, t_end);
    let (lo, hi) = curve
        .iter()
        .fold((0.0f64, 1.0f64), |(lo, hi), &(_, y)| (lo.min(y), hi.max(y)));
    let [y_lo, y_hi] = padded_bounds(lo, hi);
    let zero = [(0.0, 0.0), (t_end, 0.0)];
    let one = [(0.0, 1.0), (t_end, 1.0)];
    let marks = airborne_marks(app, &[wheel], y_lo, t_end);
    let mut datasets = vec![
        line(app.theme.other_marker, app.theme.error, &zero).name("no load"),
        line(app.theme.other_marker, app.theme.dim, &one).name("static"),
    ];
    for (i, mark) in marks.iter().enumerate() {
        let dataset = line(app.theme.marker, app.theme.error, mark);
        datasets.push(if i == 0 {
            dataset.name("off road")
        } else {
            dataset
        });
    }
    datasets.push(line(app.theme.marker, app.theme.signals[2], &curve));
    let chart = time_chart(app, block, datasets, t_end, [y_lo, y_hi], 3);
    frame.render_widget(chart, area);
}

fn render_chart(frame: &mut Frame, app: &App, area: Rect, signal: Signal, title: &str) {
    let block = pane(app, title, false);
    let Some((_, selected)) = app.shown_selected() else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", app.theme.dim)).block(block),
            area,
        );
        return;
    };
    let comparing = app.shown.len() > 1;
    // Braille packs 2 × 4 dots in a cell; one column of points per dot column is all the
    // detail the chart can show. The y-axis labels take a few columns; the exact width does
    // not matter for the decimation.
    let columns = usize::from(area.width.saturating_sub(8)).max(1) * 2;
    let t_end = app
        .shown
        .iter()
        .map(|(_, r)| shown_until(r))
        .fold(f64::MIN_POSITIVE, f64::max);
    let visible = |r: &Response| r.t_s.partition_point(|&t| t <= t_end);

    // One curve per vehicle on screen; the selected one is last.
    let curves: Vec<Vec<(f64, f64)>> = app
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

    // The road under the selected vehicle's wheel(s): to scale on the compression charts (also
    // metres), scaled into the lower third of the range on the others.
    let n = visible(selected);
    let roads: Vec<(&str, &[f64])> = match signal {
        Signal::FrontCompression => vec![("road", &selected.road_front_m[..n])],
        Signal::RearCompression => vec![("road", &selected.road_rear_m[..n])],
        _ => vec![
            ("road", &selected.road_front_m[..n]),
            ("", &selected.road_rear_m[..n]),
        ],
    };
    let to_scale = matches!(signal, Signal::FrontCompression | Signal::RearCompression);
    let bump_height = finite_range(&selected.road_front_m)
        .1
        .max(finite_range(&selected.road_rear_m).1);
    let road_curves: Vec<Vec<(f64, f64)>> = roads
        .iter()
        .map(|(_, road)| {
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
    let stop = app.selected_assessment().and_then(|a| {
        let limit = match signal {
            Signal::FrontCompression => &a.safety.front.bump_stop,
            Signal::RearCompression => &a.safety.rear.bump_stop,
            _ => return None,
        };
        limit.hit().then_some(limit.travel_m)
    });
    if let Some(travel) = stop {
        y_hi = y_hi.max(travel);
    }
    let [y_lo, y_hi] = padded_bounds(y_lo, y_hi);
    let stop_line = stop.map(|travel| [(0.0, travel), (t_end, travel)]);
    let marks = airborne_marks(app, marked_wheels(signal), y_lo, t_end);

    // With enveloping, the bump itself beside the profile the tyre sees (compression charts).
    let raw_curve: Option<Vec<(f64, f64)>> = match (&app.raw_road, signal) {
        (Some((front, _)), Signal::FrontCompression) => {
            Some(decimate(&selected.t_s[..n], &front[..n], columns, t_end))
        }
        (Some((_, rear)), Signal::RearCompression) => {
            Some(decimate(&selected.t_s[..n], &rear[..n], columns, t_end))
        }
        _ => None,
    };
    let mut datasets: Vec<Dataset> = raw_curve
        .iter()
        .map(|points| line(app.theme.other_marker, app.theme.dim, points).name("bump"))
        .collect();
    datasets.extend(
        roads
            .iter()
            .zip(&road_curves)
            .map(|((name, _), points)| {
                let label = match (*name, to_scale, comparing) {
                    ("", _, _) | (_, _, true) => String::new(),
                    (name, true, false) if app.raw_road.is_some() => format!("{name} (tyre)"),
                    (name, true, false) => name.to_string(),
                    (name, false, false) => format!("{name}, scaled"),
                };
                let dataset = if label.is_empty() {
                    Dataset::default()
                } else {
                    Dataset::default().name(label)
                };
                dataset
                    .marker(app.theme.marker)
                    .graph_type(GraphType::Line)
                    .style(app.theme.road)
                    .data(points)
            })
            .collect::<Vec<_>>(),
    );
    if let Some(stop) = &stop_line {
        datasets.push(line(app.theme.other_marker, app.theme.error, stop).name("bump stop"));
    }
    for (i, mark) in marks.iter().enumerate() {
        let dataset = line(app.theme.marker, app.theme.error, mark);
        datasets.push(if i == 0 && signal != Signal::VerticalAcceleration {
            dataset.name("off road")
        } else {
            dataset
        });
    }
    // Drawn after the road, and the selected vehicle last, so that it stays on top where the
    // curves cross (a braille cell shows only the last dataset drawn into it).
    let last = app.shown.len() - 1;
    for (i, ((scenario, _), curve)) in app.shown.iter().zip(&curves).enumerate() {
        let dataset = Dataset::default().graph_type(GraphType::Line).data(curve);
        datasets.push(if comparing {
            // The legend, on the first chart only, names the vehicles.
            let named = if signal == Signal::VerticalAcceleration {
                dataset.name(crate::report::printable(&scenario.vehicle.name).into_owned())
            } else {
                dataset
            };
            named
                .style(vehicle_style(app, scenario))
                .marker(if i == last {
                    app.theme.marker
                } else {
                    app.theme.other_marker
                })
        } else {
            dataset
                .marker(app.theme.marker)
                .style(app.theme.signals[signal as usize])
        });
    }
    let chart = time_chart(app, block, datasets, t_end, [y_lo, y_hi], 2);
    frame.render_widget(chart, area);
}

/// A chart against time from 0 to `t_end` with the legend top right, shown only when it takes
/// at most 1/`legend_share` of the width and half the height.
pub fn time_chart<'a>(
    app: &App,
    block: ratatui::widgets::Block<'a>,
    datasets: Vec<Dataset<'a>>,
    t_end: f64,
    y_bounds: [f64; 2],
    legend_share: u32,
) -> Chart<'a> {
    Chart::new(datasets)
        .block(block)
        .legend_position(Some(LegendPosition::TopRight))
        .hidden_legend_constraints((Constraint::Ratio(1, legend_share), Constraint::Ratio(1, 2)))
        .x_axis(axis(app, Some("t (s)".to_string()), [0.0, t_end]))
        .y_axis(axis(app, None, y_bounds))
        .style(Style::default())
}

/// A dataset drawn as a line.
pub fn line<'a>(
    marker: ratatui::symbols::Marker,
    style: Style,
    data: &'a [(f64, f64)],
) -> Dataset<'a> {
    Dataset::default()
        .marker(marker)
        .graph_type(GraphType::Line)
        .style(style)
        .data(data)
}

/// An axis over `bounds` with labels at both ends and in the middle.
pub fn axis(app: &App, title: Option<String>, bounds: [f64; 2]) -> Axis<'static> {
    let [lo, hi] = bounds;
    let axis = Axis::default()
        .bounds(bounds)
        .labels([lo, (lo + hi) / 2.0, hi].map(|v| Span::raw(axis_label(v))))
        .style(app.theme.dim);
    match title {
        Some(title) => axis.title(Span::styled(title, app.theme.dim)),
        None => axis,
    }
}

/// The colour of a compared vehicle: by its place in the vehicle list, so that it keeps its
/// colour whichever others are marked.
pub fn vehicle_style(app: &App, scenario: &crate::Scenario) -> Style {
    let index = app
        .vehicles
        .iter()
        .position(|e| e.vehicle == scenario.vehicle)
        .unwrap_or(app.vehicles.len());
    app.theme.vehicles[index % app.theme.vehicles.len()]
}

/// The end of the time axis: half a second after the motion has settled (and after the rear
/// wheel has left the bump), or the whole run if it never settles. The flat tail adds nothing
/// to read and would squeeze the response into the left of the chart.
pub fn shown_until(response: &Response) -> f64 {
    let end = response
        .t_s
        .last()
        .copied()
        .unwrap_or(1.0)
        .max(f64::MIN_POSITIVE);
    let events = &response.events;
    match response.oscillation.settling_time_s {
        Some(settle) => (events.front_on_s + settle)
            .max(events.rear_off_s)
            .add(0.5)
            .min(end),
        None => end,
    }
}

/// Reduces a series to at most two points per column (its minimum and maximum, in time
/// order), so that no peak is lost however narrow the chart. Non-finite samples are skipped:
/// a NaN or infinity must never reach the chart.
pub fn decimate(t_s: &[f64], values: &[f64], columns: usize, t_end: f64) -> Vec<(f64, f64)> {
    let mut points = Vec::with_capacity(columns * 2 + 2);
    // The column being collected, with its lowest and highest (t, value).
    type Column = (usize, (f64, f64), (f64, f64));
    let mut current: Option<Column> = None;
    let flush = |points: &mut Vec<(f64, f64)>, (_, min, max): Column| {
        let (first, second) = if min.0 <= max.0 {
            (min, max)
        } else {
            (max, min)
        };
        points.push(first);
        if second != first {
            points.push(second);
        }
    };
    for (&t, &v) in t_s.iter().zip(values) {
        if !(t.is_finite() && v.is_finite()) {
            continue;
        }
        let column = ((t / t_end) * columns as f64)
            .floor()
            .clamp(0.0, columns as f64) as usize;
        match current.as_mut() {
            Some((c, min, max)) if *c == column => {
                if v < min.1 {
                    *min = (t, v);
                }
                if v > max.1 {
                    *max = (t, v);
                }
            }
            _ => {
                if let Some(done) = current.take() {
                    flush(&mut points, done);
                }
                current = Some((column, (t, v), (t, v)));
            }
        }
    }
    if let Some(done) = current {
        flush(&mut points, done);
    }
    points
}

/// The smallest and largest finite value (0, 0 for none).
pub fn finite_range(values: &[f64]) -> (f64, f64) {
    let (lo, hi) = values
        .iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    if lo <= hi { (lo, hi) } else { (0.0, 0.0) }
}

/// Bounds with a margin; a flat series gets a band around its value so that it still draws.
pub fn padded_bounds(lo: f64, hi: f64) -> [f64; 2] {
    let span = hi - lo;
    if span > f64::EPSILON * hi.abs().max(lo.abs()).max(1e-300) && span.is_finite() {
        [lo - 0.05 * span, hi + 0.05 * span]
    } else {
        let pad = (lo.abs() * 0.1).max(1e-3);
        [lo - pad, hi + pad]
    }
}

/// A compact axis label with three significant digits.
pub fn axis_label(value: f64) -> String {
    let magnitude = value.abs();
    let text = if magnitude == 0.0 {
        "0".to_string()
    } else if magnitude >= 100.0 {
        format!("{value:.0}")
    } else if magnitude >= 10.0 {
        format!("{value:.1}")
    } else if magnitude >= 1.0 {
        format!("{value:.2}")
    } else if magnitude >= 0.01 {
        format!("{value:.3}")
    } else {
        format!("{value:.1e}")
    };
    if text.starts_with("-0") && text.trim_start_matches(['-', '0', '.']).is_empty() {
        "0".to_string()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn finite(points: &[(f64, f64)]) -> bool {
        points.iter().all(|(x, y)| x.is_finite() && y.is_finite())
    }

    fn chart_points(response: &Response, signal: Signal, columns: usize) -> Vec<(f64, f64)> {
        decimate(
            &response.t_s,
            response.signal(signal),
            columns,
            *response.t_s.last().unwrap(),
        )
    }

    #[test]
    fn decimation_keeps_every_peak_and_drops_non_finite_samples() {
        let t: Vec<f64> = (0..10_000).map(|k| k as f64 * 1e-3).collect();
        let mut v: Vec<f64> = t.iter().map(|&t| (40.0 * t).sin()).collect();
        v[1234] = 7.0; // a one-sample spike
        v[2000] = f64::NAN;
        v[3000] = f64::INFINITY;
        let points = decimate(&t, &v, 50, 10.0);
        assert!(points.len() <= 100);
        assert!(points.iter().all(|(x, y)| x.is_finite() && y.is_finite()));
        assert!(points.iter().any(|&(_, y)| y == 7.0), "the spike survives");
        let min = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        assert!(min < -0.999);
        assert!(points.windows(2).all(|w| w[0].0 <= w[1].0), "time order");
    }

    #[test]
    fn flat_series_get_a_visible_band() {
        let [lo, hi] = padded_bounds(0.0, 0.0);
        assert!(lo < 0.0 && hi > 0.0);
        let [lo, hi] = padded_bounds(5.0, 5.0);
        assert!(lo < 5.0 && hi > 5.0);
        let [lo, hi] = padded_bounds(-1.0, 2.0);
        assert!(lo < -1.0 && hi > 2.0);
    }

    #[test]
    fn chart_points_of_a_real_response_are_finite() {
        let scenario = crate::Scenario::new(
            crate::presets::vehicle("C").unwrap(),
            crate::Bump::PAPER_EXAMPLE,
            crate::ProfileMode::Exact,
            50.0,
        );
        let response = crate::simulate(&scenario).unwrap();
        for signal in [
            Signal::VerticalAcceleration,
            Signal::Pitch,
            Signal::FrontCompression,
            Signal::RearCompression,
        ] {
            let points = chart_points(&response, signal, 80);
            assert!(finite(&points) && !points.is_empty());
        }
        assert_eq!(axis_label(-0.0001), "-1.0e-4");
        assert_eq!(axis_label(2.169), "2.17");
    }
}
