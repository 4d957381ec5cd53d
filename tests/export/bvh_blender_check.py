# Imports a BVH into Blender and prints, for the frames asked, every pose bone's world head and
# tail, one line each: "<frame> <bone> hx hy hz tx ty tz" (frame counted from 0 as in the file).
# Run: blender -b --factory-startup --python bvh_blender_check.py -- FILE.bvh OUT.txt F1,F2,...
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blender_fixes  # noqa: E402,F401  (first: patches the BVH importer)

import bpy  # noqa: E402

bvh_path, out_path, frames = sys.argv[sys.argv.index("--") + 1:][:3]
# Forward +Y and up +Z are Blender's own axes: no conversion, the file's Y-up data stays as
# is; scale 1 keeps centimetres; the first BVH frame goes to Blender frame 1.
bpy.ops.import_anim.bvh(filepath=bvh_path, axis_forward="Y", axis_up="Z", global_scale=1.0,
                        frame_start=1, use_fps_scale=False, rotate_mode="NATIVE")
armature = bpy.context.view_layer.objects.active
with open(out_path, "w") as out:
    for frame in (int(f) for f in frames.split(",")):
        bpy.context.scene.frame_set(frame + 1)
        for bone in armature.pose.bones:
            head = armature.matrix_world @ bone.head
            tail = armature.matrix_world @ bone.tail
            out.write("%d %s %.9g %.9g %.9g %.9g %.9g %.9g\n" % (
                frame, bone.name, head.x, head.y, head.z, tail.x, tail.y, tail.z))
