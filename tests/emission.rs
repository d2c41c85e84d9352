//! The emission API (`power`, `sample_emission`, `emission_pdf`,
//! `emission_pdf_at`, `sample_emission_batch`) on every light type,
//! against references that share no code with the crate:
//!
//! - the mpmath fixtures under `tests/fixtures/emission/` (50-digit power
//!   and exact inverse-CDF quantiles);
//! - `common/emission.rs`: the profiles written from the model in `f64`,
//!   adaptive Gauss–Legendre quadrature, SplitMix64, Mitsuba-style pooled
//!   Pearson chi-square and its survival function;
//! - `common/mod.rs`: `RefSpot` and the accuracy tiers of the attenuation.
//!
//! Run with `--nocapture` for the `SUMMARY` lines (worst ratios, chi-square
//! p-values).

// `!(err <= tol)` on purpose throughout: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod common;
#[path = "common/emission.rs"]
mod reference;

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt::Write as _;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use common::{RefSpot, Tier, F32_FAST, F32_PRECISE, F64_FAST, F64_PRECISE};
use proptest::prelude::*;
use reference::{
    add, angle_between, angle_versine, azimuth, cross, dot, frame, norm, normalized_by_inverse,
    pearson, scale, sub, versine_between, CylProfile, Rng, SpotProfile,
};
use spotlight::glam::{DVec3, Vec3};
use spotlight::{
    Accuracy, CylinderLight, DCylinderLight, DEmission, DPointLight, DSpotLight, Emission, Error,
    PointLight, SpotLight,
};

/// How many failures a test lists before it stops listing.
const MAX_LISTED: usize = 12;

fn pow2(e: i32) -> f64 {
    2f64.powi(e)
}

// ---------------------------------------------------------------------------
// The cases of the issue.

/// `light64`/`light32` on a case type: its light of either width, built
/// from the case's radius, falloff and tightness at `accuracy` (the `f32`
/// light takes them `as f32`).
macro_rules! case_lights {
    ($Case:ident, $D:ident, $L:ident) => {
        impl $Case {
            fn light64(self, location: [f64; 3], point_at: [f64; 3], accuracy: Accuracy) -> $D {
                $D::builder(DVec3::from_array(location), DVec3::from_array(point_at))
                    .radius(self.radius)
                    .falloff(self.falloff)
                    .tightness(self.tightness)
                    .accuracy(accuracy)
                    .build()
                    .unwrap_or_else(|e| panic!("{}: {e}", self.name()))
            }

            fn light32(self, location: [f64; 3], point_at: [f64; 3], accuracy: Accuracy) -> $L {
                $L::builder(vec3(location), vec3(point_at))
                    .radius(self.radius as f32)
                    .falloff(self.falloff as f32)
                    .tightness(self.tightness as f32)
                    .accuracy(accuracy)
                    .build()
                    .unwrap_or_else(|e| panic!("{}: {e}", self.name()))
            }
        }
    };
}

#[derive(Clone, Copy, Debug)]
struct SpotCase {
    radius: f64,
    falloff: f64,
    tightness: f64,
}

const fn spot(radius: f64, falloff: f64, tightness: f64) -> SpotCase {
    SpotCase {
        radius,
        falloff,
        tightness,
    }
}

/// Wide, narrow, hard edges, large tightness, radius >= 90, falloff > 90,
/// radius 0, a band ending at 90°, and the narrow band 0.1° → 0.105°.
const SPOTS: &[SpotCase] = &[
    spot(30.0, 45.0, 0.0),
    spot(30.0, 45.0, 7.3),
    spot(0.01, 0.02, 0.0),
    spot(0.01, 0.02, 10.0),
    spot(0.001, 0.002, 10.0),
    spot(20.0, 20.0, 0.0),
    spot(20.0, 10.0, 7.3),
    spot(10.0, 60.0, 100.0),
    spot(5.0, 90.0, 1000.0),
    spot(0.001, 0.0015, 1000.0),
    spot(100.0, 120.0, 7.3),
    spot(30.0, 120.0, 1.0),
    spot(0.0, 10.0, 0.0),
    spot(1.0, 89.0, 0.5),
    spot(89.0, 90.0, 0.5),
    spot(0.1, 0.105, 0.0),
];

impl SpotCase {
    /// The parameters as the `f32` light holds them.
    fn rounded(self) -> SpotCase {
        let r = |x: f64| f64::from(x as f32);
        spot(r(self.radius), r(self.falloff), r(self.tightness))
    }

    fn profile(self) -> SpotProfile {
        SpotProfile::new(self.radius, self.falloff, self.tightness)
    }

    fn reference(self, location: [f64; 3], point_at: [f64; 3]) -> RefSpot {
        RefSpot::new(
            location,
            point_at,
            self.radius,
            self.falloff,
            self.tightness,
        )
    }

    fn name(self) -> String {
        format!(
            "spot {}°/{}° t={}",
            self.radius, self.falloff, self.tightness
        )
    }
}

case_lights!(SpotCase, DSpotLight, SpotLight);

#[derive(Clone, Copy, Debug)]
struct CylCase {
    radius: f64,
    falloff: f64,
    tightness: f64,
}

const fn cyl(radius: f64, falloff: f64, tightness: f64) -> CylCase {
    CylCase {
        radius,
        falloff,
        tightness,
    }
}

/// With and without bands, a hard edge (radius > falloff), large
/// tightness, a band from almost the axis.
const CYLINDERS: &[CylCase] = &[
    cyl(0.75, 1.0, 0.0),
    cyl(0.0, 1.0, 1.0),
    cyl(0.001, 1.0, 1000.0),
    cyl(0.9, 1.0, 0.5),
    cyl(0.75, 1.0, 7.3),
    cyl(1e-5, 1.0, 0.5),
    cyl(0.3, 1.0, 100.0),
    cyl(1.5, 1.0, 7.3),
];

impl CylCase {
    fn rounded(self) -> CylCase {
        let r = |x: f64| f64::from(x as f32);
        cyl(r(self.radius), r(self.falloff), r(self.tightness))
    }

    fn profile(self) -> CylProfile {
        CylProfile::new(self.radius, self.falloff, self.tightness)
    }

    fn name(self) -> String {
        format!(
            "cylinder {}/{} t={}",
            self.radius, self.falloff, self.tightness
        )
    }
}

case_lights!(CylCase, DCylinderLight, CylinderLight);

