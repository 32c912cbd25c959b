//! The command line's arguments: their clap definitions, and their parsing into the model's
//! values (scenarios, profile modes, overrides, ranges).
//!
//! Values are taken as text and parsed by `crate::units`, so that the command line, the
//! terminal UI and vehicle files share one set of parsers and one style of error message.

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::bumps;
use crate::error::{Error, Result};
use crate::model::comfort::ComfortReaction;
use crate::model::contact::TyreContact;
use crate::model::road::{Bump, Lateral, ProfileMode, Side};
use crate::model::road::{InputKey, InputValue, RampShape, Shape};
use crate::model::scenario::Scenario;
use crate::model::studies::check::{DesignCriteria, SafetySpeed};
use crate::model::studies::sweep::{SweepRange, SweepVariable};
use crate::model::studies::validation::ModelOptions;
use crate::model::suspension::SuspensionModel;
use crate::model::vehicle::Vehicle;
use crate::presets;
use crate::units;

use super::inputs::{self, PlotArgs, ProfileCsvArgs};

const ABOUT: &str = "Predicts what a speed bump does to a vehicle: a circular bump from its length and height (or a parabolic, cosine, flat-top or measured one), a 4-degree-of-freedom half-car model (bounce, pitch, front and rear wheel), and the paper's vehicle categories A, C, D and E.";

const AFTER_HELP: &str = "\
Units: plain lengths are metres and plain speeds km/h; suffixes mm, cm, m, in, ft and km/h, m/s, mph are accepted (--height 3in, --length 12ft, --speed 20mph); a range takes one unit for all its parts (--speed 10:40:5mph).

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
  bumpsim check --bump es-crossing-30      the preset's design speed; crossing speeds to 0.1 km/h
  bumpsim validate --lowpass 20            the paper's Table 3, simulated peaks low-passed at 20 Hz
  bumpsim validate --cases mine.toml       measured cases of your own (docs/file-formats.md)
  bumpsim --vehicles-dir cars run --vehicle my-car   a vehicle saved from the terminal UI, by name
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
    /// Terminal UI: draw with plain ASCII [default: when the locale is not UTF-8 or TERM is
    /// linux, vt100, vt220 or dumb].
    #[arg(long, conflicts_with = "unicode")]
    pub ascii: bool,
    /// Terminal UI: draw with Unicode (braille curves, box lines) whatever the locale says.
    #[arg(long)]
    pub unicode: bool,
    /// Terminal UI: take mouse clicks and the wheel (hold Shift to select text in most
    /// terminals then).
    #[arg(long)]
    pub mouse: bool,
    /// Terminal UI: start from the defaults and the configuration, not the last session (which
    /// is still saved on quit).
    #[arg(long)]
    pub fresh: bool,
    /// Terminal UI: the configuration file [default: $BUMPSIM_CONFIG, else the platform's
    /// config directory, e.g. ~/.config/bumpsim/config.toml].
    #[arg(long, value_name = "FILE")]
    pub config: Option<std::path::PathBuf>,
    /// Terminal UI: where `b` saves the bump as a bump file and `o` exports the view [default: the configuration's
    /// export_dir, else the current directory].
    #[arg(long, value_name = "DIR")]
    pub export_dir: Option<std::path::PathBuf>,
    /// Directory of user vehicle files: the terminal UI lists them beside the categories and its
    /// vehicle form saves there; every command takes a vehicle of it by name (--vehicle
    /// my-car) [default: the platform's config directory, e.g. ~/.config/bumpsim/vehicles].
    #[arg(long, value_name = "DIR", global = true)]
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
    /// Design a bump for a target speed: search one or two dimensions of a bump family (given
    /// as min:max:step) for the designs that are comfortable at the design speed, unpleasant at
    /// the legal speed and safe, for every vehicle of a fleet (cars to calm, buses and
    /// emergency vehicles to let through); prints the recommendation and the feasible designs
    /// with their margins. Exit status 0 when a design is feasible, 1 when none is.
    Design(super::design::DesignArgs),
    /// A metric (peak acceleration, pitch, compressions, MTVV, ISO reaction, least tyre load,
    /// time off the road) over a grid of two inputs (--x and --y, e.g. speed=10:80:5 and
    /// height=3cm:12cm:1cm) for one vehicle, computed on every core: the design space whole.
    Map(super::map::MapArgs),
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

