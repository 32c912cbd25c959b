//! The non-linear suspension of a vehicle: elastic progressive bump and rebound stops,
//! asymmetric or tabulated dampers, tabulated springs and tyres (see
//! [`crate::model::nonlinear`] for how it is integrated).
//!
//! The paper's model has a linear spring and damper per axle and no stops: past its travel the
//! suspension goes on as if it had unlimited travel. A vehicle file may add a `[suspension]`
//! section with, per axle (`[suspension.front]`, `[suspension.rear]`):
//!
//! * `damper`: compression and rebound coefficients (rebound is typically 2–4 × compression),
//!   each with an optional knee velocity above which a second (digressive) slope applies; or a
//!   force–velocity `table`.
//! * `spring`: a force–compression `table` instead of the linear rate.
//! * `bump_stop`, `rebound_stop`: elastic stops that touch after the axle's `bump_travel_m` /
//!   `rebound_travel_m`, with a progressive force `F = k·δ₀·(δ/δ₀)ⁿ` (k the secant stiffness
//!   at δ₀ = 10 mm of stop deflection δ, n the exponent) or a force–deflection `table`, and
//!   optional Hunt–Crossley damping `F·(1 + α·δ̇)`, which is zero at first touch and so never
//!   makes the force jump.
//! * `tyre`: a load–compression `table` instead of the linear tyre rate.
//! * `strike_force_n`: the stop force that counts as a strike in the verdict.
//!
//! Every part is optional: what is left out is the paper's linear element (the damper's
//! coefficients default to the axle's `damping_ns_per_m`), and stops left out get
//! [`default_stop`]. Tables are force against compression (or velocity) measured from the
//! static ride height; the model uses the change of force from the table's value at 0, so the
//! ride height stays where the linear model has it, and a table is read linearly between its
//! points and extended with its end slopes.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result, num};

/// Which suspension model a run uses.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SuspensionModel {
    /// The paper's linear spring and damper without stops (the default).
    #[default]
    Linear,
    /// The vehicle's `[suspension]` section (or its defaults): stops, asymmetric damper, tables.
    Nonlinear,
}

impl SuspensionModel {
    /// Both models, the default first.
    pub const ALL: [SuspensionModel; 2] = [SuspensionModel::Linear, SuspensionModel::Nonlinear];

    /// The name used on the command line, in files and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            SuspensionModel::Linear => "linear",
            SuspensionModel::Nonlinear => "nonlinear",
        }
    }
}

/// A vehicle's `[suspension]` section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Suspension {
    /// The model a run of this vehicle uses unless the command line says otherwise
    /// (default `linear`: the section is there to be switched on).
    #[serde(default)]
    pub model: SuspensionModel,
    /// Where the values come from (free text, shown nowhere but kept with the data).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub source: String,
    /// The front axle.
    #[serde(default)]
    pub front: AxleSuspension,
    /// The rear axle.
    #[serde(default)]
    pub rear: AxleSuspension,
}

/// One axle's non-linear elements; each left out is the linear one.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AxleSuspension {
    /// The damper; `None` is the axle's linear damping.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damper: Option<Damper>,
    /// The spring; `None` is the axle's linear rate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spring: Option<TableCurve>,
    /// The bump (compression) stop; `None` is [`default_stop`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bump_stop: Option<Stop>,
    /// The rebound (extension) stop; `None` is [`default_stop`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_stop: Option<Stop>,
    /// The tyre's load against compression; `None` is the axle's linear tyre rate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tyre: Option<TableCurve>,
    /// Stop force that counts as a strike (N); `None` is the axle's static sprung load (the
    /// stop then carries more than the whole corner weight: [`default_strike_force_n`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strike_force_n: Option<f64>,
}

