//! One function per subcommand: each turns its parsed arguments into a study, runs it and
//! hands back what to print, formatted by `crate::report`.

use crate::model::suspension::SuspensionModel;
use std::io::Write;

use super::args::*;
use crate::batch;
use crate::error::{Error, Result};
use crate::model::assess::Assessment;
use crate::model::response::Response;
use crate::model::scenario::Scenario;
use crate::model::simulate::Simulator;
use crate::model::studies::check::{self as design_check, DesignCriteria};
use crate::model::studies::run::{Run, RunOutcome};
use crate::model::studies::validation;
use crate::presets;
use crate::progress::Progress;
use crate::report;
use crate::report::check::DesignSpeedFrom;
use crate::report::sweep::StreamError;
use crate::report::types::{CheckReport, RunReport, ValidationJson};

use super::inputs;
use crate::plot::figures;

/// Says on stderr what the profile reader assumed about `--profile-file`.
fn note_profile(args: &ScenarioArgs) {
    for note in args.road.profile_notes() {
        eprintln!("bumpsim: note: {note}");
    }
}

/// What a command prints.
pub(super) enum Output {
    Text(String),
    /// A report and whether every check passed (exit status 0, else 1).
    Verdict(String, bool),
    /// Output written as it is computed (a sweep), so that it never has to be held whole.
    Stream(StreamWriter),
}

/// Writes a command's output to the given writer as it is computed.
pub(super) type StreamWriter =
    Box<dyn FnOnce(&mut dyn Write) -> std::result::Result<(), StreamError>>;

pub(super) fn run(args: &RunArgs, context: &Context) -> Result<Output> {
    if args.layout.is_full() {
        return run_full(args, context);
    }
    // Refuses the full vehicle's options without --model full.
    args.layout
        .lateral(crate::model::road::Lateral::FullWidth)?;
    let run = Run {
        scenario: args.scenario.scenario(context.vehicle(&args.vehicle)?)?,
        lowpass_hz: args.scenario.road.lowpass_hz()?,
    };
    note_profile(&args.scenario);
    inputs::warn_resolution(&[&run.scenario]);
    let outcome = run.run(&mut Simulator::new())?;
    args.export.write(|| figures::run_figure(&outcome))?;
    let RunOutcome {
        scenario,
        response,
        assessment,
    } = outcome;
    Ok(Output::Text(match args.format {
        Format::Table => {
            let mut text = report::table::run(&scenario, &response);
            text.push_str(&report::safety::run_table(&response, &assessment));
            text
        }
        Format::Json => report::json::to_text(&RunReport::new(
            &scenario,
            &response,
            &assessment,
            args.scenario.road.bump.as_deref(),
        )),
        Format::Csv => report::csv::series(&response),
    }))
}

/// The full-vehicle scenario of `vehicle` from the shared options and the layout options.
fn full_scenario(
    scenario_args: &crate::cli::args::ScenarioArgs,
    layout: &crate::cli::args::LayoutArgs,
    vehicle: crate::model::vehicle::Vehicle,
) -> Result<crate::model::fullcar::FullScenario> {
    let (scenario, preset_lateral) = scenario_args.full_scenario(vehicle)?;
    full_of(scenario, preset_lateral, layout)
}

/// The full-vehicle scenario over `scenario`'s bump, laid across the road as the layout options
/// say (else as the `--bump` preset, `preset_lateral`, does).
fn full_of(
    scenario: Scenario,
    preset_lateral: crate::model::road::Lateral,
    layout: &crate::cli::args::LayoutArgs,
) -> Result<crate::model::fullcar::FullScenario> {
    let full = crate::model::fullcar::FullScenario {
        scenario,
        lateral: layout.lateral(preset_lateral)?,
        offset_m: layout.offset_m()?,
    };
    full.validate()?;
    Ok(full)
}

/// The estimated work of a full-vehicle run (in the half-car's units, see `batch`).
fn full_work_units(
    full: &crate::model::fullcar::FullScenario,
    lowpass_hz: Option<f64>,
) -> Result<f64> {
    let nonlinear = match full.scenario.suspension {
        SuspensionModel::Linear => 1.0,
        SuspensionModel::Nonlinear => crate::model::studies::full::FULL_NONLINEAR_WORK_FACTOR,
    };
    Ok(batch::assessed_work_units(&full.scenario, lowpass_hz)?
        * crate::model::studies::full::FULL_WORK_FACTOR
        * nonlinear)
}

