//! Validation against road measurements, as the paper does in §6 with its Table 3: each measured
//! case (a bump, a speed, the peak vertical acceleration measured near the centre of gravity) is
//! simulated and the simulated peak set beside the measurement and beside the paper's own model.
//!
//! Errors are signed, `(simulated − measured) / measured` in percent: positive when the model
//! overestimates the measured peak. The paper prints magnitudes only.
//!
//! [`evaluate`] is pure: the cases come in as data (see `presets::paper_table3` for the paper's
//! table), the report goes out with every simulated response kept, so a front end can show the
//! table, the summary and each case's acceleration series.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, require_finite, require_positive};
use crate::model::contact::TyreContact;
use crate::model::response::Response;
use crate::model::road::bump::{Bump, ProfileMode};
use crate::model::scenario::Scenario;
use crate::model::simulate::Simulator;
use crate::model::vehicle::Vehicle;

/// One measured case of a validation table: a bump at a speed, the measured peak |vertical
/// acceleration| and, for the paper's own table, what the paper's model gave. Field names are
/// the keys of a `[[rows]]` entry in a validation file.
///
/// The bump is given in one of three ways:
/// - the paper's way: `height_cm` and `length_cm` of a circular bump, with `bump` its name
///   in the paper's naming (`"10 × 90"`, height × length);
/// - `bump` alone: a bump preset's name (`es-crossing-30`) or a bump file, as `--bump` takes;
/// - `shape` with that shape's keys in metres, as in a bump file (`length_m`, `height_m`,
///   `ramp_length_m`, `plateau_length_m`, `ramp_shape`, `file`); `bump` is then an optional
///   label.
///
/// The file reader resolves a preset, a bump file or a profile (which need files) into
/// [`MeasuredCase::resolved`]; the other ways are built here.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeasuredCase {
    /// The paper's name for the bump (`"10 × 90"`), a bump preset or file, or a label.
    #[serde(default)]
    pub bump: String,
    /// Circular bump height at the crest (cm), the paper's way.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_cm: Option<f64>,
    /// Circular bump length, the chord along the road (cm), the paper's way.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_cm: Option<f64>,
    /// A bump shape by name (`circular`, `flat-top`, …), with its keys below.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shape: Option<String>,
    /// Bump length (m), for `shape`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// Bump height (m), for `shape`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_m: Option<f64>,
    /// Flat-top ramp length (m), for `shape`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ramp_length_m: Option<f64>,
    /// Flat-top plateau length (m), for `shape`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub plateau_length_m: Option<f64>,
    /// Flat-top ramp shape, for `shape`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ramp_shape: Option<String>,
    /// Profile CSV file, relative to the validation file, for `shape = "profile"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Vehicle speed (km/h).
    pub speed_kmh: f64,
    /// Peak |vertical acceleration| measured near the centre of gravity, filtered (m/s²).
    pub measured_mps2: f64,
    /// Low-pass cutoff (Hz) for this case's simulated acceleration, matching the filter of
    /// its measurement; in place of `--lowpass`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lowpass_hz: Option<f64>,
    /// The peak the paper's own model gives (m/s²), where there is one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper_simulated_mps2: Option<f64>,
    /// The error the paper prints for this case (%, a magnitude, as printed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper_printed_error_pct: Option<f64>,
    /// Oscillation peaks the paper counts from the front wheel's passage, where it gives them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper_front_peak_count: Option<usize>,
    /// Oscillation peaks the paper counts from the rear wheel's passage, where it gives them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper_rear_peak_count: Option<usize>,
    /// The bump read from a preset, a bump file or a profile by the file reader.
    #[serde(skip)]
    pub resolved: Option<Bump>,
}

/// How a case gives its bump.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BumpGiven {
    /// `height_cm` and `length_cm`, the paper's way.
    Centimetres,
    /// `shape` and its keys.
    Shape,
    /// `bump` names a preset or a bump file.
    Named,
}

