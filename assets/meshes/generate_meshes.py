#!/usr/bin/env python3
"""Generates the project's object meshes (assets/meshes/*.obj) as surfaces of revolution.

Every mesh is a closed triangle surface in metres with outward counter-clockwise winding,
z up, symmetric about the z axis and resting on z = 0. Each is a profile curve in the (r, z)
half-plane, from a point on the axis at the bottom to a point on the axis at the top,
revolved about z. Standard library only; the output is deterministic.

    python3 assets/meshes/generate_meshes.py            # writes next to this script
    python3 assets/meshes/generate_meshes.py --out DIR

Objects (LGC's test objects, SPEC section 4):
  tomato     slightly oblate spheroid, 70 mm wide, 60 mm tall
  egg        egg shape, 44 mm diameter, 58 mm long, lying on its side (long axis = y)
  muffin     straight paper case (62 mm diameter, 40 mm tall) under a 68 mm wide, 20 mm
             high dome; 60 mm tall in all. The case wall is vertical where the pads pinch
             it: a tapered case would wedge in the pinch and hold below K_L = 1, which
             Table I of the LGC paper rules out.
  ball       sphere, 65 mm diameter
  paper_cup  open-topped cup, frustum 55 mm bottom / 75 mm top outer diameter, 90 mm tall,
             1.5 mm wall and bottom, as one closed shell (the rim is a flat 1.5 mm ring)
"""

import argparse
import math
import os

SEGMENTS = 40  # vertices around each ring
MM = 0.001  # metres per millimetre


def subdivide(points, max_step_mm):
    """Inserts points along straight profile segments so none is longer than max_step_mm."""
    out = [points[0]]
    for (r0, z0), (r1, z1) in zip(points, points[1:]):
        pieces = max(1, math.ceil(math.hypot(r1 - r0, z1 - z0) / max_step_mm))
        for k in range(1, pieces + 1):
            t = k / pieces
            out.append((r0 + t * (r1 - r0), z0 + t * (z1 - z0)))
    return out


def curve(r_of_t, z_of_t, n, t0=0.0, t1=math.pi):
    """n + 1 profile points of a parametric curve, t from t0 to t1 inclusive."""
    return [(r_of_t(t0 + (t1 - t0) * k / n), z_of_t(t0 + (t1 - t0) * k / n)) for k in range(n + 1)]


def revolve(profile_mm):
    """Revolves a profile [(r, z)] in mm, axis point to axis point, into (vertices_m, triangles)."""
    ends = (profile_mm[0], profile_mm[-1])
    assert all(abs(r) < 1e-9 for r, _ in ends), "the profile must start and end on the axis"
    rings = profile_mm[1:-1]
    assert all(r > 0.0 for r, _ in rings), "inner profile points must be off the axis"

    vertices = [(0.0, 0.0, profile_mm[0][1] * MM)]
    for r, z in rings:
        for s in range(SEGMENTS):
            phi = 2.0 * math.pi * s / SEGMENTS
            vertices.append((r * math.cos(phi) * MM, r * math.sin(phi) * MM, z * MM))
    vertices.append((0.0, 0.0, profile_mm[-1][1] * MM))
    top = len(vertices) - 1

    def ring(i, s):
        return 1 + i * SEGMENTS + s % SEGMENTS

    # Walking the profile from the bottom pole along the outside, the material lies on the
    # axis side, so (lower ring, next around, upper ring) is counter-clockwise from outside.
    triangles = [(0, ring(0, s + 1), ring(0, s)) for s in range(SEGMENTS)]
    for i in range(len(rings) - 1):
        for s in range(SEGMENTS):
            a, b = ring(i, s), ring(i, s + 1)
            c, d = ring(i + 1, s + 1), ring(i + 1, s)
            triangles += [(a, b, c), (a, c, d)]
    last = len(rings) - 1
    triangles += [(top, ring(last, s), ring(last, s + 1)) for s in range(SEGMENTS)]
    return vertices, triangles


def signed_volume(vertices, triangles):
    total = 0.0
    for i, j, k in triangles:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = vertices[i], vertices[j], vertices[k]
        total += ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
    return total / 6.0


def tomato():
    a, c = 35.0, 30.0  # equatorial and polar semi-axes [mm]
    return curve(lambda t: a * math.sin(t), lambda t: c * (1.0 - math.cos(t)), 20)


