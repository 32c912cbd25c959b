//! The vehicle list: the paper's categories, user files and the custom vehicle.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{List, ListItem, ListState};

use crate::format::printable;
use crate::tui::app::{Origin, Vehicles};
use crate::tui::theme::Theme;
use crate::tui::view::pane;

/// Draws the list with the selected vehicle highlighted and the marked ones dotted.
pub fn render(frame: &mut Frame, vehicles: &Vehicles, theme: &Theme, focused: bool, area: Rect) {
    let items: Vec<ListItem> = vehicles
        .entries
        .iter()
        .enumerate()
        .map(|(i, entry)| {
            let tag = match entry.origin {
                Origin::Builtin => " ",
                Origin::File(_) => "+",
                Origin::Custom => "*",
            };
            // A vehicle marked for comparison carries a dot in its chart colour, so the list
            // is also the key to the compared curves.
            let mark = if vehicles.marked.get(i).copied().unwrap_or(false) {
                let colour =
                    theme.vehicles[vehicles.colour_index(&entry.vehicle) % theme.vehicles.len()];
                Span::styled(if theme.ascii { "x" } else { "•" }, colour)
            } else {
                Span::raw(" ")
            };
            ListItem::new(Line::from(vec![
                mark,
                Span::raw(format!("{tag}{:<3} ", printable(&vehicles.display_name(i)))),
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
