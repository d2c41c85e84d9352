//! Other renderers' spot lights, computed exactly, on the same engine.
//!
//! One type per renderer (and an `f64` twin, `D…`), built from that
//! renderer's own parameters in its own units, evaluating the full factor
//! that renderer multiplies its light's intensity by at a point: its cone
//! factor times its distance factor. Each keeps the renderer's deliberate
//! constants (floors, clamps, range windows), but is evaluated the way
//! this crate evaluates everything: from the versine `1 − cos θ`, with
//! every per-light constant computed in `f64`, so a narrow cone is not
//! lost to `f32` cosines. Where a renderer's own arithmetic fails (NaN at
//! equal edges, an undefined GLSL `smoothstep`), the type follows the
//! renderer's intent and says so; none returns NaN.
//!
//! | type | renderer | cone factor (`c = cos θ`) | distance factor |
//! |---|---|---|---|
//! | [`MitsubaSpot`] | Mitsuba 3 | linear in the angle | `1/d²` |
//! | [`CyclesSpot`] | Blender Cycles 4.x | smoothstep of `(c − cos(size/2)) / ((1 − cos(size/2))·blend)` | `1/d²` |
//! | [`LuxCoreSpot`] | LuxCoreRender 2.x | `δ⁴ / c`, `δ` linear in `c` | `1/d²` |
//! | [`PbrtSpot`] | pbrt-v4 | smoothstep in `c` | `1/d²` |
//! | [`Pbrt3Spot`] | pbrt-v3 | `δ⁴`, `δ` linear in `c` | `1/d²` |
//! | [`GltfSpot`] | glTF `KHR_lights_punctual` | `sat(c·s + o)²`, floor 0.001 | `1/d²` times a range window |
//! | [`ThreeSpot`] | three.js | smoothstep in `c` | `1/max(d^decay, 0.01)` times a window |
//! | [`FilamentSpot`] | Filament | `sat(c·s + o)²`, floor 1/1024, clamped angles | window `/ max(d², 1e-4)` |
//! | [`BevySpot`] | Bevy | `sat(c·s + o)²`, floor 1e-4 | window `/ max(d², 1e-4)` |
//! | [`UnrealSpot`] | Unreal Engine | `sat((c − cO)/(cI − cO))²`, clamped angles | window `/ (d² + 1)` |
//! | [`GodotSpot`] | Godot 4 | `1 − rim^k` | window `· max(d, 1e-4)^(−decay)` |
//!
//! Every type implements [`Attenuation`](crate::Attenuation): scalar and
//! batch calls, both [`Accuracy`] tiers, every [`Kernel`]. The cones run on
//! the spotlight's own kernel (the renderer's cone takes the place of
//! POV-Ray's profile, its distance factor the place of the fade), so they
//! are as fast as a POV-Ray spotlight.
//!
//! Cones here end by 90° from the axis (every renderer's factor is 0 from
//! its outer edge on, and the kernel cuts at 90°): a wider cone is an
//! [`Error::OutOfRange`].
#![forbid(unsafe_code)]

mod bevy;
mod cycles;
mod filament;
#[cfg(feature = "std")]
mod fit;
mod gltf;
mod godot;
mod luxcore;
mod mitsuba;
mod pbrt;
mod three;
mod unreal;

pub use bevy::{BevySpot, DBevySpot};
pub use cycles::{CyclesSpot, DCyclesSpot};
pub use filament::{DFilamentSpot, FilamentSpot};
pub use gltf::{DGltfSpot, GltfSpot};
pub use godot::{DGodotSpot, GodotSpot};
pub use luxcore::{DLuxCoreSpot, LuxCoreSpot};
pub use mitsuba::{DMitsubaSpot, MitsubaSpot};
pub use pbrt::{DPbrt3Spot, DPbrtSpot, Pbrt3Spot, PbrtSpot};
pub use three::{DThreeSpot, ThreeSpot};
pub use unreal::{DUnrealSpot, UnrealSpot};

