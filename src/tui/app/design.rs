//! The design tab: a map of one metric over two dimensions of the current bump's shape (height
//! × length for a hump, height × ramp length for a flat-top) at the current speed, with the
//! feasible designs of the design search for the fleet on screen, and a cursor that takes one
//! design into the simulation view.
//!
//! The grid is made around the bump it was made for: each dimension from half to twice its
//! value (within the shape's limits) in [`GRID_STEPS`] values. It is made again when the bump
//! changes (its shape or a dimension typed in the inputs, or a design taken with Enter), and the
//! cursor starts on the current bump's cell.

use crate::error::Error;
use crate::model::comfort::ComfortReaction;
use crate::model::road::Bump;
use crate::model::road::flat_top::RampShape;
use crate::model::road::inputs::{InputKey, InputKind, InputValue, Shape};
use crate::model::scenario::Scenario;
use crate::model::studies::design::{DesignRequest, FreeDimension, Member, Role};
use crate::model::studies::map::{MapAxis, MapInput, MapMetric};
use crate::tui::app::{Effect, next};
use crate::tui::keys::Action;
use crate::tui::worker::Analysis;

/// Values along each axis of the design map: half to twice the current value in steps of an
/// eighth of it.
pub const GRID_STEPS: usize = 13;

/// The two dimensions of the map and the bump they were made around.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The bump the grid was made around.
    pub around: Bump,
    /// The horizontal dimension (length, or a flat-top's ramp length).
    pub x: FreeDimension,
    /// The vertical dimension (height).
    pub y: FreeDimension,
}

impl Grid {
    /// The grid around `bump`: `None` for a measured profile, which has no dimensions.
    pub fn around(bump: &Bump) -> Option<Grid> {
        let shape = bump.shape();
        let x_key = match shape {
            Shape::Profile => return None,
            Shape::FlatTop => InputKey::RampLengthM,
            Shape::Circular | Shape::Parabolic | Shape::Cosine => InputKey::LengthM,
        };
        Some(Grid {
            around: bump.clone(),
            x: dimension(bump, x_key)?,
            y: dimension(bump, InputKey::HeightM)?,
        })
    }

    /// The bump input along the horizontal axis (a grid is made of the bump's own inputs only,
    /// see [`Grid::around`]).
    pub fn x_key(&self) -> InputKey {
        self.x.key.input().unwrap_or(InputKey::LengthM)
    }

    /// The bump input along the vertical axis (the height).
    pub fn y_key(&self) -> InputKey {
        self.y.key.input().unwrap_or(InputKey::HeightM)
    }

    /// The index of the value nearest `value` along a dimension.
    fn nearest(dimension: &FreeDimension, value: f64) -> usize {
        dimension
            .values()
            .iter()
            .enumerate()
            .min_by(|(_, a), (_, b)| (*a - value).abs().total_cmp(&(*b - value).abs()))
            .map_or(0, |(i, _)| i)
    }

    /// The cell of the bump the grid was made around: (column, row from the lowest height).
    pub fn home(&self) -> (usize, usize) {
        let value = |key| match self.around.input(key) {
            Some(InputValue::Length(v)) => v,
            _ => 0.0,
        };
        (
            Grid::nearest(&self.x, value(self.x_key())),
            Grid::nearest(&self.y, value(self.y_key())),
        )
    }

    /// The two dimensions of a cell in words: `height 6 cm × length 4 m`.
    pub fn describe(&self, (i, j): (usize, usize)) -> String {
        let (x, y) = (self.x.values(), self.y.values());
        format!(
            "{} {} × {} {}",
            dimension_name(self.y_key()),
            length_text(y.get(j).copied().unwrap_or(f64::NAN)),
            dimension_name(self.x_key()),
            length_text(x.get(i).copied().unwrap_or(f64::NAN)),
        )
    }

    /// The two dimensions of a cell, height first: `6 cm × 4 m`.
    pub fn short(&self, (i, j): (usize, usize)) -> String {
        let (x, y) = (self.x.values(), self.y.values());
        format!(
            "{} × {}",
            length_text(y.get(j).copied().unwrap_or(f64::NAN)),
            length_text(x.get(i).copied().unwrap_or(f64::NAN)),
        )
    }

    /// The map's axes.
    pub fn axes(&self) -> (MapAxis, MapAxis) {
        let axis = |key: InputKey, d: &FreeDimension| MapAxis {
            input: MapInput::Bump(key),
            values: d.values(),
        };
        (axis(self.x_key(), &self.x), axis(self.y_key(), &self.y))
    }

