//! The `area` target: an [`AreaLight`] over any light of the six types
//! (its parameters as in [`Params`]), with any axes, sizes, `circular`,
//! `orient`, `area_illumination` and `adaptive`, evaluated at any points,
//! normals and jitters through `intensity(_jittered)`, `intensity_batch`,
//! `shade(_jittered)`, `lightlet`, `shadow` and `shadow_ray`.
//!
//! It asserts what `AreaLight` documents:
//!
//! - `AreaLight::new` fails exactly for a size of 0 (`NotPositive`), a
//!   size above 1024 (`OutOfRange`), a non-finite axis component
//!   (`NonFinite`, naming it) or axes so long that a lightlet would
//!   overflow the float type (`NonFinite` naming `axis1`); `circular` and
//!   `orient` fail exactly for a size below 2;
//! - every value is finite: `intensity` and `shade` in `[0, bound]` (the
//!   light's bound, see [`Params::bound`]), every lightlet position and
//!   shadow ray finite, `shadow` in `[0, 1]` for filters in `[0, 1]`;
//! - without `area_illumination`, `intensity` is the light's own, bit for
//!   bit; `intensity_batch` is `intensity` within the light's own
//!   agreement of batch and scalar calls (`2^-20` of the bound, Precise;
//!   `2^-12` Fast);
//! - `shadow` asks for at most `size1 · size2` lightlets, each one of the
//!   grid's positions for that point, and for none where the light is
//!   dark at the point without `area_illumination`.
//!
//! Input: a width byte (bit 0: `f64`), the light's [`Params`], the two
//! axes, two size bytes (`byte % 12`, or 1025 for 255), a flags byte
//! (bit 0 circular, 1 orient, 2 area_illumination), an adaptive byte, a
//! count byte and that many (point, normal, jitter, filter byte) probes.

use super::bytes::Bytes;
use super::light::Params;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{AreaLight, AreaSource, DLight, Error, Light, Real};

/// The most probes an input gives.
const MAX_PROBES: usize = 12;

/// The target's body: see the module documentation.
pub fn check(data: &[u8]) {
    let mut b = Bytes::new(data);
    if b.byte() & 1 == 0 {
        check_f32(&mut b);
    } else {
        check_f64(&mut b);
    }
}

/// A size from a byte: small grids, 0 among them, and one past the limit.
fn size(byte: u8) -> u32 {
    if byte == 255 {
        1025
    } else {
        u32::from(byte % 12)
    }
}