/// The suspension model on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SuspensionArg {
    /// The paper's linear spring and damper, without stops.
    Linear,
    /// The vehicle's non-linear suspension: elastic bump and rebound stops, asymmetric damper, tables.
    Nonlinear,
}

impl From<SuspensionArg> for SuspensionModel {
    fn from(arg: SuspensionArg) -> Self {
        match arg {
            SuspensionArg::Linear => SuspensionModel::Linear,
            SuspensionArg::Nonlinear => SuspensionModel::Nonlinear,
        }
    }
}

/// Applies `--suspension` to a vehicle (nothing when it is not given: the file decides).
pub fn apply_suspension(vehicle: &mut Vehicle, suspension: Option<SuspensionArg>) {
    if let Some(model) = suspension {
        vehicle.prefer_suspension(model.into());
    }
}

/// The bump and model options every command takes (`run`, `compare`, `sweep`, `sensitivity`,
/// `check`, `validate`): one definition, flattened into each, so that a flag means the same
/// everywhere. [`BumpArgs::scenario`] turns them into the model's [`Scenario`].
#[derive(Debug, Clone, Args)]
pub struct BumpArgs {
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
    /// CSV file of x,height pairs in metres (x increasing, first and last height 0) for --shape profile; `,`, `;` or tab separated, decimal commas, a header line, extra columns and a unit in the column names are read (see the --profile-* options).
    #[arg(long, value_name = "FILE")]
    pub profile_file: Option<std::path::PathBuf>,
    /// How to read --profile-file.
    #[command(flatten)]
    pub csv: ProfileCsvArgs,
    /// See the road through the tyre: a rigid circle of the vehicle's tyre_radius_m (default 0.30 m) rolling over the bump, instead of the paper's point contact.
    #[arg(long)]
    pub enveloping: bool,
    /// Road input, time step, parameter overrides and low-pass.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Tyre model: the paper's linear tyre, or one that cannot pull (the wheel flies and lands).
    #[arg(long, value_enum, default_value_t = ContactArg::Linear)]
    pub tyre_contact: ContactArg,
}

/// A bump as the command line gave it: the bump, and the preset it came from (`--bump`).
#[derive(Debug, Clone, PartialEq)]
pub struct GivenBump {
    /// The bump.
    pub bump: Bump,
    /// The preset or bump file named by `--bump`, with its design speed.
    pub preset: Option<bumps::BumpPreset>,
}

/// The bump, model and speed options of the commands that simulate at one speed (`run`,
/// `compare`, `sweep`, `sensitivity`).
#[derive(Debug, Clone, Args)]
pub struct ScenarioArgs {
    /// The bump and model options.
    #[command(flatten)]
    pub road: BumpArgs,
    /// Vehicle speed, above 0 and at most 300 km/h; km/h unless a unit is given (50, 13.9m/s, 30mph).
    #[arg(
        long,
        value_name = "SPEED",
        default_value = "50",
        allow_hyphen_values = true
    )]
    pub speed: String,
}

impl ScenarioArgs {
    /// The scenario for one vehicle at `--speed`; every value is parsed and checked.
    pub fn scenario(&self, vehicle: Vehicle) -> Result<Scenario> {
        if self.speed.contains(':') {
            return Err(range_refused("speed", &self.speed));
        }
        let speed_mps = inputs::speed_mps("speed", &self.speed)?;
        self.road.scenario(vehicle, speed_mps)
    }

    /// The scenario for one vehicle over the bump's profile along the road, and how the bump
    /// extends across it (the full vehicle's inputs); every value is parsed and checked.
    pub fn full_scenario(&self, vehicle: Vehicle) -> Result<(Scenario, Lateral)> {
        if self.speed.contains(':') {
            return Err(range_refused("speed", &self.speed));
        }
        let speed_mps = inputs::speed_mps("speed", &self.speed)?;
        let (bump, lateral) = self.road.bump_and_lateral()?;
        Ok((self.road.scenario_over(vehicle, bump, speed_mps)?, lateral))
    }
}

fn range_refused(field: &str, text: &str) -> Error {
    Error::input(
        field,
        format!("`{text}` is a range; ranges (start:stop:step) are for `bumpsim sweep`"),
    )
}

