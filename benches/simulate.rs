//! Simulation speed: one default scenario with its discretization cached, its assessment
//! (tyre loads, safety, comfort), the unilateral tyre, a sweep of the four categories over
//! 100 speeds, and two other bumps (a flat-top with short ramps, and a module seen through an
//! enveloping tyre, with the same run without it), a short bump at speed with its assessment,
//! and the non-linear suspension against the linear model on a case that
//! strikes the stops.
//!
//! `cargo bench --bench simulate`

use std::hint::black_box;

use bumpsim::model::suspension::SuspensionModel;
use bumpsim::{
    Assessment, Bump, ProfileMode, Response, Scenario, Simulator, TyreContact, bumps, presets,
};
use criterion::{Criterion, criterion_group, criterion_main};

fn default_scenario(c: &mut Criterion) {
    let scenario = Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    );
    let mut simulator = Simulator::new();
    simulator.simulate(&scenario).unwrap(); // fills the cache
    c.bench_function("simulate/default_C_4m_6cm_50kmh_cached", |b| {
        b.iter(|| simulator.simulate(black_box(&scenario)).unwrap())
    });
    let mut response = Response::default();
    c.bench_function(
        "simulate/default_C_4m_6cm_50kmh_cached_reused_response",
        |b| {
            b.iter(|| {
                simulator
                    .simulate_into(black_box(&scenario), &mut response)
                    .unwrap()
            })
        },
    );
    c.bench_function("simulate/default_C_4m_6cm_50kmh_uncached", |b| {
        b.iter(|| Simulator::new().simulate(black_box(&scenario)).unwrap())
    });
    let mut assessment = Assessment::default();
    simulator.simulate_into(&scenario, &mut response).unwrap();
    c.bench_function("assess/default_C_4m_6cm_50kmh", |b| {
        b.iter(|| simulator.assess_into(&scenario.vehicle, black_box(&response), &mut assessment))
    });
    c.bench_function("simulate_and_assess/default_C_4m_6cm_50kmh", |b| {
        b.iter(|| {
            simulator
                .simulate_into(black_box(&scenario), &mut response)
                .unwrap();
            simulator.assess_into(&scenario.vehicle, &response, &mut assessment)
        })
    });
    let mut unilateral = scenario.clone();
    unilateral.tyre_contact = TyreContact::Unilateral;
    let flying = Scenario {
        bump: Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        },
        ..unilateral.clone()
    };
    // The same short bump with the linear tyre: the baseline of the lift-off case.
    let flying_linear = Scenario {
        tyre_contact: TyreContact::Linear,
        ..flying.clone()
    };
    for (name, s) in [
        ("simulate/unilateral_C_4m_6cm_50kmh", &unilateral),
        ("simulate/unilateral_C_90cm_10cm_50kmh_lift_off", &flying),
        ("simulate/linear_C_90cm_10cm_50kmh", &flying_linear),
    ] {
        c.bench_function(name, |b| {
            b.iter(|| {
                simulator
                    .simulate_into(black_box(s), &mut response)
                    .unwrap()
            })
        });
    }
}

fn sweep(c: &mut Criterion) {
    let vehicles = presets::builtin_vehicles();
    let scenarios: Vec<Scenario> = vehicles
        .iter()
        .flat_map(|v| {
            (0..100).map(move |i| {
                let kmh = 10.0 + 90.0 * f64::from(i) / 99.0;
                Scenario::new(v.clone(), Bump::PAPER_EXAMPLE, ProfileMode::Exact, kmh)
            })
        })
        .collect();
    let mut group = c.benchmark_group("sweep");
    group.sample_size(20);
    group.bench_function("4_vehicles_x_100_speeds", |b| {
        b.iter(|| {
            let mut simulator = Simulator::new();
            let mut response = Response::default();
            for s in &scenarios {
                simulator.simulate_into(s, &mut response).unwrap();
                black_box(&response.peaks);
            }
        })
    });
    group.finish();
}

