//! A value being typed: the text so far and why the last Enter was refused. The inputs pane
//! and the vehicle form each hold one while the user types into them.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

use crate::tui::keys::{self, Action, Scope};

/// Longest text an editor takes.
const MAX_CHARS: usize = 40;

/// A value being typed, with the error of the last attempt to apply it.
///
/// It opens on the current value, selected: the first character typed replaces it (type-over),
/// while a cursor key or Backspace first keeps it and edits it in place. The cursor moves with
/// ←/→, Home/End (Ctrl-A/Ctrl-E); Delete, Ctrl-U and Ctrl-W delete; a paste inserts at the
/// cursor.
#[derive(Debug, Clone, PartialEq)]
pub struct Editor {
    /// The text so far.
    pub text: String,
    /// Why the last Enter was refused.
    pub error: Option<String>,
    /// The cursor, in characters from the start.
    pub cursor: usize,
    /// The whole text is selected (just opened): typing replaces it.
    pub selected: bool,
    /// The text it opened on, to tell whether anything was typed.
    pub original: String,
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
    /// An editor on `text`, all of it selected, the cursor at its end.
    pub fn new(text: String) -> Editor {
        let cursor = text.chars().count();
        Editor {
            original: text.clone(),
            text,
            error: None,
            cursor,
            selected: true,
        }
    }

    /// Whether the text differs from the value it opened on (something typed, not applied).
    pub fn changed(&self) -> bool {
        self.text != self.original
    }

    /// An editor that starts empty with `first` typed (a digit typed on a field that is not
    /// being edited yet).
    pub fn typed(first: char) -> Editor {
        let mut editor = Editor::new(String::new());
        editor.insert(&first.to_string());
        editor
    }

    /// Takes a key while typing (the [`Scope::Editing`] bindings, Backspace and characters).
    pub fn key(&mut self, key: KeyEvent) -> Typed {
        let action = keys::action_for(&key, &[Scope::Editing]);
        match (action, key.code) {
            (Some(Action::Close), _) => return Typed::Cancel,
            (Some(Action::Apply), _) => return Typed::Apply,
            (Some(Action::CursorLeft), _) => self.cursor = self.cursor.saturating_sub(1),
            (Some(Action::CursorRight), _) => self.cursor = (self.cursor + 1).min(self.len()),
            (Some(Action::CursorStart), _) => self.cursor = 0,
            (Some(Action::CursorEnd), _) => self.cursor = self.len(),
            (Some(Action::DeleteForward), _) => {
                if self.selected {
                    self.clear();
                } else if self.cursor < self.len() {
                    self.remove(self.cursor, self.cursor + 1);
                }
            }
            (Some(Action::DeleteToStart), _) => {
                self.remove(0, self.cursor);
                self.cursor = 0;
            }
            (Some(Action::DeleteWord), _) => {
                let chars: Vec<char> = self.text.chars().collect();
                let mut start = self.cursor;
                while start > 0 && chars[start - 1].is_whitespace() {
                    start -= 1;
                }
                while start > 0 && !chars[start - 1].is_whitespace() {
                    start -= 1;
                }
                self.remove(start, self.cursor);
                self.cursor = start;
            }
            (_, KeyCode::Backspace) => {
                if self.selected {
                    self.clear();
                } else if self.cursor > 0 {
                    self.remove(self.cursor - 1, self.cursor);
                    self.cursor -= 1;
                }
            }
            (_, KeyCode::Char(c)) if !key.modifiers.contains(KeyModifiers::CONTROL) => {
                self.insert(&c.to_string());
            }
            _ => {}
        }
        self.selected = false;
        Typed::Text
    }

    /// Inserts pasted or typed text at the cursor (replacing the selection), up to the length
    /// limit; line breaks and other control characters are dropped.
    pub fn insert(&mut self, text: &str) {
        if self.selected {
            self.clear();
        }
        for c in text.chars().filter(|c| !c.is_control()) {
            if self.len() >= MAX_CHARS {
                break;
            }
            let at = self.byte_index(self.cursor);
            self.text.insert(at, c);
            self.cursor += 1;
        }
    }

