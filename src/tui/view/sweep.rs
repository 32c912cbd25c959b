//! The sweep view: one peak against speed, bump height or bump length, one curve per vehicle
//! on screen, with the current operating point marked.

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::{Chart, Dataset, GraphType, LegendPosition, Paragraph};

use crate::tui::app::{Studies, Sweep, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::pane;
use crate::tui::view::plot::{axis, line, padded_bounds};
use crate::tui::view::vehicle_style;
use crate::tui::worker::{Analysis, AnalysisResult};

/// Draws the sweep chart, with the swept input's current value `now` marked.
pub fn render(
    frame: &mut Frame,
    sweep: &Sweep,
    studies: &Studies,
    now: f64,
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
    let block = pane(theme, &title, false);
    let Some((
        Analysis::Sweep {
            variable: shown_variable,
            cases,
        },
        AnalysisResult::Sweep(series),
    )) = &studies.shown
    else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing the sweep…", theme.dim)).block(block),
            area,
        );
        return;
    };
    if *shown_variable != variable {
        frame.render_widget(
            Paragraph::new(Line::styled("computing the sweep…", theme.dim)).block(block),
            area,
        );
        return;
    }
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
    let [x_lo, x_hi] = if x_hi > x_lo {
        [x_lo, x_hi]
    } else {
        padded_bounds(x_lo, x_hi)
    };
    // Peaks are magnitudes: start the axis at zero so that their sizes compare by eye.
    let [y_lo, y_hi] = if y_lo >= 0.0 && y_hi > 0.0 {
        [0.0, y_hi * 1.05]
    } else {
        padded_bounds(y_lo, y_hi)
    };
    // The legend goes to the upper corner the curves leave free: left when they rise.
    let rising = curves
        .iter()
        .flatten()
        .map(|&(x, y)| if x > (x_lo + x_hi) / 2.0 { y } else { -y })
        .sum::<f64>()
        >= 0.0;
    let legend = if rising {
        LegendPosition::TopLeft
    } else {
        LegendPosition::TopRight
    };
    // The operating point: a vertical line at the current value of the swept input.
    let marker_line = [(now, y_lo), (now, y_hi)];
    let mut datasets = vec![
        line(theme.other_marker, theme.dim, &marker_line)
            .name(format!("now {}", crate::format::trim_float(now))),
    ];
    let last = curves.len().saturating_sub(1);
    for (i, (curve, vehicle_cases)) in curves.iter().zip(cases).enumerate() {
        let Some(first) = vehicle_cases.first() else {
            continue;
        };
        let style = if curves.len() > 1 {
            vehicle_style(theme, vehicles, &first.scenario)
        } else {
            theme.signals[studies.peak as usize]
        };
        datasets.push(
            Dataset::default()
                .name(crate::format::printable(&first.scenario.vehicle.name).into_owned())
                .marker(if i == last {
                    theme.marker
                } else {
                    theme.other_marker
                })
                .graph_type(GraphType::Line)
                .style(style)
                .data(curve),
        );
    }
    let chart = Chart::new(datasets)
        .block(block)
        .legend_position(Some(legend))
        .hidden_legend_constraints((Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)))
        .x_axis(axis(
            theme,
            Some(format!("{} ({})", variable.name(), variable.unit())),
            [x_lo, x_hi],
        ))
        .y_axis(axis(theme, None, [y_lo, y_hi]))
        .style(Style::default());
    frame.render_widget(chart, area);
}
