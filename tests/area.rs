//! `AreaLight`'s contract beyond the POV-Ray renders of
//! `tests/povray_area.rs`: typed errors, the trait, the reductions to the
//! single light, finite values for any input, and the adaptive shadow's
//! order of tracing, written out by hand from POV-Ray 3.7's
//! `TraceAreaLightSubsetShadowRay`.

#[path = "common/rng.rs"]
mod rng;

use rng::Rng;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    AreaLight, Attenuation, DCylinderLight, DPointLight, DSpotLight, Error, SpotLight,
};

fn spot() -> DSpotLight {
    DSpotLight::builder(DVec3::new(1.0, 6.0, -2.0), DVec3::new(0.0, 0.0, 1.0))
        .radius(15.0)
        .falloff(35.0)
        .tightness(3.0)
        .fade(5.0, 2.0)
        .build()
        .unwrap()
}

fn grid(size1: u32, size2: u32) -> AreaLight<DSpotLight> {
    AreaLight::new(
        spot(),
        DVec3::new(2.0, 0.0, 0.0),
        DVec3::new(0.0, 0.5, 1.5),
        size1,
        size2,
    )
    .unwrap()
}

#[test]
fn bad_parameters_are_typed_errors() {
    let s = spot();
    let new = |a1: DVec3, a2: DVec3, s1, s2| AreaLight::new(s, a1, a2, s1, s2).map(|_| ());
    assert_eq!(
        new(DVec3::X, DVec3::Z, 0, 3),
        Err(Error::NotPositive {
            parameter: "size1",
            value: 0.0
        })
    );
    assert_eq!(
        new(DVec3::X, DVec3::Z, 3, 0),
        Err(Error::NotPositive {
            parameter: "size2",
            value: 0.0
        })
    );
    assert!(matches!(
        new(DVec3::X, DVec3::Z, 1025, 2),
        Err(Error::OutOfRange {
            parameter: "size1",
            ..
        })
    ));
    assert_eq!(
        new(DVec3::new(0.0, f64::NAN, 0.0), DVec3::Z, 2, 2),
        Err(Error::NonFinite {
            parameter: "axis1.y",
            value: f64::NAN
        })
    );
    assert_eq!(
        new(DVec3::X, DVec3::new(0.0, 0.0, f64::INFINITY), 2, 2),
        Err(Error::NonFinite {
            parameter: "axis2.z",
            value: f64::INFINITY
        })
    );
    // Axes whose lightlets would overflow f32.
    let s32 = SpotLight::new(Vec3::ZERO, Vec3::Z, 30.0, 45.0, 0.0).unwrap();
    assert!(matches!(
        AreaLight::new(s32, Vec3::X * 3e38, Vec3::Z, 2, 2),
        Err(Error::NonFinite {
            parameter: "axis1",
            ..
        })
    ));
    // POV-Ray refuses circular lights with one lightlet along an axis.
    assert!(matches!(
        grid(1, 4).circular(true),
        Err(Error::OutOfRange {
            parameter: "size1",
            ..
        })
    ));
    assert!(matches!(
        grid(4, 1).orient(true),
        Err(Error::OutOfRange {
            parameter: "size2",
            ..
        })
    ));
    assert!(grid(1, 4).circular(false).is_ok());
}

#[test]
fn defaults_are_povray_s_and_orient_makes_the_light_circular() {
    let a = grid(3, 3);
    assert!(!a.is_circular() && !a.is_oriented() && !a.has_area_illumination());
    assert_eq!(a.adaptive_level(), 100);
    let o = a.orient(true).unwrap();
    assert!(o.is_circular() && o.is_oriented());
    // Turning circular off turns orient off with it.
    let c = o.circular(false).unwrap();
    assert!(!c.is_circular() && !c.is_oriented());
}

