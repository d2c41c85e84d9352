//! The point light's model: its location and its fade, and for a
//! `parallel` light its axis.

use super::fade::{FadeModel, FadeParams};
use crate::real::KernelReal;

/// Everything the kernels need of a point light, in `F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PointModel<F> {
    pub(crate) location: [F; 3],
    /// The unit vector from the location towards `point_at`, for a
    /// `parallel` light (zero otherwise).
    pub(crate) axis: [F; 3],
    pub(crate) fast: bool,
    pub(crate) fade: FadeModel<F>,
    /// A `parallel` light, whose robust path evaluates its beam (see
    /// [`CylinderModel::beam`](super::cylinder::CylinderModel::beam)).
    /// Its kernels' model (not the `f64` one) has a NaN location, which
    /// sends every point there (see [`unreachable`](super::params::unreachable)).
    pub(crate) parallel: bool,
}

impl<F: KernelReal> PointModel<F> {
    /// `axis` is the unit axis of a parallel light, `None` otherwise.
    pub(crate) fn new(
        location: [f64; 3],
        axis: Option<[f64; 3]>,
        fast: bool,
        fade: &FadeParams,
    ) -> Self {
        let parallel = axis.is_some();
        PointModel {
            location: location.map(F::from_f64),
            axis: axis.unwrap_or([0.0; 3]).map(F::from_f64),
            fast,
            fade: FadeModel::new(fade),
            parallel,
        }
    }

    /// The model the kernels get (see
    /// [`unreachable`](super::params::unreachable)).
    pub(crate) fn for_kernels(mut self) -> Self {
        self.location = super::params::unreachable(self.location, self.parallel);
        self
    }
}
