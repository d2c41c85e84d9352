#!/usr/bin/env python3
"""High-precision emission fixtures: total power and inverse-CDF quantiles.

Called by scripts/emission-fixtures.sh (which sets up a virtual environment
with mpmath); see tests/fixtures/emission/README.md for the output format.

Every input parameter is an IEEE f32 value (chosen, rounded to f32, then
taken as an exact number), printed with repr() of its double, so the same
rows serve f32 and f64 lights. Everything else is computed with mpmath.

Spotlight (radius R, falloff F, tightness t; angles in degrees), in the
versine v = 1 - cos(theta) of the angle theta from the axis:

    vR = 2 sin^2(R/2), vF = 2 sin^2(F/2)    (|R|, |F| reduced into [0, 180])
    A(v) = 0                                  for v >= 1 (cos theta <= 0)
    R >= 90 (cos R <= 0):  A = (1 - v)^t      for v < 1, no band
    F <= R (hard edge):    A = (1 - v)^t      for v <= vR, 0 beyond
    otherwise:             A = (1 - v)^t      for v <= vR,
                           A = (1 - v)^t p^2 (3 - 2p), p = (vF - v)/(vF - vR)
                                              for vR < v < min(vF, 1)
    power P = 2 pi  int_0^1 A(v) dv           (steradians, d omega = dv dphi)

Cylinder light (radius R, falloff F > 0, tightness t), in x = rho / F:

    A(x) = 0 for x >= 1
    R <= 0 or R >= F:  A = (1 - x)^t
    otherwise, r0 = R/F:  A = (1 - x)^t for x <= r0,
                          A = (1 - x)^t p^2 (3 - 2p), p = (1 - x)/(1 - r0)
    power P = 2 pi F^2  int_0^1 x A(x) dx     (scene units^2)

Quantiles: the spot sampler draws v with density proportional to A(v), the
cylinder sampler x with density proportional to x A(x); for a u the fixture
holds the exact solution of CDF(s) = u.

Method: mpmath.quad (tanh-sinh) on pieces split at vR / r0, the band cut in
8 equal pieces, and k/t (k = 1, 2, 4, ..., 64) where the (1 - s)^t factor
decays (it does so near s = 0 for both lights). The power sums the pieces
at mp.dps = 50. A quantile first picks the piece holding the target mass
(counted from the near end: from 0 for u <= 1/2, from the outer edge for
u > 1/2, so 1 - u never cancels), then runs a bracketed Newton iteration on
the quad-computed partial integral (derivative: the density itself) until
the step is below 10^-(dps-4) of the root.

Checks (the script aborts when one fails):
  * closed forms, relative 1e-40: radius >= 90: P = 2 pi/(t + 1); t = 0
    band with F <= 90: P = 2 pi (vR + (vF - vR)/2); t = 0 hard edge:
    P = 2 pi vR; cylinder without band: P = 2 pi F^2/((t + 1)(t + 2));
  * every power against the exact antiderivative (the integrands are
    w^t times a cubic in w = 1 - s), evaluated at mp.dps = 160 so that the
    cancellation of narrow bands costs nothing;
  * a selection of powers against a second quadrature at mp.dps = 80 with a
    different subdivision (band in 5 pieces, breakpoints 3^k/t);
  * every quantile against the exact antiderivative: the residual
    CDF(s*) - u, turned into an error in theta (or rho) through the density,
    must be below 1e-30 relative.
"""

import argparse
import math
import os
import random
import struct
import sys
import time
from multiprocessing import Pool

import mpmath
from mpmath import mp, mpf

POWER_DPS = 50
QUANTILE_DPS = 50
CHECK_DPS = 80
ANALYTIC_DPS = 160
CLOSED_FORM_TOL = mpf("1e-40")
QUANTILE_TOL = mpf("1e-30")
DIGITS = 20

TIGHTNESS = [0.0, 0.5, 1.0, 7.3, 10.0, 100.0, 1000.0]
U_LIST = [0.0, 1e-12, 1e-6, 0.001, 0.1, 0.25, 0.5, 0.75, 0.9, 0.999,
          0.999999, 1.0 - 1e-12, 1.0]
