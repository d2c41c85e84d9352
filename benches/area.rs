//! Throughput of an area light's `intensity_batch` with
//! `area_illumination`, beside the single light's, on the plane scene of
//! `benches/throughput.rs` (4096 points, half of them lit).
//!
//! Run: `cargo bench --bench area`. Group `area/4096`, throughput counted
//! in lightlet evaluations (points × lightlets), so that the area light's
//! number compares directly with the single light's (one lightlet):
//!
//! - `single/t=…`: `SpotLight::intensity_batch`;
//! - `area-5x5/t=…`: a 5 × 5 `AreaLight` of that spot (axes of length 2),
//!   `area_illumination` on, every lightlet on the batch kernel;
//! - `area-5x5-scalar/t=…`: the same light's scalar `intensity` loop.
//!
//! The target: `area-5x5` at least 0.7 × `single`, in lightlet
//! evaluations per second. Speed claims are ratios within one run.

mod common;

use std::hint::black_box;
use std::time::Duration;

use common::{plane_points, PLANE_FALLOFF, PLANE_LIGHT, PLANE_POINT_AT, PLANE_RADIUS};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use spotlight::glam::Vec3;
use spotlight::{AreaLight, SpotLight};

const N: usize = 4096;
const SIZE: u32 = 5;
const SEED: u64 = 0x5EED_0003;

fn area(c: &mut Criterion) {
    let p = plane_points(N, SEED);
    let points = p.points();
    let mut out = vec![0.0_f32; N];
    let mut g = c.benchmark_group(format!("area/{N}"));
    for t in [0.0_f32, 7.3] {
        let param = format!("t={t}");
        let spot = SpotLight::builder(
            Vec3::from_array(PLANE_LIGHT),
            Vec3::from_array(PLANE_POINT_AT),
        )
        .radius(PLANE_RADIUS)
        .falloff(PLANE_FALLOFF)
        .tightness(t)
        .build()
        .expect("a valid light");
        let grid = AreaLight::new(spot, Vec3::X * 2.0, Vec3::Z * 2.0, SIZE, SIZE)
            .expect("a valid grid")
            .area_illumination(true);
        g.throughput(Throughput::Elements(N as u64));
        g.bench_function(BenchmarkId::new("single", &param), |b| {
            b.iter(|| {
                spot.intensity_batch(
                    black_box(&p.xs),
                    black_box(&p.ys),
                    black_box(&p.zs),
                    &mut out,
                )
                .expect("equal lengths");
                black_box(&mut out);
            })
        });
        g.throughput(Throughput::Elements((N * grid.lightlet_count()) as u64));
        g.bench_function(BenchmarkId::new("area-5x5", &param), |b| {
            b.iter(|| {
                grid.intensity_batch(
                    black_box(&p.xs),
                    black_box(&p.ys),
                    black_box(&p.zs),
                    &mut out,
                )
                .expect("equal lengths");
                black_box(&mut out);
            })
        });
        g.bench_function(BenchmarkId::new("area-5x5-scalar", &param), |b| {
            b.iter(|| {
                for (o, &x) in out.iter_mut().zip(black_box(&points)) {
                    *o = grid.intensity(x);
                }
                black_box(&mut out);
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    targets = area
}
criterion_main!(benches);