/// `bumpsim compare --model full`: every vehicle over one bump, on four wheels each.
fn compare_full(args: &CompareArgs, context: &Context) -> Result<Output> {
    use crate::model::fullcar::FullSimulator;
    use crate::model::studies::full::FullRun;
    let specs = vehicle_specs(&args.vehicles)?;
    let lowpass_hz = args.scenario.road.lowpass_hz()?;
    let scenarios = specs
        .iter()
        .map(|spec| full_scenario(&args.scenario, &args.layout, context.vehicle(spec)?))
        .collect::<Result<Vec<_>>>()?;
    let samples: usize = scenarios
        .iter()
        .map(|s| s.scenario.run_timing().map(|t| t.samples))
        .sum::<Result<usize>>()?;
    let advice = "compare fewer vehicles at a time (--vehicles)";
    // Four wheels' series and loads: about twice the half-car's memory per sample.
    batch::check_held_samples("compare", samples * 2, advice)?;
    let runs = {
        use rayon::prelude::*;
        scenarios
            .into_par_iter()
            .map_init(FullSimulator::new, |simulator, full| {
                let o = FullRun { full, lowpass_hz }.run(simulator)?;
                Ok((o.full, o.response, o.assessment))
            })
            .collect::<Vec<Result<_>>>()
    };
    let runs = runs.into_iter().collect::<Result<Vec<_>>>()?;
    args.export.write(|| {
        figures::full_figure(&runs.iter().map(|(f, r, a)| (f, r, a)).collect::<Vec<_>>())
    })?;
    if let Some(path) = &args.csv {
        let refs: Vec<_> = runs.iter().map(|(f, r, a)| (f, r, a)).collect();
        save_replacing(path, &report::full::compare_series(&refs)?)?;
    }
    Ok(Output::Text(match args.format {
        Format::Table => report::full::compare_table(&runs) + &report::lowpass_note(lowpass_hz),
        Format::Json => report::json::to_text(
            &runs
                .iter()
                .map(|(f, r, a)| {
                    report::full::FullRunReport::new(f, r, a, args.scenario.road.bump.as_deref())
                })
                .collect::<Vec<_>>(),
        ),
        Format::Csv => report::full::compare_csv(&runs),
    }))
}

/// `bumpsim run --model full`: the full vehicle over the bump, with its width and offset.
fn run_full(args: &RunArgs, context: &Context) -> Result<Output> {
    use crate::model::fullcar::FullSimulator;
    use crate::model::studies::full::FullRun;
    let full = full_scenario(
        &args.scenario,
        &args.layout,
        context.vehicle(&args.vehicle)?,
    )?;
    let lowpass_hz = args.scenario.road.lowpass_hz()?;
    let crate::model::studies::full::FullRunOutcome {
        full,
        response,
        assessment,
    } = FullRun { full, lowpass_hz }.run(&mut FullSimulator::new())?;
    args.export
        .write(|| figures::full_figure(&[(&full, &response, &assessment)]))?;
    Ok(Output::Text(match args.format {
        Format::Table => {
            report::full::table(&full, &response, &assessment) + &report::lowpass_note(lowpass_hz)
        }
        Format::Json => report::json::to_text(&report::full::FullRunReport::new(
            &full,
            &response,
            &assessment,
            args.scenario.road.bump.as_deref(),
        )),
        Format::Csv => report::full::series(&response, &assessment),
    }))
}

pub(super) fn compare(args: &CompareArgs, context: &Context) -> Result<Output> {
    if args.layout.is_full() {
        return compare_full(args, context);
    }
    args.layout
        .lateral(crate::model::road::Lateral::FullWidth)?;
    let specs = vehicle_specs(&args.vehicles)?;
    let lowpass_hz = args.scenario.road.lowpass_hz()?;
    let scenarios = specs
        .iter()
        .map(|spec| args.scenario.scenario(context.vehicle(spec)?))
        .collect::<Result<Vec<_>>>()?;
    note_profile(&args.scenario);
    inputs::warn_resolution(&scenarios.iter().collect::<Vec<_>>());
    let (mut units, mut samples) = (0.0, 0);
    for scenario in &scenarios {
        units += batch::assessed_work_units(scenario, lowpass_hz)?;
        samples += scenario.run_timing()?.samples;
    }
    let advice = "compare fewer vehicles at a time (--vehicles)";
    batch::check_work("compare", units, advice)?;
    batch::check_held_samples("compare", samples, advice)?;
    let progress = Progress::new("compare", scenarios.len());
    // One vehicle per core; the first failure in the list's order is the one reported.
    let runs = {
        use rayon::prelude::*;
        scenarios
            .into_par_iter()
            .map_init(Simulator::new, |simulator, scenario| {
                let outcome = Run {
                    scenario,
                    lowpass_hz,
                }
                .run(simulator)?;
                progress.inc(1);
                Ok((outcome.scenario, outcome.response, outcome.assessment))
            })
            .collect::<Vec<Result<_>>>()
    };
    drop(progress);
    let (mut results, mut assessments) = (Vec::new(), Vec::new());
    for run in runs {
        let (scenario, response, assessment) = run?;
        results.push((scenario, response));
        assessments.push(assessment);
    }
    let runs: Vec<(&Scenario, &Response, &Assessment)> = results
        .iter()
        .zip(&assessments)
        .map(|((s, r), a)| (s, r, a))
        .collect();
    args.export.write(|| figures::compare_figure(&runs))?;
    if let Some(path) = &args.csv {
        let text = report::csv::compare_series(&runs)?;
        save_replacing(path, &text)?;
    }
    drop(runs);
    // Each response is held once (they can be long): moved, not copied, into what a format needs.
    let assessed = |results: Vec<(Scenario, Response)>| -> Vec<(Scenario, Response, Assessment)> {
        results
            .into_iter()
            .zip(assessments)
            .map(|((s, r), a)| (s, r, a))
            .collect()
    };
    Ok(Output::Text(match args.format {
        Format::Table => {
            let mut text = report::table::compare(&results);
            text.push_str(&report::safety::compare_table(&assessed(results)));
            text
        }
        Format::Json => {
            let assessed = assessed(results);
            let reports = assessed
                .iter()
                .map(|(s, r, a)| RunReport::new(s, r, a, args.scenario.road.bump.as_deref()))
                .collect::<Vec<_>>();
            report::json::to_text(&reports)
        }
        Format::Csv => report::csv::peaks(&results),
    }))
}

