//! The accuracy tiers of issue 3, tested with a seeded random sweep.
//!
//! Error is measured against the exact value of POV-Ray's formula for the
//! same inputs: `common::RefSpot`, an independent `f64` transcription of
//! SEMANTICS.md in versine form, fed the very `f32` (or `f64`) numbers the
//! light was given. The tolerance is the tier's (`common::Tier`):
//!
//! | tier | `f32` | `f64` |
//! |---|---|---|
//! | Precise | `2^-20 + spread(θ·2^-20 + 2^-22)` | `2^-44 + spread(θ·2^-44 + 2^-46)` |
//! | Fast | `2^-12 + spread(θ·2^-16 + 2^-18)` | the `f32` Precise bound |
//!
//! Lights are drawn over the domain the issue names (radius 0.001° to 80°,
//! log-uniform so narrow cones are covered; falloff up to 89°, above the
//! radius or at/below it for hard edges; tightness 0 to 100, integers and
//! not; light coordinates up to ±100, cones pointing anywhere; points 0.1 to
//! 1000 units from the light), and points are placed by angle, most of them
//! inside the cone or close to its edges, where the errors live.
//!
//! Every test checks the scalar `intensity` and `intensity_batch` on every
//! kernel this CPU supports. Run with `--nocapture` to see the worst
//! error/tolerance per tier and path; those are the numbers in the docs.

mod common;
#[path = "common/sweep.rs"]
mod sweep;

use std::f64::consts::{FRAC_PI_2, PI};

use common::{tier32, tier64, tier_name, RefSpot, Tier, F32_PRECISE, F64_PRECISE, TIERS};
use spotlight::glam::Vec3;
use spotlight::{Accuracy, Attenuation, Kernel, Real};
use sweep::{
    at_jump, dot, dvec3, normalized, point_at_angle, random_angle, random_light, random_points,
    sweep_cases, to_f32_exact, vec3, Rng, Spec, CLOSEST_F32, CLOSEST_F64, F32_SWEEP_SEED,
    F64_SWEEP_SEED, MAX_POINTS_PER_LIGHT, MIN_POINTS_PER_LIGHT, SWEEP_LIGHTS,
};

/// Issue 3: "the scalar and batch paths of the precise tier agree within
/// 2^-20".
const SCALAR_BATCH_AGREEMENT: f64 = 1.0 / (1u64 << 20) as f64;

/// How many failing samples a test prints before it gives up listing them.
const MAX_REPORTED_FAILURES: usize = 12;

// The lights and points (the seeded PRNG, the light parameters, the random
// lights, angles and points, and the sweep's sizes and seeds) are in
// `tests/common/sweep.rs`, shared with the GPU tests.

// ---------------------------------------------------------------------------
// Bookkeeping: worst error/tolerance per path, and the failing samples.

/// The worst error/tolerance seen on one path (tier and kernel), over all
/// samples and over those away from the attenuation's jumps.
struct Worst {
    label: String,
    samples: u64,
    ratio: f64,
    at: String,
    smooth_ratio: f64,
}

/// Every path's worst case, in the order first seen.
#[derive(Default)]
struct Report {
    paths: Vec<Worst>,
    failures: Vec<String>,
    failure_count: u64,
}

impl Report {
    /// Records one sample: `observed` against `expected` with `tolerance`.
    /// `at_jump` says the sample lies within the angle slack of a jump of
    /// the attenuation (a hard edge, the 90° cut, or a band narrower than
    /// the slack): there any value between the two sides passes, and the
    /// ratio says little, so the report also gives the worst ratio of the
    /// other samples. `context` describes the sample; it is only built when
    /// needed.
    fn record(
        &mut self,
        label: &str,
        observed: f64,
        expected: f64,
        tolerance: f64,
        at_jump: bool,
        context: impl Fn() -> String,
    ) {
        let error = (observed - expected).abs();
        // NaN is an error of its own: it never compares.
        let ratio = if error.is_nan() {
            f64::INFINITY
        } else {
            error / tolerance
        };
        let i = match self.paths.iter().position(|w| w.label == label) {
            Some(i) => i,
            None => {
                self.paths.push(Worst {
                    label: label.to_string(),
                    samples: 0,
                    ratio: 0.0,
                    at: String::new(),
                    smooth_ratio: 0.0,
                });
                self.paths.len() - 1
            }
        };
        let w = &mut self.paths[i];
        w.samples += 1;
        let describe = || {
            format!(
                "{label}: observed {observed:e}, expected {expected:e}, error {error:e}, \
                 tolerance {tolerance:e} (ratio {ratio:.3}); {}",
                context()
            )
        };
        if ratio > w.ratio {
            w.ratio = ratio;
            w.at = describe();
        }
        if !at_jump {
            w.smooth_ratio = w.smooth_ratio.max(ratio);
        }
        if ratio > 1.0 {
            self.failure_count += 1;
            if self.failures.len() < MAX_REPORTED_FAILURES {
                self.failures.push(describe());
            }
        }
    }

