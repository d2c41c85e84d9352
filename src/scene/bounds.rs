//! Boxes, and whether a light's reach can meet one: conservative tests in
//! `f64`. "Conservative" means a test may keep a box that misses the
//! region by a little, and never drops one that meets it.
//!
//! Cones are tested with separating planes through the apex. For an
//! acute cone `{d : w·d >= cos α · |d|}`
//! and any `u` with `|u| <= 1`, `|d| >= u·d`, so every point of the cone
//! has `(w − cos α · u)·d >= 0`: if the whole box has `(w − cos α · u)·d < 0`
//! it misses the cone. The bound is exact for `u` the direction to the
//! box's point nearest the cone (the min-max theorem), so a few good
//! guesses of `u` make the test close to exact. Cylinders are tested the
//! same way, with a plane parallel to the axis.

use crate::models::vector::{dot, norm, sub};

/// An axis-aligned box, `min <= max` in every axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aabb {
    pub(crate) min: [f64; 3],
    pub(crate) max: [f64; 3],
}

/// `v / |v|`, or `None` for the zero vector.
fn normalize(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = norm(v);
    (n > 0.0 && n.is_finite()).then(|| v.map(|c| c / n))
}

impl Aabb {
    /// The box holding just `p`.
    pub(crate) fn point(p: [f64; 3]) -> Self {
        Aabb { min: p, max: p }
    }

    /// The smallest box holding both.
    pub(crate) fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: [0, 1, 2].map(|i| self.min[i].min(other.min[i])),
            max: [0, 1, 2].map(|i| self.max[i].max(other.max[i])),
        }
    }

    /// The box grown by `r` on every side.
    pub(crate) fn grown(&self, r: f64) -> Aabb {
        Aabb {
            min: self.min.map(|c| c - r),
            max: self.max.map(|c| c + r),
        }
    }

    /// Every `x − y` for `x` in `self` and `y` in `other` (a box too).
    pub(crate) fn minus(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: sub(self.min, other.max),
            max: sub(self.max, other.min),
        }
    }

    /// The box moved by `−p`: coordinates relative to `p`.
    pub(crate) fn relative_to(&self, p: [f64; 3]) -> Aabb {
        Aabb {
            min: sub(self.min, p),
            max: sub(self.max, p),
        }
    }

    pub(crate) fn center(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| 0.5 * self.min[i] + 0.5 * self.max[i])
    }

    /// A ball holding the box: its centre and a radius (the half
    /// diagonal, enlarged for the rounding of both).
    pub(crate) fn ball(&self) -> ([f64; 3], f64) {
        let c = self.center();
        let half = [0, 1, 2].map(|i| (self.max[i] - c[i]).max(c[i] - self.min[i]));
        (c, norm(half) * (1.0 + 1e-12))
    }

    /// Whether the box holds the origin.
    fn holds_origin(&self) -> bool {
        (0..3).all(|i| self.min[i] <= 0.0 && 0.0 <= self.max[i])
    }

    /// The squared distance from the origin to the nearest point of the
    /// box.
    pub(crate) fn distance2_to_origin(&self) -> f64 {
        let gap = [0, 1, 2].map(|i| (self.min[i]).max(-self.max[i]).max(0.0));
        dot(gap, gap)
    }

    /// The distance from the origin to the farthest point of the box.
    pub(crate) fn farthest_from_origin(&self) -> f64 {
        let far = [0, 1, 2].map(|i| libm::fabs(self.min[i]).max(libm::fabs(self.max[i])));
        norm(far)
    }

    /// `max` of `n·d` over the box.
    fn support(&self, n: [f64; 3]) -> f64 {
        (0..3)
            .map(|i| n[i] * if n[i] > 0.0 { self.max[i] } else { self.min[i] })
            .sum()
    }

    /// The point of the box nearest `p`.
    fn clamp(&self, p: [f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| p[i].clamp(self.min[i], self.max[i]))
    }

    fn corners(&self) -> impl Iterator<Item = [f64; 3]> + '_ {
        (0..8).map(move |c| {
            [0, 1, 2].map(|i| {
                if c >> i & 1 == 0 {
                    self.min[i]
                } else {
                    self.max[i]
                }
            })
        })
    }
}

/// Whether the closed cone `{d : angle(d, w) <= α}` (apex at the origin,
/// unit axis `w`, half angle `α` in `[0, π]` given by its cosine) may meet
/// the box `b` (coordinates relative to the apex). Conservative.
pub(crate) fn cone_meets_box(w: [f64; 3], cos: f64, b: &Aabb) -> bool {
    cone_test(w, cos, b, true)
}

/// [`cone_meets_box`] with one separating plane instead of two: about
/// half the work, for the hierarchy's inner nodes, where a box kept in
/// error only costs a visit further down.
pub(crate) fn cone_may_meet_box(w: [f64; 3], cos: f64, b: &Aabb) -> bool {
    cone_test(w, cos, b, false)
}

