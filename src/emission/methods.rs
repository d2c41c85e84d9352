//! The emission methods of every light type, generated once for both
//! float widths.

use super::{direction_at, disc_point, offset_squares, unit, DEmission, Emission, Power, FOUR_PI};
use crate::error::{same_lengths, Error};
use crate::real::Real;
use crate::{CylinderLight, DCylinderLight, DPointLight, DSpotLight, PointLight, SpotLight};

/// The batch method every light type shares, and the light's power in its
/// float type.
macro_rules! shared_methods {
    ($F:ident, $Emission:ident) => {
        /// The integral of the attenuation as this float type reports it
        /// (see [`Power`]).
        fn power_in_type(&self, exact: f64) -> Power {
            Power::in_type(exact, f64::from($F::MIN_POSITIVE), f64::from($F::MAX))
        }

        /// [`sample_emission`](Self::sample_emission) for each pair of
        /// sample coordinates, written to `out`.
        ///
        /// # Errors
        /// [`Error::LengthMismatch`] if the slices differ in length.
        pub fn sample_emission_batch(
            &self,
            u: &[[$F; 2]],
            out: &mut [$Emission],
        ) -> Result<(), Error> {
            same_lengths(u.len(), &[("out", out.len())])?;
            for (u, out) in u.iter().zip(out) {
                *out = self.sample_emission(*u);
            }
            Ok(())
        }
    };
}

/// A ray record from `f64` parts, rounded once to the light's type. The
/// weight, `profile / pdf`, is the power itself (exact importance
/// sampling), and is taken as that. A light that emits nothing (radius and
/// falloff 0, or a power below the type's range) gives rays of density and
/// weight 0, not a point mass. An origin beyond the type's range (a
/// cylinder's disc reaching past it) saturates at its largest value.
macro_rules! record {
    ($Emission:ident, $F:ident, $V:ident, $origin:expr, $direction:expr, $profile:expr, $power:expr) => {{
        let (profile, power): (f64, Power) = ($profile, $power);
        let saturated = |c: f64| <$F as Real>::from_f64(c).clamp(-$F::MAX, $F::MAX);
        $Emission {
            origin: glam::$V::from_array($origin.map(saturated)),
            direction: glam::$V::from_array($direction.map(<$F as Real>::from_f64)),
            pdf: <$F as Real>::from_f64(power.density(profile)),
            weight: <$F as Real>::from_f64(power.reported()),
        }
    }};
}

