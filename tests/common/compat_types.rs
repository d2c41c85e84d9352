//! The eleven types of `spotlight::compat`, listed once for every target
//! that goes through all of them: `tests/compat.rs`,
//! `examples/compat_fits.rs` and `examples/compat_figures.rs`.
//!
//! Used from a target as
//!
//! ```ignore
//! #[macro_use]
//! #[path = "../tests/common/compat_types.rs"] // the path from that file
//! mod compat_types;
//!
//! use spotlight::compat::*; // the names the list hands over
//! ```
//!
//! (`benches/tradeoff.rs` builds each type with its own arguments, so it
//! has no use for a bare list.)

/// `compat_types!(m!(args…))` is `m!(args… (MitsubaSpot, DMitsubaSpot,
/// "Mitsuba"), …, (GodotSpot, DGodotSpot, "Godot"))`: each type's `f32`
/// and `f64` names and its renderer's name as the figures label it, in
/// the order of `spotlight::compat`'s documentation. The names are plain
/// identifiers, resolved where `m!` expands.
macro_rules! compat_types {
    ($m:ident!($($args:tt)*)) => {
        $m! {
            $($args)*
            (MitsubaSpot, DMitsubaSpot, "Mitsuba"),
            (CyclesSpot, DCyclesSpot, "Cycles"),
            (LuxCoreSpot, DLuxCoreSpot, "LuxCore"),
            (PbrtSpot, DPbrtSpot, "pbrt-v4"),
            (Pbrt3Spot, DPbrt3Spot, "pbrt-v3"),
            (GltfSpot, DGltfSpot, "glTF"),
            (ThreeSpot, DThreeSpot, "three.js"),
            (FilamentSpot, DFilamentSpot, "Filament"),
            (BevySpot, DBevySpot, "Bevy"),
            (UnrealSpot, DUnrealSpot, "Unreal"),
            (GodotSpot, DGodotSpot, "Godot")
        }
    };
}
