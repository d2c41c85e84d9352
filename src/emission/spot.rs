//! A spotlight's emission: total power, the exact inverse CDF of its
//! profile, and its density, all in `f64` from the versines the light was
//! built with.
//!
//! The profile in the versine `v = 1 − cos θ` is `A(v) = (1 − v)^t · S`,
//! and a solid angle is `dω = dv dφ`, so the power is `2π ∫ A dv` and
//! sampling `θ` is inverting the CDF of `A(v)` on `[0, v_max]`; `φ` is
//! uniform. With `vR`, `vF` the versines of the radius and falloff,
//! `cR = 1 − vR`, `w = vF − vR` and `a = w / cR`:
//!
//! - the inner cone `[0, vR]` holds `P_in = E_R / (t + 1)` with
//!   `E_R = 1 − cR^(t+1) = −expm1((t + 1)·log1p(−vR))`, and inverts in
//!   closed form, `v = −expm1(log1p(−τ·E_R) / (t + 1))`;
//! - the band `v = vR + w·q`, `q ∈ [0, q_max]`, holds
//!   `P_band = w · cR^t · J` with `J = G(q_max)`, where
//!   `G(q) = ∫₀^q (1 − a x)^t g(x) dx` and `g(q) = (1 − q)²(1 + 2q)` is the
//!   smoothstep seen from the band's inner edge; `q_max = 1` unless the
//!   band passes 90°, where it is cut at `c = 0`, `q = 1/a`.
//!
//! `G` has two forms (`band_mass`): a binomial series, used while
//! `a·q·(t + 1) <= 2.5` (and `a·q <= 0.75` unless `t` is an integer), and
//! the antiderivative from integrating by parts four times (`g''' = 12`),
//!
//! ```text
//! G = (1 − r^(t+1) g)/y₁ + 6q(1 − q) r^(t+2)/Y₂ − 6(1 − (1 − 2q) r^(t+3))/Y₃ + 12(1 − r^(t+4))/Y₄
//! ```
//!
//! with `r = 1 − a q`, `y_j = a(t + j)` and `Y_k = y₁⋯y_k`. Each is used
//! where its terms do not cancel: the series' terms fall fast there, and
//! the antiderivative's first term dominates where it is used. That is
//! what keeps full precision for cones from 0.001° to 90° and tightness
//! up to 1000, where the textbook antiderivative in cosines, whose terms
//! are about `1/(w(t + 1))³` times the result, loses everything.

use super::math;
use super::solve::{self, Mass, Target};
use super::special::{binomial_series, one_minus_pow_ln, pow_ln, SERIES_TERMS};
use crate::curves::angle::cos_and_versine_deg;

/// Where the profile lives.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    /// `(1 − v)^t` on `[0, edge]`, nothing beyond: a hard edge at the
    /// radius (`edge = vR`), or the radius at 90° or more (no band,
    /// `edge = 1`, the 90° cut).
    Cap,
    /// The inner cone and a smooth band.
    Band,
}

/// One draw of the angle from the axis.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Drawn {
    /// The versine `1 − cos θ`.
    pub(crate) v: f64,
    /// The profile at `v`.
    pub(crate) profile: f64,
    /// The root finder's iterations (0 in closed form), for the tests
    /// that measure them.
    #[cfg_attr(not(test), allow(dead_code))]
    pub(crate) steps: u32,
}

/// Everything the emission of one spotlight needs, computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SpotEmission {
    shape: Shape,
    tightness: f64,
    /// The inner cone's (or cap's) edge, in `v`.
    v_r: f64,
    /// The band's outer edge, `vF` (not beyond 1).
    v_f: f64,
    /// The band's width in `v`, `vF − vR`, and relative width `w / cR`.
    w: f64,
    a: f64,
    /// `G`'s upper limit: 1, or `1/a` when the band is cut at 90°.
    q_max: f64,
    /// `1 − cR^(t+1)`.
    e_r: f64,
    /// `cR^t`.
    c_r_t: f64,
    /// `G(q_max)`.
    j: f64,
    /// `1 − (1 − a q_max)^(t+1)`: the tilt's own mass on the band, for
    /// the root finder's start.
    tilt_mass: f64,
    /// `H(q_max)`, the antiderivative's `q`-dependent part at the outer
    /// edge (see [`band_above`](Self::band_above)).
    h_max: f64,
    /// Masses of the inner cone, the band and both, per unit `φ`.
    p_in: f64,
    p_band: f64,
    p_c: f64,
}

