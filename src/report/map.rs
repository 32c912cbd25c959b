//! The report of `bumpsim map`: one metric as a grid (the vertical axis rising upwards, unsafe
//! cells marked), the whole map as JSON, or one CSV row per cell with every metric.

use std::fmt::Write;

use serde::Serialize;

use crate::error::Result;
use crate::model::scenario::Scenario;
use crate::model::studies::map::{Map, MapAxis, MapCell, MapInput, MapMetric};
use crate::report::types::BumpReport;
use crate::report::{describe_bump, printable, trim_float};

fn axis_text(axis: &MapAxis) -> String {
    format!(
        "{} {}–{} {} ({} values)",
        axis.input.name(),
        trim_float(axis.values[0]),
        trim_float(*axis.values.last().expect("an axis has a value")),
        axis.input.unit(),
        axis.values.len()
    )
}

/// A value in 4 significant digits at most, for a grid cell.
fn cell_text(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let digits = (4 - 1 - v.abs().log10().floor() as i32).clamp(0, 6) as usize;
    format!("{v:.digits$}")
}

/// The readable grid of one metric.
pub fn table(base: &Scenario, map: &Map, metric: MapMetric) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "vehicle {}", printable(&map.vehicle));
    let speed_axis = map.x.input == MapInput::Speed || map.y.input == MapInput::Speed;
    let _ = writeln!(
        out,
        "bump    {} (the axes replace its dimensions)",
        describe_bump(&base.bump, base.profile)
    );
    if !speed_axis {
        let _ = writeln!(out, "speed   {} km/h", trim_float(base.speed_kmh()));
    }
    let _ = writeln!(out, "x       {}", axis_text(&map.x));
    let _ = writeln!(out, "y       {}", axis_text(&map.y));
    let _ = writeln!(
        out,
        "metric  {}; ! = a wheel off the road or a stop struck; . = not a valid bump",
        metric.label()
    );
    let values = map.values(metric);
    let texts: Vec<Vec<String>> = map
        .cells
        .iter()
        .zip(&values)
        .map(|(row, vals)| {
            row.iter()
                .zip(vals)
                .map(|(c, v)| match (c, v) {
                    (Some(c), Some(v)) => {
                        format!("{}{}", cell_text(*v), if c.safe { " " } else { "!" })
                    }
                    _ => ". ".to_string(),
                })
                .collect()
        })
        .collect();
    let y_labels: Vec<String> = map.y.values.iter().map(|v| trim_float(*v)).collect();
    let x_labels: Vec<String> = map.x.values.iter().map(|v| trim_float(*v)).collect();
    let label_w = y_labels.iter().map(String::len).max().unwrap_or(1);
    let col_w = texts
        .iter()
        .flatten()
        .map(|t| t.chars().count())
        .chain(x_labels.iter().map(|l| l.len() + 1))
        .max()
        .unwrap_or(4);
    let _ = writeln!(out);
    for (j, row) in texts.iter().enumerate().rev() {
        let _ = write!(out, "{:>label_w$} │", y_labels[j]);
        for t in row {
            let _ = write!(out, " {t:>col_w$}");
        }
        let _ = writeln!(out);
    }
    let _ = writeln!(
        out,
        "{:>label_w$} └{}",
        "",
        "─".repeat((col_w + 1) * x_labels.len())
    );
    let _ = write!(out, "{:>label_w$}  ", "");
    for l in &x_labels {
        let _ = write!(out, " {l:>col_w$}", l = format!("{l} "));
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{:>label_w$}   y: {} ({}), x: {} ({})",
        "",
        map.y.input.name(),
        map.y.input.unit(),
        map.x.input.name(),
        map.x.input.unit()
    );
    out
}

#[derive(Serialize)]
struct MapReport<'a> {
    vehicle: &'a str,
    bump: BumpReport<'a>,
    speed_kmh: f64,
    x: &'a MapAxis,
    y: &'a MapAxis,
    /// Rows of cells, one per `y` value; `null` where the bump is not valid.
    cells: &'a [Vec<Option<MapCell>>],
}

/// The JSON report.
pub fn json(base: &Scenario, map: &Map) -> Result<String> {
    let report = MapReport {
        vehicle: &map.vehicle,
        bump: BumpReport::new(&base.bump, base.profile),
        speed_kmh: base.speed_kmh(),
        x: &map.x,
        y: &map.y,
        cells: &map.cells,
    };
    crate::finite::ensure_finite("the map report", &report)?;
    Ok(super::json::to_text(&report))
}

/// Columns of `bumpsim map --format csv` after the two axes.
pub const CELL_COLUMNS: &str = "valid,safe,vertical_acceleration_mps2,pitch_deg,front_compression_m,rear_compression_m,mtvv_mps2,comfort_band,min_load_ratio,airborne_s,stop_struck";

/// One row per cell: the two axes' values (named by their inputs), then every metric; an
/// invalid combination has `valid` false and the metrics empty.
pub fn csv(map: &Map) -> String {
    let mut out = String::new();
    let name = |axis: &MapAxis| match axis.input {
        MapInput::Speed => "speed_kmh".to_string(),
        MapInput::Bump(key) => key.as_str().to_string(),
    };
    let _ = writeln!(out, "{},{},{CELL_COLUMNS}", name(&map.x), name(&map.y));
    for (j, row) in map.cells.iter().enumerate() {
        for (i, cell) in row.iter().enumerate() {
            let (x, y) = (map.x.values[i], map.y.values[j]);
            match cell {
                None => {
                    let _ = writeln!(out, "{x},{y},false,,,,,,,,,,");
                }
                Some(c) => {
                    let _ = writeln!(
                        out,
                        "{x},{y},true,{},{},{},{},{},{},\"{}\",{},{},{}",
                        c.safe,
                        c.vertical_acceleration_mps2,
                        c.pitch_deg,
                        c.front_compression_m,
                        c.rear_compression_m,
                        c.mtvv_mps2,
                        c.band,
                        c.min_load_ratio,
                        c.airborne_s,
                        c.stop_struck
                    );
                }
            }
        }
    }
    out
}
