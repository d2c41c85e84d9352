//! One kernel, written three ways: the spotlight attenuation with
//! tightness 0 and a smooth band, in versine form, f32, structure of arrays.
//!
//! `d = p − L; k = d·a; dist2 = d·d; perp2 = |d×a|²;
//! u = perp2 / (√dist2 · (√dist2 + k))` (the versine of the angle),
//! `p = clamp((vF − u)/(vF − vR), 0, 1)`, `A = k > 0 ? p²(3 − 2p) : 0`.

/// The light, with its constants computed once in f64.
#[derive(Clone, Copy, Debug)]
pub struct Consts {
    pub l: [f32; 3],
    pub a: [f32; 3],
    pub v_falloff: f32,
    pub inv_band: f32,
}

impl Consts {
    pub fn new(location: [f32; 3], point_at: [f32; 3], radius_deg: f64, falloff_deg: f64) -> Self {
        let d: Vec<f64> = (0..3)
            .map(|i| point_at[i] as f64 - location[i] as f64)
            .collect();
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let versine = |deg: f64| 2.0 * (deg.to_radians() / 2.0).sin().powi(2);
        let (vr, vf) = (versine(radius_deg), versine(falloff_deg));
        Consts {
            l: location,
            a: [(d[0] / n) as f32, (d[1] / n) as f32, (d[2] / n) as f32],
            v_falloff: vf as f32,
            inv_band: (1.0 / (vf - vr)) as f32,
        }
    }
}

#[inline(always)]
fn point(c: &Consts, x: f32, y: f32, z: f32) -> f32 {
    let (dx, dy, dz) = (x - c.l[0], y - c.l[1], z - c.l[2]);
    let [ax, ay, az] = c.a;
    let k = dx * ax + dy * ay + dz * az;
    let dist2 = dx * dx + dy * dy + dz * dz;
    let (cx, cy, cz) = (dy * az - dz * ay, dz * ax - dx * az, dx * ay - dy * ax);
    let perp2 = cx * cx + cy * cy + cz * cz;
    let r = dist2.sqrt();
    let u = perp2 / (r * (r + k));
    let p = ((c.v_falloff - u) * c.inv_band).clamp(0.0, 1.0);
    if k > 0.0 {
        p * p * (3.0 - 2.0 * p)
    } else {
        0.0
    }
}

#[inline(always)]
fn scalar_body(c: &Consts, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    let n = out.len();
    let (xs, ys, zs) = (&xs[..n], &ys[..n], &zs[..n]);
    for i in 0..n {
        out[i] = point(c, xs[i], ys[i], zs[i]);
    }
}

/// (c) The plain loop, compiled for the default target only.
#[inline(never)]
pub fn plain(c: &Consts, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    scalar_body(c, xs, ys, zs, out)
}

/// (a) The same plain loop, cloned per target by `multiversion` and left to
/// LLVM's autovectoriser.
#[multiversion::multiversion(targets("x86_64+avx512f", "x86_64+avx2+fma"))]
pub fn multiversioned(c: &Consts, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    scalar_body(c, xs, ys, zs, out)
}

/// (b) `pulp`: written once against its `Simd` trait, run through
/// `Arch::dispatch` (V4 = AVX-512, V3 = AVX2+FMA, else scalar).
pub struct PulpOp<'a> {
    pub c: Consts,
    pub xs: &'a [f32],
    pub ys: &'a [f32],
    pub zs: &'a [f32],
    pub out: &'a mut [f32],
}

