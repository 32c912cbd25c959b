//! `bumpsim validate`: the paper's Table 3 beside our simulation, as a table, JSON or CSV.

use std::fmt::Write;

use crate::model::filter::LOWPASS_DESCRIPTION;
use crate::model::metrics::SETTLING_BAND;
use crate::model::road::ProfileMode;
use crate::model::studies::validation::{CaseResult, ValidationReport, ValidationTable};
use crate::report::csv::csv_text;
use crate::report::{printable, trim_float};

/// How the errors are defined, as the reports print it.
pub const ERROR_DEFINITION: &str = "(simulated − measured) / measured";

/// How the oscillation peaks are counted, as the reports print it.
pub fn peak_count_definition() -> String {
    format!(
        "half-waves of the vertical acceleration (cut at its sign changes) whose largest |value| leaves ±{} % of its peak; front: the largest value comes before the rear wheel reaches the bump, rear: from then on",
        SETTLING_BAND * 100.0
    )
}

/// A printed error that differs from the one its own values give by more than its rounding.
fn misprinted(row: &CaseResult) -> Option<(f64, f64)> {
    let (printed, computed) = (row.case.paper_printed_error_pct?, row.paper_error_pct?);
    ((printed - computed.abs()).abs() > 0.1).then_some((printed, computed.abs()))
}

/// A value, or `–` where there is none, right-aligned in `width`.
fn or_dash(value: Option<f64>, width: usize, format: impl Fn(f64) -> String) -> String {
    format!("{:>width$}", value.map_or("–".to_string(), format))
}

/// `0.125–0.5 ms` over the rows, or one value when they agree.
fn time_steps(report: &ValidationReport) -> String {
    let steps = report.rows.iter().map(|r| r.response.time_step_s * 1e3);
    let (min, max) = steps.fold((f64::INFINITY, 0.0f64), |(lo, hi), s| {
        (lo.min(s), hi.max(s))
    });
    if report.rows.is_empty() || min == max {
        format!("{} ms", trim_float(max))
    } else {
        format!("{}–{} ms", trim_float(min), trim_float(max))
    }
}

