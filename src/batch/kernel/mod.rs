//! The kernels, written once for every lane width and both float types.
//!
//! Every light turns a chunk of points into the quantities its model needs
//! (`spot.rs`: the versine of the angle from the axis; `cylinder.rs`: the
//! distance from the axis over the falloff; `point.rs`: nothing but the
//! distance), evaluates the shared profile `(1 − u)^t · band(u)` of this
//! file, and multiplies by the distance fade (`fade.rs`). `cos.rs` runs the
//! profile on given cosines. What a light does not need is compiled out:
//! each combination of band, power and tier is its own monomorphised loop,
//! picked once per call by [`dispatch`].
//!
//! The loop over a batch is written once, here ([`run_points`]): whole
//! vectors of points, a padded tail, and the lanes a light flags as outside
//! its fast path redone one by one on that light's robust path. A light
//! plugs into it by implementing [`Chunk`] (one chunk of points) and
//! [`LightKernel`] (which shape its chunks are monomorphised for).
#![forbid(unsafe_code)]

mod cos;
mod cylinder;
mod direct;
mod fade;
mod peer;
mod point;
mod spot;

pub(crate) use cos::{cos_scalar, CosBatch};
#[cfg(feature = "std")]
pub(crate) use direct::Accumulate;
pub(crate) use direct::{direction, Towards};

use super::lanes::powi_chain;
use super::lanes::Lanes;
use super::{BatchReal, Kernel, LaneJob};
use crate::curves::pow::{
    angle_from_versine, exp2_nonpositive, log2_parts, pow_one_minus, pow_one_minus_near,
};
use crate::models::peer::{ConeModel, Shape};
use crate::models::profile::{Band, Power, Profile};
use crate::real::Real;

pub(crate) const BAND_NONE: u8 = 0;
pub(crate) const BAND_HARD: u8 = 1;
pub(crate) const BAND_SMOOTH: u8 = 2;
pub(crate) const POWER_NONE: u8 = 0;
pub(crate) const POWER_INT: u8 = 1;
pub(crate) const POWER_REAL: u8 = 2;
pub(crate) const POWER_REAL_NEAR: u8 = 3;
// Other renderers' cones (`models/peer.rs`): these bands only ever meet
// `POWER_NONE` or `POWER_INVERSE`, and only in `dispatch_cone`.
pub(crate) const BAND_SQUARE: u8 = 3;
pub(crate) const BAND_QUARTIC: u8 = 4;
pub(crate) const BAND_ANGLE: u8 = 5;
pub(crate) const BAND_RIM: u8 = 6;
/// `1 / cos θ` in place of a power (LuxCoreRender).
pub(crate) const POWER_INVERSE: u8 = 4;

/// The widest vector any kernel uses, in elements (AVX-512, `f32`).
pub(crate) const MAX_WIDTH: usize = 16;

/// A computation that is generic over the profile's shape; [`dispatch`]
/// calls it with the shape as constants, so each shape gets its own code.
pub(crate) trait WithProfile {
    type Output;
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) -> Self::Output;
}

/// Runs `job` monomorphised for this band, power and tier.
#[inline(always)]
pub(crate) fn dispatch<W: WithProfile>(band: Band, power: Power, fast: bool, job: W) -> W::Output {
    match band {
        Band::None => by_power::<W, BAND_NONE>(power, fast, job),
        Band::Hard => by_power::<W, BAND_HARD>(power, fast, job),
        Band::Smooth => by_power::<W, BAND_SMOOTH>(power, fast, job),
    }
}

#[inline(always)]
fn by_power<W: WithProfile, const BAND: u8>(power: Power, fast: bool, job: W) -> W::Output {
    match power {
        Power::None => by_tier::<W, BAND, POWER_NONE>(fast, job),
        Power::Int(_) => by_tier::<W, BAND, POWER_INT>(fast, job),
        Power::Real => by_tier::<W, BAND, POWER_REAL>(fast, job),
        Power::RealNear => by_tier::<W, BAND, POWER_REAL_NEAR>(fast, job),
    }
}

/// Runs `job` monomorphised for the tier, with the band and power given
/// (lights without a profile pass none of either).
#[inline(always)]
pub(crate) fn by_tier<W: WithProfile, const BAND: u8, const POWER: u8>(
    fast: bool,
    job: W,
) -> W::Output {
    if fast {
        job.run::<BAND, POWER, true>()
    } else {
        job.run::<BAND, POWER, false>()
    }
}

