//! One light of any kind, decoded from bytes, shared by the `lights`,
//! `emission` and `scene` targets: its parameters as given (exact in the
//! light's float type, widened to `f64`), the errors building it may give,
//! the light built in either width, and its independent reference
//! (`tests/common/fade.rs`).

use super::bytes::{Bytes, Float};
use crate::fade::{sub, unit, Axis, RefBeam, RefFade, Reference, Shape, Spec};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    Accuracy, CylinderLight, DCylinderLight, DLight, DPointLight, DSpotLight, Error, FadeRule,
    Kernel, Light, PointLight, SpotLight,
};

/// Which light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Spot,
    Cylinder,
    Point,
}

/// A light's parameters, as given to its builder.
#[derive(Clone, Copy, Debug)]
pub struct Params {
    pub kind: Kind,
    pub accuracy: Accuracy,
    pub rule: FadeRule,
    pub kernel: Kernel,
    pub location: [f64; 3],
    pub point_at: [f64; 3],
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
    pub fade_distance: f64,
    pub fade_power: f64,
    /// POV-Ray's `parallel` (a cylinder is parallel either way).
    pub parallel: bool,
}

impl Params {
    /// One flag byte (bits 0-1: spot, cylinder, point, spot; bit 2: the
    /// fast tier; bit 3: POV-Ray 3.7's fade rule; bits 4-6: the kernel,
    /// among this CPU's; bit 7: `parallel`), then floats of type `F`:
    /// location, point_at, radius, falloff, tightness, fade distance and
    /// power (a point light reads them all too, and uses its location,
    /// point_at and fade).
    pub fn decode<F: Float>(b: &mut Bytes) -> Self {
        let flags = b.byte();
        let kind = [Kind::Spot, Kind::Cylinder, Kind::Point, Kind::Spot][usize::from(flags & 3)];
        let accuracy = if flags & 4 == 0 {
            Accuracy::Precise
        } else {
            Accuracy::Fast
        };
        let rule = if flags & 8 == 0 {
            FadeRule::PovRay38
        } else {
            FadeRule::PovRay37
        };
        let kernels: Vec<Kernel> = Kernel::supported().collect();
        let kernel = kernels[usize::from((flags >> 4) & 7) % kernels.len()];
        Params {
            kind,
            accuracy,
            rule,
            kernel,
            location: b.point::<F>(),
            point_at: b.point::<F>(),
            radius: b.wide::<F>(),
            falloff: b.wide::<F>(),
            tightness: b.wide::<F>(),
            fade_distance: b.wide::<F>(),
            fade_power: b.wide::<F>(),
            parallel: flags & 128 != 0,
        }
    }

