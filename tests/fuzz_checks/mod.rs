//! The bodies of the fuzz targets (`fuzz/fuzz_targets/*.rs`), shared with
//! the stable-Rust replay of their corpora (`tests/fuzz_corpus.rs`): each
//! `check` decodes raw bytes into any parameters (every bit pattern of
//! every float reachable, see [`bytes`]) and panics where the crate breaks
//! a documented promise.
//!
//! | target | module | layer |
//! |---|---|---|
//! | `evaluate` | [`evaluate`] | `SpotLight`/`DSpotLight` against the f64 reference, `smoothstep` |
//! | `lights` | [`lights`] | all six light types, fades, rules, tiers, kernels |
//! | `emission` | [`emission`] | `power`, `sample_emission(_batch)`, the pdfs |
//! | `scene` | [`scene`] | `LightSet`/`DLightSet`, the many-light sampler, `gpu_params` |
//! | `compat` | [`compat`] | the eleven renderer profiles, `from_pov`/`to_pov`, `FadeMatch` |
//! | `area` | [`area`] | `AreaLight` over any light: grid, shade, batch, adaptive shadow |
//!
//! The crate that includes this module (with `#[path]`) must also hold the
//! references of `tests/common` at its root, under the names the test
//! targets use: `common` (`mod.rs`), `sweep`, `fade`, `emission_ref`
//! (`emission.rs`), `compat_ref` (`compat.rs`) and the `compat_types!`
//! macro.
#![allow(dead_code)]
// Negated comparisons route NaN on purpose, as in the crate itself.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod area;
pub mod bytes;
pub mod compat;
pub mod emission;
pub mod evaluate;
pub mod light;
pub mod lights;
pub mod scene;

/// A target's body: panics where the input shows a broken promise.
pub type Check = fn(&[u8]);

/// Every target's name and body, in the order of the table above.
pub const TARGETS: [(&str, Check); 6] = [
    ("evaluate", evaluate::check),
    ("lights", lights::check),
    ("emission", emission::check),
    ("scene", scene::check),
    ("compat", compat::check),
    ("area", area::check),
];
