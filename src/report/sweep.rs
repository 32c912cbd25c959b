//! Output of `bumpsim sweep` and `bumpsim sensitivity`.

use std::fmt::Write;

use serde_json::{Value, json};

use crate::model::halfcar::Signal;
use crate::model::sensitivity::{Sensitivity, SensitivityRow};
use crate::model::simulate::Scenario;
use crate::model::sweep::{SweepPoint, SweepVariable};
use crate::report::csv::csv_text;
use crate::report::{describe_bump, describe_road, printable, trim_float};

/// JSON/CSV key of a swept value (`speed_kmh`, `height_m`, `length_m`).
fn value_key(variable: SweepVariable) -> &'static str {
    match variable {
        SweepVariable::Speed => "speed_kmh",
        SweepVariable::Height => "height_m",
        SweepVariable::Length => "length_m",
    }
}

/// The sweep as a table: one row per vehicle and value.
pub fn table(variable: SweepVariable, series: &[(Scenario, Vec<SweepPoint>)]) -> String {
    let mut out = String::new();
    let Some((first, _)) = series.first() else {
        return out;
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
    let _ = writeln!(
        out,
        "sweep of {} ({})\nbump  {bump}\nspeed {speed}\n",
        variable.name(),
        variable.unit(),
    );
    let _ = writeln!(
        out,
        "{:<10}{:>12}{:>14}{:>12}{:>12}{:>12}",
        "vehicle",
        format!("{} {}", variable.name(), variable.unit()),
        "accel m/s²",
        "pitch deg",
        "front m",
        "rear m"
    );
    for (scenario, points) in series {
        for point in points {
            let v = point.peaks.values();
            let _ = writeln!(
                out,
                "{:<10}{:>12}{:>14.3}{:>12.3}{:>12.4}{:>12.4}",
                printable(&scenario.vehicle.name)
                    .chars()
                    .take(9)
                    .collect::<String>(),
                trim_float(point.value),
                v[0],
                v[1],
                v[2],
                v[3]
            );
        }
    }
    out
}

/// The sweep as JSON: the variable, what was fixed, and one flat row per point.
pub fn json(variable: SweepVariable, series: &[(Scenario, Vec<SweepPoint>)]) -> Value {
    let rows: Vec<Value> = series
        .iter()
        .flat_map(|(scenario, points)| {
            points.iter().map(move |point| {
                let mut row = json!({ "vehicle": scenario.vehicle.name, "value": point.value });
                let object = row.as_object_mut().expect("an object");
                object.insert(value_key(variable).into(), json!(point.value));
                for signal in Signal::ALL {
                    object.insert(
                        signal.peak_key().into(),
                        json!(point.peaks.of(signal).value),
                    );
                }
                row
            })
        })
        .collect();
    let base = series.first().map(|(s, _)| s);
    json!({
        "variable": variable.name(),
        "unit": variable.unit(),
        "bump": base.map(|s| crate::report::json::bump_value(&s.bump, s.profile)),
        "speed_kmh": base.filter(|_| variable != SweepVariable::Speed).map(|s| s.speed_kmh()),
        "vehicles": series.iter().map(|(s, _)| s.vehicle.name.clone()).collect::<Vec<_>>(),
        "rows": rows,
    })
}

/// The sweep as CSV: `vehicle,<variable>,<four peaks>`.
pub fn csv(variable: SweepVariable, series: &[(Scenario, Vec<SweepPoint>)]) -> String {
    let mut out = format!("vehicle,{}", value_key(variable));
    for signal in Signal::ALL {
        let _ = write!(out, ",{}", signal.peak_key());
    }
    out.push('\n');
    for (scenario, points) in series {
        for point in points {
            let v = point.peaks.values();
            let _ = writeln!(
                out,
                "{},{},{},{},{},{}",
                csv_text(&scenario.vehicle.name),
                point.value,
                v[0],
                v[1],
                v[2],
                v[3]
            );
        }
    }
    out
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
    out
}

fn row_json(row: &SensitivityRow) -> Value {
    let changes = |c: Option<[f64; 4]>| {
        c.map(|c| {
            let mut object = serde_json::Map::new();
            for (signal, value) in Signal::ALL.iter().zip(c) {
                object.insert(signal.peak_key().into(), json!(value));
            }
            Value::Object(object)
        })
    };
    json!({
        "input": row.key,
        "label": row.label,
        "unit": row.unit,
        "base_value": row.base_value,
        "minus_change_pct": changes(row.minus_pct),
        "plus_change_pct": changes(row.plus_pct),
    })
}

/// The analysis as JSON, rows sorted by influence on `signal`.
pub fn sensitivity_json(scenario: &Scenario, analysis: &Sensitivity, signal: Signal) -> Value {
    let mut base = serde_json::Map::new();
    for (s, v) in Signal::ALL.iter().zip(analysis.base_peaks) {
        base.insert(s.peak_key().into(), json!(v));
    }
    json!({
        "vehicle": scenario.vehicle.name,
        "bump": crate::report::json::bump_value(&scenario.bump, scenario.profile),
        "speed_kmh": scenario.speed_kmh(),
        "step_pct": analysis.step * 100.0,
        "sorted_by": signal.peak_key(),
        "base_peaks": Value::Object(base),
        "rows": analysis.sorted_by(signal).into_iter().map(row_json).collect::<Vec<_>>(),
    })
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
