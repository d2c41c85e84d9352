//! What the light's shape as struct fields costs on the GPU: one dispatch
//! of the crate's WGSL module over a floor of 4 million points, with the
//! light
//!
//! - (a) read from a storage buffer, `lights[0]`, as renderers do: the
//!   shape's branches all present, and uniform across the dispatch;
//! - (b) a WGSL `const` of the same bytes: the shader compiler knows the
//!   whole light when the pipeline is created and folds every branch on
//!   its shape away. This is at least what WGSL `override` constants of
//!   the shape fields could give (those too are constants at pipeline
//!   creation, but only the fields made overridable), and more: the
//!   location, axis and profile numbers are constants too, and nothing is
//!   loaded from memory;
//! - (c) read from the storage buffer as in (a), but rebuilt with its
//!   shape fields (the profile's `band`, `power` and `fast`, the fade's
//!   `kind` and `fast`) as WGSL literals of their values, `let light =
//!   SpotLight(l.location, …, SpotlightProfile(l.profile.u_edge, …, 2u,
//!   3u, l.profile.int_power, 0u), …)` with `let l = lights[0]`: what
//!   `override` constants of the shape would give (wgpu substitutes
//!   overrides before the driver sees the shader), the numbers still
//!   loaded per point.
//!
//! ```text
//! cargo run -p spotlight-gpu-tests --example gpu_branches [-- [--rounds N] [--side N] [--show]]
//! cargo run -p spotlight-gpu-tests --release --example gpu_branches
//! ```
//!
//! Prints a Markdown table to stdout: per configuration the fraction of
//! lit points, the median time per point of the copy (below), (a), (b)
//! and (c), the ratios (a)/(b) and (a)/(c) of the medians, and the range
//! of each ratio between the runs of one round. All three variants must
//! give bit-identical outputs (asserted, in every round); the timings are
//! reported, never asserted. `--show` prints each configuration's entry
//! points to stderr.
//!
//! # Method
//!
//! - The points: a `side` × `side` grid (2000 × 2000 by default) over the
//!   square [−10, 10]² of the floor `z = 0`, row by row (neighbouring
//!   invocations are neighbouring points, as in a render). Every light is
//!   5 units over the floor at (2, 1, 5), and the spot and cylinder lights
//!   aim at the origin, 24° from the vertical: the lit areas end inside
//!   the square or run off it, so the spot and cylinder dispatches mix
//!   lit and dark points (the `lit` column: the share of nonzero
//!   results); the point light lights them all.
//! - The timing is [`gpu::Gpu::run_timed`]'s: the wall time from the
//!   submission of the dispatch to its completion, without the shader's
//!   compilation (each measurement compiles its own pipeline) and the
//!   read-back. wgpu runs the harness's upload of the points
//!   (`queue.write_buffer`) and the zeroing of the fresh output buffer in
//!   that same submission, so those are in the time.
//! - A "copy" entry point that only writes each point's x is timed with
//!   every configuration: what a dispatch costs without the light (the
//!   upload, the zeroing, reading the points and writing the results). It
//!   is a common floor of every variant: the ratios are diluted by it,
//!   the differences are not.
//! - Each configuration is measured `rounds` times (7 by default), the
//!   variants interleaved, in the order a b c copy, copy c b a, a b c
//!   copy, …, so that a drift in the machine's load hits them alike; the
//!   medians are over the rounds.
//!
//! On Mesa's lavapipe (llvmpipe's Vulkan driver) the "GPU" is the CPU: the
//! shader is compiled by LLVM to SIMD code run over the invocations by a
//! pool of threads; a real GPU has another compiler and another cost of a
//! branch, so its numbers would differ. The setup is the test harness's
//! (`gpu-tests/tests/common/gpu.rs`), the constant `light_constant` of
//! `gpu-tests/tests/common/shader_variants.rs`.

#[path = "../tests/common/gpu.rs"]
mod gpu;
#[path = "../tests/common/shader_variants.rs"]
mod shader_variants;

use std::error::Error;
use std::fmt::Write as _;
use std::time::Duration;

use shader_variants::{find_type, light_constant, parse};
use spotlight::glam::Vec3;
use spotlight::{Accuracy, CylinderLight, PointLight, SpotLight};

