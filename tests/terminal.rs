//! The terminal UI in a real pseudo-terminal: each terminating signal leaves the terminal as the
//! UI found it (raw mode off, main screen, cursor shown) and ends the process by that signal.
#![cfg(unix)]

use std::fs::File;
use std::io::Read;
use std::process::Command;
use std::sync::mpsc::{self, Receiver};
use std::thread;
use std::time::{Duration, Instant};

use nix::sys::termios::{self, LocalFlags};
use ptyprocess::{PtyProcess, Signal, WaitStatus};
use tempfile::TempDir;

/// How long to wait for the first frame and for the end: generous, since the machine may be
/// busy with other builds. A passing run takes a fraction of it.
const PATIENCE: Duration = Duration::from_secs(30);

/// The end of a synchronized update: the UI wraps every frame in one.
const END_OF_FRAME: &[u8] = b"\x1b[?2026l";
const LEAVE_ALTERNATE_SCREEN: &[u8] = b"\x1b[?1049l";
const SHOW_CURSOR: &[u8] = b"\x1b[?25h";

/// `bumpsim` with no arguments in a pseudo-terminal of its own (80 × 24), with a fresh vehicle
/// directory and home, so that it touches no user file.
struct Tui {
    process: PtyProcess,
    /// The terminal's side of the pseudo-terminal, to read its settings.
    master: File,
    output: Receiver<Vec<u8>>,
    seen: Vec<u8>,
    _home: TempDir,
}

impl Tui {
    fn start() -> Tui {
        Tui::start_with(&[], &[])
    }

    /// With more arguments and environment variables; the session and the configuration are
    /// in the fresh home (`state/`, `config/`), never the user's.
    fn start_with(args: &[&str], env: &[(&str, &str)]) -> Tui {
        let home = tempfile::tempdir().unwrap();
        let vehicles = home.path().join("vehicles");
        std::fs::create_dir(&vehicles).unwrap();
        let mut command = Command::new(env!("CARGO_BIN_EXE_bumpsim"));
        command
            .arg("--vehicles-dir")
            .arg(&vehicles)
            // A core dump after SIGQUIT (where core files are enabled) lands here.
            .current_dir(home.path())
            .env("HOME", home.path())
            .env("XDG_CONFIG_HOME", home.path().join("config"))
            .env("XDG_STATE_HOME", home.path())
            .env("BUMPSIM_STATE_DIR", home.path().join("state"))
            .env("TERM", "xterm-256color")
            .env_remove("BUMPSIM_CONFIG")
            .env_remove("NO_COLOR")
            .args(args)
            .envs(env.iter().copied());
        let process = PtyProcess::spawn(command).unwrap();
        let mut reader = process.get_raw_handle().unwrap();
        let master = process.get_raw_handle().unwrap();
        let (chunks, output) = mpsc::channel();
        thread::spawn(move || {
            let mut buffer = [0; 4096];
            // Linux reports the end (every copy of the other side closed) as an error.
            while let Ok(n @ 1..) = reader.read(&mut buffer) {
                if chunks.send(buffer[..n].to_vec()).is_err() {
                    return;
                }
            }
        });
        Tui {
            process,
            master,
            output,
            seen: Vec::new(),
            _home: home,
        }
    }

    /// Reads until the output contains `wanted`; false if it ended or took too long.
    fn wait_for(&mut self, wanted: &[u8]) -> bool {
        let give_up = Instant::now() + PATIENCE;
        while !contains(&self.seen, wanted) {
            let Some(left) = give_up.checked_duration_since(Instant::now()) else {
                return false;
            };
            match self.output.recv_timeout(left) {
                Ok(chunk) => self.seen.extend(chunk),
                Err(_) => return false,
            }
        }
        true
    }

    /// Reads until the output ends; false if it took too long.
    fn wait_for_end(&mut self) -> bool {
        let give_up = Instant::now() + PATIENCE;
        loop {
            let Some(left) = give_up.checked_duration_since(Instant::now()) else {
                return false;
            };
            match self.output.recv_timeout(left) {
                Ok(chunk) => self.seen.extend(chunk),
                Err(mpsc::RecvTimeoutError::Disconnected) => return true,
                Err(mpsc::RecvTimeoutError::Timeout) => return false,
            }
        }
    }

    /// The terminal is in canonical (line) mode, as it is when no program has it in raw mode.
    fn is_canonical(&self) -> bool {
        use std::os::fd::AsRawFd;
        let settings = termios::tcgetattr(self.master.as_raw_fd()).unwrap();
        settings.local_flags.contains(LocalFlags::ICANON)
    }

