//! Cylinder lights, point lights and distance fade: accuracy against an
//! independent `f64` reference written from SEMANTICS.md (not the crate's
//! code), on every kernel and the scalar path, and the properties the
//! issue asks for.
//!
//! The tolerance is the one the crate documents (see `CylinderLight`): the
//! tiers' constants `abs`, `rel`, `ang` (the spotlight's absolute error,
//! relative and absolute angle slack), with the error allowed
//! `abs · max(1, f) + spread`, `f` being the exact fade factor at the point
//! (the profile is computed to `abs` and then multiplied by the factor; it
//! is flushed to 0 below 2^-64, which the inverse-power factor, up to 2^64,
//! can scale up), and `spread` the largest change of the exact attenuation
//! `A` when
//! - a cylinder's `w = ρ/falloff` moves by up to `w·rel + (|d|/falloff)·ang`,
//! - a spot's angle θ moves by up to `θ·rel + ang` (as for spotlights),
//! - the fade distance `D` (`k` for cylinders, `|d|` otherwise) moves by up
//!   to `|D|·rel + |d|·ang`,
//!
//! either way, `d` being the offset from the light. Run with
//! `--nocapture` to see the worst error/tolerance ratio per tier and light.

mod common;
#[path = "common/fade.rs"]
mod fade;
#[path = "common/sweep.rs"]
mod sweep;

use common::{Tier, F32_FAST, F32_PRECISE, F64_FAST, F64_PRECISE};
use fade::{
    perpendicular, scaled_scene_cases, sub, sweep_cases, unit, Axis, Light32, Shape, Spec,
    F32_FAST_SEED, F32_PRECISE_SEED, INVERSE_POWER_CAP, SCALED_F32_EXPONENTS, SCALED_F64_EXPONENTS,
};
use proptest::prelude::*;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    Accuracy, CylinderLight, DCylinderLight, DPointLight, DSpotLight, Error, FadeRule, Kernel,
    PointLight, SpotLight,
};

// The references (`RefCylinder`, `RefFadedSpot`, `RefPoint`, their
// tolerances), the light descriptions (`Spec`) and the seeded sweep's
// generators are in `tests/common/fade.rs`, shared with the GPU tests.

// --- the seeded sweep ----------------------------------------------------------

/// The worst error/tolerance ratio seen, with its case.
#[derive(Default)]
struct Worst {
    ratio: f64,
    error: f64,
    tolerance: f64,
    case: String,
    count: usize,
}

impl Worst {
    fn add(&mut self, ours: f64, exact: f64, tolerance: f64, case: impl FnOnce() -> String) {
        let error = (ours - exact).abs();
        // NaN must fail.
        let ratio = if error.is_nan() {
            f64::INFINITY
        } else {
            error / tolerance
        };
        self.count += 1;
        if self.count == 1 || ratio > self.ratio {
            *self = Worst {
                ratio,
                error,
                tolerance,
                case: case(),
                count: self.count,
            };
        }
    }
}

