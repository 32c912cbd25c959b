//! The paper's Table 2 maxima for the shown scenario, with their times, the oscillation peak
//! count and the settling time; with several vehicles on screen, a Table 2 of its own, one row
//! per vehicle, the worst value of each column highlighted.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::format::trim_float;
use crate::model::assess::Assessment;
use crate::model::contact::Wheel;
use crate::model::halfcar::Signal;
use crate::tui::app::{Simulation, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::pane;
use crate::tui::view::vehicle_style;

/// Draws the peaks of the responses on screen.
pub fn render(
    frame: &mut Frame,
    simulation: &Simulation,
    vehicles: &Vehicles,
    theme: &Theme,
    area: Rect,
) {
    let Some((scenario, response)) = simulation.selected() else {
        let block = pane(theme, "Peaks", false);
        frame.render_widget(
            Paragraph::new(Line::styled("computing…", theme.dim)).block(block),
            area,
        );
        return;
    };
    if simulation.shown.len() > 1 {
        render_table(frame, simulation, vehicles, theme, area);
        return;
    }
    // The verdict leads the title, where no width cuts it; then what the numbers are for (the
    // screen may still show the previous scenario while a new one is computed or has failed).
    let warnings = simulation.selected_assessment().map_or_else(Vec::new, |a| {
        safety_lines(a, usize::from(area.width.saturating_sub(2)))
    });
    let title = format!(
        "{} {} at {} km/h",
        badge(warnings.len()),
        crate::format::printable(&scenario.vehicle.name),
        trim_float(scenario.speed_kmh())
    );
    let block = pane(theme, &title, false);
    let inner_height = block.inner(area).height;
    let room = usize::from(area.width.saturating_sub(2));
    let p = &response.peaks;
    let o = &response.oscillation;
    let row = |label: &str, value: String, time: f64| {
        Line::from(format!("{label:<6}{value:<11}{time:>6.3} s"))
    };
    let mut lines = vec![
        row(
            "accel",
            format!("{:.3} m/s²", p.vertical_acceleration.value),
            p.vertical_acceleration.time_s,
        ),
        row("pitch", format!("{:.3}°", p.pitch.value), p.pitch.time_s),
        row(
            "front",
            format!("{:.4} m", p.front_compression.value),
            p.front_compression.time_s,
        ),
        row(
            "rear",
            format!("{:.4} m", p.rear_compression.value),
            p.rear_compression.time_s,
        ),
    ];
    // The verdict before the detail: every wheel off the road and stop struck (in red, the
    // last ones folded into "+N more" when the pane is short), then the comfort band; the
    // maxima and the oscillation take the rows that are left.
    let mut verdict = Vec::new();
    if let Some(assessment) = simulation.selected_assessment() {
        // Rows kept for the comfort band and at least the acceleration peak.
        let for_safety = usize::from(inner_height).saturating_sub(2).max(1);
        verdict.extend(
            fold(warnings, for_safety)
                .into_iter()
                .map(|text| Line::styled(text, theme.error)),
        );
        // The band alone when "comfort: " would not leave it room on the line; wrapped.
        let band = assessment.comfort.band.to_string();
        let text = if band.chars().count() + 9 <= room {
            format!("comfort: {band}")
        } else {
            band
        };
        verdict.extend(
            crate::tui::view::wrap_words(&text, room)
                .into_iter()
                .map(|line| Line::styled(line, theme.dim)),
        );
    }
    let detail_rows = usize::from(inner_height).saturating_sub(verdict.len());
    lines.truncate(detail_rows.max(1));
    let mut lines = verdict.into_iter().chain(lines).collect::<Vec<_>>();
    let settle = o
        .settling_time_s
        .map_or("not settled".to_string(), |s| format!("{s:.2} s"));
    if usize::from(inner_height) < lines.len() + 1 {
        // No room for the oscillation figures.
    } else if usize::from(inner_height) >= lines.len() + 2 {
        lines.push(Line::from(format!(
            "peaks {} (front {}, rear {})",
            o.peak_count, o.front_peak_count, o.rear_peak_count
        )));
        lines.push(Line::from(format!("settles after {settle}")));
    } else {
        lines.push(Line::from(format!(
            "peaks {} ({}+{}), {settle}",
            o.peak_count, o.front_peak_count, o.rear_peak_count
        )));
    }
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// The verdict on safety in a few characters, first in the pane's title: `✓ safe` when no wheel
/// left the road and no stop was struck, `✗ N warnings` (`✗ 1 warning`) otherwise.
fn badge(warnings: usize) -> String {
    match warnings {
        0 => "✓ safe ·".to_string(),
        1 => "✗ 1 warning ·".to_string(),
        n => format!("✗ {n} warnings ·"),
    }
}

/// At most `rows` lines: the first ones as they are and, when some do not fit, a last line
/// that says how many more there are.
fn fold(lines: Vec<String>, rows: usize) -> Vec<String> {
    if lines.len() <= rows {
        return lines;
    }
    let shown = rows.saturating_sub(1);
    let more = lines.len() - shown;
    let mut kept: Vec<String> = lines.into_iter().take(shown).collect();
    kept.push(format!("! +{more} more (larger window)"));
    kept
}

/// The comparison: the four maxima per vehicle (compressions in mm to fit), the worst of each
/// column highlighted.
fn render_table(
    frame: &mut Frame,
    simulation: &Simulation,
    vehicles: &Vehicles,
    theme: &Theme,
    area: Rect,
) {
    let speed = simulation.selected().map_or(0.0, |(s, _)| s.speed_kmh());
    let room = usize::from(area.width.saturating_sub(2));
    // Each compared vehicle's warnings, in the shown order (empty while being assessed).
    let warnings: Vec<Vec<String>> = (0..simulation.shown.len())
        .map(|i| {
            simulation
                .assessments
                .get(i)
                .map_or_else(Vec::new, |a| safety_lines(a, room.saturating_sub(4)))
        })
        .collect();
    let unsafe_count = warnings.iter().filter(|w| !w.is_empty()).count();
    let badge = match unsafe_count {
        0 => "✓ all safe ·".to_string(),
        n => format!("✗ {n} of {} unsafe ·", warnings.len()),
    };
    let title = format!("{badge} {} km/h", trim_float(speed));
    let block = pane(theme, &title, false);
    let inner_height = usize::from(block.inner(area).height);
    let values: Vec<[f64; 4]> = simulation
        .shown
        .iter()
        .map(|(_, r)| r.peaks.values())
        .collect();
    let worst: [f64; 4] = std::array::from_fn(|i| {
        values
            .iter()
            .map(|v| v[i])
            .fold(f64::NEG_INFINITY, f64::max)
    });
    // 4 + 4 × 5 columns: fits the narrowest left pane (24 columns inside its border).
    let mut lines = vec![
        Line::styled(
            format!("{:<4}{:>5}{:>5}{:>5}{:>5}", "", "m/s²", "deg", "mm", "mm"),
            theme.dim,
        ),
        Line::styled(
            format!(
                "{:<4}{:>5}{:>5}{:>5}{:>5}",
                "", "acc", "ptch", "frnt", "rear"
            ),
            theme.dim,
        ),
    ];
    // Selected vehicle first in the table (it is last on the charts, on top).
    let mut order: Vec<usize> = (0..simulation.shown.len()).collect();
    order.rotate_right(1);
    let short_name = |i: usize| -> String {
        crate::format::printable(&simulation.shown[i].0.vehicle.name)
            .chars()
            .take(3)
            .collect()
    };
    for &i in &order {
        let (scenario, _) = &simulation.shown[i];
        let name = short_name(i);
        // ✗ before a vehicle with a wheel off the road or a stop struck.
        let mark = if warnings[i].is_empty() { ' ' } else { '✗' };
        let mut spans = vec![
            Span::styled(mark.to_string(), theme.error),
            Span::styled(
                format!("{name:<3}"),
                vehicle_style(theme, vehicles, scenario),
            ),
        ];
        for (column, signal) in Signal::ALL.iter().enumerate() {
            let value = values[i][column];
            let text = match signal {
                Signal::VerticalAcceleration | Signal::Pitch => format!("{value:>5.2}"),
                // A column of five with a space before it: whole millimetres from 100 mm.
                _ if value * 1e3 >= 99.95 => format!("{:>5.0}", value * 1e3),
                _ => format!("{:>5.1}", value * 1e3),
            };
            let style = if value == worst[column] {
                theme.worst
            } else {
                Default::default()
            };
            spans.push(Span::styled(text, style));
        }
        lines.push(Line::from(spans));
    }
    // Under the table, each vehicle's verdict: its warnings (red), then its comfort band.
    let mut verdict: Vec<Line> = Vec::new();
    let mut texts: Vec<(String, bool)> = Vec::new();
    for &i in &order {
        for warning in &warnings[i] {
            let text = warning.trim_start_matches("! ");
            texts.push((format!("! {} {text}", short_name(i)), true));
        }
    }
    for &i in &order {
        if let Some(assessment) = simulation.assessments.get(i) {
            texts.push((
                format!("{} {}", short_name(i), assessment.comfort.band),
                false,
            ));
        }
    }
    // One entry per screen row: a long comfort band wraps.
    let texts: Vec<(String, bool)> = texts
        .into_iter()
        .flat_map(|(text, danger)| {
            crate::tui::view::wrap_words(&text, room)
                .into_iter()
                .map(move |line| (line, danger))
        })
        .collect();
    let mut texts = texts;
    let rows = inner_height.saturating_sub(lines.len());
    if texts.len() > rows && rows > 0 {
        // Warnings before comfort; the rest counted on the last row.
        let more = texts.len() - (rows - 1);
        texts.truncate(rows - 1);
        texts.push((format!("+{more} more (larger window)"), true));
    }
    for (text, danger) in texts.into_iter().take(rows) {
        verdict.push(Line::styled(
            text,
            if danger { theme.error } else { theme.dim },
        ));
    }
    lines.extend(verdict);
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// One short line per wheel and danger: off the road (for how long) or past a stop (by how
/// much); in a shorter wording when the long one would not fit `room` columns.
fn safety_lines(assessment: &Assessment, room: usize) -> Vec<String> {
    let mut long = Vec::new();
    let mut short = Vec::new();
    for wheel in [Wheel::Front, Wheel::Rear] {
        let safety = assessment.safety.wheel(wheel);
        if safety.airborne_s > 0.0 {
            let ms = safety.airborne_s * 1e3;
            long.push(format!("! {} wheel off road {ms:.0} ms", wheel.name()));
            short.push(format!("! {} off road {ms:.0} ms", wheel.name()));
        }
        for (stop, limit) in [
            ("bump", &safety.bump_stop),
            ("rebound", &safety.rebound_stop),
        ] {
            if limit.hit() {
                let mm = -limit.margin_m * 1e3;
                long.push(format!("! {} {stop} stop +{mm:.1} mm", wheel.name()));
                short.push(format!("! {} {stop} +{mm:.1} mm", wheel.name()));
            }
        }
    }
    if long.iter().all(|line| line.chars().count() <= room) {
        long
    } else {
        short
    }
}
