//! The many-light sampler's guarantees (`sample_light_at`,
//! `light_pmf_at`, `sample_lights_at`, `par_sample_lights_at`), in both
//! widths, on the plaza (`examples/common/plaza.rs`) and on a scene of
//! extremes (cones of 0.001°, colours six decades apart, lights sharing a
//! location, a light that points away). The references are the lights' own
//! `intensity` and `light_direction` (what a light gives a point) and
//! counting: nothing here reads the sampler's tree.
//!
//! - every light of non-zero colour has a positive probability wherever
//!   the result is `Some`, and it is `Some` wherever a light's attenuation
//!   exceeds the cutoff;
//! - the probabilities sum to 1 within `2^-20` (`f32`) or `2^-40` (`f64`);
//! - the probability `sample_light_at` returns is `light_pmf_at`'s;
//! - stratified `u` give each light a single run of the strata, of length
//!   `M·p` within 2 (monotone in `u`, so stratified samples stay so);
//! - random `u` give frequencies that pass a chi-square test
//!   (family-wise α = 10^-3, Bonferroni over the points);
//! - the batch calls agree with the scalar one, and reject mismatched
//!   lengths without touching `out`;
//! - an empty set, a non-finite point, normal or `u`: `None`.

#[path = "../examples/common/plaza.rs"]
mod plaza;
#[path = "common/rng.rs"]
mod rng;

/// The points each check runs at per scene.
const POINTS: usize = 24;

/// Strata for the stratified check.
const STRATA: usize = 1 << 14;

/// Random samples per point for the chi-square check.
const DRAWS: usize = 1 << 14;

/// Points tested by chi-square (the Bonferroni divisor).
const CHI2_POINTS: usize = 8;

/// `Φ⁻¹(1 − 10^-3 / 8)`: the normal quantile of the per-point level
/// (`statistics.NormalDist().inv_cdf(1 - 1e-3/8)` in Python).
const Z_PER_POINT: f64 = 3.662_259_930_887_615;

/// The chi-square critical value for `k` degrees of freedom at the
/// per-point level, by the Wilson–Hilferty approximation (relative error
/// below 1% from `k = 3` on, far smaller than the margin a broken sampler
/// gives).
fn chi2_critical(k: usize) -> f64 {
    let k = k as f64;
    let a = 2.0 / (9.0 * k);
    k * (1.0 - a + Z_PER_POINT * a.sqrt()).powi(3)
}

/// Pearson's statistic of `counts` against the expected counts `m · p`,
/// bins with an expectation below 5 pooled into one, and the degrees of
/// freedom.
fn pearson(counts: &[usize], p: &[f64], m: usize) -> (f64, usize) {
    let (mut stat, mut bins) = (0.0, 0usize);
    let (mut pooled_seen, mut pooled_expected) = (0.0, 0.0);
    for (&c, &p) in counts.iter().zip(p) {
        let e = p * m as f64;
        if e < 5.0 {
            pooled_seen += c as f64;
            pooled_expected += e;
        } else {
            stat += (c as f64 - e).powi(2) / e;
            bins += 1;
        }
    }
    if pooled_expected >= 5.0 {
        stat += (pooled_seen - pooled_expected).powi(2) / pooled_expected;
        bins += 1;
    } else {
        // Too few to test on their own: they must at least be rare.
        assert!(
            pooled_seen <= 5.0 + 10.0 * pooled_expected,
            "pooled bins: {pooled_seen}"
        );
    }
    (stat, bins.saturating_sub(1))
}

