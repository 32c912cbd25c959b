//! The command line: argument definitions, turning arguments into scenarios, and dispatch.
//!
//! Values are taken as text and parsed by [`crate::units`], so that the command line, the
//! terminal UI and vehicle files share one set of parsers and one style of error message.

use std::io::{IsTerminal, Write};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::batch;
use crate::bumps;
use crate::error::{Error, Result};
use crate::model::assess::Assessment;
use crate::model::bump::{Bump, ProfileMode};
use crate::model::contact::TyreContact;
use crate::model::design_check::{self, DesignCriteria};
use crate::model::shapes::{InputValue, RampShape, Shape};
use crate::model::simulate::{Response, Scenario, Simulator};
use crate::model::sweep::{SweepRange, SweepVariable};
use crate::model::validation::{self, ModelOptions};
use crate::model::vehicle::Vehicle;
use crate::presets;
use crate::progress::Progress;
use crate::report;
use crate::report::sweep::StreamError;
use crate::units;

/// Exit status for bad input (as clap uses for bad arguments).
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit status when the output cannot be written.
pub const EXIT_IO: u8 = 1;

const ABOUT: &str = "Predicts what a speed bump does to a vehicle: a circular bump from its length and height (or a parabolic, cosine, flat-top or measured one), a 4-degree-of-freedom half-car model (bounce, pitch, front and rear wheel), and the paper's vehicle categories A, C, D and E.";

const AFTER_HELP: &str = "\
Units: plain lengths are metres and plain speeds km/h; suffixes mm, cm, m and km/h, m/s, mph are accepted (--height 6cm, --speed 13.9m/s).

Examples:
  bumpsim                                   open the terminal UI on the default scenario
  bumpsim run --vehicle C --length 4 --height 0.06 --speed 50
  bumpsim run --vehicle D --height 10cm --length 90cm --speed 30 --format json
  bumpsim run --vehicle my-car.toml --set front.damping_ns_per_m=2500 --format csv
  bumpsim run --shape flat-top --height 10cm --ramp-length 1.5 --plateau-length 4 --speed 40
  bumpsim run --bump watts-75 --vehicle A --speed 30 --enveloping
  bumpsim run --profile-file measured.csv --format json
  bumpsim run --vehicle D --length 60cm --height 7cm --speed 50 --tyre-contact unilateral
  bumpsim compare --vehicles A,C,D,E --length 4 --height 0.06 --speed 50
  bumpsim sweep --vehicles A,C,D,E --length 0.9 --height 0.1 --speed 10:100:5
  bumpsim sensitivity --vehicle C --step 10%
  bumpsim check --length 4 --height 0.06 --design-speed 30 --vehicles A,C,D,E
  bumpsim validate --lowpass 20            the paper's Table 3, simulated peaks low-passed at 20 Hz
  bumpsim bumps                             list the bump presets and shapes";

/// Top-level arguments.
#[derive(Debug, Parser)]
#[command(name = "bumpsim", version, about = ABOUT, after_help = AFTER_HELP)]
pub struct Cli {
    /// What to do; without a subcommand bumpsim opens the terminal UI on the default scenario
    /// (category C, 4 m × 6 cm, 50 km/h), or prints that scenario's table when standard
    /// output is not a terminal.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Terminal UI: draw with plain ASCII (for terminals or locales without UTF-8).
    #[arg(long, global = false)]
    pub ascii: bool,
    /// Terminal UI: directory of user vehicle files, listed beside the categories and where
    /// the vehicle form saves [default: the platform's config directory, e.g. ~/.config/bumpsim/vehicles].
    #[arg(long, value_name = "DIR")]
    pub vehicles_dir: Option<std::path::PathBuf>,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Simulate one vehicle over one bump and print the peaks, the JSON report or the time series.
    Run(RunArgs),
    /// Simulate several vehicles over the same bump: the paper's Table 2 layout, with the paper's
    /// values and the difference where the paper has them.
    Compare(CompareArgs),
    /// Peaks against speed, bump height or bump length (give that one as start:stop:step,
    /// inclusive), for one or several vehicles, computed on every core.
    Sweep(SweepArgs),
    /// How much each peak changes when each vehicle parameter, the speed, the bump length or
    /// its height moves by ±step, sorted by influence.
    Sensitivity(SensitivityArgs),
    /// Simulate every case of the paper's Table 3 (road measurements of a segment D car) and set
    /// our peak acceleration beside the measurement and the paper's model, with the errors.
    Validate(ValidateArgs),
    /// List the built-in bump presets (for --bump) and the bump shapes (for --shape).
    Bumps(BumpsArgs),
    /// Check a bump design: comfortable at the design speed, unpleasant at the legal speed, and
    /// no wheel off the road or suspension stop struck up to it. Exit status 0 when every check
    /// passes for every vehicle, 1 when one fails.
    Check(CheckArgs),
    /// Print a completion script for a shell to stdout, e.g.
    /// `bumpsim completions bash > ~/.local/share/bash-completion/completions/bumpsim`.
    Completions {
        /// The shell the script is for.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff) to stdout, e.g. `bumpsim man | man -l -` or
    /// `bumpsim man run > bumpsim-run.1`.
    Man {
        /// Print this subcommand's page (bumpsim-run(1), …) instead of bumpsim(1).
        subcommand: Option<String>,
    },
}

/// Output formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// A readable table.
    Table,
    /// One JSON document.
    Json,
    /// Comma-separated values with a header line.
    Csv,
}

