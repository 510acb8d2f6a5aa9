#!/usr/bin/python3
"""The rate-set picture of `ocmb plot --capacity rates` against linear programmes
built from the `ocmb analyze --format json` report (T and J̄ in file units).

For the mirror platform, nominal and with a few fault sets, every 10th of the
360 boundary points of each rate-set polygon is read back from the SVG (the
panel's pixel transform inverted: ±range deg/s over 330 px) and compared with
      max s  s.t.  (J̄ q̄)_rx,ry = s·d (rad/s),  |T q̄|_i ≤ 0.01 m/s  (every actuator that acts),
solved by scipy's linprog, d the point's direction in deg/s. Also the required
±1.146 deg/s box: its corner is inside the polygon iff the report's rate
utilization is ≤ 1. Usage: capacity_picture_lp.py OCMB SOURCE_DIR TMP_DIR
"""
import json
import math
import os
import re
import subprocess
import sys

import numpy as np
from scipy.optimize import linprog

X0 = (110, 550)      # the panels' left edges, px (src/io/pictures/capacity_svg.cpp)
Y0, SIZE = 128, 330  # the rate section alone: its panels' top and side, px
PIXEL = 0.01         # px: the SVG rounds each coordinate to 0.005 px


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def lp_radius(report, d_rad):
    T, Jbar = np.array(report["T"]), np.array(report["Jbar"])
    n = T.shape[1]
    rows = Jbar[[0, 1], :]
    # x = [q̄ (n), s]: maximise s
    A_eq = np.hstack([rows, -np.array(d_rad).reshape(2, 1)])
    limit = 0.01  # mirror_octopod.yaml: limits: {velocity: 0.01} m/s for every strut
    A_ub = np.vstack([np.hstack([T, np.zeros((T.shape[0], 1))]), np.hstack([-T, np.zeros((T.shape[0], 1))])])
    b_ub = np.full(2 * T.shape[0], limit)
    c = np.zeros(n + 1); c[-1] = -1
    r = linprog(c, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=np.zeros(2), bounds=[(None, None)] * n + [(0, None)],
                method="highs")
    assert r.status == 0, r.message
    return -r.fun


def polygons(svg):
    found = re.findall(r'<polygon points="([^"]*)" class="rate-set"', svg)
    return [[tuple(map(float, p.split(","))) for p in poly.split()] for poly in found]


def main():
    exe, source, tmp = sys.argv[1:4]
    mirror = os.path.join(source, "mechanisms", "mirror_octopod.yaml")
    failures, checked = [], 0
    for faults in ("strut3:lost", "strut2-actuator:torque", "strut3:lost,strut4:lost", "strut1-actuator:stuck"):
        svg_path = os.path.join(tmp, "capacity_picture_lp.svg")
        run(exe, "plot", mirror, "--capacity", "rates", "--fail", faults, "-o", svg_path)
        svg = open(svg_path, encoding="utf-8").read()
        ticks = [float(t) for t in re.findall(r'text-anchor="middle">(-?[\d.]+)</text>', svg)]
        half = max(ticks)  # the panel's range, deg/s (the largest tick label under the axes)
        reports = [json.loads(run(exe, "analyze", mirror, "--format", "json")),
                   json.loads(run(exe, "analyze", mirror, "--fail", faults, "--format", "json"))]
        for panel, (points, report) in enumerate(zip(polygons(svg), reports)):
            scale = 2 * half / SIZE  # deg/s per px
            for i in range(0, 360, 10):
                x, y = points[i]
                ours = np.array([(x - X0[panel]) * scale - half, (Y0 + SIZE - y) * scale - half])  # deg/s
                t = 2 * math.pi * i / 360
                d = np.array([math.cos(t), math.sin(t)])
                expected = lp_radius(report, d * math.pi / 180)
                checked += 1
                if abs(np.linalg.norm(ours) - expected) > PIXEL * scale + 1e-9 or abs(ours @ [-d[1], d[0]]) > PIXEL * scale:
                    failures.append(f"{faults} panel {panel} direction {i}°: picture {ours} vs LP radius {expected:.6g}")
            # The required box's corner (1.146, 1.146) deg/s inside iff utilization ≤ 1; the boundary along it at 1/t*.
            t_star = report["capacity"]["rate_utilization"] if panel else report["capacity"]["nominal_rate_utilization"]
            corner = np.array([1.146, 1.146])
            for signs in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
                v = corner * signs
                r = lp_radius(report, v / np.linalg.norm(v) * math.pi / 180)
                if np.linalg.norm(v) / r > t_star * (1 + 1e-6):
                    failures.append(f"{faults} panel {panel}: the vertex {v} needs {np.linalg.norm(v) / r} > t* {t_star}")
        print(f"{faults}: range ±{half} deg/s, nominal t* {reports[0]['capacity']['rate_utilization']}, "
              f"faulted t* {reports[1]['capacity']['rate_utilization']}")
    for f in failures[:20]:
        print("FAIL", f)
    print(f"{checked} boundary points against linprog, {len(failures)} failures")
    return 1 if failures or checked < 200 else 0


if __name__ == "__main__":
    sys.exit(main())
