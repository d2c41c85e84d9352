"""Render POV-Ray 3.7 area-light, parallel-light and soft-shadow fixtures.

The second fixture family, written to tests/fixtures/povray/area/ (format:
tests/fixtures/povray/area/README.md). Called by scripts/povray_fixtures.py
(`--area-out`), which owns the scene machinery reused here: the camera,
the plane orientations, the pixel-to-point mapping (checked there by the
`mapping_point_*` cases) and the 16-bit PPM reader. Standard library only.

Every case is a 32 x 32 orthographic view, straight down, of the white floor
`plane { y, 0 }` lit by one light whose axis crosses the floor obliquely, and
all 1024 pixels are kept. Nothing is jittered, so the renders are
deterministic.

Besides writing the fixtures, the script checks every pixel against an
independent f64 transcription of POV-Ray 3.7's lighting code (printed as a
summary, never stored). The rules, from source/backend/render/trace.cpp and
source/backend/lighting/point.cpp of the 3.7-stable branch:

- ComputeOneWhiteLightRay(jitter): the lightlet is Center + jitter. A spot
  or point light's ray is L = normalize(lightlet - X), depth |lightlet - X|.
  A cylinder's ray is L = normalize(lightlet - Points_At) and its depth the
  projection of (lightlet - X) on L. Parallel lights then replace this: an
  area light's L becomes normalize(lightlet - Points_At) and the depth is
  scaled by the cosine between the two directions (so it is the projection
  of (lightlet - X) on the new L); a single light's L becomes -Direction
  and the depth (X - Center) . Direction, which may be negative.
- Attenuate_Light(ray, depth): spot: cos = -(L . Direction) but only if
  depth > 0 (not negated otherwise), then 0 if cos <= 0, else
  cos^tightness * cubic_spline(Falloff, Radius, cos) inside the band.
  Cylinder: measured from the *centre* and its axis (ray.Origin - Center),
  whatever the lightlet. Then the fade 2 / (1 + (depth / d)^p) when p > 0
  and |d| > 1e-10, with the (possibly per-lightlet) depth.
- area_illumination on (ComputeFullAreaDiffuseLight): the sum over the
  size1 x size2 lightlets (v outer, u inner) of colour/(size1 size2) *
  attenuation * N.L, skipping lightlets with N.L < 1e-10; lightlet (u, v)
  sits at Center + axis1 (u/(size1-1) - 1/2) + axis2 (v/(size2-1) - 1/2)
  (0 for a size of 1), or for `circular` at the square (u/(size1-1) - 1/2
  + 0.001, v/(size2-1) - 1/2 + 0.001) pushed out to its circle by
  max(|u'|, |v'|) / |(u', v')|. `orient` replaces the axes, per surface
  point, by |axis1| * normalize(L x t) and |axis1| * normalize(L x axis1'),
  L the centre ray, t = <0,1,0> when ||L.z| - 1| < 0.01, else <0,0,1>.
  The light colour is not attenuated before this (ComputeOneLightRay), and
  the per-point back-face test is skipped.
- area_illumination off (the default), or no area light: the centre ray's
  attenuation * N.L; nothing if the attenuated colour is below 1e-10 or
  N.L < 1e-10.
- Shadows (TraceAreaLightShadowRay): the light colour (attenuated at the
  centre unless area_illumination is on) times a visibility found by
  recursive subdivision of the lightlet grid: a block averages its four
  corner samples, and splits into quarters (at floor/ceil of the midpoint)
  while it is wider than two samples and its level is below `adaptive`
  (default 100) or two neighbouring corners differ by more than 0.1 in
  colour distance (|dr| + |dg| + |db|). With area_illumination on, that
  visibility then scales the lightlet sum above.
"""

import math
import os

import povray_fixtures as pf

