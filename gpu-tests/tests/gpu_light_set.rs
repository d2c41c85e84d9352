//! A whole `LightSet` on the GPU: `LightSet::gpu_params` (the hierarchy
//! flattened, then the lights) walked per point by
//! `spotlight::shader::LIGHT_SET_WGSL`'s `light_set_shade`, on a Vulkan
//! device (Mesa's lavapipe in CI) through `gpu-tests/tests/common/gpu.rs`.
//!
//! Two checks:
//! - the walk culls conservatively: its sums equal, bit for bit, a walk
//!   that skips no node (the same lights in the same order, each
//!   evaluated by the same code), on points all over the scene, inside
//!   and outside every cone;
//! - the sums agree with the CPU's `LightSet::shade_points` within
//!   `Σ |color| · 2^-17` per channel: each light's attenuation is within
//!   the precise tier's `2^-20` (plus its angle slack, far smaller here,
//!   where every band is smooth) on both sides, and N·L and the sum each
//!   round a few times in `f32`.
//!
//! Without an adapter the tests print `SKIPPED` and pass, unless
//! `SPOTLIGHT_REQUIRE_GPU=1` (as `.ci/run` sets).

#[path = "common/gpu.rs"]
mod gpu;

use gpu::gpu_or_skip;
use spotlight::glam::Vec3;
use spotlight::shader::{LIGHT_SET_WGSL, WGSL};
use spotlight::{CylinderLight, LightSet, PointLight, SpotLight};

/// The normals the points are shaded with, picked by an index.
const NORMALS: &str = "
const NORMALS = array<vec3<f32>, 4>(
    vec3<f32>(0.0, 0.0, 1.0),
    vec3<f32>(0.0, 1.0, 0.0),
    vec3<f32>(0.57735026, -0.57735026, 0.57735026),
    vec3<f32>(-1.0, 0.0, 0.0),
);";

const NORMAL_VALUES: [[f32; 3]; 4] = [
    [0.0, 0.0, 1.0],
    [0.0, 1.0, 0.0],
    [0.577_350_26, -0.577_350_26, 0.577_350_26],
    [-1.0, 0.0, 0.0],
];

/// The entry point: input `w` holds `channel | normal << 2` as bits;
/// `shade` is the function that sums the lights.
fn entry(shade: &str) -> String {
    format!(
        "{NORMALS}
        @group(0) @binding(0) var<storage, read> spotlight_set: array<SpotlightSetEntry>;
        @compute @workgroup_size(64)
        fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
            let i = harness_index(id);
            if (i >= arrayLength(&harness_out)) {{ return; }}
            let input = harness_inputs[i];
            let w = bitcast<u32>(input.w);
            harness_out[i] = {shade}(input.xyz, NORMALS[w >> 2u])[w & 3u];
        }}"
    )
}

/// The same sum with no culling: every light of the buffer, in its order.
const EVERY_LIGHT: &str = "
fn every_light(point: vec3<f32>, normal: vec3<f32>) -> vec3<f32> {
    var sum = vec3<f32>(0.0);
    let header = spotlight_set[0].rows[0];
    for (var i = header.z; i < header.z + header.y; i = i + 1u) {
        sum = sum + spotlight_set_light(spotlight_set[i], point, normal);
    }
    return sum;
}";

/// `i`-th element of the golden-ratio sequence in `[0, 1)`: spreads the
/// scene's parameters evenly without a random generator.
fn golden(i: usize, salt: f64) -> f64 {
    ((i as f64 + salt) * 0.618_033_988_749_895).fract()
}

/// A few hundred lights over a 40 × 40 floor: spots of every width
/// (smooth bands), cylinders and point lights, some with fade.
fn scene() -> LightSet {
    let mut set = LightSet::new();
    for i in 0..360 {
        let at = Vec3::new(
            (golden(i, 0.1) * 40.0 - 20.0) as f32,
            (golden(i, 0.7) * 40.0 - 20.0) as f32,
            (2.0 + golden(i, 0.3) * 6.0) as f32,
        );
        let target = Vec3::new(
            at.x + (golden(i, 0.5) * 8.0 - 4.0) as f32,
            at.y + (golden(i, 0.9) * 8.0 - 4.0) as f32,
            0.0,
        );
        let color = Vec3::new(
            golden(i, 0.2) as f32,
            golden(i, 0.4) as f32,
            golden(i, 0.6) as f32,
        );
        let radius = (1.0 + golden(i, 0.8) * 40.0) as f32;
        let falloff = radius * 1.5;
        let tightness = [0.0, 1.0, 7.3, 30.0][i % 4];
        let fade = i % 3 == 0;
        match i % 6 {
            0..=3 => {
                let mut b = SpotLight::builder(at, target)
                    .radius(radius)
                    .falloff(falloff)
                    .tightness(tightness);
                if fade {
                    b = b.fade(4.0, 2.0);
                }
                set.push(b.build().unwrap(), color).unwrap();
            }
            4 => {
                let light = CylinderLight::builder(at, target)
                    .radius(0.5)
                    .falloff(1.0 + golden(i, 0.35) as f32)
                    .tightness(tightness)
                    .build()
                    .unwrap();
                set.push(light, color).unwrap();
            }
            _ => {
                let mut b = PointLight::builder(at);
                if fade {
                    b = b.fade(3.0, 1.5);
                }
                set.push(b.build().unwrap(), color * 0.1).unwrap();
            }
        }
    }
    set
}