#[test]
fn lightlets_sit_on_povray_s_grid() {
    // 3 × 5 lightlets: u/(3−1) − ½ and v/(5−1) − ½ of the axes.
    let a = grid(3, 5);
    let c = DVec3::new(1.0, 6.0, -2.0);
    let (a1, a2) = (DVec3::new(2.0, 0.0, 0.0), DVec3::new(0.0, 0.5, 1.5));
    for u in 0..3 {
        for v in 0..5 {
            let expected = c + a1 * (u as f64 / 2.0 - 0.5) + a2 * (v as f64 / 4.0 - 0.5);
            assert!((a.lightlet(DVec3::ZERO, u, v, [0.0; 2]) - expected).length() < 1e-15);
        }
    }
    // A one-wide axis puts its lightlets on the centre, and ignores jitter.
    let line = grid(1, 2);
    assert_eq!(line.lightlet(DVec3::ZERO, 0, 0, [0.3, 0.0]), c - a2 * 0.5);
    // Jitter moves a lightlet by that fraction of a grid step.
    let j = a.lightlet(DVec3::ZERO, 1, 2, [0.25, -0.5]);
    assert!((j - (c + a1 * (1.25 / 2.0 - 0.5) + a2 * (1.5 / 4.0 - 0.5))).length() < 1e-15);
    // Out of [-0.5, 0.5] it counts as 0, and indices wrap around the grid.
    assert_eq!(
        a.lightlet(DVec3::ZERO, 1, 2, [0.75, f64::NAN]),
        a.lightlet(DVec3::ZERO, 1, 2, [0.0; 2])
    );
    assert_eq!(
        a.lightlet(DVec3::ZERO, 4, 7, [0.0; 2]),
        a.lightlet(DVec3::ZERO, 1, 2, [0.0; 2])
    );
}

#[test]
fn circular_lightlets_lie_on_the_disc_and_orient_faces_the_point() {
    // Axes of length 2 and 2: a disc of radius 1 (the square's shells
    // mapped onto circles), its outer shell at 1.002 by POV-Ray's 0.001
    // shift of both coordinates (max(|s|, |t|) up to 0.501 of each axis).
    let s = DPointLight::new(DVec3::new(0.0, 5.0, 0.0)).unwrap();
    let a = AreaLight::new(s, DVec3::X * 2.0, DVec3::Z * 2.0, 5, 5)
        .unwrap()
        .circular(true)
        .unwrap();
    for u in 0..5 {
        for v in 0..5 {
            let o = a.lightlet(DVec3::ZERO, u, v, [0.0; 2]) - DVec3::new(0.0, 5.0, 0.0);
            assert!(o.length() <= 1.002 + 1e-12 && o.y == 0.0, "({u}, {v}): {o}");
        }
    }
    // The outer shell is on the circle of radius 1.002.
    assert!(
        ((a.lightlet(DVec3::ZERO, 4, 4, [0.0; 2]) - DVec3::new(0.0, 5.0, 0.0)).length() - 1.002)
            .abs()
            < 1e-12
    );
    // With orient, every lightlet is perpendicular to the direction from
    // the point to the centre, whatever the given axes.
    let o = a.orient(true).unwrap();
    let point = DVec3::new(3.0, 0.0, -1.0);
    let d = (DVec3::new(0.0, 5.0, 0.0) - point).normalize();
    for u in 0..5 {
        let off = o.lightlet(point, u, 2, [0.0; 2]) - DVec3::new(0.0, 5.0, 0.0);
        assert!(off.dot(d).abs() < 1e-12, "{u}: {off}");
    }
}

#[test]
fn without_area_illumination_the_light_is_the_centre_s_and_one_lightlet_is_the_light() {
    let mut rng = Rng::new(0xA2EA_0001);
    let s = spot();
    let off = grid(4, 3);
    let one = AreaLight::new(s, DVec3::X, DVec3::Z, 1, 1)
        .unwrap()
        .area_illumination(true);
    for _ in 0..2000 {
        let p = DVec3::new(
            rng.uniform(-8.0, 8.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-8.0, 8.0),
        );
        let n = DVec3::new(rng.uniform(-1.0, 1.0), 1.0, rng.uniform(-1.0, 1.0)).normalize();
        assert_eq!(off.intensity(p), s.intensity(p));
        assert_eq!(one.intensity(p), s.intensity(p));
        let nl = n.dot(s.light_direction(p));
        let expected = if nl >= 1e-10 {
            s.intensity(p) * nl
        } else {
            0.0
        };
        // `shade` normalises the (unit) normal again, moving each
        // component by an ulp: N·L moves by a few ε of Σ|N_i L_i| <= 1.
        let ulps = 4.0 * f64::EPSILON * s.intensity(p);
        assert!(
            (off.shade(p, n) - expected).abs() <= ulps,
            "{p} {n}: {} {expected}",
            off.shade(p, n)
        );
        assert!(
            (one.shade(p, n) - expected).abs() <= ulps,
            "{p} {n}: {} {expected}",
            one.shade(p, n)
        );
    }
}

