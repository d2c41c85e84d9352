#!/usr/bin/env python3
"""Render light-attenuation fixtures with POV-Ray 3.7 and write them as text.

Called by scripts/povray-fixtures.sh; see tests/fixtures/povray/README.md for
the output format. Standard library only. `--out` renders the single-light
family below; `--area-out` the area-light, parallel and soft-shadow family
of scripts/povray_area_fixtures.py, which reuses this module's camera,
mapping and PPM reader (format: tests/fixtures/povray/area/README.md).

Every case renders one light over a white plane (`ambient 0 diffuse 1`,
nothing else in the finish) through an orthographic camera looking straight
at the plane, with linear 16-bit output and no antialiasing. A pixel is then
colour * A(X) * (N . L) quantised to 16 bits, where X is the surface point
under the pixel centre, N the plane normal facing the camera and L the unit
direction to the light (-axis for cylinder lights).

Pixel (i, j) (column i from the left, row j from the top) of a W x H image
maps to the ray origin

    camera_location + ((i + 0.5) / W - 0.5) * right + (0.5 - (j + 0.5) / H) * up

i.e. pixel centres, y flipped. The `mapping_*` point-light cases check this
for every plane orientation used: a point light has A = 1, so the pixel is
just N . L, whose gradient reveals any sub-pixel offset (a shift of 1/1000
pixel already costs 2 quantisation steps at 64 x 64); the script aborts if
they do not match to quantisation.

The reference formulas below (from SEMANTICS.md) are used only to choose
which pixels to keep (a spread over the band, inside and outside regions)
and to print a summary; the fixtures store raw pixel values, never the
reference.
"""

import argparse
import math
import os
import subprocess
import sys
import tempfile

WIDTH = HEIGHT = 64
# Rows kept per case: this many from the smooth band, the fully lit region
# and the unlit region (short regions hand their quota on to the others).
QUOTAS = (("band", 200), ("in", 60), ("out", 40))
STEP = 1.0 / 65535.0
# A mapping check fails above this many 16-bit steps. Rounding alone gives
# 0.5; POV-Ray's single-precision colours add a few thousandths of a step.
MAPPING_LIMIT_STEPS = 0.51
# ...and it must fail, by far, for the mapping moved this many pixels in x
# or y, which proves the check discriminates sub-pixel offsets.
MAPPING_PROBE_SHIFT = 0.01

# Plane orientations: effective normal N (facing the camera and the light),
# camera direction (-N), and unit right / up vectors of the image.
PLANES = {
    "z": dict(normal=(0, 0, -1), right=(1, 0, 0), up=(0, 1, 0)),
    "x": dict(normal=(-1, 0, 0), right=(0, 0, 1), up=(0, 1, 0)),
    "y": dict(normal=(0, 1, 0), right=(1, 0, 0), up=(0, 0, 1)),
}
CAMERA_DISTANCE = 10.0


# --- small vector helpers -------------------------------------------------

def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(a, s):
    return tuple(x * s for x in a)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    return scale(a, 1.0 / norm(a))


# --- cases ----------------------------------------------------------------

def case(name, kind, location, point_at=None, radius=None, falloff=None,
         tightness=None, fade=None, color=1.0, plane="z", centre=(0, 0, 0),
         size=16.0, note=""):
    """`radius`, `falloff`, `tightness` of None are left out of the SDL
    (POV-Ray's defaults apply). `size` is the side of the square view in
    scene units; powers of two keep every pixel centre dyadic, so exact in
    both f64 and f32."""
    return dict(name=name, kind=kind, location=location, point_at=point_at,
                radius=radius, falloff=falloff, tightness=tightness,
                fade=fade, color=color, plane=plane, centre=centre,
                size=size, note=note)


SPOT_DEFAULTS = (30.0, 45.0, 0.0)
CYLINDER_DEFAULTS = (0.75, 1.0, 0.0)
TOP = (0, 0, -10)
O = (0, 0, 0)