use crate::error::{finite, Error};
use crate::models::peer::{ConeParams, DistanceParams, Shape};

#[allow(unused_imports)] // for the documentation's links
use crate::{Accuracy, Kernel};

/// A light fitted to another light's cone, with the fit's errors measured
/// on the returned light (not estimated).
///
/// The errors compare the two cone factors, each normalised to 1 on the
/// axis, over the whole sphere of directions: `max_error` is the largest
/// difference, `rms_error` the root-mean-square difference weighted by
/// solid angle. Distance factors are not part of the comparison (see
/// [`FadeMatch`] for POV-Ray's fade against an inverse square).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fitted<T> {
    /// The fitted light.
    pub light: T,
    /// The largest difference of the normalised cone factors.
    pub max_error: f64,
    /// The solid-angle-weighted root-mean-square difference.
    pub rms_error: f64,
}

/// POV-Ray's classic fade `2 / (1 + (d/D0)^n)` as an inverse power
/// `intensity · d^(−n)` (an inverse square for `n = 2`), the distance
/// factor of the other renderers (`decay` in three.js, `attenuation` in
/// Godot; the rest have `n = 2` only).
///
/// The two agree far from the light: their ratio is `1 / (1 + (D0/d)^n)`,
/// within 1% from `d = D0 · 99^(1/n)` on (`9.95·D0` for `n = 2`). Nearer,
/// the fade tends to 2 while the inverse power grows without bound.
///
/// ```
/// use spotlight::compat::FadeMatch;
/// let m = FadeMatch::new(3.0, 2.0).unwrap();
/// assert_eq!(m.intensity, 18.0); // 2 · D0²
/// assert_eq!(m.exponent, 2.0);
/// assert!((m.within_one_percent_beyond - 3.0 * 99f64.sqrt()).abs() < 1e-12);
/// let fade = |d: f64| 2.0 / (1.0 + (d / 3.0).powi(2));
/// let d = m.within_one_percent_beyond;
/// assert!((fade(d) / (m.intensity / (d * d)) - 0.99).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FadeMatch {
    /// The inverse power's intensity, `2 · D0^n`.
    pub intensity: f64,
    /// The exponent `n` (POV-Ray's `fade_power`).
    pub exponent: f64,
    /// The distance beyond which the two agree within 1%.
    pub within_one_percent_beyond: f64,
}

impl FadeMatch {
    /// The match for POV-Ray's `fade_distance` and `fade_power`; `None`
    /// unless both are finite and above 0 (no classic fade to match).
    pub fn new(fade_distance: f64, fade_power: f64) -> Option<Self> {
        let usable = |x: f64| x.is_finite() && x > 0.0;
        (usable(fade_distance) && usable(fade_power)).then(|| FadeMatch {
            intensity: 2.0 * libm::pow(fade_distance, fade_power),
            exponent: fade_power,
            within_one_percent_beyond: fade_distance * libm::pow(99.0, 1.0 / fade_power),
        })
    }
}

/// Where a fit searches: the box of a renderer's two free parameters and
/// where to start.
#[cfg(feature = "std")]
pub(crate) struct FitSpace {
    pub(crate) start: [f64; 2],
    pub(crate) lo: [f64; 2],
    pub(crate) hi: [f64; 2],
}

/// The range `from_pov` gives a renderer that needs one: far enough that
/// its window is 1 to the last bit at any distance a scene has.
#[cfg(feature = "std")]
pub(crate) const FAR: f64 = 1e15;

/// The usual fit space: the outer half angle in degrees and the inner one
/// as a fraction of it, starting from POV-Ray's falloff and radius.
#[cfg(feature = "std")]
pub(crate) fn angle_space(radius: f64, falloff: f64) -> FitSpace {
    let (radius, falloff) = (libm::fabs(radius), libm::fabs(falloff));
    let outer = radius.max(falloff).clamp(1e-3, 90.0);
    let inner = if radius >= falloff {
        1.0
    } else {
        radius / falloff
    };
    FitSpace {
        start: [outer, inner],
        lo: [1e-3, 0.0],
        hi: [90.0, 1.0],
    }
}

