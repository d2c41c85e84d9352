//! [`Light`] and [`DLight`]: one type for any light of a set, and what a
//! set asks of it.

use super::reach::{self, Reach, ReachInputs};
use super::sampler::FadeBound;
use crate::error::Error;
use crate::lights::attenuation::Attenuation;
use crate::real::KernelReal;
use crate::{
    CylinderLight, DCylinderLight, DEmission, DPointLight, DSpotLight, Emission, PointLight,
    SpotLight,
};

/// What a light set needs of its lights, in one float type.
pub(crate) trait SceneLight: Copy + Send + Sync {
    /// `f32` or `f64`.
    type F: KernelReal;
    /// Its reach at `cutoff`.
    fn reach(&self, cutoff: f64) -> Reach;
    /// Its total emission, without fade (see the lights' `power`).
    fn power(&self) -> f64;
    /// Its fade, for the many-light sampler's distance bounds.
    fn fade(&self) -> FadeBound;
    /// Whether its light arrives along its axis, from everywhere at once (a
    /// cylinder light), rather than from its location.
    fn is_parallel(&self) -> bool;
    /// The attenuation at one point and the unit direction towards the
    /// light there (the light's `intensity` and `light_direction`).
    fn at(&self, point: [Self::F; 3]) -> (Self::F, [Self::F; 3]);
    /// The attenuation at structure-of-arrays points (equal lengths).
    fn attenuate(&self, xs: &[Self::F], ys: &[Self::F], zs: &[Self::F], out: &mut [Self::F]);
    /// Adds `color · a · max(0, N·L)` to `acc`, point by point.
    fn accumulate(
        &self,
        color: [Self::F; 3],
        a: &[Self::F],
        points: [&[Self::F]; 3],
        normals: [&[Self::F]; 3],
        acc: [&mut [Self::F]; 3],
    );
}