/// Runs `job` monomorphised for another renderer's cone shape and tier
/// (POV-Ray's lights go through [`dispatch`]).
#[inline(always)]
pub(crate) fn dispatch_cone<W: WithProfile>(
    cone: &ConeModel<impl Real>,
    fast: bool,
    job: W,
) -> W::Output {
    // Only the shapes LuxCore's cone takes (a step or the quartic) are
    // compiled with its 1 / cos θ: no other renderer divides by it.
    debug_assert!(!cone.inverse_cos || matches!(cone.shape, Shape::Step | Shape::Quartic));
    match cone.shape {
        Shape::Step => by_cosine::<W, BAND_HARD>(cone.inverse_cos, fast, job),
        Shape::Quartic => by_cosine::<W, BAND_QUARTIC>(cone.inverse_cos, fast, job),
        Shape::Smoothstep => by_tier::<W, BAND_SMOOTH, POWER_NONE>(fast, job),
        Shape::Square => by_tier::<W, BAND_SQUARE, POWER_NONE>(fast, job),
        Shape::Angle => by_tier::<W, BAND_ANGLE, POWER_NONE>(fast, job),
        Shape::Rim => by_tier::<W, BAND_RIM, POWER_NONE>(fast, job),
    }
}

#[inline(always)]
fn by_cosine<W: WithProfile, const BAND: u8>(inverse_cos: bool, fast: bool, job: W) -> W::Output {
    if inverse_cos {
        by_tier::<W, BAND, POWER_INVERSE>(fast, job)
    } else {
        by_tier::<W, BAND, POWER_NONE>(fast, job)
    }
}

/// A profile's constants, broadcast to every lane once per call.
#[derive(Clone, Copy)]
pub(crate) struct ProfileLanes<V> {
    u_edge: V,
    inv_width: V,
    tightness: V,
    int_u_max: V,
    /// [`BAND_RIM`]'s floor on the rim.
    rim_floor: V,
    int_power: u32,
}

impl<V: Lanes> ProfileLanes<V> {
    #[inline(always)]
    pub(crate) fn new(p: &Profile<V::Real>) -> Self {
        ProfileLanes {
            u_edge: V::splat(p.u_edge),
            inv_width: V::splat(p.inv_width),
            tightness: V::splat(p.tightness),
            int_u_max: V::splat(p.int_u_max),
            rim_floor: V::splat(V::Real::ZERO),
            int_power: match p.power {
                Power::Int(n) => n,
                _ => 0,
            },
        }
    }

    /// Another renderer's cone: its edge and ramp in the band's place, and
    /// [`BAND_RIM`]'s exponent in the tightness's.
    #[inline(always)]
    pub(crate) fn cone(c: &ConeModel<V::Real>) -> Self {
        ProfileLanes {
            u_edge: V::splat(c.edge),
            inv_width: V::splat(c.inv_width),
            tightness: V::splat(c.exponent),
            int_u_max: V::splat(V::Real::ONE),
            rim_floor: V::splat(c.rim_floor),
            int_power: c.int_exponent,
        }
    }
}

/// `(1 − u)^t · band(u)` for `u >= 0`, at tier `FAST`.
#[inline(always)]
pub(crate) fn shade<V: Lanes, const BAND: u8, const POWER: u8, const FAST: bool>(
    p: &ProfileLanes<V>,
    u: V,
) -> V {
    let zero = V::splat(V::Real::ZERO);
    let one = V::splat(V::Real::ONE);
    // The ramp in [0, 1] (NaN goes to 0).
    let ramp = |from: V| ((p.u_edge - from) * p.inv_width).max(zero).min(one);
    let band = match BAND {
        BAND_HARD => V::select(u.le(p.u_edge), one, zero),
        BAND_SMOOTH => {
            // POV-Ray's cubic s²(3 − 2s).
            let s = ramp(u);
            let three = V::splat(V::Real::from_f64(3.0));
            s * s * (three - (s + s))
        }
        BAND_SQUARE => {
            let s = ramp(u);
            s * s
        }
        BAND_QUARTIC => {
            let s = ramp(u);
            let s2 = s * s;
            s2 * s2
        }
        BAND_ANGLE => ramp(angle_from_versine::<V, FAST>(u)),
        BAND_RIM => {
            // 1 − rim^k with the rim u / u_edge (that is 1 − s, without
            // its cancellation near the axis) floored as Godot floors it; a
            // multiply chain for an integer k (Godot's default is 1), else
            // 2^(k·e + k·log2 m): the rounding of k·e costs at most
            // x·|ln x|·2^-24 < 2^-25 absolute in x = rim^k.
            let rim = (u * p.inv_width).min(one).max(p.rim_floor);
            let power = if p.int_power != 0 {
                powi_chain(rim, p.int_power)
            } else {
                let (e, log2_m) = log2_parts::<V, FAST>(rim);
                exp2_nonpositive::<V, FAST>(p.tightness * e + p.tightness * log2_m)
            };
            one - power
        }
        _ => one,
    };
    let power = match POWER {
        POWER_INT => {
            let within = u.le(p.int_u_max);
            let chain = u.min(p.int_u_max).pow_one_minus_int(p.int_power);
            V::select(within, chain, zero)
        }
        POWER_REAL => pow_one_minus::<V, FAST>(u.min(one), p.tightness),
        POWER_REAL_NEAR => pow_one_minus_near::<V, FAST>(u, p.tightness),
        // POWER_INVERSE: the spotlight's kernel divides by cos θ itself,
        // from k / |d| (1 − u would cancel next to 90°).
        _ => one,
    };
    if BAND == BAND_NONE {
        power
    } else if POWER == POWER_NONE {
        band
    } else {
        power * band
    }
}

