//! POV-Ray's area lights: [`AreaLight`] spreads any of the crate's lights
//! over a grid of `size1 × size2` lightlets, as POV-Ray 3.7's
//! `area_light` item does.
//!
//! A lightlet is the light moved by an offset in the plane of the two
//! axes; it keeps the light's axis, profile and fade. So every spot or
//! point lightlet is an evaluation of the light's own kernels with its
//! model's location moved to the lightlet. A cylinder lightlet keeps the
//! centre's cylinder (POV-Ray tests the cone from the centre) and only its
//! fade distance is the lightlet's own: the projection of `X − C_k` on the
//! direction from `C_k` to `point_at`, which the lightlet reaches by
//! moving `X` along the axis. What POV-Ray does, and where in its source,
//! is in `docs/area-lights.md`.
#![forbid(unsafe_code)]

use super::attenuation::{points_as_soa, Attenuation};
use crate::error::{batch_lengths, same_lengths, Error};
use crate::models::fade::FadeKind;
use crate::models::vector::{cross, dot, norm, sub};
use crate::real::Real;

/// POV-Ray's `adaptive` level when a scene leaves it out: deep enough that
/// every lightlet is traced.
pub const DEFAULT_ADAPTIVE: u32 = 100;

/// The most lightlets along one axis. POV-Ray has no limit; its
/// documentation suggests 2 to 17, and a grid of 1024 × 1024 already needs
/// a shadow cache of 2^20 colours.
pub const MAX_AREA_SIZE: u32 = 1024;

/// POV-Ray's `EPSILON`: a lightlet whose `N·L` is below it lights nothing.
const EPSILON: f64 = 1e-10;

/// The largest colour distance between neighbouring corners at which
/// POV-Ray's adaptive soft shadow stops subdividing.
#[cfg(feature = "std")]
const ADAPTIVE_THRESHOLD: f64 = 0.1;

pub(crate) mod sealed {
    use super::Attenuation;

    /// How a light's lightlets differ from it.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub enum Lightlets {
        /// Spot and point lights: a lightlet is the light moved to its
        /// position, for the attenuation and for `N·L`.
        Moved,
        /// Cylinder lights: the cone stays the centre's; `N·L` uses the unit
        /// vector from `point_at` to the lightlet, and the fade distance (if
        /// `faded`) is measured along it.
        Cylinder {
            /// `point_at`.
            point_at: [f64; 3],
            /// The unit axis, from the location towards `point_at`.
            axis: [f64; 3],
            /// Whether the light has a distance fade.
            faded: bool,
        },
        /// `parallel` spot and point lights: a lightlet is the light's
        /// beam from its position along the direction to `point_at`, times
        /// (for a spot) the cone factor of that direction's angle from the
        /// axis; `N·L` uses the reversed direction.
        Parallel {
            /// `point_at`.
            point_at: [f64; 3],
            /// The unit axis, from the location towards `point_at`.
            axis: [f64; 3],
            /// Whether the light has a cone (a spot); a point light's beam
            /// has no cut.
            cone: bool,
        },
    }

    /// What an area light needs of a light.
    pub trait Sealed: Attenuation {
        /// The light's location, in `f64`.
        fn centre(&self) -> [f64; 3];
        /// How the lightlets differ from the light.
        fn lightlets(&self) -> Lightlets;
        /// The light moved to `location` (asked only for
        /// [`Lightlets::Moved`]).
        fn moved_to(&self, location: [f64; 3]) -> Self;
        /// The attenuation at `point` of the light moved to `location`,
        /// and the unit vector towards it (for [`Lightlets::Moved`]).
        fn moved_at(&self, location: [f64; 3], point: Self::Point) -> (Self::Real, Self::Point);
        /// The attenuation alone of [`moved_at`](Self::moved_at).
        fn moved_intensity(&self, location: [f64; 3], point: Self::Point) -> Self::Real;
        /// The attenuation at `point` of the light's beam from `location`
        /// along the unit `axis`, cut at its plane (for
        /// [`Lightlets::Parallel`]).
        fn beam_intensity(
            &self,
            location: [f64; 3],
            axis: [f64; 3],
            point: Self::Point,
        ) -> Self::Real;
        /// [`beam_intensity`](Self::beam_intensity) at structure-of-arrays
        /// points (equal lengths), on the light's batch kernel.
        fn beam_soa(
            &self,
            location: [f64; 3],
            axis: [f64; 3],
            xs: &[Self::Real],
            ys: &[Self::Real],
            zs: &[Self::Real],
            out: &mut [Self::Real],
        );
        /// A spot's attenuation at the cosine `cos` from its axis, without
        /// fade (`intensity_cos`); 1 for the other lights.
        fn cone_factor(&self, cos: f64) -> Self::Real;
        /// A point as an array.
        fn xyz(point: Self::Point) -> [Self::Real; 3];
        /// An array as a point.
        fn point(xyz: [Self::Real; 3]) -> Self::Point;
        /// The light's `intensity_batch` without the length checks.
        #[cfg(feature = "std")]
        fn attenuate_soa(
            &self,
            xs: &[Self::Real],
            ys: &[Self::Real],
            zs: &[Self::Real],
            out: &mut [Self::Real],
        );
        /// Adds `color · a · max(0, N·L)` to `acc` (the scenes' shading).
        #[cfg(feature = "std")]
        fn accumulate_soa(
            &self,
            color: [Self::Real; 3],
            a: &[Self::Real],
            points: [&[Self::Real]; 3],
            normals: [&[Self::Real]; 3],
            acc: [&mut [Self::Real]; 3],
        );
    }
}
use sealed::{Lightlets, Sealed};

/// The lights an [`AreaLight`] can spread: [`SpotLight`](crate::SpotLight),
/// [`CylinderLight`](crate::CylinderLight), [`PointLight`](crate::PointLight)
/// and their `f64` twins. Sealed.
pub trait AreaSource: Attenuation + Clone + Sealed {}

