//! Run time against error: every kernel and tier of the crate, and the
//! naive baselines, timed on the same random lights and points their error
//! is measured on. Prints a markdown table, the speed targets of issue 3 as
//! ratios measured in this run (informational: nothing here asserts on
//! timing), and writes a plot of time against error.
//!
//! Run: `cargo bench --bench tradeoff`; `-- --compat` runs only the rows
//! of the renderers' profiles of `spotlight::compat` against the POV-Ray
//! spot (and writes nothing), which the full run also includes. The plot and a copy of the tables
//! go to `$SPOTLIGHT_TRADEOFF_DIR`, else the first non-flag argument, else
//! `target/tradeoff/` under the crate (the path is printed).
//!
//! Error is against the independent `f64` reference of
//! `tests/common/mod.rs` for the same `f32` inputs, and the tolerance is
//! the issue's: Precise `2^-20 + spread(θ·2^-20 + 2^-22)`, Fast
//! `2^-12 + spread(θ·2^-16 + 2^-18)`. The baselines are held to the
//! Precise tolerance.

#[path = "../tests/common/mod.rs"]
mod reference;

mod common;

use std::fmt::Write as _;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use common::{
    plain_loop, plane_points, points_at_angle, NaiveF32, NaiveF64, Rng, Soa, PLANE_FALLOFF,
    PLANE_LIGHT, PLANE_POINT_AT, PLANE_RADIUS,
};
use reference::{RefSpot, Tier, F32_FAST, F32_PRECISE};
use spotlight::glam::Vec3;
use spotlight::{Accuracy, Attenuation, Kernel, SpotLight};

/// Random lights per tightness, and points per light: 64 Ki samples for
/// each row's error and time.
const LIGHTS: usize = 16;
const POINTS_PER_LIGHT: usize = 4096;
/// No power, a real power, an integer power: the targets.
const TIGHTNESS: [f32; 3] = [0.0, 7.3, 10.0];
const TIERS: [Accuracy; 2] = [Accuracy::Precise, Accuracy::Fast];
/// Timing: this many samples, each at least [`MIN_SAMPLE`] long. The
/// machine is shared, so the fastest sample (short samples are often
/// undisturbed) is the figure used; the median is shown beside it.
const SAMPLES: usize = 41;
const MIN_SAMPLE: Duration = Duration::from_millis(1);
/// The target sizes.
const TARGET_POINTS: usize = 4096;
const STREAM_POINTS: usize = 4 << 20;
const SEED: u64 = 0x7EAD_E0FF;

/// One random light of the domain, with its points and the exact
/// attenuation and both tiers' tolerances at each point.
struct Case {
    location: [f32; 3],
    point_at: [f32; 3],
    radius: f32,
    falloff: f32,
    tightness: f32,
    soa: Soa,
    aos: Vec<Vec3>,
    exact: Vec<f64>,
    tolerance_precise: Vec<f64>,
    tolerance_fast: Vec<f64>,
}