/// Where a chunk of offsets `d` lies along a light's unit axis `a`.
#[derive(Clone, Copy)]
pub(crate) struct AxialGeometry<V: Lanes> {
    /// `d · a`: the distance along the axis.
    pub(crate) k: V,
    /// `|d|²`.
    pub(crate) dist2: V,
    /// The lanes whose `|d|²` is in the light's safe range.
    pub(crate) safe: V::Mask,
    /// The other lanes, as bits: the robust path redoes them.
    pub(crate) slow: u64,
}

// Deliberately unfused, on every kernel: the scalar path runs on baseline
// x86-64, which has no FMA, and a light's scalar and batch results must
// round alike. A one-ulp difference here would put a point right at a
// hard edge on different sides of it.

/// The chunk's [`AxialGeometry`]; `min_dist2..=max_dist2` is the range of
/// squared distances the light's fast path takes.
#[inline(always)]
pub(crate) fn axial_geometry<V: Lanes>(
    [ax, ay, az]: [V; 3],
    [dx, dy, dz]: [V; 3],
    min_dist2: V,
    max_dist2: V,
) -> AxialGeometry<V> {
    let all_lanes = u64::MAX >> (64 - V::WIDTH);
    let k = dx * ax + dy * ay + dz * az;
    let dist2 = dx * dx + dy * dy + dz * dz;
    let safe = V::and(min_dist2.le(dist2), dist2.le(max_dist2));
    AxialGeometry {
        k,
        dist2,
        safe,
        slow: V::bitmask(safe) ^ all_lanes,
    }
}

/// `|d × a|²`: the squared distance of offsets `d` from the axis line
/// (unfused, as [`axial_geometry`]). Computed apart, so that a chunk
/// already known to be dark never computes it.
#[inline(always)]
pub(crate) fn perpendicular2<V: Lanes>([ax, ay, az]: [V; 3], [dx, dy, dz]: [V; 3]) -> V {
    let cx = dy * az - dz * ay;
    let cy = dz * ax - dx * az;
    let cz = dx * ay - dy * ax;
    cx * cx + cy * cy + cz * cz
}

// --- the batch engine --------------------------------------------------------

/// One light's evaluation of a chunk of `V::WIDTH` points, with everything
/// that depends only on the light broadcast once per call.
pub(crate) trait Chunk<V: Lanes> {
    /// The light's location in every lane: points become offsets from it.
    fn origin(&self) -> [V; 3];
    /// The attenuation at offsets `d` from the origin, and the bits of the
    /// lanes outside the fast path's range (bit `j` for lane `j`), which
    /// [`robust`](Self::robust) must redo.
    fn at_offsets(&self, d: [V; 3]) -> (V, u64);
    /// The attenuation at `point`, for any input: exactly 0 at the light's
    /// location and for non-finite points, never NaN.
    fn robust(&self, point: [f64; 3]) -> f64;
}

/// A light model (in `Self::Real`) as the batch engine sees it.
pub(crate) trait LightKernel {
    /// The float type the light evaluates in.
    type Real: BatchReal;
    /// The same light in `f64`, for the robust path.
    type Exact;
    /// Runs `job` monomorphised for this light's shape (band, power, tier).
    fn dispatch<W: WithProfile>(&self, job: W) -> W::Output;
    /// The chunk evaluator for lanes `V` and one shape.
    fn chunk<'a, V: Lanes<Real = Self::Real>, const BAND: u8, const POWER: u8, const FAST: bool>(
        &'a self,
        exact: &'a Self::Exact,
    ) -> impl Chunk<V>;
}