/// How the bump becomes a road input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ProfileArg {
    /// The exact circular arc.
    Exact,
    /// The paper's discretization: --points chords per half, travelled at the vehicle speed.
    Paper,
}

/// Bump shapes (`--shape`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ShapeArg {
    /// Circular segment from --length and --height (the paper's bump; the default).
    Circular,
    /// Parabola z = 4H·x(L − x)/L² from --length and --height.
    Parabolic,
    /// Cosine z = H/2·(1 − cos 2πx/L) from --length and --height.
    Cosine,
    /// Ramp, plateau, ramp (speed table, raised crossing) from --height, --ramp-length, --plateau-length and --ramp-shape.
    FlatTop,
    /// x,height points from --profile-file.
    Profile,
}

impl From<ShapeArg> for Shape {
    fn from(arg: ShapeArg) -> Shape {
        match arg {
            ShapeArg::Circular => Shape::Circular,
            ShapeArg::Parabolic => Shape::Parabolic,
            ShapeArg::Cosine => Shape::Cosine,
            ShapeArg::FlatTop => Shape::FlatTop,
            ShapeArg::Profile => Shape::Profile,
        }
    }
}

/// Flat-top ramp shapes (`--ramp-shape`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RampArg {
    /// A straight slope (the default).
    Straight,
    /// Half a circular hump (a Watts hump's half).
    Circular,
    /// Half a parabola.
    Parabolic,
    /// Half a cosine wave (a sinusoidal ramp).
    Cosine,
}

impl From<RampArg> for RampShape {
    fn from(arg: RampArg) -> RampShape {
        match arg {
            RampArg::Straight => RampShape::Straight,
            RampArg::Circular => RampShape::Circular,
            RampArg::Parabolic => RampShape::Parabolic,
            RampArg::Cosine => RampShape::Cosine,
        }
    }
}

/// The tyre model on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ContactArg {
    /// The paper's linear tyre; stretches where its load would be negative are flagged.
    Linear,
    /// A tyre that pushes but never pulls: the wheel leaves the road and lands.
    Unilateral,
}

impl From<ContactArg> for TyreContact {
    fn from(arg: ContactArg) -> Self {
        match arg {
            ContactArg::Linear => TyreContact::Linear,
            ContactArg::Unilateral => TyreContact::Unilateral,
        }
    }
}

/// The bump, speed and model options shared by every simulating subcommand.
#[derive(Debug, Clone, Args)]
pub struct ScenarioArgs {
    /// A built-in bump preset by name (see `bumpsim bumps`) or a path to a bump .toml file; sets the whole bump.
    #[arg(long, value_name = "NAME|FILE")]
    pub bump: Option<String>,
    /// Bump shape; default circular, or profile when --profile-file is given.
    #[arg(long, value_enum, value_name = "SHAPE")]
    pub shape: Option<ShapeArg>,
    /// Bump length along the road (circular, parabolic, cosine), 5 cm to 200 m; metres unless a unit is given (4, 400cm); default 4.
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub length: Option<String>,
    /// Bump height at the crest, 1 mm to 1 m and at most length/2 (flat-top: at most the ramp length); metres unless a unit is given (0.06, 6cm, 60mm); default 0.06 (flat-top 0.10).
    #[arg(long, value_name = "HEIGHT", allow_hyphen_values = true)]
    pub height: Option<String>,
    /// Length of each flat-top ramp, 1 cm to 100 m; default 2.5 m (the Spanish raised crossing for 50 km/h).
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub ramp_length: Option<String>,
    /// Length of the flat-top plateau, 0 to 200 m (the whole flat-top at most 200 m); default 4 m.
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub plateau_length: Option<String>,
    /// How the flat-top ramps rise; rounded ramps are halves of the hump of that family; default straight.
    #[arg(long, value_enum, value_name = "RAMP")]
    pub ramp_shape: Option<RampArg>,
    /// CSV file of x,height pairs in metres (x increasing, first and last height 0) for --shape profile.
    #[arg(long, value_name = "FILE")]
    pub profile_file: Option<std::path::PathBuf>,
    /// See the road through the tyre: a rigid circle of the vehicle's tyre_radius_m (default 0.30 m) rolling over the bump, instead of the paper's point contact.
    #[arg(long)]
    pub enveloping: bool,
    /// Vehicle speed, above 0 and at most 300 km/h; km/h unless a unit is given (50, 13.9m/s, 30mph).
    #[arg(
        long,
        value_name = "SPEED",
        default_value = "50",
        allow_hyphen_values = true
    )]
    pub speed: String,
    /// Road input, time step, parameter overrides and low-pass.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Tyre model: the paper's linear tyre, or one that cannot pull (the wheel flies and lands).
    #[arg(long, value_enum, default_value_t = ContactArg::Linear)]
    pub tyre_contact: ContactArg,
}

