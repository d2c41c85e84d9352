//! `spotlight::compat`: other renderers' spot lights, tested against
//! independent `f64` transcriptions of their formulas
//! (`tests/common/compat.rs`, written from the types' documentation, not
//! from the crate's code) and against renders of Mitsuba 3, Blender Cycles
//! and LuxCoreRender (`tests/fixtures/compat/`).
//!
//! - Transcriptions: random lights of every profile (narrow cones down to
//!   0.01°, equal edges where allowed, tilted axes, points 0.1–100 away in
//!   every direction), every kernel, the scalar path, both tiers, `f32`
//!   and `f64`. The tolerance is the crate's tier bound (src/accuracy.rs)
//!   measured relative to the distance factor, with the distance slack of
//!   `tests/cylinder_fade.rs` (see `RefLight::tolerance`).
//! - The specifications' worked values (glTF's floor, Godot's axis factor,
//!   three.js's distance floor).
//! - Never NaN, never infinite, never a panic.
//! - Typed errors for every documented parameter check.
//! - The renderers' own renders, with the tolerances their `f32`
//!   arithmetic (Mitsuba, Cycles) or their sampling noise (LuxCore) needs.
//! - Batch against scalar within 2^-20 relative (Precise, `f32`).
//!
//! Run with `--nocapture` to see the `SUMMARY` lines: the worst
//! error/tolerance per profile, type and tier (and per fixture case).

mod common;
#[macro_use]
#[path = "common/compat_types.rs"]
mod compat_types;
#[path = "common/compat.rs"]
mod reference;

use std::collections::HashMap;
use std::f64::consts::{FRAC_PI_2, PI};

use common::{tier32, tier64, tier_name, Tier, F32_PRECISE, TIERS};
use reference::{
    dot, norm, normalized, offset_at, perpendicular, sub, versine, Dir, Exact, Params, RefLight,
    Rng,
};
use spotlight::compat::*;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{Accuracy, Attenuation, Error, Kernel, Real};

/// How many failing samples a report lists.
const MAX_REPORTED_FAILURES: usize = 12;

fn vec3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

fn dvec3(v: [f64; 3]) -> DVec3 {
    DVec3::from_array(v)
}

/// `x` rounded to the nearest `f32`.
fn round32(x: f64) -> f64 {
    f64::from(x as f32)
}

/// `x` rounded down to an `f32` (for parameters with an upper bound, such
/// as π/2, that rounding up would cross).
fn round32_down(x: f64) -> f64 {
    let y = x as f32;
    if f64::from(y) > x {
        f64::from(y.next_down())
    } else {
        f64::from(y)
    }
}

// ---------------------------------------------------------------------------
// The profiles, and building the crate's lights.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Profile {
    Mitsuba,
    Cycles,
    LuxCore,
    Pbrt,
    Pbrt3,
    Gltf,
    Three,
    Filament,
    Bevy,
    Unreal,
    Godot,
}

const PROFILES: [Profile; 11] = [
    Profile::Mitsuba,
    Profile::Cycles,
    Profile::LuxCore,
    Profile::Pbrt,
    Profile::Pbrt3,
    Profile::Gltf,
    Profile::Three,
    Profile::Filament,
    Profile::Bevy,
    Profile::Unreal,
    Profile::Godot,
];

/// A light: where, and the renderer's parameters.
#[derive(Clone, Copy, Debug)]
struct Case {
    location: [f64; 3],
    point_at: [f64; 3],
    params: Params,
}

impl Case {
    fn reference(&self) -> RefLight {
        RefLight::new(self.location, self.point_at, self.params)
    }
}

/// The tier and kernel, on any of the compat types.
trait Configure: Sized {
    fn configure(self, accuracy: Accuracy, kernel: Option<Kernel>) -> Self;
}

macro_rules! configure {
    (@one $T:ident) => {
        impl Configure for $T {
            fn configure(self, accuracy: Accuracy, kernel: Option<Kernel>) -> Self {
                let light = self.with_accuracy(accuracy);
                assert_eq!(light.accuracy(), accuracy);
                match kernel {
                    Some(k) => {
                        let light = light.with_kernel(k).expect("a supported kernel");
                        assert_eq!(light.kernel(), k);
                        light
                    }
                    None => light,
                }
            }
        }
    };
    ($(($T:ident, $D:ident, $_renderer:literal)),*) => {$(
        configure!(@one $T);
        configure!(@one $D);
    )*};
}

compat_types!(configure!());

type Light<F, P> = Box<dyn Attenuation<Real = F, Point = P>>;

/// The constructor's light at the tier and kernel, boxed; or its error.
fn boxed<L>(
    light: Result<L, Error>,
    accuracy: Accuracy,
    kernel: Option<Kernel>,
) -> Result<Light<L::Real, L::Point>, Error>
where
    L: Configure + Attenuation + 'static,
{
    Ok(Box::new(light?.configure(accuracy, kernel)))
}

/// `$try_name(case, accuracy, kernel)`: the case's light as the crate's
/// `$F` type (the parameters converted with `as $F`), or the constructor's
/// error; `$name(case, accuracy, kernel)`: the light of valid parameters.
macro_rules! light_builder {
    ($name:ident, $try_name:ident, $F:ty, $V:ident, $conv:ident,
     $Mitsuba:ident, $Cycles:ident, $LuxCore:ident, $Pbrt:ident, $Pbrt3:ident, $Gltf:ident,
     $Three:ident, $Filament:ident, $Bevy:ident, $Unreal:ident, $Godot:ident) => {
        fn $name(case: &Case, accuracy: Accuracy, kernel: Option<Kernel>) -> Light<$F, $V> {
            $try_name(case, accuracy, kernel).expect("valid parameters")
        }

        fn $try_name(
            case: &Case,
            accuracy: Accuracy,
            kernel: Option<Kernel>,
        ) -> Result<Light<$F, $V>, Error> {
            let (l, p) = ($conv(case.location), $conv(case.point_at));
            let (a, k) = (accuracy, kernel);
            match case.params {
                Params::Mitsuba {
                    cutoff_angle,
                    beam_width,
                } => boxed(
                    $Mitsuba::new(l, p, cutoff_angle as $F, beam_width as $F),
                    a,
                    k,
                ),
                Params::Cycles {
                    spot_size,
                    spot_blend,
                } => boxed($Cycles::new(l, p, spot_size as $F, spot_blend as $F), a, k),
                Params::LuxCore {
                    cone_angle,
                    cone_delta_angle,
                } => boxed(
                    $LuxCore::new(l, p, cone_angle as $F, cone_delta_angle as $F),
                    a,
                    k,
                ),
                Params::Pbrt {
                    cone_angle,
                    cone_delta_angle,
                } => boxed(
                    $Pbrt::new(l, p, cone_angle as $F, cone_delta_angle as $F),
                    a,
                    k,
                ),
                Params::Pbrt3 {
                    cone_angle,
                    cone_delta_angle,
                } => boxed(
                    $Pbrt3::new(l, p, cone_angle as $F, cone_delta_angle as $F),
                    a,
                    k,
                ),
                Params::Gltf {
                    inner_cone_angle,
                    outer_cone_angle,
                    range,
                } => boxed(
                    $Gltf::new(
                        l,
                        p,
                        inner_cone_angle as $F,
                        outer_cone_angle as $F,
                        range.map(|r| r as $F),
                    ),
                    a,
                    k,
                ),
                Params::Three {
                    angle,
                    penumbra,
                    decay,
                    distance,
                } => boxed(
                    $Three::new(
                        l,
                        p,
                        angle as $F,
                        penumbra as $F,
                        decay as $F,
                        distance as $F,
                    ),
                    a,
                    k,
                ),
                Params::Filament {
                    inner,
                    outer,
                    falloff,
                } => boxed(
                    $Filament::new(l, p, inner as $F, outer as $F, falloff as $F),
                    a,
                    k,
                ),
                Params::Bevy {
                    inner_angle,
                    outer_angle,
                    range,
                } => boxed(
                    $Bevy::new(l, p, inner_angle as $F, outer_angle as $F, range as $F),
                    a,
                    k,
                ),
                Params::Unreal {
                    inner_cone_angle,
                    outer_cone_angle,
                    attenuation_radius,
                } => boxed(
                    $Unreal::new(
                        l,
                        p,
                        inner_cone_angle as $F,
                        outer_cone_angle as $F,
                        attenuation_radius as $F,
                    ),
                    a,
                    k,
                ),
                Params::Godot {
                    spot_angle,
                    spot_attenuation,
                    range,
                    attenuation,
                } => boxed(
                    $Godot::new(
                        l,
                        p,
                        spot_angle as $F,
                        spot_attenuation as $F,
                        range as $F,
                        attenuation as $F,
                    ),
                    a,
                    k,
                ),
            }
        }
    };
}

/// `light32`/`try_light32` over the `f32` types, `light64`/`try_light64`
/// over the `f64` ones (`light_builder!` takes them in `compat_types!`'s
/// order).
macro_rules! light_builders {
    ($(($T:ident, $D:ident, $_renderer:literal)),*) => {
        light_builder!(light32, try_light32, f32, Vec3, vec3, $($T),*);
        light_builder!(light64, try_light64, f64, DVec3, dvec3, $($D),*);
    };
}

compat_types!(light_builders!());

// ---------------------------------------------------------------------------
// Random lights and points.

/// A cone's half angle in degrees: narrow ones (down to 0.01°) often, 90°
/// sometimes.
fn random_degrees(rng: &mut Rng) -> f64 {
    match rng.below(10) {
        0 => 90.0,
        1 | 2 => rng.log_uniform(0.01, 0.5),
        _ => rng.log_uniform(0.01, 90.0),
    }
}

/// An inner angle for an outer one: equal, 0, a narrow band below it, or
/// anything below it.
fn random_inner(rng: &mut Rng, outer: f64) -> f64 {
    match rng.below(20) {
        0..=2 => outer,
        3 | 4 => 0.0,
        5..=7 => outer * (1.0 - rng.log_uniform(1e-6, 1e-2)),
        _ => outer * rng.unit(),
    }
}

