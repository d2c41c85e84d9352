//! Scenes: many lights, culled with a stated error bound, shaded tile by
//! tile on the batch kernels.
//!
//! A [`LightSet`] holds lights and their colours. For each light it works
//! out, once, the region it *reaches*: where its attenuation can be at
//! least the set's cutoff (more than 0 for a cutoff of 0), from the
//! light's own parameters (`reach.rs` gives each bound). A hierarchy over
//! those regions (`bvh.rs`) answers "which lights can reach this box" in
//! about the time it takes to list them; points are shaded in tiles of
//! consecutive points, culled by their boxes (four tiles to a query, then
//! a ball test per tile), then lit by each reaching
//! light's batch kernel.
//!
//! The layers: `reach` (what a light reaches), `bounds` (boxes against
//! cones, cylinders and spheres), `bvh` (the hierarchy), `light` (the
//! light enums), `alias` (choosing a light by power), `set` (the sets and
//! the tile loop).
#![forbid(unsafe_code)]

mod alias;
mod bounds;
mod bvh;
mod gpu;
mod light;
mod reach;
mod sampler;
mod set;
mod tile;

pub use light::{DLight, Light};
use set::Core;
pub use set::LightId;

use crate::error::Error;
use crate::real::Real;

/// A probability in `F`: rounded, but never from positive to 0 (the
/// smallest normal `f32` then).
fn probability<F: Real>(p: f64) -> F {
    let q = F::from_f64(p);
    if p > 0.0 && q == F::ZERO {
        F::from_f64(f64::from(f32::MIN_POSITIVE))
    } else {
        q
    }
}

