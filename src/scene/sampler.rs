//! Many-light sampling at a shading point: one light picked with a
//! probability that follows what it can give the point, for a path
//! tracer's next-event estimation.
//!
//! The tree is the culling hierarchy's (`bvh.rs`), walked from the root:
//! at each inner node the sampler weighs its two children by their
//! *importance* at the point, an upper bound on what the lights below can
//! give it, and at a leaf (up to four lights) it weighs each light by its
//! exact contribution there. The probability of a light is the product of
//! the choices on its path, so `light_pmf_at` retraces that path.
//!
//! # The importance of a node
//!
//! For a light of luminance `Y`, attenuation `A = P(u) · F(D)` (a profile
//! in `[0, 1]` and a fade) and direction `L`, the contribution at a point
//! with unit normal `n` is `Y · A · max(0, n·L)`. Over a node's lights it
//! is at most `ΣY · F̂(d) · ĉ`, zero where the node's reach (its cone of
//! cones and range, the culling's bound) cannot hold the point:
//!
//! - `d` is the distance from the point to the box of the node's light
//!   locations, and `F̂` bounds every fade below for distances of at
//!   least `d`: 1 without fade, `2 / (1 + (d / D0max)^k)` for the classic
//!   fades (2 within `D0max`; `k` the largest integer not above any fade
//!   power), `d^(−k)` for the inverse powers (`k` an integer below every
//!   power for `d >= 1`, above every one under 1, and at most `2^64`, the
//!   lights' own cap). A cylinder's fade runs along its axis, so its bound
//!   is the fade's largest value.
//! - `ĉ` bounds `n·L` over the directions to that ball, `cos(max(0,
//!   θ_n − θ_b))` with `θ_b` the ball's half angle from the point (1 in a
//!   volume, normal zero); for cylinder lights, over the directions within
//!   the node's cone of their axes.
//!
//! # Positive where a light gives light
//!
//! Every weight is at least `ΣY · 2^-60`, so a walk never ends in a node
//! whose lights all weigh 0 while another light could give light: every
//! light of non-zero colour has a positive probability at every point
//! the root's reach holds, and the bounds put almost all of it where
//! lights can reach. All of this is in `f64`, whatever the set's type,
//! on luminances scaled to the brightest colour (never 0 for a colour
//! that is not black), with floors that never underflow to 0 and
//! distances scaled where their squares would overflow; a probability
//! that is positive in `f64` stays positive when rounded to `f32` (the
//! smallest normal `f32` at least).

use std::vec::Vec;

use super::bvh::{Bound, FlatNode};
use super::light::SceneLight;
use super::reach::{Reach, Shape};
use crate::models::fade::{FadeKind, FadeModel};
use crate::models::vector::dot;
use crate::real::Real;

/// The weight every node and light keeps, relative to its luminance.
const FLOOR: f64 = 8.673617379884035e-19; // 2^-60

/// `2^-600`: lengths whose squares overflow `f64` are scaled by it.
const SHRINK: f64 = 2.409919865102884e-181;

/// The inverse-power fade's cap in the kernels.
const INVERSE_POWER_CAP: f64 = 18446744073709551616.0; // 2^64

/// Rec. 709 luminance, as `sample_light` weighs colours.
pub(crate) fn luminance(c: [f64; 3]) -> f64 {
    0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
}

/// A light's fade, as the sampler bounds it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum FadeBound {
    None,
    /// `2 / (1 + (D / d0)^n)`.
    Classic {
        d0: f64,
        n: f64,
    },
    /// `D^(−n)`, capped.
    Inverse {
        n: f64,
    },
}

impl FadeBound {
    pub(crate) fn of(m: &FadeModel<f64>) -> Self {
        match m.kind {
            FadeKind::None => FadeBound::None,
            FadeKind::Classic => FadeBound::Classic {
                d0: libm::ldexp(m.d0_significand, -(m.exponent_offset as i32)),
                n: m.power,
            },
            FadeKind::InversePower => FadeBound::Inverse { n: -m.power },
        }
    }

