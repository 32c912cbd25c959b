//! The `o` key: what is on screen, exported. Every view gives three files in the export
//! directory (`--export-dir`, the configuration's `export_dir`, else the current directory):
//!
//! - an SVG figure drawn by `crate::plot` from the results the view shows (the figure of the
//!   command the view is, `bumpsim run`, `compare`, `sweep`, `sensitivity`, `validate` or
//!   `map`),
//! - a CSV of the same results written by the CLI's own writers, so that its columns are the
//!   documented ones of that command,
//! - a text file with the `bumpsim …` command line that computes the view again.
//!
//! The names say the view and its scenario (`bumpsim-sim-C-50kmh.svg`), with `-2`, `-3`, …
//! when any of the three exists: nothing is ever written over. Each file is saved through
//! `crate::files::save` (a temporary file renamed into place). A vehicle that is in no file
//! (the custom vehicle being edited) is written beside them as a vehicle file, which the command
//! line names.
//!
//! Nothing here computes: a view that has no results yet (or stale ones) says so instead.

use std::path::{Path, PathBuf};

use crate::error::Error;
use crate::model::assess::Assessment;
use crate::model::contact::{TyreContact, Wheel};
use crate::model::halfcar::Signal;
use crate::model::response::Response;
use crate::model::road::{Bump, InputValue, ProfileMode};
use crate::model::scenario::Scenario;
use crate::model::studies::map::MapInput;
use crate::model::studies::sweep::{SweepPoint, SweepVariable};
use crate::model::suspension::SuspensionModel;
use crate::model::vehicle::Vehicle;
use crate::plot::figures::{self, Crossing};
use crate::plot::{Mark, Panel, Series};
use crate::tui::app::vehicles::Origin;
use crate::tui::app::{App, Effect, Notice, Tab};
use crate::tui::worker::{Analysis, AnalysisResult, FullLayout};

/// How many numbered names (`-2` … `-99`) are tried before giving up.
const MAX_NUMBER: usize = 99;

/// Stands, in an argument, for the path of the vehicle file written beside the export (see
/// [`Export::vehicle_file`]) until that file has its name.
const VEHICLE_FILE: &str = "\u{0}";

type Arg = String;

/// What one press of `o` writes, before it has its file names.
#[derive(Debug, Clone, PartialEq)]
pub struct Export {
    /// The name the files share, before the number and the extension (`bumpsim-sim-C-50kmh`).
    pub stem: String,
    /// The figure, as an SVG document.
    pub svg: String,
    /// The view's data, as the CLI writes it.
    pub csv: String,
    /// The command line's arguments after `bumpsim`.
    args: Vec<Arg>,
    /// A vehicle on screen that is in no file (the custom vehicle), written beside the export
    /// as `<stem>-vehicle.toml`.
    pub vehicle_file: Option<String>,
}

/// Where the files of one export went.
#[derive(Debug, Clone, PartialEq)]
pub struct Written {
    /// The SVG figure.
    pub svg: PathBuf,
    /// The CSV data.
    pub csv: PathBuf,
    /// The command line (`.txt`).
    pub command: PathBuf,
    /// The vehicle file the command line names, when one was needed.
    pub vehicle: Option<PathBuf>,
    /// The command line itself.
    pub command_line: String,
}

impl Export {
    /// The command line, `bumpsim …`, with the vehicle file at `vehicle` (when there is one),
    /// each argument quoted for a POSIX shell where it needs it.
    pub fn command_line(&self, vehicle: Option<&Path>) -> String {
        std::iter::once("bumpsim".to_string())
            .chain(self.args(vehicle).iter().map(|a| shell_quote(a)))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The arguments after `bumpsim`, unquoted, with the vehicle file at `vehicle`.
    pub fn args(&self, vehicle: Option<&Path>) -> Vec<String> {
        let path = vehicle.map_or_else(|| "VEHICLE.toml".to_string(), absolute_text);
        self.args
            .iter()
            .map(|arg| arg.replace(VEHICLE_FILE, &path))
            .collect()
    }
}

/// A path as an absolute one where it can be made so, for a command run from anywhere.
fn absolute_text(path: &Path) -> String {
    std::path::absolute(path)
        .unwrap_or_else(|_| path.to_path_buf())
        .display()
        .to_string()
}

/// A word as a POSIX shell reads it back: as it is when it holds only safe characters, else
/// in single quotes.
pub fn shell_quote(word: &str) -> String {
    let safe = !word.is_empty()
        && word.chars().all(|c| {
            c.is_ascii_alphanumeric()
                || matches!(c, '-' | '_' | '.' | '/' | ':' | ',' | '=' | '%' | '+' | '@')
        });
    if safe {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r"'\''"))
    }
}

/// A file-name-safe piece of text: letters, digits, `.`, `-`, `_` and `+`; others become `-`.
fn name_part(text: &str) -> String {
    let part: String = text
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '-' | '_' | '+') {
                c
            } else {
                '-'
            }
        })
        .collect();
    let part = part.trim_matches('-').to_string();
    if part.is_empty() {
        "view".to_string()
    } else {
        part
    }
}

/// A number as the command line reads it back to the same `f64` (the shortest such text).
fn number(value: f64) -> String {
    format!("{value}")
}

/// The speed as the command line reads it back to the same speed in m/s: in the unit the app
/// shows (km/h, or mph with `units = "imperial"`, so that 30 mph typed is written `30mph`), else
/// in km/h, else in m/s (which always reads back exactly).
fn speed_text(speed_mps: f64, units: crate::config::Units) -> String {
    let kmh = crate::model::scenario::mps_to_kmh(speed_mps);
    let mut candidates = Vec::new();
    if units == crate::config::Units::Imperial {
        let mph = speed_mps / 0.44704;
        candidates.push(format!("{}mph", crate::format::trim_float(mph)));
        candidates.push(format!("{}mph", number(mph)));
    }
    candidates.push(crate::format::trim_float(kmh));
    candidates.push(number(kmh));
    for candidate in candidates {
        if crate::units::parse_speed_mps("speed", &candidate).ok() == Some(speed_mps) {
            return candidate;
        }
    }
    format!("{}m/s", number(speed_mps))
}

