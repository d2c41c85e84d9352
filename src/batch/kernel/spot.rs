//! Spotlights: per chunk of points, the offsets from the light, the axial
//! distance `k = d·a`, the squared distance `|d|²` and the squared
//! perpendicular distance `|d × a|²`; from those the versine
//! `u = |d × a|² / (|d| (|d| + k))` (that is, `sin²θ / (1 + cos θ)`, with no
//! cancellation anywhere), then the shared profile.

use super::{dispatch, shade, ProfileLanes, WithProfile, MAX_WIDTH};
use crate::batch::lanes::Lanes;
use crate::lights::spot::SpotModel;
use crate::real::{KernelReal, Real};

/// A spotlight's constants, broadcast to every lane once per call.
#[derive(Clone, Copy)]
pub(crate) struct SpotLanes<V> {
    pub(crate) location: [V; 3],
    axis: [V; 3],
    lit_sin2: V,
    min_dist2: V,
    max_dist2: V,
    profile: ProfileLanes<V>,
}

impl<V: Lanes> SpotLanes<V> {
    #[inline(always)]
    pub(crate) fn new(m: &SpotModel<V::Real>) -> Self {
        SpotLanes {
            location: m.location.map(V::splat),
            axis: m.axis.map(V::splat),
            lit_sin2: V::splat(m.lit_sin2),
            min_dist2: V::splat(V::Real::from_f64(V::Real::MIN_SAFE_DIST2)),
            max_dist2: V::splat(V::Real::from_f64(V::Real::MAX_SAFE_DIST2)),
            profile: ProfileLanes::new(&m.profile, m.fast),
        }
    }
}

/// Attenuation for offsets `d` from the light, and the bits of the lanes
/// whose squared distance is outside the safe range (zero, subnormal,
/// huge, infinite or NaN): those lanes must be redone by [`spot_robust`].
#[inline(always)]
pub(crate) fn spot_at_offsets<V: Lanes, const BAND: u8, const POWER: u8>(
    s: &SpotLanes<V>,
    [dx, dy, dz]: [V; 3],
) -> (V, u64) {
    let [ax, ay, az] = s.axis;
    let zero = V::splat(V::Real::ZERO);
    let all_lanes = u64::MAX >> (64 - V::WIDTH);

    let k = dz.mul_add(az, dy.mul_add(ay, dx * ax));
    let dist2 = dz.mul_add(dz, dy.mul_add(dy, dx * dx));
    let cx = dy * az - dz * ay;
    let cy = dz * ax - dx * az;
    let cz = dx * ay - dy * ax;
    let perp2 = cz.mul_add(cz, cy.mul_add(cy, cx * cx));

    let safe = V::and(s.min_dist2.le(dist2), dist2.le(s.max_dist2));
    let slow = V::bitmask(safe) ^ all_lanes;
    // In front of the light (the hard cut at 90°) and inside the widest
    // lit cone; whole chunks outside skip the square root, the division
    // and the profile.
    let lit = V::and(safe, V::and(zero.lt(k), perp2.lt(s.lit_sin2 * dist2)));
    if V::bitmask(lit) == 0 {
        return (zero, slow);
    }
    let dist = dist2.sqrt();
    let u = perp2 / (dist * (dist + k));
    let a = shade::<V, BAND, POWER>(&s.profile, u);
    (V::select(lit, a, zero), slow)
}

/// One point, any float type, through the one-lane kernel: the scalar
/// `intensity` and the robust path.
struct ScalarSpot<'a, F> {
    model: &'a SpotModel<F>,
    offset: [F; 3],
}

impl<F: KernelReal + Lanes<Real = F>> WithProfile for ScalarSpot<'_, F> {
    type Output = (F, bool);
    #[inline(always)]
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) -> (F, bool) {
        let lanes = SpotLanes::<F>::new(self.model);
        let (a, slow) = spot_at_offsets::<F, BAND, POWER>(&lanes, self.offset);
        (a, slow != 0)
    }
}

/// The attenuation at `offset` from the light, or `None` where the offset
/// is outside the safe range and [`spot_robust`] must decide.
#[inline]
pub(crate) fn spot_scalar<F: KernelReal + Lanes<Real = F>>(
    model: &SpotModel<F>,
    offset: [F; 3],
) -> Option<F> {
    let p = &model.profile;
    let (a, slow) = dispatch(p.band, p.power, model.fast, ScalarSpot { model, offset });
    (!slow).then_some(a)
}