#[test]
fn the_area_mean_lies_between_its_lightlets_and_in_the_light_s_range() {
    let mut rng = Rng::new(0xA2EA_0002);
    let a = grid(3, 4).area_illumination(true);
    for _ in 0..500 {
        let p = DVec3::new(rng.uniform(-8.0, 8.0), 0.0, rng.uniform(-8.0, 8.0));
        // Each lightlet is the light moved to it: its own spot at its own place.
        let values: Vec<f64> = (0..4)
            .flat_map(|v| (0..3).map(move |u| (u, v)))
            .map(|(u, v)| {
                let at = a.lightlet(p, u, v, [0.0; 2]);
                let moved = DSpotLight::builder(at, at + spot().axis())
                    .radius(15.0)
                    .falloff(35.0)
                    .tightness(3.0)
                    .fade(5.0, 2.0)
                    .build()
                    .unwrap();
                moved.intensity(p)
            })
            .collect();
        let mean = values.iter().sum::<f64>() / 12.0;
        assert!(
            (a.intensity(p) - mean).abs() <= 1e-12 * mean.max(1.0),
            "{p}: {} vs {mean}",
            a.intensity(p)
        );
        assert!((0.0..=2.0).contains(&a.intensity(p)));
    }
}

#[test]
fn every_method_is_finite_for_any_point_normal_and_jitter() {
    let mut rng = Rng::new(0xA2EA_0003);
    let lights = [
        grid(3, 3).area_illumination(true),
        grid(5, 5).orient(true).unwrap().area_illumination(true),
    ];
    let cyl = DCylinderLight::builder(DVec3::new(0.0, 4.0, 0.0), DVec3::ZERO)
        .fade(3.0, 1.5)
        .build()
        .unwrap();
    let cyl = AreaLight::new(cyl, DVec3::X, DVec3::Z, 3, 2)
        .unwrap()
        .area_illumination(true);
    let odd = [
        f64::NAN,
        f64::INFINITY,
        -f64::INFINITY,
        f64::MAX,
        -f64::MAX,
        1e-300,
        0.0,
        1e300,
    ];
    let pick = |rng: &mut Rng| {
        if rng.coin() {
            rng.pick(&odd)
        } else {
            rng.uniform(-10.0, 10.0)
        }
    };
    for _ in 0..3000 {
        let p = DVec3::new(pick(&mut rng), pick(&mut rng), pick(&mut rng));
        let n = DVec3::new(pick(&mut rng), pick(&mut rng), pick(&mut rng));
        let j = [pick(&mut rng), pick(&mut rng)];
        for a in &lights {
            assert!(
                a.intensity(p).is_finite() && a.shade(p, n).is_finite(),
                "{p} {n}"
            );
            assert!(
                a.shade_jittered(p, n, |_, _| j).is_finite()
                    && a.intensity_jittered(p, |_, _| j).is_finite()
            );
            let l = a.lightlet(p, 1, 1, j);
            assert!(l.is_finite(), "{p} {j:?}: {l}");
            let s = a.shadow(p, |_, _| j, |_| [1.0; 3]);
            assert!(s.iter().all(|c| c.is_finite()));
        }
        assert!(
            cyl.intensity(p).is_finite() && cyl.shade(p, n).is_finite(),
            "{p} {n}: {} {}",
            cyl.intensity(p),
            cyl.shade(p, n)
        );
    }
}

/// The lightlets a shadow traces, in order, for a light seen unblocked
/// everywhere.
fn traced(a: &AreaLight<DSpotLight>) -> Vec<(i64, i64)> {
    let c = a.lightlet(DVec3::ZERO, 0, 0, [0.0; 2]);
    let (step1, step2) = (
        a.lightlet(DVec3::ZERO, 1, 0, [0.0; 2]) - c,
        a.lightlet(DVec3::ZERO, 0, 1, [0.0; 2]) - c,
    );
    let mut seen = Vec::new();
    // Under the light: lit, so that POV-Ray traces.
    let s = a.shadow(
        DVec3::new(0.5, 0.0, -1.0),
        |_, _| [0.0; 2],
        |l| {
            // Recover (u, v) from the position.
            let d = l - c;
            let u = (d.dot(step1) / step1.length_squared()).round() as i64;
            let v = ((d - step1 * u as f64).dot(step2) / step2.length_squared()).round() as i64;
            seen.push((u, v));
            [1.0; 3]
        },
    );
    assert_eq!(s, [1.0; 3]);
    seen
}