WIDTH = HEIGHT = 32
PLANE = "y"  # the floor plane { y, 0 }, camera on +y
EPSILON = 1e-10  # configbackend.h
SMALL_TOLERANCE = 1e-3  # configbackend.h: shadow hits nearer than this are ignored
SHADOW_TOLERANCE = 1e-3  # trace.cpp
DEFAULT_ADAPTIVE = 100  # point.cpp, LightSource::LightSource()
DEFAULTS = {"spot": (30.0, 45.0, 0.0), "cylinder": (0.75, 1.0, 0.0),
            "point": (0.0, 0.0, 0.0)}
# A case fails the check above this many 16-bit steps.
LIMIT_STEPS = 1.0

add, sub, scale, dot, norm, unit, fmt, vec = (
    pf.add, pf.sub, pf.scale, pf.dot, pf.norm, pf.unit, pf.fmt, pf.vec)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


# --- cases ----------------------------------------------------------------

def case(name, kind, location, point_at=None, radius=None, falloff=None,
         tightness=None, fade=None, color=1.0, parallel=False, area=None,
         circular=False, orient=False, illumination=False, adaptive=None,
         sphere=None, centre=(0, 0, 0), size=16.0, proves=""):
    """One fixture. Keyword values of None/False are left out of the SDL, so
    POV-Ray's defaults apply. `area` is (axis1, axis2, size1, size2);
    `illumination` writes `area_illumination on`; `sphere` is (centre,
    radius) of an invisible (`no_image`) occluder; `centre` and `size` (a
    power of two) place the square view on the floor; `proves` says what
    the case is for (written as a comment into the fixture)."""
    if (circular or orient) and area is None:
        raise SystemExit("%s: circular/orient need an area light" % name)
    if circular and min(area[2], area[3]) <= 1:
        raise SystemExit("%s: POV-Ray rejects circular with a size of 1" % name)
    return dict(name=name, kind=kind, location=location, point_at=point_at,
                radius=radius, falloff=falloff, tightness=tightness, fade=fade,
                color=color, parallel=parallel, area=area, circular=circular,
                orient=orient, illumination=illumination, adaptive=adaptive,
                sphere=sphere, plane=PLANE, centre=centre, size=size,
                proves=proves)


# The oblique spot most cases share: its axis meets the floor at (1, 0, 1)
# at about 50 degrees from the vertical, so the footprint is an ellipse.
SPOT_AT, SPOT_TO = (-3, 6, -2), (1, 0, 1)
FLAT2 = ((2, 0, 0), (0, 0, 2))  # 2 x 2 square lying flat, above the floor


