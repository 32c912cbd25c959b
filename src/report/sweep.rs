//! Output of `bumpsim sweep`, written row by row as the sweep is computed, and of
//! `bumpsim sensitivity`.

use std::cell::RefCell;
use std::fmt::Write as _;
use std::io::Write;

use serde::ser::{Serialize, SerializeSeq, Serializer};

use crate::batch::SweepRow;
use crate::error::{Error, Result};
use crate::model::halfcar::Signal;
use crate::model::scenario::Scenario;
use crate::model::studies::sensitivity::Sensitivity;
use crate::model::studies::sweep::SweepVariable;
use crate::report::csv::csv_text;
use crate::report::types::{BumpReport, SensitivityReport, SweepReport, SweepRowReport};
use crate::report::{describe_bump, describe_road, printable, trim_float};

/// JSON/CSV key of a swept value (`speed_kmh`, `height_m`, `length_m`).
pub fn value_key(variable: SweepVariable) -> &'static str {
    variable.input().map_or("speed_kmh", |key| key.as_str())
}

/// What writing a sweep as it is computed can fail with: a point that could not be computed,
/// or the output itself.
#[derive(Debug)]
pub enum StreamError {
    /// A scenario failed; what was written before it stands.
    Simulation(Error),
    /// The output could not be written.
    Output(std::io::Error),
}

impl From<std::io::Error> for StreamError {
    fn from(e: std::io::Error) -> Self {
        StreamError::Output(e)
    }
}

impl From<Error> for StreamError {
    fn from(e: Error) -> Self {
        StreamError::Simulation(e)
    }
}

/// The sweep as a table, one row per vehicle and value, written as the rows come; `bases` are
/// the vehicles' scenarios at the sweep's first value, in the order of the rows' indices.
pub fn write_table(
    out: &mut impl Write,
    variable: SweepVariable,
    bases: &[Scenario],
    rows: impl Iterator<Item = Result<SweepRow>>,
) -> Result<(), StreamError> {
    let Some(first) = bases.first() else {
        return Ok(());
    };
    // The bump and speed as at the sweep's first point; the swept one is said to vary.
    let bump = describe_road(first);
    let bump = match variable {
        SweepVariable::Speed => bump,
        _ => format!("{bump} ({} varies)", variable.name()),
    };
    let speed = match variable {
        SweepVariable::Speed => "varies".to_string(),
        _ => format!("{} km/h", trim_float(first.speed_kmh())),
    };
    writeln!(
        out,
        "sweep of {} ({})\nbump  {bump}\nspeed {speed}\n",
        variable.name(),
        variable.unit(),
    )?;
    // Fixed widths, so that every chunk of rows lines up with the header.
    writeln!(
        out,
        "{:<10}{:>12}{:>14}{:>12}{:>12}{:>12}{:>15}{:>15}{:>15}{:>8}  comfort (ISO 2631-1)",
        "vehicle",
        format!("{} {}", variable.name(), variable.unit()),
        "accel m/s²",
        "pitch deg",
        "front m",
        "rear m",
        "min load F/R",
        "air ms F/R",
        "stop mm F/R",
        "MTVV",
    )?;
    let names: Vec<String> = bases
        .iter()
        .map(|s| printable(&s.vehicle.name).chars().take(9).collect())
        .collect();
    for row in rows {
        let row = row?;
        let v = row.point.peaks.values();
        let d = &row.point.verdict;
        let pair = |values: [f64; 2], scale: f64, digits: usize| {
            format!(
                "{:.digits$}/{:.digits$}",
                values[0] * scale,
                values[1] * scale
            )
        };
        writeln!(
            out,
            "{:<10}{:>12}{:>14.3}{:>12.3}{:>12.4}{:>12.4}{:>15}{:>15}{:>15}{:>8.3}  {}",
            names[row.vehicle],
            trim_float(row.point.value),
            v[0],
            v[1],
            v[2],
            v[3],
            pair(d.min_load_ratio, 1.0, 2),
            pair(d.airborne_s, 1e3, 1),
            pair(d.stop_excess_m, 1e3, 1),
            d.mtvv_mps2,
            d.band
        )?;
    }
    Ok(())
}

/// The keys of a sweep point's verdict, after the four peaks, in JSON and CSV alike.
pub const VERDICT_KEYS: [&str; 8] = [
    "front_min_load_ratio",
    "rear_min_load_ratio",
    "front_airborne_s",
    "rear_airborne_s",
    "front_stop_excess_m",
    "rear_stop_excess_m",
    "mtvv_mps2",
    "comfort_band",
];