/// A range for a window: mostly where points fall (0.1 to 100 away).
fn random_range(rng: &mut Rng) -> f64 {
    rng.log_uniform(0.3, 300.0)
}

/// Random valid parameters for a profile; with `f32_inputs` every number
/// is exact in `f32` (and still valid).
fn random_params(rng: &mut Rng, profile: Profile, f32_inputs: bool) -> Params {
    let r = |x: f64| if f32_inputs { round32(x) } else { x };
    let rd = |x: f64| if f32_inputs { round32_down(x) } else { x };
    match profile {
        Profile::Mitsuba => {
            let cutoff = rd(random_degrees(rng));
            let beam = rd(random_inner(rng, cutoff));
            Params::Mitsuba {
                cutoff_angle: cutoff,
                beam_width: beam,
            }
        }
        Profile::Cycles => {
            let half = random_degrees(rng).to_radians();
            let blend = match rng.below(20) {
                0..=2 => 0.0,
                3 | 4 => 1.0,
                5..=7 => rng.log_uniform(1e-6, 1e-2),
                _ => rng.unit(),
            };
            Params::Cycles {
                spot_size: rd((2.0 * half).min(PI)),
                spot_blend: r(blend),
            }
        }
        Profile::LuxCore => {
            let cone = rd(random_degrees(rng));
            let delta = match rng.below(20) {
                0..=2 => 0.0,
                3 | 4 => cone,
                5 | 6 => cone * rng.uniform(1.0, 2.0),
                7 => 2.0 * cone,
                8 => cone * rng.uniform(2.0, 3.0),
                9..=11 => cone * rng.log_uniform(1e-6, 1e-2),
                _ => cone * rng.unit(),
            };
            Params::LuxCore {
                cone_angle: cone,
                cone_delta_angle: r(delta),
            }
        }
        Profile::Pbrt | Profile::Pbrt3 => {
            let cone = rd(random_degrees(rng));
            let delta = rd(match rng.below(20) {
                0..=2 => 0.0,
                3 | 4 => cone,
                5..=7 => cone * rng.log_uniform(1e-6, 1e-2),
                _ => cone * rng.unit(),
            });
            if profile == Profile::Pbrt {
                Params::Pbrt {
                    cone_angle: cone,
                    cone_delta_angle: delta,
                }
            } else {
                Params::Pbrt3 {
                    cone_angle: cone,
                    cone_delta_angle: delta,
                }
            }
        }
        Profile::Gltf => {
            let outer = rd(random_degrees(rng).to_radians().min(FRAC_PI_2));
            let inner = rd(random_inner(rng, outer));
            let range = if rng.chance(0.4) {
                None
            } else {
                Some(r(random_range(rng)))
            };
            Params::Gltf {
                inner_cone_angle: inner,
                outer_cone_angle: outer,
                range,
            }
        }
        Profile::Three => {
            let angle = rd(random_degrees(rng).to_radians().min(FRAC_PI_2));
            let penumbra = match rng.below(20) {
                0..=2 => 0.0,
                3 | 4 => 1.0,
                5..=7 => rng.log_uniform(1e-6, 1e-2),
                _ => rng.unit(),
            };
            let decay = match rng.below(8) {
                0 => 0.0,
                1 => 1.0,
                2 | 3 => 2.0,
                4 => rng.pick(&[0.5, 1.5, 3.0]),
                _ => rng.uniform(0.0, 4.0),
            };
            let distance = if rng.chance(0.4) {
                0.0
            } else {
                random_range(rng)
            };
            Params::Three {
                angle,
                penumbra: r(penumbra),
                decay: r(decay),
                distance: r(distance),
            }
        }
        Profile::Filament => {
            // Any finite angles: Filament clamps them.
            let outer = rng.sign() * rng.log_uniform(0.001, 120.0).to_radians();
            let inner = rng.sign()
                * match rng.below(10) {
                    0 => 0.0,
                    1 | 2 => outer.abs(),
                    3 => outer.abs() * rng.uniform(1.0, 3.0),
                    4 => outer.abs() * (1.0 - rng.log_uniform(1e-6, 1e-2)),
                    _ => outer.abs() * rng.unit(),
                };
            Params::Filament {
                inner: r(inner),
                outer: r(outer),
                falloff: r(random_range(rng)),
            }
        }
        Profile::Bevy => {
            let outer = if rng.chance(0.03) {
                0.0
            } else {
                rd(random_degrees(rng).to_radians().min(FRAC_PI_2))
            };
            let inner = rd(random_inner(rng, outer));
            Params::Bevy {
                inner_angle: inner,
                outer_angle: outer,
                range: r(random_range(rng)),
            }
        }
        Profile::Unreal => {
            // Any finite angles: Unreal clamps them.
            let inner = match rng.below(5) {
                0 => 0.0,
                1 => rng.uniform(-10.0, 100.0),
                _ => random_degrees(rng).min(89.0),
            };
            let outer = match rng.below(6) {
                0 => inner,
                1 => rng.uniform(-10.0, 120.0),
                2 => inner + rng.log_uniform(1e-5, 1e-1),
                _ => inner + rng.log_uniform(1e-3, 45.0),
            };
            Params::Unreal {
                inner_cone_angle: r(inner),
                outer_cone_angle: r(outer),
                attenuation_radius: r(random_range(rng)),
            }
        }
        Profile::Godot => {
            let angle = rd(random_degrees(rng));
            let softness = match rng.below(5) {
                0 => 1.0,
                1 => rng.pick(&[0.5, 2.0, 0.1, 10.0]),
                _ => rng.log_uniform(0.05, 20.0),
            };
            let range = if rng.chance(0.03) {
                rng.log_uniform(1e-5, 1e-3)
            } else {
                random_range(rng)
            };
            let attenuation = match rng.below(6) {
                0 => 0.0,
                1 => 1.0,
                2 => 2.0,
                3 => 0.5,
                _ => rng.uniform(0.0, 4.0),
            };
            Params::Godot {
                spot_angle: angle,
                spot_attenuation: r(softness),
                range: r(range),
                attenuation: r(attenuation),
            }
        }
    }
}

/// A random light of a profile: anywhere within ±100, pointing anywhere
/// (one in ten along a coordinate axis).
fn random_case(rng: &mut Rng, profile: Profile, f32_inputs: bool) -> Case {
    let r = |x: f64| if f32_inputs { round32(x) } else { x };
    let location = [0, 1, 2].map(|_| r(rng.uniform(-100.0, 100.0)));
    let axis = if rng.chance(0.1) {
        let mut a = [0.0; 3];
        a[rng.below(3)] = rng.sign();
        a
    } else {
        rng.unit_vector()
    };
    let reach = rng.log_uniform(0.01, 100.0);
    let mut point_at = [0, 1, 2].map(|i| r(location[i] + reach * axis[i]));
    if point_at == location {
        point_at[0] = r(location[0] + 1.0);
    }
    Case {
        location,
        point_at,
        params: random_params(rng, profile, f32_inputs),
    }
}

/// How close to an edge (relative angle) samples are placed.
const CLOSEST_F32: f64 = 1e-9;
const CLOSEST_F64: f64 = 1e-17;