def cases():
    c = []
    area = lambda name, kind, **kw: c.append(case("area_" + name, kind, **kw))
    par = lambda name, kind, **kw: c.append(case("parallel_" + name, kind, **kw))
    shadow = lambda name, kind, **kw: c.append(case("shadow_" + name, kind, **kw))
    spot = dict(location=SPOT_AT, point_at=SPOT_TO, centre=(1, 0, 1), size=16)

    # 1. Full area illumination (area_illumination on), no occluder: every
    #    lightlet is attenuated on its own and its N.L used.
    for s1, s2 in ((1, 1), (2, 2), (3, 5), (9, 9)):
        area("spot_%dx%d" % (s1, s2), "spot", radius=20, falloff=35,
             area=FLAT2 + (s1, s2), illumination=True, **spot,
             proves="lightlet grid %dx%d: %s" % (s1, s2, "equals the single light"
                                                  if s1 * s2 == 1 else
                                                  "cone band blurred by the lightlets"))
    area("spot_3x3_oblique_axes", "spot", radius=20, falloff=35,
         area=((1.5, 0, 0.5), (0, 1, 1), 3, 3), illumination=True, **spot,
         proves="axes neither axis-aligned nor orthogonal nor horizontal")
    area("spot_5x5_t7.3_bands", "spot", radius=15, falloff=30, tightness=7.3,
         area=FLAT2 + (5, 5), illumination=True, **spot,
         proves="tightness and the band per lightlet, against the centre axis")
    area("spot_5x5_circular", "spot", radius=20, falloff=35,
         area=FLAT2 + (5, 5), circular=True, illumination=True, **spot,
         proves="the circular mapping of the grid, with its +0.001 offset")
    area("spot_5x5_circular_orient", "spot", radius=20, falloff=35,
         area=((2.5, 0, 0), (0, 0, 2.5), 5, 5), circular=True, orient=True,
         illumination=True, **spot,
         proves="orient: the disc faces each surface point")
    area("spot_5x5_fade_d4_n2", "spot", radius=25, falloff=40, fade=(4, 2),
         color=0.5, area=FLAT2 + (5, 5), illumination=True, **spot,
         proves="classic fade with each lightlet's own distance")
    area("spot_5x5_fade_d8_n1", "spot", radius=25, falloff=40, fade=(8, 1),
         color=0.5, area=FLAT2 + (5, 5), illumination=True, **spot,
         proves="fade_power 1 with each lightlet's own distance")
    cyl = dict(location=(-3, 4, -1), point_at=(0, 0, 1), centre=(0, 0, 1), size=8)
    area("cylinder_3x3_r1_f2.5_t1.5", "cylinder", radius=1, falloff=2.5,
         tightness=1.5, area=FLAT2 + (3, 3), illumination=True, **cyl,
         proves="cylinder profile from the centre axis; N.L per lightlet "
                "along lightlet - point_at")
    area("cylinder_2x5_r0.5_f2_t2", "cylinder", radius=0.5, falloff=2,
         tightness=2, area=((1.5, 0, 0), (0, 0.5, 2), 2, 5), illumination=True,
         **cyl, proves="uneven 2x5 grid, one axis tilted out of the floor's "
                       "plane")
    area("cylinder_3x3_fade_d4_n2", "cylinder", radius=1.5, falloff=2.5,
         fade=(4, 2), color=0.5, area=((3, 0, 0), (0, 0, 3), 3, 3),
         illumination=True, **cyl,
         proves="per-lightlet fade: depth = (lightlet - X) . "
                "normalize(lightlet - point_at)")
    area("point_3x3_fade_d4_n2", "point", location=(-2, 3, -1), fade=(4, 2),
         color=0.5, area=FLAT2 + (3, 3), illumination=True, centre=(0, 0, 0),
         size=16, proves="point area light, fade per lightlet")
    area("point_5x5_orient_fade_d4_n2", "point", location=(2, 2.5, -1),
         fade=(4, 2), color=0.5, area=((3, 0, 0), (0, 3, 0), 5, 5),
         orient=True, illumination=True, centre=(0, 0, 0), size=16,
         proves="low point light: orient (no circular keyword; the parser "
                "makes it circular) turns a 3-unit disc to face each point")
    area("spot_5x5_illumination_off", "spot", radius=20, falloff=35,
         area=FLAT2 + (5, 5), **spot,
         proves="without area_illumination an unoccluded area light is the "
                "single light")

    # 2. Parallel lights. The location is off the pixel grid so that no
    #    lightlet's cut ((X - lightlet) . axis = 0) runs through a pixel
    #    centre, where the side it falls on would be a rounding accident.
    beam = dict(location=(-2.1, 3.05, 0.3), point_at=(2, 0, 0.5), centre=(0, 0, 0),
                size=16)
    par("spot_r10_f20_t5", "spot", radius=10, falloff=20, tightness=5,
        parallel=True, **beam,
        proves="a parallel spot loses its cone: N.L = N.(-axis) "
               "where (X - location) . axis > 0, 0 behind")
    par("point_fade_d4_n2", "point", fade=(4, 2), color=0.5, parallel=True,
        **beam, proves="parallel point light: no cut, fade by the signed "
                       "axial distance")
    par("cylinder_r1_f3_fade_d4_n2", "cylinder", location=(-3, 4, -1),
        point_at=(0, 0, 1), radius=1, falloff=3, fade=(4, 2), color=0.5,
        parallel=True, centre=(0, 0, 1), size=8,
        proves="`parallel` on a cylinder changes nothing (the parser sets it)")
    par("area_spot_3x3_r3_f8_fade_d4_n2", "spot", radius=3, falloff=8,
        fade=(4, 2), color=0.5, parallel=True,
        area=((1, 0, 0), (0, 0, 1), 3, 3), illumination=True, **beam,
        proves="area + parallel: each lightlet shines along lightlet - "
               "point_at, with its own cut, cone factor and fade")

    # 3. Soft shadows: an invisible sphere between an area spot and the
    #    floor, smaller than the light as seen from the floor, so there is
    #    no umbra and a block's four corners can all see the light while
    #    lightlets inside it are blocked: that is where `adaptive` shows.
    occluder = ((-1, 3, 0), 0.5)
    square4 = ((4, 0, 0), (0, 0, 4))
    sh = dict(location=(-3, 6, -2), point_at=(1, 0, 1), radius=30, falloff=50,
              sphere=occluder, centre=(1, 0, 2), size=8)
    variants = [(5, 5, a) for a in (0, 1, 2)] + [(9, 9, a) for a in (0, 1, 2)]
    for on in (True, False):
        for s1, s2, a in variants:
            shadow("spot_%dx%d_%s_a%d" % (s1, s2, "on" if on else "off", a), "spot",
                   area=square4 + (s1, s2), illumination=on, adaptive=a, **sh,
                   proves="penumbra, adaptive %d, area_illumination %s%s"
                          % (a, "on" if on else "off",
                             " (5x5: level 2 already reaches single samples)"
                             if (s1, a) == (5, 2) else ""))
    shadow("spot_4x4_on_a0", "spot", area=square4 + (4, 4), illumination=True,
           adaptive=0, **sh,
           proves="4x4: the first split gives halves 0-1 and 2-3, which share "
                  "no sample; adaptive 0 splits only where corners differ")
    shadow("spot_4x4_off_a1", "spot", area=square4 + (4, 4), adaptive=1, **sh,
           proves="4x4 fully split: all 16 samples weigh the same")
    shadow("spot_6x6_on_default", "spot", area=square4 + (6, 6), illumination=True,
           **sh, proves="6x6, adaptive left out (100): halves 0-2 and 3-5, "
                        "sample weights 1 2 1 1 2 1 per axis, not the mean")
    shadow("spot_9x9_on_a0_dim", "spot", area=square4 + (9, 9),
           illumination=True, adaptive=0, **dict(sh, color=0.03),
           proves="the 0.1 split threshold is in colour units: at colour 0.03 "
                  "corners never differ enough, so adaptive 0 never splits")
    shadow("point_5x5_circular_on_a1", "point", location=(-3, 6, -2),
           area=square4 + (5, 5), circular=True, illumination=True, adaptive=1,
           sphere=occluder, centre=(1, 0, 2), size=8,
           proves="circular point area light behind a sphere")
    return c


