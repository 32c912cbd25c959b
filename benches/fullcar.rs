//! The full vehicle beside the half-car: the default scenario (C, 4 m × 6 cm, 50 km/h) on four
//! wheels and on two, each simulated and assessed (allocating, discretization cached), the same
//! bump under the left wheels only, and a bus and a car over the TRL PR32 cushion; then the
//! non-linear suspension on every wheel beside the linear full vehicle (the default scenario,
//! where no stop is reached, and D over the paper's 10 × 90 cm module at 30 km/h under the left
//! wheels, where the left stops are struck).
//!
//! `cargo bench --bench fullcar`

use std::hint::black_box;

use bumpsim::model::suspension::SuspensionModel;
use bumpsim::{
    Bump, FullScenario, FullSimulator, Lateral, ProfileMode, Scenario, Side, Simulator,
    assess_full, bumps, presets,
};
use criterion::{Criterion, criterion_group, criterion_main};

fn half_and_full(c: &mut Criterion) {
    let scenario = Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    );
    let mut half = Simulator::new();
    half.simulate(&scenario).unwrap();
    c.bench_function("half/default_C_simulate_and_assess", |b| {
        b.iter(|| {
            let r = half.simulate(black_box(&scenario)).unwrap();
            half.assess(&scenario.vehicle, &r)
        })
    });
    let full_scenario = FullScenario::new(scenario.clone());
    let mut full = FullSimulator::new();
    full.simulate(&full_scenario).unwrap();
    c.bench_function("full/default_C_simulate_and_assess", |b| {
        b.iter(|| {
            let r = full.simulate(black_box(&full_scenario)).unwrap();
            assess_full(&scenario.vehicle, &r)
        })
    });
    c.bench_function("full/default_C_simulate", |b| {
        b.iter(|| full.simulate(black_box(&full_scenario)).unwrap())
    });
    // The road different under the left and right wheels: the roll is excited.
    let mut one_sided = full_scenario.clone();
    one_sided.lateral = Lateral::OneSided { side: Side::Left };
    full.simulate(&one_sided).unwrap();
    c.bench_function("full/one_sided_C_simulate_and_assess", |b| {
        b.iter(|| {
            let r = full.simulate(black_box(&one_sided)).unwrap();
            assess_full(&scenario.vehicle, &r)
        })
    });
    let pr32 = bumps::bump_preset("pr32-bus-cushion").unwrap();
    for name in ["city-bus", "C"] {
        let mut s = FullScenario::new(Scenario::new(
            presets::vehicle(name).unwrap(),
            pr32.bump.clone(),
            ProfileMode::Exact,
            25.0,
        ));
        s.lateral = pr32.lateral;
        assert!(matches!(s.lateral, Lateral::Cushion { .. }));
        full.simulate(&s).unwrap();
        c.bench_function(&format!("full/pr32_cushion_{name}_25kmh"), |b| {
            b.iter(|| {
                let r = full.simulate(black_box(&s)).unwrap();
                assess_full(&s.scenario.vehicle, &r)
            })
        });
    }
}

fn nonlinear_full(c: &mut Criterion) {
    let mut full = FullSimulator::new();
    let default = FullScenario::new(Scenario::new(
        presets::vehicle("C").unwrap(),
        Bump::PAPER_EXAMPLE,
        ProfileMode::Exact,
        50.0,
    ));
    let module = Bump::Circular {
        length_m: 0.9,
        height_m: 0.1,
    };
    let mut one_sided = FullScenario::new(Scenario::new(
        presets::vehicle("D").unwrap(),
        module,
        ProfileMode::Exact,
        30.0,
    ));
    one_sided.lateral = Lateral::OneSided { side: Side::Left };
    for (name, linear) in [
        ("default_C", default),
        ("one_sided_D_10x90_30kmh", one_sided),
    ] {
        let mut nonlinear = linear.clone();
        nonlinear
            .scenario
            .vehicle
            .prefer_suspension(SuspensionModel::Nonlinear);
        nonlinear.scenario.suspension = SuspensionModel::Nonlinear;
        for (model, s) in [("linear", linear), ("nonlinear", nonlinear)] {
            full.simulate(&s).unwrap();
            c.bench_function(&format!("full_{model}/{name}_simulate_and_assess"), |b| {
                b.iter(|| {
                    let r = full.simulate(black_box(&s)).unwrap();
                    assess_full(&s.scenario.vehicle, &r)
                })
            });
        }
    }
}

criterion_group!(benches, half_and_full, nonlinear_full);
criterion_main!(benches);
