#!/usr/bin/env python3
"""Writes the lighting conformance corpus (issue 20) into tests/passes/ as light_*.pass:
lit spheres and planes under directional, point and spot lights, attenuation, each
material term, shininess up to 128, the light model's ambient, two-sided lighting, the
local viewer, COLOR_MATERIAL's modes, NORMALIZE and RESCALE_NORMAL on scaled models, and
SPHERE_MAP texgen.  docs/lighting.md says what fixel computes.

    tools/passgen/gen_light.py [--out tests/passes]

Edit this script and regenerate rather than editing those files.

How the files stay comparable (docs/passes.md section 4):
- Geometry is object-space triangles through a frustum (positions and normals written
  with 10 decimals: fixel rounds them to S15.16, GL takes them as written), smooth
  shaded, depth tested; edges off the 1/16-pixel grid differ by a few pixels between the
  drivers as well, which the tolerances allow.
- Light and material values are k/255 where they are colours in [0, 1], so both sides
  start from the same 8-bit values; positions and factors are short decimals.
- Every pass resets the lighting state it does not set (lights off, GL's defaults), so a
  pass reads alone.
- Tolerances come from the floor (softpipe vs llvmpipe) measured on each pass: fixel
  stays within max(floor, 1 LSB) of each driver (TOLERANCES below says why each is what
  it is).
"""
import argparse
import math
import os

import passlib
from passlib import num, unit

W, H = 96, 72
FRUSTUM = "frustum -0.5 0.5 -0.375 0.375 1 20"
SLICES, STACKS = 20, 14          # the sphere's longitude and latitude steps


def n10(v):
    return num(v, places=10)


def colour(r, g, b, a=1.0):
    """A colour as k/255 values (each side gets the same byte back)."""
    return " ".join(unit(round(c * 255)) for c in (r, g, b, a))


# ---- geometry ------------------------------------------------------------------------------
def sphere_array(name, radius=1.0):
    """A latitude-longitude sphere: STACKS triangle strips of 2 (SLICES + 1) vertices each,
    one after another in one array, with unit normals."""
    lines = ["array %s" % name]
    for i in range(STACKS):
        for j in range(SLICES + 1):
            phi = 2 * math.pi * j / SLICES
            for k in (i, i + 1):
                th = math.pi * k / STACKS
                n = (math.sin(th) * math.cos(phi), math.cos(th), math.sin(th) * math.sin(phi))
                p = tuple(radius * c for c in n)
                lines.append("  v %s n %s" % (" ".join(n10(c) for c in p),
                                              " ".join(n10(c) for c in n)))
    lines.append("end")
    return lines


def draw_sphere(name):
    per = 2 * (SLICES + 1)
    return ["draw_arrays %s triangle_strip %d %d" % (name, i * per, per) for i in range(STACKS)]


def plane_array(name, size, steps, y=0.0, colours=None):
    """A horizontal grid of steps x steps quads at height y facing +y (as triangles),
    with per-vertex colours when colours(x, z) is given."""
    lines = ["array %s" % name]
    for i in range(steps):
        for j in range(steps):
            x0, x1 = -size + 2 * size * i / steps, -size + 2 * size * (i + 1) / steps
            z0, z1 = -size + 2 * size * j / steps, -size + 2 * size * (j + 1) / steps
            for (x, z) in ((x0, z0), (x0, z1), (x1, z1), (x0, z0), (x1, z1), (x1, z0)):
                extra = ""
                if colours:
                    extra = " rgba " + colour(*colours(x, z))
                lines.append("  v %s %s %s n 0 1 0%s" % (n10(x), n10(y), n10(z), extra))
    lines.append("end")
    return lines


def draw_plane(name, steps):
    return ["draw_arrays %s triangles 0 %d" % (name, 6 * steps * steps)]