/// `n` points for a light, by angle (most inside the cone or close to its
/// edges, some anywhere, behind the light included) and distance (0.1 to
/// 100, some close to the distance factor's corners), rounded to `f32` if
/// asked.
fn random_points(rng: &mut Rng, light: &RefLight, n: usize, f32_inputs: bool) -> Vec<[f64; 3]> {
    let closest = if f32_inputs { CLOSEST_F32 } else { CLOSEST_F64 };
    let edges: Vec<f64> = light.edges().into_iter().filter(|&e| e > 0.0).collect();
    let extent = light.lit_extent();
    let dist_edges: Vec<f64> = light
        .distance_edges()
        .into_iter()
        .filter(|&e| (0.1..=100.0).contains(&e))
        .collect();
    let e1 = perpendicular(light.axis);
    let e2 = reference::cross(light.axis, e1);
    (0..n)
        .map(|_| {
            let theta = match rng.below(10) {
                0..=2 => rng.uniform(0.0, (extent * 1.3).min(PI)),
                3..=6 => {
                    let e = rng.pick(&edges);
                    e * (1.0 + rng.sign() * rng.log_uniform(closest, 0.1))
                }
                7 => rng.log_uniform(1e-9, extent.clamp(2e-9, 1e-2)),
                _ => rng.uniform(0.0, PI),
            }
            .clamp(0.0, PI);
            let dist = if !dist_edges.is_empty() && rng.chance(0.25) {
                let e = rng.pick(&dist_edges);
                e * (1.0 + rng.sign() * rng.log_uniform(1e-7, 0.1))
            } else {
                rng.log_uniform(0.1, 100.0)
            }
            .clamp(0.1, 100.0);
            let phi = rng.uniform(0.0, 2.0 * PI);
            let e = [0, 1, 2].map(|i| e1[i] * phi.cos() + e2[i] * phi.sin());
            let d = offset_at(light.axis, e, theta, dist);
            let p = [0, 1, 2].map(|i| light.location[i] + d[i]);
            if f32_inputs {
                p.map(round32)
            } else {
                p
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------
// Bookkeeping: the worst error/tolerance per group, and failing samples.

struct Group {
    label: String,
    samples: u64,
    ratio: f64,
    smooth_ratio: f64,
    at: String,
    smooth_at: String,
}

struct Report {
    title: String,
    groups: Vec<Group>,
    failures: Vec<String>,
    failure_count: u64,
}

impl Report {
    fn new(title: impl Into<String>) -> Self {
        Report {
            title: title.into(),
            groups: Vec::new(),
            failures: Vec::new(),
            failure_count: 0,
        }
    }

    /// One sample: `error` against `tolerance` in `group`; `at_jump`
    /// samples are left out of the "away from jumps" figure.
    fn record(
        &mut self,
        group: &str,
        error: f64,
        tolerance: f64,
        at_jump: bool,
        context: impl FnOnce() -> String,
    ) {
        let ratio = if error == 0.0 {
            0.0
        } else if error.is_nan() || tolerance.is_nan() {
            f64::INFINITY
        } else {
            error / tolerance
        };
        let i = match self.groups.iter().position(|g| g.label == group) {
            Some(i) => i,
            None => {
                self.groups.push(Group {
                    label: group.to_string(),
                    samples: 0,
                    ratio: 0.0,
                    smooth_ratio: 0.0,
                    at: String::new(),
                    smooth_at: String::new(),
                });
                self.groups.len() - 1
            }
        };
        let g = &mut self.groups[i];
        g.samples += 1;
        let over = ratio > 1.0;
        let worst = ratio > g.ratio;
        let smooth_worst = !at_jump && ratio > g.smooth_ratio;
        if over || worst || smooth_worst {
            let text = format!(
                "{group}: error {error:e}, tolerance {tolerance:e} (ratio {ratio:.4}); {}",
                context()
            );
            if worst {
                g.ratio = ratio;
                g.at = text.clone();
            }
            if smooth_worst {
                g.smooth_ratio = ratio;
                g.smooth_at = text.clone();
            }
            if over {
                self.failure_count += 1;
                if self.failures.len() < MAX_REPORTED_FAILURES {
                    self.failures.push(text);
                }
            }
        }
    }

    /// Prints a SUMMARY line per group and fails if any sample exceeded
    /// its tolerance.
    fn finish(self) {
        for g in &self.groups {
            println!(
                "SUMMARY {} | {:<28} samples {:>8}  worst error/tolerance {:.4} ({:.4} away from jumps)",
                self.title, g.label, g.samples, g.ratio, g.smooth_ratio
            );
        }
        if let Some(g) = self
            .groups
            .iter()
            .max_by(|a, b| a.ratio.total_cmp(&b.ratio))
        {
            println!("   {} worst of all: {}", self.title, g.at);
        }
        if let Some(g) = self
            .groups
            .iter()
            .max_by(|a, b| a.smooth_ratio.total_cmp(&b.smooth_ratio))
        {
            if g.smooth_ratio < g.ratio {
                println!("   {} worst away from jumps: {}", self.title, g.smooth_at);
            }
        }
        assert!(
            self.failure_count == 0,
            "{}: {} samples over the tolerance; the first ones:\n{}",
            self.title,
            self.failure_count,
            self.failures.join("\n")
        );
    }
}

// ---------------------------------------------------------------------------
// 1. Transcriptions.

fn soa<F: Real>(points: &[[f64; 3]]) -> [Vec<F>; 3] {
    [0, 1, 2].map(|c| points.iter().map(|p| F::from_f64(p[c])).collect())
}

/// One light on `points` (exact in the light's float type): both tiers,
/// the scalar path and every kernel's batch, against the reference.
#[allow(clippy::too_many_arguments)]
fn check_light<F: Real, P: Copy>(
    case: &Case,
    reference: &RefLight,
    points: &[[f64; 3]],
    report: &mut Report,
    prefix: &str,
    make: fn(&Case, Accuracy, Option<Kernel>) -> Light<F, P>,
    point: fn([f64; 3]) -> P,
    tier: fn(Accuracy) -> Tier,
) {
    let exact: Vec<Exact> = points.iter().map(|&p| reference.at_point(p)).collect();
    let [xs, ys, zs] = soa::<F>(points);
    let mut out = vec![F::ZERO; points.len()];
    let context = |i: usize, path: &str, observed: f64| {
        let e = exact[i];
        format!(
            "{path}: observed {observed:e}, expected {:e} (cone {:e} × distance {:e}); {case:?}, point {:?}, θ {:e} rad ({:e}°), d {:e}",
            e.value,
            e.cone,
            e.distance_factor,
            points[i],
            e.theta,
            e.theta.to_degrees(),
            e.dist
        )
    };
    for accuracy in TIERS {
        let t = tier(accuracy);
        let group = format!("{prefix} {}", tier_name(accuracy));
        let bounds: Vec<(f64, bool)> = exact
            .iter()
            .map(|e| (reference.tolerance(e, &t), reference.at_jump(e.theta, &t)))
            .collect();
        let light = make(case, accuracy, None);
        for (i, &p) in points.iter().enumerate() {
            let observed = light.intensity(point(p)).to_f64();
            let (tol, jump) = bounds[i];
            let error = (observed - exact[i].value).abs();
            report.record(&group, error, tol, jump, || context(i, "scalar", observed));
        }
        for kernel in Kernel::supported() {
            let light = make(case, accuracy, Some(kernel));
            out.fill(F::from_f64(f64::NAN));
            light
                .intensity_batch(&xs, &ys, &zs, &mut out)
                .expect("equal lengths");
            let path = format!("batch {kernel:?}");
            for i in 0..points.len() {
                let observed = out[i].to_f64();
                let (tol, jump) = bounds[i];
                let error = (observed - exact[i].value).abs();
                report.record(&group, error, tol, jump, || context(i, &path, observed));
            }
        }
    }
}

const TRANSCRIPTION_LIGHTS: usize = 5000;
const MIN_POINTS: usize = 90;
const MAX_POINTS: usize = 170;

fn profile_seed(profile: Profile) -> u64 {
    0xC0_4FA7_0000 + PROFILES.iter().position(|&p| p == profile).unwrap() as u64
}

fn transcription_sweep(profile: Profile) {
    let mut report = Report::new(format!("transcription {profile:?}"));
    for f32_inputs in [true, false] {
        let mut rng = Rng::new(profile_seed(profile) ^ if f32_inputs { 0 } else { 0x64 << 32 });
        for _ in 0..TRANSCRIPTION_LIGHTS {
            let case = random_case(&mut rng, profile, f32_inputs);
            let reference = case.reference();
            let n = MIN_POINTS + rng.below(MAX_POINTS - MIN_POINTS);
            let points = random_points(&mut rng, &reference, n, f32_inputs);
            if f32_inputs {
                check_light(
                    &case,
                    &reference,
                    &points,
                    &mut report,
                    "f32",
                    light32,
                    vec3,
                    tier32,
                );
            } else {
                check_light(
                    &case,
                    &reference,
                    &points,
                    &mut report,
                    "f64",
                    light64,
                    dvec3,
                    tier64,
                );
            }
        }
    }
    report.finish();
}

macro_rules! transcription_tests {
    ($($name:ident: $profile:ident;)*) => {$(
        #[test]
        fn $name() {
            transcription_sweep(Profile::$profile);
        }
    )*};
}

transcription_tests! {
    mitsuba_matches_its_transcription: Mitsuba;
    cycles_matches_its_transcription: Cycles;
    luxcore_matches_its_transcription: LuxCore;
    pbrt_v4_matches_its_transcription: Pbrt;
    pbrt_v3_matches_its_transcription: Pbrt3;
    gltf_matches_its_transcription: Gltf;
    three_matches_its_transcription: Three;
    filament_matches_its_transcription: Filament;
    bevy_matches_its_transcription: Bevy;
    unreal_matches_its_transcription: Unreal;
    godot_matches_its_transcription: Godot;
}

// ---------------------------------------------------------------------------
// 2. The specifications' worked values.

const F32_REL: f64 = 1.0 / (1u64 << 20) as f64;

/// The tier's bound where the cone is flat and the distance fixed (on the
/// axis): `abs · D`, `D` the exact distance factor.
#[track_caller]
fn assert_within(what: &str, observed: f64, expected: f64, bound: f64) {
    assert!(
        (observed - expected).abs() <= bound,
        "{what}: observed {observed:e}, expected {expected:e} (error {:e}, allowed {bound:e})",
        (observed - expected).abs()
    );
}

#[test]
fn gltf_floor_dims_a_one_degree_cone_to_0_0232() {
    // inner = outer = 1°: cos inner − cos outer = 0 < 0.001, so
    // scale = 1000, offset = −cos(1°)·1000, and on the axis (c = 1)
    // sat((1 − cos 1°)·1000)².
    let peak = |radians: f64| {
        let x = versine(radians) * 1000.0;
        x * x
    };
    let narrow32 = 1f32.to_radians();
    let expected32 = peak(f64::from(narrow32));
    let expected64 = peak(1f64.to_radians());
    assert!(
        (expected64 - 0.0232).abs() < 1e-4,
        "the spec's figure: {expected64}"
    );
    let light = GltfSpot::new(Vec3::ZERO, Vec3::Z, narrow32, narrow32, None).unwrap();
    let one = 1f64.to_radians();
    let light64 = DGltfSpot::new(DVec3::ZERO, DVec3::Z, one, one, None).unwrap();
    for accuracy in TIERS {
        let l32 = light.with_accuracy(accuracy);
        let l64 = light64.with_accuracy(accuracy);
        let (b32, b64) = (tier32(accuracy).abs, tier64(accuracy).abs);
        for d in [1.0, 0.5, 3.0] {
            // On the axis at distance d: peak / d², so peak within abs
            // once multiplied by d².
            let p32 = f64::from(l32.intensity(Vec3::new(0.0, 0.0, d as f32)));
            assert_within("glTF 1° peak f32", p32 * d * d, expected32, b32);
            let p64 = l64.intensity(DVec3::new(0.0, 0.0, d));
            assert_within("glTF 1° peak f64", p64 * d * d, expected64, b64);
        }
    }
}

#[test]
fn godot_axis_factor_is_one_minus_rim_floor_to_the_exponent() {
    // On the axis rim = max(1e-4, 0) = 1e-4, so the cone factor is
    // 1 − 1e-4^(1/spot_attenuation); attenuation 0 and a range of 1000 at
    // d = 1 leave the window D = (1 − 1e-12)².
    let window = (1.0 - 1e-12f64).powi(2);
    for softness in [1.0f64, 0.5, 2.0, 3.75, 0.125, 10.0] {
        let expected = (1.0 - 1e-4f64.powf(1.0 / softness)) * window;
        if softness == 1.0 {
            assert!((expected - 0.9999).abs() < 1e-9);
        }
        for spot_angle in [45.0, 0.01, 90.0] {
            let l32 = GodotSpot::new(
                Vec3::ZERO,
                Vec3::X,
                spot_angle as f32,
                softness as f32,
                1000.0,
                0.0,
            )
            .unwrap();
            let l64 =
                DGodotSpot::new(DVec3::ZERO, DVec3::X, spot_angle, softness, 1000.0, 0.0).unwrap();
            for accuracy in TIERS {
                let what = format!(
                    "Godot axis, spot_attenuation {softness}, spot_angle {spot_angle}°, {}",
                    tier_name(accuracy)
                );
                let v32 = f64::from(l32.with_accuracy(accuracy).intensity(Vec3::X));
                assert_within(
                    &format!("{what}, f32"),
                    v32,
                    expected,
                    tier32(accuracy).abs * window,
                );
                let v64 = l64.with_accuracy(accuracy).intensity(DVec3::X);
                assert_within(
                    &format!("{what}, f64"),
                    v64,
                    expected,
                    tier64(accuracy).abs * window,
                );
            }
        }
    }
}

#[test]
fn three_distance_floor_is_100_within_a_tenth_for_decay_2() {
    // 1 / max(d², 0.01) = 100 for d < 0.1 (decay 2), and 1 / max(d, 0.01)
    // = 100 for d < 0.01 (decay 1); on the axis the cone is 1, so the
    // bound is abs · 100.
    let l2 = ThreeSpot::new(Vec3::ZERO, Vec3::Y, 0.5, 0.3, 2.0, 0.0).unwrap();
    let d2 = DThreeSpot::new(DVec3::ZERO, DVec3::Y, 0.5, 0.3, 2.0, 0.0).unwrap();
    for accuracy in TIERS {
        let (b32, b64) = (tier32(accuracy).abs, tier64(accuracy).abs);
        let (l2, d2) = (l2.with_accuracy(accuracy), d2.with_accuracy(accuracy));
        for d in [0.099, 0.05, 0.01, 1e-3, 1e-6, 1e-20] {
            let v32 = f64::from(l2.intensity(Vec3::new(0.0, d as f32, 0.0)));
            assert_within(
                &format!("three.js decay 2 f32 at {d}"),
                v32,
                100.0,
                b32 * 100.0,
            );
            let v64 = d2.intensity(DVec3::new(0.0, d, 0.0));
            assert_within(
                &format!("three.js decay 2 f64 at {d}"),
                v64,
                100.0,
                b64 * 100.0,
            );
        }
        // Beyond 0.1 it is 1/d² again.
        let v = d2.intensity(DVec3::new(0.0, 0.2, 0.0));
        assert_within("three.js decay 2 at 0.2", v, 25.0, b64 * 25.0);
        let l1 = DThreeSpot::new(DVec3::ZERO, DVec3::Y, 0.5, 0.3, 1.0, 0.0)
            .unwrap()
            .with_accuracy(accuracy);
        for d in [0.0099, 1e-3, 1e-9] {
            let v = l1.intensity(DVec3::new(0.0, d, 0.0));
            assert_within(&format!("three.js decay 1 at {d}"), v, 100.0, b64 * 100.0);
        }
        let v = l1.intensity(DVec3::new(0.0, 0.5, 0.0));
        assert_within("three.js decay 1 at 0.5", v, 2.0, b64 * 2.0);
    }
}

// ---------------------------------------------------------------------------
// 3. Never NaN, never infinite, never a panic.

/// Lights for the stress test: random ones and the extremes of each
/// profile, at the origin, at ordinary places and far away.
fn stress_cases(profile: Profile, f32_inputs: bool) -> Vec<Case> {
    let mut rng = Rng::new(profile_seed(profile) ^ 0x57E5);
    let mut cases: Vec<Case> = (0..12)
        .map(|_| random_case(&mut rng, profile, f32_inputs))
        .collect();
    let placements = [
        ([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 0.0], [1e-30, 0.0, 0.0]),
        ([1e6, -1e6, 3e7], [1e6 + 1.0, -1e6, 3e7 - 1.0]),
        ([-3e30, 2e30, 1e30], [-3e30, 2e30, 0.0]),
        ([1.5, -2.5, 0.25], [1.5, -2.5 + 1e-3, 0.25 + 1e-3]),
    ];
    let extremes: Vec<Params> = match profile {
        Profile::Mitsuba => vec![
            Params::Mitsuba {
                cutoff_angle: 90.0,
                beam_width: 90.0,
            },
            Params::Mitsuba {
                cutoff_angle: 0.01,
                beam_width: 0.01,
            },
            Params::Mitsuba {
                cutoff_angle: 1e-30,
                beam_width: 0.0,
            },
        ],
        Profile::Cycles => vec![
            Params::Cycles {
                spot_size: round32_down(PI),
                spot_blend: 0.0,
            },
            Params::Cycles {
                spot_size: 1e-30,
                spot_blend: 1.0,
            },
            Params::Cycles {
                spot_size: 0.0002,
                spot_blend: 1e-30,
            },
        ],
        Profile::LuxCore => vec![
            Params::LuxCore {
                cone_angle: 90.0,
                cone_delta_angle: 0.0,
            },
            Params::LuxCore {
                cone_angle: 90.0,
                cone_delta_angle: 1000.0,
            },
            Params::LuxCore {
                cone_angle: 90.0,
                cone_delta_angle: 180.0,
            },
            Params::LuxCore {
                cone_angle: 0.01,
                cone_delta_angle: 0.01,
            },
            Params::LuxCore {
                cone_angle: 1e-30,
                cone_delta_angle: 1e30,
            },
        ],
        Profile::Pbrt => vec![
            Params::Pbrt {
                cone_angle: 90.0,
                cone_delta_angle: 0.0,
            },
            Params::Pbrt {
                cone_angle: 90.0,
                cone_delta_angle: 90.0,
            },
            Params::Pbrt {
                cone_angle: 1e-30,
                cone_delta_angle: 1e-30,
            },
        ],
        Profile::Pbrt3 => vec![
            Params::Pbrt3 {
                cone_angle: 90.0,
                cone_delta_angle: 0.0,
            },
            Params::Pbrt3 {
                cone_angle: 90.0,
                cone_delta_angle: 90.0,
            },
            Params::Pbrt3 {
                cone_angle: 1e-30,
                cone_delta_angle: 0.0,
            },
        ],
        Profile::Gltf => vec![
            Params::Gltf {
                inner_cone_angle: 0.0,
                outer_cone_angle: round32_down(FRAC_PI_2),
                range: Some(1e-30),
            },
            Params::Gltf {
                inner_cone_angle: 1e-30,
                outer_cone_angle: 1e-30,
                range: None,
            },
            Params::Gltf {
                inner_cone_angle: 0.7,
                outer_cone_angle: 0.7,
                range: Some(1e30),
            },
        ],
        Profile::Three => vec![
            Params::Three {
                angle: round32_down(FRAC_PI_2),
                penumbra: 0.0,
                decay: 0.0,
                distance: 0.0,
            },
            Params::Three {
                angle: 1e-30,
                penumbra: 1.0,
                decay: 30.0,
                distance: 1e-30,
            },
            Params::Three {
                angle: 0.3,
                penumbra: 1e-30,
                decay: 1e-30,
                distance: 1e30,
            },
        ],
        Profile::Filament => vec![
            Params::Filament {
                inner: 1e30,
                outer: -1e30,
                falloff: 1e-30,
            },
            Params::Filament {
                inner: 0.0,
                outer: 0.0,
                falloff: 1e30,
            },
            Params::Filament {
                inner: -0.1,
                outer: 0.1,
                falloff: 1.0,
            },
        ],
        Profile::Bevy => vec![
            Params::Bevy {
                inner_angle: 0.0,
                outer_angle: 0.0,
                range: 1.0,
            },
            Params::Bevy {
                inner_angle: round32_down(FRAC_PI_2),
                outer_angle: round32_down(FRAC_PI_2),
                range: 1e-30,
            },
            Params::Bevy {
                inner_angle: 0.0,
                outer_angle: 1e-30,
                range: 1e30,
            },
        ],
        Profile::Unreal => vec![
            Params::Unreal {
                inner_cone_angle: 1e30,
                outer_cone_angle: -1e30,
                attenuation_radius: 1e-30,
            },
            Params::Unreal {
                inner_cone_angle: -5.0,
                outer_cone_angle: 200.0,
                attenuation_radius: 1e30,
            },
            Params::Unreal {
                inner_cone_angle: 89.0,
                outer_cone_angle: 89.0,
                attenuation_radius: 1.0,
            },
        ],
        Profile::Godot => vec![
            Params::Godot {
                spot_angle: 90.0,
                spot_attenuation: 1e-30,
                range: 1e-30,
                attenuation: 0.0,
            },
            Params::Godot {
                spot_angle: 1e-30,
                spot_attenuation: 1e30,
                range: 1e30,
                attenuation: 1e3,
            },
            Params::Godot {
                spot_angle: 30.0,
                spot_attenuation: 1.0,
                range: 5.0,
                attenuation: 30.0,
            },
        ],
    };
    for params in extremes {
        for (location, point_at) in placements {
            let params = if f32_inputs {
                round_params(params)
            } else {
                params
            };
            let r = |v: [f64; 3]| if f32_inputs { v.map(round32) } else { v };
            cases.push(Case {
                location: r(location),
                point_at: r(point_at),
                params,
            });
        }
    }
    cases
}

/// Parameters rounded to `f32` (angles with upper bounds rounded down).
fn round_params(p: Params) -> Params {
    let r = round32;
    let rd = round32_down;
    match p {
        Params::Mitsuba {
            cutoff_angle,
            beam_width,
        } => Params::Mitsuba {
            cutoff_angle: rd(cutoff_angle),
            beam_width: rd(beam_width),
        },
        Params::Cycles {
            spot_size,
            spot_blend,
        } => Params::Cycles {
            spot_size: rd(spot_size),
            spot_blend: r(spot_blend),
        },
        Params::LuxCore {
            cone_angle,
            cone_delta_angle,
        } => Params::LuxCore {
            cone_angle: rd(cone_angle),
            cone_delta_angle: r(cone_delta_angle),
        },
        Params::Pbrt {
            cone_angle,
            cone_delta_angle,
        } => Params::Pbrt {
            cone_angle: rd(cone_angle),
            cone_delta_angle: rd(cone_delta_angle),
        },
        Params::Pbrt3 {
            cone_angle,
            cone_delta_angle,
        } => Params::Pbrt3 {
            cone_angle: rd(cone_angle),
            cone_delta_angle: rd(cone_delta_angle),
        },
        Params::Gltf {
            inner_cone_angle,
            outer_cone_angle,
            range,
        } => Params::Gltf {
            inner_cone_angle: rd(inner_cone_angle),
            outer_cone_angle: rd(outer_cone_angle),
            range: range.map(r),
        },
        Params::Three {
            angle,
            penumbra,
            decay,
            distance,
        } => Params::Three {
            angle: rd(angle),
            penumbra: r(penumbra),
            decay: r(decay),
            distance: r(distance),
        },
        Params::Filament {
            inner,
            outer,
            falloff,
        } => Params::Filament {
            inner: r(inner),
            outer: r(outer),
            falloff: r(falloff),
        },
        Params::Bevy {
            inner_angle,
            outer_angle,
            range,
        } => Params::Bevy {
            inner_angle: rd(inner_angle),
            outer_angle: rd(outer_angle),
            range: r(range),
        },
        Params::Unreal {
            inner_cone_angle,
            outer_cone_angle,
            attenuation_radius,
        } => Params::Unreal {
            inner_cone_angle: r(inner_cone_angle),
            outer_cone_angle: r(outer_cone_angle),
            attenuation_radius: r(attenuation_radius),
        },
        Params::Godot {
            spot_angle,
            spot_attenuation,
            range,
            attenuation,
        } => Params::Godot {
            spot_angle: rd(spot_angle),
            spot_attenuation: r(spot_attenuation),
            range: r(range),
            attenuation: r(attenuation),
        },
    }
}

/// The stress points of a light in `f64` (the caller rounds them), each
/// with whether it is non-finite or the location itself (exactly 0 there).
fn stress_points(case: &Case, max: f64, tiny: f64) -> Vec<([f64; 3], bool)> {
    let l = case.location;
    let reference = case.reference();
    let a = reference.axis;
    let e = perpendicular(a);
    let mut pts = vec![(l, true)];
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..3 {
            let mut p = [1.0, 2.0, 3.0];
            p[i] = bad;
            pts.push((p, true));
            let mut q = l;
            q[i] = bad;
            pts.push((q, true));
        }
        pts.push(([bad; 3], true));
    }
    for p in [
        [max, max, max],
        [-max, max, -max],
        [max, 0.0, 0.0],
        [0.0, -max, 0.0],
        [0.0, 0.0, max],
        [tiny, 0.0, 0.0],
        [tiny, -tiny, tiny],
        [0.0, 0.0, tiny],
        [0.0, 0.0, 0.0],
        [0.0, 0.0, -0.0],
        [1e30, -1e30, 1e30],
    ] {
        pts.push((p, false));
    }
    // Along the axis, behind it, and close to the location.
    for s in [1e-30, 1e-10, 1e-5, 1.0, 1e5, 1e30, -1e-30, -1.0, -1e30] {
        pts.push(([0, 1, 2].map(|i| l[i] + s * a[i]), false));
        pts.push(([0, 1, 2].map(|i| l[i] + s * e[i]), false));
    }
    for i in 0..3 {
        let mut p = l;
        p[i] += tiny;
        pts.push((p, false));
        let mut q = l;
        q[i] = if q[i] == 0.0 { tiny } else { q[i].next_up() };
        pts.push((q, false));
    }
    // Exactly on the edges (as exactly as f64 places them), at several
    // distances.
    for edge in reference.edges() {
        for dist in [1e-3, 1.0, 100.0, 1e6] {
            let d = offset_at(a, e, edge, dist);
            pts.push(([0, 1, 2].map(|i| l[i] + d[i]), false));
        }
    }
    pts
}

fn check_stress<F: Real, P: Copy>(
    case: &Case,
    points: &[([f64; 3], bool)],
    make: fn(&Case, Accuracy, Option<Kernel>) -> Light<F, P>,
    point: fn([f64; 3]) -> P,
    direction_len: fn(P) -> f64,
    unit_tolerance: f64,
    failures: &mut Vec<String>,
) {
    let pts: Vec<P> = points.iter().map(|&(p, _)| point(p)).collect();
    let coords: Vec<[f64; 3]> = points.iter().map(|&(p, _)| p).collect();
    let [xs, ys, zs] = soa::<F>(&coords);
    let mut out = vec![F::ZERO; pts.len()];
    let check = |failures: &mut Vec<String>, what: &str, i: usize, v: f64| {
        let (p, zero) = points[i];
        let ok = v.is_finite() && v >= 0.0 && (!zero || v == 0.0);
        if !ok {
            failures.push(format!(
                "{what}: {v:e} at {p:?} (exactly 0 expected: {zero}); {case:?}"
            ));
        }
    };
    for accuracy in TIERS {
        let light = make(case, accuracy, None);
        for (i, &p) in pts.iter().enumerate() {
            check(failures, "intensity", i, light.intensity(p).to_f64());
            let len = direction_len(light.light_direction(p));
            let (_, zero) = points[i];
            let ok = if zero {
                len == 0.0
            } else {
                // A unit vector towards the location.
                (len - 1.0).abs() <= unit_tolerance
            };
            if !ok {
                failures.push(format!(
                    "light_direction length {len:e} at {:?}; {case:?}",
                    points[i].0
                ));
            }
        }
        for kernel in Kernel::supported() {
            let light = make(case, accuracy, Some(kernel));
            out.fill(F::from_f64(f64::NAN));
            light.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
            for (i, v) in out.iter().enumerate() {
                check(
                    failures,
                    &format!("batch {kernel:?} {}", tier_name(accuracy)),
                    i,
                    v.to_f64(),
                );
            }
            out.fill(F::from_f64(f64::NAN));
            light.intensity_points(&pts, &mut out).unwrap();
            for (i, v) in out.iter().enumerate() {
                check(
                    failures,
                    &format!("points {kernel:?} {}", tier_name(accuracy)),
                    i,
                    v.to_f64(),
                );
            }
        }
    }
}

#[test]
fn no_profile_returns_nan_or_infinity_or_panics() {
    let mut failures = Vec::new();
    let mut count = 0;
    for profile in PROFILES {
        for case in stress_cases(profile, true) {
            let points: Vec<([f64; 3], bool)> = stress_points(&case, f64::from(f32::MAX), 1e-45)
                .into_iter()
                .map(|(p, z)| (p.map(round32), z))
                .collect();
            // A point that rounds onto the location is the location.
            let points: Vec<_> = points
                .into_iter()
                .map(|(p, z)| (p, z || p == case.location))
                .collect();
            count += points.len();
            check_stress(
                &case,
                &points,
                light32,
                vec3,
                |v| f64::from(v.length()),
                1e-6,
                &mut failures,
            );
        }
        for case in stress_cases(profile, false) {
            let points: Vec<_> = stress_points(&case, f64::MAX, 5e-324)
                .into_iter()
                .map(|(p, z)| (p, z || p == case.location))
                .collect();
            count += points.len();
            check_stress(
                &case,
                &points,
                light64,
                dvec3,
                |v| v.length(),
                1e-14,
                &mut failures,
            );
        }
    }
    println!(
        "SUMMARY stress | {count} points, {} failures",
        failures.len()
    );
    assert!(
        failures.is_empty(),
        "{} non-finite, negative, non-zero or non-unit values; the first ones:\n{}",
        failures.len(),
        failures[..failures.len().min(40)].join("\n")
    );
}

// ---------------------------------------------------------------------------
// 4. Typed errors.

/// The kinds of parameter error, without their payloads.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    NonFinite,
    Negative,
    NotPositive,
    OutOfRange,
}

/// Asserts `result` is the error `kind` for `parameter` with `value`
/// (NaN matching NaN).
#[track_caller]
fn assert_err<T: std::fmt::Debug>(
    result: Result<T, Error>,
    kind: Kind,
    parameter: &str,
    value: f64,
) {
    let err = result.expect_err("an invalid parameter must be an error");
    let (k, p, v) = match err {
        Error::NonFinite { parameter, value } => (Kind::NonFinite, parameter, value),
        Error::Negative { parameter, value } => (Kind::Negative, parameter, value),
        Error::NotPositive { parameter, value } => (Kind::NotPositive, parameter, value),
        Error::OutOfRange {
            parameter, value, ..
        } => (Kind::OutOfRange, parameter, value),
        other => panic!("expected {kind:?} for {parameter} = {value}, got {other:?}"),
    };
    let same = v == value || (v.is_nan() && value.is_nan());
    assert!(
        k == kind && p == parameter && same,
        "expected {kind:?} {{ parameter: {parameter:?}, value: {value} }}, got {err:?}"
    );
}

/// `call => Kind(parameter, value);` rows: each constructor call must be
/// the error `Kind` naming `parameter` with `value` (see [`assert_err`]).
macro_rules! assert_errors {
    ($($call:expr => $kind:ident($parameter:literal, $value:expr);)*) => {
        $(assert_err($call, Kind::$kind, $parameter, $value);)*
    };
}

const L: Vec3 = Vec3::new(1.0, 2.0, 3.0);
const P: Vec3 = Vec3::new(1.0, 2.0, 0.0);
const DL: DVec3 = DVec3::new(1.0, 2.0, 3.0);
const DP: DVec3 = DVec3::new(1.0, 2.0, 0.0);
const NAN: f32 = f32::NAN;
const INF: f32 = f32::INFINITY;

#[test]
fn mitsuba_errors() {
    assert_errors! {
        MitsubaSpot::new(L, P, 0.0, 0.0) => NotPositive("cutoff_angle", 0.0);
        MitsubaSpot::new(L, P, -10.0, 0.0) => NotPositive("cutoff_angle", -10.0);
        MitsubaSpot::new(L, P, 90.5, 10.0) => OutOfRange("cutoff_angle", 90.5);
        MitsubaSpot::new(L, P, 20.0, 21.0) => OutOfRange("beam_width", 21.0);
        MitsubaSpot::new(L, P, 20.0, -1.0) => OutOfRange("beam_width", -1.0);
        MitsubaSpot::new(L, P, NAN, 1.0) => NonFinite("cutoff_angle", f64::NAN);
        MitsubaSpot::new(L, P, 20.0, INF) => NonFinite("beam_width", f64::INFINITY);
        DMitsubaSpot::new(DL, DP, 20.0, f64::NAN) => NonFinite("beam_width", f64::NAN);
        DMitsubaSpot::new(DL, DP, 90.0 + 1e-12, 1.0) => OutOfRange("cutoff_angle", 90.0 + 1e-12);
    }
    // The edges of the valid ranges are valid.
    assert!(MitsubaSpot::new(L, P, 90.0, 90.0).is_ok());
    assert!(MitsubaSpot::new(L, P, 1e-30, 0.0).is_ok());
}

#[test]
fn cycles_errors() {
    assert_errors! {
        CyclesSpot::new(L, P, 0.0, 0.5) => NotPositive("spot_size", 0.0);
        CyclesSpot::new(L, P, -1.0, 0.5) => NotPositive("spot_size", -1.0);
        CyclesSpot::new(L, P, 3.2, 0.5) => OutOfRange("spot_size", f64::from(3.2f32));
        DCyclesSpot::new(DL, DP, 3.2, 0.5) => OutOfRange("spot_size", 3.2);
        CyclesSpot::new(L, P, 1.0, 1.5) => OutOfRange("spot_blend", 1.5);
        CyclesSpot::new(L, P, 1.0, -0.25) => OutOfRange("spot_blend", -0.25);
        CyclesSpot::new(L, P, NAN, 0.5) => NonFinite("spot_size", f64::NAN);
        CyclesSpot::new(L, P, 1.0, -INF) => NonFinite("spot_blend", f64::NEG_INFINITY);
    }
    assert!(DCyclesSpot::new(DL, DP, PI, 1.0).is_ok());
    assert!(DCyclesSpot::new(DL, DP, 1.0, 0.0).is_ok());
}

#[test]
fn luxcore_errors() {
    assert_errors! {
        LuxCoreSpot::new(L, P, 0.0, 5.0) => NotPositive("cone_angle", 0.0);
        LuxCoreSpot::new(L, P, -30.0, 5.0) => NotPositive("cone_angle", -30.0);
        LuxCoreSpot::new(L, P, 91.0, 5.0) => OutOfRange("cone_angle", 91.0);
        LuxCoreSpot::new(L, P, 30.0, -5.0) => Negative("cone_delta_angle", -5.0);
        LuxCoreSpot::new(L, P, NAN, 5.0) => NonFinite("cone_angle", f64::NAN);
        DLuxCoreSpot::new(DL, DP, 30.0, f64::INFINITY) => NonFinite("cone_delta_angle", f64::INFINITY);
    }
    // A delta above the cone angle is allowed.
    assert!(LuxCoreSpot::new(L, P, 30.0, 100.0).is_ok());
}

#[test]
fn pbrt_errors() {
    assert_errors! {
        PbrtSpot::new(L, P, 0.0, 0.0) => NotPositive("cone_angle", 0.0);
        PbrtSpot::new(L, P, 95.0, 5.0) => OutOfRange("cone_angle", 95.0);
        PbrtSpot::new(L, P, 30.0, 31.0) => OutOfRange("cone_delta_angle", 31.0);
        PbrtSpot::new(L, P, 30.0, -1.0) => OutOfRange("cone_delta_angle", -1.0);
        PbrtSpot::new(L, P, 30.0, NAN) => NonFinite("cone_delta_angle", f64::NAN);
        Pbrt3Spot::new(L, P, -1.0, 0.0) => NotPositive("cone_angle", -1.0);
        Pbrt3Spot::new(L, P, 90.001, 5.0) => OutOfRange("cone_angle", f64::from(90.001f32));
        Pbrt3Spot::new(L, P, 30.0, 30.5) => OutOfRange("cone_delta_angle", 30.5);
        DPbrt3Spot::new(DL, DP, f64::NAN, 1.0) => NonFinite("cone_angle", f64::NAN);
        DPbrtSpot::new(DL, DP, 10.0, -1e-300) => OutOfRange("cone_delta_angle", -1e-300);
    }
    assert!(PbrtSpot::new(L, P, 90.0, 90.0).is_ok());
    assert!(Pbrt3Spot::new(L, P, 90.0, 0.0).is_ok());
}

#[test]
fn gltf_errors() {
    assert_errors! {
        GltfSpot::new(L, P, 0.0, 0.0, None) => NotPositive("outer_cone_angle", 0.0);
        GltfSpot::new(L, P, 0.0, -0.5, None) => NotPositive("outer_cone_angle", -0.5);
        GltfSpot::new(L, P, 0.0, 1.6, None) => OutOfRange("outer_cone_angle", f64::from(1.6f32));
        DGltfSpot::new(DL, DP, 0.0, 1.6, None) => OutOfRange("outer_cone_angle", 1.6);
        GltfSpot::new(L, P, 0.5, 0.25, None) => OutOfRange("inner_cone_angle", 0.5);
        GltfSpot::new(L, P, -0.1, 0.25, None) => OutOfRange("inner_cone_angle", f64::from(-0.1f32));
        GltfSpot::new(L, P, 0.1, 0.25, Some(0.0)) => NotPositive("range", 0.0);
        GltfSpot::new(L, P, 0.1, 0.25, Some(-2.0)) => NotPositive("range", -2.0);
        GltfSpot::new(L, P, 0.1, 0.25, Some(NAN)) => NonFinite("range", f64::NAN);
        GltfSpot::new(L, P, NAN, 0.25, None) => NonFinite("inner_cone_angle", f64::NAN);
        DGltfSpot::new(DL, DP, 0.1, f64::INFINITY, None) => NonFinite("outer_cone_angle", f64::INFINITY);
    }
    assert!(DGltfSpot::new(DL, DP, FRAC_PI_2, FRAC_PI_2, Some(1.0)).is_ok());
}

#[test]
fn three_errors() {
    assert_errors! {
        ThreeSpot::new(L, P, 0.0, 0.0, 2.0, 0.0) => NotPositive("angle", 0.0);
        ThreeSpot::new(L, P, -1.0, 0.0, 2.0, 0.0) => NotPositive("angle", -1.0);
        ThreeSpot::new(L, P, 1.6, 0.0, 2.0, 0.0) => OutOfRange("angle", f64::from(1.6f32));
        ThreeSpot::new(L, P, 1.0, 1.5, 2.0, 0.0) => OutOfRange("penumbra", 1.5);
        ThreeSpot::new(L, P, 1.0, -0.5, 2.0, 0.0) => OutOfRange("penumbra", -0.5);
        ThreeSpot::new(L, P, 1.0, 0.5, -2.0, 0.0) => Negative("decay", -2.0);
        ThreeSpot::new(L, P, 1.0, 0.5, 2.0, -1.0) => Negative("distance", -1.0);
        ThreeSpot::new(L, P, 1.0, 0.5, NAN, 0.0) => NonFinite("decay", f64::NAN);
        DThreeSpot::new(DL, DP, 1.0, 0.5, 2.0, f64::INFINITY) => NonFinite("distance", f64::INFINITY);
    }
    assert!(DThreeSpot::new(DL, DP, FRAC_PI_2, 1.0, 0.0, 0.0).is_ok());
}

#[test]
fn filament_errors() {
    assert_errors! {
        FilamentSpot::new(L, P, NAN, 0.5, 10.0) => NonFinite("inner", f64::NAN);
        FilamentSpot::new(L, P, 0.1, INF, 10.0) => NonFinite("outer", f64::INFINITY);
        FilamentSpot::new(L, P, 0.1, 0.5, 0.0) => NotPositive("falloff", 0.0);
        FilamentSpot::new(L, P, 0.1, 0.5, -3.0) => NotPositive("falloff", -3.0);
        DFilamentSpot::new(DL, DP, 0.1, 0.5, f64::NAN) => NonFinite("falloff", f64::NAN);
    }
    // Out-of-range angles are Filament's clamps, not errors.
    assert!(FilamentSpot::new(L, P, -7.0, 100.0, 1.0).is_ok());
    assert!(FilamentSpot::new(L, P, 0.0, 0.0, 1.0).is_ok());
}

#[test]
fn bevy_errors() {
    assert_errors! {
        BevySpot::new(L, P, 0.0, -0.1, 20.0) => OutOfRange("outer_angle", f64::from(-0.1f32));
        BevySpot::new(L, P, 0.0, 1.6, 20.0) => OutOfRange("outer_angle", f64::from(1.6f32));
        BevySpot::new(L, P, 0.5, 0.25, 20.0) => OutOfRange("inner_angle", 0.5);
        BevySpot::new(L, P, -0.5, 0.25, 20.0) => OutOfRange("inner_angle", -0.5);
        BevySpot::new(L, P, 0.0, 0.25, 0.0) => NotPositive("range", 0.0);
        BevySpot::new(L, P, 0.0, 0.25, -20.0) => NotPositive("range", -20.0);
        BevySpot::new(L, P, 0.0, NAN, 20.0) => NonFinite("outer_angle", f64::NAN);
        DBevySpot::new(DL, DP, f64::NAN, 0.25, 20.0) => NonFinite("inner_angle", f64::NAN);
        DBevySpot::new(DL, DP, 0.0, 0.25, f64::INFINITY) => NonFinite("range", f64::INFINITY);
    }
    assert!(BevySpot::new(L, P, 0.0, 0.0, 1.0).is_ok());
}

#[test]
fn unreal_errors() {
    assert_errors! {
        UnrealSpot::new(L, P, NAN, 45.0, 1000.0) => NonFinite("inner_cone_angle", f64::NAN);
        UnrealSpot::new(L, P, 0.0, -INF, 1000.0) => NonFinite("outer_cone_angle", f64::NEG_INFINITY);
        UnrealSpot::new(L, P, 0.0, 45.0, 0.0) => NotPositive("attenuation_radius", 0.0);
        UnrealSpot::new(L, P, 0.0, 45.0, -5.0) => NotPositive("attenuation_radius", -5.0);
        DUnrealSpot::new(DL, DP, 0.0, 45.0, f64::NAN) => NonFinite("attenuation_radius", f64::NAN);
    }
    // Out-of-range angles are Unreal's clamps, not errors.
    assert!(UnrealSpot::new(L, P, 120.0, -40.0, 10.0).is_ok());
}

#[test]
fn godot_errors() {
    assert_errors! {
        GodotSpot::new(L, P, 0.0, 1.0, 5.0, 1.0) => NotPositive("spot_angle", 0.0);
        GodotSpot::new(L, P, -45.0, 1.0, 5.0, 1.0) => NotPositive("spot_angle", -45.0);
        GodotSpot::new(L, P, 120.0, 1.0, 5.0, 1.0) => OutOfRange("spot_angle", 120.0);
        GodotSpot::new(L, P, 45.0, 0.0, 5.0, 1.0) => NotPositive("spot_attenuation", 0.0);
        GodotSpot::new(L, P, 45.0, -1.0, 5.0, 1.0) => NotPositive("spot_attenuation", -1.0);
        GodotSpot::new(L, P, 45.0, 1.0, 0.0, 1.0) => NotPositive("range", 0.0);
        GodotSpot::new(L, P, 45.0, 1.0, -5.0, 1.0) => NotPositive("range", -5.0);
        GodotSpot::new(L, P, 45.0, 1.0, 5.0, -1.0) => Negative("attenuation", -1.0);
        GodotSpot::new(L, P, 45.0, NAN, 5.0, 1.0) => NonFinite("spot_attenuation", f64::NAN);
        DGodotSpot::new(DL, DP, 45.0, 1.0, 5.0, f64::INFINITY) => NonFinite("attenuation", f64::INFINITY);
    }
    assert!(GodotSpot::new(L, P, 90.0, 1.0, 5.0, 0.0).is_ok());
}

/// Every profile: `point_at == location` is `NoAxis`, a NaN or infinite
/// coordinate is `NonFinite` naming it.
#[test]
fn every_profile_rejects_no_axis_and_non_finite_positions() {
    let mut rng = Rng::new(0xE440);
    for profile in PROFILES {
        for f32_inputs in [true, false] {
            let case = random_case(&mut rng, profile, f32_inputs);
            let same = Case {
                point_at: case.location,
                ..case
            };
            assert_eq!(
                build_result(&same, f32_inputs),
                Err(Error::NoAxis {
                    point: case.location
                }),
                "{profile:?}"
            );
            let mut bad = case;
            bad.location[1] = f64::NAN;
            assert_eq!(
                build_result(&bad, f32_inputs),
                Err(Error::NonFinite {
                    parameter: "location.y",
                    value: f64::NAN
                }),
                "{profile:?}"
            );
            let mut bad = case;
            bad.point_at[2] = f64::NEG_INFINITY;
            assert_eq!(
                build_result(&bad, f32_inputs),
                Err(Error::NonFinite {
                    parameter: "point_at.z",
                    value: f64::NEG_INFINITY
                }),
                "{profile:?}"
            );
            assert_eq!(
                build_result(&case, f32_inputs),
                Ok(()),
                "{profile:?}: {case:?}"
            );
        }
    }
}

/// Builds the case's light (`f32` or `f64`), keeping only the error.
fn build_result(case: &Case, f32_inputs: bool) -> Result<(), Error> {
    if f32_inputs {
        try_light32(case, Accuracy::Precise, None).map(drop)
    } else {
        try_light64(case, Accuracy::Precise, None).map(drop)
    }
}

#[test]
fn unsupported_kernels_are_typed_errors() {
    let light = PbrtSpot::new(L, P, 30.0, 5.0).unwrap();
    for kernel in Kernel::ALL {
        let result = light.with_kernel(kernel);
        if kernel.is_supported() {
            assert_eq!(result.map(|l| l.kernel()), Ok(kernel));
        } else {
            assert_eq!(result.map(drop), Err(Error::UnsupportedKernel { kernel }));
        }
    }
}

// ---------------------------------------------------------------------------
// 5. The renderers' fixtures.

struct FixtureCase {
    name: String,
    keys: HashMap<String, String>,
    rows: Vec<[f64; 4]>,
}

impl FixtureCase {
    fn num(&self, key: &str) -> f64 {
        self.keys[key]
            .parse()
            .unwrap_or_else(|_| panic!("{}: {key}", self.name))
    }

    fn vector(&self, key: &str) -> [f64; 3] {
        let v: Vec<f64> = self.keys[key]
            .split(',')
            .map(|c| c.parse().unwrap())
            .collect();
        [v[0], v[1], v[2]]
    }
}

/// `case <name> key=value ...` lines, each followed by rows `x y z factor`;
/// `#` lines are comments anywhere.
fn read_fixture(file: &str) -> Vec<FixtureCase> {
    let path = format!(
        "{}/tests/fixtures/compat/{file}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut cases: Vec<FixtureCase> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if let Some(rest) = line.strip_prefix("case ") {
            let mut words = rest.split_whitespace();
            let name = words.next().expect("a case name").to_string();
            let keys = words
                .map(|w| {
                    let (k, v) = w
                        .split_once('=')
                        .unwrap_or_else(|| panic!("{file}:{}: {w}", n + 1));
                    (k.to_string(), v.to_string())
                })
                .collect();
            cases.push(FixtureCase {
                name,
                keys,
                rows: Vec::new(),
            });
        } else {
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|w| {
                    w.parse()
                        .unwrap_or_else(|_| panic!("{file}:{}: {line}", n + 1))
                })
                .collect();
            assert_eq!(v.len(), 4, "{file}:{}: {line}", n + 1);
            cases
                .last_mut()
                .expect("a row before any case")
                .rows
                .push([v[0], v[1], v[2], v[3]]);
        }
    }
    assert!(
        !cases.is_empty() && cases.iter().all(|c| !c.rows.is_empty()),
        "{file}"
    );
    cases
}

