//! The full vehicle against independent truth: the half-car it must reduce to, the closed-form
//! static roll on a one-sided bump, an RK4 integration of equations of motion written here from
//! the forces, and the geometry of a cushion under wide and narrow tracks.

mod common;

use bumpsim::model::fullcar::model::Corner;
use bumpsim::model::vehicle::GRAVITY_MPS2;
use bumpsim::{
    Bump, FullScenario, Lateral, ProfileMode, RampShape, Scenario, Side, TyreContact, Vehicle,
    assess, assess_full, presets, simulate, simulate_full,
};

fn scale(values: &[f64]) -> f64 {
    values
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()))
        .max(1e-300)
}

/// The largest difference between two series over the scale of the second.
fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let s = scale(b);
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / s)
        .fold(0.0, f64::max)
}

fn scenario(name: &str, bump: Bump, kmh: f64) -> Scenario {
    Scenario::new(
        presets::vehicle(name).unwrap(),
        bump,
        ProfileMode::Exact,
        kmh,
    )
}

fn pr32_cushion() -> (Bump, Lateral) {
    // TRL PR32's bus cushion: 75 mm, 1:8 on/off ramps (0.6 m), 1:4 side ramps, 1.4 m plateau
    // width; 2.5 m plateau length.
    (
        Bump::FlatTop {
            height_m: 0.075,
            ramp_length_m: 0.6,
            plateau_length_m: 2.5,
            ramp_shape: RampShape::Straight,
        },
        Lateral::Cushion {
            plateau_width_m: 1.4,
            side_ramp_ratio: 4.0,
        },
    )
}

#[test]
fn equal_wheels_over_a_full_width_bump_reproduce_the_half_car() {
    let bumps = [
        Bump::PAPER_EXAMPLE,
        Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        },
        Bump::FlatTop {
            height_m: 0.075,
            ramp_length_m: 0.6,
            plateau_length_m: 2.5,
            ramp_shape: RampShape::Straight,
        },
    ];
    for name in ["A", "C", "D", "E"] {
        for bump in &bumps {
            for contact in TyreContact::ALL {
                for enveloping in [false, true] {
                    let mut s = scenario(name, bump.clone(), 50.0);
                    s.tyre_contact = contact;
                    s.enveloping = enveloping;
                    // A bar and unequal tracks change nothing while left and right move alike.
                    s.vehicle.front.anti_roll_stiffness_nm_per_rad = 15_000.0;
                    s.vehicle.rear.track_width_m = 1.62;
                    let half = simulate(&s).unwrap();
                    let full = simulate_full(&FullScenario::new(s.clone())).unwrap();
                    let r = &full.response;
                    let what = format!("{name} {bump:?} {contact:?} enveloping {enveloping}");
                    assert_eq!(r.t_s, half.t_s, "{what}");
                    for (label, a, b) in [
                        ("bounce", &r.bounce_m, &half.bounce_m),
                        ("pitch", &r.pitch_deg, &half.pitch_deg),
                        (
                            "acceleration",
                            &r.vertical_acceleration_mps2,
                            &half.vertical_acceleration_mps2,
                        ),
                        ("front", &full.compression_m[0], &half.front_compression_m),
                        (
                            "front right",
                            &full.compression_m[1],
                            &half.front_compression_m,
                        ),
                        ("rear", &full.compression_m[2], &half.rear_compression_m),
                        (
                            "rear right",
                            &full.compression_m[3],
                            &half.rear_compression_m,
                        ),
                    ] {
                        let d = rel_diff(a, b);
                        assert!(d < 1e-9, "{what}: {label} differs by {d:e}");
                    }
                    assert!(scale(&full.roll_deg) < 1e-12, "{what}: roll");
                    let half_a = assess(&s.vehicle, &half);
                    let full_a = assess_full(&s.vehicle, &full);
                    for (corner, axle) in [
                        (Corner::FrontLeft, &half_a.front_tyre_load_n),
                        (Corner::FrontRight, &half_a.front_tyre_load_n),
                        (Corner::RearLeft, &half_a.rear_tyre_load_n),
                        (Corner::RearRight, &half_a.rear_tyre_load_n),
                    ] {
                        let doubled: Vec<f64> = full_a.tyre_load_n[corner.index()]
                            .iter()
                            .map(|f| 2.0 * f)
                            .collect();
                        let d = rel_diff(&doubled, axle);
                        assert!(d < 1e-9, "{what}: {} load differs by {d:e}", corner.name());
                    }
                    assert_eq!(
                        full_a.safety.any_airborne(),
                        half_a.safety.any_airborne(),
                        "{what}"
                    );
                    assert_eq!(
                        full_a.safety.any_stop_hit(),
                        half_a.safety.any_stop_hit(),
                        "{what}"
                    );
                    assert!(
                        (full_a.comfort.weighted_rms_mps2 - half_a.comfort.weighted_rms_mps2).abs()
                            < 1e-9 * half_a.comfort.weighted_rms_mps2
                    );
                }
            }
        }
    }
}

