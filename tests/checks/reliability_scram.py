#!/usr/bin/env python3
"""ocmb reliability against Debian's SCRAM 0.16 (docs/reliability.md): on
coherent single-mode cases (lost struts; free actuators, i.e. torque faults) of
6-, 7- and 8-strut platforms with limits and a load, K = all, SCRAM's exact
probability of `mission_lost` and its MIF, DIF and RAW of every basic event,
read from its report XML, equal ocmb's probability, Birnbaum, Fussell-Vesely
and RAW to 1e-5 relative (SCRAM prints six significant digits).
Usage: reliability_scram.py OCMB SOURCE_DIR TMP_DIR"""
import json
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET

import yaml

ocmb, source, tmp = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
tmp.mkdir(parents=True, exist_ok=True)
TOL = 1e-5
MISSION = 87600.0

base = yaml.safe_load((source / "mechanisms/mirror_octopod.yaml").read_text())
base.pop("scenarios", None)


def platform(struts):
    """The mirror platform (2 kN actuators, 10 mm/s, a 50 kg load) with its first `struts` struts."""
    m = json.loads(json.dumps(base))
    m["hexapod"]["struts"] = m["hexapod"]["struts"][:struts]
    m["name"] = f"{struts}-strut mirror platform"
    return m


def with_rates(m, kinds, struts):
    """Distinct rates per strut (so the events differ): chain loss, actuator torque, or both
    (one mode per component still: the chain and its actuator are two components)."""
    m = json.loads(json.dumps(m))
    rates, per = {}, {}
    for mode in kinds.split(","):
        rates["chain" if mode == "lost" else "actuator"] = {mode: 1e-6}
        for i in range(struts):
            name = f"strut{i + 1}" if mode == "lost" else f"strut{i + 1}-actuator"
            per[name] = {mode: (1 + 0.37 * i) * (1e-6 if mode == "lost" else 0.6e-6)}
    m["reliability"] = {"mission_time": MISSION, "rates": rates, "per": per}
    return m


def close(a, b):
    return abs(a - b) <= TOL * max(abs(a), abs(b))


# (struts, kinds, --only): every platform and kind, then a tree of one minimal
# set of one event (no <or>) and one with none (a constant false top event).
runs = [(struts, mode, "") for struts in (6, 7, 8) for mode in ("lost", "torque", "lost,torque")]
runs += [(6, "lost", "strut1:lost"), (8, "lost", "strut1:lost")]
failures = cases = events = 0
for struts, mode, only in runs:
    cases += 1
    name = f"p{struts}_{mode.replace(',', '_')}" + ("_only" if only else "")
    path = tmp / f"{name}.yaml"
    path.write_text(yaml.safe_dump(with_rates(platform(struts), mode, struts)))
    args = [ocmb, "reliability", str(path), "--kinds", mode, "--max-faults", "all"] + (["--only", only] if only else [])
    report = json.loads(subprocess.run(args + ["--format", "json"], check=True, capture_output=True,
                                       text=True).stdout)
    assert report["exact"], name
    if report["non_coherent_states"] != 0:
        print(f"{name}: not coherent ({report['non_coherent_states']} states); SCRAM would differ")
        failures += 1
        continue
    xml_path = tmp / f"{name}.xml"
    subprocess.run(args + ["--format", "open-psa", "-o", str(xml_path)], check=True)
    out_path = tmp / f"{name}.report.xml"
    subprocess.run(["scram", "--probability", "true", "--importance", "true", "--mission-time", str(MISSION),
                    "-l", "1000", str(xml_path), "-o", str(out_path)], check=True, capture_output=True)
    results = ET.parse(out_path).getroot().find("results")
    sop = results.find("sum-of-products[@name='mission_lost']")
    scram_importance = results.find("importance[@name='mission_lost']")
    p_scram, p_ocmb = float(sop.get("probability")), report["p_mission_lost"]["lower"]
    if not close(p_scram, p_ocmb):
        print(f"{name}: probability SCRAM {p_scram} ocmb {p_ocmb}")
        failures += 1
    scram_events = {e.get("name"): e for e in (scram_importance if scram_importance is not None else [])}
    ours = {(i["component"] + "_" + i["mode"]): i for i in report["importance"]}
    # Events outside every minimal set do not appear in SCRAM's importance.
    relevant = {k: v for k, v in ours.items() if v["birnbaum"] != 0}
    if set(scram_events) != set(relevant):
        print(f"{name}: events SCRAM {sorted(scram_events)} ocmb {sorted(relevant)}")
        failures += 1
        continue
    for event, e in scram_events.items():
        events += 1
        i = ours[event]
        for scram_key, ocmb_key in (("MIF", "birnbaum"), ("DIF", "fussell_vesely"), ("RAW", "raw"),
                                    ("probability", "probability")):
            if not close(float(e.get(scram_key)), i[ocmb_key]):
                print(f"{name}: {event} {scram_key} SCRAM {e.get(scram_key)} ocmb {ocmb_key} {i[ocmb_key]}")
                failures += 1
    print(f"{name}: p = {p_ocmb:.9g} (SCRAM {p_scram}), {len(report['minimal_failing_sets'])} minimal sets, "
          f"{len(scram_events)} events, {report['states']} states")
print(f"{cases} mechanisms, {events} basic events compared with SCRAM, {failures} failure(s)")
sys.exit(1 if failures else 0)
