//! Conformance with POV-Ray 3.7 renders.
//!
//! `tests/fixtures/povray/` holds pixels rendered by POV-Ray 3.7.0.10 with
//! `scripts/povray-fixtures.sh`: one light over a white `ambient 0 diffuse 1`
//! plane, seen through an orthographic camera, linear 16-bit output. Each row
//! is a surface point, the Lambert factor N·L there and the raw 16-bit pixel,
//! which is `colour × attenuation × N·L` rounded to a multiple of 1/65535
//! (format: `tests/fixtures/povray/README.md`).
//!
//! Three things are checked:
//! - the fixtures agree with an independent f64 transcription of the
//!   formulas in SEMANTICS.md written below (not the crate's code), so the
//!   fixtures and the stated semantics vouch for each other;
//! - `DSpotLight` and `SpotLight` reproduce every spotlight pixel, and
//!   every light type (spot, cylinder, point, with and without fade), in
//!   `f64` and `f32`, reproduces every cylinder and fade pixel, built
//!   with `FadeRule::PovRay37` since the renders are POV-Ray 3.7's;
//! - each light's `light_direction` gives the fixtures' N·L.
//!
//! Run with `--nocapture` to see the largest deviation per case.

use std::fs;
use std::path::{Path, PathBuf};

use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    Attenuation, CylinderLight, DCylinderLight, DPointLight, DSpotLight, FadeRule, PointLight,
    SpotLight,
};

/// One 16-bit output step.
const STEP: f64 = 1.0 / 65535.0;
/// POV-Ray rounds each pixel to the nearest step.
const QUANTIZATION: f64 = 0.5 * STEP;
/// POV-Ray carries colours in single precision: the value it quantises is
/// the exact one after a few f32 roundings of numbers at most 1 (attenuation,
/// N·L, light colour, pigment), each off by at most 2^-25. Four of them give
/// 4 · 2^-25 ≈ 1.2e-7, a 128th of a step. The largest excess over half a
/// step seen in the renders is 3.8e-8 (0.5025 steps).
const POVRAY_COLOUR_SLACK: f64 = 4.0 / (1u64 << 25) as f64;
/// The f32 light works in 24-bit arithmetic; its error budget, as a bound on
/// the absolute error of the attenuation (which is at most 1):
/// - cos θ and the versine 1 − cos θ of a point carry a few (≤ 4) rounding
///   errors of 2^-24 relative; the smoothstep's slope is at most 1.5 and the
///   band's versine ratio v_F / (v_F − v_R) at most 3.6 in these fixtures
///   (radius 70, falloff 85; 1.9 or less in the others):
///   1.5 · 3.6 · 4 · 2^-24 ≈ 1.3e-6;
/// - tightness t turns a relative error δ of cos θ into t·δ·cos^t θ; for
///   the largest fixture tightness, 50, and δ = 2^-25 (cos θ rounded to f32)
///   that is ≤ 1.5e-6, plus a few ulps from the power itself;
/// - radius and falloff rounded to f32 move the band edges by 2^-24
///   relative, well below both; points, locations and targets are exact
///   in f32 (checked by `vec3`).
///
/// The sum, about 3e-6, is rounded up to 2^-18 ≈ 3.8e-6, a quarter step.
///
/// The same slack covers the cylinder and fade cases:
/// - a cylinder's ρ comes from a cross product with the axis rounded to
///   f32: off by at most about 4 · 2^-24 · |d|, with |d| ≤ 10 where the
///   band is (the oblique cases); over the falloff (≥ 2 there) and through
///   the band's slope in ρ/falloff, 1.5 / (1 − radius/falloff) ≤ 3, that is
///   ≤ 3.6e-6;
/// - the fade factor (at most 2, times colour 0.5) carries a few 2^-24
///   relative errors from log2/exp2 and the distance: under 3e-7.
const F32_SLACK: f64 = 1.0 / (1u64 << 18) as f64;
/// N·L is recorded in the fixtures with 17 significant digits; recomputing
/// it from the header's normal and location must agree to a few f64 ulps.
const N_DOT_L_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// Spotlight cases the fixture set must contain (the script renders more).
const REQUIRED_SPOT_CASES: &[&str] = &[
    "spot_doc_r10_f20",
    "spot_defaults",
    "spot_hard_edge_r15_f15",
    "spot_r25_gt_f15",
    "spot_r95_t0_tilted",
    "spot_r120_t0_tilted",
    "spot_r95_t3_tilted",
    "spot_neg_r-20_f-30",
    "spot_mixed_r-20_f30",
    "spot_mixed_r20_f-30_t2",
    "spot_r0_f90_t5",
    "spot_r20_f95_tilted",
    "spot_r20_f40_t0",
    "spot_r20_f40_t1",
    "spot_r20_f40_t7p3",
    "spot_r20_f40_t10",
    "spot_r20_f40_t50",
    "spot_narrow_r1_f2",
    "spot_narrow_r0.1_f0.2",
    "spot_oblique_r15_f25_t2",
    "spot_axis_x_r12_f24",
    "spot_axis_y_r12_f24",
    "spot_behind_cut_r120",
];

