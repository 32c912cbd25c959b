//! The design view: one metric of the selected vehicle's runs over a grid of two bump
//! dimensions, drawn as shaded cells (the shade is a character, so that it reads in ASCII and
//! without colour), each cell marked when it is a feasible design of the design search for the
//! fleet (`✓`, the recommended one `★`), when a wheel leaves the road (`×`) or a stop is struck
//! (`!`); the cursor's cell is bracketed and its numbers are written under the map.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::format::trim_float;
use crate::model::studies::design::{Criterion, DesignOutcome, DesignResult};
use crate::model::studies::map::{Map, MapCell, MapMetric};
use crate::tui::app::design::{Grid, dimension_name, length_text};
use crate::tui::app::{Design, Studies};
use crate::tui::theme::Theme;
use crate::tui::view::{pane, wrap_words};
use crate::tui::worker::{Analysis, AnalysisResult};

/// Width of the row labels (the heights) left of the map.
const LABEL_WIDTH: usize = 9;

/// The glyphs of one mode: four shades from low to high, then the marks.
struct Glyphs {
    shades: [char; 4],
    empty: char,
    feasible: char,
    recommended: char,
    airborne: char,
    stop: char,
}

const UNICODE: Glyphs = Glyphs {
    shades: ['░', '▒', '▓', '█'],
    empty: '·',
    feasible: '✓',
    recommended: '★',
    airborne: '×',
    stop: '!',
};

const ASCII: Glyphs = Glyphs {
    shades: ['.', ':', '%', '#'],
    empty: ' ',
    feasible: '+',
    recommended: '*',
    airborne: 'x',
    stop: '!',
};

/// A value to three significant digits, as the readout and legend write it.
fn sig(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return trim_float(value);
    }
    let digits = 2 - value.abs().log10().floor() as i32;
    let scale = 10f64.powi(digits.max(0));
    trim_float((value * scale).round() / scale)
}

/// The metric's value as the readout writes it, with its unit (compressions in mm).
fn metric_text(metric: MapMetric, cell: &MapCell) -> String {
    let v = metric.of(cell);
    match metric {
        MapMetric::Acceleration | MapMetric::Mtvv => format!("{} m/s²", sig(v)),
        MapMetric::Pitch => format!("{}°", sig(v)),
        MapMetric::FrontCompression | MapMetric::RearCompression => {
            format!("{} mm", sig(v * 1e3))
        }
        MapMetric::Band => format!("{} ({})", trim_float(v), cell.band.to.label()),
        MapMetric::MinLoadRatio => format!("{} × static", sig(v)),
        MapMetric::Airborne => format!("{} s", sig(v)),
    }
}

/// The level (0–3) of a value within the map's range.
fn level(value: f64, (lo, hi): (f64, f64)) -> usize {
    if hi <= lo {
        return 0;
    }
    (((value - lo) / (hi - lo) * 4.0).floor() as usize).min(3)
}

/// The colour of a level, low to high (none without colour).
fn level_style(theme: &Theme, level: usize) -> Style {
    if theme.signals[0] == Style::default() {
        return Style::default();
    }
    Style::new().fg([Color::Green, Color::Yellow, Color::LightRed, Color::Red][level])
}

