//! Numerical stability and hostile input.
//!
//! Every sweep here evaluates `SpotLight` (f32) and `DSpotLight` (f64), in
//! both accuracy tiers, through the scalar `intensity`, `intensity_batch` on
//! every kernel this CPU supports, and `intensity_points`, and compares each
//! value with the independent f64 reference of `tests/common/mod.rs` under
//! the tier's bound (issue 3's definition). Values must also be finite and in
//! `[0, 1]`, scalar and batch must agree within the precise bound, and
//! wherever the exact answer is known (on the axis, at the light, behind
//! it, for non-finite points) it must come out exactly.
//!
//! Run with `cargo test --test stability -- --nocapture` to see the worst
//! error/tolerance of each sweep.

// Negated comparisons are how NaN is routed on purpose here, as in the
// crate's smoothstep.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod common;
#[path = "common/sweep.rs"]
mod sweep;

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;

use common::{RefSpot, Tier, F32_FAST, F32_PRECISE, F64_FAST, F64_PRECISE, TIERS};
use proptest::prelude::*;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{smoothstep, Accuracy, DSpotLight, Error, Kernel, SpotLight};
use sweep::{
    around, at, extreme_cases, high_tightness_cases, known_dark, linspace, narrow_cone_cases,
    near_90_cases, points_at_angles, setups, Exact, Known, Params, Width, CONE_LADDER,
    LADDER_TIGHTNESS, WIDTHS,
};

// ---------------------------------------------------------------------------
// The two light types behind one interface, with every input given in f64
// and rounded to the light's type on the way in (`Width`, `Params` and the
// reference `Exact` are in `tests/common/sweep.rs`, shared with the GPU
// tests, as are the ladders' and the extreme geometry's lights and points).
// ---------------------------------------------------------------------------

impl Width {
    fn tier(self, accuracy: Accuracy) -> Tier {
        match (self, accuracy) {
            (Width::F32, Accuracy::Precise) => F32_PRECISE,
            (Width::F32, Accuracy::Fast) => F32_FAST,
            (Width::F64, Accuracy::Precise) => F64_PRECISE,
            (Width::F64, Accuracy::Fast) => F64_FAST,
        }
    }

    fn precise(self) -> Tier {
        self.tier(Accuracy::Precise)
    }
}

#[derive(Clone, Copy, Debug)]
enum Light {
    Single(SpotLight),
    Double(DSpotLight),
}

