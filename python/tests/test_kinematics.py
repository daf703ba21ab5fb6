"""Robot.kinematics against finite differences and against `predik kinematics`."""
import json
import subprocess

import numpy as np
import pytest

import predik


def rotation_log(R):
    """Rotation vector of R (angle below pi)."""
    c = np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)
    angle = np.arccos(c)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2.0
    return w if angle < 1e-12 else w * angle / np.sin(angle)


def test_robot_properties(panda):
    assert panda.nv == len(panda.joint_names) == 8  # the second finger mimics the first
    assert "panda_hand" in panda.frames and "panda_link0" in panda.frames
    for key in ("position_lower", "position_upper", "velocity", "acceleration"):
        assert panda.limits[key].shape == (panda.nv,)
    assert np.all(panda.position_lower <= panda.position_upper)
    assert np.all(np.isinf(panda.acceleration_limit))  # URDF has no acceleration limits
    np.testing.assert_array_equal(panda.velocity_limit, panda.limits["velocity"])


@pytest.fixture(scope="module")
def state(panda):
    rng = np.random.default_rng(7)
    lo, hi = panda.position_lower, panda.position_upper
    q = lo + (hi - lo) * rng.uniform(0.2, 0.8, panda.nv)
    return q, rng.normal(size=panda.nv), rng.normal(size=panda.nv)


def test_jacobian_is_the_derivative_of_the_pose(panda, state):
    q, _, _ = state
    J = panda.kinematics("panda_hand", q, order=0)["jacobians"][0]
    assert J.shape == (6, panda.nv)
    h = 1e-6
    for i in range(panda.nv):
        e = np.zeros(panda.nv)
        e[i] = h
        a, b = panda.kinematics("panda_hand", q + e, order=0), panda.kinematics("panda_hand", q - e, order=0)
        angular = rotation_log(a["R"] @ b["R"].T) / (2 * h)  # world-aligned angular velocity
        linear = (a["p"] - b["p"]) / (2 * h)
        np.testing.assert_allclose(J[:3, i], angular, atol=1e-8)
        np.testing.assert_allclose(J[3:, i], linear, atol=1e-8)


def test_jacobian_derivatives_along_a_path(panda, state):
    """J-dot and J-ddot are time derivatives of J along q(t) = q + dq t + ddq t^2 / 2."""
    q, dq, ddq = state

    def at(t):
        return panda.kinematics("panda_hand", q + dq * t + ddq * t * t / 2, dq + ddq * t, ddq, order=2)["jacobians"]

    J0, Jd, Jdd = at(0.0)
    h = 1e-5
    plus, minus = at(h), at(-h)
    np.testing.assert_allclose((plus[0] - minus[0]) / (2 * h), Jd, atol=1e-7)
    np.testing.assert_allclose((plus[1] - minus[1]) / (2 * h), Jdd, atol=1e-6)
    # and J dq is the frame velocity: the pose moves that way
    pa = panda.kinematics("panda_hand", q + dq * h, order=0)["p"]
    pb = panda.kinematics("panda_hand", q - dq * h, order=0)["p"]
    np.testing.assert_allclose((J0 @ dq)[3:], (pa - pb) / (2 * h), atol=1e-7)


def test_same_numbers_as_the_tool(panda, root, cli, state):
    q, dq, ddq = state
    text = lambda v: ",".join(repr(float(x)) for x in v)  # noqa: E731
    out = subprocess.run(
        [cli, "kinematics", "--urdf", str(root / "data/robots/panda.urdf"), "--frame", "panda_link7",
         "--q", text(q), "--dq", text(dq), "--ddq", text(ddq), "--dddq", text(-dq), "--order", "3"],
        check=True, capture_output=True, text=True).stdout
    ref = json.loads(out)
    got = panda.kinematics("panda_link7", q, dq, ddq, -dq, order=3)
    assert ref["joints"] == panda.joint_names and ref["order"] == 3 and got["frame"] == "panda_link7"
    np.testing.assert_allclose(got["p"], ref["position"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(got["R"], ref["rotation"], rtol=0, atol=1e-12)
    assert len(got["jacobians"]) == 4
    for mine, theirs in zip(got["jacobians"], ref["jacobians"]):
        np.testing.assert_allclose(mine, theirs, rtol=1e-12, atol=1e-12)


def test_any_memory_order(panda, state):
    q, dq, _ = state
    strided = np.zeros((panda.nv, 2))
    strided[:, 0] = q
    a = panda.kinematics("panda_hand", strided[:, 0], dq, order=1)
    b = panda.kinematics("panda_hand", list(q), np.asfortranarray(dq), order=1)
    for x, y in zip(a["jacobians"], b["jacobians"]):
        np.testing.assert_array_equal(x, y)
    assert a["jacobians"][0].flags.writeable


def test_from_urdf_string(root):
    xml = (root / "data/robots/panda.urdf").read_text()
    robot = predik.Robot.from_urdf_string(xml)
    assert robot.nv == 8 and robot.source == "<string>"