/// Draws the design view.
pub fn render(
    frame: &mut Frame,
    design: &Design,
    studies: &Studies,
    speed_kmh: f64,
    theme: &Theme,
    focused: bool,
    area: Rect,
) {
    let title = format!("Design: {}", design.metric.label());
    let title = if title.chars().count() + 4 <= usize::from(area.width) {
        title
    } else {
        format!("Design: {}", design.metric.name())
    };
    let block = pane(theme, &title, focused);
    let inner = block.inner(area);
    let width = usize::from(inner.width);
    let Some(grid) = &design.grid else {
        let text = "A measured profile has no dimensions to design: choose a circular, parabolic, cosine or flat-top bump.";
        let lines: Vec<Line> = wrap_words(text, width)
            .into_iter()
            .map(|l| Line::styled(l, theme.dim))
            .collect();
        frame.render_widget(Paragraph::new(lines).block(block), area);
        return;
    };
    let (x_axis, y_axis) = grid.axes();
    let shown = match &studies.shown {
        Some((Analysis::Design { x, y, request, .. }, AnalysisResult::Design(map, outcome)))
            if *x == x_axis && *y == y_axis =>
        {
            Some((map.as_ref(), outcome.as_ref(), request))
        }
        _ => None,
    };
    let ranges = format!(
        "{} {} ↑ × {} {} → ({}×{}), {} km/h",
        dimension_name(grid.y_key()),
        span_text(grid.y.min, grid.y.max),
        dimension_name(grid.x_key()),
        span_text(grid.x.min, grid.x.max),
        grid.y.steps,
        grid.x.steps,
        trim_float(speed_kmh),
    );
    let Some((map, outcome, request)) = shown else {
        let mut lines = vec![Line::styled(ranges, theme.dim), Line::default()];
        lines.push(Line::styled(
            "computing the map and the design search… (progress in the status line)",
            theme.dim,
        ));
        frame.render_widget(
            Paragraph::new(
                lines
                    .into_iter()
                    .flat_map(|l| {
                        wrap_words(&l.to_string(), width)
                            .into_iter()
                            .map(|t| Line::styled(t, theme.dim))
                    })
                    .collect::<Vec<_>>(),
            )
            .block(block),
            area,
        );
        return;
    };
    let speeds = (
        request.criteria.design_speed_kmh,
        request.criteria.legal_speed_kmh,
        request.criteria.legal_reaction,
    );
    let lines = map_lines(design, grid, (map, outcome, speeds), &ranges, theme, inner);
    frame.render_widget(Paragraph::new(lines).block(block), area);
}

/// A range of lengths with the unit written once where both ends share it: `3–12 cm`,
/// `2–8 m`, `50 cm–2 m`.
fn span_text(min: f64, max: f64) -> String {
    let (lo, hi) = (length_text(min), length_text(max));
    match (lo.rsplit_once(' '), hi.rsplit_once(' ')) {
        (Some((a, ua)), Some((b, ub))) if ua == ub => format!("{a}–{b} {ua}"),
        _ => format!("{lo}–{hi}"),
    }
}

/// Each design of the search by its cell.
pub(crate) fn designs_by_cell<'a>(
    map: &Map,
    outcome: &'a DesignOutcome,
) -> Vec<Vec<Option<&'a DesignResult>>> {
    let mut cells = vec![vec![None; map.x.values.len()]; map.y.values.len()];
    for design in &outcome.designs {
        let [x, y] = design.values[..] else { continue };
        if let (Some(i), Some(j)) = (
            map.x.values.iter().position(|v| *v == x),
            map.y.values.iter().position(|v| *v == y),
        ) {
            cells[j][i] = Some(design);
        }
    }
    cells
}

