//! Drawing. Each pane, tab and overlay has one `render` in its own file, named after it, that
//! takes its component of the [`App`] and the [`Theme`] (and, where it shows data of two
//! components, the few other things it reads, such as the vehicle list that gives compared
//! vehicles their colours); this module lays them out. Rendering reads the state and never
//! computes physics or waits for anything.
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

pub(crate) mod design;
pub mod footer;
mod form;
mod fullcar;
mod help;
mod inputs;
mod peaks;
mod plot;
mod quit;
mod sensitivity;
pub mod simulation;
mod suspension;
mod sweep;
mod validation;
mod vehicles;

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Paragraph, Wrap};

use crate::model::scenario::Scenario;
use crate::tui::app::{App, Focus, Overlay, Tab, Vehicles};
use crate::tui::theme::Theme;

/// Smallest terminal the layout works in.
pub const MIN_WIDTH: u16 = 60;
/// Smallest terminal the layout works in.
pub const MIN_HEIGHT: u16 = 20;

/// Where the panes are on a screen of a given size: what the views draw into and what a mouse
/// click is matched against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Areas {
    /// The vehicle list.
    pub vehicles: Rect,
    /// The bump and speed inputs.
    pub inputs: Rect,
    /// The peaks panel.
    pub peaks: Rect,
    /// The tab on the right (the four charts of the simulation view).
    pub right: Rect,
    /// The status line, with the tabs at its right end.
    pub status: Rect,
    /// The key hints.
    pub keys: Rect,
    /// The charts of the simulation view and their plots (acceleration, pitch, front, rear),
    /// while it is shown; an absent chart (before the first response, or the lower two when
    /// a comparison table takes their place) is all zeros.
    pub charts: [simulation::ChartArea; 4],
    /// With the full vehicle switched on, over a view that runs the half-car (sweep,
    /// sensitivity, validation, design): the line that says so; empty otherwise.
    pub half_car_note: Rect,
}

impl Areas {
    /// The layout of a screen of `area` for the state of `app`; `None` when the screen is
    /// smaller than [`MIN_WIDTH`] × [`MIN_HEIGHT`].
    pub fn new(area: Rect, app: &App) -> Option<Areas> {
        if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
            return None;
        }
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
        let vehicle_rows = (app.vehicles.entries.len() as u16 + 2)
            .clamp(4, (left.height / if short { 4 } else { 3 }).max(4));
        let [vehicles, inputs, peaks] = Layout::vertical([
            Constraint::Length(vehicle_rows),
            Constraint::Length(inputs::height(&app.inputs, left.width, short)),
            Constraint::Min(0),
        ])
        .areas(left);
        // The study views run the half-car: with the full vehicle on, their first line says so.
        let (half_car_note, right) =
            if app.fullcar.full && !matches!(app.tab, Tab::Simulation | Tab::Sweep) {
                let [note, rest] =
                    Layout::vertical([Constraint::Length(1), Constraint::Min(0)]).areas(right);
                (note, rest)
            } else {
                (Rect::default(), right)
            };
        let mut charts = [simulation::ChartArea::default(); 4];
        if app.tab == Tab::Simulation {
            let drawn = simulation::chart_areas(&app.simulation, &app.vehicles, &app.theme, right);
            for (slot, chart) in charts.iter_mut().zip(drawn) {
                *slot = chart;
            }
        }
        Some(Areas {
            vehicles,
            inputs,
            peaks,
            right,
            status,
            keys,
            charts,
            half_car_note,
        })
    }

    /// The chart of the simulation view at `at`, by its index (0 acceleration, 1 pitch,
    /// 2 front, 3 rear), if any.
    pub fn chart_at(&self, at: ratatui::layout::Position) -> Option<usize> {
        self.charts
            .iter()
            .position(|c| !c.chart.is_empty() && c.chart.contains(at))
    }
}