/// The unit axis, the angle θ and the cosine at a point (f64).
fn geometry(location: [f64; 3], point_at: [f64; 3], x: [f64; 3]) -> ([f64; 3], Dir, f64) {
    let axis = normalized(sub(point_at, location));
    let d = sub(x, location);
    (axis, Dir::of_offset(d, axis), norm(d))
}

/// The `f32` spacing of numbers around `x` (for `x` in (0, 1]: 2^-24 in
/// [0.5, 1)).
fn f32_step(x: f64) -> f64 {
    let x = x.abs().max(f64::from(f32::MIN_POSITIVE));
    2f64.powi(x.log2().floor() as i32 - 23)
}

#[test]
fn mitsuba_matches_its_renders() {
    // Mitsuba 3 renders at the pixel centre, deterministically, but in f32:
    // it takes acos of an f32 cos θ (an error of a few 2^-24 in cos θ, so
    // 8·2^-24 / sin θ in θ) and converts its angles in f32. In the band
    // (linear in θ with slope 1/(cutoff − beam)) that allows
    //   |F·d² − f·d²| <= 8·2^-24 / (sin θ · (cutoff − beam)) + 1e-6·f·d²,
    // the band taken as far as that angle resolution reaches beyond its
    // ends (a point on the cutoff edge may read ~1e-7 instead of 0); 1e-6
    // relative elsewhere (Mitsuba's f32 1/d² and frame); at a hard edge
    // (beam == cutoff) either side within an f32 step of cos θ.
    let mut report = Report::new("fixture Mitsuba");
    for case in read_fixture("mitsuba.txt") {
        let (location, point_at) = (case.vector("location"), case.vector("point_at"));
        let (cutoff_deg, beam_deg) = (case.num("cutoff_angle"), case.num("beam_width"));
        let light =
            DMitsubaSpot::new(dvec3(location), dvec3(point_at), cutoff_deg, beam_deg).unwrap();
        let (cutoff, beam) = (cutoff_deg.to_radians(), beam_deg.to_radians());
        for &[x, y, z, f] in &case.rows {
            let p = [x, y, z];
            let (_, dir, dist) = geometry(location, point_at, p);
            let d2 = dist * dist;
            let observed = light.intensity(dvec3(p)) * d2;
            let rendered = f * d2;
            let (error, tolerance) = if beam == cutoff {
                let step = f32_step(dir.c);
                if (dir.c - cutoff.cos()).abs() <= step {
                    // Either side: dark or 1.
                    let e = rendered.abs().min((rendered - 1.0).abs());
                    (e, 1e-6)
                } else {
                    ((observed - rendered).abs(), 1e-6 * rendered.max(observed))
                }
            } else {
                let slack = 8.0 * 2f64.powi(-24) / dir.theta.sin();
                let band = dir.theta > beam - slack && dir.theta < cutoff + slack;
                let tolerance = if band {
                    slack / (cutoff - beam) + 1e-6 * rendered
                } else {
                    1e-6 * rendered.max(observed)
                };
                ((observed - rendered).abs(), tolerance)
            };
            report.record(&case.name, error, tolerance, false, || {
                format!(
                    "cone: crate {observed:e}, Mitsuba {rendered:e}; point {p:?}, θ {:e}°",
                    dir.theta.to_degrees()
                )
            });
        }
    }
    report.finish();
}

