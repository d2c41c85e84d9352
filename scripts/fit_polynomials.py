#!/usr/bin/env python3
"""Fit near-minimax polynomials for `exp2`, `log2` and `asin` and generate
`src/curves/coefficients.rs` (the CPU tables) and `src/shaders/polynomials.wgsl`
(the GPU's exp2/log2 polynomials, part of `spotlight::shader::WGSL`).

Method
------
A real Remez exchange algorithm on the weighted (relative) error, carried out
in high precision with mpmath (mp.dps = 50):

* EXP2: p(r) = 1 + sum_{k=1..n} c_k r^k  ~  2^r  on [-1/2, 1/2].
  c_0 is fixed to exactly 1, so the relative error
  e(r) = (p(r) - 2^r) / 2^r vanishes at r = 0. The free coefficients
  c_1..c_n are fitted by Remez on e(r) (basis r^k, k >= 1; target 2^r - 1;
  weight 2^-r); the n + 1 reference points never contain r = 0, where e is
  identically zero.
* LOG2 (atanh form): g(z) = sum_{k=0..n} c_k z^k
  ~  2 atanh(sqrt z) / (sqrt z ln 2)  on [0, (3 - 2 sqrt 2)^2],
  Remez on the relative error (basis z^k, weight 1/g).
* LOG2 (direct form): q(v) = sum_{k=0..n} c_k v^k  ~  -log2(1 - v) / v
  on [0, 1/2], Remez on the relative error (basis v^k, weight 1/q). Used as
  log2(1 - v) = -v q(v) for the versines of cones up to 60 degrees: no range
  reduction and no division.
* ASIN: g(y) = 1 + sum_{k=1..n} c_k y^k  ~  asin(sqrt y) / sqrt y on
  [0, 1/2]. c_0 is fixed to exactly 1 (g(0) = 1), as for EXP2: the free
  coefficients c_1..c_n are fitted by Remez on the relative error
  (basis y^k, k >= 1; target g(y) - 1; weight 1/g(y)); the reference never
  contains y = 0, where the error is identically zero. Used as
  theta = 2 x g(x^2) with x = sqrt(u/2) = sin(theta/2), u = 1 - cos(theta) the
  versine in [0, 1]: the angle theta in [0, pi/2] from the versine.

Initial reference: Chebyshev nodes. Each iteration solves the (n+1 or n+2)
linear equioscillation system exactly, locates every local extremum of the
error on a dense grid, refines it by golden-section search, and exchanges the
whole reference (multi-point exchange, keeping alternation). Iteration stops
when the extrema are level to 1e-12 relative.

The high-precision coefficients are then rounded to the target type (f32 via
round-to-nearest at 24 bits directly from the mpmath value, f64 at 53 bits),
and the error is MEASURED by evaluating the rounded polynomial both ways the
crate does, by Estrin's scheme (the scalar path) and by second-order Horner
(the vector kernels), without FMA, in the target type, keeping the worse, -- f32 rounding per operation is emulated
with struct.pack('f') -- on a dense grid of 100 000 intervals (100 001 points
including both endpoints; for f32 the grid points are themselves rounded to
f32), against an mpmath reference of the function at the (rounded) input.

Targets (relative error): EXP2, LOG2_ATANH and LOG2_DIRECT share VARIANTS
(f32 precise 2^-25, f32 fast 2^-15, f64 precise 2^-51, f64 fast 2^-25); ASIN
has ASIN_VARIANTS (f32 precise 2^-23, f32 fast 2^-17, f64 precise 2^-50,
f64 fast 2^-23). For each variant the smallest degree whose measured error
meets the target is chosen. If no degree meets it (the f32 rounding floor: a single f32 rounding of
a result in [0.7, 1.5) or [2.8, 3.0] already costs up to ~2^-24 relative), the
smallest degree whose measured error is within 10% of the best measured error
over all degrees tried is chosen, and this is reported.

GPU tables (src/shaders/polynomials.wgsl)
-----------------------------------------
The WGSL module evaluates EXP2, LOG2_ATANH and LOG2_DIRECT (not ASIN) in f32
as six functions, spotlight_poly_{exp2,log2_atanh,log2_direct}_{precise,fast}.
Each is one expression in plain Horner order, c0 + x * (c1 + x * (...)) (no
arrays, no loops), and its table is chosen for the GPU's arithmetic, not the
CPU's: the same Remez fits, rounded to f32 the same way, are measured on the
same f32 grids, evaluating plain Horner with f32 rounding after every
operation and every subnormal intermediate flushed to zero (GPUs need not
keep subnormals; on these intervals none occur, but it is modelled), twice:
unfused (a rounding after each multiply and after each add: WGSL `fma` is not
fused on every implementation, e.g. Mesa's lavapipe, so the file never uses
it) and with every multiply-add contracted into a single rounding (a shader
compiler may contract a * b + c; the fused multiply-add is emulated exactly,
via round-to-odd in f64), keeping the worse of the two. The targets and the
selection rule are those of the CPU's F32_PRECISE (2^-25) and F32_FAST
(2^-15) variants, including the fallback at the f32 rounding floor; the
smallest degree that meets the target in the GPU's order is chosen. Where
that gives the CPU's f32 table, the generated file says so. Float literals
are repr() of the f32 coefficient as a Python float: the shortest decimal
whose value is exactly that f32 value when read in f64 (checked when
generating), so no WGSL conversion has anything to round.

Deterministic: no randomness, fixed precision, fixed grids. Running the script
regenerates both files identically.

Requirements: Python 3 and mpmath (`pip install mpmath`); nothing else.
Takes several minutes (pure Python).

Usage: python3 scripts/fit_polynomials.py
"""

import math
import os
import re
import struct
import sys

import mpmath
from mpmath import mp, mpf

mp.dps = 50

GRID_N = 100_000  # number of intervals of the measurement grid
REMEZ_GRID = 2000  # sampling points per Remez iteration for extremum search
REMEZ_MAX_ITER = 60
REMEZ_TOL = mpf("1e-12")

HERE = os.path.dirname(os.path.abspath(__file__))
OUT_PATH = os.path.normpath(os.path.join(HERE, "..", "src", "curves", "coefficients.rs"))
WGSL_PATH = os.path.normpath(os.path.join(HERE, "..", "src", "shaders", "polynomials.wgsl"))

_F32 = struct.Struct("<f")


def f32(x):
    """Round a Python float (f64) to the nearest f32 (ties to even)."""
    return _F32.unpack(_F32.pack(x))[0]


def mp_to_f32(x):
    """Round an mpf directly to the nearest f32 value (no double rounding)."""
    with mp.workprec(24):
        y = +mpf(x)
    v = float(y)  # exact: 24-bit value
    assert f32(v) == v
    return v


def mp_to_f64(x):
    with mp.workprec(53):
        y = +mpf(x)
    return float(y)


# ---------------------------------------------------------------------------
# Target functions (mpmath)
# ---------------------------------------------------------------------------

LN2 = mpmath.log(2)
EXP2_A, EXP2_B = mpf(-1) / 2, mpf(1) / 2
LOG2_ZMAX = (3 - 2 * mpmath.sqrt(2)) ** 2
LOG2_A, LOG2_B = mpf(0), LOG2_ZMAX


