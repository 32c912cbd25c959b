//! `bumpsim design`: the arguments, their parsing into a [`DesignRequest`], and the command.

use clap::{Args, ValueEnum};

use super::args::{
    ContactArg, Context, CriteriaArgs, CriteriaDefaults, ModelArg, ModelArgs, RampArg, ShapeArg,
    SideArg, apply_overrides, parse_gradient, speed_kmh,
};
use super::commands::Output;
use crate::batch;
use crate::error::{Error, Result};
use crate::model::comfort::ComfortReaction;
use crate::model::road::inputs::{InputKey, Shape};
use crate::model::road::{Bump, Lateral, Side};
use crate::model::scenario::{Scenario, kmh_to_mps};
use crate::model::studies::design::{
    self, DesignKey, DesignModel, DesignRequest, FreeDimension, Member, Role,
};
use crate::model::studies::sweep::SweepRange;
use crate::progress::Progress;
use crate::units;

/// `bumpsim design`.
#[derive(Debug, Clone, Args)]
pub struct DesignArgs {
    /// The bump family; a measured profile has no dimensions to design.
    #[arg(long, value_enum, default_value_t = ShapeArg::FlatTop, value_name = "SHAPE")]
    pub shape: ShapeArg,
    /// A flat-top's ramp shape.
    #[arg(long, value_enum, default_value_t = RampArg::Straight)]
    pub ramp_shape: RampArg,
    /// Height: one value (fixed) or min:max:step (searched); metres unless a unit is given (5cm:10cm:1cm).
    #[arg(long, value_name = "H|MIN:MAX:STEP", allow_hyphen_values = true)]
    pub height: Option<String>,
    /// Length of a circular, parabolic or cosine hump: a value or min:max:step.
    #[arg(long, value_name = "L|MIN:MAX:STEP", allow_hyphen_values = true)]
    pub length: Option<String>,
    /// A flat-top's ramp length: a value or min:max:step.
    #[arg(long, value_name = "L|MIN:MAX:STEP", allow_hyphen_values = true)]
    pub ramp_length: Option<String>,
    /// A flat-top's plateau length: a value or min:max:step.
    #[arg(long, value_name = "L|MIN:MAX:STEP", allow_hyphen_values = true)]
    pub plateau_length: Option<String>,
    /// The vehicle model and, for the full vehicle, the bump's width and the crossing.
    #[command(flatten)]
    pub layout: DesignLayoutArgs,
    /// What safe, comfortable and effective mean: the options `check` takes too (--design-speed is required here).
    #[command(flatten)]
    pub criteria: CriteriaArgs,
    /// Vehicles to calm (categories or files): comfortable at the design speed, punished at the legal speed.
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        default_value = "A,C,D,E"
    )]
    pub vehicles: Vec<String>,
    /// A vehicle that must get through comfortably (a bus on its route): VEHICLE or VEHICLE@SPEED (default the design speed); repeatable.
    #[arg(long, value_name = "VEHICLE[@SPEED]")]
    pub through: Vec<String>,
    /// An emergency vehicle and the speed it must cross comfortably to keep its delay small: VEHICLE@SPEED; repeatable.
    #[arg(long, value_name = "VEHICLE@SPEED")]
    pub emergency: Vec<String>,
    /// Full vehicle over a cushion: vehicles of the fleet (by name, from --vehicles, --through or --emergency) whose front wheels must straddle the cushion, neither front track line meeting it.
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub straddle: Vec<String>,
    /// Tyre model: the paper's linear tyre, or one that cannot pull.
    #[arg(long, value_enum, default_value_t = ContactArg::Linear)]
    pub tyre_contact: ContactArg,
    /// See the road through the tyre (rigid-circle enveloping) instead of the paper's point contact.
    #[arg(long)]
    pub enveloping: bool,
    /// Road input, time step, parameter overrides (applied to every vehicle) and low-pass.
    #[command(flatten)]
    pub model: ModelArgs,
    /// Feasible designs listed in the table, best first (0 lists them all).
    #[arg(long, value_name = "N", default_value = "10")]
    pub top: String,
    /// Output: a readable report, one JSON document, or CSV with one row per design. Exit status 0 when a design is feasible, 1 when none is.
    #[arg(long, value_enum, default_value_t = DesignFormat::Table)]
    pub format: DesignFormat,
}

