//! The cylinder, point and faded-spot sweep of `tests/cylinder_fade.rs`,
//! shared with the GPU tests so that both draw exactly the same lights and
//! points: the independent `f64` references written from SEMANTICS.md
//! ([`RefCylinder`], [`RefFadedSpot`], [`RefPoint`], with the tolerance
//! the crate documents for them, `abs · max(1, f) + spread`), the light
//! descriptions ([`Spec`]) and the seeded generators ([`random_spec`],
//! [`random_points`], [`sweep_cases`]) on the SplitMix64 [`Rng`] of
//! `tests/common/sweep.rs`.
//!
//! Used from a test target as
//!
//! ```ignore
//! mod common;
//! #[path = "common/sweep.rs"]
//! mod sweep;
//! #[path = "common/fade.rs"]
//! mod fade;
//! ```
#![allow(dead_code)]

use std::f64::consts::PI;

use crate::common::{RefSpot, Tier};
pub use crate::sweep::vector::sub;
pub use crate::sweep::{cross, dot, norm, Rng};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    Accuracy, Attenuation, CylinderLight, DCylinderLight, DPointLight, DSpotLight, Error, FadeRule,
    Kernel, PointLight, SpotLight,
};

/// The cap of the inverse-power fade, documented by the lights: `D^(−n)` is
/// clamped to `[2^-64, 2^64]`.
pub const INVERSE_POWER_CAP: f64 = 18_446_744_073_709_551_616.0; // 2^64

/// POV-Ray's threshold for the classic fade (SEMANTICS.md).
pub const POVRAY_FADE_EPSILON: f64 = 1e-10;

// --- the independent reference -------------------------------------------------

/// POV-Ray's fade, as SEMANTICS.md states it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RefFade {
    None,
    /// `2 / (1 + (D / d0)^n)`.
    Classic {
        d0: f64,
        n: f64,
    },
    /// `D^(−n)`, POV-Ray 3.8's rule for fade_distance 0, with the crate's
    /// documented clamp.
    Inverse {
        n: f64,
    },
}

impl RefFade {
    pub fn new(d0: f64, n: f64, rule: FadeRule) -> Self {
        if n > 0.0 && d0 > POVRAY_FADE_EPSILON {
            RefFade::Classic { d0, n }
        } else if n > 0.0 && d0 == 0.0 && rule == FadeRule::PovRay38 {
            RefFade::Inverse { n }
        } else {
            RefFade::None
        }
    }

    /// The factor at distance `d > 0`.
    pub fn factor(self, d: f64) -> f64 {
        match self {
            RefFade::None => 1.0,
            RefFade::Classic { d0, n } => 2.0 / (1.0 + (d / d0).powf(n)),
            RefFade::Inverse { n } => d.powf(-n).clamp(1.0 / INVERSE_POWER_CAP, INVERSE_POWER_CAP),
        }
    }

    /// The largest factor the light can reach (its output bound).
    pub fn bound(self) -> f64 {
        match self {
            RefFade::None => 1.0,
            RefFade::Classic { .. } => 2.0,
            RefFade::Inverse { .. } => INVERSE_POWER_CAP,
        }
    }
}

pub fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = norm(v);
    v.map(|c| c / n)
}

/// The cubic p²(3 − 2p), p clamped to [0, 1].
pub fn smoothstep_unit(p: f64) -> f64 {
    let p = p.clamp(0.0, 1.0);
    p * p * (3.0 - 2.0 * p)
}

/// A cylinder light, from SEMANTICS.md.
#[derive(Clone, Copy, Debug)]
pub struct RefCylinder {
    pub location: [f64; 3],
    pub axis: [f64; 3],
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
    pub fade: RefFade,
}

/// Where a point is relative to a light.
#[derive(Clone, Copy, Debug)]
pub struct Geometry {
    /// Distance along the axis.
    pub k: f64,
    /// ρ / falloff.
    pub w: f64,
    /// |d|.
    pub dist: f64,
}

impl RefCylinder {
    pub fn geometry(&self, x: [f64; 3]) -> Geometry {
        let d = sub(x, self.location);
        // Scaled first so that huge and tiny offsets neither overflow nor
        // lose bits.
        let s = d.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
        let du = d.map(|c| c / s);
        let k = s * dot(du, self.axis);
        let rho = s * norm(cross(du, self.axis));
        Geometry {
            k,
            w: rho / self.falloff,
            dist: norm(d),
        }
    }

