"""The BFG skeleton as Blender objects: a curve (one poly spline per chain
between caps and junctions) with empties marking caps (spheres) and
junctions (cubes), or an armature whose bones follow the chains."""

from collections import deque

import numpy as np


def chains(n, edges):
    """The skeleton split into chains: maximal paths whose inner nodes have
    degree 2. Returns lists of node ids; every edge is in exactly one chain
    (a cycle without other nodes is one closed chain)."""
    adj = [[] for _ in range(n)]
    for e, (a, b) in enumerate(edges):
        adj[a].append((b, e))
        adj[b].append((a, e))
    used = np.zeros(len(edges), dtype=bool)
    out = []

    def walk(start, nxt, e):
        path = [start]
        while True:
            used[e] = True
            path.append(nxt)
            if len(adj[nxt]) != 2:
                return path
            (a, ea), (b, eb) = adj[nxt]
            nxt, e = (a, ea) if not used[ea] else (b, eb)
            if used[e]:
                return path

    for v in range(n):
        if len(adj[v]) != 2:
            for w, e in adj[v]:
                if not used[e]:
                    out.append(walk(v, w, e))
    for v in range(n):  # pure cycles
        for w, e in adj[v]:
            if not used[e]:
                out.append(walk(v, w, e))
    return out


def make_curve(bpy, name, skeleton, matrix, collection):
    """A curve object of the skeleton's chains plus marker empties; returns
    the curve object."""
    pos = skeleton.positions
    edges = skeleton.edges
    kinds = skeleton.kinds
    cu = bpy.data.curves.new(name, "CURVE")
    cu.dimensions = "3D"
    span = float(np.ptp(pos, axis=0).max()) if len(pos) else 1.0
    cu.bevel_depth = 0.006 * span
    for chain in chains(len(pos), edges):
        sp = cu.splines.new("POLY")
        sp.points.add(len(chain) - 1)
        co = np.ones((len(chain), 4))
        co[:, :3] = pos[chain]
        sp.points.foreach_set("co", co.ravel())
    obj = bpy.data.objects.new(name, cu)
    obj.matrix_world = matrix
    collection.objects.link(obj)
    radii = skeleton.radii
    for i, k in enumerate(kinds):
        if k not in ("cap", "junction"):
            continue
        e = bpy.data.objects.new(f"{name}.{k}.{i:03d}", None)
        e.empty_display_type = "SPHERE" if k == "cap" else "CUBE"
        e.empty_display_size = max(float(radii[i]), 0.01 * span) * 0.6
        e.location = pos[i]
        e.parent = obj
        e["bfg_kind"] = k
        collection.objects.link(e)
    obj["bfg_nodes"] = len(pos)
    obj["bfg_edges"] = len(edges)
    obj["bfg_caps"] = kinds.count("cap")
    obj["bfg_junctions"] = kinds.count("junction")
    return obj


def bone_plan(n, edges, kinds, max_bones=64):
    """Bones along a spanning tree of the skeleton rooted at its biggest
    junction: a bone ends at every cap and junction and every ``step`` nodes
    along a chain, so the rig has at most about ``max_bones`` bones.
    Returns (head node, tail node, parent bone index or -1) triples."""
    adj = [[] for _ in range(n)]
    for a, b in edges:
        adj[a].append(b)
        adj[b].append(a)
    degree = [len(a) for a in adj]
    root = max(range(n), key=lambda v: (degree[v], -v)) if n else 0
    step = max(1, -(-n // max_bones))
    key_of = [-1] * n  # the nearest key ancestor of each node (itself if key)
    hops = [0] * n
    bone_ending = {}  # key node -> bone index
    bones = []
    seen = [False] * n
    for start in [root] + list(range(n)):
        if seen[start]:
            continue
        seen[start] = True
        key_of[start] = start
        queue = deque([start])
        while queue:
            v = queue.popleft()
            for w in adj[v]:
                if seen[w]:
                    continue
                seen[w] = True
                anc = key_of[v]
                hops[w] = hops[v] + 1
                if degree[w] != 2 or hops[w] >= step:
                    bones.append((anc, w, bone_ending.get(anc, -1)))
                    bone_ending[w] = len(bones) - 1
                    key_of[w] = w
                    hops[w] = 0
                else:
                    key_of[w] = anc
                queue.append(w)
    return bones


def make_armature(bpy, name, skeleton, obj, collection, auto_weights):
    """An armature whose bones follow the skeleton (``bone_plan``); with
    ``auto_weights`` the mesh object is parented to it with Blender's
    automatic (bone heat) weights. Returns the armature object."""
    pos = skeleton.positions
    plan = bone_plan(len(pos), skeleton.edges, skeleton.kinds)
    arm = bpy.data.armatures.new(name)
    rig = bpy.data.objects.new(name, arm)
    rig.matrix_world = obj.matrix_world.copy()
    collection.objects.link(rig)
    view_layer = bpy.context.view_layer
    for o in view_layer.objects:
        o.select_set(False)
    view_layer.objects.active = rig
    rig.select_set(True)
    bpy.ops.object.mode_set(mode="EDIT")
    ebones = []
    made = 0
    for i, (head, tail, parent) in enumerate(plan):
        up = ebones[parent] if parent >= 0 else None
        if np.linalg.norm(pos[tail] - pos[head]) < 1e-9:
            ebones.append(up)  # Blender deletes zero-length bones: skip it
            continue
        b = arm.edit_bones.new(f"bfg.{i:03d}")
        b.head = pos[head]
        b.tail = pos[tail]
        if up is not None:
            b.parent = up
            b.use_connect = True
        ebones.append(b)
        made += 1
    bpy.ops.object.mode_set(mode="OBJECT")
    rig["bfg_bones"] = made
    if auto_weights and made:
        obj.select_set(True)
        rig.select_set(True)
        view_layer.objects.active = rig
        bpy.ops.object.parent_set(type="ARMATURE_AUTO")
    return rig
