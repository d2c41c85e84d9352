//! Photons from a spotlight: rays drawn with
//! [`SpotLight::sample_emission_batch`] and splatted on a floor agree with
//! the irradiance [`SpotLight::intensity_batch`] gives there, to within the
//! photon noise; and the sampled angles from the axis follow the exact
//! density.
//!
//! ```text
//! cargo run --release --example photons [-- OUT_DIR]
//! ```
//!
//! The light: a [`SpotLight`] at `(0, 0, 10)` pointing at `(2, 0, 0)` (its
//! axis 11.3° off the vertical, so the lit area is an ellipse), radius
//! 20°, falloff 30°, tightness 7.3, unit colour, no fade. Its
//! [`power`](SpotLight::power) `P` is the integral of the attenuation `A`
//! over all directions, in steradians; every sampled ray carries the weight
//! `A / pdf = P`.
//!
//! **The floor.** [`PHOTONS`] rays, from sample coordinates of a SplitMix64
//! generator (independent uniform pairs, so the counts are multinomial and
//! a pixel expecting `n` photons is off by about `1/√n`), are intersected
//! with the plane `z = 0` and binned into a 64 × 64 grid over a 13 × 13
//! square that holds the whole footprint. A photon carries the flux
//! `weight / N`, so a pixel of area `ΔA` that catches `k` of them estimates
//! the irradiance `E ≈ k · P / (N · ΔA)`. The exact irradiance from the
//! light at a floor point `x` is `E(x) = A(x) · cos(incidence) / d² =
//! A(x) · h / d³` (`h` the light's height, `d` its distance from `x`); the
//! example averages it over 4 × 4 points in each pixel, all evaluated in one
//! `intensity_batch` call, so both images are pixel averages of the same
//! function. Each pixel is then expected to catch `n = N · E · ΔA / P`
//! photons. The example prints:
//!
//! - `P` against an independent quadrature of `2π ∫ A(θ) sin θ dθ` (the
//!   formula of the crate's documentation, in `f64`), and the integral of
//!   the exact `E` over the floor square, which must also be `P`: every
//!   photon lands on it;
//! - the batch sampler's speed, in photons per second (informational: one
//!   thread, best of three calls, whatever this machine is);
//! - over the pixels expecting at least [`MIN_EXPECTED`] photons (where
//!   `1/√n` describes the noise): the RMS of the per-pixel relative
//!   difference `(E_photons − E_exact) / E_exact`, beside the RMS of
//!   `1/√n` over the same pixels, which is what photon noise alone gives;
//!   and their mean `(k − n)² / n`, which is about 1 if the difference is
//!   noise and nothing else;
//! - over every lit pixel: the flux-weighted relative RMS difference
//!   `√(Σ (E_photons − E_exact)² / Σ E_exact²)` (relative to the RMS of the
//!   exact image), beside what noise alone gives, `√(Σ E_exact² / n / Σ
//!   E_exact²)`;
//! - the histogram of the sampled angle θ from the axis (60 bins over
//!   `[0°, 30°]`) against the exact expected counts: χ² over the bins
//!   (about the number of bins for pure noise), the largest deviation in
//!   standard deviations, the largest relative deviation among bins
//!   expecting at least 1000 photons; and how far
//!   [`emission_pdf`](SpotLight::emission_pdf) is from the independent
//!   formula.
//!
//! Writes into `OUT_DIR` (default `figures/`, created if needed) and prints
//! each file's path:
//!
//! - `photons.png`: the floor, photons on the left, `intensity_batch` on
//!   the right, each pixel of the grid drawn 4 × 4 (256 × 256 per image),
//!   on one colour scale (a viridis-like ramp from 0 to the exact image's
//!   maximum, brighter photon pixels clamped), with +x to the right and +y
//!   up;
//! - `photons_theta.svg`: the sampled θ as a density per degree (bars)
//!   against the exact density `2π A(θ) sin θ / P` (line).

// SplitMix64 (the tests' generator), so every run shoots the same photons.
#[path = "../tests/common/rng.rs"]
mod rng;

#[path = "common/output.rs"]
mod output;

use std::error::Error;
use std::path::Path;
use std::time::{Duration, Instant};

use plotters::prelude::*;
use spotlight::glam::Vec3;
use spotlight::{Emission, SpotLight};

