"""Headless test of the add-on in the real Blender:

    BLENDER_USER_SCRIPTS=target/blender-scripts blender -b --factory-startup \
        --python-exit-code 1 --python blender/tests/test_addon.py

with the wheel installed in target/blender-scripts/modules (`pip install
--no-deps --target target/blender-scripts/modules bfg-*.whl`), as a user
installs it in Blender's user scripts. The add-on is then installed from a
zip of blender/bfg_blender and enabled, as Preferences > Add-ons > Install
does. Without BLENDER_USER_SCRIPTS, BFG_SITE may name the folder holding the
bfg package, and the add-on is imported from blender/ and registered.

Imports a Princeton benchmark mesh with bfg.import_mesh (the built-in
figure, written by the bfg package, when the benchmark is absent), runs
bfg.segment, bfg.skeleton (curve, then armature with automatic weights) and
bfg.align, and checks them against the CLI (target/release/bfg, or
$BFG_CLI) and the library; renders the segmented mesh with Workbench to
$BFG_RENDER (default target/blender/segmented.png). Any failed check raises,
and --python-exit-code 1 makes Blender exit with code 1.
"""

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import bpy
import numpy as np
from mathutils import Matrix, Vector

T0 = time.time()
REPO = Path(__file__).resolve().parents[2]
if os.environ.get("BFG_SITE"):
    sys.path.insert(0, os.environ["BFG_SITE"])
if os.environ.get("BLENDER_USER_SCRIPTS"):
    # A normal start puts <user scripts>/modules on sys.path; --factory-startup
    # leaves the user's folders out, so the test adds it as Blender would.
    sys.path.insert(0, os.path.join(os.environ["BLENDER_USER_SCRIPTS"], "modules"))

import bfg  # noqa: E402

CLI = Path(os.environ.get("BFG_CLI", REPO / "target" / "release" / "bfg"))
OUT = Path(os.environ.get("BFG_RENDER", REPO / "target" / "blender" / "segmented.png"))
TMP = Path(tempfile.mkdtemp(prefix="bfg_blender_"))


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)
    print(f"ok: {msg}")


def find_psb():
    for c in (os.environ.get("BFG_PSB"), REPO.parent / "shared" / "data" / "psb", REPO / "target" / "psb"):
        if c and (Path(c) / "off" / "1.off").is_file():
            return Path(c)
    return None


def cli_summary(path):
    out = TMP / "cli"
    r = subprocess.run([str(CLI), "segment", str(path), "--faces", "-o", str(out), "--no-timing"],
                       capture_output=True, text=True)
    check(r.returncode == 0, f"the CLI segments {path.name} ({r.stderr.strip()})")
    return json.loads((out / f"{path.stem}.json").read_text())


def install_addon():
    """Installs and enables the add-on as a user would (a zip), or, without
    a user scripts folder, imports it from the repository."""
    import addon_utils
    import shutil

    if os.environ.get("BLENDER_USER_SCRIPTS"):
        z = shutil.make_archive(str(TMP / "bfg_blender"), "zip", REPO / "blender", "bfg_blender")
        check(bpy.ops.preferences.addon_install(filepath=z, overwrite=True) == {"FINISHED"},
              "the add-on installs from a zip")
        bpy.ops.preferences.addon_enable(module="bfg_blender")
        check(addon_utils.check("bfg_blender") == (True, True), "the add-on is enabled")
    else:
        sys.path.insert(0, str(REPO / "blender"))
        import bfg_blender

        bfg_blender.register()
    check(bfg.__file__ is not None, f"bfg {bfg.__version__} from {Path(bfg.__file__).parent}")


