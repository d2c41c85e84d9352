//! The `emission` target: any light of the six types (its parameters as
//! in [`Params`]), then `power`, `sample_emission` and
//! `sample_emission_batch` for any `u` (raw floats: on and off `[0, 1]²`,
//! NaN and infinities included), and `emission_pdf` (spot, point) or
//! `emission_pdf_at` (cylinder) at the sampled rays and at any vectors.
//!
//! It asserts what `docs/emission.md` and the methods document:
//!
//! - every value finite (the extremes' conventions of `docs/emission.md`,
//!   "Extremes"), every density non-negative, `power()` in its range (at
//!   most `2π` for a spot, `4π` for a point light, `π·falloff²` saturated
//!   at the type's largest value for a cylinder), and within `2^-40` of the
//!   independent quadrature of `tests/common/emission.rs` for moderate
//!   parameters; exactly 0 for a `parallel` spot or point light
//!   (`docs/area-lights.md`);
//! - every ray's `weight` is `power()`; a light of power 0 has densities 0;
//! - spot and point rays start at the location with a unit direction,
//!   inside the lit cone; a cylinder's start on its disc with the axis as
//!   direction;
//! - each ray's `pdf` is what `emission_pdf` (`emission_pdf_at`) gives for
//!   it, within the rounding of the ray (the profile's change over that
//!   rounding, from the reference);
//! - `emission_pdf` is 0 for a zero or non-finite vector and behind the
//!   light, `emission_pdf_at` 0 for a non-finite point;
//! - `sample_emission_batch` is `sample_emission` for each pair, and a
//!   length mismatch is an error.
//!
//! Input: a width byte (bit 0: `f64`), the light's parameters, a count
//! byte and that many pairs `u`, a count byte and that many vectors.

use std::f64::consts::{PI, TAU};

use super::bytes::Bytes;
use super::light::{moderate, Kind, Params};
use crate::emission_ref::{angle_between, angle_versine, CylProfile, SpotProfile};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{DEmission, DLight, Emission, Error, Light};

/// The most sample pairs and probe vectors an input gives.
const MAX_SAMPLES: usize = 24;
/// `power()` against the reference quadrature, relative (the crate
/// promises `2^-48` in `f64`; the reference's own quadrature is looser).
const POWER_REL_F64: f64 = 1.0 / (1u64 << 40) as f64;
/// The same for `f32`: the rounding to `f32` and the above.
const POWER_REL_F32: f64 = 1.0 / (1u64 << 22) as f64;

/// The target's body: see the module documentation.
pub fn check(data: &[u8]) {
    let mut b = Bytes::new(data);
    if b.byte() & 1 == 0 {
        check_f32(&mut b);
    } else {
        check_f64(&mut b);
    }
}

/// A spot angle in degrees as the cone it gives: `|x|` reduced into
/// `[0°, 180°]` with the same cosine (exact), which the reference's
/// "radius of 90° or more" test needs.
fn folded_degrees(x: f64) -> f64 {
    let r = (x % 360.0).abs();
    if r > 180.0 {
        360.0 - r
    } else {
        r
    }
}

/// The spot's reference profile.
fn spot_profile(p: &Params) -> SpotProfile {
    SpotProfile::new(
        folded_degrees(p.radius),
        folded_degrees(p.falloff),
        p.tightness,
    )
}

/// The light's unit axis, in `f64`.
fn axis(p: &Params) -> [f64; 3] {
    let d = super::evaluate::offset(p.location, p.point_at).expect("the light built");
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    d.map(|c| c / len)
}

/// `power()` within its documented range, and against the reference
/// quadrature where the parameters are moderate.
fn check_power(p: &Params, power: f64, rel: f64, largest: f64) {
    assert!(power.is_finite() && power >= 0.0, "{p:?}: power {power}");
    if p.parallel && p.kind != Kind::Cylinder {
        // A parallel light emits nothing (docs/area-lights.md).
        assert_eq!(power, 0.0, "{p:?}: a parallel light's power");
        return;
    }
    let (bound, reference) = match p.kind {
        Kind::Point => (2.0 * TAU, None),
        Kind::Spot => {
            let profile = spot_profile(p);
            let lit = profile.v_lit >= 1e-6 || profile.wide;
            let usable = lit && p.tightness <= 100.0;
            (TAU, usable.then(|| profile.power()))
        }
        Kind::Cylinder => {
            let profile = CylProfile::new(p.radius, p.falloff, p.tightness);
            let usable = moderate(&[p.falloff]) && p.tightness <= 100.0;
            (PI * p.falloff * p.falloff, usable.then(|| profile.power()))
        }
    };
    let bound = (bound * (1.0 + rel)).min(largest);
    assert!(power <= bound, "{p:?}: power {power} above {bound}");
    if let Some(want) = reference {
        assert!(
            (power - want).abs() <= rel * want,
            "{p:?}: power {power}, reference {want}"
        );
    }
}

