//! The key help overlay: only its scroll position is state; the text comes from the key table.

use crate::tui::app::Effect;
use crate::tui::keys::Action;

/// The open help overlay.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Help {
    /// Lines scrolled past (the view stops at the end).
    pub offset: usize,
}

impl Help {
    /// Applies an action of the help's scope.
    pub fn handle(&mut self, action: Action) -> Effect {
        match action {
            Action::Close | Action::Help => return Effect::CLOSE,
            Action::Up => self.offset = self.offset.saturating_sub(1),
            Action::Down => self.offset += 1,
            _ => {}
        }
        Effect::NONE
    }
}
