//! `parallel` spot and point lights (POV-Ray's `parallel` modifier): the
//! attenuation against an `f64` formula written here from POV-Ray 3.7's
//! `Attenuate_Light` (the ray `−axis`, its length `k = (X − C)·axis`), the
//! batch against the scalar on every kernel, the shading direction, the
//! documented conventions (the fade of `|k|` behind a point light's plane,
//! 0 at the location), the typed errors, emission and light sets. The
//! POV-Ray renders themselves are `tests/povray_area.rs`'s `parallel_*`
//! fixtures.

#[path = "common/rng.rs"]
mod rng;

use rng::Rng;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    AreaLight, DLightSet, DPointLight, DSpotLight, Error, FadeRule, Kernel, LightSet, PointLight,
    SpotLight,
};

/// POV-Ray 3.7's classic fade at axial distance `k`, in `f64`.
fn fade(k: f64, distance: f64, power: f64) -> f64 {
    2.0 / (1.0 + (k.abs() / distance).powf(power))
}

/// A random point in a box of half-size 20 around the origin.
fn point(rng: &mut Rng) -> [f64; 3] {
    [0; 3].map(|_| rng.uniform(-20.0, 20.0))
}

#[test]
fn a_parallel_spot_is_its_plane_cut_and_the_axial_fade() {
    let mut rng = Rng::new(0x5EED_0021);
    let (c, to) = (DVec3::new(1.0, 4.0, -2.0), DVec3::new(-3.0, -1.0, 2.5));
    let axis = (to - c).normalize();
    let light = DSpotLight::builder(c, to)
        .radius(3.0)
        .falloff(5.0)
        .tightness(12.0)
        .fade(6.0, 1.5)
        .fade_rule(FadeRule::PovRay37)
        .parallel(true)
        .build()
        .unwrap();
    assert!(light.is_parallel());
    let mut dark = 0;
    for _ in 0..2000 {
        let x = DVec3::from_array(point(&mut rng));
        let k = (x - c).dot(axis);
        // No cone: POV-Ray's cosine is 1 wherever k > 0.
        let want = if k > 0.0 { fade(k, 6.0, 1.5) } else { 0.0 };
        let got = light.intensity(x);
        assert!(
            (got - want).abs() <= 1e-12 * want.max(1.0),
            "at {x}: {got} vs {want}"
        );
        dark += usize::from(k <= 0.0);
        assert_eq!(light.light_direction(x), -light.axis());
    }
    assert!(dark > 500 && dark < 1500, "both sides sampled: {dark} dark");
}

#[test]
fn a_parallel_point_light_lights_both_sides_with_the_fade_of_the_axial_distance() {
    let mut rng = Rng::new(0x5EED_0022);
    let c = DVec3::new(0.5, 2.0, 1.0);
    let to = DVec3::new(2.0, -3.0, 0.0);
    let axis = (to - c).normalize();
    for power in [2.0, 1.0, 0.5] {
        let light = DPointLight::builder(c)
            .point_at(to)
            .fade(4.0, power)
            .fade_rule(FadeRule::PovRay37)
            .parallel(true)
            .build()
            .unwrap();
        assert_eq!(light.axis(), axis);
        for _ in 0..500 {
            let x = DVec3::from_array(point(&mut rng));
            let k = (x - c).dot(axis);
            // Behind the plane (k < 0) the crate's convention: |k|.
            let want = fade(k, 4.0, power);
            let got = light.intensity(x);
            assert!(
                (got - want).abs() <= 1e-12 * want,
                "power {power} at {x}: {got} vs {want}"
            );
        }
        assert_eq!(light.intensity(c), 0.0, "the location itself");
        // On the plane, beside the location: the fade at (nearly) 0, 2.
        let beside = c + axis.any_orthonormal_vector() * 3.0;
        let want = fade((beside - c).dot(axis), 4.0, power);
        assert!((light.intensity(beside) - want).abs() < 1e-12 && (want - 2.0).abs() < 1e-6);
    }
    // POV-Ray's default point_at, <0, 0, 1>.
    let light = PointLight::builder(Vec3::ZERO)
        .parallel(true)
        .build()
        .unwrap();
    assert_eq!(light.light_direction(Vec3::new(5.0, 5.0, -9.0)), -Vec3::Z);
    assert_eq!(light.intensity(Vec3::new(5.0, 5.0, -9.0)), 1.0);
}

