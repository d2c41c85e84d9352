//! The README's table of fits: POV-Ray spotlights fitted into every other
//! renderer's cone by `from_pov`, and each fitted light back by `to_pov`,
//! with the max and RMS errors measured on the returned lights.
//!
//! ```text
//! cargo run --release --example compat_fits
//! ```
#[macro_use]
#[path = "../tests/common/compat_types.rs"]
mod compat_types;

use spotlight::compat::*;
use spotlight::{glam::Vec3, SpotLight};
use std::time::Instant;

/// One row: a POV-Ray light fitted into each renderer (the `f32` types of
/// `compat_types!`).
macro_rules! row {
    ($pov:expr, $(($Spot:ident, $DSpot:ident, $renderer:literal)),*) => {{
        let mut cells = Vec::new();
        $(
            let fit = $Spot::from_pov($pov);
            let back = fit.light.to_pov();
            cells.push((stringify!($Spot), fit.max_error, fit.rms_error, back.max_error));
        )*
        cells
    }};
}

fn main() -> Result<(), spotlight::Error> {
    let lights = [
        ("default: radius 30, falloff 45", 30.0, 45.0, 0.0),
        ("radius 10, falloff 20, tightness 10", 10.0, 20.0, 10.0),
        ("radius 5, falloff 30", 5.0, 30.0, 0.0),
        ("narrow: radius 0.5, falloff 1", 0.5, 1.0, 0.0),
        ("narrow: radius 0.05, falloff 0.1", 0.05, 0.1, 0.0),
    ];
    for (name, radius, falloff, tightness) in lights {
        let pov = SpotLight::new(
            Vec3::new(0.0, 0.0, 5.0),
            Vec3::ZERO,
            radius,
            falloff,
            tightness,
        )?;
        let start = Instant::now();
        let cells = compat_types!(row!(&pov,));
        println!("{name} ({:.1} s)", start.elapsed().as_secs_f64());
        for (spot, max, rms, back) in cells {
            println!("  {spot:<13} max {max:.4}  rms {rms:.5}  back to POV-Ray: max {back:.4}");
        }
    }
    Ok(())
}