/// The sweep as CSV, `vehicle,<variable>,<four peaks>,<verdict>`, written as the rows come.
pub fn write_csv(
    out: &mut impl Write,
    variable: SweepVariable,
    bases: &[Scenario],
    rows: impl Iterator<Item = Result<SweepRow>>,
) -> Result<(), StreamError> {
    let mut header = format!("vehicle,{}", value_key(variable));
    for signal in Signal::ALL {
        header.push(',');
        header.push_str(signal.peak_key());
    }
    for key in VERDICT_KEYS {
        header.push(',');
        header.push_str(key);
    }
    writeln!(out, "{header}")?;
    let names: Vec<String> = bases.iter().map(|s| csv_text(&s.vehicle.name)).collect();
    for row in rows {
        let row = row?;
        let v = row.point.peaks.values();
        let d = &row.point.verdict;
        writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            names[row.vehicle],
            row.point.value,
            v[0],
            v[1],
            v[2],
            v[3],
            d.min_load_ratio[0],
            d.min_load_ratio[1],
            d.airborne_s[0],
            d.airborne_s[1],
            d.stop_excess_m[0],
            d.stop_excess_m[1],
            d.mtvv_mps2,
            csv_text(&d.band.to_string())
        )?;
    }
    Ok(())
}

/// The sweep as one pretty-printed JSON document, written as the rows come: the variable, what
/// was fixed, one flat row per point, and `lowpass_hz`.
pub fn write_json(
    out: &mut impl Write,
    variable: SweepVariable,
    bases: &[Scenario],
    rows: impl Iterator<Item = Result<SweepRow>>,
    lowpass_hz: Option<f64>,
) -> Result<(), StreamError> {
    let document = JsonDocument {
        variable,
        bases,
        rows: RefCell::new(Some(rows)),
        lowpass_hz,
        failure: RefCell::new(None),
    };
    let written = serde_json::to_writer_pretty(&mut *out, &document);
    if let Some(e) = document.failure.into_inner() {
        return Err(StreamError::Simulation(e));
    }
    written.map_err(std::io::Error::from)?;
    out.write_all(b"\n")?;
    Ok(())
}

/// The JSON document: the typed [`SweepReport`], its rows pulled from the iterator one at a
/// time as it is serialized, so that it is written by the same serializer, byte for byte, as a
/// document held whole.
struct JsonDocument<'a, I> {
    variable: SweepVariable,
    bases: &'a [Scenario],
    rows: RefCell<Option<I>>,
    lowpass_hz: Option<f64>,
    /// The error that stopped the rows, kept to be returned as itself.
    failure: RefCell<Option<Error>>,
}

impl<I: Iterator<Item = Result<SweepRow>>> Serialize for JsonDocument<'_, I> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let base = self.bases.first();
        SweepReport {
            variable: self.variable.name(),
            unit: self.variable.unit(),
            bump: base.map(|s| BumpReport::new(&s.bump, s.profile)),
            speed_kmh: base
                .filter(|_| self.variable != SweepVariable::Speed)
                .map(|s| s.speed_kmh()),
            vehicles: self.bases.iter().map(|s| s.vehicle.name.as_str()).collect(),
            rows: JsonRows(self),
            lowpass_hz: self.lowpass_hz,
        }
        .serialize(serializer)
    }
}

struct JsonRows<'d, 'a, I>(&'d JsonDocument<'a, I>);

impl<I: Iterator<Item = Result<SweepRow>>> Serialize for JsonRows<'_, '_, I> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let document = self.0;
        let mut seq = serializer.serialize_seq(None)?;
        let Some(rows) = document.rows.borrow_mut().take() else {
            return seq.end();
        };
        for row in rows {
            match row {
                Ok(row) => {
                    let vehicle = &document.bases[row.vehicle].vehicle.name;
                    seq.serialize_element(&SweepRowReport::new(
                        document.variable,
                        vehicle,
                        &row.point,
                    ))?;
                }
                Err(e) => {
                    let message = e.to_string();
                    *document.failure.borrow_mut() = Some(e);
                    return Err(serde::ser::Error::custom(message));
                }
            }
        }
        seq.end()
    }
}

fn signed_percent(value: Option<f64>) -> String {
    value.map_or("–".to_string(), |v| format!("{v:+.2}"))
}

