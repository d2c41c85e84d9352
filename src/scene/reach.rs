//! How far each light reaches: the region outside which its attenuation,
//! as the kernels compute it, is below the set's cutoff (exactly 0 for a
//! cutoff of 0). Worked out once, when a light is pushed, in the light's
//! own terms: versines for a spotlight's cone, `ρ / falloff` for a
//! cylinder, the distance (or the distance along the axis) for the fade.
//!
//! # The bounds
//!
//! A light's attenuation is `P(u) · F(D)`: a profile `P` that never rises
//! with `u` (the versine of the angle from the axis, or `ρ / falloff`) and
//! a fade `F` that never rises with `D`. With `Fmax` the fade's largest
//! value (1 without fade, 2 for the classic fade, unbounded for the
//! inverse power) and `abs` the tier's absolute error (doubled, for
//! margin), a computed attenuation of at least `ε` needs
//!
//! - `P(u) >= ε / Fmax − abs`: the cone (or radius) out to the largest `u`
//!   where the exact profile is still that large, found by bisection on
//!   the exact profile (it is monotone); with a cutoff of 0, the profile's
//!   last nonzero `u` (the falloff, a hard radius, or 90°);
//! - `F(D) >= ε − abs · max(1, Fmax)`: `D <= D0 · (2/τ − 1)^(1/n)` for the
//!   classic fade, `D <= τ^(−1/n)` for the inverse power; no limit with a
//!   cutoff of 0 (a fade never reaches 0).
//!
//! Then everything is widened for the float arithmetic of the kernels:
//! angles by `θ · s + s` (radians), radii by `s · (ρ + |d|)` (an axis
//! rounded to the float type moves a point at distance `|d|` by about
//! `|d|` units in the last place), distances by `2^-10` relative, with
//! `s = 2^-18` for `f32` lights and `2^-46` for `f64` lights: 64 units in
//! the last place, where the kernels' geometry is good to a few.

use crate::accuracy::Accuracy;
use crate::models::fade::{FadeKind, FadeModel};
use crate::models::profile::{Band, Profile};

/// What the `f64` cone tests' rounding of a cosine may be worth,
/// `16 · 2^-53`: divided by `sin θ`, the angle it moves an edge at θ by.
const COSINE_ROUNDING: f64 = 16.0 * f64::EPSILON / 2.0;

/// The region a light reaches, in `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Reach {
    /// The light's location.
    pub(crate) apex: [f64; 3],
    /// Its unit axis (unused for [`Shape::Sphere`]).
    pub(crate) axis: [f64; 3],
    pub(crate) shape: Shape,
    /// Nothing farther than this from the apex is reached (spot and point
    /// lights); for a cylinder, nothing farther than this along the axis.
    /// Infinite where the reach has no end.
    pub(crate) range: f64,
    /// The relative slack `s` of the light's float type.
    pub(crate) slack: f64,
}

/// The shape of a light's reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Shape {
    /// The points within `half_angle` of the axis (which may pass 90°, by
    /// the slack, for a light that reaches 90°), with its cosine and sine.
    Cone { half_angle: f64, cos: f64, sin: f64 },
    /// The points in front of the light (`k > 0`) within `radius` of the
    /// axis line (slack for the axis's rounding not included: it grows
    /// with the distance, see [`Reach::slack`]).
    Cylinder { radius: f64 },
    /// Every direction.
    Sphere,
}

/// The tier's absolute error, doubled for margin (see the module docs).
fn absolute_error(accuracy: Accuracy, mantissa_bits: u32) -> f64 {
    let f32_type = mantissa_bits < 32;
    match (accuracy, f32_type) {
        (Accuracy::Precise, true) => libm::ldexp(1.0, -19),
        (Accuracy::Precise, false) => libm::ldexp(1.0, -43),
        (Accuracy::Fast, true) => libm::ldexp(1.0, -11),
        (Accuracy::Fast, false) => libm::ldexp(1.0, -19),
    }
}

/// The relative slack `s` for a float type with this many mantissa bits:
/// 64 units in the last place.
pub(crate) fn slack(mantissa_bits: u32) -> f64 {
    libm::ldexp(1.0, 6 - (mantissa_bits as i32 + 1))
}

/// What the reach of every light is computed from.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ReachInputs<'a> {
    pub(crate) cutoff: f64,
    pub(crate) accuracy: Accuracy,
    pub(crate) mantissa_bits: u32,
    pub(crate) fade: &'a FadeModel<f64>,
}

