//! The hierarchy over the lights' reaches: a binary tree whose nodes
//! bound every reach below them by one cone of cones.
//!
//! A node holds the box of its lights' apexes `B` (grown by the radius for
//! cylinders), an axis `w` and half angle `θ` such that every light's
//! reach lies within `θ` of `w` as seen from some point of `B`, and the
//! largest range `R`. A point `X` can then only be reached if some
//! `X − A`, `A` in `B`, lies in the cone `(w, θ)` and within `R`: for a
//! query box `Q` that is the box `Q − B` (every difference) against one
//! cone and one ball at the origin, the same tests a single light gets.
//! Lights of infinite reach are no special case: their cones bound them.
//!
//! Spot lights bound their reach by their own axis and half angle;
//! cylinders by their axis and an angle of their slack, from the apex box
//! grown by the radius (a cylinder is a ray swept over a disc); point
//! lights by the whole sphere (`θ = π`). A node's axis is the normalised
//! sum of its lights' axes, and `θ` the widest angle from it to a light's
//! axis plus the widest half angle.
//!
//! Built top-down, splitting the apexes at the median of their widest
//! axis, with up to [`LEAF_SIZE`] lights a leaf: `O(N log N)` time and
//! `2N / LEAF_SIZE` nodes.

use super::bounds::{cone_may_meet_box, cone_meets_box, cylinder_meets_box, Aabb};
use super::reach::{Reach, Shape};
use super::tile::{Balls, SUBS};
use crate::batch::lanes::Lanes;
use crate::batch::LaneJob;
use std::vec::Vec;

/// The most lights in a leaf.
const LEAF_SIZE: usize = 4;

/// The narrowest cone a node keeps, radians (`2^-20`): its cosine is
/// still below 1 by far more than `f64` rounding.
const MIN_NODE_ANGLE: f64 = 9.5367431640625e-7;

/// Added to every angle between two axes taken by `acos` (see
/// [`Bound::merge`]).
const ACOS_SLACK: f64 = 3e-8;

/// Beyond this (`2^500`) a culling test's squares could overflow `f64`: a
/// query this far from a light's apexes, or a ball this wide, is kept
/// without a test (fuzz finding 8). Nothing a scene holds is that far;
/// shading such points runs the lights' own robust paths.
const UNTESTED: f64 = 3.273390607896142e150;

/// Whether `v` or `radius` is beyond [`UNTESTED`], or NaN.
fn beyond_squares(v: [f64; 3], radius: f64) -> bool {
    !(v.iter().all(|c| libm::fabs(*c) <= UNTESTED) && radius <= UNTESTED)
}

/// `UNTESTED²`, `2^1000`: an offset whose squared length is at most this
/// has every component within [`UNTESTED`].
const UNTESTED2: f64 = UNTESTED * UNTESTED;

/// Whether a ball test's offset of squared length `dist2` (overflowed to
/// infinity, or NaN, past `f64`) or its `radius` is beyond [`UNTESTED`]:
/// the offset's own square is the cheapest test of its components.
fn ball_beyond_squares(dist2: f64, radius: f64) -> bool {
    !(dist2 <= UNTESTED2 && radius <= UNTESTED)
}

/// Whether any corner of `d` is beyond [`UNTESTED`].
fn box_beyond_squares(d: &Aabb) -> bool {
    beyond_squares(d.min, 0.0) || beyond_squares(d.max, 0.0)
}

/// A node's bounds on every reach below it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bound {
    pub(crate) apexes: Aabb,
    pub(crate) axis: [f64; 3],
    /// `θ`; `π` or more means every direction.
    pub(crate) half_angle: f64,
    cos: f64,
    /// `range²`.
    range2: f64,
    pub(crate) range: f64,
}

impl Bound {
    /// The bound of one light's reach.
    pub(crate) fn of(r: &Reach) -> Bound {
        let (apexes, half_angle, range) = match r.shape {
            Shape::Cone { half_angle, .. } => (Aabb::point(r.apex), half_angle, r.range),
            // A ray swept over a disc of the radius, with room for the
            // axis's rounding (see `Reach::slack`).
            Shape::Cylinder { radius } => (
                Aabb::point(r.apex).grown(radius * (1.0 + r.slack)),
                2.0 * r.slack,
                r.range * (1.0 + r.slack),
            ),
            Shape::Sphere => (Aabb::point(r.apex), core::f64::consts::PI, r.range),
        };
        Bound::new(apexes, r.axis, half_angle, range)
    }

