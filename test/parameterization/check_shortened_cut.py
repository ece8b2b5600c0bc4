#!/usr/bin/env python3
"""Checks `sma cut --shorten --json` against the run without --shorten: the same components and
genera, a total length no longer, and each component's length no longer."""

import json
import sys


def main(plain_path, shortened_path):
    with open(plain_path) as f:
        plain = json.load(f)
    with open(shortened_path) as f:
        shortened = json.load(f)
    failures = []
    if len(plain["components"]) != len(shortened["components"]):
        failures.append("component counts differ")
    for k, (p, s) in enumerate(zip(plain["components"], shortened["components"])):
        if p["genus"] != s["genus"]:
            failures.append(f"component {k}: genus {s['genus']} instead of {p['genus']}")
        if s["length"] > p["length"]:
            failures.append(f"component {k}: shortened length {s['length']} > {p['length']}")
        if "shortened_branches" not in s or p["shortened_branches"] != 0:
            failures.append(f"component {k}: shortened_branches missing or not 0 without --shorten")
    if shortened["length"] > plain["length"]:
        failures.append(f"shortened length {shortened['length']} > {plain['length']}")
    for message in failures:
        print(message)
    if failures:
        return 1
    replaced = sum(c["shortened_branches"] for c in shortened["components"])
    print(f"length {plain['length']:.6g} -> {shortened['length']:.6g}, {replaced} branches replaced: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
