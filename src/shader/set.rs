//! A light set's GPU buffer: see [`LightSet::gpu_params`](crate::LightSet::gpu_params).

use std::vec::Vec;

/// One 128-byte entry of a light set's GPU buffer (the WGSL
/// `SpotlightSetEntry`): the header, a node of the hierarchy or a light
/// with its colour. Its layout is in the docs of
/// [`LightSet::gpu_params`](crate::LightSet::gpu_params)'s module.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "bytemuck", derive(bytemuck::Pod, bytemuck::Zeroable))]
pub struct GpuSetEntry {
    words: [u32; 32],
}

impl GpuSetEntry {
    /// An entry whose leading words are `words` (at most 32), the rest 0.
    pub(crate) fn from_words(words: &[u32]) -> Self {
        let mut entry = GpuSetEntry { words: [0; 32] };
        entry.words[..words.len()].copy_from_slice(words);
        entry
    }

    /// The entry's 32 words.
    pub fn words(&self) -> &[u32; 32] {
        &self.words
    }
}

/// A whole light set as one storage buffer, from
/// [`LightSet::gpu_params`](crate::LightSet::gpu_params): a header entry,
/// the hierarchy's nodes, then the lights in the hierarchy's order.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GpuLightSet {
    entries: Vec<GpuSetEntry>,
    nodes: usize,
    lights: usize,
}

impl GpuLightSet {
    pub(crate) fn new(entries: Vec<GpuSetEntry>, nodes: usize, lights: usize) -> Self {
        debug_assert_eq!(entries.len(), 1 + nodes + lights);
        GpuLightSet {
            entries,
            nodes,
            lights,
        }
    }

    /// The buffer's entries.
    pub fn entries(&self) -> &[GpuSetEntry] {
        &self.entries
    }

    /// How many nodes the hierarchy has.
    pub fn node_count(&self) -> usize {
        self.nodes
    }

    /// How many lights the set has.
    pub fn light_count(&self) -> usize {
        self.lights
    }

    /// The buffer's bytes, in the machine's order.
    pub fn to_bytes(&self) -> Vec<u8> {
        self.entries
            .iter()
            .flat_map(|e| e.words)
            .flat_map(u32::to_ne_bytes)
            .collect()
    }
}
