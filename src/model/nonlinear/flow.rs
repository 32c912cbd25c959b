//! The exact flow of a linear region over a sample interval as its Taylor series, and the
//! first crossing of an element's bound on it: shared by the half-car's and the full
//! vehicle's non-linear runs.

use crate::model::discretization::accumulate;
use crate::model::nonlinear::illinois;
use crate::model::nonlinear::{CROSSING_TOLERANCE, LOCATE_BRACKET, LOCATE_ITERATIONS};

/// Most terms of the Taylor series of a region's flow ([`Flow`]); a region whose series has
/// not converged by then (motion far faster than the sample step) is left to the
/// Dormand–Prince pair.
pub(crate) const FLOW_TERMS: usize = 24;
/// A term of the flow's series smaller than this share of the sum of the terms before it,
/// component by component, twice in a row, ends the series (below rounding).
const FLOW_CONVERGED: f64 = 1e-18;
/// Most crossings located on the exact flow in one sample interval before its rest is left
/// to the Dormand–Prince pair.
pub(crate) const MAX_FLOW_CROSSINGS: usize = 8;

/// The 3-point Gauss–Legendre rule on `[0, 1]`: `(node, weight)`.
const GAUSS3: [(f64, f64); 3] = [
    (0.5 - 0.387_298_334_620_741_7, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.5 + 0.387_298_334_620_741_7, 5.0 / 18.0),
];

/// How a sample interval is to be stepped, as the exact step found it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Exact {
    /// Stepped exactly within its region.
    Stepped,
    /// The region is linear, but an element leaves it within the interval.
    Leaves,
    /// The region is not linear (a stop pushes, a power law) or has no exponential.
    NotLinear,
}

/// The exact motion of a linear region from a state over (the rest of) a sample interval,
/// as its Taylor series in the time `σ` from that state: with the road linear in time,
/// `v(σ) = v₀ + v̇·σ` (the road heights under the wheels and the constant 1 of the intercepts), the flow of
/// `ẋ = A·x + B·v` is `x(σ) = Σ cₖ·σᵏ` with `c₀ = x₀`, `c₁ = A·c₀ + B·v₀`,
/// `c₂ = (A·c₁ + B·v̇)/2` and `cₖ₊₁ = A·cₖ/(k + 1)`. Over a sample step (‖A‖·h well below 1
/// in the vehicle's own modes) the terms fall factorially and the series is summed to
/// rounding: the region's exponential action without forming `e^{Aσ}` for every `σ` a
/// crossing search tries. Each element's argument is a fixed linear function of the state
/// and the road, so it is a series of the same kind, `p(σ) = Σ pₖ·σᵏ`, and a crossing is a
/// root of a scalar polynomial.
///
/// Generic over the model's `N` mechanical states and `E` elements: the half-car (8 states, 10
/// elements) and the full vehicle (14 states, 20 elements) fill the argument series from the
/// state series with their own geometry, after [`Flow::fill_states`].
pub(crate) struct Flow<const N: usize, const E: usize> {
    /// Terms of the series written (and to be read).
    pub(crate) terms: usize,
    /// The state series' terms.
    pub(crate) c: [[f64; N]; FLOW_TERMS],
    /// Per element, the series of its argument.
    pub(crate) p: [[f64; FLOW_TERMS]; E],
}

impl<const N: usize, const E: usize> Default for Flow<N, E> {
    fn default() -> Self {
        Flow {
            terms: 0,
            c: [[0.0; N]; FLOW_TERMS],
            p: [[0.0; FLOW_TERMS]; E],
        }
    }
}