fn add(a: [f64; 3], s: f64, b: [f64; 3]) -> [f64; 3] {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalised(a: [f64; 3]) -> [f64; 3] {
    let len = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    a.map(|c| c / len)
}

/// The domain: radius 0.001° to 80°, falloff up to 89° (wider,
/// equal and narrower than the radius), cones pointing anywhere, locations
/// within ±100, points 0.1 to 1000 away. Angles are drawn mostly where the
/// light does something (inside and just outside its cone, at its edges,
/// near the axis), and some over the whole sphere.
fn random_case(rng: &mut Rng, tightness: f32) -> Case {
    let location = [0; 3].map(|_| rng.uniform(-100.0, 100.0) as f32);
    let axis = rng.spherical_direction();
    let reach = rng.log_uniform(1.0, 100.0);
    let point_at = add(location.map(f64::from), reach, axis).map(|c| c as f32);
    let radius = rng.log_uniform(0.001, 80.0);
    let falloff = match rng.next_u64() % 8 {
        0 => radius,                                             // hard edge
        1 => radius * rng.uniform(0.3, 1.0),                     // falloff ignored
        2 | 3 => (radius * rng.log_uniform(1.0, 4.0)).min(89.0), // narrow band
        _ => rng.uniform(radius, 89.0),                          // wide band
    };
    let (radius, falloff) = (radius as f32, falloff as f32);
    let r = RefSpot::new(
        location.map(f64::from),
        point_at.map(f64::from),
        f64::from(radius),
        f64::from(falloff),
        f64::from(tightness),
    );
    let a = r.axis;
    let helper = if a[0].abs() < 0.9 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let e1 = normalised(cross(a, helper));
    let e2 = cross(a, e1);
    let cone = f64::from(radius.max(falloff)).min(90.0);
    let mut soa = Soa::default();
    let (mut exact, mut tolerance_precise, mut tolerance_fast) = (vec![], vec![], vec![]);
    while soa.len() < POINTS_PER_LIGHT {
        let theta_deg = match rng.next_u64() % 20 {
            0..=11 => rng.uniform(0.0, (1.2 * cone).min(90.0)),
            12 | 13 => {
                let edge = if rng.unit() < 0.5 { radius } else { falloff };
                f64::from(edge) * (1.0 + rng.uniform(-1e-3, 1e-3))
            }
            14..=16 => rng.uniform(0.0, 100.0),
            _ => rng.log_uniform(1e-6, cone.max(1e-5)),
        };
        let (s, c) = theta_deg.to_radians().sin_cos();
        let phi = rng.uniform(0.0, std::f64::consts::TAU);
        let dir = add(add([0.0; 3], c, a), s * phi.cos(), e1);
        let dir = add(dir, s * phi.sin(), e2);
        let dist = rng.log_uniform(0.1, 1000.0);
        let p = add(location.map(f64::from), dist, dir).map(|x| x as f32);
        let pd = p.map(f64::from);
        if pd == location.map(f64::from) {
            continue;
        }
        let theta = r.angle(pd);
        soa.push(p);
        exact.push(r.at_point(pd));
        tolerance_precise.push(F32_PRECISE.tolerance(&r, theta));
        tolerance_fast.push(F32_FAST.tolerance(&r, theta));
    }
    Case {
        location,
        point_at,
        radius,
        falloff,
        tightness,
        aos: soa.points(),
        soa,
        exact,
        tolerance_precise,
        tolerance_fast,
    }
}

/// What evaluates the points of a [`Case`].
#[derive(Clone, Copy, Debug, PartialEq)]
enum Method {
    Batch(Kernel, Accuracy),
    Scalar(Accuracy),
    NaiveF64,
    NaiveF32,
}

impl Method {
    fn kernel_name(self) -> String {
        match self {
            Method::Batch(k, _) => format!("{k:?}"),
            Method::Scalar(_) => format!("scalar `intensity` ({:?})", Kernel::best()),
            Method::NaiveF64 => "naive f64 (scalar)".into(),
            Method::NaiveF32 => "naive f32 glam (scalar)".into(),
        }
    }
    fn tier_name(self) -> &'static str {
        match self {
            Method::Batch(_, a) | Method::Scalar(a) => tier_name(a),
            Method::NaiveF64 | Method::NaiveF32 => "(Precise tol.)",
        }
    }
    fn short(self) -> String {
        let tier = |a: Accuracy| if a == Accuracy::Fast { "F" } else { "P" };
        match self {
            Method::Batch(k, a) => format!("{k:?} {}", tier(a)),
            Method::Scalar(a) => format!("scalar {}", tier(a)),
            Method::NaiveF64 => "naive f64".into(),
            Method::NaiveF32 => "naive f32".into(),
        }
    }
    fn tier(self) -> Tier {
        match self {
            Method::Batch(_, Accuracy::Fast) | Method::Scalar(Accuracy::Fast) => F32_FAST,
            _ => F32_PRECISE,
        }
    }
}

fn tier_name(a: Accuracy) -> &'static str {
    match a {
        Accuracy::Precise => "Precise",
        Accuracy::Fast => "Fast",
    }
}