#[test]
fn a_parallel_light_s_batch_matches_its_scalar_on_every_kernel() {
    let mut rng = Rng::new(0x5EED_0023);
    let xyz: Vec<[f32; 3]> = (0..3000)
        .map(|_| point(&mut rng).map(|c| c as f32))
        .collect();
    let [xs, ys, zs] = [0, 1, 2].map(|i| xyz.iter().map(|p| p[i]).collect::<Vec<f32>>());
    for kernel in Kernel::supported() {
        let (c, to) = (Vec3::new(1.0, 4.0, -2.0), Vec3::new(-3.0, -1.0, 2.5));
        let spot = SpotLight::builder(c, to)
            .fade(5.0, 2.0)
            .kernel(kernel)
            .parallel(true);
        let point = PointLight::builder(c)
            .point_at(to)
            .fade(0.0, 1.5)
            .kernel(kernel)
            .parallel(true);
        let lights: [Box<dyn spotlight::Attenuation<Real = f32, Point = Vec3>>; 2] = [
            Box::new(spot.build().unwrap()),
            Box::new(point.build().unwrap()),
        ];
        for light in &lights {
            let mut out = vec![0.0; xs.len()];
            light.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
            for (p, &batch) in xyz.iter().zip(&out) {
                let scalar = light.intensity(Vec3::from_array(*p));
                // docs/accuracy.md: batch and scalar agree within 2^-20.
                let tolerance = scalar.abs().max(1.0) * (1.0 / 1048576.0);
                assert!(
                    (batch - scalar).abs() <= tolerance,
                    "{kernel:?} at {p:?}: {batch} vs {scalar}"
                );
                assert!(batch.is_finite() && batch >= 0.0);
            }
        }
    }
}

#[test]
fn hostile_points_give_finite_values() {
    let spot = DSpotLight::builder(DVec3::ZERO, DVec3::X)
        .fade(0.0, 3.0)
        .parallel(true)
        .build()
        .unwrap();
    let point = DPointLight::builder(DVec3::ZERO)
        .point_at(DVec3::Y)
        .fade(0.0, 3.0)
        .parallel(true);
    let point = point.build().unwrap();
    let huge = f64::MAX;
    for x in [
        DVec3::NAN,
        DVec3::new(f64::INFINITY, 0.0, 0.0),
        DVec3::new(huge, huge, -huge),
        DVec3::new(1e-320, 0.0, 0.0),
        DVec3::new(0.0, 1e-320, 5.0),
        DVec3::new(0.0, 0.0, 5.0),
        DVec3::ZERO,
    ] {
        for a in [spot.intensity(x), point.intensity(x)] {
            assert!(a.is_finite() && a >= 0.0, "at {x}: {a}");
        }
    }
    // The inverse power on the plane: clamped at 2^64, as next to any light.
    assert_eq!(point.intensity(DVec3::new(0.0, 0.0, 5.0)), 2f64.powi(64));
    assert_eq!(spot.intensity(DVec3::NAN), 0.0);
}

#[test]
fn a_parallel_point_light_needs_an_axis_and_finite_point_at() {
    let at = Vec3::new(1.0, 2.0, 3.0);
    let same = PointLight::builder(at).point_at(at).parallel(true).build();
    assert_eq!(
        same.unwrap_err(),
        Error::NoAxis {
            point: [1.0, 2.0, 3.0]
        }
    );
    // Without `parallel` POV-Ray ignores point_at: no axis needed.
    assert!(PointLight::builder(at).point_at(at).build().is_ok());
    let nan = PointLight::builder(at)
        .point_at(Vec3::new(0.0, f32::NAN, 0.0))
        .build();
    assert_eq!(
        nan.unwrap_err(),
        Error::NonFinite {
            parameter: "point_at.y",
            value: f64::NAN
        }
    );
}

#[test]
fn parallel_lights_emit_nothing_and_light_sets_refuse_them() {
    let spot = SpotLight::builder(Vec3::ZERO, Vec3::Z)
        .parallel(true)
        .build()
        .unwrap();
    let point = PointLight::builder(Vec3::ZERO)
        .parallel(true)
        .build()
        .unwrap();
    assert_eq!((spot.power(), point.power()), (0.0, 0.0));
    for u in [[0.5, 0.5], [0.0, 1.0]] {
        for ray in [spot.sample_emission(u), point.sample_emission(u)] {
            assert_eq!((ray.pdf, ray.weight), (0.0, 0.0));
            assert!(ray.direction.is_finite() && ray.origin.is_finite());
        }
    }
    assert_eq!(
        (spot.emission_pdf(Vec3::Z), point.emission_pdf(Vec3::Z)),
        (0.0, 0.0)
    );
    // The same lights without `parallel` emit.
    assert!(
        SpotLight::builder(Vec3::ZERO, Vec3::Z)
            .build()
            .unwrap()
            .power()
            > 0.0
    );

    let refused = Error::Unsupported {
        parameter: "parallel",
        by: "LightSet",
    };
    let mut set = LightSet::new();
    assert_eq!(set.push(spot, Vec3::ONE).unwrap_err(), refused);
    assert_eq!(set.push(point, Vec3::ONE).unwrap_err(), refused);
    let area = AreaLight::new(spot, Vec3::X, Vec3::Y, 3, 3).unwrap();
    assert_eq!(set.push(area, Vec3::ONE).unwrap_err(), refused);
    assert!(set.is_empty());
    let mut dset = DLightSet::new();
    let dspot = DSpotLight::builder(DVec3::ZERO, DVec3::Z)
        .parallel(true)
        .build()
        .unwrap();
    assert_eq!(
        dset.push(dspot, DVec3::ONE).unwrap_err(),
        Error::Unsupported {
            parameter: "parallel",
            by: "DLightSet"
        }
    );
    // A cylinder is always parallel, and sets take it.
    let cylinder = spotlight::CylinderLight::new(Vec3::ZERO, Vec3::Z, 0.5, 1.0, 0.0).unwrap();
    assert!(cylinder.is_parallel());
    assert!(set.push(cylinder, Vec3::ONE).is_ok());
}

