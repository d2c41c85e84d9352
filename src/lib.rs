//! POV-Ray's spotlight, cylinder and point lights, exactly as POV-Ray renders
//! them: attenuation in `f32` and `f64`, one point at a time or thousands at
//! once on SSE2, AVX2, AVX-512 or NEON, picked at run time.
//!
//! ```
//! use spotlight::{glam::Vec3, SpotLight};
//!
//! // light_source { <0, 0, 0>, rgb 1 spotlight point_at <0, 0, 1>
//! //                radius 10 falloff 20 tightness 0 }
//! let light = SpotLight::new(Vec3::ZERO, Vec3::Z, 10.0, 20.0, 0.0)?;
//! let at = |deg: f32| Vec3::new(deg.to_radians().sin(), 0.0, deg.to_radians().cos());
//! assert_eq!(light.intensity(at(5.0)), 1.0); // inside the hot spot
//! assert!((light.intensity(at(15.0)) - 0.62113).abs() < 1e-5); // the smooth band
//! assert_eq!(light.intensity(at(25.0)), 0.0); // outside the cone
//!
//! // Structure-of-arrays batches run the fastest kernel this CPU has.
//! let (xs, ys, zs) = ([0.0, 0.1, 0.5], [0.0; 3], [1.0; 3]);
//! let mut out = [0.0; 3];
//! light.intensity_batch(&xs, &ys, &zs, &mut out)?;
//! assert_eq!(out[0], 1.0);
//! # Ok::<(), spotlight::Error>(())
//! ```
//!
//! # The model
//!
//! For a light at `L` pointing at `P`, with unit axis `a = (P − L)/|P − L|`,
//! a surface point `X` at angle θ from the axis (`cos θ = (X − L)·a / |X − L|`)
//! gets the attenuation (a multiplier of the light's colour)
//!
//! ```text
//! A = 0                                     if cos θ <= 0   (a hard cut at 90°)
//! A = (cos θ)^tightness · S(cos θ)          otherwise
//! S = smoothstep(cos falloff, cos radius, cos θ)   if cos radius > 0, else 1
//! ```
//!
//! where [`smoothstep`] is the cubic `p²(3 − 2p)` in cosine space, 0 below
//! its first edge and 1 from its second edge on. This is what POV-Ray 3.7
//! draws, checked against its renders (the crate's tests compare with
//! committed POV-Ray renders within 16-bit quantization). Consequences worth
//! knowing, all as POV-Ray renders them:
//!
//! - `radius == falloff` gives a hard edge; `radius > falloff` a hard edge
//!   at the *radius*.
//! - `radius >= 90°` removes the band: only `(cos θ)^t` and the 90° cut are
//!   left, whatever the falloff.
//! - Negative angles act like their absolute values.
//! - `radius 0 falloff 90` keeps the band, spanning the whole hemisphere.
//!
//! ## Where POV-Ray's documentation and renderer disagree
//!
//! The renderer wins here. The 3.6 documentation says the radius must not be
//! negative (it renders like its absolute value), that `radius 0 falloff 90`
//! leaves only tightness in control (the band still multiplies; that needs
//! `radius >= 90`), and its tutorial gives tightness 10 as the default (it
//! has been 0 since 3.5).
//!
//! ## Where this crate is stricter than POV-Ray
//!
//! POV-Ray silently renders a light with `point_at == location` as black,
//! and makes NaN of some non-finite inputs. Here such parameters are errors:
//! [`Error`] names the parameter and the value. Evaluation itself never
//! panics and never returns NaN: for any finite point the result is in
//! `[0, 1]` (more with a distance fade, see below), and it is exactly 0 at
//! the light's own location and for non-finite points.
//!
//! # Cylinder lights, point lights and fade
//!
//! [`CylinderLight`] measures radius and falloff as distances from the axis
//! line, in scene units: `(1 − ρ/falloff)^tightness` times the same smooth
//! band, 0 behind the light's plane and from the falloff on; its light is
//! parallel ([`Attenuation::light_direction`] is the reversed axis).
//! [`PointLight`] is 1 everywhere. Every light's builder takes POV-Ray's
//! `fade_distance` and `fade_power` (for example
//! [`SpotLightBuilder::fade`]), with [`FadeRule`] choosing between POV-Ray
//! 3.8 (the default) and 3.7 for a fade distance of 0; the light types'
//! documentation gives each one's output range. The [`Attenuation`] trait
//! lets a renderer keep a mixed list of lights.
//!
//! # Accuracy
//!
//! Every evaluation is computed from the versine `1 − cos θ`
//! (`sin²θ / (1 + cos θ)`, with `sin θ` from a cross product), never from a
//! rounded cosine, and every per-light constant is computed in `f64` when the
//! light is built. That keeps narrow cones exact in `f32` (below about 0.02°
//! every `f32` cosine is 1) and keeps `(cos θ)^t` accurate near the axis for
//! large `t`. Two tiers, chosen per light with [`Accuracy`]; see its
//! documentation for the bound definitions.
//!
//! # Kernels
//!
//! The batch calls run on the fastest [`Kernel`] this CPU supports,
//! detected once per process: AVX-512F, AVX2 with FMA or SSE2 on x86-64,
//! NEON on aarch64, or the portable path. A binary built for the default
//! target (no `target-cpu` flags) still gets AVX-512 where the CPU has it.
//! Everything that depends only on the light is decided when the light is
//! built: a tightness of 0 computes no power, an integer tightness uses a
//! multiply chain, a light without a smooth band computes no smoothstep, and
//! chunks of points that all lie outside the cone skip the rest of the work.
//!
//! # Other renderers
//!
//! [`compat`] computes the spot lights of Mitsuba 3, Blender Cycles,
//! LuxCoreRender, pbrt-v4 and v3, glTF, three.js, Filament, Bevy, Unreal
//! and Godot 4 on the same kernels, from each renderer's own parameters,
//! and fits them to and from POV-Ray's spotlight with a measured error.
//!
//! # On the GPU
//!
//! [`shader`] holds the same lights as a WGSL module (and its GLSL, HLSL
//! and MSL translations), with the per-light constants from each light's
//! `gpu_params()`, and a whole [`LightSet`]'s culling hierarchy as one
//! storage buffer.
//!
//! # Features
//!
//! - `std` (default): run-time CPU detection. Without it the crate is
//!   `no_std` and uses only the instruction sets the compile target enables.
//! - `rayon`: the parallel calls.
//! - `bytemuck`: `Pod` and `Zeroable` on [`shader`]'s GPU structs.
//!
//! `unsafe` is confined to the per-instruction-set files under `batch/`
//! (intrinsics, each block with a `SAFETY` comment); everything else is
//! checked by `#![deny(unsafe_code)]`.
#![no_std]
#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

