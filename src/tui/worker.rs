//! The simulator thread. The UI sends it requests tagged with a generation number and never
//! waits for it; the worker skips to the newest queued request, computes it, and sends the
//! outcome back on the UI's event channel, where stale generations are dropped. A long job
//! (a sweep) reports its progress and stops early once a newer request is queued.
//!
//! No job can hold the worker up: a supervisor thread hands requests to a compute thread one at
//! a time, and when a newer request has been waiting while the running job has been going for
//! longer than [`DEADLINE`] (a job that does not stop when told, such as a numerical routine
//! that never returns), it leaves that thread behind and starts a fresh one for the newer
//! request. Rust cannot kill a thread; an abandoned one finishes on its own, or never, and what
//! it sends then is dropped as stale.

use std::panic::{self, AssertUnwindSafe};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::thread;
use std::time::{Duration, Instant};

use crate::model::assess::Assessment;
use crate::model::response::Response;
use crate::model::scenario::Scenario;
use crate::model::simulate::Simulator;
use crate::model::studies::design::{self, DesignOutcome, DesignRequest};
use crate::model::studies::full::FullSweepPoint;
use crate::model::studies::map::{self, Map, MapAxis};
use crate::model::studies::run::Run;
use crate::model::studies::sensitivity::{self, Sensitivity};
use crate::model::studies::sweep::{self, FirstCrossings, SweepCase, SweepPoint, SweepVariable};
use crate::model::studies::validation::{self, MeasuredCase, ModelOptions, ValidationReport};
use crate::model::vehicle::Vehicle;

/// Name of the worker thread (the panic hook recognises it by this name).
pub const THREAD_NAME: &str = "bumpsim-simulator";

/// An analysis beyond the plain simulation, for the sweep and sensitivity views.
#[derive(Debug, Clone, PartialEq)]
pub enum Analysis {
    /// The shown vehicles on the full vehicle model (`M`): one full-vehicle scenario each, run
    /// as `bumpsim run --model full` runs it.
    Full(Vec<crate::model::fullcar::FullScenario>),
    /// Peaks over a range of one input, one list of cases per vehicle.
    Sweep {
        /// The swept input.
        variable: SweepVariable,
        /// The cases of each vehicle.
        cases: Vec<Vec<SweepCase>>,
        /// With the full vehicle on (`M`): how the bump lies across the road and the
        /// crossing's offset, each case run on four wheels as `bumpsim sweep --model full`.
        full: Option<FullLayout>,
    },
    /// Sensitivity of the peaks to every input of one scenario.
    Sensitivity {
        /// The scenario.
        scenario: Scenario,
        /// Relative step.
        step: f64,
    },
    /// A design map: every metric of the selected vehicle's runs over a grid of two bump
    /// dimensions (as `bumpsim map`), and the design search over the same grid for the fleet
    /// (as `bumpsim design`).
    Design {
        /// The selected vehicle's scenario: its bump and speed are the map's base.
        scenario: Scenario,
        /// The horizontal axis.
        x: MapAxis,
        /// The vertical axis.
        y: MapAxis,
        /// The design search over the same two dimensions (free in the order x, y).
        request: Box<DesignRequest>,
    },
    /// The measured cases of a validation table, simulated with one vehicle.
    Validation {
        /// The cases.
        cases: Vec<MeasuredCase>,
        /// The vehicle.
        vehicle: Vehicle,
        /// Profile, step and low-pass.
        options: ModelOptions,
    },
}

/// The full vehicle's choices a sweep keeps: the bump across the road and the offset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullLayout {
    /// How the bump extends across the road.
    pub lateral: crate::model::road::Lateral,
    /// The vehicle's centre line minus the bump's, left positive (m).
    pub offset_m: f64,
}

/// What an analysis produced.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisResult {
    /// One full-vehicle run per scenario, in order.
    Full(Vec<crate::model::studies::full::FullRunOutcome>),
    /// One list of points per vehicle, as requested, and where each vehicle's sweep first
    /// leaves the road and first strikes a stop; with the full vehicle also each point's
    /// wheels (the points' peaks and verdicts are the full vehicle's, per axle the worse
    /// wheel, as `bumpsim sweep --model full` reports them).
    Sweep(
        Vec<Vec<SweepPoint>>,
        Vec<FirstCrossings>,
        Option<Vec<Vec<FullSweepPoint>>>,
    ),
    /// The sensitivity table.
    Sensitivity(Sensitivity),
    /// The validation report (boxed: it holds a response per case).
    Validation(Box<ValidationReport>),
    /// The map and the design search's outcome.
    Design(Box<Map>, Box<DesignOutcome>),
}

