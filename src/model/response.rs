//! The simulated response: the time series of the paper's four signals, the bounce and the road
//! under each wheel, with the peaks and the oscillation read off them, and the low-pass a
//! measured signal would go through ([`Response::apply_lowpass`]).

use std::sync::Arc;

use crate::error::Result;
use crate::model::contact::{ContactEvent, TyreContact};
use crate::model::discretization::{Discretization, FREE_BLOCK};
use crate::model::filter::Lowpass;
use crate::model::forces::SuspensionForces;
use crate::model::halfcar::Signal;
use crate::model::halfcar::{STATES, TRACKED};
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
    /// Set when the free motion after the bump is sampled at the output rate rather than at
    /// `time_step_s` (see [`CoarseTail`]); `None` for a response sampled every `time_step_s`
    /// throughout, which is what [`crate::simulate`] returns.
    pub tail: Option<CoarseTail>,
}

/// The free motion after the bump of a two-rate response
/// ([`crate::Simulator::simulate_two_rate_into`]): the samples up to index `from` are
/// `time_step_s` apart (the fine step the bump needs), those after it `step_s` apart (the
/// output rate, 1 ms), and every one of them is a sample of the uniform fine run, at the same
/// time. Once the rear wheel has left the bump the motion is free, `x(t + τ) = e^{Aτ}x(t)`,
/// and exact at any spacing; the tail keeps the states from which the fine samples between
/// two of its samples are recomputed exactly, so that the extremes and crossings read off a
/// two-rate response are those of the fine run (docs/performance.md, "Short bumps: two rates").
#[derive(Debug, Clone, PartialEq)]
pub struct CoarseTail {
    /// Index of the last sample at the fine step, the first of the tail; a multiple of `ratio`.
    pub from: usize,
    /// Spacing of the samples after `from` (s).
    pub step_s: f64,
    /// Fine steps per tail step (a power of two).
    pub ratio: usize,
    fine: Arc<Discretization>,
    coarse: Arc<Discretization>,
    /// The state at tail samples 0, B, 2B, … (B = [`FREE_BLOCK`]).
    states: Vec<[f64; STATES]>,
    /// The energy norm `√(xᵀPx)` of each of those states; the motion's never grows.
    energy: Vec<f64>,
}

/// A linear function `offset + Σ coefficient · tracked series` of the free motion, ready to be
/// evaluated at the fine samples of a [`CoarseTail`].
#[derive(Debug, Clone)]
pub(crate) struct Probe {
    offset: f64,
    /// `c·Φʲ` for j = 1..ratio, c the function's row over the state.
    rows: Vec<[f64; STATES]>,
    /// At most this times the energy norm at the start of an interval's block separates any
    /// fine sample inside the interval from the interval's first sample.
    bound: f64,
    /// `‖c‖_{P⁻¹}` with the same margin: the quantity is within this times the energy norm of
    /// `offset` for good once the energy has fallen that far.
    reach: f64,
}

impl Probe {
    /// The constant of the probe's quantity.
    pub(crate) fn offset(&self) -> f64 {
        self.offset
    }
}

impl CoarseTail {
    pub(crate) fn new(
        from: usize,
        ratio: usize,
        fine: Arc<Discretization>,
        coarse: Arc<Discretization>,
        states: Vec<[f64; STATES]>,
        mut energy: Vec<f64>,
    ) -> Self {
        energy.clear();
        energy.extend(states.iter().map(|x| {
            let mut px = [0.0; STATES];
            crate::model::discretization::accumulate(&mut px, &fine.energy, x);
            px.iter()
                .zip(x)
                .map(|(a, b)| a * b)
                .sum::<f64>()
                .max(0.0)
                .sqrt()
        }));
        CoarseTail {
            from,
            step_s: coarse.time_step_s,
            ratio,
            fine,
            coarse,
            states,
            energy,
        }
    }

    /// The buffers of the states and energies, for reuse by the next run.
    pub(crate) fn into_buffers(self) -> (Vec<[f64; STATES]>, Vec<f64>) {
        (self.states, self.energy)
    }

    /// The fine step (s).
    pub fn fine_step_s(&self) -> f64 {
        self.fine.time_step_s
    }