impl MeasuredCase {
    /// The name a bump of these dimensions has in the paper's naming: `"10 × 90"`.
    pub fn bump_name(height_cm: f64, length_cm: f64) -> String {
        format!("{height_cm} × {length_cm}")
    }

    /// How the case gives its bump; an error names the key that conflicts or is missing.
    pub fn bump_given(&self) -> Result<BumpGiven> {
        let cm = self.height_cm.is_some() || self.length_cm.is_some();
        let shape_keys = [
            ("length_m", self.length_m.is_some()),
            ("height_m", self.height_m.is_some()),
            ("ramp_length_m", self.ramp_length_m.is_some()),
            ("plateau_length_m", self.plateau_length_m.is_some()),
            ("ramp_shape", self.ramp_shape.is_some()),
            ("file", self.file.is_some()),
        ];
        let shape_key = shape_keys.iter().find(|(_, given)| *given).map(|(k, _)| *k);
        match (cm, &self.shape) {
            (true, Some(_)) => Err(Error::input(
                "shape",
                "give the bump either as height_cm and length_cm (a circular bump in cm) or as shape with its keys in metres, not both",
            )),
            (true, None) => {
                if let Some(key) = shape_key {
                    return Err(Error::input(
                        key,
                        "applies only with `shape`; a bump given as height_cm and length_cm takes no other dimension",
                    ));
                }
                for (key, value) in [("height_cm", self.height_cm), ("length_cm", self.length_cm)] {
                    if value.is_none() {
                        return Err(Error::input(
                            key,
                            "missing: height_cm and length_cm go together",
                        ));
                    }
                }
                Ok(BumpGiven::Centimetres)
            }
            (false, Some(_)) => Ok(BumpGiven::Shape),
            (false, None) => {
                if let Some(key) = shape_key {
                    return Err(Error::input(
                        key,
                        "needs `shape` (circular, parabolic, cosine, flat-top or profile)",
                    ));
                }
                if self.bump.trim().is_empty() {
                    return Err(Error::input(
                        "bump",
                        "missing: give a preset name or bump file (bump = \"es-crossing-30\"), height_cm and length_cm, or shape and its keys",
                    ));
                }
                Ok(BumpGiven::Named)
            }
        }
    }

    /// The bump a case gives by `shape` and its keys (not a profile, which needs its file).
    pub fn shape_bump(&self) -> Result<Bump> {
        use crate::model::road::{InputKey, InputKind, InputValue, RampShape, Shape};
        let name = self.shape.as_deref().unwrap_or_default();
        let shape = Shape::from_name(name).map_err(|e| rename(e, "shape"))?;
        let inputs = shape.inputs();
        let given = [
            (InputKey::LengthM, self.length_m.is_some()),
            (InputKey::HeightM, self.height_m.is_some()),
            (InputKey::RampLengthM, self.ramp_length_m.is_some()),
            (InputKey::PlateauLengthM, self.plateau_length_m.is_some()),
            (InputKey::RampShape, self.ramp_shape.is_some()),
            (InputKey::File, self.file.is_some()),
        ];
        for (key, present) in given {
            if present && !inputs.iter().any(|i| i.key == key) {
                return Err(Error::input(
                    key.as_str(),
                    format!("does not apply to a {} bump", shape.name()),
                ));
            }
        }
        let mut values = Vec::new();
        for input in inputs {
            let missing = || {
                Error::input(
                    input.key.as_str(),
                    format!("missing, required for a {} bump", shape.name()),
                )
            };
            let value = match input.kind {
                InputKind::Length { .. } => {
                    let v = match input.key {
                        InputKey::LengthM => self.length_m,
                        InputKey::HeightM => self.height_m,
                        InputKey::RampLengthM => self.ramp_length_m,
                        InputKey::PlateauLengthM => self.plateau_length_m,
                        _ => None,
                    }
                    .ok_or_else(missing)?;
                    InputValue::Length(
                        input
                            .check_length(v)
                            .map_err(|e| rename(e, input.key.as_str()))?,
                    )
                }
                InputKind::Choice { .. } => {
                    let name = self.ramp_shape.as_deref().ok_or_else(missing)?;
                    let ramp = RampShape::from_name(name).map_err(|e| rename(e, "ramp_shape"))?;
                    InputValue::Choice(ramp.name())
                }
                InputKind::File => {
                    return Err(Error::input(
                        "file",
                        "a profile bump is read from its file by the validation file's reader",
                    ));
                }
            };
            values.push((input.key, value));
        }
        Bump::from_inputs(shape, &values).map_err(|e| match e {
            Error::Input { field, message } => {
                let key = inputs
                    .iter()
                    .find(|i| i.field == field)
                    .map_or(field.as_str(), |i| i.key.as_str());
                Error::input(key, message)
            }
            other => other,
        })
    }

