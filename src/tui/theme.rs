//! Colours and emphasis, and what the terminal can show. With `NO_COLOR` set
//! (<https://no-color.org>) every distinction is made with bold, underline and reverse video
//! instead, so focus and selection stay visible.
//!
//! Only the 16 basic colours are used (their codes are the ones every terminal and every
//! terminal theme maps), so that the palette follows the user's terminal theme. Secondary text
//! is grey on the dark palette (the default) and dark grey only on the light one: dark grey on
//! a dark background is hard to read, the more so over SSH on a dimmed screen.

use ratatui::style::{Color, Modifier, Style};
use ratatui::symbols::Marker;

/// The palette: for a dark terminal background (the default) or a light one.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Palette {
    /// Light text on a dark background.
    #[default]
    Dark,
    /// Dark text on a light background.
    Light,
}

impl Palette {
    /// Every palette, by name.
    pub const NAMES: &str = "dark, light";
}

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
    /// The colour theme for a dark background, or the monochrome one when `no_color` is true.
    pub fn new(no_color: bool, ascii: bool) -> Self {
        Theme::with_palette(Palette::Dark, no_color, ascii)
    }

    /// The colour theme of a palette, or the monochrome one when `no_color` is true.
    pub fn with_palette(palette: Palette, no_color: bool, ascii: bool) -> Self {
        // Secondary text must stay readable: grey on dark, dark grey on light backgrounds.
        let (secondary, faint) = match palette {
            Palette::Dark => (Color::Gray, Color::DarkGray),
            Palette::Light => (Color::DarkGray, Color::Gray),
        };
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
                // Borders are not text: the fainter grey keeps them in the background.
                border: Style::new().fg(faint),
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
                dim: Style::new().fg(secondary),
                key: Style::new().fg(Color::Cyan).add_modifier(Modifier::BOLD),
                signals: [
                    Style::new().fg(Color::LightYellow),
                    Style::new().fg(Color::LightMagenta),
                    Style::new().fg(Color::LightGreen),
                    Style::new().fg(Color::LightBlue),
                ],
                road: Style::new().fg(secondary),
                marker,
                other_marker,
                vehicles: [
                    Style::new().fg(Color::LightYellow),
                    Style::new().fg(Color::LightGreen),
                    Style::new().fg(Color::LightMagenta),
                    Style::new().fg(Color::LightBlue),
                    Style::new().fg(Color::LightRed),
                    Style::new().fg(Color::LightCyan),
                    Style::new().fg(match palette {
                        Palette::Dark => Color::White,
                        Palette::Light => Color::Black,
                    }),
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

/// Whether the terminal can show UTF-8, from the environment: ASCII when the locale is not
/// UTF-8 or the terminal is a console without it.
///
/// The locale is the first of `LC_ALL`, `LC_CTYPE` and `LANG` that is set and not empty (as
/// POSIX orders them); none at all is the POSIX ("C") locale, which is ASCII. It is UTF-8 when
/// its codeset says so (`en_GB.UTF-8`, `C.utf8`). `TERM` `linux` (the Linux console, whose
/// font lacks braille), `vt100`, `vt220` and `dumb` are drawn in ASCII whatever the locale.
pub fn ascii_from_env(
    lc_all: Option<&str>,
    lc_ctype: Option<&str>,
    lang: Option<&str>,
    term: Option<&str>,
) -> bool {
    if let Some(term) = term
        && matches!(term, "linux" | "vt100" | "vt220" | "dumb")
    {
        return true;
    }
    let locale = [lc_all, lc_ctype, lang]
        .into_iter()
        .flatten()
        .find(|value| !value.is_empty());
    match locale {
        Some(locale) => !is_utf8_locale(locale),
        None => true,
    }
}

/// Whether a locale name (`de_DE.UTF-8@euro`, `C.utf8`) has the UTF-8 codeset.
fn is_utf8_locale(locale: &str) -> bool {
    let codeset = locale
        .split_once('.')
        .map_or("", |(_, rest)| rest.split('@').next().unwrap_or(""));
    let codeset = codeset.to_ascii_lowercase().replace('-', "");
    codeset == "utf8"
}

/// [`ascii_from_env`] on this process's environment.
pub fn ascii_detected() -> bool {
    let var = |name: &str| std::env::var(name).ok();
    ascii_from_env(
        var("LC_ALL").as_deref(),
        var("LC_CTYPE").as_deref(),
        var("LANG").as_deref(),
        var("TERM").as_deref(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_utf8_locale_in_a_capable_terminal_draws_unicode() {
        let utf8 = Some("en_GB.UTF-8");
        assert!(!ascii_from_env(None, None, utf8, Some("xterm-256color")));
        assert!(!ascii_from_env(Some("C.utf8"), None, None, Some("screen")));
        assert!(!ascii_from_env(None, Some("de_DE.utf-8@euro"), None, None));
    }

    #[test]
    fn lc_all_wins_over_lc_ctype_which_wins_over_lang() {
        let utf8 = Some("en_US.UTF-8");
        assert!(ascii_from_env(Some("C"), utf8, utf8, None));
        assert!(!ascii_from_env(utf8, Some("POSIX"), Some("C"), None));
        assert!(ascii_from_env(None, Some("en_US.ISO-8859-1"), utf8, None));
        assert!(!ascii_from_env(None, utf8, Some("C"), None));
        // An empty variable counts as unset.
        assert!(!ascii_from_env(Some(""), Some(""), utf8, None));
    }

    #[test]
    fn no_locale_or_a_non_utf8_one_is_ascii() {
        assert!(ascii_from_env(None, None, None, Some("xterm")));
        assert!(ascii_from_env(None, None, Some("C"), Some("xterm")));
        assert!(ascii_from_env(None, None, Some("POSIX"), None));
        assert!(ascii_from_env(None, None, Some("ru_RU.KOI8-R"), None));
        assert!(ascii_from_env(None, None, Some("en_US"), None));
        // `utf8` must be the codeset, not part of a name.
        assert!(ascii_from_env(None, None, Some("utf8_land"), None));
    }

    #[test]
    fn consoles_without_utf8_are_ascii_whatever_the_locale() {
        let utf8 = Some("en_GB.UTF-8");
        for term in ["linux", "vt100", "vt220", "dumb"] {
            assert!(ascii_from_env(utf8, utf8, utf8, Some(term)), "{term}");
        }
        assert!(!ascii_from_env(utf8, None, None, Some("linux-like-xterm")));
    }

    #[test]
    fn secondary_text_is_never_dark_grey_on_the_dark_palette() {
        let dark = Theme::with_palette(Palette::Dark, false, false);
        assert_eq!(dark.dim.fg, Some(Color::Gray));
        let light = Theme::with_palette(Palette::Light, false, false);
        assert_eq!(light.dim.fg, Some(Color::DarkGray));
        // Only the 16 basic colours: the terminal's theme maps them.
        for style in [dark.dim, dark.border, dark.key, dark.error, dark.road]
            .into_iter()
            .chain(dark.signals)
            .chain(dark.vehicles)
        {
            assert!(
                !matches!(style.fg, Some(Color::Rgb(..) | Color::Indexed(_))),
                "{style:?}"
            );
        }
    }
}
