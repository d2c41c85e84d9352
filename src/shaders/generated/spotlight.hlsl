// spotlight.hlsl: the spotlight crate's WGSL module (spotlight::shader::WGSL:
// src/shaders/spotlight.wgsl, then src/shaders/polynomials.wgsl) in HLSL
// (shader model 5.0 or later), translated by naga 30.0.2.
//
// GENERATED: do not edit. Regenerate with scripts/shader-translations.sh
// (which runs `cargo run --example shader_translations`); tests/shaders.rs
// fails while this file differs from what the current WGSL and naga give.
//
// Use: #include this file, or prepend it, in a shader of any stage. It
// declares no resources or entry points. The structs have the crate's
// GpuSpotLight, GpuCylinderLight and GpuPointLight layout in constant buffers
// and structured buffers, e.g. `cbuffer Lights : register(b0) { SpotLight
// spot; };` filled with `light.gpu_params().to_bytes()`, then
// `spot_intensity(spot, p)`. `naga_f2i32` is naga's helper for a float to int
// conversion that is defined out of range.
//
// How: naga's HLSL backend writes every function of a module with no entry
// point; this is its output for the module as it is.
//
// Names: the structs SpotLight, CylinderLight and PointLight and the functions
// spot_intensity, cylinder_intensity and point_intensity keep their WGSL
// names. naga appends `_` to names that end in a digit or that the language
// reserves: lit_sin2 is lit_sin2_, reserved0 is reserved0_, reserved1 is
// reserved1_, reserved2 is reserved2_, SPOTLIGHT_MIN_DIST2 is
// SPOTLIGHT_MIN_DIST2_, SPOTLIGHT_MAX_DIST2 is SPOTLIGHT_MAX_DIST2_,
// SPOTLIGHT_SQRT_2 is SPOTLIGHT_SQRT_2_, spotlight_max3 is spotlight_max3_,
// spotlight_perpendicular2 is spotlight_perpendicular2_. (Member names do not
// change the layout.) Function parameters and locals may be renamed too.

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
    float3 location;
    float lit_sin2_;
    float3 axis;
    float reserved;
    SpotlightProfile profile;
    SpotlightFade fade;
};

struct CylinderLight {
    float3 location;
    float falloff_significand;
    float3 axis;
    float falloff_exponent;
    float inv_falloff;
    float reserved0_;
    float reserved1_;
    float reserved2_;
    SpotlightProfile profile;
    SpotlightFade fade;
};

struct PointLight {
    float3 location;
    float reserved;
    SpotlightFade fade;
};

struct SpotlightOffset {
    float3 d;
    float shift;
    bool valid;
    int _end_pad_0;
    int _end_pad_1;
    int _end_pad_2;
};

static const float SPOTLIGHT_BIG = 1.2676506e30;
static const float SPOTLIGHT_BIG_SCALE = 5.421011e-20;
static const float SPOTLIGHT_MIN_DIST2_ = 7.888609e-31;
static const float SPOTLIGHT_MAX_DIST2_ = 1.2676506e30;
static const float SPOTLIGHT_FLUSH_VALUE = 5.421011e-20;
static const float SPOTLIGHT_SQRT_2_ = 1.4142135;
static const float SPOTLIGHT_LOG2_E = 1.442695;
static const float SPOTLIGHT_FLUSH = -64.0;
static const float SPOTLIGHT_MIN_NORMAL = 1.1754944e-38;

float spotlight_max3_(float3 v)
{
    return max(v.x, max(v.y, v.z));
}

float spotlight_exponent(float x)
{
    return float(asint(asuint(int(((asuint(x) >> 23u) & 255u))) - asuint(int(127))));
}

int naga_f2i32(float value) {
    return int(clamp(value, -2147483600.0, 2147483500.0));
}

float spotlight_pow2i(float n)
{
    return asfloat((uint(asint(asuint(naga_f2i32(n)) + asuint(int(127)))) << 23u));
}

