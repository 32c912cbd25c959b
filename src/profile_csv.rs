//! Measured bump profiles from CSV files, as spreadsheets, loggers and profilometers write them.
//!
//! The reader (the `csv` crate underneath) takes a UTF-8 byte-order mark, CRLF or LF line ends,
//! quoted fields, `,`, `;` or tab between columns, decimal points or decimal commas, a header
//! line or none, `#` comment lines and blank lines, and any number of columns of which two are
//! x and height. What it cannot know it does not guess: a number that reads two ways (`1,234`
//! in a comma-separated file), a file that mixes decimal points and commas, several columns
//! with no way to tell which are x and height, or a unit in a column name that disagrees with
//! the one asked for, are refused with what to say instead. What it did assume from the file
//! (the separator, decimal commas, columns found by name, a unit read from a column name) is
//! listed in [`ProfileCsv::assumed`], so that a command can tell the user.
//!
//! Every error names the file and the line, and the column when one field is to blame.

use std::path::Path;

use crate::error::{Error, Result};
use crate::model::road::ProfileTable;

/// A column chosen by its 1-based position or by its name in the header line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Column {
    /// 1-based position.
    Index(usize),
    /// Name in the header line (compared without regard to case or surrounding spaces).
    Name(String),
}

impl Column {
    /// `2` is the second column, anything else a name.
    pub fn parse(text: &str) -> Result<Column> {
        let text = text.trim();
        if text.is_empty() {
            return Err(Error::input(
                "profile columns",
                "a column is empty; give a column name or a 1-based number",
            ));
        }
        match text.parse::<usize>() {
            Ok(0) => Err(Error::input(
                "profile columns",
                "column 0 does not exist; columns are numbered from 1",
            )),
            Ok(i) => Ok(Column::Index(i)),
            Err(_) => Ok(Column::Name(text.to_string())),
        }
    }
}

impl std::fmt::Display for Column {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Column::Index(i) => write!(f, "{i}"),
            Column::Name(name) => write!(f, "`{name}`"),
        }
    }
}

/// What separates the columns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Separator {
    /// `,`
    Comma,
    /// `;` (spreadsheets in locales with a decimal comma)
    Semicolon,
    /// a tab
    Tab,
}

impl Separator {
    /// By name (`comma`, `semicolon`, `tab`) or the character itself.
    pub fn parse(text: &str) -> Result<Separator> {
        match text.trim().to_ascii_lowercase().as_str() {
            "comma" | "," => Ok(Separator::Comma),
            "semicolon" | ";" => Ok(Separator::Semicolon),
            "tab" | "\\t" | "\t" => Ok(Separator::Tab),
            _ => Err(Error::input(
                "profile separator",
                format!("`{text}` is not a separator; use comma, semicolon or tab"),
            )),
        }
    }

    fn byte(self) -> u8 {
        match self {
            Separator::Comma => b',',
            Separator::Semicolon => b';',
            Separator::Tab => b'\t',
        }
    }

    /// Its name, as [`Separator::parse`] takes it.
    pub fn name(self) -> &'static str {
        match self {
            Separator::Comma => "comma",
            Separator::Semicolon => "semicolon",
            Separator::Tab => "tab",
        }
    }
}

/// The decimal mark of the numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Decimal {
    /// `0.05`
    Point,
    /// `0,05`
    Comma,
}

impl Decimal {
    /// `point` (or `.`) or `comma` (or `,`).
    pub fn parse(text: &str) -> Result<Decimal> {
        match text.trim().to_ascii_lowercase().as_str() {
            "point" | "." | "dot" => Ok(Decimal::Point),
            "comma" | "," => Ok(Decimal::Comma),
            _ => Err(Error::input(
                "profile decimal",
                format!("`{text}` is not a decimal mark; use point or comma"),
            )),
        }
    }
}