# ---- state ---------------------------------------------------------------------------------
def reset():
    """GL's initial lighting state, lighting on, every light off."""
    out = ["disable light%d" % i for i in range(8)]
    out += ["disable color_material", "disable normalize", "disable rescale_normal",
            "light_model ambient " + colour(0.2, 0.2, 0.2),
            "light_model two_side 0", "light_model local_viewer 0",
            "material front_and_back ambient " + colour(0.2, 0.2, 0.2),
            "material front_and_back diffuse " + colour(0.8, 0.8, 0.8),
            "material front_and_back specular 0 0 0 1",
            "material front_and_back emission 0 0 0 1",
            "material front_and_back shininess 0",
            "shade_model smooth", "enable lighting"]
    return out


def light(i, position, diffuse=(1, 1, 1), specular=(1, 1, 1), ambient=(0, 0, 0),
          spot=None, attenuation=(1, 0, 0)):
    """Light i, positioned under the current modelview (the identity: eye space)."""
    out = ["light %d position %s" % (i, " ".join(n10(c) for c in position)),
           "light %d diffuse %s" % (i, colour(*diffuse)),
           "light %d specular %s" % (i, colour(*specular)),
           "light %d ambient %s" % (i, colour(*ambient))]
    if spot:
        direction, exponent, cutoff = spot
        out += ["light %d spot_direction %s" % (i, " ".join(n10(c) for c in direction)),
                "light %d spot_exponent %s" % (i, n10(exponent)),
                "light %d spot_cutoff %s" % (i, n10(cutoff))]
    else:
        out += ["light %d spot_cutoff 180" % i, "light %d spot_exponent 0" % i]
    for word, k in zip(("constant", "linear", "quadratic"), attenuation):
        out.append("light %d %s_attenuation %s" % (i, word, n10(k)))
    out.append("enable light%d" % i)
    return out


def material(face="front_and_back", ambient=None, diffuse=None, specular=None,
             emission=None, shininess=None):
    out = []
    for word, v in (("ambient", ambient), ("diffuse", diffuse), ("specular", specular),
                    ("emission", emission)):
        if v is not None:
            out.append("material %s %s %s" % (face, word, colour(*v)))
    if shininess is not None:
        out.append("material %s shininess %s" % (face, n10(shininess)))
    return out


def frame(clear=(0.05, 0.05, 0.1)):
    return ["clear_color " + colour(*clear), "clear color depth", "enable depth_test",
            "matrix_mode modelview", "load_identity"]


def at(x, y, z, rx=0, ry=0, scale=None):
    """The object's modelview: translate, rotate about x then y, scale."""
    out = ["push_matrix", "translate %s %s %s" % (n10(x), n10(y), n10(z))]
    if rx:
        out.append("rotate %s 1 0 0" % n10(rx))
    if ry:
        out.append("rotate %s 0 1 0" % n10(ry))
    if scale:
        out.append("scale %s" % " ".join(n10(s) for s in scale))
    return out


def header(name, notes, arrays):
    f = passlib.PassFile(name, passlib.generated_header(__file__))
    f.add(["# " + n for n in notes])
    f.add(passlib.buffer_lines(W, H, depth=24))
    f.add(arrays)
    f.add("matrix_mode projection", "load_identity", FRUSTUM, "matrix_mode modelview",
          "load_identity")
    return f


# ---- tolerances ----------------------------------------------------------------------------
# (file, pass) -> (max LSB, pixels over, the note saying why).  Measured against the floor
# (softpipe vs llvmpipe, printed by run-conformance -v) on the same pass.
# Every pass: max 1 LSB (per-vertex lighting in float on the drivers, in fixed point in
# fixel, then the colours interpolated and rounded: measured at most 1 LSB against both,
# floor 0 or 1).  Some passes add pixels the drivers' own coverage differs on:
# (file, pass) -> (further tolerance lines, the note saying why).
EDGE_SOFTPIPE = (["over=2 driver=softpipe"],
                 "softpipe covers 2 pixels at the floor's far edge that llvmpipe and fixel "
                 "leave (floor: the same 2 px).")
TOLERANCES = {
    ("light_faces", "flat"): (["over=2 driver=softpipe", "over=1 driver=llvmpipe"],
                              "Flat shading: 3 pixels of sliver triangles on the silhouette "
                              "differ between the drivers (floor: 3 px, max 47); fixel is "
                              "within 1 LSB of softpipe but on 2 of them, of llvmpipe but 1."),
}
for _p in ("point", "attenuation_linear", "attenuation_quadratic", "spot", "spot_sharp",
           "spot_directional", "local_viewer", "eight_lights"):
    TOLERANCES[("light_positional", _p)] = EDGE_SOFTPIPE


