//! Distance fade for a chunk of points: the factor `2 / (1 + (D/D0)^n)` or
//! `D^(−n)` of `models/fade.rs`, as `2^z` with `z` from `log2_parts` and
//! `exp2_split` (`curves/pow.rs`).
//!
//! Lights call [`FadeLanes::apply`] once per chunk; it branches on the
//! fade's kind there, so a light without fade does no fade work.

use crate::batch::lanes::Lanes;
use crate::curves::pow::{exp2_split, log2_parts};
use crate::models::fade::{FadeKind, FadeModel};
use crate::models::peer::{DistanceModel, InverseKind, Window};
use crate::real::{KernelReal, Real};

/// The smallest normal number of the float type with this exponent bias,
/// `2^(1 − bias)`, as an `f64` built from its bits: no libm call on this
/// path, which runs for every scalar evaluation.
const fn smallest_normal(exponent_bias: i32) -> f64 {
    f64::from_bits(((1023 + 1 - exponent_bias) as u64) << 52)
}

/// A fade's constants, broadcast to every lane once per call.
#[derive(Clone, Copy)]
pub(crate) struct FadeLanes<V> {
    kind: FadeKind,
    d0_significand: V,
    exponent_offset: V,
    power: V,
    power_hi: V,
    power_lo: V,
    /// The smallest normal number: distances are raised to it, so that
    /// `log2_parts` only sees normal lanes. (For a cylinder, `k` can be
    /// tiny or subnormal just in front of the light; raising it moves the
    /// point by far less than any tolerance, and the factor is then within
    /// rounding of its value at 0.)
    min_normal: V,
}

impl<V: Lanes> FadeLanes<V> {
    #[inline(always)]
    pub(crate) fn new(m: &FadeModel<V::Real>) -> Self {
        let min_normal = smallest_normal(V::Real::EXPONENT_BIAS);
        FadeLanes {
            kind: m.kind,
            d0_significand: V::splat(m.d0_significand),
            exponent_offset: V::splat(m.exponent_offset),
            power: V::splat(m.power),
            power_hi: V::splat(m.power_hi),
            power_lo: V::splat(m.power_lo),
            min_normal: V::splat(V::Real::from_f64(min_normal)),
        }
    }

    /// `a` times the fade factor at the distance `dist() · 2^shift`
    /// (`shift` an integer, 0 but on the robust paths, which scale their
    /// points). Without fade, `a` itself, and `dist` is never called.
    #[inline(always)]
    pub(crate) fn apply<const FAST: bool>(&self, a: V, dist: impl FnOnce() -> V, shift: V) -> V {
        match self.kind {
            FadeKind::None => a,
            FadeKind::Classic => {
                let y = (dist() / self.d0_significand).max(self.min_normal);
                let p = self.power_of::<FAST>(y, shift + self.exponent_offset);
                // 2a is exact, and at D == D0 (p == 1) so is the quotient.
                (a + a) / (V::splat(V::Real::ONE) + p)
            }
            FadeKind::InversePower => a * self.power_of::<FAST>(dist().max(self.min_normal), shift),
        }
    }

    /// `2^(power · log2(y · 2^extra))`, clamped to `[2^-64, 2^64]`, for
    /// positive normal `y` and an integer `extra`.
    #[inline(always)]
    fn power_of<const FAST: bool>(&self, y: V, extra: V) -> V {
        let (e, log2_m) = log2_parts::<V, FAST>(y);
        // Exact: small integers.
        let e = e + extra;
        let lo = self.power_lo.mul_add(e, self.power * log2_m);
        exp2_split::<V, FAST>(self.power_hi * e, lo)
    }
}

/// The factor of the distance a spot kernel multiplies its profile by:
/// POV-Ray's fade ([`FadeLanes`]) or another renderer's law
/// ([`DistanceLanes`]).
pub(crate) trait DistanceFactor<V: Lanes>: Copy {
    /// `a` times the factor at the distance `dist · 2^shift` (squared:
    /// `dist2 · 4^shift`). `shift` is `None` on the fast path; the robust
    /// paths, which scale their points, pass it.
    fn apply<const FAST: bool>(&self, a: V, dist: V, dist2: V, shift: Option<V>) -> V;
}

impl<V: Lanes> DistanceFactor<V> for FadeLanes<V> {
    #[inline(always)]
    fn apply<const FAST: bool>(&self, a: V, dist: V, _: V, shift: Option<V>) -> V {
        let shift = shift.unwrap_or(V::splat(V::Real::ZERO));
        FadeLanes::apply::<FAST>(self, a, || dist, shift)
    }
}

/// Another renderer's distance factor (`models/peer.rs`), broadcast to
/// every lane once per call.
#[derive(Clone, Copy)]
pub(crate) struct DistanceLanes<V> {
    inverse: InverseKind,
    window: Window,
    floor: V,
    inv_range2: V,
    power: FadeLanes<V>,
}

impl<V: Lanes> DistanceLanes<V> {
    #[inline(always)]
    pub(crate) fn new(m: &DistanceModel<V::Real>) -> Self {
        DistanceLanes {
            inverse: m.inverse,
            window: m.window,
            floor: V::splat(m.floor),
            inv_range2: V::splat(m.inv_range2),
            power: FadeLanes::new(&m.power),
        }
    }
}

impl<V: Lanes> DistanceFactor<V> for DistanceLanes<V> {
    /// Without a distance factor (a renderer with neither inverse law nor
    /// window), `a` itself.
    #[inline(always)]
    fn apply<const FAST: bool>(&self, a: V, dist: V, dist2: V, shift: Option<V>) -> V {
        if self.inverse == InverseKind::None && self.window == Window::None {
            return a;
        }
        let zero = V::splat(V::Real::ZERO);
        let one = V::splat(V::Real::ONE);
        // The true distances: an overflow is a point far beyond any
        // window (factor 0), an underflow one next to the light (capped).
        let (d, d2) = match shift {
            None => (dist, dist2),
            Some(shift) => {
                let bias = f64::from(V::Real::EXPONENT_BIAS);
                let lo = V::splat(V::Real::from_f64(1.0 - bias));
                let hi = V::splat(V::Real::from_f64(bias));
                let scale = shift.max(lo).min(hi).pow2i();
                (dist * scale, dist2 * scale * scale)
            }
        };
        let a = match self.window {
            Window::None => a,
            Window::Plain | Window::Squared => {
                let x = d2 * self.inv_range2;
                let w = (one - x * x).max(zero);
                a * if self.window == Window::Squared {
                    w * w
                } else {
                    w
                }
            }
        };
        match self.inverse {
            InverseKind::None => a,
            InverseKind::Square => a / d2.max(self.floor),
            InverseKind::SquarePlusOne => a / (d2 + one),
            InverseKind::Linear => a / d.max(self.floor),
            InverseKind::Power => {
                let f = self
                    .power
                    .apply::<FAST>(one, || dist, shift.unwrap_or(zero));
                a * f.min(self.floor)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::smallest_normal;

    #[test]
    fn smallest_normal_matches_the_float_types() {
        assert_eq!(smallest_normal(127), f64::from(f32::MIN_POSITIVE));
        assert_eq!(smallest_normal(1023), f64::MIN_POSITIVE);
    }
}