/// [`AreaSource`] for one light type: how its lightlets differ from it
/// (`$lightlets`, with the light as `$l`); the rest forwards to the
/// light's own methods.
macro_rules! area_source {
    ($Light:ident, $V:ident, |$l:ident| $lightlets:expr, |$c:ident, $cos:ident| $cone:expr) => {
        impl AreaSource for crate::$Light {}
        impl Sealed for crate::$Light {
            fn centre(&self) -> [f64; 3] {
                self.location().to_array().map(f64::from)
            }
            fn lightlets(&self) -> Lightlets {
                let $l = self;
                $lightlets
            }
            fn moved_to(&self, location: [f64; 3]) -> Self {
                crate::$Light::moved_to(self, location)
            }
            fn moved_at(&self, location: [f64; 3], point: glam::$V) -> (Self::Real, glam::$V) {
                crate::$Light::moved_at(self, location, point)
            }
            fn moved_intensity(&self, location: [f64; 3], point: glam::$V) -> Self::Real {
                crate::$Light::moved_intensity(self, location, point)
            }
            fn beam_intensity(
                &self,
                location: [f64; 3],
                axis: [f64; 3],
                point: glam::$V,
            ) -> Self::Real {
                let (model, exact) = self.beam_with(location, axis);
                crate::batch::kernel::intensity_at(&model, &exact, point.to_array())
            }
            fn beam_soa(
                &self,
                location: [f64; 3],
                axis: [f64; 3],
                xs: &[Self::Real],
                ys: &[Self::Real],
                zs: &[Self::Real],
                out: &mut [Self::Real],
            ) {
                let (model, exact) = self.beam_with(location, axis);
                crate::batch::kernel::intensity_soa(self.kernel(), &model, &exact, xs, ys, zs, out);
            }
            fn cone_factor(&self, $cos: f64) -> Self::Real {
                let $c = self;
                $cone
            }
            fn xyz(point: glam::$V) -> [Self::Real; 3] {
                point.to_array()
            }
            fn point(xyz: [Self::Real; 3]) -> glam::$V {
                glam::$V::from_array(xyz)
            }
            #[cfg(feature = "std")]
            fn attenuate_soa(
                &self,
                xs: &[Self::Real],
                ys: &[Self::Real],
                zs: &[Self::Real],
                out: &mut [Self::Real],
            ) {
                crate::$Light::attenuate(self, xs, ys, zs, out)
            }
            #[cfg(feature = "std")]
            fn accumulate_soa(
                &self,
                color: [Self::Real; 3],
                a: &[Self::Real],
                points: [&[Self::Real]; 3],
                normals: [&[Self::Real]; 3],
                acc: [&mut [Self::Real]; 3],
            ) {
                crate::$Light::accumulate(self, color, a, points, normals, acc)
            }
        }
    };
}

/// Spot and point lights: a lightlet is the light moved, or for a
/// `parallel` light its beam from the lightlet (`$cone`: whether the light
/// is a spot, whose `intensity_cos` is the cone factor).
macro_rules! located_source {
    ($($Light:ident, $V:ident, $F:ident, $cone:tt);*) => {$(
        area_source!(
            $Light,
            $V,
            |l| if l.is_parallel() {
                Lightlets::Parallel {
                    point_at: l.point_at().to_array().map(f64::from),
                    axis: l.exact_model().axis,
                    cone: $cone,
                }
            } else {
                Lightlets::Moved
            },
            |l, cos| located_source!(@cone $cone, l, cos, $F)
        );
    )*};
    (@cone true, $l:ident, $cos:ident, $F:ident) => { $l.intensity_cos($cos as $F) };
    (@cone false, $l:ident, $cos:ident, $F:ident) => {{
        let _ = ($l, $cos);
        1.0
    }};
}
located_source!(
    SpotLight, Vec3, f32, true;
    DSpotLight, DVec3, f64, true;
    PointLight, Vec3, f32, false;
    DPointLight, DVec3, f64, false
);

/// Cylinder lights: a lightlet keeps the centre's cylinder, so the
/// `moved_*` methods are never asked of them.
macro_rules! cylinder_source {
    ($($Light:ident, $V:ident);*) => {$(
        area_source!(
            $Light,
            $V,
            |l| Lightlets::Cylinder {
                point_at: l.point_at().to_array().map(f64::from),
                axis: l.exact_model().axis,
                faded: l.exact_model().fade.kind != FadeKind::None,
            },
            |_l, _cos| 1.0
        );
    )*};
}
cylinder_source!(CylinderLight, Vec3; DCylinderLight, DVec3);

/// A POV-Ray `area_light`: a light spread over a grid of `size1 × size2`
/// lightlets along `axis1` and `axis2`, centred on the light's location.
///
/// POV-Ray uses the grid in two places, and so does this type:
///
/// - **Soft shadows**, always: [`shadow`](Self::shadow) runs POV-Ray's
///   adaptive subdivision, asking the renderer's `visible` for the
///   lightlets POV-Ray would trace, and returns the averaged filter colour.
/// - **Attenuation and `N·L`**, only with `area_illumination on`
///   ([`area_illumination`](Self::area_illumination)): then
///   [`intensity`](Self::intensity) is the mean of the lightlets' own
///   attenuations (each from its own position), and [`shade`](Self::shade)
///   the mean of `A_k · N·L_k`. Without it, both are the light's own, from
///   its centre.
///
/// A POV-Ray diffuse pixel is then `colour · shadow · shade` (times the
/// surface's `diffuse` and pigment). Over a `parallel` spot or point light,
/// each lightlet shines along its direction to `point_at`, with that
/// direction's cone factor (`docs/area-lights.md`).
///
/// ```
/// use spotlight::{glam::Vec3, AreaLight, SpotLight};
/// let spot = SpotLight::new(Vec3::new(0.0, 5.0, 0.0), Vec3::ZERO, 20.0, 30.0, 0.0)?;
/// let area = AreaLight::new(spot, Vec3::X * 2.0, Vec3::Z * 2.0, 5, 5)?.area_illumination(true);
/// // The lightlets run from -1 to 1 along each axis, 0.5 apart.
/// assert_eq!(area.lightlet(Vec3::ZERO, 0, 4, [0.0; 2]), Vec3::new(-1.0, 5.0, 1.0));
/// // Under the centre, all 25 lightlets are in their full cone: 1 each.
/// assert_eq!(area.intensity(Vec3::ZERO), 1.0);
/// // Near the edge of the cone, the lightlets' cones overlap only partly.
/// let edge = Vec3::new(5.0 * 25f32.to_radians().tan(), 0.0, 0.0);
/// assert!(area.intensity(edge) > 0.0 && area.intensity(edge) < spot.intensity(edge) + 0.2);
/// # Ok::<(), spotlight::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaLight<L> {
    light: L,
    axis1: [f64; 3],
    axis2: [f64; 3],
    size1: u32,
    size2: u32,
    circular: bool,
    orient: bool,
    area_illumination: bool,
    adaptive: u32,
    centre: [f64; 3],
    lightlets: Lightlets,
}