/// The light, as in the module documentation.
const LOCATION: Vec3 = Vec3::new(0.0, 0.0, 10.0);
const POINT_AT: Vec3 = Vec3::new(2.0, 0.0, 0.0);
const RADIUS_DEG: f32 = 20.0;
const FALLOFF_DEG: f32 = 30.0;
const TIGHTNESS: f32 = 7.3;

/// How many photons are shot.
const PHOTONS: usize = 100_000;

/// The floor square: its centre and side in scene units, and its grid. The
/// footprint spans `x ∈ [−3.38, 8.79]`, `y ∈ [−5.93, 5.93]`.
const FLOOR_CENTRE: (f32, f32) = (2.7, 0.0);
const FLOOR_SIDE: f32 = 13.0;
const GRID: usize = 64;

/// Exact irradiance points per pixel, along each side.
const SUBPIXELS: usize = 4;

/// Pixels expecting fewer photons than this are left out of the per-pixel
/// comparison (there `1/√n` no longer describes the noise well).
const MIN_EXPECTED: f64 = 10.0;

/// The θ histogram's bins over `[0, falloff]`.
const THETA_BINS: usize = 60;

/// Bins expecting at least this many photons enter the largest relative
/// deviation of the histogram.
const MIN_BIN_EXPECTED: f64 = 1000.0;

/// Each image of the picture is the grid scaled up by this factor.
const UPSCALE: usize = 4;

/// The gap between the two images, in pixels.
const GAP: usize = 8;

/// How many times the batch sampler is timed; the fastest run is reported.
const RUNS: usize = 3;

/// The attenuation at angle θ (radians) from the axis by the formula of the
/// crate's documentation, in `f64`, independent of the crate's code:
/// `(cos θ)^t · smoothstep(cos falloff, cos radius, cos θ)`.
fn attenuation_at(theta: f64) -> f64 {
    let (cos_r, cos_f) = (
        f64::from(RADIUS_DEG).to_radians().cos(),
        f64::from(FALLOFF_DEG).to_radians().cos(),
    );
    let c = theta.cos();
    if c <= 0.0 {
        return 0.0;
    }
    let p = ((c - cos_f) / (cos_r - cos_f)).clamp(0.0, 1.0);
    c.powf(f64::from(TIGHTNESS)) * p * p * (3.0 - 2.0 * p)
}

/// `∫ f` over `[a, b]` by Simpson's rule on `panels` (even) panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    let h = (b - a) / panels as f64;
    let inner: f64 = (1..panels)
        .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + f(b) + inner) * h / 3.0
}

/// `∫ 2π A(θ) sin θ dθ` over `[a, b]` (radians), split at the radius so
/// that each piece is smooth (the smoothstep's second derivative jumps
/// there and at the falloff).
fn mass_between(a: f64, b: f64) -> f64 {
    let radius = f64::from(RADIUS_DEG).to_radians();
    let f = |t: f64| std::f64::consts::TAU * attenuation_at(t) * t.sin();
    if a < radius && radius < b {
        simpson(f, a, radius, 64) + simpson(f, radius, b, 64)
    } else {
        simpson(f, a, b, 64)
    }
}

/// The floor's pixel `(col, row)` holding the floor point `(x, y)`, row 0
/// at the top (largest y); `None` off the square.
fn pixel_of(x: f32, y: f32) -> Option<(usize, usize)> {
    let step = FLOOR_SIDE / GRID as f32;
    let col = ((x - (FLOOR_CENTRE.0 - 0.5 * FLOOR_SIDE)) / step).floor();
    let row = (((FLOOR_CENTRE.1 + 0.5 * FLOOR_SIDE) - y) / step).floor();
    let range = 0.0..GRID as f32;
    (range.contains(&col) && range.contains(&row)).then_some((col as usize, row as usize))
}

