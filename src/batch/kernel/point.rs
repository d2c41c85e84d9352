//! Point lights: per chunk of points, the squared distance (for the safe
//! range), and with a fade the distance itself and the fade factor.

use super::fade::FadeLanes;
use super::{by_tier, scaled_offset, Chunk, LightKernel, WithProfile, BAND_NONE, POWER_NONE};
use crate::batch::lanes::Lanes;
use crate::batch::BatchReal;
use crate::lights::point::PointModel;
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
    fn new(m: &PointModel<V::Real>, fast: bool) -> Self {
        PointLanes {
            location: m.location.map(V::splat),
            min_dist2: V::splat(V::Real::from_f64(V::Real::MIN_SAFE_DIST2)),
            max_dist2: V::splat(V::Real::from_f64(V::Real::MAX_SAFE_DIST2)),
            fade: FadeLanes::new(&m.fade, fast),
        }
    }
}

/// Attenuation for offsets `d` from the light (the true offsets are
/// `d · 2^shift`), and the bits of the lanes outside the safe range of
/// squared distances, which [`point_robust`] redoes.
#[inline(always)]
fn point_at_offsets<V: Lanes>(p: &PointLanes<V>, [dx, dy, dz]: [V; 3], shift: V) -> (V, u64) {
    let all_lanes = u64::MAX >> (64 - V::WIDTH);
    let dist2 = dz.mul_add(dz, dy.mul_add(dy, dx * dx));
    let safe = V::and(p.min_dist2.le(dist2), dist2.le(p.max_dist2));
    let a = p.fade.apply(V::splat(V::Real::ONE), || dist2.sqrt(), shift);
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
            point_at_offsets(&PointLanes::<f64>::new(exact, FAST), d, f64::from(shift)).0
        }
    }
}

/// A point light's chunk evaluator.
struct PointChunk<'a, V, const FAST: bool> {
    lanes: PointLanes<V>,
    exact: &'a PointModel<f64>,
}

impl<V: Lanes, const FAST: bool> Chunk<V> for PointChunk<'_, V, FAST> {
    #[inline(always)]
    fn origin(&self) -> [V; 3] {
        self.lanes.location
    }
    #[inline(always)]
    fn at_offsets(&self, d: [V; 3]) -> (V, u64) {
        point_at_offsets(&self.lanes, d, V::splat(V::Real::ZERO))
    }
    #[inline(always)]
    fn robust(&self, point: [f64; 3]) -> f64 {
        point_robust::<FAST>(self.exact, point)
    }
}

impl<F: BatchReal> LightKernel for PointModel<F> {
    type Real = F;
    type Exact = PointModel<f64>;
    /// No profile: only the tier is a compile-time choice.
    #[inline(always)]
    fn dispatch<W: WithProfile>(&self, job: W) -> W::Output {
        by_tier::<W, BAND_NONE, POWER_NONE>(self.fast, job)
    }
    #[inline(always)]
    fn chunk<'a, V: Lanes<Real = F>, const BAND: u8, const POWER: u8, const FAST: bool>(
        &'a self,
        exact: &'a PointModel<f64>,
    ) -> impl Chunk<V> {
        PointChunk::<V, FAST> {
            lanes: PointLanes::new(self, FAST),
            exact,
        }
    }
}
