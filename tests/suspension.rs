//! The non-linear suspension: equal to the paper's linear model when it is linear, and equal to
//! an independent fine-step RK4 when the stops are struck.

mod common;

use bumpsim::model::suspension::SuspensionModel;
use bumpsim::{Bump, ProfileMode, Scenario, TyreContact, presets, simulate};

fn scenario(name: &str, length_m: f64, height_m: f64, kmh: f64) -> Scenario {
    let mut vehicle = presets::vehicle(name).unwrap();
    vehicle.suspension = None;
    Scenario::new(
        vehicle,
        Bump::Circular { length_m, height_m },
        ProfileMode::Exact,
        kmh,
    )
}

fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn with_every_element_linear_and_no_stop_reached_it_equals_the_linear_model() {
    for (name, length, height, kmh) in [
        ("C", 4.0, 0.06, 50.0),
        ("A", 3.0, 0.08, 30.0),
        ("E", 0.9, 0.05, 20.0),
    ] {
        let linear = scenario(name, length, height, kmh);
        let mut nonlinear = linear.clone();
        nonlinear.suspension = SuspensionModel::Nonlinear;
        let (a, b) = (simulate(&linear).unwrap(), simulate(&nonlinear).unwrap());
        let forces = b.forces.as_ref().unwrap();
        assert_eq!(
            forces.front.bump_stop.peak_force.value, 0.0,
            "{name}: no stop reached"
        );
        assert_eq!(forces.rear.bump_stop.peak_force.value, 0.0, "{name}");
        assert_eq!(forces.front.rebound_stop.peak_force.value, 0.0, "{name}");
        for (x, y, what) in [
            (
                &a.vertical_acceleration_mps2,
                &b.vertical_acceleration_mps2,
                "accel",
            ),
            (&a.pitch_deg, &b.pitch_deg, "pitch"),
            (&a.front_compression_m, &b.front_compression_m, "front"),
            (&a.rear_compression_m, &b.rear_compression_m, "rear"),
            (&a.bounce_m, &b.bounce_m, "bounce"),
        ] {
            let d = max_difference(x, y);
            eprintln!("{name} {what}: {d:e} steps {}", forces.steps);
            assert!(d <= 1e-9, "{name} {what}: {d:e}");
        }
    }
}

use bumpsim::model::suspension::{AxleSuspension, Damper, Suspension};
use bumpsim::{StaticLoads, Vehicle};