    /// Prints every path's worst ratio and fails if any exceeded 1.
    fn finish(self, title: &str) {
        println!("== {title}");
        for w in &self.paths {
            println!(
                "{:<32} samples {:>8}  worst error/tolerance {:.4} ({:.4} away from jumps)",
                w.label, w.samples, w.ratio, w.smooth_ratio
            );
        }
        if let Some(w) = self.paths.iter().max_by(|a, b| a.ratio.total_cmp(&b.ratio)) {
            println!("   worst of all: {}", w.at);
        }
        assert!(
            self.failure_count == 0,
            "{title}: {} samples over the tolerance; the first ones:\n{}",
            self.failure_count,
            self.failures.join("\n")
        );
    }
}

fn soa32(points: &[[f64; 3]]) -> [Vec<f32>; 3] {
    [0, 1, 2].map(|i| points.iter().map(|p| p[i] as f32).collect())
}

/// The exact value and angle at each point.
fn exact_values(reference: &RefSpot, points: &[[f64; 3]]) -> Vec<(f64, f64)> {
    points
        .iter()
        .map(|&p| (reference.at_point(p), reference.angle(p)))
        .collect()
}

/// Checks one light on `points` (exact in the light's float type) against
/// the reference: both tiers, the scalar path and every kernel's batch.
/// `light` builds the light for a tier and an optional kernel, `tier` gives
/// the tier's bound for the float type, `point` converts a point.
fn check_light<L: Attenuation>(
    spec: &Spec,
    points: &[[f64; 3]],
    report: &mut Report,
    prefix: &str,
    light: impl Fn(Accuracy, Option<Kernel>) -> L,
    tier: fn(Accuracy) -> Tier,
    point: fn([f64; 3]) -> L::Point,
) {
    let reference = spec.reference();
    let exact = &exact_values(&reference, points);
    let [xs, ys, zs] = [0, 1, 2].map(|c| {
        points
            .iter()
            .map(|p| L::Real::from_f64(p[c]))
            .collect::<Vec<_>>()
    });
    let mut out = vec![L::Real::ZERO; points.len()];
    let context = |i: usize| {
        move || {
            format!(
                "{spec:?}, point {:?}, angle {:e} rad",
                points[i], exact[i].1
            )
        }
    };
    for accuracy in TIERS {
        let tier = tier(accuracy);
        let tolerances: Vec<(f64, bool)> = exact
            .iter()
            .map(|&(_, theta)| {
                (
                    tier.tolerance(&reference, theta),
                    at_jump(spec, &tier, theta),
                )
            })
            .collect();
        let scalar_light = light(accuracy, None);
        let label = format!("{prefix}{} scalar", tier_name(accuracy));
        for (i, &p) in points.iter().enumerate() {
            let a = scalar_light.intensity(point(p));
            let (tol, jump) = tolerances[i];
            report.record(&label, a.to_f64(), exact[i].0, tol, jump, context(i));
        }
        for kernel in Kernel::supported() {
            let batch_light = light(accuracy, Some(kernel));
            out.fill(L::Real::from_f64(f64::NAN));
            batch_light
                .intensity_batch(&xs, &ys, &zs, &mut out)
                .expect("equal lengths");
            let label = format!("{prefix}{} batch {kernel:?}", tier_name(accuracy));
            for i in 0..points.len() {
                let (tol, jump) = tolerances[i];
                report.record(&label, out[i].to_f64(), exact[i].0, tol, jump, context(i));
            }
        }
    }
}

/// [`check_light`] for the `f32` light with `f32` points.
fn check_light32(spec: &Spec, points: &[[f64; 3]], report: &mut Report, prefix: &str) {
    let light = |accuracy, kernel| spec.light32(accuracy, kernel);
    check_light(spec, points, report, prefix, light, tier32, vec3);
}

