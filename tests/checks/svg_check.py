#!/usr/bin/python3
"""Checks SVG pictures written by ocmb: each file must parse as XML with an <svg>
root, carry no NaN or infinite number, keep every <text> inside its viewBox
and apart from every other <text> (advance widths of DejaVu Sans, the font the pictures ask for first and the one
rsvg-convert uses here), and render to PNG with rsvg-convert (Debian package
librsvg2-bin). Usage: svg_check.py FILE.svg... [--png-dir DIR]
Exit 0 when every file passes, 1 otherwise (each failure is printed)."""
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

SVG_NS = "{http://www.w3.org/2000/svg}"
BAD_NUMBER = re.compile(r"(?<![A-Za-z])(nan|inf|infinity)(?![A-Za-z])", re.IGNORECASE)
FONT_DIR = "/usr/share/fonts/truetype/dejavu"
ROTATE = re.compile(r"rotate\(\s*(-?[\d.]+)[ ,]+(-?[\d.]+)[ ,]+(-?[\d.]+)\s*\)")
ASCENT, DESCENT = 0.76, 0.24  # DejaVu Sans, in em
SLACK = 0.5                   # px: rounding of the writers' coordinates


class Font:
    """Advance widths of a TrueType font (tables head, hhea, hmtx, cmap format 4), in em."""

    def __init__(self, path):
        with open(path, "rb") as f:
            data = f.read()
        tables = {}
        for i in range(struct.unpack(">H", data[4:6])[0]):
            tag, _, offset, _ = struct.unpack(">4sIII", data[12 + 16 * i:28 + 16 * i])
            tables[tag.decode("latin-1")] = offset
        self.units = struct.unpack(">H", data[tables["head"] + 18:tables["head"] + 20])[0]
        metrics = struct.unpack(">H", data[tables["hhea"] + 34:tables["hhea"] + 36])[0]
        hmtx = tables["hmtx"]
        self.advance = [struct.unpack(">H", data[hmtx + 4 * i:hmtx + 4 * i + 2])[0] for i in range(metrics)]
        self.glyph = self._cmap(data, tables["cmap"])

    @staticmethod
    def _cmap(data, cmap):
        glyph = {}
        for i in range(struct.unpack(">H", data[cmap + 2:cmap + 4])[0]):
            platform, encoding, offset = struct.unpack(">HHI", data[cmap + 4 + 8 * i:cmap + 12 + 8 * i])
            sub = cmap + offset
            if (platform, encoding) != (3, 1) or struct.unpack(">H", data[sub:sub + 2])[0] != 4:
                continue
            segments = struct.unpack(">H", data[sub + 6:sub + 8])[0] // 2
            ends = struct.unpack(">%dH" % segments, data[sub + 14:sub + 14 + 2 * segments])
            base = sub + 16 + 2 * segments
            starts = struct.unpack(">%dH" % segments, data[base:base + 2 * segments])
            deltas = struct.unpack(">%dh" % segments, data[base + 2 * segments:base + 4 * segments])
            range_at = base + 4 * segments
            ranges = struct.unpack(">%dH" % segments, data[range_at:range_at + 2 * segments])
            for s in range(segments):
                for code in range(starts[s], ends[s] + 1):
                    if code == 0xFFFF:
                        continue
                    if ranges[s] == 0:
                        g = (code + deltas[s]) & 0xFFFF
                    else:
                        at = range_at + 2 * s + ranges[s] + 2 * (code - starts[s])
                        g = struct.unpack(">H", data[at:at + 2])[0]
                        g = (g + deltas[s]) & 0xFFFF if g else 0
                    glyph[code] = g
            return glyph
        return glyph

    def width(self, text):
        total = 0
        for ch in text:
            g = self.glyph.get(ord(ch), 0)
            total += self.advance[min(g, len(self.advance) - 1)]
        return total / self.units


def load_fonts():
    try:
        return {"normal": Font(os.path.join(FONT_DIR, "DejaVuSans.ttf")),
                "bold": Font(os.path.join(FONT_DIR, "DejaVuSans-Bold.ttf"))}
    except OSError:
        return None


FONTS = load_fonts()


def text_boxes(root):
    """Each <text>'s content and box (left, right, top, bottom), or an error string."""
    boxes = []
    for t in root.iter(SVG_NS + "text"):
        content = "".join(t.itertext())
        size = float(t.get("font-size", "16"))
        font = FONTS["bold" if t.get("font-weight") == "bold" else "normal"]
        width = font.width(content) * size
        x, y = float(t.get("x", "0")), float(t.get("y", "0"))
        anchor = t.get("text-anchor", "start")
        start = x - {"start": 0, "middle": width / 2, "end": width}.get(anchor, 0)
        left, right, top, bottom = start, start + width, y - ASCENT * size, y + DESCENT * size
        turn = ROTATE.search(t.get("transform", ""))
        if turn:
            if abs(float(turn.group(1)) + 90) > 1e-9:
                return "text %r: only rotate(-90 x y) is checked, not %s" % (content, turn.group(0))
            cx, cy = float(turn.group(2)), float(turn.group(3))
            # (px, py) → (cx + (py − cy), cy − (px − cx)) turns the box a quarter anticlockwise.
            left, right, top, bottom = cx + (top - cy), cx + (bottom - cy), cy - (right - cx), cy - (left - cx)
        if content.strip():
            boxes.append((content, left, right, top, bottom))
    return boxes


def text_outside(root, boxes):
    """The first <text> whose box runs outside the viewBox, described, or None."""
    box = [float(v) for v in root.get("viewBox", "0 0 0 0").replace(",", " ").split()]
    if len(box) != 4 or box[2] <= 0:
        return None
    x_min, y_min, x_max, y_max = box[0], box[1], box[0] + box[2], box[1] + box[3]
    for content, left, right, top, bottom in boxes:
        if left < x_min - SLACK or right > x_max + SLACK or top < y_min - SLACK or bottom > y_max + SLACK:
            return ("text %r runs outside the picture: its box x %.1f..%.1f, y %.1f..%.1f; the viewBox is "
                    "x %.1f..%.1f, y %.1f..%.1f" % (content, left, right, top, bottom, x_min, x_max, y_min, y_max))
    return None


def texts_overlapping(boxes):
    """The first two labels whose boxes overlap (more than the writers' rounding), described, or None."""
    for i, (a, al, ar, at, ab) in enumerate(boxes):
        for b, bl, br, bt, bb in boxes[i + 1:]:
            if min(ar, br) - max(al, bl) > 2 * SLACK and min(ab, bb) - max(at, bt) > 2 * SLACK:
                return "labels %r and %r overlap (x %.1f..%.1f and %.1f..%.1f, y %.1f..%.1f and %.1f..%.1f)" % (
                    a, b, al, ar, bl, br, at, ab, bt, bb)
    return None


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
    if FONTS is not None:
        boxes = text_boxes(root)
        if isinstance(boxes, str):
            return boxes
        problem = text_outside(root, boxes) or texts_overlapping(boxes)
        if problem:
            return problem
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
    if FONTS is None:
        print("svg_check.py: DejaVu Sans not found in %s; text extents not checked" % FONT_DIR, file=sys.stderr)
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