/// The model options every simulating command takes; `bumpsim validate` takes them alone, its
/// bumps and speeds coming from the table.
#[derive(Debug, Clone, Args)]
pub struct ModelArgs {
    /// Road input for the circular bump: the exact arc, or the paper's N-segment discretization.
    #[arg(long, value_enum, default_value_t = ProfileArg::Exact)]
    pub profile: ProfileArg,
    /// Segments per half of the bump for --profile paper (1 to 10000; the paper's Fig. 2 uses 3).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub points: Option<String>,
    /// Time step; default 1 ms, halved until a wheel's passage over the bump, and over its shortest feature (a flat-top's ramp), spans at least 200 steps (0.5ms, 0.0005).
    #[arg(long, value_name = "STEP", allow_hyphen_values = true)]
    pub time_step: Option<String>,
    /// Override one vehicle parameter, by its key in the vehicle file (front.damping_ns_per_m=2500); repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
    /// Low-pass the simulated vertical acceleration before its peak and peak count are taken: a zero-phase 2nd-order Butterworth with this cutoff, above 0 and below the Nyquist frequency 1/(2·time step) (20, 20Hz). Off by default.
    #[arg(long, value_name = "HZ", allow_hyphen_values = true)]
    pub lowpass: Option<String>,
}

impl ModelArgs {
    /// The options, every value parsed and checked.
    pub fn options(&self) -> Result<ModelOptions> {
        Ok(ModelOptions {
            profile: profile_mode(self.profile, self.points.as_deref())?,
            time_step_s: self
                .time_step
                .as_deref()
                .map(|text| units::parse_time_s("time step", text))
                .transpose()?,
            lowpass_hz: parse_lowpass(self.lowpass.as_deref())?,
        })
    }
}

/// `bumpsim validate`.
#[derive(Debug, Clone, Args)]
pub struct ValidateArgs {
    /// A category (A, C, D, E) or a path to a vehicle .toml file [default: the table's vehicle, D].
    #[arg(long, value_name = "VEHICLE")]
    pub vehicle: Option<String>,
    #[command(flatten)]
    pub model: ModelArgs,
    /// Output: a readable table with the summary, a JSON report, or one CSV row per case.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `bumpsim run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// A category (A, C, D, E) or a path to a vehicle .toml file.
    #[arg(long, value_name = "VEHICLE", default_value = "C")]
    pub vehicle: String,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Output: a readable table, a JSON report, or the time series as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `bumpsim compare`.
#[derive(Debug, Clone, Args)]
pub struct CompareArgs {
    /// Comma-separated categories or vehicle files.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "A,C,D,E"
    )]
    pub vehicles: Vec<String>,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Output: the Table 2 layout, a JSON array of run reports, or one CSV row per vehicle.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `bumpsim bumps`.
#[derive(Debug, Clone, Args)]
pub struct BumpsArgs {
    /// Output: a readable list, or a JSON object with the presets and the shapes.
    #[arg(long, value_enum, default_value_t = ListFormat::Table)]
    pub format: ListFormat,
}

/// Output formats of `bumpsim bumps`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ListFormat {
    /// A readable list.
    Table,
    /// One JSON document.
    Json,
}

/// Default segments per half for the paper profile: the paper's Fig. 2 example.
pub const DEFAULT_PAPER_POINTS: u32 = 3;

impl ScenarioArgs {
    /// The profile mode from `--profile` and `--points`.
    pub fn profile_mode(&self) -> Result<ProfileMode> {
        profile_mode(self.model.profile, self.model.points.as_deref())
    }

    /// The low-pass cutoff from `--lowpass` (Hz), checked to be finite and above 0; the upper
    /// limit, the Nyquist frequency, depends on the time step and is checked when applied.
    pub fn lowpass_hz(&self) -> Result<Option<f64>> {
        parse_lowpass(self.model.lowpass.as_deref())
    }

