//! `bumpsim map`: a metric over a 2-D grid of two inputs, for one vehicle.

use clap::{Args, ValueEnum};

use super::args::{Context, ScenarioArgs};
use super::commands::Output;
use crate::batch;
use crate::error::{Error, Result};
use crate::model::road::inputs::InputKey;
use crate::model::scenario::mps_to_kmh;
use crate::model::studies::map::{self, MapAxis, MapInput, MapMetric};
use crate::model::studies::sweep::SweepRange;
use crate::progress::Progress;
use crate::units;

/// `bumpsim map`.
#[derive(Debug, Clone, Args)]
pub struct MapArgs {
    /// A category (A, C, D, E), a path to a vehicle .toml file, or the name of a vehicle in --vehicles-dir.
    #[arg(long, value_name = "VEHICLE", default_value = "C")]
    pub vehicle: String,
    /// The horizontal axis: INPUT=MIN:MAX:STEP, INPUT one of speed, length, height, ramp-length, plateau-length (speed=10:80:5, height=3cm:12cm:1cm).
    #[arg(long, value_name = "INPUT=MIN:MAX:STEP")]
    pub x: String,
    /// The vertical axis, as --x.
    #[arg(long, value_name = "INPUT=MIN:MAX:STEP")]
    pub y: String,
    /// The metric the table shows: acceleration, pitch, front-compression, rear-compression, mtvv, band, min-load-ratio, airborne (JSON and CSV hold them all).
    #[arg(long, value_name = "METRIC", default_value = "acceleration")]
    pub metric: String,
    /// The bump (the axes' inputs replace its dimensions), speed (unless an axis is the speed) and model.
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// The peak vertical acceleration above which a cell is not comfortable, for the outline of --plot; m/s² unless g is given.
    #[arg(
        long,
        value_name = "ACCEL",
        default_value = "0.5g",
        allow_hyphen_values = true
    )]
    pub discomfort_limit: String,
    /// Also write the map to FILE as an SVG heat map of --metric, the unsafe cells crossed and the comfortable and safe region outlined; an existing file is replaced.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<std::path::PathBuf>,
    /// Output: the metric as a grid (unsafe cells marked !), one JSON document, or CSV with one row per cell and every metric.
    #[arg(long, value_enum, default_value_t = MapFormat::Table)]
    pub format: MapFormat,
}

/// Output formats of `bumpsim map`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MapFormat {
    /// The metric as a grid.
    Table,
    /// One JSON document.
    Json,
    /// One row per cell.
    Csv,
}

fn parse_input(flag: &str, name: &str) -> Result<MapInput> {
    Ok(match name.trim() {
        "speed" => MapInput::Speed,
        "length" => MapInput::Bump(InputKey::LengthM),
        "height" => MapInput::Bump(InputKey::HeightM),
        "ramp-length" => MapInput::Bump(InputKey::RampLengthM),
        "plateau-length" => MapInput::Bump(InputKey::PlateauLengthM),
        other => {
            return Err(Error::input(
                flag,
                format!(
                    "`{other}` is not an input; one of speed, length, height, ramp-length, plateau-length"
                ),
            ));
        }
    })
}

/// An axis written `INPUT=MIN:MAX:STEP`.
pub fn parse_axis(flag: &str, text: &str) -> Result<MapAxis> {
    let Some((name, range)) = text.split_once('=') else {
        return Err(Error::input(
            flag,
            format!("`{text}` is not INPUT=MIN:MAX:STEP (e.g. speed=10:80:5)"),
        ));
    };
    let input = parse_input(flag, name)?;
    let parts: Vec<&str> = range.split(':').collect();
    let [start, stop, step] = parts.as_slice() else {
        return Err(Error::input(
            flag,
            format!("`{range}` is not MIN:MAX:STEP (e.g. 10:80:5)"),
        ));
    };
    let parse = |part: &str| -> Result<f64> {
        match input {
            MapInput::Speed => Ok(mps_to_kmh(units::parse_speed_mps(flag, part)?)),
            MapInput::Bump(_) => units::parse_length_m(flag, part),
        }
    };
    let range = SweepRange {
        start: parse(start)?,
        stop: parse(stop)?,
        step: parse(step)?,
    };
    Ok(MapAxis {
        input,
        values: range.values(flag)?,
    })
}

/// Runs `bumpsim map`.
pub(super) fn map(args: &MapArgs, context: &Context) -> Result<Output> {
    let x = parse_axis("x", &args.x)?;
    let y = parse_axis("y", &args.y)?;
    let metric = MapMetric::from_name(&args.metric)?;
    map::check_axes(&x, &y)?;
    let base = args.scenario.scenario(context.vehicle(&args.vehicle)?)?;
    let lowpass_hz = args.scenario.road.lowpass_hz()?;
    let limit = units::parse_acceleration_mps2("discomfort-limit", &args.discomfort_limit)?;
    crate::error::require_positive("discomfort-limit", limit, "m/s²")?;
    // The work: each cell priced as its own run, from the largest corner of the grid.
    let cells = x.values.len() * y.values.len();
    let corner = (0..y.values.len())
        .rev()
        .flat_map(|j| (0..x.values.len()).rev().map(move |i| (i, j)))
        .find_map(|(i, j)| map::cell_scenario(&base, &x, &y, i, j).ok().flatten());
    if let Some(corner) = corner {
        // Speeds lower than the corner's take longer: price at the slowest speed of the grid.
        let mut slowest = corner.clone();
        for axis in [&x, &y] {
            if axis.input == MapInput::Speed {
                slowest.speed_mps = crate::model::scenario::kmh_to_mps(axis.values[0]);
            }
        }
        batch::check_work(
            "map",
            batch::work_units(&slowest, lowpass_hz)? * cells as f64,
            "map fewer cells (larger steps on --x or --y)",
        )?;
    }
    let progress = Progress::new("map", cells);
    let result = map::map(&base, lowpass_hz, x, y, &|| progress.inc(1))?;
    drop(progress);
    crate::finite::ensure_finite("the map", &result)?;
    if let Some(path) = &args.plot {
        let title = format!(
            "{} for {}: {} × {} of a {} bump (otherwise as {}){}",
            metric.label(),
            result.vehicle,
            result.y.input.name(),
            result.x.input.name(),
            base.bump.shape().name(),
            crate::report::describe_bump(&base.bump, base.profile),
            if result.x.input == MapInput::Speed || result.y.input == MapInput::Speed {
                String::new()
            } else {
                format!(" at {} km/h", crate::report::trim_float(base.speed_kmh()))
            }
        );
        let criterion = format!(
            "comfortable (peak at most {} m/s²) and safe at the cell's own speed",
            crate::report::trim_float(limit)
        );
        let svg = crate::plot::heatmap::heatmap_svg(
            &title,
            &result,
            metric,
            &result.comfortable_and_safe(limit),
            &criterion,
        )?;
        crate::plot::save_svg_text(&svg, path)?;
    }
    Ok(Output::Text(match args.format {
        MapFormat::Table => crate::report::map::table(&base, &result, metric),
        MapFormat::Json => crate::report::map::json(&base, &result)?,
        MapFormat::Csv => crate::report::map::csv(&result),
    }))
}
