//! A stage: a few hundred coloured spot and cylinder lights over a floor,
//! shaded with [`LightSet::shade_points`], and a heat map of how many
//! lights each tile of the floor has to evaluate.
//!
//! ```text
//! cargo run --release --example stage [-- OUT_DIR]
//! ```
//!
//! The scene: 320 [`SpotLight`]s 6 to 14 units over the floor `z = 0`,
//! pointing straight down or obliquely (up to 35° off the vertical) at
//! floor points, with falloffs from 3° to 50° (log-uniform), radii from
//! 30% of the falloff up to the falloff itself (a hard edge), tightness 0,
//! 7.3 or 20, and a third of them with a fade (`fade_power` 1 or 2); plus
//! 48 [`CylinderLight`]s pointing straight down, falloff 0.5 to 2.5 units.
//! Each light has a saturated colour of intensity 0.3 to 0.8. They all
//! go in one [`LightSet`] with a cutoff of 1/1024, which gives every light
//! a finite reach (the fade and tightness tails included).
//!
//! The floor is an 80 × 80 square, one point per pixel of a 1024 × 1024
//! image, normals +z. `shade_points` culls tiles of 256 consecutive
//! points by their box, so the points are laid out in 16 × 16-pixel
//! tiles, tile after tile, and written back to the image through that
//! mapping. The example prints:
//!
//! - the best of three `shade_points` calls over the floor (after a first
//!   query has built the set's hierarchy), in ms and ns per point;
//! - the same sum computed over every light and every point (each light's
//!   `intensity_batch`, then `color · A · N·L`) on a 64 × 64-pixel patch
//!   at the centre, its time per point, the speed-up of `shade_points`,
//!   and the largest difference from `shade_points` there (which the
//!   cutoff bounds);
//! - the lights per tile: how many [`LightSet::lights_in_box`] lists for
//!   the tile's box (what `shade_points` evaluates), and how many of them
//!   light one of its points at least to the cutoff (what
//!   [`LightSet::visit_tile`] calls back with).
//!
//! Writes into `OUT_DIR` (default `figures/`, created if needed) and prints
//! each file's path:
//!
//! - `stage.png`: the lit floor (the sum per channel tone-mapped with
//!   `x / (1 + x)`, then gamma 1/2.2);
//! - `stage_heat.png`: the lights listed per 16 × 16 tile, one block per
//!   tile, through a viridis-like ramp from 0 (dark blue) to the largest
//!   count (yellow), which the example prints.

// SplitMix64 (the tests' generator), so the scene is the same on every run.
#[path = "../tests/common/rng.rs"]
mod rng;

#[path = "common/output.rs"]
mod output;

use std::error::Error;
use std::time::{Duration, Instant};

use spotlight::glam::Vec3;
use spotlight::{CylinderLight, Light, LightSet, SpotLight};

use rng::Rng;

/// The image's side in pixels.
const SIZE: usize = 1024;

/// A tile's side in pixels: 16 × 16 = 256 points, the tile `shade_points`
/// culls.
const TILE: usize = 16;

/// The floor's side in scene units, centred on the origin.
const FLOOR: f32 = 80.0;

/// The all-pairs patch's side in pixels (a whole number of tiles).
const PATCH: usize = 64;

const SPOTS: usize = 320;
const CYLINDERS: usize = 48;

/// The set's cutoff: below one step of 8-bit output.
const CUTOFF: f32 = 1.0 / 1024.0;

/// How many times each timed loop runs; the fastest run is reported.
const RUNS: usize = 3;