/// Placements: `(location, point_at)`. Every coordinate is exact in `f32`.
/// The first has the axis +z from the origin; the second a tilted axis
/// ((1, 2, −2)/3, whose components are not binary fractions) from an
/// offset location, for the `f64` lights; the third the tilted axis from
/// the origin, for `f32` lights (an offset location would round the `f32`
/// ray origin by more than the angle tolerance of a unit-falloff cylinder).
const AXIS_Z: ([f64; 3], [f64; 3]) = ([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
const TILTED: ([f64; 3], [f64; 3]) = ([1.0, -2.0, 3.0], [2.0, 0.0, 1.0]);
const TILTED_AT_ORIGIN: ([f64; 3], [f64; 3]) = ([0.0, 0.0, 0.0], [1.0, 2.0, -2.0]);

fn vec3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

/// The edge-case sample coordinates of the issue.
const EDGE_U: [f64; 7] = [
    0.0,
    1.0,
    1.0 - 1.0 / 16_777_216.0,
    1.0 / 1_073_741_824.0,
    f64::NAN,
    -1.0,
    2.0,
];

// ---------------------------------------------------------------------------
// One interface over the six light types, in f64.

/// A sampled ray, widened to `f64` exactly.
#[derive(Clone, Copy, Debug)]
struct Ray {
    origin: [f64; 3],
    direction: [f64; 3],
    pdf: f64,
    weight: f64,
}

impl From<Emission> for Ray {
    fn from(e: Emission) -> Ray {
        Ray {
            origin: e.origin.as_dvec3().to_array(),
            direction: e.direction.as_dvec3().to_array(),
            pdf: f64::from(e.pdf),
            weight: f64::from(e.weight),
        }
    }
}

impl From<DEmission> for Ray {
    fn from(e: DEmission) -> Ray {
        Ray {
            origin: e.origin.to_array(),
            direction: e.direction.to_array(),
            pdf: e.pdf,
            weight: e.weight,
        }
    }
}

impl Ray {
    fn is_finite(&self) -> bool {
        self.origin
            .iter()
            .chain(&self.direction)
            .all(|c| c.is_finite())
            && self.pdf.is_finite()
            && self.weight.is_finite()
    }
}

trait Emitter {
    /// The type's machine epsilon (`2^-23` or `2^-52`).
    const EPS: f64;
    /// Unit roundoff, `EPS / 2`.
    const UNIT: f64 = Self::EPS / 2.0;
    fn sample(&self, u: [f64; 2]) -> Ray;
    /// `emission_pdf(ray.direction)`, or `emission_pdf_at(ray.origin)`
    /// for cylinders, on the ray as the light returned it.
    fn pdf_of(&self, ray: &Ray) -> f64;
    /// `emission_pdf` / `emission_pdf_at` of an `f64` vector, rounded to
    /// the light's type.
    fn pdf_at(&self, v: [f64; 3]) -> f64;
    fn power64(&self) -> f64;
    fn axis64(&self) -> [f64; 3];
    fn location64(&self) -> [f64; 3];
    fn intensity64(&self, point: [f64; 3]) -> f64;
    /// `point` rounded to the light's type, widened back.
    fn round(&self, point: [f64; 3]) -> [f64; 3];
    /// `sample_emission_batch` against scalar calls, bit for bit; returns
    /// the first difference.
    fn batch_matches_scalar(&self, u: &[[f64; 2]]) -> Result<(), String>;
    fn batch_rejects_mismatch(&self) -> bool;
}

/// Implements [`Emitter`]: `$pdf` is `emission_pdf` (of the ray's
/// `direction`) or `emission_pdf_at` (of its `origin`); `$axis` the axis
/// the light samples about.
macro_rules! emitter {
    ($Light:ty, $F:ty, $V:ident, $Rec:ty, $pdf:ident($field:ident), |$l:ident| $axis:expr) => {
        impl Emitter for $Light {
            const EPS: f64 = <$F>::EPSILON as f64;
            fn sample(&self, u: [f64; 2]) -> Ray {
                self.sample_emission([u[0] as $F, u[1] as $F]).into()
            }
            fn pdf_of(&self, ray: &Ray) -> f64 {
                self.pdf_at(ray.$field)
            }
            fn pdf_at(&self, v: [f64; 3]) -> f64 {
                f64::from(self.$pdf($V::from_array(v.map(|c| c as $F))))
            }
            fn power64(&self) -> f64 {
                f64::from(self.power())
            }
            fn axis64(&self) -> [f64; 3] {
                let $l = self;
                $axis
            }
            fn location64(&self) -> [f64; 3] {
                self.location().to_array().map(f64::from)
            }
            fn intensity64(&self, point: [f64; 3]) -> f64 {
                f64::from(self.intensity($V::from_array(point.map(|c| c as $F))))
            }
            fn round(&self, point: [f64; 3]) -> [f64; 3] {
                point.map(|c| c as $F as f64)
            }
            fn batch_matches_scalar(&self, u: &[[f64; 2]]) -> Result<(), String> {
                let u: Vec<[$F; 2]> = u.iter().map(|u| [u[0] as $F, u[1] as $F]).collect();
                let mut out = vec![<$Rec>::default(); u.len()];
                self.sample_emission_batch(&u, &mut out)
                    .map_err(|e| format!("batch failed: {e}"))?;
                for (i, (u, got)) in u.iter().zip(&out).enumerate() {
                    let want = self.sample_emission(*u);
                    let bits = |e: &$Rec| {
                        let mut b: Vec<u64> = Vec::new();
                        b.extend(e.origin.to_array().map(|c| c.to_bits() as u64));
                        b.extend(e.direction.to_array().map(|c| c.to_bits() as u64));
                        b.push(e.pdf.to_bits() as u64);
                        b.push(e.weight.to_bits() as u64);
                        b
                    };
                    if bits(got) != bits(&want) {
                        return Err(format!(
                            "element {i}, u = {u:?}: batch {got:?}, scalar {want:?}"
                        ));
                    }
                }
                Ok(())
            }
            fn batch_rejects_mismatch(&self) -> bool {
                let u = [[0.5 as $F, 0.5 as $F]; 3];
                let mut short = [<$Rec>::default(); 2];
                let mut long = [<$Rec>::default(); 4];
                let errs = matches!(
                    self.sample_emission_batch(&u, &mut short),
                    Err(Error::LengthMismatch { .. })
                ) && matches!(
                    self.sample_emission_batch(&u, &mut long),
                    Err(Error::LengthMismatch { .. })
                );
                // LengthMismatch leaves `out` untouched.
                let untouched = short.iter().chain(&long).all(|e| *e == <$Rec>::default());
                errs && untouched
            }
        }
    };
}

emitter!(
    SpotLight,
    f32,
    Vec3,
    Emission,
    emission_pdf(direction),
    |l| l.axis().as_dvec3().to_array()
);
emitter!(
    DSpotLight,
    f64,
    DVec3,
    DEmission,
    emission_pdf(direction),
    |l| l.axis().to_array()
);
emitter!(
    CylinderLight,
    f32,
    Vec3,
    Emission,
    emission_pdf_at(origin),
    |l| l.axis().as_dvec3().to_array()
);
emitter!(
    DCylinderLight,
    f64,
    DVec3,
    DEmission,
    emission_pdf_at(origin),
    |l| l.axis().to_array()
);
emitter!(
    PointLight,
    f32,
    Vec3,
    Emission,
    emission_pdf(direction),
    |_l| [0.0, 0.0, 1.0]
);
emitter!(
    DPointLight,
    f64,
    DVec3,
    DEmission,
    emission_pdf(direction),
    |_l| [0.0, 0.0, 1.0]
);

// ---------------------------------------------------------------------------
// Fixtures.

/// The numeric rows of a fixture file (`#` lines and blank lines skipped),
/// each checked to have `columns` fields.
fn fixture(name: &str, columns: usize) -> Vec<Vec<f64>> {
    let path = format!(
        "{}/tests/fixtures/emission/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let rows: Vec<Vec<f64>> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .map(|(n, l)| {
            let row: Vec<f64> = l
                .split_whitespace()
                .map(|x| {
                    x.parse()
                        .unwrap_or_else(|e| panic!("{path}:{}: {x:?}: {e}", n + 1))
                })
                .collect();
            assert_eq!(row.len(), columns, "{path}:{}: {l:?}", n + 1);
            row
        })
        .collect();
    assert!(!rows.is_empty(), "{path}: no rows");
    rows
}

/// A failure list that stops growing after [`MAX_LISTED`] entries.
#[derive(Default)]
struct Failures {
    count: usize,
    text: String,
}

impl Failures {
    fn add(&mut self, line: impl FnOnce() -> String) {
        self.count += 1;
        if self.count <= MAX_LISTED {
            self.text.push_str("\n  ");
            self.text.push_str(&line());
        }
    }

    fn check(&self, what: &str) {
        assert!(
            self.count == 0,
            "{what}: {} failures (first {}):{}",
            self.count,
            self.count.min(MAX_LISTED),
            self.text
        );
    }
}

/// The worst of a ratio, with where it happened.
#[derive(Default)]
struct Worst {
    value: f64,
    at: String,
}

impl Worst {
    fn see(&mut self, value: f64, at: impl FnOnce() -> String) {
        if value > self.value || (self.at.is_empty() && value >= self.value) {
            self.value = value;
            self.at = at();
        }
    }
}

// ---------------------------------------------------------------------------
// 0. The references themselves.

/// The helpers in `common/emission.rs` are checked on closed forms before
/// they judge the crate: Gauss–Legendre is exact for polynomials, the
/// chi-square survival function matches closed forms for even degrees of
/// freedom, the profiles' masses match closed forms, and the quadrature
/// power matches the mpmath fixtures.
#[test]
fn references_are_sound() {
    let gl = reference::GaussLegendre::new(20);
    let poly = |x: f64| 3.0 * x.powi(39) - 2.0 * x.powi(10) + 1.0;
    // ∫₀² of it: 3·2^40/40 − 2·2^11/11 + 2.
    let want = 3.0 * 2f64.powi(40) / 40.0 - 2.0 * 2f64.powi(11) / 11.0 + 2.0;
    let got = gl.integrate(&poly, 0.0, 2.0);
    assert!((got - want).abs() <= 1e-13 * want, "GL20: {got} vs {want}");

    for x in [0.1, 1.0, 3.7, 20.0, 80.0] {
        let q2 = reference::chi2_sf(x, 2);
        let q4 = reference::chi2_sf(x, 4);
        let q6 = reference::chi2_sf(x, 6);
        let h = x / 2.0;
        let w2 = (-h).exp();
        let w4 = w2 * (1.0 + h);
        let w6 = w2 * (1.0 + h + h * h / 2.0);
        for (got, want, dof) in [(q2, w2, 2), (q4, w4, 4), (q6, w6, 6)] {
            assert!(
                (got - want).abs() <= 1e-12 * want.max(1e-300),
                "chi2_sf({x}, {dof}) = {got}, want {want}"
            );
        }
    }
    // Large dof: the median of chi²(k) is about k(1 − 2/(9k))³.
    for k in [100usize, 639] {
        let median = k as f64 * (1.0 - 2.0 / (9.0 * k as f64)).powi(3);
        let q = reference::chi2_sf(median, k);
        assert!(
            (q - 0.5).abs() < 2e-3,
            "chi2_sf(median {median}, {k}) = {q}"
        );
    }

    // Tightness 0: the power is 2π(vR + (vF − vR)/2) (the smoothstep
    // averages 1/2); with no band, 2π vR.
    for (r, f) in [(30.0, 45.0), (0.001, 0.002), (0.0, 10.0), (1.0, 89.0)] {
        let p = SpotProfile::new(r, f, 0.0);
        let want = TAU * (p.v_r + (p.v_f - p.v_r) / 2.0);
        let got = p.power();
        assert!(
            (got - want).abs() <= 1e-14 * want,
            "{r}/{f}: {got} vs {want}"
        );
    }
    let p = SpotProfile::new(20.0, 10.0, 3.0);
    // ∫₀^vR (1 − v)³ dv = (1 − (1 − vR)⁴)/4.
    let want = TAU * (1.0 - (1.0 - p.v_r).powi(4)) / 4.0;
    assert!((p.power() - want).abs() <= 1e-14 * want);
    // Cylinder, no band: 2π F² ∫ x(1 − x)^t dx = 2π F² / ((t + 1)(t + 2)).
    for t in [0.0, 1.0, 7.3, 1000.0] {
        let c = CylProfile::new(0.0, 2.0, t);
        let want = TAU * 4.0 / ((t + 1.0) * (t + 2.0));
        assert!((c.power() - want).abs() <= 1e-13 * want, "t={t}");
    }

    // The quadrature against the fixtures: this is what makes the
    // chi-square's expected counts trustworthy.
    let mut worst = Worst::default();
    for row in fixture("spot_power.txt", 4) {
        let got = SpotProfile::new(row[0], row[1], row[2]).power();
        let rel = if row[3] == 0.0 {
            got.abs()
        } else {
            (got - row[3]).abs() / row[3]
        };
        worst.see(rel, || format!("spot {row:?}: {got:e}"));
    }
    for row in fixture("cylinder_power.txt", 4) {
        let got = CylProfile::new(row[0], row[1], row[2]).power();
        let rel = (got - row[3]).abs() / row[3];
        worst.see(rel, || format!("cylinder {row:?}: {got:e}"));
    }
    println!(
        "SUMMARY reference quadrature power vs fixtures: worst rel {:.2e} ({})",
        worst.value, worst.at
    );
    assert!(
        worst.value < 1e-11,
        "reference quadrature off the fixtures: {:e} at {}",
        worst.value,
        worst.at
    );
}

// ---------------------------------------------------------------------------
// 1. power() against the fixtures.

#[test]
fn power_matches_fixtures() {
    const F64_BOUND: f64 = 3.552713678800501e-15; // 2^-48
    const F32_BOUND: f64 = 1.1920928955078125e-7; // 2^-23
    let ulp53 = pow2(-53);
    let mut failures = Failures::default();
    let (mut worst64, mut worst32) = (Worst::default(), Worst::default());
    let rel = |got: f64, want: f64| {
        if want == 0.0 {
            if got == 0.0 {
                0.0
            } else {
                f64::INFINITY
            }
        } else {
            (got - want).abs() / want
        }
    };
    let mut check = |kind: &str, row: &[f64], p64: f64, p32: f64| {
        let want = row[3];
        let (r64, r32) = (rel(p64, want), rel(p32, want));
        let at = || format!("{kind} R={} F={} t={}", row[0], row[1], row[2]);
        worst64.see(r64, || format!("{}: {p64:e} vs {want:e}", at()));
        worst32.see(r32, || format!("{}: {p32:e} vs {want:e}", at()));
        if !(r64 <= F64_BOUND) {
            failures.add(|| {
                format!(
                    "f64 {}: power {p64:e}, fixture {want:e}, rel {:.2}·2^-53",
                    at(),
                    r64 / ulp53
                )
            });
        }
        if !(r32 <= F32_BOUND) {
            failures.add(|| {
                format!(
                    "f32 {}: power {p32:e}, fixture {want:e}, rel {:.2}·2^-53",
                    at(),
                    r32 / ulp53
                )
            });
        }
    };
    let spot_rows = fixture("spot_power.txt", 4);
    for row in &spot_rows {
        let c = spot(row[0], row[1], row[2]);
        let p64 = c.light64(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise).power();
        let p32 = c.light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise).power();
        check("spot", row, p64, f64::from(p32));
    }
    let cyl_rows = fixture("cylinder_power.txt", 4);
    for row in &cyl_rows {
        let c = cyl(row[0], row[1], row[2]);
        let p64 = c.light64(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise).power();
        let p32 = c.light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise).power();
        check("cylinder", row, p64, f64::from(p32));
    }
    // Point lights: 4π.
    let p64 = DPointLight::new(DVec3::new(1.0, 2.0, 3.0)).unwrap().power();
    let p32 = f64::from(PointLight::new(Vec3::ZERO).unwrap().power());
    check("point", &[0.0, 0.0, 0.0, 2.0 * TAU], p64, p32);
    println!(
        "SUMMARY power f64: {} spot + {} cylinder fixtures, worst rel error {:.2}·2^-53 (bound 2^-48 = 32·2^-53) at {}",
        spot_rows.len(),
        cyl_rows.len(),
        worst64.value / ulp53,
        worst64.at
    );
    println!(
        "SUMMARY power f32: worst rel error {:.2}·2^-53 (= {:.3}·2^-24; bound 2^-23 = 2^30·2^-53) at {}",
        worst32.value / ulp53,
        worst32.value / pow2(-24),
        worst32.at
    );
    failures.check("power() against tests/fixtures/emission");
}