/// The precise tier's scalar `intensity` against `intensity_batch` on
/// every kernel, for one `f32` light: issue 3 asks for agreement within
/// 2^-20.
fn check_agreement32(spec: &Spec, points: &[[f64; 3]], report: &mut Report, prefix: &str) {
    let reference = spec.reference();
    let [xs, ys, zs] = soa32(points);
    let scalar_light = spec.light32(Accuracy::Precise, None);
    let scalar: Vec<f32> = points
        .iter()
        .map(|&p| scalar_light.intensity(vec3(p)))
        .collect();
    let jumps: Vec<bool> = points
        .iter()
        .map(|&p| at_jump(spec, &F32_PRECISE, reference.angle(p)))
        .collect();
    let mut out = vec![0.0f32; points.len()];
    for kernel in Kernel::supported() {
        let light = spec.light32(Accuracy::Precise, Some(kernel));
        out.fill(f32::NAN);
        light.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
        let label = format!("{prefix}scalar vs batch {kernel:?}");
        for (i, &p) in points.iter().enumerate() {
            report.record(
                &label,
                f64::from(out[i]),
                f64::from(scalar[i]),
                SCALAR_BATCH_AGREEMENT,
                jumps[i],
                || format!("{spec:?}, point {p:?}, angle {:e} rad", reference.angle(p)),
            );
        }
    }
}

/// [`check_light`] for the `f64` light with `f64` points.
fn check_light64(spec: &Spec, points: &[[f64; 3]], report: &mut Report, prefix: &str) {
    let light = |accuracy, kernel| spec.light64(accuracy, kernel);
    check_light(spec, points, report, prefix, light, tier64, dvec3);
}

// ---------------------------------------------------------------------------
// The sweeps: the lights and points of `sweep::sweep_cases` (shared with
// the GPU tests of `tests/gpu.rs`, which draw the same ones).

#[test]
fn f32_lights_meet_both_tiers_on_random_lights_and_points() {
    let mut report = Report::default();
    let mut points_total = 0;
    for (spec, points) in sweep_cases(F32_SWEEP_SEED, true) {
        points_total += points.len();
        check_light32(&spec, &points, &mut report, "f32 ");
    }
    println!("{SWEEP_LIGHTS} lights, {points_total} points");
    report.finish("SpotLight (f32) against the tier bounds");
}

/// Issue 3: "the scalar and batch paths of the precise tier agree within
/// 2^-20", on the sweep's lights and points.
#[test]
fn precise_scalar_and_batch_agree_within_2_pow_minus_20() {
    let mut report = Report::default();
    let mut points_total = 0;
    for (spec, points) in sweep_cases(F32_SWEEP_SEED, true) {
        points_total += points.len();
        check_agreement32(&spec, &points, &mut report, "sweep ");
    }
    // The shapes with jumps: hard edges, and no band at all.
    let mut rng = Rng::new(0x5EED_0009);
    for (r, f) in [(15.0, 15.0), (25.0, 15.0), (95.0, 45.0), (20.0, 95.0)] {
        for t in [0.0, 10.0, 7.3] {
            let spec = oblique(r, f, t);
            let points = random_points(&mut rng, &spec, 4000, true);
            points_total += points.len();
            check_agreement32(&spec, &points, &mut report, "edges ");
        }
    }
    println!("{points_total} points");
    report.finish("SpotLight (f32) precise: scalar against batch, tolerance 2^-20");
}

/// The `f64` reference is accurate enough to judge the `f64` Precise tier
/// (`2^-44 + spread(θ·2^-44 + 2^-46)`):
/// - its angle comes from `atan2(|d × a|, d·a)`, with `d` and `a` each off
///   by an ulp or two: the angle is off by a few `2^-53` absolute plus a
///   few `2^-53` relative, at least 2^5 inside the tier's angle slack
///   (`2^-46` absolute, `2^-44` relative). The sweep checks it: a second,
///   independent formula for the angle (`2·atan2(|u − a|, |u + a|)` with
///   `u` the unit direction) must agree within 1/16 of that slack at every
///   sample;
/// - from the angle, the versine `2 sin²(θ/2)` and the band's versines are
///   good to a few ulps relative. In the smooth band, `p = (v_F − v)/(v_F −
///   v_R)` is then off by about `4·2^-53 · v/(v_F − v_R)` and the
///   smoothstep by 1.5 times that; the spread term for the angle slack is
///   `1.5·|dp/dθ|·θ·2^-44 = 1.5 · 2^-43 · v/(v_F − v_R)` (as
///   `dv/dθ ≈ 2v/θ`), 2^8 times more, however steep the band;
/// - `(1 − v)^t = exp(t·ln_1p(−v))` is good to `2^-52 · (1 + t·|ln(1 − v)|)`
///   relative, at most about `2^-52` absolute (as `y·e^-y ≤ 1/e`), far
///   below `2^-44`.
///
/// So the reference's own error is at most a few percent of the tolerance,
/// and no compensated reference is needed.
#[test]
fn f64_lights_meet_both_tiers_on_random_lights_and_points() {
    let mut report = Report::default();
    let mut angle_check = Report::default();
    let mut points_total = 0;
    for (spec, points) in sweep_cases(F64_SWEEP_SEED, false) {
        points_total += points.len();
        let reference = spec.reference();
        for p in &points {
            let theta = reference.angle(*p);
            let slack = theta * F64_PRECISE.angle_rel + F64_PRECISE.angle_abs;
            angle_check.record(
                "angle vs half-angle formula",
                theta,
                half_angle_formula(&reference, *p),
                slack / 16.0,
                false,
                || format!("{spec:?}, point {p:?}"),
            );
        }
        check_light64(&spec, &points, &mut report, "f64 ");
    }
    println!("{SWEEP_LIGHTS} lights, {points_total} points");
    angle_check.finish("the f64 reference's angle, within 1/16 of the f64 angle slack");
    report.finish("DSpotLight (f64) against the tier bounds");
}