/// The emission methods of a spotlight type.
macro_rules! spot_methods {
    ($Light:ident, $F:ident, $V:ident, $Emission:ident) => {
        impl $Light {
            /// The power in `f64`: 0 for a `parallel` light (see
            /// [`power`](Self::power)).
            fn emitted(&self) -> f64 {
                if self.is_parallel() {
                    0.0
                } else {
                    self.emission().power()
                }
            }

            /// The light's total emission: the integral of its attenuation
            /// over the sphere of directions, in steradians, without the
            /// distance fade (which depends on where the light arrives, not
            /// on how much leaves). Relative error below `2^-48` in `f64`
            /// (rounded once to `f32` here), against 50-digit quadrature;
            /// precomputed when the light is built.
            ///
            /// A cone so narrow that this is below the type's smallest
            /// normal number (`f32::MIN_POSITIVE`, `f64::MIN_POSITIVE`)
            /// emits nothing: `power()` is 0, and so are every density and
            /// every ray's weight, as for radius and falloff 0 (its
            /// densities would overflow the type). So does a `parallel`
            /// light: its beam has no cone, and its power no finite value
            /// without the scene's extent (a renderer treats it as a
            /// directional light).
            ///
            /// ```
            /// use spotlight::{glam::Vec3, SpotLight};
            /// // Tightness 0: 2π (vR + (vF − vR)/2), as pbrt-v4 has it.
            /// let light = SpotLight::new(Vec3::ZERO, Vec3::Z, 30.0, 45.0, 0.0)?;
            /// let (vr, vf) = (1.0 - 30f64.to_radians().cos(), 1.0 - 45f64.to_radians().cos());
            /// let want = std::f64::consts::TAU * (vr + (vf - vr) / 2.0);
            /// assert!((f64::from(light.power()) - want).abs() < 1e-7 * want);
            /// # Ok::<(), spotlight::Error>(())
            /// ```
            pub fn power(&self) -> $F {
                let power = self.power_in_type(self.emitted());
                <$F as Real>::from_f64(power.reported())
            }

            /// A direction from the light distributed exactly as it emits:
            /// `u[0]` picks the angle from the axis by the inverse of the
            /// profile's cumulative distribution (monotone in `u[0]`, so
            /// stratified and low-discrepancy samples keep their
            /// structure), `u[1]` the azimuth. Coordinates outside
            /// `[0, 1]` count as the nearer end, NaN as 0.
            ///
            /// The inner cone inverts in closed form; the band by the
            /// safeguarded root finder of the README's "Emission" section.
            /// The direction is built from the versine, never from a
            /// cosine near 1, so cones of 0.001° sample as well as wide
            /// ones; it always lies in the lit region.
            ///
            /// This follows the renderer, which lights out to the radius
            /// when `radius > falloff`; POV-Ray's own photon shooting
            /// stops at the falloff there.
            ///
            /// ```
            /// use spotlight::{glam::Vec3, SpotLight};
            /// let light = SpotLight::new(Vec3::ZERO, Vec3::Z, 10.0, 20.0, 7.3)?;
            /// let ray = light.sample_emission([0.3, 0.8]);
            /// assert!(ray.direction.z >= 20f32.to_radians().cos()); // inside the cone
            /// assert!((ray.weight - light.power()).abs() <= 1e-6 * light.power());
            /// assert!((ray.pdf - light.emission_pdf(ray.direction)).abs() <= 1e-4 * ray.pdf);
            /// # Ok::<(), spotlight::Error>(())
            /// ```
            pub fn sample_emission(&self, u: [$F; 2]) -> $Emission {
                let e = self.emission();
                let drawn = e.sample(unit(u[0].to_f64()));
                let model = self.exact_model();
                let direction = direction_at(model.axis, drawn.v, unit(u[1].to_f64()));
                record!(
                    $Emission,
                    $F,
                    $V,
                    model.location,
                    direction,
                    drawn.profile,
                    self.power_in_type(self.emitted())
                )
            }

            /// The density per steradian with which
            /// [`sample_emission`](Self::sample_emission) draws
            /// `direction` (any length; it is normalised): the attenuation
            /// in that direction over [`power`](Self::power). 0 outside
            /// the lit cone, for a zero or non-finite vector, and for a
            /// light that emits nothing (see [`power`](Self::power)).
            pub fn emission_pdf(&self, direction: glam::$V) -> $F {
                let model = self.exact_model();
                let e = self.emission();
                let d = direction.to_array().map(<$F as Real>::to_f64);
                let pdf = match offset_squares([0.0; 3], d, model.axis) {
                    Some(((len2, k, cross2), _)) if k > 0.0 => {
                        // v = 1 − k/|d| = |d × n|² / (|d|(|d| + k)).
                        let len = libm::sqrt(len2);
                        let profile = e.profile(cross2 / (len * (len + k)));
                        self.power_in_type(self.emitted()).density(profile)
                    }
                    _ => 0.0,
                };
                <$F as Real>::from_f64(pdf)
            }

            shared_methods!($F, $Emission);
        }
    };
}