/// Evaluates `spec` at `points` on every supported kernel (batch) and the
/// scalar path, in its width, and records error/tolerance against the
/// reference.
/// The light and the points are given to the crate scaled by `scale`, a
/// power of two (exact, and the models are scale-invariant but for the
/// inverse-power fade), and compared with the reference at the unscaled
/// ones, which stays clear of overflow.
fn sweep_one(
    spec: &Spec,
    f32_width: bool,
    points: &[[f64; 3]],
    tier: &Tier,
    worst: &mut std::collections::BTreeMap<String, Worst>,
    scale: f64,
) {
    let spec = if f32_width {
        spec.rounded_to_f32()
    } else {
        *spec
    };
    // The points the light is given, and the reference at exactly those.
    let points: Vec<[f64; 3]> = if f32_width {
        points
            .iter()
            .map(|p| p.map(|c| f64::from(c as f32)))
            .collect()
    } else {
        points.to_vec()
    };
    let reference = spec.reference();
    let exact: Vec<(f64, f64)> = points
        .iter()
        .map(|&p| (reference.at(p), reference.tolerance(p, tier)))
        .collect();
    let entry = worst.entry(spec.kind()).or_default();
    let spec = spec.scaled(scale);
    let points: Vec<[f64; 3]> = points.iter().map(|p| p.map(|c| c * scale)).collect();
    for kernel in Kernel::supported() {
        let values: Vec<(String, Vec<f64>)> = if f32_width {
            let light = spec.light32(kernel);
            let pts: Vec<Vec3> = points
                .iter()
                .map(|p| DVec3::from_array(*p).as_vec3())
                .collect();
            let mut out = vec![f32::NAN; pts.len()];
            light.intensity_points(&pts, &mut out).unwrap();
            let scalar = pts.iter().map(|&p| f64::from(light.intensity(p))).collect();
            vec![
                (
                    format!("{kernel:?}"),
                    out.into_iter().map(f64::from).collect(),
                ),
                ("scalar".to_string(), scalar),
            ]
        } else {
            let light = spec.light64(kernel);
            let pts: Vec<DVec3> = points.iter().map(|p| DVec3::from_array(*p)).collect();
            let mut out = vec![f64::NAN; pts.len()];
            light.intensity_points(&pts, &mut out).unwrap();
            let scalar = pts.iter().map(|&p| light.intensity(p)).collect();
            vec![(format!("{kernel:?}"), out), ("scalar".to_string(), scalar)]
        };
        for (path, vals) in values {
            for (i, &ours) in vals.iter().enumerate() {
                let (e, tol) = exact[i];
                entry.add(ours, e, tol, || {
                    format!(
                        "{path}: {spec:?} at {:?}: got {ours:e}, exact {e:e}",
                        points[i]
                    )
                });
            }
        }
    }
}

/// The lights and points of `fade::sweep_cases`: random lights, each
/// followed by a point light with the same fade.
fn sweep(name: &str, tier: &Tier, f32_width: bool, accuracy: Accuracy, seed: u64) {
    let mut worst = std::collections::BTreeMap::new();
    for (spec, points) in sweep_cases(seed, accuracy) {
        sweep_one(&spec, f32_width, &points, tier, &mut worst, 1.0);
    }
    let mut failed = Vec::new();
    for (kind, w) in &worst {
        eprintln!(
            "{name} {kind:<22}: worst error/tolerance {:.3} (error {:.3e}, tolerance {:.3e}) over {} values",
            w.ratio, w.error, w.tolerance, w.count
        );
        if w.ratio.is_nan() || w.ratio > 1.0 {
            failed.push(format!("{kind}: {}", w.case));
        }
    }
    assert!(
        failed.is_empty(),
        "{name}: beyond the bound:\n{}",
        failed.join("\n")
    );
}

#[test]
fn f32_precise_is_within_its_bound_on_every_kernel() {
    sweep(
        "f32 precise",
        &F32_PRECISE,
        true,
        Accuracy::Precise,
        F32_PRECISE_SEED,
    );
}

#[test]
fn f32_fast_is_within_its_bound_on_every_kernel() {
    sweep("f32 fast", &F32_FAST, true, Accuracy::Fast, F32_FAST_SEED);
}

#[test]
fn f64_precise_is_within_its_bound_on_every_kernel() {
    sweep(
        "f64 precise",
        &F64_PRECISE,
        false,
        Accuracy::Precise,
        0x5eed_0003,
    );
}

#[test]
fn f64_fast_is_within_its_bound_on_every_kernel() {
    sweep("f64 fast", &F64_FAST, false, Accuracy::Fast, 0x5eed_0004);
}