/// Draws the whole screen.
pub fn render(frame: &mut Frame, app: &App) {
    let area = frame.area();
    match Areas::new(area, app) {
        None => render_too_small(frame, area),
        Some(areas) => render_screen(frame, app, &areas),
    }
    // Over everything, even the too-small message: it waits for an answer.
    if let Some(prompt) = &app.quit {
        quit::render(frame, prompt, &app.theme);
    }
    if app.theme.ascii {
        asciify(frame.buffer_mut());
    }
}

fn render_screen(frame: &mut Frame, app: &App, areas: &Areas) {
    let Areas {
        vehicles: vehicle_area,
        inputs: inputs_area,
        peaks: peaks_area,
        right,
        status,
        keys,
        half_car_note,
        ..
    } = *areas;
    {
        let theme = &app.theme;
        let focused = |focus| app.overlay.is_none() && app.focus == focus;
        vehicles::render(
            frame,
            &app.vehicles,
            theme,
            focused(Focus::Vehicles),
            vehicle_area,
        );
        inputs::render(
            frame,
            &app.inputs,
            app.fullcar
                .full
                .then(|| app.fullcar.layout_line(&app.inputs.values)),
            theme,
            focused(Focus::Inputs),
            inputs_area,
        );
        let full = app.fullcar.full && app.tab == Tab::Simulation;
        if full {
            fullcar::render_peaks(frame, app, peaks_area);
        } else {
            peaks::render(
                frame,
                &app.simulation,
                theme,
                app.units,
                app.fullcar.full,
                peaks_area,
            );
        }
        match app.tab {
            Tab::Simulation if full => fullcar::render(frame, app, right),
            Tab::Simulation => {
                // The preset's name, while the bump on screen is still the preset's.
                let preset = app.inputs.values.preset.as_deref().filter(|_| {
                    app.simulation
                        .selected()
                        .is_some_and(|(s, _)| s.bump == app.inputs.values.bump)
                });
                simulation::render(
                    frame,
                    &app.simulation,
                    &app.vehicles,
                    preset,
                    (theme, app.units),
                    right,
                )
            }
            Tab::Sweep => sweep::render(
                frame,
                &app.sweep,
                &app.studies,
                app.sweep.operating_point(&app.inputs.values),
                app.sweep.range(&app.inputs.values),
                &app.vehicles,
                theme,
                right,
            ),
            Tab::Sensitivity => {
                sensitivity::render(frame, &app.sensitivity, &app.studies, theme, right)
            }
            Tab::Validation => {
                validation::render(frame, &app.validation, &app.studies, theme, right)
            }
            Tab::Design => design::render(
                frame,
                &app.design,
                &app.studies,
                app.inputs.values.speed_kmh,
                theme,
                focused(Focus::Map),
                right,
            ),
        }
        if !half_car_note.is_empty() {
            frame.render_widget(
                Paragraph::new(Line::styled(
                    half_car_note_text(usize::from(half_car_note.width)),
                    theme.error,
                )),
                half_car_note,
            );
        }
        let line = status_line(app);
        footer::render_status(frame, &line, theme, status);
        footer::render_keys(frame, &app.scopes(), theme, keys);
        match &app.overlay {
            Some(Overlay::Help(help)) => help::render(frame, theme, help.offset),
            Some(Overlay::Form(form)) => form::render(
                frame,
                form,
                &app.vehicles,
                theme,
                app.inputs.values.suspension
                    == crate::model::suspension::SuspensionModel::Nonlinear,
            ),
            None => {}
        }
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

/// What the status line reports for the state of `app`.
pub fn status_line(app: &App) -> footer::StatusLine<'_> {
    footer::StatusLine {
        sync: &app.sync,
        simulation: &app.simulation,
        notice: app.notice.as_ref(),
        tab: app.tab,
    }
}

/// The tab named at column `x` of the status line in `area`, for a click.
pub fn tab_at(line: &footer::StatusLine, theme: &Theme, area: Rect, x: u16) -> Option<Tab> {
    footer::tab_at(line, theme, area.width, x.checked_sub(area.x)?)
}

/// A pane's block: its title, and a bold border when it has focus.
fn pane<'a>(theme: &Theme, title: &'a str, focused: bool) -> Block<'a> {
    let border = if focused {
        theme.focused_border
    } else {
        theme.border
    };
    Block::default()
        .borders(Borders::ALL)
        .border_style(border)
        .title(Line::styled(format!(" {title} "), theme.title))
}