/// Where every light is, and where the spot and cylinder lights aim.
const LOCATION: [f32; 3] = [2.0, 1.0, 5.0];
const POINT_AT: [f32; 3] = [0.0, 0.0, 0.0];
/// The floor's half-width: the points cover [−HALF, HALF]² at z = 0.
const HALF: f32 = 10.0;
/// The spotlights' radius (degrees), their falloffs and tightnesses.
const RADIUS: f32 = 30.0;
const FALLOFFS: [f32; 2] = [45.0, 75.0];
const TIGHTNESSES: [f32; 3] = [0.0, 1.0, 7.3];
/// The tightness of the fade, cylinder rows; the classic fade's D0 and n.
const TIGHTNESS: f32 = 7.3;
const FADE: [f32; 2] = [5.0, 2.0];
/// The cylinder's radius and falloff, in scene units: its lit disc is a
/// fifth of the floor.
const CYLINDER: [f32; 2] = [4.0, 5.0];
/// The name of the light's constant in variant (b).
const CONSTANT: &str = "BRANCH_LIGHT";
/// The shape fields that variant (c) makes constants, by member path.
const SHAPE_FIELDS: [&[&str]; 5] = [
    &["profile", "band"],
    &["profile", "power"],
    &["profile", "fast"],
    &["fade", "kind"],
    &["fade", "fast"],
];

/// One configuration: a light and how to evaluate it.
struct Config {
    label: String,
    /// The WGSL struct and the function that evaluates it.
    ty: &'static str,
    function: &'static str,
    bytes: Vec<u8>,
}

fn tier_name(accuracy: Accuracy) -> &'static str {
    match accuracy {
        Accuracy::Precise => "precise",
        Accuracy::Fast => "fast",
    }
}

fn spot(
    falloff: f32,
    tightness: f32,
    accuracy: Accuracy,
    fade: Option<[f32; 2]>,
) -> Result<Config, spotlight::Error> {
    let mut builder = SpotLight::builder(Vec3::from_array(LOCATION), Vec3::from_array(POINT_AT))
        .radius(RADIUS)
        .falloff(falloff)
        .tightness(tightness)
        .accuracy(accuracy);
    if let Some([d, n]) = fade {
        builder = builder.fade(d, n);
    }
    let fade_name = match fade {
        Some([d, n]) => format!(", classic fade {d}/{n}"),
        None => String::new(),
    };
    Ok(Config {
        label: format!(
            "spot {RADIUS}°/{falloff}° t={tightness}{fade_name}, {}",
            tier_name(accuracy)
        ),
        ty: "SpotLight",
        function: "spot_intensity",
        bytes: builder.build()?.gpu_params().to_bytes().to_vec(),
    })
}

/// Every configuration of the table, in its order.
fn configs() -> Result<Vec<Config>, spotlight::Error> {
    let tiers = [Accuracy::Precise, Accuracy::Fast];
    let mut rows = Vec::new();
    for falloff in FALLOFFS {
        for tightness in TIGHTNESSES {
            for accuracy in tiers {
                rows.push(spot(falloff, tightness, accuracy, None)?);
            }
        }
    }
    for accuracy in tiers {
        rows.push(spot(45.0, TIGHTNESS, accuracy, Some(FADE))?);
    }
    for accuracy in tiers {
        let light = CylinderLight::builder(Vec3::from_array(LOCATION), Vec3::from_array(POINT_AT))
            .radius(CYLINDER[0])
            .falloff(CYLINDER[1])
            .tightness(TIGHTNESS)
            .accuracy(accuracy)
            .build()?;
        rows.push(Config {
            label: format!(
                "cylinder {}/{} t={TIGHTNESS}, no fade, {}",
                CYLINDER[0],
                CYLINDER[1],
                tier_name(accuracy)
            ),
            ty: "CylinderLight",
            function: "cylinder_intensity",
            bytes: light.gpu_params().to_bytes().to_vec(),
        });
    }
    for accuracy in tiers {
        let light = PointLight::builder(Vec3::from_array(LOCATION))
            .fade(FADE[0], FADE[1])
            .accuracy(accuracy)
            .build()?;
        rows.push(Config {
            label: format!(
                "point, classic fade {}/{}, {}",
                FADE[0],
                FADE[1],
                tier_name(accuracy)
            ),
            ty: "PointLight",
            function: "point_intensity",
            bytes: light.gpu_params().to_bytes().to_vec(),
        });
    }
    Ok(rows)
}

/// The entry point of the harness's contract writing `value`, a WGSL
/// expression of the point `p` (and of `lights`, binding 0, of type `ty`).
fn entry(ty: &str, value: &str) -> String {
    entry_body(ty, &format!("    harness_out[i] = {value};"))
}

/// The entry point of the harness's contract around `body`, statements
/// that write `harness_out[i]` from the point `p` (and from `lights`).
fn entry_body(ty: &str, body: &str) -> String {
    format!(
        "@group(0) @binding(0) var<storage, read> lights: array<{ty}>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
    let i = harness_index(id);
    if (i >= arrayLength(&harness_out)) {{ return; }}
    let p = harness_inputs[i].xyz;
{body}
}}"
    )
}

