//! The independent reference for `spotlight::compat`: each renderer's spot
//! light factor (cone factor × distance factor) transcribed in `f64` from
//! the types' documentation (and the renderers' own sources as the
//! documentation cites them), without any of the crate's code; the
//! tolerance of the accuracy tiers adapted to these factors; and, re-exported,
//! the tests' seeded PRNG (SplitMix64, `tests/common/rng.rs`).
//!
//! Every formula is written in the renderer's own form. Cosines that are
//! used as values (LuxCore's `1/cos θ`) come from a normalised dot product;
//! every *difference* of cosines `cos θ − cos X` that a formula contains
//! (the place where narrow cones lose everything to cancellation) is
//! computed as the difference of versines `(1 − cos X) − (1 − cos θ)`,
//! with `1 − cos θ = |d×a|² / (|d| (|d| + d·a))` from the point and
//! `1 − cos X = 2 sin²(X/2)` from the parameter, so that the reference is
//! exact to `f64` rounding at every cone width, down to 0.01° and below.
#![allow(dead_code)]

use std::f64::consts::{FRAC_PI_2, PI};

use crate::common::Tier;

#[path = "vector.rs"]
mod vector;
pub use vector::{cross, dot, norm, normalized, sub};

/// Every inverse distance factor is capped here next to the light.
pub const INVERSE_CAP: f64 = 18_446_744_073_709_551_616.0; // 2^64

// ---------------------------------------------------------------------------
// Small helpers.

/// `1 − cos x = 2 sin²(x/2)`, without cancellation.
pub fn versine(x: f64) -> f64 {
    let s = (0.5 * x).sin();
    2.0 * s * s
}

/// The angle in `[0, π]` whose versine is `u`.
pub fn angle_of_versine(u: f64) -> f64 {
    2.0 * (0.5 * u).max(0.0).sqrt().min(1.0).asin()
}

/// GLSL's `saturate`.
pub fn sat(x: f64) -> f64 {
    x.clamp(0.0, 1.0)
}

/// The smoothstep cubic `t²(3 − 2t)` of `t` already in `[0, 1]`.
pub fn cubic(t: f64) -> f64 {
    t * t * (3.0 - 2.0 * t)
}