impl ReachInputs<'_> {
    /// The largest value the fade takes.
    fn fade_max(&self) -> f64 {
        match self.fade.kind {
            FadeKind::None => 1.0,
            FadeKind::Classic => 2.0,
            FadeKind::InversePower => f64::INFINITY,
        }
    }

    /// The lowest the exact profile may be where the computed attenuation
    /// reaches the cutoff; 0 or less means no limit beyond the profile's
    /// own zero.
    fn profile_threshold(&self) -> f64 {
        if self.cutoff == 0.0 {
            return 0.0;
        }
        self.cutoff / self.fade_max() - absolute_error(self.accuracy, self.mantissa_bits)
    }

    /// The largest `u` at which the profile can still bring the
    /// attenuation to the cutoff (its last nonzero `u` for a cutoff of 0).
    fn profile_reach(&self, profile: &Profile<f64>) -> f64 {
        profile_reach(
            profile,
            profile_limit(profile, 1.0),
            self.profile_threshold(),
        )
    }

    /// How far the fade lets the attenuation reach the cutoff (the distance
    /// from the location, or along a cylinder's axis); infinite without a
    /// limit.
    fn fade_range(&self) -> f64 {
        let abs = absolute_error(self.accuracy, self.mantissa_bits);
        let f = self.fade;
        let n = libm::fabs(f.power);
        let widen = 1.0 + libm::ldexp(1.0, -10);
        let range = match f.kind {
            _ if self.cutoff == 0.0 => f64::INFINITY,
            FadeKind::None => f64::INFINITY,
            FadeKind::Classic => {
                let tau = self.cutoff - 2.0 * abs;
                // 2 / (1 + (D/D0)^n) >= τ  ⇔  D <= D0 · (2/τ − 1)^(1/n).
                let d0 = libm::ldexp(f.d0_significand, -(f.exponent_offset as i32));
                if tau <= 0.0 {
                    f64::INFINITY
                } else {
                    d0 * libm::exp(libm::log(2.0 / tau - 1.0) / n)
                }
            }
            FadeKind::InversePower => {
                let tau = self.cutoff - abs;
                // D^(−n) >= τ  ⇔  D <= τ^(−1/n).
                if tau <= 0.0 {
                    f64::INFINITY
                } else {
                    libm::exp(-libm::log(tau) / n)
                }
            }
        };
        range * widen
    }
}

/// The exact profile `(1 − u)^t · band(u)`, for `u >= 0`.
fn profile_at(p: &Profile<f64>, u: f64) -> f64 {
    let band = match p.band {
        Band::None => 1.0,
        Band::Hard if u <= p.u_edge => 1.0,
        Band::Hard => 0.0,
        Band::Smooth => {
            let s = ((p.u_edge - u) * p.inv_width).clamp(0.0, 1.0);
            s * s * (3.0 - 2.0 * s)
        }
    };
    let power = if p.tightness == 0.0 {
        1.0
    } else if u >= 1.0 {
        0.0
    } else {
        libm::exp(p.tightness * libm::log1p(-u))
    };
    band * power
}

