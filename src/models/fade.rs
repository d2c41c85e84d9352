//! Distance fade, shared by every light: POV-Ray's `fade_distance` and
//! `fade_power`.
//!
//! POV-Ray multiplies a light's attenuation, where it is above 0, by
//!
//! ```text
//! 2 / (1 + (D / D0)^n)     if n > 0 and D0 > 1e-10      (3.7 and 3.8)
//! D^(−n)                   if n > 0 and D0 == 0         (3.8 only)
//! 1                        otherwise
//! ```
//!
//! where `D0` is `fade_distance`, `n` is `fade_power` and `D` is the
//! distance from the point to the light's location (spot and point lights)
//! or along the axis (cylinder lights). The classic factor is 2 at the
//! light, exactly 1 at `D = D0`, and falls towards 0 beyond. The kernels
//! evaluate both forms as `2^(±n · log2 …)` with the polynomial tables of
//! the light's tier (see `batch/kernel/fade.rs`); everything that depends
//! only on `D0` and `n` is computed here, once.

use crate::error::{non_negative, Error};
use crate::real::KernelReal;

/// Which POV-Ray version's fade a light follows. The two differ only for
/// `fade_distance` 0 with a positive `fade_power`.
///
/// ```
/// use spotlight::{glam::Vec3, FadeRule, PointLight};
/// let p = Vec3::new(4.0, 0.0, 0.0); // 4 units from the light
/// // 3.8 (the default): fade_distance 0 means the inverse power D^(−n).
/// let v38 = PointLight::builder(Vec3::ZERO).fade(0.0, 2.0).build()?;
/// assert_eq!(v38.intensity(p), 1.0 / 16.0);
/// // 3.7 ignores that case.
/// let v37 = PointLight::builder(Vec3::ZERO).fade(0.0, 2.0).fade_rule(FadeRule::PovRay37).build()?;
/// assert_eq!(v37.intensity(p), 1.0);
/// # Ok::<(), spotlight::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FadeRule {
    /// POV-Ray 3.8, the default: `fade_distance` 0 with `fade_power` `n > 0`
    /// gives the inverse power `D^(−n)` (capped, see the lights' output
    /// ranges).
    #[default]
    PovRay38,
    /// POV-Ray 3.7: `fade_distance` 0 turns the fade off.
    PovRay37,
}

/// POV-Ray's threshold: the classic fade needs `fade_distance` above it.
/// A `fade_distance` in `(0, 1e-10]` fades nothing, under either rule.
pub(crate) const POVRAY_FADE_EPSILON: f64 = 1e-10;

/// Which form of fade a light has, decided when it is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum FadeKind {
    /// No fade: the kernels do no fade work at all.
    None,
    /// `2 / (1 + (D / D0)^n)`.
    Classic,
    /// `D^(−n)`.
    InversePower,
}

/// A fade's parameters, checked, in `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FadeParams {
    pub(crate) kind: FadeKind,
    pub(crate) distance: f64,
    pub(crate) power: f64,
}

impl FadeParams {
    /// Checks that both parameters are finite and not negative, and picks
    /// the form `rule` gives them.
    pub(crate) fn new(distance: f64, power: f64, rule: FadeRule) -> Result<Self, Error> {
        let distance = non_negative("fade_distance", distance)?;
        let power = non_negative("fade_power", power)?;
        let kind = if power == 0.0 {
            FadeKind::None
        } else if distance > POVRAY_FADE_EPSILON {
            FadeKind::Classic
        } else if distance == 0.0 && rule == FadeRule::PovRay38 {
            FadeKind::InversePower
        } else {
            FadeKind::None
        };
        Ok(FadeParams {
            kind,
            distance,
            power,
        })
    }
}

/// Everything the kernels need of a fade, in `F`.
///
/// Both forms are `2^z` with `z = power · (e + log2 m)`, where the kernel
/// writes the distance it divides out as `m · 2^e` (`m` in `[√½, √2)`):
/// `z = n · log2(D / D0)` for the classic form, `z = −n · log2 D` for the
/// inverse power. To keep `D / D0` normal whatever the two magnitudes, the
/// kernel divides `D` only by the significand of `D0` and adds the
/// exponent of `D0` to `e`, as an integer. At `D == D0` that gives
/// `D / significand == 2^e0` exactly, so `z == 0` and the factor is
/// exactly 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FadeModel<F> {
    pub(crate) kind: FadeKind,
    /// Classic: the significand of `D0`, in `[1, 2)`; 1 otherwise.
    pub(crate) d0_significand: F,
    /// Classic: minus the exponent of `D0`; 0 otherwise.
    pub(crate) exponent_offset: F,
    /// `n` for the classic form, `−n` for the inverse power.
    pub(crate) power: F,
    /// `power` cut to its leading half of the significand's bits, so that
    /// `power_hi · e` is exact for every integer `e` a kernel can meet
    /// (`|e| < 2^12`): the `hi` of [`exp2_split`](crate::curves::pow::exp2_split).
    pub(crate) power_hi: F,
    /// `power − power_hi`, exact.
    pub(crate) power_lo: F,
}

