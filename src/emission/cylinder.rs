//! A cylinder light's emission: the power through its cross-section, the
//! exact inverse CDF of where on the disc a ray starts, and its density,
//! in `f64`.
//!
//! With `x = ρ / falloff`, `r₀ = radius / falloff`, `b = 1 − r₀` and
//! `m = t + 1`, the profile is `A = (1 − x)^t · S` and an area is
//! `dA = falloff² · x dx dφ`, so the mass in `x` has density `x·A(x)`:
//!
//! - the inner disc `[0, x]` holds
//!   `(1 − (1 + m x)(1 − x)^m) / (m(m + 1)) = −expm1(λ(x)) / (m(m + 1))`,
//!   `λ(x) = log1pmx(m x) + m·log1pmx(−x)`, both terms `<= 0` (no
//!   cancellation; `log1pmx(y) = ln(1 + y) − y`); with no band the rest
//!   beyond `x`, with `y = 1 − x`, is `y^m (1 + m x) / (m(m + 1))`;
//! - the band, measured from the rim by `η = (1 − x)/b` (`η = 1` at the
//!   radius), holds `C(η) = b^m η^(t+3) B(η) / ((t + 3)(t + 4)(t + 5))`
//!   between the rim and `η`, with
//!   `B = (t + 9) + ζ(t + 3)(t + 9) + 2ζ²(t + 3)(t + 4) + r₀η(t + 3)(3(t + 5) − 2η(t + 4))`,
//!   `ζ = 1 − η`: every term positive (the expanded polynomial cancels by a
//!   factor `t` at the radius).
//!
//! The power is `2π falloff² (P_in + P_band)`.

use super::math;
use super::solve::{self, Mass, Target};
use super::special::{binomial_series, log1pmx, pow_ln};

/// Everything the emission of one cylinder light needs, computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct CylinderEmission {
    falloff: f64,
    tightness: f64,
    /// `radius / falloff` when there is a band, else 1 (the inner disc is
    /// the whole disc).
    r0: f64,
    band: bool,
    /// `b^(t+1)`, `b = 1 − r₀`.
    b_m: f64,
    /// The mass beyond `r₀` in the inner disc's own terms,
    /// [`tail`](Self::tail)`(r₀)`.
    tail_r0: f64,
    /// Masses of the inner disc, the band, and both, per unit `φ` and
    /// `falloff²`.
    p_in: f64,
    p_band: f64,
    p_c: f64,
}

impl CylinderEmission {
    /// From the light's parameters (scene units; `falloff > 0`).
    pub(crate) fn new(radius: f64, falloff: f64, tightness: f64) -> Self {
        let t = tightness;
        let m = t + 1.0;
        let band = radius > 0.0 && radius < falloff;
        let mut light = CylinderEmission {
            falloff,
            tightness: t,
            r0: 1.0,
            band,
            b_m: 0.0,
            tail_r0: 0.0,
            p_in: 1.0 / (m * (m + 1.0)),
            p_band: 0.0,
            p_c: 0.0,
        };
        if band {
            let r0 = radius / falloff;
            light.r0 = r0;
            light.b_m = pow_ln(math::log1p(-r0), m);
            light.p_in = light.inner_below(r0);
            light.tail_r0 = light.tail(r0);
            light.p_band = light.b_m * light.band_form(1.0);
        }
        light.p_c = light.p_in + light.p_band;
        light
    }

    /// `∫ A dA` over the cross-section, in scene units squared: +inf only
    /// where the integral itself is beyond `f64` (`falloff²` alone may be,
    /// when the tightness makes the mass per unit area small).
    pub(crate) fn power(&self) -> f64 {
        core::f64::consts::TAU * (self.falloff * (self.falloff * self.p_c))
    }

    pub(crate) fn falloff(&self) -> f64 {
        self.falloff
    }

    /// The profile at `x = ρ / falloff`.
    pub(crate) fn profile(&self, x: f64) -> f64 {
        if !(0.0..1.0).contains(&x) {
            return 0.0;
        }
        let tilt = pow_ln(math::log1p(-x), self.tightness);
        if !self.band || x <= self.r0 {
            return tilt;
        }
        let p = (1.0 - x) / (1.0 - self.r0);
        tilt * (p * p * (3.0 - 2.0 * p))
    }