macro_rules! sampler_tests {
    ($m:ident, $Set:ident, $Light:ident, $Spot:ident, $Cyl:ident, $Point:ident, $V:ident, $F:ident, $sum_tol:expr) => {
        mod $m {
            use super::{chi2_critical, pearson, plaza, rng, CHI2_POINTS, DRAWS, POINTS, STRATA};
            use spotlight::glam::$V;
            use spotlight::{$Cyl, $Light, $Point, $Set, $Spot, Error, LightId};

            fn v(a: [f64; 3]) -> $V {
                $V::new(a[0] as $F, a[1] as $F, a[2] as $F)
            }

            fn luminance(c: $V) -> f64 {
                0.2126 * c.x as f64 + 0.7152 * c.y as f64 + 0.0722 * c.z as f64
            }

            fn plaza_scene(n: usize, seed: u64) -> $Set {
                crate::plaza_set!(&plaza::plaza(n, seed), $Set, $Light, $Spot, $Cyl, $Point, $V, $F)
            }

            /// Lights at the extremes the sampler must survive.
            fn hard_scene() -> $Set {
                let mut set = $Set::new();
                let mut push = |l: $Light, c: [f64; 3]| {
                    set.push(l, v(c)).expect("a valid colour");
                };
                // Cones of 0.001° onto (0, 0, 0) and (3, 0, 0).
                let spot = $Spot::new(v([0.0, 0.0, 10.0]), v([0.0; 3]), 0.0005, 0.001, 0.0);
                push(spot.unwrap().into(), [1.0; 3]);
                let spot = $Spot::new(v([3.0, 0.0, 1000.0]), v([3.0, 0.0, 0.0]), 0.0, 0.001, 50.0);
                push(spot.unwrap().into(), [1e3; 3]);
                // A thin beam onto (5, 0, 0).
                let beam = $Cyl::new(v([5.0, 0.0, 10.0]), v([5.0, 0.0, 0.0]), 0.001, 0.002, 0.0);
                push(beam.unwrap().into(), [1.0, 0.0, 0.0]);
                // A dim faded bulb, a bright one far away.
                let dim = $Point::builder(v([1.0, 1.0, 1.0])).fade(1.0, 2.0).build();
                push(dim.unwrap().into(), [1e-3; 3]);
                let far = $Point::builder(v([1e4, 0.0, 50.0])).fade(1.0, 2.0).build();
                push(far.unwrap().into(), [1e3; 3]);
                // Ten lamps at one location, one pointing up.
                for k in 0..10 {
                    let at = v([-2.0, 0.0, 3.0]);
                    let to = v([-2.0 + k as f64 * 0.1, 0.0, if k == 0 { 10.0 } else { 0.0 }]);
                    push($Spot::new(at, to, 20.0, 30.0, 1.0).unwrap().into(), [0.5, 1.0, 2.0]);
                }
                // A black light: probability 0 is allowed for it.
                push($Point::new(v([0.0, 2.0, 2.0])).unwrap().into(), [0.0; 3]);
                set
            }

            /// The same lights under a cutoff.
            fn with_cutoff(set: &$Set, cutoff: $F) -> $Set {
                let mut s = $Set::with_cutoff(cutoff).unwrap();
                for (id, l) in set.iter() {
                    s.push(l.clone(), set.color(id).unwrap()).unwrap();
                }
                s
            }

            /// Shading points over `[lo, hi]²`: on the floor (normal up),
            /// in the air with random normals, and in a volume (normal 0).
            fn points(seed: u64, lo: f64, hi: f64, extra: &[[f64; 3]]) -> Vec<($V, $V)> {
                let mut rng = rng::Rng::new(seed);
                let mut out: Vec<($V, $V)> = extra.iter().map(|&p| (v(p), $V::Z)).collect();
                for k in 0..POINTS {
                    let (x, y) = (rng.uniform(lo, hi), rng.uniform(lo, hi));
                    out.push(match k % 3 {
                        0 => (v([x, y, 0.0]), $V::Z),
                        1 => (v([x, y, rng.uniform(0.5, 6.0)]), v(rng.unit_vector())),
                        _ => (v([x, y, rng.uniform(0.0, 6.0)]), $V::ZERO),
                    });
                }
                out
            }

            /// The scenes of every check, each with its points.
            fn cases() -> Vec<(&'static str, $Set, Vec<($V, $V)>)> {
                let side = plaza::side(256);
                let hard_points = [[0.0; 3], [3.0, 0.0, 0.0], [5.0, 0.0, 0.0], [-2.0, 0.0, 0.0]];
                let plaza = plaza_scene(256, 0x5A3);
                let hard = hard_scene();
                vec![
                    ("plaza", plaza_scene(256, 0x5A3), points(1, 0.0, side, &[])),
                    ("plaza, cutoff 1/256", with_cutoff(&plaza, 1.0 / 256.0), points(2, 0.0, side, &[])),
                    ("extremes", hard_scene(), points(3, -4.0, 6.0, &hard_points)),
                    ("extremes, cutoff 1/1024", with_cutoff(&hard, 1.0 / 1024.0), points(4, -4.0, 6.0, &hard_points)),
                ]
            }

            #[test]
            fn every_light_has_a_probability_where_any_light_arrives() {
                let mut bad = Vec::new();
                for (name, set, points) in cases() {
                    let cutoff = set.cutoff();
                    for &(p, n) in &points {
                        let got = set.sample_light_at(p, n, 0.5);
                        let arrives = set.iter().any(|(_, l)| l.intensity(p) > cutoff);
                        let mut sum = 0.0;
                        for (id, _) in set.iter() {
                            let pmf = set.light_pmf_at(p, n, id);
                            let lit = luminance(set.color(id).unwrap()) > 0.0;
                            if !(0.0..=1.0).contains(&pmf) || (got.is_some() && lit && pmf <= 0.0) {
                                bad.push(format!("{name}: {p} {n}: light {} pmf {pmf}", id.index()));
                            }
                            if got.is_none() && pmf != 0.0 {
                                bad.push(format!("{name}: {p}: None but light {} has {pmf}", id.index()));
                            }
                            sum += pmf as f64;
                        }
                        match got {
                            Some(_) if (sum - 1.0).abs() > $sum_tol => {
                                bad.push(format!("{name}: {p} {n}: the pmfs sum to 1 {:+e}", sum - 1.0))
                            }
                            None if arrives => bad.push(format!("{name}: {p}: None, but a light arrives")),
                            _ => {}
                        }
                    }
                }
                assert!(bad.is_empty(), "{} failures:\n{}", bad.len(), bad.join("\n"));
            }

            #[test]
            fn the_probability_returned_is_the_pmf() {
                let mut rng = rng::Rng::new(0x9F);
                for (name, set, points) in cases() {
                    for &(p, n) in &points {
                        for _ in 0..64 {
                            let u = rng.unit() as $F;
                            if let Some((id, prob)) = set.sample_light_at(p, n, u) {
                                assert!(prob > 0.0, "{name}: {p}: probability {prob}");
                                assert_eq!(prob, set.light_pmf_at(p, n, id), "{name}: {p} {n}, u = {u}");
                            }
                        }
                    }
                }
            }

            /// Stratified `u`: each light's picks are one run of
            /// consecutive strata, `M·p` long within 2.
            #[test]
            fn stratified_u_give_each_light_one_run_of_its_share() {
                let mut bad = Vec::new();
                for (name, set, points) in cases() {
                    for &(p, n) in points.iter().take(8) {
                        let mut runs = vec![0usize; set.len()];
                        let mut counts = vec![0usize; set.len()];
                        let mut last = None;
                        for k in 0..STRATA {
                            let u = ((k as f64 + 0.5) / STRATA as f64) as $F;
                            let Some((id, _)) = set.sample_light_at(p, n, u) else { break };
                            counts[id.index()] += 1;
                            if last != Some(id) {
                                runs[id.index()] += 1;
                                last = Some(id);
                            }
                        }
                        for (id, _) in set.iter() {
                            let (i, want) = (id.index(), set.light_pmf_at(p, n, id) as f64 * STRATA as f64);
                            if runs[i] > 1 || (counts[i] as f64 - want).abs() > 2.0 {
                                bad.push(format!(
                                    "{name}: {p} {n}: light {i}: {} strata in {} runs, M·p = {want:.2}",
                                    counts[i], runs[i]
                                ));
                            }
                        }
                    }
                }
                assert!(bad.is_empty(), "{} failures:\n{}", bad.len(), bad.join("\n"));
            }

            #[test]
            fn random_u_pass_chi_square() {
                let mut rng = rng::Rng::new(0xC41);
                let (name, set, points) = cases().swap_remove(0);
                let (mut bad, mut tested) = (Vec::new(), 0);
                for &(p, n) in points.iter().take(CHI2_POINTS) {
                    let mut counts = vec![0usize; set.len()];
                    for _ in 0..DRAWS {
                        let (id, _) = set.sample_light_at(p, n, rng.unit() as $F).expect("the plaza lights every point");
                        counts[id.index()] += 1;
                    }
                    let pmf: Vec<f64> = set.iter().map(|(id, _)| set.light_pmf_at(p, n, id) as f64).collect();
                    let (stat, dof) = pearson(&counts, &pmf, DRAWS);
                    if dof < 3 {
                        // Too few lights of a visible share here.
                        continue;
                    }
                    tested += 1;
                    if stat > chi2_critical(dof) {
                        bad.push(format!("{name}: {p} {n}: chi² {stat:.1} on {dof} degrees, critical {:.1}", chi2_critical(dof)));
                    }
                }
                assert!(bad.is_empty(), "{}", bad.join("\n"));
                assert!(tested >= CHI2_POINTS / 2, "only {tested} points had 3 degrees of freedom");
            }

            #[test]
            fn batches_agree_with_the_scalar_call_and_check_lengths() {
                let mut rng = rng::Rng::new(0xBA7);
                for (name, set, pts) in cases() {
                    let points: Vec<$V> = pts.iter().map(|x| x.0).collect();
                    let normals: Vec<$V> = pts.iter().map(|x| x.1).collect();
                    let us: Vec<$F> = pts.iter().map(|_| rng.unit() as $F).collect();
                    let want: Vec<Option<(LightId, $F)>> = pts
                        .iter()
                        .zip(&us)
                        .map(|(&(p, n), &u)| set.sample_light_at(p, n, u))
                        .collect();
                    let mut out = vec![None; pts.len()];
                    set.sample_lights_at(&points, &normals, &us, &mut out).unwrap();
                    assert_eq!(out, want, "{name}: sample_lights_at");
                    #[cfg(feature = "rayon")]
                    {
                        let mut par = vec![None; pts.len()];
                        set.par_sample_lights_at(&points, &normals, &us, &mut par).unwrap();
                        assert_eq!(par, want, "{name}: par_sample_lights_at");
                    }
                    let first = set.iter().next().unwrap().0;
                    let sentinel = Some((first, 7.0 as $F));
                    let mut short = vec![sentinel; pts.len() - 1];
                    let err = set.sample_lights_at(&points, &normals, &us, &mut short);
                    assert!(matches!(err, Err(Error::LengthMismatch { .. })), "{name}: {err:?}");
                    let err = set.sample_lights_at(&points, &normals[1..], &us, &mut out);
                    assert!(matches!(err, Err(Error::LengthMismatch { .. })), "{name}: {err:?}");
                    assert!(short.iter().all(|o| *o == sentinel), "{name}: out was touched");
                }
            }

            #[test]
            fn nothing_to_pick_is_none() {
                let (p, n) = (v([1.0, 1.0, 0.0]), $V::Z);
                let empty = $Set::new();
                assert_eq!(empty.sample_light_at(p, n, 0.5), None);
                let set = plaza_scene(64, 7);
                let missing = plaza_scene(65, 7).iter().last().unwrap().0;
                assert_eq!(set.light_pmf_at(p, n, missing), 0.0);
                assert_eq!(empty.light_pmf_at(p, n, missing), 0.0);
                assert!(set.sample_light_at(p, n, 0.5).is_some());
                for bad in [$F::NAN, $F::INFINITY, $F::NEG_INFINITY] {
                    assert_eq!(set.sample_light_at(p, n, bad), None, "u = {bad}");
                    assert_eq!(set.sample_light_at($V::new(bad, 0.0, 0.0), n, 0.5), None, "point {bad}");
                    assert_eq!(set.sample_light_at(p, $V::new(0.0, bad, 1.0), 0.5), None, "normal {bad}");
                    assert_eq!(set.light_pmf_at($V::new(0.0, 0.0, bad), n, missing), 0.0);
                    let first = set.iter().next().unwrap().0;
                    assert_eq!(set.light_pmf_at($V::new(0.0, 0.0, bad), n, first), 0.0);
                }
                // Far above the lamps' cones and every fade's reach, under
                // a cutoff: nothing arrives.
                let hard = hard_scene();
                let mut cut = $Set::with_cutoff(0.5).unwrap();
                for (id, l) in hard.iter().filter(|&(id, _)| luminance(hard.color(id).unwrap()) > 0.0) {
                    cut.push(l.clone(), hard.color(id).unwrap()).unwrap();
                }
                let far = v([-3e4, 0.0, -1e4]);
                assert!(cut.iter().all(|(_, l)| l.intensity(far) <= 0.5));
                assert_eq!(cut.sample_light_at(far, $V::Z, 0.5), None);
            }
        }
    };
}

