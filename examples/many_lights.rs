//! Many-light sampling on the plaza: how good each way of picking one
//! light per shading point is, measured exactly, and a picture.
//!
//! ```sh
//! cargo run --release --example many_lights
//! ```
//!
//! For a one-light estimator `f_i / p_i` of the direct light `F = Σ f_i`
//! (`f_i = luminance(colour) · A_i · max(0, N·L_i)`), the relative variance
//! at a point is `V = Σ f_i² / p_i / F² − 1`: 0 for the ideal sampler
//! (`p_i ∝ f_i`). It is computed here from each sampler's probabilities,
//! with no sampling noise, at floor points of the plaza
//! (`examples/common/plaza.rs`) for power sampling (`light_pdf`), uniform
//! picks, uniform picks among the lights that light the point (an oracle
//! no real sampler has) and `sample_light_at` (`light_pmf_at`). Then the
//! plaza's floor at one sample per pixel with power sampling and with
//! `sample_light_at`, beside the exact image from `shade_points`, written
//! to `figures/many_lights.png` (or the folder given as the argument).

#[path = "common/output.rs"]
mod output;
#[path = "common/plaza.rs"]
mod plaza;
#[path = "../tests/common/rng.rs"]
mod rng;

use std::error::Error;

use spotlight::glam::Vec3;
use spotlight::{LightId, LightSet};

/// The picture: the plaza of this many lights, this many pixels a side.
const PICTURE_LIGHTS: usize = 4096;
const PIXELS: usize = 200;

/// Rec. 709 luminance.
fn luminance(c: Vec3) -> f64 {
    0.2126 * f64::from(c.x) + 0.7152 * f64::from(c.y) + 0.0722 * f64::from(c.z)
}

/// Each light's `f_i` at a floor point (normal up), in `f64`.
fn contributions(set: &LightSet, p: Vec3) -> Vec<(LightId, f64)> {
    set.iter()
        .filter_map(|(id, light)| {
            let a = f64::from(light.intensity(p));
            let cos = f64::from(Vec3::Z.dot(light.light_direction(p))).max(0.0);
            let f = luminance(set.color(id).unwrap()) * a * cos;
            (f > 0.0).then_some((id, f))
        })
        .collect()
}

/// V of the pmf `p` over the lights with `f > 0`; infinite if one of them
/// has probability 0.
fn relative_variance(f: &[(LightId, f64)], p: impl Fn(LightId) -> f64) -> f64 {
    let total: f64 = f.iter().map(|x| x.1).sum();
    let sum: f64 = f.iter().map(|&(i, fi)| fi * fi / p(i)).sum();
    sum / (total * total) - 1.0
}

fn mean_and_median(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    (v.iter().sum::<f64>() / v.len() as f64, v[v.len() / 2])
}

fn main() -> Result<(), Box<dyn Error>> {
    let out_dir = output::out_dir()?;
    println!("| N | points | power, mean (median) | uniform | uniform over the reaching (oracle) | sample_light_at |");
    println!("|---:|---:|---:|---:|---:|---:|");
    for n in [256, 4096, 16384] {
        let lights = plaza::plaza(n, 0x91A2A);
        let set = plaza::light_set(&lights);
        let points = plaza::floor_points(n, 2000, 0xF100 + n as u64);
        let mut v = [(); 4].map(|_| Vec::new());
        for p in &points {
            let p = Vec3::new(p[0] as f32, p[1] as f32, 0.0);
            let f = contributions(&set, p);
            if f.is_empty() {
                continue;
            }
            let reaching = f.len() as f64;
            v[0].push(relative_variance(&f, |i| f64::from(set.light_pdf(i))));
            v[1].push(relative_variance(&f, |_| 1.0 / n as f64));
            v[2].push(relative_variance(&f, |_| 1.0 / reaching));
            v[3].push(relative_variance(&f, |i| {
                f64::from(set.light_pmf_at(p, Vec3::Z, i))
            }));
        }
        let cells: Vec<String> = v
            .into_iter()
            .map(|x| {
                let (mean, median) = mean_and_median(x);
                format!("{mean:.3} ({median:.3})")
            })
            .collect();
        println!("| {n} | {} | {} |", points.len(), cells.join(" | "));
    }
    picture(&out_dir.join("many_lights.png"))
}

