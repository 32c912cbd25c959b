//! The bump and speed inputs, with the text being typed and the last refusal in place.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::model::road::{Bump, CircularSegment};
use crate::tui::app::{Field, InputsPane};
use crate::tui::theme::Theme;
use crate::tui::view::pane;

/// Rows the pane needs: the fields, the geometry line or the whole error message (wrapped to
/// the pane's width), and the border.
pub fn height(inputs: &InputsPane, width: u16, short: bool) -> u16 {
    let inner = usize::from(width.saturating_sub(2)).max(1);
    let geometry_rows = if short { 0 } else { 1 };
    let message_rows = inputs
        .message()
        .map_or(geometry_rows, |m| super::wrap_words(&m, inner).len());
    inputs.values.fields().len() as u16 + 2 + message_rows as u16
}

/// Draws the fields; with the full vehicle, `model` (its layout across the road) takes the
/// place of the geometry line.
pub fn render(
    frame: &mut Frame,
    inputs: &InputsPane,
    model: Option<String>,
    theme: &Theme,
    focused: bool,
    area: Rect,
) {
    // Labels of the flat-top's inputs are the longest ("plateau length").
    let label_width = inputs
        .values
        .fields()
        .iter()
        .map(|f| f.label().chars().count())
        .max()
        .unwrap_or(0)
        + 1;
    // Each value gets the row's width after its label: a value that would wrap (a preset's
    // long name with its design speed) gives up the speed, then is shortened with `…`, so that
    // no row pushes the ones below it off the pane.
    let inner = usize::from(area.width.saturating_sub(2));
    let mut lines: Vec<Line> = inputs
        .values
        .fields()
        .into_iter()
        .map(|field| {
            let selected = inputs.field == field;
            // A value that would not fit after the aligned labels takes this row's padding.
            let full = inputs.shown(field).chars().count();
            let label_width = if full + label_width > inner {
                field.label().chars().count() + 1
            } else {
                label_width
            };
            let value_room = inner.saturating_sub(label_width);
            let editing = inputs.editor.as_ref().filter(|_| selected);
            let value = match editing {
                Some(editor) => super::editor_spans(editor, theme),
                None => {
                    // A preset's name and a profile's file name come from files.
                    let mut text = crate::format::printable(&inputs.shown(field)).into_owned();
                    if field == Field::Preset
                        && let Some(speed) = inputs.preset_design_speed()
                    {
                        let with_speed = format!("{text} ({})", inputs.units.speed(speed));
                        if with_speed.chars().count() <= value_room {
                            text = with_speed;
                        }
                    }
                    // A choice's first word says it (`point contact` → `point`).
                    if text.chars().count() > value_room
                        && matches!(field, Field::Enveloping | Field::Contact)
                    {
                        text = text
                            .split_whitespace()
                            .next()
                            .unwrap_or_default()
                            .to_string();
                    }
                    if text.chars().count() > value_room && value_room > 1 {
                        text = text.chars().take(value_room - 1).collect();
                        text.push('…');
                    }
                    let style = match (selected, focused) {
                        (true, true) => theme.selected,
                        (true, false) => theme.selected_unfocused,
                        _ => ratatui::style::Style::default(),
                    };
                    vec![Span::styled(text, style)]
                }
            };
            let mut spans = vec![Span::styled(
                format!("{:<label_width$}", field.label()),
                theme.dim,
            )];
            spans.extend(value);
            Line::from(spans)
        })
        .collect();
    match inputs.message() {
        Some(message) => lines.push(Line::styled(message, theme.error)),
        None => lines.push(Line::styled(
            model.unwrap_or_else(|| geometry(&inputs.values.bump, inputs.units)),
            theme.dim,
        )),
    }
    // An error may be longer than the pane: wrap it over the remaining rows.
    let paragraph = Paragraph::new(lines)
        .block(pane(theme, "Bump and speed", focused))
        .wrap(ratatui::widgets::Wrap { trim: false });
    frame.render_widget(paragraph, area);
}

/// One line on the bump's geometry: radius and angle of a circle, else the steepest slope and
/// the length.
fn geometry(bump: &Bump, units: crate::config::Units) -> String {
    use crate::config::Units;
    match (bump, bump.geometry()) {
        (Bump::Circular { length_m, height_m }, _) => CircularSegment::new(*length_m, *height_m)
            .map(|g| match units {
                Units::Metric => format!("R {:.3} m, α {:.2}°", g.radius_m, g.alpha_deg()),
                Units::Imperial => format!(
                    "R {}, α {:.2}°",
                    units.length(g.radius_m, false),
                    g.alpha_deg()
                ),
            })
            .unwrap_or_default(),
        (_, Ok(g)) => format!(
            "{} long, steepest {}",
            units.length(bump.length_m(), false),
            g.max_slope_text()
        ),
        (_, Err(_)) => String::new(),
    }
}
