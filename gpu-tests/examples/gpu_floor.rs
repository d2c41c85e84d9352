//! The oblique spot on the floor of `examples/figures.rs` (the main
//! crate's; the scene is its `examples/common/floor.rs`), rendered on the
//! GPU: the crate's WGSL module (`spotlight::shader::WGSL`) in a compute
//! shader through wgpu, on whatever Vulkan adapter the machine has (Mesa's
//! lavapipe here). It writes `oblique_spot_gpu.png` beside the CPU's
//! `oblique_spot.png` and prints the largest difference between the two,
//! in the values and in the 8-bit pixels.
//!
//! ```text
//! cargo run -p spotlight-gpu-tests --release --example gpu_floor -- [out_dir]   (default: figures)
//! ```
//!
//! wgpu and pollster are dev-dependencies of the `gpu-tests/` workspace
//! member: the example needs them, the library does not. The device setup
//! is the test harness's (`gpu-tests/tests/common/gpu.rs`).

#[path = "../../examples/common/floor.rs"]
mod floor;
#[path = "../tests/common/gpu.rs"]
mod gpu;

use std::error::Error;
use std::path::PathBuf;

/// The entry point: one pixel per invocation, the attenuation times N·L
/// (N = +z), the same product `floor.rs` takes on the CPU.
const ENTRY: &str = "
@group(0) @binding(0) var<storage, read> lights: array<SpotLight>;
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = harness_index(id);
    if (i >= arrayLength(&harness_out)) { return; }
    let point = harness_inputs[i].xyz;
    let light = lights[0];
    let n_dot_l = light.location.z / length(light.location - point);
    harness_out[i] = spot_intensity(light, point) * n_dot_l;
}";

fn main() -> Result<(), Box<dyn Error>> {
    let out_dir = PathBuf::from(
        std::env::args_os()
            .nth(1)
            .unwrap_or_else(|| "figures".into()),
    );
    std::fs::create_dir_all(&out_dir)?;
    let gpu =
        gpu::Gpu::new().ok_or("no Vulkan adapter: install mesa-vulkan-drivers and libvulkan1")?;
    println!("adapter: {}", gpu.adapter_name());

    let floor = floor::Floor::new()?;
    let inputs: Vec<[f32; 4]> = floor.points.iter().map(|p| [p.x, p.y, p.z, 0.0]).collect();
    let light = floor.spot.gpu_params().to_bytes();
    let on_gpu = gpu.run(spotlight::shader::WGSL, ENTRY, &light, &inputs);
    let on_cpu = floor.cpu_values()?;

    for (name, values) in [
        ("oblique_spot.png", &on_cpu),
        ("oblique_spot_gpu.png", &on_gpu),
    ] {
        let path = out_dir.join(name);
        floor::write_png(&path, values)?;
        println!("{}", path.display());
    }
    let worst_value = on_gpu
        .iter()
        .zip(&on_cpu)
        .map(|(g, c)| (g - c).abs())
        .fold(0.0_f32, f32::max);
    let worst_pixel = on_gpu
        .iter()
        .zip(&on_cpu)
        .flat_map(|(&g, &c)| {
            let (g, c) = (floor::warm(g), floor::warm(c));
            (0..3).map(move |k| g[k].abs_diff(c[k]))
        })
        .max()
        .unwrap_or(0);
    let differing = on_gpu
        .iter()
        .zip(&on_cpu)
        .filter(|(&g, &c)| floor::warm(g) != floor::warm(c))
        .count();
    println!(
        "GPU against CPU: largest value difference {worst_value:.3e}; largest pixel difference \
         {worst_pixel} (8-bit), in {differing} of {} pixels",
        on_cpu.len()
    );
    Ok(())
}