    /// The bump from `--bump`, or from `--shape` and its inputs; every value is parsed and
    /// checked.
    pub fn bump(&self) -> Result<Bump> {
        let given: Vec<(&str, bool)> = vec![
            ("--shape", self.shape.is_some()),
            ("--length", self.length.is_some()),
            ("--height", self.height.is_some()),
            ("--ramp-length", self.ramp_length.is_some()),
            ("--plateau-length", self.plateau_length.is_some()),
            ("--ramp-shape", self.ramp_shape.is_some()),
            ("--profile-file", self.profile_file.is_some()),
        ];
        if let Some(spec) = &self.bump {
            if let Some((flag, _)) = given.iter().find(|(_, given)| *given) {
                return Err(Error::input(
                    "bump",
                    format!("--bump sets the whole bump; drop {flag} (or drop --bump)"),
                ));
            }
            return Ok(bumps::resolve_bump(spec)?.bump);
        }
        let shape: Shape = match (self.shape, &self.profile_file) {
            (Some(shape), _) => shape.into(),
            (None, Some(_)) => Shape::Profile,
            (None, None) => Shape::Circular,
        };
        // Flags that do not belong to the shape are an error rather than silently ignored.
        for (flag, given) in &given[1..] {
            let applies = shape.inputs().iter().any(|i| i.flag == *flag);
            if *given && !applies {
                let flags: Vec<&str> = shape.inputs().iter().map(|i| i.flag).collect();
                return Err(Error::input(
                    flag.trim_start_matches('-').replace('-', " "),
                    format!(
                        "{flag} does not apply to a {} bump, which takes {}",
                        shape.name(),
                        flags.join(", ")
                    ),
                ));
            }
        }
        if shape == Shape::Profile {
            let path = self.profile_file.as_deref().ok_or_else(|| {
                Error::input(
                    "profile file",
                    "--shape profile needs --profile-file FILE (a CSV of x,height pairs in metres)",
                )
            })?;
            return bumps::load_profile_csv(path);
        }
        let mut values: Vec<(&str, InputValue)> = Vec::new();
        for (key, field, text) in [
            ("length_m", "length", &self.length),
            ("height_m", "height", &self.height),
            ("ramp_length_m", "ramp length", &self.ramp_length),
            ("plateau_length_m", "plateau length", &self.plateau_length),
        ] {
            if let Some(text) = text {
                values.push((key, InputValue::Length(units::parse_length_m(field, text)?)));
            }
        }
        if let Some(ramp) = self.ramp_shape {
            values.push((
                "ramp_shape",
                InputValue::Choice(RampShape::from(ramp).name()),
            ));
        }
        Bump::from_inputs(shape, &values)
    }

    /// The scenario for one vehicle; every value is parsed and checked.
    pub fn scenario(&self, vehicle_spec: &str) -> Result<Scenario> {
        for (field, text) in [
            ("length", self.length.as_deref().unwrap_or_default()),
            ("height", self.height.as_deref().unwrap_or_default()),
            ("speed", self.speed.as_str()),
        ] {
            if text.contains(':') {
                return Err(Error::input(
                    field,
                    format!(
                        "`{text}` is a range; ranges (start:stop:step) are for `bumpsim sweep`"
                    ),
                ));
            }
        }
        let mut vehicle = presets::resolve_vehicle(vehicle_spec)?;
        apply_overrides(&mut vehicle, &self.model.overrides)?;
        let bump = self.bump()?;
        let speed_mps = units::parse_speed_mps("speed", &self.speed)?;
        Scenario::validate_speed(speed_mps)?;
        let mut scenario = Scenario::new(vehicle, bump, self.profile_mode()?, 0.0);
        scenario.speed_mps = speed_mps;
        scenario.enveloping = self.enveloping;
        scenario.tyre_contact = self.tyre_contact.into();
        scenario.time_step_s = self.model.options()?.time_step_s;
        scenario.validate()?;
        Ok(scenario)
    }
}

/// The profile mode from `--profile` and `--points`.
pub fn profile_mode(profile: ProfileArg, points: Option<&str>) -> Result<ProfileMode> {
    match (profile, points) {
        (ProfileArg::Exact, None) => Ok(ProfileMode::Exact),
        (ProfileArg::Exact, Some(_)) => Err(Error::input(
            "points",
            "--points applies to --profile paper only; add --profile paper or drop --points",
        )),
        (ProfileArg::Paper, points) => {
            let points_per_half = match points {
                Some(text) => units::parse_count("points", text, 1, ProfileMode::MAX_POINTS)?,
                None => DEFAULT_PAPER_POINTS,
            };
            Ok(ProfileMode::Paper { points_per_half })
        }
    }
}

/// `--lowpass HZ`: a finite frequency above 0. The upper limit, the Nyquist frequency, depends
/// on the time step and is checked when the filter is applied.
pub fn parse_lowpass(text: Option<&str>) -> Result<Option<f64>> {
    text.map(|text| {
        let hz = units::parse_frequency_hz("lowpass", text)?;
        if hz > 0.0 {
            Ok(hz)
        } else {
            Err(Error::input(
                "lowpass",
                format!(
                    "{} Hz is not allowed; the cutoff must be above 0 Hz and below the Nyquist frequency 1/(2·time step)",
                    crate::error::num(hz)
                ),
            ))
        }
    })
    .transpose()
}

/// A closing line for tables computed with `--lowpass`.
fn lowpass_note(lowpass_hz: Option<f64>) -> String {
    lowpass_hz.map_or(String::new(), |hz| {
        format!(
            "\nvertical acceleration low-passed at {} Hz (zero-phase 2nd-order Butterworth) before its peak\n",
            report::trim_float(hz)
        )
    })
}

