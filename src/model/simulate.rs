//! The simulator: a [`Scenario`] in, a [`Response`] out.
//!
//! The half-car model is linear, so it is integrated exactly: the matrix exponential of an
//! augmented matrix gives the discrete-time system for a road input that varies linearly between
//! samples (first-order hold, as scipy's `cont2discrete(..., method="foh")`). The only error left
//! is the piecewise-linear reading of the road between samples.

use std::cell::RefCell;
use std::collections::HashMap;
use std::sync::Arc;

use nalgebra::SMatrix;
use serde::Serialize;

use crate::error::{Error, Result, at_least, num, require_finite, require_positive};
use crate::model::bump::{Bump, ProfileMode, RoadProfile};
use crate::model::comfort::WkFilter;
use crate::model::contact::{ContactEvent, TyreContact, Unilateral};
use crate::model::filter::AppliedLowpass;
use crate::model::halfcar::{
    HalfCar, INPUTS, InputMatrix, STATES, Signal, State, StateMatrix, TRACKED, TrackedMatrix,
};
use crate::model::metrics::{self, Oscillation, Peaks};
use crate::model::vehicle::Vehicle;

/// Distance from the front wheel to the bump when the simulation starts, at rest (m).
pub const LEAD_IN_M: f64 = 1.0;
/// Time simulated after the rear wheel leaves the bump (s).
pub const SETTLE_S: f64 = 3.0;
/// Time step used unless the bump demands a finer one (s).
pub const DEFAULT_TIME_STEP_S: f64 = 1e-3;
/// Finest time step accepted when one is given (s). The automatic step may go lower for a short
/// feature at high speed, where the sample limit then refuses the run with advice.
pub const MIN_TIME_STEP_S: f64 = 1e-6;
/// A wheel's passage over the bump is resolved by at least this many time steps.
pub const MIN_STEPS_ON_BUMP: f64 = 200.0;
/// Highest speed accepted (km/h).
pub const MAX_SPEED_KMH: f64 = 300.0;
/// Largest number of samples a scenario may need: about 2 M samples of seven signals is the
/// point where memory (≈ 110 MB) rather than physics becomes the limit.
pub const MAX_SAMPLES: usize = 2_000_000;

/// Everything that defines one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The bump.
    pub bump: Bump,
    /// How the bump is turned into a road input.
    pub profile: ProfileMode,
    /// Whether the road input is seen through the tyre (rigid-circle enveloping with the
    /// vehicle's `tyre_radius_m`) rather than by a point contact (the paper's model, the default).
    pub enveloping: bool,
    /// Constant forward speed (m/s).
    pub speed_mps: f64,
    /// Time step (s); `None` chooses one (see [`Scenario::time_step_s`]).
    pub time_step_s: Option<f64>,
    /// The tyre model: the paper's linear tyre (the default) or one that cannot pull.
    pub tyre_contact: TyreContact,
}

/// Checks a speed in km/h: above 0 and at most [`MAX_SPEED_KMH`], the upper end included
/// whatever unit the speed was typed in (300 km/h arrives as 300.00000000000006 after its trip
/// through m/s). `field` names the option or key in the message.
pub fn check_speed_kmh(field: &str, kmh: f64) -> Result<()> {
    require_positive(field, kmh, "km/h")?;
    if !crate::error::at_most(kmh, MAX_SPEED_KMH) {
        return Err(Error::input(
            field,
            format!(
                "{} km/h is not allowed; the speed must be above 0 and at most {MAX_SPEED_KMH} km/h",
                crate::error::num(kmh)
            ),
        ));
    }
    Ok(())
}

/// Converts km/h to m/s.
pub fn kmh_to_mps(kmh: f64) -> f64 {
    kmh / 3.6
}

/// Converts m/s to km/h.
pub fn mps_to_kmh(mps: f64) -> f64 {
    mps * 3.6
}

impl Scenario {
    /// A scenario with the chosen time step left automatic.
    pub fn new(vehicle: Vehicle, bump: Bump, profile: ProfileMode, speed_kmh: f64) -> Self {
        Scenario {
            vehicle,
            bump,
            profile,
            enveloping: false,
            speed_mps: kmh_to_mps(speed_kmh),
            time_step_s: None,
            tyre_contact: TyreContact::Linear,
        }
    }

    /// Speed in km/h.
    pub fn speed_kmh(&self) -> f64 {
        mps_to_kmh(self.speed_mps)
    }