/// Work for the simulator: scenarios to simulate and, optionally, an analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// Simulate each scenario.
    pub scenarios: Vec<Scenario>,
    /// Then run this analysis.
    pub analysis: Option<Analysis>,
}

/// A job and the generation of UI state it was made from.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// Increases with every request; only the newest result is shown.
    pub generation: u64,
    /// What to compute.
    pub job: Job,
}

/// What a job produced.
#[derive(Debug, Clone, PartialEq)]
pub struct JobResult {
    /// One response per scenario, in order.
    pub responses: Vec<Response>,
    /// The tyre loads, safety and comfort of each response, in order.
    pub assessments: Vec<Assessment>,
    /// The analysis, when one was asked for.
    pub analysis: Option<AnalysisResult>,
}

/// The result of a request.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The request's generation.
    pub generation: u64,
    /// The result, or a one-line error message.
    pub result: Result<JobResult, String>,
    /// Time spent computing.
    pub elapsed: Duration,
}

/// What the worker tells the UI.
#[derive(Debug, Clone, PartialEq)]
pub enum Message {
    /// A long job has done `done` of `total` steps.
    Progress {
        /// The request's generation.
        generation: u64,
        /// Steps done.
        done: usize,
        /// Steps in all.
        total: usize,
    },
    /// A request is finished.
    Finished(Box<Outcome>),
    /// The job of `generation` has been running for `after` (at least [`DEADLINE`]) and is
    /// still running; nothing newer is waiting yet.
    Overdue {
        /// The running request's generation.
        generation: u64,
        /// How long it has been running.
        after: Duration,
    },
    /// The job of `generation` had not finished after `after` (at least [`DEADLINE`]) while a
    /// newer request was waiting: its thread was left to itself (whatever it produces later is
    /// stale and dropped) and the newer request runs on a fresh thread.
    Abandoned {
        /// The abandoned request's generation.
        generation: u64,
        /// How long it had been running.
        after: Duration,
    },
}

/// Called during a long job with (done, total); returns false to stop it.
pub type Progress<'a> = &'a mut dyn FnMut(usize, usize) -> bool;

/// The computation behind a job; `Ok(None)` when it was stopped early.
pub type Compute = fn(&mut Simulator, &Job, Progress) -> Result<Option<JobResult>, String>;

/// The computation behind every job: the same library calls the command line makes.
pub fn compute(
    simulator: &mut Simulator,
    job: &Job,
    progress: Progress,
) -> Result<Option<JobResult>, String> {
    // Every number the screen shows is finite, or the status line says why there is none: a
    // verdict is never drawn from a NaN. The same study as `bumpsim run`, without a low-pass.
    let runs = job
        .scenarios
        .iter()
        .map(|scenario| {
            Run {
                scenario: scenario.clone(),
                lowpass_hz: None,
            }
            .run(simulator)
            .map_err(|e| e.to_string())
        })
        .collect::<Result<Vec<_>, _>>()?;
    let (responses, assessments) = runs
        .into_iter()
        .map(|run| (run.response, run.assessment))
        .unzip();
    let analysis = match &job.analysis {
        None => None,
        Some(Analysis::Sweep { cases, full, .. }) => {
            // On every core, a chunk at a time: between chunks the progress is reported and a
            // newer request can stop the sweep.
            const CHUNK: usize = 64;
            let total: usize = cases.iter().map(Vec::len).sum();
            let mut done = 0;
            let mut series = Vec::with_capacity(cases.len());
            let mut crossings = Vec::with_capacity(cases.len());
            let mut wheels = Vec::with_capacity(cases.len());
            for vehicle_cases in cases {
                let mut points = Vec::with_capacity(vehicle_cases.len());
                let mut verdicts = Vec::with_capacity(vehicle_cases.len());
                let mut full_points = Vec::new();
                for chunk in vehicle_cases.chunks(CHUNK) {
                    if !progress(done, total) {
                        return Ok(None);
                    }
                    let computed = match full {
                        None => crate::batch::sweep_points_with_safety(chunk),
                        Some(layout) => full_sweep_points(chunk, *layout).map(|computed| {
                            computed
                                .into_iter()
                                .map(|p| {
                                    let point = SweepPoint {
                                        value: p.value,
                                        peaks: p.peaks,
                                        verdict: p.verdict,
                                    };
                                    full_points.push(p);
                                    (point, sweep::PointSafety::of_verdict(&point.verdict))
                                })
                                .collect()
                        }),
                    }
                    .map_err(|e| e.to_string())?;
                    for (point, safety) in computed {
                        verdicts.push((point.value, safety));
                        points.push(point);
                    }
                    done += chunk.len();
                }
                series.push(points);
                crossings.push(sweep::first_crossings(verdicts));
                wheels.push(full_points);
            }
            crate::finite::ensure_finite("the sweep", &series).map_err(|e| e.to_string())?;
            Some(AnalysisResult::Sweep(
                series,
                crossings,
                full.is_some().then_some(wheels),
            ))
        }
        Some(Analysis::Validation {
            cases,
            vehicle,
            options,
        }) => {
            let report = validation::evaluate(cases, vehicle, options, simulator)
                .map_err(|e| e.to_string())?;
            report.check_finite().map_err(|e| e.to_string())?;
            Some(AnalysisResult::Validation(Box::new(report)))
        }
        Some(Analysis::Design {
            scenario,
            x,
            y,
            request,
        }) => match design_map(scenario, x, y, request, progress)? {
            Some((map, outcome)) => Some(AnalysisResult::Design(map, outcome)),
            None => return Ok(None),
        },
        Some(Analysis::Full(scenarios)) => Some(AnalysisResult::Full(
            full_runs(scenarios).map_err(|e| e.to_string())?,
        )),
        Some(Analysis::Sensitivity { scenario, step }) => {
            let analysis =
                sensitivity::analyse(simulator, scenario, *step).map_err(|e| e.to_string())?;
            crate::finite::ensure_finite("the sensitivity analysis", &analysis)
                .map_err(|e| e.to_string())?;
            Some(AnalysisResult::Sensitivity(analysis))
        }
    };
    Ok(Some(JobResult {
        assessments,
        responses,
        analysis,
    }))
}

