//! The one seeded generator of the tests, benches, examples and
//! `bench-compare`: SplitMix64 (Steele, Lea and Flood, "Fast splittable
//! pseudorandom number generators", OOPSLA 2014), so that every run draws
//! the same samples without a dependency.
//!
//! Used from any target as
//!
//! ```ignore
//! #[path = "../tests/common/rng.rs"] // the path from that target's file
//! mod rng;
//! ```
//!
//! (inside a file that was itself loaded by `#[path]`, the path is
//! relative to that file's folder: `tests/common/sweep.rs` says
//! `#[path = "rng.rs"]`).
//!
//! Every method is one fixed sequence of [`Rng::next_u64`] draws, so a
//! seed gives the same values on every platform. Some callers draw the
//! same kind of value in different ways (a unit vector by two rejection
//! tests, a sign from the top or the lowest bit); each way has its own
//! method here, named and documented, so that moving a caller onto this
//! file never changed what it draws.
#![allow(dead_code)]

/// SplitMix64's state: a counter stepped by the golden-ratio increment.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// The generator whose first draw is the mix of `seed` plus one step.
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    /// The next 64 random bits: the state stepped by 0x9E37_79B9_7F4A_7C15
    /// (2^64 / φ), then mixed (Stafford's Mix13 constants).
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 53 random bits (the top ones): every value a
    /// multiple of 2^-53, exact in `f64`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [0, 1) as an `f32`, 24 random bits (the top ones): every
    /// value a multiple of 2^-24, exact in `f32`.
    pub fn unit_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 * (1.0 / (1u64 << 24) as f32)
    }

    /// Uniform in [lo, hi): `lo + (hi − lo) · unit()`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in [lo, hi) in `f32` arithmetic: `lo + (hi − lo) ·
    /// unit_f32()`, rounded in `f32` at each step (not the same values as
    /// `uniform(lo, hi) as f32`).
    pub fn uniform_f32(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit_f32()
    }

    /// Log-uniform in [lo, hi], both positive: `exp` of a uniform draw
    /// between their logarithms.
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }

    /// Uniform in 0..n: one draw modulo `n` (with SplitMix's negligible
    /// modulo bias).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// True with probability `p`: `unit() < p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// +1 or −1, each with probability 1/2, from the top bit
    /// (`chance(0.5)`).
    pub fn sign(&mut self) -> f64 {
        if self.chance(0.5) {
            1.0
        } else {
            -1.0
        }
    }

    /// True or false, each with probability 1/2, from the lowest bit (true
    /// when it is 0): `tests/scene.rs`'s coin, not the same values as
    /// `chance(0.5)`.
    pub fn coin(&mut self) -> bool {
        self.next_u64() & 1 == 0
    }

    /// +1 or −1 from [`Rng::coin`] (+1 when the lowest bit is 0), as
    /// `tests/scene.rs` draws its signs; not the same values as
    /// [`Rng::sign`].
    pub fn coin_sign(&mut self) -> f64 {
        if self.coin() {
            1.0
        } else {
            -1.0
        }
    }

    /// One of `items`, uniformly: `items[below(len)]`.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// A uniformly distributed unit vector, by rejection from the cube
    /// (points with |v|² in (1e-4, 1]), divided by |v|.
    pub fn unit_vector(&mut self) -> [f64; 3] {
        loop {
            let v = [0, 1, 2].map(|_| self.uniform(-1.0, 1.0));
            let n2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            if n2 > 1e-4 && n2 <= 1.0 {
                return v.map(|c| c / n2.sqrt());
            }
        }
    }

    /// A uniformly distributed unit vector, as `tests/scene.rs` draws it:
    /// by rejection from the cube (points with |v| in (0.1, 1]), times
    /// 1/|v| (one rounding more than [`Rng::unit_vector`]'s division, so
    /// not the same bits).
    pub fn unit_vector_by_inverse(&mut self) -> [f64; 3] {
        loop {
            let v = [0, 1, 2].map(|_| self.uniform(-1.0, 1.0));
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 0.1 && n <= 1.0 {
                let inverse = 1.0 / n;
                return v.map(|c| c * inverse);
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

    /// A uniformly distributed unit vector without rejection, as the
    /// benches draw it: `z` uniform in [−1, 1), the azimuth φ uniform in
    /// [0, 2π), then `(√(1 − z²) cos φ, √(1 − z²) sin φ, z)` (Archimedes:
    /// `z` is uniform on the sphere). Two draws per vector.
    pub fn spherical_direction(&mut self) -> [f64; 3] {
        let z = self.uniform(-1.0, 1.0);
        let phi = self.uniform(0.0, std::f64::consts::TAU);
        let s = (1.0 - z * z).sqrt();
        [s * phi.cos(), s * phi.sin(), z]
    }
}