SpotlightOffset spotlight_offset(float3 location, float3 point_)
{
    SpotlightOffset result = (SpotlightOffset)0;
    float3 d = (float3)0;
    float shift = 0.0;
    bool local = (bool)0;

    result.valid = false;
    result.shift = 0.0;
    result.d = (0.0).xxx;
    uint3 bits = (asuint(point_) & (2139095040u).xxx);
    if (any((bits == (2139095040u).xxx))) {
        SpotlightOffset _e18 = result;
        const SpotlightOffset spotlightoffset = _e18;
        return spotlightoffset;
    }
    const float _e20 = spotlight_max3_(abs(point_));
    const float _e22 = spotlight_max3_(abs(location));
    float largest = max(_e20, _e22);
    if ((largest >= SPOTLIGHT_BIG)) {
        d = ((point_ * SPOTLIGHT_BIG_SCALE) - (location * SPOTLIGHT_BIG_SCALE));
        shift = 64.0;
    } else {
        d = (point_ - location);
    }
    float _e37 = d.x;
    float _e39 = d.x;
    float _e42 = d.y;
    float _e44 = d.y;
    float _e48 = d.z;
    float _e50 = d.z;
    float dist2_ = (((_e37 * _e39) + (_e42 * _e44)) + (_e48 * _e50));
    if ((dist2_ >= SPOTLIGHT_MIN_DIST2_)) {
        local = (dist2_ <= SPOTLIGHT_MAX_DIST2_);
    } else {
        local = false;
    }
    bool _e60 = local;
    if (!(_e60)) {
        float3 _e62 = d;
        const float _e64 = spotlight_max3_(abs(_e62));
        if (!((_e64 > 0.0))) {
            SpotlightOffset _e68 = result;
            const SpotlightOffset spotlightoffset_1 = _e68;
            return spotlightoffset_1;
        }
        const float _e69 = spotlight_exponent(_e64);
        float half_ = floor((0.5 * _e69));
        float3 _e73 = d;
        const float _e75 = spotlight_pow2i(-(half_));
        const float _e78 = spotlight_pow2i((half_ - _e69));
        d = ((_e73 * _e75) * _e78);
        float _e80 = shift;
        shift = (_e80 + _e69);
    }
    float3 _e83 = d;
    result.d = _e83;
    float _e85 = shift;
    result.shift = _e85;
    result.valid = true;
    SpotlightOffset _e88 = result;
    const SpotlightOffset spotlightoffset_2 = _e88;
    return spotlightoffset_2;
}

float spotlight_perpendicular2_(float3 a, float3 d_1)
{
    float cx = ((d_1.y * a.z) - (d_1.z * a.y));
    float cy = ((d_1.z * a.x) - (d_1.x * a.z));
    float cz = ((d_1.x * a.y) - (d_1.y * a.x));
    return (((cx * cx) + (cy * cy)) + (cz * cz));
}

float spotlight_powi(float x_1, uint n_1)
{
    float base = (float)0;
    float acc = 1.0;
    uint e = (uint)0;

    base = x_1;
    e = n_1;
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        uint _e6 = e;
        if (((_e6 & 1u) == 1u)) {
            float _e11 = acc;
            float _e12 = base;
            acc = (_e11 * _e12);
        }
        uint _e14 = e;
        e = (_e14 >> 1u);
        uint _e17 = e;
        if ((_e17 == 0u)) {
            break;
        }
        float _e20 = base;
        float _e21 = base;
        base = (_e20 * _e21);
    }
    float _e23 = acc;
    return _e23;
}

float spotlight_significand(float x_2)
{
    return asfloat(((asuint(x_2) & 8388607u) | 1065353216u));
}

float spotlight_poly_log2_atanh_fast(float z)
{
    return (2.885326 + (z * 0.97912806));
}

float spotlight_poly_log2_atanh_precise(float z_1)
{
    return (2.88539 + (z_1 * (0.96179885 + (z_1 * (0.5767144 + (z_1 * 0.43173587))))));
}

float2 spotlight_log2_parts(float y, bool fast)
{
    float m = (float)0;
    float e_1 = (float)0;
    float g = (float)0;

    const float _e2 = spotlight_significand(y);
    m = _e2;
    const float _e4 = spotlight_exponent(y);
    e_1 = _e4;
    float _e6 = m;
    if ((_e6 >= SPOTLIGHT_SQRT_2_)) {
        float _e9 = m;
        m = (_e9 * 0.5);
        float _e12 = e_1;
        e_1 = (_e12 + 1.0);
    }
    float _e15 = m;
    float _e18 = m;
    float s = ((_e15 - 1.0) / (_e18 + 1.0));
    if (fast) {
        const float _e24 = spotlight_poly_log2_atanh_fast((s * s));
        g = _e24;
    } else {
        const float _e26 = spotlight_poly_log2_atanh_precise((s * s));
        g = _e26;
    }
    float _e27 = e_1;
    float _e28 = g;
    return float2(_e27, (s * _e28));
}