/// A WGSL expression of the struct `ty` of `module` whose members are
/// those of `access` (an expression of that type), e.g. `l.profile.u_edge`,
/// except the shape fields (members at a path of [`SHAPE_FIELDS`], which
/// are u32s), which are literals of their values in `bytes` (the light's
/// bytes, the struct starting at `offset`). Built as a constructor, not by
/// assignments to a `var`, which some drivers keep in memory.
fn shape_constant_value(
    module: &naga::Module,
    ty: naga::Handle<naga::Type>,
    access: &str,
    path: &[&str],
    offset: usize,
    bytes: &[u8],
    constants: &mut usize,
) -> String {
    let naga::TypeInner::Struct { members, .. } = &module.types[ty].inner else {
        return access.to_string();
    };
    let fields: Vec<String> = members
        .iter()
        .map(|m| {
            let name = m.name.as_deref().expect("named members");
            let mut member_path = path.to_vec();
            member_path.push(name);
            let at = offset + m.offset as usize;
            if SHAPE_FIELDS.contains(&member_path.as_slice()) {
                assert!(
                    matches!(
                        module.types[m.ty].inner,
                        naga::TypeInner::Scalar(naga::Scalar::U32)
                    ),
                    "{member_path:?} is not a u32"
                );
                *constants += 1;
                let word = u32::from_ne_bytes(bytes[at..at + 4].try_into().unwrap());
                format!("{word}u")
            } else {
                shape_constant_value(
                    module,
                    m.ty,
                    &format!("{access}.{name}"),
                    &member_path,
                    at,
                    bytes,
                    constants,
                )
            }
        })
        .collect();
    format!(
        "{}({})",
        module.types[ty].name.as_deref().expect("a named struct"),
        fields.join(", ")
    )
}

/// The light of the struct `ty` read from `lights[0]` into `l`, rebuilt
/// with its shape fields as the constants of `bytes`: WGSL statements
/// that declare `light`.
fn shape_constant_light(module: &naga::Module, ty: &str, bytes: &[u8]) -> String {
    let mut constants = 0;
    let value = shape_constant_value(
        module,
        find_type(module, ty),
        "l",
        &[],
        0,
        bytes,
        &mut constants,
    );
    assert!(constants > 0, "{ty} has no shape fields");
    format!("    let l = lights[0];\n    let light = {value};\n")
}

/// The floor's points, row by row.
fn floor_points(side: usize) -> Vec<[f32; 4]> {
    let step = 2.0 * HALF / side as f32;
    let coordinate = |k: usize| -HALF + (k as f32 + 0.5) * step;
    (0..side)
        .flat_map(|row| (0..side).map(move |col| [coordinate(col), coordinate(row), 0.0, 0.0]))
        .collect()
}

/// The range of `a[k] / b[k]` over the rounds, as `low–high`.
fn ratio_range(a: &[f64], b: &[f64]) -> String {
    let (low, high) = a
        .iter()
        .zip(b)
        .map(|(a, b)| a / b)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
            (lo.min(r), hi.max(r))
        });
    format!("{low:.2}–{high:.2}")
}

fn median(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        0.5 * (sorted[n / 2 - 1] + sorted[n / 2])
    }
}

