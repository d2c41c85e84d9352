//! Emission, for path tracers and photon mappers: how much a light emits
//! in all ([`power`](crate::SpotLight::power)), rays distributed exactly
//! as it emits them ([`sample_emission`](crate::SpotLight::sample_emission)),
//! and their density ([`emission_pdf`](crate::SpotLight::emission_pdf)).
//!
//! Everything is computed in `f64` from the versines (or the cylinder's
//! `ρ / falloff`) the light's attenuation uses, also for the `f32` lights,
//! whose results are rounded once at the end. The per-light constants are
//! computed when the light is built (`spot.rs`, `cylinder.rs`); the one
//! root finder is `solve.rs`.
#![forbid(unsafe_code)]

mod cylinder;
mod math;
mod methods;
mod solve;
mod special;
mod spot;

pub(crate) use cylinder::CylinderEmission;
pub(crate) use spot::SpotEmission;

use crate::models::vector::scaled_offset;

/// Generates the emission record of one float width.
macro_rules! emission_record {
    ($(#[$meta:meta])* $Emission:ident, $F:ident, $V:ident) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $Emission {
            /// Where the ray starts: the light's location for spot and
            /// point lights, a point on the disc through the location
            /// (perpendicular to the axis) for a cylinder light (its
            /// coordinates saturate at the type's largest value where the
            /// disc reaches past it).
            pub origin: glam::$V,
            /// The ray's unit direction: from the location for spot and
            /// point lights, the axis for a cylinder light.
            pub direction: glam::$V,
            /// The density the ray was drawn with: per steradian of
            /// `direction` for spot and point lights, per unit area of
            /// `origin` (scene units²) for a cylinder light. Always finite;
            /// 0 for a light that emits nothing (a power below the type's
            /// smallest normal number, see `power()`).
            pub pdf: $F,
            /// The light's attenuation along the ray, divided by `pdf`:
            /// the ray's weight in a photon map or a light path, without
            /// the light's colour or distance fade. Sampling is exact
            /// importance sampling, so this is the light's `power()` for
            /// every ray (also where the attenuation and `pdf` underflow
            /// to 0, in the last `2^-53` of the sample's range, and 0 for
            /// a light that emits nothing).
            pub weight: $F,
        }
    };
}

emission_record! {
    /// One ray drawn from a light's emission, in `f32`: see
    /// [`SpotLight::sample_emission`](crate::SpotLight::sample_emission).
    Emission, f32, Vec3
}

emission_record! {
    /// One ray drawn from a light's emission, in `f64`: the twin of
    /// [`Emission`].
    DEmission, f64, DVec3
}

/// An orthonormal frame `(t1, t2, n)` around the unit vector `n`, without
/// a branch on which component is small (the construction of Duff et al.,
/// "Building an orthonormal basis, revisited", 2017).
pub(crate) fn frame(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let sign = libm::copysign(1.0, n[2]);
    let a = -1.0 / (sign + n[2]);
    let b = n[0] * n[1] * a;
    (
        [1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]],
        [b, sign + n[1] * n[1] * a, -n[1]],
    )
}

/// The unit vector at versine `v` from `n` and azimuth `2π·u` in the frame
/// `(t1, t2)`: `sin θ = √(v(2 − v))`, `cos θ = 1 − v`, never through a
/// cosine near 1.
pub(crate) fn direction_at(n: [f64; 3], v: f64, u: f64) -> [f64; 3] {
    let (t1, t2) = frame(n);
    let sin = libm::sqrt(v * (2.0 - v));
    let cos = 1.0 - v;
    let (s, c) = math::sincos(core::f64::consts::TAU * u);
    core::array::from_fn(|i| sin * (c * t1[i] + s * t2[i]) + cos * n[i])
}

/// The point at `ρ` from `location` in the plane through it perpendicular
/// to `n`, at azimuth `2π·u`.
pub(crate) fn disc_point(location: [f64; 3], n: [f64; 3], rho: f64, u: f64) -> [f64; 3] {
    let (t1, t2) = frame(n);
    let (s, c) = math::sincos(core::f64::consts::TAU * u);
    core::array::from_fn(|i| location[i] + rho * (c * t1[i] + s * t2[i]))
}

/// A sample coordinate in `[0, 1]`: values outside are taken to the
/// nearer end, NaN to 0.
pub(crate) fn unit(u: f64) -> f64 {
    if u >= 0.0 {
        u.min(1.0)
    } else {
        0.0
    }
}

/// `4π`: a point light's power, in steradians.
pub(crate) const FOUR_PI: f64 = 2.0 * core::f64::consts::TAU;

/// What a light of one float type makes of the integral of its
/// attenuation (`docs/emission.md`, "Extremes"), so that every emission
/// method returns finite values in that type:
///
/// - below the type's smallest normal number the light emits nothing:
///   `power()` 0, every density 0, every ray's weight 0 (as for radius
///   and falloff 0). Its densities would otherwise be `profile / power`
///   with a profile up to 1, past the type's largest value.
/// - above the type's largest finite value (a cylinder light of huge
///   falloff) `power()` and the weights saturate at that value, and the
///   densities are those of the true power (tiny, or 0 where they
///   underflow).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Power {
    /// What `power()` and the weights report.
    reported: f64,
    /// What the densities divide the profile by: the integral (+inf where
    /// it overflows `f64`), or +inf for a light that emits nothing.
    divisor: f64,
}

