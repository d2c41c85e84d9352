//! [`Attenuation`]: the one trait every light implements, and the plumbing
//! the lights share (the builder options every light has, the evaluation
//! methods, the trait implementation), written once as macros that each
//! light's own macro calls.

use crate::accuracy::Accuracy;
use crate::batch::Kernel;
use crate::error::Error;
use crate::models::fade::{FadeParams, FadeRule};
use crate::real::Real;

/// What every light computes: the attenuation (a multiplier of the light's
/// colour) at surface points, one at a time or in batches, and the
/// direction towards the light used for shading.
///
/// Implemented by [`SpotLight`](crate::SpotLight),
/// [`CylinderLight`](crate::CylinderLight) and
/// [`PointLight`](crate::PointLight) (`f32`, [`glam::Vec3`]) and their `f64`
/// twins (`D…`, [`glam::DVec3`]), each with the same methods as inherent
/// methods. The trait is object safe, so a renderer can keep a mixed list:
///
/// ```
/// use spotlight::{glam::Vec3, Attenuation, CylinderLight, PointLight, SpotLight};
/// let lights: Vec<Box<dyn Attenuation<Real = f32, Point = Vec3>>> = vec![
///     Box::new(SpotLight::new(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 30.0, 45.0, 0.0)?),
///     Box::new(CylinderLight::new(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 0.75, 1.0, 0.0)?),
///     Box::new(PointLight::builder(Vec3::new(3.0, 0.0, 4.0)).fade(5.0, 2.0).build()?),
/// ];
/// let (point, normal) = (Vec3::ZERO, Vec3::Z);
/// let lit: f32 = lights
///     .iter()
///     .map(|l| l.intensity(point) * normal.dot(l.light_direction(point)).max(0.0))
///     .sum();
/// // Spot and cylinder on the axis: 1 · N·L each; the point light is 5
/// // units away, at its fade distance (factor 1), with N·L = 0.8.
/// assert!((lit - 2.8).abs() < 1e-6);
/// # Ok::<(), spotlight::Error>(())
/// ```
pub trait Attenuation {
    /// `f32` or `f64`.
    type Real: Real;
    /// The point type: [`glam::Vec3`] or [`glam::DVec3`].
    type Point: Copy;

    /// The attenuation at a surface point. Never NaN or infinite; exactly 0
    /// at the light's location and for non-finite points. The light types'
    /// documentation gives its range.
    fn intensity(&self, point: Self::Point) -> Self::Real;

    /// The unit vector from `point` towards the light, as used for shading
    /// (`N·L`): towards the location for spot and point lights (the zero
    /// vector at the location itself and for non-finite points), and the
    /// reversed axis everywhere for a cylinder light, whose light is
    /// parallel.
    fn light_direction(&self, point: Self::Point) -> Self::Point;

    /// [`intensity`](Self::intensity) for points given as
    /// structure-of-arrays, written to `out`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the four slices differ in length; `out`
    /// is then untouched.
    fn intensity_batch(
        &self,
        xs: &[Self::Real],
        ys: &[Self::Real],
        zs: &[Self::Real],
        out: &mut [Self::Real],
    ) -> Result<(), Error>;

    /// [`intensity`](Self::intensity) for each point, written to `out`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the slices differ in length; `out` is
    /// then untouched.
    fn intensity_points(&self, points: &[Self::Point], out: &mut [Self::Real])
        -> Result<(), Error>;
}

/// What every light's builder holds besides the light's own shape: the
/// tier, the kernel and the fade.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Options<F> {
    pub(crate) accuracy: Accuracy,
    pub(crate) kernel: Option<Kernel>,
    pub(crate) fade_distance: F,
    pub(crate) fade_power: F,
    pub(crate) fade_rule: FadeRule,
    /// POV-Ray's `parallel` (spot and point lights; a cylinder light is
    /// parallel whatever this says).
    pub(crate) parallel: bool,
}

impl<F: Real> Options<F> {
    /// The defaults: [`Accuracy::Precise`], [`Kernel::best`], no fade
    /// (POV-Ray's `fade_distance 0 fade_power 0`), the 3.8 rule.
    pub(crate) fn new() -> Self {
        Options {
            accuracy: Accuracy::Precise,
            kernel: None,
            fade_distance: F::ZERO,
            fade_power: F::ZERO,
            fade_rule: FadeRule::PovRay38,
            parallel: false,
        }
    }