/// The grid of [`power_matches_quadrature_over_a_grid`]: tightnesses.
const GRID_TIGHTNESS: [f64; 8] = [
    0.0,
    0.5,
    1.0,
    2.721_465_424_296_223,
    7.3,
    10.0,
    100.0,
    1000.0,
];

/// Spot radii of the grid.
const GRID_RADII: [f64; 13] = [
    0.0,
    0.001,
    0.01,
    0.1,
    1.0,
    10.0,
    30.0,
    54.789_669_095_675_7,
    80.0,
    89.0,
    89.9,
    90.0,
    100.0,
];

/// Spot falloffs of the grid; those past 90° are tested separately.
const GRID_FALLOFFS: [f64; 20] = [
    0.0,
    0.0015,
    0.02,
    0.105,
    5.0,
    20.0,
    45.0,
    60.0,
    85.0,
    89.99,
    90.0,
    90.5,
    94.95,
    98.4,
    99.15,
    110.069_326_546_676_86,
    113.431_178_455_513_06,
    120.0,
    150.0,
    180.0,
];

/// `power()` of spots with the grid's radii and `falloffs` against the
/// reference quadrature.
fn spot_power_grid(falloffs: impl Fn(f64) -> bool, failures: &mut Failures, worst: &mut Worst) {
    for &r in &GRID_RADII {
        for &f in GRID_FALLOFFS.iter().filter(|f| falloffs(**f)) {
            for &t in &GRID_TIGHTNESS {
                let c = spot(r, f, t);
                let want = c.profile().power();
                let got = c.light64(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise).power();
                // Radius and falloff 0 light only the axis: power 0.
                let rel = if want == 0.0 && got == 0.0 {
                    0.0
                } else {
                    (got - want).abs() / want
                };
                worst.see(if rel.is_nan() { f64::INFINITY } else { rel }, || c.name());
                if !(rel <= 1e-12) {
                    failures.add(|| format!("{}: power {got:e}, quadrature {want:e}", c.name()));
                }
            }
        }
    }
}

/// Beyond the fixtures: `power()` over a grid of parameters against the
/// reference's own quadrature (which matches the fixtures to about 4e-15,
/// see `references_are_sound`; hence the 1e-12 here). Spots with falloff
/// up to 90°, and cylinders.
#[test]
fn power_matches_quadrature_over_a_grid() {
    let mut failures = Failures::default();
    let mut worst = Worst::default();
    spot_power_grid(|f| f <= 90.0, &mut failures, &mut worst);
    for &x in &[0.0, 1e-5, 0.001, 0.3, 0.75, 0.9, 0.99999, 1.0, 1.5] {
        for &f in &[0.001, 1.0, 1234.5] {
            for &t in &GRID_TIGHTNESS {
                let c = cyl(x * f, f, t);
                let want = c.profile().power();
                let got = c.light64(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise).power();
                let rel = (got - want).abs() / want;
                worst.see(if rel.is_nan() { f64::INFINITY } else { rel }, || c.name());
                if !(rel <= 1e-12) {
                    failures.add(|| format!("{}: power {got:e}, quadrature {want:e}", c.name()));
                }
            }
        }
    }
    println!(
        "SUMMARY power grid: worst rel error against quadrature {:.2e} ({})",
        worst.value, worst.at
    );
    failures.check("power() against quadrature over a parameter grid");
}

/// The grid's spots whose falloff passes 90° (the band cut at 90°), which
/// the fixtures do not cover.
#[test]
fn power_matches_quadrature_falloff_past_90() {
    let mut failures = Failures::default();
    let mut worst = Worst::default();
    spot_power_grid(|f| f > 90.0, &mut failures, &mut worst);
    println!(
        "SUMMARY power grid past 90°: worst rel error against quadrature {:.2e} ({})",
        worst.value, worst.at
    );
    failures.check("power() against quadrature, falloff past 90°");
}

// ---------------------------------------------------------------------------
// 2. Quantiles against the fixtures.

/// The tier's angle tolerance at angle (or `ρ/F`) `x`.
fn angle_tolerance(tier: &Tier, x: f64) -> f64 {
    x * tier.angle_rel + tier.angle_abs
}

fn spot_quantile_error<L: Emitter>(light: &L, u: f64, theta_want: f64) -> (f64, f64) {
    let ray = light.sample([u, 0.0]);
    let theta = angle_between(ray.direction, light.axis64());
    ((theta - theta_want).abs(), theta)
}

fn cylinder_distance(origin: [f64; 3], location: [f64; 3], axis: [f64; 3]) -> f64 {
    norm(cross(sub(origin, location), axis))
}

#[test]
fn quantiles_match_fixtures() {
    let tiers = [
        (Accuracy::Precise, "Precise", F64_PRECISE, F32_PRECISE),
        (Accuracy::Fast, "Fast", F64_FAST, F32_FAST),
    ];
    let mut failures = Failures::default();
    let mut summary = String::new();

    let spot_rows = fixture("spot_quantile.txt", 6);
    let cyl_rows = fixture("cylinder_quantile.txt", 5);
    for (accuracy, tier_name, tier64, tier32) in tiers {
        let (mut w64, mut w32) = (Worst::default(), Worst::default());
        for row in &spot_rows {
            let (c, u, theta_want) = (spot(row[0], row[1], row[2]), row[3], row[4]);
            for (loc, at) in [AXIS_Z, TILTED] {
                let light = c.light64(loc, at, accuracy);
                let (err, got) = spot_quantile_error(&light, u, theta_want);
                let tol = angle_tolerance(&tier64, theta_want);
                w64.see(err / tol, || {
                    format!("{} u={u} placement {loc:?}", c.name())
                });
                if !(err <= tol) {
                    failures.add(|| {
                        format!(
                            "f64 {tier_name} {} placement {loc:?} u={u}: θ = {got:.17e}, fixture {theta_want:.17e}, error {err:.3e} > tolerance {tol:.3e}",
                            c.name()
                        )
                    });
                }
            }
            for (loc, at) in [AXIS_Z, TILTED_AT_ORIGIN] {
                let light = c.light32(loc, at, accuracy);
                let (err, got) = spot_quantile_error(&light, u, theta_want);
                let tol = angle_tolerance(&tier32, theta_want);
                w32.see(err / tol, || format!("{} u={u} axis {at:?}", c.name()));
                if !(err <= tol) {
                    failures.add(|| {
                        format!(
                            "f32 {tier_name} {} axis {at:?} u={u}: θ = {got:.9e}, fixture {theta_want:.9e}, error {err:.3e} > tolerance {tol:.3e}",
                            c.name()
                        )
                    });
                }
            }
        }
        let _ = writeln!(
            summary,
            "SUMMARY quantile spot {tier_name}: {} rows, worst error/tolerance f64 {:.4} ({}), f32 {:.4} ({})",
            spot_rows.len(),
            w64.value,
            w64.at,
            w32.value,
            w32.at
        );

        let (mut w64, mut w32) = (Worst::default(), Worst::default());
        for row in &cyl_rows {
            let (c, u, rho_want) = (cyl(row[0], row[1], row[2]), row[3], row[4]);
            let tol = |tier: &Tier| rho_want * tier.angle_rel + c.falloff * tier.angle_abs;
            for (loc, at) in [AXIS_Z, TILTED] {
                let light = c.light64(loc, at, accuracy);
                let ray = light.sample([u, 0.0]);
                let got = cylinder_distance(ray.origin, light.location64(), light.axis64());
                let (err, tol) = ((got - rho_want).abs(), tol(&tier64));
                w64.see(err / tol, || {
                    format!("{} u={u} placement {loc:?}", c.name())
                });
                if !(err <= tol) {
                    failures.add(|| {
                        format!(
                            "f64 {tier_name} {} placement {loc:?} u={u}: ρ = {got:.17e}, fixture {rho_want:.17e}, error {err:.3e} > tolerance {tol:.3e}",
                            c.name()
                        )
                    });
                }
            }
            for (loc, at) in [AXIS_Z, TILTED_AT_ORIGIN] {
                let light = c.light32(loc, at, accuracy);
                let ray = light.sample([u, 0.0]);
                let got = cylinder_distance(ray.origin, light.location64(), light.axis64());
                let (err, tol) = ((got - rho_want).abs(), tol(&tier32));
                w32.see(err / tol, || format!("{} u={u} axis {at:?}", c.name()));
                if !(err <= tol) {
                    failures.add(|| {
                        format!(
                            "f32 {tier_name} {} axis {at:?} u={u}: ρ = {got:.9e}, fixture {rho_want:.9e}, error {err:.3e} > tolerance {tol:.3e}",
                            c.name()
                        )
                    });
                }
            }
        }
        let _ = writeln!(
            summary,
            "SUMMARY quantile cylinder {tier_name}: {} rows, worst error/tolerance f64 {:.4} ({}), f32 {:.4} ({})",
            cyl_rows.len(),
            w64.value,
            w64.at,
            w32.value,
            w32.at
        );
    }
    print!("{summary}");
    failures.check("sample_emission quantiles against tests/fixtures/emission");
}

// ---------------------------------------------------------------------------
// 3. Chi-square goodness of fit.

/// Samples per chi-square case.
const CHI2_SAMPLES: usize = 1_000_000;
/// Bins along the profile's variable (plus one overflow cell) and in φ.
const CHI2_RADIAL_BINS: usize = 40;
const CHI2_AZIMUTH_BINS: usize = 16;
/// The family-wise significance level.
const CHI2_ALPHA: f64 = 1e-3;

#[derive(Clone, Copy, Debug)]
enum Chi2Case {
    Spot(SpotCase, ([f64; 3], [f64; 3])),
    Cylinder(CylCase, ([f64; 3], [f64; 3])),
    Point,
}

impl Chi2Case {
    fn name(&self) -> String {
        match self {
            Chi2Case::Spot(c, p) => format!("{} placement {p:?}", c.name()),
            Chi2Case::Cylinder(c, p) => format!("{} placement {p:?}", c.name()),
            Chi2Case::Point => "point light".to_string(),
        }
    }
}

/// The histogram of one case: `CHI2_RADIAL_BINS × CHI2_AZIMUTH_BINS` cells
/// over `[lo, end]` of the radial variable, one overflow cell over
/// `[end, lit]` (a tail below `1e-9` of the mass), and a count of samples
/// beyond the lit region (where the expected mass is 0).
struct Histogram {
    lo: f64,
    end: f64,
    lit: f64,
    /// The largest value still counted as lit: `lit` plus the tier's angle
    /// tolerance (in the histogram's variable).
    lit_allowed: f64,
    counts: Vec<u64>,
    outside: u64,
    worst_outside: f64,
}

impl Histogram {
    fn new(lo: f64, end: f64, lit: f64, lit_allowed: f64) -> Self {
        Histogram {
            lo,
            end,
            lit,
            lit_allowed,
            counts: vec![0; CHI2_RADIAL_BINS * CHI2_AZIMUTH_BINS + 1],
            outside: 0,
            worst_outside: f64::NEG_INFINITY,
        }
    }

    fn add(&mut self, s: f64, phi: f64) {
        if !(s >= self.lo && s <= self.lit_allowed) {
            self.outside += 1;
            self.worst_outside = self
                .worst_outside
                .max(if s.is_nan() { f64::INFINITY } else { s });
            return;
        }
        if s > self.end && self.end < self.lit {
            *self.counts.last_mut().unwrap() += 1;
            return;
        }
        let i = (((s - self.lo) / (self.end - self.lo) * CHI2_RADIAL_BINS as f64) as usize)
            .min(CHI2_RADIAL_BINS - 1);
        let j = ((phi / TAU * CHI2_AZIMUTH_BINS as f64) as usize).min(CHI2_AZIMUTH_BINS - 1);
        self.counts[i * CHI2_AZIMUTH_BINS + j] += 1;
    }

