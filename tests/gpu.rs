//! The WGSL shaders on a real Vulkan device (Mesa's lavapipe in CI), through
//! the compute harness of `tests/common/gpu.rs`.
//!
//! Without a Vulkan adapter every test prints a `SKIPPED` line and passes;
//! with `SPOTLIGHT_REQUIRE_GPU=1` (as `.ci/run` sets) it fails instead.

mod common;
#[path = "common/gpu.rs"]
mod gpu;

use gpu::gpu_or_skip;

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
    let mut state = seed;
    let mut next = move || {
        // SplitMix64.
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let mut number = move || {
        let r = next();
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
