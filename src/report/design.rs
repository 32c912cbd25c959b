//! The report of `bumpsim design`: the request, the recommendation and why, the feasible
//! designs best first (the Pareto set marked), or what stands in the way; as JSON, or CSV with
//! one row per design.

use std::fmt::Write;

use serde::Serialize;

use crate::error::Result;
use crate::model::road::Lateral;
use crate::model::studies::check::{DesignCriteria, SafetySpeed};
use crate::model::studies::design::{
    Blocker, DesignKey, DesignModel, DesignOutcome, DesignRequest, DesignResult, FreeDimension,
    Margins, MemberResult, Role, WheelResult,
};
use crate::model::vehicle::GRAVITY_MPS2;
use crate::report::types::{BumpReport, CrossingSpeedsReport};
use crate::report::{describe_bump, printable, trim_float};

fn member_role_text(role: Role, straddle: bool) -> String {
    let text = role_text(role);
    if straddle {
        format!("{text}, straddling")
    } else {
        text
    }
}

fn role_text(role: Role) -> String {
    match role {
        Role::Calmed => "calmed".to_string(),
        Role::Through {
            comfortable_kmh: Some(v),
        } => format!("through at {} km/h", trim_float(v)),
        Role::Through { .. } => "through".to_string(),
        Role::Emergency { response_kmh } => {
            format!("emergency at {} km/h", trim_float(response_kmh))
        }
    }
}

fn dimension_name(d: &FreeDimension) -> String {
    d.key.name()
}

/// A dimension's value with its unit: `1.4 m`, or `1:4` for a side ramp.
fn value_text(key: DesignKey, v: f64) -> String {
    match key {
        DesignKey::SideRamp => format!("1:{}", trim_float(v)),
        _ => format!("{} m", trim_float(v)),
    }
}

/// How a design lies across the road, in words: `cushion 1.4 m wide (side ramps 1:4)`.
fn across(lateral: &Lateral) -> String {
    match *lateral {
        Lateral::FullWidth => "full width".to_string(),
        Lateral::Cushion {
            plateau_width_m,
            side_ramp_ratio,
        } => format!(
            "cushion {} m wide (side ramps 1:{})",
            trim_float(plateau_width_m),
            trim_float(side_ramp_ratio)
        ),
        Lateral::OneSided { side } => format!("one-sided ({} side)", side.name()),
    }
}

/// The model line of the full vehicle's report: the layout, what is searched in it, the offset.
fn model_line(request: &DesignRequest) -> Option<String> {
    let DesignModel::Full { lateral, offset_m } = request.model else {
        return None;
    };
    let searched: Vec<String> = request
        .free
        .iter()
        .filter(|d| d.key.is_lateral())
        .map(|d| d.key.name())
        .collect();
    let layout = match lateral {
        Lateral::Cushion {
            plateau_width_m,
            side_ramp_ratio,
        } => {
            let width = if searched.iter().any(|n| n == "cushion width") {
                "searched".to_string()
            } else {
                format!("{} m", trim_float(plateau_width_m))
            };
            let side = if searched.iter().any(|n| n == "side ramp") {
                "searched".to_string()
            } else {
                format!("1:{}", trim_float(side_ramp_ratio))
            };
            format!("a cushion (plateau width {width}, side ramps {side})")
        }
        other => format!("a {} bump", across(&other)),
    };
    Some(format!(
        "model     full vehicle over {layout}, offset {} m; each axle's criteria from the worse of its two wheels",
        trim_float(offset_m)
    ))
}