    /// Expected counts from the mass on each radial bin (φ is uniform).
    fn expected(&self, mass: impl Fn(f64, f64) -> f64, n: usize) -> Vec<f64> {
        let total = mass(self.lo, self.lit);
        let width = (self.end - self.lo) / CHI2_RADIAL_BINS as f64;
        let mut exp = Vec::with_capacity(self.counts.len());
        for i in 0..CHI2_RADIAL_BINS {
            let a = self.lo + width * i as f64;
            let b = if i + 1 == CHI2_RADIAL_BINS {
                self.end
            } else {
                self.lo + width * (i + 1) as f64
            };
            let cell = n as f64 * mass(a, b) / total / CHI2_AZIMUTH_BINS as f64;
            exp.extend(std::iter::repeat_n(cell, CHI2_AZIMUTH_BINS));
        }
        exp.push(n as f64 * mass(self.end, self.lit) / total);
        exp
    }
}

/// Runs one chi-square case: `CHI2_SAMPLES` draws from the `f64` light
/// with SplitMix64 coordinates, histogrammed and tested against the
/// reference profile's cell masses.
fn chi2_case(case: Chi2Case, seed: u64, alpha: f64) -> (String, Option<String>) {
    let mut rng = Rng::new(seed);
    let mut draw = || [rng.unit(), rng.unit()];
    let n = CHI2_SAMPLES;
    let (hist, expected) = match case {
        Chi2Case::Spot(c, (loc, at)) => {
            let light = c.light64(loc, at, Accuracy::Precise);
            let axis = light.axis().to_array();
            let fr = frame(axis);
            let prof = c.profile();
            let theta_lit = prof.theta_lit();
            let allowed = angle_versine(theta_lit + angle_tolerance(&F64_PRECISE, theta_lit));
            let mut h = Histogram::new(0.0, prof.histogram_end(), prof.v_lit, allowed);
            for _ in 0..n {
                let d = light.sample_emission(draw()).direction.to_array();
                h.add(versine_between(d, axis), azimuth(d, fr));
            }
            let exp = h.expected(|a, b| prof.mass_between(a, b), n);
            (h, exp)
        }
        Chi2Case::Cylinder(c, (loc, at)) => {
            let light = c.light64(loc, at, Accuracy::Precise);
            let axis = light.axis().to_array();
            let location = light.location().to_array();
            let fr = frame(axis);
            let prof = c.profile();
            let allowed = 1.0 + angle_tolerance(&F64_PRECISE, 1.0);
            let mut h = Histogram::new(0.0, prof.histogram_end(), 1.0, allowed);
            for _ in 0..n {
                let o = light.sample_emission(draw()).origin.to_array();
                let d = sub(o, location);
                h.add(
                    cylinder_distance(o, location, axis) / c.falloff,
                    azimuth(d, fr),
                );
            }
            let exp = h.expected(|a, b| prof.mass_between(a, b), n);
            (h, exp)
        }
        Chi2Case::Point => {
            let light = DPointLight::new(DVec3::new(1.0, -2.0, 3.0)).unwrap();
            let z = [0.0, 0.0, 1.0];
            let fr = frame(z);
            // The histogram's variable is cos θ; its lowest value is −1.
            let mut h = Histogram::new(-1.0, 1.0, 1.0, 1.0 + 4.0 * f64::EPSILON);
            for _ in 0..n {
                let d = light.sample_emission(draw()).direction.to_array();
                h.add(dot(d, z), azimuth(d, fr));
            }
            let exp = h.expected(|a, b| b - a, n);
            (h, exp)
        }
    };
    let test = pearson(&hist.counts, &expected, 5.0);
    if let Some(control) = control_profile(case) {
        // The control: the same samples against a slightly wrong profile
        // must be rejected, or the test has no power.
        let wrong = hist.expected(control, n);
        let wrong_test = pearson(&hist.counts, &wrong, 5.0);
        if wrong_test.p >= alpha {
            return (
                String::new(),
                Some(format!(
                    "{}: the control (a wrong profile) was not rejected: p = {:.3e}",
                    case.name(),
                    wrong_test.p
                )),
            );
        }
    }
    let line = format!(
        "SUMMARY chi2 {}: dof {}, statistic {:.1}, p = {:.4} ({} cells pooled, histogram to {:.6e} of lit {:.6e})",
        case.name(),
        test.dof,
        test.statistic,
        test.p,
        test.pooled_cells,
        hist.end,
        hist.lit
    );
    let mut problems = Vec::new();
    if test.p < alpha {
        problems.push(format!(
            "p = {:.3e} < {alpha:.3e} (statistic {:.1}, dof {})",
            test.p, test.statistic, test.dof
        ));
    }
    if test.impossible > 0 {
        problems.push(format!(
            "{} samples in cells of zero expected mass",
            test.impossible
        ));
    }
    if hist.outside > 0 {
        problems.push(format!(
            "{} samples outside the lit region [{}, {}] (worst {:e})",
            hist.outside, hist.lo, hist.lit_allowed, hist.worst_outside
        ));
    }
    let failure =
        (!problems.is_empty()).then(|| format!("{}: {}", case.name(), problems.join("; ")));
    (line, failure)
}

/// For two cases, a profile that is slightly off (tightness 7.3 → 7.0,
/// falloff 45° → 44.5°, cylinder radius 0.75 → 0.74): the chi-square test
/// must reject it on the same samples.
fn control_profile(case: Chi2Case) -> Option<Box<dyn Fn(f64, f64) -> f64>> {
    match case {
        Chi2Case::Spot(c, _) if c.radius == 30.0 && c.tightness == 7.3 => {
            let p = spot(30.0, 44.5, 7.0).profile();
            Some(Box::new(move |a, b| p.mass_between(a, b)))
        }
        Chi2Case::Cylinder(c, _) if c.radius == 0.75 && c.tightness == 0.0 => {
            let p = cyl(0.74, 1.0, 0.0).profile();
            Some(Box::new(move |a, b| p.mass_between(a, b)))
        }
        _ => None,
    }
}

#[test]
fn samples_pass_chi_square() {
    let mut cases: Vec<Chi2Case> = Vec::new();
    for (i, c) in SPOTS.iter().enumerate() {
        // Every other case on a tilted axis, so φ is measured in a frame
        // unrelated to the crate's.
        cases.push(Chi2Case::Spot(*c, if i % 2 == 0 { AXIS_Z } else { TILTED }));
    }
    for (i, c) in CYLINDERS.iter().enumerate() {
        cases.push(Chi2Case::Cylinder(
            *c,
            if i % 2 == 0 { TILTED } else { AXIS_Z },
        ));
    }
    cases.push(Chi2Case::Point);
    // Šidák: the family of cases keeps a false-alarm rate of CHI2_ALPHA.
    let alpha = 1.0 - (1.0 - CHI2_ALPHA).powf(1.0 / cases.len() as f64);

    let next = AtomicUsize::new(0);
    let results = Mutex::new(vec![None; cases.len()]);
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get().min(4));
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= cases.len() {
                    break;
                }
                let r = chi2_case(cases[i], 0x5EED_0000 + i as u64, alpha);
                results.lock().unwrap()[i] = Some(r);
            });
        }
    });
    let mut failures = Failures::default();
    for r in results.into_inner().unwrap() {
        let (line, failure) = r.expect("every case ran");
        println!("{line}");
        if let Some(f) = failure {
            failures.add(|| f);
        }
    }
    println!(
        "SUMMARY chi2: {} cases of {CHI2_SAMPLES} samples, per-case alpha {alpha:.3e} (Šidák, family {CHI2_ALPHA})",
        cases.len()
    );
    failures.check("chi-square goodness of fit");
}

// ---------------------------------------------------------------------------
// 4. The densities integrate to 1.

/// `∫ emission_pdf dω` over the sphere at azimuth φ (the profile is
/// symmetric, so `2π ∫₀^π pdf(θ, φ) sin θ dθ`), by adaptive Gauss–Legendre
/// with breaks at the radius, the falloff and 90°.
fn sphere_integral<L: Emitter>(light: &L, c: SpotCase, phi: f64) -> f64 {
    // The f32 density is rounded to 2^-24: converge to 1e-7 of a piece.
    let rel = if L::EPS > 1e-10 { 1e-7 } else { 2e-13 };
    let a = light.axis64();
    let fr = frame(a);
    let mut breaks: Vec<f64> = [c.radius, c.falloff]
        .iter()
        .map(|d| d.abs().to_radians())
        .filter(|t| *t > 0.0 && *t < PI)
        .collect();
    breaks.push(FRAC_PI_2);
    breaks.sort_by(f64::total_cmp);
    TAU * reference::integrate_pieces_to(
        |theta| light.pdf_at(reference::direction(a, fr, theta, phi)) * theta.sin(),
        &breaks,
        0.0,
        PI,
        1e-15,
        rel,
    )
}

/// `∫ emission_pdf_at dA` over the plane through the location, out to 1.5
/// falloffs (nothing is lit beyond 1), at azimuth φ.
fn disc_integral<L: Emitter>(light: &L, c: CylCase, phi: f64) -> f64 {
    let rel = if L::EPS > 1e-10 { 1e-7 } else { 2e-13 };
    let a = light.axis64();
    let l = light.location64();
    let (e1, e2) = frame(a);
    let dir = add(scale(e1, phi.cos()), scale(e2, phi.sin()));
    let breaks: Vec<f64> = [c.radius, c.falloff]
        .into_iter()
        .filter(|r| *r > 0.0 && *r < 1.5 * c.falloff)
        .collect();
    TAU * reference::integrate_pieces_to(
        |rho| light.pdf_at(add(l, scale(dir, rho))) * rho,
        &breaks,
        0.0,
        1.5 * c.falloff,
        1e-15,
        rel,
    )
}

