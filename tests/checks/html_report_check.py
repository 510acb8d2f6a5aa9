#!/usr/bin/python3
"""Checks `ocmb report` as a reader's browser sees it: the page is one
self-contained file (no script, nothing fetched: no src/href attribute, no
url() or @import outside the page), every inline SVG parses; headless Chromium
(Debian `chromium`) renders it to a screenshot that is not blank, and its DOM
holds the verdict. A general chain's page says why it has no map; the mirror
platform's (force and velocity limits, failure rates) shows the capacity
picture and the reliability.
Usage: html_report_check.py OCMB SOURCE_DIR SCRATCH_DIR"""
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

from PIL import Image


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def report(ocmb, source, out, *args):
    result = subprocess.run([ocmb, "report", *args, "-o", out], cwd=source, capture_output=True, text=True)
    if result.returncode != 0:
        fail("ocmb report %s exited %d: %s" % (" ".join(args), result.returncode, result.stderr))
    with open(out, encoding="utf-8") as f:
        return f.read()


def self_contained(page, name):
    for pattern, what in [(r"<script", "a script"), (r"\s(src|href)\s*=", "a src or href attribute"),
                          (r"@import", "an @import"), (r"url\(\s*['\"]?(?!#)", "a url() that is not a fragment"),
                          (r"<link", "a <link>")]:
        if re.search(pattern, page, re.IGNORECASE):
            fail("%s holds %s: the page must fetch nothing" % (name, what))
    svgs = re.findall(r"<svg\b.*?</svg>", page, re.DOTALL)
    for svg in svgs:
        try:
            ET.fromstring(svg)
        except ET.ParseError as e:
            fail("%s: an inline SVG does not parse: %s" % (name, e))
    ids = re.findall(r'\bid="([^"]+)"', page)
    if len(ids) != len(set(ids)):
        fail("%s: an id is used twice: %s" % (name, sorted(i for i in set(ids) if ids.count(i) > 1)))
    return len(svgs)


def chromium(args, scratch):
    command = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
               "--user-data-dir=" + os.path.join(scratch, "profile")] + args
    result = subprocess.run(command, capture_output=True, text=True, timeout=120)
    if result.returncode != 0:
        fail("chromium %s exited %d: %s" % (args, result.returncode, result.stderr[-2000:]))
    return result.stdout


def main(ocmb, source, scratch):
    if shutil.which("chromium") is None:
        fail("chromium not found; scripts/setup --tests installs it")
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    page_path = os.path.join(scratch, "uw.html")
    page = report(ocmb, source, page_path, "mechanisms/uw_hexapod.yaml", "--fail", "strut4-top", "--kinds", "stuck",
                  "--only", "*-actuator", "--max-faults", "2", "--map-grid", "9")
    if self_contained(page, "uw.html") != 4:
        fail("uw.html: expected 4 pictures (drawing, ellipses, scan, map)")
    png = os.path.join(scratch, "uw.png")
    # One browser run: the screenshot, and the DOM after rendering on standard output.
    dom = chromium(["--screenshot=" + png, "--dump-dom", "--window-size=1200,3000", "file://" + page_path], scratch)
    image = Image.open(png).convert("L")
    width, height = image.size
    histogram = image.histogram()
    ink = sum(histogram[:200]) / float(width * height)   # clearly darker than the page
    if ink < 0.02:
        fail("the screenshot is blank: only %.4f of its pixels are dark" % ink)
    top = image.crop((0, 0, width, 260)).histogram()
    if sum(top[:200]) == 0:
        fail("nothing drawn at the top of the page, where the verdict is")
    if "Verdict: TOLERATED" not in dom or 'class="verdict tolerated"' not in dom:
        fail("the rendered page does not hold the verdict 'Verdict: TOLERATED'")
    if dom.count("<svg") != 4:
        fail("the rendered page holds %d SVG pictures, not 4" % dom.count("<svg"))
    print("ok uw.html: %dx%d screenshot, %.3f of it dark; the DOM holds the verdict" % (width, height, ink))

    five = report(ocmb, source, os.path.join(scratch, "five_bar.html"), "mechanisms/planar_five_bar.yaml",
                  "--scenario", "elbow-stuck", "--max-faults", "1")
    if self_contained(five, "five_bar.html") != 3:
        fail("five_bar.html: expected 3 pictures (no map for a general chain)")
    for words in ["No map: the platform is rebuilt at each pose", "class=\"verdict ", "right-d"]:
        if words not in five:
            fail("five_bar.html lacks %r" % words)
    print("ok five_bar.html")

    # Limits in the file: the capacity picture too, both sets (rx, ry are its task rows).
    mirror = report(ocmb, source, os.path.join(scratch, "mirror.html"), "mechanisms/mirror_octopod.yaml",
                    "--scenario", "strut3-lost", "--kinds", "lost", "--max-faults", "1", "--map-grid", "5")
    if self_contained(mirror, "mirror.html") != 6:
        fail("mirror.html: expected 6 pictures (drawing, ellipses, capacity, scan, reliability, map)")
    for words in ["<h2>Capacity after faults</h2>", "Available wrench set", "Reachable task rates",
                  'clip-path="url(#capacity-clip3)"', "<h2>Reliability</h2>", "<th>minimal failing set</th>",
                  "strut3:lost"]:
        if words not in mirror:
            fail("mirror.html lacks %r" % words)
    if "<h2>Reliability</h2>" in page:
        fail("uw.html shows reliability, but its file gives no failure rates")
    if "Capacity after faults</h2>" in page:
        fail("uw.html shows capacity, but its file gives no limits")
    print("ok mirror.html")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