impl App {
    /// Exports the view on screen (the `o` key) and says in the status line what was written
    /// where, or why nothing was.
    pub(super) fn export_view(&mut self) -> Effect {
        let dir = self
            .export_dir
            .clone()
            .unwrap_or_else(|| PathBuf::from("."));
        let outcome = self
            .view_export()
            .and_then(|export| write_export(&dir, &export));
        Effect::notice(match outcome {
            Ok(written) => Notice {
                text: format!(
                    "exported {}.svg, .csv, .txt{} to {}",
                    written
                        .svg
                        .file_stem()
                        .map_or_else(String::new, |s| s.to_string_lossy().into_owned()),
                    if written.vehicle.is_some() {
                        ", -vehicle.toml"
                    } else {
                        ""
                    },
                    crate::format::printable(&dir.display().to_string())
                ),
                is_error: false,
            },
            Err(Error::Input { message, .. }) => Notice {
                text: format!("not exported: {message}"),
                is_error: true,
            },
            Err(error) => Notice {
                text: format!("not exported: {error}"),
                is_error: true,
            },
        })
    }

    /// What exporting the view on screen would write, from the results on screen.
    pub fn view_export(&self) -> Result<Export, Error> {
        if self.sync.status == crate::tui::app::Status::Computing {
            return Err(Error::input(
                "export",
                "the view is still being computed; press o again when it is done",
            ));
        }
        match self.tab {
            Tab::Simulation if self.fullcar.full => self.full_simulation_export(),
            Tab::Simulation => self.simulation_export(),
            Tab::Sweep => self.sweep_export(),
            Tab::Sensitivity => self.sensitivity_export(),
            Tab::Validation => self.validation_export(),
            Tab::Design => self.design_export(),
        }
    }

    /// How the command line names a vehicle on screen: a category by name, a file of the
    /// vehicles directory by its path, anything else (the custom vehicle) by the vehicle file
    /// written beside the export.
    fn vehicle_arg(&self, vehicle: &Vehicle, file: &mut Option<String>) -> Arg {
        let entry = self
            .vehicles
            .entries
            .iter()
            .find(|e| e.origin != Origin::Custom && &e.vehicle == vehicle);
        match entry.map(|e| &e.origin) {
            Some(Origin::Builtin) => vehicle.name.clone(),
            Some(Origin::File(path)) => absolute_text(path),
            _ => {
                *file = Some(crate::presets::vehicle_to_toml(vehicle));
                VEHICLE_FILE.to_string()
            }
        }
    }

    /// The bump and model options of a scenario: a preset by name while the bump is still the
    /// preset's, else the shape and each of its dimensions; the profile mode, enveloping, the
    /// tyre model and the suspension when they are not the defaults.
    fn bump_args(&self, scenario: &Scenario, allow_preset: bool) -> Vec<Arg> {
        let mut args = Vec::new();
        let mut text = |s: String| args.push(s);
        let preset = self
            .inputs
            .values
            .preset
            .as_deref()
            .filter(|_| allow_preset)
            .and_then(|name| crate::bumps::resolve_bump(name).ok())
            .filter(|p| p.bump == scenario.bump && p.full_width_bump().is_ok());
        match (&preset, &scenario.bump) {
            (Some(p), _) => {
                text("--bump".into());
                text(p.name.clone());
            }
            (None, bump) => bump_shape_args(bump, &mut text),
        }
        args.extend(model_args(scenario));
        args
    }

    /// The simulation view: one vehicle is `bumpsim run`; several, or the tyre loads on the
    /// lower charts, `bumpsim compare` (whose `--csv` has the tyre loads).
    fn simulation_export(&self) -> Result<Export, Error> {
        let sim = &self.simulation;
        let Some((selected, _)) = sim.selected() else {
            return Err(nothing_yet());
        };
        if sim.assessments.len() != sim.shown.len() {
            return Err(nothing_yet());
        }
        let runs: Vec<(&Scenario, &Response, &Assessment)> = sim
            .shown
            .iter()
            .zip(&sim.assessments)
            .map(|((s, r), a)| (s, r, a))
            .collect();
        let mut vehicle_file = None;
        let single = runs.len() == 1 && !sim.show_loads;
        let mut args = Vec::new();
        if single {
            args.push("run".into());
            args.push("--vehicle".into());
            args.push(self.vehicle_arg(&selected.vehicle, &mut vehicle_file));
        } else {
            args.push("compare".into());
            args.push("--vehicles".into());
            let mut names = Vec::new();
            for (s, _, _) in &runs {
                names.push(self.vehicle_arg(&s.vehicle, &mut vehicle_file));
            }
            args.push(join_vehicles(names)?);
        }
        args.extend(self.bump_args(selected, true));
        args.push("--speed".into());
        args.push(speed_text(selected.speed_mps, self.units));
        let (mut figure, csv) = if single {
            let (s, r, a) = runs[0];
            let outcome = crate::model::studies::run::RunOutcome {
                scenario: s.clone(),
                response: r.clone(),
                assessment: a.clone(),
            };
            (figures::run_figure(&outcome), crate::report::csv::series(r))
        } else {
            (
                figures::compare_figure(&runs),
                crate::report::csv::compare_series(&runs)?,
            )
        };
        if sim.show_loads {
            figure.panels.truncate(2);
            figure.panels.extend(tyre_load_panels(&runs));
        }
        if let Some(t) = sim.cursor() {
            for panel in &mut figure.panels {
                panel.marks.push(Mark {
                    x: t,
                    label: format!("cursor {} s", crate::format::trim_float(t)),
                });
            }
        }
        let names: Vec<String> = runs
            .iter()
            .map(|(s, _, _)| s.vehicle.name.clone())
            .collect();
        let stem = format!(
            "bumpsim-sim-{}-{}kmh{}",
            name_part(&names.join("+")),
            name_part(&crate::format::trim_float(selected.speed_kmh())),
            if sim.show_loads { "-loads" } else { "" }
        );
        Ok(Export {
            stem,
            svg: crate::plot::render_svg(&figure)?,
            csv,
            args,
            vehicle_file,
        })
    }

