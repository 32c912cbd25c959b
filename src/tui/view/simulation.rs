//! The simulation view: the paper's four response charts (its Fig. 8), with the road profile
//! under the wheels drawn beneath each curve as the paper does.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Dataset, GraphType, Paragraph};

use crate::model::contact::Wheel;
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::tui::app::{Simulation, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::plot::{
    decimate, finite_range, line, padded_bounds, shown_until, time_chart,
};
use crate::tui::view::{pane, vehicle_style};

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
pub fn render(
    frame: &mut Frame,
    simulation: &Simulation,
    vehicles: &Vehicles,
    theme: &Theme,
    area: Rect,
) {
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
            Some(wheel) if simulation.show_loads => {
                render_load_chart(frame, simulation, theme, area, wheel)
            }
            _ => render_chart(frame, simulation, vehicles, theme, area, signal, &title),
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
fn airborne_marks(
    simulation: &Simulation,
    wheels: &[Wheel],
    y: f64,
    t_end: f64,
) -> Vec<[(f64, f64); 2]> {
    let Some(assessment) = simulation.selected_assessment() else {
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
    let (Some((_, response)), Some(assessment)) =
        (simulation.selected(), simulation.selected_assessment())
    else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", theme.dim)).block(block),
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
    let marks = airborne_marks(simulation, &[wheel], y_lo, t_end);
    let mut datasets = vec![
        line(theme.other_marker, theme.error, &zero).name("no load"),
        line(theme.other_marker, theme.dim, &one).name("static"),
    ];
    for (i, mark) in marks.iter().enumerate() {
        let dataset = line(theme.marker, theme.error, mark);
        datasets.push(if i == 0 {
            dataset.name("off road")
        } else {
            dataset
        });
    }
    datasets.push(line(theme.marker, theme.signals[2], &curve));
    let chart = time_chart(theme, block, datasets, t_end, [y_lo, y_hi], 3);
    frame.render_widget(chart, area);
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
    let block = pane(theme, title, false);
    let Some((_, selected)) = simulation.selected() else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", theme.dim)).block(block),
            area,
        );
        return;
    };
    let comparing = simulation.shown.len() > 1;
    // Braille packs 2 × 4 dots in a cell; one column of points per dot column is all the
    // detail the chart can show. The y-axis labels take a few columns; the exact width does
    // not matter for the decimation.
    let columns = usize::from(area.width.saturating_sub(8)).max(1) * 2;
    let t_end = simulation
        .shown
        .iter()
        .map(|(_, r)| shown_until(r))
        .fold(f64::MIN_POSITIVE, f64::max);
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
    let stop = simulation.selected_assessment().and_then(|a| {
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
    let marks = airborne_marks(simulation, marked_wheels(signal), y_lo, t_end);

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
    let mut datasets: Vec<Dataset> = raw_curve
        .iter()
        .map(|points| line(theme.other_marker, theme.dim, points).name("bump"))
        .collect();
    datasets.extend(
        roads
            .iter()
            .zip(&road_curves)
            .map(|((name, _), points)| {
                let label = match (*name, to_scale, comparing) {
                    ("", _, _) | (_, _, true) => String::new(),
                    (name, true, false) if simulation.raw_road.is_some() => {
                        format!("{name} (tyre)")
                    }
                    (name, true, false) => name.to_string(),
                    (name, false, false) => format!("{name}, scaled"),
                };
                let dataset = if label.is_empty() {
                    Dataset::default()
                } else {
                    Dataset::default().name(label)
                };
                dataset
                    .marker(theme.marker)
                    .graph_type(GraphType::Line)
                    .style(theme.road)
                    .data(points)
            })
            .collect::<Vec<_>>(),
    );
    if let Some(stop) = &stop_line {
        datasets.push(line(theme.other_marker, theme.error, stop).name("bump stop"));
    }
    for (i, mark) in marks.iter().enumerate() {
        let dataset = line(theme.marker, theme.error, mark);
        datasets.push(if i == 0 && signal != Signal::VerticalAcceleration {
            dataset.name("off road")
        } else {
            dataset
        });
    }
    // Drawn after the road, and the selected vehicle last, so that it stays on top where the
    // curves cross (a braille cell shows only the last dataset drawn into it).
    let last = simulation.shown.len() - 1;
    for (i, ((scenario, _), curve)) in simulation.shown.iter().zip(&curves).enumerate() {
        let dataset = Dataset::default().graph_type(GraphType::Line).data(curve);
        datasets.push(if comparing {
            // The legend, on the first chart only, names the vehicles.
            let named = if signal == Signal::VerticalAcceleration {
                dataset.name(crate::format::printable(&scenario.vehicle.name).into_owned())
            } else {
                dataset
            };
            named
                .style(vehicle_style(theme, vehicles, scenario))
                .marker(if i == last {
                    theme.marker
                } else {
                    theme.other_marker
                })
        } else {
            dataset
                .marker(theme.marker)
                .style(theme.signals[signal as usize])
        });
    }
    let chart = time_chart(theme, block, datasets, t_end, [y_lo, y_hi], 2);
    frame.render_widget(chart, area);
}