    /// Every error the builder may give for these parameters (it reports
    /// one of them); empty if it must build.
    pub fn allowed_errors(&self) -> Vec<Error> {
        let mut named: Vec<(&'static str, f64)> = ["location.x", "location.y", "location.z"]
            .into_iter()
            .zip(self.location)
            .chain(
                ["point_at.x", "point_at.y", "point_at.z"]
                    .into_iter()
                    .zip(self.point_at),
            )
            .collect();
        let mut non_negative = vec![
            ("fade_distance", self.fade_distance),
            ("fade_power", self.fade_power),
        ];
        if self.kind != Kind::Point {
            named.extend([("radius", self.radius), ("falloff", self.falloff)]);
            non_negative.push(("tightness", self.tightness));
        }
        let mut out: Vec<Error> = named
            .iter()
            .chain(&non_negative)
            .filter(|(_, v)| !v.is_finite())
            .map(|&(parameter, value)| Error::NonFinite { parameter, value })
            .collect();
        out.extend(
            non_negative
                .iter()
                .filter(|(_, v)| v.is_finite() && *v < 0.0)
                .map(|&(parameter, value)| Error::Negative { parameter, value }),
        );
        // A point light needs an axis only when parallel.
        if self.kind != Kind::Point || self.parallel {
            let finite = self
                .location
                .iter()
                .chain(&self.point_at)
                .all(|c| c.is_finite());
            if finite && self.location == self.point_at {
                out.push(Error::NoAxis {
                    point: self.location,
                });
            }
        }
        if self.kind == Kind::Cylinder && self.falloff.is_finite() && self.falloff <= 0.0 {
            out.push(Error::NotPositive {
                parameter: "falloff",
                value: self.falloff,
            });
        }
        out
    }

    /// Asserts that `built` is what [`allowed_errors`](Self::allowed_errors)
    /// says, and that an error's message names its parameter and value;
    /// the light if it built.
    pub fn expect_built<L>(&self, built: Result<L, Error>) -> Option<L> {
        let allowed = self.allowed_errors();
        match built {
            Ok(light) => {
                assert!(
                    allowed.is_empty(),
                    "{self:?}: built, but must fail with one of {allowed:?}"
                );
                Some(light)
            }
            Err(e) => {
                assert!(
                    allowed.contains(&e),
                    "{self:?}: {e:?} is not one of {allowed:?}"
                );
                let text = e.to_string();
                if let Error::NonFinite { parameter, value }
                | Error::Negative { parameter, value }
                | Error::NotPositive { parameter, value } = e
                {
                    assert!(
                        text.contains(parameter) && text.contains(&value.to_string()),
                        "{text}"
                    );
                }
                None
            }
        }
    }

    /// The independent reference for these parameters (which must have
    /// built). A spot's angles are reduced modulo 360° first (exact, and
    /// the cosine's period), as the reference's `to_radians` would lose
    /// them beyond about `1e16`.
    pub fn reference(&self) -> Reference {
        if self.parallel && self.kind != Kind::Cylinder {
            return Reference::Beam(RefBeam {
                location: self.location,
                axis: unit(sub(self.point_at, self.location)),
                two_sided: self.kind == Kind::Point,
                fade: RefFade::new(self.fade_distance, self.fade_power, self.rule),
            });
        }
        let axis = |reduce: bool| {
            let r = |x: f64| if reduce { x % 360.0 } else { x };
            Axis {
                radius: r(self.radius),
                falloff: r(self.falloff),
                tightness: self.tightness,
            }
        };
        let shape = match self.kind {
            Kind::Spot => Shape::Spot(axis(true)),
            Kind::Cylinder => Shape::Cylinder(axis(false)),
            Kind::Point => Shape::Point,
        };
        Spec {
            shape,
            location: self.location,
            point_at: self.point_at,
            fade_distance: self.fade_distance,
            fade_power: self.fade_power,
            rule: self.rule,
            accuracy: self.accuracy,
        }
        .reference()
    }

    /// The largest attenuation the light's documentation allows: 1
    /// without fade, 2 with the classic fade, `2^64` with the inverse
    /// power.
    pub fn bound(&self) -> f64 {
        let spec = Spec {
            shape: Shape::Point,
            location: self.location,
            point_at: self.point_at,
            fade_distance: self.fade_distance,
            fade_power: self.fade_power,
            rule: self.rule,
            accuracy: self.accuracy,
        };
        spec.bound()
    }
}

/// The builder of `$Light` with the parameters' shape, fade, tier and
/// kernel, built into the set's light enum.
macro_rules! build {
    ($p:expr, $F:ty, $V:ident, $Spot:ident, $Cyl:ident, $Point:ident) => {{
        let p: &Params = $p;
        let v = |c: [f64; 3]| $V::from_array(c.map(|x| x as $F));
        let (l, at) = (v(p.location), v(p.point_at));
        macro_rules! finish {
            ($builder:expr) => {
                $builder
                    .fade(p.fade_distance as $F, p.fade_power as $F)
                    .fade_rule(p.rule)
                    .accuracy(p.accuracy)
                    .kernel(p.kernel)
                    .parallel(p.parallel)
                    .build()
                    .map(Into::into)
            };
        }
        match p.kind {
            Kind::Spot => finish!($Spot::builder(l, at)
                .radius(p.radius as $F)
                .falloff(p.falloff as $F)
                .tightness(p.tightness as $F)),
            Kind::Cylinder => finish!($Cyl::builder(l, at)
                .radius(p.radius as $F)
                .falloff(p.falloff as $F)
                .tightness(p.tightness as $F)),
            Kind::Point => finish!($Point::builder(l).point_at(at)),
        }
    }};
}

impl Params {
    /// The `f32` light (the parameters must have been decoded as `f32`).
    pub fn build32(&self) -> Result<Light, Error> {
        build!(self, f32, Vec3, SpotLight, CylinderLight, PointLight)
    }

    /// The `f64` light.
    pub fn build64(&self) -> Result<DLight, Error> {
        build!(self, f64, DVec3, DSpotLight, DCylinderLight, DPointLight)
    }
}

/// Whether every coordinate is 0 or of a magnitude in `[2^-40, 2^40]`:
/// geometry where the `f64` references compute offsets, norms and angles
/// without overflow, underflow or cancellation beyond their bounds.
pub fn moderate(coords: &[f64]) -> bool {
    const LO: f64 = 1.0 / (1u64 << 40) as f64;
    const HI: f64 = (1u64 << 40) as f64;
    coords
        .iter()
        .all(|c| *c == 0.0 || (LO..=HI).contains(&c.abs()))
}
