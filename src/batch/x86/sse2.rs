//! SSE2, the x86-64 baseline: 4 `f32` or 2 `f64` lanes, no FMA, no blend.
//!
//! `exponent`, `mantissa` and `pow2i` work on the bits: the exponent field
//! shifted down and unbiased, the fraction OR-ed onto the bits of 1.0, and
//! `2^n` as the biased `n` shifted into the exponent field.

use core::arch::x86_64::*;

use crate::batch::lanes::powi_chain;
use crate::batch::simd::{simd_entry_points, simd_lanes};

simd_lanes! {
    F32x4(__m128): f32, 4 lanes, mask __m128;
    splat _mm_set1_ps, load _mm_loadu_ps, store _mm_storeu_ps,
    add _mm_add_ps, sub _mm_sub_ps, mul _mm_mul_ps, div _mm_div_ps,
    sqrt _mm_sqrt_ps, min _mm_min_ps, max _mm_max_ps;
    mul_add |a, b, c| _mm_add_ps(_mm_mul_ps(a, b), c);
    lt |a, b| _mm_cmplt_ps(a, b);
    le |a, b| _mm_cmple_ps(a, b);
    and |a, b| _mm_and_ps(a, b);
    select |m, a, b| _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b));
    bitmask |m| _mm_movemask_ps(m) as u32 as u64;
    exponent |x| {
        let field = _mm_srli_epi32::<23>(_mm_castps_si128(x));
        _mm_cvtepi32_ps(_mm_sub_epi32(field, _mm_set1_epi32(127)))
    };
    mantissa |x| {
        let fraction = _mm_and_si128(_mm_castps_si128(x), _mm_set1_epi32(0x007f_ffff));
        _mm_or_ps(_mm_castsi128_ps(fraction), _mm_set1_ps(1.0))
    };
    pow2i |n| {
        let biased = _mm_add_epi32(_mm_cvtps_epi32(n), _mm_set1_epi32(127));
        _mm_castsi128_ps(_mm_slli_epi32::<23>(biased))
    };
    pow_one_minus_int |u, n| {
        // (1 − u)^n in two halves of f64 lanes, then back to f32.
        let chain = |half: __m128| {
            let one_minus = F64x2::splat(1.0) - F64x2(_mm_cvtps_pd(half));
            _mm_cvtpd_ps(powi_chain(one_minus, n).0)
        };
        _mm_movelh_ps(chain(u), chain(_mm_movehl_ps(u, u)))
    };
}

simd_lanes! {
    F64x2(__m128d): f64, 2 lanes, mask __m128d;
    splat _mm_set1_pd, load _mm_loadu_pd, store _mm_storeu_pd,
    add _mm_add_pd, sub _mm_sub_pd, mul _mm_mul_pd, div _mm_div_pd,
    sqrt _mm_sqrt_pd, min _mm_min_pd, max _mm_max_pd;
    mul_add |a, b, c| _mm_add_pd(_mm_mul_pd(a, b), c);
    lt |a, b| _mm_cmplt_pd(a, b);
    le |a, b| _mm_cmple_pd(a, b);
    and |a, b| _mm_and_pd(a, b);
    select |m, a, b| _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
    bitmask |m| _mm_movemask_pd(m) as u32 as u64;
    exponent |x| {
        // No 64-bit integer to float conversion: put the exponent field
        // into the low mantissa bits of 2^52 and subtract.
        let field = _mm_srli_epi64::<52>(_mm_castpd_si128(x));
        let as_float = _mm_castsi128_pd(_mm_or_si128(field, _mm_set1_epi64x(0x4330_0000_0000_0000)));
        _mm_sub_pd(as_float, _mm_set1_pd(4_503_599_627_370_496.0 + 1023.0))
    };
    mantissa |x| {
        let fraction = _mm_and_si128(_mm_castpd_si128(x), _mm_set1_epi64x(0x000f_ffff_ffff_ffff));
        _mm_or_pd(_mm_castsi128_pd(fraction), _mm_set1_pd(1.0))
    };
    pow2i |n| {
        // n + 2^52 + 1023 holds the biased exponent in its low bits.
        let biased = _mm_add_pd(n, _mm_set1_pd(4_503_599_627_370_496.0 + 1023.0));
        _mm_castsi128_pd(_mm_slli_epi64::<52>(_mm_castpd_si128(biased)))
    };
}

simd_entry_points!("sse2", true, F32x4, F64x2);
