"""The operators: bfg.segment, bfg.skeleton, bfg.align and bfg.import_mesh.

Every operator catches what goes wrong and reports it with self.report
({'ERROR'}, ...) — in the status bar, or as the RuntimeError text when run
from a script — and returns {'CANCELLED'}; none leaves a traceback. All are
undoable (bl_options UNDO)."""

import bpy
import numpy as np
from bpy.props import BoolProperty, EnumProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ImportHelper
from mathutils import Matrix

from . import meshdata, rig

MISSING = (
    "the bfg Python package is not importable by Blender's Python; install the "
    "wheel with: pip install --no-deps --target <Blender's scripts>/modules bfg-*.whl "
    "(README, section Blender)"
)


def _bfg():
    try:
        import bfg
    except ImportError as e:
        raise RuntimeError(f"{MISSING} ({e})") from None
    return bfg


METHODS = [("auto", "AutoBFG", "Primer seed nearest the centroid (rigid-invariant)"),
           ("topo", "TopoBFG", "Random primer seed from Seed (no geometry)")]
DUALS = [("primal", "Primal", "Segment the vertices; faces take the majority of their corners (measured best)"),
         ("fan", "Fan dual", "Segment the faces through the edge+fan dual (the dissertation's)"),
         ("edge", "Edge dual", "Segment the faces through the edge dual"),
         ("vertex", "Vertex dual", "Segment the faces through the vertex dual")]
TIPS = [("core", "Core", "The cap's own level-set vertices"),
        ("vert", "Vert", "All vertices the cap holds"),
        ("deepest", "Deepest", "The deepest vertices the cap holds")]
REFINES = [("plane", "Point-to-plane", "Surface ICP, point to plane (the default)"),
           ("point", "Point-to-point", "Surface ICP, point to point"),
           ("none", "None", "The feature alignment as it is")]


class AnalysisProps:
    """The options of `bfg segment` / `bfg skeleton`, as operator properties."""

    method: EnumProperty(name="Method", items=METHODS, default="auto")
    seed: IntProperty(name="Seed", default=0, min=0, description="Random seed of TopoBFG")
    dual: EnumProperty(name="Faces from", items=DUALS, default="primal")
    tips: EnumProperty(name="Tips", items=TIPS, default="core")
    literal: BoolProperty(name="Literal", default=False,
                          description="The dissertation's segmentation, without re-cutting by front sizes")
    smooth: IntProperty(name="Smoothing", default=10, min=0, max=1000,
                        description="Laplacian smoothing iterations of the skeleton")

    def analysis_options(self):
        return dict(method=self.method, seed=self.seed, dual=self.dual, tips=self.tips,
                    literal=self.literal, smooth=self.smooth)


def _active_mesh(context):
    obj = context.active_object
    if obj is None or obj.type != "MESH":
        raise RuntimeError("select a mesh object (the active object is not a mesh)")
    return obj


def _analyse(obj, opts):
    bfg = _bfg()
    v, tri, poly = meshdata.triangles(obj)
    if len(tri) == 0:
        raise RuntimeError(f"{obj.name} has no faces")
    return bfg.Mesh(v, tri).analyse(faces=True, **opts), poly


class _Guarded:
    """execute() runs run() and turns any exception into a UI error report."""

    def execute(self, context):
        try:
            return self.run(context)
        except Exception as e:  # reported in the UI, never a traceback
            self.report({"ERROR"}, f"BFG: {e}")
            return {"CANCELLED"}


def _material(label, rgb_linear):
    name = f"bfg_segment_{label:03d}"
    mat = bpy.data.materials.get(name) or bpy.data.materials.new(name)
    colour = (*map(float, rgb_linear), 1.0)
    mat.diffuse_color = colour
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = colour
    return mat


class BFG_OT_segment(_Guarded, AnalysisProps, bpy.types.Operator):
    """Segment the active mesh into parts: a colour attribute and one material per segment"""

    bl_idname = "bfg.segment"
    bl_label = "Segment"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.type == "MESH"

    def run(self, context):
        bfg = _bfg()
        obj = _active_mesh(context)
        if obj.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")
        a, tri_poly = _analyse(obj, self.analysis_options())
        me = obj.data
        labels = meshdata.polygon_labels(a.labels, tri_poly, len(me.polygons))
        n = a.n_segments
        colours = meshdata.srgb_to_linear(bfg.segment_colors(np.arange(-1, n)))
        # Materials: one per segment, polygon i gets its segment's.
        me.materials.clear()
        for s in range(n):
            me.materials.append(_material(s, colours[s + 1]))
        unlabelled = labels < 0
        if unlabelled.any():
            me.materials.append(_material(99999, colours[0]))
        mat_index = np.where(unlabelled, n, labels).astype(np.int32)
        me.polygons.foreach_set("material_index", mat_index)
        # A per-face integer attribute and a per-corner colour attribute.
        for name in ("bfg_segment", "bfg_colour"):
            old = me.attributes.get(name)
            if old is not None:
                me.attributes.remove(old)
        seg = me.attributes.new("bfg_segment", "INT", "FACE")
        seg.data.foreach_set("value", labels.astype(np.int32))
        col = me.color_attributes.new("bfg_colour", "FLOAT_COLOR", "CORNER")
        loop_poly = np.repeat(np.arange(len(me.polygons)), [p.loop_total for p in me.polygons])
        rgba = np.ones((len(me.loops), 4), dtype=np.float32)
        rgba[:, :3] = colours[np.where(unlabelled, -1, labels)[loop_poly] + 1]
        col.data.foreach_set("color", rgba.ravel())
        me.color_attributes.active_color = col
        me.update()
        obj["bfg_segments"] = n
        self.report({"INFO"}, f"BFG: {n} segments ({a.seconds:.2f} s)")
        return {"FINISHED"}