/// A method, set up for every case: everything that depends only on the
/// light is built here, outside the timed loop.
enum Evaluator<'a> {
    Batch(&'a [Case], Vec<SpotLight>),
    Scalar(&'a [Case], Vec<SpotLight>),
    NaiveF64(&'a [Case], Vec<NaiveF64>),
    NaiveF32(&'a [Case], Vec<NaiveF32>),
}

fn build(c: &Case, kernel: Kernel, accuracy: Accuracy) -> SpotLight {
    SpotLight::builder(Vec3::from_array(c.location), Vec3::from_array(c.point_at))
        .radius(c.radius)
        .falloff(c.falloff)
        .tightness(c.tightness)
        .accuracy(accuracy)
        .kernel(kernel)
        .build()
        .expect("a valid light on a supported kernel")
}

impl<'a> Evaluator<'a> {
    fn new(method: Method, cases: &'a [Case]) -> Self {
        let naive64 =
            |c: &Case| NaiveF64::new(c.location, c.point_at, c.radius, c.falloff, c.tightness);
        let naive32 =
            |c: &Case| NaiveF32::new(c.location, c.point_at, c.radius, c.falloff, c.tightness);
        match method {
            Method::Batch(k, a) => {
                Evaluator::Batch(cases, cases.iter().map(|c| build(c, k, a)).collect())
            }
            Method::Scalar(a) => Evaluator::Scalar(
                cases,
                cases.iter().map(|c| build(c, Kernel::best(), a)).collect(),
            ),
            Method::NaiveF64 => Evaluator::NaiveF64(cases, cases.iter().map(naive64).collect()),
            Method::NaiveF32 => Evaluator::NaiveF32(cases, cases.iter().map(naive32).collect()),
        }
    }

    fn run(&self, outs: &mut [Vec<f32>]) {
        match self {
            Evaluator::Batch(cases, lights) => {
                for ((c, l), out) in cases.iter().zip(lights).zip(outs.iter_mut()) {
                    let p = black_box(&c.soa);
                    l.intensity_batch(&p.xs, &p.ys, &p.zs, out)
                        .expect("equal lengths");
                }
            }
            Evaluator::Scalar(cases, lights) => {
                for ((c, l), out) in cases.iter().zip(lights).zip(outs.iter_mut()) {
                    for (o, &x) in out.iter_mut().zip(black_box(&c.aos)) {
                        *o = l.intensity(x);
                    }
                }
            }
            Evaluator::NaiveF64(cases, lights) => {
                for ((c, l), out) in cases.iter().zip(lights).zip(outs.iter_mut()) {
                    let p = black_box(&c.soa);
                    l.batch(&p.xs, &p.ys, &p.zs, out);
                }
            }
            Evaluator::NaiveF32(cases, lights) => {
                for ((c, l), out) in cases.iter().zip(lights).zip(outs.iter_mut()) {
                    let p = black_box(&c.soa);
                    l.batch(&p.xs, &p.ys, &p.zs, out);
                }
            }
        }
        black_box(outs);
    }
}

/// Nanoseconds per point: the median and the fastest sample.
#[derive(Clone, Copy, Debug)]
struct Timing {
    median: f64,
    min: f64,
}

/// How many calls make a sample of at least [`MIN_SAMPLE`].
fn calibrate(f: &mut dyn FnMut()) -> u32 {
    f(); // warm the caches and the branch predictors
    let start = Instant::now();
    f();
    let once = start.elapsed().max(Duration::from_nanos(100));
    (MIN_SAMPLE.as_secs_f64() / once.as_secs_f64())
        .ceil()
        .clamp(1.0, 1e6) as u32
}

fn sample(f: &mut dyn FnMut(), reps: u32, points: usize) -> f64 {
    let start = Instant::now();
    for _ in 0..reps {
        f();
    }
    start.elapsed().as_secs_f64() * 1e9 / (f64::from(reps) * points as f64)
}

fn summarise(mut ns: Vec<f64>) -> Timing {
    ns.sort_by(f64::total_cmp);
    Timing {
        median: ns[ns.len() / 2],
        min: ns[0],
    }
}

fn time(f: &mut dyn FnMut(), points: usize) -> Timing {
    let reps = calibrate(f);
    summarise((0..SAMPLES).map(|_| sample(f, reps, points)).collect())
}

/// Two functions timed in alternation, so that a change of machine load
/// falls on both.
fn time_pair(
    a: &mut dyn FnMut(),
    points_a: usize,
    b: &mut dyn FnMut(),
    points_b: usize,
) -> (Timing, Timing) {
    let (reps_a, reps_b) = (calibrate(a), calibrate(b));
    let (mut ta, mut tb) = (vec![], vec![]);
    for _ in 0..SAMPLES {
        ta.push(sample(a, reps_a, points_a));
        tb.push(sample(b, reps_b, points_b));
    }
    (summarise(ta), summarise(tb))
}

/// One row of the table.
struct Row {
    method: Method,
    tightness: f32,
    timing: Timing,
    worst_abs: f64,
    /// The worst of `error − spread` with the Precise tier's angle slack
    /// (the same for every row, so rows compare): what angle slack does
    /// not explain. A Precise row passes where it is at most 2^-20.
    worst_excess: f64,
    worst_ratio: f64,
    over_tolerance: usize,
    worst_at: String,
}

fn measure(method: Method, cases: &[Case]) -> Row {
    let eval = Evaluator::new(method, cases);
    let mut outs: Vec<Vec<f32>> = cases.iter().map(|c| vec![0.0; c.soa.len()]).collect();
    let points: usize = cases.iter().map(|c| c.soa.len()).sum();
    let timing = time(&mut || eval.run(&mut outs), points);
    eval.run(&mut outs);
    let tier = method.tier();
    let (mut worst_abs, mut worst_excess, mut worst_ratio) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut over_tolerance = 0;
    let mut worst_at = String::new();
    for (c, out) in cases.iter().zip(&outs) {
        let tolerances = if tier.abs == F32_FAST.abs {
            &c.tolerance_fast
        } else {
            &c.tolerance_precise
        };
        for i in 0..out.len() {
            let err = (f64::from(out[i]) - c.exact[i]).abs();
            let err = if err.is_nan() { f64::INFINITY } else { err };
            let ratio = err / tolerances[i];
            worst_abs = worst_abs.max(err);
            let spread = c.tolerance_precise[i] - F32_PRECISE.abs;
            worst_excess = worst_excess.max(err - spread);
            if ratio > 1.0 {
                over_tolerance += 1;
            }
            if ratio > worst_ratio {
                worst_ratio = ratio;
                worst_at = format!(
                    "light at {:?} towards {:?}, radius {}, falloff {}, tightness {}; point {:?}: got {:e}, exact {:e}, tolerance {:e}",
                    c.location, c.point_at, c.radius, c.falloff, c.tightness,
                    c.soa.point(i), out[i], c.exact[i], tolerances[i]
                );
            }
        }
    }
    Row {
        method,
        tightness: cases[0].tightness,
        timing,
        worst_abs,
        worst_excess,
        worst_ratio,
        over_tolerance,
        worst_at,
    }
}

fn methods() -> Vec<Method> {
    let mut m: Vec<Method> = Kernel::supported()
        .flat_map(|k| TIERS.map(|a| Method::Batch(k, a)))
        .collect();
    m.extend(TIERS.map(Method::Scalar));
    m.push(Method::NaiveF64);
    m.push(Method::NaiveF32);
    m
}

fn table(rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| kernel | tier | tightness | ns per point | median | points/s | vs naive f64 | worst abs error | worst error − Precise spread | worst error/tolerance |"
    );
    let _ = writeln!(s, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for r in rows {
        let naive = rows
            .iter()
            .find(|n| n.method == Method::NaiveF64 && n.tightness == r.tightness)
            .map_or(f64::NAN, |n| n.timing.min);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.2} | {:.2} | {:.3e} | {:.1}× | {:.2e} | {:.2e} | {:.6} |",
            r.method.kernel_name(),
            r.method.tier_name(),
            r.tightness,
            r.timing.min,
            r.timing.median,
            1e9 / r.timing.min,
            naive / r.timing.min,
            r.worst_abs,
            r.worst_excess.max(0.0),
            r.worst_ratio,
        );
    }
    s
}

/// One speed target: a ratio and the bound it must meet.
struct Target {
    name: String,
    /// By the fastest samples.
    ratio: f64,
    ratio_of_medians: f64,
    bound: f64,
    /// `true`: the ratio must be at least `bound`; `false`: at most.
    at_least: bool,
}

impl Target {
    fn line(&self) -> String {
        let pass = if self.at_least {
            self.ratio >= self.bound
        } else {
            self.ratio <= self.bound
        };
        format!(
            "{} {}: {:.2}× (medians: {:.2}×), target {} {}×",
            if pass { "PASS" } else { "FAIL" },
            self.name,
            self.ratio,
            self.ratio_of_medians,
            if self.at_least { "≥" } else { "≤" },
            self.bound
        )
    }
}

fn plane_light(kernel: Kernel, accuracy: Accuracy, t: f32, radius: f32, falloff: f32) -> SpotLight {
    SpotLight::builder(
        Vec3::from_array(PLANE_LIGHT),
        Vec3::from_array(PLANE_POINT_AT),
    )
    .radius(radius)
    .falloff(falloff)
    .tightness(t)
    .accuracy(accuracy)
    .kernel(kernel)
    .build()
    .expect("a valid light on a supported kernel")
}

fn batch_fn<'a>(l: &'a SpotLight, p: &'a Soa, out: &'a mut [f32]) -> impl FnMut() + 'a {
    move || {
        let p = black_box(p);
        l.intensity_batch(&p.xs, &p.ys, &p.zs, out)
            .expect("equal lengths");
        black_box(&mut *out);
    }
}

