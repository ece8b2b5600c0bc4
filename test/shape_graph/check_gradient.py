#!/usr/bin/env python3
"""sma field --gradient: the per-face gradients of a linear field on a flat disk are its
direction (known answer), in an ASCII PLY whose doubles read back as written.

usage: check_gradient.py SMA WORK_DIR"""
import os
import subprocess
import sys


def run(args):
    result = subprocess.run(args, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(args)} failed ({result.returncode}): {result.stderr}")
    return result.stdout


def read_ply(path):
    """(vertex properties, face properties, vertex rows, face rows) of an ASCII PLY."""
    with open(path) as f:
        lines = f.read().split("\n")
    counts, props, element, i = {}, {"vertex": [], "face": []}, None, 0
    while lines[i] != "end_header":
        words = lines[i].split()
        if words[0] == "element":
            element = words[1]
            counts[element] = int(words[2])
        elif words[0] == "property":
            props[element].append(words[-1])
        i += 1
    i += 1
    vertices = [lines[i + k].split() for k in range(counts["vertex"])]
    faces = [lines[i + counts["vertex"] + k].split() for k in range(counts["face"])]
    return props, vertices, faces


def main():
    sma, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    disk = os.path.join(work, "gradient_disk.off")
    grad = os.path.join(work, "gradient_disk.ply")
    n = 4
    run([sma, "generate", "disk", "-n", str(n), "--out", disk])
    out = run([sma, "field", disk, "--kind", "height", "--direction", "1,0,0", "--gradient", grad])
    assert '"gradient"' in out, out
    props, vertices, faces = read_ply(grad)
    assert props["vertex"][:3] == ["x", "y", "z"] and "field" in props["vertex"], props
    assert len(faces) == 6 * n * n, len(faces)
    # the field is x: each vertex's value is its x coordinate, bit for bit
    fx = props["vertex"].index("field")
    for row in vertices:
        assert float(row[fx]) == float(row[0]), row
    gx = [p for p in props["face"]].index("gx")
    # a face row is "3 i j k" then the face properties after the list
    for row in faces:
        g = [float(v) for v in row[4 + gx - 1: 4 + gx + 2]]
        assert abs(g[0] - 1) < 1e-12 and abs(g[1]) < 1e-12 and g[2] == 0, row
    # a bad output name is refused before any work, exit 2 with one line
    bad = subprocess.run([sma, "field", disk, "--kind", "height", "--gradient", os.path.join(work, "g.off")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "must end in .ply" in bad.stderr, (bad.returncode, bad.stderr)
    print("gradient ok:", len(faces), "faces")


if __name__ == "__main__":
    main()