/// `--model` and the full vehicle's layout options of `bumpsim design`: those of `check`, the
/// cushion's width and side ramps searched as the bump's dimensions are.
#[derive(Debug, Clone, Args)]
pub struct DesignLayoutArgs {
    /// Vehicle model: the paper's half-car, or the full vehicle (bounce, pitch, roll, four wheels), whose criteria are the half-car's read per axle from the worse wheel, as `check --model full` reads them.
    #[arg(long = "model", value_enum, default_value_t = ModelArg::Half)]
    pub vehicle_model: ModelArg,
    /// Full vehicle: make the bump a speed cushion with a plateau this wide across the road: a value or min:max:step, each 0.1 m to 10 m (the on/off ramps are the flat-top's ramps).
    #[arg(long, value_name = "W|MIN:MAX:STEP", allow_hyphen_values = true)]
    pub cushion_width: Option<String>,
    /// Full vehicle: the cushion's side ramps, as 1:N or N, or MIN:MAX:STEP of N (4:8:2 tries 1:4, 1:6, 1:8), 1:1 to 1:100; default 1:4.
    #[arg(long, value_name = "1:N|MIN:MAX:STEP", allow_hyphen_values = true)]
    pub side_ramp: Option<String>,
    /// Full vehicle: every vehicle's centre line's lateral offset from the bump's, left positive, -10 m to 10 m; metres unless a unit is given; default 0.
    #[arg(long, value_name = "LENGTH", allow_hyphen_values = true)]
    pub offset: Option<String>,
    /// Full vehicle: the bump covers only this side of its centre line.
    #[arg(long, value_enum, value_name = "SIDE")]
    pub one_sided: Option<SideArg>,
}

impl DesignLayoutArgs {
    /// The model of the search and the cushion's dimensions searched (appended to `free`).
    fn model(&self, free: &mut Vec<FreeDimension>) -> Result<DesignModel> {
        let given = [
            ("--offset", self.offset.is_some()),
            ("--cushion-width", self.cushion_width.is_some()),
            ("--side-ramp", self.side_ramp.is_some()),
            ("--one-sided", self.one_sided.is_some()),
        ];
        if self.vehicle_model == ModelArg::Half {
            if let Some((flag, _)) = given.iter().find(|(_, g)| *g) {
                return Err(Error::input(
                    "model",
                    format!("{flag} needs the full vehicle: add --model full"),
                ));
            }
            return Ok(DesignModel::Half);
        }
        if self.side_ramp.is_some() && self.cushion_width.is_none() {
            return Err(Error::input(
                "side ramp",
                "--side-ramp belongs to a cushion: give --cushion-width too",
            ));
        }
        let lateral = match (&self.cushion_width, self.one_sided) {
            (Some(_), Some(_)) => {
                return Err(Error::input(
                    "one-sided",
                    "a bump is a cushion (--cushion-width) or one-sided (--one-sided), not both",
                ));
            }
            (Some(width), None) => {
                let plateau_width_m =
                    match parse_dimension("cushion-width", DesignKey::CushionWidth, width)? {
                        DimensionText::Fixed(v) => v,
                        DimensionText::Free(d) => {
                            free.push(d);
                            d.min
                        }
                    };
                let side_ramp_ratio = match &self.side_ramp {
                    None => 4.0,
                    Some(text) => match parse_side_ramp(text)? {
                        DimensionText::Fixed(v) => v,
                        DimensionText::Free(d) => {
                            free.push(d);
                            d.min
                        }
                    },
                };
                Lateral::Cushion {
                    plateau_width_m,
                    side_ramp_ratio,
                }
            }
            (None, Some(side)) => Lateral::OneSided {
                side: match side {
                    SideArg::Left => Side::Left,
                    SideArg::Right => Side::Right,
                },
            },
            (None, None) => Lateral::FullWidth,
        };
        let offset_m = match &self.offset {
            Some(text) => units::parse_length_m("offset", text)?,
            None => 0.0,
        };
        crate::model::fullcar::check_offset(offset_m)?;
        lateral.validate()?;
        Ok(DesignModel::Full { lateral, offset_m })
    }
}

/// A side ramp: `1:N` or `N` (fixed), or `MIN:MAX:STEP` of N (searched).
fn parse_side_ramp(text: &str) -> Result<DimensionText> {
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Ok(DimensionText::Fixed(parse_gradient("side ramp", text)?));
    }
    let number = |part: &str| -> Result<f64> {
        part.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                Error::input(
                    "side ramp",
                    format!("`{text}` is neither 1:N nor MIN:MAX:STEP of N (e.g. 4:8:2)"),
                )
            })
    };
    let range = SweepRange {
        start: number(parts[0])?,
        stop: number(parts[1])?,
        step: number(parts[2])?,
    };
    free_dimension("side-ramp", DesignKey::SideRamp, text, &range)
}

/// Output formats of `bumpsim design`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DesignFormat {
    /// A readable report.
    Table,
    /// One JSON document.
    Json,
    /// One row per design.
    Csv,
}