SPLIT_OFFSET = 1e-9
SPOT_SEED = 0x5EED_0001
CYL_SEED = 0x5EED_0002


# --- f32 helpers -----------------------------------------------------------

def f32(x):
    """x rounded to the nearest IEEE f32, as a Python float (exact)."""
    return struct.unpack("<f", struct.pack("<f", float(x)))[0]


def f32_next(x, direction):
    """The f32 neighbour of the f32 value x (direction +1 or -1), x > 0."""
    bits = struct.unpack("<I", struct.pack("<f", x))[0]
    return struct.unpack("<f", struct.pack("<I", bits + direction))[0]


def fmt(x):
    return mpmath.nstr(x, DIGITS)


# --- models -------------------------------------------------------------------

def reduce_deg(d):
    x = abs(mpf(d)) % 360
    if x > 180:
        x = 360 - x
    return x


def versine_deg(d):
    """2 sin^2(d/2) for d in degrees, exact at 0, 90 and 180."""
    if d == 0:
        return mpf(0)
    if d == 90:
        return mpf(1)
    if d == 180:
        return mpf(2)
    return 2 * mp.sin(d * mp.pi / 360) ** 2


def geometric_breaks(t, end, ks):
    if t <= 0:
        return []
    return [mpf(k) / t for k in ks if 0 < mpf(k) / t < end]


def sorted_points(points):
    return sorted(set(points))


class Spot:
    """A spotlight at the current mp.dps; the variable is the versine v."""

    def __init__(self, radius, falloff, tightness):
        self.params = (radius, falloff, tightness)
        R = reduce_deg(radius)
        F = reduce_deg(falloff)
        self.R, self.F = R, F
        self.t = mpf(tightness)
        self.vR = versine_deg(R)
        self.vF = versine_deg(F)
        if R >= 90:
            self.kind = "none"
            self.end = mpf(1)
        elif F <= R:
            self.kind = "hard"
            self.end = self.vR
        else:
            self.kind = "band"
            self.end = min(self.vF, mpf(1))

    def base(self, v):
        return (1 - v) ** self.t if self.t != 0 else mpf(1)

    def density(self, v):
        if v >= self.end or v >= 1:
            return mpf(0)
        if self.kind == "band" and v > self.vR:
            p = (self.vF - v) / (self.vF - self.vR)
            return self.base(v) * p * p * (3 - 2 * p)
        return self.base(v)

    def points(self, band_pieces=8, ks=(1, 2, 4, 8, 16, 32, 64)):
        pts = [mpf(0), self.end]
        if self.kind == "band":
            if self.vR > 0:
                pts.append(self.vR)
            width = self.end - self.vR
            pts += [self.vR + width * i / band_pieces
                    for i in range(1, band_pieces)]
        pts += geometric_breaks(self.t, self.end, ks)
        return sorted_points(pts)

    def inner_end(self):
        """Where the fully lit part ends, or None without a band."""
        return self.vR if self.kind == "band" else None

    def scale(self):
        return 2 * mp.pi

    # Exact antiderivatives (in w = 1 - v the integrands are w^t times a
    # polynomial); only meant for high mp.dps.
    def exact_integral(self, v1, v2):
        """int_{v1}^{v2} A(v) dv for 0 <= v1 <= v2 <= end."""
        t = self.t
        total = mpf(0)
        inner_hi = self.end if self.kind != "band" else self.vR
        a, b = v1, min(v2, inner_hi)
        if b > a:
            total += ((1 - a) ** (t + 1) - (1 - b) ** (t + 1)) / (t + 1)
        if self.kind == "band":
            a, b = max(v1, self.vR), min(v2, self.end)
            if b > a:
                wa, wb = 1 - self.vR, 1 - self.vF
                D = wa - wb
                c = [3 * wb ** 2 / D ** 2 + 2 * wb ** 3 / D ** 3,
                     -6 * wb / D ** 2 - 6 * wb ** 2 / D ** 3,
                     3 / D ** 2 + 6 * wb / D ** 3,
                     -2 / D ** 3]
                hi, lo = 1 - a, 1 - b
                for j, cj in enumerate(c):
                    e = t + j + 1
                    total += cj * (hi ** e - lo ** e) / e
        return total

    def param_error(self, s, ds):
        """Relative error in theta for an error ds in v at v = s."""
        theta = 2 * mp.asin(mp.sqrt(s / 2))
        return abs(ds) / mp.sqrt(s * (2 - s)) / theta