pub(super) fn sweep(args: &SweepArgs, context: &Context) -> Result<Output> {
    if args.layout.is_full() {
        return sweep_full(args, context);
    }
    args.layout
        .lateral(crate::model::road::Lateral::FullWidth)?;
    let specs = sweep_specs(args)?;
    let (base_args, variable, values) = split_range(&args.scenario)?;
    batch::check_sweep_size(specs.len(), variable, values.len())?;
    let bases = specs
        .iter()
        .map(|spec| base_args.scenario(context.vehicle(spec)?))
        .collect::<Result<Vec<_>>>()?;
    let plan = batch::SweepPlan {
        bases,
        variable,
        values,
        lowpass_hz: args.scenario.road.lowpass_hz()?,
    };
    // Every point is checked before the first row is written, so bad input prints nothing.
    let units = plan.check()?;
    batch::check_work(
        "sweep",
        units,
        &format!(
            "use fewer vehicles (--vehicles) or fewer points (a coarser --{} step)",
            variable.name()
        ),
    )?;
    note_profile(&args.scenario);
    // A step given by the user resolves the least at the sweep's end (the highest speed, the
    // shortest bump): warn from there.
    let ends = plan
        .bases
        .iter()
        .filter_map(|base| {
            let last = *plan.values.last()?;
            crate::model::studies::sweep::case(base, plan.variable, last).ok()
        })
        .map(|case| case.scenario)
        .collect::<Vec<_>>();
    inputs::warn_resolution(&plan.bases.iter().chain(&ends).collect::<Vec<_>>());
    if args.export.plot.is_some() {
        let figure = sweep_figure(&plan)?;
        args.export.write(|| figure)?;
    }
    let format = args.format;
    Ok(Output::Stream(Box::new(move |out| {
        write_sweep(&plan, format, out)
    })))
}

/// The vehicles of a sweep: `--vehicle`, else `--vehicles`, else D; refused when empty or more
/// than the limit.
fn sweep_specs(args: &SweepArgs) -> Result<Vec<String>> {
    let specs: Vec<String> = match (&args.vehicle, args.vehicles.is_empty()) {
        (Some(one), _) => vec![one.clone()],
        (None, false) => args
            .vehicles
            .iter()
            .map(|v| v.trim().to_string())
            .filter(|v| !v.is_empty())
            .collect(),
        (None, true) => vec!["D".to_string()],
    };
    if specs.is_empty() {
        return Err(Error::input(
            "vehicles",
            "the list is empty; name at least one category or file",
        ));
    }
    // The sizes are checked before any vehicle or point is built.
    batch::check_vehicle_count("--vehicles", specs.len())?;
    Ok(specs)
}

