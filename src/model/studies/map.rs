//! Design maps: every metric of a run over a two-dimensional grid of two inputs (bump length ×
//! height at a speed, height × speed, ramp × plateau, ...), for one vehicle, on every core.
//!
//! A map is what a design search is made of, shown whole: where the comfortable, the
//! punishing and the unsafe regions lie, how sharp their borders are, which input dominates
//! (for flat-tops the ramp length, as the multibody study of *Optimization of Speed Hump
//! Profiles Based on Vehicle Dynamic Performance Modeling*, J. Transp. Eng., ASCE 2014, found).
//! Each cell is one [`Simulator::simulate`] and one assessment, the same calls as `run`; the
//! cells are independent and run in parallel with one simulator per thread.

use rayon::prelude::*;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::model::comfort::ComfortBand;
use crate::model::road::inputs::InputValue;
use crate::model::scenario::{Scenario, kmh_to_mps};
use crate::model::simulate::Simulator;
use crate::model::studies::run::{Run, RunOutcome};
use crate::model::studies::sweep::SweepVariable;

/// Most values along one axis of a map.
pub const MAX_AXIS_VALUES: usize = 500;
/// Most cells in one map.
pub const MAX_CELLS: usize = 40_000;

/// An input a map varies along one axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapInput {
    /// Vehicle speed (km/h).
    Speed,
    /// A bump dimension (m), by its key.
    Bump(crate::model::road::inputs::InputKey),
}

impl MapInput {
    /// The name as the command line and reports write it (`speed`, `height`, `ramp-length`).
    pub fn name(self) -> String {
        match self {
            MapInput::Speed => "speed".to_string(),
            MapInput::Bump(key) => key.as_str().trim_end_matches("_m").replace('_', "-"),
        }
    }

    /// The unit of its values.
    pub fn unit(self) -> &'static str {
        match self {
            MapInput::Speed => SweepVariable::Speed.unit(),
            MapInput::Bump(_) => "m",
        }
    }

    /// Sets this input of the scenario to `value` (km/h or m): `Ok(false)` when the bump's
    /// shape does not allow the value with the others (a height above L/2), which a map leaves
    /// as an empty cell; an error when the shape has no such input.
    fn apply(self, scenario: &mut Scenario, value: f64) -> Result<bool> {
        match self {
            MapInput::Speed => {
                scenario.speed_mps = kmh_to_mps(value);
                Ok(true)
            }
            MapInput::Bump(key) => {
                if scenario.bump.shape().input(key).is_none() {
                    return Err(Error::input(
                        self.name(),
                        format!(
                            "a {} bump has no such dimension",
                            scenario.bump.shape().name()
                        ),
                    ));
                }
                Ok(scenario
                    .bump
                    .set_input(key, InputValue::Length(value))
                    .is_ok())
            }
        }
    }
}

/// One axis of a map: an input and its values, rising.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapAxis {
    /// The input varied.
    pub input: MapInput,
    /// Its values (km/h or m).
    pub values: Vec<f64>,
}

/// Everything one cell of a map reads off its run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapCell {
    /// Peak |vertical acceleration| at the centre of gravity (m/s²).
    pub vertical_acceleration_mps2: f64,
    /// Peak |pitch| (degrees).
    pub pitch_deg: f64,
    /// Peak |front suspension compression| (m).
    pub front_compression_m: f64,
    /// Peak |rear suspension compression| (m).
    pub rear_compression_m: f64,
    /// ISO 2631-1 MTVV of the Wk-weighted acceleration (m/s²).
    pub mtvv_mps2: f64,
    /// Its Annex C reaction.
    pub band: ComfortBand,
    /// Smallest tyre load over its static load, both axles.
    pub min_load_ratio: f64,
    /// Time off the road, both wheels together (s).
    pub airborne_s: f64,
    /// Whether a suspension stop was struck.
    pub stop_struck: bool,
    /// No wheel off the road and no stop struck.
    pub safe: bool,
}