    /// `x = ρ / falloff` for the first sample dimension `u` (in
    /// `[0, 1]`), monotone in `u`, and the root finder's iterations.
    pub(crate) fn sample_radius(&self, u: f64) -> (f64, u32) {
        if u >= 1.0 {
            // The rim, even where the band's mass underflows.
            return (1.0 - f64::EPSILON / 2.0, 0);
        }
        let mass = u * self.p_c;
        let rest = (1.0 - u) * self.p_c;
        let (x, steps) = if self.tightness == 0.0 {
            self.sample_flat(mass, rest)
        } else if mass <= self.p_in || !self.band {
            // Beyond x within the inner disc: the inner disc less the mass,
            // or the rest less the band, whichever subtracts the smaller
            // quantity (its rounding is what the difference inherits).
            let above = if !self.band {
                rest
            } else if self.p_in <= self.p_band {
                self.p_in - mass
            } else {
                rest - self.p_band
            };
            let target = Target {
                below: mass.min(self.p_in),
                above: above.max(0.0),
            };
            solve::invert(
                |x| self.inner_state(x),
                self.r0,
                target,
                self.inner_start(target),
            )
        } else {
            self.sample_band((mass - self.p_in).max(0.0), rest)
        };
        (x.clamp(0.0, 1.0 - f64::EPSILON / 2.0), steps)
    }

    /// Tightness 0 (POV-Ray's default), mostly without a transcendental
    /// function: the inner disc's mass is `x²/2`, so `x = √(2·mass)`, and
    /// on the rim's side of the band `C(η)` is a polynomial, inverted by
    /// Newton's method.
    fn sample_flat(&self, mass: f64, rest: f64) -> (f64, u32) {
        if mass <= self.p_in || !self.band {
            return (libm::sqrt(2.0 * mass.min(self.p_in)), 0);
        }
        let b = 1.0 - self.r0;
        let band_mass = mass - self.p_in;
        if band_mass <= rest {
            return self.sample_band(band_mass, rest);
        }
        // Nearer the rim, where C(η) grows like η³: Newton on C from a
        // cube-root start.
        let slope = |eta: f64| b * (1.0 - b * eta) * eta * eta * (3.0 - 2.0 * eta);
        let start = math::cbrt(rest / self.p_band);
        let noise = 4.0 * f64::EPSILON * rest;
        let (eta, steps) = solve::newton(
            |eta| (self.band_from_rim(eta) - rest, slope(eta)),
            1.0,
            start,
            noise,
        );
        (1.0 - b * eta, steps)
    }

    /// A point in the band, with `band_mass` wanted between the radius and
    /// it and `rest` between it and the rim. The root finder works in the
    /// distance from the end the target is nearer to, `ζ = (x − r₀)/b`
    /// from the radius or `η = (1 − x)/b` from the rim, so that `x` keeps
    /// its resolution next to either edge (the band's mass next to the
    /// radius grows only like `r₀ ζ`, and `1 − bη` would round it to
    /// multiples of `2^-53`).
    fn sample_band(&self, band_mass: f64, rest: f64) -> (f64, u32) {
        let b = 1.0 - self.r0;
        if band_mass <= rest {
            let target = Target {
                below: band_mass,
                above: rest,
            };
            // The mass grows like r₀(1 − r₀)^t b ζ, or b²ζ²/2 for r₀ → 0.
            let linear = band_mass / (b * self.r0 * pow_ln(math::log1p(-self.r0), self.tightness));
            let start = linear.min(libm::sqrt(2.0 * band_mass) / b).min(0.5);
            let (zeta, steps) =
                solve::invert(|zeta| self.band_state_from_radius(zeta), 1.0, target, start);
            (self.r0 + b * zeta, steps)
        } else {
            let target = Target {
                below: rest,
                above: band_mass,
            };
            let (eta, steps) = solve::invert(
                |eta| self.band_state(eta),
                1.0,
                target,
                self.band_start(target),
            );
            (1.0 - b * eta, steps)
        }
    }

    /// The band at `ζ` from the radius: mass between the radius and `ζ` is
    /// "below".
    fn band_state_from_radius(&self, zeta: f64) -> Mass {
        let t = self.tightness;
        let b = 1.0 - self.r0;
        let eta = 1.0 - zeta;
        let x = self.r0 + b * zeta;
        let above = self.band_from_rim(eta);
        Mass {
            below: self.band_from_radius(zeta),
            above,
            density: b * x * pow_ln(math::log1p(-x), t) * eta * eta * (3.0 - 2.0 * eta),
            above_rounding: 4.0 * f64::EPSILON * above,
        }
    }