    /// The fade's largest value.
    fn max(self) -> f64 {
        match self {
            FadeBound::None => 1.0,
            FadeBound::Classic { .. } => 2.0,
            FadeBound::Inverse { .. } => INVERSE_POWER_CAP,
        }
    }
}

/// An upper bound on a node's fades at distances of at least `d`.
#[derive(Clone, Copy, Debug)]
struct Envelope {
    /// The largest value of the fades that the distance does not bound
    /// (no fade: 1; a cylinder's: its largest); 0 if none.
    flat: f64,
    /// The classic fades' largest `D0` (negative if none).
    d0: f64,
    /// An integer not above any classic fade's power (at most 64).
    classic: u8,
    /// The inverse powers' integer exponents: not above any (for `d >=
    /// 1`, at most 64) and not below any (under 1, at most 1100); `None`
    /// if none.
    inverse: Option<(u8, u16)>,
}

impl Envelope {
    fn of(fade: FadeBound, parallel: bool) -> Self {
        let mut e = Envelope {
            flat: 0.0,
            d0: -1.0,
            classic: 0,
            inverse: None,
        };
        match fade {
            _ if parallel => e.flat = fade.max(),
            FadeBound::None => e.flat = 1.0,
            // Integer exponents keep the bound to a few multiplications;
            // capped at 64, past which 2^-64 relative is 0 anyway.
            FadeBound::Classic { d0, n } => (e.d0, e.classic) = (d0, n.floor().min(64.0) as u8),
            FadeBound::Inverse { n } => {
                e.inverse = Some((n.floor().min(64.0) as u8, n.ceil().min(1100.0) as u16));
            }
        }
        e
    }

    fn merge(a: Envelope, b: Envelope) -> Envelope {
        let (d0, classic) = if a.d0 < 0.0 {
            (b.d0, b.classic)
        } else if b.d0 < 0.0 {
            (a.d0, a.classic)
        } else {
            (a.d0.max(b.d0), a.classic.min(b.classic))
        };
        let inverse = match (a.inverse, b.inverse) {
            (Some(x), Some(y)) => Some((x.0.min(y.0), x.1.max(y.1))),
            (x, None) => x,
            (None, y) => y,
        };
        Envelope {
            flat: a.flat.max(b.flat),
            d0,
            classic,
            inverse,
        }
    }

    /// Whether the bound depends on the distance.
    fn by_distance(&self) -> bool {
        self.d0 >= 0.0 || self.inverse.is_some()
    }

    /// The bound at distances of at least `d`.
    fn at(&self, d: f64) -> f64 {
        let mut e = self.flat;
        if self.d0 >= 0.0 {
            // For every light, d / D0 >= d / D0max, and past 1 a lower
            // power gives less.
            e = e.max(if d <= self.d0 {
                2.0
            } else {
                2.0 / (1.0 + (d / self.d0).powi(i32::from(self.classic)))
            });
        }
        if let Some((low, high)) = self.inverse {
            let k = if d >= 1.0 {
                i32::from(low)
            } else {
                i32::from(high)
            };
            e = e.max(d.powi(-k).min(INVERSE_POWER_CAP));
        }
        e
    }
}

/// The kinds of light a node keeps apart, each with its own bounds, so
/// that a node's point lights (which shine everywhere) do not hide where
/// its spots shine, nor its floodlights where its street lamps do: spots
/// by the axis's largest component (six ways), point lights, cylinders.
const PARTS: usize = 8;

/// The part of the cylinder lights (their light is parallel).
const PARALLEL: usize = 7;

fn part_of(r: &Reach) -> usize {
    match r.shape {
        Shape::Cone { .. } => {
            let a = r.axis.map(f64::abs);
            let k = (0..3).max_by(|&i, &j| a[i].total_cmp(&a[j])).unwrap_or(0);
            2 * k + usize::from(r.axis[k] < 0.0)
        }
        Shape::Sphere => 6,
        Shape::Cylinder { .. } => PARALLEL,
    }
}

