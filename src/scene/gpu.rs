//! A light set as one GPU storage buffer: the hierarchy flattened for a
//! stackless walk, then the lights in leaf order, read by the WGSL of
//! [`LIGHT_SET_WGSL`](crate::shader::LIGHT_SET_WGSL).
//!
//! The buffer is an array of 128-byte entries (`SpotlightSetEntry`, eight
//! rows of four 32-bit words):
//!
//! | entry | row 0 | row 1 | row 2 | row 3 | rows 4–7 |
//! |---|---|---|---|---|---|
//! | 0, the header | nodes, lights, first light entry, 0 | | | | |
//! | 1 to nodes: a node | apex box min, cos θ | apex box max, range² | axis, every direction (0/1) | first light entry, light count (0: inner), next entry after the subtree, 0 | |
//! | then the lights | kind (0 spot, 1 cylinder, 2 point), colour | the light's `Gpu…Light` struct | | | |
//!
//! The walk tests each node's bound in `f32`, so the bound is widened
//! here, in `f64`, by far more than that rounding: the apex box by
//! `2^-16` of its largest coordinate, the angle by [`ANGLE_MARGIN`], the
//! range by [`RANGE_MARGIN`] of itself. A node the walk skips then holds no
//! light that reaches the point.

use super::bvh::FlatNode;
use super::light::Light;
use super::LightSet;
use crate::shader::{GpuLightSet, GpuSetEntry};
use std::vec::Vec;

/// Radians added to every node's half angle.
const ANGLE_MARGIN: f64 = 1.0 / 1024.0;
/// Relative widening of every node's range.
const RANGE_MARGIN: f64 = 1.0 / 1024.0;
/// Relative widening of every apex box, of its largest coordinate.
const BOX_MARGIN: f64 = 1.0 / 65536.0;

impl LightSet {
    /// The whole set as one GPU storage buffer, for the WGSL walk of
    /// [`LIGHT_SET_WGSL`](crate::shader::LIGHT_SET_WGSL): its culling
    /// hierarchy flattened, then every light's [`gpu_params`
    /// ](crate::SpotLight::gpu_params) with its colour. The WGSL walk has
    /// no area lights: an [`AreaLight`](crate::AreaLight) is exported as
    /// its centre's light (exact without `area_illumination`).
    ///
    /// ```
    /// use spotlight::glam::Vec3;
    /// use spotlight::{LightSet, PointLight, SpotLight};
    /// let mut set = LightSet::new();
    /// set.push(SpotLight::new(Vec3::Y * 5.0, Vec3::ZERO, 20.0, 30.0, 1.0)?, Vec3::ONE)?;
    /// set.push(PointLight::new(Vec3::X)?, Vec3::new(1.0, 0.5, 0.25))?;
    /// let gpu = set.gpu_params();
    /// assert_eq!(gpu.light_count(), 2);
    /// assert_eq!(gpu.to_bytes().len(), 128 * (1 + gpu.node_count() + 2));
    /// # Ok::<(), spotlight::Error>(())
    /// ```
    pub fn gpu_params(&self) -> GpuLightSet {
        let (lights, colors, bvh) = self.core.parts();
        let nodes = bvh.flatten();
        let first_light = 1 + nodes.len() as u32;
        let mut entries = Vec::with_capacity(1 + nodes.len() + lights.len());
        entries.push(GpuSetEntry::from_words(&[
            nodes.len() as u32,
            lights.len() as u32,
            first_light,
            0,
        ]));
        entries.extend(nodes.iter().map(|n| node_entry(n, first_light)));
        for &i in bvh.order() {
            let (light, color) = (&lights[i as usize], colors[i as usize]);
            let (kind, bytes): (u32, Vec<u8>) = match light {
                Light::Spot(l) => (0, l.gpu_params().to_bytes().to_vec()),
                Light::Cylinder(l) => (1, l.gpu_params().to_bytes().to_vec()),
                Light::Point(l) => (2, l.gpu_params().to_bytes().to_vec()),
                // The WGSL walk has no area lights: their centre's light.
                Light::AreaSpot(a) => (0, a.light().gpu_params().to_bytes().to_vec()),
                Light::AreaCylinder(a) => (1, a.light().gpu_params().to_bytes().to_vec()),
                Light::AreaPoint(a) => (2, a.light().gpu_params().to_bytes().to_vec()),
            };
            let mut words = std::vec![
                kind,
                color[0].to_bits(),
                color[1].to_bits(),
                color[2].to_bits()
            ];
            words.extend(
                bytes
                    .chunks_exact(4)
                    .map(|w| u32::from_ne_bytes([w[0], w[1], w[2], w[3]])),
            );
            entries.push(GpuSetEntry::from_words(&words));
        }
        GpuLightSet::new(entries, nodes.len(), lights.len())
    }
}