/// Applies `--set key=value` overrides in order; the first bad one is an error.
pub fn apply_overrides(vehicle: &mut Vehicle, overrides: &[String]) -> Result<()> {
    for item in overrides {
        let (key, value) = item.split_once('=').ok_or_else(|| {
            Error::input(
                "--set",
                format!("`{item}` is not KEY=VALUE (e.g. front.damping_ns_per_m=2500)"),
            )
        })?;
        let key = key.trim();
        Vehicle::parameter(key)?;
        let value = units::parse_number(key, value)?;
        vehicle.set(key, value)?;
    }
    Ok(())
}

/// What a command prints.
enum Output {
    Text(String),
    /// A report and whether every check passed (exit status 0, else 1).
    Verdict(String, bool),
    /// Output written as it is computed (a sweep), so that it never has to be held whole.
    Stream(StreamWriter),
}

/// Writes a command's output to the given writer as it is computed.
type StreamWriter = Box<dyn FnOnce(&mut dyn Write) -> std::result::Result<(), StreamError>>;

/// Exit status of `bumpsim check` when a check fails.
pub const EXIT_CHECK_FAILED: u8 = 1;

/// Parses the process arguments, runs the command and returns the exit status.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match execute(cli) {
        Ok(Output::Text(text)) => write_stdout(&text),
        Ok(Output::Stream(write)) => write_stream(write),
        Ok(Output::Verdict(text, passed)) => match write_stdout(&text) {
            status if status != ExitCode::SUCCESS => status,
            _ if passed => ExitCode::SUCCESS,
            _ => ExitCode::from(EXIT_CHECK_FAILED),
        },
        Err(error) => {
            eprintln!("bumpsim: {}", crate::report::printable(&error.to_string()));
            ExitCode::from(EXIT_BAD_INPUT)
        }
    }
}

/// `~/.config/bumpsim/vehicles` or the platform's equivalent.
pub fn default_vehicles_dir() -> Option<std::path::PathBuf> {
    dirs::config_dir().map(|dir| dir.join("bumpsim").join("vehicles"))
}

fn write_stdout(text: &str) -> ExitCode {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => output_failed(e),
    }
}

/// Runs a streamed command into stdout. A scenario that fails part-way is reported like bad
/// input (exit status 2), after the rows before it.
fn write_stream(write: StreamWriter) -> ExitCode {
    match write(&mut std::io::stdout().lock()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(StreamError::Simulation(error)) => {
            eprintln!("bumpsim: {error}");
            ExitCode::from(EXIT_BAD_INPUT)
        }
        Err(StreamError::Output(e)) => output_failed(e),
    }
}

fn output_failed(e: std::io::Error) -> ExitCode {
    // A reader that stopped early (`| head`) is not an error worth a message.
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return ExitCode::SUCCESS;
    }
    eprintln!("bumpsim: cannot write the output: {e}");
    ExitCode::from(EXIT_IO)
}

fn execute(cli: Cli) -> Result<Output> {
    match cli.command {
        None if std::io::stdout().is_terminal() && std::io::stdin().is_terminal() => {
            let options = crate::tui::app::Options {
                vehicles_dir: cli.vehicles_dir.or_else(default_vehicles_dir),
                ascii: cli.ascii,
                no_color: crate::tui::theme::Theme::no_color_requested(),
            };
            crate::tui::run(options).map_err(|e| Error::input("terminal", e.to_string()))?;
            Ok(Output::Text(String::new()))
        }
        // Not a terminal (a pipe, a script): the default scenario as text.
        None => {
            let args = RunArgs::parse_from_defaults();
            run(&args)
        }
        Some(Command::Run(args)) => run(&args),
        Some(Command::Compare(args)) => compare(&args),
        Some(Command::Sweep(args)) => sweep(&args),
        Some(Command::Sensitivity(args)) => sensitivity(&args),
        Some(Command::Validate(args)) => validate(&args),
        Some(Command::Bumps(args)) => Ok(Output::Text(match args.format {
            ListFormat::Json => report::json::to_text(&report::bumps::json()),
            ListFormat::Table => report::bumps::table(),
        })),
        Some(Command::Check(args)) => check(&args),
        Some(Command::Completions { shell }) => generated(Some(shell), None),
        Some(Command::Man { subcommand }) => generated(None, subcommand.as_deref()),
    }
}

