//! The paper's Table 2 maxima for the shown scenario, with their times, the oscillation peak
//! count and the settling time, after its verdict; with several vehicles on screen, the
//! comparison drawn under the charts: a Table 2 of its own, one row per vehicle with its comfort
//! band and safety, the worst value of each column highlighted.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::format::trim_float;
use crate::model::assess::Assessment;
use crate::model::comfort::{ComfortBand, ComfortReaction};
use crate::model::contact::Wheel;
use crate::model::halfcar::Signal;
use crate::tui::app::{Simulation, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::vehicle_style;
use crate::tui::view::{pane, short_names};

/// Draws the peaks of the responses on screen; `half_car` marks them as the half-car's in the
/// title (the full vehicle is on, over a view whose pane shows the half-car's run).
pub fn render(
    frame: &mut Frame,
    simulation: &Simulation,
    theme: &Theme,
    units: crate::config::Units,
    half_car: bool,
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
    // With several vehicles the comparison table is drawn under the charts (see
    // `render_comparison`); this pane keeps the selected vehicle's verdict and peaks.
    // The verdict leads the title, where no width cuts it; then what the numbers are for (the
    // screen may still show the previous scenario while a new one is computed or has failed).
    let warnings = simulation.selected_assessment().map_or_else(Vec::new, |a| {
        safety_lines(a, usize::from(area.width.saturating_sub(2)))
    });
    // The half-car's mark before the name, where a narrow pane does not cut it.
    let title = format!(
        "{} {}{} at {}",
        badge(warnings.len()),
        if half_car { "half-car " } else { "" },
        crate::format::printable(&scenario.vehicle.name),
        units.speed(scenario.speed_kmh())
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
            units.compression(p.front_compression.value),
            p.front_compression.time_s,
        ),
        row(
            "rear",
            units.compression(p.rear_compression.value),
            p.rear_compression.time_s,
        ),
    ];
    // The verdict before the detail: every wheel off the road and stop struck (in red, the
    // last ones folded into "+N more" when the pane is short), then the comfort band; the
    // maxima and the oscillation take the rows that are left.
    let mut verdict = Vec::new();
    // The non-linear suspension's stops and dampers, after the warnings (see
    // `view::suspension`).
    let suspension: Vec<Line> = response.forces.as_ref().map_or_else(Vec::new, |forces| {
        super::suspension::peak_lines(forces)
            .into_iter()
            .map(|(text, struck)| {
                let style = if struck {
                    theme.error
                } else {
                    ratatui::style::Style::default()
                };
                Line::styled(text, style)
            })
            .collect()
    });
    if let Some(assessment) = simulation.selected_assessment() {
        // Rows kept for the comfort band and at least the acceleration peak.
        let for_safety = usize::from(inner_height)
            .saturating_sub(2 + suspension.len())
            .max(1);
        verdict.extend(
            fold(warnings, for_safety)
                .into_iter()
                .map(|text| Line::styled(text, theme.error)),
        );
        verdict.extend(suspension);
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

/// ISO 2631-1's reactions in a word or two, for the comparison table.
fn short_reaction(reaction: ComfortReaction) -> &'static str {
    match reaction {
        ComfortReaction::NotUncomfortable => "not",
        ComfortReaction::ALittleUncomfortable => "a little",
        ComfortReaction::FairlyUncomfortable => "fairly",
        ComfortReaction::Uncomfortable => "uncomf.",
        ComfortReaction::VeryUncomfortable => "very",
        ComfortReaction::ExtremelyUncomfortable => "extremely",
    }
}

/// A comfort band in a few characters (`fairly–uncomf.`).
fn short_band(band: ComfortBand) -> String {
    if band.from == band.to {
        short_reaction(band.from).to_string()
    } else {
        format!("{}–{}", short_reaction(band.from), short_reaction(band.to))
    }
}

/// A vehicle's wheels off the road and stops struck, tersely: `F off 8ms, R bump+3mm`.
fn short_safety(assessment: &Assessment) -> String {
    let mut parts = Vec::new();
    for wheel in [Wheel::Front, Wheel::Rear] {
        let letter = if wheel == Wheel::Front { "F" } else { "R" };
        let safety = assessment.safety.wheel(wheel);
        if safety.airborne_s > 0.0 {
            parts.push(format!("{letter} off {:.0}ms", safety.airborne_s * 1e3));
        }
        for (stop, limit) in [
            ("bump", &safety.bump_stop),
            ("rebound", &safety.rebound_stop),
        ] {
            if limit.hit() {
                parts.push(format!("{letter} {stop}+{:.0}mm", -limit.margin_m * 1e3));
            }
        }
    }
    parts.join(", ")
}

/// Rows the comparison table needs for `vehicles` vehicles: the border, the header and one
/// row each.
pub fn comparison_height(vehicles: usize) -> u16 {
    vehicles as u16 + 3
}

/// The comparison: one row per vehicle (the selected one first) with the four maxima
/// (compressions in mm), the worst of each column highlighted, the ISO 2631-1 comfort band and
/// every wheel off the road or stop struck; `✗` marks the unsafe ones and the title counts
/// them. Names are shortened only as far as needed to tell them apart.
pub fn render_comparison(
    frame: &mut Frame,
    simulation: &Simulation,
    vehicles: &Vehicles,
    theme: &Theme,
    area: Rect,
) {
    let speed = simulation.selected().map_or(0.0, |(s, _)| s.speed_kmh());
    let room = usize::from(area.width.saturating_sub(2));
    let n = simulation.shown.len();
    let safety: Vec<String> = (0..n)
        .map(|i| {
            simulation
                .assessments
                .get(i)
                .map_or_else(String::new, short_safety)
        })
        .collect();
    let bands: Vec<String> = (0..n)
        .map(|i| {
            simulation
                .assessments
                .get(i)
                .map_or_else(String::new, |a| short_band(a.comfort.band))
        })
        .collect();
    let unsafe_count = safety.iter().filter(|w| !w.is_empty()).count();
    let badge = match unsafe_count {
        0 => "✓ all safe ·".to_string(),
        k => format!("✗ {k} of {n} unsafe ·"),
    };
    let title = format!(
        "{badge} {} km/h · peaks (m/s², deg, mm), discomfort",
        trim_float(speed)
    );
    let title = if title.chars().count() + 4 <= usize::from(area.width) {
        title
    } else {
        format!("{badge} {} km/h", trim_float(speed))
    };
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
    let names: Vec<String> = simulation
        .shown
        .iter()
        .map(|(s, _)| crate::format::printable(&s.vehicle.name).into_owned())
        .collect();
    let band_width = bands
        .iter()
        .map(|b| b.chars().count())
        .max()
        .unwrap_or(0)
        .max(10);
    // The mark, the values and the discomfort take 2 + 20 + 2 + band + 2 columns; the name
    // gets what is left of 12 (at least 4) and the safety notes the rest.
    let name_room = room.saturating_sub(28 + band_width).clamp(4, 12);
    let longest = names.iter().map(|n| n.chars().count()).max().unwrap_or(0);
    let names = short_names(&names, name_room.min(longest.max(3)));
    let name_width = names.iter().map(|n| n.chars().count()).max().unwrap_or(3);
    let safety_room = room.saturating_sub(2 + name_width + 20 + 2 + band_width + 2);
    // The safety column is headed only when it has room for the word (the ✗ marks say it).
    let safety_head = if safety_room >= 6 { "safety" } else { "" };
    let mut lines = vec![Line::styled(
        format!(
            "  {:<name_width$}{:>5}{:>5}{:>5}{:>5}  {:<band_width$}  {safety_head}",
            "", "acc", "ptch", "frnt", "rear", "discomfort"
        ),
        theme.dim,
    )];
    // Selected vehicle first in the table (it is last on the charts, on top).
    let mut order: Vec<usize> = (0..n).collect();
    order.rotate_right(1);
    for &i in &order {
        let (scenario, _) = &simulation.shown[i];
        let mark = if safety[i].is_empty() { ' ' } else { '✗' };
        let mut spans = vec![
            Span::styled(format!("{mark} "), theme.error),
            Span::styled(
                format!("{:<name_width$}", names[i]),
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
            let style = if value == worst[column] && n > 1 {
                theme.worst
            } else {
                Default::default()
            };
            spans.push(Span::styled(text, style));
        }
        spans.push(Span::styled(
            format!("  {:<band_width$}  ", bands[i]),
            theme.dim,
        ));
        let mut note = safety[i].clone();
        if note.chars().count() > safety_room {
            note = note.chars().take(safety_room.saturating_sub(1)).collect();
            note.push('…');
        }
        spans.push(Span::styled(note, theme.error));
        lines.push(Line::from(spans));
    }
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
