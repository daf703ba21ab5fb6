"""PredictiveIK from Python: the planar experiment of `predik planar4` reproduced
from a URDF of the same arm, the Panda pose example, sampled targets, run()."""
import math
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

import predik

PLANAR_URDF = """<robot name="planar4">
  <link name="base"/><link name="link1"/><link name="link2"/><link name="link3"/><link name="link4"/><link name="tip"/>
  {joints}
  <joint name="tip_joint" type="fixed"><parent link="link4"/><child link="tip"/><origin xyz="1 0 0"/></joint>
</robot>"""
JOINT = """<joint name="joint{i}" type="continuous"><parent link="{parent}"/><child link="link{i}"/>
  <origin xyz="{x} 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="0.5"/></joint>"""


def planar_robot():
    joints = "\n".join(JOINT.format(i=i, parent="base" if i == 1 else f"link{i - 1}", x=0 if i == 1 else 1)
                       for i in range(1, 5))
    return predik.Robot.from_urdf_string(PLANAR_URDF.format(joints=joints), "planar4.urdf")


class Bezier:
    """The reference of the planar experiment, in the operation order of include/predik/experiments/planar4.hpp."""

    T = 4.0

    def __init__(self, r0):
        self.r0, self.r1, self.r2 = r0, r0 + np.array([1.5, 0.6]), r0 - np.array([1.0, 2.0])

    def position(self, t):
        T = self.T
        if t >= T:
            return self.r2
        u = T - t
        return (u * u * self.r0 + 2 * t * u * self.r1 + t * t * self.r2) / (T * T)

    def velocity(self, t):
        T = self.T
        if t >= T:
            return np.zeros(2)
        return (-2 * (T - t) * self.r0 + 2 * (T - 2 * t) * self.r1 + 2 * t * self.r2) / (T * T)

    def __call__(self, t):
        p, v = self.position(t), self.velocity(t)
        return np.array([p[0], p[1], 0.0]), None, np.array([0.0, 0.0, 0.0, v[0], v[1], 0.0])


Q0 = np.array([20.0, -10.0, -70.0, 120.0]) * math.pi / 180.0


def planar_ik(robot, method, ref):
    return predik.PredictiveIK(
        robot, [predik.Task("tip", "position", ref, gain=10.0, weight=1000.0, axes="xy")], method=method, dt=0.005,
        velocity_weight=1e-3, acceleration_weight=0.0 if method == "standard" else 1e-4,
        jacobian="frozen" if method == "explicit" else "second_order", tolerance=1e-12, q0=Q0)


def csv_rows(robot, ref, result):
    rows = []
    for t, q, dq, ddq in zip(result["t"], result["q"], result["dq"], result["ddq"]):
        e = ref.position(t) - robot.kinematics("tip", q, order=0)["p"][:2]
        rows.append(",".join([f"{t:.3f}"] + [f"{x:.10g}" for x in (*e, *q, *dq, *ddq)]))
    return rows