class Cylinder:
    """A cylinder light at the current mp.dps; the variable is x = rho/F."""

    def __init__(self, radius, falloff, tightness):
        self.params = (radius, falloff, tightness)
        self.Rv, self.Fv = mpf(radius), mpf(falloff)
        self.t = mpf(tightness)
        self.end = mpf(1)
        if self.Rv <= 0 or self.Rv >= self.Fv:
            self.kind = "none"
            self.r0 = None
        else:
            self.kind = "band"
            self.r0 = self.Rv / self.Fv

    def base(self, x):
        return (1 - x) ** self.t if self.t != 0 else mpf(1)

    def density(self, x):
        if x >= 1:
            return mpf(0)
        if self.kind == "band" and x > self.r0:
            p = (1 - x) / (1 - self.r0)
            return x * self.base(x) * p * p * (3 - 2 * p)
        return x * self.base(x)

    def points(self, band_pieces=8, ks=(1, 2, 4, 8, 16, 32, 64)):
        pts = [mpf(0), self.end]
        if self.kind == "band":
            pts.append(self.r0)
            width = 1 - self.r0
            pts += [self.r0 + width * i / band_pieces
                    for i in range(1, band_pieces)]
        pts += geometric_breaks(self.t, self.end, ks)
        return sorted_points(pts)

    def inner_end(self):
        return self.r0 if self.kind == "band" else None

    def scale(self):
        return 2 * mp.pi * self.Fv ** 2

    def exact_integral(self, x1, x2):
        """int_{x1}^{x2} x A(x) dx for 0 <= x1 <= x2 <= 1."""
        t = self.t

        def g_inner(w):
            return w ** (t + 1) / (t + 1) - w ** (t + 2) / (t + 2)

        def g_band(w, c):
            return (3 / c ** 2 * (w ** (t + 3) / (t + 3) - w ** (t + 4) / (t + 4))
                    - 2 / c ** 3 * (w ** (t + 4) / (t + 4) - w ** (t + 5) / (t + 5)))

        total = mpf(0)
        inner_hi = self.r0 if self.kind == "band" else mpf(1)
        a, b = x1, min(x2, inner_hi)
        if b > a:
            total += g_inner(1 - a) - g_inner(1 - b)
        if self.kind == "band":
            a, b = max(x1, self.r0), x2
            if b > a:
                c = 1 - self.r0
                total += g_band(1 - a, c) - g_band(1 - b, c)
        return total

    def param_error(self, s, ds):
        return abs(ds) / s


# --- quadrature -----------------------------------------------------------------

def piece_masses(model, pts):
    masses, worst_err = [], mpf(0)
    for a, b in zip(pts, pts[1:]):
        val, err = mp.quad(model.density, [a, b], error=True)
        masses.append(val)
        worst_err = max(worst_err, err)
    return masses, worst_err


def power_case(args):
    kind, params = args
    cls = Spot if kind == "spot" else Cylinder
    with mp.workdps(POWER_DPS):
        m = cls(*params)
        masses, err = piece_masses(m, m.points())
        integral = mp.fsum(masses)
        power = m.scale() * integral
        closed = closed_form(m)
        closed_rel = abs(power / closed - 1) if closed is not None else None
        text = fmt(power)
        quad_err = err / integral
    with mp.workdps(ANALYTIC_DPS):
        m2 = cls(*params)
        exact = m2.scale() * m2.exact_integral(mpf(0), m2.end)
        exact_rel = abs(power / exact - 1)
    return dict(params=params, power=text, closed_rel=closed_rel,
                exact_rel=exact_rel, quad_err=quad_err, value=power)