/// The colour of a compared vehicle: by its place in the vehicle list, so that it keeps its
/// colour whichever others are marked.
fn vehicle_style(theme: &Theme, vehicles: &Vehicles, scenario: &Scenario) -> Style {
    let index = vehicles.colour_index(&scenario.vehicle);
    theme.vehicles[index % theme.vehicles.len()]
}

/// The whole scenario in at most `width` columns: the vehicle, the bump (its preset's name
/// and its shape and dimensions), the speed, the tyre and its contact model; the dimensions,
/// then the long wordings give way first on a narrow screen.
pub fn scenario_title(
    scenario: &Scenario,
    preset: Option<&str>,
    units: crate::config::Units,
    width: usize,
) -> String {
    use crate::config::Units;
    use crate::format::{printable, trim_float};
    use crate::model::contact::TyreContact;
    use crate::model::road::Bump;
    let cm = |m: f64| match units {
        Units::Metric => format!("{} cm", trim_float((m * 1e3).round() / 10.0)),
        Units::Imperial => units.length(m, true),
    };
    let m = |m: f64| units.length(m, false);
    let bump = &scenario.bump;
    let shape = match bump {
        Bump::FlatTop {
            height_m,
            ramp_length_m,
            plateau_length_m,
            ..
        } => format!(
            "flat-top {} × {}+{}+{} {}",
            cm(*height_m),
            trim_float(units_value(units, *ramp_length_m)),
            trim_float(units_value(units, *plateau_length_m)),
            trim_float(units_value(units, *ramp_length_m)),
            units.length_unit(false)
        ),
        Bump::Profile(table) => format!("profile {}", printable(&table.source)),
        _ => format!(
            "{} {} × {}",
            bump.shape().name(),
            m(bump.length_m()),
            cm(bump.height_m())
        ),
    };
    let short_shape = match bump {
        Bump::Profile(_) => "profile".to_string(),
        _ => format!("{} {}", bump.shape().name(), cm(bump.height_m())),
    };
    let vehicle = printable(&scenario.vehicle.name).into_owned();
    let speed = units.speed(scenario.speed_kmh());
    let (tyre, short_tyre) = match (scenario.enveloping, scenario.tyre_contact) {
        (false, TyreContact::Linear) => ("point contact, linear tyre", "point, linear"),
        (false, TyreContact::Unilateral) => ("point contact, unilateral tyre", "point, unilat."),
        (true, TyreContact::Linear) => ("rolling tyre (enveloping), linear", "rolling, linear"),
        (true, TyreContact::Unilateral) => {
            ("rolling tyre (enveloping), unilateral", "rolling, unilat.")
        }
    };
    // The non-linear suspension, where it runs, after the tyre.
    let (tyre, short_tyre) =
        if scenario.suspension == crate::model::suspension::SuspensionModel::Nonlinear {
            (
                std::borrow::Cow::Owned(format!("{tyre}, non-linear susp.")),
                std::borrow::Cow::Owned(format!("{short_tyre}, NL susp.")),
            )
        } else {
            (
                std::borrow::Cow::Borrowed(tyre),
                std::borrow::Cow::Borrowed(short_tyre),
            )
        };
    let bumps: Vec<String> = match preset {
        Some(name) => {
            let name = printable(name).into_owned();
            vec![
                format!("{name} ({shape})"),
                format!("{name} ({short_shape})"),
                name,
            ]
        }
        None => vec![shape, short_shape],
    };
    // The bump's dimensions outlast the long wording of the tyre.
    let mut candidates = Vec::new();
    for bump in &bumps {
        candidates.push(format!("{vehicle} · {bump} · {speed} · {tyre}"));
        candidates.push(format!("{vehicle} · {bump} · {speed} · {short_tyre}"));
    }
    let last = candidates.last().cloned().unwrap_or_default();
    candidates
        .into_iter()
        .find(|c| c.chars().count() <= width)
        .unwrap_or_else(|| {
            let mut cut: String = last.chars().take(width.saturating_sub(1)).collect();
            cut.push('…');
            cut
        })
}

