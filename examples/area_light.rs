//! An area spotlight's floor with the soft shadow of a sphere, rendered
//! the way POV-Ray 3.7 renders it: `colour · shadow · shade`, with
//! `AreaLight::shadow`'s adaptive subdivision asking this file's own
//! ray–sphere test which lightlets are visible. Writes
//! `figures/area_light.png` (or into the folder given as the argument):
//! left, the single spot (hard shadow); right, the same spot as a 9 × 9
//! area light with `adaptive 2` and `area_illumination on`.
//!
//! The scene, in POV-Ray's words:
//!
//! ```text
//! light_source { <-3, 6, -2> rgb 1 spotlight point_at <1, 0, 1> radius 30 falloff 50
//!                area_light <2, 0, 0>, <0, 0, 2>, 9, 9 adaptive 2 area_illumination on }
//! sphere { <-1, 2.5, 0>, 1 }  plane { y, 0 }
//! ```
//!
//! Run: `cargo run --release --example area_light`.

#[path = "common/output.rs"]
mod output;

use std::error::Error;

use spotlight::glam::Vec3;
use spotlight::{AreaLight, SpotLight};

/// Pixels per side of each half of the picture.
const PIXELS: usize = 256;
/// Side of the square of floor each half shows, centred on (1, 0, 2).
const VIEW: f32 = 8.0;
const SPHERE: (Vec3, f32) = (Vec3::new(-1.0, 2.5, 0.0), 1.0);

/// Whether the segment from `from` to `to` passes through the sphere,
/// with POV-Ray's tolerance of 10⁻³ at both ends.
fn blocked(from: Vec3, to: Vec3) -> bool {
    let (centre, radius) = SPHERE;
    let d = to - from;
    let len = d.length();
    let dir = d / len;
    let oc = from - centre;
    let b = oc.dot(dir);
    let disc = b * b - (oc.length_squared() - radius * radius);
    disc >= 0.0 && {
        let root = disc.sqrt();
        [-b - root, -b + root]
            .iter()
            .any(|&t| t > 1e-3 && t < len - 1e-3)
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let spot = SpotLight::new(
        Vec3::new(-3.0, 6.0, -2.0),
        Vec3::new(1.0, 0.0, 1.0),
        30.0,
        50.0,
        0.0,
    )?;
    let single = AreaLight::new(spot, Vec3::ZERO, Vec3::ZERO, 1, 1)?;
    let area = AreaLight::new(spot, Vec3::X * 2.0, Vec3::Z * 2.0, 9, 9)?
        .adaptive(2)
        .area_illumination(true);
    let mut rgb = vec![0u8; 3 * 2 * PIXELS * PIXELS];
    for j in 0..PIXELS {
        for (half, light) in [&single, &area].into_iter().enumerate() {
            for i in 0..PIXELS {
                let s = (i as f32 + 0.5) / PIXELS as f32 - 0.5;
                let t = 0.5 - (j as f32 + 0.5) / PIXELS as f32;
                let point = Vec3::new(1.0 + s * VIEW, 0.0, 2.0 + t * VIEW);
                let shadow = light.shadow(
                    point,
                    |_, _| [0.0; 2],
                    |lightlet| [if blocked(point, lightlet) { 0.0 } else { 1.0 }; 3],
                );
                let value = shadow[0] * light.shade(point, Vec3::Y);
                // sRGB-ish display gamma for the picture only.
                let byte = (value.clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0).round() as u8;
                let at = 3 * (j * 2 * PIXELS + half * PIXELS + i);
                rgb[at..at + 3].fill(byte);
            }
        }
    }
    let path = output::out_dir()?.join("area_light.png");
    output::write_png(&path, 2 * PIXELS, PIXELS, &rgb, output::Compression::High)?;
    println!("{}", path.display());
    Ok(())
}
