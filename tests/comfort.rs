//! ISO 2631-1 comfort against independent truth: the design values of ISO 8041-1 Annex B for
//! Wk, the tolerances of ISO 8041-1 Table 5, and closed forms for a pure sine and a burst.

use std::f64::consts::{PI, SQRT_2};

use bumpsim::model::comfort::{self, RUNNING_RMS_WINDOW_S, wk_magnitude};
use bumpsim::{Bump, ComfortReaction, ProfileMode, Scenario, WkFilter, assess, presets, simulate};

/// ISO 8041-1:2017 Annex B, Table B.8: the design-goal factor of Wk per one-third-octave band,
/// band n at the exact centre 10^(n/10) Hz, to four significant figures.
const WK_TABLE_B8: [(i32, f64); 37] = [
    (-10, 0.03121),
    (-9, 0.04931),
    (-8, 0.07756),
    (-7, 0.1207),
    (-6, 0.1832),
    (-5, 0.2644),
    (-4, 0.3504),
    (-3, 0.4188),
    (-2, 0.4588),
    (-1, 0.4767),
    (0, 0.4825),
    (1, 0.4846),
    (2, 0.4935),
    (3, 0.5308),
    (4, 0.6335),
    (5, 0.8071),
    (6, 0.9648),
    (7, 1.039),
    (8, 1.054),
    (9, 1.037),
    (10, 0.9884),
    (11, 0.8989),
    (12, 0.7743),
    (13, 0.6373),
    (14, 0.5103),
    (15, 0.4031),
    (16, 0.316),
    (17, 0.2451),
    (18, 0.1857),
    (19, 0.1339),
    (20, 0.08873),
    (21, 0.05311),
    (22, 0.02922),
    (23, 0.01528),
    (24, 0.007795),
    (25, 0.003935),
    (26, 0.001978),
];

fn band_hz(n: i32) -> f64 {
    10f64.powf(f64::from(n) / 10.0)
}

/// ISO 8041-1:2017 Tables 4 and 5 for Wk: the allowed (upper, lower) deviation from the design
/// value, as fractions, at a frequency.
fn iso8041_tolerance(f_hz: f64) -> (f64, f64) {
    let (ft1, ft2, ft3, ft4) = (
        10f64.powf(-0.6),
        10f64.powf(-0.2),
        10f64.powf(1.8),
        10f64.powf(2.2),
    );
    if f_hz <= ft1 || f_hz >= ft4 {
        (0.26, 1.0)
    } else if f_hz < ft2 || f_hz > ft3 {
        (0.26, 0.21)
    } else {
        (0.12, 0.11)
    }
}

#[test]
fn the_analog_wk_formula_reproduces_the_iso_8041_table() {
    for (n, table) in WK_TABLE_B8 {
        let ours = wk_magnitude(band_hz(n));
        // Four significant figures: half a unit in the fourth digit.
        let rounding = 0.5 * 10f64.powf(table.log10().floor() - 3.0);
        assert!(
            (ours - table).abs() <= rounding * 1.0001,
            "band {n} ({:.3} Hz): {ours} vs {table}",
            band_hz(n)
        );
    }
    // The two values the issue quotes.
    assert!((wk_magnitude(1.0) - 0.482).abs() < 5e-4);
    assert!((wk_magnitude(band_hz(8)) - 1.054).abs() < 5e-4);
}

