//! The oblique spot on the floor, shared by `figures.rs` (the crate, on
//! the CPU) and `gpu_floor.rs` (the WGSL module, through wgpu): a
//! spotlight (radius 20°, falloff 30°, tightness 0) 6 units over the plane
//! `z = 0`, its axis tilted 35° from the vertical, so the lit area is an
//! ellipse with a soft rim. Each pixel is the attenuation times N·L (what
//! POV-Ray draws on a white `diffuse 1` plane), written through a warm
//! colour map.
#![allow(dead_code)] // each example uses its own part

// The examples' PNG writer; `figures.rs` reaches it through this module
// (loading output.rs a second time there would be clippy's duplicate_mod).
#[path = "output.rs"]
pub mod output;

use std::error::Error;
use std::path::Path;

use spotlight::glam::Vec3;
use spotlight::SpotLight;

/// The picture's size in pixels.
pub const IMAGE_SIZE: (usize, usize) = (512, 384);
/// Scene units per pixel on the plane.
const UNITS_PER_PIXEL: f32 = 1.0 / 30.0;
/// The plane point at the picture's left edge, centre row.
const IMAGE_ORIGIN: (f32, f32) = (-6.0, 0.0);
/// The light's height over the plane.
const HEIGHT: f32 = 6.0;
/// The axis's lean from the vertical, degrees.
const TILT_DEG: f32 = 35.0;

/// The scene: the light, and the plane's pixel centres row by row.
pub struct Floor {
    pub spot: SpotLight,
    /// Pixel centres, row-major from the top left.
    pub points: Vec<Vec3>,
}

impl Floor {
    pub fn new() -> Result<Floor, spotlight::Error> {
        let location = Vec3::new(-HEIGHT * TILT_DEG.to_radians().tan(), 0.0, HEIGHT);
        let spot = SpotLight::builder(location, Vec3::ZERO)
            .radius(20.0)
            .falloff(30.0)
            .tightness(0.0)
            .build()?;
        let (width, height) = IMAGE_SIZE;
        let mut points = Vec::with_capacity(width * height);
        for row in 0..height {
            let y = IMAGE_ORIGIN.1 + ((height / 2) as f32 - row as f32 - 0.5) * UNITS_PER_PIXEL;
            for i in 0..width {
                let x = IMAGE_ORIGIN.0 + (i as f32 + 0.5) * UNITS_PER_PIXEL;
                points.push(Vec3::new(x, y, 0.0));
            }
        }
        Ok(Floor { spot, points })
    }

    /// N·L at a point of the plane: N = +z, so the light's height over
    /// its distance.
    pub fn n_dot_l(&self, point: Vec3) -> f32 {
        let location = self.spot.location();
        location.z / (location - point).length()
    }

    /// Every pixel's attenuation times N·L, by the crate's batch call.
    pub fn cpu_values(&self) -> Result<Vec<f32>, spotlight::Error> {
        let mut attenuation = vec![0.0; self.points.len()];
        self.spot.intensity_points(&self.points, &mut attenuation)?;
        Ok(self
            .points
            .iter()
            .zip(&attenuation)
            .map(|(&p, &a)| a * self.n_dot_l(p))
            .collect())
    }
}

/// The warm colour map: `(value, [r, g, b])` stops, linear in between.
const WARM: [(f32, [f32; 3]); 5] = [
    (0.0, [0.0, 0.0, 0.0]),
    (0.25, [0.45, 0.05, 0.05]),
    (0.5, [0.85, 0.3, 0.05]),
    (0.75, [1.0, 0.7, 0.2]),
    (1.0, [1.0, 0.97, 0.85]),
];

/// `value` (clamped to `[0, 1]`) through [`WARM`], as 8-bit RGB.
pub fn warm(value: f32) -> [u8; 3] {
    let v = value.clamp(0.0, 1.0);
    let i = WARM
        .iter()
        .rposition(|&(x, _)| x <= v)
        .unwrap_or(0)
        .min(WARM.len() - 2);
    let ((x0, c0), (x1, c1)) = (WARM[i], WARM[i + 1]);
    let p = (v - x0) / (x1 - x0);
    [0, 1, 2].map(|k| ((c0[k] + p * (c1[k] - c0[k])) * 255.0).round() as u8)
}

/// Writes one value per pixel (row-major, [`IMAGE_SIZE`]) through the
/// colour map as an 8-bit RGB PNG (png's default compression, `Balanced`,
/// at which `doc/figures/oblique_spot.png` was written).
pub fn write_png(path: &Path, values: &[f32]) -> Result<(), Box<dyn Error>> {
    let (width, height) = IMAGE_SIZE;
    assert_eq!(values.len(), width * height, "one value per pixel");
    let rgb: Vec<u8> = values.iter().flat_map(|&v| warm(v)).collect();
    output::write_png(path, width, height, &rgb, output::Compression::Balanced)
}