impl SpotEmission {
    /// From the light's parameters (degrees), with the versines exactly as
    /// the attenuation's profile has them.
    pub(crate) fn new(radius_deg: f64, falloff_deg: f64, tightness: f64) -> Self {
        let (cos_r, v_r) = cos_and_versine_deg(radius_deg);
        let (_, v_f) = cos_and_versine_deg(falloff_deg);
        let t = tightness;
        let cap = |edge: f64| {
            // edge = 1: log1p(−1) = −inf, so E = 1 (the whole hemisphere).
            let e_r = one_minus_pow_ln(math::log1p(-edge), t + 1.0);
            SpotEmission {
                shape: Shape::Cap,
                tightness: t,
                v_r: edge,
                v_f: edge,
                w: 0.0,
                a: 0.0,
                q_max: 0.0,
                e_r,
                c_r_t: 0.0,
                j: 0.0,
                tilt_mass: 0.0,
                h_max: 0.0,
                p_in: e_r / (t + 1.0),
                p_band: 0.0,
                p_c: e_r / (t + 1.0),
            }
        };
        if cos_r <= 0.0 {
            return cap(1.0);
        }
        if v_f <= v_r {
            return cap(v_r);
        }
        let ln_c_r = math::log1p(-v_r);
        let e_r = one_minus_pow_ln(ln_c_r, t + 1.0);
        let c_r_t = pow_ln(ln_c_r, t);
        let w = v_f - v_r;
        let c_r = 1.0 - v_r;
        let a = w / c_r;
        let q_max = if v_f < 1.0 { 1.0 } else { c_r / w };
        let mut light = SpotEmission {
            shape: Shape::Band,
            tightness: t,
            v_r,
            v_f: v_f.min(1.0),
            w,
            a,
            q_max,
            e_r,
            c_r_t,
            j: 0.0,
            tilt_mass: one_minus_pow_ln(math::log1p(-(a * q_max).min(1.0)), t + 1.0),
            h_max: 0.0,
            p_in: e_r / (t + 1.0),
            p_band: 0.0,
            p_c: 0.0,
        };
        light.j = light.band_mass(q_max).0;
        light.h_max = if q_max < 1.0 {
            0.0
        } else {
            -minus_h(t, a, 1.0)
        };
        light.p_band = w * c_r_t * light.j;
        light.p_c = light.p_in + light.p_band;
        light
    }

    /// `∫ A dω` over the sphere, in steradians.
    pub(crate) fn power(&self) -> f64 {
        core::f64::consts::TAU * self.p_c
    }

    /// The profile at versine `v`, from the same quantities the sampler
    /// inverts (so the density and the sampler agree to rounding).
    pub(crate) fn profile(&self, v: f64) -> f64 {
        if !(0.0..1.0).contains(&v) {
            return 0.0;
        }
        let t = self.tightness;
        if v <= self.v_r {
            return pow_ln(math::log1p(-v), t);
        }
        if self.shape == Shape::Cap || v >= self.v_f {
            return 0.0;
        }
        let q = (v - self.v_r) / self.w;
        let p = 1.0 - q;
        pow_ln(math::log1p(-v), t) * (p * p * (1.0 + 2.0 * q))
    }

    /// The direction for the first sample dimension `u` (in `[0, 1]`):
    /// its versine, monotone in `u`, the profile there, and the root
    /// finder's iterations (0 in closed form).
    pub(crate) fn sample(&self, u: f64) -> Drawn {
        let t = self.tightness;
        if u >= 1.0 {
            // The outer edge, even where the band's mass underflows.
            let edge = match self.shape {
                Shape::Cap => self.v_r,
                Shape::Band => self.v_f,
            };
            return self.drawn(edge, edge, self.profile(edge), 0);
        }
        let mass = u * self.p_c;
        if self.shape == Shape::Cap || (mass <= self.p_in && self.p_in > 0.0) {
            // The inner cone: (1 − (1 − v)^(t+1)) / (t+1) = τ·E_R/(t+1).
            let tau = if self.shape == Shape::Cap {
                u
            } else {
                mass / self.p_in
            };
            let (v, profile) = if t == 0.0 {
                // E_R = vR, and the inverse is linear.
                (tau * self.e_r, 1.0)
            } else {
                // ln (1 − v)^(t+1) = log1p(−τ E_R): v and (1 − v)^t from it.
                let l = math::log1p(-tau * self.e_r);
                (-math::expm1(l / (t + 1.0)), math::exp(l * (t / (t + 1.0))))
            };
            return self.drawn(v, self.v_r, profile, 0);
        }
        // The band, in units of G: wanted mass inside q and outside it.
        let scale = self.w * self.c_r_t;
        let target = Target {
            below: ((mass - self.p_in) / scale).max(0.0),
            above: ((1.0 - u) * self.p_c / scale).max(0.0),
        };
        let (q, steps) = if t == 0.0 {
            smoothstep_quantile(target, self.q_max)
        } else {
            solve::invert(
                |q| self.band_state(q),
                self.q_max,
                target,
                self.band_start(target),
            )
        };
        let v = self.v_r + self.w * q;
        self.drawn(v, self.v_f, self.profile(v), steps)
    }