#[test]
fn cycles_matches_its_renders() {
    // Cycles renders at the pixel centre, deterministically, but computes
    // cos θ in f32: its value is the formula at some cos θ' with
    // |cos θ' − cos θ| <= 2e-7 (the fixture reports 1.82e-7 at most), plus
    // ~1e-6 relative (f32 1/d², the pixel's scale). So the crate is
    // evaluated at the point rotated (same distance) so that cos θ moves by
    // ±2e-7, and the render must lie within the range of the three values,
    // widened by 1e-6 of the crate's value (outside the band the range is
    // one value: 1e-6 relative).
    let mut report = Report::new("fixture Cycles");
    const SHIFT: f64 = 2e-7;
    let mut needed_shifts = Vec::new();
    for case in read_fixture("cycles.txt") {
        // For the record, not the verdict: the smallest shift of cos θ
        // that brings the crate within 1e-6 of the render (the factor
        // rises with cos θ, so bisection finds it).
        let mut needed_max = 0f64;
        let (location, point_at) = (case.vector("location"), case.vector("point_at"));
        let (size, blend) = (case.num("spot_size"), case.num("spot_blend"));
        let light = DCyclesSpot::new(dvec3(location), dvec3(point_at), size, blend).unwrap();
        for &[x, y, z, f] in &case.rows {
            let p = [x, y, z];
            let (axis, dir, dist) = geometry(location, point_at, p);
            let d = sub(p, location);
            let k = dot(d, axis);
            let radial = [0, 1, 2].map(|i| d[i] - k * axis[i]);
            let e = if norm(radial) > 0.0 {
                normalized(radial)
            } else {
                perpendicular(axis)
            };
            let at = |c: f64| {
                let theta = c.clamp(-1.0, 1.0).acos();
                let o = offset_at(axis, e, theta, dist);
                light.intensity(DVec3::new(
                    location[0] + o[0],
                    location[1] + o[1],
                    location[2] + o[2],
                ))
            };
            let here = light.intensity(dvec3(p));
            let (a, b) = (at(dir.c - SHIFT), at(dir.c + SHIFT));
            let (lo, hi) = (here.min(a).min(b), here.max(a).max(b));
            let slack = 1e-6 * here;
            let (error, tolerance) = if f >= here {
                (f - here, hi - here + slack)
            } else {
                (here - f, here - lo + slack)
            };
            report.record(&case.name, error, tolerance, false, || {
                format!(
                    "crate {here:e} (range {lo:e}..{hi:e} over cos θ ± {SHIFT:e}), Cycles {f:e}; point {p:?}, θ {:e}°",
                    dir.theta.to_degrees()
                )
            });
            let close = |v: f64| (f - v).abs() <= 1e-6 * v.max(f);
            let needed = if close(here) {
                0.0
            } else {
                let sign = if f > here { 1.0 } else { -1.0 };
                let reached = |s: f64| {
                    let v = at(dir.c + sign * s);
                    close(v) || sign * (v - f) >= 0.0
                };
                let (mut lo_s, mut hi_s) = (0.0, 1e-5);
                if reached(hi_s) {
                    for _ in 0..60 {
                        let mid = 0.5 * (lo_s + hi_s);
                        if reached(mid) {
                            hi_s = mid;
                        } else {
                            lo_s = mid;
                        }
                    }
                    hi_s
                } else {
                    f64::INFINITY
                }
            };
            needed_max = needed_max.max(needed);
        }
        needed_shifts.push((case.name.clone(), needed_max));
    }
    for (name, needed) in needed_shifts {
        println!(
            "SUMMARY fixture Cycles | {name:<28} largest cos θ shift needed {needed:.3e} (allowed {SHIFT:e})"
        );
    }
    report.finish();
}