/// The two axes of the grid for one shading point.
#[derive(Clone, Copy)]
struct Axes {
    axis1: [f64; 3],
    axis2: [f64; 3],
}

impl<L: AreaSource> AreaLight<L> {
    /// `light` spread over `size1 × size2` lightlets along `axis1` and
    /// `axis2` (POV-Ray's `area_light <axis1>, <axis2>, size1, size2`),
    /// with POV-Ray's defaults: not circular, not oriented,
    /// `area_illumination off`, `adaptive` 100 (every lightlet traced).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite axis component, or axes
    /// so long that a lightlet's position would overflow the light's float
    /// type (named `axis1`, with the axes' summed length);
    /// [`Error::NotPositive`] for a size of 0 and [`Error::OutOfRange`] for
    /// one above [`MAX_AREA_SIZE`].
    pub fn new(
        light: L,
        axis1: L::Point,
        axis2: L::Point,
        size1: u32,
        size2: u32,
    ) -> Result<Self, Error> {
        let finite =
            |names, axis| crate::models::vector::finite3(names, L::xyz(axis).map(Real::to_f64));
        let axis1 = finite(["axis1.x", "axis1.y", "axis1.z"], axis1)?;
        let axis2 = finite(["axis2.x", "axis2.y", "axis2.z"], axis2)?;
        for (parameter, size) in [("size1", size1), ("size2", size2)] {
            if size == 0 {
                return Err(Error::NotPositive {
                    parameter,
                    value: 0.0,
                });
            }
            if size > MAX_AREA_SIZE {
                return Err(Error::OutOfRange {
                    parameter,
                    value: f64::from(size),
                    range: "[1, 1024]",
                });
            }
        }
        let centre = light.centre();
        // Jitter and `orient` keep every lightlet within twice the axes'
        // summed length of the centre.
        let reach = 2.0 * (norm(axis1) + norm(axis2));
        let fits = |c: f64| {
            L::Real::from_f64(libm::fabs(c) + reach)
                .to_f64()
                .is_finite()
        };
        if !centre.iter().all(|c| fits(*c)) {
            return Err(Error::NonFinite {
                parameter: "axis1",
                value: norm(axis1) + norm(axis2),
            });
        }
        Ok(AreaLight {
            lightlets: light.lightlets(),
            light,
            axis1,
            axis2,
            size1,
            size2,
            circular: false,
            orient: false,
            area_illumination: false,
            adaptive: DEFAULT_ADAPTIVE,
            centre,
        })
    }

    /// POV-Ray's `circular`: the grid is mapped onto a disc (or an ellipse,
    /// for axes of unequal length).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] (naming `size1` or `size2`) for `true` on a
    /// grid with a size below 2, which POV-Ray refuses too ("Circular area
    /// light must have more than 1 point per axis").
    pub fn circular(mut self, circular: bool) -> Result<Self, Error> {
        if circular {
            self.check_circular()?;
        }
        self.circular = circular;
        self.orient &= circular;
        Ok(self)
    }

    /// POV-Ray's `orient`: for each shading point, the grid is turned to
    /// face it, both axes taking the length of `axis1`. POV-Ray makes an
    /// oriented light circular, and so does `orient(true)`.
    ///
    /// # Errors
    /// As [`circular`](Self::circular), for `true` on a grid with a size
    /// below 2.
    pub fn orient(mut self, orient: bool) -> Result<Self, Error> {
        if orient {
            self.check_circular()?;
            self.circular = true;
        }
        self.orient = orient;
        Ok(self)
    }

    /// POV-Ray's `area_illumination`: each lightlet's own attenuation and
    /// `N·L` count, averaged, instead of the centre's. Off by default.
    pub fn area_illumination(mut self, on: bool) -> Self {
        self.area_illumination = on;
        self
    }

    /// POV-Ray's `adaptive` level for [`shadow`](Self::shadow): the grid is
    /// subdivided at least this many times, and further wherever
    /// neighbouring corners differ. [`DEFAULT_ADAPTIVE`] (100) if not set.
    pub fn adaptive(mut self, level: u32) -> Self {
        self.adaptive = level;
        self
    }

    fn check_circular(&self) -> Result<(), Error> {
        for (parameter, size) in [("size1", self.size1), ("size2", self.size2)] {
            if size < 2 {
                return Err(Error::OutOfRange {
                    parameter,
                    value: f64::from(size),
                    range: "[2, 1024] with circular",
                });
            }
        }
        Ok(())
    }

    /// The light spread over the grid.
    pub fn light(&self) -> &L {
        &self.light
    }
    /// The first axis, as given.
    pub fn axis1(&self) -> L::Point {
        L::point(self.axis1.map(L::Real::from_f64))
    }
    /// The second axis, as given.
    pub fn axis2(&self) -> L::Point {
        L::point(self.axis2.map(L::Real::from_f64))
    }
    /// The number of lightlets along `axis1`.
    pub fn size1(&self) -> u32 {
        self.size1
    }
    /// The number of lightlets along `axis2`.
    pub fn size2(&self) -> u32 {
        self.size2
    }
    /// Whether the grid is mapped onto a disc.
    pub fn is_circular(&self) -> bool {
        self.circular
    }
    /// Whether the grid turns to face each point.
    pub fn is_oriented(&self) -> bool {
        self.orient
    }
    /// Whether the lightlets' own attenuations count.
    pub fn has_area_illumination(&self) -> bool {
        self.area_illumination
    }
    /// The `adaptive` level.
    pub fn adaptive_level(&self) -> u32 {
        self.adaptive
    }
    /// The number of lightlets, `size1 · size2`.
    pub fn lightlet_count(&self) -> usize {
        self.size1 as usize * self.size2 as usize
    }

