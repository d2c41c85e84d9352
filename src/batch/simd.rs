//! The two macros every instruction set's file is made of.
//!
//! [`simd_lanes!`] wraps one register type in the [`Lanes`] trait from one
//! intrinsic (or short expression) per operation; [`simd_entry_points!`]
//! makes the functions compiled with the instruction set enabled. Written
//! once here so that the per-instruction-set files hold nothing but the
//! choice of intrinsics.
//!
//! [`Lanes`]: crate::batch::lanes::Lanes

/// Implements [`Lanes`](crate::batch::lanes::Lanes) and the arithmetic
/// operators for a register wrapper, from one intrinsic (or short
/// expression) per operation.
///
/// Every value of the wrapper types exists only inside the module's
/// `#[target_feature]` entry points, which are called only after the CPU
/// was found to support their instruction set: the wrapper types are
/// private to their module, and nothing else there creates them. That is
/// what makes each intrinsic call below sound.
macro_rules! simd_lanes {
    (
        $T:ident($reg:ty): $R:ty, $W:literal lanes, mask $M:ty;
        splat $set1:ident, load $loadu:ident, store $storeu:ident,
        add $add:ident, sub $sub:ident, mul $mul:ident, div $div:ident,
        sqrt $sqrt:ident, min $min:ident, max $max:ident;
        mul_add |$fa:ident, $fb:ident, $fc:ident| $fma:expr;
        lt |$lta:ident, $ltb:ident| $lt:expr;
        le |$lea:ident, $leb:ident| $le:expr;
        and |$anda:ident, $andb:ident| $and:expr;
        select |$sm:ident, $sa:ident, $sb:ident| $select:expr;
        bitmask |$bm:ident| $bitmask:expr;
        exponent |$ex:ident| $exponent:expr;
        mantissa |$mx:ident| $mantissa:expr;
        pow2i |$px:ident| $pow2i:expr;
        $(pow_one_minus_int |$pu:ident, $pn:ident| $pow:expr;)?
    ) => {
        #[derive(Clone, Copy)]
        struct $T($reg);

        impl core::ops::Add for $T {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $add(self.0, o.0) })
            }
        }
        impl core::ops::Sub for $T {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $sub(self.0, o.0) })
            }
        }
        impl core::ops::Mul for $T {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $mul(self.0, o.0) })
            }
        }
        impl core::ops::Div for $T {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $div(self.0, o.0) })
            }
        }

        impl crate::batch::lanes::Lanes for $T {
            type Real = $R;
            type Mask = $M;
            const WIDTH: usize = $W;

            #[inline(always)]
            fn splat(x: $R) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $set1(x) })
            }
            #[inline(always)]
            fn load(src: &[$R]) -> Self {
                assert!(src.len() >= $W);
                // SAFETY: `src` holds at least $W elements (checked above), and the load is
                // unaligned; the instruction set runs here (see `simd_lanes!`).
                $T(unsafe { $loadu(src.as_ptr().cast()) })
            }
            #[inline(always)]
            fn store(self, dst: &mut [$R]) {
                assert!(dst.len() >= $W);
                // SAFETY: `dst` holds at least $W elements (checked above), and the store is
                // unaligned; the instruction set runs here (see `simd_lanes!`).
                unsafe { $storeu(dst.as_mut_ptr().cast(), self.0) }
            }
            #[inline(always)]
            fn mul_add(self, b: Self, c: Self) -> Self {
                let ($fa, $fb, $fc) = (self.0, b.0, c.0);
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $fma })
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $sqrt(self.0) })
            }
            #[inline(always)]
            fn min(self, o: Self) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $min(self.0, o.0) })
            }
            #[inline(always)]
            fn max(self, o: Self) -> Self {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $max(self.0, o.0) })
            }
            #[inline(always)]
            fn lt(self, o: Self) -> $M {
                let ($lta, $ltb) = (self.0, o.0);
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                unsafe { $lt }
            }
            #[inline(always)]
            fn le(self, o: Self) -> $M {
                let ($lea, $leb) = (self.0, o.0);
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                unsafe { $le }
            }
            #[inline(always)]
            #[allow(unused_unsafe)] // some masks are plain integers (AVX-512)
            fn and($anda: $M, $andb: $M) -> $M {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                unsafe { $and }
            }
            #[inline(always)]
            fn select($sm: $M, a: Self, b: Self) -> Self {
                let ($sa, $sb) = (a.0, b.0);
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $select })
            }
            #[inline(always)]
            #[allow(unused_unsafe)] // some masks are plain integers (AVX-512)
            fn bitmask($bm: $M) -> u64 {
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                unsafe { $bitmask }
            }
            #[inline(always)]
            fn exponent(self) -> Self {
                let $ex = self.0;
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $exponent })
            }
            #[inline(always)]
            fn mantissa(self) -> Self {
                let $mx = self.0;
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $mantissa })
            }
            #[inline(always)]
            fn pow2i(self) -> Self {
                let $px = self.0;
                // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                $T(unsafe { $pow2i })
            }
            $(
                #[inline(always)]
                fn pow_one_minus_int(self, $pn: u32) -> Self {
                    let $pu = self.0;
                    // SAFETY: see `simd_lanes!`: this type only exists where its instruction set runs.
                    $T(unsafe { $pow })
                }
            )?
        }
    };
}
pub(crate) use simd_lanes;

/// The entry points of one instruction set: `run_f32` and `run_f64` run a
/// job with that set's lanes if the CPU has it (checked by `$has`), and
/// with the portable lanes otherwise.
macro_rules! simd_entry_points {
    ($features:literal, $has:expr, $F32:ident, $F64:ident) => {
        #[target_feature(enable = $features)]
        fn run_f32_here<J: crate::batch::LaneJob<f32>>(job: J) {
            job.run::<$F32>()
        }

        #[target_feature(enable = $features)]
        fn run_f64_here<J: crate::batch::LaneJob<f64>>(job: J) {
            job.run::<$F64>()
        }

        /// Runs `job` with this instruction set's `f32` lanes.
        #[inline]
        pub(crate) fn run_f32<J: crate::batch::LaneJob<f32>>(job: J) {
            if $has {
                // SAFETY: the CPU supports the instruction set, checked just above.
                unsafe { run_f32_here(job) }
            } else {
                job.run::<f32>()
            }
        }

        /// Runs `job` with this instruction set's `f64` lanes.
        #[inline]
        pub(crate) fn run_f64<J: crate::batch::LaneJob<f64>>(job: J) {
            if $has {
                // SAFETY: the CPU supports the instruction set, checked just above.
                unsafe { run_f64_here(job) }
            } else {
                job.run::<f64>()
            }
        }
    };
}
pub(crate) use simd_entry_points;
