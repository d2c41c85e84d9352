//! Small numerical tools the emission formulas share, in `f64`.

use super::math;

/// `x^t` from `ln x`: `exp(t · ln x)`, with `x^0 = 1` even at `x = 0`
/// (where `0 · ln 0` would be NaN).
#[inline]
pub(crate) fn pow_ln(ln_x: f64, t: f64) -> f64 {
    if t == 0.0 {
        1.0
    } else {
        math::exp(t * ln_x)
    }
}

/// `1 − x^t` from `ln x`, without cancellation when `x^t` is near 1:
/// `−expm1(t · ln x)`; 0 for `t = 0`.
#[inline]
pub(crate) fn one_minus_pow_ln(ln_x: f64, t: f64) -> f64 {
    if t == 0.0 {
        0.0
    } else {
        -math::expm1(t * ln_x)
    }
}

/// `ln(1 + y) − y`, for `y >= −1`, with full relative precision near 0
/// (where the difference cancels): from `s = y / (2 + y)`,
/// `ln(1 + y) = 2·atanh(s)`, so `ln(1 + y) − y = −y²/(2 + y) + 2(s³/3 + s⁵/5 + …)`,
/// every term of one sign. Used for `|s| <= 1/4` (`−0.4 <= y <= 2/3`);
/// beyond, the plain difference cancels by less than a factor of 5.
pub(crate) fn log1pmx(y: f64) -> f64 {
    if !(-0.4..=2.0 / 3.0).contains(&y) {
        return math::log1p(y) - y;
    }
    let s = y / (2.0 + y);
    let s2 = s * s;
    // 2 Σ_{k>=1} s^(2k+1)/(2k+1): |s| <= 1/4, so term k is below
    // 16^-k / (2k+1) of s; 14 terms reach 2^-56 of the first.
    let mut power = s * s2;
    let mut tail = 0.0;
    let mut k = 1.0;
    while k < 60.0 {
        let term = power / (2.0 * k + 1.0);
        tail += term;
        if libm::fabs(term) <= libm::fabs(tail) * 1.4e-17 {
            break;
        }
        power *= s2;
        k += 1.0;
    }
    -y * y / (2.0 + y) + 2.0 * tail
}

/// The most terms [`binomial_series`] sums: where this crate uses it the
/// terms fall at least like `0.75^k` (or end, for an integer exponent),
/// and fall below `2^-56` of the sum long before this.
pub(crate) const SERIES_TERMS: usize = 400;

/// `1/(k + 1)` for every term of [`binomial_series`], so that a term costs
/// no division.
static RECIPROCALS: [f64; SERIES_TERMS] = {
    let mut table = [0.0; SERIES_TERMS];
    let mut k = 0;
    while k < SERIES_TERMS {
        table[k] = 1.0 / (k as f64 + 1.0);
        k += 1;
    }
    table
};

/// `Σ_k C(n, k) y^k · bracket(k)`: the binomial series of `(1 + y)^n`,
/// term by term against the integrals `bracket(k)` of the other factor,
/// with the coefficients by their recurrence
/// `C(n, k+1) y^(k+1) = C(n, k) y^k · y (n − k)/(k + 1)`, summed with
/// compensation until a term falls below `2^-56` of the sum or the
/// coefficients vanish (an integer `n`), at most [`SERIES_TERMS`] terms.
/// The masses of the spot's band and of the cylinder's band are such
/// series; each caller decides where it converges fast enough.
pub(crate) fn binomial_series(y: f64, n: f64, bracket: impl Fn(usize) -> f64) -> f64 {
    let mut sum = Sum::default();
    let mut coefficient = 1.0;
    for (k, reciprocal) in RECIPROCALS.iter().enumerate() {
        let term = coefficient * bracket(k);
        sum.add(term);
        coefficient *= y * (n - k as f64) * reciprocal;
        if coefficient == 0.0 || libm::fabs(term) <= 1.4e-17 * libm::fabs(sum.value()) {
            break;
        }
    }
    sum.value()
}

/// A compensated (Neumaier) running sum: the rounding of every addition
/// is kept and added back at the end, so a sum of terms of mixed signs is
/// as good as its largest partial sums allow, not worse by the number of
/// terms.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Sum {
    sum: f64,
    compensation: f64,
}

impl Sum {
    #[inline]
    pub(crate) fn add(&mut self, x: f64) {
        let t = self.sum + x;
        if libm::fabs(self.sum) >= libm::fabs(x) {
            self.compensation += (self.sum - t) + x;
        } else {
            self.compensation += (x - t) + self.sum;
        }
        self.sum = t;
    }

    #[inline]
    pub(crate) fn value(&self) -> f64 {
        self.sum + self.compensation
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log1pmx_matches_the_plain_difference_away_from_zero() {
        for y in [-0.9, -0.5, 0.3, 1.5, 3.0] {
            let plain = math::log1p(y) - y;
            assert!((log1pmx(y) - plain).abs() <= 1e-15 * plain.abs(), "{y}");
        }
    }

    #[test]
    fn log1pmx_keeps_relative_precision_near_zero() {
        // ln(1 + y) − y = −y²/2 + y³/3 − …
        for y in [1e-9, -1e-9, 1e-5] {
            let series = -y * y / 2.0 + y * y * y / 3.0 - y * y * y * y / 4.0;
            assert!((log1pmx(y) - series).abs() <= 1e-15 * series.abs(), "{y}");
        }
    }

    #[test]
    fn binomial_series_sums_a_power() {
        // (1 + y)^n with every bracket 1, for integer and real n.
        for (y, n) in [(-0.3, 5.0), (0.2, 7.3), (-0.7, 0.5)] {
            let want = libm::pow(1.0 + y, n);
            let got = binomial_series(y, n, |_| 1.0);
            assert!(
                (got - want).abs() <= 8.0 * f64::EPSILON * want,
                "{y} {n}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn compensated_sum_recovers_what_plain_addition_loses() {
        let mut s = Sum::default();
        for x in [1.0, 1e-17, -1.0, 1e-17] {
            s.add(x);
        }
        assert_eq!(s.value(), 2e-17);
    }
}
