//! The lights as shader code: a WGSL module, its translations, and the
//! per-light parameters the shaders read.
//!
//! [`WGSL`] holds `SpotLight`, `CylinderLight` and `PointLight` structs and
//! the functions
//!
//! ```text
//! fn spot_intensity(light: SpotLight, point: vec3<f32>) -> f32
//! fn cylinder_intensity(light: CylinderLight, point: vec3<f32>) -> f32
//! fn point_intensity(light: PointLight, point: vec3<f32>) -> f32
//! ```
//!
//! in `f32`, with the same versine formulation, profile, fade and accuracy
//! tiers as the CPU lights, and this crate's own `exp2`/`log2` polynomials
//! in place of the GPU's builtins. It declares no bindings and no entry
//! points: prepend it to a shader, or import it. Every other name in it
//! starts with `spotlight_` (`Spotlight` for types).
//!
//! Everything that depends only on the light is computed here, on the CPU,
//! from the light's own model ([`SpotLight::gpu_params`] and its
//! siblings): the shader does only the per-point work, and the light's
//! shape (band, power, fade, tier) is a field of the struct, so every
//! branch on it is uniform across a dispatch of one light.
//!
//! The structs are `#[repr(C)]`, whole 16-byte rows with no `vec3` that a
//! scalar does not follow, so the same bytes serve a uniform or a storage
//! buffer ([`GpuSpotLight::to_bytes`], or `bytemuck` with the feature of
//! that name).
//!
//! # Using it from wgpu
//!
// The example is compiled, but not by this crate's doctests: wgpu is not
// one of its dependencies. `gpu-tests/src/lib.rs` runs it as a doctest of
// that workspace member, which has wgpu.
#![cfg_attr(not(doctest), doc = include_str!("wgpu.md"))]
//!
//! and the uniform's bytes are `light.gpu_params().to_bytes()`. (wgpu is
//! not a dependency of this crate: this example and the shader tests are
//! compiled in its `gpu-tests/` workspace member.) With Bevy, register
//! [`WGSL`] as a shader asset with a `#define_import_path spotlight` line
//! in front and `#import spotlight::{SpotLight, spot_intensity}` it.
//!
//! # Translations
//!
//! [`GLSL_450`], [`GLSL_ES_300`], [`HLSL`] and [`MSL`] are the same module
//! translated by `naga` (`scripts/shader-translations.sh`; a test fails
//! when they are stale).

#[cfg(feature = "std")]
mod set;
#[cfg(feature = "std")]
pub use set::{GpuLightSet, GpuSetEntry};

use crate::lights::cylinder::CylinderLight;
use crate::lights::point::PointLight;
use crate::lights::spot::SpotLight;
use crate::models::fade::{FadeKind, FadeModel};
use crate::models::profile::{real_power, Band, Power, Profile};

/// The WGSL module: the three lights, their structs and functions
/// (`src/shaders/spotlight.wgsl`, then the polynomials that
/// `scripts/fit_polynomials.py` generates into `src/shaders/polynomials.wgsl`).
pub const WGSL: &str = concat!(
    include_str!("../shaders/spotlight.wgsl"),
    include_str!("../shaders/polynomials.wgsl")
);

mod translations;
pub use translations::{GLSL_450, GLSL_ES_300, HLSL, MSL};

/// The WGSL walk over a whole [`LightSet`](crate::LightSet)'s buffer
/// ([`LightSet::gpu_params`](crate::LightSet::gpu_params)): after [`WGSL`],
/// with the buffer declared by the renderer under the name `spotlight_set`,
///
/// ```text
/// @group(0) @binding(0) var<storage, read> spotlight_set: array<SpotlightSetEntry>;
/// ```
///
/// it gives `fn light_set_shade(point: vec3<f32>, normal: vec3<f32>) ->
/// vec3<f32>`: `Σ color · A(point) · max(0, N·L)` over the lights whose
/// culling bounds hold the point, as
/// [`LightSet::shade_points`](crate::LightSet::shade_points) computes it.
pub const LIGHT_SET_WGSL: &str = include_str!("../shaders/light_set.wgsl");