    /// Checks the speed: positive and at most [`MAX_SPEED_KMH`].
    pub fn validate_speed(speed_mps: f64) -> Result<()> {
        check_speed_kmh("speed", mps_to_kmh(speed_mps))
    }

    /// Checks every input; the first problem found is returned.
    pub fn validate(&self) -> Result<()> {
        self.vehicle.validate()?;
        self.bump.validate()?;
        self.profile.validate()?;
        Self::validate_speed(self.speed_mps)?;
        let profile = self.road_profile()?;
        self.timing(profile.as_ref()).map(|_| ())
    }

    /// The time step this scenario runs at (s).
    ///
    /// Without an explicit step: 1 ms, halved until a wheel's passage over the bump, and over
    /// its shortest feature ([`RoadProfile::shortest_feature_m`], a flat-top's ramp), spans at
    /// least 200 steps. Halving (rather than dividing by an arbitrary factor) keeps the number of
    /// distinct steps small, so scenarios that differ only in speed share discretizations.
    pub fn time_step_s(&self) -> Result<f64> {
        Ok(self.run_timing()?.time_step_s)
    }

    /// The time step, the number of samples and the wheel events of this run, checked as
    /// [`Scenario::validate`] checks them; what a run will cost is known before it is simulated.
    pub fn run_timing(&self) -> Result<Timing> {
        let profile = self.road_profile()?;
        self.timing(profile.as_ref())
    }

    fn timing(&self, profile: &dyn RoadProfile) -> Result<Timing> {
        Self::validate_speed(self.speed_mps)?;
        let v = self.speed_mps;
        let on_bump_s = profile.extent_m() / v;
        let feature_s = profile.shortest_feature_m().min(profile.extent_m()) / v;
        let coarsest = feature_s / MIN_STEPS_ON_BUMP;
        let time_step_s = match self.time_step_s {
            Some(dt) => {
                require_finite("time step", dt)?;
                if !at_least(dt, MIN_TIME_STEP_S) {
                    return Err(Error::input(
                        "time step",
                        format!(
                            "{} ms is not allowed; the step must be at least {} ms",
                            num(dt * 1e3),
                            num(MIN_TIME_STEP_S * 1e3)
                        ),
                    ));
                }
                if dt > coarsest * (1.0 + 1e-12) {
                    let over = if feature_s < on_bump_s {
                        format!(
                            "takes {} ms over the bump's shortest feature",
                            num(feature_s * 1e3)
                        )
                    } else {
                        format!("is on the bump for {} ms", num(on_bump_s * 1e3))
                    };
                    return Err(Error::input(
                        "time step",
                        format!(
                            "{} ms is too coarse for this bump and speed; a wheel {over}, so the step must be at most {} ms",
                            num(dt * 1e3),
                            num(coarsest * 1e3),
                        ),
                    ));
                }
                dt
            }
            None => automatic_step(coarsest),
        };
        let front_on_s = LEAD_IN_M / v;
        let rear_on_s = (LEAD_IN_M + self.vehicle.wheelbase_m) / v;
        let rear_off_s = rear_on_s + on_bump_s;
        let end_s = rear_off_s + SETTLE_S;
        let steps = (end_s / time_step_s).ceil();
        if steps.is_nan() || steps >= MAX_SAMPLES as f64 {
            return Err(Error::input(
                "time step",
                format!(
                    "this scenario needs {} samples of {} ms, more than the limit of {MAX_SAMPLES}; {}",
                    num(steps),
                    num(time_step_s * 1e3),
                    self.what_would_fit(profile, end_s, coarsest)
                ),
            ));
        }
        Ok(Timing {
            time_step_s,
            samples: steps as usize + 1,
            events: WheelEvents {
                front_on_s,
                front_off_s: front_on_s + on_bump_s,
                rear_on_s,
                rear_off_s,
            },
        })
    }

