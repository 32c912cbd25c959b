//! The exact discretization of the full vehicle: the half-car's first-order hold
//! ([`FohStep`], the matrix exponential of the augmented matrix, with the same guard on its
//! exponent) for 14 states and 4 road inputs, and its run over the sampled road in the
//! half-car's three phases (at rest, forced, free motion in lifted blocks).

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
        Ok(FullDiscretization {
            time_step_s,
            step,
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
        with_wide_vectors(|| self.run_into_inline(x0, roads, outputs));
    }

    #[inline(always)]
    fn run_into_inline(
        &self,
        x0: State,
        roads: [&[f64]; INPUTS],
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
        for series in outputs.iter_mut() {
            series.resize(start, 0.0);
        }
        let mut x: [f64; STATES] = x0.into();
        let mut k = start;
        let output = self.output.as_slice();
        let push = |x: &[f64; STATES], outputs: &mut [Vec<f64>; TRACKED]| {
            let mut y = [0.0; TRACKED];
            accumulate(&mut y, output, x);
            for (series, value) in outputs.iter_mut().zip(y) {
                series.push(value);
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
            for (series_index, series) in outputs.iter_mut().enumerate() {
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
