//! The radial profile every light shares: `(1 − u)^t · band(u)`.
//!
//! A spotlight measures how far a point is from its axis by the versine
//! `u = 1 − cos θ`; a cylinder light by `u = ρ / falloff`. In both, POV-Ray's
//! attenuation is a power of `1 − u` (the cosine, or the cylinder's `q`)
//! times a cubic smoothstep between two values of `u`. Writing both in `u`
//! lets one kernel serve both, and working in the versine rather than the
//! cosine is what keeps narrow spotlight cones exact in `f32`.

use crate::curves::pow::{DIRECT_V_MAX, EXP2_FLUSH};
use crate::real::Real;

/// The band, decided when the light is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Band {
    /// No band: nothing between the axis and the light's hard cut.
    None,
    /// Lit up to and including `u_edge`, dark beyond.
    Hard,
    /// Smoothstep from 1 at `u_edge − 1/inv_width` to 0 at `u_edge`.
    Smooth,
}

/// The power of `1 − u`, decided when the light is built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Power {
    /// Tightness 0: no power at all.
    None,
    /// A small integer tightness: a multiply chain.
    Int(u32),
    /// Anything else: `exp2(t · log2(1 − u))`.
    Real,
    /// [`Real`](Self::Real) for a profile that is 0 beyond
    /// `u = DIRECT_V_MAX`: `log2(1 − u)` by the direct polynomial.
    RealNear,
}

/// Integer tightness up to this uses the multiply chain: at most 12
/// multiplies, fewer than the `exp2`/`log2` polynomials.
const MAX_CHAIN_POWER: f64 = 64.0;

/// The power for a tightness that is not a short multiply chain: the
/// direct `log2` where the band is dark beyond `u = DIRECT_V_MAX`, the
/// general one otherwise.
pub(crate) fn real_power(band: Band, u_edge: f64) -> Power {
    if band != Band::None && u_edge <= DIRECT_V_MAX {
        Power::RealNear
    } else {
        Power::Real
    }
}

/// `(1 − u)^t · band(u)`, with everything that depends only on the light
/// computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Profile<F> {
    pub(crate) band: Band,
    /// Where the band reaches 0 (`Smooth`) or ends (`Hard`).
    pub(crate) u_edge: F,
    /// `1 / (width of the smooth band in u)`.
    pub(crate) inv_width: F,
    pub(crate) power: Power,
    pub(crate) tightness: F,
    /// `Power::Int`: beyond this `u`, `(1 − u)^n < 2^EXP2_FLUSH`; clamping
    /// there keeps the chain clear of subnormals.
    pub(crate) int_u_max: F,
}

impl<F: Real> Profile<F> {
    /// The profile with a band from `u_full` (value 1) to `u_zero`
    /// (value 0), in `f64` as computed from the light's parameters. `None`
    /// for `u_full` means no band. `u_zero <= u_full` gives a hard edge at
    /// `u_full`.
    pub(crate) fn new(u_full: Option<f64>, u_zero: f64, tightness: f64) -> Self {
        let (band, u_edge, inv_width) = match u_full {
            None => (Band::None, 0.0, 0.0),
            Some(full) if u_zero <= full => (Band::Hard, full, 0.0),
            Some(full) => (Band::Smooth, u_zero, 1.0 / (u_zero - full)),
        };
        let power = if tightness == 0.0 {
            Power::None
        } else if tightness <= MAX_CHAIN_POWER && libm::trunc(tightness) == tightness {
            Power::Int(tightness as u32)
        } else {
            real_power(band, u_edge)
        };
        // (1 − u)^n >= 2^FLUSH  ⇔  u <= 1 − 2^(FLUSH/n).
        let int_u_max = match power {
            Power::Int(n) => -libm::expm1(EXP2_FLUSH / f64::from(n) * core::f64::consts::LN_2),
            _ => 1.0,
        };
        Profile {
            band,
            u_edge: F::from_f64(u_edge),
            inv_width: F::from_f64(inv_width),
            power,
            tightness: F::from_f64(tightness),
            int_u_max: F::from_f64(int_u_max),
        }
    }
}