    /// Advice for a scenario over [`MAX_SAMPLES`] that names only what the tool accepts: a
    /// coarser step that is still fine enough, or the speeds (tried from 1 to 300 km/h, with
    /// the automatic step) at which this bump and vehicle fit.
    fn what_would_fit(&self, profile: &dyn RoadProfile, end_s: f64, coarsest: f64) -> String {
        let needed = end_s / (MAX_SAMPLES as f64 - 1.0);
        if self.time_step_s.is_some() && needed <= coarsest {
            return format!(
                "a time step from {} ms to {} ms fits",
                num(needed * 1e3),
                num(coarsest * 1e3)
            );
        }
        let distance_m = LEAD_IN_M + self.vehicle.wheelbase_m + profile.extent_m();
        let feature_m = profile.shortest_feature_m().min(profile.extent_m());
        let fits = |kmh: f64| {
            let v = kmh_to_mps(kmh);
            let dt = automatic_step(feature_m / v / MIN_STEPS_ON_BUMP);
            ((distance_m / v + SETTLE_S) / dt).ceil() < MAX_SAMPLES as f64
        };
        // The whole km/h nearest the requested speed that fits, and the unbroken run of
        // whole km/h around it that fit too.
        let requested = self.speed_kmh().round().clamp(1.0, MAX_SPEED_KMH);
        let nearest = (0..MAX_SPEED_KMH as u32)
            .map(f64::from)
            .flat_map(|d| [requested - d, requested + d])
            .find(|&kmh| (1.0..=MAX_SPEED_KMH).contains(&kmh) && fits(kmh));
        match nearest {
            Some(kmh) => {
                let mut low = kmh;
                while low > 1.0 && fits(low - 1.0) {
                    low -= 1.0;
                }
                let mut high = kmh;
                while high < MAX_SPEED_KMH && fits(high + 1.0) {
                    high += 1.0;
                }
                format!(
                    "with the automatic time step, speeds from {} km/h to {} km/h fit",
                    num(low),
                    num(high)
                )
            }
            None => format!(
                "the bump's shortest feature ({} m) is too short to follow over a whole run at any speed; lengthen it",
                num(feature_m)
            ),
        }
    }
}

/// The automatic time step: 1 ms, halved until it is at most `coarsest` (and never below
/// [`MIN_TIME_STEP_S`] / 2, where the sample limit refuses the run anyway).
fn automatic_step(coarsest: f64) -> f64 {
    let mut dt = DEFAULT_TIME_STEP_S;
    while dt > coarsest && dt >= MIN_TIME_STEP_S {
        dt /= 2.0;
    }
    dt
}

/// How a scenario is sampled (see [`Scenario::run_timing`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// The time step (s).
    pub time_step_s: f64,
    /// Samples in the run, the one at t = 0 included.
    pub samples: usize,
    /// When each wheel meets and leaves the bump.
    pub events: WheelEvents,
}

/// When each wheel meets and leaves the bump (s from the start of the run).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct WheelEvents {
    /// Front wheel reaches the bump.
    pub front_on_s: f64,
    /// Front wheel leaves the bump.
    pub front_off_s: f64,
    /// Rear wheel reaches the bump.
    pub rear_on_s: f64,
    /// Rear wheel leaves the bump.
    pub rear_off_s: f64,
}

/// The simulated response: time series of the four signals and the road under each wheel,
/// sampled every `time_step_s` from t = 0 (at rest, front wheel [`LEAD_IN_M`] before the bump).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Response {
    /// Sample spacing (s).
    pub time_step_s: f64,
    /// Sample times (s).
    pub t_s: Vec<f64>,
    /// Vertical acceleration at the centre of gravity (m/s²).
    pub vertical_acceleration_mps2: Vec<f64>,
    /// Pitch angle, positive nose-down (deg).
    pub pitch_deg: Vec<f64>,
    /// Front suspension compression, positive when compressed (m).
    pub front_compression_m: Vec<f64>,
    /// Rear suspension compression, positive when compressed (m).
    pub rear_compression_m: Vec<f64>,
    /// Road height under the front wheel (m).
    pub road_front_m: Vec<f64>,
    /// Road height under the rear wheel (m).
    pub road_rear_m: Vec<f64>,
    /// Bounce z_s of the centre of gravity from static equilibrium, up (m). With the
    /// compressions and the pitch it places the wheels, and so gives the tyre loads (see
    /// [`crate::model::assess`]).
    pub bounce_m: Vec<f64>,
    /// The tyre model the run used.
    pub tyre_contact: TyreContact,
    /// With the unilateral tyre, every instant a wheel left or regained the road, in time
    /// order (empty with the linear tyre).
    pub contact_events: Vec<ContactEvent>,
    /// When the wheels meet and leave the bump.
    pub events: WheelEvents,
    /// The paper's Table 2 maxima, with their times.
    pub peaks: Peaks,
    /// Oscillation peak count and settling time.
    pub oscillation: Oscillation,
    /// The low-pass applied to the vertical acceleration, if any (see
    /// [`Response::apply_lowpass`]); `None` as simulated.
    pub lowpass: Option<AppliedLowpass>,
}

