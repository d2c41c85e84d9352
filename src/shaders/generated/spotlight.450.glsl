// spotlight.450.glsl: the spotlight crate's WGSL module
// (spotlight::shader::WGSL: src/shaders/spotlight.wgsl, then
// src/shaders/polynomials.wgsl) in GLSL 4.50 (core), translated by naga
// 30.0.2.
//
// GENERATED: do not edit. Regenerate with scripts/shader-translations.sh
// (which runs `cargo run -p spotlight-gpu-tests --example
// shader_translations`); gpu-tests/tests/shaders.rs fails while this file
// differs from what the current WGSL and naga give.
//
// Use: insert this text right after your shader's `#version 450` line (by
// concatenation or an #include-style preprocessor), in any stage. It declares
// no inputs, outputs or bindings. The structs have the same std140 and std430
// layout as the crate's GpuSpotLight, GpuCylinderLight and GpuPointLight, e.g.
// `layout(std140, binding = 0) uniform Lights { SpotLight spot; };` filled
// with `light.gpu_params().to_bytes()`, then `spot_intensity(spot, p)`.
//
// How: naga's GLSL backend translates one entry point and the module has none,
// so the generator appends a fragment entry point without inputs, outputs or
// bindings that calls the three functions, translates, and cuts naga's
// `#version` line and that entry point's `main` from the output.
//
// Names: the structs SpotLight, CylinderLight and PointLight and the functions
// spot_intensity, cylinder_intensity and point_intensity keep their WGSL
// names. So does every other name.

struct SpotlightProfile {
    float u_edge;
    float inv_width;
    float tightness;
    float int_u_max;
    uint band;
    uint power;
    uint int_power;
    uint fast;
};
struct SpotlightFade {
    uint kind;
    uint fast;
    float d0_significand;
    float exponent_offset;
    float power;
    float power_hi;
    float power_lo;
    float reserved;
};
struct SpotLight {
    vec3 location;
    float lit_sin_squared;
    vec3 axis;
    float reserved;
    SpotlightProfile profile;
    SpotlightFade fade;
};
struct CylinderLight {
    vec3 location;
    float falloff_significand;
    vec3 axis;
    float falloff_exponent;
    float inv_falloff;
    float reserved_a;
    float reserved_b;
    float reserved_c;
    SpotlightProfile profile;
    SpotlightFade fade;
};
struct PointLight {
    vec3 location;
    float reserved;
    SpotlightFade fade;
};
struct SpotlightOffset {
    vec3 d;
    float shift;
    bool valid;
};
const float SPOTLIGHT_MIN_DIST_SQ = 7.888609e-31;
const float SPOTLIGHT_MAX_DIST_SQ = 1.2676506e30;
const float SPOTLIGHT_BIG = 1.2676506e30;
const float SPOTLIGHT_BIG_SCALE = 5.421011e-20;
const float SPOTLIGHT_FLUSH_VALUE = 5.421011e-20;
const float SPOTLIGHT_SQRT_TWO = 1.4142135;
const float SPOTLIGHT_LOG2_E = 1.442695;
const float SPOTLIGHT_FLUSH = -64.0;
const float SPOTLIGHT_MIN_NORMAL = 1.1754944e-38;


float spotlight_max_component(vec3 v) {
    return max(v.x, max(v.y, v.z));
}

float spotlight_exponent(float x) {
    return float((int(((floatBitsToUint(x) >> 23u) & 255u)) - 127));
}

float spotlight_pow2i(float n) {
    return uintBitsToFloat((uint((int(n) + 127)) << 23u));
}

