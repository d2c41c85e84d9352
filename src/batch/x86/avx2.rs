//! AVX2 with FMA: 8 `f32` or 4 `f64` lanes, comparisons as all-ones lanes.
//! `exponent`, `mantissa` and `pow2i` work on the bits (see `sse2.rs` for
//! the tricks, the same at twice the width).

use core::arch::x86_64::*;

use crate::batch::lanes::powi_chain;
use crate::batch::simd::{simd_entry_points, simd_lanes};

simd_lanes! {
    F32x8(__m256): f32, 8 lanes, mask __m256;
    splat _mm256_set1_ps, load _mm256_loadu_ps, store _mm256_storeu_ps,
    add _mm256_add_ps, sub _mm256_sub_ps, mul _mm256_mul_ps, div _mm256_div_ps,
    sqrt _mm256_sqrt_ps, min _mm256_min_ps, max _mm256_max_ps;
    mul_add |a, b, c| _mm256_fmadd_ps(a, b, c);
    lt |a, b| _mm256_cmp_ps::<_CMP_LT_OQ>(a, b);
    le |a, b| _mm256_cmp_ps::<_CMP_LE_OQ>(a, b);
    and |a, b| _mm256_and_ps(a, b);
    select |m, a, b| _mm256_blendv_ps(b, a, m);
    bitmask |m| _mm256_movemask_ps(m) as u32 as u64;
    exponent |x| {
        let field = _mm256_srli_epi32::<23>(_mm256_castps_si256(x));
        _mm256_cvtepi32_ps(_mm256_sub_epi32(field, _mm256_set1_epi32(127)))
    };
    mantissa |x| {
        let fraction = _mm256_and_si256(_mm256_castps_si256(x), _mm256_set1_epi32(0x007f_ffff));
        _mm256_or_ps(_mm256_castsi256_ps(fraction), _mm256_set1_ps(1.0))
    };
    pow2i |n| {
        let biased = _mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127));
        _mm256_castsi256_ps(_mm256_slli_epi32::<23>(biased))
    };
    pow_one_minus_int |u, n| {
        // (1 − u)^n in two halves of f64 lanes, then back to f32.
        let chain = |half: __m128| {
            let one_minus = F64x4::splat(1.0) - F64x4(_mm256_cvtps_pd(half));
            _mm256_cvtpd_ps(powi_chain(one_minus, n).0)
        };
        _mm256_set_m128(chain(_mm256_extractf128_ps::<1>(u)), chain(_mm256_castps256_ps128(u)))
    };
}

simd_lanes! {
    F64x4(__m256d): f64, 4 lanes, mask __m256d;
    splat _mm256_set1_pd, load _mm256_loadu_pd, store _mm256_storeu_pd,
    add _mm256_add_pd, sub _mm256_sub_pd, mul _mm256_mul_pd, div _mm256_div_pd,
    sqrt _mm256_sqrt_pd, min _mm256_min_pd, max _mm256_max_pd;
    mul_add |a, b, c| _mm256_fmadd_pd(a, b, c);
    lt |a, b| _mm256_cmp_pd::<_CMP_LT_OQ>(a, b);
    le |a, b| _mm256_cmp_pd::<_CMP_LE_OQ>(a, b);
    and |a, b| _mm256_and_pd(a, b);
    select |m, a, b| _mm256_blendv_pd(b, a, m);
    bitmask |m| _mm256_movemask_pd(m) as u32 as u64;
    exponent |x| {
        // No 64-bit integer to float conversion before AVX-512: put the
        // exponent field into the low mantissa bits of 2^52 and subtract.
        let field = _mm256_srli_epi64::<52>(_mm256_castpd_si256(x));
        let as_float = _mm256_castsi256_pd(_mm256_or_si256(field, _mm256_set1_epi64x(0x4330_0000_0000_0000)));
        _mm256_sub_pd(as_float, _mm256_set1_pd(4_503_599_627_370_496.0 + 1023.0))
    };
    mantissa |x| {
        let fraction = _mm256_and_si256(_mm256_castpd_si256(x), _mm256_set1_epi64x(0x000f_ffff_ffff_ffff));
        _mm256_or_pd(_mm256_castsi256_pd(fraction), _mm256_set1_pd(1.0))
    };
    pow2i |n| {
        // n + 2^52 + 1023 holds the biased exponent in its low bits.
        let biased = _mm256_add_pd(n, _mm256_set1_pd(4_503_599_627_370_496.0 + 1023.0));
        _mm256_castsi256_pd(_mm256_slli_epi64::<52>(_mm256_castpd_si256(biased)))
    };
}

simd_entry_points!("avx2,fma", super::has_avx2_fma(), F32x8, F64x4);