/// `bumpsim sweep --model full`: every point on four wheels, with each wheel's verdict.
fn sweep_full(args: &SweepArgs, context: &Context) -> Result<Output> {
    use crate::model::fullcar::FullSimulator;
    use crate::model::studies::full as study;
    use rayon::prelude::*;
    let specs = sweep_specs(args)?;
    let (base_args, variable, values) = split_range(&args.scenario)?;
    batch::check_sweep_size(specs.len(), variable, values.len())?;
    let lowpass_hz = args.scenario.road.lowpass_hz()?;
    let bases = specs
        .iter()
        .map(|spec| full_scenario(&base_args, &args.layout, context.vehicle(spec)?))
        .collect::<Result<Vec<_>>>()?;
    // Every point is checked, and its work counted, before anything is simulated.
    let mut cases = Vec::with_capacity(bases.len() * values.len());
    let mut units = 0.0;
    for (vehicle, base) in bases.iter().enumerate() {
        for &value in &values {
            let case = study::sweep_case(base, variable, value)?;
            if let Some(cutoff_hz) = lowpass_hz {
                crate::model::filter::Lowpass::new(cutoff_hz, case.scenario.time_step_s()?)?;
            }
            units += full_work_units(&case, lowpass_hz)?;
            cases.push((vehicle, value, case));
        }
    }
    batch::check_work(
        "sweep",
        units,
        &format!(
            "use fewer vehicles (--vehicles) or fewer points (a coarser --{} step)",
            variable.name()
        ),
    )?;
    note_profile(&args.scenario);
    let progress = Progress::new("sweep", cases.len());
    let rows = cases
        .into_par_iter()
        .with_min_len(4)
        .map_init(FullSimulator::new, |simulator, (vehicle, value, case)| {
            let point = study::sweep_point(simulator, case, value, lowpass_hz)?;
            progress.inc(1);
            Ok((vehicle, point))
        })
        .collect::<Vec<Result<_>>>()
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
    drop(progress);
    args.export
        .write(|| figures::full_sweep_figure(variable, &bases, &rows))?;
    Ok(Output::Text(match args.format {
        Format::Table => {
            report::full::sweep_table(variable, &bases, &rows) + &report::lowpass_note(lowpass_hz)
        }
        Format::Json => report::json::to_text(&report::full::FullSweepReport::new(
            variable, &bases, &rows, lowpass_hz,
        )),
        Format::Csv => report::full::sweep_csv(variable, &bases, &rows),
    }))
}

/// `bumpsim sensitivity --model full`: the half-car's inputs, with roll, the smallest wheel
/// load and the worst seat among the outputs.
fn sensitivity_full(args: &SensitivityArgs, context: &Context) -> Result<Output> {
    use crate::model::fullcar::FullSimulator;
    use crate::model::studies::full as study;
    let step = parse_step(&args.step)?;
    let full = full_scenario(
        &args.scenario,
        &args.layout,
        context.vehicle(&args.vehicle)?,
    )?;
    let lowpass_hz = args.scenario.road.lowpass_hz()?;
    let count = study::sensitivity_count();
    batch::check_work(
        "sensitivity",
        full_work_units(&full, lowpass_hz)? * count as f64,
        "simulate fewer time steps (a higher --speed or a shorter bump) or drop --enveloping",
    )?;
    let progress = Progress::new("sensitivity", count);
    let analysis = study::sensitivity_full(
        &mut FullSimulator::new(),
        &full,
        step,
        lowpass_hz,
        &mut || progress.inc(1),
    )?;
    drop(progress);
    crate::finite::ensure_finite("the sensitivity analysis", &analysis)?;
    let signal = args.sort_by.signal();
    let output = signal as usize;
    note_profile(&args.scenario);
    args.export.write(|| {
        // The figure shows the half-car's four peaks, as for the half-car.
        let half = crate::model::studies::sensitivity::Sensitivity {
            step: analysis.step,
            base_peaks: [0, 1, 2, 3].map(|i| analysis.base[i]),
            rows: analysis
                .rows
                .iter()
                .map(|row| crate::model::studies::sensitivity::SensitivityRow {
                    key: row.key.clone(),
                    label: row.label.clone(),
                    unit: row.unit.clone(),
                    base_value: row.base_value,
                    minus_pct: row.minus_pct.map(|c| [c[0], c[1], c[2], c[3]]),
                    plus_pct: row.plus_pct.map(|c| [c[0], c[1], c[2], c[3]]),
                })
                .collect(),
            worn_damper: crate::model::studies::sensitivity::WornDamper {
                damping_factor: crate::model::studies::sensitivity::WORN_DAMPING_FACTOR,
                change_pct: [0, 1, 2, 3].map(|i| analysis.worn_damper_pct[i]),
                bump_stop_force_n: None,
            },
        };
        let s = &full.scenario;
        let title = format!(
            "sensitivity of {} over {} at {} km/h, {}",
            s.vehicle.name,
            report::describe_bump(&s.bump, s.profile),
            report::trim_float(s.speed_kmh()),
            report::full::describe_layout(&full)
        );
        figures::sensitivity_figure(&title, &half, signal)
    })?;
    Ok(Output::Text(match args.format {
        Format::Table => {
            report::full::sensitivity_table(&full, &analysis, output)
                + &report::lowpass_note(lowpass_hz)
        }
        Format::Json => report::json::to_text(&report::full::FullSensitivityReport::new(
            &full, &analysis, output, lowpass_hz,
        )),
        Format::Csv => report::full::sensitivity_csv(&analysis, output),
    }))
}