/// `a`'s time over `b`'s: `(by fastest samples, by medians)`.
fn slower(a: Timing, b: Timing) -> (f64, f64) {
    (a.min / b.min, a.median / b.median)
}

/// The targets, on the plane scene (smooth band 30°–45°, about
/// half the points lit), each against its baseline timed in alternation.
fn targets() -> Vec<Target> {
    let best = Kernel::best();
    let n = TARGET_POINTS;
    let p = plane_points(n, SEED);
    let aos = p.points();
    let mut targets = vec![];
    let mut out_a = vec![0.0_f32; n];
    let mut out_b = vec![0.0_f32; n];

    for (accuracy, t, bound) in [
        (Accuracy::Precise, 7.3, 12.0),
        (Accuracy::Fast, 7.3, 20.0),
        (Accuracy::Precise, 0.0, 15.0),
        (Accuracy::Fast, 0.0, 15.0),
        (Accuracy::Precise, 10.0, 15.0),
        (Accuracy::Fast, 10.0, 15.0),
    ] {
        let naive = NaiveF64::new(PLANE_LIGHT, PLANE_POINT_AT, PLANE_RADIUS, PLANE_FALLOFF, t);
        let light = plane_light(best, accuracy, t, PLANE_RADIUS, PLANE_FALLOFF);
        let mut a = || {
            let q = black_box(&p);
            naive.batch(&q.xs, &q.ys, &q.zs, &mut out_a);
            black_box(&mut out_a);
        };
        let mut b = batch_fn(&light, &p, &mut out_b);
        let (tn, tk) = time_pair(&mut a, n, &mut b, n);
        let (ratio, ratio_of_medians) = slower(tn, tk);
        targets.push(Target {
            name: format!(
                "{best:?} {} t={t} vs naive f64, {n} points ({:.2} vs {:.2} ns/point)",
                tier_name(accuracy),
                tk.min,
                tn.min
            ),
            ratio,
            ratio_of_medians,
            bound,
            at_least: true,
        });
    }

    for (accuracy, t) in [
        (Accuracy::Precise, 7.3),
        (Accuracy::Precise, 0.0),
        (Accuracy::Precise, 10.0),
        (Accuracy::Fast, 7.3),
    ] {
        let naive = NaiveF64::new(PLANE_LIGHT, PLANE_POINT_AT, PLANE_RADIUS, PLANE_FALLOFF, t);
        let light = plane_light(best, accuracy, t, PLANE_RADIUS, PLANE_FALLOFF);
        let mut a = || {
            for (o, x) in out_a.iter_mut().zip(black_box(&aos)) {
                *o = naive.at(x.to_array().map(f64::from)) as f32;
            }
            black_box(&mut out_a);
        };
        let mut b = || {
            for (o, &x) in out_b.iter_mut().zip(black_box(&aos)) {
                *o = light.intensity(x);
            }
            black_box(&mut out_b);
        };
        let (tn, tk) = time_pair(&mut a, n, &mut b, n);
        let (ratio, ratio_of_medians) = slower(tn, tk);
        targets.push(Target {
            name: format!(
                "scalar `intensity` {} t={t} vs naive f64 ({:.2} vs {:.2} ns/point)",
                tier_name(accuracy),
                tk.min,
                tn.min
            ),
            ratio,
            ratio_of_medians,
            bound: 2.0,
            at_least: true,
        });
    }

    {
        let sp = plane_points(STREAM_POINTS, SEED);
        let mut out_a = vec![0.0_f32; STREAM_POINTS];
        let mut out_b = vec![0.0_f32; STREAM_POINTS];
        for (accuracy, t) in [
            (Accuracy::Precise, 7.3),
            (Accuracy::Precise, 0.0),
            (Accuracy::Precise, 10.0),
            (Accuracy::Fast, 7.3),
        ] {
            let light = plane_light(best, accuracy, t, PLANE_RADIUS, PLANE_FALLOFF);
            let mut a = || {
                let q = black_box(&sp);
                plain_loop(&q.xs, &q.ys, &q.zs, &mut out_a);
                black_box(&mut out_a);
            };
            let mut b = batch_fn(&light, &sp, &mut out_b);
            let (tp, tk) = time_pair(&mut a, STREAM_POINTS, &mut b, STREAM_POINTS);
            let (ratio, ratio_of_medians) = slower(tk, tp);
            targets.push(Target {
                name: format!(
                    "{best:?} {} t={t}, {STREAM_POINTS} points streamed, over the plain loop ({:.3} vs {:.3} ns/point)",
                    tier_name(accuracy),
                    tk.min,
                    tp.min
                ),
                ratio,
                ratio_of_medians,
                bound: 1.5,
                at_least: false,
            });
        }
    }

    let grazing = points_at_angle(n, 89.99, SEED);
    for (accuracy, t) in [
        (Accuracy::Precise, 100.0),
        (Accuracy::Fast, 100.0),
        (Accuracy::Precise, 50.0),
    ] {
        // Radius 95°: no band; only the power and the 90° cut.
        let light = plane_light(best, accuracy, t, 95.0, 95.0);
        let mut a = batch_fn(&light, &p, &mut out_a);
        let mut b = batch_fn(&light, &grazing, &mut out_b);
        let (tu, tg) = time_pair(&mut a, n, &mut b, n);
        let (ratio, ratio_of_medians) = slower(tg, tu);
        targets.push(Target {
            name: format!(
                "{best:?} {} t={t}, radius 95, all points at 89.99°, over the plane scene ({:.2} vs {:.2} ns/point)",
                tier_name(accuracy),
                tg.min,
                tu.min
            ),
            ratio,
            ratio_of_medians,
            bound: 1.2,
            at_least: false,
        });
    }
    targets
}