    /// The bump at a cell: the bump the grid was made around with the two dimensions set;
    /// `None` where the shape does not allow the pair (a hump higher than half its length).
    pub fn bump_at(&self, (i, j): (usize, usize)) -> Option<Bump> {
        let mut bump = self.around.clone();
        let (x, y) = (self.x.values(), self.y.values());
        bump.set_input(self.x_key(), InputValue::Length(*x.get(i)?))
            .ok()?;
        bump.set_input(self.y_key(), InputValue::Length(*y.get(j)?))
            .ok()?;
        bump.validate().ok()?;
        Some(bump)
    }

    /// The design search over the grid for the fleet of `scenarios` (every vehicle on screen,
    /// each calmed), at the design speed `speed_kmh` with the legal speed 20 km/h above it;
    /// the model options are those of the selected (last) scenario.
    pub fn request(
        &self,
        scenarios: &[Scenario],
        criteria: crate::model::studies::check::DesignCriteria,
    ) -> Result<DesignRequest, Error> {
        let template = scenarios
            .last()
            .cloned()
            .ok_or_else(|| Error::input("vehicle", "no vehicle selected"))?;
        let shape = self.around.shape();
        let ramp_shape = match self.around.input(InputKey::RampShape) {
            Some(InputValue::Choice(name)) => RampShape::from_name(name)?,
            _ => RampShape::Straight,
        };
        let fixed = shape
            .inputs()
            .iter()
            .filter(|i| matches!(i.kind, InputKind::Length { .. }))
            .filter(|i| i.key != self.x_key() && i.key != self.y_key())
            .filter_map(|i| match self.around.input(i.key) {
                Some(InputValue::Length(v)) => Some((i.key, v)),
                _ => None,
            })
            .collect();
        let request = DesignRequest {
            shape,
            ramp_shape,
            fixed,
            free: vec![self.x, self.y],
            fleet: scenarios
                .iter()
                .map(|s| Member {
                    vehicle: s.vehicle.clone(),
                    role: Role::Calmed,
                    straddle: false,
                })
                .collect(),
            criteria,
            template,
            model: crate::model::studies::design::DesignModel::Half,
        };
        request.validate()?;
        Ok(request)
    }
}

/// A dimension's name in words (`ramp length`).
pub fn dimension_name(key: InputKey) -> &'static str {
    match key {
        InputKey::LengthM => "length",
        InputKey::HeightM => "height",
        InputKey::RampLengthM => "ramp length",
        InputKey::PlateauLengthM => "plateau length",
        InputKey::RampShape => "ramp shape",
        InputKey::File => "profile file",
    }
}

/// A length in centimetres below a metre, to a tenth of a millimetre (`6.75 cm`), else in metres
/// to the millimetre (`2.25 m`).
pub fn length_text(m: f64) -> String {
    if m < 1.0 {
        format!(
            "{} cm",
            crate::format::trim_float((m * 1e4).round() / 100.0)
        )
    } else {
        format!("{} m", crate::format::trim_float((m * 1e3).round() / 1e3))
    }
}

/// Half to twice the bump's value of `key`, within the input's static range.
fn dimension(bump: &Bump, key: InputKey) -> Option<FreeDimension> {
    let Some(InputValue::Length(value)) = bump.input(key) else {
        return None;
    };
    let input = bump.shape().input(key)?;
    let InputKind::Length {
        min_m,
        min_inclusive,
        max_m,
        ..
    } = input.kind
    else {
        return None;
    };
    let round = |v: f64| (v * 1e6).round() / 1e6;
    let mut min = round(value * 0.5);
    if min < min_m || (!min_inclusive && min <= min_m) {
        min = if min_inclusive { min_m } else { value };
    }
    let max = round(value * 2.0).min(max_m).max(min);
    let steps = if max > min { GRID_STEPS } else { 1 };
    Some(FreeDimension {
        key: key.into(),
        min,
        max,
        steps,
    })
}

/// The design tab's state.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// The metric the map is drawn in.
    pub metric: MapMetric,
    /// The grid on screen; `None` until the tab is first shown, or for a measured profile.
    pub grid: Option<Grid>,
    /// The cell under the cursor: (column, row counted from the lowest height).
    pub cursor: (usize, usize),
    /// The legal speed is the design speed (the speed input) plus this (km/h).
    pub legal_margin_kmh: f64,
    /// How the legal speed must punish: an ISO 2631-1 reaction of the MTVV, or `None` for the
    /// peak beyond 0.5 g.
    pub legal_reaction: Option<ComfortReaction>,
}

