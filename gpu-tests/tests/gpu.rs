//! The WGSL shaders on a real Vulkan device (Mesa's lavapipe in CI), through
//! the compute harness of `gpu-tests/tests/common/gpu.rs`: the harness's
//! own tests, and the GPU accuracy proof.
//!
//! Without a Vulkan adapter every test prints a `SKIPPED` line and passes;
//! with `SPOTLIGHT_REQUIRE_GPU=1` (as `.ci/run` sets) it fails instead.
//!
//! # The GPU accuracy proof
//!
//! The crate's WGSL module ([`spotlight::shader::WGSL`]) runs over the
//! sweeps of the CPU tests, drawn by the same code with the same seeds
//! (`tests/common/sweep.rs`, `tests/common/fade.rs`), so that the GPU and
//! the CPU are judged on exactly the same lights and points:
//!
//! | domain | CPU test |
//! |---|---|
//! | random spotlights (all 6000 lights, ~0.96 M points) | `accuracy.rs`, `f32_lights_meet_both_tiers_on_random_lights_and_points` |
//! | narrow cones from 0.001° | `stability.rs`, `narrow_cones_meet_the_tier_bound_on_every_path` |
//! | tightness 63 to 1000 near the axis | `stability.rs`, `high_tightness_near_the_axis_keeps_the_bound` |
//! | tightness 100 near 90° (89.99°) | `stability.rs`, `tightness_100_near_90_degrees_gives_tiny_finite_values` |
//! | extreme geometry | `stability.rs`, `extreme_geometry_stays_finite_in_range_and_within_bound` |
//! | cylinders, point lights, faded spots (classic and inverse-power fade) | `cylinder_fade.rs`, `f32_precise_…`, `f32_fast_is_within_its_bound_on_every_kernel` |
//! | the same, scaled by 2^±45 and 2^±70 | `cylinder_fade.rs`, `robust_path_keeps_the_bound_for_huge_and_tiny_scenes` |
//!
//! Only `f32` lights (the GPU computes in `f32`), from the sweeps' `f32`
//! variants: every parameter and every point exactly representable in
//! `f32`, so the reference sees what the GPU sees. All points of all lights
//! of a domain go to one dispatch per tier, each input carrying its
//! light's index in `w` (`[x, y, z, f32::from_bits(light)]`).
//!
//! Each point is held to the CPU's `f32` tier bound, computed as that
//! domain's CPU test computes it: `common::F32_PRECISE` and `F32_FAST` on
//! `RefSpot` (random sweep) or the robust `sweep::Exact` (the ladders and
//! the extreme geometry), and the fade-scaled tolerance of
//! `fade::Reference::tolerance` for cylinders, point lights and faded
//! spots. No output may be NaN or infinite. Each domain prints, per tier,
//!
//! - `SUMMARY`: the worst error/tolerance over all its points, and where
//!   (for the random sweep also away from the attenuation's jumps, as
//!   `accuracy.rs` reports it: at a hard edge either side is right, so a
//!   ratio of 1.000 there says little; for the fade sweeps also per kind of
//!   light, `DETAIL` lines);
//! - `AGREEMENT`: the worst |GPU − CPU| in units of the tolerance at that
//!   point, the CPU being the crate's `f32` light of the same tier
//!   (`intensity_points`) on the same points.
//!
//! Beside it, through the same spotlight sweeps and against the same
//! bounds, two comparison shaders of
//! `gpu-tests/tests/common/shader_variants.rs`, reported (`COMPARE` lines:
//! worst error/tolerance, how many points over the bound, how many NaN or
//! infinite) but not asserted, as they are expected to miss the bounds:
//!
//! - `naive`: POV-Ray's formula in cosine space with the builtin `pow`
//!   (`gpu-tests/tests/shaders/naive.wgsl`, its cosines computed once in
//!   `f64`), the same code for both tiers;
//! - `builtin-pow`: the crate's module with the builtin `pow`, `exp2` and
//!   `log2` in place of its own polynomials (`builtin_pow_variant`).
//!
//! Subnormal coordinates: GPUs may flush subnormal numbers to zero (the
//! shader documents that subnormal coordinates count as 0), or keep them
//! (Mesa's lavapipe does). In the extreme geometry, the only domain with
//! subnormal inputs, a point with a subnormal coordinate, or any point of
//! a light whose location has one, therefore has two readings: as given,
//! and with every subnormal coordinate of the point and of the light's
//! location flushed to 0 (the light's axis stays the crate's, from the
//! parameters as given). It is judged on the reading its value is closer
//! to, each with its own exact value and tolerance (the bound is not
//! widened: the value must meet one reading's bound), and compared with
//! the CPU on the same reading (the `f32` light on the points as given, or
//! flushed). The `SUBNORMAL` line counts those points and which readings
//! they meet.

#[path = "../../tests/common/mod.rs"]
mod common;
#[path = "../../tests/common/fade.rs"]
mod fade;
#[path = "common/gpu.rs"]
mod gpu;
#[path = "common/shader_variants.rs"]
mod shader_variants;
#[path = "../../tests/common/sweep.rs"]
mod sweep;

use std::fmt::Write as _;
use std::time::Instant;

use common::{RefSpot, Tier, F32_FAST, F32_PRECISE};
use fade::{Reference, Shape};
use gpu::{gpu_or_skip, Gpu};
use shader_variants::{builtin_pow_variant, NaiveSpot, NAIVE_WGSL};
use spotlight::glam::Vec3;
use spotlight::{Accuracy, CylinderLight, PointLight, SpotLight};
use sweep::{Exact, Params, Rng, Width};

