//! Tyre loads, lift-off, the unilateral tyre and suspension travel against independent truth:
//! the weight of the car, a fine fixed-step integrator written here, and the series themselves.

use bumpsim::model::halfcar::{DOF, INPUTS, State};
use bumpsim::model::vehicle::{DEFAULT_BUMP_TRAVEL_M, DEFAULT_REBOUND_TRAVEL_M, GRAVITY_MPS2};
use bumpsim::{
    Assessment, Bump, ContactChange, HalfCar, Interval, ProfileMode, Response, Scenario,
    StaticLoads, TyreContact, Vehicle, Wheel, assess, presets, simulate,
};
use nalgebra::SVector;

fn scenario(name: &str, length_m: f64, height_m: f64, kmh: f64, contact: TyreContact) -> Scenario {
    let mut s = Scenario::new(
        presets::vehicle(name).unwrap(),
        Bump::Circular { length_m, height_m },
        ProfileMode::Exact,
        kmh,
    );
    s.tyre_contact = contact;
    s
}

fn run(s: &Scenario) -> (Response, Assessment) {
    let response = simulate(s).unwrap();
    let assessment = assess(&s.vehicle, &response);
    (response, assessment)
}

fn abs_max(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m, v| m.max(v.abs()))
}

#[test]
fn static_loads_sum_to_the_weight_and_balance_the_moments() {
    for vehicle in presets::builtin_vehicles() {
        let loads = StaticLoads::of(&vehicle);
        let weight = (vehicle.sprung_mass_kg
            + vehicle.front.unsprung_mass_kg
            + vehicle.rear.unsprung_mass_kg)
            * GRAVITY_MPS2;
        assert!(
            (loads.total_n() - weight).abs() < 1e-9 * weight,
            "{}",
            vehicle.name
        );
        // The sprung parts of the loads balance about the centre of gravity.
        let front_sprung = loads.front_n - vehicle.front.unsprung_mass_kg * GRAVITY_MPS2;
        let rear_sprung = loads.rear_n - vehicle.rear.unsprung_mass_kg * GRAVITY_MPS2;
        let moment =
            front_sprung * vehicle.cg_to_front_axle_m() - rear_sprung * vehicle.cg_to_rear_axle_m();
        assert!(moment.abs() < 1e-9 * weight, "{}: {moment}", vehicle.name);
        // And the response reports them.
        let (_, a) = run(&scenario(
            &vehicle.name,
            4.0,
            0.06,
            50.0,
            TyreContact::Linear,
        ));
        assert_eq!(a.safety.front.static_load_n, loads.front_n);
        assert_eq!(a.safety.rear.static_load_n, loads.rear_n);
    }
}

/// Fixed-step RK4 of the half-car with the road linear between samples (as the exact
/// discretization reads it), `substeps` per sample, with the linear tyre or one that cannot
/// pull. Returns, per sample: vertical acceleration, pitch (deg), front and rear compression,
/// bounce, front and rear tyre load, and the front and rear tyre-load margin
/// `F₀ + k₂ (z_r − z_u)` on the fine grid (for the switching instants).
struct Reference {
    series: [Vec<f64>; 7],
    /// Times at which the linear-load margin of each wheel changed sign on the fine grid
    /// (linear interpolation between substeps).
    switches: [Vec<f64>; 2],
}

