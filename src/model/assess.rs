//! What a simulated response means for the car and its occupants: tyre loads, wheels off the
//! road, suspension travel against its stops, and ISO 2631-1 comfort.
//!
//! [`assess`] is the companion of [`crate::simulate`]: the response holds the motion (the
//! paper's four signals, the bounce, the road, the contact switches), the [`Assessment`] what
//! is read off it. Keeping them apart keeps `simulate` as fast as the paper's model needs (a
//! sweep over speeds reads only the peaks), while the command line and the terminal UI call
//! both:
//!
//! ```
//! use bumpsim::{Bump, ProfileMode, Scenario, assess, presets, simulate};
//!
//! let scenario = Scenario::new(presets::vehicle("D").unwrap(), Bump::Circular {
//!     length_m: 0.9,
//!     height_m: 0.1,
//! }, ProfileMode::Exact, 50.0);
//! let response = simulate(&scenario).unwrap();
//! let assessment = assess(&scenario.vehicle, &response);
//! assert!(assessment.safety.any_airborne());
//! println!("{}", assessment.comfort.band);
//! ```
//!
//! The work is scans and small matrix products over long series, so, like the half-car run, it
//! is compiled a second time for AVX2 and that build is chosen at run time. The dispatch goes
//! through a plain function carrying `#[target_feature]` (a closure would be compiled, and left
//! un-inlined, without the feature), with every kernel below it `#[inline(always)]`. Both builds
//! round identically: no fused multiply–add is formed, and each sum runs in the same order
//! whatever the vector width (a test checks it).

use std::cell::RefCell;

use crate::model::comfort::{Comfort, WkFilter};
use crate::model::response::Response;
use crate::model::safety::{self, Safety};
use crate::model::simulate::Simulator;
use crate::model::tyre;
use crate::model::vehicle::Vehicle;

/// Everything read off a response beyond the paper's signals, sampled like the response.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Assessment {
    /// Vertical load of the front tyre on the road (N): static load plus tyre stiffness times
    /// the change of deflection. Negative with the linear tyre where the wheel would have left
    /// the road; never negative with the unilateral tyre.
    pub front_tyre_load_n: Vec<f64>,
    /// Vertical load of the rear tyre on the road (N).
    pub rear_tyre_load_n: Vec<f64>,
    /// Vertical acceleration at the centre of gravity, weighted with ISO 2631-1 Wk (m/s²).
    pub weighted_acceleration_mps2: Vec<f64>,
    /// Tyre loads, wheels off the road and suspension travel against its stops.
    pub safety: Safety,
    /// ISO 2631-1 comfort measures of the weighted acceleration.
    pub comfort: Comfort,
}

impl Assessment {
    /// Checks that every number read off the response is finite (the tyre loads, the weighted
    /// acceleration, the safety and comfort summaries); the error names the first that is not.
    /// A verdict is never drawn from a NaN: the command line and the terminal UI call this
    /// before they show one.
    pub fn check_finite(&self) -> crate::error::Result<()> {
        use crate::finite::{ensure_finite, ensure_finite_series};
        ensure_finite_series("the front tyre load", &self.front_tyre_load_n)?;
        ensure_finite_series("the rear tyre load", &self.rear_tyre_load_n)?;
        ensure_finite_series(
            "the weighted vertical acceleration",
            &self.weighted_acceleration_mps2,
        )?;
        ensure_finite("the safety summary", &self.safety)?;
        ensure_finite("the comfort summary", &self.comfort)
    }
}

thread_local! {
    static SIMULATOR: RefCell<Simulator> = RefCell::new(Simulator::new());
}

/// Assesses a response of `vehicle` (the vehicle of the scenario that was simulated), reusing
/// this thread's Wk filter.
pub fn assess(vehicle: &Vehicle, response: &Response) -> Assessment {
    SIMULATOR.with(|simulator| simulator.borrow_mut().assess(vehicle, response))
}

impl Simulator {
    /// Assesses a response of `vehicle`.
    pub fn assess(&mut self, vehicle: &Vehicle, response: &Response) -> Assessment {
        let mut assessment = Assessment::default();
        self.assess_into(vehicle, response, &mut assessment);
        assessment
    }

