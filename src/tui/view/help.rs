//! The `?` overlay: every binding of the key table, grouped by where it applies.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

use crate::tui::keys::{BINDINGS, Scope};
use crate::tui::theme::Theme;
use crate::tui::view::{pane, wrap_words};

const SCOPES: [Scope; 15] = Scope::ALL;

/// Width of the keys column.
fn keys_width() -> usize {
    BINDINGS
        .iter()
        .map(|b| b.keys_label().chars().count())
        .max()
        .unwrap_or(0)
        + 2
}

/// The help text, one line per binding under a heading per scope; descriptions wider than
/// `text_width` continue on indented lines.
pub fn lines(theme: &Theme, text_width: usize) -> Vec<Line<'static>> {
    let width = keys_width();
    let mut lines = Vec::new();
    for scope in SCOPES {
        if !lines.is_empty() {
            lines.push(Line::default());
        }
        lines.push(Line::styled(scope.title(), theme.title));
        for binding in BINDINGS.iter().filter(|b| b.scope == scope) {
            for (i, part) in wrap_words(binding.help, text_width.max(10))
                .into_iter()
                .enumerate()
            {
                let keys = if i == 0 {
                    binding.keys_label()
                } else {
                    String::new()
                };
                lines.push(Line::from(vec![
                    Span::styled(format!("  {keys:<width$}"), theme.key),
                    Span::raw(part),
                ]));
            }
        }
    }
    lines
}

/// Draws the overlay: in two columns when one does not fit and the screen is wide enough,
/// scrolled down by `offset` lines when it still does not fit.
pub fn render(frame: &mut Frame, theme: &Theme, offset: usize) {
    let area = frame.area();
    // One column: descriptions wrapped to what the screen leaves beside the keys.
    let text_room = usize::from(area.width.saturating_sub(8)).saturating_sub(keys_width());
    let single = lines(theme, text_room);
    let line_width = single.iter().map(Line::width).max().unwrap_or(0) as u16;
    let room = area.height.saturating_sub(4);
    // Two columns of at least 50 characters, descriptions wrapped to fit, when one column
    // would need scrolling.
    let column_width = area.width.saturating_sub(7) / 2;
    let columns: Vec<Vec<Line>> = if single.len() as u16 > room && column_width >= 50 {
        let mut left = lines(theme, usize::from(column_width) - keys_width() - 2);
        let right = left.split_off(split_point(&left));
        vec![left, right]
    } else {
        vec![single]
    };
    let line_width = if columns.len() > 1 {
        column_width
    } else {
        line_width
    };
    let rows = columns.iter().map(Vec::len).max().unwrap_or(0);
    let width = (line_width * columns.len() as u16 + 3 * columns.len() as u16 + 1)
        .min(area.width.saturating_sub(2));
    let height = (rows as u16 + 2).min(area.height.saturating_sub(2));
    let overlay: Rect = area.centered(Constraint::Length(width), Constraint::Length(height));
    let visible = usize::from(height.saturating_sub(2));
    let max_offset = rows.saturating_sub(visible);
    let offset = offset.min(max_offset);
    let title = if max_offset > 0 {
        format!(
            "Keys ({}–{} of {}, ↑/↓ scroll)",
            offset + 1,
            (offset + visible).min(rows),
            rows
        )
    } else {
        "Keys".to_string()
    };
    let block = pane(theme, &title, true);
    let inner = block.inner(overlay);
    frame.render_widget(Clear, overlay);
    frame.render_widget(block, overlay);
    let parts = Layout::horizontal(vec![
        Constraint::Ratio(1, columns.len() as u32);
        columns.len()
    ])
    .split(inner);
    for (column, part) in columns.into_iter().zip(parts.iter()) {
        frame.render_widget(Paragraph::new(column).scroll((offset as u16, 0)), *part);
    }
}

/// Where to cut the help in two: the scope heading closest to the middle.
fn split_point(text: &[Line]) -> usize {
    let middle = text.len() / 2;
    (1..text.len())
        .filter(|&i| text[i - 1].width() == 0) // a heading follows a blank line
        .min_by_key(|&i| i.abs_diff(middle))
        .unwrap_or(middle)
}