#[test]
fn robust_path_keeps_the_bound_for_huge_and_tiny_scenes() {
    // The same configurations scaled by powers of two, far outside the
    // fast paths' ranges (and cylinder falloffs outside the fast range):
    // everything but the inverse-power fade (left out) and POV-Ray's
    // absolute 1e-10 threshold of the classic fade is scale-invariant, so
    // the unscaled reference holds exactly.
    // The lights and points: `fade::scaled_scene_cases`.
    let mut worst = std::collections::BTreeMap::new();
    for (spec, points) in scaled_scene_cases() {
        for (f32_width, exponents) in [(true, SCALED_F32_EXPONENTS), (false, SCALED_F64_EXPONENTS)]
        {
            for e in exponents {
                let tier = if f32_width {
                    &F32_PRECISE
                } else {
                    &F64_PRECISE
                };
                let scale = 2f64.powi(e);
                let spec = spec.fade_at_scale(scale);
                sweep_one(&spec, f32_width, &points, tier, &mut worst, scale);
            }
        }
    }
    let failed: Vec<String> = worst
        .iter()
        .inspect(|(kind, w)| {
            eprintln!(
                "scaled scenes {kind:<22}: worst error/tolerance {:.3} over {} values",
                w.ratio, w.count
            )
        })
        .filter(|(_, w)| w.ratio.is_nan() || w.ratio > 1.0)
        .map(|(kind, w)| format!("{kind}: {}", w.case))
        .collect();
    assert!(
        failed.is_empty(),
        "beyond the bound:\n{}",
        failed.join("\n")
    );
}

// --- exact values and edge cases ------------------------------------------------

#[test]
fn cylinder_edge_cases_follow_semantics() {
    let at = |l: &CylinderLight, x: f32, y: f32, z: f32| l.intensity(Vec3::new(x, y, z));
    // R == F: a hard edge at the falloff; t = 2 inside.
    let hard = CylinderLight::new(Vec3::ZERO, Vec3::Z, 2.0, 2.0, 2.0).unwrap();
    assert_eq!(at(&hard, 1.0, 0.0, 5.0), 0.25); // (1 − 1/2)²
    assert!(at(&hard, 1.999, 0.0, 5.0) > 0.0);
    assert_eq!(at(&hard, 2.0, 0.0, 5.0), 0.0);
    // R > F: the same as R == F (the falloff decides).
    let wide = CylinderLight::new(Vec3::ZERO, Vec3::Z, 3.0, 2.0, 2.0).unwrap();
    for x in [0.0, 0.5, 1.0, 1.5, 1.999, 2.0, 2.5] {
        assert_eq!(at(&wide, x, 0.0, 5.0), at(&hard, x, 0.0, 5.0), "x = {x}");
    }
    // R = 0 and R < 0: no band, only (1 − ρ/F)^t.
    for r in [0.0, -1.0] {
        let plain = CylinderLight::new(Vec3::ZERO, Vec3::Z, r, 2.0, 1.0).unwrap();
        assert_eq!(at(&plain, 0.5, 0.0, 5.0), 0.75);
        assert_eq!(at(&plain, 1.5, 0.0, 5.0), 0.25);
    }
    // Behind the light's plane, on it, and at the location: 0.
    let light = CylinderLight::new(Vec3::ZERO, Vec3::Z, 1.0, 2.0, 0.0).unwrap();
    assert_eq!(at(&light, 0.0, 0.0, -1e-3), 0.0);
    assert_eq!(at(&light, 0.5, 0.0, 0.0), 0.0);
    assert_eq!(at(&light, 0.0, 0.0, 0.0), 0.0);
    assert_eq!(at(&light, 0.0, 0.0, 1e-30), 1.0);
    // Far along the axis nothing changes.
    assert_eq!(at(&light, 0.5, 0.0, 1e6), 1.0);
}

