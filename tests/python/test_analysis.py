"""ocmb.load and ocmb.analyze: the paper's figures, numpy arrays that agree with
each other (T orthonormal, M Jbar = T), and to_dict() equal to the JSON the CLI
writes for the same file and faults."""
import numpy as np
import pytest

from conftest import UW, cli_json


def test_strut4_top_stuck_leaves_4_dof_and_2_redundant_constraints(ocmb, uw):
    a = ocmb.analyze(uw, faults=["strut4-top"])
    assert a.dof == 4
    assert a.redundant_constraints == 2
    assert a.nominal_dof == 6
    assert a.case_number == 2
    assert a.stable
    assert a.faults == ["strut4-top"]
    assert a.verdict.status == "tolerated" and a.verdict.tolerated
    assert a.task.required == ["rx", "ry"] and a.task.rank == 2 and a.task.available


def test_nominal_uw_hexapod_has_6_dof_and_t_identity_span(ocmb, uw):
    a = ocmb.analyze(uw)
    assert a.dof == 6 and a.redundant_constraints == 0 and a.faults == []
    np.testing.assert_allclose(a.T_projector, np.eye(6), atol=1e-12)


def test_matrices_are_numpy_and_consistent(ocmb, uw):
    a = ocmb.analyze(uw, faults="strut4-top")
    assert isinstance(a.T, np.ndarray) and a.T.shape == (6, 4) and a.Jbar.shape == (6, 4)
    np.testing.assert_allclose(a.T.T @ a.T, np.eye(4), atol=1e-12)  # orthonormal columns
    np.testing.assert_allclose(a.T @ a.T.T, a.T_projector, atol=1e-12)
    # Paper eq. (32), from the numpy arrays.
    M = a.hexapod.M
    assert M.shape == (6, 6)
    np.testing.assert_allclose(M @ a.Jbar, a.T, atol=1e-9)
    assert a.M is not None and np.array_equal(a.M, M)
    # The task semi-axes in rad/in are the singular values of S Jbar in file units.
    np.testing.assert_allclose(np.linalg.svd(a.Jbar[[0, 1], :], compute_uv=False), a.task.semi_axes_physical,
                               rtol=1e-9)
    assert a.task.physical_unit == "rad/in"
    assert a.velocity_ellipsoid.axes.shape == (6, 4) and len(a.velocity_ellipsoid.semi_axes) == 4
    assert a.unactuated_task_motion.shape == (6, 0)
    assert a.lost_motion.shape == (6, 2)


def test_arrays_are_read_only_views_that_outlive_the_name(ocmb, uw):
    T = ocmb.analyze(uw, faults=["strut4-top"]).T  # the Analysis is kept alive by the array
    with pytest.raises(ValueError):
        T[0, 0] = 1.0
    np.testing.assert_allclose(T.T @ T, np.eye(4), atol=1e-12)


def test_verdict_reasons_are_the_reports_words(ocmb, uw):
    a = ocmb.analyze(uw, faults=["strut4:lost"])
    assert a.verdict.reasons == a.to_dict()["verdict"]["reasons"]
    assert all(isinstance(r, str) and r for r in a.verdict.reasons)


@pytest.mark.parametrize("file, args", [
    (UW, ["--fail", "strut4-top"]),
    (UW, []),
    (UW, ["--fail", "strut1-base,strut3-top"]),
    (UW, ["--scenario", "strut4-lost", "--method", "dense"]),
    (UW, ["--fail", "strut2-actuator:torque", "--rank-tol", "1e-7"]),
    ("mechanisms/mirror_octopod.yaml", ["--scenario", "strut3-lost"]),
    ("mechanisms/planar_five_bar.yaml", ["--scenario", "c-stuck"]),
    ("mechanisms/three_finger_grasp.yaml", []),
    ("mechanisms/redundant_octopod.yaml", ["--fail", "s1:lost,s2-top"]),
    ("tests/data/uw_hexapod.json", ["--fail", "strut4-top"]),
])
def test_to_dict_equals_the_cli_json_report(ocmb, file, args):
    faults = [args[i + 1] for i in range(len(args)) if args[i] == "--fail"]
    scenarios = [args[i + 1] for i in range(len(args)) if args[i] == "--scenario"]
    method = next((args[i + 1] for i in range(len(args)) if args[i] == "--method"), "fast")
    rank_tol = float(next((args[i + 1] for i in range(len(args)) if args[i] == "--rank-tol"), 1e-9))
    a = ocmb.analyze(ocmb.load(file), faults=faults, scenarios=scenarios, method=method, rank_tol=rank_tol)
    expected = cli_json("analyze", file, *args)
    got = a.to_dict()
    assert list(got) == list(expected)  # the key order too
    assert got == expected


