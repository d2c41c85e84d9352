//! A small wgpu compute harness for the shader tests: it runs a WGSL
//! function once per input on a Vulkan adapter (Mesa's lavapipe in CI, any
//! GPU elsewhere) and reads one `f32` back per input.
//!
//! Used from a test target as
//!
//! ```ignore
//! #[path = "common/gpu.rs"]
//! mod gpu;
//! use gpu::{gpu_or_skip, Gpu};
//! ```
//!
//! # The shader contract
//!
//! [`Gpu::run`] compiles one WGSL source made of three parts, in order:
//!
//! 1. `module`: the code under test (e.g. `src/shaders/spotlight.wgsl`);
//! 2. the harness header, which declares
//!    ```wgsl
//!    @group(0) @binding(1) var<storage, read> harness_inputs: array<vec4<f32>>;
//!    @group(0) @binding(2) var<storage, read_write> harness_out: array<f32>;
//!    fn harness_index(id: vec3<u32>) -> u32 // the flattened invocation index
//!    ```
//!    (every name starting with `harness_` / `HARNESS_` is the harness's);
//! 3. `entry_source`: the caller's entry point. It must be a compute entry
//!    point named `main` with `@workgroup_size(64)`, it must declare
//!    binding 0 itself with the element type of its lights (the harness
//!    binds the `lights` bytes there unchanged, so their layout must be the
//!    WGSL layout of that type), and it must return early when
//!    `harness_index(id) >= arrayLength(&harness_out)`: the dispatch is
//!    rounded up to whole workgroups (and rows of workgroups), so there
//!    are more invocations than inputs. For example
//!
//!    ```wgsl
//!    @group(0) @binding(0) var<storage, read> lights: array<SpotLight>;
//!    @compute @workgroup_size(64)
//!    fn main(@builtin(global_invocation_id) id: vec3<u32>) {
//!        let i = harness_index(id);
//!        if (i >= arrayLength(&harness_out)) { return; }
//!        let input = harness_inputs[i];
//!        harness_out[i] = spot_intensity(lights[bitcast<u32>(input.w)], input.xyz);
//!    }
//!    ```
//!
//! `harness_out[i]` is the output for `inputs[i]` of the current dispatch;
//! large runs are split into several dispatches (chunks), each with its own
//! `harness_inputs` / `harness_out` of that chunk's length, and their
//! outputs are concatenated. The lights buffer is padded with zero bytes
//! to a multiple of 16 and at least 256 bytes (so an empty `lights` slice
//! still binds), so `arrayLength(&lights)` can exceed the number of lights
//! passed: index the lights from the inputs, never by their count.
//!
//! The bind group layout is explicit (all three bindings, compute stage),
//! so a binding the shader does not use is no problem. Shader compile and
//! pipeline errors panic with wgpu's (and naga's) full error text.
#![allow(dead_code)]

use std::io::Write as _;
use std::num::NonZeroU64;
use std::sync::{mpsc, Once};
use std::time::{Duration, Instant};

/// The entry point's workgroup size, fixed by the contract.
const WORKGROUP_SIZE: u32 = 64;
/// The most workgroups in one dimension that WebGPU guarantees.
const MAX_GROUPS_PER_DIMENSION: u32 = 65_535;
/// Bytes per input (`vec4<f32>`) and per output (`f32`).
const INPUT_BYTES: u64 = 16;
const OUTPUT_BYTES: u64 = 4;
/// The smallest lights buffer bound, so that an empty or short `lights`
/// slice still covers one element of any light struct up to this size.
const MIN_LIGHTS_BYTES: u64 = 256;

/// A Vulkan device and queue for the shader tests.
pub struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    layout: wgpu::BindGroupLayout,
    /// Workgroups per row of the 2-D dispatch; `harness_index` is
    /// `id.y * row_groups * 64 + id.x`.
    row_groups: u32,
    /// The most inputs one dispatch takes (from the device's limits, or
    /// lower by [`Gpu::limit_chunk_len`]).
    chunk_len: usize,
}

impl Gpu {
    /// Requests a Vulkan adapter (CPU ones such as lavapipe included) and a
    /// device with the adapter's own limits (so that large storage buffers
    /// are allowed). `None` when there is no adapter or no device.
    pub fn new() -> Option<Gpu> {
        Gpu::try_new().ok()
    }

