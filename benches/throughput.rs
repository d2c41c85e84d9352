//! Throughput of the spotlight's evaluation paths, beside the naive
//! baselines of `common/mod.rs`.
//!
//! Run: `cargo bench --bench throughput` (add a filter after `--`, e.g.
//! `-- batch/4096`). Groups:
//!
//! - `batch/{64,4096,1048576}`: `intensity_batch` for every supported
//!   kernel × tier × tightness {0, 7.3, 10} on the plane scene (smooth band
//!   30°–45°, about half the points lit), beside naive f64 and naive f32.
//! - `scalar/4096`: the scalar `intensity` loop against the naive loops.
//! - `layouts/4096`: `intensity_points` (AoS) and `intensity_cos_batch`
//!   against `intensity_batch`.
//! - `near90/4096`: every point at 89.99° from the axis against the plane
//!   scene, with tightness 100 (the `exp2`/`log2` path) and 50 (the
//!   multiply chain): a slowdown here would mean subnormals.
//! - `stream/4194304`: 4M points streamed from memory (64 MiB, more than
//!   the last-level cache) against the plain read-three-write-one loop.
//!
//! Speed claims are ratios within one run; the machine is shared.

mod common;

use std::hint::black_box;
use std::time::Duration;

use common::{
    plain_loop, plane_points, points_at_angle, NaiveF32, NaiveF64, Soa, PLANE_FALLOFF, PLANE_LIGHT,
    PLANE_POINT_AT, PLANE_RADIUS,
};
use criterion::{
    criterion_group, criterion_main, BenchmarkId, Criterion, SamplingMode, Throughput,
};
use spotlight::glam::Vec3;
use spotlight::{Accuracy, Kernel, SpotLight};

/// The batch sizes of the issue.
const SIZES: [usize; 3] = [64, 4096, 1 << 20];
/// No power, a real power, an integer power.
const TIGHTNESS: [f32; 3] = [0.0, 7.3, 10.0];
const TIERS: [Accuracy; 2] = [Accuracy::Precise, Accuracy::Fast];
/// The streaming size of the issue: 4M points, 64 MiB of input and output.
const STREAM: usize = 4 << 20;
const SEED: u64 = 0x5EED_0003;

fn plane_light(kernel: Kernel, accuracy: Accuracy, tightness: f32) -> SpotLight {
    spot(kernel, accuracy, PLANE_RADIUS, PLANE_FALLOFF, tightness)
}

fn spot(kernel: Kernel, accuracy: Accuracy, radius: f32, falloff: f32, t: f32) -> SpotLight {
    SpotLight::builder(
        Vec3::from_array(PLANE_LIGHT),
        Vec3::from_array(PLANE_POINT_AT),
    )
    .radius(radius)
    .falloff(falloff)
    .tightness(t)
    .accuracy(accuracy)
    .kernel(kernel)
    .build()
    .expect("a valid light on a supported kernel")
}

fn naive_f64(t: f32) -> NaiveF64 {
    NaiveF64::new(PLANE_LIGHT, PLANE_POINT_AT, PLANE_RADIUS, PLANE_FALLOFF, t)
}

fn naive_f32(t: f32) -> NaiveF32 {
    NaiveF32::new(PLANE_LIGHT, PLANE_POINT_AT, PLANE_RADIUS, PLANE_FALLOFF, t)
}

fn run_batch(light: &SpotLight, p: &Soa, out: &mut [f32]) {
    light
        .intensity_batch(black_box(&p.xs), black_box(&p.ys), black_box(&p.zs), out)
        .expect("equal lengths");
    black_box(out);
}

fn batch(c: &mut Criterion) {
    for n in SIZES {
        let p = plane_points(n, SEED);
        let mut out = vec![0.0_f32; n];
        let mut g = c.benchmark_group(format!("batch/{n}"));
        g.throughput(Throughput::Elements(n as u64));
        if n >= 1 << 20 {
            g.sampling_mode(SamplingMode::Flat);
        }
        for t in TIGHTNESS {
            let param = format!("t={t}");
            for kernel in Kernel::supported() {
                for accuracy in TIERS {
                    let light = plane_light(kernel, accuracy, t);
                    let id = BenchmarkId::new(format!("{kernel:?}-{accuracy:?}"), &param);
                    g.bench_function(id, |b| b.iter(|| run_batch(&light, &p, &mut out)));
                }
            }
            let naive = naive_f64(t);
            g.bench_function(BenchmarkId::new("naive-f64", &param), |b| {
                b.iter(|| {
                    naive.batch(
                        black_box(&p.xs),
                        black_box(&p.ys),
                        black_box(&p.zs),
                        &mut out,
                    );
                    black_box(&mut out);
                })
            });
            let naive = naive_f32(t);
            g.bench_function(BenchmarkId::new("naive-f32-glam", &param), |b| {
                b.iter(|| {
                    naive.batch(
                        black_box(&p.xs),
                        black_box(&p.ys),
                        black_box(&p.zs),
                        &mut out,
                    );
                    black_box(&mut out);
                })
            });
        }
        g.finish();
    }
}

