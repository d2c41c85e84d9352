//! Area lights and `parallel` against POV-Ray 3.7 renders.
//!
//! `tests/fixtures/povray/area/` holds every pixel of small renders by
//! POV-Ray 3.7.0.10 (`scripts/povray-fixtures.sh`; format in that
//! directory's README): an area spot, cylinder or point light over the
//! floor `plane { y, 0 }`, with and without `area_illumination`, with
//! `circular` and `orient`, bands, tightness and fades, and soft shadows of
//! a sphere at `adaptive 0, 1, 2`. A pixel is
//! `colour · shadow · shade`, rounded to 16 bits, where `shade` is
//! [`AreaLight::shade`] at the floor point with normal +y and `shadow` is
//! [`AreaLight::shadow`] with this file's own ray–sphere test as
//! `visible`. Both widths are checked; run with `--nocapture` to see the
//! largest deviation per case.

use std::fs;
use std::path::{Path, PathBuf};

use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    AreaLight, CylinderLight, DCylinderLight, DPointLight, DSpotLight, FadeRule, PointLight,
    SpotLight,
};

/// One 16-bit output step.
const STEP: f64 = 1.0 / 65535.0;
/// POV-Ray rounds each pixel to the nearest step.
const QUANTIZATION: f64 = 0.5 * STEP;
/// POV-Ray's colours are single precision: the pixel it quantises went
/// through a few f32 roundings per lightlet (the lightlet's colour share,
/// its attenuation, N·L, the running sum) and a few for the shadow's
/// averages, each off by at most 2^-25 of a value at most 1 (2 for the
/// fades, at colour 0.5). Eight per lightlet is generous.
fn povray_slack(lightlets: usize) -> f64 {
    8.0 * (lightlets as f64 + 4.0) / (1u64 << 25) as f64
}
/// The f32 lights' own error, as in `tests/povray_conformance.rs`
/// (`F32_SLACK`, derived there): a mean of lightlets has no larger error
/// than its worst lightlet, plus the f32 sum's roundings (at most 2^-24
/// relative per lightlet, covered by the same quarter step for up to 81
/// lightlets: 81 · 2^-24 ≈ 4.8e-6 < 2^-17).
const F32_SLACK: f64 = 1.0 / (1u64 << 17) as f64;
/// POV-Ray's shadow rays ignore hits closer than this to either end.
const SHADOW_TOLERANCE: f64 = 1e-3;

/// The cases the fixture set must contain: every one the script renders.
const REQUIRED: &[&str] = &[
    "parallel_area_spot_3x3_r3_f8_fade_d4_n2",
    "parallel_cylinder_r1_f3_fade_d4_n2",
    "parallel_point_fade_d4_n2",
    "parallel_spot_r10_f20_t5",
    "area_cylinder_2x5_r0.5_f2_t2",
    "area_cylinder_3x3_fade_d4_n2",
    "area_cylinder_3x3_r1_f2.5_t1.5",
    "area_point_3x3_fade_d4_n2",
    "area_point_5x5_orient_fade_d4_n2",
    "area_spot_1x1",
    "area_spot_2x2",
    "area_spot_3x3_oblique_axes",
    "area_spot_3x5",
    "area_spot_5x5_circular",
    "area_spot_5x5_circular_orient",
    "area_spot_5x5_fade_d4_n2",
    "area_spot_5x5_fade_d8_n1",
    "area_spot_5x5_illumination_off",
    "area_spot_5x5_t7.3_bands",
    "area_spot_9x9",
    "shadow_point_5x5_circular_on_a1",
    "shadow_spot_4x4_off_a1",
    "shadow_spot_4x4_on_a0",
    "shadow_spot_5x5_off_a0",
    "shadow_spot_5x5_off_a1",
    "shadow_spot_5x5_off_a2",
    "shadow_spot_5x5_on_a0",
    "shadow_spot_5x5_on_a1",
    "shadow_spot_5x5_on_a2",
    "shadow_spot_6x6_on_default",
    "shadow_spot_9x9_off_a0",
    "shadow_spot_9x9_off_a1",
    "shadow_spot_9x9_off_a2",
    "shadow_spot_9x9_on_a0",
    "shadow_spot_9x9_on_a0_dim",
    "shadow_spot_9x9_on_a1",
    "shadow_spot_9x9_on_a2",
];

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Point,
    Spot,
    Cylinder,
}

#[derive(Debug)]
struct Case {
    name: String,
    kind: Kind,
    location: [f64; 3],
    point_at: Option<[f64; 3]>,
    radius: f64,
    falloff: f64,
    tightness: f64,
    fade: [f64; 2],
    colour: f64,
    parallel: bool,
    /// axis1, axis2, size1, size2.
    area: Option<([f64; 3], [f64; 3], u32, u32)>,
    circular: bool,
    orient: bool,
    area_illumination: bool,
    adaptive: u32,
    sphere: Option<([f64; 3], f64)>,
    /// (x, z, pixel): the floor point (x, 0, z) and its 16-bit value.
    rows: Vec<(f64, f64, u16)>,
}

