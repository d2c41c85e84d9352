//! AVX-512F: 16 `f32` or 8 `f64` lanes, comparisons in mask registers, and
//! the exponent and significand instructions (`vgetexp`, `vgetmant`,
//! `vscalef`) for `log2` and `exp2`.

use core::arch::x86_64::*;

use crate::batch::lanes::powi_chain;
use crate::batch::simd::{simd_entry_points, simd_lanes};

simd_lanes! {
    F32x16(__m512): f32, 16 lanes, mask __mmask16;
    splat _mm512_set1_ps, load _mm512_loadu_ps, store _mm512_storeu_ps,
    add _mm512_add_ps, sub _mm512_sub_ps, mul _mm512_mul_ps, div _mm512_div_ps,
    sqrt _mm512_sqrt_ps, min _mm512_min_ps, max _mm512_max_ps;
    mul_add |a, b, c| _mm512_fmadd_ps(a, b, c);
    lt |a, b| _mm512_cmp_ps_mask::<_CMP_LT_OQ>(a, b);
    le |a, b| _mm512_cmp_ps_mask::<_CMP_LE_OQ>(a, b);
    and |a, b| a & b;
    select |m, a, b| _mm512_mask_blend_ps(m, b, a);
    bitmask |m| u64::from(m);
    exponent |x| _mm512_getexp_ps(x);
    mantissa |x| _mm512_getmant_ps::<_MM_MANT_NORM_1_2, _MM_MANT_SIGN_SRC>(x);
    pow2i |n| _mm512_scalef_ps(_mm512_set1_ps(1.0), n);
    pow_one_minus_int |u, n| {
        // (1 − u)^n in two halves of f64 lanes, then back to f32.
        let chain = |half: __m256| {
            let one_minus = F64x8::splat(1.0) - F64x8(_mm512_cvtps_pd(half));
            _mm512_cvtpd_ps(powi_chain(one_minus, n).0)
        };
        let lo = chain(_mm512_castps512_ps256(u));
        let hi = chain(_mm256_castpd_ps(_mm512_extractf64x4_pd::<1>(_mm512_castps_pd(u))));
        let joined = _mm512_insertf64x4::<1>(_mm512_castpd256_pd512(_mm256_castps_pd(lo)), _mm256_castps_pd(hi));
        _mm512_castpd_ps(joined)
    };
}

simd_lanes! {
    F64x8(__m512d): f64, 8 lanes, mask __mmask8;
    splat _mm512_set1_pd, load _mm512_loadu_pd, store _mm512_storeu_pd,
    add _mm512_add_pd, sub _mm512_sub_pd, mul _mm512_mul_pd, div _mm512_div_pd,
    sqrt _mm512_sqrt_pd, min _mm512_min_pd, max _mm512_max_pd;
    mul_add |a, b, c| _mm512_fmadd_pd(a, b, c);
    lt |a, b| _mm512_cmp_pd_mask::<_CMP_LT_OQ>(a, b);
    le |a, b| _mm512_cmp_pd_mask::<_CMP_LE_OQ>(a, b);
    and |a, b| a & b;
    select |m, a, b| _mm512_mask_blend_pd(m, b, a);
    bitmask |m| u64::from(m);
    exponent |x| _mm512_getexp_pd(x);
    mantissa |x| _mm512_getmant_pd::<_MM_MANT_NORM_1_2, _MM_MANT_SIGN_SRC>(x);
    pow2i |n| _mm512_scalef_pd(_mm512_set1_pd(1.0), n);
}

simd_entry_points!("avx512f", super::has_avx512(), F32x16, F64x8);
