//! Builds a `SpotLight` or `DSpotLight` from raw bytes (any bit patterns,
//! either tier, any supported kernel) and evaluates it through every public
//! entry point, asserting the invariants of `tests/stability.rs`:
//!
//! - building fails only for a documented reason, with the parameter named
//!   and its value carried;
//! - every value is finite and in `[0, 1]`; exactly 0 at the light's
//!   location and for non-finite points;
//! - scalar, batch, points and cosine calls are each within the tier's bound
//!   of the independent f64 reference (`tests/common/mod.rs`), and scalar
//!   and batch agree within the exact value's range over the precise
//!   tier's angle slack plus twice the tier's absolute error;
//! - `smoothstep` of any three values is in `[0, 1]`.
//!
//! Input layout: one flag byte (bit 0: f64, bit 1: fast tier, bits 2-4:
//! kernel), then floats of the light's width: location (3), point_at (3),
//! radius, falloff, tightness, then triples of point coordinates; each
//! float of the points also serves as a cosine, and the first three as a
//! smoothstep's edges and argument.
//!
//! The input layout is its own (it predates [`super::bytes`]), so that the
//! crash inputs kept in `tests/stability.rs` and `fuzz/crashes/evaluate/`
//! keep their meaning.

use crate::common::{RefSpot, Tier, F32_FAST, F32_PRECISE, F64_PRECISE};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{smoothstep, Accuracy, DSpotLight, Error, Kernel, SpotLight};

#[derive(Clone, Copy, Debug, PartialEq)]
enum Width {
    F32,
    F64,
}

impl Width {
    fn tier(self, accuracy: Accuracy) -> Tier {
        match (self, accuracy) {
            (Width::F32, Accuracy::Precise) => F32_PRECISE,
            (Width::F32, Accuracy::Fast) => F32_FAST,
            (Width::F64, Accuracy::Precise) => F64_PRECISE,
            // The f64 fast tier promises the f32 precise bound.
            (Width::F64, Accuracy::Fast) => F32_PRECISE,
        }
    }
}

/// Floats of the light's width from the bytes, widened to f64 (exact).
fn floats(w: Width, bytes: &[u8]) -> Vec<f64> {
    match w {
        Width::F32 => bytes
            .chunks_exact(4)
            .map(|c| f64::from(f32::from_le_bytes(c.try_into().unwrap())))
            .collect(),
        Width::F64 => bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect(),
    }
}

enum Light {
    Single(SpotLight),
    Double(DSpotLight),
}

fn v32(p: [f64; 3]) -> Vec3 {
    Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)
}

impl Light {
    fn scalar(&self, p: [f64; 3]) -> f64 {
        match self {
            Light::Single(l) => f64::from(l.intensity(v32(p))),
            Light::Double(l) => l.intensity(DVec3::from(p)),
        }
    }
    /// (intensity_batch, intensity_points)
    fn batch(&self, pts: &[[f64; 3]]) -> (Vec<f64>, Vec<f64>) {
        match self {
            Light::Single(l) => {
                let c = |i: usize| pts.iter().map(|p| p[i] as f32).collect::<Vec<_>>();
                let mut out = vec![0.0f32; pts.len()];
                l.intensity_batch(&c(0), &c(1), &c(2), &mut out).unwrap();
                let vs: Vec<Vec3> = pts.iter().map(|&p| v32(p)).collect();
                let mut out2 = vec![0.0f32; pts.len()];
                l.intensity_points(&vs, &mut out2).unwrap();
                (
                    out.into_iter().map(f64::from).collect(),
                    out2.into_iter().map(f64::from).collect(),
                )
            }
            Light::Double(l) => {
                let c = |i: usize| pts.iter().map(|p| p[i]).collect::<Vec<_>>();
                let mut out = vec![0.0f64; pts.len()];
                l.intensity_batch(&c(0), &c(1), &c(2), &mut out).unwrap();
                let vs: Vec<DVec3> = pts.iter().map(|&p| DVec3::from(p)).collect();
                let mut out2 = vec![0.0f64; pts.len()];
                l.intensity_points(&vs, &mut out2).unwrap();
                (out, out2)
            }
        }
    }
    fn cos(&self, c: f64) -> f64 {
        match self {
            Light::Single(l) => f64::from(l.intensity_cos(c as f32)),
            Light::Double(l) => l.intensity_cos(c),
        }
    }
    fn cos_batch(&self, cs: &[f64]) -> Vec<f64> {
        match self {
            Light::Single(l) => {
                let c: Vec<f32> = cs.iter().map(|&c| c as f32).collect();
                let mut out = vec![0.0f32; cs.len()];
                l.intensity_cos_batch(&c, &mut out).unwrap();
                out.into_iter().map(f64::from).collect()
            }
            Light::Double(l) => {
                let mut out = vec![0.0f64; cs.len()];
                l.intensity_cos_batch(cs, &mut out).unwrap();
                out
            }
        }
    }
}

