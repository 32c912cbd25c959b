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
    // Say what the numbers are for: the screen may still show the previous scenario while a
    // new one is computed or has failed.
    let title = format!(
        "Peaks: {} at {} km/h",
        crate::format::printable(&scenario.vehicle.name),
        trim_float(scenario.speed_kmh())
    );
    let block = pane(theme, &title, false);
    let inner_height = block.inner(area).height;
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
    // Safety first (a wheel off the road, a stop struck), in red; then the comfort band.
    if let Some(assessment) = simulation.selected_assessment() {
        lines.extend(
            safety_lines(assessment)
                .into_iter()
                .map(|text| Line::styled(text, theme.error)),
        );
        // The band alone when "comfort: " would not leave it room on the line.
        let band = assessment.comfort.band.to_string();
        let room = usize::from(area.width.saturating_sub(2));
        let text = if band.chars().count() + 9 <= room {
            format!("comfort: {band}")
        } else {
            band
        };
        lines.push(Line::styled(text, theme.dim));
    }
    let settle = o
        .settling_time_s
        .map_or("not settled".to_string(), |s| format!("{s:.2} s"));
    if usize::from(inner_height) >= lines.len() + 2 {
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
    frame.render_widget(
        Paragraph::new(lines)
            .block(block)
            .wrap(ratatui::widgets::Wrap { trim: false }),
        area,
    );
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
    let title = format!("Peaks at {} km/h", trim_float(speed));
    let block = pane(theme, &title, false);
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
    for i in order {
        let (scenario, _) = &simulation.shown[i];
        let name: String = crate::format::printable(&scenario.vehicle.name)
            .chars()
            .take(3)
            .collect();
        let mut spans = vec![Span::styled(
            format!("{name:<4}"),
            vehicle_style(theme, vehicles, scenario),
        )];
        for (column, signal) in Signal::ALL.iter().enumerate() {
            let value = values[i][column];
            let text = match signal {
                Signal::VerticalAcceleration | Signal::Pitch => format!("{value:>5.2}"),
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
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// One short line per wheel and danger: off the road (for how long) or past a stop (by how
/// much).
fn safety_lines(assessment: &Assessment) -> Vec<String> {
    let mut lines = Vec::new();
    for wheel in [Wheel::Front, Wheel::Rear] {
        let safety = assessment.safety.wheel(wheel);
        if safety.airborne_s > 0.0 {
            lines.push(format!(
                "! {} wheel off road {:.0} ms",
                wheel.name(),
                safety.airborne_s * 1e3
            ));
        }
        for (stop, limit) in [
            ("bump", &safety.bump_stop),
            ("rebound", &safety.rebound_stop),
        ] {
            if limit.hit() {
                lines.push(format!(
                    "! {} {stop} stop +{:.1} mm",
                    wheel.name(),
                    -limit.margin_m * 1e3
                ));
            }
        }
    }
    lines
}
