//! Progress of a long command on stderr: a bar with the scenarios done, the total, the rate and
//! the time left. It is drawn only when stderr is a terminal, appears once the command has run
//! for [`Progress::DELAY`] (a quick command shows nothing) and is cleared when the command ends,
//! so stdout carries the output alone.

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressState, ProgressStyle};

/// A progress bar for `total` scenarios; safe to advance from every worker thread.
#[derive(Debug)]
pub struct Progress {
    bar: ProgressBar,
    started: Instant,
    /// Whether the bar may be drawn at all (stderr is a terminal).
    drawable: bool,
    shown: AtomicBool,
}

impl Progress {
    /// How long a command runs before its bar appears.
    pub const DELAY: Duration = Duration::from_secs(1);

    /// A bar for `total` scenarios of `what` (`sweep`, `check`), drawn on stderr when it is a
    /// terminal.
    pub fn new(what: &str, total: usize) -> Self {
        Self::with_drawing(what, total, std::io::stderr().is_terminal())
    }

    /// A bar that is never drawn; for tests and for output that is not watched.
    pub fn hidden(what: &str, total: usize) -> Self {
        Self::with_drawing(what, total, false)
    }

    fn with_drawing(what: &str, total: usize, drawable: bool) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::hidden());
        let style = ProgressStyle::with_template(
            "{prefix} [{bar:30}] {human_pos}/{human_len} scenarios, {rate}, {eta} left",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .with_key(
            "rate",
            |state: &ProgressState, w: &mut dyn std::fmt::Write| {
                let _ = write!(w, "{:.0}/s", state.per_sec());
            },
        )
        .progress_chars("=> ");
        bar.set_style(style);
        bar.set_prefix(what.to_string());
        Progress {
            bar,
            started: Instant::now(),
            drawable,
            shown: AtomicBool::new(false),
        }
    }

    /// Counts `n` more scenarios done; shows the bar once the command has run long enough.
    pub fn inc(&self, n: u64) {
        self.bar.inc(n);
        if self.drawable
            && !self.shown.load(Ordering::Relaxed)
            && self.started.elapsed() >= Self::DELAY
            && self
                .shown
                .compare_exchange(false, true, Ordering::Relaxed, Ordering::Relaxed)
                .is_ok()
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            // Redrawn between scenarios too, so the time left moves when scenarios are slow.
            self.bar.enable_steady_tick(Duration::from_millis(250));
        }
    }

    /// Scenarios counted so far.
    pub fn position(&self) -> u64 {
        self.bar.position()
    }

    /// `out` with the bar lifted off the terminal while each write goes through, so that output
    /// to the same terminal never runs into the bar.
    pub fn writer<W: Write>(&self, out: W) -> BarAware<'_, W> {
        BarAware {
            progress: self,
            out,
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}

/// A writer that suspends the bar around every write (see [`Progress::writer`]).
pub struct BarAware<'a, W> {
    progress: &'a Progress,
    out: W,
}

impl<W: Write> Write for BarAware<'_, W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        let out = &mut self.out;
        if self.progress.shown.load(Ordering::Relaxed) {
            self.progress.bar.suspend(|| out.write(buf))
        } else {
            out.write(buf)
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        let out = &mut self.out;
        if self.progress.shown.load(Ordering::Relaxed) {
            self.progress.bar.suspend(|| out.flush())
        } else {
            out.flush()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hidden_bar_counts_and_passes_writes_through() {
        let progress = Progress::hidden("sweep", 10);
        progress.inc(3);
        progress.inc(4);
        assert_eq!(progress.position(), 7);
        let mut text = Vec::new();
        {
            let mut out = progress.writer(&mut text);
            out.write_all(b"row\n").unwrap();
            out.flush().unwrap();
        }
        assert_eq!(text, b"row\n");
        assert!(!progress.shown.load(Ordering::Relaxed));
    }
}
