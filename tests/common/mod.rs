//! The independent reference: POV-Ray's spotlight formula in `f64`, in
//! versine form, written from SEMANTICS.md without any of the crate's code,
//! and the tolerance definition of the accuracy tiers.
#![allow(dead_code)]

use spotlight::Accuracy;

/// A spotlight's exact attenuation as a function of the angle θ (radians)
/// from its axis.
#[derive(Clone, Copy, Debug)]
pub struct RefSpot {
    pub location: [f64; 3],
    pub axis: [f64; 3],
    pub radius_deg: f64,
    pub falloff_deg: f64,
    pub tightness: f64,
}

fn versine(theta: f64) -> f64 {
    let s = (theta * 0.5).sin();
    2.0 * s * s
}

impl RefSpot {
    pub fn new(
        location: [f64; 3],
        point_at: [f64; 3],
        radius_deg: f64,
        falloff_deg: f64,
        tightness: f64,
    ) -> Self {
        let d = [
            point_at[0] - location[0],
            point_at[1] - location[1],
            point_at[2] - location[2],
        ];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        RefSpot {
            location,
            axis: d.map(|c| c / len),
            radius_deg,
            falloff_deg,
            tightness,
        }
    }

    /// The angle between the axis and the direction to `point`, via atan2
    /// of |d × a| and d · a (accurate at every angle).
    pub fn angle(&self, point: [f64; 3]) -> f64 {
        let l = self.location;
        let a = self.axis;
        let d = [point[0] - l[0], point[1] - l[1], point[2] - l[2]];
        let k = d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
        let c = [
            d[1] * a[2] - d[2] * a[1],
            d[2] * a[0] - d[0] * a[2],
            d[0] * a[1] - d[1] * a[0],
        ];
        let s = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        s.atan2(k)
    }

    /// POV-Ray's attenuation at angle θ in [0, π].
    pub fn at_angle(&self, theta: f64) -> f64 {
        let theta = theta.abs();
        if theta >= std::f64::consts::FRAC_PI_2 {
            return 0.0;
        }
        let v = versine(theta);
        let cos = 1.0 - v;
        let mut a = if self.tightness == 0.0 {
            1.0
        } else {
            // (1 − v)^t via ln_1p: exact to f64 rounding even near the axis.
            (self.tightness * (-v).ln_1p()).exp()
        };
        let r = self.radius_deg.abs().to_radians();
        let f = self.falloff_deg.abs().to_radians();
        let cos_r = r.cos();
        if cos_r > 1e-15 {
            let (vr, vf) = (versine(r), versine(f));
            // S(cos θ), applied when cos θ < cos r, i.e. v > vr.
            if v > vr {
                if v > vf || vf <= vr {
                    a = 0.0;
                } else {
                    let p = (vf - v) / (vf - vr);
                    a *= p * p * (3.0 - 2.0 * p);
                }
            }
        }
        let _ = cos;
        a
    }

    pub fn at_point(&self, point: [f64; 3]) -> f64 {
        let l = self.location;
        if point == l {
            return 0.0;
        }
        self.at_angle(self.angle(point))
    }

    /// The largest change of the exact attenuation when θ moves by up to δ
    /// either way. The attenuation is monotone in θ on [0, π], so the
    /// extremes are at the ends of the interval.
    pub fn spread(&self, theta: f64, delta: f64) -> f64 {
        let here = self.at_angle(theta);
        let inner = self.at_angle((theta - delta).max(0.0));
        let outer = self.at_angle((theta + delta).min(std::f64::consts::PI));
        (inner - here).abs().max((here - outer).abs())
    }
}

/// The tiers' tolerance parameters: absolute error, relative and absolute
/// angle slack.
#[derive(Clone, Copy, Debug)]
pub struct Tier {
    pub abs: f64,
    pub angle_rel: f64,
    pub angle_abs: f64,
}

pub const F32_PRECISE: Tier = Tier {
    abs: 9.5367431640625e-7,
    angle_rel: 9.5367431640625e-7,
    angle_abs: 2.384185791015625e-7,
};
pub const F32_FAST: Tier = Tier {
    abs: 2.44140625e-4,
    angle_rel: 1.52587890625e-5,
    angle_abs: 3.814697265625e-6,
};
pub const F64_PRECISE: Tier = Tier {
    abs: 5.684341886080802e-14,
    angle_rel: 5.684341886080802e-14,
    angle_abs: 1.4210854715202004e-14,
};

/// The `f64` lights' Fast tier is held to the `f32` Precise bound (issue 3).
pub const F64_FAST: Tier = F32_PRECISE;

/// Both tiers, Precise first.
pub const TIERS: [Accuracy; 2] = [Accuracy::Precise, Accuracy::Fast];

/// The tier's name, as the SUMMARY lines print it.
pub fn tier_name(accuracy: Accuracy) -> &'static str {
    match accuracy {
        Accuracy::Precise => "Precise",
        Accuracy::Fast => "Fast",
    }
}

/// The bound an `f32` light at `accuracy` is held to.
pub fn tier32(accuracy: Accuracy) -> Tier {
    match accuracy {
        Accuracy::Precise => F32_PRECISE,
        Accuracy::Fast => F32_FAST,
    }
}

/// The bound an `f64` light at `accuracy` is held to.
pub fn tier64(accuracy: Accuracy) -> Tier {
    match accuracy {
        Accuracy::Precise => F64_PRECISE,
        Accuracy::Fast => F64_FAST,
    }
}

impl Tier {
    pub fn tolerance(&self, spot: &RefSpot, theta: f64) -> f64 {
        self.abs + spot.spread(theta, theta * self.angle_rel + self.angle_abs)
    }
}
