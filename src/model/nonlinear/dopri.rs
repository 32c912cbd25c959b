//! The Dormand–Prince 5(4) pair shared by the half-car's and the full vehicle's non-linear
//! runs: its tableau, error weights and dense-output weights, the stage combination, the
//! step, its continuous extension and error norm, and the search for the first element to
//! leave its region within a step.

use crate::model::nonlinear::illinois;
use crate::model::nonlinear::{CROSSING_TOLERANCE, LOCATE_BRACKET, LOCATE_ITERATIONS};

// Dormand–Prince 5(4) (Hairer, Nørsett & Wanner, Solving ODEs I, §II.5 and its dopri5 code).
pub(crate) const C2: f64 = 1.0 / 5.0;
pub(crate) const C3: f64 = 3.0 / 10.0;
pub(crate) const C4: f64 = 4.0 / 5.0;
pub(crate) const C5: f64 = 8.0 / 9.0;
pub(crate) const A21: f64 = 1.0 / 5.0;
pub(crate) const A31: f64 = 3.0 / 40.0;
pub(crate) const A32: f64 = 9.0 / 40.0;
pub(crate) const A41: f64 = 44.0 / 45.0;
pub(crate) const A42: f64 = -56.0 / 15.0;
pub(crate) const A43: f64 = 32.0 / 9.0;
pub(crate) const A51: f64 = 19372.0 / 6561.0;
pub(crate) const A52: f64 = -25360.0 / 2187.0;
pub(crate) const A53: f64 = 64448.0 / 6561.0;
pub(crate) const A54: f64 = -212.0 / 729.0;
pub(crate) const A61: f64 = 9017.0 / 3168.0;
pub(crate) const A62: f64 = -355.0 / 33.0;
pub(crate) const A63: f64 = 46732.0 / 5247.0;
pub(crate) const A64: f64 = 49.0 / 176.0;
pub(crate) const A65: f64 = -5103.0 / 18656.0;
pub(crate) const A71: f64 = 35.0 / 384.0;
pub(crate) const A73: f64 = 500.0 / 1113.0;
pub(crate) const A74: f64 = 125.0 / 192.0;
pub(crate) const A75: f64 = -2187.0 / 6784.0;
pub(crate) const A76: f64 = 11.0 / 84.0;
pub(crate) const E1: f64 = 71.0 / 57600.0;
pub(crate) const E3: f64 = -71.0 / 16695.0;
pub(crate) const E4: f64 = 71.0 / 1920.0;
pub(crate) const E5: f64 = -17253.0 / 339200.0;
pub(crate) const E6: f64 = 22.0 / 525.0;
pub(crate) const E7: f64 = -1.0 / 40.0;
pub(crate) const D1: f64 = -12715105075.0 / 11282082432.0;
pub(crate) const D3: f64 = 87487479700.0 / 32700410799.0;
pub(crate) const D4: f64 = -10690763975.0 / 1880347072.0;
pub(crate) const D5: f64 = 701980252875.0 / 199316789632.0;
pub(crate) const D6: f64 = -1453857185.0 / 822651844.0;
pub(crate) const D7: f64 = 69997945.0 / 29380423.0;

/// `x + h·Σ aᵢ·kᵢ`.
#[inline]
pub(crate) fn combine<const D: usize>(
    x: &[f64; D],
    h: f64,
    terms: &[(f64, &[f64; D])],
) -> [f64; D] {
    let mut y = *x;
    for (a, k) in terms {
        let ha = h * a;
        for (yi, ki) in y.iter_mut().zip(k.iter()) {
            *yi += ha * ki;
        }
    }
    y
}

/// One Dormand–Prince step of `h` from `x` at `t`, not yet accepted: its stages (the first
/// `k1`, the derivative at `x`, given), the fifth-order result and its error estimate, and
/// what the derivative `f` returned besides the derivative at the result (the forces there).
pub(crate) struct Trial<const D: usize, S> {
    pub(crate) x: [f64; D],
    pub(crate) err: [f64; D],
    pub(crate) k: [[f64; D]; 7],
    pub(crate) forces: S,
}

/// Takes the step ([`Trial`]); `f(y, t)` is the model's derivative at `y` and `t` with its
/// forces.
pub(crate) fn trial<const D: usize, S>(
    x: &[f64; D],
    k1: [f64; D],
    t: f64,
    h: f64,
    f: impl Fn(&[f64; D], f64) -> ([f64; D], S),
) -> Trial<D, S> {
    let (k2, _) = f(&combine(x, h, &[(A21, &k1)]), t + C2 * h);
    let (k3, _) = f(&combine(x, h, &[(A31, &k1), (A32, &k2)]), t + C3 * h);
    let (k4, _) = f(
        &combine(x, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]),
        t + C4 * h,
    );
    let (k5, _) = f(
        &combine(x, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
        t + C5 * h,
    );
    let (k6, _) = f(
        &combine(
            x,
            h,
            &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
        ),
        t + h,
    );
    let y = combine(
        x,
        h,
        &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
    );
    let (k7, forces) = f(&y, t + h);
    let err = combine(
        &[0.0; D],
        h,
        &[
            (E1, &k1),
            (E3, &k3),
            (E4, &k4),
            (E5, &k5),
            (E6, &k6),
            (E7, &k7),
        ],
    );
    Trial {
        x: y,
        err,
        k: [k1, k2, k3, k4, k5, k6, k7],
        forces,
    }
}

