//! Ride comfort after ISO 2631-1:1997: the Wk frequency weighting of vertical acceleration,
//! the weighted r.m.s., the maximum transient vibration value (MTVV), the vibration dose value
//! (VDV), the crest factor, and the comfort reactions of its Annex C.
//!
//! Wk (ISO 2631-1 Annex A, the same weighting as ISO 8041-1) is a product of four analog
//! filters: band limiting (high-pass at f1 = 0.4 Hz and low-pass at f2 = 100 Hz, both
//! Butterworth, Q = 1/√2), the acceleration–velocity transition (f3 = f4 = 12.5 Hz, Q4 = 0.63)
//! and the upward step (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91). Each is turned into a
//! digital biquad by the bilinear transform, pre-warped at its own corner frequency so that the
//! corner lands where the analog filter has it. At the default steps (1 ms or finer) the
//! digital magnitude stays within 1.4 % of the design values of ISO 8041-1 Annex B up to 80 Hz
//! (the worst band is 79.4 Hz at 1 ms; at 0.125 ms the worst is 0.04 %), far inside the
//! ISO 8041-1 tolerances (+12 %/−11 % from 0.63 to 63 Hz, +26 %/−21 % beyond); the tests check
//! every one-third-octave band from 0.1 to 80 Hz. Steps coarser than 1 ms, which only an
//! explicit `--time-step` gives, weight the top of the band less accurately.
//! A two-rate response (a sweep point over a short bump) is weighted at its fine step up to
//! its tail and at 1 ms over the tail, so the statement holds for both parts.
//!
//! bumpsim weights the acceleration at the centre of gravity, where the paper's accelerometer
//! sat; a seat would add its own transmissibility.

use std::f64::consts::{FRAC_1_SQRT_2, PI};
use std::fmt;

use nalgebra::Complex;
use serde::Serialize;

use crate::model::metrics::Peak;

/// Band-limiting high-pass corner f1 (Hz).
pub const WK_F1_HZ: f64 = 0.4;
/// Band-limiting low-pass corner f2 (Hz).
pub const WK_F2_HZ: f64 = 100.0;
/// Acceleration–velocity transition f3 = f4 (Hz).
pub const WK_F3_HZ: f64 = 12.5;
/// Resonance frequency of the transition, f4 (Hz).
pub const WK_F4_HZ: f64 = 12.5;
/// Quality factor of the transition, Q4.
pub const WK_Q4: f64 = 0.63;
/// Upward step, numerator frequency f5 (Hz).
pub const WK_F5_HZ: f64 = 2.37;
/// Upward step, numerator quality factor Q5.
pub const WK_Q5: f64 = 0.91;
/// Upward step, denominator frequency f6 (Hz).
pub const WK_F6_HZ: f64 = 3.35;
/// Upward step, denominator quality factor Q6.
pub const WK_Q6: f64 = 0.91;

/// Integration time of the running r.m.s. whose maximum is the MTVV (s): ISO 2631-1 §6.3.1
/// recommends 1 s.
pub const RUNNING_RMS_WINDOW_S: f64 = 1.0;

/// An analog second-order section `(n2 s² + n1 s + n0) / (d2 s² + d1 s + d0)` and the
/// frequency it is pre-warped at (rad/s).
#[derive(Debug, Clone, Copy)]
struct AnalogSection {
    num: [f64; 3],
    den: [f64; 3],
    warp_rad_s: f64,
}

impl AnalogSection {
    fn response(&self, s: Complex<f64>) -> Complex<f64> {
        let poly = |c: &[f64; 3]| (s * c[0] + c[1]) * s + c[2];
        poly(&self.num) / poly(&self.den)
    }
}