/// One line per vehicle of a full-vehicle design: where each wheel crosses the bump, its least
/// load, and the wheels behind a failed criterion.
fn wheel_line(out: &mut String, v: &MemberResult) {
    let Some(wheels) = &v.wheels else {
        return;
    };
    let road: Vec<String> = wheels
        .iter()
        .map(|w| {
            format!(
                "{} {}",
                w.wheel.short().to_uppercase(),
                if w.misses_bump() {
                    "–".to_string()
                } else {
                    format!("{:.0} mm", w.bump_height_m * 1e3)
                }
            )
        })
        .collect();
    let loads: Vec<String> = wheels
        .iter()
        .map(|w| format!("{:.2}", w.min_load_ratio))
        .collect();
    let mut line = format!(
        "    wheels: bump met {} (– misses it); least load / static {}",
        road.join(", "),
        loads.join("/")
    );
    for (criterion, corners) in v.wheel_reasons() {
        let from = |w: &WheelResult| match criterion {
            crate::model::studies::design::Criterion::WheelsOnRoad => w.lift_off_from_kmh,
            _ => w.stop_strike_from_kmh,
        };
        let named: Vec<String> = corners
            .iter()
            .filter_map(|c| wheels.iter().find(|w| w.wheel == *c))
            .map(|w| format!("{} {}", w.wheel.short().to_uppercase(), opt_kmh(from(w))))
            .collect();
        let _ = match criterion {
            crate::model::studies::design::Criterion::Straddle => write!(
                line,
                "; meets the cushion: {}",
                corners
                    .iter()
                    .map(|c| c.short().to_uppercase())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            crate::model::studies::design::Criterion::WheelsOnRoad => {
                write!(line, "; off the road: {}", named.join(", "))
            }
            _ => write!(line, "; stop struck: {}", named.join(", ")),
        };
    }
    let _ = writeln!(out, "{line}");
}

fn criteria_lines(out: &mut String, request: &DesignRequest) {
    let criteria = &request.criteria;
    let (design, legal) = (
        trim_float(criteria.design_speed_kmh),
        trim_float(criteria.legal_speed_kmh),
    );
    let _ = writeln!(
        out,
        "comfort   peak vertical acceleration at most {:.3} m/s² ({} g) at the design speed {design} km/h (or the vehicle's own speed)",
        criteria.discomfort_limit_mps2,
        trim_float(criteria.discomfort_limit_mps2 / GRAVITY_MPS2)
    );
    let _ = match criteria.legal_reaction {
        None => writeln!(
            out,
            "effect    calmed vehicles' peak beyond the limit at the legal speed {legal} km/h"
        ),
        Some(r) => writeln!(
            out,
            "effect    calmed vehicles' ISO 2631-1 reaction at the legal speed {legal} km/h at least \"{}\" (MTVV ≥ {} m/s²)",
            r.label(),
            trim_float(r.range_mps2().0)
        ),
    };
    let _ = writeln!(
        out,
        "safety    no wheel off the road, no stop struck, every {} km/h up to {}; {} tyre",
        trim_float(criteria.speed_step_kmh),
        match criteria.safety_speed {
            SafetySpeed::Design => "each vehicle's comfort speed",
            SafetySpeed::Legal => "the legal speed (or a vehicle's own speed above it)",
        },
        request.template.tyre_contact.name()
    );
}

fn opt_kmh(v: Option<f64>) -> String {
    v.map_or("-".to_string(), |v| format!("{} km/h", trim_float(v)))
}

fn vehicle_table(out: &mut String, vehicles: &[MemberResult]) {
    let _ = writeln!(
        out,
        "  {:<14} {:<22} {:>11} {:>11} {:>10} {:>9} {:>10} {:>10} {:>13}  fails",
        "vehicle",
        "role",
        "peak comf.",
        "peak legal",
        "MTVV legal",
        "min load",
        "lift-off",
        "stop",
        "comfortable ≤"
    );
    for v in vehicles {
        let fails: Vec<&str> = v.fails.iter().map(|c| c.describe()).collect();
        let _ = writeln!(
            out,
            "  {:<14} {:<22} {:>11} {:>11} {:>10} {:>9} {:>10} {:>10} {:>13}  {}",
            printable(&v.vehicle),
            role_text(v.role),
            format!("{:.2} m/s²", v.peak_at_comfort_speed_mps2),
            format!("{:.2} m/s²", v.peak_at_legal_speed_mps2),
            format!("{:.2}", v.mtvv_at_legal_speed_mps2),
            format!("{:.0} %", v.min_load_ratio * 100.0),
            opt_kmh(v.lift_off_from_kmh),
            opt_kmh(v.stop_strike_from_kmh),
            comfortable_up_to(v),
            if fails.is_empty() {
                "none".to_string()
            } else {
                fails.join("; ")
            }
        );
        wheel_line(out, v);
    }
}

/// The speed up to which the crossing is comfortable and safe, from the crossing speeds.
fn comfortable_up_to(v: &MemberResult) -> String {
    use crate::model::studies::crossing::Crossing;
    let Some(c) = v.crossings.as_ref() else {
        return "-".to_string();
    };
    match c.comfortable_up_to.crossing {
        Crossing::At { from_kmh, .. } => format!("{from_kmh:.1} km/h"),
        Crossing::BelowRange => format!("< {} km/h", trim_float(c.range_kmh[0])),
        Crossing::NeverInRange => format!("> {} km/h", trim_float(c.range_kmh[1])),
    }
}

fn margin_text(m: f64) -> String {
    format!("{:+.0} %", m * 100.0)
}

/// The readable report; `top` feasible designs listed (0: all).
pub fn table(request: &DesignRequest, outcome: &DesignOutcome, top: usize) -> String {
    let mut out = String::new();
    let free: Vec<String> = request
        .free
        .iter()
        .map(|d| {
            let (min, max) = (value_text(d.key, d.min), value_text(d.key, d.max));
            format!(
                "{} {}–{} ({} values)",
                dimension_name(d),
                min.trim_end_matches(" m"),
                max,
                d.steps
            )
        })
        .collect();
    let fixed: Vec<String> = request
        .fixed
        .iter()
        .map(|(k, v)| {
            format!(
                "{} {} m",
                k.as_str().trim_end_matches("_m").replace('_', " "),
                trim_float(*v)
            )
        })
        .collect();
    let _ = writeln!(
        out,
        "family    {}{}{}",
        request.shape.name(),
        if request.shape == crate::model::road::inputs::Shape::FlatTop {
            format!(" ({} ramps)", request.ramp_shape.name())
        } else {
            String::new()
        },
        if fixed.is_empty() {
            String::new()
        } else {
            format!(", {}", fixed.join(", "))
        }
    );
    let _ = writeln!(
        out,
        "searched  {}: {} designs{}",
        free.join(" × "),
        outcome.designs.len(),
        if outcome.skipped > 0 {
            format!(
                " ({} more combinations outside the shape's limits skipped)",
                outcome.skipped
            )
        } else {
            String::new()
        }
    );
    let fleet: Vec<String> = request
        .fleet
        .iter()
        .map(|m| {
            format!(
                "{} ({})",
                printable(&m.vehicle.name),
                member_role_text(m.role, m.straddle)
            )
        })
        .collect();
    let _ = writeln!(out, "fleet     {}", fleet.join(", "));
    if let Some(line) = model_line(request) {
        let _ = writeln!(out, "{line}");
    }
    criteria_lines(&mut out, request);
    let feasible = outcome.feasible_ranked();
    match outcome.recommendation() {
        Some(best) => {
            let _ = writeln!(
                out,
                "\nrecommended  {}{}",
                describe_bump(&best.bump, request.template.profile),
                match request.model {
                    DesignModel::Full { .. } => format!(", {}", across(&best.lateral)),
                    DesignModel::Half => String::new(),
                }
            );
            let _ = writeln!(out, "  why: {}", outcome.reason);
            vehicle_table(&mut out, &best.vehicles);
            let shown = if top == 0 {
                feasible.len()
            } else {
                top.min(feasible.len())
            };
            let _ = writeln!(
                out,
                "\nfeasible designs: {} of {}{}; * = on the Pareto front (no other is better in every margin)",
                feasible.len(),
                outcome.designs.len(),
                if shown < feasible.len() {
                    format!(", best {shown} shown (--top 0 for all)")
                } else {
                    String::new()
                }
            );
            let names: Vec<String> = request
                .free
                .iter()
                .map(|d| format!("{:>12}", format!("{} {}", dimension_name(d), d.key.unit())))
                .collect();
            let _ = writeln!(
                out,
                "    {}  {:>8} {:>8} {:>8} {:>9}",
                names.join(" "),
                "comfort",
                "effect",
                "grip",
                "smallest"
            );
            for d in feasible.iter().take(shown) {
                design_row(&mut out, d);
            }
        }
        None => {
            let _ = writeln!(out, "\nno feasible design: {}", outcome.reason);
            let _ = writeln!(out, "  designs meeting each criterion for every vehicle:");
            for b in &outcome.blockers {
                let _ = writeln!(
                    out,
                    "    {:<34} {:>5} of {}{}",
                    b.criterion.describe(),
                    b.designs_meeting,
                    outcome.designs.len(),
                    if b.always_failed_by.is_empty() {
                        String::new()
                    } else {
                        format!("  (never met by {})", b.always_failed_by.join(", "))
                    }
                );
            }
        }
    }
    out
}

fn design_row(out: &mut String, d: &DesignResult) {
    let values: Vec<String> = d
        .values
        .iter()
        .map(|v| format!("{:>12}", trim_float(*v)))
        .collect();
    let _ = writeln!(
        out,
        "  {} {}  {:>8} {:>8} {:>8} {:>9}",
        if d.pareto { '*' } else { ' ' },
        values.join(" "),
        margin_text(d.margins.comfort),
        d.margins.effect.map_or("-".to_string(), margin_text),
        margin_text(d.margins.grip),
        margin_text(d.margins.smallest())
    );
}

/// One design in the JSON report.
#[derive(Debug, Clone, Serialize)]
struct DesignJson<'a> {
    bump: BumpReport<'a>,
    #[serde(skip_serializing_if = "Option::is_none")]
    lateral: Option<&'a Lateral>,
    values: &'a [f64],
    feasible: bool,
    pareto: bool,
    margins: &'a Margins,
    smallest_margin: f64,
    vehicles: Vec<MemberJson<'a>>,
}

