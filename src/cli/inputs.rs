//! The command line's options for reading a profile CSV and for exporting (`--plot`, the
//! compare time series), and the unit-aware reading of lengths and speeds: a value typed in
//! feet or mph is refused in feet or mph.

use clap::{Args, ValueEnum};

use crate::error::{Error, Result};
use crate::model::road::{InputKind, Shape};
use crate::model::scenario::{MAX_SPEED_KMH, Scenario};
use crate::profile_csv::{Column, CsvOptions, Decimal, Separator};
use crate::units;

/// Yes or no.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum YesNo {
    /// Yes.
    Yes,
    /// No.
    No,
}

/// How to read `--profile-file`; every option left out is found from the file, and what was
/// found is noted on stderr when it is not the plain case (comma-separated, two columns,
/// metres).
#[derive(Debug, Clone, Default, Args)]
pub struct ProfileCsvArgs {
    /// Which columns of --profile-file hold x and height: header names or 1-based numbers (x,height or 2,4); needed when a file has more than two columns whose names are not x/distance and height/z.
    #[arg(long, value_name = "X,HEIGHT")]
    pub profile_columns: Option<String>,
    /// Column separator of --profile-file: comma, semicolon or tab [default: a tab, else `;`, else `,` on the first line].
    #[arg(long, value_name = "SEP")]
    pub profile_separator: Option<String>,
    /// Decimal mark of --profile-file: point or comma [default: from the numbers; refused when a number could be read either way].
    #[arg(long, value_name = "MARK")]
    pub profile_decimal: Option<String>,
    /// Unit of the x and height columns of --profile-file: m, cm, mm, in or ft [default: from the column names (x_mm, height (in)), else m].
    #[arg(long, value_name = "UNIT")]
    pub profile_unit: Option<String>,
    /// Whether the first line of --profile-file holds column names [default: yes when none of its fields is a number].
    #[arg(long, value_enum, value_name = "yes|no")]
    pub profile_header: Option<YesNo>,
}

impl ProfileCsvArgs {
    /// The reader's options, each parsed and checked.
    pub fn options(&self) -> Result<CsvOptions> {
        let (x_column, height_column) = match &self.profile_columns {
            Some(text) => {
                let (x, h) = CsvOptions::parse_columns(text)?;
                (Some(x), Some(h))
            }
            None => (None::<Column>, None),
        };
        Ok(CsvOptions {
            separator: self
                .profile_separator
                .as_deref()
                .map(Separator::parse)
                .transpose()?,
            decimal: self
                .profile_decimal
                .as_deref()
                .map(Decimal::parse)
                .transpose()?,
            header: self.profile_header.map(|h| h == YesNo::Yes),
            x_column,
            height_column,
            unit: self.profile_unit.clone(),
        })
    }

    /// The first of these options that is given, by its flag.
    pub fn first_given(&self) -> Option<&'static str> {
        [
            (self.profile_columns.is_some(), "--profile-columns"),
            (self.profile_separator.is_some(), "--profile-separator"),
            (self.profile_decimal.is_some(), "--profile-decimal"),
            (self.profile_unit.is_some(), "--profile-unit"),
            (self.profile_header.is_some(), "--profile-header"),
        ]
        .into_iter()
        .find(|(given, _)| *given)
        .map(|(_, flag)| flag)
    }
}

/// A length typed for a shape input (`--height 3in`): in metres, refused in the unit typed when
/// it is outside the input's own range.
pub fn shape_length(
    shape: Shape,
    key: crate::model::road::InputKey,
    field: &str,
    text: &str,
) -> Result<f64> {
    let q = units::parse_length(field, text)?;
    if q.unit != "m"
        && let Some(input) = shape.input(key)
        && let InputKind::Length { min_m, max_m, .. } = input.kind
    {
        q.check_range(field, min_m, max_m)?;
    }
    Ok(q.si)
}

/// A speed typed on the command line (`30`, `20mph`): in m/s, refused in the unit typed when
/// it is not above 0 and at most [`MAX_SPEED_KMH`].
pub fn speed_mps(field: &str, text: &str) -> Result<f64> {
    let q = units::parse_speed(field, text)?;
    let max = crate::model::scenario::kmh_to_mps(MAX_SPEED_KMH);
    if q.unit != "km/h" && !(q.si > 0.0 && crate::error::at_most(q.si, max)) {
        return Err(Error::input(
            field,
            format!(
                "{} {} is not allowed; the speed must be above 0 and at most {} ({} km/h)",
                crate::error::num_apart(q.typed, max / q.factor),
                q.unit,
                q.show(max),
                MAX_SPEED_KMH
            ),
        ));
    }
    Ok(q.si)
}

/// A range `start:stop:step` whose parts carry at most one unit between them: `10:40:5mph` and
/// `10mph:40mph:5mph` are both in mph; a bare part takes the unit the others give, and parts
/// with different units are refused.
pub fn range_parts<'a>(field: &str, text: &'a str) -> Result<Vec<String>> {
    let parts: Vec<&'a str> = text.split(':').collect();
    let suffix = |part: &str| -> String {
        let part = part.trim();
        let end = part
            .char_indices()
            .find(|&(i, c)| {
                !(c.is_ascii_digit()
                    || c == '.'
                    || ((c == '-' || c == '+')
                        && (i == 0 || matches!(part.as_bytes()[i - 1], b'e' | b'E')))
                    || ((c == 'e' || c == 'E')
                        && i > 0
                        && part[i + 1..]
                            .starts_with(|n: char| n.is_ascii_digit() || n == '-' || n == '+')))
            })
            .map_or(part.len(), |(i, _)| i);
        part[end..].trim().to_ascii_lowercase()
    };
    let mut units: Vec<String> = parts
        .iter()
        .map(|p| suffix(p))
        .filter(|u| !u.is_empty())
        .collect();
    units.dedup();
    match units.as_slice() {
        [] => Ok(parts.iter().map(|p| p.to_string()).collect()),
        [unit] => Ok(parts
            .iter()
            .map(|p| {
                if suffix(p).is_empty() {
                    format!("{}{unit}", p.trim())
                } else {
                    p.to_string()
                }
            })
            .collect()),
        _ => Err(Error::input(
            field,
            format!(
                "`{text}` mixes units ({}); give one unit for the whole range (10:40:5mph)",
                units.join(", ")
            ),
        )),
    }
}

/// Tells the user, on stderr, when a time step given with `--time-step` under-resolves a
/// profile's shortest segment (the run goes ahead as asked).
pub fn warn_resolution(scenarios: &[&Scenario]) {
    for scenario in scenarios {
        if let Ok(timing) = scenario.run_timing()
            && let Some(warning) = timing.resolution
        {
            eprintln!("bumpsim: warning: {warning}");
            return;
        }
    }
}

/// `--plot FILE.svg`.
#[derive(Debug, Clone, Default, Args)]
pub struct PlotArgs {
    /// Also write the figure of this command to FILE as SVG (axes with units, legend, the verdict in the caption); an existing file is replaced.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<std::path::PathBuf>,
}

impl PlotArgs {
    /// Writes `figure()` to the file when `--plot` was given.
    pub fn write(&self, figure: impl FnOnce() -> crate::plot::Figure) -> Result<()> {
        if let Some(path) = &self.plot {
            crate::plot::save_svg(&figure(), path)?;
        }
        Ok(())
    }
}