def exp2_ref(r):
    return mpmath.power(2, r)


LOG2_DIRECT_VMAX = mpf(1) / 2


def log2_direct_ref(v):
    v = mpf(v)
    if v == 0:
        return 1 / LN2
    return -mpmath.log(1 - v) / (v * LN2)


ASIN_YMAX = mpf(1) / 2


def asin_ref(y):
    """asin(sqrt y) / sqrt y, 1 at y = 0."""
    y = mpf(y)
    if y == 0:
        return mpf(1)
    s = mpmath.sqrt(y)
    return mpmath.asin(s) / s


def log2_atanh_ref(z):
    z = mpf(z)
    if z == 0:
        return 2 / LN2
    s = mpmath.sqrt(z)
    return 2 * mpmath.atanh(s) / (s * LN2)


# ---------------------------------------------------------------------------
# Generic weighted Remez
# ---------------------------------------------------------------------------


class Problem:
    """Approximate target(x) by sum a_j basis_j(x), minimising
    max |w(x) (sum a_j basis_j(x) - target(x))| on [a, b]."""

    def __init__(self, a, b, powers, target, weight):
        self.a = mpf(a)
        self.b = mpf(b)
        self.powers = powers
        self.target = target
        self.weight = weight

    def approx(self, coeffs, x):
        return sum(c * x**k for c, k in zip(coeffs, self.powers))

    def err(self, coeffs, x):
        return self.weight(x) * (self.approx(coeffs, x) - self.target(x))


def _solve_reference(prob, ref):
    m = len(prob.powers)
    assert len(ref) == m + 1
    A = mpmath.matrix(m + 1, m + 1)
    rhs = mpmath.matrix(m + 1, 1)
    for i, x in enumerate(ref):
        w = prob.weight(x)
        for j, k in enumerate(prob.powers):
            A[i, j] = w * x**k
        A[i, m] = -((-1) ** i)
        rhs[i] = w * prob.target(x)
    sol = mpmath.lu_solve(A, rhs)
    return [sol[j] for j in range(m)], sol[m]


def _golden_max(f, lo, hi, iters=80):
    """Maximise f on [lo, hi] (assumed unimodal) by golden-section search."""
    g = (mpmath.sqrt(5) - 1) / 2
    x1 = hi - g * (hi - lo)
    x2 = lo + g * (hi - lo)
    f1, f2 = f(x1), f(x2)
    for _ in range(iters):
        if f1 < f2:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + g * (hi - lo)
            f2 = f(x2)
        else:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - g * (hi - lo)
            f1 = f(x1)
    return (x1, f1) if f1 >= f2 else (x2, f2)


def _find_extrema(prob, coeffs):
    """All local extrema of the error (with sign), including endpoints."""
    a, b = prob.a, prob.b
    n = REMEZ_GRID
    # Chebyshev-distributed sampling (denser near the ends, where extrema crowd)
    xs = [a + (b - a) * (1 - mpmath.cos(mpmath.pi * i / n)) / 2 for i in range(n + 1)]
    es = [prob.err(coeffs, x) for x in xs]
    ext = []
    for i in range(n + 1):
        e = abs(es[i])
        left = abs(es[i - 1]) if i > 0 else mpf(-1)
        right = abs(es[i + 1]) if i < n else mpf(-1)
        if e >= left and e >= right and e > 0:
            if i == 0 or i == n:
                ext.append((xs[i], es[i]))
            else:
                sgn = 1 if es[i] > 0 else -1
                x, _ = _golden_max(lambda t: sgn * prob.err(coeffs, t), xs[i - 1], xs[i + 1])
                ext.append((x, prob.err(coeffs, x)))
    return ext


def _select_reference(ext, count):
    """From signed extrema (sorted by x), keep an alternating set of `count`
    points with the largest magnitudes."""
    # merge runs of equal sign, keeping the largest in each run
    alt = []
    for x, e in ext:
        if alt and (alt[-1][1] > 0) == (e > 0):
            if abs(e) > abs(alt[-1][1]):
                alt[-1] = (x, e)
        else:
            alt.append((x, e))
    # drop extras: remove from whichever end has the smaller magnitude
    # (removing a single end point keeps alternation)
    while len(alt) > count:
        if abs(alt[0][1]) < abs(alt[-1][1]):
            alt.pop(0)
        else:
            alt.pop()
    return alt


def remez(prob, verbose=False):
    m = len(prob.powers)
    npts = m + 1
    a, b = prob.a, prob.b
    # initial reference: Chebyshev extrema, or Chebyshev roots if the extrema
    # would put a point where the weight/error is forced to zero (r = 0).
    cand = [a + (b - a) * (1 - mpmath.cos(mpmath.pi * i / (npts - 1))) / 2 for i in range(npts)]
    if 0 not in prob.powers and any(abs(x) < (b - a) * mpf("1e-10") for x in cand):
        cand = [a + (b - a) * (1 - mpmath.cos(mpmath.pi * (2 * i + 1) / (2 * npts))) / 2 for i in range(npts)]
    ref = cand
    coeffs, E = _solve_reference(prob, ref)
    for it in range(REMEZ_MAX_ITER):
        ext = _find_extrema(prob, coeffs)
        alt = _select_reference(ext, npts)
        if len(alt) < npts:
            raise RuntimeError("Remez: lost alternation (%d < %d)" % (len(alt), npts))
        emax = max(abs(e) for _, e in alt)
        emin = min(abs(e) for _, e in alt)
        if verbose:
            print("   it %2d  |E|=%s  spread=%s" % (it, mpmath.nstr(abs(E), 6), mpmath.nstr((emax - emin) / emax, 3)))
        if (emax - emin) / emax < REMEZ_TOL:
            return coeffs, emax
        ref = [x for x, _ in alt]
        coeffs, E = _solve_reference(prob, ref)
    raise RuntimeError("Remez did not converge")


# ---------------------------------------------------------------------------
# Problems
# ---------------------------------------------------------------------------


def exp2_fit(n):
    """Returns [1, c_1, ..., c_n] (mpf) and the minimax relative error."""
    prob = Problem(
        EXP2_A,
        EXP2_B,
        list(range(1, n + 1)),
        lambda r: mpmath.power(2, r) - 1,
        lambda r: mpmath.power(2, -r),
    )
    c, e = remez(prob)
    return [mpf(1)] + c, e


def log2_fit(n):
    prob = Problem(
        LOG2_A,
        LOG2_B,
        list(range(0, n + 1)),
        log2_atanh_ref,
        lambda z: 1 / log2_atanh_ref(z),
    )
    return remez(prob)


def log2_direct_fit(n):
    prob = Problem(
        0,
        LOG2_DIRECT_VMAX,
        list(range(0, n + 1)),
        log2_direct_ref,
        lambda v: 1 / log2_direct_ref(v),
    )
    return remez(prob)


def asin_fit(n):
    """Returns [1, c_1, ..., c_n] (mpf) and the minimax relative error."""
    prob = Problem(
        0,
        ASIN_YMAX,
        list(range(1, n + 1)),
        lambda y: asin_ref(y) - 1,
        lambda y: 1 / asin_ref(y),
    )
    c, e = remez(prob)
    return [mpf(1)] + c, e


