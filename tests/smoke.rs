mod common;
use spotlight::glam::Vec3;
use spotlight::SpotLight;

#[test]
fn doc_example() {
    let l = SpotLight::new(Vec3::ZERO, Vec3::Z, 10.0, 20.0, 7.3).unwrap();
    let r = common::RefSpot::new([0.0; 3], [0.0, 0.0, 1.0], 10.0, 20.0, 7.3);
    let mut worst = 0.0f64;
    for i in 0..100000 {
        let deg = i as f64 * 25.0 / 100000.0;
        let p = Vec3::new(
            deg.to_radians().sin() as f32,
            0.3,
            deg.to_radians().cos() as f32 * 2.0,
        );
        let pd = [p.x as f64, p.y as f64, p.z as f64];
        let e = (l.intensity(p) as f64 - r.at_point(pd)).abs();
        let tol = common::F32_PRECISE.tolerance(&r, r.angle(pd));
        worst = worst.max(e / tol);
    }
    println!("worst {worst}");
    assert!(worst <= 1.0);
}
