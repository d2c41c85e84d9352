//! The sweeps' lights and points, shared by the CPU tests and the GPU
//! tests so that both draw exactly the same samples (same seeds, same
//! order of draws):
//!
//! - the seeded random spotlight sweep of `tests/accuracy.rs` (SplitMix64
//!   [`Rng`], [`Spec`], [`random_light`], [`random_points`],
//!   [`sweep_cases`]);
//! - the ladders of `tests/stability.rs` (narrow cones from 0.001°,
//!   tightness 63 to 1000 near the axis, tightness 100 near 90°) and its
//!   extreme geometry ([`extreme_cases`]), with the robust reference
//!   [`Exact`] those use.
//!
//! Used from a test target as
//!
//! ```ignore
//! mod common;
//! #[path = "common/sweep.rs"]
//! mod sweep;
//! ```
#![allow(dead_code)]

use std::f64::consts::{FRAC_PI_2, PI};

use crate::common::{RefSpot, Tier};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{Accuracy, DSpotLight, Kernel, SpotLight};

// ===========================================================================
// The random sweep of tests/accuracy.rs.
// ===========================================================================

/// Lights in the main sweeps, and points per light. The point counts vary
/// per light so that batch lengths are rarely multiples of a vector width.
pub const SWEEP_LIGHTS: usize = 6000;
pub const MIN_POINTS_PER_LIGHT: usize = 100;
pub const MAX_POINTS_PER_LIGHT: usize = 220;

#[path = "rng.rs"]
mod rng;
pub use rng::Rng;

#[path = "vector.rs"]
pub mod vector;
pub use vector::{cross, dot, normalized};

// ---------------------------------------------------------------------------
// Small f64 vector helpers.

/// |v|, without overflow or underflow for any finite v.
pub fn norm(v: [f64; 3]) -> f64 {
    let s = v.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if s == 0.0 {
        return 0.0;
    }
    let u = v.map(|c| c / s);
    s * dot(u, u).sqrt()
}

pub fn to_f32_exact(v: [f64; 3]) -> [f64; 3] {
    v.map(|c| f64::from(c as f32))
}

pub fn vec3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

pub fn dvec3(v: [f64; 3]) -> DVec3 {
    DVec3::from_array(v)
}

// ---------------------------------------------------------------------------
// Lights and points.

/// A light's parameters. For the `f32` tests every number is exactly
/// representable in `f32`, so the reference sees exactly what the light
/// sees.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    pub location: [f64; 3],
    pub point_at: [f64; 3],
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
}

impl Spec {
    pub fn reference(&self) -> RefSpot {
        RefSpot::new(
            self.location,
            self.point_at,
            self.radius,
            self.falloff,
            self.tightness,
        )
    }

    pub fn with_tightness(self, tightness: f64) -> Spec {
        Spec { tightness, ..self }
    }

    pub fn light32(&self, accuracy: Accuracy, kernel: Option<Kernel>) -> SpotLight {
        let mut b = SpotLight::builder(vec3(self.location), vec3(self.point_at))
            .radius(self.radius as f32)
            .falloff(self.falloff as f32)
            .tightness(self.tightness as f32)
            .accuracy(accuracy);
        if let Some(k) = kernel {
            b = b.kernel(k);
        }
        b.build().expect("valid light")
    }

    pub fn light64(&self, accuracy: Accuracy, kernel: Option<Kernel>) -> DSpotLight {
        let mut b = DSpotLight::builder(dvec3(self.location), dvec3(self.point_at))
            .radius(self.radius)
            .falloff(self.falloff)
            .tightness(self.tightness)
            .accuracy(accuracy);
        if let Some(k) = kernel {
            b = b.kernel(k);
        }
        b.build().expect("valid light")
    }

    /// The angles (radians) where the attenuation has a corner or a jump:
    /// the radius cone, the falloff cone (if there is a band), and 90°.
    pub fn edges(&self) -> Vec<f64> {
        let r = self.radius.abs().to_radians();
        let f = self.falloff.abs().to_radians();
        let mut e = vec![FRAC_PI_2];
        if r < FRAC_PI_2 {
            e.push(r);
            if f > r && f < FRAC_PI_2 {
                e.push(f);
            }
        }
        e
    }