# ---------------------------------------------------------------------------
# Measurement in the target precision
# ---------------------------------------------------------------------------


# The crate evaluates every table two ways (`polynomial` in
# src/curves/pow.rs): the scalar path by Estrin's scheme (pairs
# c[2i] + c[2i+1] x, joined in pairs with x^2, then x^4, ...; an odd one out
# passes up unchanged), the vector kernels by second-order Horner (even and
# odd coefficients as two Horner chains in x^2, then even + x * odd; plain
# Horner below three coefficients). These emulate both operation for
# operation, unfused, and a table's measured error is the worse of the two.


def _estrin(c, x, rnd):
    t = []
    for i in range(0, len(c), 2):
        t.append(rnd(rnd(c[i + 1] * x) + c[i]) if i + 1 < len(c) else c[i])
    power = rnd(x * x)
    while len(t) > 1:
        joined = []
        for j in range(0, len(t), 2):
            joined.append(rnd(rnd(t[j + 1] * power) + t[j]) if j + 1 < len(t) else t[j])
        t = joined
        if len(t) > 1:
            power = rnd(power * power)
    return t[0]


def _horner(c, x, rnd):
    acc = c[-1]
    for k in range(len(c) - 2, -1, -1):
        acc = rnd(rnd(acc * x) + c[k])
    return acc


def _second_order_horner(c, x, rnd):
    if len(c) < 3:
        return _horner(c, x, rnd)
    y = rnd(x * x)
    return rnd(rnd(_horner(c[1::2], y, rnd) * x) + _horner(c[0::2], y, rnd))


def _both(c, x, rnd):
    return (_estrin(c, x, rnd), _second_order_horner(c, x, rnd))


def both_schemes_f64(c, x):
    return _both(c, x, lambda v: v)


def both_schemes_f32(c, x):
    return _both(c, x, f32)


# The GPU (src/shaders/polynomials.wgsl): plain Horner c0 + x * (c1 + ...),
# f32, no subnormals, either unfused or with every multiply-add contracted.

F32_MIN_NORMAL = 2.0**-126
_F64 = struct.Struct("<d")
_I64 = struct.Struct("<q")


def ftz(v):
    """Flush an f32 subnormal to (signed) zero."""
    return math.copysign(0.0, v) if abs(v) < F32_MIN_NORMAL else v


def f32_ftz(v):
    """One f32 operation's result: round to nearest, then flush a subnormal."""
    return ftz(f32(v))


def fma_f32(a, b, c):
    """a * b + c for f32 a, b, c with a single rounding to f32 (exact).

    a * b is exact in f64 (24 + 24 significant bits); the sum is rounded to
    f64 by round-to-odd (TwoSum gives the exact remainder), which makes the
    following rounding to f32 the correct rounding of the exact a * b + c
    (53 >= 24 + 2 bits; Boldo and Melquiond)."""
    p = a * b
    s = p + c
    bb = s - p
    err = (p - (s - bb)) + (c - bb)
    if err != 0.0 and not (_I64.unpack(_F64.pack(s))[0] & 1):
        s = math.nextafter(s, math.inf if err > 0.0 else -math.inf)
    return f32(s)


def horner_gpu(c, x, fused):
    """Plain Horner in f32 as the WGSL expression evaluates it, flushing
    subnormals after every operation; `fused`: each multiply-add is one fma."""
    acc = ftz(c[-1])
    x = ftz(x)
    for k in range(len(c) - 2, -1, -1):
        if fused:
            acc = ftz(fma_f32(acc, x, c[k]))
        else:
            acc = f32_ftz(f32_ftz(acc * x) + c[k])
    return acc


def _self_test_fma():
    """fma_f32 against exact rational arithmetic on fixed pseudo-random f32s
    (a deterministic LCG; half of them with c cancelling most of a * b), and
    on a case that a double rounding (f64, then f32) gets wrong."""
    from fractions import Fraction

    state = 12345

    def rnd_f32():
        nonlocal state
        state = (state * 6364136223846793005 + 1442695040888963407) % 2**64
        bits = (state >> 33) & 0x7FFFFFFF
        exp = 96 + (bits >> 23) % 60  # moderate exponents, no under/overflow
        mant = bits & 0x7FFFFF
        sign = -1.0 if (state >> 20) & 1 else 1.0
        return sign * struct.unpack("<f", struct.pack("<I", (exp << 23) | mant))[0]

    def exact_round_f32(q):
        # round the rational q to nearest f32, ties to even
        if q == 0:
            return 0.0
        sign = -1 if q < 0 else 1
        q = abs(q)
        e = math.floor(math.log2(q.numerator) - math.log2(q.denominator))
        while Fraction(2) ** e > q:
            e -= 1
        while Fraction(2) ** (e + 1) <= q:
            e += 1
        scale = Fraction(2) ** (23 - e)
        m = q * scale
        fl = m.numerator // m.denominator
        rem = m - fl
        if rem > Fraction(1, 2) or (rem == Fraction(1, 2) and fl % 2 == 1):
            fl += 1
        return sign * float(Fraction(fl) / scale)

    for i in range(20000):
        a, b, c = rnd_f32(), rnd_f32(), rnd_f32()
        if i % 2:
            # c close to -a*b, and ties: c = -(a*b rounded) + tiny bits
            c = f32(-(a * b)) if i % 4 == 1 else f32(-(a * b) * (1 + 2.0**-30))
        want = exact_round_f32(Fraction(a) * Fraction(b) + Fraction(c))
        got = fma_f32(a, b, c)
        assert got == want, (a, b, c, got, want)
    # f64 double rounding onto an f32 midpoint, which a plain f32(a * b + c)
    # gets wrong: 1 + 2^-23 + 2^-24 - 2^-54 must round down to 1 + 2^-23.
    a, b = f32(1 + 2.0**-15) * 2.0**-24, f32(1 - 2.0**-15)
    assert f32(a * b + (1 + 2.0**-23)) == 1 + 2.0**-22
    assert fma_f32(a, b, 1 + 2.0**-23) == 1 + 2.0**-23


class Grid:
    """Dense measurement grid x_i = a + (b - a) * i / N (computed in f64,
    exactly as the Rust test computes it), optionally rounded to f32, with a
    double-double reference of the function at each point."""

    def __init__(self, a, b, func, single):
        self.points = []
        self.ref_hi = []
        self.ref_lo = []
        for i in range(GRID_N + 1):
            x = a + (b - a) * float(i) / float(GRID_N)
            if single:
                x = f32(x)
            y = func(mpf(x))
            hi = float(y)
            lo = float(y - hi)
            self.points.append(x)
            self.ref_hi.append(hi)
            self.ref_lo.append(lo)

    def max_rel_err_gpu(self, coeffs):
        """(unfused, fused) max relative error of plain Horner in f32 with
        subnormals flushed (f32 grids only)."""
        worst = [0.0, 0.0]
        for x, hi, lo in zip(self.points, self.ref_hi, self.ref_lo):
            for i, fused in enumerate((False, True)):
                p = horner_gpu(coeffs, x, fused)
                e = abs(((p - hi) - lo) / hi)
                if e > worst[i]:
                    worst[i] = e
        return tuple(worst)

    def max_rel_err(self, coeffs, single):
        h = both_schemes_f32 if single else both_schemes_f64
        worst = 0.0
        for x, hi, lo in zip(self.points, self.ref_hi, self.ref_lo):
            for p in h(coeffs, x):
                # p - hi is exact (Sterbenz); the lo correction is tiny
                e = abs(((p - hi) - lo) / hi)
                if e > worst:
                    worst = e
        return worst


