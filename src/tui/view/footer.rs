//! The status line (simulator state, messages) and the key hints, which come from the key
//! table like the help overlay does.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::tui::app::{App, Status, Tab};
use crate::tui::keys;

/// Draws the status line.
pub fn render_status(frame: &mut Frame, app: &App, area: Rect) {
    let mut spans = match (&app.status, app.progress) {
        (Status::Computing, Some((done, total))) => {
            let percent = (done * 100).checked_div(total).unwrap_or(0);
            vec![Span::styled(
                format!(" computing… {percent} % ({done} of {total})"),
                app.theme.dim,
            )]
        }
        (Status::Computing, None) => match app.overdue {
            Some(after) => vec![Span::styled(
                format!(
                    " still computing after {} s (changing an input abandons it)",
                    crate::tui::app::seconds(after)
                ),
                app.theme.dim,
            )],
            None => vec![Span::styled(" computing…", app.theme.dim)],
        },
        (Status::Done { elapsed }, _) => {
            let samples: usize = app.shown.iter().map(|(_, r)| r.len()).sum();
            let step_ms = app
                .shown_selected()
                .map_or(0.0, |(_, r)| r.time_step_s * 1e3);
            vec![Span::raw(format!(
                " done in {:.1} ms · {samples} samples, step {} ms",
                elapsed.as_secs_f64() * 1e3,
                crate::format::trim_float(step_ms)
            ))]
        }
        (Status::Failed(message), _) => vec![Span::styled(
            format!(" {}", crate::format::printable(message)),
            app.theme.error,
        )],
    };
    if let Some(notice) = &app.notice {
        let style = if notice.is_error {
            app.theme.error
        } else {
            app.theme.dim
        };
        spans.push(Span::raw(" · "));
        spans.push(Span::styled(
            crate::format::printable(&notice.text).into_owned(),
            style,
        ));
    }
    // The tabs, right-aligned, with the number that shows each: full names, else their first
    // letters, else the numbers alone.
    let left_width: usize = spans.iter().map(|s| s.content.chars().count()).sum();
    let width = usize::from(area.width);
    for letters in [usize::MAX, 5, 0] {
        let mut tabs = Vec::new();
        for (i, tab) in Tab::ALL.iter().enumerate() {
            let style = if *tab == app.tab {
                app.theme.selected
            } else {
                app.theme.dim
            };
            let name: String = tab.title().chars().take(letters).collect();
            tabs.push(Span::styled(
                format!("{} {name}", i + 1).trim_end().to_string(),
                style,
            ));
            tabs.push(Span::raw(" "));
        }
        let tabs_width: usize = tabs.iter().map(|s| s.content.chars().count()).sum();
        if left_width + tabs_width < width {
            spans.push(Span::raw(" ".repeat(width - left_width - tabs_width)));
            spans.extend(tabs);
            break;
        }
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// Draws the hints for the keys that work now, as many as fit.
pub fn render_keys(frame: &mut Frame, app: &App, area: Rect) {
    let mut spans = vec![Span::raw(" ")];
    let mut used = 1;
    for (keys, hint) in keys::hints(&app.scopes()) {
        let width = keys.chars().count() + hint.chars().count() + 3;
        if used + width > usize::from(area.width) {
            break;
        }
        used += width;
        spans.push(Span::styled(keys, app.theme.key));
        spans.push(Span::raw(format!(" {hint}  ")));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}