/// The function under test of the harness's own tests: one exact multiply
/// by 2 and one correctly rounded add, so the GPU must match the CPU bit
/// for bit (a fused multiply-add gives the same result, as `2x` is exact).
const DOUBLE_IT: &str = "fn double_it(x: vec3<f32>) -> f32 { return x.x * 2.0 + x.y; }";

fn double_it(v: [f32; 4]) -> f32 {
    v[0] * 2.0 + v[1]
}

/// `n` inputs with `x`, `y`, `z` of random sign, mantissa and exponent in
/// [-20, 20] (normal numbers far from overflow, so that no denormal flush
/// or infinity can differ between devices), and `w` = `light` as bits.
fn inputs(n: usize, seed: u64, lights: u32) -> Vec<[f32; 4]> {
    let mut rng = Rng::new(seed);
    let mut number = move || {
        let r = rng.next_u64();
        let sign = (r as u32 & 1) << 31;
        let exponent = (127 - 20 + (r >> 8) % 41) as u32;
        let mantissa = (r >> 32) as u32 & 0x007F_FFFF;
        (f32::from_bits(sign | exponent << 23 | mantissa), r)
    };
    (0..n)
        .map(|_| {
            let (x, r) = number();
            let (y, _) = number();
            let (z, _) = number();
            let light = (r >> 60) as u32 % lights.max(1);
            [x, y, z, f32::from_bits(light)]
        })
        .collect()
}

/// Every output against `expected`, bit for bit; names the first few
/// mismatches.
fn assert_bits_eq(got: &[f32], expected: impl Iterator<Item = f32>, inputs: &[[f32; 4]]) {
    assert_eq!(got.len(), inputs.len(), "one output per input");
    let mut bad = 0usize;
    for (i, (g, e)) in got.iter().zip(expected).enumerate() {
        if g.to_bits() != e.to_bits() {
            if bad < 8 {
                eprintln!("input {i} {:?}: GPU {g:e}, CPU {e:e}", inputs[i]);
            }
            bad += 1;
        }
    }
    assert_eq!(bad, 0, "{bad} of {} outputs differ from the CPU", got.len());
}

#[test]
fn harness_runs_a_trivial_shader() {
    let Some(gpu) = gpu_or_skip("harness_runs_a_trivial_shader") else {
        return;
    };
    // Binding 0 declared but unused, and no lights at all: the harness's
    // explicit layout and dummy buffer must cope.
    let entry = r"
        @group(0) @binding(0) var<storage, read> lights: array<vec4<f32>>;
        @compute @workgroup_size(64)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {
            let i = harness_index(id);
            if (i >= arrayLength(&harness_out)) { return; }
            harness_out[i] = double_it(harness_inputs[i].xyz);
        }
    ";
    let inputs = inputs(200_003, 1, 1);
    let got = gpu.run(DOUBLE_IT, entry, &[], &inputs);
    assert_bits_eq(&got, inputs.iter().map(|&v| double_it(v)), &inputs);
}

#[test]
fn harness_runs_millions_in_2d_and_in_chunks() {
    let Some(mut gpu) = gpu_or_skip("harness_runs_millions_in_2d_and_in_chunks") else {
        return;
    };
    // Reads binding 0 this time: the light is picked by `w`'s bits.
    let entry = r"
        @group(0) @binding(0) var<storage, read> lights: array<vec4<f32>>;
        @compute @workgroup_size(64)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {
            let i = harness_index(id);
            if (i >= arrayLength(&harness_out)) { return; }
            let input = harness_inputs[i];
            harness_out[i] = double_it(input.xyz) + lights[bitcast<u32>(input.w)].x;
        }
    ";
    let light_x = [0.0f32, 1.0, -2.0, 0.5, 1024.0];
    let lights: Vec<u8> = light_x
        .iter()
        .flat_map(|&x| [x, 7.0, 7.0, 7.0])
        .flat_map(f32::to_le_bytes)
        .collect();
    // More than 65 535 workgroups of 64: a 2-D dispatch.
    let inputs = inputs(5_000_000, 2, light_x.len() as u32);
    let expected = || {
        inputs
            .iter()
            .map(|&v| double_it(v) + light_x[v[3].to_bits() as usize])
    };

    let got = gpu.run(DOUBLE_IT, entry, &lights, &inputs);
    assert_bits_eq(&got, expected(), &inputs);

    // Several dispatches, the last one short and not a multiple of 64.
    gpu.limit_chunk_len(1_000_003);
    let got = gpu.run(DOUBLE_IT, entry, &lights, &inputs);
    assert_bits_eq(&got, expected(), &inputs);
}

