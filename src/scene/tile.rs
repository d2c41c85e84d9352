//! A tile: the points a light set shades together, as structure-of-arrays.
//!
//! A tile is culled as a whole (the lights whose reach meets its bounding
//! ball). Where many lights reach it, each of them usually lights a small
//! part of it: then the tile is *split*. Its points are sorted into
//! [`SUBS`] sub-tiles of [`SUB`] points that are compact in space (a
//! counting sort on a 16 × 16 grid over the tile's two widest axes, in
//! Morton order), each with its bounding ball, and every light runs only
//! on the runs of sub-tiles its reach meets (all the balls tested at
//! once, [`reach_meets_balls`](super::bvh::reach_meets_balls)). The order
//! of the lights at a point does not change, so neither does its sum.

use core::ops::Range;

use super::bounds::Aabb;
use super::set::Xyz;
use crate::batch::kernel::MAX_WIDTH;
use crate::real::Real;

/// How many points a tile holds: the points shaded together, culled by
/// their common box. Tiles are runs of consecutive points, so points that
/// are near each other in the slice should be near each other in space
/// (a renderer's screen tiles or buckets are).
pub(crate) const TILE: usize = 256;

/// Points per sub-tile: a whole number of the widest vectors.
pub(crate) const SUB: usize = 16;

/// Sub-tiles per tile.
pub(crate) const SUBS: usize = TILE / SUB;

const _: () = assert!(SUB.is_multiple_of(MAX_WIDTH) && SUBS <= 32);

/// Cells per axis of the sort's grid, and the Morton code of a cell's
/// coordinate (its 4 bits spread to the even bits of a byte).
const CELLS: usize = 16;
const SPREAD: [u16; CELLS] = [0, 1, 4, 5, 16, 17, 20, 21, 64, 65, 68, 69, 80, 81, 84, 85];

/// The sort's key for a point with a non-finite coordinate: after every
/// cell (such points are dark for every light).
const DARK: usize = CELLS * CELLS;

/// One tile's points and normals as structure-of-arrays, padded to whole
/// vectors; the pad repeats a point of the tile, with a zero normal.
pub(crate) struct Tile<F> {
    pub(crate) xyz: [[F; TILE]; 3],
    pub(crate) normal: [[F; TILE]; 3],
    pub(crate) len: usize,
    pub(crate) padded: usize,
    /// For a split tile, the sub-tiles and where each point came from.
    split: Option<Split>,
}

/// The sub-tiles of a split tile.
struct Split {
    /// `from[k]`: the index in the tile's run of the point in slot `k`.
    from: [u16; TILE],
    balls: Balls,
}

/// The bounding balls of a split tile's sub-tiles.
pub(crate) struct Balls {
    /// The centres, structure-of-arrays.
    pub(crate) centres: [[f64; SUBS]; 3],
    pub(crate) radii: [f64; SUBS],
    /// Bit `s` is set if sub-tile `s` holds a finite point.
    pub(crate) live: u32,
}

impl<F: Real> Tile<F> {
    /// The tile of up to [`TILE`] points in their order, padded with its
    /// first finite point (or the origin) and zero normals.
    pub(crate) fn new<P: Xyz<F>>(points: &[P], normals: &[P]) -> Self {
        let mut tile = Self::empty(points);
        for (i, (p, n)) in points.iter().zip(normals).enumerate() {
            tile.set(i, p.xyz(), n.xyz());
        }
        tile.pad(points);
        tile
    }

    /// The tile of up to [`TILE`] points sorted into sub-tiles (see the
    /// module docs); `bounds` holds its finite points.
    pub(crate) fn split<P: Xyz<F>>(points: &[P], normals: &[P], bounds: &Aabb) -> Self {
        let keys = sort_keys(points, bounds);
        // A counting sort: `start[key]` is the first slot of the key's
        // points, which keep their order.
        let mut start = [0u16; DARK + 2];
        for &k in &keys[..points.len()] {
            start[k as usize + 1] += 1;
        }
        for k in 1..start.len() {
            start[k] += start[k - 1];
        }
        let finite = usize::from(start[DARK]);
        let mut tile = Self::empty(points);
        let mut from = [0u16; TILE];
        for (i, (p, n)) in points.iter().zip(normals).enumerate() {
            let slot = &mut start[keys[i] as usize];
            tile.set(usize::from(*slot), p.xyz(), n.xyz());
            from[usize::from(*slot)] = i as u16;
            *slot += 1;
        }
        tile.pad(points);
        let mut balls = Balls {
            centres: [[0.0; SUBS]; 3],
            radii: [0.0; SUBS],
            live: 0,
        };
        for s in 0..finite.div_ceil(SUB) {
            let slots = s * SUB..((s + 1) * SUB).min(finite);
            let (mut lo, mut hi) = ([F::ZERO; 3], [F::ZERO; 3]);
            for c in 0..3 {
                let column = &tile.xyz[c][slots.clone()];
                lo[c] = column
                    .iter()
                    .fold(column[0], |m, &x| if x < m { x } else { m });
                hi[c] = column
                    .iter()
                    .fold(column[0], |m, &x| if x > m { x } else { m });
            }
            let b = Aabb {
                min: lo.map(Real::to_f64),
                max: hi.map(Real::to_f64),
            };
            let (c, r) = b.ball();
            for (axis, &x) in balls.centres.iter_mut().zip(&c) {
                axis[s] = x;
            }
            balls.radii[s] = r;
            balls.live |= 1 << s;
        }
        tile.split = Some(Split { from, balls });
        tile
    }