float spotlight_poly_exp2_fast(float r)
{
    return (1.0 + (r * (0.6931136 + (r * (0.2402071 + (r * (0.055976883 + (r * 0.009782912))))))));
}

float spotlight_poly_exp2_precise(float r_1)
{
    return (1.0 + (r_1 * (0.6931472 + (r_1 * (0.2402265 + (r_1 * (0.055504005 + (r_1 * (0.009618057 + (r_1 * (0.0013341951 + (r_1 * (0.00015461368 + (r_1 * 1.3359827e-5))))))))))))));
}

float spotlight_exp2_reduced(float r_2, bool fast_1)
{
    if (fast_1) {
        const float _e2 = spotlight_poly_exp2_fast(r_2);
        return _e2;
    }
    const float _e3 = spotlight_poly_exp2_precise(r_2);
    return _e3;
}

float spotlight_exp2_nonpositive(float z_2, bool fast_2)
{
    if (!((z_2 >= SPOTLIGHT_FLUSH))) {
        return 0.0;
    }
    float n_2 = round(z_2);
    const float _e8 = spotlight_exp2_reduced((z_2 - n_2), fast_2);
    const float _e9 = spotlight_pow2i(n_2);
    return (_e8 * _e9);
}

float spotlight_pow_one_minus(float v_1, float t, bool fast_3)
{
    float y_2 = max((1.0 - v_1), SPOTLIGHT_FLUSH_VALUE);
    float lost = ((1.0 - y_2) - v_1);
    float correction = (lost * (2.0 - y_2));
    const float2 _e13 = spotlight_log2_parts(y_2, fast_3);
    float log2_y = ((correction * SPOTLIGHT_LOG2_E) + (_e13.x + _e13.y));
    const float _e21 = spotlight_exp2_nonpositive((t * log2_y), fast_3);
    return _e21;
}

float spotlight_poly_log2_direct_fast(float v_2)
{
    return (1.4426857 + (v_2 * (0.7226394 + (v_2 * (0.45253175 + (v_2 * (0.5819295 + (v_2 * (-0.44881356 + (v_2 * 1.221068))))))))));
}

float spotlight_poly_log2_direct_precise(float v_3)
{
    return (1.442695 + (v_3 * (0.7213495 + (v_3 * (0.48077148 + (v_3 * (0.36379266 + (v_3 * (0.25000796 + (v_3 * (0.5097877 + (v_3 * (-0.9139248 + (v_3 * (2.9528375 + (v_3 * (-3.682665 + (v_3 * 2.5617058))))))))))))))))));
}

float spotlight_pow_one_minus_near(float v_4, float t_1, bool fast_4)
{
    float q = (float)0;

    float w = min(v_4, 0.5);
    if (fast_4) {
        const float _e6 = spotlight_poly_log2_direct_fast(w);
        q = _e6;
    } else {
        const float _e7 = spotlight_poly_log2_direct_precise(w);
        q = _e7;
    }
    float _e10 = q;
    const float _e12 = spotlight_exp2_nonpositive(((-(t_1) * w) * _e10), fast_4);
    return _e12;
}

float spotlight_shade(SpotlightProfile p, float u)
{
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
        const float _e37 = spotlight_powi((1.0 - min(u, p.int_u_max)), p.int_power);
        power = ((u <= p.int_u_max) ? _e37 : 0.0);
    } else {
        if ((p.power == 2u)) {
            const float _e51 = spotlight_pow_one_minus(min(u, 1.0), p.tightness, (p.fast != 0u));
            power = _e51;
        } else {
            if ((p.power == 3u)) {
                const float _e59 = spotlight_pow_one_minus_near(u, p.tightness, (p.fast != 0u));
                power = _e59;
            }
        }
    }
    float _e60 = power;
    float _e61 = band;
    return (_e60 * _e61);
}

float spotlight_exp2_split(float hi, float lo, bool fast_5)
{
    float z_3 = clamp((hi + lo), SPOTLIGHT_FLUSH, 64.0);
    float n_3 = round(z_3);
    float r_3 = clamp(((hi - n_3) + lo), (SPOTLIGHT_FLUSH - n_3), (64.0 - n_3));
    const float _e15 = spotlight_exp2_reduced(r_3, fast_5);
    const float _e16 = spotlight_pow2i(n_3);
    return (_e15 * _e16);
}

