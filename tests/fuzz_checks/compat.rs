//! The `compat` target: any of the eleven renderer profiles of
//! `spotlight::compat`, `f32` or `f64`, with any parameters, either tier
//! and any kernel this CPU runs, evaluated at any points; now and then
//! (the inputs whose byte sum is [`FIT_SUM`], one in 256) fitted to and
//! from POV-Ray with `from_pov` and
//! `to_pov`, which take a fraction of a second each; and `FadeMatch` of
//! any two floats.
//!
//! It asserts what the types document:
//!
//! - `new` fails only for a non-finite position or parameter
//!   ([`Error::NonFinite`], naming one that is), `point_at == location`
//!   ([`Error::NoAxis`]) or a range error of its own parameters
//!   (`OutOfRange`, `NotPositive`, `Negative`, naming one with its value),
//!   whichever it checks first; never `NonFinite` when all are finite;
//! - every value (scalar, batch, points, parallel) is finite and not
//!   negative, exactly 0 at the location and for non-finite points, and
//!   within the tier's bound of the independent transcription of
//!   `tests/common/compat.rs` at moderate geometry away from the cone's
//!   jumps; `light_direction` is a unit vector or, at the location and for
//!   non-finite points, zero;
//! - a fit returns a light (no panic) with finite errors, `rms ≤ max`;
//! - `FadeMatch::new` is `Some` exactly for two finite positive values,
//!   keeping the exponent, with no NaN.
//!
//! Input: a flags byte (bit 0: `f64`; bit 1: the fast tier; bits 2-5: the
//! kernel), a profile byte, location, point_at,
//! four parameters (the profile takes the first two to four), a byte
//! giving glTF's range or none, then a point count and the points.

use super::bytes::Bytes;
use super::light::moderate;
use crate::common::{tier32, tier64};
use crate::compat_ref::{Params, RefLight};
use spotlight::compat::*;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{Accuracy, Attenuation, DSpotLight, Error, Kernel, SpotLight};

/// The most points an input gives (before the near ones and the location).
const MAX_POINTS: usize = 32;
/// The wrapping byte sum of the inputs that are also fitted: one input in
/// 256, on a property of the whole input that libFuzzer's comparison
/// tracing cannot steer towards (as it did a byte of its own, spending
/// most of a campaign on fits, at 60 inputs a second).
const FIT_SUM: u8 = 0xA5;
/// How far from 1 a light direction's length may be.
const UNIT_F32: f64 = 2e-6;
const UNIT_F64: f64 = 4e-15;

/// The target's body: see the module documentation.
pub fn check(data: &[u8]) {
    let fit = data.iter().fold(0u8, |sum, &x| sum.wrapping_add(x)) == FIT_SUM;
    let mut b = Bytes::new(data);
    let flags = b.byte();
    let accuracy = if flags & 2 == 0 {
        Accuracy::Precise
    } else {
        Accuracy::Fast
    };
    let kernels: Vec<Kernel> = Kernel::supported().collect();
    let kernel = kernels[usize::from(flags >> 2) % kernels.len()];
    if flags & 1 == 0 {
        check_f32(&mut b, accuracy, kernel, fit);
    } else {
        check_f64(&mut b, accuracy, kernel, fit);
    }
}

