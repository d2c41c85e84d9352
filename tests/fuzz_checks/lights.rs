//! The `lights` target: any of the six light types (spot, cylinder, point;
//! `f32` and `f64`) with any parameters, either fade and fade rule, either
//! tier and any kernel this CPU runs, evaluated at any points through
//! `intensity`, `intensity_batch`, `intensity_points`,
//! `par_intensity_batch` (feature `rayon`) and `light_direction`.
//!
//! It asserts what the light types document:
//!
//! - building fails exactly when a parameter is non-finite, negative where
//!   it must not be, a cylinder's falloff is not above 0, or `point_at ==
//!   location`, with one of those errors, naming the parameter and value;
//! - every value is finite and in `[0, bound]` (1, 2 with the classic
//!   fade, `2^64` with the inverse power); exactly 0 at the location and
//!   for non-finite points;
//! - where the geometry is moderate (see [`moderate`]), every path is
//!   within its tier's bound of the independent reference of
//!   `tests/common/fade.rs` (the spot's cone from `tests/common/mod.rs`);
//! - `par_intensity_batch` is `intensity_batch` bit for bit; a length
//!   mismatch is an error that leaves `out` untouched;
//! - `light_direction` is the reversed axis for a cylinder or `parallel`
//!   light (the `parallel` bit of [`Params`](super::light::Params)), else the
//!   zero vector at the location and for non-finite points and a unit
//!   vector towards the location elsewhere.
//!
//! (`intensity_cos(_batch)` has no fade, so the `evaluate` target covers
//! it.) Input: a width byte (bit 0: `f64`), the light's
//! [`Params`](super::light::Params), a point count byte, then the points;
//! each point is also used as an offset of a thousandth of it from the
//! light, and the location itself is the last point.

use super::bytes::{Bytes, Float};
use super::light::{moderate, Kind, Params};
use crate::common::{tier32, tier64};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{Attenuation, DLight, Error, Light};

/// The most points an input gives (before the offsets and the location).
const MAX_POINTS: usize = 48;
/// How far from 1 a unit vector's length may be: a few units in the last
/// place of each of its three rounded components.
const UNIT_F32: f64 = 2e-6;
const UNIT_F64: f64 = 4e-15;
/// How close to 1 the cosine between `light_direction` and the exact
/// direction must be at moderate geometry.
const ALIGNED_F32: f64 = 1e-5;
const ALIGNED_F64: f64 = 1e-13;

/// The target's body: see the module documentation.
pub fn check(data: &[u8]) {
    let mut b = Bytes::new(data);
    if b.byte() & 1 == 0 {
        check_f32(&mut b);
    } else {
        check_f64(&mut b);
    }
}

/// The points of an input: the raw ones, each as an offset of a thousandth
/// from the light (computed in `F`), and the location.
pub fn points<F: Float>(b: &mut Bytes, location: [f64; 3], max: usize) -> Vec<[f64; 3]> {
    let n = b.below(max + 1);
    let raw: Vec<[f64; 3]> = (0..n).map(|_| b.point::<F>()).collect();
    let near = raw.iter().map(|q| {
        core::array::from_fn(|k| {
            let offset = F::round(q[k]).into() * 1e-3;
            F::round(location[k] + F::round(offset).into()).into()
        })
    });
    let mut all: Vec<[f64; 3]> = raw.clone();
    all.extend(near);
    all.push(location);
    all
}

/// `(a − b) / |a − b|` computed robustly in `f64`, `None` for `a == b`.
fn unit_towards(from: [f64; 3], to: [f64; 3]) -> Option<[f64; 3]> {
    let d = super::evaluate::offset(from, to)?;
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    Some(d.map(|c| c / len))
}

