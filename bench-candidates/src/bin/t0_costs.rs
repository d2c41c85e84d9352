//! What each part of the tightness-0 spotlight kernel costs on this CPU:
//! the crate's AVX-512 t = 0 arithmetic written out in `std::arch`, and
//! the same with the square root, the division or the cross product
//! replaced by something cheaper (wrong results; timing only), and with
//! both replaced by refined estimates (right to about 2^-22). The
//! variants are interleaved round by round, best of many short samples.
//! Usage: `cargo run --release --bin t0_costs`.

use bench_candidates::{avx512_offsets, plane_points};
use std::arch::x86_64::*;
use std::hint::black_box;
use std::time::Instant;

const N: usize = 4096;

/// The plane scene's light: at (0, 10, 0) pointing down, band 30°–45°.
#[derive(Clone, Copy)]
struct Light {
    location: [f32; 3],
    axis: [f32; 3],
    lit_sin2: f32,
    u_edge: f32,
    inv_width: f32,
}

type Kernel = unsafe fn(Light, &[f32], &[f32], &[f32], &mut [f32]);

/// One variant: `$sqrt` keeps the square root, `$div` the division,
/// `$cross` the cross product (else `|d|² − k²`); `$approx` replaces the
/// square root and the division by `rsqrt14`/`rcp14` estimates with one
/// Newton step each (about 2^-22 relative: enough for the `Fast` tier).
macro_rules! variant {
    ($name:ident, sqrt: $sqrt:expr, div: $div:expr, cross: $cross:expr, approx: $approx:expr) => {
        /// # Safety
        /// The CPU must support AVX-512F.
        #[target_feature(enable = "avx512f")]
        unsafe fn $name(l: Light, xs: &[f32], ys: &[f32], zs: &[f32], out: &mut [f32]) {
            let s = |v: f32| _mm512_set1_ps(v);
            let [lx, ly, lz] = l.location.map(s);
            let [ax, ay, az] = l.axis.map(s);
            let (lit, u_edge, inv_width) = (s(l.lit_sin2), s(l.u_edge), s(l.inv_width));
            let (zero, one, three) = (s(0.0), s(1.0), s(3.0));
            let (min_d2, max_d2) = (s(1e-30), s(1e30));
            let n = out.len().min(xs.len()).min(ys.len()).min(zs.len());
            let mut i = 0;
            while i + 16 <= n {
                // SAFETY: i + 16 <= n, the length of every slice; AVX-512F is
                // enabled here.
                let [dx, dy, dz] = unsafe { avx512_offsets([xs, ys, zs], i, [lx, ly, lz]) };
                let dot = |a: [__m512; 3], b: [__m512; 3]| {
                    _mm512_add_ps(
                        _mm512_add_ps(_mm512_mul_ps(a[0], b[0]), _mm512_mul_ps(a[1], b[1])),
                        _mm512_mul_ps(a[2], b[2]),
                    )
                };
                let k = dot([dx, dy, dz], [ax, ay, az]);
                let d2 = dot([dx, dy, dz], [dx, dy, dz]);
                let p2 = if $cross {
                    let cx = _mm512_sub_ps(_mm512_mul_ps(dy, az), _mm512_mul_ps(dz, ay));
                    let cy = _mm512_sub_ps(_mm512_mul_ps(dz, ax), _mm512_mul_ps(dx, az));
                    let cz = _mm512_sub_ps(_mm512_mul_ps(dx, ay), _mm512_mul_ps(dy, ax));
                    dot([cx, cy, cz], [cx, cy, cz])
                } else {
                    _mm512_sub_ps(d2, _mm512_mul_ps(k, k))
                };
                let safe = _mm512_cmp_ps_mask::<_CMP_GE_OQ>(d2, min_d2)
                    & _mm512_cmp_ps_mask::<_CMP_LE_OQ>(d2, max_d2);
                let lit_mask = safe
                    & _mm512_cmp_ps_mask::<_CMP_LT_OQ>(zero, k)
                    & _mm512_cmp_ps_mask::<_CMP_LT_OQ>(p2, _mm512_mul_ps(lit, d2));
                let a = if lit_mask == 0 {
                    zero
                } else {
                    let u = if $approx {
                        // r ≈ 1/|d|, then u = perp² r² / (1 + k r).
                        let r0 = _mm512_rsqrt14_ps(d2);
                        let h = _mm512_mul_ps(_mm512_mul_ps(d2, r0), r0);
                        let r = _mm512_mul_ps(r0, _mm512_fnmadd_ps(s(0.5), h, s(1.5)));
                        let q = _mm512_fmadd_ps(k, r, one);
                        let i0 = _mm512_rcp14_ps(q);
                        let i = _mm512_fmadd_ps(i0, _mm512_fnmadd_ps(q, i0, one), i0);
                        _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(p2, r), r), i)
                    } else {
                        let dist = if $sqrt { _mm512_sqrt_ps(d2) } else { d2 };
                        let den = _mm512_mul_ps(dist, _mm512_add_ps(dist, k));
                        if $div {
                            _mm512_div_ps(p2, den)
                        } else {
                            _mm512_mul_ps(p2, den)
                        }
                    };
                    let t = _mm512_mul_ps(_mm512_sub_ps(u_edge, u), inv_width);
                    let t = _mm512_min_ps(_mm512_max_ps(t, zero), one);
                    let band = _mm512_mul_ps(
                        _mm512_mul_ps(t, t),
                        _mm512_sub_ps(three, _mm512_add_ps(t, t)),
                    );
                    _mm512_mask_blend_ps(lit_mask, zero, band)
                };
                // SAFETY: i + 16 <= n <= out.len().
                unsafe { _mm512_storeu_ps(out.as_mut_ptr().add(i), a) };
                if safe != 0xffff {
                    black_box(i); // the crate redoes such lanes on its robust path
                }
                i += 16;
            }
        }
    };
}