    /// The inner disc's formula for the mass beyond `x` (out to the rim):
    /// `(1 − x)^m (1 + m x) / (m(m + 1))`, each factor from a logarithm,
    /// small where it is small.
    fn tail(&self, x: f64) -> f64 {
        let m = self.tightness + 1.0;
        math::exp(m * math::log1p(-x) + math::log1p(m * x)) / (m * (m + 1.0))
    }

    /// The band's mass between the radius and `ζ = 1 − η` (`η` from the
    /// rim), without
    /// the cancellation of `P_band − C(η)` next to the radius (where the
    /// density is only `r₀`): with `ζ = 1 − η`,
    /// `b^m ∫₀^ζ (r₀ + b z)(1 + 2z)(1 − z)^(t+2) dz`, the binomial series
    /// of `(1 − z)^(t+2)` term by term while `ζ(t + 3) <= 2.5` (every
    /// bracket positive), and `P_band − C(η)` beyond, where `C(η)` is at
    /// most a tenth of `P_band`.
    fn band_from_radius(&self, zeta: f64) -> f64 {
        let t = self.tightness;
        if zeta * (t + 3.0) > 2.5 {
            return (self.p_band - self.band_from_rim(1.0 - zeta)).max(0.0);
        }
        let b = 1.0 - self.r0;
        let (c0, c1, c2) = (self.r0, b + 2.0 * self.r0, 2.0 * b);
        let sum = binomial_series(-zeta, t + 2.0, |k| {
            let k = k as f64;
            c0 / (k + 1.0) + zeta * (c1 / (k + 2.0) + zeta * c2 / (k + 3.0))
        });
        self.b_m * zeta * sum
    }

    /// The band's mass between the rim and `η`, `C(η)`; a polynomial at
    /// tightness 0 (`η³`, no logarithm).
    fn band_from_rim(&self, eta: f64) -> f64 {
        let t = self.tightness;
        let power = if t == 0.0 {
            eta * eta * eta
        } else {
            pow_ln(math::log(eta), t + 3.0)
        };
        self.b_m * power * self.band_form(eta)
    }

    /// The inner disc's mass on `[0, x]`.
    fn inner_below(&self, x: f64) -> f64 {
        let m = self.tightness + 1.0;
        let lambda = log1pmx(m * x) + m * log1pmx(-x);
        -math::expm1(lambda) / (m * (m + 1.0))
    }

    fn inner_state(&self, x: f64) -> Mass {
        let t = self.tightness;
        let below = self.inner_below(x);
        // Beyond x within the inner disc: with no band, the tail to the
        // rim; with one, a difference from the inner disc's total or of
        // tails, whichever subtracts the smaller quantity.
        let tail = self.tail(x);
        let (above, base) = if !self.band {
            (tail, 0.0)
        } else if self.p_in <= self.tail_r0 {
            (self.p_in - below, self.p_in)
        } else {
            (tail - self.tail_r0, tail)
        };
        Mass {
            below,
            above: above.max(0.0),
            density: x * pow_ln(math::log1p(-x), t),
            above_rounding: 4.0 * f64::EPSILON * base,
        }
    }

    /// A start for the inner disc: `x² / 2` bounds the mass below from
    /// above, and with no band `y^m / m` bounds the mass beyond from
    /// above; either gives a bound of the root on its side.
    fn inner_start(&self, target: Target) -> f64 {
        if target.below <= target.above || self.band {
            libm::sqrt(2.0 * target.below).min(0.5 * self.r0)
        } else {
            let m = self.tightness + 1.0;
            1.0 - math::pow(m * target.above, 1.0 / m)
        }
    }