SpotlightOffset spotlight_rescaled_offset(vec3 location, vec3 point) {
    SpotlightOffset result = SpotlightOffset(vec3(0.0), 0.0, false);
    vec3 d = vec3(0.0);
    uvec3 bits = (floatBitsToUint(point) & uvec3(2139095040u));
    if (any(equal(bits, uvec3(2139095040u)))) {
        SpotlightOffset _e16 = result;
        return _e16;
    }
    d = (point - location);
    float _e20 = spotlight_max_component(abs(point));
    float _e22 = spotlight_max_component(abs(location));
    if ((max(_e20, _e22) >= SPOTLIGHT_BIG)) {
        d = ((point * SPOTLIGHT_BIG_SCALE) - (location * SPOTLIGHT_BIG_SCALE));
        result.shift = 64.0;
    }
    vec3 _e33 = d;
    float _e35 = spotlight_max_component(abs(_e33));
    if (!((_e35 > 0.0))) {
        SpotlightOffset _e39 = result;
        return _e39;
    }
    float _e40 = spotlight_exponent(_e35);
    float half_ = floor((0.5 * _e40));
    vec3 _e45 = d;
    float _e47 = spotlight_pow2i(-(half_));
    float _e50 = spotlight_pow2i((half_ - _e40));
    result.d = ((_e45 * _e47) * _e50);
    float _e54 = result.shift;
    result.shift = (_e54 + _e40);
    result.valid = true;
    SpotlightOffset _e58 = result;
    return _e58;
}

SpotlightOffset spotlight_offset(vec3 location_1, vec3 point_1) {
    SpotlightOffset result_1 = SpotlightOffset(vec3(0.0), 0.0, false);
    bool local = false;
    result_1 = SpotlightOffset((point_1 - location_1), 0.0, true);
    vec3 _e8 = result_1.d;
    vec3 _e10 = result_1.d;
    float dist2_ = dot(_e8, _e10);
    if ((dist2_ >= SPOTLIGHT_MIN_DIST_SQ)) {
        local = (dist2_ <= SPOTLIGHT_MAX_DIST_SQ);
    } else {
        local = false;
    }
    bool _e19 = local;
    if (!(_e19)) {
        SpotlightOffset _e21 = spotlight_rescaled_offset(location_1, point_1);
        result_1 = _e21;
    }
    SpotlightOffset _e22 = result_1;
    return _e22;
}

float spotlight_powi(float x_1, uint n_1) {
    float x2_ = (x_1 * x_1);
    float x4_ = (x2_ * x2_);
    float x8_ = (x4_ * x4_);
    float low = ((((n_1 & 1u) != 0u) ? x_1 : 1.0) * (((n_1 & 2u) != 0u) ? x2_ : 1.0));
    return ((low * (((n_1 & 4u) != 0u) ? x4_ : 1.0)) * (((n_1 & 8u) != 0u) ? x8_ : 1.0));
}

float spotlight_significand(float x_2) {
    return uintBitsToFloat(((floatBitsToUint(x_2) & 8388607u) | 1065353216u));
}

float spotlight_poly_log2_atanh_fast(float z) {
    return (2.885326 + (z * 0.97912806));
}

float spotlight_poly_log2_atanh_precise(float z_1) {
    return (2.88539 + (z_1 * (0.96179885 + (z_1 * (0.5767144 + (z_1 * 0.43173587))))));
}

vec2 spotlight_log2_parts(float y, bool fast) {
    float m = 0.0;
    float e = 0.0;
    float g = 0.0;
    float _e2 = spotlight_significand(y);
    m = _e2;
    float _e4 = spotlight_exponent(y);
    e = _e4;
    float _e6 = m;
    if ((_e6 >= SPOTLIGHT_SQRT_TWO)) {
        float _e9 = m;
        m = (_e9 * 0.5);
        float _e12 = e;
        e = (_e12 + 1.0);
    }
    float _e15 = m;
    float _e18 = m;
    float s = ((_e15 - 1.0) / (_e18 + 1.0));
    if (fast) {
        float _e24 = spotlight_poly_log2_atanh_fast((s * s));
        g = _e24;
    } else {
        float _e26 = spotlight_poly_log2_atanh_precise((s * s));
        g = _e26;
    }
    float _e27 = e;
    float _e28 = g;
    return vec2(_e27, (s * _e28));
}

float spotlight_poly_exp2_fast(float r) {
    return (1.0 + (r * (0.6931136 + (r * (0.2402071 + (r * (0.055976883 + (r * 0.009782912))))))));
}

float spotlight_poly_exp2_precise(float r_1) {
    return (1.0 + (r_1 * (0.6931472 + (r_1 * (0.2402265 + (r_1 * (0.055504005 + (r_1 * (0.009618057 + (r_1 * (0.0013341951 + (r_1 * (0.00015461368 + (r_1 * 1.3359827e-5))))))))))))));
}