fn cone_test(w: [f64; 3], cos: f64, b: &Aabb, both_planes: bool) -> bool {
    if b.holds_origin() {
        return true;
    }
    if cos <= 0.0 {
        // Past 90° the points the cone misses form a convex cone round
        // −w, which holds the box iff it holds every corner.
        return b.corners().any(|c| dot(w, c) >= cos * norm(c));
    }
    // Separating planes through the apex, normal w − cos α · u, for u
    // towards the box's point nearest the axis and towards its centre;
    // each normal is scaled by |q| > 0 (the box does not hold the apex),
    // which keeps its side and saves the division.
    let c = b.center();
    let nearest_to_axis = b.clamp(w.map(|x| x * dot(w, c).max(0.0)));
    let planes = if both_planes { 2 } else { 1 };
    for q in [nearest_to_axis, c].into_iter().take(planes) {
        let len = norm(q);
        let n = [0, 1, 2].map(|i| w[i] * len - cos * q[i]);
        if b.support(n) < 0.0 {
            return false;
        }
    }
    true
}

/// Whether the half-infinite cylinder `{d : w·d >= lo, |d − (w·d) w| <=
/// radius}` (unit axis `w`; `lo` may be negative, for slack) may meet the
/// box `b` (relative to the cylinder's apex) before `w·d` passes `hi`.
/// Conservative.
pub(crate) fn cylinder_meets_box(w: [f64; 3], radius: f64, lo: f64, hi: f64, b: &Aabb) -> bool {
    if b.support(w) < lo || -b.support(w.map(|x| -x)) > hi {
        return false;
    }
    // Separating planes parallel to the axis: every point of the
    // cylinder has u·d <= radius for a unit u perpendicular to w. The part
    // of p off the axis is taken twice (the second pass removes what
    // rounding left along w), skipped where p lies on the axis (it is
    // then rounding noise), and what is still left along w is paid for
    // over the box's extent.
    let c = b.center();
    let along = |p: [f64; 3]| {
        let k = dot(w, p);
        [0, 1, 2].map(|i| p[i] - k * w[i])
    };
    let perpendicular = |p: [f64; 3]| {
        let off = along(p);
        if norm(off) <= 1e-9 * (norm(p) + f64::MIN_POSITIVE) {
            return None;
        }
        normalize(along(normalize(off)?))
    };
    let nearest = b.clamp(w.map(|x| x * dot(w, c)));
    let far = b.farthest_from_origin();
    for u in [perpendicular(c), perpendicular(nearest)]
        .into_iter()
        .flatten()
    {
        // min of u·d over the box is −support(−u).
        if -b.support(u.map(|x| -x)) > radius + libm::fabs(dot(u, w)) * far {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn aabb(min: [f64; 3], max: [f64; 3]) -> Aabb {
        Aabb { min, max }
    }

    #[test]
    fn cone_keeps_boxes_it_touches_and_drops_far_ones() {
        let w = [0.0, 0.0, 1.0];
        let a = 30f64.to_radians();
        let c = a.cos();
        // On the axis, across the edge, behind the apex.
        assert!(cone_meets_box(
            w,
            c,
            &aabb([-0.1, -0.1, 5.0], [0.1, 0.1, 6.0])
        ));
        assert!(cone_meets_box(
            w,
            c,
            &aabb([2.0, -0.1, 4.0], [3.0, 0.1, 4.1])
        ));
        assert!(!cone_meets_box(
            w,
            c,
            &aabb([-1.0, -1.0, -3.0], [1.0, 1.0, -0.5])
        ));
        // Just outside the edge at 30°: x = tan 30° · z + 0.01 at z = 1.
        let x = a.tan() + 0.01;
        assert!(!cone_meets_box(
            w,
            c,
            &aabb([x, -0.001, 0.999], [x + 1.0, 0.001, 1.0])
        ));
        // A box holding the apex.
        assert!(cone_meets_box(w, c, &aabb([-1.0; 3], [1.0; 3])));
    }

    #[test]
    fn wide_cone_uses_the_corners() {
        let w = [0.0, 0.0, 1.0];
        let a = 120f64.to_radians();
        let c = a.cos();
        // Straight behind (angle 180°) is outside; 100° is inside.
        assert!(!cone_meets_box(
            w,
            c,
            &aabb([-0.1, -0.1, -5.0], [0.1, 0.1, -4.0])
        ));
        assert!(cone_meets_box(
            w,
            c,
            &aabb([5.0, -0.1, -1.0], [5.1, 0.1, -0.9])
        ));
    }

    #[test]
    fn cylinder_drops_boxes_beside_or_behind_it() {
        let w = [0.0, 0.0, 1.0];
        assert!(cylinder_meets_box(
            w,
            1.0,
            0.0,
            f64::INFINITY,
            &aabb([0.5, 0.5, 3.0], [2.0, 2.0, 4.0])
        ));
        assert!(!cylinder_meets_box(
            w,
            1.0,
            0.0,
            f64::INFINITY,
            &aabb([0.8, 0.8, 3.0], [2.0, 2.0, 4.0])
        ));
        assert!(!cylinder_meets_box(
            w,
            1.0,
            0.0,
            f64::INFINITY,
            &aabb([-0.5; 3], [0.5, 0.5, -0.1])
        ));
        assert!(!cylinder_meets_box(
            w,
            1.0,
            0.0,
            2.0,
            &aabb([-0.5, -0.5, 2.5], [0.5, 0.5, 3.0])
        ));
    }
}
