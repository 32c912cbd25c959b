//! One wheel's non-linear elements for the full vehicle ([`crate::model::fullcar::nonlinear`]):
//! the half-car's element curves of one axle (spring, damper, bump and rebound stops, tyre),
//! built by the same code from a vehicle's `[suspension]` section and read through the same
//! formulas, so that both models share one definition of every element force.

use super::{AxleModel, Group, PER_AXLE};
use crate::model::contact::TyreContact;
use crate::model::suspension::AxleSuspension;
use crate::model::vehicle::Axle;

/// Elements of one wheel, in the order spring, damper, bump stop, rebound stop, tyre.
pub(crate) const ELEMENTS: usize = PER_AXLE;
/// Index of the spring among a wheel's elements.
pub(crate) const SPRING: usize = super::Kind::Spring as usize;
/// Index of the damper.
pub(crate) const DAMPER: usize = super::Kind::Damper as usize;
/// Index of the bump stop.
pub(crate) const BUMP: usize = super::Kind::Bump as usize;
/// Index of the rebound stop.
pub(crate) const REBOUND: usize = super::Kind::Rebound as usize;
/// Index of the tyre.
pub(crate) const TYRE: usize = super::Kind::Tyre as usize;

/// How far past a region boundary an argument may be before it counts as crossed (the
/// half-car's tolerance).
pub(crate) const CROSSING_TOLERANCE: f64 = super::CROSSING_TOLERANCE;

/// Hermite basis weights at the 3-point Gauss–Legendre nodes (the half-car's damper-energy
/// quadrature on an exact step): `(node weight, h00, h10, h01, h11)`.
pub(crate) const GAUSS_HERMITE: [(f64, f64, f64, f64, f64); 3] = super::GAUSS_HERMITE;

/// The half-car's check that a cubic Hermite interpolant stays within bounds on a step.
#[inline(always)]
pub(crate) fn hermite_within(
    a0: f64,
    a1: f64,
    m0: f64,
    m1: f64,
    bounds: (f64, f64),
    tol: f64,
) -> bool {
    super::hermite_within(a0, a1, m0, m1, bounds, tol)
}

/// One wheel's element curves, with its stops' clearances and damping.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CornerElements {
    model: AxleModel,
}

impl CornerElements {
    /// The elements of `axle` with its `[suspension]` part (values as the wheel carries them),
    /// the wheel's static tyre load and static sprung load (for the default strike force).
    pub(crate) fn new(
        axle: &Axle,
        part: &AxleSuspension,
        static_load_n: f64,
        static_sprung_n: f64,
        contact: TyreContact,
    ) -> CornerElements {
        CornerElements {
            model: AxleModel::new(axle, part, 0.0, static_load_n, static_sprung_n, contact),
        }
    }

    /// The segment of element `k` that holds `x`.
    #[inline]
    pub(crate) fn segment(&self, k: usize, x: f64) -> usize {
        self.model.curves[k].segment(x)
    }

    /// Segments of element `k`.
    pub(crate) fn segments(&self, k: usize) -> usize {
        self.model.curves[k].segments()
    }

    /// Bounds `[lo, hi)` of a segment of element `k`.
    #[inline]
    pub(crate) fn bounds(&self, k: usize, segment: usize) -> (f64, f64) {
        self.model.curves[k].bounds(segment)
    }

    /// The segment's line `(slope, intercept)` where element `k` is linear there.
    #[inline]
    pub(crate) fn line(&self, k: usize, segment: usize) -> Option<(f64, f64)> {
        self.model.curves[k].line(segment)
    }

    /// The run of neighbouring segments sharing the segment's formula: its number and bounds.
    #[inline]
    pub(crate) fn group(&self, k: usize, segment: usize) -> (usize, (f64, f64)) {
        let Group { id, bounds } = self.model.groups[k][segment];
        (id, bounds)
    }

    /// Element `k`'s force at `x` with the formula of `segment`.
    #[inline]
    pub(crate) fn eval(&self, k: usize, x: f64, segment: usize) -> f64 {
        self.model.curves[k].eval(x, segment)
    }

    /// Clearance to the bump stop (m).
    pub(crate) fn bump_travel_m(&self) -> f64 {
        self.model.bump_travel_m
    }

    /// Clearance to the rebound stop (m).
    pub(crate) fn rebound_travel_m(&self) -> f64 {
        self.model.rebound_travel_m
    }

    /// Hunt–Crossley damping of the bump and rebound stops (s/m).
    pub(crate) fn stop_damping(&self) -> [f64; 2] {
        [self.model.bump_damping, self.model.rebound_damping]
    }

    /// The wheel's static tyre load (N).
    pub(crate) fn static_load_n(&self) -> f64 {
        self.model.static_load_n
    }

    /// True with the unilateral tyre: the tyre's region 0 is the wheel off the road.
    pub(crate) fn unilateral(&self) -> bool {
        self.model.unilateral
    }

    /// The stop force that counts as a strike (N).
    pub(crate) fn strike_force_n(&self) -> f64 {
        self.model.strike_force_n
    }
}