#[test]
fn harness_reports_shader_errors_readably() {
    let Some(gpu) = gpu_or_skip("harness_reports_shader_errors_readably") else {
        return;
    };
    let entry = r"
        @group(0) @binding(0) var<storage, read> lights: array<vec4<f32>>;
        @compute @workgroup_size(64)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {
            let i = harness_index(id);
            if (i >= arrayLength(&harness_out)) { return; }
            harness_out[i] = double_it(harness_inputs[i].xyz) + lights[0].x;
        }
    ";
    let message = |entry: &str| {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            gpu.run(DOUBLE_IT, entry, &[], &[[1.0; 4]])
        }));
        let payload = result.expect_err("the harness panics on a bad shader");
        payload
            .downcast_ref::<String>()
            .cloned()
            .unwrap_or_default()
    };
    // A WGSL error: naga's diagnostic, with the offending source line.
    let unknown = message(&entry.replace("double_it(", "no_such_function("));
    for part in ["no_such_function", "unknown identifier", "the entry source"] {
        assert!(unknown.contains(part), "no {part:?} in:\n{unknown}");
    }
    // A binding that does not match the harness's layout.
    let writable = message(&entry.replace("read> lights", "read_write> lights"));
    assert!(writable.contains("doesn't match"), "{writable}");
}

// ===========================================================================
// The GPU accuracy proof.
// ===========================================================================

const TIERS: [Accuracy; 2] = [Accuracy::Precise, Accuracy::Fast];

fn tier32(accuracy: Accuracy) -> Tier {
    match accuracy {
        Accuracy::Precise => F32_PRECISE,
        Accuracy::Fast => F32_FAST,
    }
}

/// Failing samples a domain prints (the worst ones) before it gives up.
const MAX_REPORTED: usize = 12;

/// A compute entry point evaluating `function(lights[w], xyz)` for each
/// input, with the lights of type `light` at binding 0.
fn entry(light: &str, function: &str) -> String {
    format!(
        "
        @group(0) @binding(0) var<storage, read> lights: array<{light}>;
        @compute @workgroup_size(64)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
            let i = harness_index(id);
            if (i >= arrayLength(&harness_out)) {{ return; }}
            let input = harness_inputs[i];
            harness_out[i] = {function}(lights[bitcast<u32>(input.w)], input.xyz);
        }}
        "
    )
}

fn v32(p: [f64; 3]) -> Vec3 {
    Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

/// One input of the harness: the point, and its light's index as the bits
/// of `w`.
fn input(point: [f64; 3], light: usize) -> [f32; 4] {
    let light = u32::try_from(light).expect("a light index in u32");
    [
        point[0] as f32,
        point[1] as f32,
        point[2] as f32,
        f32::from_bits(light),
    ]
}

/// `x` as a GPU that flushes subnormal numbers sees it: 0 for a subnormal
/// `f32`, `x` itself otherwise.
fn flush(x: f64) -> f64 {
    if x != 0.0 && x.abs() < f64::from(f32::MIN_POSITIVE) {
        0.0
    } else {
        x
    }
}

fn flush3(p: [f64; 3]) -> [f64; 3] {
    p.map(flush)
}

/// `|got − want|` in units of `tol`: infinite for NaN, and where the
/// tolerance is 0 (the value is exactly known) 0 or infinite.
fn ratio(got: f64, want: f64, tol: f64) -> f64 {
    let err = (got - want).abs();
    if err.is_nan() {
        f64::INFINITY
    } else if tol > 0.0 {
        err / tol
    } else if err == 0.0 {
        0.0
    } else {
        f64::INFINITY
    }
}

/// The worst ratio of one kind over a domain and tier, where it was seen,
/// how many samples, how many over 1, how many not finite; and for the
/// asserted kinds the worst failing samples.
#[derive(Default)]
struct Worst {
    ratio: f64,
    at: String,
    count: usize,
    over: usize,
    non_finite: usize,
    /// The worst failing samples, worst first, at most [`MAX_REPORTED`].
    failures: Vec<(f64, String)>,
}

impl Worst {
    fn add(&mut self, ratio: f64, finite: bool, at: impl FnOnce() -> String) {
        self.count += 1;
        let failed = ratio > 1.0 || !finite;
        if !finite {
            self.non_finite += 1;
        }
        if ratio > 1.0 {
            self.over += 1;
        }
        let worst = self.at.is_empty() || ratio > self.ratio;
        let reported = failed
            && (self.failures.len() < MAX_REPORTED
                || self.failures.last().is_some_and(|(r, _)| ratio > *r));
        if !(worst || reported) {
            return;
        }
        let at = at();
        if worst {
            self.ratio = ratio;
            self.at = at.clone();
        }
        if reported {
            let i = self.failures.partition_point(|(r, _)| *r >= ratio);
            self.failures.insert(i, (ratio, at));
            self.failures.truncate(MAX_REPORTED);
        }
    }

    fn failed(&self) -> bool {
        self.over > 0 || self.non_finite > 0
    }
}

/// What a domain and tier found: the error against the reference
/// (asserted), the same away from the attenuation's jumps (where the
/// domain knows them), and the agreement with the CPU (reported), per kind
/// of light (one kind for the spotlight domains).
#[derive(Default)]
struct Findings {
    error: std::collections::BTreeMap<String, Worst>,
    away_from_jumps: Option<Worst>,
    agreement: std::collections::BTreeMap<String, Worst>,
}

/// One evaluated point, for [`Findings::add`].
struct Sample {
    gpu: f32,
    exact: f64,
    tol: f64,
    cpu: f32,
    /// Whether the point is within the angle slack of a jump (`None`: the
    /// domain does not tell).
    jump: Option<bool>,
}

impl Findings {
    fn add(&mut self, kind: &str, s: &Sample, at: &dyn Fn() -> String) {
        let Sample {
            gpu,
            exact,
            tol,
            cpu,
            jump,
        } = *s;
        let g = f64::from(gpu);
        let describe = || {
            format!(
                "{}: GPU {gpu:e}, reference {exact:e}, CPU {cpu:e}, tolerance {tol:e}",
                at()
            )
        };
        let finite = gpu.is_finite();
        let error = ratio(g, exact, tol);
        let keys: &[&str] = if kind.is_empty() { &[""] } else { &["", kind] };
        for &key in keys {
            self.error
                .entry(key.to_string())
                .or_default()
                .add(error, finite, describe);
            self.agreement.entry(key.to_string()).or_default().add(
                ratio(g, f64::from(cpu), tol),
                true,
                describe,
            );
        }
        if jump == Some(false) {
            self.away_from_jumps
                .get_or_insert_with(Worst::default)
                .add(error, finite, describe);
        }
    }

    /// Prints the `SUMMARY` and `AGREEMENT` lines (and one `DETAIL` line
    /// per kind, when there are several), and appends the failures to
    /// `failures`.
    fn print(&self, domain: &str, tier: &str, failures: &mut String) {
        let name = format!("gpu {domain}: F32 {tier}");
        for (key, w) in &self.error {
            let line = if key.is_empty() { "SUMMARY" } else { "DETAIL" };
            if !key.is_empty() && self.error.len() <= 2 {
                continue;
            }
            let key = if key.is_empty() {
                String::new()
            } else {
                format!(" {key}")
            };
            let away = match &self.away_from_jumps {
                Some(a) if line == "SUMMARY" => format!(" ({:.3e} away from jumps)", a.ratio),
                _ => String::new(),
            };
            println!(
                "{line} {name}{key}: worst error/tolerance {:.3e}{away} over {} points ({} over \
                 the bound, {} not finite)  at {}",
                w.ratio, w.count, w.over, w.non_finite, w.at
            );
        }
        let a = &self.agreement[""];
        println!(
            "AGREEMENT {name}: worst |GPU - CPU|/tolerance {:.3e} over {} points  at {}",
            a.ratio, a.count, a.at
        );
        let total = &self.error[""];
        if total.failed() {
            let _ = writeln!(
                failures,
                "{name}: {} of {} points over the bound, {} not finite; the worst:",
                total.over, total.count, total.non_finite
            );
            for (r, at) in &total.failures {
                let _ = writeln!(failures, "  ratio {r:.3e}: {at}");
            }
        }
    }
}

/// Fails with every domain's and tier's failures, if there were any.
fn assert_no_failures(domain: &str, failures: &str) {
    assert!(
        failures.is_empty(),
        "gpu {domain}: points over the CPU tier bound or not finite:\n{failures}"
    );
}

// ---------------------------------------------------------------------------
// Spotlight domains.
// ---------------------------------------------------------------------------

/// How a spotlight domain's exact values and tolerances are computed: as
/// its CPU test computes them.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Judge {
    /// `tests/accuracy.rs`: `RefSpot` from the parameters, its angle
    /// (`atan2`) and `Tier::tolerance` at that angle; and which points lie
    /// at a jump (`sweep::at_jump`), for the figure away from them.
    Plain,
    /// `tests/stability.rs`: the robust reference `sweep::Exact`, which
    /// also takes `f32::MAX`, subnormal and non-finite coordinates (and
    /// gives exactly 0, tolerance 0, at the location and for non-finite
    /// points); points with subnormal coordinates are judged on both
    /// readings (module docs).
    Robust,
}

