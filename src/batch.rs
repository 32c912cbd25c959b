//! Many scenarios at once on every core, for the command line: how much work one command may
//! ask for, and sweeps computed a chunk at a time, so that memory stays flat however many points
//! are asked for. Each worker thread keeps its own [`Simulator`] (and so its own cache of
//! discretizations) and one reused response.
//!
//! # What a command may ask for
//! A command's work is counted before anything is simulated, in *work units*: one unit is one
//! time step of the paper's model (point contact, linear tyre) on the bump, about 30 ns of one
//! core on the 2-core machine these limits were measured on (a step off the bump costs about a
//! fifth of that). The unilateral tyre, the low-pass filter, the enveloping tyre and the paper's
//! chords cost more, as measured with `bumpsim sweep` (see [`work_units`]). The estimate errs on
//! the high side: at [`MAX_WORK_UNITS`] a command takes at most about 2.5 minutes on 2 cores, and
//! most sweeps far less.

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::model::assess::Assessment;
use crate::model::contact::TyreContact;
use crate::model::filter::Lowpass;
use crate::model::response::Response;
use crate::model::road::ProfileMode;
use crate::model::scenario::{MAX_SAMPLES, Scenario};
use crate::model::simulate::Simulator;
use crate::model::studies::sweep::{self, PointSafety, SweepCase, SweepPoint, SweepVariable};

/// Most vehicles one command takes (`--vehicles` of `compare`, `sweep` and `check`).
pub const MAX_VEHICLES: usize = 64;
/// Most scenarios one sweep may simulate: vehicles × points. At about 7 000 scenarios a second
/// per core (4 vehicles over a 0.9 m bump from 10 to 110 km/h) that is a bit over a minute on 2
/// cores.
pub const MAX_SCENARIOS: usize = 1_000_000;
/// Most work one command may ask for, in work units (see [`work_units`]): about 300 s of one
/// core at the estimate's worst.
pub const MAX_WORK_UNITS: f64 = 1e10;
/// Most samples `compare` may hold at once: it keeps every vehicle's whole run for its report.
/// Four runs of the longest a scenario may be ([`MAX_SAMPLES`]) fit, about 600 MB.
pub const MAX_HELD_SAMPLES: usize = 4 * MAX_SAMPLES;
/// Scenarios a sweep computes together (on every core) before their rows are written.
pub const CHUNK_SCENARIOS: usize = 4096;

/// Work units of every scenario: setting it up (its road profile, its discretization looked up).
const UNITS_PER_SCENARIO: f64 = 100.0;
/// Per chord of the paper's discretization, built for every run (≈ 30–95 ns a chord measured).
const UNITS_PER_CHORD: f64 = 3.0;
/// Per time step: the paper's model (≈ 31 ns a step on the bump, 5–8 ns off it).
const UNITS_PER_STEP: f64 = 1.0;
/// Added per time step by the unilateral tyre (≈ 25–40 ns measured).
const UNILATERAL_UNITS_PER_STEP: f64 = 2.0;
/// Added per time step by reading safety and comfort off the run (tyre loads, the stop
/// margins, the Wk filter and the running r.m.s.): a sweep that reads them takes about twice
/// as long as one that reads only the peaks (`bumpsim sweep` over 4 vehicles, 0.9 m × 10 cm,
/// 10–110 km/h every 0.5 km/h: 0.73 s of CPU against 0.35 s).
const ASSESSMENT_UNITS_PER_STEP: f64 = 1.0;
/// Added per time step by the low-pass filter (≈ 6–10 ns measured).
const LOWPASS_UNITS_PER_STEP: f64 = 1.0;
/// Added per time step and wheel on the bump by the enveloping tyre (≈ 1.1–1.2 µs measured:
/// the rigid circle searches the profile under the tyre at every step).
const ENVELOPING_UNITS_PER_WHEEL_STEP: f64 = 50.0;

