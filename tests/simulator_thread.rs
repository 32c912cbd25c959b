//! The UI with the real simulator thread behind it: a job that never returns does not hold the
//! UI up. The status line says so, and the next change of input is computed on a fresh thread.

use std::sync::mpsc::{self, Receiver};
use std::time::Duration;

use bumpsim::Simulator;
use bumpsim::tui::app::{App, Options, Status};
use bumpsim::tui::view;
use bumpsim::tui::worker::{self, Job, JobResult, Message, Progress, Worker};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers};

/// Short, so that the test takes a fraction of a second.
const DEADLINE: Duration = Duration::from_millis(100);

/// Far longer than the test needs: only a broken worker waits this long.
const PATIENCE: Duration = Duration::from_secs(30);

/// The real computation, except that anything with category D never returns (a stand-in for a
/// numerical routine that loops for ever; this one sleeps instead of using the processor).
fn stuck_on_d(
    simulator: &mut Simulator,
    job: &Job,
    progress: Progress,
) -> Result<Option<JobResult>, String> {
    if job.scenarios.iter().any(|s| s.vehicle.name == "D") {
        loop {
            std::thread::park();
        }
    }
    worker::compute(simulator, job, progress)
}

struct Ui {
    app: App,
    worker: Worker,
    messages: Receiver<Message>,
}

impl Ui {
    fn new() -> Ui {
        let (tx, messages) = mpsc::channel();
        let worker = Worker::spawn_with_deadline(tx, |m| m, stuck_on_d, DEADLINE).unwrap();
        let mut ui = Ui {
            app: App::new(Options::default()),
            worker,
            messages,
        };
        let request = ui.app.request();
        ui.submit(request);
        ui
    }

    fn submit(&self, request: Option<worker::Request>) {
        if let Some(request) = request {
            self.worker.submit(request);
        }
    }

    fn press(&mut self, code: KeyCode) {
        let request = self.app.handle_key(KeyEvent {
            code,
            modifiers: KeyModifiers::NONE,
            kind: KeyEventKind::Press,
            state: KeyEventState::NONE,
        });
        self.submit(request);
    }

    /// Takes the worker's messages, as the main loop does, until `done` holds.
    fn until(&mut self, done: impl Fn(&App) -> bool) {
        while !done(&self.app) {
            let message = self
                .messages
                .recv_timeout(PATIENCE)
                .expect("the worker answers");
            self.app.apply_message(message);
        }
    }

    fn status_line(&self) -> String {
        let mut terminal = Terminal::new(TestBackend::new(140, 30)).unwrap();
        terminal
            .draw(|frame| view::render(frame, &self.app))
            .unwrap();
        let text = terminal.backend().to_string();
        text.lines()
            .find(|line| line.contains("computing") || line.contains("done in"))
            .unwrap_or_else(|| panic!("no status line in\n{text}"))
            .to_string()
    }
}

fn is_done(app: &App) -> bool {
    matches!(app.sync.status, Status::Done { .. })
}

#[test]
fn a_job_that_never_returns_is_reported_and_the_next_change_is_computed() {
    let mut ui = Ui::new();
    ui.until(is_done);
    ui.press(KeyCode::Down); // C → D, which never finishes
    ui.until(|app| app.sync.overdue.is_some());
    assert_eq!(ui.app.sync.status, Status::Computing);
    let status = ui.status_line();
    // The seconds are those actually waited (at least the deadline; more on a busy machine).
    assert!(
        status.contains(" still computing after ")
            && status.contains(" s (changing an input abandons it)"),
        "{status}"
    );
    ui.press(KeyCode::Down); // D → E: computed on a fresh thread
    ui.until(is_done);
    assert_eq!(ui.app.vehicle().name, "E");
    assert_eq!(ui.app.simulation.shown.last().unwrap().0.vehicle.name, "E");
    let status = ui.status_line();
    assert!(status.contains("done in"), "{status}");
    assert!(
        status.contains("the previous computation did not finish in ")
            && status.contains(" s and was abandoned"),
        "{status}"
    );
    // And back to D: the same stuck state is asked for again (and abandoned again) rather
    // than taken as already computed.
    ui.press(KeyCode::Up);
    ui.until(|app| app.sync.overdue.is_some());
    ui.press(KeyCode::Up); // D → C
    ui.until(is_done);
    assert_eq!(ui.app.simulation.shown.last().unwrap().0.vehicle.name, "C");
}