    /// A draw at `v`, kept inside the lit region `[0, edge]` and below 1
    /// (the 90° cut): rounding may land the inverse a hair past the edge,
    /// where the profile is 0, and the profile is then taken again.
    fn drawn(&self, v: f64, edge: f64, profile: f64, steps: u32) -> Drawn {
        let below_one = 1.0 - f64::EPSILON / 2.0;
        let kept = v.clamp(0.0, edge.min(below_one));
        let profile = if kept == v {
            profile
        } else {
            self.profile(kept)
        };
        Drawn {
            v: kept,
            profile,
            steps,
        }
    }

    /// The root finder's view of the band at `q`.
    fn band_state(&self, q: f64) -> Mass {
        let (below, density) = self.band_mass(q);
        let above = self.band_above(q, below);
        Mass {
            below,
            above,
            density,
            above_rounding: 8.0 * f64::EPSILON * above,
        }
    }

    /// The band's mass beyond `q`, `J − G(q)`, without the cancellation of
    /// that difference where it is small: by the subtraction while it is
    /// at least an eighth of `J`; else next to the outer edge (for an
    /// unclipped band, `1 − q = P` small) by the binomial series of
    /// `(1 + βp)^t`, `β = a/(1 − a)`,
    /// `(1 − a)^t P³ Σ_k C(t, k)(βP)^k (3/(k + 3) − 2P/(k + 4))`, every
    /// bracket positive, while `βP(t + 1) <= 2.5`; and otherwise (the
    /// tilt's tail) by the antiderivative's `q`-dependent part,
    /// `H(q_max) − H(q)`, whose terms at `q` dominate there.
    fn band_above(&self, q: f64, below: f64) -> f64 {
        let difference = self.j - below;
        if difference >= 0.125 * self.j {
            return difference;
        }
        let (t, a) = (self.tightness, self.a);
        if self.q_max >= 1.0 && a < 1.0 {
            let edge = 1.0 - q;
            let y = a / (1.0 - a) * edge;
            if series_is_short(y, t) {
                let sum = binomial_series(y, t, |k| {
                    let k = k as f64;
                    3.0 / (k + 3.0) - 2.0 * edge / (k + 4.0)
                });
                return pow_ln(math::log1p(-a), t) * edge * edge * edge * sum;
            }
        }
        (self.h_max + minus_h(t, a, q)).max(0.0)
    }

    /// A start for the band's root finder: the smaller of two upper
    /// bounds of the quantile, that of the tilt `(1 − a q)^t` alone and
    /// that of the smoothstep `g` alone. Both are upper bounds because the
    /// band's density has a decreasing likelihood ratio against either
    /// factor (the other factor falls with `q`), so it is stochastically
    /// smaller than each.
    fn band_start(&self, target: Target) -> f64 {
        let total = target.below + target.above;
        let (tau, rest) = (target.below / total, target.above / total);
        let t = self.tightness;
        let tilt = -math::expm1(math::log1p(-tau * self.tilt_mass) / (t + 1.0)) / self.a;
        if self.q_max < 1.0 {
            return tilt.min(self.q_max);
        }
        // g's normalised CDF is 2q − 2q³ + q⁴, its complement (1 − q)³(1 + q).
        let smooth = if tau <= 0.5 {
            let mut q = 0.5 * tau;
            for _ in 0..3 {
                let f = q * (2.0 - 2.0 * q * q + q * q * q) - tau;
                q -= f / (2.0 - 6.0 * q * q + 4.0 * q * q * q);
            }
            q
        } else {
            let mut p = math::cbrt(0.5 * rest);
            for _ in 0..3 {
                let f = p * p * p * (2.0 - p) - rest;
                p -= f / (p * p * (6.0 - 4.0 * p));
            }
            1.0 - p
        };
        tilt.min(smooth)
    }

    /// `G(q)` and `G'(q) = (1 − a q)^t g(q)`.
    pub(crate) fn band_mass(&self, q: f64) -> (f64, f64) {
        let (t, a) = (self.tightness, self.a);
        // a·q_max = 1 where the band is cut at 90°; rounding must not take
        // it past 1 (log1p(−x) would be NaN).
        let x = (a * q).min(1.0);
        let p = 1.0 - q;
        let g = p * p * (1.0 + 2.0 * q);
        let density = if t == 0.0 {
            g
        } else {
            pow_ln(math::log1p(-x), t) * g
        };
        let mass = if series_is_short(x, t) {
            band_series(t, x, q)
        } else {
            band_closed(t, a, q)
        };
        (mass, density)
    }
}

