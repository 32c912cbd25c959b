//! The sweep view: one peak against speed, bump height or bump length, one curve per vehicle
//! on screen, with the current operating point and the values where each vehicle first leaves
//! the road or strikes a stop marked; below it the range (typed with `r`) and those values.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Chart, Dataset, GraphType, Paragraph};

use crate::format::trim_float;
use crate::model::studies::sweep::{FirstCrossings, SweepRange, SweepVariable};
use crate::tui::app::{Studies, Sweep, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::plot::{
    LegendEntry, NiceAxis, draw_chart, graph_width, line, marker_symbol, render_legend, y_ticks,
};
use crate::tui::view::{
    editor_spans, pane, short_names, vehicle_marker, vehicle_style, wrap_words,
};
use crate::tui::worker::{Analysis, AnalysisResult};

/// A swept value in the variable's unit, for people.
fn value_text(variable: SweepVariable, value: f64) -> String {
    match variable {
        SweepVariable::Speed => format!("{} km/h", trim_float(value)),
        _ => format!("{} m", trim_float((value * 1e6).round() / 1e6)),
    }
}

/// The rows under the chart: the range (or the range being typed, with its refusal), then
/// where each vehicle first leaves the road or strikes a stop, wrapped to `width`.
fn info_lines(
    sweep: &Sweep,
    range: SweepRange,
    crossings: &[(String, Style, FirstCrossings)],
    theme: &Theme,
    width: usize,
) -> Vec<Line<'static>> {
    let variable = sweep.variable;
    let mut lines = Vec::new();
    if let Some(editor) = &sweep.editor {
        let mut spans = vec![Span::styled(
            format!(" range from to step ({}): ", variable.unit()),
            theme.dim,
        )];
        spans.extend(editor_spans(editor, theme));
        lines.push(Line::from(spans));
        if let Some(error) = &editor.error {
            lines.extend(
                wrap_words(error, width.saturating_sub(2))
                    .into_iter()
                    .map(|l| Line::styled(format!(" {l}"), theme.error)),
            );
        }
        return lines;
    }
    let typed = if sweep.typed_range().is_some() {
        ""
    } else {
        " (default)"
    };
    let text = format!(
        "{} {} to {}, step {}{typed} · r: type another range",
        variable.name(),
        value_text(variable, range.start),
        value_text(variable, range.stop),
        value_text(variable, range.step)
    );
    lines.extend(
        wrap_words(&text, width.saturating_sub(2))
            .into_iter()
            .map(|l| Line::styled(format!(" {l}"), theme.dim)),
    );
    let mut spans: Vec<Span<'static>> = vec![Span::raw(" ")];
    let mut text_width = 1;
    let mut push = |spans: &mut Vec<Span<'static>>, text: String, style: Style| {
        text_width += text.chars().count();
        spans.push(Span::styled(text, style));
    };
    for (name, style, first) in crossings {
        let parts: Vec<String> = [
            first
                .lift_off
                .map(|v| format!("off road from {}", value_text(variable, v))),
            first
                .stop_struck
                .map(|v| format!("stop from {}", value_text(variable, v))),
        ]
        .into_iter()
        .flatten()
        .collect();
        let verdict = if parts.is_empty() {
            "safe over the range".to_string()
        } else {
            parts.join(", ")
        };
        push(&mut spans, name.clone(), *style);
        push(
            &mut spans,
            format!(" {verdict}  "),
            if parts.is_empty() {
                theme.dim
            } else {
                theme.error
            },
        );
    }
    // One line when it fits; else one vehicle per line.
    if text_width <= width {
        lines.push(Line::from(spans));
    } else {
        let mut current: Vec<Span<'static>> = vec![Span::raw(" ")];
        for pair in spans[1..].chunks(2) {
            current.extend(pair.iter().cloned());
            lines.push(Line::from(std::mem::replace(
                &mut current,
                vec![Span::raw(" ")],
            )));
        }
    }
    lines
}

