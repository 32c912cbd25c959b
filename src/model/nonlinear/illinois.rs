//! The Illinois variant of regula falsi shared by the crossing searches of the half-car's and
//! the full vehicle's non-linear runs: superlinear, and never leaving its bracket.

/// A bracket `[lo, hi]` of a root of `g`, `g(lo) ≥ 0 > g(hi)`, with the values the method
/// carries (`g_lo`, `g_hi` halved where one side is kept twice in a row) and `g(hi)` itself.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Bracket {
    pub lo: f64,
    pub hi: f64,
    pub g_lo: f64,
    pub g_hi: f64,
    pub g_hi_true: f64,
}

/// Narrows `[lo, hi]` (with `g_lo = g(lo) ≥ 0 > g_hi = g(hi)`) for at most `iterations` steps,
/// stopping first where `done` holds: each step takes the secant's root (the midpoint when
/// that falls outside), keeps the side where `g` changes sign, and halves the value carried
/// at an end kept twice in a row.
pub(crate) fn narrow(
    mut g: impl FnMut(f64) -> f64,
    lo: f64,
    hi: f64,
    g_lo: f64,
    g_hi: f64,
    iterations: usize,
    done: impl Fn(&Bracket) -> bool,
) -> Bracket {
    let mut b = Bracket {
        lo,
        hi,
        g_lo,
        g_hi,
        g_hi_true: g_hi,
    };
    let mut side = 0;
    for _ in 0..iterations {
        if done(&b) {
            break;
        }
        let mut sigma = (b.lo * b.g_hi - b.hi * b.g_lo) / (b.g_hi - b.g_lo);
        if !(sigma > b.lo && sigma < b.hi) {
            sigma = 0.5 * (b.lo + b.hi);
        }
        let gs = g(sigma);
        if gs < 0.0 {
            b.hi = sigma;
            b.g_hi = gs;
            b.g_hi_true = gs;
            if side == -1 {
                b.g_lo *= 0.5;
            }
            side = -1;
        } else {
            b.lo = sigma;
            b.g_lo = gs;
            if side == 1 {
                b.g_hi *= 0.5;
            }
            side = 1;
        }
    }
    b
}
