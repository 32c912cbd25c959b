//! Readable tables for a terminal (`--format table`, the default).

use std::fmt::Write;

use crate::model::response::Response;
use crate::model::scenario::Scenario;
use crate::reference;
use crate::report::{describe_road, paper_table2_row, printable, trim_float};

/// Header lines naming the vehicle, bump, speed and time step.
fn scenario_header(scenario: &Scenario, response: &Response) -> String {
    format!(
        "vehicle {} ({})\nbump    {}\nspeed   {} km/h ({:.3} m/s), time step {} ms, {} samples over {:.2} s\n",
        printable(&scenario.vehicle.name),
        printable(&scenario.vehicle.description),
        describe_road(scenario),
        trim_float(scenario.speed_kmh()),
        scenario.speed_mps,
        trim_float(response.time_step_s * 1e3),
        response.len(),
        response.t_s.last().copied().unwrap_or(0.0),
    )
}

/// The table of `bumpsim run`.
pub fn run(scenario: &Scenario, response: &Response) -> String {
    let mut out = scenario_header(scenario, response);
    let p = &response.peaks;
    let o = &response.oscillation;
    let e = &response.events;
    let _ = writeln!(
        out,
        "wheels  front on the bump {:.3}–{:.3} s, rear {:.3}–{:.3} s",
        e.front_on_s, e.front_off_s, e.rear_on_s, e.rear_off_s
    );
    if let Some(line) = lowpass_line(response) {
        let _ = writeln!(out, "filter  {line}");
    }
    out.push('\n');
    let paper = paper_table2_row(scenario);
    let _ = writeln!(
        out,
        "{:<32}{:>12}  {:>8}{}",
        "peak",
        "value",
        "at t (s)",
        if paper.is_some() {
            "     paper   difference"
        } else {
            ""
        }
    );
    let rows = [
        (
            "max |vertical acceleration|",
            "m/s²",
            p.vertical_acceleration,
            paper.map(|r| r.vertical_acceleration_mps2),
            3,
        ),
        (
            "max |pitch angle|",
            "deg",
            p.pitch,
            paper.map(|r| r.pitch_deg),
            3,
        ),
        (
            "max front compression",
            "m",
            p.front_compression,
            paper.map(|r| r.front_compression_m),
            4,
        ),
        (
            "max rear compression",
            "m",
            p.rear_compression,
            paper.map(|r| r.rear_compression_m),
            4,
        ),
    ];
    for (label, unit, peak, paper_value, decimals) in rows {
        let value = format!("{:.*} {unit}", decimals, peak.value);
        let _ = write!(out, "{label:<32}{value:>12}  {:>8.3}", peak.time_s);
        if let Some(paper_value) = paper_value {
            let _ = write!(
                out,
                "{:>10}   {:>+9.1} %",
                trim_float(paper_value),
                percent_difference(peak.value, paper_value)
            );
        }
        out.push('\n');
    }
    let _ = writeln!(
        out,
        "{:<32}{:>12}  (front wheel {}, rear wheel {}; lobes beyond ±{:.3} m/s², 5 % of the peak)",
        "acceleration peaks", o.peak_count, o.front_peak_count, o.rear_peak_count, o.band_mps2
    );
    let settling = match o.settling_time_s {
        Some(s) => format!("{s:.3} s"),
        None => "not settled".to_string(),
    };
    let _ = writeln!(
        out,
        "{:<32}{settling:>12}  (after the front wheel meets the bump)",
        "settling time"
    );
    if paper.is_some() {
        let _ = writeln!(out, "{}", TABLE_2_NOTE);
    }
    out
}

const TABLE_2_NOTE: &str = "paper: Table 2 (4 m × 6 cm bump; the paper places it on a 50 km/h road and does not print the speed)";

/// What the low-pass did, for a header line: `vertical acceleration low-passed at 20 Hz
/// (zero-phase …); as simulated its peak is 7.453 m/s² at 0.559 s`. `None` without a filter.
pub fn lowpass_line(response: &Response) -> Option<String> {
    response.lowpass.as_ref().map(|applied| {
        format!(
            "vertical acceleration low-passed at {} Hz ({}); as simulated its peak is {:.3} m/s² at {:.3} s",
            trim_float(applied.cutoff_hz),
            crate::model::filter::LOWPASS_DESCRIPTION,
            applied.unfiltered_peak.value,
            applied.unfiltered_peak.time_s
        )
    })
}