# ---------------------------------------------------------------------------
# Driver
# ---------------------------------------------------------------------------

VARIANTS = [
    # name, single precision?, target (log2)
    ("F32_PRECISE", True, -25),
    ("F32_FAST", True, -15),
    ("F64_PRECISE", False, -51),
    ("F64_FAST", False, -25),
]

# The ASIN tables' own targets (same names and selection rule).
ASIN_VARIANTS = [
    ("F32_PRECISE", True, -23),
    ("F32_FAST", True, -17),
    ("F64_PRECISE", False, -50),
    ("F64_FAST", False, -23),
]


class Fits:
    """The Remez fits of one family by degree, computed once and shared by
    the CPU's and the GPU's selection."""

    def __init__(self, fit, label):
        self.fit = fit
        self.label = label
        self.fits = {}

    def __call__(self, n):
        if n not in self.fits:
            c, e = self.fit(n)
            self.fits[n] = (c, e)
            print("  %s degree %2d: minimax rel err %.3e (2^%.2f)" % (self.label, n, float(e), math.log2(float(e))), file=sys.stderr)
        return self.fits[n]


def _measure_cpu(grid, c, single):
    """The CPU's measurement: Estrin and second-order Horner, unfused."""
    return grid.max_rel_err(c, single), None


def _measure_gpu(grid, c, single):
    """The GPU's measurement: plain Horner, f32, no subnormals, unfused and
    fused; the worse is the error, (unfused, fused) the detail."""
    assert single
    detail = grid.max_rel_err_gpu(c)
    return max(detail), detail


def choose(fits, degrees, grid32, grid64, variants=VARIANTS, measure=_measure_cpu):
    results = {}
    for name, single, target_exp in variants:
        target = 2.0**target_exp
        grid = grid32 if single else grid64
        rnd = mp_to_f32 if single else mp_to_f64
        tried = []
        chosen = None
        for n in degrees:
            c_mp, e_mp = fits(n)
            c = [rnd(x) for x in c_mp]
            err, detail = measure(grid, c, single)
            tried.append((n, c, err, e_mp, detail))
            if err <= target:
                chosen = (n, c, err, e_mp, True, detail)
                break
            # stop early once the error has plateaued for 3 degrees
            if len(tried) >= 4 and min(t[2] for t in tried[-3:]) >= 0.99 * min(t[2] for t in tried[:-3]):
                break
        if chosen is None:
            best = min(t[2] for t in tried)
            for n, c, err, e_mp, detail in tried:
                if err <= best * 1.10:
                    chosen = (n, c, err, e_mp, False, detail)
                    break
        results[name] = dict(
            degree=chosen[0],
            coeffs=chosen[1],
            err=chosen[2],
            minimax=chosen[3],
            met=chosen[4],
            detail=chosen[5],
            target_exp=target_exp,
            single=single,
            tried=[(t[0], t[2]) for t in tried],
        )
    return results


def choose_gpu(fits, degrees, grid32):
    """The GPU's tables: the f32 variants' targets and rule, measured in the
    GPU's order (`_measure_gpu`)."""
    return choose(fits, degrees, grid32, None, [v for v in VARIANTS if v[1]], _measure_gpu)


def fmt_f64(v):
    s = repr(float(v))
    if "e" in s:
        mant, ex = s.split("e")
        if "." not in mant:
            mant += ".0"
        s = "%se%d" % (mant, int(ex))
    elif "." not in s:
        s += ".0"
    return s


def fmt_err(e):
    return "%.3e ≈ 2^%.2f" % (e, math.log2(e))


def doc_for(func_desc, interval, r, extra):
    ty = "f32" if r["single"] else "f64"
    e = r["err"]
    lines = [
        "/// %s on %s, degree %d, max relative error %.3e" % (func_desc, interval, r["degree"], e),
        "/// (measured in %s, Estrin and second-order Horner, with these coefficients: %s)." % (ty, fmt_err(e)),
        "/// Method: Remez exchange on relative error (mpmath, %d digits)%s, coefficients" % (mp.dps, extra),
        "/// rounded to nearest %s; both evaluation schemes without FMA on %d grid points. Unrounded minimax" % (ty, GRID_N + 1),
        "/// error: %s." % fmt_err(float(r["minimax"])),
    ]
    if not r["met"]:
        lines.append(
            "/// Target 2^%d is unreachable in %s (rounding floor, a single f32 rounding costs up to"
            % (r["target_exp"], ty)
        )
        lines.append("/// ~2^-24 relative): smallest degree within 10% of the best achievable error.")
    else:
        lines.append("/// Target: max relative error <= 2^%d (smallest degree meeting it)." % r["target_exp"])
    return lines


def rust_array(name, coeffs, doc):
    out = list(doc)
    head = "pub(crate) const %s: [f64; %d] = " % (name, len(coeffs))
    body = "[" + ", ".join(fmt_f64(c) for c in coeffs) + "]"
    # mimic rustfmt: short arrays (array_width 60, max_width 100) on one line
    if len(body) - 2 <= 60 and len(head) + len(body) + 1 <= 100:
        out.append(head + body + ";")
    else:
        out.append(head + "[")
        for c in coeffs:
            out.append("    %s," % fmt_f64(c))
        out.append("];")
    return out


