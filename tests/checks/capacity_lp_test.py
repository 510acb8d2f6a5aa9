#!/usr/bin/python3
"""ocmb's load and rate utilizations against linear programmes solved by scipy.

The programmes come straight from the paper's dense form, without T or J̄:
  load, per vertex f of the load box (eq. 11):
      min t  s.t.  τ_a = J_Taᵀ f + J_Caᵀ f_C,  0 = J_Tpᵀ f + J_Cpᵀ f_C,
                   t·lo_i ≤ τ_i ≤ t·hi_i for every actuator that is not stuck;
  rates, per vertex ẋ of the rate box (stable sets):
      min t  s.t.  J_C θ̇ = 0,  S J_T θ̇ = ẋ,  t·vlo_i ≤ θ̇_i ≤ t·vhi_i (not stuck).
The worst vertex's t must equal ocmb's utilization (both methods, the scan's
Evaluate and the route by linear programme, on platforms up to 60 struts too)
to 1e-6 relative; an infeasible programme is ocmb's null (unbounded);
ocmb's reported worst vertex must attain the maximum. The rate-set slice of
plot --capacity (RateSliceRadii, first two task rows, other task rows 0):
      max s  s.t.  J_C θ̇ = 0,  S J_T θ̇ = s·d,  vlo_i ≤ θ̇_i ≤ vhi_i (not stuck),
its radius along d, 0 where the set is unstable or the task unavailable.

Usage: capacity_lp_test.py CASES_EXECUTABLE [COUNT [LARGE]]  (LARGE: platforms of 30–60 struts, default 8)
"""
import itertools
import json
import subprocess
import sys

import numpy as np
from scipy.optimize import linprog

RTOL = 1e-6
METHODS = ("dense", "fast", "evaluate", "linear programme")
OPTIONS = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}


def solve(c, A_ub, b_ub, A_eq, b_eq, bounds):
    r = linprog(c, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq, bounds=bounds, method="highs", options=OPTIONS)
    if r.status == 2:
        return float("inf")  # infeasible: no finite multiple of the limits
    if r.status != 0:
        raise RuntimeError(r.message)
    return r.fun


def load_lp(case, f):
    J_T, J_C = np.array(case["J_T"]).reshape(6, -1), np.array(case["J_C"])
    n = J_T.shape[1]
    J_C = J_C.reshape(-1, n)
    active, passive = case["active"], case["passive"]
    m, n_a = J_C.shape[0], len(active)
    # x = [τ (n_a), f_C (m), t]
    A_eq = np.zeros((n, n_a + m + 1))
    b_eq = np.zeros(n)
    for row, j in enumerate(active):
        A_eq[row, row] = -1
        A_eq[row, n_a:n_a + m] = J_C[:, j]
        b_eq[row] = -J_T[:, j] @ f
    for row, j in enumerate(passive, start=n_a):
        A_eq[row, n_a:n_a + m] = J_C[:, j]
        b_eq[row] = -J_T[:, j] @ f
    A_ub, b_ub = [], []
    for i, (lo, hi) in enumerate(case["force_limits"]):
        if case["stuck"][i]:
            continue
        up = np.zeros(n_a + m + 1); up[i] = 1; up[-1] = -hi
        down = np.zeros(n_a + m + 1); down[i] = -1; down[-1] = lo
        A_ub += [up, down]
        b_ub += [0, 0]
    c = np.zeros(n_a + m + 1); c[-1] = 1
    bounds = [(None, None)] * (n_a + m) + [(0, None)]
    return solve(c, np.array(A_ub) if A_ub else None, np.array(b_ub) if b_ub else None, A_eq, b_eq, bounds)


def rate_lp(case, xdot):
    J_T = np.array(case["J_T"]).reshape(6, -1)
    n = J_T.shape[1]
    J_C = np.array(case["J_C"]).reshape(-1, n)
    rows = case["task_rows"]
    # x = [θ̇ (n), t]
    A_eq = np.vstack([np.hstack([J_C, np.zeros((J_C.shape[0], 1))]),
                      np.hstack([J_T[rows, :], np.zeros((len(rows), 1))])])
    b_eq = np.concatenate([np.zeros(J_C.shape[0]), xdot])
    A_ub, b_ub = [], []
    for i, j in enumerate(case["active"]):
        if case["stuck"][i]:
            continue
        lo, hi = case["velocity_limits"][i]
        up = np.zeros(n + 1); up[j] = 1; up[-1] = -hi
        down = np.zeros(n + 1); down[j] = -1; down[-1] = lo
        A_ub += [up, down]
        b_ub += [0, 0]
    c = np.zeros(n + 1); c[-1] = 1
    bounds = [(None, None)] * n + [(0, None)]
    return solve(c, np.array(A_ub) if A_ub else None, np.array(b_ub) if b_ub else None, A_eq, b_eq, bounds)