    /// The widest angle that can be lit (radians).
    pub fn lit_extent(&self) -> f64 {
        let r = self.radius.abs().to_radians();
        let f = self.falloff.abs().to_radians();
        if r >= FRAC_PI_2 {
            FRAC_PI_2
        } else {
            r.max(f).min(FRAC_PI_2)
        }
    }
}

/// A random light over issue 3's domain; `f32` makes every number exact in
/// `f32`.
pub fn random_light(rng: &mut Rng, f32_inputs: bool) -> Spec {
    let round = |x: f64| if f32_inputs { f64::from(x as f32) } else { x };
    let location = [0, 1, 2].map(|_| round(rng.uniform(-100.0, 100.0)));
    // Cones pointing anywhere; one in ten along a coordinate axis exactly.
    let axis = if rng.chance(0.1) {
        let mut a = [0.0; 3];
        a[rng.below(3)] = rng.sign();
        a
    } else {
        rng.unit_vector()
    };
    let reach = rng.log_uniform(0.01, 100.0);
    let point_at = [0, 1, 2].map(|i| round(location[i] + reach * axis[i]));
    let radius = round(rng.log_uniform(0.001, 80.0));
    let falloff = round(match rng.below(20) {
        // Hard edge at the radius: falloff equal to it, or below it.
        0 | 1 => radius,
        2 | 3 => radius * rng.unit(),
        // The widest bands.
        4 => 89.0,
        // A band of any width from very steep to very wide.
        _ => {
            let widest = 89.0 - radius;
            let narrowest = (radius * 1e-5).max(1e-6).min(widest);
            radius + rng.log_uniform(narrowest, widest)
        }
    });
    let tightness = round(match rng.below(20) {
        0..=2 => 0.0,
        3..=8 => rng.pick(&[0.5, 1.0, 2.0, 3.0, 7.3, 10.0, 33.0, 50.0, 64.0, 65.0, 100.0]),
        9..=13 => rng.below(101) as f64,
        _ => rng.uniform(0.0, 100.0),
    });
    Spec {
        location,
        point_at,
        radius,
        falloff,
        tightness,
    }
}

/// An angle from the axis (radians) for a sample: most fall inside the
/// cone or close to one of its edges, down to `closest` relative.
pub fn random_angle(rng: &mut Rng, spec: &Spec, closest: f64) -> f64 {
    let extent = spec.lit_extent();
    let theta = match rng.below(10) {
        // Anywhere in the lit cone, and a little beyond.
        0..=2 => rng.uniform(0.0, (extent * 1.3).min(PI)),
        // Close to an edge, on either side, at any relative distance.
        3..=6 => {
            let edge = rng.pick(&spec.edges());
            edge * (1.0 + rng.sign() * rng.log_uniform(closest, 0.1))
        }
        // Close to the axis.
        7 => rng.log_uniform(1e-9, extent.min(1e-2)),
        // Anywhere, lit, dark or behind the light.
        _ => rng.uniform(0.0, PI),
    };
    theta.clamp(0.0, PI)
}