/// A point as the reference sees it: its coordinates, its exact value and
/// each tier's tolerance (per [`TIERS`]).
#[derive(Clone, Copy, Debug)]
struct Reading {
    seen: [f64; 3],
    exact: f64,
    tolerance: [f64; 2],
}

impl Reading {
    fn robust(exact: &Exact, seen: [f64; 3]) -> Reading {
        let theta = exact.angle(seen);
        Reading {
            seen,
            exact: exact.at_angle(theta),
            tolerance: TIERS.map(|a| exact.tolerance(tier32(a), theta)),
        }
    }
}

fn same_bits(a: [f64; 3], b: [f64; 3]) -> bool {
    a.map(f64::to_bits) == b.map(f64::to_bits)
}

/// A spotlight domain, ready for the GPU: each light's parameters (exact
/// in `f32`), the inputs (all points of all lights), and each point as the
/// reference sees it: as given, and for a point with a subnormal
/// coordinate (or a light with a subnormal location) also with those
/// flushed to 0.
struct SpotDomain {
    name: &'static str,
    lights: Vec<Params>,
    inputs: Vec<[f32; 4]>,
    /// Per light, the range of its points in `inputs`.
    ranges: Vec<std::ops::Range<usize>>,
    given: Vec<Reading>,
    flushed: Vec<Option<Reading>>,
    /// Per tier, whether the point is at a jump (random sweep only).
    jump: Option<[Vec<bool>; 2]>,
}