def main():
    install_addon()
    check(hasattr(bpy.ops.bfg, "segment") and hasattr(bpy.ops.bfg, "skeleton")
          and hasattr(bpy.ops.bfg, "align"), "the operators are registered")
    check(bpy.context.scene.bfg.method == "auto" and bpy.context.scene.bfg.refine == "plane",
          "the panel's settings are registered with their defaults")
    check_panel()
    for o in list(bpy.data.objects):  # the factory cube, camera and light
        bpy.data.objects.remove(o)
    psb = find_psb()
    if psb is not None:
        path = psb / "off" / "1.off"
    else:
        print("note: Princeton benchmark not found; using the built-in figure")
        path = TMP / "figure.obj"
        bfg.shape("figure", size=8000).write(path)
    check(CLI.is_file(), f"CLI binary at {CLI}")
    expect = cli_summary(path)

    # Import with the add-on's reader: vertices and faces in file order.
    check(bpy.ops.bfg.import_mesh(filepath=str(path)) == {"FINISHED"}, f"import {path.name}")
    obj = bpy.context.active_object
    me = obj.data
    check((len(me.vertices), len(me.polygons)) == (expect["vertices"], expect["faces"]),
          f"{len(me.vertices)} vertices, {len(me.polygons)} faces as in the file")

    # Segment: one material per segment, colour and label attributes.
    check(bpy.ops.bfg.segment() == {"FINISHED"}, "bfg.segment runs")
    used = np.empty(len(me.polygons), dtype=np.int32)
    me.polygons.foreach_get("material_index", used)
    n = expect["segments"]
    check(obj["bfg_segments"] == n, f"segment count {obj['bfg_segments']} == CLI's {n}")
    check(len(me.materials) == n and len(np.unique(used)) == n, f"{n} materials, all used")
    check("bfg_colour" in me.color_attributes and "bfg_segment" in me.attributes,
          "colour attribute and segment attribute exist")
    labels = np.empty(len(me.polygons), dtype=np.int32)
    me.attributes["bfg_segment"].data.foreach_get("value", labels)
    check(np.array_equal(labels, used), "material index == segment label of every face")

    # Render the segmented mesh (Workbench, material colours).
    render(obj)

    # Skeleton as a curve with caps and junctions marked.
    check(bpy.ops.bfg.skeleton() == {"FINISHED"}, "bfg.skeleton (curve) runs")
    curve = bpy.data.objects[f"{obj.name}_skeleton"]
    n_edges = sum(len(s.points) - 1 for s in curve.data.splines)
    check((curve["bfg_nodes"], n_edges) == (expect["skeleton_nodes"], expect["skeleton_edges"]),
          f"skeleton {curve['bfg_nodes']} nodes, {n_edges} edges == CLI's")
    marks = [c for c in curve.children if "bfg_kind" in c]
    caps = sum(c["bfg_kind"] == "cap" for c in marks)
    junctions = sum(c["bfg_kind"] == "junction" for c in marks)
    check((caps, junctions) == (curve["bfg_caps"], curve["bfg_junctions"]) and caps >= 2,
          f"{caps} caps and {junctions} junctions marked")

    # Skeleton as an armature with automatic weights (auto-rigging).
    t = time.time()
    bpy.context.view_layer.objects.active = obj
    check(bpy.ops.bfg.skeleton(as_armature=True, auto_weights=True) == {"FINISHED"},
          "bfg.skeleton (armature, automatic weights) runs")
    arm = bpy.data.objects[f"{obj.name}_rig"]
    nb = len(arm.data.bones)
    check(nb == arm["bfg_bones"] and nb >= 2, f"armature of {nb} bones")
    mods = [m for m in obj.modifiers if m.type == "ARMATURE" and m.object == arm]
    check(len(mods) == 1 and obj.parent == arm, "mesh parented with an Armature modifier")
    weighted = sum(1 for v in me.vertices if any(g.weight > 0 for g in v.groups))
    check(len(obj.vertex_groups) > 0 and weighted > 0.9 * len(me.vertices),
          f"{len(obj.vertex_groups)} vertex groups, {weighted}/{len(me.vertices)} vertices weighted "
          f"({time.time() - t:.1f} s)")

    # Align: a moved copy of the mesh back onto the original.
    obj.parent = None
    obj.modifiers.remove(mods[0])
    obj.matrix_world = Matrix.Identity(4)
    src = bpy.data.objects.new("moved", me.copy())
    bpy.context.collection.objects.link(src)
    moved = Matrix.Translation((0.3, -0.2, 0.5)) @ Matrix.Rotation(0.8, 4, "Z") @ Matrix.Rotation(0.3, 4, "X")
    src.matrix_world = moved
    from bfg_blender import meshdata
    sv, st, _ = meshdata.triangles(src, world=True)
    tv, tt, _ = meshdata.triangles(obj, world=True)
    lib = bfg.align(bfg.Mesh(sv, st), bfg.Mesh(tv, tt)).transform
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    src.select_set(True)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    check(bpy.ops.bfg.align() == {"FINISHED"}, "bfg.align runs")
    got = np.array(src.matrix_world)
    want = lib @ np.array(moved)
    check(np.abs(got - want).max() < 1e-5, f"matrix == library transform @ old matrix "
          f"(max diff {np.abs(got - want).max():.2e})")
    check(np.abs(got - np.eye(4)).max() < 1e-3, "the copy is back on the original "
          f"(max diff {np.abs(got - np.eye(4)).max():.2e})")

    # Errors are reported, not raised as tracebacks: a broken file.
    bad = TMP / "broken.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n")
    try:
        bpy.ops.bfg.import_mesh(filepath=str(bad))
        raise AssertionError("importing a broken file did not fail")
    except RuntimeError as e:  # how Blender hands an operator's error report to a script
        msg = str(e)
    check("broken.off:line 3: file ends after 1 of 3 vertices" in msg and "Traceback" not in msg,
          f"broken file reported: {msg.strip()}")
    print(f"blender add-on test passed in {time.time() - T0:.1f} s")