#[test]
fn the_digital_wk_stays_within_iso_8041_tolerance_up_to_80_hz() {
    // Every step the simulator chooses by default (1 ms halved), to 0.1 Hz – 79.4 Hz.
    for dt in [1e-3, 5e-4, 2.5e-4, 1.25e-4, 6.25e-5] {
        let filter = WkFilter::new(dt);
        let mut worst: f64 = 0.0;
        for (n, table) in WK_TABLE_B8.iter().copied().filter(|(n, _)| *n <= 19) {
            let f = band_hz(n);
            let ratio = filter.magnitude(f) / table;
            let (upper, lower) = iso8041_tolerance(f);
            assert!(
                ratio <= 1.0 + upper && ratio >= 1.0 - lower,
                "dt {dt}: band {n} ({f:.2} Hz) off by {:+.1} %",
                (ratio - 1.0) * 100.0
            );
            worst = worst.max((ratio - 1.0).abs());
        }
        // Far inside the tolerance: within 1.5 % of the design value everywhere up to 80 Hz.
        assert!(worst < 0.015, "dt {dt}: worst deviation {worst}");
    }
}

#[test]
fn a_steady_sine_comes_out_scaled_by_the_weighting() {
    // Time domain, independent of the transfer-function evaluation: after the transients,
    // the weighted amplitude of a 4 Hz sine is |Wk(4 Hz)| times the input's.
    let dt = 1e-3;
    let f = 4.0;
    let input: Vec<f64> = (0..20_000)
        .map(|k| (2.0 * PI * f * k as f64 * dt).sin())
        .collect();
    let mut out = Vec::new();
    WkFilter::new(dt).apply_into(&input, &mut out);
    let tail = &out[15_000..];
    let amplitude = tail.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let expected = wk_magnitude(f);
    assert!(
        (amplitude - expected).abs() < 2e-3 * expected,
        "{amplitude} vs {expected}"
    );
}

#[test]
fn the_block_filter_equals_the_sample_by_sample_cascade() {
    let s = Scenario::new(
        presets::vehicle("D").unwrap(),
        Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        },
        ProfileMode::Exact,
        30.0,
    );
    let r = simulate(&s).unwrap();
    let filter = WkFilter::new(r.time_step_s);
    let (mut block, mut sequential) = (Vec::new(), Vec::new());
    filter.apply_into(&r.vertical_acceleration_mps2, &mut block);
    filter.apply_sequential_into(&r.vertical_acceleration_mps2, &mut sequential);
    let scale = sequential.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (a, b) in block.iter().zip(&sequential) {
        assert!((a - b).abs() < 1e-12 * scale, "{a} vs {b}");
    }
    // The measures read off in the same pass equal those computed from the series afterwards.
    let a = assess(&s.vehicle, &r);
    assert_eq!(a.weighted_acceleration_mps2, block);
    let separate = comfort::assess(&r.t_s, &block, r.time_step_s);
    let c = a.comfort;
    for (x, y) in [
        (c.weighted_rms_mps2, separate.weighted_rms_mps2),
        (c.mtvv.value, separate.mtvv.value),
        (c.vdv, separate.vdv),
        (c.crest_factor, separate.crest_factor),
    ] {
        assert!((x - y).abs() < 1e-12 * y, "{x} vs {y}");
    }
    assert_eq!(c.mtvv.time_s, separate.mtvv.time_s);
    assert_eq!(c.weighted_peak, separate.weighted_peak);
    assert_eq!(c.band, separate.band);
}

fn sine(amplitude: f64, f_hz: f64, dt: f64, duration_s: f64) -> (Vec<f64>, Vec<f64>) {
    let n = (duration_s / dt).round() as usize;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let v = t
        .iter()
        .map(|&t| amplitude * (2.0 * PI * f_hz * t).sin())
        .collect();
    (t, v)
}