    /// The kernel asked for if this CPU runs it, else [`Kernel::best`].
    pub(crate) fn kernel(&self) -> Result<Kernel, Error> {
        match self.kernel {
            Some(kernel) if !kernel.is_supported() => Err(Error::UnsupportedKernel { kernel }),
            Some(kernel) => Ok(kernel),
            None => Ok(Kernel::best()),
        }
    }

    /// The fade, checked.
    pub(crate) fn fade(&self) -> Result<FadeParams, Error> {
        FadeParams::new(
            self.fade_distance.to_f64(),
            self.fade_power.to_f64(),
            self.fade_rule,
        )
    }

    pub(crate) fn fast(&self) -> bool {
        self.accuracy == Accuracy::Fast
    }
}

/// Runs `batch` over `points` converted to structure-of-arrays in blocks on
/// the stack (no allocation). The lengths must match.
pub(crate) fn points_as_soa<F: Real, P>(
    points: &[P],
    out: &mut [F],
    xyz: impl Fn(&P) -> [F; 3],
    mut batch: impl FnMut(&[F], &[F], &[F], &mut [F]) -> Result<(), Error>,
) -> Result<(), Error> {
    const BLOCK: usize = 256;
    let mut soa = [[F::ZERO; BLOCK]; 3];
    for (pts, o) in points.chunks(BLOCK).zip(out.chunks_mut(BLOCK)) {
        for (i, p) in pts.iter().enumerate() {
            [soa[0][i], soa[1][i], soa[2][i]] = xyz(p);
        }
        let n = pts.len();
        let [xs, ys, zs] = &soa;
        batch(&xs[..n], &ys[..n], &zs[..n], o)?;
    }
    Ok(())
}

/// The builder methods every light has: `accuracy`, `kernel`, `fade`,
/// `fade_rule`. Expands inside the builder's `impl`; the builder has an
/// `options: Options<$F>` field.
macro_rules! option_setters {
    ($F:ty) => {
        /// The accuracy tier; [`Accuracy::Precise`] by default.
        pub fn accuracy(mut self, accuracy: Accuracy) -> Self {
            self.options.accuracy = accuracy;
            self
        }
        /// Pins the batch calls to `kernel` instead of [`Kernel::best`];
        /// `build` fails with [`Error::UnsupportedKernel`] if this CPU
        /// can't run it.
        pub fn kernel(mut self, kernel: Kernel) -> Self {
            self.options.kernel = Some(kernel);
            self
        }
        /// POV-Ray's `fade_distance` and `fade_power`: the attenuation is
        /// multiplied by `2 / (1 + (D / distance)^power)`, which is 2 at the
        /// light and exactly 1 at `D == distance`; under the default
        /// [`FadeRule::PovRay38`], `distance` 0 gives `D^(−power)` instead.
        /// `power` 0 (the default) means no fade. `D` is the distance to
        /// the location, or along the axis for a cylinder light.
        ///
        /// `build` fails with [`Error::NonFinite`] or [`Error::Negative`]
        /// for a NaN, infinite or negative parameter.
        pub fn fade(mut self, distance: $F, power: $F) -> Self {
            self.options.fade_distance = distance;
            self.options.fade_power = power;
            self
        }
        /// Which POV-Ray version's fade to follow; [`FadeRule::PovRay38`]
        /// by default.
        pub fn fade_rule(mut self, rule: FadeRule) -> Self {
            self.options.fade_rule = rule;
            self
        }
        /// POV-Ray's `parallel` modifier; off by default. POV-Ray's light
        /// ray is then `−axis` everywhere (the axis from the location
        /// towards `point_at`) and its length the distance `k = (X − L)·axis`
        /// along it: a spotlight loses its cone (attenuation 1 wherever
        /// `k > 0`, 0 behind its plane) and a point light lights every
        /// point, each times the fade of `|k|` (`docs/area-lights.md`). A
        /// cylinder light is always parallel: for it this changes nothing,
        /// as in POV-Ray.
        pub fn parallel(mut self, parallel: bool) -> Self {
            self.options.parallel = parallel;
            self
        }
    };
}
pub(crate) use option_setters;

/// A light's models moved to `location`: rounded once to the light's
/// type, and the robust path given the same location as the kernels.
macro_rules! moved_models {
    ($light:expr, $location:expr) => {{
        use crate::real::Real;
        let rounded = $location.map(Real::from_f64);
        let (mut model, mut exact) = ($light.model, $light.exact);
        model.location = rounded;
        exact.location = rounded.map(Real::to_f64);
        (model, exact)
    }};
}
pub(crate) use moved_models;