#[test]
fn the_adaptive_shadow_traces_what_povray_traces_in_its_order() {
    let s = DSpotLight::new(DVec3::new(0.0, 6.0, 0.0), DVec3::ZERO, 40.0, 60.0, 0.0).unwrap();
    let a = |n1, n2, level| {
        AreaLight::new(s, DVec3::X, DVec3::Z, n1, n2)
            .unwrap()
            .adaptive(level)
    };
    // adaptive 0 and nothing in the way: the four corners only.
    assert_eq!(traced(&a(5, 5, 0)), [(0, 0), (4, 0), (0, 4), (4, 4)]);
    // 3 × 3 at level 1: corners, then the quarters [0,1]², [1,2]×[0,1],
    // [0,1]×[1,2], [1,2]², each reusing what is traced.
    assert_eq!(
        traced(&a(3, 3, 1)),
        [
            (0, 0),
            (2, 0),
            (0, 2),
            (2, 2),
            (1, 0),
            (0, 1),
            (1, 1),
            (2, 1),
            (1, 2)
        ]
    );
    // 4 × 2 at level 1: halves at floor/ceil of 1.5, i.e. u in [0,1] and
    // [2,3]; v spans 1 so it is not split.
    assert_eq!(
        traced(&a(4, 2, 1)),
        [
            (0, 0),
            (3, 0),
            (0, 1),
            (3, 1),
            (1, 0),
            (2, 0),
            (1, 1),
            (2, 1)
        ]
    );
    // POV-Ray's default level (100): every lightlet, each once.
    let all = traced(&a(5, 4, 100));
    assert_eq!(all.len(), 20);
    let mut sorted = all.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), 20);
}

#[test]
fn the_adaptive_shadow_refines_where_corners_differ_and_averages_povray_s_way() {
    let s = DSpotLight::new(DVec3::new(0.0, 6.0, 0.0), DVec3::ZERO, 40.0, 60.0, 0.0).unwrap();
    let a = AreaLight::new(s, DVec3::X * 2.0, DVec3::Z * 2.0, 3, 3)
        .unwrap()
        .adaptive(0);
    let p = DVec3::new(0.5, 0.0, -1.0);
    // Only lightlets with x < 0 are blocked: u = 0 dark.
    let mut calls = 0;
    let shadow = a.shadow(
        p,
        |_, _| [0.0; 2],
        |l| {
            calls += 1;
            if l.x < -0.5 {
                [0.0; 3]
            } else {
                [1.0; 3]
            }
        },
    );
    // The corners differ by 3 > 0.1, so the grid is split once: all 9
    // traced. Each quarter averages its four corners (0 0 1 1 → ½ for the
    // left quarters, 1 for the right ones), and the mean of the quarters
    // is ¾, where the plain mean of the 9 would be ⅔.
    assert_eq!(calls, 9);
    assert_eq!(shadow, [0.75; 3]);
    // The corners are compared scaled by the centre's attenuation without
    // area_illumination: where it is below 0.1/3, a dark half no longer
    // splits (0 1 0 1 corners: ½).
    let dim = DSpotLight::builder(DVec3::new(0.0, 6.0, 0.0), DVec3::ZERO)
        .radius(0.0)
        .falloff(60.0)
        .build()
        .unwrap();
    let edge = DVec3::new(6.0 * 59.5f64.to_radians().tan(), 0.0, 0.0);
    assert!(dim.intensity(edge) > 0.0 && dim.intensity(edge) < 0.1 / 3.0);
    let a = AreaLight::new(dim, DVec3::X * 2.0, DVec3::Z * 2.0, 3, 3)
        .unwrap()
        .adaptive(0);
    let mut calls = 0;
    let shadow = a.shadow(
        edge,
        |_, _| [0.0; 2],
        |l| {
            calls += 1;
            [if l.x < -0.5 { 0.0 } else { 1.0 }; 3]
        },
    );
    assert_eq!((calls, shadow), (4, [0.5; 3]));
    // And where it is 0, POV-Ray traces nothing.
    let mut calls = 0;
    let dark = a.shadow(
        DVec3::new(100.0, 0.0, 0.0),
        |_, _| [0.0; 2],
        |_| {
            calls += 1;
            [1.0; 3]
        },
    );
    assert_eq!((calls, dark), (0, [0.0; 3]));
}