def cases():
    c = []
    spot = lambda name, **kw: c.append(case("spot_" + name, "spot", **kw))
    cyl = lambda name, **kw: c.append(case("cylinder_" + name, "cylinder", **kw))
    fade = lambda name, **kw: c.append(case("fade_" + name, **kw))

    # Pixel-mapping checks: plain point lights, off-centre, one per plane.
    c.append(case("mapping_point_z", "point", (3, -2, -4), size=16))
    c.append(case("mapping_point_x", "point", (-3, 2.5, -1.5), plane="x", size=16))
    c.append(case("mapping_point_y", "point", (1.5, 4, -2.5), plane="y", size=16))

    # Spotlights straight down the plane normal unless said otherwise.
    spot("doc_r10_f20", location=TOP, point_at=O, radius=10, falloff=20, size=8,
         note="documentation example: full to 10 deg, smooth to 20 deg")
    spot("defaults", location=TOP, point_at=O, size=32,
         note="no radius/falloff/tightness: 30/45/0")
    spot("hard_edge_r15_f15", location=TOP, point_at=O, radius=15, falloff=15, size=8)
    spot("r25_gt_f15", location=TOP, point_at=O, radius=25, falloff=15, size=16,
         note="radius > falloff: hard edge at the radius")
    spot("r95_t0_tilted", location=(0, 0, -4), point_at=(4, 0, 0), radius=95,
         falloff=45, tightness=0, size=16, note="radius >= 90: only the 90 deg cut")
    spot("r120_t0_tilted", location=(0, 0, -4), point_at=(4, 1, 0), radius=120,
         falloff=130, tightness=0, size=16)
    spot("r95_t3_tilted", location=(0, 0, -4), point_at=(4, 0, 0), radius=95,
         falloff=100, tightness=3, size=16)
    spot("r120_f30_t10", location=TOP, point_at=O, radius=120, falloff=30,
         tightness=10, size=16, note="radius >= 90 > falloff: falloff ignored")
    spot("neg_r-20_f-30", location=TOP, point_at=O, radius=-20, falloff=-30, size=16)
    spot("mixed_r-20_f30", location=TOP, point_at=O, radius=-20, falloff=30, size=16)
    spot("mixed_r20_f-30_t2", location=TOP, point_at=O, radius=20, falloff=-30,
         tightness=2, size=16)
    spot("r0_f90_t5", location=TOP, point_at=O, radius=0, falloff=90, tightness=5,
         size=32, note="band spans the whole hemisphere")
    spot("r0_f90_t0", location=(0, 0, -4), point_at=O, radius=0, falloff=90,
         tightness=0, size=32)
    spot("r20_f95_tilted", location=(0, 0, -4), point_at=(4, 0, 0), radius=20,
         falloff=95, size=16, note="falloff >= 90: band runs on to the 90 deg cut")
    spot("r30_f120", location=(0, 0, -3), point_at=O, radius=30, falloff=120,
         tightness=1, size=32)
    for t in (0, 1, 7.3, 10, 50):
        spot("r20_f40_t%s" % str(t).replace(".", "p"), location=TOP, point_at=O,
             radius=20, falloff=40, tightness=t, size=16)
    spot("r95_t50", location=(0, 0, -4), point_at=O, radius=95, tightness=50,
         size=4, note="only tightness shapes the spot")
    # Narrow cones: the footprint is kept at a few dozen pixels by shrinking
    # the view, not by moving the light away.
    spot("narrow_r1_f2", location=(0, 0, -100), point_at=O, radius=1, falloff=2,
         size=8)
    spot("narrow_r0.1_f0.2", location=(0, 0, -100), point_at=O, radius=0.1,
         falloff=0.2, size=1)
    spot("narrow_r0.01_f0.02", location=(0, 0, -100), point_at=O, radius=0.01,
         falloff=0.02, size=0.125)
    spot("narrow_r0.001_f0.002", location=(0, 0, -100), point_at=O, radius=0.001,
         falloff=0.002, size=0.015625)
    spot("narrow_r0.5_f0.5", location=(0, 0, -100), point_at=O, radius=0.5,
         falloff=0.5, size=2, note="narrow hard edge")
    # Oblique spots: elliptical footprints.
    spot("oblique_r15_f25_t2", location=(-6, 2, -8), point_at=(1, -1, 0),
         radius=15, falloff=25, tightness=2, size=16)
    spot("oblique_r10_f30", location=(5, 5, -3), point_at=(-1, -2, 0), radius=10,
         falloff=30, size=32)
    spot("oblique_r5_f12_t1", location=(-2.5, -7.5, -6), point_at=(0.5, 0.25, 0),
         radius=5, falloff=12, tightness=1, size=16)
    # Other axes and planes.
    spot("axis_x_r12_f24", location=(-10, 0, 0), point_at=(0, 0, 0), radius=12,
         falloff=24, tightness=1, plane="x", size=16)
    spot("axis_y_r12_f24", location=(0, 10, 0), point_at=(0, 0, 0), radius=12,
         falloff=24, plane="y", size=16)
    spot("axis_xy_oblique", location=(-6, 3, 4), point_at=(0, -1, 1), radius=18,
         falloff=28, tightness=4, plane="x", size=16)
    spot("axis_y_oblique_r40_f60", location=(2, 5, -3), point_at=(-2, 0, 2),
         radius=40, falloff=60, plane="y", size=32)
    # Part of the plane behind the light (the 90 deg cut).
    spot("behind_cut_r120", location=(0, 0, -1), point_at=(1, 0, -1), radius=120,
         size=16, note="axis parallel to the plane: x < 0 is behind the light")
    spot("behind_cut_r60_f100_t1", location=(0, 0, -2), point_at=(1, 0.5, -1),
         radius=60, falloff=100, tightness=1, size=16)
    spot("behind_cut_r70_f85", location=(1, 0, -1.5), point_at=(2, 1, -1.75),
         radius=70, falloff=85, size=16)

    # Cylinder lights: radius/falloff are distances from the axis.
    cyl("defaults", location=TOP, point_at=O, size=4, note="no radius/falloff: 0.75/1")
    cyl("r1_f2", location=TOP, point_at=O, radius=1, falloff=2, size=8)
    cyl("r_eq_f_1.5", location=TOP, point_at=O, radius=1.5, falloff=1.5, size=4)
    cyl("r2_gt_f1", location=TOP, point_at=O, radius=2, falloff=1, size=4)
    cyl("r0_f2_t0", location=TOP, point_at=O, radius=0, falloff=2, tightness=0, size=8)
    cyl("r0_f2_t2", location=TOP, point_at=O, radius=0, falloff=2, tightness=2, size=8)
    cyl("r1_f2_t3", location=TOP, point_at=O, radius=1, falloff=2, tightness=3, size=8)
    cyl("oblique_r1_f2", location=(-4, 1, -8), point_at=(0, 0, 0), radius=1,
        falloff=2, size=8)
    cyl("oblique_r0.5_f2.5_t1.5", location=(3, 4, -6), point_at=(0, 0, 0),
        radius=0.5, falloff=2.5, tightness=1.5, size=16)
    cyl("behind_cut_oblique", location=(0, 0, -1), point_at=(2, 0, 1), radius=1,
        falloff=3, size=16, note="points with (X - L) . axis <= 0 are unlit")
    cyl("axis_x_r1_f1.5", location=(-10, 1, 1), point_at=(0, 0, 0), radius=1,
        falloff=1.5, plane="x", size=8)

    # Distance fade. Colour 0.5 keeps fade factors up to 2 below clipping.
    fade("point_d3_n1", kind="point", location=(1, 1, -5), fade=(3, 1), color=0.5,
         size=32)
    fade("point_d3_n2", kind="point", location=(1, 1, -5), fade=(3, 2), color=0.5,
         size=32)
    fade("point_d30_n2", kind="point", location=(1, 1, -5), fade=(30, 2), color=0.5,
         size=32, note="fade_distance beyond the scene: factor > 1")
    fade("point_d5_n1.5", kind="point", location=(-2, 1, -4), fade=(5, 1.5),
         color=0.5, size=32)
    fade("point_d0_n2", kind="point", location=(1, 1, -5), fade=(0, 2), color=0.5,
         size=32, note="fade_distance 0: no fade in 3.7")
    fade("spot_d4_n2", kind="spot", location=(0, 0, -6), point_at=O, radius=20,
         falloff=40, fade=(4, 2), color=0.5, size=16)
    fade("spot_d40_n1.5_t2", kind="spot", location=(-2, 0, -6), point_at=(1, 0, 0),
         radius=20, falloff=40, tightness=2, fade=(40, 1.5), color=0.5, size=16)
    fade("spot_d8_n1", kind="spot", location=(0, 0, -8), point_at=O, radius=30,
         falloff=50, fade=(8, 1), color=0.5, size=32)
    fade("cylinder_d4_n2", kind="cylinder", location=(-4, 0, -6), point_at=(4, 0, 0),
         radius=2, falloff=4, fade=(4, 2), color=0.5, size=16)
    fade("cylinder_d30_n1", kind="cylinder", location=(-4, 0, -6), point_at=(4, 0, 0),
         radius=2, falloff=4, fade=(30, 1), color=0.5, size=16)
    fade("cylinder_d5_n2.5_t1", kind="cylinder", location=(0, -3, -5),
         point_at=(0, 3, 0), radius=1, falloff=3, tightness=1, fade=(5, 2.5),
         color=0.5, size=16)
    return c


