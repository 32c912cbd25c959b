//! A value being typed: the text so far and why the last Enter was refused. The inputs pane
//! and the vehicle form each hold one while the user types into them.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use crate::tui::keys::{self, Action, Scope};

/// Longest text an editor takes.
const MAX_CHARS: usize = 40;

/// A value being typed, with the error of the last attempt to apply it.
#[derive(Debug, Clone, PartialEq)]
pub struct Editor {
    /// The text so far.
    pub text: String,
    /// Why the last Enter was refused.
    pub error: Option<String>,
}

/// What a key does to an editor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Typed {
    /// Nothing more than the text changed (or nothing at all).
    Text,
    /// Enter: the owner applies the text.
    Apply,
    /// Esc: the owner drops the editor; the previous value stays.
    Cancel,
}

impl Editor {
    /// An editor starting with `text`.
    pub fn new(text: String) -> Editor {
        Editor { text, error: None }
    }

    /// Takes a key while typing (the [`Scope::Editing`] bindings, Backspace and characters).
    pub fn key(&mut self, key: KeyEvent) -> Typed {
        match (keys::action_for(&key, &[Scope::Editing]), key.code) {
            (Some(Action::Close), _) => Typed::Cancel,
            (Some(Action::Apply), _) => Typed::Apply,
            (_, KeyCode::Backspace) => {
                self.text.pop();
                Typed::Text
            }
            (_, KeyCode::Char(c)) if !key.modifiers.contains(KeyModifiers::CONTROL) => {
                if self.text.chars().count() < MAX_CHARS {
                    self.text.push(c);
                }
                Typed::Text
            }
            _ => Typed::Text,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::crossterm::event::{KeyEventKind, KeyEventState};

    fn key(code: KeyCode, modifiers: KeyModifiers) -> KeyEvent {
        KeyEvent {
            code,
            modifiers,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        }
    }

    #[test]
    fn text_is_capped_and_control_keys_are_not_typed() {
        let mut editor = Editor::new("x".repeat(MAX_CHARS - 1));
        for c in ['a', 'b'] {
            assert_eq!(
                editor.key(key(KeyCode::Char(c), KeyModifiers::NONE)),
                Typed::Text
            );
        }
        assert_eq!(editor.text, format!("{}a", "x".repeat(MAX_CHARS - 1)));
        editor.key(key(KeyCode::Char('u'), KeyModifiers::CONTROL));
        editor.key(key(KeyCode::Backspace, KeyModifiers::NONE));
        assert_eq!(editor.text, "x".repeat(MAX_CHARS - 1));
        // q is text here; Enter applies and Esc cancels.
        editor.key(key(KeyCode::Char('q'), KeyModifiers::NONE));
        assert!(editor.text.ends_with('q'));
        assert_eq!(
            editor.key(key(KeyCode::Enter, KeyModifiers::NONE)),
            Typed::Apply
        );
        assert_eq!(
            editor.key(key(KeyCode::Esc, KeyModifiers::NONE)),
            Typed::Cancel
        );
    }
}