    fn empty<P: Xyz<F>>(points: &[P]) -> Self {
        Tile {
            xyz: [[F::ZERO; TILE]; 3],
            normal: [[F::ZERO; TILE]; 3],
            len: points.len(),
            padded: points.len().next_multiple_of(MAX_WIDTH),
            split: None,
        }
    }

    fn set(&mut self, slot: usize, p: [F; 3], n: [F; 3]) {
        for c in 0..3 {
            self.xyz[c][slot] = p[c];
            self.normal[c][slot] = n[c];
        }
    }

    fn pad<P: Xyz<F>>(&mut self, points: &[P]) {
        let pad = pad_point(points);
        for (column, &c) in self.xyz.iter_mut().zip(&pad) {
            column[self.len..self.padded].fill(c);
        }
    }

    /// A split tile's sub-tile balls; `None` for a tile that is not split.
    pub(crate) fn balls(&self) -> Option<&Balls> {
        self.split.as_ref().map(|s| &s.balls)
    }

    /// The slots a light shades: for a split tile, from the first to the
    /// last sub-tile set in `mask` (the kernels pass dark vectors over at
    /// little cost, a call costs more); the whole tile for one that is not
    /// split (`mask` 1). Whole vectors, empty for a `mask` of 0.
    pub(crate) fn span(&self, mask: u32) -> Range<usize> {
        if mask == 0 {
            return 0..0;
        }
        let width = if self.split.is_some() {
            SUB
        } else {
            self.padded
        };
        let first = mask.trailing_zeros() as usize;
        let end = 32 - mask.leading_zeros() as usize;
        first * width..(end * width).min(self.padded)
    }

    /// Writes the shaded values of the tile's slots to `out` (the tile's
    /// run), each where its point came from.
    pub(crate) fn write<P: Xyz<F>>(&self, acc: &[[F; TILE]; 3], out: &mut [P]) {
        let value = |k: usize| P::from_xyz([acc[0][k], acc[1][k], acc[2][k]]);
        match &self.split {
            None => {
                for (k, o) in out.iter_mut().enumerate().take(self.len) {
                    *o = value(k);
                }
            }
            Some(s) => {
                for (k, &i) in s.from.iter().enumerate().take(self.len) {
                    out[usize::from(i)] = value(k);
                }
            }
        }
    }
}

/// Each point's key for the sort: its cell of a 16 × 16 grid over the
/// two widest axes of `bounds` in Morton order, or [`DARK`]. (The cells
/// only order the points; the balls come from the points themselves, so
/// rounding here costs nothing but a little compactness.)
fn sort_keys<F: Real, P: Xyz<F>>(points: &[P], bounds: &Aabb) -> [u16; TILE] {
    let extent = [0, 1, 2].map(|c| bounds.max[c] - bounds.min[c]);
    let mut axes = [0, 1, 2];
    axes.sort_by(|&a, &b| extent[b].total_cmp(&extent[a]));
    let [a, b] = [axes[0], axes[1]];
    // Scaled so that the box spans [0, CELLS), in the points' type.
    let scale = |c: usize| {
        let s = if extent[c] > 0.0 {
            (CELLS as f64 - 0.5) / extent[c]
        } else {
            0.0
        };
        (F::from_f64(bounds.min[c]), F::from_f64(s))
    };
    let ((min_a, sa), (min_b, sb)) = (scale(a), scale(b));
    // `as` saturates, and the mask keeps a rounded-up cell in range.
    let cell = |x: F| SPREAD[(x.to_f64() as usize) & (CELLS - 1)];
    let mut keys = [0u16; TILE];
    for (key, p) in keys.iter_mut().zip(points) {
        let p = p.xyz();
        *key = if is_finite(&p) {
            cell((p[a] - min_a) * sa) | cell((p[b] - min_b) * sb) << 1
        } else {
            DARK as u16
        };
    }
    keys
}

/// What a run of points is padded to whole vectors with: its first
/// finite point (or the origin), so that no lane of the pad takes a slow
/// path.
pub(crate) fn pad_point<F: Real, P: Xyz<F>>(points: &[P]) -> [F; 3] {
    points
        .iter()
        .map(|p| p.xyz())
        .find(is_finite)
        .unwrap_or([F::ZERO; 3])
}

pub(crate) fn is_finite<F: Real>(p: &[F; 3]) -> bool {
    p.iter().all(|c| c.to_f64().is_finite())
}