    /// The simulation view with the full vehicle: `bumpsim run --model full` for one vehicle,
    /// `compare --model full` for several, with the bump's layout (a preset's cushion by the
    /// preset's name) and the crossing's offset; the full vehicle's figure and CSV.
    fn full_simulation_export(&self) -> Result<Export, Error> {
        let Some((Analysis::Full(_), AnalysisResult::Full(runs))) = &self.studies.shown else {
            return Err(nothing_yet());
        };
        let Some(selected) = runs.last() else {
            return Err(nothing_yet());
        };
        let scenario = &selected.full.scenario;
        let mut vehicle_file = None;
        let single = runs.len() == 1;
        let mut args: Vec<Arg> = vec![if single { "run" } else { "compare" }.into()];
        args.extend(["--model".into(), "full".into()]);
        let mut names = Vec::new();
        for run in runs {
            names.push(self.vehicle_arg(&run.full.scenario.vehicle, &mut vehicle_file));
        }
        if single {
            args.push("--vehicle".into());
            args.extend(names);
        } else {
            args.push("--vehicles".into());
            args.push(join_vehicles(names)?);
        }
        // The preset by name carries its layout across the road while both its bump and its
        // layout are unchanged; any other bump is written by its shape and dimensions, and
        // its layout by the layout options.
        let lateral = selected.full.lateral;
        let preset = self
            .inputs
            .values
            .preset
            .as_deref()
            .and_then(|name| crate::bumps::resolve_bump(name).ok())
            .filter(|p| p.bump == scenario.bump && p.lateral == lateral);
        let mut bump = Vec::new();
        match preset {
            Some(p) => bump.extend(["--bump".to_string(), p.name.clone()]),
            None => {
                bump_shape_args(&scenario.bump, &mut |a| bump.push(a));
                bump.extend(lateral_args(lateral));
            }
        }
        bump.extend(model_args(scenario));
        args.extend(bump);
        if selected.full.offset_m != 0.0 {
            args.push("--offset".into());
            args.push(number(selected.full.offset_m));
        }
        args.push("--speed".into());
        args.push(speed_text(scenario.speed_mps, self.units));
        let refs: Vec<_> = runs
            .iter()
            .map(|o| (&o.full, &o.response, &o.assessment))
            .collect();
        let figure = figures::full_figure(&refs);
        let csv = if single {
            crate::report::full::series(&selected.response, &selected.assessment)
        } else {
            crate::report::full::compare_series(&refs)?
        };
        let vehicle_names: Vec<String> = runs
            .iter()
            .map(|o| o.full.scenario.vehicle.name.clone())
            .collect();
        let stem = format!(
            "bumpsim-full-{}-{}kmh",
            name_part(&vehicle_names.join("+")),
            name_part(&crate::format::trim_float(scenario.speed_kmh()))
        );
        Ok(Export {
            stem,
            svg: crate::plot::render_svg(&figure)?,
            csv,
            args,
            vehicle_file,
        })
    }

    /// The sweep view: `bumpsim sweep` over the range the view computed.
    fn sweep_export(&self) -> Result<Export, Error> {
        let Some((
            Analysis::Sweep {
                variable,
                cases,
                full,
            },
            AnalysisResult::Sweep(points, _, wheels),
        )) = &self.studies.shown
        else {
            return Err(nothing_yet());
        };
        let variable = *variable;
        let bases: Vec<&Scenario> = cases
            .iter()
            .filter_map(|c| c.first().map(|case| &case.scenario))
            .collect();
        let Some(&first) = bases.first() else {
            return Err(nothing_yet());
        };
        let mut vehicle_file = None;
        let mut args = vec!["sweep".into(), "--vehicles".into()];
        let mut names = Vec::new();
        for base in &bases {
            names.push(self.vehicle_arg(&base.vehicle, &mut vehicle_file));
        }
        args.push(join_vehicles(names)?);
        // The swept dimension is given as a range, so the bump is given by its shape.
        let range = self.sweep.range(&self.inputs.values);
        // The range as the command line reads it must give the values on screen.
        let shown: Vec<f64> = cases[0].iter().map(|c| c.value).collect();
        if range.values(variable.name()).ok().as_deref() != Some(&shown[..]) {
            return Err(Error::input(
                "export",
                "the sweep on screen is not yet the one of its range; press o again when it is computed",
            ));
        }
        let range_text = format!(
            "{}:{}:{}",
            number(range.start),
            number(range.stop),
            number(range.step)
        );
        let mut bump = self.bump_args(first, variable == SweepVariable::Speed);
        if variable != SweepVariable::Speed {
            let flag = match variable {
                SweepVariable::Height => "--height",
                _ => "--length",
            };
            let at = bump.iter().position(|a| a == flag).ok_or_else(|| {
                Error::input(variable.name(), "the bump has no such dimension to sweep")
            })?;
            bump[at + 1] = range_text.clone();
        }
        args.extend(bump);
        // On the full vehicle: the model, the bump's layout across the road (the bump itself
        // is given by its shape whenever its preset lies across part of the road) and the
        // offset.
        if let Some(layout) = full {
            args.extend(["--model".to_string(), "full".to_string()]);
            args.extend(lateral_args(layout.lateral));
            if layout.offset_m != 0.0 {
                args.push("--offset".into());
                args.push(number(layout.offset_m));
            }
        }
        args.push("--speed".into());
        args.push(if variable == SweepVariable::Speed {
            range_text
        } else {
            speed_text(first.speed_mps, self.units)
        });
        if let (Some(layout), Some(wheels)) = (full, wheels) {
            return self.full_sweep_export(args, variable, &bases, *layout, wheels, vehicle_file);
        }
        let vehicles: Vec<(String, Vec<SweepPoint>)> = bases
            .iter()
            .zip(points)
            .map(|(b, p)| (b.vehicle.name.clone(), p.clone()))
            .collect();
        let crossings: Vec<Crossing> = vehicles
            .iter()
            .flat_map(|(name, points)| crossings(name, points))
            .collect();
        let title = format!(
            "peaks against {} over {}",
            variable.name(),
            crate::report::describe_bump(&first.bump, first.profile)
        );
        let figure = figures::sweep_figure(&title, variable, &vehicles, &crossings);
        let owned: Vec<Scenario> = bases.iter().map(|s| (*s).clone()).collect();
        let rows = points.iter().enumerate().flat_map(|(vehicle, points)| {
            points
                .iter()
                .map(move |&point| Ok(crate::batch::SweepRow { vehicle, point }))
        });
        let mut csv = Vec::new();
        crate::report::sweep::write_csv(&mut csv, variable, &owned, rows).map_err(|e| match e {
            crate::report::sweep::StreamError::Simulation(e) => e,
            crate::report::sweep::StreamError::Output(e) => Error::input("export", e.to_string()),
        })?;
        let names: Vec<&str> = bases.iter().map(|s| s.vehicle.name.as_str()).collect();
        Ok(Export {
            stem: format!(
                "bumpsim-sweep-{}-{}",
                name_part(&names.join("+")),
                variable.name()
            ),
            svg: crate::plot::render_svg(&figure)?,
            csv: String::from_utf8_lossy(&csv).into_owned(),
            args,
            vehicle_file,
        })
    }