    /// The bump of this case: the one resolved by the file reader, or the one its keys give.
    /// A case that names a preset or file and was not resolved falls back to its keys (and
    /// [`MeasuredCase::validate`] refuses it).
    pub fn bump_geometry(&self) -> Bump {
        if let Some(bump) = &self.resolved {
            return bump.clone();
        }
        match self.bump_given() {
            Ok(BumpGiven::Shape) => self.shape_bump().unwrap_or(Bump::PAPER_EXAMPLE),
            _ => Bump::Circular {
                length_m: self.length_cm.unwrap_or_default() / 100.0,
                height_m: self.height_cm.unwrap_or_default() / 100.0,
            },
        }
    }

    /// The case's name in reports: the paper's `"10 × 90"`, the preset or label, or the shape.
    pub fn name(&self) -> String {
        if !self.bump.trim().is_empty() {
            return self.bump.clone();
        }
        self.shape.clone().unwrap_or_default()
    }

    /// `10 × 90 at 30 km/h`.
    pub fn label(&self) -> String {
        format!("{} at {} km/h", self.name(), self.speed_kmh)
    }

    /// Checks every value; the error names the key (`height_cm`) and the allowed range.
    pub fn validate(&self) -> Result<()> {
        match self.bump_given()? {
            BumpGiven::Centimetres => self.validate_centimetres()?,
            BumpGiven::Shape if self.resolved.is_none() => {
                self.shape_bump()?;
            }
            BumpGiven::Named if self.resolved.is_none() => {
                return Err(Error::input(
                    "bump",
                    format!(
                        "`{}` names a bump preset or file, which is read with the validation file",
                        self.bump
                    ),
                ));
            }
            _ => {}
        }
        if let Some(bump) = &self.resolved {
            bump.validate().map_err(|e| rename(e, "bump"))?;
        }
        crate::model::scenario::check_speed_kmh("speed_kmh", self.speed_kmh)?;
        require_positive("measured_mps2", self.measured_mps2, "m/s²")?;
        if let Some(hz) = self.lowpass_hz {
            require_positive("lowpass_hz", hz, "Hz")?;
        }
        if let Some(v) = self.paper_simulated_mps2 {
            require_positive("paper_simulated_mps2", v, "m/s²")?;
        }
        if let Some(v) = self.paper_printed_error_pct {
            require_finite("paper_printed_error_pct", v)?;
        }
        Ok(())
    }