/// A damper: coefficients with an optional knee, or a table.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Damper {
    /// Compression (bump) coefficient below the knee (N·s/m); default the axle's damping.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub compression_ns_per_m: Option<f64>,
    /// Rebound (extension) coefficient below the knee (N·s/m); default the axle's damping.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_ns_per_m: Option<f64>,
    /// Knee velocity (m/s) above which the high-speed slopes apply; none: no knee.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub knee_mps: Option<f64>,
    /// Compression slope above the knee (N·s/m); default the low-speed one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub compression_high_ns_per_m: Option<f64>,
    /// Rebound slope above the knee (N·s/m); default the low-speed one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_high_ns_per_m: Option<f64>,
    /// Force–velocity points `[[v, F], …]`, v in m/s (positive compressing), F in N (positive
    /// resisting compression); replaces the coefficients.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table: Option<Vec<[f64; 2]>>,
}

/// A force table against compression `[[x, F], …]` (m, N), read relative to its value at 0.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableCurve {
    /// Points with strictly increasing x and increasing F.
    pub table: Vec<[f64; 2]>,
}

/// An elastic stop past a clearance (the axle's travel).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stop {
    /// Secant stiffness at δ₀ = 10 mm of stop deflection (N/m): `F(δ₀) = k·δ₀`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stiffness_n_per_m: Option<f64>,
    /// Exponent n of `F = k·δ₀·(δ/δ₀)ⁿ` (1 linear, 2–3 progressive); default 2.
    #[serde(default = "default_exponent")]
    pub exponent: f64,
    /// Force–deflection points `[[δ, F], …]` starting at `[0, 0]`; replaces stiffness/exponent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table: Option<Vec<[f64; 2]>>,
    /// Hunt–Crossley damping α (s/m): the force is `F_el·(1 + α·δ̇)`, never below 0.
    #[serde(default)]
    pub damping_s_per_m: f64,
}

fn default_exponent() -> f64 {
    2.0
}

/// Reference deflection of a stop's stiffness (m).
pub const STOP_REFERENCE_M: f64 = 0.010;

/// The stop used where a `[suspension]` section gives none: a progressive polyurethane
/// jounce bumper, `F = k·δ₀·(δ/δ₀)²` with the secant stiffness at 10 mm twenty times the axle's
/// spring rate (about 5 kN at 10 mm and 20 kN at 20 mm for a compact car's 15 kN/m per axle,
/// in the range of published bumper curves, e.g. BASF Cellasto), and α = 0.5 s/m of
/// Hunt–Crossley damping (a restitution near 0.7 at 1 m/s).
pub fn default_stop(spring_rate_n_per_m: f64) -> Stop {
    Stop {
        stiffness_n_per_m: Some(20.0 * spring_rate_n_per_m),
        exponent: 2.0,
        table: None,
        damping_s_per_m: 0.5,
    }
}

/// The strike threshold where none is given: the static sprung load on the axle (N).
pub fn default_strike_force_n(static_sprung_load_n: f64) -> f64 {
    static_sprung_load_n
}

/// Plausibility bounds of the non-linear parameters, both ends included.
pub mod bounds {
    /// Damper coefficients (N·s/m), as the linear damping.
    pub const DAMPING: (f64, f64) = (0.0, 1e6);
    /// Knee velocity (m/s): a real damper's knee lies at 0.05–0.3 m/s.
    pub const KNEE: (f64, f64) = (0.001, 10.0);
    /// Stop secant stiffness (N/m): a soft bumper on a motorcycle to a truck's rubber block.
    pub const STOP_STIFFNESS: (f64, f64) = (100.0, 1e9);
    /// Stop exponent: linear to very progressive.
    pub const EXPONENT: (f64, f64) = (1.0, 5.0);
    /// Hunt–Crossley damping (s/m).
    pub const STOP_DAMPING: (f64, f64) = (0.0, 10.0);
    /// Strike force (N).
    pub const STRIKE_FORCE: (f64, f64) = (1.0, 1e7);
    /// Table abscissa: deflection (m) or velocity (m/s).
    pub const TABLE_X: (f64, f64) = (-10.0, 10.0);
    /// Table force (N).
    pub const TABLE_F: (f64, f64) = (-1e8, 1e8);
    /// Slope between table points (N/m or N·s/m), as the linear rates.
    pub const TABLE_SLOPE: (f64, f64) = (0.0, 1e9);
    /// Points in a table.
    pub const TABLE_POINTS: (usize, usize) = (2, 64);
}