    /// [`Gpu::new`], with the reason when it fails.
    fn try_new() -> Result<Gpu, String> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::VULKAN;
        let instance = wgpu::Instance::new(desc);
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            apply_limit_buckets: false,
        }))
        .map_err(|e| format!("no Vulkan adapter: {e}"))?;
        let info = adapter.get_info();
        let limits = adapter.limits();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("spotlight test harness"),
            required_features: wgpu::Features::empty(),
            required_limits: limits.clone(),
            ..Default::default()
        }))
        .map_err(|e| format!("adapter {:?} gave no device: {e}", info.name))?;

        let row_groups = limits
            .max_compute_workgroups_per_dimension
            .min(MAX_GROUPS_PER_DIMENSION);
        let binding_max = limits.max_storage_buffer_binding_size;
        let buffer_max = limits.max_buffer_size;
        let by_memory = binding_max.min(buffer_max) / INPUT_BYTES;
        let by_dispatch = u64::from(row_groups)
            * u64::from(limits.max_compute_workgroups_per_dimension)
            * u64::from(WORKGROUP_SIZE);
        // Indices are u32 in the shader.
        let chunk_len = by_memory.min(by_dispatch).min(u64::from(u32::MAX)) as usize;

        let storage = |binding, read_only| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Storage { read_only },
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("harness bindings"),
            entries: &[storage(0, true), storage(1, true), storage(2, false)],
        });

        Ok(Gpu {
            device,
            queue,
            info,
            layout,
            row_groups,
            chunk_len,
        })
    }

    /// The adapter's name, driver and driver info, e.g.
    /// `llvmpipe (LLVM 15.0.6, 256 bits) (llvmpipe, Mesa 22.3.6 (LLVM 15.0.6), Cpu)`.
    pub fn adapter_name(&self) -> String {
        format!(
            "{} ({}, {}, {:?})",
            self.info.name, self.info.driver, self.info.driver_info, self.info.device_type
        )
    }

    /// The most inputs one dispatch takes.
    pub fn chunk_len(&self) -> usize {
        self.chunk_len
    }

    /// Lowers the most inputs per dispatch to `max_inputs` (at least 1),
    /// to test the chunking without multi-gigabyte inputs. It never raises
    /// it above what the device allows.
    pub fn limit_chunk_len(&mut self, max_inputs: usize) {
        self.chunk_len = self.chunk_len.min(max_inputs.max(1));
    }

    /// Compiles `module` + the harness header + `entry_source` (see the
    /// module docs for the contract), binds `lights` at binding 0 and runs
    /// the entry point `main` once per input. Returns one `f32` per input,
    /// in order. Panics with the full error text if the shader does not
    /// compile or the pipeline cannot be built.
    pub fn run(
        &self,
        module: &str,
        entry_source: &str,
        lights: &[u8],
        inputs: &[[f32; 4]],
    ) -> Vec<f32> {
        self.run_timed(module, entry_source, lights, inputs).0
    }

    /// [`Gpu::run`], also returning the wall time of the compute dispatches
    /// (from each submission to its completion, summed over the chunks;
    /// without compiling and read-back, but with the upload of the chunk's
    /// inputs, which wgpu performs at that submission). For measurements,
    /// not for assertions.
    pub fn run_timed(
        &self,
        module: &str,
        entry_source: &str,
        lights: &[u8],
        inputs: &[[f32; 4]],
    ) -> (Vec<f32>, Duration) {
        let pipeline = self.pipeline(module, entry_source);
        let lights = self.lights_buffer(lights);

        let mut out = Vec::with_capacity(inputs.len());
        let mut gpu_time = Duration::ZERO;
        if inputs.is_empty() {
            return (out, gpu_time);
        }

        // Buffers for the largest chunk, reused by every chunk.
        let capacity = inputs.len().min(self.chunk_len) as u64;
        let input_buf = self.buffer(
            "harness inputs",
            capacity * INPUT_BYTES,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        );
        let output_buf = self.buffer(
            "harness outputs",
            capacity * OUTPUT_BYTES,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        );
        let staging = self.buffer(
            "harness read-back",
            capacity * OUTPUT_BYTES,
            wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        );

        for chunk in inputs.chunks(self.chunk_len) {
            let n = chunk.len() as u64;
            let mut bytes = Vec::with_capacity(chunk.len() * INPUT_BYTES as usize);
            for c in chunk.iter().flatten() {
                bytes.extend_from_slice(&c.to_le_bytes());
            }
            self.queue.write_buffer(&input_buf, 0, &bytes);
            drop(bytes);

            let bind_group = self.scoped("binding the buffers", || {
                self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("harness bind group"),
                    layout: &self.layout,
                    entries: &[
                        whole(0, &lights),
                        part(1, &input_buf, n * INPUT_BYTES),
                        part(2, &output_buf, n * OUTPUT_BYTES),
                    ],
                })
            });

            let groups = (n as u32).div_ceil(WORKGROUP_SIZE);
            let (x, y) = if groups <= self.row_groups {
                (groups, 1)
            } else {
                (self.row_groups, groups.div_ceil(self.row_groups))
            };
            gpu_time += self.scoped("the dispatch", || {
                let mut encoder = self.device.create_command_encoder(&Default::default());
                {
                    let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                        label: Some("harness dispatch"),
                        timestamp_writes: None,
                    });
                    pass.set_pipeline(&pipeline);
                    pass.set_bind_group(0, &bind_group, &[]);
                    pass.dispatch_workgroups(x, y, 1);
                }
                let commands = encoder.finish();
                let start = Instant::now();
                let index = self.queue.submit([commands]);
                self.wait(index);
                start.elapsed()
            });

            let mut encoder = self.device.create_command_encoder(&Default::default());
            encoder.copy_buffer_to_buffer(&output_buf, 0, &staging, 0, n * OUTPUT_BYTES);
            let index = self.queue.submit([encoder.finish()]);
            self.wait(index);
            self.read_back(&staging, n * OUTPUT_BYTES, &mut out);
        }
        (out, gpu_time)
    }

    /// The compute pipeline of `module` + header + `entry_source`.
    fn pipeline(&self, module: &str, entry_source: &str) -> wgpu::ComputePipeline {
        let header = self.header();
        let source = format!("{module}\n{header}\n{entry_source}\n");
        // Line numbers in the error text are those of `source`.
        let header_start = module.matches('\n').count() + 2;
        let entry_start = header_start + header.matches('\n').count() + 1;
        let where_ = format!(
            "compiling the harness's shader (lines 1–{} are the module, {}–{} the harness \
             header, {}– the entry source)",
            header_start - 1,
            header_start,
            entry_start - 1,
            entry_start,
        );
        self.scoped(&where_, || {
            let shader = self
                .device
                .create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("harness shader"),
                    source: wgpu::ShaderSource::Wgsl(source.as_str().into()),
                });
            let layout = self
                .device
                .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                    label: Some("harness pipeline layout"),
                    bind_group_layouts: &[Some(&self.layout)],
                    immediate_size: 0,
                });
            self.device
                .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some("harness pipeline"),
                    layout: Some(&layout),
                    module: &shader,
                    entry_point: Some("main"),
                    compilation_options: Default::default(),
                    cache: None,
                })
        })
    }

    /// The WGSL the harness puts between the module and the entry source.
    fn header(&self) -> String {
        format!(
            "// ---- gpu-tests/tests/common/gpu.rs: the harness header ----\n\
             @group(0) @binding(1) var<storage, read> harness_inputs: array<vec4<f32>>;\n\
             @group(0) @binding(2) var<storage, read_write> harness_out: array<f32>;\n\
             const HARNESS_ROW_WIDTH: u32 = {}u;\n\
             fn harness_index(id: vec3<u32>) -> u32 {{\n    \
                 return id.y * HARNESS_ROW_WIDTH + id.x;\n\
             }}\n\
             // ---- end of the harness header ----",
            self.row_groups * WORKGROUP_SIZE
        )
    }

    /// The lights' bytes, zero-padded to a multiple of 16 bytes and at
    /// least [`MIN_LIGHTS_BYTES`].
    fn lights_buffer(&self, lights: &[u8]) -> wgpu::Buffer {
        let size = (lights.len() as u64).div_ceil(16) * 16;
        let size = size.max(MIN_LIGHTS_BYTES);
        let max = self.device.limits().max_storage_buffer_binding_size;
        assert!(
            size <= max,
            "{} bytes of lights exceed the device's storage binding limit of {max} bytes",
            lights.len()
        );
        let buffer = self.buffer(
            "harness lights",
            size,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        );
        let mut bytes = lights.to_vec();
        bytes.resize(size as usize, 0);
        self.queue.write_buffer(&buffer, 0, &bytes);
        buffer
    }

    fn buffer(&self, label: &str, size: u64, usage: wgpu::BufferUsages) -> wgpu::Buffer {
        self.scoped(label, || {
            self.device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size,
                usage,
                mapped_at_creation: false,
            })
        })
    }

    /// Blocks until submission `index` has finished.
    fn wait(&self, index: wgpu::SubmissionIndex) {
        self.device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(index),
                timeout: None,
            })
            .expect("waiting for the GPU");
    }

    /// Maps the first `len` bytes of `staging`, appends them to `out` as
    /// `f32`s and unmaps it.
    fn read_back(&self, staging: &wgpu::Buffer, len: u64, out: &mut Vec<f32>) {
        let (sender, receiver) = mpsc::channel();
        staging.map_async(wgpu::MapMode::Read, ..len, move |result| {
            // The receiver outlives the poll below; a failed send can only
            // mean the test is already unwinding.
            let _ = sender.send(result);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("waiting for the read-back");
        receiver
            .recv()
            .expect("the map callback ran")
            .expect("mapping the read-back buffer");
        {
            let view = staging
                .get_mapped_range(..len)
                .expect("the mapped read-back range");
            out.extend(
                view.chunks_exact(4)
                    .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])),
            );
        }
        staging.unmap();
    }

    /// Runs `f` inside validation, internal and out-of-memory error scopes
    /// and panics with every error they caught, saying `what` failed.
    fn scoped<T>(&self, what: &str, f: impl FnOnce() -> T) -> T {
        let memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let internal = self.device.push_error_scope(wgpu::ErrorFilter::Internal);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f();
        let errors: Vec<String> = [validation.pop(), internal.pop(), memory.pop()]
            .into_iter()
            .filter_map(pollster::block_on)
            .map(|e| e.to_string())
            .collect();
        if !errors.is_empty() {
            panic!(
                "wgpu error in {what} on {}:\n{}",
                self.adapter_name(),
                errors.join("\n")
            );
        }
        value
    }
}