def egg():
    # r ~ sin t (1 + k cos t): blunter at the bottom (t = 0); scaled so the widest ring is 22 mm.
    length, radius, k, n = 58.0, 22.0, 0.2, 22
    raw = [math.sin(math.pi * i / n) * (1.0 + k * math.cos(math.pi * i / n)) for i in range(n + 1)]
    widest = max(raw)
    return [(0.0 if i in (0, n) else radius * raw[i] / widest,
             0.5 * length * (1.0 - math.cos(math.pi * i / n))) for i in range(n + 1)]


def muffin():
    case = subdivide([(0.0, 0.0), (31.0, 0.0), (31.0, 40.0), (34.0, 40.0)], 8.0)
    dome = curve(lambda t: 34.0 * math.cos(t), lambda t: 40.0 + 20.0 * math.sin(t), 10,
                 0.0, 0.5 * math.pi)
    return case + dome[1:]


def ball():
    radius = 32.5
    return curve(lambda t: radius * math.sin(t), lambda t: radius * (1.0 - math.cos(t)), 20)


def paper_cup():
    r_bottom, r_top, height, wall = 27.5, 37.5, 90.0, 1.5
    # The inner wall is the outer wall moved inwards by `wall` along its normal.
    slope = (r_top - r_bottom) / height  # dr/dz of the outer wall
    inset = wall * math.sqrt(1.0 + slope * slope)  # horizontal inset for a normal offset

    def inner_r(z):
        return r_bottom + slope * z - inset

    outline = [
        (0.0, 0.0), (r_bottom, 0.0), (r_top, height),  # outside: bottom, wall
        (inner_r(height), height),  # rim
        (inner_r(wall), wall), (0.0, wall),  # inside: wall, bottom
    ]
    return subdivide(outline, 10.0)


# Objects that rest on their side, as an egg does on a table: revolved about z, then turned
# so the axis of revolution lies along y.
LYING = {"egg"}


def lay_on_side(vertices):
    """Turns a mesh revolved about z by +90 degrees about x (z -> y; the winding is kept)
    and moves it back onto z = 0 with its axis centred above the origin."""
    turned = [(x, -z, y) for x, y, z in vertices]
    y_mid = 0.5 * (min(p[1] for p in turned) + max(p[1] for p in turned))
    z_min = min(p[2] for p in turned)
    return [(x, y - y_mid, z - z_min) for x, y, z in turned]


OBJECTS = {
    "tomato": (tomato, "tomato: slightly oblate spheroid, 70 mm wide x 60 mm tall"),
    "egg": (egg, "egg: 44 mm diameter x 58 mm long, lying on its side (long axis = y)"),
    "muffin": (muffin, "muffin: straight paper case 62 mm diameter, 40 mm tall, "
                       "under a 68 mm wide, 20 mm high dome (60 mm tall)"),
    "ball": (ball, "ball: sphere, 65 mm diameter"),
    "paper_cup": (paper_cup, "paper cup: open top, 55 mm bottom / 75 mm top outer diameter, "
                             "90 mm tall, 1.5 mm wall and bottom, closed shell"),
}


def fmt(x):
    text = f"{x:.7f}"
    return "0.0000000" if text == "-0.0000000" else text


def write_obj(path, description, vertices, triangles):
    with open(path, "w", encoding="ascii", newline="\n") as out:
        out.write(f"# {description}\n")
        out.write("# units: metres; z up, axis of symmetry = z, lowest point at z = 0\n")
        out.write("# closed surface, outward counter-clockwise winding\n")
        out.write(f"# generated by assets/meshes/generate_meshes.py; "
                  f"{len(vertices)} vertices, {len(triangles)} triangles\n")
        for x, y, z in vertices:
            out.write(f"v {fmt(x)} {fmt(y)} {fmt(z)}\n")
        for i, j, k in triangles:
            out.write(f"f {i + 1} {j + 1} {k + 1}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)),
                        help="output directory (default: next to this script)")
    args = parser.parse_args()
    for name, (profile, description) in OBJECTS.items():
        vertices, triangles = revolve(profile())
        if name in LYING:
            vertices = lay_on_side(vertices)
        volume = signed_volume(vertices, triangles)
        assert volume > 0.0, f"{name}: winding is inside out"
        assert min(z for _, _, z in vertices) == 0.0, f"{name}: does not rest on z = 0"
        write_obj(os.path.join(args.out, f"{name}.obj"), description, vertices, triangles)
        print(f"{name}.obj: {len(triangles)} triangles, volume {volume * 1e6:.2f} cm^3")


if __name__ == "__main__":
    main()