/// `G(q)` by the binomial series of `(1 − a x)^t`:
/// `G = q Σ_k (−1)^k C(t, k) (a q)^k h_k(q)`, where
/// `q^(k+1) h_k(q) = ∫₀^q x^k g(x) dx`, written as
/// `h_k = 6/((k+1)(k+3)(k+4)) + (1 − q)(6q + (1 − q)(k + 6 + 2(k + 3)q)) / ((k+3)(k+4))`,
/// every term positive (the plain `1/(k+1) − 3q²/(k+3) + 2q³/(k+4)`
/// cancels by a factor `k²` near `q = 1`). Summed with compensation until
/// the terms fall below `2^-56` of the sum (or vanish, for an integer
/// `t`).
fn band_series(t: f64, x: f64, q: f64) -> f64 {
    let p = 1.0 - q;
    q * binomial_series(-x, t, |k| {
        let kf = k as f64;
        SERIES.moment[k] + p * (6.0 * q + p * (kf + 6.0 + 2.0 * (kf + 3.0) * q)) * SERIES.tail[k]
    })
}

/// Where the binomial series of `(1 ± y)^t` converges fast enough and
/// without cancellation to be used (`0 <= y`): `y(t + 1) <= 2.5`, and
/// `y <= 0.75` unless `t` is an integer (the series then ends).
fn series_is_short(y: f64, t: f64) -> bool {
    y * (t + 1.0) <= 2.5 && (y <= 0.75 || libm::trunc(t) == t)
}

/// The series' per-term constants, so that a term costs no division:
/// `6/((k+1)(k+3)(k+4))` and `1/((k+3)(k+4))`.
struct SeriesTables {
    moment: [f64; SERIES_TERMS],
    tail: [f64; SERIES_TERMS],
}

static SERIES: SeriesTables = {
    let mut tables = SeriesTables {
        moment: [0.0; SERIES_TERMS],
        tail: [0.0; SERIES_TERMS],
    };
    let mut k = 0;
    while k < SERIES_TERMS {
        let kf = k as f64;
        tables.moment[k] = 6.0 / ((kf + 1.0) * (kf + 3.0) * (kf + 4.0));
        tables.tail[k] = 1.0 / ((kf + 3.0) * (kf + 4.0));
        k += 1;
    }
    tables
};

/// What both forms of the antiderivative need at `q`: `r = 1 − a q`
/// (not below 0: `a·q_max = 1` where the band is cut at 90°, and rounding
/// must not pass it), `ln r`, `r^(t+1)`, `1 − q`, `g(q)` and
/// `y₁`, `Y₂`, `Y₃`, `Y₄`.
struct Antiderivative {
    r: f64,
    ln_r: f64,
    r1: f64,
    p: f64,
    g: f64,
    y: [f64; 4],
}

impl Antiderivative {
    fn at(t: f64, a: f64, q: f64) -> Self {
        let x = (a * q).min(1.0);
        let ln_r = math::log1p(-x);
        let p = 1.0 - q;
        let y1 = a * (t + 1.0);
        let y2 = y1 * a * (t + 2.0);
        let y3 = y2 * a * (t + 3.0);
        Antiderivative {
            r: 1.0 - x,
            ln_r,
            r1: pow_ln(ln_r, t + 1.0),
            p,
            g: p * p * (1.0 + 2.0 * q),
            y: [y1, y2, y3, y3 * a * (t + 4.0)],
        }
    }
}

/// `−H(q)`, minus the `q`-dependent part of the antiderivative
/// `G = 1/y₁ − 6/Y₃ + 12/Y₄ + H(q)`:
/// `r^(t+1) g/y₁ − 6q(1 − q) r^(t+2)/Y₂ − 6(1 − 2q) r^(t+3)/Y₃ + 12 r^(t+4)/Y₄`.
fn minus_h(t: f64, a: f64, q: f64) -> f64 {
    let Antiderivative { r, r1, p, g, y, .. } = Antiderivative::at(t, a, q);
    r1 * g / y[0] - 6.0 * q * p * (r1 * r) / y[1] - 6.0 * (1.0 - 2.0 * q) * (r1 * r * r) / y[2]
        + 12.0 * (r1 * r * r * r) / y[3]
}