/// The note over a study view that runs the half-car while the full vehicle is on, the longest
/// wording that fits `width` columns.
fn half_car_note_text(width: usize) -> &'static str {
    const WORDINGS: [&str; 4] = [
        "half-car in this view, the bump across the full width (the full vehicle's: bumpsim sensitivity|check --model full)",
        "half-car here, the bump across the full width; full vehicle: bumpsim … --model full",
        "half-car here (full vehicle: bumpsim … --model full)",
        "half-car here",
    ];
    WORDINGS
        .into_iter()
        .find(|w| w.chars().count() <= width)
        .unwrap_or("")
}

/// A length along the road in the units shown (m, or ft to the hundredth).
fn units_value(units: crate::config::Units, m: f64) -> f64 {
    match units {
        crate::config::Units::Metric => m,
        crate::config::Units::Imperial => (m / 0.3048 * 100.0).round() / 100.0,
    }
}

/// The marker of a compared vehicle's curves, by the same place in the list as its colour;
/// the selected vehicle's curve is drawn with the theme's main marker.
fn vehicle_marker(
    theme: &Theme,
    vehicles: &Vehicles,
    scenario: &Scenario,
    selected: bool,
) -> ratatui::symbols::Marker {
    if selected {
        return theme.marker;
    }
    let index = vehicles.colour_index(&scenario.vehicle);
    theme.vehicle_markers[index % theme.vehicle_markers.len()]
}

/// Names that tell the vehicles apart in `width` columns: each name whole when it fits, else
/// its start and its end around a `…` (`car01`…`car06` become `ca…1`…`ca…6` in 4 columns,
/// `C-custom` and `C-custom-2` `C-c…m` and `C-c…2` in 5), taking as much of the end as needed for no two names to read alike.
pub fn short_names(names: &[String], width: usize) -> Vec<String> {
    let width = width.max(2);
    let chars: Vec<Vec<char>> = names.iter().map(|n| n.chars().collect()).collect();
    let cut = |name: &[char], tail: usize| -> String {
        if name.len() <= width {
            return name.iter().collect();
        }
        let tail = tail.min(width - 1);
        let head = width - 1 - tail;
        let mut text: String = name[..head].iter().collect();
        text.push('…');
        text.extend(&name[name.len() - tail..]);
        text
    };
    // The fewest characters kept from the end that make every shortened name distinct (or,
    // when none does, the most).
    let best = (0..width)
        .find(|&tail| {
            let cuts: Vec<String> = chars.iter().map(|c| cut(c, tail)).collect();
            cuts.iter()
                .enumerate()
                .all(|(i, a)| cuts[..i].iter().all(|b| a != b) || names[..i].contains(&names[i]))
        })
        .unwrap_or(width - 1);
    chars.iter().map(|c| cut(c, best)).collect()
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
            "✗" => "x",
            "✓" => "+",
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

/// The text being typed, in the editing style: all of it reversed while it is still selected
/// (the first key typed replaces it), else the character under the cursor reversed.
fn editor_spans(
    editor: &crate::tui::app::editor::Editor,
    theme: &Theme,
) -> Vec<ratatui::text::Span<'static>> {
    use ratatui::style::Modifier;
    use ratatui::text::Span;
    let reversed = theme.editing.add_modifier(Modifier::REVERSED);
    if editor.selected {
        let text = crate::format::printable(&editor.text).into_owned();
        return vec![
            Span::styled(text, reversed),
            Span::styled("▏", theme.editing),
        ];
    }
    let (before, under, after) = editor.split_at_cursor();
    vec![
        Span::styled(
            crate::format::printable(&before).into_owned(),
            theme.editing,
        ),
        Span::styled(crate::format::printable(&under).into_owned(), reversed),
        Span::styled(crate::format::printable(&after).into_owned(), theme.editing),
    ]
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