/// A saturated colour of a random hue (HSV with saturation 0.85 to 1, value
/// 1), scaled to an intensity of 0.3 to 0.8.
fn colour(rng: &mut Rng) -> Vec3 {
    let h = rng.uniform_f32(0.0, 6.0);
    let s = rng.uniform_f32(0.85, 1.0);
    let x = 1.0 - (h % 2.0 - 1.0).abs();
    let rgb = match h as u32 {
        0 => Vec3::new(1.0, x, 0.0),
        1 => Vec3::new(x, 1.0, 0.0),
        2 => Vec3::new(0.0, 1.0, x),
        3 => Vec3::new(0.0, x, 1.0),
        4 => Vec3::new(x, 0.0, 1.0),
        _ => Vec3::new(1.0, 0.0, x),
    };
    let rgb = Vec3::splat(1.0 - s) + rgb * s;
    rgb * rng.uniform_f32(0.3, 0.8)
}

/// A point of the floor, uniformly, a little inside its edges.
fn floor_point(rng: &mut Rng) -> Vec3 {
    let half = 0.48 * FLOOR;
    Vec3::new(
        rng.uniform_f32(-half, half),
        rng.uniform_f32(-half, half),
        0.0,
    )
}

/// The scene's lights with their colours, in push order (the set has no
/// way to list its lights, so the all-pairs loop walks this copy).
fn stage() -> Result<Vec<(Light, Vec3)>, spotlight::Error> {
    let mut rng = Rng::new(0x5eed_f100_57a6);
    let mut lights = Vec::with_capacity(SPOTS + CYLINDERS);
    for _ in 0..SPOTS {
        let target = floor_point(&mut rng);
        let height = rng.uniform_f32(6.0, 14.0);
        // Half straight down, the others up to 35° off the vertical.
        let tilt = if rng.unit_f32() < 0.5 {
            0.0
        } else {
            rng.uniform_f32(5.0, 35.0).to_radians()
        };
        let azimuth = rng.uniform_f32(0.0, std::f32::consts::TAU);
        let offset = height * tilt.tan();
        let location = target + Vec3::new(offset * azimuth.cos(), offset * azimuth.sin(), height);
        let falloff = 3.0 * (50.0f32 / 3.0).powf(rng.unit_f32());
        let radius = if rng.unit_f32() < 0.15 {
            falloff
        } else {
            falloff * rng.uniform_f32(0.3, 0.9)
        };
        let mut builder = SpotLight::builder(location, target)
            .radius(radius)
            .falloff(falloff)
            .tightness(rng.pick(&[0.0, 7.3, 20.0]));
        if rng.unit_f32() < 1.0 / 3.0 {
            builder = builder.fade(height * rng.uniform_f32(0.6, 1.2), rng.pick(&[1.0, 2.0]));
        }
        lights.push((builder.build()?.into(), colour(&mut rng)));
    }
    for _ in 0..CYLINDERS {
        let target = floor_point(&mut rng);
        let location = target + Vec3::new(0.0, 0.0, rng.uniform_f32(6.0, 14.0));
        let falloff = rng.uniform_f32(0.5, 2.5);
        let light = CylinderLight::new(
            location,
            target,
            falloff * rng.uniform_f32(0.3, 0.9),
            falloff,
            rng.pick(&[0.0, 0.0, 1.0, 3.0]),
        )?;
        lights.push((light.into(), colour(&mut rng)));
    }
    Ok(lights)
}

/// The floor point under the centre of pixel `(col, row)`; row 0 is the
/// top of the image (largest y).
fn pixel_point(col: usize, row: usize) -> Vec3 {
    let step = FLOOR / SIZE as f32;
    Vec3::new(
        -0.5 * FLOOR + (col as f32 + 0.5) * step,
        0.5 * FLOOR - (row as f32 + 0.5) * step,
        0.0,
    )
}

/// The pixels `(col, row)` of the `side × side` square at `(col0, row0)`,
/// tile by tile, each tile row by row: consecutive runs of 256 are tiles.
fn tile_order(col0: usize, row0: usize, side: usize) -> Vec<(usize, usize)> {
    let mut order = Vec::with_capacity(side * side);
    for ty in (0..side).step_by(TILE) {
        for tx in (0..side).step_by(TILE) {
            for py in 0..TILE {
                for px in 0..TILE {
                    order.push((col0 + tx + px, row0 + ty + py));
                }
            }
        }
    }
    order
}

