//! The maths the lights are made of: smoothstep, powers, angles.
//!
//! Nothing here knows about lights. `angle` runs once, when a light is
//! built, in `f64`; `pow` runs per point, in whatever vector width the
//! batch engine picked.
#![forbid(unsafe_code)]

pub(crate) mod angle;
pub(crate) mod coefficients;
pub(crate) mod pow;
mod smoothstep;

pub use smoothstep::smoothstep;
