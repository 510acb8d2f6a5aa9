"""ocmb.Controller, the per-cycle maps: the command map is T (S Jbar)^+ computed
by numpy, M Jbar = T (paper eq. 32), poses in the file's units agree with a file
written at that pose, and the maps outlive the next cycle."""
import numpy as np
import pytest

from conftest import UW

HOME = (0.0, 0.0, 1.443376)  # in


def test_command_map_is_t_times_the_pseudo_inverse_of_s_jbar(ocmb, uw):
    c = ocmb.Controller(uw, faults=["strut4-top"], task_rows=["rx", "ry"])
    for step in range(4):
        c.set_pose((0.002 * step, -0.001 * step, HOME[2] + 0.001 * step), (0.1 * step, -0.05 * step, 0.02 * step))
        m = c.evaluate()
        assert (m.dof, m.task_rank, m.stable, m.status) == (4, 2, True, "tolerated")
        np.testing.assert_array_equal(m.SJbar, m.Jbar[[0, 1], :])
        np.testing.assert_allclose(m.command_map, m.T @ np.linalg.pinv(m.SJbar), atol=1e-9)
        np.testing.assert_allclose(m.M @ m.Jbar, m.T, atol=1e-9)  # eq. (32)
        np.testing.assert_allclose(m.SJbar @ np.linalg.pinv(m.T) @ m.command_map, np.eye(2), atol=1e-9)


def test_cycle_returns_the_command_map_of_evaluate(ocmb, uw):
    c = ocmb.Controller(uw, faults="strut4-top")
    K = c.cycle(HOME, (0.3, -0.2, 0.1))
    assert isinstance(K, np.ndarray) and K.shape == (6, 2) and K.flags.writeable
    np.testing.assert_array_equal(K, c.evaluate().command_map)


def test_maps_stay_valid_after_the_next_cycle(ocmb, uw):
    c = ocmb.Controller(uw, faults=["strut4-top"])
    c.set_pose(HOME, (0, 0, 0))
    first = c.evaluate()
    K0 = first.command_map.copy()
    c.set_pose(HOME, (1.0, 0.5, 0))
    second = c.evaluate()
    np.testing.assert_array_equal(first.command_map, K0)
    assert not np.allclose(second.command_map, K0)


def test_pose_in_degrees_matches_a_file_written_at_that_pose(ocmb, uw):
    position, rpy = (0.01, -0.02, 1.45), (0.5, -0.25, 0.75)  # in, deg
    with open(UW) as f:
        text = f.read().replace("pose: {position: [0, 0, 1.443376], rpy: [0, 0, 0]}",
                                f"pose: {{position: {list(position)}, rpy: {list(rpy)}}}")
    moved = ocmb.analyze(ocmb.loads(text, name="moved.yaml"), faults=["strut4-top"])
    c = ocmb.Controller(uw, faults=["strut4-top"])
    c.set_pose(position, rpy)
    m = c.evaluate()
    np.testing.assert_allclose(m.T @ m.T.T, moved.T_projector, atol=1e-9)
    np.testing.assert_allclose(m.Jbar @ m.T.T, moved.Jbar @ moved.T.T, atol=1e-9)
    np.testing.assert_allclose(m.M, moved.hexapod.M, atol=1e-9)


def test_task_rows_order_the_command_maps_columns(ocmb, uw):
    a = ocmb.Controller(uw, faults=["strut4-top"], task_rows=["rx", "ry"])
    b = ocmb.Controller(uw, faults=["strut4-top"], task_rows=["ry", "rx"])
    assert b.task_rows == ["ry", "rx"]
    np.testing.assert_allclose(a.cycle(HOME, (0, 0, 0)), b.cycle(HOME, (0, 0, 0))[:, ::-1], atol=1e-12)


def test_rows_of_t_are_the_remaining_actuators(ocmb, uw):
    c = ocmb.Controller(uw, faults=["strut2-actuator:torque"], task_rows="rx,ry")
    assert c.active_joints == [f"strut{i}-actuator" for i in (1, 3, 4, 5, 6)]
    assert c.faults == ["strut2-actuator:torque"]
    assert c.evaluate().T.shape[0] == 5
    assert (c.length_unit, c.angle_unit) == ("in", "deg")


def test_poses_accept_numpy_arrays(ocmb, uw):
    c = ocmb.Controller(uw)
    np.testing.assert_array_equal(c.cycle(np.array(HOME), np.zeros(3)), c.cycle(list(HOME), [0, 0, 0]))


def test_controller_rejects_bad_input(ocmb, uw):
    with pytest.raises(ocmb.InputError, match=r"^ocmb\.Controller: error: 'rw' is not a task coordinate|task_rows: 'rw'"):
        ocmb.Controller(uw, task_rows=["rw"])
    with pytest.raises(ocmb.InputError, match=r"^ocmb\.Controller: error: fault 'strut7-top'"):
        ocmb.Controller(uw, faults=["strut7-top"])
    c = ocmb.Controller(uw)
    with pytest.raises(ocmb.InputError, match="position takes 3 numbers, not 2"):
        c.set_pose((0, 0), (0, 0, 0))
    with pytest.raises(ocmb.InputError, match="rpy must be finite"):
        c.set_pose(HOME, (0, float("nan"), 0))
    with pytest.raises(TypeError):
        c.set_pose(HOME, ("a", 0, 0))
    with pytest.raises(ocmb.InputError, match="is not a hexapod"):
        ocmb.Controller(ocmb.load("mechanisms/planar_five_bar.yaml")).set_pose((0, 0, 0), (0, 0, 0))
    with pytest.raises(TypeError):
        ocmb.Controller(uw, task=["rx"])


def test_status_is_the_verdict_of_analyze_with_the_stroke(ocmb, uw):
    c = ocmb.Controller(uw, faults=[])
    c.set_pose(HOME, (0, 0, 0))
    m = c.evaluate()
    assert (m.status, m.within_stroke) == ("tolerated", True)
    c.set_pose((0.0, 0.0, HOME[2] + 1.0), (0, 0, 0))  # 1 in up: every strut past its ±0.025 in stroke
    m = c.evaluate()
    assert (m.status, m.within_stroke) == ("not_tolerated", False)
    assert m.dof == 6  # the kinematics alone are fine: the stroke decides