/// One vehicle over one design in the JSON report: its results, and for the designs on the
/// Pareto front its crossing speeds in the form of `check`'s.
#[derive(Debug, Clone, Serialize)]
struct MemberJson<'a> {
    #[serde(flatten)]
    result: &'a MemberResult,
    comfortable_up_to_kmh: Option<f64>,
    crossing_speeds: Option<CrossingSpeedsReport>,
}

/// What `bumpsim design --format json` prints.
#[derive(Debug, Clone, Serialize)]
struct DesignReport<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    model: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    lateral: Option<Lateral>,
    #[serde(skip_serializing_if = "Option::is_none")]
    offset_m: Option<f64>,
    shape: &'static str,
    ramp_shape: &'static str,
    fixed: serde_json::Map<String, serde_json::Value>,
    free: &'a [FreeDimension],
    criteria: &'a DesignCriteria,
    fleet: Vec<FleetJson<'a>>,
    feasible: usize,
    recommended: Option<usize>,
    reason: &'a str,
    skipped: usize,
    blockers: &'a [Blocker],
    designs: Vec<DesignJson<'a>>,
}

#[derive(Debug, Clone, Serialize)]
struct FleetJson<'a> {
    vehicle: &'a str,
    #[serde(flatten)]
    role: Role,
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    straddle: bool,
}