fn v32(p: [f64; 3]) -> Vec3 {
    Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

impl Light {
    /// Through the builder, with a tier and a kernel.
    fn build(w: Width, p: &Params, accuracy: Accuracy, kernel: Kernel) -> Result<Light, Error> {
        match w {
            Width::F32 => SpotLight::builder(v32(p.location), v32(p.point_at))
                .radius(p.radius as f32)
                .falloff(p.falloff as f32)
                .tightness(p.tightness as f32)
                .accuracy(accuracy)
                .kernel(kernel)
                .build()
                .map(Light::Single),
            Width::F64 => DSpotLight::builder(DVec3::from(p.location), DVec3::from(p.point_at))
                .radius(p.radius)
                .falloff(p.falloff)
                .tightness(p.tightness)
                .accuracy(accuracy)
                .kernel(kernel)
                .build()
                .map(Light::Double),
        }
    }

    /// Through `new`.
    fn new(w: Width, p: &Params) -> Result<Light, Error> {
        match w {
            Width::F32 => SpotLight::new(
                v32(p.location),
                v32(p.point_at),
                p.radius as f32,
                p.falloff as f32,
                p.tightness as f32,
            )
            .map(Light::Single),
            Width::F64 => DSpotLight::new(
                DVec3::from(p.location),
                DVec3::from(p.point_at),
                p.radius,
                p.falloff,
                p.tightness,
            )
            .map(Light::Double),
        }
    }

    fn scalar(&self, p: [f64; 3]) -> f64 {
        match self {
            Light::Single(l) => f64::from(l.intensity(v32(p))),
            Light::Double(l) => l.intensity(DVec3::from(p)),
        }
    }

    fn batch(&self, points: &[[f64; 3]]) -> Vec<f64> {
        match self {
            Light::Single(l) => {
                let [xs, ys, zs] = [0, 1, 2].map(|i| points.iter().map(|p| p[i] as f32).collect());
                let xs: Vec<f32> = xs;
                let mut out = vec![0.0f32; points.len()];
                l.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
                out.into_iter().map(f64::from).collect()
            }
            Light::Double(l) => {
                let [xs, ys, zs] = [0, 1, 2].map(|i| points.iter().map(|p| p[i]).collect());
                let xs: Vec<f64> = xs;
                let mut out = vec![0.0f64; points.len()];
                l.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
                out
            }
        }
    }

    fn points(&self, points: &[[f64; 3]]) -> Vec<f64> {
        match self {
            Light::Single(l) => {
                let pts: Vec<Vec3> = points.iter().map(|&p| v32(p)).collect();
                let mut out = vec![0.0f32; points.len()];
                l.intensity_points(&pts, &mut out).unwrap();
                out.into_iter().map(f64::from).collect()
            }
            Light::Double(l) => {
                let pts: Vec<DVec3> = points.iter().map(|&p| DVec3::from(p)).collect();
                let mut out = vec![0.0f64; points.len()];
                l.intensity_points(&pts, &mut out).unwrap();
                out
            }
        }
    }

    fn cos(&self, c: f64) -> f64 {
        match self {
            Light::Single(l) => f64::from(l.intensity_cos(c as f32)),
            Light::Double(l) => l.intensity_cos(c),
        }
    }

    fn cos_batch(&self, cs: &[f64]) -> Vec<f64> {
        match self {
            Light::Single(l) => {
                let c: Vec<f32> = cs.iter().map(|&c| c as f32).collect();
                let mut out = vec![0.0f32; cs.len()];
                l.intensity_cos_batch(&c, &mut out).unwrap();
                out.into_iter().map(f64::from).collect()
            }
            Light::Double(l) => {
                let mut out = vec![0.0f64; cs.len()];
                l.intensity_cos_batch(cs, &mut out).unwrap();
                out
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Checking and reporting.
// ---------------------------------------------------------------------------

/// Failures kept for the message; the count goes on.
const MAX_REPORTED: usize = 12;

/// The worst error/tolerance of one kind of evaluation, and every failure.
#[derive(Default)]
struct Worst {
    ratio: f64,
    at: String,
}

#[derive(Default)]
struct Sweep {
    checked: usize,
    failures: usize,
    report: String,
    worst: std::collections::BTreeMap<String, Worst>,
    summary: std::collections::BTreeMap<String, Worst>,
}

/// Everything a check needs to say where it failed.
struct Sample<'a> {
    /// Width and tier, such as "F32 Precise": the summary's key.
    tier: &'a str,
    group: &'a str,
    case: &'a dyn std::fmt::Debug,
    point: [f64; 3],
    theta: Option<f64>,
}

impl Sweep {
    fn fail(&mut self, what: std::fmt::Arguments<'_>) {
        self.failures += 1;
        if self.failures <= MAX_REPORTED {
            let _ = writeln!(self.report, "{what}");
        }
    }

    /// `got` is finite, in [0, 1] and within `tol` of `exact`.
    fn value(&mut self, s: &Sample<'_>, path: &str, got: f64, exact: f64, tol: f64) {
        self.checked += 1;
        let err = (got - exact).abs();
        let ok_range = (0.0..=1.0).contains(&got);
        if !ok_range || !(err <= tol) {
            self.fail(format_args!(
                "{} {path}: {:?} point {:?} θ={:?}: got {got:e}, exact {exact:e}, \
                 error {err:e} > tolerance {tol:e} (or out of [0,1])",
                s.group, s.case, s.point, s.theta
            ));
        }
        let ratio = if tol > 0.0 {
            err / tol
        } else if err == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        let at = || format!("{:?} θ={:?} point {:?}", s.case, s.theta, s.point);
        let kind = if path.contains("vs batch") {
            "scalar vs batch agreement"
        } else {
            "error vs exact"
        };
        for (map, key) in [
            (&mut self.worst, format!("{} {path}", s.group)),
            (&mut self.summary, format!("{} {kind}", s.tier)),
        ] {
            let w = map.entry(key).or_default();
            if ratio > w.ratio || w.at.is_empty() {
                w.ratio = w.ratio.max(ratio);
                w.at = at();
            }
        }
    }

    /// `got` is exactly `want`.
    fn exact(&mut self, s: &Sample<'_>, path: &str, got: f64, want: f64) {
        self.checked += 1;
        if got.to_bits() != want.to_bits() && !(got == 0.0 && want == 0.0) {
            self.fail(format_args!(
                "{} {path}: {:?} point {:?} θ={:?}: got {got:e}, must be exactly {want:e}",
                s.group, s.case, s.point, s.theta
            ));
        }
    }

    /// Prints the worst ratio per tier (and, with `STABILITY_DETAIL` set,
    /// per case and path) and fails on any failure.
    fn finish(self, name: &str) {
        if std::env::var_os("STABILITY_DETAIL").is_some() {
            for (key, w) in &self.worst {
                println!(
                    "{name}: {key}: worst error/tolerance {:.3e}  at {}",
                    w.ratio, w.at
                );
            }
        }
        for (key, w) in &self.summary {
            println!(
                "SUMMARY {name}: {key}: worst error/tolerance {:.3e}  at {}",
                w.ratio, w.at
            );
        }
        println!(
            "{name}: {} checks, {} failures",
            self.checked, self.failures
        );
        assert!(
            self.failures == 0,
            "{name}: {} of {} checks failed; first ones:\n{}",
            self.failures,
            self.checked,
            self.report
        );
    }
}

/// How closely scalar and batch must agree. They see the angle through
/// different roundings (with or without FMA), each within the precise
/// tier's angle slack δ of the exact θ, and each value within the tier's
/// absolute error; so they may differ by the exact attenuation's whole
/// range over [θ − δ, θ + δ] (at a hard edge they fall on different sides;
/// near 90° with a small tightness they straddle the exact value: fuzz
/// crash 1 below) plus twice the absolute error.
fn agreement(spot: &RefSpot, w: Width, accuracy: Accuracy, theta: Option<f64>) -> f64 {
    let Some(theta) = theta else {
        return 0.0;
    };
    let p = w.precise();
    let delta = theta * p.angle_rel + p.angle_abs;
    let inner = spot.at_angle((theta - delta).max(0.0));
    let outer = spot.at_angle((theta + delta).min(PI));
    (inner - outer).abs() + 2.0 * w.tier(accuracy).abs
}

/// Evaluates `points` of one light under every tier and kernel, through the
/// scalar, batch and points paths, and checks them against the reference.
/// `known(i, theta)` says which samples have an exactly known answer.
fn check_light(
    sweep: &mut Sweep,
    name: &str,
    w: Width,
    p: &Params,
    points: &[[f64; 3]],
    known: &dyn Fn(usize, Option<f64>) -> Known,
) {
    let points: Vec<[f64; 3]> = points.iter().map(|&q| w.round3(q)).collect();
    let exact = Exact::new(w, p).expect("the sweep's lights have an axis");
    let thetas: Vec<Option<f64>> = points.iter().map(|&q| exact.angle(q)).collect();
    let values: Vec<f64> = thetas.iter().map(|&t| exact.at_angle(t)).collect();
    for accuracy in TIERS {
        let tier = w.tier(accuracy);
        let tol: Vec<f64> = thetas.iter().map(|&t| exact.tolerance(tier, t)).collect();
        let agree: Vec<f64> = thetas
            .iter()
            .map(|&t| agreement(&exact.spot, w, accuracy, t))
            .collect();
        let tier_name = format!("{w:?} {accuracy:?}");
        let group = format!("{name} {tier_name}");
        let mut scalar = None;
        for kernel in Kernel::supported() {
            let light = Light::build(w, p, accuracy, kernel).unwrap();
            let scalar = scalar
                .get_or_insert_with(|| points.iter().map(|&q| light.scalar(q)).collect::<Vec<_>>());
            let batch = light.batch(&points);
            let via_points = light.points(&points);
            let kernel_path = format!("batch {kernel:?}");
            for i in 0..points.len() {
                let s = Sample {
                    tier: &tier_name,
                    group: &group,
                    case: p,
                    point: points[i],
                    theta: thetas[i],
                };
                if kernel == Kernel::Portable {
                    sweep.value(&s, "scalar", scalar[i], values[i], tol[i]);
                }
                sweep.value(&s, &kernel_path, batch[i], values[i], tol[i]);
                sweep.value(&s, "points", via_points[i], values[i], tol[i]);
                sweep.value(&s, "scalar vs batch", batch[i], scalar[i], agree[i]);
                if let Known::Is(v) = known(i, thetas[i]) {
                    if kernel == Kernel::Portable {
                        sweep.exact(&s, "scalar", scalar[i], v);
                    }
                    sweep.exact(&s, &kernel_path, batch[i], v);
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Narrow cones: the ladder of `sweep::CONE_LADDER`, from 0.001°.
// ---------------------------------------------------------------------------

#[test]
fn narrow_cones_meet_the_tier_bound_on_every_path() {
    let mut sweep = Sweep::default();
    for (p, points) in narrow_cone_cases() {
        for w in WIDTHS {
            check_light(&mut sweep, "narrow", w, &p, &points, &known_dark);
        }
    }
    sweep.finish("narrow_cones");
}

#[test]
fn narrow_cones_through_the_cosine_api_meet_the_tier_bound() {
    // The cosine is exact as given; the reference takes its angle in f64.
    let mut sweep = Sweep::default();
    for (radius, falloff) in CONE_LADDER {
        for t in LADDER_TIGHTNESS {
            let p = Params::cone([0.0; 3], [0.0, 0.0, 1.0], radius, falloff, t);
            let f = falloff.to_radians();
            for w in WIDTHS {
                let cosines: Vec<f64> = linspace(0.0, 1.5 * f, 2000)
                    .chain(around(radius.to_radians()))
                    .chain(around(f))
                    .map(|theta| w.round(theta.cos()))
                    .collect();
                check_cosines(&mut sweep, "narrow cos", w, &p, &cosines);
            }
        }
    }
    sweep.finish("narrow_cones_cos");
}

/// `intensity_cos` and `intensity_cos_batch` against the reference at
/// `acos(c)`, every tier and kernel; exactly 0 for `c <= 0` and NaN, and the
/// value at 0° for `c >= 1`.
fn check_cosines(sweep: &mut Sweep, name: &str, w: Width, p: &Params, cosines: &[f64]) {
    let exact = Exact::new(w, p).unwrap();
    let theta = |c: f64| (c > 0.0).then(|| c.min(1.0).acos());
    for accuracy in TIERS {
        let tier = w.tier(accuracy);
        let tier_name = format!("{w:?} {accuracy:?}");
        let group = format!("{name} {tier_name}");
        for kernel in Kernel::supported() {
            let light = Light::build(w, p, accuracy, kernel).unwrap();
            let batch = light.cos_batch(cosines);
            for (i, &c) in cosines.iter().enumerate() {
                let th = theta(c);
                let s = Sample {
                    tier: &tier_name,
                    group: &group,
                    case: p,
                    point: [c, f64::NAN, f64::NAN],
                    theta: th,
                };
                let want = exact.at_angle(th);
                let tol = exact.tolerance(tier, th);
                let scalar = light.cos(c);
                sweep.value(&s, "cos scalar", scalar, want, tol);
                sweep.value(&s, &format!("cos batch {kernel:?}"), batch[i], want, tol);
                let agree = agreement(&exact.spot, w, accuracy, th);
                sweep.value(&s, "cos scalar vs batch", batch[i], scalar, agree);
                if th.is_none() {
                    sweep.exact(&s, "cos scalar", scalar, 0.0);
                    sweep.exact(&s, "cos batch", batch[i], 0.0);
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------
// High tightness near the axis; tightness 100 near 90°.
// ---------------------------------------------------------------------------

/// Tightness 63 to 1000 near the axis: `sweep::high_tightness_cases`.
#[test]
fn high_tightness_near_the_axis_keeps_the_bound() {
    let mut sweep = Sweep::default();
    for (p, points) in high_tightness_cases() {
        for w in WIDTHS {
            check_light(&mut sweep, "tight", w, &p, &points, &known_dark);
        }
    }
    sweep.finish("high_tightness");
}

/// Tightness 100 (and 100.25, 10, 1) from 80° to 100°:
/// `sweep::near_90_cases`.
#[test]
fn tightness_100_near_90_degrees_gives_tiny_finite_values() {
    let mut sweep = Sweep::default();
    for (p, points) in near_90_cases() {
        for w in WIDTHS {
            check_light(&mut sweep, "near 90", w, &p, &points, &known_dark);
        }
    }
    sweep.finish("near_90");
}

// ---------------------------------------------------------------------------
// Every edge configuration of SEMANTICS.md.
// ---------------------------------------------------------------------------

/// (radius, falloff) pairs for each consequence SEMANTICS.md lists.
const EDGE_CONFIGS: [(&str, f64, f64); 17] = [
    ("radius == falloff", 15.0, 15.0),
    ("radius == falloff, narrow", 0.01, 0.01),
    ("radius > falloff", 25.0, 15.0),
    ("radius > falloff, falloff 0", 25.0, 0.0),
    ("radius 90", 90.0, 30.0),
    ("radius past 90", 95.0, 30.0),
    ("radius past 90, falloff past", 120.0, 150.0),
    ("radius 180", 180.0, 10.0),
    ("radius 270", 270.0, 10.0),
    ("radius 370 (cos of 10)", 370.0, 380.0),
    ("negative both", -20.0, -30.0),
    ("negative radius", -20.0, 30.0),
    ("negative falloff", 20.0, -30.0),
    ("radius 0 falloff 90", 0.0, 90.0),
    ("falloff past 90", 20.0, 95.0),
    ("falloff exactly 90", 20.0, 90.0),
    ("radius 0 falloff 0", 0.0, 0.0),
];

#[test]
fn semantics_edge_configurations_match_the_reference() {
    let mut sweep = Sweep::default();
    for (_, radius, falloff) in EDGE_CONFIGS {
        for t in [0.0, 1.0, 2.0, 7.3, 50.0] {
            for (location, point_at) in setups() {
                let p = Params::cone(location, point_at, radius, falloff, t);
                let (r, f) = (radius.abs().to_radians(), falloff.abs().to_radians());
                let thetas: Vec<f64> = linspace(0.0, PI, 3000)
                    .chain(around(r.min(PI)))
                    .chain(around(f.min(PI)))
                    .chain(around(FRAC_PI_2))
                    .collect();
                let points = points_at_angles(&p, &thetas, &[0.5, 20.0, 1000.0]);
                let known = |_: usize, theta: Option<f64>| edge_known(&p, theta);
                for w in WIDTHS {
                    check_light(&mut sweep, "edges", w, &p, &points, &known);
                    let cosines: Vec<f64> = thetas.iter().map(|t| w.round(t.cos())).collect();
                    check_cosines(&mut sweep, "edges cos", w, &p, &cosines);
                }
            }
        }
    }
    sweep.finish("edge_configurations");
}

/// Beyond the bound: behind the light exactly 0; with tightness 0, exactly
/// 1 well inside the radius cone and exactly 0 well beyond the lit cone
/// (POV-Ray's smoothstep is exactly 1 and 0 there).
fn edge_known(p: &Params, theta: Option<f64>) -> Known {
    let (Known::Bound, Some(theta)) = (known_dark(0, theta), theta) else {
        return known_dark(0, theta);
    };
    if p.tightness != 0.0 {
        return Known::Bound;
    }
    let (cos_radius, radius) = cos_and_angle(p.radius);
    let (_, falloff) = cos_and_angle(p.falloff);
    // POV-Ray's band exists only while cos(radius) > 0; 1e-12 keeps 90°
    // itself (whose f64 cosine is 6e-17) on the no-band side.
    let band = cos_radius > 1e-12;
    let full_to = if band { radius } else { FRAC_PI_2 };
    let lit_to = if band {
        radius.max(falloff).min(FRAC_PI_2)
    } else {
        FRAC_PI_2
    };
    if theta < full_to.min(FRAC_PI_2) * (1.0 - EDGE_MARGIN) - EDGE_SLACK {
        Known::Is(1.0)
    } else if theta > lit_to * (1.0 + EDGE_MARGIN) + EDGE_SLACK {
        Known::Is(0.0)
    } else {
        Known::Bound
    }
}

/// Relative and absolute (radians) margins around a cone edge beyond which
/// the f32 path, whose angle error is a few 2^-24 (rounded axis and offsets),
/// cannot be on the wrong side of it.
const EDGE_MARGIN: f64 = 1e-3;
const EDGE_SLACK: f64 = 1e-5;

/// cos of an angle in degrees, and the angle (radians) folded into [0, π].
fn cos_and_angle(deg: f64) -> (f64, f64) {
    let r = (deg.abs() % 360.0).to_radians();
    let folded = if r > PI { 2.0 * PI - r } else { r };
    (r.cos(), folded)
}

// ---------------------------------------------------------------------------
// Extreme geometry: the lights and points of `sweep::extreme_cases`.
// ---------------------------------------------------------------------------

#[test]
fn extreme_geometry_stays_finite_in_range_and_within_bound() {
    let mut sweep = Sweep::default();
    for w in WIDTHS {
        for case in extreme_cases(w) {
            // Rotated, so that each point visits several lane positions
            // (and the tail) of every kernel.
            for rotation in [0, 1, 5, 11] {
                let mut items = case.points.clone();
                let len = items.len();
                items.rotate_left(rotation % len);
                let (points, known): (Vec<_>, Vec<_>) = items.into_iter().unzip();
                let known = |i: usize, theta: Option<f64>| match known[i] {
                    Known::Bound => known_dark(i, theta),
                    is => is,
                };
                let name = format!("extreme {}", case.name);
                check_light(&mut sweep, &name, w, &case.params, &points, &known);
            }
        }
    }
    sweep.finish("extreme_geometry");
}

/// Regression test for a crate bug the extreme-geometry sweep found in
/// 00a282a: for an offset whose largest component is 2^1023 or more, the
/// robust path scaled by `pow2i(-1023)`, which is below the normal range and
/// came out as 0, so every such point got 0 (scalar and batch, every kernel
/// and tier). Fixed in 44597ba (`scaled_offset` scales with `scalbn`).
#[test]
fn dspotlight_offsets_from_2_pow_1023_up_keep_their_angle() {
    let max = f64::MAX;
    let cases = [
        // (location, point_at, point, exact attenuation)
        ([0.0; 3], [1.0, 0.0, 0.0], [max, 0.0, 0.0], 1.0),
        ([0.0; 3], [0.0, 0.0, 1.0], [0.0, 0.0, max], 1.0),
        ([0.0; 3], [0.0, 0.0, -1.0], [0.0, 0.0, -max], 1.0),
        ([0.0; 3], [0.0, 0.0, 1.0], [0.0, 0.0, 2f64.powi(1023)], 1.0),
        ([max, 0.0, 0.0], [-max, 0.0, 0.0], [-max, 0.0, 0.0], 1.0),
        ([max, 0.0, 0.0], [-max, 0.0, 0.0], [0.0, 0.0, 0.0], 1.0),
        ([0.0; 3], [max; 3], [max; 3], 1.0),
        ([-max; 3], [max; 3], [1.0, 2.0, 3.0], 1.0),
    ];
    for (location, point_at, point, want) in cases {
        for accuracy in TIERS {
            for kernel in Kernel::supported() {
                let light = DSpotLight::builder(DVec3::from(location), DVec3::from(point_at))
                    .radius(10.0)
                    .falloff(20.0)
                    .tightness(7.3)
                    .accuracy(accuracy)
                    .kernel(kernel)
                    .build()
                    .unwrap();
                let scalar = light.intensity(DVec3::from(point));
                let mut out = [f64::NAN; 3];
                let [x, y, z] = point;
                light
                    .intensity_batch(&[x; 3], &[y; 3], &[z; 3], &mut out)
                    .unwrap();
                // The axis of the last two cases is (1,1,1)/√3 rounded: 1
                // within the f64 tiers' absolute error.
                let tol = F64_FAST.abs;
                assert!(
                    (scalar - want).abs() <= tol && out.iter().all(|o| (o - want).abs() <= tol),
                    "{location:?} → {point_at:?}, point {point:?}, {accuracy:?} {kernel:?}: \
                     scalar {scalar}, batch {out:?}, exact {want}"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Hostile input: every invalid parameter, through `new` and the builder.
// ---------------------------------------------------------------------------

/// A valid light to spoil one parameter of.
fn valid() -> Params {
    Params::cone([1.0, -2.0, 3.0], [4.0, 5.0, -6.0], 20.0, 30.0, 2.5)
}

/// The parameter names the errors use, and a setter for each.
type Setter = fn(&mut Params, f64);
const PARAMETERS: [(&str, Setter); 9] = [
    ("location.x", |p, v| p.location[0] = v),
    ("location.y", |p, v| p.location[1] = v),
    ("location.z", |p, v| p.location[2] = v),
    ("point_at.x", |p, v| p.point_at[0] = v),
    ("point_at.y", |p, v| p.point_at[1] = v),
    ("point_at.z", |p, v| p.point_at[2] = v),
    ("radius", |p, v| p.radius = v),
    ("falloff", |p, v| p.falloff = v),
    ("tightness", |p, v| p.tightness = v),
];

/// Both constructors, with every tier and kernel for the builder.
fn build_all_ways(w: Width, p: &Params) -> Vec<Result<Light, Error>> {
    let mut out = vec![Light::new(w, p)];
    for accuracy in TIERS {
        for kernel in Kernel::supported() {
            out.push(Light::build(w, p, accuracy, kernel));
        }
    }
    out
}

fn assert_rejected(w: Width, p: &Params, want: Error, mentions: &[String]) {
    for result in build_all_ways(w, p) {
        let err = result.err().unwrap_or_else(|| panic!("{w:?} {p:?}: built"));
        assert_eq!(err, want, "{w:?} {p:?}");
        let text = err.to_string();
        for m in mentions {
            assert!(text.contains(m.as_str()), "{text:?} must mention {m:?}");
        }
    }
}

#[test]
fn non_finite_parameters_are_rejected_naming_parameter_and_value() {
    for w in WIDTHS {
        for (name, set) in PARAMETERS {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut p = valid();
                set(&mut p, bad);
                let want = Error::NonFinite {
                    parameter: name,
                    value: bad,
                };
                assert_rejected(w, &p, want, &[name.to_string(), bad.to_string()]);
            }
        }
    }
}

#[test]
fn negative_tightness_is_rejected_naming_its_value() {
    for w in WIDTHS {
        let e = w.extremes();
        for bad in [-1.0, -0.1, -2.5e-30, -e.tiny, -e.max] {
            let mut p = valid();
            p.tightness = bad;
            let value = w.round(bad);
            let want = Error::Negative {
                parameter: "tightness",
                value,
            };
            assert_rejected(w, &p, want, &["tightness".into(), value.to_string()]);
        }
        // -0.0 is not below 0, and behaves as tightness 0.
        let mut p = valid();
        p.tightness = -0.0;
        let axis_point = [0, 1, 2].map(|i| 2.0 * p.point_at[i] - p.location[i]);
        for light in build_all_ways(w, &p) {
            assert_eq!(light.unwrap().scalar(axis_point), 1.0);
        }
    }
}

#[test]
fn point_at_equal_to_location_is_rejected_naming_the_point() {
    for w in WIDTHS {
        let e = w.extremes();
        for l in [
            [0.0, 0.0, 0.0],
            [1.0, -2.0, 3.0],
            [e.max, -e.max, e.tiny],
            [e.subnormal, 0.0, -e.subnormal],
        ] {
            let p = Params::cone(l, l, 20.0, 30.0, 1.0);
            let want = Error::NoAxis { point: l };
            let mut mentions = vec!["point_at".to_string(), "location".to_string()];
            mentions.extend(l.iter().map(|c| c.to_string()));
            assert_rejected(w, &p, want, &mentions);
        }
        // Signed zeros are equal points.
        let p = Params::cone([0.0, -0.0, 0.0], [-0.0, 0.0, 0.0], 20.0, 30.0, 1.0);
        for result in build_all_ways(w, &p) {
            assert!(matches!(result, Err(Error::NoAxis { .. })), "{result:?}");
        }
    }
}

#[test]
fn out_of_range_but_finite_parameters_are_accepted_as_povray_does() {
    // POV-Ray has no range checks: any finite angle, any tightness >= 0.
    for w in WIDTHS {
        let e = w.extremes();
        for (radius, falloff, t) in [
            (-e.max, e.max, e.max),
            (1e30, -1e30, 1e30),
            (e.tiny, -e.tiny, e.tiny),
            (-720.0, 1080.5, 0.0),
        ] {
            let mut p = valid();
            (p.radius, p.falloff, p.tightness) = (radius, falloff, t);
            for light in build_all_ways(w, &p) {
                let light = light.unwrap();
                let axis_point = [0, 1, 2].map(|i| 2.0 * p.point_at[i] - p.location[i]);
                let v = light.scalar(axis_point);
                assert!((0.0..=1.0).contains(&v), "{p:?}: {v}");
            }
        }
    }
}

#[test]
fn unsupported_kernels_are_rejected_naming_the_kernel() {
    for kernel in Kernel::ALL.into_iter().filter(|k| !k.is_supported()) {
        for w in WIDTHS {
            let err = Light::build(w, &valid(), Accuracy::Precise, kernel).unwrap_err();
            assert_eq!(err, Error::UnsupportedKernel { kernel });
            assert!(err.to_string().contains(&format!("{kernel:?}")), "{err}");
        }
    }
}

/// A value no evaluation can produce, to see that `out` is untouched.
const SENTINEL: f64 = 7.25;

#[test]
fn mismatched_batch_lengths_fail_and_leave_out_untouched() {
    let light = SpotLight::new(Vec3::ZERO, Vec3::Z, 20.0, 30.0, 2.0).unwrap();
    let dlight = DSpotLight::new(DVec3::ZERO, DVec3::Z, 20.0, 30.0, 2.0).unwrap();
    let s = SENTINEL as f32;
    // (xs, ys, zs, out) lengths, and the error's parameter and lengths.
    let cases = [
        ([5, 4, 5, 5], "ys", 5, 4),
        ([5, 5, 6, 5], "zs", 5, 6),
        ([5, 5, 5, 0], "out", 5, 0),
        ([0, 1, 1, 1], "ys", 0, 1),
        ([17, 17, 17, 16], "out", 17, 16),
    ];
    for ([nx, ny, nz, no], parameter, expected, found) in cases {
        let want = Error::LengthMismatch {
            parameter,
            expected,
            found,
        };
        let mut out = vec![s; no];
        let err = light
            .intensity_batch(&vec![0.1; nx], &vec![0.2; ny], &vec![1.0; nz], &mut out)
            .unwrap_err();
        assert_eq!(err, want);
        assert!(out.iter().all(|&o| o == s));
        let text = err.to_string();
        for m in [
            parameter.to_string(),
            expected.to_string(),
            found.to_string(),
        ] {
            assert!(text.contains(&m), "{text:?} must mention {m}");
        }
        let mut dout = vec![SENTINEL; no];
        let err = dlight
            .intensity_batch(&vec![0.1; nx], &vec![0.2; ny], &vec![1.0; nz], &mut dout)
            .unwrap_err();
        assert_eq!(err, want);
        assert!(dout.iter().all(|&o| o == SENTINEL));
    }
    for (n, no) in [(3, 2), (0, 5), (300, 299), (257, 256)] {
        let want = Error::LengthMismatch {
            parameter: "out",
            expected: n,
            found: no,
        };
        let mut out = vec![s; no];
        let pts = vec![Vec3::Z; n];
        assert_eq!(light.intensity_points(&pts, &mut out), Err(want));
        assert!(out.iter().all(|&o| o == s));
        assert_eq!(
            light.intensity_cos_batch(&vec![0.5; n], &mut out),
            Err(want)
        );
        assert!(out.iter().all(|&o| o == s));
        let mut dout = vec![SENTINEL; no];
        let dpts = vec![DVec3::Z; n];
        assert_eq!(dlight.intensity_points(&dpts, &mut dout), Err(want));
        assert!(dout.iter().all(|&o| o == SENTINEL));
        assert_eq!(
            dlight.intensity_cos_batch(&vec![0.5; n], &mut dout),
            Err(want)
        );
        assert!(dout.iter().all(|&o| o == SENTINEL));
    }
}

#[test]
fn empty_and_odd_length_batches_work_on_every_kernel() {
    let mut sweep = Sweep::default();
    let p = valid();
    for n in [0, 1, 2, 3, 7, 15, 16, 17, 31, 33, 255, 256, 257, 1000] {
        let points: Vec<[f64; 3]> = (0..n)
            .map(|i| at(&p, i as f64 * 0.003, i as f64, 3.0))
            .collect();
        for w in WIDTHS {
            check_light(
                &mut sweep,
                &format!("length {n}"),
                w,
                &p,
                &points,
                &known_dark,
            );
        }
    }
    sweep.finish("batch_lengths");
}

// ---------------------------------------------------------------------------
// Arbitrary bit patterns for every input of every public function.
// ---------------------------------------------------------------------------

/// Any f32 bit pattern (so mostly huge and tiny magnitudes), every class of
/// special value, and ordinary values.
fn any_f32() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => any::<u32>().prop_map(|b| f64::from(f32::from_bits(b))),
        1 => proptest::num::f32::ANY.prop_map(f64::from),
        2 => (-100.0f32..100.0).prop_map(f64::from),
    ]
    .boxed()
}

/// As [`any_f32`], for f64.
fn any_f64() -> BoxedStrategy<f64> {
    prop_oneof![
        3 => any::<u64>().prop_map(f64::from_bits),
        1 => proptest::num::f64::ANY,
        2 => -100.0f64..100.0,
    ]
    .boxed()
}

fn any_value(w: Width) -> BoxedStrategy<f64> {
    match w {
        Width::F32 => any_f32(),
        Width::F64 => any_f64(),
    }
}

/// A light from arbitrary values, points to evaluate it at and cosines.
#[derive(Clone, Debug)]
struct Hostile {
    params: Params,
    /// How to place each point (see [`Hostile::points`]) and its raw values.
    points: Vec<(u8, [f64; 3])>,
    cosines: Vec<f64>,
}

fn hostile(w: Width) -> impl Strategy<Value = Hostile> {
    let v = move || any_value(w);
    let v3 = move || [v(), v(), v()];
    (
        v3(),
        v3(),
        [v(), v(), v()],
        proptest::collection::vec((0u8..4, v3()), 0..40),
        proptest::collection::vec(v(), 0..40),
    )
        .prop_map(
            |(location, point_at, [radius, falloff, tightness], points, cosines)| Hostile {
                params: Params::cone(location, point_at, radius, falloff, tightness),
                points,
                cosines,
            },
        )
}

impl Hostile {
    /// Raw values as points anywhere, as offsets from the light, along its
    /// axis with a small sideways step, or very close to the light.
    fn points(&self) -> Vec<[f64; 3]> {
        let l = self.params.location;
        let a = [0, 1, 2].map(|i| self.params.point_at[i] - l[i]);
        self.points
            .iter()
            .map(|&(mode, r)| match mode {
                0 => r,
                1 => [0, 1, 2].map(|i| l[i] + r[i]),
                2 => [0, 1, 2].map(|i| l[i] + a[i] * r[0].abs() + 1e-7 * r[(i + 1) % 3]),
                _ => [0, 1, 2].map(|i| l[i] + 1e-30 * r[i]),
            })
            .collect()
    }
}

/// The errors `p` may be rejected with (each a documented reason, naming
/// the parameter and its value as the light's type stores it); empty if it
/// must be accepted.
fn allowed_errors(w: Width, p: &Params) -> Vec<Error> {
    let mut q = *p;
    q.location = w.round3(p.location);
    q.point_at = w.round3(p.point_at);
    let named = [
        ("location.x", q.location[0]),
        ("location.y", q.location[1]),
        ("location.z", q.location[2]),
        ("point_at.x", q.point_at[0]),
        ("point_at.y", q.point_at[1]),
        ("point_at.z", q.point_at[2]),
        ("radius", w.round(p.radius)),
        ("falloff", w.round(p.falloff)),
        ("tightness", w.round(p.tightness)),
    ];
    let mut out: Vec<Error> = named
        .iter()
        .filter(|(_, v)| !v.is_finite())
        .map(|&(parameter, value)| Error::NonFinite { parameter, value })
        .collect();
    let t = w.round(p.tightness);
    if t < 0.0 && t.is_finite() {
        out.push(Error::Negative {
            parameter: "tightness",
            value: t,
        });
    }
    let finite = q.location.iter().chain(&q.point_at).all(|c| c.is_finite());
    if finite && q.location == q.point_at {
        out.push(Error::NoAxis { point: q.location });
    }
    out
}

fn check_hostile(w: Width, h: &Hostile) -> Result<(), TestCaseError> {
    let p = &h.params;
    let allowed = allowed_errors(w, p);
    for result in build_all_ways(w, p) {
        match result {
            Ok(_) => prop_assert!(
                allowed.is_empty(),
                "built, but must fail with one of {allowed:?}"
            ),
            Err(e) => prop_assert!(allowed.contains(&e), "{e:?} is not one of {allowed:?}"),
        }
    }
    if allowed.is_empty() {
        let mut sweep = Sweep::default();
        let points = h.points();
        check_light(&mut sweep, "arbitrary", w, p, &points, &known_dark);
        check_cosines(&mut sweep, "arbitrary", w, p, &h.cosines);
        prop_assert!(sweep.failures == 0, "{}", sweep.report);
    }
    Ok(())
}

/// The smoothstep's error bound for f32: p = num/den carries three
/// roundings (3·2^-24 relative), which the cubic's slope (at most 1.5)
/// turns into 4.5·2^-24; evaluating the cubic adds three roundings of
/// numbers at most 1. 7.5·2^-24 < 2^-21.
const SMOOTHSTEP_F32_TOLERANCE: f64 = 1.0 / (1u64 << 21) as f64;
/// For f64 the same budget, 7.5·2^-53, holds for the crate and for the f64
/// reference below: 15·2^-53 < 2^-49.
const SMOOTHSTEP_F64_TOLERANCE: f64 = 1.0 / (1u64 << 49) as f64;

/// POV-Ray's smoothstep in f64, with the edges' rules of the docs.
fn smoothstep_reference(e0: f64, e1: f64, x: f64) -> f64 {
    if !(x >= e0) {
        return 0.0;
    }
    if !(x < e1) {
        return 1.0;
    }
    let (mut num, mut den) = (x - e0, e1 - e0);
    if den.is_infinite() {
        (num, den) = (x / 4.0 - e0 / 4.0, e1 / 4.0 - e0 / 4.0);
    }
    let p = (num / den).clamp(0.0, 1.0);
    p * p * (3.0 - 2.0 * p)
}

fn check_smoothstep(
    e0: f64,
    e1: f64,
    x: f64,
    got: f64,
    tolerance: f64,
) -> Result<(), TestCaseError> {
    prop_assert!(
        (0.0..=1.0).contains(&got),
        "smoothstep({e0}, {e1}, {x}) = {got}"
    );
    if e0.is_infinite() || e1.is_infinite() {
        // No documented value between infinite edges; only the range.
        return Ok(());
    }
    let want = smoothstep_reference(e0, e1, x);
    if want == 0.0 || want == 1.0 && !(x < e1) {
        // The rules for x < edge0 and x >= edge1 are exact.
        prop_assert_eq!(got, want, "smoothstep({}, {}, {})", e0, e1, x);
    } else {
        prop_assert!(
            (got - want).abs() <= tolerance,
            "smoothstep({e0}, {e1}, {x}) = {got}, reference {want}"
        );
    }
    Ok(())
}

/// Regression (found by the smoothstep proptest): with `edge0 = -inf` and
/// `x < edge1`, the halving meant for overflowing edges computed
/// `inf / inf` and returned NaN, though the docs promise "never NaN". (The
/// limit of p as `edge0 → -inf` is 1, and with `edge1 = +inf` too, ½.)
#[test]
fn smoothstep_with_edge0_minus_infinity_is_not_nan() {
    let ninf = f64::NEG_INFINITY;
    for (e0, e1, x) in [
        (ninf, 0.0, -27.28226661682129),
        (ninf, 0.0, -5e-324),
        (ninf, f64::INFINITY, 0.0),
        (ninf, 1.0, ninf),
    ] {
        let s64 = smoothstep(e0, e1, x);
        let s32 = smoothstep(e0 as f32, e1 as f32, x as f32);
        assert!(
            (0.0..=1.0).contains(&s64),
            "smoothstep({e0}, {e1}, {x}) = {s64}"
        );
        assert!(
            (0.0..=1.0).contains(&s32),
            "smoothstep({e0}, {e1}, {x}) as f32 = {s32}"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1500,
        // Failures become named regression tests in this file instead.
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn arbitrary_f32_inputs_give_documented_errors_or_bounded_values(h in hostile(Width::F32)) {
        check_hostile(Width::F32, &h)?;
    }

    #[test]
    fn arbitrary_f64_inputs_give_documented_errors_or_bounded_values(h in hostile(Width::F64)) {
        check_hostile(Width::F64, &h)?;
    }

    #[test]
    fn smoothstep_of_arbitrary_f32_is_in_the_unit_interval_and_accurate(
        e0 in any_f32(), e1 in any_f32(), x in any_f32()
    ) {
        let got = smoothstep(e0 as f32, e1 as f32, x as f32);
        check_smoothstep(e0, e1, x, f64::from(got), SMOOTHSTEP_F32_TOLERANCE)?;
    }

    #[test]
    fn smoothstep_of_arbitrary_f64_is_in_the_unit_interval_and_accurate(
        e0 in any_f64(), e1 in any_f64(), x in any_f64()
    ) {
        check_smoothstep(e0, e1, x, smoothstep(e0, e1, x), SMOOTHSTEP_F64_TOLERANCE)?;
    }

    #[test]
    fn smoothstep_inside_ordinary_edges_is_accurate(
        e0 in -10.0f64..10.0, width in 1e-6f64..10.0, p in 0.0f64..1.0
    ) {
        // The bit patterns above rarely land strictly between the edges.
        let e1 = e0 + width;
        let x = e0 + p * width;
        check_smoothstep(e0, e1, x, smoothstep(e0, e1, x), SMOOTHSTEP_F64_TOLERANCE)?;
        let (a, b, y) = (e0 as f32, e1 as f32, x as f32);
        let (a64, b64, y64) = (f64::from(a), f64::from(b), f64::from(y));
        check_smoothstep(a64, b64, y64, f64::from(smoothstep(a, b, y)), SMOOTHSTEP_F32_TOLERANCE)?;
    }
}

// ---------------------------------------------------------------------------
// Inputs found by the fuzzer (`fuzz/fuzz_targets/evaluate.rs`), byte for
// byte, decoded the way the target decodes them.
// ---------------------------------------------------------------------------

/// Each crash: what it showed, and its bytes.
const FUZZ_CRASHES: [(&str, &[u8]); 1] = [(
    // F32, precise, AVX2: a light along +x, a point 4e-15 rad short of 90°
    // with tightness 0.058, where the exact value 0.145 lies between 0 (just
    // past 90°) and 0.46 (at the precise slack 1.7e-6 rad inside). The
    // scalar path gave 0.045, the batch 0.236: both within the bound of the
    // exact value, on opposite sides of it, so further apart than the
    // one-sided precise bound. Not a crate bug; the agreement check now
    // allows the two-sided range (see `agreement`).
    "scalar and batch straddle the exact value near 90° with tightness 0.058",
    &[
        200, 200, 0, 200, 200, 0, 0, 30, 49, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 0,
        0, 0, 10, 10, 255, 110, 110, 110, 61, 79, 255, 255, 110, 61, 0, 0, 0, 0, 0, 0, 200, 200,
        192, 200, 200, 200, 0, 200, 45, 1, 0, 0, 0, 0, 0, 0, 9, 0, 44, 255, 0, 0, 255, 245, 255,
        14, 255, 0, 200, 58, 10, 58, 255, 9, 30, 30, 30, 255, 9, 30, 30, 30,
    ],
)];

/// A decoded fuzz input: the light's width and parameters, points, cosines.
type FuzzInput = (Width, Params, Vec<[f64; 3]>, Vec<f64>);

/// A fuzz input as the target reads it: flag byte (bit 0: f64), then floats
/// of that width: location, point_at, radius, falloff, tightness, then
/// point triples (each also as an offset of 1e-3 from the light, and the
/// light itself last) and the same floats as cosines.
fn decode_fuzz_input(data: &[u8]) -> Option<FuzzInput> {
    let (&flags, rest) = data.split_first()?;
    let w = if flags & 1 == 0 {
        Width::F32
    } else {
        Width::F64
    };
    let v: Vec<f64> = match w {
        Width::F32 => rest
            .chunks_exact(4)
            .map(|c| f64::from(f32::from_le_bytes(c.try_into().unwrap())))
            .collect(),
        Width::F64 => rest
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect(),
    };
    if v.len() < 9 {
        return None;
    }
    let (p, tail) = v.split_at(9);
    let params = Params::cone([p[0], p[1], p[2]], [p[3], p[4], p[5]], p[6], p[7], p[8]);
    let mut points: Vec<[f64; 3]> = tail.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let n = points.len();
    for i in 0..n {
        let q = points[i];
        points.push(w.round3([0, 1, 2].map(|k| params.location[k] + q[k] * 1e-3)));
    }
    points.push(params.location);
    Some((w, params, points, tail.to_vec()))
}

#[test]
fn fuzz_crashes_hold_every_invariant() {
    let mut sweep = Sweep::default();
    for (what, bytes) in FUZZ_CRASHES {
        let (w, p, points, cosines) = decode_fuzz_input(bytes).expect("a whole light");
        println!("fuzz crash: {what}: {w:?} {p:?}");
        let allowed = allowed_errors(w, &p);
        for result in build_all_ways(w, &p) {
            match result {
                Ok(_) => assert!(allowed.is_empty(), "{what}: built, must fail: {allowed:?}"),
                Err(e) => assert!(allowed.contains(&e), "{what}: {e:?} not in {allowed:?}"),
            }
        }
        if allowed.is_empty() {
            check_light(&mut sweep, what, w, &p, &points, &known_dark);
            check_cosines(&mut sweep, what, w, &p, &cosines);
        }
    }
    sweep.finish("fuzz_crashes");
}