# --- effective values -------------------------------------------------------

def effective(cs):
    """What POV-Ray uses after parsing (Parse_Light_Source, Post_Process):
    radius, falloff, tightness with defaults; parallel (cylinders always);
    circular (orient forces it); orient; area_illumination; adaptive."""
    d = DEFAULTS[cs["kind"]]
    r, f, t = (float(dflt if v is None else v) for v, dflt in
               zip((cs["radius"], cs["falloff"], cs["tightness"]), d))
    has_area = cs["area"] is not None
    return dict(radius=r, falloff=f, tightness=t,
                parallel=cs["parallel"] or cs["kind"] == "cylinder",
                # Post_Process: orient forces circular, and circular needs
                # more than one sample per axis (case() rejects an explicit
                # circular with a size of 1, as Parse_Light_Source does).
                circular=(has_area and (cs["circular"] or cs["orient"])
                          and min(cs["area"][2:]) > 1),
                orient=has_area and cs["orient"],
                illumination=has_area and cs["illumination"],
                adaptive=DEFAULT_ADAPTIVE if cs["adaptive"] is None else cs["adaptive"])


class Light:
    """The fields of POV-Ray's LightSource that lighting reads, in f64."""

    def __init__(self, cs):
        e = effective(cs)
        self.kind, self.center, self.color = cs["kind"], cs["location"], cs["color"]
        self.points_at = cs["point_at"] if cs["point_at"] is not None else (0, 0, 1)
        d = sub(self.points_at, self.center)
        self.direction = scale(d, 1.0 / norm(d)) if norm(d) > EPSILON else d
        self.parallel, self.circular, self.orient = e["parallel"], e["circular"], e["orient"]
        self.full_area = e["illumination"]
        self.adaptive = e["adaptive"]
        if self.kind == "spot":  # the parser stores cosines
            self.radius = math.cos(math.radians(e["radius"]))
            self.falloff = math.cos(math.radians(e["falloff"]))
        else:
            self.radius, self.falloff = e["radius"], e["falloff"]
        self.coeff = e["tightness"]
        self.fade = cs["fade"] if cs["fade"] is not None else (0.0, 0.0)
        if cs["area"] is not None:
            self.axis1, self.axis2, self.size1, self.size2 = cs["area"]
        else:
            self.axis1 = self.axis2 = None
            self.size1 = self.size2 = 0
        self.sphere = cs["sphere"]