/// The cone factor (no distance factor) at angle θ from the axis, for
/// fitting: a light at the origin on the +z axis, at unit distance.
#[cfg(feature = "std")]
pub(crate) fn cone_of<M>(model: &M) -> impl Fn(f64) -> f64 + '_
where
    M: crate::batch::kernel::LightKernel<Real = f64, Exact = M>,
{
    move |theta: f64| {
        let (s, c) = (libm::sin(theta), libm::cos(theta));
        crate::batch::kernel::intensity_at(model, model, [s, 0.0, c])
    }
}

/// A renderer's light in the fitting frame, its cone alone.
#[cfg(feature = "std")]
pub(crate) fn canonical_peer(
    m: &crate::models::peer::PeerSpotModel<f64>,
) -> crate::models::peer::PeerSpotModel<f64> {
    crate::models::peer::PeerSpotModel {
        location: [0.0; 3],
        axis: [0.0, 0.0, 1.0],
        distance: crate::models::peer::DistanceModel::none(),
        fast: false,
        ..*m
    }
}

/// A POV-Ray spotlight in the fitting frame, its cone alone.
#[cfg(feature = "std")]
pub(crate) fn canonical_pov(
    m: &crate::models::spot::SpotModel<f64>,
) -> crate::models::spot::SpotModel<f64> {
    crate::models::spot::SpotModel {
        location: [0.0; 3],
        axis: [0.0, 0.0, 1.0],
        fade: crate::models::fade::FadeModel::none(),
        fast: false,
        ..*m
    }
}

/// The search's view of a target cone: its normalised values on a grid
/// dense where the cone is lit, so that a candidate costs a few thousand
/// evaluations; the reported errors are measured afterwards by
/// [`fit::errors`] on the light returned.
#[cfg(feature = "std")]
pub(crate) struct SearchGrid {
    thetas: std::vec::Vec<f64>,
    target: std::vec::Vec<f64>,
}

#[cfg(feature = "std")]
impl SearchGrid {
    /// 3000 angles up to twice the target's outer edge (at least 1°), 500
    /// more from there to 90°: every renderer's cone here is dark beyond.
    pub(crate) fn new(target: impl Fn(f64) -> f64, outer_degrees: f64) -> Self {
        let near = (2.0 * outer_degrees).clamp(1.0, 90.0).to_radians();
        let half_pi = core::f64::consts::FRAC_PI_2;
        let mut thetas: std::vec::Vec<f64> =
            (0..=3000).map(|i| near * f64::from(i) / 3000.0).collect();
        thetas.extend((1..=500).map(|i| near + (half_pi - near) * f64::from(i) / 500.0));
        let scale = axis_value(target(0.0));
        let target = thetas.iter().map(|&t| target(t) / scale).collect();
        SearchGrid { thetas, target }
    }

    /// The largest difference of `candidate` (normalised on the axis) from
    /// the target on the grid.
    pub(crate) fn max_error(&self, candidate: impl Fn(f64) -> f64) -> f64 {
        let scale = axis_value(candidate(0.0));
        self.thetas
            .iter()
            .zip(&self.target)
            .map(|(&t, &want)| libm::fabs(candidate(t) / scale - want))
            .fold(0.0, f64::max)
    }
}

/// The value a cone is normalised by: its value on the axis, or 1 where
/// that is 0.
#[cfg(feature = "std")]
fn axis_value(v: f64) -> f64 {
    if v > 0.0 && v.is_finite() {
        v
    } else {
        1.0
    }
}

