"""BFG for Blender: colour a mesh by its parts, build its curve-skeleton (or
an armature with automatic weights), align one mesh onto another, and import
OFF/PLY/OBJ/STL with the bfg reader.

Needs the ``bfg`` Python package (the wheel of adapters/python) importable
by Blender's Python; README.md, section "Blender", says how.
"""

bl_info = {
    "name": "BFG: segment, skeleton, align",
    "author": "bfg",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > BFG; File > Import > BFG mesh",
    "description": "Breadth-first graph segmentation, curve-skeletons and alignment of meshes",
    "category": "Mesh",
}

from . import operators, panel  # noqa: E402

_modules = (operators, panel)


def register():
    for m in _modules:
        m.register()


def unregister():
    for m in reversed(_modules):
        m.unregister()