    fn new(apexes: Aabb, axis: [f64; 3], half_angle: f64, range: f64) -> Bound {
        // At least MIN_NODE_ANGLE: a narrower cone's cosine rounds to 1,
        // and the plane tests lose their direction.
        let half_angle = half_angle.clamp(MIN_NODE_ANGLE, core::f64::consts::PI);
        Bound {
            apexes,
            axis,
            half_angle,
            cos: libm::cos(half_angle),
            range2: range * range,
            range,
        }
    }

    /// The bound of several lights' bounds.
    pub(crate) fn merge(bounds: &[Bound]) -> Bound {
        let mut apexes = bounds[0].apexes;
        let mut sum = [0.0; 3];
        let mut range: f64 = 0.0;
        let mut widest: f64 = 0.0;
        for b in bounds {
            apexes = apexes.union(&b.apexes);
            range = range.max(b.range);
            widest = widest.max(b.half_angle);
            for (s, a) in sum.iter_mut().zip(b.axis) {
                *s += a;
            }
        }
        let len = libm::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
        let (axis, spread) = if widest >= core::f64::consts::PI || len < 1e-6 {
            ([0.0, 0.0, 1.0], core::f64::consts::PI)
        } else {
            let axis = sum.map(|c| c / len);
            let spread = bounds
                .iter()
                .map(|b| {
                    let c = b.axis[0] * axis[0] + b.axis[1] * axis[1] + b.axis[2] * axis[2];
                    // acos near 1 resolves angles only to about
                    // √(2·2^-53) = 1.5e-8: more angle keeps it a bound.
                    libm::acos(c.clamp(-1.0, 1.0)) + ACOS_SLACK
                })
                .fold(0.0, f64::max);
            (axis, spread)
        };
        Bound::new(apexes, axis, spread + widest, range)
    }

    /// Whether anything below may reach the query box `q`.
    fn may_reach(&self, q: &Aabb) -> bool {
        let d = q.minus(&self.apexes);
        if box_beyond_squares(&d) {
            return true;
        }
        if d.distance2_to_origin() > self.range2 {
            return false;
        }
        self.half_angle >= core::f64::consts::PI || cone_may_meet_box(self.axis, self.cos, &d)
    }
}

/// Whether one light's reach may meet the query box `q`: its own shape
/// and range, tested exactly where the stand-ins allow.
pub(crate) fn reach_meets_box(r: &Reach, q: &Aabb) -> bool {
    let d = q.relative_to(r.apex);
    if box_beyond_squares(&d) {
        return true;
    }
    match r.shape {
        Shape::Cone { cos, .. } => {
            d.distance2_to_origin() <= r.range * r.range && cone_meets_box(r.axis, cos, &d)
        }
        Shape::Cylinder { radius } => {
            // The axis's rounding moves a point at distance |d| by about
            // |d| units in the last place: slack that grows with it.
            let far = d.farthest_from_origin();
            let slack = r.slack * (radius + far);
            cylinder_meets_box(r.axis, radius + slack, -slack, r.range + slack, &d)
        }
        Shape::Sphere => d.distance2_to_origin() <= r.range * r.range,
    }
}

/// Whether one light's reach may meet the ball of `radius` round `c`: a
/// cheaper test than [`reach_meets_box`] (one square root), for sorting a
/// group's lights into its tiles. Conservative.
pub(crate) fn reach_meets_ball(r: &Reach, c: [f64; 3], radius: f64) -> bool {
    let v = [c[0] - r.apex[0], c[1] - r.apex[1], c[2] - r.apex[2]];
    let dist2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if ball_beyond_squares(dist2, radius) || dist2 <= radius * radius {
        return true;
    }
    let dist = libm::sqrt(dist2);
    let w = r.axis;
    let k = v[0] * w[0] + v[1] * w[1] + v[2] * w[2];
    match r.shape {
        Shape::Cone { cos, sin, .. } => {
            if dist - radius > r.range {
                return false;
            }
            // The ball subtends β = asin(radius/dist) from the apex: it
            // meets the cone iff the angle to its centre is at most α + β,
            // i.e. k >= cos α · √(dist² − radius²) − sin α · radius. Past
            // 90° (cos α <= 0) α + β may pass π: keep the light.
            cos <= 0.0 || k >= cos * libm::sqrt(dist2 - radius * radius) - sin * radius
        }
        Shape::Cylinder { radius: reach } => {
            // The distance from the axis line by the cross product (no
            // cancellation), with the axis's rounding as slack.
            let x = [
                v[1] * w[2] - v[2] * w[1],
                v[2] * w[0] - v[0] * w[2],
                v[0] * w[1] - v[1] * w[0],
            ];
            let off_axis = libm::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
            let slack = r.slack * (reach + dist + radius);
            k + radius >= -slack
                && k - radius <= r.range + slack
                && off_axis - radius <= reach + slack
        }
        Shape::Sphere => dist - radius <= r.range,
    }
}

