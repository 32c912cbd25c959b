//! What the paper reads off the response: the maxima of its Table 2, the number of oscillation
//! peaks and when the motion has died out (§6).

use serde::Serialize;

use crate::model::halfcar::Signal;
use crate::model::scenario::WheelEvents;

/// A peak value and the time it occurs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Peak {
    /// The value, in the signal's unit.
    pub value: f64,
    /// When it occurs (s from the start of the run).
    pub time_s: f64,
}

impl Peak {
    /// Takes `value` at `time_s` where it is larger than the peak so far (the first on ties).
    pub(crate) fn raise(&mut self, value: f64, time_s: f64) {
        if value > self.value {
            *self = Peak { value, time_s };
        }
    }
}

/// The four maxima of the paper's Table 2.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Peaks {
    /// max |vertical acceleration| (m/s²).
    pub vertical_acceleration: Peak,
    /// max |pitch| (deg).
    pub pitch: Peak,
    /// max front suspension compression (m).
    pub front_compression: Peak,
    /// max rear suspension compression (m).
    pub rear_compression: Peak,
}

impl Peaks {
    /// The peak of one signal.
    pub fn of(&self, signal: Signal) -> Peak {
        match signal {
            Signal::VerticalAcceleration => self.vertical_acceleration,
            Signal::Pitch => self.pitch,
            Signal::FrontCompression => self.front_compression,
            Signal::RearCompression => self.rear_compression,
        }
    }

    /// The four values in [`Signal::ALL`] order.
    pub fn values(&self) -> [f64; 4] {
        Signal::ALL.map(|s| self.of(s).value)
    }
}

/// Largest absolute value of a series and its time (the first occurrence on ties).
pub fn max_abs(t_s: &[f64], values: &[f64]) -> Peak {
    extreme_by(t_s, values, f64::abs)
}

/// Largest value of a series and its time.
pub fn max(t_s: &[f64], values: &[f64]) -> Peak {
    extreme_by(t_s, values, |v| v)
}

fn extreme_by(t_s: &[f64], values: &[f64], key: impl Fn(f64) -> f64) -> Peak {
    // Two passes that the compiler can vectorize: the largest key over independent lanes
    // (a compare-and-select, which maps onto SIMD max instructions), then its first position.
    const LANES: usize = 8;
    let mut lanes = [f64::NEG_INFINITY; LANES];
    let chunks = values.chunks_exact(LANES);
    let tail = chunks.remainder();
    for chunk in chunks {
        for (best, &v) in lanes.iter_mut().zip(chunk) {
            let v = key(v);
            *best = if v > *best { v } else { *best };
        }
    }
    let best = lanes
        .into_iter()
        .chain(tail.iter().map(|&v| key(v)))
        .fold(f64::NEG_INFINITY, |m, v| if v > m { v } else { m });
    match values.iter().position(|&v| key(v) == best) {
        Some(index) => Peak {
            value: best,
            time_s: t_s[index],
        },
        None => Peak {
            value: 0.0,
            time_s: 0.0,
        },
    }
}

/// Share of the peak |vertical acceleration| that separates motion from rest: the response has
/// died out once it stays inside ±5 % of its peak (the usual 5 % settling band).
pub const SETTLING_BAND: f64 = 0.05;

/// The response after the peak, summarised as the paper does in §6.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Oscillation {
    /// The band (m/s²): [`SETTLING_BAND`] × the peak |vertical acceleration|.
    pub band_mps2: f64,
    /// Oscillation peaks of the vertical acceleration that leave the band (see [`oscillation`]).
    pub peak_count: usize,
    /// Of those, the ones that occur before the rear wheel reaches the bump.
    pub front_peak_count: usize,
    /// Of those, the ones from the rear wheel's passage on.
    pub rear_peak_count: usize,
    /// Time from the front wheel meeting the bump until the acceleration last leaves the band
    /// (s); `None` when it still leaves the band during the last second simulated.
    pub settling_time_s: Option<f64>,
}

/// Counts oscillation peaks and measures the settling time of the vertical acceleration.
///
/// Definition: the signal is cut at its sign changes into half-waves (lobes); every lobe whose
/// largest |value| exceeds the band (5 % of the overall peak) is one peak, timed at that largest
/// value. A peak belongs to the front wheel when it occurs before the rear wheel reaches the
/// bump, otherwise to the rear wheel. Counting lobes rather than local extrema makes the count
/// immune to ripples inside one half-wave.
pub fn oscillation(t_s: &[f64], acceleration: &[f64], events: &WheelEvents) -> Oscillation {
    oscillation_with_peak(t_s, acceleration, max_abs(t_s, acceleration).value, events)
}

