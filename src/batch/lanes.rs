//! `Lanes`: the handful of vector operations the kernels are written in.
//!
//! Each instruction set implements this trait once (`x86/avx512.rs`,
//! `x86/avx2.rs`, `x86/sse2.rs`, `aarch64/neon.rs`), and the scalar types
//! `f32` and `f64` implement it as one-lane vectors for the portable path
//! and for the scalar `intensity`. The kernels in `kernel.rs` and the
//! curves in `curves/` are written once, against this trait.
#![forbid(unsafe_code)]

use core::ops::{Add, Div, Mul, Sub};

use crate::real::KernelReal;

/// A vector of `WIDTH` floats of type `Real`, with its comparison mask.
pub(crate) trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self>
{
    /// The element type.
    type Real: KernelReal;
    /// The result of a comparison, one flag a lane.
    type Mask: Copy;
    /// How many lanes.
    const WIDTH: usize;

    /// Every lane `x`.
    fn splat(x: Self::Real) -> Self;
    /// The first `WIDTH` elements of `src`. Panics if `src` is shorter.
    fn load(src: &[Self::Real]) -> Self;
    /// Writes the lanes to the first `WIDTH` elements of `dst`. Panics if
    /// `dst` is shorter.
    fn store(self, dst: &mut [Self::Real]);

    /// `self · b + c`, fused where the instruction set has FMA.
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// Square root (correctly rounded).
    fn sqrt(self) -> Self;
    /// Lane-wise minimum; returns `other` where `self` is NaN.
    fn min(self, other: Self) -> Self;
    /// Lane-wise maximum; returns `other` where `self` is NaN.
    fn max(self, other: Self) -> Self;

    /// `self < other` (false for NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// `self <= other` (false for NaN).
    fn le(self, other: Self) -> Self::Mask;
    /// Both masks.
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// `a` where `mask`, else `b`.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// The mask as bits, lane `i` in bit `i`.
    fn bitmask(mask: Self::Mask) -> u64;

    /// For positive normal lanes: the unbiased exponent `floor(log2 x)`, as
    /// a float.
    fn exponent(self) -> Self;
    /// For positive normal lanes: the significand, in `[1, 2)`.
    fn mantissa(self) -> Self;
    /// `2^n` for lanes holding an integer `n` in the normal exponent range.
    fn pow2i(self) -> Self;

    /// `(1 − self)^n` for `n >= 1`, accurate to a few units in the last
    /// place of `Real` even for large `n`. The default is a
    /// square-and-multiply chain in `Real`'s own precision, exact enough for
    /// `f64`; the `f32` vectors override it to run in `f64` lanes, because
    /// rounding `1 − u` to `f32` and chaining there loses about `n/2` ulps.
    #[inline(always)]
    fn pow_one_minus_int(self, n: u32) -> Self {
        powi_chain(Self::splat(<Self::Real as crate::Real>::ONE) - self, n)
    }
}

/// `x^n` by square-and-multiply, `n >= 1`: about `2·log2(n)` multiplies.
#[inline(always)]
pub(crate) fn powi_chain<V: Lanes>(x: V, n: u32) -> V {
    let mut base = x;
    let mut acc = V::splat(<V::Real as crate::Real>::ONE);
    let mut e = n;
    loop {
        if e & 1 == 1 {
            acc = acc * base;
        }
        e >>= 1;
        if e == 0 {
            return acc;
        }
        base = base * base;
    }
}