    /// `q^t · S'(q)` with `q = 1 − w`, 0 from `w = 1` on.
    pub fn profile(&self, w: f64) -> f64 {
        if w >= 1.0 {
            return 0.0;
        }
        let mut a = if self.tightness == 0.0 {
            1.0
        } else {
            // (1 − w)^t via ln_1p: exact to f64 rounding near the axis.
            (self.tightness * (-w).ln_1p()).exp()
        };
        let w_radius = self.radius / self.falloff;
        if self.radius > 0.0 && w > w_radius {
            a *= smoothstep_unit((1.0 - w) / (1.0 - w_radius));
        }
        a
    }

    /// The attenuation at (w, k), fade included.
    pub fn value(&self, w: f64, k: f64) -> f64 {
        if k <= 0.0 {
            return 0.0;
        }
        let a = self.profile(w.max(0.0));
        if a > 0.0 {
            a * self.fade.factor(k)
        } else {
            0.0
        }
    }

    pub fn at(&self, x: [f64; 3]) -> f64 {
        if x == self.location {
            return 0.0;
        }
        let g = self.geometry(x);
        self.value(g.w, g.k)
    }

    pub fn tolerance(&self, x: [f64; 3], tier: &Tier) -> f64 {
        let g = self.geometry(x);
        let exact = self.value(g.w, g.k);
        let dw = g.w * tier.angle_rel + g.dist / self.falloff * tier.angle_abs;
        let dk = g.k.abs() * tier.angle_rel + g.dist * tier.angle_abs;
        // The attenuation falls with w, and with k beyond the cut at 0.
        let highest = if g.k + dk > 0.0 {
            self.value((g.w - dw).max(0.0), (g.k - dk).max(f64::MIN_POSITIVE))
        } else {
            0.0
        };
        let lowest = if g.k - dk > 0.0 {
            self.value(g.w + dw, g.k + dk)
        } else {
            0.0
        };
        let factor = if g.k > 0.0 {
            self.fade.factor(g.k)
        } else {
            1.0
        };
        tier.abs * factor.max(1.0) + (highest - exact).max(exact - lowest)
    }
}

/// A spotlight with fade: the common spot reference for the cone, the fade
/// at |d|.
#[derive(Clone, Copy, Debug)]
pub struct RefFadedSpot {
    pub spot: RefSpot,
    pub fade: RefFade,
}

impl RefFadedSpot {
    pub fn value(&self, theta: f64, dist: f64) -> f64 {
        let a = self.spot.at_angle(theta);
        if a > 0.0 {
            a * self.fade.factor(dist)
        } else {
            0.0
        }
    }

    pub fn at(&self, x: [f64; 3]) -> f64 {
        if x == self.spot.location {
            return 0.0;
        }
        self.value(self.spot.angle(x), norm(sub(x, self.spot.location)))
    }

    pub fn tolerance(&self, x: [f64; 3], tier: &Tier) -> f64 {
        let (theta, dist) = (self.spot.angle(x), norm(sub(x, self.spot.location)));
        let exact = self.value(theta, dist);
        let dt = theta * tier.angle_rel + tier.angle_abs;
        let dd = dist * (tier.angle_rel + tier.angle_abs);
        let highest = self.value((theta - dt).max(0.0), (dist - dd).max(f64::MIN_POSITIVE));
        let lowest = self.value((theta + dt).min(PI), dist + dd);
        tier.abs * self.fade.factor(dist).max(1.0) + (highest - exact).max(exact - lowest)
    }
}

/// A point light: the fade at |d|.
#[derive(Clone, Copy, Debug)]
pub struct RefPoint {
    pub location: [f64; 3],
    pub fade: RefFade,
}

impl RefPoint {
    pub fn at(&self, x: [f64; 3]) -> f64 {
        if x == self.location {
            return 0.0;
        }
        self.fade.factor(norm(sub(x, self.location)))
    }