#[test]
fn densities_integrate_to_one() {
    // f64 to 1e-10; f32 to 1e-6: the f32 pdf and the f32 direction it is
    // evaluated at are each rounded (2^-24 relative), and a hard edge
    // moves by the direction's rounding.
    let mut failures = Failures::default();
    let (mut worst64, mut worst32) = (Worst::default(), Worst::default());
    let phis = [0.0, 1.0, 2.5, 4.0];
    let mut see = |kind: &str, name: String, phi: f64, got: f64, bound: f64, worst: &mut Worst| {
        let err = (got - 1.0).abs();
        worst.see(err, || format!("{name} φ={phi}"));
        if !(err <= bound) {
            failures.add(|| {
                format!("{kind} {name} φ={phi}: ∫ pdf = {got:.15}, error {err:.3e} > {bound:e}")
            });
        }
    };
    for c in SPOTS {
        for phi in phis {
            let l64 = c.light64(TILTED.0, TILTED.1, Accuracy::Precise);
            see(
                "f64",
                c.name(),
                phi,
                sphere_integral(&l64, *c, phi),
                1e-10,
                &mut worst64,
            );
            let l32 = c.light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
            see(
                "f32",
                c.name(),
                phi,
                sphere_integral(&l32, c.rounded(), phi),
                1e-6,
                &mut worst32,
            );
        }
    }
    for c in CYLINDERS {
        for phi in phis {
            let l64 = c.light64(TILTED.0, TILTED.1, Accuracy::Precise);
            see(
                "f64",
                c.name(),
                phi,
                disc_integral(&l64, *c, phi),
                1e-10,
                &mut worst64,
            );
            let l32 = c.light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
            see(
                "f32",
                c.name(),
                phi,
                disc_integral(&l32, c.rounded(), phi),
                1e-6,
                &mut worst32,
            );
        }
    }
    // The point light: uniform over the sphere.
    let point = spot(180.0, 180.0, 0.0);
    for phi in phis {
        let l64 = DPointLight::new(DVec3::new(1.0, -2.0, 3.0)).unwrap();
        see(
            "f64",
            "point".into(),
            phi,
            sphere_integral(&l64, point, phi),
            1e-10,
            &mut worst64,
        );
        let l32 = PointLight::new(Vec3::ZERO).unwrap();
        see(
            "f32",
            "point".into(),
            phi,
            sphere_integral(&l32, point, phi),
            1e-6,
            &mut worst32,
        );
    }

    // A cylinder's density of a point off the disc is that of its
    // projection along the axis (away from the edges, where the rounding
    // of the point could cross them).
    for c in CYLINDERS {
        let light = c.light64(TILTED.0, TILTED.1, Accuracy::Precise);
        let (a, l) = (light.axis64(), light.location64());
        let (e1, _) = frame(a);
        for x in [0.0, 0.1, 0.37, 0.5, 0.8, 0.95, 1.2] {
            if [c.radius / c.falloff, 1.0]
                .iter()
                .any(|e| (x - e).abs() < 1e-6)
            {
                continue;
            }
            let on = add(l, scale(e1, x * c.falloff));
            let want = light.pdf_at(on);
            for k in [-3.0, 0.5, 7.0] {
                let got = light.pdf_at(add(on, scale(a, k)));
                if !((got - want).abs() <= 1e-9 * want) {
                    failures.add(|| {
                        format!("{} x={x}: emission_pdf_at {got:e} at {k} along the axis, {want:e} on the disc", c.name())
                    });
                }
            }
        }
    }
    println!(
        "SUMMARY pdf integral: worst |∫ pdf − 1| f64 {:.2e} ({}), f32 {:.2e} ({})",
        worst64.value, worst64.at, worst32.value, worst32.at
    );
    failures.check("∫ emission pdf = 1");
}

// ---------------------------------------------------------------------------
// 5. weight == power, and the attenuation engine agrees with pdf · power.

/// Sample coordinates for the per-sample checks: seeded uniform pairs,
/// and every pair of the edge values.
fn sample_coordinates(seed: u64, n: usize) -> Vec<[f64; 2]> {
    let mut rng = Rng::new(seed);
    let mut u: Vec<[f64; 2]> = (0..n).map(|_| [rng.unit(), rng.unit()]).collect();
    for a in EDGE_U {
        for b in EDGE_U {
            u.push([a, b]);
        }
    }
    u
}

struct EngineCheck<'a> {
    kind: String,
    tier: Tier,
    failures: &'a mut Failures,
    worst_weight: &'a mut Worst,
    worst_engine: &'a mut Worst,
    /// The same, leaving out points within the angle slack of a hard
    /// edge (where the spread is most of the profile and either side is
    /// right).
    worst_smooth: &'a mut Worst,
}

impl EngineCheck<'_> {
    fn weight<L: Emitter>(&mut self, light: &L, u: [f64; 2], ray: &Ray) {
        let power = light.power64();
        let err = (ray.weight - power).abs() / (L::EPS * power);
        self.worst_weight
            .see(err, || format!("{} u={u:?}", self.kind));
        if !(err <= 4.0) {
            self.failures.add(|| {
                format!(
                    "{} u={u:?}: weight {:e}, power {power:e}: {err:.1} ulp",
                    self.kind, ray.weight
                )
            });
        }
    }

    /// `|intensity − pdf·power|` within the tier's bound of the intensity
    /// at the rounded point, plus the spread over how far the rounding of
    /// the direction and of the point moved it (computed, not assumed).
    fn spot<L: Emitter>(&mut self, light: &L, reference: &RefSpot, u: [f64; 2]) {
        let ray = light.sample(u);
        self.weight(light, u, &ray);
        let l = light.location64();
        let target = ray.pdf * light.power64();
        for r in [1.0, 10.0] {
            let p = light.round(add(l, scale(ray.direction, r)));
            let theta = reference.angle(p);
            // The direction's own rounding (at most a unit roundoff of
            // its length) and the angle between it and the point's.
            let moved = L::UNIT * 1.01
                + angle_between(
                    normalized_by_inverse(sub(p, l)),
                    normalized_by_inverse(ray.direction),
                );
            let slack = angle_tolerance(&self.tier, theta);
            let tol = self.tier.tolerance(reference, theta)
                + reference.spread(theta, moved)
                + 2.0 * L::EPS * target;
            let got = light.intensity64(p);
            let err = (got - target).abs();
            self.worst_engine
                .see(err / tol, || format!("{} u={u:?} r={r}", self.kind));
            if reference.spread(theta, slack + moved) < 0.25 {
                self.worst_smooth
                    .see(err / tol, || format!("{} u={u:?} r={r}", self.kind));
            }
            if !(err <= tol) {
                self.failures.add(|| {
                    format!(
                        "{} u={u:?} r={r}: intensity {got:.9e} at θ={theta:.9e}, pdf·power {target:.9e}, error {err:.3e} > {tol:.3e}",
                        self.kind
                    )
                });
            }
        }
    }

    /// As [`spot`](Self::spot) for a cylinder, at points `k` along the
    /// ray; `placement` gives the exact axis.
    fn cylinder<L: Emitter>(
        &mut self,
        light: &L,
        c: CylCase,
        placement: ([f64; 3], [f64; 3]),
        u: [f64; 2],
    ) {
        let ray = light.sample(u);
        self.weight(light, u, &ray);
        let prof = c.profile();
        let l = light.location64();
        let a = normalized_by_inverse(sub(placement.1, placement.0));
        let target = ray.pdf * light.power64();
        for k in [1.0, 10.0] {
            let p = light.round(add(ray.origin, scale(ray.direction, k)));
            let x = cylinder_distance(p, l, a) / c.falloff;
            // The origin's rounding, and how far the rounded point is from
            // the origin's line along the exact axis.
            let off_line = norm(cross(sub(p, ray.origin), a));
            let moved =
                (L::UNIT * 1.01 * (norm(l) + norm(sub(ray.origin, l))) + off_line) / c.falloff;
            let slack = x * self.tier.angle_rel + self.tier.angle_abs;
            let tol = self.tier.abs
                + prof.spread(x, slack)
                + prof.spread(x, moved)
                + 2.0 * L::EPS * target;
            let got = light.intensity64(p);
            let err = (got - target).abs();
            self.worst_engine
                .see(err / tol, || format!("{} u={u:?} k={k}", self.kind));
            if prof.spread(x, slack + moved) < 0.25 {
                self.worst_smooth
                    .see(err / tol, || format!("{} u={u:?} k={k}", self.kind));
            }
            if !(err <= tol) {
                self.failures.add(|| {
                    format!(
                        "{} u={u:?} k={k}: intensity {got:.9e} at x={x:.9e}, pdf·power {target:.9e}, error {err:.3e} > {tol:.3e}",
                        self.kind
                    )
                });
            }
        }
    }
}

#[test]
fn weight_is_power_and_matches_the_attenuation() {
    let mut failures = Failures::default();
    let mut summary = String::new();
    let tiers = [
        (Accuracy::Precise, "Precise", F64_PRECISE, F32_PRECISE),
        (Accuracy::Fast, "Fast", F64_FAST, F32_FAST),
    ];
    for (accuracy, tier_name, tier64, tier32) in tiers {
        let (mut ww64, mut we64, mut ww32, mut we32) = (
            Worst::default(),
            Worst::default(),
            Worst::default(),
            Worst::default(),
        );
        let (mut ws64, mut ws32) = (Worst::default(), Worst::default());
        for (i, c) in SPOTS.iter().enumerate() {
            let us = sample_coordinates(100 + i as u64, 1500);
            let light = c.light64(TILTED.0, TILTED.1, accuracy);
            let reference = c.reference(TILTED.0, TILTED.1);
            let mut check = EngineCheck {
                kind: format!("f64 {tier_name} {}", c.name()),
                tier: tier64,
                failures: &mut failures,
                worst_weight: &mut ww64,
                worst_engine: &mut we64,
                worst_smooth: &mut ws64,
            };
            for u in &us {
                check.spot(&light, &reference, *u);
            }
            let light = c.light32(TILTED_AT_ORIGIN.0, TILTED_AT_ORIGIN.1, accuracy);
            let reference = c
                .rounded()
                .reference(TILTED_AT_ORIGIN.0, TILTED_AT_ORIGIN.1);
            let mut check = EngineCheck {
                kind: format!("f32 {tier_name} {}", c.name()),
                tier: tier32,
                failures: &mut failures,
                worst_weight: &mut ww32,
                worst_engine: &mut we32,
                worst_smooth: &mut ws32,
            };
            for u in &us {
                check.spot(&light, &reference, *u);
            }
        }
        for (i, c) in CYLINDERS.iter().enumerate() {
            let us = sample_coordinates(200 + i as u64, 1500);
            let light = c.light64(TILTED.0, TILTED.1, accuracy);
            let mut check = EngineCheck {
                kind: format!("f64 {tier_name} {}", c.name()),
                tier: tier64,
                failures: &mut failures,
                worst_weight: &mut ww64,
                worst_engine: &mut we64,
                worst_smooth: &mut ws64,
            };
            for u in &us {
                check.cylinder(&light, *c, TILTED, *u);
            }
            let light = c.light32(AXIS_Z.0, AXIS_Z.1, accuracy);
            let mut check = EngineCheck {
                kind: format!("f32 {tier_name} {}", c.name()),
                tier: tier32,
                failures: &mut failures,
                worst_weight: &mut ww32,
                worst_engine: &mut we32,
                worst_smooth: &mut ws32,
            };
            for u in &us {
                check.cylinder(&light, c.rounded(), AXIS_Z, *u);
            }
        }
        let _ = writeln!(
            summary,
            "SUMMARY weight {tier_name}: worst |weight − power| f64 {:.2} ulp ({}), f32 {:.2} ulp ({})",
            ww64.value, ww64.at, ww32.value, ww32.at
        );
        let _ = writeln!(
            summary,
            "SUMMARY engine {tier_name}: worst |intensity − pdf·power|/tolerance f64 {:.4} ({}), f32 {:.4} ({}); away from hard edges f64 {:.4} ({}), f32 {:.4} ({})",
            we64.value, we64.at, we32.value, we32.at, ws64.value, ws64.at, ws32.value, ws32.at
        );
    }
    // Point lights: weight 4π, pdf 1/(4π), intensity 1.
    for u in sample_coordinates(300, 500) {
        for ray in [
            DPointLight::new(DVec3::new(1.0, -2.0, 3.0))
                .unwrap()
                .sample(u),
            PointLight::new(Vec3::ZERO).unwrap().sample(u),
        ] {
            let (w, p) = (ray.weight, ray.pdf);
            if !((w - 2.0 * TAU).abs() <= 4.0 * f64::from(f32::EPSILON) * w
                && (p * 2.0 * TAU - 1.0).abs() <= 4.0 * f64::from(f32::EPSILON))
            {
                failures.add(|| format!("point u={u:?}: weight {w:e}, pdf {p:e}"));
            }
        }
    }
    print!("{summary}");
    failures.check("weight == power, intensity == pdf · power");
}

// ---------------------------------------------------------------------------
// 6. Monotone in u[0].