def white_ray(light, x, jitter=(0, 0, 0)):
    """ComputeOneWhiteLightRay: (unit direction towards the light, depth)."""
    center = add(light.center, jitter)
    if light.kind == "cylinder":
        d = sub(center, light.points_at)
        depth = dot(sub(center, x), d) / norm(d)
        d = unit(d)
    else:
        d = sub(center, x)
        depth = norm(d)
        d = scale(d, 1.0 / depth)
    if light.parallel:
        if light.axis1 is not None:
            v1 = unit(sub(center, light.points_at))
            depth *= dot(v1, d)
            d = v1
        else:
            depth *= -dot(light.direction, d)
            d = scale(light.direction, -1.0)
    return d, depth


def cubic_spline(low, high, pos):
    if pos < low:
        return 0.0
    if pos >= high:
        return 1.0
    pos = (pos - low) / (high - low)
    return (3 - 2 * pos) * pos * pos


def attenuate(light, x, d, depth):
    """Attenuate_Light for the ray from x along d with this depth."""
    a = 1.0
    if light.kind == "spot":
        cos_t = dot(d, light.direction)
        if depth > 0.0:
            cos_t = -cos_t
        if cos_t <= 0.0:
            return 0.0
        a = cos_t ** light.coeff
        if light.radius > 0.0 and cos_t < light.radius:
            a *= cubic_spline(light.falloff, light.radius, cos_t)
    elif light.kind == "cylinder":
        v1 = sub(x, light.center)  # the centre, not the lightlet
        k = dot(v1, light.direction)
        if k <= 0.0:
            return 0.0
        length = norm(sub(v1, scale(light.direction, k)))
        if length >= light.falloff:
            return 0.0
        dist = 1.0 - length / light.falloff
        a = dist ** light.coeff
        if light.radius > 0.0 and length > light.radius:
            a *= cubic_spline(0.0, 1.0 - light.radius / light.falloff, dist)
    if a > 0.0:
        d0, power = light.fade
        if power > 0.0 and abs(d0) > EPSILON:
            a *= 2.0 / (1.0 + (depth / d0) ** power)
    return a


def axes_at(light, x, t_z):
    """The area light's axes at surface point x; `orient` turns them to face
    x. `t_z` is the z of the fallback vector, 0.1 in
    ComputeFullAreaDiffuseLight and 1 in TraceAreaLightShadowRay (same
    direction after normalising)."""
    if not light.orient:
        return light.axis1, light.axis2
    d, _ = white_ray(light, x)
    length = norm(light.axis1)
    t = (0.0, 1.0, 0.0) if abs(abs(d[2]) - 1.0) < 0.01 else (0.0, 0.0, t_z)
    a1 = unit(cross(d, t))
    a2 = unit(cross(d, a1))
    return scale(a1, length), scale(a2, length)


