#!/usr/bin/env python3
"""Checks the legends and colour scales of the pictures `sma` writes.

- `sma param --svg` (faces coloured by L2 stretch): well-formed XML with a colour-scale group
  holding the min / mid / max labels (numbers, min < max) and the quantity's name, below the
  layout (the picture is taller than wide);
- `sma segment --png`: the legend's first swatch has the colour of patch 0;
- `sma plumber --png` on a sphere (one body): the legend's swatch has the colour of bodies.
The PNG pixels are read with Python's zlib, independently of the package's encoder.
usage: check_cli_annotations.py SMA MESH_DIR WORK_DIR
"""
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
from browser_check import png_pixels  # noqa: E402  (one PNG decoder for the Python checks)

SVG = "{http://www.w3.org/2000/svg}"


def run(*args):
    subprocess.run([str(a) for a in args], check=True, stdout=subprocess.DEVNULL)


def check_svg_scale(path, problems):
    root = ET.parse(path).getroot()  # raises on malformed XML
    width, height = float(root.get("width")), float(root.get("height"))
    if not height > width:
        problems.append(f"{path}: {width} x {height}, no band for the colour scale")
    groups = [g for g in root.iter(SVG + "g") if g.get("class") == "color-scale"]
    if len(groups) != 1:
        problems.append(f"{path}: {len(groups)} colour-scale groups")
        return
    labels = {t.get("class"): t.text for t in groups[0].iter(SVG + "text") if t.get("class")}
    number = lambda s: float(re.sub(r"^[\u2264\u2265] ", "", s))
    try:
        low, high = number(labels["color-scale-min"]), number(labels["color-scale-max"])
        if not low < high:
            problems.append(f"{path}: scale from {low} to {high}")
    except (KeyError, ValueError) as e:
        problems.append(f"{path}: bad labels {labels} ({e})")
    names = [t.text for t in groups[0].iter(SVG + "text") if not t.get("class")]
    if not any("L2 stretch" in (n or "") for n in names):
        problems.append(f"{path}: no quantity name in {names}")
    print(f"check_cli_annotations: {path}: scale {labels}")


def check_swatch(path, x, y, expected, problems):
    _, _, rows = png_pixels(path)
    if rows[y][x] != expected:
        problems.append(f"{path}: pixel ({x}, {y}) is {rows[y][x]}, the legend's swatch should be {expected}")


def main(sma, mesh_dir, work):
    os.makedirs(work, exist_ok=True)
    out = lambda name: os.path.join(work, name)
    problems = []
    run(sma, "param", os.path.join(mesh_dir, "mushroom.off"), out("ann_param.obj"), "--svg", out("ann_param.svg"))
    check_svg_scale(out("ann_param.svg"), problems)
    # Legends of 640 x 480 and 800 x 600 pictures: text scale 2, the box 8 pixels from the top-left
    # corner, a padding of 6; the first entry below a title line (22 pixels) or at the top.
    run(sma, "segment", os.path.join(mesh_dir, "eight.off"), "--field", "height", "--direction", "1,0.2,0.1",
        "--png", out("ann_segment.png"), "--json", out("ann_segment.json"))
    check_swatch(out("ann_segment.png"), 20, 14 + 22 + 6, (78, 121, 167), problems)
    run(sma, "generate", "sphere", "-n", "6", "--out", out("ann_sphere.off"))
    run(sma, "plumber", out("ann_sphere.off"), "--auto", "3", "--png", out("ann_plumber.png"))
    check_swatch(out("ann_plumber.png"), 20, 14 + 6, (205, 200, 190), problems)
    for p in problems:
        print("check_cli_annotations:", p)
    if not problems:
        print("check_cli_annotations: ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
