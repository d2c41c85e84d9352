//! The light models: what a light *is*, and what it computes once when it
//! is built.
#![forbid(unsafe_code)]

pub(crate) mod attenuation;
pub(crate) mod cylinder;
pub(crate) mod fade;
pub(crate) mod point;
pub(crate) mod profile;
pub(crate) mod spot;
mod vector;