/// `bumpsim completions SHELL` (with a shell) and `bumpsim man [SUBCOMMAND]` (without):
/// generated from the argument definitions above, so they list what the parser accepts.
fn generated(shell: Option<clap_complete::Shell>, subcommand: Option<&str>) -> Result<Output> {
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

impl RunArgs {
    /// The arguments of a plain `bumpsim run`: the default scenario.
    fn parse_from_defaults() -> RunArgs {
        #[derive(Parser)]
        struct Wrapper {
            #[command(flatten)]
            run: RunArgs,
        }
        Wrapper::parse_from(["bumpsim"]).run
    }
}

fn run(args: &RunArgs) -> Result<Output> {
    let scenario = args.scenario.scenario(&args.vehicle)?;
    let mut simulator = Simulator::new();
    let mut response = simulator.simulate(&scenario)?;
    // Safety and comfort from the acceleration as simulated (ISO 2631-1 weights it itself);
    // the low-pass, when asked for, then applies to the peaks only.
    let assessment = simulator.assess(&scenario.vehicle, &response);
    assessment.check_finite()?;
    if let Some(cutoff_hz) = args.scenario.lowpass_hz()? {
        response.apply_lowpass(cutoff_hz)?;
    }
    response.check_finite()?;
    Ok(Output::Text(match args.format {
        Format::Table => {
            let mut text = report::table::run(&scenario, &response);
            text.push_str(&report::safety::run_table(&response, &assessment));
            text
        }
        Format::Json => report::json::to_text(&with_preset(
            run_value(&scenario, &response, &assessment),
            &args.scenario,
        )),
        Format::Csv => report::csv::series(&response),
    }))
}

/// Adds `bump.preset`: the `--bump` name or file, `null` without one.
fn with_preset(mut value: serde_json::Value, args: &ScenarioArgs) -> serde_json::Value {
    if let Some(bump) = value.get_mut("bump").and_then(|b| b.as_object_mut()) {
        bump.insert("preset".into(), serde_json::json!(args.bump));
    }
    value
}

/// The JSON object of one run, with its safety and comfort.
fn run_value(
    scenario: &Scenario,
    response: &Response,
    assessment: &Assessment,
) -> serde_json::Value {
    let mut value = report::json::run_value(scenario, response);
    report::safety::extend_run_value(&mut value, response, assessment);
    value
}

fn compare(args: &CompareArgs) -> Result<Output> {
    let specs: Vec<&str> = args
        .vehicles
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
    let lowpass_hz = args.scenario.lowpass_hz()?;
    let scenarios = specs
        .iter()
        .map(|spec| args.scenario.scenario(spec))
        .collect::<Result<Vec<_>>>()?;
    let (mut units, mut samples) = (0.0, 0);
    for scenario in &scenarios {
        units += batch::work_units(scenario, lowpass_hz)?;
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
                let mut response = simulator.simulate(&scenario)?;
                let assessment = simulator.assess(&scenario.vehicle, &response);
                assessment.check_finite()?;
                if let Some(cutoff_hz) = lowpass_hz {
                    response.apply_lowpass(cutoff_hz)?;
                }
                response.check_finite()?;
                progress.inc(1);
                Ok((scenario, response, assessment))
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
            let array = assessed(results)
                .iter()
                .map(|(s, r, a)| with_preset(run_value(s, r, a), &args.scenario))
                .collect::<Vec<_>>();
            report::json::to_text(&serde_json::Value::Array(array))
        }
        Format::Csv => report::csv::peaks(&results),
    }))
}

/// `bumpsim sweep`.
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// A category (A, C, D, E) or a path to a vehicle .toml file.
    #[arg(long, value_name = "VEHICLE", conflicts_with = "vehicles")]
    pub vehicle: Option<String>,
    /// Several vehicles, comma-separated [default: D].
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub vehicles: Vec<String>,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Output: a readable table, a JSON object with one row per point, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// `bumpsim sensitivity`.
#[derive(Debug, Clone, Args)]
pub struct SensitivityArgs {
    /// A category (A, C, D, E) or a path to a vehicle .toml file.
    #[arg(long, value_name = "VEHICLE", default_value = "C")]
    pub vehicle: String,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Relative change of each input, as a percentage (10%) or a fraction (0.1); above 0, at most 90 %.
    #[arg(
        long,
        value_name = "STEP",
        default_value = "10%",
        allow_hyphen_values = true
    )]
    pub step: String,
    /// The peak whose influence orders the rows.
    #[arg(long, value_enum, default_value_t = PeakArg::VerticalAcceleration)]
    pub sort_by: PeakArg,
    /// Output: a readable table, a JSON object, or CSV (one row per input).
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

/// One of the four peaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PeakArg {
    /// max |vertical acceleration|.
    VerticalAcceleration,
    /// max |pitch|.
    Pitch,
    /// max front compression.
    FrontCompression,
    /// max rear compression.
    RearCompression,
}

impl PeakArg {
    fn signal(self) -> crate::model::halfcar::Signal {
        use crate::model::halfcar::Signal;
        match self {
            PeakArg::VerticalAcceleration => Signal::VerticalAcceleration,
            PeakArg::Pitch => Signal::Pitch,
            PeakArg::FrontCompression => Signal::FrontCompression,
            PeakArg::RearCompression => Signal::RearCompression,
        }
    }
}