/// Cylinder and fade cases the fixture set must contain: the edge cases of
/// SEMANTICS.md's cylinder (oblique axes, R == F, R > F, R = 0, tightness)
/// and fade on every light type, including POV-Ray 3.7's fade_distance 0.
const REQUIRED_CYLINDER_AND_FADE_CASES: &[&str] = &[
    "cylinder_defaults",
    "cylinder_r1_f2",
    "cylinder_r1_f2_t3",
    "cylinder_r_eq_f_1.5",
    "cylinder_r2_gt_f1",
    "cylinder_r0_f2_t0",
    "cylinder_r0_f2_t2",
    "cylinder_oblique_r1_f2",
    "cylinder_oblique_r0.5_f2.5_t1.5",
    "cylinder_axis_x_r1_f1.5",
    "cylinder_behind_cut_oblique",
    "fade_spot_d4_n2",
    "fade_spot_d40_n1.5_t2",
    "fade_cylinder_d4_n2",
    "fade_cylinder_d5_n2.5_t1",
    "fade_point_d3_n2",
    "fade_point_d5_n1.5",
    "fade_point_d0_n2",
];

// --- fixtures --------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Point,
    Spot,
    Cylinder,
}

#[derive(Debug)]
struct Row {
    point: [f64; 3],
    n_dot_l: f64,
    pixel: u16,
}

#[derive(Debug)]
struct Case {
    name: String,
    kind: Kind,
    location: [f64; 3],
    point_at: [f64; 3],
    radius: f64,
    falloff: f64,
    tightness: f64,
    fade_distance: f64,
    fade_power: f64,
    color: f64,
    normal: [f64; 3],
    rows: Vec<Row>,
}

impl Row {
    /// The pixel as POV-Ray's output value in [0, 1].
    fn value(&self) -> f64 {
        f64::from(self.pixel) * STEP
    }
}

fn fixture_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/povray")
}

fn numbers<const N: usize>(file: &str, key: &str, value: &str) -> [f64; N] {
    let parsed: Vec<f64> = value
        .split_whitespace()
        .map(|v| {
            v.parse()
                .unwrap_or_else(|e| panic!("{file}: {key} {value:?}: {e}"))
        })
        .collect();
    parsed
        .try_into()
        .unwrap_or_else(|_| panic!("{file}: {key} needs {N} numbers, got {value:?}"))
}

fn parse_case(file: &str, text: &str) -> Case {
    let mut case = Case {
        name: String::new(),
        kind: Kind::Point,
        location: [0.0; 3],
        point_at: [0.0; 3],
        radius: 0.0,
        falloff: 0.0,
        tightness: 0.0,
        fade_distance: 0.0,
        fade_power: 0.0,
        color: 1.0,
        normal: [0.0; 3],
        rows: Vec::new(),
    };
    let mut in_rows = false;
    let mut ended = false;
    for line in text.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if in_rows {
            if line == "end" {
                ended = true;
                break;
            }
            let [x, y, z, n_dot_l, pixel] = numbers::<5>(file, "row", line);
            assert!(
                pixel.fract() == 0.0 && (0.0..=65535.0).contains(&pixel),
                "{file}: pixel {pixel} is not a 16-bit integer"
            );
            case.rows.push(Row {
                point: [x, y, z],
                n_dot_l,
                pixel: pixel as u16,
            });
            continue;
        }
        let (key, value) = line.split_once(' ').unwrap_or((line, ""));
        let one = |v: &str| numbers::<1>(file, key, v)[0];
        match key {
            "case" => case.name = value.to_string(),
            "light" => {
                case.kind = match value {
                    "point" => Kind::Point,
                    "spot" => Kind::Spot,
                    "cylinder" => Kind::Cylinder,
                    other => panic!("{file}: unknown light {other:?}"),
                }
            }
            "location" => case.location = numbers(file, key, value),
            "point_at" => case.point_at = numbers(file, key, value),
            "radius" => case.radius = one(value),
            "falloff" => case.falloff = one(value),
            "tightness" => case.tightness = one(value),
            "fade_distance" => case.fade_distance = one(value),
            "fade_power" => case.fade_power = one(value),
            "color" => case.color = one(value),
            "normal" => case.normal = numbers(file, key, value),
            "columns" => {
                assert_eq!(value, "x y z nl pixel", "{file}: unexpected columns");
                in_rows = true;
            }
            // Provenance only.
            "image" | "view_size" | "sdl" | "note" => {}
            other => panic!("{file}: unknown header key {other:?}"),
        }
    }
    assert!(ended, "{file}: no `end` line (truncated?)");
    assert!(!case.name.is_empty(), "{file}: no `case` line");
    assert!(!case.rows.is_empty(), "{file}: no rows");
    case
}