/// The fastest of [`RUNS`] calls of `f`.
fn fastest(
    mut f: impl FnMut() -> Result<(), spotlight::Error>,
) -> Result<Duration, spotlight::Error> {
    let mut best = Duration::MAX;
    for _ in 0..RUNS {
        let start = Instant::now();
        f()?;
        best = best.min(start.elapsed());
    }
    Ok(best)
}

/// The same sum as `shade_points` over every light at every point, with no
/// culling: each light's `intensity_batch` over the points (as
/// structure-of-arrays), then `color · A · max(0, N·L)` where `A` is not 0.
fn all_pairs(
    lights: &[(Light, Vec3)],
    points: &[Vec3],
    normal: Vec3,
    out: &mut [Vec3],
) -> Result<(), spotlight::Error> {
    let xs: Vec<f32> = points.iter().map(|p| p.x).collect();
    let ys: Vec<f32> = points.iter().map(|p| p.y).collect();
    let zs: Vec<f32> = points.iter().map(|p| p.z).collect();
    let mut a = vec![0.0; points.len()];
    out.fill(Vec3::ZERO);
    for (light, color) in lights {
        light.intensity_batch(&xs, &ys, &zs, &mut a)?;
        for ((o, &p), &a) in out.iter_mut().zip(points).zip(&a) {
            if a != 0.0 {
                let n_dot_l = normal.dot(light.light_direction(p));
                if n_dot_l > 0.0 {
                    *o += *color * (a * n_dot_l);
                }
            }
        }
    }
    Ok(())
}

/// `x / (1 + x)`, then gamma 1/2.2, to 8 bits.
fn tone_map(x: f32) -> u8 {
    let x = x.max(0.0);
    ((x / (1.0 + x)).powf(1.0 / 2.2) * 255.0).round() as u8
}