/// The GPU takes the multiply chain for integer tightness only up to this:
/// each multiply rounds in `f32` (the CPU's `f32` vectors chain in `f64`
/// lanes, which WGSL does not have), and the error grows with `n`; larger
/// integers take `2^(n · log2(1 − u))`, which does not.
const GPU_MAX_CHAIN_POWER: u32 = 8;

/// The radial profile `(1 − u)^t · band(u)`, as the shader's
/// `SpotlightProfile`. 32 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
pub struct GpuProfile {
    u_edge: f32,
    inv_width: f32,
    tightness: f32,
    int_u_max: f32,
    band: u32,
    power: u32,
    int_power: u32,
    fast: u32,
}

/// The distance fade, as the shader's `SpotlightFade`. 32 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
pub struct GpuFade {
    kind: u32,
    fast: u32,
    d0_significand: f32,
    exponent_offset: f32,
    power: f32,
    power_hi: f32,
    power_lo: f32,
    reserved: f32,
}

/// A spotlight's parameters, as the shader's `SpotLight`. 96 bytes, the
/// same in uniform and storage buffers. From [`SpotLight::gpu_params`].
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
pub struct GpuSpotLight {
    location: [f32; 3],
    lit_sin_squared: f32,
    axis: [f32; 3],
    reserved: f32,
    profile: GpuProfile,
    fade: GpuFade,
}

/// A cylinder light's parameters, as the shader's `CylinderLight`.
/// 112 bytes. From [`CylinderLight::gpu_params`].
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
pub struct GpuCylinderLight {
    location: [f32; 3],
    falloff_significand: f32,
    axis: [f32; 3],
    falloff_exponent: f32,
    inv_falloff: f32,
    reserved: [f32; 3],
    profile: GpuProfile,
    fade: GpuFade,
}

/// A point light's parameters, as the shader's `PointLight`. 48 bytes.
/// From [`PointLight::gpu_params`].
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
pub struct GpuPointLight {
    location: [f32; 3],
    reserved: f32,
    fade: GpuFade,
}

/// Appends each 32-bit word's bytes, in the machine's order (what a GPU
/// buffer written from this machine holds).
struct Words<const N: usize> {
    bytes: [u8; N],
    at: usize,
}

impl<const N: usize> Words<N> {
    fn new() -> Self {
        Words {
            bytes: [0; N],
            at: 0,
        }
    }

    fn f32s(mut self, xs: &[f32]) -> Self {
        for x in xs {
            self.bytes[self.at..self.at + 4].copy_from_slice(&x.to_ne_bytes());
            self.at += 4;
        }
        self
    }

    fn u32s(mut self, xs: &[u32]) -> Self {
        for x in xs {
            self.bytes[self.at..self.at + 4].copy_from_slice(&x.to_ne_bytes());
            self.at += 4;
        }
        self
    }

    fn profile(self, p: &GpuProfile) -> Self {
        self.f32s(&[p.u_edge, p.inv_width, p.tightness, p.int_u_max])
            .u32s(&[p.band, p.power, p.int_power, p.fast])
    }

    fn fade(self, f: &GpuFade) -> Self {
        self.u32s(&[f.kind, f.fast]).f32s(&[
            f.d0_significand,
            f.exponent_offset,
            f.power,
            f.power_hi,
            f.power_lo,
            f.reserved,
        ])
    }

    fn done(self) -> [u8; N] {
        assert_eq!(self.at, N, "every byte of the struct is written");
        self.bytes
    }
}

impl GpuSpotLight {
    /// The struct's bytes, as a uniform or storage buffer holds them.
    pub fn to_bytes(&self) -> [u8; 96] {
        Words::new()
            .f32s(&self.location)
            .f32s(&[self.lit_sin_squared])
            .f32s(&self.axis)
            .f32s(&[self.reserved])
            .profile(&self.profile)
            .fade(&self.fade)
            .done()
    }
}