/// The estimated work of one scenario in work units (see the module's documentation); the
/// scenario is checked as [`Scenario::validate`] checks it.
pub fn work_units(scenario: &Scenario, lowpass_hz: Option<f64>) -> Result<f64> {
    let timing = scenario.run_timing()?;
    let steps = timing.samples as f64;
    let mut per_step = UNITS_PER_STEP;
    if scenario.tyre_contact == TyreContact::Unilateral {
        per_step += UNILATERAL_UNITS_PER_STEP;
    }
    if lowpass_hz.is_some() {
        per_step += LOWPASS_UNITS_PER_STEP;
    }
    let mut units = UNITS_PER_SCENARIO + steps * per_step;
    if let ProfileMode::Paper { points_per_half } = scenario.profile {
        units += UNITS_PER_CHORD * 2.0 * f64::from(points_per_half);
    }
    if scenario.enveloping {
        let e = timing.events;
        let on_bump_s = (e.front_off_s - e.front_on_s) + (e.rear_off_s - e.rear_on_s);
        let wheel_steps = (on_bump_s / timing.time_step_s).min(2.0 * steps);
        units += ENVELOPING_UNITS_PER_WHEEL_STEP * wheel_steps;
    }
    Ok(units)
}

/// [`work_units`] of a scenario whose safety and comfort are read too (`run`, `compare`,
/// `check`, each point of a sweep).
pub fn assessed_work_units(scenario: &Scenario, lowpass_hz: Option<f64>) -> Result<f64> {
    let samples = scenario.run_timing()?.samples as f64;
    Ok(work_units(scenario, lowpass_hz)? + ASSESSMENT_UNITS_PER_STEP * samples)
}

/// Refuses a list of more than [`MAX_VEHICLES`] vehicles; `flag` is the option that gave it.
pub fn check_vehicle_count(flag: &str, count: usize) -> Result<()> {
    if count > MAX_VEHICLES {
        return Err(Error::input(
            "vehicles",
            format!(
                "{flag} lists {count} vehicles, more than the limit of {MAX_VEHICLES}; split the list over several runs"
            ),
        ));
    }
    Ok(())
}

/// Refuses a sweep of more than [`MAX_SCENARIOS`] scenarios (vehicles × points), before any
/// of them is built.
pub fn check_sweep_size(vehicles: usize, variable: SweepVariable, points: usize) -> Result<()> {
    let scenarios = vehicles.saturating_mul(points);
    if scenarios > MAX_SCENARIOS {
        let flag = variable.name();
        return Err(Error::input(
            "sweep",
            format!(
                "{vehicles} vehicles × {points} {flag} values (--vehicles × --{flag}) is {scenarios} scenarios, more than the limit of {MAX_SCENARIOS}; use fewer vehicles or a coarser --{flag} step"
            ),
        ));
    }
    Ok(())
}

/// Refuses work above [`MAX_WORK_UNITS`]; `field` names the command and `advice` what to give
/// less of.
pub fn check_work(field: &str, units: f64, advice: &str) -> Result<()> {
    if units > MAX_WORK_UNITS {
        return Err(Error::input(
            field,
            format!(
                "this needs an estimated {units:.2e} units of work, more than the limit of {MAX_WORK_UNITS:.0e} (one unit is about one simulated time step; --enveloping, --tyre-contact unilateral, --lowpass and --profile paper cost more per step); {advice}"
            ),
        ));
    }
    Ok(())
}

/// Refuses runs that together hold more than [`MAX_HELD_SAMPLES`] samples; `field` names the
/// command and `advice` what to give less of.
pub fn check_held_samples(field: &str, samples: usize, advice: &str) -> Result<()> {
    if samples > MAX_HELD_SAMPLES {
        return Err(Error::input(
            field,
            format!(
                "the runs hold {samples} samples in all, more than the limit of {MAX_HELD_SAMPLES} (about 600 MB); {advice}"
            ),
        ));
    }
    Ok(())
}

