//! Properties of POV-Ray's spotlight that hold for every light and point,
//! checked with proptest on `SpotLight` (scalar `intensity` and
//! `intensity_batch` on every kernel this CPU supports) and `DSpotLight`.
//!
//! Where a property is exact in the mathematics but floating-point inputs
//! could blur it, the inputs are chosen so that nothing is rounded: points
//! on a grid of multiples of 2^-8 (every sum and difference of two of them
//! is exact in `f32`), and offsets scaled by powers of two. Then the crate
//! must give exactly the same bits. Where inputs are arbitrary, the
//! comparison allows what the precise tier allows (`common::Tier`).

mod common;

use common::{RefSpot, F32_PRECISE, F64_PRECISE};
use proptest::prelude::*;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{DSpotLight, Kernel, SpotLight};

/// Cases per property: enough to find a rare failure, few enough that the
/// file runs in seconds.
const CASES: u32 = 1000;

/// Grid step for exact inputs: multiples of 2^-8 up to 2^15 in magnitude
/// have at most 23 significant bits, so they, and the sums and differences
/// of two of them, are exact in `f32`.
const GRID: f64 = 1.0 / 256.0;

// ---------------------------------------------------------------------------
// Lights and points.

/// A light's parameters, all exactly representable in `f32`.
#[derive(Clone, Copy, Debug)]
struct Spec {
    location: [f32; 3],
    point_at: [f32; 3],
    radius: f32,
    falloff: f32,
    tightness: f32,
}

impl Spec {
    fn light(&self) -> SpotLight {
        self.light_on(None)
    }

    fn light_on(&self, kernel: Option<Kernel>) -> SpotLight {
        let mut b = SpotLight::builder(
            Vec3::from_array(self.location),
            Vec3::from_array(self.point_at),
        )
        .radius(self.radius)
        .falloff(self.falloff)
        .tightness(self.tightness);
        if let Some(k) = kernel {
            b = b.kernel(k);
        }
        b.build().expect("valid light")
    }

    fn light64(&self) -> DSpotLight {
        DSpotLight::builder(
            Vec3::from_array(self.location).as_dvec3(),
            Vec3::from_array(self.point_at).as_dvec3(),
        )
        .radius(f64::from(self.radius))
        .falloff(f64::from(self.falloff))
        .tightness(f64::from(self.tightness))
        .build()
        .expect("valid light")
    }

    fn reference(&self) -> RefSpot {
        RefSpot::new(
            self.location.map(f64::from),
            self.point_at.map(f64::from),
            f64::from(self.radius),
            f64::from(self.falloff),
            f64::from(self.tightness),
        )
    }

    fn with_location(self, location: [f32; 3], point_at: [f32; 3]) -> Spec {
        Spec {
            location,
            point_at,
            ..self
        }
    }
}

/// Every evaluation path of a light on `points`: the scalar `intensity`,
/// then `intensity_batch` on each supported kernel.
fn all_paths(spec: &Spec, points: &[Vec3]) -> Vec<(String, Vec<f32>)> {
    let scalar = spec.light();
    let mut paths = vec![(
        "scalar".to_string(),
        points.iter().map(|&p| scalar.intensity(p)).collect(),
    )];
    let xs: Vec<f32> = points.iter().map(|p| p.x).collect();
    let ys: Vec<f32> = points.iter().map(|p| p.y).collect();
    let zs: Vec<f32> = points.iter().map(|p| p.z).collect();
    for kernel in Kernel::supported() {
        let mut out = vec![f32::NAN; points.len()];
        spec.light_on(Some(kernel))
            .intensity_batch(&xs, &ys, &zs, &mut out)
            .expect("equal lengths");
        paths.push((format!("batch {kernel:?}"), out));
    }
    paths
}

/// A grid coordinate: a multiple of 2^-8 in `[-limit, limit]`.
fn grid(limit: f64) -> impl Strategy<Value = f32> {
    let steps = (limit / GRID) as i32;
    (-steps..=steps).prop_map(|i| (f64::from(i) * GRID) as f32)
}

fn grid3(limit: f64) -> impl Strategy<Value = [f32; 3]> {
    [grid(limit), grid(limit), grid(limit)]
}

