//! The validation view: the paper's Table 3 road measurements beside our simulation of each
//! case, and the selected case's simulated acceleration with the measured peak marked.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

use crate::format::trim_float;
use crate::model::studies::validation::ValidationReport;
use crate::tui::app::{Studies, Validation};
use crate::tui::theme::Theme;
use crate::tui::view::pane;
use crate::tui::view::plot::{
    LegendEntry, NiceAxis, decimate, draw_chart, graph_width, line, marker_symbol, render_legend,
    shown_until, time_chart, y_ticks,
};
use crate::tui::worker::{Analysis, AnalysisResult};

/// Draws the table and the chart of the selected case.
pub fn render(
    frame: &mut Frame,
    validation: &Validation,
    studies: &Studies,
    theme: &Theme,
    area: Rect,
) {
    let Some((Analysis::Validation { options, .. }, AnalysisResult::Validation(report))) =
        &studies.shown
    else {
        let message = match &validation.table {
            Ok(_) => "computing…".to_string(),
            Err(e) => e.clone(),
        };
        frame.render_widget(
            Paragraph::new(Line::styled(message, theme.dim)).block(pane(
                theme,
                "Validation",
                false,
            )),
            area,
        );
        return;
    };
    let rows = report.rows.len() as u16;
    let [table_area, chart_area] =
        Layout::vertical([Constraint::Length(rows + 5), Constraint::Min(0)]).areas(area);
    let filter = options.lowpass_hz.map_or("no filter".to_string(), |hz| {
        format!("low-pass {} Hz", trim_float(hz))
    });
    render_table(frame, validation, theme, table_area, report, &filter);
    render_chart(frame, validation, theme, chart_area, report);
}

fn render_table(
    frame: &mut Frame,
    validation: &Validation,
    theme: &Theme,
    area: Rect,
    report: &ValidationReport,
    filter: &str,
) {
    let title = format!(
        "Table 3: road measurements, vehicle {}, {filter}",
        crate::format::printable(&report.vehicle.name)
    );
    let title = if title.chars().count() + 4 <= usize::from(area.width) {
        title
    } else {
        format!(
            "Table 3: {}, {filter}",
            crate::format::printable(&report.vehicle.name)
        )
    };
    let block = pane(theme, &title, false);
    // The peak counts (front + rear) when there is room for them.
    let with_peaks = usize::from(area.width) >= 60;
    let peaks_header = if with_peaks {
        format!("{:>7}", "peaks")
    } else {
        String::new()
    };
    let mut lines = vec![Line::styled(
        format!(
            "{:<8}{:>5}{:>8}{:>7}{:>7}{:>8}{:>8}{peaks_header}",
            "bump", "km/h", "ours", "paper", "meas.", "err %", "paper %"
        ),
        theme.dim,
    )];
    let selected = validation.row.min(report.rows.len().saturating_sub(1));
    for (i, row) in report.rows.iter().enumerate() {
        let peaks = if with_peaks {
            format!(
                "{:>7}",
                format!("{}+{}", row.front_peak_count(), row.rear_peak_count())
            )
        } else {
            String::new()
        };
        // A user's own case has no paper figures.
        let text = format!(
            "{:<8}{:>5}{:>8.3}{:>7}{:>7.2}{:>+8.1}{:>8}{peaks}",
            row.case.name().replace(" × ", "×"),
            trim_float(row.case.speed_kmh),
            row.simulated_mps2,
            row.case
                .paper_simulated_mps2
                .map_or("–".to_string(), |v| format!("{v:.2}")),
            row.case.measured_mps2,
            row.error_pct,
            row.paper_error_pct
                .map_or("–".to_string(), |v| format!("{v:+.1}")),
        );
        let style = if i == selected {
            theme.selected
        } else {
            Style::default()
        };
        lines.push(Line::styled(text, style));
    }
    let s = &report.summary;
    lines.push(Line::styled(
        format!(
            "|err| mean {:.1} %, max {:.1} %; paper {:.1} %, {:.1} %",
            s.mean_abs_error_pct,
            s.max_abs_error_pct,
            s.paper_mean_abs_error_pct.unwrap_or_default(),
            s.paper_max_abs_error_pct.unwrap_or_default()
        ),
        theme.dim,
    ));
    if let Ok(table) = &validation.table
        && report.vehicle.name != table.vehicle
    {
        lines.push(Line::styled(
            format!(
                "the measurements are of a segment {} car; this is {}",
                table.vehicle,
                crate::format::printable(&report.vehicle.name)
            ),
            theme.error,
        ));
    }
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

fn render_chart(
    frame: &mut Frame,
    validation: &Validation,
    theme: &Theme,
    area: Rect,
    report: &ValidationReport,
) {
    let Some(row) = report
        .rows
        .get(validation.row.min(report.rows.len().saturating_sub(1)))
    else {
        return;
    };
    let title = format!(
        "{} cm at {} km/h: vertical acceleration (m/s²), measured peak ±{}",
        row.case.bump,
        trim_float(row.case.speed_kmh),
        trim_float(row.case.measured_mps2)
    );
    let title = if title.chars().count() + 4 <= usize::from(area.width) {
        title
    } else {
        format!(
            "{} cm at {} km/h (m/s²), measured ±{}",
            row.case.bump,
            trim_float(row.case.speed_kmh),
            trim_float(row.case.measured_mps2)
        )
    };
    let block = pane(theme, &title, false);
    let response = &row.response;
    let x = NiceAxis::fitting(0.0, shown_until(response), graph_width(area));
    let t_end = x.hi;
    let n = response.t_s.partition_point(|&t| t <= t_end);
    let columns = usize::from(area.width.saturating_sub(8)).max(1) * 2;
    let curve = decimate(
        &response.t_s[..n],
        &response.vertical_acceleration_mps2[..n],
        columns,
        t_end,
    );
    let measured = row.case.measured_mps2;
    let high = [(0.0, measured), (t_end, measured)];
    let low = [(0.0, -measured), (t_end, -measured)];
    let (lo, hi) = curve
        .iter()
        .fold((-measured, measured), |(lo, hi), &(_, y)| {
            (lo.min(y), hi.max(y))
        });
    let y = NiceAxis::new(lo, hi, y_ticks(area));
    let datasets = vec![
        line(theme.other_marker, theme.road, &high),
        line(theme.other_marker, theme.road, &low),
        line(theme.marker, theme.signals[0], &curve),
    ];
    let chart = time_chart(theme, block, datasets, &x, &y);
    draw_chart(frame, theme, chart, area, &x, &y);
    let legend = [
        LegendEntry {
            symbol: marker_symbol(theme.other_marker),
            name: "measured".into(),
            style: theme.road,
        },
        LegendEntry {
            symbol: marker_symbol(theme.marker),
            name: "simulated".into(),
            style: theme.signals[0],
        },
    ];
    render_legend(frame, theme, area, &legend, 2);
}