/// The static roll on a long one-sided plateau of height h under the left wheels: half of it
/// lifts everything (h/2 of bounce, no pitch), the other half rolls the body. Per axle the tyres
/// (`k_t·t²/4`) and the suspension (`k·t²/4` plus the bar) are roll springs in series between
/// the road's roll `h/t` and the body, and the body settles where the two axles' moments cancel:
/// `φ = Σ K_e·h/t / Σ K_e` with `K_e = K_t·K_s/(K_t + K_s)`.
#[test]
fn a_one_sided_plateau_settles_at_the_closed_form_roll() {
    let h = 0.05;
    let mut vehicle = presets::vehicle("D").unwrap();
    vehicle.front.track_width_m = 1.58;
    vehicle.rear.track_width_m = 1.52;
    vehicle.front.anti_roll_stiffness_nm_per_rad = 25_000.0;
    vehicle.rear.anti_roll_stiffness_nm_per_rad = 8_000.0;
    let bump = Bump::FlatTop {
        height_m: h,
        ramp_length_m: 1.0,
        plateau_length_m: 150.0,
        ramp_shape: RampShape::Straight,
    };
    let mut full = FullScenario::new(Scenario::new(
        vehicle.clone(),
        bump,
        ProfileMode::Exact,
        20.0,
    ));
    full.lateral = Lateral::OneSided { side: Side::Left };
    let response = simulate_full(&full).unwrap();
    let mut numerator = 0.0;
    let mut denominator = 0.0;
    for axle in [&vehicle.front, &vehicle.rear] {
        let t = axle.track_width_m;
        let kt = axle.tyre_stiffness_n_per_m * t * t / 4.0;
        let ks =
            axle.suspension_stiffness_n_per_m * t * t / 4.0 + axle.anti_roll_stiffness_nm_per_rad;
        let ke = kt * ks / (kt + ks);
        numerator += ke * h / t;
        denominator += ke;
    }
    let roll = (numerator / denominator).to_degrees();
    // Mid-plateau: both axles have been on it for over 10 s.
    let v = full.scenario.speed_mps;
    let at =
        ((1.0 + vehicle.wheelbase_m + 1.0 + 75.0) / v / response.response.time_step_s) as usize;
    let r = &response.response;
    assert!(
        (response.roll_deg[at] - roll).abs() < 1e-9 * roll,
        "{} vs {roll}",
        response.roll_deg[at]
    );
    assert!(
        (r.bounce_m[at] - h / 2.0).abs() < 1e-11,
        "{}",
        r.bounce_m[at]
    );
    assert!(r.pitch_deg[at].abs() < 1e-9, "{}", r.pitch_deg[at]);
    // The body is statically indeterminate on four wheels: each axle's tyres carry the roll
    // moment K_e·(h/t − φ) as ±ΔF = K_e·(h/t − φ)/t, the raised (left) side more; the two
    // axles' moments cancel (a warp of the body on its springs).
    let assessment = assess_full(&vehicle, &response);
    let statics = bumpsim::model::fullcar::static_wheel_loads(&vehicle);
    let phi = numerator / denominator;
    let mut moments = 0.0;
    for corner in Corner::ALL {
        let axle = if corner.index() < 2 {
            &vehicle.front
        } else {
            &vehicle.rear
        };
        let t = axle.track_width_m;
        let kt = axle.tyre_stiffness_n_per_m * t * t / 4.0;
        let ks =
            axle.suspension_stiffness_n_per_m * t * t / 4.0 + axle.anti_roll_stiffness_nm_per_rad;
        let transfer = kt * ks / (kt + ks) * (h / t - phi) / t;
        let sign = if corner.is_left() { 1.0 } else { -1.0 };
        let expected = statics[corner.index()] + sign * transfer;
        let load = assessment.tyre_load_n[corner.index()][at];
        assert!(
            (load - expected).abs() < 1e-6,
            "{}: {load} vs {expected}",
            corner.name()
        );
        moments += sign * transfer * t / 2.0;
    }
    assert!(moments.abs() < 1e-9, "{moments}");
    let total: f64 = statics.iter().sum();
    let weight =
        (vehicle.sprung_mass_kg + vehicle.front.unsprung_mass_kg + vehicle.rear.unsprung_mass_kg)
            * GRAVITY_MPS2;
    assert!((total - weight).abs() < 1e-9 * weight);
}

/// The equations of motion written from the forces, for the RK4 below: springs and dampers
/// between each body point and its wheel, the bars on the axles' roll relative to the body,
/// the tyres between wheel and road.
fn accelerations(vehicle: &Vehicle, q: &[f64; 7], dq: &[f64; 7], road: &[f64; 4]) -> [f64; 7] {
    let lf = vehicle.cg_to_front_axle_m();
    let lr = vehicle.cg_to_rear_axle_m();
    let axles = [&vehicle.front, &vehicle.front, &vehicle.rear, &vehicle.rear];
    let xs = [lf, lf, -lr, -lr];
    let ys = [
        vehicle.front.track_width_m / 2.0,
        -vehicle.front.track_width_m / 2.0,
        vehicle.rear.track_width_m / 2.0,
        -vehicle.rear.track_width_m / 2.0,
    ];
    let mut force_body = [0.0; 3]; // force, pitch moment, roll moment
    let mut wheel = [0.0; 4];
    let mut compression = [0.0; 4];
    for i in 0..4 {
        let body = q[0] - xs[i] * q[1] + ys[i] * q[2];
        let body_rate = dq[0] - xs[i] * dq[1] + ys[i] * dq[2];
        compression[i] = q[3 + i] - body;
        let suspension = axles[i].suspension_stiffness_n_per_m / 2.0 * compression[i]
            + axles[i].damping_ns_per_m / 2.0 * (dq[3 + i] - body_rate);
        // Pushes the body up and the wheel down.
        force_body[0] += suspension;
        force_body[1] += -xs[i] * suspension;
        force_body[2] += ys[i] * suspension;
        wheel[i] = -suspension + axles[i].tyre_stiffness_n_per_m / 2.0 * (road[i] - q[3 + i]);
    }
    for (l, r, axle) in [(0, 1, &vehicle.front), (2, 3, &vehicle.rear)] {
        // Moment k_b·(c_L − c_R)/t on the body, rolling it towards the axle; its reaction on
        // the wheels is ±moment/t.
        let t = axle.track_width_m;
        let moment = axle.anti_roll_stiffness_nm_per_rad * (compression[l] - compression[r]) / t;
        force_body[2] += moment;
        wheel[l] -= moment / t;
        wheel[r] += moment / t;
    }
    [
        force_body[0] / vehicle.sprung_mass_kg,
        force_body[1] / vehicle.pitch_inertia_kgm2,
        force_body[2] / vehicle.roll_inertia_kgm2,
        wheel[0] / (vehicle.front.unsprung_mass_kg / 2.0),
        wheel[1] / (vehicle.front.unsprung_mass_kg / 2.0),
        wheel[2] / (vehicle.rear.unsprung_mass_kg / 2.0),
        wheel[3] / (vehicle.rear.unsprung_mass_kg / 2.0),
    ]
}