#[test]
fn fade_rules_differ_only_at_zero_fade_distance() {
    let p = DVec3::new(0.0, 0.0, 4.0);
    let with = |d0: f64, n: f64, rule| {
        DPointLight::builder(DVec3::ZERO)
            .fade(d0, n)
            .fade_rule(rule)
            .build()
            .unwrap()
            .intensity(p)
    };
    for rule in [FadeRule::PovRay37, FadeRule::PovRay38] {
        assert!((with(2.0, 2.0, rule) - 2.0 / 5.0).abs() < 1e-15);
        assert_eq!(with(4.0, 3.0, rule), 1.0);
        assert_eq!(with(2.0, 0.0, rule), 1.0);
        // POV-Ray's threshold: a positive fade_distance up to 1e-10 fades
        // nothing, under either rule.
        assert_eq!(with(1e-11, 2.0, rule), 1.0);
    }
    assert_eq!(with(0.0, 2.0, FadeRule::PovRay37), 1.0);
    assert_eq!(with(0.0, 2.0, FadeRule::PovRay38), 1.0 / 16.0);
    assert_eq!(FadeRule::default(), FadeRule::PovRay38);
}

#[test]
fn inverse_power_fade_is_capped_and_zero_at_the_location() {
    // D^(−n) up to the cap, the cap from there on, 0 at the location.
    let x = 1e-5_f32;
    for n in [0.5_f32, 2.0, 7.0] {
        let light = PointLight::builder(Vec3::ZERO)
            .fade(0.0, n)
            .build()
            .unwrap();
        let exact = f64::from(x).powf(-f64::from(n)).min(INVERSE_POWER_CAP);
        let ours = f64::from(light.intensity(Vec3::new(x, 0.0, 0.0)));
        assert!(
            (ours - exact).abs() <= exact * 1e-6,
            "n = {n}: {ours} vs {exact}"
        );
        let tiny = Vec3::new(0.0, f32::MIN_POSITIVE / 8.0, 0.0); // subnormal
        assert_eq!(
            f64::from(light.intensity(tiny)),
            f64::from(f32::MIN_POSITIVE / 8.0)
                .powf(-f64::from(n))
                .min(INVERSE_POWER_CAP)
        );
        assert_eq!(light.intensity(Vec3::ZERO), 0.0);
    }
    let light = DPointLight::builder(DVec3::ZERO)
        .fade(0.0, 2.0)
        .build()
        .unwrap();
    assert_eq!(
        light.intensity(DVec3::new(0.0, 5e-324, 0.0)),
        INVERSE_POWER_CAP
    );
    assert_eq!(
        light.intensity(DVec3::new(0.0, 2f64.powi(-32), 0.0)),
        INVERSE_POWER_CAP
    );
    assert_eq!(
        light.intensity(DVec3::new(0.0, 2f64.powi(-16), 0.0)),
        2f64.powi(32)
    );
}

#[test]
fn invalid_parameters_are_typed_errors() {
    let neg = |parameter, value| Error::Negative { parameter, value };
    let nonfinite = |parameter, value| Error::NonFinite { parameter, value };
    for (d0, n, expected) in [
        (-1.0, 2.0, neg("fade_distance", -1.0)),
        (1.0, -2.0, neg("fade_power", -2.0)),
        (f64::NAN, 2.0, nonfinite("fade_distance", f64::NAN)),
        (1.0, f64::INFINITY, nonfinite("fade_power", f64::INFINITY)),
    ] {
        let p = DPointLight::builder(DVec3::ZERO)
            .fade(d0, n)
            .build()
            .unwrap_err();
        let s = DSpotLight::builder(DVec3::ZERO, DVec3::Z)
            .fade(d0, n)
            .build()
            .unwrap_err();
        let c = DCylinderLight::builder(DVec3::ZERO, DVec3::Z)
            .fade(d0, n)
            .build()
            .unwrap_err();
        let c32 = CylinderLight::builder(Vec3::ZERO, Vec3::Z)
            .fade(d0 as f32, n as f32)
            .build()
            .unwrap_err();
        assert_eq!((p, s, c, c32), (expected, expected, expected, expected));
    }
    let cylinder = |r: f64, f: f64, t: f64| DCylinderLight::new(DVec3::ZERO, DVec3::Z, r, f, t);
    assert_eq!(
        cylinder(0.5, 0.0, 0.0).unwrap_err(),
        Error::NotPositive {
            parameter: "falloff",
            value: 0.0
        }
    );
    assert_eq!(
        cylinder(0.5, -1.0, 0.0).unwrap_err(),
        Error::NotPositive {
            parameter: "falloff",
            value: -1.0
        }
    );
    assert_eq!(
        cylinder(0.5, f64::NAN, 0.0).unwrap_err(),
        nonfinite("falloff", f64::NAN)
    );
    assert_eq!(
        cylinder(f64::INFINITY, 1.0, 0.0).unwrap_err(),
        nonfinite("radius", f64::INFINITY)
    );
    assert_eq!(
        cylinder(0.5, 1.0, -1.0).unwrap_err(),
        neg("tightness", -1.0)
    );
    assert_eq!(
        DCylinderLight::new(DVec3::ONE, DVec3::ONE, 0.5, 1.0, 0.0).unwrap_err(),
        Error::NoAxis { point: [1.0; 3] }
    );
    assert_eq!(
        PointLight::new(Vec3::new(0.0, f32::NAN, 0.0)).unwrap_err(),
        nonfinite("location.y", f64::NAN)
    );
    assert_eq!(
        Error::NotPositive {
            parameter: "falloff",
            value: 0.0
        }
        .to_string(),
        "falloff must be > 0, got 0"
    );
}