/// The angle between the light's axis and the direction to `point`, by
/// Kahan's `2·atan2(|u − a|, |u + a|)` for unit vectors `u` and `a`: a
/// different rounding path from `RefSpot::angle`, accurate at every angle.
fn half_angle_formula(reference: &RefSpot, point: [f64; 3]) -> f64 {
    let l = reference.location;
    let u = normalized([0, 1, 2].map(|i| point[i] - l[i]));
    let a = reference.axis;
    let minus = [0, 1, 2].map(|i| u[i] - a[i]);
    let plus = [0, 1, 2].map(|i| u[i] + a[i]);
    2.0 * dot(minus, minus).sqrt().atan2(dot(plus, plus).sqrt())
}

/// Cosines for a light: those of random angles, and the special ones: 0,
/// −0, negative, just above 0, 1, above 1.
fn random_cosines(rng: &mut Rng, spec: &Spec, n: usize, closest: f64) -> Vec<f64> {
    let mut c: Vec<f64> = (0..n)
        .map(|_| random_angle(rng, spec, closest).cos())
        .collect();
    c.extend([
        0.0,
        -0.0,
        -0.5,
        -1.0,
        1e-30,
        f64::from(f32::MIN_POSITIVE),
        1.0,
        1.0 + 1e-6,
        2.0,
    ]);
    c
}

/// The exact attenuation for a cosine `c` that the light was given, and
/// the angle it stands for: `acos(c)` in `f64` (an exact input, so an
/// accurate angle), cosines above 1 counting as 1 and those at or below 0
/// (and NaN) giving exactly 0.
fn exact_for_cosine(reference: &RefSpot, c: f64) -> (f64, f64) {
    if c.is_nan() || c <= 0.0 {
        return (0.0, FRAC_PI_2);
    }
    let theta = c.min(1.0).acos();
    (reference.at_angle(theta), theta)
}

