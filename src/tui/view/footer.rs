//! The status line (simulator state, messages) and the key hints, which come from the key
//! table like the help overlay does.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::tui::app::{Notice, Simulation, Status, Tab, WorkerSync, seconds};
use crate::tui::keys::{self, Scope};
use crate::tui::theme::Theme;

/// What the status line reports: the worker, the responses on screen, the notice and the tab.
pub struct StatusLine<'a> {
    /// The requests sent to the worker and its status.
    pub sync: &'a WorkerSync,
    /// The responses on screen.
    pub simulation: &'a Simulation,
    /// A message for the status line.
    pub notice: Option<&'a Notice>,
    /// The tab shown.
    pub tab: Tab,
}

/// Draws the status line.
pub fn render_status(frame: &mut Frame, line: &StatusLine, theme: &Theme, area: Rect) {
    let sync = line.sync;
    let mut spans = match (&sync.status, sync.progress) {
        (Status::Computing, Some((done, total))) => {
            let percent = (done * 100).checked_div(total).unwrap_or(0);
            vec![Span::styled(
                format!(" computing… {percent} % ({done} of {total})"),
                theme.dim,
            )]
        }
        (Status::Computing, None) => match sync.overdue {
            Some(after) => vec![Span::styled(
                format!(
                    " still computing after {} s (changing an input abandons it)",
                    seconds(after)
                ),
                theme.dim,
            )],
            None => vec![Span::styled(" computing…", theme.dim)],
        },
        (Status::Done { elapsed }, _) => {
            let samples: usize = line.simulation.shown.iter().map(|(_, r)| r.len()).sum();
            let step_ms = line
                .simulation
                .selected()
                .map_or(0.0, |(_, r)| r.time_step_s * 1e3);
            vec![Span::raw(format!(
                " done in {:.1} ms · {samples} samples, step {} ms",
                elapsed.as_secs_f64() * 1e3,
                crate::format::trim_float(step_ms)
            ))]
        }
        (Status::Failed(message), _) => vec![Span::styled(
            format!(" {}", crate::format::printable(message)),
            theme.error,
        )],
    };
    if let Some(notice) = line.notice {
        let style = if notice.is_error {
            theme.error
        } else {
            theme.dim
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
            let style = if *tab == line.tab {
                theme.selected
            } else {
                theme.dim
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
pub fn render_keys(frame: &mut Frame, scopes: &[Scope], theme: &Theme, area: Rect) {
    let mut spans = vec![Span::raw(" ")];
    let mut used = 1;
    for (keys, hint) in keys::hints(scopes) {
        let width = keys.chars().count() + hint.chars().count() + 3;
        if used + width > usize::from(area.width) {
            break;
        }
        used += width;
        spans.push(Span::styled(keys, theme.key));
        spans.push(Span::raw(format!(" {hint}  ")));
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}
