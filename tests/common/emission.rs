//! Independent references for `tests/emission.rs`, written from the model
//! (README "The model", the emission issue's formulas) without any of the
//! crate's code: the spot and cylinder profiles in `f64`, Gauss–Legendre
//! quadrature (nodes computed here by Newton's method), the pooled Pearson
//! statistic of Mitsuba 3's `math::chi2` and the chi-square survival
//! function from a regularized incomplete gamma function; and, re-exported,
//! the tests' seeded RNG (`tests/common/rng.rs`).
#![allow(dead_code)]
// `!(v < 1.0)` on purpose: NaN is outside the lit region.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::f64::consts::{FRAC_PI_2, PI, TAU};

// ---------------------------------------------------------------------------
// Seeded random numbers: the tests' SplitMix64 (Steele, Lea, Flood 2014), a
// fixed seed giving the same stream on every run and platform.

#[path = "rng.rs"]
mod rng;
pub use rng::Rng;

#[path = "vector.rs"]
mod vector;
pub use vector::{add, cross, dot, norm, normalized_by_inverse, scale, sub};

// ---------------------------------------------------------------------------
// Small vector helpers (the plain ones are `vector.rs`'s, above).

/// The angle between two unit vectors, accurate at every angle:
/// `2·atan2(|d − a|, |d + a|)`.
pub fn angle_between(d: [f64; 3], a: [f64; 3]) -> f64 {
    2.0 * norm(sub(d, a)).atan2(norm(add(d, a)))
}

/// The versine `1 − cos θ` between two (nearly) unit vectors, from
/// `|d − a|²` and `|d + a|²` (their sum is 4 for unit vectors, so the
/// ratio also removes a length error): no cosine near 1 is formed.
pub fn versine_between(d: [f64; 3], a: [f64; 3]) -> f64 {
    let m = dot(sub(d, a), sub(d, a));
    let p = dot(add(d, a), add(d, a));
    2.0 * m / (m + p)
}

