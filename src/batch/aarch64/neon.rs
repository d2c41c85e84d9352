//! NEON, the aarch64 baseline: 4 `f32` or 2 `f64` lanes, with FMA.
//!
//! `exponent`, `mantissa` and `pow2i` work on the bits, as on SSE2, and
//! NEON has the 64-bit integer conversions that SSE2 lacks. There is no
//! move-mask instruction: `bitmask` weighs each lane and adds.

use core::arch::aarch64::*;

use crate::batch::lanes::powi_chain;
use crate::batch::simd::{simd_entry_points, simd_lanes};

simd_lanes! {
    F32x4(float32x4_t): f32, 4 lanes, mask uint32x4_t;
    splat vdupq_n_f32, load vld1q_f32, store vst1q_f32,
    add vaddq_f32, sub vsubq_f32, mul vmulq_f32, div vdivq_f32,
    sqrt vsqrtq_f32, min vminnmq_f32, max vmaxnmq_f32;
    mul_add |a, b, c| vfmaq_f32(c, a, b);
    lt |a, b| vcltq_f32(a, b);
    le |a, b| vcleq_f32(a, b);
    and |a, b| vandq_u32(a, b);
    select |m, a, b| vbslq_f32(m, a, b);
    bitmask |m| {
        // Comparison lanes are all ones or all zeros: keep each lane's
        // weight where set, and add.
        const WEIGHTS: [u32; 4] = [1, 2, 4, 8];
        u64::from(vaddvq_u32(vandq_u32(m, vld1q_u32(WEIGHTS.as_ptr()))))
    };
    exponent |x| {
        let field = vreinterpretq_s32_u32(vshrq_n_u32::<23>(vreinterpretq_u32_f32(x)));
        vcvtq_f32_s32(vsubq_s32(field, vdupq_n_s32(127)))
    };
    mantissa |x| {
        let fraction = vandq_u32(vreinterpretq_u32_f32(x), vdupq_n_u32(0x007f_ffff));
        vreinterpretq_f32_u32(vorrq_u32(fraction, vreinterpretq_u32_f32(vdupq_n_f32(1.0))))
    };
    pow2i |n| {
        let biased = vaddq_s32(vcvtq_s32_f32(n), vdupq_n_s32(127));
        vreinterpretq_f32_s32(vshlq_n_s32::<23>(biased))
    };
    pow_one_minus_int |u, n| {
        // (1 − u)^n in two halves of f64 lanes, then back to f32.
        let chain = |half: float64x2_t| powi_chain(F64x2(vdupq_n_f64(1.0)) - F64x2(half), n).0;
        let lo = vcvt_f32_f64(chain(vcvt_f64_f32(vget_low_f32(u))));
        vcvt_high_f32_f64(lo, chain(vcvt_high_f64_f32(u)))
    };
}

simd_lanes! {
    F64x2(float64x2_t): f64, 2 lanes, mask uint64x2_t;
    splat vdupq_n_f64, load vld1q_f64, store vst1q_f64,
    add vaddq_f64, sub vsubq_f64, mul vmulq_f64, div vdivq_f64,
    sqrt vsqrtq_f64, min vminnmq_f64, max vmaxnmq_f64;
    mul_add |a, b, c| vfmaq_f64(c, a, b);
    lt |a, b| vcltq_f64(a, b);
    le |a, b| vcleq_f64(a, b);
    and |a, b| vandq_u64(a, b);
    select |m, a, b| vbslq_f64(m, a, b);
    bitmask |m| {
        const WEIGHTS: [u64; 2] = [1, 2];
        vaddvq_u64(vandq_u64(m, vld1q_u64(WEIGHTS.as_ptr())))
    };
    exponent |x| {
        let field = vreinterpretq_s64_u64(vshrq_n_u64::<52>(vreinterpretq_u64_f64(x)));
        vcvtq_f64_s64(vsubq_s64(field, vdupq_n_s64(1023)))
    };
    mantissa |x| {
        let fraction = vandq_u64(vreinterpretq_u64_f64(x), vdupq_n_u64(0x000f_ffff_ffff_ffff));
        vreinterpretq_f64_u64(vorrq_u64(fraction, vreinterpretq_u64_f64(vdupq_n_f64(1.0))))
    };
    pow2i |n| {
        let biased = vaddq_s64(vcvtq_s64_f64(n), vdupq_n_s64(1023));
        vreinterpretq_f64_s64(vshlq_n_s64::<52>(biased))
    };
}

simd_entry_points!("neon", true, F32x4, F64x2);