/// The sweep's figure: every point run and assessed (on every core), for its peaks and for the
/// first value at which each safety criterion fails.
fn sweep_figure(plan: &batch::SweepPlan) -> Result<crate::plot::Figure> {
    use crate::model::studies::sweep::{self as sweep_study, SweepPoint};
    use rayon::prelude::*;
    let mut vehicles = Vec::new();
    let mut crossings = Vec::new();
    for base in &plan.bases {
        let cases = sweep_study::scenarios(base, plan.variable, &plan.values)?;
        let runs = cases
            .into_par_iter()
            .map_init(Simulator::new, |simulator, case| {
                let outcome = Run {
                    scenario: case.scenario,
                    lowpass_hz: plan.lowpass_hz,
                }
                .run(simulator)?;
                Ok((case.value, outcome))
            })
            .collect::<Vec<Result<_>>>()
            .into_iter()
            .collect::<Result<Vec<_>>>()?;
        let name = base.vehicle.name.clone();
        crossings.extend(figures::crossings_from_safety(
            &name,
            &runs
                .iter()
                .map(|(v, o)| (*v, &o.assessment.safety))
                .collect::<Vec<_>>(),
        ));
        let points = runs
            .iter()
            .map(|(value, o)| SweepPoint {
                value: *value,
                peaks: o.response.peaks,
                verdict: crate::model::studies::sweep::Verdict::of(&o.assessment),
            })
            .collect();
        vehicles.push((name, points));
    }
    let base = &plan.bases[0];
    let title = format!(
        "peaks against {} over {}",
        plan.variable.name(),
        report::describe_bump(&base.bump, base.profile)
    );
    Ok(figures::sweep_figure(
        &title,
        plan.variable,
        &vehicles,
        &crossings,
    ))
}

/// Writes a file the user named, replacing one of that name.
fn save_replacing(path: &std::path::Path, text: &str) -> Result<()> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| Error::input("csv", format!("`{}` is not a file name", path.display())))?;
    let _ = crate::files::save(dir, name, text, crate::files::IfExists::Replace)?;
    Ok(())
}

/// Writes a sweep as it is computed, a chunk of rows at a time, with its progress on stderr.
fn write_sweep(
    plan: &batch::SweepPlan,
    format: Format,
    out: &mut dyn Write,
) -> std::result::Result<(), StreamError> {
    let progress = Progress::new("sweep", plan.len());
    // Buffered inside the bar's writer, so the bar is lifted once per 64 KiB, not per row.
    let mut out = std::io::BufWriter::with_capacity(1 << 16, progress.writer(out));
    let on_done = |n| progress.inc(n);
    let mut rows = plan.rows(batch::CHUNK_SCENARIOS, &on_done).peekable();
    // The first chunk is computed before anything is written: a sweep that fits in one chunk
    // prints all or nothing.
    if let Some(Err(_)) = rows.peek()
        && let Some(Err(e)) = rows.next()
    {
        return Err(StreamError::Simulation(e));
    }
    let (variable, bases) = (plan.variable, plan.bases.as_slice());
    let written = match format {
        Format::Table => report::sweep::write_table(&mut out, variable, bases, rows)
            .and_then(|()| Ok(out.write_all(report::lowpass_note(plan.lowpass_hz).as_bytes())?)),
        Format::Json => report::sweep::write_json(&mut out, variable, bases, rows, plan.lowpass_hz),
        Format::Csv => report::sweep::write_csv(&mut out, variable, bases, rows),
    };
    // The rows before a failure stand.
    let flushed = out.flush();
    written?;
    Ok(flushed?)
}

pub(super) fn sensitivity(args: &SensitivityArgs, context: &Context) -> Result<Output> {
    use crate::model::studies::sensitivity;
    if args.layout.is_full() {
        return sensitivity_full(args, context);
    }
    args.layout
        .lateral(crate::model::road::Lateral::FullWidth)?;
    let step = parse_step(&args.step)?;
    let scenario = args.scenario.scenario(context.vehicle(&args.vehicle)?)?;
    let lowpass_hz = args.scenario.road.lowpass_hz()?;
    // Every moved scenario costs about what the base does.
    let count = sensitivity::scenario_count();
    batch::check_work(
        "sensitivity",
        batch::work_units(&scenario, lowpass_hz)? * count as f64,
        "simulate fewer time steps (a higher --speed or a shorter bump) or drop --enveloping",
    )?;
    let progress = Progress::new("sensitivity", count);
    let analysis = sensitivity::analyse_with_progress(
        &mut Simulator::new(),
        &scenario,
        step,
        lowpass_hz,
        &mut || progress.inc(1),
    )?;
    drop(progress);
    crate::finite::ensure_finite("the sensitivity analysis", &analysis)?;
    let signal = args.sort_by.signal();
    note_profile(&args.scenario);
    args.export.write(|| {
        let title = format!(
            "sensitivity of {} over {} at {} km/h",
            scenario.vehicle.name,
            report::describe_bump(&scenario.bump, scenario.profile),
            report::trim_float(scenario.speed_kmh())
        );
        figures::sensitivity_figure(&title, &analysis, signal)
    })?;
    Ok(Output::Text(match args.format {
        Format::Table => {
            report::sweep::sensitivity_table(&scenario, &analysis, signal)
                + &report::lowpass_note(lowpass_hz)
        }
        Format::Json => report::json::to_text(&report::sweep::sensitivity_json(
            &scenario, &analysis, signal, lowpass_hz,
        )),
        Format::Csv => report::sweep::sensitivity_csv(&analysis, signal),
    }))
}