impl Response {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when there are no samples (never for a response from [`simulate`]).
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// Checks that every simulated sample, peak and oscillation figure is a finite number; the
    /// error names the signal.
    pub fn check_finite(&self) -> Result<()> {
        self.check_finite_series()?;
        crate::finite::ensure_finite("the peaks", &self.peaks)?;
        crate::finite::ensure_finite("the oscillation count", &self.oscillation)
    }

    /// [`Response::check_finite`] for the series alone (the simulator checks them before it
    /// takes the peaks).
    fn check_finite_series(&self) -> Result<()> {
        for (name, series) in [
            ("vertical acceleration", &self.vertical_acceleration_mps2),
            ("pitch", &self.pitch_deg),
            ("front compression", &self.front_compression_m),
            ("rear compression", &self.rear_compression_m),
            ("bounce", &self.bounce_m),
        ] {
            // An OR over the whole series rather than a search that stops early: it
            // vectorizes, and a finite run (the only common case) reads every sample anyway.
            if series.iter().fold(false, |bad, v| bad | !v.is_finite()) {
                return crate::finite::ensure_finite_series(
                    &format!("the simulated {name}"),
                    series,
                );
            }
        }
        Ok(())
    }

    /// The series of one signal.
    pub fn signal(&self, signal: Signal) -> &[f64] {
        match signal {
            Signal::VerticalAcceleration => &self.vertical_acceleration_mps2,
            Signal::Pitch => &self.pitch_deg,
            Signal::FrontCompression => &self.front_compression_m,
            Signal::RearCompression => &self.rear_compression_m,
        }
    }
}

/// Samples per block of the free response (see [`Discretization::run`]).
pub const FREE_BLOCK: usize = 32;
const LIFTED_ROWS: usize = TRACKED * FREE_BLOCK;

/// The discrete-time half-car for one time step:
/// `x[k+1] = Φ x[k] + Γ₀ u[k] + Γ₁ u[k+1]`, `y[k] = C x[k]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Discretization {
    /// Time step (s).
    pub time_step_s: f64,
    /// State transition Φ = e^{A·dt}.
    pub phi: StateMatrix,
    /// Weight of the input at the start of the step.
    pub gamma0: InputMatrix,
    /// Weight of the input at the end of the step.
    pub gamma1: InputMatrix,
    /// Output matrix C: rows in [`Signal`] order, then the bounce z_s.
    pub output: TrackedMatrix,
    /// Outputs of a block of [`FREE_BLOCK`] samples of free motion, `C Φʲ` for j = 0..B,
    /// signal-major: row `signal·B + j`.
    free_outputs: SMatrix<f64, LIFTED_ROWS, STATES>,
    /// Φ^B, the transition over one block.
    free_phi: StateMatrix,
}

const AUGMENTED: usize = STATES + 2 * INPUTS;

impl Discretization {
    /// Exact first-order-hold discretization of the half-car.
    ///
    /// With `u(t) = u[k] + (u[k+1] − u[k])·τ` on the step (τ ∈ [0, 1]), the augmented system
    /// `d/dτ [x; u; Δu] = [[A·dt, B·dt, 0], [0, 0, I], [0, 0, 0]] · [x; u; Δu]` is autonomous,
    /// and its exponential holds Φ, Γ₁' (weight of `u[k]`) and Γ₂' (weight of Δu). Then
    /// Γ₀ = Γ₁' − Γ₂' and Γ₁ = Γ₂'.
    ///
    /// The exponent is checked first (`check_exponent`) and the result after, so that a
    /// vehicle and step whose motion cannot be resolved is an error, never an endless
    /// computation or a NaN.
    pub fn new(halfcar: &HalfCar, time_step_s: f64) -> Result<Self> {
        let (a, b) = halfcar.state_space();
        let mut m = SMatrix::<f64, AUGMENTED, AUGMENTED>::zeros();
        m.fixed_view_mut::<STATES, STATES>(0, 0)
            .copy_from(&(a * time_step_s));
        m.fixed_view_mut::<STATES, INPUTS>(0, STATES)
            .copy_from(&(b * time_step_s));
        m.fixed_view_mut::<INPUTS, INPUTS>(STATES, STATES + INPUTS)
            .fill_with_identity();
        check_exponent(m.as_slice(), AUGMENTED, time_step_s)?;
        let e = m.exp();
        check_exponential(e.as_slice())?;
        let phi: StateMatrix = e.fixed_view::<STATES, STATES>(0, 0).into_owned();
        let g1: InputMatrix = e.fixed_view::<STATES, INPUTS>(0, STATES).into_owned();
        let g2: InputMatrix = e
            .fixed_view::<STATES, INPUTS>(0, STATES + INPUTS)
            .into_owned();
        let output = halfcar.tracked_matrix(&a);

        let mut free_outputs = SMatrix::<f64, LIFTED_ROWS, STATES>::zeros();
        let mut power = StateMatrix::identity();
        for j in 0..FREE_BLOCK {
            let rows = output * power;
            for signal in 0..TRACKED {
                free_outputs.set_row(signal * FREE_BLOCK + j, &rows.row(signal));
            }
            power = phi * power;
        }
        check_exponential(free_outputs.as_slice())?;
        Ok(Discretization {
            time_step_s,
            phi,
            gamma0: g1 - g2,
            gamma1: g2,
            output,
            free_outputs,
            free_phi: power,
        })
    }