/// The JSON report.
pub fn json(request: &DesignRequest, outcome: &DesignOutcome) -> Result<String> {
    let (model, lateral, offset_m) = match request.model {
        DesignModel::Half => (None, None, None),
        DesignModel::Full { lateral, offset_m } => (Some("full"), Some(lateral), Some(offset_m)),
    };
    let full = model.is_some();
    let report = DesignReport {
        model,
        lateral,
        offset_m,
        shape: request.shape.name(),
        ramp_shape: request.ramp_shape.name(),
        fixed: request
            .fixed
            .iter()
            .map(|(k, v)| (k.as_str().to_string(), serde_json::json!(v)))
            .collect(),
        free: &request.free,
        criteria: &request.criteria,
        fleet: request
            .fleet
            .iter()
            .map(|m| FleetJson {
                vehicle: &m.vehicle.name,
                role: m.role,
                straddle: m.straddle,
            })
            .collect(),
        feasible: outcome.designs.iter().filter(|d| d.feasible).count(),
        recommended: outcome.recommended,
        reason: &outcome.reason,
        skipped: outcome.skipped,
        blockers: &outcome.blockers,
        designs: outcome
            .designs
            .iter()
            .map(|d| DesignJson {
                bump: BumpReport::new(&d.bump, request.template.profile),
                lateral: full.then_some(&d.lateral),
                values: &d.values,
                feasible: d.feasible,
                pareto: d.pareto,
                margins: &d.margins,
                smallest_margin: d.margins.smallest(),
                vehicles: d
                    .vehicles
                    .iter()
                    .map(|v| MemberJson {
                        result: v,
                        comfortable_up_to_kmh: v
                            .crossings
                            .as_ref()
                            .and_then(|c| c.comfortable_up_to_kmh()),
                        crossing_speeds: v.crossings.as_ref().map(CrossingSpeedsReport::new),
                    })
                    .collect(),
            })
            .collect(),
    };
    crate::finite::ensure_finite("the design report", &report)?;
    Ok(super::json::to_text(&report))
}