@pytest.fixture(scope="module")
def planar_csv(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("planar4")
    subprocess.run([cli, "planar4", "--all", "--out", str(out)], check=True, capture_output=True)
    return out


@pytest.mark.parametrize("method", ["standard", "explicit", "newmark", "bspline"])
def test_planar_experiment_reproduces_the_tool_csv(planar_csv, method):
    robot = planar_robot()
    ref = Bezier(robot.kinematics("tip", Q0, order=0)["p"][:2])
    ik = planar_ik(robot, method, ref)
    steps = np.arange(1, 801)
    result = ik.run(steps * 0.005)
    assert result["status"] == "optimal" and result["failed_step"] == -1
    expected = (planar_csv / f"{method}.csv").read_text().splitlines()
    assert expected[0] == "t,ex,ey,q1,q2,q3,q4,dq1,dq2,dq3,dq4,ddq1,ddq2,ddq3,ddq4"
    got = csv_rows(robot, ref, result)
    assert len(got) == len(expected) - 1 == 800
    for k, (mine, theirs) in enumerate(zip(got, expected[1:])):
        a, b = mine.split(","), theirs.split(",")
        # t, q, dq, ddq: every printed digit
        assert a[0] == b[0] and a[3:] == b[3:], f"row {k}: {mine} vs {theirs}"
        # e = r(t) - p(q), a small difference of positions of about 1 m: the tree and the chain round the
        # tip position differently (a few 1e-16 m), which can move the last printed digit of e (1e-12) by
        # one unit; the 0.5e-12 margin covers the binary rounding of that decimal difference
        for x, y in zip(a[1:3], b[1:3]):
            assert abs(float(x) - float(y)) <= 1.5e-12, f"row {k}: e {x} vs {y}"


def test_step_returns_the_status_and_the_state():
    robot = planar_robot()
    ref = Bezier(robot.kinematics("tip", Q0, order=0)["p"][:2])
    ik = planar_ik(robot, "newmark", ref)
    r = ik.step()
    assert isinstance(r, predik.StepResult)
    assert r.status == "optimal" and r.advanced and r.iterations >= 0
    assert r.t == pytest.approx(0.005)
    np.testing.assert_array_equal(r.q, ik.q)
    np.testing.assert_array_equal(r.dq, ik.dq)
    assert np.all(np.abs(r.dq) <= 0.5 + 1e-9)
    assert ik.task_error(0).shape == (6,)
    qp = ik.problem()
    assert qp["P"].shape == (ik.num_variables, ik.num_variables)
    # run(n) continues from the current state; run() with off-grid times is refused
    more = ik.run(3)
    np.testing.assert_allclose(more["t"], [0.01, 0.015, 0.02])
    with pytest.raises(ValueError, match=r"times\[0\] = 0.0213.*step grid"):
        ik.run([0.0213])
    ik.reset(0.0, Q0)
    assert ik.t == 0.0 and np.all(ik.dq == 0)


def test_sampled_target_follows_the_samples():
    """A pose task with sampled arrays, the target held still: the tip converges to it."""
    robot = planar_robot()
    start = robot.kinematics("tip", Q0, order=0)
    times = np.array([0.0, 1.0])
    goal = start["p"] + np.array([0.3, -0.2, 0.0])
    task = predik.Task("tip", "position", times=times, positions=np.array([start["p"], goal]), axes="xy")
    ik = predik.PredictiveIK(robot, [task], method="bspline", q0=Q0)
    out = ik.run(np.arange(1, 601) * 0.005)
    assert out["status"] == "optimal"
    p = robot.kinematics("tip", out["q"][-1], order=0)["p"]
    np.testing.assert_allclose(p[:2], goal[:2], atol=1e-4)


def test_constant_pose_target_and_scalar_weights(panda):
    q0 = 0.5 * (panda.position_lower + panda.position_upper)
    hand = panda.kinematics("panda_hand", q0, order=0)
    goal = hand["p"] + np.array([0.0, 0.05, 0.0])
    ik = predik.PredictiveIK(panda, [predik.Task("panda_hand", "pose", (goal, hand["R"]))], method="standard",
                             velocity_weight=1e-3, acceleration_weight=0.0, posture_weight=1e-6, posture=q0, q0=q0)
    out = ik.run(300)
    assert out["status"] == "optimal"
    end = panda.kinematics("panda_hand", out["q"][-1], order=0)
    np.testing.assert_allclose(end["p"], goal, atol=1e-4)
    np.testing.assert_allclose(end["R"], hand["R"], atol=1e-4)
    assert np.all(out["q"] >= panda.position_lower - 1e-9) and np.all(out["q"] <= panda.position_upper + 1e-9)


def test_panda_pose_example(panda, root):
    """The Panda of examples/04_urdf_pose_ik.cpp, written in Python: the same pose error."""
    q0 = 0.5 * (panda.position_lower + panda.position_upper)
    start = panda.kinematics("panda_hand", q0, order=0)

    def target(t):
        p = start["p"].copy()
        p[1] += 0.1 * math.sin(t)
        return p, start["R"], np.array([0, 0, 0, 0, 0.1 * math.cos(t), 0])

    ik = predik.PredictiveIK(panda, [predik.Task("panda_hand", "pose", target, gain=10.0, weight=1000.0)],
                             method="newmark", dt=0.005, beta=0.5, gamma=11.0 / 12.0, velocity_weight=1e-3,
                             acceleration_weight=1e-4, q0=q0)
    worst = 0.0
    for k in range(400):
        assert ik.step().advanced
        if k >= 200:
            worst = max(worst, np.linalg.norm(ik.task_error(0)))
    assert worst < 1e-3
    example = pathlib.Path(os.environ.get("PREDIK_BUILD_ROOT", "")) / "examples" / "04_urdf_pose_ik"
    if not os.environ.get("PREDIK_BUILD_ROOT") or not example.exists():
        pytest.skip("examples/04_urdf_pose_ik is not built")
    out = subprocess.run([str(example), str(root / "data/robots/panda.urdf")], check=True, capture_output=True,
                         text=True).stdout
    printed = float(re.search(r"at most (\S+)", out).group(1))
    assert f"{worst:.3g}" == f"{printed:.3g}"
