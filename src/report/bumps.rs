//! `bumpsim bumps`: the built-in bump presets and the bump shapes with their inputs, both
//! generated from the same lists the library offers ([`crate::bumps::builtin_bumps`],
//! [`Shape::inputs`]).

use std::fmt::Write;

use serde_json::{Value, json};

use crate::bumps::builtin_bumps;
use crate::model::road::ProfileMode;
use crate::model::road::{InputKey, InputKind, Shape};
use crate::report::trim_float;
use crate::report::types::BumpReport;

/// The readable list; `flag` names each shape input as the command line takes it.
pub fn table(flag: fn(InputKey) -> &'static str) -> String {
    let mut out = String::from("bump presets (bumpsim run --bump NAME)\n");
    let presets = builtin_bumps();
    let width = presets.iter().map(|p| p.name.len()).max().unwrap_or(0);
    let _ = writeln!(
        out,
        "{:<width$}  {:<9} {:>8} {:>8}  {:>7}  description",
        "name", "shape", "length", "height", "design"
    );
    for preset in &presets {
        let design = preset
            .design_speed_kmh
            .map(|v| format!("{} km/h", trim_float(v)))
            .unwrap_or_else(|| "–".to_string());
        let _ = writeln!(
            out,
            "{:<width$}  {:<9} {:>6} m {:>6} m  {:>7}  {}",
            preset.name,
            if preset.lateral.is_full_width() {
                preset.bump.shape().name()
            } else {
                preset.lateral.name()
            },
            trim_float((preset.bump.length_m() * 1e3).round() / 1e3),
            trim_float((preset.bump.height_m() * 1e4).round() / 1e4),
            design,
            preset.description
        );
    }
    out.push_str("\nshapes (bumpsim run --shape NAME)\n");
    for shape in Shape::ALL {
        let _ = writeln!(out, "{:<10} {}", shape.name(), shape.description());
        for input in shape.inputs() {
            let default = match input.kind {
                InputKind::Length { default_m, .. } => {
                    format!("default {} {}, ", trim_float(default_m), input.unit)
                }
                InputKind::Choice { default, .. } => format!("default {default}; "),
                InputKind::File => String::new(),
            };
            let _ = writeln!(
                out,
                "{:<10}   {:<17} {default}{}",
                "",
                flag(input.key),
                input.range
            );
        }
    }
    out
}

/// `{ "presets": [...], "shapes": [...] }`: each preset with its name, description, source,
/// design speed and bump (as in the run report); each shape with its inputs (key, flag, unit,
/// default, range), `flag` naming each input as the command line takes it.
pub fn json(flag: fn(InputKey) -> &'static str) -> Value {
    let presets: Vec<Value> = builtin_bumps()
        .iter()
        .map(|p| {
            json!({
                "name": p.name,
                "description": p.description,
                "source": p.source,
                "design_speed_kmh": p.design_speed_kmh,
                "bump": BumpReport::new(&p.bump, ProfileMode::Exact),
                "lateral": p.lateral,
            })
        })
        .collect();
    let shapes: Vec<Value> = Shape::ALL
        .iter()
        .map(|shape| {
            let inputs: Vec<Value> = shape
                .inputs()
                .iter()
                .map(|input| {
                    let mut value = json!({
                        "key": input.key,
                        "flag": flag(input.key),
                        "unit": input.unit,
                        "range": input.range,
                    });
                    let details = match input.kind {
                        InputKind::Length {
                            default_m,
                            min_m,
                            min_inclusive,
                            max_m,
                        } => json!({
                            "kind": "length",
                            "default": default_m,
                            "min": min_m,
                            "min_inclusive": min_inclusive,
                            "max": max_m.is_finite().then_some(max_m),
                        }),
                        InputKind::Choice { options, default } => json!({
                            "kind": "choice",
                            "default": default,
                            "options": options,
                        }),
                        InputKind::File => json!({ "kind": "file" }),
                    };
                    if let (Some(object), Value::Object(details)) = (value.as_object_mut(), details)
                    {
                        object.extend(details);
                    }
                    value
                })
                .collect();
            json!({
                "name": shape.name(),
                "description": shape.description(),
                "inputs": inputs,
            })
        })
        .collect();
    json!({ "presets": presets, "shapes": shapes })
}
