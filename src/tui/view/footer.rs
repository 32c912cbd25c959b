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
    let width = usize::from(area.width);
    let mut spans = status_spans(line, theme, width);
    let left_width: usize = spans.iter().map(|s| s.content.chars().count()).sum();
    if let Some((letters, tabs_width)) = tabs_fit(left_width, width) {
        spans.push(Span::raw(" ".repeat(width - left_width - tabs_width)));
        for (i, tab) in Tab::ALL.iter().enumerate() {
            let style = if *tab == line.tab {
                theme.selected
            } else {
                theme.dim
            };
            spans.push(Span::styled(tab_label(i, *tab, letters), style));
            spans.push(Span::raw(" "));
        }
    }
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// The tab whose name is at `column` of the status line (0 at its left end), for a click.
pub fn tab_at(line: &StatusLine, theme: &Theme, width: u16, column: u16) -> Option<Tab> {
    let width = usize::from(width);
    let left_width: usize = status_spans(line, theme, width)
        .iter()
        .map(|s| s.content.chars().count())
        .sum();
    let (letters, tabs_width) = tabs_fit(left_width, width)?;
    let mut start = width - tabs_width;
    for (i, tab) in Tab::ALL.iter().enumerate() {
        let end = start + tab_label(i, *tab, letters).chars().count();
        if (start..end).contains(&usize::from(column)) {
            return Some(*tab);
        }
        start = end + 1;
    }
    None
}

/// A tab as the status line names it: its key and as many letters of its name as fit.
fn tab_label(index: usize, tab: Tab, letters: usize) -> String {
    let name: String = tab.title().chars().take(letters).collect();
    format!("{} {name}", index + 1).trim_end().to_string()
}

/// The tabs, right-aligned, with the number that shows each: full names, else their first
/// letters, else the numbers alone; `(letters, width)` of the first that fits beside the
/// status text, `None` when none does.
fn tabs_fit(left_width: usize, width: usize) -> Option<(usize, usize)> {
    [usize::MAX, 5, 4, 3, 0].into_iter().find_map(|letters| {
        let tabs_width: usize = Tab::ALL
            .iter()
            .enumerate()
            .map(|(i, tab)| tab_label(i, *tab, letters).chars().count() + 1)
            .sum();
        (left_width + tabs_width < width).then_some((letters, tabs_width))
    })
}

/// The status text: the worker's state, then the notice; in `width` columns a notice that does
/// not fit after a finished computation's timing takes the whole line (it says what was just
/// done: the timing is back at the next key).
fn status_spans<'a>(line: &StatusLine, theme: &Theme, width: usize) -> Vec<Span<'a>> {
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
        let text = crate::format::printable(&notice.text).into_owned();
        let used: usize = spans.iter().map(|s| s.content.chars().count()).sum();
        if matches!(sync.status, Status::Done { .. }) && used + 3 + text.chars().count() > width {
            spans.clear();
            spans.push(Span::raw(" "));
        } else {
            spans.push(Span::raw(" · "));
        }
        spans.push(Span::styled(text, style));
    }
    spans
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