class BFG_OT_skeleton(_Guarded, AnalysisProps, bpy.types.Operator):
    """Build the curve-skeleton of the active mesh: a curve with caps and junctions marked, or an armature"""

    bl_idname = "bfg.skeleton"
    bl_label = "Skeleton"
    bl_options = {"REGISTER", "UNDO"}

    as_armature: BoolProperty(name="Armature", default=False,
                              description="Build an armature whose bones follow the skeleton instead of a curve")
    auto_weights: BoolProperty(name="Automatic weights", default=True,
                               description="Parent the mesh to the armature with automatic weights (auto-rigging)")

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.type == "MESH"

    def run(self, context):
        obj = _active_mesh(context)
        if obj.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")
        a, _ = _analyse(obj, self.analysis_options())
        sk = a.skeleton
        coll = obj.users_collection[0] if obj.users_collection else context.scene.collection
        if self.as_armature:
            out = rig.make_armature(bpy, f"{obj.name}_rig", sk, obj, coll, self.auto_weights)
            what = f"armature of {out['bfg_bones']} bones"
        else:
            out = rig.make_curve(bpy, f"{obj.name}_skeleton", sk, obj.matrix_world.copy(), coll)
            what = f"curve of {sk.n_nodes} nodes, {len(sk.edges)} edges"
        out["bfg_source"] = obj.name
        self.report({"INFO"}, f"BFG: {what}, {sk.kinds.count('cap')} caps, "
                              f"{sk.kinds.count('junction')} junctions")
        return {"FINISHED"}


class BFG_OT_align(_Guarded, bpy.types.Operator):
    """Align the selected mesh(es) onto the active mesh (moves their object transforms)"""

    bl_idname = "bfg.align"
    bl_label = "Align selected to active"
    bl_options = {"REGISTER", "UNDO"}

    refine: EnumProperty(name="Refine", items=REFINES, default="plane")
    scale: BoolProperty(name="Scale", default=False, description="Also fit a uniform scale")
    method: EnumProperty(name="Method", items=METHODS, default="auto")

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.type == "MESH"

    def run(self, context):
        bfg = _bfg()
        target = _active_mesh(context)
        sources = [o for o in context.selected_objects if o is not target and o.type == "MESH"]
        if not sources:
            raise RuntimeError("select the mesh to move, then the target last (active)")
        tv, tt, _ = meshdata.triangles(target, world=True)
        tmesh = bfg.Mesh(tv, tt)
        for src in sources:
            sv, st, _ = meshdata.triangles(src, world=True)
            a = bfg.align(bfg.Mesh(sv, st), tmesh, refine=self.refine, scale=self.scale,
                          method=self.method)
            src.matrix_world = Matrix(a.transform.tolist()) @ src.matrix_world
            src["bfg_align_rmse"] = a.rmse if a.rmse is not None else -1.0
            src["bfg_align_path"] = a.path
            self.report({"INFO"}, f"BFG: {src.name} onto {target.name}: {a.path}, "
                                  f"RMSE {a.rmse if a.rmse is not None else float('nan'):.4g}")
        return {"FINISHED"}


class BFG_OT_import_mesh(_Guarded, bpy.types.Operator, ImportHelper):
    """Import a mesh with the bfg reader (OFF, PLY, OBJ, STL), vertices and faces in file order"""

    bl_idname = "bfg.import_mesh"
    bl_label = "Import BFG mesh"
    bl_options = {"REGISTER", "UNDO"}

    filter_glob: StringProperty(default="*.off;*.ply;*.obj;*.stl", options={"HIDDEN"})
    weld: BoolProperty(name="Weld", default=False, description="Merge vertices with identical positions")

    def run(self, context):
        bfg = _bfg()
        m = bfg.read_mesh(self.filepath, weld=self.weld)
        name = bpy.path.display_name_from_filepath(self.filepath)
        me = meshdata.new_mesh(bpy, name, m.vertices, m.faces)
        obj = bpy.data.objects.new(name, me)
        context.collection.objects.link(obj)
        for o in context.view_layer.objects:
            o.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        self.report({"INFO"}, f"BFG: {m.n_vertices} vertices, {m.n_faces} faces")
        return {"FINISHED"}


def _menu_import(self, context):
    self.layout.operator(BFG_OT_import_mesh.bl_idname, text="BFG mesh (.off/.ply/.obj/.stl)")


CLASSES = (BFG_OT_segment, BFG_OT_skeleton, BFG_OT_align, BFG_OT_import_mesh)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