    /// The sweep view on the full vehicle: `bumpsim sweep --model full` (in `args`), its
    /// figure and its CSV as the command writes them, from the points on screen.
    fn full_sweep_export(
        &self,
        args: Vec<Arg>,
        variable: SweepVariable,
        bases: &[&Scenario],
        layout: FullLayout,
        wheels: &[Vec<crate::model::studies::full::FullSweepPoint>],
        vehicle_file: Option<String>,
    ) -> Result<Export, Error> {
        let bases: Vec<crate::model::fullcar::FullScenario> = bases
            .iter()
            .map(|s| crate::model::fullcar::FullScenario {
                scenario: (*s).clone(),
                lateral: layout.lateral,
                offset_m: layout.offset_m,
            })
            .collect();
        let rows: Vec<(usize, crate::model::studies::full::FullSweepPoint)> = wheels
            .iter()
            .enumerate()
            .flat_map(|(vehicle, points)| points.iter().map(move |p| (vehicle, p.clone())))
            .collect();
        let figure = figures::full_sweep_figure(variable, &bases, &rows);
        let names: Vec<&str> = bases
            .iter()
            .map(|s| s.scenario.vehicle.name.as_str())
            .collect();
        Ok(Export {
            stem: format!(
                "bumpsim-sweep-full-{}-{}",
                name_part(&names.join("+")),
                variable.name()
            ),
            svg: crate::plot::render_svg(&figure)?,
            csv: crate::report::full::sweep_csv(variable, &bases, &rows),
            args,
            vehicle_file,
        })
    }

    /// The sensitivity view: `bumpsim sensitivity` with the view's step and peak.
    fn sensitivity_export(&self) -> Result<Export, Error> {
        let Some((Analysis::Sensitivity { scenario, step }, AnalysisResult::Sensitivity(result))) =
            &self.studies.shown
        else {
            return Err(nothing_yet());
        };
        let signal = self.studies.peak;
        let mut vehicle_file = None;
        let mut args = vec![
            "sensitivity".into(),
            "--vehicle".into(),
            self.vehicle_arg(&scenario.vehicle, &mut vehicle_file),
        ];
        args.extend(self.bump_args(scenario, true));
        args.push("--speed".into());
        args.push(speed_text(scenario.speed_mps, self.units));
        args.push("--step".into());
        args.push(format!("{}%", number(step * 100.0)));
        args.push("--sort-by".into());
        args.push(peak_arg(signal).into());
        let title = format!(
            "sensitivity of {} over {} at {} km/h",
            scenario.vehicle.name,
            crate::report::describe_bump(&scenario.bump, scenario.profile),
            crate::format::trim_float(scenario.speed_kmh())
        );
        let figure = figures::sensitivity_figure(&title, result, signal);
        Ok(Export {
            stem: format!(
                "bumpsim-sensitivity-{}-{}kmh",
                name_part(&scenario.vehicle.name),
                name_part(&crate::format::trim_float(scenario.speed_kmh()))
            ),
            svg: crate::plot::render_svg(&figure)?,
            csv: crate::report::sweep::sensitivity_csv(result, signal),
            args,
            vehicle_file,
        })
    }

    /// The validation view: `bumpsim validate` with the view's vehicle, profile and low-pass.
    fn validation_export(&self) -> Result<Export, Error> {
        let Some((
            Analysis::Validation {
                vehicle, options, ..
            },
            AnalysisResult::Validation(report),
        )) = &self.studies.shown
        else {
            return Err(nothing_yet());
        };
        let mut vehicle_file = None;
        let mut args = vec![
            "validate".into(),
            "--vehicle".into(),
            self.vehicle_arg(vehicle, &mut vehicle_file),
        ];
        let mut text = |s: String| args.push(s);
        if let ProfileMode::Paper { points_per_half } = options.profile {
            text("--profile".into());
            text("paper".into());
            text("--points".into());
            text(points_per_half.to_string());
        }
        if let Some(step) = options.time_step_s {
            text("--time-step".into());
            text(number(step));
        }
        if let Some(hz) = options.lowpass_hz {
            text("--lowpass".into());
            text(number(hz));
        }
        if options.enveloping {
            text("--enveloping".into());
        }
        if options.tyre_contact == TyreContact::Unilateral {
            text("--tyre-contact".into());
            text("unilateral".into());
        }
        let figure = figures::validate_figure(report);
        Ok(Export {
            stem: format!(
                "bumpsim-validate-{}{}",
                name_part(&vehicle.name),
                options
                    .lowpass_hz
                    .map_or_else(String::new, |hz| format!("-{}Hz", number(hz)))
            ),
            svg: crate::plot::render_svg(&figure)?,
            csv: crate::report::validation::csv(report),
            args,
            vehicle_file,
        })
    }