/// The four analog sections of Wk (ISO 2631-1 Annex A, formulae A.1–A.4), coefficients highest
/// power first.
fn wk_sections() -> [AnalogSection; 4] {
    let w = |f: f64| 2.0 * PI * f;
    let (w1, w2, w4, w3) = (w(WK_F1_HZ), w(WK_F2_HZ), w(WK_F4_HZ), w(WK_F3_HZ));
    let (w5, w6) = (w(WK_F5_HZ), w(WK_F6_HZ));
    [
        // High-pass: s² / (s² + ω1/Q1 s + ω1²).
        AnalogSection {
            num: [1.0, 0.0, 0.0],
            den: [1.0, w1 / FRAC_1_SQRT_2, w1 * w1],
            warp_rad_s: w1,
        },
        // Low-pass: ω2² / (s² + ω2/Q2 s + ω2²).
        AnalogSection {
            num: [0.0, 0.0, w2 * w2],
            den: [1.0, w2 / FRAC_1_SQRT_2, w2 * w2],
            warp_rad_s: w2,
        },
        // Acceleration–velocity transition: (1 + s/ω3) / (1 + s/(Q4 ω4) + s²/ω4²).
        AnalogSection {
            num: [0.0, w4 * w4 / w3, w4 * w4],
            den: [1.0, w4 / WK_Q4, w4 * w4],
            warp_rad_s: w4,
        },
        // Upward step: (s² + ω5/Q5 s + ω5²) / (s² + ω6/Q6 s + ω6²); its gain rises from
        // (f5/f6)² ≈ 0.5 to 1.
        AnalogSection {
            num: [1.0, w5 / WK_Q5, w5 * w5],
            den: [1.0, w6 / WK_Q6, w6 * w6],
            warp_rad_s: w6,
        },
    ]
}

/// |Wk| of the analog weighting at `f_hz` (the formula the standards' tables are computed from).
pub fn wk_magnitude(f_hz: f64) -> f64 {
    let s = Complex::new(0.0, 2.0 * PI * f_hz);
    wk_sections()
        .iter()
        .map(|section| section.response(s))
        .product::<Complex<f64>>()
        .norm()
}

/// A digital biquad `(b0 + b1 z⁻¹ + b2 z⁻²) / (1 + a1 z⁻¹ + a2 z⁻²)`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Biquad {
    b0: f64,
    b1: f64,
    b2: f64,
    a1: f64,
    a2: f64,
}

impl Biquad {
    /// Bilinear transform `s = K (1 − z⁻¹)/(1 + z⁻¹)` with `K = ω_w / tan(ω_w T/2)`, which maps
    /// the warping frequency ω_w exactly. Where ω_w is too close to the Nyquist frequency for
    /// pre-warping to make sense (above a quarter of the sampling rate) plain `K = 2/T` is used.
    fn bilinear(section: &AnalogSection, time_step_s: f64) -> Self {
        let half = section.warp_rad_s * time_step_s / 2.0;
        let k = if half < PI / 4.0 {
            section.warp_rad_s / half.tan()
        } else {
            2.0 / time_step_s
        };
        let k2 = k * k;
        let [n2, n1, n0] = section.num;
        let [d2, d1, d0] = section.den;
        let a0 = d2 * k2 + d1 * k + d0;
        Biquad {
            b0: (n2 * k2 + n1 * k + n0) / a0,
            b1: 2.0 * (n0 - n2 * k2) / a0,
            b2: (n2 * k2 - n1 * k + n0) / a0,
            a1: 2.0 * (d0 - d2 * k2) / a0,
            a2: (d2 * k2 - d1 * k + d0) / a0,
        }
    }

    fn response(&self, z_inv: Complex<f64>) -> Complex<f64> {
        let num = (z_inv * self.b2 + self.b1) * z_inv + self.b0;
        let den = (z_inv * self.a2 + self.a1) * z_inv + 1.0;
        num / den
    }
}

/// Order of the digital Wk filter: four second-order sections.
const ORDER: usize = 8;
/// Samples filtered together by [`WkFilter::apply_into`].
const BLOCK: usize = 8;
/// Rows and columns of the block step: `[y[k..k+B]; w[k+B]] = M · [w[k]; a[k..k+B]]`.
const BLOCK_SIZE: usize = BLOCK + ORDER;

/// The Wk weighting as a digital filter for one sampling interval.
///
/// The filter is the cascade of four biquads. Sample by sample, a cascade is bound by the
/// latency and the scalar arithmetic of its recursion, so long series are filtered eight
/// samples at a time through the equivalent state-space form `w[k+1] = F w[k] + G a[k]`,
/// `y[k] = H w[k] + J a[k]` (the state being the cascade's own delay registers): with the
/// impulse response `h`, `y[k+j] = H Fʲ w[k] + Σ_{i≤j} h[j−i] a[k+i]` and
/// `w[k+B] = Fᴮ w[k] + Σᵢ Fᴮ⁻¹⁻ⁱ G a[k+i]`, one dense matrix–vector product per block that
/// vector units take in parallel. The result is the cascade's up to rounding (a test checks it).
#[derive(Debug, Clone, PartialEq)]
pub struct WkFilter {
    time_step_s: f64,
    sections: [Biquad; 4],
    /// The block step M, column-major: columns w[0..ORDER] then a[0..BLOCK], rows
    /// y[0..BLOCK] then w⁺[0..ORDER].
    block: [f64; BLOCK_SIZE * BLOCK_SIZE],
}

