//! The full vehicle beside the half-car: the default scenario (C, 4 m × 6 cm, 50 km/h) on four
//! wheels and on two, each simulated and assessed (allocating, discretization cached), the same
//! bump under the left wheels only, and a bus and a car over the TRL PR32 cushion.
//!
//! `cargo bench --bench fullcar`

use std::hint::black_box;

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

criterion_group!(benches, half_and_full);
criterion_main!(benches);