/// A node's entry, its bound widened (see the module docs) and rounded
/// outwards to `f32`.
fn node_entry(n: &FlatNode, first_light: u32) -> GpuSetEntry {
    let largest = n
        .apexes
        .min
        .iter()
        .chain(&n.apexes.max)
        .fold(0.0_f64, |m, c| m.max(c.abs()));
    let grow = largest * BOX_MARGIN + f64::from(f32::MIN_POSITIVE);
    let down = |x: f64| f32_towards(x - grow, f64::NEG_INFINITY).to_bits();
    let up = |x: f64| f32_towards(x + grow, f64::INFINITY).to_bits();
    let angle = n.half_angle + ANGLE_MARGIN;
    let every_direction = angle >= core::f64::consts::PI;
    let cos = f32_towards(
        libm::cos(angle.min(core::f64::consts::PI)),
        f64::NEG_INFINITY,
    );
    let range = n.range * (1.0 + RANGE_MARGIN);
    // An unbounded (or f32-overflowing) range is f32::MAX: no infinities
    // in the buffer, which a shader compiler may assume away.
    let range2 = f32_towards(range * range, f64::INFINITY).min(f32::MAX);
    let (first, count) = match n.lights {
        Some((first, count)) => (first_light + first, count),
        None => (0, 0),
    };
    let [a, b, c] = n.axis.map(|x| (x as f32).to_bits());
    GpuSetEntry::from_words(&[
        down(n.apexes.min[0]),
        down(n.apexes.min[1]),
        down(n.apexes.min[2]),
        cos.to_bits(),
        up(n.apexes.max[0]),
        up(n.apexes.max[1]),
        up(n.apexes.max[2]),
        range2.to_bits(),
        a,
        b,
        c,
        u32::from(every_direction),
        first,
        count,
        1 + n.skip,
        0,
    ])
}

/// `x` rounded to an `f32` on the side of `towards` (infinities and NaN
/// as they are; values beyond `f32`'s range to its largest finite one).
fn f32_towards(x: f64, towards: f64) -> f32 {
    let r = x as f32;
    // Kept if exact, NaN, or already on the side asked for.
    let kept = f64::from(r) == x || x.is_nan() || (f64::from(r) > x) == (towards > x);
    let r = if kept {
        r
    } else if towards > x {
        r.next_up()
    } else {
        r.next_down()
    };
    r.clamp(-f32::MAX, f32::MAX)
}

#[cfg(test)]
mod tests {
    use super::f32_towards;

    #[test]
    fn rounding_goes_the_way_asked() {
        for x in [0.1_f64, -0.1, 1.0 / 3.0, -7.3e20, 1e-30] {
            let up = f64::from(f32_towards(x, f64::INFINITY));
            let down = f64::from(f32_towards(x, f64::NEG_INFINITY));
            assert!(down < x && x < up, "{x}: {down} {up}");
            assert_eq!(
                f32_towards(x, f64::INFINITY),
                (down as f32).next_up(),
                "{x}"
            );
        }
        assert_eq!(f32_towards(3.0, f64::INFINITY), 3.0);
        assert_eq!(f32_towards(1e300, f64::INFINITY), f32::MAX);
        assert_eq!(f32_towards(f64::INFINITY, f64::INFINITY), f32::MAX);
    }
}