#[test]
fn cosine_paths_meet_both_tiers_as_a_function_of_the_angle() {
    let mut rng = Rng::new(0x5EED_0003);
    let mut report = Report::default();
    let mut agreement = Report::default();
    let mut samples = 0;
    for _ in 0..SWEEP_LIGHTS {
        let n = MIN_POINTS_PER_LIGHT + rng.below(MAX_POINTS_PER_LIGHT - MIN_POINTS_PER_LIGHT);
        // f32: the cosines the light is given are f32.
        let spec = random_light(&mut rng, true);
        let reference = spec.reference();
        let mut cos32: Vec<f32> = random_cosines(&mut rng, &spec, n, CLOSEST_F32)
            .into_iter()
            .map(|c| c as f32)
            .collect();
        cos32.push(f32::NAN);
        samples += cos32.len();
        let cos32 = &cos32;
        let exact: Vec<(f64, f64)> = cos32
            .iter()
            .map(|&c| exact_for_cosine(&reference, f64::from(c)))
            .collect();
        let ctx = |i: usize| move || format!("{spec:?}, cos {:e}", cos32[i]);
        let mut out = vec![0.0f32; cos32.len()];
        for accuracy in TIERS {
            let tier = tier32(accuracy);
            let name = tier_name(accuracy);
            let tol: Vec<(f64, bool)> = exact
                .iter()
                .map(|&(_, t)| (tier.tolerance(&reference, t), at_jump(&spec, &tier, t)))
                .collect();
            let scalar_light = spec.light32(accuracy, None);
            let scalar: Vec<f32> = cos32
                .iter()
                .map(|&c| scalar_light.intensity_cos(c))
                .collect();
            let label = format!("f32 {name} cos scalar");
            for i in 0..cos32.len() {
                let (t, j) = tol[i];
                report.record(&label, f64::from(scalar[i]), exact[i].0, t, j, ctx(i));
            }
            for kernel in Kernel::supported() {
                let light = spec.light32(accuracy, Some(kernel));
                out.fill(f32::NAN);
                light.intensity_cos_batch(cos32, &mut out).unwrap();
                let label = format!("f32 {name} cos batch {kernel:?}");
                for i in 0..cos32.len() {
                    let (t, j) = tol[i];
                    report.record(&label, f64::from(out[i]), exact[i].0, t, j, ctx(i));
                }
                if accuracy == Accuracy::Precise {
                    let label = format!("f32 cos scalar vs batch {kernel:?}");
                    for i in 0..cos32.len() {
                        agreement.record(
                            &label,
                            f64::from(out[i]),
                            f64::from(scalar[i]),
                            SCALAR_BATCH_AGREEMENT,
                            tol[i].1,
                            ctx(i),
                        );
                    }
                }
            }
        }

        // f64: the same for a light with f64 parameters.
        let spec = random_light(&mut rng, false);
        let reference = spec.reference();
        let mut cos64 = random_cosines(&mut rng, &spec, n, CLOSEST_F64);
        cos64.push(f64::NAN);
        samples += cos64.len();
        let cos64 = &cos64;
        let exact: Vec<(f64, f64)> = cos64
            .iter()
            .map(|&c| exact_for_cosine(&reference, c))
            .collect();
        let ctx = |i: usize| move || format!("{spec:?}, cos {:e}", cos64[i]);
        let mut out = vec![0.0f64; cos64.len()];
        for accuracy in TIERS {
            let tier = tier64(accuracy);
            let name = tier_name(accuracy);
            let tol: Vec<(f64, bool)> = exact
                .iter()
                .map(|&(_, t)| (tier.tolerance(&reference, t), at_jump(&spec, &tier, t)))
                .collect();
            let scalar_light = spec.light64(accuracy, None);
            let label = format!("f64 {name} cos scalar");
            for i in 0..cos64.len() {
                let a = scalar_light.intensity_cos(cos64[i]);
                let (t, j) = tol[i];
                report.record(&label, a, exact[i].0, t, j, ctx(i));
            }
            for kernel in Kernel::supported() {
                let light = spec.light64(accuracy, Some(kernel));
                out.fill(f64::NAN);
                light.intensity_cos_batch(cos64, &mut out).unwrap();
                let label = format!("f64 {name} cos batch {kernel:?}");
                for i in 0..cos64.len() {
                    let (t, j) = tol[i];
                    report.record(&label, out[i], exact[i].0, t, j, ctx(i));
                }
            }
        }
    }
    println!("{SWEEP_LIGHTS} f32 and {SWEEP_LIGHTS} f64 lights, {samples} cosines");
    report.finish("intensity_cos and intensity_cos_batch against the tier bounds");
    agreement.finish("f32 precise cosines: scalar against batch, tolerance 2^-20");
}

// ---------------------------------------------------------------------------
// The shortcuts: each gives the general path's results within the bound.

/// Points for the shortcut tests, drawn as in the sweep.
const SHORTCUT_POINTS: usize = 4000;