def second_quadrature(args):
    kind, params = args
    cls = Spot if kind == "spot" else Cylinder
    with mp.workdps(CHECK_DPS):
        m = cls(*params)
        masses, _ = piece_masses(m, m.points(band_pieces=5,
                                             ks=(1, 3, 9, 27, 81)))
        return m.scale() * mp.fsum(masses)


def closed_form(m):
    t = m.t
    if isinstance(m, Spot):
        if m.kind == "none":
            return 2 * mp.pi / (t + 1)
        if t == 0 and m.kind == "hard":
            return 2 * mp.pi * m.vR
        if t == 0 and m.kind == "band" and m.F <= 90:
            return 2 * mp.pi * (m.vR + (m.vF - m.vR) / 2)
        return None
    if m.kind == "none":
        return 2 * mp.pi * m.Fv ** 2 / ((t + 1) * (t + 2))
    return None


# --- quantiles ------------------------------------------------------------------

def solve_in_piece(model, a, b, target, from_left, dps):
    """s in [a, b] with int_a^s f = target (from_left) or int_s^b f = target."""
    f = model.density
    if from_left:
        def g(s):
            return mp.quad(f, [a, s]) - target if s > a else -target
    else:
        def g(s):
            return target - mp.quad(f, [s, b]) if s < b else target
    lo, hi = a, b
    piece = mp.quad(f, [a, b])
    frac = target / piece if from_left else 1 - target / piece
    s = a + (b - a) * min(max(frac, mpf("1e-30")), 1 - mpf("1e-30"))
    tol = mpf(10) ** (-(dps - 4))
    for _ in range(400):
        gs = g(s)
        if gs == 0:
            return s
        if gs < 0:
            lo = s
        else:
            hi = s
        d = f(s)
        s_new = None
        if d > 0:
            cand = s - gs / d
            if lo < cand < hi:
                s_new = cand
        if s_new is None:
            s_new = (lo + hi) / 2
        if abs(s_new - s) <= tol * abs(s_new) or hi - lo <= tol * abs(s_new):
            return s_new
        s = s_new
    raise RuntimeError("quantile search did not converge for %r" %
                       (model.params,))


def u_values(model, masses, pts, total):
    us = set(f32(u) for u in U_LIST)
    split = None
    ie = model.inner_end()
    if ie is not None:
        inner = mp.fsum(m for m, b in zip(masses, pts[1:]) if b <= ie)
        split = float(inner / total)
        for u in (split, split - SPLIT_OFFSET, split + SPLIT_OFFSET):
            if 0 <= u <= 1:
                us.add(f32(u))
        # The f32 neighbours of the split: just inside / outside the kink
        # even where +-1e-9 rounds back onto the split itself.
        su = f32(split)
        if su > 0:
            us.add(f32_next(su, -1))
        if 0 < su < 1:
            us.add(f32_next(su, 1))
    return sorted(u for u in us if 0 <= u <= 1), split


def quantile_case(args):
    kind, params = args
    cls = Spot if kind == "spot" else Cylinder
    rows = []
    with mp.workdps(QUANTILE_DPS):
        m = cls(*params)
        pts = m.points()
        masses, _ = piece_masses(m, pts)
        total = mp.fsum(masses)
        us, split = u_values(m, masses, pts, total)
        for u in us:
            U = mpf(u)
            if U == 0:
                s = mpf(0)
            elif U == 1:
                s = m.end
            elif U <= mpf(1) / 2:
                target = U * total
                cum = mpf(0)
                for i in range(len(masses)):
                    if cum + masses[i] >= target or i == len(masses) - 1:
                        break
                    cum += masses[i]
                s = solve_in_piece(m, pts[i], pts[i + 1], target - cum, True,
                                   QUANTILE_DPS)
            else:
                target = (1 - U) * total
                cum = mpf(0)
                for i in reversed(range(len(masses))):
                    if cum + masses[i] >= target or i == 0:
                        break
                    cum += masses[i]
                s = solve_in_piece(m, pts[i], pts[i + 1], target - cum, False,
                                   QUANTILE_DPS)
            rows.append((u, s))
    # Verify with the exact antiderivative.
    worst = mpf(0)
    out = []
    with mp.workdps(ANALYTIC_DPS):
        m2 = cls(*params)
        total2 = m2.exact_integral(mpf(0), m2.end)
        for u, s in rows:
            s = mpf(s)
            U = mpf(u)
            if 0 < U < 1:
                if U <= mpf(1) / 2:
                    resid = m2.exact_integral(mpf(0), s) - U * total2
                else:
                    resid = (1 - U) * total2 - m2.exact_integral(s, m2.end)
                d = m2.density(s)
                rel = m2.param_error(s, resid / d)
                worst = max(worst, rel)
            if kind == "spot":
                theta = 2 * mp.asin(mp.sqrt(s / 2))
                out.append("%s %s %s" % (repr(u), fmt(theta), fmt(s)))
            else:
                out.append("%s %s" % (repr(u), fmt(s * m2.Fv)))
    return dict(params=params, rows=out, worst=worst, split=split)