fn map_lines<'a>(
    design: &Design,
    grid: &Grid,
    (map, outcome, (design_kmh, legal_kmh, punish)): (
        &Map,
        &DesignOutcome,
        (f64, f64, Option<crate::model::comfort::ComfortReaction>),
    ),
    ranges: &str,
    theme: &Theme,
    inner: Rect,
) -> Vec<Line<'a>> {
    let glyphs = if theme.ascii { &ASCII } else { &UNICODE };
    let width = usize::from(inner.width);
    let columns = map.x.values.len();
    let cell_width = (width.saturating_sub(LABEL_WIDTH) / columns.max(1)).clamp(1, 6);
    let metric = design.metric;
    let range = map.range(metric).unwrap_or((0.0, 0.0));
    let designs = designs_by_cell(map, outcome);
    let recommended = outcome.recommendation().map(|d| d.values.clone());
    let feasible = outcome.designs.iter().filter(|d| d.feasible).count();
    let fleet: Vec<&str> = outcome
        .designs
        .first()
        .map(|d| d.vehicles.iter().map(|v| v.vehicle.as_str()).collect())
        .unwrap_or_default();
    let mut head = vec![Line::styled(ranges.to_string(), theme.dim)];
    let mut fleet_line = format!(
        "{} of {} feasible for {} at {}/{} km/h",
        feasible,
        outcome.designs.len(),
        crate::format::printable(&fleet.join(", ")),
        trim_float(design_kmh),
        trim_float(legal_kmh),
    );
    // How the legal speed must punish: on the same line when it fits, else on its own.
    let punishment = match punish {
        Some(r) => format!("punished from {}", r.label()),
        None => "punished from a peak of 0.5 g".to_string(),
    };
    let own_line = fleet_line.chars().count() + punishment.chars().count() + 3 > width;
    if !own_line {
        fleet_line = format!("{fleet_line} · {punishment}");
    }
    let style = if feasible == 0 {
        theme.error
    } else {
        theme.dim
    };
    head.push(Line::styled(fleet_line, style));
    if own_line {
        head.push(Line::styled(
            format!("at {} km/h {punishment} (u, < >)", trim_float(legal_kmh)),
            theme.dim,
        ));
    }
    // The grid, the highest bump on top; each cell two rows high when the pane has the room
    // (the marks and the row's label on the first).
    let rows = map.y.values.len();
    let tall = usize::from(inner.height) >= 2 * rows + 8;
    let mut body = Vec::new();
    for j in (0..rows).rev() {
        for second in [false, true] {
            if second && !tall {
                continue;
            }
            let label = if second {
                " ".repeat(LABEL_WIDTH)
            } else {
                format!("{:>w$} ", length_text(map.y.values[j]), w = LABEL_WIDTH - 1)
            };
            let mut spans = vec![Span::styled(label, theme.dim)];
            for (i, &cell) in map.cells[j].iter().enumerate() {
                let at_cursor = design.cursor == (i, j);
                let (shade, style) = match cell {
                    None => (glyphs.empty, theme.dim),
                    Some(c) => {
                        let l = level(metric.of(&c), range);
                        (glyphs.shades[l], level_style(theme, l))
                    }
                };
                let mark = match (cell, designs[j][i]) {
                    _ if second => None,
                    (_, Some(d)) if recommended.as_deref() == Some(&d.values[..]) => {
                        Some(glyphs.recommended)
                    }
                    (_, Some(d)) if d.feasible => Some(glyphs.feasible),
                    (Some(c), _) if c.airborne_s > 0.0 => Some(glyphs.airborne),
                    (Some(c), _) if c.stop_struck => Some(glyphs.stop),
                    _ => None,
                };
                let mut chars = vec![shade; cell_width];
                if let Some(mark) = mark {
                    chars[(cell_width - 1) / 2] = mark;
                }
                if at_cursor && cell_width >= 3 {
                    chars[0] = '[';
                    chars[cell_width - 1] = ']';
                }
                let text: String = chars.into_iter().collect();
                let style = if at_cursor {
                    style.add_modifier(Modifier::REVERSED | Modifier::BOLD)
                } else if mark.is_some() {
                    style.add_modifier(Modifier::BOLD)
                } else {
                    style
                };
                spans.push(Span::styled(text, style));
            }
            body.push(Line::from(spans));
        }
    }
    // The horizontal axis: its first and last values and its name.
    let grid_width = cell_width * columns;
    let first = length_text(map.x.values[0]);
    let last = length_text(*map.x.values.last().unwrap_or(&0.0));
    let name = format!("{} →", dimension_name(grid.x_key()));
    let gap = grid_width.saturating_sub(first.chars().count() + last.chars().count());
    let name_room = gap.saturating_sub(2);
    let name: String = name.chars().take(name_room).collect();
    let left_pad = (gap - name.chars().count()) / 2;
    let right_pad = gap - name.chars().count() - left_pad;
    body.push(Line::styled(
        format!(
            "{}{first}{}{name}{}{last}",
            " ".repeat(LABEL_WIDTH),
            " ".repeat(left_pad),
            " ".repeat(right_pad)
        ),
        theme.dim,
    ));
    // The legend: the shades' bounds, then the marks.
    let (lo, hi) = range;
    let bound = |k: usize| sig(lo + (hi - lo) * k as f64 / 4.0);
    let mut shades = vec![Span::styled(format!("{} ", bound(0)), theme.dim)];
    for (k, shade) in glyphs.shades.iter().enumerate() {
        shades.push(Span::styled(
            shade.to_string().repeat(2),
            level_style(theme, k),
        ));
        shades.push(Span::styled(format!(" {} ", bound(k + 1)), theme.dim));
    }
    shades.push(Span::styled(metric_unit(metric), theme.dim));
    let marks = format!(
        "{} feasible  {} best  {} wheel off  {} stop struck",
        glyphs.feasible, glyphs.recommended, glyphs.airborne, glyphs.stop
    );
    let mut foot = vec![Line::from(shades)];
    foot.extend(
        wrap_words(&marks, width)
            .into_iter()
            .map(|l| Line::styled(l, theme.dim)),
    );
    // The cursor's numbers.
    let readout: Vec<Line> = wrap_words(
        &readout(design, grid, map, designs[design.cursor.1][design.cursor.0]),
        width,
    )
    .into_iter()
    .map(Line::raw)
    .collect();
    // The map and its axis always; the other rows as the height allows, in this order of
    // priority: the cursor's first line, the shades, the ranges, the marks, the fleet, the
    // rest of the readout. They are drawn header, map, legend, readout.
    let mut room = usize::from(inner.height).saturating_sub(body.len());
    let mut take = |wanted: usize| {
        let n = wanted.min(room);
        room -= n;
        n
    };
    let readout_first = take(readout.len().min(1));
    let shades_n = take(foot.len().min(1));
    let head_first = take(head.len().min(1));
    let marks_n = take(foot.len().saturating_sub(1));
    let head_rest = take(head.len().saturating_sub(1));
    let readout_rest = take(readout.len().saturating_sub(1));
    let mut lines: Vec<Line> = Vec::new();
    lines.extend(head.into_iter().take(head_first + head_rest));
    lines.extend(body);
    lines.extend(foot.into_iter().take(shades_n + marks_n));
    lines.extend(readout.into_iter().take(readout_first + readout_rest));
    lines
}

