//! The report of `bumpsim check`: one block per vehicle with each check, its verdict and the
//! numbers behind it, or the same as JSON.

use std::fmt::Write;

use crate::model::contact::Wheel;
use crate::model::road::{Bump, ProfileMode};
use crate::model::safety::WarningKind;
use crate::model::studies::check::{DesignCriteria, SpeedResult, VehicleCheck};
use crate::report::{describe_bump, trim_float};

fn verdict(pass: bool) -> &'static str {
    if pass { "pass" } else { "FAIL" }
}

fn stop_text(stop: Option<(Wheel, WarningKind, f64)>) -> String {
    match stop {
        None => "none".to_string(),
        Some((wheel, kind, excess)) => format!(
            "{} {} stop, {:.1} mm beyond",
            wheel.name(),
            match kind {
                WarningKind::ReboundStop => "rebound",
                _ => "bump",
            },
            excess * 1e3
        ),
    }
}

fn wheels_text(result: &SpeedResult) -> String {
    let wheels = result.airborne_wheels();
    if wheels.is_empty() {
        return "both wheels on the road".to_string();
    }
    wheels
        .iter()
        .map(|w| {
            format!(
                "{} off the road {:.1} ms",
                w.name(),
                result.airborne_s[*w as usize] * 1e3
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The readable report.
pub fn table(
    bump: &Bump,
    profile: ProfileMode,
    criteria: &DesignCriteria,
    checks: &[VehicleCheck],
) -> String {
    let mut out = String::new();
    let (design, legal) = (
        trim_float(criteria.design_speed_kmh),
        trim_float(criteria.legal_speed_kmh),
    );
    let _ = writeln!(out, "bump    {}", describe_bump(bump, profile));
    let _ = writeln!(
        out,
        "speeds  design {design} km/h, legal {legal} km/h; safety checked every {} km/h up to {legal} km/h, {} tyre",
        trim_float(criteria.speed_step_kmh),
        criteria.tyre_contact.name()
    );
    let _ = writeln!(
        out,
        "limit   discomfort above {:.3} m/s² ({} g) peak vertical acceleration at the centre of gravity",
        criteria.discomfort_limit_mps2,
        trim_float(criteria.discomfort_limit_mps2 / crate::model::vehicle::GRAVITY_MPS2)
    );
    let limit = criteria.discomfort_limit_mps2;
    for check in checks {
        let (d, l) = (&check.at_design_speed, &check.at_legal_speed);
        let _ = writeln!(out, "\nvehicle {}", super::printable(&check.vehicle));
        let _ = writeln!(
            out,
            "  {:<34}{}  peak {:.3} m/s² {} the limit; ISO 2631-1: {} (MTVV {:.3} m/s²)",
            format!("comfortable at {design} km/h"),
            verdict(check.comfortable_at_design_speed),
            d.peak_acceleration_mps2,
            if d.peak_acceleration_mps2 <= limit {
                "within"
            } else {
                "beyond"
            },
            d.band,
            d.mtvv_mps2
        );
        let from = match check.discomfort_from_kmh {
            Some(v) => format!("; beyond the limit from {} km/h", trim_float(v)),
            None => String::new(),
        };
        let _ = writeln!(
            out,
            "  {:<34}{}  peak {:.3} m/s² {} the limit{from}",
            format!("unpleasant at {legal} km/h"),
            verdict(check.unpleasant_at_legal_speed),
            l.peak_acceleration_mps2,
            if l.peak_acceleration_mps2 > limit {
                "beyond"
            } else {
                "within"
            },
        );
        let lift = match check.lift_off_from_kmh {
            None => format!("at {legal} km/h: {}", wheels_text(l)),
            Some(v) => {
                let first = speed_checked(check, v);
                format!(
                    "from {} km/h ({}); at {legal} km/h: {}",
                    trim_float(v),
                    wheels_text(first),
                    wheels_text(l)
                )
            }
        };
        let _ = writeln!(
            out,
            "  {:<34}{}  {lift}",
            format!("wheels on the road up to {legal} km/h"),
            verdict(check.wheels_stay_on_the_road()),
        );
        let stops = match check.stop_strike_from_kmh {
            None => {
                let tightest = check
                    .speeds
                    .iter()
                    .min_by(|a, b| a.stop_margin_m.total_cmp(&b.stop_margin_m))
                    .expect("at least one speed");
                format!(
                    "smallest margin to a stop {:.1} mm, at {} km/h",
                    tightest.stop_margin_m * 1e3,
                    trim_float(tightest.speed_kmh)
                )
            }
            Some(v) => {
                let first = speed_checked(check, v);
                format!(
                    "from {} km/h ({}); at {legal} km/h: {}",
                    trim_float(v),
                    stop_text(first.worst_stop),
                    stop_text(l.worst_stop)
                )
            }
        };
        let _ = writeln!(
            out,
            "  {:<34}{}  {stops}",
            format!("no stop struck up to {legal} km/h"),
            verdict(check.suspension_within_travel()),
        );
    }
    let failed: Vec<String> = checks
        .iter()
        .filter(|c| !c.passes())
        .map(|c| super::printable(&c.vehicle).into_owned())
        .collect();
    if failed.is_empty() {
        let _ = writeln!(out, "\nresult  every check passes for every vehicle");
    } else {
        let _ = writeln!(
            out,
            "\nresult  FAIL for {} of {} vehicles ({})",
            failed.len(),
            checks.len(),
            failed.join(", ")
        );
    }
    out
}

/// The record of a speed the check ran at (every speed it reports comes from its own list).
fn speed_checked(check: &VehicleCheck, speed_kmh: f64) -> &SpeedResult {
    check
        .speeds
        .iter()
        .find(|s| (s.speed_kmh - speed_kmh).abs() < 1e-9)
        .expect("a checked speed")
}