/// The largest `u` (up to `u_limit`, the profile's last nonzero `u`) where
/// the exact profile is at least `threshold`; `u_limit` itself for a
/// threshold of 0 or less.
fn profile_reach(p: &Profile<f64>, u_limit: f64, threshold: f64) -> f64 {
    if threshold <= 0.0 || profile_at(p, u_limit) >= threshold {
        return u_limit;
    }
    // The profile never rises with u: keep P(lo) >= threshold > P(hi).
    let (mut lo, mut hi) = (0.0, u_limit);
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if profile_at(p, mid) >= threshold {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The last `u` where a profile can be nonzero, capped at `cap`.
fn profile_limit(p: &Profile<f64>, cap: f64) -> f64 {
    match p.band {
        Band::None => cap,
        Band::Hard | Band::Smooth => p.u_edge.min(cap),
    }
}

/// A spotlight's reach: the cone out to the profile's reach (90° at
/// most, the hard cut, before the slack), ending at the fade's range.
pub(crate) fn spot(
    location: [f64; 3],
    axis: [f64; 3],
    profile: &Profile<f64>,
    inputs: &ReachInputs,
) -> Reach {
    let s = slack(inputs.mantissa_bits);
    let u = inputs.profile_reach(profile);
    // The versine u = 1 − cos θ = 2 sin²(θ/2).
    let theta = 2.0 * libm::asin(libm::sqrt(0.5 * u));
    // The cone tests compare cosines in f64, which resolve an angle θ
    // only to about 2^-53 / sin θ: near the axis that is more than the
    // slack.
    let cosine_rounding = COSINE_ROUNDING / libm::sin(theta).max(f64::MIN_POSITIVE);
    let half_angle = (theta * (1.0 + s) + s + cosine_rounding).min(core::f64::consts::PI);
    Reach {
        apex: location,
        axis,
        shape: Shape::Cone {
            half_angle,
            cos: libm::cos(half_angle),
            sin: libm::sin(half_angle),
        },
        range: inputs.fade_range(),
        slack: s,
    }
}

/// A cylinder light's reach: within the profile's reach of the axis, in
/// front of the light, out to the fade's range along the axis.
pub(crate) fn cylinder(
    location: [f64; 3],
    axis: [f64; 3],
    falloff: f64,
    profile: &Profile<f64>,
    inputs: &ReachInputs,
) -> Reach {
    let s = slack(inputs.mantissa_bits);
    let u = inputs.profile_reach(profile);
    Reach {
        apex: location,
        axis,
        shape: Shape::Cylinder {
            radius: u * falloff * (1.0 + s),
        },
        range: inputs.fade_range(),
        slack: s,
    }
}

/// A point light's reach: the fade's range in every direction.
pub(crate) fn point(location: [f64; 3], inputs: &ReachInputs) -> Reach {
    Reach {
        apex: location,
        axis: [0.0, 0.0, 1.0],
        shape: Shape::Sphere,
        range: inputs.fade_range(),
        slack: slack(inputs.mantissa_bits),
    }
}

/// A reach widened to hold every point within `by` of it: what the lights
/// moved by up to `by` reach together (the lightlets of an area spot or
/// point light). A cone keeps its angle, its apex moved back along the
/// axis by `by / sin θ` (the cone's offset by `by` lies in that cone, for
/// θ below 90°); a wider cone becomes the sphere around the apex; a
/// sphere grows by `by`.
pub(crate) fn widened(r: Reach, by: f64) -> Reach {
    let back = |d: f64| [0, 1, 2].map(|i| r.apex[i] - r.axis[i] * d);
    match r.shape {
        _ if by == 0.0 => r,
        Shape::Cone {
            half_angle, sin, ..
        } if half_angle < core::f64::consts::FRAC_PI_2 && sin > 0.0 => {
            let d = by / sin;
            Reach {
                apex: back(d),
                range: r.range + by + d,
                ..r
            }
        }
        Shape::Cone { .. } | Shape::Sphere => Reach {
            shape: Shape::Sphere,
            range: r.range + by,
            ..r
        },
        Shape::Cylinder { radius } => Reach {
            apex: back(by),
            shape: Shape::Cylinder {
                radius: radius + by,
            },
            range: r.range + 2.0 * by,
            ..r
        },
    }
}

/// The reach of every direction without end: no culling at all.
pub(crate) fn everywhere(r: Reach) -> Reach {
    Reach {
        shape: Shape::Sphere,
        range: f64::INFINITY,
        ..r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::fade::{FadeParams, FadeRule};

    fn inputs(cutoff: f64, fade: &FadeModel<f64>) -> ReachInputs<'_> {
        ReachInputs {
            cutoff,
            accuracy: Accuracy::Precise,
            mantissa_bits: 52,
            fade,
        }
    }

    fn fade(distance: f64, power: f64) -> FadeModel<f64> {
        FadeModel::new(&FadeParams::new(distance, power, FadeRule::PovRay38).unwrap())
    }

    #[test]
    fn cutoff_zero_reaches_the_falloff_cone_without_end() {
        // Radius 10°, falloff 20°: versines of both.
        let v = |deg: f64| 1.0 - deg.to_radians().cos();
        let profile = Profile::<f64>::new(Some(v(10.0)), v(20.0), 3.0);
        let f = fade(5.0, 2.0);
        let r = spot([0.0; 3], [0.0, 0.0, 1.0], &profile, &inputs(0.0, &f));
        let Shape::Cone { half_angle, .. } = r.shape else {
            panic!("{r:?}")
        };
        assert!(
            (half_angle - 20f64.to_radians()).abs() < 1e-12,
            "{half_angle}"
        );
        assert!(half_angle >= 20f64.to_radians());
        assert_eq!(r.range, f64::INFINITY);
    }

    #[test]
    fn cutoff_bounds_the_tightness_cone() {
        // No band, tightness 10: cos^10 θ = 0.1 at cos θ = 0.1^(1/10).
        let profile = Profile::<f64>::new(None, 0.0, 10.0);
        let none = fade(0.0, 0.0);
        let r = spot([0.0; 3], [0.0, 0.0, 1.0], &profile, &inputs(0.1, &none));
        let Shape::Cone { half_angle, .. } = r.shape else {
            panic!("{r:?}")
        };
        let exact = 0.1f64.powf(0.1).acos();
        assert!(
            half_angle >= exact && half_angle < exact * (1.0 + 1e-9),
            "{half_angle} vs {exact}"
        );
    }

    #[test]
    fn cutoff_bounds_the_fade_distance() {
        // 2 / (1 + (D/4)^2) = 1/1024 at D = 4 · sqrt(2047).
        let f = fade(4.0, 2.0);
        let range = inputs(1.0 / 1024.0, &f).fade_range();
        let exact = 4.0 * 2047f64.sqrt();
        assert!(range >= exact && range < exact * 1.01, "{range} vs {exact}");
        // D^(−2) = 1/1024 at D = 32.
        let f = fade(0.0, 2.0);
        let range = inputs(1.0 / 1024.0, &f).fade_range();
        assert!((32.0..32.1).contains(&range), "{range}");
    }
}