/// How to read a profile CSV; every field left `None` is found from the file (see the module
/// documentation for what is and is not guessed).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CsvOptions {
    /// The column separator.
    pub separator: Option<Separator>,
    /// The decimal mark.
    pub decimal: Option<Decimal>,
    /// Whether the first line (after comments) holds column names.
    pub header: Option<bool>,
    /// The column of x (distance along the road).
    pub x_column: Option<Column>,
    /// The column of the height.
    pub height_column: Option<Column>,
    /// The unit of both columns (a length unit name: `m`, `mm`, `cm`, `in`, `ft`).
    pub unit: Option<String>,
}

impl CsvOptions {
    /// `X,HEIGHT`: two column names or 1-based numbers.
    pub fn parse_columns(text: &str) -> Result<(Column, Column)> {
        let parts: Vec<&str> = text.split(',').collect();
        let [x, height] = parts.as_slice() else {
            return Err(Error::input(
                "profile columns",
                format!(
                    "`{text}` is not X,HEIGHT; give the two columns by name or 1-based number (x,height or 1,3)"
                ),
            ));
        };
        Ok((Column::parse(x)?, Column::parse(height)?))
    }

    /// True when nothing is set: the file alone says how to read it.
    pub fn is_default(&self) -> bool {
        *self == CsvOptions::default()
    }
}

/// A profile read from CSV, with what the reader assumed to read it.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileCsv {
    /// The points, checked.
    pub table: ProfileTable,
    /// What the file did not say and the reader took from it, one sentence each (empty for a
    /// plain comma-separated file of two columns in metres).
    pub assumed: Vec<String>,
}

/// The names a column of x or of height is recognised by, without a unit.
const X_NAMES: &[&str] = &["x", "s", "distance", "station", "chainage", "position"];
const HEIGHT_NAMES: &[&str] = &["height", "h", "z", "y", "elevation"];

/// The length units a column may be in, with their factor to metres.
const UNITS: &[(&str, f64)] = &[
    ("m", 1.0),
    ("cm", 1e-2),
    ("mm", 1e-3),
    ("in", crate::units::INCH_M),
    ("ft", crate::units::FOOT_M),
];

fn unit_factor(name: &str) -> Option<(&'static str, f64)> {
    let name = name.trim().to_ascii_lowercase();
    UNITS.iter().copied().find(|&(n, _)| n == name)
}