def generate(exp_res, log_res, direct_res, asin_res, zmax64):
    L = []
    L.append("//! Polynomial coefficients for `exp2` and `log2`, generated by `scripts/fit_polynomials.py`.")
    L.append("//! Do not edit by hand: change the script and run `python3 scripts/fit_polynomials.py`.")
    L.append("//!")
    L.append("//! Method: a real Remez exchange on the *relative* error, in 50-digit arithmetic")
    L.append("//! (mpmath), then each coefficient rounded to nearest in the target type. The")
    L.append("//! reported errors are measured after rounding, evaluating the polynomial both")
    L.append("//! ways `polynomial` in `pow.rs` does (Estrin's scheme for the scalar path,")
    L.append("//! second-order Horner for the vector kernels; no FMA) in the target type, on a")
    L.append("//! grid of %d points including both endpoints, against a high-precision" % (GRID_N + 1))
    L.append("//! reference; each table's error is the worse of the two.")
    L.append("//!")
    L.append("//! * `EXP2_*`: p(r) = Σ c_k r^k ≈ 2^r on r ∈ [-0.5, 0.5], with c_0 = 1 exactly")
    L.append("//!   (so p(0) = 1 exactly).")
    L.append("//! * `LOG2_ATANH_*`: g(z) = Σ c_k z^k ≈ 2·atanh(√z) / (√z · ln 2) on")
    L.append("//!   z ∈ [0, ((√2−1)/(√2+1))²] = [0, (3 − 2√2)²]. Used as log2(m) = s·g(s²) with")
    L.append("//!   s = (m − 1)/(m + 1), m ∈ [√½, √2].")
    L.append("//! * `LOG2_DIRECT_*`: q(v) = Σ c_k v^k ≈ −log2(1 − v) / v on v ∈ [0, 1/2].")
    L.append("//!   Used as log2(1 − v) = −v·q(v) for cones up to 60°: no range reduction and no")
    L.append("//!   division.")
    L.append("//! * `ASIN_*`: g(y) = Σ c_k y^k ≈ asin(√y) / √y on y ∈ [0, 1/2], with c_0 = 1")
    L.append("//!   exactly (so g(0) = 1 exactly). Used as θ = 2·x·g(x²) with x = √(u/2) = sin(θ/2),")
    L.append("//!   u = 1 − cos θ ∈ [0, 1] the versine: the angle θ ∈ [0, π/2] from the versine.")
    L.append("//!")
    L.append("//! All arrays are `f64`, in ascending power order; the `F32_*` arrays hold values")
    L.append("//! that are exactly representable in `f32`, so `c as f32` is exact.")
    L.append("")
    L.append("// Fitted values that happen to round to a named constant (1/ln 2) stay as fitted.")
    L.append("#![allow(clippy::approx_constant)]")
    L.append("")
    for name, _, _ in VARIANTS:
        r = exp_res[name]
        L += rust_array("EXP2_" + name, r["coeffs"], doc_for("2^r", "[-0.5, 0.5]", r, ", c_0 = 1 fixed"))
    for name, _, _ in VARIANTS:
        r = log_res[name]
        L += rust_array(
            "LOG2_ATANH_" + name,
            r["coeffs"],
            doc_for("2·atanh(√z)/(√z·ln 2)", "[0, (3-2√2)²]", r, ""),
        )
    for name, _, _ in VARIANTS:
        r = direct_res[name]
        L += rust_array(
            "LOG2_DIRECT_" + name,
            r["coeffs"],
            doc_for("−log2(1 − v)/v", "[0, 1/2]", r, ""),
        )
    for name, _, _ in ASIN_VARIANTS:
        r = asin_res[name]
        L += rust_array("ASIN_" + name, r["coeffs"], doc_for("asin(√y)/√y", "[0, 1/2]", r, ", c_0 = 1 fixed"))
    L += TEST_TEMPLATE.replace("@GRID_N@", str(GRID_N)).replace("@ZMAX@", fmt_f64(zmax64)).replace(
        "@BOUNDS@", bounds_block(exp_res, log_res, direct_res, asin_res)
    ).rstrip("\n").split("\n")
    return "\n".join(L) + "\n"


# ---------------------------------------------------------------------------
# The GPU's polynomials (src/shaders/polynomials.wgsl)
# ---------------------------------------------------------------------------

# (WGSL name, CPU table prefix, variable, what it approximates, interval, note)
WGSL_FAMILIES = (
    ("exp2", "EXP2", "r", "2^r", "r in [-1/2, 1/2]", "c0 = 1 exactly, so p(0) = 1"),
    ("log2_atanh", "LOG2_ATANH", "z", "2 atanh(sqrt z) / (sqrt z ln 2)", "z in [0, (3 - 2 sqrt 2)^2] = [0, %s]", ""),
    ("log2_direct", "LOG2_DIRECT", "v", "-log2(1 - v) / v", "v in [0, 1/2]", ""),
)
# (WGSL tier, variant)
WGSL_TIERS = (("precise", "F32_PRECISE"), ("fast", "F32_FAST"))

_WGSL_FLOAT = re.compile(r"^(?:[0-9]+\.[0-9]+(?:e[+-]?[0-9]+)?)$")


def wgsl_f32(v):
    """A WGSL float literal whose value is exactly the f32 v: repr() of v as
    a Python float, with a '.0' where repr has no point (and a unary minus
    in front of a negative v)."""
    v = float(v)
    assert f32(v) == v and math.isfinite(v), v
    s = repr(abs(v))
    if "e" in s:
        mant, ex = s.split("e")
        if "." not in mant:
            mant += ".0"
        s = mant + "e" + ex
    elif "." not in s:
        s += ".0"
    assert _WGSL_FLOAT.match(s), s
    # round trip: the decimal reads back as exactly this f32 value
    assert float(s) == abs(v) and f32(float(s)) == abs(v), (s, v)
    return ("-" if math.copysign(1.0, v) < 0 else "") + s


def wgsl_horner(coeffs, var):
    """c0 + var * (c1 + var * (... + var * (cn))), innermost first."""
    expr = wgsl_f32(coeffs[-1])
    for c in reversed(coeffs[:-1]):
        expr = "%s + %s * (%s)" % (wgsl_f32(c), var, expr)
    return expr


def _fmt_err_ascii(e):
    return "%.3e ~ 2^%.2f" % (e, math.log2(e))


def generate_wgsl(gpu, cpu, zmax64):
    """gpu, cpu: {prefix: results}; the six functions in WGSL_FAMILIES x
    WGSL_TIERS order."""
    same_all = all(
        gpu[prefix][variant]["coeffs"] == cpu[prefix][variant]["coeffs"]
        for _, prefix, _, _, _, _ in WGSL_FAMILIES
        for _, variant in WGSL_TIERS
    )
    H = []
    H.append("// --- the polynomials (generated by scripts/fit_polynomials.py: do not edit) ---")
    H.append("//")
    H.append("// Generated by `python3 scripts/fit_polynomials.py`, together with")
    H.append("// src/curves/coefficients.rs: do not edit by hand; change the script and run it.")
    H.append("//")
    H.append("// Near-minimax polynomials: Remez exchange on the relative error (mpmath, %d" % mp.dps)
    H.append("// digits), coefficients rounded to nearest f32, the same fits as the CPU's. Each")
    H.append("// table is chosen and measured for the GPU's arithmetic: evaluated in plain Horner")
    H.append("// order, c0 + x * (c1 + x * (...)), one expression per function, in f32 with")
    H.append("// subnormal intermediates flushed to zero, on %d grid points (rounded to f32)" % (GRID_N + 1))
    H.append("// against a %d-digit reference, twice: unfused (an f32 rounding after every" % mp.dps)
    H.append("// multiply and every add; fma() is not used, it is not fused everywhere) and fused")
    H.append("// (every multiply-add contracted into one rounding, as a compiler may do); the")
    H.append("// worse of the two is the error stated. Targets (relative error), as for the CPU's")
    H.append("// f32 tables: precise 2^%d, fast 2^%d; the smallest degree meeting the target or,"
             % tuple(t for _, single, t in VARIANTS if single))
    H.append("// where the f32 rounding floor makes it unreachable (one f32 rounding alone costs")
    H.append("// up to ~2^-24), the smallest degree within 10% of the best error of the degrees")
    H.append("// tried.")
    H.append("//")
    if same_all:
        H.append("// All six tables are identical to the CPU's f32 tables (src/curves/coefficients.rs:")
        H.append("// same degrees, same coefficients): measured in the GPU's order, the selection")
        H.append("// picks the same degrees.")
    else:
        H.append("// Not all six tables are the CPU's f32 tables (src/curves/coefficients.rs): where")
        H.append("// one differs, the selection in the GPU's order picked another degree of the same")
        H.append("// fits; see each function.")
    H.append("//")
    funcs = []
    for wname, prefix, var, what, interval, note in WGSL_FAMILIES:
        if "%s" in interval:
            interval = interval % mpmath.nstr(LOG2_ZMAX, 10)
        for tier, variant in WGSL_TIERS:
            g = gpu[prefix][variant]
            c = cpu[prefix][variant]
            unfused, fused = g["detail"]
            fname = "spotlight_poly_%s_%s" % (wname, tier)
            H.append("// %s(%s): %s" % (fname, var, what))
            H.append("//   on %s%s; degree %d, plain Horner." % (interval, ", " + note if note else "", g["degree"]))
            H.append("//   Max relative error: unfused %s, fused %s;" % (_fmt_err_ascii(unfused), _fmt_err_ascii(fused)))
            H.append("//   the worse, %s, %s." % (
                _fmt_err_ascii(g["err"]),
                ("meets the target 2^%d" if g["met"] else "target 2^%d unreachable in f32 (the floor):\n//   smallest degree within 10%% of the best") % g["target_exp"],
            ))
            if g["coeffs"] == c["coeffs"]:
                H.append("//   The CPU's table %s_%s, identical (the CPU's orders, Estrin and" % (prefix, variant))
            else:
                H.append("//   Differs from the CPU's table %s_%s (degree %d; the CPU's orders, Estrin and" % (prefix, variant, c["degree"]))
            H.append("//   second-order Horner, unfused: %s)." % _fmt_err_ascii(c["err"]))
            funcs.append((fname, var, g))
    L = H
    for fname, var, g in funcs:
        L.append("")
        L.append("fn %s(%s: f32) -> f32 {" % (fname, var))
        L.append("    return %s;" % wgsl_horner(g["coeffs"], var))
        L.append("}")
    text = "\n".join(L) + "\n"
    check_wgsl(text, funcs)
    return text


