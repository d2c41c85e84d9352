//! The kernels, written once for every lane width and both float types.
//!
//! `spot.rs` turns points into the spotlight's versine `u`, `cos.rs` turns
//! cosines into it; both then evaluate the shared profile
//! `(1 − u)^t · band(u)` of this file. What a light does not need is
//! compiled out: each combination of band, power and tier is its own
//! monomorphised loop, picked once per call by [`dispatch`].

mod cos;
mod spot;

pub(crate) use cos::{cos_scalar, CosBatch};
pub(crate) use spot::{spot_robust, spot_scalar, SpotBatch};

use super::lanes::Lanes;
use crate::curves::pow::{pow_one_minus, PowTables};
use crate::lights::profile::{Band, Power, Profile};
use crate::real::Real;

pub(crate) const BAND_NONE: u8 = 0;
pub(crate) const BAND_HARD: u8 = 1;
pub(crate) const BAND_SMOOTH: u8 = 2;
pub(crate) const POWER_NONE: u8 = 0;
pub(crate) const POWER_INT: u8 = 1;
pub(crate) const POWER_REAL: u8 = 2;

/// The widest vector any kernel uses, in elements (AVX-512, `f32`).
pub(crate) const MAX_WIDTH: usize = 16;

/// A computation that is generic over the profile's shape; [`dispatch`]
/// calls it with the shape as constants, so each shape gets its own code.
pub(crate) trait WithProfile {
    type Output;
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) -> Self::Output;
}

/// Runs `job` monomorphised for this band, power and tier.
#[inline(always)]
pub(crate) fn dispatch<W: WithProfile>(band: Band, power: Power, fast: bool, job: W) -> W::Output {
    match band {
        Band::None => by_power::<W, BAND_NONE>(power, fast, job),
        Band::Hard => by_power::<W, BAND_HARD>(power, fast, job),
        Band::Smooth => by_power::<W, BAND_SMOOTH>(power, fast, job),
    }
}

#[inline(always)]
fn by_power<W: WithProfile, const BAND: u8>(power: Power, fast: bool, job: W) -> W::Output {
    match power {
        Power::None => by_tier::<W, BAND, POWER_NONE>(fast, job),
        Power::Int(_) => by_tier::<W, BAND, POWER_INT>(fast, job),
        Power::Real => by_tier::<W, BAND, POWER_REAL>(fast, job),
    }
}

#[inline(always)]
fn by_tier<W: WithProfile, const BAND: u8, const POWER: u8>(fast: bool, job: W) -> W::Output {
    if fast {
        job.run::<BAND, POWER, true>()
    } else {
        job.run::<BAND, POWER, false>()
    }
}

/// A profile's constants, broadcast to every lane once per call.
#[derive(Clone, Copy)]
pub(crate) struct ProfileLanes<V> {
    u_edge: V,
    inv_width: V,
    tightness: V,
    int_u_max: V,
    int_power: u32,
    tables: PowTables,
}

impl<V: Lanes> ProfileLanes<V> {
    #[inline(always)]
    pub(crate) fn new(p: &Profile<V::Real>, fast: bool) -> Self {
        ProfileLanes {
            u_edge: V::splat(p.u_edge),
            inv_width: V::splat(p.inv_width),
            tightness: V::splat(p.tightness),
            int_u_max: V::splat(p.int_u_max),
            int_power: match p.power {
                Power::Int(n) => n,
                _ => 0,
            },
            tables: PowTables::new::<V::Real>(fast),
        }
    }
}

/// `(1 − u)^t · band(u)` for `u >= 0`.
#[inline(always)]
pub(crate) fn shade<V: Lanes, const BAND: u8, const POWER: u8>(p: &ProfileLanes<V>, u: V) -> V {
    let zero = V::splat(V::Real::ZERO);
    let one = V::splat(V::Real::ONE);
    let band = match BAND {
        BAND_HARD => V::select(u.le(p.u_edge), one, zero),
        BAND_SMOOTH => {
            // p in [0, 1] (NaN goes to 0), then POV-Ray's cubic p²(3 − 2p).
            let s = ((p.u_edge - u) * p.inv_width).max(zero).min(one);
            let three = V::splat(V::Real::from_f64(3.0));
            s * s * (three - (s + s))
        }
        _ => one,
    };
    let power = match POWER {
        POWER_INT => {
            let within = u.le(p.int_u_max);
            let chain = u.min(p.int_u_max).pow_one_minus_int(p.int_power);
            V::select(within, chain, zero)
        }
        POWER_REAL => pow_one_minus(u.min(one), p.tightness, &p.tables),
        _ => one,
    };
    if BAND == BAND_NONE {
        power
    } else if POWER == POWER_NONE {
        band
    } else {
        power * band
    }
}