    /// The design view: `bumpsim map` over the view's grid, in the view's metric, the
    /// feasible designs of the design search outlined.
    fn design_export(&self) -> Result<Export, Error> {
        let Some((Analysis::Design { scenario, x, y, .. }, AnalysisResult::Design(map, outcome))) =
            &self.studies.shown
        else {
            return Err(nothing_yet());
        };
        let metric = self.design.metric;
        let mut vehicle_file = None;
        let mut args = vec![
            "map".into(),
            "--vehicle".into(),
            self.vehicle_arg(&scenario.vehicle, &mut vehicle_file),
        ];
        for (flag, axis) in [("--x", x), ("--y", y)] {
            let values = &axis.values;
            let (first, last) = match (values.first(), values.last()) {
                (Some(a), Some(b)) => (*a, *b),
                _ => return Err(nothing_yet()),
            };
            let step = if values.len() > 1 {
                (last - first) / (values.len() - 1) as f64
            } else {
                1.0
            };
            args.push(flag.into());
            args.push(format!(
                "{}={}:{}:{}",
                axis.input.name(),
                number(first),
                number(last),
                number(step)
            ));
        }
        args.push("--metric".into());
        args.push(metric.name().into());
        args.extend(self.bump_args(scenario, true));
        args.push("--speed".into());
        args.push(speed_text(scenario.speed_mps, self.units));
        let feasible: Vec<Vec<bool>> = crate::tui::view::design::designs_by_cell(map, outcome)
            .iter()
            .map(|row| row.iter().map(|d| d.is_some_and(|d| d.feasible)).collect())
            .collect();
        let criteria = &outcome_criteria(&self.design, self.inputs.values.speed_kmh);
        let title = format!(
            "{} for {}: {} × {} of a {} bump (otherwise as {}){}",
            metric.label(),
            map.vehicle,
            map.y.input.name(),
            map.x.input.name(),
            scenario.bump.shape().name(),
            crate::report::describe_bump(&scenario.bump, scenario.profile),
            if map.x.input == MapInput::Speed || map.y.input == MapInput::Speed {
                String::new()
            } else {
                format!(
                    " at {} km/h",
                    crate::format::trim_float(scenario.speed_kmh())
                )
            }
        );
        let svg = crate::plot::heatmap::heatmap_svg(&title, map, metric, &feasible, criteria)?;
        Ok(Export {
            stem: format!(
                "bumpsim-map-{}-{}kmh-{}",
                name_part(&scenario.vehicle.name),
                name_part(&crate::format::trim_float(scenario.speed_kmh())),
                metric.name()
            ),
            svg,
            csv: crate::report::map::csv(map),
            args,
            vehicle_file,
        })
    }
}

/// What the design view's outline means, for the caption of its figure.
fn outcome_criteria(design: &crate::tui::app::Design, speed_kmh: f64) -> String {
    let c = design.criteria(speed_kmh);
    format!(
        "a feasible design of the design search for the vehicles on screen (comfortable at {} km/h, {} at {} km/h, safe)",
        crate::format::trim_float(c.design_speed_kmh),
        match c.legal_reaction {
            Some(r) => format!("punished from {}", r.label()),
            None => "a peak of 0.5 g".to_string(),
        },
        crate::format::trim_float(c.legal_speed_kmh)
    )
}

fn nothing_yet() -> Error {
    Error::input(
        "export",
        "this view has no results on screen yet; wait for them (or fix the inputs) and press o again",
    )
}

/// The `--vehicles` list: the vehicles' names or paths, comma-separated.
fn join_vehicles(names: Vec<Arg>) -> Result<Arg, Error> {
    if let Some(name) = names.iter().find(|n| n.contains(',')) {
        return Err(Error::input(
            "export",
            format!(
                "the vehicle file `{name}` has a comma in its path, which --vehicles cannot take"
            ),
        ));
    }
    Ok(names.join(","))
}

/// The sweep's crossings as `bumpsim sweep --plot` marks them, from the points' verdicts:
/// the first swept value at which each wheel leaves the road and a stop is struck.
fn crossings(vehicle: &str, points: &[SweepPoint]) -> Vec<Crossing> {
    let first = |what: &str, fails: &dyn Fn(&SweepPoint) -> bool| {
        points.iter().find(|p| fails(p)).map(|p| Crossing {
            vehicle: vehicle.to_string(),
            what: what.to_string(),
            value: p.value,
        })
    };
    let mut out = Vec::new();
    out.extend(first("front wheel leaves the road", &|p| {
        p.verdict.airborne_s[0] > 0.0
    }));
    out.extend(first("rear wheel leaves the road", &|p| {
        p.verdict.airborne_s[1] > 0.0
    }));
    out.extend(first("a suspension stop is struck", &|p| {
        p.verdict.stop_excess_m.iter().any(|&e| e > 0.0)
    }));
    out
}

/// The shape and each dimension of a bump, as the command line takes them.
/// The model options of a scenario that are not the defaults: the profile mode, the time step,
/// enveloping, the tyre model and the suspension.
fn model_args(scenario: &Scenario) -> Vec<Arg> {
    let mut args = Vec::new();
    let mut text = |s: String| args.push(s);
    if let ProfileMode::Paper { points_per_half } = scenario.profile {
        text("--profile".into());
        text("paper".into());
        text("--points".into());
        text(points_per_half.to_string());
    }
    if let Some(step) = scenario.time_step_s {
        text("--time-step".into());
        text(number(step));
    }
    if scenario.enveloping {
        text("--enveloping".into());
    }
    if scenario.tyre_contact == TyreContact::Unilateral {
        text("--tyre-contact".into());
        text("unilateral".into());
    }
    if scenario.suspension != scenario.vehicle.preferred_suspension() {
        text("--suspension".into());
        text(match scenario.suspension {
            SuspensionModel::Linear => "linear".into(),
            SuspensionModel::Nonlinear => "nonlinear".into(),
        });
    }
    args
}

fn bump_shape_args(bump: &Bump, text: &mut impl FnMut(String)) {
    let shape = bump.shape();
    if !matches!(bump, Bump::Profile(_)) {
        text("--shape".into());
        text(shape.name().into());
    }
    for input in shape.inputs() {
        match bump.input(input.key) {
            Some(InputValue::Length(v)) => {
                text(crate::cli::flag(input.key).into());
                text(number(v));
            }
            Some(InputValue::Choice(c)) => {
                text(crate::cli::flag(input.key).into());
                text(c.to_string());
            }
            Some(InputValue::File(f)) => {
                text(crate::cli::flag(input.key).into());
                text(absolute_text(Path::new(&f)));
            }
            None => {}
        }
    }
}