float spotlight_exp2_reduced(float r_2, bool fast_1) {
    if (fast_1) {
        float _e2 = spotlight_poly_exp2_fast(r_2);
        return _e2;
    }
    float _e3 = spotlight_poly_exp2_precise(r_2);
    return _e3;
}

float spotlight_exp2_nonpositive(float z_2, bool fast_2) {
    float zc = max(z_2, SPOTLIGHT_FLUSH);
    float n_2 = roundEven(zc);
    float _e6 = spotlight_exp2_reduced((zc - n_2), fast_2);
    float _e7 = spotlight_pow2i(n_2);
    float value_1 = (_e6 * _e7);
    return ((z_2 >= SPOTLIGHT_FLUSH) ? value_1 : 0.0);
}

float spotlight_pow_one_minus(float v_1, float t, bool fast_3) {
    float log2_y = 0.0;
    bool local_1 = false;
    float y_2 = max((1.0 - v_1), SPOTLIGHT_FLUSH_VALUE);
    vec2 _e7 = spotlight_log2_parts(y_2, fast_3);
    log2_y = (_e7.x + _e7.y);
    if (!(!(fast_3))) {
        local_1 = (t > 1024.0);
    } else {
        local_1 = true;
    }
    bool _e19 = local_1;
    if (_e19) {
        float _e25 = log2_y;
        log2_y = ((((1.0 - y_2) - v_1) * SPOTLIGHT_LOG2_E) + _e25);
    }
    float _e27 = log2_y;
    float _e29 = spotlight_exp2_nonpositive((t * _e27), fast_3);
    return _e29;
}

float spotlight_poly_log2_direct_fast(float v_2) {
    return (1.4426857 + (v_2 * (0.7226394 + (v_2 * (0.45253175 + (v_2 * (0.5819295 + (v_2 * (-0.44881356 + (v_2 * 1.221068))))))))));
}

float spotlight_poly_log2_direct_precise(float v_3) {
    return (1.442695 + (v_3 * (0.7213495 + (v_3 * (0.48077148 + (v_3 * (0.36379266 + (v_3 * (0.25000796 + (v_3 * (0.5097877 + (v_3 * (-0.9139248 + (v_3 * (2.9528375 + (v_3 * (-3.682665 + (v_3 * 2.5617058))))))))))))))))));
}

float spotlight_pow_one_minus_near(float v_4, float t_1, bool fast_4) {
    float q = 0.0;
    float w = min(v_4, 0.5);
    if (fast_4) {
        float _e6 = spotlight_poly_log2_direct_fast(w);
        q = _e6;
    } else {
        float _e7 = spotlight_poly_log2_direct_precise(w);
        q = _e7;
    }
    float _e10 = q;
    float _e12 = spotlight_exp2_nonpositive(((-(t_1) * w) * _e10), fast_4);
    return _e12;
}

float spotlight_shade(SpotlightProfile p, float u) {
    float band = 1.0;
    float power = 1.0;
    if ((p.band == 1u)) {
        band = ((u <= p.u_edge) ? 1.0 : 0.0);
    } else {
        if ((p.band == 2u)) {
            float s_1 = clamp(((p.u_edge - u) * p.inv_width), 0.0, 1.0);
            band = ((s_1 * s_1) * (3.0 - (s_1 + s_1)));
        }
    }
    if ((p.power == 1u)) {
        float _e37 = spotlight_powi((1.0 - min(u, p.int_u_max)), p.int_power);
        power = ((u <= p.int_u_max) ? _e37 : 0.0);
    } else {
        if ((p.power == 2u)) {
            float _e49 = spotlight_pow_one_minus(u, p.tightness, (p.fast != 0u));
            power = _e49;
        } else {
            if ((p.power == 3u)) {
                float _e57 = spotlight_pow_one_minus_near(u, p.tightness, (p.fast != 0u));
                power = _e57;
            }
        }
    }
    float _e58 = power;
    float _e59 = band;
    return (_e58 * _e59);
}

