//! POV-Ray's spotlight, exactly as POV-Ray renders it.
//!
//! (Crate documentation: see the README; the full text is assembled at the
//! end of this work.)
#![no_std]
#![deny(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

pub use glam;

mod accuracy;
mod batch;
mod curves;
mod error;
mod lights;
mod real;

pub use accuracy::Accuracy;
pub use batch::Kernel;
pub use curves::smoothstep;
pub use error::Error;
pub use lights::spot::{
    DSpotLight, DSpotLightBuilder, SpotLight, SpotLightBuilder, DEFAULT_FALLOFF, DEFAULT_RADIUS,
    DEFAULT_TIGHTNESS,
};
pub use real::Real;