#[test]
fn area_lights_are_attenuation_objects_with_batch_calls() {
    let a = grid(3, 3).area_illumination(true);
    let boxed: Box<dyn Attenuation<Real = f64, Point = DVec3>> = Box::new(a);
    let pts = [
        DVec3::new(0.0, 0.0, 1.0),
        DVec3::new(2.0, 0.0, 0.5),
        DVec3::new(f64::NAN, 0.0, 0.0),
    ];
    let mut out = [9.0; 3];
    boxed.intensity_points(&pts, &mut out).unwrap();
    // Within the light's own agreement of batch and scalar calls
    // (docs/accuracy.md): 2^-20.
    for (p, o) in pts.iter().zip(out) {
        assert!((o - a.intensity(*p)).abs() <= 1.0 / (1 << 20) as f64, "{p}");
    }
    assert_eq!(
        boxed.intensity_batch(&[0.0; 3], &[0.0; 2], &[0.0; 3], &mut out),
        Err(Error::LengthMismatch {
            parameter: "ys",
            expected: 3,
            found: 2
        })
    );
}

/// A set of area lights whose lightlets light what the centre's cone does
/// not: narrow spots with wide grids, a faded point grid, a cylinder grid
/// with fade, and one of each without `area_illumination`.
fn area_set(cutoff: f64) -> (spotlight::DLightSet, Vec<(spotlight::DLight, DVec3)>) {
    use spotlight::{DLight, DLightSet};
    let narrow = |x: f64| {
        DSpotLight::builder(DVec3::new(x, 5.0, 0.0), DVec3::new(x, 0.0, 0.0))
            .radius(2.0)
            .falloff(4.0)
            .build()
            .unwrap()
    };
    let lights: Vec<(DLight, DVec3)> = vec![
        (
            AreaLight::new(narrow(0.0), DVec3::X * 4.0, DVec3::Z * 4.0, 5, 5)
                .unwrap()
                .area_illumination(true)
                .into(),
            DVec3::ONE,
        ),
        (
            AreaLight::new(narrow(6.0), DVec3::X * 3.0, DVec3::Z, 4, 3)
                .unwrap()
                .orient(true)
                .unwrap()
                .area_illumination(true)
                .into(),
            DVec3::new(1.0, 0.5, 0.25),
        ),
        (
            AreaLight::new(narrow(-6.0), DVec3::X * 4.0, DVec3::Z * 4.0, 5, 5)
                .unwrap()
                .into(),
            DVec3::splat(0.5),
        ),
        (
            AreaLight::new(
                DPointLight::builder(DVec3::new(2.0, 3.0, 2.0))
                    .fade(1.0, 2.0)
                    .build()
                    .unwrap(),
                DVec3::X,
                DVec3::Z,
                3,
                3,
            )
            .unwrap()
            .area_illumination(true)
            .into(),
            DVec3::ONE,
        ),
        (
            AreaLight::new(
                DCylinderLight::builder(DVec3::new(-2.0, 4.0, -3.0), DVec3::new(-1.0, 0.0, -3.0))
                    .radius(0.5)
                    .falloff(1.0)
                    .fade(2.0, 2.0)
                    .build()
                    .unwrap(),
                DVec3::X,
                DVec3::Z,
                3,
                2,
            )
            .unwrap()
            .area_illumination(true)
            .into(),
            DVec3::ONE,
        ),
    ];
    let mut set = DLightSet::with_cutoff(cutoff).unwrap();
    for (light, colour) in &lights {
        set.push(*light, *colour).unwrap();
    }
    (set, lights)
}

/// `$body` with `$a` bound to the area light a `DLight` holds.
macro_rules! on_area {
    ($light:expr, |$a:ident| $body:expr) => {
        match $light {
            spotlight::DLight::AreaSpot($a) => $body,
            spotlight::DLight::AreaCylinder($a) => $body,
            spotlight::DLight::AreaPoint($a) => $body,
            _ => unreachable!("the set holds area lights"),
        }
    };
}

/// What an area light gives `(point, normal)`, by its own `shade`.
fn shade_of(light: &spotlight::DLight, point: DVec3, normal: DVec3) -> f64 {
    on_area!(light, |a| a.shade(point, normal))
}

/// The attenuation of an area light's own light, from its centre.
fn centre_of(light: &spotlight::DLight, point: DVec3) -> f64 {
    on_area!(light, |a| a.light().intensity(point))
}

