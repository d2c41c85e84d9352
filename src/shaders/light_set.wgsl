// light_set.wgsl: a whole light set in one storage buffer, walked per point.
// Needs the module spotlight.wgsl (spotlight::shader::WGSL) and, declared by
// the renderer, the buffer `LightSet::gpu_params()` fills:
//
//   @group(0) @binding(0) var<storage, read> spotlight_set: array<SpotlightSetEntry>;
//
// Entry 0 is the header (nodes, lights, first light entry); entries 1 to
// `nodes` are the culling hierarchy in preorder, each with the entry that
// follows its subtree, so the walk needs no stack; then the lights, each with
// its colour, in the hierarchy's order. The layout is in the Rust docs of
// `LightSet::gpu_params` (src/scene/gpu.rs).

struct SpotlightSetEntry {
    rows: array<vec4<u32>, 8>,
}

// Σ color · A(point) · max(0, N·L) over the lights whose bounds hold the
// point: what LightSet::shade_points computes (summed in another order).
fn light_set_shade(point: vec3<f32>, normal: vec3<f32>) -> vec3<f32> {
    var sum = vec3<f32>(0.0);
    let bits = bitcast<vec3<u32>>(point) & vec3<u32>(0x7f800000u);
    if (any(bits == vec3<u32>(0x7f800000u))) {
        return sum;
    }
    let header = spotlight_set[0].rows[0];
    let end = 1u + header.x;
    var at = 1u;
    while (at < end) {
        let node = spotlight_set[at];
        if (!spotlight_node_may_reach(node, point)) {
            at = node.rows[3].z;
            continue;
        }
        let count = node.rows[3].y;
        if (count == 0u) {
            at = at + 1u;
            continue;
        }
        let first = node.rows[3].x;
        for (var i = first; i < first + count; i = i + 1u) {
            sum = sum + spotlight_set_light(spotlight_set[i], point, normal);
        }
        at = node.rows[3].z;
    }
    return sum;
}

// One light's term color · A · max(0, N·L).
fn spotlight_set_light(e: SpotlightSetEntry, point: vec3<f32>, normal: vec3<f32>) -> vec3<f32> {
    let kind = e.rows[0].x;
    let color = bitcast<vec3<f32>>(e.rows[0].yzw);
    var a = 0.0;
    var towards: vec3<f32>;
    if (kind == 0u) {
        let light = spotlight_set_spot(e);
        a = spot_intensity(light, point);
        towards = light.location - point;
    } else if (kind == 1u) {
        let light = spotlight_set_cylinder(e);
        a = cylinder_intensity(light, point);
        towards = -light.axis;
    } else {
        let light = spotlight_set_point(e);
        a = point_intensity(light, point);
        towards = light.location - point;
    }
    if (!(a > 0.0)) {
        return vec3<f32>(0.0);
    }
    let n_dot_l = dot(normal, towards) / length(towards);
    // NaN (a non-finite normal) fails the test too.
    return select(vec3<f32>(0.0), color * (a * n_dot_l), n_dot_l > 0.0);
}

// Whether a node's bound may hold the point: the box of offsets from its
// apexes within its range, and meeting its cone (the CPU's test, on bounds
// widened for f32).
fn spotlight_node_may_reach(node: SpotlightSetEntry, point: vec3<f32>) -> bool {
    let lo = point - bitcast<vec3<f32>>(node.rows[1].xyz);
    let hi = point - bitcast<vec3<f32>>(node.rows[0].xyz);
    let nearest = clamp(vec3<f32>(0.0), lo, hi);
    if (dot(nearest, nearest) > bitcast<f32>(node.rows[1].w)) {
        return false;
    }
    if (node.rows[2].w != 0u || all(nearest == vec3<f32>(0.0))) {
        return true;
    }
    let w = bitcast<vec3<f32>>(node.rows[2].xyz);
    let cos_angle = bitcast<f32>(node.rows[0].w);
    if (cos_angle <= 0.0) {
        // Past 90°: the cone misses the box only if it misses every corner.
        for (var c = 0u; c < 8u; c = c + 1u) {
            let corner = select(lo, hi, vec3<bool>((c & 1u) != 0u, (c & 2u) != 0u, (c & 4u) != 0u));
            if (dot(w, corner) >= cos_angle * length(corner)) {
                return true;
            }
        }
        return false;
    }
    // A separating plane through the apex, normal w·|q| − cos θ · q, for q
    // the box's point nearest the axis: the box is outside the cone if it
    // lies wholly on the plane's negative side.
    let centre = 0.5 * (lo + hi);
    let q = clamp(w * max(dot(w, centre), 0.0), lo, hi);
    let n = w * length(q) - cos_angle * q;
    let support = max(n * lo, n * hi);
    return support.x + support.y + support.z >= 0.0;
}

fn spotlight_set_profile(a: vec4<u32>, b: vec4<u32>) -> SpotlightProfile {
    return SpotlightProfile(bitcast<f32>(a.x), bitcast<f32>(a.y), bitcast<f32>(a.z), bitcast<f32>(a.w),
        b.x, b.y, b.z, b.w);
}

fn spotlight_set_fade(a: vec4<u32>, b: vec4<u32>) -> SpotlightFade {
    return SpotlightFade(a.x, a.y, bitcast<f32>(a.z), bitcast<f32>(a.w),
        bitcast<f32>(b.x), bitcast<f32>(b.y), bitcast<f32>(b.z), bitcast<f32>(b.w));
}

fn spotlight_set_spot(e: SpotlightSetEntry) -> SpotLight {
    let r = e.rows;
    return SpotLight(bitcast<vec3<f32>>(r[1].xyz), bitcast<f32>(r[1].w),
        bitcast<vec3<f32>>(r[2].xyz), bitcast<f32>(r[2].w),
        spotlight_set_profile(r[3], r[4]), spotlight_set_fade(r[5], r[6]));
}

fn spotlight_set_cylinder(e: SpotlightSetEntry) -> CylinderLight {
    let r = e.rows;
    let f = bitcast<vec4<f32>>(r[3]);
    return CylinderLight(bitcast<vec3<f32>>(r[1].xyz), bitcast<f32>(r[1].w),
        bitcast<vec3<f32>>(r[2].xyz), bitcast<f32>(r[2].w), f.x, f.y, f.z, f.w,
        spotlight_set_profile(r[4], r[5]), spotlight_set_fade(r[6], r[7]));
}

fn spotlight_set_point(e: SpotlightSetEntry) -> PointLight {
    let r = e.rows;
    return PointLight(bitcast<vec3<f32>>(r[1].xyz), bitcast<f32>(r[1].w), spotlight_set_fade(r[2], r[3]));
}