/// A reaction by its Annex C words, with `-` or `_` for the spaces (`very-uncomfortable`).
pub fn parse_reaction(field: &str, text: &str) -> Result<Option<ComfortReaction>> {
    let words = text.trim().replace(['-', '_'], " ").to_lowercase();
    if words == "peak" {
        return Ok(None);
    }
    ComfortReaction::ALL
        .into_iter()
        .find(|r| r.label() == words)
        .map(Some)
        .ok_or_else(|| {
            let names: Vec<String> = ComfortReaction::ALL
                .iter()
                .map(|r| r.label().replace(' ', "-"))
                .collect();
            Error::input(
                field,
                format!(
                    "`{text}` is not a reaction; give peak or one of {}",
                    names.join(", ")
                ),
            )
        })
}

/// A dimension: one value, or `min:max:step` (inclusive).
enum DimensionText {
    Fixed(f64),
    Free(FreeDimension),
}

fn parse_dimension(flag: &str, key: DesignKey, text: &str) -> Result<DimensionText> {
    let parts: Vec<&str> = text.split(':').collect();
    match parts.as_slice() {
        [one] => Ok(DimensionText::Fixed(units::parse_length_m(flag, one)?)),
        [min, max, step] => {
            let range = SweepRange {
                start: units::parse_length_m(flag, min)?,
                stop: units::parse_length_m(flag, max)?,
                step: units::parse_length_m(flag, step)?,
            };
            free_dimension(flag, key, text, &range)
        }
        _ => Err(Error::input(
            flag,
            format!("`{text}` is neither a value nor min:max:step (e.g. 0.05:0.10:0.01)"),
        )),
    }
}

/// The dimension searched over `range`, at most [`design::MAX_STEPS_PER_DIMENSION`] values.
fn free_dimension(
    flag: &str,
    key: DesignKey,
    text: &str,
    range: &SweepRange,
) -> Result<DimensionText> {
    let values = range.values(flag)?;
    if values.len() > design::MAX_STEPS_PER_DIMENSION {
        return Err(Error::input(
            flag,
            format!(
                "`{text}` has {} values; at most {} (a larger step)",
                values.len(),
                design::MAX_STEPS_PER_DIMENSION
            ),
        ));
    }
    Ok(DimensionText::Free(FreeDimension {
        key,
        min: values[0],
        max: *values.last().expect("a range has a value"),
        steps: values.len(),
    }))
}

/// `VEHICLE@SPEED`, the speed optional when `required` is false.
fn vehicle_at(flag: &str, text: &str, required: bool) -> Result<(String, Option<f64>)> {
    match text.rsplit_once('@') {
        Some((vehicle, speed)) => Ok((vehicle.trim().to_string(), Some(speed_kmh(flag, speed)?))),
        None if required => Err(Error::input(
            flag,
            format!("`{text}` has no speed; write VEHICLE@SPEED (fire-engine@30)"),
        )),
        None => Ok((text.trim().to_string(), None)),
    }
}