/// A profile's batch call, as the compat rows time it.
type Profile = Box<dyn Attenuation<Real = f32, Point = Vec3>>;

/// The 11 profiles of `spotlight::compat` on the plane scene, each with the
/// POV-Ray spot's cone (outer [`PLANE_FALLOFF`], inner [`PLANE_RADIUS`]) in
/// its renderer's units, ranges far beyond the scene, at `accuracy`.
fn compat_profiles(accuracy: Accuracy) -> Vec<(&'static str, Profile)> {
    use spotlight::compat::*;
    let (l, p) = (
        Vec3::from_array(PLANE_LIGHT),
        Vec3::from_array(PLANE_POINT_AT),
    );
    let (inner, outer) = (PLANE_RADIUS, PLANE_FALLOFF);
    let (inner_rad, outer_rad) = (inner.to_radians(), outer.to_radians());
    macro_rules! profiles {
        ($($T:ident($($arg:expr),*);)*) => {
            vec![$((
                stringify!($T),
                Box::new($T::new(l, p, $($arg),*).expect("a valid profile").with_accuracy(accuracy))
                    as Profile,
            )),*]
        };
    }
    profiles! {
        MitsubaSpot(outer, inner);
        CyclesSpot(2.0 * outer_rad, 1.0 - inner / outer);
        LuxCoreSpot(outer, outer - inner);
        PbrtSpot(outer, outer - inner);
        Pbrt3Spot(outer, outer - inner);
        GltfSpot(inner_rad, outer_rad, None);
        ThreeSpot(outer_rad, 1.0 - inner / outer, 2.0, 0.0);
        FilamentSpot(inner_rad, outer_rad, 1000.0);
        BevySpot(inner_rad, outer_rad, 1000.0);
        UnrealSpot(inner, outer, 1000.0);
        GodotSpot(outer, 1.0, 1000.0, 2.0);
    }
}