/// A non-zero grid vector, for an axis or an offset.
fn grid_offset(limit: f64) -> impl Strategy<Value = [f32; 3]> {
    grid3(limit).prop_filter("non-zero", |v| v.iter().any(|&c| c != 0.0))
}

/// Issue 3's light domain: radius 0.001° to 80° (log-uniform), falloff
/// above or below it up to 89°, tightness 0 to 100 (integers often); light
/// on the grid within ±64, `point_at` a grid offset from it.
fn spec() -> impl Strategy<Value = Spec> {
    let radius = (-3.0f64..80f64.log10()).prop_map(|e| 10f64.powf(e) as f32);
    let band = prop_oneof![
        1 => Just(0.0f64),
        1 => 0.0f64..1.0,
        6 => 1.0f64..10.0,
    ];
    let tightness = prop_oneof![
        1 => Just(0.0f32),
        2 => (0u32..=100).prop_map(|t| t as f32),
        2 => 0.0f32..100.0,
    ];
    (grid3(64.0), grid_offset(16.0), radius, band, tightness).prop_map(
        |(location, axis, radius, band, tightness)| {
            // band < 1: falloff at or below the radius (a hard edge);
            // above 1: a smooth band up to 89°.
            let falloff = (f64::from(radius) * band).min(89.0) as f32;
            Spec {
                location,
                point_at: [0, 1, 2].map(|i| location[i] + axis[i]),
                radius,
                falloff,
                tightness,
            }
        },
    )
}

/// Any light POV-Ray accepts and the crate must take: angles of any sign
/// and size, any tightness from 0 up.
fn any_spec() -> impl Strategy<Value = Spec> {
    let angle = prop_oneof![-200.0f32..200.0, Just(0.0f32), Just(90.0f32)];
    let tightness = prop_oneof![
        Just(0.0f32),
        0.0f32..1000.0,
        (0u32..200).prop_map(|t| t as f32)
    ];
    (
        grid3(64.0),
        grid_offset(16.0),
        angle.clone(),
        angle,
        tightness,
    )
        .prop_map(|(location, axis, radius, falloff, tightness)| Spec {
            location,
            point_at: [0, 1, 2].map(|i| location[i] + axis[i]),
            radius,
            falloff,
            tightness,
        })
}

/// A unit vector perpendicular to `axis`, at azimuth `phi`.
fn perpendicular(axis: [f64; 3], phi: f64) -> [f64; 3] {
    let helper = if axis[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let e1 = cross(axis, helper);
    let n = (e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]).sqrt();
    let e1 = e1.map(|c| c / n);
    let e2 = cross(axis, e1);
    [0, 1, 2].map(|i| e1[i] * phi.cos() + e2[i] * phi.sin())
}