/// Each full-vehicle scenario run as `bumpsim run --model full` runs it (without a low-pass),
/// with this thread's cache of discretizations.
fn full_runs(
    scenarios: &[crate::model::fullcar::FullScenario],
) -> crate::error::Result<Vec<crate::model::studies::full::FullRunOutcome>> {
    use crate::model::fullcar::FullSimulator;
    use crate::model::studies::full::FullRun;
    thread_local! {
        static FULL: std::cell::RefCell<FullSimulator> = std::cell::RefCell::new(FullSimulator::new());
    }
    FULL.with(|simulator| {
        let mut simulator = simulator.borrow_mut();
        scenarios
            .iter()
            .map(|full| {
                FullRun {
                    full: full.clone(),
                    lowpass_hz: None,
                }
                .run(&mut simulator)
            })
            .collect()
    })
}

/// The map (a row at a time, so that a newer request stops it between rows) and then the
/// design search over the same grid (one call: its Pareto set and recommendation are over the
/// whole grid; its progress is polled while it runs). `Ok(None)` when stopped.
#[allow(clippy::type_complexity)]
fn design_map(
    scenario: &Scenario,
    x: &MapAxis,
    y: &MapAxis,
    request: &DesignRequest,
    progress: Progress,
) -> Result<Option<(Box<Map>, Box<DesignOutcome>)>, String> {
    let cells = x.values.len() * y.values.len();
    let total = cells * (1 + request.fleet.len());
    let mut rows = Vec::with_capacity(y.values.len());
    for (j, &value) in y.values.iter().enumerate() {
        if !progress(j * x.values.len(), total) {
            return Ok(None);
        }
        let row = MapAxis {
            input: y.input,
            values: vec![value],
        };
        let mut part =
            map::map(scenario, None, x.clone(), row, &|| {}).map_err(|e| e.to_string())?;
        rows.append(&mut part.cells);
    }
    let map = Map {
        vehicle: scenario.vehicle.name.clone(),
        x: x.clone(),
        y: y.clone(),
        cells: rows,
    };
    crate::finite::ensure_finite("the map", &map).map_err(|e| e.to_string())?;
    if !progress(cells, total) {
        return Ok(None);
    }
    let checked = AtomicU64::new(0);
    let mut stopped = false;
    let outcome = thread::scope(|scope| {
        let search = scope.spawn(|| {
            design::design(request, &|| {
                checked.fetch_add(1, Ordering::Relaxed);
            })
        });
        while !search.is_finished() {
            // Told to stop, the search still runs to its end (it cannot be interrupted); its
            // result is then dropped as stale.
            let done = checked.load(Ordering::Relaxed) as usize;
            stopped |= !progress(cells + done.min(total - cells), total);
            thread::sleep(Duration::from_millis(50));
        }
        search
            .join()
            .unwrap_or_else(|payload| panic::resume_unwind(payload))
    })
    .map_err(|e| e.to_string())?;
    if stopped {
        return Ok(None);
    }
    crate::finite::ensure_finite("the design search", &outcome).map_err(|e| e.to_string())?;
    Ok(Some((Box::new(map), Box::new(outcome))))
}