def jitter(light, u, v, a1, a2):
    """Offset of lightlet (u, v) from the centre (no `jitter` keyword)."""
    ju, jv = float(u), float(v)
    if light.circular:
        ju = ju / (light.size1 - 1) - 0.5 + 0.001
        jv = jv / (light.size2 - 1) - 0.5 + 0.001
        f = max(abs(ju), abs(jv)) / math.sqrt(ju * ju + jv * jv)
        return add(scale(a1, ju * f), scale(a2, jv * f))
    o1 = scale(a1, ju / (light.size1 - 1) - 0.5) if light.size1 > 1 else (0, 0, 0)
    o2 = scale(a2, jv / (light.size2 - 1) - 0.5) if light.size2 > 1 else (0, 0, 0)
    return add(o1, o2)


def blocked(light, x, d, depth):
    """TracePointLightShadowRay against the sphere: a hit between the
    tolerances and the depth."""
    if light.sphere is None:
        return False
    c, r = light.sphere
    oc = sub(x, c)
    b = dot(oc, d)
    disc = b * b - (dot(oc, oc) - r * r)
    if disc <= 0.0:
        return False
    s = math.sqrt(disc)
    for t in (-b - s, -b + s):
        if max(SMALL_TOLERANCE, SHADOW_TOLERANCE) < t < depth - SHADOW_TOLERANCE:
            return True
    return False


def visibility(light, x, colour):
    """TraceAreaLightShadowRay: the shadowed light colour (grey) for light
    colour `colour`, by the recursive corner subdivision."""
    a1, a2 = axes_at(light, x, 1.0)
    grid = {}

    def sample(u, v):
        if (u, v) not in grid:
            d, depth = white_ray(light, x, jitter(light, u, v, a1, a2))
            grid[(u, v)] = 0.0 if blocked(light, x, d, depth) else colour
        return grid[(u, v)]

    def block(u1, v1, u2, v2, level):
        s = [sample(u1, v1), sample(u2, v1), sample(u1, v2), sample(u2, v2)]
        if u2 - u1 > 1 or v2 - v1 > 1:
            differ = any(3 * abs(s[p] - s[q]) > 0.1
                         for p, q in ((0, 1), (1, 3), (3, 2), (2, 0)))
            if level < light.adaptive or differ:
                mu_lo, mu_hi = math.floor((u1 + u2) / 2), math.ceil((u1 + u2) / 2)
                mv_lo, mv_hi = math.floor((v1 + v2) / 2), math.ceil((v1 + v2) / 2)
                s = [block(u1, v1, mu_lo, mv_lo, level + 1),
                     block(mu_hi, v1, u2, mv_lo, level + 1),
                     block(u1, mv_hi, mu_lo, v2, level + 1),
                     block(mu_hi, mv_hi, u2, v2, level + 1)]
        return sum(s) * 0.25

    return block(0, 0, light.size1 - 1, light.size2 - 1, 0)


def reference(light, x, normal=(0, 1, 0)):
    """(pixel value in [0, 1] before clipping, visible fraction) at x."""
    d, depth = white_ray(light, x)
    if light.full_area:
        colour = light.color  # ComputeOneLightRay: attenuation 1 for now
    else:
        colour = light.color * attenuate(light, x, d, depth)
        if colour < EPSILON:
            return 0.0, 1.0
        if dot(normal, d) < EPSILON:  # back-face test on the centre ray
            return 0.0, 1.0
    shadowed = colour
    if light.axis1 is not None:
        shadowed = visibility(light, x, colour)
    frac = shadowed / colour
    if shadowed <= EPSILON:
        return 0.0, frac
    if not light.full_area:
        return shadowed * dot(normal, d), frac
    a1, a2 = axes_at(light, x, 0.1)
    total, n = 0.0, light.size1 * light.size2
    for v in range(light.size2):
        for u in range(light.size1):
            dl, depthl = white_ray(light, x, jitter(light, u, v, a1, a2))
            nl = dot(normal, dl)
            if nl < EPSILON:
                continue
            total += shadowed / n * attenuate(light, x, dl, depthl) * nl
    return total, frac


# --- SDL --------------------------------------------------------------------

