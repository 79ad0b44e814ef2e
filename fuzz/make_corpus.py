#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/
(generated, never committed: fuzz/.gitignore lists corpus/).

Each seed is a small valid input in the target's framing (see the target's
doc comment): a tetrahedron, a quad, a two-component soup, a few broken
variants. libFuzzer mutates from these. Usage: python3 fuzz/make_corpus.py
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
TET_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
QUAD_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]


def put(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def off(v, f, kw="OFF"):
    s = f"{kw}\n{len(v)} {len(f)} 0\n"
    s += "".join(" ".join(map(str, p)) + "\n" for p in v)
    s += "".join(f"{len(x)} " + " ".join(map(str, x)) + "\n" for x in f)
    return s


def obj(v, f):
    s = "".join("v " + " ".join(map(str, p)) + "\n" for p in v)
    return s + "".join("f " + " ".join(str(i + 1) for i in x) + "\n" for x in f)


def stl_ascii_body(v, f):
    s = ""
    for t in f:
        s += "facet normal 0 0 1\nouter loop\n"
        s += "".join("vertex " + " ".join(map(str, v[i])) + "\n" for i in t)
        s += "endloop\nendfacet\n"
    return s + "endsolid fuzz\n"


def stl_binary_body(v, f):
    b = b""
    for t in f:
        b += struct.pack("<3f", 0, 0, 1)
        for i in t:
            b += struct.pack("<3f", *v[i])
        b += b"\0\0"
    return b


def main():
    # OFF and OBJ: whole files.
    put("off", "tet", off(TET_V, TET_F))
    put("off", "quad", off(QUAD_V, [(0, 1, 2, 3)], "COFF"))
    put("off", "comments", "# c\nOFF # x\n3 1\n0 0 0\n1 0 0 \n0 1 0\n3 0 1 2 255 0 0\n")
    put("off", "nOFF", "nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    put("off", "huge", "OFF\n1000000000000 1 0\n0 0 0\n")
    put("obj", "tet", obj(TET_V, TET_F))
    put("obj", "rel", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf -3/1/1 -2/1/1 -1/1/1\n")
    put("obj", "groups", "o a\ng b\nv 0 0 0 1\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl m\nf 1 2 3 4\n")
    # PLY: selector byte (template/endianness), two count records
    # (byte < 240, then the count % 32), then the body.
    for which in range(5):
        for fmt_bit in (0, 64):
            sel = which + fmt_bit
            # Template 2 and 3 reorder or retype properties: the body is a
            # byte salad the fuzzer reshapes; 0, 1 and 4 get real bodies.
            le = fmt_bit == 0
            e = "<" if le else ">"
            if which in (0, 4):
                vf, lf = ("3f", "B3i") if which == 0 else ("3f", "i3i")
            elif which == 1:
                vf, lf = ("3dB", "B3I")
            else:
                vf, lf = None, None
            body = b""
            if vf:
                for p in TET_V:
                    body += struct.pack(e + vf, *(list(p) + ([7] if vf == "3dB" else [])))
                for t in TET_F:
                    body += struct.pack(e + lf, 3, *t)
            else:
                body = bytes(range(64))
            put("ply_binary", f"t{which}_{'le' if le else 'be'}", bytes([sel, 0, 4, 0, 4]) + body)
        text = "".join(" ".join(map(str, p)) + (" 7" if which == 1 else "") + "\n" for p in TET_V)
        text += "".join("3 " + " ".join(map(str, t)) + (" 0.5" if which == 2 else "") + "\n" for t in TET_F)
        if which == 3:
            text = "3 1 2 3\n" + "".join(" ".join(map(str, p)) + "\n" for p in TET_V)
            text += "".join("3 " + " ".join(map(str, t)) + "\n" for t in TET_F) + "0 1\n1 2\n"
        put("ply_ascii", f"t{which}", bytes([which, 0, 4, 0, 4]) + text.encode())
    raw = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
           "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
    put("ply_ascii", "raw", b"\xcb" + raw.encode())
    put("ply_binary", "raw", b"\xcb" + raw.replace("ascii", "binary_little_endian").split("0 0 0")[0].encode()
        + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2))
    # STL ASCII: first byte even -> "solid fuzz\n" is prepended.
    put("stl_ascii", "tet", b"\0" + stl_ascii_body(TET_V, TET_F).encode())
    put("stl_ascii", "raw", b"\1solid x\n" + stl_ascii_body(QUAD_V, [(0, 1, 2), (0, 2, 3)]).encode())
    # STL binary: mode 0 = right count, 1 = count from the input, 2 = raw.
    body = stl_binary_body(TET_V, TET_F)
    put("stl_binary", "tet", b"\0" + body)
    put("stl_binary", "count", b"\1" + struct.pack("<I", 4_000_000_000) + body)
    put("stl_binary", "raw", b"\2" + b"solid" + b" " * 75 + struct.pack("<I", 4) + body)
    # Core and align: bytes are drawn by Draw; a few shapes of input.
    put("core", "path", bytes([9, 8, 0]) + b"".join(bytes([i, 0, i + 1, 0]) for i in range(8)) + bytes([0, 0, 0]))
    put("core", "star", bytes([12, 11, 0]) + b"".join(bytes([0, 0, i, 0]) for i in range(1, 12)) + bytes([1, 3, 0]))
    put("core", "cycle", bytes([6, 6, 0]) + b"".join(bytes([i, 0, (i + 1) % 6, 0]) for i in range(6)) + bytes([0, 0, 0]))
    put("core", "zeros", bytes(64))
    put("align", "tet", bytes([4, 4, 0]) + bytes(range(24)) + bytes(range(24, 48)) + bytes([0, 4, 4])
        + bytes(x for p in TET_V for c in p for x in (8 + c, 0)) + bytes(x for t in TET_F for i in t for x in (i, 0))
        + bytes([0, 10, 0, 0, 0, 0, 0, 0, 100, 4, 2, 1, 0, 0]))
    put("align", "zeros", bytes(128))
    # Networks. GraphML: the last 4 bytes are summary options.
    g = ('<?xml version="1.0"?>\n<graphml xmlns="http://graphml.graphdrawing.org/xmlns">\n'
         '<key id="w" for="edge" attr.name="weight" attr.type="double"/>\n'
         '<graph id="G" edgedefault="undirected">\n'
         + "".join(f'<node id="n{i}"/>\n' for i in range(6))
         + "".join(f'<edge source="n{a}" target="n{b}"><data key="w">1.5</data></edge>\n'
                   for a, b in [(0, 1), (1, 2), (2, 0), (2, 3), (3, 4), (4, 5), (5, 3)])
         + "</graph>\n</graphml>\n")
    put("graphml", "two_triangles", g + "\0\1\2\3")
    put("graphml", "doctype", '<?xml version="1.0"?><!DOCTYPE g [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;">]>'
        '<graphml><graph edgedefault="directed"><node id="&b;"/><edge source="x" target="y"/></graph></graphml>\0\0\0\0')
    put("graphml", "nested", "<graphml>" + "<graph>" * 50 + "</graph>" * 50 + "</graphml>\0\0\0\0")
    put("edge_list", "numbers", "\0# comment\n0 1\n1 2\n2 0\n2 3 0.5\n")
    put("edge_list", "names", "\1a,b\nb,c\nc,a\n")
    put("edge_list", "index", "\2% x\n1 5\n5 9\n")
    put("matrix_market", "pattern", "%%MatrixMarket matrix coordinate pattern symmetric\n% c\n4 4 4\n2 1\n3 2\n4 3\n4 1\n")
    put("matrix_market", "real", "%%MatrixMarket matrix coordinate real general\n3 3 2\n1 2 0.5\n2 3 -1\n")
    put("network_summary", "path", bytes([9, 8, 0]) + b"".join(bytes([i, 0, i + 1, 0]) for i in range(8)) + bytes(8))
    put("network_summary", "zeros", bytes(64))


if __name__ == "__main__":
    main()
