//! The `scene` target: a `LightSet` or `DLightSet` with any cutoff, any
//! lights (every kind, any parameters, as [`Params`]) and any colours,
//! queried at any points, normals, `u` and boxes.
//!
//! It asserts what the sets document:
//!
//! - `with_cutoff` fails exactly outside `[0, 1)`; `push` fails exactly
//!   for a non-finite or negative colour component, naming it, and then
//!   leaves the set unchanged;
//! - `shade_points` is the all-pairs sum `Σ color · (A · max(0, N·L))` in
//!   push order (each light's `intensity_batch` and `light_direction`,
//!   glam's `dot`; terms that would be NaN count 0), bit for bit at
//!   cutoff 0, else within `Σ color · cutoff · |N|` over the lights below
//!   the cutoff at the point (plus the rounding of the partial sums, which
//!   the documented bound leaves out); `par_shade_points` is
//!   `shade_points` bit for bit;
//! - `visit_tile` hands over, in push order, exactly the lights whose
//!   attenuation reaches the cutoff (more than 0 for 0) at a point of the
//!   tile, with their colours and attenuations bit for bit;
//! - `lights_in_box` fails exactly for a non-finite or inverted box, and
//!   leaves out no light that reaches the cutoff at a point of the box;
//! - `sample_light` returns a light of positive probability (probability
//!   0 and no light for an empty set) that is its `light_pdf`, and the
//!   `light_pdf`s sum to 1;
//! - `sample_light_at` is `None` for an empty set and a non-finite point,
//!   normal or `u`; otherwise `None` only where no light of non-zero
//!   colour reaches the point (up to the cutoff), and then every
//!   `light_pmf_at` is 0;
//!   `Some` with a finite probability in `(0, 1]` that is the light's
//!   `light_pmf_at`, the `light_pmf_at` of all lights summing to 1, and
//!   positive for every light of non-zero colour; `sample_lights_at` and
//!   `par_sample_lights_at` are `sample_light_at` point by point;
//! - `gpu_params` (`f32`) holds the header, the counts and every light
//!   once with its colour.
//!
//! Input: a width byte (bit 0: `f64`), a cutoff byte (0, 1/1024, 0.1 or a
//! raw float), a light count, each light's parameters and colour, a point
//! count and each point with its normal and `u`, then a box. Each light
//! adds two points of its own: `point_at` and the midpoint towards it,
//! with normals facing the light.

use super::bytes::{Bytes, Float};
use super::light::{Kind, Params};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{DLight, DLightSet, Error, Light, LightId, LightSet};

/// The most lights and points an input gives.
const MAX_LIGHTS: usize = 8;
const MAX_POINTS: usize = 16;
/// How far from 1 the sum of the probabilities may be, per light: their
/// rounding to the set's type (and the tables' own).
const SUM_F32: f64 = 1e-5;
const SUM_F64: f64 = 1e-12;

/// The target's body: see the module documentation.
pub fn check(data: &[u8]) {
    let mut b = Bytes::new(data);
    if b.byte() & 1 == 0 {
        check_f32(&mut b);
    } else {
        check_f64(&mut b);
    }
}

/// The cutoff the input picks.
fn cutoff<F: Float>(b: &mut Bytes) -> f64 {
    match b.below(4) {
        0 => 0.0,
        1 => 1.0 / 1024.0,
        2 => F::round(0.1).into(),
        _ => b.wide::<F>(),
    }
}

/// The error `with_cutoff(c)` must give, if any.
fn cutoff_error(c: f64) -> Option<Error> {
    if !c.is_finite() {
        Some(Error::NonFinite {
            parameter: "cutoff",
            value: c,
        })
    } else if c < 0.0 {
        Some(Error::Negative {
            parameter: "cutoff",
            value: c,
        })
    } else if c >= 1.0 {
        Some(Error::OutOfRange {
            parameter: "cutoff",
            value: c,
            range: "[0, 1)",
        })
    } else {
        None
    }
}

