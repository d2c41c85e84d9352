//! Times the candidates at 4096 SoA points, best of many short samples,
//! the candidates interleaved round by round so machine noise hits all
//! alike. Usage: `bench-candidates [samples]`.

use bench_candidates::{
    multiversioned, multiversioned_avx2, plain, plane_points, pulp_kernel, pulp_kernel_v3, pulp_v3,
    std_arch_avx512, Consts,
};
use spotlight::glam::Vec3;
use spotlight::{Accuracy, Kernel, SpotLight};
use std::hint::black_box;
use std::time::Instant;

const N: usize = 4096;
const REPS: usize = 32; // kernel calls per sample: ~131k points

type Run<'a> = Box<dyn FnMut(&[f32], &[f32], &[f32], &mut [f32]) + 'a>;

fn main() {
    let samples: usize = std::env::args().nth(1).map_or(301, |s| s.parse().unwrap());
    let (loc, at) = ([0.0f32, 10.0, 0.0], [0.0f32, 0.0, 0.0]);
    let c = Consts::new(loc, at, 30.0, 45.0);

    let [xs, ys, zs] = plane_points(N);

    let arch = pulp::Arch::new();
    let arch_name = match arch {
        pulp::Arch::V4(_) => "V4 (AVX-512)",
        pulp::Arch::V3(_) => "V3 (AVX2+FMA)",
        _ => "Scalar",
    };
    let mut cands: Vec<(String, Run)> = vec![
        (
            "(c) plain scalar loop, no dispatch".into(),
            Box::new(|x, y, z, o| plain(&c, x, y, z, o)),
        ),
        (
            "(a) multiversion (avx512f / avx2+fma / base)".into(),
            Box::new(|x, y, z, o| multiversioned(&c, x, y, z, o)),
        ),
        (
            format!("(b) pulp Arch::dispatch -> {arch_name}"),
            Box::new(move |x, y, z, o| pulp_kernel(arch, &c, x, y, z, o)),
        ),
    ];
    cands.push((
        "(a') multiversion (avx2+fma / base)".into(),
        Box::new(|x, y, z, o| multiversioned_avx2(&c, x, y, z, o)),
    ));
    if let Some(v3) = pulp_v3() {
        cands.push((
            "(b') pulp pinned to V3 (AVX2+FMA)".into(),
            Box::new(move |x, y, z, o| pulp_kernel_v3(v3, &c, x, y, z, o)),
        ));
    }
    if let Some(f) = std_arch_avx512() {
        cands.push((
            "(e) std::arch AVX-512 by hand, minimal".into(),
            Box::new(move |x, y, z, o| f(&c, x, y, z, o)),
        ));
    }
    for accuracy in [Accuracy::Precise, Accuracy::Fast] {
        for k in Kernel::supported() {
            let light = SpotLight::builder(Vec3::from(loc), Vec3::from(at))
                .radius(30.0)
                .falloff(45.0)
                .kernel(k)
                .accuracy(accuracy)
                .build()
                .unwrap();
            cands.push((
                format!("(d) spotlight Kernel::{k:?}, {accuracy:?}"),
                Box::new(move |x, y, z, o| light.intensity_batch(x, y, z, o).unwrap()),
            ));
        }
    }

    // Agreement with the plain loop, and how many points are lit.
    let mut reference = vec![0.0f32; N];
    plain(&c, &xs, &ys, &zs, &mut reference);
    let lit = reference.iter().filter(|&&a| a > 0.0).count();
    println!("{N} points, {lit} with attenuation > 0; pulp Arch::new() = {arch_name}; {samples} samples of {REPS} calls each");
    let mut out = vec![0.0f32; N];
    let mut diffs = Vec::new();
    for (_, f) in cands.iter_mut() {
        out.fill(f32::NAN);
        f(&xs, &ys, &zs, &mut out);
        diffs.push(
            out.iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f32, f32::max),
        );
    }

    let mut best = vec![f64::INFINITY; cands.len()];
    for _ in 0..samples {
        for (i, (_, f)) in cands.iter_mut().enumerate() {
            let t = Instant::now();
            for _ in 0..REPS {
                f(
                    black_box(&xs),
                    black_box(&ys),
                    black_box(&zs),
                    black_box(&mut out),
                );
            }
            let ns = t.elapsed().as_nanos() as f64 / (REPS * N) as f64;
            best[i] = best[i].min(ns);
        }
    }
    println!("| candidate | ns/point (best) | speed-up vs (c) | max abs diff vs (c) |");
    println!("|---|---:|---:|---:|");
    for (i, (name, _)) in cands.iter().enumerate() {
        println!(
            "| {name} | {:.3} | {:.2}x | {:.1e} |",
            best[i],
            best[0] / best[i],
            diffs[i]
        );
    }
}
