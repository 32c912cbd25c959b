//! The vehicle form: every parameter of the custom vehicle, editable in place.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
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
/// With the non-linear suspension on, the foot also says where its parameters are edited
/// (the vehicle file's `[suspension]` section) and which it will use.
pub fn render(frame: &mut Frame, form: &Form, vehicles: &Vehicles, theme: &Theme, nonlinear: bool) {
    let area = frame.area();
    let width = WIDTH.min(area.width.saturating_sub(2));
    let vehicle = vehicles.selected();
    let label_width = PARAMETERS
        .iter()
        .map(|p| p.label.chars().count())
        .max()
        .unwrap_or(0)
        + 2;
    let lines: Vec<Line> = (0..Form::ROWS)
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
    // The foot: the question of a save, the last refusal (wrapped, so that the allowed range
    // at its end is never cut) or where Ctrl-S saves. It keeps its rows; on a short screen the
    // parameters scroll above it, the selected one in view.
    let inner_width = usize::from(width.saturating_sub(2));
    let error = form.editor.as_ref().and_then(|e| e.error.clone());
    let foot: Vec<Line> = match (error, &form.prompt) {
        (_, Some(prompt)) => prompt_lines(theme, prompt, inner_width),
        (Some(message), None) => wrap_words(&message, inner_width)
            .into_iter()
            .map(|l| Line::styled(l, theme.error))
            .collect(),
        (None, None) => {
            let text = match &vehicles.dir {
                Some(dir) => format!("Ctrl-S saves to {}", dir.display()),
                None => "no vehicles directory: start with --vehicles-dir DIR to save".to_string(),
            };
            let text = if nonlinear {
                format!(
                    "{} · {text}",
                    crate::tui::app::suspension::form_note(vehicle)
                )
            } else {
                text
            };
            wrap_words(&text, inner_width)
                .into_iter()
                .map(|l| Line::styled(l, theme.dim))
                .collect()
        }
    };
    let wanted = lines.len() as u16 + 1 + foot.len() as u16 + 2;
    let height = wanted.min(area.height.saturating_sub(2));
    let overlay: Rect = area.centered(Constraint::Length(width), Constraint::Length(height));
    frame.render_widget(Clear, overlay);
    let title = format!("Vehicle {} (custom copy)", printable(&vehicle.name));
    let block = pane(theme, &title, true);
    let inner = block.inner(overlay);
    frame.render_widget(block, overlay);
    let foot_rows = (foot.len() as u16).min(inner.height.saturating_sub(1));
    let [rows_area, _, foot_area] = Layout::vertical([
        Constraint::Min(1),
        Constraint::Length(u16::from(wanted <= height)),
        Constraint::Length(foot_rows),
    ])
    .areas(inner);
    let visible = usize::from(rows_area.height.max(1));
    let scroll = form.row.saturating_sub(visible - 1) as u16;
    frame.render_widget(Paragraph::new(lines).scroll((scroll, 0)), rows_area);
    frame.render_widget(Paragraph::new(foot), foot_area);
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