/// Where the command line finds vehicles: the categories, vehicle files by path, and the
/// vehicles saved in the vehicles directory (`--vehicles-dir`, by default the one the terminal
/// UI saves to), by name.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Context {
    /// The vehicles directory searched for a name that is neither a category nor a file.
    pub vehicles_dir: Option<std::path::PathBuf>,
}

impl Context {
    /// A category, a vehicle file, or a vehicle of the vehicles directory by name.
    pub fn vehicle(&self, spec: &str) -> Result<Vehicle> {
        presets::resolve_vehicle_in(spec, self.vehicles_dir.as_deref())
    }
}

/// The model options every command takes, part of [`BumpArgs`].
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
    /// Suspension model: the paper's linear spring and damper without stops, or the vehicle's non-linear suspension (elastic bump and rebound stops, asymmetric damper, tables; defaults where its file has no `[suspension]` section). Default: what the vehicle file asks for, linear for the built-in vehicles.
    #[arg(long, value_enum, value_name = "MODEL")]
    pub suspension: Option<SuspensionArg>,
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
            ..ModelOptions::default()
        })
    }
}

/// `bumpsim validate`.
#[derive(Debug, Clone, Args)]
pub struct ValidateArgs {
    /// A category (A, C, D, E), a path to a vehicle .toml file or a saved vehicle's name [default: the table's vehicle, D for the paper's].
    #[arg(long, value_name = "VEHICLE")]
    pub vehicle: Option<String>,
    /// Your own measured cases: a TOML file in the schema of presets/validation/paper-table3.toml (see docs/file-formats.md) [default: the paper's Table 3].
    #[arg(long, value_name = "FILE")]
    pub cases: Option<std::path::PathBuf>,
    /// The model options, for every case; each case gives its own bump and speed, so the bump flags (--bump, --shape, --length, …) are refused here.
    #[command(flatten)]
    pub road: BumpArgs,
    /// Output: a readable table with the summary, a JSON report, or one CSV row per case.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub export: PlotArgs,
}

/// `bumpsim run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// A category (A, C, D, E), a path to a vehicle .toml file, or the name of a vehicle in --vehicles-dir.
    #[arg(long, value_name = "VEHICLE", default_value = "C")]
    pub vehicle: String,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The vehicle model and, for the full vehicle, the bump's width and the crossing.
    #[command(flatten)]
    pub layout: LayoutArgs,
    /// Output: a readable table, a JSON report, or the time series as CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub export: PlotArgs,
}

/// The vehicle model on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// The paper's 4-DOF half-car (the default): one wheel per axle, full-width bumps only.
    Half,
    /// The 7-DOF full vehicle: roll and four wheels, each reading the bump along its own track.
    Full,
}

/// A side of the road on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SideArg {
    /// Left of the bump's centre line.
    Left,
    /// Right of the bump's centre line.
    Right,
}

/// `--model` and the full vehicle's options (`run`, `compare`, `sweep`, `sensitivity`, `check`).
#[derive(Debug, Clone, Args)]
pub struct LayoutArgs {
    /// Vehicle model: the paper's half-car, or the full vehicle (bounce, pitch, roll, four wheels).
    #[arg(long = "model", value_enum, default_value_t = ModelArg::Half)]
    pub vehicle_model: ModelArg,
    /// Full vehicle: its centre line's lateral offset from the bump's, left positive, -10 m to 10 m; metres unless a unit is given; default 0.
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub offset: Option<String>,
    /// Full vehicle: make the bump a speed cushion with a plateau this wide across the road, 0.1 m to 10 m (the on/off ramps are the flat-top's ramps).
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub cushion_width: Option<String>,
    /// Full vehicle: the cushion's side ramps, as 1:N or N (run per rise), 1:1 to 1:100; default 1:4.
    #[arg(long, value_name = "1:N", allow_hyphen_values = true)]
    pub side_ramp: Option<String>,
    /// Full vehicle: the bump covers only this side of its centre line.
    #[arg(long, value_enum, value_name = "SIDE")]
    pub one_sided: Option<SideArg>,
}

impl LayoutArgs {
    /// True with `--model full`.
    pub fn is_full(&self) -> bool {
        self.vehicle_model == ModelArg::Full
    }

