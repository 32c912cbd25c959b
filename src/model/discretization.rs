//! The exact discretization of the half-car: the matrix exponential of an augmented matrix gives
//! the discrete-time system for a road input that varies linearly between samples (first-order
//! hold, as scipy's `cont2discrete(..., method="foh")`). Here too: the guard on the exponent
//! that keeps the exponential finite and terminating, the one first-order-hold step shared with
//! the unilateral contact model ([`FohStep`]), and the run of the discrete system with its
//! AVX2 build.

use nalgebra::{Const, DimMin, SMatrix, SVector};

use crate::error::{Error, Result};
use crate::model::halfcar::{
    HalfCar, INPUTS, InputMatrix, STATES, State, StateMatrix, TRACKED, TrackedMatrix,
};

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
    /// Output matrix C: rows in [`Signal`](crate::model::halfcar::Signal) order, then the bounce z_s.
    pub output: TrackedMatrix,
    /// Outputs of a block of [`FREE_BLOCK`] samples of free motion, `C Φʲ` for j = 0..B,
    /// signal-major: row `signal·B + j`.
    free_outputs: Lifted,
    /// Φ^B, the transition over one block.
    free_phi: StateMatrix,
    /// Φʲ for j = 0..B, column-major: the state a few samples into a block of free motion,
    /// from which a coarse tail's fine samples are recomputed ([`crate::model::response::CoarseTail`]).
    pub(crate) powers: Box<[[f64; STATES * STATES]; FREE_BLOCK]>,
    /// The energy form P = blockdiag(K, M) of the free motion (`xᵀPx` is twice the stored and
    /// kinetic energy, which the dampers only take away), column-major.
    pub(crate) energy: [f64; STATES * STATES],
    /// P⁻¹ = blockdiag(K⁻¹, M⁻¹), column-major; `None` when K is singular.
    pub(crate) energy_inverse: Option<[f64; STATES * STATES]>,
}

const AUGMENTED: usize = STATES + 2 * INPUTS;

/// The lifted output matrix `[C; CΦ; …; CΦ^{B−1}]`, column-major, aligned to a cache line so
/// that each block of [`FREE_BLOCK`] rows is read in whole lines (an unaligned 64-byte load
/// straddles two).
#[derive(Debug, Clone, PartialEq)]
#[repr(align(64))]
struct Lifted([f64; LIFTED_ROWS * STATES]);

impl Discretization {
    /// Exact first-order-hold discretization of the half-car.
    ///
    /// With `u(t) = u[k] + (u[k+1] − u[k])·τ` on the step (τ ∈ [0, 1]), the augmented system
    /// `d/dτ [x; u; Δu] = [[A·dt, B·dt, 0], [0, 0, I], [0, 0, 0]] · [x; u; Δu]` is autonomous,
    /// and its exponential holds Φ, Γ₁' (weight of `u[k]`) and Γ₂' (weight of Δu). Then
    /// Γ₀ = Γ₁' − Γ₂' and Γ₁ = Γ₂'.
    ///
    /// The step is [`FohStep::checked`]: the exponent is checked first (its norm against
    /// [`MAX_EXPONENT_NORM`]) and
    /// the result after, so that a vehicle and step whose motion cannot be resolved is an error,
    /// never an endless computation or a NaN.
    pub fn new(halfcar: &HalfCar, time_step_s: f64) -> Result<Self> {
        let (a, b) = halfcar.state_space();
        let FohStep {
            phi,
            gamma0,
            gamma1,
        } = FohStep::<INPUTS>::checked::<AUGMENTED>(&a, &b, time_step_s)?;
        let output = halfcar.tracked_matrix(&a);

        let mut free_outputs = SMatrix::<f64, LIFTED_ROWS, STATES>::zeros();
        let mut power = StateMatrix::identity();
        let mut powers = Box::new([[0.0; STATES * STATES]; FREE_BLOCK]);
        for (j, stored) in powers.iter_mut().enumerate() {
            stored.copy_from_slice(power.as_slice());
            let rows = output * power;
            for signal in 0..TRACKED {
                free_outputs.set_row(signal * FREE_BLOCK + j, &rows.row(signal));
            }
            power = phi * power;
        }
        let (energy, energy_inverse) = energy_forms(halfcar);
        check_exponential(free_outputs.as_slice())?;
        let free_outputs = Lifted(
            free_outputs
                .as_slice()
                .try_into()
                .expect("the lifted matrix has rows × states entries"),
        );
        Ok(Discretization {
            time_step_s,
            phi,
            gamma0,
            gamma1,
            output,
            free_outputs,
            free_phi: power,
            powers,
            energy,
            energy_inverse,
        })
    }

