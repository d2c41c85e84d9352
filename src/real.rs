//! The two floating-point types the crate is generic over.
//!
//! `Real` is sealed: it exists so that the f32 and f64 twins of every light
//! share one source of truth. It carries the few constants that differ
//! between the two widths (bit layouts, polynomial tables, safe ranges).
#![forbid(unsafe_code)]

use crate::curves::coefficients as coef;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// `f32` or `f64`: the float types `spotlight` evaluates in.
///
/// Sealed; it only exists so that [`smoothstep`](crate::smoothstep) and the
/// lights can be written once for both widths.
pub trait Real:
    sealed::Sealed
    + Copy
    + PartialOrd
    + core::fmt::Debug
    + core::fmt::Display
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Mul<Output = Self>
    + core::ops::Div<Output = Self>
    + core::ops::Neg<Output = Self>
    + Send
    + Sync
    + 'static
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// The largest finite value.
    const MAX: Self;
    /// Rounds an `f64` to this type.
    fn from_f64(x: f64) -> Self;
    /// Widens (or keeps) this value as an `f64`.
    fn to_f64(self) -> f64;
}

impl Real for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const MAX: Self = f32::MAX;
    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
}

impl Real for f64 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const MAX: Self = f64::MAX;
    #[inline(always)]
    fn from_f64(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self
    }
}

/// What the batch kernels need to know about a float type, beyond
/// arithmetic: its bit layout and its polynomial tables.
pub(crate) trait KernelReal: Real {
    /// The unsigned integer with the same bits.
    type Bits: Copy;
    /// Mantissa (fraction) bits.
    const MANTISSA_BITS: u32;
    /// Exponent bias.
    const EXPONENT_BIAS: i32;
    /// `2^MANTISSA_BITS`: adding and subtracting it rounds to an integer
    /// (the classic magic-number rounding, valid for |x| < 2^(MANTISSA_BITS-1)).
    const ROUNDING_MAGIC: f64;
    /// Squared distances outside `[MIN_SAFE_DIST2, MAX_SAFE_DIST2]` go to the
    /// robust path: below, products in the cross product could lose bits to
    /// underflow; above, `|d|·(|d| + k)` could overflow.
    const MIN_SAFE_DIST2: f64;
    /// See [`MIN_SAFE_DIST2`](Self::MIN_SAFE_DIST2).
    const MAX_SAFE_DIST2: f64;
    /// `exp2` polynomial per tier: (precise, fast).
    const EXP2: (&'static [f64], &'static [f64]);
    /// `log2` atanh-form polynomial per tier: (precise, fast).
    const LOG2_ATANH: (&'static [f64], &'static [f64]);
    /// `log2(1 − v)` direct-form polynomial (`v` up to 1/2) per tier:
    /// (precise, fast).
    const LOG2_DIRECT: (&'static [f64], &'static [f64]);
    /// `asin(√y)/√y` polynomial (`y` up to 1/2) per tier: (precise, fast).
    const ASIN: (&'static [f64], &'static [f64]);
}

impl KernelReal for f32 {
    type Bits = u32;
    const MANTISSA_BITS: u32 = 23;
    const EXPONENT_BIAS: i32 = 127;
    const ROUNDING_MAGIC: f64 = 8_388_608.0; // 2^23
                                             // 2^-100 and 2^100: |d| between 2^-50 and 2^50 keeps every product of the
                                             // cross product normal (unit axis components may be as small as 2^-24 and
                                             // still matter) and leaves 2^27 of headroom below f32::MAX.
    const MIN_SAFE_DIST2: f64 = 7.888_609_052_210_118e-31;
    const MAX_SAFE_DIST2: f64 = 1.267_650_600_228_229_4e30;
    const EXP2: (&'static [f64], &'static [f64]) = (&coef::EXP2_F32_PRECISE, &coef::EXP2_F32_FAST);
    const LOG2_ATANH: (&'static [f64], &'static [f64]) =
        (&coef::LOG2_ATANH_F32_PRECISE, &coef::LOG2_ATANH_F32_FAST);
    const LOG2_DIRECT: (&'static [f64], &'static [f64]) =
        (&coef::LOG2_DIRECT_F32_PRECISE, &coef::LOG2_DIRECT_F32_FAST);
    const ASIN: (&'static [f64], &'static [f64]) = (&coef::ASIN_F32_PRECISE, &coef::ASIN_F32_FAST);
}

impl KernelReal for f64 {
    type Bits = u64;
    const MANTISSA_BITS: u32 = 52;
    const EXPONENT_BIAS: i32 = 1023;
    const ROUNDING_MAGIC: f64 = 4_503_599_627_370_496.0; // 2^52
                                                         // 2^-800 and 2^800: the same reasoning as for f32, with f64's range.
    const MIN_SAFE_DIST2: f64 = 1.499_696_813_895_631e-241;
    const MAX_SAFE_DIST2: f64 = 6.668_014_432_879_854e240;
    const EXP2: (&'static [f64], &'static [f64]) = (&coef::EXP2_F64_PRECISE, &coef::EXP2_F64_FAST);
    const LOG2_ATANH: (&'static [f64], &'static [f64]) =
        (&coef::LOG2_ATANH_F64_PRECISE, &coef::LOG2_ATANH_F64_FAST);
    const LOG2_DIRECT: (&'static [f64], &'static [f64]) =
        (&coef::LOG2_DIRECT_F64_PRECISE, &coef::LOG2_DIRECT_F64_FAST);
    const ASIN: (&'static [f64], &'static [f64]) = (&coef::ASIN_F64_PRECISE, &coef::ASIN_F64_FAST);
}
