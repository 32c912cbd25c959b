//! The vehicle list: the paper's categories, user files and the custom vehicle.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{List, ListItem, ListState};

use crate::format::printable;
use crate::tui::app::{App, Focus, Origin};
use crate::tui::view::{is_focused, pane};

/// Draws the list with the selected vehicle highlighted.
pub fn render(frame: &mut Frame, app: &App, area: Rect) {
    let focused = is_focused(app, Focus::Vehicles);
    let items: Vec<ListItem> = app
        .vehicles
        .iter()
        .map(|entry| {
            let tag = match entry.origin {
                Origin::Builtin => " ",
                Origin::File(_) => "+",
                Origin::Custom => "*",
            };
            ListItem::new(Line::from(vec![
                Span::raw(format!("{tag}{:<3} ", printable(&entry.vehicle.name))),
                Span::styled(
                    printable(&entry.vehicle.description).into_owned(),
                    app.theme.dim,
                ),
            ]))
        })
        .collect();
    let highlight = if focused {
        app.theme.selected
    } else {
        app.theme.selected_unfocused
    };
    let list = List::new(items)
        .block(pane(app, "Vehicle", focused))
        .highlight_style(highlight);
    let mut state = ListState::default().with_selected(Some(app.selected));
    frame.render_stateful_widget(list, area, &mut state);
}