variant!(full, sqrt: true, div: true, cross: true, approx: false);
variant!(no_sqrt, sqrt: false, div: true, cross: true, approx: false);
variant!(no_div, sqrt: true, div: false, cross: true, approx: false);
variant!(neither, sqrt: false, div: false, cross: true, approx: false);
variant!(no_cross, sqrt: true, div: true, cross: false, approx: false);
variant!(estimates, sqrt: true, div: true, cross: true, approx: true);

fn main() {
    assert!(is_x86_feature_detected!("avx512f"), "needs AVX-512F");
    let [xs, ys, zs] = plane_points(N);
    let mut out = vec![0.0f32; N];
    let versine = |deg: f64| 1.0 - deg.to_radians().cos();
    let light = Light {
        location: [0.0, 10.0, 0.0],
        axis: [0.0, -1.0, 0.0],
        lit_sin2: (0.5 * (1.0 + 1.0 / 1024.0)) as f32,
        u_edge: versine(45.0) as f32,
        inv_width: (1.0 / (versine(45.0) - versine(30.0))) as f32,
    };
    let variants: [(&str, Kernel); 6] = [
        ("the t = 0 kernel", full),
        ("without the square root", no_sqrt),
        ("without the division", no_div),
        ("without either", neither),
        ("|d|² − k² for the cross product", no_cross),
        ("rsqrt14/rcp14 + Newton for both", estimates),
    ];
    let mut best = [f64::MAX; 6];
    for _ in 0..400 {
        for (j, (_, f)) in variants.iter().enumerate() {
            let start = Instant::now();
            for _ in 0..8 {
                // SAFETY: AVX-512F was detected above.
                unsafe { f(light, black_box(&xs), &ys, &zs, &mut out) };
                black_box(&mut out);
            }
            best[j] = best[j].min(start.elapsed().as_secs_f64() * 1e9 / (8 * N) as f64);
        }
    }
    for (j, (name, _)) in variants.iter().enumerate() {
        println!(
            "{name:34} {:.3} ns/point ({:.2} of the kernel)",
            best[j],
            best[j] / best[0]
        );
    }
}