    /// Runs the discrete system from the state `x0` over the sampled road inputs and returns the
    /// tracked series: one `Vec` per [`Signal`], then the bounce z_s.
    /// `road_front` and `road_rear` have equal lengths.
    ///
    /// Three phases, the same equations throughout: at rest before any input (the outputs are
    /// exactly zero), the forced motion sample by sample, and once the road is flat again the
    /// free motion in blocks of [`FREE_BLOCK`] samples, each block's outputs one matrix product
    /// `[C; CΦ; …; CΦ^{B−1}]·x` and the state advanced by Φ^B. The blocks do a quarter of the
    /// arithmetic of single steps and give the same numbers up to rounding.
    pub fn run(&self, x0: State, road_front: &[f64], road_rear: &[f64]) -> [Vec<f64>; TRACKED] {
        let mut outputs = Default::default();
        self.run_into(x0, road_front, road_rear, &mut outputs);
        outputs
    }

    /// [`Discretization::run`] into existing buffers, which are cleared first.
    pub fn run_into(
        &self,
        x0: State,
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
    ) {
        with_wide_vectors(|| self.run_into_inline(x0, road_front, road_rear, outputs));
    }

    #[inline(always)]
    fn run_into_inline(
        &self,
        x0: State,
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
    ) {
        assert_eq!(
            road_front.len(),
            road_rear.len(),
            "one road sample per wheel and time"
        );
        let n = road_front.len();
        for series in outputs.iter_mut() {
            series.clear();
            series.reserve(n);
        }
        let first_input = first_nonzero(road_front).min(first_nonzero(road_rear));
        let flat_from = flat_after(road_front).max(flat_after(road_rear));
        // Matrix–vector products are written as plain loops over column-major slices
        // (`accumulate`) so that they inline into the AVX2 build.
        let (phi, gamma0, gamma1) = (
            self.phi.as_slice(),
            self.gamma0.as_slice(),
            self.gamma1.as_slice(),
        );

        // At rest until the step that ends on the first input sample (Γ₁ feeds u[k+1]).
        let start = if x0.iter().all(|&v| v == 0.0) {
            first_input.saturating_sub(1)
        } else {
            0
        };
        for series in outputs.iter_mut() {
            series.resize(start, 0.0);
        }
        let mut x: [f64; STATES] = x0.into();
        let mut k = start;
        while k < flat_from {
            self.push_outputs(&x, outputs);
            let u0 = [road_front[k], road_rear[k]];
            let u1 = if k + 1 < n {
                [road_front[k + 1], road_rear[k + 1]]
            } else {
                [0.0; INPUTS]
            };
            let mut next = [0.0; STATES];
            accumulate(&mut next, phi, &x);
            accumulate(&mut next, gamma0, &u0);
            accumulate(&mut next, gamma1, &u1);
            x = next;
            k += 1;
        }
        let (lifted, free_phi) = (self.free_outputs.as_slice(), self.free_phi.as_slice());
        while k + FREE_BLOCK <= n {
            for (signal, series) in outputs.iter_mut().enumerate() {
                // Small enough to live in vector registers while the columns are summed.
                let mut block = [0.0; FREE_BLOCK];
                for (c, &xc) in x.iter().enumerate() {
                    let start = c * LIFTED_ROWS + signal * FREE_BLOCK;
                    for (y, &m) in block.iter_mut().zip(&lifted[start..start + FREE_BLOCK]) {
                        *y += m * xc;
                    }
                }
                series.extend_from_slice(&block);
            }
            let mut next = [0.0; STATES];
            accumulate(&mut next, free_phi, &x);
            x = next;
            k += FREE_BLOCK;
        }
        while k < n {
            self.push_outputs(&x, outputs);
            let mut next = [0.0; STATES];
            accumulate(&mut next, phi, &x);
            x = next;
            k += 1;
        }
    }