impl SpotDomain {
    /// `cases` in `f64` (rounded to `f32` here, as the CPU test's `f32`
    /// run rounds them).
    fn new(name: &'static str, judge: Judge, cases: Vec<(Params, Vec<[f64; 3]>)>) -> SpotDomain {
        let w = Width::F32;
        let mut d = SpotDomain {
            name,
            lights: Vec::with_capacity(cases.len()),
            inputs: Vec::new(),
            ranges: Vec::with_capacity(cases.len()),
            given: Vec::new(),
            flushed: Vec::new(),
            jump: (judge == Judge::Plain).then(|| [Vec::new(), Vec::new()]),
        };
        for (i, (p, points)) in cases.into_iter().enumerate() {
            let p = Params::cone(
                w.round3(p.location),
                w.round3(p.point_at),
                w.round(p.radius),
                w.round(p.falloff),
                w.round(p.tightness),
            );
            let start = d.inputs.len();
            match judge {
                Judge::Plain => {
                    let r = RefSpot::new(p.location, p.point_at, p.radius, p.falloff, p.tightness);
                    let spec = sweep::Spec {
                        location: p.location,
                        point_at: p.point_at,
                        radius: p.radius,
                        falloff: p.falloff,
                        tightness: p.tightness,
                    };
                    for q in points {
                        let q = w.round3(q);
                        let theta = r.angle(q);
                        d.inputs.push(input(q, i));
                        d.given.push(Reading {
                            seen: q,
                            exact: r.at_point(q),
                            tolerance: TIERS.map(|a| tier32(a).tolerance(&r, theta)),
                        });
                        d.flushed.push(None);
                        if let Some(jump) = &mut d.jump {
                            for (k, accuracy) in TIERS.into_iter().enumerate() {
                                jump[k].push(sweep::at_jump(&spec, &tier32(accuracy), theta));
                            }
                        }
                    }
                }
                Judge::Robust => {
                    let exact = Exact::new(w, &p).expect("the sweep's lights have an axis");
                    let mut flushed = Exact::new(w, &p).expect("the sweep's lights have an axis");
                    flushed.spot.location = flush3(flushed.spot.location);
                    let subnormal_location = !same_bits(flushed.spot.location, exact.spot.location);
                    for q in points {
                        let q = w.round3(q);
                        d.inputs.push(input(q, i));
                        d.given.push(Reading::robust(&exact, q));
                        let f = flush3(q);
                        d.flushed.push(
                            (subnormal_location || !same_bits(f, q))
                                .then(|| Reading::robust(&flushed, f)),
                        );
                    }
                }
            }
            d.ranges.push(start..d.inputs.len());
            d.lights.push(p);
        }
        d
    }

    fn light(&self, i: usize, accuracy: Accuracy) -> SpotLight {
        let p = &self.lights[i];
        SpotLight::builder(v32(p.location), v32(p.point_at))
            .radius(p.radius as f32)
            .falloff(p.falloff as f32)
            .tightness(p.tightness as f32)
            .accuracy(accuracy)
            .build()
            .unwrap_or_else(|e| panic!("{p:?}: {e}"))
    }

    /// The reading point `j`'s value `g` is judged on for tier `k`: as
    /// given, or flushed if the point has that reading and `g` is closer
    /// to it (in units of its tolerance); `true` for the flushed one.
    fn reading(&self, j: usize, k: usize, g: f32) -> (&Reading, bool) {
        let given = &self.given[j];
        match &self.flushed[j] {
            Some(f)
                if ratio(f64::from(g), f.exact, f.tolerance[k])
                    < ratio(f64::from(g), given.exact, given.tolerance[k]) =>
            {
                (f, true)
            }
            _ => (given, false),
        }
    }

    /// Runs the crate's module on the GPU for both tiers, checks every
    /// point against the bound (then the comparison shaders, unchecked),
    /// prints the domain's lines and fails on any point over the bound.
    fn check(&self, gpu: &Gpu) {
        let failures = self.check_crate_module(gpu);
        self.compare_variants(gpu);
        assert_no_failures(self.name, &failures);
    }

    /// The crate's module, both tiers: the `SUMMARY` and `AGREEMENT`
    /// lines (and a `SUBNORMAL` line where points have both readings), and
    /// the failures.
    fn check_crate_module(&self, gpu: &Gpu) -> String {
        let started = Instant::now();
        let mut failures = String::new();
        let spot_entry = entry("SpotLight", "spot_intensity");
        for (k, accuracy) in TIERS.into_iter().enumerate() {
            let lights: Vec<SpotLight> = (0..self.lights.len())
                .map(|i| self.light(i, accuracy))
                .collect();
            let bytes: Vec<u8> = lights
                .iter()
                .flat_map(|l| l.gpu_params().to_bytes())
                .collect();
            let values = gpu.run(spotlight::shader::WGSL, &spot_entry, &bytes, &self.inputs);
            assert_eq!(values.len(), self.inputs.len(), "one output per input");
            // The CPU on the same light and points, as given (and flushed).
            let mut cpu = vec![f32::NAN; self.inputs.len()];
            let mut cpu_flushed = vec![f32::NAN; self.inputs.len()];
            for (light, range) in lights.iter().zip(&self.ranges) {
                let points: Vec<Vec3> = self.given[range.clone()]
                    .iter()
                    .map(|r| v32(r.seen))
                    .collect();
                light
                    .intensity_points(&points, &mut cpu[range.clone()])
                    .expect("equal lengths");
                for j in range.clone() {
                    if let Some(f) = &self.flushed[j] {
                        light
                            .intensity_points(&[v32(f.seen)], &mut cpu_flushed[j..=j])
                            .expect("equal lengths");
                    }
                }
            }
            let mut findings = Findings::default();
            // Points with two readings: how many, within the bound as
            // given, as flushed.
            let mut subnormal = [0usize; 3];
            for (i, range) in self.ranges.iter().enumerate() {
                for j in range.clone() {
                    let g = values[j];
                    let (r, is_flushed) = self.reading(j, k, g);
                    if let Some(f) = &self.flushed[j] {
                        subnormal[0] += 1;
                        let given = &self.given[j];
                        subnormal[1] += usize::from(
                            ratio(f64::from(g), given.exact, given.tolerance[k]) <= 1.0,
                        );
                        subnormal[2] +=
                            usize::from(ratio(f64::from(g), f.exact, f.tolerance[k]) <= 1.0);
                    }
                    let sample = Sample {
                        gpu: g,
                        exact: r.exact,
                        tol: r.tolerance[k],
                        cpu: if is_flushed { cpu_flushed[j] } else { cpu[j] },
                        jump: self.jump.as_ref().map(|jump| jump[k][j]),
                    };
                    let at = || {
                        format!(
                            "light {:?}, point {:?} (the reference's reading: {:?}{})",
                            self.lights[i],
                            self.inputs[j],
                            r.seen,
                            if is_flushed { ", flushed" } else { "" }
                        )
                    };
                    findings.add("", &sample, &at);
                }
            }
            findings.print(self.name, &format!("{accuracy:?}"), &mut failures);
            if subnormal[0] > 0 {
                println!(
                    "SUBNORMAL gpu {}: F32 {accuracy:?}: {} points with subnormal coordinates (or \
                     a subnormal light location): {} within the bound as given, {} with them \
                     flushed to 0",
                    self.name, subnormal[0], subnormal[1], subnormal[2]
                );
            }
        }
        println!(
            "gpu {}: {} lights, {} points, both tiers in {:.1} s",
            self.name,
            self.lights.len(),
            self.inputs.len(),
            started.elapsed().as_secs_f64()
        );
        failures
    }

