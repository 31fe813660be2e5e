"""Imports a BVH file into Blender headlessly, reports what Blender made of it, re-exports it.

    blender -b --factory-startup --python blender_bvh.py -- IN.bvh UNIT_TO_M UP OUT.json OUT.bvh

UP is y (BVH's usual +Y up) or z.

OUT.json: the armature's bone count, the frame range, and per frame the world position
(metres, Blender's Z up) of every bone's head, by bone name. Blender 3.4's importer opens the
file with mode 'rU', which Python 3.11 refuses, so `open` is patched for the import.
"""
import builtins
import json
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
src, unit, up, out_json, out_bvh = args[0], float(args[1]), args[2].upper(), args[3], args[4]
forward = "-Z" if up == "Y" else "Y"

_open = builtins.open


def open_without_u(file, mode="r", *a, **k):
    return _open(file, mode.replace("U", ""), *a, **k)


builtins.open = open_without_u
try:
    bpy.ops.import_anim.bvh(filepath=src, global_scale=unit, update_scene_fps=True,
                            update_scene_duration=True, axis_forward=forward, axis_up=up)
finally:
    builtins.open = _open

arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
scene = bpy.context.scene
# The importer only lengthens the scene; the action's keys are the clip's frames.
first, last = arm.animation_data.action.frame_range
scene.frame_start, scene.frame_end = int(round(first)), int(round(last))
heads = []
for f in range(scene.frame_start, scene.frame_end + 1):
    scene.frame_set(f)
    heads.append({b.name: list(arm.matrix_world @ b.head) for b in arm.pose.bones})
json.dump({"bones": len(arm.data.bones), "frame_start": scene.frame_start,
           "frame_end": scene.frame_end, "heads": heads}, _open(out_json, "w"))

bpy.context.view_layer.objects.active = arm
arm.select_set(True)
bpy.ops.export_anim.bvh(filepath=out_bvh, global_scale=1.0 / unit, frame_start=scene.frame_start,
                        frame_end=scene.frame_end, root_transform_only=False)
print("blender_bvh: ok")
