//! Godot 4's `SpotLight3D`.

use super::{peer_spot, positive, within, Peer};
use crate::curves::angle::cos_and_versine_deg;
use crate::error::{non_negative, Error};
use crate::models::peer::{ConeParams, DistanceParams, Inverse, Shape, Window};

/// Godot's floor on the rim: `max(0.0001, rim)`.
const RIM_FLOOR: f64 = 1e-4;

/// Godot's floor on the distance in `pow(max(d, 0.0001), −decay)`.
const DISTANCE_FLOOR: f64 = 1e-4;

/// `spot_angle` (degrees), `spot_attenuation`, `range`, `attenuation`.
fn model(
    spot_angle: f64,
    spot_attenuation: f64,
    range: f64,
    attenuation: f64,
) -> Result<Peer, Error> {
    let angle = positive("spot_angle", spot_angle)?;
    let angle = within("spot_angle", angle, [0.0, 90.0], "(0, 90]")?;
    // Godot stores the cone's exponent as 1 / spot_attenuation.
    let exponent = 1.0 / positive("spot_attenuation", spot_attenuation)?;
    // Godot's inv_radius = 1 / max(0.001, range).
    let range = positive("range", range)?.max(0.001);
    let decay = non_negative("attenuation", attenuation)?;
    let (_, edge) = cos_and_versine_deg(angle);
    let cone = ConeParams {
        exponent,
        rim_floor: RIM_FLOOR,
        ..ConeParams::ramp(Shape::Rim, edge, 1.0 / edge)
    };
    let inverse = if decay == 0.0 {
        Inverse::None
    } else if decay == 1.0 {
        Inverse::Linear {
            floor: DISTANCE_FLOOR,
        }
    } else if decay == 2.0 {
        Inverse::Square {
            floor: DISTANCE_FLOOR * DISTANCE_FLOOR,
        }
    } else {
        Inverse::Power {
            power: decay,
            cap: libm::pow(DISTANCE_FLOOR, -decay),
        }
    };
    let distance = DistanceParams {
        inverse,
        window: Window::Squared,
        range,
    };
    Ok((cone, distance))
}

/// Godot's fit space: the angle in degrees and the cone's softness.
#[cfg(feature = "std")]
fn fit_space(radius: f64, falloff: f64) -> super::FitSpace {
    let outer = super::angle_space(radius, falloff).start[0];
    super::FitSpace {
        start: [outer, 1.0],
        lo: [1e-3, 0.01],
        hi: [90.0, 10.0],
    }
}

/// A fit's angle and softness; a range too far to matter, inverse square.
#[cfg(feature = "std")]
fn fit_params([angle, softness]: [f64; 2]) -> (f64, f64, f64, f64) {
    (angle, softness, super::FAR, 2.0)
}

peer_spot! {
    /// Godot 4's `SpotLight3D`, as its forward renderers' shaders compute
    /// it, in `f32`, with [`glam::Vec3`] points.
    ///
    /// ```text
    /// factor = (1 − rim^(1/spot_attenuation)) · max(1 − (d/range)⁴, 0)² · max(d, 0.0001)^(−attenuation)
    /// rim    = max(0.0001, (1 − max(cos θ, cos spot_angle)) / (1 − cos spot_angle))
    /// ```
    ///
    /// with θ the angle from the axis and `d` the distance to the light;
    /// Godot multiplies this by `light_energy`. Read from Godot 4's
    /// `servers/rendering/renderer_rd/shaders/scene_forward_lights_inc.glsl`
    /// (`light_process_spot`, `get_omni_attenuation`) and
    /// `storage_rd/light_storage.cpp` (which stores the cone's exponent as
    /// `1 / spot_attenuation` and `1 / max(0.001, range)`).
    ///
    /// The parameters are `Light3D`'s: `spot_angle` is `PARAM_SPOT_ANGLE`
    /// (the half angle, degrees), `spot_attenuation` is
    /// `PARAM_SPOT_ATTENUATION` (the cone's softness, the inspector's
    /// `spot_angle_attenuation`), `range` is `PARAM_RANGE` and
    /// `attenuation` is `PARAM_ATTENUATION` (the distance's exponent, the
    /// inspector's `spot_attenuation`). Godot's defaults are 45°, 1, 5 and
    /// 1 (so `1/d`, not `1/d²`).
    ///
    /// The rim's floor of 0.0001 is Godot's: on the axis the cone factor
    /// is `1 − 0.0001^(1/spot_attenuation)` (0.9999 by default), not 1.
    /// For an `attenuation` other than 0, 1 or 2 the distance's power is
    /// computed as `2^z` and kept within `[2^-64, 2^64]`: where the exact
    /// factor is below `2^-64` (far away with a huge exponent), this gives
    /// `2^-64`.
    ///
    /// # Errors
    /// [`Error::NotPositive`] for `spot_angle <= 0` (Godot divides by
    /// zero there), `spot_attenuation <= 0` or `range <= 0`,
    /// [`Error::OutOfRange`] for `spot_angle > 90` (this crate's cones end
    /// by 90°; Godot allows 180), [`Error::Negative`] for `attenuation < 0`.
    GodotSpot, DGodotSpot; from model; fit fit_space, fit_params;
    {
        spot_angle: value, "the cone's half angle in degrees";
        spot_attenuation: value, "the cone's softness, 1 over the rim's exponent";
        range: value, "the distance where the light ends";
        attenuation: value, "the exponent of the distance";
    }
}