macro_rules! width {
    ($name:ident, $F:ident, $V:ident, $Light:ident, $Emission:ident, $build:ident,
     $rel:expr, $power_rel:expr, $angle:expr) => {
        fn $name(b: &mut Bytes) {
            let p = Params::decode::<$F>(b);
            let Some(light) = p.expect_built(p.$build()) else {
                return;
            };
            let power = light.power();
            check_power(&p, f64::from(power), $power_rel, f64::from($F::MAX));
            let n = b.below(MAX_SAMPLES + 1);
            let mut us: Vec<[$F; 2]> = (0..n).map(|_| [b.float(), b.float()]).collect();
            us.extend([[0.0, 0.0], [0.5, 0.5], [1.0, 1.0]]);
            let mut batch = vec![$Emission::default(); us.len()];
            let mut longer = vec![$Emission::default(); us.len() + 1];
            match &light {
                $Light::Spot(l) => {
                    l.sample_emission_batch(&us, &mut batch).unwrap();
                    let mismatch = l.sample_emission_batch(&us, &mut longer);
                    assert!(matches!(mismatch, Err(Error::LengthMismatch { .. })));
                }
                $Light::Cylinder(l) => l.sample_emission_batch(&us, &mut batch).unwrap(),
                $Light::Point(l) => l.sample_emission_batch(&us, &mut batch).unwrap(),
                _ => unreachable!("Params builds single lights"),
            }
            for (u, from_batch) in us.iter().zip(&batch) {
                let e = light.sample_emission(*u);
                assert_eq!(e, *from_batch, "{p:?}: batch at u {u:?}");
                let context = || format!("{p:?}: u {u:?}: {e:?}");
                let origin = e.origin.to_array().map(f64::from);
                let direction = e.direction.to_array().map(f64::from);
                assert!(
                    origin.iter().chain(&direction).all(|c| c.is_finite()),
                    "{}",
                    context()
                );
                assert!(e.pdf.is_finite() && e.pdf >= 0.0, "{}", context());
                assert_eq!(e.weight.to_bits(), power.to_bits(), "{}", context());
                if power == 0.0 {
                    assert_eq!(e.pdf, 0.0, "{}", context());
                }
                let pdf = f64::from(e.pdf);
                match &light {
                    $Light::Spot(l) => {
                        assert_eq!(origin, p.location, "{}", context());
                        assert_unit(direction, $rel, &context);
                        let profile = spot_profile(&p);
                        let theta = angle_between(direction, axis(&p));
                        let slack = theta * $angle + $angle;
                        assert!(
                            theta <= profile.theta_lit() + slack,
                            "{}: θ {theta}",
                            context()
                        );
                        let at = f64::from(l.emission_pdf(e.direction));
                        // The profile's whole range over the rounding: the
                        // ray's pdf and the density at the rounded direction
                        // may lie at either end of it.
                        let at_angle = |t: f64| profile.at(angle_versine(t.clamp(0.0, PI)));
                        let spread = if power > 0.0 {
                            (at_angle(theta - slack) - at_angle(theta + slack)).abs()
                                / f64::from(power)
                        } else {
                            0.0
                        };
                        let tol = ($rel + PROFILE_REL) * pdf.max(at) + spread * (1.0 + $rel);
                        assert!(
                            (pdf - at).abs() <= tol,
                            "{}: emission_pdf {at}, tolerance {tol}",
                            context()
                        );
                    }
                    $Light::Point(l) => {
                        assert_eq!(origin, p.location, "{}", context());
                        assert_unit(direction, $rel, &context);
                        // 1/(4π), or 0 for a parallel light (power 0).
                        let density = if p.parallel {
                            0.0
                        } else {
                            (1.0 / (2.0 * TAU)) as $F
                        };
                        assert_eq!(e.pdf, density, "{}", context());
                        assert_eq!(l.emission_pdf(e.direction), density, "{}", context());
                    }
                    $Light::Cylinder(l) => {
                        assert_eq!(e.direction, l.axis(), "{}", context());
                        let saturated = origin.iter().any(|c| c.abs() == f64::from($F::MAX));
                        if !saturated {
                            check_disc(
                                &p,
                                origin,
                                pdf,
                                f64::from(l.emission_pdf_at(e.origin)),
                                f64::from(power),
                                ($rel, f64::from($F::from_bits(1))),
                                &context,
                            );
                        }
                    }
                    _ => unreachable!("Params builds single lights"),
                }
            }
            // Any vectors: directions for spot and point lights, points
            // for a cylinder light.
            let a = axis_or_z(&p);
            for _ in 0..b.below(MAX_SAMPLES + 1) {
                let v: [$F; 3] = [b.float(), b.float(), b.float()];
                let wide = v.map(f64::from);
                let finite = wide.iter().all(|c| c.is_finite());
                let pdf = f64::from(match &light {
                    $Light::Spot(l) => l.emission_pdf($V::from_array(v)),
                    $Light::Point(l) => l.emission_pdf($V::from_array(v)),
                    $Light::Cylinder(l) => l.emission_pdf_at($V::from_array(v)),
                    _ => unreachable!("Params builds single lights"),
                });
                let context = || format!("{p:?}: pdf {pdf} at {v:?}");
                assert!(pdf.is_finite() && pdf >= 0.0, "{}", context());
                if !finite || (p.kind != Kind::Cylinder && wide == [0.0; 3]) {
                    assert_eq!(pdf, 0.0, "{}", context());
                }
                let behind = wide[0] * a[0] + wide[1] * a[1] + wide[2] * a[2] <= 0.0;
                if p.kind == Kind::Spot && finite && behind && moderate(&wide) {
                    assert_eq!(pdf, 0.0, "{}: behind the light", context());
                }
                if power == 0.0 {
                    assert_eq!(pdf, 0.0, "{}: power 0", context());
                }
            }
        }
    };
}