impl<const N: usize, const E: usize> Flow<N, E> {
    /// Sets the state series to the flow of the region `ẋ = A·x + B·v` (`a`, `b` column-major,
    /// `N` rows) from `x0` with the inputs `v0` rising at `dv` over `span`; false (and this not
    /// to be read) where the series does not converge in [`FLOW_TERMS`] terms. Only the first
    /// `terms` terms are written; the caller then fills each element's argument series `p`
    /// from them.
    pub(crate) fn fill_states(
        &mut self,
        a: &[f64],
        b: &[f64],
        x0: &[f64],
        v0: &[f64],
        dv: &[f64],
        span: f64,
    ) -> bool {
        let c = &mut self.c;
        c[0].copy_from_slice(&x0[..N]);
        let mut sum = c[0].map(f64::abs);
        let mut scale = 1.0;
        let mut quiet = 0;
        let mut terms = 0;
        for k in 1..FLOW_TERMS {
            let mut next = [0.0; N];
            accumulate(&mut next, a, &c[k - 1]);
            match k {
                1 => accumulate(&mut next, b, v0),
                2 => accumulate(&mut next, b, dv),
                _ => {}
            }
            let inv = 1.0 / k as f64;
            for v in &mut next {
                *v *= inv;
            }
            c[k] = next;
            scale *= span;
            let mut largest: f64 = 0.0;
            for i in 0..N {
                let term = next[i].abs() * scale;
                if !term.is_finite() {
                    return false;
                }
                if term > 0.0 {
                    largest = largest.max(term / sum[i]);
                }
                sum[i] += term;
            }
            quiet = if largest <= FLOW_CONVERGED {
                quiet + 1
            } else {
                0
            };
            if quiet == 2 {
                terms = k + 1;
                break;
            }
        }
        if terms == 0 {
            return false;
        }
        self.terms = terms;
        true
    }

    /// The earliest exit on this flow within `span` of any of the `bounded` elements from
    /// its group's bounds `groups[e]` (an element whose group has none is skipped): the
    /// element and the time from the flow's start ([`Flow::first_exit`]).
    pub(crate) fn first_crossing(
        &self,
        bounded: &[usize],
        groups: &[(f64, f64); E],
        span: f64,
    ) -> Option<(usize, f64)> {
        let mut first: Option<(usize, f64)> = None;
        for &e in bounded {
            let bounds = groups[e];
            if !(bounds.0.is_finite() || bounds.1.is_finite()) {
                continue;
            }
            let before = first.map_or(f64::INFINITY, |(_, s)| s);
            if let Some(sigma) = self.first_exit(e, bounds, span, before)
                && sigma < before
            {
                first = Some((e, sigma));
            }
        }
        first
    }

    /// The energy a damper (element `e`, its force `k·v + c` on its argument, the velocity
    /// `v`) takes out over `[0, σ]` of this flow: the 3-point Gauss–Legendre quadrature of
    /// `F·v`.
    pub(crate) fn damper_energy(&self, e: usize, (k, c): (f64, f64), sigma: f64) -> f64 {
        let power: f64 = GAUSS3
            .iter()
            .map(|&(node, w)| {
                let v = self.arg(e, node * sigma);
                w * (k * v + c) * v
            })
            .sum();
        sigma * power
    }

    /// The state at `σ`.
    pub(crate) fn at(&self, sigma: f64) -> [f64; N] {
        let mut x = self.c[self.terms - 1];
        for ck in self.c[..self.terms - 1].iter().rev() {
            for (xi, ci) in x.iter_mut().zip(ck) {
                *xi = *xi * sigma + ci;
            }
        }
        x
    }

    /// Element `e`'s argument at `σ`.
    #[inline]
    pub(crate) fn arg(&self, e: usize, sigma: f64) -> f64 {
        self.p[e][..self.terms]
            .iter()
            .rev()
            .fold(0.0, |acc, &pk| acc * sigma + pk)
    }

    /// Element `e`'s argument's first and second derivatives at `σ`.
    pub(crate) fn arg_slopes(&self, e: usize, sigma: f64) -> (f64, f64) {
        let (mut d1, mut d2) = (0.0, 0.0);
        for k in (1..self.terms).rev() {
            let pk = self.p[e][k] * k as f64;
            d2 = d2 * sigma + d1;
            d1 = d1 * sigma + pk;
        }
        (d1, d2)
    }