    /// The probe of `offset + Σ coefficients[s] · series s` (the tracked series: the four
    /// signals, then the bounce).
    ///
    /// Between tail samples m and m + 1 the fine samples are `c·Φʲ·x_m` (j = 1 … ratio − 1),
    /// and `|c(Φʲ − I)x_m| ≤ ‖c(Φʲ − I)‖_{P⁻¹}·‖x_m‖_P`, with `‖x‖_P` (twice the energy, its
    /// root) never growing in free motion: so an interval whose first sample is farther than
    /// `bound · energy` from a threshold holds no fine sample beyond it, and only the others
    /// are recomputed.
    pub(crate) fn probe(&self, coefficients: [f64; TRACKED], offset: f64) -> Probe {
        let output = self.fine.output.as_slice();
        let mut c = [0.0; STATES];
        for (column, value) in c.iter_mut().enumerate() {
            *value = (0..TRACKED)
                .map(|s| coefficients[s] * output[column * TRACKED + s])
                .sum();
        }
        let norm = |w: &[f64; STATES]| match &self.fine.energy_inverse {
            Some(q) => {
                let mut qw = [0.0; STATES];
                crate::model::discretization::accumulate(&mut qw, q, w);
                qw.iter()
                    .zip(w)
                    .map(|(a, b)| a * b)
                    .sum::<f64>()
                    .max(0.0)
                    .sqrt()
            }
            None => f64::INFINITY,
        };
        let reach = norm(&c);
        let phi = self.fine.phi.as_slice();
        let mut rows = Vec::with_capacity(self.ratio.saturating_sub(1));
        let mut bound: f64 = 0.0;
        let mut row = c;
        for _ in 1..self.ratio {
            // row ← row·Φ
            let mut next = [0.0; STATES];
            for (j, n) in next.iter_mut().enumerate() {
                *n = (0..STATES).map(|i| row[i] * phi[j * STATES + i]).sum();
            }
            row = next;
            rows.push(row);
            let mut w = [0.0; STATES];
            for i in 0..STATES {
                w[i] = row[i] - c[i];
            }
            bound = bound.max(norm(&w));
        }
        Probe {
            offset,
            rows,
            bound: bound * (1.0 + 1e-9),
            reach: reach * (1.0 + 1e-9),
        }
    }

    /// The first tail interval (the start of a block) from which the probe's quantity stays
    /// within `offset ± deviation` with `done(deviation)` true, for good (the energy never
    /// grows); the number of intervals when there is none.
    fn done_from(&self, probe: &Probe, len: usize, done: impl Fn(f64) -> bool) -> usize {
        let intervals = self.intervals(len);
        self.energy
            .iter()
            .position(|&e| done((probe.reach + probe.bound) * e))
            .map_or(intervals, |b| (b * FREE_BLOCK).min(intervals))
    }

    /// Samples in the tail after its first, sample `from`.
    fn intervals(&self, len: usize) -> usize {
        len.saturating_sub(self.from + 1)
    }

    /// How far a fine sample inside interval `m` (between tail samples m and m + 1) can be from
    /// the value at tail sample m.
    pub(crate) fn slack(&self, probe: &Probe, m: usize) -> f64 {
        probe.bound * self.energy[(m / FREE_BLOCK).min(self.energy.len() - 1)]
    }

    /// The probe's values at the fine samples inside interval `m`, into `out` (cleared first).
    pub(crate) fn fine_values(&self, probe: &Probe, m: usize, out: &mut Vec<f64>) {
        let block = (m / FREE_BLOCK).min(self.states.len() - 1);
        let j = m - block * FREE_BLOCK;
        let base = &self.states[block];
        let x = if j < FREE_BLOCK {
            let mut x = [0.0; STATES];
            crate::model::discretization::accumulate(&mut x, &self.coarse.powers[j], base);
            x
        } else {
            *base
        };
        out.clear();
        out.extend(
            probe
                .rows
                .iter()
                .map(|row| probe.offset + row.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>()),
        );
    }

    /// The time of fine sample `i` (1 ≤ i < ratio) inside interval `m`, as the fine run's time
    /// axis has it.
    pub(crate) fn fine_time(&self, m: usize, i: usize) -> f64 {
        let k = self.from + m * self.ratio + i;
        k as f64 / (1.0 / self.fine.time_step_s)
    }