def test_capacity_is_there_when_the_file_asks_and_none_otherwise(ocmb, uw):
    assert ocmb.analyze(uw).capacity is None
    c = ocmb.analyze(ocmb.load("mechanisms/mirror_octopod.yaml"), scenarios=["strut3-lost"]).capacity
    assert c is not None and c.load
    assert len(c.actuators) == len(c.actuator_forces) == 8
    report = ocmb.analyze(ocmb.load("mechanisms/mirror_octopod.yaml"), scenarios="strut3-lost").to_dict()["capacity"]
    assert c.load_holds == report["load_holds"]
    assert c.load_utilization == pytest.approx(report["load_utilization"], rel=1e-11)
    assert np.isnan(c.actuator_forces[2]) and report["actuator_forces"][2] is None  # strut3 is lost


def test_mechanism_describes_its_file(ocmb, uw):
    assert uw.name.startswith("UW mutually orthogonal hexapod")
    assert uw.chains == [f"strut{i}" for i in range(1, 7)]
    assert uw.joints["strut4"] == ["base", "actuator", "top"]
    assert uw.active_joints == [f"strut{i}-actuator" for i in range(1, 7)]
    assert uw.scenarios["top4-stuck"] == ["strut4-top"]
    assert (uw.length_unit, uw.angle_unit, uw.is_hexapod, uw.task) == ("in", "deg", True, ["rx", "ry"])
    position, rpy = uw.pose
    np.testing.assert_allclose(position, [0, 0, 1.443376])
    assert uw.source == UW
    five_bar = ocmb.load("mechanisms/planar_five_bar.yaml")
    assert five_bar.pose is None and not five_bar.is_hexapod


def test_loads_reads_yaml_and_json_text(ocmb):
    with open(UW) as f:
        from_yaml = ocmb.loads(f.read(), name="uw.yaml")
    with open("tests/data/uw_hexapod.json") as f:
        from_json = ocmb.loads(f.read(), json=True, name="uw.json")
    for m in (from_yaml, from_json):
        assert ocmb.analyze(m, faults=["strut4-top"]).dof == 4


def test_scenarios_and_faults_combine_without_duplicates(ocmb, uw):
    a = ocmb.analyze(uw, faults=["strut4-top", "strut4-top:stuck"], scenarios=["top4-stuck"])
    assert a.faults == ["strut4-top"]


def test_dense_and_fast_methods_agree(ocmb, uw):
    fast = ocmb.analyze(uw, faults=["strut4-top"], method="fast")
    dense = ocmb.analyze(uw, faults=["strut4-top"], method="dense")
    assert (fast.method, dense.method) == ("fast", "dense")
    np.testing.assert_allclose(fast.T_projector, dense.T_projector, atol=1e-9)


def test_lost_strut_force_ratio_is_the_determinant_ratio(ocmb):
    # docs/optimize.md: r = sqrt(det(Mf^T Mf) / det(M^T M)), M from the nominal analysis.
    m = ocmb.load("mechanisms/random_octopod.yaml")
    M = ocmb.analyze(m).hexapod.M
    a = ocmb.analyze(m, faults=["s3:lost"])
    Mf = np.delete(M, 2, axis=0)
    r = np.sqrt(np.linalg.det(Mf.T @ Mf) / np.linalg.det(M.T @ M))
    assert a.manipulability.force_ratio == pytest.approx(r, rel=1e-9)
    assert a.manipulability.velocity_ratio == pytest.approx(1 / r, rel=1e-9)
    assert a.to_dict()["manipulability"]["force_ratio"] == pytest.approx(r, rel=1e-9)