def light_sdl(cs):
    items = []
    if cs["kind"] != "point":
        items.append("spotlight" if cs["kind"] == "spot" else "cylinder")
    if cs["parallel"]:
        items.append("parallel")  # before point_at: a point light needs it first
    if cs["point_at"] is not None:
        items.append("point_at %s" % vec(cs["point_at"]))
    for key in ("radius", "falloff", "tightness"):
        if cs[key] is not None:
            items.append("%s %s" % (key, fmt(cs[key])))
    if cs["fade"] is not None:
        items.append("fade_distance %s fade_power %s" % tuple(fmt(v) for v in cs["fade"]))
    if cs["area"] is not None:
        a1, a2, s1, s2 = cs["area"]
        items.append("area_light %s, %s, %d, %d" % (vec(a1), vec(a2), s1, s2))
        items += [word for word in ("circular", "orient") if cs[word]]
        if cs["adaptive"] is not None:
            items.append("adaptive %d" % cs["adaptive"])
        if cs["illumination"]:
            items.append("area_illumination on")
    return "light_source { %s color rgb %s %s }" % (
        vec(cs["location"]), fmt(cs["color"]), " ".join(items))


def object_sdl(cs):
    if cs["sphere"] is None:
        return None
    c, r = cs["sphere"]
    return ("sphere { %s, %s pigment { rgb 1 } finish { ambient 0 diffuse 0 } "
            "no_image }" % (vec(c), fmt(r)))


def scene_sdl(cs):
    loc, right, up = pf.camera(cs)
    n = pf.PLANES[PLANE]["normal"]
    lines = [
        "// %s (generated by scripts/povray_area_fixtures.py)" % cs["name"],
        "global_settings { assumed_gamma 1.0 }",
        "camera { orthographic location %s direction %s right %s up %s }"
        % (vec(loc), vec(scale(n, -1)), vec(right), vec(up)),
        light_sdl(cs),
    ]
    if object_sdl(cs):
        lines.append(object_sdl(cs))
    lines += ["plane { y, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 "
              "specular 0 phong 0 reflection 0 } }", ""]
    return "\n".join(lines)


# --- fixtures ---------------------------------------------------------------

def header(cs):
    e = effective(cs)
    d0, power = cs["fade"] if cs["fade"] is not None else (0, 0)
    three = lambda v: " ".join(fmt(x) for x in v)
    if cs["area"] is None:
        area = "none"
    else:
        a1, a2, s1, s2 = cs["area"]
        area = "%s %s %d %d" % (three(a1), three(a2), s1, s2)
    if cs["point_at"] is None:
        point_at = "none"
    else:
        point_at = three(cs["point_at"])
    sphere = "none" if cs["sphere"] is None else "%s %s" % (
        three(cs["sphere"][0]), fmt(cs["sphere"][1]))
    return [
        "case %s" % cs["name"],
        "light %s" % cs["kind"],
        "location %s" % three(cs["location"]),
        "point_at %s" % point_at,
        "radius %s" % fmt(e["radius"]),
        "falloff %s" % fmt(e["falloff"]),
        "tightness %s" % fmt(e["tightness"]),
        "fade_distance %s" % fmt(d0),
        "fade_power %s" % fmt(power),
        "color %s" % fmt(cs["color"]),
        "parallel %d" % e["parallel"],
        "area %s" % area,
        "circular %d" % e["circular"],
        "orient %d" % e["orient"],
        "area_illumination %d" % e["illumination"],
        "adaptive %d" % e["adaptive"],
        "sphere %s" % sphere,
        "normal %s" % three(pf.PLANES[PLANE]["normal"]),
        "image %d %d" % (WIDTH, HEIGHT),
        "view_size %s" % fmt(cs["size"]),
        "centre %s" % three(cs["centre"]),
        "sdl %s" % light_sdl(cs),
        "sdl_object %s" % (object_sdl(cs) or "none"),
    ]