    /// The bump across the road from the options, or `preset` (from `--bump`) when none is
    /// given; options that need the full vehicle are refused with the half-car.
    pub fn lateral(&self, preset: Lateral) -> Result<Lateral> {
        let given = [
            ("--offset", self.offset.is_some()),
            ("--cushion-width", self.cushion_width.is_some()),
            ("--side-ramp", self.side_ramp.is_some()),
            ("--one-sided", self.one_sided.is_some()),
        ];
        if !self.is_full() {
            if let Some((flag, _)) = given.iter().find(|(_, g)| *g) {
                return Err(Error::input(
                    "model",
                    format!("{flag} needs the full vehicle: add --model full"),
                ));
            }
            return Ok(Lateral::FullWidth);
        }
        let lateral = match (&self.cushion_width, self.one_sided) {
            (Some(_), Some(_)) => {
                return Err(Error::input(
                    "one-sided",
                    "a bump is a cushion (--cushion-width) or one-sided (--one-sided), not both",
                ));
            }
            (Some(width), None) => {
                let plateau_width_m = units::parse_length_m("cushion width", width)?;
                let side_ramp_ratio = match &self.side_ramp {
                    Some(text) => parse_gradient("side ramp", text)?,
                    None => 4.0,
                };
                Lateral::Cushion {
                    plateau_width_m,
                    side_ramp_ratio,
                }
            }
            (None, Some(side)) => {
                if self.side_ramp.is_some() {
                    return Err(Error::input(
                        "side ramp",
                        "--side-ramp belongs to a cushion (--cushion-width)",
                    ));
                }
                Lateral::OneSided {
                    side: match side {
                        SideArg::Left => Side::Left,
                        SideArg::Right => Side::Right,
                    },
                }
            }
            (None, None) => {
                if self.side_ramp.is_some() {
                    return Err(Error::input(
                        "side ramp",
                        "--side-ramp belongs to a cushion: give --cushion-width too",
                    ));
                }
                preset
            }
        };
        lateral.validate()?;
        Ok(lateral)
    }

    /// The lateral offset (m), 0 when not given.
    pub fn offset_m(&self) -> Result<f64> {
        match &self.offset {
            Some(text) => {
                let offset = units::parse_length_m("offset", text)?;
                crate::model::fullcar::check_offset(offset)?;
                Ok(offset)
            }
            None => Ok(0.0),
        }
    }
}

/// A gradient typed as `1:N` or `N` (horizontal run per unit rise).
pub(crate) fn parse_gradient(field: &str, text: &str) -> Result<f64> {
    let run = match text.trim().split_once(':') {
        Some((rise, run)) if rise.trim() == "1" => run.trim(),
        Some(_) => {
            return Err(Error::input(
                field,
                format!("`{text}` is not a gradient; write it as 1:N, e.g. 1:4"),
            ));
        }
        None => text.trim(),
    };
    run.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| {
            Error::input(
                field,
                format!("`{text}` is not a gradient; write it as 1:N, e.g. 1:4"),
            )
        })
}

/// `bumpsim compare`.
#[derive(Debug, Clone, Args)]
pub struct CompareArgs {
    /// Comma-separated categories, vehicle files or names of vehicles in --vehicles-dir.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "A,C,D,E"
    )]
    pub vehicles: Vec<String>,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The vehicle model and, for the full vehicle, the bump's width and the crossing.
    #[command(flatten)]
    pub layout: LayoutArgs,
    /// Output: the Table 2 layout, a JSON array of run reports, or one CSV row per vehicle.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub export: PlotArgs,
    /// Also write the time series of every vehicle side by side to FILE as CSV: t_s, then per vehicle its four signals, tyre loads, body and wheel displacements and the road under each wheel (columns in docs/machine-interface.md); an existing file is replaced.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<std::path::PathBuf>,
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

impl BumpArgs {
    /// The profile mode from `--profile` and `--points`.
    pub fn profile_mode(&self) -> Result<ProfileMode> {
        profile_mode(self.model.profile, self.model.points.as_deref())
    }

    /// The low-pass cutoff from `--lowpass` (Hz), checked to be finite and above 0; the upper
    /// limit, the Nyquist frequency, depends on the time step and is checked when applied.
    pub fn lowpass_hz(&self) -> Result<Option<f64>> {
        parse_lowpass(self.model.lowpass.as_deref())
    }

