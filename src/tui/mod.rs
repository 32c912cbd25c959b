//! The terminal UI: a thin front end over the same simulator the command line uses.
//!
//! One loop owns the terminal. Every source of events — keys and resizes from an input
//! thread, results from the simulator thread — feeds one channel; the loop receives, updates
//! the [`app::App`], and redraws only when something changed. Nothing else touches the
//! terminal.
//!
//! SIGTERM, SIGHUP, SIGINT and SIGQUIT arrive on that channel too (from a signal thread): the
//! loop leaves, the terminal is restored, and the process then ends by the same signal, so that
//! its parent sees the usual status (128 + the signal's number in a shell). A second one while
//! the first is being handled ends the process at once, in case the loop is stuck.

pub mod app;
pub mod keys;
pub mod session;
pub mod theme;
pub mod view;
pub mod worker;

use std::io::{self, Write};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, Sender};
use std::thread;

use signal_hook::SigId;
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
use signal_hook::iterator::Signals;

use ratatui::DefaultTerminal;
use ratatui::crossterm::event::{self, Event as TerminalEvent};
use ratatui::crossterm::{cursor, execute, terminal};

use crate::tui::app::{App, Options};
use crate::tui::worker::{Message, Worker};

/// Everything the main loop reacts to.
#[derive(Debug)]
pub enum Event {
    /// A key, resize or other terminal event.
    Terminal(TerminalEvent),
    /// The terminal's input could not be read.
    InputFailed(String),
    /// The simulator reported progress or finished a request.
    Worker(Message),
    /// The process received this terminating signal.
    Signal(i32),
}

/// The signals that end the UI with the terminal restored.
const TERMINATING_SIGNALS: [i32; 4] = [SIGTERM, SIGHUP, SIGINT, SIGQUIT];

/// Why the loop ended.
enum Exit {
    /// The user quit.
    Quit,
    /// A terminating signal arrived.
    Signal(i32),
}

/// Runs the UI until the user quits. The terminal is restored on return, on error, on a panic
/// of the UI thread and on a terminating signal (after which the process ends by that signal);
/// a panic on the simulator thread is reported in the status line.
pub fn run(options: Options) -> io::Result<()> {
    let mut app = App::new(options);
    let (events, inbox) = mpsc::channel::<Event>();
    // Before raw mode, so that no signal can leave the terminal unrestored.
    let signals = SignalHandlers::install(events.clone())?;
    let mut terminal = ratatui::try_init()?;
    // Pasted text arrives as one event, typed into the value being edited.
    let _ = execute!(io::stdout(), event::EnableBracketedPaste);
    // The mouse only when asked for: taking it disables the terminal's own text selection.
    if app.mouse {
        let _ = execute!(io::stdout(), event::EnableMouseCapture);
    }
    install_panic_hook();
    let result = event_loop(&mut terminal, &mut app, events, &inbox, &signals.received);
    let leave = |app: &App| {
        if app.mouse {
            let _ = execute!(io::stdout(), event::DisableMouseCapture);
        }
        let _ = execute!(io::stdout(), event::DisableBracketedPaste);
    };
    // The session is kept however the app ends (a hang-up included): it is the way back.
    let saved = app.save_session();
    match result {
        Ok(Exit::Signal(signal)) => {
            // As `ratatui::restore` and dropping the terminal do, but silent: after a hang-up
            // there may be no terminal left to restore, nor anyone to tell.
            leave(&app);
            let _ = ratatui::try_restore();
            let _ = execute!(io::stdout(), cursor::Show);
            die_by(signal)
        }
        result => {
            leave(&app);
            ratatui::restore();
            drop(signals);
            if let Some(Err(error)) = saved {
                eprintln!(
                    "bumpsim: the session was not saved: {}",
                    crate::format::printable(&error.to_string())
                );
            }
            result.map(|_| ())
        }
    }
}

/// Ends the process by `signal`'s default action, as if no handler had been installed.
fn die_by(signal: i32) -> ! {
    let _ = signal_hook::low_level::emulate_default_handler(signal);
    // Only reached if the signal did not end the process: exit as a shell reports it.
    std::process::exit(128 + signal)
}

/// The handlers of the terminating signals while the UI runs.
struct SignalHandlers {
    /// Set by the first terminating signal (in the handler itself).
    received: Arc<AtomicBool>,
    ids: Vec<SigId>,
    iterator: signal_hook::iterator::Handle,
}