    /// The position of lightlet `(u, v)` as POV-Ray places it for a
    /// shading `point` (which only `orient` looks at), with `jitter` the
    /// caller's offset in `[-0.5, 0.5]²` in grid steps (`[0, 0]` without
    /// POV-Ray's `jitter`).
    ///
    /// So that every position is one of the grid's (the light's reach in a
    /// [`LightSet`](crate::LightSet) relies on it), indices wrap around the
    /// grid (`u` is taken modulo `size1`, `v` modulo `size2`), a jitter
    /// component outside `[-0.5, 0.5]` or non-finite counts as 0, and a
    /// non-finite point (or the centre itself, with `orient`) leaves the
    /// axes unturned.
    pub fn lightlet(&self, point: L::Point, u: usize, v: usize, jitter: [L::Real; 2]) -> L::Point {
        let axes = self.axes_at(L::xyz(point).map(Real::to_f64));
        self.lightlet_point(&axes, u, v, jitter)
    }

    /// Lightlet `(u, v)`'s position in the light's point type, for the
    /// axes of one shading point: what `lightlet` returns and `shadow`
    /// hands to `visible`.
    fn lightlet_point(&self, axes: &Axes, u: usize, v: usize, jitter: [L::Real; 2]) -> L::Point {
        let o = self.offset(axes, u, v, jitter.map(Real::to_f64));
        L::point(self.position(o).map(L::Real::from_f64))
    }