/// The exact irradiance averaged over each pixel, row by row: `A · h / d³`
/// at `SUBPIXELS²` points per pixel, from one `intensity_batch` call.
fn exact_irradiance(light: &SpotLight) -> Result<Vec<f64>, spotlight::Error> {
    let step = FLOOR_SIDE / GRID as f32;
    let sub = step / SUBPIXELS as f32;
    let per_pixel = SUBPIXELS * SUBPIXELS;
    let count = GRID * GRID * per_pixel;
    let (mut xs, mut ys) = (Vec::with_capacity(count), Vec::with_capacity(count));
    for row in 0..GRID {
        for col in 0..GRID {
            let x0 = FLOOR_CENTRE.0 - 0.5 * FLOOR_SIDE + col as f32 * step;
            let y0 = FLOOR_CENTRE.1 + 0.5 * FLOOR_SIDE - row as f32 * step;
            for j in 0..SUBPIXELS {
                for i in 0..SUBPIXELS {
                    xs.push(x0 + (i as f32 + 0.5) * sub);
                    ys.push(y0 - (j as f32 + 0.5) * sub);
                }
            }
        }
    }
    let zs = vec![0.0; count];
    let mut a = vec![0.0; count];
    light.intensity_batch(&xs, &ys, &zs, &mut a)?;
    let h = f64::from(LOCATION.z);
    Ok(a.chunks(per_pixel)
        .zip(xs.chunks(per_pixel).zip(ys.chunks(per_pixel)))
        .map(|(a, (xs, ys))| {
            let sum: f64 = a
                .iter()
                .zip(xs.iter().zip(ys))
                .map(|(&a, (&x, &y))| {
                    let d = f64::from((LOCATION - Vec3::new(x, y, 0.0)).length());
                    f64::from(a) * h / (d * d * d)
                })
                .sum();
            sum / per_pixel as f64
        })
        .collect())
}

/// The angle in radians between the unit vectors `d` and `axis`, from both
/// the sine and the cosine (accurate near 0).
fn angle(d: Vec3, axis: Vec3) -> f64 {
    let (d, axis) = (d.as_dvec3(), axis.as_dvec3());
    d.cross(axis).length().atan2(d.dot(axis))
}

/// The unit direction at θ (radians) from `axis`, in the plane of `axis`
/// and +y.
fn direction_at(axis: Vec3, theta: f64) -> Vec3 {
    let axis = axis.as_dvec3();
    let side = axis.cross(spotlight::glam::DVec3::Y).normalize();
    (axis * theta.cos() + side * theta.sin()).as_vec3()
}

/// A viridis-like ramp over `[0, 1]`, linear between five of viridis's
/// colours.
fn ramp(t: f64) -> [u8; 3] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let x = t.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (x as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [0, 1, 2].map(|c| (a[c] + (b[c] - a[c]) * f).round() as u8)
}

/// Writes the two grids side by side as an 8-bit RGB PNG, each scaled up
/// by [`UPSCALE`], on one colour scale from 0 to `top`, with a white gap.
fn write_pair(path: &Path, left: &[f64], right: &[f64], top: f64) -> Result<(), Box<dyn Error>> {
    let side = GRID * UPSCALE;
    let (width, height) = (2 * side + GAP, side);
    let mut rgb = vec![255u8; width * height * 3];
    for (image, x0) in [(left, 0), (right, side + GAP)] {
        for row in 0..height {
            for col in 0..side {
                let value = image[(row / UPSCALE) * GRID + col / UPSCALE];
                let i = 3 * (row * width + x0 + col);
                rgb[i..i + 3].copy_from_slice(&ramp(value / top));
            }
        }
    }
    output::write_png(path, width, height, &rgb, output::Compression::High)
}