impl GpuCylinderLight {
    /// The struct's bytes, as a uniform or storage buffer holds them.
    pub fn to_bytes(&self) -> [u8; 112] {
        Words::new()
            .f32s(&self.location)
            .f32s(&[self.falloff_significand])
            .f32s(&self.axis)
            .f32s(&[self.falloff_exponent, self.inv_falloff])
            .f32s(&self.reserved)
            .profile(&self.profile)
            .fade(&self.fade)
            .done()
    }
}

impl GpuPointLight {
    /// The struct's bytes, as a uniform or storage buffer holds them.
    pub fn to_bytes(&self) -> [u8; 48] {
        Words::new()
            .f32s(&self.location)
            .f32s(&[self.reserved])
            .fade(&self.fade)
            .done()
    }
}

impl GpuProfile {
    fn new(p: &Profile<f32>, fast: bool) -> Self {
        let band = match p.band {
            Band::None => 0,
            Band::Hard => 1,
            Band::Smooth => 2,
        };
        let (power, int_power) = match p.power {
            Power::None => (0, 0),
            Power::Int(n) if n <= GPU_MAX_CHAIN_POWER => (1, n),
            // A longer chain would round too often in f32: the general
            // power instead (direct where the profile is dark beyond 1/2).
            Power::Int(_) => match real_power(p.band, f64::from(p.u_edge)) {
                Power::RealNear => (3, 0),
                _ => (2, 0),
            },
            Power::Real => (2, 0),
            Power::RealNear => (3, 0),
        };
        GpuProfile {
            u_edge: p.u_edge,
            inv_width: p.inv_width,
            tightness: p.tightness,
            int_u_max: p.int_u_max,
            band,
            power,
            int_power,
            fast: u32::from(fast),
        }
    }
}

impl GpuFade {
    fn new(f: &FadeModel<f32>, fast: bool) -> Self {
        GpuFade {
            kind: match f.kind {
                FadeKind::None => 0,
                FadeKind::Classic => 1,
                FadeKind::InversePower => 2,
            },
            fast: u32::from(fast),
            d0_significand: f.d0_significand,
            exponent_offset: f.exponent_offset,
            power: f.power,
            power_hi: f.power_hi,
            power_lo: f.power_lo,
            reserved: 0.0,
        }
    }
}

impl SpotLight {
    /// The light's parameters for the shaders of [`crate::shader`]: a
    /// uniform or storage buffer of [`GpuSpotLight`] is what the WGSL
    /// `spot_intensity` reads. For a [`parallel`](Self::is_parallel)
    /// light, those of the same light without `parallel`: the shaders
    /// have no beam yet.
    pub fn gpu_params(&self) -> GpuSpotLight {
        let m = self.model();
        GpuSpotLight {
            // The f64 model's (a parallel light's kernel model has none).
            location: self.exact_model().location.map(|c| c as f32),
            lit_sin_squared: m.lit_sin2,
            axis: m.axis,
            reserved: 0.0,
            profile: GpuProfile::new(&m.profile, m.fast),
            fade: GpuFade::new(&m.fade, m.fast),
        }
    }
}

impl CylinderLight {
    /// The light's parameters for the shaders of [`crate::shader`]: what
    /// the WGSL `cylinder_intensity` reads.
    pub fn gpu_params(&self) -> GpuCylinderLight {
        let m = self.model();
        let falloff = f64::from(m.falloff);
        let (fraction, exponent) = libm::frexp(falloff);
        // The CPU's fast path takes the falloff when its square and
        // reciprocal stay normal; otherwise every point is rescaled.
        let in_range = m.min_dist2 <= m.max_dist2;
        GpuCylinderLight {
            location: m.location,
            falloff_significand: (2.0 * fraction) as f32,
            axis: m.axis,
            falloff_exponent: (exponent - 1) as f32,
            inv_falloff: if in_range { m.inv_falloff } else { 0.0 },
            reserved: [0.0; 3],
            profile: GpuProfile::new(&m.profile, m.fast),
            fade: GpuFade::new(&m.fade, m.fast),
        }
    }
}