impl pulp::WithSimd for PulpOp<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, s: S) {
        let PulpOp { c, xs, ys, zs, out } = self;
        let n = out.len();
        let (xs, ys, zs) = (&xs[..n], &ys[..n], &zs[..n]);
        let (xv, xt) = S::as_simd_f32s(xs);
        let (yv, yt) = S::as_simd_f32s(ys);
        let (zv, zt) = S::as_simd_f32s(zs);
        let (ov, ot) = S::as_mut_simd_f32s(out);
        let (lx, ly, lz) = (
            s.splat_f32s(c.l[0]),
            s.splat_f32s(c.l[1]),
            s.splat_f32s(c.l[2]),
        );
        let (ax, ay, az) = (
            s.splat_f32s(c.a[0]),
            s.splat_f32s(c.a[1]),
            s.splat_f32s(c.a[2]),
        );
        let vf = s.splat_f32s(c.v_falloff);
        let inv = s.splat_f32s(c.inv_band);
        let (zero, one) = (s.splat_f32s(0.0), s.splat_f32s(1.0));
        let (two, three) = (s.splat_f32s(2.0), s.splat_f32s(3.0));
        for (((o, &x), &y), &z) in ov.iter_mut().zip(xv).zip(yv).zip(zv) {
            let dx = s.sub_f32s(x, lx);
            let dy = s.sub_f32s(y, ly);
            let dz = s.sub_f32s(z, lz);
            let k = s.mul_add_f32s(dz, az, s.mul_add_f32s(dy, ay, s.mul_f32s(dx, ax)));
            let dist2 = s.mul_add_f32s(dz, dz, s.mul_add_f32s(dy, dy, s.mul_f32s(dx, dx)));
            let cx = s.sub_f32s(s.mul_f32s(dy, az), s.mul_f32s(dz, ay));
            let cy = s.sub_f32s(s.mul_f32s(dz, ax), s.mul_f32s(dx, az));
            let cz = s.sub_f32s(s.mul_f32s(dx, ay), s.mul_f32s(dy, ax));
            let perp2 = s.mul_add_f32s(cz, cz, s.mul_add_f32s(cy, cy, s.mul_f32s(cx, cx)));
            let r = s.sqrt_f32s(dist2);
            let u = s.div_f32s(perp2, s.mul_f32s(r, s.add_f32s(r, k)));
            let p = s.mul_f32s(s.sub_f32s(vf, u), inv);
            let p = s.min_f32s(s.max_f32s(p, zero), one);
            let a = s.mul_f32s(s.mul_f32s(p, p), s.negate_mul_add_f32s(two, p, three));
            *o = s.select_f32s(s.greater_than_f32s(k, zero), a, zero);
        }
        for (((o, &x), &y), &z) in ot.iter_mut().zip(xt).zip(yt).zip(zt) {
            *o = point(&c, x, y, z);
        }
    }
}

/// (b) entry point; `arch` is detected once by the caller (`Arch::new()`).
#[inline(never)]
pub fn pulp_kernel(
    arch: pulp::Arch,
    c: &Consts,
    xs: &[f32],
    ys: &[f32],
    zs: &[f32],
    out: &mut [f32],
) {
    arch.dispatch(PulpOp {
        c: *c,
        xs,
        ys,
        zs,
        out,
    })
}

/// A kernel over SoA points.
pub type KernelFn = fn(&Consts, &[f32], &[f32], &[f32], &mut [f32]);

/// `n` points on the plane y = 0 under the light, |x|, |z| <= 12.5 (about
/// half inside the 45° falloff cone: pi·10² / 25² = 0.50), as `[xs, ys, zs]`.
pub fn plane_points(n: usize) -> [Vec<f32>; 3] {
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut rnd = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32 * 25.0 - 12.5
    };
    let xs: Vec<f32> = (0..n).map(|_| rnd()).collect();
    let zs: Vec<f32> = (0..n).map(|_| rnd()).collect();
    [xs, vec![0.0; n], zs]
}

/// (e) The minimal kernel by hand with `std::arch` AVX-512 intrinsics under
/// `#[target_feature]`, the mechanism the crate uses, without the crate's
/// range checks and chunk skipping: isolates the dispatch mechanism from
/// the extra work the crate does. `None` if the CPU lacks AVX-512F.
pub fn std_arch_avx512() -> Option<KernelFn> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx512f") {
        return Some(|c, xs, ys, zs, out| {
            // SAFETY: AVX-512F was detected just above.
            unsafe { avx512::run(c, xs, ys, zs, out) }
        });
    }
    None
}

