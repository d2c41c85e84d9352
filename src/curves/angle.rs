//! Cosines and versines of angles given in degrees, in `f64`, once per
//! light.
//!
//! The versine `1 − cos θ = 2 sin²(θ/2)` is the quantity the kernels work
//! in: it keeps its relative precision for narrow cones, where `cos θ`
//! rounds to 1 (in `f32`, every angle under 0.02° has `cos θ == 1`).

use core::f64::consts::PI;

/// `cos` and versine `1 − cos` of `degrees`.
///
/// The angle is reduced exactly in degrees first (`fmod` is exact, and so
/// are the reflections by Sterbenz's lemma), so 90° gives a cosine of
/// exactly 0 and 180° exactly −1, as the maths says, where
/// `cos(90.0_f64.to_radians())` is 6e-17. Cosine is even, so negative angles
/// give what their absolute values give: POV-Ray renders them that way too.
pub(crate) fn cos_and_versine_deg(degrees: f64) -> (f64, f64) {
    let mut r = libm::fmod(libm::fabs(degrees), 360.0);
    if r > 180.0 {
        r = 360.0 - r;
    }
    // r in [0, 180]. Up to 45° the versine is computed from the half angle
    // (no cancellation); beyond, 1 − cos has none either.
    if r <= 45.0 {
        let s = libm::sin((r * 0.5).to_radians_exact());
        (libm::cos(r.to_radians_exact()), 2.0 * s * s)
    } else if r <= 90.0 {
        // cos <= cos 45°, so 1 − cos has no cancellation; and 90° gives
        // exactly 0 and 1.
        let cos = libm::sin((90.0 - r).to_radians_exact());
        (cos, 1.0 - cos)
    } else {
        let cos = -libm::cos((180.0 - r).to_radians_exact());
        (cos, 1.0 - cos)
    }
}

/// `sin²` of `degrees`, for angles in `[0, 90]` after the same reduction.
pub(crate) fn sin_squared_deg(degrees: f64) -> f64 {
    let (cos, versine) = cos_and_versine_deg(degrees);
    // sin² = (1 − cos)(1 + cos), without cancellation near 0°.
    versine * (1.0 + cos)
}

trait ToRadians {
    fn to_radians_exact(self) -> f64;
}

impl ToRadians for f64 {
    /// Degrees to radians, one rounding.
    #[inline]
    fn to_radians_exact(self) -> f64 {
        self * (PI / 180.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn right_angle_has_zero_cosine_and_unit_versine() {
        assert_eq!(cos_and_versine_deg(90.0), (0.0, 1.0));
        assert_eq!(cos_and_versine_deg(-90.0), (0.0, 1.0));
        assert_eq!(cos_and_versine_deg(270.0), (0.0, 1.0));
    }

    #[test]
    fn straight_angle_has_cosine_minus_one() {
        assert_eq!(cos_and_versine_deg(180.0), (-1.0, 2.0));
    }

    #[test]
    fn negative_angles_match_positive_ones() {
        for deg in [0.001, 10.0, 45.0, 89.0, 135.0, 400.0] {
            assert_eq!(cos_and_versine_deg(-deg), cos_and_versine_deg(deg));
        }
    }

    #[test]
    fn versine_keeps_relative_precision_for_tiny_angles() {
        // 1 − cos(x) ≈ x²/2 − x⁴/24 for x = 1e-5 degrees.
        let x = 1e-5_f64.to_radians();
        let expected = x * x / 2.0 - x.powi(4) / 24.0;
        let (_, v) = cos_and_versine_deg(1e-5);
        assert!(
            ((v - expected) / expected).abs() < 1e-15,
            "{v} vs {expected}"
        );
    }

    #[test]
    fn cosine_matches_libm_away_from_special_angles() {
        for deg in [1.0, 17.5, 30.0, 44.0, 46.0, 60.0, 89.5, 100.0, 170.0] {
            let (c, v) = cos_and_versine_deg(deg);
            let reference = libm::cos(deg.to_radians());
            assert!((c - reference).abs() < 1e-15, "{deg}: {c} vs {reference}");
            assert!((v - (1.0 - reference)).abs() < 1e-15);
        }
    }
}