fn check(field: &str, value: f64, (lo, hi): (f64, f64), unit: &str) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::input(
            field,
            format!(
                "{} {unit} is not allowed; it must be from {} to {} {unit}",
                num(value),
                num(lo),
                num(hi)
            ),
        ))
    }
}

fn check_table(field: &str, table: &[[f64; 2]], unit_x: &str, unit_slope: &str) -> Result<()> {
    let (min, max) = bounds::TABLE_POINTS;
    if table.len() < min || table.len() > max {
        return Err(Error::input(
            field,
            format!(
                "{} points are not allowed; a table has {min} to {max} points",
                table.len()
            ),
        ));
    }
    for (i, &[x, f]) in table.iter().enumerate() {
        check(&format!("{field}[{i}][0]"), x, bounds::TABLE_X, unit_x)?;
        check(&format!("{field}[{i}][1]"), f, bounds::TABLE_F, "N")?;
    }
    for (i, pair) in table.windows(2).enumerate() {
        let ([x0, f0], [x1, f1]) = (pair[0], pair[1]);
        if x1 <= x0 {
            return Err(Error::input(
                field,
                format!(
                    "point {} ({} {unit_x}) does not come after point {} ({} {unit_x}); the first column must increase strictly",
                    i + 2,
                    num(x1),
                    i + 1,
                    num(x0)
                ),
            ));
        }
        let slope = (f1 - f0) / (x1 - x0);
        check(
            &format!("{field} slope between points {} and {}", i + 1, i + 2),
            slope,
            bounds::TABLE_SLOPE,
            unit_slope,
        )?;
    }
    Ok(())
}

impl Suspension {
    /// Checks every value; the error names the dotted key (`suspension.front.damper.knee_mps`).
    pub fn validate(&self) -> Result<()> {
        for (name, axle) in [("front", &self.front), ("rear", &self.rear)] {
            axle.validate(&format!("suspension.{name}"))?;
        }
        Ok(())
    }
}