fn reference(
    vehicle: &Vehicle,
    dt: f64,
    substeps: usize,
    road_front: &[f64],
    road_rear: &[f64],
    unilateral: bool,
) -> Reference {
    let halfcar = HalfCar::new(vehicle);
    let loads = StaticLoads::of(vehicle);
    let f0 = [loads.front_n, loads.rear_n];
    let k2 = [
        vehicle.front.tyre_stiffness_n_per_m,
        vehicle.rear.tyre_stiffness_n_per_m,
    ];
    let (lf, lr) = (halfcar.lf_m, halfcar.lr_m);
    // Suspension-only stiffness: the tyres are applied as forces below.
    let mut k_susp = halfcar.stiffness;
    k_susp[(2, 2)] -= k2[0];
    k_susp[(3, 3)] -= k2[1];
    let inv_mass = halfcar.mass.diagonal().map(|m| 1.0 / m);
    let tyre_force = |i: usize, q: &SVector<f64, DOF>, u: &SVector<f64, INPUTS>| {
        let f = k2[i] * (u[i] - q[2 + i]);
        if unilateral { f.max(-f0[i]) } else { f }
    };
    let accel = |x: &State, u: &SVector<f64, INPUTS>| -> SVector<f64, DOF> {
        let q = x.fixed_rows::<DOF>(0).into_owned();
        let v = x.fixed_rows::<DOF>(DOF).into_owned();
        let mut force = -(halfcar.damping * v) - k_susp * q;
        force[2] += tyre_force(0, &q, u);
        force[3] += tyre_force(1, &q, u);
        force.component_mul(&inv_mass)
    };
    let deriv = |x: &State, u: &SVector<f64, INPUTS>| -> State {
        let mut d = State::zeros();
        d.fixed_rows_mut::<DOF>(0)
            .copy_from(&x.fixed_rows::<DOF>(DOF));
        d.fixed_rows_mut::<DOF>(DOF).copy_from(&accel(x, u));
        d
    };
    let margin = |i: usize, x: &State, u: &SVector<f64, INPUTS>| f0[i] + k2[i] * (u[i] - x[2 + i]);
    let h = dt / substeps as f64;
    let mut x = State::zeros();
    let mut series: [Vec<f64>; 7] = Default::default();
    let mut switches: [Vec<f64>; 2] = Default::default();
    let n = road_front.len();
    for k in 0..n {
        let u = SVector::<f64, 2>::new(road_front[k], road_rear[k]);
        let a = accel(&x, &u);
        let load = |i: usize| {
            let l = margin(i, &x, &u);
            if unilateral { l.max(0.0) } else { l }
        };
        let values = [
            a[0],
            x[1].to_degrees(),
            x[2] - (x[0] - lf * x[1]),
            x[3] - (x[0] + lr * x[1]),
            x[0],
            load(0),
            load(1),
        ];
        for (s, v) in series.iter_mut().zip(values) {
            s.push(v);
        }
        if k + 1 == n {
            break;
        }
        let u1 = SVector::<f64, 2>::new(road_front[k + 1], road_rear[k + 1]);
        let u_at = |tau: f64| u + (u1 - u) * tau;
        for j in 0..substeps {
            let (t0, t1) = (j as f64 / substeps as f64, (j + 1) as f64 / substeps as f64);
            let tm = 0.5 * (t0 + t1);
            let before = [margin(0, &x, &u_at(t0)), margin(1, &x, &u_at(t0))];
            let k1 = deriv(&x, &u_at(t0));
            let k2v = deriv(&(x + k1 * (h / 2.0)), &u_at(tm));
            let k3 = deriv(&(x + k2v * (h / 2.0)), &u_at(tm));
            let k4 = deriv(&(x + k3 * h), &u_at(t1));
            x += (k1 + k2v * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            for i in 0..2 {
                let after = margin(i, &x, &u_at(t1));
                if (before[i] >= 0.0) != (after >= 0.0) {
                    let t = (k as f64 + t0) * dt + h * before[i] / (before[i] - after);
                    switches[i].push(t);
                }
            }
        }
    }
    Reference { series, switches }
}

fn ours(r: &Response, a: &Assessment) -> [Vec<f64>; 7] {
    [
        r.vertical_acceleration_mps2.clone(),
        r.pitch_deg.clone(),
        r.front_compression_m.clone(),
        r.rear_compression_m.clone(),
        r.bounce_m.clone(),
        a.front_tyre_load_n.clone(),
        a.rear_tyre_load_n.clone(),
    ]
}

const NAMES: [&str; 7] = [
    "acceleration",
    "pitch",
    "front compression",
    "rear compression",
    "bounce",
    "front load",
    "rear load",
];

/// Largest difference between two series, relative to the largest |value| of the reference.
fn worst(series: &[f64], reference: &[f64]) -> f64 {
    series
        .iter()
        .zip(reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / abs_max(reference)
}

#[test]
fn the_linear_tyre_loads_agree_with_an_independent_integrator() {
    // The load series comes from the compression, bounce and pitch; here it is recomputed from
    // a second integrator's wheel positions.
    for name in ["A", "D"] {
        let s = scenario(name, 0.9, 0.1, 30.0, TyreContact::Linear);
        let (r, a) = run(&s);
        let reference = reference(
            &s.vehicle,
            r.time_step_s,
            10,
            &r.road_front_m,
            &r.road_rear_m,
            false,
        );
        for (i, (series, expected)) in ours(&r, &a).iter().zip(&reference.series).enumerate() {
            let error = worst(series, expected);
            assert!(error < 1e-9, "{name} {}: {error:e}", NAMES[i]);
        }
    }
}

#[test]
fn lift_off_is_flagged_exactly_where_the_linear_load_crosses_zero() {
    let mut flagged = 0;
    for (name, length, height) in [("D", 0.9, 0.1), ("D", 0.6, 0.07), ("A", 0.6, 0.05)] {
        let s = scenario(name, length, height, 50.0, TyreContact::Linear);
        let (r, a) = run(&s);
        for wheel in Wheel::BOTH {
            let (load, safety) = match wheel {
                Wheel::Front => (&a.front_tyre_load_n, &a.safety.front),
                Wheel::Rear => (&a.rear_tyre_load_n, &a.safety.rear),
            };
            // Independently: every sign change of the sampled load, placed by interpolation.
            let mut crossings = Vec::new();
            for k in 1..load.len() {
                if (load[k - 1] < 0.0) != (load[k] < 0.0) {
                    let t = r.t_s[k - 1]
                        + (r.t_s[k] - r.t_s[k - 1]) * load[k - 1] / (load[k - 1] - load[k]);
                    crossings.push(t);
                }
            }
            let ends: Vec<f64> = safety
                .airborne
                .iter()
                .flat_map(|i| [i.start_s, i.end_s])
                .collect();
            assert_eq!(ends.len(), crossings.len(), "{name} {wheel:?}");
            for (e, c) in ends.iter().zip(&crossings) {
                assert!((e - c).abs() < 1e-12, "{name} {wheel:?}: {e} vs {c}");
            }
            // Every sample inside a flagged stretch is negative, every other one is not.
            let inside = |t: f64| safety.airborne.iter().any(|i| t > i.start_s && t < i.end_s);
            for (k, &t) in r.t_s.iter().enumerate() {
                assert_eq!(inside(t), load[k] < 0.0, "{name} {wheel:?} at {t}");
            }
            let total: f64 = safety.airborne.iter().map(Interval::duration_s).sum();
            assert!((safety.airborne_s - total).abs() < 1e-15);
            assert_eq!(safety.min_load_ratio < 0.0, !safety.airborne.is_empty());
            flagged += safety.airborne.len();
        }
    }
    assert!(flagged >= 4, "the scenarios must exercise lift-off");
}

#[test]
fn the_unilateral_tyre_equals_the_linear_one_while_no_wheel_leaves_the_road() {
    for name in ["A", "C", "D", "E"] {
        for kmh in [30.0, 50.0, 70.0] {
            let linear = scenario(name, 4.0, 0.06, kmh, TyreContact::Linear);
            let unilateral = scenario(name, 4.0, 0.06, kmh, TyreContact::Unilateral);
            let (rl, al) = run(&linear);
            let (ru, au) = run(&unilateral);
            assert!(!al.safety.any_airborne(), "{name} {kmh}: lifts off");
            assert!(ru.contact_events.is_empty(), "{name} {kmh}");
            for (i, (u, l)) in ours(&ru, &au).iter().zip(ours(&rl, &al)).enumerate() {
                let error = worst(u, &l);
                assert!(error < 1e-12, "{name} {kmh} {}: {error:e}", NAMES[i]);
            }
        }
    }
}

#[test]
fn the_unilateral_tyre_agrees_with_a_fine_fixed_step_reference_when_a_wheel_flies() {
    for (name, length, height, kmh) in [("D", 0.9, 0.1, 50.0), ("A", 0.6, 0.07, 30.0)] {
        let s = scenario(name, length, height, kmh, TyreContact::Unilateral);
        let (r, a) = run(&s);
        assert!(
            a.safety.front.airborne_s > 0.0 && a.safety.rear.airborne_s > 0.0,
            "{name}: both wheels must fly"
        );
        let fine = reference(
            &s.vehicle,
            r.time_step_s,
            20,
            &r.road_front_m,
            &r.road_rear_m,
            true,
        );
        for (i, (series, expected)) in ours(&r, &a).iter().zip(&fine.series).enumerate() {
            // What is left (about 1e-8) is the reference's own error at the kinks of the tyre
            // force: it falls to 2e-9 with 50 substeps.
            let error = worst(series, expected);
            assert!(error < 1e-7, "{name} {}: {error:e}", NAMES[i]);
        }
        // The switching instants, located inside the steps, match the reference's.
        for wheel in Wheel::BOTH {
            let ours: Vec<f64> = r
                .contact_events
                .iter()
                .filter(|e| e.wheel == wheel)
                .map(|e| e.time_s)
                .collect();
            let theirs = &fine.switches[wheel as usize];
            assert_eq!(
                ours.len(),
                theirs.len(),
                "{name} {wheel:?}: {ours:?} vs {theirs:?}"
            );
            for (o, t) in ours.iter().zip(theirs) {
                assert!((o - t).abs() < 1e-8, "{name} {wheel:?}: {o} vs {t}");
            }
        }
        // Lift-offs and landings alternate, starting with a lift-off, and the loads never pull.
        for wheel in Wheel::BOTH {
            let changes: Vec<ContactChange> = r
                .contact_events
                .iter()
                .filter(|e| e.wheel == wheel)
                .map(|e| e.change)
                .collect();
            for (k, change) in changes.iter().enumerate() {
                let expected = if k % 2 == 0 {
                    ContactChange::LiftOff
                } else {
                    ContactChange::Landing
                };
                assert_eq!(*change, expected, "{name} {wheel:?}");
            }
        }
        assert!(
            a.front_tyre_load_n
                .iter()
                .chain(&a.rear_tyre_load_n)
                .all(|&f| f >= 0.0)
        );
        // The wheel is off the road exactly where the unilateral load is zero.
        for (k, &t) in r.t_s.iter().enumerate() {
            let flying = a
                .safety
                .front
                .airborne
                .iter()
                .any(|i| t > i.start_s + 1e-9 && t < i.end_s - 1e-9);
            if flying {
                assert_eq!(a.front_tyre_load_n[k], 0.0, "{name} at {t}");
            }
        }
    }
}

#[test]
fn the_unilateral_wheel_flies_longer_than_the_linear_one_is_flagged() {
    // The linear tyre pulls the wheel back down; free, it stays up longer.
    let linear = run(&scenario("D", 0.9, 0.1, 50.0, TyreContact::Linear)).1;
    let free = run(&scenario("D", 0.9, 0.1, 50.0, TyreContact::Unilateral)).1;
    for wheel in Wheel::BOTH {
        let (l, u) = (linear.safety.wheel(wheel), free.safety.wheel(wheel));
        assert!(u.airborne_s > l.airborne_s, "{wheel:?}");
        // Both leave the road at the same moment: until then the models are the same.
        let (tl, tu) = (l.airborne[0].start_s, u.airborne[0].start_s);
        assert!((tl - tu).abs() < 2.0 * 2.5e-4, "{wheel:?}: {tl} vs {tu}");
    }
}

#[test]
fn travel_limits_report_strikes_where_the_compression_crosses_the_travel() {
    let mut s = scenario("D", 0.9, 0.1, 30.0, TyreContact::Linear);
    let (r, a) = run(&s);
    let front = &a.safety.front;
    assert_eq!(front.bump_stop.travel_m, DEFAULT_BUMP_TRAVEL_M);
    assert_eq!(front.rebound_stop.travel_m, DEFAULT_REBOUND_TRAVEL_M);
    let max = r.peaks.front_compression.value;
    assert!((front.bump_stop.margin_m - (DEFAULT_BUMP_TRAVEL_M - max)).abs() < 1e-15);
    assert!(
        front.bump_stop.hit(),
        "90 × 10 cm at 30 km/h compresses D's front by {max}"
    );
    for interval in &front.bump_stop.exceeded {
        for (k, &t) in r.t_s.iter().enumerate() {
            if t > interval.start_s && t < interval.end_s {
                assert!(r.front_compression_m[k] > DEFAULT_BUMP_TRAVEL_M);
            }
        }
    }
    let first = front.bump_stop.first_hit_s().unwrap();
    let k = r.t_s.iter().position(|&t| t > first).unwrap();
    assert!(r.front_compression_m[k - 1] <= DEFAULT_BUMP_TRAVEL_M);
    assert!(r.front_compression_m[k] > DEFAULT_BUMP_TRAVEL_M);
    // The rebound side: the largest extension is the most negative compression.
    let least = r
        .front_compression_m
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    assert!((front.rebound_stop.peak.value + least).abs() < 1e-15);
    // More travel, no strike; less rebound travel, a rebound strike; the motion is the same.
    s.vehicle.set("front.bump_travel_m", 0.12).unwrap();
    s.vehicle.set("front.rebound_travel_m", 0.02).unwrap();
    let (r2, a2) = run(&s);
    assert_eq!(r2.peaks, r.peaks);
    assert!(!a2.safety.front.bump_stop.hit());
    assert!(a2.safety.front.rebound_stop.hit());
    assert!(a2.safety.any_stop_hit());
    let warnings = a2.safety.warnings();
    assert!(
        warnings
            .windows(2)
            .all(|w| w[0].interval.start_s <= w[1].interval.start_s)
    );
    assert!(
        warnings
            .iter()
            .any(|w| w.to_string().contains("front rebound stop"))
    );
}

#[test]
fn a_vehicle_file_without_travel_keys_loads_with_the_defaults() {
    let text = presets::BUILTIN_VEHICLES[2].1;
    assert!(!text.contains("travel"));
    let v = presets::parse_vehicle(text, std::path::Path::new("D.toml")).unwrap();
    assert_eq!(v.front.bump_travel_m, 0.08);
    assert_eq!(v.rear.rebound_travel_m, 0.10);
    let with_keys = text.replace(
        "[rear]\n",
        "bump_travel_m = 0.07\nrebound_travel_m = 0.09\n\n[rear]\n",
    );
    let v = presets::parse_vehicle(&with_keys, std::path::Path::new("D.toml")).unwrap();
    assert_eq!(v.front.bump_travel_m, 0.07);
    assert_eq!(v.front.rebound_travel_m, 0.09);
    assert_eq!(v.rear.bump_travel_m, 0.08);
    let bad = text.replace("[rear]\n", "bump_travel_m = -0.07\n\n[rear]\n");
    let err = presets::parse_vehicle(&bad, std::path::Path::new("D.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("front.bump_travel_m") && err.contains("from 0.001 m to 1 m"),
        "{err}"
    );
}

#[test]
fn the_unilateral_integrator_converges_as_the_step_shrinks() {
    // Without any reference: halving the step changes the peaks by less and less.
    let mut s = scenario("D", 0.9, 0.1, 50.0, TyreContact::Unilateral);
    let mut previous: Option<f64> = None;
    let mut changes = Vec::new();
    for dt in [2.5e-4, 1.25e-4, 6.25e-5] {
        s.time_step_s = Some(dt);
        let (r, _) = run(&s);
        let peak = r.peaks.vertical_acceleration.value;
        if let Some(p) = previous {
            changes.push((peak - p).abs() / p);
        }
        previous = Some(peak);
    }
    assert!(changes[1] < changes[0] || changes[1] < 1e-9, "{changes:?}");
    assert!(changes[1] < 1e-4, "{changes:?}");
}
