//! The public light types: parameters checked and held, the evaluation
//! methods, and the [`Attenuation`](attenuation::Attenuation) trait. Each
//! holds a model (`crate::models`) that the batch engine evaluates.
#![forbid(unsafe_code)]

pub(crate) mod area;
pub(crate) mod attenuation;
pub(crate) mod cylinder;
pub(crate) mod point;
pub(crate) mod spot;