/// The lights of one kind below a node: their culling bound and what they
/// give at most.
#[derive(Clone, Copy, Debug)]
struct Part {
    /// The culling bound (the hierarchy's, over these lights alone).
    bound: Bound,
    /// The bound as a cone of cones from the centre of its box of light
    /// locations, and that box's radius, for the ball test.
    reach: Reach,
    radius: f64,
    /// `ΣY` over the lights.
    luminance: f64,
    envelope: Envelope,
}

impl Part {
    fn new(bound: Bound, luminance: f64, envelope: Envelope) -> Self {
        let (centre, radius) = bound.apexes.ball();
        let shape = if bound.half_angle >= core::f64::consts::PI {
            Shape::Sphere
        } else {
            Shape::Cone {
                half_angle: bound.half_angle,
                cos: libm::cos(bound.half_angle),
                sin: libm::sin(bound.half_angle),
            }
        };
        Part {
            bound,
            reach: Reach {
                apex: centre,
                axis: bound.axis,
                shape,
                range: bound.range,
                slack: 0.0,
            },
            radius,
            luminance,
            envelope,
        }
    }

    fn merge(a: Option<Part>, b: Option<Part>) -> Option<Part> {
        match (a, b) {
            (Some(a), Some(b)) => Some(Part::new(
                Bound::merge(&[a.bound, b.bound]),
                a.luminance + b.luminance,
                Envelope::merge(a.envelope, b.envelope),
            )),
            (a, None) => a,
            (None, b) => b,
        }
    }

    /// The part in the form the walk reads.
    fn pack(&self, parallel: bool) -> Packed {
        let (cone, cos, sin) = match self.reach.shape {
            Shape::Cone { cos, sin, .. } if cos > 0.0 => (true, cos, sin),
            _ => (false, 0.0, 1.0),
        };
        Packed {
            min: self.bound.apexes.min,
            max: self.bound.apexes.max,
            centre: self.reach.apex,
            radius: self.radius,
            axis: self.reach.axis,
            cos,
            sin,
            range: self.reach.range,
            luminance: self.luminance,
            envelope: self.envelope,
            cone,
            parallel,
        }
    }
}

/// A part as the walk reads it: a ball round its lights' locations, the
/// cone of cones and range of its reach from the ball's centre, and what
/// its lights give at most.
#[derive(Clone, Copy, Debug)]
struct Packed {
    /// The box of the lights' locations, for the fade's distance (the
    /// ball's is too short for an inverse power: a point inside the ball
    /// but outside the box would get the fade's cap).
    min: [f64; 3],
    max: [f64; 3],
    centre: [f64; 3],
    radius: f64,
    axis: [f64; 3],
    /// The reach's half angle, for `cone`.
    cos: f64,
    sin: f64,
    range: f64,
    /// `ΣY` over the lights.
    luminance: f64,
    envelope: Envelope,
    /// Whether the reach is a cone below 90° (else the range alone bounds
    /// it).
    cone: bool,
    /// Cylinder lights: their light is parallel, along `−axis`.
    parallel: bool,
}