    /// The unjittered lightlets' positions in POV-Ray's order (`v` outer),
    /// for a grid whose axes do not turn (without `orient`).
    fn fixed_positions(&self) -> impl Iterator<Item = [f64; 3]> + '_ {
        let axes = self.axes_at([0.0; 3]);
        (0..self.size2 as usize)
            .flat_map(move |v| (0..self.size1 as usize).map(move |u| (u, v)))
            .map(move |(u, v)| self.position(self.offset(&axes, u, v, [0.0; 2])))
    }

    /// The axes for a shading point: as given, or turned by `orient` to
    /// face it.
    fn axes_at(&self, point: [f64; 3]) -> Axes {
        let given = Axes {
            axis1: self.axis1,
            axis2: self.axis2,
        };
        if !self.orient {
            return given;
        }
        // The direction from the point to the centre, as POV-Ray's light
        // ray has it (for a cylinder, from point_at).
        let from = match self.lightlets {
            Lightlets::Moved => point,
            Lightlets::Cylinder { point_at, .. } | Lightlets::Parallel { point_at, .. } => point_at,
        };
        let Some(d) = crate::models::vector::towards(from, self.centre) else {
            return given;
        };
        // POV-Ray's rule: too near vertical for comfort, cross with y.
        let helper = if libm::fabs(libm::fabs(d[2]) - 1.0) < 0.01 {
            [0.0, 1.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        let len = norm(self.axis1);
        let axis1 = unit(cross(d, helper));
        let axis2 = unit(cross(d, axis1));
        Axes {
            axis1: axis1.map(|c| c * len),
            axis2: axis2.map(|c| c * len),
        }
    }

    /// Lightlet `(u, v)`'s offset from the centre: POV-Ray's grid (or its
    /// `circular` mapping) of the jittered indices.
    fn offset(&self, axes: &Axes, u: usize, v: usize, jitter: [f64; 2]) -> [f64; 3] {
        let jitter = jitter.map(|j| if (-0.5..=0.5).contains(&j) { j } else { 0.0 });
        let ju = (u % self.size1 as usize) as f64 + jitter[0];
        let jv = (v % self.size2 as usize) as f64 + jitter[1];
        let steps = |size: u32| f64::from(size - 1);
        let (s, t) = if self.circular {
            // Both sizes are above 1 here. POV-Ray's +0.001 keeps the
            // centre off the origin of the mapping.
            let s = ju / steps(self.size1) - 0.5 + 0.001;
            let t = jv / steps(self.size2) - 0.5 + 0.001;
            let r = libm::sqrt(s * s + t * t);
            let scale = if r > 0.0 {
                libm::fabs(s).max(libm::fabs(t)) / r
            } else {
                0.0
            };
            (s * scale, t * scale)
        } else {
            let along = |j: f64, size: u32| if size > 1 { j / steps(size) - 0.5 } else { 0.0 };
            (along(ju, self.size1), along(jv, self.size2))
        };
        [0, 1, 2].map(|i| axes.axis1[i] * s + axes.axis2[i] * t)
    }

    /// Lightlet `(u, v)` at `point`: its attenuation and the unit vector
    /// towards it for `N·L`.
    fn lightlet_at(
        &self,
        point: L::Point,
        axes: &Axes,
        u: usize,
        v: usize,
        jitter: [f64; 2],
    ) -> (L::Real, [f64; 3]) {
        let o = self.offset(axes, u, v, jitter);
        let lightlet = self.position(o);
        match self.lightlets {
            Lightlets::Moved => {
                let (a, towards) = self.light.moved_at(lightlet, point);
                (a, L::xyz(towards).map(Real::to_f64))
            }
            Lightlets::Cylinder { point_at, .. } => {
                let towards =
                    crate::models::vector::unit_direction(point_at, lightlet).unwrap_or([0.0; 3]);
                (self.cylinder_lightlet(point, lightlet), towards)
            }
            Lightlets::Parallel { .. } => match self.beam(lightlet) {
                Some(beam) => (beam.at(&self.light, lightlet, point), beam.towards),
                None => (L::Real::ZERO, [0.0; 3]),
            },
        }
    }

    /// The beam of a parallel light's lightlet at `lightlet`, `None` where
    /// it is dark (at `point_at`, or a spot's lightlet at 90° from the
    /// axis). POV-Ray's ray from it runs along `v = unit(lightlet −
    /// point_at)` and its length is the distance `s = (lightlet − X)·v`;
    /// a spot's cosine is `±v·(−axis)`, negated where `s <= 0`, so a
    /// lightlet whose direction leans back past 90° (one beyond
    /// `point_at`'s plane) lights the side behind it.
    fn beam(&self, lightlet: [f64; 3]) -> Option<LightletBeam<L::Real>> {
        let Lightlets::Parallel {
            point_at,
            axis,
            cone,
        } = self.lightlets
        else {
            return None;
        };
        let along = crate::models::vector::unit_direction(lightlet, point_at)?;
        let towards = along.map(|c| -c);
        if !cone {
            return Some(LightletBeam {
                axis: along,
                two_sided: true,
                factor: L::Real::ONE,
                towards,
            });
        }
        let cos = dot(along, axis);
        // The side POV-Ray lights, as a beam cut at its plane. (A lightlet
        // leaning back lights s <= 0 in POV-Ray; the reversed beam lights
        // s < 0: only the plane itself differs, docs/area-lights.md.)
        let (axis, cos) = if cos > 0.0 {
            (along, cos)
        } else if cos < 0.0 {
            (towards, -cos)
        } else {
            return None;
        };
        Some(LightletBeam {
            axis,
            two_sided: false,
            factor: self.light.cone_factor(cos),
            towards,
        })
    }

    /// The position of the lightlet at offset `o`.
    fn position(&self, o: [f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| self.centre[i] + o[i])
    }

    /// The attenuation at `point` of the lightlet at offset `o`.
    fn lightlet_attenuation(&self, point: L::Point, o: [f64; 3]) -> L::Real {
        let lightlet = self.position(o);
        match self.lightlets {
            Lightlets::Moved => self.light.moved_intensity(lightlet, point),
            Lightlets::Cylinder { .. } => self.cylinder_lightlet(point, lightlet),
            Lightlets::Parallel { .. } => self
                .beam(lightlet)
                .map_or(L::Real::ZERO, |beam| beam.at(&self.light, lightlet, point)),
        }
    }

    /// A cylinder lightlet at `lightlet`: the centre's cylinder, with the
    /// fade distance measured from the lightlet along the direction from
    /// it to `point_at`, which the light itself gives at `point` moved
    /// along the axis by the difference.
    fn cylinder_lightlet(&self, point: L::Point, lightlet: [f64; 3]) -> L::Real {
        let Lightlets::Cylinder {
            point_at,
            axis,
            faded: true,
        } = self.lightlets
        else {
            return self.light.intensity(point);
        };
        let x = L::xyz(point).map(Real::to_f64);
        let along = crate::models::vector::unit_direction(lightlet, point_at).unwrap_or(axis);
        let depth = dot(sub(x, lightlet), along);
        let k = dot(sub(x, self.centre), axis);
        let moved = [0, 1, 2].map(|i| L::Real::from_f64(x[i] + (depth - k) * axis[i]));
        self.light.intensity(L::point(moved))
    }

    /// Calls `f(u, v)` for every lightlet in POV-Ray's order (`v` outer).
    fn each_lightlet(&self, mut f: impl FnMut(usize, usize)) {
        for v in 0..self.size2 as usize {
            for u in 0..self.size1 as usize {
                f(u, v);
            }
        }
    }

    /// The attenuation POV-Ray uses at a surface point: the light's own
    /// (from the centre) without `area_illumination`, the mean of the
    /// lightlets' with it. In the light's range; never NaN or infinite.
    pub fn intensity(&self, point: L::Point) -> L::Real {
        self.intensity_jittered(point, |_, _| [L::Real::ZERO; 2])
    }

    /// [`intensity`](Self::intensity) with lightlet `(u, v)` jittered by
    /// `jitter(u, v)` (see [`lightlet`](Self::lightlet)).
    pub fn intensity_jittered(
        &self,
        point: L::Point,
        mut jitter: impl FnMut(usize, usize) -> [L::Real; 2],
    ) -> L::Real {
        if !self.area_illumination {
            return self.light.intensity(point);
        }
        let p = L::xyz(point).map(Real::to_f64);
        let axes = self.axes_at(p);
        // Summed in the light's type, in the batch's order, so that the
        // two agree.
        let mut sum = L::Real::ZERO;
        self.each_lightlet(|u, v| {
            let o = self.offset(&axes, u, v, jitter(u, v).map(Real::to_f64));
            sum = sum + self.lightlet_attenuation(point, o);
        });
        sum / self.count()
    }

    /// The number of lightlets, in the light's type.
    fn count(&self) -> L::Real {
        L::Real::from_f64(self.lightlet_count() as f64)
    }

    /// [`intensity`](Self::intensity) for points given as
    /// structure-of-arrays, written to `out`. With `area_illumination`
    /// (and without `orient`, whose grid turns from point to point), each
    /// lightlet is the light moved to its position and runs on the light's
    /// batch kernel, over blocks of the points; no allocation. The same
    /// values as [`intensity`](Self::intensity) within the light's own
    /// agreement of batch and scalar calls (bit for bit on the Portable
    /// and SSE2 kernels, within `2^-20` on the others: `docs/accuracy.md`).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the four slices differ in length;
    /// `out` is then untouched.
    pub fn intensity_batch(
        &self,
        xs: &[L::Real],
        ys: &[L::Real],
        zs: &[L::Real],
        out: &mut [L::Real],
    ) -> Result<(), Error> {
        batch_lengths(xs, ys, zs, out)?;
        if !self.area_illumination {
            return self.light.intensity_batch(xs, ys, zs, out);
        }
        if self.orient || matches!(self.lightlets, Lightlets::Cylinder { .. }) {
            for (i, o) in out.iter_mut().enumerate() {
                *o = self.intensity(L::point([xs[i], ys[i], zs[i]]));
            }
            return Ok(());
        }
        // Blocks small enough that a lightlet's output stays in L1 while
        // it is added, large enough that moving the light is nothing.
        const BLOCK: usize = 1024;
        let mut one = [L::Real::ZERO; BLOCK];
        let count = self.count();
        for begin in (0..xs.len()).step_by(BLOCK) {
            let end = (begin + BLOCK).min(xs.len());
            let (x, y, z) = (&xs[begin..end], &ys[begin..end], &zs[begin..end]);
            let (sum, one) = (&mut out[begin..end], &mut one[..end - begin]);
            sum.fill(L::Real::ZERO);
            // POV-Ray's order, as in `intensity`.
            for lightlet in self.fixed_positions() {
                if self.lightlets == Lightlets::Moved {
                    self.light
                        .moved_to(lightlet)
                        .intensity_batch(x, y, z, one)?;
                    for (s, &a) in sum.iter_mut().zip(one.iter()) {
                        *s = *s + a;
                    }
                    continue;
                }
                let Some(beam) = self.beam(lightlet) else {
                    continue;
                };
                // A two-sided beam adds the one behind: the two light
                // disjoint sides, so this is `intensity`'s sum bit for bit.
                let back = beam.axis.map(|c| -c);
                let sides: &[[f64; 3]] = if beam.two_sided {
                    &[beam.axis, back]
                } else {
                    &[beam.axis]
                };
                for &axis in sides {
                    self.light.beam_soa(lightlet, axis, x, y, z, one);
                    for (s, &a) in sum.iter_mut().zip(one.iter()) {
                        *s = *s + beam.factor * a;
                    }
                }
            }
            for s in sum.iter_mut() {
                *s = *s / count;
            }
        }
        Ok(())
    }

    /// [`intensity`](Self::intensity) for each point, written to `out`,
    /// through [`intensity_batch`](Self::intensity_batch) in blocks.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the slices differ in length; `out` is
    /// then untouched.
    pub fn intensity_points(&self, points: &[L::Point], out: &mut [L::Real]) -> Result<(), Error> {
        same_lengths(points.len(), &[("out", out.len())])?;
        points_as_soa(
            points,
            out,
            |p| L::xyz(*p),
            |xs, ys, zs, o| self.intensity_batch(xs, ys, zs, o),
        )
    }

    /// The unit vector from `point` towards the centre of the light, as
    /// the light itself has it ([`Attenuation::light_direction`]).
    pub fn light_direction(&self, point: L::Point) -> L::Point {
        self.light.light_direction(point)
    }

    /// What multiplies the light's colour in POV-Ray's diffuse term at a
    /// point with `normal` (facing the side being lit; of any length, it
    /// is normalised, and a zero or non-finite normal lights nothing),
    /// before shadows: `A · N·L` from the centre without `area_illumination`, and
    /// with it the mean over the lightlets of `A_k · N·L_k`, where a
    /// lightlet with `N·L_k < 10⁻¹⁰` adds nothing (POV-Ray's rule for
    /// lightlets behind the surface). In `[0, max A]`; never NaN or
    /// infinite.
    pub fn shade(&self, point: L::Point, normal: L::Point) -> L::Real {
        self.shade_jittered(point, normal, |_, _| [L::Real::ZERO; 2])
    }

    /// [`shade`](Self::shade) with lightlet `(u, v)` jittered by
    /// `jitter(u, v)`.
    pub fn shade_jittered(
        &self,
        point: L::Point,
        normal: L::Point,
        mut jitter: impl FnMut(usize, usize) -> [L::Real; 2],
    ) -> L::Real {
        let Some(n) = unit_normal(L::xyz(normal).map(Real::to_f64)) else {
            return L::Real::ZERO;
        };
        // A cosine of unit vectors is at most 1 but for their rounding (an
        // f32 light's direction is unit to a few ulps).
        L::Real::from_f64(self.lit(point, n, [EPSILON, 1.0], &mut jitter))
    }

    /// The mean over the lightlets (the centre alone without
    /// `area_illumination`) of `A_k · N·L_k`, counting only `N·L_k >=
    /// min_cos` and taking it as at most `max_cos`, for a normal `n` as
    /// given.
    fn lit(
        &self,
        point: L::Point,
        n: [f64; 3],
        [min_cos, max_cos]: [f64; 2],
        jitter: &mut impl FnMut(usize, usize) -> [L::Real; 2],
    ) -> f64 {
        let lit = |a: L::Real, towards: [f64; 3]| {
            let nl = dot(n, towards).min(max_cos);
            let a = a.to_f64();
            if nl >= min_cos && a > 0.0 {
                a * nl
            } else {
                0.0
            }
        };
        if !self.area_illumination {
            let towards = L::xyz(self.light.light_direction(point)).map(Real::to_f64);
            return lit(self.light.intensity(point), towards);
        }
        let axes = self.axes_at(L::xyz(point).map(Real::to_f64));
        let mut sum = 0.0;
        self.each_lightlet(|u, v| {
            let (a, towards) = self.lightlet_at(point, &axes, u, v, jitter(u, v).map(Real::to_f64));
            sum += lit(a, towards);
        });
        sum / self.lightlet_count() as f64
    }

    /// The direction and length of the shadow ray POV-Ray traces from
    /// `point` to a lightlet at `lightlet`: towards it, over the distance
    /// to it, for spot and point lights; for a cylinder or `parallel`
    /// light, whose light is parallel, from `point_at` towards the
    /// lightlet, over the distance to the lightlet's plane. For a renderer's `visible`. The
    /// zero vector and length 0 for a non-finite point or lightlet; a
    /// length beyond the float type saturates at its largest value. (For
    /// a cylinder light the length is negative behind the lightlet's
    /// plane, where POV-Ray's shadow ray meets nothing.)
    pub fn shadow_ray(&self, point: L::Point, lightlet: L::Point) -> (L::Point, L::Real) {
        let p = L::xyz(point).map(Real::to_f64);
        let c = L::xyz(lightlet).map(Real::to_f64);
        if !p.iter().chain(&c).all(|x| x.is_finite()) {
            return (L::point([L::Real::ZERO; 3]), L::Real::ZERO);
        }
        let (dir, len) = match self.lightlets {
            Lightlets::Moved => {
                let d = crate::models::vector::unit_direction(p, c).unwrap_or([0.0; 3]);
                (d, dot(sub(c, p), d))
            }
            Lightlets::Cylinder { point_at, axis, .. }
            | Lightlets::Parallel { point_at, axis, .. } => {
                let d =
                    crate::models::vector::unit_direction(point_at, c).unwrap_or(axis.map(|x| -x));
                (d, dot(sub(c, p), d))
            }
        };
        // Beyond the type's range (points near its largest values), the
        // length saturates at the largest value.
        let largest = L::Real::MAX.to_f64();
        let len = if len.is_finite() {
            len.clamp(-largest, largest)
        } else {
            0.0
        };
        (L::point(dir.map(L::Real::from_f64)), L::Real::from_f64(len))
    }
}

impl<L: AreaSource> Attenuation for AreaLight<L> {
    type Real = L::Real;
    type Point = L::Point;
    fn intensity(&self, point: L::Point) -> L::Real {
        AreaLight::intensity(self, point)
    }
    fn light_direction(&self, point: L::Point) -> L::Point {
        AreaLight::light_direction(self, point)
    }
    fn intensity_batch(
        &self,
        xs: &[L::Real],
        ys: &[L::Real],
        zs: &[L::Real],
        out: &mut [L::Real],
    ) -> Result<(), Error> {
        AreaLight::intensity_batch(self, xs, ys, zs, out)
    }
    fn intensity_points(&self, points: &[L::Point], out: &mut [L::Real]) -> Result<(), Error> {
        AreaLight::intensity_points(self, points, out)
    }
}

/// `n` normalised, through a power-of-two scaling so that no length
/// overflows or underflows; `None` for zero and non-finite normals.
fn unit_normal(n: [f64; 3]) -> Option<[f64; 3]> {
    if !n.iter().all(|c| c.is_finite()) {
        return None;
    }
    crate::models::vector::unit_direction([0.0; 3], n)
}
/// `a / |a|`, or `a` itself if it is zero.
fn unit(a: [f64; 3]) -> [f64; 3] {
    let len = norm(a);
    if len > 0.0 {
        a.map(|c| c / len)
    } else {
        a
    }
}

/// A parallel light's lightlet: its beam's direction and cut, its cone
/// factor, and the direction towards it for `N·L`.
#[derive(Clone, Copy, Debug)]
struct LightletBeam<F> {
    axis: [f64; 3],
    two_sided: bool,
    factor: F,
    towards: [f64; 3],
}

impl<F: Real> LightletBeam<F> {
    /// The lightlet's attenuation at `point`.
    fn at<L: AreaSource<Real = F>>(&self, light: &L, lightlet: [f64; 3], point: L::Point) -> F {
        let mut a = light.beam_intensity(lightlet, self.axis, point);
        if self.two_sided {
            // The beam behind: the two light disjoint sides (the plane
            // between is dark).
            a = a + light.beam_intensity(lightlet, self.axis.map(|c| -c), point);
        }
        self.factor * a
    }
}

/// What the scenes (`LightSet`) ask of an area light.
#[cfg(feature = "std")]
impl<L: AreaSource> AreaLight<L> {
    /// The farthest any lightlet can be from the centre, jittered or not,
    /// oriented or not: `|s|, |t| <= 1` for jitter up to half a grid step
    /// (1.001 with the circular mapping's shift), times the axes' lengths
    /// (both `|axis1|` with `orient`), widened by 2^-20 for rounding.
    pub(crate) fn extent(&self) -> f64 {
        let along = |axis: [f64; 3], size: u32| if size > 1 { norm(axis) } else { 0.0 };
        let reach = if self.orient {
            2.0 * norm(self.axis1)
        } else {
            along(self.axis1, self.size1) + along(self.axis2, self.size2)
        };
        reach * 1.001 * (1.0 + libm::ldexp(1.0, -20))
    }

    /// What the light gives a point for the many-light sampler's leaves:
    /// the mean of `A_k · max(0, N·L_k)` for the normal as given, or the
    /// attenuation for a point in a volume (`None`).
    pub(crate) fn weight(&self, point: L::Point, normal: Option<[f64; 3]>) -> f64 {
        match normal {
            None => self.intensity(point).to_f64(),
            Some(n) => self.lit(point, n, [f64::MIN_POSITIVE, f64::INFINITY], &mut |_, _| {
                [L::Real::ZERO; 2]
            }),
        }
    }

    /// Adds `color · Σ_k A_k · max(0, N·L_k) / count` to `acc` at each
    /// point (the normals as given), as `LightSet::shade_points` does for
    /// a single light; `a` is scratch of the points' length. Every
    /// lightlet on the light's kernels where its offset is fixed.
    pub(crate) fn accumulate_soa(
        &self,
        color: [L::Real; 3],
        points: [&[L::Real]; 3],
        normals: [&[L::Real]; 3],
        a: &mut [L::Real],
        acc: [&mut [L::Real]; 3],
    ) {
        let [xs, ys, zs] = points;
        if !self.area_illumination {
            self.light.attenuate_soa(xs, ys, zs, a);
            self.light.accumulate_soa(color, a, points, normals, acc);
            return;
        }
        let [ar, ag, ab] = acc;
        if self.orient || self.lightlets != Lightlets::Moved {
            for i in 0..xs.len() {
                let n = [normals[0][i], normals[1][i], normals[2][i]].map(Real::to_f64);
                let point = L::point([xs[i], ys[i], zs[i]]);
                let lit = L::Real::from_f64(self.lit(
                    point,
                    n,
                    [f64::MIN_POSITIVE, f64::INFINITY],
                    &mut |_, _| [L::Real::ZERO; 2],
                ));
                ar[i] = ar[i] + color[0] * lit;
                ag[i] = ag[i] + color[1] * lit;
                ab[i] = ab[i] + color[2] * lit;
            }
            return;
        }
        let count = self.count();
        let share = color.map(|c| c / count);
        for lightlet in self.fixed_positions() {
            let moved = self.light.moved_to(lightlet);
            moved.attenuate_soa(xs, ys, zs, a);
            moved.accumulate_soa(share, a, points, normals, [&mut *ar, &mut *ag, &mut *ab]);
        }
    }

    /// The light's `intensity_batch` without the length checks.
    pub(crate) fn attenuate_soa(
        &self,
        xs: &[L::Real],
        ys: &[L::Real],
        zs: &[L::Real],
        out: &mut [L::Real],
    ) {
        // The lengths are equal: the checks pass.
        let _ = self.intensity_batch(xs, ys, zs, out);
    }

    /// [`intensity_batch`](Self::intensity_batch) spread over every core
    /// (feature `rayon`), in blocks of a few thousand points: the same
    /// values, bit for bit.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the four slices differ in length;
    /// `out` is then untouched.
    #[cfg(feature = "rayon")]
    pub fn par_intensity_batch(
        &self,
        xs: &[L::Real],
        ys: &[L::Real],
        zs: &[L::Real],
        out: &mut [L::Real],
    ) -> Result<(), Error>
    where
        L: Sync,
    {
        batch_lengths(xs, ys, zs, out)?;
        crate::parallel::batch(xs, ys, zs, out, |x, y, z, o| self.attenuate_soa(x, y, z, o));
        Ok(())
    }
}

#[cfg(feature = "std")]
impl<L: AreaSource> AreaLight<L> {
    /// POV-Ray's adaptive soft shadow at `point` for a light of colour
    /// `rgb 1`: the averaged filter colour of the lightlets POV-Ray traces.
    ///
    /// Calls `visible(lightlet)` once for each lightlet POV-Ray would
    /// trace, in its order of recursion (the grid's four corners first,
    /// then each quarter's, reusing corners already traced), with
    /// `jitter(u, v)` the caller's offset for lightlet `(u, v)` (return
    /// `[0, 0]` without `jitter`). `visible` returns the filter colour
    /// along the shadow ray ([`shadow_ray`](Self::shadow_ray) says which
    /// ray): `[1, 1, 1]` unblocked, `[0, 0, 0]` blocked (a non-finite
    /// component counts as 0). A region is
    /// subdivided while its level is below [`adaptive`](Self::adaptive)'s
    /// or two neighbouring corners differ by more than 0.1 (the sum of the
    /// channels' differences).
    ///
    /// Without `area_illumination` POV-Ray compares the corners' colours
    /// times the centre's attenuation, and traces nothing where that is
    /// 0: then this returns `[0, 0, 0]` without calling `visible`. For a
    /// light of another colour, use [`shadow_coloured`](Self::shadow_coloured).
    pub fn shadow(
        &self,
        point: L::Point,
        jitter: impl FnMut(usize, usize) -> [L::Real; 2],
        visible: impl FnMut(L::Point) -> [L::Real; 3],
    ) -> [L::Real; 3] {
        self.shadow_coloured(point, [L::Real::ONE; 3], jitter, visible)
    }

    /// [`shadow`](Self::shadow) for a light of colour `colour`, which
    /// scales the colours POV-Ray's adaptive test compares.
    pub fn shadow_coloured(
        &self,
        point: L::Point,
        colour: [L::Real; 3],
        mut jitter: impl FnMut(usize, usize) -> [L::Real; 2],
        mut visible: impl FnMut(L::Point) -> [L::Real; 3],
    ) -> [L::Real; 3] {
        let attenuation = if self.area_illumination {
            1.0
        } else {
            self.light.intensity(point).to_f64()
        };
        let scale = colour.map(|c| c.to_f64() * attenuation);
        // POV-Ray skips a light whose colour at the point is below EPSILON.
        if !scale.iter().any(|c| libm::fabs(*c) >= EPSILON) {
            return [L::Real::ZERO; 3];
        }
        let p = L::xyz(point).map(Real::to_f64);
        let axes = self.axes_at(p);
        let mut walk = ShadowWalk {
            grid: std::vec![None; self.lightlet_count()],
            scale,
            sample: |u: usize, v: usize| {
                let at = self.lightlet_point(&axes, u, v, jitter(u, v));
                // A non-finite filter colour from the caller counts as 0.
                visible(at).map(|c| Some(c.to_f64()).filter(|c| c.is_finite()).unwrap_or(0.0))
            },
            size2: self.size2 as usize,
            adaptive: self.adaptive,
        };
        let last = (self.size1 as usize - 1, self.size2 as usize - 1);
        walk.region((0, 0), last, 0).map(L::Real::from_f64)
    }
}

/// POV-Ray's recursion over the grid for one shadow.
#[cfg(feature = "std")]
struct ShadowWalk<S> {
    /// Each lightlet's filter colour, once traced (index `u · size2 + v`).
    grid: std::vec::Vec<Option<[f64; 3]>>,
    scale: [f64; 3],
    sample: S,
    size2: usize,
    adaptive: u32,
}

#[cfg(feature = "std")]
impl<S: FnMut(usize, usize) -> [f64; 3]> ShadowWalk<S> {
    /// The mean filter colour of the region from corner `lo` to `hi`.
    fn region(&mut self, lo: (usize, usize), hi: (usize, usize), level: u32) -> [f64; 3] {
        let corners = [(lo.0, lo.1), (hi.0, lo.1), (lo.0, hi.1), (hi.0, hi.1)];
        let mut c = corners.map(|(u, v)| {
            let cell = u * self.size2 + v;
            *self.grid[cell].get_or_insert_with(|| (self.sample)(u, v))
        });
        let distance = |a: [f64; 3], b: [f64; 3]| -> f64 {
            (0..3)
                .map(|i| libm::fabs(self.scale[i] * a[i] - self.scale[i] * b[i]))
                .sum()
        };
        let split = hi.0 - lo.0 > 1 || hi.1 - lo.1 > 1;
        if split
            && (level < self.adaptive
                || distance(c[0], c[1]) > ADAPTIVE_THRESHOLD
                || distance(c[1], c[3]) > ADAPTIVE_THRESHOLD
                || distance(c[3], c[2]) > ADAPTIVE_THRESHOLD
                || distance(c[2], c[0]) > ADAPTIVE_THRESHOLD)
        {
            // POV-Ray's halves: floor and ceil of the midpoint.
            let (u_lo, u_hi) = ((lo.0 + hi.0) / 2, (lo.0 + hi.0).div_ceil(2));
            let (v_lo, v_hi) = ((lo.1 + hi.1) / 2, (lo.1 + hi.1).div_ceil(2));
            c[0] = self.region(lo, (u_lo, v_lo), level + 1);
            c[1] = self.region((u_hi, lo.1), (hi.0, v_lo), level + 1);
            c[2] = self.region((lo.0, v_hi), (u_lo, hi.1), level + 1);
            c[3] = self.region((u_hi, v_hi), hi, level + 1);
        }
        [0, 1, 2].map(|i| (c[0][i] + c[1][i] + c[2][i] + c[3][i]) * 0.25)
    }
}
