#!/usr/bin/env python3
"""Checks the HTML documentation built by the `doc` target.

  check_doc_html.py HTML_DIR [CHROMIUM]

Static checks of every HTML file: each <img> file exists, each local link names an existing
file and, with a #fragment, an id or anchor name in it; no literal markup in titles (&lt;tt&gt;),
no reference to files that are not in the repository (DESIGN.md) or to developers' build folders,
no tracker numbers ("issue 16") on the user pages. Then headless Chromium opens every page
(index.html and the *_page.html) and every image of each must load with a non-zero size.
Exit status 0 passed, 1 failed; the browser part is skipped (with a message) when Chromium is
not installed, the static part always runs.
"""

import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cli"))
from browser_check import chromium_command  # noqa: E402  (the flags our Chromium runs need)


class Page(html.parser.HTMLParser):
    """The images, links and anchors of one HTML file."""

    def __init__(self):
        super().__init__()
        self.images, self.links, self.anchors = [], [], set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key):
                self.anchors.add(a[key])
        if tag == "img" and a.get("src"):
            self.images.append(a["src"])
        if tag == "a" and a.get("href"):
            self.links.append(a["href"])


def is_local(url):
    return not re.match(r"^[a-z]+:", url)


def user_page(name):
    return name == "index.html" or name.endswith("_page.html")


def static_failures(root):
    parsed = {}
    for name in sorted(os.listdir(root)):
        if name.endswith(".html"):
            page = Page()
            text = open(os.path.join(root, name), encoding="utf-8", errors="replace").read()
            page.feed(text)
            parsed[name] = (page, text)
    failures = []
    for name, (page, text) in parsed.items():
        for src in page.images:
            if is_local(src) and not os.path.isfile(os.path.join(root, src)):
                failures.append("%s: image %s does not exist" % (name, src))
        for href in page.links:
            if not is_local(href):
                continue
            target, _, fragment = href.partition("#")
            target = target or name
            if target not in parsed:
                if not os.path.exists(os.path.join(root, target)):
                    failures.append("%s: link %s names no file" % (name, href))
            elif fragment and fragment not in parsed[target][0].anchors:
                failures.append("%s: link %s names no anchor of %s" % (name, href, target))
        for pattern, what in ((r"&lt;/?tt&gt;", "literal <tt> markup"), (r"DESIGN\.md", "a reference to DESIGN.md"),
                              (r"\bbuild-[a-z0-9-]+/", "a developer's build folder")):
            found = re.search(pattern, text)
            # the developer page documents the scripts' own build folders
            applies = what == "literal <tt> markup" or (user_page(name) and not (
                name == "developer_page.html" and what.endswith("build folder")))
            if found and applies:
                failures.append("%s: %s (%r)" % (name, what, found.group(0)))
        if user_page(name) and name != "developer_page.html":
            found = re.search(r"\b[Ii]ssues? \d+", re.sub(r"<[^>]+>", "", text))
            if found:
                failures.append("%s: a tracker number (%r)" % (name, found.group(0)))
    pages = [n for n in parsed if user_page(n)]
    return failures, pages


WRAPPER = """<!DOCTYPE html><html><body>
<iframe id="page" width="1200" height="800"></iframe>
<pre id="result">pending</pre>
<script>
var pages = %s, at = 0, out = [];
var frame = document.getElementById('page');
frame.addEventListener('load', function () {
  var images = [];
  frame.contentDocument.querySelectorAll('img').forEach(function (i) {
    images.push({src: i.getAttribute('src'), complete: i.complete, width: i.naturalWidth});
  });
  out.push({page: pages[at], images: images});
  if (++at < pages.length) frame.src = pages[at];
  else document.getElementById('result').textContent = 'RESULT' + JSON.stringify(out) + 'END';
});
frame.src = pages[0];
</script></body></html>
"""


def browser_failures(root, pages, chromium):
    with tempfile.TemporaryDirectory(prefix="sma-doc-") as work:
        wrapper = os.path.join(root, "doc_check_wrapper.html")
        open(wrapper, "w").write(WRAPPER % json.dumps(pages))
        try:
            dom = subprocess.run(chromium_command(chromium, "--dump-dom", "file://" + wrapper),
                                 capture_output=True, text=True, timeout=300,
                                 env=dict(os.environ, HOME=work)).stdout
        finally:
            os.remove(wrapper)
    start, end = dom.find("RESULT"), dom.find("END", dom.find("RESULT"))
    if start < 0 or end < 0:
        return ["the pages did not all load in the browser: %r" % dom[:300]], 0
    seen = json.loads(dom[start + len("RESULT"):end].replace("&quot;", '"').replace("&amp;", "&"))
    failures = []
    images = 0
    for entry in seen:
        for image in entry["images"]:
            images += 1
            if not image["complete"] or image["width"] == 0:
                failures.append("%s: image %s did not load in the browser" % (entry["page"], image["src"]))
    if len(seen) != len(pages):
        failures.append("the browser opened %d of %d pages" % (len(seen), len(pages)))
    return failures, images


def main(argv):
    if len(argv) < 2 or not os.path.isdir(argv[1]):
        print(__doc__)
        return 2
    root = os.path.abspath(argv[1])
    failures, pages = static_failures(root)
    print("static: %d HTML files, %d pages, %d failures" % (len(os.listdir(root)), len(pages), len(failures)))
    chromium = argv[2] if len(argv) > 2 else (shutil.which("chromium") or shutil.which("chromium-browser"))
    if chromium and os.path.exists(chromium):
        more, images = browser_failures(root, sorted(pages), chromium)
        print("browser: %d pages, %d images, %d failures" % (len(pages), images, len(more)))
        failures += more
    else:
        print("Chromium is not installed (apt-get install chromium): browser part skipped")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