impl Packed {
    /// Whether the part's reach can hold `point`, and there the offset `v`
    /// from the point to the centre, the ball's radius and the tangent's
    /// length `√(|v|² − radius²)` from the point to the ball (`None`
    /// inside the ball), all three scaled by a power of two where `|v|²`
    /// would overflow (every test and the cosine bound are ratios of
    /// lengths).
    #[inline]
    fn sees(&self, point: [f64; 3]) -> Option<(Option<f64>, [f64; 3], f64)> {
        let mut v = [0, 1, 2].map(|i| self.centre[i] - point[i]);
        let (mut r, mut range) = (self.radius, self.range);
        let mut dist2 = dot(v, v);
        if !dist2.is_finite() {
            v = [0, 1, 2].map(|i| self.centre[i] * SHRINK - point[i] * SHRINK);
            (r, range) = (r * SHRINK, range * SHRINK);
            dist2 = dot(v, v);
        }
        if dist2 <= r * r {
            return Some((None, v, r));
        }
        // dist − r > range, without the square root (the bound's own
        // rounding is far below the margin of 2^-40).
        let reach = range + r;
        if dist2 > reach * reach * (1.0 + 1e-12) {
            return None;
        }
        let tangent = (dist2 - r * r).sqrt();
        // The ball round the point subtends β = asin(r / dist) from the
        // centre: it meets the cone iff the angle to it is at most α + β,
        // i.e. k >= cos α · tangent − sin α · r (`bvh::reach_meets_ball`).
        if self.cone && -dot(v, self.axis) < self.cos * tangent - self.sin * r {
            return None;
        }
        Some((Some(tangent), v, r))
    }

    /// The distance from `point` to the box of the lights' locations
    /// (scaled where its square would overflow).
    fn gap(&self, point: [f64; 3]) -> f64 {
        let gap = |scale: f64| {
            let g = [0, 1, 2].map(|i| {
                (self.min[i] * scale - point[i] * scale)
                    .max(point[i] * scale - self.max[i] * scale)
                    .max(0.0)
            });
            dot(g, g).sqrt() / scale
        };
        let d = gap(1.0);
        if d.is_finite() {
            d
        } else {
            gap(SHRINK)
        }
    }

    /// What the part's lights give at `s` at most (see the module docs);
    /// 0 where its reach cannot hold `s`.
    #[inline]
    fn importance(&self, s: &Shading) -> f64 {
        let Some((tangent, v, r)) = self.sees(s.point) else {
            return 0.0;
        };
        let cosine = match (s.normal, tangent) {
            (None, _) => 1.0,
            // The light comes from −axis, within the reach's cone.
            (Some(n), _) if self.parallel => {
                if self.cone {
                    cos_within(-dot(n, self.axis), self.sin, self.cos)
                } else {
                    1.0
                }
            }
            // The light comes from the ball round the locations.
            (Some(_), None) => 1.0,
            // `cos_within(n·v / dist, r / dist, tangent / dist)`, with the
            // divisions by `dist` cancelled.
            (Some(n), Some(t)) => {
                let nv = dot(n, v);
                if nv >= t {
                    1.0
                } else {
                    let dist2 = dot(v, v);
                    let across = (dist2 - nv * nv).max(0.0).sqrt();
                    ((nv * t + across * r) / dist2).max(0.0)
                }
            }
        };
        let fade = if self.envelope.by_distance() {
            self.envelope.at(self.gap(s.point))
        } else {
            self.envelope.flat
        };
        self.luminance * fade * cosine
    }
}

/// A node of the sampling tree: the culling hierarchy's node, with its
/// lights' parts.
#[derive(Clone, Copy, Debug)]
struct Node {
    /// `ΣY` over the lights below.
    luminance: f64,
    /// Its parts, `packed[parts.0..parts.1]`.
    parts: (u32, u32),
    /// An inner node's second child (the first is the next node).
    right: u32,
    /// A leaf's lights, `order[first..first + count]`; `count` 0 for an
    /// inner node.
    first: u32,
    count: u32,
}

/// The sampling tree over a set's lights.
#[derive(Clone, Debug)]
pub(crate) struct Sampler {
    nodes: Vec<Node>,
    /// Every node's parts, node by node.
    packed: Vec<Packed>,
    /// Each node's parent (the root's is itself).
    parent: Vec<u32>,
    /// Light indices in leaf order, and each light's leaf.
    order: Vec<u32>,
    leaf_of: Vec<u32>,
    /// Each light's luminance.
    luminance: Vec<f64>,
}

/// A shading point, in `f64`: its position and unit normal (`None` in a
/// volume).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Shading {
    pub(crate) point: [f64; 3],
    pub(crate) normal: Option<[f64; 3]>,
}