/// A metric a map can be drawn in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapMetric {
    /// Peak vertical acceleration (m/s²).
    Acceleration,
    /// Peak pitch (deg).
    Pitch,
    /// Peak front compression (m).
    FrontCompression,
    /// Peak rear compression (m).
    RearCompression,
    /// ISO 2631-1 MTVV (m/s²).
    Mtvv,
    /// The Annex C reaction, as its rank 0 (not uncomfortable) to 5 (extremely), the upper of
    /// two overlapping reactions.
    Band,
    /// Smallest tyre load over the static load.
    MinLoadRatio,
    /// Time off the road (s).
    Airborne,
}

impl MapMetric {
    /// Every metric, in report order.
    pub const ALL: [MapMetric; 8] = [
        MapMetric::Acceleration,
        MapMetric::Pitch,
        MapMetric::FrontCompression,
        MapMetric::RearCompression,
        MapMetric::Mtvv,
        MapMetric::Band,
        MapMetric::MinLoadRatio,
        MapMetric::Airborne,
    ];

    /// Name as typed on the command line (`min-load-ratio`).
    pub fn name(self) -> &'static str {
        match self {
            MapMetric::Acceleration => "acceleration",
            MapMetric::Pitch => "pitch",
            MapMetric::FrontCompression => "front-compression",
            MapMetric::RearCompression => "rear-compression",
            MapMetric::Mtvv => "mtvv",
            MapMetric::Band => "band",
            MapMetric::MinLoadRatio => "min-load-ratio",
            MapMetric::Airborne => "airborne",
        }
    }

    /// What it is, with its unit.
    pub fn label(self) -> &'static str {
        match self {
            MapMetric::Acceleration => "peak vertical acceleration (m/s²)",
            MapMetric::Pitch => "peak pitch (deg)",
            MapMetric::FrontCompression => "peak front compression (m)",
            MapMetric::RearCompression => "peak rear compression (m)",
            MapMetric::Mtvv => "ISO 2631-1 MTVV (m/s²)",
            MapMetric::Band => "ISO 2631-1 reaction (0 not uncomfortable … 5 extremely)",
            MapMetric::MinLoadRatio => "smallest tyre load / static load",
            MapMetric::Airborne => "time off the road (s)",
        }
    }

    /// A metric by name.
    pub fn from_name(name: &str) -> Result<MapMetric> {
        MapMetric::ALL
            .into_iter()
            .find(|m| m.name() == name.trim())
            .ok_or_else(|| {
                let names: Vec<&str> = MapMetric::ALL.iter().map(|m| m.name()).collect();
                Error::input(
                    "metric",
                    format!("`{name}` is not a metric; one of {}", names.join(", ")),
                )
            })
    }

    /// The metric's value in a cell.
    pub fn of(self, cell: &MapCell) -> f64 {
        match self {
            MapMetric::Acceleration => cell.vertical_acceleration_mps2,
            MapMetric::Pitch => cell.pitch_deg,
            MapMetric::FrontCompression => cell.front_compression_m,
            MapMetric::RearCompression => cell.rear_compression_m,
            MapMetric::Mtvv => cell.mtvv_mps2,
            MapMetric::Band => crate::model::comfort::ComfortReaction::ALL
                .iter()
                .position(|r| *r == cell.band.to)
                .unwrap_or(0) as f64,
            MapMetric::MinLoadRatio => cell.min_load_ratio,
            MapMetric::Airborne => cell.airborne_s,
        }
    }
}

/// A computed map: `cells[j][i]` is at `y.values[j]`, `x.values[i]`; `None` where the shape
/// does not allow the combination.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Map {
    /// The vehicle's name.
    pub vehicle: String,
    /// The horizontal axis.
    pub x: MapAxis,
    /// The vertical axis.
    pub y: MapAxis,
    /// Rows of cells, one per `y` value.
    pub cells: Vec<Vec<Option<MapCell>>>,
}

impl Map {
    /// The metric's values, row by row (`None` for empty cells).
    pub fn values(&self, metric: MapMetric) -> Vec<Vec<Option<f64>>> {
        self.cells
            .iter()
            .map(|row| row.iter().map(|c| c.map(|c| metric.of(&c))).collect())
            .collect()
    }

