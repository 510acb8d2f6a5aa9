#!/usr/bin/python3
"""ocmb import (docs/import.md) on the models written for it
in tests/data/import/, against mechanisms and rules checked independently.

1. Stewart platforms (stewart.sdf; stewart.xml, the payload on a free joint;
   stewart_leg.xml, the payload a child of strut1): for ten fault sets, the
   analyze report of its imported YAML (and, for three, of the model file read directly) must
   equal (`ocmb diff` exits 0) the report of mechanisms/uw_hexapod.yaml turned
   into metres here (every length × 0.0254: the models are SI), less its
   `hexapod` section (strut lengths, M: the general-chains format has none).
   That the metre copy is the same mechanism is checked on the unit-free keys.
2. The 3-RRR planar mechanism in both formats against the hand-written
   tests/data/three_rrr_fifteen_decimals.yaml (`ocmb diff` exits 0), and its DOF
   and verdicts against Grübler's planar count 3(n − 1) − 2j with the stuck
   joints' links merged and a lost leg's links and joints gone.
3. The round trip: import → YAML file → load equals the direct load, byte for byte.
4. What the importer says and refuses on the command line.
Usage: import_models.py OCMB SOURCE_DIR TMP_DIR
"""
import json
import os
import subprocess
import sys

import yaml

EXE, SRC, TMP = sys.argv[1:4]
os.makedirs(TMP, exist_ok=True)
os.chdir(SRC)
passed = failed = 0


def check(ok, what):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print("FAILED:", what)


def run(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True)


def report(path, fault, *options):
    args = ["analyze", path, "--format", "json", *options]
    if fault:
        args += ["--fail", fault]
    r = run(*args)
    if r.returncode != 0:
        raise SystemExit(f"analyze {path} {fault} {options}: exit {r.returncode}: {r.stderr}")
    return json.loads(r.stdout)


def same(a, b, what):
    pa, pb = os.path.join(TMP, "a.json"), os.path.join(TMP, "b.json")
    with open(pa, "w") as f:
        json.dump(a, f)
    with open(pb, "w") as f:
        json.dump(b, f)
    r = run("diff", pa, pb)
    check(r.returncode == 0, f"{what}: ocmb diff: {r.stdout.strip()}")
    return r.returncode == 0


# ---- 1. Stewart platforms ------------------------------------------------------
INCH = 0.0254
uw = yaml.safe_load(open("mechanisms/uw_hexapod.yaml"))
uw_m = json.loads(json.dumps(uw))
uw_m["units"]["length"] = "m"
uw_m["hexapod"]["stroke"] *= INCH
for s in uw_m["hexapod"]["struts"]:
    s["base"] = [x * INCH for x in s["base"]]
    s["top"] = [x * INCH for x in s["top"]]
uw_m["pose"]["position"] = [x * INCH for x in uw_m["pose"]["position"]]
uw_m_path = os.path.join(TMP, "uw_hexapod_metres.yaml")
with open(uw_m_path, "w") as f:
    yaml.safe_dump(uw_m, f)

STEWART_FAULTS = ["", "strut4-top", "strut4-actuator", "strut1-actuator,strut4-actuator", "strut4-actuator:torque",
                  "strut4:lost", "strut1-base.2", "strut2-top.1,strut5-base.3", "strut3:lost,strut6-top",
                  "strut6-actuator:torque,strut1-top"]
DIRECT = ["", "strut4-top", "strut4:lost"]
stewart_diffs = 0
models = ["tests/data/import/stewart.sdf", "tests/data/import/stewart.xml", "tests/data/import/stewart_leg.xml"]
imported = {}
for model in models:
    out = os.path.join(TMP, os.path.basename(model) + ".yaml")
    r = run("import", model, "--task", "rx,ry", "-o", out)
    check(r.returncode == 0, f"import {model}: {r.stderr}")
    imported[model] = out
