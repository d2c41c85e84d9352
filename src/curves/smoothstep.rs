//! POV-Ray's smoothstep: the cubic `p²(3 − 2p)` between two edges.

use crate::real::Real;

/// The cubic smoothstep `p²(3 − 2p)`, `p = (x − edge0)/(edge1 − edge0)`,
/// with POV-Ray's conventions at the edges.
///
/// - `x < edge0`: 0.
/// - `x >= edge1`: 1 (checked after the first rule, so equal edges give a
///   step at the edge, and reversed edges a step at `edge0`).
/// - otherwise the cubic, which rises from 0 to 1.
///
/// Never NaN: a NaN `x` or `edge0` gives 0, a NaN `edge1` gives 1. Works
/// for `f32` and `f64`.
///
/// ```
/// use spotlight::smoothstep;
/// assert_eq!(smoothstep(0.0, 1.0, 0.5), 0.5);
/// assert_eq!(smoothstep(0.0f32, 1.0, -1.0), 0.0);
/// assert_eq!(smoothstep(0.0f32, 1.0, 1.0), 1.0);
/// // Equal edges: a step.
/// assert_eq!(smoothstep(2.0, 2.0, 1.999), 0.0);
/// assert_eq!(smoothstep(2.0, 2.0, 2.0), 1.0);
/// ```
#[inline]
#[allow(clippy::neg_cmp_op_on_partial_ord)] // the negations are what route NaN
pub fn smoothstep<T: Real>(edge0: T, edge1: T, x: T) -> T {
    // Written as negated comparisons so that NaN falls into a defined case.
    if !(x >= edge0) {
        return T::ZERO;
    }
    if !(x < edge1) {
        return T::ONE;
    }
    // Here edge0 <= x < edge1, so both differences are >= 0; they can only
    // overflow for edges of opposite sign near the type's maximum, where
    // halving first keeps them finite without changing the ratio.
    let two = T::ONE + T::ONE;
    let (mut num, mut den) = (x - edge0, edge1 - edge0);
    if !(den.to_f64() <= f64::MAX) {
        num = x / two - edge0 / two;
        den = edge1 / two - edge0 / two;
    }
    let p = if den.to_f64() <= f64::MAX {
        clamp_unit(num / den)
    } else {
        // An infinite edge: the limit of p as that edge goes to infinity
        // (x is finite here, or it would have been caught above).
        let from_minus_infinity = edge0.to_f64() == f64::NEG_INFINITY;
        let to_plus_infinity = edge1.to_f64() == f64::INFINITY;
        match (from_minus_infinity, to_plus_infinity) {
            (true, true) => T::ONE / two,
            (true, false) => T::ONE,
            _ => T::ZERO,
        }
    };
    p * p * (T::from_f64(3.0) - two * p)
}

/// `p` clamped to `[0, 1]`.
#[inline(always)]
fn clamp_unit<T: Real>(p: T) -> T {
    if p < T::ZERO {
        T::ZERO
    } else if p > T::ONE {
        T::ONE
    } else {
        p
    }
}

#[cfg(test)]
mod tests {
    use super::smoothstep;

    #[test]
    fn smoothstep_is_zero_below_one_above_and_half_in_the_middle() {
        assert_eq!(smoothstep(1.0, 3.0, 0.0), 0.0);
        assert_eq!(smoothstep(1.0, 3.0, 3.0), 1.0);
        assert_eq!(smoothstep(1.0, 3.0, 2.0), 0.5);
        // p = 0.25: 0.0625 · 2.5
        assert_eq!(smoothstep(0.0, 4.0, 1.0), 0.156_25);
    }

    #[test]
    fn smoothstep_never_returns_nan() {
        let specials = [
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            f64::MAX,
            -f64::MAX,
            0.0,
            -0.0,
        ];
        for &a in &specials {
            for &b in &specials {
                for &x in &specials {
                    let s = smoothstep(a, b, x);
                    assert!((0.0..=1.0).contains(&s), "smoothstep({a}, {b}, {x}) = {s}");
                }
            }
        }
    }

    #[test]
    fn smoothstep_with_an_infinite_edge_takes_the_limit() {
        assert_eq!(smoothstep(f64::NEG_INFINITY, 0.0, -27.28), 1.0);
        assert_eq!(smoothstep(f32::NEG_INFINITY, f32::INFINITY, 0.0), 0.5);
        assert_eq!(smoothstep(0.0, f64::INFINITY, 1e300), 0.0);
    }

    #[test]
    fn smoothstep_with_huge_opposite_edges_stays_in_range() {
        let s = smoothstep(-f32::MAX, f32::MAX, 0.0);
        assert_eq!(s, 0.5);
    }
}