/// Draws the θ histogram (a density per degree, one value per bin) against
/// the exact density curve, as an SVG at `path`.
fn plot_theta(
    path: &Path,
    histogram: &[f64],
    curve: &[(f64, f64)],
    power: f64,
) -> Result<(), Box<dyn Error>> {
    let falloff = f64::from(FALLOFF_DEG);
    let width = falloff / histogram.len() as f64;
    let y_max = 1.3
        * curve
            .iter()
            .map(|p| p.1)
            .chain(histogram.iter().copied())
            .fold(0.0, f64::max);
    let root = SVGBackend::new(path, (800, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "θ of {PHOTONS} photons: radius {RADIUS_DEG}°, falloff {FALLOFF_DEG}°, tightness {TIGHTNESS}"
            ),
            ("sans-serif", 24),
        )
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..falloff, 0.0..y_max)?;
    chart
        .configure_mesh()
        .x_desc("angle from the axis θ (degrees)")
        .y_desc("density per degree")
        .axis_desc_style(("sans-serif", 20))
        .label_style(("sans-serif", 16))
        .x_labels(7)
        .y_labels(8)
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| format!("{y:.3}"))
        .light_line_style(TRANSPARENT)
        .draw()?;
    let bar = RGBColor(31, 119, 180);
    chart
        .draw_series(histogram.iter().enumerate().map(|(i, &h)| {
            let x = i as f64 * width;
            Rectangle::new([(x, 0.0), (x + width, h)], bar.mix(0.45).filled())
        }))?
        .label(format!("sample_emission_batch, {THETA_BINS} bins"))
        .legend(move |(x, y)| {
            Rectangle::new([(x, y - 6), (x + 24, y + 6)], bar.mix(0.45).filled())
        });
    let line = RGBColor(214, 39, 40).stroke_width(2);
    chart
        .draw_series(LineSeries::new(curve.iter().copied(), line))?
        .label(format!("exact: 2π A(θ) sin θ / P, P = {power:.5} sr"))
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], line));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(("sans-serif", 18))
        .draw()?;
    root.present()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn Error>> {
    let out_dir = output::out_dir()?;

    let light = SpotLight::builder(LOCATION, POINT_AT)
        .radius(RADIUS_DEG)
        .falloff(FALLOFF_DEG)
        .tightness(TIGHTNESS)
        .build()?;
    let power = f64::from(light.power());
    let falloff = f64::from(FALLOFF_DEG).to_radians();
    let quadrature = mass_between(0.0, falloff);
    println!(
        "spotlight at {LOCATION} pointing at {POINT_AT}: radius {RADIUS_DEG}°, falloff {FALLOFF_DEG}°, tightness {TIGHTNESS}"
    );
    println!(
        "power() = {power:.7} sr; 2π ∫ A(θ) sin θ dθ by quadrature = {quadrature:.7} sr (relative difference {:.1e})",
        (power - quadrature).abs() / quadrature
    );

    // The photons.
    let mut rng = rng::Rng::new(0x9407_0a5e_ed5e_ed00);
    let u: Vec<[f32; 2]> = (0..PHOTONS)
        .map(|_| [rng.unit_f32(), rng.unit_f32()])
        .collect();
    let mut rays = vec![Emission::default(); PHOTONS];
    let mut best = Duration::MAX;
    for _ in 0..RUNS {
        let start = Instant::now();
        light.sample_emission_batch(&u, &mut rays)?;
        best = best.min(start.elapsed());
    }
    println!(
        "sample_emission_batch: {PHOTONS} photons in {:.2} ms, {:.1} M photons/s (one thread, best of {RUNS})",
        best.as_secs_f64() * 1e3,
        PHOTONS as f64 / best.as_secs_f64() / 1e6
    );

    // Splat them on the floor.
    let mut counts = vec![0u32; GRID * GRID];
    let (mut upward, mut outside) = (0, 0);
    for ray in &rays {
        if ray.direction.z >= 0.0 {
            upward += 1;
            continue;
        }
        let t = -ray.origin.z / ray.direction.z;
        let hit = ray.origin + t * ray.direction;
        match pixel_of(hit.x, hit.y) {
            Some((col, row)) => counts[row * GRID + col] += 1,
            None => outside += 1,
        }
    }
    let pixel_area = f64::from(FLOOR_SIDE / GRID as f32).powi(2);
    // Every photon carries the weight P (weight / pdf is exact), so each
    // brings the flux P / N.
    let flux = f64::from(rays[0].weight) / PHOTONS as f64;
    let photon_image: Vec<f64> = counts
        .iter()
        .map(|&k| f64::from(k) * flux / pixel_area)
        .collect();
    let exact_image = exact_irradiance(&light)?;
    let floor_flux: f64 = exact_image.iter().sum::<f64>() * pixel_area;
    println!(
        "floor {FLOOR_SIDE} x {FLOOR_SIDE} around ({}, {}), {GRID} x {GRID} pixels: {} photons land on it, {upward} go up, {outside} miss it; ∫ E dA from intensity_batch ({SUBPIXELS} x {SUBPIXELS} points a pixel) = {floor_flux:.6} (relative difference from power() {:.1e})",
        FLOOR_CENTRE.0,
        FLOOR_CENTRE.1,
        PHOTONS - upward - outside,
        (floor_flux - power).abs() / power,
    );

    // Per pixel, where 1/√n describes the noise.
    let expected: Vec<f64> = exact_image
        .iter()
        .map(|&e| PHOTONS as f64 * e * pixel_area / power)
        .collect();
    let (mut pixels, mut rel2, mut noise2, mut chi2, mut caught) = (0usize, 0.0, 0.0, 0.0, 0.0);
    for ((&ph, &ex), (&n, &k)) in photon_image
        .iter()
        .zip(&exact_image)
        .zip(expected.iter().zip(&counts))
    {
        if n >= MIN_EXPECTED {
            pixels += 1;
            rel2 += ((ph - ex) / ex).powi(2);
            noise2 += 1.0 / n;
            chi2 += (f64::from(k) - n).powi(2) / n;
            caught += n;
        }
    }
    let per = |x: f64| x / pixels as f64;
    println!(
        "per pixel, over the {pixels} pixels expecting >= {MIN_EXPECTED} photons ({:.0} on average):",
        per(caught)
    );
    println!(
        "  RMS of (E_photons - E_exact) / E_exact = {:.4}; photon noise, RMS of 1/sqrt(n) = {:.4}; mean (k - n)^2 / n = {:.3}",
        per(rel2).sqrt(),
        per(noise2).sqrt(),
        per(chi2)
    );

    // Weighted by the irradiance, over every lit pixel.
    let (mut lit, mut diff2, mut exact2, mut var) = (0usize, 0.0, 0.0, 0.0);
    for ((&ph, &ex), &n) in photon_image.iter().zip(&exact_image).zip(&expected) {
        if ex > 0.0 {
            lit += 1;
            diff2 += (ph - ex).powi(2);
            exact2 += ex * ex;
            var += ex * ex / n;
        }
    }
    println!(
        "flux-weighted, over all {lit} lit pixels: sqrt(sum (E_photons - E_exact)^2 / sum E_exact^2) = {:.4}; photon noise, sqrt(sum E_exact^2 / n / sum E_exact^2) = {:.4}",
        (diff2 / exact2).sqrt(),
        (var / exact2).sqrt()
    );

    // The angle from the axis.
    let axis = light.axis();
    let bin = falloff / THETA_BINS as f64;
    let mut bins = vec![0u32; THETA_BINS];
    for ray in &rays {
        let i = (angle(ray.direction, axis) / bin) as usize;
        bins[i.min(THETA_BINS - 1)] += 1;
    }
    let (mut chi2, mut worst_sigma, mut worst_at, mut worst_rel) = (0.0, 0.0, 0.0, 0.0f64);
    for (i, &k) in bins.iter().enumerate() {
        let n = PHOTONS as f64 * mass_between(i as f64 * bin, (i + 1) as f64 * bin) / quadrature;
        let d = f64::from(k) - n;
        chi2 += d * d / n;
        if d.abs() / n.sqrt() > worst_sigma {
            worst_sigma = d.abs() / n.sqrt();
            worst_at = (i as f64 + 0.5) * bin;
        }
        if n >= MIN_BIN_EXPECTED {
            worst_rel = worst_rel.max(d.abs() / n);
        }
    }
    let samples = 600;
    let density = |t: f64| std::f64::consts::TAU * attenuation_at(t) * t.sin() / quadrature;
    let (mut pdf_diff, mut pdf_top) = (0.0f64, 0.0f64);
    for i in 0..=samples {
        let t = falloff * i as f64 / samples as f64;
        let want = attenuation_at(t) / quadrature;
        pdf_top = pdf_top.max(want);
        pdf_diff =
            pdf_diff.max((f64::from(light.emission_pdf(direction_at(axis, t))) - want).abs());
    }
    println!(
        "θ histogram, {THETA_BINS} bins over [0°, {FALLOFF_DEG}°] against the exact counts: χ² = {chi2:.1} ({THETA_BINS} bins), largest deviation {worst_sigma:.2} σ (bin at {:.2}°), largest relative deviation {:.2}% (bins expecting >= {MIN_BIN_EXPECTED})",
        worst_at.to_degrees(),
        100.0 * worst_rel
    );
    println!(
        "emission_pdf against A(θ) / P by the formula: largest difference {:.1e} of the peak pdf",
        pdf_diff / pdf_top
    );

    let path = out_dir.join("photons.png");
    let top = exact_image.iter().copied().fold(0.0, f64::max);
    write_pair(&path, &photon_image, &exact_image, top)?;
    println!(
        "{} (left: photons, right: intensity_batch; one colour scale, irradiance 0 to {top:.5} per unit area)",
        path.display()
    );

    let per_degree = 1.0 / (PHOTONS as f64 * bin.to_degrees());
    let histogram: Vec<f64> = bins.iter().map(|&k| f64::from(k) * per_degree).collect();
    let curve: Vec<(f64, f64)> = (0..=samples)
        .map(|i| {
            let t = falloff * i as f64 / samples as f64;
            (t.to_degrees(), density(t).to_radians())
        })
        .collect();
    let path = out_dir.join("photons_theta.svg");
    plot_theta(&path, &histogram, &curve, power)?;
    println!("{}", path.display());
    Ok(())
}
