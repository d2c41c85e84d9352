//! What the benches measure the crate against, and the scenes they measure
//! it on.
//!
//! - [`NaiveF64`]: POV-Ray's formula as the issue states it, written the
//!   obvious way in `f64`: normalise `X − L`, dot with the axis, `powf`, the
//!   cubic spline. The speed targets are ratios against it.
//! - [`NaiveF32`]: the same formula with `glam::Vec3` and `f32::powf`, in
//!   cosine space: what a renderer would write without this crate.
//! - [`plain_loop`]: reads the three input arrays and writes the output,
//!   and nothing else: the memory-bandwidth floor for streaming.
//!
//! Nothing here calls the crate's evaluation code; the baselines are
//! written from SEMANTICS.md.
#![allow(dead_code)]

use spotlight::glam::Vec3;

/// POV-Ray's spotlight in plain `f64`, constants taken once.
#[derive(Clone, Copy, Debug)]
pub struct NaiveF64 {
    location: [f64; 3],
    axis: [f64; 3],
    cos_radius: f64,
    cos_falloff: f64,
    tightness: f64,
}

impl NaiveF64 {
    pub fn new(
        location: [f32; 3],
        point_at: [f32; 3],
        radius_deg: f32,
        falloff_deg: f32,
        tightness: f32,
    ) -> Self {
        let l = location.map(f64::from);
        let p = point_at.map(f64::from);
        let d = [p[0] - l[0], p[1] - l[1], p[2] - l[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        NaiveF64 {
            location: l,
            axis: d.map(|c| c / len),
            cos_radius: f64::from(radius_deg).to_radians().cos(),
            cos_falloff: f64::from(falloff_deg).to_radians().cos(),
            tightness: f64::from(tightness),
        }
    }

    /// The attenuation at `x`: normalise, dot, `powf`, spline.
    #[inline]
    pub fn at(&self, x: [f64; 3]) -> f64 {
        let l = self.location;
        let d = [x[0] - l[0], x[1] - l[1], x[2] - l[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let dir = d.map(|c| c / len);
        let a = self.axis;
        let cos = dir[0] * a[0] + dir[1] * a[1] + dir[2] * a[2];
        if cos <= 0.0 {
            return 0.0;
        }
        let mut att = if self.tightness == 0.0 {
            1.0
        } else {
            cos.powf(self.tightness)
        };
        if self.cos_radius > 0.0 && cos < self.cos_radius {
            att *= spline(cos, self.cos_falloff, self.cos_radius);
        }
        att
    }

    /// [`at`](Self::at) for `f32` structure-of-arrays points, written as
    /// `f32`.
    pub fn batch(&self, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
        assert!(xs.len() == out.len() && ys.len() == out.len() && zs.len() == out.len());
        for i in 0..out.len() {
            let x = [f64::from(xs[i]), f64::from(ys[i]), f64::from(zs[i])];
            out[i] = self.at(x) as f32;
        }
    }
}

/// POV-Ray's cubic spline in cosine space: 0 below `cos_falloff`, 1 from
/// `cos_radius` on, `p²(3 − 2p)` between.
#[inline]
fn spline<F>(c: F, cos_falloff: F, cos_radius: F) -> F
where
    F: Copy
        + PartialOrd
        + core::ops::Sub<Output = F>
        + core::ops::Div<Output = F>
        + core::ops::Mul<Output = F>
        + From<u8>,
{
    if c < cos_falloff {
        F::from(0)
    } else if c >= cos_radius {
        F::from(1)
    } else {
        let p = (c - cos_falloff) / (cos_radius - cos_falloff);
        p * p * (F::from(3) - F::from(2) * p)
    }
}

/// The same formula in `f32` with `glam::Vec3` and `f32::powf`.
#[derive(Clone, Copy, Debug)]
pub struct NaiveF32 {
    location: Vec3,
    axis: Vec3,
    cos_radius: f32,
    cos_falloff: f32,
    tightness: f32,
}

impl NaiveF32 {
    pub fn new(
        location: [f32; 3],
        point_at: [f32; 3],
        radius_deg: f32,
        falloff_deg: f32,
        tightness: f32,
    ) -> Self {
        let location = Vec3::from_array(location);
        NaiveF32 {
            location,
            axis: (Vec3::from_array(point_at) - location).normalize(),
            cos_radius: radius_deg.to_radians().cos(),
            cos_falloff: falloff_deg.to_radians().cos(),
            tightness,
        }
    }

    #[inline]
    pub fn at(&self, x: Vec3) -> f32 {
        let cos = (x - self.location).normalize().dot(self.axis);
        if cos <= 0.0 {
            return 0.0;
        }
        let mut att = if self.tightness == 0.0 {
            1.0
        } else {
            cos.powf(self.tightness)
        };
        if self.cos_radius > 0.0 && cos < self.cos_radius {
            att *= spline(cos, self.cos_falloff, self.cos_radius);
        }
        att
    }

    pub fn batch(&self, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
        assert!(xs.len() == out.len() && ys.len() == out.len() && zs.len() == out.len());
        for i in 0..out.len() {
            out[i] = self.at(Vec3::new(xs[i], ys[i], zs[i]));
        }
    }
}

/// Reads the three input arrays and writes the output: the least any
/// streaming evaluation has to do.
#[inline(never)]
pub fn plain_loop(xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    let n = out.len();
    let (xs, ys, zs) = (&xs[..n], &ys[..n], &zs[..n]);
    for i in 0..n {
        out[i] = xs[i] + ys[i] + zs[i];
    }
}

// The tests' seeded generator (SplitMix64, `tests/common/rng.rs`), so
// every run and every bench sees the same points without a dependency.
#[path = "../../tests/common/rng.rs"]
mod rng;
pub use rng::Rng;

/// Points in structure-of-arrays form.
#[derive(Clone, Debug, Default)]
pub struct Soa {
    pub xs: Vec<f32>,
    pub ys: Vec<f32>,
    pub zs: Vec<f32>,
}

impl Soa {
    pub fn len(&self) -> usize {
        self.xs.len()
    }
    pub fn push(&mut self, p: [f32; 3]) {
        self.xs.push(p[0]);
        self.ys.push(p[1]);
        self.zs.push(p[2]);
    }
    pub fn points(&self) -> Vec<Vec3> {
        (0..self.len())
            .map(|i| Vec3::new(self.xs[i], self.ys[i], self.zs[i]))
            .collect()
    }
    pub fn point(&self, i: usize) -> [f32; 3] {
        [self.xs[i], self.ys[i], self.zs[i]]
    }
}

/// The benches' usual scene: a light [`PLANE_LIGHT_HEIGHT`] above the
/// plane `y = 0`, pointing straight down, with a smooth band from
/// [`PLANE_RADIUS`] to [`PLANE_FALLOFF`].
pub const PLANE_LIGHT: [f32; 3] = [0.0, PLANE_LIGHT_HEIGHT, 0.0];
pub const PLANE_POINT_AT: [f32; 3] = [0.0, 0.0, 0.0];
pub const PLANE_LIGHT_HEIGHT: f32 = 10.0;
pub const PLANE_RADIUS: f32 = 30.0;
pub const PLANE_FALLOFF: f32 = 45.0;
/// Half the side of the square of the plane the points are spread over:
/// the falloff cone lights a disc of radius `height · tan 45° = 10`, area
/// `100π ≈ 314`, about half of the square's `(2 · 12.5)² = 625`.
pub const PLANE_HALF_SIDE: f64 = 12.5;

/// `n` points spread uniformly at random (not in scan order, so that a SIMD
/// chunk is rarely all dark: the early-out helps least) over the square
/// under the plane light; about half of them are inside the falloff cone.
pub fn plane_points(n: usize, seed: u64) -> Soa {
    let mut rng = Rng::new(seed);
    let mut soa = Soa::default();
    for _ in 0..n {
        let x = rng.uniform(-PLANE_HALF_SIDE, PLANE_HALF_SIDE) as f32;
        let z = rng.uniform(-PLANE_HALF_SIDE, PLANE_HALF_SIDE) as f32;
        soa.push([x, 0.0, z]);
    }
    soa
}

/// `n` points all at `angle_deg` from the plane light's axis (the `-y`
/// axis), at distances 1 to 100 from it, in random directions around it.
pub fn points_at_angle(n: usize, angle_deg: f64, seed: u64) -> Soa {
    let mut rng = Rng::new(seed);
    let (s, c) = angle_deg.to_radians().sin_cos();
    let l = PLANE_LIGHT.map(f64::from);
    let mut soa = Soa::default();
    for _ in 0..n {
        let dist = rng.uniform(1.0, 100.0);
        let phi = rng.uniform(0.0, std::f64::consts::TAU);
        let dir = [s * phi.cos(), -c, s * phi.sin()];
        soa.push([0, 1, 2].map(|k| (l[k] + dist * dir[k]) as f32));
    }
    soa
}

/// The fraction of points of `soa` inside the plane light's falloff cone.
pub fn lit_fraction(soa: &Soa) -> f64 {
    let naive = NaiveF64::new(
        PLANE_LIGHT,
        PLANE_POINT_AT,
        PLANE_RADIUS,
        PLANE_FALLOFF,
        0.0,
    );
    let lit = (0..soa.len())
        .filter(|&i| naive.at(soa.point(i).map(f64::from)) > 0.0)
        .count();
    lit as f64 / soa.len() as f64
}
