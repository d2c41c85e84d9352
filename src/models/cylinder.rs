//! The cylinder light's model: its profile in `ρ / falloff`, the range of
//! squared distances its fast path takes, and its fade.

use super::fade::FadeModel;
use super::params::AxisParams;
use super::profile::Profile;
use crate::error::Error;
use crate::real::KernelReal;

/// Everything the kernels need of a cylinder light, in `F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct CylinderModel<F> {
    pub(crate) location: [F; 3],
    /// Unit vector from the location towards `point_at`.
    pub(crate) axis: [F; 3],
    pub(crate) falloff: F,
    /// `falloff²`: lit points have `|d × a|² < falloff2`.
    pub(crate) falloff2: F,
    pub(crate) inv_falloff: F,
    /// The squared distances the fast path takes: `F`'s safe range, or an
    /// empty one (every point on the robust path) for a falloff so small or
    /// large that its square or reciprocal would leave `F`'s normal range.
    pub(crate) min_dist2: F,
    /// See [`min_dist2`](Self::min_dist2).
    pub(crate) max_dist2: F,
    pub(crate) profile: Profile<F>,
    pub(crate) fast: bool,
    pub(crate) fade: FadeModel<F>,
}

impl<F: KernelReal> CylinderModel<F> {
    /// A falloff of 0 or less is an error: POV-Ray lights nothing with
    /// one (every ρ >= falloff), and a light that is dark everywhere is
    /// more likely a mistake.
    pub(crate) fn check(p: &AxisParams) -> Result<(), Error> {
        if p.falloff <= 0.0 {
            Err(Error::NotPositive {
                parameter: "falloff",
                value: p.falloff,
            })
        } else {
            Ok(())
        }
    }

    pub(crate) fn new(p: &AxisParams) -> Self {
        // POV-Ray skips the band for radius <= 0. radius >= falloff gives
        // a hard edge at u = radius/falloff >= 1, so the cut at u < 1
        // decides alone: radius == falloff is a hard edge at the falloff.
        let u_full = (p.radius > 0.0).then(|| p.radius / p.falloff);
        let profile = Profile::new(u_full, 1.0, p.tightness);
        // |log2 falloff| <= (bias − 7)/2 (60 for f32, 508 for f64) keeps
        // falloff², its reciprocal and 1/falloff normal, with room for the
        // squares of points in the safe range.
        let limit = f64::from(F::EXPONENT_BIAS - 7) / 2.0;
        let in_range = libm::fabs(libm::log2(p.falloff)) <= limit;
        let (min_dist2, max_dist2) = if in_range {
            (F::MIN_SAFE_DIST2, F::MAX_SAFE_DIST2)
        } else {
            (f64::INFINITY, f64::NEG_INFINITY)
        };
        CylinderModel {
            location: p.location.map(F::from_f64),
            axis: p.axis.map(F::from_f64),
            falloff: F::from_f64(p.falloff),
            falloff2: F::from_f64(p.falloff * p.falloff),
            inv_falloff: F::from_f64(1.0 / p.falloff),
            min_dist2: F::from_f64(min_dist2),
            max_dist2: F::from_f64(max_dist2),
            profile,
            fast: p.fast,
            fade: FadeModel::new(&p.fade),
        }
    }

    /// The model the kernels get: the same (a cylinder light's `parallel`
    /// changes nothing).
    pub(crate) fn for_kernels(self) -> Self {
        self
    }

    /// [`beam`](Self::beam) from `location` along the unit `axis`, both in
    /// `f64`: the location rounded once to `F` and the robust path given
    /// the same, the axis rounded for the kernels (a lightlet of a
    /// parallel area light).
    pub(crate) fn beam_pair(
        location: [f64; 3],
        axis: [f64; 3],
        fade: (FadeModel<F>, FadeModel<f64>),
        fast: bool,
    ) -> (Self, CylinderModel<f64>) {
        let rounded = location.map(F::from_f64);
        (
            Self::beam(rounded, axis.map(F::from_f64), fade.0, fast),
            CylinderModel::beam(rounded.map(F::to_f64), axis, fade.1, fast),
        )
    }

    /// The beam of a `parallel` spot or point light: POV-Ray's light ray
    /// is `−axis` everywhere and its length the distance `k` along the
    /// axis, so a spot's cone factor is 1 wherever `k > 0`. That is a
    /// cylinder without a falloff: every `ρ` lit, the profile 1, the fade
    /// of `k`. A point light has no cut at all: it is this beam plus the
    /// one along `−axis` (`|k|` for the fade), and on the plane `k = 0`
    /// the fade at 0.
    pub(crate) fn beam(location: [F; 3], axis: [F; 3], fade: FadeModel<F>, fast: bool) -> Self {
        CylinderModel {
            location,
            axis,
            falloff: F::from_f64(f64::INFINITY),
            falloff2: F::from_f64(f64::INFINITY),
            inv_falloff: F::ZERO,
            min_dist2: F::from_f64(F::MIN_SAFE_DIST2),
            max_dist2: F::from_f64(F::MAX_SAFE_DIST2),
            profile: Profile::new(None, 1.0, 0.0),
            fast,
            fade,
        }
    }
}