/// The readable table: one line per case, then the mean and largest absolute errors, then what
/// the columns mean.
pub fn table(table: &ValidationTable, report: &ValidationReport) -> String {
    let mut out = String::new();
    let filtered = report.rows.iter().any(|r| r.response.lowpass.is_some());
    // The paper's naming fits 11 columns; a preset's name or a label may need more.
    let paper_style = report.rows.iter().all(|r| r.case.height_cm.is_some());
    let name_width = report
        .rows
        .iter()
        .map(|r| r.case.name().chars().count() + 1)
        .max()
        .unwrap_or(0)
        .max(11);
    let title = if table.title.is_empty() {
        "measured cases"
    } else {
        &table.title
    };
    let vehicle = &report.vehicle;
    let profile = match report.options.profile {
        ProfileMode::Exact => "exact profile".to_string(),
        ProfileMode::Paper { points_per_half } => {
            format!("paper profile, {points_per_half} segments per half")
        }
    };
    let step_note = if report.options.time_step_s.is_some() {
        ""
    } else {
        " (automatic)"
    };
    let _ = writeln!(out, "{}", printable(title));
    push_wrapped(
        &mut out,
        "vehicle",
        &format!(
            "{} ({}), {profile}, time step {}{step_note}",
            printable(&vehicle.name),
            printable(&vehicle.description),
            time_steps(report)
        ),
    );
    let own_filters = report.rows.iter().any(|r| r.case.lowpass_hz.is_some());
    let mut filter = match report.options.lowpass_hz {
        Some(hz) => format!(
            "simulated acceleration low-passed at {} Hz ({LOWPASS_DESCRIPTION}) before its peak and peaks are taken",
            trim_float(hz)
        ),
        None if own_filters => format!(
            "simulated acceleration low-passed ({LOWPASS_DESCRIPTION}) where a case gives its lowpass_hz"
        ),
        None => {
            "none on the simulated acceleration (the measured peaks are filtered; see --lowpass)"
                .to_string()
        }
    };
    if own_filters && report.options.lowpass_hz.is_some() {
        filter.push_str("; a case's own lowpass_hz in its place");
    }
    push_wrapped(&mut out, "filter", &filter);
    out.push('\n');

    let raw_width = if filtered { 11 } else { 0 };
    let _ = writeln!(
        out,
        "{:<lead$}{:^w$}   {:^17}   {:^15}",
        "",
        "peak vertical accel. (m/s²)",
        "error vs measured",
        "peaks front/rear",
        lead = name_width + 8,
        w = raw_width + 27
    );
    let bump_header = if paper_style { "bump (cm)" } else { "bump" };
    let _ = write!(out, "{bump_header:<name_width$}{:<8}", "speed");
    if filtered {
        let _ = write!(out, "{:>11}", "unfiltered");
    }
    let _ = writeln!(
        out,
        "{:>9}{:>8}{:>10}   {:>9}{:>8}   {:>8}{:>7}",
        "bumpsim", "paper", "measured", "bumpsim", "paper", "bumpsim", "paper"
    );
    for row in &report.rows {
        let case = &row.case;
        let _ = write!(
            out,
            "{:<name_width$}{:<8}",
            printable(&case.name()),
            format!("{} km/h", trim_float(case.speed_kmh))
        );
        if filtered {
            let raw = row
                .response
                .lowpass
                .as_ref()
                .map(|a| a.unfiltered_peak.value);
            let _ = write!(out, "{}", or_dash(raw, 11, |v| format!("{v:.3}")));
        }
        let paper_counts = match (case.paper_front_peak_count, case.paper_rear_peak_count) {
            (Some(front), Some(rear)) => format!("{front}/{rear}"),
            (Some(front), None) => format!("{front}/–"),
            (None, Some(rear)) => format!("–/{rear}"),
            (None, None) => "–".to_string(),
        };
        let _ = writeln!(
            out,
            "{:>9.3}{}{:>10.1}   {:>+8.1}%{}   {:>8}{:>7}",
            row.simulated_mps2,
            or_dash(case.paper_simulated_mps2, 8, |v| format!("{v:.1}")),
            case.measured_mps2,
            row.error_pct,
            or_dash(row.paper_error_pct, 8, |v| format!("{v:+.1}%")),
            format!("{}/{}", row.front_peak_count(), row.rear_peak_count()),
            paper_counts,
        );
    }
    let s = &report.summary;
    let lead = name_width + 8 + raw_width + 27 + 3;
    let _ = writeln!(
        out,
        "{:<lead$}{:>8.1}%{}",
        "mean |error|",
        s.mean_abs_error_pct,
        or_dash(s.paper_mean_abs_error_pct, 8, |v| format!("{v:.1}%"))
    );
    let _ = writeln!(
        out,
        "{:<lead$}{:>8.1}%{}",
        "max |error|",
        s.max_abs_error_pct,
        or_dash(s.paper_max_abs_error_pct, 8, |v| format!("{v:.1}%"))
    );

    out.push('\n');
    let bump_note = if paper_style {
        "height × length in cm, the paper's naming; paper: its model and measurement as printed"
    } else {
        "the case's bump preset, label or shape; paper: the paper's model where the case gives it (paper_simulated_mps2), else –"
    };
    let mut notes = vec![
        ("bump:", bump_note.to_string()),
        (
            "error:",
            format!("{ERROR_DEFINITION}, the paper's from its own values (it prints magnitudes)"),
        ),
    ];
    for r in &report.rows {
        if let Some((printed, computed)) = misprinted(r) {
            notes.push((
                "",
                format!(
                    "the paper prints {printed:.1} % for {}; its values give {computed:.1} %",
                    r.case.label(),
                ),
            ));
        }
    }
    notes.push(("peaks:", peak_count_definition()));
    if !table.source.is_empty() {
        notes.push(("source:", printable(&table.source).into_owned()));
    }
    for (label, text) in notes {
        push_wrapped(&mut out, label, &text);
    }
    out
}

