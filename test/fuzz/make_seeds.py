#!/usr/bin/env python3
# Writes the seed corpus of the fuzz targets, test/fuzz/corpus/<target>/, from hand-written
# meshes and from surfaces of `sma generate` (coordinates rounded to 4 significant digits so
# that the files stay small and the mutations hit numbers of a few characters).
#
# Usage: test/fuzz/make_seeds.py SMA_EXECUTABLE
# The seeds are committed; rerun this only to change them.

import os
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")

TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
CUBE_V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
CUBE_Q = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def g(x):
    return "%.4g" % x


def off_text(points, faces, header="OFF"):
    lines = [header, "%d %d 0" % (len(points), len(faces))]
    lines += [" ".join(g(c) for c in p) for p in points]
    lines += [" ".join(str(i) for i in (len(f),) + tuple(f)) for f in faces]
    return "\n".join(lines) + "\n"


def read_off(path):
    with open(path) as f:
        tokens = f.read().split()
    assert tokens[0] == "OFF"
    nv, nf = int(tokens[1]), int(tokens[2])
    k = 4
    points = []
    for _ in range(nv):
        points.append(tuple(float(t) for t in tokens[k:k + 3]))
        k += 3
    faces = []
    for _ in range(nf):
        n = int(tokens[k])
        faces.append(tuple(int(t) for t in tokens[k + 1:k + 1 + n]))
        k += n + 1
    return points, faces


def generate(sma, surface, *args):
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "m.off")
        subprocess.run([sma, "generate", surface, "--out", path] + list(args), check=True,
                       stdout=subprocess.DEVNULL)
        return read_off(path)


def triangles(faces):
    out = []
    for f in faces:
        out += [(f[0], f[i], f[i + 1]) for i in range(1, len(f) - 1)]
    return out


def ply_ascii(points, faces):
    head = ["ply", "format ascii 1.0", "comment fuzz seed", "element vertex %d" % len(points),
            "property float x", "property float y", "property float z",
            "property uchar red", "property uchar green", "property uchar blue",
            "element face %d" % len(faces), "property list uchar int vertex_indices", "end_header"]
    body = [" ".join(g(c) for c in p) + " 200 100 50" for p in points]
    body += [" ".join(str(i) for i in (len(f),) + tuple(f)) for f in faces]
    return ("\n".join(head + body) + "\n").encode()


def ply_binary(points, faces, big_endian=False, coordinate="double"):
    e = ">" if big_endian else "<"
    c = "d" if coordinate == "double" else "f"
    head = ["ply", "format binary_%s_endian 1.0" % ("big" if big_endian else "little"),
            "element vertex %d" % len(points), "property %s x" % coordinate,
            "property %s y" % coordinate, "property %s z" % coordinate,
            "element face %d" % len(faces), "property list uchar int vertex_indices", "end_header"]
    data = ("\n".join(head) + "\n").encode()
    for p in points:
        data += struct.pack(e + c * 3, *p)
    for f in faces:
        data += struct.pack(e + "B" + "i" * len(f), len(f), *f)
    return data


def normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def stl_ascii(points, faces):
    out = ["solid seed"]
    for f in triangles(faces):
        p = [points[i] for i in f]
        out.append(" facet normal %s" % " ".join(g(x) for x in normal(*p)))
        out.append("  outer loop")
        out += ["   vertex %s" % " ".join(g(x) for x in q) for q in p]
        out.append("  endloop")
        out.append(" endfacet")
    out.append("endsolid seed")
    return ("\n".join(out) + "\n").encode()


def stl_binary(points, faces):
    tris = triangles(faces)
    data = b"binary seed".ljust(80, b" ") + struct.pack("<I", len(tris))
    for f in tris:
        p = [points[i] for i in f]
        data += struct.pack("<3f", *normal(*p))
        for q in p:
            data += struct.pack("<3f", *q)
        data += b"\0\0"
    return data