/// [`reach_meets_ball`] for `V::WIDTH` balls at once: bit `i` is set if the
/// reach may meet ball `i` (centre `c[..][i]`, radius `radius[i]`). The
/// same tests without the early exits, so that they run in vector
/// registers (the scalar one keeps its exits: on a tile's list of lights
/// they save a third of its time). A test checks that both agree.
#[inline(always)]
fn reach_meets_lanes<V: Lanes<Real = f64>>(r: &Reach, c: [V; 3], radius: V) -> u64 {
    let v = [0, 1, 2].map(|i| c[i] - V::splat(r.apex[i]));
    let [w0, w1, w2] = r.axis.map(V::splat);
    let dist2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let dist = dist2.sqrt();
    // The distance along the axis.
    let k = v[0] * w0 + v[1] * w1 + v[2] * w2;
    let range = V::splat(r.range);
    let holds_apex = V::bitmask(dist2.le(radius * radius));
    // Lanes beyond [`UNTESTED`] are kept untested, as in the scalar test
    // (`ball_beyond_squares`).
    let tested = V::and(dist2.le(V::splat(UNTESTED2)), radius.le(V::splat(UNTESTED)));
    let untested = !V::bitmask(tested) & ((1 << V::WIDTH) - 1);
    let reached = match r.shape {
        Shape::Cone { cos, sin, .. } => {
            let in_range = V::bitmask((dist - radius).le(range));
            if cos <= 0.0 {
                // Past 90° α + β (below) may pass π: keep the light.
                in_range
            } else {
                // The ball subtends β = asin(radius/dist) from the apex: it
                // meets the cone iff the angle to its centre is at most
                // α + β, i.e. k >= cos α · √(dist² − radius²) − sin α ·
                // radius. (Where the ball holds the apex the root's
                // argument is negative: `holds_apex` answers there.)
                let root = (dist2 - radius * radius).max(V::splat(0.0)).sqrt();
                let edge = V::splat(cos) * root - V::splat(sin) * radius;
                in_range & V::bitmask(edge.le(k))
            }
        }
        Shape::Cylinder { radius: reach } => {
            // The distance from the axis line by the cross product (no
            // cancellation), with the axis's rounding as slack.
            let x = [
                v[1] * w2 - v[2] * w1,
                v[2] * w0 - v[0] * w2,
                v[0] * w1 - v[1] * w0,
            ];
            let off_axis = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
            let slack = V::splat(r.slack) * (V::splat(reach) + dist + radius);
            let zero = V::splat(0.0);
            V::bitmask((zero - slack).le(k + radius))
                & V::bitmask((k - radius).le(range + slack))
                & V::bitmask((off_axis - radius).le(V::splat(reach) + slack))
        }
        Shape::Sphere => V::bitmask((dist - radius).le(range)),
    };
    holds_apex | reached | untested
}

/// The ball tests of a tile's lights on its sub-tiles, all in one call to
/// the vector kernels: `masks[j]` gets bit `s` if light `ids[j]`'s reach
/// may meet sub-tile `s`'s ball and that sub-tile holds a finite point.
pub(crate) struct BallTests<'a> {
    pub(crate) reaches: &'a [Reach],
    pub(crate) ids: &'a [u32],
    pub(crate) balls: &'a Balls,
    pub(crate) masks: &'a mut [u32],
}

impl LaneJob<f64> for BallTests<'_> {
    #[inline(always)]
    fn run<V: Lanes<Real = f64>>(self) {
        for (mask, &i) in self.masks.iter_mut().zip(self.ids) {
            let r = &self.reaches[i as usize];
            let mut bits = 0;
            for s in (0..SUBS).step_by(V::WIDTH) {
                let c = self
                    .balls
                    .centres
                    .each_ref()
                    .map(|axis| V::load(&axis[s..]));
                bits |= reach_meets_lanes(r, c, V::load(&self.balls.radii[s..])) << s;
            }
            *mask = bits as u32 & self.balls.live;
        }
    }
}