/// One sample through the cascade in transposed direct form II: `state` holds each section's
/// two delay registers.
#[inline(always)]
fn cascade_step(sections: &[Biquad; 4], state: &mut [f64; ORDER], sample: f64) -> f64 {
    let mut x = sample;
    for (s, q) in state.chunks_exact_mut(2).zip(sections) {
        let y = q.b0 * x + s[0];
        s[0] = q.b1 * x - q.a1 * y + s[1];
        s[1] = q.b2 * x - q.a2 * y;
        x = y;
    }
    x
}

impl WkFilter {
    /// The filter for samples `time_step_s` apart (s, positive).
    pub fn new(time_step_s: f64) -> Self {
        let sections = wk_sections().map(|section| Biquad::bilinear(&section, time_step_s));
        // Columns of M: the response to each unit state (free motion), then to a unit input
        // at each position of the block.
        let mut block = [0.0; BLOCK_SIZE * BLOCK_SIZE];
        for column in 0..BLOCK_SIZE {
            let mut state = [0.0; ORDER];
            let mut impulse_at = None;
            if column < ORDER {
                state[column] = 1.0;
            } else {
                impulse_at = Some(column - ORDER);
            }
            let entries = &mut block[column * BLOCK_SIZE..(column + 1) * BLOCK_SIZE];
            for (j, y) in entries[..BLOCK].iter_mut().enumerate() {
                let a = if impulse_at == Some(j) { 1.0 } else { 0.0 };
                *y = cascade_step(&sections, &mut state, a);
            }
            entries[BLOCK..].copy_from_slice(&state);
        }
        WkFilter {
            time_step_s,
            sections,
            block,
        }
    }

    /// The sampling interval (s).
    pub fn time_step_s(&self) -> f64 {
        self.time_step_s
    }

    /// |H(e^{jωT})| of the digital filter at `f_hz`.
    pub fn magnitude(&self, f_hz: f64) -> f64 {
        let z_inv = Complex::from_polar(1.0, -2.0 * PI * f_hz * self.time_step_s);
        self.sections
            .iter()
            .map(|section| section.response(z_inv))
            .product::<Complex<f64>>()
            .norm()
    }

    /// Filters `input` (from rest) into `output`, which is cleared first. Leading zeros stay
    /// zeros without being computed.
    pub fn apply_into(&self, input: &[f64], output: &mut Vec<f64>) {
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            fn wide(filter: &WkFilter, input: &[f64], output: &mut Vec<f64>) {
                filter.apply_inline(input, output)
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                return unsafe { wide(self, input, output) };
            }
        }
        self.apply_inline(input, output)
    }

    /// The same, one sample at a time through the cascade: the reference the block form is
    /// checked against.
    pub fn apply_sequential_into(&self, input: &[f64], output: &mut Vec<f64>) {
        output.clear();
        let mut state = [0.0; ORDER];
        output.extend(
            input
                .iter()
                .map(|&a| cascade_step(&self.sections, &mut state, a)),
        );
    }

    #[inline(always)]
    pub(crate) fn apply_inline(&self, input: &[f64], output: &mut Vec<f64>) {
        self.weigh_inline(input, output);
    }

    /// Filters `input` into `output` (as [`WkFilter::apply_into`]) and, in the same pass, sums
    /// what the ISO 2631-1 measures are made of.
    #[inline(always)]
    pub(crate) fn weigh_inline(&self, input: &[f64], output: &mut Vec<f64>) -> Sums {
        let n = input.len();
        let start = input.iter().position(|&v| v != 0.0).unwrap_or(n);
        output.clear();
        output.resize(n, 0.0);
        let window = ((RUNNING_RMS_WINDOW_S / self.time_step_s).round() as usize).max(1);
        let mut lanes = SumLanes::default();
        let mut running = Running::default();
        let mut w = [0.0; ORDER];
        let (state_columns, input_columns) = self.block.split_at(ORDER * BLOCK_SIZE);
        let mut k = start;
        while k + BLOCK <= n {
            let a = &input[k..k + BLOCK];
            // Two independent accumulators, so that the additions form two short chains.
            let mut from_state = [0.0; BLOCK_SIZE];
            accumulate(&mut from_state, state_columns, &w);
            let mut from_input = [0.0; BLOCK_SIZE];
            accumulate(&mut from_input, input_columns, a);
            let mut squares = [0.0; BLOCK];
            let y = &mut output[k..k + BLOCK];
            for j in 0..BLOCK {
                y[j] = from_state[j] + from_input[j];
                squares[j] = y[j] * y[j];
            }
            for r in 0..ORDER {
                w[r] = from_state[BLOCK + r] + from_input[BLOCK + r];
            }
            lanes.add(&squares);
            let mut change = [0.0; BLOCK];
            for (j, c) in change.iter_mut().enumerate() {
                let at = k + j;
                let old = if at >= window {
                    output[at - window]
                } else {
                    0.0
                };
                *c = squares[j] - old * old;
            }
            running.add_block(&change, k);
            k += BLOCK;
        }
        let mut squares = [0.0; BLOCK];
        for (j, at) in (k..n).enumerate() {
            let y = cascade_step(&self.sections, &mut w, input[at]);
            output[at] = y;
            squares[j] = y * y;
            let old = if at >= window {
                output[at - window]
            } else {
                0.0
            };
            running.add(squares[j] - old * old, at);
        }
        lanes.add(&squares);
        let (squares, fourth, peak_squared) = lanes.total();
        Sums {
            samples: n,
            length: n,
            squares,
            fourth,
            peak: peak_squared.sqrt(),
            peak_at: output
                .iter()
                .position(|&v| v * v == peak_squared)
                .unwrap_or(0),
            window_squares: running.best,
            window_at: running.best_at,
        }
    }
}