    fn validate_centimetres(&self) -> Result<()> {
        let (height_cm, length_cm) = (
            self.height_cm.unwrap_or_default(),
            self.length_cm.unwrap_or_default(),
        );
        require_positive("height_cm", height_cm, "cm")?;
        require_positive("length_cm", length_cm, "cm")?;
        if height_cm > length_cm / 2.0 {
            return Err(Error::input(
                "height_cm",
                format!(
                    "{height_cm} cm is not allowed; a circular bump {length_cm} cm long must be above 0 cm and at most {} cm (length/2) high",
                    length_cm / 2.0
                ),
            ));
        }
        // The bump in metres, as the simulator will build it (the conversion can underflow).
        self.bump_geometry().validate().map_err(|e| match e {
            Error::Input { field, message } => {
                let key = if field == "length" {
                    "length_cm"
                } else {
                    "height_cm"
                };
                Error::input(key, format!("as a bump in metres: {message}"))
            }
            other => other,
        })?;
        let name = Self::bump_name(height_cm, length_cm);
        if self.bump != name {
            return Err(Error::input(
                "bump",
                format!(
                    "`{}` does not name a bump {height_cm} cm high and {length_cm} cm long; write \"{name}\" (height × length in cm)",
                    self.bump
                ),
            ));
        }
        Ok(())
    }
}

/// An input error named as the key `key` instead.
fn rename(error: Error, key: &str) -> Error {
    match error {
        Error::Input { message, .. } => Error::input(key, message),
        other => other,
    }
}

/// A validation table: where the numbers come from, the vehicle they were measured on and the
/// cases. The keys of a validation file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ValidationTable {
    /// What the table is.
    #[serde(default)]
    pub title: String,
    /// Where the numbers come from.
    #[serde(default)]
    pub source: String,
    /// How they were measured.
    #[serde(default)]
    pub measurement: String,
    /// The vehicle the measurements were made with: a category, or a vehicle file (relative
    /// to the validation file).
    pub vehicle: String,
    /// The cases, in the source's order.
    pub rows: Vec<MeasuredCase>,
}

/// The model choices a validation runs with: those of `bumpsim run`, and the low-pass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelOptions {
    /// How the bump becomes a road input.
    pub profile: ProfileMode,
    /// Time step (s); `None` lets each case choose (see [`Scenario::time_step_s`]).
    pub time_step_s: Option<f64>,
    /// Cutoff (Hz) of the zero-phase low-pass applied to the simulated acceleration before its
    /// peak is taken (see [`Response::apply_lowpass`]); `None` for none. A case's own
    /// `lowpass_hz` takes its place for that case.
    pub lowpass_hz: Option<f64>,
    /// Tyre enveloping (a rigid circle rolling over the bump) instead of the point contact.
    pub enveloping: bool,
    /// The tyre model.
    pub tyre_contact: TyreContact,
}

impl Default for ModelOptions {
    /// The exact profile, automatic time steps, no filter: the defaults of `bumpsim run`.
    fn default() -> Self {
        ModelOptions {
            profile: ProfileMode::Exact,
            time_step_s: None,
            lowpass_hz: None,
            enveloping: false,
            tyre_contact: TyreContact::Linear,
        }
    }
}

/// One case, simulated and compared.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The case as given.
    pub case: MeasuredCase,
    /// The scenario that was simulated.
    pub scenario: Scenario,
    /// The simulated response (the acceleration low-passed when the options ask for it; the
    /// series as simulated is then in `response.lowpass`).
    pub response: Response,
    /// Our peak |vertical acceleration| (m/s²): `response.peaks.vertical_acceleration.value`.
    pub simulated_mps2: f64,
    /// Our error against the measurement (%), [`error_pct`].
    pub error_pct: f64,
    /// The paper's error against the measurement (%), computed from its values the same way;
    /// `None` for a case without the paper's value.
    pub paper_error_pct: Option<f64>,
    /// The low-pass cutoff applied to this case (Hz): its own, or the options'.
    pub lowpass_hz: Option<f64>,
}

impl CaseResult {
    /// Our oscillation peaks from the front wheel's passage.
    pub fn front_peak_count(&self) -> usize {
        self.response.oscillation.front_peak_count
    }

    /// Our oscillation peaks from the rear wheel's passage.
    pub fn rear_peak_count(&self) -> usize {
        self.response.oscillation.rear_peak_count
    }
}

