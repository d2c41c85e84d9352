//! Emission sampling: `sample_emission_batch` against a naive scalar
//! sampler (an `f32` bisection on the textbook cosine-space CDF with
//! `powf`, then `acos`), `power()`, and building a light (which computes
//! the power and the sampler's constants). Prints a markdown table and
//! the ratios measured in this run (informational: nothing here asserts
//! on timing).
//!
//! Run: `cargo bench --bench emission`.

// The tests' seeded generator (SplitMix64), for the sample coordinates.
#[path = "../tests/common/rng.rs"]
mod rng;

use std::hint::black_box;
use std::time::Instant;

use spotlight::glam::Vec3;
use spotlight::{CylinderLight, Emission, SpotLight};

/// Samples per timed run.
const SAMPLES: usize = 1 << 16;
/// Timing: the fastest of this many runs (the machine is shared).
const RUNS: usize = 9;

/// The fastest of [`RUNS`] runs of `f`, in nanoseconds per sample.
fn time(mut f: impl FnMut()) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..RUNS {
        let start = Instant::now();
        f();
        best = best.min(start.elapsed().as_secs_f64());
    }
    best * 1e9 / SAMPLES as f64
}

/// The sampler a renderer would write first: the CDF of `c = cos θ` from
/// the textbook antiderivative of `c^t · smoothstep(cF, cR, c)` in
/// cosines (four `powf`), inverted by bisection to `f32` resolution, then
/// `acos` for the angle.
struct Naive {
    cos_r: f32,
    cos_f: f32,
    t: f32,
    /// The smoothstep as a cubic in `c`: `Σ s_k c^k` on the band.
    s: [f32; 4],
    total: f32,
    inner: f32,
}

impl Naive {
    fn new(radius_deg: f32, falloff_deg: f32, t: f32) -> Self {
        let (cos_r, cos_f) = (
            radius_deg.to_radians().cos(),
            falloff_deg.to_radians().cos(),
        );
        // p = (c − cF)/w, S = 3p² − 2p³, expanded in powers of c.
        let w = cos_r - cos_f;
        let (a, b) = (1.0 / w, -cos_f / w); // p = a c + b
        let s = [
            3.0 * b * b - 2.0 * b * b * b,
            6.0 * a * b - 6.0 * a * b * b,
            3.0 * a * a - 6.0 * a * a * b,
            -2.0 * a * a * a,
        ];
        let mut naive = Naive {
            cos_r,
            cos_f,
            t,
            s,
            total: 0.0,
            inner: 0.0,
        };
        naive.inner = (1.0 - cos_r.powf(t + 1.0)) / (t + 1.0);
        naive.total = naive.inner + naive.band(cos_f);
        naive
    }

    /// `∫_c^{cR} c^t S dc` by the antiderivative in cosines.
    fn band(&self, c: f32) -> f32 {
        let antiderivative = |x: f32| {
            (0..4)
                .map(|k| self.s[k] * x.powf(self.t + k as f32 + 1.0) / (self.t + k as f32 + 1.0))
                .sum::<f32>()
        };
        antiderivative(self.cos_r) - antiderivative(c)
    }

    /// Mass from the axis down to `c`.
    fn cdf(&self, c: f32) -> f32 {
        if c >= self.cos_r {
            (1.0 - c.powf(self.t + 1.0)) / (self.t + 1.0)
        } else {
            self.inner + self.band(c)
        }
    }

    fn sample(&self, u: [f32; 2]) -> Vec3 {
        let want = u[0] * self.total;
        let (mut lo, mut hi) = (self.cos_f, 1.0_f32);
        for _ in 0..24 {
            let mid = 0.5 * (lo + hi);
            if self.cdf(mid) > want {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let theta = (0.5 * (lo + hi)).acos();
        let phi = std::f32::consts::TAU * u[1];
        Vec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        )
    }
}

fn main() {
    let mut rng = rng::Rng::new(7);
    let u: Vec<[f32; 2]> = (0..SAMPLES)
        .map(|_| [rng.unit_f32(), rng.unit_f32()])
        .collect();
    let mut out = vec![Emission::default(); SAMPLES];
    let mut naive_out = vec![Vec3::ZERO; SAMPLES];

    println!("| light | naive f32 bisection, ns | `sample_emission`, ns | `sample_emission_batch`, ns | batch / naive speed-up | build, ns |");
    println!("|---|---|---|---|---|---|");
    let spots = [
        (30.0, 45.0, 0.0),
        (30.0, 45.0, 7.3),
        (10.0, 60.0, 100.0),
        (0.01, 0.02, 10.0),
    ];
    let mut worst: f64 = f64::INFINITY;
    for (radius, falloff, t) in spots {
        let light = SpotLight::new(Vec3::ZERO, Vec3::Z, radius, falloff, t).unwrap();
        let naive = Naive::new(radius, falloff, t);
        let naive_ns = time(|| {
            for (u, o) in u.iter().zip(naive_out.iter_mut()) {
                *o = naive.sample(*u);
            }
            black_box(&naive_out);
        });
        let scalar_ns = time(|| {
            for (u, o) in u.iter().zip(out.iter_mut()) {
                *o = light.sample_emission(*u);
            }
            black_box(&out);
        });
        let batch_ns = time(|| {
            light.sample_emission_batch(&u, &mut out).unwrap();
            black_box(&out);
        });
        let build_ns = time(|| {
            for i in 0..SAMPLES / 64 {
                black_box(
                    SpotLight::new(Vec3::ZERO, Vec3::Z, radius, falloff, t + i as f32 * 1e-3)
                        .unwrap(),
                );
            }
        }) * 64.0;
        worst = worst.min(naive_ns / batch_ns);
        println!(
            "| spot {radius}°/{falloff}°, t = {t} | {naive_ns:.1} | {scalar_ns:.1} | {batch_ns:.1} | {:.1}× | {build_ns:.0} |",
            naive_ns / batch_ns
        );
    }
    let cylinder = CylinderLight::new(Vec3::ZERO, Vec3::Z, 0.75, 1.0, 7.3).unwrap();
    let batch_ns = time(|| {
        cylinder.sample_emission_batch(&u, &mut out).unwrap();
        black_box(&out);
    });
    println!("| cylinder 0.75/1, t = 7.3 | – | – | {batch_ns:.1} | – | – |");

    let light = SpotLight::new(Vec3::ZERO, Vec3::Z, 30.0, 45.0, 7.3).unwrap();
    let power_ns = time(|| {
        let mut sum = 0.0;
        for _ in 0..SAMPLES {
            sum += black_box(&light).power();
        }
        black_box(sum);
    });
    println!();
    println!("power(): {power_ns:.2} ns per call (target: under 50 ns)");
    println!("sample_emission_batch against the naive sampler: at least {worst:.1}× (target: 20×)");
}
