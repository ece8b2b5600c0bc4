"""Runs `sma domain-field` and checks its report: python3 check_domain_field_cli.py SMA MESH FIELD
GENUS [expect-refusal] -- with expect-refusal, the command must exit 2, name the problem on stderr
and write nothing."""
import json
import os
import subprocess
import sys

sma, mesh, field, genus = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
refusal = len(sys.argv) > 5
base = "domain_field_" + os.path.splitext(os.path.basename(mesh))[0] + "_" + field.replace(",", "_")
svg, report = base + ".svg", base + ".json"
for path in (svg, report):
    if os.path.exists(path):
        os.remove(path)
extra = ["--direction", "0,0,1"] if field == "height" else []
run = subprocess.run([sma, "domain-field", mesh, "--field", field, *extra, "--levels", "10",
                      "--svg", svg, "--json", report], capture_output=True, text=True)
if refusal:
    assert run.returncode == 2, run.returncode
    assert "constant" in run.stderr and "analyze_field_on_domain" not in run.stderr, run.stderr
    assert not os.path.exists(svg) and not os.path.exists(report), "a refused run wrote a file"
    print("refused:", run.stderr.strip())
    sys.exit(0)
assert run.returncode == 0, run.stderr
data = json.load(open(report))
assert data == json.loads(run.stdout), "the printed report differs from the file"
assert data["genus"] == genus, data["genus"]
domain, surface = data["counts"]["domain"], data["counts"]["surface"]
for key in ("minima", "maxima", "saddles", "saddle_multiplicity"):
    assert domain[key] == surface[key], (key, domain, surface)
assert data["same_counts"] and data["morse_relation"] and data["unglued_morse_relation"]
chi = data["euler_characteristic"]
assert domain["doubled_index_sum"] == 2 * chi, (domain, chi)
points = data["critical_points"]
assert len(points) == domain["minima"] + domain["maxima"] + domain["saddles"]
assert all(len(p["uv"]) >= 1 for p in points)
assert sum(p["location"] == "seam" for p in points) == sum(data["counts"]["seams"][k] for k in ("minima", "maxima", "saddles"))
assert len(data["levels"]) == 10
svg_text = open(svg).read()
assert svg_text.count("<polyline") + svg_text.count("stroke=\"#") > 10 and "saddle" in svg_text
print("genus", genus, "domain", domain, "seam points", sum(p["location"] == "seam" for p in points))
