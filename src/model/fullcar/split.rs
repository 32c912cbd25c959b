//! The full vehicle split by its left–right symmetry into two systems that do not interact.
//!
//! Every value of a vehicle is per axle and each wheel sits at `y = ±t/2`, so mirroring the
//! vehicle left to right leaves its equations unchanged. In the coordinates
//! `p = [z, θ, m_f, m_r | φ, d_f, d_r]`, with each axle's wheel mean `m = (z_L + z_R)/2` and
//! half-difference `d = (z_L − z_R)/2`, the mass, damping and stiffness matrices are therefore
//! block-diagonal (the anti-roll bars act on `φ` and `d` only), and with the road split the same
//! way, `s = (u_L + u_R)/2` and `a = (u_L − u_R)/2`, so is the road input. The symmetric system
//! (8 states, 2 inputs) is the half-car's; the antisymmetric one (6 states, 2 inputs) holds the
//! roll. Each is discretized exactly (the same first-order hold as the whole vehicle) and run
//! like the half-car (forced steps, then the free motion in lifted blocks); the tracked series
//! are recombined, each wheel's compression `c_L,R = c_mean ± c_diff`. With the same road under
//! the left and right wheels the antisymmetric system stays at rest and is not run.
//!
//! Per sample of the free motion this is 6 × 8 + 5 × 6 products instead of 11 × 14.

use nalgebra::{Const, DimMin, SMatrix};

use crate::error::Result;
use crate::model::discretization::{
    FREE_BLOCK, FohStep, accumulate, check_exponent, check_exponential, first_nonzero, flat_after,
};
use crate::model::fullcar::model::{
    Corner, DOF, FullCar, INPUTS, Matrix7, STATES, State, TRACKED, Tracked,
};

/// States of the symmetric system: `[z, θ, m_f, m_r]` and their rates.
const SYM: usize = 8;
/// States of the antisymmetric system: `[φ, d_f, d_r]` and their rates.
const ANTI: usize = 6;
/// Series of the symmetric system: vertical acceleration, pitch, front and rear mean
/// compression, bounce, pitch acceleration (last, for the occupant points only).
const SYM_ROWS: usize = 6;
/// Series of the antisymmetric system: roll, roll rate, front and rear compression
/// half-difference, roll acceleration (last, for the occupant points only).
const ANTI_ROWS: usize = 5;
/// Where each symmetric series goes among the tracked ones.
const SYM_TRACKED: [usize; SYM_ROWS] = [
    Tracked::VerticalAcceleration as usize,
    Tracked::Pitch as usize,
    Tracked::CompressionFrontLeft as usize,
    Tracked::CompressionFrontLeft as usize + 2,
    Tracked::Bounce as usize,
    Tracked::PitchAcceleration as usize,
];
/// Where each antisymmetric series goes among the tracked ones (the compression
/// half-differences into the right wheels' series, recombined in place).
const ANTI_TRACKED: [usize; ANTI_ROWS] = [
    Tracked::Roll as usize,
    Tracked::RollRate as usize,
    Tracked::CompressionFrontLeft as usize + 1,
    Tracked::CompressionFrontLeft as usize + 3,
    Tracked::RollAcceleration as usize,
];

/// One of the two systems, discretized: the exact step over two road inputs, its output
/// matrix and the lifted free-motion outputs.
#[derive(Debug, Clone, PartialEq)]
struct Part<const S: usize, const R: usize> {
    step: FohStep<2, S>,
    /// C (R × S), column-major.
    output: SMatrix<f64, R, S>,
    /// `C Φʲ` for j = 0..B, column-major with `R·B` rows, row `series·B + j`.
    lifted: Vec<f64>,
    /// Φ^B.
    free_phi: SMatrix<f64, S, S>,
}

impl<const S: usize, const R: usize> Part<S, R> {
    fn new<const AUG: usize>(
        a: &SMatrix<f64, S, S>,
        b: &SMatrix<f64, S, 2>,
        output: SMatrix<f64, R, S>,
        h: f64,
    ) -> Result<Self>
    where
        Const<AUG>: DimMin<Const<AUG>, Output = Const<AUG>>,
    {
        let step = FohStep::<2, S>::new::<AUG>(a, b, h);
        check_exponential(step.phi.as_slice())?;
        check_exponential(step.gamma0.as_slice())?;
        check_exponential(step.gamma1.as_slice())?;
        let rows = R * FREE_BLOCK;
        let mut lifted = vec![0.0; rows * S];
        let mut power = SMatrix::<f64, S, S>::identity();
        for j in 0..FREE_BLOCK {
            let y = output * power;
            for series in 0..R {
                for c in 0..S {
                    lifted[c * rows + series * FREE_BLOCK + j] = y[(series, c)];
                }
            }
            power = step.phi * power;
        }
        check_exponential(&lifted)?;
        Ok(Part {
            step,
            output,
            lifted,
            free_phi: power,
        })
    }