/// The emission methods of a cylinder light type.
macro_rules! cylinder_methods {
    ($Light:ident, $F:ident, $V:ident, $Emission:ident) => {
        impl $Light {
            /// The light's total emission: the integral of its attenuation
            /// over its cross-section, in scene units squared, without the
            /// distance fade. Relative error below `2^-48` in `f64`
            /// (rounded once to `f32` here), against 50-digit quadrature.
            ///
            /// At the type's extremes (`docs/emission.md`, "Extremes"):
            /// below its smallest normal number (a falloff near 0, or a
            /// huge tightness) the light emits nothing: `power()` is 0, and
            /// so are every density and every ray's weight. Above its
            /// largest finite value (a falloff beyond about `1e19` in
            /// `f32`, `7e153` in `f64`, more with tightness) `power()` and
            /// the weights saturate at that value, and the densities are
            /// those of the true power.
            ///
            /// ```
            /// use spotlight::{glam::Vec3, CylinderLight};
            /// // No band, no tightness: the disc of the falloff, π·2².
            /// let light = CylinderLight::new(Vec3::ZERO, Vec3::Z, 0.0, 2.0, 0.0)?;
            /// assert!((light.power() - 4.0 * std::f32::consts::PI).abs() < 1e-5);
            /// # Ok::<(), spotlight::Error>(())
            /// ```
            pub fn power(&self) -> $F {
                let power = self.power_in_type(self.emission().power());
                <$F as Real>::from_f64(power.reported())
            }

            /// A ray distributed exactly as the light emits: its `origin`
            /// on the disc through the location perpendicular to the axis,
            /// `u[0]` picking the distance from the axis by the inverse of
            /// the profile's cumulative distribution (monotone in `u[0]`)
            /// and `u[1]` the azimuth; its `direction` is the axis. `pdf`
            /// is per unit area. Coordinates outside `[0, 1]` count as the
            /// nearer end, NaN as 0.
            ///
            /// ```
            /// use spotlight::{glam::Vec3, CylinderLight};
            /// let light = CylinderLight::new(Vec3::ZERO, Vec3::Z, 1.0, 2.0, 0.0)?;
            /// let ray = light.sample_emission([0.5, 0.25]);
            /// assert_eq!(ray.direction, Vec3::Z);
            /// assert!(ray.origin.z.abs() < 1e-6 && ray.origin.length() < 2.0);
            /// # Ok::<(), spotlight::Error>(())
            /// ```
            pub fn sample_emission(&self, u: [$F; 2]) -> $Emission {
                let e = self.emission();
                let (x, _) = e.sample_radius(unit(u[0].to_f64()));
                let model = self.exact_model();
                let origin = disc_point(
                    model.location,
                    model.axis,
                    x * e.falloff(),
                    unit(u[1].to_f64()),
                );
                record!(
                    $Emission,
                    $F,
                    $V,
                    origin,
                    model.axis,
                    e.profile(x),
                    self.power_in_type(e.power())
                )
            }

            /// The density per unit area with which
            /// [`sample_emission`](Self::sample_emission) draws `origin`:
            /// the attenuation at its distance from the axis over
            /// [`power`](Self::power). A point off the disc counts as its
            /// projection along the axis onto it (the beam is parallel);
            /// 0 from the falloff on, for a non-finite point, and for a
            /// light that emits nothing (see [`power`](Self::power)).
            pub fn emission_pdf_at(&self, origin: glam::$V) -> $F {
                let model = self.exact_model();
                let o = origin.to_array().map(<$F as Real>::to_f64);
                let e = self.emission();
                let profile = if !o.iter().all(|c| c.is_finite()) {
                    0.0
                } else {
                    match offset_squares(model.location, o, model.axis) {
                        // ρ = |d × n| of the unscaled offset.
                        Some(((_, _, cross2), shift)) => {
                            e.profile(libm::scalbn(libm::sqrt(cross2), shift) / e.falloff())
                        }
                        // The location itself.
                        None => e.profile(0.0),
                    }
                };
                let pdf = self.power_in_type(e.power()).density(profile);
                <$F as Real>::from_f64(pdf)
            }

            shared_methods!($F, $Emission);
        }
    };
}

/// The emission methods of a point light type.
macro_rules! point_methods {
    ($Light:ident, $F:ident, $V:ident, $Emission:ident) => {
        impl $Light {
            /// The light's total emission, `4π` steradians: its
            /// attenuation is 1 in every direction (without the distance
            /// fade, which depends on where the light arrives). 0 for a
            /// `parallel` light, whose power has no finite value without the
            /// scene's extent (a renderer treats it as a directional
            /// light): it then emits nothing, and its rays have density and
            /// weight 0.
            pub fn power(&self) -> $F {
                <$F as Real>::from_f64(self.power_in_type(self.emitted()).reported())
            }

            /// The power in `f64`: 0 for a `parallel` light.
            fn emitted(&self) -> f64 {
                if self.is_parallel() {
                    0.0
                } else {
                    FOUR_PI
                }
            }

            /// A direction distributed uniformly over the sphere: `u[0]`
            /// picks `cos θ = 1 − 2u[0]` from `+z`, `u[1]` the azimuth;
            /// `pdf = 1/(4π)`, `weight = 4π`. Coordinates outside
            /// `[0, 1]` count as the nearer end, NaN as 0.
            pub fn sample_emission(&self, u: [$F; 2]) -> $Emission {
                let v = 2.0 * unit(u[0].to_f64());
                let direction = direction_at([0.0, 0.0, 1.0], v, unit(u[1].to_f64()));
                record!(
                    $Emission,
                    $F,
                    $V,
                    self.exact_model().location,
                    direction,
                    1.0,
                    self.power_in_type(self.emitted())
                )
            }

            /// `1/(4π)` for any nonzero finite `direction`, else 0 (and 0
            /// for a `parallel` light).
            pub fn emission_pdf(&self, direction: glam::$V) -> $F {
                let d = direction.to_array().map(<$F as Real>::to_f64);
                let pdf = if !self.is_parallel()
                    && offset_squares([0.0; 3], d, [0.0, 0.0, 1.0]).is_some()
                {
                    1.0 / FOUR_PI
                } else {
                    0.0
                };
                <$F as Real>::from_f64(pdf)
            }

            shared_methods!($F, $Emission);
        }
    };
}

spot_methods!(SpotLight, f32, Vec3, Emission);
spot_methods!(DSpotLight, f64, DVec3, DEmission);
cylinder_methods!(CylinderLight, f32, Vec3, Emission);
cylinder_methods!(DCylinderLight, f64, DVec3, DEmission);
point_methods!(PointLight, f32, Vec3, Emission);
point_methods!(DPointLight, f64, DVec3, DEmission);