/// A unit vector perpendicular to the unit vector `a`.
pub fn perpendicular(a: [f64; 3]) -> [f64; 3] {
    let helper = if a[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    normalized(cross(a, helper))
}

/// The offset of length `dist` at angle `theta` from the unit axis `a`,
/// towards the unit vector `e` perpendicular to it.
pub fn offset_at(a: [f64; 3], e: [f64; 3], theta: f64, dist: f64) -> [f64; 3] {
    let (s, c) = theta.sin_cos();
    [0, 1, 2].map(|i| dist * (a[i] * c + e[i] * s))
}

// ---------------------------------------------------------------------------
// The tests' seeded PRNG (SplitMix64), so every run draws the same samples.

#[path = "rng.rs"]
mod rng;
pub use rng::Rng;

// ---------------------------------------------------------------------------
// The direction of a point as the formulas need it.

/// `cos θ`, the versine `1 − cos θ` (exact) and θ itself.
#[derive(Clone, Copy, Debug)]
pub struct Dir {
    pub c: f64,
    pub u: f64,
    pub theta: f64,
}

impl Dir {
    /// The direction of the offset `d` (not zero) from the unit axis `a`.
    pub fn of_offset(d: [f64; 3], a: [f64; 3]) -> Dir {
        let n = norm(d);
        let k = dot(d, a);
        let x = cross(d, a);
        let s2 = dot(x, x);
        let c = k / n;
        // 1 − cos θ = (n² − k²) / (n (n + k)) = |d×a|² / (n (n + k)):
        // exact near the axis; behind the light 1 − c has no cancellation.
        let u = if k > 0.0 { s2 / (n * (n + k)) } else { 1.0 - c };
        Dir {
            c,
            u,
            theta: s2.sqrt().atan2(k),
        }
    }

    /// The direction at angle θ from the axis (a point rotated to θ).
    pub fn at_angle(theta: f64) -> Dir {
        Dir {
            c: theta.cos(),
            u: versine(theta),
            theta,
        }
    }
}

// ---------------------------------------------------------------------------
// The renderers' parameters, as given to the crate's constructors.

/// The parameters of one profile, in the order and units of its `new`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Params {
    /// Degrees.
    Mitsuba { cutoff_angle: f64, beam_width: f64 },
    /// Full angle in radians; blend in [0, 1].
    Cycles { spot_size: f64, spot_blend: f64 },
    /// Degrees.
    LuxCore {
        cone_angle: f64,
        cone_delta_angle: f64,
    },
    /// Degrees.
    Pbrt {
        cone_angle: f64,
        cone_delta_angle: f64,
    },
    /// Degrees.
    Pbrt3 {
        cone_angle: f64,
        cone_delta_angle: f64,
    },
    /// Radians.
    Gltf {
        inner_cone_angle: f64,
        outer_cone_angle: f64,
        range: Option<f64>,
    },
    /// Radians.
    Three {
        angle: f64,
        penumbra: f64,
        decay: f64,
        distance: f64,
    },
    /// Radians.
    Filament {
        inner: f64,
        outer: f64,
        falloff: f64,
    },
    /// Radians.
    Bevy {
        inner_angle: f64,
        outer_angle: f64,
        range: f64,
    },
    /// Degrees.
    Unreal {
        inner_cone_angle: f64,
        outer_cone_angle: f64,
        attenuation_radius: f64,
    },
    /// Degrees.
    Godot {
        spot_angle: f64,
        spot_attenuation: f64,
        range: f64,
        attenuation: f64,
    },
}

// ---------------------------------------------------------------------------
// The cone factors.

/// A cone factor's constants, each renderer's own quantities (cosine
/// differences kept as versines).
#[derive(Clone, Copy, Debug)]
enum Cone {
    /// Mitsuba 3: linear in θ from `beam` (1) to `cutoff` (0), radians.
    Mitsuba { beam: f64, cutoff: f64 },
    /// Cycles: `smoothstep((c − cos h) / ((1 − cos h) blend))`, `h` the half
    /// angle; `v_half = 1 − cos h`.
    Cycles { v_half: f64, blend: f64 },
    /// LuxCore: `0` below `cosTotalWidth`, `1` above `cosFalloffStart`,
    /// `δ⁴` between, then `/ cos θ`, the tests in the order of LuxCore's
    /// `LocalFalloff` (`slg/lights/spotlight.cpp`). Where
    /// `conedeltaangle > 2·coneangle` the falloff would start beyond the
    /// edge (`cosFalloffStart < cosTotalWidth`): LuxCore's test for 1 comes
    /// first, so the cone is a step lit up to its edge. (The doc
    /// comment's `clamp((c − cos cone)/(cos(cone − delta) − cos cone), 0, 1)`
    /// would give 0 there: its denominator is negative.)
    LuxCore { v_total: f64, v_start: f64 },
    /// pbrt-v4: `SmoothStep(cosFalloffEnd, cosFalloffStart, c)`.
    Pbrt4 { v_end: f64, v_start: f64 },
    /// pbrt-v3: `0` below `cosTotalWidth`, `1` from `cosFalloffStart`, `δ⁴`.
    Pbrt3 { v_total: f64, v_start: f64 },
    /// glTF, Filament, Bevy, Unreal: `sat(c·scale + offset)²` with
    /// `offset = −cos(outer)·scale`.
    ScaleOffset { v_outer: f64, scale: f64 },
    /// three.js: GLSL `smoothstep(cos(angle), cos(angle (1 − penumbra)), c)`.
    Three { v_outer: f64, v_inner: f64 },
    /// Godot: `1 − rim^exponent`, `rim = max(1e-4, (1 − max(c, cos A)) / (1 − cos A))`.
    Godot { v_angle: f64, exponent: f64 },
}