/// Generates a light set type and its visitor item for one float width.
macro_rules! light_set {
    (
        $(#[$meta:meta])*
        $Set:ident, $Reaching:ident, $Light:ident, $F:ident, $V:ident
    ) => {
        $(#[$meta])*
        #[derive(Clone, Debug)]
        pub struct $Set {
            core: Core<$Light>,
        }

        /// A light that reaches a tile, as a set's `visit_tile` hands it
        /// over.
        #[derive(Clone, Copy, Debug)]
        pub struct $Reaching<'a> {
            /// The light's id in its set.
            pub id: LightId,
            /// The light.
            pub light: &'a $Light,
            /// Its colour, as pushed.
            pub color: glam::$V,
            /// Its attenuation at each point of the tile, in order.
            pub attenuation: &'a [$F],
        }

        impl Default for $Set {
            fn default() -> Self {
                Self::new()
            }
        }

        impl $Set {
            /// An empty set with a cutoff of 0: lights are skipped only
            /// where they are exactly 0.
            pub fn new() -> Self {
                $Set {
                    core: Core::with_cutoff(0.0).expect("0 is a valid cutoff"),
                }
            }

            /// An empty set that skips a light wherever its attenuation is
            /// below `cutoff` (1/1024, say, for 8-bit output): this is what
            /// gives a fade or a tightness a finite reach.
            ///
            /// # Errors
            /// [`Error::NonFinite`], [`Error::Negative`] or
            /// [`Error::OutOfRange`] naming `cutoff` unless it is finite and
            /// in `[0, 1)`.
            pub fn with_cutoff(cutoff: $F) -> Result<Self, Error> {
                Ok($Set {
                    core: Core::with_cutoff(crate::real::Real::to_f64(cutoff))?,
                })
            }

            /// The cutoff.
            pub fn cutoff(&self) -> $F {
                <$F as crate::real::Real>::from_f64(self.core.cutoff())
            }

            /// Adds a light with its colour (an RGB multiplier of its
            /// attenuation) and returns its id; ids are handed out in push
            /// order. Works out the light's reach now; the hierarchy is
            /// rebuilt on the next query.
            ///
            /// # Errors
            /// [`Error::NonFinite`] or [`Error::Negative`] naming the
            /// colour component (`"color.g"`, ...), [`Error::TooManyLights`]
            /// past `u32::MAX − 1` lights, [`Error::Unsupported`] for a
            /// `parallel` spot or point light (or an area light of one),
            /// which sets do not take yet; the set is then unchanged.
            pub fn push(&mut self, light: impl Into<$Light>, color: glam::$V) -> Result<LightId, Error> {
                let light = light.into();
                if light.is_beam() {
                    return Err(Error::Unsupported { parameter: "parallel", by: stringify!($Set) });
                }
                self.core.push(light, color.to_array())
            }

            /// How many lights the set holds.
            pub fn len(&self) -> usize {
                self.core.len()
            }

            /// Whether the set holds no light.
            pub fn is_empty(&self) -> bool {
                self.core.len() == 0
            }

            /// The light with this id, if the set has it.
            pub fn get(&self, id: LightId) -> Option<&$Light> {
                self.core.get(id)
            }

            /// Every light with its id, in push order.
            pub fn iter(&self) -> impl Iterator<Item = (LightId, &$Light)> {
                self.core.iter()
            }

            /// The colour of the light with this id, if the set has it.
            pub fn color(&self, id: LightId) -> Option<glam::$V> {
                self.core.color(id).map(glam::$V::from_array)
            }

            /// The bytes the set holds: its lights, colours, reaches and
            /// hierarchy (which this builds, if a push made it stale).
            pub fn memory_bytes(&self) -> usize {
                self.core.memory()
            }

            /// The ids, in push order, of every light that can reach at
            /// least the cutoff (more than 0 for a cutoff of 0) somewhere
            /// in the closed box `min..=max`. Conservative: it may list a
            /// light that turns out darker than that everywhere in the
            /// box, never leave out one that is not.
            ///
            /// # Errors
            /// [`Error::NonFinite`] for a non-finite corner coordinate
            /// (`"min.x"`, ...), [`Error::InvertedBox`] if `min > max` along
            /// an axis.
            pub fn lights_in_box(&self, min: glam::$V, max: glam::$V) -> Result<impl Iterator<Item = LightId> + '_, Error> {
                Ok(self.core.lights_in_box(min.to_array(), max.to_array())?.into_iter())
            }

            /// The unshadowed direct light at each point:
            /// `out[i] = Σ color · (A(points[i]) · max(0, N·L))` over the
            /// set, with `N = normals[i]` and `L` the light's own
            /// `light_direction`, summed in push order. Points are shaded
            /// in tiles of consecutive points, culled by their boxes and
            /// lit by each reaching light's batch kernel, so points near
            /// each other in the slice should be near each other in space.
            ///
            /// A light is skipped only where its attenuation is below the
            /// cutoff, so `out` differs from the sum over every light by
            /// at most `Σ |color| · cutoff · |N|` over the skipped lights
            /// (`Σ |color| · cutoff` for unit normals); with a cutoff of 0
            /// it is that sum, bit for bit. Non-finite points
            /// get 0, and so does every term that would be NaN.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] naming `normals` or `out` if the
            /// slices differ in length; `out` is then untouched.
            pub fn shade_points(&self, points: &[glam::$V], normals: &[glam::$V], out: &mut [glam::$V]) -> Result<(), Error> {
                Core::<$Light>::check_shading(points.len(), normals.len(), out.len())?;
                self.core.shade(points, normals, out);
                Ok(())
            }

            /// [`shade_points`](Self::shade_points) spread over every core
            /// (feature `rayon`), with the same result bit for bit.
            ///
            /// # Errors
            /// As [`shade_points`](Self::shade_points).
            #[cfg(feature = "rayon")]
            pub fn par_shade_points(&self, points: &[glam::$V], normals: &[glam::$V], out: &mut [glam::$V]) -> Result<(), Error> {
                Core::<$Light>::check_shading(points.len(), normals.len(), out.len())?;
                self.core.par_shade(points, normals, out);
                Ok(())
            }

            /// A light chosen with probability proportional to its
            /// [`power`](Light::power) times the luminance of its colour
            /// (Rec. 709: `0.2126 r + 0.7152 g + 0.0722 b`), for `u` in
            /// `[0, 1]` (outside counts as the nearer end, NaN as 0), and
            /// that probability: what a path tracer or photon mapper picks
            /// a light with before it samples the light's emission. Constant
            /// time (an alias table, built on the first call after a push,
            /// in `O(N)`). If every light is black, each has probability
            /// `1/N`; an empty set returns probability 0 and the id of
            /// index 0, which [`get`](Self::get) rejects.
            ///
            /// See the example on [`LightSet`](crate::LightSet).
            pub fn sample_light(&self, u: $F) -> (LightId, $F) {
                let (id, p) = self.core.sample_light(crate::real::Real::to_f64(u));
                (id, <$F as crate::real::Real>::from_f64(p))
            }

            /// The probability with which [`sample_light`](Self::sample_light)
            /// picks the light `id` (0 for an id the set does not have).
            pub fn light_pdf(&self, id: LightId) -> $F {
                <$F as crate::real::Real>::from_f64(self.core.light_pdf(id))
            }

            /// One light picked for next-event estimation at a shading
            /// point, with the probability of picking it: lights are
            /// weighed by what they can give `point` (a light tree over the
            /// culling hierarchy: bounds from each node's reach, fade and
            /// direction, then each leaf light's exact `luminance(colour) ·
            /// A · max(0, N·L)`), so that a pick rarely lands on a light
            /// that is dark there. `normal` is the shading normal (any
            /// length); [`ZERO`](glam::$V::ZERO) means a point in a volume
            /// (no cosine). `u` in `[0, 1]` (outside counts as the nearer
            /// end); the pick is monotone in `u` within each node of the
            /// tree, so stratified `u` stay stratified.
            ///
            /// `None` for an empty set, a non-finite point, normal or `u`,
            /// and where no light of the set can reach `point` (the sum
            /// of every light is then exactly 0, up to the cutoff).
            /// Otherwise every light of non-zero colour has a positive
            /// probability, and the probabilities of all lights sum to 1.
            /// Use [`sample_light`](Self::sample_light) (power alone) to
            /// start a photon or light path, where there is no point yet.
            ///
            /// ```
            /// use spotlight::{glam::Vec3, LightSet, SpotLight};
            /// let mut set = LightSet::new();
            /// for x in [0.0, 20.0, 40.0] {
            ///     let at = Vec3::new(x, 0.0, 10.0);
            ///     set.push(SpotLight::new(at, Vec3::new(x, 0.0, 0.0), 10.0, 15.0, 0.0)?, Vec3::ONE)?;
            /// }
            /// // Under the second lamp, only the second lamp lights the floor.
            /// let (point, normal) = (Vec3::new(20.0, 0.0, 0.0), Vec3::Z);
            /// let (id, p) = set.sample_light_at(point, normal, 0.5).unwrap();
            /// assert_eq!(id.index(), 1);
            /// assert!(p > 0.999);
            /// assert_eq!(p, set.light_pmf_at(point, normal, id));
            /// // The estimator of the direct light: f / p for the light picked.
            /// let light = set.get(id).unwrap();
            /// let f = light.intensity(point) * normal.dot(light.light_direction(point)).max(0.0);
            /// assert!((f / p - 1.0).abs() < 1e-3);
            /// # Ok::<(), spotlight::Error>(())
            /// ```
            pub fn sample_light_at(&self, point: glam::$V, normal: glam::$V, u: $F) -> Option<(LightId, $F)> {
                let (id, p) = self.core.sample_light_at(point.to_array(), normal.to_array(), u)?;
                Some((id, crate::scene::probability::<$F>(p)))
            }

            /// The probability that [`sample_light_at`](Self::sample_light_at)
            /// picks `id` at this shading point: the one it returns with
            /// `id`, for multiple importance sampling (0 for an id the set
            /// does not have, and wherever `sample_light_at` is `None` for
            /// a finite `u`; it does not depend on `u`).
            pub fn light_pmf_at(&self, point: glam::$V, normal: glam::$V, id: LightId) -> $F {
                crate::scene::probability::<$F>(self.core.light_pmf_at(point.to_array(), normal.to_array(), id))
            }

            /// [`sample_light_at`](Self::sample_light_at) for each shading
            /// point, with its own `u`, into `out`.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] unless `normals`, `us` and `out`
            /// are as long as `points`; `out` is then untouched.
            pub fn sample_lights_at(
                &self,
                points: &[glam::$V],
                normals: &[glam::$V],
                us: &[$F],
                out: &mut [Option<(LightId, $F)>],
            ) -> Result<(), Error> {
                crate::error::same_lengths(points.len(), &[("normals", normals.len()), ("us", us.len()), ("out", out.len())])?;
                self.core.sample_lights_at(points, normals, us, out);
                Ok(())
            }

            /// [`sample_lights_at`](Self::sample_lights_at) spread over
            /// every core (feature `rayon`), with the same results.
            ///
            /// # Errors
            /// As [`sample_lights_at`](Self::sample_lights_at).
            #[cfg(feature = "rayon")]
            pub fn par_sample_lights_at(
                &self,
                points: &[glam::$V],
                normals: &[glam::$V],
                us: &[$F],
                out: &mut [Option<(LightId, $F)>],
            ) -> Result<(), Error> {
                use rayon::prelude::*;
                crate::error::same_lengths(points.len(), &[("normals", normals.len()), ("us", us.len()), ("out", out.len())])?;
                const TASK: usize = 1024;
                points
                    .par_chunks(TASK)
                    .zip(normals.par_chunks(TASK))
                    .zip(us.par_chunks(TASK))
                    .zip(out.par_chunks_mut(TASK))
                    .for_each(|(((p, n), u), o)| self.core.sample_lights_at(p, n, u, o));
                Ok(())
            }

            /// The culling `shade_points` does for `points`, alone: how
            /// many lights its tiles would be shaded with. For timing the
            /// culling's share in benches; not part of the stable API.
            #[doc(hidden)]
            pub fn culling_only(&self, points: &[glam::$V]) -> usize {
                self.core.cull_only(points)
            }

            /// Calls `visit` once for each light that reaches the tile
            /// `points` (its attenuation is at least the cutoff at one of
            /// them at least, more than 0 for a cutoff of 0), in push
            /// order, with its attenuation at every point of the tile: the
            /// loop of a renderer that traces a shadow ray per light. The
            /// tile is culled by its box, so pass points that lie near
            /// each other (a screen tile, a bucket); non-finite points get
            /// attenuation 0.
            pub fn visit_tile(&self, points: &[glam::$V], mut visit: impl FnMut($Reaching<'_>)) {
                self.core.visit(points, |id, light, color, attenuation| {
                    visit($Reaching {
                        id,
                        light,
                        color: glam::$V::from_array(color),
                        attenuation,
                    })
                });
            }
        }
    };
}

light_set! {
    /// The lights of a scene (`f32`, [`glam::Vec3`]), culled by where each
    /// one reaches, shaded tile by tile.
    ///
    /// ```
    /// use spotlight::{glam::Vec3, CylinderLight, LightSet, SpotLight};
    /// let mut set = LightSet::with_cutoff(1.0 / 1024.0)?;
    /// // A spot over the origin, a cylinder far away.
    /// set.push(SpotLight::new(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, 20.0, 30.0, 0.0)?, Vec3::ONE)?;
    /// set.push(CylinderLight::new(Vec3::new(50.0, 0.0, 10.0), Vec3::new(50.0, 0.0, 0.0), 1.0, 2.0, 0.0)?, Vec3::X)?;
    ///
    /// // Only the spot reaches a box round the origin.
    /// let ids: Vec<_> = set.lights_in_box(Vec3::splat(-1.0), Vec3::splat(1.0))?.collect();
    /// assert_eq!(ids.len(), 1);
    ///
    /// // The direct light on the floor.
    /// let points = [Vec3::ZERO, Vec3::new(50.0, 0.0, 0.0), Vec3::new(20.0, 0.0, 0.0)];
    /// let mut out = [Vec3::ZERO; 3];
    /// set.shade_points(&points, &[Vec3::Z; 3], &mut out)?;
    /// assert_eq!(out[0], Vec3::ONE); // on the spot's axis
    /// assert_eq!(out[1], Vec3::X); // under the cylinder
    /// assert_eq!(out[2], Vec3::ZERO); // lit by neither
    /// # Ok::<(), spotlight::Error>(())
    /// ```
    ///
    /// A renderer that traces a shadow ray per light takes the lights tile
    /// by tile instead, with their attenuations:
    ///
    /// ```
    /// use spotlight::{glam::Vec3, Attenuation, LightSet, PointLight, SpotLight};
    /// # let mut set = LightSet::new();
    /// # set.push(SpotLight::new(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, 20.0, 30.0, 0.0)?, Vec3::ONE)?;
    /// # set.push(PointLight::new(Vec3::new(3.0, 0.0, 4.0))?, Vec3::splat(0.5))?;
    /// # let occluded = |_from: Vec3, _towards: Vec3| false;
    /// let tile = [Vec3::ZERO, Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0)];
    /// let normals = [Vec3::Z; 3];
    /// let mut color = [Vec3::ZERO; 3];
    /// set.visit_tile(&tile, |reaching| {
    ///     for (i, &a) in reaching.attenuation.iter().enumerate() {
    ///         if a == 0.0 {
    ///             continue;
    ///         }
    ///         let l = reaching.light.light_direction(tile[i]);
    ///         let n_dot_l = normals[i].dot(l);
    ///         if n_dot_l > 0.0 && !occluded(tile[i], l) {
    ///             color[i] += reaching.color * (a * n_dot_l);
    ///         }
    ///     }
    /// });
    /// # let mut shaded = [Vec3::ZERO; 3];
    /// # set.shade_points(&tile, &normals, &mut shaded)?;
    /// # assert_eq!(color, shaded);
    /// # Ok::<(), spotlight::Error>(())
    /// ```
    ///
    /// For a path tracer or photon mapper, a set also picks a light in
    /// proportion to its power and colour, and each light samples its own
    /// emission:
    ///
    /// ```
    /// use spotlight::{glam::Vec3, Light, LightSet, PointLight, SpotLight};
    /// let mut set = LightSet::new();
    /// let spot = set.push(SpotLight::new(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, 20.0, 30.0, 0.0)?, Vec3::ONE)?;
    /// let point = set.push(PointLight::new(Vec3::new(3.0, 0.0, 4.0))?, Vec3::splat(0.5))?;
    /// let (id, p) = set.sample_light(0.3);
    /// assert_eq!(p, set.light_pdf(id));
    /// // Power times luminance: the point light's 4π · 0.5 against the spot's cone.
    /// let spot_weight = set.get(spot).unwrap().power();
    /// let point_weight = set.get(point).unwrap().power() * 0.5;
    /// assert!((set.light_pdf(point) - point_weight / (spot_weight + point_weight)).abs() < 1e-6);
    /// let ray = set.get(id).unwrap().sample_emission([0.5, 0.5]);
    /// let photon_power = set.color(id).unwrap() * (ray.weight / p);
    /// # let _ = photon_power;
    /// # Ok::<(), spotlight::Error>(())
    /// ```
    ///
    /// # Cost
    ///
    /// `push` works out the light's reach (a bisection for the cone's
    /// edge when there is a cutoff); the first query after a push builds
    /// the hierarchy, `O(N log N)`. [`memory_bytes`](Self::memory_bytes)
    /// says what the set holds. `LightSet` is `Send + Sync`, and its
    /// queries take `&self`.
    LightSet, Reaching, Light, f32, Vec3
}

light_set! {
    /// The lights of a scene in `f64` ([`glam::DVec3`]): the twin of
    /// [`LightSet`], with the same methods.
    ///
    /// ```
    /// use spotlight::{glam::DVec3, DLightSet, DPointLight};
    /// let mut set = DLightSet::with_cutoff(1.0 / 1024.0)?;
    /// // Fade power 2 at distance 1: below 1/1024 from about 45 away.
    /// set.push(DPointLight::builder(DVec3::ZERO).fade(1.0, 2.0).build()?, DVec3::ONE)?;
    /// assert_eq!(set.lights_in_box(DVec3::splat(40.0), DVec3::splat(41.0))?.count(), 0);
    /// assert_eq!(set.lights_in_box(DVec3::splat(10.0), DVec3::splat(11.0))?.count(), 1);
    /// # Ok::<(), spotlight::Error>(())
    /// ```
    DLightSet, DReaching, DLight, f64, DVec3
}
