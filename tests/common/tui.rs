//! The terminal UI driven by key events, with the real simulator run synchronously (as the
//! worker would run it) so that every frame is deterministic, rendered into a `TestBackend`.

use std::time::Duration;

use bumpsim::Simulator;
use bumpsim::tui::app::{App, Field, Options};
use bumpsim::tui::view;
use bumpsim::tui::worker::{self, Outcome};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers};

pub struct Harness {
    pub app: App,
    pub simulator: Simulator,
    pub terminal: Terminal<TestBackend>,
    /// What a request runs; a test may swap in one that fails.
    pub compute: worker::Compute,
}

impl Harness {
    /// The app with its default options on a `width` × `height` terminal, its first scenario
    /// computed.
    pub fn new(width: u16, height: u16) -> Harness {
        Harness::with_options(width, height, Options::default())
    }

    pub fn with_options(width: u16, height: u16, options: Options) -> Harness {
        let mut harness = Harness {
            app: App::new(options),
            simulator: Simulator::new(),
            terminal: Terminal::new(TestBackend::new(width, height)).unwrap(),
            compute: worker::compute,
        };
        harness.refresh();
        harness
    }

    /// Computes a request at once, as the worker would, with a fixed duration so that the
    /// status line is the same on every machine.
    pub fn run(&mut self, request: Option<worker::Request>) {
        if let Some(request) = request {
            let outcome =
                worker::run_request(&mut self.simulator, self.compute, &request, &mut |_, _| {
                    true
                })
                .expect("nothing stops a synchronous run");
            self.app.apply(Outcome {
                elapsed: Duration::from_micros(250),
                ..outcome
            });
        }
    }

    /// Runs the app's request for its current inputs (after a test changed them directly).
    pub fn refresh(&mut self) {
        let request = self.app.request();
        self.run(request);
    }

    pub fn press_with(&mut self, code: KeyCode, modifiers: KeyModifiers) {
        let request = self.app.handle_key(KeyEvent {
            code,
            modifiers,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        });
        self.run(request);
    }

    pub fn press(&mut self, code: KeyCode) {
        self.press_with(code, KeyModifiers::NONE);
    }

    /// Presses the key of one character.
    pub fn key(&mut self, c: char) {
        self.press(KeyCode::Char(c));
    }

    pub fn type_text(&mut self, text: &str) {
        for c in text.chars() {
            self.key(c);
        }
    }

    /// Moves the form's cursor down to `field`, opens it, clears it and types `value`.
    pub fn set(&mut self, field: Field, value: &str) {
        while self.app.inputs.field != field {
            self.press(KeyCode::Down);
        }
        self.press(KeyCode::Enter);
        for _ in 0..10 {
            self.press(KeyCode::Backspace);
        }
        self.type_text(value);
        self.press(KeyCode::Enter);
    }

    pub fn frame(&mut self) -> &TestBackend {
        let app = &self.app;
        self.terminal
            .draw(|frame| view::render(frame, app))
            .unwrap();
        self.terminal.backend()
    }

    pub fn text(&mut self) -> String {
        self.frame().to_string()
    }
}