# --- reference (SEMANTICS.md), for selection and the summary only ----------

def smoothstep01(p):
    return p * p * (3.0 - 2.0 * p)


def effective(cs):
    if cs["kind"] == "point":
        return None, None, None
    defaults = SPOT_DEFAULTS if cs["kind"] == "spot" else CYLINDER_DEFAULTS
    vals = [cs[k] for k in ("radius", "falloff", "tightness")]
    return tuple(float(d if v is None else v) for v, d in zip(vals, defaults))


def reference(cs, x):
    """(attenuation without colour, region, N.L) at surface point x."""
    n = PLANES[cs["plane"]]["normal"]
    loc = cs["location"]
    d = sub(x, loc)
    region = "in"
    if cs["kind"] == "point":
        a, dist = 1.0, norm(d)
        nl = dot(n, scale(d, -1.0 / dist))
    else:
        r, f, t = effective(cs)
        axis = unit(sub(cs["point_at"], loc))
        if cs["kind"] == "spot":
            dist = norm(d)
            nl = dot(n, scale(d, -1.0 / dist))
            cos_t = dot(d, axis) / dist
            cr, cf = math.cos(math.radians(r)), math.cos(math.radians(f))
            if cos_t <= 0:
                a = 0.0
            else:
                a = cos_t ** t
                if cr > 0 and cos_t < cr:
                    if cos_t < cf:
                        a = 0.0
                    else:
                        a *= smoothstep01((cos_t - cf) / (cr - cf))
                        region = "band"
        else:
            nl = -dot(n, axis)
            k = dot(d, axis)
            dist = k
            rho = norm(sub(d, scale(axis, k)))
            if k <= 0 or rho >= f:
                a = 0.0
            else:
                q = 1.0 - rho / f
                a = q ** t
                if r > 0 and rho > r:
                    a *= smoothstep01(q / (1.0 - r / f))
                    region = "band"
    if a == 0.0:
        region = "out"
    elif cs["fade"] is not None:
        d0, power = cs["fade"]
        if power > 0 and abs(d0) > 1e-10:
            a *= 2.0 / (1.0 + (dist / d0) ** power)
    return a, region, nl