    /// `B(η) / ((t + 3)(t + 4)(t + 5))`, `B` of the module documentation,
    /// with the divisions taken term by term: `B` grows like `t²` and the
    /// product like `t³`, so that each alone overflows for a tightness far
    /// below `f64::MAX` (`B` by 1.3e154, the product by 5.6e102), where
    /// the quotient is still below 1. In that form
    /// `[(t + 9)/((t + 3)(t + 4)) + ζ(1 + 5/(t + 4)) + 2ζ² + r₀η(3 − 2η + 3/(t + 4))] / (t + 5)`,
    /// every term positive.
    fn band_form(&self, eta: f64) -> f64 {
        let t = self.tightness;
        let zeta = 1.0 - eta;
        let over = 1.0 / (t + 4.0);
        ((t + 9.0) / (t + 3.0) * over
            + zeta * (1.0 + 5.0 * over)
            + 2.0 * zeta * zeta
            + self.r0 * eta * (3.0 - 2.0 * eta + 3.0 * over))
            / (t + 5.0)
    }

    /// The band at `η` (from the rim): mass between the rim and `η` is
    /// "below".
    fn band_state(&self, eta: f64) -> Mass {
        let t = self.tightness;
        let b = 1.0 - self.r0;
        let below = self.band_from_rim(eta);
        // dC/dη = b · x (bη)^t η²(3 − 2η), x = 1 − bη.
        let x = 1.0 - b * eta;
        let density = b * x * pow_ln(math::log(b * eta), t) * eta * eta * (3.0 - 2.0 * eta);
        let above = self.band_from_radius(1.0 - eta);
        Mass {
            below,
            above,
            density,
            above_rounding: 4.0 * f64::EPSILON * above,
        }
    }

    /// A start for the band: `C(η) ≈ P_band · η^(t+3)` near the rim.
    fn band_start(&self, target: Target) -> f64 {
        let total = target.below + target.above;
        math::pow(target.below / total, 1.0 / (self.tightness + 3.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_band_is_the_beta_integral() {
        for t in [0.0, 1.0, 7.3] {
            let e = CylinderEmission::new(0.0, 2.0, t);
            let want = core::f64::consts::TAU * 4.0 / ((t + 1.0) * (t + 2.0));
            assert!((e.power() - want).abs() <= 4.0 * f64::EPSILON * want);
        }
    }

    /// The band's mass from the radius, by its series, against Simpson's
    /// rule on the density, and added to the mass from the rim.
    #[test]
    fn band_mass_from_the_radius_matches_quadrature_and_the_rim_side() {
        for (r0, t) in [(1e-5, 0.5), (0.3, 7.3), (0.75, 0.0), (0.5, 100.0)] {
            let e = CylinderEmission::new(r0, 1.0, t);
            let b = 1.0 - r0;
            let density = |x: f64| {
                let p = (1.0 - x) / b;
                x * libm::pow(1.0 - x, t) * p * p * (3.0 - 2.0 * p)
            };
            for eta in [0.999, 0.99, 0.9, 0.5] {
                let x = 1.0 - b * eta;
                let n = 20_000;
                let h = (x - r0) / n as f64;
                let mut simpson = density(r0) + density(x);
                for i in 1..n {
                    simpson += density(r0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
                }
                simpson *= h / 3.0;
                let series = e.band_from_radius(1.0 - eta);
                assert!(
                    (series - simpson).abs() <= 1e-12 * simpson,
                    "{r0} {t} {eta}: {series} vs {simpson}"
                );
                let whole = series + e.band_from_rim(eta);
                assert!(
                    (whole - e.p_band).abs() <= 1e-14 * e.p_band,
                    "{r0} {t} {eta}"
                );
            }
        }
    }

    #[test]
    fn band_mass_from_the_rim_reaches_the_total_at_the_radius() {
        let e = CylinderEmission::new(0.75, 1.0, 0.0);
        // t = 0: the disc out to 0.75 holds 0.75²/2; the band
        // ∫ x S dx over [0.75, 1].
        let inner = 0.75 * 0.75 / 2.0;
        assert!((e.p_in - inner).abs() < 1e-16);
        let s = |x: f64| {
            let p = (1.0 - x) / 0.25;
            x * p * p * (3.0 - 2.0 * p)
        };
        // Simpson's rule on a cubic·linear (degree 4): 2 000 panels is plenty.
        let n = 2000;
        let h = 0.25 / n as f64;
        let mut band = s(0.75) + s(1.0);
        for i in 1..n {
            band += s(0.75 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        band *= h / 3.0;
        assert!((e.p_band - band).abs() < 1e-14, "{} vs {band}", e.p_band);
    }
}
