//! The non-linear suspension against the paper's linear model, each beside its in-run
//! baseline: the paper's 10 × 90 cm case at 30 km/h on the segment D car (both bump stops
//! struck, asymmetric digressive damper), with the exact region steps cached (as in a sweep or
//! the interface) and computed afresh for every run; and the default scenario (C, 4 m × 6 cm,
//! 50 km/h), where no stop is reached and only the damper's asymmetry is non-linear.
//!
//! `cargo bench --bench nonlinear`

use std::hint::black_box;

use bumpsim::model::nonlinear::clear_region_cache;
use bumpsim::model::suspension::SuspensionModel;
use bumpsim::{Bump, ProfileMode, Response, Scenario, Simulator, presets};
use criterion::{Criterion, criterion_group, criterion_main};

fn pair(vehicle: &str, bump: Bump, kmh: f64) -> (Scenario, Scenario) {
    let linear = Scenario::new(
        presets::vehicle(vehicle).unwrap(),
        bump,
        ProfileMode::Exact,
        kmh,
    );
    let nonlinear = Scenario {
        suspension: SuspensionModel::Nonlinear,
        ..linear.clone()
    };
    (linear, nonlinear)
}

fn nonlinear(c: &mut Criterion) {
    let mut simulator = Simulator::new();
    let mut response = Response::default();
    let cases = [
        (
            "D_90cm_10cm_30kmh_stops",
            pair(
                "D",
                Bump::Circular {
                    length_m: 0.9,
                    height_m: 0.1,
                },
                30.0,
            ),
        ),
        (
            "C_4m_6cm_50kmh_no_stop",
            pair("C", Bump::PAPER_EXAMPLE, 50.0),
        ),
    ];
    let mut group = c.benchmark_group("nonlinear");
    for (name, (linear, nonlinear)) in &cases {
        simulator.simulate_into(linear, &mut response).unwrap();
        simulator.simulate_into(nonlinear, &mut response).unwrap();
        group.bench_function(format!("linear_{name}"), |b| {
            b.iter(|| {
                simulator
                    .simulate_into(black_box(linear), &mut response)
                    .unwrap()
            })
        });
        group.bench_function(format!("nonlinear_{name}"), |b| {
            b.iter(|| {
                simulator
                    .simulate_into(black_box(nonlinear), &mut response)
                    .unwrap()
            })
        });
        group.bench_function(format!("nonlinear_{name}_first_run"), |b| {
            b.iter(|| {
                clear_region_cache();
                simulator
                    .simulate_into(black_box(nonlinear), &mut response)
                    .unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, nonlinear);
criterion_main!(benches);