    /// [`Simulator::assess`] into an existing assessment, reusing its buffers.
    pub fn assess_into(
        &mut self,
        vehicle: &Vehicle,
        response: &Response,
        assessment: &mut Assessment,
    ) {
        if let Some(tail) = &response.tail
            && self
                .coarse_weighting
                .as_ref()
                .is_none_or(|filter| filter.time_step_s() != tail.step_s)
        {
            self.coarse_weighting = Some(WkFilter::new(tail.step_s));
        }
        self.weighting(response.time_step_s);
        let fine = self.weighting.as_ref().expect("set just above");
        let coarse = self
            .coarse_weighting
            .as_ref()
            .filter(|_| response.tail.is_some());
        fill(vehicle, response, (fine, coarse), assessment);
    }
}

/// Fills `assessment` from the response's time axis, road, signals, bounce and contact
/// switches; `weighting` is the Wk filter for the response's step.
fn fill(vehicle: &Vehicle, response: &Response, weighting: Weighting, assessment: &mut Assessment) {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        fn wide(vehicle: &Vehicle, response: &Response, weighting: Weighting, a: &mut Assessment) {
            fill_inline(vehicle, response, weighting, a)
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, as checked on the line above.
            return unsafe { wide(vehicle, response, weighting, assessment) };
        }
    }
    fill_inline(vehicle, response, weighting, assessment)
}

/// The Wk filter at the response's step, and at its tail's when it has one.
type Weighting<'a> = (&'a WkFilter, Option<&'a WkFilter>);

#[inline(always)]
fn fill_inline(vehicle: &Vehicle, r: &Response, weighting: Weighting, a: &mut Assessment) {
    let mut scan = tyre::load_series(
        vehicle,
        r,
        &mut a.front_tyre_load_n,
        &mut a.rear_tyre_load_n,
    );
    if let Some(forces) = &r.forces {
        // The non-linear run knows its tyre loads (a tyre table is not the linear rate).
        a.front_tyre_load_n.clone_from(&forces.front.tyre_load_n);
        a.rear_tyre_load_n.clone_from(&forces.rear.tyre_load_n);
        scan.front_load = tyre::extremes(&a.front_tyre_load_n);
        scan.rear_load = tyre::extremes(&a.rear_tyre_load_n);
    }
    a.safety = safety::assess_scanned(vehicle, r, &a.front_tyre_load_n, &a.rear_tyre_load_n, &scan);
    let sums = match (weighting, &r.tail) {
        ((fine, Some(coarse)), Some(tail)) => fine.weigh_two_rate_inline(
            coarse,
            &r.vertical_acceleration_mps2,
            tail.from,
            tail.ratio,
            &mut a.weighted_acceleration_mps2,
        ),
        ((fine, _), _) => fine.weigh_inline(
            &r.vertical_acceleration_mps2,
            &mut a.weighted_acceleration_mps2,
        ),
    };
    a.comfort = sums.comfort(&r.t_s, r.time_step_s);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::contact::TyreContact;
    use crate::model::road::bump::{Bump, ProfileMode};
    use crate::model::scenario::Scenario;

    #[test]
    fn the_wide_vector_build_rounds_exactly_like_the_portable_one() {
        for contact in TyreContact::ALL {
            let mut scenario = Scenario::new(
                crate::presets::vehicle("D").unwrap(),
                Bump::Circular {
                    length_m: 0.9,
                    height_m: 0.1,
                },
                ProfileMode::Exact,
                50.0,
            );
            scenario.tyre_contact = contact;
            let mut simulator = Simulator::new();
            let response = simulator.simulate(&scenario).unwrap();
            let dispatched = simulator.assess(&scenario.vehicle, &response);
            let mut portable = Assessment::default();
            let weighting = WkFilter::new(response.time_step_s);
            fill_inline(
                &scenario.vehicle,
                &response,
                (&weighting, None),
                &mut portable,
            );
            assert_eq!(dispatched, portable, "{contact:?}");
            assert!(dispatched.safety.any_airborne());
        }
    }
}
