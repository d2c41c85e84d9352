//! Same-run speed comparison of two builds of `spotlight`: the crate at a
//! base commit (`base`) and the working tree (`head`), linked into this one
//! binary side by side (the script renames the base's package version so
//! that cargo takes both). Every benchmark runs on both builds in turn,
//! round after round, on the same inputs, so the shared machine's noise
//! falls on both alike; only the ratios mean anything.
//!
//! Run it through `scripts/bench-compare.sh BASE [FILTER]`, which writes the
//! manifest, checks out BASE in a `git worktree` and builds this file.
//!
//! Output: one markdown row per benchmark with the median of the per-round
//! ratios head/base (below 1: head is faster), their spread (the lowest and
//! highest round), and each side's best time per element.

#[path = "../benches/common/floor.rs"]
mod floor;
#[path = "../tests/common/rng.rs"]
mod rng;

use std::hint::black_box;
use std::time::{Duration, Instant};

/// One benchmark: a closure that does a fixed amount of work on
/// `elements` items (points, samples).
struct Bench {
    name: String,
    elements: usize,
    run: Box<dyn FnMut()>,
}

/// Points in structure-of-arrays form.
#[derive(Clone, Default)]
struct Soa {
    xs: Vec<f32>,
    ys: Vec<f32>,
    zs: Vec<f32>,
}

/// The benches' plane scene (`benches/common/mod.rs`): a light 10 above
/// the plane y = 0 pointing straight down, a band from 30° to 45°, and
/// points uniform on a 25 × 25 square, about half of them lit.
const PLANE_LIGHT: [f32; 3] = [0.0, 10.0, 0.0];
const PLANE_RADIUS: f32 = 30.0;
const PLANE_FALLOFF: f32 = 45.0;
const PLANE_HALF_SIDE: f64 = 12.5;
const BATCH: usize = 4096;
const STREAM: usize = 4 << 20;
const SEED: u64 = 0x5EED_0003;

fn plane_points(n: usize) -> Soa {
    let mut rng = rng::Rng::new(SEED);
    let mut soa = Soa::default();
    for _ in 0..n {
        soa.xs
            .push(rng.uniform(-PLANE_HALF_SIDE, PLANE_HALF_SIDE) as f32);
        soa.ys.push(0.0);
        soa.zs
            .push(rng.uniform(-PLANE_HALF_SIDE, PLANE_HALF_SIDE) as f32);
    }
    soa
}