def check_wgsl(text, funcs):
    """Read the generated functions back: every literal is exactly its f32
    coefficient, in Horner order."""
    for fname, var, g in funcs:
        m = re.search(r"fn %s\(%s: f32\) -> f32 \{\n    return (.*);\n\}" % (fname, var), text)
        assert m, fname
        lits = re.findall(r"-?[0-9]+\.[0-9]+(?:e[+-]?[0-9]+)?", m.group(1))
        vals = [float(x) for x in lits]
        assert vals == g["coeffs"], (fname, lits)
        assert all(f32(v) == v for v in vals), fname
        assert m.group(1).count("(") == len(vals) - 1, fname


def families(exp_res, log_res, direct_res, asin_res):
    """(prefix, results, variants) of every family, in file order."""
    return (
        ("EXP2", exp_res, VARIANTS),
        ("LOG2_ATANH", log_res, VARIANTS),
        ("LOG2_DIRECT", direct_res, VARIANTS),
        ("ASIN", asin_res, ASIN_VARIANTS),
    )


def bounds_block(exp_res, log_res, direct_res, asin_res):
    out = []
    for prefix, res, variants in families(exp_res, log_res, direct_res, asin_res):
        for name, _, _ in variants:
            out.append("    const %s_%s_ERR: f64 = %s;" % (prefix, name, fmt_f64(res[name]["err"])))
    return "\n".join(out)


