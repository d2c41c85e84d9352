//! Scenes of many lights: `LightSet::shade_points` against the all-pairs
//! loop, on the "stage" (a 1024 × 1024 floor under a grid of N
//! spot lights pointing down, each floor point reached by about 4) and on
//! 10 000 point lights with fade at a cutoff of 1/1024. Prints a markdown
//! table and the speed targets as ratios measured in this run
//! (informational: nothing here asserts on timing).
//!
//! Run: `cargo bench --bench scene --features rayon` (without the feature
//! the parallel rows are left out).
//!
//! - All-pairs: every light's `intensity_batch` over every point (the
//!   issue's baseline; it leaves out the `N·L` sum, so it is the cheaper
//!   side). Timed on a sub-floor of [`SUB_FLOOR`] points and scaled per
//!   point.
//! - Culling: `shade_points`'s culling alone (`culling_only`: the boxes,
//!   the hierarchy queries and the per-tile tests), as a share of the
//!   shading time.
//! - Lights per point: lights with a nonzero attenuation, averaged over
//!   the floor.

#[path = "common/floor.rs"]
mod floor;

use std::hint::black_box;
use std::time::{Duration, Instant};

use spotlight::glam::Vec3;
use spotlight::{LightSet, PointLight, SpotLight};

/// Floor points per side, and the floor's size in scene units.
const FLOOR: usize = 1024;
const FLOOR_SIZE: f32 = 256.0;
/// Points of one shading tile (as `shade_points` groups them), and the
/// side of the square of floor points the bench lays out as one tile.
const TILE: usize = 256;
const TILE_SIDE: usize = 16;
/// The all-pairs loop runs on this many points (a square of the floor's
/// middle) and is scaled per point.
const SUB_FLOOR: usize = 64 * 64;
/// The lights' height, as the issue sets it.
const HEIGHT: f32 = 10.0;
/// Lights that reach a floor point, on average: the footprint of each
/// light's falloff cone is this many grid cells.
const REACHING: f32 = 4.0;
/// Timing: the fastest of this many runs (the machine is shared).
const RUNS: usize = 7;
#[cfg(feature = "rayon")]
const STREAM_POINTS: usize = 4 << 20;

/// The floor's points, tile by tile (16 × 16 points a tile, so that each
/// run of 256 consecutive points is a square of floor).
fn floor(side: usize, origin: f32, spacing: f32) -> Vec<Vec3> {
    floor_in_tiles(side, TILE_SIDE, origin, spacing)
}

/// The floor's points in tiles of `tile × tile` points (`tile == side`:
/// scanline order).
fn floor_in_tiles(side: usize, tile: usize, origin: f32, spacing: f32) -> Vec<Vec3> {
    floor::floor_points(side, tile, origin, spacing)
        .into_iter()
        .map(Vec3::from_array)
        .collect()
}

/// The stage: `n` spot lights on a square grid at height 10 pointing
/// straight down, falloff so that each floor point is reached by about
/// [`REACHING`] of them, radius half the falloff; half with tightness 0
/// and half 7.3 (a checkerboard), half with a fade (every other row).
fn stage(n: usize) -> LightSet {
    let side = (n as f64).sqrt().round() as usize;
    assert_eq!(side * side, n);
    let spacing = FLOOR_SIZE / side as f32;
    let footprint = footprint_radius(side, spacing);
    let falloff = (footprint / HEIGHT).atan().to_degrees();
    let mut set = LightSet::new();
    for j in 0..side {
        for i in 0..side {
            let x = (i as f32 + 0.5) * spacing;
            let y = (j as f32 + 0.5) * spacing;
            let tightness = if (i + j) % 2 == 0 { 0.0 } else { 7.3 };
            let mut b = SpotLight::builder(Vec3::new(x, y, HEIGHT), Vec3::new(x, y, 0.0))
                .radius(falloff * 0.5)
                .falloff(falloff)
                .tightness(tightness);
            if j % 2 == 0 {
                b = b.fade(HEIGHT, 2.0);
            }
            let color = Vec3::new(
                0.2 + 0.8 * (i % 3) as f32 / 2.0,
                0.5,
                0.2 + 0.8 * (j % 3) as f32 / 2.0,
            );
            set.push(b.build().unwrap(), color).unwrap();
        }
    }
    set
}