# --- case lists -------------------------------------------------------------------

def spot_power_cases():
    cases, seen = [], set()

    def add(r, f, t):
        key = (f32(r), f32(f), f32(t))
        if key not in seen:
            seen.add(key)
            cases.append(key)

    radii = [0.001, 0.002, 0.01, 0.1, 1, 5, 10, 30, 45, 60, 75, 89]
    for r in radii:
        R = f32(r)
        falloffs = []
        for f in (R, R / 2, R * 1.0001, R * 1.01, R * 1.1, 1.5 * R, 2 * R,
                  89.9, 90):
            F = f32(f)
            if F not in falloffs:
                falloffs.append(F)
        for F in falloffs:
            for t in TIGHTNESS:
                add(R, F, t)
    for r, f in ((90, 30), (100, 120), (95, 100), (0, 90), (0, 10), (30, 120)):
        for t in TIGHTNESS:
            add(r, f, t)
    rng = random.Random(SPOT_SEED)
    n_grid = len(cases)
    while len(cases) < n_grid + 300:
        R = f32(10 ** rng.uniform(-3, math.log10(89.5)))
        mode = rng.randrange(3)
        if mode == 0:
            F = rng.uniform(0.2 * R, R)
        elif mode == 1:
            F = R * (1 + 10 ** rng.uniform(-4, -1))
        else:
            F = rng.uniform(R, 90)
        add(R, F, random_tightness(rng))
    return cases


def random_tightness(rng):
    mode = rng.randrange(3)
    if mode == 0:
        return rng.choice(TIGHTNESS)
    if mode == 1:
        return 10 ** rng.uniform(-2, 3)
    return float(rng.randint(1, 64))


def cylinder_power_cases():
    cases, seen = [], set()

    def add(r, f, t):
        key = (f32(r), f32(f), f32(t))
        if key not in seen:
            seen.add(key)
            cases.append(key)

    for F in (1.0, 0.001, 1234.5):
        F = f32(F)
        for ratio in (0, 1e-7, 1e-5, 1e-3, 0.1, 0.3, 0.5, 0.75, 0.9, 0.99999,
                      1, 2):
            for t in TIGHTNESS:
                add(ratio * F, F, t)
    rng = random.Random(CYL_SEED)
    n_grid = len(cases)
    while len(cases) < n_grid + 200:
        F = f32(10 ** rng.uniform(-3, 3))
        if rng.randrange(2) == 0:
            ratio = rng.uniform(0, 1)
        else:
            ratio = 10 ** rng.uniform(-6, 0)
        add(ratio * F, F, random_tightness(rng))
    return cases


SPOT_QUANTILE_CASES = [
    (30, 45, 0), (30, 45, 7.3),            # wide
    (20, 40, 0), (20, 40, 1), (20, 40, 10), (10, 20, 0),
    (0.01, 0.02, 0), (0.01, 0.02, 10),     # narrow
    (0.001, 0.002, 0), (0.001, 0.002, 10),
    (0.1, 0.105, 0),                        # thin band
    (20, 20, 0), (15, 15, 1),              # equal edges
    (20, 10, 0), (25, 15, 2),              # hard edge, radius > falloff
    (10, 60, 100), (5, 90, 1000), (0.001, 0.0015, 1000),  # tight
    (100, 120, 7.3), (90, 30, 0.5), (95, 100, 0), (120, 30, 10),  # radius >= 90
    (30, 120, 1), (60, 100, 0),            # falloff > 90
    (0, 10, 0), (0, 90, 2),                # radius 0
    (1, 89, 0.5), (89, 90, 0.5), (45, 80, 1), (60, 75, 0.5),
]