    /// Runs the discrete system from the state `x0` over the sampled road inputs and returns the
    /// tracked series: one `Vec` per [`Signal`](crate::model::halfcar::Signal), then the bounce z_s.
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

    /// [`Discretization::run`] into existing buffers, which are cleared first; returns the work
    /// done (see [`RunWork`]).
    pub fn run_into(
        &self,
        x0: State,
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
    ) -> RunWork {
        // A plain function carrying the feature, with everything below it inlined: a closure
        // handed to `with_wide_vectors` is compiled on its own, without the feature, unless
        // it is inlined into the wide function, which the compiler does not do for a body
        // this large.
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                return unsafe { self.run_into_avx2(x0, road_front, road_rear, outputs) };
            }
        }
        self.run_into_inline(x0, road_front, road_rear, outputs)
    }

    /// [`Discretization::run_into`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn run_into_avx2(
        &self,
        x0: State,
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
    ) -> RunWork {
        self.run_into_inline(x0, road_front, road_rear, outputs)
    }

    #[inline(always)]
    fn run_into_inline(
        &self,
        x0: State,
        road_front: &[f64],
        road_rear: &[f64],
        outputs: &mut [Vec<f64>; TRACKED],
    ) -> RunWork {
        assert_eq!(
            road_front.len(),
            road_rear.len(),
            "one road sample per wheel and time"
        );
        let n = road_front.len();
        let first_input = first_nonzero(road_front).min(first_nonzero(road_rear));
        let flat_from = flat_after(road_front).max(flat_after(road_rear));
        // At rest until the step that ends on the first input sample (Γ₁ feeds u[k+1]).
        let start = if x0.iter().all(|&v| v == 0.0) {
            first_input.saturating_sub(1)
        } else {
            0
        };
        start_outputs(outputs, n, start);
        let mut x: [f64; STATES] = x0.into();
        let mut k = start;
        while k < flat_from {
            x = self.forced_step(&x, road_front, road_rear, k, outputs);
            k += 1;
        }
        let mut work = RunWork {
            forced_steps: k - start,
            ..RunWork::default()
        };
        self.free_inline(x, n - k, outputs, &mut work, None);
        work
    }

    /// The free motion (the road flat from here on) from the state `x`: `count` samples of
    /// each series appended, in blocks of [`FREE_BLOCK`] and single steps for the rest.
    /// Returns the state after the last sample; with `record`, the state at the start of each
    /// block (and of the single steps after the last) is pushed onto it.
    #[inline(always)]
    fn free_inline(
        &self,
        mut x: [f64; STATES],
        count: usize,
        outputs: &mut [Vec<f64>; TRACKED],
        work: &mut RunWork,
        mut record: Option<&mut Vec<[f64; STATES]>>,
    ) -> [f64; STATES] {
        let (lifted, free_phi) = (&self.free_outputs.0[..], self.free_phi.as_slice());
        let mut left = count;
        while left >= FREE_BLOCK {
            if let Some(states) = record.as_mut() {
                states.push(x);
            }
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
            left -= FREE_BLOCK;
            work.free_blocks += 1;
        }
        if let Some(states) = record {
            states.push(x);
        }
        let phi = self.phi.as_slice();
        for _ in 0..left {
            self.push_outputs(&x, outputs);
            let mut next = [0.0; STATES];
            accumulate(&mut next, phi, &x);
            x = next;
            work.free_steps += 1;
        }
        x
    }

    /// Appends `count` samples of the free motion (the road flat and both tyres on it) from the
    /// state `x` to each series: the unilateral tyre hands its run over to this once no wheel
    /// can leave the road again.
    pub(crate) fn free_into(
        &self,
        x: &State,
        count: usize,
        outputs: &mut [Vec<f64>; TRACKED],
    ) -> RunWork {
        let mut work = RunWork::default();
        let x: [f64; STATES] = (*x).into();
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            fn avx2(
                d: &Discretization,
                x: [f64; STATES],
                count: usize,
                outputs: &mut [Vec<f64>; TRACKED],
                work: &mut RunWork,
            ) {
                d.free_inline(x, count, outputs, work, None);
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                unsafe { avx2(self, x, count, outputs, &mut work) };
                return work;
            }
        }
        self.free_inline(x, count, outputs, &mut work, None);
        work
    }

    /// The run of a response with a coarse tail (see [`crate::model::response::CoarseTail`]):
    /// samples `0..from` as [`Discretization::run_into`] gives them, then, from the state at
    /// sample `from` (where the road under both wheels is flat), `tail + 1` samples of the free
    /// motion at the step of `coarse`, whose block-start states are recorded in `states`
    /// (cleared first). `road_front` and `road_rear` hold at least `from + 1` samples and are
    /// zero from `from − 1` on.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn run_two_rate_into(
        &self,
        coarse: &Discretization,
        road_front: &[f64],
        road_rear: &[f64],
        from: usize,
        tail: usize,
        outputs: &mut [Vec<f64>; TRACKED],
        states: &mut Vec<[f64; STATES]>,
    ) -> RunWork {
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            #[allow(clippy::too_many_arguments)]
            fn avx2(
                fine: &Discretization,
                coarse: &Discretization,
                road_front: &[f64],
                road_rear: &[f64],
                from: usize,
                tail: usize,
                outputs: &mut [Vec<f64>; TRACKED],
                states: &mut Vec<[f64; STATES]>,
            ) -> RunWork {
                fine.two_rate_inline(coarse, road_front, road_rear, from, tail, outputs, states)
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                return unsafe {
                    avx2(
                        self, coarse, road_front, road_rear, from, tail, outputs, states,
                    )
                };
            }
        }
        self.two_rate_inline(coarse, road_front, road_rear, from, tail, outputs, states)
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn two_rate_inline(
        &self,
        coarse: &Discretization,
        road_front: &[f64],
        road_rear: &[f64],
        from: usize,
        tail: usize,
        outputs: &mut [Vec<f64>; TRACKED],
        states: &mut Vec<[f64; STATES]>,
    ) -> RunWork {
        let (road_front, road_rear) = (&road_front[..from], &road_rear[..from]);
        let first_input = first_nonzero(road_front).min(first_nonzero(road_rear));
        let flat_from = flat_after(road_front).max(flat_after(road_rear));
        let start = first_input.saturating_sub(1);
        start_outputs(outputs, from + tail + 1, start);
        // Between the wheels (the front wheel off the bump, the rear one not yet on it) the
        // motion is free too: steps k with u[k] = u[k+1] = 0 under both wheels, in blocks.
        let front_off = flat_after(road_front);
        let rear_on = first_nonzero(road_rear);
        let gap = (front_off.max(start), rear_on.saturating_sub(1));
        let mut work = RunWork::default();
        let mut x = [0.0; STATES];
        let mut k = start;
        while k < flat_from {
            if k == gap.0 && gap.1 >= gap.0 + FREE_BLOCK {
                x = self.free_inline(x, gap.1 - gap.0, outputs, &mut work, None);
                k = gap.1;
                continue;
            }
            x = self.forced_step(&x, road_front, road_rear, k, outputs);
            k += 1;
            work.forced_steps += 1;
        }
        let x = self.free_inline(x, from - k, outputs, &mut work, None);
        states.clear();
        coarse.free_inline(x, tail + 1, outputs, &mut work, Some(states));
        work
    }

    /// One step of the forced motion from sample `k`, its outputs pushed first: the road under
    /// each wheel at `k` and at `k + 1` (zero past the end of the slices), `x⁺ = Φ x + Γ₀ u₀ +
    /// Γ₁ u₁`. The uniform run and the two-rate run step by it. Matrix–vector products are
    /// written as plain loops over column-major slices (`accumulate`) so that they inline into
    /// the AVX2 build.
    #[inline(always)]
    fn forced_step(
        &self,
        x: &[f64; STATES],
        road_front: &[f64],
        road_rear: &[f64],
        k: usize,
        outputs: &mut [Vec<f64>; TRACKED],
    ) -> [f64; STATES] {
        self.push_outputs(x, outputs);
        let u0 = [road_front[k], road_rear[k]];
        let u1 = if k + 1 < road_front.len() {
            [road_front[k + 1], road_rear[k + 1]]
        } else {
            [0.0; INPUTS]
        };
        let mut next = [0.0; STATES];
        accumulate(&mut next, self.phi.as_slice(), x);
        accumulate(&mut next, self.gamma0.as_slice(), &u0);
        accumulate(&mut next, self.gamma1.as_slice(), &u1);
        next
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

/// Clears every series, reserves `capacity` samples and fills the first `start` (at rest) with
/// zeros.
#[inline(always)]
fn start_outputs(outputs: &mut [Vec<f64>; TRACKED], capacity: usize, start: usize) {
    for series in outputs.iter_mut() {
        series.clear();
        series.reserve(capacity);
        series.resize(start, 0.0);
    }
}

/// The energy form P = blockdiag(K, M) of the half-car's free motion and its inverse, both
/// column-major (the inverse `None` when K is singular).
fn energy_forms(halfcar: &HalfCar) -> ([f64; STATES * STATES], Option<[f64; STATES * STATES]>) {
    let dof = STATES / 2;
    let mut p = StateMatrix::zeros();
    p.fixed_view_mut::<4, 4>(0, 0).copy_from(&halfcar.stiffness);
    p.fixed_view_mut::<4, 4>(dof, dof).copy_from(&halfcar.mass);
    let inverse = halfcar.stiffness.try_inverse().and_then(|k_inv| {
        let m_inv = halfcar.mass.try_inverse()?;
        let mut q = StateMatrix::zeros();
        q.fixed_view_mut::<4, 4>(0, 0).copy_from(&k_inv);
        q.fixed_view_mut::<4, 4>(dof, dof).copy_from(&m_inv);
        let q: [f64; STATES * STATES] = q.as_slice().try_into().ok()?;
        q.iter().all(|v| v.is_finite()).then_some(q)
    });
    let p: [f64; STATES * STATES] = p
        .as_slice()
        .try_into()
        .expect("the energy form has states × states entries");
    (p, inverse)
}

/// One exact first-order-hold step of a linear system `ẋ = A x + B u` with `S` states and `I`
/// inputs, for an input linear in time across the step: `x⁺ = Φ x + Γ₀ u₀ + Γ₁ u₁`. The
/// half-car ([`Discretization`]), each contact state of the unilateral tyre (with a third,
/// constant input) and the full vehicle (`S` = 14) are stepped by it. `S` defaults to the
/// half-car's [`STATES`].
#[derive(Debug, Clone, PartialEq)]
pub struct FohStep<const I: usize, const S: usize = STATES> {
    /// State transition Φ = e^{A·h}.
    pub phi: SMatrix<f64, S, S>,
    /// Weight of the input at the start of the step.
    pub gamma0: SMatrix<f64, S, I>,
    /// Weight of the input at the end of the step.
    pub gamma1: SMatrix<f64, S, I>,
}

impl<const I: usize, const S: usize> FohStep<I, S> {
    /// The augmented exponent `[[A·h, B·h, 0], [0, 0, I], [0, 0, 0]]`; `AUG` is `S + 2·I`.
    fn exponent<const AUG: usize>(
        a: &SMatrix<f64, S, S>,
        b: &SMatrix<f64, S, I>,
        h: f64,
    ) -> SMatrix<f64, AUG, AUG> {
        const {
            assert!(
                AUG == S + 2 * I,
                "the augmented size is states + 2 × inputs"
            )
        };
        let mut m = SMatrix::<f64, AUG, AUG>::zeros();
        m.fixed_view_mut::<S, S>(0, 0).copy_from(&(a * h));
        m.fixed_view_mut::<S, I>(0, S).copy_from(&(b * h));
        m.fixed_view_mut::<I, I>(S, S + I).fill_with_identity();
        m
    }

    /// The step from its exponential: Φ, then Γ₁' (weight of u₀) and Γ₂' (weight of u₁ − u₀),
    /// so Γ₀ = Γ₁' − Γ₂' and Γ₁ = Γ₂'.
    fn from_exponential<const AUG: usize>(e: &SMatrix<f64, AUG, AUG>) -> Self {
        let g1: SMatrix<f64, S, I> = e.fixed_view::<S, I>(0, S).into_owned();
        let g2: SMatrix<f64, S, I> = e.fixed_view::<S, I>(0, S + I).into_owned();
        FohStep {
            phi: e.fixed_view::<S, S>(0, 0).into_owned(),
            gamma0: g1 - g2,
            gamma1: g2,
        }
    }

    /// The exact step of length `h`, unchecked: for the partial steps of the unilateral tyre,
    /// shorter than a step already [checked](FohStep::checked).
    ///
    /// With `u(t) = u₀ + (u₁ − u₀)·τ` on the step (τ ∈ [0, 1]), the augmented system
    /// `d/dτ [x; u; Δu] = [[A·h, B·h, 0], [0, 0, I], [0, 0, 0]] · [x; u; Δu]` is autonomous, and
    /// its exponential holds Φ and the input weights.
    pub fn new<const AUG: usize>(a: &SMatrix<f64, S, S>, b: &SMatrix<f64, S, I>, h: f64) -> Self
    where
        Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
    {
        Self::from_exponential(&Self::exponent::<AUG>(a, b, h).exp())
    }

    /// [`FohStep::new`] with the exponent checked before its exponential is taken
    /// (its norm at most [`MAX_EXPONENT_NORM`]) and the result after (every entry finite).
    pub fn checked<const AUG: usize>(
        a: &SMatrix<f64, S, S>,
        b: &SMatrix<f64, S, I>,
        h: f64,
    ) -> Result<Self>
    where
        Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
    {
        let m = Self::exponent::<AUG>(a, b, h);
        check_exponent(m.as_slice(), AUG, h)?;
        let e = m.exp();
        check_exponential(e.as_slice())?;
        let step = Self::from_exponential(&e);
        check_exponential(step.gamma0.as_slice())?;
        Ok(step)
    }

    /// One step from `x` with the input `u0` at its start and `u1` at its end.
    pub fn apply(
        &self,
        x: &SVector<f64, S>,
        u0: &SVector<f64, I>,
        u1: &SVector<f64, I>,
    ) -> SVector<f64, S> {
        self.phi * x + self.gamma0 * u0 + self.gamma1 * u1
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
/// wide build to reach it, the closure itself included (`#[inline(always)] || …`): a large
/// closure is otherwise compiled on its own, without the feature, and called from the wide
/// function (the half-car run was, until it got functions of its own). Both builds round identically: Rust never contracts `a·b + c` into
/// a fused multiply–add on its own, and AVX2 alone changes only how many lanes run at once.
#[inline(always)]
pub(crate) fn with_wide_vectors<T>(work: impl FnOnce() -> T) -> T {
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
pub(crate) fn accumulate<const R: usize>(acc: &mut [f64; R], matrix: &[f64], x: &[f64]) {
    debug_assert_eq!(matrix.len(), R * x.len());
    for (column, &xc) in matrix.chunks_exact(R).zip(x) {
        for (a, &m) in acc.iter_mut().zip(column) {
            *a += m * xc;
        }
    }
}

/// The work of one run, counted rather than timed so that a test can hold it in place: steps
/// of the forced motion (one matrix–vector product each), blocks of the free motion (one
/// lifted product for [`FREE_BLOCK`] samples) and single free steps (fewer than a block).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RunWork {
    /// Forced steps, sample by sample.
    pub forced_steps: usize,
    /// Blocks of free motion.
    pub free_blocks: usize,
    /// Free steps after the last block.
    pub free_steps: usize,
}

/// Index of the first non-zero sample, or the length when there is none.
pub(crate) fn first_nonzero(values: &[f64]) -> usize {
    values
        .iter()
        .position(|&v| v != 0.0)
        .unwrap_or(values.len())
}

/// Index after the last non-zero sample (0 when there is none). Scans from the end in chunks,
/// since the flat stretch after the bump is most of a run.
pub(crate) fn flat_after(values: &[f64]) -> usize {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::road::circular::CircularSegment;

    /// The run as it was before the work was counted and the wide build fixed: the reference
    /// the run is checked against (within 1e-12 of the largest |value| of each series; the
    /// sums run in the same order, so it is exact today).
    fn reference_run(
        d: &Discretization,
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
        let (phi, gamma0, gamma1) = (d.phi.as_slice(), d.gamma0.as_slice(), d.gamma1.as_slice());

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
            reference_push(d, &x, outputs);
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
        let (lifted, free_phi) = (&d.free_outputs.0[..], d.free_phi.as_slice());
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
            reference_push(d, &x, outputs);
            let mut next = [0.0; STATES];
            accumulate(&mut next, phi, &x);
            x = next;
            k += 1;
        }
    }

    fn reference_push(d: &Discretization, x: &[f64; STATES], outputs: &mut [Vec<f64>; TRACKED]) {
        let mut y = [0.0; TRACKED];
        accumulate(&mut y, d.output.as_slice(), x);
        for (series, value) in outputs.iter_mut().zip(y) {
            series.push(value);
        }
    }

    /// The tracked series of a run against the reference, within `1e-12` of each series'
    /// largest |value|.
    fn assert_matches_reference(d: &Discretization, front: &[f64], rear: &[f64]) {
        let mut expected = Default::default();
        reference_run(d, State::zeros(), front, rear, &mut expected);
        let mut got = Default::default();
        d.run_into(State::zeros(), front, rear, &mut got);
        for (signal, (e, g)) in expected.iter().zip(&got).enumerate() {
            assert_eq!(e.len(), g.len());
            let scale = e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(scale > 0.0);
            for (k, (a, b)) in e.iter().zip(g).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-12 * scale,
                    "series {signal}, sample {k}: {a} against {b}"
                );
            }
        }
    }

    #[test]
    fn the_run_matches_the_reference_step_by_step_run() {
        use crate::model::road::bump::{Bump, ProfileMode};
        use crate::model::scenario::Scenario;
        let bumps = [
            Bump::PAPER_EXAMPLE,
            Bump::Circular {
                length_m: 0.9,
                height_m: 0.1,
            },
        ];
        for vehicle in ["A", "C", "D", "E"] {
            for bump in &bumps {
                for kmh in [10.0, 50.0, 97.3] {
                    let scenario = Scenario::new(
                        crate::presets::vehicle(vehicle).unwrap(),
                        bump.clone(),
                        ProfileMode::Exact,
                        kmh,
                    );
                    let r = crate::simulate(&scenario).unwrap();
                    let d = Discretization::new(&HalfCar::new(&scenario.vehicle), r.time_step_s)
                        .unwrap();
                    assert_matches_reference(&d, &r.road_front_m, &r.road_rear_m);
                }
            }
        }
    }

    /// The regression check of the run's cost, in work rather than time: the default
    /// scenario steps only where the road under a wheel is not flat, and produces everything
    /// after the bump in blocks.
    #[test]
    fn the_default_scenario_steps_only_over_the_bump() {
        use crate::model::road::bump::{Bump, ProfileMode};
        use crate::model::scenario::Scenario;
        let scenario = Scenario::new(
            crate::presets::vehicle("C").unwrap(),
            Bump::PAPER_EXAMPLE,
            ProfileMode::Exact,
            50.0,
        );
        let r = crate::simulate(&scenario).unwrap();
        let d = Discretization::new(&HalfCar::new(&scenario.vehicle), r.time_step_s).unwrap();
        let mut outputs = Default::default();
        let work = d.run_into(
            State::zeros(),
            &r.road_front_m,
            &r.road_rear_m,
            &mut outputs,
        );
        let on_bump = r
            .road_front_m
            .iter()
            .zip(&r.road_rear_m)
            .position(|(f, r)| *f != 0.0 || *r != 0.0)
            .unwrap();
        let off_bump = flat_after(&r.road_front_m).max(flat_after(&r.road_rear_m));
        assert_eq!(work.forced_steps, off_bump - (on_bump - 1));
        assert_eq!(work.free_steps, (r.len() - off_bump) % FREE_BLOCK);
        assert_eq!(
            work.forced_steps + work.free_blocks * FREE_BLOCK + work.free_steps + on_bump - 1,
            r.len()
        );
        // 3539 samples: about 480 over the bump, the 3 s after it in some 95 blocks.
        assert!(work.forced_steps < 500 && work.free_blocks > 90, "{work:?}");
    }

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
        let mut portable = Default::default();
        d.run_into_inline(State::zeros(), &front, &rear, &mut portable);
        let mut dispatched = Default::default();
        d.run_into(State::zeros(), &front, &rear, &mut dispatched);
        assert_eq!(dispatched, portable);
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                let mut wide = Default::default();
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                unsafe { d.run_into_avx2(State::zeros(), &front, &rear, &mut wide) };
                assert_eq!(wide, portable, "AVX2");
            }
        }
    }
}
