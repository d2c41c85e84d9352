//! Spotlights: per chunk of points, the offsets from the light, the axial
//! distance `k = d·a`, the squared distance `|d|²` and the squared
//! perpendicular distance `|d × a|²`; from those the versine
//! `u = |d × a|² / (|d| (|d| + k))` (that is, `sin²θ / (1 + cos θ)`, with no
//! cancellation anywhere), then the shared profile and the fade at `|d|`.

use super::fade::{DistanceFactor, FadeLanes};
use super::POWER_INVERSE;
use super::{
    axial_geometry, dispatch, light_kernel, perpendicular2, shade, AxialGeometry, ProfileLanes,
    WithProfile,
};
use crate::batch::lanes::Lanes;
use crate::models::spot::SpotModel;
use crate::models::vector::scaled_offset;
use crate::real::{KernelReal, Real};

/// LuxCoreRender's `1 / cos θ` is capped where `cos θ` is below this,
/// `2^-32`.
const COS_FLOOR: f64 = 2.328_306_436_538_696_3e-10;

/// A spotlight's constants, broadcast to every lane once per call. Other
/// renderers' spot lights (`peer.rs`) run the same kernel with their cone
/// in the profile's place and their distance factor `D` in place of
/// POV-Ray's fade: each kernel compiles only its own.
#[derive(Clone, Copy)]
pub(super) struct SpotLanes<V, D = FadeLanes<V>> {
    pub(super) location: [V; 3],
    axis: [V; 3],
    lit_sin2: V,
    lit_cos2: V,
    min_dist2: V,
    max_dist2: V,
    profile: ProfileLanes<V>,
    distance: D,
}

impl<V: Lanes> SpotLanes<V> {
    #[inline(always)]
    fn new(m: &SpotModel<V::Real>) -> Self {
        Self::with(
            [m.location, m.axis],
            [m.lit_sin2, m.lit_cos2],
            ProfileLanes::new(&m.profile),
            FadeLanes::new(&m.fade),
        )
    }
}

impl<V: Lanes, D: DistanceFactor<V>> SpotLanes<V, D> {
    /// The lanes of a light at `location` with unit `axis`, the early-out
    /// constants `lit` (`[lit_sin2, lit_cos2]`), a profile and the factors
    /// of the distance.
    #[inline(always)]
    pub(super) fn with(
        [location, axis]: [[V::Real; 3]; 2],
        [lit_sin2, lit_cos2]: [V::Real; 2],
        profile: ProfileLanes<V>,
        distance: D,
    ) -> Self {
        SpotLanes {
            location: location.map(V::splat),
            axis: axis.map(V::splat),
            lit_sin2: V::splat(lit_sin2),
            lit_cos2: V::splat(lit_cos2),
            min_dist2: V::splat(V::Real::from_f64(V::Real::MIN_SAFE_DIST2)),
            max_dist2: V::splat(V::Real::from_f64(V::Real::MAX_SAFE_DIST2)),
            profile,
            distance,
        }
    }
}

/// Attenuation for offsets `d` from the light (the true offsets are
/// `d · 2^shift`; `shift` is `None` on the fast path), and the bits of the
/// lanes whose squared distance is outside the safe range (zero,
/// subnormal, huge, infinite or NaN): those lanes must be redone by
/// [`spot_robust`].
#[inline(always)]
pub(super) fn spot_at_offsets<
    V: Lanes,
    D: DistanceFactor<V>,
    const BAND: u8,
    const POWER: u8,
    const FAST: bool,
>(
    s: &SpotLanes<V, D>,
    d: [V; 3],
    shift: Option<V>,
) -> (V, u64) {
    let zero = V::splat(V::Real::ZERO);
    let AxialGeometry {
        k,
        dist2,
        safe,
        slow,
    } = axial_geometry(s.axis, d, s.min_dist2, s.max_dist2);
    // A first look from k and |d|² alone: a chunk whose lanes are all
    // behind the light or outside the lit cone by the cosine test skips
    // the cross product too. The test keeps every lane the exact test
    // below could light (see `SpotModel::lit_cos2`).
    let maybe = V::and(safe, V::and(zero.lt(k), (s.lit_cos2 * dist2).le(k * k)));
    if V::bitmask(maybe) == 0 {
        return (zero, slow);
    }
    // In front of the light (the hard cut at 90°) and inside the widest
    // lit cone; whole chunks outside skip the square root, the division,
    // the profile and the fade.
    let perp2 = perpendicular2(s.axis, d);
    let lit = V::and(safe, V::and(zero.lt(k), perp2.lt(s.lit_sin2 * dist2)));
    if V::bitmask(lit) == 0 {
        return (zero, slow);
    }
    let dist = dist2.sqrt();
    let u = perp2 / (dist * (dist + k));
    let a = shade::<V, BAND, POWER, FAST>(&s.profile, u);
    // LuxCoreRender's 1 / cos θ, as |d| / k (exact where 1 − u would
    // cancel next to 90°), capped at 2^32 so that times any distance
    // factor (at most 2^64) it stays finite in f32.
    let a = if POWER == POWER_INVERSE {
        let least = V::splat(V::Real::from_f64(COS_FLOOR));
        a * (dist / k.max(dist * least))
    } else {
        a
    };
    let a = s.distance.apply::<FAST>(a, dist, dist2, shift);
    (V::select(lit, a, zero), slow)
}

/// The attenuation at `point`, for any finite or non-finite input: the
/// offset is scaled by a power of two into the kernel's safe range (the
/// versine does not change; the fade is told the scale). Exactly 0 at the
/// light's location and for non-finite points.
#[cold]
pub(super) fn spot_robust<
    D: DistanceFactor<f64>,
    const BAND: u8,
    const POWER: u8,
    const FAST: bool,
>(
    lanes: &SpotLanes<f64, D>,
    point: [f64; 3],
) -> f64 {
    match scaled_offset(lanes.location, point) {
        None => 0.0,
        Some((d, shift)) => {
            spot_at_offsets::<f64, D, BAND, POWER, FAST>(lanes, d, Some(f64::from(shift))).0
        }
    }
}

light_kernel! {
    SpotModel, SpotLanes;
    at_offsets |lanes, d| spot_at_offsets::<V, _, BAND, POWER, FAST>(lanes, d, None);
    robust |exact, point| if exact.parallel {
        super::cylinder::beam_robust::<FAST>(exact.location, exact.axis, exact.fade, false, point)
    } else {
        spot_robust::<_, BAND, POWER, FAST>(&SpotLanes::new(exact), point)
    };
    dispatch |model, job| dispatch(model.profile.band, model.profile.power, model.fast, job);
}

#[cfg(test)]
mod tests {
    #[test]
    fn cos_floor_is_two_to_the_minus_32() {
        assert_eq!(super::COS_FLOOR, libm::ldexp(1.0, -32));
    }
}
