//! The half-car simulator against independent truth: a second integrator, closed-form
//! frequencies, static equilibrium, conservation of energy and mirror symmetry.

use std::sync::Arc;

use bumpsim::model::halfcar::{INPUTS, STATES, State};
use bumpsim::model::scenario::{LEAD_IN_M, SETTLE_S};
use bumpsim::{
    Bump, CircularSegment, Discretization, HalfCar, ProfileMode, Scenario, Simulator, Vehicle,
    presets, simulate,
};
use nalgebra::{SMatrix, SVector};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn default_scenario(name: &str) -> Scenario {
    Scenario::new(
        presets::vehicle(name).unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    )
}

/// Classic fixed-step RK4 on ẋ = A x + B u(t), with u linear between the samples (the same
/// first-order-hold reading of the road as the exact discretization), `substeps` per sample.
fn rk4_outputs(
    vehicle: &Vehicle,
    dt: f64,
    substeps: usize,
    road_front: &[f64],
    road_rear: &[f64],
) -> [Vec<f64>; 4] {
    let halfcar = HalfCar::new(vehicle);
    let (a, b) = halfcar.state_space();
    let c = halfcar.output_matrix(&a);
    let f = |x: &State, u: &SVector<f64, INPUTS>| a * x + b * u;
    let h = dt / substeps as f64;
    let mut x = State::zeros();
    let mut out: [Vec<f64>; 4] = Default::default();
    for k in 0..road_front.len() {
        let y = c * x;
        for (series, value) in out.iter_mut().zip(y.iter()) {
            series.push(*value);
        }
        if k + 1 == road_front.len() {
            break;
        }
        let u0 = SVector::<f64, 2>::new(road_front[k], road_rear[k]);
        let u1 = SVector::<f64, 2>::new(road_front[k + 1], road_rear[k + 1]);
        let u_at = |tau: f64| u0 + (u1 - u0) * tau;
        for j in 0..substeps {
            let tau = j as f64 / substeps as f64;
            let dtau = 1.0 / substeps as f64;
            let k1 = f(&x, &u_at(tau));
            let k2 = f(&(x + k1 * (h / 2.0)), &u_at(tau + dtau / 2.0));
            let k3 = f(&(x + k2 * (h / 2.0)), &u_at(tau + dtau / 2.0));
            let k4 = f(&(x + k3 * h), &u_at(tau + dtau));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        }
    }
    out
}

fn abs_max(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m, v| m.max(v.abs()))
}

