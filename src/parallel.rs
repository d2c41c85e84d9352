//! Feature `rayon`: batch calls spread over rayon's thread pool.
//!
//! The kernels compute every lane on its own, so splitting a batch into
//! blocks changes no value: the parallel calls return what the
//! single-thread ones do, bit for bit.
#![forbid(unsafe_code)]

use rayon::prelude::*;

/// Points per task: large enough that rayon's overhead is lost in the
/// work (a few microseconds at a nanosecond a point), small enough to
/// spread a million points over many tasks. A multiple of every kernel's
/// width, so only the last block has a tail.
const BLOCK: usize = 16 * 1024;

/// Runs `batch` over blocks of the structure-of-arrays points, in
/// parallel. The slices must have the same length.
pub(crate) fn batch<F: Send + Sync>(
    xs: &[F],
    ys: &[F],
    zs: &[F],
    out: &mut [F],
    batch: impl Fn(&[F], &[F], &[F], &mut [F]) + Sync,
) {
    out.par_chunks_mut(BLOCK).enumerate().for_each(|(i, o)| {
        let range = i * BLOCK..i * BLOCK + o.len();
        batch(&xs[range.clone()], &ys[range.clone()], &zs[range], o);
    });
}
