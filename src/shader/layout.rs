//! The layout of the GPU structs, as a table: each WGSL struct of
//! `src/shaders/spotlight.wgsl` by name, its size in bytes, and its
//! members' names and byte offsets in declaration order. Both sides are
//! held to it: the `#[repr(C)]` structs of `spotlight::shader` by this
//! module's unit tests (`offset_of!`), and naga's layout of the WGSL by
//! `gpu-tests/tests/shaders.rs`, which includes this file by path (naga is
//! not a dependency of this crate). Every struct is whole 16-byte rows, as
//! WGSL's uniform layout rules ask of nested structs.
//!
//! ```ignore
//! #[path = "../../src/shader/layout.rs"] // from gpu-tests/tests/
//! mod layout;
//! ```

/// One struct: its WGSL name, its size, its members with their offsets.
pub struct StructLayout {
    pub name: &'static str,
    pub size: usize,
    pub members: &'static [(&'static str, usize)],
}

/// The five structs a light's parameters are made of.
pub const GPU_STRUCTS: [StructLayout; 5] = [
    StructLayout {
        name: "SpotlightProfile",
        size: 32,
        members: &[
            ("u_edge", 0),
            ("inv_width", 4),
            ("tightness", 8),
            ("int_u_max", 12),
            ("band", 16),
            ("power", 20),
            ("int_power", 24),
            ("fast", 28),
        ],
    },
    StructLayout {
        name: "SpotlightFade",
        size: 32,
        members: &[
            ("kind", 0),
            ("fast", 4),
            ("d0_significand", 8),
            ("exponent_offset", 12),
            ("power", 16),
            ("power_hi", 20),
            ("power_lo", 24),
            ("reserved", 28),
        ],
    },
    StructLayout {
        name: "SpotLight",
        size: 96,
        members: &[
            ("location", 0),
            ("lit_sin_squared", 12),
            ("axis", 16),
            ("reserved", 28),
            ("profile", 32),
            ("fade", 64),
        ],
    },
    StructLayout {
        name: "CylinderLight",
        size: 112,
        members: &[
            ("location", 0),
            ("falloff_significand", 12),
            ("axis", 16),
            ("falloff_exponent", 28),
            ("inv_falloff", 32),
            ("reserved_a", 36),
            ("reserved_b", 40),
            ("reserved_c", 44),
            ("profile", 48),
            ("fade", 80),
        ],
    },
    StructLayout {
        name: "PointLight",
        size: 48,
        members: &[("location", 0), ("reserved", 12), ("fade", 16)],
    },
];
