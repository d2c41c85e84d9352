//! The little `f64` vector work done when a light is built, and the
//! robust paths' exact offsets.

use crate::error::{finite, Error};

/// The components of a vector parameter, each checked to be finite;
/// `names` are the component names used in errors (`"location.x"`, ...).
pub(crate) fn finite3(names: [&'static str; 3], v: [f64; 3]) -> Result<[f64; 3], Error> {
    Ok([
        finite(names[0], v[0])?,
        finite(names[1], v[1])?,
        finite(names[2], v[2])?,
    ])
}

/// `a · b`.
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a − b`.
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a × b`.
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `|a|`, as `√(a · a)`.
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    libm::sqrt(dot(a, a))
}

/// The unit vector from `from` towards `to`, for any finite inputs: the
/// robust paths' [`scaled_offset`] already takes overflowing differences at
/// half scale and rescales by a power of two, so neither huge nor tiny
/// separations lose the direction. `None` if the points are equal.
pub(crate) fn unit_direction(from: [f64; 3], to: [f64; 3]) -> Option<[f64; 3]> {
    let (d, _) = scaled_offset(from, to)?;
    let len = libm::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    Some(d.map(|c| c / len))
}

/// For the robust paths: `point − location` scaled by a power of two so
/// that its largest component is in `[1, 2)`, and the integer `shift` with
/// `point − location == scaled · 2^shift`. `None` for non-finite points
/// and for the location itself.
pub(crate) fn scaled_offset(location: [f64; 3], point: [f64; 3]) -> Option<([f64; 3], i32)> {
    if !point.iter().all(|c| c.is_finite()) {
        return None;
    }
    let l = location;
    let mut d = [point[0] - l[0], point[1] - l[1], point[2] - l[2]];
    let mut shift = 0;
    if !d.iter().all(|c| c.is_finite()) {
        // Finite coordinates of opposite signs near f64::MAX: halving both
        // first is exact here (nothing this large is subnormal).
        d = [0, 1, 2].map(|i| point[i] * 0.5 - l[i] * 0.5);
        shift = 1;
    }
    let largest = d.iter().fold(0.0_f64, |m, &c| m.max(libm::fabs(c)));
    if largest == 0.0 {
        return None;
    }
    // Powers of two, so the scaling is exact (scalbn steps through the
    // subnormals correctly).
    let (_, exponent) = libm::frexp(largest);
    let d = d.map(|c| libm::scalbn(c, 1 - exponent));
    Some((d, shift + exponent - 1))
}

/// The unit vector from `point` towards `location`, or `None` at the
/// location and for non-finite points.
pub(crate) fn towards(point: [f64; 3], location: [f64; 3]) -> Option<[f64; 3]> {
    if point.iter().all(|c| c.is_finite()) {
        unit_direction(point, location)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::unit_direction;

    #[test]
    fn direction_survives_huge_and_tiny_separations() {
        let far = unit_direction([-f64::MAX, 0.0, 0.0], [f64::MAX, 0.0, 0.0]).unwrap();
        assert_eq!(far, [1.0, 0.0, 0.0]);
        let near = unit_direction([0.0; 3], [0.0, 0.0, 5e-324]).unwrap();
        assert_eq!(near, [0.0, 0.0, 1.0]);
        assert_eq!(unit_direction([1.0; 3], [1.0; 3]), None);
    }
}
