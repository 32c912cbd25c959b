//! The report of `bumpsim check`: one block per vehicle with each check, its verdict and the
//! numbers behind it, or the same as JSON.

use std::fmt::Write;

use crate::model::contact::Wheel;
use crate::model::safety::WarningKind;
use crate::model::scenario::Scenario;
use crate::model::studies::check::{DesignCriteria, SpeedResult, VehicleCheck};
use crate::model::studies::crossing::{Criterion, Crossing, CrossingSpeeds};
use crate::report::{describe_road, trim_float};

/// Where the design speed of a check came from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DesignSpeedFrom {
    /// `--design-speed`.
    Option,
    /// The design speed of the `--bump` preset or file of this name.
    Preset(String),
}

impl DesignSpeedFrom {
    /// `"option"` or `"preset"`, as the JSON report says it.
    pub fn key(&self) -> &'static str {
        match self {
            DesignSpeedFrom::Option => "option",
            DesignSpeedFrom::Preset(_) => "preset",
        }
    }

    /// `--design-speed` or `the design speed of the preset es-crossing-30`.
    pub fn text(&self) -> String {
        match self {
            DesignSpeedFrom::Option => "--design-speed".to_string(),
            DesignSpeedFrom::Preset(name) => {
                format!("the design speed of the bump {}", super::printable(name))
            }
        }
    }
}

/// A crossing in words: `27.3 km/h`, `never up to 50 km/h`, `below 1 km/h`.
pub fn crossing_text(crossing: &Crossing, range_kmh: [f64; 2]) -> String {
    match crossing {
        Crossing::At { from_kmh, .. } => format!("{:.1} km/h", from_kmh),
        Crossing::NeverInRange => format!("never up to {} km/h", trim_float(range_kmh[1])),
        Crossing::BelowRange => format!("at or below {} km/h", trim_float(range_kmh[0])),
    }
}

/// What a criterion is, in words.
pub fn criterion_text(criterion: &Criterion) -> String {
    match criterion {
        Criterion::LiftOff(wheel) => format!("the {} wheel leaving the road", wheel.name()),
        Criterion::StopStrike(wheel) => format!("the {} suspension striking a stop", wheel.name()),
        Criterion::Discomfort(_) => "discomfort".to_string(),
        Criterion::Comfort(b) => format!("the MTVV reaching {} m/s²", trim_float(b.mtvv_mps2)),
    }
}

fn crossings_block(out: &mut String, c: &CrossingSpeeds) {
    let range = c.range_kmh;
    let _ = writeln!(
        out,
        "  crossing speeds (first failure, to {} km/h)",
        trim_float(c.tolerance_kmh)
    );
    let limited = match c.comfortable_up_to.limited_by {
        Some(criterion) => format!("  (limited by {})", criterion_text(&criterion)),
        None => String::new(),
    };
    let up_to = match c.comfortable_up_to.crossing {
        Crossing::At { from_kmh, .. } => format!("{from_kmh:.1} km/h"),
        Crossing::NeverInRange => format!("throughout, to {} km/h", trim_float(range[1])),
        Crossing::BelowRange => format!("not even at {} km/h", trim_float(range[0])),
    };
    let _ = writeln!(
        out,
        "    {:<32}{up_to}{limited}",
        "comfortable and safe up to"
    );
    let pair = |crossings: &[Crossing; 2]| {
        let [front, rear] = crossings.map(|c| crossing_text(&c, range));
        if front == rear && crossings[0].speed_kmh().is_none() {
            front
        } else if front == rear {
            format!("front and rear {front}")
        } else {
            format!("front {front}, rear {rear}")
        }
    };
    let _ = writeln!(
        out,
        "    {:<32}{}",
        "wheel leaves the road",
        pair(&c.lift_off)
    );
    let _ = writeln!(out, "    {:<32}{}", "stop struck", pair(&c.stop_strike));
    let _ = writeln!(
        out,
        "    {:<32}{}",
        format!("peak beyond {:.3} m/s²", c.discomfort_limit_mps2),
        crossing_text(&c.discomfort, range)
    );
    let _ = writeln!(
        out,
        "    {:<32}{}",
        "ISO 2631-1 MTVV reaches",
        comfort_text(c)
    );
}

