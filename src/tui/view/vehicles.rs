//! The vehicle list: the paper's categories, user files and the custom vehicle.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{List, ListItem, ListState};

use crate::format::printable;
use crate::tui::app::{Origin, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::pane;

/// Draws the list with the selected vehicle highlighted.
pub fn render(frame: &mut Frame, vehicles: &Vehicles, theme: &Theme, focused: bool, area: Rect) {
    let items: Vec<ListItem> = vehicles
        .entries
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
                    theme.dim,
                ),
            ]))
        })
        .collect();
    let highlight = if focused {
        theme.selected
    } else {
        theme.selected_unfocused
    };
    let list = List::new(items)
        .block(pane(theme, "Vehicle", focused))
        .highlight_style(highlight);
    let mut state = ListState::default().with_selected(Some(vehicles.selected));
    frame.render_stateful_widget(list, area, &mut state);
}