/// Each compat profile's batch ns/point at both tiers against the POV-Ray
/// spot with the same cone (tightness 0, no fade), on the same
/// [`TARGET_POINTS`] plane points, timed in alternation: a markdown table
/// with the ratio profile / POV-Ray (target: at most 1.5×).
fn compat_rows() -> String {
    const BOUND: f64 = 1.5;
    let n = TARGET_POINTS;
    let p = plane_points(n, SEED);
    let (mut out_a, mut out_b) = (vec![0.0_f32; n], vec![0.0_f32; n]);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| profile | tier | ns per point | median | POV-Ray ns per point | median | profile/POV-Ray | medians | target ≤ {BOUND}× |"
    );
    let _ = writeln!(s, "|---|---|---:|---:|---:|---:|---:|---:|---|");
    for accuracy in TIERS {
        let pov = plane_light(Kernel::best(), accuracy, 0.0, PLANE_RADIUS, PLANE_FALLOFF);
        for (name, light) in compat_profiles(accuracy) {
            let mut a = || {
                let q = black_box(&p);
                light
                    .intensity_batch(&q.xs, &q.ys, &q.zs, &mut out_a)
                    .expect("equal lengths");
                black_box(&mut out_a);
            };
            let mut b = batch_fn(&pov, &p, &mut out_b);
            let (tc, tp) = time_pair(&mut a, n, &mut b, n);
            let (ratio, ratio_of_medians) = slower(tc, tp);
            let _ = writeln!(
                s,
                "| {name} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {ratio:.2}× | {ratio_of_medians:.2}× | {} |",
                tier_name(accuracy),
                tc.min,
                tc.median,
                tp.min,
                tp.median,
                if ratio <= BOUND { "PASS" } else { "FAIL" },
            );
        }
    }
    s
}