/// `to − from` scaled so that its largest component is ±1; halved first if
/// it overflows. `None` if zero.
pub fn offset(from: [f64; 3], to: [f64; 3]) -> Option<[f64; 3]> {
    let mut d = [0, 1, 2].map(|i| to[i] - from[i]);
    if d.iter().any(|c| !c.is_finite()) {
        d = [0, 1, 2].map(|i| to[i] / 2.0 - from[i] / 2.0);
    }
    let largest = d.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    (largest > 0.0).then(|| d.map(|c| c / largest))
}

/// The reference light, robust for any finite geometry.
fn reference(location: [f64; 3], point_at: [f64; 3], r: f64, f: f64, t: f64) -> RefSpot {
    let d = offset(location, point_at).unwrap();
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    RefSpot {
        location,
        axis: d.map(|c| c / len),
        // cos is periodic; fmod is exact.
        radius_deg: r % 360.0,
        falloff_deg: f % 360.0,
        tightness: t,
    }
}

/// The exact angle, or `None` at the location and for non-finite points.
fn angle(spot: &RefSpot, p: [f64; 3]) -> Option<f64> {
    if p.iter().any(|c| !c.is_finite()) {
        return None;
    }
    let d = offset(spot.location, p)?;
    let a = spot.axis;
    let k = d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
    let c = [
        d[1] * a[2] - d[2] * a[1],
        d[2] * a[0] - d[0] * a[2],
        d[0] * a[1] - d[1] * a[0],
    ];
    Some((c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt().atan2(k))
}

/// The errors these parameters may be rejected with.
fn allowed_errors(v: &[f64]) -> Vec<Error> {
    const NAMES: [&str; 9] = [
        "location.x",
        "location.y",
        "location.z",
        "point_at.x",
        "point_at.y",
        "point_at.z",
        "radius",
        "falloff",
        "tightness",
    ];
    let mut out: Vec<Error> = NAMES
        .iter()
        .zip(v)
        .filter(|(_, x)| !x.is_finite())
        .map(|(&parameter, &value)| Error::NonFinite { parameter, value })
        .collect();
    if v[8] < 0.0 && v[8].is_finite() {
        out.push(Error::Negative {
            parameter: "tightness",
            value: v[8],
        });
    }
    if v[..6].iter().all(|c| c.is_finite()) && v[..3] == v[3..6] {
        out.push(Error::NoAxis {
            point: [v[0], v[1], v[2]],
        });
    }
    out
}

fn check_smoothstep(w: Width, e0: f64, e1: f64, x: f64) {
    let s = match w {
        Width::F32 => f64::from(smoothstep(e0 as f32, e1 as f32, x as f32)),
        Width::F64 => smoothstep(e0, e1, x),
    };
    assert!(
        (0.0..=1.0).contains(&s),
        "smoothstep({e0}, {e1}, {x}) = {s}"
    );
    if !(x >= e0) {
        assert_eq!(s, 0.0, "smoothstep({e0}, {e1}, {x})");
    } else if !(x < e1) {
        assert_eq!(s, 1.0, "smoothstep({e0}, {e1}, {x})");
    }
}

/// The target's body: see the module documentation.
pub fn check(data: &[u8]) {
    let Some((&flags, rest)) = data.split_first() else {
        return;
    };
    let w = if flags & 1 == 0 {
        Width::F32
    } else {
        Width::F64
    };
    let accuracy = if flags & 2 == 0 {
        Accuracy::Precise
    } else {
        Accuracy::Fast
    };
    let kernels: Vec<Kernel> = Kernel::supported().collect();
    let kernel = kernels[usize::from(flags >> 2) % kernels.len()];
    let v = floats(w, rest);
    if v.len() < 9 {
        return;
    }
    let (params, tail) = v.split_at(9);
    if let [e0, e1, x, ..] = *tail {
        check_smoothstep(w, e0, e1, x);
    }

    let l = [params[0], params[1], params[2]];
    let a = [params[3], params[4], params[5]];
    let (r, f, t) = (params[6], params[7], params[8]);
    let built = match w {
        Width::F32 => SpotLight::builder(v32(l), v32(a))
            .radius(r as f32)
            .falloff(f as f32)
            .tightness(t as f32)
            .accuracy(accuracy)
            .kernel(kernel)
            .build()
            .map(Light::Single),
        Width::F64 => DSpotLight::builder(DVec3::from(l), DVec3::from(a))
            .radius(r)
            .falloff(f)
            .tightness(t)
            .accuracy(accuracy)
            .kernel(kernel)
            .build()
            .map(Light::Double),
    };
    let allowed = allowed_errors(params);
    let light = match built {
        Ok(light) => {
            assert!(
                allowed.is_empty(),
                "built, but must fail with one of {allowed:?}"
            );
            light
        }
        Err(e) => {
            assert!(allowed.contains(&e), "{e:?} is not one of {allowed:?}");
            let text = e.to_string();
            if let Error::NonFinite { parameter, value } | Error::Negative { parameter, value } = e
            {
                assert!(
                    text.contains(parameter) && text.contains(&value.to_string()),
                    "{text}"
                );
            }
            return;
        }
    };

    let spot = reference(l, a, r, f, t);
    let tier = w.tier(accuracy);
    // Scalar and batch each see θ within the precise tier's slack δ, and
    // each value within the tier's absolute error: they may differ by the
    // exact attenuation's range over [θ − δ, θ + δ] plus twice that error.
    let precise = w.tier(Accuracy::Precise);
    let agreement = |theta: f64| {
        let delta = theta * precise.angle_rel + precise.angle_abs;
        let inner = spot.at_angle((theta - delta).max(0.0));
        let outer = spot.at_angle((theta + delta).min(std::f64::consts::PI));
        (inner - outer).abs() + 2.0 * tier.abs
    };

    // Points: the raw triples, and the same triples as offsets from the
    // light (so that some land near it).
    let mut points: Vec<[f64; 3]> = tail.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect();
    let n = points.len();
    for i in 0..n {
        let p = points[i];
        let near = [0, 1, 2].map(|k| l[k] + p[k] * 1e-3);
        points.push(match w {
            Width::F32 => near.map(|c| f64::from(c as f32)),
            Width::F64 => near,
        });
    }
    points.push(l);

    let (batch, via_points) = light.batch(&points);
    for (i, &p) in points.iter().enumerate() {
        let s = light.scalar(p);
        let theta = angle(&spot, p);
        let want = theta.map_or(0.0, |th| spot.at_angle(th));
        let tol = theta.map_or(0.0, |th| tier.tolerance(&spot, th));
        let agree = theta.map_or(0.0, agreement);
        for (what, got) in [
            ("scalar", s),
            ("batch", batch[i]),
            ("points", via_points[i]),
        ] {
            assert!(
                (0.0..=1.0).contains(&got) && (got - want).abs() <= tol,
                "{what} {w:?} {accuracy:?} {kernel:?} light {l:?} → {a:?} r={r} f={f} t={t}: \
                 point {p:?} θ={theta:?}: got {got}, exact {want}, tolerance {tol}"
            );
        }
        assert!(
            (s - batch[i]).abs() <= agree,
            "scalar {s} vs batch {} {w:?} {accuracy:?} {kernel:?} light {l:?} → {a:?} r={r} f={f} t={t}: point {p:?}",
            batch[i]
        );
    }

    let cosines = tail;
    let cb = light.cos_batch(cosines);
    for (i, &c) in cosines.iter().enumerate() {
        let s = light.cos(c);
        let theta = (c > 0.0).then(|| c.min(1.0).acos());
        let want = theta.map_or(0.0, |th| spot.at_angle(th));
        let tol = theta.map_or(0.0, |th| tier.tolerance(&spot, th));
        for (what, got) in [("cos", s), ("cos batch", cb[i])] {
            assert!(
                (0.0..=1.0).contains(&got) && (got - want).abs() <= tol,
                "{what} {w:?} {accuracy:?} {kernel:?} r={r} f={f} t={t}: cos {c}: got {got}, exact {want}, tolerance {tol}"
            );
        }
    }
}