/// Checks `shortcut` against the reference (both tiers, every path), and
/// against `general`, a light that differs only in a parameter that moves
/// it onto the general path: on every path and tier the two agree within
/// the larger of their two tolerances plus the difference of their exact
/// values (each is held to its own tolerance by the reference check, so
/// the triangle inequality alone would allow the sum).
fn shortcut_matches_general(
    shortcut: &Spec,
    general: &Spec,
    rng: &mut Rng,
    report: &mut Report,
    versus: &mut Report,
) {
    let points = random_points(rng, shortcut, SHORTCUT_POINTS, true);
    check_light32(shortcut, &points, report, "shortcut ");
    check_light32(general, &points, report, "general ");
    let (rs, rg) = (shortcut.reference(), general.reference());
    let [xs, ys, zs] = soa32(&points);
    for accuracy in TIERS {
        let tier = tier32(accuracy);
        let run = |kernel: Option<Kernel>, spec: &Spec| -> Vec<f32> {
            let light = spec.light32(accuracy, kernel);
            match kernel {
                None => points.iter().map(|&p| light.intensity(vec3(p))).collect(),
                Some(_) => {
                    let mut out = vec![f32::NAN; points.len()];
                    light.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
                    out
                }
            }
        };
        let kernels = std::iter::once(None).chain(Kernel::supported().map(Some));
        for kernel in kernels {
            let (a, b) = (run(kernel, shortcut), run(kernel, general));
            let path = match kernel {
                None => "scalar".to_string(),
                Some(k) => format!("batch {k:?}"),
            };
            let name = format!("vs general {} {path}", tier_name(accuracy));
            for (i, &p) in points.iter().enumerate() {
                let theta = rs.angle(p);
                let exact_gap = (rs.at_point(p) - rg.at_point(p)).abs();
                let bound = tier.tolerance(&rs, theta).max(tier.tolerance(&rg, theta));
                versus.record(
                    &name,
                    f64::from(a[i]),
                    f64::from(b[i]),
                    bound + exact_gap,
                    at_jump(shortcut, &tier, theta),
                    || format!("{shortcut:?} vs {general:?}, point {p:?}"),
                );
            }
        }
    }
}

/// A light with everything but the shape fixed, exact in `f32`.
fn oblique(radius: f64, falloff: f64, tightness: f64) -> Spec {
    Spec {
        location: [3.5, -2.25, 10.0],
        point_at: [4.0, -1.0, 7.5],
        radius,
        falloff,
        tightness,
    }
}

#[test]
fn zero_tightness_matches_the_power_path() {
    let mut rng = Rng::new(0x5EED_0004);
    let (mut report, mut versus) = (Report::default(), Report::default());
    for (r, f) in [(20.0, 40.0), (0.01, 0.02), (30.0, 30.0), (95.0, 45.0)] {
        let shortcut = oblique(r, f, 0.0);
        // A small tightness that is not 0 runs the real power (2^-10, so
        // its exact values differ from t = 0 by at most 2^-10 · |ln cos θ|,
        // which the comparison allows for).
        let general = shortcut.with_tightness(1.0 / 1024.0);
        shortcut_matches_general(&shortcut, &general, &mut rng, &mut report, &mut versus);
    }
    report.finish("tightness 0 and tightness 2^-10 against the tier bounds");
    versus.finish("tightness 0 against tightness 2^-10");
}

#[test]
fn integer_tightness_chain_matches_the_real_power() {
    let mut rng = Rng::new(0x5EED_0005);
    let (mut report, mut versus) = (Report::default(), Report::default());
    for t in [1.0, 2.0, 3.0, 7.0, 10.0, 33.0, 64.0, 100.0] {
        let shortcut = oblique(20.0, 40.0, t);
        // The next f32 above t: not an integer, so the exp2/log2 path.
        let next = f64::from(f32::from_bits((t as f32).to_bits() + 1));
        let general = shortcut.with_tightness(next);
        shortcut_matches_general(&shortcut, &general, &mut rng, &mut report, &mut versus);
    }
    // t = 10 against t = 10 + 1e-6 (rounded to f32), on a narrow cone.
    let shortcut = oblique(0.5, 1.5, 10.0);
    let general = shortcut.with_tightness(f64::from(10.000_001_f32));
    shortcut_matches_general(&shortcut, &general, &mut rng, &mut report, &mut versus);
    report.finish("integer tightness and the next float up against the tier bounds");
    versus.finish("integer tightness against the next float up");
}

/// Profiles that end by 60° take `log2(1 − u)` from the direct polynomial
/// in `u` (no range reduction, no division); the unit tests of
/// `curves/pow.rs` hold it against the exact power on all of `[0, 1/2]`.
/// Here lights on that path, up to the 60° limit, meet both tiers on every
/// path, as do lights just beyond it (the general `log2`).
#[test]
fn cones_within_60_degrees_meet_both_tiers() {
    let mut rng = Rng::new(0x5EED_000A);
    let mut report = Report::default();
    for (r, f) in [
        (20.0, 59.99),
        (20.0, 60.01),
        (59.99, 59.99),
        (60.01, 60.01),
        (0.5, 59.99),
        (30.0, 45.0),
        (0.01, 0.05),
    ] {
        for t in [0.5, 7.3, 33.3, 100.5] {
            let spec = oblique(r, f, t);
            let points = random_points(&mut rng, &spec, SHORTCUT_POINTS, true);
            check_light32(&spec, &points, &mut report, "");
        }
    }
    report.finish("cones within 60° (direct log2) and just beyond against the tier bounds");
}