#[test]
fn an_off_centre_cushion_crossing_matches_an_independent_rk4() {
    let (bump, lateral) = pr32_cushion();
    let mut vehicle = presets::vehicle("C").unwrap();
    vehicle.front.anti_roll_stiffness_nm_per_rad = 12_000.0;
    vehicle.rear.anti_roll_stiffness_nm_per_rad = 4_000.0;
    let mut full = FullScenario::new(Scenario::new(
        vehicle.clone(),
        bump,
        ProfileMode::Exact,
        25.0,
    ));
    full.lateral = lateral;
    full.offset_m = 0.35;
    let response = simulate_full(&full).unwrap();
    let r = &response.response;
    let dt = r.time_step_s;
    let substeps = 8;
    let h = dt / substeps as f64;
    let (mut q, mut dq) = ([0.0_f64; 7], [0.0_f64; 7]);
    let road_at = |k: usize, frac: f64| -> [f64; 4] {
        std::array::from_fn(|i| {
            let series = &response.road_m[i];
            let next = series.get(k + 1).copied().unwrap_or(0.0);
            series[k] + (next - series[k]) * frac
        })
    };
    let (mut worst_roll, mut worst_c) = (0.0_f64, 0.0_f64);
    let roll_scale = scale(&response.roll_deg);
    let c_scale = scale(&response.compression_m[0]);
    for k in 0..r.len() {
        worst_roll = worst_roll.max((q[2].to_degrees() - response.roll_deg[k]).abs() / roll_scale);
        let body =
            q[0] - vehicle.cg_to_front_axle_m() * q[1] + vehicle.front.track_width_m / 2.0 * q[2];
        worst_c = worst_c.max((q[3] - body - response.compression_m[0][k]).abs() / c_scale);
        for j in 0..substeps {
            let f0 = j as f64 / substeps as f64;
            let f1 = (j as f64 + 0.5) / substeps as f64;
            let f2 = (j as f64 + 1.0) / substeps as f64;
            let (u0, u1, u2) = (road_at(k, f0), road_at(k, f1), road_at(k, f2));
            let deriv = |q: &[f64; 7], dq: &[f64; 7], u: &[f64; 4]| {
                (*dq, accelerations(&vehicle, q, dq, u))
            };
            let add = |a: &[f64; 7], b: &[f64; 7], s: f64| -> [f64; 7] {
                std::array::from_fn(|i| a[i] + s * b[i])
            };
            let (k1q, k1v) = deriv(&q, &dq, &u0);
            let (k2q, k2v) = deriv(&add(&q, &k1q, h / 2.0), &add(&dq, &k1v, h / 2.0), &u1);
            let (k3q, k3v) = deriv(&add(&q, &k2q, h / 2.0), &add(&dq, &k2v, h / 2.0), &u1);
            let (k4q, k4v) = deriv(&add(&q, &k3q, h), &add(&dq, &k3v, h), &u2);
            for i in 0..7 {
                q[i] += h / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
                dq[i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
            }
        }
    }
    assert!(
        roll_scale > 0.05,
        "the crossing rolls the car: {roll_scale} deg"
    );
    assert!(
        worst_roll < 1e-6,
        "roll differs from RK4 by {worst_roll:e} of its peak"
    );
    assert!(
        worst_c < 1e-6,
        "compression differs from RK4 by {worst_c:e} of its peak"
    );
}

#[test]
fn a_bus_straddles_the_pr32_cushion_and_a_car_rides_its_side_ramps() {
    let (bump, lateral) = pr32_cushion();
    let mut bus = presets::vehicle("D").unwrap();
    bus.front.track_width_m = 2.1;
    bus.rear.track_width_m = 1.8;
    let mut full = FullScenario::new(Scenario::new(bus, bump.clone(), ProfileMode::Exact, 25.0));
    full.lateral = lateral;
    let response = simulate_full(&full).unwrap();
    // Base width 1.4 + 2·4·0.075 = 2.0 m: the front wheels (±1.05 m) miss it, the rear
    // wheels (±0.9 m) meet the side ramps 0.2 m out, at 75 − 200/4 = 25 mm.
    for corner in [Corner::FrontLeft, Corner::FrontRight] {
        assert_eq!(
            scale(&response.road_m[corner.index()]),
            1e-300,
            "{}",
            corner.name()
        );
    }
    for corner in [Corner::RearLeft, Corner::RearRight] {
        let top = scale(&response.road_m[corner.index()]);
        assert!((top - 0.025).abs() < 1e-12, "{}: {top}", corner.name());
    }
    // Centred, a symmetric crossing does not roll.
    assert!(scale(&response.roll_deg) < 1e-12);
    // A car (1.5 m track, wheels at ±0.75 m) rides the side ramps at 75 − 50/4 = 62.5 mm; off
    // centre by 0.3 m its left wheels climb onto the plateau and it rolls.
    let car = presets::vehicle("C").unwrap();
    let mut full = FullScenario::new(Scenario::new(car, bump, ProfileMode::Exact, 25.0));
    full.lateral = lateral;
    let centred = simulate_full(&full).unwrap();
    assert!((scale(&centred.road_m[0]) - 0.0625).abs() < 1e-12);
    full.offset_m = 0.3;
    let offset = simulate_full(&full).unwrap();
    assert_eq!(offset.wheel_lateral_m[0], 1.05);
    assert!((scale(&offset.road_m[1]) - 0.075).abs() < 1e-12);
    assert_eq!(scale(&offset.road_m[0]), 1e-300);
    assert!(scale(&offset.roll_deg) > 0.1);
    // Rolling towards the side that does not rise: the right wheels meet the cushion, so the
    // right side goes up first and the roll is negative.
    let first = offset
        .roll_deg
        .iter()
        .find(|r| r.abs() > 1e-3)
        .copied()
        .unwrap();
    assert!(first < 0.0, "{first}");
}

#[test]
fn mirror_offsets_give_mirror_rolls() {
    let (bump, lateral) = pr32_cushion();
    let car = presets::vehicle("A").unwrap();
    let mut full = FullScenario::new(Scenario::new(car, bump, ProfileMode::Exact, 30.0));
    full.lateral = lateral;
    full.offset_m = 0.4;
    let left = simulate_full(&full).unwrap();
    full.offset_m = -0.4;
    let right = simulate_full(&full).unwrap();
    let mirrored: Vec<f64> = right.roll_deg.iter().map(|r| -r).collect();
    assert!(rel_diff(&left.roll_deg, &mirrored) < 1e-9);
    assert!(rel_diff(&left.compression_m[0], &right.compression_m[1]) < 1e-9);
    assert!(rel_diff(&left.response.bounce_m, &right.response.bounce_m) < 1e-9);
}

#[test]
fn out_of_range_layouts_and_offsets_are_refused_by_name() {
    let (bump, _) = pr32_cushion();
    let mut full = FullScenario::new(scenario("C", bump, 30.0));
    full.offset_m = 11.0;
    let message = simulate_full(&full).unwrap_err().to_string();
    assert!(message.contains("offset"), "{message}");
    full.offset_m = f64::NAN;
    assert!(simulate_full(&full).is_err());
    full.offset_m = 0.0;
    full.lateral = Lateral::Cushion {
        plateau_width_m: 1.4,
        side_ramp_ratio: 0.2,
    };
    let message = simulate_full(&full).unwrap_err().to_string();
    assert!(message.contains("side ramp"), "{message}");
}

#[test]
fn a_one_sided_module_lifts_the_left_wheels_only_and_the_unilateral_tyre_lands_them() {
    // The paper's 90 × 10 cm module under the left wheels only, at 50 km/h: the half-car
    // over the full-width module lifts both wheels of each axle off the road.
    let bump = Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    let mut full = FullScenario::new(scenario("D", bump, 50.0));
    full.lateral = Lateral::OneSided { side: Side::Left };
    let linear = simulate_full(&full).unwrap();
    let linear_a = assess_full(&full.scenario.vehicle, &linear);
    let airborne = |a: &bumpsim::FullAssessment, c: Corner| !a.safety.wheel(c).airborne.is_empty();
    assert!(airborne(&linear_a, Corner::FrontLeft) && airborne(&linear_a, Corner::RearLeft));
    assert!(!airborne(&linear_a, Corner::FrontRight));
    full.scenario.tyre_contact = TyreContact::Unilateral;
    let flying = simulate_full(&full).unwrap();
    let flying_a = assess_full(&full.scenario.vehicle, &flying);
    assert!(airborne(&flying_a, Corner::FrontLeft));
    for corner in Corner::ALL {
        let loads = &flying_a.tyre_load_n[corner.index()];
        assert!(loads.iter().all(|&f| f >= 0.0), "{}", corner.name());
    }
    // Every lift-off is followed by a landing, wheel by wheel, and the load is zero in flight.
    for corner in [Corner::FrontLeft, Corner::RearLeft] {
        let events: Vec<_> = flying
            .contact_events
            .iter()
            .filter(|e| e.wheel == corner)
            .collect();
        assert!(
            events.len() >= 2 && events.len() % 2 == 0,
            "{}: {events:?}",
            corner.name()
        );
        let flight = &flying_a.safety.wheel(corner).airborne[0];
        let dt = flying.response.time_step_s;
        let inside = ((flight.start_s + flight.end_s) / 2.0 / dt) as usize;
        assert_eq!(flying_a.tyre_load_n[corner.index()][inside], 0.0);
    }
    // Where no wheel leaves the road, the unilateral tyre is the linear one.
    let mut gentle = FullScenario::new(scenario("C", Bump::PAPER_EXAMPLE, 30.0));
    gentle.lateral = Lateral::OneSided { side: Side::Right };
    let linear = simulate_full(&gentle).unwrap();
    gentle.scenario.tyre_contact = TyreContact::Unilateral;
    let unilateral = simulate_full(&gentle).unwrap();
    assert!(unilateral.contact_events.is_empty());
    assert!(rel_diff(&unilateral.roll_deg, &linear.roll_deg) < 1e-9);
    assert!(rel_diff(&unilateral.compression_m[1], &linear.compression_m[1]) < 1e-9);
}

/// An occupant point's vertical acceleration is `z̈ − x·θ̈ + y·φ̈` (x forward, y left, θ
/// nose-down, φ left side up): checked against the second differences of the bounce, pitch and
/// roll series, and at the centre of gravity it is the CG's acceleration exactly.
#[test]
fn occupant_points_feel_bounce_pitch_and_roll_with_the_stated_signs() {
    let (bump, lateral) = pr32_cushion();
    let mut vehicle = presets::vehicle("C").unwrap();
    vehicle.occupants = vec![
        bumpsim::Occupant {
            name: "centre".into(),
            ..Default::default()
        },
        bumpsim::Occupant {
            name: "front left".into(),
            x_m: 0.8,
            y_m: 0.4,
            z_m: 0.3,
            ..Default::default()
        },
        bumpsim::Occupant {
            name: "rear right".into(),
            x_m: -0.9,
            y_m: -0.45,
            z_m: 0.3,
            ..Default::default()
        },
    ];
    let mut full = FullScenario::new(Scenario::new(
        vehicle.clone(),
        bump,
        ProfileMode::Exact,
        25.0,
    ));
    full.lateral = lateral;
    full.offset_m = 0.3;
    let response = simulate_full(&full).unwrap();
    let a = assess_full(&vehicle, &response);
    assert_eq!(a.occupants.len(), 3);
    assert_eq!(
        a.occupants[0].acceleration_mps2,
        response.response.vertical_acceleration_mps2
    );
    let r = &response.response;
    let dt = r.time_step_s;
    let second =
        |series: &[f64], k: usize| (series[k + 1] - 2.0 * series[k] + series[k - 1]) / (dt * dt);
    let pitch: Vec<f64> = r.pitch_deg.iter().map(|d| d.to_radians()).collect();
    let roll: Vec<f64> = response.roll_deg.iter().map(|d| d.to_radians()).collect();
    for ride in &a.occupants[1..] {
        let o = &ride.occupant;
        let point: Vec<f64> = (0..r.len())
            .map(|k| r.bounce_m[k] - o.x_m * pitch[k] + o.y_m * roll[k])
            .collect();
        let s = scale(&ride.acceleration_mps2);
        let worst = (1..r.len() - 1)
            .map(|k| (second(&point, k) - ride.acceleration_mps2[k]).abs() / s)
            .fold(0.0, f64::max);
        assert!(worst < 1e-3, "{}: {worst:e}", o.name);
    }
    let most = a
        .occupants
        .iter()
        .map(|o| o.comfort.mtvv.value)
        .fold(0.0, f64::max);
    assert_eq!(a.worst_occupant().unwrap().comfort.mtvv.value, most);
    // A point outside its bound is refused by name.
    let mut bad = vehicle.clone();
    bad.occupants[1].y_m = 2.5;
    let message = bad.validate().unwrap_err().to_string();
    assert!(message.contains("occupant.y_m"), "{message}");
}

mod cli {
    use crate::common::{bumpsim, json_of as json};

    #[test]
    fn a_bus_and_a_car_cross_the_pr32_cushion_centred() {
        let base = [
            "run",
            "--model",
            "full",
            "--bump",
            "pr32-bus-cushion",
            "--speed",
            "25",
            "--format",
            "json",
        ];
        let bus = json(&[&base[..], &["--vehicle", "city-bus"]].concat());
        assert_eq!(bus["model"], "full");
        assert_eq!(bus["lateral"]["width"], "cushion");
        let wheels = bus["wheels"].as_array().unwrap();
        assert_eq!(wheels.len(), 4);
        // The bus's front wheels (track 2.10 m) straddle the 2.0 m base; the rear pairs
        // (1.80 m) meet the side ramps 0.2 m out, at 25 mm.
        assert_eq!(wheels[0]["wheel"], "front-left");
        assert_eq!(wheels[0]["max_road_m"], 0.0);
        assert_eq!(wheels[1]["max_road_m"], 0.0);
        assert!((wheels[2]["max_road_m"].as_f64().unwrap() - 0.025).abs() < 1e-12);
        let car = json(&[&base[..], &["--vehicle", "C"]].concat());
        let car_wheels = car["wheels"].as_array().unwrap();
        assert!((car_wheels[0]["max_road_m"].as_f64().unwrap() - 0.0625).abs() < 1e-12);
        // The car feels the cushion more than the bus.
        let a = |v: &serde_json::Value| v["peaks"]["vertical_acceleration_mps2"].as_f64().unwrap();
        assert!(a(&car) > a(&bus), "{} vs {}", a(&car), a(&bus));
        for w in car_wheels {
            assert!(w["min_load"]["value"].as_f64().unwrap().is_finite());
            assert!(w["airborne"].is_array());
        }
    }

    #[test]
    fn a_bus_a_fire_engine_and_a_car_compared_over_one_cushion() {
        let runs = json(&[
            "compare",
            "--model",
            "full",
            "--vehicles",
            "city-bus,fire-engine,C",
            "--bump",
            "pr32-bus-cushion",
            "--speed",
            "25",
            "--format",
            "json",
        ]);
        let runs = runs.as_array().unwrap();
        assert_eq!(runs.len(), 3);
        let front_road = |run: &serde_json::Value| run["wheels"][0]["max_road_m"].as_f64().unwrap();
        // The heavy vehicles' front tracks straddle the cushion; the car's wheels ride it.
        assert_eq!(front_road(&runs[0]), 0.0);
        assert_eq!(front_road(&runs[1]), 0.0);
        assert!(front_road(&runs[2]) > 0.06);
        let out = bumpsim()
            .args([
                "compare",
                "--model",
                "full",
                "--vehicles",
                "city-bus,C",
                "--bump",
                "pr32-bus-cushion",
                "--speed",
                "25",
            ])
            .output()
            .unwrap();
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains("–/–/25/25"), "{text}");
        assert!(text.contains("62/62/65/65"), "{text}");
    }

    #[test]
    fn the_full_vehicle_csv_adds_roll_and_per_wheel_columns() {
        let out = bumpsim()
            .args([
                "run",
                "--model",
                "full",
                "--vehicle",
                "A",
                "--bump",
                "berlin-cushion",
                "--offset",
                "0.4",
                "--format",
                "csv",
            ])
            .output()
            .unwrap();
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        let header = text.lines().next().unwrap();
        assert!(header.starts_with("t_s,vertical_acceleration_mps2,pitch_deg,front_compression_m"));
        for column in [
            "roll_deg",
            "roll_rate_deg_per_s",
            "compression_m_fl",
            "road_m_rr",
            "tyre_load_n_rl",
        ] {
            assert!(header.split(',').any(|c| c == column), "{column}");
        }
        let columns = header.split(',').count();
        assert!(
            text.lines()
                .skip(1)
                .all(|l| l.split(',').count() == columns)
        );
    }

    #[test]
    fn the_half_car_refuses_what_only_the_full_vehicle_can_do() {
        for (args, expected) in [
            (vec!["run", "--bump", "pr32-bus-cushion"], "--model full"),
            (vec!["run", "--offset", "0.3"], "--model full"),
            (vec!["run", "--one-sided", "left"], "--model full"),
            (vec!["run", "--model", "full", "--offset", "12"], "offset"),
            (
                vec![
                    "run",
                    "--model",
                    "full",
                    "--shape",
                    "flat-top",
                    "--cushion-width",
                    "1.4",
                    "--side-ramp",
                    "2:4",
                ],
                "side ramp",
            ),
            (
                vec!["run", "--model", "full", "--side-ramp", "1:4"],
                "--cushion-width",
            ),
            (
                vec![
                    "run",
                    "--model",
                    "full",
                    "--cushion-width",
                    "1.4",
                    "--one-sided",
                    "left",
                ],
                "not both",
            ),
        ] {
            let out = bumpsim().args(&args).output().unwrap();
            assert_eq!(out.status.code(), Some(2), "{args:?}");
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert!(stderr.contains(expected), "{args:?}: {stderr}");
            assert!(!stderr.contains("panicked"));
        }
    }

    #[test]
    fn a_full_width_run_of_the_full_vehicle_gives_the_half_cars_peaks() {
        let half = json(&["run", "--vehicle", "D", "--format", "json"]);
        let full = json(&[
            "run",
            "--model",
            "full",
            "--vehicle",
            "D",
            "--format",
            "json",
        ]);
        for key in [
            "vertical_acceleration_mps2",
            "pitch_deg",
            "front_compression_m",
            "rear_compression_m",
        ] {
            let (h, f) = (
                half["peaks"][key].as_f64().unwrap(),
                full["peaks"][key].as_f64().unwrap(),
            );
            assert!((h - f).abs() <= 1e-9 * h.abs(), "{key}: {h} vs {f}");
        }
        assert!(full["roll"]["max_abs_deg"].as_f64().unwrap() < 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------
// The non-linear suspension on every wheel.

use bumpsim::model::suspension::SuspensionModel;

/// Every series the full vehicle tracks, with its name.
fn full_series(r: &bumpsim::FullResponse) -> Vec<(&'static str, &[f64])> {
    let mut out: Vec<(&'static str, &[f64])> = vec![
        ("acceleration", &r.response.vertical_acceleration_mps2),
        ("pitch", &r.response.pitch_deg),
        ("bounce", &r.response.bounce_m),
        ("roll", &r.roll_deg),
        ("roll rate", &r.roll_rate_deg_per_s),
    ];
    for (name, c) in ["c FL", "c FR", "c RL", "c RR"]
        .iter()
        .zip(&r.compression_m)
    {
        out.push((name, c));
    }
    out
}

/// With every element linear (no `[suspension]` section: the axle's rates, the damper's one
/// coefficient both ways) and no stop reached, the non-linear full vehicle is the linear one.
#[test]
fn the_nonlinear_full_vehicle_with_linear_elements_and_no_stop_is_the_linear_one() {
    let (cushion, lateral) = pr32_cushion();
    let mut cases = Vec::new();
    cases.push(FullScenario::new(scenario("C", Bump::PAPER_EXAMPLE, 50.0)));
    let mut off_centre = FullScenario::new(scenario("C", cushion.clone(), 25.0));
    off_centre
        .scenario
        .vehicle
        .front
        .anti_roll_stiffness_nm_per_rad = 12_000.0;
    off_centre
        .scenario
        .vehicle
        .rear
        .anti_roll_stiffness_nm_per_rad = 4_000.0;
    off_centre.lateral = lateral;
    off_centre.offset_m = 0.35;
    cases.push(off_centre);
    let mut one_sided = FullScenario::new(scenario("delivery-van", Bump::PAPER_EXAMPLE, 30.0));
    one_sided.lateral = Lateral::OneSided { side: Side::Left };
    cases.push(one_sided);
    let mut bus = FullScenario::new(scenario("city-bus", cushion, 20.0));
    bus.lateral = lateral;
    cases.push(bus);
    for mut linear in cases {
        // No `[suspension]` section: every element is the axle's linear one (the presets'
        // sections have asymmetric dampers), with the default stops past the travels.
        linear.scenario.vehicle.suspension = None;
        let mut nonlinear = linear.clone();
        nonlinear
            .scenario
            .vehicle
            .prefer_suspension(SuspensionModel::Nonlinear);
        nonlinear.scenario.suspension = SuspensionModel::Nonlinear;
        let a = simulate_full(&linear).unwrap();
        let b = simulate_full(&nonlinear).unwrap();
        let what = format!("{} {:?}", linear.scenario.vehicle.name, linear.lateral);
        let forces = b
            .forces
            .as_ref()
            .expect("the non-linear run records forces");
        for w in &forces.wheels {
            assert_eq!(w.bump_stop.peak_force.value, 0.0, "{what}: no stop reached");
            assert_eq!(w.rebound_stop.peak_force.value, 0.0, "{what}");
        }
        let mut worst = 0.0_f64;
        let pitch = &a.response.pitch_deg;
        let dt = a.response.time_step_s;
        let pitch_rate = pitch
            .windows(2)
            .fold(0.0_f64, |m, w| m.max((w[1] - w[0]).abs() / dt));
        for ((label, x), (_, y)) in full_series(&b).into_iter().zip(full_series(&a)) {
            if y.iter().all(|&v| v == 0.0) {
                // Left and right alike: the linear run does not compute the roll at all (it is
                // exactly 0); the non-linear one's is rounding, held against the pitch's.
                let bound = if label == "roll" {
                    scale(pitch)
                } else {
                    pitch_rate
                };
                assert!(scale(x) < 1e-12 * bound, "{what}: {label} {:e}", scale(x));
                continue;
            }
            let d = rel_diff(x, y);
            worst = worst.max(d);
            assert!(d < 1e-9, "{what}: {label} differs by {d:e} of its peak");
        }
        if !a.pitch_acceleration_rad_per_s2.is_empty() {
            let pitch_peak = scale(&a.pitch_acceleration_rad_per_s2);
            for (x, y) in [
                (
                    &b.pitch_acceleration_rad_per_s2,
                    &a.pitch_acceleration_rad_per_s2,
                ),
                (
                    &b.roll_acceleration_rad_per_s2,
                    &a.roll_acceleration_rad_per_s2,
                ),
            ] {
                if y.iter().all(|&v| v == 0.0) {
                    assert!(scale(x) < 1e-12 * pitch_peak, "{what}: roll acceleration");
                } else {
                    assert!(rel_diff(x, y) < 1e-9, "{what}: pitch/roll acceleration");
                }
            }
        }
        let (la, lb) = (
            assess_full(&linear.scenario.vehicle, &a),
            assess_full(&nonlinear.scenario.vehicle, &b),
        );
        for corner in Corner::ALL {
            let i = corner.index();
            let d = rel_diff(&lb.tyre_load_n[i], &la.tyre_load_n[i]);
            assert!(d < 1e-9, "{what}: {} tyre load {d:e}", corner.name());
        }
        eprintln!(
            "{what}: largest difference {worst:e} of a peak, {} steps",
            forces.steps
        );
    }
}

fn with_stops(mut s: Scenario) -> Scenario {
    s.vehicle.suspension = Some(common::nonlinear_section());
    s.suspension = SuspensionModel::Nonlinear;
    s
}

#[test]
fn equal_wheels_with_the_nonlinear_suspension_reproduce_the_nonlinear_half_car() {
    let module = Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    for (kmh, contact) in [(30.0, TyreContact::Linear), (50.0, TyreContact::Unilateral)] {
        let mut s = with_stops(scenario("D", module.clone(), kmh));
        s.tyre_contact = contact;
        // A bar changes nothing while left and right move alike.
        s.vehicle.front.anti_roll_stiffness_nm_per_rad = 15_000.0;
        let half = simulate(&s).unwrap();
        let full = simulate_full(&FullScenario::new(s.clone())).unwrap();
        let what = format!("{kmh} km/h {contact:?}");
        let hf = half.forces.as_ref().unwrap();
        let ff = full.forces.as_ref().unwrap();
        assert!(
            hf.front.bump_stop.peak_force.value > 1000.0,
            "{what}: struck"
        );
        let r = &full.response;
        let mut checks: Vec<(&str, Vec<f64>, &[f64])> = vec![
            ("bounce", r.bounce_m.clone(), &half.bounce_m),
            ("pitch", r.pitch_deg.clone(), &half.pitch_deg),
            (
                "acceleration",
                r.vertical_acceleration_mps2.clone(),
                &half.vertical_acceleration_mps2,
            ),
        ];
        for (i, axle) in [
            (0, &half.front_compression_m),
            (1, &half.front_compression_m),
        ] {
            checks.push(("front compression", full.compression_m[i].clone(), axle));
        }
        for (i, axle) in [(2, &half.rear_compression_m), (3, &half.rear_compression_m)] {
            checks.push(("rear compression", full.compression_m[i].clone(), axle));
        }
        for (corner, axle) in [
            (Corner::FrontLeft, &hf.front),
            (Corner::FrontRight, &hf.front),
            (Corner::RearLeft, &hf.rear),
            (Corner::RearRight, &hf.rear),
        ] {
            let w = ff.wheel(corner);
            let doubled = |v: &[f64]| v.iter().map(|f| 2.0 * f).collect::<Vec<f64>>();
            checks.push(("stop force", doubled(&w.stop_force_n), &axle.stop_force_n));
            checks.push((
                "damper force",
                doubled(&w.damper_force_n),
                &axle.damper_force_n,
            ));
            checks.push(("tyre load", doubled(&w.tyre_load_n), &axle.tyre_load_n));
            // The records: each wheel carries half the axle's force and energy, the same
            // contact time.
            for (a, b) in [
                (&w.bump_stop, &axle.bump_stop),
                (&w.rebound_stop, &axle.rebound_stop),
            ] {
                // A record's peak is the largest force at the samples and at the integrator's
                // steps between them, which differ between the two models (their error norms
                // run over different states): it agrees to the force's change over a step;
                // the sampled forces themselves are held to 1e-6 below.
                let scale = b.peak_force.value.max(1.0);
                assert!(
                    (2.0 * a.peak_force.value - b.peak_force.value).abs() <= 2e-3 * scale,
                    "{what}: {} peak stop force {} vs {}",
                    corner.name(),
                    a.peak_force.value,
                    b.peak_force.value
                );
                assert!((a.contact_s - b.contact_s).abs() <= 1e-6, "{what}: contact");
                assert_eq!(a.contacts.len(), b.contacts.len(), "{what}: contacts");
                let e = b.energy_absorbed_j.abs().max(1e-3);
                assert!(
                    (2.0 * a.energy_absorbed_j - b.energy_absorbed_j).abs() <= 1e-6 * e,
                    "{what}: stop energy"
                );
                assert!(
                    (2.0 * a.strike_force_n - b.strike_force_n).abs() <= 1e-12 * b.strike_force_n
                );
            }
            assert!(
                (2.0 * w.damper.peak_force_n() - axle.damper.peak_force_n()).abs()
                    <= 1e-6 * axle.damper.peak_force_n()
            );
        }
        let mut worst = 0.0_f64;
        for (label, a, b) in &checks {
            let d = rel_diff(a, b);
            worst = worst.max(d);
            assert!(d < 1e-6, "{what}: {label} differs by {d:e} of its peak");
        }
        eprintln!(
            "{what}: largest difference {worst:e} of a peak; steps full {} half {}",
            ff.steps, hf.steps
        );
        assert!(scale(&full.roll_deg) < 1e-9, "{what}: roll");
        // The verdict: the same stops struck, by force, on both wheels of an axle.
        let ha = assess(&s.vehicle, &half);
        let fa = assess_full(&s.vehicle, &full);
        assert_eq!(fa.safety.any_stop_hit(), ha.safety.any_stop_hit(), "{what}");
        for corner in Corner::ALL {
            let axle = match corner.axle() {
                bumpsim::model::vehicle::AxleSide::Front => &ha.safety.front,
                bumpsim::model::vehicle::AxleSide::Rear => &ha.safety.rear,
            };
            let w = fa.safety.wheel(corner);
            assert_eq!(w.bump_stop.hit(), axle.bump_stop.hit(), "{what}");
            assert_eq!(w.rebound_stop.hit(), axle.rebound_stop.hit(), "{what}");
        }
    }
}

/// The non-linear full vehicle written out independently from the forces (each wheel half of
/// [`common::nonlinear_section`]'s axle forces, the bars linear), for a fine-step RK4.
fn nonlinear_accelerations(
    v: &Vehicle,
    unilateral: bool,
    q: &[f64; 7],
    dq: &[f64; 7],
    road: &[f64; 4],
) -> [f64; 7] {
    let lf = v.cg_to_front_axle_m();
    let lr = v.cg_to_rear_axle_m();
    let axles = [&v.front, &v.front, &v.rear, &v.rear];
    let xs = [lf, lf, -lr, -lr];
    let ys = [
        v.front.track_width_m / 2.0,
        -v.front.track_width_m / 2.0,
        v.rear.track_width_m / 2.0,
        -v.rear.track_width_m / 2.0,
    ];
    let loads = bumpsim::StaticLoads::of(v);
    let f0 = [
        loads.front_n / 2.0,
        loads.front_n / 2.0,
        loads.rear_n / 2.0,
        loads.rear_n / 2.0,
    ];
    let damper = |u: f64| {
        let (low, high, knee) = if u >= 0.0 {
            (600.0, 250.0, 0.15)
        } else {
            (1800.0, 750.0, 0.15)
        };
        let a = u.abs();
        u.signum()
            * if a <= knee {
                low * a
            } else {
                low * knee + high * (a - knee)
            }
    };
    let stop = |delta: f64, rate: f64, k: f64, n: f64, alpha: f64| {
        if delta <= 0.0 {
            0.0
        } else {
            (k * 0.01 * (delta / 0.01).powf(n) * (1.0 + alpha * rate)).max(0.0)
        }
    };
    let mut body = [0.0; 3];
    let mut wheel = [0.0; 4];
    let mut compression = [0.0; 4];
    for i in 0..4 {
        let a = axles[i];
        let point = q[0] - xs[i] * q[1] + ys[i] * q[2];
        let point_rate = dq[0] - xs[i] * dq[1] + ys[i] * dq[2];
        let s = q[3 + i] - point;
        let sv = dq[3 + i] - point_rate;
        compression[i] = s;
        let push = a.suspension_stiffness_n_per_m / 2.0 * s
            + damper(sv)
            + stop(s - a.bump_travel_m, sv, 150_000.0, 2.5, 0.8)
            - stop(-s - a.rebound_travel_m, -sv, 250_000.0, 1.0, 0.0);
        let mut tyre = a.tyre_stiffness_n_per_m / 2.0 * (road[i] - q[3 + i]);
        if unilateral && f0[i] + tyre < 0.0 {
            tyre = -f0[i];
        }
        body[0] += push;
        body[1] -= xs[i] * push;
        body[2] += ys[i] * push;
        wheel[i] = tyre - push;
    }
    for (l, r, axle) in [(0, 1, &v.front), (2, 3, &v.rear)] {
        let t = axle.track_width_m;
        let moment = axle.anti_roll_stiffness_nm_per_rad * (compression[l] - compression[r]) / t;
        body[2] += moment;
        wheel[l] -= moment / t;
        wheel[r] += moment / t;
    }
    [
        body[0] / v.sprung_mass_kg,
        body[1] / v.pitch_inertia_kgm2,
        body[2] / v.roll_inertia_kgm2,
        wheel[0] / (v.front.unsprung_mass_kg / 2.0),
        wheel[1] / (v.front.unsprung_mass_kg / 2.0),
        wheel[2] / (v.rear.unsprung_mass_kg / 2.0),
        wheel[3] / (v.rear.unsprung_mass_kg / 2.0),
    ]
}

/// Classical RK4 with `substeps` steps per sample over the sampled road (read linearly between
/// samples): the four compressions, the roll (deg) and the bounce at the sample times.
fn nonlinear_reference(
    full: &FullScenario,
    r: &bumpsim::FullResponse,
    substeps: usize,
) -> [Vec<f64>; 6] {
    let v = &full.scenario.vehicle;
    let unilateral = full.scenario.tyre_contact == TyreContact::Unilateral;
    let lf = v.cg_to_front_axle_m();
    let lr = v.cg_to_rear_axle_m();
    let xs = [lf, lf, -lr, -lr];
    let ys = [
        v.front.track_width_m / 2.0,
        -v.front.track_width_m / 2.0,
        v.rear.track_width_m / 2.0,
        -v.rear.track_width_m / 2.0,
    ];
    let t = &r.response.t_s;
    let n = t.len();
    let (mut q, mut dq) = ([0.0_f64; 7], [0.0_f64; 7]);
    let mut out: [Vec<f64>; 6] = Default::default();
    for k in 0..n {
        for i in 0..4 {
            out[i].push(q[3 + i] - (q[0] - xs[i] * q[1] + ys[i] * q[2]));
        }
        out[4].push(q[2].to_degrees());
        out[5].push(q[0]);
        if k + 1 == n {
            break;
        }
        let dt = t[k + 1] - t[k];
        let h = dt / substeps as f64;
        let road = |tau: f64| -> [f64; 4] {
            let w = tau / dt;
            std::array::from_fn(|i| r.road_m[i][k] * (1.0 - w) + r.road_m[i][k + 1] * w)
        };
        let add = |a: &[f64; 7], b: &[f64; 7], s: f64| -> [f64; 7] {
            std::array::from_fn(|i| a[i] + s * b[i])
        };
        for j in 0..substeps {
            let tau = j as f64 * h;
            let f = |q: &[f64; 7], dq: &[f64; 7], tt: f64| {
                (
                    *dq,
                    nonlinear_accelerations(v, unilateral, q, dq, &road(tt)),
                )
            };
            let (k1q, k1v) = f(&q, &dq, tau);
            let (k2q, k2v) = f(
                &add(&q, &k1q, h / 2.0),
                &add(&dq, &k1v, h / 2.0),
                tau + h / 2.0,
            );
            let (k3q, k3v) = f(
                &add(&q, &k2q, h / 2.0),
                &add(&dq, &k2v, h / 2.0),
                tau + h / 2.0,
            );
            let (k4q, k4v) = f(&add(&q, &k3q, h), &add(&dq, &k3v, h), tau + h);
            for i in 0..7 {
                q[i] += h / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
                dq[i] += h / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
            }
        }
    }
    out
}

/// The paper's 10 × 90 cm module under the left wheels only: the left stops are struck, the
/// body rolls, and every wheel's compression, the roll and the bounce agree with an
/// independent fine-step RK4 to 1e-6 of their peaks.
#[test]
fn one_sided_stop_strikes_agree_with_an_independent_fine_step_rk4() {
    let module = Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    for (kmh, contact) in [(30.0, TyreContact::Linear), (50.0, TyreContact::Unilateral)] {
        let mut full = FullScenario::new(with_stops(scenario("D", module.clone(), kmh)));
        full.scenario.tyre_contact = contact;
        full.scenario.vehicle.front.anti_roll_stiffness_nm_per_rad = 20_000.0;
        full.scenario.vehicle.rear.anti_roll_stiffness_nm_per_rad = 8_000.0;
        full.lateral = Lateral::OneSided { side: Side::Left };
        let r = simulate_full(&full).unwrap();
        let forces = r.forces.as_ref().unwrap();
        let what = format!("{kmh} km/h {contact:?}");
        assert!(
            forces.wheel(Corner::FrontLeft).bump_stop.peak_force.value > 1000.0,
            "{what}: the front-left stop is struck"
        );
        assert!(scale(&r.roll_deg) > 0.5, "{what}: the body rolls");
        let reference = nonlinear_reference(&full, &r, 64);
        let mine: [&[f64]; 6] = [
            &r.compression_m[0],
            &r.compression_m[1],
            &r.compression_m[2],
            &r.compression_m[3],
            &r.roll_deg,
            &r.response.bounce_m,
        ];
        for (label, (a, b)) in ["c FL", "c FR", "c RL", "c RR", "roll", "bounce"]
            .iter()
            .zip(mine.iter().zip(&reference))
        {
            let d = rel_diff(a, b);
            eprintln!("{what} {label}: {d:e} of the peak, {} steps", forces.steps);
            assert!(
                d < 1e-6,
                "{what}: {label} differs from RK4 by {d:e} of its peak"
            );
        }
    }
}

/// The full vehicle's region steps are kept per thread by content: a run that finds them in
/// the cache is the run that computes them, bit for bit, and a second vehicle with other
/// rates is not handed the first one's steps.
#[test]
fn the_cached_region_steps_change_no_bit_of_a_run() {
    use bumpsim::model::fullcar::nonlinear::clear_region_cache;
    let module = Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    let mut full = FullScenario::new(with_stops(scenario("D", module.clone(), 30.0)));
    full.lateral = Lateral::OneSided { side: Side::Left };
    let mut other = FullScenario::new(with_stops(scenario("C", module, 30.0)));
    other.lateral = Lateral::OneSided { side: Side::Left };
    clear_region_cache();
    let cold = simulate_full(&full).unwrap();
    let cold_other = simulate_full(&other).unwrap();
    let warm = simulate_full(&full).unwrap();
    let warm_other = simulate_full(&other).unwrap();
    clear_region_cache();
    let other_alone = simulate_full(&other).unwrap();
    for (a, b) in [
        (&cold, &warm),
        (&cold_other, &warm_other),
        (&other_alone, &warm_other),
    ] {
        assert_eq!(a, b);
    }
    assert_ne!(cold.compression_m, cold_other.compression_m);
    assert!(
        cold.forces.as_ref().unwrap().steps > 1000,
        "the run steps sample by sample"
    );
}

/// Each wheel reports its stops' force, contact time and energy, and the verdict counts a
/// strike by force, wheel by wheel: the one-sided module strikes the left stops only, and a
/// stop touched below its strike force is no strike although the travel is passed.
#[test]
fn each_wheel_reports_its_stops_and_the_verdict_counts_strikes_by_force() {
    use bumpsim::model::studies::full::FullVerdict;
    let module = Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    let mut full = FullScenario::new(with_stops(scenario("D", module, 30.0)));
    full.lateral = Lateral::OneSided { side: Side::Left };
    let r = simulate_full(&full).unwrap();
    let a = assess_full(&full.scenario.vehicle, &r);
    a.check_finite().unwrap();
    let forces = r.forces.as_ref().unwrap();
    let fl = forces.wheel(Corner::FrontLeft);
    let fr = forces.wheel(Corner::FrontRight);
    assert!(fl.bump_stop.struck(), "{:?}", fl.bump_stop.peak_force);
    assert!(fl.bump_stop.contact_s > 0.0 && !fl.bump_stop.contacts.is_empty());
    assert!(fl.bump_stop.energy_absorbed_j > 0.0);
    // Hunt–Crossley damping dissipates part of what the stop took in, never more.
    assert!(fl.bump_stop.energy_dissipated_j > 0.0);
    assert!(fl.bump_stop.energy_dissipated_j < fl.bump_stop.energy_absorbed_j);
    assert!(fl.damper.peak_force_n() > 0.0 && fl.damper.energy_dissipated_j > 0.0);
    assert_eq!(
        fr.bump_stop.peak_force.value, 0.0,
        "the right wheel rides flat"
    );
    // The contact time is the stretches' sum, each inside the run.
    let sum: f64 = fl
        .bump_stop
        .contacts
        .iter()
        .map(|s| s.end_s - s.start_s)
        .sum();
    assert!((sum - fl.bump_stop.contact_s).abs() < 1e-12);
    let w = a.safety.wheel(Corner::FrontLeft);
    assert!(w.bump_stop.stop.is_some() && w.bump_stop.hit());
    assert!(!a.safety.wheel(Corner::FrontRight).bump_stop.hit());
    let verdict = FullVerdict::of(&r, &a);
    assert!(verdict.wheel(Corner::FrontLeft).stop_struck());
    assert!(!verdict.wheel(Corner::FrontRight).stop_struck());
    assert!(verdict.struck_wheels().contains(&Corner::FrontLeft));
    assert!(!verdict.struck_wheels().contains(&Corner::FrontRight));
    assert_eq!(
        verdict.wheel(Corner::FrontLeft).stop_force_n,
        Some(
            fl.bump_stop
                .peak_force
                .value
                .max(fl.rebound_stop.peak_force.value)
        )
    );
    let warnings: Vec<String> = a.safety.warnings().iter().map(|w| w.to_string()).collect();
    assert!(
        warnings
            .iter()
            .any(|w| w.starts_with("front-left bump stop struck") && w.contains("kN")),
        "{warnings:?}"
    );
    // A strike threshold above the peak: the stop is touched and the travel passed, but the
    // verdict counts no strike.
    let mut lenient = full.clone();
    let section = lenient.scenario.vehicle.suspension.as_mut().unwrap();
    for axle in [&mut section.front, &mut section.rear] {
        // A wheel takes half of the axle's value: twice the front-left peak.
        axle.strike_force_n = Some(4.0 * fl.bump_stop.peak_force.value);
    }
    let r2 = simulate_full(&lenient).unwrap();
    let a2 = assess_full(&lenient.scenario.vehicle, &r2);
    let v2 = FullVerdict::of(&r2, &a2);
    let fl2 = v2.wheel(Corner::FrontLeft);
    assert!(fl2.stop_excess_m > 0.0, "the travel is passed");
    assert!(
        !fl2.stop_struck(),
        "but the force stays below the threshold"
    );
    assert!(!a2.safety.any_stop_hit());
    // The design check reads each wheel's strike the same way.
    let mut criteria = bumpsim::model::studies::check::DesignCriteria::new(30.0);
    criteria.legal_speed_kmh = 30.0;
    criteria.speed_step_kmh = 10.0;
    criteria.validate().unwrap();
    let check = bumpsim::model::studies::full::check_full(
        &mut bumpsim::FullSimulator::new(),
        &full,
        &criteria,
        &|| {},
    )
    .unwrap();
    let front_left = check.stop_strike_from_kmh[Corner::FrontLeft.index()];
    assert!(front_left.is_some_and(|kmh| kmh <= 30.0), "{front_left:?}");
    assert_eq!(check.stop_strike_from_kmh[Corner::FrontRight.index()], None);
    assert!(!check.passes());
}
