//! [`Light`] and [`DLight`]: one type for any light of a set, and what a
//! set asks of it.

use super::reach::{self, Reach, ReachInputs};
use super::sampler::FadeBound;
use crate::error::Error;
use crate::lights::attenuation::Attenuation;
use crate::real::KernelReal;
use crate::{
    AreaLight, CylinderLight, DCylinderLight, DEmission, DPointLight, DSpotLight, Emission,
    PointLight, SpotLight,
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
    /// What the light gives a point with `normal` (as given, not
    /// normalised), `A · max(0, N·L)`, or its attenuation `A` at a point in
    /// a volume (`None`); the mean over the lightlets for an area light
    /// with `area_illumination`.
    fn weight(&self, point: [Self::F; 3], normal: Option<[f64; 3]>) -> f64;
    /// The attenuation at structure-of-arrays points (equal lengths).
    fn attenuate(&self, xs: &[Self::F], ys: &[Self::F], zs: &[Self::F], out: &mut [Self::F]);
    /// Adds `color · A · max(0, N·L)` to `acc`, point by point (for an
    /// area light with `area_illumination`, the mean over its lightlets);
    /// `a` is scratch of the points' length.
    fn shade_into(
        &self,
        color: [Self::F; 3],
        points: [&[Self::F]; 3],
        normals: [&[Self::F]; 3],
        a: &mut [Self::F],
        acc: [&mut [Self::F]; 3],
    );
}