/// The sensitivity table, rows by decreasing influence on `signal`.
pub fn sensitivity_table(scenario: &Scenario, analysis: &Sensitivity, signal: Signal) -> String {
    let mut out = String::new();
    let step = trim_float(analysis.step * 100.0);
    let _ = writeln!(
        out,
        "sensitivity of vehicle {} — {}, {} km/h\neach input moved by −{step} % and +{step} %; change of each peak in % of its base value; sorted by {}\n",
        printable(&scenario.vehicle.name),
        describe_bump(&scenario.bump, scenario.profile),
        trim_float(scenario.speed_kmh()),
        signal.peak_label(),
    );
    let _ = write!(out, "{:<34}{:>10}", "input", "base");
    for s in Signal::ALL {
        let name = match s {
            Signal::VerticalAcceleration => "accel",
            Signal::Pitch => "pitch",
            Signal::FrontCompression => "front",
            Signal::RearCompression => "rear",
        };
        let _ = write!(out, "{:>16}", format!("{name} −/+"));
    }
    out.push('\n');
    let _ = write!(out, "{:<34}{:>10}", "base peaks", "");
    for (s, v) in Signal::ALL.iter().zip(analysis.base_peaks) {
        let _ = write!(
            out,
            "{:>16}",
            format!(
                "{} {}",
                crate::report::trim_float((v * 1e4).round() / 1e4),
                s.unit()
            )
        );
    }
    out.push('\n');
    for row in analysis.sorted_by(signal) {
        let label = format!(
            "{}{}",
            row.label,
            if row.unit.is_empty() {
                String::new()
            } else {
                format!(" ({})", row.unit)
            }
        );
        let _ = write!(
            out,
            "{:<34}{:>10}",
            label.chars().take(33).collect::<String>(),
            trim_float(row.base_value)
        );
        for i in 0..4 {
            let cell = format!(
                "{} {}",
                signed_percent(row.minus_pct.map(|c| c[i])),
                signed_percent(row.plus_pct.map(|c| c[i]))
            );
            let _ = write!(out, "{cell:>16}");
        }
        out.push('\n');
    }
    let worn = &analysis.worn_damper;
    let _ = write!(
        out,
        "{:<44}",
        format!(
            "worn dampers (damping × {})",
            trim_float(worn.damping_factor)
        )
    );
    for change in worn.change_pct {
        let _ = write!(out, "{:>16}", signed_percent(Some(change)));
    }
    out.push('\n');
    if let Some([new, worn]) = worn.bump_stop_force_n {
        let _ = writeln!(
            out,
            "bump-stop peak force front/rear: {:.1}/{:.1} kN new, {:.1}/{:.1} kN worn",
            new[0] * 1e-3,
            new[1] * 1e-3,
            worn[0] * 1e-3,
            worn[1] * 1e-3
        );
    }
    out
}

/// The analysis as its typed JSON report, rows sorted by influence on `signal`.
pub fn sensitivity_json<'a>(
    scenario: &'a Scenario,
    analysis: &'a Sensitivity,
    signal: Signal,
    lowpass_hz: Option<f64>,
) -> SensitivityReport<'a> {
    SensitivityReport::new(scenario, analysis, signal, lowpass_hz)
}