/// The axis of a spot or cylinder light, `+z` for a point light.
fn axis_or_z(p: &Params) -> [f64; 3] {
    match p.kind {
        Kind::Point => [0.0, 0.0, 1.0],
        _ => axis(p),
    }
}

/// A unit vector within `rel` of length 1 (a few rounding steps).
fn assert_unit(d: [f64; 3], rel: f64, context: &dyn Fn() -> String) {
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    assert!(
        (len - 1.0).abs() <= 4.0 * rel,
        "{}: direction length {len}",
        context()
    );
}

/// A cylinder ray's origin: on the disc through the location, within the
/// falloff of the axis, drawn with the density `emission_pdf_at` gives
/// there, all within the rounding of the origin's coordinates (`rel` of
/// the largest of them, absolute: far from the origin of the scene that
/// can be more than the falloff).
fn check_disc(
    p: &Params,
    origin: [f64; 3],
    pdf: f64,
    at: f64,
    power: f64,
    (rel, tiny): (f64, f64),
    context: &dyn Fn() -> String,
) {
    let largest = origin
        .iter()
        .chain(&p.location)
        .fold(0.0f64, |m, c| m.max(c.abs()));
    if largest > f64::MAX / 4.0 {
        // Offsets would overflow; the ray's finiteness is checked.
        return;
    }
    let a = axis(p);
    let d: [f64; 3] = core::array::from_fn(|i| origin[i] - p.location[i]);
    // Scaled by the largest component, so that the squares neither
    // overflow nor underflow.
    let scale = d.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    let d = d.map(|c| if scale > 0.0 { c / scale } else { 0.0 });
    let k = scale * (d[0] * a[0] + d[1] * a[1] + d[2] * a[2]);
    let cross = [
        d[1] * a[2] - d[2] * a[1],
        d[2] * a[0] - d[0] * a[2],
        d[0] * a[1] - d[1] * a[0],
    ];
    let rho = scale * (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
    // Relative to the largest coordinate, but at least a few of the
    // type's smallest subnormals (the spacing there is absolute).
    let rounding = 4.0 * (rel * largest + tiny);
    assert!(
        k.abs() <= rounding + 4.0 * rel * rho,
        "{}: {k} off the disc",
        context()
    );
    let x = rho / p.falloff;
    let dx = (rounding / p.falloff + 4.0 * rel * x).min(f64::MAX);
    assert!(x <= 1.0 + dx, "{}: ρ/falloff {x}", context());
    let profile = CylProfile::new(p.radius, p.falloff, p.tightness);
    // The profile's whole range over the rounding (see the spot's).
    let spread = if power > 0.0 {
        (profile.at((x - dx).max(0.0)) - profile.at(x + dx)).abs() / power
    } else {
        0.0
    };
    let tol = (rel + PROFILE_REL) * pdf.max(at) + spread * (1.0 + rel);
    assert!(
        (pdf - at).abs() <= tol,
        "{}: emission_pdf_at {at}, tolerance {tol}",
        context()
    );
}

/// How far the crate's density and the reference's profile may differ,
/// relative, besides the rounding of the ray: the spread is measured on
/// the reference, and next to a jump (the 90° cut, where the rounded
/// direction may land on the dark side) the tolerance is the whole
/// reference value, which the crate's band formula exceeds by up to about
/// `2e-10` there (`fuzz/crashes/emission/`).
const PROFILE_REL: f64 = 1e-9;

/// The relative rounding of one `f32` step, with room for a few.
const REL_F32: f64 = 4.0 / (1u64 << 24) as f64;
/// The same in `f64`.
const REL_F64: f64 = 16.0 / (1u64 << 53) as f64;

width!(
    check_f32,
    f32,
    Vec3,
    Light,
    Emission,
    build32,
    REL_F32,
    POWER_REL_F32,
    REL_F32
);
width!(
    check_f64,
    f64,
    DVec3,
    DLight,
    DEmission,
    build64,
    REL_F64,
    POWER_REL_F64,
    REL_F64
);