for fault in STEWART_FAULTS:
    inches = report("mechanisms/uw_hexapod.yaml", fault)
    ref = report(uw_m_path, fault)
    for key in ("dof", "redundant_constraints", "stable", "counts", "verdict"):
        check(inches[key] == ref[key], f"metre copy of the UW hexapod, {fault}: {key}")
    check(all(abs(x - y) < 1e-9 for x, y in zip(inches["velocity_ellipsoid"]["semi_axes"],
                                                 ref["velocity_ellipsoid"]["semi_axes"])),
          f"metre copy, {fault}: dimensionless semi-axes")
    del ref["hexapod"]
    for model in models:
        stewart_diffs += same(ref, report(imported[model], fault), f"{imported[model]} --fail '{fault}'")
        if fault in DIRECT:  # read directly: the same YAML text, so the same report (part 3); a few suffice
            stewart_diffs += same(ref, report(model, fault, "--task", "rx,ry"), f"{model} --fail '{fault}'")
print(f"Stewart platforms: {stewart_diffs} of {len(models) * (len(STEWART_FAULTS) + len(DIRECT))} reports equal the "
      f"UW hexapod's ({len(models)} models × {len(STEWART_FAULTS)} fault sets imported, {len(DIRECT)} read directly)")

# ---- 2. 3-RRR planar -------------------------------------------------------------
# Links: ground, platform, and per leg a proximal and a distal link: n = 8; joints j = 9.
# A stuck joint merges two links (n − 1, j − 1); a lost leg takes 2 links and 3 joints.
# The DOF analyze reports is the actuated one (rank J̄): for an unstable set
# (more mobility than working actuators) it is the number of working actuators.
def grubler(stuck_joints, lost_legs, working_actuators):
    n, j = 8 - stuck_joints - 2 * lost_legs, 9 - stuck_joints - 3 * lost_legs
    mobility = 3 * (n - 1) - 2 * j
    return min(mobility, working_actuators), mobility > working_actuators


RRR = [  # fault, stuck joints (passive or actuator), lost legs, working actuators
    ("", 0, 0, 3), ("leg2-elbow", 1, 0, 3), ("leg1-base", 1, 0, 2), ("leg3:lost", 0, 1, 2),
    ("leg1-base:torque", 0, 0, 2), ("leg2-elbow,leg3-top", 2, 0, 3), ("leg1-top", 1, 0, 3),
    ("leg2:lost,leg1-elbow", 1, 1, 2)]
rrr_models = [("tests/data/import/three_rrr.sdf", ["--actuated", "*_base"]), ("tests/data/import/three_rrr.xml", [])]
rrr_diffs = 0
for fault, stuck, lost, working in RRR:
    ref = report("tests/data/three_rrr_fifteen_decimals.yaml", fault)
    dof, unstable = grubler(stuck, lost, working)
    for model, options in rrr_models:
        r = report(model, fault, "--task", "rz,x,y", *options)
        check(r["dof"] == dof, f"{model} {fault}: dof {r['dof']}, Grübler {dof}")
        check(r["stable"] == (not unstable), f"{model} {fault}: stable {r['stable']}")
        # tolerated iff stable and rz, x, y all available: dof 3
        want = "tolerated" if not unstable and dof == 3 else "not_tolerated"
        check(r["verdict"]["status"] == want, f"{model} {fault}: verdict {r['verdict']['status']}, want {want}")
        rrr_diffs += same(ref, r, f"{model} --fail '{fault}'")
print(f"3-RRR: {rrr_diffs} of {len(RRR) * len(rrr_models)} reports equal the hand-written file's")

# ---- 3. round trip ---------------------------------------------------------------
for model in models:
    direct = run("analyze", model, "--task", "rx,ry", "--fail", "strut4-top", "--format", "json")
    via = run("analyze", imported[model], "--fail", "strut4-top", "--format", "json")
    check(direct.returncode == 0 and direct.stdout == via.stdout, f"round trip {model}")
    v = run("validate", imported[model])
    check(v.returncode == 0, f"validate {imported[model]}: {v.stderr}")