pub(super) fn bumps(args: &BumpsArgs) -> Output {
    Output::Text(match args.format {
        ListFormat::Json => report::json::to_text(&report::bumps::json(flag)),
        ListFormat::Table => report::bumps::table(flag),
    })
}

pub(super) fn validate(args: &ValidateArgs, context: &Context) -> Result<Output> {
    if let Some(flag) = args.road.geometry_flags().first() {
        return Err(Error::input(
            "validate",
            format!(
                "{flag} does not apply: each case gives its own bump and speed; write the bump into a cases file (--cases FILE, see docs/file-formats.md)"
            ),
        ));
    }
    let table = match &args.cases {
        Some(path) => presets::load_validation_file(path)?,
        None => presets::paper_table3()?,
    };
    let spec = args.vehicle.as_deref().unwrap_or(&table.vehicle);
    let mut vehicle = match (&args.vehicle, &args.cases) {
        // The table's vehicle file is read beside the table, a name among the categories and
        // the saved vehicles; a failure names the file and line of the `vehicle` key.
        (None, Some(path)) => presets::resolve_table_vehicle(spec, path)
            .or_else(|e| match e {
                Error::Input { .. } => context.vehicle(spec),
                other => Err(other),
            })
            .map_err(|e| match e {
                Error::Input { message, .. } => Error::File {
                    path: path.clone(),
                    line: crate::files::read_text(path, "validation file")
                        .ok()
                        .and_then(|text| presets::line_of_key(&text, "vehicle")),
                    message: format!("key `vehicle`: {message}"),
                },
                other => other,
            })?,
        _ => context.vehicle(spec)?,
    };
    apply_overrides(&mut vehicle, &args.road.model.overrides)?;
    crate::cli::args::apply_suspension(&mut vehicle, args.road.model.suspension);
    let options = args.road.validation_options()?;
    // A file of cases can ask for any amount of work: it is counted before anything runs.
    let mut units = 0.0;
    for case in &table.rows {
        let mut scenario = crate::model::scenario::Scenario::new(
            vehicle.clone(),
            case.bump_geometry(),
            options.profile,
            case.speed_kmh,
        );
        scenario.time_step_s = options.time_step_s;
        scenario.enveloping = options.enveloping;
        scenario.tyre_contact = options.tyre_contact;
        // A case that cannot be built is reported, naming it, by the validation itself.
        if let Ok(u) = batch::work_units(&scenario, case.lowpass_hz.or(options.lowpass_hz)) {
            units += u;
        }
    }
    batch::check_work(
        "validate",
        units,
        "split the cases over several files or drop the slowest (a low speed over a long bump)",
    )?;
    let mut simulator = Simulator::new();
    let report = validation::evaluate(&table.rows, &vehicle, &options, &mut simulator)?;
    report.check_finite()?;
    args.export.write(|| figures::validate_figure(&report))?;
    let nonlinear = vehicle.preferred_suspension() == SuspensionModel::Nonlinear;
    Ok(Output::Text(match args.format {
        Format::Table if nonlinear => {
            // The paper's table with its own model, then both side by side.
            let mut linear_vehicle = vehicle.clone();
            linear_vehicle.prefer_suspension(SuspensionModel::Linear);
            let linear =
                validation::evaluate(&table.rows, &linear_vehicle, &options, &mut simulator)?;
            linear.check_finite()?;
            format!(
                "{}\n{}",
                report::validation::table(&table, &linear),
                report::validation::suspension_comparison(&linear, &report)
            )
        }
        Format::Table => report::validation::table(&table, &report),
        Format::Json => report::json::to_text(&ValidationJson::new(&table, &report)),
        Format::Csv => report::validation::csv(&report),
    }))
}