class _FakeOperator:
    """What layout.operator() returns in the panel, checking every property
    the panel sets against the operator's real properties."""

    def __init__(self, idname):
        module, name = idname.split(".")
        rna = getattr(getattr(bpy.ops, module), name).get_rna_type()
        object.__setattr__(self, "names", set(rna.properties.keys()))
        object.__setattr__(self, "idname", idname)

    def __setattr__(self, key, value):
        if key not in self.names:
            raise AssertionError(f"the panel sets {key!r}, which {self.idname} does not have")


class _FakeLayout:
    def __init__(self, log):
        self.log = log

    def column(self, **_):
        return self

    def row(self, **_):
        return self

    def separator(self, **_):
        pass

    def prop(self, data, name, **_):
        if not hasattr(data, name):
            raise AssertionError(f"the panel shows a missing setting {name!r}")

    def operator(self, idname, **_):
        self.log.append(idname)
        return _FakeOperator(idname)


def check_panel():
    """Runs the panel's draw() on a layout that checks what it is asked."""
    import types

    panel = next(c for c in bpy.types.Panel.__subclasses__() if c.__name__ == "BFG_PT_panel")
    for armature in (False, True):
        bpy.context.scene.bfg.as_armature = armature
        log = []
        panel.draw(types.SimpleNamespace(layout=_FakeLayout(log)), bpy.context)
        check(log == ["bfg.segment", "bfg.skeleton", "bfg.align"],
              f"the panel draws its three buttons (armature={armature})")
    bpy.context.scene.bfg.as_armature = False


def render(obj):
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = "MATERIAL"
    scene.render.resolution_x, scene.render.resolution_y = 800, 600
    scene.render.film_transparent = False
    corners = np.array([obj.matrix_world @ Vector(b) for b in obj.bound_box])
    centre = corners.mean(axis=0)
    size = np.ptp(corners, axis=0).max()
    cam_data = bpy.data.cameras.new("bfg_cam")
    cam = bpy.data.objects.new("bfg_cam", cam_data)
    bpy.context.collection.objects.link(cam)
    direction = np.array([0.2, -1.0, 0.35])
    direction /= np.linalg.norm(direction)
    cam.location = centre + direction * size * 2.2
    look = Vector(centre) - cam.location
    cam.rotation_euler = look.to_track_quat("-Z", "Y").to_euler()
    scene.camera = cam
    OUT.parent.mkdir(parents=True, exist_ok=True)
    scene.render.filepath = str(OUT)
    t = time.time()
    bpy.ops.render.render(write_still=True)
    check(OUT.is_file() and OUT.stat().st_size > 10_000, f"rendered {OUT} ({time.time() - t:.1f} s)")


# An exception escaping the script makes Blender exit with code 1
# (--python-exit-code 1).
main()
