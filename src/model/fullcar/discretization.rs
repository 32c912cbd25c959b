//! The exact discretization of the full vehicle: the half-car's first-order hold
//! ([`FohStep`], the matrix exponential of the augmented matrix, with the same guard on its
//! exponent) for 14 states and 4 road inputs, and its run over the sampled road in the
//! half-car's three phases (at rest, forced, free motion in lifted blocks).
//!
//! The simulator runs the same step split into the vehicle's symmetric and antisymmetric
//! motion ([`SplitDiscretization`](crate::model::fullcar::split::SplitDiscretization)); this
//! whole 14-state system is the reference that split is tested against.

use crate::error::Result;
use crate::model::discretization::{
    FREE_BLOCK, FohStep, accumulate, check_exponential, first_nonzero, flat_after,
    with_wide_vectors,
};
use crate::model::fullcar::model::{FullCar, INPUTS, STATES, State, StateMatrix, TRACKED};

const AUGMENTED: usize = STATES + 2 * INPUTS;
const LIFTED_ROWS: usize = TRACKED * FREE_BLOCK;

/// The discrete-time full vehicle for one time step:
/// `x[k+1] = Φ x[k] + Γ₀ u[k] + Γ₁ u[k+1]`, `y[k] = C x[k]`.
#[derive(Debug, Clone, PartialEq)]
pub struct FullDiscretization {
    /// Time step (s).
    pub time_step_s: f64,
    /// The exact step.
    pub step: FohStep<INPUTS, STATES>,
    /// Output matrix C, rows in [`Tracked`](crate::model::fullcar::model::Tracked) order.
    pub output: nalgebra::SMatrix<f64, TRACKED, STATES>,
    /// The first `TRACKED − 2` rows of C (column-major), for runs without the occupant
    /// points' accelerations.
    output_first: Vec<f64>,
    /// `C Φʲ` for j = 0..B, column-major with `TRACKED·B` rows, row `series·B + j`.
    free_outputs: Vec<f64>,
    /// Φ^B.
    free_phi: StateMatrix,
}

impl FullDiscretization {
    /// Exact first-order-hold discretization of the full vehicle; the exponent is checked
    /// before its exponential is taken, as for the half-car.
    pub fn new(car: &FullCar, time_step_s: f64) -> Result<Self> {
        let (a, b) = car.state_space();
        let step = FohStep::<INPUTS, STATES>::checked::<AUGMENTED>(&a, &b, time_step_s)?;
        let output = car.tracked_matrix(&a);
        let mut free_outputs = vec![0.0; LIFTED_ROWS * STATES];
        let mut power = StateMatrix::identity();
        for j in 0..FREE_BLOCK {
            let rows = output * power;
            for series in 0..TRACKED {
                for c in 0..STATES {
                    free_outputs[c * LIFTED_ROWS + series * FREE_BLOCK + j] = rows[(series, c)];
                }
            }
            power = step.phi * power;
        }
        check_exponential(&free_outputs)?;
        let output_first = (0..STATES)
            .flat_map(|c| (0..TRACKED - 2).map(move |r| (r, c)))
            .map(|(r, c)| output[(r, c)])
            .collect();
        Ok(FullDiscretization {
            time_step_s,
            step,
            output_first,
            output,
            free_outputs,
            free_phi: power,
        })
    }

    /// Runs from the state `x0` over the road under each wheel (equal lengths, [`Corner`]
    /// order) into the tracked series (cleared first).
    ///
    /// [`Corner`]: crate::model::fullcar::model::Corner
    pub fn run_into(&self, x0: State, roads: [&[f64]; INPUTS], outputs: &mut [Vec<f64>; TRACKED]) {
        self.run_first_into(x0, roads, TRACKED, outputs);
    }

    /// [`FullDiscretization::run_into`] producing only the first `series` tracked series (at
    /// most [`TRACKED`]); the others are left empty. Each series produced is the same, to the
    /// bit, as `run_into`'s: a vehicle without occupant points skips the pitch and roll
    /// accelerations, the last two.
    pub fn run_first_into(
        &self,
        x0: State,
        roads: [&[f64]; INPUTS],
        series: usize,
        outputs: &mut [Vec<f64>; TRACKED],
    ) {
        let series = series.min(TRACKED);
        with_wide_vectors(|| self.run_into_inline(x0, roads, series, outputs));
    }

