#!/usr/bin/env python3
"""The paper's Fig. 2 from the Python module: the task velocity ellipse in
(rx, ry) of the UW hexapod, nominal and with strut 4's top joint stuck.

The ellipse is {S Jbar q : |q| = 1}: the payload's angular velocities about x
and y that unit-norm actuator rates (in/s) produce, in rad/s per in/s = rad/in.
Jbar is in file units and T's columns are orthonormal, so the ellipse does not
depend on T's basis; its semi-axes are the singular values of S Jbar.

    scripts/python examples/fig2.py -o fig2.png
    scripts/python examples/fig2.py --file mechanisms/uw_hexapod.yaml --fail strut4-actuator -o fig.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ocmb  # noqa: E402

ROWS = {"rx": 0, "ry": 1, "rz": 2, "x": 3, "y": 4, "z": 5}
SYMBOLS = {"rx": r"\omega_x", "ry": r"\omega_y", "rz": r"\omega_z", "x": "v_x", "y": "v_y", "z": "v_z"}


def task_ellipse(analysis, rows, points=361):
    """The ellipse {S Jbar q : |q| = 1} as a 2 x points array, and its semi-axes and axes."""
    SJbar = analysis.Jbar[rows, :]
    U, s, _ = np.linalg.svd(SJbar, full_matrices=False)
    s = np.pad(s, (0, 2 - len(s)))[:2]  # a lost direction has semi-axis 0
    U = U[:, :2] if U.shape[1] >= 2 else np.column_stack([U, [-U[1, 0], U[0, 0]]])
    t = np.linspace(0, 2 * np.pi, points)
    return U @ np.diag(s) @ np.vstack([np.cos(t), np.sin(t)]), s, U


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--file", default="mechanisms/uw_hexapod.yaml", help="mechanism file")
    parser.add_argument("--fail", default="strut4-top", help="fault(s), comma-separated")
    parser.add_argument("--coords", default="rx,ry", help="two task coordinates, e.g. rx,ry")
    parser.add_argument("-o", "--output", default="fig2.png", help="PNG (or any format matplotlib writes)")
    args = parser.parse_args()

    mechanism = ocmb.load(args.file)
    coords = args.coords.split(",")
    rows = [ROWS[c] for c in coords]
    nominal = ocmb.analyze(mechanism)
    faulted = ocmb.analyze(mechanism, faults=args.fail)
    angular = all(r < 3 for r in rows)
    unit = f"rad/{mechanism.length_unit}" if angular else f"{mechanism.length_unit}/{mechanism.length_unit}"

    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    largest = 0.0
    for analysis, colour, style, label in ((nominal, "tab:blue", "-", "nominal"),
                                           (faulted, "tab:red", "--", "faults: " + ", ".join(faulted.faults))):
        curve, s, U = task_ellipse(analysis, rows)
        largest = max(largest, s[0])
        ax.plot(curve[0], curve[1], style, color=colour, lw=2,
                label=f"{label}: semi-axes {s[0]:.4g}, {s[1]:.4g} {unit}")
        if s[0] - s[1] > 1e-6 * s[0]:  # principal semi-axes (a circle has none)
            for k in range(2):
                tip = s[k] * U[:, k]
                ax.plot([0, tip[0]], [0, tip[1]], color=colour, lw=1)
                ax.annotate(f"{s[k]:.4g}", tip, textcoords="offset points", xytext=(6 * np.sign(tip[0]), 6 * np.sign(tip[1])),
                            color=colour, fontsize=9, ha="left" if tip[0] >= 0 else "right")
    limit = 1.35 * largest  # room for the legend
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal", adjustable="box")
    ax.axhline(0, color="0.75", lw=0.8, zorder=0)
    ax.axvline(0, color="0.75", lw=0.8, zorder=0)
    ax.grid(True, lw=0.3)
    ax.set_xlabel(f"${SYMBOLS[coords[0]]}$ per unit actuator rate [{unit}]")
    ax.set_ylabel(f"${SYMBOLS[coords[1]]}$ per unit actuator rate [{unit}]")
    ax.set_title(f"{mechanism.name}\n"
                 rf"task velocity ellipse $\{{S\bar{{J}} q : |q| = 1\}}$ in ({coords[0]}, {coords[1]}), "
                 f"nominal vs faulted", fontsize=10)
    ax.legend(loc="upper right", fontsize=8.5, framealpha=0.9)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}: nominal {', '.join(f'{x:.4g}' for x in task_ellipse(nominal, rows)[1])} {unit}; "
          f"{', '.join(faulted.faults)} {', '.join(f'{x:.4g}' for x in task_ellipse(faulted, rows)[1])} {unit}")


if __name__ == "__main__":
    main()