/// Sorted `u[0]` values: seeded uniform ones, and dense runs (consecutive
/// floats of the light's type, and a finer geometric walk) around the
/// inner/band split, near 0 and near 1.
fn sorted_coordinates(seed: u64, split: Option<f64>, f32_values: bool) -> Vec<f64> {
    let mut rng = Rng::new(seed);
    let mut u: Vec<f64> = (0..88_000)
        .map(|_| {
            if f32_values {
                f64::from(rng.unit_f32())
            } else {
                rng.unit()
            }
        })
        .collect();
    let step = |x: f64, k: i64| -> f64 {
        if f32_values {
            let b = (x as f32).to_bits() as i64 + k;
            f64::from(f32::from_bits(b.clamp(0, 0x3F80_0000) as u32))
        } else {
            let b = x.to_bits() as i64 + k;
            f64::from_bits(b.clamp(0, 0x3FF0_0000_0000_0000) as u64)
        }
    };
    let mut anchors = vec![1e-30, 0.5, 1.0];
    if let Some(s) = split {
        anchors.push(s);
    }
    for a in anchors {
        for k in -1500..=1500 {
            u.push(step(a, k));
        }
        if a < 1.0 {
            for k in -500..=500 {
                let x = a * (1.0 + k as f64 * 1e-7);
                u.push(if f32_values { f64::from(x as f32) } else { x });
            }
        }
    }
    u.retain(|x| (0.0..=1.0).contains(x));
    u.sort_by(f64::total_cmp);
    u.dedup();
    u
}

/// Checks that `radial` of the samples at sorted `u` never decreases by
/// more than `slack(value)`; returns the worst backward step relative to
/// the value, and the first failure.
fn check_monotone<L: Emitter>(
    light: &L,
    us: &[f64],
    radial: impl Fn(&Ray) -> f64,
    slack: impl Fn(f64) -> f64,
) -> (f64, Option<String>) {
    let mut prev: Option<(f64, f64)> = None;
    let mut worst = 0.0f64;
    for &u in us {
        let r = radial(&light.sample([u, 0.0]));
        if let Some((pu, pr)) = prev {
            if r < pr {
                worst = worst.max((pr - r) / pr);
                if pr - r > slack(pr) {
                    return (
                        worst,
                        Some(format!(
                            "u {pu:e} → {r0:.17e}, u {u:e} → {r:.17e} (back by {:.3e})",
                            pr - r,
                            r0 = pr
                        )),
                    );
                }
            }
        }
        prev = Some((u, r));
    }
    (worst, None)
}