    /// The earliest `σ` in `(0, span]`, before `before`, where element `e`'s argument has
    /// left `[lo − tol, hi + tol]`: just past its bound, by between half the tolerance and
    /// the tolerance (as a crossing located on the Dormand–Prince pair's extension), found by
    /// regula falsi (Illinois) in a bracket where the argument is monotone. `None` when it
    /// stays within.
    pub(crate) fn first_exit(
        &self,
        e: usize,
        (lo, hi): (f64, f64),
        span: f64,
        before: f64,
    ) -> Option<f64> {
        let tol = CROSSING_TOLERANCE;
        let p = &self.p[e][..self.terms];
        // Cheap and safe: the argument cannot move further than Σ|pₖ|·spanᵏ.
        let mut reach = 0.0;
        let mut scale = 1.0;
        for &pk in &p[1..] {
            scale *= span;
            reach += pk.abs() * scale;
        }
        if p[0] - reach >= lo - tol && p[0] + reach <= hi + tol {
            return None;
        }
        // The points to try in time order: the argument's extrema in the span (roots of
        // p′, from the quadratic of its first three terms and refined by Newton's method on
        // the whole series), the quarter points and the end.
        let mut points = [span; 7];
        points[..3].copy_from_slice(&[0.25 * span, 0.5 * span, 0.75 * span]);
        let mut count = 4;
        let (qa, qb, qc) = (3.0 * p.get(3).copied().unwrap_or(0.0), 2.0 * p[2], p[1]);
        let roots = quadratic_roots(
            (qa, qb, qc),
            qa.abs() * span <= 1e-14 * (qb.abs() + qc.abs() / span),
        );
        for mut r in roots {
            if !(r > -0.5 * span && r < 1.5 * span) {
                continue;
            }
            for _ in 0..4 {
                let (d1, d2) = self.arg_slopes(e, r);
                if d2 == 0.0 {
                    break;
                }
                r -= d1 / d2;
            }
            if r > 0.0 && r < span {
                points[count] = r;
                count += 1;
            }
        }
        let points = &mut points[..count];
        // At most seven, the first four already in order: an insertion sort.
        for i in 1..points.len() {
            let mut j = i;
            while j > 0 && points[j - 1].total_cmp(&points[j]).is_gt() {
                points.swap(j - 1, j);
                j -= 1;
            }
        }
        let mut from = 0.0;
        for &sigma in points.iter() {
            if from >= before {
                return None;
            }
            let value = self.arg(e, sigma);
            let (bound, side) = if value > hi + tol {
                (hi, 1.0)
            } else if value < lo - tol {
                (lo, -1.0)
            } else {
                from = sigma;
                continue;
            };
            // g > 0 short of the crossing, < 0 past it by more than half the tolerance.
            let g = |s: f64| 0.5 * tol - side * (self.arg(e, s) - bound);
            let (a, b) = (from, sigma);
            let (g_a, g_b) = (g(a), g(b));
            if g_a < 0.0 {
                // Already past by more than half the tolerance (not by the whole): there.
                return Some(a);
            }
            let bracket = illinois::narrow(g, a, b, g_a, g_b, LOCATE_ITERATIONS, |k| {
                k.g_hi >= -0.5 * tol || k.hi - k.lo <= LOCATE_BRACKET * span
            });
            return Some(bracket.hi);
        }
        None
    }
}

/// The real roots of `qa·τ² + qb·τ + qc` (NaN where there is none), by the form that loses
/// no digits to cancellation; with `linear` (the caller finds `qa` negligible over its span)
/// the root of `qb·τ + qc`.
pub(crate) fn quadratic_roots((qa, qb, qc): (f64, f64, f64), linear: bool) -> [f64; 2] {
    let mut roots = [f64::NAN; 2];
    if linear {
        if qb != 0.0 {
            roots[0] = -qc / qb;
        }
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc >= 0.0 {
            let sq = disc.sqrt();
            let q = -0.5 * (qb + qb.signum() * sq);
            roots = [q / qa, if q != 0.0 { qc / q } else { f64::NAN }];
        }
    }
    roots
}