    /// Runs from `x` over the inputs `input(k)` for k in `start..n` (the road flat from
    /// `flat_from`), appending the first `active` series (R or R − 1) to `series`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn run_inline(
        &self,
        mut x: [f64; S],
        input: impl Fn(usize) -> [f64; 2],
        start: usize,
        flat_from: usize,
        n: usize,
        active: usize,
        series: &mut [&mut Vec<f64>; R],
    ) {
        let (phi, gamma0, gamma1, output) = (
            self.step.phi.as_slice(),
            self.step.gamma0.as_slice(),
            self.step.gamma1.as_slice(),
            self.output.as_slice(),
        );
        let push = |x: &[f64; S], series: &mut [&mut Vec<f64>; R]| {
            let mut y = [0.0; R];
            accumulate(&mut y, output, x);
            for (s, value) in series[..active].iter_mut().zip(y) {
                s.push(value);
            }
        };
        let mut k = start;
        while k < flat_from.min(n) {
            push(&x, series);
            let u0 = input(k);
            let u1 = if k + 1 < n { input(k + 1) } else { [0.0; 2] };
            let mut next = [0.0; S];
            accumulate(&mut next, phi, &x);
            accumulate(&mut next, gamma0, &u0);
            accumulate(&mut next, gamma1, &u1);
            x = next;
            k += 1;
        }
        let (lifted, free_phi) = (self.lifted.as_slice(), self.free_phi.as_slice());
        let rows = R * FREE_BLOCK;
        while k + FREE_BLOCK <= n {
            for (index, s) in series[..active].iter_mut().enumerate() {
                let mut block = [0.0; FREE_BLOCK];
                for (c, &xc) in x.iter().enumerate() {
                    let from = c * rows + index * FREE_BLOCK;
                    for (y, &m) in block.iter_mut().zip(&lifted[from..from + FREE_BLOCK]) {
                        *y += m * xc;
                    }
                }
                s.extend_from_slice(&block);
            }
            let mut next = [0.0; S];
            accumulate(&mut next, free_phi, &x);
            x = next;
            k += FREE_BLOCK;
        }
        while k < n {
            push(&x, series);
            let mut next = [0.0; S];
            accumulate(&mut next, phi, &x);
            x = next;
            k += 1;
        }
    }
}

/// The discrete-time full vehicle as its symmetric and antisymmetric systems; the same
/// series as the whole 14-state system, up to rounding.
#[derive(Debug, Clone, PartialEq)]
pub struct SplitDiscretization {
    /// Time step (s).
    pub time_step_s: f64,
    symmetric: Part<SYM, SYM_ROWS>,
    antisymmetric: Part<ANTI, ANTI_ROWS>,
}

/// The change of coordinates `q = P p`, `p = [z, θ, m_f, m_r, φ, d_f, d_r]`.
fn coordinates() -> Matrix7 {
    let mut p = Matrix7::zeros();
    p[(0, 0)] = 1.0;
    p[(1, 1)] = 1.0;
    p[(2, 4)] = 1.0;
    for (mean, diff, left, right) in [
        (2, 5, Corner::FrontLeft, Corner::FrontRight),
        (3, 6, Corner::RearLeft, Corner::RearRight),
    ] {
        p[(left.coordinate(), mean)] = 1.0;
        p[(right.coordinate(), mean)] = 1.0;
        p[(left.coordinate(), diff)] = 1.0;
        p[(right.coordinate(), diff)] = -1.0;
    }
    p
}

/// The change of road inputs `u = Q w`, `w = [s_f, s_r, a_f, a_r]`.
fn road_coordinates() -> SMatrix<f64, INPUTS, INPUTS> {
    let mut q = SMatrix::<f64, INPUTS, INPUTS>::zeros();
    for (mean, diff, left, right) in [
        (0, 2, Corner::FrontLeft, Corner::FrontRight),
        (1, 3, Corner::RearLeft, Corner::RearRight),
    ] {
        q[(left.index(), mean)] = 1.0;
        q[(right.index(), mean)] = 1.0;
        q[(left.index(), diff)] = 1.0;
        q[(right.index(), diff)] = -1.0;
    }
    q
}