float spotlight_exp2_split(float hi, float lo, bool fast_5) {
    float z_3 = clamp((hi + lo), SPOTLIGHT_FLUSH, 64.0);
    float n_3 = roundEven(z_3);
    float r_3 = clamp(((hi - n_3) + lo), (SPOTLIGHT_FLUSH - n_3), (64.0 - n_3));
    float _e15 = spotlight_exp2_reduced(r_3, fast_5);
    float _e16 = spotlight_pow2i(n_3);
    return (_e15 * _e16);
}

float spotlight_fade_power(SpotlightFade f, float y_1, float extra) {
    vec2 _e6 = spotlight_log2_parts(y_1, (f.fast != 0u));
    float e_1 = (_e6.x + extra);
    float lo_1 = ((f.power_lo * e_1) + (f.power * _e6.y));
    float _e20 = spotlight_exp2_split((f.power_hi * e_1), lo_1, (f.fast != 0u));
    return _e20;
}

float spotlight_apply_fade(SpotlightFade f_1, float value, float dist, float shift) {
    if ((f_1.kind == 1u)) {
        float y_3 = max((dist / f_1.d0_significand), SPOTLIGHT_MIN_NORMAL);
        float _e13 = spotlight_fade_power(f_1, y_3, (shift + f_1.exponent_offset));
        return ((value + value) / (1.0 + _e13));
    } else {
        if ((f_1.kind == 2u)) {
            float _e23 = spotlight_fade_power(f_1, max(dist, SPOTLIGHT_MIN_NORMAL), shift);
            return (value * _e23);
        }
    }
    return value;
}

float spot_intensity(SpotLight light, vec3 point_2) {
    SpotlightOffset _e3 = spotlight_offset(light.location, point_2);
    if (!(_e3.valid)) {
        return 0.0;
    }
    vec3 d_1 = _e3.d;
    float k = dot(d_1, light.axis);
    if (!((k > 0.0))) {
        return 0.0;
    }
    float dist2_1 = dot(d_1, d_1);
    vec3 c = cross(d_1, light.axis);
    float dist_1 = sqrt(dist2_1);
    float u_2 = (dot(c, c) / (dist_1 * (dist_1 + k)));
    float _e23 = spotlight_shade(light.profile, u_2);
    float _e26 = spotlight_apply_fade(light.fade, _e23, dist_1, _e3.shift);
    return _e26;
}

float cylinder_intensity(CylinderLight light_1, vec3 point_3) {
    float u_1 = 0.0;
    bool local_2 = false;
    SpotlightOffset _e3 = spotlight_offset(light_1.location, point_3);
    if (!(_e3.valid)) {
        return 0.0;
    }
    vec3 d_2 = _e3.d;
    float k_1 = dot(d_2, light_1.axis);
    if (!((k_1 > 0.0))) {
        return 0.0;
    }
    vec3 c_1 = cross(d_2, light_1.axis);
    float rho = sqrt(dot(c_1, c_1));
    if ((_e3.shift == 0.0)) {
        local_2 = (light_1.inv_falloff > 0.0);
    } else {
        local_2 = false;
    }
    bool _e28 = local_2;
    if (_e28) {
        u_1 = (rho * light_1.inv_falloff);
    } else {
        float e_2 = (_e3.shift - light_1.falloff_exponent);
        float half_1 = floor((0.5 * e_2));
        float _e42 = spotlight_pow2i(clamp(half_1, -126.0, 127.0));
        float _e48 = spotlight_pow2i(clamp((e_2 - half_1), -126.0, 127.0));
        u_1 = (((rho / light_1.falloff_significand) * _e42) * _e48);
    }
    float _e50 = u_1;
    if (!((_e50 < 1.0))) {
        return 0.0;
    }
    float _e56 = u_1;
    float _e57 = spotlight_shade(light_1.profile, _e56);
    float _e60 = spotlight_apply_fade(light_1.fade, _e57, k_1, _e3.shift);
    return _e60;
}

float point_intensity(PointLight light_2, vec3 point_4) {
    SpotlightOffset _e3 = spotlight_offset(light_2.location, point_4);
    if (!(_e3.valid)) {
        return 0.0;
    }
    float _e12 = spotlight_apply_fade(light_2.fade, 1.0, length(_e3.d), _e3.shift);
    return _e12;
}
