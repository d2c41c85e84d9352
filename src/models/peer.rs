//! Other renderers' spot lights as one model: a cone shape in the versine
//! `u = 1 − cos θ` and a distance factor, built from each renderer's own
//! parameters by `crate::compat` and evaluated by the spotlight's kernel.
//!
//! Every cone these renderers draw is a function of one clamped ramp
//!
//! ```text
//! s = clamp((u_edge − u) · inv_width, 0, 1)
//! ```
//!
//! (in the versine: `u_edge − u = c − cos(edge)`, so this is their
//! `(c − cO) / (cI − cO)` without ever rounding a cosine), shaped by a
//! [`Shape`]; Mitsuba's ramp is linear in the angle instead, and Godot's
//! is raised to a power. The distance factor is an inverse square (or
//! power), with the floors and range windows each renderer applies.

use super::fade::{FadeKind, FadeModel, FadeParams};
use crate::real::KernelReal;

/// The shape of a renderer's cone, as a function of the ramp `s`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shape {
    /// 1 up to and including `u_edge`, 0 beyond: equal edges.
    Step,
    /// `s²(3 − 2s)`: smoothstep in cosine space (pbrt-v4, Cycles, three.js).
    Smoothstep,
    /// `s²` (glTF, Filament, Bevy, Unreal).
    Square,
    /// `s⁴` (pbrt-v3, LuxCoreRender).
    Quartic,
    /// `s` with the ramp in the angle: `clamp((θ_edge − θ) · inv_width, 0, 1)`,
    /// `u_edge` holding `θ_edge` in radians (Mitsuba).
    Angle,
    /// `1 − max(rim, rim_floor)^exponent` with the rim `1 − s`, computed
    /// as `min(u · inv_width, 1)` (Godot).
    Rim,
}

/// A cone's parameters in `f64`, as a renderer's parameters give them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ConeParams {
    pub(crate) shape: Shape,
    /// The versine where the ramp reaches 0 (the angle, for
    /// [`Shape::Angle`]).
    pub(crate) edge: f64,
    /// `1 / (width of the ramp)`, in the versine (the angle).
    pub(crate) inv_width: f64,
    /// [`Shape::Rim`]'s exponent.
    pub(crate) exponent: f64,
    /// [`Shape::Rim`]'s cap on `s`.
    pub(crate) rim_floor: f64,
    /// Divide by `cos θ` (LuxCoreRender; with [`Shape::Step`] or
    /// [`Shape::Quartic`] only, the shapes the kernels compile it for).
    pub(crate) inverse_cos: bool,
}

impl ConeParams {
    /// A cone of `shape` whose ramp runs from 0 at `edge` with slope
    /// `inv_width`, without the extras.
    pub(crate) fn ramp(shape: Shape, edge: f64, inv_width: f64) -> Self {
        ConeParams {
            shape,
            edge,
            inv_width,
            exponent: 1.0,
            rim_floor: 0.0,
            inverse_cos: false,
        }
    }

    /// The widest lit versine: every point beyond it is dark.
    pub(crate) fn lit_versine(&self) -> f64 {
        match self.shape {
            // The versine of the edge angle, 2 sin²(θ/2).
            Shape::Angle => {
                let half = libm::sin(0.5 * self.edge);
                2.0 * half * half
            }
            _ => self.edge,
        }
    }
}

/// A cone's constants in `F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ConeModel<F> {
    pub(crate) shape: Shape,
    pub(crate) edge: F,
    pub(crate) inv_width: F,
    pub(crate) exponent: F,
    /// `exponent` if it is a small integer (a multiply chain), else 0.
    pub(crate) int_exponent: u32,
    pub(crate) rim_floor: F,
    pub(crate) inverse_cos: bool,
}

/// [`Shape::Rim`]'s integer exponents up to this use a multiply chain.
const MAX_CHAIN_EXPONENT: f64 = 64.0;

impl<F: KernelReal> ConeModel<F> {
    pub(crate) fn new(p: &ConeParams) -> Self {
        let e = p.exponent;
        let integer = (1.0..=MAX_CHAIN_EXPONENT).contains(&e) && libm::trunc(e) == e;
        ConeModel {
            shape: p.shape,
            edge: F::from_f64(p.edge),
            inv_width: F::from_f64(p.inv_width),
            exponent: F::from_f64(p.exponent),
            int_exponent: if integer { e as u32 } else { 0 },
            rim_floor: F::from_f64(p.rim_floor),
            inverse_cos: p.inverse_cos,
        }
    }
}

/// The inverse part of a renderer's distance factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Inverse {
    /// None: the factor is the window alone.
    None,
    /// `1 / max(d², floor)`.
    Square { floor: f64 },
    /// `1 / (d² + 1)` (Unreal).
    SquarePlusOne,
    /// `1 / max(d, floor)`.
    Linear { floor: f64 },
    /// `min(d^(−power), cap)`.
    Power { power: f64, cap: f64 },
}