#[test]
fn luxcore_matches_its_renders() {
    // LuxCore's pixels are averages over the pixel square (256 stratified
    // samples, a box filter of one pixel), divided by the surface cosine
    // NL at the centre. The crate is averaged the same way: F(X)·NL(X) /
    // NL(centre) over a 64×64 midpoint sub-grid (256×256 for the hard
    // edge and the thin band, where the band is a pixel or less wide),
    // NL(X) = light.z / |L − X| for the plane z = 0. Tolerances, from the
    // render-to-render noise the fixture's comments report (spp 256 against
    // spp 144) and LuxCore's f32 arithmetic (it also raises the shading
    // point by 1e-5, ~2e-5 relative at these heights):
    // - pixels wholly inside the inner cone: 3e-4 relative;
    // - pixels wholly outside the cone: exactly 0;
    // - pixels in or across a band: 3e-3 of the case's largest factor,
    //   1.5e-2 for thin_band (noise 1.2e-2), 4e-2 for hard_edge (noise
    //   3.2e-2), where the average over the pixel is all there is.
    let mut report = Report::new("fixture LuxCore");
    for case in read_fixture("luxcore.txt") {
        let (location, point_at) = (case.vector("location"), case.vector("point_at"));
        let (cone, delta) = (case.num("coneangle"), case.num("conedeltaangle"));
        let pixel = case.num("pixel");
        let light = DLuxCoreSpot::new(dvec3(location), dvec3(point_at), cone, delta).unwrap();
        let fine = case.name.starts_with("hard_edge") || case.name.starts_with("thin_band");
        let n = if fine { 256 } else { 64 };
        let band_tolerance = if case.name.starts_with("hard_edge") {
            4e-2
        } else if case.name.starts_with("thin_band") {
            1.5e-2
        } else {
            3e-3
        };
        let peak = case.rows.iter().map(|r| r[3]).fold(0.0, f64::max);
        // LuxCore's regions, in f64: outside (c < cos cone), inside
        // (c > cos(cone − delta)), band between.
        let v_total = versine(cone.to_radians());
        let v_start = versine((cone - delta).to_radians());
        let region = |x: [f64; 3]| -> i32 {
            let (_, dir, _) = geometry(location, point_at, x);
            if dir.u > v_total || dir.c <= 0.0 {
                0
            } else if dir.u < v_start {
                2
            } else {
                1
            }
        };
        let nl = |x: [f64; 3]| location[2] / norm(sub(location, x));
        for &[x, y, z, f] in &case.rows {
            let centre = [x, y, z];
            let mut sum = 0.0;
            let (mut outside, mut inside, mut total) = (0usize, 0usize, 0usize);
            let mut classify = |p: [f64; 3]| {
                match region(p) {
                    0 => outside += 1,
                    2 => inside += 1,
                    _ => {}
                }
                total += 1;
            };
            for i in 0..n {
                for j in 0..n {
                    let p = [
                        x - 0.5 * pixel + (i as f64 + 0.5) * pixel / n as f64,
                        y - 0.5 * pixel + (j as f64 + 0.5) * pixel / n as f64,
                        z,
                    ];
                    sum += light.intensity(dvec3(p)) * nl(p);
                    classify(p);
                }
            }
            // The square's corners and edge midpoints, for the class.
            for (sx, sy) in [
                (-1, -1),
                (-1, 0),
                (-1, 1),
                (0, -1),
                (0, 1),
                (1, -1),
                (1, 0),
                (1, 1),
            ] {
                classify([x + 0.5 * pixel * sx as f64, y + 0.5 * pixel * sy as f64, z]);
            }
            let average = sum / (n * n) as f64 / nl(centre);
            let (class, error, tolerance) = if outside == total {
                ("outside", f.abs() + average.abs(), 0.0)
            } else if inside == total {
                ("inside", (f - average).abs(), 3e-4 * average)
            } else {
                ("band", (f - average).abs(), band_tolerance * peak)
            };
            let group = format!("{} {class}", case.name);
            report.record(&group, error, tolerance, false, || {
                format!("crate's pixel average {average:e}, LuxCore {f:e}; pixel centre {centre:?}")
            });
        }
    }
    report.finish();
}