impl AxleSuspension {
    fn validate(&self, prefix: &str) -> Result<()> {
        if let Some(d) = &self.damper {
            let p = format!("{prefix}.damper");
            for (key, value) in [
                ("compression_ns_per_m", d.compression_ns_per_m),
                ("rebound_ns_per_m", d.rebound_ns_per_m),
                ("compression_high_ns_per_m", d.compression_high_ns_per_m),
                ("rebound_high_ns_per_m", d.rebound_high_ns_per_m),
            ] {
                if let Some(v) = value {
                    check(&format!("{p}.{key}"), v, bounds::DAMPING, "N·s/m")?;
                }
            }
            if let Some(v) = d.knee_mps {
                check(&format!("{p}.knee_mps"), v, bounds::KNEE, "m/s")?;
            }
            if let Some(table) = &d.table {
                if d.compression_ns_per_m.is_some()
                    || d.rebound_ns_per_m.is_some()
                    || d.knee_mps.is_some()
                    || d.compression_high_ns_per_m.is_some()
                    || d.rebound_high_ns_per_m.is_some()
                {
                    return Err(Error::input(
                        format!("{p}.table"),
                        "give either a table or coefficients, not both",
                    ));
                }
                check_table(&format!("{p}.table"), table, "m/s", "N·s/m")?;
                let at_rest = Table::from_points(table).value(0.0);
                let scale = table.iter().map(|p| p[1].abs()).fold(1.0, f64::max);
                if at_rest.abs() > 1e-9 * scale {
                    return Err(Error::input(
                        format!("{p}.table"),
                        format!(
                            "the table gives {} N at 0 m/s; a damper pushes nothing at rest, so it must pass through [0, 0]",
                            num(at_rest)
                        ),
                    ));
                }
            } else if (d.compression_high_ns_per_m.is_some() || d.rebound_high_ns_per_m.is_some())
                && d.knee_mps.is_none()
            {
                return Err(Error::input(
                    format!("{p}.knee_mps"),
                    "high-speed slopes need a knee velocity; add knee_mps",
                ));
            }
        }
        if let Some(s) = &self.spring {
            check_table(&format!("{prefix}.spring.table"), &s.table, "m", "N/m")?;
        }
        if let Some(t) = &self.tyre {
            check_table(&format!("{prefix}.tyre.table"), &t.table, "m", "N/m")?;
        }
        for (key, stop) in [
            ("bump_stop", &self.bump_stop),
            ("rebound_stop", &self.rebound_stop),
        ] {
            let Some(stop) = stop else { continue };
            let p = format!("{prefix}.{key}");
            check(
                &format!("{p}.exponent"),
                stop.exponent,
                bounds::EXPONENT,
                "",
            )?;
            check(
                &format!("{p}.damping_s_per_m"),
                stop.damping_s_per_m,
                bounds::STOP_DAMPING,
                "s/m",
            )?;
            match (&stop.table, stop.stiffness_n_per_m) {
                (Some(_), Some(_)) => {
                    return Err(Error::input(
                        format!("{p}.table"),
                        "give either a table or stiffness_n_per_m, not both",
                    ));
                }
                (None, None) => {
                    return Err(Error::input(
                        format!("{p}.stiffness_n_per_m"),
                        "a stop needs stiffness_n_per_m (with exponent) or a table",
                    ));
                }
                (None, Some(k)) => {
                    check(
                        &format!("{p}.stiffness_n_per_m"),
                        k,
                        bounds::STOP_STIFFNESS,
                        "N/m",
                    )?;
                }
                (Some(table), None) => {
                    check_table(&format!("{p}.table"), table, "m", "N/m")?;
                    if table[0] != [0.0, 0.0] {
                        return Err(Error::input(
                            format!("{p}.table"),
                            "a stop table starts at [0, 0], where the stop is first touched",
                        ));
                    }
                }
            }
        }
        if let Some(f) = self.strike_force_n {
            check(
                &format!("{prefix}.strike_force_n"),
                f,
                bounds::STRIKE_FORCE,
                "N",
            )?;
        }
        Ok(())
    }
}

/// A piecewise-linear function: points, and the slopes it is extended with beyond them.
/// Segment `i` (0 ≤ i ≤ n) covers `[x[i−1], x[i])`, with `x[−1] = −∞` and `x[n] = +∞`.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// Breakpoints, strictly increasing (may be empty: a line through the origin).
    pub x: Vec<f64>,
    /// Values at the breakpoints.
    pub y: Vec<f64>,
    /// Slope below the first point (or everywhere when there is none).
    pub left_slope: f64,
    /// Slope above the last point.
    pub right_slope: f64,
}

impl Table {
    /// `y = slope·x`, no breakpoint.
    pub fn line(slope: f64) -> Table {
        Table {
            x: Vec::new(),
            y: Vec::new(),
            left_slope: slope,
            right_slope: slope,
        }
    }

    /// The table through `points` (at least 2), extended with its end slopes.
    pub fn from_points(points: &[[f64; 2]]) -> Table {
        let n = points.len();
        let slope =
            |i: usize| (points[i + 1][1] - points[i][1]) / (points[i + 1][0] - points[i][0]);
        Table {
            x: points.iter().map(|p| p[0]).collect(),
            y: points.iter().map(|p| p[1]).collect(),
            left_slope: slope(0),
            right_slope: slope(n - 2),
        }
    }

    /// The segment that holds `x`.
    pub fn segment(&self, x: f64) -> usize {
        self.x.partition_point(|&b| b <= x)
    }

    /// Number of segments.
    pub fn segments(&self) -> usize {
        self.x.len() + 1
    }