CYLINDER_QUANTILE_CASES = [
    (0.75, 1, 0), (0, 1, 1), (0.001, 1, 1000), (0.99999, 1, 10),
    (0.9, 1, 0.5), (0.75, 1, 7.3), (1e-5, 1, 0.5), (0.3, 1, 100),
    (0.5, 1, 1000), (1.5, 1, 7.3), (1, 2, 0), (0.5, 2.5, 1.5),
]


# --- driver -----------------------------------------------------------------------

def header(lines):
    return "".join("# %s\n" % l for l in lines)


def param_text(p):
    return " ".join(repr(x) for x in p)


def run_power(pool, kind, cases, out_path, columns, log):
    t0 = time.time()
    results = []
    jobs = [(kind, c) for c in cases]
    for i, r in enumerate(pool.imap(power_case, jobs, chunksize=4)):
        results.append(r)
        if (i + 1) % 100 == 0 or i + 1 == len(jobs):
            log("  %s power: %d/%d (%.0f s)" % (kind, i + 1, len(jobs),
                                               time.time() - t0))
    worst_closed = max((r["closed_rel"] for r in results
                        if r["closed_rel"] is not None), default=mpf(0))
    n_closed = sum(1 for r in results if r["closed_rel"] is not None)
    worst_exact = max(r["exact_rel"] for r in results)
    worst_quad = max(r["quad_err"] for r in results)
    for r in results:
        if r["closed_rel"] is not None and r["closed_rel"] > CLOSED_FORM_TOL:
            raise SystemExit("closed form mismatch %s: %s" %
                             (r["params"], fmt(r["closed_rel"])))
        if r["exact_rel"] > CLOSED_FORM_TOL:
            raise SystemExit("exact antiderivative mismatch %s: %s" %
                             (r["params"], fmt(r["exact_rel"])))
    # Second quadrature on a selection: every 10th case plus the extremes.
    sel = sorted(set(list(range(0, len(cases), 10)) +
                     [max(range(len(cases)),
                          key=lambda i: results[i]["exact_rel"])]))
    seconds = pool.map(second_quadrature, [(kind, cases[i]) for i in sel])
    with mp.workdps(CHECK_DPS):
        worst_second = max(abs(results[i]["value"] / s - 1)
                           for i, s in zip(sel, seconds))
    log("  %s power: %d cases; closed forms (%d cases) worst rel %s; exact "
        "antiderivative worst rel %s; second quadrature (dps %d, %d cases) "
        "worst rel %s; quad error estimate worst rel %s"
        % (kind, len(cases), n_closed, mpmath.nstr(worst_closed, 3),
           mpmath.nstr(worst_exact, 3), CHECK_DPS, len(sel),
           mpmath.nstr(worst_second, 3), mpmath.nstr(worst_quad, 3)))
    what = "spot light" if kind == "spot" else "cylinder light"
    unit = ("steradians: 2 pi int_0^1 A(v) dv, v = 1 - cos(theta)"
            if kind == "spot" else
            "scene units^2: 2 pi F^2 int_0^1 x A(x) dx, x = rho/F")
    with open(out_path, "w") as fh:
        fh.write(header([
            "Total emitted power of a %s, %s." % (what, unit),
            "Generated by scripts/emission-fixtures.sh (mpmath %s, mp.dps = %d); "
            "see README.md." % (mpmath.__version__, POWER_DPS),
            "Parameters are exact f32 values; power to %d significant digits."
            % DIGITS,
            "Checks: closed forms worst rel %s (%d cases); exact antiderivative "
            "worst rel %s; second quadrature worst rel %s (%d cases)."
            % (mpmath.nstr(worst_closed, 3), n_closed,
               mpmath.nstr(worst_exact, 3), mpmath.nstr(worst_second, 3),
               len(sel)),
            columns,
        ]))
        for r in results:
            fh.write("%s %s\n" % (param_text(r["params"]), r["power"]))
    return dict(rows=len(results), closed=worst_closed, exact=worst_exact,
                second=worst_second, n_second=len(sel), n_closed=n_closed)


