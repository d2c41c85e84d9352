//! The many-light sampler's speed on the plaza (`examples/common/plaza.rs`):
//! `sample_light_at` one point at a time and `sample_lights_at` over a
//! batch, `light_pmf_at`, at N = 16 384; and what building the tree costs
//! at N = 100 000, with the bytes it holds per light.
//!
//! ```sh
//! cargo bench --bench many_lights
//! ```
//!
//! Times are the best of several runs on one core; only ratios from one
//! run mean much on a shared machine.

#[path = "../examples/common/plaza.rs"]
mod plaza;
#[path = "../tests/common/rng.rs"]
mod rng;

use std::hint::black_box;
use std::time::{Duration, Instant};

use spotlight::glam::Vec3;
use spotlight::LightId;

/// The best of `runs` timings of `f`.
fn fastest(runs: usize, mut f: impl FnMut()) -> Duration {
    (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .min()
        .expect("at least one run")
}

fn ns_per(t: Duration, n: usize) -> f64 {
    t.as_secs_f64() * 1e9 / n as f64
}

fn main() {
    let n = 16_384;
    let lights = plaza::plaza(n, 0x91A2A);
    let set = plaza::light_set(&lights);
    let count = 1 << 16;
    let points: Vec<Vec3> = plaza::floor_points(n, count, 0x5EED)
        .into_iter()
        .map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32))
        .collect();
    let normals = vec![Vec3::Z; count];
    let mut rng = rng::Rng::new(0xD1CE);
    let us: Vec<f32> = (0..count).map(|_| rng.unit_f32()).collect();
    let mut out = vec![None; count];
    // Builds the tree.
    let _ = set.sample_light_at(points[0], normals[0], 0.5);

    let scalar = fastest(5, || {
        for ((p, n), u) in points.iter().zip(&normals).zip(&us) {
            black_box(set.sample_light_at(*p, *n, *u));
        }
    });
    let batch = fastest(5, || {
        set.sample_lights_at(&points, &normals, &us, &mut out)
            .expect("equal lengths");
        black_box(&out);
    });
    let picked: Vec<LightId> = out
        .iter()
        .map(|o| o.expect("the plaza lights every point").0)
        .collect();
    let pmf = fastest(5, || {
        for ((p, n), id) in points.iter().zip(&normals).zip(&picked) {
            black_box(set.light_pmf_at(*p, *n, *id));
        }
    });
    let (s, b) = (ns_per(scalar, count), ns_per(batch, count));
    println!("plaza, N = {n}, {count} floor points, one core:");
    println!("sample_light_at {s:.1} ns per sample; sample_lights_at {b:.1} ns ({:.2}x); light_pmf_at {:.1} ns", s / b, ns_per(pmf, count));

    let big = 100_000;
    let lights = plaza::plaza(big, 0xB16);
    let mut best = Duration::MAX;
    let mut bytes = (0, 0);
    for _ in 0..3 {
        let set = plaza::light_set(&lights);
        // The culling hierarchy first (shared with shade_points), then the
        // sampler's tree on it.
        let _ = set.lights_in_box(Vec3::ZERO, Vec3::ZERO);
        let before = set.memory_bytes();
        let start = Instant::now();
        let _ = black_box(set.sample_light_at(Vec3::new(1.0, 1.0, 0.0), Vec3::Z, 0.5));
        best = best.min(start.elapsed());
        bytes = (before, set.memory_bytes());
    }
    println!(
        "N = {big}: the sampler's tree built in {:.2} ms, {:.0} ns per light; {:.0} bytes per light ({:.0} with the rest of the set)",
        best.as_secs_f64() * 1e3,
        ns_per(best, big),
        (bytes.1 - bytes.0) as f64 / big as f64,
        bytes.1 as f64 / big as f64
    );
}