/// The peaks and verdict of every case, in order, computed in parallel; with `lowpass_hz` the
/// peaks are taken from the low-passed acceleration, as `run --lowpass` does (the verdict from
/// the motion as simulated).
pub fn sweep_points(cases: &[SweepCase], lowpass_hz: Option<f64>) -> Result<Vec<SweepPoint>> {
    cases
        .par_iter()
        // Contiguous runs of scenarios share a vehicle and mostly a time step, so a thread's
        // cache stays warm; small batches would spread them over more caches than needed.
        .with_min_len(16)
        .map_init(
            || (Simulator::new(), Response::default(), Assessment::default()),
            |(simulator, response, assessment), case| {
                sweep::point(simulator, response, assessment, case, lowpass_hz)
            },
        )
        .collect()
}

/// [`sweep_points`] with each point's safety verdict (a wheel off the road, a stop struck),
/// from the same assessment as `bumpsim run`; the sweep view marks where they first happen.
pub fn sweep_points_with_safety(cases: &[SweepCase]) -> Result<Vec<(SweepPoint, PointSafety)>> {
    Ok(sweep_points(cases, None)?
        .into_iter()
        .map(|point| {
            let safety = PointSafety::of_verdict(&point.verdict);
            (point, safety)
        })
        .collect())
}

/// A sweep to compute: one base scenario per vehicle, the variable and its values, vehicle by
/// vehicle. Its scenarios are built as they are computed, never all at once.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    /// One scenario per vehicle, at the sweep's first value.
    pub bases: Vec<Scenario>,
    /// The input swept.
    pub variable: SweepVariable,
    /// Its values.
    pub values: Vec<f64>,
    /// Low-pass cutoff applied before the acceleration's peak is taken.
    pub lowpass_hz: Option<f64>,
}

/// One row of a sweep: the index of its vehicle in [`SweepPlan::bases`] and the point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepRow {
    /// Index of the vehicle.
    pub vehicle: usize,
    /// The swept value and its peaks.
    pub point: SweepPoint,
}

impl SweepPlan {
    /// Scenarios in the sweep (vehicles × values).
    pub fn len(&self) -> usize {
        self.bases.len() * self.values.len()
    }

    /// Whether the sweep has no scenario.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn case(&self, index: usize) -> Result<SweepCase> {
        let n = self.values.len();
        sweep::case(
            &self.bases[index / n],
            self.variable,
            self.values[index % n],
        )
    }

    /// Checks every point before anything is simulated (on every core, keeping none): the
    /// first bad point in order is the error, else the sweep's estimated work in units.
    pub fn check(&self) -> Result<f64> {
        (0..self.len())
            .into_par_iter()
            .map(|index| {
                let case = self.case(index)?;
                if let Some(cutoff_hz) = self.lowpass_hz {
                    // The Nyquist limit depends on each point's time step.
                    Lowpass::new(cutoff_hz, case.scenario.time_step_s()?)?;
                }
                assessed_work_units(&case.scenario, self.lowpass_hz)
            })
            // Combining left before right keeps the first error in the sweep's order.
            .reduce(
                || Ok(0.0),
                |left, right| match (left, right) {
                    (Ok(a), Ok(b)) => Ok(a + b),
                    (Err(e), _) | (Ok(_), Err(e)) => Err(e),
                },
            )
    }

    /// The rows in order, computed `chunk_len` scenarios at a time on every core as they are
    /// read; `on_done(n)` is called as scenarios finish, from any thread.
    pub fn rows<'a>(
        &'a self,
        chunk_len: usize,
        on_done: &'a (dyn Fn(u64) + Sync),
    ) -> SweepRows<'a> {
        SweepRows {
            plan: self,
            next: 0,
            chunk_len: chunk_len.max(1),
            buffer: Vec::new().into_iter(),
            failed: false,
            on_done,
        }
    }

    fn compute(
        &self,
        range: std::ops::Range<usize>,
        on_done: &(dyn Fn(u64) + Sync),
    ) -> Result<Vec<SweepRow>> {
        let n = self.values.len();
        range
            .into_par_iter()
            .with_min_len(16)
            .map_init(
                || (Simulator::new(), Response::default(), Assessment::default()),
                |(simulator, response, assessment), index| {
                    let case = self.case(index)?;
                    let point =
                        sweep::point(simulator, response, assessment, &case, self.lowpass_hz)?;
                    on_done(1);
                    Ok(SweepRow {
                        vehicle: index / n,
                        point,
                    })
                },
            )
            .collect()
    }
}