# --- rendering --------------------------------------------------------------

def fmt(v):
    """Shortest text that reads back as the same f64."""
    v = float(v)
    return str(int(v)) if v.is_integer() else repr(v)


def vec(v):
    return "<%s>" % ", ".join(fmt(x) for x in v)


def light_sdl(cs):
    items = []
    if cs["kind"] != "point":
        items.append("spotlight" if cs["kind"] == "spot" else "cylinder")
        items.append("point_at %s" % vec(cs["point_at"]))
        for key in ("radius", "falloff", "tightness"):
            if cs[key] is not None:
                items.append("%s %s" % (key, fmt(cs[key])))
    if cs["fade"] is not None:
        items.append("fade_distance %s fade_power %s" % tuple(fmt(v) for v in cs["fade"]))
    return "light_source { %s color rgb %s %s }" % (
        vec(cs["location"]), fmt(cs["color"]), " ".join(items))


def camera(cs):
    p = PLANES[cs["plane"]]
    s = cs["size"]
    loc = add(cs["centre"], scale(p["normal"], CAMERA_DISTANCE))
    return loc, scale(p["right"], s), scale(p["up"], s)


def scene_sdl(cs):
    loc, right, up = camera(cs)
    n = PLANES[cs["plane"]]["normal"]
    return "\n".join([
        "// %s (generated by scripts/povray_fixtures.py)" % cs["name"],
        "global_settings { assumed_gamma 1.0 }",
        "camera { orthographic location %s direction %s right %s up %s }"
        % (vec(loc), vec(scale(n, -1)), vec(right), vec(up)),
        light_sdl(cs),
        # The plane passes through `centre`; its normal faces the camera.
        "plane { %s, %s pigment { rgb 1 } finish { ambient 0 diffuse 1 "
        "specular 0 phong 0 reflection 0 } }" % (vec(n), fmt(dot(n, cs["centre"]))),
        "",
    ])