/// Runs a request synchronously, timing it and turning a panic into an error (as the worker
/// does). `None` when the job was stopped by `progress`. Used by the worker thread and by
/// tests that need deterministic frames.
pub fn run_request(
    simulator: &mut Simulator,
    compute: Compute,
    request: &Request,
    progress: Progress,
) -> Option<Outcome> {
    let start = Instant::now();
    let result = panic::catch_unwind(AssertUnwindSafe(|| {
        compute(simulator, &request.job, progress)
    }))
    .unwrap_or_else(|payload| {
        // The simulator's cache may be half-updated: start afresh.
        *simulator = Simulator::new();
        Err(format!(
            "the simulator failed: {}",
            panic_message(payload.as_ref())
        ))
    });
    let result = result.transpose()?;
    Some(Outcome {
        generation: request.generation,
        result,
        elapsed: start.elapsed(),
    })
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// The newer of the request already waiting and a new one: when the user holds a key down,
/// only the last state is worth computing.
pub fn coalesce(waiting: Option<Request>, next: Request) -> Request {
    match waiting {
        Some(waiting) if waiting.generation > next.generation => waiting,
        _ => next,
    }
}

/// How often a long job reports its progress.
const PROGRESS_INTERVAL: Duration = Duration::from_millis(50);

/// How long a job may run while a newer request waits before its thread is abandoned.
pub const DEADLINE: Duration = Duration::from_secs(2);

/// What the supervisor thread receives.
enum Control {
    /// A new request from the UI (boxed: the other variants are small).
    Request(Box<Request>),
    /// The compute thread with this number finished its job (or stopped it early).
    Idle(u64),
    /// The [`Worker`] was dropped.
    Stop,
}

/// Handle to the simulator: a supervisor thread and the compute thread it runs jobs on.
#[derive(Debug)]
pub struct Worker {
    control: Sender<Control>,
    /// Generation of the newest request submitted, read by the compute threads to stop stale
    /// work.
    latest: Arc<AtomicU64>,
}

impl Worker {
    /// Starts the threads. Messages are sent through `deliver`, wrapped into the UI's event
    /// type; the threads end when the `Worker` is dropped or `deliver`'s receiver is gone
    /// (a compute thread after its current job).
    pub fn spawn<E: Send + 'static>(
        deliver: Sender<E>,
        wrap: fn(Message) -> E,
        compute: Compute,
    ) -> std::io::Result<Worker> {
        Worker::spawn_with_deadline(deliver, wrap, compute, DEADLINE)
    }

    /// [`Worker::spawn`] with another deadline than [`DEADLINE`] (for tests).
    pub fn spawn_with_deadline<E: Send + 'static>(
        deliver: Sender<E>,
        wrap: fn(Message) -> E,
        compute: Compute,
        deadline: Duration,
    ) -> std::io::Result<Worker> {
        let (control, inbox) = mpsc::channel::<Control>();
        let latest = Arc::new(AtomicU64::new(0));
        let shared = Shared {
            deliver,
            wrap,
            compute,
            latest: Arc::clone(&latest),
            control: control.clone(),
        };
        let lane = Lane::spawn(&shared, 0)?;
        let supervisor = Supervisor {
            shared,
            deadline,
            lane,
            running: None,
            waiting: None,
        };
        thread::Builder::new()
            .name("bumpsim-supervisor".to_string())
            .spawn(move || supervisor.run(&inbox))?;
        Ok(Worker { control, latest })
    }

    /// Queues a request; never blocks.
    pub fn submit(&self, request: Request) {
        self.latest.fetch_max(request.generation, Ordering::Relaxed);
        // If the threads are gone the UI has already been told (its channel closed); dropping
        // the request is all that is left to do.
        let _ = self.control.send(Control::Request(Box::new(request)));
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        // The supervisor ends at once and the compute thread after its current job. Nothing is
        // joined: a long job must not delay quitting.
        let _ = self.control.send(Control::Stop);
    }
}

/// What the supervisor and every compute thread need.
struct Shared<E> {
    deliver: Sender<E>,
    wrap: fn(Message) -> E,
    compute: Compute,
    latest: Arc<AtomicU64>,
    control: Sender<Control>,
}

impl<E> Shared<E> {
    /// Sends a message to the UI; false when the UI is gone.
    fn tell(&self, message: Message) -> bool {
        self.deliver.send((self.wrap)(message)).is_ok()
    }
}

/// A compute thread, as the supervisor sees it.
struct Lane {
    /// Numbers the threads, so that a late word from an abandoned one is recognised.
    id: u64,
    /// Dropping it ends the thread once its job is done.
    jobs: Sender<Request>,
}