    /// The text split at the cursor: before it, the character under it (a space at the end),
    /// and after it; the view draws the middle one reversed.
    pub fn split_at_cursor(&self) -> (String, String, String) {
        let chars: Vec<char> = self.text.chars().collect();
        let before: String = chars[..self.cursor].iter().collect();
        let under = chars
            .get(self.cursor)
            .map_or(" ".to_string(), |c| c.to_string());
        let after: String = chars
            .get(self.cursor + 1..)
            .map_or(String::new(), |rest| rest.iter().collect());
        (before, under, after)
    }

    fn len(&self) -> usize {
        self.text.chars().count()
    }

    fn clear(&mut self) {
        self.text.clear();
        self.cursor = 0;
        self.selected = false;
    }

    fn byte_index(&self, chars: usize) -> usize {
        self.text
            .char_indices()
            .nth(chars)
            .map_or(self.text.len(), |(i, _)| i)
    }

    fn remove(&mut self, from: usize, to: usize) {
        let (a, b) = (self.byte_index(from), self.byte_index(to));
        self.text.replace_range(a..b, "");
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
        editor.key(key(KeyCode::End, KeyModifiers::NONE)); // keep the text, edit at its end
        for c in ['a', 'b'] {
            assert_eq!(
                editor.key(key(KeyCode::Char(c), KeyModifiers::NONE)),
                Typed::Text
            );
        }
        assert_eq!(editor.text, format!("{}a", "x".repeat(MAX_CHARS - 1)));
        editor.key(key(KeyCode::Char('k'), KeyModifiers::CONTROL));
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

    fn typed(editor: &mut Editor, text: &str) {
        for c in text.chars() {
            editor.key(key(KeyCode::Char(c), KeyModifiers::NONE));
        }
    }

    #[test]
    fn the_first_key_typed_replaces_the_value_and_cursor_keys_keep_it() {
        let mut editor = Editor::new("50".into());
        typed(&mut editor, "30");
        assert_eq!(editor.text, "30", "type-over, not 5030");
        let mut editor = Editor::new("50".into());
        editor.key(key(KeyCode::Home, KeyModifiers::NONE));
        typed(&mut editor, "1");
        assert_eq!(editor.text, "150");
        editor.key(key(KeyCode::End, KeyModifiers::NONE));
        editor.key(key(KeyCode::Left, KeyModifiers::NONE));
        editor.key(key(KeyCode::Backspace, KeyModifiers::NONE));
        assert_eq!(editor.text, "10");
        editor.key(key(KeyCode::Delete, KeyModifiers::NONE));
        assert_eq!(editor.text, "1");
        assert_eq!(
            editor.split_at_cursor(),
            ("1".into(), " ".into(), String::new())
        );
    }

    #[test]
    fn ctrl_u_and_ctrl_w_delete_before_the_cursor_and_paste_inserts() {
        let mut editor = Editor::new("4 m".into());
        editor.key(key(KeyCode::End, KeyModifiers::NONE));
        editor.key(key(KeyCode::Char('w'), KeyModifiers::CONTROL));
        assert_eq!(editor.text, "4 ");
        editor.insert("60cm\n");
        assert_eq!(editor.text, "4 60cm");
        editor.key(key(KeyCode::Left, KeyModifiers::NONE));
        editor.key(key(KeyCode::Left, KeyModifiers::NONE));
        editor.key(key(KeyCode::Char('u'), KeyModifiers::CONTROL));
        assert_eq!(editor.text, "cm");
        assert_eq!(editor.cursor, 0);
        // A digit typed on a field opens an editor holding just that digit.
        let editor = Editor::typed('7');
        assert_eq!(
            (editor.text.as_str(), editor.cursor, editor.selected),
            ("7", 1, false)
        );
    }
}