/// The methods every light has besides its shape's getters: the option
/// getters and the evaluation methods, and the [`Attenuation`]
/// implementation forwarding to them. The light has fields `given` (its
/// builder, whose `options` field holds the shared options), `kernel`,
/// `model` and `exact`, and an inherent `light_direction`.
macro_rules! light_methods {
    ($Light:ident, $F:ident, $V:ident) => {
        impl $Light {
            /// The accuracy tier.
            pub fn accuracy(&self) -> Accuracy {
                self.given.options.accuracy
            }
            /// The kernel the batch calls run.
            pub fn kernel(&self) -> Kernel {
                self.kernel
            }
            /// POV-Ray's `fade_distance`, as given (0 without fade).
            pub fn fade_distance(&self) -> $F {
                self.given.options.fade_distance
            }
            /// POV-Ray's `fade_power`, as given (0 without fade).
            pub fn fade_power(&self) -> $F {
                self.given.options.fade_power
            }
            /// Which POV-Ray version's fade the light follows.
            pub fn fade_rule(&self) -> FadeRule {
                self.given.options.fade_rule
            }
        }

        impl $Light {
            /// [`intensity_batch`](Self::intensity_batch) without the
            /// length checks: the slices must have the same length.
            #[cfg(feature = "std")]
            pub(crate) fn attenuate(&self, xs: &[$F], ys: &[$F], zs: &[$F], out: &mut [$F]) {
                crate::batch::kernel::intensity_soa(
                    self.kernel,
                    &self.model,
                    &self.exact,
                    xs,
                    ys,
                    zs,
                    out,
                );
            }

            /// Adds this light's direct light, `color · a · max(0, N·L)`,
            /// to `acc` (see [`Accumulate`](crate::batch::kernel::Accumulate)).
            #[cfg(feature = "std")]
            pub(crate) fn accumulate(
                &self,
                color: [$F; 3],
                a: &[$F],
                points: [&[$F]; 3],
                normals: [&[$F]; 3],
                acc: [&mut [$F]; 3],
            ) {
                <$F as crate::batch::BatchReal>::run_on(
                    self.kernel,
                    crate::batch::kernel::Accumulate {
                        towards: self.towards(),
                        color,
                        a,
                        points,
                        normals,
                        acc,
                    },
                );
            }
        }

        impl $Light {
            /// The same light moved to `location`, its axis, profile and
            /// fade kept: a lightlet of an [`AreaLight`](crate::AreaLight).
            pub(crate) fn moved_to(&self, location: [f64; 3]) -> Self {
                let mut light = *self;
                (light.model, light.exact) =
                    crate::lights::attenuation::moved_models!(self, location);
                light.given.location = glam::$V::from_array(light.model.location);
                light
            }

            /// The attenuation at `point`, and the unit vector from it
            /// towards the light, of this light moved to `location` (see
            /// [`moved_to`](Self::moved_to)), without a copy of the light.
            pub(crate) fn moved_at(&self, location: [f64; 3], point: glam::$V) -> ($F, glam::$V) {
                let (model, exact) = crate::lights::attenuation::moved_models!(self, location);
                let p = point.to_array();
                let a = crate::batch::kernel::intensity_at(&model, &exact, p);
                let towards = crate::batch::kernel::Towards::Location {
                    location: model.location,
                    exact: exact.location,
                };
                (
                    a,
                    glam::$V::from_array(crate::batch::kernel::direction(&towards, p)),
                )
            }

            /// The kernels' models of the light's beam (as if `parallel`)
            /// from `location` along the unit `axis`: a lightlet of a
            /// parallel area light.
            pub(crate) fn beam_with(
                &self,
                location: [f64; 3],
                axis: [f64; 3],
            ) -> (
                crate::models::cylinder::CylinderModel<$F>,
                crate::models::cylinder::CylinderModel<f64>,
            ) {
                crate::models::cylinder::CylinderModel::beam_pair(
                    location,
                    axis,
                    (self.model.fade, self.exact.fade),
                    self.model.fast,
                )
            }

            /// The attenuation alone of [`moved_at`](Self::moved_at).
            pub(crate) fn moved_intensity(&self, location: [f64; 3], point: glam::$V) -> $F {
                let (model, exact) = crate::lights::attenuation::moved_models!(self, location);
                crate::batch::kernel::intensity_at(&model, &exact, point.to_array())
            }
        }

        crate::lights::attenuation::evaluation_methods!($Light, $F, $V);
    };
}
pub(crate) use light_methods;