/// Implements [`LightKernel`] for a light model `$Model<F>`, with a chunk
/// evaluator that holds the model's constants broadcast to lanes
/// (`$Lanes<V>`, built by `$Lanes::new(&model)` and holding the
/// `location`) and the `f64` model for the robust path. The three
/// expressions may use the shape's constants `V`, `BAND`, `POWER` and
/// `FAST`: `at_offsets` evaluates a chunk of offsets `d` with `lanes`,
/// `robust` one point with `exact`, and `dispatch` runs `job` for the
/// `model`'s shape.
macro_rules! light_kernel {
    (
        $Model:ident, $Lanes:ident;
        at_offsets |$lanes:ident, $d:ident| $at_offsets:expr;
        robust |$exact:ident, $point:ident| $robust:expr;
        dispatch |$model:ident, $job:ident| $dispatch:expr;
    ) => {
        /// The chunk evaluator for one shape.
        struct ShapedChunk<'a, V, const BAND: u8, const POWER: u8, const FAST: bool> {
            lanes: $Lanes<V>,
            exact: &'a $Model<f64>,
        }

        impl<V: Lanes, const BAND: u8, const POWER: u8, const FAST: bool>
            $crate::batch::kernel::Chunk<V> for ShapedChunk<'_, V, BAND, POWER, FAST>
        {
            #[inline(always)]
            fn origin(&self) -> [V; 3] {
                self.lanes.location
            }
            #[inline(always)]
            fn at_offsets(&self, $d: [V; 3]) -> (V, u64) {
                let $lanes = &self.lanes;
                $at_offsets
            }
            #[inline(always)]
            fn robust(&self, $point: [f64; 3]) -> f64 {
                let $exact = self.exact;
                $robust
            }
        }

        impl<F: $crate::batch::BatchReal> $crate::batch::kernel::LightKernel for $Model<F> {
            type Real = F;
            type Exact = $Model<f64>;
            #[inline(always)]
            fn dispatch<W: WithProfile>(&self, $job: W) -> W::Output {
                let $model = self;
                $dispatch
            }
            #[inline(always)]
            fn chunk<'a, V: Lanes<Real = F>, const BAND: u8, const POWER: u8, const FAST: bool>(
                &'a self,
                exact: &'a $Model<f64>,
            ) -> impl $crate::batch::kernel::Chunk<V> {
                ShapedChunk::<V, BAND, POWER, FAST> {
                    lanes: $Lanes::new(self),
                    exact,
                }
            }
        }
    };
}
use light_kernel;

/// The attenuation at one point, through the one-lane kernel, or the
/// robust path where that flags the point.
#[inline]
pub(crate) fn intensity_at<M: LightKernel>(
    model: &M,
    exact: &M::Exact,
    point: [M::Real; 3],
) -> M::Real {
    model.dispatch(OnePoint {
        model,
        exact,
        point,
    })
}

/// The attenuation at structure-of-arrays points, on `kernel` (which the
/// light checked to be supported when it was built). The slices must have
/// the same length.
///
/// The shape is chosen before the lane type, so that each light, shape
/// and instruction set is a function of its own (the instruction set's
/// entry point, `run_f32_here` and so on, is generic over the job): chosen
/// after, every shape of a light was inlined into one function per
/// instruction set, up to 550 KB of machine code that LLVM optimised on
/// one core, which made the library's release build take minutes.
pub(crate) fn intensity_soa<M: LightKernel>(
    kernel: Kernel,
    model: &M,
    exact: &M::Exact,
    xs: &[M::Real],
    ys: &[M::Real],
    zs: &[M::Real],
    out: &mut [M::Real],
) {
    model.dispatch(PointsJob {
        kernel,
        model,
        exact,
        xs,
        ys,
        zs,
        out,
    });
}

/// A batch call, before the shape is chosen.
struct PointsJob<'a, M: LightKernel> {
    kernel: Kernel,
    model: &'a M,
    exact: &'a M::Exact,
    xs: &'a [M::Real],
    ys: &'a [M::Real],
    zs: &'a [M::Real],
    out: &'a mut [M::Real],
}

impl<M: LightKernel> WithProfile for PointsJob<'_, M> {
    type Output = ();
    #[inline(always)]
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) {
        <M::Real as BatchReal>::run_on(
            self.kernel,
            ShapedPoints::<M, BAND, POWER, FAST> { job: self },
        );
    }
}