/// Draws the sweep chart, with the swept input's current value `now` marked, and its range
/// and crossings below.
#[allow(clippy::too_many_arguments)]
pub fn render(
    frame: &mut Frame,
    sweep: &Sweep,
    studies: &Studies,
    now: f64,
    range: SweepRange,
    vehicles: &Vehicles,
    theme: &Theme,
    area: Rect,
) {
    let variable = sweep.variable;
    let title = format!(
        "{} ({}) against {} ({})",
        studies.peak.peak_label(),
        studies.peak.unit(),
        variable.name(),
        variable.unit()
    );
    let title = if title.chars().count() + 4 <= usize::from(area.width) {
        title
    } else {
        format!(
            "{} ({}) vs {} ({})",
            studies.peak.short_label(),
            studies.peak.unit(),
            variable.name(),
            variable.unit()
        )
    };
    // On the full vehicle the peaks and verdicts are its own (per axle the worse wheel).
    let full = matches!(
        &studies.shown,
        Some((Analysis::Sweep { full: Some(_), .. }, _))
    );
    let title = if full && title.chars().count() + 20 <= usize::from(area.width) {
        format!("{title} · full vehicle")
    } else if full {
        format!("{title} · full")
    } else {
        title
    };
    let block = pane(theme, &title, false);
    let shown = match &studies.shown {
        Some((
            Analysis::Sweep {
                variable: shown_variable,
                cases,
                ..
            },
            AnalysisResult::Sweep(series, crossings, _),
        )) if *shown_variable == variable => Some((cases, series, crossings)),
        _ => None,
    };
    let names: Vec<String> = shown
        .map(|(cases, _, _)| {
            cases
                .iter()
                .filter_map(|c| c.first())
                .map(|c| crate::format::printable(&c.scenario.vehicle.name).into_owned())
                .collect()
        })
        .unwrap_or_default();
    let names = short_names(&names, 12);
    let crossing_rows: Vec<(String, Style, FirstCrossings)> = shown
        .map(|(cases, _, crossings)| {
            cases
                .iter()
                .filter_map(|c| c.first())
                .zip(crossings)
                .zip(&names)
                .map(|((case, first), name)| {
                    (
                        name.clone(),
                        vehicle_style(theme, vehicles, &case.scenario),
                        *first,
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    let info = info_lines(sweep, range, &crossing_rows, theme, usize::from(area.width));
    let [chart_area, info_area] = Layout::vertical([
        Constraint::Min(0),
        Constraint::Length((info.len() as u16).min(area.height / 3)),
    ])
    .areas(area);
    frame.render_widget(Paragraph::new(info), info_area);
    let area = chart_area;
    let Some((cases, series, crossings)) = shown else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing the sweep…", theme.dim)).block(block),
            area,
        );
        return;
    };
    let curves: Vec<Vec<(f64, f64)>> = series
        .iter()
        .map(|points| {
            points
                .iter()
                .map(|p| (p.value, p.peaks.of(studies.peak).value))
                .filter(|(x, y)| x.is_finite() && y.is_finite())
                .collect()
        })
        .collect();
    let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in curves.iter().flatten() {
        x_lo = x_lo.min(x);
        x_hi = x_hi.max(x);
        y_lo = y_lo.min(y);
        y_hi = y_hi.max(y);
    }
    if x_lo > x_hi {
        frame.render_widget(Paragraph::new("no points").block(block), area);
        return;
    }
    let x = NiceAxis::fitting(x_lo, x_hi, graph_width(area));
    // Peaks are magnitudes: start the axis at zero so that their sizes compare by eye.
    let y = if y_lo >= 0.0 && y_hi > 0.0 {
        NiceAxis::new(0.0, y_hi, y_ticks(area))
    } else {
        NiceAxis::new(y_lo, y_hi, y_ticks(area))
    };
    let vertical = |at: f64| [(at, y.lo), (at, y.hi)];
    // The operating point: a vertical line at the current value of the swept input.
    let marker_line = vertical(now);
    let mut datasets = vec![line(theme.other_marker, theme.dim, &marker_line)];
    let mut legend = vec![LegendEntry {
        symbol: marker_symbol(theme.other_marker),
        name: format!("now {}", trim_float(now)),
        style: theme.dim,
    }];
    // Where a wheel first leaves the road (`|`) and a stop is first struck (`:`), for every
    // vehicle on screen, in red; the rows below say whose they are.
    let mut lift_values: Vec<f64> = crossings.iter().filter_map(|c| c.lift_off).collect();
    let mut stop_values: Vec<f64> = crossings.iter().filter_map(|c| c.stop_struck).collect();
    for values in [&mut lift_values, &mut stop_values] {
        values.sort_by(f64::total_cmp);
        values.dedup();
    }
    let lift_lines: Vec<[(f64, f64); 2]> = lift_values.iter().map(|&v| vertical(v)).collect();
    let stop_lines: Vec<[(f64, f64); 2]> = stop_values.iter().map(|&v| vertical(v)).collect();
    for points in &lift_lines {
        datasets.push(line(Marker::Custom('|'), theme.error, points));
    }
    for points in &stop_lines {
        datasets.push(line(Marker::Custom(':'), theme.error, points));
    }
    if !lift_lines.is_empty() {
        legend.push(LegendEntry {
            symbol: "|",
            name: "first off road".into(),
            style: theme.error,
        });
    }
    if !stop_lines.is_empty() {
        legend.push(LegendEntry {
            symbol: ":",
            name: "first stop".into(),
            style: theme.error,
        });
    }
    let last = curves.len().saturating_sub(1);
    for (i, ((curve, vehicle_cases), name)) in curves.iter().zip(cases).zip(&names).enumerate() {
        let Some(first) = vehicle_cases.first() else {
            continue;
        };
        let style = if curves.len() > 1 {
            vehicle_style(theme, vehicles, &first.scenario)
        } else {
            theme.signals[studies.peak as usize]
        };
        let marker = if curves.len() > 1 {
            vehicle_marker(theme, vehicles, &first.scenario, i == last)
        } else {
            theme.marker
        };
        legend.push(LegendEntry {
            symbol: marker_symbol(marker),
            name: name.clone(),
            style,
        });
        datasets.push(
            Dataset::default()
                .marker(marker)
                .graph_type(GraphType::Line)
                .style(style)
                .data(curve),
        );
    }
    let chart = Chart::new(datasets)
        .block(block)
        .legend_position(None)
        .x_axis(x.axis(
            theme,
            Some(format!("{} ({})", variable.name(), variable.unit())),
        ))
        .y_axis(y.reserved_axis(theme))
        .style(Style::default());
    draw_chart(frame, theme, chart, area, &x, &y);
    render_legend(frame, theme, area, &legend, 2);
}
