//! The portable path: `f32` and `f64` as one-lane vectors.
//!
//! This is what runs on CPUs without a dedicated kernel, what
//! [`Kernel::Portable`](crate::Kernel::Portable) forces, and what the scalar
//! `intensity` uses. No `unsafe`, no `core::arch`.
#![forbid(unsafe_code)]

use super::lanes::Lanes;

macro_rules! scalar_lanes {
    ($t:ty, $bits:ty) => {
        impl Lanes for $t {
            type Real = $t;
            type Mask = bool;
            const WIDTH: usize = 1;

            #[inline(always)]
            fn splat(x: $t) -> Self {
                x
            }
            #[inline(always)]
            fn load(src: &[$t]) -> Self {
                src[0]
            }
            #[inline(always)]
            fn store(self, dst: &mut [$t]) {
                dst[0] = self;
            }
            #[inline(always)]
            fn mul_add(self, b: Self, c: Self) -> Self {
                // Unfused: baseline x86-64 has no FMA instruction, and a
                // software fma would cost more than the rounding it saves.
                self * b + c
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                libm::Libm::<$t>::sqrt(self)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                if self < other {
                    self
                } else {
                    other
                }
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                if self > other {
                    self
                } else {
                    other
                }
            }
            #[inline(always)]
            fn lt(self, other: Self) -> bool {
                self < other
            }
            #[inline(always)]
            fn le(self, other: Self) -> bool {
                self <= other
            }
            #[inline(always)]
            fn and(a: bool, b: bool) -> bool {
                a & b
            }
            #[inline(always)]
            fn select(mask: bool, a: Self, b: Self) -> Self {
                if mask {
                    a
                } else {
                    b
                }
            }
            #[inline(always)]
            fn bitmask(mask: bool) -> u64 {
                u64::from(mask)
            }
            #[inline(always)]
            fn exponent(self) -> Self {
                const M: u32 = <$t as crate::real::KernelReal>::MANTISSA_BITS;
                const B: i32 = <$t as crate::real::KernelReal>::EXPONENT_BIAS;
                let field = (self.to_bits() >> M) as i32;
                (field - B) as $t
            }
            #[inline(always)]
            fn mantissa(self) -> Self {
                const M: u32 = <$t as crate::real::KernelReal>::MANTISSA_BITS;
                let one = (1.0 as $t).to_bits();
                let fraction = self.to_bits() & ((1 << M) - 1);
                <$t>::from_bits(fraction | one)
            }
            #[inline(always)]
            fn pow2i(self) -> Self {
                const M: u32 = <$t as crate::real::KernelReal>::MANTISSA_BITS;
                const B: i32 = <$t as crate::real::KernelReal>::EXPONENT_BIAS;
                let biased = (self as i32 + B) as $bits;
                <$t>::from_bits(biased << M)
            }
            #[inline(always)]
            fn pow_one_minus_int(self, n: u32) -> Self {
                // The chain runs in f64 (a no-op widening for f64 itself).
                super::lanes::powi_chain(1.0 - f64::from(self), n) as $t
            }
        }
    };
}

scalar_lanes!(f32, u32);
scalar_lanes!(f64, u64);
