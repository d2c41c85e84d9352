//! Small `f64` vector helpers on `[f64; 3]`, shared by the tests'
//! references and sweeps (`tests/common/compat.rs`, `emission.rs`,
//! `sweep.rs`, and `fade.rs` through `sweep.rs`) and by `tests/scene.rs`,
//! each in the plain order of operations written here, so that every
//! caller keeps the values it had when it held its own copy.
//!
//! Used from a file of `tests/common/` as
//!
//! ```ignore
//! #[path = "vector.rs"]
//! mod vector;
//! ```
//!
//! (from `tests/*.rs`, `#[path = "common/vector.rs"]`).
#![allow(dead_code)]

pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    a.map(|c| c * s)
}

/// |a| as √(a·a): it overflows for components past about 1e154 and
/// underflows below about 1e-154 (`sweep.rs`'s `norm` is the scaled one,
/// for the extreme geometry).
pub fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// a / |a|, each component divided by |a|.
pub fn normalized(a: [f64; 3]) -> [f64; 3] {
    let n = norm(a);
    a.map(|c| c / n)
}

/// a · (1/|a|): one division and three products, as `emission.rs`'s
/// references and `tests/scene.rs` normalise (not the same bits as
/// [`normalized`]).
pub fn normalized_by_inverse(a: [f64; 3]) -> [f64; 3] {
    scale(a, 1.0 / norm(a))
}
