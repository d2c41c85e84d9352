//! The batch engine: how many points are evaluated at once, and with which
//! instructions.
//!
//! Kernels are written once (`kernel.rs`) against a small vector trait
//! (`lanes.rs`), and instantiated per instruction set inside a function
//! compiled for that instruction set (`#[target_feature]`). Which one runs is
//! decided once per process by CPU detection ([`Kernel::best`]) and stored in
//! each light when it is built; a light can be pinned to any supported
//! kernel, including [`Kernel::Portable`].

pub(crate) mod kernel;
pub(crate) mod lanes;
mod portable;
#[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
mod simd;

#[cfg(target_arch = "aarch64")]
mod aarch64;
#[cfg(target_arch = "x86_64")]
mod x86;

use crate::real::KernelReal;
use lanes::Lanes;

/// An instruction set a batch kernel is compiled for.
///
/// [`Kernel::best`] picks the fastest one this CPU supports; the builder's
/// `kernel` method pins a light to another one (for testing, or to compare
/// speeds).
///
/// ```
/// use spotlight::Kernel;
/// let best = Kernel::best();
/// assert!(best.is_supported());
/// assert!(Kernel::Portable.is_supported());
/// assert!(Kernel::supported().any(|k| k == best));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Kernel {
    /// Plain Rust, one point at a time; runs everywhere.
    Portable,
    /// x86-64 SSE2: 4 `f32` or 2 `f64` lanes.
    Sse2,
    /// x86-64 AVX2 with FMA: 8 `f32` or 4 `f64` lanes.
    Avx2,
    /// x86-64 AVX-512F: 16 `f32` or 8 `f64` lanes.
    Avx512,
    /// aarch64 NEON: 4 `f32` or 2 `f64` lanes.
    Neon,
}

impl Kernel {
    /// Every kernel, fastest last.
    pub const ALL: [Kernel; 5] = [
        Kernel::Portable,
        Kernel::Sse2,
        Kernel::Neon,
        Kernel::Avx2,
        Kernel::Avx512,
    ];

    /// Whether this kernel is compiled into this binary and this CPU can
    /// run it.
    pub fn is_supported(self) -> bool {
        match self {
            Kernel::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Kernel::Sse2 => true, // part of the x86-64 baseline
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => x86::has_avx2_fma(),
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx512 => x86::has_avx512(),
            #[cfg(target_arch = "aarch64")]
            Kernel::Neon => true, // part of the aarch64 baseline
            #[allow(unreachable_patterns)]
            _ => false,
        }
    }

    /// The kernels this CPU can run, slowest first.
    pub fn supported() -> impl Iterator<Item = Kernel> {
        Kernel::ALL.into_iter().filter(|k| k.is_supported())
    }

    /// The fastest kernel this CPU supports. Detection runs once per
    /// process (with the `std` feature; without it, only what the compile
    /// target guarantees counts).
    pub fn best() -> Kernel {
        Kernel::supported().last().unwrap_or(Kernel::Portable)
    }
}

/// Work that can run with any lane type of element `F`.
pub(crate) trait LaneJob<F: KernelReal> {
    fn run<V: Lanes<Real = F>>(self);
}

/// Runs `job` with the lanes of `kernel`. The kernel must be supported (the
/// lights check that when they are built).
pub(crate) trait BatchReal: KernelReal + Lanes<Real = Self> {
    fn run_on<J: LaneJob<Self>>(kernel: Kernel, job: J);
}

macro_rules! batch_real {
    ($t:ty, $run:ident) => {
        impl BatchReal for $t {
            #[inline]
            fn run_on<J: LaneJob<$t>>(kernel: Kernel, job: J) {
                debug_assert!(kernel.is_supported());
                match kernel {
                    #[cfg(target_arch = "x86_64")]
                    Kernel::Avx512 if x86::has_avx512() => x86::avx512::$run(job),
                    #[cfg(target_arch = "x86_64")]
                    Kernel::Avx2 if x86::has_avx2_fma() => x86::avx2::$run(job),
                    #[cfg(target_arch = "x86_64")]
                    Kernel::Sse2 => x86::sse2::$run(job),
                    #[cfg(target_arch = "aarch64")]
                    Kernel::Neon => aarch64::neon::$run(job),
                    _ => job.run::<$t>(),
                }
            }
        }
    };
}

batch_real!(f32, run_f32);
batch_real!(f64, run_f64);
