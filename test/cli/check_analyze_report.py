#!/usr/bin/env python3
"""Checks `sma analyze` against computations made here, in Python, from the files themselves.

  check_analyze_report.py run SMA MESH.off [--fast] [--patch]  analyze MESH and check the report
  check_analyze_report.py generated SMA    the same on a genus-2 surface with 2 holes and on a
                                           sphere with 3 holes (a patch)
  check_analyze_report.py bad-input SMA    unreadable file, invalid mesh, DIR not writable, ...,
                                           and a mesh on which one stage fails (exit status 3)
  check_analyze_report.py punch-holes IN.off OUT.off K   remove K vertex 3-rings far apart (K holes)

Each mode works in a temporary directory of its own.

Independent computations: V - E + F, boundary cycles and components from the OFF file, hence the
genus; the radii of the bubbles from the edge lengths and the bounding box; every UV triangle of
the OBJs positive in exact rational arithmetic; the cut-open surface of the OBJ one disk per chart
(its own V - E + F and boundary count); PLY headers; every PNG decoded (chunks, CRCs, zlib).
Exit status 0 when every check passed, 1 otherwise (the failures are printed).
"""

import json
import os
import re
import resource
import signal
import stat
import struct
import subprocess
import sys
import tempfile
import time
import zlib
from fractions import Fraction

FAILURES = []


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL: " + message)
    return condition


# ---------------------------------------------------------------- meshes read here

