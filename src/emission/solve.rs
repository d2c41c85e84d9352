//! The safeguarded root finder every non-closed-form inverse CDF uses.
//!
//! The problem is always the same: a variable `e` on `[0, end]`, a mass
//! `M(e)` that grows from 0 to a total, and a target mass; find `e`. Each
//! model supplies, at any `e`, the mass below and the mass above (each
//! computed so that it keeps its relative precision where it is small)
//! and the density `M'(e)`.
//!
//! Near an end where the density vanishes like a power (the smoothstep's
//! cubic outer edge, `(1 − u)^t` at the cut, `x` at a disc's centre), the
//! mass behaves like `e^κ`, and Newton's method on `M` slows to linear
//! convergence (ratio `1 − 1/κ`). So every step here is Newton's method on
//! `ln M` against `ln e`, measured from the end the target is nearer to:
//! exact for a pure power, quadratic elsewhere. Where the density falls
//! off faster than any power (a large tightness makes it nearly
//! exponential) that step can overshoot; then a plain Newton step on `M`
//! is tried. A step that leaves the
//! bracket of known signs and a Newton step that does too are replaced by
//! bisection (geometric when the
//! bracket spans more than a factor of 4), so the iteration always
//! converges; it stops when the step is below two units in the last place
//! of `e` (or of its distance to `end`), when the residual is below the
//! rounding of the masses, or after [`MAX_STEPS`].

use super::math;

/// At most this many evaluations of the mass per inversion. The measured
/// mean and maximum are in the README's "Emission" section; this cap is
/// never reached there (bisection alone would need fewer than 64 steps to
/// reach `f64` resolution from any bracket of one binade or less, and the
/// geometric steps shrink wide brackets by binades).
pub(crate) const MAX_STEPS: u32 = 64;

/// What a model says at one `e`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Mass {
    /// `M(e)`: the mass on `[0, e]`.
    pub(crate) below: f64,
    /// The mass on `[e, end]`.
    pub(crate) above: f64,
    /// `M'(e)`.
    pub(crate) density: f64,
    /// The absolute rounding error of `above` where it is computed as a
    /// difference from the total (0 where it has a form of its own;
    /// `below` always has): residuals below it are noise, and stop the
    /// iteration.
    pub(crate) above_rounding: f64,
}

/// The mass wanted below the root and above it: both are given, each
/// computed from the sample without cancellation, and the one that is
/// smaller decides the residual.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Target {
    pub(crate) below: f64,
    pub(crate) above: f64,
}

/// The root of `M(e) = target` on `[0, end]`, starting at `start`, and the
/// number of mass evaluations it took.
pub(crate) fn invert(
    mass: impl Fn(f64) -> Mass,
    end: f64,
    target: Target,
    start: f64,
) -> (f64, u32) {
    if target.below <= 0.0 {
        return (0.0, 0);
    }
    if target.above <= 0.0 {
        return (end, 0);
    }
    let from_start = target.below <= target.above;
    let (mut lo, mut hi) = (0.0, end);
    let mut e = if start > 0.0 && start < end {
        start
    } else {
        0.5 * end
    };
    for step in 1..=MAX_STEPS {
        let m = mass(e);
        // The residual M(e) − target, from the better-conditioned side.
        let (have, want) = if from_start {
            (m.below, target.below)
        } else {
            (target.above, m.above)
        };
        let residual = have - want;
        if residual > 0.0 {
            hi = e;
        } else if residual < 0.0 {
            lo = e;
        } else {
            return (e, step);
        }
        if libm::fabs(residual)
            <= 4.0 * f64::EPSILON * have.max(want) + if from_start { 0.0 } else { m.above_rounding }
        {
            return (e, step);
        }
        // Newton on ln(mass) against ln(distance from the nearer end).
        let (raw, scale) = if from_start {
            let kappa = e * m.density / m.below;
            (e * math::exp(math::log(target.below / m.below) / kappa), e)
        } else {
            let d = end - e;
            let kappa = d * m.density / m.above;
            (
                end - d * math::exp(math::log(target.above / m.above) / kappa),
                d,
            )
        };
        // A step below the resolution of e (or of its distance to the
        // end) is convergence, whichever side of the root e is on.
        if libm::fabs(raw - e) <= 2.0 * f64::EPSILON * scale {
            return (raw.clamp(lo, hi), step);
        }
        let previous = e;
        e = if raw > lo && raw < hi {
            raw
        } else {
            let newton = e - residual / m.density;
            if newton > lo && newton < hi {
                newton
            } else {
                split(lo, hi, from_start, end)
            }
        };
        // The bracket has collapsed to a few ulps (where the mass's own
        // rounding makes it non-monotone at the last bit).
        if e == previous || hi - lo <= 4.0 * f64::EPSILON * hi {
            return (e, step);
        }
    }
    (e, MAX_STEPS)
}