    /// The bounds `[lo, hi)` of a segment.
    pub fn bounds(&self, segment: usize) -> (f64, f64) {
        let lo = if segment == 0 {
            f64::NEG_INFINITY
        } else {
            self.x[segment - 1]
        };
        let hi = self.x.get(segment).copied().unwrap_or(f64::INFINITY);
        (lo, hi)
    }

    /// Slope and intercept of a segment's line (extended beyond its bounds).
    pub fn line_of(&self, segment: usize) -> (f64, f64) {
        let n = self.x.len();
        if n == 0 {
            return (self.left_slope, 0.0);
        }
        let (slope, x0, y0) = if segment == 0 {
            (self.left_slope, self.x[0], self.y[0])
        } else if segment >= n {
            (self.right_slope, self.x[n - 1], self.y[n - 1])
        } else {
            let s =
                (self.y[segment] - self.y[segment - 1]) / (self.x[segment] - self.x[segment - 1]);
            (s, self.x[segment - 1], self.y[segment - 1])
        };
        (slope, y0 - slope * x0)
    }

    /// The value at `x`.
    pub fn value(&self, x: f64) -> f64 {
        let (s, c) = self.line_of(self.segment(x));
        s * x + c
    }

    /// The same table shifted so that it is 0 at x = 0.
    pub fn relative(mut self) -> Table {
        let at_zero = self.value(0.0);
        for y in &mut self.y {
            *y -= at_zero;
        }
        self
    }

    /// Adds a breakpoint at `x` (no change of value).
    pub fn with_breakpoint(mut self, at: f64) -> Table {
        if self.x.contains(&at) {
            return self;
        }
        let value = self.value(at);
        let i = self.segment(at);
        self.x.insert(i, at);
        self.y.insert(i, value);
        self
    }

    /// `∫₀^x` of the table (for the energy stored in a stop).
    pub fn integral(&self, to: f64) -> f64 {
        // Exact for a piecewise-linear function: sum over the segments crossed.
        let mut points = vec![0.0];
        points.extend(self.x.iter().copied().filter(|&b| b > 0.0 && b < to));
        points.push(to);
        points
            .windows(2)
            .map(|w| (w[1] - w[0]) * 0.5 * (self.value(w[0]) + self.value(w[1])))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_is_read_linearly_and_extended_with_its_end_slopes() {
        let t = Table::from_points(&[[-0.1, -100.0], [0.0, 0.0], [0.2, 400.0]]);
        assert_eq!(t.value(-0.2), -200.0);
        assert_eq!(t.value(-0.05), -50.0);
        assert_eq!(t.value(0.1), 200.0);
        assert_eq!(t.value(0.3), 600.0);
        assert_eq!(t.segment(-1.0), 0);
        assert_eq!(t.segment(0.0), 2);
        assert_eq!(t.bounds(1), (-0.1, 0.0));
        assert!((t.integral(0.2) - 40.0).abs() < 1e-12);
        let shifted = Table::from_points(&[[0.0, 5.0], [1.0, 6.0]]).relative();
        assert_eq!(shifted.value(0.0), 0.0);
        let line = Table::line(3.0).with_breakpoint(0.0);
        assert_eq!(line.value(-1.0), -3.0);
        assert_eq!(line.value(2.0), 6.0);
        assert_eq!(line.segments(), 2);
    }

    #[test]
    fn validation_names_the_key_and_range() {
        let mut s = Suspension::default();
        s.front.damper = Some(Damper {
            knee_mps: Some(-1.0),
            ..Damper::default()
        });
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("suspension.front.damper.knee_mps"), "{e}");
        s.front.damper = Some(Damper {
            table: Some(vec![[-1.0, -10.0], [1.0, 30.0]]),
            ..Damper::default()
        });
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("passes") || e.contains("[0, 0]"), "{e}");
        s.front.damper = None;
        s.rear.bump_stop = Some(Stop {
            stiffness_n_per_m: None,
            exponent: 2.0,
            table: Some(vec![[0.0, 0.0], [0.01, 100.0], [0.005, 200.0]]),
            damping_s_per_m: 0.0,
        });
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("suspension.rear.bump_stop.table"), "{e}");
    }
}
