//! The sweep view: one peak against speed, bump height or bump length, one curve per vehicle
//! on screen, with the current operating point marked.

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::{Chart, Dataset, GraphType, LegendPosition, Paragraph};

use crate::model::studies::sweep::SweepVariable;
use crate::tui::app::App;
use crate::tui::view::charts::{axis, line, padded_bounds, vehicle_style};
use crate::tui::view::pane;
use crate::tui::worker::{Analysis, AnalysisResult};

/// Draws the sweep chart.
pub fn render(frame: &mut Frame, app: &App, area: Rect) {
    let variable = app.sweep_variable;
    let title = format!(
        "{} ({}) against {} ({})",
        app.peak.peak_label(),
        app.peak.unit(),
        variable.name(),
        variable.unit()
    );
    let title = if title.chars().count() + 4 <= usize::from(area.width) {
        title
    } else {
        format!(
            "{} ({}) vs {} ({})",
            app.peak.short_label(),
            app.peak.unit(),
            variable.name(),
            variable.unit()
        )
    };
    let block = pane(app, &title, false);
    let Some((
        Analysis::Sweep {
            variable: shown_variable,
            cases,
        },
        AnalysisResult::Sweep(series),
    )) = &app.analysis
    else {
        frame.render_widget(
            Paragraph::new(Line::styled("computing the sweep…", app.theme.dim)).block(block),
            area,
        );
        return;
    };
    if *shown_variable != variable {
        frame.render_widget(
            Paragraph::new(Line::styled("computing the sweep…", app.theme.dim)).block(block),
            area,
        );
        return;
    }
    let curves: Vec<Vec<(f64, f64)>> = series
        .iter()
        .map(|points| {
            points
                .iter()
                .map(|p| (p.value, p.peaks.of(app.peak).value))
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
    let now = match variable {
        SweepVariable::Speed => app.inputs.speed_kmh,
        SweepVariable::Height => app.inputs.bump.height_m(),
        SweepVariable::Length => app.inputs.bump.length_m(),
    };
    let marker_line = [(now, y_lo), (now, y_hi)];
    let mut datasets = vec![
        line(app.theme.other_marker, app.theme.dim, &marker_line)
            .name(format!("now {}", crate::report::trim_float(now))),
    ];
    let last = curves.len().saturating_sub(1);
    for (i, (curve, vehicle_cases)) in curves.iter().zip(cases).enumerate() {
        let Some(first) = vehicle_cases.first() else {
            continue;
        };
        let style = if curves.len() > 1 {
            vehicle_style(app, &first.scenario)
        } else {
            app.theme.signals[app.peak as usize]
        };
        datasets.push(
            Dataset::default()
                .name(crate::report::printable(&first.scenario.vehicle.name).into_owned())
                .marker(if i == last {
                    app.theme.marker
                } else {
                    app.theme.other_marker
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
            app,
            Some(format!("{} ({})", variable.name(), variable.unit())),
            [x_lo, x_hi],
        ))
        .y_axis(axis(app, None, [y_lo, y_hi]))
        .style(Style::default());
    frame.render_widget(chart, area);
}