/// A viridis-like ramp over `[0, 1]`, linear between five of viridis's
/// colours.
fn ramp(t: f32) -> [u8; 3] {
    const STOPS: [[f32; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let x = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f32;
    let i = (x as usize).min(STOPS.len() - 2);
    let f = x - i as f32;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [0, 1, 2].map(|c| (a[c] + (b[c] - a[c]) * f).round() as u8)
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn ns_per(d: Duration, n: usize) -> f64 {
    d.as_secs_f64() * 1e9 / n as f64
}

fn main() -> Result<(), Box<dyn Error>> {
    let out_dir = output::out_dir()?;

    let lights = stage()?;
    let start = Instant::now();
    let mut set = LightSet::with_cutoff(CUTOFF)?;
    for &(light, color) in &lights {
        set.push(light, color)?;
    }
    let pushed = start.elapsed();
    let start = Instant::now();
    let bytes = set.memory_bytes(); // builds the hierarchy
    let built = start.elapsed();
    println!(
        "{} lights ({SPOTS} spot, {CYLINDERS} cylinder), cutoff 1/{}: pushed in {:.2} ms, hierarchy built in {:.2} ms, {:.1} KiB",
        set.len(),
        (1.0 / CUTOFF).round(),
        ms(pushed),
        ms(built),
        bytes as f64 / 1024.0
    );

    // The floor, tile by tile.
    let order = tile_order(0, 0, SIZE);
    let points: Vec<Vec3> = order.iter().map(|&(c, r)| pixel_point(c, r)).collect();
    let normals = vec![Vec3::Z; points.len()];
    let mut shaded = vec![Vec3::ZERO; points.len()];
    let time = fastest(|| set.shade_points(&points, &normals, &mut shaded))?;
    println!(
        "shade_points: {} points ({SIZE}x{SIZE}) in {:.1} ms, {:.1} ns per point (best of {RUNS})",
        points.len(),
        ms(time),
        ns_per(time, points.len())
    );

    // Every light at every point of a patch at the centre.
    let corner = (SIZE - PATCH) / 2;
    let patch: Vec<Vec3> = tile_order(corner, corner, PATCH)
        .iter()
        .map(|&(c, r)| pixel_point(c, r))
        .collect();
    let patch_normals = vec![Vec3::Z; patch.len()];
    let mut brute = vec![Vec3::ZERO; patch.len()];
    let brute_time = fastest(|| all_pairs(&lights, &patch, Vec3::Z, &mut brute))?;
    let mut culled = vec![Vec3::ZERO; patch.len()];
    let patch_time = fastest(|| set.shade_points(&patch, &patch_normals, &mut culled))?;
    let difference = brute
        .iter()
        .zip(&culled)
        .map(|(b, c)| (*b - *c).abs().max_element())
        .fold(0.0, f32::max);
    let bound: f32 = lights.iter().map(|(_, c)| c.max_element()).sum::<f32>() * CUTOFF;
    println!(
        "all pairs: {} points ({PATCH}x{PATCH} at the centre) in {:.1} ms, {:.1} ns per point; shade_points there {:.1} ns per point",
        patch.len(),
        ms(brute_time),
        ns_per(brute_time, patch.len()),
        ns_per(patch_time, patch.len())
    );
    println!(
        "speed-up per point: {:.0}x over the whole floor, {:.0}x on the patch; largest difference {:.2e} (cutoff bound {:.2e})",
        ns_per(brute_time, patch.len()) / ns_per(time, points.len()),
        brute_time.as_secs_f64() / patch_time.as_secs_f64(),
        difference,
        bound
    );

    // Lights per tile: listed for the tile's box, and lighting a point.
    let tiles = SIZE / TILE;
    let mut listed = vec![0usize; tiles * tiles];
    let mut reaching = vec![0usize; tiles * tiles];
    let start = Instant::now();
    for (t, tile) in points.chunks(TILE * TILE).enumerate() {
        let (min, max) = (tile[TILE * (TILE - 1)], tile[TILE - 1]);
        listed[t] = set.lights_in_box(min, max)?.count();
        set.visit_tile(tile, |_| reaching[t] += 1);
    }
    let counted = start.elapsed();
    let mean = |v: &[usize]| v.iter().sum::<usize>() as f64 / v.len() as f64;
    let max_listed = listed.iter().copied().max().unwrap_or(0);
    println!(
        "lights per 16x16 tile ({} tiles, counted in {:.0} ms): listed {:.1} on average (max {}), lighting a point {:.1} on average (max {}); {} tiles list none",
        listed.len(),
        ms(counted),
        mean(&listed),
        max_listed,
        mean(&reaching),
        reaching.iter().copied().max().unwrap_or(0),
        listed.iter().filter(|&&n| n == 0).count()
    );

    let mut rgb = vec![0u8; SIZE * SIZE * 3];
    for (&(c, r), s) in order.iter().zip(&shaded) {
        let i = 3 * (r * SIZE + c);
        rgb[i..i + 3].copy_from_slice(&s.to_array().map(tone_map));
    }
    let path = out_dir.join("stage.png");
    output::write_png(&path, SIZE, SIZE, &rgb, output::Compression::High)?;
    println!("{}", path.display());

    for row in 0..SIZE {
        for col in 0..SIZE {
            let n = listed[(row / TILE) * tiles + col / TILE];
            let i = 3 * (row * SIZE + col);
            rgb[i..i + 3].copy_from_slice(&ramp(n as f32 / max_listed.max(1) as f32));
        }
    }
    let path = out_dir.join("stage_heat.png");
    output::write_png(&path, SIZE, SIZE, &rgb, output::Compression::High)?;
    println!(
        "{} (0 to {max_listed} lights listed per tile)",
        path.display()
    );
    Ok(())
}
