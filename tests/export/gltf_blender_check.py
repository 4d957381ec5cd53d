# Imports a .glb that glance-cli wrote into Blender (its own glTF importer) and compares, at a
# few frames, every joint's world position with Glance's forward kinematics (glance-cli fk on
# the gazed AMC) and each eye bone's direction with the eye file's gaze. Prints one line per
# frame and exits non-zero when anything is off.
#   blender -b --factory-startup --python gltf_blender_check.py -- \
#       FILE.glb FILE.asf FK.csv EYES.csv FPS
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_fixes  # noqa: F401,E402  (first: it patches Blender's importers)

import bpy  # noqa: E402
from mathutils import Vector  # noqa: E402

glb, asf, fk_csv, eyes_csv, fps = sys.argv[sys.argv.index("--") + 1:]


# Metres per unit named by a ':units length' word (any other word: inches).
UNIT_WORDS = {"m": 1.0, "meter": 1.0, "metre": 1.0, "cm": 0.01, "mm": 0.001, "ft": 0.3048,
              "foot": 0.3048}


def metres_per_unit(path):
    # What the exporter follows: for a number, the CMU convention 0.0254 / the ASF's
    # ':units length'; for a word, the unit it names.
    in_units = False
    for line in open(path):
        words = line.split()
        if words and words[0].startswith(":"):
            in_units = words[0] == ":units"
        elif in_units and len(words) == 2 and words[0] == "length":
            try:
                length = float(words[1])
            except ValueError:
                return UNIT_WORDS.get(words[1], 0.0254)
            return 0.0254 / length if length > 0 else 0.0254
    return 0.0254


def to_blender(v):
    # glTF is Y-up, Blender Z-up: the importer maps (x, y, z) to (x, -z, y).
    return Vector((v[0], -v[2], v[1]))


m = metres_per_unit(asf)
ends = {}  # AMC frame number -> bone -> end, ASF units
for row in csv.DictReader(open(fk_csv)):
    ends.setdefault(int(row["frame"]), {})[row["bone"]] = Vector(
        (float(row["x"]), float(row["y"]), float(row["z"])))
eyes = [row for row in csv.DictReader(open(eyes_csv))]  # row i: clip frame i

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.context.scene.render.fps = int(round(float(fps)))
# BLENDER: every bone keeps its node's axes (tip on glTF +Y), so a node's glTF +Z is the
# pose bone's local +Z and positions need no heuristic's guess.
bpy.ops.import_scene.gltf(filepath=glb, bone_heuristic="BLENDER")
arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
bad = 0
for i, row in enumerate(eyes):
    number = int(row["frame"])
    if number not in ends:
        continue
    bpy.context.scene.frame_set(i)  # key i lies at time i / fps, Blender frame i
    e = ends[number]
    height = max(p.y for p in e.values()) - min(p.y for p in e.values())
    worst = 0.0
    for pb in arm.pose.bones:
        if pb.name in ("lefteye", "righteye"):
            continue
        start = e["root"] if pb.parent is None else e[pb.parent.name]
        want = to_blender(start * m)
        worst = max(worst, ((arm.matrix_world @ pb.head) - want).length)
    worst_deg = 0.0
    for name, side in (("lefteye", "l"), ("righteye", "r")):
        pb = arm.pose.bones[name]
        world = arm.matrix_world @ pb.matrix
        axis = Vector((world[0][2], world[1][2], world[2][2])).normalized()
        gaze = to_blender([float(row[side + "_d" + k]) for k in "xyz"]).normalized()
        worst_deg = max(worst_deg, math.degrees(axis.angle(gaze)))
    ok = worst <= 1e-4 * height * m and worst_deg <= 0.5
    bad += not ok
    print(f"frame {number}: joints within {worst:.3g} m (limit {1e-4 * height * m:.3g}), "
          f"eyes within {worst_deg:.3g} deg {'ok' if ok else 'FAIL'}")
checked = sum(1 for row in eyes if int(row["frame"]) in ends)
print(f"{glb}: {checked} frames, {bad} failed")
sys.exit(1 if bad or checked == 0 else 0)