#[test]
fn builders_default_to_povray() {
    let c = CylinderLight::builder(Vec3::ZERO, Vec3::X).build().unwrap();
    assert_eq!((c.radius(), c.falloff(), c.tightness()), (0.75, 1.0, 0.0));
    assert_eq!(
        (c.fade_distance(), c.fade_power(), c.fade_rule()),
        (0.0, 0.0, FadeRule::PovRay38)
    );
    assert_eq!(c.accuracy(), Accuracy::Precise);
    assert_eq!(c.kernel(), Kernel::best());
    assert_eq!(c.axis(), Vec3::X);
    let p = DPointLight::new(DVec3::new(1.0, 2.0, 3.0)).unwrap();
    assert_eq!(p.location(), DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(p.intensity(DVec3::new(1e9, -5.0, 0.0)), 1.0);
    assert_eq!(p.intensity(DVec3::new(f64::NAN, 0.0, 0.0)), 0.0);
}

#[test]
fn batch_calls_check_lengths_for_every_light() {
    let lights: Vec<Light32> = vec![
        Box::new(CylinderLight::builder(Vec3::ZERO, Vec3::Z).build().unwrap()),
        Box::new(PointLight::new(Vec3::ZERO).unwrap()),
        Box::new(SpotLight::builder(Vec3::ZERO, Vec3::Z).build().unwrap()),
    ];
    for light in &lights {
        let mut out = [7.0_f32; 3];
        let err = light
            .intensity_batch(&[0.0; 3], &[0.0; 2], &[0.0; 3], &mut out)
            .unwrap_err();
        assert_eq!(
            err,
            Error::LengthMismatch {
                parameter: "ys",
                expected: 3,
                found: 2
            }
        );
        assert_eq!(out, [7.0; 3]);
        let err = light.intensity_points(&[Vec3::Z; 4], &mut out).unwrap_err();
        assert_eq!(
            err,
            Error::LengthMismatch {
                parameter: "out",
                expected: 4,
                found: 3
            }
        );
    }
}

// --- properties ----------------------------------------------------------------

/// Dyadic values with a few bits, so that sums of them are exact in f32.
fn grid(limit: f64) -> impl Strategy<Value = f64> {
    (-(limit * 64.0) as i32..=(limit * 64.0) as i32).prop_map(|i| f64::from(i) / 64.0)
}

/// One of ±x, ±y, ±z: an axis exact in every width.
fn exact_axis() -> impl Strategy<Value = [f64; 3]> {
    (0usize..3, prop::bool::ANY).prop_map(|(i, negative)| {
        let mut a = [0.0; 3];
        a[i] = if negative { -1.0 } else { 1.0 };
        a
    })
}

fn fade_params() -> impl Strategy<Value = (f64, f64, FadeRule)> {
    (
        prop_oneof![Just(0.0), 0.1f64..50.0],
        prop_oneof![Just(0.0), 0.05f64..4.0, Just(1.0), Just(2.0)],
        prop_oneof![Just(FadeRule::PovRay38), Just(FadeRule::PovRay37)],
    )
}

fn accuracy() -> impl Strategy<Value = Accuracy> {
    prop_oneof![Just(Accuracy::Precise), Just(Accuracy::Fast)]
}

fn cylinder_shape() -> impl Strategy<Value = Shape> {
    (
        0.05f64..20.0,
        -0.5f64..1.6,
        prop_oneof![Just(0.0), 0.0f64..8.0, Just(2.0), Just(3.0)],
    )
        .prop_map(|(falloff, r, tightness)| {
            Shape::Cylinder(Axis {
                radius: falloff * r,
                falloff,
                tightness,
            })
        })
}

/// The values of `light` at `points` on the scalar path and every
/// kernel's batch.
fn all_paths32(spec: &Spec, points: &[Vec3]) -> Vec<(String, Vec<f32>)> {
    let mut paths = Vec::new();
    for kernel in Kernel::supported() {
        let light = spec.light32(kernel);
        let mut out = vec![f32::NAN; points.len()];
        light.intensity_points(points, &mut out).unwrap();
        paths.push((format!("{kernel:?}"), out));
    }
    let light = spec.light32(Kernel::Portable);
    paths.push((
        "scalar".into(),
        points.iter().map(|&p| light.intensity(p)).collect(),
    ));
    paths
}

const CASES: u32 = 192;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    /// Points at the same distance along the axis, further and further
    /// from it (with non-negative components across the axis, so that the
    /// f32 offsets grow too): the intensity never goes up, on any path.
    /// The one allowance is two units in the last place: the band's cubic
    /// `s²(3 − 2s)` can round up by one where it is flat near its top
    /// (seen at s ≈ 0.99999, 6e-8), and the fade's product rounds once more.
    #[test]
    fn cylinder_intensity_never_increases_away_from_axis(
        shape in cylinder_shape(),
        location in [grid(20.0), grid(20.0), grid(20.0)],
        axis in exact_axis(),
        (fade_distance, fade_power, rule) in fade_params(),
        accuracy in accuracy(),
        k_over_falloff in 0.01f64..40.0,
        across in (0.0f64..1.0, 0.0f64..1.0),
        steps in prop::collection::vec(0.0f64..1.3, 2..40),
    ) {
        let Shape::Cylinder(Axis { falloff, .. }) = shape else { unreachable!() };
        let point_at = [0, 1, 2].map(|i| location[i] + axis[i]);
        let spec = Spec { shape, location, point_at, fade_distance, fade_power, rule, accuracy }
            .rounded_to_f32();
        // Two directions across the axis, both components >= 0.
        let (j, l) = match axis.iter().position(|&c| c != 0.0).unwrap() {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        let mut steps = steps;
        steps.sort_by(f64::total_cmp);
        let k = k_over_falloff * falloff;
        let points: Vec<Vec3> = steps
            .iter()
            .map(|&s| {
                let mut p = [0, 1, 2].map(|i| location[i] + axis[i] * k);
                p[j] += s * falloff * across.0;
                p[l] += s * falloff * across.1;
                DVec3::from_array(p).as_vec3()
            })
            .collect();
        for (path, values) in all_paths32(&spec, &points) {
            for pair in values.windows(2) {
                prop_assert!(
                    pair[1] <= pair[0].next_up().next_up(),
                    "{path}: {spec:?}: {} after {} ({points:?})", pair[1], pair[0]
                );
            }
        }
    }

    /// Along a ray from a point light (any fade, either rule, either
    /// tier), and along the axis of spot and cylinder lights where the
    /// cone or profile stays the same: the intensity never goes up.
    #[test]
    fn fade_never_increases_with_distance(
        location in [grid(20.0), grid(20.0), grid(20.0)],
        direction in [0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0],
        axis in exact_axis(),
        (fade_distance, fade_power, rule) in fade_params(),
        accuracy in accuracy(),
        mut distances in prop::collection::vec((-3.0f64..3.0).prop_map(|e| 10f64.powf(e)), 2..40),
    ) {
        distances.sort_by(f64::total_cmp);
        let base = Spec {
            shape: Shape::Point,
            location,
            point_at: [0, 1, 2].map(|i| location[i] + axis[i]),
            fade_distance,
            fade_power,
            rule,
            accuracy,
        };
        let along = |dir: [f64; 3]| -> Vec<Vec3> {
            distances
                .iter()
                .map(|&t| DVec3::from_array([0, 1, 2].map(|i| location[i] + dir[i] * t)).as_vec3())
                .collect()
        };
        let lights = [
            (base, along(direction)),
            (Spec { shape: Shape::Spot(Axis { radius: 10.0, falloff: 20.0, tightness: 3.0 }), ..base }, along(axis)),
            (Spec { shape: Shape::Cylinder(Axis { radius: 1.0, falloff: 2.0, tightness: 1.5 }), ..base }, along(axis)),
        ];
        for (spec, points) in &lights {
            let spec = spec.rounded_to_f32();
            for (path, values) in all_paths32(&spec, points) {
                for pair in values.windows(2) {
                    prop_assert!(
                        pair[1] <= pair[0],
                        "{path}: {spec:?}: {} after {} ({points:?})", pair[1], pair[0]
                    );
                }
            }
        }
    }

    /// The classic fade is exactly 1 at the fade distance, for every light
    /// type, width, tier and kernel: at a point on the axis (or a
    /// coordinate axis for point lights) `fade_distance` away, which every
    /// path's distance computes exactly. Likewise the inverse power at
    /// distance 1.
    #[test]
    fn fade_is_exactly_one_at_the_fade_distance(
        location in [grid(20.0), grid(20.0), grid(20.0)],
        axis in exact_axis(),
        fade_distance in (1i32..4096).prop_map(|i| f64::from(i) / 16.0),
        fade_power in prop_oneof![0.05f64..8.0, Just(1.0), Just(2.0)],
        accuracy in accuracy(),
        inverse in prop::bool::ANY,
    ) {
        let (d0, at) = if inverse { (0.0, 1.0) } else { (fade_distance, fade_distance) };
        let point = [0, 1, 2].map(|i| location[i] + axis[i] * at);
        let base = Spec {
            shape: Shape::Point,
            location,
            point_at: [0, 1, 2].map(|i| location[i] + axis[i]),
            fade_distance: d0,
            fade_power,
            rule: FadeRule::PovRay38,
            accuracy,
        };
        for shape in [
            Shape::Point,
            Shape::Spot(Axis { radius: 10.0, falloff: 20.0, tightness: 2.5 }),
            Shape::Cylinder(Axis { radius: 0.5, falloff: 1.0, tightness: 3.0 }),
        ] {
            let spec = Spec { shape, ..base };
            for kernel in Kernel::supported() {
                let l64 = spec.light64(kernel);
                let l32 = spec.light32(kernel);
                let p64 = DVec3::from_array(point);
                let p32 = p64.as_vec3();
                // The grid keeps the point exact in f32 too.
                prop_assert_eq!(p32.as_dvec3(), p64);
                let mut out64 = [0.0; 5];
                let mut out32 = [0.0_f32; 5];
                l64.intensity_points(&[p64; 5], &mut out64).unwrap();
                l32.intensity_points(&[p32; 5], &mut out32).unwrap();
                prop_assert_eq!(l64.intensity(p64), 1.0, "{:?} {:?}", kernel, spec);
                prop_assert_eq!(l32.intensity(p32), 1.0, "{:?} {:?}", kernel, spec);
                prop_assert_eq!(out64, [1.0; 5], "{:?} {:?}", kernel, spec);
                prop_assert_eq!(out32, [1.0; 5], "{:?} {:?}", kernel, spec);
            }
        }
    }

    /// For every light the crate accepts and every point, including
    /// zero, subnormal, huge and non-finite coordinates: the intensity is
    /// finite, at least 0 and at most the documented bound (1 without
    /// fade, 2 with the classic fade, 2^64 with the inverse power); exactly
    /// 0 at the location and for non-finite points.
    #[test]
    fn intensity_stays_within_the_documented_range(
        shape in prop_oneof![
            cylinder_shape(),
            (0.0f64..120.0, 0.0f64..120.0, 0.0f64..60.0)
                .prop_map(|(radius, falloff, tightness)| Shape::Spot(Axis { radius, falloff, tightness })),
            Just(Shape::Point),
        ],
        location in [grid(20.0), grid(20.0), grid(20.0)],
        direction in [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0],
        (fade_distance, fade_power, rule) in fade_params(),
        accuracy in accuracy(),
        offsets in prop::collection::vec(
            [prop::num::f32::NORMAL | prop::num::f32::ZERO | prop::num::f32::SUBNORMAL; 3], 1..24),
        special in prop::sample::select(vec![f32::NAN, f32::INFINITY, f32::NEG_INFINITY, f32::MAX]),
    ) {
        prop_assume!(direction.iter().any(|c| c.abs() > 1e-3));
        let spec = Spec {
            shape,
            location,
            point_at: [0, 1, 2].map(|i| location[i] + direction[i]),
            fade_distance,
            fade_power,
            rule,
            accuracy,
        }
        .rounded_to_f32();
        let l = DVec3::from_array(spec.location).as_vec3();
        let mut points: Vec<Vec3> = offsets.iter().map(|o| l + Vec3::from_array(*o)).collect();
        points.push(l);
        points.push(Vec3::new(special, 0.0, 1.0));
        let bound = spec.bound() as f32;
        for (path, values) in all_paths32(&spec, &points) {
            for (p, v) in points.iter().zip(&values) {
                prop_assert!(v.is_finite() && *v >= 0.0 && *v <= bound,
                    "{path}: {spec:?} at {p:?}: {v} outside [0, {bound}]");
                if *p == l || !p.is_finite() {
                    prop_assert_eq!(*v, 0.0, "{} at {:?}", path, p);
                }
            }
        }
    }

    /// Random lights and points drawn by proptest: every kernel's batch
    /// and the scalar path agree with the reference within the precise
    /// tier's bound (so with each other within twice it).
    #[test]
    fn all_kernels_agree_with_the_scalar_path_within_the_bound(
        shape in cylinder_shape(),
        location in [grid(20.0), grid(20.0), grid(20.0)],
        direction in [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0],
        (fade_distance, fade_power, rule) in fade_params(),
        samples in prop::collection::vec((0.0f64..1.3, -0.2f64..30.0, 0.0f64..6.3), 1..40),
    ) {
        prop_assume!(direction.iter().any(|c| c.abs() > 1e-2));
        let Shape::Cylinder(Axis { falloff, .. }) = shape else { unreachable!() };
        let spec = Spec {
            shape,
            location,
            point_at: [0, 1, 2].map(|i| location[i] + direction[i]),
            fade_distance,
            fade_power,
            rule,
            accuracy: Accuracy::Precise,
        }
        .rounded_to_f32();
        let axis = unit(sub(spec.point_at, spec.location));
        let points: Vec<Vec3> = samples
            .iter()
            .map(|&(w, k, phi)| {
                let e = perpendicular(axis, phi);
                let p = [0, 1, 2].map(|i| spec.location[i] + axis[i] * k * falloff + e[i] * w * falloff);
                DVec3::from_array(p).as_vec3()
            })
            .collect();
        let reference = spec.reference();
        for (path, values) in all_paths32(&spec, &points) {
            for (p, &v) in points.iter().zip(&values) {
                let x = p.as_dvec3().to_array();
                let (exact, tol) = (reference.at(x), reference.tolerance(x, &F32_PRECISE));
                prop_assert!((f64::from(v) - exact).abs() <= tol,
                    "{path}: {spec:?} at {p:?}: {v} vs exact {exact} (tolerance {tol:e})");
            }
        }
    }
}
