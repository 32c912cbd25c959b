//! Colours and emphasis. With `NO_COLOR` set (<https://no-color.org>) every distinction is made
//! with bold, underline and reverse video instead, so focus and selection stay visible.

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;

/// Styles used by the views.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Theme {
    /// Border of the focused pane.
    pub focused_border: Style,
    /// Border of other panes.
    pub border: Style,
    /// Pane titles.
    pub title: Style,
    /// The selected row of the focused list.
    pub selected: Style,
    /// The selected row of a list without focus.
    pub selected_unfocused: Style,
    /// A field being typed into.
    pub editing: Style,
    /// Error messages.
    pub error: Style,
    /// Secondary text (units, notes).
    pub dim: Style,
    /// Key names in the footer and help.
    pub key: Style,
    /// The series colours: vertical acceleration, pitch, front, rear.
    pub signals: [Style; 4],
    /// The road profile drawn under the curves.
    pub road: Style,
    /// Chart marker (braille, or a plain character with `--ascii`).
    pub marker: Marker,
    /// Marker of the vehicles compared with the selected one: braille in colour; without
    /// colour or in ASCII a different dot, so that the selected curve stands out.
    pub other_marker: Marker,
    /// One colour per compared vehicle, by position in the vehicle list.
    pub vehicles: [Style; 8],
    /// One marker per compared vehicle, by the same position: braille (or `.` in ASCII) when
    /// colours tell the curves apart; without colour a different character each, so that
    /// the curves still do.
    pub vehicle_markers: [Marker; 8],
    /// The worst value of a column in the comparison table.
    pub worst: Style,
    /// Plain ASCII output: bars are drawn with `#`, and every other character that is not
    /// ASCII is replaced once the frame is drawn.
    pub ascii: bool,
}

impl Theme {
    /// The colour theme, or the monochrome one when `no_color` is true.
    pub fn new(no_color: bool, ascii: bool) -> Self {
        let marker = if ascii {
            Marker::Custom('*')
        } else {
            Marker::Braille
        };
        let other_marker = match (ascii, no_color) {
            (true, _) => Marker::Custom('.'),
            (false, true) => Marker::Dot,
            (false, false) => Marker::Braille,
        };
        let vehicle_markers = if no_color {
            ['o', '+', 'x', '#', '%', '@', '=', '~'].map(Marker::Custom)
        } else {
            [other_marker; 8]
        };
        if no_color {
            let plain = Style::default();
            Theme {
                focused_border: plain.add_modifier(Modifier::BOLD),
                border: plain,
                title: plain.add_modifier(Modifier::BOLD),
                selected: plain.add_modifier(Modifier::REVERSED | Modifier::BOLD),
                selected_unfocused: plain.add_modifier(Modifier::UNDERLINED),
                editing: plain.add_modifier(Modifier::UNDERLINED | Modifier::BOLD),
                error: plain.add_modifier(Modifier::BOLD),
                dim: plain,
                key: plain.add_modifier(Modifier::BOLD),
                signals: [plain; 4],
                road: plain,
                marker,
                other_marker,
                vehicles: [plain; 8],
                vehicle_markers,
                worst: plain.add_modifier(Modifier::BOLD | Modifier::UNDERLINED),
                ascii,
            }
        } else {
            Theme {
                focused_border: Style::new().fg(Color::Cyan).add_modifier(Modifier::BOLD),
                border: Style::new().fg(Color::DarkGray),
                title: Style::new().add_modifier(Modifier::BOLD),
                selected: Style::new()
                    .fg(Color::Black)
                    .bg(Color::Cyan)
                    .add_modifier(Modifier::BOLD),
                selected_unfocused: Style::new().fg(Color::Cyan),
                editing: Style::new()
                    .fg(Color::Yellow)
                    .add_modifier(Modifier::UNDERLINED | Modifier::BOLD),
                error: Style::new().fg(Color::Red).add_modifier(Modifier::BOLD),
                dim: Style::new().fg(Color::DarkGray),
                key: Style::new().fg(Color::Cyan).add_modifier(Modifier::BOLD),
                signals: [
                    Style::new().fg(Color::LightYellow),
                    Style::new().fg(Color::LightMagenta),
                    Style::new().fg(Color::LightGreen),
                    Style::new().fg(Color::LightBlue),
                ],
                road: Style::new().fg(Color::Gray),
                marker,
                other_marker,
                vehicles: [
                    Style::new().fg(Color::LightYellow),
                    Style::new().fg(Color::LightGreen),
                    Style::new().fg(Color::LightMagenta),
                    Style::new().fg(Color::LightBlue),
                    Style::new().fg(Color::LightRed),
                    Style::new().fg(Color::LightCyan),
                    Style::new().fg(Color::White),
                    Style::new().fg(Color::Yellow),
                ],
                vehicle_markers,
                worst: Style::new()
                    .fg(Color::LightRed)
                    .add_modifier(Modifier::BOLD),
                ascii,
            }
        }
    }

    /// `NO_COLOR` set to any non-empty value asks for no colour.
    pub fn no_color_requested() -> bool {
        std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty())
    }
}
