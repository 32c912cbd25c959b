//! The simulated response: the time series of the paper's four signals, the bounce and the road
//! under each wheel, with the peaks and the oscillation read off them, and the low-pass a
//! measured signal would go through ([`Response::apply_lowpass`]).

use crate::error::Result;
use crate::model::contact::{ContactEvent, TyreContact};
use crate::model::filter::Lowpass;
use crate::model::forces::SuspensionForces;
use crate::model::halfcar::Signal;
use crate::model::metrics::{self, Oscillation, Peak, Peaks};
use crate::model::scenario::WheelEvents;
use crate::model::suspension::SuspensionModel;

/// The simulated response: time series of the four signals and the road under each wheel,
/// sampled every `time_step_s` from t = 0 (at rest, front wheel [`LEAD_IN_M`](crate::model::scenario::LEAD_IN_M) before the bump).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Response {
    /// Sample spacing (s).
    pub time_step_s: f64,
    /// Sample times (s).
    pub t_s: Vec<f64>,
    /// Vertical acceleration at the centre of gravity (m/s²).
    pub vertical_acceleration_mps2: Vec<f64>,
    /// Pitch angle, positive nose-down (deg).
    pub pitch_deg: Vec<f64>,
    /// Front suspension compression, positive when compressed (m).
    pub front_compression_m: Vec<f64>,
    /// Rear suspension compression, positive when compressed (m).
    pub rear_compression_m: Vec<f64>,
    /// Road height under the front wheel (m).
    pub road_front_m: Vec<f64>,
    /// Road height under the rear wheel (m).
    pub road_rear_m: Vec<f64>,
    /// Bounce z_s of the centre of gravity from static equilibrium, up (m). With the
    /// compressions and the pitch it places the wheels, and so gives the tyre loads (see
    /// [`crate::assess`]).
    pub bounce_m: Vec<f64>,
    /// The tyre model the run used.
    pub tyre_contact: TyreContact,
    /// With the unilateral tyre, every instant a wheel left or regained the road, in time
    /// order (empty with the linear tyre).
    pub contact_events: Vec<ContactEvent>,
    /// The suspension model the run used.
    pub suspension: SuspensionModel,
    /// With the non-linear suspension, its stop, damper and tyre forces (`None` with the
    /// paper's linear model).
    pub forces: Option<SuspensionForces>,
    /// When the wheels meet and leave the bump.
    pub events: WheelEvents,
    /// The paper's Table 2 maxima, with their times.
    pub peaks: Peaks,
    /// Oscillation peak count and settling time.
    pub oscillation: Oscillation,
    /// The low-pass applied to the vertical acceleration, if any (see
    /// [`Response::apply_lowpass`]); `None` as simulated.
    pub lowpass: Option<AppliedLowpass>,
    /// Where the road under each wheel has a corner (its slope jumps), so that extremes of the
    /// tyre loads, which have a corner there too, are read at the corner rather than at the
    /// nearest sample (see [`crate::assess`]).
    pub road_corners: RoadCorners,
}

/// The instants a wheel passes a corner of the road (where the slope jumps: the foot of a
/// circular bump, the vertices of a measured profile), with the road height there.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RoadCorners {
    /// When the front wheel passes each corner (s), increasing.
    pub front_s: Vec<f64>,
    /// When the rear wheel passes each corner (s), increasing.
    pub rear_s: Vec<f64>,
    /// The road height at each corner (m).
    pub height_m: Vec<f64>,
}

impl Response {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when there are no samples (never for a response from [`crate::simulate`]).
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// Checks that every simulated sample, peak and oscillation figure is a finite number; the
    /// error names the signal.
    pub fn check_finite(&self) -> Result<()> {
        self.check_finite_series()?;
        if let Some(forces) = &self.forces {
            forces.check_finite()?;
        }
        crate::finite::ensure_finite("the peaks", &self.peaks)?;
        crate::finite::ensure_finite("the oscillation count", &self.oscillation)
    }

    /// [`Response::check_finite`] for the series alone (the simulator checks them before it
    /// takes the peaks).
    pub(crate) fn check_finite_series(&self) -> Result<()> {
        for (name, series) in [
            ("vertical acceleration", &self.vertical_acceleration_mps2),
            ("pitch", &self.pitch_deg),
            ("front compression", &self.front_compression_m),
            ("rear compression", &self.rear_compression_m),
            ("bounce", &self.bounce_m),
        ] {
            if !all_finite(series) {
                return crate::finite::ensure_finite_series(
                    &format!("the simulated {name}"),
                    series,
                );
            }
        }
        Ok(())
    }