# The written files follow the format's JSON Schema (as every shipped file does).
import jsonschema
validator = jsonschema.Draft202012Validator(json.load(open("schema/ocmb-mechanism.schema.json")))
for path in imported.values():
    errors = list(validator.iter_errors(yaml.safe_load(open(path))))
    check(not errors, f"{path} against the schema: {[e.message for e in errors]}")

# ---- 4. the command line ---------------------------------------------------------
r = run("import", "tests/data/import/stewart.sdf")
check(r.returncode == 0 and "active joints: every prismatic joint, 6" in r.stderr, "SDFormat's default actuators said")
check(r.stdout.startswith("# Imported by 'ocmb import' from tests/data/import/stewart.sdf"), "the source comment")
r = run("import", "tests/data/import/stewart.xml")
check(r.returncode == 0 and r.stderr == "", "MJCF's actuators need no note: " + r.stderr)
r = run("import", "tests/data/import/three_rrr.sdf")
check(r.returncode == 2 and "no active joint" in r.stderr, "an SDF without prismatic joints needs --actuated")
r = run("import", "tests/data/import/three_rrr.sdf", "--actuated", "leg1_base,leg2-base", "--actuated", "leg3_b*")
check(r.returncode == 0 and r.stdout.count("active: true") == 3, "--actuated by file name, ocmb name and glob")
r = run("import", "tests/data/import/three_rrr.sdf", "--actuated", "leg9_base")
check(r.returncode == 2 and "--actuated 'leg9_base' names no joint" in r.stderr, "--actuated naming nothing")
r = run("import", "tests/data/import/stewart.sdf", "--actuated", "*_top")
check(r.returncode == 2 and "cannot be active" in r.stderr, "a ball joint cannot be active")
r = run("import", "tests/data/import/stewart.sdf", "--payload", "platfrom")
check(r.returncode == 2 and "--payload 'platfrom' names no link" in r.stderr, "--payload naming nothing")
r = run("import", "mechanisms/invalid/import_several_models.sdf", "--model", "lab")
check(r.returncode == 2 and "--model 'lab' names no model in the file; its models: left_cell, right_cell" in r.stderr,
      "--model naming nothing")
r = run("import", "tests/data/import/stewart.xml", "--model", "x")
check(r.returncode == 2 and "--model is for SDFormat worlds" in r.stderr, "--model on MJCF")
r = run("import", "tests/data/import/three_rrr.xml", "--payload", "leg1_distal")
check(r.returncode == 2 and "in two chains" in r.stderr, "a payload that splits the chains")
# --ground: the 3-RRR with leg1's proximal link as the ground leaves legs 2 and 3
# and leg1's elbow and top: a mechanism of chains leg1_distal, leg2, leg3.
r = run("import", "tests/data/import/three_rrr.xml", "--ground", "leg1", "--actuated", "leg2_base,leg3_base")
check(r.returncode == 0 and "- name: leg1_distal" in r.stdout and "base, type: revolute, axis: [0.0, 0.0, 1.0], point: [0.0, 1.0" not in r.stdout,
      "--ground: " + r.stderr)
# A <connect> without a name: its spherical joint is BODY1_connect ('-' is the
# fault grammar's separator), here strut1_rod_connect, in chain strut1: rod_connect.
unnamed = os.path.join(TMP, "unnamed_connect.xml")
with open(unnamed, "w") as f:
    f.write(open("tests/data/import/stewart.xml").read().replace('<connect name="strut1_top" ', "<connect "))
r = run("import", unnamed)
check(r.returncode == 0 and r.stdout.count("name: rod_connect, type: spherical") == 1 and r.stdout.count("name: top,") == 5,
      "an unnamed connect: " + r.stderr)
out = os.path.join(TMP, "written.yaml")
r = run("import", "tests/data/import/three_rrr.xml", "-o", out)
check(r.returncode == 0 and r.stdout == "" and "wrote" in r.stderr and os.path.exists(out), "-o writes the file")

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
