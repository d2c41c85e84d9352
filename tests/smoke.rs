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

#[test]
fn kernels_agree() {
    use spotlight::{Accuracy, Kernel};
    for acc in [Accuracy::Precise, Accuracy::Fast] {
        for t in [0.0f32, 7.3, 10.0, 1.0] {
            let r = common::RefSpot::new([0.0; 3], [0.0, 0.0, 1.0], 10.0, 20.0, t as f64);
            let n = 10007;
            let xs: Vec<f32> = (0..n).map(|i| (i as f32 * 0.37).sin() * 0.5).collect();
            let ys: Vec<f32> = (0..n).map(|i| (i as f32 * 0.71).cos() * 0.5).collect();
            let zs: Vec<f32> = (0..n)
                .map(|i| 1.0 + (i as f32 * 0.13).sin() * 0.1)
                .collect();
            for k in Kernel::supported() {
                let l = SpotLight::builder(Vec3::ZERO, Vec3::Z)
                    .radius(10.0)
                    .falloff(20.0)
                    .tightness(t)
                    .accuracy(acc)
                    .kernel(k)
                    .build()
                    .unwrap();
                let mut out = vec![0.0; n];
                l.intensity_batch(&xs, &ys, &zs, &mut out).unwrap();
                let mut worst = 0.0f64;
                for i in 0..n {
                    let pd = [xs[i] as f64, ys[i] as f64, zs[i] as f64];
                    let tol = if acc == Accuracy::Precise {
                        common::F32_PRECISE
                    } else {
                        common::F32_FAST
                    }
                    .tolerance(&r, r.angle(pd));
                    worst = worst.max((out[i] as f64 - r.at_point(pd)).abs() / tol);
                }
                println!("{acc:?} t={t} {k:?}: worst {worst}");
            }
        }
    }
}
