//! The question before quitting with unsaved edits: what would be lost, and the keys that
//! answer (from the key table, like the footer).

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

use crate::tui::app::QuitPrompt;
use crate::tui::keys;
use crate::tui::theme::Theme;
use crate::tui::view::{pane, wrap_words};

/// Width of the box, borders included (less on a narrow screen).
const WIDTH: u16 = 56;

/// Draws the prompt in the middle of the screen, over everything.
pub fn render(frame: &mut Frame, prompt: &QuitPrompt, theme: &Theme) {
    let area = frame.area();
    let width = WIDTH.min(area.width.saturating_sub(2));
    let inner = usize::from(width.saturating_sub(2)).max(10);
    let mut lines: Vec<Line> = Vec::new();
    for item in &prompt.unsaved {
        for (i, part) in wrap_words(item, inner - 2).into_iter().enumerate() {
            let bullet = if i == 0 { "- " } else { "  " };
            lines.push(Line::styled(format!("{bullet}{part}"), theme.error));
        }
    }
    lines.push(Line::default());
    // One answer per line, so that none is cut on a narrow screen.
    for (keys, hint) in keys::hints(&[prompt.scope()]) {
        lines.push(Line::from(vec![
            Span::styled(keys, theme.key),
            Span::raw(format!(" {hint}")),
        ]));
    }
    let height = (lines.len() as u16 + 2).min(area.height);
    let overlay: Rect = area.centered(Constraint::Length(width), Constraint::Length(height));
    frame.render_widget(Clear, overlay);
    frame.render_widget(
        Paragraph::new(lines).block(pane(theme, prompt.title(), true)),
        overlay,
    );
}
