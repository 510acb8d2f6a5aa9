"""examples/fig2.py draws the paper's Fig. 2 from the module: a PNG that is
there, is not blank, and reports the task semi-axes the analysis gives."""
import os
import subprocess
import sys

import numpy as np
import pytest


def test_fig2_writes_a_png_with_both_ellipses(ocmb, uw, tmp_path):
    out = tmp_path / "fig2.png"
    r = subprocess.run([sys.executable, "examples/fig2.py", "-o", str(out)], capture_output=True, text=True,
                       env={**os.environ, "MPLBACKEND": "Agg"})
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert out.stat().st_size > 20000
    import matplotlib.image
    image = matplotlib.image.imread(str(out))
    assert image.shape[0] >= 500 and image.shape[1] >= 500
    rgb = image[..., :3]
    red = (rgb[..., 0] > 0.7) & (rgb[..., 1] < 0.35) & (rgb[..., 2] < 0.35)   # the faulted ellipse (tab:red)
    blue = (rgb[..., 2] > 0.6) & (rgb[..., 0] < 0.3)                          # the nominal one (tab:blue)
    assert red.sum() > 500 and blue.sum() > 500
    # The printed semi-axes are the analysis's, in rad/in.
    semi = ocmb.analyze(uw, faults=["strut4-top"]).task.semi_axes_physical
    assert f"strut4-top {semi[0]:.4g}, {semi[1]:.4g} rad/in" in r.stdout