    pub fn tolerance(&self, x: [f64; 3], tier: &Tier) -> f64 {
        let dist = norm(sub(x, self.location));
        let exact = self.fade.factor(dist);
        let dd = dist * (tier.angle_rel + tier.angle_abs);
        let highest = self.fade.factor((dist - dd).max(f64::MIN_POSITIVE));
        let lowest = self.fade.factor(dist + dd);
        tier.abs * exact.max(1.0) + (highest - exact).max(exact - lowest)
    }
}

/// A `parallel` spot (cut at its plane) or point light (`two_sided`, no
/// cut): POV-Ray's ray is `−axis`, its length `k = (X − L)·axis`; the fade
/// of `|k|` (the crate's convention behind a point light's plane), 0 at the
/// location.
#[derive(Clone, Copy, Debug)]
pub struct RefBeam {
    pub location: [f64; 3],
    pub axis: [f64; 3],
    pub two_sided: bool,
    pub fade: RefFade,
}

impl RefBeam {
    /// `k` and `|d|`, by the scaled offset (no overflow or underflow).
    fn geometry(&self, x: [f64; 3]) -> (f64, f64) {
        let d = sub(x, self.location);
        let s = d.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
        let du = d.map(|c| c / s);
        (s * dot(du, self.axis), s * norm(du))
    }

    fn value(&self, k: f64) -> f64 {
        if !self.two_sided && k <= 0.0 {
            0.0
        } else {
            self.fade.factor(k.abs())
        }
    }

    pub fn at(&self, x: [f64; 3]) -> f64 {
        if x == self.location {
            return 0.0;
        }
        self.value(self.geometry(x).0)
    }

    /// The tier's error in `k` (`|k| · rel + |d| · ang`), either way; the
    /// fade falls with `|k|`.
    pub fn tolerance(&self, x: [f64; 3], tier: &Tier) -> f64 {
        let (k, dist) = self.geometry(x);
        let exact = self.value(k);
        let dk = k.abs() * tier.angle_rel + dist * tier.angle_abs;
        let near = (k.abs() - dk).max(0.0);
        let highest = if self.two_sided || k + dk > 0.0 {
            self.fade.factor(near.max(f64::MIN_POSITIVE))
        } else {
            0.0
        };
        let lowest = if self.two_sided || k - dk > 0.0 {
            self.fade.factor(k.abs() + dk)
        } else {
            0.0
        };
        tier.abs * exact.max(1.0) + (highest - exact).max(exact - lowest)
    }
}

/// Any of the references.
#[derive(Clone, Copy, Debug)]
pub enum Reference {
    Cylinder(RefCylinder),
    Spot(RefFadedSpot),
    Point(RefPoint),
    Beam(RefBeam),
}

impl Reference {
    pub fn at(&self, x: [f64; 3]) -> f64 {
        match self {
            Reference::Cylinder(r) => r.at(x),
            Reference::Spot(r) => r.at(x),
            Reference::Point(r) => r.at(x),
            Reference::Beam(r) => r.at(x),
        }
    }
    pub fn tolerance(&self, x: [f64; 3], tier: &Tier) -> f64 {
        match self {
            Reference::Cylinder(r) => r.tolerance(x, tier),
            Reference::Spot(r) => r.tolerance(x, tier),
            Reference::Point(r) => r.tolerance(x, tier),
            Reference::Beam(r) => r.tolerance(x, tier),
        }
    }
}

// --- light descriptions, built in either width -----------------------------

/// A spot's (degrees) or cylinder's (scene units) radius and falloff, and
/// the tightness.
#[derive(Clone, Copy, Debug)]
pub struct Axis {
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
}

/// What kind of light, with its shape parameters (`f64`, already rounded
/// to the light's width).
#[derive(Clone, Copy, Debug)]
pub enum Shape {
    Cylinder(Axis),
    Spot(Axis),
    Point,
}

/// A light: shape, placement, fade, tier.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    pub shape: Shape,
    pub location: [f64; 3],
    pub point_at: [f64; 3],
    pub fade_distance: f64,
    pub fade_power: f64,
    pub rule: FadeRule,
    pub accuracy: Accuracy,
}

pub type Light32 = Box<dyn Attenuation<Real = f32, Point = Vec3>>;
pub type Light64 = Box<dyn Attenuation<Real = f64, Point = DVec3>>;