/// The MTVV boundaries in one line: `0.315 m/s² at 17.1 km/h, 0.5 at 22.2, …; 2 and 2.5 never
/// up to 50 km/h`.
fn comfort_text(c: &CrossingSpeeds) -> String {
    let mut parts = Vec::new();
    let mut never = Vec::new();
    for (i, cc) in c.comfort.iter().enumerate() {
        let b = trim_float(cc.boundary.mtvv_mps2);
        let b = if parts.is_empty() {
            format!("{b} m/s²")
        } else {
            b
        };
        match cc.crossing {
            Crossing::At { from_kmh, .. } => {
                let unit = if i == 0 || parts.is_empty() {
                    " km/h"
                } else {
                    ""
                };
                parts.push(format!("{b} at {from_kmh:.1}{unit}"));
            }
            Crossing::BelowRange => parts.push(format!(
                "{b} at or below {} km/h",
                trim_float(c.range_kmh[0])
            )),
            Crossing::NeverInRange => never.push(trim_float(cc.boundary.mtvv_mps2)),
        }
    }
    let mut text = parts.join(", ");
    if !never.is_empty() {
        let list = match never.as_slice() {
            [one] => one.clone(),
            [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
            [] => String::new(),
        };
        let unit = if parts.is_empty() { " m/s²" } else { "" };
        if !text.is_empty() {
            text.push_str("; ");
        }
        text.push_str(&format!(
            "{list}{unit} never up to {} km/h",
            trim_float(c.range_kmh[1])
        ));
    }
    text
}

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

/// The readable report; `base` is the first vehicle's scenario (the bump and the model
/// options, the same for every vehicle), `preset` the `--bump` name or file.
pub fn table(
    base: &Scenario,
    criteria: &DesignCriteria,
    design_speed_from: &DesignSpeedFrom,
    preset: Option<&str>,
    checks: &[VehicleCheck],
) -> String {
    let mut out = String::new();
    let (design, legal, safe) = (
        trim_float(criteria.design_speed_kmh),
        trim_float(criteria.legal_speed_kmh),
        trim_float(criteria.safety_limit_kmh()),
    );
    let named = preset.map_or(String::new(), |p| {
        format!(" (--bump {})", super::printable(p))
    });
    let _ = writeln!(out, "bump    {}{named}", describe_road(base));
    let _ = writeln!(
        out,
        "speeds  design {design} km/h (from {}), legal {legal} km/h; safety checked every {} km/h up to {safe} km/h, {} tyre",
        design_speed_from.text(),
        trim_float(criteria.speed_step_kmh),
        base.tyre_contact.name()
    );
    let _ = writeln!(
        out,
        "limit   discomfort above {:.3} m/s² ({} g) peak vertical acceleration at the centre of gravity",
        criteria.discomfort_limit_mps2,
        trim_float(criteria.discomfort_limit_mps2 / crate::model::vehicle::GRAVITY_MPS2)
    );
    if let Some(reaction) = criteria.legal_reaction {
        let _ = writeln!(
            out,
            "effect  unpleasant at the legal speed: ISO 2631-1 reaction at least \"{}\" (MTVV ≥ {} m/s²)",
            reaction.label(),
            trim_float(reaction.range_mps2().0)
        );
    }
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
        let reaction = match criteria.legal_reaction {
            None => String::new(),
            Some(_) => format!("; ISO 2631-1: {} (MTVV {:.3} m/s²)", l.band, l.mtvv_mps2),
        };
        let _ = writeln!(
            out,
            "  {:<34}{}  peak {:.3} m/s² {} the limit{reaction}{from}",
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
            format!("wheels on the road up to {safe} km/h"),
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
            format!("no stop struck up to {safe} km/h"),
            verdict(check.suspension_within_travel()),
        );
        if let Some(crossings) = &check.crossings {
            crossings_block(&mut out, crossings);
        }
    }
    out.push_str(&super::lowpass_note(criteria.lowpass_hz));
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