sampler_tests!(
    f32_sets,
    LightSet,
    Light,
    SpotLight,
    CylinderLight,
    PointLight,
    Vec3,
    f32,
    2f64.powi(-20)
);
sampler_tests!(
    f64_sets,
    DLightSet,
    DLight,
    DSpotLight,
    DCylinderLight,
    DPointLight,
    DVec3,
    f64,
    2f64.powi(-40)
);

/// Distances whose squares overflow `f64` (found by the `scene` fuzz
/// target): a lamp 1e160 above the point it lights, and normals of any
/// magnitude. The lamp gives the point all its light (on the axis, no
/// fade); the bulb beside the point gives none (`N·L` = 0).
#[test]
fn distances_past_the_square_root_of_f64_max() {
    use spotlight::glam::DVec3;
    use spotlight::{DLightSet, DPointLight, DSpotLight};
    let mut set = DLightSet::new();
    let lamp = DSpotLight::new(DVec3::new(0.0, 0.0, 1e160), DVec3::ZERO, 10.0, 20.0, 0.0).unwrap();
    let lamp = set.push(lamp, DVec3::ONE).unwrap();
    let bulb = set
        .push(DPointLight::new(DVec3::X).unwrap(), DVec3::ONE)
        .unwrap();
    assert_eq!(set.get(lamp).unwrap().intensity(DVec3::ZERO), 1.0);
    for normal in [DVec3::Z, DVec3::Z * 1e300, DVec3::Z * 1e-300] {
        let (id, p) = set
            .sample_light_at(DVec3::ZERO, normal, 0.5)
            .expect("the lamp lights the point");
        assert_eq!(id, lamp, "normal {normal}");
        assert!(p > 0.999, "normal {normal}: p {p}");
        assert_eq!(set.light_pmf_at(DVec3::ZERO, normal, lamp), p);
        let q = set.light_pmf_at(DVec3::ZERO, normal, bulb);
        assert!(
            q > 0.0 && (p + q - 1.0).abs() < 1e-12,
            "normal {normal}: {p} + {q}"
        );
    }
}