def read_ppm16(path):
    data = open(path, "rb").read()
    pos, tokens = 0, []
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        tokens.append(data[pos:end])
        pos = end
    pos += 1
    w, h, maxval = int(tokens[1]), int(tokens[2]), int(tokens[3])
    if tokens[0] != b"P6" or maxval != 65535:
        raise SystemExit("%s: expected a 16-bit P6 PPM" % path)
    px = data[pos:]
    img = []
    for j in range(h):
        row = []
        for i in range(w):
            o = (j * w + i) * 6
            r, g, b = (int.from_bytes(px[o + 2 * k:o + 2 * k + 2], "big") for k in range(3))
            if not r == g == b:
                raise SystemExit("%s: grey expected at %d,%d" % (path, i, j))
            row.append(r)
        img.append(row)
    return img


def render(povray, cs, workdir, sdl=None, width=WIDTH, height=HEIGHT):
    """Render `sdl` (default: scene_sdl(cs)) at width x height; the 16-bit
    red channel as rows of pixels, top row first."""
    pov = os.path.join(workdir, cs["name"] + ".pov")
    out = os.path.join(workdir, cs["name"] + ".ppm")
    with open(pov, "w") as fh:
        fh.write(scene_sdl(cs) if sdl is None else sdl)
    cmd = [povray, "-D", "-A", "-GA", "+W%d" % width, "+H%d" % height,
           "+FP16", "File_Gamma=1.0", "Dither=off", "+I" + pov, "+O" + out]
    res = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True)
    if res.returncode != 0 or not os.path.exists(out):
        sys.stderr.write(res.stdout + res.stderr)
        raise SystemExit("povray failed on %s" % cs["name"])
    return read_ppm16(out)


def surface_point(cs, i, j, shift=(0.0, 0.0), width=WIDTH, height=HEIGHT):
    """Surface point under pixel (i, j) of a width x height image; `shift`
    moves it by a fraction of a pixel (used only to show that the mapping
    check can tell)."""
    loc, right, up = camera(cs)
    n = PLANES[cs["plane"]]["normal"]
    u = (i + 0.5 + shift[0]) / width - 0.5
    v = 0.5 - (j + 0.5 + shift[1]) / height
    origin = add(add(loc, scale(right, u)), scale(up, v))
    # The ray runs along -N; step back onto the plane.
    return sub(origin, scale(n, dot(n, sub(origin, cs["centre"]))))


