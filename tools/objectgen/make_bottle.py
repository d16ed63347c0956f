#!/usr/bin/env python3
"""Writes bottle.obj: a closed surface of revolution (a bottle with shoulder and neck), in millimetres.

Deterministic; writes objects/examples/bottle.obj (run from anywhere). z is the bottle's axis, the base at z = 0."""
import math
import pathlib

SEGMENTS = 48
# (radius, height) from the base centre up to the mouth, in mm.
PROFILE = [(34.0, 0.0), (35.0, 2.0), (35.0, 130.0), (33.0, 140.0), (28.0, 150.0), (20.0, 160.0),
           (14.0, 168.0), (12.5, 175.0), (12.5, 195.0), (13.5, 197.0), (13.5, 200.0)]

vertices = [(0.0, 0.0, 0.0)]
for r, z in PROFILE:
    for j in range(SEGMENTS):
        phi = 2 * math.pi * j / SEGMENTS
        vertices.append((r * math.cos(phi), r * math.sin(phi), z))
vertices.append((0.0, 0.0, PROFILE[-1][1]))
top = len(vertices)  # 1-based index of the top centre


def ring(i, j):
    return 2 + i * SEGMENTS + (j % SEGMENTS)  # 1-based OBJ index


faces = []
for j in range(SEGMENTS):
    faces.append((1, ring(0, j + 1), ring(0, j)))  # base, facing -z
for i in range(len(PROFILE) - 1):
    for j in range(SEGMENTS):
        faces.append((ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)))
        faces.append((ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)))
last = len(PROFILE) - 1
for j in range(SEGMENTS):
    faces.append((top, ring(last, j), ring(last, j + 1)))  # mouth cap, facing +z

OUTPUT = pathlib.Path(__file__).resolve().parents[2] / "objects" / "examples" / "bottle.obj"
with open(OUTPUT, "w") as out:
    out.write("# graspsim example: a bottle, millimetres, z up (written by tools/objectgen/make_bottle.py)\n")
    for v in vertices:
        out.write("v %.6f %.6f %.6f\n" % v)
    for f in faces:
        out.write("f %d %d %d\n" % f)
