//! Light sets (`LightSet`, `DLightSet`): the culling guarantee of
//! `lights_in_box`, `shade_points` against an all-pairs sum written here
//! from the public per-light API (`intensity_batch`, `light_direction`,
//! glam's `dot`), `visit_tile`, non-finite inputs, the typed errors, the
//! `rayon` variants, a set of 100 000 lights, and a report of how tight the
//! culling is.
//!
//! Every reference value comes from the lights themselves, one at a time:
//! the set's contract is stated in terms of them. The code that is written
//! once for both widths lives in the `widths!` macro, expanded into the
//! modules `f32_sets` and `f64_sets`.

// SplitMix64, the tests' seeded generator.
#[path = "common/rng.rs"]
mod rng;
#[path = "common/vector.rs"]
mod vector;

use core::f64::consts::{PI, TAU};
use core::ops::RangeInclusive;

use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;
use spotlight::glam::Vec3;
use spotlight::{Accuracy, Attenuation, DLightSet, Light, LightId, LightSet, Real};

use rng::Rng;
use vector::{add, cross, dot, norm, normalized_by_inverse, scale, sub};

/// A proptest configuration with `cases` cases and no regression files
/// (this file must not leave any behind).
fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------
// Static properties.

const fn send_sync<T: Send + Sync>() {}
const fn id_traits<T: Copy + Eq + Ord + core::hash::Hash + core::fmt::Debug>() {}
const _: () = {
    send_sync::<LightSet>();
    send_sync::<DLightSet>();
    id_traits::<LightId>();
};

// ---------------------------------------------------------------------------
// Vectors in f64 (the plain helpers are tests/common/vector.rs's), and the
// tests' deterministic generator (tests/common/rng.rs) for the bulk of the
// sampling (proptest draws the lights, the boxes' kinds and the seeds).