    #[inline(always)]
    fn push_outputs(&self, x: &[f64; STATES], outputs: &mut [Vec<f64>; TRACKED]) {
        let mut y = [0.0; TRACKED];
        accumulate(&mut y, self.output.as_slice(), x);
        for (series, value) in outputs.iter_mut().zip(y) {
            series.push(value);
        }
    }
}

/// Largest 1-norm of an exponent `A·dt` handed to the matrix exponential.
///
/// nalgebra's `exp` scales the matrix down by 2^s until its norm is small, then squares s
/// times; for a norm near 10⁴⁰ and above the scaling count overflows and the loop runs for
/// ever. Far below that, each squaring also loses accuracy. With the vehicle parameters inside
/// their plausibility bounds ([`crate::PARAMETERS`]) and the default step of 1 ms, the norm
/// stays below about 2·10⁵; a coarser step set by hand for a slow crossing of a long bump can
/// exceed this limit, and is then refused with the step that would do.
pub const MAX_EXPONENT_NORM: f64 = 1e6;

/// Checks an exponent (a column-major `n × n` matrix `A·dt`, augmented) before its
/// exponential is taken: every entry finite and the 1-norm at most [`MAX_EXPONENT_NORM`].
pub(crate) fn check_exponent(matrix: &[f64], n: usize, time_step_s: f64) -> Result<()> {
    let mut norm: f64 = 0.0;
    for column in matrix.chunks_exact(n) {
        let sum: f64 = column.iter().map(|v| v.abs()).sum();
        if !sum.is_finite() {
            return Err(Error::numerical(
                "the vehicle's equations of motion hold a number that is not finite; check its parameters",
            ));
        }
        norm = norm.max(sum);
    }
    if norm > MAX_EXPONENT_NORM {
        let at_most_s = time_step_s * MAX_EXPONENT_NORM / norm;
        return Err(Error::input(
            "time step",
            format!(
                "{} ms is too coarse for this vehicle's fastest motion (its equations over one step have norm {}, more than {}); use a time step of at most {} ms",
                crate::error::num(time_step_s * 1e3),
                crate::error::num(norm),
                crate::error::num(MAX_EXPONENT_NORM),
                crate::error::num(at_most_s * 1e3),
            ),
        ));
    }
    Ok(())
}

/// Checks the result of a matrix exponential: every entry finite.
pub(crate) fn check_exponential(matrix: &[f64]) -> Result<()> {
    if matrix.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::numerical(
            "the discrete-time model of this vehicle and time step is not finite; check the vehicle's parameters",
        ))
    }
}

/// Runs `work` compiled for AVX2 where the CPU has it, portable code elsewhere.
///
/// The simulation is dense small matrix–vector products and scans over long series, so vector
/// width is most of its speed. `work` must be `#[inline(always)]` all the way down for the
/// wide build to reach it. Both builds round identically: Rust never contracts `a·b + c` into
/// a fused multiply–add on its own, and AVX2 alone changes only how many lanes run at once.
#[inline(always)]
fn with_wide_vectors<T>(work: impl FnOnce() -> T) -> T {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "avx2")]
        fn wide<T>(work: impl FnOnce() -> T) -> T {
            work()
        }
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2, as checked on the line above.
            return unsafe { wide(work) };
        }
    }
    work()
}

/// `acc += M·x` for a column-major matrix M with `R` rows and `x.len()` columns.
#[inline(always)]
fn accumulate<const R: usize>(acc: &mut [f64; R], matrix: &[f64], x: &[f64]) {
    debug_assert_eq!(matrix.len(), R * x.len());
    for (column, &xc) in matrix.chunks_exact(R).zip(x) {
        for (a, &m) in acc.iter_mut().zip(column) {
            *a += m * xc;
        }
    }
}

/// Index of the first non-zero sample, or the length when there is none.
fn first_nonzero(values: &[f64]) -> usize {
    values
        .iter()
        .position(|&v| v != 0.0)
        .unwrap_or(values.len())
}

/// Index after the last non-zero sample (0 when there is none). Scans from the end in chunks,
/// since the flat stretch after the bump is most of a run.
fn flat_after(values: &[f64]) -> usize {
    const CHUNK: usize = 16;
    let mut end = values.len();
    while end > 0 {
        let start = end.saturating_sub(CHUNK);
        let chunk = &values[start..end];
        if chunk.iter().fold(false, |any, &v| any | (v != 0.0)) {
            return start + chunk.iter().rposition(|&v| v != 0.0).map_or(0, |i| i + 1);
        }
        end = start;
    }
    0
}