/// The errors `push` may give for a colour.
fn colour_errors(color: [f64; 3]) -> Vec<Error> {
    ["color.r", "color.g", "color.b"]
        .into_iter()
        .zip(color)
        .filter_map(|(parameter, value)| {
            if !value.is_finite() {
                Some(Error::NonFinite { parameter, value })
            } else if value < 0.0 {
                Some(Error::Negative { parameter, value })
            } else {
                None
            }
        })
        .collect()
}

/// Whether attenuation `a` reaches `cutoff`: at least the cutoff, more
/// than 0 for a cutoff of 0.
fn reaches(a: f64, cutoff: f64) -> bool {
    if cutoff == 0.0 {
        a > 0.0
    } else {
        a >= cutoff
    }
}

/// The errors `lights_in_box(min, max)` may give.
fn box_errors(min: [f64; 3], max: [f64; 3]) -> Vec<Error> {
    let names = [["min.x", "min.y", "min.z"], ["max.x", "max.y", "max.z"]];
    let mut out: Vec<Error> = names
        .iter()
        .zip([min, max])
        .flat_map(|(n, c)| n.iter().zip(c))
        .filter(|(_, v)| !v.is_finite())
        .map(|(&parameter, value)| Error::NonFinite { parameter, value })
        .collect();
    if out.is_empty() {
        out.extend(
            ["x", "y", "z"]
                .into_iter()
                .enumerate()
                .filter(|&(i, _)| min[i] > max[i])
                .map(|(i, axis)| Error::InvertedBox {
                    axis,
                    min: min[i],
                    max: max[i],
                }),
        );
    }
    out
}

macro_rules! width {
    ($name:ident, $F:ident, $V:ident, $Light:ident, $Set:ident, $build:ident, $sum:expr,
     $gpu:expr) => {
        fn $name(b: &mut Bytes) {
            let c = cutoff::<$F>(b);
            let set = $Set::with_cutoff(c as $F);
            let mut set = match (set, cutoff_error(c)) {
                (Ok(set), None) => set,
                (Err(e), Some(want)) => {
                    assert_eq!(e, want);
                    return;
                }
                (got, want) => panic!("with_cutoff({c}): {:?}, want {want:?}", got.err()),
            };
            let cutoff = f64::from(set.cutoff());
            assert_eq!(cutoff, c);

            // The lights.
            let mut lights: Vec<$Light> = Vec::new();
            let mut colors: Vec<$V> = Vec::new();
            let mut own_points: Vec<($V, $V)> = Vec::new();
            for _ in 0..b.below(MAX_LIGHTS + 1) {
                let p = Params::decode::<$F>(b);
                let color = $V::new(b.float(), b.float(), b.float());
                let Some(light) = p.expect_built(p.$build()) else {
                    continue;
                };
                let mut allowed = colour_errors(color.to_array().map(f64::from));
                if p.parallel && p.kind != Kind::Cylinder {
                    // Sets refuse parallel spot and point lights (for now).
                    allowed.push(Error::Unsupported {
                        parameter: "parallel",
                        by: stringify!($Set),
                    });
                }
                let before = set.len();
                match set.push(light, color) {
                    Ok(id) => {
                        assert!(
                            allowed.is_empty(),
                            "push {color:?}: must fail with {allowed:?}"
                        );
                        assert_eq!(id.index(), before);
                        lights.push(light);
                        colors.push(color);
                    }
                    Err(e) => {
                        assert!(
                            allowed.contains(&e),
                            "push {color:?}: {e:?} not in {allowed:?}"
                        );
                        assert_eq!(set.len(), before, "push failed, but the set changed");
                        continue;
                    }
                }
                if p.kind != Kind::Point {
                    let v = |q: [f64; 3]| $V::from_array(q.map(|x| x as $F));
                    let (l, at) = (v(p.location), v(p.point_at));
                    own_points.push((at, l - at));
                    own_points.push((l + (at - l) * 0.5, l - at));
                }
            }
            assert_eq!(set.len(), lights.len());

            // The points, normals and u.
            let mut points: Vec<$V> = Vec::new();
            let mut normals: Vec<$V> = Vec::new();
            let mut us: Vec<$F> = Vec::new();
            for _ in 0..b.below(MAX_POINTS + 1) {
                points.push($V::new(b.float(), b.float(), b.float()));
                normals.push($V::new(b.float(), b.float(), b.float()));
                us.push(b.float());
            }
            for (i, &(q, n)) in own_points.iter().enumerate() {
                points.push(q);
                normals.push(n);
                us.push((i as $F + 0.5) / own_points.len() as $F);
            }

            // Every light's attenuation at every point (its batch kernel).
            let soa: [Vec<$F>; 3] =
                core::array::from_fn(|k| points.iter().map(|q| q.to_array()[k]).collect());
            let attenuation: Vec<Vec<$F>> = lights
                .iter()
                .map(|l| {
                    let mut a = vec![0.0; points.len()];
                    l.intensity_batch(&soa[0], &soa[1], &soa[2], &mut a)
                        .unwrap();
                    a
                })
                .collect();

            check_shading!(
                $F,
                $V,
                set,
                lights,
                colors,
                attenuation,
                points,
                normals,
                cutoff
            );
            check_tile!($V, set, lights, colors, attenuation, points, cutoff);
            check_box!($F, $V, set, lights, b, cutoff);
            check_power_sampling!($F, set, b, $sum);
            check_point_sampling!(
                $F,
                $V,
                set,
                lights,
                colors,
                attenuation,
                points,
                normals,
                us,
                cutoff,
                $sum
            );
            $gpu(&set, &lights, &colors);
        }
    };
}

