//! The one error type: every way a light's parameters or a call's slices
//! can be wrong.
#![forbid(unsafe_code)]

use core::fmt;

use crate::batch::Kernel;

/// Why a light could not be built, or a batch call could not run.
///
/// Every variant names the parameter and carries the offending value, and
/// `Display` says both:
///
/// ```
/// use spotlight::{glam::Vec3, Error, SpotLight};
/// let err = SpotLight::new(Vec3::ZERO, Vec3::Z, 30.0, f32::NAN, 0.0).unwrap_err();
/// assert_eq!(err, Error::NonFinite { parameter: "falloff", value: f64::NAN });
/// assert_eq!(err.to_string(), "falloff must be finite, got NaN");
/// ```
///
/// (`Error` compares NaN values as equal to each other, so that errors can
/// be matched in tests.)
#[derive(Clone, Copy, Debug)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is NaN or infinite. For vectors, `parameter` names the
    /// component, such as `"location.y"`.
    NonFinite {
        /// The parameter's name.
        parameter: &'static str,
        /// Its value.
        value: f64,
    },
    /// A parameter that must be at least 0 is negative (`tightness`, or a
    /// fade's `fade_distance` or `fade_power`).
    Negative {
        /// The parameter's name.
        parameter: &'static str,
        /// Its value.
        value: f64,
    },
    /// A parameter that must be above 0 is not (a cylinder's `falloff`).
    NotPositive {
        /// The parameter's name.
        parameter: &'static str,
        /// Its value.
        value: f64,
    },
    /// `point_at` equals `location`, so the light has no axis. (POV-Ray
    /// silently renders such a light as black.)
    NoAxis {
        /// The shared position, `[x, y, z]`.
        point: [f64; 3],
    },
    /// Slices passed to a batch call differ in length; `out` is untouched.
    LengthMismatch {
        /// The slice whose length differs from the first input's.
        parameter: &'static str,
        /// The first input slice's length.
        expected: usize,
        /// This slice's length.
        found: usize,
    },
    /// The requested kernel cannot run on this CPU (or was not compiled
    /// for this target).
    UnsupportedKernel {
        /// The kernel asked for.
        kernel: Kernel,
    },
    /// A parameter lies outside the range it must be in (a light set's
    /// `cutoff`, which must be in `[0, 1)`).
    OutOfRange {
        /// The parameter's name.
        parameter: &'static str,
        /// Its value.
        value: f64,
        /// The range it must be in, as text (`"[0, 1)"`).
        range: &'static str,
    },
    /// A box's `min` corner is above its `max` corner along an axis.
    InvertedBox {
        /// The axis: `"x"`, `"y"` or `"z"`.
        axis: &'static str,
        /// `min` along that axis.
        min: f64,
        /// `max` along that axis.
        max: f64,
    },
    /// A light set is full: it holds `u32::MAX` lights, the most a
    /// [`LightId`](crate::LightId) can name.
    TooManyLights,
    /// A light a set cannot take: a `parallel` spot or point light (or an
    /// area light of one), whose reach and many-light bounds are not
    /// built yet. Shade it beside the set, with its own methods.
    Unsupported {
        /// The parameter: `"parallel"`.
        parameter: &'static str,
        /// What cannot take it: `"LightSet"` or `"DLightSet"`.
        by: &'static str,
    },
}