#[test]
fn light_sets_shade_area_lights_as_their_own_shade_and_cull_none_that_arrives() {
    let (set, lights) = area_set(0.0);
    let mut rng = Rng::new(0xA2EA_0004);
    let n = 4096;
    let points: Vec<DVec3> = (0..n)
        .map(|_| DVec3::new(rng.uniform(-10.0, 10.0), 0.0, rng.uniform(-8.0, 8.0)))
        .collect();
    let normals: Vec<DVec3> = (0..n)
        .map(|_| DVec3::new(rng.uniform(-0.3, 0.3), 1.0, rng.uniform(-0.3, 0.3)).normalize())
        .collect();
    let mut out = vec![DVec3::ZERO; n];
    set.shade_points(&points, &normals, &mut out).unwrap();
    let mut lit_off_cone = 0;
    for i in 0..n {
        let want: DVec3 = lights
            .iter()
            .map(|(l, c)| *c * shade_of(l, points[i], normals[i]))
            .sum();
        assert!(
            (out[i] - want).abs().max_element() <= 1e-12 * want.max_element().max(1.0),
            "{}: {} vs {want}",
            points[i],
            out[i]
        );
        // Points a light's lightlets reach outside its centre's own reach.
        lit_off_cone += lights
            .iter()
            .filter(|(l, _)| {
                centre_of(l, points[i]) == 0.0 && shade_of(l, points[i], normals[i]) > 0.0
            })
            .count();
    }
    assert!(
        lit_off_cone > 100,
        "only {lit_off_cone} points lit off the centres' cones"
    );
}

#[test]
fn the_many_light_sampler_picks_area_lights_wherever_their_lightlets_arrive() {
    let (set, lights) = area_set(0.0);
    let ids: Vec<spotlight::LightId> = set.iter().map(|(id, _)| id).collect();
    let mut rng = Rng::new(0xA2EA_0005);
    let mut checked = 0;
    for _ in 0..4000 {
        let point = DVec3::new(rng.uniform(-10.0, 10.0), 0.0, rng.uniform(-8.0, 8.0));
        let normal = DVec3::Y;
        let mut total = 0.0;
        for (i, (light, _)) in lights.iter().enumerate() {
            let id = ids[i];
            let arrives = shade_of(light, point, normal) > 0.0;
            let p = set.light_pmf_at(point, normal, id);
            assert!(p.is_finite() && (0.0..=1.0).contains(&p));
            if arrives {
                assert!(p > 0.0, "{point}: light {i} arrives, probability 0");
                checked += 1;
            }
            total += p;
        }
        if total > 0.0 {
            assert!((total - 1.0).abs() < 1e-9, "{point}: pmfs sum to {total}");
        }
    }
    assert!(checked > 1000);
}

#[test]
fn points_only_off_centre_lightlets_reach_are_shaded_and_sampled() {
    use spotlight::DLightSet;
    // A 2°/4° spot 5 up lights a disc of radius 0.35 under its centre; its
    // lightlets, 4 either side, light the points around x = 3.5 alone.
    let narrow = DSpotLight::builder(DVec3::new(0.0, 5.0, 0.0), DVec3::ZERO)
        .radius(2.0)
        .falloff(4.0)
        .build()
        .unwrap();
    let area = AreaLight::new(narrow, DVec3::X * 8.0, DVec3::Z * 8.0, 9, 9)
        .unwrap()
        .area_illumination(true);
    let mut set = DLightSet::new();
    let id = set.push(area, DVec3::ONE).unwrap();
    let mut rng = Rng::new(0xA2EA_0006);
    let points: Vec<DVec3> = (0..512)
        .map(|_| DVec3::new(rng.uniform(3.8, 4.2), 0.0, rng.uniform(-0.2, 0.2)))
        .collect();
    let normals = vec![DVec3::Y; points.len()];
    let mut out = vec![DVec3::ZERO; points.len()];
    set.shade_points(&points, &normals, &mut out).unwrap();
    let mut lit = 0;
    for (p, o) in points.iter().zip(&out) {
        assert_eq!(narrow.intensity(*p), 0.0, "{p} is in the centre's cone");
        let want = area.shade(*p, DVec3::Y);
        assert!((o.x - want).abs() <= 1e-12, "{p}: {o} vs {want}");
        if want > 0.0 {
            lit += 1;
            assert!(
                set.light_pmf_at(*p, DVec3::Y, id) > 0.0,
                "{p}: lit, probability 0"
            );
            assert!(
                set.sample_light_at(*p, DVec3::Y, 0.5).is_some(),
                "{p}: lit, nothing sampled"
            );
        }
    }
    assert!(lit > 100, "only {lit} points lit");
}