/// Generates the light enum of one float width.
macro_rules! light_enum {
    (
        $(#[$meta:meta])*
        $Light:ident, $F:ident, $V:ident, $Emission:ident, $Spot:ident, $Cylinder:ident, $Point:ident
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub enum $Light {
            /// A spotlight.
            Spot($Spot),
            /// A cylinder light.
            Cylinder($Cylinder),
            /// A point light.
            Point($Point),
        }

        impl From<$Spot> for $Light {
            fn from(light: $Spot) -> Self {
                $Light::Spot(light)
            }
        }
        impl From<$Cylinder> for $Light {
            fn from(light: $Cylinder) -> Self {
                $Light::Cylinder(light)
            }
        }
        impl From<$Point> for $Light {
            fn from(light: $Point) -> Self {
                $Light::Point(light)
            }
        }

        impl $Light {
            /// The light as a trait object, whatever its kind.
            fn inner(&self) -> &dyn Attenuation<Real = $F, Point = glam::$V> {
                match self {
                    $Light::Spot(l) => l,
                    $Light::Cylinder(l) => l,
                    $Light::Point(l) => l,
                }
            }

            /// The attenuation at a point (see [`Attenuation::intensity`]).
            pub fn intensity(&self, point: glam::$V) -> $F {
                self.inner().intensity(point)
            }

            /// The direction towards the light for shading (see
            /// [`Attenuation::light_direction`]).
            pub fn light_direction(&self, point: glam::$V) -> glam::$V {
                self.inner().light_direction(point)
            }

            /// The attenuation at structure-of-arrays points (see
            /// [`Attenuation::intensity_batch`]).
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] if the four slices differ in
            /// length; `out` is then untouched.
            pub fn intensity_batch(&self, xs: &[$F], ys: &[$F], zs: &[$F], out: &mut [$F]) -> Result<(), Error> {
                self.inner().intensity_batch(xs, ys, zs, out)
            }

            /// The light's total emission, without fade: steradians for
            /// spot and point lights, scene units² for a cylinder light
            /// (see [`SpotLight::power`](crate::SpotLight::power)).
            pub fn power(&self) -> $F {
                match self {
                    $Light::Spot(l) => l.power(),
                    $Light::Cylinder(l) => l.power(),
                    $Light::Point(l) => l.power(),
                }
            }

            /// A ray drawn from the light's emission (see
            /// [`SpotLight::sample_emission`](crate::SpotLight::sample_emission)).
            pub fn sample_emission(&self, u: [$F; 2]) -> $Emission {
                match self {
                    $Light::Spot(l) => l.sample_emission(u),
                    $Light::Cylinder(l) => l.sample_emission(u),
                    $Light::Point(l) => l.sample_emission(u),
                }
            }

            /// Where the light is.
            pub fn location(&self) -> glam::$V {
                match self {
                    $Light::Spot(l) => l.location(),
                    $Light::Cylinder(l) => l.location(),
                    $Light::Point(l) => l.location(),
                }
            }

            /// The light's `intensity_batch` spread over every core (feature
            /// `rayon`): the same values, bit for bit.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] if the four slices differ in
            /// length; `out` is then untouched.
            #[cfg(feature = "rayon")]
            pub fn par_intensity_batch(&self, xs: &[$F], ys: &[$F], zs: &[$F], out: &mut [$F]) -> Result<(), Error> {
                match self {
                    $Light::Spot(l) => l.par_intensity_batch(xs, ys, zs, out),
                    $Light::Cylinder(l) => l.par_intensity_batch(xs, ys, zs, out),
                    $Light::Point(l) => l.par_intensity_batch(xs, ys, zs, out),
                }
            }
        }

        impl Attenuation for $Light {
            type Real = $F;
            type Point = glam::$V;
            fn intensity(&self, point: glam::$V) -> $F {
                self.inner().intensity(point)
            }
            fn light_direction(&self, point: glam::$V) -> glam::$V {
                self.inner().light_direction(point)
            }
            fn intensity_batch(&self, xs: &[$F], ys: &[$F], zs: &[$F], out: &mut [$F]) -> Result<(), Error> {
                self.inner().intensity_batch(xs, ys, zs, out)
            }
            fn intensity_points(&self, points: &[glam::$V], out: &mut [$F]) -> Result<(), Error> {
                self.inner().intensity_points(points, out)
            }
        }

        impl SceneLight for $Light {
            type F = $F;

            fn power(&self) -> f64 {
                // As the light reports it in its type (0 for a light that
                // emits nothing, saturated at the type's largest value).
                crate::real::Real::to_f64($Light::power(self))
            }

            fn fade(&self) -> FadeBound {
                let fade = match self {
                    $Light::Spot(l) => l.exact_model().fade,
                    $Light::Cylinder(l) => l.exact_model().fade,
                    $Light::Point(l) => l.exact_model().fade,
                };
                FadeBound::of(&fade)
            }

            fn is_parallel(&self) -> bool {
                matches!(self, $Light::Cylinder(_))
            }

            fn at(&self, point: [$F; 3]) -> ($F, [$F; 3]) {
                let p = glam::$V::from_array(point);
                (self.intensity(p), self.light_direction(p).to_array())
            }

            fn reach(&self, cutoff: f64) -> Reach {
                let inputs = |fade| ReachInputs {
                    cutoff,
                    accuracy: match self {
                        $Light::Spot(l) => l.accuracy(),
                        $Light::Cylinder(l) => l.accuracy(),
                        $Light::Point(l) => l.accuracy(),
                    },
                    mantissa_bits: <$F as KernelReal>::MANTISSA_BITS,
                    fade,
                };
                match self {
                    $Light::Spot(l) => {
                        let m = l.exact_model();
                        reach::spot(m.location, m.axis, &m.profile, &inputs(&m.fade))
                    }
                    $Light::Cylinder(l) => {
                        let m = l.exact_model();
                        reach::cylinder(m.location, m.axis, m.falloff, &m.profile, &inputs(&m.fade))
                    }
                    $Light::Point(l) => {
                        let m = l.exact_model();
                        reach::point(m.location, &inputs(&m.fade))
                    }
                }
            }

            fn attenuate(&self, xs: &[$F], ys: &[$F], zs: &[$F], out: &mut [$F]) {
                match self {
                    $Light::Spot(l) => l.attenuate(xs, ys, zs, out),
                    $Light::Cylinder(l) => l.attenuate(xs, ys, zs, out),
                    $Light::Point(l) => l.attenuate(xs, ys, zs, out),
                }
            }

            fn accumulate(
                &self,
                color: [$F; 3],
                a: &[$F],
                points: [&[$F]; 3],
                normals: [&[$F]; 3],
                acc: [&mut [$F]; 3],
            ) {
                match self {
                    $Light::Spot(l) => l.accumulate(color, a, points, normals, acc),
                    $Light::Cylinder(l) => l.accumulate(color, a, points, normals, acc),
                    $Light::Point(l) => l.accumulate(color, a, points, normals, acc),
                }
            }
        }
    };
}

light_enum! {
    /// Any light of a [`LightSet`](crate::LightSet): a [`SpotLight`], a
    /// [`CylinderLight`] or a [`PointLight`] (`f32`, [`glam::Vec3`]), each
    /// convertible into it with `From`. It implements [`Attenuation`] by
    /// forwarding to the light it holds, and has the trait's methods as
    /// inherent methods too.
    ///
    /// ```
    /// use spotlight::{glam::Vec3, Light, PointLight};
    /// let light: Light = PointLight::new(Vec3::ZERO)?.into();
    /// assert_eq!(light.intensity(Vec3::X), 1.0);
    /// # Ok::<(), spotlight::Error>(())
    /// ```
    Light, f32, Vec3, Emission, SpotLight, CylinderLight, PointLight
}

light_enum! {
    /// Any light of a [`DLightSet`](crate::DLightSet): the `f64` twin of
    /// [`Light`], over [`DSpotLight`], [`DCylinderLight`] and
    /// [`DPointLight`].
    DLight, f64, DVec3, DEmission, DSpotLight, DCylinderLight, DPointLight
}
