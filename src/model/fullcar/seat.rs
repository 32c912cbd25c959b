//! A seat cushion under an occupant point: the occupant's mass on a spring and a damper standing
//! on the body at the point (one degree of freedom, vertical).
//!
//! The occupant is light beside the body, so the cushion is driven by the body's motion at the
//! point and does not act back on it (one-way coupling, as seat transmissibility is measured and
//! as ISO 2631-1's SEAT value is defined). With `r` the occupant's height over the point's,
//! measured from the static deflection, and `a_b` the point's vertical acceleration,
//!
//! ```text
//! r̈ = −(k/m)·r − (c/m)·ṙ − a_b        the occupant's acceleration: a_b + r̈ = −(k/m)·r − (c/m)·ṙ
//! ```
//!
//! Between two samples `a_b` is taken linear (first-order hold, as the vehicle's road input), and
//! the two states step with the exact first-order-hold exponential of that system
//! ([`FohStep`]), so the only approximation is the hold of the sampled `a_b`.

use nalgebra::{SMatrix, Vector2};

use crate::model::discretization::FohStep;
pub use crate::model::vehicle::SeatCushion;

/// The occupant's vertical acceleration (m/s²) on the cushion at each sample of the point's
/// acceleration `point_mps2` (sampled every `time_step_s`), the cushion at its static rest at
/// the first sample (the vehicle stands still before the bump).
pub fn respond(cushion: &SeatCushion, point_mps2: &[f64], time_step_s: f64) -> Vec<f64> {
    let (kappa, gamma) = (
        cushion.stiffness_n_per_m / cushion.mass_kg,
        cushion.damping_n_s_per_m / cushion.mass_kg,
    );
    let a = SMatrix::<f64, 2, 2>::new(0.0, 1.0, -kappa, -gamma);
    let b = SMatrix::<f64, 2, 1>::new(0.0, -1.0);
    let step = FohStep::<1, 2>::new::<4>(&a, &b, time_step_s);
    let (g0, g1) = (step.gamma0.column(0), step.gamma1.column(0));
    let mut x = Vector2::zeros();
    let mut out = Vec::with_capacity(point_mps2.len());
    let mut previous = point_mps2.first().copied().unwrap_or(0.0);
    for (k, &u) in point_mps2.iter().enumerate() {
        if k > 0 {
            x = step.phi * x + g0 * previous + g1 * u;
            previous = u;
        }
        out.push(-kappa * x[0] - gamma * x[1]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A car seat's cushion: 55 kg on 60 kN/m and 1.1 kN·s/m (about 5.3 Hz, ζ ≈ 0.3).
    const CAR_SEAT: SeatCushion = SeatCushion {
        mass_kg: 55.0,
        stiffness_n_per_m: 60e3,
        damping_n_s_per_m: 1.1e3,
    };

    /// The same equations stepped by a classical RK4, 50 substeps per sample, the point's
    /// acceleration taken linear between samples: written from the equation of motion, not from
    /// the exponential.
    fn rk4(seat: &SeatCushion, point: &[f64], h: f64) -> Vec<f64> {
        let (m, k, c) = (seat.mass_kg, seat.stiffness_n_per_m, seat.damping_n_s_per_m);
        let f = |r: f64, v: f64, a: f64| (v, (-k * r - c * v) / m - a);
        let (mut r, mut v) = (0.0, 0.0);
        let mut out = vec![-(k * r + c * v) / m];
        let sub = 50;
        let dt = h / f64::from(sub);
        for w in point.windows(2) {
            let at = |s: f64| w[0] + (w[1] - w[0]) * s / h;
            for j in 0..sub {
                let t = f64::from(j) * dt;
                let (k1r, k1v) = f(r, v, at(t));
                let (k2r, k2v) = f(r + dt / 2.0 * k1r, v + dt / 2.0 * k1v, at(t + dt / 2.0));
                let (k3r, k3v) = f(r + dt / 2.0 * k2r, v + dt / 2.0 * k2v, at(t + dt / 2.0));
                let (k4r, k4v) = f(r + dt * k3r, v + dt * k3v, at(t + dt));
                r += dt / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
                v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            }
            out.push(-(k * r + c * v) / m);
        }
        out
    }

    #[test]
    fn the_exact_step_agrees_with_an_rk4_of_the_equation_of_motion() {
        // A pulse like a bump's (one half sine of 0.2 s), then free motion.
        let h = 1e-3;
        let point: Vec<f64> = (0..1500)
            .map(|i| {
                let t = f64::from(i) * h;
                if t < 0.2 {
                    4.0 * (std::f64::consts::PI * t / 0.2).sin()
                } else {
                    0.0
                }
            })
            .collect();
        let exact = respond(&CAR_SEAT, &point, h);
        let reference = rk4(&CAR_SEAT, &point, h);
        let peak = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = exact
            .iter()
            .zip(&reference)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(peak > 1.0, "the seat moves: {peak}");
        assert!(worst < 1e-9 * peak, "{worst} against a peak of {peak}");
    }

    #[test]
    fn a_sinusoid_is_passed_with_the_closed_form_transmissibility() {
        // Below, at and above the cushion's resonance; the amplitude of the last periods,
        // after the start-up transient has died away.
        let h = 2e-4;
        for f in [1.0, CAR_SEAT.natural_frequency_hz(), 12.0] {
            let n = (8.0 / h) as usize;
            let point: Vec<f64> = (0..n)
                .map(|i| (std::f64::consts::TAU * f * i as f64 * h).sin())
                .collect();
            let seat = respond(&CAR_SEAT, &point, h);
            let tail = &seat[n * 3 / 4..];
            let amplitude = tail.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let expected = CAR_SEAT.transmissibility(f);
            assert!(
                (amplitude - expected).abs() < 2e-3 * expected,
                "{f} Hz: {amplitude} against {expected}"
            );
        }
        assert!(CAR_SEAT.transmissibility(CAR_SEAT.natural_frequency_hz()) > 1.5);
        assert!(CAR_SEAT.transmissibility(12.0) < 0.5);
    }

    #[test]
    fn a_stiff_cushion_passes_the_point_s_acceleration_unchanged() {
        let stiff = SeatCushion {
            stiffness_n_per_m: 1e9,
            damping_n_s_per_m: 2.0 * 0.7 * (1e9f64 * 55.0).sqrt(),
            ..CAR_SEAT
        };
        let h = 1e-3;
        let point: Vec<f64> = (0..800)
            .map(|i| (std::f64::consts::TAU * 1.5 * f64::from(i) * h).sin())
            .collect();
        let seat = respond(&stiff, &point, h);
        let worst = seat
            .iter()
            .zip(&point)
            .skip(50)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(worst < 1e-3, "{worst}");
        assert_eq!(seat[0], 0.0);
    }
}