impl<F: KernelReal> FadeModel<F> {
    /// No fade (the compat fits' canonical frame, which needs `std`).
    #[cfg(feature = "std")]
    pub(crate) fn none() -> Self {
        Self::new(&FadeParams {
            kind: FadeKind::None,
            distance: 0.0,
            power: 0.0,
        })
    }

    pub(crate) fn new(p: &FadeParams) -> Self {
        let one = |x: f64| F::from_f64(x);
        let (d0_significand, exponent_offset, sign) = match p.kind {
            FadeKind::Classic => {
                // D0 = s · 2^(e − 1) with s = 2·frexp's fraction in [1, 2);
                // exact for a D0 that came from F.
                let (fraction, exponent) = libm::frexp(p.distance);
                (2.0 * fraction, f64::from(1 - exponent), 1.0)
            }
            FadeKind::InversePower => (1.0, 0.0, -1.0),
            FadeKind::None => (1.0, 0.0, 0.0),
        };
        // The power as F holds it (exact already for parameters given in F).
        let power = F::from_f64(sign * p.power).to_f64();
        // Half the significand's precision (24 or 53 bits), rounded down.
        let precision = F::MANTISSA_BITS + 1;
        let kept_bits = (precision / 2) as i32;
        let power_hi = leading_bits(power, kept_bits);
        FadeModel {
            kind: p.kind,
            d0_significand: one(d0_significand),
            exponent_offset: one(exponent_offset),
            power: one(power),
            power_hi: one(power_hi),
            power_lo: one(power - power_hi),
        }
    }
}

/// `x` with its significand cut to its leading `bits` bits (towards 0).
fn leading_bits(x: f64, bits: i32) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    let (fraction, exponent) = libm::frexp(x);
    libm::ldexp(libm::trunc(libm::ldexp(fraction, bits)), exponent - bits)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fade_rule_decides_only_the_zero_distance_case() {
        let kind = |d, n, rule| FadeParams::new(d, n, rule).unwrap().kind;
        for rule in [FadeRule::PovRay38, FadeRule::PovRay37] {
            assert_eq!(kind(5.0, 2.0, rule), FadeKind::Classic);
            assert_eq!(kind(5.0, 0.0, rule), FadeKind::None);
            assert_eq!(kind(0.0, 0.0, rule), FadeKind::None);
            // POV-Ray's 1e-10 threshold, under both rules.
            assert_eq!(kind(1e-10, 2.0, rule), FadeKind::None);
        }
        assert_eq!(kind(0.0, 2.0, FadeRule::PovRay38), FadeKind::InversePower);
        assert_eq!(kind(0.0, 2.0, FadeRule::PovRay37), FadeKind::None);
    }

    #[test]
    fn power_splits_exactly_into_few_bit_halves() {
        let params = |n| FadeParams::new(1.0, n, FadeRule::PovRay38).unwrap();
        // At most `bits` significant bits: times any |e| < 2^12 is exact.
        let few_bits = |x: f64, bits| {
            let scaled = libm::ldexp(libm::frexp(x).0, bits);
            libm::trunc(scaled) == scaled
        };
        for n in [1.0, 2.5, 1.0 / 3.0, 1e-30, 7.3e12, f64::MAX] {
            let m = FadeModel::<f64>::new(&params(n));
            assert_eq!(m.power_hi + m.power_lo, n);
            assert!(few_bits(m.power_hi, 26), "{n}");
        }
        for n in [1.0_f32, 2.5, 1.0 / 3.0, 1e-30, 7.3e12, f32::MAX] {
            let m = FadeModel::<f32>::new(&params(f64::from(n)));
            assert_eq!(m.power_hi + m.power_lo, n);
            assert!(few_bits(f64::from(m.power_hi), 12), "{n}");
        }
    }

    #[test]
    fn fade_distance_splits_into_significand_and_exponent() {
        for d in [1.0, 3.0, 0.375, 1e-9, 6.5e30] {
            let m = FadeModel::<f64>::new(&FadeParams::new(d, 1.0, FadeRule::PovRay38).unwrap());
            assert!((1.0..2.0).contains(&m.d0_significand));
            assert_eq!(
                libm::ldexp(m.d0_significand, -(m.exponent_offset as i32)),
                d
            );
        }
    }
}