/// The minimax search over a [`FitSpace`].
#[cfg(feature = "std")]
pub(crate) fn minimise(objective: impl Fn([f64; 2]) -> f64, space: FitSpace) -> [f64; 2] {
    fit::minimise(objective, space.start, space.lo, space.hi)
}

/// A renderer's cone in the fitting frame.
#[cfg(feature = "std")]
pub(crate) fn peer_cone(cone: &ConeParams) -> crate::models::peer::PeerSpotModel<f64> {
    let none = DistanceParams {
        inverse: crate::models::peer::Inverse::None,
        window: crate::models::peer::Window::None,
        range: f64::INFINITY,
    };
    crate::models::peer::PeerSpotModel::new([0.0; 3], [0.0, 0.0, 1.0], cone, &none, false)
}

/// POV-Ray's cone (no fade) in the fitting frame; `None` for parameters a
/// spotlight refuses.
#[cfg(feature = "std")]
pub(crate) fn pov_cone(
    [radius, falloff, tightness]: [f64; 3],
) -> Option<crate::models::spot::SpotModel<f64>> {
    use crate::models::fade::{FadeParams, FadeRule};
    use crate::models::params::AxisParams;
    let fade = FadeParams::new(0.0, 0.0, FadeRule::PovRay38).ok()?;
    let p = AxisParams::new(
        [0.0; 3],
        [0.0, 0.0, 1.0],
        [radius, falloff, tightness],
        false,
        fade,
    )
    .ok()?;
    Some(crate::models::spot::SpotModel::new(&p))
}

/// The best POV-Ray `[radius, falloff, tightness]` for a cone, and the
/// fit's max error.
#[cfg(feature = "std")]
pub(crate) fn fit_pov(target: &impl Fn(f64) -> f64, outer_degrees: f64) -> [f64; 3] {
    let grid = SearchGrid::new(target, outer_degrees);
    let objective = |x: [f64; 3]| match pov_cone(x) {
        Some(m) => grid.max_error(cone_of(&m)),
        None => f64::INFINITY,
    };
    let outer = outer_degrees.clamp(0.0, 90.0);
    fit::minimise(
        objective,
        [0.6 * outer, outer, 0.0],
        [0.0, 0.0, 0.0],
        [90.0, 90.0, 100.0],
    )
}

/// The errors of a fit, measured between two cones.
#[cfg(feature = "std")]
pub(crate) fn measured(a: impl Fn(f64) -> f64, b: impl Fn(f64) -> f64) -> (f64, f64) {
    let e = fit::errors(a, b);
    (e.max, e.rms)
}

/// The widest lit half angle of a peer's cone, degrees.
#[cfg(feature = "std")]
pub(crate) fn outer_degrees(m: &crate::models::peer::PeerSpotModel<f64>) -> f64 {
    // lit_sin2 carries a 1/1024 relative margin; 2 means 90°.
    let sin2 = (m.lit_sin2 / (1.0 + 1.0 / 1024.0)).min(1.0);
    libm::asin(libm::sqrt(sin2)).to_degrees()
}

/// What a renderer's parameters make of its light: a cone and a distance
/// factor, in `f64`.
pub(crate) type Peer = (ConeParams, DistanceParams);

/// The largest angle in radians a cone of `π/2` may be given as: `f32`'s
/// `FRAC_PI_2`, which rounds above π/2 (the versine is then a hair above
/// 1, and the kernel's cut at 90° decides there).
pub(crate) const HALF_PI: f64 = 1.570_796_370_506_286_6;

/// `f32`'s `PI`, for full angles of π (it rounds above π, as [`HALF_PI`]).
pub(crate) const PI: f64 = 3.141_592_741_012_573_2;

/// The versine `1 − cos θ = 2 sin²(θ/2)` of an angle in radians.
pub(crate) fn versine(radians: f64) -> f64 {
    let half = libm::sin(0.5 * radians);
    2.0 * half * half
}

