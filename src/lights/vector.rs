//! The little `f64` vector work done when a light is built.

use crate::batch::kernel::scaled_offset;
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

/// The unit vector from `from` towards `to`, for any finite inputs: the
/// robust paths' [`scaled_offset`] already takes overflowing differences at
/// half scale and rescales by a power of two, so neither huge nor tiny
/// separations lose the direction. `None` if the points are equal.
pub(crate) fn unit_direction(from: [f64; 3], to: [f64; 3]) -> Option<[f64; 3]> {
    let (d, _) = scaled_offset(from, to)?;
    let len = libm::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    Some(d.map(|c| c / len))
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