/// Two unit vectors perpendicular to the unit `axis` and to each other.
fn perpendiculars(axis: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if axis[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = normalized_by_inverse(cross(axis, helper));
    (e1, cross(axis, e1))
}

// ---------------------------------------------------------------------------
// Lights, as plain parameters (every value exactly representable in f32, so
// the f32 and f64 lights of a spec have the same parameters).

#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    /// Angles in degrees.
    Spot {
        radius: f64,
        falloff: f64,
    },
    /// Distances from the axis.
    Cylinder {
        radius: f64,
        falloff: f64,
    },
    Point,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Fade {
    None,
    Classic {
        distance: f64,
        power: f64,
    },
    /// `fade_distance 0`: `D^(−power)` under POV-Ray 3.8's rule.
    InversePower {
        power: f64,
    },
}

impl Fade {
    /// `(fade_distance, fade_power)` for the builders.
    fn params(self) -> (f64, f64) {
        match self {
            Fade::None => (0.0, 0.0),
            Fade::Classic { distance, power } => (distance, power),
            Fade::InversePower { power } => (0.0, power),
        }
    }

    /// The exact fade factor at distance `d` (along the axis for a
    /// cylinder), capped where the lights cap it.
    fn factor(self, d: f64) -> f64 {
        match self {
            Fade::None => 1.0,
            Fade::Classic { distance, power } => 2.0 / (1.0 + (d / distance).powf(power)),
            Fade::InversePower { power } => d.powf(-power).min(2f64.powi(64)),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Spec {
    shape: Shape,
    location: [f64; 3],
    target: [f64; 3],
    tightness: f64,
    fade: Fade,
    fast: bool,
}

impl Spec {
    fn axis(&self) -> [f64; 3] {
        normalized_by_inverse(sub(self.target, self.location))
    }

    /// The widest angle a spotlight can light (radians): its hard edge, its
    /// falloff, or 90°.
    fn edge_angle(&self) -> f64 {
        match self.shape {
            Shape::Spot { radius, falloff } => {
                let deg = if radius >= 90.0 {
                    90.0
                } else if falloff <= radius {
                    radius
                } else {
                    falloff.min(90.0)
                };
                deg.to_radians()
            }
            _ => PI / 2.0,
        }
    }

    /// The exact fade factor at `p`.
    fn fade_factor(&self, p: [f64; 3]) -> f64 {
        let d = sub(p, self.location);
        match self.shape {
            Shape::Cylinder { .. } => self.fade.factor(dot(d, self.axis())),
            _ => self.fade.factor(norm(d)),
        }
    }
}

fn round32(x: f64) -> f64 {
    f64::from(x as f32)
}

/// Spot angles from 0.01° to 120°, log-uniform.
fn angle() -> impl Strategy<Value = f64> {
    (-2.0f64..120f64.log10()).prop_map(|e| 10f64.powf(e))
}

fn tightness() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => Just(0.0),
        2 => (0u32..=100).prop_map(f64::from),
        1 => Just(7.3),
        2 => 0.0f64..100.0,
    ]
}

fn fade() -> impl Strategy<Value = Fade> {
    let power = prop_oneof![0.5f64..3.0, Just(1.0), Just(2.0)];
    prop_oneof![
        2 => Just(Fade::None),
        2 => (0.5f64..50.0, power.clone())
            .prop_map(|(distance, power)| Fade::Classic { distance, power }),
        1 => power.prop_map(|power| Fade::InversePower { power }),
    ]
}

fn shape() -> impl Strategy<Value = Shape> {
    let spot = prop_oneof![
        // Independent: the radius is above the falloff half the time.
        (angle(), angle()),
        // A smooth band.
        (angle(), 1.0f64..4.0).prop_map(|(r, k)| (r, (r * k).min(120.0))),
        // A hard edge.
        angle().prop_map(|r| (r, r)),
    ]
    .prop_map(|(radius, falloff)| Shape::Spot { radius, falloff });
    let cylinder = (
        (0.05f64.ln()..5f64.ln()).prop_map(f64::exp),
        prop_oneof![Just(0.0), 0.0f64..1.0, Just(1.0), 1.0f64..2.0],
    )
        .prop_map(|(falloff, k)| Shape::Cylinder {
            radius: falloff * k,
            falloff,
        });
    prop_oneof![3 => spot, 2 => cylinder, 1 => Just(Shape::Point)]
}

/// Where lights go.
#[derive(Clone, Copy, Debug)]
enum Placement {
    /// Anywhere within ±50, pointing anywhere.
    Anywhere,
    /// Over the floor of `scene_points`: within ±72 horizontally, 0.5 to 20
    /// up, mostly pointing down.
    Scene,
}

fn spec(placement: Placement) -> impl Strategy<Value = Spec> {
    let any_dir = [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0]
        .prop_filter("not too short", |d| norm(*d) > 0.1)
        .prop_map(normalized_by_inverse);
    let (location, dir) = match placement {
        Placement::Anywhere => (
            [-50.0f64..50.0, -50.0f64..50.0, -50.0f64..50.0].boxed(),
            any_dir.boxed(),
        ),
        Placement::Scene => (
            [-72.0f64..72.0, -72.0f64..72.0, 0.5f64..20.0].boxed(),
            prop_oneof![
                4 => [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..-0.1].prop_map(normalized_by_inverse),
                1 => any_dir,
            ]
            .boxed(),
        ),
    };
    let length = (0.5f64.ln()..10f64.ln()).prop_map(f64::exp);
    (
        shape(),
        location,
        dir,
        length,
        tightness(),
        fade(),
        prop::bool::weighted(0.25),
    )
        .prop_map(|(shape, location, dir, length, tightness, fade, fast)| {
            let r = |s: Shape| match s {
                Shape::Spot { radius, falloff } => Shape::Spot {
                    radius: round32(radius),
                    falloff: round32(falloff),
                },
                Shape::Cylinder { radius, falloff } => Shape::Cylinder {
                    radius: round32(radius),
                    falloff: round32(falloff),
                },
                Shape::Point => Shape::Point,
            };
            let fade = match fade {
                Fade::None => Fade::None,
                Fade::Classic { distance, power } => Fade::Classic {
                    distance: round32(distance),
                    power: round32(power),
                },
                Fade::InversePower { power } => Fade::InversePower {
                    power: round32(power),
                },
            };
            let location = location.map(round32);
            Spec {
                shape: r(shape),
                location,
                target: add(location, scale(dir, length)).map(round32),
                tightness: round32(tightness),
                fade,
                fast,
            }
        })
}

/// A light's colour: mostly random, sometimes black or with a black
/// component.
fn color() -> impl Strategy<Value = [f64; 3]> {
    let c = || (0.0f32..1.0).prop_map(f64::from);
    prop_oneof![
        1 => Just([0.0; 3]),
        2 => (c(), c(), c(), 0usize..3).prop_map(|(a, b, d, zero)| {
            let mut v = [a, b, d];
            v[zero] = 0.0;
            v
        }),
        17 => [c(), c(), c()],
    ]
}

/// Lights over the floor, their colours (as many as the largest scene),
/// and a seed for the points.
type Scene = (Vec<Spec>, Vec<[f64; 3]>, u64);

fn scene(lights: RangeInclusive<usize>) -> impl Strategy<Value = Scene> {
    let most = *lights.end();
    (
        prop::collection::vec(spec(Placement::Scene), lights),
        prop::collection::vec(color(), most),
        any::<u64>(),
    )
}

/// Lights anywhere, a cutoff, boxes (which light each is built round, and
/// how), and a seed.
type GuaranteeCase = (Vec<Spec>, f64, Vec<(prop::sample::Index, u8)>, u64);

fn guarantee_case() -> impl Strategy<Value = GuaranteeCase> {
    (
        prop::collection::vec(spec(Placement::Anywhere), 1..=6),
        prop_oneof![Just(0.0), Just(1.0 / 1024.0), Just(0.1)],
        prop::collection::vec((any::<prop::sample::Index>(), 0u8..8), 1..=8),
        any::<u64>(),
    )
}

/// Draws one value of `strategy` (for the tests that are not property
/// tests, but want the same kinds of lights).
fn draw<S: Strategy>(strategy: S, runner: &mut TestRunner) -> S::Value {
    strategy.new_tree(runner).expect("strategy draws").current()
}

// ---------------------------------------------------------------------------
// Everything written once for both widths.

macro_rules! widths {
    ($($body:tt)*) => {
        /// `LightSet` with `f32` lights and `Vec3` points.
        mod f32_sets {
            #![allow(dead_code)]
            use super::*;
            type F = f32;
            type V = spotlight::glam::Vec3;
            type Set = spotlight::LightSet;
            type L = spotlight::Light;
            type Spot = spotlight::SpotLight;
            type Cyl = spotlight::CylinderLight;
            type Pt = spotlight::PointLight;
            $($body)*
        }

        /// `DLightSet` with `f64` lights and `DVec3` points.
        mod f64_sets {
            #![allow(dead_code)]
            use super::*;
            type F = f64;
            type V = spotlight::glam::DVec3;
            type Set = spotlight::DLightSet;
            type L = spotlight::DLight;
            type Spot = spotlight::DSpotLight;
            type Cyl = spotlight::DCylinderLight;
            type Pt = spotlight::DPointLight;
            $($body)*
        }
    };
}

widths! {
    use spotlight::Error;

    /// `a`, rounded to the width.
    pub(super) fn v(a: [f64; 3]) -> V {
        V::new(F::from_f64(a[0]), F::from_f64(a[1]), F::from_f64(a[2]))
    }

    pub(super) fn wide(p: V) -> [f64; 3] {
        [p.x.to_f64(), p.y.to_f64(), p.z.to_f64()]
    }

    pub(super) fn light(s: &Spec) -> L {
        let accuracy = if s.fast { Accuracy::Fast } else { Accuracy::Precise };
        let (distance, power) = s.fade.params();
        let (distance, power) = (F::from_f64(distance), F::from_f64(power));
        let (location, target) = (v(s.location), v(s.target));
        let f = F::from_f64;
        match s.shape {
            Shape::Spot { radius, falloff } => Spot::builder(location, target)
                .radius(f(radius))
                .falloff(f(falloff))
                .tightness(f(s.tightness))
                .accuracy(accuracy)
                .fade(distance, power)
                .build()
                .expect("valid spot")
                .into(),
            Shape::Cylinder { radius, falloff } => Cyl::builder(location, target)
                .radius(f(radius))
                .falloff(f(falloff))
                .tightness(f(s.tightness))
                .accuracy(accuracy)
                .fade(distance, power)
                .build()
                .expect("valid cylinder")
                .into(),
            Shape::Point => Pt::builder(location)
                .accuracy(accuracy)
                .fade(distance, power)
                .build()
                .expect("valid point light")
                .into(),
        }
    }

    /// The set of `specs` with `colors` at `cutoff`, and the lights pushed
    /// (checking that ids are handed out in push order).
    pub(super) fn build_set(specs: &[Spec], colors: &[[f64; 3]], cutoff: F) -> (Set, Vec<L>, Vec<V>) {
        let mut set = Set::with_cutoff(cutoff).expect("valid cutoff");
        let lights: Vec<L> = specs.iter().map(light).collect();
        let colors: Vec<V> = colors.iter().take(lights.len()).map(|&c| v(c)).collect();
        assert_eq!(colors.len(), lights.len(), "a colour per light");
        for (i, (l, c)) in lights.iter().zip(&colors).enumerate() {
            let id = set.push(*l, *c).expect("valid colour");
            assert_eq!(id.index(), i);
        }
        (set, lights, colors)
    }

    pub(super) fn soa(points: &[V]) -> [Vec<F>; 3] {
        [
            points.iter().map(|p| p.x).collect(),
            points.iter().map(|p| p.y).collect(),
            points.iter().map(|p| p.z).collect(),
        ]
    }

    /// `intensity_batch` at `points`.
    pub(super) fn batch(light: &L, points: &[V]) -> Vec<F> {
        let [xs, ys, zs] = soa(points);
        let mut out = vec![F::NAN; points.len()];
        Attenuation::intensity_batch(light, &xs, &ys, &zs, &mut out).expect("equal lengths");
        out
    }

    /// Whether `a` counts as reaching at `cutoff`: at least the cutoff, or
    /// more than 0 for a cutoff of 0.
    pub(super) fn reaches(a: F, cutoff: F) -> bool {
        if cutoff == 0.0 {
            a > 0.0
        } else {
            a >= cutoff
        }
    }

    /// What the guarantee says of a light a box query leaves out, at one
    /// point: below the cutoff, exactly 0 for a cutoff of 0 (NaN fails both).
    pub(super) fn below(a: F, cutoff: F) -> bool {
        if cutoff == 0.0 {
            a == 0.0
        } else {
            a < cutoff
        }
    }

    pub(super) fn same_bits(a: V, b: V) -> bool {
        a.to_array()
            .iter()
            .zip(b.to_array())
            .all(|(x, y)| x.to_bits() == y.to_bits())
    }

    /// The independent reference: for each light in push order, its
    /// `intensity_batch` over every point, then
    /// `out[i] += color · (a[i] · max(0, N·L))` with `L` its
    /// `light_direction` and glam's `dot`.
    pub(super) fn all_pairs(lights: &[L], colors: &[V], points: &[V], normals: &[V]) -> Vec<V> {
        let mut out = vec![V::ZERO; points.len()];
        for (light, &color) in lights.iter().zip(colors) {
            let a = batch(light, points);
            for i in 0..points.len() {
                out[i] += color * (a[i] * normals[i].dot(Attenuation::light_direction(light, points[i])).max(0.0));
            }
        }
        out
    }

    // -----------------------------------------------------------------------
    // Boxes and the points sampled in them.

    /// `a + (b − a) · t`, inside `[a, b]`.
    fn lerp(a: F, b: F, t: f64) -> F {
        if t <= 0.0 {
            return a;
        }
        if t >= 1.0 {
            return b;
        }
        let x = F::from_f64(a.to_f64() + (b.to_f64() - a.to_f64()) * t);
        x.clamp(a, b)
    }

    /// Points of the closed box: its corners, face centres, edge midpoints
    /// and centre, `random` random points (a third of them on a face), and
    /// each of `hints` clamped into the box.
    pub(super) fn box_samples(min: V, max: V, rng: &mut Rng, random: usize, hints: &[V]) -> Vec<V> {
        let (lo, hi) = (min.to_array(), max.to_array());
        let mut out = Vec::with_capacity(27 + random + hints.len());
        for k in 0..27 {
            let t = [k % 3, k / 3 % 3, k / 9].map(|i| 0.5 * i as f64);
            out.push(V::from_array([0, 1, 2].map(|i| lerp(lo[i], hi[i], t[i]))));
        }
        for j in 0..random {
            let mut t = [0; 3].map(|_| rng.unit());
            if j % 3 == 0 {
                t[rng.below(3)] = if rng.coin() { 0.0 } else { 1.0 };
            }
            out.push(V::from_array([0, 1, 2].map(|i| lerp(lo[i], hi[i], t[i]))));
        }
        out.extend(hints.iter().map(|h| h.clamp(min, max)));
        out
    }

    /// Points of interest for a light and a box, to clamp into it: the
    /// light's location, and points of its axis level with the box's
    /// corners and centre (where the box comes nearest the axis, about).
    pub(super) fn axis_hints(s: &Spec, min: V, max: V) -> Vec<V> {
        let mut out = vec![v(s.location)];
        if s.shape == Shape::Point {
            return out;
        }
        let axis = s.axis();
        let (lo, hi) = (wide(min), wide(max));
        for k in 0..9 {
            let p = if k == 8 {
                scale(add(lo, hi), 0.5)
            } else {
                [0, 1, 2].map(|i| if k >> i & 1 == 0 { lo[i] } else { hi[i] })
            };
            let t = dot(sub(p, s.location), axis);
            out.push(v(add(s.location, scale(axis, t))));
        }
        out
    }

    /// Bisects `t` in `[lo, hi]` for the last point `g(t)` (rounded to the
    /// width) the light reaches, from a reached `g(lo)` to an unreached
    /// `g(hi)`; `None` unless the ends are so.
    fn bisect(light: &L, cutoff: F, g: impl Fn(f64) -> [f64; 3], mut lo: f64, mut hi: f64) -> Option<V> {
        let lit = |t: f64| reaches(Attenuation::intensity(light, v(g(t))), cutoff);
        if !lit(lo) || lit(hi) {
            return None;
        }
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            if lit(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(v(g(lo)))
    }

    /// A point at the edge of the region the light reaches (the last
    /// reached point of a bisection): across the cone or the cylinder at
    /// a random distance, or out along a lit direction to where the fade
    /// ends.
    pub(super) fn edge_point(s: &Spec, light: &L, cutoff: F, rng: &mut Rng) -> Option<V> {
        let axis = s.axis();
        let (e1, e2) = perpendiculars(axis);
        let phi = rng.uniform(0.0, TAU);
        let e = add(scale(e1, phi.cos()), scale(e2, phi.sin()));
        let loc = s.location;
        let across = s.shape != Shape::Point && rng.coin();
        if across {
            let d = rng.log_uniform(0.05, 200.0);
            let found = match s.shape {
                Shape::Spot { .. } => bisect(
                    light,
                    cutoff,
                    |t| add(loc, scale(add(scale(axis, t.cos()), scale(e, t.sin())), d)),
                    0.0,
                    PI,
                ),
                Shape::Cylinder { falloff, .. } => bisect(
                    light,
                    cutoff,
                    |r| add(loc, add(scale(axis, d), scale(e, r))),
                    0.0,
                    2.0 * falloff + 1.0,
                ),
                Shape::Point => None,
            };
            if found.is_some() {
                return found;
            }
        }
        let (base, dir) = match s.shape {
            Shape::Spot { .. } => {
                let t = rng.unit().powi(2) * s.edge_angle();
                (loc, add(scale(axis, t.cos()), scale(e, t.sin())))
            }
            Shape::Cylinder { falloff, .. } => {
                (add(loc, scale(e, rng.unit().powi(2) * falloff)), axis)
            }
            Shape::Point => (loc, rng.unit_vector_by_inverse()),
        };
        bisect(
            light,
            cutoff,
            |t| add(base, scale(dir, t.exp())),
            1e-3f64.ln(),
            1e6f64.ln(),
        )
    }

    /// A box built round light `s` in one of eight ways (see the match);
    /// reached points found on the way go to `lit`.
    pub(super) fn make_box(kind: u8, s: &Spec, light: &L, cutoff: F, rng: &mut Rng, lit: &mut Vec<V>) -> (V, V) {
        let loc = s.location;
        let around = |c: [f64; 3], h: [f64; 3]| (v(sub(c, h)), v(add(c, h)));
        if (2..=4).contains(&kind) {
            if let Some(p) = edge_point(s, light, cutoff, rng) {
                lit.push(p);
                let r = norm(sub(wide(p), loc)).max(1e-3) * rng.log_uniform(1e-7, 1e-1);
                let h = [0; 3].map(|_| r * rng.uniform(0.1, 1.0));
                return match kind {
                    // The edge point alone.
                    2 => (p, p),
                    // A small box straddling the edge.
                    3 => around(wide(p), h),
                    // A small box with the edge point as a corner.
                    _ => {
                        let q = v(add(wide(p), h.map(|c| c * rng.coin_sign())));
                        (p.min(q), p.max(q))
                    }
                };
            }
        }
        match kind {
            // A point near the light, in or near the lit cone.
            1 => {
                let axis = s.axis();
                let (e1, e2) = perpendiculars(axis);
                let phi = rng.uniform(0.0, TAU);
                let e = add(scale(e1, phi.cos()), scale(e2, phi.sin()));
                let t = rng.unit() * 1.3 * s.edge_angle();
                let d = rng.log_uniform(0.01, 100.0);
                let p = v(add(loc, scale(add(scale(axis, t.cos()), scale(e, t.sin())), d)));
                (p, p)
            }
            // A tiny box touching the light's location, or round it.
            5 => {
                let r = [0; 3].map(|_| rng.log_uniform(1e-4, 0.1));
                if rng.below(3) == 0 {
                    around(loc, r)
                } else {
                    let (p, q) = (v(loc), v(add(loc, r.map(|c| c * rng.coin_sign()))));
                    (p.min(q), p.max(q))
                }
            }
            // Behind the light.
            6 => {
                let d = rng.log_uniform(0.1, 50.0);
                around(sub(loc, scale(s.axis(), d)), [d * rng.uniform(0.05, 0.9); 3])
            }
            // Huge.
            7 => around(
                [0; 3].map(|_| rng.uniform(-100.0, 100.0)),
                [0; 3].map(|_| rng.log_uniform(1e3, 1e6)),
            ),
            // Anywhere near the light, of any size.
            _ => {
                let c = add(loc, scale(rng.unit_vector_by_inverse(), rng.log_uniform(0.01, 100.0)));
                around(c, [0; 3].map(|_| rng.log_uniform(1e-3, 10.0)))
            }
        }
    }

    /// A set with the specs and lights pushed into it, and its cutoff.
    pub(super) struct SetUnderTest<'a> {
        pub(super) set: &'a Set,
        pub(super) specs: &'a [Spec],
        pub(super) lights: &'a [L],
        pub(super) cutoff: F,
    }

    /// The box `min..=max` against every light of the set: the ids listed
    /// (checked to be in push order), and a description of each light left
    /// out that is not below the cutoff (0 for a cutoff of 0) at one of the
    /// points sampled in the box, by `intensity` or by `intensity_batch`.
    /// Each light is sampled at the box's corners, face centres and edge
    /// midpoints, `random` random points, the `lit` points, and its own
    /// axis hints.
    pub(super) fn box_violations(
        scene: &SetUnderTest,
        (min, max): (V, V),
        lit: &[V],
        random: usize,
        rng: &mut Rng,
    ) -> (Vec<LightId>, Vec<String>) {
        let &SetUnderTest { set, specs, lights, cutoff } = scene;
        let listed: Vec<LightId> = set.lights_in_box(min, max).expect("valid box").collect();
        assert!(
            listed.windows(2).all(|w| w[0] < w[1]) && listed.iter().all(|id| id.index() < lights.len()),
            "ids not in push order, or out of range: {listed:?}"
        );
        let shared = box_samples(min, max, rng, random, lit);
        let mut violations = Vec::new();
        let mut next = listed.iter().peekable();
        for (i, light) in lights.iter().enumerate() {
            if next.peek().is_some_and(|id| id.index() == i) {
                next.next();
                continue;
            }
            let mut samples = shared.clone();
            samples.extend(axis_hints(&specs[i], min, max).iter().map(|h| h.clamp(min, max)));
            let batched = batch(light, &samples);
            if let Some((p, a, b)) = samples
                .iter()
                .zip(&batched)
                .map(|(p, &b)| (p, Attenuation::intensity(light, *p), b))
                .find(|&(_, a, b)| !(below(a, cutoff) && below(b, cutoff)))
            {
                violations.push(format!(
                    "light {i} ({:?}) is not listed for the box {min:?}..={max:?} at cutoff \
                     {cutoff}, but at {p:?} in the box its intensity is {a} (batch {b})",
                    specs[i]
                ));
            }
        }
        (listed, violations)
    }

    /// [`box_violations`], failing the case on the first violation.
    pub(super) fn check_box(
        scene: &SetUnderTest,
        b: (V, V),
        lit: &[V],
        random: usize,
        rng: &mut Rng,
    ) -> Result<Vec<LightId>, TestCaseError> {
        let (listed, violations) = box_violations(scene, b, lit, random, rng);
        prop_assert!(violations.is_empty(), "{}", violations[0]);
        Ok(listed)
    }

    // -----------------------------------------------------------------------
    // Scenes.

    /// A floor of 64 × 64 points (2 apart over ±64, jittered) laid out in
    /// 16 × 16 tiles of 256 consecutive points, normals up but one in eight
    /// at random; then 512 points anywhere over the floor and up to 25
    /// high, with random normals.
    pub(super) fn scene_points(seed: u64) -> (Vec<V>, Vec<V>) {
        let mut rng = Rng::new(seed);
        let (mut points, mut normals) = (Vec::new(), Vec::new());
        for tile in 0..16 {
            let (tx, ty) = (tile % 4, tile / 4);
            for k in 0..256 {
                let (i, j) = (tx * 16 + k % 16, ty * 16 + k / 16);
                let x = -64.0 + 2.0 * i as f64 + rng.uniform(-0.5, 0.5);
                let y = -64.0 + 2.0 * j as f64 + rng.uniform(-0.5, 0.5);
                let z = if rng.below(4) == 0 { rng.uniform(0.0, 0.5) } else { 0.0 };
                points.push(v([x, y, z]));
                normals.push(if rng.below(8) == 0 {
                    v(rng.unit_vector_by_inverse())
                } else {
                    V::Z
                });
            }
        }
        for _ in 0..512 {
            points.push(v([
                rng.uniform(-80.0, 80.0),
                rng.uniform(-80.0, 80.0),
                rng.uniform(-2.0, 25.0),
            ]));
            normals.push(v(rng.unit_vector_by_inverse()));
        }
        (points, normals)
    }

    proptest! {
        #![proptest_config(config(128))]

        /// The guarantee of `lights_in_box`: a light it leaves out is below
        /// the cutoff (exactly 0 for a cutoff of 0) everywhere in the box,
        /// on random lights of every kind and boxes of every kind (points,
        /// boxes straddling the lit region's edge found by bisection, boxes
        /// touching the light, behind it, huge ones).
        #[test]
        fn unlisted_lights_are_below_the_cutoff_in_the_box(case in guarantee_case()) {
            let (specs, cutoff, boxes, seed) = case;
            let cutoff = F::from_f64(cutoff);
            let (set, lights, _) = build_set(&specs, &vec![[1.0; 3]; specs.len()], cutoff);
            let mut rng = Rng::new(seed);
            for (index, kind) in boxes {
                let j = index.index(specs.len());
                let mut lit = Vec::new();
                let b = make_box(kind, &specs[j], &lights[j], cutoff, &mut rng, &mut lit);
                let under = SetUnderTest { set: &set, specs: &specs, lights: &lights, cutoff };
                check_box(&under, b, &lit, 200, &mut rng)?;
            }
        }
    }

    /// A stage so dense that every tile lists dozens of lights, each
    /// lighting a few of its points (so the set splits its tiles into
    /// sub-tiles): `shade_points` is still the all-pairs sum bit for bit
    /// at cutoff 0, with the floor in tiles, in scanlines and shuffled,
    /// with non-finite points among the finite ones.
    #[test]
    fn dense_scenes_are_the_all_pairs_sum_bit_for_bit() {
        let mut rng = Rng::new(0x5B71);
        let mut specs = Vec::new();
        for j in 0..24 {
            for i in 0..24 {
                let (x, y) = (-46.0 + 4.0 * i as f64, -46.0 + 4.0 * j as f64);
                let shape = match (i + j) % 5 {
                    4 => Shape::Cylinder { radius: 0.5, falloff: 2.0 },
                    _ => Shape::Spot { radius: 4.0, falloff: rng.pick(&[8.0, 12.0, 16.0]) },
                };
                specs.push(Spec {
                    shape,
                    location: [x, y, 10.0],
                    target: [x + rng.uniform(-2.0, 2.0), y, 0.0],
                    tightness: rng.pick(&[0.0, 1.5, 7.3]),
                    fade: if j % 2 == 0 { Fade::Classic { distance: 10.0, power: 2.0 } } else { Fade::None },
                    fast: rng.coin(),
                });
            }
        }
        let colors: Vec<[f64; 3]> = (0..specs.len()).map(|_| [0; 3].map(|_| rng.uniform(0.1, 1.0))).collect();
        let (set, lights, colors) = build_set(&specs, &colors, 0.0);
        let side = 96;
        let floor = |tile: usize| {
            let mut points = Vec::new();
            for ty in (0..side).step_by(tile) {
                for tx in (0..side).step_by(tile) {
                    for y in ty..(ty + tile).min(side) {
                        for x in tx..(tx + tile).min(side) {
                            points.push(v([-48.0 + x as f64, -48.0 + y as f64, 0.0]));
                        }
                    }
                }
            }
            points
        };
        let mut shuffled = floor(side);
        for i in (1..shuffled.len()).rev() {
            shuffled.swap(i, rng.below(i + 1));
        }
        for (order, mut points) in [("tiles", floor(16)), ("scanlines", floor(side)), ("shuffled", shuffled)] {
            for k in (37..points.len()).step_by(701) {
                points[k] = v([[f64::NAN, 0.0, 0.0], [0.0, f64::INFINITY, 0.0]][k % 2]);
            }
            let normals: Vec<V> = (0..points.len())
                .map(|_| if rng.below(8) == 0 { v(rng.unit_vector_by_inverse()) } else { V::Z })
                .collect();
            let expected = all_pairs(&lights, &colors, &points, &normals);
            let mut out = vec![V::splat(-1.0); points.len()];
            set.shade_points(&points, &normals, &mut out).expect("equal lengths");
            for i in 0..points.len() {
                assert!(
                    same_bits(out[i], expected[i]),
                    "{order}, point {i} {:?}: shade_points {:?}, all pairs {:?}",
                    points[i], out[i], expected[i]
                );
            }
            let lit = expected.iter().filter(|e| **e != V::ZERO).count();
            assert!(lit > points.len() / 2, "{order}: only {lit} points lit");
        }
    }

    proptest! {
        #![proptest_config(config(6))]

        /// With a cutoff of 0, `shade_points` (and `par_shade_points`) is
        /// the all-pairs sum, bit for bit.
        #[test]
        fn shade_points_is_the_all_pairs_sum_bit_for_bit(scene in scene(200..=400)) {
            let (specs, colors, seed) = scene;
            let (set, lights, colors) = build_set(&specs, &colors, 0.0);
            let (points, normals) = scene_points(seed);
            let expected = all_pairs(&lights, &colors, &points, &normals);
            let mut out = vec![V::splat(-1.0); points.len()];
            set.shade_points(&points, &normals, &mut out).expect("equal lengths");
            for i in 0..points.len() {
                prop_assert!(
                    same_bits(out[i], expected[i]),
                    "point {i} {:?} normal {:?}: shade_points {:?}, all pairs {:?}",
                    points[i], normals[i], out[i], expected[i]
                );
            }
            // The scene lights most of the points, so the comparison bites.
            let lit = expected.iter().filter(|e| **e != V::ZERO).count();
            prop_assert!(lit > points.len() / 2, "only {lit} points lit");
            #[cfg(feature = "rayon")]
            {
                let mut par = vec![V::splat(-1.0); points.len()];
                set.par_shade_points(&points, &normals, &mut par).expect("equal lengths");
                for i in 0..points.len() {
                    prop_assert!(same_bits(par[i], out[i]), "point {i}: par {:?}, serial {:?}", par[i], out[i]);
                }
            }
        }

        /// With a cutoff, `shade_points` differs from the all-pairs sum,
        /// per component, by at most `color · cutoff` summed over the
        /// lights below the cutoff at the point (a superset of the ones it
        /// skipped), with no slack: the lights it keeps add their full
        /// terms in the same order. (Leaving a term out can change how the
        /// later partial sums round, by an ulp of the sum; the reach's
        /// margins keep the skipped terms far enough below `color · cutoff`
        /// that this has not shown, and the documented bound has no such
        /// term.)
        #[test]
        fn shade_points_with_a_cutoff_is_within_the_stated_bound(
            scene in scene(200..=400),
            cutoff in prop_oneof![Just(1.0 / 1024.0), Just(0.1)],
        ) {
            let (specs, colors, seed) = scene;
            let cutoff = F::from_f64(cutoff);
            let (set, lights, colors) = build_set(&specs, &colors, cutoff);
            let (points, normals) = scene_points(seed);
            let expected = all_pairs(&lights, &colors, &points, &normals);
            let mut bound = vec![[0.0f64; 3]; points.len()];
            for (light, color) in lights.iter().zip(&colors) {
                for (i, &a) in batch(light, &points).iter().enumerate() {
                    if a < cutoff {
                        for c in 0..3 {
                            bound[i][c] += color[c].to_f64() * cutoff.to_f64();
                        }
                    }
                }
            }
            let mut out = vec![V::splat(-1.0); points.len()];
            set.shade_points(&points, &normals, &mut out).expect("equal lengths");
            for i in 0..points.len() {
                for c in 0..3 {
                    let gap = (out[i][c].to_f64() - expected[i][c].to_f64()).abs();
                    prop_assert!(
                        gap <= bound[i][c],
                        "point {i} {:?} normal {:?}, component {c}: shade_points {}, all pairs {}, \
                         gap {gap:e} > bound {:e} (cutoff {cutoff})",
                        points[i], normals[i], out[i][c], expected[i][c], bound[i][c]
                    );
                }
            }
        }

        /// `visit_tile` hands over, in push order, exactly the lights whose
        /// `intensity_batch` reaches the cutoff (more than 0 for 0) at a
        /// point of the tile, with their colours and their attenuations bit
        /// for bit; summed as the documentation's example does, that is
        /// `shade_points` bit for bit (cutoff 0).
        #[test]
        fn visit_tile_hands_over_exactly_the_reaching_lights(
            scene in scene(100..=250),
            cutoff in prop_oneof![Just(0.0), Just(1.0 / 1024.0)],
            tile in prop_oneof![Just(256usize), 1usize..300],
        ) {
            let (specs, colors, seed) = scene;
            let cutoff = F::from_f64(cutoff);
            let (set, lights, colors) = build_set(&specs, &colors, cutoff);
            let (points, normals) = scene_points(seed);
            let mut shaded = vec![V::splat(-1.0); points.len()];
            set.shade_points(&points, &normals, &mut shaded).expect("equal lengths");
            let mut visits = 0;
            for (start, chunk) in (0..).step_by(tile).zip(points.chunks(tile)) {
                let n = &normals[start..start + chunk.len()];
                let mut sum = vec![V::ZERO; chunk.len()];
                let mut seen: Vec<(LightId, L, V, Vec<F>)> = Vec::new();
                set.visit_tile(chunk, |r| {
                    for (i, &a) in r.attenuation.iter().enumerate() {
                        if a == 0.0 {
                            continue;
                        }
                        let l = Attenuation::light_direction(r.light, chunk[i]);
                        let n_dot_l = n[i].dot(l);
                        if n_dot_l > 0.0 {
                            sum[i] += r.color * (a * n_dot_l);
                        }
                    }
                    seen.push((r.id, *r.light, r.color, r.attenuation.to_vec()));
                });
                visits += seen.len();
                let mut expected = Vec::new();
                for (i, light) in lights.iter().enumerate() {
                    let a = batch(light, chunk);
                    if a.iter().any(|&x| reaches(x, cutoff)) {
                        expected.push((i, a));
                    }
                }
                let ids: Vec<usize> = seen.iter().map(|s| s.0.index()).collect();
                let want: Vec<usize> = expected.iter().map(|e| e.0).collect();
                prop_assert_eq!(&ids, &want, "tile at {} ({} points)", start, chunk.len());
                for ((id, light, color, att), (i, a)) in seen.iter().zip(&expected) {
                    prop_assert_eq!(light, &lights[*i]);
                    prop_assert!(same_bits(*color, colors[*i]), "light {:?}: colour {:?}", id, color);
                    prop_assert_eq!(att.len(), chunk.len());
                    for k in 0..a.len() {
                        prop_assert!(
                            att[k].to_bits() == a[k].to_bits(),
                            "light {i} at {:?}: visit_tile {} but intensity_batch {}",
                            chunk[k], att[k], a[k]
                        );
                    }
                }
                if cutoff == 0.0 {
                    for (k, s) in sum.iter().enumerate() {
                        prop_assert!(
                            same_bits(*s, shaded[start + k]),
                            "point {} {:?}: visit_tile sums to {:?}, shade_points gives {:?}",
                            start + k, chunk[k], s, shaded[start + k]
                        );
                    }
                }
            }
            prop_assert!(visits > 0);
        }

        /// Non-finite points get exactly 0 (so does a tile of nothing else)
        /// and leave every other point as the all-pairs sum has it; points
        /// at a light's location give no NaN.
        #[test]
        fn non_finite_points_get_zero_and_leave_the_others_alone(scene in scene(50..=150)) {
            let (specs, colors, seed) = scene;
            let (set, lights, colors) = build_set(&specs, &colors, 0.0);
            let (mut points, mut normals) = scene_points(seed);
            let bad = [
                V::new(F::NAN, 0.0, 0.0),
                V::new(0.0, F::INFINITY, 0.0),
                V::new(0.0, 0.0, F::NEG_INFINITY),
                V::splat(F::NAN),
            ];
            for (k, p) in points.iter_mut().enumerate().filter(|(k, _)| k % 17 == 5) {
                *p = bad[k % bad.len()];
            }
            // A whole tile of them, and the lights' own locations.
            points.extend((0..256).map(|k| bad[k % bad.len()]));
            normals.extend((0..256).map(|_| V::Z));
            for l in &lights {
                points.push(l.location());
                normals.push(-V::Z);
            }
            let expected = all_pairs(&lights, &colors, &points, &normals);
            let mut out = vec![V::splat(7.0); points.len()];
            set.shade_points(&points, &normals, &mut out).expect("equal lengths");
            for i in 0..points.len() {
                prop_assert!(out[i].is_finite(), "point {i} {:?}: {:?}", points[i], out[i]);
                if !points[i].is_finite() {
                    prop_assert!(out[i] == V::ZERO, "non-finite point {i} {:?}: {:?}", points[i], out[i]);
                }
                prop_assert!(
                    same_bits(out[i], expected[i]),
                    "point {i} {:?}: shade_points {:?}, all pairs {:?}",
                    points[i], out[i], expected[i]
                );
            }
        }
    }

    /// An empty set lists nothing, visits nothing and shades exactly 0.
    #[test]
    fn an_empty_set_gives_exactly_zero() {
        for set in [Set::new(), Set::with_cutoff(0.5).expect("valid cutoff")] {
            assert!(set.is_empty());
            assert_eq!(set.len(), 0);
            let (points, normals) = scene_points(1);
            assert_eq!(set.lights_in_box(V::splat(-1e6), V::splat(1e6)).expect("valid box").count(), 0);
            let mut out = vec![V::splat(7.0); points.len()];
            set.shade_points(&points, &normals, &mut out).expect("equal lengths");
            assert!(out.iter().all(|o| same_bits(*o, V::ZERO)), "{:?}", out.iter().find(|o| **o != V::ZERO));
            set.visit_tile(&points[..256], |r| panic!("visited {:?}", r.id));
        }
    }

    /// Infinite or NaN normals at lit points: every term that would be NaN
    /// is 0, so no output is NaN.
    #[test]
    fn non_finite_normals_give_no_nan() {
        let mut set = Set::new();
        set.push(Spot::new(V::new(0.0, 0.0, 5.0), V::ZERO, 30.0, 45.0, 0.0).expect("valid"), V::ONE).expect("valid");
        set.push(Pt::new(V::new(1.0, 2.0, 3.0)).expect("valid"), V::new(0.0, 1.0, 0.5)).expect("valid");
        set.push(Cyl::new(V::new(0.0, 0.0, 5.0), V::ZERO, 1.0, 2.0, 0.0).expect("valid"), V::X).expect("valid");
        let points: Vec<V> = (0..40).map(|i| V::new(0.05 * i as F, 0.0, 0.0)).collect();
        let odd = [
            V::new(F::INFINITY, 0.0, 0.0),
            V::new(0.0, 0.0, F::INFINITY),
            V::new(F::INFINITY, F::NEG_INFINITY, 1.0),
            V::new(F::NAN, 0.0, 1.0),
            V::splat(F::NAN),
        ];
        let normals: Vec<V> = (0..40).map(|i| odd[i % odd.len()]).collect();
        let mut out = vec![V::splat(7.0); points.len()];
        set.shade_points(&points, &normals, &mut out).expect("equal lengths");
        for i in 0..points.len() {
            assert!(!out[i].is_nan(), "point {:?} normal {:?}: {:?}", points[i], normals[i], out[i]);
        }
    }

    /// Every bad input returns its typed error and changes nothing.
    #[test]
    fn bad_inputs_return_typed_errors_and_change_nothing() {
        // Cutoffs.
        let nonfinite = |value: f64| Error::NonFinite { parameter: "cutoff", value };
        assert_eq!(Set::with_cutoff(F::NAN).unwrap_err(), nonfinite(f64::NAN));
        assert_eq!(Set::with_cutoff(F::INFINITY).unwrap_err(), nonfinite(f64::INFINITY));
        assert_eq!(Set::with_cutoff(F::NEG_INFINITY).unwrap_err(), nonfinite(f64::NEG_INFINITY));
        assert_eq!(
            Set::with_cutoff(-0.25).unwrap_err(),
            Error::Negative { parameter: "cutoff", value: -0.25 }
        );
        for value in [1.0, 1.5, 1024.0] {
            assert_eq!(
                Set::with_cutoff(F::from_f64(value)).unwrap_err(),
                Error::OutOfRange { parameter: "cutoff", value, range: "[0, 1)" }
            );
        }
        let below_one = F::from_f64(1.0) - F::EPSILON / 2.0;
        for ok in [0.0, 1.0 / 1024.0, 0.5, below_one] {
            assert_eq!(Set::with_cutoff(ok).expect("valid cutoff").cutoff(), ok);
        }
        assert_eq!(Set::new().cutoff(), 0.0);

        // Colours.
        let mut set = Set::with_cutoff(1.0 / 1024.0).expect("valid cutoff");
        let spot: L = Spot::new(V::new(0.0, 0.0, 5.0), V::ZERO, 20.0, 30.0, 0.0).expect("valid").into();
        let first = set.push(spot, V::new(1.0, 0.5, 0.25)).expect("valid colour");
        let (points, normals) = scene_points(2);
        let shade = |set: &Set| {
            let mut out = vec![V::ZERO; points.len()];
            set.shade_points(&points, &normals, &mut out).expect("equal lengths");
            out
        };
        let before = shade(&set);
        let query = (V::splat(-1.0), V::splat(1.0));
        let listed_before: Vec<LightId> = set.lights_in_box(query.0, query.1).expect("valid box").collect();
        assert_eq!(listed_before, [first]);
        let names = ["color.r", "color.g", "color.b"];
        for (c, name) in names.into_iter().enumerate() {
            for (bad, nonfinite) in [(F::NAN, true), (F::INFINITY, true), (F::NEG_INFINITY, true), (-0.5, false)] {
                let mut color = V::ONE;
                color[c] = bad;
                let light: L = Pt::new(V::ZERO).expect("valid").into();
                let err = set.push(light, color).unwrap_err();
                let value = bad.to_f64();
                let want = if nonfinite {
                    Error::NonFinite { parameter: name, value }
                } else {
                    Error::Negative { parameter: name, value }
                };
                assert_eq!(err, want);
                assert_eq!(set.len(), 1);
            }
        }
        assert_eq!(set.get(first), Some(&spot));
        assert_eq!(set.color(first).map(|c| c.to_array()), Some([1.0, 0.5, 0.25]));
        let after: Vec<LightId> = set.lights_in_box(query.0, query.1).expect("valid box").collect();
        assert_eq!(after, listed_before);
        assert!(before.iter().zip(shade(&set)).all(|(a, b)| same_bits(*a, b)));
        // An id the set does not have.
        let mut bigger = Set::new();
        bigger.push(spot, V::ONE).expect("valid");
        let foreign = bigger.push(spot, V::ONE).expect("valid");
        assert_eq!(set.get(foreign), None);
        assert_eq!(set.color(foreign), None);

        // Boxes.
        let corner = ["min.x", "min.y", "min.z", "max.x", "max.y", "max.z"];
        for (k, name) in corner.into_iter().enumerate() {
            for bad in [F::NAN, F::INFINITY, F::NEG_INFINITY] {
                let (mut min, mut max) = query;
                if k < 3 {
                    min[k] = bad;
                } else {
                    max[k - 3] = bad;
                }
                let err = set.lights_in_box(min, max).err().expect("an error");
                assert_eq!(err, Error::NonFinite { parameter: name, value: bad.to_f64() });
            }
        }
        for (k, axis) in ["x", "y", "z"].into_iter().enumerate() {
            let (mut min, mut max) = query;
            min[k] = 2.0;
            max[k] = 1.5;
            let err = set.lights_in_box(min, max).err().expect("an error");
            assert_eq!(err, Error::InvertedBox { axis, min: 2.0, max: 1.5 });
        }
        // A point box is fine.
        assert_eq!(set.lights_in_box(V::ZERO, V::ZERO).expect("valid box").count(), 1);

        // Lengths: `out` untouched.
        let p = vec![V::ZERO; 5];
        let sentinel = V::splat(-3.0);
        let cases: [(usize, usize, &str, usize); 4] =
            [(4, 5, "normals", 4), (6, 5, "normals", 6), (5, 4, "out", 4), (5, 9, "out", 9)];
        for (normals_len, out_len, parameter, found) in cases {
            let n = vec![V::Z; normals_len];
            let want = Error::LengthMismatch { parameter, expected: 5, found };
            let mut out = vec![sentinel; out_len];
            assert_eq!(set.shade_points(&p, &n, &mut out).unwrap_err(), want);
            assert!(out.iter().all(|o| same_bits(*o, sentinel)));
            #[cfg(feature = "rayon")]
            {
                assert_eq!(set.par_shade_points(&p, &n, &mut out).unwrap_err(), want);
                assert!(out.iter().all(|o| same_bits(*o, sentinel)));
            }
        }
        #[cfg(feature = "rayon")]
        {
            let xs = vec![0.0; 5];
            let mut out = vec![F::from_f64(-3.0); 5];
            let short = vec![0.0; 4];
            let e = |parameter, found| Error::LengthMismatch { parameter, expected: 5, found };
            assert_eq!(spot.par_intensity_batch(&xs, &short, &xs, &mut out).unwrap_err(), e("ys", 4));
            assert_eq!(spot.par_intensity_batch(&xs, &xs, &short, &mut out).unwrap_err(), e("zs", 4));
            let mut short_out = vec![F::from_f64(-3.0); 4];
            assert_eq!(spot.par_intensity_batch(&xs, &xs, &xs, &mut short_out).unwrap_err(), e("out", 4));
            assert!(out.iter().chain(&short_out).all(|&o| o == -3.0));
        }
    }

    /// `par_intensity_batch` on every light type, and on the enum, is
    /// `intensity_batch` bit for bit, over several of its blocks.
    #[cfg(feature = "rayon")]
    #[test]
    fn par_intensity_batch_is_intensity_batch_bit_for_bit() {
        let mut rng = Rng::new(3);
        let n = 40_003;
        let xs: Vec<F> = (0..n).map(|_| F::from_f64(rng.uniform(-20.0, 20.0))).collect();
        let ys: Vec<F> = (0..n).map(|_| F::from_f64(rng.uniform(-20.0, 20.0))).collect();
        let zs: Vec<F> = (0..n).map(|_| F::from_f64(rng.uniform(-20.0, 20.0))).collect();
        let spot = Spot::builder(V::new(0.0, 1.0, 2.0), V::new(0.5, 0.0, -3.0))
            .radius(10.0)
            .falloff(40.0)
            .tightness(7.3)
            .fade(5.0, 2.0)
            .build()
            .expect("valid");
        let cylinder = Cyl::builder(V::new(-1.0, 0.0, 10.0), V::new(0.0, 0.5, 0.0))
            .radius(3.0)
            .falloff(6.0)
            .tightness(2.0)
            .accuracy(Accuracy::Fast)
            .fade(0.0, 1.5)
            .build()
            .expect("valid");
        let point = Pt::builder(V::new(3.0, -2.0, 1.0)).fade(4.0, 1.0).build().expect("valid");
        let check = |name: &str, serial: &dyn Fn(&mut [F]), par: &dyn Fn(&mut [F])| {
            let (mut a, mut b) = (vec![F::NAN; n], vec![F::NAN; n]);
            serial(&mut a);
            par(&mut b);
            let lit = a.iter().filter(|&&x| x > 0.0).count();
            assert!(lit > n / 100, "{name}: only {lit} points lit");
            for i in 0..n {
                assert_eq!(a[i].to_bits(), b[i].to_bits(), "{name} at point {i}: {} vs {}", a[i], b[i]);
            }
        };
        check(
            "spot",
            &|o: &mut [F]| spot.intensity_batch(&xs, &ys, &zs, o).expect("lengths"),
            &|o: &mut [F]| spot.par_intensity_batch(&xs, &ys, &zs, o).expect("lengths"),
        );
        check(
            "cylinder",
            &|o: &mut [F]| cylinder.intensity_batch(&xs, &ys, &zs, o).expect("lengths"),
            &|o: &mut [F]| cylinder.par_intensity_batch(&xs, &ys, &zs, o).expect("lengths"),
        );
        check(
            "point",
            &|o: &mut [F]| point.intensity_batch(&xs, &ys, &zs, o).expect("lengths"),
            &|o: &mut [F]| point.par_intensity_batch(&xs, &ys, &zs, o).expect("lengths"),
        );
        for light in [L::from(spot), L::from(cylinder), L::from(point)] {
            check(
                "enum",
                &|o: &mut [F]| Attenuation::intensity_batch(&light, &xs, &ys, &zs, o).expect("lengths"),
                &|o: &mut [F]| light.par_intensity_batch(&xs, &ys, &zs, o).expect("lengths"),
            );
        }
    }

    /// `par_shade_points` is `shade_points` bit for bit over many of its
    /// tasks (16 tiles each), with a ragged end.
    #[cfg(feature = "rayon")]
    #[test]
    fn par_shade_points_is_shade_points_bit_for_bit() {
        let mut runner = TestRunner::deterministic();
        let specs = draw(prop::collection::vec(spec(Placement::Scene), 150), &mut runner);
        let colors = draw(prop::collection::vec(color(), 150), &mut runner);
        for cutoff in [0.0, 1.0 / 1024.0] {
            let (set, _, _) = build_set(&specs, &colors, cutoff);
            let (mut points, mut normals) = (Vec::new(), Vec::new());
            for seed in 0..4 {
                let (p, n) = scene_points(seed);
                points.extend(p);
                normals.extend(n);
            }
            points.truncate(points.len() - 77);
            normals.truncate(points.len());
            let mut serial = vec![V::splat(-1.0); points.len()];
            let mut par = vec![V::splat(-2.0); points.len()];
            set.shade_points(&points, &normals, &mut serial).expect("lengths");
            set.par_shade_points(&points, &normals, &mut par).expect("lengths");
            for i in 0..points.len() {
                assert!(same_bits(serial[i], par[i]), "point {i}: {:?} vs {:?}", serial[i], par[i]);
            }
        }
    }
}

// ---------------------------------------------------------------------------
// f32 only.

proptest! {
    #![proptest_config(config(6))]

    /// `shade_points` against the scalar `intensity` of each light
    /// (precise tier): per component, within
    /// `Σ color · 2^-20 · max(1, fade factor) · max(0, N·L)` (the tier's
    /// scalar/batch agreement, whose absolute part scales with the fade),
    /// plus the rounding of `shade_points`' own `f32` arithmetic: each of
    /// its `n` nonzero terms is two products (a relative error of
    /// `2^-24` each) and is added to a running sum (`2^-24` of the sum
    /// each time), so it is within `(n + 2) · 2^-24` of its exact sum,
    /// relatively. The reference is summed in `f64`.
    #[test]
    fn shade_points_agrees_with_scalar_intensity_within_the_precise_tier(scene in scene(100..=250)) {
        use f32_sets::*;
        let (specs, colors, seed) = scene;
        let specs: Vec<Spec> = specs.into_iter().map(|s| Spec { fast: false, ..s }).collect();
        let (set, lights, colors) = build_set(&specs, &colors, 0.0);
        let (points, normals) = scene_points(seed);
        let mut out = vec![Vec3::splat(-1.0); points.len()];
        set.shade_points(&points, &normals, &mut out).expect("equal lengths");
        let batched: Vec<Vec<f32>> = lights.iter().map(|l| batch(l, &points)).collect();
        let u = 2f64.powi(-24);
        for i in 0..points.len() {
            let (p, n) = (points[i], normals[i]);
            let mut reference = [0.0f64; 3];
            let mut allowed = [0.0f64; 3];
            let mut terms = [0usize; 3];
            for (k, (light, color)) in lights.iter().zip(&colors).enumerate() {
                let n_dot_l = f64::from(n.dot(Attenuation::light_direction(light, p)).max(0.0));
                let a = f64::from(Attenuation::intensity(light, p));
                let agreement = 2f64.powi(-20) * specs[k].fade_factor(wide(p)).max(1.0);
                for c in 0..3 {
                    let color = f64::from(color[c]);
                    reference[c] += color * a * n_dot_l;
                    allowed[c] += color * agreement * n_dot_l;
                    if batched[k][i] > 0.0 && n_dot_l > 0.0 && color > 0.0 {
                        terms[c] += 1;
                    }
                }
            }
            for c in 0..3 {
                let rounding = (terms[c] + 2) as f64 * u * (reference[c] + allowed[c]);
                let gap = (f64::from(out[i][c]) - reference[c]).abs();
                prop_assert!(
                    gap <= allowed[c] + rounding,
                    "point {i} {p:?} normal {n:?}, component {c}: shade_points {}, scalar sum {}, \
                     gap {gap:e} > {:e} + {:e}",
                    out[i][c], reference[c], allowed[c], rounding
                );
            }
        }
    }
}

/// Ids: push order, and they name the light and colour pushed.
#[test]
fn ids_are_push_order_and_name_what_was_pushed() {
    let mut runner = TestRunner::deterministic();
    let specs = draw(
        prop::collection::vec(spec(Placement::Anywhere), 50),
        &mut runner,
    );
    let colors = draw(prop::collection::vec(color(), 50), &mut runner);
    let mut set = LightSet::new();
    for (i, (s, c)) in specs.iter().zip(&colors).enumerate() {
        let light = f32_sets::light(s);
        let color = f32_sets::v(*c);
        let id = set.push(light, color).expect("valid colour");
        assert_eq!(id.index(), i);
        assert_eq!(set.len(), i + 1);
        assert!(!set.is_empty());
        assert_eq!(set.get(id), Some(&light));
        assert_eq!(set.color(id), Some(color));
    }
    let ids: Vec<LightId> = set
        .lights_in_box(Vec3::splat(-1e5), Vec3::splat(1e5))
        .expect("valid box")
        .collect();
    // Every light reaches somewhere in a box that holds every location.
    assert_eq!(
        ids.iter().map(|id| id.index()).collect::<Vec<_>>(),
        (0..50).collect::<Vec<_>>()
    );
}

/// 100 000 lights on a grid, pushed shuffled and reversed: `lights_in_box`
/// still never leaves out a light that reaches the box, checked against
/// every light at the points sampled in a few boxes.
#[test]
fn a_hundred_thousand_lights_pushed_in_any_order_are_culled_correctly() {
    use f32_sets::*;
    const N: usize = 100_000;
    let cutoff = 1.0 / 1024.0;
    let mut rng = Rng::new(0x5eed);
    // A 400 × 250 grid, 2 apart, 10 up, pointing down; every kind, with a
    // fade (a finite reach at the cutoff) but for one light in ten.
    let specs: Vec<Spec> = (0..N)
        .map(|k| {
            let (i, j) = (k % 400, k / 400);
            let location = [2.0 * i as f64 - 400.0, 2.0 * j as f64 - 250.0, 10.0];
            let tilt = [rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), -1.0];
            let shape = match k % 3 {
                0 => Shape::Spot {
                    radius: round32(rng.log_uniform(1.0, 40.0)),
                    falloff: round32(rng.log_uniform(1.0, 60.0)),
                },
                1 => Shape::Cylinder {
                    radius: round32(rng.uniform(0.0, 1.5)),
                    falloff: round32(rng.uniform(0.5, 2.0)),
                },
                _ => Shape::Point,
            };
            let fade = if k % 10 == 0 {
                Fade::None
            } else {
                Fade::Classic {
                    distance: round32(rng.uniform(0.5, 3.0)),
                    power: 2.0,
                }
            };
            Spec {
                shape,
                location,
                target: add(location, tilt).map(round32),
                tightness: if k % 7 == 0 { 7.3 } else { 0.0 },
                fade,
                fast: k % 5 == 0,
            }
        })
        .collect();
    let lights: Vec<Light> = specs.iter().map(light).collect();
    let mut shuffled: Vec<usize> = (0..N).collect();
    for k in (1..N).rev() {
        shuffled.swap(k, rng.below(k + 1));
    }
    let reversed: Vec<usize> = (0..N).rev().collect();
    let sets: Vec<(LightSet, &[usize])> = [&shuffled, &reversed]
        .into_iter()
        .map(|order| {
            let mut set = LightSet::with_cutoff(cutoff).expect("valid cutoff");
            for &k in order {
                set.push(lights[k], Vec3::ONE).expect("valid colour");
            }
            assert_eq!(set.len(), N);
            (set, order.as_slice())
        })
        .collect();
    let boxes = [
        (Vec3::new(-3.0, -3.0, 0.0), Vec3::new(3.0, 3.0, 0.5)),
        (Vec3::new(100.0, 50.0, -1.0), Vec3::new(101.0, 51.0, 12.0)),
        (
            Vec3::new(-410.0, -260.0, 0.0),
            Vec3::new(-390.0, -240.0, 2.0),
        ),
        (Vec3::new(-50.0, 20.0, 9.0), Vec3::new(-48.0, 22.0, 11.0)),
        (Vec3::splat(-1e4), Vec3::new(1e4, 1e4, -20.0)),
    ];
    let mut reached_total = 0;
    for (b, &(min, max)) in boxes.iter().enumerate() {
        // Brute force: every light, at the same sampled points.
        let mut hints = Vec::new();
        for (x, y) in [
            (min.x, min.y),
            (max.x, max.y),
            (0.5 * (min.x + max.x), 0.5 * (min.y + max.y)),
        ] {
            hints.push(Vec3::new(x, y, 0.0));
        }
        let samples = box_samples(min, max, &mut rng, 40, &hints);
        let reached: Vec<usize> = (0..N)
            .filter(|&k| {
                let mut h = samples.clone();
                h.extend(
                    axis_hints(&specs[k], min, max)
                        .iter()
                        .map(|p| p.clamp(min, max)),
                );
                batch(&lights[k], &h).iter().any(|&a| reaches(a, cutoff))
            })
            .collect();
        reached_total += reached.len();
        for (set, order) in &sets {
            let listed: Vec<LightId> = set.lights_in_box(min, max).expect("valid box").collect();
            assert!(listed.windows(2).all(|w| w[0] < w[1]));
            let mut listed_lights: Vec<usize> = listed.iter().map(|id| order[id.index()]).collect();
            listed_lights.sort_unstable();
            for k in &reached {
                assert!(
                    listed_lights.binary_search(k).is_ok(),
                    "box {b}: light {k} ({:?}) reaches it but is not listed",
                    specs[*k]
                );
            }
            // Listed lights are the right lights: the set holds what was
            // pushed under each id.
            for id in listed.iter().take(50) {
                assert_eq!(set.get(*id), Some(&lights[order[id.index()]]));
            }
            // Culling culls: a small box lists far from every light (the
            // lights without fade, 10%, may all reach it).
            if b != 4 {
                assert!(listed.len() < N / 4, "box {b}: {} listed", listed.len());
            }
        }
    }
    assert!(
        reached_total > 0,
        "no light reached any box: the check has no teeth"
    );
}

/// How tight the culling is: the share of the lights `lights_in_box` lists
/// that reach none of ~500 points sampled in the box (false positives, an
/// over-estimate: a sliver the sampling misses counts as dark). Asserts the
/// guarantee on the same boxes (every light left out is below the cutoff
/// at ~100 sampled points). Run with `--nocapture` to see the figures.
#[test]
fn culling_tightness_report() {
    use f32_sets::*;
    let mut runner = TestRunner::deterministic();
    let specs = draw(
        prop::collection::vec(spec(Placement::Scene), 500),
        &mut runner,
    );
    let mut rng = Rng::new(0x7157);
    let boxes: Vec<(Vec3, Vec3)> = (0..500)
        .map(|k| {
            let c = [
                rng.uniform(-70.0, 70.0),
                rng.uniform(-70.0, 70.0),
                rng.uniform(-1.0, 22.0),
            ];
            let h = if k % 10 == 0 {
                [0.0; 3]
            } else {
                let s = rng.log_uniform(0.01, 20.0);
                [0; 3].map(|_| s * rng.uniform(0.25, 1.0))
            };
            (v(sub(c, h)), v(add(c, h)))
        })
        .collect();
    let mut all_violations = Vec::new();
    for cutoff in [0.0f32, 1.0 / 1024.0] {
        let (set, lights, _) = build_set(&specs, &vec![[1.0; 3]; specs.len()], cutoff);
        let kinds = ["spot", "cylinder", "point"];
        let kind = |s: &Spec| match s.shape {
            Shape::Spot { .. } => 0,
            Shape::Cylinder { .. } => 1,
            Shape::Point => 2,
        };
        let mut listed_by = [0usize; 3];
        let mut false_by = [0usize; 3];
        let mut violations = Vec::new();
        for &(min, max) in &boxes {
            let under = SetUnderTest {
                set: &set,
                specs: &specs,
                lights: &lights,
                cutoff,
            };
            let (listed, missed) = box_violations(&under, (min, max), &[], 60, &mut rng);
            violations.extend(missed);
            for id in listed {
                let s = &specs[id.index()];
                let samples = box_samples(min, max, &mut rng, 460, &axis_hints(s, min, max));
                let dark = batch(&lights[id.index()], &samples)
                    .iter()
                    .all(|&a| !reaches(a, cutoff));
                listed_by[kind(s)] += 1;
                false_by[kind(s)] += usize::from(dark);
            }
        }
        let pct = |m: usize, n: usize| 100.0 * m as f64 / n.max(1) as f64;
        let (listed, fp): (usize, usize) = (listed_by.iter().sum(), false_by.iter().sum());
        println!(
            "TIGHTNESS cutoff={cutoff}: listed {listed}, false positives {fp} ({:.1}%)",
            pct(fp, listed)
        );
        for k in 0..3 {
            println!(
                "TIGHTNESS cutoff={cutoff} {}: listed {}, false positives {} ({:.1}%)",
                kinds[k],
                listed_by[k],
                false_by[k],
                pct(false_by[k], listed_by[k])
            );
        }
        println!(
            "TIGHTNESS cutoff={cutoff}: lights left out that reach a sampled point: {}",
            violations.len()
        );
        assert!(listed > 0);
        all_violations.extend(violations);
    }
    assert!(
        all_violations.is_empty(),
        "{} lights left out of boxes they reach, the first: {}",
        all_violations.len(),
        all_violations[0]
    );
}

/// `sample_light` picks each light with probability power × Rec. 709
/// luminance over the total, for stratified `u`: each light's share of
/// the `u` grid is its probability to within the grid's resolution (the
/// alias table splits `[0, 1]` into one interval per light's slot), the
/// returned probability is `light_pdf`, and a black light is never drawn.
#[test]
fn sample_light_is_proportional_to_power_times_luminance() {
    use spotlight::{CylinderLight, PointLight, SpotLight};
    let mut set = LightSet::new();
    let lights: Vec<(Light, Vec3)> = vec![
        (
            SpotLight::new(Vec3::ZERO, Vec3::Z, 30.0, 45.0, 0.0)
                .unwrap()
                .into(),
            Vec3::ONE,
        ),
        (
            SpotLight::new(Vec3::X, Vec3::ZERO, 1.0, 2.0, 7.3)
                .unwrap()
                .into(),
            Vec3::new(1.0, 0.0, 0.0),
        ),
        (
            PointLight::new(Vec3::Y).unwrap().into(),
            Vec3::new(0.0, 0.0, 2.0),
        ),
        (
            CylinderLight::new(Vec3::ZERO, Vec3::X, 0.75, 1.0, 1.0)
                .unwrap()
                .into(),
            Vec3::splat(0.3),
        ),
        (PointLight::new(Vec3::Z).unwrap().into(), Vec3::ZERO),
        (
            SpotLight::new(Vec3::ZERO, Vec3::Y, 60.0, 90.0, 100.0)
                .unwrap()
                .into(),
            Vec3::new(0.0, 5.0, 0.0),
        ),
    ];
    for (light, color) in &lights {
        set.push(*light, *color).unwrap();
    }
    // The weights from the lights' powers and the Rec. 709 luminance.
    let weight = |(light, c): &(Light, Vec3)| {
        f64::from(light.power())
            * (0.2126 * f64::from(c.x) + 0.7152 * f64::from(c.y) + 0.0722 * f64::from(c.z))
    };
    let total: f64 = lights.iter().map(weight).sum();
    let n = 1 << 20;
    let mut counts = vec![0usize; lights.len()];
    for i in 0..n {
        let u = (i as f64 + 0.5) / n as f64;
        let (id, p) = set.sample_light(u as f32);
        assert_eq!(p, set.light_pdf(id));
        counts[id.index()] += 1;
    }
    let ids: Vec<LightId> = set.iter().map(|(id, _)| id).collect();
    for (i, case) in lights.iter().enumerate() {
        let want = weight(case) / total;
        let got = counts[i] as f64 / n as f64;
        // f32 u and f32 probabilities: a few parts in 10^6.
        assert!(
            (got - want).abs() <= 1e-5 + 4.0 * lights.len() as f64 / n as f64,
            "light {i}: drawn {got}, want {want}"
        );
        assert!((f64::from(set.light_pdf(ids[i])) - want).abs() <= 1e-6 * want.max(1e-30) + 1e-12);
    }
    assert_eq!(counts[4], 0, "the black light was drawn");
    let empty = LightSet::new();
    assert_eq!(empty.sample_light(0.5).1, 0.0);
}

/// Issue 19: with one light's power × luminance 2^150 or more times the
/// other's, the other's probability rounds to 0 in `f32`; `sample_light`
/// must then never return it (it returned light 0 with probability 0 at
/// `u = 0`, and a renderer dividing by that got +inf). A light whose
/// probability is representable, however small, keeps it and is drawn.
#[test]
fn sample_light_never_returns_a_probability_of_zero_while_another_light_has_more() {
    use spotlight::{PointLight, SpotLight};
    // Two point lights (power 4π each) of grey colours 2^dim and
    // 2^bright: the dim one's probability is 1 / (1 + 2^(bright − dim)).
    let pair = |dim: i32, bright: i32| {
        let mut set = LightSet::new();
        let [d, b] = [dim, bright].map(|e| {
            let light = PointLight::new(Vec3::splat(e as f32)).unwrap();
            set.push(light, Vec3::splat(2f32.powi(e))).unwrap()
        });
        (set, d, b)
    };
    // 2^-127: far from f32's smallest subnormal (2^-149), so it is kept.
    let (set, dim, bright) = pair(0, 127);
    let p_dim = set.light_pdf(dim);
    assert_eq!(f64::from(p_dim), 1.0 / (1.0 + 2f64.powi(127)) as f32 as f64);
    assert!(p_dim > 0.0);
    assert_eq!(set.sample_light(0.0), (dim, p_dim));
    assert_eq!(set.sample_light(0.5), (bright, set.light_pdf(bright)));
    // Past the f32 colour range: the same ratio from a small power (a
    // 1e-6° cone, power 2π·vF/2 = 4.78e-16 sr) and a colour of 1e30.
    let mut set = LightSet::new();
    let narrow = SpotLight::new(Vec3::ZERO, Vec3::Z, 0.0, 1e-6, 0.0).unwrap();
    let dim_spot = set.push(narrow, Vec3::splat(1e-30)).unwrap();
    let point = set
        .push(PointLight::new(Vec3::X).unwrap(), Vec3::splat(1e30))
        .unwrap();
    // The dim light's exact share, about 3.8e-77: below 2^-150.
    let v_f = 2.0 * (0.5 * 1e-6f64.to_radians()).sin().powi(2);
    let share = (TAU * v_f / 2.0 * 1e-30) / (4.0 * PI * 1e30);
    assert!(share < 2f64.powi(-150), "{share:e}");
    for (set, dim, bright) in [(set, dim_spot, point), pair(-60, 100)] {
        assert_eq!(set.light_pdf(dim), 0.0);
        assert_eq!(set.light_pdf(bright), 1.0);
        for i in 0..=1000 {
            let u = i as f32 / 1000.0;
            assert_eq!(set.sample_light(u), (bright, 1.0), "u = {u}");
        }
    }
}

/// Issue 19: the weights are power × luminance, which overflows `f64` for
/// colours near `f64::MAX` (and underflows for tiny ones): the shares are
/// computed from the ratios, so two point lights of colours `MAX` and
/// `MAX/2` get 2/3 and 1/3, and colours `2^-1074` and `2^-1073` 1/3 and
/// 2/3.
#[test]
fn light_shares_survive_weights_beyond_f64() {
    use spotlight::glam::DVec3;
    use spotlight::DPointLight;
    for (a, b) in [
        (f64::MAX, f64::MAX / 2.0),
        (2f64.powi(-1073), 2f64.powi(-1074)),
    ] {
        let mut set = DLightSet::new();
        let first = set
            .push(DPointLight::new(DVec3::ZERO).unwrap(), DVec3::splat(a))
            .unwrap();
        let second = set
            .push(DPointLight::new(DVec3::X).unwrap(), DVec3::splat(b))
            .unwrap();
        for (id, want) in [(first, 2.0 / 3.0), (second, 1.0 / 3.0)] {
            let p = set.light_pdf(id);
            assert!(
                (p - want).abs() <= 1e-15,
                "colours {a:e}, {b:e}: {p} vs {want}"
            );
        }
        let (id, p) = set.sample_light(0.5);
        assert!(p > 0.0 && p == set.light_pdf(id));
    }
}

/// The many-light sampler takes a shading normal of any length (found by
/// the `scene` fuzz target, `fuzz/crashes/scene/`): `|n|²` overflowed
/// from components of about `1e154` on, giving a zero unit normal under
/// which every light looked dark, and underflowed below about `1e-162`,
/// taking the point for one in a volume; either way a lamp above the
/// surface and one below it were picked alike.
#[test]
fn sample_light_at_takes_normals_of_any_length() {
    use spotlight::glam::DVec3;
    use spotlight::DSpotLight;
    let mut set = DLightSet::new();
    for z in [10.0, -10.0] {
        let lamp = DSpotLight::new(DVec3::new(0.0, 0.0, z), DVec3::ZERO, 20.0, 30.0, 0.0).unwrap();
        set.push(lamp, DVec3::ONE).unwrap();
    }
    let ids: Vec<LightId> = set.iter().map(|(id, _)| id).collect();
    for length in [1e-300, 1e-200, 1e-160, 1.0, 1e160, 1e200, 1e300] {
        let up = DVec3::Z * length;
        let above = set.light_pmf_at(DVec3::ZERO, up, ids[0]);
        let below = set.light_pmf_at(DVec3::ZERO, up, ids[1]);
        assert!(
            above > 0.99 && below < 0.01,
            "normal {up:?}: above {above}, below {below}"
        );
        let (id, p) = set
            .sample_light_at(DVec3::ZERO, up, 0.5)
            .expect("lamps reach the point");
        assert_eq!((id, p), (ids[0], above), "normal {up:?}");
    }
}

/// Fuzz finding 8: the culling's squares overflowed `f64` for a light or
/// point beyond about `1.3e154` from the other, and `shade_points` dropped
/// lights that light the point. The expected values are geometry: a spot
/// lights its own axis with 1, a point light without fade lights
/// everything with 1, and the normals face the lights (`N·L = 1`).
#[test]
fn shade_points_keeps_lights_beyond_the_square_root_of_f64_max() {
    use spotlight::glam::DVec3;
    use spotlight::{DPointLight, DSpotLight};
    enum Far {
        Spot(DVec3, DVec3),
        Point(DVec3),
    }
    let far = 2.7e154;
    let cases = [
        (
            Far::Spot(DVec3::new(-far, 0.0, 0.0), DVec3::ZERO),
            DVec3::ZERO,
        ),
        (
            Far::Spot(DVec3::ZERO, DVec3::new(-1.0, 0.0, 0.0)),
            DVec3::new(-far, 0.0, 0.0),
        ),
        (Far::Point(DVec3::new(far, 0.0, 0.0)), DVec3::ZERO),
        (
            Far::Point(DVec3::new(1e300, 0.0, 0.0)),
            DVec3::new(-1e300, 0.0, 0.0),
        ),
    ];
    for (light, point) in cases {
        let mut set = DLightSet::new();
        let location = match light {
            Far::Spot(at, to) => {
                set.push(
                    DSpotLight::new(at, to, 10.0, 20.0, 0.0).unwrap(),
                    DVec3::ONE,
                )
                .unwrap();
                at
            }
            Far::Point(at) => {
                set.push(DPointLight::new(at).unwrap(), DVec3::ONE).unwrap();
                at
            }
        };
        // Scaled first: glam's `normalize` squares the components.
        let normal = ((location - point) * 1e-300).normalize();
        let mut out = [DVec3::ZERO];
        set.shade_points(&[point], &[normal], &mut out).unwrap();
        assert!(
            (out[0] - DVec3::ONE).abs().max_element() < 1e-12,
            "light at {location:?}, point {point:?}: {:?}",
            out[0]
        );
    }
}