/// Finds the one input given as `start:stop:step` and returns the arguments with that input
/// set to its start, the variable and its values.
fn split_range(args: &ScenarioArgs) -> Result<(ScenarioArgs, SweepVariable, Vec<f64>)> {
    let ranged: Vec<SweepVariable> = SweepVariable::ALL
        .into_iter()
        .filter(|v| range_text(args, *v).contains(':'))
        .collect();
    let variable = match ranged.as_slice() {
        [one] => *one,
        [] => {
            return Err(Error::input(
                "sweep",
                "give one of --speed, --height or --length as start:stop:step (e.g. --speed 10:100:5)",
            ));
        }
        _ => {
            return Err(Error::input(
                "sweep",
                "only one of --speed, --height and --length may be a range",
            ));
        }
    };
    let text = range_text(args, variable);
    let parts: Vec<&str> = text.split(':').collect();
    let [start, stop, step] = parts.as_slice() else {
        return Err(Error::input(
            variable.name(),
            format!("`{text}` is not start:stop:step (e.g. 10:100:5)"),
        ));
    };
    let parse = |part: &str| -> Result<f64> {
        match variable {
            SweepVariable::Speed => {
                units::parse_speed_mps("speed", part).map(crate::model::simulate::mps_to_kmh)
            }
            SweepVariable::Height => units::parse_length_m("height", part),
            SweepVariable::Length => units::parse_length_m("length", part),
        }
    };
    let range = SweepRange {
        start: parse(start)?,
        stop: parse(stop)?,
        step: parse(step)?,
    };
    let values = range.values(variable.name())?;
    let mut base = args.clone();
    let start_text = crate::report::trim_float(values[0]);
    match variable {
        SweepVariable::Speed => base.speed = start_text,
        SweepVariable::Height => base.height = Some(start_text),
        SweepVariable::Length => base.length = Some(start_text),
    }
    Ok((base, variable, values))
}

fn range_text(args: &ScenarioArgs, variable: SweepVariable) -> &str {
    match variable {
        SweepVariable::Speed => &args.speed,
        SweepVariable::Height => args.height.as_deref().unwrap_or_default(),
        SweepVariable::Length => args.length.as_deref().unwrap_or_default(),
    }
}

fn sweep(args: &SweepArgs) -> Result<Output> {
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
    let (base_args, variable, values) = split_range(&args.scenario)?;
    batch::check_sweep_size(specs.len(), variable, values.len())?;
    let bases = specs
        .iter()
        .map(|spec| base_args.scenario(spec))
        .collect::<Result<Vec<_>>>()?;
    let plan = batch::SweepPlan {
        bases,
        variable,
        values,
        lowpass_hz: args.scenario.lowpass_hz()?,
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
    let format = args.format;
    Ok(Output::Stream(Box::new(move |out| {
        write_sweep(&plan, format, out)
    })))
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
            .and_then(|()| Ok(out.write_all(lowpass_note(plan.lowpass_hz).as_bytes())?)),
        Format::Json => report::sweep::write_json(&mut out, variable, bases, rows, plan.lowpass_hz),
        Format::Csv => report::sweep::write_csv(&mut out, variable, bases, rows),
    };
    // The rows before a failure stand.
    let flushed = out.flush();
    written?;
    Ok(flushed?)
}

/// A step written as `10%` or `0.1`.
fn parse_step(text: &str) -> Result<f64> {
    let trimmed = text.trim();
    let value = match trimmed.strip_suffix('%') {
        Some(percent) => units::parse_number("step", percent)? / 100.0,
        None => units::parse_number("step", trimmed)?,
    };
    crate::model::sensitivity::check_step(value)
}

fn sensitivity(args: &SensitivityArgs) -> Result<Output> {
    use crate::model::sensitivity;
    let step = parse_step(&args.step)?;
    let scenario = args.scenario.scenario(&args.vehicle)?;
    let lowpass_hz = args.scenario.lowpass_hz()?;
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
    Ok(Output::Text(match args.format {
        Format::Table => {
            report::sweep::sensitivity_table(&scenario, &analysis, signal)
                + &lowpass_note(lowpass_hz)
        }
        Format::Json => {
            let mut value = report::sweep::sensitivity_json(&scenario, &analysis, signal);
            value["lowpass_hz"] = serde_json::json!(lowpass_hz);
            report::json::to_text(&value)
        }
        Format::Csv => report::sweep::sensitivity_csv(&analysis, signal),
    }))
}

fn validate(args: &ValidateArgs) -> Result<Output> {
    let table = presets::paper_table3()?;
    let mut vehicle = presets::resolve_vehicle(args.vehicle.as_deref().unwrap_or(&table.vehicle))?;
    apply_overrides(&mut vehicle, &args.model.overrides)?;
    let options = args.model.options()?;
    let report = validation::evaluate(&table.rows, &vehicle, &options, &mut Simulator::new())?;
    report.check_finite()?;
    Ok(Output::Text(match args.format {
        Format::Table => report::validation::table(&table, &report),
        Format::Json => report::json::to_text(&report::validation::json_value(&table, &report)),
        Format::Csv => report::validation::csv(&report),
    }))
}

