//! A light's parameters, checked, in `f64`: what every model is built from.

use super::fade::FadeParams;
use super::vector::{finite3, unit_direction};
use crate::error::{finite, non_negative, Error};

/// The location of a `parallel` spot or point light's kernels' model: NaN,
/// which is outside the fast path's safe range in every lane, so that the
/// kernels send every point to the robust path, where the beam is
/// evaluated from the `f64` model (which keeps the true location). The
/// kernels then need no test of their own for `parallel`.
pub(crate) fn unreachable<F: crate::real::Real>(location: [F; 3], parallel: bool) -> [F; 3] {
    if parallel {
        [F::from_f64(f64::NAN); 3]
    } else {
        location
    }
}

/// A spot or cylinder light's parameters, checked, in `f64`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AxisParams {
    pub(crate) location: [f64; 3],
    /// Unit vector from the location towards `point_at`.
    pub(crate) axis: [f64; 3],
    pub(crate) radius: f64,
    pub(crate) falloff: f64,
    pub(crate) tightness: f64,
    pub(crate) fast: bool,
    pub(crate) fade: FadeParams,
    /// POV-Ray's `parallel` (spot lights; false unless set after `new`).
    pub(crate) parallel: bool,
}

impl AxisParams {
    /// Checks what every light with an axis needs: everything finite,
    /// tightness not negative, `point_at != location`.
    pub(crate) fn new(
        location: [f64; 3],
        point_at: [f64; 3],
        [radius, falloff, tightness]: [f64; 3],
        fast: bool,
        fade: FadeParams,
    ) -> Result<Self, Error> {
        let location = finite3(["location.x", "location.y", "location.z"], location)?;
        let point_at = finite3(["point_at.x", "point_at.y", "point_at.z"], point_at)?;
        let radius = finite("radius", radius)?;
        let falloff = finite("falloff", falloff)?;
        let tightness = non_negative("tightness", tightness)?;
        let axis = unit_direction(location, point_at).ok_or(Error::NoAxis { point: location })?;
        Ok(AxisParams {
            location,
            axis,
            radius,
            falloff,
            tightness,
            fast,
            fade,
            parallel: false,
        })
    }
}