macro_rules! width {
    ($name:ident, $F:ident, $V:ident, $Light:ident, $build:ident, $tier:ident,
     $unit:expr, $aligned:expr) => {
        fn $name(b: &mut Bytes) {
            let p = Params::decode::<$F>(b);
            let Some(light) = p.expect_built(p.$build()) else {
                return;
            };
            let points = points::<$F>(b, p.location, MAX_POINTS);
            let vs: Vec<$V> = points
                .iter()
                .map(|q| $V::from_array(q.map(|c| c as $F)))
                .collect();
            let [xs, ys, zs]: [Vec<$F>; 3] =
                core::array::from_fn(|k| vs.iter().map(|v| v.to_array()[k]).collect());
            let n = vs.len();
            let mut batch = vec![0.0; n];
            light.intensity_batch(&xs, &ys, &zs, &mut batch).unwrap();
            let mut via_points = vec![0.0; n];
            light.intensity_points(&vs, &mut via_points).unwrap();
            #[cfg(feature = "rayon")]
            {
                let mut par = vec![-1.0; n];
                light.par_intensity_batch(&xs, &ys, &zs, &mut par).unwrap();
                for i in 0..n {
                    assert_eq!(
                        par[i].to_bits(),
                        batch[i].to_bits(),
                        "par at {:?}",
                        points[i]
                    );
                }
            }
            // A length mismatch is an error, with `out` untouched.
            let mut longer = vec![-1.0; n + 1];
            assert!(matches!(
                light.intensity_batch(&xs, &ys, &zs, &mut longer),
                Err(Error::LengthMismatch { .. })
            ));
            assert!(
                longer.iter().all(|&v| v == -1.0),
                "out touched on a length mismatch"
            );

            let reference = p.reference();
            let tier = $tier(p.accuracy);
            let bound = p.bound();
            let moderate_light = moderate(&p.location) && moderate(&p.point_at);
            for (i, &q) in points.iter().enumerate() {
                let finite = q.iter().all(|c| c.is_finite());
                let scalar = light.intensity(vs[i]);
                for (what, got) in [
                    ("scalar", scalar),
                    ("batch", batch[i]),
                    ("points", via_points[i]),
                ] {
                    let got = f64::from(got);
                    let context = || format!("{what} {p:?} at {q:?}: {got}");
                    assert!(
                        got.is_finite() && (0.0..=bound).contains(&got),
                        "{}",
                        context()
                    );
                    if !finite || q == p.location {
                        assert_eq!(got, 0.0, "{}", context());
                    } else if moderate_light && moderate(&q) {
                        let want = reference.at(q);
                        let tol = reference.tolerance(q, &tier);
                        assert!(
                            (got - want).abs() <= tol,
                            "{}: exact {want}, tolerance {tol}",
                            context()
                        );
                    }
                }
                check_direction(&light, &p, q, vs[i], moderate_light && moderate(&q));
            }
        }

        impl Direction for $Light {
            type V = $V;
            fn direction(&self, point: $V) -> [f64; 3] {
                Attenuation::light_direction(self, point)
                    .to_array()
                    .map(f64::from)
            }
            fn reversed_axis(&self) -> Option<[f64; 3]> {
                match self {
                    $Light::Cylinder(c) => Some((-c.axis()).to_array().map(f64::from)),
                    $Light::Spot(s) if s.is_parallel() => {
                        Some((-s.axis()).to_array().map(f64::from))
                    }
                    $Light::Point(l) if l.is_parallel() => {
                        Some((-l.axis()).to_array().map(f64::from))
                    }
                    _ => None,
                }
            }
            const UNIT: f64 = $unit;
            const ALIGNED: f64 = $aligned;
        }
    };
}

/// What the direction check needs of a light of either width.
trait Direction {
    type V: Copy;
    /// Its `light_direction`, widened.
    fn direction(&self, point: Self::V) -> [f64; 3];
    /// A cylinder or parallel light's reversed axis.
    fn reversed_axis(&self) -> Option<[f64; 3]>;
    /// The unit-length slack.
    const UNIT: f64;
    /// The alignment slack.
    const ALIGNED: f64;
}

/// `light_direction` at `q` (as the light's point `v`): see the module
/// documentation.
fn check_direction<L: Direction>(light: &L, p: &Params, q: [f64; 3], v: L::V, aligned: bool) {
    let d = light.direction(v);
    let context = || format!("light_direction {p:?} at {q:?}: {d:?}");
    assert!(d.iter().all(|c| c.is_finite()), "{}", context());
    if let Some(reversed) = light.reversed_axis() {
        assert!(p.kind == Kind::Cylinder || p.parallel);
        assert_eq!(d, reversed, "{}", context());
        return;
    }
    if !q.iter().all(|c| c.is_finite()) || q == p.location {
        assert_eq!(d, [0.0; 3], "{}", context());
        return;
    }
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    assert!((len - 1.0).abs() <= L::UNIT, "{}: length {len}", context());
    if aligned {
        let want = unit_towards(q, p.location).expect("q is not the location");
        let cos = d[0] * want[0] + d[1] * want[1] + d[2] * want[2];
        assert!(
            cos >= 1.0 - L::ALIGNED,
            "{}: cos {cos} to {want:?}",
            context()
        );
    }
}

width!(
    check_f32,
    f32,
    Vec3,
    Light,
    build32,
    tier32,
    UNIT_F32,
    ALIGNED_F32
);
width!(
    check_f64,
    f64,
    DVec3,
    DLight,
    build64,
    tier64,
    UNIT_F64,
    ALIGNED_F64
);