    /// The comparison shaders (module docs): `COMPARE` lines, no
    /// assertion.
    fn compare_variants(&self, gpu: &Gpu) {
        let started = Instant::now();
        let naive: Vec<u8> = self
            .lights
            .iter()
            .flat_map(|p| {
                let f = |v: [f64; 3]| v.map(|c| c as f32);
                let spot = NaiveSpot::from_povray(
                    f(p.location),
                    f(p.point_at),
                    [p.radius, p.falloff, p.tightness],
                    [0.0, 0.0],
                );
                spot.to_bytes()
            })
            .collect();
        let values = gpu.run(
            NAIVE_WGSL,
            &entry("NaiveSpot", "naive_spot_intensity"),
            &naive,
            &self.inputs,
        );
        for (k, accuracy) in TIERS.into_iter().enumerate() {
            self.print_comparison("naive", accuracy, k, &values);
        }
        let builtin = builtin_pow_variant();
        let spot_entry = entry("SpotLight", "spot_intensity");
        for (k, accuracy) in TIERS.into_iter().enumerate() {
            let bytes: Vec<u8> = (0..self.lights.len())
                .flat_map(|i| self.light(i, accuracy).gpu_params().to_bytes())
                .collect();
            let values = gpu.run(&builtin, &spot_entry, &bytes, &self.inputs);
            self.print_comparison("builtin-pow", accuracy, k, &values);
        }
        println!(
            "gpu {}: the comparison shaders in {:.1} s",
            self.name,
            started.elapsed().as_secs_f64()
        );
    }

    /// One `COMPARE` line: `values` (a comparison shader's outputs) against
    /// the reference and tier `k`'s tolerance.
    fn print_comparison(&self, label: &str, accuracy: Accuracy, k: usize, values: &[f32]) {
        assert_eq!(values.len(), self.inputs.len(), "one output per input");
        let mut all = Worst::default();
        let mut away = Worst::default();
        for (i, range) in self.ranges.iter().enumerate() {
            for j in range.clone() {
                let g = values[j];
                let (r, _) = self.reading(j, k, g);
                let (exact, tol) = (r.exact, r.tolerance[k]);
                let error = ratio(f64::from(g), exact, tol);
                let at = || {
                    format!(
                        "light {:?}, point {:?}: {label} {g:e}, reference {exact:e}, tolerance \
                         {tol:e}",
                        self.lights[i], self.inputs[j]
                    )
                };
                all.add(error, g.is_finite(), at);
                if self.jump.as_ref().is_some_and(|jump| !jump[k][j]) {
                    away.add(error, g.is_finite(), at);
                }
            }
        }
        let away = if self.jump.is_some() {
            format!(" ({:.3e} away from jumps)", away.ratio)
        } else {
            String::new()
        };
        println!(
            "COMPARE {label} gpu {}: F32 {accuracy:?}: worst error/tolerance {:.3e}{away} over {} \
             points ({} over the bound, {} not finite)  at {}",
            self.name, all.ratio, all.count, all.over, all.non_finite, all.at
        );
    }
}

/// The accuracy sweep's lights and points, as `f64` parameters.
fn random_sweep_cases() -> Vec<(Params, Vec<[f64; 3]>)> {
    sweep::sweep_cases(sweep::F32_SWEEP_SEED, true)
        .map(|(s, points)| {
            let p = Params::cone(s.location, s.point_at, s.radius, s.falloff, s.tightness);
            (p, points)
        })
        .collect()
}

/// The extreme geometry's lights and points (in `f32`).
fn extreme_cases() -> Vec<(Params, Vec<[f64; 3]>)> {
    sweep::extreme_cases(Width::F32)
        .into_iter()
        .map(|case| {
            let points = case.points.into_iter().map(|(q, _)| q).collect();
            (case.params, points)
        })
        .collect()
}