impl Shading {
    /// The shading point, or `None` for a non-finite point or normal.
    pub(crate) fn new<F: Real>(point: [F; 3], normal: [F; 3]) -> Option<Self> {
        let point = point.map(Real::to_f64);
        let n = normal.map(Real::to_f64);
        if !point.iter().chain(&n).all(|c| c.is_finite()) {
            return None;
        }
        // Scaled by its largest component first, so that a normal of any
        // length normalises: `|n|²` alone overflows from about `1e154` (the
        // unit normal was then 0, and every light looked dark) and
        // underflows below `1e-162` (the point was then taken for one in
        // a volume, lit from behind too).
        let largest = n.iter().fold(0.0f64, |m, c| m.max(c.abs()));
        let normal = (largest > 0.0).then(|| {
            let n = n.map(|c| c / largest);
            let len = dot(n, n).sqrt();
            n.map(|c| c / len)
        });
        Some(Shading { point, normal })
    }
}

/// `cos(max(0, θ − β))` from `cos θ` and `sin β`, `cos β` (`β` in
/// `[0, π/2]`): the largest cosine to a cone of half angle `β` round a
/// direction at `θ`.
fn cos_within(cos_theta: f64, sin_beta: f64, cos_beta: f64) -> f64 {
    if cos_theta >= cos_beta {
        return 1.0;
    }
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    (cos_theta * cos_beta + sin_theta * sin_beta).max(0.0)
}

impl Sampler {
    /// The tree over `lights` (colours `colors`, reaches `reaches`), on
    /// the culling hierarchy's nodes `flat` (pre-order, with skips) and
    /// leaf order.
    pub(crate) fn build<L: SceneLight>(
        flat: &[FlatNode],
        order: &[u32],
        lights: &[L],
        colors: &[[L::F; 3]],
        reaches: &[Reach],
    ) -> Self {
        let luminance = relative_luminances(colors);
        let mut nodes: Vec<Node> = flat
            .iter()
            .enumerate()
            .map(|(at, f)| {
                let (first, count) = f.lights.unwrap_or((0, 0));
                Node {
                    luminance: 0.0,
                    parts: (0, 0),
                    right: if f.lights.is_some() {
                        0
                    } else {
                        flat[at + 1].skip
                    },
                    first,
                    count,
                }
            })
            .collect();
        let mut parent = std::vec![0u32; nodes.len()];
        let mut leaf_of = std::vec![0u32; lights.len()];
        // Children come after their parent: merge from the last node back.
        let mut parts = std::vec![[None; PARTS]; nodes.len()];
        for at in (0..nodes.len()).rev() {
            let node = nodes[at];
            if node.count > 0 {
                let ids = &order[node.first as usize..(node.first + node.count) as usize];
                for &i in ids {
                    let (light, reach) = (&lights[i as usize], &reaches[i as usize]);
                    leaf_of[i as usize] = at as u32;
                    let part = Part::new(
                        Bound::of(reach),
                        luminance[i as usize],
                        Envelope::of(light.fade(), light.is_parallel()),
                    );
                    let k = part_of(reach);
                    parts[at][k] = Part::merge(parts[at][k], Some(part));
                }
            } else {
                let (a, b) = (at + 1, node.right as usize);
                parent[a] = at as u32;
                parent[b] = at as u32;
                let (pa, pb) = (parts[a], parts[b]);
                parts[at] = core::array::from_fn(|k| Part::merge(pa[k], pb[k]));
            }
            nodes[at].luminance = parts[at].iter().flatten().map(|p| p.luminance).sum();
        }
        let mut packed = Vec::new();
        for (node, parts) in nodes.iter_mut().zip(&parts) {
            let start = packed.len() as u32;
            packed.extend(
                parts
                    .iter()
                    .enumerate()
                    .filter_map(|(k, p)| p.map(|p| p.pack(k == PARALLEL))),
            );
            node.parts = (start, packed.len() as u32);
        }
        Sampler {
            nodes,
            packed,
            parent,
            order: order.to_vec(),
            leaf_of,
            luminance,
        }
    }

