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
//! `sample_light_at`, beside the exact image from `shade_points`.

#[path = "common/output.rs"]
mod output;
#[path = "common/plaza.rs"]
mod plaza;
#[path = "../tests/common/rng.rs"]
mod rng;

use spotlight::glam::Vec3;
use spotlight::{CylinderLight, Light, LightId, LightSet, PointLight, SpotLight};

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

fn main() {
    println!("| N | points | power, mean (median) | uniform | uniform over the reaching (oracle) | sample_light_at |");
    println!("|---:|---:|---:|---:|---:|---:|");
    for n in [256, 4096, 16384] {
        let lights = plaza::plaza(n, 0x91A2A);
        let set = plaza_set!(
            &lights,
            LightSet,
            Light,
            SpotLight,
            CylinderLight,
            PointLight,
            Vec3,
            f32
        );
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
}
