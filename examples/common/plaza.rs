//! The plaza: a varied scene of many lights for the many-light sampler
//! (`examples/many_lights.rs`, `tests/many_lights.rs`, `benches/scene.rs`).
//! Street lamps (spots pointing down, cones of 15–60°, bands, tightness,
//! classic fade), floodlights far up and away, bulbs (point lights with
//! the inverse-square fade: they reach everywhere, weakly) and cylinder
//! beams, with colours whose luminances span two decades, on a square
//! floor of one light per 16 square units.
#![allow(dead_code)]

// The crate that includes this file declares `mod rng` (tests/common/rng.rs).
use super::rng;

/// What a light of the plaza is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Lamp,
    Flood,
    Bulb,
    Beam,
}

/// One light, as plain parameters (angles in degrees; `fade` is
/// `(fade_distance, fade_power)`).
#[derive(Clone, Copy, Debug)]
pub struct PlazaLight {
    pub kind: Kind,
    pub location: [f64; 3],
    pub target: [f64; 3],
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
    pub fade: (f64, f64),
    pub color: [f64; 3],
}

/// The side of the plaza for `n` lights.
pub fn side(n: usize) -> f64 {
    4.0 * (n as f64).sqrt()
}

/// `n` lights over a plaza of side [`side`]`(n)` with its corner at the
/// origin, the floor `z = 0`.
pub fn plaza(n: usize, seed: u64) -> Vec<PlazaLight> {
    let mut rng = rng::Rng::new(seed);
    let s = side(n);
    (0..n)
        .map(|_| {
            let (x, y) = (rng.uniform(0.0, s), rng.uniform(0.0, s));
            let brightness = 10f64.powf(rng.uniform(0.0, 2.0));
            let tint = [
                rng.uniform(0.6, 1.0),
                rng.uniform(0.5, 1.0),
                rng.uniform(0.3, 1.0),
            ];
            let color = tint.map(|c| c * brightness);
            let kind = match rng.below(20) {
                0..=9 => Kind::Lamp,
                10..=11 => Kind::Flood,
                12..=16 => Kind::Bulb,
                _ => Kind::Beam,
            };
            match kind {
                Kind::Lamp => {
                    let falloff = rng.uniform(15.0, 60.0);
                    PlazaLight {
                        kind,
                        location: [x, y, rng.uniform(5.0, 9.0)],
                        target: [x + rng.uniform(-1.0, 1.0), y + rng.uniform(-1.0, 1.0), 0.0],
                        radius: falloff * rng.uniform(0.3, 0.9),
                        falloff,
                        tightness: rng.pick(&[0.0, 0.0, 2.0, 7.3, 20.0]),
                        fade: (rng.uniform(4.0, 12.0), rng.pick(&[1.0, 2.0, 3.0])),
                        color,
                    }
                }
                Kind::Flood => {
                    let falloff = rng.uniform(8.0, 25.0);
                    let away = rng.uniform(0.5, 1.0) * s;
                    let angle = rng.uniform(0.0, core::f64::consts::TAU);
                    PlazaLight {
                        kind,
                        location: [
                            x + away * angle.cos(),
                            y + away * angle.sin(),
                            rng.uniform(20.0, 40.0),
                        ],
                        target: [x, y, 0.0],
                        radius: falloff * 0.7,
                        falloff,
                        tightness: rng.pick(&[0.0, 1.0]),
                        fade: (0.0, 0.0),
                        color: color.map(|c| c * 0.2),
                    }
                }
                Kind::Bulb => PlazaLight {
                    kind,
                    location: [x, y, rng.uniform(2.0, 4.0)],
                    target: [x, y, 0.0],
                    radius: 0.0,
                    falloff: 0.0,
                    tightness: 0.0,
                    fade: (0.0, 2.0),
                    color: color.map(|c| c * 4.0),
                },
                Kind::Beam => {
                    let radius = rng.uniform(0.5, 2.0);
                    PlazaLight {
                        kind,
                        location: [x, y, 30.0],
                        target: [x + rng.uniform(-5.0, 5.0), y + rng.uniform(-5.0, 5.0), 0.0],
                        radius,
                        falloff: radius + rng.uniform(0.5, 2.0),
                        tightness: rng.pick(&[0.0, 1.0, 5.0]),
                        fade: (0.0, 0.0),
                        color: color.map(|c| c * 0.5),
                    }
                }
            }
        })
        .collect()
}

/// `count` random points of the plaza's floor (a margin of 1 inside).
pub fn floor_points(n: usize, count: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = rng::Rng::new(seed);
    let s = side(n);
    (0..count)
        .map(|_| [rng.uniform(1.0, s - 1.0), rng.uniform(1.0, s - 1.0), 0.0])
        .collect()
}

/// The plaza's lights as a `LightSet` (`f32`, the width of the example
/// and the benchmark).
#[allow(dead_code)] // the tests build both widths with `plaza_set!`
pub fn light_set(lights: &[PlazaLight]) -> spotlight::LightSet {
    use spotlight::glam::Vec3;
    use spotlight::{CylinderLight, Light, LightSet, PointLight, SpotLight};
    crate::plaza_set!(
        lights,
        LightSet,
        Light,
        SpotLight,
        CylinderLight,
        PointLight,
        Vec3,
        f32
    )
}

/// Builds a set of the plaza's lights in one width: `plaza_set!(lights,
/// LightSet, Light, SpotLight, CylinderLight, PointLight, Vec3, f32)`
/// (with this file as module `plaza`).
#[macro_export]
macro_rules! plaza_set {
    ($lights:expr, $Set:ident, $Light:ident, $Spot:ident, $Cyl:ident, $Point:ident, $V:ident, $F:ident) => {{
        let v = |a: [f64; 3]| $V::new(a[0] as $F, a[1] as $F, a[2] as $F);
        let mut set = $Set::new();
        for l in $lights {
            let (d, n) = (l.fade.0 as $F, l.fade.1 as $F);
            let light: $Light = match l.kind {
                $crate::plaza::Kind::Lamp | $crate::plaza::Kind::Flood => {
                    $Spot::builder(v(l.location), v(l.target))
                        .radius(l.radius as $F)
                        .falloff(l.falloff as $F)
                        .tightness(l.tightness as $F)
                        .fade(d, n)
                        .build()
                        .expect("a valid spot")
                        .into()
                }
                $crate::plaza::Kind::Bulb => $Point::builder(v(l.location))
                    .fade(d, n)
                    .build()
                    .expect("a valid bulb")
                    .into(),
                $crate::plaza::Kind::Beam => $Cyl::builder(v(l.location), v(l.target))
                    .radius(l.radius as $F)
                    .falloff(l.falloff as $F)
                    .tightness(l.tightness as $F)
                    .build()
                    .expect("a valid beam")
                    .into(),
            };
            set.push(light, v(l.color)).expect("a valid colour");
        }
        set
    }};
}
