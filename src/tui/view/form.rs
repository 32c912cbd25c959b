//! The vehicle form: every parameter of the custom vehicle, editable in place.

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

use crate::format::printable;
use crate::model::vehicle::PARAMETERS;
use crate::tui::app::form::{file_name, row_text};
use crate::tui::app::{Form, OverwritePrompt, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::{pane, wrap_words};

/// Width of the form, borders included.
const WIDTH: u16 = 66;

/// Draws the form over the main screen; a save that would replace a file asks at its foot.
pub fn render(frame: &mut Frame, form: &Form, vehicles: &Vehicles, theme: &Theme) {
    let area = frame.area();
    let width = WIDTH.min(area.width.saturating_sub(2));
    let vehicle = vehicles.selected();
    let label_width = PARAMETERS
        .iter()
        .map(|p| p.label.chars().count())
        .max()
        .unwrap_or(0)
        + 2;
    let mut lines: Vec<Line> = (0..Form::ROWS)
        .map(|row| {
            let (label, unit) = match row {
                0 => ("name", ""),
                1 => ("description", ""),
                _ => {
                    let p = &PARAMETERS[row - Form::TEXT_ROWS];
                    (p.label, p.unit)
                }
            };
            let editing = form.editor.as_ref().filter(|_| row == form.row);
            let value = match editing {
                Some(editor) => super::editor_spans(editor, theme),
                None if row == form.row => vec![Span::styled(
                    printable(&row_text(vehicle, row)).into_owned(),
                    theme.selected,
                )],
                None => vec![Span::styled(
                    printable(&row_text(vehicle, row)).into_owned(),
                    ratatui::style::Style::default(),
                )],
            };
            let mut spans = vec![Span::styled(format!("{label:<label_width$}"), theme.dim)];
            spans.extend(value);
            spans.push(Span::styled(
                if unit.is_empty() {
                    String::new()
                } else {
                    format!(" {unit}")
                },
                theme.dim,
            ));
            Line::from(spans)
        })
        .collect();
    lines.push(Line::default());
    let error = form.editor.as_ref().and_then(|e| e.error.clone());
    match (error, &form.prompt) {
        (_, Some(prompt)) => {
            lines.extend(prompt_lines(
                theme,
                prompt,
                usize::from(width.saturating_sub(2)),
            ));
        }
        (Some(message), None) => lines.push(Line::styled(message, theme.error)),
        (None, None) => {
            let text = match &vehicles.dir {
                Some(dir) => format!("Ctrl-S saves to {}", dir.display()),
                None => "no vehicles directory: start with --vehicles-dir DIR to save".to_string(),
            };
            lines.push(Line::styled(text, theme.dim));
        }
    }
    let height = (lines.len() as u16 + 2).min(area.height.saturating_sub(2));
    // On a short screen the question must not be cut off: show the foot of the form.
    let scroll = if form.prompt.is_some() {
        (lines.len() as u16 + 2).saturating_sub(height)
    } else {
        0
    };
    let overlay: Rect = area.centered(Constraint::Length(width), Constraint::Length(height));
    frame.render_widget(Clear, overlay);
    let title = format!("Vehicle {} (custom copy)", printable(&vehicle.name));
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(ratatui::widgets::Wrap { trim: false })
            .scroll((scroll, 0))
            .block(pane(theme, &title, true)),
        overlay,
    );
}

/// The question of a save that would replace a file: which file, and the keys that answer it,
/// wrapped to the form's inner width so that every row is counted in its height.
fn prompt_lines(theme: &Theme, prompt: &OverwritePrompt, width: usize) -> Vec<Line<'static>> {
    let question = format!(
        "{} exists in the vehicles directory: replace it?",
        printable(&file_name(&prompt.path))
    );
    let answers = match &prompt.alternative {
        Some((_, file)) => format!("o overwrite · r save as {} · Esc cancel", printable(file)),
        None => "o overwrite · Esc cancel".to_string(),
    };
    let mut lines: Vec<Line<'static>> = wrap_words(&question, width)
        .into_iter()
        .map(|l| Line::styled(l, theme.error))
        .collect();
    lines.extend(
        wrap_words(&answers, width)
            .into_iter()
            .map(|l| Line::styled(l, theme.key)),
    );
    lines
}