TEST_TEMPLATE = r"""
#[cfg(test)]
mod tests {
    //! Re-checks every table on the same grid the generator measured on
    //! (x_i = a + (b - a)·i/N, N = @GRID_N@, rounded to f32 for the f32 tables),
    //! Estrin's scheme in the target type (no FMA), against an f64 reference.
    //!
    //! The f64 references (`exp2`, `atanh`/`sqrt`) are only good to a few ulp
    //! (~2^-52 .. 2^-50 relative), which is irrelevant for the f32 tables and the
    //! F64_FAST tables (small slack of 2^-48 added) but cannot resolve the
    //! F64_PRECISE bounds (~2^-52): for those the asserted bound is the documented
    //! one plus 2^-50 (exp2) / 2^-49 (log2) of reference slack. The exact bounds
    //! were verified by the generator against a 50-digit mpmath reference.
    use super::*;

    extern crate std;
    use std::vec::Vec;

    const N: usize = @GRID_N@;
    /// (3 - 2√2)² rounded to f64.
    const Z_MAX: f64 = @ZMAX@;

    // Max relative errors measured by the generator (also in the doc comments).
@BOUNDS@

    fn grid(a: f64, b: f64) -> Vec<f64> {
        (0..=N)
            .map(|i| a + (b - a) * (i as f64) / (N as f64))
            .collect()
    }

    /// Estrin's scheme (the scalar path), unfused.
    fn estrin<T: Copy + core::ops::Mul<Output = T> + core::ops::Add<Output = T>>(
        c: &[T],
        x: T,
    ) -> T {
        let mut t: Vec<T> = c
            .chunks(2)
            .map(|p| if p.len() == 2 { p[1] * x + p[0] } else { p[0] })
            .collect();
        let mut power = x * x;
        while t.len() > 1 {
            t = t
                .chunks(2)
                .map(|p| {
                    if p.len() == 2 {
                        p[1] * power + p[0]
                    } else {
                        p[0]
                    }
                })
                .collect();
            if t.len() > 1 {
                power = power * power;
            }
        }
        t[0]
    }

    /// Second-order Horner (the vector kernels), unfused.
    fn second_order<T: Copy + core::ops::Mul<Output = T> + core::ops::Add<Output = T>>(
        c: &[T],
        x: T,
    ) -> T {
        let horner = |cs: Vec<T>, y: T| {
            let mut acc = cs[cs.len() - 1];
            for &k in cs[..cs.len() - 1].iter().rev() {
                acc = acc * y + k;
            }
            acc
        };
        if c.len() < 3 {
            return horner(c.to_vec(), x);
        }
        let even = horner(c.iter().copied().step_by(2).collect(), x * x);
        let odd = horner(c.iter().copied().skip(1).step_by(2).collect(), x * x);
        odd * x + even
    }

    /// Both schemes' values.
    fn both_schemes_f32(c: &[f64], x: f32) -> [f32; 2] {
        let c: Vec<f32> = c.iter().map(|&k| k as f32).collect();
        [estrin(&c, x), second_order(&c, x)]
    }

    fn both_schemes_f64(c: &[f64], x: f64) -> [f64; 2] {
        [estrin(c, x), second_order(c, x)]
    }

    fn exp2_ref(r: f64) -> f64 {
        libm::exp2(r)
    }

    fn log2_atanh_ref(z: f64) -> f64 {
        if z == 0.0 {
            2.0 / core::f64::consts::LN_2
        } else {
            let s = libm::sqrt(z);
            2.0 * libm::atanh(s) / (s * core::f64::consts::LN_2)
        }
    }

    fn max_rel_f32(c: &[f64], a: f64, b: f64, f: fn(f64) -> f64) -> f64 {
        grid(a, b)
            .into_iter()
            .map(|x| {
                let x = x as f32;
                let y = f(x as f64);
                both_schemes_f32(c, x)
                    .map(|p| ((p as f64 - y) / y).abs())
                    .into_iter()
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
    }

    fn max_rel_f64(c: &[f64], a: f64, b: f64, f: fn(f64) -> f64) -> f64 {
        grid(a, b)
            .into_iter()
            .map(|x| {
                let y = f(x);
                both_schemes_f64(c, x)
                    .map(|p| ((p - y) / y).abs())
                    .into_iter()
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max)
    }

    fn assert_f32_exact(c: &[f64]) {
        for &k in c {
            assert_eq!(k as f32 as f64, k, "coefficient {k} is not an f32 value");
        }
    }

    fn check(name: &str, measured: f64, bound: f64) {
        assert!(
            measured <= bound,
            "{name}: max relative error {measured:e} exceeds bound {bound:e}"
        );
    }

    const SLACK_FAST: f64 = 3.552713678800501e-15; // 2^-48

    #[test]
    fn exp2_tables() {
        for c in [
            &EXP2_F32_PRECISE[..],
            &EXP2_F32_FAST,
            &EXP2_F64_PRECISE,
            &EXP2_F64_FAST,
        ] {
            assert_eq!(c[0], 1.0);
            assert_eq!(both_schemes_f64(c, 0.0), [1.0; 2]);
            assert_eq!(both_schemes_f32(c, 0.0), [1.0; 2]);
        }
        assert_f32_exact(&EXP2_F32_PRECISE);
        assert_f32_exact(&EXP2_F32_FAST);
        let e = max_rel_f32(&EXP2_F32_PRECISE, -0.5, 0.5, exp2_ref);
        check("EXP2_F32_PRECISE", e, EXP2_F32_PRECISE_ERR + SLACK_FAST);
        let e = max_rel_f32(&EXP2_F32_FAST, -0.5, 0.5, exp2_ref);
        check("EXP2_F32_FAST", e, EXP2_F32_FAST_ERR + SLACK_FAST);
        let e = max_rel_f64(&EXP2_F64_FAST, -0.5, 0.5, exp2_ref);
        check("EXP2_F64_FAST", e, EXP2_F64_FAST_ERR + SLACK_FAST);
        // f64 reference can't resolve ~2^-52: documented bound + 2^-50.
        let e = max_rel_f64(&EXP2_F64_PRECISE, -0.5, 0.5, exp2_ref);
        check(
            "EXP2_F64_PRECISE",
            e,
            EXP2_F64_PRECISE_ERR + 8.881784197001252e-16,
        );
    }

    #[test]
    fn log2_atanh_tables() {
        assert_f32_exact(&LOG2_ATANH_F32_PRECISE);
        assert_f32_exact(&LOG2_ATANH_F32_FAST);
        let e = max_rel_f32(&LOG2_ATANH_F32_PRECISE, 0.0, Z_MAX, log2_atanh_ref);
        check(
            "LOG2_ATANH_F32_PRECISE",
            e,
            LOG2_ATANH_F32_PRECISE_ERR + SLACK_FAST,
        );
        let e = max_rel_f32(&LOG2_ATANH_F32_FAST, 0.0, Z_MAX, log2_atanh_ref);
        check(
            "LOG2_ATANH_F32_FAST",
            e,
            LOG2_ATANH_F32_FAST_ERR + SLACK_FAST,
        );
        let e = max_rel_f64(&LOG2_ATANH_F64_FAST, 0.0, Z_MAX, log2_atanh_ref);
        check(
            "LOG2_ATANH_F64_FAST",
            e,
            LOG2_ATANH_F64_FAST_ERR + SLACK_FAST,
        );
        // f64 reference (sqrt, atanh, mul, div) is good to ~4 ulp: documented bound + 2^-49.
        let e = max_rel_f64(&LOG2_ATANH_F64_PRECISE, 0.0, Z_MAX, log2_atanh_ref);
        check(
            "LOG2_ATANH_F64_PRECISE",
            e,
            LOG2_ATANH_F64_PRECISE_ERR + 1.7763568394002505e-15,
        );
    }

    fn log2_direct_ref(v: f64) -> f64 {
        if v == 0.0 {
            1.0 / core::f64::consts::LN_2
        } else {
            -libm::log1p(-v) / (v * core::f64::consts::LN_2)
        }
    }

    #[test]
    fn log2_direct_tables() {
        assert_f32_exact(&LOG2_DIRECT_F32_PRECISE);
        assert_f32_exact(&LOG2_DIRECT_F32_FAST);
        let e = max_rel_f32(&LOG2_DIRECT_F32_PRECISE, 0.0, 0.5, log2_direct_ref);
        check(
            "LOG2_DIRECT_F32_PRECISE",
            e,
            LOG2_DIRECT_F32_PRECISE_ERR + SLACK_FAST,
        );
        let e = max_rel_f32(&LOG2_DIRECT_F32_FAST, 0.0, 0.5, log2_direct_ref);
        check(
            "LOG2_DIRECT_F32_FAST",
            e,
            LOG2_DIRECT_F32_FAST_ERR + SLACK_FAST,
        );
        let e = max_rel_f64(&LOG2_DIRECT_F64_FAST, 0.0, 0.5, log2_direct_ref);
        check(
            "LOG2_DIRECT_F64_FAST",
            e,
            LOG2_DIRECT_F64_FAST_ERR + SLACK_FAST,
        );
        // f64 reference (log1p, mul, div) is good to ~3 ulp: documented bound + 2^-49.
        let e = max_rel_f64(&LOG2_DIRECT_F64_PRECISE, 0.0, 0.5, log2_direct_ref);
        check(
            "LOG2_DIRECT_F64_PRECISE",
            e,
            LOG2_DIRECT_F64_PRECISE_ERR + 1.7763568394002505e-15,
        );
    }

    #[test]
    fn log2_identity_spot_check() {
        // log2(m) = s·g(s²), s = (m-1)/(m+1), across [√½, √2].
        for i in 0..=1000 {
            let m = core::f64::consts::FRAC_1_SQRT_2
                + (core::f64::consts::SQRT_2 - core::f64::consts::FRAC_1_SQRT_2) * (i as f64)
                    / 1000.0;
            let s = (m - 1.0) / (m + 1.0);
            let want = libm::log2(m);
            for got in both_schemes_f64(&LOG2_ATANH_F64_PRECISE, s * s).map(|g| s * g) {
                assert!(
                    (got - want).abs() <= 1e-15 * want.abs().max(1e-3),
                    "m={m}: {got} vs {want}"
                );
            }
        }
    }

    fn asin_ref(y: f64) -> f64 {
        if y == 0.0 {
            1.0
        } else {
            let s = libm::sqrt(y);
            libm::asin(s) / s
        }
    }

    #[test]
    fn asin_tables() {
        for c in [
            &ASIN_F32_PRECISE[..],
            &ASIN_F32_FAST,
            &ASIN_F64_PRECISE,
            &ASIN_F64_FAST,
        ] {
            assert_eq!(c[0], 1.0);
            assert_eq!(both_schemes_f64(c, 0.0), [1.0; 2]);
            assert_eq!(both_schemes_f32(c, 0.0), [1.0; 2]);
        }
        assert_f32_exact(&ASIN_F32_PRECISE);
        assert_f32_exact(&ASIN_F32_FAST);
        let e = max_rel_f32(&ASIN_F32_PRECISE, 0.0, 0.5, asin_ref);
        check("ASIN_F32_PRECISE", e, ASIN_F32_PRECISE_ERR + SLACK_FAST);
        let e = max_rel_f32(&ASIN_F32_FAST, 0.0, 0.5, asin_ref);
        check("ASIN_F32_FAST", e, ASIN_F32_FAST_ERR + SLACK_FAST);
        let e = max_rel_f64(&ASIN_F64_FAST, 0.0, 0.5, asin_ref);
        check("ASIN_F64_FAST", e, ASIN_F64_FAST_ERR + SLACK_FAST);
        // f64 reference (sqrt, asin, div) is good to ~3 ulp: documented bound + 2^-49.
        let e = max_rel_f64(&ASIN_F64_PRECISE, 0.0, 0.5, asin_ref);
        check(
            "ASIN_F64_PRECISE",
            e,
            ASIN_F64_PRECISE_ERR + 1.7763568394002505e-15,
        );
    }

    #[test]
    fn asin_identity_spot_check() {
        // θ = 2·x·g(x²), x = √(u/2) = sin(θ/2), u = 1 − cos θ, across [0, π/2].
        for i in 0..=1000 {
            let theta = core::f64::consts::FRAC_PI_2 * (i as f64) / 1000.0;
            let s = libm::sin(0.5 * theta);
            let u = 2.0 * s * s; // 1 − cos θ, without the cancellation
            let x = libm::sqrt(0.5 * u);
            for got in both_schemes_f64(&ASIN_F64_PRECISE, x * x).map(|g| 2.0 * x * g) {
                assert!(
                    (got - theta).abs() <= 2e-15 * theta,
                    "θ={theta}: {got} vs {theta}"
                );
            }
        }
    }
}
"""


