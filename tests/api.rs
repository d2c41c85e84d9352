//! The public surface: defaults, getters, trait bounds, error messages.

use approx::assert_relative_eq;
use spotlight::glam::{DVec3, Vec3};
use spotlight::{Accuracy, DSpotLight, Error, Kernel, SpotLight};

fn assert_traits<T: Clone + Copy + core::fmt::Debug + PartialEq + Send + Sync>() {}

#[test]
fn light_types_are_copy_debug_partial_eq_send_sync() {
    assert_traits::<SpotLight>();
    assert_traits::<DSpotLight>();
    assert_traits::<spotlight::CylinderLight>();
    assert_traits::<spotlight::DCylinderLight>();
    assert_traits::<spotlight::PointLight>();
    assert_traits::<spotlight::DPointLight>();
}

#[test]
fn builder_defaults_are_povray_defaults() {
    let light = SpotLight::builder(Vec3::ZERO, Vec3::X).build().unwrap();
    assert_eq!(
        (light.radius(), light.falloff(), light.tightness()),
        (30.0, 45.0, 0.0)
    );
    assert_eq!(light.accuracy(), Accuracy::Precise);
    assert_eq!(light.kernel(), Kernel::best());
    let same = SpotLight::new(Vec3::ZERO, Vec3::X, 30.0, 45.0, 0.0).unwrap();
    assert_eq!(light, same);
}

#[test]
fn getters_return_the_parameters_as_given() {
    let light = DSpotLight::builder(DVec3::new(1.0, 2.0, 3.0), DVec3::new(4.0, 6.0, 3.0))
        .radius(-12.5)
        .falloff(20.0)
        .tightness(7.3)
        .accuracy(Accuracy::Fast)
        .kernel(Kernel::Portable)
        .build()
        .unwrap();
    assert_eq!(light.location(), DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(light.point_at(), DVec3::new(4.0, 6.0, 3.0));
    assert_eq!(
        (light.radius(), light.falloff(), light.tightness()),
        (-12.5, 20.0, 7.3)
    );
    assert_eq!(
        (light.accuracy(), light.kernel()),
        (Accuracy::Fast, Kernel::Portable)
    );
}

#[test]
fn axis_is_the_unit_direction_towards_point_at() {
    // (3, 4, 0) / 5, an independent computation.
    let light = DSpotLight::new(
        DVec3::new(1.0, 2.0, 3.0),
        DVec3::new(4.0, 6.0, 3.0),
        10.0,
        20.0,
        0.0,
    )
    .unwrap();
    assert_relative_eq!(
        light.axis(),
        DVec3::new(0.6, 0.8, 0.0),
        max_relative = 1e-15
    );
    let light = SpotLight::new(Vec3::ZERO, Vec3::new(1e-30, 0.0, -1e-30), 10.0, 20.0, 0.0).unwrap();
    let h = core::f32::consts::FRAC_1_SQRT_2;
    assert_relative_eq!(light.axis(), Vec3::new(h, 0.0, -h), max_relative = 1e-7);
}

#[test]
fn error_messages_name_the_parameter_and_the_value() {
    let cases = [
        (
            SpotLight::new(Vec3::new(0.0, f32::INFINITY, 0.0), Vec3::X, 30.0, 45.0, 0.0)
                .unwrap_err(),
            "location.y must be finite, got inf",
        ),
        (
            SpotLight::new(Vec3::ZERO, Vec3::X, 30.0, 45.0, -2.5).unwrap_err(),
            "tightness must be >= 0, got -2.5",
        ),
        (
            SpotLight::new(Vec3::ONE, Vec3::ONE, 30.0, 45.0, 0.0).unwrap_err(),
            "point_at equals location (1, 1, 1): the light has no direction",
        ),
    ];
    for (err, text) in cases {
        assert_eq!(err.to_string(), text);
    }
    let light = SpotLight::new(Vec3::ZERO, Vec3::X, 30.0, 45.0, 0.0).unwrap();
    let mut out = [7.0; 2];
    let err = light
        .intensity_batch(&[0.0; 2], &[0.0; 3], &[0.0; 2], &mut out)
        .unwrap_err();
    assert_eq!(
        err,
        Error::LengthMismatch {
            parameter: "ys",
            expected: 2,
            found: 3
        }
    );
    assert_eq!(
        err.to_string(),
        "ys has 3 elements, expected 2 (the first input's length)"
    );
    assert_eq!(out, [7.0; 2]);
}