def obj_text(points, faces, negative=False, with_uv_normals=False):
    out = ["# fuzz seed", "o seed"]
    out += ["v %s" % " ".join(g(c) for c in p) for p in points]
    if with_uv_normals:
        out += ["vt %s %s" % (g(p[0]), g(p[1])) for p in points]
        out += ["vn 0 0 1"]
    out.append("g all")
    n = len(points)
    for f in faces:
        idx = [(i - n) if negative else (i + 1) for i in f]
        if with_uv_normals:
            out.append("f " + " ".join("%d/%d/%d" % (i, i, -1 if negative else 1) for i in idx))
        else:
            out.append("f " + " ".join(str(i) for i in idx))
    return ("\n".join(out) + "\n").encode()


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def main():
    sma = sys.argv[1]
    disk = generate(sma, "disk", "-n", "1")
    disk2 = generate(sma, "disk", "-n", "2")
    torus = generate(sma, "torus", "-n", "3")
    torus4 = generate(sma, "torus", "-n", "4")
    sphere = generate(sma, "sphere", "-n", "1")
    sphere2 = generate(sma, "sphere", "-n", "2")
    cylinder = generate(sma, "cylinder", "-n", "3")
    cone = generate(sma, "cone", "-n", "2")
    holes = generate(sma, "sphere-holes", "-k", "2", "-n", "3")
    genus2 = generate(sma, "genus", "-g", "2", "-n", "6")

    # --- OFF: valid and slightly invalid
    off = "fuzz_read_off"
    write(off, "tetrahedron.off", off_text(TETRA_V, TETRA_F))
    write(off, "cube_quads.off", off_text(CUBE_V, CUBE_Q))
    write(off, "disk.off", off_text(*disk))
    write(off, "torus.off", off_text(*torus))
    write(off, "comments_and_colors.off",
          "# a comment\nCOFF\n4 4 6\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
          "0 0 1 9 9 9 255\n3 0 2 1 1 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
    write(off, "normals.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n")
    write(off, "nan.off", "OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n")
    write(off, "index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    write(off, "repeated_vertex.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n")
    write(off, "non_manifold_edge.off",
          "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n")
    write(off, "bowtie.off",
          "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n")
    write(off, "inconsistent.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n")
    write(off, "truncated.off", off_text(TETRA_V, TETRA_F)[:-12])
    write(off, "huge_counts.off", "OFF\n2000000000 2000000000 0\n0 0 0\n")
    write(off, "negative_count.off", "OFF\n-3 1 0\n0 0 0\n")
    write(off, "binary.off", b"OFF BINARY\n" + struct.pack(">iii", 3, 1, 0) +
          struct.pack(">9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack(">iiiii", 3, 0, 1, 2, 0))

    # --- OBJ
    obj = "fuzz_read_obj"
    write(obj, "tetrahedron.obj", obj_text(TETRA_V, TETRA_F))
    write(obj, "cube_quads_negative.obj", obj_text(CUBE_V, CUBE_Q, negative=True))
    write(obj, "disk_vt_vn.obj", obj_text(*disk, with_uv_normals=True))
    write(obj, "torus_negative_vt_vn.obj", obj_text(*torus, negative=True, with_uv_normals=True))
    write(obj, "slashes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nusemtl m\ns off\nf 1//1 2//1 3//1\n")
    write(obj, "index_zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
    write(obj, "out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9\n")
    write(obj, "inf.obj", "v 0 0 inf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    write(obj, "lines_points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\np 3\nf 1 2 3\n")

    # --- PLY
    ply = "fuzz_read_ply"
    write(ply, "tetrahedron_ascii.ply", ply_ascii(TETRA_V, TETRA_F))
    write(ply, "cube_quads_binary_le.ply", ply_binary(CUBE_V, CUBE_Q))
    write(ply, "disk_binary_be_float.ply", ply_binary(*disk, big_endian=True, coordinate="float"))
    write(ply, "torus_binary_le.ply", ply_binary(*torus))
    write(ply, "edges_and_properties.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
          "property double z\nproperty double nx\nproperty double ny\nproperty double nz\n"
          "property int id\nelement face 1\nproperty list uchar int vertex_indices\n"
          "property int label\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
          "end_header\n0 0 0 0 0 1 0\n1 0 0 0 0 1 1\n0 1 0 0 0 1 2\n3 0 1 2 7\n0 1\n")
    write(ply, "huge_count_binary.ply",
          b"ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
          b"property float y\nproperty float z\nelement face 1\n"
          b"property list uchar int vertex_indices\nend_header\n" + struct.pack("<3f", 0, 0, 0))
    write(ply, "truncated_binary.ply", ply_binary(TETRA_V, TETRA_F)[:-7])

    # --- STL
    stl = "fuzz_read_stl"
    write(stl, "tetrahedron_ascii.stl", stl_ascii(TETRA_V, TETRA_F))
    write(stl, "tetrahedron_binary.stl", stl_binary(TETRA_V, TETRA_F))
    write(stl, "cube_binary.stl", stl_binary(CUBE_V, CUBE_Q))
    write(stl, "disk_ascii.stl", stl_ascii(*disk))
    write(stl, "torus_binary.stl", stl_binary(*torus))
    write(stl, "wrong_count_binary.stl", stl_binary(TETRA_V, TETRA_F)[:80] + struct.pack("<I", 9) +
          stl_binary(TETRA_V, TETRA_F)[84:])
    write(stl, "solid_header_binary.stl", b"solid but binary".ljust(80, b" ") +
          stl_binary(TETRA_V, TETRA_F)[80:])

    # --- the algorithms: small valid surfaces of every topology, a few invalid ones
    alg = "fuzz_algorithms"
    write(alg, "tetrahedron.off", off_text(TETRA_V, TETRA_F))
    write(alg, "cube_quads.off", off_text(CUBE_V, CUBE_Q))
    write(alg, "disk.off", off_text(*disk))
    write(alg, "disk2.off", off_text(*disk2))
    write(alg, "torus.off", off_text(*torus))
    write(alg, "torus4.off", off_text(*torus4))
    write(alg, "sphere.off", off_text(*sphere))
    write(alg, "sphere2.off", off_text(*sphere2))
    write(alg, "cylinder.off", off_text(*cylinder))
    write(alg, "cone.off", off_text(*cone))
    write(alg, "sphere_2_holes.off", off_text(*holes))
    write(alg, "genus2.off", off_text(*genus2))
    write(alg, "two_tetrahedra.off",
          off_text(TETRA_V + [(x + 3, y, z) for x, y, z in TETRA_V],
                   TETRA_F + [tuple(i + 4 for i in f) for f in TETRA_F]))
    write(alg, "flat_triangle.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 3\n3 1 2 3\n3 0 2 1\n")


if __name__ == "__main__":
    main()