impl WkFilter {
    /// Filters `input` from rest into `output` (cleared first) starting from the cascade state
    /// `w`, eight samples at a time as [`WkFilter::apply_into`] does.
    #[inline(always)]
    fn filter_from_inline(&self, mut w: [f64; ORDER], input: &[f64], output: &mut Vec<f64>) {
        let n = input.len();
        output.clear();
        output.resize(n, 0.0);
        let (state_columns, input_columns) = self.block.split_at(ORDER * BLOCK_SIZE);
        let mut k = 0;
        while k + BLOCK <= n {
            let mut from_state = [0.0; BLOCK_SIZE];
            accumulate(&mut from_state, state_columns, &w);
            let mut from_input = [0.0; BLOCK_SIZE];
            accumulate(&mut from_input, input_columns, &input[k..k + BLOCK]);
            for j in 0..BLOCK {
                output[k + j] = from_state[j] + from_input[j];
            }
            for r in 0..ORDER {
                w[r] = from_state[BLOCK + r] + from_input[BLOCK + r];
            }
            k += BLOCK;
        }
        for at in k..n {
            output[at] = cascade_step(&self.sections, &mut w, input[at]);
        }
    }

    /// [`WkFilter::weigh_inline`] for a two-rate series (see
    /// [`CoarseTail`](crate::model::response::CoarseTail)): samples `0..=from` `self`'s step
    /// apart, the rest `coarse`'s, `ratio` times as long. The fine samples are weighted as a
    /// uniform run weights them; the tail by `coarse`, started from the state the coarse
    /// filter reaches over the fine samples at its own rate (every `ratio`-th), so that its
    /// memory of the bump (the 0.4 Hz high-pass holds it for seconds) carries on. Each tail
    /// sample stands for `ratio` fine samples in the sums, and the running r.m.s. window is
    /// the last second whatever the spacing inside it.
    #[inline(always)]
    pub(crate) fn weigh_two_rate_inline(
        &self,
        coarse: &WkFilter,
        input: &[f64],
        from: usize,
        ratio: usize,
        output: &mut Vec<f64>,
    ) -> Sums {
        let n = input.len();
        let fine = self.weigh_inline(&input[..=from], output);
        let mut w = [0.0; ORDER];
        let start = input[..=from]
            .iter()
            .position(|&v| v != 0.0)
            .unwrap_or(from)
            / ratio
            * ratio;
        for k in (start..=from).step_by(ratio) {
            cascade_step(&coarse.sections, &mut w, input[k]);
        }
        let mut tail = Vec::new();
        coarse.filter_from_inline(w, &input[from + 1..], &mut tail);
        output.extend_from_slice(&tail);
        let r = ratio as f64;
        let (mut squares, mut fourth, mut peak_squared) = (0.0, 0.0, 0.0f64);
        for &y in &tail {
            let y2 = y * y;
            squares += y2;
            fourth += y2 * y2;
            peak_squared = peak_squared.max(y2);
        }
        // The running window over the tail, in units of fine samples: it starts as the last
        // second of the fine part and, per tail sample, takes in `ratio` fine samples' worth
        // and lets go of `ratio` fine samples or one tail sample.
        let fine_window = ((RUNNING_RMS_WINDOW_S / self.time_step_s).round() as usize).max(1);
        let coarse_window = fine_window / ratio;
        let square = |k: usize| output[k] * output[k];
        let mut sum: f64 = ((from + 1).saturating_sub(fine_window)..=from)
            .map(square)
            .sum();
        let (mut best, mut best_at) = (fine.window_squares, fine.window_at);
        for j in 1..n - from {
            sum += r * square(from + j);
            if j > coarse_window {
                sum -= r * square(from + j - coarse_window);
            } else {
                // Fine samples (from + (j−1)·ratio − W, from + j·ratio − W] leave the window.
                let hi = (from + j * ratio).checked_sub(fine_window);
                let lo = (from + (j - 1) * ratio).checked_sub(fine_window);
                if let Some(hi) = hi {
                    let lo = lo.map_or(0, |lo| lo + 1);
                    for k in lo..=hi.min(from) {
                        sum -= square(k);
                    }
                }
            }
            if sum > best {
                best = sum;
                best_at = from + j;
            }
        }
        let peak = if peak_squared > fine.peak * fine.peak {
            (
                peak_squared.sqrt(),
                from + 1
                    + tail
                        .iter()
                        .position(|&v| v * v == peak_squared)
                        .unwrap_or(0),
            )
        } else {
            (fine.peak, fine.peak_at)
        };
        Sums {
            samples: from + 1 + ratio * (n - 1 - from),
            length: n,
            squares: fine.squares + r * squares,
            fourth: fine.fourth + r * fourth,
            peak: peak.0,
            peak_at: peak.1,
            window_squares: best,
            window_at: best_at,
        }
    }
}