pub(super) fn check(args: &CheckArgs, context: &Context) -> Result<Output> {
    // The bump first: a preset may carry the design speed.
    let given = args.road.given_bump()?;
    let preset = given.preset.as_ref();
    let (design_speed_kmh, design_speed_from) = match (&args.criteria.design_speed, preset) {
        (Some(text), _) => (speed_kmh("design-speed", text)?, DesignSpeedFrom::Option),
        (None, Some(p)) if p.design_speed_kmh.is_some() => (
            p.design_speed_kmh.unwrap_or_default(),
            DesignSpeedFrom::Preset(p.name.clone()),
        ),
        (None, Some(p)) => {
            return Err(Error::input(
                "design-speed",
                format!(
                    "the bump `{}` gives no design speed of its own; add --design-speed SPEED",
                    p.name
                ),
            ));
        }
        (None, None) => {
            return Err(Error::input(
                "design-speed",
                "give --design-speed SPEED, or a --bump preset that has one (see `bumpsim bumps`)",
            ));
        }
    };
    let mut criteria = args.criteria.criteria(
        design_speed_kmh,
        CriteriaDefaults::CHECK,
        args.road.lowpass_hz()?,
        args.road.tyre_contact.into(),
    )?;
    criteria.crossing_tolerance_kmh = Some(crate::model::studies::crossing::DEFAULT_TOLERANCE_KMH);
    // The bump, profile, model options and vehicles go through the same parser and checks as
    // `run`.
    let specs = vehicle_specs(&args.vehicles)?;
    let design_mps = crate::model::scenario::kmh_to_mps(design_speed_kmh);
    if args.layout.is_full() {
        let lateral = preset.map_or(crate::model::road::Lateral::FullWidth, |p| p.lateral);
        let bases = specs
            .iter()
            .map(|spec| {
                let scenario = args.road.scenario_over(
                    context.vehicle(spec)?,
                    given.bump.clone(),
                    design_mps,
                )?;
                full_of(scenario, lateral, &args.layout)
            })
            .collect::<Result<Vec<_>>>()?;
        return check_full(args, &criteria, &design_speed_from, &bases);
    }
    args.layout
        .lateral(crate::model::road::Lateral::FullWidth)?;
    let scenarios = specs
        .iter()
        .map(|spec| {
            args.road
                .scenario_over(context.vehicle(spec)?, given.bump.clone(), design_mps)
        })
        .collect::<Result<Vec<_>>>()?;
    let speeds = criteria.speeds_kmh();
    let mut units = 0.0;
    for scenario in &scenarios {
        let mut at = scenario.clone();
        let mut grid_units = 0.0;
        for &kmh in &speeds {
            at.speed_mps = crate::model::scenario::kmh_to_mps(kmh);
            if let Some(cutoff_hz) = criteria.lowpass_hz {
                // The Nyquist limit depends on each speed's time step.
                crate::model::filter::Lowpass::new(cutoff_hz, at.time_step_s()?)?;
            }
            grid_units += batch::assessed_work_units(&at, criteria.lowpass_hz)?;
        }
        // The bisections of the crossing speeds, at the grid's mean cost.
        let bisections = design_check::crossing_bisections_at_most(&criteria);
        units += grid_units * (1.0 + bisections as f64 / speeds.len() as f64);
    }
    batch::check_work(
        "check",
        units,
        "check fewer vehicles (--vehicles) or fewer speeds (a coarser --speed-step)",
    )?;
    let progress = Progress::new("check", scenarios.len() * speeds.len());
    // One vehicle per core; the first failure in the list's order is the one reported.
    let checks = {
        use rayon::prelude::*;
        scenarios
            .par_iter()
            .map_init(Simulator::new, |simulator, s| {
                design_check::check_scenario_with_progress(simulator, s, &criteria, &|| {
                    progress.inc(1)
                })
            })
            .collect::<Vec<_>>()
    }
    .into_iter()
    .collect::<Result<Vec<_>>>()?;
    drop(progress);
    // No verdict from a number that is not one.
    crate::finite::ensure_finite("the design check", &checks)?;
    let passed = checks.iter().all(|c| c.passes());
    let base = &scenarios[0];
    let preset_name = args.road.bump.as_deref();
    let (bump, profile) = (scenarios[0].bump.clone(), scenarios[0].profile);
    args.export.write(|| {
        let title = format!(
            "design check of {}, design speed {} km/h, legal speed {} km/h",
            report::describe_bump(&bump, profile),
            report::trim_float(criteria.design_speed_kmh),
            report::trim_float(criteria.legal_speed_kmh)
        );
        figures::check_figure(&title, &criteria, criteria.discomfort_limit_mps2, &checks)
    })?;
    let text = match args.format {
        CheckFormat::Table => {
            report::check::table(base, &criteria, &design_speed_from, preset_name, &checks)
        }
        CheckFormat::Json => report::json::to_text(&CheckReport::new(
            base,
            &criteria,
            &design_speed_from,
            preset_name,
            &checks,
        )),
    };
    Ok(Output::Verdict(text, passed))
}