/// Runs scenarios and keeps the discretization of each (vehicle, time step) it has seen, so
/// that a sweep over speed or bump size computes each matrix exponential once.
#[derive(Debug, Default)]
pub struct Simulator {
    cache: HashMap<CacheKey, Arc<Discretization>>,
    /// The unilateral-tyre model per (vehicle, time step), built on first use.
    unilateral: HashMap<CacheKey, Arc<Unilateral>>,
    /// The Wk filter of the last time step assessed.
    weighting: Option<WkFilter>,
    /// The longest time axis built so far and its step, copied rather than recomputed.
    time_axis: (f64, Vec<f64>),
}

type CacheKey = ([u64; crate::model::vehicle::PARAMETERS.len()], u64);

impl Simulator {
    /// Entries kept before the cache is emptied and refilled; a sweep over one parameter of
    /// four vehicles stays far below this.
    const CACHE_LIMIT: usize = 4096;

    /// An empty simulator.
    pub fn new() -> Self {
        Self::default()
    }

    /// The discretization for a vehicle and time step, computed once per pair.
    pub fn discretization(
        &mut self,
        vehicle: &Vehicle,
        time_step_s: f64,
    ) -> Result<Arc<Discretization>> {
        let key = (
            vehicle.parameter_values().map(f64::to_bits),
            time_step_s.to_bits(),
        );
        if let Some(found) = self.cache.get(&key) {
            return Ok(found.clone());
        }
        if self.cache.len() >= Self::CACHE_LIMIT {
            self.cache.clear();
        }
        let made = Arc::new(Discretization::new(&HalfCar::new(vehicle), time_step_s)?);
        self.cache.insert(key, made.clone());
        Ok(made)
    }

    /// The unilateral-tyre model for a vehicle and time step, built once per pair.
    pub fn unilateral(&mut self, vehicle: &Vehicle, time_step_s: f64) -> Result<Arc<Unilateral>> {
        let key = (
            vehicle.parameter_values().map(f64::to_bits),
            time_step_s.to_bits(),
        );
        if let Some(found) = self.unilateral.get(&key) {
            return Ok(found.clone());
        }
        if self.unilateral.len() >= Self::CACHE_LIMIT {
            self.unilateral.clear();
        }
        let made = Arc::new(Unilateral::new(vehicle, time_step_s)?);
        self.unilateral.insert(key, made.clone());
        Ok(made)
    }

    /// The ISO 2631-1 Wk filter for a time step, kept while the step stays the same.
    pub fn weighting(&mut self, time_step_s: f64) -> &WkFilter {
        if self
            .weighting
            .as_ref()
            .is_none_or(|filter| filter.time_step_s() != time_step_s)
        {
            self.weighting = Some(WkFilter::new(time_step_s));
        }
        self.weighting.as_ref().expect("set above")
    }

    /// Simulates one scenario.
    pub fn simulate(&mut self, scenario: &Scenario) -> Result<Response> {
        let mut response = Response::default();
        self.simulate_into(scenario, &mut response)?;
        Ok(response)
    }