def rate_slice_lp(case, rows, d):
    """max s s.t. J_C θ̇ = 0, S J_T θ̇ = s·d on the task (rows ∉ the plane 0), θ̇ within the limits.

    d is in file units (rad/s, length unit/s); the dense problem's translation rows are / L."""
    J_T = np.array(case["J_T"]).reshape(6, -1)
    n = J_T.shape[1]
    J_C = np.array(case["J_C"]).reshape(-1, n)
    task = case["task_rows"]
    target = np.zeros(len(task))
    for row, component in zip(rows, d):
        target[task.index(row)] = component if row < 3 else component / case["L"]
    # x = [θ̇ (n), s]
    A_eq = np.vstack([np.hstack([J_C, np.zeros((J_C.shape[0], 1))]),
                      np.hstack([J_T[task, :], -target.reshape(-1, 1)])])
    b_eq = np.zeros(A_eq.shape[0])
    A_ub, b_ub = [], []
    for i, j in enumerate(case["active"]):
        if case["stuck"][i]:
            continue
        lo, hi = case["velocity_limits"][i]
        up = np.zeros(n + 1); up[j] = 1
        down = np.zeros(n + 1); down[j] = -1
        A_ub += [up, down]
        b_ub += [hi, -lo]
    c = np.zeros(n + 1); c[-1] = -1
    bounds = [(None, None)] * n + [(0, None)]
    r = linprog(c, A_ub=np.array(A_ub) if A_ub else None, b_ub=np.array(b_ub) if b_ub else None, A_eq=A_eq,
                b_eq=b_eq, bounds=bounds, method="highs", options=OPTIONS)
    if r.status == 3:
        return float("inf")
    if r.status != 0:
        raise RuntimeError(r.message)
    return -r.fun


def check_rate_slice(case, tally, failures):
    """The rate-set slice of plot --capacity: each radius is the LP's largest s (0 when no rate is reached)."""
    slice_ = case.get("rate_slice")
    if slice_ is None:
        return
    tally["rate_slices"] += 1
    reachable = case["stable"] and case["task_available"]
    for d, ours in zip(slice_["directions"], slice_["radii"]):
        if not reachable:
            if ours != 0:
                failures.append(f"{case['name']}: rate slice radius {ours} where no rate is reached (0 expected)")
            continue
        tally["slice_lps"] += 1
        tally["slice_translation"] += any(row >= 3 for row in slice_["rows"])
        lp = rate_slice_lp(case, slice_["rows"], d)
        if not same(ours, lp):
            failures.append(f"{case['name']}: rate slice radius {ours} along {d} vs LP {lp}")


def vertices(center, half_width):
    axes = [i for i, h in enumerate(half_width) if h > 0]
    for signs in itertools.product((-1, 1), repeat=len(axes)):
        v = np.array(center, dtype=float)
        for i, s in zip(axes, signs):
            v[i] += s * half_width[i]
        yield v


def same(a, b):
    if a is None:
        a = float("inf")
    if np.isinf(a) or np.isinf(b):
        return np.isinf(a) and np.isinf(b)
    return abs(a - b) <= RTOL * max(abs(a), abs(b)) + 1e-12


def main():
    exe = sys.argv[1]
    count = sys.argv[2] if len(sys.argv) > 2 else "320"
    large = sys.argv[3] if len(sys.argv) > 3 else "8"
    cases = json.loads(subprocess.run([exe, count, large], check=True, capture_output=True, text=True).stdout)
    failures, tally = [], {"cases": 0, "redundant": 0, "stuck": 0, "unstable": 0, "unbounded_load": 0,
                           "rates": 0, "unreachable_rates": 0, "lps": 0,
                           "rate_slices": 0, "slice_lps": 0, "slice_translation": 0, "over_48_actuators": 0}
    for case in cases:
        tally["cases"] += 1
        tally["redundant"] += case["redundant"] > 0
        tally["stuck"] += any(case["stuck"])
        tally["unstable"] += not case["stable"]
        tally["over_48_actuators"] += case["actuators"] > 48
        # f is what the mechanism applies: −(w + δ), so the box of f has the same half-widths.
        worst = max(load_lp(case, f) for f in vertices(case["f"], case["f_half_width"]))
        tally["lps"] += 2 ** sum(h > 0 for h in case["f_half_width"])
        tally["unbounded_load"] += np.isinf(worst)
        for method, ours in zip(METHODS, case["load_utilization"]):
            if not same(ours, worst):
                failures.append(f"{case['name']}: load utilization ({method}) {ours} vs LP {worst}")
        if not np.isinf(worst) and not same(load_lp(case, np.array(case["worst_f"])), worst):
            failures.append(f"{case['name']}: the reported worst load vertex does not attain the LP's maximum")
        check_rate_slice(case, tally, failures)
        if not case["stable"]:  # only actuated motion counts: unstable sets reach no rates
            for method, ours in zip(METHODS, case["rate_utilization"]):
                if ours is not None:
                    failures.append(f"{case['name']}: rate utilization ({method}) of an unstable set is {ours}")
            continue
        tally["rates"] += 1
        zero = np.zeros(len(case["rates"]))
        worst = max(rate_lp(case, x) for x in vertices(zero, case["rates"]))
        tally["lps"] += 2 ** len(case["rates"])
        tally["unreachable_rates"] += np.isinf(worst)
        for method, ours in zip(METHODS, case["rate_utilization"]):
            if not same(ours, worst):
                failures.append(f"{case['name']}: rate utilization ({method}) {ours} vs LP {worst}")
        if not np.isinf(worst) and not same(rate_lp(case, np.array(case["worst_rate"])), worst):
            failures.append(f"{case['name']}: the reported worst rate vertex does not attain the LP's maximum")
    print("capacity vs scipy linprog:", ", ".join(f"{k} {v}" for k, v in tally.items()))
    for f in failures[:40]:
        print("FAIL", f)
    enough = tally["cases"] >= 300 and tally["redundant"] >= 50 and tally["stuck"] >= 30 and tally["unstable"] >= 10
    enough = enough and tally["slice_lps"] >= 200 and tally["slice_translation"] >= 50
    enough = enough and (large == "0" or tally["over_48_actuators"] >= 2)
    if not enough:
        print("FAIL: too few cases of some kind:", tally)
    failing = len({f.split(":")[0] for f in failures})
    print(f"{tally['cases'] - failing} passed, {failing} failed")
    return 0 if not failures and enough else 1


if __name__ == "__main__":
    sys.exit(main())