/// `bumpsim check`.
#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    /// Bump length (chord) along the road; metres unless a unit is given (4, 400cm).
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub length: String,
    /// Bump height at the crest, 1 mm to 1 m and at most length/2; metres unless a unit is given (0.06, 6cm).
    #[arg(long, value_name = "HEIGHT", allow_hyphen_values = true)]
    pub height: String,
    /// The speed the bump is designed for, above 0 and at most 300 km/h; km/h unless a unit is given.
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true)]
    pub design_speed: String,
    /// The legal speed of the road, at least the design speed; default the design speed + 20 km/h.
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true)]
    pub legal_speed: Option<String>,
    /// Comma-separated categories or vehicle files.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "A,C,D,E"
    )]
    pub vehicles: Vec<String>,
    /// Discomfort limit on the peak vertical acceleration at the centre of gravity; m/s² unless g is given. Default 0.5g, the Belgian Road Research Centre's limit for road humps.
    #[arg(
        long,
        value_name = "ACCEL",
        default_value = "0.5g",
        allow_hyphen_values = true
    )]
    pub discomfort_limit: String,
    /// Spacing of the speeds checked for lift-off and stop strikes, from this value up to the legal speed; km/h unless a unit is given.
    #[arg(
        long,
        value_name = "SPEED",
        default_value = "1",
        allow_hyphen_values = true
    )]
    pub speed_step: String,
    /// Road input: the exact arc, or the paper's N-segment discretization.
    #[arg(long, value_enum, default_value_t = ProfileArg::Exact)]
    pub profile: ProfileArg,
    /// Segments per half of the bump for --profile paper (1 to 10000).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub points: Option<String>,
    /// Override one vehicle parameter for every vehicle (front.bump_travel_m=0.1); repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub overrides: Vec<String>,
    /// Tyre model: the paper's linear tyre, or one that cannot pull.
    #[arg(long, value_enum, default_value_t = ContactArg::Linear)]
    pub tyre_contact: ContactArg,
    /// Output: a readable report or one JSON document. Exit status 0 when every check passes, 1 when one fails.
    #[arg(long, value_enum, default_value_t = CheckFormat::Table)]
    pub format: CheckFormat,
}

/// Output formats of `bumpsim check`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CheckFormat {
    /// A readable report.
    Table,
    /// One JSON document.
    Json,
}

fn check(args: &CheckArgs) -> Result<Output> {
    let speed_kmh = |field: &str, text: &str| -> Result<f64> {
        Ok(crate::model::simulate::mps_to_kmh(units::parse_speed_mps(
            field, text,
        )?))
    };
    let design_speed_kmh = speed_kmh("design-speed", &args.design_speed)?;
    let mut criteria = DesignCriteria::new(design_speed_kmh);
    if let Some(text) = &args.legal_speed {
        criteria.legal_speed_kmh = speed_kmh("legal-speed", text)?;
    }
    criteria.speed_step_kmh = speed_kmh("speed-step", &args.speed_step)?;
    criteria.discomfort_limit_mps2 =
        units::parse_acceleration_mps2("discomfort-limit", &args.discomfort_limit)?;
    criteria.tyre_contact = args.tyre_contact.into();
    criteria.validate()?;
    // The bump, profile and vehicles go through the same parser and checks as `run`.
    let scenario_args = ScenarioArgs {
        bump: None,
        shape: None,
        length: Some(args.length.clone()),
        height: Some(args.height.clone()),
        ramp_length: None,
        plateau_length: None,
        ramp_shape: None,
        profile_file: None,
        enveloping: false,
        speed: args.design_speed.clone(),
        model: ModelArgs {
            profile: args.profile,
            points: args.points.clone(),
            time_step: None,
            overrides: args.overrides.clone(),
            lowpass: None,
        },
        tyre_contact: args.tyre_contact,
    };
    let specs: Vec<&str> = args
        .vehicles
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
    let scenarios = specs
        .iter()
        .map(|spec| scenario_args.scenario(spec))
        .collect::<Result<Vec<_>>>()?;
    let speeds = criteria.speeds_kmh();
    let mut units = 0.0;
    for scenario in &scenarios {
        let mut at = scenario.clone();
        for &kmh in &speeds {
            at.speed_mps = crate::model::simulate::kmh_to_mps(kmh);
            units += batch::work_units(&at, None)?;
        }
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
                design_check::check_vehicle_with_progress(
                    simulator,
                    &s.vehicle,
                    s.bump.clone(),
                    s.profile,
                    &criteria,
                    &|| progress.inc(1),
                )
            })
            .collect::<Vec<_>>()
    }
    .into_iter()
    .collect::<Result<Vec<_>>>()?;
    drop(progress);
    // No verdict from a number that is not one.
    crate::finite::ensure_finite("the design check", &checks)?;
    let passed = checks.iter().all(|c| c.passes());
    let (bump, profile) = (scenarios[0].bump.clone(), scenarios[0].profile);
    let text = match args.format {
        CheckFormat::Table => report::check::table(&bump, profile, &criteria, &checks),
        CheckFormat::Json => {
            report::json::to_text(&report::check::value(&bump, profile, &criteria, &checks))
        }
    };
    Ok(Output::Verdict(text, passed))
}