def main():
    _self_test_fma()
    print("Method: Remez exchange on relative error (mpmath, %d digits)." % mp.dps, file=sys.stderr)
    print("Building measurement grids (%d points each)..." % (GRID_N + 1), file=sys.stderr)
    ea, eb = -0.5, 0.5
    zmax64 = mp_to_f64(LOG2_ZMAX)
    g_exp32 = Grid(ea, eb, exp2_ref, True)
    g_exp64 = Grid(ea, eb, exp2_ref, False)
    g_log32 = Grid(0.0, zmax64, log2_atanh_ref, True)
    g_log64 = Grid(0.0, zmax64, log2_atanh_ref, False)

    exp_fits = Fits(exp2_fit, "EXP2")
    exp_res = choose(exp_fits, range(1, 20), g_exp32, g_exp64)
    log_fits = Fits(log2_fit, "LOG2_ATANH")
    log_res = choose(log_fits, range(0, 16), g_log32, g_log64)
    vmax = float(LOG2_DIRECT_VMAX)
    g_dir32 = Grid(0.0, vmax, log2_direct_ref, True)
    g_dir64 = Grid(0.0, vmax, log2_direct_ref, False)
    direct_fits = Fits(log2_direct_fit, "LOG2_DIRECT")
    direct_res = choose(direct_fits, range(0, 26), g_dir32, g_dir64)
    ymax = float(ASIN_YMAX)
    g_asin32 = Grid(0.0, ymax, asin_ref, True)
    g_asin64 = Grid(0.0, ymax, asin_ref, False)
    asin_res = choose(Fits(asin_fit, "ASIN"), range(1, 30), g_asin32, g_asin64, ASIN_VARIANTS)

    print("GPU tables (plain Horner, f32, no subnormals, unfused and fused)...", file=sys.stderr)
    gpu_exp = choose_gpu(exp_fits, range(1, 20), g_exp32)
    gpu_log = choose_gpu(log_fits, range(0, 16), g_log32)
    gpu_direct = choose_gpu(direct_fits, range(0, 26), g_dir32)

    text = generate(exp_res, log_res, direct_res, asin_res, zmax64)
    os.makedirs(os.path.dirname(OUT_PATH), exist_ok=True)
    with open(OUT_PATH, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(text)

    gpu = {"EXP2": gpu_exp, "LOG2_ATANH": gpu_log, "LOG2_DIRECT": gpu_direct}
    cpu = {"EXP2": exp_res, "LOG2_ATANH": log_res, "LOG2_DIRECT": direct_res}
    wgsl = generate_wgsl(gpu, cpu, zmax64)
    os.makedirs(os.path.dirname(WGSL_PATH), exist_ok=True)
    with open(WGSL_PATH, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(wgsl)

    print("Method: Remez exchange on relative error (mpmath, %d digits), coefficients rounded to nearest," % mp.dps)
    print("error measured by both evaluation schemes in the target precision on %d points." % (GRID_N + 1))
    print()
    print("%-24s %6s %-26s %-10s %s" % ("variant", "degree", "max rel err (measured)", "target", "met"))
    for prefix, res, variants in families(exp_res, log_res, direct_res, asin_res):
        for name, _, _ in variants:
            r = res[name]
            print(
                "%-24s %6d %-26s %-10s %s"
                % (
                    prefix + "_" + name,
                    r["degree"],
                    fmt_err(r["err"]),
                    "2^%d" % r["target_exp"],
                    "yes" if r["met"] else "NO (floor; best achievable)",
                )
            )
    print()
    print("Degrees tried (degree: measured error):")
    for prefix, res, variants in families(exp_res, log_res, direct_res, asin_res):
        for name, _, _ in variants:
            r = res[name]
            print("  %-24s %s" % (prefix + "_" + name, ", ".join("%d: 2^%.2f" % (n, math.log2(e)) for n, e in r["tried"])))
    print()
    print("GPU (src/shaders/polynomials.wgsl): plain Horner in f32, no subnormals, unfused and fused, worse kept.")
    print()
    print("%-24s %6s %-22s %-22s %-10s %-5s %s" % ("variant", "degree", "unfused", "fused", "target", "met", "vs CPU table"))
    for _, prefix, _, _, _, _ in WGSL_FAMILIES:
        for _, variant in WGSL_TIERS:
            g, c = gpu[prefix][variant], cpu[prefix][variant]
            print(
                "%-24s %6d %-22s %-22s %-10s %-5s %s"
                % (
                    prefix + "_" + variant,
                    g["degree"],
                    fmt_err(g["detail"][0]),
                    fmt_err(g["detail"][1]),
                    "2^%d" % g["target_exp"],
                    "yes" if g["met"] else "NO",
                    "same" if g["coeffs"] == c["coeffs"] else "differs (CPU degree %d)" % c["degree"],
                )
            )
    print()
    print("GPU degrees tried (degree: measured error, worse of unfused and fused):")
    for _, prefix, _, _, _, _ in WGSL_FAMILIES:
        for _, variant in WGSL_TIERS:
            r = gpu[prefix][variant]
            print("  %-24s %s" % (prefix + "_" + variant, ", ".join("%d: 2^%.2f" % (n, math.log2(e)) for n, e in r["tried"])))
    print()
    print("wrote", os.path.relpath(OUT_PATH))
    print("wrote", os.path.relpath(WGSL_PATH))


if __name__ == "__main__":
    main()