/// What the ISO 2631-1 measures of a series are made of: sums over its samples, its largest
/// |value|, and the largest sum of squares over the running-r.m.s. window.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Sums {
    /// The number of samples the sums stand for: the series' length when it is uniform, the
    /// fine-step equivalent of a two-rate series.
    samples: usize,
    /// The series' length.
    length: usize,
    squares: f64,
    fourth: f64,
    peak: f64,
    peak_at: usize,
    window_squares: f64,
    window_at: usize,
}

impl Sums {
    /// The measures, with the times of their peaks read from `t_s`.
    pub(crate) fn comfort(&self, t_s: &[f64], time_step_s: f64) -> Comfort {
        if self.samples == 0 {
            return Comfort::default();
        }
        let rms = (self.squares / self.samples as f64).sqrt();
        let time = |k: usize| t_s.get(k).copied().unwrap_or(0.0);
        let mtvv = Peak {
            value: (self.window_squares * time_step_s / RUNNING_RMS_WINDOW_S)
                .max(0.0)
                .sqrt(),
            time_s: time(self.window_at),
        };
        Comfort {
            weighted_rms_mps2: rms,
            mtvv,
            vdv: (self.fourth * time_step_s).powf(0.25),
            weighted_peak: Peak {
                value: self.peak,
                time_s: time(self.peak_at),
            },
            crest_factor: if rms > 0.0 { self.peak / rms } else { 0.0 },
            duration_s: run_duration(t_s, self.length, time_step_s),
            band: ComfortBand::of(mtvv.value),
        }
    }
}

/// Sums of squares and fourth powers and the largest square, lane by lane.
#[derive(Debug, Clone, Copy, Default)]
struct SumLanes {
    squares: [f64; BLOCK],
    fourth: [f64; BLOCK],
    top: [f64; BLOCK],
}

impl SumLanes {
    #[inline(always)]
    fn add(&mut self, squares: &[f64; BLOCK]) {
        let lanes = self
            .squares
            .iter_mut()
            .zip(self.fourth.iter_mut())
            .zip(self.top.iter_mut());
        for (((sum, fourth), top), &v2) in lanes.zip(squares) {
            *sum += v2;
            *fourth += v2 * v2;
            *top = if v2 > *top { v2 } else { *top };
        }
    }

    fn total(&self) -> (f64, f64, f64) {
        (
            self.squares.iter().sum(),
            self.fourth.iter().sum(),
            self.top.iter().fold(0.0f64, |m, &v| m.max(v)),
        )
    }
}

/// The running sum of squares over the window and its largest value.
#[derive(Debug, Clone, Copy, Default)]
struct Running {
    sum: f64,
    best: f64,
    best_at: usize,
}