/// Binding `binding` to all of `buffer`.
fn whole(binding: u32, buffer: &wgpu::Buffer) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding,
        resource: buffer.as_entire_binding(),
    }
}

/// Binding `binding` to the first `size` bytes of `buffer`.
fn part(binding: u32, buffer: &wgpu::Buffer, size: u64) -> wgpu::BindGroupEntry<'_> {
    wgpu::BindGroupEntry {
        binding,
        resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
            buffer,
            offset: 0,
            size: Some(NonZeroU64::new(size).expect("a non-empty chunk")),
        }),
    }
}

/// Why test `test` has no GPU, with the fix.
fn no_gpu(test: &str, reason: &str) -> String {
    format!("{test}: no GPU adapter (install mesa-vulkan-drivers and libvulkan1): {reason}")
}

/// [`Gpu::new`] for a test named `test`. Without an adapter it prints a
/// loud `SKIPPED` line to stderr and returns `None` (the test should then
/// return), or panics with that line when `SPOTLIGHT_REQUIRE_GPU=1` (as
/// in CI). With one it prints the adapter's name and driver to stderr,
/// once per test binary.
///
/// Both lines go to the process's stderr directly, past the test
/// harness's output capture, so they show without `--nocapture`.
pub fn gpu_or_skip(test: &str) -> Option<Gpu> {
    static ANNOUNCE: Once = Once::new();
    match Gpu::try_new() {
        Ok(gpu) => {
            ANNOUNCE.call_once(|| {
                let _ = writeln!(std::io::stderr(), "GPU tests on {}", gpu.adapter_name());
            });
            Some(gpu)
        }
        Err(reason) => {
            let message = no_gpu(test, &reason);
            if std::env::var("SPOTLIGHT_REQUIRE_GPU").as_deref() == Ok("1") {
                panic!("FAILED {message}; SPOTLIGHT_REQUIRE_GPU=1 requires one");
            }
            let _ = writeln!(std::io::stderr(), "\n*** SKIPPED {message} ***\n");
            None
        }
    }
}