    /// Simulates one scenario into an existing response, reusing its buffers: a sweep that
    /// keeps one `Response` allocates nothing per scenario. On an input error `response` is
    /// untouched; when the motion comes out non-finite (which the parameter bounds are there to
    /// prevent) it is emptied and the error says which signal failed.
    pub fn simulate_into(&mut self, scenario: &Scenario, response: &mut Response) -> Result<()> {
        scenario.vehicle.validate()?;
        let profile = scenario.road_profile()?;
        let timing = scenario.timing(profile.as_ref())?;
        let dt = timing.time_step_s;
        let discretization = self.discretization(&scenario.vehicle, dt)?;

        let v = scenario.speed_mps;
        let wheelbase = scenario.vehicle.wheelbase_m;
        let r = response;
        let (axis_step, axis) = &mut self.time_axis;
        if *axis_step != dt || axis.len() < timing.samples {
            // k / rate rather than k · dt: for the default steps (1 ms / 2^j) the rate is an
            // exact integer, so every time stamp is correctly rounded (0.35, not 0.35000000000000003).
            let rate = 1.0 / dt;
            *axis_step = dt;
            axis.clear();
            axis.extend((0..timing.samples).map(|k| k as f64 / rate));
        }
        r.t_s.clear();
        r.t_s.extend_from_slice(&axis[..timing.samples]);
        // Distance travelled past the bump's start: front wheel s = v·t − L0, the rear wheel
        // one wheelbase (wheelbase/v seconds) behind.
        sample_road(profile.as_ref(), &r.t_s, v, LEAD_IN_M, &mut r.road_front_m);
        sample_road(
            profile.as_ref(),
            &r.t_s,
            v,
            LEAD_IN_M + wheelbase,
            &mut r.road_rear_m,
        );

        let mut outputs = [
            std::mem::take(&mut r.vertical_acceleration_mps2),
            std::mem::take(&mut r.pitch_deg),
            std::mem::take(&mut r.front_compression_m),
            std::mem::take(&mut r.rear_compression_m),
            std::mem::take(&mut r.bounce_m),
        ];
        r.contact_events.clear();
        r.tyre_contact = scenario.tyre_contact;
        match scenario.tyre_contact {
            TyreContact::Linear => discretization.run_into(
                State::zeros(),
                &r.road_front_m,
                &r.road_rear_m,
                &mut outputs,
            ),
            TyreContact::Unilateral => self.unilateral(&scenario.vehicle, dt)?.run_into(
                &r.t_s,
                &r.road_front_m,
                &r.road_rear_m,
                &mut outputs,
                &mut r.contact_events,
            ),
        }
        [
            r.vertical_acceleration_mps2,
            r.pitch_deg,
            r.front_compression_m,
            r.rear_compression_m,
            r.bounce_m,
        ] = outputs;

        if let Err(error) = r.check_finite_series() {
            *r = Response::default();
            return Err(error);
        }
        r.time_step_s = dt;
        r.events = timing.events;
        r.lowpass = None;
        let peaks = Peaks {
            vertical_acceleration: metrics::max_abs(&r.t_s, &r.vertical_acceleration_mps2),
            pitch: metrics::max_abs(&r.t_s, &r.pitch_deg),
            front_compression: metrics::max(&r.t_s, &r.front_compression_m),
            rear_compression: metrics::max(&r.t_s, &r.rear_compression_m),
        };
        r.oscillation = metrics::oscillation_with_peak(
            &r.t_s,
            &r.vertical_acceleration_mps2,
            peaks.vertical_acceleration.value,
            &timing.events,
        );
        r.peaks = peaks;

        Ok(())
    }
}

/// The road height under a wheel that is `behind_m` short of the bump at t = 0. Only the
/// samples where the wheel can be on the bump are evaluated; the road is flat elsewhere.
fn sample_road(
    profile: &dyn RoadProfile,
    t_s: &[f64],
    speed_mps: f64,
    behind_m: f64,
    heights: &mut Vec<f64>,
) {
    heights.clear();
    heights.resize(t_s.len(), 0.0);
    let dt = t_s.get(1).copied().unwrap_or(1.0);
    // One sample of margin each side; `height_m` is zero off the bump anyway.
    let first = ((behind_m / speed_mps / dt).floor() as usize).saturating_sub(1);
    let last =
        (((behind_m + profile.extent_m()) / speed_mps / dt).ceil() as usize + 1).min(t_s.len());
    for k in first.min(last)..last {
        heights[k] = profile.height_m(speed_mps * t_s[k] - behind_m);
    }
}

thread_local! {
    static SIMULATOR: RefCell<Simulator> = RefCell::new(Simulator::new());
}

/// Simulates one scenario, reusing this thread's cache of discretizations.
pub fn simulate(scenario: &Scenario) -> Result<Response> {
    SIMULATOR.with(|simulator| simulator.borrow_mut().simulate(scenario))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::bump::CircularSegment;

    #[test]
    fn the_wide_vector_build_rounds_exactly_like_the_portable_one() {
        let vehicle = crate::presets::vehicle("D").unwrap();
        let d = Discretization::new(&HalfCar::new(&vehicle), 1e-3).unwrap();
        let g = CircularSegment::new(0.9, 0.1).unwrap();
        let front: Vec<f64> = (0..3001)
            .map(|k| g.height_at(k as f64 * 1e-3 * 8.0 - 1.0))
            .collect();
        let rear: Vec<f64> = (0..3001)
            .map(|k| g.height_at(k as f64 * 1e-3 * 8.0 - 3.7))
            .collect();
        let mut dispatched = Default::default();
        d.run_into(State::zeros(), &front, &rear, &mut dispatched);
        let mut portable = Default::default();
        d.run_into_inline(State::zeros(), &front, &rear, &mut portable);
        assert_eq!(dispatched, portable);
    }
}