/// The profile's parameters from four floats and a byte, with their names
/// as the constructors' errors give them.
fn params(
    profile: usize,
    [a, b, c, d]: [f64; 4],
    range: bool,
) -> (Params, Vec<(&'static str, f64)>) {
    match profile {
        0 => (
            Params::Mitsuba {
                cutoff_angle: a,
                beam_width: b,
            },
            vec![("cutoff_angle", a), ("beam_width", b)],
        ),
        1 => (
            Params::Cycles {
                spot_size: a,
                spot_blend: b,
            },
            vec![("spot_size", a), ("spot_blend", b)],
        ),
        2 => (
            Params::LuxCore {
                cone_angle: a,
                cone_delta_angle: b,
            },
            vec![("cone_angle", a), ("cone_delta_angle", b)],
        ),
        3 => (
            Params::Pbrt {
                cone_angle: a,
                cone_delta_angle: b,
            },
            vec![("cone_angle", a), ("cone_delta_angle", b)],
        ),
        4 => (
            Params::Pbrt3 {
                cone_angle: a,
                cone_delta_angle: b,
            },
            vec![("cone_angle", a), ("cone_delta_angle", b)],
        ),
        5 => {
            let mut names = vec![("inner_cone_angle", a), ("outer_cone_angle", b)];
            if range {
                names.push(("range", c));
            }
            (
                Params::Gltf {
                    inner_cone_angle: a,
                    outer_cone_angle: b,
                    range: range.then_some(c),
                },
                names,
            )
        }
        6 => (
            Params::Three {
                angle: a,
                penumbra: b,
                decay: c,
                distance: d,
            },
            vec![("angle", a), ("penumbra", b), ("decay", c), ("distance", d)],
        ),
        7 => (
            Params::Filament {
                inner: a,
                outer: b,
                falloff: c,
            },
            vec![("inner", a), ("outer", b), ("falloff", c)],
        ),
        8 => (
            Params::Bevy {
                inner_angle: a,
                outer_angle: b,
                range: c,
            },
            vec![("inner_angle", a), ("outer_angle", b), ("range", c)],
        ),
        9 => (
            Params::Unreal {
                inner_cone_angle: a,
                outer_cone_angle: b,
                attenuation_radius: c,
            },
            vec![
                ("inner_cone_angle", a),
                ("outer_cone_angle", b),
                ("attenuation_radius", c),
            ],
        ),
        _ => (
            Params::Godot {
                spot_angle: a,
                spot_attenuation: b,
                range: c,
                attenuation: d,
            },
            vec![
                ("spot_angle", a),
                ("spot_attenuation", b),
                ("range", c),
                ("attenuation", d),
            ],
        ),
    }
}

/// `new`'s result as [`new`](check)'s documentation allows it.
fn check_error(e: &Error, location: [f64; 3], point_at: [f64; 3], named: &[(&'static str, f64)]) {
    let positions: Vec<(&'static str, f64)> = ["location.x", "location.y", "location.z"]
        .into_iter()
        .zip(location)
        .chain(
            ["point_at.x", "point_at.y", "point_at.z"]
                .into_iter()
                .zip(point_at),
        )
        .collect();
    let all: Vec<(&'static str, f64)> = positions.iter().chain(named).copied().collect();
    let context = || format!("{e:?} for {all:?}");
    match *e {
        Error::NonFinite { parameter, value } => {
            assert!(!value.is_finite(), "{}", context());
            assert!(
                all.iter()
                    .any(|&(n, v)| n == parameter && v.to_bits() == value.to_bits()),
                "{}",
                context()
            );
        }
        Error::NoAxis { point } => {
            let placed = location.iter().chain(&point_at).all(|c| c.is_finite());
            assert!(
                placed && location == point_at && point == location,
                "{}",
                context()
            );
        }
        Error::OutOfRange {
            parameter, value, ..
        }
        | Error::NotPositive { parameter, value }
        | Error::Negative { parameter, value } => {
            assert!(
                named
                    .iter()
                    .any(|&(n, v)| n == parameter && v.to_bits() == value.to_bits()),
                "{}",
                context()
            );
        }
        _ => panic!("{}: not an error `new` documents", context()),
    }
    let text = e.to_string();
    if let Error::NonFinite { parameter, .. }
    | Error::OutOfRange { parameter, .. }
    | Error::NotPositive { parameter, .. }
    | Error::Negative { parameter, .. } = *e
    {
        assert!(text.contains(parameter), "{text}");
    }
}

/// `FadeMatch::new(distance, power)`.
fn check_fade_match(distance: f64, power: f64) {
    let usable = |x: f64| x.is_finite() && x > 0.0;
    let m = FadeMatch::new(distance, power);
    assert_eq!(
        m.is_some(),
        usable(distance) && usable(power),
        "FadeMatch::new({distance}, {power}): {m:?}"
    );
    if let Some(m) = m {
        assert_eq!(m.exponent, power);
        assert!(
            m.intensity >= 0.0 && m.within_one_percent_beyond >= 0.0,
            "{m:?}"
        );
    }
}

/// A fit's errors.
fn check_fitted(max_error: f64, rms_error: f64, what: &str) {
    assert!(
        max_error.is_finite() && rms_error.is_finite(),
        "{what}: max {max_error}, rms {rms_error}"
    );
    assert!(
        0.0 <= rms_error && rms_error <= max_error * (1.0 + 1e-12) + 1e-300,
        "{what}: max {max_error}, rms {rms_error}"
    );
}

/// `$T::new(l, p, …)` for the profile's parameters, boxed with its tier
/// and kernel, and its fits (`$fit`: whether to run them).
macro_rules! build {
    ($F:ident, $V:ident, $Pov:ident, $params:expr, $l:expr, $p:expr, $accuracy:expr, $kernel:expr, $fit:expr,
     $Mitsuba:ident, $Cycles:ident, $LuxCore:ident, $Pbrt:ident, $Pbrt3:ident, $Gltf:ident,
     $Three:ident, $Filament:ident, $Bevy:ident, $Unreal:ident, $Godot:ident) => {{
        let (l, p, fit) = ($l, $p, $fit);
        macro_rules! boxed {
            ($T:ident, $light:expr) => {
                $light.map(|light| {
                    let light = light
                        .with_accuracy($accuracy)
                        .with_kernel($kernel)
                        .expect("a supported kernel");
                    if fit {
                        let there = light.to_pov();
                        check_fitted(there.max_error, there.rms_error, "to_pov");
                        let back = $Pov::new(
                            l,
                            p,
                            there.light.radius(),
                            there.light.falloff(),
                            there.light.tightness(),
                        );
                        if let Ok(pov) = back {
                            let again = $T::from_pov(&pov);
                            check_fitted(again.max_error, again.rms_error, "from_pov");
                        }
                    }
                    Box::new(light) as Box<dyn ParLight<$F, $V>>
                })
            };
        }
        match $params {
            Params::Mitsuba {
                cutoff_angle: a,
                beam_width: b,
            } => boxed!($Mitsuba, $Mitsuba::new(l, p, a as $F, b as $F)),
            Params::Cycles {
                spot_size: a,
                spot_blend: b,
            } => boxed!($Cycles, $Cycles::new(l, p, a as $F, b as $F)),
            Params::LuxCore {
                cone_angle: a,
                cone_delta_angle: b,
            } => boxed!($LuxCore, $LuxCore::new(l, p, a as $F, b as $F)),
            Params::Pbrt {
                cone_angle: a,
                cone_delta_angle: b,
            } => boxed!($Pbrt, $Pbrt::new(l, p, a as $F, b as $F)),
            Params::Pbrt3 {
                cone_angle: a,
                cone_delta_angle: b,
            } => boxed!($Pbrt3, $Pbrt3::new(l, p, a as $F, b as $F)),
            Params::Gltf {
                inner_cone_angle: a,
                outer_cone_angle: b,
                range,
            } => {
                boxed!(
                    $Gltf,
                    $Gltf::new(l, p, a as $F, b as $F, range.map(|r| r as $F))
                )
            }
            Params::Three {
                angle: a,
                penumbra: b,
                decay: c,
                distance: d,
            } => {
                boxed!(
                    $Three,
                    $Three::new(l, p, a as $F, b as $F, c as $F, d as $F)
                )
            }
            Params::Filament {
                inner: a,
                outer: b,
                falloff: c,
            } => boxed!($Filament, $Filament::new(l, p, a as $F, b as $F, c as $F)),
            Params::Bevy {
                inner_angle: a,
                outer_angle: b,
                range: c,
            } => boxed!($Bevy, $Bevy::new(l, p, a as $F, b as $F, c as $F)),
            Params::Unreal {
                inner_cone_angle: a,
                outer_cone_angle: b,
                attenuation_radius: c,
            } => {
                boxed!($Unreal, $Unreal::new(l, p, a as $F, b as $F, c as $F))
            }
            Params::Godot {
                spot_angle: a,
                spot_attenuation: b,
                range: c,
                attenuation: d,
            } => {
                boxed!(
                    $Godot,
                    $Godot::new(l, p, a as $F, b as $F, c as $F, d as $F)
                )
            }
        }
    }};
}

/// A compat light's evaluation methods, `par_intensity_batch` included.
pub trait ParLight<F, V>: Attenuation<Real = F, Point = V> {
    /// `par_intensity_batch` (feature `rayon`), else `intensity_batch`.
    fn par(&self, xs: &[F], ys: &[F], zs: &[F], out: &mut [F]) -> Result<(), Error>;
}

macro_rules! par_light {
    ($(($T:ident, $D:ident, $_renderer:literal)),*) => {$(
        impl ParLight<f32, Vec3> for $T {
            fn par(&self, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) -> Result<(), Error> {
                #[cfg(feature = "rayon")]
                return self.par_intensity_batch(xs, ys, zs, out);
                #[cfg(not(feature = "rayon"))]
                return self.intensity_batch(xs, ys, zs, out);
            }
        }
        impl ParLight<f64, DVec3> for $D {
            fn par(&self, xs: &[f64], ys: &[f64], zs: &[f64], out: &mut [f64]) -> Result<(), Error> {
                #[cfg(feature = "rayon")]
                return self.par_intensity_batch(xs, ys, zs, out);
                #[cfg(not(feature = "rayon"))]
                return self.intensity_batch(xs, ys, zs, out);
            }
        }
    )*};
}

compat_types!(par_light!());

macro_rules! width {
    ($name:ident, $F:ident, $V:ident, $Pov:ident, $tier:ident, $unit:expr, $($T:ident),*) => {
        fn $name(b: &mut Bytes, accuracy: Accuracy, kernel: Kernel, fit: bool) {
            let profile = b.below(11);
            let location = b.point::<$F>();
            let point_at = b.point::<$F>();
            let floats: [f64; 4] = core::array::from_fn(|_| b.wide::<$F>());
            let (params, named) = params(profile, floats, b.byte() & 1 == 1);
            check_fade_match(floats[2], floats[3]);
            let v = |q: [f64; 3]| $V::from_array(q.map(|x| x as $F));
            let built = build!($F, $V, $Pov, params, v(location), v(point_at), accuracy, kernel, fit, $($T),*);
            let light = match built {
                Ok(light) => light,
                Err(e) => {
                    check_error(&e, location, point_at, &named);
                    return;
                }
            };
            assert!(location.iter().chain(&point_at).chain(named.iter().map(|(_, v)| v)).all(|c| c.is_finite()), "built from {params:?}");

            let points = super::lights::points::<$F>(b, location, MAX_POINTS);
            let vs: Vec<$V> = points.iter().map(|&q| v(q)).collect();
            let soa: [Vec<$F>; 3] = core::array::from_fn(|k| vs.iter().map(|q| q.to_array()[k]).collect());
            let mut batch = vec![0.0; vs.len()];
            light.intensity_batch(&soa[0], &soa[1], &soa[2], &mut batch).unwrap();
            let mut via_points = vec![0.0; vs.len()];
            light.intensity_points(&vs, &mut via_points).unwrap();
            let mut par = vec![-1.0; vs.len()];
            light.par(&soa[0], &soa[1], &soa[2], &mut par).unwrap();
            let reference = RefLight::new(location, point_at, params);
            let tier = $tier(accuracy);
            let moderate_light = moderate(&location) && moderate(&point_at);
            for (i, &q) in points.iter().enumerate() {
                assert_eq!(par[i].to_bits(), batch[i].to_bits(), "par {params:?} at {q:?}");
                let finite = q.iter().all(|c| c.is_finite());
                let exact = reference.at_point(q);
                let tol = reference.tolerance(&exact, &tier);
                let compare = moderate_light && moderate(&q) && !reference.at_jump(exact.theta, &tier)
                    && exact.value.is_finite() && tol.is_finite();
                for (what, got) in [("scalar", light.intensity(vs[i])), ("batch", batch[i]), ("points", via_points[i])] {
                    let got = f64::from(got);
                    let context = || format!("{what} {params:?} {accuracy:?} {kernel:?} at {q:?}, light {location:?} → {point_at:?}: {got}");
                    assert!(got.is_finite() && got >= 0.0, "{}", context());
                    if !finite || q == location {
                        assert_eq!(got, 0.0, "{}", context());
                    } else if compare {
                        assert!((got - exact.value).abs() <= tol, "{}: exact {:?}, tolerance {tol}", context(), exact);
                    }
                }
                let d = light.light_direction(vs[i]).to_array().map(f64::from);
                let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                if !finite || q == location {
                    assert_eq!(len, 0.0, "light_direction {params:?} at {q:?}: {d:?}");
                } else {
                    assert!((len - 1.0).abs() <= $unit, "light_direction {params:?} at {q:?}: {d:?}");
                }
            }
        }
    };
}

macro_rules! widths {
    ($(($T:ident, $D:ident, $_renderer:literal)),*) => {
        width!(check_f32, f32, Vec3, SpotLight, tier32, UNIT_F32, $($T),*);
        width!(check_f64, f64, DVec3, DSpotLight, tier64, UNIT_F64, $($D),*);
    };
}

compat_types!(widths!());