#[test]
fn gpu_random_spotlights_meet_both_tiers() {
    let Some(gpu) = gpu_or_skip("gpu_random_spotlights_meet_both_tiers") else {
        return;
    };
    SpotDomain::new("random spotlights", Judge::Plain, random_sweep_cases()).check(&gpu);
}

#[test]
fn gpu_narrow_cones_meet_both_tiers() {
    let Some(gpu) = gpu_or_skip("gpu_narrow_cones_meet_both_tiers") else {
        return;
    };
    SpotDomain::new("narrow cones", Judge::Robust, sweep::narrow_cone_cases()).check(&gpu);
}

#[test]
fn gpu_high_tightness_near_the_axis_meets_both_tiers() {
    let Some(gpu) = gpu_or_skip("gpu_high_tightness_near_the_axis_meets_both_tiers") else {
        return;
    };
    SpotDomain::new(
        "tightness 63 to 1000",
        Judge::Robust,
        sweep::high_tightness_cases(),
    )
    .check(&gpu);
}

#[test]
fn gpu_tightness_100_near_90_degrees_meets_both_tiers() {
    let Some(gpu) = gpu_or_skip("gpu_tightness_100_near_90_degrees_meets_both_tiers") else {
        return;
    };
    SpotDomain::new("near 90 degrees", Judge::Robust, sweep::near_90_cases()).check(&gpu);
}

#[test]
fn gpu_extreme_geometry_meets_both_tiers() {
    let Some(gpu) = gpu_or_skip("gpu_extreme_geometry_meets_both_tiers") else {
        return;
    };
    println!(
        "gpu extreme geometry: the device {} subnormal inputs",
        if flushes_subnormals(&gpu) {
            "flushes"
        } else {
            "keeps"
        }
    );
    SpotDomain::new("extreme geometry", Judge::Robust, extreme_cases()).check(&gpu);
}

/// Whether the device flushes a subnormal operand of a multiply to zero
/// (for the log: the reference counts subnormal coordinates as 0 either
/// way, as the shader documents).
fn flushes_subnormals(gpu: &Gpu) -> bool {
    let entry = r"
        @group(0) @binding(0) var<storage, read> lights: array<vec4<f32>>;
        @compute @workgroup_size(64)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {
            let i = harness_index(id);
            if (i >= arrayLength(&harness_out)) { return; }
            let input = harness_inputs[i];
            harness_out[i] = input.x * input.y;
        }
    ";
    let tiny = f32::MIN_POSITIVE / 1024.0;
    let out = gpu.run("", entry, &[], &[[tiny, 1.0, 0.0, 0.0]]);
    out[0] == 0.0
}

// ---------------------------------------------------------------------------
// Cylinder lights, point lights and faded spotlights.
// ---------------------------------------------------------------------------

/// A light of `tests/cylinder_fade.rs`, built in `f32`.
enum FadeLight {
    Cylinder(CylinderLight),
    Spot(SpotLight),
    Point(PointLight),
}

impl FadeLight {
    /// `spec` (already rounded to `f32`) as an `f32` light of tier
    /// `accuracy`, as `fade::Spec::light32` builds it.
    fn new(spec: &fade::Spec, accuracy: Accuracy) -> FadeLight {
        let (l, at) = (v32(spec.location), v32(spec.point_at));
        let (d0, n) = (spec.fade_distance as f32, spec.fade_power as f32);
        match spec.shape {
            Shape::Cylinder(a) => FadeLight::Cylinder(
                CylinderLight::builder(l, at)
                    .radius(a.radius as f32)
                    .falloff(a.falloff as f32)
                    .tightness(a.tightness as f32)
                    .fade(d0, n)
                    .fade_rule(spec.rule)
                    .accuracy(accuracy)
                    .build()
                    .unwrap_or_else(|e| panic!("{spec:?}: {e}")),
            ),
            Shape::Spot(a) => FadeLight::Spot(
                SpotLight::builder(l, at)
                    .radius(a.radius as f32)
                    .falloff(a.falloff as f32)
                    .tightness(a.tightness as f32)
                    .fade(d0, n)
                    .fade_rule(spec.rule)
                    .accuracy(accuracy)
                    .build()
                    .unwrap_or_else(|e| panic!("{spec:?}: {e}")),
            ),
            Shape::Point => FadeLight::Point(
                PointLight::builder(l)
                    .fade(d0, n)
                    .fade_rule(spec.rule)
                    .accuracy(accuracy)
                    .build()
                    .unwrap_or_else(|e| panic!("{spec:?}: {e}")),
            ),
        }
    }

    /// The light's GPU parameters.
    fn bytes(&self) -> Vec<u8> {
        match self {
            FadeLight::Cylinder(l) => l.gpu_params().to_bytes().to_vec(),
            FadeLight::Spot(l) => l.gpu_params().to_bytes().to_vec(),
            FadeLight::Point(l) => l.gpu_params().to_bytes().to_vec(),
        }
    }

    fn intensity_points(&self, points: &[Vec3], out: &mut [f32]) {
        match self {
            FadeLight::Cylinder(l) => l.intensity_points(points, out),
            FadeLight::Spot(l) => l.intensity_points(points, out),
            FadeLight::Point(l) => l.intensity_points(points, out),
        }
        .expect("equal lengths");
    }
}