/// `G(q)` by the antiderivative (see the module documentation), with the
/// powers of `r = 1 − a q` from one `log1p` and `1 − r^(t+4)` by `expm1`.
fn band_closed(t: f64, a: f64, q: f64) -> f64 {
    let Antiderivative {
        r,
        ln_r,
        r1,
        p,
        g,
        y,
    } = Antiderivative::at(t, a, q);
    (1.0 - r1 * g) / y[0] + 6.0 * q * p * (r1 * r) / y[1]
        - 6.0 * (1.0 - (1.0 - 2.0 * q) * (r1 * r * r)) / y[2]
        + 12.0 * one_minus_pow_ln(ln_r, t + 4.0) / y[3]
}

/// The band's quantile at tightness 0, where its mass is the quartic
/// `G(q) = q − q³ + q⁴/2` (density `g`): Newton's method on `G` from the
/// inner edge, or, when the target is nearer the outer edge, on the
/// complement `(1 − q)³(1 + q)/2 = p³(2 − p)/2` in `p = 1 − q`, where `g`
/// vanishes like `3p²` and Newton on `G` would slow to linear
/// convergence. No transcendental function at all.
fn smoothstep_quantile(target: Target, q_max: f64) -> (f64, u32) {
    if target.below <= 0.0 {
        return (0.0, 0);
    }
    if target.above <= 0.0 {
        return (q_max, 0);
    }
    if target.below <= target.above || q_max < 1.0 {
        let want = target.below;
        let start = (2.0 * want).min(0.5 * q_max);
        solve::newton(
            |q| {
                (
                    q - q * q * q + 0.5 * q * q * q * q - want,
                    1.0 - 3.0 * q * q + 2.0 * q * q * q,
                )
            },
            q_max,
            start,
            4.0 * f64::EPSILON * want,
        )
    } else {
        let want = target.above;
        let start = math::cbrt(want);
        let (p, steps) = solve::newton(
            |p| (0.5 * p * p * p * (2.0 - p) - want, p * p * (3.0 - 2.0 * p)),
            1.0,
            start,
            4.0 * f64::EPSILON * want,
        );
        (1.0 - p, steps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// pbrt-v4's power for tightness 0: `2π (vR + w / 2)`.
    #[test]
    fn tightness_zero_is_pbrt_s_closed_form() {
        for (r, f) in [(30.0, 45.0), (0.001, 0.002), (10.0, 80.0)] {
            let e = SpotEmission::new(r, f, 0.0);
            let (_, vr) = cos_and_versine_deg(r);
            let (_, vf) = cos_and_versine_deg(f);
            let want = core::f64::consts::TAU * (vr + (vf - vr) / 2.0);
            assert!(
                (e.power() - want).abs() <= 4.0 * f64::EPSILON * want,
                "{r} {f}"
            );
        }
    }

    /// The mass beyond `q` against Simpson's rule on the density, in the
    /// tilt's tail and next to the outer edge, where `J − G` would have
    /// lost most of its digits.
    #[test]
    fn the_mass_beyond_keeps_its_precision_in_the_tails() {
        for (r, f, t, q) in [
            (10.0, 60.0, 100.0, 0.3),
            (30.0, 45.0, 7.3, 0.97),
            (1.0, 89.0, 0.5, 0.98),
            (0.0, 90.0, 2.0, 0.9),
            (20.0, 40.0, 10.0, 0.999),
            (
                30.0,
                120.0,
                1.0,
                0.99 * 0.866_025_403_784_438_6 / (0.866_025_403_784_438_6 + 0.5),
            ),
        ] {
            let e = SpotEmission::new(r, f, t);
            let n = 20_000;
            let h = (e.q_max - q) / n as f64;
            let density = |x: f64| e.band_mass(x).1;
            let mut simpson = density(q) + density(e.q_max);
            for i in 1..n {
                simpson += density(q + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            simpson *= h / 3.0;
            let above = e.band_above(q, e.band_mass(q).0);
            assert!(simpson < 0.125 * e.j, "{r} {f} {t} {q}: not a tail case");
            assert!(
                (above - simpson).abs() <= 1e-12 * simpson,
                "{r} {f} {t} {q}: {above:e} vs {simpson:e}"
            );
        }
    }

    #[test]
    fn series_and_closed_form_agree_where_both_are_good() {
        let e = SpotEmission::new(10.0, 80.0, 3.5);
        let (t, a) = (e.tightness, e.a);
        for q in [0.5, 0.7, 0.9] {
            let series = band_series(t, a * q, q);
            let closed = band_closed(t, a, q);
            assert!(
                (series - closed).abs() <= 1e-14 * closed,
                "{q}: {series} vs {closed}"
            );
        }
    }
}