def start(f, pname, notes):
    lines, why = TOLERANCES.get((f.name, pname), ([], None))
    tol_notes = ["Tolerance 1 LSB: lit colours per vertex, float on the drivers and fixed",
                 "point in fixel, interpolated and rounded (floor: 0 or 1 LSB)."]
    if why:
        tol_notes.append(why)
    f.start_pass(pname, notes + tol_notes)
    f.add("tolerance max=1", ["tolerance " + l for l in lines])


GENERATORS = []


def generator(fn):
    GENERATORS.append(fn)
    return fn


# ---- 1. lights and material terms ------------------------------------------------------
@generator
def light_terms():
    f = header("light_terms", [
        "light_terms.pass: a lit sphere (GL 1.5 2.14) under one directional light, then",
        "each material term alone and together: diffuse, ambient with the light model's",
        "ambient, emission, specular with shininess 10 and 128, and the light's own ambient.",
    ], sphere_array("ball"))
    scenes = [
        ("directional_diffuse", ["Diffuse only from a directional light up and to the left."],
         light(0, (-1, 1, 1, 0)) + material(ambient=(0, 0, 0))
         + ["light_model ambient 0 0 0 1"]),
        ("ambient_model", ["The light model's ambient (0.4 0.3 0.2) times the material's."],
         material(ambient=(1, 0.8, 0.6), diffuse=(0, 0, 0))
         + ["light_model ambient " + colour(0.4, 0.3, 0.2)]),
        ("emission", ["Emission plus diffuse: a glow that no light shapes."],
         light(0, (1, 0.5, 1, 0), diffuse=(0.6, 0.6, 0.6))
         + material(emission=(0.3, 0.1, 0.2), diffuse=(0.4, 0.8, 0.4))),
        ("specular", ["A white highlight of shininess 10 over a red diffuse."],
         light(0, (-1, 1, 2, 0))
         + material(diffuse=(0.7, 0.1, 0.1), specular=(1, 1, 1), shininess=10)),
        ("shininess_128", ["A highlight of shininess 128 (the largest GL allows)."],
         light(0, (-0.5, 0.6, 2, 0))
         + material(diffuse=(0.1, 0.3, 0.7), specular=(1, 1, 1), shininess=128)),
        ("light_ambient", ["The light's own ambient, attenuated with it, plus diffuse."],
         light(0, (1, 1, 1, 0), ambient=(0.3, 0.3, 0.5), diffuse=(0.7, 0.6, 0.2))
         + material(ambient=(0.8, 0.8, 0.8))),
    ]
    for pname, notes, state in scenes:
        start(f, pname, notes)
        f.add(frame(), reset(), state, at(0, 0, -3.5, rx=20, ry=30), draw_sphere("ball"),
              "pop_matrix")
    return [f]