/// One light of a fade domain: the spec as the reference sees it (rounded
/// to `f32`, unscaled), the reference, the points it is judged at and the
/// scale (a power of two) the GPU and the CPU get light and points at.
#[derive(Clone)]
struct FadeCase {
    spec: fade::Spec,
    reference: Reference,
    points: Vec<[f64; 3]>,
    scale: f64,
}

impl FadeCase {
    /// As `tests/cylinder_fade.rs`'s `sweep_one` prepares an `f32` case.
    fn new(spec: &fade::Spec, points: &[[f64; 3]], scale: f64) -> FadeCase {
        let spec = spec.rounded_to_f32();
        let points = points
            .iter()
            .map(|p| p.map(|c| f64::from(c as f32)))
            .collect();
        FadeCase {
            spec,
            reference: spec.reference(),
            points,
            scale,
        }
    }

    /// What the light is given: the points times the scale (exact).
    fn given(&self, p: [f64; 3]) -> [f64; 3] {
        p.map(|c| c * self.scale)
    }
}

/// Runs each shape's lights of `cases` in one dispatch per tier (the
/// spec's own tier is replaced by each tier in turn), checks every point
/// against the bound and prints the domain's lines.
fn check_fade_domain(gpu: &Gpu, name: &str, cases_per_tier: [Vec<FadeCase>; 2]) {
    let started = Instant::now();
    let mut failures = String::new();
    let mut points_total = 0;
    for (k, accuracy) in TIERS.into_iter().enumerate() {
        let tier = tier32(accuracy);
        let cases = &cases_per_tier[k];
        let mut findings = Findings::default();
        for (struct_name, function) in [
            ("CylinderLight", "cylinder_intensity"),
            ("SpotLight", "spot_intensity"),
            ("PointLight", "point_intensity"),
        ] {
            let of_shape: Vec<&FadeCase> = cases
                .iter()
                .filter(|c| {
                    matches!(
                        (c.spec.shape, struct_name),
                        (Shape::Cylinder(_), "CylinderLight")
                            | (Shape::Spot(_), "SpotLight")
                            | (Shape::Point, "PointLight")
                    )
                })
                .collect();
            if of_shape.is_empty() {
                continue;
            }
            let lights: Vec<FadeLight> = of_shape
                .iter()
                .map(|c| FadeLight::new(&c.spec.scaled(c.scale), accuracy))
                .collect();
            let bytes: Vec<u8> = lights.iter().flat_map(FadeLight::bytes).collect();
            let mut inputs = Vec::new();
            for (i, c) in of_shape.iter().enumerate() {
                inputs.extend(c.points.iter().map(|&p| input(c.given(p), i)));
            }
            let values = gpu.run(
                spotlight::shader::WGSL,
                &entry(struct_name, function),
                &bytes,
                &inputs,
            );
            assert_eq!(values.len(), inputs.len(), "one output per input");
            points_total += inputs.len();
            let mut at = 0;
            for (c, light) in of_shape.iter().zip(&lights) {
                let given: Vec<Vec3> = c.points.iter().map(|&p| v32(c.given(p))).collect();
                let mut cpu = vec![f32::NAN; given.len()];
                light.intensity_points(&given, &mut cpu);
                for (j, &p) in c.points.iter().enumerate() {
                    let exact = c.reference.at(p);
                    let tol = c.reference.tolerance(p, &tier);
                    let describe = || {
                        format!(
                            "{:?} at scale {:e}, point {:?} (given {:?})",
                            c.spec, c.scale, p, given[j]
                        )
                    };
                    let sample = Sample {
                        gpu: values[at],
                        exact,
                        tol,
                        cpu: cpu[j],
                        jump: None,
                    };
                    findings.add(&c.spec.kind(), &sample, &describe);
                    at += 1;
                }
            }
        }
        findings.print(name, &format!("{accuracy:?}"), &mut failures);
    }
    println!(
        "gpu {name}: {points_total} points over both tiers in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    assert_no_failures(name, &failures);
}

#[test]
fn gpu_cylinders_point_lights_and_faded_spots_meet_both_tiers() {
    let Some(gpu) = gpu_or_skip("gpu_cylinders_point_lights_and_faded_spots_meet_both_tiers")
    else {
        return;
    };
    // Each tier's own sweep, as in tests/cylinder_fade.rs (one seed per
    // tier).
    let cases = [
        (Accuracy::Precise, fade::F32_PRECISE_SEED),
        (Accuracy::Fast, fade::F32_FAST_SEED),
    ]
    .map(|(accuracy, seed)| {
        fade::sweep_cases(seed, accuracy)
            .iter()
            .map(|(spec, points)| FadeCase::new(spec, points, 1.0))
            .collect()
    });
    check_fade_domain(&gpu, "cylinders, point lights, faded spots", cases);
}

#[test]
fn gpu_scaled_scenes_meet_both_tiers() {
    let Some(gpu) = gpu_or_skip("gpu_scaled_scenes_meet_both_tiers") else {
        return;
    };
    // The CPU test runs the precise tier only; here the same lights and
    // points run both.
    let mut cases = Vec::new();
    for (spec, points) in fade::scaled_scene_cases() {
        for e in fade::SCALED_F32_EXPONENTS {
            let scale = 2f64.powi(e);
            cases.push(FadeCase::new(&spec.fade_at_scale(scale), &points, scale));
        }
    }
    check_fade_domain(&gpu, "scaled scenes", [cases.clone(), cases]);
}