/// The offsets from `l` of the 16 points from `i` on, for AVX-512 kernels.
///
/// # Safety
/// The CPU must support AVX-512F, and `i + 16` must be at most the length
/// of each slice.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
#[inline]
pub unsafe fn avx512_offsets(
    [xs, ys, zs]: [&[f32]; 3],
    i: usize,
    [lx, ly, lz]: [std::arch::x86_64::__m512; 3],
) -> [std::arch::x86_64::__m512; 3] {
    use std::arch::x86_64::*;
    debug_assert!(i + 16 <= xs.len().min(ys.len()).min(zs.len()));
    // SAFETY: the caller guarantees i + 16 <= the length of every slice.
    unsafe {
        [
            _mm512_sub_ps(_mm512_loadu_ps(xs.as_ptr().add(i)), lx),
            _mm512_sub_ps(_mm512_loadu_ps(ys.as_ptr().add(i)), ly),
            _mm512_sub_ps(_mm512_loadu_ps(zs.as_ptr().add(i)), lz),
        ]
    }
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use super::{avx512_offsets, point, Consts};
    use std::arch::x86_64::*;

    #[target_feature(enable = "avx512f")]
    pub(super) fn run(c: &Consts, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
        let n = out.len();
        let (xs, ys, zs) = (&xs[..n], &ys[..n], &zs[..n]);
        let s = _mm512_set1_ps;
        let (lx, ly, lz) = (s(c.l[0]), s(c.l[1]), s(c.l[2]));
        let (ax, ay, az) = (s(c.a[0]), s(c.a[1]), s(c.a[2]));
        let (vf, inv, zero, one) = (s(c.v_falloff), s(c.inv_band), s(0.0), s(1.0));
        let (two, three) = (s(2.0), s(3.0));
        let mut i = 0;
        while i + 16 <= n {
            // SAFETY: i + 16 <= n, the length of all four slices; AVX-512F
            // is enabled here.
            let [dx, dy, dz] = unsafe { avx512_offsets([xs, ys, zs], i, [lx, ly, lz]) };
            let k = _mm512_fmadd_ps(dz, az, _mm512_fmadd_ps(dy, ay, _mm512_mul_ps(dx, ax)));
            let dist2 = _mm512_fmadd_ps(dz, dz, _mm512_fmadd_ps(dy, dy, _mm512_mul_ps(dx, dx)));
            let cx = _mm512_fmsub_ps(dy, az, _mm512_mul_ps(dz, ay));
            let cy = _mm512_fmsub_ps(dz, ax, _mm512_mul_ps(dx, az));
            let cz = _mm512_fmsub_ps(dx, ay, _mm512_mul_ps(dy, ax));
            let perp2 = _mm512_fmadd_ps(cz, cz, _mm512_fmadd_ps(cy, cy, _mm512_mul_ps(cx, cx)));
            let r = _mm512_sqrt_ps(dist2);
            let u = _mm512_div_ps(perp2, _mm512_mul_ps(r, _mm512_add_ps(r, k)));
            let p = _mm512_mul_ps(_mm512_sub_ps(vf, u), inv);
            let p = _mm512_min_ps(_mm512_max_ps(p, zero), one);
            let a = _mm512_mul_ps(_mm512_mul_ps(p, p), _mm512_fnmadd_ps(two, p, three));
            let lit = _mm512_cmp_ps_mask::<_CMP_GT_OQ>(k, zero);
            // SAFETY: as for the loads.
            unsafe { _mm512_storeu_ps(out.as_mut_ptr().add(i), _mm512_maskz_mov_ps(lit, a)) };
            i += 16;
        }
        for j in i..n {
            out[j] = point(c, xs[j], ys[j], zs[j]);
        }
    }
}

/// (a') The same loop with only the AVX2+FMA clone (and the baseline), to
/// compare with the crate's AVX2 kernel on this AVX-512 machine.
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
pub fn multiversioned_avx2(c: &Consts, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
    scalar_body(c, xs, ys, zs, out)
}

/// (b') pulp pinned to V3 (AVX2+FMA); `None` if the CPU lacks it.
#[cfg(target_arch = "x86_64")]
pub fn pulp_v3() -> Option<pulp::x86::V3> {
    pulp::x86::V3::try_new()
}

/// (b') entry point.
#[cfg(target_arch = "x86_64")]
#[inline(never)]
pub fn pulp_kernel_v3(
    v3: pulp::x86::V3,
    c: &Consts,
    xs: &[f32],
    ys: &[f32],
    zs: &[f32],
    out: &mut [f32],
) {
    pulp::Simd::vectorize(
        v3,
        PulpOp {
            c: *c,
            xs,
            ys,
            zs,
            out,
        },
    )
}