/// A light whose colour is subnormal keeps a positive probability (found
/// by the `scene` fuzz target: its floor `Y · 2^-60` underflowed to 0).
/// Here it lights the point at grazing incidence (`N·L` = 0), so the
/// floor is all its weight.
#[test]
fn a_subnormal_colour_keeps_a_positive_probability() {
    use spotlight::glam::DVec3;
    use spotlight::{DLightSet, DPointLight};
    // The second pair's ratio, 3e-325, is below the smallest f64.
    for (bright, dim) in [(1.0, 1e-310), (1081344.0, 3.2e-319)] {
        let mut set = DLightSet::new();
        let bright = DVec3::splat(bright);
        set.push(DPointLight::new(DVec3::Z).unwrap(), bright)
            .unwrap();
        let dim = DVec3::new(dim, 0.0, 0.0);
        let dim = set.push(DPointLight::new(DVec3::X).unwrap(), dim).unwrap();
        let p = set.light_pmf_at(DVec3::ZERO, DVec3::Z, dim);
        assert!(p > 0.0, "{p}");
        let (_, q) = set.sample_light_at(DVec3::ZERO, DVec3::Z, 1.0).unwrap();
        assert!(q > 0.0);
    }
}

/// Fuzz finding 9: a leaf holding only black lights (colour 0) gave them a
/// NaN `light_pmf_at` (0 over a leaf total of 0). Four lit lamps and four
/// black ones far apart, so that the tree's median split puts each four
/// in a leaf of their own: every black light has probability 0, the lit
/// ones share all of it.
#[test]
fn black_lights_in_a_leaf_of_their_own_have_probability_zero() {
    use spotlight::glam::DVec3;
    use spotlight::{DLightSet, DPointLight, LightId};
    let mut set = DLightSet::new();
    let mut ids: Vec<(LightId, bool)> = Vec::new();
    for i in 0..8 {
        let lit = i < 4;
        let x = if lit {
            f64::from(i)
        } else {
            1000.0 + f64::from(i)
        };
        let light = DPointLight::new(DVec3::new(x, 5.0, 0.0)).unwrap();
        let colour = if lit { DVec3::ONE } else { DVec3::ZERO };
        ids.push((set.push(light, colour).unwrap(), lit));
    }
    for point in [DVec3::ZERO, DVec3::new(1003.0, 0.0, 0.0)] {
        let mut sum = 0.0;
        for &(id, lit) in &ids {
            let p = set.light_pmf_at(point, DVec3::Y, id);
            assert!(
                if lit { p > 0.0 } else { p == 0.0 },
                "{id:?} at {point}: {p}"
            );
            sum += p;
        }
        assert!((sum - 1.0).abs() < 1e-12, "at {point}: sum {sum}");
    }
}