/// The continuous extension of a Dormand–Prince step (order 4) over the first `N` of a
/// model's states (its motion; the energies' quadrature states are not read inside a step).
pub(crate) struct Dense<const N: usize> {
    r: [[f64; N]; 5],
}

impl<const N: usize> Dense<N> {
    /// The extension of the step from `x0` to `x1` over `h` with the stages `k`.
    pub(crate) fn new<const D: usize>(
        x0: &[f64; D],
        x1: &[f64; D],
        k: &[[f64; D]; 7],
        h: f64,
    ) -> Dense<N> {
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            let diff = x1[i] - x0[i];
            let b = h * k[0][i] - diff;
            r[0][i] = x0[i];
            r[1][i] = diff;
            r[2][i] = b;
            r[3][i] = diff - h * k[6][i] - b;
            r[4][i] = h
                * (D1 * k[0][i]
                    + D3 * k[2][i]
                    + D4 * k[3][i]
                    + D5 * k[4][i]
                    + D6 * k[5][i]
                    + D7 * k[6][i]);
        }
        Dense { r }
    }

    /// The state at `σ` of the step (`σ` from 0 to 1): the first `N` entries, the rest 0.
    pub(crate) fn at<const D: usize>(&self, sigma: f64) -> [f64; D] {
        let s1 = 1.0 - sigma;
        let mut x = [0.0; D];
        for (i, xi) in x.iter_mut().take(N).enumerate() {
            let r = |j: usize| self.r[j][i];
            *xi = r(0) + sigma * (r(1) + s1 * (r(2) + sigma * (r(3) + s1 * r(4))));
        }
        x
    }
}

/// The error `err` of a step from `x0` to `x1` against the tolerances over the first `n`
/// states (accepted at most 1): the root mean square of each error over
/// `atol(i) + relative·max(|x0ᵢ|, |x1ᵢ|)`.
pub(crate) fn error_norm<const D: usize>(
    (x0, x1, err): (&[f64; D], &[f64; D], &[f64; D]),
    n: usize,
    relative: f64,
    atol: impl Fn(usize) -> f64,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..n {
        let scale = atol(i) + relative * x0[i].abs().max(x1[i].abs());
        let e = err[i] / scale;
        sum += e * e;
    }
    (sum / n as f64).sqrt()
}

/// The earliest element to leave its region during a step, and the share of the step just
/// past where it does: `arguments(σ)` gives every element's argument at the share `σ` of the
/// step (`σ = 0` its start, on the continuous extension between), `margin(args, e)` how far
/// element `e` is inside the region it keeps during the step (negative outside). The
/// arguments are probed at the quarters; from the last probe still inside, the crossing is
/// where the margin passes −tol/2, found by the Illinois variant of regula falsi
/// (superlinear, and never leaving the bracket), down to a margin within [−tol, −tol/2) or a
/// bracket of 2⁻⁴⁵ of the step.
pub(crate) fn first_crossing<const E: usize>(
    arguments: impl Fn(f64) -> [f64; E],
    margin: impl Fn(&[f64; E], usize) -> f64,
) -> Option<(usize, f64)> {
    let probes = [0.25, 0.5, 0.75, 1.0].map(|sigma| (sigma, arguments(sigma)));
    let mut best: Option<(usize, f64)> = None;
    for e in 0..E {
        let Some(&(beyond, _)) = probes
            .iter()
            .find(|(_, args)| margin(args, e) < -CROSSING_TOLERANCE)
        else {
            continue;
        };
        let lo = beyond - 0.25;
        if best.is_some_and(|(_, s)| s <= lo) {
            continue;
        }
        let g = |sigma: f64| margin(&arguments(sigma), e) + 0.5 * CROSSING_TOLERANCE;
        let (g_lo, g_hi) = (g(lo), g(beyond));
        let hi = if g_lo < 0.0 {
            // Already past within the tolerance at the probe: the crossing is there.
            lo
        } else {
            illinois::narrow(g, lo, beyond, g_lo, g_hi, LOCATE_ITERATIONS, |b| {
                b.g_hi_true >= -0.5 * CROSSING_TOLERANCE || b.hi - b.lo <= LOCATE_BRACKET
            })
            .hi
        };
        if best.is_none_or(|(_, s)| hi < s) {
            best = Some((e, hi));
        }
    }
    best
}

/// [`first_crossing`] within the step `trial` of `h` from `x0` at `t`: the arguments read at
/// the step's start, its end, and on its continuous extension ([`Dense`], over the first `N`
/// states) between, `arguments(x, time)` forming them from a state and its time.
pub(crate) fn first_crossing_in_step<const N: usize, const D: usize, const E: usize, S>(
    (x0, t, h): (&[f64; D], f64, f64),
    trial: &Trial<D, S>,
    arguments: impl Fn(&[f64; D], f64) -> [f64; E],
    margin: impl Fn(&[f64; E], usize) -> f64,
) -> Option<(usize, f64)> {
    let dense = Dense::<N>::new(x0, &trial.x, &trial.k, h);
    first_crossing(
        |sigma: f64| {
            if sigma == 0.0 {
                return arguments(x0, t);
            }
            let x = if sigma == 1.0 {
                trial.x
            } else {
                dense.at(sigma)
            };
            arguments(&x, t + sigma * h)
        },
        margin,
    )
}