def spread(items, count):
    if count >= len(items):
        return list(items)
    return [items[(k * len(items)) // count] for k in range(count)]


def select(rows):
    by_region = {name: [r for r in rows if r["region"] == name] for name, _ in QUOTAS}
    chosen, spare = [], 0
    for name, quota in QUOTAS:
        quota += spare
        picked = spread(by_region[name], quota)
        spare = quota - len(picked)
        chosen += picked
    if spare:  # hand the leftover back to the earlier regions
        rest = [r for r in rows if r not in chosen]
        chosen += spread(rest, spare)
    return sorted(chosen, key=lambda r: (r["j"], r["i"]))


def header(cs):
    r, f, t = effective(cs)
    n = PLANES[cs["plane"]]["normal"]
    d0, power = cs["fade"] if cs["fade"] is not None else (0, 0)
    lines = ["case %s" % cs["name"], "light %s" % cs["kind"],
             "location %s" % " ".join(fmt(v) for v in cs["location"])]
    if cs["kind"] != "point":
        lines += ["point_at %s" % " ".join(fmt(v) for v in cs["point_at"]),
                  "radius %s" % fmt(r), "falloff %s" % fmt(f), "tightness %s" % fmt(t)]
    lines += ["fade_distance %s" % fmt(d0), "fade_power %s" % fmt(power),
              "color %s" % fmt(cs["color"]),
              "normal %s" % " ".join(fmt(v) for v in n),
              "image %d %d" % (WIDTH, HEIGHT), "view_size %s" % fmt(cs["size"]),
              "sdl %s" % light_sdl(cs)]
    if cs["note"]:
        lines.append("note %s" % cs["note"])
    return lines


def process(povray, cs, workdir, outdir):
    img = render(povray, cs, workdir)
    rows, worst = [], 0.0
    fades = cs["fade"] is not None
    for j in range(HEIGHT):
        for i in range(WIDTH):
            pixel = img[j][i]
            if fades and pixel == 65535:
                continue  # clipped: the true value may be above 1
            x = surface_point(cs, i, j)
            a, region, nl = reference(cs, x)
            dev = abs(cs["color"] * a * nl - pixel * STEP) / STEP
            worst = max(worst, dev)
            rows.append(dict(i=i, j=j, x=x, nl=nl, pixel=pixel, region=region, dev=dev))
    chosen = select(rows)
    path = os.path.join(outdir, cs["name"] + ".txt")
    with open(path, "w") as fh:
        fh.write("# POV-Ray 3.7 render, written by scripts/povray-fixtures.sh; "
                 "format: README.md\n")
        for line in header(cs):
            fh.write(line + "\n")
        fh.write("columns x y z nl pixel\n")
        for r in chosen:
            fh.write("%s %s\n" % (" ".join(fmt(v) for v in r["x"] + (r["nl"],)), r["pixel"]))
        fh.write("end\n")
    counts = {name: sum(1 for r in chosen if r["region"] == name) for name, _ in QUOTAS}
    return img, worst, max(r["dev"] for r in chosen), counts


def shifted_worst(cs, img, shift):
    """Largest deviation, in steps, with the pixel mapping moved by `shift`."""
    worst = 0.0
    for j in range(HEIGHT):
        for i in range(WIDTH):
            a, _, nl = reference(cs, surface_point(cs, i, j, shift))
            worst = max(worst, abs(cs["color"] * a * nl - img[j][i] * STEP) / STEP)
    return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--out", help="directory for the single-light family")
    ap.add_argument("--area-out", help="directory for the area-light family "
                    "(scripts/povray_area_fixtures.py)")
    ap.add_argument("--only", help="render only cases whose name contains this")
    args = ap.parse_args()
    if not args.out and not args.area_out:
        ap.error("give --out and/or --area-out")
    failed = []
    with tempfile.TemporaryDirectory(prefix="povray-fixtures-") as workdir:
        if args.out:
            failed += single_light_family(args.povray, args.out, args.only, workdir)
        if args.area_out and not failed:
            # The area module imports this one for the shared machinery; make
            # that import find this very module rather than a second copy.
            sys.modules.setdefault("povray_fixtures", sys.modules[__name__])
            sys.dont_write_bytecode = True  # no scripts/__pycache__
            import povray_area_fixtures
            area_failed = povray_area_fixtures.run(args.povray, args.area_out,
                                                   args.only, workdir)
            if area_failed:
                failed.append("area family off the reference or clipped: %s"
                              % ", ".join(area_failed))
    if failed:
        raise SystemExit("; ".join(failed))


def single_light_family(povray, outdir, only, workdir):
    """Render the single-light cases into `outdir`; print the summary and
    return a list of failure messages."""
    os.makedirs(outdir, exist_ok=True)
    todo = [cs for cs in cases() if not only or only in cs["name"]]
    if not todo:
        return []
    print("%-34s %9s %9s  rows band/in/out" % ("case", "all px", "kept px"))
    print("%-34s %9s %9s  (max |reference - pixel| in 16-bit steps)" % ("", "", ""))
    failed = []
    for cs in todo:
        img, worst, kept, counts = process(povray, cs, workdir, outdir)
        print("%-34s %9.4f %9.4f  %d/%d/%d" % (cs["name"], worst, kept, counts["band"],
                                             counts["in"], counts["out"]))
        if cs["name"].startswith("mapping_"):
            s = MAPPING_PROBE_SHIFT
            probes = [shifted_worst(cs, img, d) for d in ((s, 0), (-s, 0), (0, s), (0, -s))]
            print("%-34s   mapping moved by %g px: %s steps" % (
                "", s, " ".join("%.1f" % p for p in probes)))
            if worst > MAPPING_LIMIT_STEPS or min(probes) <= 2 * MAPPING_LIMIT_STEPS:
                failed.append(cs["name"])
    if failed:
        return ["pixel-to-point mapping check failed: %s" % ", ".join(failed)]
    return []


if __name__ == "__main__":
    main()