impl Lane {
    fn spawn<E: Send + 'static>(shared: &Shared<E>, id: u64) -> std::io::Result<Lane> {
        let (jobs, inbox) = mpsc::channel::<Request>();
        let deliver = shared.deliver.clone();
        let wrap = shared.wrap;
        let compute = shared.compute;
        let newest = Arc::clone(&shared.latest);
        let control = shared.control.clone();
        thread::Builder::new()
            .name(THREAD_NAME.to_string())
            .spawn(move || {
                let mut simulator = Simulator::new();
                while let Ok(request) = inbox.recv() {
                    let generation = request.generation;
                    let mut last_report = Instant::now();
                    let mut progress = |done: usize, total: usize| {
                        if newest.load(Ordering::Relaxed) > generation {
                            return false;
                        }
                        if last_report.elapsed() >= PROGRESS_INTERVAL {
                            last_report = Instant::now();
                            let _ = deliver.send(wrap(Message::Progress {
                                generation,
                                done,
                                total,
                            }));
                        }
                        true
                    };
                    let outcome = run_request(&mut simulator, compute, &request, &mut progress);
                    // The supervisor first: once the UI has the outcome, a request it sends
                    // must find this thread free, not overdue.
                    if control.send(Control::Idle(id)).is_err() {
                        return;
                    }
                    if let Some(outcome) = outcome
                        && deliver
                            .send(wrap(Message::Finished(Box::new(outcome))))
                            .is_err()
                    {
                        return;
                    }
                }
            })?;
        Ok(Lane { id, jobs })
    }
}

/// The job on the current compute thread.
struct Running {
    generation: u64,
    started: Instant,
    /// The UI has been told that it is overdue.
    told: bool,
}

/// Hands requests to the compute thread one at a time (the newest waiting one), and replaces a
/// thread whose job overruns the deadline while something newer waits.
struct Supervisor<E> {
    shared: Shared<E>,
    deadline: Duration,
    lane: Lane,
    running: Option<Running>,
    /// The newest request not yet handed out: requests that arrive while a job runs coalesce
    /// here.
    waiting: Option<Request>,
}

impl<E: Send + 'static> Supervisor<E> {
    fn run(mut self, inbox: &Receiver<Control>) {
        loop {
            let received = match self.wake_at() {
                None => inbox.recv().map_err(|_| RecvTimeoutError::Disconnected),
                Some(at) => inbox.recv_timeout(at.saturating_duration_since(Instant::now())),
            };
            match received {
                Err(RecvTimeoutError::Disconnected) | Ok(Control::Stop) => return,
                // The running job's deadline: `step` sees to it.
                Err(RecvTimeoutError::Timeout) => {}
                Ok(Control::Request(request)) => {
                    self.waiting = Some(coalesce(self.waiting.take(), *request));
                }
                // A late word from an abandoned thread changes nothing.
                Ok(Control::Idle(lane)) => {
                    if lane == self.lane.id {
                        self.running = None;
                    }
                }
            }
            if !self.step() {
                return;
            }
        }
    }

    /// When the running job passes the deadline, if that matters (something waits, or the UI
    /// has not been told yet).
    fn wake_at(&self) -> Option<Instant> {
        let running = self.running.as_ref()?;
        if self.waiting.is_some() || !running.told {
            // Far beyond what an `Instant` can hold: never.
            running.started.checked_add(self.deadline)
        } else {
            None
        }
    }

    /// Tells of an overdue job, abandons it if something newer waits, and starts the waiting
    /// request when the compute thread is free. False when the UI is gone.
    fn step(&mut self) -> bool {
        if let Some(running) = &mut self.running {
            let after = running.started.elapsed();
            if after >= self.deadline {
                let generation = running.generation;
                if self.waiting.is_some() {
                    if !self.shared.tell(Message::Abandoned { generation, after }) {
                        return false;
                    }
                    self.running = None;
                    if !self.replace_lane() {
                        return false;
                    }
                } else if !running.told {
                    running.told = true;
                    if !self.shared.tell(Message::Overdue { generation, after }) {
                        return false;
                    }
                }
            }
        }
        if self.running.is_none()
            && let Some(request) = self.waiting.take()
        {
            let generation = request.generation;
            if self.lane.jobs.send(request).is_err() {
                // The compute thread ended: the UI's channel is closed.
                return false;
            }
            self.running = Some(Running {
                generation,
                started: Instant::now(),
                told: false,
            });
        }
        true
    }

    /// Leaves the current compute thread to itself and starts another. If no thread can be
    /// started, the waiting request fails with that message instead. False when the UI is gone.
    fn replace_lane(&mut self) -> bool {
        match Lane::spawn(&self.shared, self.lane.id + 1) {
            Ok(lane) => {
                self.lane = lane;
                true
            }
            Err(e) => {
                let Some(request) = self.waiting.take() else {
                    return true;
                };
                self.shared.tell(Message::Finished(Box::new(Outcome {
                    generation: request.generation,
                    result: Err(format!("cannot start a simulator thread: {e}")),
                    elapsed: Duration::ZERO,
                })))
            }
        }
    }
}