/// `shade_points` and `par_shade_points` against the all-pairs sum.
macro_rules! check_shading {
    ($F:ident, $V:ident, $set:expr, $lights:expr, $colors:expr, $attenuation:expr, $points:expr, $normals:expr, $cutoff:expr) => {{
        let (set, lights, colors, points, normals) =
            (&$set, &$lights, &$colors, &$points, &$normals);
        let mut expected = vec![$V::ZERO; points.len()];
        let mut bound = vec![[0.0f64; 3]; points.len()];
        let mut magnitude = vec![[0.0f64; 3]; points.len()];
        for (j, light) in lights.iter().enumerate() {
            for i in 0..points.len() {
                let a = $attenuation[j][i];
                let t = a * normals[i].dot(light.light_direction(points[i])).max(0.0);
                let term = (colors[j] * t)
                    .to_array()
                    .map(|x| if x.is_nan() { 0.0 } else { x });
                for k in 0..3 {
                    magnitude[i][k] += f64::from(term[k]);
                    if !reaches(f64::from(a), $cutoff) {
                        // |N·L| ≤ |N| (|L| is 1 within a few ulps).
                        // (A NaN normal makes every term NaN, counted 0.)
                        let length = length(normals[i].to_array().map(f64::from)) * (1.0 + 1e-6);
                        let length = if length.is_nan() {
                            f64::INFINITY
                        } else {
                            length
                        };
                        let color = f64::from(colors[j].to_array()[k]);
                        if color > 0.0 {
                            bound[i][k] += color * ($cutoff * length);
                        }
                    }
                }
                expected[i] += $V::from_array(term);
            }
        }
        for i in 0..points.len() {
            if !points[i].is_finite() {
                expected[i] = $V::ZERO;
            }
        }
        let mut out = vec![$V::splat(-1.0); points.len()];
        set.shade_points(points, normals, &mut out).unwrap();
        for i in 0..points.len() {
            let context = || {
                format!(
                    "shade_points at {:?}, normal {:?}, cutoff {}: {:?}, all pairs {:?}",
                    points[i], normals[i], $cutoff, out[i], expected[i]
                )
            };
            if $cutoff == 0.0 {
                let same = out[i]
                    .to_array()
                    .iter()
                    .zip(expected[i].to_array())
                    .all(|(x, y)| x.to_bits() == y.to_bits());
                assert!(same, "{}", context());
            } else {
                for k in 0..3 {
                    let (got, want) = (
                        f64::from(out[i].to_array()[k]),
                        f64::from(expected[i].to_array()[k]),
                    );
                    // Where the all-pairs sum overflows the type, its
                    // terms' sum in f64 (they are never negative), so that
                    // a set that skips dim terms and stays finite is held
                    // to the same bound.
                    let want = if want.is_infinite() && magnitude[i][k].is_finite() {
                        magnitude[i][k]
                    } else {
                        want
                    };
                    // The partial sums' rounding, and the subnormal range
                    // where a product's rounding is absolute.
                    let rounding = lights.len() as f64
                        * (f64::from($F::EPSILON) * magnitude[i][k] + f64::from($F::MIN_POSITIVE));
                    let gap = (got - want).abs();
                    assert!(
                        gap <= bound[i][k] + rounding || (got.is_infinite() && got == want),
                        "{}: component {k}, gap {gap:e}, bound {:e}; lights {:?}, colours {:?}",
                        context(),
                        bound[i][k],
                        lights,
                        colors
                    );
                }
            }
        }
        #[cfg(feature = "rayon")]
        {
            let mut par = vec![$V::splat(-1.0); points.len()];
            set.par_shade_points(points, normals, &mut par).unwrap();
            for i in 0..points.len() {
                let same = par[i]
                    .to_array()
                    .iter()
                    .zip(out[i].to_array())
                    .all(|(x, y)| x.to_bits() == y.to_bits());
                assert!(
                    same,
                    "par_shade_points at {:?}: {:?}, serial {:?}",
                    points[i], par[i], out[i]
                );
            }
        }
        let mut short = vec![$V::splat(-1.0); points.len() + 1];
        assert!(matches!(
            set.shade_points(points, normals, &mut short),
            Err(Error::LengthMismatch { .. })
        ));
        assert!(
            short.iter().all(|v| *v == $V::splat(-1.0)),
            "out touched on a length mismatch"
        );
    }};
}