    /// The series of one signal.
    pub fn signal(&self, signal: Signal) -> &[f64] {
        match signal {
            Signal::VerticalAcceleration => &self.vertical_acceleration_mps2,
            Signal::Pitch => &self.pitch_deg,
            Signal::FrontCompression => &self.front_compression_m,
            Signal::RearCompression => &self.rear_compression_m,
        }
    }
}

/// Whether every value is finite. `v · 0` is 0 for a finite `v` and NaN otherwise, and a NaN
/// stays in a sum: eight independent sums over the whole series rather than a search that stops
/// early, since they vectorize and a finite run (the only common case) reads every sample anyway.
fn all_finite(values: &[f64]) -> bool {
    const LANES: usize = 8;
    let mut lanes = [0.0; LANES];
    let chunks = values.chunks_exact(LANES);
    let tail = chunks.remainder();
    for chunk in chunks {
        for (lane, &v) in lanes.iter_mut().zip(chunk) {
            *lane += v * 0.0;
        }
    }
    let tail_sum: f64 = tail.iter().map(|&v| v * 0.0).sum();
    (lanes.iter().sum::<f64>() + tail_sum) == 0.0
}

/// What [`Response::apply_lowpass`] did, with what it replaced.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AppliedLowpass {
    /// Cutoff frequency (Hz).
    pub cutoff_hz: f64,
    /// The vertical acceleration as simulated, before filtering (m/s²).
    pub unfiltered_vertical_acceleration_mps2: Vec<f64>,
    /// Its peak |value| and time.
    pub unfiltered_peak: Peak,
    /// Its oscillation count and settling time.
    pub unfiltered_oscillation: Oscillation,
}

impl Response {
    /// Low-passes the vertical acceleration with the zero-phase [`Lowpass`] at `cutoff_hz`, as a
    /// measured signal is filtered before its peak is read, and recomputes from the filtered
    /// series its peak (`peaks.vertical_acceleration`) and the oscillation (peak count and
    /// settling time). The other signals are left as simulated. The series as simulated is kept
    /// in [`Response::lowpass`]; applying a filter again starts from it, so filters do not stack.
    ///
    /// The cutoff must be above 0 and below the Nyquist frequency of the response's time step;
    /// otherwise the response is left unchanged and the error names `lowpass` and the range.
    pub fn apply_lowpass(&mut self, cutoff_hz: f64) -> Result<()> {
        let filter = Lowpass::new(cutoff_hz, self.time_step_s)?;
        let applied = match self.lowpass.take() {
            Some(previous) => AppliedLowpass {
                cutoff_hz,
                ..previous
            },
            None => AppliedLowpass {
                cutoff_hz,
                unfiltered_vertical_acceleration_mps2: std::mem::take(
                    &mut self.vertical_acceleration_mps2,
                ),
                unfiltered_peak: self.peaks.vertical_acceleration,
                unfiltered_oscillation: self.oscillation,
            },
        };
        filter.filtfilt_into(
            &applied.unfiltered_vertical_acceleration_mps2,
            &mut self.vertical_acceleration_mps2,
        );
        if let Err(error) = crate::finite::ensure_finite_series(
            "the low-passed vertical acceleration",
            &self.vertical_acceleration_mps2,
        ) {
            // Leave the response as simulated rather than half filtered.
            self.peaks.vertical_acceleration = applied.unfiltered_peak;
            self.oscillation = applied.unfiltered_oscillation;
            self.vertical_acceleration_mps2 = applied.unfiltered_vertical_acceleration_mps2;
            return Err(error);
        }
        let peak = metrics::max_abs(&self.t_s, &self.vertical_acceleration_mps2);
        self.peaks.vertical_acceleration = peak;
        self.oscillation = metrics::oscillation_with_peak(
            &self.t_s,
            &self.vertical_acceleration_mps2,
            peak.value,
            &self.events,
        );
        self.lowpass = Some(applied);
        Ok(())
    }

    /// The vertical acceleration as simulated, whether or not a low-pass has been applied (m/s²).
    pub fn unfiltered_vertical_acceleration_mps2(&self) -> &[f64] {
        self.lowpass
            .as_ref()
            .map_or(&self.vertical_acceleration_mps2, |applied| {
                &applied.unfiltered_vertical_acceleration_mps2
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_finite_finds_any_value_that_is_not() {
        let mut values: Vec<f64> = (0..37).map(|k| (k as f64 - 18.0) * 1e300).collect();
        assert!(all_finite(&values));
        assert!(all_finite(&[]));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for at in [0, 5, 36] {
                let kept = values[at];
                values[at] = bad;
                assert!(!all_finite(&values), "{bad} at {at}");
                values[at] = kept;
            }
        }
    }
}