/// `builder` with a spot's or cylinder's radius, falloff and tightness.
macro_rules! shaped {
    ($builder:expr, $axis:expr, $F:ty) => {
        $builder
            .radius($axis.radius as $F)
            .falloff($axis.falloff as $F)
            .tightness($axis.tightness as $F)
    };
}

/// `builder` with the spec's fade, tier and kernel, built and boxed.
macro_rules! finish {
    ($builder:expr, $spec:expr, $kernel:expr, $F:ty) => {
        $builder
            .fade($spec.fade_distance as $F, $spec.fade_power as $F)
            .fade_rule($spec.rule)
            .accuracy($spec.accuracy)
            .kernel($kernel)
            .build()
            .map(|l| Box::new(l) as _)
    };
}

macro_rules! build_light {
    ($spec:expr, $kernel:expr, $F:ty, $V:ident, $Cyl:ident, $Spot:ident, $Point:ident) => {{
        let s: &Spec = $spec;
        let v = |p: [f64; 3]| $V::from_array(p.map(|c| c as $F));
        let (l, at) = (v(s.location), v(s.point_at));
        let built: Result<Box<dyn Attenuation<Real = $F, Point = $V>>, Error> = match s.shape {
            Shape::Cylinder(a) => finish!(shaped!($Cyl::builder(l, at), a, $F), s, $kernel, $F),
            Shape::Spot(a) => finish!(shaped!($Spot::builder(l, at), a, $F), s, $kernel, $F),
            Shape::Point => finish!($Point::builder(l), s, $kernel, $F),
        };
        built.unwrap_or_else(|e| panic!("{s:?}: {e}"))
    }};
}

impl Spec {
    pub fn light32(&self, kernel: Kernel) -> Light32 {
        build_light!(
            self,
            kernel,
            f32,
            Vec3,
            CylinderLight,
            SpotLight,
            PointLight
        )
    }

    pub fn light64(&self, kernel: Kernel) -> Light64 {
        build_light!(
            self,
            kernel,
            f64,
            DVec3,
            DCylinderLight,
            DSpotLight,
            DPointLight
        )
    }

    /// The same light with every parameter rounded to f32 (what an f32
    /// light is given).
    pub fn rounded_to_f32(&self) -> Spec {
        let r = |x: f64| f64::from(x as f32);
        let round = |a: Axis| Axis {
            radius: r(a.radius),
            falloff: r(a.falloff),
            tightness: r(a.tightness),
        };
        let shape = match self.shape {
            Shape::Cylinder(a) => Shape::Cylinder(round(a)),
            Shape::Spot(a) => Shape::Spot(round(a)),
            Shape::Point => Shape::Point,
        };
        Spec {
            shape,
            location: self.location.map(r),
            point_at: self.point_at.map(r),
            fade_distance: r(self.fade_distance),
            fade_power: r(self.fade_power),
            ..*self
        }
    }

    /// Every length of the light times `scale` (a spot's angles stay).
    pub fn scaled(&self, scale: f64) -> Spec {
        let shape = match self.shape {
            Shape::Cylinder(a) => Shape::Cylinder(Axis {
                radius: a.radius * scale,
                falloff: a.falloff * scale,
                ..a
            }),
            other => other,
        };
        Spec {
            shape,
            location: self.location.map(|c| c * scale),
            point_at: self.point_at.map(|c| c * scale),
            fade_distance: self.fade_distance * scale,
            ..*self
        }
    }

    /// The reference for this spec's (already rounded) parameters.
    pub fn reference(&self) -> Reference {
        let fade = RefFade::new(self.fade_distance, self.fade_power, self.rule);
        match self.shape {
            Shape::Cylinder(a) => Reference::Cylinder(RefCylinder {
                location: self.location,
                axis: unit(sub(self.point_at, self.location)),
                radius: a.radius,
                falloff: a.falloff,
                tightness: a.tightness,
                fade,
            }),
            Shape::Spot(a) => Reference::Spot(RefFadedSpot {
                spot: RefSpot::new(
                    self.location,
                    self.point_at,
                    a.radius,
                    a.falloff,
                    a.tightness,
                ),
                fade,
            }),
            Shape::Point => Reference::Point(RefPoint {
                location: self.location,
                fade,
            }),
        }
    }

    pub fn bound(&self) -> f64 {
        RefFade::new(self.fade_distance, self.fade_power, self.rule).bound()
    }