impl DesignArgs {
    /// The request these arguments describe, checked.
    pub fn request(&self, context: &Context) -> Result<DesignRequest> {
        let shape: Shape = self.shape.into();
        let mut fixed = Vec::new();
        let mut free = Vec::new();
        for (flag, key, text) in [
            ("height", InputKey::HeightM, &self.height),
            ("length", InputKey::LengthM, &self.length),
            ("ramp-length", InputKey::RampLengthM, &self.ramp_length),
            (
                "plateau-length",
                InputKey::PlateauLengthM,
                &self.plateau_length,
            ),
        ] {
            let Some(text) = text else { continue };
            if shape.input(key).is_none() {
                return Err(Error::input(
                    flag,
                    format!("a {} bump has no {flag}", shape.name()),
                ));
            }
            match parse_dimension(flag, key.into(), text)? {
                DimensionText::Fixed(v) => fixed.push((key, v)),
                DimensionText::Free(d) => free.push(d),
            }
        }
        let model = self.layout.model(&mut free)?;
        if free.is_empty() || free.len() > 2 {
            return Err(Error::input(
                "design",
                format!(
                    "{} dimensions given as min:max:step; search one or two (e.g. --height 0.05:0.10:0.01 --ramp-length 0.5:3:0.5, or a cushion's --cushion-width 1.2:2:0.1)",
                    free.len()
                ),
            ));
        }
        let Some(design_speed) = &self.criteria.design_speed else {
            return Err(Error::input(
                "design-speed",
                "give --design-speed SPEED, the speed the bump is to calm traffic to",
            ));
        };
        let design_speed_kmh = speed_kmh("design-speed", design_speed)?;
        let options = self.model.options()?;
        let mut criteria = self.criteria.criteria(
            design_speed_kmh,
            CriteriaDefaults::DESIGN,
            options.lowpass_hz,
            self.tyre_contact.into(),
        )?;
        let vehicle = |spec: &str| -> Result<crate::model::vehicle::Vehicle> {
            let mut vehicle = context.vehicle(spec)?;
            apply_overrides(&mut vehicle, &self.model.overrides)?;
            Ok(vehicle)
        };
        let mut fleet = Vec::new();
        for spec in self
            .vehicles
            .iter()
            .map(|v| v.trim())
            .filter(|v| !v.is_empty())
        {
            fleet.push(Member {
                vehicle: vehicle(spec)?,
                role: Role::Calmed,
                straddle: false,
            });
        }
        for text in &self.through {
            let (spec, kmh) = vehicle_at("through", text, false)?;
            fleet.push(Member {
                vehicle: vehicle(&spec)?,
                role: Role::Through {
                    comfortable_kmh: kmh,
                },
                straddle: false,
            });
        }
        for text in &self.emergency {
            let (spec, kmh) = vehicle_at("emergency", text, true)?;
            fleet.push(Member {
                vehicle: vehicle(&spec)?,
                role: Role::Emergency {
                    response_kmh: kmh.expect("required"),
                },
                straddle: false,
            });
        }
        for name in self
            .straddle
            .iter()
            .map(|n| n.trim())
            .filter(|n| !n.is_empty())
        {
            let mut found = false;
            for member in fleet.iter_mut().filter(|m| m.vehicle.name == name) {
                member.straddle = true;
                found = true;
            }
            if !found {
                let names: Vec<&str> = fleet.iter().map(|m| m.vehicle.name.as_str()).collect();
                return Err(Error::input(
                    "straddle",
                    format!(
                        "`{name}` is not a vehicle of the fleet; name one of {}",
                        names.join(", ")
                    ),
                ));
            }
        }
        for member in &mut fleet {
            crate::cli::args::apply_suspension(&mut member.vehicle, self.model.suspension);
        }
        if model != DesignModel::Half
            && let Some(member) = fleet.iter().find(|m| {
                m.vehicle.preferred_suspension()
                    == crate::model::suspension::SuspensionModel::Nonlinear
            })
        {
            return Err(Error::input(
                "suspension",
                format!(
                    "the full vehicle has the paper's linear suspension only; {} asks for the non-linear one (drop --suspension nonlinear, or use the half-car)",
                    member.vehicle.name
                ),
            ));
        }
        batch::check_vehicle_count("--vehicles, --through and --emergency", fleet.len())?;
        let Some(first) = fleet.first() else {
            return Err(Error::input(
                "vehicles",
                "no vehicle given; name at least one with --vehicles, --through or --emergency",
            ));
        };
        // The model options of every run; its vehicle, bump and speed are replaced.
        let mut template = Scenario::new(
            first.vehicle.clone(),
            Bump::PAPER_EXAMPLE,
            options.profile,
            design_speed_kmh,
        );
        template.enveloping = self.enveloping;
        template.tyre_contact = self.tyre_contact.into();
        // The criteria echo the tyre model the runs use (reports print both).
        criteria.tyre_contact = template.tyre_contact;
        template.time_step_s = options.time_step_s;
        let request = DesignRequest {
            shape,
            ramp_shape: self.ramp_shape.into(),
            fixed,
            free,
            fleet,
            criteria,
            template,
            model,
        };
        request.validate()?;
        Ok(request)
    }
}

/// Runs `bumpsim design`.
pub(super) fn design(args: &DesignArgs, context: &Context) -> Result<Output> {
    let request = args.request(context)?;
    let top = units::parse_count("top", &args.top, 0, u32::MAX)? as usize;
    // The work, estimated as for a check: every design and vehicle at every speed checked,
    // priced with the largest bump of the grid at each speed.
    let designs = request.design_count();
    let mut units = 0.0;
    if let Some(bump) = request.largest_bump() {
        for member in &request.fleet {
            let mut scenario = request.scenario(member, bump.clone());
            for kmh in request.member_speeds_kmh(member.role) {
                scenario.speed_mps = kmh_to_mps(kmh);
                let factor = match request.model {
                    DesignModel::Half => 1.0,
                    DesignModel::Full { .. } => crate::model::studies::full::FULL_WORK_FACTOR,
                };
                units += batch::work_units(&scenario, None)? * designs as f64 * factor;
            }
        }
    }
    batch::check_work(
        "design",
        units,
        "search fewer designs (larger steps), fewer vehicles, or a coarser --speed-step",
    )?;
    let progress = Progress::new("design", designs * request.fleet.len());
    let outcome = design::design(&request, &|| progress.inc(1))?;
    drop(progress);
    crate::finite::ensure_finite("the design", &outcome)?;
    let feasible = outcome.recommended.is_some();
    let text = match args.format {
        DesignFormat::Table => crate::report::design::table(&request, &outcome, top),
        DesignFormat::Json => crate::report::design::json(&request, &outcome)?,
        DesignFormat::Csv => crate::report::design::csv(&request, &outcome),
    };
    Ok(Output::Verdict(text, feasible))
}