/// A point at angle `theta` from the reference's axis, at a random azimuth
/// and a distance of 0.1 to 1000 from the light.
pub fn point_at_angle(rng: &mut Rng, reference: &RefSpot, theta: f64) -> [f64; 3] {
    let a = reference.axis;
    // Any vector not parallel to the axis gives a perpendicular basis.
    let helper = if a[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = normalized(cross(a, helper));
    let e2 = cross(a, e1);
    let phi = rng.uniform(0.0, 2.0 * PI);
    let (s, c) = theta.sin_cos();
    let dir = [0, 1, 2].map(|i| a[i] * c + (e1[i] * phi.cos() + e2[i] * phi.sin()) * s);
    let dist = rng.log_uniform(0.1, 1000.0);
    [0, 1, 2].map(|i| reference.location[i] + dist * dir[i])
}

/// Whether angle `theta` is within twice the tier's angle slack of a jump
/// of the attenuation: the 90° cut, a hard edge, or a band narrower than
/// the slack.
pub fn at_jump(spec: &Spec, tier: &Tier, theta: f64) -> bool {
    let slack = 2.0 * (theta * tier.angle_rel + tier.angle_abs);
    let r = spec.radius.abs().to_radians();
    let f = spec.falloff.abs().to_radians();
    let mut jumps = vec![FRAC_PI_2];
    if r < FRAC_PI_2 && (f <= r || f - r < slack) {
        jumps.push(r);
    }
    jumps.iter().any(|&e| (theta - e).abs() <= slack)
}

/// How close to an edge (relative angle) samples are placed: about the
/// resolution of each float type's inputs, and a little below.
pub const CLOSEST_F32: f64 = 1e-9;
pub const CLOSEST_F64: f64 = 1e-17;

/// `n` random points for a light, rounded to `f32` if asked.
pub fn random_points(rng: &mut Rng, spec: &Spec, n: usize, f32_inputs: bool) -> Vec<[f64; 3]> {
    let reference = spec.reference();
    let closest = if f32_inputs { CLOSEST_F32 } else { CLOSEST_F64 };
    (0..n)
        .map(|_| {
            let theta = random_angle(rng, spec, closest);
            let p = point_at_angle(rng, &reference, theta);
            if f32_inputs {
                to_f32_exact(p)
            } else {
                p
            }
        })
        .collect()
}

// The sweeps.

/// A light and its points, as drawn by the sweeps.
pub fn sweep_cases(seed: u64, f32_inputs: bool) -> impl Iterator<Item = (Spec, Vec<[f64; 3]>)> {
    let mut rng = Rng::new(seed);
    (0..SWEEP_LIGHTS).map(move |_| {
        let spec = random_light(&mut rng, f32_inputs);
        let n = MIN_POINTS_PER_LIGHT + rng.below(MAX_POINTS_PER_LIGHT - MIN_POINTS_PER_LIGHT);
        let points = random_points(&mut rng, &spec, n, f32_inputs);
        (spec, points)
    })
}

pub const F32_SWEEP_SEED: u64 = 0x5EED_0001;
pub const F64_SWEEP_SEED: u64 = 0x5EED_0002;

// ===========================================================================
// The ladders and the extreme geometry of tests/stability.rs.
// ===========================================================================

// ---------------------------------------------------------------------------
// The two light types, with every input given in f64 and rounded to the
// light's type on the way in (`tests/stability.rs` adds each width's tier).
// ---------------------------------------------------------------------------

/// Which light type a case runs on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Width {
    F32,
    F64,
}

pub const WIDTHS: [Width; 2] = [Width::F32, Width::F64];

impl Width {
    /// `x` as the light type stores it, back in f64 (exact).
    pub fn round(self, x: f64) -> f64 {
        match self {
            Width::F32 => f64::from(x as f32),
            Width::F64 => x,
        }
    }

    pub fn round3(self, p: [f64; 3]) -> [f64; 3] {
        p.map(|c| self.round(c))
    }
}

/// A light's parameters, in f64.
#[derive(Clone, Copy, Debug)]
pub struct Params {
    pub location: [f64; 3],
    pub point_at: [f64; 3],
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
}

impl Params {
    pub fn cone(location: [f64; 3], point_at: [f64; 3], radius: f64, falloff: f64, t: f64) -> Self {
        Params {
            location,
            point_at,
            radius,
            falloff,
            tightness: t,
        }
    }
}

// ---------------------------------------------------------------------------
// The reference, made robust for extreme inputs: the same formula as
// `RefSpot`, with the offset rescaled before it is squared so that f64::MAX
// and subnormal coordinates keep their angle.
// ---------------------------------------------------------------------------