/// Table 3 with the non-linear suspension beside the linear one (`bumpsim validate
/// --suspension nonlinear`): per case the measured peak, both models' peaks and errors, and the
/// peak force of each bump stop (`–` when it is not touched).
pub fn suspension_comparison(linear: &ValidationReport, nonlinear: &ValidationReport) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Table 3 with the non-linear suspension (elastic stops, asymmetric damper) beside the linear one"
    );
    let header = format!(
        "{:<19}{:>10}   {:^19}   {:^19}   {:^15}",
        "", "", "linear (paper)", "non-linear", "bump stop kN"
    );
    let _ = writeln!(out, "{}", header.trim_end());
    let _ = writeln!(
        out,
        "{:<11}{:<8}{:>10}   {:>10}{:>9}   {:>10}{:>9}   {:>7}{:>8}",
        "bump (cm)", "speed", "measured", "m/s²", "error", "m/s²", "error", "front", "rear"
    );
    let stop = |row: &CaseResult, front: bool| {
        row.response
            .forces
            .as_ref()
            .map(|f| if front { &f.front } else { &f.rear })
            .filter(|a| !a.bump_stop.contacts.is_empty())
            .map_or("–".to_string(), |a| {
                format!("{:.1}", a.bump_stop.peak_force.value * 1e-3)
            })
    };
    for (a, b) in linear.rows.iter().zip(&nonlinear.rows) {
        let case = &a.case;
        let _ = writeln!(
            out,
            "{:<11}{:<8}{:>10.1}   {:>10.3}{:>+8.1}%   {:>10.3}{:>+8.1}%   {:>7}{:>8}",
            case.bump,
            format!("{} km/h", trim_float(case.speed_kmh)),
            case.measured_mps2,
            a.simulated_mps2,
            a.error_pct,
            b.simulated_mps2,
            b.error_pct,
            stop(b, true),
            stop(b, false),
        );
    }
    let (l, n) = (&linear.summary, &nonlinear.summary);
    let _ = writeln!(
        out,
        "{:<29}   {:>19}%   {:>18.1}%",
        "mean |error|",
        format!("{:.1}", l.mean_abs_error_pct),
        n.mean_abs_error_pct
    );
    let _ = writeln!(
        out,
        "{:<29}   {:>19}%   {:>18.1}%",
        "max |error|",
        format!("{:.1}", l.max_abs_error_pct),
        n.max_abs_error_pct
    );
    out.push('\n');
    push_wrapped(
        &mut out,
        "model:",
        "non-linear: the vehicle's [suspension] section (for the built-in D: estimates, not measurements of the paper's car; see docs/model-and-validation.md)",
    );
    out
}

/// Width of the notes under the table.
const NOTE_WIDTH: usize = 100;

/// `label` in an 8-column margin, then `text` wrapped at word boundaries to [`NOTE_WIDTH`].
fn push_wrapped(out: &mut String, label: &str, text: &str) {
    let mut line = format!("{label:<8}");
    let mut empty = true;
    for word in text.split(' ') {
        if !empty && line.chars().count() + 1 + word.chars().count() > NOTE_WIDTH {
            out.push_str(&line);
            out.push('\n');
            line = " ".repeat(8);
            empty = true;
        }
        if !empty {
            line.push(' ');
        }
        line.push_str(word);
        empty = false;
    }
    out.push_str(line.trim_end());
    out.push('\n');
}

/// Columns of `bumpsim validate --format csv`.
pub const CSV_HEADER: &str = "bump,height_cm,length_cm,speed_kmh,time_step_s,simulated_mps2,unfiltered_simulated_mps2,paper_simulated_mps2,measured_mps2,error_pct,paper_error_pct,paper_printed_error_pct,front_peak_count,rear_peak_count,paper_front_peak_count,paper_rear_peak_count,lowpass_hz";

/// One CSV row per case (the summary is in the table and the JSON report). Empty cells where
/// there is nothing: no filter, no count in the paper.
pub fn csv(report: &ValidationReport) -> String {
    let cell = |v: Option<String>| v.unwrap_or_default();
    let mut out = String::new();
    out.push_str(CSV_HEADER);
    out.push('\n');
    for row in &report.rows {
        let case = &row.case;
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            csv_text(&case.name()),
            case.height_cm
                .unwrap_or(row.scenario.bump.height_m() * 100.0),
            case.length_cm
                .unwrap_or(row.scenario.bump.length_m() * 100.0),
            case.speed_kmh,
            row.response.time_step_s,
            row.simulated_mps2,
            cell(
                row.response
                    .lowpass
                    .as_ref()
                    .map(|a| a.unfiltered_peak.value.to_string())
            ),
            cell(case.paper_simulated_mps2.map(|v| v.to_string())),
            case.measured_mps2,
            row.error_pct,
            cell(row.paper_error_pct.map(|v| v.to_string())),
            cell(case.paper_printed_error_pct.map(|v| v.to_string())),
            row.front_peak_count(),
            row.rear_peak_count(),
            cell(case.paper_front_peak_count.map(|n| n.to_string())),
            cell(case.paper_rear_peak_count.map(|n| n.to_string())),
            cell(row.lowpass_hz.map(|hz| hz.to_string())),
        );
    }
    out
}