def run_quantiles(pool, kind, cases, out_path, columns, log):
    t0 = time.time()
    jobs = [(kind, tuple(f32(x) for x in c)) for c in cases]
    results = []
    for i, r in enumerate(pool.imap(quantile_case, jobs)):
        results.append(r)
        log("  %s quantiles: %d/%d %s, %d rows, worst rel %s (%.0f s)"
            % (kind, i + 1, len(jobs), param_text(r["params"]),
               len(r["rows"]), mpmath.nstr(r["worst"], 3), time.time() - t0))
    worst = max(r["worst"] for r in results)
    if worst > QUANTILE_TOL:
        raise SystemExit("%s quantile check failed: %s" % (kind, fmt(worst)))
    n_rows = sum(len(r["rows"]) for r in results)
    what = ("theta (radians) from the axis of a spot light, drawn with "
            "density proportional to A(v) dv" if kind == "spot" else
            "rho (scene units) from the axis of a cylinder light, drawn with "
            "density proportional to x A(x) dx")
    with open(out_path, "w") as fh:
        fh.write(header([
            "Exact inverse CDF of %s: CDF(s*) = u." % what,
            "Generated by scripts/emission-fixtures.sh (mpmath %s, mp.dps = %d); "
            "see README.md." % (mpmath.__version__, QUANTILE_DPS),
            "Parameters and u are exact f32 values; results to %d significant "
            "digits." % DIGITS,
            "Check against the exact antiderivative: worst relative error "
            "%s." % mpmath.nstr(worst, 3),
            columns,
        ]))
        for r in results:
            for row in r["rows"]:
                fh.write("%s %s\n" % (param_text(r["params"]), row))
    log("  %s quantiles: %d cases, %d rows, worst rel error %s"
        % (kind, len(results), n_rows, mpmath.nstr(worst, 3)))
    return dict(rows=n_rows, cases=len(results), worst=worst)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    start = time.time()

    def log(msg):
        print(msg, flush=True)

    log("mpmath %s (backend %s), %d worker(s)"
        % (mpmath.__version__, mpmath.libmp.BACKEND, args.jobs))
    spot_cases = spot_power_cases()
    cyl_cases = cylinder_power_cases()
    with Pool(args.jobs) as pool:
        sp = run_power(pool, "spot", spot_cases,
                       os.path.join(args.out, "spot_power.txt"),
                       "radius_deg falloff_deg tightness power", log)
        cp = run_power(pool, "cylinder", cyl_cases,
                       os.path.join(args.out, "cylinder_power.txt"),
                       "radius falloff tightness power", log)
        sq = run_quantiles(pool, "spot", SPOT_QUANTILE_CASES,
                           os.path.join(args.out, "spot_quantile.txt"),
                           "radius_deg falloff_deg tightness u theta_rad "
                           "versine", log)
        cq = run_quantiles(pool, "cylinder", CYLINDER_QUANTILE_CASES,
                           os.path.join(args.out, "cylinder_quantile.txt"),
                           "radius falloff tightness u rho", log)
    log("summary:")
    for name, r in (("spot_power.txt", sp), ("cylinder_power.txt", cp)):
        log("  %s: %d rows; closed forms worst rel %s (%d cases); exact "
            "antiderivative worst rel %s; second quadrature worst rel %s "
            "(%d cases)" % (name, r["rows"], mpmath.nstr(r["closed"], 3),
                            r["n_closed"], mpmath.nstr(r["exact"], 3),
                            mpmath.nstr(r["second"], 3), r["n_second"]))
    for name, r in (("spot_quantile.txt", sq), ("cylinder_quantile.txt", cq)):
        log("  %s: %d rows (%d lights); worst relative error %s"
            % (name, r["rows"], r["cases"], mpmath.nstr(r["worst"], 3)))
    log("done in %.0f s" % (time.time() - start))


if __name__ == "__main__":
    sys.exit(main())