def read_off(path):
    """Points and faces of an OFF file (polygons fanned into triangles)."""
    words = []
    with open(path) as f:
        for line in f:
            words += line.split("#")[0].split()
    if words[0] != "OFF":
        raise ValueError(path + ": not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    at = 4
    points = []
    for _ in range(nv):
        points.append(tuple(float(x) for x in words[at:at + 3]))
        at += 3
    faces = []
    for _ in range(nf):
        k = int(words[at])
        ids = [int(x) for x in words[at + 1:at + 1 + k]]
        at += 1 + k
        for i in range(1, k - 1):
            faces.append((ids[0], ids[i], ids[i + 1]))
    return points, faces


def write_off(path, points, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p in points:
            f.write("%r %r %r\n" % p)
        for t in faces:
            f.write("3 %d %d %d\n" % t)


class Union_find:
    def __init__(self, n):
        self.parent = list(range(n))

    def find(self, i):
        while self.parent[i] != i:
            self.parent[i] = self.parent[self.parent[i]]
            i = self.parent[i]
        return i

    def join(self, a, b):
        self.parent[self.find(a)] = self.find(b)


def topology(faces):
    """V, E, F, components, boundary cycles and genus of a manifold triangle mesh."""
    used = sorted({v for t in faces for v in t})
    index = {v: i for i, v in enumerate(used)}
    edge_faces = {}
    for t in faces:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            edge_faces.setdefault((min(a, b), max(a, b)), []).append((a, b))
    uf = Union_find(len(used))
    for t in faces:
        uf.join(index[t[0]], index[t[1]])
        uf.join(index[t[0]], index[t[2]])
    roots = {uf.find(i) for i in range(len(used))}
    # boundary edges, oriented as in their one face: a boundary cycle follows them
    boundary = {a: b for e, hs in edge_faces.items() if len(hs) == 1 for a, b in hs}
    cycles, seen = [], set()
    for start in boundary:
        if start in seen:
            continue
        cycle, v = [], start
        while v not in seen:
            seen.add(v)
            cycle.append(v)
            v = boundary[v]
        cycles.append(cycle)
    chi = {r: 0 for r in roots}
    for v in used:
        chi[uf.find(index[v])] += 1
    for (a, _b) in edge_faces:
        chi[uf.find(index[a])] -= 1
    for t in faces:
        chi[uf.find(index[t[0]])] += 1
    holes = {r: 0 for r in roots}
    for c in cycles:
        holes[uf.find(index[c[0]])] += 1
    genus = sum((2 - chi[r] - holes[r]) // 2 for r in roots)
    return {"vertices": len(used), "edges": len(edge_faces), "faces": len(faces), "components": len(roots),
            "boundaries": len(cycles), "euler_characteristic": sum(chi.values()), "genus": genus,
            "boundary_edges": sum(1 for hs in edge_faces.values() if len(hs) == 1)}


def punch_holes(points, faces, k):
    """Removes the 3-ring stars of k vertices chosen far apart (breadth-first), so that the
    surface gets k boundaries and keeps its genus; unused vertices are dropped."""
    neighbours = {}
    for t in faces:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            neighbours.setdefault(a, set()).add(b)
            neighbours.setdefault(b, set()).add(a)

    def distances(sources):
        d = {s: 0 for s in sources}
        frontier = list(sources)
        while frontier:
            nxt = []
            for v in frontier:
                for w in neighbours[v]:
                    if w not in d:
                        d[w] = d[v] + 1
                        nxt.append(w)
            frontier = nxt
        return d

    centres = [faces[0][0]]
    while len(centres) < k:
        d = distances(centres)
        centres.append(max(d, key=lambda v: (d[v], -v)))
    d = distances(centres)
    removed = {v for v, dv in d.items() if dv < 3}
    kept_faces = [t for t in faces if not any(v in removed for v in t)]
    used = sorted({v for t in kept_faces for v in t})
    index = {v: i for i, v in enumerate(used)}
    return [points[v] for v in used], [tuple(index[v] for v in t) for t in kept_faces]


def read_obj(path):
    """Positions, texture coordinates (as exact fractions) and faces (position, uv) of an OBJ."""
    positions, uvs, faces = [], [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                positions.append(tuple(float(x) for x in w[1:4]))
            elif w[0] == "vt":
                uvs.append((Fraction(float(w[1])), Fraction(float(w[2]))))
            elif w[0] == "f":
                corners = [tuple(int(x) - 1 for x in c.split("/")[:2]) for c in w[1:]]
                faces.append(corners)
    return positions, uvs, faces


def read_ply_header(path):
    with open(path, "rb") as f:
        header = b""
        while not header.endswith(b"end_header\n"):
            line = f.readline()
            if not line:
                break
            header += line
    text = header.decode("ascii", "replace")
    counts = dict((m.group(1), int(m.group(2))) for m in re.finditer(r"element (\w+) (\d+)", text))
    return text, counts


# ---------------------------------------------------------------- PNG decoded here

def png_size(path):
    """(width, height) of a valid PNG: signature, chunk CRCs, IHDR first, IEND last, and the
    inflated IDAT holding exactly one filter byte plus the pixels of every row. None if invalid."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    at, chunks, idat = 8, [], b""
    while at + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        crc = struct.unpack(">I", data[at + 8 + length:at + 12 + length])[0]
        if zlib.crc32(kind + body) & 0xFFFFFFFF != crc:
            return None
        chunks.append((kind, body))
        if kind == b"IDAT":
            idat += body
        at += 12 + length
    if not chunks or chunks[0][0] != b"IHDR" or chunks[-1][0] != b"IEND":
        return None
    width, height, depth, colour = struct.unpack(">IIBB", chunks[0][1][:10])
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if depth != 8 or channels is None:
        return None
    try:
        raw = zlib.decompress(idat)
    except zlib.error:
        return None
    if len(raw) != height * (1 + width * channels):
        return None
    return width, height


# ---------------------------------------------------------------- the checks

STAGES = ["checks", "bubbles", "segmentation", "reeb", "cut", "global", "patch"]
STAGE_FIELDS = ["id", "title", "status", "reason", "seconds", "commands", "images", "files", "results"]
REPORT_FIELDS = ["format", "version", "input", "command", "fast", "mesh", "stages", "all_succeeded",
                 "failed_stages", "seconds"]


def check_uv_obj(path, expected_charts, expected_faces):
    """Every UV triangle counter-clockwise (exact), UVs in [0, 1]^2, and the surface cut open
    along the seams (faces over texture indices) is `expected_charts` disks."""
    positions, uvs, faces = read_obj(path)
    check(len(faces) == expected_faces, "%s: %d faces, expected %d" % (path, len(faces), expected_faces))
    non_positive = 0
    for corners in faces:
        (a, b, c) = [uvs[t] for _, t in corners]
        if (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0:
            non_positive += 1
    check(non_positive == 0, "%s: %d UV triangles of zero or negative area" % (path, non_positive))
    check(all(0 <= u <= 1 and 0 <= v <= 1 for u, v in uvs), path + ": a UV outside [0, 1]^2")
    disks = topology([tuple(t for _, t in corners) for corners in faces])
    check(disks["components"] == expected_charts and disks["genus"] == 0 and
          disks["boundaries"] == expected_charts and disks["euler_characteristic"] == expected_charts,
          "%s: the cut-open surface is not %d disks: %s" % (path, expected_charts, disks))
    return disks


def check_shape_graph(report_dir, results, faces):
    """The shape graph file against the stage's counts: nodes by kind, arcs and junctions, every
    face in one node, arcs between existing nodes, and nodes - arcs + cycles = components."""
    graph = json.load(open(os.path.join(report_dir, "shape_graph.json")))
    nodes, arcs = graph["nodes"], graph["arcs"]
    for kind, key in (("tube", "tubes"), ("cap", "caps"), ("body", "bodies")):
        count = sum(1 for n in nodes if n["kind"] == kind)
        check(count == results[key], "shape graph: %d %s nodes, the stage says %d" % (count, kind, results[key]))
    check(len(arcs) == results["arcs"], "shape graph: %d arcs, the stage says %d" % (len(arcs), results["arcs"]))
    check(sum(n["faces"] for n in nodes) == faces, "shape graph: the nodes do not hold every face once")
    check(all(0 <= a["source"] < len(nodes) and 0 <= a["target"] < len(nodes) for a in arcs), "arc ends")
    for name, key in (("H", "h_junctions"), ("T", "t_junctions")):
        count = sum(1 for a in arcs if a["junction"] == name)
        check(count == results[key], "shape graph: %d %s-junctions, the stage says %d" % (count, name, results[key]))
    check(len(nodes) - len(arcs) + graph["cycles"] == graph["components"], "shape graph: Euler relation")
    check(png_size(os.path.join(report_dir, "plumber.png")) is not None, "plumber.png")


def check_report(report_dir, mesh_path, fast, expect_patch):
    report = json.load(open(os.path.join(report_dir, "report.json")))
    for field in REPORT_FIELDS:
        check(field in report, "report.json has no field '%s'" % field)
    stages = {s["id"]: s for s in report["stages"]}
    check([s["id"] for s in report["stages"]] == STAGES, "stages: %s" % [s["id"] for s in report["stages"]])
    for s in report["stages"]:
        for field in STAGE_FIELDS:
            check(field in s, "stage %s has no field '%s'" % (s["id"], field))
    points, faces = read_off(mesh_path)
    topo = topology(faces)
    mesh = report["mesh"]
    for key in ("vertices", "edges", "faces", "genus", "euler_characteristic"):
        check(mesh[key] == topo[key], "mesh.%s = %s, computed %s" % (key, mesh[key], topo[key]))
    check(len(mesh["boundaries"]) == topo["boundaries"],
          "mesh.boundaries: %d, computed %d" % (len(mesh["boundaries"]), topo["boundaries"]))
    check(len(mesh["components"]) == topo["components"], "mesh.components")
    checks = stages["checks"]["results"]
    check(checks["genus"] == topo["genus"] and checks["boundaries"] == topo["boundaries"],
          "checks stage: genus %s boundaries %s" % (checks["genus"], checks["boundaries"]))

    # statuses: everything ran; Plumber up to its face limit; the patch only for patches
    plumber_limit = 8000 if fast else 20000
    check(stages["segmentation"]["status"] == ("ok" if topo["faces"] <= plumber_limit else "not_applicable"),
          "segmentation status %s %s" % (stages["segmentation"]["status"], stages["segmentation"]["reason"]))
    for sid in ("checks", "bubbles", "reeb", "cut", "global"):
        check(stages[sid]["status"] == "ok", "stage %s: %s %s" % (sid, stages[sid]["status"], stages[sid]["reason"]))
    check(stages["patch"]["status"] == ("ok" if expect_patch else "not_applicable"),
          "patch status %s" % stages["patch"]["status"])
    check(report["all_succeeded"] is True and report["failed_stages"] == [], "all_succeeded")

    if stages["segmentation"]["status"] == "ok":
        check_shape_graph(report_dir, stages["segmentation"]["results"], topo["faces"])

    # bubbles: the automatic radii from the shortest edge to half the diagonal (Section 2.3.1)
    bubbles = stages["bubbles"]["results"]
    radii = bubbles["radii"]
    check(len(radii) == (3 if fast else 5), "%d radii" % len(radii))
    shortest = min(sum((points[a][k] - points[b][k]) ** 2 for k in range(3)) ** 0.5
                   for t in faces for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])))
    diagonal = sum((max(p[k] for p in points) - min(p[k] for p in points)) ** 2 for k in range(3)) ** 0.5
    check(abs(radii[0] - shortest) <= 1e-12 * diagonal, "first radius %r, shortest edge %r" % (radii[0], shortest))
    check(abs(radii[-1] - diagonal / 2) <= 1e-12 * diagonal, "last radius %r, half diagonal %r" % (radii[-1], diagonal / 2))
    if bubbles["sampled"]:
        check(0 < bubbles["centres"] < topo["vertices"], "bubbles: %d sampled centres" % bubbles["centres"])
    else:
        check(bubbles["centres"] == topo["vertices"], "bubbles: %d centres" % bubbles["centres"])
    for scale in bubbles["scales"]:
        check(sum(scale["labels"].values()) == bubbles["centres"], "labels at radius %r" % scale["radius"])

    # Reeb graph: g loops on a closed surface, g to 2g + b - 1 with boundaries (Proposition 6)
    reeb = stages["reeb"]["results"]
    g, b = topo["genus"], topo["boundaries"]
    if b == 0:
        check(reeb["cycles"] == g, "Reeb graph: %d loops, genus %d" % (reeb["cycles"], g))
    else:
        check(g <= reeb["cycles"] <= 2 * g + b - 1, "Reeb graph: %d loops, genus %d, %d boundaries" % (reeb["cycles"], g, b))
    check(reeb["nodes"] - reeb["arcs"] + reeb["cycles"] == topo["components"], "Reeb graph: nodes - arcs + loops")

    # the harmonic field: minimum and maximum at the vertices the report names
    text, counts = read_ply_header(os.path.join(report_dir, "harmonic.ply"))
    check(counts.get("vertex") == topo["vertices"] and counts.get("face") == topo["faces"], "harmonic.ply counts")
    check("property double field" in text and "property uchar red" in text, "harmonic.ply properties")
    field = []
    with open(os.path.join(report_dir, "harmonic.ply")) as f:
        for line in f:
            if line.startswith("end_header"):
                break
        names = [l.split()[-1] for l in text.splitlines() if l.startswith("property") and "list" not in l]
        column = names.index("field")
        for _ in range(counts["vertex"]):
            field.append(float(f.readline().split()[column]))
    check(field.index(min(field)) == reeb["minimum_vertex"] and field.index(max(field)) == reeb["maximum_vertex"],
          "harmonic field extremes at vertices %d, %d" % (field.index(min(field)), field.index(max(field))))
    text, counts = read_ply_header(os.path.join(report_dir, "labels.ply"))
    check(counts.get("vertex") == topo["vertices"] and "property uchar red" in text, "labels.ply")

    # cut and global parameterization: a disk per component, every UV triangle positive
    check(stages["cut"]["results"]["curves"] >= 1 or (g == 0 and b <= 1), "cut curves")
    glob = stages["global"]["results"]
    check(glob["bijective"] is True and glob["distortion"]["flipped_faces"] == 0, "global: bijective")
    check(len(glob["charts"]) == topo["components"], "global: charts")
    check_uv_obj(os.path.join(report_dir, "surface.obj"), topo["components"], topo["faces"])
    if expect_patch:
        patch = stages["patch"]["results"]
        check(patch["bijective"] is True, "patch: bijective")
        check_uv_obj(os.path.join(report_dir, "patch.obj"), 1, patch["faces"])

    # the page: every section, every picture a valid PNG, every picture of the JSON on the page
    page = open(os.path.join(report_dir, "index.html"), encoding="utf-8").read()
    check("http://" not in page and "https://" not in page, "the page refers to the network")
    for sid in ["summary"] + ["stage-" + s for s in STAGES]:
        check('<section id="%s">' % sid in page, "no section %s on the page" % sid)
    sources = re.findall(r'<img src="([^"]+)"', page)
    check(len(sources) >= 9, "%d pictures on the page" % len(sources))
    for src in sources:
        path = os.path.join(report_dir, src)
        check(os.path.isfile(path) and png_size(path) is not None, "picture %s missing or not a valid PNG" % src)
    listed = [i["file"] for s in report["stages"] for i in s["images"]]
    check(sorted(listed) == sorted(sources), "pictures of report.json and of the page differ")
    for s in report["stages"]:
        for name in s["files"]:
            check(os.path.isfile(os.path.join(report_dir, name)), "file %s of stage %s missing" % (name, s["id"]))
    leftovers = [n for n in os.listdir(os.path.dirname(os.path.abspath(report_dir))) if ".tmp-" in n]
    check(not leftovers, "temporary files left: %s" % leftovers)
    return report


def run_analyze(sma, mesh, out, fast=False):
    command = [sma, "analyze", mesh, "--out", out] + (["--fast"] if fast else [])
    start = time.monotonic()
    result = subprocess.run(command, capture_output=True, text=True)
    seconds = time.monotonic() - start
    print("%s: exit %d in %.2f s" % (" ".join(command), result.returncode, seconds))
    check(result.returncode == 0, "exit status %d, stderr: %s" % (result.returncode, result.stderr))
    check(result.stderr == "", "stderr not empty: %r" % result.stderr)
    summary = json.loads(result.stdout)
    check(summary["index"] == os.path.join(out, "index.html"), "stdout names %s" % summary["index"])
    return seconds


def run_and_check(sma, mesh, work, fast=False, expect_patch=False):
    out = os.path.join(work, "report")
    run_analyze(sma, mesh, out, fast)
    if not FAILURES:
        check_report(out, mesh, fast, expect_patch)
        # a second run replaces the first report whole
        run_analyze(sma, mesh, out, fast)
        check(os.path.isfile(os.path.join(out, "index.html")), "the second run left no page")


def generated(sma, work):
    """A genus-2 surface with two holes (sma generate genus, then two stars removed here) and a
    sphere with three holes (a genus-0 patch: the patch parameterization runs)."""
    closed = os.path.join(work, "genus2.off")
    subprocess.run([sma, "generate", "genus", "--genus", "2", "--resolution", "12", "--out", closed],
                   check=True, capture_output=True)
    points, faces = read_off(closed)
    holed = os.path.join(work, "genus2_holes.off")
    write_off(holed, *punch_holes(points, faces, 2))
    t = topology(read_off(holed)[1])
    check(t["genus"] == 2 and t["boundaries"] == 2, "the punched surface: %s" % t)
    os.makedirs(os.path.join(work, "g2"), exist_ok=True)
    run_and_check(sma, holed, os.path.join(work, "g2"))
    pants = os.path.join(work, "pants.off")
    subprocess.run([sma, "generate", "pants", "--out", pants], check=True, capture_output=True)
    os.makedirs(os.path.join(work, "pants"), exist_ok=True)
    run_and_check(sma, pants, os.path.join(work, "pants"), expect_patch=True)


def limit_file_size():
    """In the child: writes beyond 512 bytes fail with EFBIG (SIGXFSZ ignored)."""
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (512, 512))


def expect_refusal(command, what, out=None, preexec=None):
    result = subprocess.run(command, capture_output=True, text=True, preexec_fn=preexec)
    check(result.returncode == 2, "%s: exit status %d, expected 2" % (what, result.returncode))
    lines = result.stderr.splitlines()
    check(len(lines) == 1 and lines[0].startswith("sma analyze: "), "%s: stderr %r" % (what, result.stderr))
    check(result.stdout == "", "%s: stdout %r" % (what, result.stdout))
    if out is not None:
        parent = os.path.dirname(out)
        check(not os.path.exists(out) and not [n for n in os.listdir(parent) if ".tmp-" in n],
              "%s: something was written: %s" % (what, os.listdir(parent)))
    return lines[0] if lines else ""


def failed_stage(sma, work):
    """Two spheres: the harmonic field needs one component, so the Reeb stage fails; the report
    is still written, with the reason on the page, the other stages run, and the exit status is 3."""
    sphere = os.path.join(work, "sphere.off")
    subprocess.run([sma, "generate", "sphere", "--out", sphere], check=True, capture_output=True)
    points, faces = read_off(sphere)
    shifted = [(x + 3, y, z) for x, y, z in points]
    two = os.path.join(work, "two_spheres.off")
    write_off(two, points + shifted, faces + [tuple(v + len(points) for v in t) for t in faces])
    out = os.path.join(work, "two")
    result = subprocess.run([sma, "analyze", two, "--out", out], capture_output=True, text=True)
    check(result.returncode == 3, "two spheres: exit status %d, expected 3" % result.returncode)
    report = json.load(open(os.path.join(out, "report.json")))
    stages = {s["id"]: s for s in report["stages"]}
    check(report["failed_stages"] == ["reeb"] and report["all_succeeded"] is False,
          "two spheres: failed stages %s" % report["failed_stages"])
    check("2 connected components" in stages["reeb"]["reason"], "reason %r" % stages["reeb"]["reason"])
    check(stages["reeb"]["images"] == [] and stages["reeb"]["files"] == [], "a failed stage left files")
    check(not os.path.exists(os.path.join(out, "reeb.png")), "reeb.png of a failed stage")
    for sid in ("checks", "bubbles", "cut", "global"):
        check(stages[sid]["status"] == "ok", "two spheres: stage %s %s" % (sid, stages[sid]["status"]))
    check(check_uv_obj(os.path.join(out, "surface.obj"), 2, 2 * len(faces)) is not None, "two charts")
    page = open(os.path.join(out, "index.html"), encoding="utf-8").read()
    section = page[page.find('<section id="stage-reeb">'):]
    section = section[:section.find("</section>")]
    check(stages["reeb"]["reason"] in section and "failed" in section, "the page does not give the reason")


def bad_input(sma, work):
    out = os.path.join(work, "never")
    expect_refusal([sma, "analyze", os.path.join(work, "missing.off"), "--out", out], "missing file", out)
    garbage = os.path.join(work, "garbage.off")
    open(garbage, "w").write("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    expect_refusal([sma, "analyze", garbage, "--out", out], "truncated file", out)
    # two faces sharing an edge with the same orientation: not orientable as given
    bent = os.path.join(work, "non_manifold.off")
    open(bent, "w").write("OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 1 4\n")
    expect_refusal([sma, "analyze", bent, "--out", out], "non-manifold edge", out)
    good = os.path.join(work, "pants.off")
    subprocess.run([sma, "generate", "pants", "--out", good], check=True, capture_output=True)
    locked = os.path.join(work, "locked")
    os.makedirs(locked, exist_ok=True)
    os.chmod(locked, stat.S_IRUSR | stat.S_IXUSR)
    if os.access(locked, os.W_OK):  # root writes anyway: make the parent a file instead
        os.chmod(locked, 0o755)
        expect_refusal([sma, "analyze", good, "--out", os.path.join(good, "report")], "DIR under a file")
    else:
        expect_refusal([sma, "analyze", good, "--out", os.path.join(locked, "report")], "DIR not writable",
                       os.path.join(locked, "report"))
        os.chmod(locked, 0o755)
    other = os.path.join(work, "other")
    os.makedirs(other, exist_ok=True)
    open(os.path.join(other, "keep.txt"), "w").write("not a report\n")
    expect_refusal([sma, "analyze", good, "--out", other], "DIR holding other files")
    check(os.listdir(other) == ["keep.txt"], "the other directory was changed")
    expect_refusal([sma, "analyze", good, "--out", work], "DIR holding the input")
    # a write failing midway (file size limit of 512 bytes): exit 2, DIR named, nothing left;
    # over an earlier report, that report is left whole
    limited = os.path.join(work, "limited")
    os.makedirs(limited)
    line = expect_refusal([sma, "analyze", good, "--out", os.path.join(limited, "report")], "a write failing",
                          os.path.join(limited, "report"), limit_file_size)
    check("cannot write '%s/" % os.path.join(limited, "report") in line and "File too large" in line,
          "a write failing: %r" % line)
    earlier = os.path.join(limited, "earlier")
    subprocess.run([sma, "analyze", good, "--out", earlier], check=True, capture_output=True)
    page = open(os.path.join(earlier, "index.html")).read()
    expect_refusal([sma, "analyze", good, "--out", earlier], "a write failing over a report", None, limit_file_size)
    check(open(os.path.join(earlier, "index.html")).read() == page and
          sorted(os.listdir(limited)) == ["earlier"], "the earlier report was changed: %s" % os.listdir(limited))
    failed_stage(sma, work)
    help_text = subprocess.run([sma, "analyze", "--help"], capture_output=True, text=True)
    check(help_text.returncode == 0 and "--out" in help_text.stdout and "--fast" in help_text.stdout, "--help")


def main(argv):
    if len(argv) >= 2 and argv[1] == "punch-holes" and len(argv) == 5:
        write_off(argv[3], *punch_holes(*read_off(argv[2]), int(argv[4])))
        return 0
    if len(argv) < 3 or (argv[1] == "run" and len(argv) < 4):
        print(__doc__)
        return 2
    mode, sma, rest = argv[1], os.path.abspath(argv[2]), argv[3:]
    with tempfile.TemporaryDirectory(prefix="sma-analyze-") as work:
        if mode == "run":
            fast = "--fast" in rest
            mesh = os.path.abspath(rest[0])
            run_and_check(sma, mesh, work, fast=fast, expect_patch="--patch" in rest)
        elif mode == "generated":
            generated(sma, work)
        elif mode == "bad-input":
            bad_input(sma, work)
        else:
            print(__doc__)
            return 2
    print("%d failures" % len(FAILURES))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