/// A column name split into its base and the unit it carries: `x_mm`, `x (mm)`, `x [mm]`,
/// `height/mm` → (`x`, `mm`). A suffix that is not a length unit stays part of the name.
fn split_unit(name: &str) -> (String, Option<(&'static str, f64)>) {
    let name = name.trim();
    for (open, close) in [('(', ')'), ('[', ']')] {
        if let Some(start) = name.rfind(open)
            && name.ends_with(close)
            && let Some(unit) = unit_factor(&name[start + 1..name.len() - 1])
        {
            return (name[..start].trim().to_ascii_lowercase(), Some(unit));
        }
    }
    for separator in ['_', '/', ' '] {
        if let Some(at) = name.rfind(separator)
            && let Some(unit) = unit_factor(&name[at + 1..])
        {
            return (name[..at].trim().to_ascii_lowercase(), Some(unit));
        }
    }
    (name.to_ascii_lowercase(), None)
}

/// One record of the file: its line and its fields.
struct Record {
    line: usize,
    fields: Vec<String>,
}

/// Reads a profile CSV; `path` names the file in messages.
pub fn read_profile_csv(text: &str, path: &Path, options: &CsvOptions) -> Result<ProfileCsv> {
    let at = |line: Option<usize>, message: String| Error::File {
        path: path.to_path_buf(),
        line,
        message,
    };
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut assumed = Vec::new();

    let (separator, separator_line) = match options.separator {
        Some(s) => (s, None),
        None => detect_separator(text).ok_or_else(|| {
            at(
                None,
                "no profile points: the file has nothing but blank lines and # comments, and a profile needs at least 3 points (road level, the bump, road level)"
                    .to_string(),
            )
        })?,
    };
    if let Some(line) = separator_line
        && separator != Separator::Comma
    {
        assumed.push(format!(
            "columns separated by {} (from line {line})",
            match separator {
                Separator::Semicolon => "`;`",
                Separator::Tab => "tabs",
                Separator::Comma => "`,`",
            }
        ));
    }

    let mut reader = csv::ReaderBuilder::new()
        .delimiter(separator.byte())
        .has_headers(false)
        .flexible(true)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    // Lines are counted from the byte offsets: the reader's own line count skips comment
    // lines and counts a CRLF line end once per record only.
    let newlines: Vec<usize> = text
        .bytes()
        .enumerate()
        .filter(|&(_, b)| b == b'\n')
        .map(|(i, _)| i)
        .collect();
    let bytes = text.as_bytes();
    let line_of = |byte: u64| {
        // A record may be said to start at the line end before it (the `\n` of a CRLF).
        let mut at = usize::try_from(byte).unwrap_or(usize::MAX).min(bytes.len());
        while at < bytes.len() && matches!(bytes[at], b'\r' | b'\n') {
            at += 1;
        }
        newlines.partition_point(|&i| i < at) + 1
    };
    let mut records = Vec::new();
    for result in reader.records() {
        let record = result.map_err(|e| {
            let line = e.position().map(|p| line_of(p.byte()));
            at(line, format!("cannot read the CSV: {e}"))
        })?;
        let line = record.position().map_or(0, |p| line_of(p.byte()));
        if record.iter().all(str::is_empty) {
            continue;
        }
        records.push(Record {
            line,
            fields: record.iter().map(str::to_string).collect(),
        });
    }
    let Some(first) = records.first() else {
        return Err(at(
            None,
            "no profile points: the file has nothing but blank lines and # comments, and a profile needs at least 3 points (road level, the bump, road level)"
                .to_string(),
        ));
    };

    let header = match options.header {
        Some(h) => h,
        None => first.fields.iter().all(|f| {
            parse_number(f, Decimal::Point).is_err() && parse_number(f, Decimal::Comma).is_err()
        }),
    };
    let header_names: Option<Vec<String>> = header.then(|| first.fields.clone());
    let width = first.fields.len();
    let data = if header { &records[1..] } else { &records[..] };

    // Every data line has as many fields as the first line: a stray separator (a decimal comma
    // in a comma-separated file) would otherwise shift the columns silently.
    for record in data {
        if record.fields.len() != width {
            let hint = if separator == Separator::Comma {
                "; if commas are decimal marks here, separate the columns with `;` or tabs"
            } else {
                ""
            };
            return Err(at(
                Some(record.line),
                format!(
                    "{} field(s) where line {} has {width}{hint}",
                    record.fields.len(),
                    first.line
                ),
            ));
        }
    }

    // The two columns.
    let resolve = |column: &Column, role: &str| -> Result<usize> {
        match column {
            Column::Index(i) if *i <= width => Ok(i - 1),
            Column::Index(i) => Err(at(
                Some(first.line),
                format!("the {role} column is {i}, but the lines have {width} column(s)"),
            )),
            Column::Name(name) => {
                let Some(names) = &header_names else {
                    return Err(at(
                        Some(first.line),
                        format!(
                            "the {role} column is named `{name}`, but the file has no header line; give it by its 1-based number"
                        ),
                    ));
                };
                let wanted = name.trim().to_ascii_lowercase();
                names
                    .iter()
                    .position(|n| n.trim().to_ascii_lowercase() == wanted)
                    .or_else(|| names.iter().position(|n| split_unit(n).0 == wanted))
                    .ok_or_else(|| {
                        at(
                            Some(first.line),
                            format!(
                                "no column named `{name}` for {role}; the header has {}",
                                names
                                    .iter()
                                    .map(|n| format!("`{n}`"))
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            ),
                        )
                    })
            }
        }
    };
    if width < 2 {
        return Err(at(
            Some(first.line),
            format!(
                "one value (`{}`) where x and height are needed, separated by a comma, `;` or a tab",
                first.fields[0]
            ),
        ));
    }
    let (x_col, height_col) = match (&options.x_column, &options.height_column) {
        (Some(x), Some(h)) => (resolve(x, "x")?, resolve(h, "height")?),
        (Some(_), None) | (None, Some(_)) => {
            return Err(Error::input(
                "profile columns",
                "give both columns, x and height, or neither",
            ));
        }
        (None, None) if width == 2 => (0, 1),
        (None, None) => {
            let by_name = header_names.as_ref().and_then(|names| {
                let find = |wanted: &[&str]| {
                    let hits: Vec<usize> = names
                        .iter()
                        .enumerate()
                        .filter(|(_, n)| wanted.contains(&split_unit(n).0.as_str()))
                        .map(|(i, _)| i)
                        .collect();
                    (hits.len() == 1).then(|| hits[0])
                };
                Some((find(X_NAMES)?, find(HEIGHT_NAMES)?))
            });
            match (by_name, &header_names) {
                (Some((x, h)), Some(names)) => {
                    assumed.push(format!(
                        "x from column {} (`{}`) and height from column {} (`{}`), by their names",
                        x + 1,
                        names[x],
                        h + 1,
                        names[h]
                    ));
                    (x, h)
                }
                _ => {
                    let hint = if separator == Separator::Comma && header_names.is_none() {
                        " (if commas are decimal marks here, separate the columns with `;` or tabs)"
                    } else {
                        ""
                    };
                    return Err(at(
                        Some(first.line),
                        format!(
                            "{width} columns, and bumpsim cannot tell which hold x and height{hint}; name them with --profile-columns X,HEIGHT (header names or 1-based numbers, e.g. 1,3)"
                        ),
                    ));
                }
            }
        }
    };
    if x_col == height_col {
        return Err(Error::input(
            "profile columns",
            format!("x and height are both column {}", x_col + 1),
        ));
    }

    // The unit: asked for, or read from the column names, or metres.
    let asked = match &options.unit {
        Some(name) => Some(unit_factor(name).ok_or_else(|| {
            Error::input(
                "profile unit",
                format!("`{name}` is not a length unit; use m, cm, mm, in or ft"),
            )
        })?),
        None => None,
    };
    let mut factors = [1.0; 2];
    for (slot, (col, role)) in [(x_col, "x"), (height_col, "height")]
        .into_iter()
        .enumerate()
    {
        let from_name = header_names.as_ref().and_then(|n| split_unit(&n[col]).1);
        let unit = match (asked, from_name) {
            (Some(a), Some(n)) if a.0 != n.0 => {
                return Err(at(
                    Some(first.line),
                    format!(
                        "column {} (`{}`) says {}, but the unit asked for is {}; drop one of them",
                        col + 1,
                        header_names.as_ref().map_or("", |n| n[col].as_str()),
                        n.0,
                        a.0
                    ),
                ));
            }
            (Some(a), _) => a,
            (None, Some(n)) => {
                if n.0 != "m" {
                    assumed.push(format!(
                        "{role} in {} (from the column name `{}`)",
                        n.0,
                        header_names.as_ref().map_or("", |h| h[col].as_str())
                    ));
                }
                n
            }
            (None, None) => ("m", 1.0),
        };
        factors[slot] = unit.1;
    }

    // The decimal mark.
    let decimal = match options.decimal {
        Some(d) => d,
        None => {
            let mut first_point = None;
            let mut first_comma = None;
            for record in data {
                for &col in &[x_col, height_col] {
                    let field = &record.fields[col];
                    let (has_point, has_comma) = (field.contains('.'), field.contains(','));
                    if has_point && has_comma {
                        return Err(at(
                            Some(record.line),
                            format!(
                                "column {}: `{field}` has both a point and a comma; thousands separators are not read, write the number without them",
                                col + 1
                            ),
                        ));
                    }
                    if has_point && first_point.is_none() {
                        first_point = Some((record.line, col, field.clone()));
                    }
                    if has_comma && first_comma.is_none() {
                        first_comma = Some((record.line, col, field.clone()));
                    }
                }
            }
            match (first_point, first_comma) {
                (_, None) => Decimal::Point,
                (Some((pl, pc, p)), Some((cl, cc, c))) => {
                    return Err(at(
                        Some(cl.max(pl)),
                        format!(
                            "the numbers mix decimal points (`{p}`, line {pl} column {}) and commas (`{c}`, line {cl} column {}); say which is the decimal mark with --profile-decimal point or comma",
                            pc + 1,
                            cc + 1
                        ),
                    ));
                }
                (None, Some((line, col, field))) if separator == Separator::Comma => {
                    // A group of three digits after the comma reads as a thousands separator too.
                    let thousands = field
                        .rsplit(',')
                        .next()
                        .is_some_and(|g| g.len() == 3 && g.bytes().all(|b| b.is_ascii_digit()));
                    let reading = if thousands {
                        format!(
                            "could be {} or {}",
                            field.replace(',', "."),
                            field.replace(',', "")
                        )
                    } else {
                        format!(
                            "has a comma (a decimal comma, {}?)",
                            field.replace(',', ".")
                        )
                    };
                    return Err(at(
                        Some(line),
                        format!(
                            "column {}: `{field}` {reading}; in a comma-separated file bumpsim does not guess: pass --profile-decimal comma if commas are decimal marks, or write the number without a thousands separator",
                            col + 1,
                        ),
                    ));
                }
                (None, Some((line, _, field))) => {
                    assumed.push(format!("decimal commas (from `{field}` on line {line})"));
                    Decimal::Comma
                }
            }
        }
    };

    let mut points = Vec::with_capacity(data.len());
    let mut lines = Vec::with_capacity(data.len());
    for record in data {
        let mut value = [0.0; 2];
        for (slot, (col, role)) in [(x_col, "x"), (height_col, "height")]
            .into_iter()
            .enumerate()
        {
            let field = &record.fields[col];
            let number = parse_number(field, decimal).map_err(|why| {
                at(
                    Some(record.line),
                    format!("column {} ({role}): `{field}` {why}", col + 1),
                )
            })?;
            value[slot] = number * factors[slot];
        }
        points.push((value[0], value[1]));
        lines.push(record.line);
    }
    let table = ProfileTable::new(path.display().to_string(), points).map_err(|e| {
        let line = e.index.and_then(|i| lines.get(i).copied());
        let column = if e.message.starts_with("x =") {
            Some(x_col)
        } else if e.message.starts_with("height =") {
            Some(height_col)
        } else {
            None
        };
        let message = match (line, column) {
            (Some(_), Some(c)) => format!("column {}: {}", c + 1, e.message),
            _ => e.message.clone(),
        };
        at(line, message)
    })?;
    Ok(ProfileCsv { table, assumed })
}

/// A number with the given decimal mark; the error says why it is not one.
fn parse_number(field: &str, decimal: Decimal) -> Result<f64, String> {
    let field = field.trim();
    if field.is_empty() {
        return Err("is empty; every line needs x and height".to_string());
    }
    let text = match decimal {
        Decimal::Point if field.contains(',') => {
            return Err(
                "has a comma, and the decimal mark is a point (say --profile-decimal comma if commas are decimal marks)".to_string(),
            );
        }
        Decimal::Point => field.to_string(),
        Decimal::Comma if field.contains('.') => {
            return Err(
                "has a point, and the decimal mark is a comma; thousands separators are not read"
                    .to_string(),
            );
        }
        Decimal::Comma => field.replace(',', "."),
    };
    let value: f64 = text
        .parse()
        .map_err(|_| "is not a number (metres unless a unit is given, e.g. 0.05)".to_string())?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err("is not a finite number".to_string())
    }
}

/// The separator of the first line that is not blank or a comment, outside quotes: a tab, else
/// `;`, else `,` (a single column gives `,`, and the reader then says what is missing). Returns
/// it with the 1-based line it was read from.
fn detect_separator(text: &str) -> Option<(Separator, Option<usize>)> {
    let (index, line) = text
        .lines()
        .enumerate()
        .find(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))?;
    let mut quoted = false;
    let (mut tabs, mut semicolons) = (0, 0);
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            '\t' if !quoted => tabs += 1,
            ';' if !quoted => semicolons += 1,
            _ => {}
        }
    }
    let separator = if tabs > 0 {
        Separator::Tab
    } else if semicolons > 0 {
        Separator::Semicolon
    } else {
        Separator::Comma
    };
    Some((separator, Some(index + 1)))
}
