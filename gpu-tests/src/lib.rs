//! The tests and examples of `spotlight` that need the GPU stack: naga
//! (validation, translations, SPIR-V counts), wgpu and pollster (the WGSL
//! run on a Vulkan device, Mesa's lavapipe in CI). They live in this
//! workspace member, not in the main crate's dev-dependencies, so that the
//! main crate's own tests and examples never build that stack.
//!
//! ```text
//! cargo test -p spotlight-gpu-tests                       # skips without a Vulkan adapter
//! SPOTLIGHT_REQUIRE_GPU=1 cargo test -p spotlight-gpu-tests  # fails instead (as .ci/run)
//! cargo run -p spotlight-gpu-tests --release --example gpu_floor
//! ```
//!
//! The library itself is empty. The CPU side's samples and references stay
//! in the main crate (`tests/common/`, `examples/common/floor.rs`); the
//! targets here include them by path, so there is one copy of each.

/// The example of `spotlight::shader`'s module docs (`src/shader/wgpu.md`,
/// which the main crate shows but cannot compile without wgpu), as a
/// doctest.
#[cfg(doctest)]
#[doc = include_str!("../../src/shader/wgpu.md")]
struct ShaderModuleDocDoctests;

/// The code blocks of `docs/gpu.md` (the README's GPU guide: a wgpu
/// dispatch of the WGSL module), as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../docs/gpu.md")]
struct GpuDocDoctests;