/// [`oscillation`] for a series whose peak |value| (`overall`) is already known.
pub fn oscillation_with_peak(
    t_s: &[f64],
    acceleration: &[f64],
    overall: f64,
    events: &WheelEvents,
) -> Oscillation {
    let band = SETTLING_BAND * overall;
    let end = t_s.last().copied().unwrap_or(0.0);
    // The last sample outside the band; no peak can come after it.
    let Some(last_outside) = acceleration
        .iter()
        .rposition(|a| a.abs() > band)
        .filter(|_| overall > 0.0)
    else {
        return Oscillation {
            band_mps2: band,
            peak_count: 0,
            front_peak_count: 0,
            rear_peak_count: 0,
            settling_time_s: Some(0.0),
        };
    };

    let (mut front, mut rear) = (0, 0);
    let mut count_lobe = |lobe_max: f64, lobe_at: usize| {
        if lobe_max > band {
            if t_s[lobe_at] < events.rear_on_s {
                front += 1;
            } else {
                rear += 1;
            }
        }
    };
    // One pass up to the last excursion; a lobe ends where the sign flips (exact zeros belong
    // to no lobe and do not end one).
    let mut lobe_positive = true;
    let mut lobe_max = 0.0;
    let mut lobe_at = 0;
    for (k, &a) in acceleration[..=last_outside].iter().enumerate() {
        if a == 0.0 {
            continue;
        }
        let positive = a > 0.0;
        if positive != lobe_positive {
            count_lobe(lobe_max, lobe_at);
            lobe_positive = positive;
            lobe_max = 0.0;
        }
        if a.abs() > lobe_max {
            lobe_max = a.abs();
            lobe_at = k;
        }
    }
    count_lobe(lobe_max, lobe_at);

    let settled_at = t_s[last_outside];
    Oscillation {
        band_mps2: band,
        peak_count: front + rear,
        front_peak_count: front,
        rear_peak_count: rear,
        settling_time_s: (end - settled_at >= 1.0)
            .then(|| (settled_at - events.front_on_s).max(0.0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn events() -> WheelEvents {
        WheelEvents {
            front_on_s: 0.0,
            front_off_s: 0.1,
            rear_on_s: 1.0,
            rear_off_s: 1.1,
        }
    }

    #[test]
    fn peaks_of_a_decaying_sine_are_counted_per_half_wave() {
        // a(t) = e^{-t} sin(2π t) over 6 s: half-wave n peaks near t = n/2 + 0.25 with amplitude
        // ≈ e^{-(n/2+0.25)}·(correction); the band is 5 % of the first peak.
        let dt = 1e-3;
        let t: Vec<f64> = (0..6000).map(|k| k as f64 * dt).collect();
        let a: Vec<f64> = t
            .iter()
            .map(|&t| (-t).exp() * (2.0 * std::f64::consts::PI * t).sin())
            .collect();
        let osc = oscillation(&t, &a, &events());
        let first = max_abs(&t, &a).value;
        // Lobe extremes, computed independently by scanning each half period.
        let expected = (0..12)
            .filter(|&n| {
                let lobe = &a[n * 500..(n + 1) * 500];
                lobe.iter().fold(0.0f64, |m, v| m.max(v.abs())) > 0.05 * first
            })
            .count();
        assert_eq!(osc.peak_count, expected);
        // Two lobes lie before t = 1 s (the rear wheel's arrival in `events`).
        assert_eq!(osc.front_peak_count, 2);
        assert_eq!(osc.rear_peak_count, expected - 2);
        let settle = osc.settling_time_s.expect("settles");
        assert!(settle > 2.0 && settle < 3.5, "{settle}");
    }

    #[test]
    fn a_signal_still_moving_at_the_end_has_not_settled() {
        let t: Vec<f64> = (0..3000).map(|k| k as f64 * 1e-3).collect();
        let a: Vec<f64> = t.iter().map(|&t| (10.0 * t).sin()).collect();
        assert_eq!(oscillation(&t, &a, &events()).settling_time_s, None);
    }

    #[test]
    fn max_and_max_abs_report_value_and_time() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let v = [0.0, 2.0, -3.0, 1.0];
        assert_eq!(
            max_abs(&t, &v),
            Peak {
                value: 3.0,
                time_s: 2.0
            }
        );
        assert_eq!(
            max(&t, &v),
            Peak {
                value: 2.0,
                time_s: 1.0
            }
        );
    }
}
