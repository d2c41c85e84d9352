#!/usr/bin/env bash
# Regenerate naga's translations of spotlight::shader::WGSL in
# src/shaders/generated/ (GLSL 4.50, GLSL ES 3.00, HLSL, MSL), then
# validate them. gpu-tests/tests/shaders.rs fails while the committed files
# differ from what the current WGSL and naga give: run this and commit the
# result.
#
#   scripts/shader-translations.sh                # regenerate and validate
#   scripts/shader-translations.sh --no-validate  # regenerate only
#
# The translation is gpu-tests/examples/shader_translations.rs over
# gpu-tests/tests/common/translate.rs (naga, a dev-dependency of the
# `gpu-tests/` workspace member). The validation compiles each file the way
# a renderer uses it, after a `#version` line or before its own entry point,
# with bindings of the three light structs and a main that calls the three
# functions:
#   - GLSL 4.50 as a fragment and a compute shader, GLSL ES 3.00 as a fragment
#     and a vertex shader (ES 3.00 has no compute shaders), by
#     glslangValidator (Debian/Ubuntu: glslang-tools), with the std140 offsets
#     of the structs from its reflection; the 4.50 ones also to SPIR-V,
#     checked by spirv-val when it is installed (spirv-tools).
#   - HLSL as a pixel and a compute shader, by glslangValidator's HLSL front
#     end (to SPIR-V, then spirv-val). That is not Microsoft's compiler: where
#     dxc is on PATH, it compiles them too (ps_6_0, cs_6_0).
#   - MSL only where Apple's compiler is (`xcrun metal`, macOS); skipped
#     elsewhere.
# A missing tool skips its step with a message; a failing one fails the script.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
validate=1
case "${1:-}" in
    "") ;;
    --no-validate) validate=0 ;;
    *) echo "usage: $0 [--no-validate]" >&2; exit 2 ;;
esac

cd "$root"
cargo run --quiet -p spotlight-gpu-tests --example shader_translations

[ "$validate" = 1 ] || exit 0

gen="$root/src/shaders/generated"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
have() { command -v "$1" >/dev/null 2>&1; }

spirv_val() {
    if have spirv-val; then
        spirv-val "$1"
    else
        echo "  (spirv-val not found: SPIR-V not validated)"
    fi
}

# --- GLSL ---------------------------------------------------------------------
if have glslangValidator; then
    uses_450_frag='
layout(std140, binding = 0) uniform Lights {
    SpotLight spot;
    CylinderLight cylinder;
    PointLight point_light;
} lights;
layout(location = 0) in vec3 position;
layout(location = 0) out vec4 color;
void main() {
    color = vec4(spot_intensity(lights.spot, position),
                 cylinder_intensity(lights.cylinder, position),
                 point_intensity(lights.point_light, position), 1.0);
}'
    uses_450_comp='
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Spots { SpotLight spots[]; };
layout(std430, binding = 1) readonly buffer Cylinders { CylinderLight cylinders[]; };
layout(std430, binding = 2) readonly buffer Points { PointLight point_lights[]; };
layout(std430, binding = 3) readonly buffer Positions { vec4 positions[]; };
layout(std430, binding = 4) writeonly buffer Results { vec4 results[]; };
void main() {
    uint i = gl_GlobalInvocationID.x;
    vec3 p = positions[i].xyz;
    results[i] = vec4(spot_intensity(spots[i], p), cylinder_intensity(cylinders[i], p),
                      point_intensity(point_lights[i], p), 0.0);
}'
    uses_300es_frag='
layout(std140) uniform Lights {
    SpotLight spot;
    CylinderLight cylinder;
    PointLight point_light;
} lights;
in vec3 position;
out vec4 color;
void main() {
    color = vec4(spot_intensity(lights.spot, position),
                 cylinder_intensity(lights.cylinder, position),
                 point_intensity(lights.point_light, position), 1.0);
}'
    uses_300es_vert='