# ---- 2. positional lights: point, attenuation, spot, local viewer ------------------------
@generator
def light_positional():
    f = header("light_positional", [
        "light_positional.pass: a sphere over a plane lit by positional lights: a point",
        "light, constant / linear / quadratic attenuation, spot lights (cutoff, exponent,",
        "and a cone on a directional light), the local viewer's highlights, and eight lights.",
    ], sphere_array("ball", 0.6) + plane_array("floor", 2.0, 10, -0.6))
    spot_down = ((0, -1, 0.3), 8, 30)
    scenes = [
        ("point", ["A white point light above and in front of the sphere."],
         light(0, (0.5, 1.5, -2, 1), specular=(0.8, 0.8, 0.8))
         + material(diffuse=(0.8, 0.7, 0.3), specular=(1, 1, 1), shininess=20)),
        ("attenuation_linear", ["Linear attenuation 0.5 of a point light close to the sphere."],
         light(0, (0.2, 0.9, -2.4, 1), diffuse=(1, 1, 1), attenuation=(0.2, 0.5, 0))),
        ("attenuation_quadratic", ["Constant 0.5, linear 0.2, quadratic 0.8."],
         light(0, (-0.6, 0.5, -2.6, 1), diffuse=(1, 0.9, 0.7), attenuation=(0.5, 0.2, 0.8))),
        ("spot", ["A spot (cutoff 30, exponent 8) pointing down at the floor."],
         light(0, (0, 1.5, -3.5, 1), spot=spot_down)),
        ("spot_sharp", ["A spot of exponent 100 and cutoff 15."],
         light(0, (0.3, 1.2, -3, 1), spot=((0, -1, -0.2), 100, 15))),
        ("spot_directional", ["A spot cone on a directional light (Mesa applies it)."],
         light(0, (0, 1, 0.2, 0), spot=((0, -1, 0), 2, 60))),
        ("local_viewer", ["Highlights with the local viewer, shininess 40."],
         ["light_model local_viewer 1"]
         + light(0, (1, 1.5, -1.5, 1))
         + material(diffuse=(0.3, 0.3, 0.6), specular=(1, 1, 1), shininess=40)),
        ("eight_lights", ["Eight coloured point and directional lights at once."],
         sum([light(i, (math.cos(i * 0.8) * 2, 1 + 0.2 * i, -3.5 + math.sin(i * 0.8) * 2,
                        1 if i % 2 else 0),
                    diffuse=((i & 1) * 0.2 + 0.05, (i >> 1 & 1) * 0.2 + 0.05,
                             (i >> 2 & 1) * 0.2 + 0.05),
                    specular=(0.2, 0.2, 0.2), attenuation=(1, 0.2 * (i % 3), 0))
              for i in range(8)], [])
         + material(specular=(0.5, 0.5, 0.5), shininess=16)),
    ]
    for pname, notes, state in scenes:
        start(f, pname, notes)
        f.add(frame(), reset(), state, at(0, 0, -3.5, rx=15), draw_sphere("ball"),
              draw_plane("floor", 10), "pop_matrix")
    return [f]


# ---- 3. faces and colour material ------------------------------------------------------
@generator
def light_faces():
    def tint(x, z):
        return (0.5 + 0.5 * math.sin(x * 2), 0.5 + 0.4 * math.cos(z * 3), 0.6, 1)
    f = header("light_faces", [
        "light_faces.pass: two-sided lighting on a plane seen from both sides and on a",
        "sphere cut open (its back faces show through), then COLOR_MATERIAL's modes with",
        "per-vertex colours, and flat shading (the provoking vertex is lit).",
    ], sphere_array("ball") + plane_array("sheet", 1.2, 8, 0, tint))
    back = material("back", diffuse=(0.9, 0.2, 0.2)) + material("front", diffuse=(0.2, 0.8, 0.3))
    scenes = [
        ("one_side_back", ["The plane's underside lit from below, one-sided: the front",
                           "material, whose normal faces away from the light: dark."],
         light(0, (0, -1, 0.5, 0)) + back, -60, "sheet"),
        ("two_side_back", ["The same, two-sided: the back material and the reversed normal."],
         light(0, (0, -1, 0.5, 0)) + back + ["light_model two_side 1"], -60, "sheet"),
        ("two_side_front", ["Two-sided, the plane's top lit from above: the front material."],
         light(0, (0, 1, 0.5, 0)) + back + ["light_model two_side 1"], 40, "sheet"),
        ("two_side_cw", ["Two-sided with front_face cw: the top faces back (the back",
                         "material, lit from below through the reversed normal)."],
         light(0, (0, -1, 0.5, 0)) + back + ["light_model two_side 1", "front_face cw"],
         40, "sheet"),
        ("color_material_diffuse", ["COLOR_MATERIAL ambient_and_diffuse from the vertex colours."],
         light(0, (0.3, 1, 0.6, 0)) + ["color_material front_and_back ambient_and_diffuse",
                                        "enable color_material"], 35, "sheet"),
        ("color_material_emission", ["COLOR_MATERIAL emission: the vertex colours glow."],
         light(0, (0.3, 1, 0.6, 0)) + material(diffuse=(0.3, 0.3, 0.3))
         + ["color_material front emission", "enable color_material"], 35, "sheet"),
        ("color_material_specular", ["COLOR_MATERIAL specular, shininess 12."],
         light(0, (0, 1, 1, 0)) + material(diffuse=(0.2, 0.2, 0.2), shininess=12)
         + ["color_material front specular", "enable color_material"], 50, "sheet"),
        ("flat", ["Flat shading: each triangle the lit colour of its last vertex."],
         light(0, (-1, 1, 1, 0)) + material(specular=(0.6, 0.6, 0.6), shininess=8)
         + ["shade_model flat"], 20, "ball"),
    ]
    for pname, notes, state, rx, what in scenes:
        start(f, pname, notes)
        f.add(frame(), reset(), "front_face ccw", state, at(0, 0, -3.2, rx=rx, ry=25))
        f.add(draw_sphere("ball") if what == "ball" else draw_plane("sheet", 8))
        f.add("pop_matrix", "front_face ccw")
    return [f]