#[test]
fn rms_vdv_mtvv_and_crest_factor_of_a_pure_sine_match_their_closed_forms() {
    // A sin(ωt) over whole periods: r.m.s. A/√2, ∫ sin⁴ = 3T/8 so VDV = A (3T/8)^¼, every
    // 1 s window holds whole periods so the MTVV is the r.m.s., and the crest factor is √2.
    let (amplitude, f, dt, duration) = (1.7, 5.0, 1e-3, 4.0);
    let (t, v) = sine(amplitude, f, dt, duration);
    let rms = amplitude / SQRT_2;
    let vdv = amplitude * (3.0 * duration / 8.0).powf(0.25);
    assert!((comfort::rms(&v) - rms).abs() < 1e-12 * rms);
    assert!((comfort::vdv(&v, dt) - vdv).abs() < 1e-12 * vdv);
    let mtvv = comfort::mtvv(&t, &v, dt, RUNNING_RMS_WINDOW_S);
    assert!((mtvv.value - rms).abs() < 1e-9 * rms, "{}", mtvv.value);
    let c = comfort::assess(&t, &v, dt);
    assert!((c.weighted_rms_mps2 - rms).abs() < 1e-12 * rms);
    assert!((c.vdv - vdv).abs() < 1e-12 * vdv);
    assert!((c.crest_factor - SQRT_2).abs() < 1e-6);
    // The run's duration: from the first sample to the last, as the run itself reports it.
    assert_eq!(c.duration_s, *t.last().unwrap());
    assert!((c.duration_s - (duration - dt)).abs() < 1e-12);
    // 1.2 m/s² is "uncomfortable" in Annex C (0.8 to 1.6, above the 1 of the band below).
    assert_eq!(c.band.from, ComfortReaction::Uncomfortable);
    assert_eq!(c.band.to, ComfortReaction::Uncomfortable);
}

#[test]
fn the_mtvv_of_a_short_burst_is_its_energy_spread_over_the_window() {
    // A rectangular burst of height A lasting d < τ: the largest 1 s window holds all of it,
    // so MTVV = A √(d/τ), first reached where the burst ends; its VDV is A d^¼.
    let (a, d, dt) = (2.0, 0.25, 1e-3);
    let n = 5000;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let start = 1200;
    let len = (d / dt).round() as usize;
    let v: Vec<f64> = (0..n)
        .map(|k| {
            if (start..start + len).contains(&k) {
                a
            } else {
                0.0
            }
        })
        .collect();
    let mtvv = comfort::mtvv(&t, &v, dt, RUNNING_RMS_WINDOW_S);
    assert!((mtvv.value - a * (d / RUNNING_RMS_WINDOW_S).sqrt()).abs() < 1e-12);
    assert!((mtvv.time_s - t[start + len - 1]).abs() < 1e-12);
    assert!((comfort::vdv(&v, dt) - a * d.powf(0.25)).abs() < 1e-12);
    // A burst at the very start is seen through windows reaching back before the run, where
    // the car was at rest.
    let early: Vec<f64> = (0..n).map(|k| if k < len { a } else { 0.0 }).collect();
    let early_mtvv = comfort::mtvv(&t, &early, dt, RUNNING_RMS_WINDOW_S);
    assert!((early_mtvv.value - mtvv.value).abs() < 1e-12);
}

#[test]
fn the_weighting_is_linear_twice_the_motion_twice_every_measure() {
    // Doubling is exact in binary arithmetic, so a linear weighting gives exactly twice the
    // r.m.s., MTVV, VDV and peak, the same crest factor and the same times.
    let s = Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    );
    let r = simulate(&s).unwrap();
    let mut doubled = r.clone();
    for v in doubled.vertical_acceleration_mps2.iter_mut() {
        *v *= 2.0;
    }
    let (one, two) = (
        assess(&s.vehicle, &r).comfort,
        assess(&s.vehicle, &doubled).comfort,
    );
    assert_eq!(two.weighted_rms_mps2, 2.0 * one.weighted_rms_mps2);
    assert_eq!(two.mtvv.value, 2.0 * one.mtvv.value);
    assert_eq!(two.mtvv.time_s, one.mtvv.time_s);
    assert_eq!(two.vdv, 2.0 * one.vdv);
    assert_eq!(two.weighted_peak.value, 2.0 * one.weighted_peak.value);
    assert_eq!(two.crest_factor, one.crest_factor);
    assert!(two.band.from >= one.band.from);
}