fn other_bumps(c: &mut Criterion) {
    let mut simulator = Simulator::new();
    let crossing = Scenario::new(
        presets::vehicle("C").unwrap(),
        bumps::bump_preset("es-crossing-30").unwrap().bump,
        ProfileMode::Exact,
        50.0,
    );
    simulator.simulate(&crossing).unwrap();
    c.bench_function("simulate/es_crossing_30_C_50kmh_cached", |b| {
        b.iter(|| simulator.simulate(black_box(&crossing)).unwrap())
    });
    let mut enveloped = Scenario::new(
        presets::vehicle("D").unwrap(),
        bumps::bump_preset("paper-10x90").unwrap().bump,
        ProfileMode::Exact,
        30.0,
    );
    enveloped.enveloping = true;
    simulator.simulate(&enveloped).unwrap();
    c.bench_function("simulate/enveloped_10x90_D_30kmh_cached", |b| {
        b.iter(|| simulator.simulate(black_box(&enveloped)).unwrap())
    });
    // The same case without enveloping: the baseline the enveloped run is compared with.
    let plain = Scenario {
        enveloping: false,
        ..enveloped.clone()
    };
    c.bench_function("simulate/plain_10x90_D_30kmh_cached", |b| {
        b.iter(|| simulator.simulate(black_box(&plain)).unwrap())
    });
    // A shape without a closed-form envelope (the circular segment has one): the filter's
    // search, beside the same case without enveloping.
    let cosine = Scenario {
        bump: Bump::Cosine {
            length_m: 0.9,
            height_m: 0.1,
        },
        ..enveloped.clone()
    };
    simulator.simulate(&cosine).unwrap();
    c.bench_function("simulate/enveloped_cosine_10x90_D_30kmh_cached", |b| {
        b.iter(|| simulator.simulate(black_box(&cosine)).unwrap())
    });
    let plain_cosine = Scenario {
        enveloping: false,
        ..cosine.clone()
    };
    c.bench_function("simulate/plain_cosine_10x90_D_30kmh_cached", |b| {
        b.iter(|| simulator.simulate(black_box(&plain_cosine)).unwrap())
    });
    // A short bump at speed: the step is halved three times (0.125 ms, 25 000 samples).
    let short = Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        },
        ProfileMode::Exact,
        100.0,
    );
    let mut response = Response::default();
    let mut assessment = Assessment::default();
    simulator.simulate_into(&short, &mut response).unwrap();
    c.bench_function("simulate_and_assess/short_90cm_10cm_C_100kmh", |b| {
        b.iter(|| {
            simulator
                .simulate_into(black_box(&short), &mut response)
                .unwrap();
            simulator.assess_into(&short.vehicle, &response, &mut assessment)
        })
    });
    // The same as a sweep point runs it: the free motion after the bump at 1 ms.
    c.bench_function(
        "simulate_and_assess/short_90cm_10cm_C_100kmh_two_rate",
        |b| {
            b.iter(|| {
                simulator
                    .simulate_two_rate_into(black_box(&short), &mut response)
                    .unwrap();
                simulator.assess_into(&short.vehicle, &response, &mut assessment)
            })
        },
    );
}

/// The paper's 10 × 90 cm case at 30 km/h on the segment D car, which passes the front stop:
/// the linear model, then the non-linear suspension (elastic stops struck, asymmetric damper).
fn nonlinear_suspension(c: &mut Criterion) {
    let mut simulator = Simulator::new();
    let linear = Scenario::new(
        presets::vehicle("D").unwrap(),
        Bump::Circular {
            length_m: 0.9,
            height_m: 0.1,
        },
        ProfileMode::Exact,
        30.0,
    );
    let nonlinear = Scenario {
        suspension: SuspensionModel::Nonlinear,
        ..linear.clone()
    };
    let mut response = Response::default();
    for (name, s) in [
        ("suspension/linear_D_90cm_10cm_30kmh", &linear),
        ("suspension/nonlinear_D_90cm_10cm_30kmh_stops", &nonlinear),
    ] {
        simulator.simulate_into(s, &mut response).unwrap();
        c.bench_function(name, |b| {
            b.iter(|| {
                simulator
                    .simulate_into(black_box(s), &mut response)
                    .unwrap()
            })
        });
    }
}

criterion_group!(
    benches,
    default_scenario,
    sweep,
    other_bumps,
    nonlinear_suspension
);
criterion_main!(benches);