#[test]
fn lights_without_a_band_meet_both_tiers() {
    let mut rng = Rng::new(0x5EED_0006);
    let mut report = Report::default();
    let shapes = [
        // Hard edges: radius equal to, or above, the falloff.
        (15.0, 15.0),
        (25.0, 15.0),
        (0.001, 0.001),
        (80.0, 10.0),
        // No band at all: the radius reaches 90° or beyond.
        (90.0, 45.0),
        (95.0, 10.0),
        (120.0, 150.0),
    ];
    for (r, f) in shapes {
        for t in [0.0, 1.0, 10.0, 7.3, 100.0] {
            let spec = oblique(r, f, t);
            let points = random_points(&mut rng, &spec, SHORTCUT_POINTS, true);
            let label = if r < 90.0 { "hard edge " } else { "no band " };
            check_light32(&spec, &points, &mut report, label);
        }
    }
    report.finish("lights without a smooth band against the tier bounds");
}

/// Blocks of 16 points (the widest vector, so also whole vectors for the
/// narrower kernels), each all dark, all lit, or mixed, in one batch:
/// every point meets the tier bounds and comes out bit for bit as it does
/// alone, and points well outside the cone (which a skipped chunk gives)
/// are exactly 0.
#[test]
fn dark_chunks_among_lit_ones_are_skipped_without_changing_results() {
    const BLOCK: usize = 16;
    let mut rng = Rng::new(0x5EED_0007);
    let mut report = Report::default();
    let mut skipped_points = 0;
    let shapes = [
        (5.0, 10.0),
        (10.0, 10.0),
        (0.01, 0.05),
        (30.0, 89.0),
        (95.0, 30.0),
    ];
    for (r, f) in shapes {
        for t in [0.0, 10.0, 7.3] {
            let spec = oblique(r, f, t);
            let reference = spec.reference();
            let edge = spec.lit_extent();
            // The angle of a point in each kind of block.
            let kinds: [&dyn Fn(&mut Rng) -> f64; 6] = [
                // Far outside: a skipped chunk.
                &|rng| edge * rng.uniform(1.5, 3.0),
                // Just outside the edge: dark, but inside the early-out
                // margin, so not skipped.
                &|rng| edge * (1.0 + rng.log_uniform(1e-7, 1e-3)),
                // Just inside the edge: lit, however faintly.
                &|rng| edge * (1.0 - rng.log_uniform(1e-7, 1e-3)),
                // Well inside.
                &|rng| edge * rng.uniform(0.0, 0.9),
                // Behind the light.
                &|rng| rng.uniform(FRAC_PI_2 + 0.01, PI),
                // A mixture.
                &|rng| edge * rng.uniform(0.0, 2.0),
            ];
            let order = [0, 0, 2, 0, 4, 1, 3, 0, 5, 4, 4, 2, 0, 1, 3, 5, 0];
            let mut points = Vec::new();
            for &kind in &order {
                for _ in 0..BLOCK {
                    let theta = kinds[kind](&mut rng).min(PI);
                    points.push(to_f32_exact(point_at_angle(&mut rng, &reference, theta)));
                }
            }
            // A ragged tail of far-outside points.
            for _ in 0..7 {
                let theta = (edge * 2.0).min(PI);
                points.push(to_f32_exact(point_at_angle(&mut rng, &reference, theta)));
            }
            check_light32(&spec, &points, &mut report, "");
            // Each point as it comes out alone (a batch of one, on the same
            // kernel), and well outside the lit cone (or behind the light)
            // exactly 0.
            let [xs, ys, zs] = soa32(&points);
            for accuracy in TIERS {
                for kernel in Kernel::supported() {
                    let light = spec.light32(accuracy, Some(kernel));
                    let mut out = vec![f32::NAN; points.len()];
                    light.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
                    for (i, &p) in points.iter().enumerate() {
                        let mut alone = [f32::NAN];
                        light
                            .intensity_batch(&xs[i..=i], &ys[i..=i], &zs[i..=i], &mut alone)
                            .unwrap();
                        assert_eq!(
                            out[i].to_bits(),
                            alone[0].to_bits(),
                            "{kernel:?} {accuracy:?} {spec:?}: point {p:?} gives {} among the \
                             blocks and {} alone",
                            out[i],
                            alone[0]
                        );
                        let theta = reference.angle(p);
                        if theta >= (edge * 1.01).min(FRAC_PI_2 + 0.005) {
                            skipped_points += 1;
                            assert_eq!(
                                out[i], 0.0,
                                "{kernel:?} {accuracy:?} {spec:?}: point {p:?} at {theta} rad, \
                                 outside the lit cone ({edge} rad)"
                            );
                        }
                    }
                }
            }
        }
    }
    println!("{skipped_points} point evaluations well outside the cone, all exactly 0");
    report.finish("dark and lit chunks against the tier bounds");
}