/// The point at angle `theta` from the axis, azimuth `phi`, distance
/// `dist`, rounded to `f32`.
fn point_at_angle(reference: &RefSpot, theta: f64, phi: f64, dist: f64) -> Vec3 {
    let a = reference.axis;
    let e = perpendicular(a, phi);
    let (s, c) = theta.sin_cos();
    let p = [0, 1, 2].map(|i| reference.location[i] + dist * (a[i] * c + e[i] * s));
    Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

/// Offsets from the light on the grid, close to the given angles (as
/// fractions of the lit extent), azimuths and distances: most of them in
/// the lit cone or near its edges, where a random direction would rarely
/// land.
fn grid_offsets_near_cone(spec: &Spec, samples: &[(f64, f64, f64)]) -> Vec<[f32; 3]> {
    let reference = spec.reference();
    let extent = lit_extent(spec);
    let a = reference.axis;
    samples
        .iter()
        .filter_map(|&(frac, phi, dist)| {
            let e = perpendicular(a, phi);
            let (s, c) = (extent * frac).sin_cos();
            let d = [0, 1, 2].map(|i| ((dist * (a[i] * c + e[i] * s)) / GRID).round() * GRID);
            d.iter().any(|&x| x != 0.0).then(|| d.map(|x| x as f32))
        })
        .collect()
}

/// (fraction of the lit extent, azimuth, distance 1 to 60) for
/// [`grid_offsets_near_cone`].
fn cone_samples() -> impl Strategy<Value = Vec<(f64, f64, f64)>> {
    prop::collection::vec(
        (0.0f64..1.0, 0.0f64..std::f64::consts::TAU, 1.0f64..60.0),
        1..16,
    )
}

/// The widest angle that can be lit, with a little beyond (radians).
fn lit_extent(spec: &Spec) -> f64 {
    f64::from(spec.radius.abs().max(spec.falloff.abs()))
        .to_radians()
        .min(1.6)
        * 1.2
}

fn f64s(p: Vec3) -> [f64; 3] {
    p.as_dvec3().to_array()
}

/// The precise tier's angle slack at `theta`: how far an `f32` evaluation
/// may misplace the angle.
fn precise_slack(theta: f64) -> f64 {
    theta * F32_PRECISE.angle_rel + F32_PRECISE.angle_abs
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    /// Points at the same distance and azimuth, at growing angles: the
    /// intensity never goes up, on any path. Pairs closer in (exact) angle
    /// than the precise tier's angle slack are skipped: an `f32` input
    /// cannot order them.
    #[test]
    fn intensity_never_increases_away_from_axis(
        spec in spec(),
        angles in prop::collection::vec(0.0f64..1.0, 2..24),
        phi in 0.0f64..std::f64::consts::TAU,
        dist in (-1.0f64..3.0).prop_map(|e| 10f64.powf(e)),
    ) {
        let reference = spec.reference();
        // Angles spread over the lit cone and a little beyond, more of
        // them near the edges than a uniform draw would give.
        let extent = lit_extent(&spec);
        let points: Vec<Vec3> = angles
            .iter()
            .map(|&a| point_at_angle(&reference, extent * a.sqrt(), phi, dist))
            .collect();
        let mut order: Vec<(f64, usize)> = points
            .iter()
            .enumerate()
            .map(|(i, &p)| (reference.angle(f64s(p)), i))
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (path, values) in all_paths(&spec, &points) {
            for pair in order.windows(2) {
                let ((t0, i0), (t1, i1)) = (pair[0], pair[1]);
                if t1 - t0 <= precise_slack(t0) + precise_slack(t1) {
                    continue;
                }
                prop_assert!(
                    values[i1] <= values[i0],
                    "{path}: {spec:?}: {} at {t1} rad after {} at {t0} rad ({:?}, {:?})",
                    values[i1], values[i0], points[i1], points[i0]
                );
            }
        }
    }

    /// For every finite point and every light the crate accepts, the
    /// intensity is finite and in [0, 1]; at the light's own location and
    /// for non-finite points it is exactly 0.
    #[test]
    fn intensity_stays_in_unit_interval(
        spec in any_spec(),
        offsets in prop::collection::vec(
            [prop::num::f32::NORMAL | prop::num::f32::ZERO | prop::num::f32::SUBNORMAL; 3], 1..20),
    ) {
        let l = Vec3::from_array(spec.location);
        let mut points: Vec<Vec3> = offsets
            .iter()
            .map(|o| l + Vec3::from_array(*o))
            .filter(|p| p.is_finite())
            .collect();
        points.push(l);
        points.push(Vec3::new(f32::NAN, 0.0, 0.0));
        points.push(Vec3::new(0.0, f32::INFINITY, 0.0));
        let light64 = spec.light64();
        for (path, values) in all_paths(&spec, &points) {
            for (p, a) in points.iter().zip(&values) {
                if *p == l || !p.is_finite() {
                    prop_assert_eq!(*a, 0.0, "{}: {:?} at {:?}", path, spec, p);
                } else {
                    prop_assert!((0.0..=1.0).contains(a), "{path}: {spec:?}: {a} at {p:?}");
                }
            }
        }
        for p in &points {
            let a = light64.intensity(p.as_dvec3());
            if *p == l || !p.is_finite() {
                prop_assert_eq!(a, 0.0, "f64: {:?} at {:?}", spec, p);
            } else {
                prop_assert!((0.0..=1.0).contains(&a), "f64: {spec:?}: {a} at {p:?}");
            }
        }
    }

    /// The same light and point with two tightness values: the higher one
    /// is never brighter, on any path.
    #[test]
    fn higher_tightness_never_brightens(
        spec in spec(),
        t in prop::array::uniform2(prop_oneof![
            0.0f32..100.0,
            (0u32..=100).prop_map(|t| t as f32),
        ]),
        angles in prop::collection::vec(0.0f64..1.0, 1..16),
        phi in 0.0f64..std::f64::consts::TAU,
        dist in (-1.0f64..3.0).prop_map(|e| 10f64.powf(e)),
    ) {
        let (low, high) = (t[0].min(t[1]), t[0].max(t[1]));
        let dim = Spec { tightness: high, ..spec };
        let bright = Spec { tightness: low, ..spec };
        let reference = spec.reference();
        let extent = lit_extent(&spec);
        let points: Vec<Vec3> = angles
            .iter()
            .map(|&a| point_at_angle(&reference, extent * a, phi, dist))
            .collect();
        let (dims, brights) = (all_paths(&dim, &points), all_paths(&bright, &points));
        for ((path, d), (_, b)) in dims.iter().zip(&brights) {
            for i in 0..points.len() {
                prop_assert!(
                    d[i] <= b[i],
                    "{path}: {spec:?}: tightness {high} gives {} and {low} gives {} at {:?}",
                    d[i], b[i], points[i]
                );
            }
        }
    }

    /// Light, target and point moved by the same grid offset: every
    /// difference the light sees is exactly the same, and so is every bit
    /// of the result.
    #[test]
    fn translating_light_and_point_together_changes_nothing(
        spec in spec(),
        samples in cone_samples(),
        shift in grid3(64.0),
    ) {
        let offsets = grid_offsets_near_cone(&spec, &samples);
        let l = Vec3::from_array(spec.location);
        let s = Vec3::from_array(shift);
        let points: Vec<Vec3> = offsets.iter().map(|o| l + Vec3::from_array(*o)).collect();
        let moved_points: Vec<Vec3> = points.iter().map(|&p| p + s).collect();
        let moved = spec.with_location(
            (l + s).to_array(),
            (Vec3::from_array(spec.point_at) + s).to_array(),
        );
        for ((path, a), (_, b)) in all_paths(&spec, &points).iter().zip(&all_paths(&moved, &moved_points)) {
            for i in 0..points.len() {
                prop_assert_eq!(
                    a[i].to_bits(), b[i].to_bits(),
                    "{}: {:?} at {:?} gives {}, moved by {:?} it gives {}",
                    path, spec, points[i], a[i], s, b[i]
                );
            }
        }
    }

    /// Light, target and point moved by any offset (rounded to `f32`, so
    /// the light sees slightly different differences): the intensity
    /// changes by no more than the precise tier allows for the two sets of
    /// inputs, plus the change of the exact value they cause.
    #[test]
    fn translating_by_any_offset_stays_within_the_precise_tolerance(
        spec in spec(),
        samples in cone_samples(),
        shift in [-100.0f32..100.0, -100.0f32..100.0, -100.0f32..100.0],
    ) {
        let offsets = grid_offsets_near_cone(&spec, &samples);
        let l = Vec3::from_array(spec.location);
        let s = Vec3::from_array(shift);
        let points: Vec<Vec3> = offsets.iter().map(|o| l + Vec3::from_array(*o)).collect();
        let moved_points: Vec<Vec3> = points.iter().map(|&p| p + s).collect();
        let moved = spec.with_location(
            (l + s).to_array(),
            (Vec3::from_array(spec.point_at) + s).to_array(),
        );
        let (r, rm) = (spec.reference(), moved.reference());
        for ((path, a), (_, b)) in all_paths(&spec, &points).iter().zip(&all_paths(&moved, &moved_points)) {
            for i in 0..points.len() {
                let (p, pm) = (f64s(points[i]), f64s(moved_points[i]));
                let allowed = F32_PRECISE.tolerance(&r, r.angle(p))
                    + F32_PRECISE.tolerance(&rm, rm.angle(pm))
                    + (r.at_point(p) - rm.at_point(pm)).abs();
                let change = (f64::from(a[i]) - f64::from(b[i])).abs();
                prop_assert!(
                    change <= allowed,
                    "{path}: {spec:?} at {:?} gives {}, moved by {s:?} it gives {} \
                     (change {change:e}, allowed {allowed:e})",
                    points[i], a[i], b[i]
                );
            }
        }
    }

    /// A point moved along its ray from the light by a power of two: the
    /// offset's direction is exactly the same, and so is every bit of the
    /// result (no fade yet).
    #[test]
    fn moving_a_point_along_a_ray_changes_nothing(
        spec in spec(),
        samples in cone_samples(),
        scales in prop::collection::vec(-4i32..=2, 2),
    ) {
        let offsets = grid_offsets_near_cone(&spec, &samples);
        let l = Vec3::from_array(spec.location);
        // Offsets are multiples of 2^-8 up to 64, scaled by 2^-4 to 2^2:
        // multiples of 2^-12 up to 256 from a light within ±64, so every
        // coordinate (24 bits at most) is exact.
        let at_scale = |k: i32| -> Vec<Vec3> {
            offsets
                .iter()
                .map(|d| l + Vec3::from_array(*d) * 2f32.powi(k))
                .collect()
        };
        let (near, far) = (at_scale(scales[0]), at_scale(scales[1]));
        for ((path, a), (_, b)) in all_paths(&spec, &near).iter().zip(&all_paths(&spec, &far)) {
            for i in 0..near.len() {
                prop_assert_eq!(
                    a[i].to_bits(), b[i].to_bits(),
                    "{}: {:?}: {} at {:?}, {} at {:?}",
                    path, spec, a[i], near[i], b[i], far[i]
                );
            }
        }
    }

    /// A point moved along its ray by any factor (rounded to `f32`, so the
    /// direction moves a little): within the precise tolerance of both
    /// inputs plus the change of the exact value.
    #[test]
    fn moving_a_point_along_a_ray_by_any_factor_stays_within_the_precise_tolerance(
        spec in spec(),
        samples in cone_samples(),
        factor in (-2.0f64..2.0).prop_map(|e| 10f64.powf(e)),
    ) {
        let offsets = grid_offsets_near_cone(&spec, &samples);
        let l = Vec3::from_array(spec.location);
        let near: Vec<Vec3> = offsets.iter().map(|o| l + Vec3::from_array(*o)).collect();
        let far: Vec<Vec3> = offsets
            .iter()
            .map(|o| l + Vec3::from_array(*o) * factor as f32)
            .collect();
        let r = spec.reference();
        for ((path, a), (_, b)) in all_paths(&spec, &near).iter().zip(&all_paths(&spec, &far)) {
            for i in 0..near.len() {
                let (p, q) = (f64s(near[i]), f64s(far[i]));
                let allowed = F32_PRECISE.tolerance(&r, r.angle(p))
                    + F32_PRECISE.tolerance(&r, r.angle(q))
                    + (r.at_point(p) - r.at_point(q)).abs();
                let change = (f64::from(a[i]) - f64::from(b[i])).abs();
                prop_assert!(
                    change <= allowed,
                    "{path}: {spec:?}: {} at {:?}, {} at {:?} (allowed {allowed:e})",
                    a[i], near[i], b[i], far[i]
                );
            }
        }
    }

    /// The same `f32` inputs to `SpotLight` and `DSpotLight`: they agree
    /// within the f32 precise bound (plus the f64 precise bound, which is
    /// what the f64 light is allowed against the same exact value).
    #[test]
    fn f32_and_f64_agree_within_the_precise_bound(
        spec in spec(),
        angles in prop::collection::vec(0.0f64..1.0, 1..24),
        phi in 0.0f64..std::f64::consts::TAU,
        dist in (-1.0f64..3.0).prop_map(|e| 10f64.powf(e)),
    ) {
        let reference = spec.reference();
        let extent = lit_extent(&spec);
        let points: Vec<Vec3> = angles
            .iter()
            .map(|&a| point_at_angle(&reference, extent * a, phi, dist))
            .collect();
        let light64 = spec.light64();
        for (path, values) in all_paths(&spec, &points) {
            for (i, &p) in points.iter().enumerate() {
                let wide = light64.intensity(DVec3::from_array(f64s(p)));
                let theta = reference.angle(f64s(p));
                let allowed = F32_PRECISE.tolerance(&reference, theta)
                    + F64_PRECISE.tolerance(&reference, theta);
                let gap = (f64::from(values[i]) - wide).abs();
                prop_assert!(
                    gap <= allowed,
                    "{path}: {spec:?} at {p:?}: f32 {} against f64 {wide} (gap {gap:e}, \
                     allowed {allowed:e})",
                    values[i]
                );
            }
        }
    }
}