fn numbers(file: &str, key: &str, value: &str) -> Vec<f64> {
    value
        .split_whitespace()
        .map(|v| {
            v.parse()
                .unwrap_or_else(|e| panic!("{file}: {key} {value:?}: {e}"))
        })
        .collect()
}

fn three(v: &[f64]) -> [f64; 3] {
    [v[0], v[1], v[2]]
}

fn parse(file: &str, text: &str) -> Case {
    let mut case = Case {
        name: String::new(),
        kind: Kind::Point,
        location: [0.0; 3],
        point_at: None,
        radius: 0.0,
        falloff: 0.0,
        tightness: 0.0,
        fade: [0.0; 2],
        colour: 1.0,
        parallel: false,
        area: None,
        circular: false,
        orient: false,
        area_illumination: false,
        adaptive: 100,
        sphere: None,
        rows: Vec::new(),
    };
    let (mut in_rows, mut ended) = (false, false);
    for line in text.lines().map(str::trim) {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if in_rows {
            if line == "end" {
                ended = true;
                break;
            }
            let v = numbers(file, "row", line);
            assert!(
                v.len() == 3 && v[2].fract() == 0.0 && (0.0..=65535.0).contains(&v[2]),
                "{file}: row {line:?}"
            );
            case.rows.push((v[0], v[1], v[2] as u16));
            continue;
        }
        let (key, value) = line.split_once(' ').unwrap_or((line, ""));
        let n = numbers;
        let flag = |v: &str| match v {
            "0" => false,
            "1" => true,
            other => panic!("{file}: {key} {other:?} is not 0 or 1"),
        };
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
            "location" => case.location = three(&n(file, key, value)),
            "point_at" if value == "none" => case.point_at = None,
            "point_at" => case.point_at = Some(three(&n(file, key, value))),
            "radius" => case.radius = n(file, key, value)[0],
            "falloff" => case.falloff = n(file, key, value)[0],
            "tightness" => case.tightness = n(file, key, value)[0],
            "fade_distance" => case.fade[0] = n(file, key, value)[0],
            "fade_power" => case.fade[1] = n(file, key, value)[0],
            "color" => case.colour = n(file, key, value)[0],
            "parallel" => case.parallel = flag(value),
            "area" if value == "none" => case.area = None,
            "area" => {
                let v = n(file, key, value);
                assert_eq!(v.len(), 8, "{file}: area needs 8 numbers");
                case.area = Some((three(&v[0..3]), three(&v[3..6]), v[6] as u32, v[7] as u32));
            }
            "circular" => case.circular = flag(value),
            "orient" => case.orient = flag(value),
            "area_illumination" => case.area_illumination = flag(value),
            "adaptive" => case.adaptive = n(file, key, value)[0] as u32,
            "sphere" if value == "none" => case.sphere = None,
            "sphere" => {
                let v = n(file, key, value);
                case.sphere = Some((three(&v[0..3]), v[3]));
            }
            "normal" => assert_eq!(
                n(file, key, value),
                [0.0, 1.0, 0.0],
                "{file}: the floor faces +y"
            ),
            "columns" => {
                assert_eq!(value, "x z pixel", "{file}: unexpected columns");
                in_rows = true;
            }
            // Provenance only.
            "image" | "view_size" | "centre" | "sdl" | "sdl_object" | "note" => {}
            other => panic!("{file}: unknown header key {other:?}"),
        }
    }
    assert!(ended, "{file}: no `end` line (truncated?)");
    assert!(
        !case.name.is_empty() && !case.rows.is_empty(),
        "{file}: no case name or rows"
    );
    case
}

fn cases() -> Vec<Case> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/povray/area");
    let mut paths: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .collect();
    paths.sort();
    paths
        .iter()
        .map(|p| {
            parse(
                &p.file_name().unwrap().to_string_lossy(),
                &fs::read_to_string(p).unwrap(),
            )
        })
        .collect()
}

/// The first hit of the ray `origin + t · dir` (unit `dir`) with the
/// sphere, if any, for `t` in POV-Ray's open range `(tol, len − tol)`.
fn blocked(sphere: ([f64; 3], f64), origin: [f64; 3], dir: [f64; 3], len: f64) -> bool {
    let (c, r) = sphere;
    let oc = [origin[0] - c[0], origin[1] - c[1], origin[2] - c[2]];
    let b = oc[0] * dir[0] + oc[1] * dir[1] + oc[2] * dir[2];
    let cc = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - r * r;
    let disc = b * b - cc;
    if disc < 0.0 {
        return false;
    }
    let root = disc.sqrt();
    [-b - root, -b + root]
        .iter()
        .any(|&t| t > SHADOW_TOLERANCE && t < len - SHADOW_TOLERANCE)
}

