//! What the screen has asked the simulator for and what came back: the generation of the
//! newest request, the state it was made for, and the status line's account of it.

use std::time::Duration;

use crate::error::Error;
use crate::model::scenario::Scenario;
use crate::tui::worker::{Analysis, Job, JobResult, Outcome, Request};

/// A duration for the status line, in seconds to a tenth: "2", "0.2", "12.5".
pub fn seconds(duration: Duration) -> String {
    crate::format::trim_float((duration.as_secs_f64() * 10.0).round() / 10.0)
}

/// The simulator's state as the status line reports it.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    /// A request is on its way.
    Computing,
    /// The shown result took this long.
    Done {
        /// Time the worker spent.
        elapsed: Duration,
    },
    /// The last request failed.
    Failed(String),
}

/// What the screen wants computed: the scenarios on screen and the analysis of the tab.
pub type Wanted = (Vec<Scenario>, Option<Analysis>);

/// The UI's side of the worker: every request carries a generation, and only the newest one's
/// messages are taken.
#[derive(Debug)]
pub struct WorkerSync {
    /// Simulator status.
    pub status: Status,
    /// Progress of a long job: (done, total).
    pub progress: Option<(usize, usize)>,
    /// The job being computed has been running this long, past the worker's deadline.
    pub overdue: Option<Duration>,
    /// Generation of the newest request sent.
    latest_generation: u64,
    /// What the newest request was made for: the scenarios and the analysis wanted.
    requested: Option<Wanted>,
    /// The newest request's job as sent (its analysis is left out when already on screen).
    pending: Option<Job>,
}

impl Default for WorkerSync {
    /// Nothing asked yet; the first request is on its way as soon as the UI starts.
    fn default() -> Self {
        WorkerSync {
            status: Status::Computing,
            progress: None,
            overdue: None,
            latest_generation: 0,
            requested: None,
            pending: None,
        }
    }
}

impl WorkerSync {
    /// The request for `wanted` (or `None` when it is already being computed or cannot be:
    /// then the status line says why). An analysis already on screen (`shown`) is not
    /// computed again: a speed sweep does not depend on the current speed, for instance.
    pub fn request(
        &mut self,
        wanted: Result<Wanted, Error>,
        shown: Option<&Analysis>,
    ) -> Option<Request> {
        let desired = match wanted {
            Ok(wanted) => wanted,
            Err(error) => {
                self.status = Status::Failed(error.to_string());
                return None;
            }
        };
        if self.requested.as_ref() == Some(&desired) {
            return None;
        }
        let analysis = desired.1.clone().filter(|a| shown != Some(a));
        let job = Job {
            scenarios: desired.0.clone(),
            analysis,
        };
        self.requested = Some(desired);
        self.latest_generation += 1;
        self.pending = Some(job.clone());
        self.status = Status::Computing;
        self.progress = None;
        self.overdue = None;
        Some(Request {
            generation: self.latest_generation,
            job,
        })
    }

    /// Whether a message of `generation` is about the newest request.
    fn is_latest(&self, generation: u64) -> bool {
        generation == self.latest_generation
    }

    /// A long job's progress.
    pub fn progress(&mut self, generation: u64, done: usize, total: usize) {
        if self.is_latest(generation) {
            self.progress = Some((done, total));
        }
    }

    /// The running job is past the worker's deadline.
    pub fn overdue(&mut self, generation: u64, after: Duration) {
        if self.is_latest(generation) && self.status == Status::Computing {
            self.overdue = Some(after);
        }
    }

    /// Takes a finished request: the job and what it produced when it is the newest and
    /// succeeded. An older outcome is dropped; a failure goes to the status line, and the same
    /// state may then be asked for again.
    pub fn finish(&mut self, outcome: Outcome) -> Option<(Job, JobResult)> {
        if !self.is_latest(outcome.generation) {
            return None;
        }
        self.progress = None;
        self.overdue = None;
        let job = self.pending.clone()?;
        match outcome.result {
            Ok(result) => {
                self.status = Status::Done {
                    elapsed: outcome.elapsed,
                };
                Some((job, result))
            }
            Err(message) => {
                self.status = Status::Failed(message);
                self.requested = None;
                None
            }
        }
    }
}