/// `visit_tile` over all points as one tile.
macro_rules! check_tile {
    ($V:ident, $set:expr, $lights:expr, $colors:expr, $attenuation:expr, $points:expr, $cutoff:expr) => {{
        let mut visited: Vec<usize> = Vec::new();
        $set.visit_tile(&$points, |r| {
            let j = r.id.index();
            assert!(
                visited.last().is_none_or(|&last| last < j),
                "visit_tile out of push order"
            );
            visited.push(j);
            assert_eq!(r.color, $colors[j]);
            // The set's own light (not compared by value: a light's
            // derived constants may hold NaN, which `==` rejects).
            assert!(
                core::ptr::eq(r.light, $set.get(r.id).unwrap()),
                "visit_tile's light {j}"
            );
            let same = r
                .attenuation
                .iter()
                .zip(&$attenuation[j])
                .all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(
                same,
                "visit_tile: light {j}: {:?}, batch {:?}",
                r.attenuation, $attenuation[j]
            );
        });
        let want: Vec<usize> = (0..$lights.len())
            .filter(|&j| {
                $attenuation[j]
                    .iter()
                    .any(|&a| reaches(f64::from(a), $cutoff))
            })
            .collect();
        assert_eq!(
            visited, want,
            "visit_tile's lights at {:?} (cutoff {})",
            $points, $cutoff
        );
    }};
}