/// The evaluation methods of a light type and its [`Attenuation`]
/// implementation: `intensity`, `intensity_batch`, `par_intensity_batch`,
/// `intensity_points`. The light has fields `kernel`, `model` and `exact`,
/// and an inherent `light_direction`.
macro_rules! evaluation_methods {
    ($Light:ident, $F:ident, $V:ident) => {
        impl $Light {
            /// The attenuation at a surface point: a multiplier of the
            /// light's colour, in the range the type's documentation gives
            /// (`[0, 1]` without fade). Exactly 0 at the light's location
            /// and for non-finite points; never NaN or infinite.
            #[inline]
            pub fn intensity(&self, point: glam::$V) -> $F {
                // A parallel light's model sends every point to its robust
                // path, which evaluates the beam (in f64, as its batch
                // does): no branch here.
                crate::batch::kernel::intensity_at(&self.model, &self.exact, point.to_array())
            }

            /// [`intensity`](Self::intensity) for points given as
            /// structure-of-arrays, written to `out`.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] if the four slices differ in
            /// length; `out` is then untouched.
            pub fn intensity_batch(
                &self,
                xs: &[$F],
                ys: &[$F],
                zs: &[$F],
                out: &mut [$F],
            ) -> Result<(), Error> {
                crate::error::batch_lengths(xs, ys, zs, out)?;
                crate::batch::kernel::intensity_soa(
                    self.kernel,
                    &self.model,
                    &self.exact,
                    xs,
                    ys,
                    zs,
                    out,
                );
                Ok(())
            }

            /// [`intensity_batch`](Self::intensity_batch) spread over every
            /// core (feature `rayon`), in blocks of a few thousand points:
            /// the same values, bit for bit.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] if the four slices differ in
            /// length; `out` is then untouched.
            #[cfg(feature = "rayon")]
            pub fn par_intensity_batch(
                &self,
                xs: &[$F],
                ys: &[$F],
                zs: &[$F],
                out: &mut [$F],
            ) -> Result<(), Error> {
                crate::error::batch_lengths(xs, ys, zs, out)?;
                crate::parallel::batch(xs, ys, zs, out, |x, y, z, o| {
                    crate::batch::kernel::intensity_soa(
                        self.kernel,
                        &self.model,
                        &self.exact,
                        x,
                        y,
                        z,
                        o,
                    )
                });
                Ok(())
            }

            /// [`intensity`](Self::intensity) for each point, written to
            /// `out`. Converts to structure-of-arrays in small blocks on
            /// the stack (no allocation); prefer
            /// [`intensity_batch`](Self::intensity_batch) if the points are
            /// already stored that way.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] if the slices differ in length;
            /// `out` is then untouched.
            pub fn intensity_points(
                &self,
                points: &[glam::$V],
                out: &mut [$F],
            ) -> Result<(), Error> {
                crate::error::same_lengths(points.len(), &[("out", out.len())])?;
                crate::lights::attenuation::points_as_soa(
                    points,
                    out,
                    |p| p.to_array(),
                    |xs, ys, zs, o| self.intensity_batch(xs, ys, zs, o),
                )
            }
        }

        impl crate::lights::attenuation::Attenuation for $Light {
            type Real = $F;
            type Point = glam::$V;
            #[inline]
            fn intensity(&self, point: glam::$V) -> $F {
                $Light::intensity(self, point)
            }
            #[inline]
            fn light_direction(&self, point: glam::$V) -> glam::$V {
                $Light::light_direction(self, point)
            }
            fn intensity_batch(
                &self,
                xs: &[$F],
                ys: &[$F],
                zs: &[$F],
                out: &mut [$F],
            ) -> Result<(), Error> {
                $Light::intensity_batch(self, xs, ys, zs, out)
            }
            fn intensity_points(&self, points: &[glam::$V], out: &mut [$F]) -> Result<(), Error> {
                $Light::intensity_points(self, points, out)
            }
        }
    };
}
pub(crate) use evaluation_methods;