/// A node: a leaf's lights are `order[first..first + count]`; an inner
/// node's children are the next node and node `first`.
#[derive(Clone, Copy, Debug)]
struct Node {
    bound: Bound,
    first: u32,
    count: u32,
}

/// A node of [`Bvh::flatten`]: its bound, its lights (`(first, count)` in
/// [`Bvh::order`], for a leaf) and the index of the node after its subtree.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FlatNode {
    pub(crate) apexes: Aabb,
    pub(crate) axis: [f64; 3],
    /// `π` or more means every direction.
    pub(crate) half_angle: f64,
    pub(crate) range: f64,
    pub(crate) lights: Option<(u32, u32)>,
    pub(crate) skip: u32,
}

/// The hierarchy, built once for a set of reaches.
#[derive(Clone, Debug, Default)]
pub(crate) struct Bvh {
    nodes: Vec<Node>,
    /// Light indices in leaf order.
    order: Vec<u32>,
}

impl Bvh {
    /// Builds the hierarchy over `reaches` (indexed by light).
    pub(crate) fn build(reaches: &[Reach]) -> Bvh {
        let mut bvh = Bvh {
            nodes: Vec::with_capacity(2 * reaches.len() / LEAF_SIZE + 1),
            order: (0..reaches.len() as u32).collect(),
        };
        if reaches.is_empty() {
            return bvh;
        }
        let bounds: Vec<Bound> = reaches.iter().map(Bound::of).collect();
        let mut order = core::mem::take(&mut bvh.order);
        bvh.split(&bounds, &mut order, 0);
        bvh.order = order;
        bvh
    }

    /// Adds the subtree over `ids` (which start at `order[offset]`).
    fn split(&mut self, bounds: &[Bound], ids: &mut [u32], offset: usize) {
        let mine: Vec<Bound> = ids.iter().map(|&i| bounds[i as usize]).collect();
        let bound = Bound::merge(&mine);
        let at = self.nodes.len();
        self.nodes.push(Node {
            bound,
            first: offset as u32,
            count: ids.len() as u32,
        });
        if ids.len() <= LEAF_SIZE {
            return;
        }
        // Split at the median apex along the widest axis of the apex
        // centres.
        let centre = |i: u32| bounds[i as usize].apexes.center();
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for &i in ids.iter() {
            let c = centre(i);
            for a in 0..3 {
                lo[a] = lo[a].min(c[a]);
                hi[a] = hi[a].max(c[a]);
            }
        }
        let axis = (0..3)
            .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
            .unwrap_or(0);
        let mid = ids.len() / 2;
        ids.select_nth_unstable_by(mid, |&a, &b| centre(a)[axis].total_cmp(&centre(b)[axis]));
        let (left, right) = ids.split_at_mut(mid);
        self.split(bounds, left, offset);
        let right_at = self.nodes.len() as u32;
        self.split(bounds, right, offset + mid);
        self.nodes[at].first = right_at;
        self.nodes[at].count = 0;
    }

    /// Appends to `out` the index of every light whose reach may meet
    /// `q`, in no particular order.
    pub(crate) fn query(&self, reaches: &[Reach], q: &Aabb, out: &mut Vec<u32>) {
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let at = stack[top];
            let node = &self.nodes[at as usize];
            if !node.bound.may_reach(q) {
                continue;
            }
            if node.count > 0 {
                let first = node.first as usize;
                for &i in &self.order[first..first + node.count as usize] {
                    if reach_meets_box(&reaches[i as usize], q) {
                        out.push(i);
                    }
                }
            } else {
                // The depth is at most log2 of the light count (median
                // splits), far under the stack's 64.
                stack[top] = node.first;
                stack[top + 1] = at + 1;
                top += 2;
            }
        }
    }

    /// The hierarchy in preorder for a stackless walk (the GPU's): each
    /// node with its bound, its leaf's lights as a range of
    /// [`order`](Self::order), and the index of the first node after its
    /// subtree.
    pub(crate) fn flatten(&self) -> Vec<FlatNode> {
        let mut flat = Vec::with_capacity(self.nodes.len());
        if !self.nodes.is_empty() {
            self.flatten_into(0, self.nodes.len() as u32, &mut flat);
        }
        flat
    }

    fn flatten_into(&self, at: u32, skip: u32, flat: &mut Vec<FlatNode>) {
        let node = &self.nodes[at as usize];
        let b = &node.bound;
        flat.push(FlatNode {
            apexes: b.apexes,
            axis: b.axis,
            half_angle: b.half_angle,
            range: b.range,
            lights: (node.count > 0).then_some((node.first, node.count)),
            skip,
        });
        if node.count == 0 {
            // The left child is the next node, and its subtree ends where
            // the right child, node `first`, begins.
            self.flatten_into(at + 1, node.first, flat);
            self.flatten_into(node.first, skip, flat);
        }
    }

    /// Light indices in leaf order: a leaf's lights are a range of it.
    pub(crate) fn order(&self) -> &[u32] {
        &self.order
    }

    /// Bytes the hierarchy holds.
    pub(crate) fn memory(&self) -> usize {
        self.nodes.capacity() * core::mem::size_of::<Node>()
            + self.order.capacity() * core::mem::size_of::<u32>()
    }
}

