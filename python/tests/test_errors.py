"""Bad input raises the right Python exception with a one-line message that names the problem."""
import numpy as np
import pytest

import predik
from test_ik import Q0, planar_robot


def test_missing_file():
    with pytest.raises(FileNotFoundError, match=r"^cannot open URDF file 'no/such\.urdf'$"):
        predik.Robot.from_urdf("no/such.urdf")
    with pytest.raises(FileNotFoundError, match=r"cannot open target CSV 'no/such\.csv'"):
        predik.retarget(planar_robot(), "no/such.csv")


def test_malformed_urdf_names_the_line():
    with pytest.raises(ValueError, match=r"^bad\.urdf:3: joint 'j': unknown joint type 'spiral'"):
        predik.Robot.from_urdf_string(
            '<robot name="r">\n<link name="a"/><link name="b"/>\n'
            '<joint name="j" type="spiral"><parent link="a"/><child link="b"/></joint>\n</robot>', "bad.urdf")
    with pytest.raises(ValueError, match="malformed XML"):
        predik.Robot.from_urdf_string("<robot", "x.urdf")


def test_unknown_frame(panda):
    with pytest.raises(ValueError, match=r"^unknown frame 'hand' in .*panda\.urdf \(the frames are its 13 links"):
        panda.kinematics("hand", np.zeros(panda.nv))
    with pytest.raises(ValueError, match=r"unknown frame 'nowhere'"):
        predik.PredictiveIK(panda, [predik.Task("nowhere", "position", (np.zeros(3),))])


def test_state_shapes_and_values(panda):
    with pytest.raises(ValueError, match=r"^q has 3 values, the robot has 8 coordinates \(panda_joint1,"):
        panda.kinematics("panda_hand", np.zeros(3))
    with pytest.raises(ValueError, match=r"^dq: expected a 1-D array of 8 values, got shape \(2, 4\)$"):
        panda.kinematics("panda_hand", np.zeros(8), np.zeros((2, 4)))
    q = np.zeros(8)
    q[2] = np.nan
    with pytest.raises(ValueError, match=r"^q\[2\] = nan is not finite$"):
        panda.kinematics("panda_hand", q)
    with pytest.raises(ValueError, match=r"^ddq\[0\] = 2e\+06 is out of range"):
        panda.kinematics("panda_hand", np.zeros(8), None, np.full(8, 2e6))
    with pytest.raises(ValueError, match=r"^order 5 is out of range \[0, 4\]$"):
        panda.kinematics("panda_hand", np.zeros(8), order=5)
    with pytest.raises(ValueError, match=r"^q: expected an array of numbers, got None$"):
        panda.kinematics("panda_hand", None)


def test_ik_settings():
    robot = planar_robot()
    task = predik.Task("tip", "position", (np.zeros(3),), axes="xy")
    with pytest.raises(ValueError, match=r"unknown method 'rk4' \(expected standard, explicit, newmark or bspline\)"):
        predik.PredictiveIK(robot, [task], method="rk4")
    with pytest.raises(ValueError, match=r"^velocity_weight has 3 values, expected 4 \(one per coordinate\)"):
        predik.PredictiveIK(robot, [task], velocity_weight=[1, 2, 3])
    with pytest.raises(ValueError, match=r"^acceleration_weight\[0\]: must be finite and >= 0$"):
        predik.PredictiveIK(robot, [task], acceleration_weight=-1.0)
    with pytest.raises(ValueError, match=r"exceeds the spline span"):
        predik.PredictiveIK(robot, [task], method="bspline", knot_spacing=0.001)
    with pytest.raises(ValueError, match=r"^tasks: no task$"):
        predik.PredictiveIK(robot, [])
    with pytest.raises(ValueError, match=r"unknown task kind 'twist'"):
        predik.Task("tip", "twist", (np.zeros(3),))
    with pytest.raises(ValueError, match=r"axes 'xw': expected letters of 'xyz'"):
        predik.Task("tip", "position", (np.zeros(3),), axes="xw")
    with pytest.raises(ValueError, match=r"^positions has shape \(2, 2\), expected \(2, 3\), one row per time$"):
        predik.Task("tip", "position", times=[0, 1], positions=np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"^times\[1\] is not after times\[0\]$"):
        predik.Task("tip", "position", times=[0, 0], positions=np.zeros((2, 3)))
    ik = predik.PredictiveIK(robot, [task], q0=Q0)
    with pytest.raises(ValueError, match=r"^q has 2 values, the robot has 4 coordinates \(joint1,joint2,joint3,joint4\)$"):
        ik.reset(0.0, [0.0, 0.0])


def test_bad_target_callable():
    robot = planar_robot()
    bad = predik.Task("tip", "position", lambda t: np.zeros(3), axes="xy")  # not a tuple
    ik = predik.PredictiveIK(robot, [bad], q0=Q0)
    with pytest.raises(ValueError, match=r"^task 0 \(frame 'tip'\) target\(t\): the target must be \(position, "):
        ik.step()
    short = predik.Task("tip", "position", lambda t: (np.zeros(2),), axes="xy")
    with pytest.raises(ValueError, match=r"target\(t\) position has 2 values, expected 3"):
        predik.PredictiveIK(robot, [short], q0=Q0).step()

    def raises(t):
        raise ZeroDivisionError("from the target")

    ik = predik.PredictiveIK(robot, [predik.Task("tip", "position", raises, axes="xy")], q0=Q0)
    with pytest.raises(ZeroDivisionError, match="from the target"):
        ik.step()
    assert ik.t == 0.0  # the state did not move


def test_retarget_arguments():
    robot = planar_robot()
    with pytest.raises(ValueError, match=r"unknown method 'rk4' \(expected standard, newmark or bspline\)"):
        predik.retarget(robot, np.zeros((2, 8)), frames=["tip"], method="rk4")
    with pytest.raises(ValueError, match=r"^dt 2: must be in \[1e-06, 1\] s$"):
        predik.retarget(robot, np.zeros((2, 8)), frames=["tip"], dt=2.0)
    with pytest.raises(ValueError, match=r"^targets has shape \(2, 8\), expected \(samples, 15\)"):
        predik.retarget(robot, np.zeros((2, 8)), frames=["tip", "link2"])
    with pytest.raises(ValueError, match=r"targets given as an array need frames"):
        predik.retarget(robot, np.zeros((2, 8)))
