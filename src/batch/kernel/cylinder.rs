//! Cylinder lights: per chunk of points, the distance along the axis
//! `k = d·a` and the squared distance from it `|d × a|²`; from those
//! `u = ρ / falloff`, the shared profile, and the fade at `k`.

use super::fade::FadeLanes;
use super::{
    axial_geometry, dispatch, light_kernel, perpendicular2, shade, AxialGeometry, ProfileLanes,
    WithProfile, BAND_NONE, POWER_NONE,
};
use crate::batch::lanes::Lanes;
use crate::models::cylinder::CylinderModel;
use crate::models::fade::FadeModel;
use crate::models::vector::scaled_offset;
use crate::real::Real;

/// A cylinder light's constants, broadcast to every lane once per call.
#[derive(Clone, Copy)]
struct CylinderLanes<V> {
    location: [V; 3],
    axis: [V; 3],
    falloff2: V,
    inv_falloff: V,
    min_dist2: V,
    max_dist2: V,
    profile: ProfileLanes<V>,
    fade: FadeLanes<V>,
}

impl<V: Lanes> CylinderLanes<V> {
    #[inline(always)]
    fn new(m: &CylinderModel<V::Real>) -> Self {
        CylinderLanes {
            location: m.location.map(V::splat),
            axis: m.axis.map(V::splat),
            falloff2: V::splat(m.falloff2),
            inv_falloff: V::splat(m.inv_falloff),
            min_dist2: V::splat(m.min_dist2),
            max_dist2: V::splat(m.max_dist2),
            profile: ProfileLanes::new(&m.profile),
            fade: FadeLanes::new(&m.fade),
        }
    }
}

/// The profile at `u` for points in front of the light and within the
/// falloff, times the fade at the axial distance `k · 2^shift`.
#[inline(always)]
fn cylinder_shade<V: Lanes, const BAND: u8, const POWER: u8, const FAST: bool>(
    c: &CylinderLanes<V>,
    u: V,
    k: V,
    shift: V,
) -> V {
    c.fade
        .apply::<FAST>(shade::<V, BAND, POWER, FAST>(&c.profile, u), || k, shift)
}

/// Attenuation for offsets `d` from the light, and the bits of the lanes
/// whose squared distance is outside the model's safe range, which
/// [`cylinder_robust`] redoes.
#[inline(always)]
fn cylinder_at_offsets<V: Lanes, const BAND: u8, const POWER: u8, const FAST: bool>(
    c: &CylinderLanes<V>,
    d: [V; 3],
) -> (V, u64) {
    let zero = V::splat(V::Real::ZERO);
    let AxialGeometry { k, safe, slow, .. } = axial_geometry(c.axis, d, c.min_dist2, c.max_dist2);
    let perp2 = perpendicular2(c.axis, d);
    // In front of the light and within the falloff; whole chunks outside
    // skip the square root, the profile and the fade.
    let lit = V::and(safe, V::and(zero.lt(k), perp2.lt(c.falloff2)));
    if V::bitmask(lit) == 0 {
        return (zero, slow);
    }
    let u = perp2.sqrt() * c.inv_falloff;
    let a = cylinder_shade::<V, BAND, POWER, FAST>(c, u, k, zero);
    (V::select(lit, a, zero), slow)
}

/// The attenuation at `point`, for any finite or non-finite input, in
/// `f64`. The offset is scaled by a power of two `2^-shift` into `[1, 2)`,
/// which keeps the cross product exact to rounding; `ρ / falloff` is then
/// `(ρ_scaled / significand(falloff)) · 2^(shift − exponent(falloff))`,
/// put together with `scalbn`, so neither a tiny nor a huge falloff or
/// offset overflows or loses bits. Exactly 0 at the location and for
/// non-finite points.
#[cold]
fn cylinder_robust<const BAND: u8, const POWER: u8, const FAST: bool>(
    exact: &CylinderModel<f64>,
    point: [f64; 3],
) -> f64 {
    let Some(([dx, dy, dz], shift)) = scaled_offset(exact.location, point) else {
        return 0.0;
    };
    let [ax, ay, az] = exact.axis;
    let k = dx * ax + dy * ay + dz * az;
    // Neither can be NaN: the scaled offset and the axis are finite.
    if k <= 0.0 {
        return 0.0;
    }
    let c = [dy * az - dz * ay, dz * ax - dx * az, dx * ay - dy * ax];
    let rho = libm::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    let (significand, exponent) = libm::frexp(exact.falloff);
    let u = libm::scalbn(rho / significand, shift - exponent);
    if u >= 1.0 {
        return 0.0;
    }
    let lanes = CylinderLanes::<f64>::new(exact);
    cylinder_shade::<f64, BAND, POWER, FAST>(&lanes, u, k, f64::from(shift))
}

/// The attenuation at `point` of a `parallel` spot's (cut at its plane)
/// or point light's (`two_sided`) beam from `location` along the unit
/// `axis` (see [`CylinderModel::beam`]): the robust path of those lights,
/// whose fast path takes no point. A point light's side behind is the beam
/// along `−axis`, and its plane the fade at 0.
#[cold]
pub(super) fn beam_robust<const FAST: bool>(
    location: [f64; 3],
    axis: [f64; 3],
    fade: FadeModel<f64>,
    two_sided: bool,
    point: [f64; 3],
) -> f64 {
    let along = |axis| {
        let beam = CylinderModel::beam(location, axis, fade, FAST);
        cylinder_robust::<BAND_NONE, POWER_NONE, FAST>(&beam, point)
    };
    let front = along(axis);
    if !two_sided || front > 0.0 {
        return front;
    }
    let Some((d, _)) = scaled_offset(location, point) else {
        return 0.0;
    };
    if d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2] == 0.0 {
        // On the plane (the location excepted): the fade at 0.
        return FadeLanes::<f64>::new(&fade).apply::<FAST>(1.0, || 0.0, 0.0);
    }
    along(axis.map(|c| -c))
}

light_kernel! {
    CylinderModel, CylinderLanes;
    at_offsets |lanes, d| cylinder_at_offsets::<V, BAND, POWER, FAST>(lanes, d);
    robust |exact, point| cylinder_robust::<BAND, POWER, FAST>(exact, point);
    dispatch |model, job| dispatch(model.profile.band, model.profile.power, model.fast, job);
}
