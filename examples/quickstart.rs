//! The README's quick start: one spotlight, a few angles, one batch call.
//!
//! ```text
//! cargo run --example quickstart
//! ```

use spotlight::glam::Vec3;
use spotlight::SpotLight;

fn main() -> Result<(), spotlight::Error> {
    // The documentation's example: 10 units above the origin, pointing
    // straight down, full intensity to 10°, nothing from 20° on.
    let light = SpotLight::new(Vec3::new(0.0, 0.0, 10.0), Vec3::ZERO, 10.0, 20.0, 0.0)?;

    // By angle: `intensity_cos` takes the cosine of the angle from the axis.
    for degrees in [0.0_f32, 5.0, 10.0, 12.5, 15.0, 17.5, 20.0, 30.0] {
        let a = light.intensity_cos(degrees.to_radians().cos());
        println!("{degrees:>5}°  {a:.5}");
    }

    // By point: four points on the plane z = 0, as structure-of-arrays.
    let xs = [0.0, 1.0, 2.0, 3.0];
    let (ys, zs) = ([0.0; 4], [0.0; 4]);
    let mut out = [0.0; 4];
    light.intensity_batch(&xs, &ys, &zs, &mut out)?;
    println!("x = {xs:?} on z = 0: {out:.5?}");
    Ok(())
}
