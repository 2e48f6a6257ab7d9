"""Run by blender_import.sh inside Blender (`blender -b --python`): docs/file_formats.md's words on
playing motion.glb and importing OBJ upright, as numbers Blender gives. Exits 1 on the first claim
that does not hold."""
import sys

import bpy
import numpy

out = sys.argv[-1]
# Debian 12's Blender 3.4.1 glTF add-on calls np.bool, which Debian's NumPy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        sys.exit(1)


def points(objects):
    dg = bpy.context.evaluated_depsgraph_get()
    return numpy.array([tuple(o.evaluated_get(dg).matrix_world @ v.co) for o in objects if o.type == "MESH"
                        for v in o.evaluated_get(dg).data.vertices])


def fresh():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


# motion.glb: one action per link, active, keyed over frames 0-144 at 24 fps; stashed in a muted
# NLA track `cycle` at 1-145; the scene keeps 1-250.
scene = fresh()
bpy.ops.import_scene.gltf(filepath=out + "/motion.glb")
links = sorted((o for o in bpy.data.objects if o.type == "MESH"), key=lambda o: o.name)
check([o.name for o in links] == ["link-1", "link-2", "link-3", "link-4"], "four link objects")
check((scene.frame_start, scene.frame_end, scene.render.fps) == (1, 250, 24), "the scene keeps frames 1-250 at 24 fps")
for o in links:
    ad = o.animation_data
    check(ad.action.name == "cycle_" + o.name and tuple(ad.action.frame_range) == (0.0, 144.0),
          f"{o.name}: active action cycle_{o.name} over frames 0-144")
    tracks = [(t.name, t.mute, [(s.action.name, s.frame_start, s.frame_end) for s in t.strips]) for t in ad.nla_tracks]
    check(tracks == [("cycle", True, [("cycle_" + o.name, 1.0, 145.0)])], f"{o.name}: NLA track cycle, muted, strip 1-145")
pose = {}
for f in range(0, 146):
    scene.frame_set(f)
    pose[f] = points(links)
every = numpy.concatenate([pose[f] for f in range(0, 145)])
check(abs(every[:, 2].min()) < 1e-6, f"over frames 0-144 the lowest point is on the ground ({every[:, 2].min():.2e} m)")
mid = (every.min(0) + every.max(0)) / 2
check(abs(mid[0]) < 1e-5 and abs(mid[1]) < 1e-5, f"the x and y middle over the origin ({mid[0]:.1e}, {mid[1]:.1e} m)")
check(abs(pose[0] - pose[144]).max() < 1e-7, "frame 144 is frame 0's pose (a full turn)")
check(abs(pose[144] - pose[145]).max() == 0 and abs(pose[1] - pose[0]).max() > 1e-4, "the links move until 144, then stand")
# At 60 fps set before the import, one frame a degree.
scene = fresh()
scene.render.fps = 60
bpy.ops.import_scene.gltf(filepath=out + "/motion.glb")
check(all(tuple(a.frame_range) == (0.0, 360.0) for a in bpy.data.actions), "at 60 fps set first, the keys span frames 0-360")

# OBJ: on its side with the importer's defaults, upright with Up Z, Forward Y, as STL by default.
fresh()
bpy.ops.import_mesh.stl(filepath=out + "/link-1.stl")
stl = points(bpy.data.objects)
fresh()
bpy.ops.wm.obj_import(filepath=out + "/link-1.obj")
side = points(bpy.data.objects)
fresh()
bpy.ops.wm.obj_import(filepath=out + "/link-1.obj", up_axis="Z", forward_axis="Y")
upright = points(bpy.data.objects)
box = lambda p: numpy.concatenate([p.min(0), p.max(0)])
check(abs(side[:, 1].min() + stl[:, 2].max()) < 1e-3 and abs(side[:, 2].max() - stl[:, 1].max()) < 1e-3,
      "link-1.obj with the defaults lies on its side (its height along -Y)")
check(abs(box(upright) - box(stl)).max() < 1e-3, "link-1.obj with Up Z, Forward Y stands as link-1.stl")
fresh()
bpy.ops.import_scene.gltf(filepath=out + "/link-1.glb")
check(abs(box(points(bpy.data.objects)) * 1000 - box(stl)).max() < 1e-2, "link-1.glb stands as link-1.stl (in metres)")

# The ASCII STL of the assembly, one solid a link: Blender's STL importer makes one object of it
# with every solid's facets.
fresh()
bpy.ops.import_mesh.stl(filepath=out + "/assembly-ascii.stl")
facets = sum(open(f"{out}/link-{n}-ascii.stl").read().count("facet normal") for n in range(1, 5))
objects = [(o.name, len(o.data.polygons)) for o in bpy.data.objects]
check(objects == [("assembly-ascii", facets)], f"assembly-ascii.stl: one object of the four links' {facets} facets")
