"""predik.retarget: an array of targets, the same motion as a CSV file, and the BVH route."""
import numpy as np
import pytest

import predik


@pytest.fixture(scope="module")
def humanoid(root):
    return predik.Robot.from_urdf(str(root / "data/robots/hrp4_upper.urdf"))


def hand_motion(robot):
    """0.5 s of both hands moving 2 cm up and back at 100 Hz, from a mid-range posture."""
    q0 = np.where(np.isfinite(robot.position_lower) & np.isfinite(robot.position_upper),
                  0.5 * (robot.position_lower + robot.position_upper), 0.0)
    t = np.arange(51) * 0.01
    columns = [t]
    for frame in ("l_hand", "r_hand"):
        k = robot.kinematics(frame, q0, order=0)
        R = k["R"]
        w = np.sqrt(max(1e-12, 1 + np.trace(R))) / 2  # quaternion of R (w far from 0 here)
        quat = [w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w)]
        for i in range(3):
            columns.append(k["p"][i] + (0.02 * np.sin(np.pi * t / 0.5) if i == 2 else 0 * t))
        for c in quat:
            columns.append(np.full_like(t, c))
    return np.column_stack(columns)


def test_array_targets(humanoid):
    targets = hand_motion(humanoid)
    out = predik.retarget(humanoid, targets, frames=["l_hand", "r_hand"], method="newmark", pre_roll=0.5)
    n = humanoid.nv
    assert out["joint_names"] == humanoid.joint_names and out["frames"] == ["l_hand", "r_hand"]
    assert out["q"].shape == out["dq"].shape == out["ddq"].shape == (101, n)  # 0.5 s at dt = 0.005, and t0
    np.testing.assert_allclose(out["t"], np.arange(101) * 0.005, atol=1e-12)
    assert out["position_error"].shape == (101, 2)
    m = out["metrics"]
    assert out["failed_steps"] == 0 and m["failed_steps"] == 0 and m["limit_violations"] == 0
    assert [f["name"] for f in m["frames"]] == ["l_hand", "r_hand"]
    assert max(f["position_max"] for f in m["frames"]) < 0.01  # the hands follow within 1 cm
    # the metrics are those of the trajectory: peak velocity and acceleration by differences
    assert m["velocity_peak"] == pytest.approx(np.abs(out["dq"]).max())
    acc = np.diff(out["dq"], axis=0) / 0.005
    assert m["acceleration_peak"] == pytest.approx(np.abs(acc).max())


def test_csv_file_gives_the_same_run(humanoid, tmp_path):
    targets = hand_motion(humanoid)
    header = "t," + ",".join(f"{f}.{s}" for f in ("l_hand", "r_hand") for s in ("px", "py", "pz", "qw", "qx", "qy", "qz"))
    path = tmp_path / "hands.csv"
    np.savetxt(path, targets, delimiter=",", header=header, comments="", fmt="%.17g")
    a = predik.retarget(humanoid, targets, frames=["l_hand", "r_hand"], method="bspline", pre_roll=0.2)
    b = predik.retarget(humanoid.source, str(path), method="bspline", pre_roll=0.2)
    np.testing.assert_array_equal(a["q"], b["q"])
    np.testing.assert_array_equal(a["ddq"], b["ddq"])


def test_bvh_route(root):
    robot = predik.Robot.from_urdf(str(root / "data/robots/jvrc1.urdf"))
    out = predik.retarget(robot, bvh=str(root / "data/motions/upper_body_reach.bvh"),
                          map=str(root / "data/robots/jvrc1.map.json"), dt=0.01, pre_roll=0.3, method="standard")
    assert out["q"].shape[1] == robot.nv and out["q"].shape[0] > 100
    assert out["failed_steps"] == 0 and out["metrics"]["limit_violations"] == 0
    assert len(out["frames"]) >= 2
