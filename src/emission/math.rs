//! The elementary functions the emission code calls: the platform's
//! (through `std`) when the crate is built with `std` (glibc's are
//! tuned per CPU), and the portable `libm` crate's without it.
//! Both are faithfully rounded (within an ulp or so), which is all the
//! emission formulas assume; results may differ in the last bit between
//! the two builds.

#[cfg(feature = "std")]
mod imp {
    #[inline]
    pub(crate) fn exp(x: f64) -> f64 {
        x.exp()
    }
    #[inline]
    pub(crate) fn expm1(x: f64) -> f64 {
        x.exp_m1()
    }
    #[inline]
    pub(crate) fn log(x: f64) -> f64 {
        x.ln()
    }
    #[inline]
    pub(crate) fn log1p(x: f64) -> f64 {
        x.ln_1p()
    }
    #[inline]
    pub(crate) fn pow(x: f64, y: f64) -> f64 {
        x.powf(y)
    }
    #[inline]
    pub(crate) fn cbrt(x: f64) -> f64 {
        x.cbrt()
    }
    #[inline]
    pub(crate) fn sincos(x: f64) -> (f64, f64) {
        x.sin_cos()
    }
}

#[cfg(not(feature = "std"))]
mod imp {
    pub(crate) use libm::{cbrt, exp, expm1, log, log1p, pow, sincos};
}

pub(crate) use imp::*;