/// The full vehicle's matrices in the split coordinates: `(Pᵀ M P, Pᵀ C P, Pᵀ K P, Pᵀ F Q)`.
fn split_matrices(car: &FullCar) -> (Matrix7, Matrix7, Matrix7, SMatrix<f64, DOF, INPUTS>) {
    let (p, q) = (coordinates(), road_coordinates());
    let pt = p.transpose();
    (
        pt * car.mass * p,
        pt * car.damping * p,
        pt * car.stiffness * p,
        pt * car.input * q,
    )
}

/// The state space of one block of the split equations: coordinates `from..from + D`, road
/// inputs `road..road + 2`.
fn block<const D: usize, const S: usize>(
    (mass, damping, stiffness, input): &(Matrix7, Matrix7, Matrix7, SMatrix<f64, DOF, INPUTS>),
    from: usize,
    road: usize,
) -> (SMatrix<f64, S, S>, SMatrix<f64, S, 2>) {
    const { assert!(S == 2 * D) };
    let inv_mass = SMatrix::<f64, D, D>::from_diagonal(
        &mass
            .fixed_view::<D, D>(from, from)
            .diagonal()
            .map(|m| 1.0 / m),
    );
    let mut a = SMatrix::<f64, S, S>::zeros();
    a.fixed_view_mut::<D, D>(0, D).fill_with_identity();
    a.fixed_view_mut::<D, D>(D, 0)
        .copy_from(&(-inv_mass * stiffness.fixed_view::<D, D>(from, from)));
    a.fixed_view_mut::<D, D>(D, D)
        .copy_from(&(-inv_mass * damping.fixed_view::<D, D>(from, from)));
    let mut b = SMatrix::<f64, S, 2>::zeros();
    b.fixed_view_mut::<D, 2>(D, 0)
        .copy_from(&(inv_mass * input.fixed_view::<D, 2>(from, road)));
    (a, b)
}

impl SplitDiscretization {
    /// Exact first-order-hold discretization of both systems. The whole vehicle's exponent is
    /// checked first, as [`FohStep::checked`] checks it, so that the same vehicles and time
    /// steps are refused with the same message.
    pub fn new(car: &FullCar, time_step_s: f64) -> Result<Self> {
        let (a, b) = car.state_space();
        {
            const AUG: usize = STATES + 2 * INPUTS;
            let mut m = SMatrix::<f64, AUG, AUG>::zeros();
            m.fixed_view_mut::<STATES, STATES>(0, 0)
                .copy_from(&(a * time_step_s));
            m.fixed_view_mut::<STATES, INPUTS>(0, STATES)
                .copy_from(&(b * time_step_s));
            m.fixed_view_mut::<INPUTS, INPUTS>(STATES, STATES + INPUTS)
                .fill_with_identity();
            check_exponent(m.as_slice(), AUG, time_step_s)?;
        }
        let split = split_matrices(car);
        let deg = 1f64.to_degrees();
        let [front, _, rear, _] = car.wheels;

        let (a_s, b_s) = block::<4, SYM>(&split, 0, 0);
        let mut c_s = SMatrix::<f64, SYM_ROWS, SYM>::zeros();
        c_s.set_row(0, &a_s.row(4));
        c_s[(1, 1)] = deg;
        // The mean compression of an axle, m − z + x·θ.
        for (row, mean, wheel) in [(2, 2, front), (3, 3, rear)] {
            c_s[(row, 0)] = -1.0;
            c_s[(row, 1)] = wheel.x_m;
            c_s[(row, mean)] = 1.0;
        }
        c_s[(4, 0)] = 1.0;
        c_s.set_row(5, &a_s.row(5));

        let (a_a, b_a) = block::<3, ANTI>(&split, 4, 2);
        let mut c_a = SMatrix::<f64, ANTI_ROWS, ANTI>::zeros();
        c_a[(0, 0)] = deg;
        c_a[(1, 3)] = deg;
        // The half-difference of an axle's compressions, d − y_L·φ.
        for (row, diff, wheel) in [(2, 1, front), (3, 2, rear)] {
            c_a[(row, 0)] = -wheel.y_m;
            c_a[(row, diff)] = 1.0;
        }
        c_a.set_row(4, &a_a.row(3));

        Ok(SplitDiscretization {
            time_step_s,
            symmetric: Part::new::<{ SYM + 4 }>(&a_s, &b_s, c_s, time_step_s)?,
            antisymmetric: Part::new::<{ ANTI + 4 }>(&a_a, &b_a, c_a, time_step_s)?,
        })
    }