#[cfg(test)]
#[path = "../../tests/common/rng.rs"]
mod rng;

#[cfg(test)]
mod tests {
    use super::rng;
    use super::*;

    /// A random reach of each shape, with finite and infinite ranges.
    fn random_reach(rng: &mut rng::Rng) -> Reach {
        let apex = [0; 3].map(|_| rng.uniform(-10.0, 10.0));
        let axis = rng.unit_vector();
        let range = if rng.coin() {
            f64::INFINITY
        } else {
            rng.log_uniform(0.1, 100.0)
        };
        let shape = match rng.below(3) {
            0 => {
                // Up to a little past 90°, as a light reaching 90° has.
                let half_angle = rng.uniform(1e-4, 1.6);
                Shape::Cone {
                    half_angle,
                    cos: libm::cos(half_angle),
                    sin: libm::sin(half_angle),
                }
            }
            1 => Shape::Cylinder {
                radius: rng.log_uniform(0.01, 10.0),
            },
            _ => Shape::Sphere,
        };
        Reach {
            apex,
            axis,
            shape,
            range,
            slack: rng.pick(&[0.0, libm::ldexp(1.0, -18)]),
        }
    }

    /// The vector ball tests say what the scalar one says, ball by ball,
    /// on every lane type this CPU has: the one decides which tile a light
    /// is kept for, the other which sub-tiles it runs on.
    #[test]
    fn vector_ball_tests_agree_with_the_scalar_one() {
        let mut rng = rng::Rng::new(0xBA11);
        let kernels = [crate::Kernel::Portable, crate::Kernel::best()];
        let (mut met, mut missed) = (0, 0);
        for _ in 0..2000 {
            let reaches: std::vec::Vec<Reach> = (0..4).map(|_| random_reach(&mut rng)).collect();
            let ids = [0u32, 1, 2, 3];
            let mut balls = Balls {
                centres: [[0.0; SUBS]; 3],
                radii: [0.0; SUBS],
                live: (rng.next_u64() as u32) & ((1 << SUBS) - 1),
            };
            for s in 0..SUBS {
                for axis in &mut balls.centres {
                    axis[s] = rng.uniform(-30.0, 30.0);
                }
                balls.radii[s] = rng.log_uniform(0.01, 10.0);
            }
            let Balls {
                centres,
                radii,
                live,
            } = &balls;
            let live = *live;
            for kernel in kernels {
                let mut masks = [0u32; 4];
                let tests = BallTests {
                    reaches: &reaches,
                    ids: &ids,
                    balls: &balls,
                    masks: &mut masks,
                };
                <f64 as crate::batch::BatchReal>::run_on(kernel, tests);
                for (j, r) in reaches.iter().enumerate() {
                    for s in 0..SUBS {
                        let c = [centres[0][s], centres[1][s], centres[2][s]];
                        let scalar = reach_meets_ball(r, c, radii[s]);
                        let expected = scalar && live & (1 << s) != 0;
                        let got = masks[j] & (1 << s) != 0;
                        assert_eq!(
                            got, expected,
                            "{kernel:?}, reach {r:?}, ball {c:?} {}",
                            radii[s]
                        );
                        if live & (1 << s) != 0 {
                            if scalar {
                                met += 1
                            } else {
                                missed += 1
                            }
                        }
                    }
                }
            }
        }
        // Both answers are common, so the comparison bites.
        assert!(
            met > 10_000 && missed > 10_000,
            "{met} met, {missed} missed"
        );
    }
}