/// Newton's method on `f(e) = 0` on `[0, end]` for an increasing `f`
/// given with its derivative, from `start`, with bisection whenever a
/// step leaves the bracket; stops when `|f|` is below `noise` (the
/// rounding of `f` itself), when the step is below two ulps of `e` or
/// when the bracket has collapsed. For masses that are polynomials in a
/// variable where the density does not vanish at the root's side, so that
/// the log-log step of [`invert`] is not needed.
pub(crate) fn newton(
    f: impl Fn(f64) -> (f64, f64),
    end: f64,
    start: f64,
    noise: f64,
) -> (f64, u32) {
    let (mut lo, mut hi) = (0.0, end);
    let mut e = if start > 0.0 && start < end {
        start
    } else {
        0.5 * end
    };
    for step in 1..=MAX_STEPS {
        let (value, slope) = f(e);
        if libm::fabs(value) <= noise {
            return (e, step);
        }
        if value > 0.0 {
            hi = e;
        } else if value < 0.0 {
            lo = e;
        } else {
            return (e, step);
        }
        let raw = e - value / slope;
        if libm::fabs(raw - e) <= 2.0 * f64::EPSILON * e {
            return (raw.clamp(lo, hi), step);
        }
        let previous = e;
        e = if raw > lo && raw < hi {
            raw
        } else {
            0.5 * (lo + hi)
        };
        if e == previous || hi - lo <= 4.0 * f64::EPSILON * hi {
            return (e, step);
        }
    }
    (e, MAX_STEPS)
}

/// Bisection of `[lo, hi]`: geometric on the side of the nearer end when
/// the bracket spans more than a factor of 4 there, so that a root many
/// binades from the end is found in as many steps as binades.
fn split(lo: f64, hi: f64, from_start: bool, end: f64) -> f64 {
    let (near, far) = if from_start {
        (lo, hi)
    } else {
        (end - hi, end - lo)
    };
    let mid = if near > 0.0 && far > 4.0 * near {
        libm::sqrt(near * far)
    } else if near == 0.0 && far > 0.0 {
        // The end itself is the bracket's edge: step one binade in.
        0.5 * far
    } else {
        0.5 * (near + far)
    };
    if from_start {
        mid
    } else {
        end - mid
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pure power mass e^k on [0, 1]: the log-log step is exact.
    fn power(k: f64) -> impl Fn(f64) -> Mass {
        move |e: f64| Mass {
            below: math::pow(e, k),
            above: 1.0 - math::pow(e, k),
            density: k * math::pow(e, k - 1.0),
            above_rounding: f64::EPSILON,
        }
    }

    #[test]
    fn a_pure_power_is_solved_in_a_few_steps() {
        for k in [0.5, 1.0, 3.0, 30.0] {
            for want in [1e-100, 1e-9, 0.3] {
                let (e, steps) = invert(
                    power(k),
                    1.0,
                    Target {
                        below: want,
                        above: 1.0 - want,
                    },
                    0.5,
                );
                // The mass at the root is the target, to the rounding of
                // e (one ulp, k ulps of e^k) and of the residual test.
                let error = (math::pow(e, k) / want - 1.0).abs();
                assert!(
                    error <= (k + 4.0) * 2.0 * f64::EPSILON,
                    "{k} {want}: {e}, mass off by {error:e}"
                );
                assert!(steps <= 6, "{k} {want}: {steps} steps");
            }
        }
    }

    #[test]
    fn the_bracket_catches_a_bad_start() {
        // A kink the power-law step misjudges: mass e on [0, ½], then
        // ½ + 10(e − ½) up to a total of 5.5.
        let mass = |e: f64| {
            let below = if e < 0.5 { e } else { 0.5 + 10.0 * (e - 0.5) };
            Mass {
                below,
                above: 5.5 - below,
                density: if e < 0.5 { 1.0 } else { 10.0 },
                above_rounding: 0.0,
            }
        };
        let (e, steps) = invert(
            mass,
            1.0,
            Target {
                below: 0.4,
                above: 5.1,
            },
            0.99,
        );
        assert!((e - 0.4).abs() < 1e-15, "{e}");
        assert!(steps < MAX_STEPS);
    }
}