/// The rules for "unpleasant at the legal speed" the view cycles through (`None`: the peak).
const PUNISHMENTS: [Option<ComfortReaction>; 4] = [
    Some(ComfortReaction::FairlyUncomfortable),
    Some(ComfortReaction::Uncomfortable),
    Some(ComfortReaction::VeryUncomfortable),
    None,
];

/// Steps of the legal speed (km/h), and the nearest it may come to the design speed.
const LEGAL_STEP_KMH: f64 = 5.0;

impl Default for Design {
    /// The peak vertical acceleration; no grid yet.
    fn default() -> Self {
        Design {
            metric: MapMetric::Acceleration,
            grid: None,
            cursor: (0, 0),
            legal_margin_kmh: crate::model::studies::check::DEFAULT_LEGAL_MARGIN_KMH,
            legal_reaction: Some(crate::model::studies::design::DEFAULT_LEGAL_REACTION),
        }
    }
}

impl Design {
    /// Makes the grid again around `bump` when it is not the bump the grid was made around;
    /// the cursor then goes to the bump's cell.
    pub fn follow(&mut self, bump: &Bump) {
        if self.grid.as_ref().is_some_and(|g| g.around == *bump) {
            return;
        }
        self.grid = Grid::around(bump);
        self.cursor = self.grid.as_ref().map_or((0, 0), Grid::home);
    }

    /// Applies an action of the design tab's or its map's scope. [`Action::TakeDesign`] is
    /// the app's (it changes the inputs and the tab).
    pub fn handle(&mut self, action: Action) -> Effect {
        match action {
            Action::LegalFaster => {
                self.legal_margin_kmh = (self.legal_margin_kmh + LEGAL_STEP_KMH).min(200.0);
                return Effect::RECOMPUTE;
            }
            Action::LegalSlower => {
                self.legal_margin_kmh =
                    (self.legal_margin_kmh - LEGAL_STEP_KMH).max(LEGAL_STEP_KMH);
                return Effect::RECOMPUTE;
            }
            Action::NextPunishment => {
                let i = PUNISHMENTS
                    .iter()
                    .position(|p| *p == self.legal_reaction)
                    .map_or(0, |i| (i + 1) % PUNISHMENTS.len());
                self.legal_reaction = PUNISHMENTS[i];
                return Effect::RECOMPUTE;
            }
            _ => {}
        }
        let Some(grid) = &self.grid else {
            return Effect::NONE;
        };
        let (columns, rows) = (grid.x.steps, grid.y.steps);
        let (i, j) = self.cursor;
        self.cursor = match action {
            Action::NextMetric => {
                self.metric = next(&MapMetric::ALL, self.metric);
                // Every metric is in the map on screen: nothing to compute.
                return Effect::NONE;
            }
            Action::MapLeft => (i.saturating_sub(1), j),
            Action::MapRight => ((i + 1).min(columns - 1), j),
            Action::MapUp => (i, (j + 1).min(rows - 1)),
            Action::MapDown => (i, j.saturating_sub(1)),
            _ => return Effect::NONE,
        };
        Effect::NONE
    }

    /// The design criteria at the design speed `speed_kmh`: the design study's defaults, with
    /// the legal speed and the punishment rule chosen in the view (the legal speed at most
    /// 300 km/h).
    pub fn criteria(&self, speed_kmh: f64) -> crate::model::studies::check::DesignCriteria {
        let mut criteria = DesignRequest::criteria_for(speed_kmh);
        criteria.legal_speed_kmh =
            (speed_kmh + self.legal_margin_kmh).min(crate::model::scenario::MAX_SPEED_KMH);
        criteria.legal_reaction = self.legal_reaction;
        criteria
    }

    /// The bump under the cursor, when the shape allows it.
    pub fn selected_bump(&self) -> Option<Bump> {
        self.grid.as_ref()?.bump_at(self.cursor)
    }

