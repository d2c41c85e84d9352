//! The two accuracy tiers.
#![forbid(unsafe_code)]

/// How close to the exact POV-Ray value a light's evaluation must be,
/// chosen when the light is built. Both the scalar `intensity` and the batch
/// calls follow the light's tier.
///
/// Error is measured against the exact value of POV-Ray's formula for the
/// same inputs (as computed in `f64` from the versine). An `f32` evaluation
/// cannot be asked to be right for an angle it cannot resolve, so the bound
/// allows, besides an absolute error, the change of the exact attenuation
/// when the angle θ (radians) moves by a little: `spread(δ)` is the largest
/// change of the exact attenuation when the angle moves by up to δ either
/// way.
///
/// | tier | `f32` bound | `f64` bound |
/// |---|---|---|
/// | `Precise` | `2^-20 + spread(θ·2^-20 + 2^-22)` | `2^-44 + spread(θ·2^-44 + 2^-46)` |
/// | `Fast` | `2^-12 + spread(θ·2^-16 + 2^-18)` | the `f32` `Precise` bound |
///
/// # Where the bounds hold, and how close the crate comes
///
/// The bounds hold for every light and point; the crate's tests check them
/// on every kernel and on the scalar path over these domains, and report
/// the worst error/tolerance (a ratio of 1.0000 is a point within the angle
/// slack of a hard edge, where either side is right; the figure in
/// brackets leaves those out). Commands: `cargo test --test accuracy --
/// --nocapture` (the first two rows) and `cargo test --test stability --
/// --nocapture` (the `SUMMARY` lines).
///
/// | domain | `f32` Precise | `f32` Fast | `f64` Precise | `f64` Fast |
/// |---|---|---|---|---|
/// | random lights: radius 0.001°–80°, falloff up to 89°, tightness 0–100, points 0.1–1000 away, coordinates up to ±100, any direction | 1.0000 (0.399) | 0.9998 (0.035) | 1.0000 (0.101) | 1.0000 (0.005) |
/// | `intensity_cos` on the same lights | 1.0000 (0.138) | 0.9998 (0.035) | 1.0000 (0.050) | 1.0000 (0.004) |
/// | narrow cones from radius 0.001°, falloff 0.002° up | 0.277 | 0.017 | 0.016 | 0.004 |
/// | tightness 63 to 1000 near the axis | 0.179 | 0.036 | 0.097 | 0.003 |
/// | tightness 100 at 89.99° | 0.120 | 0.001 | 0.004 | 3e-10 |
/// | lights and points 1e6–3e7 from the origin, points 1e-6 from the light, `MAX` and subnormal coordinates | 0.122 | 0.020 | 0.008 | 0.001 |
///
/// In the `Precise` tier the scalar `intensity` and the batch calls of a
/// light agree within `2^-20` (worst 0.19 of it on the random sweep; bit
/// for bit on [`Kernel::Portable`](crate::Kernel::Portable) and
/// [`Kernel::Sse2`](crate::Kernel::Sse2)).
///
/// For cylinder lights the same bounds apply with `ρ / falloff` in place of
/// the angle, and with a fade the absolute term scales with the fade factor
/// (see [`CylinderLight`](crate::CylinderLight)).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Accuracy {
    /// The default: close to the last bit of the float type.
    #[default]
    Precise,
    /// Shorter polynomials, for when a few parts in ten thousand are
    /// invisible (8-bit output, noisy Monte Carlo estimates).
    Fast,
}