/// A batch call with its shape, before the lane type is chosen.
struct ShapedPoints<'a, M: LightKernel, const BAND: u8, const POWER: u8, const FAST: bool> {
    job: PointsJob<'a, M>,
}

impl<M: LightKernel, const BAND: u8, const POWER: u8, const FAST: bool> LaneJob<M::Real>
    for ShapedPoints<'_, M, BAND, POWER, FAST>
{
    #[inline(always)]
    fn run<V: Lanes<Real = M::Real>>(self) {
        let PointsJob {
            model,
            exact,
            xs,
            ys,
            zs,
            out,
            ..
        } = self.job;
        run_points(&model.chunk::<V, BAND, POWER, FAST>(exact), xs, ys, zs, out);
    }
}

/// One point, before the shape is chosen.
struct OnePoint<'a, M: LightKernel> {
    model: &'a M,
    exact: &'a M::Exact,
    point: [M::Real; 3],
}

impl<M: LightKernel> WithProfile for OnePoint<'_, M> {
    type Output = M::Real;
    #[inline(always)]
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) -> M::Real {
        let chunk = self.model.chunk::<M::Real, BAND, POWER, FAST>(self.exact);
        let [lx, ly, lz] = chunk.origin();
        let [x, y, z] = self.point;
        match chunk.at_offsets([x - lx, y - ly, z - lz]) {
            (a, 0) => a,
            _ => M::Real::from_f64(chunk.robust(self.point.map(Real::to_f64))),
        }
    }
}

/// The loop every light's batch runs: whole vectors, then the tail padded
/// to a whole vector, each followed by the robust path for flagged lanes.
#[inline(always)]
fn run_points<V: Lanes, C: Chunk<V>>(
    chunk: &C,
    xs: &[V::Real],
    ys: &[V::Real],
    zs: &[V::Real],
    out: &mut [V::Real],
) {
    let [lx, ly, lz] = chunk.origin();
    let w = V::WIDTH;
    let n = out.len();
    let full = n - n % w;

    let mut i = 0;
    while i < full {
        let d = [
            V::load(&xs[i..]) - lx,
            V::load(&ys[i..]) - ly,
            V::load(&zs[i..]) - lz,
        ];
        let (a, slow) = chunk.at_offsets(d);
        a.store(&mut out[i..]);
        if slow != 0 {
            redo_slow_lanes(&|p| chunk.robust(p), slow, i, [xs, ys, zs], out);
        }
        i += w;
    }
    if full < n {
        // The tail, padded to a whole vector with copies of its first
        // point so that no lane ever sees uninitialised-looking data.
        let rest = n - full;
        let pad = |src: &[V::Real]| {
            let mut buf = [src[full]; MAX_WIDTH];
            buf[..rest].copy_from_slice(&src[full..]);
            buf
        };
        let (bx, by, bz) = (pad(xs), pad(ys), pad(zs));
        let d = [V::load(&bx) - lx, V::load(&by) - ly, V::load(&bz) - lz];
        let (a, slow) = chunk.at_offsets(d);
        let mut bo = [V::Real::ZERO; MAX_WIDTH];
        a.store(&mut bo);
        out[full..].copy_from_slice(&bo[..rest]);
        let slow = slow & (u64::MAX >> (64 - rest));
        if slow != 0 {
            redo_slow_lanes(&|p| chunk.robust(p), slow, full, [xs, ys, zs], out);
        }
    }
}

/// Recomputes the lanes flagged in `slow` (bit `j` is point `start + j`)
/// on the robust path.
///
/// Kept out of the loop's code: inlined, the `f64` robust path's register
/// needs made the loop spill the light's constants to the stack, about 8
/// instructions per AVX2 chunk (measured with valgrind on the spotlight's
/// batch). Only `f64` scalar code runs here, so it needs no target
/// features; and it takes the robust path as a `dyn` call, so that it is
/// compiled once per float type rather than once per kernel and shape
/// (this path is cold: one indirect call per flagged point is nothing).
#[cold]
#[inline(never)]
fn redo_slow_lanes<F: Real>(
    robust: &dyn Fn([f64; 3]) -> f64,
    mut slow: u64,
    start: usize,
    [xs, ys, zs]: [&[F]; 3],
    out: &mut [F],
) {
    while slow != 0 {
        let j = start + slow.trailing_zeros() as usize;
        let p = [xs[j].to_f64(), ys[j].to_f64(), zs[j].to_f64()];
        out[j] = F::from_f64(robust(p));
        slow &= slow - 1;
    }
}