/// Mean and largest absolute errors over the cases, ours and the paper's (%).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Summary {
    /// Mean of |error_pct|.
    pub mean_abs_error_pct: f64,
    /// Largest |error_pct|.
    pub max_abs_error_pct: f64,
    /// Mean of |paper_error_pct| over the cases that have one; `None` when none has.
    pub paper_mean_abs_error_pct: Option<f64>,
    /// Largest |paper_error_pct|, likewise.
    pub paper_max_abs_error_pct: Option<f64>,
}

impl Summary {
    /// The summary of a set of results (all zero for none).
    pub fn of(rows: &[CaseResult]) -> Summary {
        let mean_max = |errors: &mut dyn Iterator<Item = f64>| {
            let (mut sum, mut max, mut n) = (0.0, 0.0f64, 0usize);
            for e in errors {
                sum += e.abs();
                max = max.max(e.abs());
                n += 1;
            }
            (if n == 0 { 0.0 } else { sum / n as f64 }, max)
        };
        let (mean, max) = mean_max(&mut rows.iter().map(|r| r.error_pct));
        let (paper_mean, paper_max) = mean_max(&mut rows.iter().filter_map(|r| r.paper_error_pct));
        let any_paper = rows.iter().any(|r| r.paper_error_pct.is_some());
        Summary {
            mean_abs_error_pct: mean,
            max_abs_error_pct: max,
            paper_mean_abs_error_pct: any_paper.then_some(paper_mean),
            paper_max_abs_error_pct: any_paper.then_some(paper_max),
        }
    }
}

/// Everything a validation produced: the vehicle and options used, one result per case in the
/// table's order, and the summary.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidationReport {
    /// The vehicle simulated (with any overrides).
    pub vehicle: Vehicle,
    /// The model options used.
    pub options: ModelOptions,
    /// One result per case.
    pub rows: Vec<CaseResult>,
    /// Mean and largest absolute errors.
    pub summary: Summary,
}

impl ValidationReport {
    /// Checks that every number reported is finite: each case's response, simulated peak and
    /// errors, and the summary.
    pub fn check_finite(&self) -> Result<()> {
        for row in &self.rows {
            row.response.check_finite()?;
            crate::finite::ensure_finite(
                &format!("the result of case {}", row.case.name()),
                &(row.simulated_mps2, row.error_pct, row.paper_error_pct),
            )?;
        }
        crate::finite::ensure_finite("the validation summary", &self.summary)
    }
}

/// `(simulated − measured) / measured` in percent: positive when the model overestimates.
pub fn error_pct(simulated: f64, measured: f64) -> f64 {
    (simulated - measured) / measured * 100.0
}

/// Simulates every case with `vehicle` and `options` and compares it with the measurement and
/// with the paper's model. A case that cannot be simulated (a time step too coarse for it, a
/// cutoff above its Nyquist frequency) is an error that names the case.
pub fn evaluate(
    cases: &[MeasuredCase],
    vehicle: &Vehicle,
    options: &ModelOptions,
    simulator: &mut Simulator,
) -> Result<ValidationReport> {
    let rows = cases
        .iter()
        .map(|case| evaluate_case(case, vehicle, options, simulator).map_err(|e| in_case(e, case)))
        .collect::<Result<Vec<_>>>()?;
    Ok(ValidationReport {
        vehicle: vehicle.clone(),
        options: *options,
        summary: Summary::of(&rows),
        rows,
    })
}