impl PointLight {
    /// The light's parameters for the shaders of [`crate::shader`]: what
    /// the WGSL `point_intensity` reads. For a
    /// [`parallel`](Self::is_parallel) light, those of the same light
    /// without `parallel`: the shaders have no beam yet.
    pub fn gpu_params(&self) -> GpuPointLight {
        let m = self.model();
        GpuPointLight {
            // The f64 model's (a parallel light's kernel model has none).
            location: self.exact_model().location.map(|c| c as f32),
            reserved: 0.0,
            fade: GpuFade::new(&m.fade, m.fast),
        }
    }
}

#[cfg(test)]
mod layout;

#[cfg(test)]
mod tests {
    use super::*;

    /// Each Rust struct's fields, with their offsets, in the order the
    /// WGSL struct declares them, for comparison with the layout table.
    fn rust_layout(name: &str) -> (usize, std::vec::Vec<(&'static str, usize)>) {
        use core::mem::{offset_of, size_of};
        macro_rules! fields {
            ($T:ty; $($field:ident),*) => {
                (size_of::<$T>(), std::vec![$((stringify!($field), offset_of!($T, $field))),*])
            };
        }
        match name {
            "SpotlightProfile" => {
                fields!(GpuProfile; u_edge, inv_width, tightness, int_u_max, band, power, int_power, fast)
            }
            "SpotlightFade" => {
                fields!(GpuFade; kind, fast, d0_significand, exponent_offset, power, power_hi, power_lo, reserved)
            }
            "SpotLight" => {
                fields!(GpuSpotLight; location, lit_sin_squared, axis, reserved, profile, fade)
            }
            "PointLight" => fields!(GpuPointLight; location, reserved, fade),
            "CylinderLight" => {
                let (size, mut f) = fields!(GpuCylinderLight; location, falloff_significand, axis, falloff_exponent, inv_falloff);
                // The Rust struct holds WGSL's reserved_a..c as one array.
                let at = offset_of!(GpuCylinderLight, reserved);
                f.extend([
                    ("reserved_a", at),
                    ("reserved_b", at + 4),
                    ("reserved_c", at + 8),
                ]);
                f.extend([
                    ("profile", offset_of!(GpuCylinderLight, profile)),
                    ("fade", offset_of!(GpuCylinderLight, fade)),
                ]);
                (size, f)
            }
            _ => panic!("no Rust struct for {name}"),
        }
    }

    /// The `#[repr(C)]` structs' sizes and field offsets are the table of
    /// `layout.rs`, which `gpu-tests/tests/shaders.rs` holds naga's layout
    /// of the WGSL structs to: so the Rust and WGSL structs agree.
    #[test]
    fn rust_structs_match_the_layout_table() {
        for s in &layout::GPU_STRUCTS {
            let (size, fields) = rust_layout(s.name);
            assert_eq!(size, s.size, "{}: size", s.name);
            assert_eq!(size % 16, 0, "{}: whole 16-byte rows", s.name);
            assert_eq!(fields, s.members, "{}: members and offsets", s.name);
        }
    }

    #[test]
    fn bytes_follow_the_fields() {
        let light = SpotLight::builder(glam::Vec3::new(1.0, 2.0, 3.0), glam::Vec3::ZERO)
            .tightness(7.5)
            .fade(3.0, 2.0)
            .build()
            .unwrap();
        let p = light.gpu_params();
        let bytes = p.to_bytes();
        let word = |i: usize| u32::from_ne_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap());
        assert_eq!(f32::from_bits(word(0)), 1.0);
        assert_eq!(f32::from_bits(word(2)), 3.0);
        assert_eq!(f32::from_bits(word(3)), p.lit_sin_squared);
        assert_eq!(f32::from_bits(word(10)), 7.5); // profile.tightness
        assert_eq!(word(13), 3); // profile.power: real, direct log2 (falloff 45° < 60°)
        assert_eq!(word(16), 1); // fade.kind: classic
        assert_eq!(f32::from_bits(word(18)), 1.5); // significand of 3
        #[cfg(feature = "bytemuck")]
        assert_eq!(bytemuck::bytes_of(&p), &bytes[..]);
    }
}