/// The attenuation at `point`, for any finite or non-finite input: rescales
/// the offset so that the kernel sees it in its safe range. Exactly 0 at the
/// light's location and for non-finite points.
#[cold]
pub(crate) fn spot_robust(exact: &SpotModel<f64>, point: [f64; 3]) -> f64 {
    if !point.iter().all(|c| c.is_finite()) {
        return 0.0;
    }
    let l = exact.location;
    let mut d = [point[0] - l[0], point[1] - l[1], point[2] - l[2]];
    if !d.iter().all(|c| c.is_finite()) {
        // Finite coordinates of opposite signs near f64::MAX: halving both
        // first is exact here (nothing this large is subnormal).
        d = [0, 1, 2].map(|i| point[i] * 0.5 - l[i] * 0.5);
    }
    let largest = d.iter().fold(0.0_f64, |m, &c| m.max(libm::fabs(c)));
    if largest == 0.0 {
        return 0.0;
    }
    // A power of two, so the scaling is exact: |d| lands in [1, 2·√3).
    let scale = Lanes::pow2i(-Lanes::exponent(largest));
    spot_scalar(exact, d.map(|c| c * scale)).unwrap_or(0.0)
}

/// A batch over structure-of-arrays points, with lane type `V`.
pub(crate) struct SpotBatch<'a, V: Lanes> {
    pub(crate) model: &'a SpotModel<V::Real>,
    pub(crate) exact: &'a SpotModel<f64>,
    pub(crate) xs: &'a [V::Real],
    pub(crate) ys: &'a [V::Real],
    pub(crate) zs: &'a [V::Real],
    pub(crate) out: &'a mut [V::Real],
}

impl<V: Lanes> WithProfile for SpotBatch<'_, V> {
    type Output = ();
    #[inline(always)]
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) {
        let SpotBatch {
            model,
            exact,
            xs,
            ys,
            zs,
            out,
        } = self;
        let lanes = SpotLanes::<V>::new(model);
        let [lx, ly, lz] = lanes.location;
        let w = V::WIDTH;
        let n = out.len();
        let full = n - n % w;

        let mut i = 0;
        while i < full {
            let d = [
                V::load(&xs[i..]) - lx,
                V::load(&ys[i..]) - ly,
                V::load(&zs[i..]) - lz,
            ];
            let (a, slow) = spot_at_offsets::<V, BAND, POWER>(&lanes, d);
            a.store(&mut out[i..]);
            redo_slow_lanes(exact, slow, i, xs, ys, zs, out);
            i += w;
        }
        if full < n {
            // The tail, padded to a whole vector with copies of its first
            // point so that no lane ever sees uninitialised-looking data.
            let rest = n - full;
            let pad = |src: &[V::Real]| {
                let mut buf = [src[full]; MAX_WIDTH];
                buf[..rest].copy_from_slice(&src[full..]);
                buf
            };
            let (bx, by, bz) = (pad(xs), pad(ys), pad(zs));
            let d = [V::load(&bx) - lx, V::load(&by) - ly, V::load(&bz) - lz];
            let (a, slow) = spot_at_offsets::<V, BAND, POWER>(&lanes, d);
            let mut bo = [V::Real::ZERO; MAX_WIDTH];
            a.store(&mut bo);
            out[full..].copy_from_slice(&bo[..rest]);
            let tail_lanes = u64::MAX >> (64 - rest);
            redo_slow_lanes(exact, slow & tail_lanes, full, xs, ys, zs, out);
        }
    }
}

/// Recomputes the lanes flagged in `slow` (bit `j` is point `start + j`)
/// on the robust path.
#[inline(always)]
fn redo_slow_lanes<F: Real>(
    exact: &SpotModel<f64>,
    mut slow: u64,
    start: usize,
    xs: &[F],
    ys: &[F],
    zs: &[F],
    out: &mut [F],
) {
    while slow != 0 {
        let j = start + slow.trailing_zeros() as usize;
        let p = [xs[j].to_f64(), ys[j].to_f64(), zs[j].to_f64()];
        out[j] = F::from_f64(spot_robust(exact, p));
        slow &= slow - 1;
    }
}
