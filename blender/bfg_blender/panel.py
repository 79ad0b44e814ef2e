"""The sidebar panel (View3D > Sidebar > BFG) and the scene settings it
edits; its buttons run the operators with those settings."""

import bpy
from bpy.props import BoolProperty, EnumProperty, IntProperty, PointerProperty

from .operators import DUALS, METHODS, REFINES, TIPS


class BfgSettings(bpy.types.PropertyGroup):
    method: EnumProperty(name="Method", items=METHODS, default="auto")
    seed: IntProperty(name="Seed", default=0, min=0)
    dual: EnumProperty(name="Faces from", items=DUALS, default="primal")
    tips: EnumProperty(name="Tips", items=TIPS, default="core")
    literal: BoolProperty(name="Literal segmentation", default=False)
    smooth: IntProperty(name="Skeleton smoothing", default=10, min=0, max=1000)
    as_armature: BoolProperty(name="Armature", default=False)
    auto_weights: BoolProperty(name="Automatic weights", default=True)
    refine: EnumProperty(name="Refine", items=REFINES, default="plane")
    scale: BoolProperty(name="Scale", default=False)


class BFG_PT_panel(bpy.types.Panel):
    bl_label = "BFG"
    bl_idname = "BFG_PT_panel"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "BFG"

    def draw(self, context):
        s = context.scene.bfg
        col = self.layout.column()
        col.prop(s, "method")
        if s.method == "topo":
            col.prop(s, "seed")
        col.prop(s, "dual")
        col.prop(s, "tips")
        col.prop(s, "literal")
        op = col.operator("bfg.segment", icon="COLOR")
        for k in ("method", "seed", "dual", "tips", "literal", "smooth"):
            setattr(op, k, getattr(s, k))
        col.separator()
        col.prop(s, "smooth")
        row = col.row()
        row.prop(s, "as_armature")
        if s.as_armature:
            row.prop(s, "auto_weights")
        op = col.operator("bfg.skeleton", icon="ARMATURE_DATA" if s.as_armature else "CURVE_DATA")
        for k in ("method", "seed", "dual", "tips", "literal", "smooth", "as_armature", "auto_weights"):
            setattr(op, k, getattr(s, k))
        col.separator()
        col.prop(s, "refine")
        col.prop(s, "scale")
        op = col.operator("bfg.align", icon="SNAP_ON")
        op.refine, op.scale, op.method = s.refine, s.scale, s.method


def register():
    bpy.utils.register_class(BfgSettings)
    bpy.utils.register_class(BFG_PT_panel)
    bpy.types.Scene.bfg = PointerProperty(type=BfgSettings)


def unregister():
    del bpy.types.Scene.bfg
    bpy.utils.unregister_class(BFG_PT_panel)
    bpy.utils.unregister_class(BfgSettings)