/// `parameter` if it is finite and in `[lo, hi]`; `range` says so in the
/// error.
pub(crate) fn within(
    parameter: &'static str,
    value: f64,
    [lo, hi]: [f64; 2],
    range: &'static str,
) -> Result<f64, Error> {
    let value = finite(parameter, value)?;
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(Error::OutOfRange {
            parameter,
            value,
            range,
        })
    }
}

/// The cone of glTF, Filament, Bevy and Unreal: `sat(c·scale + offset)²`
/// with `scale = 1 / max(floor, cos inner − cos outer)` and
/// `offset = −cos outer · scale`, that is the square of the ramp from the
/// outer edge with `inv_width = scale` (angles in radians).
pub(crate) fn scale_offset_cone(inner: f64, outer: f64, floor: f64) -> ConeParams {
    let edge = versine(outer);
    // cos inner − cos outer, without cancellation.
    let width = edge - versine(inner);
    ConeParams::ramp(Shape::Square, edge, 1.0 / width.max(floor))
}

/// `parameter` if it is finite and above 0.
pub(crate) fn positive(parameter: &'static str, value: f64) -> Result<f64, Error> {
    let value = finite(parameter, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::NotPositive { parameter, value })
    }
}

/// The type of a parameter of kind `value` (a float) or `option` (an
/// optional float).
macro_rules! param_type {
    (value, $F:ty) => {
        $F
    };
    (option, $F:ty) => {
        Option<$F>
    };
}
pub(crate) use param_type;

/// A parameter widened to `f64`.
macro_rules! param_widen {
    (value, $x:expr) => {
        f64::from($x)
    };
    (option, $x:expr) => {
        $x.map(f64::from)
    };
}
pub(crate) use param_widen;

/// A renderer's spot light type and its `f64` twin: the struct, `new` from
/// the renderer's parameters (checked and mapped by `$model`, a function of
/// the parameters in `f64` returning a [`Peer`]), the getters, the tier and
/// kernel, and the evaluation methods with [`Attenuation`](crate::Attenuation).
macro_rules! peer_spot {
    (
        $(#[$meta:meta])*
        $Light:ident, $DLight:ident; from $model:path; fit $space:path, $fit:path;
        $params:tt
    ) => {
        crate::compat::peer_spot_type! {
            $(#[$meta])*
            $Light, f32, Vec3, SpotLight; $model; $space, $fit; $params
        }
        crate::compat::peer_spot_type! {
            #[doc = concat!("[`", stringify!($Light), "`] in `f64`, with [`glam::DVec3`] points: ",
                            "the same light, parameters and methods.")]
            $DLight, f64, DVec3, DSpotLight; $model; $space, $fit; $params
        }
    };
}
pub(crate) use peer_spot;