float spotlight_fade_power(SpotlightFade f, float y_1, float extra)
{
    const float2 _e6 = spotlight_log2_parts(y_1, (f.fast != 0u));
    float e_2 = (_e6.x + extra);
    float lo_1 = ((f.power_lo * e_2) + (f.power * _e6.y));
    const float _e20 = spotlight_exp2_split((f.power_hi * e_2), lo_1, (f.fast != 0u));
    return _e20;
}

float spotlight_apply_fade(SpotlightFade f_1, float value, float dist, float shift_1)
{
    if ((f_1.kind == 1u)) {
        float y_3 = max((dist / f_1.d0_significand), SPOTLIGHT_MIN_NORMAL);
        const float _e13 = spotlight_fade_power(f_1, y_3, (shift_1 + f_1.exponent_offset));
        return ((value + value) / (1.0 + _e13));
    } else {
        if ((f_1.kind == 2u)) {
            const float _e23 = spotlight_fade_power(f_1, max(dist, SPOTLIGHT_MIN_NORMAL), shift_1);
            return (value * _e23);
        }
    }
    return value;
}

float spot_intensity(SpotLight light, float3 point_1)
{
    const SpotlightOffset _e3 = spotlight_offset(light.location, point_1);
    if (!(_e3.valid)) {
        return 0.0;
    }
    float3 d_2 = _e3.d;
    float3 a_1 = light.axis;
    float k = (((d_2.x * a_1.x) + (d_2.y * a_1.y)) + (d_2.z * a_1.z));
    float dist2_1 = (((d_2.x * d_2.x) + (d_2.y * d_2.y)) + (d_2.z * d_2.z));
    if (!((k > 0.0))) {
        return 0.0;
    }
    const float _e35 = spotlight_perpendicular2_(a_1, d_2);
    if (!((_e35 < (light.lit_sin2_ * dist2_1)))) {
        return 0.0;
    }
    float dist_1 = sqrt(dist2_1);
    float u_2 = (_e35 / (dist_1 * (dist_1 + k)));
    const float _e46 = spotlight_shade(light.profile, u_2);
    const float _e49 = spotlight_apply_fade(light.fade, _e46, dist_1, _e3.shift);
    return _e49;
}

float cylinder_intensity(CylinderLight light_1, float3 point_2)
{
    float u_1 = (float)0;
    bool local_1 = (bool)0;

    const SpotlightOffset _e3 = spotlight_offset(light_1.location, point_2);
    if (!(_e3.valid)) {
        return 0.0;
    }
    float3 d_3 = _e3.d;
    float3 a_2 = light_1.axis;
    float k_1 = (((d_3.x * a_2.x) + (d_3.y * a_2.y)) + (d_3.z * a_2.z));
    if (!((k_1 > 0.0))) {
        return 0.0;
    }
    const float _e24 = spotlight_perpendicular2_(a_2, d_3);
    float rho = sqrt(_e24);
    if ((_e3.shift == 0.0)) {
        local_1 = (light_1.inv_falloff > 0.0);
    } else {
        local_1 = false;
    }
    bool _e36 = local_1;
    if (_e36) {
        u_1 = (rho * light_1.inv_falloff);
    } else {
        float e_3 = (_e3.shift - light_1.falloff_exponent);
        float half_1 = floor((0.5 * e_3));
        const float _e50 = spotlight_pow2i(clamp(half_1, -126.0, 127.0));
        const float _e56 = spotlight_pow2i(clamp((e_3 - half_1), -126.0, 127.0));
        u_1 = (((rho / light_1.falloff_significand) * _e50) * _e56);
    }
    float _e58 = u_1;
    if (!((_e58 < 1.0))) {
        return 0.0;
    }
    float _e64 = u_1;
    const float _e65 = spotlight_shade(light_1.profile, _e64);
    const float _e68 = spotlight_apply_fade(light_1.fade, _e65, k_1, _e3.shift);
    return _e68;
}

float point_intensity(PointLight light_2, float3 point_3)
{
    const SpotlightOffset _e3 = spotlight_offset(light_2.location, point_3);
    if (!(_e3.valid)) {
        return 0.0;
    }
    float3 d_4 = _e3.d;
    float dist_2 = sqrt((((d_4.x * d_4.x) + (d_4.y * d_4.y)) + (d_4.z * d_4.z)));
    const float _e23 = spotlight_apply_fade(light_2.fade, 1.0, dist_2, _e3.shift);
    return _e23;
}