    /// The largest `key(v)` over the fine samples of the tail of `series` (the probe's
    /// quantity, sampled as the response is), given the largest over the response's own
    /// samples, `best` (key value, raw value, time): every interval that could hold a larger
    /// one is recomputed at the fine step. `key` is 1-Lipschitz (|v|, v or −v).
    pub(crate) fn refine_max(
        &self,
        probe: &Probe,
        series: &[f64],
        key: impl Fn(f64) -> f64,
        mut best: (f64, f64, f64),
    ) -> (f64, f64, f64) {
        let o = probe.offset;
        let intervals = self.intervals(series.len());
        let mut fine = Vec::new();
        let mut block_start = 0;
        while block_start < intervals {
            let b = block_start / FREE_BLOCK;
            let e = self.energy[b.min(self.energy.len() - 1)];
            let reach = (probe.reach + probe.bound) * e;
            if key(o - reach).max(key(o + reach)) <= best.0 {
                // Nothing from here on can reach the best.
                break;
            }
            let end = (block_start + FREE_BLOCK).min(intervals);
            let slack = probe.bound * e;
            let values = &series[self.from + block_start..self.from + end];
            let top = values.iter().fold(f64::NEG_INFINITY, |m, &v| m.max(key(v)));
            if top + slack > best.0 {
                for (offset, &v) in values.iter().enumerate() {
                    if key(v) + slack <= best.0 {
                        continue;
                    }
                    let m = block_start + offset;
                    self.fine_values(probe, m, &mut fine);
                    for (i, &f) in fine.iter().enumerate() {
                        if key(f) > best.0 {
                            best = (key(f), f, self.fine_time(m, i + 1));
                        }
                    }
                }
            }
            block_start = end;
        }
        best
    }

    /// The fine run's samples of the probe's quantity that matter to a reading: the response's
    /// own (`t_s`, `series`) with every tail interval for which `expand(v_m, v_{m+1}, slack)` is
    /// true replaced by its fine samples. A reading whose result cannot change inside an
    /// interval that is not expanded (no sign change, no threshold crossed) reads the same off
    /// this as off the fine run.
    ///
    /// From the first block where `done(deviation)` holds for the quantity's largest
    /// deviation from `offset` (see [`CoarseTail::done_from`]) only the last sample is kept,
    /// for the run's end.
    pub(crate) fn expanded(
        &self,
        probe: &Probe,
        t_s: &[f64],
        series: &[f64],
        expand: impl Fn(f64, f64, f64) -> bool,
        done: impl Fn(f64) -> bool,
    ) -> (Vec<f64>, Vec<f64>) {
        let n = series.len();
        let stop = self.done_from(probe, n, done);
        let mut t = Vec::with_capacity(n + 64);
        let mut v = Vec::with_capacity(n + 64);
        t.extend_from_slice(&t_s[..=self.from.min(n - 1)]);
        v.extend_from_slice(&series[..=self.from.min(n - 1)]);
        let mut fine = Vec::new();
        for m in 0..stop {
            let (left, right) = (series[self.from + m], series[self.from + m + 1]);
            if expand(left, right, self.slack(probe, m)) {
                self.fine_values(probe, m, &mut fine);
                for (i, &f) in fine.iter().enumerate() {
                    t.push(self.fine_time(m, i + 1));
                    v.push(f);
                }
            }
            t.push(t_s[self.from + m + 1]);
            v.push(right);
        }
        if stop < self.intervals(n) {
            t.push(t_s[n - 1]);
            v.push(series[n - 1]);
        }
        (t, v)
    }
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
        // The filter needs one spacing throughout.
        self.make_uniform();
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

    /// Turns a two-rate response (one with a [`CoarseTail`]) into the uniform run at
    /// `time_step_s`: the free motion after the tail's first sample is produced again at the
    /// fine step from its state there. The peaks and the oscillation, already those of the
    /// fine run, stay. A response without a tail is left as it is.
    pub fn make_uniform(&mut self) {
        let Some(tail) = self.tail.take() else {
            return;
        };
        let from = tail.from;
        let end = self.t_s.len() - 1;
        let fine_end = from + (end - from) * tail.ratio;
        let rate = 1.0 / tail.fine.time_step_s;
        self.t_s.truncate(from);
        self.t_s.extend((from..=fine_end).map(|k| k as f64 / rate));
        for road in [&mut self.road_front_m, &mut self.road_rear_m] {
            road.truncate(from);
            road.resize(fine_end + 1, 0.0);
        }
        let mut outputs = [
            std::mem::take(&mut self.vertical_acceleration_mps2),
            std::mem::take(&mut self.pitch_deg),
            std::mem::take(&mut self.front_compression_m),
            std::mem::take(&mut self.rear_compression_m),
            std::mem::take(&mut self.bounce_m),
        ];
        let mut free = Default::default();
        tail.fine.free_into(
            &crate::model::halfcar::State::from(tail.states[0]),
            fine_end + 1 - from,
            &mut free,
        );
        for (series, more) in outputs.iter_mut().zip(free) {
            series.truncate(from);
            series.extend_from_slice(&more);
        }
        [
            self.vertical_acceleration_mps2,
            self.pitch_deg,
            self.front_compression_m,
            self.rear_compression_m,
            self.bounce_m,
        ] = outputs;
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
