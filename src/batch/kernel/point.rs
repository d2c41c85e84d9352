//! Point lights: per chunk of points, the squared distance (for the safe
//! range), and with a fade the distance itself and the fade factor.

use super::fade::FadeLanes;
use super::{by_tier, light_kernel, WithProfile, BAND_NONE, POWER_NONE};
use crate::batch::lanes::Lanes;
use crate::models::point::PointModel;
use crate::models::vector::scaled_offset;
use crate::real::{KernelReal, Real};

/// A point light's constants, broadcast to every lane once per call.
#[derive(Clone, Copy)]
struct PointLanes<V> {
    location: [V; 3],
    min_dist2: V,
    max_dist2: V,
    fade: FadeLanes<V>,
}

impl<V: Lanes> PointLanes<V> {
    #[inline(always)]
    fn new(m: &PointModel<V::Real>) -> Self {
        PointLanes {
            location: m.location.map(V::splat),
            min_dist2: V::splat(V::Real::from_f64(V::Real::MIN_SAFE_DIST2)),
            max_dist2: V::splat(V::Real::from_f64(V::Real::MAX_SAFE_DIST2)),
            fade: FadeLanes::new(&m.fade),
        }
    }
}

/// Attenuation for offsets `d` from the light (the true offsets are
/// `d · 2^shift`), and the bits of the lanes outside the safe range of
/// squared distances, which [`point_robust`] redoes.
#[inline(always)]
fn point_at_offsets<V: Lanes, const FAST: bool>(
    p: &PointLanes<V>,
    [dx, dy, dz]: [V; 3],
    shift: V,
) -> (V, u64) {
    let all_lanes = u64::MAX >> (64 - V::WIDTH);
    let dist2 = dx * dx + dy * dy + dz * dz; // unfused, as in `axial_geometry`
    let safe = V::and(p.min_dist2.le(dist2), dist2.le(p.max_dist2));
    let a = p
        .fade
        .apply::<FAST>(V::splat(V::Real::ONE), || dist2.sqrt(), shift);
    (
        V::select(safe, a, V::splat(V::Real::ZERO)),
        V::bitmask(safe) ^ all_lanes,
    )
}

/// The attenuation at `point` for any input: the offset scaled into the
/// safe range, the fade told the scale. Exactly 0 at the location and for
/// non-finite points.
#[cold]
fn point_robust<const FAST: bool>(exact: &PointModel<f64>, point: [f64; 3]) -> f64 {
    match scaled_offset(exact.location, point) {
        None => 0.0,
        Some((d, shift)) => {
            point_at_offsets::<f64, FAST>(&PointLanes::<f64>::new(exact), d, f64::from(shift)).0
        }
    }
}

light_kernel! {
    PointModel, PointLanes;
    at_offsets |lanes, d| point_at_offsets::<V, FAST>(lanes, d, V::splat(V::Real::ZERO));
    robust |exact, point| if exact.parallel {
        super::cylinder::beam_robust::<FAST>(exact.location, exact.axis, exact.fade, true, point)
    } else {
        point_robust::<FAST>(exact, point)
    };
    // No profile: only the tier is a compile-time choice.
    dispatch |model, job| by_tier::<W, BAND_NONE, POWER_NONE>(model.fast, job);
}