/// One estimate of the direct light at a floor point from one light
/// picked with probability `p`: `colour · A · max(0, N·L) / p`.
fn estimate(set: &LightSet, point: Vec3, pick: Option<(LightId, f32)>) -> Vec3 {
    match pick {
        Some((id, p)) if p > 0.0 => {
            let light = set.get(id).expect("a light of the set");
            let f = light.intensity(point) * Vec3::Z.dot(light.light_direction(point)).max(0.0);
            set.color(id).expect("a light of the set") * (f / p)
        }
        _ => Vec3::ZERO,
    }
}

/// The plaza's floor at one sample per pixel, picked by power and by
/// `sample_light_at`, beside the exact image (`shade_points`), side by
/// side in one PNG; prints each estimate's relative RMS error.
fn picture(path: &std::path::Path) -> Result<(), Box<dyn Error>> {
    let lights = plaza::plaza(PICTURE_LIGHTS, 0x91A2A);
    let set = plaza::light_set(&lights);
    let side = plaza::side(PICTURE_LIGHTS) as f32;
    let points: Vec<Vec3> = (0..PIXELS * PIXELS)
        .map(|i| {
            let (row, col) = (i / PIXELS, i % PIXELS);
            let at = |k: usize| (k as f32 + 0.5) / PIXELS as f32 * side;
            Vec3::new(at(col), side - at(row), 0.0)
        })
        .collect();
    let mut exact = vec![Vec3::ZERO; points.len()];
    set.shade_points(&points, &vec![Vec3::Z; points.len()], &mut exact)?;
    let mut rng = rng::Rng::new(0x1599);
    let (power, tree): (Vec<Vec3>, Vec<Vec3>) = points
        .iter()
        .map(|&p| {
            let u = rng.unit_f32();
            (
                estimate(&set, p, Some(set.sample_light(u))),
                estimate(&set, p, set.sample_light_at(p, Vec3::Z, u)),
            )
        })
        .unzip();
    let mean = exact.iter().map(|c| f64::from(c.length())).sum::<f64>() / exact.len() as f64;
    for (name, image) in [("power (sample_light)", &power), ("sample_light_at", &tree)] {
        let mse = image
            .iter()
            .zip(&exact)
            .map(|(a, b)| f64::from((*a - *b).length_squared()))
            .sum::<f64>()
            / exact.len() as f64;
        println!(
            "1 sample per pixel, {name}: RMS error {:.3} of the mean exact value",
            mse.sqrt() / mean
        );
    }
    // One exposure for all three: the exact image's 99th percentile is
    // white; gamma 2.2.
    let mut levels: Vec<f32> = exact.iter().map(|c| c.max_element()).collect();
    levels.sort_by(f32::total_cmp);
    let white = levels[levels.len() * 99 / 100].max(f32::MIN_POSITIVE);
    const GAP: usize = 8;
    let width = 3 * PIXELS + 2 * GAP;
    let mut rgb = vec![255u8; width * PIXELS * 3];
    for (k, image) in [&power, &tree, &exact].into_iter().enumerate() {
        for (i, c) in image.iter().enumerate() {
            let (row, col) = (i / PIXELS, i % PIXELS);
            let at = 3 * (row * width + k * (PIXELS + GAP) + col);
            for (j, v) in c.to_array().into_iter().enumerate() {
                rgb[at + j] = (255.0 * (v / white).clamp(0.0, 1.0).powf(1.0 / 2.2)).round() as u8;
            }
        }
    }
    output::write_png(path, width, PIXELS, &rgb, output::Compression::High)?;
    println!(
        "wrote {} (left: power sampling, middle: sample_light_at, right: exact)",
        path.display()
    );
    Ok(())
}