def fragile(light, x, value, h=1e-9):
    """Whether moving x by h in x or z changes the reference by more than
    half a step: a pixel centre on a discontinuity (a cut, a hard edge, a
    shadow boundary of one lightlet), where the renderer's rounding decides."""
    for dx, dz in ((h, 0), (-h, 0), (0, h), (0, -h)):
        moved, _ = reference(light, (x[0] + dx, x[1], x[2] + dz))
        if abs(moved - value) * 65535.0 > 0.5:
            return True
    return False


def process(povray, cs, workdir, outdir):
    """Render one case, write its fixture, and return its summary."""
    img = pf.render(povray, cs, workdir, sdl=scene_sdl(cs), width=WIDTH, height=HEIGHT)
    bare = None
    if cs["sphere"] is not None:  # the same light without the occluder
        free = dict(cs, sphere=None, name=cs["name"] + "_free")
        bare = pf.render(povray, free, workdir, sdl=scene_sdl(free),
                         width=WIDTH, height=HEIGHT)
    light = Light(cs)
    single = Light(dict(cs, area=None, circular=False, orient=False, sphere=None))
    rows, worst, clipped, lit, blur, pen_ref, pen_px, ties = [], 0.0, 0, 0, 0, 0, 0, 0
    for j in range(HEIGHT):
        for i in range(WIDTH):
            x = pf.surface_point(cs, i, j, width=WIDTH, height=HEIGHT)
            pixel = img[j][i]
            value, frac = reference(light, x)
            worst = max(worst, abs(min(value, 1.0) * 65535.0 - pixel))
            clipped += pixel == 65535
            ties += fragile(light, x, value)
            lit += pixel > 0
            if abs(reference(single, x)[0] - value) * 65535.0 > 16:
                blur += 1  # visibly different from the single light
            pen_ref += 0.0 < frac < 1.0
            if bare is not None:
                pen_px += 0 < pixel < bare[j][i]
            rows.append((x, pixel))
    path = os.path.join(outdir, cs["name"] + ".txt")
    with open(path, "w") as fh:
        fh.write("# POV-Ray 3.7 render, written by scripts/povray-fixtures.sh; "
                 "format: README.md\n")
        if cs["proves"]:
            fh.write("# %s\n" % cs["proves"])
        for line in header(cs):
            fh.write(line + "\n")
        fh.write("columns x z pixel\n")
        for x, pixel in rows:
            fh.write("%s %s %d\n" % (fmt(x[0]), fmt(x[2]), pixel))
        fh.write("end\n")
    return dict(worst=worst, clipped=clipped, ties=ties, lit=lit, blur=blur,
                pen_ref=pen_ref, pen_px=pen_px if bare is not None else None)


SUMMARY_HELP = """\
Area family: all 1024 pixels of each case against the f64 transcription.
  |diff|    max |reference - pixel| in 16-bit steps (fails above %g)
  clip      pixels at 65535 (must be 0)
  tie       pixel centres on a discontinuity of the reference (must be 0)
  lit       pixels above 0
  blur      pixels more than 16 steps off the same light without area_light
            and occluder
  penumbra  pixels 0 < visibility < 1 by the reference / pixels with
            0 < pixel < the same render without the sphere""" % LIMIT_STEPS


def run(povray, outdir, only, workdir):
    """Render the family (cases whose name contains `only`, if given); print
    the summary and return the names of failed cases."""
    os.makedirs(outdir, exist_ok=True)
    todo = [cs for cs in cases() if not only or only in cs["name"]]
    if not todo:
        return []
    print(SUMMARY_HELP)
    print("%-40s %6s %4s %4s %4s %4s %9s" % ("case", "|diff|", "clip", "tie",
                                             "lit", "blur", "penumbra"))
    failed = []
    for cs in todo:
        s = process(povray, cs, workdir, outdir)
        pen = "-" if s["pen_px"] is None else "%d/%d" % (s["pen_ref"], s["pen_px"])
        print("%-40s %6.3f %4d %4d %4d %4d %9s" % (
            cs["name"], s["worst"], s["clipped"], s["ties"], s["lit"], s["blur"], pen))
        if s["worst"] > LIMIT_STEPS or s["clipped"] or s["ties"]:
            failed.append(cs["name"])
    return failed
