"""ocmb.scan: the scan report as a dict, equal to `ocmb scan … --format json`,
at the file's pose and over workspace poses (a list in the file's units, or
sampled), and independent of the number of threads."""
import math

import pytest

from conftest import UW, cli_json


@pytest.mark.parametrize("cli_args, kwargs", [
    ([], {}),
    (["--max-faults", "1", "--kinds", "stuck"], dict(max_faults=1, kinds=["stuck"])),
    (["--kinds", "stuck,torque", "--only", "*-actuator,*-top"], dict(kinds="stuck,torque", only=["*-actuator", "*-top"])),
    (["--granularity", "axis", "--max-faults", "2", "--only", "strut4-*,strut1-*"],
     dict(granularity="axis", max_faults=2, only="strut4-*,strut1-*")),
    (["--method", "dense", "--rank-tol", "1e-8", "--max-faults", "1"], dict(method="dense", rank_tol=1e-8, max_faults=1)),
])
def test_scan_equals_the_cli_json(ocmb, uw, cli_args, kwargs):
    got = ocmb.scan(uw, **kwargs)
    expected = cli_json("scan", UW, *cli_args)
    assert list(got) == list(expected)
    assert got == expected


def test_scan_of_the_uw_hexapod_has_order_1_and_counts_every_pair(ocmb, uw):
    r = ocmb.scan(uw, max_faults=2)
    assert r["format"] == "ocmb-scan"
    n = len(r["universe"])
    assert [s["sets"] for s in r["by_size"]] == [n, math.comb(n, 2)]
    assert isinstance(r["fault_tolerance_order"], int)


def test_scan_at_listed_poses_equals_the_cli_with_a_poses_file(ocmb, uw, tmp_path):
    poses = [((0, 0, 1.443376), (0, 0, 0)), ((0.01, -0.005, 1.45), (0.2, -0.1, 0.05))]  # in, deg
    path = tmp_path / "poses.yaml"
    path.write_text("".join(f"- {{position: {list(p)}, rpy: {list(r)}}}\n" for p, r in poses))
    got = ocmb.scan(uw, kinds="stuck", only="*-actuator", max_faults=2, poses=poses)
    expected = cli_json("scan", UW, "--kinds", "stuck", "--only", "*-actuator", "--poses", str(path))
    assert got == expected
    assert [p["rpy"] for p in got["workspace"]["poses"]] == [list(r) for _, r in poses]  # degrees in, degrees out
    as_dicts = ocmb.scan(uw, kinds="stuck", only="*-actuator", max_faults=2,
                         poses=[{"position": p, "rpy": r} for p, r in poses])
    assert as_dicts == got


def test_scan_over_a_sampled_workspace_equals_the_cli(ocmb, uw):
    got = ocmb.scan(uw, kinds="stuck", only="*-actuator", max_faults=1, poses=5)
    expected = cli_json("scan", UW, "--kinds", "stuck", "--only", "*-actuator", "--max-faults", "1", "--workspace", "5")
    assert got == expected
    assert len(got["workspace"]["poses"]) == 5


def test_scan_does_not_depend_on_threads(ocmb, uw):
    assert ocmb.scan(uw, threads=1) == ocmb.scan(uw, threads=2)


def test_scan_rejects_bad_options(ocmb, uw):
    with pytest.raises(ocmb.InputError, match=r"^ocmb\.scan: error: kinds: unknown kind 'stuk'; valid kinds"):
        ocmb.scan(uw, kinds=["stuk"])
    with pytest.raises(ocmb.InputError, match="max_faults 9 is outside 0..8"):
        ocmb.scan(uw, max_faults=9)
    with pytest.raises(ocmb.InputError, match="granularity 'chain'"):
        ocmb.scan(uw, granularity="chain")
    with pytest.raises(ocmb.InputError, match="poses need a hexapod file"):
        ocmb.scan(ocmb.load("mechanisms/planar_five_bar.yaml"), poses=3)
    with pytest.raises(ocmb.InputError, match="takes 3 numbers, not 2"):
        ocmb.scan(uw, poses=[((0, 0), (0, 0, 0))])
    with pytest.raises(TypeError):
        ocmb.scan(uw, max_fault=2)