pub use glam;

mod accuracy;
mod batch;
pub mod compat;
mod curves;
mod emission;
mod error;
mod lights;
mod models;
#[cfg(feature = "rayon")]
mod parallel;
mod real;
#[cfg(feature = "std")]
mod scene;
pub mod shader;

pub use accuracy::Accuracy;
pub use batch::Kernel;
pub use curves::smoothstep;
pub use emission::{DEmission, Emission};
pub use error::Error;
pub use lights::area::{AreaLight, AreaSource, DEFAULT_ADAPTIVE, MAX_AREA_SIZE};
pub use lights::attenuation::Attenuation;
pub use lights::cylinder::{
    CylinderLight, CylinderLightBuilder, DCylinderLight, DCylinderLightBuilder,
    DEFAULT_CYLINDER_FALLOFF, DEFAULT_CYLINDER_RADIUS,
};
pub use lights::point::{DPointLight, DPointLightBuilder, PointLight, PointLightBuilder};
pub use lights::spot::{
    DSpotLight, DSpotLightBuilder, SpotLight, SpotLightBuilder, DEFAULT_FALLOFF, DEFAULT_RADIUS,
    DEFAULT_TIGHTNESS,
};
pub use models::fade::FadeRule;
pub use real::Real;
#[cfg(feature = "std")]
pub use scene::{DLight, DLightSet, DReaching, Light, LightId, LightSet, Reaching};

/// The README's code blocks, run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
