//! x86-64 kernels: SSE2 (baseline), AVX2 with FMA, AVX-512F.
//!
//! Each file wraps one register type per float width in the `Lanes` trait,
//! through `simd_lanes!` (in `batch/simd.rs`), and provides the entry points
//! `run_f32` and `run_f64`: functions compiled with the instruction set
//! enabled, called only after the CPU has been checked for it.
#![allow(unsafe_code)]

pub(crate) mod avx2;
pub(crate) mod avx512;
pub(crate) mod sse2;

/// Whether this CPU has AVX-512F. Detected once per process with `std`
/// (the standard library caches the CPUID answer); without `std`, only a
/// compile target that enables the feature counts.
#[inline]
pub(crate) fn has_avx512() -> bool {
    #[cfg(feature = "std")]
    {
        std::is_x86_feature_detected!("avx512f")
    }
    #[cfg(not(feature = "std"))]
    {
        cfg!(target_feature = "avx512f")
    }
}

/// Whether this CPU has AVX2 and FMA (as every AVX2 CPU sold has).
#[inline]
pub(crate) fn has_avx2_fma() -> bool {
    #[cfg(feature = "std")]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(feature = "std"))]
    {
        cfg!(all(target_feature = "avx2", target_feature = "fma"))
    }
}