/// `(ours − paper) / paper` in percent.
pub fn percent_difference(ours: f64, paper: f64) -> f64 {
    (ours - paper) / paper * 100.0
}

/// The table of `bumpsim compare`: the paper's Table 2 layout (one row per vehicle, the four
/// maxima as columns), with the paper's value and the difference beside ours where the paper
/// has one.
pub fn compare(results: &[(Scenario, Response)]) -> String {
    let mut out = String::new();
    let Some((first, first_response)) = results.first() else {
        return out;
    };
    let _ = writeln!(
        out,
        "bump  {}\nspeed {} km/h, time step {} ms",
        describe_road(first),
        trim_float(first.speed_kmh()),
        trim_float(first_response.time_step_s * 1e3),
    );
    if let Some(applied) = &first_response.lowpass {
        let _ = writeln!(
            out,
            "filter vertical acceleration low-passed at {} Hz ({})",
            trim_float(applied.cutoff_hz),
            crate::model::filter::LOWPASS_DESCRIPTION
        );
    }
    out.push('\n');
    let any_paper = results.iter().any(|(s, _)| paper_table2_row(s).is_some());
    // Group titles centred over their columns: three columns and a gap (26 characters) with
    // the paper's values, one column and a gap (12) without.
    let groups: [(&str, &str); 4] = [
        ("vertical accel. (m/s²)", "accel m/s²"),
        ("pitch angle (deg)", "pitch deg"),
        ("front compression (m)", "front m"),
        ("rear compression (m)", "rear m"),
    ];
    let group_width = if any_paper { 26 } else { 12 };
    let mut title_line = format!("{:<8}", "maxima");
    for (wide, narrow) in groups {
        let title = if any_paper { wide } else { narrow };
        let _ = write!(title_line, "{:^width$}", title, width = group_width);
    }
    out.push_str(title_line.trim_end());
    out.push('\n');
    let _ = write!(out, "{:<8}", "vehicle");
    for _ in groups {
        if any_paper {
            let _ = write!(out, "{:>8}{:>8}{:>8}  ", "bumpsim", "paper", "diff");
        } else {
            let _ = write!(out, "{:>10}  ", "bumpsim");
        }
    }
    trim_trailing_spaces(&mut out);
    out.push('\n');
    for (scenario, response) in results {
        let p = &response.peaks;
        let paper = paper_table2_row(scenario);
        let ours = [
            (
                p.vertical_acceleration.value,
                paper.map(|r| r.vertical_acceleration_mps2),
                3,
            ),
            (p.pitch.value, paper.map(|r| r.pitch_deg), 3),
            (
                p.front_compression.value,
                paper.map(|r| r.front_compression_m),
                4,
            ),
            (
                p.rear_compression.value,
                paper.map(|r| r.rear_compression_m),
                4,
            ),
        ];
        let _ = write!(
            out,
            "{:<8}",
            truncate(&printable(&scenario.vehicle.name), 7)
        );
        for (value, paper_value, decimals) in ours {
            let width = if any_paper { 8 } else { 10 };
            let _ = write!(out, "{:>width$.*}", decimals, value);
            if any_paper {
                match paper_value {
                    Some(pv) => {
                        let _ = write!(
                            out,
                            "{:>8}{:>+7.1}%  ",
                            trim_float(pv),
                            percent_difference(value, pv)
                        );
                    }
                    None => {
                        let _ = write!(out, "{:>8}{:>8}  ", "–", "–");
                    }
                }
            } else {
                out.push_str("  ");
            }
        }
        trim_trailing_spaces(&mut out);
        out.push('\n');
    }
    if any_paper {
        let _ = writeln!(out, "\n{TABLE_2_NOTE}");
    } else if results
        .iter()
        .all(|(s, _)| s.bump == reference::TABLE_2_BUMP)
    {
        let _ = writeln!(
            out,
            "\nthe paper's Table 2 is for the built-in categories at {} km/h; none applies here",
            reference::TABLE_2_SPEED_KMH
        );
    }
    out
}

/// Trailing spaces serve no one (and break line comparisons in tests).
fn trim_trailing_spaces(text: &mut String) {
    let len = text.trim_end_matches(' ').len();
    text.truncate(len);
}

fn truncate(text: &str, max_chars: usize) -> String {
    text.chars().take(max_chars).collect()
}
