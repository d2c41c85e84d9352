//! The one seeded generator of the tests, benches, examples and fuzz
//! replays: SplitMix64 (Steele, Lea and Flood, "Fast splittable
//! pseudorandom number generators", OOPSLA 2014), so that every run draws
//! the same samples without a dependency.
//!
//! Used from any target as
//!
//! ```ignore
//! #[path = "../tests/common/rng.rs"] // the path from that target's file
//! mod rng;
//! ```
#![allow(dead_code)]

/// SplitMix64's state: a counter stepped by the golden-ratio increment.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 53 random bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [0, 1) as an `f32`, 24 random bits.
    pub fn unit_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Log-uniform in [lo, hi], both positive.
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }

    /// Uniform in 0..n (with SplitMix's negligible modulo bias).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    pub fn sign(&mut self) -> f64 {
        if self.chance(0.5) {
            1.0
        } else {
            -1.0
        }
    }

    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A uniformly distributed unit vector, by rejection from the cube
    /// (points with |v|² in (1e-4, 1]).
    pub fn unit_vector(&mut self) -> [f64; 3] {
        loop {
            let v = [0, 1, 2].map(|_| self.uniform(-1.0, 1.0));
            let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            if n2 > 1e-4 && n2 <= 1.0 {
                return v.map(|c| c / n2.sqrt());
            }
        }
    }

    /// A uniformly distributed unit vector, as `tests/cylinder_fade.rs`
    /// draws it (a different acceptance test and normalisation from
    /// [`Rng::unit_vector`], kept so that its draws stay the same).
    pub fn direction(&mut self) -> [f64; 3] {
        loop {
            let v = [0, 1, 2].map(|_| self.uniform(-1.0, 1.0));
            // |v| scaled by its largest component, as the sweep's `norm`.
            let s = v.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
            let u = v.map(|c| c / s);
            let n = s * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
            if n > 0.1 && n <= 1.0 {
                return v.map(|c| c / n);
            }
        }
    }
}