/// Points over the floor and in the air above it, with the index of
/// their normal.
fn points() -> Vec<(Vec3, usize)> {
    (0..20_000)
        .map(|i| {
            let p = Vec3::new(
                (golden(i, 0.15) * 48.0 - 24.0) as f32,
                (golden(i, 0.45) * 48.0 - 24.0) as f32,
                if i % 4 == 0 {
                    (golden(i, 0.75) * 6.0) as f32
                } else {
                    0.0
                },
            );
            (p, i % NORMAL_VALUES.len())
        })
        .collect()
}

/// One input per point and channel.
fn inputs(points: &[(Vec3, usize)]) -> Vec<[f32; 4]> {
    points
        .iter()
        .flat_map(|&(p, normal)| {
            (0..3u32).map(move |channel| {
                let w = channel | (normal as u32) << 2;
                [p.x, p.y, p.z, f32::from_bits(w)]
            })
        })
        .collect()
}

#[test]
fn the_walk_culls_only_lights_that_do_not_reach() {
    let Some(gpu) = gpu_or_skip("the_walk_culls_only_lights_that_do_not_reach") else {
        return;
    };
    let set = scene();
    let buffer = set.gpu_params();
    let points = points();
    let inputs = inputs(&points);
    let module = format!("{WGSL}\n{LIGHT_SET_WGSL}\n{EVERY_LIGHT}");
    let walked = gpu.run(
        &module,
        &entry("light_set_shade"),
        &buffer.to_bytes(),
        &inputs,
    );
    let every = gpu.run(&module, &entry("every_light"), &buffer.to_bytes(), &inputs);
    // The same walk counting the lights it evaluates instead of summing
    // them: the culling must skip most of them.
    const TERM: &str = "sum = sum + spotlight_set_light(spotlight_set[i], point, normal);";
    assert_eq!(
        LIGHT_SET_WGSL.matches(TERM).count(),
        1,
        "the walk sums its lights in one place"
    );
    let counting = format!(
        "{WGSL}\n{}",
        LIGHT_SET_WGSL.replace(TERM, "sum = sum + vec3<f32>(1.0);")
    );
    let counts = gpu.run(
        &counting,
        &entry("light_set_shade"),
        &buffer.to_bytes(),
        &inputs,
    );
    let mean = counts.iter().map(|&c| f64::from(c)).sum::<f64>() / counts.len() as f64;
    eprintln!(
        "the walk evaluates {mean:.1} of {} lights per point",
        buffer.light_count()
    );
    assert!(
        mean < buffer.light_count() as f64 / 2.0,
        "the hierarchy skips most lights"
    );
    // And never one that lights the point (counted on the CPU).
    for (i, &(p, _)) in points.iter().enumerate() {
        let lighting = set.iter().filter(|(_, l)| l.intensity(p) > 0.0).count();
        assert!(
            counts[3 * i] as usize >= lighting,
            "{p:?}: the walk evaluates {} lights, {lighting} light it",
            counts[3 * i]
        );
    }
    let lit = every.iter().filter(|&&v| v > 0.0).count();
    eprintln!(
        "{} lights, {} nodes; {} of {} channel values lit",
        buffer.light_count(),
        buffer.node_count(),
        lit,
        every.len()
    );
    assert!(
        lit > every.len() / 4,
        "the scene lights a good part of the points"
    );
    for (i, (w, e)) in walked.iter().zip(&every).enumerate() {
        assert_eq!(
            w.to_bits(),
            e.to_bits(),
            "point {:?}, channel {}: walked {w}, every light {e}",
            points[i / 3].0,
            i % 3
        );
    }
}

#[test]
fn the_walk_agrees_with_shade_points() {
    let Some(gpu) = gpu_or_skip("the_walk_agrees_with_shade_points") else {
        return;
    };
    let set = scene();
    let points = points();
    let module = format!("{WGSL}\n{LIGHT_SET_WGSL}");
    let gpu_values = gpu.run(
        &module,
        &entry("light_set_shade"),
        &set.gpu_params().to_bytes(),
        &inputs(&points),
    );
    let positions: Vec<Vec3> = points.iter().map(|&(p, _)| p).collect();
    let normals: Vec<Vec3> = points
        .iter()
        .map(|&(_, n)| Vec3::from_array(NORMAL_VALUES[n]))
        .collect();
    let mut cpu = vec![Vec3::ZERO; points.len()];
    set.shade_points(&positions, &normals, &mut cpu).unwrap();
    let colour_sum = set
        .iter()
        .fold(Vec3::ZERO, |s, (id, _)| s + set.color(id).unwrap());
    let bound = colour_sum * 2f32.powi(-17);
    let mut worst: f32 = 0.0;
    for (i, &g) in gpu_values.iter().enumerate() {
        let channel = i % 3;
        let c = cpu[i / 3][channel];
        let ratio = (g - c).abs() / bound[channel];
        worst = worst.max(ratio);
        assert!(
            ratio <= 1.0,
            "point {:?}, channel {channel}: GPU {g}, CPU {c}",
            points[i / 3].0
        );
    }
    eprintln!("SUMMARY light set: worst |GPU − CPU| / (Σ|color|·2^-17) = {worst:.4}");
}