#[test]
fn spot_sampling_is_monotone_in_u0() {
    // Axis +z from the origin and u[1] = 0: the direction is built from
    // one angle, and the angle recomputed from it is monotone up to the
    // rounding of sin θ = √(v(2 − v)) (an ulp or two of f64, then at most
    // an ulp of f32 when rounded). The cylinder's origin is ρ times a
    // fixed unit vector, so its distance is the sampler's ρ up to
    // rounding. Either way the slack is a few ulps of the value: the
    // inverse CDF is solved to within about two ulps, so "monotone" holds
    // at the resolution of the result (a backward step of an ulp or two
    // between adjacent u is reported in the SUMMARY, not failed).
    let mut failures = Failures::default();
    let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
    let spot_angle = |ray: &Ray| angle_between(ray.direction, [0.0, 0.0, 1.0]);
    for (i, c) in SPOTS.iter().enumerate() {
        let split64 = c.profile().inner_fraction();
        let us = sorted_coordinates(400 + i as u64, split64, false);
        let light = c.light64(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
        let (w, fail) = check_monotone(&light, &us, spot_angle, |t| 8.0 * f64::EPSILON * t);
        worst64 = worst64.max(w);
        if let Some(f) = fail {
            failures.add(|| format!("f64 {}: {f}", c.name()));
        }
        let split32 = c.rounded().profile().inner_fraction();
        let us = sorted_coordinates(500 + i as u64, split32, true);
        let light = c.light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
        let (w, fail) = check_monotone(&light, &us, spot_angle, |t| {
            2.0 * f64::from(f32::EPSILON) * t
        });
        worst32 = worst32.max(w);
        if let Some(f) = fail {
            failures.add(|| format!("f32 {}: {f}", c.name()));
        }
    }
    // The point light: cos θ = 1 − 2u[0] never increases.
    let us = sorted_coordinates(800, None, false);
    let light = DPointLight::new(DVec3::ZERO).unwrap();
    let (w, fail) = check_monotone(&light, &us, spot_angle, |t| 8.0 * f64::EPSILON * t);
    worst64 = worst64.max(w);
    if let Some(f) = fail {
        failures.add(|| format!("f64 point: {f}"));
    }
    println!(
        "SUMMARY monotone spot/point: worst backward step f64 {:.2} ulp, f32 {:.2} ulp (slack 8 and 2)",
        worst64 / f64::EPSILON,
        worst32 / f64::from(f32::EPSILON)
    );
    failures.check("spot and point sampling monotone in u[0]");
}

/// As [`spot_sampling_is_monotone_in_u0`], for cylinders: the distance
/// from the axis (origin ρ times a fixed unit vector, axis +z from the
/// origin) with the same slack of a few ulps.
#[test]
fn cylinder_sampling_is_monotone_in_u0() {
    let mut failures = Failures::default();
    let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
    let cyl_distance = |ray: &Ray| cylinder_distance(ray.origin, [0.0; 3], [0.0, 0.0, 1.0]);
    for (i, c) in CYLINDERS.iter().enumerate() {
        let us = sorted_coordinates(600 + i as u64, c.profile().inner_fraction(), false);
        let light = c.light64(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
        let (w, fail) = check_monotone(&light, &us, cyl_distance, |r| 8.0 * f64::EPSILON * r);
        worst64 = worst64.max(w);
        if let Some(f) = fail {
            failures.add(|| format!("f64 {}: {f}", c.name()));
        }
        let us = sorted_coordinates(700 + i as u64, c.rounded().profile().inner_fraction(), true);
        let light = c.light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
        let (w, fail) = check_monotone(&light, &us, cyl_distance, |r| {
            2.0 * f64::from(f32::EPSILON) * r
        });
        worst32 = worst32.max(w);
        if let Some(f) = fail {
            failures.add(|| format!("f32 {}: {f}", c.name()));
        }
    }
    println!(
        "SUMMARY monotone cylinder: worst backward step f64 {:.2} ulp, f32 {:.2} ulp (slack 8 and 2)",
        worst64 / f64::EPSILON,
        worst32 / f64::from(f32::EPSILON)
    );
    failures.check("cylinder sampling monotone in u[0]");
}

// ---------------------------------------------------------------------------
// 7. Edge-case coordinates.

/// The bits of a ray, for exact comparisons.
fn bits(r: &Ray) -> [u64; 8] {
    [
        r.origin[0].to_bits(),
        r.origin[1].to_bits(),
        r.origin[2].to_bits(),
        r.direction[0].to_bits(),
        r.direction[1].to_bits(),
        r.direction[2].to_bits(),
        r.pdf.to_bits(),
        r.weight.to_bits(),
    ]
}

/// The value an out-of-range coordinate is documented to act as.
fn clamped(u: f64) -> f64 {
    if u.is_nan() {
        0.0
    } else {
        u.clamp(0.0, 1.0)
    }
}

enum Shape {
    /// Lit out to this angle (radians).
    Cone(f64),
    /// Lit out to this distance from the axis.
    Disc(f64),
    Sphere,
}

fn check_edges<L: Emitter>(
    light: &L,
    shape: Shape,
    tier: &Tier,
    name: &str,
    failures: &mut Failures,
) {
    let (l, a) = (light.location64(), light.axis64());
    for u0 in EDGE_U {
        for u1 in EDGE_U {
            let u = [u0, u1];
            let ray = light.sample(u);
            let at = || format!("{name} u={u:?}: {ray:?}");
            if !ray.is_finite() {
                failures.add(|| format!("{}: not finite", at()));
                continue;
            }
            let len = norm(ray.direction);
            if !((len - 1.0).abs() <= 4.0 * L::EPS) {
                failures.add(|| format!("{}: |direction| = {len:.17}", at()));
            }
            if !(ray.pdf >= 0.0) {
                failures.add(|| format!("{}: negative pdf", at()));
            }
            if u0 > 0.0 && u0 < 1.0 && !(ray.pdf > 0.0) {
                failures.add(|| format!("{}: pdf 0 strictly inside (0, 1)", at()));
            }
            match shape {
                Shape::Cone(lit) => {
                    let theta = angle_between(ray.direction, a);
                    let tol = angle_tolerance(tier, lit);
                    if !(theta <= lit + tol) {
                        failures.add(|| {
                            format!("{}: θ = {theta:e} beyond the lit {lit:e} + {tol:e}", at())
                        });
                    }
                    if ray.origin != l {
                        failures.add(|| format!("{}: origin is not the location {l:?}", at()));
                    }
                }
                Shape::Disc(falloff) => {
                    if ray.direction != a {
                        failures.add(|| format!("{}: direction is not the axis {a:?}", at()));
                    }
                    let d = sub(ray.origin, l);
                    let rho = norm(cross(d, a));
                    // The origin is rounded to the light's type.
                    let rounding = 2.0 * L::UNIT * (norm(l) + norm(d));
                    let tol = angle_tolerance(tier, 1.0) * falloff + rounding;
                    if !(rho <= falloff + tol) {
                        failures.add(|| {
                            format!(
                                "{}: ρ = {rho:e} beyond the falloff {falloff:e} + {tol:e}",
                                at()
                            )
                        });
                    }
                    let along = dot(d, a).abs();
                    if !(along <= rounding + 4.0 * L::EPS * norm(d)) {
                        failures.add(|| format!("{}: origin {along:e} off the disc's plane", at()));
                    }
                }
                Shape::Sphere => {
                    if ray.origin != l {
                        failures.add(|| format!("{}: origin is not the location {l:?}", at()));
                    }
                }
            }
            // Out-of-range coordinates act as the nearer end, NaN as 0.
            let same = light.sample([clamped(u0), clamped(u1)]);
            if bits(&same) != bits(&ray) {
                failures.add(|| {
                    format!(
                        "{}: differs from u = {:?}: {same:?}",
                        at(),
                        [clamped(u0), clamped(u1)]
                    )
                });
            }
        }
    }
}

#[test]
fn edge_coordinates_give_valid_rays() {
    let mut failures = Failures::default();
    for c in SPOTS {
        let lit = c.profile().theta_lit();
        for placement in [AXIS_Z, TILTED] {
            let light = c.light64(placement.0, placement.1, Accuracy::Precise);
            check_edges(
                &light,
                Shape::Cone(lit),
                &F64_PRECISE,
                &format!("f64 {}", c.name()),
                &mut failures,
            );
        }
        let lit = c.rounded().profile().theta_lit();
        for placement in [AXIS_Z, TILTED_AT_ORIGIN] {
            let light = c.light32(placement.0, placement.1, Accuracy::Precise);
            check_edges(
                &light,
                Shape::Cone(lit),
                &F32_PRECISE,
                &format!("f32 {}", c.name()),
                &mut failures,
            );
        }
    }
    for c in CYLINDERS {
        for placement in [AXIS_Z, TILTED] {
            let light = c.light64(placement.0, placement.1, Accuracy::Precise);
            check_edges(
                &light,
                Shape::Disc(c.falloff),
                &F64_PRECISE,
                &format!("f64 {}", c.name()),
                &mut failures,
            );
            let light = c.light32(placement.0, placement.1, Accuracy::Precise);
            check_edges(
                &light,
                Shape::Disc(c.falloff),
                &F32_PRECISE,
                &format!("f32 {}", c.name()),
                &mut failures,
            );
        }
    }
    let light = DPointLight::new(DVec3::new(1.0, -2.0, 3.0)).unwrap();
    check_edges(
        &light,
        Shape::Sphere,
        &F64_PRECISE,
        "f64 point",
        &mut failures,
    );
    let light = PointLight::new(Vec3::new(1.0, -2.0, 3.0)).unwrap();
    check_edges(
        &light,
        Shape::Sphere,
        &F32_PRECISE,
        "f32 point",
        &mut failures,
    );

    // Radius and falloff 0: only the axis is lit, power 0. The rays run
    // along the axis with weight 0; the pdf of a point mass is not finite
    // (the crate returns +inf), so only "not NaN" is asked of it.
    for t in [0.0, 7.3] {
        let dark = spot(0.0, 0.0, t);
        let l64 = dark.light64(TILTED.0, TILTED.1, Accuracy::Precise);
        let l32 = dark.light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
        for u in sample_coordinates(1000, 20) {
            for (name, ray, power, axis, tol) in [
                ("f64", l64.sample(u), l64.power64(), l64.axis64(), pow2(-46)),
                ("f32", l32.sample(u), l32.power64(), l32.axis64(), pow2(-22)),
            ] {
                let theta = angle_between(ray.direction, axis);
                if !(power == 0.0 && ray.weight == 0.0 && theta <= tol && !ray.pdf.is_nan()) {
                    failures.add(|| {
                        format!("{name} {} u={u:?}: power {power:e}, {ray:?}", dark.name())
                    });
                }
            }
        }
    }

    failures.check("edge-case sample coordinates");
}

/// The densities of degenerate arguments are 0: the zero vector and
/// non-finite vectors (documented for every light type), and directions
/// behind a spot.
#[test]
fn degenerate_directions_have_zero_density() {
    let mut failures = Failures::default();
    let spot64 = SPOTS[0].light64(TILTED.0, TILTED.1, Accuracy::Precise);
    let spot32 = SPOTS[0].light32(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
    let point64 = DPointLight::new(DVec3::ZERO).unwrap();
    let point32 = PointLight::new(Vec3::ZERO).unwrap();
    let cyl64 = CYLINDERS[0].light64(TILTED.0, TILTED.1, Accuracy::Precise);
    for v in [[0.0; 3], [f64::NAN, 0.0, 1.0], [f64::INFINITY, 0.0, 0.0]] {
        for (name, pdf) in [
            ("f64 spot", spot64.pdf_at(v)),
            ("f32 spot", spot32.pdf_at(v)),
            ("f64 point", point64.pdf_at(v)),
            ("f32 point", point32.pdf_at(v)),
        ] {
            if pdf != 0.0 {
                failures.add(|| format!("{name}: emission_pdf({v:?}) = {pdf:e}, want 0"));
            }
        }
        if v != [0.0; 3] && cyl64.pdf_at(v) != 0.0 {
            failures.add(|| {
                format!(
                    "f64 cylinder: emission_pdf_at({v:?}) = {:e}, want 0",
                    cyl64.pdf_at(v)
                )
            });
        }
    }
    // Behind the spot (θ > 90°) nothing is emitted.
    let behind = scale(spot64.axis64(), -1.0);
    if spot64.pdf_at(behind) != 0.0 {
        failures.add(|| "f64 spot: emission_pdf(−axis) is not 0".to_string());
    }
    failures.check("densities of degenerate arguments");
}

// ---------------------------------------------------------------------------
// 8. Properties over random lights.

/// A spot light's parameters: radius log-uniform in 0.001°–89°; falloff
/// uniform in 0°–120°, just above the radius (relative gap 1e-5 to 3), or
/// below it (hard edge); tightness 0, uniform in 0–10 or log-uniform in
/// 0.001–1000. `past_90` selects the falloffs beyond 90° (the band cut
/// at 90°: uniform in 90°–120°) or those up to 90°, so that the two
/// halves of the domain are separate tests.
fn spot_params(past_90: bool) -> impl Strategy<Value = SpotCase> {
    (
        -3.0f64..1.949_390_006_644_912_7,
        0usize..3,
        0.0f64..1.0,
        0usize..3,
        0.0f64..1.0,
    )
        .prop_map(move |(lr, fmode, fr, tmode, tr)| {
            let radius = 10f64.powf(lr);
            let falloff = match fmode {
                _ if past_90 => 90.0 + 30.0 * fr.max(1e-6),
                0 => 90.0 * fr,
                1 => (radius * (1.0 + 10f64.powf(-5.0 + 5.5 * fr))).min(90.0),
                _ => radius * fr,
            };
            let tightness = match tmode {
                0 => 0.0,
                1 => 10.0 * tr,
                _ => 10f64.powf(-3.0 + 6.0 * tr),
            };
            spot(radius, falloff, tightness)
        })
}

/// A cylinder's: falloff log-uniform in 1e-3–1e3, radius 0, below or above
/// it, tightness as for spots.
fn cylinder_params() -> impl Strategy<Value = CylCase> {
    (-3.0f64..3.0, 0usize..3, 0.0f64..1.0, 0usize..3, 0.0f64..1.0).prop_map(
        |(lf, rmode, rr, tmode, tr)| {
            let falloff = 10f64.powf(lf);
            let radius = match rmode {
                0 => 0.0,
                1 => falloff * rr,
                _ => falloff * (1.0 + 2.0 * rr),
            };
            let tightness = match tmode {
                0 => 0.0,
                1 => 10.0 * tr,
                _ => 10f64.powf(-3.0 + 6.0 * tr),
            };
            cyl(radius, falloff, tightness)
        },
    )
}

fn axis_strategy() -> impl Strategy<Value = [f64; 3]> {
    [-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0].prop_filter("a usable axis", |v| norm(*v) > 0.1)
}

/// The property checks of one spot sample; `pdf_slack` is the relative
/// slack of `emission_pdf(direction)` against the returned pdf, besides
/// the change of the profile over `angle_slack` of the angle.
fn spot_properties<L: Emitter>(
    light: &L,
    c: SpotCase,
    u: [f64; 2],
    tier: &Tier,
    angle_slack: f64,
    pdf_slack: f64,
) -> Result<(), TestCaseError> {
    let ray = light.sample(u);
    let prof = c.profile();
    prop_assert!(ray.is_finite(), "not finite: {ray:?}");
    let len = norm(ray.direction);
    prop_assert!((len - 1.0).abs() <= 4.0 * L::EPS, "|direction| = {len:.17}");
    let theta = angle_between(ray.direction, light.axis64());
    let lit = prof.theta_lit();
    let tol = angle_tolerance(tier, lit);
    prop_assert!(
        theta <= lit + tol,
        "θ = {theta:e} beyond the lit {lit:e} + {tol:e}"
    );
    if u[0] < 1.0 {
        prop_assert!(ray.pdf > 0.0, "pdf {} at u = {u:?}", ray.pdf);
    }
    let power = light.power64();
    prop_assert!(
        (ray.weight - power).abs() <= 4.0 * L::EPS * power,
        "weight {} vs power {power}",
        ray.weight
    );
    let again = light.pdf_of(&ray);
    let spread = prof.spread(theta, theta * angle_slack + angle_slack) / prof.power();
    let allowed = pdf_slack * ray.pdf + spread;
    prop_assert!(
        (again - ray.pdf).abs() <= allowed,
        "emission_pdf(direction) = {again:e}, sampled pdf {:e}, allowed {allowed:e} (θ = {theta:e})",
        ray.pdf
    );
    Ok(())
}

fn cylinder_properties<L: Emitter>(
    light: &L,
    c: CylCase,
    u: [f64; 2],
    tier: &Tier,
    x_slack: f64,
    pdf_slack: f64,
) -> Result<(), TestCaseError> {
    let ray = light.sample(u);
    let prof = c.profile();
    prop_assert!(ray.is_finite(), "not finite: {ray:?}");
    let (l, a) = (light.location64(), light.axis64());
    prop_assert!(
        ray.direction == a,
        "direction {:?} is not the axis {a:?}",
        ray.direction
    );
    let d = sub(ray.origin, l);
    let rho = norm(cross(d, a));
    // The origin is rounded to the light's type.
    let rounding = 2.0 * L::UNIT * (norm(l) + norm(d));
    let tol = angle_tolerance(tier, 1.0) * c.falloff + rounding;
    prop_assert!(
        rho <= c.falloff + tol,
        "ρ = {rho:e} beyond the falloff {} + {tol:e}",
        c.falloff
    );
    prop_assert!(
        dot(d, a).abs() <= rounding + 4.0 * L::EPS * norm(d),
        "origin off the disc's plane"
    );
    if u[0] < 1.0 {
        prop_assert!(ray.pdf > 0.0, "pdf {} at u = {u:?}", ray.pdf);
    }
    let power = light.power64();
    prop_assert!(
        (ray.weight - power).abs() <= 4.0 * L::EPS * power,
        "weight {} vs power {power}",
        ray.weight
    );
    let x = rho / c.falloff;
    let again = light.pdf_of(&ray);
    let moved = x_slack + rounding / c.falloff;
    let spread = prof.spread(x, x * x_slack + moved) / prof.power();
    let allowed = pdf_slack * ray.pdf + spread;
    prop_assert!(
        (again - ray.pdf).abs() <= allowed,
        "emission_pdf_at(origin) = {again:e}, sampled pdf {:e}, allowed {allowed:e} (x = {x:e})",
        ray.pdf
    );
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// f64: `emission_pdf(direction)` within 1e-6 of the sampled pdf, or
    /// the profile's change over the f64 angle slack (2^-44 relative +
    /// 2^-46: a sample at a hard edge may land on either side).
    #[test]
    fn random_spots_f64(c in spot_params(false), axis in axis_strategy(), u in [0.0f64..1.0, 0.0f64..1.0]) {
        let light = c.light64([0.5, -1.0, 2.0], add([0.5, -1.0, 2.0], axis), Accuracy::Precise);
        spot_properties(&light, c, u, &F64_PRECISE, pow2(-44), 1e-6)?;
    }

    /// As `random_spots_f64`, falloff past 90°.
    #[test]
    fn random_spots_f64_falloff_past_90(c in spot_params(true), axis in axis_strategy(), u in [0.0f64..1.0, 0.0f64..1.0]) {
        let light = c.light64([0.5, -1.0, 2.0], add([0.5, -1.0, 2.0], axis), Accuracy::Precise);
        spot_properties(&light, c, u, &F64_PRECISE, pow2(-44), 1e-6)?;
    }

    /// f32: the direction is rounded to f32 before `emission_pdf` sees it
    /// (moving the angle by about 2^-24 relative), so the slack is the f32
    /// Precise angle slack (2^-20 relative + 2^-22, several times that
    /// rounding) and 2^-20 of the pdf (the pdf itself is rounded to f32).
    #[test]
    fn random_spots_f32(c in spot_params(false), axis in axis_strategy(), u in [0.0f64..1.0, 0.0f64..1.0]) {
        let (axis, u) = (axis.map(|x| f64::from(x as f32)), u.map(|x| f64::from(x as f32)));
        let light = c.light32([0.0; 3], axis, Accuracy::Precise);
        spot_properties(&light, c.rounded(), u, &F32_PRECISE, pow2(-20), pow2(-20))?;
    }

    /// As `random_spots_f32`, falloff past 90°.
    #[test]
    fn random_spots_f32_falloff_past_90(c in spot_params(true), axis in axis_strategy(), u in [0.0f64..1.0, 0.0f64..1.0]) {
        let (axis, u) = (axis.map(|x| f64::from(x as f32)), u.map(|x| f64::from(x as f32)));
        let light = c.light32([0.0; 3], axis, Accuracy::Precise);
        spot_properties(&light, c.rounded(), u, &F32_PRECISE, pow2(-20), pow2(-20))?;
    }

    #[test]
    fn random_cylinders_f64(c in cylinder_params(), axis in axis_strategy(), loc in [-100.0f64..100.0, -100.0f64..100.0, -100.0f64..100.0], u in [0.0f64..1.0, 0.0f64..1.0]) {
        let light = c.light64(loc, add(loc, axis), Accuracy::Precise);
        cylinder_properties(&light, c, u, &F64_PRECISE, pow2(-44), 1e-6)?;
    }

    /// f32: the origin is rounded to f32 (the slack includes that rounding
    /// relative to the falloff, computed per sample).
    #[test]
    fn random_cylinders_f32(c in cylinder_params(), axis in axis_strategy(), loc in [-100.0f64..100.0, -100.0f64..100.0, -100.0f64..100.0], u in [0.0f64..1.0, 0.0f64..1.0]) {
        let (axis, loc, u) = (axis.map(|x| f64::from(x as f32)), loc.map(|x| f64::from(x as f32)), u.map(|x| f64::from(x as f32)));
        let c32 = c.rounded();
        let light = c.light32(loc, add(loc, axis).map(|x| f64::from(x as f32)), Accuracy::Precise);
        cylinder_properties(&light, c32, u, &F32_PRECISE, pow2(-20), pow2(-20))?;
    }
}

// ---------------------------------------------------------------------------
// 9. The batch call.

#[test]
fn batch_equals_scalar_bit_for_bit() {
    let us = sample_coordinates(900, 300);
    let mut failures = Failures::default();
    let mut run = |name: String, r: Result<(), String>, rejects: bool| {
        if let Err(e) = r {
            failures.add(|| format!("{name}: {e}"));
        }
        if !rejects {
            failures.add(|| format!("{name}: a length mismatch did not return Error::LengthMismatch (or touched out)"));
        }
    };
    for c in SPOTS {
        let l = c.light64(TILTED.0, TILTED.1, Accuracy::Precise);
        run(
            format!("f64 {}", c.name()),
            l.batch_matches_scalar(&us),
            l.batch_rejects_mismatch(),
        );
        let l = c.light32(TILTED_AT_ORIGIN.0, TILTED_AT_ORIGIN.1, Accuracy::Fast);
        run(
            format!("f32 {}", c.name()),
            l.batch_matches_scalar(&us),
            l.batch_rejects_mismatch(),
        );
    }
    for c in CYLINDERS {
        let l = c.light64(TILTED.0, TILTED.1, Accuracy::Fast);
        run(
            format!("f64 {}", c.name()),
            l.batch_matches_scalar(&us),
            l.batch_rejects_mismatch(),
        );
        let l = c.light32(TILTED.0, TILTED.1, Accuracy::Precise);
        run(
            format!("f32 {}", c.name()),
            l.batch_matches_scalar(&us),
            l.batch_rejects_mismatch(),
        );
    }
    let l = DPointLight::new(DVec3::new(1.0, -2.0, 3.0)).unwrap();
    run(
        "f64 point".into(),
        l.batch_matches_scalar(&us),
        l.batch_rejects_mismatch(),
    );
    let l = PointLight::new(Vec3::new(1.0, -2.0, 3.0)).unwrap();
    run(
        "f32 point".into(),
        l.batch_matches_scalar(&us),
        l.batch_rejects_mismatch(),
    );
    // Empty slices are fine.
    let l = SPOTS[0].light64(AXIS_Z.0, AXIS_Z.1, Accuracy::Precise);
    if l.sample_emission_batch(&[], &mut []).is_err() {
        failures.add(|| "empty batch returned an error".to_string());
    }
    failures.check("sample_emission_batch");
}

// ---------------------------------------------------------------------------
// Issue 19: the extremes of each type.

/// The sample coordinates the extremes are tried at: on `[0, 1]²`, its
/// corners, and off it (negative, past 1, infinite, NaN).
const EXTREME_US: [[f64; 2]; 9] = [
    [0.0, 0.0],
    [1.0, 1.0],
    [0.5, 0.5],
    [1e-30, 0.3],
    [0.999_999, 0.9],
    [-1.0, 2.0],
    [f64::NAN, 0.5],
    [f64::INFINITY, f64::NEG_INFINITY],
    [0.25, f64::NAN],
];

/// Every emission method of `light` finite at [`EXTREME_US`], with the
/// power below `bound` (the attenuation is at most 1, so the power is at
/// most the lit cone's solid angle or the lit disc's area). Where the
/// bound is below the type's smallest normal number the light must emit
/// nothing (power, densities and weights 0); where `saturated`, the power
/// and weights must be the type's largest value.
fn check_extreme<L: Emitter>(
    name: &str,
    light: &L,
    bound: f64,
    smallest: f64,
    saturated: Option<f64>,
) -> Vec<String> {
    let mut bad = Vec::new();
    let power = light.power64();
    if !(power.is_finite() && power >= 0.0 && power <= bound * (1.0 + 1e-6)) {
        bad.push(format!(
            "{name}: power {power:e} not finite in [0, {bound:e}]"
        ));
    }
    let dark = bound < smallest;
    if dark && power != 0.0 {
        bad.push(format!(
            "{name}: bound {bound:e} below the type's range, power {power:e}"
        ));
    }
    if let Some(max) = saturated {
        if power != max {
            bad.push(format!("{name}: power {power:e}, not saturated at {max:e}"));
        }
    }
    for u in EXTREME_US {
        let ray = light.sample(u);
        let len = norm(ray.direction);
        let density = light.pdf_of(&ray);
        let ok = ray.is_finite()
            && ray.pdf >= 0.0
            && (len - 1.0).abs() <= 4.0 * L::EPS
            && density.is_finite()
            && density >= 0.0
            && ray.weight == if ray.pdf > 0.0 || !dark { power } else { 0.0 }
            && (!dark || (ray.pdf == 0.0 && density == 0.0));
        if !ok {
            bad.push(format!(
                "{name}: u = {u:?}: {ray:?}, density there {density:e}"
            ));
        }
    }
    bad
}

/// A spot cone's solid angle, `2π (1 − cos F) = 4π sin²(F/2)`, in versine
/// form (the whole sphere from 180° on).
fn cone_solid_angle(falloff_degrees: f64) -> f64 {
    let s = (0.5 * falloff_degrees.min(180.0).to_radians()).sin();
    2.0 * TAU * s * s
}

#[test]
fn extreme_parameters_give_finite_emission() {
    let (z32, z64) = (Vec3::ZERO, DVec3::ZERO);
    let (s32, s64) = (f64::from(f32::MIN_POSITIVE), f64::MIN_POSITIVE);
    let disc = |f: f64| PI * f * f;
    let mut bad = Vec::new();
    // The cases, each as it was reported.
    let l = DCylinderLight::new(z64, DVec3::Z, 0.0, 0.545, 1e300).unwrap();
    bad.extend(check_extreme(
        "f64 cylinder F 0.545 t 1e300",
        &l,
        disc(0.545),
        s64,
        None,
    ));
    let l = SpotLight::new(z32, Vec3::Z, 0.0, 1e-40, 19.0).unwrap();
    bad.extend(check_extreme(
        "f32 spot F 1e-40 t 19",
        &l,
        cone_solid_angle(1e-40),
        s32,
        None,
    ));
    let l = CylinderLight::new(z32, Vec3::Z, 0.0, 1.05e7, 3.4e38).unwrap();
    bad.extend(check_extreme(
        "f32 cylinder F 1.05e7 t 3.4e38",
        &l,
        disc(1.05e7),
        s32,
        None,
    ));
    // With radius > falloff the light is lit out to the radius (as
    // POV-Ray renders it), here the whole sphere.
    let l = SpotLight::new(z32, Vec3::Z, f32::MAX, f32::MIN_POSITIVE, 0.0).unwrap();
    let bound = cone_solid_angle(f64::from(f32::MAX));
    bad.extend(check_extreme(
        "f32 spot R MAX F MIN_POSITIVE",
        &l,
        bound,
        s32,
        None,
    ));
    // Falloff² alone is far past the type's range: any share of the disc
    // (radius 0: the smoothstep band over the whole disc) saturates.
    let l = CylinderLight::new(z32, Vec3::Z, 0.0, 1e38, 0.0).unwrap();
    let max32 = f64::from(f32::MAX);
    bad.extend(check_extreme(
        "f32 cylinder F 1e38",
        &l,
        f64::MAX,
        s32,
        Some(max32),
    ));
    let l = DCylinderLight::new(z64, DVec3::Z, 0.0, f64::MAX / 4.0, 0.0).unwrap();
    bad.extend(check_extreme(
        "f64 cylinder F MAX/4",
        &l,
        f64::INFINITY,
        s64,
        Some(f64::MAX),
    ));
    let l = CylinderLight::new(z32, Vec3::Z, 0.0, 1e-30, 0.0).unwrap();
    bad.extend(check_extreme(
        "f32 cylinder F 1e-30",
        &l,
        disc(1e-30),
        s32,
        None,
    ));
    if l.emission_pdf_at(z32) != 0.0 {
        bad.push(format!(
            "f32 cylinder F 1e-30: pdf at the location {:e}",
            l.emission_pdf_at(z32)
        ));
    }
    // Huge tightness on every type and width, inner cones of every size.
    for t in [1e10, 1e30, 3.4e38] {
        for (r, f) in [(0.0, 30.0), (10.0, 30.0), (30.0, 30.0), (89.0, 90.0)] {
            let name = format!("spot R {r} F {f} t {t:e}");
            let l = SpotLight::new(z32, Vec3::Z, r as f32, f as f32, t as f32).unwrap();
            bad.extend(check_extreme(
                &format!("f32 {name}"),
                &l,
                cone_solid_angle(f),
                s32,
                None,
            ));
            let l = DSpotLight::new(z64, DVec3::Z, r, f, t).unwrap();
            bad.extend(check_extreme(
                &format!("f64 {name}"),
                &l,
                cone_solid_angle(f),
                s64,
                None,
            ));
            let name = format!("cylinder R {r} F {f} t {t:e}");
            let l = CylinderLight::new(z32, Vec3::Z, r as f32, f as f32, t as f32).unwrap();
            bad.extend(check_extreme(
                &format!("f32 {name}"),
                &l,
                disc(f),
                s32,
                None,
            ));
            let l = DCylinderLight::new(z64, DVec3::Z, r, f, t).unwrap();
            bad.extend(check_extreme(
                &format!("f64 {name}"),
                &l,
                disc(f),
                s64,
                None,
            ));
        }
    }
    for t in [1e100, 1e300, f64::MAX] {
        let l = DSpotLight::new(z64, DVec3::Z, 5.0, 40.0, t).unwrap();
        bad.extend(check_extreme(
            &format!("f64 spot t {t:e}"),
            &l,
            cone_solid_angle(40.0),
            s64,
            None,
        ));
        let l = DCylinderLight::new(z64, DVec3::Z, 0.5, 2.0, t).unwrap();
        bad.extend(check_extreme(
            &format!("f64 cylinder t {t:e}"),
            &l,
            disc(2.0),
            s64,
            None,
        ));
    }
    assert!(
        bad.is_empty(),
        "{} failures:\n{}",
        bad.len(),
        bad.join("\n")
    );
}
