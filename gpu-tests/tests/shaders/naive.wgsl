// naive.wgsl: POV-Ray's spotlight as a renderer author would first write it,
// in cosine space with the GPU's builtins. Test-only: the baseline that the
// crate's shader (src/shaders/spotlight.wgsl) is compared against, for cost
// (gpu-tests/examples/shader_cost.rs) and as a second opinion in tests.
//
// It follows POV-Ray's rule (../shared/spec/SEMANTICS.md) exactly in exact
// arithmetic:
//
//   c = cos θ = (d / |d|) · a
//   c <= 0                     → 0 (the hard cut at 90°, always)
//   A = c^t                    (pow(c, 0) = 1 for c > 0)
//   if cos r > 0 and c < cos r → A *= S(c), with S = 0 below cos f and the
//                                cubic p²(3 − 2p), p = (c − cos f) / (cos r − cos f),
//                                between the cones
//   fade: A *= 2 / (1 + (D/D0)^n) or D^(−n)
//
// which also covers radius == falloff (a hard edge: c < cos r = cos f is
// dark, so the division never sees 0), radius > falloff (every c < cos r is
// below cos f: a hard edge at the radius) and radius >= 90° (cos r <= 0: no
// band, falloff ignored). What it does not do is what makes it naive: f32
// cosines (1 − cos θ cancels for narrow cones), the builtin pow (whose
// accuracy WebGPU and Vulkan leave loose), a NaN at the light's location
// (0 / 0), and no care for overflowing or non-finite points.

// 48 bytes: three 16-byte rows, the same in uniform and storage buffers.
struct NaiveSpot {
    location: vec3<f32>,
    // cos(radius), computed once on the CPU.
    cos_radius: f32,
    // Unit vector from the location towards point_at.
    axis: vec3<f32>,
    // cos(falloff).
    cos_falloff: f32,
    tightness: f32,
    // D0, for the classic fade.
    fade_distance: f32,
    // n.
    fade_power: f32,
    // 0: none, 1: classic 2 / (1 + (D/D0)^n), 2: inverse power D^(−n).
    fade_kind: u32,
}

fn naive_spot_intensity(light: NaiveSpot, point: vec3<f32>) -> f32 {
    let d = point - light.location;
    let dist = length(d);
    let c = dot(d / dist, light.axis);
    if (c <= 0.0) {
        return 0.0;
    }
    var a = pow(c, light.tightness);
    if (light.cos_radius > 0.0 && c < light.cos_radius) {
        if (c < light.cos_falloff) {
            return 0.0;
        }
        let p = (c - light.cos_falloff) / (light.cos_radius - light.cos_falloff);
        a = a * p * p * (3.0 - 2.0 * p);
    }
    if (light.fade_kind == 1u) {
        a = a * 2.0 / (1.0 + pow(dist / light.fade_distance, light.fade_power));
    } else if (light.fade_kind == 2u) {
        a = a * pow(dist, -light.fade_power);
    }
    return a;
}