/// The rows of a sweep, computed a chunk at a time as they are read (see [`SweepPlan::rows`]);
/// after an error it ends.
pub struct SweepRows<'a> {
    plan: &'a SweepPlan,
    next: usize,
    chunk_len: usize,
    buffer: std::vec::IntoIter<SweepRow>,
    failed: bool,
    on_done: &'a (dyn Fn(u64) + Sync),
}

impl Iterator for SweepRows<'_> {
    type Item = Result<SweepRow>;

    fn next(&mut self) -> Option<Self::Item> {
        if let Some(row) = self.buffer.next() {
            return Some(Ok(row));
        }
        if self.failed || self.next >= self.plan.len() {
            return None;
        }
        let end = (self.next + self.chunk_len).min(self.plan.len());
        match self.plan.compute(self.next..end, self.on_done) {
            Ok(rows) => {
                self.next = end;
                self.buffer = rows.into_iter();
                self.buffer.next().map(Ok)
            }
            Err(e) => {
                self.failed = true;
                Some(Err(e))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::Bump;
    use crate::presets;
    use std::sync::atomic::{AtomicU64, Ordering};

    fn plan(vehicles: &[&str], values: Vec<f64>) -> SweepPlan {
        let bases = vehicles
            .iter()
            .map(|name| {
                Scenario::new(
                    presets::vehicle(name).unwrap(),
                    Bump::Circular {
                        length_m: 0.9,
                        height_m: 0.1,
                    },
                    ProfileMode::Exact,
                    values[0],
                )
            })
            .collect();
        SweepPlan {
            bases,
            variable: SweepVariable::Speed,
            values,
            lowpass_hz: None,
        }
    }

    #[test]
    fn rows_come_in_order_a_chunk_at_a_time_whatever_the_chunk() {
        let plan = plan(&["A", "E"], vec![20.0, 30.0, 40.0, 50.0, 60.0]);
        let done = AtomicU64::new(0);
        let count = |n| {
            done.fetch_add(n, Ordering::Relaxed);
        };
        let whole: Vec<SweepRow> = plan.rows(1000, &count).map(Result::unwrap).collect();
        assert_eq!(done.load(Ordering::Relaxed), 10);
        let order: Vec<(usize, f64)> = whole.iter().map(|r| (r.vehicle, r.point.value)).collect();
        assert_eq!(order[4], (0, 60.0));
        assert_eq!(order[5], (1, 20.0));
        for chunk_len in [1, 3, 5, 7] {
            let chunked: Vec<SweepRow> =
                plan.rows(chunk_len, &|_| {}).map(Result::unwrap).collect();
            assert_eq!(chunked, whole, "chunks of {chunk_len}");
        }
        let cases = sweep::scenarios(&plan.bases[1], SweepVariable::Speed, &plan.values).unwrap();
        let points = sweep_points(&cases, None).unwrap();
        assert_eq!(
            whole[5..].iter().map(|r| r.point).collect::<Vec<_>>(),
            points
        );
    }

    #[test]
    fn a_chunk_is_computed_only_when_the_rows_before_it_have_been_read() {
        let plan = plan(&["C"], (1..=10).map(|i| f64::from(i) * 10.0).collect());
        let done = AtomicU64::new(0);
        let count = |n| {
            done.fetch_add(n, Ordering::Relaxed);
        };
        let mut rows = plan.rows(4, &count);
        assert_eq!(
            done.load(Ordering::Relaxed),
            0,
            "nothing before the first read"
        );
        rows.next().unwrap().unwrap();
        assert_eq!(done.load(Ordering::Relaxed), 4);
        for _ in 0..3 {
            rows.next().unwrap().unwrap();
        }
        assert_eq!(
            done.load(Ordering::Relaxed),
            4,
            "the first chunk serves four rows"
        );
        rows.next().unwrap().unwrap();
        assert_eq!(done.load(Ordering::Relaxed), 8);
        assert_eq!(rows.count(), 5);
        assert_eq!(done.load(Ordering::Relaxed), 10);
    }

    #[test]
    fn the_check_reports_the_first_bad_point_in_order() {
        let plan = plan(&["A", "C"], vec![50.0, 400.0, 500.0]);
        let err = plan.check().unwrap_err().to_string();
        assert!(err.contains("at 400 km/h"), "{err}");
        let good = self::plan(&["A"], vec![30.0, 60.0]);
        let units = good.check().unwrap();
        let one = |kmh| {
            let case = sweep::case(&good.bases[0], SweepVariable::Speed, kmh).unwrap();
            assessed_work_units(&case.scenario, None).unwrap()
        };
        assert_eq!(units, one(30.0) + one(60.0));
    }

    #[test]
    fn a_failing_point_ends_the_rows_with_its_error() {
        let mut plan = plan(&["C"], vec![20.0, 30.0]);
        // Above the Nyquist frequency of every point's time step.
        plan.lowpass_hz = Some(1e6);
        assert!(plan.check().is_err());
        let rows: Vec<Result<SweepRow>> = plan.rows(1, &|_| {}).collect();
        assert_eq!(rows.len(), 1);
        assert!(rows[0].is_err());
    }

    #[test]
    fn work_grows_with_the_steps_and_the_costlier_models() {
        let base = plan(&["D"], vec![50.0]).bases.remove(0);
        let plain = work_units(&base, None).unwrap();
        let samples = base.run_timing().unwrap().samples as f64;
        assert_eq!(plain, UNITS_PER_SCENARIO + samples);
        assert_eq!(assessed_work_units(&base, None).unwrap(), plain + samples);
        assert_eq!(work_units(&base, Some(20.0)).unwrap(), plain + samples);
        let mut unilateral = base.clone();
        unilateral.tyre_contact = TyreContact::Unilateral;
        assert_eq!(
            work_units(&unilateral, None).unwrap(),
            plain + 2.0 * samples
        );
        let mut enveloping = base.clone();
        enveloping.enveloping = true;
        assert!(work_units(&enveloping, None).unwrap() > plain + 10.0 * UNITS_PER_SCENARIO);
        // At the same time step, a slower run has more steps.
        let mut slow = base.clone();
        slow.time_step_s = Some(base.time_step_s().unwrap());
        slow.speed_mps /= 20.0;
        assert!(work_units(&slow, None).unwrap() > 2.0 * plain);
    }

    #[test]
    fn limits_refuse_with_the_flag_the_number_and_the_limit() {
        assert!(check_vehicle_count("--vehicles", MAX_VEHICLES).is_ok());
        let err = check_vehicle_count("--vehicles", 400)
            .unwrap_err()
            .to_string();
        assert!(err.contains("--vehicles lists 400 vehicles"), "{err}");
        assert!(err.contains("limit of 64"), "{err}");
        assert!(check_sweep_size(10, SweepVariable::Speed, 100_000).is_ok());
        let err = check_sweep_size(50, SweepVariable::Speed, 100_000)
            .unwrap_err()
            .to_string();
        assert!(err.contains("5000000 scenarios"), "{err}");
        assert!(err.contains("--speed"), "{err}");
        assert!(err.contains("limit of 1000000"), "{err}");
        assert!(check_work("sweep", MAX_WORK_UNITS, "").is_ok());
        let err = check_work("sweep", 3.2e10, "use fewer")
            .unwrap_err()
            .to_string();
        assert!(err.contains("3.20e10"), "{err}");
        assert!(err.contains("1e10"), "{err}");
    }
}