/// The errors `AreaLight::new` may give for these axes and sizes (empty if
/// it must build), and whether it may, and must, refuse them as
/// overflowing the float type: the crate's test is `|c| + 2(|a1| + |a2|)`
/// rounded to the type, for each centre coordinate `c`; this one allows
/// a factor 2 either way.
fn allowed(
    axis1: [f64; 3],
    axis2: [f64; 3],
    s1: u32,
    s2: u32,
    largest: f64,
    centre: [f64; 3],
) -> (Vec<Error>, bool, bool) {
    let mut out = Vec::new();
    for (name, axis) in [
        (["axis1.x", "axis1.y", "axis1.z"], axis1),
        (["axis2.x", "axis2.y", "axis2.z"], axis2),
    ] {
        for (parameter, value) in name.into_iter().zip(axis) {
            if !value.is_finite() {
                out.push(Error::NonFinite { parameter, value });
            }
        }
    }
    for (parameter, s) in [("size1", s1), ("size2", s2)] {
        if s == 0 {
            out.push(Error::NotPositive {
                parameter,
                value: 0.0,
            });
        }
        if s > 1024 {
            out.push(Error::OutOfRange {
                parameter,
                value: f64::from(s),
                range: "[1, 1024]",
            });
        }
    }
    let len = |a: [f64; 3]| (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let far = centre.iter().map(|c| c.abs()).fold(0.0, f64::max) + 2.0 * (len(axis1) + len(axis2));
    let finite = out.iter().all(|e| !matches!(e, Error::NonFinite { .. }));
    (
        out,
        finite && far >= largest / 2.0,
        finite && !(far <= largest * 2.0),
    )
}

/// Everything after the light: see the module documentation. `v` makes a
/// point of the light's type from `f64` (rounding), `xyz` reads one back,
/// `largest` is the float type's largest value.
fn probe<L: AreaSource>(
    p: &Params,
    light: L,
    b: &mut Bytes,
    v: impl Fn([f64; 3]) -> L::Point,
    xyz: impl Fn(L::Point) -> [f64; 3],
    largest: f64,
    float: impl Fn(&mut Bytes) -> L::Real,
) where
    L::Point: PartialEq + core::fmt::Debug,
{
    let (axis1, axis2) = (read_point(b, &float), read_point(b, &float));
    let (s1, s2) = (size(b.byte()), size(b.byte()));
    let flags = b.byte();
    let adaptive = u32::from(b.byte() % 8);
    let built = AreaLight::new(light.clone(), v(axis1), v(axis2), s1, s2);
    let (allowed, may_overflow, must_overflow) = allowed(axis1, axis2, s1, s2, largest, p.location);
    let what = || format!("{p:?} axes {axis1:?} {axis2:?}, sizes {s1} x {s2}");
    let area = match built {
        Ok(area) => {
            assert!(
                allowed.is_empty() && !must_overflow,
                "{}: built, allowed {allowed:?}",
                what()
            );
            area
        }
        Err(e) => {
            let overflow = matches!(
                e,
                Error::NonFinite {
                    parameter: "axis1",
                    ..
                }
            ) && may_overflow;
            assert!(
                allowed.contains(&e) || overflow,
                "{}: {e:?} not in {allowed:?}",
                what()
            );
            return;
        }
    };
    let wants_circle = flags & 3 != 0;
    let narrow = s1 < 2 || s2 < 2;
    let area = match (flags & 1 != 0, flags & 2 != 0) {
        (false, false) => Ok(area),
        (true, false) => area.circular(true),
        (_, true) => area.orient(true),
    };
    let area = match area {
        Ok(area) => {
            assert!(!(wants_circle && narrow), "circular with sizes {s1} x {s2}");
            area
        }
        Err(e) => {
            assert!(
                wants_circle && narrow && matches!(e, Error::OutOfRange { .. }),
                "{e:?}"
            );
            return;
        }
    };
    let area = area.area_illumination(flags & 4 != 0).adaptive(adaptive);
    let bound = p.bound();
    let tolerance = bound
        * match p.accuracy {
            spotlight::Accuracy::Precise => 1.0 / (1u64 << 20) as f64,
            _ => 1.0 / (1u64 << 12) as f64,
        };
    let n = b.below(MAX_PROBES + 1);
    let finite = |c: [f64; 3]| c.iter().all(|x| x.is_finite());
    let mut xs = Vec::new();
    for _ in 0..n {
        let x = v(read_point(b, &float));
        let normal = v(read_point(b, &float));
        let jitter = [float(b), float(b)];
        let filter = f64::from(b.byte()) / 255.0;
        xs.push(x);
        let a = area.intensity(x);
        let in_range = |value: L::Real, what: &str| {
            let value = value.to_f64();
            assert!(
                value.is_finite() && (0.0..=bound).contains(&value),
                "{p:?} at {x:?}: {what} {value}"
            );
        };
        in_range(a, "intensity");
        in_range(
            area.intensity_jittered(x, |_, _| jitter),
            "intensity_jittered",
        );
        in_range(area.shade(x, normal), "shade");
        in_range(
            area.shade_jittered(x, normal, |_, _| jitter),
            "shade_jittered",
        );
        if !area.has_area_illumination() {
            assert_eq!(
                a.to_f64().to_bits(),
                area.light().intensity(x).to_f64().to_bits(),
                "{p:?} at {x:?}"
            );
        }
        // The grid's positions for this point, with the jitter.
        let grid: Vec<L::Point> = (0..s1 as usize)
            .flat_map(|u| (0..s2 as usize).map(move |w| (u, w)))
            .map(|(u, w)| area.lightlet(x, u, w, jitter))
            .collect();
        assert!(
            grid.iter().all(|l| finite(xyz(*l))),
            "{p:?} at {x:?}: a lightlet of {grid:?}"
        );
        let mut calls = 0;
        let shadow = area.shadow(
            x,
            |_, _| jitter,
            |l| {
                calls += 1;
                assert!(grid.contains(&l), "{p:?} at {x:?}: {l:?} is not a lightlet");
                let (dir, len) = area.shadow_ray(x, l);
                assert!(
                    finite(xyz(dir)) && len.to_f64().is_finite(),
                    "{p:?} at {x:?}: ray {dir:?}"
                );
                [L::Real::from_f64(filter); 3]
            },
        );
        assert!(
            calls <= grid.len(),
            "{p:?} at {x:?}: {calls} calls for {} lightlets",
            grid.len()
        );
        if !area.has_area_illumination() && !(a.to_f64() >= 1e-10) {
            assert_eq!(calls, 0, "{p:?} at {x:?}: traced a dark light");
        }
        assert!(
            shadow.iter().all(|c| (0.0..=1.0).contains(&c.to_f64())),
            "{p:?} at {x:?}: {shadow:?}"
        );
    }
    let coords: Vec<[f64; 3]> = xs.iter().map(|x| xyz(*x)).collect();
    let axis =
        |i: usize| -> Vec<L::Real> { coords.iter().map(|c| L::Real::from_f64(c[i])).collect() };
    let mut out = vec![L::Real::ZERO; xs.len()];
    area.intensity_batch(&axis(0), &axis(1), &axis(2), &mut out)
        .unwrap();
    for (x, o) in xs.iter().zip(&out) {
        let diff = (o.to_f64() - area.intensity(*x).to_f64()).abs();
        assert!(
            diff <= tolerance,
            "{p:?} at {x:?}: batch {o:?} vs {:?}",
            area.intensity(*x)
        );
    }
}

/// Three floats from `float`, widened.
fn read_point<F: Real>(b: &mut Bytes, float: impl Fn(&mut Bytes) -> F) -> [f64; 3] {
    core::array::from_fn(|_| float(b).to_f64())
}

macro_rules! width {
    ($name:ident, $F:ident, $V:ident, $build:ident, $Light:ident) => {
        fn $name(b: &mut Bytes) {
            let p = Params::decode::<$F>(b);
            let Some(light) = p.expect_built(p.$build()) else {
                return;
            };
            let v = |c: [f64; 3]| $V::from_array(c.map(|x| x as $F));
            let xyz = |p: $V| p.to_array().map(f64::from);
            let largest = f64::from(<$F>::MAX);
            let float = |b: &mut Bytes| b.float::<$F>();
            match light {
                $Light::Spot(l) => probe(&p, l, b, v, xyz, largest, float),
                $Light::Cylinder(l) => probe(&p, l, b, v, xyz, largest, float),
                $Light::Point(l) => probe(&p, l, b, v, xyz, largest, float),
                _ => unreachable!("Params builds single lights"),
            }
        }
    };
}

width!(check_f32, f32, Vec3, build32, Light);
width!(check_f64, f64, DVec3, build64, DLight);