/// `d` scaled so that its largest component is ±1 (`None` if `d` is zero).
/// Offsets that overflow are taken at half scale first.
pub fn offset(from: [f64; 3], to: [f64; 3]) -> Option<[f64; 3]> {
    let mut d = [0, 1, 2].map(|i| to[i] - from[i]);
    if d.iter().any(|c| !c.is_finite()) {
        d = [0, 1, 2].map(|i| to[i] / 2.0 - from[i] / 2.0);
    }
    let largest = d.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    (largest > 0.0).then(|| d.map(|c| c / largest))
}

/// The exact attenuation of a light with the same (rounded) inputs.
pub struct Exact {
    pub spot: RefSpot,
}

impl Exact {
    /// `None` if the light has no axis.
    pub fn new(w: Width, p: &Params) -> Option<Exact> {
        let location = w.round3(p.location);
        let d = offset(location, w.round3(p.point_at))?;
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        // cos is periodic: reduce the angles exactly (fmod is exact) so that
        // huge angles keep their meaning when turned into radians.
        let reduce = |deg: f64| w.round(deg) % 360.0;
        Some(Exact {
            spot: RefSpot {
                location,
                axis: d.map(|c| c / len),
                radius_deg: reduce(p.radius),
                falloff_deg: reduce(p.falloff),
                tightness: w.round(p.tightness),
            },
        })
    }

    /// The angle from the axis; `None` at the location and for non-finite
    /// points, where the light gives exactly 0.
    pub fn angle(&self, point: [f64; 3]) -> Option<f64> {
        if point.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let d = offset(self.spot.location, point)?;
        let a = self.spot.axis;
        let k = d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
        let c = [
            d[1] * a[2] - d[2] * a[1],
            d[2] * a[0] - d[0] * a[2],
            d[0] * a[1] - d[1] * a[0],
        ];
        Some((c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt().atan2(k))
    }

    pub fn at_angle(&self, theta: Option<f64>) -> f64 {
        theta.map_or(0.0, |t| self.spot.at_angle(t))
    }

    /// The tier's tolerance; where the exact value is exactly 0 by
    /// definition (location, non-finite points), none.
    pub fn tolerance(&self, tier: Tier, theta: Option<f64>) -> f64 {
        theta.map_or(0.0, |t| tier.tolerance(&self.spot, t))
    }
}

/// What a sample's exact value is known to be, beyond the bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Known {
    /// Only the bound is known.
    Bound,
    /// Exactly this value.
    Is(f64),
}

/// Exactly 0 where the reference says so by definition (the location and
/// non-finite points), and behind the light by a clear margin.
pub fn known_dark(_: usize, theta: Option<f64>) -> Known {
    match theta {
        None => Known::Is(0.0),
        Some(t) if t > FRAC_PI_2 + CLEARLY_BEHIND => Known::Is(0.0),
        _ => Known::Bound,
    }
}

/// Points this far (radians) past 90° have `d · a < 0` beyond any rounding
/// of the f32 path (whose angle error is a few 2^-24): the hard cut gives
/// exactly 0.
pub const CLEARLY_BEHIND: f64 = 1e-4;

// ---------------------------------------------------------------------------
// Geometry: points at a given angle from a light's axis.
// ---------------------------------------------------------------------------

/// Two unit vectors completing `a` to an orthonormal basis.
pub fn basis(a: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if a[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let cross = |u: [f64; 3], v: [f64; 3]| {
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let norm = |u: [f64; 3]| {
        let l = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        u.map(|c| c / l)
    };
    let b = norm(cross(a, helper));
    let c = cross(a, b);
    (b, c)
}

pub fn unit(from: [f64; 3], to: [f64; 3]) -> [f64; 3] {
    let d = [0, 1, 2].map(|i| to[i] - from[i]);
    let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    d.map(|c| c / l)
}

/// The point at angle `theta`, azimuth `phi`, distance `r` from the light.
pub fn at(p: &Params, theta: f64, phi: f64, r: f64) -> [f64; 3] {
    let a = unit(p.location, p.point_at);
    let (b, c) = basis(a);
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    [0, 1, 2].map(|i| p.location[i] + r * (ct * a[i] + st * (cp * b[i] + sp * c[i])))
}

/// Azimuths cycle by the golden angle, distances through `distances`.
pub fn points_at_angles(p: &Params, thetas: &[f64], distances: &[f64]) -> Vec<[f64; 3]> {
    const GOLDEN_ANGLE: f64 = 2.399_963_229_728_653;
    thetas
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            at(
                p,
                t,
                i as f64 * GOLDEN_ANGLE,
                distances[i % distances.len()],
            )
        })
        .collect()
}