    /// Runs from the state `x0` over the road under each wheel (equal lengths, [`Corner`]
    /// order) into the first `series` tracked series (at most [`TRACKED`]; cleared first, the
    /// others left empty): without the last two, the pitch and roll accelerations, which only
    /// the occupant points read.
    pub fn run_first_into(
        &self,
        x0: State,
        roads: [&[f64]; INPUTS],
        series: usize,
        outputs: &mut [Vec<f64>; TRACKED],
    ) {
        let series = series.min(TRACKED);
        // A plain function carrying the feature with the run inlined into it (a closure would
        // be compiled on its own, without the feature).
        #[cfg(target_arch = "x86_64")]
        {
            #[target_feature(enable = "avx2")]
            fn avx2(
                d: &SplitDiscretization,
                x0: State,
                roads: [&[f64]; INPUTS],
                series: usize,
                outputs: &mut [Vec<f64>; TRACKED],
            ) {
                d.run_inline(x0, roads, series, outputs)
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU supports AVX2, as checked on the line above.
                unsafe { avx2(self, x0, roads, series, outputs) };
                return;
            }
        }
        self.run_inline(x0, roads, series, outputs)
    }

    #[inline(always)]
    fn run_inline(
        &self,
        x0: State,
        roads: [&[f64]; INPUTS],
        active: usize,
        outputs: &mut [Vec<f64>; TRACKED],
    ) {
        let n = roads[0].len();
        assert!(
            roads.iter().all(|r| r.len() == n),
            "one road sample per wheel and time"
        );
        for series in outputs.iter_mut() {
            series.clear();
        }
        let first_input = roads.iter().map(|r| first_nonzero(r)).min().unwrap_or(n);
        let flat_from = roads.iter().map(|r| flat_after(r)).max().unwrap_or(0);
        let start = if x0.iter().all(|&v| v == 0.0) {
            first_input.saturating_sub(1)
        } else {
            0
        };
        // The split state: the half-car's (z, θ, axle means) and the roll's (φ, axle
        // half-differences), each with its rates.
        let mut xs = [0.0; SYM];
        let mut xa = [0.0; ANTI];
        for (offset, at_s, at_a) in [(0, 0, 0), (DOF, 4, 3)] {
            let q = |i: usize| x0[offset + i];
            let half = |l: Corner, r: Corner| {
                (
                    0.5 * (q(l.coordinate()) + q(r.coordinate())),
                    0.5 * (q(l.coordinate()) - q(r.coordinate())),
                )
            };
            let (mf, df) = half(Corner::FrontLeft, Corner::FrontRight);
            let (mr, dr) = half(Corner::RearLeft, Corner::RearRight);
            xs[at_s..at_s + 4].copy_from_slice(&[q(0), q(1), mf, mr]);
            xa[at_a..at_a + 3].copy_from_slice(&[q(2), df, dr]);
        }
        let [fl, fr, rl, rr] = roads;
        let mirrored = fl == fr && rl == rr && xa.iter().all(|&v| v == 0.0);
        let [
            accel,
            pitch,
            roll,
            roll_rate,
            c_fl,
            c_fr,
            c_rl,
            c_rr,
            bounce,
            pitch_acceleration,
            roll_acceleration,
        ] = outputs;
        debug_assert_eq!(SYM_TRACKED, [0, 1, 4, 6, 8, 9]);
        debug_assert_eq!(ANTI_TRACKED, [2, 3, 5, 7, 10]);
        let (sym_active, anti_active) = if active == TRACKED {
            (SYM_ROWS, ANTI_ROWS)
        } else {
            (SYM_ROWS - 1, ANTI_ROWS - 1)
        };
        let mut sym = [accel, pitch, c_fl, c_rl, bounce, pitch_acceleration];
        let mut anti = [roll, roll_rate, c_fr, c_rr, roll_acceleration];
        for series in sym[..sym_active].iter_mut() {
            series.reserve(n);
            series.resize(start, 0.0);
        }
        for series in anti[..anti_active].iter_mut() {
            series.reserve(n);
            series.resize(start, 0.0);
        }
        self.symmetric.run_inline(
            xs,
            |k| [0.5 * (fl[k] + fr[k]), 0.5 * (rl[k] + rr[k])],
            start,
            flat_from,
            n,
            sym_active,
            &mut sym,
        );
        if mirrored {
            for series in anti[..anti_active].iter_mut() {
                series.resize(n, 0.0);
            }
        } else {
            self.antisymmetric.run_inline(
                xa,
                |k| [0.5 * (fl[k] - fr[k]), 0.5 * (rl[k] - rr[k])],
                start,
                flat_from,
                n,
                anti_active,
                &mut anti,
            );
        }
        // Each wheel's compression: the axle's mean plus or minus its half-difference.
        let [_, _, c_fl, c_rl, ..] = sym;
        let [_, _, c_fr, c_rr, _] = anti;
        for (left, right) in [(c_fl, c_fr), (c_rl, c_rr)] {
            if mirrored {
                right.clear();
                right.extend_from_slice(left);
            } else {
                for (l, r) in left.iter_mut().zip(right.iter_mut()) {
                    let (mean, diff) = (*l, *r);
                    *l = mean + diff;
                    *r = mean - diff;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fullcar::discretization::FullDiscretization;

    #[test]
    fn the_split_coordinates_decouple_every_preset_exactly() {
        let mut vehicles = crate::presets::builtin_vehicles();
        vehicles.extend(crate::presets::fleet_vehicles());
        let mut barred = vehicles[0].clone();
        barred.front.anti_roll_stiffness_nm_per_rad = 23_456.7;
        barred.rear.anti_roll_stiffness_nm_per_rad = 8_765.4;
        barred.rear.track_width_m *= 1.05;
        vehicles.push(barred);
        for vehicle in &vehicles {
            let (m, c, k, f) = split_matrices(&FullCar::new(vehicle));
            for matrix in [m, c, k] {
                for i in 0..4 {
                    for j in 4..DOF {
                        assert_eq!(matrix[(i, j)], 0.0, "{} ({i}, {j})", vehicle.name);
                        assert_eq!(matrix[(j, i)], 0.0, "{} ({j}, {i})", vehicle.name);
                    }
                }
            }
            for i in 0..4 {
                for j in 2..4 {
                    assert_eq!(f[(i, j)], 0.0, "{}", vehicle.name);
                }
            }
            for i in 4..DOF {
                assert_eq!(f[(i, 0)], 0.0, "{}", vehicle.name);
                assert_eq!(f[(i, 1)], 0.0, "{}", vehicle.name);
            }
        }
    }

    /// The largest difference between two sets of series relative to each reference series'
    /// peak (an all-zero reference series must be matched by zeros to within 1e-300).
    fn worst(reference: &[Vec<f64>; TRACKED], split: &[Vec<f64>; TRACKED]) -> f64 {
        let mut worst: f64 = 0.0;
        for (i, (r, s)) in reference.iter().zip(split).enumerate() {
            assert_eq!(r.len(), s.len(), "series {i}");
            let peak = r.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
            for (a, b) in r.iter().zip(s) {
                worst = worst.max((a - b).abs() / peak);
            }
        }
        worst
    }

    #[test]
    fn the_split_run_is_the_whole_vehicle_run_from_a_moving_state() {
        let mut vehicle = crate::presets::vehicle("city-bus").unwrap();
        vehicle.front.anti_roll_stiffness_nm_per_rad = 40_000.0;
        let car = FullCar::new(&vehicle);
        let (whole, split) = (
            FullDiscretization::new(&car, 5e-4).unwrap(),
            SplitDiscretization::new(&car, 5e-4).unwrap(),
        );
        let x0 = State::from_fn(|i, _| 0.01 * (i as f64 + 1.0).sin());
        let n = 3000 + 5;
        let road: Vec<f64> = (0..n)
            .map(|k| if (100..300).contains(&k) { 0.03 } else { 0.0 })
            .collect();
        let zero = vec![0.0; n];
        for roads in [
            [&road[..], &zero[..], &zero[..], &road[..]],
            [&zero[..], &zero[..], &zero[..], &zero[..]],
        ] {
            for series in [TRACKED - 2, TRACKED] {
                let (mut a, mut b): ([Vec<f64>; TRACKED], [Vec<f64>; TRACKED]) = Default::default();
                whole.run_first_into(x0, roads, series, &mut a);
                split.run_first_into(x0, roads, series, &mut b);
                let w = worst(&a, &b);
                assert!(w < 1e-12, "{w:e}");
            }
        }
    }
}
