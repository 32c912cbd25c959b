//! The command line: dispatch to the subcommands and their exit statuses. The arguments are
//! defined in `args`, each subcommand is a function in `commands`, and everything printed is
//! formatted by `crate::report`.

mod args;
mod commands;
mod design;
mod inputs;
mod map;

pub use args::*;
pub use inputs::{PlotArgs, ProfileCsvArgs, YesNo};

use std::io::{IsTerminal, Write};
use std::process::ExitCode;

use clap::Parser;

use crate::error::{Error, Result};
use crate::report::sweep::StreamError;
use commands::*;

/// Exit status for bad input (as clap uses for bad arguments).
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit status when the output cannot be written.
pub const EXIT_IO: u8 = 1;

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

/// The terminal UI's options: the command line over the configuration file over what the
/// terminal and the locale say.
fn tui_options(cli: Cli) -> Result<crate::tui::app::Options> {
    let vehicles_dir = cli.vehicles_dir.or_else(default_vehicles_dir);
    // A file named by --config or BUMPSIM_CONFIG must exist; the platform's need not.
    let (path, explicit) = match cli.config {
        Some(path) => (Some(path), true),
        None => (
            crate::config::default_path(),
            std::env::var_os(crate::config::CONFIG_ENV).is_some_and(|v| !v.is_empty()),
        ),
    };
    let settings = match path {
        Some(path) => crate::config::load(&path, explicit, vehicles_dir.as_deref())?,
        None => crate::config::Settings::default(),
    };
    let ascii = if cli.ascii {
        true
    } else if cli.unicode {
        false
    } else {
        settings
            .ascii
            .unwrap_or_else(crate::tui::theme::ascii_detected)
    };
    Ok(crate::tui::app::Options {
        vehicles_dir,
        ascii,
        no_color: crate::tui::theme::Theme::no_color_requested(),
        palette: settings.palette,
        mouse: cli.mouse || settings.mouse,
        state_dir: crate::tui::session::default_dir(),
        fresh: cli.fresh,
        export_dir: cli.export_dir.or_else(|| settings.export_dir.clone()),
        settings,
    })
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
    let context = Context {
        vehicles_dir: cli.vehicles_dir.clone().or_else(default_vehicles_dir),
    };
    match cli.command {
        None if std::io::stdout().is_terminal() && std::io::stdin().is_terminal() => {
            let options = tui_options(cli)?;
            crate::tui::run(options).map_err(|e| Error::input("terminal", e.to_string()))?;
            Ok(Output::Text(String::new()))
        }
        // Not a terminal (a pipe, a script): the default scenario as text.
        None => {
            let args = RunArgs::parse_from_defaults();
            run(&args, &context)
        }
        Some(Command::Run(args)) => run(&args, &context),
        Some(Command::Compare(args)) => compare(&args, &context),
        Some(Command::Sweep(args)) => sweep(&args, &context),
        Some(Command::Sensitivity(args)) => sensitivity(&args, &context),
        Some(Command::Validate(args)) => validate(&args, &context),
        Some(Command::Bumps(args)) => Ok(bumps(&args)),
        Some(Command::Check(args)) => check(&args, &context),
        Some(Command::Design(args)) => design::design(&args, &context),
        Some(Command::Map(args)) => map::map(&args, &context),
        Some(Command::Completions { shell }) => generated(Some(shell), None),
        Some(Command::Man { subcommand }) => generated(None, subcommand.as_deref()),
    }
}