impl Running {
    /// Takes in the changes of a block of samples starting at index `first`. The prefix sums
    /// within the block do not depend on the running sum, so only one addition per block is
    /// carried from block to block.
    #[inline(always)]
    fn add_block(&mut self, change: &[f64; BLOCK], first: usize) {
        let mut prefix = [0.0; BLOCK];
        let mut acc = 0.0;
        for (p, &c) in prefix.iter_mut().zip(change) {
            acc += c;
            *p = acc;
        }
        let (mut block_best, mut block_at) = (f64::NEG_INFINITY, 0);
        for (j, &p) in prefix.iter().enumerate() {
            let sum = self.sum + p;
            if sum > block_best {
                block_best = sum;
                block_at = j;
            }
        }
        if block_best > self.best {
            self.best = block_best;
            self.best_at = first + block_at;
        }
        self.sum += acc;
    }

    #[inline(always)]
    fn add(&mut self, change: f64, at: usize) {
        self.sum += change;
        if self.sum > self.best {
            self.best = self.sum;
            self.best_at = at;
        }
    }
}

/// `acc += M·x` for a column-major matrix M with `R` rows and `x.len()` columns.
#[inline(always)]
fn accumulate<const R: usize>(acc: &mut [f64; R], matrix: &[f64], x: &[f64]) {
    for (column, &xc) in matrix.chunks_exact(R).zip(x) {
        for (a, &m) in acc.iter_mut().zip(column) {
            *a += m * xc;
        }
    }
}

/// The comfort reactions of ISO 2631-1 Annex C to the overall weighted acceleration, in
/// rising order. The ranges overlap, as the standard prints them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ComfortReaction {
    /// Less than 0.315 m/s².
    NotUncomfortable,
    /// 0.315 to 0.63 m/s².
    ALittleUncomfortable,
    /// 0.5 to 1 m/s².
    FairlyUncomfortable,
    /// 0.8 to 1.6 m/s².
    Uncomfortable,
    /// 1.25 to 2.5 m/s².
    VeryUncomfortable,
    /// Greater than 2 m/s².
    ExtremelyUncomfortable,
}

impl ComfortReaction {
    /// Every reaction, in rising order.
    pub const ALL: [ComfortReaction; 6] = [
        ComfortReaction::NotUncomfortable,
        ComfortReaction::ALittleUncomfortable,
        ComfortReaction::FairlyUncomfortable,
        ComfortReaction::Uncomfortable,
        ComfortReaction::VeryUncomfortable,
        ComfortReaction::ExtremelyUncomfortable,
    ];

    /// The range of weighted acceleration (m/s²) Annex C gives for this reaction.
    pub fn range_mps2(self) -> (f64, f64) {
        match self {
            ComfortReaction::NotUncomfortable => (0.0, 0.315),
            ComfortReaction::ALittleUncomfortable => (0.315, 0.63),
            ComfortReaction::FairlyUncomfortable => (0.5, 1.0),
            ComfortReaction::Uncomfortable => (0.8, 1.6),
            ComfortReaction::VeryUncomfortable => (1.25, 2.5),
            ComfortReaction::ExtremelyUncomfortable => (2.0, f64::INFINITY),
        }
    }

    /// The words of Annex C.
    pub fn label(self) -> &'static str {
        match self {
            ComfortReaction::NotUncomfortable => "not uncomfortable",
            ComfortReaction::ALittleUncomfortable => "a little uncomfortable",
            ComfortReaction::FairlyUncomfortable => "fairly uncomfortable",
            ComfortReaction::Uncomfortable => "uncomfortable",
            ComfortReaction::VeryUncomfortable => "very uncomfortable",
            ComfortReaction::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }
}

/// Where a weighted acceleration falls among the Annex C reactions: one reaction, or the two
/// whose overlapping ranges both hold it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ComfortBand {
    /// The mildest reaction whose range holds the value.
    pub from: ComfortReaction,
    /// The strongest reaction whose range holds the value (the same as `from` outside the
    /// overlaps).
    pub to: ComfortReaction,
}

impl Default for ComfortBand {
    fn default() -> Self {
        ComfortBand {
            from: ComfortReaction::NotUncomfortable,
            to: ComfortReaction::NotUncomfortable,
        }
    }
}

impl ComfortBand {
    /// The band of a weighted acceleration (m/s²). A value on a boundary belongs to the range
    /// that starts there (0.315 is "a little uncomfortable").
    pub fn of(weighted_mps2: f64) -> Self {
        let holds = |r: &ComfortReaction| {
            let (lo, hi) = r.range_mps2();
            weighted_mps2 >= lo && (weighted_mps2 < hi || hi.is_infinite())
        };
        let mut matching = ComfortReaction::ALL.iter().copied().filter(holds);
        let from = matching.next().unwrap_or(ComfortReaction::NotUncomfortable);
        let to = matching.next_back().unwrap_or(from);
        ComfortBand { from, to }
    }
}