/// `lights_in_box` for a box from the input (sorted or as given).
macro_rules! check_box {
    ($F:ident, $V:ident, $set:expr, $lights:expr, $b:expr, $cutoff:expr) => {{
        let (mut min, mut max) = ($V::new($b.float(), $b.float(), $b.float()), $V::new($b.float(), $b.float(), $b.float()));
        if $b.byte() & 1 == 0 {
            (min, max) = (min.min(max), min.max(max));
        }
        let allowed = box_errors(min.to_array().map(f64::from), max.to_array().map(f64::from));
        match $set.lights_in_box(min, max) {
            Err(e) => {
                assert!(allowed.contains(&e), "lights_in_box({min:?}, {max:?}): {e:?} not in {allowed:?}");
            }
            Ok(ids) => {
                assert!(allowed.is_empty(), "lights_in_box({min:?}, {max:?}) must fail with {allowed:?}");
                let listed: Vec<usize> = ids.map(LightId::index).collect();
                assert!(listed.windows(2).all(|w| w[0] < w[1]), "not in push order: {listed:?}");
                // Corners, centre, and points the input picks.
                let mut samples: Vec<$V> = (0..8)
                    .map(|c: usize| $V::new(
                        if c & 1 == 0 { min.x } else { max.x },
                        if c & 2 == 0 { min.y } else { max.y },
                        if c & 4 == 0 { min.z } else { max.z },
                    ))
                    .collect();
                let lerp = |lo: $F, hi: $F, t: f64| ((f64::from(lo) + (f64::from(hi) - f64::from(lo)) * t) as $F).clamp(lo, hi);
                samples.push($V::new(lerp(min.x, max.x, 0.5), lerp(min.y, max.y, 0.5), lerp(min.z, max.z, 0.5)));
                for _ in 0..$b.below(8) {
                    let t = [0, 1, 2].map(|_| f64::from($b.byte()) / 255.0);
                    samples.push($V::new(lerp(min.x, max.x, t[0]), lerp(min.y, max.y, t[1]), lerp(min.z, max.z, t[2])));
                }
                let soa: [Vec<$F>; 3] = core::array::from_fn(|k| samples.iter().map(|q| q.to_array()[k]).collect());
                for (j, light) in $lights.iter().enumerate() {
                    if listed.contains(&j) {
                        continue;
                    }
                    let mut a = vec![0.0; samples.len()];
                    light.intensity_batch(&soa[0], &soa[1], &soa[2], &mut a).unwrap();
                    for (q, &a) in samples.iter().zip(&a) {
                        assert!(!reaches(f64::from(a), $cutoff), "lights_in_box({min:?}, {max:?}) left out light {j} {light:?}, {a} at {q:?} (cutoff {})", $cutoff);
                    }
                }
            }
        }
    }};
}

/// `sample_light` and `light_pdf`.
macro_rules! check_power_sampling {
    ($F:ident, $set:expr, $b:expr, $sum:expr) => {{
        let pdfs: Vec<f64> = $set
            .iter()
            .map(|(id, _)| f64::from($set.light_pdf(id)))
            .collect();
        assert!(
            pdfs.iter()
                .all(|p| p.is_finite() && (0.0..=1.0).contains(p)),
            "light_pdf {pdfs:?}"
        );
        if !pdfs.is_empty() {
            let total: f64 = pdfs.iter().sum();
            assert!(
                (total - 1.0).abs() <= $sum * pdfs.len() as f64,
                "light_pdf sums to {total}: {pdfs:?}"
            );
        }
        for u in [0.0, 0.5, 1.0, $b.float::<$F>(), $b.float::<$F>()] {
            let (id, p) = $set.sample_light(u);
            if $set.is_empty() {
                assert_eq!(p, 0.0);
                assert!($set.get(id).is_none());
            } else {
                assert!($set.get(id).is_some(), "sample_light({u}): {id:?}");
                assert!(
                    p > 0.0 && p <= 1.0,
                    "sample_light({u}): probability {p}, light_pdf {pdfs:?}"
                );
                assert_eq!(p, $set.light_pdf(id), "sample_light({u})");
            }
        }
    }};
}

/// `|v|` in `f64`, scaled so that the squares neither overflow nor
/// underflow.
fn length(v: [f64; 3]) -> f64 {
    let largest = v.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    let s = v.map(|c| c / largest);
    largest * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt()
}