/// The suite, written once and compiled against each build.
macro_rules! suite {
    ($side:ident) => {
        mod $side {
            use super::{black_box, plane_points, Bench, Soa};
            use super::{BATCH, PLANE_FALLOFF, PLANE_LIGHT, PLANE_RADIUS, STREAM};
            use $side::glam::Vec3;
            use $side::{Accuracy, Attenuation, CylinderLight, Kernel, PointLight, SpotLight};

            const TIGHTNESS: [f32; 3] = [0.0, 7.3, 10.0];
            const TIERS: [(Accuracy, &str); 2] =
                [(Accuracy::Precise, "precise"), (Accuracy::Fast, "fast")];

            fn spot(kernel: Kernel, accuracy: Accuracy, tightness: f32) -> SpotLight {
                SpotLight::builder(Vec3::from_array(PLANE_LIGHT), Vec3::ZERO)
                    .radius(PLANE_RADIUS)
                    .falloff(PLANE_FALLOFF)
                    .tightness(tightness)
                    .accuracy(accuracy)
                    .kernel(kernel)
                    .build()
                    .expect("a valid light")
            }

            /// A batch benchmark of `light` over `points`.
            fn batch<L>(name: String, light: L, points: Soa) -> Bench
            where
                L: Attenuation<Real = f32, Point = Vec3> + 'static,
            {
                let mut out = vec![0.0_f32; points.xs.len()];
                Bench {
                    name,
                    elements: points.xs.len(),
                    run: Box::new(move || {
                        let p = black_box(&points);
                        light
                            .intensity_batch(&p.xs, &p.ys, &p.zs, &mut out)
                            .expect("equal lengths");
                        black_box(&out);
                    }),
                }
            }

            pub fn benches() -> Vec<Bench> {
                let mut v = Vec::new();
                let plane = plane_points(BATCH);
                let kernels: Vec<Kernel> = Kernel::supported().collect();
                for (accuracy, tier) in TIERS {
                    for t in TIGHTNESS {
                        let light = spot(Kernel::best(), accuracy, t);
                        let points: Vec<Vec3> = (0..BATCH)
                            .map(|i| Vec3::new(plane.xs[i], plane.ys[i], plane.zs[i]))
                            .collect();
                        v.push(Bench {
                            name: format!("spot/scalar/{tier}/t{t}"),
                            elements: BATCH,
                            run: Box::new(move || {
                                let mut sum = 0.0;
                                for &p in black_box(&points) {
                                    sum += light.intensity(p);
                                }
                                black_box(sum);
                            }),
                        });
                        for &k in &kernels {
                            v.push(batch(
                                format!("spot/batch/{k:?}/{tier}/t{t}"),
                                spot(k, accuracy, t),
                                plane.clone(),
                            ));
                        }
                    }
                }
                v.push(batch(
                    "spot/stream/precise/t7.3".into(),
                    spot(Kernel::best(), Accuracy::Precise, 7.3),
                    plane_points(STREAM),
                ));
                let faded = SpotLight::builder(Vec3::from_array(PLANE_LIGHT), Vec3::ZERO)
                    .radius(PLANE_RADIUS)
                    .falloff(PLANE_FALLOFF)
                    .tightness(7.3)
                    .fade(8.0, 2.0)
                    .build()
                    .expect("a valid light");
                v.push(batch("spot/batch/fade/t7.3".into(), faded, plane.clone()));
                let cylinder = CylinderLight::builder(Vec3::from_array(PLANE_LIGHT), Vec3::ZERO)
                    .radius(4.0)
                    .falloff(8.0)
                    .tightness(1.5)
                    .build()
                    .expect("a valid light");
                v.push(batch("cylinder/batch/t1.5".into(), cylinder, plane.clone()));
                let point = PointLight::builder(Vec3::from_array(PLANE_LIGHT))
                    .fade(8.0, 2.0)
                    .build()
                    .expect("a valid light");
                v.push(batch("point/batch/fade".into(), point, plane.clone()));
                compat(&mut v, &plane);
                scene(&mut v);
                v
            }

            /// `shade_points` over a 512 × 512 floor (in 16 × 16 tiles or
            /// in scanline order) under `n` spot lights on a grid at
            /// height 10 pointing down, each floor point reached by about
            /// 4 of them (the stage of `benches/scene.rs`, with the
            /// footprint from the grid's spacing alone), for `n` = 64 and
            /// 16 384: the growth with `n` is the culling's looseness.
            fn scene(v: &mut Vec<Bench>) {
                use $side::{LightSet, SpotLight};
                const SIDE: usize = 512;
                const SIZE: f32 = 256.0;
                for n in [64usize, 16384] {
                    let grid = (n as f64).sqrt() as usize;
                    let spacing = SIZE / grid as f32;
                    let footprint = spacing * (4.0 / std::f32::consts::PI).sqrt();
                    let falloff = (footprint / 10.0).atan().to_degrees();
                    let mut set = LightSet::new();
                    for j in 0..grid {
                        for i in 0..grid {
                            let (x, y) = ((i as f32 + 0.5) * spacing, (j as f32 + 0.5) * spacing);
                            let mut b =
                                SpotLight::builder(Vec3::new(x, y, 10.0), Vec3::new(x, y, 0.0))
                                    .radius(0.5 * falloff)
                                    .falloff(falloff)
                                    .tightness(if (i + j) % 2 == 0 { 0.0 } else { 7.3 });
                            if j % 2 == 0 {
                                b = b.fade(10.0, 2.0);
                            }
                            set.push(b.build().expect("a valid light"), Vec3::ONE)
                                .expect("a valid colour");
                        }
                    }
                    let set = std::rc::Rc::new(set);
                    for (order, tile) in [("tiles", 16), ("scanlines", SIDE)] {
                        let points: Vec<Vec3> =
                            super::floor::floor_points(SIDE, tile, 0.0, SIZE / SIDE as f32)
                                .into_iter()
                                .map(Vec3::from_array)
                                .collect();
                        let normals = vec![Vec3::Z; points.len()];
                        let mut out = vec![Vec3::ZERO; points.len()];
                        let set = set.clone();
                        v.push(Bench {
                            name: format!("scene/{SIDE}/{order}/N{n}"),
                            elements: points.len(),
                            run: Box::new(move || {
                                set.shade_points(black_box(&points), &normals, &mut out)
                                    .expect("equal lengths");
                                black_box(&out);
                            }),
                        });
                    }
                }
            }

            #[cfg(feature = "compat")]
            fn compat(v: &mut Vec<Bench>, plane: &Soa) {
                use $side::compat::{CyclesSpot, MitsubaSpot};
                let l = Vec3::from_array(PLANE_LIGHT);
                let (inner, outer) = (PLANE_RADIUS, PLANE_FALLOFF);
                let mitsuba = MitsubaSpot::new(l, Vec3::ZERO, outer, inner).expect("valid");
                v.push(batch("compat/mitsuba".into(), mitsuba, plane.clone()));
                let cycles =
                    CyclesSpot::new(l, Vec3::ZERO, 2.0 * outer.to_radians(), 1.0 - inner / outer)
                        .expect("valid");
                v.push(batch("compat/cycles".into(), cycles, plane.clone()));
            }

            #[cfg(not(feature = "compat"))]
            fn compat(_: &mut Vec<Bench>, _: &Soa) {}
        }
    };
}