/// Every fixture whose file name starts with `prefix`, sorted by name.
fn load(prefix: &str) -> Vec<Case> {
    let dir = fixture_dir();
    let mut paths: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            name.starts_with(prefix) && name.ends_with(".txt")
        })
        .collect();
    paths.sort();
    assert!(
        !paths.is_empty(),
        "no {prefix}*.txt fixtures in {}",
        dir.display()
    );
    paths
        .iter()
        .map(|p| {
            let file = p.file_name().unwrap().to_string_lossy().into_owned();
            parse_case(&file, &fs::read_to_string(p).unwrap())
        })
        .collect()
}

// --- independent reference: SEMANTICS.md, transcribed in f64 --------------

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn length(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

fn scaled(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// The cubic p²(3 − 2p) on p in [0, 1].
fn smoothstep_unit(p: f64) -> f64 {
    p * p * (3.0 - 2.0 * p)
}

fn axis(case: &Case) -> [f64; 3] {
    let d = sub(case.point_at, case.location);
    scaled(d, 1.0 / length(d))
}

/// Attenuation A(X) from SEMANTICS.md, fade included, without the colour.
fn reference_attenuation(case: &Case, x: [f64; 3]) -> f64 {
    let d = sub(x, case.location);
    let (a, fade_distance_to_light) = match case.kind {
        Kind::Point => (1.0, length(d)),
        Kind::Spot => {
            let dist = length(d);
            let cos_theta = dot(d, axis(case)) / dist;
            let cos_r = case.radius.to_radians().cos();
            let cos_f = case.falloff.to_radians().cos();
            let a = if cos_theta <= 0.0 {
                0.0
            } else {
                let mut a = cos_theta.powf(case.tightness);
                if cos_r > 0.0 && cos_theta < cos_r {
                    a *= if cos_theta < cos_f {
                        0.0
                    } else {
                        smoothstep_unit((cos_theta - cos_f) / (cos_r - cos_f))
                    };
                }
                a
            };
            (a, dist)
        }
        Kind::Cylinder => {
            let axis = axis(case);
            let k = dot(d, axis);
            let rho = length(sub(d, scaled(axis, k)));
            let (r, f) = (case.radius, case.falloff);
            let a = if k <= 0.0 || rho >= f {
                0.0
            } else {
                let q = 1.0 - rho / f;
                let mut a = q.powf(case.tightness);
                if r > 0.0 && rho > r {
                    let q_full = 1.0 - r / f;
                    a *= smoothstep_unit(q / q_full);
                }
                a
            };
            (a, k)
        }
    };
    let fades = case.fade_power > 0.0 && case.fade_distance.abs() > 1e-10;
    if a > 0.0 && fades {
        a * 2.0 / (1.0 + (fade_distance_to_light / case.fade_distance).powf(case.fade_power))
    } else {
        a
    }
}

/// N·L recomputed from the header: towards the light location, or along
/// −axis for a cylinder light.
fn reference_n_dot_l(case: &Case, x: [f64; 3]) -> f64 {
    let to_light = match case.kind {
        Kind::Cylinder => scaled(axis(case), -1.0),
        Kind::Point | Kind::Spot => {
            let d = sub(case.location, x);
            scaled(d, 1.0 / length(d))
        }
    };
    dot(case.normal, to_light)
}

// --- comparison --------------------------------------------------------------

/// Compares `attenuation(index of the case, row)` × colour × N·L with every
/// pixel; panics listing the failing rows, and prints the largest deviation
/// per case.
fn check_all(what: &str, cases: &[Case], tolerance: f64, attenuation: impl Fn(usize, &Row) -> f64) {
    let mut failures = Vec::new();
    let mut overall: f64 = 0.0;
    eprintln!("{what}: largest |predicted − pixel| per case, in 16-bit steps");
    for (index, case) in cases.iter().enumerate() {
        let mut worst: f64 = 0.0;
        for row in &case.rows {
            let ours = attenuation(index, row);
            let predicted = case.color * ours * row.n_dot_l;
            let deviation = (predicted - row.value()).abs();
            worst = worst.max(deviation);
            // A NaN attenuation must fail too.
            if deviation.is_nan() || deviation > tolerance {
                failures.push(format!(
                    "{}: point {:?}: attenuation {ours:.9}, predicted pixel {:.3}, \
                     POV-Ray {}, off by {:.3} steps",
                    case.name,
                    row.point,
                    predicted / STEP,
                    row.pixel,
                    deviation / STEP
                ));
            }
        }
        overall = overall.max(worst);
        eprintln!("  {:<36} {:.4}", case.name, worst / STEP);
    }
    eprintln!(
        "  overall {:.4} steps, tolerance {:.4}",
        overall / STEP,
        tolerance / STEP
    );
    assert!(
        failures.is_empty(),
        "{what}: {} rows beyond {:.4} steps; first ones:\n{}",
        failures.len(),
        tolerance / STEP,
        failures
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

fn all_cases() -> Vec<Case> {
    let mut cases = load("mapping_");
    for prefix in ["spot_", "cylinder_", "fade_"] {
        cases.extend(load(prefix));
    }
    cases
}

fn dvec(v: [f64; 3]) -> DVec3 {
    DVec3::from_array(v)
}

/// The f32 vector of `v`, which must be exact: the fixtures use dyadic
/// coordinates so that the f32 path is judged on its arithmetic, not on
/// rounded inputs.
fn vec3(v: [f64; 3]) -> Vec3 {
    let v32 = dvec(v).as_vec3();
    assert_eq!(v32.as_dvec3(), dvec(v), "{v:?} is not exact in f32");
    v32
}

#[test]
fn fixture_set_contains_the_required_spot_cases() {
    let names: Vec<String> = load("spot_").into_iter().map(|c| c.name).collect();
    let missing: Vec<&&str> = REQUIRED_SPOT_CASES
        .iter()
        .filter(|n| !names.iter().any(|m| m == **n))
        .collect();
    assert!(missing.is_empty(), "missing spot fixtures: {missing:?}");
    for prefix in ["mapping_", "cylinder_", "fade_"] {
        assert!(!load(prefix).is_empty());
    }
}

#[test]
fn fixture_n_dot_l_matches_plane_normal_and_light_direction() {
    for case in all_cases() {
        for row in &case.rows {
            let n_dot_l = reference_n_dot_l(&case, row.point);
            assert!(
                (n_dot_l - row.n_dot_l).abs() <= N_DOT_L_TOLERANCE,
                "{}: point {:?}: recorded N·L {}, recomputed {n_dot_l}",
                case.name,
                row.point,
                row.n_dot_l
            );
            assert!(row.n_dot_l > 0.0, "{}: light behind the plane", case.name);
        }
    }
}

#[test]
fn fixtures_match_independent_semantics_reference_within_16bit_quantization() {
    let cases = all_cases();
    check_all(
        "SEMANTICS.md reference (f64)",
        &cases,
        QUANTIZATION + POVRAY_COLOUR_SLACK,
        |index, row| reference_attenuation(&cases[index], row.point),
    );
}

#[test]
fn dspotlight_matches_povray_renders_within_16bit_quantization() {
    let cases = load("spot_");
    let lights: Vec<DSpotLight> = cases
        .iter()
        .map(|c| {
            DSpotLight::new(
                dvec(c.location),
                dvec(c.point_at),
                c.radius,
                c.falloff,
                c.tightness,
            )
            .unwrap_or_else(|e| panic!("{}: DSpotLight::new failed: {e}", c.name))
        })
        .collect();
    check_all(
        "DSpotLight",
        &cases,
        QUANTIZATION + POVRAY_COLOUR_SLACK,
        |index, row| lights[index].intensity(dvec(row.point)),
    );
}

#[test]
fn spotlight_f32_matches_povray_renders_within_16bit_quantization() {
    let cases = load("spot_");
    let lights: Vec<SpotLight> = cases
        .iter()
        .map(|c| {
            SpotLight::new(
                vec3(c.location),
                vec3(c.point_at),
                c.radius as f32,
                c.falloff as f32,
                c.tightness as f32,
            )
            .unwrap_or_else(|e| panic!("{}: SpotLight::new failed: {e}", c.name))
        })
        .collect();
    check_all(
        "SpotLight (f32)",
        &cases,
        QUANTIZATION + POVRAY_COLOUR_SLACK + F32_SLACK,
        |index, row| f64::from(lights[index].intensity(vec3(row.point))),
    );
}

// --- every light type, through the Attenuation trait ------------------------

/// A spot or cylinder light of type `$T`, built and boxed.
macro_rules! axis_case {
    ($T:ident, $location:expr, $point_at:expr, [$r:expr, $f:expr, $t:expr, $d0:expr, $n:expr], $rule:expr) => {
        $T::builder($location, $point_at)
            .radius($r)
            .falloff($f)
            .tightness($t)
            .fade($d0, $n)
            .fade_rule($rule)
            .build()
            .map(|l| Box::new(l) as _)
    };
}

/// The case's light as a trait object in the width of `$V`, with `$rule`:
/// the same builder calls for every light type and both widths.
macro_rules! case_light {
    ($c:expr, $rule:expr, [$r:expr, $f:expr, $t:expr, $d0:expr, $n:expr], $V:ident,
     $Spot:ident, $Cylinder:ident, $Point:ident) => {{
        let c: &Case = $c;
        let to = |p: [f64; 3]| $V::from_array(p.map(|x| x as _));
        let (location, point_at) = (to(c.location), to(c.point_at));
        let built: Result<Box<dyn Attenuation<Real = _, Point = $V>>, spotlight::Error> =
            match c.kind {
                Kind::Spot => axis_case!($Spot, location, point_at, [$r, $f, $t, $d0, $n], $rule),
                Kind::Cylinder => {
                    axis_case!($Cylinder, location, point_at, [$r, $f, $t, $d0, $n], $rule)
                }
                Kind::Point => $Point::builder(location)
                    .fade($d0, $n)
                    .fade_rule($rule)
                    .build()
                    .map(|l| Box::new(l) as _),
            };
        built.unwrap_or_else(|e| panic!("{}: building the light failed: {e}", c.name))
    }};
}

/// The case's light in f64, as a trait object.
fn dlight(c: &Case, rule: FadeRule) -> Box<dyn Attenuation<Real = f64, Point = DVec3>> {
    let (r, f, t) = (c.radius, c.falloff, c.tightness);
    let (d0, n) = (c.fade_distance, c.fade_power);
    case_light!(
        c,
        rule,
        [r, f, t, d0, n],
        DVec3,
        DSpotLight,
        DCylinderLight,
        DPointLight
    )
}

/// The case's light in f32, as a trait object, with POV-Ray 3.7's fade
/// rule (the renders are 3.7's). Points, locations, targets and the
/// cylinder and fade parameters of the fixtures are exact in f32 (checked);
/// spot angles are rounded, as in the spotlight test above.
fn light32(c: &Case) -> Box<dyn Attenuation<Real = f32, Point = Vec3>> {
    let exact = |x: f64| {
        assert_eq!(
            f64::from(x as f32),
            x,
            "{}: {x} is not exact in f32",
            c.name
        );
        x as f32
    };
    // `vec3` asserts that the location and target are exact in f32.
    let _ = (vec3(c.location), vec3(c.point_at));
    let (r, f, t) = match c.kind {
        Kind::Cylinder => (exact(c.radius), exact(c.falloff), exact(c.tightness)),
        _ => (c.radius as f32, c.falloff as f32, c.tightness as f32),
    };
    let (d0, n) = (exact(c.fade_distance), exact(c.fade_power));
    case_light!(
        c,
        FadeRule::PovRay37,
        [r, f, t, d0, n],
        Vec3,
        SpotLight,
        CylinderLight,
        PointLight
    )
}

fn cylinder_and_fade_cases() -> Vec<Case> {
    let mut cases = load("cylinder_");
    cases.extend(load("fade_"));
    cases
}

#[test]
fn fixture_set_contains_the_required_cylinder_and_fade_cases() {
    let names: Vec<String> = cylinder_and_fade_cases()
        .into_iter()
        .map(|c| c.name)
        .collect();
    let missing: Vec<&&str> = REQUIRED_CYLINDER_AND_FADE_CASES
        .iter()
        .filter(|n| !names.iter().any(|m| m == **n))
        .collect();
    assert!(missing.is_empty(), "missing fixtures: {missing:?}");
}

#[test]
fn f64_cylinder_and_fade_lights_match_povray_renders_within_16bit_quantization() {
    let cases = cylinder_and_fade_cases();
    let lights: Vec<_> = cases
        .iter()
        .map(|c| dlight(c, FadeRule::PovRay37))
        .collect();
    check_all(
        "cylinder and fade, f64",
        &cases,
        QUANTIZATION + POVRAY_COLOUR_SLACK,
        |index, row| lights[index].intensity(dvec(row.point)),
    );
}

#[test]
fn f32_cylinder_and_fade_lights_match_povray_renders_within_16bit_quantization() {
    let cases = cylinder_and_fade_cases();
    let lights: Vec<_> = cases.iter().map(light32).collect();
    check_all(
        "cylinder and fade, f32",
        &cases,
        QUANTIZATION + POVRAY_COLOUR_SLACK + F32_SLACK,
        |index, row| f64::from(lights[index].intensity(vec3(row.point))),
    );
}

#[test]
fn batch_calls_match_povray_renders_like_the_scalar_calls() {
    // Every row of a case in one intensity_points call (the f32 lights
    // through the SIMD kernel of this CPU, tail and all), compared with
    // the pixels the same way.
    let cases = cylinder_and_fade_cases();
    let mut batched: Vec<Vec<f64>> = Vec::new();
    for case in &cases {
        let light = light32(case);
        let points: Vec<Vec3> = case.rows.iter().map(|r| vec3(r.point)).collect();
        let mut out = vec![f32::NAN; points.len()];
        light.intensity_points(&points, &mut out).unwrap();
        batched.push(out.into_iter().map(f64::from).collect());
    }
    let row_index =
        |case: &Case, row: &Row| case.rows.iter().position(|r| std::ptr::eq(r, row)).unwrap();
    check_all(
        "cylinder and fade, f32 batch",
        &cases,
        QUANTIZATION + POVRAY_COLOUR_SLACK + F32_SLACK,
        |index, row| batched[index][row_index(&cases[index], row)],
    );
}

#[test]
fn zero_fade_distance_fixture_needs_the_povray_3_7_rule() {
    // fade_point_d0_n2 is a 3.7 render: no fade. The default 3.8 rule
    // gives D^(−2) there, which the pixels must reject.
    let case = load("fade_point_d0_n2").remove(0);
    let v37 = dlight(&case, FadeRule::PovRay37);
    let v38 = dlight(&case, FadeRule::PovRay38);
    for row in &case.rows {
        let predicted = |a: f64| case.color * a * row.n_dot_l;
        let d = length(sub(row.point, case.location));
        assert!(
            (predicted(v37.intensity(dvec(row.point))) - row.value()).abs()
                <= QUANTIZATION + POVRAY_COLOUR_SLACK
        );
        // Every point of this case is more than 5 units away: D^(−2) < 1/25.
        assert!(d > 5.0);
        assert!(v38.intensity(dvec(row.point)) < 1.0 / 25.0);
    }
}

#[test]
fn light_direction_gives_the_fixtures_n_dot_l() {
    // N·L as POV-Ray shaded it: towards the location for spot and point
    // lights, along −axis for cylinder lights.
    for case in all_cases() {
        let d64 = dlight(&case, FadeRule::PovRay37);
        let d32 = light32(&case);
        for row in &case.rows {
            let n = dvec(case.normal);
            let n_dot_l = n.dot(d64.light_direction(dvec(row.point)));
            assert!(
                (n_dot_l - row.n_dot_l).abs() <= N_DOT_L_TOLERANCE,
                "{}: point {:?}: N·L {}, light_direction gives {n_dot_l}",
                case.name,
                row.point,
                row.n_dot_l
            );
            // f32: the f64 direction rounded, three roundings of 2^-24.
            let n_dot_l = n.dot(d32.light_direction(vec3(row.point)).as_dvec3());
            assert!(
                (n_dot_l - row.n_dot_l).abs() <= 3.0 * f64::from(f32::EPSILON),
                "{}: point {:?}: N·L {}, f32 light_direction gives {n_dot_l}",
                case.name,
                row.point,
                row.n_dot_l
            );
        }
    }
}