# ---- 4. normals of scaled models and sphere maps ---------------------------------------
@generator
def light_normals():
    f = header("light_normals", [
        "light_normals.pass: spheres drawn at unit size from scaled models: without",
        "NORMALIZE or RESCALE_NORMAL the scale shows (darker or saturated), RESCALE_NORMAL",
        "undoes a uniform one, NORMALIZE any; then SPHERE_MAP texgen of a checker texture",
        "from the eye normals.",
    ], sphere_array("ball") + sphere_array("big", 4.0) + sphere_array("small", 0.25))
    f.add("texture env rgba8888 16 16", "  checker ff2040ff ffe0a0ff size=2", "end")
    lit = light(0, (-1, 1, 1.5, 0)) + material(diffuse=(0.8, 0.6, 0.3), specular=(0.5, 0.5, 0.5),
                                               shininess=20)
    scenes = [
        ("scaled_plain", ["A radius-4 sphere scaled by 1/4: normals 4 long, saturated."],
         lit, "big", (0.25, 0.25, 0.25)),
        ("scaled_rescale", ["The same with RESCALE_NORMAL: unit normals again."],
         lit + ["enable rescale_normal"], "big", (0.25, 0.25, 0.25)),
        ("scaled_normalize", ["A radius-1/4 sphere scaled by 4 with NORMALIZE."],
         lit + ["enable normalize"], "small", (4, 4, 4)),
        ("anisotropic_normalize", ["Scaled (1.4, 0.7, 1) with NORMALIZE: an ellipsoid lit right."],
         lit + ["enable normalize"], "ball", (1.4, 0.7, 1)),
        ("anisotropic_plain", ["The same ellipsoid without NORMALIZE."],
         lit, "ball", (1.4, 0.7, 1)),
    ]
    for pname, notes, state, what, scale in scenes:
        start(f, pname, notes)
        f.add(frame(), reset(), state, at(0, 0, -3.5, rx=10, ry=20, scale=scale),
              draw_sphere(what), "pop_matrix")
    sphere_map = ["enable texture_2d", "bind_texture env", "texture_filter env linear linear",
                  "tex_env texture_env_mode modulate", "texgen_mode s sphere_map",
                  "texgen_mode t sphere_map", "enable texture_gen_s", "enable texture_gen_t"]
    unmap = ["disable texture_gen_s", "disable texture_gen_t", "disable texture_2d"]
    start(f, "sphere_map", ["SPHERE_MAP s and t on a checker, unlit, modulated with white."])
    f.add(frame(), reset(), "disable lighting", "color 1 1 1 1", sphere_map,
          at(0, 0, -3.5, rx=20, ry=30), draw_sphere("ball"), "pop_matrix", unmap)
    start(f, "sphere_map_lit", ["SPHERE_MAP on a lit sphere (MODULATE with the lit colour)."])
    f.add(frame(), reset(), lit, sphere_map, at(0, 0, -3.5, rx=-20, ry=60),
          draw_sphere("ball"), "pop_matrix", unmap)
    return [f]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="tests/passes")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    files = []
    for g in GENERATORS:
        files += g()
    for f in files:
        f.write(args.out)
    print("wrote %d files to %s" % (len(files), args.out))


if __name__ == "__main__":
    main()