/// The unit of the legend's bounds.
fn metric_unit(metric: MapMetric) -> String {
    match metric {
        MapMetric::Acceleration | MapMetric::Mtvv => "m/s²".into(),
        MapMetric::Pitch => "deg".into(),
        MapMetric::FrontCompression | MapMetric::RearCompression => "m".into(),
        MapMetric::Band => "(0 not uncomfortable … 5 extremely)".into(),
        MapMetric::MinLoadRatio => "× static load".into(),
        MapMetric::Airborne => "s off the road".into(),
    }
}

/// What the cell under the cursor holds: its dimensions, the metric, its safety, and whether
/// it is a feasible design or which criteria it fails and for whom.
fn readout(design: &Design, grid: &Grid, map: &Map, result: Option<&DesignResult>) -> String {
    let (i, j) = design.cursor;
    let mut text = format!("[ ] {}: ", grid.short(design.cursor));
    let Some(cell) = map.cells.get(j).and_then(|r| r.get(i)).copied().flatten() else {
        text.push_str("not a bump of this shape (higher than half its length)");
        return text;
    };
    text.push_str(&metric_text(design.metric, &cell));
    if design.metric != MapMetric::Acceleration {
        text.push_str(&format!(
            ", peak {}",
            metric_text(MapMetric::Acceleration, &cell)
        ));
    }
    if cell.airborne_s > 0.0 {
        text.push_str(&format!(
            ", a wheel off the road {} s",
            sig(cell.airborne_s)
        ));
    }
    if cell.stop_struck {
        text.push_str(", a stop struck");
    }
    match result {
        Some(d) if d.feasible => text.push_str(&format!(
            "; feasible, smallest margin {} %",
            trim_float((d.margins.smallest() * 100.0).round())
        )),
        Some(d) => {
            let mut fails: Vec<String> = Vec::new();
            for criterion in Criterion::ALL {
                // The speed a wheel first leaves the road or a stop is first struck at, so
                // that a fail below the current speed is not read as one at it.
                let who: Vec<String> = d
                    .vehicles
                    .iter()
                    .filter(|v| v.fails.contains(&criterion))
                    .map(|v| {
                        let from = match criterion {
                            Criterion::WheelsOnRoad => v.lift_off_from_kmh,
                            Criterion::WithinTravel => v.stop_strike_from_kmh,
                            _ => None,
                        };
                        match from {
                            Some(kmh) => format!("{} from {} km/h", v.vehicle, trim_float(kmh)),
                            None => v.vehicle.clone(),
                        }
                    })
                    .collect();
                if !who.is_empty() {
                    fails.push(format!("{} ({})", criterion.describe(), who.join(", ")));
                }
            }
            text.push_str(&format!("; fails: {}", fails.join("; ")));
        }
        None => {}
    }
    crate::format::printable(&text).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_written_to_three_significant_digits() {
        assert_eq!(sig(4.56789), "4.57");
        assert_eq!(sig(0.012345), "0.0123");
        assert_eq!(sig(123.45), "123");
        assert_eq!(sig(0.0), "0");
    }

    #[test]
    fn levels_split_the_range_in_four() {
        assert_eq!(level(0.0, (0.0, 4.0)), 0);
        assert_eq!(level(1.5, (0.0, 4.0)), 1);
        assert_eq!(level(3.9, (0.0, 4.0)), 3);
        assert_eq!(level(4.0, (0.0, 4.0)), 3);
        assert_eq!(level(2.0, (2.0, 2.0)), 0);
    }
}