/// `match` over a light enum's variants: `$single` for the single lights,
/// `$area` for the area lights, each with the variant's light bound to the
/// name given.
macro_rules! each_light {
    ($light:expr, $Light:ident, |$l:ident| $single:expr, |$a:ident| $area:expr) => {
        match $light {
            $Light::Spot($l) => $single,
            $Light::Cylinder($l) => $single,
            $Light::Point($l) => $single,
            $Light::AreaSpot($a) => $area,
            $Light::AreaCylinder($a) => $area,
            $Light::AreaPoint($a) => $area,
        }
    };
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
            /// An area spotlight.
            AreaSpot(AreaLight<$Spot>),
            /// An area cylinder light.
            AreaCylinder(AreaLight<$Cylinder>),
            /// An area point light.
            AreaPoint(AreaLight<$Point>),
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
        impl From<AreaLight<$Spot>> for $Light {
            fn from(light: AreaLight<$Spot>) -> Self {
                $Light::AreaSpot(light)
            }
        }
        impl From<AreaLight<$Cylinder>> for $Light {
            fn from(light: AreaLight<$Cylinder>) -> Self {
                $Light::AreaCylinder(light)
            }
        }
        impl From<AreaLight<$Point>> for $Light {
            fn from(light: AreaLight<$Point>) -> Self {
                $Light::AreaPoint(light)
            }
        }

        impl $Light {
            /// The light as a trait object, whatever its kind.
            fn inner(&self) -> &dyn Attenuation<Real = $F, Point = glam::$V> {
                each_light!(self, $Light, |l| l, |a| a)
            }

            /// Whether the light is a `parallel` spot or point light (or an
            /// area light of one), which sets do not take yet.
            pub(crate) fn is_beam(&self) -> bool {
                match self {
                    $Light::Spot(l) => l.is_parallel(),
                    $Light::Point(l) => l.is_parallel(),
                    $Light::AreaSpot(a) => a.light().is_parallel(),
                    $Light::AreaPoint(a) => a.light().is_parallel(),
                    $Light::Cylinder(_) | $Light::AreaCylinder(_) => false,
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
            /// (see [`SpotLight::power`](crate::SpotLight::power)); an
            /// area light's is its light's (the lightlets share it).
            pub fn power(&self) -> $F {
                each_light!(self, $Light, |l| l.power(), |a| a.light().power())
            }

            /// A ray drawn from the light's emission (see
            /// [`SpotLight::sample_emission`](crate::SpotLight::sample_emission));
            /// an area light emits from its centre, as POV-Ray shoots an
            /// area light's photons without `photons { area_light }`.
            pub fn sample_emission(&self, u: [$F; 2]) -> $Emission {
                each_light!(self, $Light, |l| l.sample_emission(u), |a| a.light().sample_emission(u))
            }

            /// Where the light is (an area light's centre).
            pub fn location(&self) -> glam::$V {
                each_light!(self, $Light, |l| l.location(), |a| a.light().location())
            }

            /// The light's `intensity_batch` spread over every core (feature
            /// `rayon`): the same values, bit for bit.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] if the four slices differ in
            /// length; `out` is then untouched.
            #[cfg(feature = "rayon")]
            pub fn par_intensity_batch(&self, xs: &[$F], ys: &[$F], zs: &[$F], out: &mut [$F]) -> Result<(), Error> {
                each_light!(self, $Light, |l| l.par_intensity_batch(xs, ys, zs, out), |a| a.par_intensity_batch(xs, ys, zs, out))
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
                let fade = each_light!(self, $Light, |l| l.exact_model().fade, |a| a.light().exact_model().fade);
                FadeBound::of(&fade)
            }

            fn is_parallel(&self) -> bool {
                matches!(self, $Light::Cylinder(_) | $Light::AreaCylinder(_))
            }

            fn weight(&self, point: [$F; 3], normal: Option<[f64; 3]>) -> f64 {
                let p = glam::$V::from_array(point);
                let single = || {
                    let a = crate::real::Real::to_f64(self.intensity(p));
                    let l = self.light_direction(p).to_array().map(crate::real::Real::to_f64);
                    let cosine = normal.map_or(1.0, |n| (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]).max(0.0));
                    a * cosine
                };
                each_light!(self, $Light, |_l| single(), |a| a.weight(p, normal))
            }

            fn reach(&self, cutoff: f64) -> Reach {
                let single = |light: &$Light| light.single_reach(cutoff);
                match self {
                    $Light::Spot(_) | $Light::Cylinder(_) | $Light::Point(_) => single(self),
                    $Light::AreaSpot(a) => reach::widened(single(&$Light::Spot(*a.light())), a.extent()),
                    $Light::AreaPoint(a) => reach::widened(single(&$Light::Point(*a.light())), a.extent()),
                    $Light::AreaCylinder(a) => {
                        // Without fade every lightlet attenuates as the
                        // centre; with it, a lightlet's fade distance runs
                        // along its own slanted direction: no bound here.
                        let centre = single(&$Light::Cylinder(*a.light()));
                        let faded = a.light().exact_model().fade.kind != crate::models::fade::FadeKind::None;
                        if faded && a.has_area_illumination() { reach::everywhere(centre) } else { centre }
                    }
                }
            }

            fn attenuate(&self, xs: &[$F], ys: &[$F], zs: &[$F], out: &mut [$F]) {
                each_light!(self, $Light, |l| l.attenuate(xs, ys, zs, out), |a| a.attenuate_soa(xs, ys, zs, out))
            }

            fn shade_into(
                &self,
                color: [$F; 3],
                points: [&[$F]; 3],
                normals: [&[$F]; 3],
                a: &mut [$F],
                acc: [&mut [$F]; 3],
            ) {
                let [xs, ys, zs] = points;
                each_light!(
                    self,
                    $Light,
                    |l| {
                        l.attenuate(xs, ys, zs, a);
                        l.accumulate(color, a, points, normals, acc)
                    },
                    |area| area.accumulate_soa(color, points, normals, a, acc)
                )
            }
        }

        impl $Light {
            /// The reach of a single light (not an area light).
            fn single_reach(&self, cutoff: f64) -> Reach {
                let inputs = |fade| ReachInputs {
                    cutoff,
                    accuracy: each_light!(self, $Light, |l| l.accuracy(), |a| a.light().accuracy()),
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
                    $Light::AreaSpot(a) => $Light::Spot(*a.light()).single_reach(cutoff),
                    $Light::AreaCylinder(a) => $Light::Cylinder(*a.light()).single_reach(cutoff),
                    $Light::AreaPoint(a) => $Light::Point(*a.light()).single_reach(cutoff),
                }
            }
        }
    };
}

light_enum! {
    /// Any light of a [`LightSet`](crate::LightSet): a [`SpotLight`], a
    /// [`CylinderLight`] or a [`PointLight`] (`f32`, [`glam::Vec3`]), or an
    /// [`AreaLight`] of one, each convertible into it with `From`. It implements [`Attenuation`] by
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
    /// [`DPointLight`] and their area lights.
    DLight, f64, DVec3, DEmission, DSpotLight, DCylinderLight, DPointLight
}