    #[inline(always)]
    fn run_into_inline(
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
            series.reserve(n);
        }
        let first_input = roads.iter().map(|r| first_nonzero(r)).min().unwrap_or(n);
        let flat_from = roads.iter().map(|r| flat_after(r)).max().unwrap_or(0);
        let (phi, gamma0, gamma1) = (
            self.step.phi.as_slice(),
            self.step.gamma0.as_slice(),
            self.step.gamma1.as_slice(),
        );
        let start = if x0.iter().all(|&v| v == 0.0) {
            first_input.saturating_sub(1)
        } else {
            0
        };
        for series in &mut outputs[..active] {
            series.resize(start, 0.0);
        }
        let mut x: [f64; STATES] = x0.into();
        let mut k = start;
        let (output, output_first) = (self.output.as_slice(), self.output_first.as_slice());
        let push = |x: &[f64; STATES], outputs: &mut [Vec<f64>; TRACKED]| {
            if active == TRACKED {
                let mut y = [0.0; TRACKED];
                accumulate(&mut y, output, x);
                for (series, value) in outputs.iter_mut().zip(y) {
                    series.push(value);
                }
            } else {
                // Without the last two rows (the accelerations of the occupant points).
                let mut y = [0.0; TRACKED - 2];
                accumulate(&mut y, output_first, x);
                for (series, value) in outputs[..active].iter_mut().zip(y) {
                    series.push(value);
                }
            }
        };
        while k < flat_from.min(n) {
            push(&x, outputs);
            let u0 = roads.map(|r| r[k]);
            let u1 = if k + 1 < n {
                roads.map(|r| r[k + 1])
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
            for (series_index, series) in outputs[..active].iter_mut().enumerate() {
                let mut block = [0.0; FREE_BLOCK];
                for (c, &xc) in x.iter().enumerate() {
                    let start = c * LIFTED_ROWS + series_index * FREE_BLOCK;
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
            push(&x, outputs);
            let mut next = [0.0; STATES];
            accumulate(&mut next, phi, &x);
            x = next;
            k += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fullcar::model::Corner;

    /// A bump under each wheel, different left and right, long enough for every phase (forced,
    /// lifted blocks, the tail).
    fn roads(n: usize) -> [Vec<f64>; INPUTS] {
        Corner::ALL.map(|c| {
            (0..n)
                .map(|k| {
                    let start = 40 + 15 * c.index();
                    if (start..start + 120).contains(&k) {
                        0.05 * ((k - start) as f64 / 120.0 * std::f64::consts::PI).sin()
                            * (1.0 + 0.1 * c.index() as f64)
                    } else {
                        0.0
                    }
                })
                .collect()
        })
    }

    #[test]
    fn the_first_series_alone_are_those_of_the_whole_run_to_the_bit() {
        let vehicle = crate::presets::vehicle("C").unwrap();
        let d = FullDiscretization::new(&FullCar::new(&vehicle), 1e-3).unwrap();
        let roads = roads(1000 + 7);
        let roads = [&roads[0][..], &roads[1][..], &roads[2][..], &roads[3][..]];
        let mut all: [Vec<f64>; TRACKED] = Default::default();
        d.run_into(State::zeros(), roads, &mut all);
        let mut first: [Vec<f64>; TRACKED] = Default::default();
        d.run_first_into(State::zeros(), roads, TRACKED - 2, &mut first);
        let mut whole: [Vec<f64>; TRACKED] = Default::default();
        d.run_first_into(State::zeros(), roads, TRACKED, &mut whole);
        assert_eq!(whole, all);
        for (i, (a, f)) in all.iter().zip(&first).enumerate() {
            if i < TRACKED - 2 {
                assert_eq!(a.len(), 1007);
                assert!(
                    a.iter().zip(f).all(|(x, y)| x.to_bits() == y.to_bits()),
                    "series {i}"
                );
            } else {
                assert!(f.is_empty(), "series {i} is skipped");
                assert!(a.iter().any(|&v| v != 0.0));
            }
        }
    }
}