/// `n + 1` angles evenly from `lo` to `hi`.
pub fn linspace(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
}

/// Angles just inside and outside `edge` (radians), at relative offsets
/// from 2^-26 to 2^-6.
pub fn around(edge: f64) -> impl Iterator<Item = f64> {
    (6..=26).flat_map(move |k| {
        let e = edge * 0.5f64.powi(k);
        [edge - e, edge, edge + e]
    })
}

/// Two setups: the origin looking down +z, and a light off the origin
/// pointing along a skew direction.
pub fn setups() -> [([f64; 3], [f64; 3]); 2] {
    [
        ([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([1.5, -2.25, 3.0], [-4.0, 7.0, 11.0]),
    ]
}

// ---------------------------------------------------------------------------
// Narrow cones.
// ---------------------------------------------------------------------------

/// (radius, falloff) in degrees, from the narrowest cone the issue names up.
pub const CONE_LADDER: [(f64, f64); 10] = [
    (0.001, 0.002),
    (0.003, 0.005),
    (0.01, 0.02),
    (0.03, 0.05),
    (0.1, 0.2),
    (0.3, 0.5),
    (1.0, 2.0),
    (3.0, 5.0),
    (10.0, 20.0),
    (30.0, 45.0),
];

/// Tightness values: none, the multiply chain (1, 10) and the real power.
pub const LADDER_TIGHTNESS: [f64; 4] = [0.0, 1.0, 7.3, 10.0];

/// The narrow-cone ladder: every cone of [`CONE_LADDER`] with every
/// tightness of [`LADDER_TIGHTNESS`] in both [`setups`], each with points
/// evenly across the cone and the band and on to half as far again beyond
/// the falloff, and around both edges ([`around`]), at distances 0.5, 20
/// and 1000. In f64: `tests/stability.rs` rounds them to each width.
pub fn narrow_cone_cases() -> Vec<(Params, Vec<[f64; 3]>)> {
    /// Samples evenly across the cone and the band, and on to half as far
    /// again beyond the falloff.
    const EVEN: usize = 3000;
    let mut cases = Vec::new();
    for (radius, falloff) in CONE_LADDER {
        for t in LADDER_TIGHTNESS {
            for (location, point_at) in setups() {
                let p = Params::cone(location, point_at, radius, falloff, t);
                let (r, f) = (radius.to_radians(), falloff.to_radians());
                let thetas: Vec<f64> = linspace(0.0, 1.5 * f, EVEN)
                    .chain(around(r))
                    .chain(around(f))
                    .collect();
                let points = points_at_angles(&p, &thetas, &[0.5, 20.0, 1000.0]);
                cases.push((p, points));
            }
        }
    }
    cases
}

// ---------------------------------------------------------------------------
// High tightness near the axis; tightness 100 near 90°.
// ---------------------------------------------------------------------------

/// Tightness 63 to 1000 (63 and 64 run the multiply chain, 65 and up the
/// real power) on no band, a wide band and a narrow one, in both
/// [`setups`]: points from the axis to 0.5 rad, evenly and logarithmically
/// from 1e-7, at distances 0.3, 7 and 300.
pub fn high_tightness_cases() -> Vec<(Params, Vec<[f64; 3]>)> {
    let mut cases = Vec::new();
    // 63 and 64 run the multiply chain, 65 and up the real power.
    for t in [63.0, 64.0, 65.0, 100.0, 100.5, 1000.0, 999.75] {
        // No band, a wide band, a narrow one.
        for (radius, falloff) in [(95.0, 0.0), (10.0, 20.0), (0.5, 1.0)] {
            for (location, point_at) in setups() {
                let p = Params::cone(location, point_at, radius, falloff, t);
                // (cos θ)^1000 falls to 2^-64 by θ ≈ 0.3; sample to 0.5,
                // evenly and logarithmically from 1e-7.
                let thetas: Vec<f64> = linspace(0.0, 0.5, 3000)
                    .chain((0..=300).map(|i| 1e-7 * 10f64.powf(i as f64 / 50.0)))
                    .collect();
                let points = points_at_angles(&p, &thetas, &[0.3, 7.0, 300.0]);
                cases.push((p, points));
            }
        }
    }
    cases
}

/// Radius 90° and beyond (no band, only (cos θ)^t and the cut), tightness
/// 100, 100.25, 10 and 1, in both [`setups`]: points from 80° to 100°,
/// around 89.99° and 90°, at distances 1, 50 and 2000.
pub fn near_90_cases() -> Vec<(Params, Vec<[f64; 3]>)> {
    let mut cases = Vec::new();
    // Radius >= 90: no band, only (cos θ)^t and the cut.
    for radius in [90.0, 95.0, 120.0] {
        for t in [100.0, 100.25, 10.0, 1.0] {
            for (location, point_at) in setups() {
                let p = Params::cone(location, point_at, radius, 45.0, t);
                let deg = |d: f64| d.to_radians();
                let thetas: Vec<f64> = linspace(deg(80.0), deg(90.0), 2000)
                    .chain(around(deg(89.99)))
                    .chain(around(FRAC_PI_2))
                    .chain(linspace(deg(90.0), deg(100.0), 200))
                    .collect();
                let points = points_at_angles(&p, &thetas, &[1.0, 50.0, 2000.0]);
                cases.push((p, points));
            }
        }
    }
    cases
}

// ---------------------------------------------------------------------------
// Extreme geometry.
// ---------------------------------------------------------------------------

/// The width's extreme values, as f64.
pub struct Extremes {
    pub max: f64,
    /// The smallest subnormal.
    pub tiny: f64,
    /// A subnormal in the middle of the range.
    pub subnormal: f64,
}

impl Width {
    pub fn extremes(self) -> Extremes {
        match self {
            Width::F32 => Extremes {
                max: f64::from(f32::MAX),
                tiny: f64::from(f32::from_bits(1)),
                subnormal: f64::from(f32::MIN_POSITIVE) / 1024.0,
            },
            Width::F64 => Extremes {
                max: f64::MAX,
                tiny: f64::from_bits(1),
                subnormal: f64::MIN_POSITIVE / 1024.0,
            },
        }
    }

    /// The neighbours of `x` in the light's type.
    pub fn neighbours(self, x: f64) -> [f64; 2] {
        match self {
            Width::F32 => {
                let x = x as f32;
                [f64::from(x.next_down()), f64::from(x.next_up())]
            }
            Width::F64 => [x.next_down(), x.next_up()],
        }
    }
}

/// A light and its points, each with what is exactly known of it.
pub struct Extreme {
    pub name: String,
    pub params: Params,
    pub points: Vec<([f64; 3], Known)>,
}

/// Angles (radians) that visit the axis, both sides of both cone edges,
/// 90° and behind the light.
pub fn probe_angles(p: &Params) -> Vec<f64> {
    let (r, f) = (p.radius.abs().to_radians(), p.falloff.abs().to_radians());
    let mut thetas = vec![0.0, 0.5 * r, r, 0.5 * (r + f), f, 1.2 * f];
    thetas.extend([45.0, 89.0, 89.99, 90.01, 91.0, 135.0, 180.0].map(f64::to_radians));
    thetas.retain(|t| *t <= PI);
    thetas
}

/// Points at the probe angles, at each distance.
pub fn probes(p: &Params, distances: &[f64]) -> Vec<([f64; 3], Known)> {
    let mut out = Vec::new();
    for (j, &r) in distances.iter().enumerate() {
        for (i, &theta) in probe_angles(p).iter().enumerate() {
            out.push((at(p, theta, (i + 3 * j) as f64, r), Known::Bound));
        }
    }
    out
}

/// Points that must give exactly 0: the light's own location, and every
/// mix of NaN and infinities with finite components.
pub fn dark_points(p: &Params) -> Vec<([f64; 3], Known)> {
    let mut out = vec![(p.location, Known::Is(0.0))];
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..3 {
            let mut q = p.location;
            q[i] = bad;
            out.push((q, Known::Is(0.0)));
            let mut q = [1.0, -2.0, 3.0];
            q[i] = bad;
            out.push((q, Known::Is(0.0)));
        }
        out.push(([bad; 3], Known::Is(0.0)));
    }
    out.push(([f64::INFINITY, f64::NEG_INFINITY, f64::NAN], Known::Is(0.0)));
    out
}

/// The cones every extreme geometry is tried with: a wide band with a real
/// tightness, a narrow band, and no band with a high tightness.
pub const EXTREME_CONES: [(f64, f64, f64); 3] =
    [(10.0, 20.0, 7.3), (0.01, 0.02, 0.0), (95.0, 0.0, 100.5)];

pub fn extreme_cases(w: Width) -> Vec<Extreme> {
    let Extremes {
        max,
        tiny,
        subnormal,
    } = w.extremes();
    let mut cases = Vec::new();
    let mut add = |name: String, params: Params, mut points: Vec<([f64; 3], Known)>| {
        points.extend(dark_points(&params));
        cases.push(Extreme {
            name,
            params,
            points,
        });
    };
    let dir = [0.3, -0.4, 0.866];
    let along = |l: [f64; 3], d: [f64; 3], s: f64| [0, 1, 2].map(|i| l[i] + s * d[i]);

    for (radius, falloff, t) in EXTREME_CONES {
        let cone = |location, point_at| Params::cone(location, point_at, radius, falloff, t);

        // Lights far from the origin; points from one unit of the type away
        // to the light's own distance from the origin.
        for l in [[1e6, -2e6, 3e7], [3e7, 3e7, -3e7], [-1e6, 1e6, 1e6]] {
            for s in [16.0, 1e4] {
                let p = cone(l, along(l, dir, s));
                let mut points = probes(&p, &[1.0, 100.0, 1e4, 1e6, 3e7]);
                if w == Width::F64 {
                    points.extend(probes(&p, &[1e-6]));
                }
                for i in 0..3 {
                    for n in w.neighbours(p.location[i]) {
                        let mut q = p.location;
                        q[i] = n;
                        points.push((q, Known::Bound));
                    }
                }
                points.push(([0.0; 3], Known::Bound));
                add(format!("far light {l:?} point_at +{s}"), p, points);
            }
        }

        // Points very close to the light, and 1e-30 along its axis.
        for l in [[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]] {
            let p = cone(l, along(l, [0.2, 0.5, -1.0], 1.0));
            let mut points = probes(&p, &[1e-6, 1e-12, 1e-20, 1e-30]);
            let a = unit(p.location, p.point_at);
            points.push((along(l, a, 1e-30), Known::Bound));
            points.push((along(l, a, 1e-6), Known::Bound));
            add(format!("near light {l:?}"), p, points);
        }

        // Points exactly on an axis along a coordinate direction: exactly 1;
        // exactly behind or perpendicular: exactly 0.
        for axis in 0..3 {
            for sign in [1.0, -1.0] {
                for (l, scales) in [
                    ([0.0; 3], vec![tiny, subnormal, 1e-30, 1e-6, 1.0, 1e30, max]),
                    ([0.5, -0.25, 8.0], vec![1.0, 64.0, 1e6]),
                ] {
                    let mut e = [0.0; 3];
                    e[axis] = sign;
                    let mut perp = [0.0; 3];
                    perp[(axis + 1) % 3] = 1.0;
                    let p = cone(l, along(l, e, 1.0));
                    let mut points = Vec::new();
                    for &s in &scales {
                        points.push((along(l, e, s), Known::Is(1.0)));
                        points.push((along(l, e, -s), Known::Is(0.0)));
                        points.push((along(l, perp, s), Known::Is(0.0)));
                    }
                    add(format!("on axis {e:?} from {l:?}"), p, points);
                }
            }
        }

        // The type's largest coordinates.
        let z = cone([0.0; 3], [0.0, 0.0, 1.0]);
        add(
            "MAX coordinates, light at the origin".into(),
            z,
            vec![
                ([0.0, 0.0, max], Known::Is(1.0)),
                ([0.0, 0.0, -max], Known::Is(0.0)),
                ([max, 0.0, 0.0], Known::Is(0.0)),
                ([max, 0.0, max], Known::Bound),
                ([max, max, max], Known::Bound),
                ([-max, max, max], Known::Bound),
                ([max, -max, -max], Known::Bound),
                ([1.0, 0.0, max], Known::Bound),
                ([max, max, 1.0], Known::Bound),
            ],
        );
        add(
            "MAX coordinates, light at -MAX towards +MAX".into(),
            cone([-max; 3], [max; 3]),
            vec![
                ([max; 3], Known::Bound),
                ([0.0; 3], Known::Bound),
                ([max, -max, max], Known::Bound),
                ([max, max, -max], Known::Bound),
                ([-max, -max, max], Known::Bound),
                ([1.0, 2.0, 3.0], Known::Bound),
            ],
        );
        add(
            "MAX coordinates, light at +MAX towards -MAX".into(),
            cone([max, 0.0, 0.0], [-max, 0.0, 0.0]),
            vec![
                ([-max, 0.0, 0.0], Known::Is(1.0)),
                ([0.0, 0.0, 0.0], Known::Is(1.0)),
                ([-max, max, 0.0], Known::Bound),
                ([-max, -max, max], Known::Bound),
                ([max, max, 0.0], Known::Is(0.0)),
                ([max, 1.0, 0.0], Known::Is(0.0)),
            ],
        );
        add(
            "MAX point_at from the origin".into(),
            cone([0.0; 3], [max, max, max]),
            vec![
                ([max; 3], Known::Bound),
                ([1.0; 3], Known::Bound),
                ([max, max, 0.0], Known::Bound),
                ([-max; 3], Known::Is(0.0)),
            ],
        );

        // Subnormal coordinates.
        let sub_axis = cone([0.0; 3], [0.0, 0.0, tiny]);
        add(
            "subnormal point_at and points".into(),
            sub_axis,
            vec![
                ([0.0, 0.0, tiny], Known::Is(1.0)),
                ([0.0, 0.0, subnormal], Known::Is(1.0)),
                ([0.0, 0.0, -tiny], Known::Is(0.0)),
                ([tiny, tiny, 0.0], Known::Is(0.0)),
                ([tiny, 0.0, tiny], Known::Bound),
                ([subnormal, 0.0, 2.0 * subnormal], Known::Bound),
                ([tiny, -tiny, 3.0 * subnormal], Known::Bound),
                ([subnormal, subnormal, subnormal * 600.0], Known::Bound),
                ([1.0, 1.0, 1.0], Known::Bound),
                ([tiny, 0.0, 1.0], Known::Bound),
            ],
        );
        let l = [subnormal, -subnormal, tiny];
        add(
            "subnormal location".into(),
            cone(l, [subnormal, -subnormal, 1.0]),
            vec![
                ([subnormal, -subnormal, 2.0 * subnormal], Known::Is(1.0)),
                ([subnormal, -subnormal, 1.0], Known::Is(1.0)),
                ([subnormal, -subnormal, -1.0], Known::Is(0.0)),
                ([2.0 * subnormal, -subnormal, 3.0 * subnormal], Known::Bound),
                ([0.0, 0.0, 0.0], Known::Bound),
                ([tiny, tiny, 1e-30], Known::Bound),
                ([1e-3, 0.0, 1.0], Known::Bound),
            ],
        );

        // point_at very close to and very far from the location.
        for l in [[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]] {
            for s in [1e-6, 1e30] {
                let p = cone(l, along(l, dir, s));
                add(
                    format!("point_at {s} from {l:?}"),
                    p,
                    probes(&p, &[1e-3, 1.0, 1e3]),
                );
            }
        }
    }
    cases
}