fn signed_max(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn rk4_at_a_small_step_agrees_with_the_exact_discretization() {
    for name in ["A", "C", "D", "E"] {
        for (bump, speed) in [
            (Bump::PAPER_EXAMPLE, 50.0),
            (
                Bump::Circular {
                    length_m: 0.9,
                    height_m: 0.1,
                },
                30.0,
            ),
        ] {
            let mut scenario = default_scenario(name);
            scenario.bump = bump;
            scenario.speed_mps = speed / 3.6;
            let r = simulate(&scenario).unwrap();
            let rk = rk4_outputs(
                &scenario.vehicle,
                r.time_step_s,
                10,
                &r.road_front_m,
                &r.road_rear_m,
            );
            let ours = [
                abs_max(&r.vertical_acceleration_mps2),
                abs_max(&r.pitch_deg),
                signed_max(&r.front_compression_m),
                signed_max(&r.rear_compression_m),
            ];
            let theirs = [
                abs_max(&rk[0]),
                abs_max(&rk[1]),
                signed_max(&rk[2]),
                signed_max(&rk[3]),
            ];
            for (i, (o, t)) in ours.iter().zip(&theirs).enumerate() {
                assert!(
                    rel(*o, *t) < 1e-6,
                    "{name} signal {i}: exact {o} vs RK4 {t}"
                );
            }
            assert_eq!(ours[0], r.peaks.vertical_acceleration.value);
            assert_eq!(ours[3], r.peaks.rear_compression.value);
            // Not only the peaks: the whole series agrees, sample by sample.
            for (series, reference) in [&r.vertical_acceleration_mps2, &r.front_compression_m]
                .into_iter()
                .zip([&rk[0], &rk[2]])
            {
                let scale = abs_max(reference);
                let worst = series
                    .iter()
                    .zip(reference)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                assert!(worst < 1e-6 * scale, "{name}: series differs by {worst}");
            }
        }
    }
}

#[test]
fn no_road_input_means_no_motion() {
    let vehicle = presets::vehicle("C").unwrap();
    let d = Discretization::new(&HalfCar::new(&vehicle), 1e-3).unwrap();
    let zeros = vec![0.0; 5000];
    for series in d.run(State::zeros(), &zeros, &zeros) {
        assert!(series.iter().all(|&v| v == 0.0));
    }
}

/// A road that rises smoothly to `hf` under the front wheel and `hr` under the rear one, then
/// stays there for long enough that every mode has died out.
fn lift(hf: f64, hr: f64, samples: usize) -> (Vec<f64>, Vec<f64>) {
    let ramp = |h: f64| -> Vec<f64> {
        (0..samples)
            .map(|k| {
                let s = (k as f64 / 500.0).min(1.0);
                h * (3.0 * s * s - 2.0 * s * s * s)
            })
            .collect()
    };
    (ramp(hf), ramp(hr))
}

#[test]
fn a_constant_road_lift_settles_to_the_static_solution() {
    for name in ["A", "C", "D", "E"] {
        let vehicle = presets::vehicle(name).unwrap();
        let halfcar = HalfCar::new(&vehicle);
        let d = Discretization::new(&halfcar, 1e-3).unwrap();
        let (hf, hr) = (0.05, 0.02);
        let (front, rear) = lift(hf, hr, 30_000);
        // Run the state itself to the end: the outputs alone cannot show z_uf and z_ur.
        let mut x = State::zeros();
        for k in 0..front.len() - 1 {
            let u0 = SVector::<f64, 2>::new(front[k], rear[k]);
            let u1 = SVector::<f64, 2>::new(front[k + 1], rear[k + 1]);
            x = d.phi * x + d.gamma0 * u0 + d.gamma1 * u1;
        }
        // Static equilibrium, independently: K q = F u, solved by LU.
        let u = SVector::<f64, 2>::new(hf, hr);
        let q_static = halfcar.stiffness.lu().solve(&(halfcar.input * u)).unwrap();
        // And by hand: with no spring deflected the body rests on the two lifted points.
        let (lf, lr, wb) = (
            vehicle.cg_to_front_axle_m(),
            vehicle.cg_to_rear_axle_m(),
            vehicle.wheelbase_m,
        );
        let zs = (lr * hf + lf * hr) / wb;
        let theta = (zs - hf) / lf; // front body point z_s − l_f θ = hf
        let by_hand = [zs, theta, hf, hr];
        for i in 0..4 {
            assert!(
                (x[i] - q_static[i]).abs() < 1e-12,
                "{name} q[{i}]: {} vs {}",
                x[i],
                q_static[i]
            );
            assert!(
                (q_static[i] - by_hand[i]).abs() < 1e-14,
                "{name} q[{i}] by hand"
            );
            assert!(x[4 + i].abs() < 1e-12, "{name} still moving");
        }
        let y = d.output * x;
        assert!(y[0].abs() < 1e-10 && y[2].abs() < 1e-12 && y[3].abs() < 1e-12);
        // Nose up when the front stands higher: θ is positive nose-down.
        assert!(y[1] < 0.0);
    }
}

/// Undamped quarter car (body mass m on spring k1 over wheel mass mu on tyre k2): the two
/// natural frequencies squared, roots of ω⁴ − ω²(k1/m + (k1 + k2)/mu) + k1·k2/(m·mu) = 0.
fn quarter_car_omega2(m: f64, mu: f64, k1: f64, k2: f64) -> [f64; 2] {
    let b = k1 / m + (k1 + k2) / mu;
    let c = k1 * k2 / (m * mu);
    let disc = (b * b - 4.0 * c).sqrt();
    [(b - disc) / 2.0, (b + disc) / 2.0]
}

fn sorted_frequencies(vehicle: &Vehicle) -> Vec<f64> {
    let (a, _) = HalfCar::new(vehicle).state_space();
    let mut omegas: Vec<f64> = a
        .complex_eigenvalues()
        .iter()
        .inspect(|l| {
            assert!(
                l.re.abs() < 1e-6 * l.im.abs().max(1.0),
                "undamped eigenvalue {l} has a real part"
            )
        })
        .filter(|l| l.im > 0.0)
        .map(|l| l.im)
        .collect();
    omegas.sort_by(f64::total_cmp);
    omegas
}

fn assert_frequencies(vehicle: &Vehicle, expected: &mut [f64]) {
    expected.sort_by(f64::total_cmp);
    let got = sorted_frequencies(vehicle);
    assert_eq!(got.len(), 4, "{got:?}");
    for (g, e) in got.iter().zip(expected.iter()) {
        assert!(
            rel(*g, *e) < 1e-9,
            "ω {g} vs hand-computed {e} ({got:?} vs {expected:?})"
        );
    }
}

#[test]
fn eigenvalues_match_hand_computed_bounce_pitch_and_wheel_hop_of_a_symmetric_car() {
    // Symmetric car (l_f = l_r = l, equal axles), undamped: bounce with in-phase wheel hop is a
    // quarter car of body mass m_s/2; pitch with anti-phase hop is a quarter car of body mass
    // J/(2 l²) acting at each axle.
    let mut v = presets::vehicle("C").unwrap();
    v.front_weight_fraction = 0.5;
    v.rear = v.front;
    v.front.damping_ns_per_m = 0.0;
    v.rear.damping_ns_per_m = 0.0;
    let l = v.wheelbase_m / 2.0;
    let (k1, k2, mu) = (
        v.front.suspension_stiffness_n_per_m,
        v.front.tyre_stiffness_n_per_m,
        v.front.unsprung_mass_kg,
    );
    let bounce = quarter_car_omega2(v.sprung_mass_kg / 2.0, mu, k1, k2);
    let pitch = quarter_car_omega2(v.pitch_inertia_kgm2 / (2.0 * l * l), mu, k1, k2);
    let mut expected: Vec<f64> = bounce.iter().chain(&pitch).map(|w2| w2.sqrt()).collect();
    assert_frequencies(&v, &mut expected);
    // For the C car: body bounce near 1.3 Hz, wheel hop near 9 Hz, as for any passenger car.
    let hz: Vec<f64> = expected.iter().map(|w| w / std::f64::consts::TAU).collect();
    assert!(
        hz[0] > 0.8 && hz[0] < 2.0 && hz[3] > 8.0 && hz[3] < 12.0,
        "{hz:?}"
    );
}

#[test]
fn eigenvalues_match_two_independent_quarter_cars_when_the_dynamic_index_is_one() {
    // With J = m_s·l_f·l_r the body acts as two point masses over the axles (m_s·l_r/L in
    // front, m_s·l_f/L at the rear) and the half car splits into two independent quarter cars.
    for name in ["A", "D", "E"] {
        let mut v = presets::vehicle(name).unwrap();
        v.front.damping_ns_per_m = 0.0;
        v.rear.damping_ns_per_m = 0.0;
        let (lf, lr, wb) = (v.cg_to_front_axle_m(), v.cg_to_rear_axle_m(), v.wheelbase_m);
        v.pitch_inertia_kgm2 = v.sprung_mass_kg * lf * lr;
        let front = quarter_car_omega2(
            v.sprung_mass_kg * lr / wb,
            v.front.unsprung_mass_kg,
            v.front.suspension_stiffness_n_per_m,
            v.front.tyre_stiffness_n_per_m,
        );
        let rear = quarter_car_omega2(
            v.sprung_mass_kg * lf / wb,
            v.rear.unsprung_mass_kg,
            v.rear.suspension_stiffness_n_per_m,
            v.rear.tyre_stiffness_n_per_m,
        );
        let mut expected: Vec<f64> = front.iter().chain(&rear).map(|w2| w2.sqrt()).collect();
        assert_frequencies(&v, &mut expected);
    }
}

#[test]
fn stiffness_and_damping_are_symmetric() {
    // Newton's third law between body and wheels: the printed rear-wheel signs of eq. 14 would
    // break this (see halfcar.rs).
    for v in presets::builtin_vehicles() {
        let h = HalfCar::new(&v);
        assert_eq!(h.stiffness, h.stiffness.transpose(), "{}", v.name);
        assert_eq!(h.damping, h.damping.transpose(), "{}", v.name);
    }
}

#[test]
fn an_undamped_car_conserves_energy() {
    let mut v = presets::vehicle("D").unwrap();
    v.front.damping_ns_per_m = 0.0;
    v.rear.damping_ns_per_m = 0.0;
    let h = HalfCar::new(&v);
    let d = Discretization::new(&h, 1e-3).unwrap();
    let energy = |x: &State| {
        let q = x.fixed_rows::<4>(0);
        let qd = x.fixed_rows::<4>(4);
        0.5 * (qd.transpose() * h.mass * qd)[0] + 0.5 * (q.transpose() * h.stiffness * q)[0]
    };
    let mut x = State::from_column_slice(&[0.01, 0.002, -0.005, 0.004, 0.1, -0.05, 0.3, 0.0]);
    let e0 = energy(&x);
    for _ in 0..20_000 {
        x = d.phi * x;
    }
    assert!(rel(energy(&x), e0) < 1e-9, "{} vs {e0}", energy(&x));
    // With damping the energy only goes down.
    let damped = Discretization::new(&HalfCar::new(&presets::vehicle("D").unwrap()), 1e-3).unwrap();
    let mut x = State::from_column_slice(&[0.01, 0.002, -0.005, 0.004, 0.1, -0.05, 0.3, 0.0]);
    let mut previous = energy(&x);
    for _ in 0..2000 {
        x = damped.phi * x;
        let e = energy(&x);
        assert!(e <= previous * (1.0 + 1e-12));
        previous = e;
    }
}

#[test]
fn peaks_converge_as_the_time_step_halves() {
    // The exact discretization leaves only the sampling of the road and of the peak, both
    // second order in the step: the error must fall like dt² towards a 1/128 ms reference.
    for name in ["C", "D"] {
        let base = default_scenario(name);
        let peaks = |dt: f64| {
            let mut s = base.clone();
            s.time_step_s = Some(dt);
            let p = simulate(&s).unwrap().peaks;
            [
                p.vertical_acceleration.value,
                p.pitch.value,
                p.front_compression.value,
                p.rear_compression.value,
            ]
        };
        let reference = peaks(1e-3 / 128.0);
        for halvings in 0..6 {
            let dt = 1e-3 / f64::from(1 << halvings);
            let got = peaks(dt);
            for i in 0..4 {
                let error = rel(got[i], reference[i]);
                let bound = 1e-3 * (dt / 1e-3).powi(2);
                assert!(
                    error <= bound,
                    "{name} signal {i} at dt {dt}: error {error:e} above {bound:e}"
                );
            }
        }
    }
}

/// The same car seen from behind: axles swapped and the weight split mirrored.
fn mirrored(v: &Vehicle) -> Vehicle {
    let mut m = v.clone();
    std::mem::swap(&mut m.front, &mut m.rear);
    m.front_weight_fraction = 1.0 - v.front_weight_fraction;
    m
}

#[test]
fn front_input_on_a_car_mirrors_rear_input_on_its_mirror_image() {
    let v = presets::vehicle("E").unwrap(); // E has unequal front and rear springs
    let g = CircularSegment::new(0.9, 0.1).unwrap();
    let n = 4000;
    let bump: Vec<f64> = (0..n)
        .map(|k| g.height_at(k as f64 * 1e-3 * 8.0 - 1.0))
        .collect();
    let zeros = vec![0.0; n];
    let dt = 1e-3;
    let original =
        Discretization::new(&HalfCar::new(&v), dt)
            .unwrap()
            .run(State::zeros(), &bump, &zeros);
    let mirror = Discretization::new(&HalfCar::new(&mirrored(&v)), dt)
        .unwrap()
        .run(State::zeros(), &zeros, &bump);
    // Equal up to rounding: the two matrix exponentials see permuted matrices.
    let scale: Vec<f64> = original.iter().map(|s| abs_max(s)).collect();
    for k in 0..n {
        let close = |a: f64, b: f64| (a - b).abs() < 1e-10 * scale[0].max(scale[1]).max(scale[2]);
        assert!(
            close(original[0][k], mirror[0][k]),
            "bounce acceleration at {k}"
        );
        assert!(
            close(original[1][k], -mirror[1][k]),
            "pitch flips sign at {k}"
        );
        assert!(
            close(original[2][k], mirror[3][k]),
            "front compression is the mirror's rear at {k}"
        );
        assert!(
            close(original[3][k], mirror[2][k]),
            "rear compression is the mirror's front at {k}"
        );
    }
    // A bump under the front wheel pitches the nose up first (θ < 0 is nose-up).
    let first_motion = original[1].iter().find(|p| p.abs() > 1e-9).unwrap();
    assert!(*first_motion < 0.0);
}

#[test]
fn the_rear_wheel_meets_the_bump_one_wheelbase_later() {
    let scenario = default_scenario("D");
    let r = simulate(&scenario).unwrap();
    let g = CircularSegment::new(4.0, 0.06).unwrap();
    let v = scenario.speed_mps;
    for (k, &t) in r.t_s.iter().enumerate() {
        assert_eq!(r.road_front_m[k], g.height_at(v * t - LEAD_IN_M));
        assert_eq!(
            r.road_rear_m[k],
            g.height_at(v * t - LEAD_IN_M - scenario.vehicle.wheelbase_m)
        );
    }
    let delay = r.events.rear_on_s - r.events.front_on_s;
    assert!(rel(delay, scenario.vehicle.wheelbase_m / v) < 1e-12);
}

#[test]
fn the_run_starts_at_rest_and_lasts_three_seconds_past_the_rear_wheel() {
    for (l, h, kmh) in [
        (4.0, 0.06, 50.0),
        (0.9, 0.1, 70.0),
        (0.6, 0.05, 10.0),
        (0.3, 0.03, 300.0),
    ] {
        let mut s = default_scenario("C");
        s.bump = Bump::Circular {
            length_m: l,
            height_m: h,
        };
        s.speed_mps = kmh / 3.6;
        let r = simulate(&s).unwrap();
        assert_eq!(r.t_s[0], 0.0);
        assert!(r.vertical_acceleration_mps2[0] == 0.0 && r.road_front_m[0] == 0.0);
        assert!(*r.t_s.last().unwrap() >= r.events.rear_off_s + SETTLE_S);
        let on_bump = r.events.front_off_s - r.events.front_on_s;
        assert!(
            r.time_step_s <= on_bump / 200.0,
            "L={l} at {kmh}: dt {}",
            r.time_step_s
        );
        assert!(r.time_step_s <= 1e-3);
        // Halving from 1 ms: the coarsest such step, so twice it would break the rule.
        assert!(r.time_step_s == 1e-3 || 2.0 * r.time_step_s > on_bump / 200.0);
    }
    let mut s = default_scenario("C");
    s.bump = Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    s.speed_mps = 70.0 / 3.6;
    assert_eq!(s.time_step_s().unwrap(), 1.25e-4);
}

#[test]
fn a_too_coarse_or_too_fine_time_step_is_refused() {
    let mut s = default_scenario("C");
    s.time_step_s = Some(2e-3); // 4 m at 50 km/h: 288 ms on the bump, at most 1.44 ms allowed
    let message = simulate(&s).unwrap_err().to_string();
    assert!(
        message.starts_with("invalid time step:") && message.contains("at most 1.44 ms"),
        "{message}"
    );
    s.time_step_s = Some(1e-7);
    let message = simulate(&s).unwrap_err().to_string();
    assert!(message.contains("at least 0.001 ms"), "{message}");
    // 1 µs is accepted as a step, but the run would need 4.1 M samples: the advice names a
    // step that fits and is fine enough (from 2.06 µs to the 1.44 ms the bump allows).
    s.time_step_s = Some(1e-6);
    let message = refusal(&s);
    assert!(message.contains("limit"), "{message}");
    assert!(
        message.contains("a time step from 0.00176892 ms to 1.44 ms fits"),
        "{message}"
    );
    s.time_step_s = Some(-1.0);
    assert!(simulate(&s).is_err());
}

#[test]
fn advice_for_a_run_over_the_sample_limit_names_speeds_that_fit() {
    // Flat-top ramps of 1 cm at 300 km/h need a step of 0.5 µs: 6 M samples, over the limit.
    // The message names the speeds the tool accepts for this bump, and they are accepted.
    let mut s = default_scenario("C");
    s.bump = Bump::FlatTop {
        height_m: 0.01,
        ramp_length_m: 0.01,
        plateau_length_m: 1.0,
        ramp_shape: bumpsim::RampShape::Straight,
    };
    s.speed_mps = 300.0 / 3.6;
    let message = refusal(&s);
    assert!(message.contains("more than the limit"), "{message}");
    let advice = message.split("; ").last().unwrap();
    let prefix = "with the automatic time step, speeds from ";
    assert!(advice.starts_with(prefix), "{message}");
    let (low, high) = advice[prefix.len()..]
        .trim_end_matches(" km/h fit")
        .split_once(" km/h to ")
        .unwrap();
    let (low, high): (f64, f64) = (low.parse().unwrap(), high.parse().unwrap());
    assert!(low == 1.0 && high > 10.0 && high < 300.0, "{message}");
    for kmh in [low, (low + high) / 2.0, high] {
        s.speed_mps = kmh / 3.6;
        assert!(simulate(&s).is_ok(), "{kmh} km/h");
    }
    s.speed_mps = (high + 1.0) / 3.6;
    assert!(simulate(&s).is_err());
    // Never inf, NaN or a 300-digit number in a message.
    assert!(
        !message.contains("inf") && !message.contains("NaN"),
        "{message}"
    );
    assert!(
        message.split_whitespace().all(|w| w.len() < 40),
        "{message}"
    );
}

#[test]
fn bad_speeds_and_vehicles_are_errors_not_panics() {
    for kmh in [0.0, -10.0, 300.1, f64::NAN, f64::INFINITY] {
        let mut s = default_scenario("C");
        s.speed_mps = kmh / 3.6;
        let message = simulate(&s).unwrap_err().to_string();
        assert!(message.starts_with("invalid speed:"), "{kmh}: {message}");
    }
    let mut s = default_scenario("C");
    s.vehicle.sprung_mass_kg = 0.0;
    assert!(
        simulate(&s)
            .unwrap_err()
            .to_string()
            .contains("sprung_mass_kg")
    );
}

#[test]
fn a_simulator_computes_each_discretization_once() {
    let mut simulator = Simulator::new();
    let v = presets::vehicle("C").unwrap();
    let a = simulator.discretization(&v, 1e-3).unwrap();
    let b = simulator.discretization(&v, 1e-3).unwrap();
    assert!(Arc::ptr_eq(&a, &b));
    let mut other = v.clone();
    other.front.damping_ns_per_m += 1.0;
    assert!(!Arc::ptr_eq(
        &a,
        &simulator.discretization(&other, 1e-3).unwrap()
    ));
    assert!(!Arc::ptr_eq(
        &a,
        &simulator.discretization(&v, 5e-4).unwrap()
    ));
    // The cached run equals a fresh one.
    let s = default_scenario("C");
    assert_eq!(
        simulator.simulate(&s).unwrap(),
        Simulator::new().simulate(&s).unwrap()
    );
}

#[test]
fn the_paper_profile_converges_to_the_exact_one_as_n_grows() {
    let exact = simulate(&default_scenario("C"))
        .unwrap()
        .peaks
        .vertical_acceleration
        .value;
    let mut previous = f64::INFINITY;
    for n in [2, 8, 32, 128] {
        let mut s = default_scenario("C");
        s.profile = ProfileMode::Paper { points_per_half: n };
        let peak = simulate(&s).unwrap().peaks.vertical_acceleration.value;
        let gap = rel(peak, exact);
        assert!(gap < previous, "N={n}: {gap}");
        previous = gap;
    }
    assert!(
        previous < 1e-3,
        "N=128 is {previous} from the exact profile"
    );
}

#[test]
fn discretization_matrices_are_consistent_for_a_constant_input() {
    // For a constant input the FOH weights add up to the zero-order-hold input matrix
    // ∫₀^dt e^{Aτ} dτ · B, which satisfies A·Γ = (Φ − I)·B.
    let v = presets::vehicle("C").unwrap();
    let h = HalfCar::new(&v);
    let (a, b) = h.state_space();
    let d = Discretization::new(&h, 1e-3).unwrap();
    let gamma = d.gamma0 + d.gamma1;
    let lhs = a * gamma;
    let rhs = (d.phi - SMatrix::<f64, STATES, STATES>::identity()) * b;
    assert!((lhs - rhs).abs().max() < 1e-9 * rhs.abs().max());
}

#[test]
fn the_blocked_free_response_equals_single_steps() {
    // Discretization::run advances free motion in blocks; stepping x ← Φx + Γ₀u + Γ₁u' one
    // sample at a time must give the same series, from rest and from a moving start.
    let v = presets::vehicle("E").unwrap();
    let d = Discretization::new(&HalfCar::new(&v), 5e-4).unwrap();
    let g = CircularSegment::new(0.6, 0.07).unwrap();
    let n = 1237; // not a multiple of the block length
    let front: Vec<f64> = (0..n)
        .map(|k| g.height_at(k as f64 * 5e-4 * 10.0 - 0.3))
        .collect();
    let rear: Vec<f64> = (0..n)
        .map(|k| g.height_at(k as f64 * 5e-4 * 10.0 - 1.0))
        .collect();
    for x0 in [
        State::zeros(),
        State::from_column_slice(&[0.01, 0.0, 0.0, -0.01, 0.0, 0.1, 0.0, 0.0]),
    ] {
        let blocked = d.run(x0, &front, &rear);
        let mut x = x0;
        for k in 0..n {
            let y = d.output * x;
            for s in 0..4 {
                let scale = abs_max(&blocked[s]).max(1e-300);
                assert!(
                    (blocked[s][k] - y[s]).abs() <= 1e-12 * scale,
                    "signal {s} sample {k}"
                );
            }
            if k + 1 < n {
                let u0 = SVector::<f64, 2>::new(front[k], rear[k]);
                let u1 = SVector::<f64, 2>::new(front[k + 1], rear[k + 1]);
                x = d.phi * x + d.gamma0 * u0 + d.gamma1 * u1;
            }
        }
    }
}

#[test]
fn the_raw_road_lines_up_with_the_road_the_model_is_fed() {
    // Without enveloping the two are the same series.
    let mut s = default_scenario("C");
    let r = simulate(&s).unwrap();
    let (front, rear) = s.raw_road_at(&r.t_s).unwrap();
    assert_eq!(
        (front, rear),
        (r.road_front_m.clone(), r.road_rear_m.clone())
    );
    // With enveloping on a long, gentle bump, the tyre's profile differs from the bump by
    // little, at the same times.
    s.bump = Bump::Circular {
        length_m: 20.0,
        height_m: 0.05,
    };
    s.enveloping = true;
    let r = simulate(&s).unwrap();
    let (front, _) = s.raw_road_at(&r.t_s).unwrap();
    let worst = front
        .iter()
        .zip(&r.road_front_m)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-4, "{worst}");
    assert!(front.iter().any(|&h| h > 0.049));
}

/// The message a scenario is refused with (a response is too long to print on failure).
fn refusal(s: &Scenario) -> String {
    match simulate(s) {
        Err(error) => error.to_string(),
        Ok(_) => panic!("the scenario was accepted"),
    }
}