    /// The map and design search of the scenarios on screen (the selected one last) at
    /// `speed_kmh`.
    pub fn analysis(&self, scenarios: &[Scenario], speed_kmh: f64) -> Result<Analysis, Error> {
        let grid = self.grid.as_ref().ok_or_else(|| {
            Error::input(
                "shape",
                "a measured profile has no dimensions to design; choose circular, parabolic, cosine or flat-top",
            )
        })?;
        let scenario = scenarios
            .last()
            .cloned()
            .ok_or_else(|| Error::input("vehicle", "no vehicle selected"))?;
        let (x, y) = grid.axes();
        Ok(Analysis::Design {
            request: Box::new(grid.request(scenarios, self.criteria(speed_kmh))?),
            scenario,
            x,
            y,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_spans_half_to_twice_the_bump_and_starts_on_it() {
        let mut design = Design::default();
        design.follow(&Bump::PAPER_EXAMPLE);
        let grid = design.grid.clone().unwrap();
        assert_eq!(grid.x_key(), InputKey::LengthM);
        assert_eq!(grid.y_key(), InputKey::HeightM);
        assert_eq!((grid.x.min, grid.x.max, grid.x.steps), (2.0, 8.0, 13));
        assert_eq!((grid.y.min, grid.y.max, grid.y.steps), (0.03, 0.12, 13));
        // 4 m × 6 cm is the fifth value of both.
        assert_eq!(design.cursor, (4, 4));
        assert_eq!(grid.bump_at(design.cursor), Some(Bump::PAPER_EXAMPLE));
    }

    #[test]
    fn the_cursor_moves_within_the_grid_and_stops_at_its_edges() {
        let mut design = Design::default();
        design.follow(&Bump::PAPER_EXAMPLE);
        for _ in 0..20 {
            let _ = design.handle(Action::MapRight);
            let _ = design.handle(Action::MapUp);
        }
        assert_eq!(design.cursor, (12, 12));
        let bump = design.selected_bump().unwrap();
        assert_eq!((bump.length_m(), bump.height_m()), (8.0, 0.12));
        for _ in 0..20 {
            let _ = design.handle(Action::MapLeft);
            let _ = design.handle(Action::MapDown);
        }
        assert_eq!(design.cursor, (0, 0));
        // A metric change needs nothing computed and keeps the cursor.
        assert_eq!(design.handle(Action::NextMetric), Effect::NONE);
        assert_eq!(design.metric, MapMetric::Pitch);
        assert_eq!(design.cursor, (0, 0));
    }

    #[test]
    fn the_criteria_keys_change_the_legal_speed_and_the_punishment() {
        let mut design = Design::default();
        let base = design.criteria(30.0);
        assert_eq!((base.design_speed_kmh, base.legal_speed_kmh), (30.0, 50.0));
        assert_eq!(base.legal_reaction, Some(ComfortReaction::Uncomfortable));
        assert_eq!(design.handle(Action::LegalFaster), Effect::RECOMPUTE);
        assert_eq!(design.criteria(30.0).legal_speed_kmh, 55.0);
        for _ in 0..10 {
            let _ = design.handle(Action::LegalSlower);
        }
        // Never at or below the design speed.
        assert_eq!(design.criteria(30.0).legal_speed_kmh, 35.0);
        assert_eq!(design.criteria(298.0).legal_speed_kmh, 300.0);
        let _ = design.handle(Action::NextPunishment);
        assert_eq!(
            design.criteria(30.0).legal_reaction,
            Some(ComfortReaction::VeryUncomfortable)
        );
        let _ = design.handle(Action::NextPunishment);
        assert_eq!(design.criteria(30.0).legal_reaction, None);
        let _ = design.handle(Action::NextPunishment);
        assert_eq!(
            design.criteria(30.0).legal_reaction,
            Some(ComfortReaction::FairlyUncomfortable)
        );
    }

    #[test]
    fn a_flat_top_maps_height_against_ramp_length_and_keeps_its_plateau() {
        let bump = Bump::default_of(Shape::FlatTop).unwrap();
        let grid = Grid::around(&bump).unwrap();
        assert_eq!(grid.x_key(), InputKey::RampLengthM);
        let request = grid
            .request(
                &[Scenario::new(
                    crate::presets::vehicle("C").unwrap(),
                    bump.clone(),
                    crate::model::road::ProfileMode::Exact,
                    30.0,
                )],
                Design::default().criteria(30.0),
            )
            .unwrap();
        assert_eq!(request.fixed.len(), 1);
        assert_eq!(request.fixed[0].0, InputKey::PlateauLengthM);
        assert_eq!(request.criteria.legal_speed_kmh, 50.0);
    }

    #[test]
    fn the_grid_is_made_again_only_when_the_bump_changes() {
        let mut design = Design::default();
        design.follow(&Bump::PAPER_EXAMPLE);
        let _ = design.handle(Action::MapRight);
        design.follow(&Bump::PAPER_EXAMPLE);
        assert_eq!(design.cursor, (5, 4));
        let taken = design.selected_bump().unwrap();
        design.follow(&taken);
        // Around the taken design, which is again the fifth value.
        assert_eq!(design.cursor, (4, 4));
        assert_eq!(design.grid.as_ref().unwrap().around, taken);
    }
}