    /// The cells that are comfortable and safe at their own speed: no wheel off the road, no
    /// stop struck, and the peak vertical acceleration at most `discomfort_limit_mps2`.
    pub fn comfortable_and_safe(&self, discomfort_limit_mps2: f64) -> Vec<Vec<bool>> {
        self.cells
            .iter()
            .map(|row| {
                row.iter()
                    .map(|c| {
                        c.is_some_and(|c| {
                            c.safe && c.vertical_acceleration_mps2 <= discomfort_limit_mps2
                        })
                    })
                    .collect()
            })
            .collect()
    }

    /// The smallest and largest value of the metric over the filled cells.
    pub fn range(&self, metric: MapMetric) -> Option<(f64, f64)> {
        self.values(metric)
            .into_iter()
            .flatten()
            .flatten()
            .fold(None, |acc, v| match acc {
                None => Some((v, v)),
                Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
            })
    }
}

/// Checks two axes: different inputs, 1 to [`MAX_AXIS_VALUES`] values each, at most
/// [`MAX_CELLS`] cells.
pub fn check_axes(x: &MapAxis, y: &MapAxis) -> Result<()> {
    if x.input == y.input {
        return Err(Error::input(
            "map",
            format!("both axes are {}; map two different inputs", x.input.name()),
        ));
    }
    for axis in [x, y] {
        if axis.values.is_empty() || axis.values.len() > MAX_AXIS_VALUES {
            return Err(Error::input(
                axis.input.name(),
                format!(
                    "{} values; an axis has 1 to {MAX_AXIS_VALUES}",
                    axis.values.len()
                ),
            ));
        }
    }
    let cells = x.values.len() * y.values.len();
    if cells > MAX_CELLS {
        return Err(Error::input(
            "map",
            format!("{cells} cells; at most {MAX_CELLS} (fewer values on an axis)"),
        ));
    }
    Ok(())
}

/// The scenario of one cell, checked; `None` when the shape does not allow it.
pub fn cell_scenario(
    base: &Scenario,
    x: &MapAxis,
    y: &MapAxis,
    i: usize,
    j: usize,
) -> Result<Option<Scenario>> {
    let mut scenario = base.clone();
    if !(x.input.apply(&mut scenario, x.values[i])? && y.input.apply(&mut scenario, y.values[j])?) {
        return Ok(None);
    }
    scenario.validate()?;
    Ok(Some(scenario))
}

/// Computes a map on every core, calling `on_cell` after each cell (from any thread); with
/// `lowpass_hz` the peak acceleration is read through the low-pass, as `run --lowpass` does.
pub fn map(
    base: &Scenario,
    lowpass_hz: Option<f64>,
    x: MapAxis,
    y: MapAxis,
    on_cell: &(dyn Fn() + Sync),
) -> Result<Map> {
    check_axes(&x, &y)?;
    // Each value within its own range (an error naming it); what is left to refuse is a
    // combination (a height above L/2), which is an empty cell.
    let shape = base.bump.shape();
    for axis in [&x, &y] {
        match axis.input {
            MapInput::Speed => {
                for &v in &axis.values {
                    crate::model::scenario::check_speed_kmh("speed", v)?;
                }
            }
            MapInput::Bump(key) => {
                let input = shape.input(key).ok_or_else(|| {
                    Error::input(
                        axis.input.name(),
                        format!("a {} bump has no such dimension", shape.name()),
                    )
                })?;
                for &v in &axis.values {
                    input.check_length(v)?;
                }
            }
        }
    }
    // Every cell is built and checked before any is simulated.
    let mut scenarios = Vec::with_capacity(x.values.len() * y.values.len());
    for j in 0..y.values.len() {
        for i in 0..x.values.len() {
            scenarios.push(cell_scenario(base, &x, &y, i, j)?);
        }
    }
    let cells = scenarios
        .par_iter()
        .map_init(Simulator::new, |simulator, scenario| {
            let cell = match scenario {
                None => Ok(None),
                Some(s) => simulate_cell(simulator, s, lowpass_hz).map(Some),
            };
            on_cell();
            cell
        })
        .collect::<Vec<_>>()
        .into_iter()
        .collect::<Result<Vec<_>>>()?;
    let cells = cells
        .chunks(x.values.len())
        .map(<[Option<MapCell>]>::to_vec)
        .collect();
    Ok(Map {
        vehicle: base.vehicle.name.clone(),
        x,
        y,
        cells,
    })
}

