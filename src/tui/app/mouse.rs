//! The mouse, when it is asked for (`--mouse` or `mouse = true` in the configuration): a click
//! selects a vehicle, an input or a tab, the wheel steps the selected input or scrolls the
//! vehicle list, the help and the form; a click on a chart of the simulation view places its
//! time cursor at the time under the click ([`App::chart_clicked`]). The positions are matched against the same [`Areas`] the views draw
//! into, so a click always lands on what is drawn there.

use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};
use ratatui::layout::{Position, Rect};

use crate::tui::app::{App, Effect, Focus, Overlay, Tab};
use crate::tui::keys::Action;
use crate::tui::view::Areas;
use crate::tui::worker::Request;

/// What a mouse event asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Gesture {
    Click,
    WheelUp,
    WheelDown,
}

impl App {
    /// Applies a mouse event on a screen laid out as `areas`; returns whether the screen
    /// changed and the simulation request it calls for, if any. Ignored unless the mouse was
    /// asked for, and while a value is typed or the quit prompt asks (a stray click must not
    /// drop what is typed).
    pub fn handle_mouse(&mut self, event: MouseEvent, areas: &Areas) -> (bool, Option<Request>) {
        let gesture = match event.kind {
            MouseEventKind::Down(MouseButton::Left) => Gesture::Click,
            MouseEventKind::ScrollUp => Gesture::WheelUp,
            MouseEventKind::ScrollDown => Gesture::WheelDown,
            _ => return (false, None),
        };
        if !self.mouse || self.quit.is_some() || self.is_typing() {
            return (false, None);
        }
        let at = Position::new(event.column, event.row);
        let Some(effect) = self.gesture(gesture, at, areas) else {
            return (false, None);
        };
        (true, self.follow(effect))
    }

    /// What a gesture at `at` does; `None` when it does nothing.
    fn gesture(&mut self, gesture: Gesture, at: Position, areas: &Areas) -> Option<Effect> {
        let wheel = |up: Action, down: Action| match gesture {
            Gesture::WheelUp => Some(up),
            Gesture::WheelDown => Some(down),
            Gesture::Click => None,
        };
        match &mut self.overlay {
            Some(Overlay::Help(help)) => {
                return wheel(Action::Up, Action::Down).map(|a| help.handle(a));
            }
            Some(Overlay::Form(form)) => {
                if form.prompt.is_some() {
                    return None;
                }
                return wheel(Action::Up, Action::Down).map(|a| form.handle(a, &mut self.vehicles));
            }
            None => {}
        }
        if areas.vehicles.contains(at) {
            self.focus = Focus::Vehicles;
            if let Some(action) = wheel(Action::Up, Action::Down) {
                return Some(self.vehicles.handle(action));
            }
            let index = list_row(areas.vehicles, at, self.vehicles.selected)?;
            if index >= self.vehicles.entries.len() {
                return Some(Effect::NONE);
            }
            self.vehicles.selected = index;
            return Some(Effect::RECOMPUTE);
        }
        if areas.inputs.contains(at) {
            self.focus = Focus::Inputs;
            if let Some(action) = wheel(Action::Increase, Action::Decrease) {
                return Some(self.inputs.handle(action, self.vehicles.selected()));
            }
            let fields = self.inputs.values.fields();
            let row = usize::from(at.y.checked_sub(areas.inputs.y + 1)?);
            if let Some(&field) = fields.get(row) {
                self.inputs.field = field;
            }
            return Some(Effect::NONE);
        }
        if gesture != Gesture::Click {
            return None;
        }
        if areas.status.contains(at) {
            let line = crate::tui::view::status_line(self);
            let tab = crate::tui::view::tab_at(&line, &self.theme, areas.status, at.x)?;
            let action = match tab {
                Tab::Simulation => Action::ShowSimulation,
                Tab::Sweep => Action::ShowSweep,
                Tab::Sensitivity => Action::ShowSensitivity,
                Tab::Validation => Action::ShowValidation,
                Tab::Design => Action::ShowDesign,
            };
            return Some(self.handle_global(action));
        }
        if self.tab == Tab::Simulation
            && let Some(chart) = areas.chart_at(at)
        {
            let time =
                crate::tui::view::simulation::time_at(&self.simulation, &areas.charts[chart], at.x);
            return time.map(|t| self.chart_clicked(chart, t));
        }
        None
    }

    /// A click on a chart of the simulation view (`_chart`: 0 acceleration, 1 pitch,
    /// 2 front, 3 rear) at time `t_s` of its time axis: the time cursor goes there (shown if it was
    /// hidden), and the readout gives every signal at that instant. The charts share their time
    /// axis, so the chart clicked only says where the click was.
    pub fn chart_clicked(&mut self, _chart: usize, t_s: f64) -> Effect {
        if t_s.is_finite() {
            self.simulation.cursor_s = Some(t_s.clamp(0.0, self.simulation.t_end()));
        }
        Effect::NONE
    }
}

/// The entry of a bordered list drawn in `area` that is at `at`, with `selected` kept in view
/// as the list widget keeps it (scrolled only as far as the selection needs).
fn list_row(area: Rect, at: Position, selected: usize) -> Option<usize> {
    let row = usize::from(at.y.checked_sub(area.y + 1)?);
    let visible = usize::from(area.height.saturating_sub(2));
    if row >= visible {
        return None;
    }
    let offset = (selected + 1).saturating_sub(visible);
    Some(offset + row)
}