/// The same model written out independently: forces from the section above, state
/// `[z_s, θ, z_uf, z_ur, ż_s, θ̇, ż_uf, ż_ur]`.
fn reference_derivative(v: &Vehicle, unilateral: bool, x: &[f64; 8], road: [f64; 2]) -> [f64; 8] {
    let lf = (1.0 - v.front_weight_fraction) * v.wheelbase_m;
    let lr = v.front_weight_fraction * v.wheelbase_m;
    let loads = StaticLoads::of(v);
    let damper = |u: f64| {
        let (low, high, knee) = if u >= 0.0 {
            (1200.0, 500.0, 0.15)
        } else {
            (3600.0, 1500.0, 0.15)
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
    let axle = |a: &bumpsim::Axle, s: f64, sv: f64, zu: f64, r: f64, f0: f64| {
        let push = a.suspension_stiffness_n_per_m * s
            + damper(sv)
            + stop(s - a.bump_travel_m, sv, 300_000.0, 2.5, 0.8)
            - stop(-s - a.rebound_travel_m, -sv, 500_000.0, 1.0, 0.0);
        let mut tyre = a.tyre_stiffness_n_per_m * (r - zu);
        if unilateral && f0 + tyre < 0.0 {
            tyre = -f0;
        }
        (push, tyre)
    };
    let sf = x[2] - x[0] + lf * x[1];
    let sr = x[3] - x[0] - lr * x[1];
    let vf = x[6] - x[4] + lf * x[5];
    let vr = x[7] - x[4] - lr * x[5];
    let (pf, tf) = axle(&v.front, sf, vf, x[2], road[0], loads.front_n);
    let (pr, tr) = axle(&v.rear, sr, vr, x[3], road[1], loads.rear_n);
    [
        x[4],
        x[5],
        x[6],
        x[7],
        (pf + pr) / v.sprung_mass_kg,
        (-lf * pf + lr * pr) / v.pitch_inertia_kgm2,
        (tf - pf) / v.front.unsprung_mass_kg,
        (tr - pr) / v.rear.unsprung_mass_kg,
    ]
}

/// Fine-step classical RK4 over the sampled road (read linearly between samples), returning the
/// front and rear compressions and the bounce at the sample times.
fn reference_run(s: &Scenario, r: &bumpsim::Response, substeps: usize) -> [Vec<f64>; 3] {
    let unilateral = s.tyre_contact == TyreContact::Unilateral;
    let v = &s.vehicle;
    let lf = (1.0 - v.front_weight_fraction) * v.wheelbase_m;
    let lr = v.front_weight_fraction * v.wheelbase_m;
    let mut x = [0.0; 8];
    let mut out = [Vec::new(), Vec::new(), Vec::new()];
    let n = r.t_s.len();
    for k in 0..n {
        out[0].push(x[2] - x[0] + lf * x[1]);
        out[1].push(x[3] - x[0] - lr * x[1]);
        out[2].push(x[0]);
        if k + 1 == n {
            break;
        }
        let dt = r.t_s[k + 1] - r.t_s[k];
        let h = dt / substeps as f64;
        let road = |tau: f64| {
            let w = tau / dt;
            [
                r.road_front_m[k] * (1.0 - w) + r.road_front_m[k + 1] * w,
                r.road_rear_m[k] * (1.0 - w) + r.road_rear_m[k + 1] * w,
            ]
        };
        for j in 0..substeps {
            let tau = j as f64 * h;
            let add = |x: &[f64; 8], k: &[f64; 8], c: f64| {
                let mut y = *x;
                for i in 0..8 {
                    y[i] += c * k[i];
                }
                y
            };
            let k1 = reference_derivative(v, unilateral, &x, road(tau));
            let k2 =
                reference_derivative(v, unilateral, &add(&x, &k1, h / 2.0), road(tau + h / 2.0));
            let k3 =
                reference_derivative(v, unilateral, &add(&x, &k2, h / 2.0), road(tau + h / 2.0));
            let k4 = reference_derivative(v, unilateral, &add(&x, &k3, h), road(tau + h));
            for i in 0..8 {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
    }
    out
}

#[test]
fn with_the_stops_struck_it_agrees_with_an_independent_fine_step_rk4() {
    for (kmh, contact) in [(30.0, TyreContact::Linear), (50.0, TyreContact::Unilateral)] {
        let mut s = scenario("D", 0.9, 0.1, kmh);
        s.vehicle.suspension = Some(common::nonlinear_section());
        s.suspension = SuspensionModel::Nonlinear;
        s.tyre_contact = contact;
        let r = simulate(&s).unwrap();
        let forces = r.forces.as_ref().unwrap();
        assert!(
            forces.front.bump_stop.peak_force.value > 1000.0,
            "the front stop is struck"
        );
        let reference = reference_run(&s, &r, 64);
        for (mine, theirs, what) in [
            (&r.front_compression_m, &reference[0], "front compression"),
            (&r.rear_compression_m, &reference[1], "rear compression"),
            (&r.bounce_m, &reference[2], "bounce"),
        ] {
            let peak = theirs.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let d = max_difference(mine, theirs) / peak;
            eprintln!(
                "{kmh} {contact:?} {what}: {d:e} (peak {peak:e}), steps {} switches {}",
                forces.steps, forces.switches
            );
            assert!(
                d <= 1e-6,
                "{kmh} km/h {contact:?} {what}: {d:e} of the peak"
            );
        }
    }
}

#[test]
fn the_presets_carry_an_optional_section_and_stay_linear_by_default() {
    for vehicle in presets::builtin_vehicles() {
        let section = vehicle
            .suspension
            .as_ref()
            .expect("every preset has a section");
        assert_eq!(section.model, SuspensionModel::Linear, "{}", vehicle.name);
        assert_eq!(vehicle.preferred_suspension(), SuspensionModel::Linear);
        let damper = section.front.damper.as_ref().unwrap();
        let ratio = damper.rebound_ns_per_m.unwrap() / damper.compression_ns_per_m.unwrap();
        assert!(
            (2.0..=4.0).contains(&ratio),
            "{}: rebound {ratio} × compression",
            vehicle.name
        );
        // Their mean is the paper's coefficient: the linear model is the equivalent damper.
        let mean = 0.5 * (damper.rebound_ns_per_m.unwrap() + damper.compression_ns_per_m.unwrap());
        assert_eq!(mean, vehicle.front.damping_ns_per_m);
        let s = Scenario::new(
            vehicle.clone(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            50.0,
        );
        assert_eq!(s.suspension, SuspensionModel::Linear);
        // A vehicle file written back reads back the same, section included.
        let text = presets::vehicle_to_toml(&vehicle);
        let again = presets::parse_vehicle(&text, std::path::Path::new("x.toml")).unwrap();
        assert_eq!(again, vehicle);
    }
}

#[test]
fn an_elastic_stop_gives_back_what_it_took_and_worn_dampers_strike_harder() {
    let mut s = scenario("D", 0.9, 0.1, 30.0);
    let mut section = common::nonlinear_section();
    for axle in [&mut section.front, &mut section.rear] {
        axle.bump_stop.as_mut().unwrap().damping_s_per_m = 0.0;
    }
    s.vehicle.suspension = Some(section);
    s.suspension = SuspensionModel::Nonlinear;
    let r = simulate(&s).unwrap();
    let stop = &r.forces.as_ref().unwrap().front.bump_stop;
    assert!(stop.energy_absorbed_j > 10.0, "{}", stop.energy_absorbed_j);
    assert!(
        stop.energy_dissipated_j.abs() < 1e-6 * stop.energy_absorbed_j,
        "an elastic stop returns its energy: {} of {} J",
        stop.energy_dissipated_j,
        stop.energy_absorbed_j
    );
    assert_eq!(stop.contacts.len(), 1);
    let span = stop.contacts[0];
    assert!((span.end_s - span.start_s - stop.contact_s).abs() < 1e-15);
    // The stop's force at first touch is zero, and it is touched where the compression reaches
    // the travel.
    let worn = Scenario {
        vehicle: s.vehicle.with_damping_scaled(0.6),
        ..s.clone()
    };
    let rw = simulate(&worn).unwrap();
    let worn_stop = &rw.forces.as_ref().unwrap().front.bump_stop;
    assert!(worn_stop.peak_force.value > stop.peak_force.value);
    let d = worn
        .vehicle
        .suspension
        .as_ref()
        .unwrap()
        .front
        .damper
        .as_ref()
        .unwrap();
    assert!((d.rebound_ns_per_m.unwrap() - 0.6 * 3600.0).abs() < 1e-9);
    assert!((worn.vehicle.front.damping_ns_per_m - 0.6 * 3500.0).abs() < 1e-9);
}

#[test]
fn tables_that_reproduce_the_linear_elements_give_the_linear_model() {
    use bumpsim::model::suspension::TableCurve;
    let linear = scenario("C", 4.0, 0.06, 50.0);
    let v = &linear.vehicle;
    let (k, c, kt) = (
        v.front.suspension_stiffness_n_per_m,
        v.front.damping_ns_per_m,
        v.front.tyre_stiffness_n_per_m,
    );
    let axle = AxleSuspension {
        damper: Some(Damper {
            table: Some(vec![[-1.0, -c], [0.0, 0.0], [0.5, 0.5 * c], [1.0, c]]),
            ..Damper::default()
        }),
        // A total-force table: only its change from ride height is used.
        spring: Some(TableCurve {
            table: vec![
                [-0.2, 5000.0 - 0.2 * k],
                [0.0, 5000.0],
                [0.03, 5000.0 + 0.03 * k],
                [0.2, 5000.0 + 0.2 * k],
            ],
        }),
        tyre: Some(TableCurve {
            table: vec![[-0.1, -0.1 * kt], [0.01, 0.01 * kt], [0.1, 0.1 * kt]],
        }),
        ..AxleSuspension::default()
    };
    let mut nonlinear = linear.clone();
    nonlinear.vehicle.suspension = Some(Suspension {
        model: SuspensionModel::Nonlinear,
        source: String::new(),
        front: axle.clone(),
        rear: axle,
    });
    nonlinear.suspension = SuspensionModel::Nonlinear;
    assert!(nonlinear.vehicle.validate().is_ok());
    let (a, b) = (simulate(&linear).unwrap(), simulate(&nonlinear).unwrap());
    assert!(
        b.forces.as_ref().unwrap().switches > 0,
        "the breakpoints are crossed"
    );
    for (x, y) in [
        (&a.vertical_acceleration_mps2, &b.vertical_acceleration_mps2),
        (&a.front_compression_m, &b.front_compression_m),
        (&a.rear_compression_m, &b.rear_compression_m),
    ] {
        let d = max_difference(x, y);
        assert!(d <= 1e-9, "{d:e}");
    }
}

/// The flat road after the bump is stepped in blocks of samples; a region change inside a
/// block (here the front rebound stop, touched only after both wheels have left the bump, with
/// the damper's reversals around it) must still be located, and the run must agree with the
/// fine-step RK4 as everywhere else.
#[test]
fn a_stop_touched_on_the_flat_road_after_the_bump_is_located() {
    let mut s = scenario("D", 0.9, 0.1, 30.0);
    s.vehicle.suspension = Some(common::nonlinear_section());
    s.suspension = SuspensionModel::Nonlinear;
    let free = simulate(&s).unwrap();
    let flat_from = free
        .road_front_m
        .iter()
        .zip(&free.road_rear_m)
        .rposition(|(&f, &r)| f != 0.0 || r != 0.0)
        .unwrap()
        + 1;
    let t_flat = free.t_s[flat_from];
    // The largest extension before and after the road is flat, with the stop as it is.
    let extension = |r: &bumpsim::Response, range: std::ops::Range<usize>| {
        r.front_compression_m[range]
            .iter()
            .map(|c| -c)
            .fold(f64::MIN, f64::max)
    };
    let n = free.t_s.len();
    // The clearance just below the largest extension on the flat road: touched there. A
    // clearance that low is touched on the bump too, which changes the motion after it, so the
    // clearance is lowered until the run touches on the flat road.
    let mut r = free;
    let mut travel = f64::INFINITY;
    for _ in 0..8 {
        let touched_late = r
            .forces
            .as_ref()
            .unwrap()
            .front
            .rebound_stop
            .contacts
            .iter()
            .any(|c| c.start_s > t_flat);
        if touched_late {
            break;
        }
        let tail = extension(&r, flat_from..n);
        assert!(tail > 0.005, "the body rebounds after the bump ({tail} m)");
        travel = tail - 0.002;
        s.vehicle.front.rebound_travel_m = travel;
        r = simulate(&s).unwrap();
    }
    let forces = r.forces.as_ref().unwrap();
    let contacts = &forces.front.rebound_stop.contacts;
    assert!(
        contacts.iter().any(|c| c.start_s > t_flat),
        "the front rebound stop (clearance {travel} m) is touched after {t_flat} s: {contacts:?}"
    );
    assert!(forces.front.rebound_stop.peak_force.value > 0.0);
    let reference = reference_run(&s, &r, 64);
    for (mine, theirs, what) in [
        (&r.front_compression_m, &reference[0], "front compression"),
        (&r.rear_compression_m, &reference[1], "rear compression"),
        (&r.bounce_m, &reference[2], "bounce"),
    ] {
        let peak = theirs.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let d = max_difference(mine, theirs) / peak;
        eprintln!("tail stop {what}: {d:e}, contacts {contacts:?}");
        assert!(d <= 1e-6, "{what}: {d:e} of the peak");
    }
    // The stop holds the rebound back: less than a millimetre past the clearance.
    let over = extension(&r, flat_from..n) - travel;
    assert!(
        over < 1e-3,
        "the stop holds the rebound back ({over} m past)"
    );
}

use bumpsim::model::forces::SuspensionForces;
use bumpsim::model::nonlinear::{Nonlinear, NonlinearWork};
use bumpsim::{ContactChange, ContactEvent};

/// The run of `s` again through the model itself, with its work counted.
fn counted(s: &Scenario) -> (bumpsim::Response, SuspensionForces, NonlinearWork) {
    let r = simulate(s).unwrap();
    let mut outputs: [Vec<f64>; bumpsim::model::halfcar::TRACKED] = Default::default();
    let mut events: Vec<ContactEvent> = Vec::new();
    let mut record = SuspensionForces::default();
    let work = Nonlinear::new(&s.vehicle, s.tyre_contact)
        .run_counted(
            &r.t_s,
            &r.road_front_m,
            &r.road_rear_m,
            &mut outputs,
            &mut events,
            &mut record,
        )
        .unwrap();
    assert_eq!(outputs[2], r.front_compression_m, "the same run");
    (r, record, work)
}

/// Where an element leaves its linear region (a damper reversing or passing its knee, a stop
/// touched, a tyre leaving the road), the crossing is located on the region's exact flow:
/// the Dormand–Prince pair integrates only the intervals in which a stop pushes, and every
/// reversal of a damper's force outside them was located on the flow.
#[test]
fn the_dormand_prince_pair_runs_only_where_a_stop_pushes() {
    for (vehicle, kmh, contact) in [
        ("D", 30.0, TyreContact::Linear),
        ("D", 50.0, TyreContact::Unilateral),
        ("C", 50.0, TyreContact::Linear),
    ] {
        let mut s = Scenario::new(
            presets::vehicle(vehicle).unwrap(),
            Bump::Circular {
                length_m: 0.9,
                height_m: 0.1,
            },
            ProfileMode::Exact,
            kmh,
        );
        s.suspension = SuspensionModel::Nonlinear;
        s.tyre_contact = contact;
        let (r, record, work) = counted(&s);
        let n = r.t_s.len();
        let pushes =
            |k: usize| record.front.stop_force_n[k] != 0.0 || record.rear.stop_force_n[k] != 0.0;
        // The sample intervals that overlap a stop's contact.
        let spans: Vec<_> = [&record.front, &record.rear]
            .iter()
            .flat_map(|a| a.bump_stop.contacts.iter().chain(&a.rebound_stop.contacts))
            .copied()
            .collect();
        let in_contact = (0..n - 1)
            .filter(|&k| {
                spans
                    .iter()
                    .any(|c| c.start_s < r.t_s[k + 1] && c.end_s > r.t_s[k])
            })
            .count();
        // A damper's force changing sign between two samples, away from the stops.
        let reversals: usize = [&record.front, &record.rear]
            .iter()
            .map(|a| {
                (0..n - 1)
                    .filter(|&k| !pushes(k) && !pushes(k + 1))
                    .filter(|&k| a.damper_force_n[k] * a.damper_force_n[k + 1] < 0.0)
                    .count()
            })
            .sum();
        eprintln!(
            "{vehicle} {kmh} {contact:?}: {work:?}, {in_contact} intervals in a stop's contact, {reversals} reversals"
        );
        assert!(reversals > 0, "{vehicle}: the dampers reverse");
        assert!(
            work.flow_crossings >= reversals,
            "{vehicle}: {} crossings on the flow, {reversals} reversals",
            work.flow_crossings
        );
        assert!(
            work.integrated_intervals <= in_contact,
            "{vehicle}: {} intervals integrated, {in_contact} with a stop pushing",
            work.integrated_intervals
        );
    }
}

/// The first time after `after` at which `f` of the state and the road rises through 0, on a
/// fine-step RK4 from rest (`substeps` per sample), the substep that holds it bisected (each
/// trial one RK4 step from the substep's start).
fn reference_crossing(
    s: &Scenario,
    r: &bumpsim::Response,
    substeps: usize,
    after: f64,
    f: impl Fn(&[f64; 8], [f64; 2]) -> f64,
) -> f64 {
    let unilateral = s.tyre_contact == TyreContact::Unilateral;
    let v = &s.vehicle;
    let mut x = [0.0; 8];
    for k in 0..r.t_s.len() - 1 {
        let dt = r.t_s[k + 1] - r.t_s[k];
        let h = dt / substeps as f64;
        let road = |tau: f64| {
            let w = tau / dt;
            [
                r.road_front_m[k] * (1.0 - w) + r.road_front_m[k + 1] * w,
                r.road_rear_m[k] * (1.0 - w) + r.road_rear_m[k + 1] * w,
            ]
        };
        let step = |x: &[f64; 8], tau: f64, h: f64| {
            let add = |x: &[f64; 8], k: &[f64; 8], c: f64| std::array::from_fn(|i| x[i] + c * k[i]);
            let k1 = reference_derivative(v, unilateral, x, road(tau));
            let k2 =
                reference_derivative(v, unilateral, &add(x, &k1, h / 2.0), road(tau + h / 2.0));
            let k3 =
                reference_derivative(v, unilateral, &add(x, &k2, h / 2.0), road(tau + h / 2.0));
            let k4 = reference_derivative(v, unilateral, &add(x, &k3, h), road(tau + h));
            let next: [f64; 8] = std::array::from_fn(|i| {
                x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
            next
        };
        for j in 0..substeps {
            let tau = j as f64 * h;
            let next = step(&x, tau, h);
            let t = r.t_s[k] + tau;
            if t + h > after && f(&x, road(tau)) <= 0.0 && f(&next, road(tau + h)) > 0.0 {
                let (mut lo, mut hi) = (0.0, h);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if f(&step(&x, tau, mid), road(tau + mid)) > 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                return t + hi;
            }
            x = next;
        }
    }
    panic!("no crossing after {after} s");
}

/// A stop's first touch and a tyre's lift-off, both reached from a linear region and so
/// located on its exact flow, fall where an independent fine-step RK4 with bisection puts
/// them (a crossing left at a sample would be up to a sample step, 0.5 ms, off).
#[test]
fn crossings_located_on_the_exact_flow_agree_with_a_fine_step_reference() {
    let mut s = scenario("D", 0.9, 0.1, 30.0);
    s.vehicle.suspension = Some(common::nonlinear_section());
    s.suspension = SuspensionModel::Nonlinear;
    let (r, record, work) = counted(&s);
    assert!(work.flow_crossings > 0);
    let v = s.vehicle.clone();
    let lf = (1.0 - v.front_weight_fraction) * v.wheelbase_m;
    let touch = record.front.bump_stop.contacts[0].start_s;
    let reference = reference_crossing(&s, &r, 256, 0.0, |x, _| {
        x[2] - x[0] + lf * x[1] - v.front.bump_travel_m
    });
    eprintln!("front bump stop touched at {touch} s, reference {reference} s");
    assert!(
        (touch - reference).abs() < 1e-10,
        "touched at {touch} s, the reference at {reference} s"
    );

    let mut s = scenario("D", 0.9, 0.1, 50.0);
    s.vehicle.suspension = Some(common::nonlinear_section());
    s.suspension = SuspensionModel::Nonlinear;
    s.tyre_contact = TyreContact::Unilateral;
    let (r, _, _) = counted(&s);
    let loads = StaticLoads::of(&s.vehicle);
    let kt = s.vehicle.rear.tyre_stiffness_n_per_m;
    let lift = r
        .contact_events
        .iter()
        .find(|e| e.wheel == bumpsim::Wheel::Rear && e.change == ContactChange::LiftOff)
        .expect("the rear wheel leaves the road")
        .time_s;
    let reference = reference_crossing(&s, &r, 256, 0.0, |x, road| {
        -(loads.rear_n + kt * (road[1] - x[3]))
    });
    eprintln!("rear wheel lifts off at {lift} s, reference {reference} s");
    assert!(
        (lift - reference).abs() < 1e-10,
        "lifts off at {lift} s, the reference at {reference} s"
    );
}