/// This test's own shadow ray from `x` to a lightlet at `c`, by POV-Ray's
/// rule: towards the lightlet over the distance to it, or for a cylinder or
/// `parallel` light from `point_at` towards the lightlet over the distance
/// to the lightlet's plane (`ComputeOneWhiteLightRay`).
fn shadow_ray(case: &Case, x: [f64; 3], c: [f64; 3]) -> ([f64; 3], f64) {
    let to = [c[0] - x[0], c[1] - x[1], c[2] - x[2]];
    let dir = if case.kind == Kind::Cylinder || case.parallel {
        let p = case.point_at.unwrap();
        [c[0] - p[0], c[1] - p[1], c[2] - p[2]]
    } else {
        to
    };
    let len = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
    let dir = dir.map(|d| d / len);
    (dir, to[0] * dir[0] + to[1] * dir[1] + to[2] * dir[2])
}

/// The tests for one float width: `$F`, `$V` and the light types.
macro_rules! width {
    ($name:ident, $F:ident, $V:ident, $Spot:ident, $Cylinder:ident, $Point:ident, $slack:expr) => {
        mod $name {
            use super::*;

            fn v(a: [f64; 3]) -> $V {
                let v = $V::new(a[0] as $F, a[1] as $F, a[2] as $F);
                assert_eq!(v.to_array().map(f64::from), a, "not exact in this width");
                v
            }

            /// Builds the case's area light (a plain light is a 1 × 1 grid
            /// without shadows).
            pub(super) fn build(case: &Case) -> Box<dyn Evaluate> {
                let (a1, a2, s1, s2) =
                    case.area
                        .unwrap_or(([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], 1, 1));
                let [d, n] = case.fade.map(|x| x as $F);
                macro_rules! finish {
                    ($light:expr) => {{
                        let area = AreaLight::new($light, v(a1), v(a2), s1, s2)
                            .unwrap()
                            .circular(case.circular)
                            .unwrap()
                            .orient(case.orient)
                            .unwrap()
                            .area_illumination(case.area_illumination)
                            .adaptive(case.adaptive);
                        Box::new(area) as Box<dyn Evaluate>
                    }};
                }
                // The parallel cases' location is off the grid on purpose
                // (no cut through a pixel centre), so not exact in f32:
                // rounded, it moves the cut by far less than a pixel.
                let location = if case.parallel {
                    let [x, y, z] = case.location.map(|c| c as $F);
                    $V::new(x, y, z)
                } else {
                    v(case.location)
                };
                match case.kind {
                    Kind::Spot => finish!($Spot::builder(location, v(case.point_at.unwrap()))
                        .parallel(case.parallel)
                        .radius(case.radius as $F)
                        .falloff(case.falloff as $F)
                        .tightness(case.tightness as $F)
                        .fade(d, n)
                        .fade_rule(FadeRule::PovRay37)
                        .build()
                        .unwrap()),
                    Kind::Cylinder => {
                        finish!($Cylinder::builder(location, v(case.point_at.unwrap()))
                            .radius(case.radius as $F)
                            .falloff(case.falloff as $F)
                            .tightness(case.tightness as $F)
                            .fade(d, n)
                            .fade_rule(FadeRule::PovRay37)
                            .build()
                            .unwrap())
                    }
                    Kind::Point => finish!($Point::builder(location)
                        .point_at(v(case.point_at.unwrap_or([0.0, 0.0, 1.0])))
                        .parallel(case.parallel)
                        .fade(d, n)
                        .fade_rule(FadeRule::PovRay37)
                        .build()
                        .unwrap()),
                }
            }

            /// What the tests ask of an area light of any light type.
            pub(super) trait Evaluate {
                fn pixel(&self, case: &Case, x: [f64; 3]) -> f64;
                fn batch_matches_scalar(&self, case: &Case);
            }

            impl<L: spotlight::AreaSource<Real = $F, Point = $V>> Evaluate for AreaLight<L> {
                fn pixel(&self, case: &Case, x: [f64; 3]) -> f64 {
                    let point = v(x);
                    let shade = f64::from(self.shade(point, $V::Y));
                    let shadow = match case.sphere {
                        None => 1.0,
                        Some(sphere) => {
                            // The light's colour scales the corners POV-Ray compares.
                            let colour = [case.colour as $F; 3];
                            let filter = self.shadow_coloured(
                                point,
                                colour,
                                |_, _| [0.0; 2],
                                |c| {
                                    let c = c.to_array().map(f64::from);
                                    let (dir, len) = shadow_ray(case, x, c);
                                    let seen = if blocked(sphere, x, dir, len) {
                                        0.0
                                    } else {
                                        1.0
                                    };
                                    [seen; 3]
                                },
                            );
                            f64::from(filter[0])
                        }
                    };
                    case.colour * shadow * shade
                }

                fn batch_matches_scalar(&self, case: &Case) {
                    let xs: Vec<$F> = case.rows.iter().map(|r| r.0 as $F).collect();
                    let zs: Vec<$F> = case.rows.iter().map(|r| r.1 as $F).collect();
                    let ys = vec![0.0; xs.len()];
                    let mut out = vec![-1.0; xs.len()];
                    self.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
                    for i in 0..xs.len() {
                        let scalar = self.intensity($V::new(xs[i], 0.0, zs[i]));
                        // The lights' own agreement of batch and scalar
                        // calls (docs/accuracy.md).
                        let within =
                            (f64::from(out[i]) - f64::from(scalar)).abs() <= 1.0 / (1 << 20) as f64;
                        assert!(within, "{}: row {i}: {} vs {scalar}", case.name, out[i]);
                    }
                }
            }

            #[test]
            fn area_lights_match_povray_renders_within_16bit_quantization() {
                let mut checked = 0;
                for case in cases() {
                    let area = build(&case);
                    let (s1, s2) = case.area.map_or((1, 1), |a| (a.2, a.3));
                    let lightlets = if case.area_illumination {
                        (s1 * s2) as usize
                    } else {
                        1
                    };
                    let tolerance = QUANTIZATION + povray_slack(lightlets) + $slack;
                    let mut worst = 0.0_f64;
                    for &(x, z, pixel) in &case.rows {
                        let ours = area.pixel(&case, [x, 0.0, z]);
                        let diff = (ours - f64::from(pixel) * STEP).abs();
                        worst = worst.max(diff);
                        assert!(
                            diff <= tolerance,
                            "{}: at ({x}, 0, {z}) POV-Ray {pixel}, ours {:.3} steps (off {:.3})",
                            case.name,
                            ours / STEP,
                            diff / STEP
                        );
                    }
                    println!(
                        "{:32} {:>4} rows, worst {:.4} steps",
                        case.name,
                        case.rows.len(),
                        worst / STEP
                    );
                    checked += 1;
                }
                assert!(checked >= REQUIRED.len(), "only {checked} area cases");
            }

            #[test]
            fn batch_intensity_equals_the_scalar() {
                for case in cases() {
                    build(&case).batch_matches_scalar(&case);
                }
            }
        }
    };
}

