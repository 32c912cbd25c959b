//! Drawing. Each pane has one `render(frame, app, area)` in its own file; this module lays
//! them out. Rendering reads the state and never computes physics or waits for anything.
//!
//! ```text
//! ┌ Vehicle ─────────────┐┌ Vertical acceleration ──────┐┌ Pitch ──────────────────────┐
//! │ A  mini car          ││                             ││                             │
//! │ C  compact car       ││                             ││                             │
//! │ …                    │└─────────────────────────────┘└─────────────────────────────┘
//! ├ Bump and speed ──────┤┌ Front compression ──────────┐┌ Rear compression ───────────┐
//! │ length  4 m          ││                             ││                             │
//! │ …                    ││                             ││                             │
//! ├ Peaks ───────────────┤│                             ││                             │
//! │ …                    ││                             ││                             │
//! └──────────────────────┘└─────────────────────────────┘└─────────────────────────────┘
//!  status: done in 1 ms · 3539 samples
//!  keys: ↑/k ↓/j select · Tab focus · ? help · q quit
//! ```

mod footer;
mod form;
mod help;
mod inputs;
mod peaks;
mod plot;
mod sensitivity;
mod simulation;
mod sweep;
mod validation;
mod vehicles;

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};

use crate::tui::app::{App, Focus, Overlay, Tab};

/// Smallest terminal the layout works in.
pub const MIN_WIDTH: u16 = 60;
/// Smallest terminal the layout works in.
pub const MIN_HEIGHT: u16 = 20;

/// Draws the whole screen.
pub fn render(frame: &mut Frame, app: &App) {
    let area = frame.area();
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        render_too_small(frame, area);
    } else {
        let [main, status, keys] = Layout::vertical([
            Constraint::Min(0),
            Constraint::Length(1),
            Constraint::Length(1),
        ])
        .areas(area);
        let left_width = (main.width * 34 / 100).clamp(26, 40);
        let [left, right] =
            Layout::horizontal([Constraint::Length(left_width), Constraint::Min(0)]).areas(main);
        // On a short screen the vehicle list scrolls and the geometry line goes, so that the
        // peaks (or the comparison table) keep their rows.
        let short = left.height < 26;
        let vehicle_rows = (app.vehicles.len() as u16 + 2)
            .clamp(4, (left.height / if short { 4 } else { 3 }).max(4));
        let [vehicle_area, inputs_area, peaks_area] = Layout::vertical([
            Constraint::Length(vehicle_rows),
            Constraint::Length(inputs::height(app, left.width, short)),
            Constraint::Min(0),
        ])
        .areas(left);
        vehicles::render(frame, app, vehicle_area);
        inputs::render(frame, app, inputs_area);
        peaks::render(frame, app, peaks_area);
        match app.tab {
            Tab::Simulation => simulation::render(frame, app, right),
            Tab::Sweep => sweep::render(frame, app, right),
            Tab::Sensitivity => sensitivity::render(frame, app, right),
            Tab::Validation => validation::render(frame, app, right),
        }
        footer::render_status(frame, app, status);
        footer::render_keys(frame, app, keys);
        match app.overlay {
            Some(Overlay::Help(offset)) => help::render(frame, app, offset),
            Some(Overlay::Form(form)) => form::render(frame, app, form),
            None => {}
        }
    }
    if app.ascii {
        asciify(frame.buffer_mut());
    }
}

fn render_too_small(frame: &mut Frame, area: Rect) {
    let text = format!(
        "terminal too small — resize to at least {MIN_WIDTH}×{MIN_HEIGHT} (now {}×{})",
        area.width, area.height
    );
    let height = 3.min(area.height);
    let box_area = Rect::new(
        area.x,
        area.y + area.height.saturating_sub(height) / 2,
        area.width,
        height,
    );
    frame.render_widget(
        Paragraph::new(text).wrap(Wrap { trim: true }).centered(),
        box_area,
    );
}

/// A pane's block: its title, and a bold border when it has focus.
fn pane<'a>(app: &App, title: &'a str, focused: bool) -> Block<'a> {
    let border = if focused {
        app.theme.focused_border
    } else {
        app.theme.border
    };
    Block::default()
        .borders(Borders::ALL)
        .border_style(border)
        .title(Line::styled(format!(" {title} "), app.theme.title))
}

/// The colour of a compared vehicle: by its place in the vehicle list, so that it keeps its
/// colour whichever others are marked.
pub fn vehicle_style(app: &App, scenario: &crate::Scenario) -> ratatui::style::Style {
    let index = app
        .vehicles
        .iter()
        .position(|e| e.vehicle == scenario.vehicle)
        .unwrap_or(app.vehicles.len());
    app.theme.vehicles[index % app.theme.vehicles.len()]
}

fn is_focused(app: &App, focus: Focus) -> bool {
    app.overlay.is_none() && app.focus == focus
}

/// Replaces every non-ASCII character on screen with an ASCII stand-in, for terminals that
/// cannot show UTF-8 (`--ascii`).
fn asciify(buffer: &mut Buffer) {
    for cell in buffer.content.iter_mut() {
        let symbol = cell.symbol();
        if symbol.is_ascii() {
            continue;
        }
        let replacement = match symbol {
            "─" | "━" | "═" => "-",
            "│" | "┃" | "║" => "|",
            "┌" | "┐" | "└" | "┘" | "├" | "┤" | "┬" | "┴" | "┼" | "╭" | "╮" | "╯" | "╰" => {
                "+"
            }
            "•" | "·" => "*",
            "²" => "2",
            "°" => "o",
            "×" => "x",
            "…" => ".",
            "↑" => "^",
            "↓" => "v",
            "←" => "<",
            "→" => ">",
            "—" | "–" | "−" => "-",
            "α" => "a",
            "µ" => "u",
            "▏" | "▌" | "█" => "|",
            _ => "?",
        };
        cell.set_symbol(replacement);
    }
}

/// Greedy word wrap to `width` columns; a word longer than a line is cut.
pub fn wrap_words(text: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    let mut lines = vec![String::new()];
    for word in text.split_whitespace() {
        let current = lines.last_mut().expect("never empty");
        let used = current.chars().count();
        if used > 0 && used + 1 + word.chars().count() <= width {
            current.push(' ');
            current.push_str(word);
        } else if used == 0 && word.chars().count() <= width {
            current.push_str(word);
        } else {
            let mut rest: Vec<char> = word.chars().collect();
            if used > 0 {
                lines.push(String::new());
            }
            while rest.len() > width {
                let tail = rest.split_off(width);
                lines.last_mut().expect("never empty").extend(rest);
                lines.push(String::new());
                rest = tail;
            }
            lines.last_mut().expect("never empty").extend(rest);
        }
    }
    lines
}
