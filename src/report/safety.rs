//! Safety and comfort for the command line: the sections of the readable tables (the JSON keys
//! are [`crate::report::types::SafetyReport`] and [`crate::report::types::ComfortReport`]).

use std::fmt::Write;

use crate::model::assess::Assessment;
use crate::model::contact::TyreContact;
use crate::model::forces::{StopRecord, SuspensionForces};
use crate::model::response::Response;
use crate::model::safety::{TravelLimit, WheelSafety};
use crate::model::scenario::Scenario;

fn ratio_at(w: &WheelSafety, min: bool) -> String {
    let (ratio, peak) = if min {
        (w.min_load_ratio, w.min_load)
    } else {
        (w.max_load_ratio, w.max_load)
    };
    format!("{ratio:.2} × static at {:.3} s", peak.time_s)
}

fn off_road(w: &WheelSafety) -> String {
    if w.airborne.is_empty() {
        "never".to_string()
    } else {
        format!(
            "{:.1} ms in {} stretch{}",
            w.airborne_s * 1e3,
            w.airborne.len(),
            if w.airborne.len() == 1 { "" } else { "es" }
        )
    }
}

fn travel_used(limit: &TravelLimit) -> String {
    format!(
        "{:.1} of {:.0} mm{}",
        limit.peak.value.max(0.0) * 1e3,
        limit.travel_m * 1e3,
        if limit.hit() { " STRUCK" } else { "" }
    )
}

fn stop_cell(stop: &StopRecord) -> String {
    if stop.contacts.is_empty() {
        return "not touched".to_string();
    }
    format!(
        "{:.1} kN, {:.1} ms, {:.0} J",
        stop.peak_force.value * 1e-3,
        stop.contact_s * 1e3,
        stop.energy_absorbed_j
    )
}

/// The non-linear suspension's rows: each stop's peak force, time in contact and the energy it
/// took in, and the dampers' peak forces.
fn suspension_rows(out: &mut String, forces: &SuspensionForces) {
    let (f, r) = (&forces.front, &forces.rear);
    let rows = [
        (
            "bump stop (peak, contact, in)",
            stop_cell(&f.bump_stop),
            stop_cell(&r.bump_stop),
        ),
        (
            "rebound stop",
            stop_cell(&f.rebound_stop),
            stop_cell(&r.rebound_stop),
        ),
        (
            "stop strike threshold",
            format!("{:.1} kN", f.bump_stop.strike_force_n * 1e-3),
            format!("{:.1} kN", r.bump_stop.strike_force_n * 1e-3),
        ),
        (
            "damper peak compr./rebound",
            format!(
                "{:.2} / {:.2} kN",
                f.damper.peak_compression_force.value * 1e-3,
                f.damper.peak_rebound_force.value * 1e-3
            ),
            format!(
                "{:.2} / {:.2} kN",
                r.damper.peak_compression_force.value * 1e-3,
                r.damper.peak_rebound_force.value * 1e-3
            ),
        ),
    ];
    let _ = writeln!(
        out,
        "non-linear suspension: elastic stops past the travels, the vehicle's damper"
    );
    for (label, front, rear) in rows {
        let _ = writeln!(out, "{label:<26}{front:>28}{rear:>28}");
    }
}