/// A criterion's key, as JSON writes it (`wheels-on-road`).
fn criterion_key(c: crate::model::studies::design::Criterion) -> String {
    serde_json::to_value(c)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// A CSV field, quoted when it holds a separator, a quote or a line break (RFC 4180).
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r', ';', ':']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The CSV report: one row per design in grid order, the free values first, then the verdict,
/// the margins and the criteria each vehicle fails (`C:effect;E:comfort`).
pub fn csv(request: &DesignRequest, outcome: &DesignOutcome) -> String {
    let mut out = String::new();
    let names: Vec<&str> = request.free.iter().map(|d| d.key.as_str()).collect();
    let full = request.model != DesignModel::Half;
    let _ = writeln!(
        out,
        "{},feasible,pareto,recommended,comfort_margin,effect_margin,grip_margin,smallest_margin,fails{}",
        names.join(","),
        if full {
            ",model,wheel_fails,straddling"
        } else {
            ""
        }
    );
    for (i, d) in outcome.designs.iter().enumerate() {
        let values: Vec<String> = d.values.iter().map(|v| v.to_string()).collect();
        let fails: Vec<String> = d
            .vehicles
            .iter()
            .flat_map(|v| {
                v.fails
                    .iter()
                    .map(move |c| format!("{}:{}", csv_field(&v.vehicle), criterion_key(*c)))
            })
            .collect();
        let extra = if full {
            let wheel_fails: Vec<String> = d
                .vehicles
                .iter()
                .flat_map(|v| {
                    v.wheel_reasons().into_iter().flat_map(move |(c, corners)| {
                        corners.into_iter().map(move |corner| {
                            format!(
                                "{}:{}:{}",
                                csv_field(&v.vehicle),
                                corner.name(),
                                criterion_key(c)
                            )
                        })
                    })
                })
                .collect();
            let straddling: Vec<String> = d
                .vehicles
                .iter()
                .flat_map(|v| {
                    v.wheels
                        .iter()
                        .flatten()
                        .filter(|w| w.misses_bump())
                        .map(move |w| format!("{}:{}", csv_field(&v.vehicle), w.wheel.name()))
                })
                .collect();
            format!(",full,{},{}", wheel_fails.join(";"), straddling.join(";"))
        } else {
            String::new()
        };
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{}{extra}",
            values.join(","),
            d.feasible,
            d.pareto,
            outcome.recommended == Some(i),
            d.margins.comfort,
            d.margins.effect.map_or(String::new(), |e| e.to_string()),
            d.margins.grip,
            d.margins.smallest(),
            fails.join(";")
        );
    }
    out
}