    pub(crate) fn memory(&self) -> usize {
        self.nodes.capacity() * core::mem::size_of::<Node>()
            + self.packed.capacity() * core::mem::size_of::<Packed>()
            + (self.parent.capacity() + self.order.capacity() + self.leaf_of.capacity()) * 4
            + self.luminance.capacity() * 8
    }

    fn parts(&self, at: u32) -> &[Packed] {
        let (start, end) = self.nodes[at as usize].parts;
        &self.packed[start as usize..end as usize]
    }

    /// The node's importance at `s`: its parts' (see the module docs),
    /// with the floor.
    fn importance(&self, at: u32, s: &Shading) -> f64 {
        let sum: f64 = self.parts(at).iter().map(|p| p.importance(s)).sum();
        sum.max(floor_of(self.nodes[at as usize].luminance))
    }

    /// The weights of a leaf's lights at `s`: each one's exact
    /// contribution, with the floor.
    fn leaf_weights<L: SceneLight>(&self, at: u32, lights: &[L], s: &Shading) -> ([f64; 4], usize) {
        let node = &self.nodes[at as usize];
        let ids = &self.order[node.first as usize..(node.first + node.count) as usize];
        let mut w = [0.0; 4];
        let p = s.point.map(L::F::from_f64);
        for (w, &i) in w.iter_mut().zip(ids) {
            let y = self.luminance[i as usize];
            *w = y * lights[i as usize].weight(p, s.normal) + floor_of(y);
        }
        if !positive(w.iter().sum()) {
            // As in `split`: the floors underflowed.
            for (w, &i) in w.iter_mut().zip(ids) {
                *w = self.luminance[i as usize];
            }
        }
        (w, ids.len())
    }

    /// Whether any light can reach `s` at all (the root's bounds).
    fn reaches(&self, s: &Shading) -> bool {
        self.nodes.first().is_some_and(|root| {
            root.luminance > 0.0 && self.parts(0).iter().any(|p| p.sees(s.point).is_some())
        })
    }

    /// The two children of inner node `at` and the probability of each.
    fn split(&self, at: u32, s: &Shading) -> [(u32, f64); 2] {
        let (a, b) = (at + 1, self.nodes[at as usize].right);
        let (mut ia, mut ib) = (self.importance(a, s), self.importance(b, s));
        if !positive(ia + ib) {
            // Both floors underflowed (luminances below 2^-960): by
            // luminance, which is positive on a path a walk can take.
            (ia, ib) = (
                self.nodes[a as usize].luminance,
                self.nodes[b as usize].luminance,
            );
        }
        let total = ia + ib;
        [(a, ia / total), (b, ib / total)]
    }

    /// One light for `u` in `[0, 1]` and its probability.
    pub(crate) fn sample<L: SceneLight>(
        &self,
        lights: &[L],
        s: &Shading,
        u: f64,
    ) -> Option<(u32, f64)> {
        if !self.reaches(s) {
            return None;
        }
        // The largest f64 below 1: `u` stays in [0, 1) as it is rescaled.
        const BELOW_ONE: f64 = 1.0 - f64::EPSILON / 2.0;
        let mut u = u.clamp(0.0, BELOW_ONE);
        let (mut at, mut prob) = (0u32, 1.0);
        while self.nodes[at as usize].count == 0 {
            let [(a, pa), (b, pb)] = self.split(at, s);
            if u < pa {
                (at, prob, u) = (a, prob * pa, u / pa);
            } else {
                (at, prob, u) = (b, prob * pb, (u - pa) / pb);
            }
            u = u.clamp(0.0, BELOW_ONE);
        }
        let (w, n) = self.leaf_weights(at, lights, s);
        let total: f64 = w[..n].iter().sum();
        let target = u * total;
        let mut sum = 0.0;
        let mut pick = n - 1;
        for (j, &wj) in w[..n].iter().enumerate() {
            sum += wj;
            if target < sum {
                pick = j;
                break;
            }
        }
        let first = self.nodes[at as usize].first as usize;
        let id = self.order[first + pick];
        Some((id, self.path_probability(id, prob, share(w[pick], total))))
    }