fn scalar(c: &mut Criterion) {
    let n = 4096;
    let p = plane_points(n, SEED);
    let points = p.points();
    let mut out = vec![0.0_f32; n];
    let mut g = c.benchmark_group(format!("scalar/{n}"));
    g.throughput(Throughput::Elements(n as u64));
    for t in TIGHTNESS {
        let param = format!("t={t}");
        for accuracy in TIERS {
            let light = plane_light(Kernel::best(), accuracy, t);
            g.bench_function(
                BenchmarkId::new(format!("intensity-{accuracy:?}"), &param),
                |b| {
                    b.iter(|| {
                        for (o, &x) in out.iter_mut().zip(black_box(&points)) {
                            *o = light.intensity(x);
                        }
                        black_box(&mut out);
                    })
                },
            );
        }
        let naive = naive_f64(t);
        g.bench_function(BenchmarkId::new("naive-f64", &param), |b| {
            b.iter(|| {
                for (o, x) in out.iter_mut().zip(black_box(&points)) {
                    *o = naive.at(x.to_array().map(f64::from)) as f32;
                }
                black_box(&mut out);
            })
        });
        let naive = naive_f32(t);
        g.bench_function(BenchmarkId::new("naive-f32-glam", &param), |b| {
            b.iter(|| {
                for (o, &x) in out.iter_mut().zip(black_box(&points)) {
                    *o = naive.at(x);
                }
                black_box(&mut out);
            })
        });
    }
    g.finish();
}

fn layouts(c: &mut Criterion) {
    let n = 4096;
    let p = plane_points(n, SEED);
    let points = p.points();
    let axis = (Vec3::from_array(PLANE_POINT_AT) - Vec3::from_array(PLANE_LIGHT)).normalize();
    let cosines: Vec<f32> = points
        .iter()
        .map(|&x| (x - Vec3::from_array(PLANE_LIGHT)).normalize().dot(axis))
        .collect();
    let mut out = vec![0.0_f32; n];
    let mut g = c.benchmark_group(format!("layouts/{n}"));
    g.throughput(Throughput::Elements(n as u64));
    let t = 7.3;
    for accuracy in TIERS {
        let light = plane_light(Kernel::best(), accuracy, t);
        let param = format!("{accuracy:?}-t={t}");
        g.bench_function(BenchmarkId::new("soa-batch", &param), |b| {
            b.iter(|| run_batch(&light, &p, &mut out))
        });
        g.bench_function(BenchmarkId::new("aos-points", &param), |b| {
            b.iter(|| {
                light
                    .intensity_points(black_box(&points), &mut out)
                    .expect("equal lengths");
                black_box(&mut out);
            })
        });
        g.bench_function(BenchmarkId::new("cos-batch", &param), |b| {
            b.iter(|| {
                light
                    .intensity_cos_batch(black_box(&cosines), &mut out)
                    .expect("equal lengths");
                black_box(&mut out);
            })
        });
    }
    g.finish();
}

/// Tightness 100 (`exp2`/`log2`) and 50 (multiply chain), radius 95° (no
/// band), at 89.99° where `cos^t` is far below the smallest normal float,
/// against the same lights on the plane scene.
fn near_90(c: &mut Criterion) {
    let n = 4096;
    let usual = plane_points(n, SEED);
    let grazing = points_at_angle(n, 89.99, SEED);
    let mut out = vec![0.0_f32; n];
    let mut g = c.benchmark_group(format!("near90/{n}"));
    g.throughput(Throughput::Elements(n as u64));
    for t in [100.0, 50.0] {
        for accuracy in TIERS {
            let light = spot(Kernel::best(), accuracy, 95.0, 95.0, t);
            for (name, p) in [("usual", &usual), ("at-89.99deg", &grazing)] {
                let id = BenchmarkId::new(name, format!("{accuracy:?}-t={t}"));
                g.bench_function(id, |b| b.iter(|| run_batch(&light, p, &mut out)));
            }
        }
    }
    g.finish();
}

fn stream(c: &mut Criterion) {
    let p = plane_points(STREAM, SEED);
    let mut out = vec![0.0_f32; STREAM];
    let mut g = c.benchmark_group(format!("stream/{STREAM}"));
    g.throughput(Throughput::Elements(STREAM as u64));
    g.sampling_mode(SamplingMode::Flat);
    g.bench_function("plain-loop", |b| {
        b.iter(|| {
            plain_loop(
                black_box(&p.xs),
                black_box(&p.ys),
                black_box(&p.zs),
                &mut out,
            );
            black_box(&mut out);
        })
    });
    for (accuracy, t) in [
        (Accuracy::Precise, 0.0),
        (Accuracy::Precise, 7.3),
        (Accuracy::Fast, 7.3),
        (Accuracy::Precise, 10.0),
    ] {
        let light = plane_light(Kernel::best(), accuracy, t);
        let id = BenchmarkId::new(
            format!("{:?}-{accuracy:?}", Kernel::best()),
            format!("t={t}"),
        );
        g.bench_function(id, |b| b.iter(|| run_batch(&light, &p, &mut out)));
    }
    g.finish();
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20)
}

criterion_group! {
    name = benches;
    config = config();
    targets = batch, scalar, layouts, near_90, stream
}
criterion_main!(benches);