impl Cone {
    fn new(p: &Params) -> Cone {
        match *p {
            Params::Mitsuba {
                cutoff_angle,
                beam_width,
            } => Cone::Mitsuba {
                beam: beam_width.to_radians(),
                cutoff: cutoff_angle.to_radians(),
            },
            Params::Cycles {
                spot_size,
                spot_blend,
            } => Cone::Cycles {
                v_half: versine(0.5 * spot_size),
                blend: spot_blend,
            },
            Params::LuxCore {
                cone_angle,
                cone_delta_angle,
            } => Cone::LuxCore {
                // cosTotalWidth = cos(coneangle),
                // cosFalloffStart = cos(coneangle − conedeltaangle).
                v_total: versine(cone_angle.to_radians()),
                v_start: versine((cone_angle - cone_delta_angle).to_radians()),
            },
            Params::Pbrt {
                cone_angle,
                cone_delta_angle,
            } => Cone::Pbrt4 {
                v_end: versine(cone_angle.to_radians()),
                v_start: versine((cone_angle - cone_delta_angle).to_radians()),
            },
            Params::Pbrt3 {
                cone_angle,
                cone_delta_angle,
            } => Cone::Pbrt3 {
                v_total: versine(cone_angle.to_radians()),
                v_start: versine((cone_angle - cone_delta_angle).to_radians()),
            },
            Params::Gltf {
                inner_cone_angle,
                outer_cone_angle,
                ..
            } => {
                let (vi, vo) = (versine(inner_cone_angle), versine(outer_cone_angle));
                // scale = 1 / max(0.001, cos inner − cos outer).
                Cone::ScaleOffset {
                    v_outer: vo,
                    scale: 1.0 / (vo - vi).max(0.001),
                }
            }
            Params::Three {
                angle, penumbra, ..
            } => Cone::Three {
                v_outer: versine(angle),
                v_inner: versine(angle * (1.0 - penumbra)),
            },
            Params::Filament { inner, outer, .. } => {
                // Filament's clamps: |angle| to [0.5°, π/2], inner <= outer.
                let least = 0.5f64.to_radians();
                let outer = outer.abs().clamp(least, FRAC_PI_2);
                let inner = inner.abs().clamp(least, FRAC_PI_2).min(outer);
                let (vi, vo) = (versine(inner), versine(outer));
                Cone::ScaleOffset {
                    v_outer: vo,
                    scale: 1.0 / (vo - vi).max(1.0 / 1024.0),
                }
            }
            Params::Bevy {
                inner_angle,
                outer_angle,
                ..
            } => {
                let (vi, vo) = (versine(inner_angle), versine(outer_angle));
                Cone::ScaleOffset {
                    v_outer: vo,
                    scale: 1.0 / (vo - vi).max(1e-4),
                }
            }
            Params::Unreal {
                inner_cone_angle,
                outer_cone_angle,
                ..
            } => {
                // Unreal's clamps: inner to [0°, 89°]; outer (radians) to
                // [inner + 0.001, 89° + 0.001].
                let inner = inner_cone_angle.clamp(0.0, 89.0).to_radians();
                let outer = outer_cone_angle
                    .to_radians()
                    .clamp(inner + 0.001, 89f64.to_radians() + 0.001);
                let (vi, vo) = (versine(inner), versine(outer));
                // sat((c − cos outer) / (cos inner − cos outer))².
                Cone::ScaleOffset {
                    v_outer: vo,
                    scale: 1.0 / (vo - vi),
                }
            }
            Params::Godot {
                spot_angle,
                spot_attenuation,
                ..
            } => Cone::Godot {
                v_angle: versine(spot_angle.to_radians()),
                exponent: 1.0 / spot_attenuation,
            },
        }
    }

