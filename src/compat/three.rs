//! three.js's `SpotLight`.

use super::{peer_spot, positive, versine, within, Peer};
use crate::error::{non_negative, Error};
use crate::models::peer::{ConeParams, DistanceParams, Inverse, Shape, Window};

/// `angle` (radians), `penumbra`, `decay`, `distance`.
fn model(angle: f64, penumbra: f64, decay: f64, distance: f64) -> Result<Peer, Error> {
    let angle = positive("angle", angle)?;
    let angle = within("angle", angle, [0.0, super::HALF_PI], "(0, π/2]")?;
    let penumbra = within("penumbra", penumbra, [0.0, 1.0], "[0, 1]")?;
    let decay = non_negative("decay", decay)?;
    let distance = non_negative("distance", distance)?;
    let edge = versine(angle);
    let full = versine(angle * (1.0 - penumbra));
    let cone = if full < edge {
        ConeParams::ramp(Shape::Smoothstep, edge, 1.0 / (edge - full))
    } else {
        // GLSL leaves smoothstep with equal edges undefined; GPUs draw a
        // step, lit on the edge, as GLSL's `step` would.
        ConeParams::ramp(Shape::Step, edge, 0.0)
    };
    // 1 / max(d^decay, 0.01), by division where the power is 1 or 2.
    let inverse = if decay == 0.0 {
        Inverse::None
    } else if decay == 1.0 {
        Inverse::Linear { floor: 0.01 }
    } else if decay == 2.0 {
        Inverse::Square { floor: 0.01 }
    } else {
        Inverse::Power {
            power: decay,
            cap: 100.0,
        }
    };
    let window = if distance > 0.0 {
        Window::Squared
    } else {
        Window::None
    };
    let range = if distance > 0.0 {
        distance
    } else {
        f64::INFINITY
    };
    Ok((
        cone,
        DistanceParams {
            inverse,
            window,
            range,
        },
    ))
}

/// A fit's angle and penumbra; decay 2, no window.
#[cfg(feature = "std")]
fn fit_params([outer, inner]: [f64; 2]) -> (f64, f64, f64, f64) {
    (outer.to_radians(), 1.0 - inner, 2.0, 0.0)
}

peer_spot! {
    /// three.js's `SpotLight`, as its WebGL and WebGPU shaders compute it,
    /// in `f32`, with [`glam::Vec3`] points.
    ///
    /// ```text
    /// factor = smoothstep(cos(angle), cos(angle · (1 − penumbra)), cos θ)
    ///          · 1 / max(d^decay, 0.01)
    ///          · sat(1 − (d / distance)⁴)²          (if distance > 0)
    /// ```
    ///
    /// with GLSL's smoothstep, θ the angle from the axis and `d` the
    /// distance to the light; three.js multiplies this by `intensity`
    /// (candela). Read from three.js's shader chunk `lights_pars_begin`
    /// (`getSpotAttenuation`, `getDistanceAttenuation`; r155 and later,
    /// where lights are physically based). three.js's defaults are
    /// `angle = π/3`, `penumbra = 0`, `decay = 2`, `distance = 0` (no
    /// window). For a `decay` other than 0, 1 or 2 the power is computed as
    /// `2^z` and kept within `[2^-64, 2^64]`: where the exact factor is
    /// below `2^-64`, this gives `2^-64`.
    ///
    /// `penumbra == 0` gives GLSL's smoothstep equal edges, which GLSL
    /// leaves undefined: here it is a hard edge, lit on the edge itself, as
    /// GPUs draw it.
    ///
    /// # Errors
    /// [`Error::NotPositive`] for `angle <= 0`, [`Error::OutOfRange`] for
    /// `angle > π/2` (three.js's bound; wider angles throw light backwards
    /// there) or `penumbra` outside `[0, 1]`, [`Error::Negative`] for a
    /// negative `decay` or `distance`.
    ///
    /// ```
    /// use spotlight::{compat::ThreeSpot, glam::Vec3};
    /// let light = ThreeSpot::new(Vec3::ZERO, Vec3::Z, 1.0, 0.5, 2.0, 0.0)?;
    /// assert_eq!(light.intensity(Vec3::new(0.0, 0.0, 2.0)), 0.25);
    /// assert_eq!(light.intensity(Vec3::new(0.0, 0.0, 0.05)), 100.0); // 1 / max(d², 0.01)
    /// # Ok::<(), spotlight::Error>(())
    /// ```
    ThreeSpot, DThreeSpot; from model; fit super::angle_space, fit_params;
    {
        angle: value, "the cone's half angle in radians";
        penumbra: value, "the fraction of the cone that fades, in `[0, 1]`";
        decay: value, "the exponent of the distance (2 is physical)";
        distance: value, "where the light ends, or 0 for nowhere";
    }
}