    /// The flags that set the bump's geometry (`--bump`, `--shape` and its inputs), as given.
    pub fn geometry_flags(&self) -> Vec<&'static str> {
        let mut flags = Vec::new();
        if self.bump.is_some() {
            flags.push("--bump");
        }
        if self.shape.is_some() {
            flags.push("--shape");
        }
        for (key, given) in self.given_inputs() {
            if given {
                flags.push(flag(key));
            }
        }
        flags
    }

    fn given_inputs(&self) -> [(InputKey, bool); 6] {
        [
            (InputKey::LengthM, self.length.is_some()),
            (InputKey::HeightM, self.height.is_some()),
            (InputKey::RampLengthM, self.ramp_length.is_some()),
            (InputKey::PlateauLengthM, self.plateau_length.is_some()),
            (InputKey::RampShape, self.ramp_shape.is_some()),
            (InputKey::File, self.profile_file.is_some()),
        ]
    }

    /// The bump from `--bump`, or from `--shape` and its inputs; every value is parsed and
    /// checked.
    /// The half-car needs a full-width bump: a cushion or one-sided preset is refused.
    pub fn bump(&self) -> Result<Bump> {
        let given = self.given_bump()?;
        if let Some(preset) = &given.preset {
            preset.full_width_bump()?;
        }
        Ok(given.bump)
    }

    /// The bump's profile along the road and how it extends across it: a preset's own
    /// layout (a cushion, a one-sided bump), else the full width. For the full vehicle.
    pub fn bump_and_lateral(&self) -> Result<(Bump, Lateral)> {
        let given = self.given_bump()?;
        let lateral = given
            .preset
            .as_ref()
            .map_or(Lateral::FullWidth, |p| p.lateral);
        Ok((given.bump, lateral))
    }

    /// The model options of a validation (every option but the bump's geometry).
    pub fn validation_options(&self) -> Result<ModelOptions> {
        let mut options = self.model.options()?;
        options.enveloping = self.enveloping;
        options.tyre_contact = self.tyre_contact.into();
        Ok(options)
    }

    /// The bump with the preset it came from (for its design speed and name).
    pub fn given_bump(&self) -> Result<GivenBump> {
        for (field, text) in [("length", &self.length), ("height", &self.height)] {
            if let Some(text) = text
                && text.contains(':')
            {
                return Err(range_refused(field, text));
            }
        }
        let given = self.given_inputs();
        if let Some(spec) = &self.bump {
            let shape_given = self.shape.is_some().then_some("--shape");
            let input_given = given
                .iter()
                .find(|(_, given)| *given)
                .map(|&(key, _)| flag(key));
            if let Some(flag) = shape_given.or(input_given).or(self.csv.first_given()) {
                return Err(Error::input(
                    "bump",
                    format!("--bump sets the whole bump; drop {flag} (or drop --bump)"),
                ));
            }
            let preset = bumps::resolve_bump(spec)?;
            return Ok(GivenBump {
                bump: preset.bump.clone(),
                preset: Some(preset),
            });
        }
        let shape: Shape = match (self.shape, &self.profile_file) {
            (Some(shape), _) => shape.into(),
            (None, Some(_)) => Shape::Profile,
            (None, None) => Shape::Circular,
        };
        // Flags that do not belong to the shape are an error rather than silently ignored.
        for &(key, given) in &given {
            if given && shape.input(key).is_none() {
                let flags: Vec<&str> = shape.inputs().iter().map(|i| flag(i.key)).collect();
                let flag = flag(key);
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
        let plain = |bump| GivenBump { bump, preset: None };
        if let Some(flag) = self.csv.first_given()
            && shape != Shape::Profile
        {
            return Err(Error::input(
                flag.trim_start_matches('-').replace('-', " "),
                format!("{flag} applies to --profile-file only"),
            ));
        }
        if shape == Shape::Profile {
            let path = self.profile_file.as_deref().ok_or_else(|| {
                Error::input(
                    "profile file",
                    "--shape profile needs --profile-file FILE (a CSV of x,height pairs in metres)",
                )
            })?;
            let read = bumps::load_profile_csv_with(path, &self.csv.options()?)?;
            return Ok(plain(Bump::profile_table(read.table)));
        }
        let mut values: Vec<(InputKey, InputValue)> = Vec::new();
        for (key, text) in [
            (InputKey::LengthM, &self.length),
            (InputKey::HeightM, &self.height),
            (InputKey::RampLengthM, &self.ramp_length),
            (InputKey::PlateauLengthM, &self.plateau_length),
        ] {
            if let Some(text) = text {
                let field = shape.input(key).map_or(key.as_str(), |input| input.field);
                values.push((
                    key,
                    InputValue::Length(inputs::shape_length(shape, key, field, text)?),
                ));
            }
        }
        if let Some(ramp) = self.ramp_shape {
            values.push((
                InputKey::RampShape,
                InputValue::Choice(RampShape::from(ramp).name()),
            ));
        }
        Bump::from_inputs(shape, &values).map(plain)
    }

    /// What the profile reader assumed to read `--profile-file`, one sentence each, prefixed
    /// with the file's name (empty without a profile file, or for a plain one).
    pub fn profile_notes(&self) -> Vec<String> {
        let (None, Some(path)) = (&self.bump, &self.profile_file) else {
            return Vec::new();
        };
        let Ok(options) = self.csv.options() else {
            return Vec::new();
        };
        match bumps::load_profile_csv_with(path, &options) {
            Ok(read) => read
                .assumed
                .iter()
                .map(|a| format!("{}: read with {a}", path.display()))
                .collect(),
            Err(_) => Vec::new(),
        }
    }

    /// The scenario of `vehicle` (the `--set` overrides applied to it) over the bump at
    /// `speed_mps`, with every model option; every value is parsed and checked. Every command
    /// builds its scenarios here.
    pub fn scenario(&self, vehicle: Vehicle, speed_mps: f64) -> Result<Scenario> {
        self.scenario_over(vehicle, self.bump()?, speed_mps)
    }

    /// [`BumpArgs::scenario`] over a bump already read (`bump()`), so that a file is read once
    /// for many vehicles.
    pub fn scenario_over(
        &self,
        mut vehicle: Vehicle,
        bump: Bump,
        speed_mps: f64,
    ) -> Result<Scenario> {
        apply_overrides(&mut vehicle, &self.model.overrides)?;
        apply_suspension(&mut vehicle, self.model.suspension);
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

/// The command-line flag of each shape input. The model names its inputs in its own words
/// ([`InputKey`], and the field names in messages); these are the command line's.
pub fn flag(key: InputKey) -> &'static str {
    match key {
        InputKey::LengthM => "--length",
        InputKey::HeightM => "--height",
        InputKey::RampLengthM => "--ramp-length",
        InputKey::PlateauLengthM => "--plateau-length",
        InputKey::RampShape => "--ramp-shape",
        InputKey::File => "--profile-file",
    }
}

/// The options of `bumpsim check`, by the name the model gives each design criterion.
pub(crate) const CRITERIA_OPTIONS: [(&str, &str); 4] = [
    ("design speed", "design-speed"),
    ("legal speed", "legal-speed"),
    ("speed step", "speed-step"),
    ("discomfort limit", "discomfort-limit"),
];

/// An input error of the model, named as the command line's option `option` instead: the model
/// names its inputs in its own words (`vehicle parameter`, `design speed`).
pub(crate) fn as_option(error: Error, option: &str) -> Error {
    match error {
        Error::Input { message, .. } => Error::input(option, message),
        other => other,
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
                None => ProfileMode::DEFAULT_POINTS,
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
        Vehicle::parameter(key).map_err(|e| as_option(e, "--set"))?;
        let value = units::parse_number(key, value)?;
        vehicle.set(key, value)?;
    }
    Ok(())
}

impl RunArgs {
    /// The arguments of a plain `bumpsim run`: the default scenario.
    pub(crate) fn parse_from_defaults() -> RunArgs {
        #[derive(Parser)]
        struct Wrapper {
            #[command(flatten)]
            run: RunArgs,
        }
        Wrapper::parse_from(["bumpsim"]).run
    }
}

/// `bumpsim sweep`.
#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// A category (A, C, D, E), a path to a vehicle .toml file, or the name of a vehicle in --vehicles-dir.
    #[arg(long, value_name = "VEHICLE", conflicts_with = "vehicles")]
    pub vehicle: Option<String>,
    /// Several vehicles, comma-separated [default: D].
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub vehicles: Vec<String>,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The vehicle model and, for the full vehicle, the bump's width and the crossing.
    #[command(flatten)]
    pub layout: LayoutArgs,
    /// Output: a readable table, a JSON object with one row per point, or CSV.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    #[command(flatten)]
    pub export: PlotArgs,
}

/// `bumpsim sensitivity`.
#[derive(Debug, Clone, Args)]
pub struct SensitivityArgs {
    /// A category (A, C, D, E), a path to a vehicle .toml file, or the name of a vehicle in --vehicles-dir.
    #[arg(long, value_name = "VEHICLE", default_value = "C")]
    pub vehicle: String,
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The vehicle model and, for the full vehicle, the bump's width and the crossing.
    #[command(flatten)]
    pub layout: LayoutArgs,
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
    #[command(flatten)]
    pub export: PlotArgs,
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
    pub(crate) fn signal(self) -> crate::model::halfcar::Signal {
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
pub(crate) fn split_range(args: &ScenarioArgs) -> Result<(ScenarioArgs, SweepVariable, Vec<f64>)> {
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
    let parts = inputs::range_parts(variable.name(), text)?;
    let parts: Vec<&str> = parts.iter().map(String::as_str).collect();
    let [start, stop, step] = parts.as_slice() else {
        return Err(Error::input(
            variable.name(),
            format!("`{text}` is not start:stop:step (e.g. 10:100:5)"),
        ));
    };
    let parse = |part: &str| -> Result<f64> {
        match variable {
            SweepVariable::Speed => {
                units::parse_speed_mps("speed", part).map(crate::model::scenario::mps_to_kmh)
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
        SweepVariable::Height => base.road.height = Some(start_text),
        SweepVariable::Length => base.road.length = Some(start_text),
    }
    Ok((base, variable, values))
}

fn range_text(args: &ScenarioArgs, variable: SweepVariable) -> &str {
    match variable {
        SweepVariable::Speed => &args.speed,
        SweepVariable::Height => args.road.height.as_deref().unwrap_or_default(),
        SweepVariable::Length => args.road.length.as_deref().unwrap_or_default(),
    }
}

/// A step written as `10%` or `0.1`.
pub(crate) fn parse_step(text: &str) -> Result<f64> {
    let trimmed = text.trim();
    let value = match trimmed.strip_suffix('%') {
        Some(percent) => units::parse_number("step", percent)? / 100.0,
        None => units::parse_number("step", trimmed)?,
    };
    crate::model::studies::sensitivity::check_step(value)
}

/// `bumpsim check`.
#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    /// The bump and model options, as for `run`.
    #[command(flatten)]
    pub road: BumpArgs,
    /// The vehicle model and, for the full vehicle, the bump's width and the crossing.
    #[command(flatten)]
    pub layout: LayoutArgs,
    /// What safe, comfortable and effective mean: the options `design` takes too.
    #[command(flatten)]
    pub criteria: CriteriaArgs,
    /// Comma-separated categories, vehicle files or saved vehicles' names.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "A,C,D,E"
    )]
    pub vehicles: Vec<String>,
    /// Output: a readable report or one JSON document. Exit status 0 when every check passes, 1 when one fails.
    #[arg(long, value_enum, default_value_t = CheckFormat::Table)]
    pub format: CheckFormat,
    #[command(flatten)]
    pub export: PlotArgs,
}

/// The criteria of a bump's verdict, shared by `check` and `design` so that both read them
/// alike: the design and legal speeds, the discomfort limit, how the legal speed must punish,
/// up to which speed safety is demanded, and the spacing of the speeds checked.
///
/// Where the two commands' defaults differ (`--legal-reaction`, `--safe-up-to`), the option has
/// no clap default and each command supplies its own through [`CriteriaDefaults`]: `check`
/// verifies a bump against the BRRC's reading (safe up to the legal speed, punished by the peak),
/// `design` searches for one that calms without harming (safe up to each vehicle's comfort speed,
/// punished by an ISO 2631-1 reaction).
#[derive(Debug, Clone, Args)]
pub struct CriteriaArgs {
    /// The speed the bump is designed for, above 0 and at most 300 km/h; km/h unless a unit is given [check's default: the --bump preset's design speed, when it has one].
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true)]
    pub design_speed: Option<String>,
    /// The legal speed of the road, at least the design speed; default the design speed + 20 km/h.
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true)]
    pub legal_speed: Option<String>,
    /// Discomfort limit on the peak vertical acceleration at the centre of gravity; m/s² unless g is given. Default 0.5g, the Belgian Road Research Centre's limit for road humps.
    #[arg(
        long,
        value_name = "ACCEL",
        default_value = "0.5g",
        allow_hyphen_values = true
    )]
    pub discomfort_limit: String,
    /// How the legal speed must punish: an ISO 2631-1 reaction the MTVV must reach (uncomfortable, very-uncomfortable, ...) or `peak` for the peak beyond the discomfort limit [default: peak for check, uncomfortable for design].
    #[arg(long, value_name = "REACTION|peak")]
    pub legal_reaction: Option<String>,
    /// Up to which speed no wheel may leave the road and no stop be struck: each vehicle's comfort speed, or the legal speed [default: legal for check, design for design].
    #[arg(long, value_enum)]
    pub safe_up_to: Option<SafeUpTo>,
    /// Spacing of the speeds checked for lift-off and stop strikes, from this value up to the legal speed; km/h unless a unit is given. `check` bisects its crossing speeds from these to 0.1 km/h.
    #[arg(
        long,
        value_name = "SPEED",
        default_value = "1",
        allow_hyphen_values = true
    )]
    pub speed_step: String,
}