    /// The cone factor in direction `dir`.
    fn at(&self, dir: &Dir) -> f64 {
        // Every cone here ends by 90°: nothing at or behind the light's
        // plane.
        if dir.c <= 0.0 {
            return 0.0;
        }
        let u = dir.u;
        match *self {
            Cone::Mitsuba { beam, cutoff } => {
                let theta = dir.theta;
                if theta <= beam {
                    1.0 // the beam test, cos θ >= cos(beam_width), first
                } else if theta >= cutoff {
                    0.0
                } else {
                    (cutoff - theta) / (cutoff - beam)
                }
            }
            Cone::Cycles { v_half, blend } => {
                // c − cos(size/2)
                let t = v_half - u;
                if blend == 0.0 {
                    // ±inf clamped: a step, dark on the edge.
                    if t > 0.0 {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    cubic(sat(t / (v_half * blend)))
                }
            }
            Cone::LuxCore { v_total, v_start } => {
                // CosTheta < cosTotalWidth: 0.
                if u > v_total {
                    return 0.0;
                }
                // CosTheta > cosFalloffStart: 1.
                let falloff = if u < v_start {
                    1.0
                } else {
                    let num = v_total - u; // c − cosTotalWidth
                    let den = v_total - v_start; // cosFalloffStart − cosTotalWidth
                    if den == 0.0 {
                        0.0 // 0/0 on an edge of zero width: dark (the limit)
                    } else {
                        let delta = num / den;
                        delta * delta * delta * delta
                    }
                };
                // The crate caps LuxCore's 1/cos θ at 2^32 next to 90°
                // (documented on `LuxCoreSpot`), so that it stays finite.
                falloff / dir.c.max(COS_FLOOR)
            }
            Cone::Pbrt4 { v_end, v_start } => {
                if v_end == v_start {
                    // SmoothStep(a, a, x) = x < a ? 0 : 1.
                    if u > v_end {
                        0.0
                    } else {
                        1.0
                    }
                } else {
                    cubic(sat((v_end - u) / (v_end - v_start)))
                }
            }
            Cone::Pbrt3 { v_total, v_start } => {
                if u > v_total {
                    0.0 // cosTheta < cosTotalWidth
                } else if u <= v_start {
                    1.0 // cosTheta >= cosFalloffStart
                } else {
                    let delta = (v_total - u) / (v_total - v_start);
                    (delta * delta) * (delta * delta)
                }
            }
            Cone::ScaleOffset { v_outer, scale } => {
                // c·scale + offset = (c − cos outer)·scale.
                let x = sat((v_outer - u) * scale);
                x * x
            }
            Cone::Three { v_outer, v_inner } => {
                if v_outer == v_inner {
                    // Equal edges: a step lit on the edge, as GPUs draw it.
                    if u <= v_outer {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    cubic(sat((v_outer - u) / (v_outer - v_inner)))
                }
            }
            Cone::Godot { v_angle, exponent } => {
                // (1 − max(c, cos A)) / (1 − cos A)
                let rim = (u.min(v_angle) / v_angle).max(1e-4);
                1.0 - rim.powf(exponent)
            }
        }
    }

    /// The angles (radians) where the cone factor has a corner or a jump,
    /// as (start, end) of its transition, and 90°.
    fn edges(&self) -> [f64; 3] {
        let (a, b) = match *self {
            Cone::Mitsuba { beam, cutoff } => (beam, cutoff),
            Cone::Cycles { v_half, blend } => (
                angle_of_versine(v_half * (1.0 - blend)),
                angle_of_versine(v_half),
            ),
            Cone::LuxCore { v_total, v_start } => {
                let total = angle_of_versine(v_total);
                if v_start > v_total {
                    // The falloff would start beyond the edge: a step there.
                    (total, total)
                } else {
                    (angle_of_versine(v_start), total)
                }
            }
            Cone::Pbrt4 { v_end, v_start } => (angle_of_versine(v_start), angle_of_versine(v_end)),
            Cone::Pbrt3 { v_total, v_start } => {
                (angle_of_versine(v_start), angle_of_versine(v_total))
            }
            Cone::ScaleOffset { v_outer, scale } => (
                angle_of_versine(v_outer - 1.0 / scale),
                angle_of_versine(v_outer),
            ),
            Cone::Three { v_outer, v_inner } => {
                (angle_of_versine(v_inner), angle_of_versine(v_outer))
            }
            Cone::Godot { v_angle, .. } => {
                (angle_of_versine(1e-4 * v_angle), angle_of_versine(v_angle))
            }
        };
        [a.min(b), a.max(b), FRAC_PI_2]
    }
}

// ---------------------------------------------------------------------------
// The distance factors.

#[derive(Clone, Copy, Debug)]
enum Distance {
    /// `1/d²` (Mitsuba, Cycles, LuxCore, pbrt).
    InverseSquare,
    /// glTF: `clamp(1 − (d/range)⁴, 0, 1) / d²` (the window not squared).
    Gltf { range: Option<f64> },
    /// three.js: `1 / max(d^decay, 0.01) · sat(1 − (d/distance)⁴)²` if
    /// distance > 0.
    Three { decay: f64, distance: f64 },
    /// Filament and Bevy: `sat(1 − (d²/r²)²)² / max(d², 1e-4)`.
    SquareFalloff { range: f64 },
    /// Unreal: `sat(1 − (d²/R²)²)² / (d² + 1)`.
    Unreal { radius: f64 },
    /// Godot: `max(1 − (d/range')⁴, 0)² · max(d, 1e-4)^(−attenuation)`,
    /// `range' = max(0.001, range)`.
    Godot { range: f64, attenuation: f64 },
}

/// An inverse factor with the cap next to the light.
/// `LuxCoreSpot`'s documented floor on `cos θ` in its `1 / cos θ`: `2^-32`.
const COS_FLOOR: f64 = 1.0 / 4_294_967_296.0;

fn capped(x: f64) -> f64 {
    x.min(INVERSE_CAP)
}

/// A power-form inverse factor (`d^(−n)` for an exponent other than 0, 1
/// or 2), which the types document as kept within `[2^-64, 2^64]`.
fn powered(x: f64) -> f64 {
    x.clamp(1.0 / INVERSE_CAP, INVERSE_CAP)
}

/// Whether a decay or attenuation exponent takes the power form.
fn power_form(n: f64) -> bool {
    n != 0.0 && n != 1.0 && n != 2.0
}

impl Distance {
    fn new(p: &Params) -> Distance {
        match *p {
            Params::Mitsuba { .. }
            | Params::Cycles { .. }
            | Params::LuxCore { .. }
            | Params::Pbrt { .. }
            | Params::Pbrt3 { .. } => Distance::InverseSquare,
            Params::Gltf { range, .. } => Distance::Gltf { range },
            Params::Three {
                decay, distance, ..
            } => Distance::Three { decay, distance },
            Params::Filament { falloff, .. } => Distance::SquareFalloff { range: falloff },
            Params::Bevy { range, .. } => Distance::SquareFalloff { range },
            Params::Unreal {
                attenuation_radius, ..
            } => Distance::Unreal {
                radius: attenuation_radius,
            },
            Params::Godot {
                range, attenuation, ..
            } => Distance::Godot {
                range: range.max(0.001),
                attenuation,
            },
        }
    }

    /// The distance factor at distance `d > 0`.
    fn at(&self, d: f64) -> f64 {
        match *self {
            Distance::InverseSquare => capped(1.0 / (d * d)),
            Distance::Gltf { range } => {
                let window = match range {
                    None => 1.0,
                    Some(r) => (1.0 - (d / r).powi(4)).clamp(0.0, 1.0),
                };
                window * capped(1.0 / (d * d))
            }
            Distance::Three { decay, distance } => {
                let inverse = 1.0 / d.powf(decay).max(0.01);
                let inverse = if power_form(decay) {
                    powered(inverse)
                } else {
                    capped(inverse)
                };
                let window = if distance > 0.0 {
                    let w = sat(1.0 - (d / distance).powi(4));
                    w * w
                } else {
                    1.0
                };
                inverse * window
            }
            Distance::SquareFalloff { range } => {
                let x = d * d / (range * range);
                let w = sat(1.0 - x * x);
                w * w * capped(1.0 / (d * d).max(1e-4))
            }
            Distance::Unreal { radius } => {
                let x = d * d / (radius * radius);
                let w = sat(1.0 - x * x);
                w * w / (d * d + 1.0)
            }
            Distance::Godot { range, attenuation } => {
                let w = (1.0 - (d / range).powi(4)).max(0.0);
                let inverse = d.max(1e-4).powf(-attenuation);
                let inverse = if power_form(attenuation) {
                    powered(inverse)
                } else {
                    capped(inverse)
                };
                w * w * inverse
            }
        }
    }

    /// Distances where the factor has a corner (range ends, floors).
    fn edges(&self) -> Vec<f64> {
        match *self {
            Distance::InverseSquare => vec![],
            Distance::Gltf { range } => range.into_iter().collect(),
            Distance::Three { decay, distance } => {
                let mut e = vec![];
                if decay > 0.0 {
                    e.push(0.01f64.powf(1.0 / decay));
                }
                if distance > 0.0 {
                    e.push(distance);
                }
                e
            }
            Distance::SquareFalloff { range } => vec![range, 0.01],
            Distance::Unreal { radius } => vec![radius],
            Distance::Godot { range, .. } => vec![range, 1e-4],
        }
    }
}

// ---------------------------------------------------------------------------
// A light.

/// One exact value: the factor, the angle and the distance of the point.
#[derive(Clone, Copy, Debug)]
pub struct Exact {
    pub value: f64,
    pub cone: f64,
    pub distance_factor: f64,
    pub theta: f64,
    pub dist: f64,
}

/// A renderer's spot light, exactly.
#[derive(Clone, Copy, Debug)]
pub struct RefLight {
    pub location: [f64; 3],
    pub axis: [f64; 3],
    pub params: Params,
    cone: Cone,
    distance: Distance,
}

impl RefLight {
    pub fn new(location: [f64; 3], point_at: [f64; 3], params: Params) -> RefLight {
        RefLight {
            location,
            axis: normalized(sub(point_at, location)),
            params,
            cone: Cone::new(&params),
            distance: Distance::new(&params),
        }
    }

    /// The cone factor at angle θ (radians).
    pub fn cone_at_angle(&self, theta: f64) -> f64 {
        self.cone.at(&Dir::at_angle(theta))
    }

    /// The distance factor at distance `d > 0`.
    pub fn distance_at(&self, d: f64) -> f64 {
        self.distance.at(d)
    }

    /// The exact factor at a point, with its angle and distance.
    pub fn at_point(&self, point: [f64; 3]) -> Exact {
        let d = sub(point, self.location);
        let dist = norm(d);
        if dist == 0.0 {
            return Exact {
                value: 0.0,
                cone: 0.0,
                distance_factor: 0.0,
                theta: 0.0,
                dist,
            };
        }
        let dir = Dir::of_offset(d, self.axis);
        let cone = self.cone.at(&dir);
        let distance_factor = self.distance.at(dist);
        Exact {
            value: if cone == 0.0 {
                0.0
            } else {
                cone * distance_factor
            },
            cone,
            distance_factor,
            theta: dir.theta,
            dist,
        }
    }

    /// The cone's corner and jump angles (radians), 90° included.
    pub fn edges(&self) -> [f64; 3] {
        self.cone.edges()
    }

    /// The distance factor's corners.
    pub fn distance_edges(&self) -> Vec<f64> {
        self.distance.edges()
    }

    /// The widest lit angle.
    pub fn lit_extent(&self) -> f64 {
        self.edges()[1].min(FRAC_PI_2)
    }

    /// The range of the exact cone factor while θ moves by up to `dt`
    /// either way: (min, max). The cones are monotone in θ except
    /// LuxCore's (`1/cos θ` rises up to the band), so besides the ends of
    /// the interval every corner inside it is tried, on both sides.
    pub fn cone_range(&self, theta: f64, dt: f64) -> (f64, f64) {
        let (lo, hi) = ((theta - dt).max(0.0), (theta + dt).min(PI));
        let mut cmin = f64::INFINITY;
        let mut cmax = f64::NEG_INFINITY;
        let mut try_at = |t: f64| {
            if (lo..=hi).contains(&t) {
                let c = self.cone_at_angle(t);
                cmin = cmin.min(c);
                cmax = cmax.max(c);
            }
        };
        try_at(lo);
        try_at(theta);
        try_at(hi);
        // Both sides of every corner: a few ulps away, beyond the rounding
        // of the edge's angle (from its versine) and back.
        for e in self.edges() {
            try_at(e);
            for k in [1.0, 4.0, 16.0, 64.0] {
                try_at(e * (1.0 - k * f64::EPSILON));
                try_at(e * (1.0 + k * f64::EPSILON));
            }
        }
        if lo < FRAC_PI_2 && hi >= FRAC_PI_2 && self.unbounded_below_right_angle() {
            // LuxCore's 1/cos θ with the cone lit up to 90°: the exact
            // factor has no bound as θ approaches 90° from below.
            cmax = f64::INFINITY;
        }
        (cmin, cmax)
    }

    /// Whether the cone factor grows without bound as θ → 90° from below:
    /// LuxCore's `δ⁴ / cos θ` where `δ` stays 1 (a cone of 90° whose falloff
    /// starts at or beyond 90°).
    pub fn unbounded_below_right_angle(&self) -> bool {
        let theta = FRAC_PI_2 - 1e-9;
        matches!(self.params, Params::LuxCore { .. })
            && self.cone_at_angle(theta) * theta.cos() > 0.5
    }

    /// The tier's bound adapted to these factors. With `F = C(θ)·D(d)`:
    ///
    /// `abs · D(d) + spread`, spread being the largest change of the exact
    /// `F` while θ moves by up to `θ·rel + ang` and `d` by up to
    /// `d·(rel + ang)` either way (the house rule for distance factors of
    /// `tests/cylinder_fade.rs`). That is the spotlight's bound measured
    /// relative to the distance factor (the cone error is
    /// `error / D(d)`), with the distance's own rounding allowed as the
    /// fade tests allow it. At a hard edge the spread spans both sides.
    pub fn tolerance(&self, exact: &Exact, tier: &Tier) -> f64 {
        if exact.dist == 0.0 {
            return 0.0;
        }
        let dt = exact.theta * tier.angle_rel + tier.angle_abs;
        let dd = exact.dist * (tier.angle_rel + tier.angle_abs);
        let (cmin, cmax) = self.cone_range(exact.theta, dt);
        let d0 = self.distance.at(exact.dist);
        let near = self.distance.at((exact.dist - dd).max(f64::MIN_POSITIVE));
        let far = self.distance.at(exact.dist + dd);
        let (dmin, dmax) = (d0.min(near).min(far), d0.max(near).max(far));
        let f = exact.value;
        tier.abs * d0 + (cmax * dmax - f).max(f - cmin * dmin).max(0.0)
    }

    /// Whether θ lies within twice the angle slack of a jump of the cone
    /// factor: a hard edge, a transition narrower than the slack, or the
    /// cut at 90° where the cone is still lit.
    pub fn at_jump(&self, theta: f64, tier: &Tier) -> bool {
        let slack = 2.0 * (theta * tier.angle_rel + tier.angle_abs);
        let [a, b, right] = self.edges();
        let narrow = b - a < slack && theta >= a - slack && theta <= b + slack;
        let cut = (theta - right).abs() <= slack && self.cone_at_angle(right.next_down()) > 0.0;
        narrow || cut
    }
}
