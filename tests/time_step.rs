//! What the sampling of the road costs: the automatic time step of a measured profile follows
//! its shortest segment, a user's coarser step is warned about, and tyre-load extremes at a
//! corner of the road are read at the corner. Each against a converged fine-step reference (the
//! same exact integrator at a step where the road's sampling no longer matters, itself checked
//! to have converged).

use bumpsim::model::road::ProfileTable;
use bumpsim::{Bump, ProfileMode, Scenario, TyreContact, assess, presets, simulate};

fn spike() -> Bump {
    let points = vec![
        (0.0, 0.0),
        (2.0, 0.0),
        (2.01, 0.03),
        (2.02, 0.0),
        (4.0, 0.0),
    ];
    Bump::profile_table(ProfileTable::new("spike.csv", points).unwrap())
}

fn scenario(vehicle: &str, bump: Bump, kmh: f64, time_step_s: Option<f64>) -> Scenario {
    let mut s = Scenario::new(
        presets::vehicle(vehicle).unwrap(),
        bump,
        ProfileMode::Exact,
        kmh,
    );
    s.time_step_s = time_step_s;
    s
}

fn peaks(s: &Scenario) -> [f64; 4] {
    simulate(s).unwrap().peaks.values()
}

fn worst_relative(a: [f64; 4], b: [f64; 4]) -> f64 {
    a.iter()
        .zip(&b)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn a_narrow_spike_sets_the_automatic_step_and_its_peaks_converge() {
    let fine = peaks(&scenario("C", spike(), 50.0, Some(2e-6)));
    let coarser = peaks(&scenario("C", spike(), 50.0, Some(4e-6)));
    let settled = worst_relative(fine, coarser);
    assert!(settled < 2e-5, "the reference has converged: {settled:e}");
    let automatic = scenario("C", spike(), 50.0, None);
    let timing = automatic.run_timing().unwrap();
    // 1 cm segments at 13.9 m/s take 0.72 ms: at least 20 steps on each.
    assert!(timing.time_step_s <= 0.01 / (50.0 / 3.6) / 20.0);
    assert!(timing.resolution.is_none());
    let error = worst_relative(peaks(&automatic), fine);
    assert!(error < 2e-3, "automatic step: {:.4} % off", error * 100.0);
    // The step the whole span would give (1 ms) is 15.6 % low on the acceleration: what the
    // segment rule is there for.
    let coarse = peaks(&scenario("C", spike(), 50.0, Some(1e-3)));
    let low = 1.0 - coarse[0] / fine[0];
    assert!((0.15..0.17).contains(&low), "{low}");
}

#[test]
fn a_user_step_coarser_than_a_segment_needs_is_run_with_a_warning_naming_it() {
    let s = scenario("C", spike(), 50.0, Some(1e-3));
    let warning = s.run_timing().unwrap().resolution.expect("a warning");
    assert!((warning.segment.length_m - 0.01).abs() < 1e-12);
    assert_eq!(warning.segment.start_m, 2.0);
    assert_eq!(
        warning.to_string(),
        "a time step of 1 ms under-resolves the profile's shortest segment (0.01 m long at x = 2 m, crossed in 0.72 ms at 50 km/h); its corners fall between samples and the peaks they cause come out low: a time step of 0.03125 ms resolves it"
    );
    // The step it names resolves it, and a step that fine draws no warning.
    let named = scenario("C", spike(), 50.0, Some(warning.resolving_step_s));
    assert!(named.run_timing().unwrap().resolution.is_none());
    // Shapes without segments never warn.
    let circular = Bump::Circular {
        length_m: 4.0,
        height_m: 0.06,
    };
    assert!(
        scenario("C", circular, 50.0, Some(1e-3))
            .run_timing()
            .unwrap()
            .resolution
            .is_none()
    );
}

/// The tyre-load extremes of a run: front min, rear min, front max, rear max (N).
fn load_extremes(s: &Scenario) -> [f64; 4] {
    let r = simulate(s).unwrap();
    let a = assess(&s.vehicle, &r);
    let (f, b) = (&a.safety.front, &a.safety.rear);
    [
        f.min_load.value,
        b.min_load.value,
        f.max_load.value,
        b.max_load.value,
    ]
}

#[test]
fn tyre_load_extremes_at_a_corner_of_the_road_match_a_fine_step_reference() {
    let bump = || Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    let fine = load_extremes(&scenario("D", bump(), 30.0, Some(2e-6)));
    let finer = load_extremes(&scenario("D", bump(), 30.0, Some(4e-6)));
    assert!(
        worst_relative(fine, finer) < 1e-6,
        "the reference has converged"
    );
    // The rear minimum sits where the wheel runs off the bump's far edge: −11 875 N.
    assert!((fine[1] + 11_875.25).abs() < 0.1, "{}", fine[1]);
    let s = scenario("D", bump(), 30.0, None);
    let ours = load_extremes(&s);
    let error = worst_relative(ours, fine);
    assert!(
        error < 5e-4,
        "{:.4} % off: {ours:?} against {fine:?}",
        error * 100.0
    );
    // Read at the corner: the rear minimum's time is the instant the rear wheel leaves the bump.
    let r = simulate(&s).unwrap();
    let a = assess(&s.vehicle, &r);
    assert!((a.safety.rear.min_load.time_s - r.events.rear_off_s).abs() < 1e-12);
    assert!(a.safety.rear.min_load.time_s % r.time_step_s != 0.0);
    // The unrefined sample (−11 795 N at the 0.5 ms step, 0.7 % off) is what it replaces.
    let sampled = a
        .rear_tyre_load_n
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    assert!(sampled > ours[1] && (sampled - fine[1]) / fine[1].abs() > 5e-3);
}

#[test]
fn the_unilateral_tyre_and_smooth_bumps_keep_their_sampled_extremes() {
    // A cosine hump has no corners: nothing to refine, the extremes are the samples'.
    let cosine = Bump::Cosine {
        length_m: 3.0,
        height_m: 0.08,
    };
    let s = scenario("C", cosine, 40.0, None);
    let r = simulate(&s).unwrap();
    let a = assess(&s.vehicle, &r);
    let sampled_min = a
        .front_tyre_load_n
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    assert_eq!(a.safety.front.min_load.value, sampled_min);
    let mut s = scenario(
        "D",
        Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        },
        30.0,
        None,
    );
    s.tyre_contact = TyreContact::Unilateral;
    let r = simulate(&s).unwrap();
    let a = assess(&s.vehicle, &r);
    assert_eq!(a.safety.rear.min_load.value, 0.0);
}