/// `--safe-up-to`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SafeUpTo {
    /// Each vehicle's comfort speed (the design speed for the calmed vehicles).
    Design,
    /// The legal speed.
    Legal,
}

/// A command's defaults for the [`CriteriaArgs`] without a clap default.
#[derive(Debug, Clone, Copy)]
pub struct CriteriaDefaults {
    /// `--legal-reaction` when not given (`None`: the peak).
    pub legal_reaction: Option<ComfortReaction>,
    /// `--safe-up-to` when not given.
    pub safety_speed: SafetySpeed,
}

impl CriteriaDefaults {
    /// `check`'s: safe up to the legal speed, punished by the peak beyond the discomfort limit.
    pub const CHECK: CriteriaDefaults = CriteriaDefaults {
        legal_reaction: None,
        safety_speed: SafetySpeed::Legal,
    };
    /// `design`'s: safe up to each vehicle's comfort speed, punished by an uncomfortable ride.
    pub const DESIGN: CriteriaDefaults = CriteriaDefaults {
        legal_reaction: Some(crate::model::studies::design::DEFAULT_LEGAL_REACTION),
        safety_speed: SafetySpeed::Design,
    };
}

impl CriteriaArgs {
    /// The criteria for `design_speed_kmh` (the `--design-speed` given, or the one a command
    /// found elsewhere), every option parsed in the unit typed and checked; an error names the
    /// option (`--legal-speed`), not the model's word for it.
    pub fn criteria(
        &self,
        design_speed_kmh: f64,
        defaults: CriteriaDefaults,
        lowpass_hz: Option<f64>,
        tyre_contact: TyreContact,
    ) -> Result<DesignCriteria> {
        let mut criteria = DesignCriteria::new(design_speed_kmh);
        if let Some(text) = &self.legal_speed {
            criteria.legal_speed_kmh = speed_kmh("legal-speed", text)?;
        }
        criteria.speed_step_kmh = speed_kmh("speed-step", &self.speed_step)?;
        criteria.discomfort_limit_mps2 =
            units::parse_acceleration_mps2("discomfort-limit", &self.discomfort_limit)?;
        criteria.legal_reaction = match &self.legal_reaction {
            Some(text) => super::design::parse_reaction("legal-reaction", text)?,
            None => defaults.legal_reaction,
        };
        criteria.safety_speed = match self.safe_up_to {
            Some(SafeUpTo::Design) => SafetySpeed::Design,
            Some(SafeUpTo::Legal) => SafetySpeed::Legal,
            None => defaults.safety_speed,
        };
        criteria.lowpass_hz = lowpass_hz;
        criteria.tyre_contact = tyre_contact;
        criteria.validate().map_err(|e| match &e {
            Error::Input { field, .. } => {
                match CRITERIA_OPTIONS.iter().find(|(name, _)| name == field) {
                    Some((_, option)) => as_option(e, option),
                    None => e,
                }
            }
            _ => e,
        })?;
        Ok(criteria)
    }
}

/// A speed option in km/h, read in the unit typed (bounds said in that unit) and tidied so that
/// `30` reads back as 30, not 30.000000000000004.
pub(crate) fn speed_kmh(field: &str, text: &str) -> Result<f64> {
    Ok(crate::model::scenario::tidy(
        crate::model::scenario::mps_to_kmh(super::inputs::speed_mps(field, text)?),
    ))
}

/// Output formats of `bumpsim check`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CheckFormat {
    /// A readable report.
    Table,
    /// One JSON document.
    Json,
}