#[test]
fn a_parallel_area_spot_s_lightlets_shine_along_their_direction_to_point_at() {
    // Each lightlet: a beam from C_k along unit(point_at − C_k), cut at its
    // plane, times the cone factor of that direction's angle from the
    // axis; N·L along unit(C_k − point_at).
    let (c, to) = (DVec3::new(0.0, 6.0, 0.0), DVec3::ZERO);
    let spot = DSpotLight::builder(c, to)
        .radius(10.0)
        .falloff(25.0)
        .parallel(true)
        .build()
        .unwrap();
    let area = AreaLight::new(spot, DVec3::X * 4.0, DVec3::Z * 4.0, 3, 3)
        .unwrap()
        .area_illumination(true);
    let mut rng = Rng::new(0x5EED_0024);
    for _ in 0..300 {
        let x = DVec3::new(
            rng.uniform(-8.0, 8.0),
            rng.uniform(-1.0, 7.0),
            rng.uniform(-8.0, 8.0),
        );
        let mut want = 0.0;
        let mut shade = 0.0;
        for v in 0..3 {
            for u in 0..3 {
                let ck = c + DVec3::new(2.0 * (u as f64 - 1.0), 0.0, 2.0 * (v as f64 - 1.0));
                let along = (to - ck).normalize();
                let cos = along.dot(DVec3::NEG_Y);
                let s = (x - ck).dot(along);
                let a = if s > 0.0 {
                    spot.intensity_cos(cos)
                } else {
                    0.0
                };
                want += a / 9.0;
                let nl = (-along).dot(DVec3::Y);
                if nl >= 1e-10 {
                    shade += a * nl / 9.0;
                }
            }
        }
        let got = area.intensity(x);
        assert!((got - want).abs() <= 1e-12, "at {x}: {got} vs {want}");
        assert!(
            (area.shade(x, DVec3::Y) - shade).abs() <= 1e-12,
            "shade at {x}"
        );
        let mut out = [0.0];
        area.intensity_batch(&[x.x], &[x.y], &[x.z], &mut out)
            .unwrap();
        assert!((out[0] - got).abs() <= 1e-12 * got.max(1.0));
    }
}

#[test]
fn a_parallel_area_point_light_s_lightlets_light_both_sides_of_their_planes() {
    // Each lightlet: the fade of |s|, s = (X − C_k)·unit(point_at − C_k),
    // on both sides of its plane.
    let (c, to) = (DVec3::new(1.0, 3.0, -1.0), DVec3::new(0.0, 0.0, 2.0));
    let light = DPointLight::builder(c)
        .point_at(to)
        .fade(2.5, 1.0)
        .parallel(true)
        .build()
        .unwrap();
    let area = AreaLight::new(
        light,
        DVec3::new(3.0, 0.0, 0.5),
        DVec3::new(0.0, 1.0, 2.0),
        2,
        3,
    )
    .unwrap()
    .area_illumination(true);
    let mut rng = Rng::new(0x5EED_0025);
    let mut behind = 0;
    for _ in 0..300 {
        let x = DVec3::from_array(point(&mut rng));
        let mut want = 0.0;
        for v in 0..3 {
            for u in 0..2 {
                let s = u as f64 - 0.5;
                let t = v as f64 / 2.0 - 0.5;
                let ck = c + DVec3::new(3.0, 0.0, 0.5) * s + DVec3::new(0.0, 1.0, 2.0) * t;
                let k = (x - ck).dot((to - ck).normalize());
                behind += usize::from(k < 0.0);
                want += fade(k, 2.5, 1.0) / 6.0;
            }
        }
        let got = area.intensity(x);
        assert!(
            (got - want).abs() <= 1e-12 * want,
            "at {x}: {got} vs {want}"
        );
        let mut out = [0.0];
        area.intensity_batch(&[x.x], &[x.y], &[x.z], &mut out)
            .unwrap();
        assert!((out[0] - got).abs() <= 1e-12 * got, "batch at {x}");
    }
    assert!(
        behind > 100,
        "points behind the lightlets' planes: {behind}"
    );
}
