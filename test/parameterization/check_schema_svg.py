#!/usr/bin/env python3
"""Checks the colours of the cut in an `sma param --svg` layout against the schema of `--json`.

Each glued side of the polygonal schema has its own colour and both copies of a side have the
same number of edges, so: one colour per label of the schema words of the charts, and an even
number of cut segments of each colour.
usage: check_schema_svg.py LAYOUT.svg REPORT.json
"""
import collections
import json
import re
import sys


def main(svg_path, json_path):
    svg = open(svg_path, encoding="utf-8").read()
    colours = collections.Counter(re.findall(r'<line [^>]*stroke="(#[0-9a-f]{6})"', svg))
    report = json.load(open(json_path, encoding="utf-8"))
    labels = 0
    for chart in report["charts"]:
        sides = chart["schema"].split()
        glued = {s.replace("^-1", "") for s in sides if not re.fullmatch(r"B\d+", s)}
        labels += len(glued)
    problems = []
    if labels == 0:
        problems.append("the schema has no glued side")
    if len(colours) != labels:
        problems.append(f"{len(colours)} colours in the layout, {labels} glued labels in the schema")
    odd = {c: n for c, n in colours.items() if n % 2}
    if odd:
        problems.append(f"colours with an odd number of cut edges: {odd}")
    for p in problems:
        print("check_schema_svg:", p)
    print(f"check_schema_svg: {len(colours)} colours, {sum(colours.values())} cut edges, {labels} labels")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