/// `sample_light_at`, `light_pmf_at`, `sample_lights_at`,
/// `par_sample_lights_at`.
macro_rules! check_point_sampling {
    ($F:ident, $V:ident, $set:expr, $lights:expr, $colors:expr, $attenuation:expr, $points:expr, $normals:expr, $us:expr, $cutoff:expr, $sum:expr) => {{
        let (set, points, normals, us) = (&$set, &$points, &$normals, &$us);
        let mut scalar = Vec::new();
        for i in 0..points.len() {
            let (q, n, u) = (points[i], normals[i], us[i]);
            let got = set.sample_light_at(q, n, u);
            scalar.push(got);
            let pmfs: Vec<$F> = set.iter().map(|(id, _)| set.light_pmf_at(q, n, id)).collect();
            let context = || format!("sample_light_at({q:?}, {n:?}, {u}): {got:?}, light_pmf_at {pmfs:?}, cutoff {}; lights {:?}, colours {:?}", $cutoff, $lights, $colors);
            assert!(pmfs.iter().all(|p| p.is_finite() && (0.0..=1.0).contains(p)), "{}", context());
            let finite = q.is_finite() && n.is_finite() && u.is_finite();
            if set.is_empty() || !finite {
                assert!(got.is_none(), "{}", context());
            }
            // The lights that reach the point: of non-zero colour, with an
            // attenuation that reaches the cutoff there (whatever the
            // normal: a light behind the surface keeps a small share).
            let reaching: Vec<bool> = (0..$lights.len())
                .map(|j| reaches(f64::from($attenuation[j][i]), $cutoff) && $colors[j] != $V::ZERO)
                .collect();
            match got {
                Some((id, p)) => {
                    assert!(p.is_finite() && p > 0.0 && p <= 1.0, "{}", context());
                    assert_eq!(p.to_bits(), pmfs[id.index()].to_bits(), "{}", context());
                    let total: f64 = pmfs.iter().map(|&p| f64::from(p)).sum();
                    assert!((total - 1.0).abs() <= $sum * pmfs.len() as f64, "{}: the pmfs sum to {total}", context());
                    for (j, light) in $lights.iter().enumerate() {
                        let black = $colors[j] == $V::ZERO;
                        assert!(black || pmfs[j] > 0.0, "{}: light {j} {light:?} of colour {:?} has probability 0", context(), $colors[j]);
                    }
                }
                None => {
                    // (`light_pmf_at` takes no `u`.)
                    if u.is_finite() {
                        assert!(pmfs.iter().all(|&p| p == 0.0), "{}", context());
                    }
                    if finite {
                        assert!(!reaching.contains(&true), "{}: None, but lights {reaching:?} reach the point: {:?}", context(), $lights);
                    }
                }
            }
        }
        let mut batch = vec![None; points.len()];
        set.sample_lights_at(points, normals, us, &mut batch).unwrap();
        assert_eq!(batch, scalar, "sample_lights_at against sample_light_at");
        #[cfg(feature = "rayon")]
        {
            let mut par = vec![None; points.len()];
            set.par_sample_lights_at(points, normals, us, &mut par).unwrap();
            assert_eq!(par, scalar, "par_sample_lights_at against sample_light_at");
        }
        let mut longer = vec![None; points.len() + 1];
        assert!(matches!(set.sample_lights_at(points, normals, us, &mut longer), Err(Error::LengthMismatch { .. })));
    }};
}

/// `gpu_params`: the header, the counts, every light once with its colour.
fn check_gpu(set: &LightSet, lights: &[Light], colors: &[Vec3]) {
    let gpu = set.gpu_params();
    assert_eq!(gpu.light_count(), lights.len());
    let nodes = gpu.node_count();
    let entries = gpu.entries();
    assert_eq!(entries.len(), 1 + nodes + lights.len());
    assert_eq!(gpu.to_bytes().len(), 128 * entries.len());
    let header = entries[0].words();
    assert_eq!(
        header[..4],
        [nodes as u32, lights.len() as u32, 1 + nodes as u32, 0]
    );
    let kind = |l: &Light| match l {
        Light::Spot(_) | Light::AreaSpot(_) => 0,
        Light::Cylinder(_) | Light::AreaCylinder(_) => 1,
        Light::Point(_) | Light::AreaPoint(_) => 2,
    };
    let mut want: Vec<[u32; 4]> = lights
        .iter()
        .zip(colors)
        .map(|(l, c)| [kind(l), c.x.to_bits(), c.y.to_bits(), c.z.to_bits()])
        .collect();
    let mut got: Vec<[u32; 4]> = entries[1 + nodes..]
        .iter()
        .map(|e| e.words()[..4].try_into().unwrap())
        .collect();
    want.sort_unstable();
    got.sort_unstable();
    assert_eq!(got, want, "gpu_params' lights");
}

/// No `gpu_params` on a `DLightSet`.
fn no_gpu(_: &DLightSet, _: &[DLight], _: &[DVec3]) {}

width!(check_f32, f32, Vec3, Light, LightSet, build32, SUM_F32, check_gpu);
width!(check_f64, f64, DVec3, DLight, DLightSet, build64, SUM_F64, no_gpu);
