//! The spotlight's model: the versine profile of its radius and falloff
//! cones, the early-out cone of its batch kernel, and its fade.

use super::fade::FadeModel;
use super::params::AxisParams;
use super::profile::Profile;
use crate::curves::angle::{cos_and_versine_deg, sin_squared_deg};
use crate::error::Error;
use crate::real::KernelReal;

/// Widening of the chunk early-out cone, relative: far larger than the
/// few-ulp rounding of the test, so a skipped chunk is truly dark.
const EARLY_OUT_MARGIN: f64 = 1.0 / 1024.0;

/// How many epsilons of the float type the cosine-form first look at a
/// chunk leaves in hand (see `SpotModel::lit_cos2`): the rounding of `k²`,
/// `|d|²` and `|d × a|²` takes a few each.
const COS_TEST_MARGIN: f64 = 64.0;

/// Everything the kernels need of a spotlight, in `F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SpotModel<F> {
    pub(crate) location: [F; 3],
    /// Unit vector from the location towards `point_at`.
    pub(crate) axis: [F; 3],
    /// A point can only be lit if `|d × a|² < lit_sin2 · |d|²`: sin² of the
    /// widest lit angle, widened by [`EARLY_OUT_MARGIN`]; 2 (always true)
    /// when the light reaches 90°.
    pub(crate) lit_sin2: F,
    /// A chunk can be skipped at once where every lane has
    /// `k² < lit_cos2 · |d|²` (or `k <= 0`): `1 − lit_sin2`, lowered by
    /// [`COS_TEST_MARGIN`] units of the float type's epsilon. `k²/|d|²`
    /// and `|d × a|²/|d|²` each carry a few epsilons of absolute error,
    /// so every lane the exact `lit_sin2` test can light passes this one.
    pub(crate) lit_cos2: F,
    pub(crate) profile: Profile<F>,
    pub(crate) fast: bool,
    pub(crate) fade: FadeModel<F>,
    /// A `parallel` light, whose robust path evaluates its beam (see
    /// [`CylinderModel::beam`](super::cylinder::CylinderModel::beam)).
    /// Its kernels' model (not the `f64` one) has a NaN location, which
    /// sends every point there
    /// (see [`unreachable`](super::params::unreachable)).
    pub(crate) parallel: bool,
}

impl<F: KernelReal> SpotModel<F> {
    /// Spotlights take any finite angles (POV-Ray renders negative ones
    /// like their absolute values, and has no other limits).
    pub(crate) fn check(_: &AxisParams) -> Result<(), Error> {
        Ok(())
    }

    pub(crate) fn new(p: &AxisParams) -> Self {
        let (cos_radius, versine_radius) = cos_and_versine_deg(p.radius);
        let (_, versine_falloff) = cos_and_versine_deg(p.falloff);
        // POV-Ray skips the band when the radius cone reaches 90° or more.
        let u_full = (cos_radius > 0.0).then_some(versine_radius);
        let profile = Profile::new(u_full, versine_falloff, p.tightness);
        let lit_angle = match u_full {
            None => None,
            Some(_) if versine_falloff <= versine_radius => Some(p.radius),
            Some(_) if versine_falloff < 1.0 => Some(p.falloff),
            Some(_) => None,
        };
        let (lit_sin2, lit_cos2) = early_out::<F>(lit_angle.map(sin_squared_deg));
        SpotModel {
            location: p.location.map(F::from_f64),
            axis: p.axis.map(F::from_f64),
            lit_sin2,
            lit_cos2,
            profile,
            fast: p.fast,
            fade: FadeModel::new(&p.fade),
            parallel: p.parallel,
        }
    }
}

impl<F: KernelReal> SpotModel<F> {
    /// The model the kernels get (see [`unreachable`](super::params::unreachable)).
    pub(crate) fn for_kernels(mut self) -> Self {
        self.location = super::params::unreachable(self.location, self.parallel);
        self
    }
}

/// The early-out constants `(lit_sin2, lit_cos2)` of a cone whose widest
/// lit angle has `sin²` of `lit_sin2` (`None`: the light reaches 90°).
pub(crate) fn early_out<F: KernelReal>(lit_sin2: Option<f64>) -> (F, F) {
    let lit_sin2 = match lit_sin2 {
        Some(sin2) => sin2 * (1.0 + EARLY_OUT_MARGIN),
        None => 2.0,
    };
    let epsilon = libm::ldexp(1.0, -(F::MANTISSA_BITS as i32));
    let lit_cos2 = (1.0 - lit_sin2) - COS_TEST_MARGIN * epsilon;
    (F::from_f64(lit_sin2), F::from_f64(lit_cos2))
}