fn simulate_cell(
    simulator: &mut Simulator,
    scenario: &Scenario,
    lowpass_hz: Option<f64>,
) -> Result<MapCell> {
    let RunOutcome {
        response,
        assessment,
        ..
    } = Run {
        scenario: scenario.clone(),
        lowpass_hz,
    }
    .run(simulator)?;
    let safety = &assessment.safety;
    let stop_struck = safety
        .warnings()
        .iter()
        .any(|w| w.kind != crate::model::safety::WarningKind::Airborne);
    let airborne_s = safety.front.airborne_s + safety.rear.airborne_s;
    let peaks = &response.peaks;
    Ok(MapCell {
        vertical_acceleration_mps2: peaks.vertical_acceleration.value,
        pitch_deg: peaks.pitch.value,
        front_compression_m: peaks.front_compression.value,
        rear_compression_m: peaks.rear_compression.value,
        mtvv_mps2: assessment.comfort.mtvv.value,
        band: assessment.comfort.band,
        min_load_ratio: safety.front.min_load_ratio.min(safety.rear.min_load_ratio),
        airborne_s,
        stop_struck,
        safe: airborne_s == 0.0 && !stop_struck,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::bump::{Bump, ProfileMode};
    use crate::model::road::inputs::InputKey;
    use crate::presets;

    fn base() -> Scenario {
        Scenario::new(
            presets::vehicle("C").unwrap(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            30.0,
        )
    }

    #[test]
    fn every_cell_equals_its_own_run() {
        let x = MapAxis {
            input: MapInput::Speed,
            values: vec![20.0, 40.0],
        };
        let y = MapAxis {
            input: MapInput::Bump(InputKey::HeightM),
            values: vec![0.05, 0.08, 0.1],
        };
        let m = map(&base(), None, x.clone(), y.clone(), &|| {}).unwrap();
        assert_eq!(m.cells.len(), 3);
        for j in 0..3 {
            for i in 0..2 {
                let s = cell_scenario(&base(), &x, &y, i, j).unwrap().unwrap();
                let r = crate::model::simulate::simulate(&s).unwrap();
                let cell = m.cells[j][i].unwrap();
                assert_eq!(
                    cell.vertical_acceleration_mps2,
                    r.peaks.vertical_acceleration.value
                );
                assert_eq!(s.bump.height_m(), y.values[j]);
                assert_eq!(s.speed_kmh(), x.values[i]);
            }
        }
        // Higher and faster is harsher, here.
        let acc = m.values(MapMetric::Acceleration);
        assert!(acc[2][1].unwrap() > acc[0][0].unwrap());
    }

    #[test]
    fn combinations_the_shape_refuses_are_empty_cells() {
        let x = MapAxis {
            input: MapInput::Bump(InputKey::LengthM),
            values: vec![0.1, 4.0],
        };
        let y = MapAxis {
            input: MapInput::Bump(InputKey::HeightM),
            values: vec![0.06, 0.2],
        };
        let m = map(&base(), None, x, y, &|| {}).unwrap();
        assert!(
            m.cells[1][0].is_none(),
            "0.2 m cannot stand on a 0.1 m chord"
        );
        assert!(m.cells[0][1].is_some());
    }

    #[test]
    fn bad_axes_are_refused() {
        let a = MapAxis {
            input: MapInput::Speed,
            values: vec![20.0],
        };
        assert!(
            check_axes(&a, &a)
                .unwrap_err()
                .to_string()
                .contains("both axes")
        );
        let b = MapAxis {
            input: MapInput::Bump(InputKey::RampLengthM),
            values: vec![1.0],
        };
        assert!(
            map(&base(), None, a, b, &|| {})
                .unwrap_err()
                .to_string()
                .contains("no such dimension")
        );
        assert!(
            MapMetric::from_name("speedy")
                .unwrap_err()
                .to_string()
                .contains("min-load-ratio")
        );
    }
}