/// One of [`peer_spot!`]'s twins.
macro_rules! peer_spot_type {
    (
        $(#[$meta:meta])*
        $Light:ident, $F:ident, $V:ident, $Pov:ident; $model:path; $space:path, $fit:path;
        { $($param:ident: $kind:ident, $param_doc:literal;)* }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $Light {
            location: glam::$V,
            point_at: glam::$V,
            $($param: crate::compat::param_type!($kind, $F),)*
            accuracy: crate::Accuracy,
            kernel: crate::Kernel,
            model: crate::models::peer::PeerSpotModel<$F>,
            /// The same light in `f64`, for the robust path.
            exact: crate::models::peer::PeerSpotModel<f64>,
        }

        impl $Light {
            /// The light at `location` shining towards `point_at`, with the
            /// renderer's parameters (see the type's documentation), the
            /// [`Precise`](crate::Accuracy::Precise) tier and
            /// [`Kernel::best`](crate::Kernel::best).
            ///
            /// # Errors
            /// [`Error::NonFinite`](crate::Error::NonFinite) for a NaN or
            /// infinite parameter, [`Error::NoAxis`](crate::Error::NoAxis) if
            /// `point_at == location`, and the errors the type's
            /// documentation lists for its own parameters.
            pub fn new(
                location: glam::$V,
                point_at: glam::$V,
                $($param: crate::compat::param_type!($kind, $F),)*
            ) -> Result<Self, crate::Error> {
                use crate::models::vector::{finite3, unit_direction};
                let from = finite3(
                    ["location.x", "location.y", "location.z"],
                    location.to_array().map(f64::from),
                )?;
                let to = finite3(
                    ["point_at.x", "point_at.y", "point_at.z"],
                    point_at.to_array().map(f64::from),
                )?;
                let axis = unit_direction(from, to).ok_or(crate::Error::NoAxis { point: from })?;
                let (cone, distance) = $model($(crate::compat::param_widen!($kind, $param)),*)?;
                use crate::models::peer::PeerSpotModel;
                Ok($Light {
                    location,
                    point_at,
                    $($param,)*
                    accuracy: crate::Accuracy::Precise,
                    kernel: crate::Kernel::best(),
                    model: PeerSpotModel::new(from, axis, &cone, &distance, false),
                    exact: PeerSpotModel::new(from, axis, &cone, &distance, false),
                })
            }

            /// The same light in another accuracy tier.
            #[must_use]
            pub fn with_accuracy(mut self, accuracy: crate::Accuracy) -> Self {
                let fast = accuracy == crate::Accuracy::Fast;
                self.accuracy = accuracy;
                self.model.fast = fast;
                self.exact.fast = fast;
                self
            }

            /// The same light with its batch calls pinned to `kernel`.
            ///
            /// # Errors
            /// [`Error::UnsupportedKernel`](crate::Error::UnsupportedKernel)
            /// if this CPU can't run it.
            pub fn with_kernel(mut self, kernel: crate::Kernel) -> Result<Self, crate::Error> {
                if !kernel.is_supported() {
                    return Err(crate::Error::UnsupportedKernel { kernel });
                }
                self.kernel = kernel;
                Ok(self)
            }

            /// The accuracy tier.
            pub fn accuracy(&self) -> crate::Accuracy {
                self.accuracy
            }
            /// The kernel the batch calls run.
            pub fn kernel(&self) -> crate::Kernel {
                self.kernel
            }
            /// Where the light is.
            pub fn location(&self) -> glam::$V {
                self.location
            }
            /// The point the axis runs through.
            pub fn point_at(&self) -> glam::$V {
                self.point_at
            }
            /// The unit axis, from the location towards `point_at`
            /// (computed in `f64`, then rounded).
            pub fn axis(&self) -> glam::$V {
                glam::$V::from_array(self.model.axis)
            }
            $(
                #[doc = concat!("The `", stringify!($param), "`, as given: ", $param_doc, ".")]
                pub fn $param(&self) -> crate::compat::param_type!($kind, $F) {
                    self.$param
                }
            )*

            /// The unit vector from `point` towards the light's location,
            /// for shading, as [`SpotLight::light_direction`](crate::SpotLight::light_direction)
            /// computes it; the zero vector at the location and for
            /// non-finite points.
            pub fn light_direction(&self, point: glam::$V) -> glam::$V {
                let towards = crate::batch::kernel::Towards::Location {
                    location: self.model.location,
                    exact: self.exact.location,
                };
                glam::$V::from_array(crate::batch::kernel::direction(&towards, point.to_array()))
            }

            /// The light's model in `f64`.
            #[allow(dead_code)]
            pub(crate) fn exact_model(&self) -> &crate::models::peer::PeerSpotModel<f64> {
                &self.exact
            }
        }

        #[cfg(feature = "std")]
        impl $Light {
            #[doc = concat!("The [`", stringify!($Light), "`] whose cone is closest to `pov`'s, at the same location ")]
            /// and axis, in the same tier: a minimax fit of the renderer's
            /// two cone parameters (a coarse grid over their whole range,
            /// then Nelder–Mead searches on the largest error), with the
            /// errors measured on the returned light. The distance
            /// parameters are an inverse square without a range window
            /// where the renderer allows that, else with its range at
            /// `1e15` (decay 2 where the renderer has one); match POV-Ray's
            /// fade with [`FadeMatch`](crate::compat::FadeMatch). A
            /// `parallel` light's beam is not carried over (the renderers'
            /// spot lights have none): the fit is of its cone. Takes a
            /// fraction of a second.
            pub fn from_pov(pov: &crate::$Pov) -> crate::compat::Fitted<Self> {
                use crate::compat::{canonical_peer, canonical_pov, cone_of, measured, peer_cone};
                let target_model = canonical_pov(pov.exact_model());
                let target = cone_of(&target_model);
                let (radius, falloff) = (f64::from(pov.radius()), f64::from(pov.falloff()));
                let space = $space(radius, falloff);
                let grid = crate::compat::SearchGrid::new(&target, radius.abs().max(falloff.abs()).min(90.0));
                let objective = |x: [f64; 2]| {
                    let ($($param,)*) = $fit(x);
                    match $model($($param),*) {
                        Ok((cone, _)) => grid.max_error(cone_of(&peer_cone(&cone))),
                        Err(_) => f64::INFINITY,
                    }
                };
                let best = crate::compat::minimise(objective, space);
                let ($($param,)*) = $fit(best);
                let light = Self::new(pov.location(), pov.point_at(), $(crate::compat::param_narrow!($kind, $F, $param)),*)
                    .expect("the fit's box holds only valid parameters")
                    .with_accuracy(pov.accuracy());
                let own = canonical_peer(&light.exact);
                let (max_error, rms_error) = measured(cone_of(&own), &target);
                crate::compat::Fitted { light, max_error, rms_error }
            }

            #[doc = concat!("The POV-Ray [`", stringify!($Pov), "`](crate::", stringify!($Pov), ") whose cone is closest to this light's, at the same ")]
            /// location and axis, in the same tier: a minimax fit of
            /// `radius`, `falloff` and `tightness`, with the errors
            /// measured on the returned light. No fade (match a distance
            /// factor with [`FadeMatch`](crate::compat::FadeMatch)).
            pub fn to_pov(&self) -> crate::compat::Fitted<crate::$Pov> {
                use crate::compat::{canonical_peer, canonical_pov, cone_of, fit_pov, measured, outer_degrees};
                let own = canonical_peer(&self.exact);
                let target = cone_of(&own);
                let [radius, falloff, tightness] = fit_pov(&target, outer_degrees(&own));
                let light = crate::$Pov::builder(self.location, self.point_at)
                    .radius(radius as $F)
                    .falloff(falloff as $F)
                    .tightness(tightness as $F)
                    .accuracy(self.accuracy)
                    .build()
                    .expect("the fit's box holds only valid parameters");
                let fitted = canonical_pov(light.exact_model());
                let (max_error, rms_error) = measured(cone_of(&fitted), &target);
                crate::compat::Fitted { light, max_error, rms_error }
            }
        }

        crate::lights::attenuation::evaluation_methods!($Light, $F, $V);
    };
}
pub(crate) use peer_spot_type;

/// A parameter narrowed from `f64` to the light's float type (for the
/// fits, which need `std`).
#[cfg(feature = "std")]
macro_rules! param_narrow {
    (value, $F:ty, $x:expr) => {
        $x as $F
    };
    (option, $F:ty, $x:expr) => {
        $x.map(|v| v as $F)
    };
}
#[cfg(feature = "std")]
pub(crate) use param_narrow;

#[cfg(test)]
mod tests {
    #[test]
    fn the_f32_constants_are_f32s_rounding_of_the_angles() {
        assert_eq!(super::HALF_PI, f64::from(core::f32::consts::FRAC_PI_2));
        assert_eq!(super::PI, f64::from(core::f32::consts::PI));
    }
}
