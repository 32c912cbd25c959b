//! A zero-phase low-pass filter for simulated signals, so that they can be compared with
//! measurements that were filtered before their peaks were read (the paper's Table 3).
//!
//! The filter is a 2nd-order Butterworth low-pass, discretized by the bilinear transform with the
//! cutoff prewarped (so the digital filter is exactly −3 dB at the cutoff), run forward and then
//! backward over the signal. The two passes cancel each other's phase: the result has zero phase
//! shift at every frequency and the amplitude response of the single filter squared,
//!
//! ```text
//! |H_ff(f)| = |H(f)|² = 1 / (1 + (tan(π f/fs) / tan(π fc/fs))⁴)   ≈ 1 / (1 + (f/fc)⁴) for f ≪ fs,
//! ```
//!
//! so it is 1 at DC, ½ (−6 dB) at the cutoff, and falls by 24 dB per octave above it.
//!
//! **Edges.** Each pass starts in the steady state of its first input value, and the signal is
//! continued past its last sample by that last value for as long as the filter's response takes to
//! decay to 10⁻¹² (at most the signal's own length). The result is, to that accuracy, the
//! zero-phase filtering of the signal continued by its first value before it and its last value
//! after it: a constant passes unchanged, and a bumpsim run, which starts at rest on a flat road
//! and ends settled 3 s after the bump, is filtered as if the car had stood still before and after
//! it. (A point-symmetric extension, as `filtfilt` uses by default, would mirror the bump's
//! response into the time before the run when the lead-in is short.)
//!
//! A zero-phase filter is not causal: a filtered sample depends on later samples too, so the
//! filtered signal starts moving slightly before the wheel meets the bump.

use crate::error::{Error, Result, require_positive};

/// The filter's response must have decayed to this share before the end padding stops.
const EDGE_DECAY: f64 = 1e-12;

/// A 2nd-order Butterworth low-pass for one sample rate, in direct form II transposed:
/// `y[k] = b0 x[k] + b1 x[k−1] + b2 x[k−2] − a1 y[k−1] − a2 y[k−2]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lowpass {
    /// Cutoff frequency (Hz): the single pass is −3 dB here, the zero-phase filter −6 dB.
    pub cutoff_hz: f64,
    /// Sample spacing (s).
    pub time_step_s: f64,
    /// Numerator coefficients b0, b1, b2.
    pub b: [f64; 3],
    /// Denominator coefficients a1, a2 (a0 = 1).
    pub a: [f64; 2],
}

impl Lowpass {
    /// The order of the single filter; the zero-phase filter has twice this order.
    pub const ORDER: usize = 2;

    /// The Nyquist frequency of a time step (Hz): half the sample rate.
    pub fn nyquist_hz(time_step_s: f64) -> f64 {
        0.5 / time_step_s
    }

    /// Designs the filter for a cutoff and a sample spacing.
    ///
    /// The cutoff must be finite, above 0 and below the Nyquist frequency `1/(2·time step)`; the
    /// error names the field `lowpass` and the allowed range.
    pub fn new(cutoff_hz: f64, time_step_s: f64) -> Result<Self> {
        require_positive("time step", time_step_s, "s")?;
        require_positive("lowpass", cutoff_hz, "Hz")?;
        let nyquist = Self::nyquist_hz(time_step_s);
        if cutoff_hz >= nyquist {
            return Err(Error::input(
                "lowpass",
                format!(
                    "{} Hz is not allowed; the cutoff must be above 0 Hz and below {} Hz, the Nyquist frequency of the {} ms time step",
                    crate::error::num(cutoff_hz),
                    crate::error::num(nyquist),
                    crate::error::num(time_step_s * 1e3)
                ),
            ));
        }
        // Bilinear transform of H(s) = 1/(s² + √2 s + 1) with s scaled so that the analog
        // cutoff lands exactly on the digital one: s → (1/K)(1 − z⁻¹)/(1 + z⁻¹), K = tan(π fc/fs).
        let k = (std::f64::consts::PI * cutoff_hz * time_step_s).tan();
        let k2 = k * k;
        let sqrt2_k = std::f64::consts::SQRT_2 * k;
        let norm = 1.0 / (1.0 + sqrt2_k + k2);
        let a = [2.0 * (k2 - 1.0) * norm, (1.0 - sqrt2_k + k2) * norm];
        // b0 = K²·norm, written as (1 + a1 + a2)/4 (the same number in exact arithmetic) so that
        // the DC gain of the filter as rounded is 1 to the last bit even for a cutoff far below
        // the sample rate, where 1 + a1 + a2 is a small difference of rounded numbers.
        let b0 = (1.0 + a[0] + a[1]) / 4.0;
        Ok(Lowpass {
            cutoff_hz,
            time_step_s,
            b: [b0, 2.0 * b0, b0],
            a,
        })
    }