    /// The end of the output so far, with escape characters visible, for failure messages.
    fn printable(&self) -> String {
        let tail = &self.seen[self.seen.len().saturating_sub(400)..];
        format!(
            "{} bytes, ending {}",
            self.seen.len(),
            String::from_utf8_lossy(tail).escape_debug()
        )
    }
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

fn assert_restored_and_ended_by(signal: Signal) {
    let mut tui = Tui::start();
    assert!(
        tui.wait_for(END_OF_FRAME),
        "no frame drawn: {}",
        tui.printable()
    );
    assert!(!tui.is_canonical(), "the UI runs in raw mode");
    tui.process.signal(signal).unwrap();
    assert!(
        tui.wait_for_end(),
        "still running {PATIENCE:?} after {signal}: {}",
        tui.printable()
    );
    let restore = [LEAVE_ALTERNATE_SCREEN, SHOW_CURSOR].concat();
    assert!(
        tui.seen.ends_with(&restore),
        "after {signal} the output ends without leaving the alternate screen and showing the \
         cursor: {}",
        tui.printable()
    );
    assert!(tui.is_canonical(), "raw mode is off after {signal}");
    // The session is kept on a hang-up or a kill as on a quit.
    let session = tui._home.path().join("state").join("session.toml");
    assert!(session.is_file(), "no session written after {signal}");
    match tui.process.wait().unwrap() {
        WaitStatus::Signaled(_, by, _) => assert_eq!(by, signal),
        WaitStatus::Exited(_, code) => assert_eq!(code, 128 + signal as i32, "after {signal}"),
        other => panic!("after {signal}: {other:?}"),
    }
}

#[test]
fn sigterm_restores_the_terminal_and_ends_the_process_by_sigterm() {
    assert_restored_and_ended_by(Signal::SIGTERM);
}

#[test]
fn sighup_restores_the_terminal_and_ends_the_process_by_sighup() {
    assert_restored_and_ended_by(Signal::SIGHUP);
}

/// Ctrl-C in raw mode is a key (which quits); this is `kill -INT`.
#[test]
fn sigint_restores_the_terminal_and_ends_the_process_by_sigint() {
    assert_restored_and_ended_by(Signal::SIGINT);
}

#[test]
fn sigquit_restores_the_terminal_and_ends_the_process_by_sigquit() {
    assert_restored_and_ended_by(Signal::SIGQUIT);
}

/// The ordinary way out, for comparison: `q` quits with status 0 and restores the same way.
#[test]
fn quitting_with_q_restores_the_terminal_and_exits_with_success() {
    use std::io::Write;
    let mut tui = Tui::start();
    assert!(
        tui.wait_for(END_OF_FRAME),
        "no frame drawn: {}",
        tui.printable()
    );
    tui.master.write_all(b"q").unwrap();
    assert!(tui.wait_for_end(), "still running: {}", tui.printable());
    assert!(
        tui.seen
            .ends_with(&[LEAVE_ALTERNATE_SCREEN, SHOW_CURSOR].concat()),
        "{}",
        tui.printable()
    );
    assert!(tui.is_canonical());
    assert!(matches!(
        tui.process.wait().unwrap(),
        WaitStatus::Exited(_, 0)
    ));
}

/// The session is written on quit into the state directory (BUMPSIM_STATE_DIR).
#[test]
fn quitting_writes_the_session_into_the_state_directory() {
    use std::io::Write;
    let mut tui = Tui::start();
    assert!(tui.wait_for(END_OF_FRAME), "{}", tui.printable());
    tui.master.write_all(b"k").unwrap(); // A
    tui.master.write_all(b"q").unwrap();
    assert!(tui.wait_for_end(), "still running: {}", tui.printable());
    assert!(matches!(
        tui.process.wait().unwrap(),
        WaitStatus::Exited(_, 0)
    ));
    let session = tui._home.path().join("state").join("session.toml");
    let text = std::fs::read_to_string(&session).expect("the session is written on quit");
    assert!(text.contains("category = \"A\""), "{text}");
    // The platform's own state directory (here, the fresh home) is left alone.
    assert!(!tui._home.path().join("bumpsim").exists());
}

/// A configuration error stops bumpsim before it takes the terminal, naming the key and line.
#[test]
fn a_bad_configuration_is_refused_with_its_key_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("config.toml");
    std::fs::write(&config, "mouse = true\nvehicel = \"C\"\n").unwrap();
    let mut tui = Tui::start_with(&["--config", config.to_str().unwrap()], &[]);
    assert!(tui.wait_for_end(), "still running: {}", tui.printable());
    let text = String::from_utf8_lossy(&tui.seen).into_owned();
    assert!(text.contains("config.toml:2:"), "{text}");
    assert!(text.contains("vehicel"), "{text}");
    assert!(matches!(
        tui.process.wait().unwrap(),
        WaitStatus::Exited(_, 2)
    ));
}

/// The mouse is taken only with --mouse, and given back on quit.
#[test]
fn the_mouse_is_taken_only_when_asked_for() {
    use std::io::Write;
    const MOUSE_ON: &[u8] = b"\x1b[?1000h";
    const MOUSE_OFF: &[u8] = b"\x1b[?1000l";
    for (args, wanted) in [(&[][..], false), (&["--mouse"][..], true)] {
        let mut tui = Tui::start_with(args, &[]);
        assert!(tui.wait_for(END_OF_FRAME), "{}", tui.printable());
        tui.master.write_all(b"q").unwrap();
        assert!(tui.wait_for_end(), "{}", tui.printable());
        assert_eq!(contains(&tui.seen, MOUSE_ON), wanted, "{args:?}");
        assert_eq!(contains(&tui.seen, MOUSE_OFF), wanted, "{args:?}");
    }
}