/// Nanoseconds per point.
fn per_point(time: Duration, points: usize) -> f64 {
    time.as_secs_f64() * 1e9 / points as f64
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| {
            let fields: Vec<&str> = s.split_whitespace().take(3).collect();
            (fields.len() == 3).then(|| fields.join(" "))
        })
        .unwrap_or_else(|| "unknown".into())
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut rounds = 7usize;
    let mut side = 2000usize;
    let mut show = false;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut number = |name: &str| -> Result<usize, Box<dyn Error>> {
            let value: usize = args.next().ok_or(format!("{name} N"))?.parse()?;
            if value == 0 {
                return Err(format!("{name} must be at least 1").into());
            }
            Ok(value)
        };
        match arg.as_str() {
            "--rounds" => rounds = number("--rounds")?,
            "--side" => side = number("--side")?,
            "--show" => show = true,
            other => {
                return Err(format!(
                "unknown argument {other} (usage: gpu_branches [--rounds N] [--side N] [--show])"
            )
                .into())
            }
        }
    }

    let gpu =
        gpu::Gpu::new().ok_or("no Vulkan adapter: install mesa-vulkan-drivers and libvulkan1")?;
    let points = floor_points(side);
    let n = points.len();
    let dispatches = n.div_ceil(gpu.chunk_len());
    let load_before = load_average();
    let module = spotlight::shader::WGSL;
    let (parsed, _) = parse(module);

    let mut table = String::new();
    for config in configs()? {
        let declaration = light_constant(module, CONSTANT, config.ty, &config.bytes);
        let from_buffer = entry(config.ty, &format!("{}(lights[0], p)", config.function));
        let from_constant = format!(
            "{declaration}\n{}",
            entry(config.ty, &format!("{}({CONSTANT}, p)", config.function))
        );
        let with_shape = entry_body(
            config.ty,
            &format!(
                "{}    harness_out[i] = {}(light, p);",
                shape_constant_light(&parsed, config.ty, &config.bytes),
                config.function
            ),
        );
        // The harness alone: what a dispatch costs without the light.
        let copy_source = entry(config.ty, "p.x");
        let sources = [&from_buffer, &from_constant, &with_shape, &copy_source];
        if show {
            eprintln!("---- {} ----", config.label);
            for (name, source) in ["a", "b", "c", "copy"].iter().zip(sources) {
                eprintln!("-- ({name}):\n{source}");
            }
        }
        let mut times: [Vec<f64>; 4] = Default::default();
        let mut outputs: [Option<Vec<u32>>; 3] = Default::default();
        for round in 0..rounds {
            let order = if round % 2 == 0 {
                [0, 1, 2, 3]
            } else {
                [3, 2, 1, 0]
            };
            for variant in order {
                let source = sources[variant];
                let (values, time) = gpu.run_timed(module, source, &config.bytes, &points);
                times[variant].push(per_point(time, n));
                if variant == 3 {
                    continue;
                }
                let bits: Vec<u32> = values.iter().map(|v| v.to_bits()).collect();
                match &outputs[variant] {
                    None => outputs[variant] = Some(bits),
                    Some(first) => assert!(
                        *first == bits,
                        "{}: variant {} gave other outputs in round {round}",
                        config.label,
                        ["a", "b", "c"][variant]
                    ),
                }
            }
        }
        let [Some(a_bits), Some(b_bits), Some(c_bits)] = &outputs else {
            unreachable!("every round ran every variant");
        };
        for (other, name) in [
            (b_bits, "the constant light (b)"),
            (c_bits, "the constant shape (c)"),
        ] {
            let differing = a_bits.iter().zip(other).filter(|(a, b)| a != b).count();
            assert!(
                differing == 0,
                "{}: the storage-buffer light (a) and {name} differ at {differing} of {n} points \
                 (first at {:?})",
                config.label,
                a_bits.iter().zip(other).position(|(a, b)| a != b)
            );
        }
        let lit = a_bits.iter().filter(|&&b| f32::from_bits(b) > 0.0).count();
        let [a, b, c, copy] = [0, 1, 2, 3].map(|v| median(&times[v]));
        writeln!(
            table,
            "| {} | {:.0}% | {copy:.1} | {a:.1} | {b:.1} | {c:.1} | {:.2} | {} | {:.2} | {} |",
            config.label,
            100.0 * lit as f64 / n as f64,
            a / b,
            ratio_range(&times[0], &times[1]),
            a / c,
            ratio_range(&times[0], &times[2]),
        )?;
    }

    let profile = if cfg!(debug_assertions) {
        "dev"
    } else {
        "release"
    };
    let args: Vec<String> = std::env::args().skip(1).collect();
    println!(
        "Time per point of one dispatch of {n} points ({side} × {side} on the floor z = 0, \
         [−{HALF}, {HALF}]², lights at {LOCATION:?} aimed at {POINT_AT:?}), in {dispatches} \
         dispatch(es) of workgroups of 64; median of {rounds} rounds, the variants interleaved \
         (a b c copy, copy c b a, …).\n"
    );
    println!("- adapter: {}", gpu.adapter_name());
    println!(
        "- command: `cargo run -p spotlight-gpu-tests{} --example gpu_branches{}{}` (host code in the {profile} profile; \
         the driver compiles the shaders either way)",
        if profile == "release" {
            " --release"
        } else {
            ""
        },
        if args.is_empty() { "" } else { " -- " },
        args.join(" ")
    );
    println!(
        "- LP_NUM_THREADS: {}; load average before: {load_before}, after: {}",
        std::env::var("LP_NUM_THREADS").unwrap_or_else(|_| "unset".into()),
        load_average()
    );
    println!(
        "- (a): `lights[0]` from a storage buffer (the shape's branches uniform); (b): the same \
         bytes as a WGSL `const` (the whole light folded at pipeline creation); (c): `lights[0]` \
         with its shape fields (profile band, power, fast; fade kind, fast) as \
         literals in a constructor of the struct (what `override`s of the shape give). Outputs bit-identical (checked). \
         Copy: an entry point that only writes each point's x (the floor under every variant: \
         the dispatch's upload of the points, zeroing of the output, reads and writes). Times \
         in ns per point; the ranges are of the ratio within each round.\n"
    );
    println!(
        "| configuration | lit | copy | (a) buffer | (b) const light | (c) const shape | \
         (a)/(b) | per round | (a)/(c) | per round |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    print!("{table}");
    Ok(())
}