    /// Gain of one pass at frequency `f_hz`, evaluated from the coefficients:
    /// `|B(e^{jω})| / |A(e^{jω})|` with ω = 2π f·dt.
    pub fn gain(&self, f_hz: f64) -> f64 {
        let w = 2.0 * std::f64::consts::PI * f_hz * self.time_step_s;
        let magnitude = |c: [f64; 3]| {
            let re = c[0] + c[1] * w.cos() + c[2] * (2.0 * w).cos();
            let im = -c[1] * w.sin() - c[2] * (2.0 * w).sin();
            re.hypot(im)
        };
        magnitude(self.b) / magnitude([1.0, self.a[0], self.a[1]])
    }

    /// Samples after which the filter's free response has decayed to [`EDGE_DECAY`]: the poles
    /// are a complex pair of radius √a2 for every cutoff below Nyquist.
    fn decay_samples(&self) -> usize {
        let radius = self.a[1].sqrt();
        let samples = (EDGE_DECAY.ln() / radius.ln()).ceil();
        if samples.is_finite() && samples >= 0.0 {
            samples.min(usize::MAX as f64) as usize
        } else {
            usize::MAX
        }
    }

    /// The zero-phase (forward–backward) filtering of `signal`; see the module documentation for
    /// the treatment of the edges. An empty signal gives an empty result.
    pub fn filtfilt(&self, signal: &[f64]) -> Vec<f64> {
        let mut out = Vec::new();
        self.filtfilt_into(signal, &mut out);
        out
    }

    /// [`Lowpass::filtfilt`] into an existing buffer (cleared first), which is also used as
    /// the work space for the end padding.
    pub fn filtfilt_into(&self, signal: &[f64], out: &mut Vec<f64>) {
        out.clear();
        let (Some(&first), Some(&last)) = (signal.first(), signal.last()) else {
            return;
        };
        let pad = self.decay_samples().min(signal.len());
        out.reserve(signal.len() + pad);
        // Forward pass, starting in the steady state of the first sample.
        let mut state = self.steady_state(first);
        out.extend(signal.iter().map(|&x| self.step(&mut state, x)));
        out.extend((0..pad).map(|_| self.step(&mut state, last)));
        // Backward pass over the forward output, starting in the steady state of its last value.
        let mut state = self.steady_state(*out.last().expect("not empty"));
        for y in out.iter_mut().rev() {
            *y = self.step(&mut state, *y);
        }
        out.truncate(signal.len());
    }

    /// One sample through the filter (direct form II transposed).
    #[inline]
    fn step(&self, state: &mut [f64; 2], x: f64) -> f64 {
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let y = b0 * x + state[0];
        state[0] = b1 * x - a1 * y + state[1];
        state[1] = b2 * x - a2 * y;
        y
    }

