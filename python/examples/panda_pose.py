"""A Panda loaded from URDF follows a 6-D pose (its hand moves 10 cm to and fro along y,
keeping its orientation) with a Newmark-beta PredictiveIK, as examples/04_urdf_pose_ik.cpp.
Usage: panda_pose.py [path/to/panda.urdf]"""
import math, os, sys
import numpy as np
import predik

here = os.path.dirname(os.path.abspath(__file__))
urdf = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "data", "robots", "panda.urdf")
robot = predik.Robot.from_urdf(urdf)
q0 = 0.5 * (robot.position_lower + robot.position_upper)  # mid-range posture
start = robot.kinematics("panda_hand", q0, order=0)
target = lambda t: (start["p"] + [0, 0.1 * math.sin(t), 0], start["R"], np.array([0, 0, 0, 0, 0.1 * math.cos(t), 0]))
ik = predik.PredictiveIK(robot, [predik.Task("panda_hand", "pose", target, gain=10.0, weight=1000.0)],
                         method="newmark", dt=0.005, velocity_weight=1e-3, acceleration_weight=1e-4, q0=q0)
worst = 0.0
for k in range(400):
    result = ik.step()
    if result.status != "optimal":
        sys.exit(f"step {k} failed: {result.status}")
    if k >= 200:
        worst = max(worst, float(np.linalg.norm(ik.task_error(0))))
print(f"pose error over the second second: at most {worst:.3g} (m and rad)")
sys.exit(0 if worst < 1e-3 else 1)
