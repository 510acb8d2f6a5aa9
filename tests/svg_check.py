#!/usr/bin/python3
"""Checks SVG pictures written by ocmb: each file must parse as XML with an <svg>
root, carry no NaN or infinite number, and render to PNG with rsvg-convert
(Debian package librsvg2-bin). Usage: svg_check.py FILE.svg... [--png-dir DIR]
Exit 0 when every file passes, 1 otherwise (each failure is printed)."""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

SVG_NS = "{http://www.w3.org/2000/svg}"
BAD_NUMBER = re.compile(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", re.IGNORECASE)


def check(path, png_dir):
    root = ET.parse(path).getroot()
    if root.tag != SVG_NS + "svg":
        return "root element is %s, not svg" % root.tag
    for element in root.iter():
        for key, value in element.attrib.items():
            if BAD_NUMBER.search(value):
                return "attribute %s=%r of <%s> is not a finite number" % (key, value, element.tag)
    if not any(e.tag == SVG_NS + "text" for e in root.iter()):
        return "no <text>: a picture needs labels"
    png = os.path.join(png_dir, os.path.splitext(os.path.basename(path))[0] + ".png")
    result = subprocess.run(["rsvg-convert", "-o", png, path], capture_output=True, text=True)
    if result.returncode != 0:
        return "rsvg-convert failed (%d): %s" % (result.returncode, result.stderr.strip())
    with open(png, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        return "rsvg-convert wrote no PNG"
    width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    if width < 100 or height < 100:
        return "PNG is only %dx%d" % (width, height)
    return None


def main(argv):
    files, png_dir = [], None
    i = 0
    while i < len(argv):
        if argv[i] == "--png-dir":
            png_dir = argv[i + 1]
            i += 2
        else:
            files.append(argv[i])
            i += 1
    if not files:
        print("svg_check.py: no SVG files given", file=sys.stderr)
        return 1
    if shutil.which("rsvg-convert") is None:
        print("svg_check.py: rsvg-convert not found; install librsvg2-bin (scripts/setup does)", file=sys.stderr)
        return 1
    own_dir = png_dir is None
    png_dir = png_dir or tempfile.mkdtemp(prefix="ocmb_svg_")
    failures = 0
    for path in files:
        try:
            problem = check(path, png_dir)
        except (ET.ParseError, OSError) as e:
            problem = str(e)
        if problem:
            failures += 1
            print("FAIL %s: %s" % (path, problem))
        else:
            print("ok %s" % path)
    if own_dir:
        shutil.rmtree(png_dir, ignore_errors=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