    /// The state in which a constant input `value` gives the output `value` (DC gain 1).
    fn steady_state(&self, value: f64) -> [f64; 2] {
        let [b0, _, b2] = self.b;
        let [_, a2] = self.a;
        [(1.0 - b0) * value, (b2 - a2) * value]
    }
}
/// A short description of the filter for reports.
pub const LOWPASS_DESCRIPTION: &str = "zero-phase 2nd-order Butterworth, run forward and backward";
#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The zero-phase amplitude response in closed form (the digital, prewarped one).
    fn zero_phase_gain(f: f64, fc: f64, dt: f64) -> f64 {
        let ratio = (PI * f * dt).tan() / (PI * fc * dt).tan();
        1.0 / (1.0 + ratio.powi(4))
    }

    /// Amplitude and phase (rad) of `y` against `sin(2π f t)`, by projection onto sine and
    /// cosine over a whole number of periods in the middle of the record.
    fn amplitude_and_phase(y: &[f64], f: f64, dt: f64, from: usize, to: usize) -> (f64, f64) {
        let (mut s, mut c) = (0.0, 0.0);
        for (k, &v) in y.iter().enumerate().take(to).skip(from) {
            let w = 2.0 * PI * f * k as f64 * dt;
            s += v * w.sin();
            c += v * w.cos();
        }
        let n = (to - from) as f64;
        let (s, c) = (2.0 * s / n, 2.0 * c / n);
        (s.hypot(c), c.atan2(s))
    }

    #[test]
    fn the_coefficients_have_unit_dc_gain_and_half_power_at_the_cutoff() {
        for (fc, dt) in [(10.0, 1e-3), (30.0, 1.25e-4), (400.0, 1e-3), (1.0, 5e-4)] {
            let f = Lowpass::new(fc, dt).unwrap();
            let dc = f.b.iter().sum::<f64>() / (1.0 + f.a[0] + f.a[1]);
            assert!((dc - 1.0).abs() < 1e-12, "{fc} Hz: DC gain {dc}");
            assert!((f.gain(0.0) - 1.0).abs() < 1e-12);
            let at_cutoff = f.gain(fc);
            assert!(
                (at_cutoff * at_cutoff - 0.5).abs() < 1e-9,
                "{fc} Hz: |H(fc)|² = {}",
                at_cutoff * at_cutoff
            );
            // The Butterworth magnitude at any frequency, against the closed form.
            for ratio in [0.1, 0.5, 2.0, 5.0] {
                let g = f.gain(ratio * fc);
                let expected = zero_phase_gain(ratio * fc, fc, dt);
                if ratio * fc < 0.5 / dt {
                    assert!((g * g - expected).abs() < 1e-9, "{fc} Hz × {ratio}");
                }
            }
        }
    }

    #[test]
    fn forward_backward_filtering_of_a_sine_scales_it_by_the_closed_form_without_phase_shift() {
        let (dt, fc) = (1e-3, 20.0);
        let filter = Lowpass::new(fc, dt).unwrap();
        let n = 20_000;
        for f in [1.0, 5.0, 10.0, 20.0, 40.0, 100.0] {
            let x: Vec<f64> = (0..n)
                .map(|k| (2.0 * PI * f * k as f64 * dt).sin())
                .collect();
            let y = filter.filtfilt(&x);
            // 10 s in the middle, a whole number of periods of every frequency tested.
            let (amplitude, phase) = amplitude_and_phase(&y, f, dt, 5_000, 15_000);
            let expected = zero_phase_gain(f, fc, dt);
            assert!(
                (amplitude - expected).abs() < 1e-9,
                "{f} Hz: {amplitude} vs {expected}"
            );
            // |H|² of the forward–backward filter in the form 1/(1 + (f/fc)⁴)²: the power of the
            // amplitude above, and within the frequency warping of the analog prototype.
            let analog = 1.0 / (1.0 + (f / fc).powi(4)).powi(2);
            let warp =
                (PI * f * dt).tan() / (PI * f * dt) / ((PI * fc * dt).tan() / (PI * fc * dt));
            assert!(
                (amplitude * amplitude / analog - 1.0).abs() <= 8.0 * (warp - 1.0).abs() + 1e-9,
                "{f} Hz: |H|² {} vs analog {analog}",
                amplitude * amplitude
            );
            assert!(phase.abs() < 1e-9, "{f} Hz: phase {phase} rad");
        }
        // Exactly half the amplitude at the cutoff (−6 dB).
        let x: Vec<f64> = (0..n)
            .map(|k| (2.0 * PI * fc * k as f64 * dt).sin())
            .collect();
        let (amplitude, _) = amplitude_and_phase(&filter.filtfilt(&x), fc, dt, 5_000, 15_000);
        assert!((amplitude - 0.5).abs() < 1e-9, "{amplitude}");
    }

    #[test]
    fn a_sines_peak_stays_where_it_was() {
        let (dt, fc, f) = (5e-4, 30.0, 3.0);
        let x: Vec<f64> = (0..8000)
            .map(|k| (2.0 * PI * f * k as f64 * dt).cos())
            .collect();
        let y = Lowpass::new(fc, dt).unwrap().filtfilt(&x);
        // Crests of cos at t = m/f: sample m·(1/f)/dt = m·666.67; check the ones at whole samples.
        for crest in [2000, 4000, 6000] {
            let window = &y[crest - 50..=crest + 50];
            let at = window
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))
                .unwrap()
                .0;
            assert_eq!(at, 50, "crest at {crest} moved by {}", at as i64 - 50);
        }
    }

    #[test]
    fn a_symmetric_pulse_stays_symmetric_about_its_centre() {
        let dt = 1e-3;
        let centre = 1500;
        let x: Vec<f64> = (0..3001)
            .map(|k| {
                let t = (k as f64 - centre as f64) * dt;
                (-(t / 0.02).powi(2)).exp()
            })
            .collect();
        let y = Lowpass::new(15.0, dt).unwrap().filtfilt(&x);
        for d in 1..1000 {
            assert!(
                (y[centre + d] - y[centre - d]).abs() < 1e-12,
                "asymmetry at ±{d}: {} vs {}",
                y[centre + d],
                y[centre - d]
            );
        }
        assert!(y[centre] < x[centre] && y[centre] > 0.0);
        let area = |v: &[f64]| v.iter().sum::<f64>();
        assert!(
            (area(&y) - area(&x)).abs() < 1e-9,
            "DC gain 1 keeps the area"
        );
    }

    #[test]
    fn a_constant_passes_unchanged() {
        let x = vec![-2.5; 500];
        let y = Lowpass::new(5.0, 1e-3).unwrap().filtfilt(&x);
        assert!(y.iter().all(|&v| (v + 2.5).abs() < 1e-12), "{y:?}");
    }

    /// Plain forward–backward filtering with the filter at rest, over a signal padded
    /// explicitly with its end values on both sides; an independent reading of the edge rule.
    fn padded_reference(filter: &Lowpass, x: &[f64], pad: usize) -> Vec<f64> {
        let mut padded = vec![x[0]; pad];
        padded.extend_from_slice(x);
        padded.extend(std::iter::repeat_n(*x.last().unwrap(), pad));
        let run = |input: &mut Vec<f64>| {
            let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
            for v in input.iter_mut() {
                let y = filter.b[0] * *v + filter.b[1] * x1 + filter.b[2] * x2
                    - filter.a[0] * y1
                    - filter.a[1] * y2;
                (x2, x1, y2, y1) = (x1, *v, y1, y);
                *v = y;
            }
        };
        run(&mut padded);
        padded.reverse();
        run(&mut padded);
        padded.reverse();
        padded[pad..pad + x.len()].to_vec()
    }

    #[test]
    fn the_edges_behave_as_if_the_end_values_continued_forever() {
        let dt = 1e-3;
        let filter = Lowpass::new(8.0, dt).unwrap();
        // Starts at 1 and ends at −0.5 while still moving: the hard case for edges.
        let x: Vec<f64> = (0..1500)
            .map(|k| {
                let t = k as f64 * dt;
                1.0 - 1.5 * t / 1.5 + 0.3 * (2.0 * PI * 4.0 * t).sin()
            })
            .collect();
        let reference = padded_reference(&filter, &x, 20_000);
        let y = filter.filtfilt(&x);
        let worst = y
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-10, "{worst}");
    }

    #[test]
    fn a_signal_at_rest_before_its_first_sample_is_not_disturbed_by_a_late_transient() {
        // Zero for 50 samples, then a burst: the constant (zero) extension keeps the filtered
        // signal before the burst to the filter's own non-causal spread, never a mirror image.
        let dt = 1e-3;
        let x: Vec<f64> = (0..2000)
            .map(|k| if (50..80).contains(&k) { 1.0 } else { 0.0 })
            .collect();
        let filter = Lowpass::new(10.0, dt).unwrap();
        let y = filter.filtfilt(&x);
        let reference = padded_reference(&filter, &x, 20_000);
        for (a, b) in y.iter().zip(&reference) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn cutoffs_outside_zero_to_nyquist_are_refused_with_the_range() {
        for bad in [0.0, -5.0, f64::NAN, f64::INFINITY, 500.0, 800.0] {
            let err = Lowpass::new(bad, 1e-3).unwrap_err().to_string();
            assert!(err.starts_with("invalid lowpass:"), "{bad}: {err}");
            assert!(!err.contains('\n'));
        }
        let err = Lowpass::new(500.0, 1e-3).unwrap_err().to_string();
        assert!(
            err.contains("below 500 Hz") && err.contains("1 ms time step"),
            "{err}"
        );
        assert!(Lowpass::new(499.9, 1e-3).is_ok());
        // Near Nyquist and far below it the coefficients stay finite and the filter stable.
        for fc in [499.999_999, 1e-6] {
            let f = Lowpass::new(fc, 1e-3).unwrap();
            assert!(f.b.iter().chain(&f.a).all(|c| c.is_finite()));
            assert!(f.a[1] > 0.0 && f.a[1] < 1.0);
            let y = f.filtfilt(&[0.0, 1.0, 0.0, 0.0]);
            assert!(y.iter().all(|v| v.is_finite()));
        }
        assert!(Lowpass::new(10.0, 0.0).is_err());
        assert!(Lowpass::new(5.0, 1e-3).unwrap().filtfilt(&[]).is_empty());
    }
}