/// `bumpsim check --model full`: each vehicle on four wheels, the half-car's criteria read per
/// axle, with each wheel's verdict.
fn check_full(
    args: &CheckArgs,
    criteria: &DesignCriteria,
    design_speed_from: &DesignSpeedFrom,
    bases: &[crate::model::fullcar::FullScenario],
) -> Result<Output> {
    use crate::model::fullcar::FullSimulator;
    use crate::model::studies::full as study;
    let speeds = criteria.speeds_kmh();
    let mut units = 0.0;
    for base in bases {
        let mut at = base.clone();
        let mut grid_units = 0.0;
        for &kmh in &speeds {
            at.scenario.speed_mps = crate::model::scenario::kmh_to_mps(kmh);
            if let Some(cutoff_hz) = criteria.lowpass_hz {
                crate::model::filter::Lowpass::new(cutoff_hz, at.scenario.time_step_s()?)?;
            }
            grid_units += full_work_units(&at, criteria.lowpass_hz)?;
        }
        let bisections = design_check::crossing_bisections_at_most(criteria);
        units += grid_units * (1.0 + bisections as f64 / speeds.len() as f64);
    }
    batch::check_work(
        "check",
        units,
        "check fewer vehicles (--vehicles) or fewer speeds (a coarser --speed-step)",
    )?;
    let progress = Progress::new("check", bases.len() * speeds.len());
    let checks = {
        use rayon::prelude::*;
        bases
            .par_iter()
            .map_init(FullSimulator::new, |simulator, base| {
                study::check_full(simulator, base, criteria, &|| progress.inc(1))
            })
            .collect::<Vec<_>>()
    }
    .into_iter()
    .collect::<Result<Vec<_>>>()?;
    drop(progress);
    crate::finite::ensure_finite("the design check", &checks)?;
    let passed = checks.iter().all(|c| c.passes());
    let half: Vec<_> = checks.iter().map(|c| c.check.clone()).collect();
    let base = &bases[0];
    let preset_name = args.road.bump.as_deref();
    args.export.write(|| {
        let title = format!(
            "design check of {}, {}, design speed {} km/h, legal speed {} km/h",
            report::describe_bump(&base.scenario.bump, base.scenario.profile),
            report::full::describe_layout(base),
            report::trim_float(criteria.design_speed_kmh),
            report::trim_float(criteria.legal_speed_kmh)
        );
        figures::check_figure(&title, criteria, criteria.discomfort_limit_mps2, &half)
    })?;
    let text = match args.format {
        CheckFormat::Table => {
            report::full::check_table(base, criteria, design_speed_from, preset_name, &checks)
        }
        CheckFormat::Json => report::json::to_text(&report::full::FullCheckReport::new(
            base,
            criteria,
            design_speed_from,
            preset_name,
            &half,
            &checks,
        )),
    };
    Ok(Output::Verdict(text, passed))
}

/// `bumpsim completions SHELL` (with a shell) and `bumpsim man [SUBCOMMAND]` (without):
/// generated from the argument definitions, so they list what the parser accepts.
pub(super) fn generated(
    shell: Option<clap_complete::Shell>,
    subcommand: Option<&str>,
) -> Result<Output> {
    use clap::CommandFactory;
    let mut command = Cli::command();
    let mut out = Vec::new();
    if let Some(shell) = shell {
        clap_complete::generate(shell, &mut command, "bumpsim", &mut out);
    } else {
        // `help` has no page of its own; built, the subcommands carry their page names
        // (bumpsim-run) and usage (bumpsim run).
        let mut command = command.disable_help_subcommand(true);
        command.build();
        let page = match subcommand {
            None => command,
            Some(name) => match command.find_subcommand(name) {
                Some(sub) => sub.clone(),
                None => {
                    let names: Vec<&str> =
                        command.get_subcommands().map(|s| s.get_name()).collect();
                    return Err(Error::input(
                        "subcommand",
                        format!(
                            "`{name}` has no manual page; the pages are {}",
                            names.join(", ")
                        ),
                    ));
                }
            },
        };
        clap_mangen::Man::new(page)
            .source(concat!("bumpsim ", env!("CARGO_PKG_VERSION")))
            .render(&mut out)
            .map_err(|e| Error::input("man", e.to_string()))?;
    }
    String::from_utf8(out)
        .map(Output::Text)
        .map_err(|e| Error::input("man", e.to_string()))
}

/// The non-empty entries of a `--vehicles` list, refused when there are none or more than the
/// command may simulate.
fn vehicle_specs(list: &[String]) -> Result<Vec<&str>> {
    let specs: Vec<&str> = list
        .iter()
        .map(|v| v.trim())
        .filter(|v| !v.is_empty())
        .collect();
    if specs.is_empty() {
        return Err(Error::input(
            "vehicles",
            "the list is empty; name at least one category or file",
        ));
    }
    batch::check_vehicle_count("--vehicles", specs.len())?;
    Ok(specs)
}