/// A right-handed orthonormal frame `(e1, e2)` perpendicular to the unit
/// vector `a` (my own construction: cross with the coordinate axis least
/// aligned with `a`).
pub fn frame(a: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if a[0].abs() <= a[1].abs() && a[0].abs() <= a[2].abs() {
        [1.0, 0.0, 0.0]
    } else if a[1].abs() <= a[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let e1 = normalized_by_inverse(cross(a, helper));
    let e2 = cross(a, e1);
    (e1, e2)
}

/// Azimuth of `d` about `a` in the frame `frame(a)`, in [0, 2π).
pub fn azimuth(d: [f64; 3], frame: ([f64; 3], [f64; 3])) -> f64 {
    let phi = dot(d, frame.1).atan2(dot(d, frame.0));
    if phi < 0.0 {
        phi + TAU
    } else {
        phi
    }
}

/// The unit vector at angle θ from `a` and azimuth φ in `frame`.
pub fn direction(a: [f64; 3], frame: ([f64; 3], [f64; 3]), theta: f64, phi: f64) -> [f64; 3] {
    let (s, c) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    add(
        add(scale(frame.0, s * cp), scale(frame.1, s * sp)),
        scale(a, c),
    )
}

// ---------------------------------------------------------------------------
// The profiles.

/// `2 sin²(θ/2)` for θ in degrees (absolute value).
pub fn versine_deg(deg: f64) -> f64 {
    let s = (deg.abs().to_radians() * 0.5).sin();
    2.0 * s * s
}

/// The angle (radians) of versine `v` in [0, 2]: `2 asin(√(v/2))`.
pub fn angle_of_versine(v: f64) -> f64 {
    2.0 * (v * 0.5).sqrt().min(1.0).asin()
}

/// `(1 − v)^t` through `ln_1p`, exact to rounding near 0; 1 for `t = 0`.
pub fn pow_one_minus(v: f64, t: f64) -> f64 {
    if t == 0.0 {
        1.0
    } else {
        (t * (-v).ln_1p()).exp()
    }
}

fn smoothstep(p: f64) -> f64 {
    p * p * (3.0 - 2.0 * p)
}

/// A spotlight's profile in the versine `v = 1 − cos θ`.
#[derive(Clone, Copy, Debug)]
pub struct SpotProfile {
    pub radius_deg: f64,
    pub falloff_deg: f64,
    pub tightness: f64,
    pub v_r: f64,
    pub v_f: f64,
    /// No band: the radius reaches 90° or more.
    pub wide: bool,
    /// The largest lit versine.
    pub v_lit: f64,
}

impl SpotProfile {
    pub fn new(radius_deg: f64, falloff_deg: f64, tightness: f64) -> Self {
        let v_r = versine_deg(radius_deg);
        let v_f = versine_deg(falloff_deg);
        let wide = radius_deg.abs() >= 90.0;
        let v_lit = if wide {
            1.0
        } else if v_f <= v_r {
            v_r
        } else {
            v_f.min(1.0)
        };
        SpotProfile {
            radius_deg,
            falloff_deg,
            tightness,
            v_r,
            v_f,
            wide,
            v_lit,
        }
    }

    /// The attenuation at versine `v`.
    pub fn at(&self, v: f64) -> f64 {
        if !(v < 1.0) {
            return 0.0;
        }
        let tilt = pow_one_minus(v.max(0.0), self.tightness);
        if self.wide || v <= self.v_r {
            tilt
        } else if v < self.v_f {
            tilt * smoothstep((self.v_f - v) / (self.v_f - self.v_r))
        } else {
            0.0
        }
    }

    /// The largest lit angle, radians.
    pub fn theta_lit(&self) -> f64 {
        if self.v_lit >= 1.0 {
            FRAC_PI_2
        } else {
            angle_of_versine(self.v_lit)
        }
    }

    /// Where the profile is not smooth, in [0, v_lit].
    pub fn breaks(&self) -> Vec<f64> {
        let mut b = vec![0.0];
        if !self.wide && self.v_r > 0.0 && self.v_r < self.v_lit {
            b.push(self.v_r);
        }
        b.push(self.v_lit);
        b
    }

    /// `∫₀^v_lit A dv`, by adaptive Gauss–Legendre between the breaks.
    pub fn mass(&self) -> f64 {
        self.mass_between(0.0, self.v_lit)
    }

    pub fn mass_between(&self, lo: f64, hi: f64) -> f64 {
        integrate_pieces(|v| self.at(v), &self.breaks(), lo, hi)
    }

    /// The power `2π ∫ A dv`.
    pub fn power(&self) -> f64 {
        TAU * self.mass()
    }

    /// The mass fraction of the inner cone (where the band starts), or
    /// `None` without a band.
    pub fn inner_fraction(&self) -> Option<f64> {
        (!self.wide && self.v_r > 0.0 && self.v_r < self.v_lit)
            .then(|| self.mass_between(0.0, self.v_r) / self.mass())
    }

    /// The largest change of `A` when θ moves by up to δ either way (the
    /// profile is monotone in θ on [0, π]).
    pub fn spread(&self, theta: f64, delta: f64) -> f64 {
        let at = |t: f64| self.at(angle_versine(t.clamp(0.0, PI)));
        let here = at(theta);
        (at(theta - delta) - here)
            .abs()
            .max((here - at(theta + delta)).abs())
    }

    /// The upper end of the histogram: `v_lit`, or lower where the tail
    /// beyond holds less than `1e-9` of the mass (large tightness).
    pub fn histogram_end(&self) -> f64 {
        histogram_end(|lo, hi| self.mass_between(lo, hi), self.v_lit)
    }
}

/// `2 sin²(θ/2)`, θ in radians.
pub fn angle_versine(theta: f64) -> f64 {
    let s = (theta * 0.5).sin();
    2.0 * s * s
}

/// A cylinder light's profile in `x = ρ / falloff`.
#[derive(Clone, Copy, Debug)]
pub struct CylProfile {
    pub radius: f64,
    pub falloff: f64,
    pub tightness: f64,
    /// `radius / falloff` when there is a band (`0 < radius < falloff`).
    pub r0: Option<f64>,
}

impl CylProfile {
    pub fn new(radius: f64, falloff: f64, tightness: f64) -> Self {
        let r0 = (radius > 0.0 && radius < falloff).then(|| radius / falloff);
        CylProfile {
            radius,
            falloff,
            tightness,
            r0,
        }
    }

    pub fn at(&self, x: f64) -> f64 {
        if !(x < 1.0) {
            return 0.0;
        }
        let x = x.max(0.0);
        let tilt = pow_one_minus(x, self.tightness);
        match self.r0 {
            Some(r0) if x > r0 => tilt * smoothstep((1.0 - x) / (1.0 - r0)),
            _ => tilt,
        }
    }

    pub fn breaks(&self) -> Vec<f64> {
        match self.r0 {
            Some(r0) => vec![0.0, r0, 1.0],
            None => vec![0.0, 1.0],
        }
    }

    /// `∫ x A(x) dx` over [lo, hi].
    pub fn mass_between(&self, lo: f64, hi: f64) -> f64 {
        integrate_pieces(|x| x * self.at(x), &self.breaks(), lo, hi)
    }

    pub fn mass(&self) -> f64 {
        self.mass_between(0.0, 1.0)
    }

    /// The power `2π F² ∫ x A(x) dx`.
    pub fn power(&self) -> f64 {
        TAU * self.falloff * self.falloff * self.mass()
    }

    pub fn inner_fraction(&self) -> Option<f64> {
        self.r0.map(|r0| self.mass_between(0.0, r0) / self.mass())
    }

    /// The largest change of `A` when `x` moves by up to δ either way
    /// (the profile is monotone in `x`).
    pub fn spread(&self, x: f64, delta: f64) -> f64 {
        let at = |x: f64| self.at(x.max(0.0));
        let here = at(x);
        (at(x - delta) - here)
            .abs()
            .max((here - at(x + delta)).abs())
    }

    pub fn histogram_end(&self) -> f64 {
        histogram_end(|lo, hi| self.mass_between(lo, hi), 1.0)
    }
}

/// The smallest end beyond which at most `1e-9` of the mass lies, by
/// bisection (for a profile that ends smoothly or with a long tail, a
/// little below `lit`; the histogram's overflow cell takes the rest).
fn histogram_end(mass: impl Fn(f64, f64) -> f64, lit: f64) -> f64 {
    let total = mass(0.0, lit);
    let (mut lo, mut hi) = (0.0, lit);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if mass(mid, lit) > 1e-9 * total {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

// ---------------------------------------------------------------------------
// Quadrature.

/// Gauss–Legendre nodes and weights on [−1, 1], by Newton's method on the
/// three-term recurrence.
pub struct GaussLegendre {
    pub nodes: Vec<f64>,
    pub weights: Vec<f64>,
}

impl GaussLegendre {
    pub fn new(n: usize) -> Self {
        // (P_n(x), P_n'(x)) by the three-term recurrence.
        let legendre = |x: f64| {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let k = k as f64;
                let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            (p1, n as f64 * (x * p1 - p0) / (x * x - 1.0))
        };
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..100 {
                let (p, dp) = legendre(x);
                let dx = p / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre(x);
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = -x;
            nodes[n - 1 - i] = x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        GaussLegendre { nodes, weights }
    }

    pub fn integrate(&self, f: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
        let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(x, w)| w * f(m + h * x))
            .sum::<f64>()
            * h
    }
}

thread_local! {
    static GL: GaussLegendre = GaussLegendre::new(20);
}

/// Adaptive Gauss–Legendre (20 nodes against two halves of 20): a piece
/// is accepted when the two agree within `abs_tol` (halved at each split)
/// or within `rel` of the piece (the integrand's own rounding: a tolerance
/// below it would split every piece), at depth 40, or when a budget of
/// 100 000 splits is spent.
pub fn integrate_adaptive(f: &impl Fn(f64) -> f64, a: f64, b: f64, abs_tol: f64, rel: f64) -> f64 {
    GL.with(|gl| {
        let whole = gl.integrate(f, a, b);
        let mut budget = 100_000u32;
        adaptive_step(gl, f, (a, b), whole, (abs_tol, rel), 0, &mut budget)
    })
}

fn adaptive_step(
    gl: &GaussLegendre,
    f: &impl Fn(f64) -> f64,
    (a, b): (f64, f64),
    whole: f64,
    (abs_tol, rel): (f64, f64),
    depth: u32,
    budget: &mut u32,
) -> f64 {
    let m = 0.5 * (a + b);
    let left = gl.integrate(f, a, m);
    let right = gl.integrate(f, m, b);
    let halves = left + right;
    let diff = (halves - whole).abs();
    if diff <= abs_tol
        || diff <= rel * halves.abs()
        || depth >= 40
        || *budget == 0
        || m <= a
        || m >= b
    {
        return halves;
    }
    *budget -= 1;
    let tol = (0.5 * abs_tol, rel);
    adaptive_step(gl, f, (a, m), left, tol, depth + 1, budget)
        + adaptive_step(gl, f, (m, b), right, tol, depth + 1, budget)
}

/// `∫ f` over [lo, hi], split at `breaks`, each piece adaptive to `1e-15`
/// of a first estimate of the whole, or to `2e-13` of itself: `(1 − v)^t`
/// carries a relative rounding of about `t·|ln(1 − v)|·ε`, up to 1e-13 at
/// t = 1000.
pub fn integrate_pieces(f: impl Fn(f64) -> f64, breaks: &[f64], lo: f64, hi: f64) -> f64 {
    integrate_pieces_to(f, breaks, lo, hi, 1e-15, 2e-13)
}

/// [`integrate_pieces`] with the tolerances given: `abs_rel` of a first
/// estimate of the whole, `rel` of each piece (for an integrand with
/// more rounding, such as an `f32` density).
pub fn integrate_pieces_to(
    f: impl Fn(f64) -> f64,
    breaks: &[f64],
    lo: f64,
    hi: f64,
    abs_rel: f64,
    rel: f64,
) -> f64 {
    if hi <= lo {
        return 0.0;
    }
    let mut points = vec![lo];
    points.extend(breaks.iter().copied().filter(|&b| b > lo && b < hi));
    points.push(hi);
    let rough: f64 = GL.with(|gl| {
        points
            .windows(2)
            .map(|w| gl.integrate(&f, w[0], w[1]).abs())
            .sum()
    });
    // The floor keeps the tolerance (halved at each split) out of the
    // subnormal range.
    let tol = (abs_rel * rough).max(1e-280);
    points
        .windows(2)
        .map(|w| integrate_adaptive(&f, w[0], w[1], tol, rel))
        .sum()
}

// ---------------------------------------------------------------------------
// Chi-square.

/// ln Γ(x) for x > 0, Lanczos (g = 7, 9 terms): about 15 digits.
pub fn ln_gamma(x: f64) -> f64 {
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return (PI / (PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let t = x + 7.5;
    let mut a = C[0];
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * TAU.ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularized upper incomplete gamma function `Q(a, x)`: the series
/// for `P` below `x < a + 1`, Lentz's continued fraction for `Q` above.
pub fn gamma_q(a: f64, x: f64) -> f64 {
    assert!(a > 0.0 && x >= 0.0, "gamma_q({a}, {x})");
    if x == 0.0 {
        return 1.0;
    }
    let log_prefix = a * x.ln() - x - ln_gamma(a);
    if x < a + 1.0 {
        let (mut term, mut sum, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..100_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-17 {
                break;
            }
        }
        (1.0 - sum * log_prefix.exp()).max(0.0)
    } else {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..100_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (log_prefix.exp() * h).min(1.0)
    }
}

/// The chi-square distribution's survival function.
pub fn chi2_sf(statistic: f64, dof: usize) -> f64 {
    gamma_q(0.5 * dof as f64, 0.5 * statistic)
}

/// A pooled Pearson test.
#[derive(Clone, Copy, Debug)]
pub struct Chi2 {
    pub statistic: f64,
    pub dof: usize,
    pub p: f64,
    /// Cells with zero expected mass that received samples.
    pub impossible: u64,
    pub pooled_cells: usize,
}

/// Pearson's statistic with Mitsuba 3's pooling (`math::chi2`): cells
/// sorted by expected count, those below `threshold` merged in that order
/// until a merged cell reaches it; a remainder that never reaches it is
/// merged into the next cell. Cells with zero expectation and zero count
/// are skipped; zero expectation with samples is reported as impossible.
pub fn pearson(observed: &[u64], expected: &[f64], threshold: f64) -> Chi2 {
    assert_eq!(observed.len(), expected.len());
    let mut order: Vec<usize> = (0..expected.len()).collect();
    order.sort_by(|&a, &b| expected[a].total_cmp(&expected[b]));
    let (mut stat, mut dof, mut impossible, mut pooled_cells) = (0.0, 0usize, 0u64, 0usize);
    let (mut pool_obs, mut pool_exp) = (0.0, 0.0);
    for i in order {
        let (o, e) = (observed[i] as f64, expected[i]);
        if e <= 0.0 {
            impossible += observed[i];
            continue;
        }
        if e < threshold || pool_exp > 0.0 {
            pool_obs += o;
            pool_exp += e;
            pooled_cells += 1;
            if pool_exp >= threshold {
                stat += (pool_obs - pool_exp).powi(2) / pool_exp;
                dof += 1;
                pool_obs = 0.0;
                pool_exp = 0.0;
            }
        } else {
            stat += (o - e).powi(2) / e;
            dof += 1;
        }
    }
    if pool_exp > 0.0 {
        // Everything was below the threshold: one last (small) cell.
        stat += (pool_obs - pool_exp).powi(2) / pool_exp;
        dof += 1;
    }
    let dof = dof.saturating_sub(1);
    Chi2 {
        statistic: stat,
        dof,
        p: if dof == 0 { 1.0 } else { chi2_sf(stat, dof) },
        impossible,
        pooled_cells,
    }
}