impl Power {
    /// `exact`, the integral in `f64`, for a float type whose smallest
    /// normal and largest finite values are `smallest` and `largest`.
    pub(crate) fn in_type(exact: f64, smallest: f64, largest: f64) -> Self {
        // A NaN integral is a bug (the fuzz targets look for it); a build
        // without debug assertions gives such a light no emission.
        debug_assert!(!exact.is_nan(), "the emission's integral is NaN");
        if exact >= smallest {
            Power {
                reported: exact.min(largest),
                divisor: exact,
            }
        } else {
            Power {
                reported: 0.0,
                divisor: f64::INFINITY,
            }
        }
    }

    /// `power()`, and every ray's weight.
    pub(crate) fn reported(self) -> f64 {
        self.reported
    }

    /// The density where the attenuation is `profile` (at most 1).
    pub(crate) fn density(self, profile: f64) -> f64 {
        profile / self.divisor
    }
}

/// `(|d|², d·n, |d × n|²)` of the offset `to − from`, scaled by a power of
/// two (the robust paths' [`scaled_offset`], which also survives offsets
/// that overflow or are subnormal), and that power's exponent `shift`:
/// `|d × n|` of the true offset is `√(|d × n|²) · 2^shift`. `None` for a
/// non-finite `to` and for `to == from`. Ratios of the squares are
/// scale-free.
pub(crate) fn offset_squares(
    from: [f64; 3],
    to: [f64; 3],
    n: [f64; 3],
) -> Option<((f64, f64, f64), i32)> {
    let (d, shift) = scaled_offset(from, to)?;
    let k = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
    let cross = [
        d[1] * n[2] - d[2] * n[1],
        d[2] * n[0] - d[0] * n[2],
        d[0] * n[1] - d[1] * n[0],
    ];
    let len2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let cross2 = cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2];
    Some(((len2, k, cross2), shift))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `emission_pdf` normalises its argument: a direction scaled into the
    /// subnormals or near `f64::MAX` has the density of the unscaled one.
    #[test]
    fn the_density_of_a_direction_does_not_depend_on_its_length() {
        use glam::DVec3;
        let light = crate::DSpotLight::new(DVec3::ZERO, DVec3::new(0.0, 0.3, 1.0), 10.0, 20.0, 2.0)
            .unwrap();
        // Powers of two and components of few bits: every scaled vector is
        // exactly the same direction, in the subnormals too.
        let d = DVec3::new(0.125, 0.25, 1.0);
        let want = light.emission_pdf(d);
        assert!(want > 0.0);
        for scale in [-1060, -1000, 1000, 1020].map(|e| libm::ldexp(1.0, e)) {
            let got = light.emission_pdf(d * scale);
            assert!(
                (got - want).abs() <= 1e-15 * want,
                "{scale}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn the_frame_is_orthonormal() {
        for n in [
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
            [0.6, 0.0, 0.8],
            [0.48, -0.6, -0.64],
        ] {
            let (t1, t2) = frame(n);
            let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
            for (a, b, want) in [
                (t1, t1, 1.0),
                (t2, t2, 1.0),
                (t1, t2, 0.0),
                (t1, n, 0.0),
                (t2, n, 0.0),
            ] {
                assert!((dot(a, b) - want).abs() < 1e-15, "{n:?}");
            }
        }
    }
}

/// The root finder's iteration counts over a sweep of lights and sample
/// coordinates: the figures the README's "Emission" section quotes
/// (`cargo test --lib emission::iterations -- --nocapture`).
#[cfg(test)]
mod iterations {
    use super::{CylinderEmission, SpotEmission};
    use std::println;

    /// Mean and maximum iterations over `n` evenly spread `u` (band
    /// samples only: the closed forms take none).
    fn sweep(sample: impl Fn(f64) -> u32, n: u32) -> (f64, u32, u32) {
        let (mut sum, mut max, mut count) = (0u64, 0, 0);
        for i in 0..=n {
            let steps = sample(f64::from(i) / f64::from(n));
            if steps > 0 {
                sum += u64::from(steps);
                count += 1;
                max = max.max(steps);
            }
        }
        (sum as f64 / f64::from(count.max(1)), max, count)
    }

    #[test]
    fn the_root_finder_converges_in_a_few_steps() {
        let mut worst = 0;
        let (mut total, mut samples) = (0.0, 0u32);
        for radius in [0.001_f64, 0.1, 1.0, 10.0, 30.0, 60.0, 89.0] {
            for ratio in [1.0001, 1.01, 1.5, 2.0, 10.0] {
                for t in [0.0, 0.5, 1.0, 7.3, 100.0, 1000.0] {
                    let falloff = (radius * ratio).min(120.0);
                    let e = SpotEmission::new(radius, falloff, t);
                    let (mean, max, count) = sweep(|u| e.sample(u).steps, 4000);
                    worst = worst.max(max);
                    total += mean * f64::from(count);
                    samples += count;
                }
            }
        }
        println!(
            "SUMMARY iterations spot band: mean {:.2}, max {worst}",
            total / f64::from(samples)
        );
        assert!(worst <= 12, "spot band: {worst} iterations");
        let mut worst = 0;
        let (mut total, mut samples) = (0.0, 0u32);
        for ratio in [0.0, 1e-5, 0.001, 0.3, 0.75, 0.99999, 1.5] {
            for t in [0.0, 0.5, 1.0, 7.3, 100.0, 1000.0] {
                let e = CylinderEmission::new(ratio, 1.0, t);
                let (mean, max, count) = sweep(|u| e.sample_radius(u).1, 4000);
                worst = worst.max(max);
                total += mean * f64::from(count);
                samples += count;
            }
        }
        println!(
            "SUMMARY iterations cylinder: mean {:.2}, max {worst}",
            total / f64::from(samples)
        );
        assert!(worst <= 12, "cylinder: {worst} iterations");
    }
}
