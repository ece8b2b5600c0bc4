#!/usr/bin/env python3
"""Opens the page of `sma analyze` in a real headless browser (Chromium).

  browser_check.py SMA MESH [CHROMIUM]

Runs `sma analyze MESH --fast` into a temporary directory, then with Chromium:
  - takes a screenshot of index.html and checks it is not blank (decoded here with zlib: many
    distinct colours, a good share of non-white pixels);
  - dumps the DOM of a wrapper page that loads index.html in an iframe and records, in its own
    DOM, every section id and every <img> with its natural size: each stage of report.json must
    have its section, and no image may be broken (natural width 0 or failed to load).
Exit status 0 passed, 1 failed, 77 when Chromium is not installed (CTest SKIP_RETURN_CODE).
"""

import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77


def chromium_command(chromium, *args):
    # --no-sandbox: the sandbox needs user namespaces, which containers and root often lack
    return [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--allow-file-access-from-files", "--virtual-time-budget=10000"] + list(args)


def png_pixels(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG, unfiltered here."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    at, idat, header = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and colour in (2, 6) and interlace == 0, "unexpected PNG format %s" % (header,)
    n = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * n
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - n] if i >= n else 0
            up = previous[i]
            up_left = previous[i - n] if i >= n else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else up_left)) & 255
        rows.append([tuple(line[x * n:x * n + 3]) for x in range(width)])
        previous = line
    return width, height, rows


WRAPPER = """<!DOCTYPE html><html><body>
<iframe id="page" src="%s" width="1200" height="800"></iframe>
<pre id="result">pending</pre>
<script>
document.getElementById('page').addEventListener('load', function () {
  var d = this.contentDocument, out = {sections: [], images: []};
  d.querySelectorAll('section').forEach(function (s) { out.sections.push(s.id); });
  d.querySelectorAll('img').forEach(function (i) {
    out.images.push({src: i.getAttribute('src'), complete: i.complete, width: i.naturalWidth, height: i.naturalHeight});
  });
  document.getElementById('result').textContent = 'RESULT' + JSON.stringify(out) + 'END';
});
</script></body></html>
"""


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    sma, mesh = os.path.abspath(argv[1]), os.path.abspath(argv[2])
    chromium = argv[3] if len(argv) > 3 else (shutil.which("chromium") or shutil.which("chromium-browser"))
    if not chromium or not os.path.exists(chromium):
        print("Chromium is not installed (apt-get install chromium): skipped")
        return SKIP
    failures = []

    def check(condition, message):
        if not condition:
            failures.append(message)
            print("FAIL: " + message)

    with tempfile.TemporaryDirectory(prefix="sma-browser-") as work:
        out = os.path.join(work, "report")
        subprocess.run([sma, "analyze", mesh, "--out", out, "--fast"], check=True, capture_output=True)
        report = json.load(open(os.path.join(out, "report.json")))
        page = "file://" + os.path.join(out, "index.html")
        env = dict(os.environ, HOME=work)  # Chromium writes its profile under HOME

        shot = os.path.join(work, "shot.png")
        subprocess.run(chromium_command(chromium, "--screenshot=" + shot, "--window-size=1200,1600", page),
                       capture_output=True, timeout=120, env=env)
        check(os.path.isfile(shot), "no screenshot was written")
        if os.path.isfile(shot):
            width, height, rows = png_pixels(shot)
            check((width, height) == (1200, 1600), "screenshot size %dx%d" % (width, height))
            sample = [rows[y][x] for y in range(0, height, 4) for x in range(0, width, 4)]
            colours = len(set(sample))
            not_white = sum(1 for p in sample if min(p) < 235) / len(sample)
            print("screenshot: %d distinct colours, %.1f%% of pixels not white" % (colours, 100 * not_white))
            check(colours > 200, "the screenshot looks blank: %d colours" % colours)
            check(not_white > 0.05, "the screenshot is almost all white: %.3f" % not_white)

        wrapper = os.path.join(out, "browser_wrapper.html")
        open(wrapper, "w").write(WRAPPER % "index.html")
        dom = subprocess.run(chromium_command(chromium, "--dump-dom", "file://" + wrapper),
                             capture_output=True, text=True, timeout=120, env=env).stdout
        start, end = dom.find("RESULT"), dom.find("END", dom.find("RESULT"))
        check(start >= 0 and end > start, "the page did not load in the browser: %r" % dom[:300])
        if start >= 0 and end > start:
            seen = json.loads(dom[start + len("RESULT"):end].replace("&quot;", '"').replace("&amp;", "&"))
            expected = ["summary"] + ["stage-" + s["id"] for s in report["stages"]]
            check(seen["sections"] == expected, "sections %s, expected %s" % (seen["sections"], expected))
            listed = sorted(i["file"] for s in report["stages"] for i in s["images"])
            check(sorted(i["src"] for i in seen["images"]) == listed, "images on the page differ from report.json")
            broken = [i["src"] for i in seen["images"] if not i["complete"] or i["width"] == 0 or i["height"] == 0]
            check(not broken, "broken images: %s" % broken)
            print("DOM: %d sections, %d images, %d broken" % (len(seen["sections"]), len(seen["images"]), len(broken)))
    print("%d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
