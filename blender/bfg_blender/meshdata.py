"""Blender mesh data <-> numpy arrays, with foreach_get/foreach_set (no
per-element Python loops over vertices or faces)."""

import numpy as np


def triangles(obj, world=False):
    """The object's mesh as (vertices (n, 3) float64, triangles (m, 3)
    int64, polygon of each triangle (m,) int64). Polygons with more than
    three corners are cut into Blender's loop triangles; ``world=True``
    gives world coordinates. Modifiers are not applied."""
    me = obj.data
    n = len(me.vertices)
    co = np.empty(3 * n, dtype=np.float32)
    me.vertices.foreach_get("co", co)
    v = co.reshape(n, 3).astype(np.float64)
    if world:
        m = np.array(obj.matrix_world, dtype=np.float64)
        v = v @ m[:3, :3].T + m[:3, 3]
    me.calc_loop_triangles()
    t = len(me.loop_triangles)
    tri = np.empty(3 * t, dtype=np.int32)
    me.loop_triangles.foreach_get("vertices", tri)
    poly = np.empty(t, dtype=np.int32)
    me.loop_triangles.foreach_get("polygon_index", poly)
    return v, tri.reshape(t, 3).astype(np.int64), poly.astype(np.int64)


def new_mesh(bpy, name, vertices, faces):
    """A new Blender mesh with these vertices and triangles, in this order
    (so face i of the file is polygon i). Not validated: Blender's
    ``validate`` would drop degenerate and duplicate faces and break the
    correspondence with the file."""
    me = bpy.data.meshes.new(name)
    n, m = len(vertices), len(faces)
    me.vertices.add(n)
    me.vertices.foreach_set("co", np.asarray(vertices, dtype=np.float32).ravel())
    me.loops.add(3 * m)
    me.loops.foreach_set("vertex_index", np.asarray(faces, dtype=np.int32).ravel())
    me.polygons.add(m)
    me.polygons.foreach_set("loop_start", np.arange(0, 3 * m, 3, dtype=np.int32))
    me.polygons.foreach_set("loop_total", np.full(m, 3, dtype=np.int32))
    me.update(calc_edges=True)
    return me


def polygon_labels(tri_labels, tri_polygon, n_polygons):
    """One label per polygon: the label of its first triangle (a triangle
    mesh has one triangle per polygon, so this is exact there)."""
    out = np.full(n_polygons, -1, dtype=np.int64)
    # Reverse order so the first triangle of each polygon is written last.
    out[tri_polygon[::-1]] = tri_labels[::-1]
    return out


def srgb_to_linear(c):
    """sRGB bytes (..., 3) to linear floats, as Blender stores colours."""
    c = np.asarray(c, dtype=np.float64) / 255.0
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
