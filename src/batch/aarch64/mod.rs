//! aarch64 kernels: NEON (baseline on every aarch64 CPU).
#![allow(unsafe_code)]

pub(crate) mod neon;