impl PartialEq for Error {
    fn eq(&self, other: &Self) -> bool {
        // Bitwise on the float payloads, so that NaN == NaN here.
        use Error::*;
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        match (self, other) {
            (
                NonFinite {
                    parameter: p,
                    value: v,
                },
                NonFinite {
                    parameter: q,
                    value: w,
                },
            )
            | (
                Negative {
                    parameter: p,
                    value: v,
                },
                Negative {
                    parameter: q,
                    value: w,
                },
            )
            | (
                NotPositive {
                    parameter: p,
                    value: v,
                },
                NotPositive {
                    parameter: q,
                    value: w,
                },
            ) => p == q && same(*v, *w),
            (NoAxis { point: a }, NoAxis { point: b }) => {
                a.iter().zip(b).all(|(x, y)| same(*x, *y))
            }
            (
                LengthMismatch {
                    parameter: p,
                    expected: e,
                    found: f,
                },
                LengthMismatch {
                    parameter: q,
                    expected: g,
                    found: h,
                },
            ) => p == q && e == g && f == h,
            (UnsupportedKernel { kernel: a }, UnsupportedKernel { kernel: b }) => a == b,
            (
                OutOfRange {
                    parameter: p,
                    value: v,
                    range: r,
                },
                OutOfRange {
                    parameter: q,
                    value: w,
                    range: s,
                },
            ) => p == q && same(*v, *w) && r == s,
            (
                InvertedBox {
                    axis: a,
                    min: m,
                    max: n,
                },
                InvertedBox {
                    axis: b,
                    min: o,
                    max: p,
                },
            ) => a == b && same(*m, *o) && same(*n, *p),
            (TooManyLights, TooManyLights) => true,
            (
                Unsupported {
                    parameter: p,
                    by: b,
                },
                Unsupported {
                    parameter: q,
                    by: c,
                },
            ) => p == q && b == c,
            _ => false,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NonFinite { parameter, value } => {
                write!(f, "{parameter} must be finite, got {value}")
            }
            Error::Negative { parameter, value } => {
                write!(f, "{parameter} must be >= 0, got {value}")
            }
            Error::NotPositive { parameter, value } => {
                write!(f, "{parameter} must be > 0, got {value}")
            }
            Error::NoAxis { point: [x, y, z] } => write!(
                f,
                "point_at equals location ({x}, {y}, {z}): the light has no direction"
            ),
            Error::LengthMismatch {
                parameter,
                expected,
                found,
            } => write!(
                f,
                "{parameter} has {found} elements, expected {expected} (the first input's length)"
            ),
            Error::UnsupportedKernel { kernel } => {
                write!(f, "kernel {kernel:?} is not supported on this CPU")
            }
            Error::OutOfRange {
                parameter,
                value,
                range,
            } => write!(f, "{parameter} must be in {range}, got {value}"),
            Error::InvertedBox { axis, min, max } => {
                write!(f, "box min.{axis} = {min} is above max.{axis} = {max}")
            }
            Error::TooManyLights => write!(f, "the light set is full ({} lights)", u32::MAX),
            Error::Unsupported { parameter, by } => {
                write!(f, "{by} does not take lights with {parameter} yet")
            }
        }
    }
}

impl core::error::Error for Error {}

/// `parameter` if `value` is finite.
pub(crate) fn finite(parameter: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite { parameter, value })
    }
}

/// `parameter` if `value` is finite and not negative.
pub(crate) fn non_negative(parameter: &'static str, value: f64) -> Result<f64, Error> {
    let value = finite(parameter, value)?;
    if value < 0.0 {
        Err(Error::Negative { parameter, value })
    } else {
        Ok(value)
    }
}

/// Checks that every input slice is as long as the first and as `out`.
pub(crate) fn same_lengths(first: usize, others: &[(&'static str, usize)]) -> Result<(), Error> {
    match others.iter().find(|(_, len)| *len != first) {
        Some(&(parameter, found)) => Err(Error::LengthMismatch {
            parameter,
            expected: first,
            found,
        }),
        None => Ok(()),
    }
}

/// Checks a structure-of-arrays batch call's slices: `ys`, `zs` and `out`
/// as long as `xs`.
pub(crate) fn batch_lengths<T>(xs: &[T], ys: &[T], zs: &[T], out: &[T]) -> Result<(), Error> {
    same_lengths(
        xs.len(),
        &[("ys", ys.len()), ("zs", zs.len()), ("out", out.len())],
    )
}
