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
/// See the crate documentation's "Accuracy" section for the domain these
/// bounds are tested on and the measured worst cases.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Accuracy {
    /// The default: close to the last bit of the float type.
    #[default]
    Precise,
    /// Shorter polynomials, for when a few parts in ten thousand are
    /// invisible (8-bit output, noisy Monte Carlo estimates).
    Fast,
}