fn evaluate_case(
    case: &MeasuredCase,
    vehicle: &Vehicle,
    options: &ModelOptions,
    simulator: &mut Simulator,
) -> Result<CaseResult> {
    case.validate()?;
    let mut scenario = Scenario::new(
        vehicle.clone(),
        case.bump_geometry(),
        options.profile,
        case.speed_kmh,
    );
    scenario.time_step_s = options.time_step_s;
    scenario.enveloping = options.enveloping;
    scenario.tyre_contact = options.tyre_contact;
    let mut response = simulator.simulate(&scenario)?;
    let lowpass_hz = case.lowpass_hz.or(options.lowpass_hz);
    if let Some(cutoff_hz) = lowpass_hz {
        response.apply_lowpass(cutoff_hz)?;
    }
    let simulated_mps2 = response.peaks.vertical_acceleration.value;
    Ok(CaseResult {
        error_pct: error_pct(simulated_mps2, case.measured_mps2),
        paper_error_pct: case
            .paper_simulated_mps2
            .map(|paper| error_pct(paper, case.measured_mps2)),
        lowpass_hz,
        simulated_mps2,
        scenario,
        response,
        case: case.clone(),
    })
}

/// Adds the case to an input error's message, so that it says which row failed.
fn in_case(error: Error, case: &MeasuredCase) -> Error {
    match error {
        Error::Input { field, message } => Error::Input {
            field,
            message: format!("{message} (validation case {})", case.label()),
        },
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case() -> MeasuredCase {
        MeasuredCase {
            bump: "10 × 90".into(),
            height_cm: Some(10.0),
            length_cm: Some(90.0),
            speed_kmh: 30.0,
            measured_mps2: 7.1,
            paper_simulated_mps2: Some(6.6),
            paper_printed_error_pct: Some(7.0),
            paper_front_peak_count: Some(6),
            paper_rear_peak_count: Some(4),
            ..MeasuredCase::default()
        }
    }

    #[test]
    fn a_case_gives_its_bump_one_way_only_and_names_the_key() {
        let flat = MeasuredCase {
            bump: String::new(),
            height_cm: None,
            length_cm: None,
            shape: Some("flat-top".into()),
            height_m: Some(0.1),
            ramp_length_m: Some(1.0),
            plateau_length_m: Some(4.0),
            ramp_shape: Some("straight".into()),
            ..case()
        };
        assert!(flat.validate().is_ok(), "{:?}", flat.validate());
        assert_eq!(flat.bump_geometry().shape().name(), "flat-top");
        assert_eq!(flat.name(), "flat-top");
        let cases = [
            (
                MeasuredCase {
                    shape: Some("cosine".into()),
                    ..case()
                },
                "shape",
            ),
            (
                MeasuredCase {
                    length_m: Some(1.0),
                    ..case()
                },
                "length_m",
            ),
            (
                MeasuredCase {
                    length_cm: None,
                    ..case()
                },
                "length_cm",
            ),
            (
                MeasuredCase {
                    plateau_length_m: None,
                    ..flat.clone()
                },
                "plateau_length_m",
            ),
            (
                MeasuredCase {
                    ramp_shape: None,
                    ..flat.clone()
                },
                "ramp_shape",
            ),
            (
                MeasuredCase {
                    height_m: Some(3.0),
                    ..flat.clone()
                },
                "height_m",
            ),
            (
                MeasuredCase {
                    bump: "es-crossing-30".into(),
                    height_cm: None,
                    length_cm: None,
                    ..case()
                },
                "bump",
            ),
            (
                MeasuredCase {
                    lowpass_hz: Some(-3.0),
                    ..case()
                },
                "lowpass_hz",
            ),
        ];
        for (c, key) in cases {
            let err = c.validate().unwrap_err().to_string();
            assert!(err.starts_with(&format!("invalid {key}:")), "{key}: {err}");
        }
        let c = MeasuredCase {
            length_m: Some(4.0),
            ..flat
        };
        assert!(
            c.validate()
                .unwrap_err()
                .to_string()
                .contains("does not apply")
        );
    }

    #[test]
    fn the_error_is_signed_relative_to_the_measurement() {
        assert!((error_pct(7.1 * 1.05, 7.1) - 5.0).abs() < 1e-12);
        assert!((error_pct(6.6, 7.1) + 50.0 / 7.1).abs() < 1e-12);
        assert_eq!(error_pct(3.0, 3.0), 0.0);
    }

    #[test]
    fn a_case_names_its_bump_height_first_in_centimetres() {
        let c = case();
        assert!(c.validate().is_ok());
        assert_eq!(
            c.bump_geometry(),
            Bump::Circular {
                length_m: 0.9,
                height_m: 0.1
            }
        );
        assert_eq!(c.label(), "10 × 90 at 30 km/h");
        let swapped = MeasuredCase {
            bump: "90 × 10".into(),
            ..case()
        };
        let err = swapped.validate().unwrap_err().to_string();
        assert!(
            err.starts_with("invalid bump:") && err.contains("\"10 × 90\""),
            "{err}"
        );
    }

    #[test]
    fn out_of_range_values_name_their_key() {
        for (c, key) in [
            (
                MeasuredCase {
                    height_cm: Some(50.0),
                    bump: "50 × 90".into(),
                    ..case()
                },
                "height_cm",
            ),
            (
                MeasuredCase {
                    length_cm: Some(-90.0),
                    ..case()
                },
                "length_cm",
            ),
            (
                MeasuredCase {
                    speed_kmh: 0.0,
                    ..case()
                },
                "speed_kmh",
            ),
            (
                MeasuredCase {
                    speed_kmh: 400.0,
                    ..case()
                },
                "speed_kmh",
            ),
            (
                MeasuredCase {
                    measured_mps2: f64::NAN,
                    ..case()
                },
                "measured_mps2",
            ),
            (
                MeasuredCase {
                    paper_simulated_mps2: Some(0.0),
                    ..case()
                },
                "paper_simulated_mps2",
            ),
        ] {
            let err = c.validate().unwrap_err().to_string();
            assert!(err.starts_with(&format!("invalid {key}:")), "{key}: {err}");
        }
    }

    #[test]
    fn the_summary_is_the_mean_and_maximum_of_absolute_errors() {
        let vehicle = crate::presets::vehicle("D").unwrap();
        let cases = [
            case(),
            MeasuredCase {
                bump: "5 × 60".into(),
                height_cm: Some(5.0),
                length_cm: Some(60.0),
                measured_mps2: 100.0,
                ..case()
            },
        ];
        let report = evaluate(
            &cases,
            &vehicle,
            &ModelOptions::default(),
            &mut Simulator::new(),
        )
        .unwrap();
        let [a, b] = [&report.rows[0], &report.rows[1]];
        // The second case's measurement is far above any simulated peak: a large negative error.
        assert!(b.error_pct < -90.0);
        let s = report.summary;
        assert!(
            (s.mean_abs_error_pct - (a.error_pct.abs() + b.error_pct.abs()) / 2.0).abs() < 1e-12
        );
        assert_eq!(
            s.max_abs_error_pct,
            a.error_pct.abs().max(b.error_pct.abs())
        );
        assert_eq!(
            s.paper_max_abs_error_pct,
            Some(
                a.paper_error_pct
                    .unwrap()
                    .abs()
                    .max(b.paper_error_pct.unwrap().abs())
            )
        );
        assert_eq!(Summary::of(&[]), Summary::default());
    }

    #[test]
    fn a_case_that_cannot_be_simulated_is_named_in_the_error() {
        let vehicle = crate::presets::vehicle("D").unwrap();
        let options = ModelOptions {
            time_step_s: Some(5e-3),
            ..ModelOptions::default()
        };
        let err = evaluate(&[case()], &vehicle, &options, &mut Simulator::new())
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("invalid time step:") && err.contains("10 × 90 at 30 km/h"),
            "{err}"
        );
        let options = ModelOptions {
            lowpass_hz: Some(1500.0),
            ..ModelOptions::default()
        };
        let err = evaluate(&[case()], &vehicle, &options, &mut Simulator::new())
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("invalid lowpass:")
                && err.contains("below 1000 Hz")
                && err.contains("10 × 90 at 30 km/h"),
            "{err}"
        );
    }
}
