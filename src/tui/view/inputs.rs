//! The bump and speed inputs, with the text being typed and the last refusal in place.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::model::road::{Bump, CircularSegment};
use crate::tui::app::{App, EditTarget, Field, Focus};
use crate::tui::view::{is_focused, pane};

/// Rows the pane needs: the fields, the geometry line or the whole error message (wrapped to
/// the pane's width), and the border.
pub fn height(app: &App, width: u16, short: bool) -> u16 {
    let inner = usize::from(width.saturating_sub(2)).max(1);
    let geometry_rows = if short { 0 } else { 1 };
    let message_rows = error(app).map_or(geometry_rows, |m| super::wrap_words(&m, inner).len());
    app.inputs.fields().len() as u16 + 2 + message_rows as u16
}

fn error(app: &App) -> Option<String> {
    app.editor
        .as_ref()
        .and_then(|e| e.error.clone())
        .or_else(|| app.field_error.clone())
}

/// Draws the fields.
pub fn render(frame: &mut Frame, app: &App, area: Rect) {
    let focused = is_focused(app, Focus::Inputs);
    // Labels of the flat-top's inputs are the longest ("plateau length").
    let label_width = app
        .inputs
        .fields()
        .iter()
        .map(|f| f.label().chars().count())
        .max()
        .unwrap_or(0)
        + 1;
    let mut lines: Vec<Line> = app
        .inputs
        .fields()
        .into_iter()
        .map(|field| {
            let selected = app.field == field;
            let editing = app
                .editor
                .as_ref()
                .filter(|e| e.target == EditTarget::Input(field));
            let (value, style) = match editing {
                Some(editor) => (
                    format!("{}▏", crate::report::printable(&editor.text)),
                    app.theme.editing,
                ),
                None => {
                    // A preset's name and a profile's file name come from files.
                    let mut text = crate::report::printable(&app.inputs.text(field)).into_owned();
                    if field == Field::Preset
                        && let Some(speed) = app.preset_design_speed()
                    {
                        text.push_str(&format!(" ({} km/h)", crate::report::trim_float(speed)));
                    }
                    let style = match (selected, focused) {
                        (true, true) => app.theme.selected,
                        (true, false) => app.theme.selected_unfocused,
                        _ => ratatui::style::Style::default(),
                    };
                    (text, style)
                }
            };
            Line::from(vec![
                Span::styled(format!("{:<label_width$}", field.label()), app.theme.dim),
                Span::styled(value, style),
            ])
        })
        .collect();
    match error(app) {
        Some(message) => lines.push(Line::styled(message, app.theme.error)),
        None => lines.push(Line::styled(geometry(&app.inputs.bump), app.theme.dim)),
    }
    // An error may be longer than the pane: wrap it over the remaining rows.
    let paragraph = Paragraph::new(lines)
        .block(pane(app, "Bump and speed", focused))
        .wrap(ratatui::widgets::Wrap { trim: false });
    frame.render_widget(paragraph, area);
}

/// One line on the bump's geometry: radius and angle of a circle, else the steepest slope and
/// the length.
fn geometry(bump: &Bump) -> String {
    match (bump, bump.geometry()) {
        (Bump::Circular { length_m, height_m }, _) => CircularSegment::new(*length_m, *height_m)
            .map(|g| format!("R {:.3} m, α {:.2}°", g.radius_m, g.alpha_deg()))
            .unwrap_or_default(),
        (_, Ok(g)) => format!(
            "{} m long, steepest {}",
            crate::report::trim_float(bump.length_m()),
            g.max_slope_text()
        ),
        (_, Err(_)) => String::new(),
    }
}