/// The radius of the lit disc under each light of a `side × side` grid
/// (lights at the cells' centres) for which a floor point is reached by
/// [`REACHING`] lights on average, the floor's edges included (away from
/// them it is `π r² = REACHING · spacing²`; near them fewer lights reach,
/// so small grids need wider cones): a bisection over every other floor
/// point.
fn footprint_radius(side: usize, spacing: f32) -> f32 {
    // Every other floor point in each axis.
    let samples = FLOOR / 2;
    let mean = |r: f32| {
        let mut count = 0usize;
        for sy in 0..samples {
            for sx in 0..samples {
                let x = (2.0 * sx as f32 + 0.5) * FLOOR_SIZE / FLOOR as f32;
                let y = (2.0 * sy as f32 + 0.5) * FLOOR_SIZE / FLOOR as f32;
                // Only the lights within r in both axes can count.
                let cells = |c: f32| {
                    let lo = ((c - r) / spacing - 0.5).ceil().max(0.0) as usize;
                    let hi = ((c + r) / spacing - 0.5)
                        .floor()
                        .min(side as f32 - 1.0)
                        .max(-1.0) as isize;
                    (lo, hi)
                };
                let ((ix0, ix1), (iy0, iy1)) = (cells(x), cells(y));
                for iy in iy0 as isize..=iy1 {
                    for ix in ix0 as isize..=ix1 {
                        let lx = (ix as f32 + 0.5) * spacing;
                        let ly = (iy as f32 + 0.5) * spacing;
                        if (lx - x).powi(2) + (ly - y).powi(2) < r * r {
                            count += 1;
                        }
                    }
                }
            }
        }
        count as f32 / (samples * samples) as f32
    };
    let (mut lo, mut hi) = (0.0, 4.0 * spacing);
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if mean(mid) < REACHING {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// 10 000 point lights at height 1 over the floor, fade power 2, at a
/// cutoff of 1/1024; the fade distance makes the reach (where the fade
/// falls below the cutoff, `D0 · √2047`) about 4 units.
fn point_lights() -> LightSet {
    let mut set = LightSet::with_cutoff(1.0 / 1024.0).unwrap();
    let mut state = 0x5EED_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f32 / (1u64 << 24) as f32
    };
    for _ in 0..10_000 {
        let p = Vec3::new(next() * FLOOR_SIZE, next() * FLOOR_SIZE, 1.0);
        let light = PointLight::builder(p).fade(0.09, 2.0).build().unwrap();
        set.push(light, Vec3::splat(0.5)).unwrap();
    }
    set
}

/// The fastest of [`RUNS`] runs of `f`.
fn fastest(mut f: impl FnMut()) -> Duration {
    (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .min()
        .unwrap()
}

fn ns_per(d: Duration, points: usize) -> f64 {
    d.as_secs_f64() * 1e9 / points as f64
}

struct Row {
    name: String,
    lights: usize,
    per_point: f64,
    ns: f64,
    all_pairs_ns: f64,
    cull_share: f64,
    par_ratio: Option<f64>,
}

fn measure(name: &str, set: &LightSet, points: &[Vec3], normals: &[Vec3]) -> Row {
    let mut out = vec![Vec3::ZERO; points.len()];
    // Build the hierarchy outside the timing.
    set.shade_points(&points[..1], &normals[..1], &mut out[..1])
        .unwrap();
    let shade = fastest(|| set.shade_points(points, normals, &mut out).unwrap());
    black_box(&out);

    // Culling alone: what shade_points does to find each tile's lights
    // (the group and tile boxes, the queries, the per-tile tests).
    let cull = fastest(|| {
        black_box(set.culling_only(points));
    });

    // All pairs on the middle of the floor: every light over every point.
    let start = points.len() / 2 - SUB_FLOOR / 2;
    let sub = &points[start..start + SUB_FLOOR];
    let xs: Vec<f32> = sub.iter().map(|p| p.x).collect();
    let ys: Vec<f32> = sub.iter().map(|p| p.y).collect();
    let zs: Vec<f32> = sub.iter().map(|p| p.z).collect();
    let mut a = vec![0.0; SUB_FLOOR];
    let lights: Vec<_> = set.iter().map(|(_, light)| *light).collect();
    let all_pairs = fastest(|| {
        for light in &lights {
            spotlight::Attenuation::intensity_batch(light, &xs, &ys, &zs, &mut a).unwrap();
            black_box(&a);
        }
    });

    // Lights per point, over the whole floor: the attenuations at least
    // the cutoff (above 0 for a cutoff of 0), as `visit_tile` hands them
    // over tile by tile.
    let cutoff = set.cutoff();
    let mut lit = 0usize;
    for tile in points.chunks(TILE) {
        set.visit_tile(tile, |r| {
            lit += r
                .attenuation
                .iter()
                .filter(|&&x| x > 0.0 && x >= cutoff)
                .count();
        });
    }

    #[cfg(feature = "rayon")]
    let par_ratio = {
        let par = fastest(|| set.par_shade_points(points, normals, &mut out).unwrap());
        Some(shade.as_secs_f64() / par.as_secs_f64())
    };
    #[cfg(not(feature = "rayon"))]
    let par_ratio = None;

    Row {
        name: name.to_string(),
        lights: set.len(),
        per_point: lit as f64 / points.len() as f64,
        ns: ns_per(shade, points.len()),
        all_pairs_ns: ns_per(all_pairs, SUB_FLOOR),
        cull_share: cull.as_secs_f64() / shade.as_secs_f64(),
        par_ratio,
    }
}

fn main() {
    let spacing = FLOOR_SIZE / FLOOR as f32;
    let points = floor(FLOOR, 0.0, spacing);
    let normals = vec![Vec3::Z; points.len()];
    let mut rows = Vec::new();
    // `SPOTLIGHT_SCENE_GROWTH=1` measures only the growth with N.
    if std::env::var_os("SPOTLIGHT_SCENE_GROWTH").is_some() {
        growth();
        return;
    }
    // `SPOTLIGHT_SCENE_N=1024` measures one stage only (for profiling).
    if let Some(n) = std::env::var("SPOTLIGHT_SCENE_N")
        .ok()
        .and_then(|v| v.parse().ok())
    {
        let r = measure(&format!("stage, N = {n}"), &stage(n), &points, &normals);
        println!(
            "N = {n}: {:.2} lights per point, {:.2} ns per point, all-pairs {:.1}, culling {:.1}%",
            r.per_point,
            r.ns,
            r.all_pairs_ns,
            100.0 * r.cull_share
        );
        return;
    }
    for n in [64, 1024, 16_384] {
        let set = stage(n);
        rows.push(measure(&format!("stage, N = {n}"), &set, &points, &normals));
        eprintln!("measured N = {n}");
    }
    rows.push(measure(
        "10 000 point lights, fade, cutoff 1/1024",
        &point_lights(),
        &points,
        &normals,
    ));

    println!("| scene | lights | lights per point | ns per point | all-pairs ns per point | speed-up | culling share | par_shade_points speed-up |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    for r in &rows {
        let par = r.par_ratio.map_or("-".to_string(), |x| format!("{x:.2}×"));
        println!(
            "| {} | {} | {:.2} | {:.2} | {:.1} | {:.0}× | {:.1}% | {} |",
            r.name,
            r.lights,
            r.per_point,
            r.ns,
            r.all_pairs_ns,
            r.all_pairs_ns / r.ns,
            100.0 * r.cull_share,
            par
        );
    }

    let big = &rows[2];
    let small = &rows[0];
    println!();
    println!("Targets (ratios from this run):");
    println!(
        "- shade_points at N = 16384 vs all-pairs: {:.0}× (target >= 200×)",
        big.all_pairs_ns / big.ns
    );
    println!(
        "- time per point, N = 16384 over N = 64: {:.2} (target <= 2)",
        big.ns / small.ns
    );
    println!(
        "- culling share at N = 16384: {:.1}% (target <= 25%)",
        100.0 * big.cull_share
    );
    if let Some(p) = big.par_ratio {
        println!("- par_shade_points over shade_points at N = 16384: {p:.2}× (target >= 1.8×)");
    }
    growth();
    build_cost();
    #[cfg(feature = "rayon")]
    stream();
}

/// How `shade_points`'s cost per point grows with the number of lights
/// when each floor point is reached by the same number of them (the
/// stage at N = 64 and N = 16 384): as the lights get narrower, more of
/// those a tile touches light only a small part of it. On floors of
/// 512² and 1024² points, in 16 × 16 tiles and in scanline order, the
/// ratio of the ns per point at N = 16 384 to those at N = 64 (issue 18's
/// target: at most 2×).
fn growth() {
    println!("| floor | order | ns per point, N = 64 | N = 16 384 | growth |");
    println!("|---|---|---:|---:|---:|");
    let stages = [stage(64), stage(16_384)];
    for side in [512, 1024] {
        let spacing = FLOOR_SIZE / side as f32;
        for (order, tile) in [("16 × 16 tiles", TILE_SIDE), ("scanlines", side)] {
            let points = floor_in_tiles(side, tile, 0.0, spacing);
            let normals = vec![Vec3::Z; points.len()];
            let mut out = vec![Vec3::ZERO; points.len()];
            let ns = stages.each_ref().map(|set| {
                set.shade_points(&points[..1], &normals[..1], &mut out[..1])
                    .unwrap();
                let t = fastest(|| set.shade_points(&points, &normals, &mut out).unwrap());
                ns_per(t, points.len())
            });
            println!(
                "| {side}² | {order} | {:.1} | {:.1} | {:.2}× |",
                ns[0],
                ns[1],
                ns[1] / ns[0]
            );
        }
    }
}

/// What building a set of 100 000 lights costs: the pushes (each works
/// out its light's reach) and the hierarchy (built by the first query),
/// and the bytes held per light. The lights are spots of the stage's kind
/// on a 316 × 316 grid, pushed in a shuffled order, at a cutoff of 1/1024
/// (which makes each push bisect for its cone's edge).
fn build_cost() {
    const LIGHTS: usize = 100_000;
    let side = 317;
    let mut order: Vec<usize> = (0..side * side).collect();
    let mut state = 0x00DD_BA11_u64;
    for i in (1..order.len()).rev() {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        order.swap(i, (state % (i as u64 + 1)) as usize);
    }
    let lights: Vec<SpotLight> = order[..LIGHTS]
        .iter()
        .map(|&k| {
            let (x, y) = ((k % side) as f32, (k / side) as f32);
            SpotLight::builder(Vec3::new(x, y, HEIGHT), Vec3::new(x, y, 0.0))
                .radius(5.0)
                .falloff(10.0)
                .tightness(if k % 2 == 0 { 0.0 } else { 7.3 })
                .build()
                .unwrap()
        })
        .collect();
    let mut best_push = Duration::MAX;
    let mut best_build = Duration::MAX;
    let mut bytes = 0;
    for _ in 0..3 {
        let mut set = LightSet::with_cutoff(1.0 / 1024.0).unwrap();
        let start = Instant::now();
        for light in &lights {
            set.push(*light, Vec3::ONE).unwrap();
        }
        best_push = best_push.min(start.elapsed());
        let start = Instant::now();
        black_box(set.lights_in_box(Vec3::ZERO, Vec3::ONE).unwrap().count());
        best_build = best_build.min(start.elapsed());
        bytes = set.memory_bytes();
    }
    println!(
        "- building 100 000 lights (shuffled, cutoff 1/1024): pushes {:.0} ns per light, hierarchy {:.0} ns per light ({:.1} ms), {} bytes per light",
        best_push.as_secs_f64() * 1e9 / LIGHTS as f64,
        best_build.as_secs_f64() * 1e9 / LIGHTS as f64,
        best_build.as_secs_f64() * 1e3,
        bytes / LIGHTS
    );
}

/// `par_intensity_batch` over 4M streamed points at tightness 7.3 against
/// the single-thread `intensity_batch`.
#[cfg(feature = "rayon")]
fn stream() {
    let light = SpotLight::new(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, 30.0, 45.0, 7.3).unwrap();
    let n = STREAM_POINTS;
    let side = (n as f64).sqrt() as usize;
    let xs: Vec<f32> = (0..n).map(|i| (i % side) as f32 * 0.01 - 10.0).collect();
    let ys: Vec<f32> = (0..n).map(|i| (i / side) as f32 * 0.01 - 10.0).collect();
    let zs = vec![0.0f32; n];
    let mut out = vec![0.0f32; n];
    let mut single = Duration::MAX;
    let mut par = Duration::MAX;
    for _ in 0..RUNS {
        let s = Instant::now();
        light.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
        single = single.min(s.elapsed());
        let s = Instant::now();
        light.par_intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
        par = par.min(s.elapsed());
        black_box(&out);
    }
    println!(
        "- par_intensity_batch, 4M points, tightness 7.3: {:.2} against {:.2} ns per point single-thread, {:.2}× (target >= 1.7×)",
        ns_per(par, n),
        ns_per(single, n),
        single.as_secs_f64() / par.as_secs_f64()
    );
}