impl fmt::Display for ComfortBand {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.from == self.to {
            f.write_str(self.from.label())
        } else {
            write!(f, "{} to {}", self.from.label(), self.to.label())
        }
    }
}

/// The ISO 2631-1 measures of a weighted acceleration series.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Comfort {
    /// Weighted r.m.s. acceleration a_w over the whole run (m/s²), ISO 2631-1 §6.1. It falls as
    /// the run gets longer, so compare it between runs of equal duration only.
    pub weighted_rms_mps2: f64,
    /// Maximum transient vibration value: the largest 1 s running r.m.s. (m/s²), §6.3.1, with
    /// the time at the end of that second.
    pub mtvv: Peak,
    /// Vibration dose value `(∫ a_w⁴ dt)^¼` (m/s^1.75), §6.3.2.
    pub vdv: f64,
    /// Largest |a_w| (m/s²), with its time.
    pub weighted_peak: Peak,
    /// Crest factor: largest |a_w| over the weighted r.m.s., §6.2.1 (above 9 the r.m.s. alone
    /// understates a shock, and the MTVV and VDV are the measures to read).
    pub crest_factor: f64,
    /// Duration of the run the r.m.s. and VDV are taken over (s): from the first sample to the
    /// last, the run's own duration (the r.m.s. is the mean square over its samples).
    pub duration_s: f64,
    /// Annex C reaction to the MTVV. The run-length-independent MTVV is used rather than the
    /// whole-run r.m.s., because a bump is a transient: ISO 2631-1 §6.3 recommends the running
    /// r.m.s. for transient vibration.
    pub band: ComfortBand,
}

/// Sum of squares and fourth powers and the largest |value| with its index, in one pass.
#[inline(always)]
fn moments(values: &[f64]) -> (f64, f64, f64, usize) {
    const LANES: usize = 8;
    let (mut s2, mut s4, mut top) = ([0.0; LANES], [0.0; LANES], [0.0f64; LANES]);
    let chunks = values.chunks_exact(LANES);
    let tail = chunks.remainder();
    for chunk in chunks {
        for (((s2, s4), top), &v) in s2
            .iter_mut()
            .zip(s4.iter_mut())
            .zip(top.iter_mut())
            .zip(chunk)
        {
            let v2 = v * v;
            *s2 += v2;
            *s4 += v2 * v2;
            *top = if v2 > *top { v2 } else { *top };
        }
    }
    let mut sum2: f64 = s2.iter().sum();
    let mut sum4: f64 = s4.iter().sum();
    let mut peak2 = top.iter().fold(0.0f64, |m, &v| m.max(v));
    for &v in tail {
        let v2 = v * v;
        sum2 += v2;
        sum4 += v2 * v2;
        peak2 = peak2.max(v2);
    }
    let at = values.iter().position(|&v| v * v == peak2).unwrap_or(0);
    (sum2, sum4, peak2.sqrt(), at)
}

