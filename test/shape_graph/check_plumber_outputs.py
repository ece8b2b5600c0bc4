#!/usr/bin/env python3
"""The files of `sma plumber` on a generated sphere (test cli_plumber_sphere): a sphere has no
tubular feature, so one body of genus 0 without holes whose closed volume is that of the
inscribed icosphere, every face in segment 0 in the PLY, one node and no edge in the dot file.

usage: check_plumber_outputs.py DIR (holding plumber_sphere.{json,ply,dot,png})"""
import json
import math
import os
import sys


def main():
    d = sys.argv[1]
    report = json.load(open(os.path.join(d, "plumber_sphere.json")))
    nodes = report["shape_graph"]["nodes"]
    assert len(report["segments"]) == 1 and len(nodes) == 1, report["segments"]
    body = nodes[0]
    assert body["kind"] == "body" and body["holes"] == 0 and body["genus"] == 0, body
    ball = 4 / 3 * math.pi
    assert 0.95 * ball < body["volume"] < ball, body["volume"]  # inscribed: a little less
    assert report["shape_graph"]["arcs"] == [] and report["shape_graph"]["cycles"] == 0
    radii = report["radii"]
    assert len(radii) == 4 and all(a < b for a, b in zip(radii, radii[1:])), radii

    lines = open(os.path.join(d, "plumber_sphere.ply")).read().split("\n")
    header = lines[: lines.index("end_header")]
    faces = int(next(l for l in header if l.startswith("element face")).split()[2])
    assert "property int segment" in header, header
    assert faces == body["faces"] == 720, (faces, body["faces"])
    vertices = int(next(l for l in header if l.startswith("element vertex")).split()[2])
    start = len(header) + 1 + vertices
    assert all(lines[start + k].split()[-1] == "0" for k in range(faces))

    dot = open(os.path.join(d, "plumber_sphere.dot")).read()
    assert dot.count("[shape=") == 1 and dot.count(" -- ") == 0, dot
    png = open(os.path.join(d, "plumber_sphere.png"), "rb").read(8)
    assert png == b"\x89PNG\r\n\x1a\n", png
    print("plumber outputs ok")


if __name__ == "__main__":
    main()