// ---------------------------------------------------------------------------
// 6. Batch against scalar.

#[test]
fn batch_equals_scalar_within_2_pow_minus_20() {
    // In the Precise tier the crate promises its scalar and batch calls
    // agree within 2^-20 (of the attenuation, for its own lights); here
    // 2^-20 relative: of the scalar value, or of the factor's scale where
    // the value is smaller (the exact distance factor times max(1, exact
    // cone factor)), so that a band's tail is not held to a relative bound
    // of its own tiny value. `intensity_points` must equal
    // `intensity_batch` bit for bit.
    //
    // Mitsuba is the exception, and documented as one: its cone is linear
    // in the angle, which the scalar path and the vector kernels take from
    // the same arcsine polynomial evaluated in different orders (Estrin's
    // scheme, unfused; second-order Horner, fused on AVX2/AVX-512). The
    // angles agree to the tier's angle slack, but a band only a few
    // hundredths of a degree wide multiplies that by its slope 1/(cutoff −
    // beam), so Mitsuba's two paths are held to the tier's bound against
    // the exact value (its spread term is exactly that slope times the
    // slack), not to 2^-20.
    const LIGHTS: usize = 300;
    let mut report = Report::new("batch vs scalar f32 Precise");
    let mut rng = Rng::new(0xBA7C_0001);
    let kernels: Vec<Kernel> = Kernel::supported().collect();
    for profile in PROFILES {
        for _ in 0..LIGHTS {
            let case = random_case(&mut rng, profile, true);
            let reference = case.reference();
            let n = MIN_POINTS + rng.below(MAX_POINTS - MIN_POINTS);
            let points = random_points(&mut rng, &reference, n, true);
            let exact: Vec<Exact> = points.iter().map(|&p| reference.at_point(p)).collect();
            let [xs, ys, zs] = soa::<f32>(&points);
            let scalar_light = light32(&case, Accuracy::Precise, None);
            let scalar: Vec<f32> = points
                .iter()
                .map(|&p| scalar_light.intensity(vec3(p)))
                .collect();
            let pts: Vec<Vec3> = points.iter().map(|&p| vec3(p)).collect();
            let mut out = vec![0f32; n];
            let mut via_points = vec![0f32; n];
            for &kernel in &kernels {
                let light = light32(&case, Accuracy::Precise, Some(kernel));
                out.fill(f32::NAN);
                light.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
                via_points.fill(f32::NAN);
                light.intensity_points(&pts, &mut via_points).unwrap();
                let group = format!("{profile:?} {kernel:?}");
                for i in 0..n {
                    // Relative to the value, or to the factor's scale
                    // where the value is small.
                    let scale = (exact[i].distance_factor * exact[i].cone.max(1.0))
                        .max(f64::from(scalar[i].abs()));
                    let error = (f64::from(out[i]) - f64::from(scalar[i])).abs();
                    let jump = reference.at_jump(exact[i].theta, &F32_PRECISE);
                    let bound = if profile == Profile::Mitsuba {
                        reference.tolerance(&exact[i], &F32_PRECISE)
                    } else {
                        F32_REL * scale
                    };
                    report.record(&group, error, bound, jump, || {
                        format!(
                            "batch {:e}, scalar {:e}; {case:?}, point {:?}, θ {:e}°",
                            out[i],
                            scalar[i],
                            points[i],
                            exact[i].theta.to_degrees()
                        )
                    });
                    assert_eq!(
                        out[i].to_bits(),
                        via_points[i].to_bits(),
                        "intensity_points differs from intensity_batch on {kernel:?}: {case:?}, point {:?}",
                        points[i]
                    );
                }
            }
        }
    }
    report.finish();
}