/// The analysis as CSV: one row per input, the minus and plus changes of each peak.
pub fn sensitivity_csv(analysis: &Sensitivity, signal: Signal) -> String {
    let mut out = String::from("input,base_value");
    for side in ["minus", "plus"] {
        for s in Signal::ALL {
            let _ = write!(out, ",{side}_{}_change_pct", s.key());
        }
    }
    out.push('\n');
    for row in analysis.sorted_by(signal) {
        let _ = write!(out, "{},{}", csv_text(&row.key), row.base_value);
        for side in [row.minus_pct, row.plus_pct] {
            for i in 0..4 {
                let _ = write!(
                    out,
                    ",{}",
                    side.map(|c| c[i].to_string()).unwrap_or_default()
                );
            }
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::metrics::Peaks;
    use crate::model::road::{Bump, ProfileMode};
    use crate::model::studies::sweep::SweepPoint;
    use crate::presets;
    use serde_json::json;
    use std::rc::Rc;

    /// An output the test can read while it is being written.
    #[derive(Clone, Default)]
    struct Shared(Rc<RefCell<Vec<u8>>>);

    impl Write for Shared {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.borrow_mut().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    impl Shared {
        fn text(&self) -> String {
            String::from_utf8(self.0.borrow().clone()).unwrap()
        }
    }

    fn bases() -> Vec<Scenario> {
        ["A", "E"]
            .iter()
            .map(|name| {
                Scenario::new(
                    presets::vehicle(name).unwrap(),
                    Bump::PAPER_EXAMPLE,
                    ProfileMode::Exact,
                    30.0,
                )
            })
            .collect()
    }

    fn row(vehicle: usize, value: f64) -> SweepRow {
        let mut peaks = Peaks::default();
        peaks.vertical_acceleration.value = value / 10.0;
        SweepRow {
            vehicle,
            point: SweepPoint {
                value,
                peaks,
                verdict: Default::default(),
            },
        }
    }

    /// Rows that check, as each is asked for, that every row before it is already written
    /// (`written` counts the rows in the output): nothing is held back until the end.
    fn watched(
        out: &Shared,
        count: usize,
        written: fn(&str) -> usize,
    ) -> impl Iterator<Item = Result<SweepRow>> + use<> {
        let out = out.clone();
        (0..count).map(move |i| {
            assert_eq!(written(&out.text()), i, "rows written before row {i}");
            Ok(row(i % 2, (10 + i) as f64))
        })
    }

    #[test]
    fn every_format_writes_each_row_before_the_next_is_computed() {
        let bases = bases();
        let lines = |text: &str| {
            text.lines()
                .filter(|l| {
                    l.starts_with("A ")
                        || l.starts_with("E ")
                        || l.starts_with("A,")
                        || l.starts_with("E,")
                })
                .count()
        };
        for format in ["table", "csv", "json"] {
            let out = Shared::default();
            let mut writer = out.clone();
            match format {
                "table" => write_table(
                    &mut writer,
                    SweepVariable::Speed,
                    &bases,
                    watched(&out, 6, lines),
                ),
                "csv" => write_csv(
                    &mut writer,
                    SweepVariable::Speed,
                    &bases,
                    watched(&out, 6, lines),
                ),
                _ => write_json(
                    &mut writer,
                    SweepVariable::Speed,
                    &bases,
                    watched(&out, 6, |text| text.matches("\"value\":").count()),
                    None,
                ),
            }
            .unwrap();
            assert!(out.text().contains("15"), "{format}");
        }
    }

    #[test]
    fn the_json_written_row_by_row_is_the_document_held_whole() {
        let bases = bases();
        let rows: Vec<SweepRow> = (0..4).map(|i| row(i / 2, 20.0 + i as f64)).collect();
        let mut streamed = Vec::new();
        write_json(
            &mut streamed,
            SweepVariable::Height,
            &bases,
            rows.iter().copied().map(Ok),
            Some(20.0),
        )
        .unwrap();
        let whole = json!({
            "variable": "height",
            "unit": "m",
            "bump": crate::report::types::BumpReport::new(&bases[0].bump, bases[0].profile),
            "speed_kmh": bases[0].speed_kmh(),
            "vehicles": ["A", "E"],
            "rows": rows
                .iter()
                .map(|r| SweepRowReport::new(SweepVariable::Height, &bases[r.vehicle].vehicle.name, &r.point))
                .collect::<Vec<_>>(),
            "lowpass_hz": 20.0,
        });
        assert_eq!(
            String::from_utf8(streamed).unwrap(),
            crate::report::json::to_text(&whole)
        );
    }

    #[test]
    fn a_failed_row_stops_the_output_with_its_own_error() {
        let bases = bases();
        let failure = Error::input("speed", "the third point failed");
        let rows = || {
            (0..5).map(|i| {
                if i == 2 {
                    Err(failure.clone())
                } else {
                    Ok(row(0, 10.0 + i as f64))
                }
            })
        };
        for format in ["table", "csv", "json"] {
            let mut out = Vec::new();
            let result = match format {
                "table" => write_table(&mut out, SweepVariable::Speed, &bases, rows()),
                "csv" => write_csv(&mut out, SweepVariable::Speed, &bases, rows()),
                _ => write_json(&mut out, SweepVariable::Speed, &bases, rows(), None),
            };
            match result {
                Err(StreamError::Simulation(e)) => assert_eq!(e, failure, "{format}"),
                other => panic!("{format}: {other:?}"),
            }
            let text = String::from_utf8(out).unwrap();
            assert!(
                text.contains("11") && !text.contains("13"),
                "{format}: {text}"
            );
        }
    }
}