    /// The probability of light `id` from its path's and its leaf's: never
    /// 0 for a light of non-zero colour, where the product underflows (a
    /// colour below `2^-1074` of the brightest's share; the smallest
    /// positive `f64` then, in [`sample`](Self::sample) and
    /// [`pmf`](Self::pmf) alike).
    fn path_probability(&self, id: u32, path: f64, leaf: f64) -> f64 {
        let p = path * leaf;
        if p == 0.0 && self.luminance[id as usize] > 0.0 {
            f64::from_bits(1)
        } else {
            p
        }
    }

    /// The probability that [`sample`](Self::sample) picks light `id` at
    /// `s`: the same products, along the light's path.
    pub(crate) fn pmf<L: SceneLight>(&self, lights: &[L], s: &Shading, id: usize) -> f64 {
        if id >= self.leaf_of.len() || !self.reaches(s) {
            return 0.0;
        }
        let leaf = self.leaf_of[id];
        let mut path = [0u32; 128];
        let mut depth = 0;
        let mut at = leaf;
        while at != 0 {
            path[depth] = at;
            depth += 1;
            at = self.parent[at as usize];
        }
        let mut prob = 1.0;
        let mut at = 0;
        for &child in path[..depth].iter().rev() {
            let [(a, pa), (_, pb)] = self.split(at, s);
            prob *= if child == a { pa } else { pb };
            at = child;
        }
        let (w, n) = self.leaf_weights(leaf, lights, s);
        let total: f64 = w[..n].iter().sum();
        let first = self.nodes[leaf as usize].first as usize;
        let j = self.order[first..first + n]
            .iter()
            .position(|&i| i as usize == id)
            .expect("a light is in its leaf");
        self.path_probability(id as u32, prob, share(w[j], total))
    }
}

/// A leaf light's share `w / total` of its leaf: 0 in a leaf of black
/// lights only (whose weights are all 0), which no walk reaches (fuzz
/// finding 9: `light_pmf_at` was NaN for them).
fn share(w: f64, total: f64) -> f64 {
    if total > 0.0 {
        w / total
    } else {
        0.0
    }
}

/// Each colour's Rec. 709 luminance over a power of two near the largest
/// component of them all, so that no sum of them overflows (colours near
/// `f64::MAX`) and the floors of dim sets stay normal numbers; never 0
/// for a colour that is not black.
fn relative_luminances<F: Real>(colors: &[[F; 3]]) -> Vec<f64> {
    let largest = colors
        .iter()
        .flatten()
        .fold(0.0, |m: f64, c| m.max(c.to_f64()));
    let (_, e) = libm::frexp(largest);
    colors
        .iter()
        .map(|c| {
            let y = luminance(c.map(|c| libm::scalbn(c.to_f64(), -e)));
            // A colour below 2^-1074 of the brightest still counts.
            let lit = c.iter().any(|&c| c > F::ZERO);
            if lit {
                y.max(f64::from_bits(1))
            } else {
                y
            }
        })
        .collect()
}

/// The floor of a weight of luminance `y` (see the module docs): `y ·
/// 2^-60`, and never 0 for a positive `y` (the smallest positive `f64`
/// where that product underflows, for a colour `2^-960` or less of the
/// brightest).
fn floor_of(y: f64) -> f64 {
    if y > 0.0 {
        (y * FLOOR).max(f64::from_bits(1))
    } else {
        0.0
    }
}

/// Whether `x` is above zero: false for zero and for NaN alike.
fn positive(x: f64) -> bool {
    x > 0.0
}