/// Lengths of every remainder modulo the vector widths (1, 2, 4, 8, 16),
/// from slices that start at unaligned offsets: each point must come out
/// bit for bit as it does inside a long batch (its position and neighbours
/// change nothing), `intensity_points` must equal `intensity_batch`, and
/// every output must be written and meet the tier bounds.
#[test]
fn batches_of_any_length_give_each_point_its_own_value() {
    const POOL: usize = 600;
    let mut rng = Rng::new(0x5EED_0008);
    let lengths = [
        0, 1, 2, 3, 4, 5, 7, 8, 9, 15, 16, 17, 31, 32, 33, 47, 63, 64, 65, 100, 255, 256, 257, 300,
        513,
    ];
    let mut report = Report::default();
    let mut compared = 0;
    for t in [0.0, 7.3, 10.0] {
        let spec = oblique(10.0, 25.0, t);
        let reference = spec.reference();
        let pool = random_points(&mut rng, &spec, POOL, true);
        let [pxs, pys, pzs] = soa32(&pool);
        let cos_pool: Vec<f32> = (0..POOL)
            .map(|_| random_angle(&mut rng, &spec, CLOSEST_F32).cos() as f32)
            .collect();
        for accuracy in TIERS {
            let tier = tier32(accuracy);
            for kernel in Kernel::supported() {
                let light = spec.light32(accuracy, Some(kernel));
                let mut whole = vec![f32::NAN; POOL];
                light.intensity_batch(&pxs, &pys, &pzs, &mut whole).unwrap();
                let mut whole_cos = vec![f32::NAN; POOL];
                light
                    .intensity_cos_batch(&cos_pool, &mut whole_cos)
                    .unwrap();
                for &n in &lengths {
                    for start in [0, 3] {
                        let range = start..start + n;
                        let vecs: Vec<Vec3> =
                            pool[range.clone()].iter().map(|&p| vec3(p)).collect();
                        let mut batch = vec![f32::NAN; n];
                        let (xs, ys, zs) = (
                            &pxs[range.clone()],
                            &pys[range.clone()],
                            &pzs[range.clone()],
                        );
                        light.intensity_batch(xs, ys, zs, &mut batch).unwrap();
                        let mut by_points = vec![f32::NAN; n];
                        light.intensity_points(&vecs, &mut by_points).unwrap();
                        let mut cos = vec![f32::NAN; n];
                        light
                            .intensity_cos_batch(&cos_pool[range.clone()], &mut cos)
                            .unwrap();
                        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                        let what =
                            format!("{kernel:?} {accuracy:?} t {t}, length {n} from {start}");
                        assert_eq!(
                            bits(&batch),
                            bits(&whole[range.clone()]),
                            "intensity_batch, {what}"
                        );
                        assert_eq!(bits(&by_points), bits(&batch), "intensity_points, {what}");
                        assert_eq!(
                            bits(&cos),
                            bits(&whole_cos[range.clone()]),
                            "intensity_cos_batch, {what}"
                        );
                        compared += 3 * n;
                    }
                }
                // The long batches themselves against the reference.
                let label = format!("{} batch {kernel:?}", tier_name(accuracy));
                for (i, &p) in pool.iter().enumerate() {
                    let theta = reference.angle(p);
                    report.record(
                        &label,
                        f64::from(whole[i]),
                        reference.at_point(p),
                        tier.tolerance(&reference, theta),
                        at_jump(&spec, &tier, theta),
                        || format!("{spec:?}, point {p:?}"),
                    );
                    let (value, theta) = exact_for_cosine(&reference, f64::from(cos_pool[i]));
                    report.record(
                        &format!("{} cos batch {kernel:?}", tier_name(accuracy)),
                        f64::from(whole_cos[i]),
                        value,
                        tier.tolerance(&reference, theta),
                        at_jump(&spec, &tier, theta),
                        || format!("{spec:?}, cos {:e}", cos_pool[i]),
                    );
                }
            }
        }
    }
    println!("{compared} outputs of short batches compared bit for bit");
    report.finish("long batches against the tier bounds");
}