    /// "cylinder", "spot+classic fade", ...: how the sweep groups results.
    pub fn kind(&self) -> String {
        let shape = match self.shape {
            Shape::Cylinder(_) => "cylinder",
            Shape::Spot(_) => "spot",
            Shape::Point => "point",
        };
        let fade = match RefFade::new(self.fade_distance, self.fade_power, self.rule) {
            RefFade::None => "",
            RefFade::Classic { .. } => "+classic fade",
            RefFade::Inverse { .. } => "+inverse fade",
        };
        format!("{shape}{fade}")
    }
}

// --- the seeded sweep ----------------------------------------------------------

/// A unit vector perpendicular to the unit `axis`, at azimuth `phi`.
pub fn perpendicular(axis: [f64; 3], phi: f64) -> [f64; 3] {
    let helper = if axis[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = unit(cross(axis, helper));
    let e2 = cross(axis, e1);
    [0, 1, 2].map(|i| e1[i] * phi.cos() + e2[i] * phi.sin())
}

pub fn random_fade(rng: &mut Rng) -> (f64, f64) {
    match rng.next_u64() % 3 {
        0 => (0.0, 0.0),
        1 => (rng.log_uniform(0.1, 100.0), {
            let any = rng.uniform(0.05, 4.0);
            rng.pick(&[0.5, 1.0, 1.5, 2.0, 2.5, any])
        }),
        _ => {
            let any = rng.uniform(0.05, 3.0);
            (0.0, rng.pick(&[0.5, 1.0, 2.0, 3.0, any]))
        }
    }
}

pub fn random_tightness(rng: &mut Rng) -> f64 {
    let any = rng.uniform(0.0, 10.0);
    rng.pick(&[0.0, 0.0, 1.0, 2.0, 3.0, 7.0, 64.0, 50.5, any])
}

pub fn random_spec(rng: &mut Rng, accuracy: Accuracy) -> Spec {
    let location = [0, 1, 2].map(|_| rng.uniform(-50.0, 50.0));
    let axis = rng.direction();
    let reach = rng.log_uniform(0.1, 100.0);
    let point_at = [0, 1, 2].map(|i| location[i] + axis[i] * reach);
    let shape = match rng.next_u64() % 3 {
        0 | 1 => {
            let falloff = rng.log_uniform(0.01, 100.0);
            let (a, b) = (rng.unit(), rng.unit());
            // R = 0, R < 0, R == F, R > F, and R < F twice as often.
            let radius = falloff * rng.pick(&[0.0, -0.3, 1.0, 1.7, a, b]);
            Shape::Cylinder(Axis {
                radius,
                falloff,
                tightness: random_tightness(rng),
            })
        }
        _ => {
            let falloff = rng.uniform(1.0, 80.0);
            Shape::Spot(Axis {
                radius: falloff * rng.unit(),
                falloff,
                tightness: random_tightness(rng),
            })
        }
    };
    let (fade_distance, fade_power) = random_fade(rng);
    Spec {
        shape,
        location,
        point_at,
        fade_distance,
        fade_power,
        rule: FadeRule::PovRay38,
        accuracy,
    }
}

/// Points around `spec`'s light: mostly where the attenuation changes
/// (bands, edges, the cut at k = 0, near the light), some far away.
pub fn random_points(rng: &mut Rng, spec: &Spec, count: usize) -> Vec<[f64; 3]> {
    let l = spec.location;
    let axis = unit(sub(spec.point_at, l));
    (0..count)
        .map(|_| {
            let phi = rng.uniform(0.0, 2.0 * PI);
            let e = perpendicular(axis, phi);
            let (k, rho) = match spec.shape {
                Shape::Cylinder(Axis {
                    radius, falloff, ..
                }) => {
                    let w = match rng.next_u64() % 4 {
                        0 => rng.uniform(0.0, 1.2),
                        1 => (radius.abs() / falloff) * rng.uniform(0.98, 1.02),
                        2 => rng.uniform(0.98, 1.02),
                        _ => rng.uniform(0.0, 1.0),
                    };
                    let k = match rng.next_u64() % 5 {
                        0 => falloff * rng.uniform(-1e-3, 1e-3),
                        1 => falloff * rng.log_uniform(1e-3, 1e4),
                        2 => -falloff * rng.uniform(0.0, 2.0),
                        _ => falloff * rng.uniform(0.0, 30.0),
                    };
                    (k, w * falloff)
                }
                Shape::Spot(Axis {
                    radius, falloff, ..
                }) => {
                    let theta = match rng.next_u64() % 3 {
                        0 => radius.to_radians() * rng.uniform(0.97, 1.03),
                        1 => falloff.to_radians() * rng.uniform(0.97, 1.03),
                        _ => rng.uniform(0.0, PI),
                    };
                    let dist = rng.log_uniform(1e-2, 1e3);
                    (dist * theta.cos(), dist * theta.sin())
                }
                Shape::Point => (rng.log_uniform(1e-2, 1e3), 0.0),
            };
            let dir = match spec.shape {
                Shape::Point => rng.direction(),
                _ => axis,
            };
            [0, 1, 2].map(|i| l[i] + k * dir[i] + rho * e[i])
        })
        .collect()
}

/// The sweep's size: lights, and points per light.
pub const SWEEP_LIGHTS: usize = 160;
pub const SWEEP_POINTS: usize = 700;

/// The seeds of the `f32` sweeps, per tier.
pub const F32_PRECISE_SEED: u64 = 0x5eed_0001;
pub const F32_FAST_SEED: u64 = 0x5eed_0002;

/// The sweep's lights in the order it draws them, each with its points:
/// [`SWEEP_LIGHTS`] random lights (cylinders and spots, any fade) with
/// [`SWEEP_POINTS`] points each, every one followed by a point light with
/// the same location and fade and a quarter as many points.
pub fn sweep_cases(seed: u64, accuracy: Accuracy) -> Vec<(Spec, Vec<[f64; 3]>)> {
    let mut rng = Rng::new(seed);
    let mut cases = Vec::new();
    for _ in 0..SWEEP_LIGHTS {
        let spec = random_spec(&mut rng, accuracy);
        let points = random_points(&mut rng, &spec, SWEEP_POINTS);
        cases.push((spec, points));
        // Point lights with the same fade.
        let point = Spec {
            shape: Shape::Point,
            ..spec
        };
        let points = random_points(&mut rng, &point, SWEEP_POINTS / 4);
        cases.push((point, points));
    }
    cases
}

/// The lights and points of the robust-path sweep (huge and tiny scenes):
/// [`SWEEP_LIGHTS`]` / 2` random lights with the precise tier and without
/// the inverse-power fade (it is not scale-invariant: its power is set to
/// 0), [`SWEEP_POINTS`]` / 2` points each. The test gives them to the
/// lights scaled by the powers of two of [`SCALED_F32_EXPONENTS`] and
/// [`SCALED_F64_EXPONENTS`] ([`Spec::scaled`], [`Spec::fade_at_scale`])
/// and compares with the reference at the unscaled ones.
pub fn scaled_scene_cases() -> Vec<(Spec, Vec<[f64; 3]>)> {
    let mut rng = Rng::new(0x5eed_0005);
    let mut cases = Vec::new();
    for _ in 0..SWEEP_LIGHTS / 2 {
        let mut spec = random_spec(&mut rng, Accuracy::Precise);
        if spec.fade_distance == 0.0 {
            spec.fade_power = 0.0;
        }
        let points = random_points(&mut rng, &spec, SWEEP_POINTS / 2);
        cases.push((spec, points));
    }
    cases
}

/// The scales (powers of two) of the robust-path sweep, far outside the
/// fast paths' ranges, per width.
pub const SCALED_F32_EXPONENTS: [i32; 4] = [-70, -45, 45, 70];
pub const SCALED_F64_EXPONENTS: [i32; 4] = [-900, -600, 600, 900];

impl Spec {
    /// The light for the scaled scene at `scale`: POV-Ray's threshold is
    /// absolute, so a fade distance scaled to 1e-10 or less fades nothing
    /// (its power set to 0 here).
    pub fn fade_at_scale(&self, scale: f64) -> Spec {
        if self.fade_distance * scale <= POVRAY_FADE_EPSILON {
            Spec {
                fade_power: 0.0,
                ..*self
            }
        } else {
            *self
        }
    }
}