layout(std140) uniform Lights {
    SpotLight spot;
    CylinderLight cylinder;
    PointLight point_light;
} lights;
in vec3 position;
out vec3 intensity;
void main() {
    intensity = vec3(spot_intensity(lights.spot, position),
                     cylinder_intensity(lights.cylinder, position),
                     point_intensity(lights.point_light, position));
    gl_Position = vec4(position, 1.0);
}'
    { echo '#version 450'; cat "$gen/spotlight.450.glsl"; echo "$uses_450_frag"; } >"$tmp/v450.frag"
    { echo '#version 450'; cat "$gen/spotlight.450.glsl"; echo "$uses_450_comp"; } >"$tmp/v450.comp"
    { echo '#version 300 es'; cat "$gen/spotlight.300es.glsl"; echo "$uses_300es_frag"; } >"$tmp/v300es.frag"
    { echo '#version 300 es'; cat "$gen/spotlight.300es.glsl"; echo "$uses_300es_vert"; } >"$tmp/v300es.vert"
    for shader in v450.frag v450.comp v300es.frag v300es.vert; do
        echo "glslangValidator: $shader (OpenGL)"
        glslangValidator "$tmp/$shader" >"$tmp/log" || { cat "$tmp/log"; exit 1; }
    done
    # The std140 layout: the structs are 96, 112 and 48 bytes, as the crate's
    # GpuSpotLight, GpuCylinderLight and GpuPointLight.
    for shader in v450.frag v300es.frag; do
        echo "glslangValidator: $shader (std140 offsets)"
        glslangValidator -l -q "$tmp/$shader" >"$tmp/log" || { cat "$tmp/log"; exit 1; }
        for expected in 'Lights.cylinder.location: offset 96,' 'Lights.point_light.location: offset 208,' \
            'Lights: offset -1, type ffffffff, size 256,'; do
            grep -qF "$expected" "$tmp/log" ||
                { echo "expected \"$expected\" in:"; cat "$tmp/log"; exit 1; }
        done
    done
    for shader in v450.frag v450.comp; do
        echo "glslangValidator: $shader (SPIR-V, Vulkan)"
        glslangValidator -V "$tmp/$shader" -o "$tmp/$shader.spv" >"$tmp/log" ||
            { cat "$tmp/log"; exit 1; }
        spirv_val "$tmp/$shader.spv"
    done
else
    echo "GLSL and HLSL: skipped (glslangValidator not found; Debian/Ubuntu: glslang-tools)"
fi

# --- HLSL ---------------------------------------------------------------------
uses_hlsl_ps='
cbuffer Lights : register(b0) {
    SpotLight spot;
    CylinderLight cylinder;
    PointLight point_light;
};
float4 main(float3 position : TEXCOORD0) : SV_Target {
    return float4(spot_intensity(spot, position), cylinder_intensity(cylinder, position),
                  point_intensity(point_light, position), 1.0);
}'
uses_hlsl_cs='
StructuredBuffer<SpotLight> spots : register(t0);
StructuredBuffer<CylinderLight> cylinders : register(t1);
StructuredBuffer<PointLight> point_lights : register(t2);
StructuredBuffer<float4> positions : register(t3);
RWStructuredBuffer<float4> results : register(u0);
[numthreads(64, 1, 1)]
void main(uint3 id : SV_DispatchThreadID) {
    float3 p = positions[id.x].xyz;
    results[id.x] = float4(spot_intensity(spots[id.x], p), cylinder_intensity(cylinders[id.x], p),
                           point_intensity(point_lights[id.x], p), 0.0);
}'
{ cat "$gen/spotlight.hlsl"; echo "$uses_hlsl_ps"; } >"$tmp/ps.hlsl"
{ cat "$gen/spotlight.hlsl"; echo "$uses_hlsl_cs"; } >"$tmp/cs.hlsl"
if have glslangValidator; then
    for shader in ps:frag cs:comp; do
        name=${shader%%:*}
        echo "glslangValidator: $name.hlsl (HLSL front end, SPIR-V)"
        glslangValidator -D -V -e main -S "${shader##*:}" "$tmp/$name.hlsl" -o "$tmp/$name.spv" \
            >"$tmp/log" || { cat "$tmp/log"; exit 1; }
        spirv_val "$tmp/$name.spv"
    done
fi
if have dxc; then
    for shader in ps:ps_6_0 cs:cs_6_0; do
        name=${shader%%:*}
        echo "dxc: $name.hlsl (${shader##*:})"
        dxc -T "${shader##*:}" -E main "$tmp/$name.hlsl" -Fo "$tmp/$name.dxil" >"$tmp/log" ||
            { cat "$tmp/log"; exit 1; }
    done
else
    echo "HLSL with dxc: skipped (dxc not found)"
fi

# --- MSL ----------------------------------------------------------------------
if have xcrun && xcrun --find metal >/dev/null 2>&1; then
    { cat "$gen/spotlight.metal"; cat <<'EOF'
kernel void validate_lights(constant SpotLight& spot [[buffer(0)]],
                            constant CylinderLight& cylinder [[buffer(1)]],
                            constant PointLight& point_light [[buffer(2)]],
                            device const float4* positions [[buffer(3)]],
                            device float4* results [[buffer(4)]],
                            uint i [[thread_position_in_grid]]) {
    float3 p = positions[i].xyz;
    results[i] = float4(spot_intensity(spot, p), cylinder_intensity(cylinder, p),
                        point_intensity(point_light, p), 0.0);
}
EOF
    } >"$tmp/k.metal"
    echo "xcrun metal: k.metal"
    xcrun -sdk macosx metal -c "$tmp/k.metal" -o "$tmp/k.air"
else
    echo "MSL: skipped (no Metal compiler: xcrun metal is macOS only)"
fi
echo "ok"