/// r.m.s. of a series sampled at equal intervals.
pub fn rms(values: &[f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    (moments(values).0 / values.len() as f64).sqrt()
}

/// Vibration dose value `(Σ a⁴ Δt)^¼` of a series sampled every `time_step_s`.
pub fn vdv(values: &[f64], time_step_s: f64) -> f64 {
    (moments(values).1 * time_step_s).powf(0.25)
}

/// The largest running r.m.s. over `window_s` (linear integration, ISO 2631-1 formula 2):
/// `max over t₀ of √(1/τ ∫_{t₀−τ}^{t₀} a² dt)`, with the series taken as zero before its first
/// sample (the vehicle at rest). Returns the value and the time t₀ at which it occurs.
#[inline(always)]
pub fn mtvv(t_s: &[f64], values: &[f64], time_step_s: f64, window_s: f64) -> Peak {
    // The running sum of squares over the window, `S[k] = S[k−1] + a[k]² − a[k−W]²`, is one
    // long chain of additions; it is run as LANES independent chains over consecutive
    // stretches of the series, each started from its own window sum.
    const LANES: usize = 4;
    let n = values.len();
    let window = ((window_s / time_step_s).round() as usize).max(1);
    let stretch = n / LANES;
    let starts: [usize; LANES] = std::array::from_fn(|l| l * stretch);
    let mut running: [f64; LANES] = std::array::from_fn(|l| {
        sum_of_squares(&values[starts[l].saturating_sub(window)..starts[l]])
    });
    let mut best = [f64::NEG_INFINITY; LANES];
    let mut best_at = [0usize; LANES];
    for j in 0..stretch {
        for lane in 0..LANES {
            let k = starts[lane] + j;
            let v = values[k];
            let old = if k >= window { values[k - window] } else { 0.0 };
            running[lane] += v * v - old * old;
            let better = running[lane] > best[lane];
            best[lane] = if better { running[lane] } else { best[lane] };
            best_at[lane] = if better { k } else { best_at[lane] };
        }
    }
    // The last lane carries on over what the equal stretches leave.
    let last = LANES - 1;
    for k in LANES * stretch..n {
        let v = values[k];
        let old = if k >= window { values[k - window] } else { 0.0 };
        running[last] += v * v - old * old;
        if running[last] > best[last] {
            best[last] = running[last];
            best_at[last] = k;
        }
    }
    // The earliest of equal maxima: lanes run in time order.
    let (mut sum, mut at) = (0.0f64, 0usize);
    for lane in 0..LANES {
        if best[lane] > sum {
            (sum, at) = (best[lane], best_at[lane]);
        }
    }
    Peak {
        value: (sum * time_step_s / window_s).max(0.0).sqrt(),
        time_s: t_s.get(at).copied().unwrap_or(0.0),
    }
}

/// The duration of a run of `samples` samples: the time of its last sample, read from `t_s`
/// so that it is the very number the run reports.
fn run_duration(t_s: &[f64], samples: usize, time_step_s: f64) -> f64 {
    match samples.checked_sub(1) {
        Some(last) => t_s.get(last).copied().unwrap_or(last as f64 * time_step_s),
        None => 0.0,
    }
}

/// Sum of squares, over independent lanes so that it vectorizes.
#[inline(always)]
fn sum_of_squares(values: &[f64]) -> f64 {
    const LANES: usize = 8;
    let mut lanes = [0.0; LANES];
    let chunks = values.chunks_exact(LANES);
    let tail = chunks.remainder();
    for chunk in chunks {
        for (s, &v) in lanes.iter_mut().zip(chunk) {
            *s += v * v;
        }
    }
    lanes.iter().sum::<f64>() + tail.iter().map(|v| v * v).sum::<f64>()
}

/// The ISO 2631-1 measures of a Wk-weighted series `weighted` (m/s²) sampled at `t_s`, every
/// `time_step_s`.
#[inline(always)]
pub fn assess(t_s: &[f64], weighted: &[f64], time_step_s: f64) -> Comfort {
    let n = weighted.len();
    if n == 0 {
        return Comfort::default();
    }
    let (sum2, sum4, peak, at) = moments(weighted);
    let weighted_rms_mps2 = (sum2 / n as f64).sqrt();
    let mtvv = mtvv(t_s, weighted, time_step_s, RUNNING_RMS_WINDOW_S);
    Comfort {
        weighted_rms_mps2,
        mtvv,
        vdv: (sum4 * time_step_s).powf(0.25),
        weighted_peak: Peak {
            value: peak,
            time_s: t_s[at],
        },
        crest_factor: if weighted_rms_mps2 > 0.0 {
            peak / weighted_rms_mps2
        } else {
            0.0
        },
        duration_s: run_duration(t_s, n, time_step_s),
        band: ComfortBand::of(mtvv.value),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_follow_annex_c_with_its_overlaps() {
        let band = |a: f64| ComfortBand::of(a).to_string();
        assert_eq!(band(0.0), "not uncomfortable");
        assert_eq!(band(0.3), "not uncomfortable");
        assert_eq!(band(0.315), "a little uncomfortable");
        assert_eq!(band(0.55), "a little uncomfortable to fairly uncomfortable");
        assert_eq!(band(0.7), "fairly uncomfortable");
        assert_eq!(band(0.9), "fairly uncomfortable to uncomfortable");
        assert_eq!(band(1.1), "uncomfortable");
        assert_eq!(band(1.3), "uncomfortable to very uncomfortable");
        assert_eq!(band(2.2), "very uncomfortable to extremely uncomfortable");
        assert_eq!(band(9.0), "extremely uncomfortable");
    }

    #[test]
    fn leading_zeros_are_kept_and_the_filter_is_causal() {
        let filter = WkFilter::new(1e-3);
        let mut input = vec![0.0; 100];
        input[50] = 1.0;
        let mut out = Vec::new();
        filter.apply_into(&input, &mut out);
        assert_eq!(out.len(), 100);
        assert!(out[..50].iter().all(|&v| v == 0.0));
        assert!(out[50] != 0.0);
    }
}
