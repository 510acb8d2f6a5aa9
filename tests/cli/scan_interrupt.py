#!/usr/bin/env python3
"""Ctrl-C during `ocmb scan` (docs/scan.md): exit code 130 and the sets
analysed so far, marked partial; `ocmb merge` refuses a partial shard; rows
streamed before the interrupt are whole lines; a second Ctrl-C ends the process.

usage: scan_interrupt.py OCMB REPO TMPDIR
"""
import json
import math
import os
import signal
import subprocess
import sys
import time

ocmb, repo, tmp = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(tmp, exist_ok=True)
platform = os.path.join(tmp, "platform200.yaml")
with open(platform, "w") as f:
    subprocess.run([os.path.join(repo, "scripts", "random-platform"), "200", "1"], stdout=f, check=True)
scan = [ocmb, "scan", platform, "--kinds", "lost", "--max-faults", "3", "--threads", "1"]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def interrupted(args, wait=2.0, signals=1):
    """Runs the scan, sends SIGINT `signals` times after `wait` s; (returncode, stdout, stderr).
    With one signal, a process that it ends by its default action (-SIGINT) had not started
    scanning yet (a loaded machine, a sanitized build): run it again, waiting twice as long."""
    for _ in range(5 if signals == 1 else 1):
        p = subprocess.Popen(scan + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(wait)
        for _ in range(signals):
            p.send_signal(signal.SIGINT)
            time.sleep(0.05)
        out, err = p.communicate(timeout=120)
        if p.returncode != -signal.SIGINT:
            break
        wait *= 2
    return p.returncode, out, err


# The summary: sizes before the last complete, the last one marked, the order from complete sizes.
report_path = os.path.join(tmp, "partial.json")
rc, out, err = interrupted(["--shard", "0/2", "--format", "json", "-o", report_path])
check(rc == 130, f"exit code {rc}, expected 130 (stderr: {err.strip()})")
check("interrupted" in err, "stderr says the scan was interrupted")
r = json.load(open(report_path))
check(r.get("partial") is True, "the report is marked partial")
sizes = r["by_size"]
check(len(sizes) >= 1, "at least one size reported")
for z in sizes[:-1]:
    owned = math.comb(200, z["k"])
    check(z.get("complete", True) and abs(z["sets"] - owned / 2) <= 1, f"size {z['k']} complete: {z['sets']} sets")
last = sizes[-1]
if last.get("complete", True):
    check(last["k"] < 3, "a complete last size is not the scan's last size")
else:
    check(last["sets"] < math.comb(200, last["k"]) / 2, "the incomplete size has fewer sets than it owns")
complete = sum(1 for z in sizes if z.get("complete", True))
check(r["fault_tolerance_order"] == complete, f"order {r['fault_tolerance_order']} = complete sizes {complete}")
text = subprocess.run([ocmb, "scan", platform, "--kinds", "lost", "--max-faults", "1"], capture_output=True, text=True)
check(text.returncode == 0 and "INTERRUPTED" not in text.stdout, "an uninterrupted scan is not marked")

# merge refuses the partial shard.
merged = subprocess.run([ocmb, "merge", report_path], capture_output=True, text=True)
check(merged.returncode == 2 and "partial shard" in merged.stderr, f"merge: {merged.returncode} {merged.stderr.strip()}")

# Text: the banner, the incomplete size starred, the order as a lower bound.
rc, out, err = interrupted([])
check(rc == 130, f"text: exit code {rc}")
check("INTERRUPTED: partial results" in out, "text: the banner")
check("Fault-tolerance order: at least" in out, "text: the order is a lower bound")

# Rows: every line streamed is a whole JSON object.
rc, out, err = interrupted(["--rows", "--format", "json"])
check(rc == 130, f"rows: exit code {rc}")
lines = out.splitlines()
check(len(lines) >= 200, f"rows: {len(lines)} rows before the interrupt")
try:
    for line in lines:
        json.loads(line)
except json.JSONDecodeError as e:
    failures.append(f"rows: a line is not JSON: {e}")

# A second Ctrl-C ends the process at once (the default action).
rc, out, err = interrupted([], wait=1.0, signals=2)
check(rc == -signal.SIGINT or rc == 130, f"second Ctrl-C: return code {rc}")

for f in failures:
    print("FAIL:", f)
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
