//! What a run with the non-linear suspension ([`crate::model::nonlinear`]) records beyond the
//! motion: the stop, damper and tyre forces sampled like the response, and per stop its peak
//! force, its time in contact and the energy it took in.

use serde::Serialize;

use crate::model::metrics::Peak;

/// A stretch of time a stop was touched (s from the start of the run).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Span {
    /// First touch (s).
    pub start_s: f64,
    /// Release (s); the end of the run when still touching there.
    pub end_s: f64,
}

/// One elastic stop over a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct StopRecord {
    /// Largest force of the stop on the suspension (N), with its time (0 at 0 s if untouched).
    pub peak_force: Peak,
    /// Largest deflection of the stop past its clearance (m), with its time.
    pub peak_deflection: Peak,
    /// Total time in contact (s).
    pub contact_s: f64,
    /// Energy the stop took in while being compressed (J): `∫ max(0, F·δ̇) dt`.
    pub energy_absorbed_j: f64,
    /// Energy it did not give back (J): `∫ F·δ̇ dt`, its damping loss.
    pub energy_dissipated_j: f64,
    /// The stretches in contact, in time order.
    pub contacts: Vec<Span>,
    /// The force above which the verdict counts a strike (N).
    pub strike_force_n: f64,
}

impl StopRecord {
    /// True when the stop's force went past its strike threshold.
    pub fn struck(&self) -> bool {
        self.peak_force.value > self.strike_force_n
    }
}

/// One damper over a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct DamperRecord {
    /// Largest force while compressing (N, positive), with its time.
    pub peak_compression_force: Peak,
    /// Largest force while extending (N, positive), with its time.
    pub peak_rebound_force: Peak,
    /// Energy dissipated (J).
    pub energy_dissipated_j: f64,
}

impl DamperRecord {
    /// The larger of the two peaks (N).
    pub fn peak_force_n(&self) -> f64 {
        self.peak_compression_force
            .value
            .max(self.peak_rebound_force.value)
    }
}

/// One axle's non-linear suspension over a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct AxleForces {
    /// The bump (compression) stop.
    pub bump_stop: StopRecord,
    /// The rebound (extension) stop.
    pub rebound_stop: StopRecord,
    /// The damper.
    pub damper: DamperRecord,
    /// Net stop force on the suspension at each sample (N): the bump stop's force positive,
    /// the rebound stop's negative.
    #[serde(skip)]
    pub stop_force_n: Vec<f64>,
    /// Damper force at each sample (N), positive resisting compression.
    #[serde(skip)]
    pub damper_force_n: Vec<f64>,
    /// Tyre load on the road at each sample (N).
    #[serde(skip)]
    pub tyre_load_n: Vec<f64>,
}

/// Both axles of a non-linear run.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SuspensionForces {
    /// The front axle.
    pub front: AxleForces,
    /// The rear axle.
    pub rear: AxleForces,
    /// Integrator steps taken (accepted), a measure of the work done.
    pub steps: usize,
    /// Element switches located (stop contacts, damper direction, table breakpoints).
    pub switches: usize,
}

impl SuspensionForces {
    /// Checks that every number is finite; the error names the first that is not.
    pub fn check_finite(&self) -> crate::error::Result<()> {
        for (name, axle) in [("front", &self.front), ("rear", &self.rear)] {
            crate::finite::ensure_finite_series(
                &format!("the {name} stop force"),
                &axle.stop_force_n,
            )?;
            crate::finite::ensure_finite_series(
                &format!("the {name} damper force"),
                &axle.damper_force_n,
            )?;
            crate::finite::ensure_finite_series(
                &format!("the {name} tyre load"),
                &axle.tyre_load_n,
            )?;
            crate::finite::ensure_finite(&format!("the {name} suspension summary"), axle)?;
        }
        Ok(())
    }

    /// One axle by index (0 front, 1 rear).
    pub fn axle(&self, index: usize) -> &AxleForces {
        if index == 0 { &self.front } else { &self.rear }
    }
}