/// A light with an axis (spot or cylinder) and its builder for one float
/// width: the struct, the builder with `radius`, `falloff`, `tightness` and
/// the shared options, `new`, `builder`, the getters, and
/// [`light_methods!`]. The caller adds `light_direction` (and anything
/// else the light has) in its own `impl`.
///
/// The parameters are checked by [`AxisParams::new`], then by the light's
/// own `check(&AxisParams) -> Result<(), Error>`; `$Model::new(&params)`
/// builds the kernels' model in any float type.
macro_rules! axis_light {
    (
        $(#[$meta:meta])*
        $Light:ident, $Builder:ident, $F:ident, $V:ident;
        $Model:ident, check $check:path, emission $Emission:ident;
        defaults $defaults_doc:literal;
        $($param:ident = $default:expr, $param_doc:literal;)*
        $(#[$new_doc:meta])*
        new
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $Light {
            /// The parameters as given.
            given: $Builder,
            kernel: Kernel,
            model: $Model<$F>,
            /// The same light in `f64`, for the robust path.
            exact: $Model<f64>,
            /// Its power and emission sampler, in `f64`.
            emission: crate::emission::$Emission,
        }

        #[doc = concat!("Builds a [`", stringify!($Light), "`]; unset parameters take POV-Ray's defaults ",
                        "(", $defaults_doc, ", no fade), the [`Precise`](Accuracy::Precise) tier and [`Kernel::best`].")]
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[must_use]
        pub struct $Builder {
            location: glam::$V,
            point_at: glam::$V,
            $($param: $F,)*
            options: Options<$F>,
        }

        impl $Builder {
            $(
                #[doc = concat!("Sets the ", stringify!($param), ": ", $param_doc, ".")]
                pub fn $param(mut self, $param: $F) -> Self {
                    self.$param = $param;
                    self
                }
            )*
            crate::lights::attenuation::option_setters!($F);
            /// Checks the parameters and computes everything that depends
            /// only on the light.
            ///
            /// # Errors
            /// [`Error::UnsupportedKernel`] for a kernel this CPU lacks,
            /// [`Error::NonFinite`] for a NaN or infinite parameter,
            /// [`Error::Negative`] for a negative tightness, fade distance
            /// or fade power, [`Error::NotPositive`] for a cylinder
            /// falloff that is not above 0, [`Error::NoAxis`] if
            /// `point_at == location`.
            pub fn build(self) -> Result<$Light, Error> {
                let kernel = self.options.kernel()?;
                let mut params = crate::models::params::AxisParams::new(
                    self.location.to_array().map(f64::from),
                    self.point_at.to_array().map(f64::from),
                    [f64::from(self.radius), f64::from(self.falloff), f64::from(self.tightness)],
                    self.options.fast(),
                    self.options.fade()?,
                )?;
                params.parallel = self.options.parallel;
                $check(&params)?;
                Ok($Light {
                    given: self,
                    kernel,
                    model: $Model::new(&params).for_kernels(),
                    exact: $Model::new(&params),
                    emission: crate::emission::$Emission::new(params.radius, params.falloff, params.tightness),
                })
            }
        }

        impl $Light {
            $(#[$new_doc])*
            /// Same as the [`builder`](Self::builder) with all three set.
            ///
            /// # Errors
            #[doc = concat!("As [`build`](", stringify!($Builder), "::build).")]
            pub fn new(location: glam::$V, point_at: glam::$V, radius: $F, falloff: $F, tightness: $F) -> Result<Self, Error> {
                Self::builder(location, point_at).radius(radius).falloff(falloff).tightness(tightness).build()
            }

            /// A builder with POV-Ray's defaults.
            pub fn builder(location: glam::$V, point_at: glam::$V) -> $Builder {
                $Builder {
                    location,
                    point_at,
                    $($param: $default as $F,)*
                    options: Options::new(),
                }
            }

            /// Where the light is.
            pub fn location(&self) -> glam::$V {
                self.given.location
            }
            /// The point the axis runs through.
            pub fn point_at(&self) -> glam::$V {
                self.given.point_at
            }
            /// The unit axis, from the location towards `point_at`
            /// (computed in `f64`, then rounded).
            pub fn axis(&self) -> glam::$V {
                glam::$V::from_array(self.model.axis)
            }
            /// The light's model in `f64`, as the robust path has it.
            pub(crate) fn exact_model(&self) -> &$Model<f64> {
                &self.exact
            }
            /// The light's model in its own float type, as the kernels have it.
            #[allow(dead_code)] // used by the f32 types only
            pub(crate) fn model(&self) -> &$Model<$F> {
                &self.model
            }
            /// Its emission, in `f64`.
            pub(crate) fn emission(&self) -> &crate::emission::$Emission {
                &self.emission
            }
            $(
                #[doc = concat!("The ", stringify!($param), ", as given: ", $param_doc, ".")]
                pub fn $param(&self) -> $F {
                    self.given.$param
                }
            )*
        }

        crate::lights::attenuation::light_methods!($Light, $F, $V);
    };
}
pub(crate) use axis_light;
