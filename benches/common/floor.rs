//! Floor points for the scene benches, as plain numbers (so that
//! `bench-compare`, which links two builds of the crate, can use them too).

/// The points of a `side × side` floor `z = 0` with its corner at
/// `(origin, origin)` and `spacing` between points, in tiles of
/// `tile × tile` points, tile after tile, each row by row: `tile == side`
/// is scanline order.
pub fn floor_points(side: usize, tile: usize, origin: f32, spacing: f32) -> Vec<[f32; 3]> {
    let mut points = Vec::with_capacity(side * side);
    for ty in (0..side).step_by(tile) {
        for tx in (0..side).step_by(tile) {
            for y in ty..(ty + tile).min(side) {
                for x in tx..(tx + tile).min(side) {
                    points.push([
                        origin + (x as f32 + 0.5) * spacing,
                        origin + (y as f32 + 0.5) * spacing,
                        0.0,
                    ]);
                }
            }
        }
    }
    points
}