/// A chunk of a sweep's cases on the full vehicle, on every core: each case's scenario
/// across the road as `layout` says, run as `bumpsim sweep --model full` runs a point.
fn full_sweep_points(
    chunk: &[SweepCase],
    layout: FullLayout,
) -> crate::error::Result<Vec<FullSweepPoint>> {
    use rayon::prelude::*;
    chunk
        .par_iter()
        .map_init(
            crate::model::fullcar::FullSimulator::new,
            |simulator, case| {
                let full = crate::model::fullcar::FullScenario {
                    scenario: case.scenario.clone(),
                    lateral: layout.lateral,
                    offset_m: layout.offset_m,
                };
                crate::model::studies::full::sweep_point(simulator, full, case.value, None)
            },
        )
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::{Bump, ProfileMode};
    use crate::presets;

    fn scenario() -> Scenario {
        Scenario::new(
            presets::vehicle("C").unwrap(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            50.0,
        )
    }

    fn request(generation: u64) -> Request {
        Request {
            generation,
            job: Job {
                scenarios: vec![scenario()],
                analysis: None,
            },
        }
    }

    fn finished(message: Message) -> Option<Outcome> {
        match message {
            Message::Finished(outcome) => Some(*outcome),
            _ => None,
        }
    }

    #[test]
    fn queued_requests_coalesce_to_the_newest() {
        let newest = (2..=6).fold(request(1), |waiting, generation| {
            coalesce(Some(waiting), request(generation))
        });
        assert_eq!(newest.generation, 6);
        assert_eq!(coalesce(Some(request(7)), request(3)).generation, 7);
        assert_eq!(coalesce(None, request(3)).generation, 3);
    }

    fn slow(
        simulator: &mut Simulator,
        job: &Job,
        progress: Progress,
    ) -> Result<Option<JobResult>, String> {
        thread::sleep(Duration::from_millis(30));
        compute(simulator, job, progress)
    }

    #[test]
    fn a_burst_of_requests_yields_few_results_ending_with_the_newest() {
        let (tx, rx) = mpsc::channel::<Message>();
        let worker = Worker::spawn(tx, |m| m, slow).unwrap();
        for generation in 1..=20 {
            worker.submit(request(generation));
        }
        let mut seen = Vec::new();
        while let Ok(message) = rx.recv_timeout(Duration::from_secs(10)) {
            let Some(outcome) = finished(message) else {
                continue;
            };
            seen.push(outcome.generation);
            if outcome.generation == 20 {
                break;
            }
        }
        assert_eq!(seen.last(), Some(&20));
        assert!(seen.len() < 20, "requests were coalesced: {seen:?}");
        assert!(seen.windows(2).all(|w| w[0] < w[1]), "{seen:?}");
    }

    fn exploding(_: &mut Simulator, _: &Job, _: Progress) -> Result<Option<JobResult>, String> {
        panic!("matrix went up in smoke")
    }

    #[test]
    fn a_panic_in_the_computation_becomes_an_error_and_the_worker_goes_on() {
        let (tx, rx) = mpsc::channel::<Message>();
        let worker = Worker::spawn(tx, |m| m, exploding).unwrap();
        worker.submit(request(1));
        let outcome = finished(rx.recv_timeout(Duration::from_secs(10)).unwrap()).unwrap();
        assert_eq!(
            outcome.result,
            Err("the simulator failed: matrix went up in smoke".to_string())
        );
        worker.submit(request(2));
        let outcome = finished(rx.recv_timeout(Duration::from_secs(10)).unwrap()).unwrap();
        assert_eq!(outcome.generation, 2, "the thread survived the panic");
    }

    /// A short deadline, so that the tests of abandonment take a fraction of a second.
    const SHORT: Duration = Duration::from_millis(100);

    /// Far longer than any of these tests needs: only a broken worker waits this long.
    const PATIENCE: Duration = Duration::from_secs(30);

    /// The speed that marks a job that never returns, and one that returns when released.
    const STUCK_KMH: f64 = 13.0;
    const HELD_KMH: f64 = 14.0;

    static RELEASED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

    /// The real computation, except for the marked jobs: one never returns (without using the
    /// processor), the other waits until `RELEASED`. Neither looks at `progress`.
    fn sometimes_stuck(
        simulator: &mut Simulator,
        job: &Job,
        progress: Progress,
    ) -> Result<Option<JobResult>, String> {
        let speed = job.scenarios[0].speed_kmh();
        if is_marked(speed, STUCK_KMH) {
            loop {
                thread::park();
            }
        }
        if is_marked(speed, HELD_KMH) {
            while !RELEASED.load(Ordering::SeqCst) {
                thread::sleep(Duration::from_millis(5));
            }
        }
        compute(simulator, job, progress)
    }

    fn is_marked(speed_kmh: f64, marker_kmh: f64) -> bool {
        (speed_kmh - marker_kmh).abs() < 1e-9
    }

    fn request_at(generation: u64, speed_kmh: f64) -> Request {
        let scenario = Scenario::new(
            presets::vehicle("C").unwrap(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            speed_kmh,
        );
        Request {
            generation,
            job: Job {
                scenarios: vec![scenario],
                analysis: None,
            },
        }
    }

    /// The next message, which must come.
    fn next(rx: &Receiver<Message>) -> Message {
        rx.recv_timeout(PATIENCE).expect("the worker answers")
    }

    /// Messages up to and including the outcome of `generation`, without progress and without
    /// word of overdue jobs (on a busy machine even a quick job can pass a short deadline).
    fn until_finished(rx: &Receiver<Message>, generation: u64) -> Vec<Message> {
        let mut seen = Vec::new();
        loop {
            let message = next(rx);
            if matches!(message, Message::Progress { .. } | Message::Overdue { .. }) {
                continue;
            }
            let done = matches!(&message, Message::Finished(o) if o.generation == generation);
            seen.push(message);
            if done {
                return seen;
            }
        }
    }

    #[test]
    fn a_job_that_never_returns_is_abandoned_and_the_newer_request_answered() {
        let (tx, rx) = mpsc::channel::<Message>();
        let worker = Worker::spawn_with_deadline(tx, |m| m, sometimes_stuck, SHORT).unwrap();
        worker.submit(request_at(1, STUCK_KMH));
        // Nothing newer is waiting: the UI is told once that the job is overdue.
        let Message::Overdue { generation, after } = next(&rx) else {
            panic!("the overdue job is reported")
        };
        assert_eq!(generation, 1);
        assert!(after >= SHORT, "{after:?}");
        worker.submit(request(2));
        let seen = until_finished(&rx, 2);
        assert!(
            matches!(seen[0], Message::Abandoned { generation: 1, after } if after >= SHORT),
            "{seen:?}"
        );
        let Message::Finished(outcome) = &seen[seen.len() - 1] else {
            unreachable!()
        };
        assert!(outcome.result.is_ok(), "{:?}", outcome.result);
        assert_eq!(seen.len(), 2, "nothing else came: {seen:?}");
        // The fresh thread goes on serving; a second stuck job is abandoned in its turn.
        worker.submit(request_at(3, STUCK_KMH));
        worker.submit(request(4));
        let seen = until_finished(&rx, 4);
        assert!(
            seen.iter().all(|m| match m {
                Message::Finished(o) => o.generation == 4,
                Message::Abandoned { generation, .. } => *generation == 3,
                _ => false,
            }),
            "{seen:?}"
        );
    }

    #[test]
    fn requests_that_wait_on_an_overdue_job_coalesce_to_the_newest() {
        let (tx, rx) = mpsc::channel::<Message>();
        let worker = Worker::spawn_with_deadline(tx, |m| m, sometimes_stuck, SHORT).unwrap();
        worker.submit(request_at(1, STUCK_KMH));
        assert!(matches!(next(&rx), Message::Overdue { generation: 1, .. }));
        // The first replaces the overdue job at once and is stuck too; the others wait for it.
        worker.submit(request_at(2, STUCK_KMH));
        for generation in 3..=9 {
            worker.submit(request(generation));
        }
        let seen = until_finished(&rx, 9);
        assert!(
            matches!(seen[0], Message::Abandoned { generation: 1, .. }),
            "{seen:?}"
        );
        assert!(
            seen.iter()
                .any(|m| matches!(m, Message::Abandoned { generation: 2, .. })),
            "{seen:?}"
        );
        let finished: Vec<u64> = seen
            .into_iter()
            .filter_map(finished)
            .map(|o| o.generation)
            .collect();
        assert!(finished.len() < 7, "coalesced: {finished:?}");
        assert!(finished.iter().all(|g| *g >= 3), "{finished:?}");
        assert!(finished.windows(2).all(|w| w[0] < w[1]), "{finished:?}");
    }

    #[test]
    fn an_abandoned_job_that_returns_late_is_told_as_stale_and_the_worker_goes_on() {
        let (tx, rx) = mpsc::channel::<Message>();
        let worker = Worker::spawn_with_deadline(tx, |m| m, sometimes_stuck, SHORT).unwrap();
        worker.submit(request_at(1, HELD_KMH));
        assert!(matches!(next(&rx), Message::Overdue { generation: 1, .. }));
        worker.submit(request(2));
        let seen = until_finished(&rx, 2);
        assert!(matches!(seen[0], Message::Abandoned { generation: 1, .. }));
        RELEASED.store(true, Ordering::SeqCst);
        // Its outcome still comes (the UI drops it by its generation) …
        let late = until_finished(&rx, 1);
        assert_eq!(late.len(), 1, "{late:?}");
        // … and its thread takes no further work: the fresh one does.
        worker.submit(request(3));
        let seen = until_finished(&rx, 3);
        assert_eq!(seen.len(), 1, "{seen:?}");
    }

    fn failing(_: &mut Simulator, job: &Job, _: Progress) -> Result<Option<JobResult>, String> {
        if is_marked(job.scenarios[0].speed_kmh(), STUCK_KMH) {
            return Err("the integration did not converge".to_string());
        }
        Ok(Some(JobResult {
            responses: Vec::new(),
            assessments: Vec::new(),
            analysis: None,
        }))
    }

    #[test]
    fn a_failing_job_is_reported_and_the_next_request_served() {
        let (tx, rx) = mpsc::channel::<Message>();
        let worker = Worker::spawn(tx, |m| m, failing).unwrap();
        worker.submit(request_at(1, STUCK_KMH));
        let outcome = finished(next(&rx)).unwrap();
        assert_eq!(outcome.generation, 1);
        assert_eq!(
            outcome.result,
            Err("the integration did not converge".to_string())
        );
        worker.submit(request(2));
        let outcome = finished(next(&rx)).unwrap();
        assert_eq!(outcome.generation, 2);
        assert!(outcome.result.is_ok());
    }

    #[test]
    fn a_quick_job_is_never_overdue_nor_abandoned() {
        let (tx, rx) = mpsc::channel::<Message>();
        // A deadline no test reaches: quick jobs only ever finish.
        let worker = Worker::spawn_with_deadline(tx, |m| m, failing, PATIENCE).unwrap();
        for generation in 1..=5 {
            worker.submit(request(generation));
            let outcome = finished(next(&rx)).expect("only outcomes");
            assert_eq!(outcome.generation, generation);
        }
    }

    fn sweep_request(generation: u64, points: usize) -> Request {
        let values: Vec<f64> = (0..points)
            .map(|i| 10.0 + 90.0 * i as f64 / (points - 1) as f64)
            .collect();
        let cases =
            crate::model::studies::sweep::scenarios(&scenario(), SweepVariable::Speed, &values)
                .unwrap();
        Request {
            generation,
            job: Job {
                scenarios: vec![scenario()],
                analysis: Some(Analysis::Sweep {
                    variable: SweepVariable::Speed,
                    cases: vec![cases],
                    full: None,
                }),
            },
        }
    }

    #[test]
    fn a_sweep_stops_when_told_and_reports_progress() {
        let mut simulator = Simulator::new();
        let mut calls = Vec::new();
        let mut stop_after_two_chunks = |done: usize, total: usize| {
            calls.push((done, total));
            done < 64
        };
        assert_eq!(
            run_request(
                &mut simulator,
                compute,
                &sweep_request(1, 300),
                &mut stop_after_two_chunks
            ),
            None
        );
        assert_eq!(
            calls,
            vec![(0, 300), (64, 300)],
            "asked before each chunk, stopped after the second"
        );
        let outcome = run_request(
            &mut simulator,
            compute,
            &sweep_request(1, 10),
            &mut |_, _| true,
        )
        .unwrap();
        let Ok(JobResult {
            analysis: Some(AnalysisResult::Sweep(series, _, _)),
            ..
        }) = outcome.result
        else {
            panic!()
        };
        assert_eq!(series[0].len(), 10);
    }

    #[test]
    fn a_newer_request_stops_a_running_sweep() {
        let (tx, rx) = mpsc::channel::<Message>();
        let worker = Worker::spawn(tx, |m| m, compute).unwrap();
        worker.submit(sweep_request(1, 20_000)); // long: seconds of work
        thread::sleep(Duration::from_millis(100));
        worker.submit(request(2));
        let start = Instant::now();
        let outcome = loop {
            if let Some(outcome) = finished(rx.recv_timeout(Duration::from_secs(30)).unwrap()) {
                break outcome;
            }
        };
        assert_eq!(outcome.generation, 2, "the stale sweep produced no outcome");
        assert!(start.elapsed() < Duration::from_secs(5));
    }

    #[test]
    fn compute_runs_the_library_simulation() {
        let mut simulator = Simulator::new();
        let r = request(1);
        let result = compute(&mut simulator, &r.job, &mut |_, _| true)
            .unwrap()
            .unwrap();
        assert_eq!(
            result.responses[0],
            crate::simulate(&r.job.scenarios[0]).unwrap()
        );
    }
}