/// The range window, a function of `x = d² / range²`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Window {
    /// None.
    None,
    /// `max(1 − x², 0)` (glTF).
    Plain,
    /// `max(1 − x², 0)²` (three.js, Filament, Bevy, Unreal, Godot).
    Squared,
}

/// A distance factor's parameters in `f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DistanceParams {
    pub(crate) inverse: Inverse,
    pub(crate) window: Window,
    /// The window's `range`; ignored for [`Window::None`].
    pub(crate) range: f64,
}

impl DistanceParams {
    /// `1 / d²`, no window.
    pub(crate) const INVERSE_SQUARE: DistanceParams = DistanceParams {
        inverse: Inverse::Square { floor: 0.0 },
        window: Window::None,
        range: f64::INFINITY,
    };
}

/// Next to the light every inverse factor is capped here, as POV-Ray's
/// inverse-power fade is: `2^64`, so that it stays finite in `f32`.
pub(crate) const INVERSE_CAP: f64 = 18_446_744_073_709_551_616.0;

/// How the kernel computes the inverse part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum InverseKind {
    None,
    Square,
    SquarePlusOne,
    Linear,
    Power,
}

/// A distance factor's constants in `F`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DistanceModel<F> {
    pub(crate) inverse: InverseKind,
    /// `Square`: the floor of `d²`; `Linear`: of `d`; both at least
    /// `1 / INVERSE_CAP`. `Power`: the cap.
    pub(crate) floor: F,
    /// `Power`: `d^(−power)` as the fade's inverse power computes it.
    pub(crate) power: FadeModel<F>,
    pub(crate) window: Window,
    pub(crate) inv_range2: F,
}

impl<F: KernelReal> DistanceModel<F> {
    /// No distance factor at all (the compat fits' canonical frame, which
    /// needs `std`).
    #[cfg(feature = "std")]
    pub(crate) fn none() -> Self {
        Self::new(&DistanceParams {
            inverse: Inverse::None,
            window: Window::None,
            range: f64::INFINITY,
        })
    }

    pub(crate) fn new(p: &DistanceParams) -> Self {
        let least = 1.0 / INVERSE_CAP;
        let (inverse, floor, power) = match p.inverse {
            Inverse::None => (InverseKind::None, 0.0, 0.0),
            Inverse::Square { floor } => (InverseKind::Square, floor.max(least), 0.0),
            Inverse::SquarePlusOne => (InverseKind::SquarePlusOne, 0.0, 0.0),
            Inverse::Linear { floor } => (InverseKind::Linear, floor.max(least), 0.0),
            Inverse::Power { power, cap } => (InverseKind::Power, cap.min(INVERSE_CAP), power),
        };
        let fade = FadeParams {
            kind: if inverse == InverseKind::Power {
                FadeKind::InversePower
            } else {
                FadeKind::None
            },
            distance: 0.0,
            power,
        };
        let inv_range2 = match p.window {
            Window::None => 0.0,
            _ => 1.0 / (p.range * p.range),
        };
        DistanceModel {
            inverse,
            floor: F::from_f64(floor),
            power: FadeModel::new(&fade),
            window: p.window,
            inv_range2: F::from_f64(inv_range2),
        }
    }
}

/// Everything the kernels need of another renderer's spot light, in `F`:
/// the spotlight's geometry with a renderer's cone and distance factor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PeerSpotModel<F> {
    pub(crate) location: [F; 3],
    /// Unit vector from the location towards `point_at`.
    pub(crate) axis: [F; 3],
    /// As [`SpotModel::lit_sin2`](super::spot::SpotModel::lit_sin2).
    pub(crate) lit_sin2: F,
    /// As [`SpotModel::lit_cos2`](super::spot::SpotModel::lit_cos2).
    pub(crate) lit_cos2: F,
    pub(crate) cone: ConeModel<F>,
    pub(crate) distance: DistanceModel<F>,
    pub(crate) fast: bool,
}

impl<F: KernelReal> PeerSpotModel<F> {
    /// `axis` must be a unit vector; the cone must end by 90° (every
    /// renderer's factor is 0 from there on, where the kernel cuts).
    pub(crate) fn new(
        location: [f64; 3],
        axis: [f64; 3],
        cone: &ConeParams,
        distance: &DistanceParams,
        fast: bool,
    ) -> Self {
        let u = cone.lit_versine();
        // sin² from the versine: u (2 − u), no cancellation.
        let sin2 = (u < 1.0).then_some(u * (2.0 - u));
        let (lit_sin2, lit_cos2) = super::spot::early_out::<F>(sin2);
        PeerSpotModel {
            location: location.map(F::from_f64),
            axis: axis.map(F::from_f64),
            lit_sin2,
            lit_cos2,
            cone: ConeModel::new(cone),
            distance: DistanceModel::new(distance),
            fast,
        }
    }
}