fn output_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("SPOTLIGHT_TRADEOFF_DIR") {
        return dir.into();
    }
    if let Some(arg) = std::env::args().skip(1).find(|a| !a.starts_with('-')) {
        return arg.into();
    }
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/tradeoff")
}

/// Smallest error the plot shows (a row with no error at all sits here).
const PLOT_ERROR_FLOOR: f64 = 1e-10;

fn plot(rows: &[Row], path: &std::path::Path) -> Result<(), Box<dyn std::error::Error>> {
    use plotters::prelude::*;
    let root = SVGBackend::new(path, (1500, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(36);
    title.titled(
        "spotlight: time per point against worst error beyond the angle spread (random lights, 64 Ki points per row)",
        ("sans-serif", 20),
    )?;
    let ns = rows.iter().map(|r| r.timing.min);
    let (lo, hi) = ns.fold((f64::MAX, 0.0_f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
    let (x_lo, x_hi) = (lo / 1.5, hi * 2.5);
    let err = |r: &Row| r.worst_excess.clamp(PLOT_ERROR_FLOOR, 10.0);
    let y_hi = rows.iter().map(err).fold(1e-3, f64::max) * 5.0;
    let colour = |m: Method| match m {
        Method::NaiveF64 => RGBColor(200, 0, 0),
        Method::NaiveF32 => RGBColor(230, 120, 0),
        Method::Scalar(_) => RGBColor(120, 60, 160),
        Method::Batch(Kernel::Portable, _) => RGBColor(90, 90, 90),
        Method::Batch(Kernel::Sse2, _) => RGBColor(0, 140, 140),
        Method::Batch(Kernel::Avx2, _) => RGBColor(0, 90, 200),
        _ => RGBColor(0, 150, 0),
    };
    for (panel, t) in body
        .split_evenly((1, TIGHTNESS.len()))
        .iter()
        .zip(TIGHTNESS)
    {
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("tightness {t}"), ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(
                (x_lo..x_hi).log_scale(),
                (PLOT_ERROR_FLOOR..y_hi).log_scale(),
            )?;
        chart
            .configure_mesh()
            .x_desc("ns per point (fastest sample)")
            .y_desc("worst error − Precise spread")
            .y_label_formatter(&|y| format!("{y:.0e}"))
            .x_label_formatter(&|x| format!("{x:.2}"))
            .draw()?;
        for (level, name) in [
            (F32_PRECISE.abs, "2^-20: Precise absolute term"),
            (F32_FAST.abs, "2^-12: Fast absolute term"),
        ] {
            chart.draw_series(LineSeries::new(
                [(x_lo, level), (x_hi, level)],
                BLACK.mix(0.3),
            ))?;
            chart.draw_series([Text::new(
                name.to_string(),
                (x_lo * 1.05, level * 1.4),
                ("sans-serif", 11),
            )])?;
        }
        chart.draw_series(rows.iter().filter(|r| r.tightness == t).map(|r| {
            let c = colour(r.method);
            let fast = matches!(
                r.method,
                Method::Batch(_, Accuracy::Fast) | Method::Scalar(Accuracy::Fast)
            );
            let style = if fast { c.stroke_width(2) } else { c.filled() };
            EmptyElement::at((r.timing.min, err(r)))
                + Circle::new((0, 0), 4, style)
                + Text::new(
                    r.method.short(),
                    (6, -10),
                    ("sans-serif", 10).into_font().color(&c),
                )
        }))?;
    }
    root.present()?;
    Ok(())
}

fn compat_heading() -> String {
    format!(
        "## Compat profiles against the POV-Ray spot (plane scene, {TARGET_POINTS} points, cone {PLANE_RADIUS}°–{PLANE_FALLOFF}°, \
         {:?} kernel; each pair timed in alternation, by fastest samples; informational)\n",
        Kernel::best()
    )
}

fn main() {
    let started = Instant::now();
    if std::env::args().any(|a| a == "--compat") {
        println!("{}\n{}", compat_heading(), compat_rows());
        println!("total time: {:.1} s", started.elapsed().as_secs_f64());
        return;
    }
    println!(
        "# spotlight run time against error\n\nbest kernel on this CPU: {:?}; supported: {:?}\n",
        Kernel::best(),
        Kernel::supported().collect::<Vec<_>>()
    );
    println!(
        "Table: {LIGHTS} random lights × {POINTS_PER_LIGHT} points per tightness (issue 3's domain), \
         timing = fastest of {SAMPLES} samples over all of them (median beside it); error against the f64 reference; \
         tolerance of the row's tier (baselines: Precise). The raw worst abs error is dominated by points \
         within the angle slack of a hard edge, where the tolerance is about 1; `error − spread` (with the Precise \
         tier's angle slack θ·2^-20 + 2^-22 for every row, so that rows compare) is the part that slack does \
         not explain: a Precise point passes when it is at most 2^-20 = 9.5e-7; Fast rows have more slack \
         (θ·2^-16 + 2^-18) and an absolute term of 2^-12 = 2.4e-4. A worst error/tolerance of \
         0.999999 is a point within the angle slack of a hard edge (error 1, tolerance 1 + 2^-20).\n"
    );
    let mut rng = Rng::new(SEED);
    let mut rows = vec![];
    for t in TIGHTNESS {
        let cases: Vec<Case> = (0..LIGHTS).map(|_| random_case(&mut rng, t)).collect();
        for m in methods() {
            rows.push(measure(m, &cases));
        }
    }
    let table = table(&rows);
    println!("{table}");

    let mut notes = String::new();
    for r in rows.iter().filter(|r| r.worst_ratio > 1.0) {
        let _ = writeln!(
            notes,
            "- over tolerance: {} {} t={}: {} of {} points; worst at {}",
            r.method.kernel_name(),
            r.method.tier_name(),
            r.tightness,
            r.over_tolerance,
            LIGHTS * POINTS_PER_LIGHT,
            r.worst_at
        );
    }
    if !notes.is_empty() {
        println!("{notes}");
    }

    println!(
        "## Targets (plane scene: light 10 above a plane, radius {PLANE_RADIUS}, falloff {PLANE_FALLOFF}, \
         {:.0}% of points lit; each ratio against its baseline timed in alternation, by fastest samples; informational)\n",
        100.0 * common::lit_fraction(&plane_points(TARGET_POINTS, SEED))
    );
    let mut target_lines = String::new();
    for t in targets() {
        let _ = writeln!(target_lines, "{}", t.line());
    }
    println!("{target_lines}");

    let compat = compat_rows();
    println!("{}\n{compat}", compat_heading());

    let dir = output_dir();
    match std::fs::create_dir_all(&dir) {
        Ok(()) => {
            let svg = dir.join("time_vs_error.svg");
            match plot(&rows, &svg) {
                Ok(()) => println!("plot: {}", svg.display()),
                Err(e) => println!("plot not written ({}): {e}", svg.display()),
            }
            let md = dir.join("tradeoff.md");
            let text = format!("{table}\n{notes}\n{target_lines}\n{compat}");
            match std::fs::write(&md, text) {
                Ok(()) => println!("tables: {}", md.display()),
                Err(e) => println!("tables not written ({}): {e}", md.display()),
            }
        }
        Err(e) => println!("output folder {} not created: {e}", dir.display()),
    }
    println!("total time: {:.1} s", started.elapsed().as_secs_f64());
}