width!(
    f64_lights,
    f64,
    DVec3,
    DSpotLight,
    DCylinderLight,
    DPointLight,
    0.0
);
width!(
    f32_lights,
    f32,
    Vec3,
    SpotLight,
    CylinderLight,
    PointLight,
    F32_SLACK
);

#[test]
fn fixture_set_contains_the_required_cases() {
    let names: Vec<String> = cases().into_iter().map(|c| c.name).collect();
    for required in REQUIRED {
        assert!(
            names.iter().any(|n| n == required),
            "missing fixture {required}"
        );
    }
}

#[test]
fn shadow_ray_is_povray_s_ray() {
    for case in cases() {
        let x = [0.25, 0.0, -0.5];
        let c = [
            case.location[0] + 0.5,
            case.location[1],
            case.location[2] - 0.25,
        ];
        let (dir, len) = shadow_ray(&case, x, c);
        let light: Box<dyn Fn(DVec3, DVec3) -> (DVec3, f64)> = match case.kind {
            Kind::Cylinder => {
                let l = DCylinderLight::new(
                    DVec3::from(case.location),
                    DVec3::from(case.point_at.unwrap()),
                    0.75,
                    1.0,
                    0.0,
                )
                .unwrap();
                let a = AreaLight::new(l, DVec3::X, DVec3::Z, 2, 2).unwrap();
                Box::new(move |p, q| a.shadow_ray(p, q))
            }
            _ => {
                let l = DPointLight::builder(DVec3::from(case.location))
                    .point_at(DVec3::from(case.point_at.unwrap_or([0.0, 0.0, 1.0])))
                    .parallel(case.parallel)
                    .build()
                    .unwrap();
                let a = AreaLight::new(l, DVec3::X, DVec3::Z, 2, 2).unwrap();
                Box::new(move |p, q| a.shadow_ray(p, q))
            }
        };
        let (d, l) = light(DVec3::from(x), DVec3::from(c));
        assert!(
            (d - DVec3::from(dir)).length() < 1e-15 && (l - len).abs() < 1e-12,
            "{}",
            case.name
        );
    }
}