/// The `--sort-by` name of a peak.
fn peak_arg(signal: Signal) -> &'static str {
    match signal {
        Signal::VerticalAcceleration => "vertical-acceleration",
        Signal::Pitch => "pitch",
        Signal::FrontCompression => "front-compression",
        Signal::RearCompression => "rear-compression",
    }
}

/// The lower charts of the simulation view with the tyre loads on: each wheel's tyre load over
/// its static load, one curve per vehicle.
fn tyre_load_panels(runs: &[(&Scenario, &Response, &Assessment)]) -> Vec<Panel> {
    [(Wheel::Front, "front"), (Wheel::Rear, "rear")]
        .into_iter()
        .map(|(wheel, name)| Panel {
            title: format!(
                "{name} tyre load over its static load (below 0: the wheel leaves the road)"
            ),
            y_label: format!("{name} tyre load / static"),
            series: runs
                .iter()
                .map(|&(s, r, a)| {
                    let static_n = a.safety.wheel(wheel).static_load_n;
                    let loads = match wheel {
                        Wheel::Front => &a.front_tyre_load_n,
                        Wheel::Rear => &a.rear_tyre_load_n,
                    };
                    Series::line(
                        format!(
                            "{} (least {} × static)",
                            s.vehicle.name,
                            crate::format::trim_float(
                                (a.safety.wheel(wheel).min_load_ratio * 100.0).round() / 100.0
                            )
                        ),
                        r.t_s
                            .iter()
                            .zip(loads)
                            .map(|(&t, &n)| (t, n / static_n))
                            .collect(),
                    )
                })
                .collect(),
            levels: vec![crate::plot::Level {
                y: 0.0,
                label: "lift-off".to_string(),
            }],
            ..Panel::default()
        })
        .collect()
}

/// Writes an export into `dir` under the first free numbered name; every file is new.
pub fn write_export(dir: &Path, export: &Export) -> Result<Written, Error> {
    use crate::files::{IfExists, Saved, save};
    for n in 1..=MAX_NUMBER {
        let stem = if n == 1 {
            export.stem.clone()
        } else {
            format!("{}-{n}", export.stem)
        };
        let names = [
            format!("{stem}.svg"),
            format!("{stem}.csv"),
            format!("{stem}.txt"),
            format!("{stem}-vehicle.toml"),
        ];
        if names
            .iter()
            .any(|name| std::fs::symlink_metadata(dir.join(name)).is_ok())
        {
            continue;
        }
        let vehicle = match &export.vehicle_file {
            Some(text) => match save(dir, &names[3], text, IfExists::Keep)? {
                Saved::Written(path) => Some(path),
                Saved::Exists(_) => continue,
            },
            None => None,
        };
        let command_line = export.command_line(vehicle.as_deref());
        let mut paths = Vec::new();
        for (name, text) in [
            (&names[0], export.svg.as_str()),
            (&names[1], export.csv.as_str()),
            (&names[2], &format!("{command_line}\n")),
        ] {
            match save(dir, name, text, IfExists::Keep)? {
                Saved::Written(path) => paths.push(path),
                Saved::Exists(path) => {
                    return Err(Error::File {
                        path,
                        line: None,
                        message: "appeared while the export was written; nothing was replaced"
                            .into(),
                    });
                }
            }
        }
        let [svg, csv, command] = <[PathBuf; 3]>::try_from(paths)
            .map_err(|_| Error::input("export", "not every file of the export was written"))?;
        return Ok(Written {
            svg,
            csv,
            command,
            vehicle,
            command_line,
        });
    }
    Err(Error::input(
        "export",
        format!(
            "{}.svg to {}-{MAX_NUMBER}.svg all exist in {}",
            export.stem,
            export.stem,
            dir.display()
        ),
    ))
}