impl SignalHandlers {
    /// Registers the handlers and starts the thread that turns each signal into an event.
    fn install(events: Sender<Event>) -> io::Result<SignalHandlers> {
        let received = Arc::new(AtomicBool::new(false));
        let mut ids = Vec::new();
        for signal in TERMINATING_SIGNALS {
            // Run in this order: the default action if a signal came before, then the mark.
            ids.push(signal_hook::flag::register_conditional_default(
                signal,
                Arc::clone(&received),
            )?);
            ids.push(signal_hook::flag::register(signal, Arc::clone(&received))?);
        }
        let mut signals = Signals::new(TERMINATING_SIGNALS)?;
        let iterator = signals.handle();
        thread::Builder::new()
            .name("bumpsim-signals".into())
            .spawn(move || {
                for signal in signals.forever() {
                    if events.send(Event::Signal(signal)).is_err() {
                        return;
                    }
                }
            })?;
        Ok(SignalHandlers {
            received,
            ids,
            iterator,
        })
    }
}

impl Drop for SignalHandlers {
    /// After a normal quit the signals have their usual effect again.
    fn drop(&mut self) {
        self.iterator.close();
        for id in self.ids.drain(..) {
            signal_hook::low_level::unregister(id);
        }
    }
}

/// Keeps the terminal intact when the simulator thread panics: the worker turns the panic into
/// an error for the status line, so the hook must neither restore the terminal nor print over
/// the screen. A panic anywhere else goes to the previous hook, which restores the terminal.
fn install_panic_hook() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if thread::current().name() == Some(worker::THREAD_NAME) {
            return;
        }
        previous(info);
    }));
}

fn event_loop(
    terminal: &mut DefaultTerminal,
    app: &mut App,
    events: Sender<Event>,
    inbox: &Receiver<Event>,
    signalled: &AtomicBool,
) -> io::Result<Exit> {
    let worker = Worker::spawn(events.clone(), Event::Worker, worker::compute)?;
    spawn_input_thread(events)?;
    if let Some(request) = app.request() {
        worker.submit(request);
    }
    draw(terminal, app)?;
    while !app.should_quit {
        // Block until something happens (no polling, no idle work), then take everything else
        // that is already queued before drawing once.
        let first = match inbox.recv() {
            Ok(event) => event,
            Err(_) => break,
        };
        let mut changed = false;
        for event in std::iter::once(first).chain(drain(inbox)) {
            match event {
                Event::Signal(signal) => return Ok(Exit::Signal(signal)),
                // A hang-up can close the input before its signal is taken off the channel:
                // leave by the signal, which is on its way.
                Event::InputFailed(_) if signalled.load(Ordering::SeqCst) => {}
                event => changed |= handle(event, app, &worker)?,
            }
        }
        if changed && !app.should_quit {
            draw(terminal, app)?;
        }
    }
    Ok(Exit::Quit)
}

fn drain(inbox: &Receiver<Event>) -> Vec<Event> {
    inbox.try_iter().collect()
}

/// Applies one event; returns whether the screen needs a redraw.
fn handle(event: Event, app: &mut App, worker: &Worker) -> io::Result<bool> {
    match event {
        Event::Terminal(TerminalEvent::Key(key)) => {
            if let Some(request) = app.handle_key(key) {
                worker.submit(request);
            }
            Ok(true)
        }
        Event::Terminal(TerminalEvent::Paste(text)) => Ok(app.paste(&text)),
        Event::Terminal(TerminalEvent::Mouse(mouse)) => {
            let size = ratatui::crossterm::terminal::size()?;
            let area = ratatui::layout::Rect::new(0, 0, size.0, size.1);
            let Some(areas) = view::Areas::new(area, app) else {
                return Ok(false);
            };
            let (changed, request) = app.handle_mouse(mouse, &areas);
            if let Some(request) = request {
                worker.submit(request);
            }
            Ok(changed)
        }
        Event::Terminal(TerminalEvent::Resize(..)) => Ok(true),
        Event::Terminal(_) => Ok(false),
        Event::Worker(message) => {
            app.apply_message(message);
            Ok(true)
        }
        Event::InputFailed(message) => Err(io::Error::other(message)),
        Event::Signal(_) => Ok(false),
    }
}

fn spawn_input_thread(events: Sender<Event>) -> io::Result<()> {
    thread::Builder::new()
        .name("bumpsim-input".into())
        .spawn(move || {
            loop {
                let event = match event::read() {
                    Ok(event) => Event::Terminal(event),
                    Err(e) => Event::InputFailed(format!("cannot read the terminal: {e}")),
                };
                let failed = matches!(event, Event::InputFailed(_));
                if events.send(event).is_err() || failed {
                    return;
                }
            }
        })?;
    Ok(())
}

/// Draws one frame inside a synchronized update, so the terminal shows it all at once.
fn draw(terminal: &mut DefaultTerminal, app: &App) -> io::Result<()> {
    execute!(io::stdout(), terminal::BeginSynchronizedUpdate)?;
    terminal.draw(|frame| view::render(frame, app))?;
    execute!(io::stdout(), terminal::EndSynchronizedUpdate)?;
    io::stdout().flush()
}