/// The safety and comfort sections of the `bumpsim run` table.
pub fn run_table(response: &Response, assessment: &Assessment) -> String {
    let s = &assessment.safety;
    let c = &assessment.comfort;
    let mut out = String::new();
    let model = match response.tyre_contact {
        TyreContact::Linear => "linear tyre (the paper's)",
        TyreContact::Unilateral => "unilateral tyre (pushes, never pulls)",
    };
    let _ = writeln!(
        out,
        "\ntyres and suspension, {model}; static load front {:.0} N, rear {:.0} N",
        s.front.static_load_n, s.rear.static_load_n
    );
    let _ = writeln!(out, "{:<26}{:>28}{:>28}", "", "front", "rear");
    let rows: [(&str, String, String); 5] = [
        (
            "smallest tyre load",
            ratio_at(&s.front, true),
            ratio_at(&s.rear, true),
        ),
        (
            "largest tyre load",
            ratio_at(&s.front, false),
            ratio_at(&s.rear, false),
        ),
        ("wheel off the road", off_road(&s.front), off_road(&s.rear)),
        (
            "bump travel used",
            travel_used(&s.front.bump_stop),
            travel_used(&s.rear.bump_stop),
        ),
        (
            "rebound travel used",
            travel_used(&s.front.rebound_stop),
            travel_used(&s.rear.rebound_stop),
        ),
    ];
    for (label, front, rear) in rows {
        let _ = writeln!(out, "{label:<26}{front:>28}{rear:>28}");
    }
    if let Some(forces) = &response.forces {
        suspension_rows(&mut out, forces);
    }
    let warnings = s.warnings();
    if warnings.is_empty() {
        let _ = writeln!(
            out,
            "both wheels stay on the road and both suspensions within their travel"
        );
    } else {
        for warning in &warnings {
            let _ = writeln!(out, "WARNING {warning}");
        }
        if response.tyre_contact == TyreContact::Linear && s.any_airborne() {
            let _ = writeln!(
                out,
                "        the linear tyre pulls the wheel down while it is off the road, so the model is not valid there; --tyre-contact unilateral lets it fly"
            );
        }
        if s.any_stop_hit() && response.forces.is_none() {
            let _ = writeln!(
                out,
                "        the model has no stops: past a stop its numbers are those of a car with unlimited travel (travel from the vehicle file, default {} m bump, {} m rebound)",
                crate::model::vehicle::DEFAULT_BUMP_TRAVEL_M,
                crate::model::vehicle::DEFAULT_REBOUND_TRAVEL_M
            );
        }
    }
    let _ = writeln!(
        out,
        "\ncomfort, ISO 2631-1 (Wk-weighted vertical acceleration at the centre of gravity)"
    );
    let _ = writeln!(
        out,
        "{:<26}{:>14}  over the {:.2} s run",
        "weighted r.m.s.",
        format!("{:.3} m/s²", c.weighted_rms_mps2),
        c.duration_s
    );
    let _ = writeln!(
        out,
        "{:<26}{:>14}  largest 1 s running r.m.s., ending at {:.3} s",
        "MTVV",
        format!("{:.3} m/s²", c.mtvv.value),
        c.mtvv.time_s
    );
    let _ = writeln!(out, "{:<26}{:>14}", "VDV", format!("{:.3} m/s^1.75", c.vdv));
    let _ = writeln!(
        out,
        "{:<26}{:>14}  peak {:.3} m/s² at {:.3} s{}",
        "crest factor",
        format!("{:.2}", c.crest_factor),
        c.weighted_peak.value,
        c.weighted_peak.time_s,
        if c.crest_factor > 9.0 {
            " (above 9: read the MTVV and VDV, not the r.m.s.)"
        } else {
            ""
        }
    );
    let _ = writeln!(
        out,
        "{:<26}{}  (Annex C, read from the MTVV)",
        "comfort", c.band
    );
    if response.time_step_s > crate::model::scenario::DEFAULT_TIME_STEP_S {
        let _ = writeln!(
            out,
            "        a time step above 1 ms weights the top of the band (near 80 Hz) less accurately than ISO 8041 asks"
        );
    }
    out
}

/// The safety and comfort block printed under the `bumpsim compare` table.
pub fn compare_table(results: &[(Scenario, Response, Assessment)]) -> String {
    let mut out = String::new();
    let Some((_, first, _)) = results.first() else {
        return out;
    };
    let _ = writeln!(
        out,
        "\nsafety and comfort, {} tyre",
        first.tyre_contact.name()
    );
    let _ = writeln!(
        out,
        "{:<8}{:>16}{:>18}{:>20}{:>20}{:>8}  ISO 2631-1 comfort",
        "vehicle",
        "min load F/R",
        "off road F/R ms",
        "bump margin F/R mm",
        "rebound marg. F/R",
        "MTVV",
    );
    for (scenario, _, a) in results {
        let s = &a.safety;
        let name: String = super::printable(&scenario.vehicle.name)
            .chars()
            .take(7)
            .collect();
        let _ = writeln!(
            out,
            "{:<8}{:>16}{:>18}{:>20}{:>20}{:>8.3}  {}",
            name,
            format!(
                "{:.2} / {:.2}",
                s.front.min_load_ratio, s.rear.min_load_ratio
            ),
            format!(
                "{:.1} / {:.1}",
                s.front.airborne_s * 1e3,
                s.rear.airborne_s * 1e3
            ),
            format!(
                "{:.1} / {:.1}",
                s.front.bump_stop.margin_m * 1e3,
                s.rear.bump_stop.margin_m * 1e3
            ),
            format!(
                "{:.1} / {:.1}",
                s.front.rebound_stop.margin_m * 1e3,
                s.rear.rebound_stop.margin_m * 1e3
            ),
            a.comfort.mtvv.value,
            a.comfort.band
        );
    }
    let _ = writeln!(
        out,
        "min load as a share of the static load (below 0: the wheel leaves the road); margins left to the stops, negative when struck"
    );
    if results.iter().any(|(_, r, _)| r.forces.is_some()) {
        let _ = writeln!(
            out,
            "non-linear suspension: a negative margin is how far into the elastic stop; a strike is counted by the stop's force (`run` shows it)"
        );
    }
    out
}