suite!(base);
suite!(head);

/// Rounds, and per round and side the best of this many calls, each
/// batch of calls at least [`MIN_SAMPLE`] long.
const ROUNDS: usize = 15;
const SAMPLES: usize = 5;
const MIN_SAMPLE: Duration = Duration::from_millis(2);

/// Calls per sample, so that a sample lasts at least [`MIN_SAMPLE`].
fn calls_per_sample(run: &mut dyn FnMut()) -> u32 {
    let mut calls = 1;
    loop {
        let t = Instant::now();
        for _ in 0..calls {
            run();
        }
        if t.elapsed() >= MIN_SAMPLE || calls >= 1 << 20 {
            return calls;
        }
        calls *= 2;
    }
}

/// The best time of one call, in seconds, over [`SAMPLES`] samples.
fn best(run: &mut dyn FnMut(), calls: u32) -> f64 {
    (0..SAMPLES)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..calls {
                run();
            }
            t.elapsed().as_secs_f64() / f64::from(calls)
        })
        .fold(f64::INFINITY, f64::min)
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    if n % 2 == 1 {
        xs[n / 2]
    } else {
        0.5 * (xs[n / 2 - 1] + xs[n / 2])
    }
}

fn main() {
    let filter = std::env::args().nth(1).unwrap_or_default();
    let keep = |b: &Bench| b.name.contains(&filter);
    let mut base: Vec<Bench> = base::benches().into_iter().filter(keep).collect();
    let mut head: Vec<Bench> = head::benches().into_iter().filter(keep).collect();
    println!(
        "| benchmark | head/base (median of {ROUNDS} rounds) | spread | base ns/elem | head ns/elem |"
    );
    println!("|---|---:|---:|---:|---:|");
    for b in &mut base {
        let Some(h) = head.iter_mut().find(|h| h.name == b.name) else {
            println!("| {} | (not in head) | | | |", b.name);
            continue;
        };
        let calls = calls_per_sample(&mut b.run).max(calls_per_sample(&mut h.run));
        let (mut tb, mut th, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
        for round in 0..ROUNDS {
            // Alternate which side goes first, so that neither always
            // runs on a warmer cache or a quieter moment.
            let (x, y) = if round % 2 == 0 {
                let x = best(&mut b.run, calls);
                (x, best(&mut h.run, calls))
            } else {
                let y = best(&mut h.run, calls);
                (best(&mut b.run, calls), y)
            };
            tb.push(x);
            th.push(y);
            ratios.push(y / x);
        }
        let lo = ratios.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ratios.iter().copied().fold(0.0, f64::max);
        let per =
            |t: &[f64]| t.iter().copied().fold(f64::INFINITY, f64::min) * 1e9 / b.elements as f64;
        println!(
            "| {} | {:.3} | {:.3}–{:.3} | {:.3} | {:.3} |",
            b.name,
            median(ratios),
            lo,
            hi,
            per(&tb),
            per(&th)
        );
    }
    for h in &head {
        if !base.iter().any(|b| b.name == h.name) {
            println!("| {} | (not in base) | | | |", h.name);
        }
    }
}