/// The command line's options for how a bump lies across the road (none for the full width).
fn lateral_args(lateral: crate::model::road::Lateral) -> Vec<Arg> {
    use crate::model::road::Lateral;
    match lateral {
        Lateral::FullWidth => Vec::new(),
        Lateral::Cushion {
            plateau_width_m,
            side_ramp_ratio,
        } => vec![
            "--cushion-width".to_string(),
            number(plateau_width_m),
            "--side-ramp".to_string(),
            format!("1:{}", number(side_ramp_ratio)),
        ],
        Lateral::OneSided { side } => vec!["--one-sided".to_string(), side.name().to_string()],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::scenario::kmh_to_mps;

    #[test]
    fn words_are_quoted_only_where_a_shell_needs_it() {
        assert_eq!(shell_quote("--speed"), "--speed");
        assert_eq!(shell_quote("10:100:1"), "10:100:1");
        assert_eq!(shell_quote("/tmp/my car.toml"), "'/tmp/my car.toml'");
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
        assert_eq!(shell_quote(""), "''");
    }

    #[test]
    fn speeds_are_written_so_that_they_read_back_the_same() {
        for kmh in [50.0, 30.0, 48.28032, 13.0, 99.9, 0.1, 300.0] {
            let mps = kmh_to_mps(kmh);
            let text = speed_text(mps, crate::config::Units::Metric);
            assert_eq!(
                crate::units::parse_speed_mps("speed", &text).unwrap(),
                mps,
                "{kmh} km/h written {text}"
            );
        }
        assert_eq!(
            speed_text(kmh_to_mps(50.0), crate::config::Units::Metric),
            "50"
        );
        // In imperial units, a speed typed in mph is written in mph.
        let typed = crate::units::parse_speed_mps("speed", "30mph").unwrap();
        let scenario_mps = kmh_to_mps(crate::model::scenario::mps_to_kmh(typed));
        let text = speed_text(scenario_mps, crate::config::Units::Imperial);
        assert_eq!(
            crate::units::parse_speed_mps("speed", &text).unwrap(),
            scenario_mps,
            "{text}"
        );
        assert_eq!(text, "30mph");
    }

    use crate::model::simulate::Simulator;
    use crate::tui::app::{Options, Tab};
    use crate::tui::worker::{compute, run_request};
    use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyEventKind, KeyEventState, KeyModifiers};

    /// The app on a fresh export directory, with every request computed at once.
    struct Driven {
        app: App,
        simulator: Simulator,
        dir: tempfile::TempDir,
    }

    impl Driven {
        fn new() -> Driven {
            let dir = tempfile::tempdir().unwrap();
            let app = App::new(Options {
                export_dir: Some(dir.path().to_path_buf()),
                ..Options::default()
            });
            let mut driven = Driven {
                app,
                simulator: Simulator::new(),
                dir,
            };
            let request = driven.app.request();
            driven.run(request);
            driven
        }

        fn run(&mut self, request: Option<crate::tui::worker::Request>) {
            if let Some(request) = request {
                let outcome =
                    run_request(&mut self.simulator, compute, &request, &mut |_, _| true).unwrap();
                self.app.apply(outcome);
            }
        }

        fn press(&mut self, c: char) {
            let request = self.app.handle_key(KeyEvent {
                code: KeyCode::Char(c),
                modifiers: KeyModifiers::NONE,
                kind: KeyEventKind::Press,
                state: KeyEventState::NONE,
            });
            self.run(request);
        }

        /// Presses `o`; returns the files written (sorted) and the status line's text.
        fn export(&mut self) -> (Vec<String>, String) {
            let before = self.files();
            self.press('o');
            let notice = self.app.notice.clone().expect("o always says something");
            assert!(!notice.is_error, "{}", notice.text);
            let after = self.files();
            let new = after.into_iter().filter(|f| !before.contains(f)).collect();
            (new, notice.text)
        }

        fn files(&self) -> Vec<String> {
            let mut names: Vec<String> = std::fs::read_dir(self.dir.path())
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect();
            names.sort();
            names
        }

        fn read(&self, name: &str) -> String {
            std::fs::read_to_string(self.dir.path().join(name)).unwrap()
        }
    }

    /// The SVG is well-formed XML whose root is `svg`, with some text in it.
    fn assert_svg(text: &str) {
        let document = roxmltree::Document::parse(text).expect("the SVG is well-formed XML");
        assert_eq!(document.root_element().tag_name().name(), "svg");
        assert!(document.descendants().any(|n| n.has_tag_name("text")));
    }

    /// The command line of an export parses as the CLI's and names the view's subcommand.
    fn assert_command(text: &str, subcommand: &str) {
        use clap::Parser;
        let line = text.trim_end();
        assert!(!line.contains('\n'), "one line: {text}");
        let words: Vec<&str> = line.split(' ').collect();
        assert_eq!(words[0], "bumpsim");
        assert_eq!(words[1], subcommand, "{line}");
        crate::cli::Cli::try_parse_from(&words).unwrap_or_else(|e| panic!("{line}: {e}"));
    }

    #[test]
    fn o_exports_the_simulation_view_as_figure_data_and_command() {
        let mut d = Driven::new();
        let (files, notice) = d.export();
        assert_eq!(
            files,
            [
                "bumpsim-sim-C-50kmh.csv",
                "bumpsim-sim-C-50kmh.svg",
                "bumpsim-sim-C-50kmh.txt"
            ]
        );
        assert!(notice.contains("bumpsim-sim-C-50kmh"), "{notice}");
        assert!(
            notice.contains(&d.dir.path().display().to_string()),
            "{notice}"
        );
        assert_svg(&d.read("bumpsim-sim-C-50kmh.svg"));
        let (_, response) = d.app.simulation.selected().unwrap();
        assert_eq!(
            d.read("bumpsim-sim-C-50kmh.csv"),
            crate::report::csv::series(response)
        );
        let command = d.read("bumpsim-sim-C-50kmh.txt");
        assert_eq!(
            command,
            "bumpsim run --vehicle C --shape circular --length 4 --height 0.06 --speed 50\n"
        );
        assert_command(&command, "run");
        // Again: new names, the first files untouched.
        let (again, _) = d.export();
        assert_eq!(
            again,
            [
                "bumpsim-sim-C-50kmh-2.csv",
                "bumpsim-sim-C-50kmh-2.svg",
                "bumpsim-sim-C-50kmh-2.txt"
            ]
        );
        assert_eq!(d.read("bumpsim-sim-C-50kmh.txt"), command);
    }

    #[test]
    fn the_tyre_loads_and_a_comparison_export_as_compare() {
        let mut d = Driven::new();
        d.press('t');
        let (files, _) = d.export();
        assert!(files.contains(&"bumpsim-sim-C-50kmh-loads.svg".to_string()));
        let svg = d.read("bumpsim-sim-C-50kmh-loads.svg");
        assert_svg(&svg);
        assert!(
            svg.contains("front tyre load / static"),
            "the loads are drawn"
        );
        let command = d.read("bumpsim-sim-C-50kmh-loads.txt");
        assert_command(&command, "compare");
        assert!(command.contains("--vehicles C "), "{command}");
        let csv = d.read("bumpsim-sim-C-50kmh-loads.csv");
        assert!(
            csv.starts_with("t_s,C.vertical_acceleration_mps2"),
            "{csv:.80}"
        );
        assert!(csv.lines().next().unwrap().contains("C.front_tyre_load_n"));
        // All four categories, loads off: compare's CSV with every vehicle.
        d.press('t');
        d.press('c');
        assert_eq!(d.app.simulation.shown.len(), 4);
        let (files, _) = d.export();
        let txt = files.iter().find(|f| f.ends_with(".txt")).unwrap();
        assert!(txt.starts_with("bumpsim-sim-A+D+E+C-50kmh"), "{txt}");
        let command = d.read(txt);
        assert_command(&command, "compare");
        assert!(command.contains("--vehicles A,D,E,C "), "{command}");
    }

    #[test]
    fn the_custom_vehicle_is_written_beside_the_export_and_named_by_the_command() {
        let mut d = Driven::new();
        let custom = d.app.vehicles.entries.len() - 1;
        d.app.vehicles.selected = custom;
        d.app.vehicles.custom_mut().sprung_mass_kg = 1234.5;
        let request = d.app.request();
        d.run(request);
        let (files, notice) = d.export();
        assert!(notice.contains("-vehicle.toml"), "{notice}");
        let toml = files.iter().find(|f| f.ends_with("-vehicle.toml")).unwrap();
        let path = d.dir.path().join(toml);
        let vehicle =
            crate::presets::resolve_vehicle_in(&path.display().to_string(), None).unwrap();
        assert_eq!(&vehicle, d.app.vehicle());
        let txt = files.iter().find(|f| f.ends_with(".txt")).unwrap();
        let command = d.read(txt);
        assert!(command.contains(&path.display().to_string()), "{command}");
    }

    #[test]
    fn every_study_view_exports_its_own_command_and_data() {
        let mut d = Driven::new();
        // 2: the sweep over speed.
        d.press('2');
        assert_eq!(d.app.tab, Tab::Sweep);
        let (files, _) = d.export();
        assert_eq!(
            files,
            [
                "bumpsim-sweep-C-speed.csv",
                "bumpsim-sweep-C-speed.svg",
                "bumpsim-sweep-C-speed.txt"
            ]
        );
        assert_svg(&d.read("bumpsim-sweep-C-speed.svg"));
        let command = d.read("bumpsim-sweep-C-speed.txt");
        assert_command(&command, "sweep");
        assert!(command.contains("--speed 10:100:1"), "{command}");
        let csv = d.read("bumpsim-sweep-C-speed.csv");
        assert!(csv.starts_with("vehicle,speed_kmh,"), "{csv:.60}");
        assert_eq!(csv.lines().count(), 1 + 91);
        // The height swept: the range replaces the height.
        d.press('v');
        let (files, _) = d.export();
        let command = d.read(files.iter().find(|f| f.ends_with(".txt")).unwrap());
        assert_command(&command, "sweep");
        assert!(
            command.contains("--height 0.005:2:0.005") || command.contains("--height 0.005:"),
            "{command}"
        );
        // 3: the sensitivity.
        d.press('3');
        let (files, _) = d.export();
        assert!(
            files.contains(&"bumpsim-sensitivity-C-50kmh.svg".to_string()),
            "{files:?}"
        );
        assert_svg(&d.read("bumpsim-sensitivity-C-50kmh.svg"));
        let command = d.read("bumpsim-sensitivity-C-50kmh.txt");
        assert_command(&command, "sensitivity");
        assert!(
            command.contains("--step 10% --sort-by vertical-acceleration"),
            "{command}"
        );
        assert!(d.read("bumpsim-sensitivity-C-50kmh.csv").lines().count() > 5);
        // 4: the validation, with its low-pass.
        d.press('4');
        d.press('f');
        let (files, _) = d.export();
        assert!(
            files.contains(&"bumpsim-validate-D-30Hz.svg".to_string()),
            "{files:?}"
        );
        assert_svg(&d.read("bumpsim-validate-D-30Hz.svg"));
        let command = d.read("bumpsim-validate-D-30Hz.txt");
        assert_eq!(command, "bumpsim validate --vehicle D --lowpass 30\n");
        assert_command(&command, "validate");
        // 5: the design map.
        d.press('5');
        let (files, _) = d.export();
        let svg = files.iter().find(|f| f.ends_with(".svg")).unwrap();
        assert!(svg.starts_with("bumpsim-map-D-50kmh-acceleration"), "{svg}");
        assert_svg(&d.read(svg));
        let command = d.read(&svg.replace(".svg", ".txt"));
        assert_command(&command, "map");
        assert!(
            command.contains("--x length=2:8:0.5 --y height=0.03:0.12:0.0075"),
            "{command}"
        );
        let csv = d.read(&svg.replace(".svg", ".csv"));
        assert_eq!(
            csv,
            crate::report::map::csv(match &d.app.studies.shown {
                Some((_, AnalysisResult::Design(map, _))) => map,
                _ => panic!("the map is on screen"),
            })
        );
    }

    #[test]
    fn the_command_lines_rebuild_the_scenarios_on_screen() {
        use clap::Parser;
        let mut d = Driven::new();
        // A flat-top, rolling tyre, unilateral contact, at a speed typed in mph.
        d.app.inputs.values.bump = Bump::FlatTop {
            height_m: 0.075,
            ramp_length_m: 1.25,
            plateau_length_m: 3.5,
            ramp_shape: crate::model::road::RampShape::Cosine,
        };
        d.app.inputs.values.enveloping = true;
        d.app.inputs.values.tyre_contact = TyreContact::Unilateral;
        d.app.inputs.values.speed_kmh = crate::model::scenario::mps_to_kmh(
            crate::units::parse_speed_mps("speed", "30mph").unwrap(),
        );
        let request = d.app.request();
        d.run(request);
        let export = d.app.view_export().unwrap();
        let args = export.args(None);
        let cli = crate::cli::Cli::try_parse_from(
            std::iter::once("bumpsim".to_string()).chain(args.clone()),
        )
        .unwrap();
        let Some(crate::cli::Command::Run(run)) = cli.command else {
            panic!("{args:?}")
        };
        let vehicle = crate::presets::resolve_vehicle_in(&run.vehicle, None).unwrap();
        let rebuilt = run.scenario.scenario(vehicle).unwrap();
        assert_eq!(
            &rebuilt,
            &d.app.simulation.selected().unwrap().0,
            "{args:?}"
        );
    }

    #[test]
    fn an_unwritable_directory_is_said_in_the_status_line_and_nothing_is_lost() {
        let mut d = Driven::new();
        let file = d.dir.path().join("not-a-dir");
        std::fs::write(&file, "x").unwrap();
        d.app.export_dir = Some(file.join("sub"));
        let before = d.app.simulation.shown.len();
        d.press('o');
        let notice = d.app.notice.clone().unwrap();
        assert!(notice.is_error, "{notice:?}");
        assert!(notice.text.starts_with("not exported:"), "{}", notice.text);
        assert_eq!(d.app.simulation.shown.len(), before);
        assert!(!d.app.should_quit);
    }

    #[test]
    fn a_view_without_results_says_so() {
        let mut app = App::new(Options::default());
        let notice = match app.export_view().notice {
            Some(n) => n,
            None => panic!("a notice"),
        };
        assert!(notice.is_error);
        assert!(
            notice.text.contains("still being computed") || notice.text.contains("no results"),
            "{}",
            notice.text
        );
    }
}
