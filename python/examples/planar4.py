"""The paper's planar 4-DoF experiment from Python: the four methods track the same
Bezier curve; the figure shows the tracking error and joint 3's acceleration.
Usage: planar4.py [OUT.png]"""
import math, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import predik

joint = '<joint name="j{i}" type="continuous"><parent link="l{p}"/><child link="l{i}"/><origin xyz="{x} 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="0.5"/></joint>'
urdf = ('<robot name="planar4"><link name="l0"/>' + "".join(f'<link name="l{i}"/>' + joint.format(i=i, p=i - 1, x=min(i - 1, 1)) for i in range(1, 5))
        + '<link name="tip"/><joint name="t" type="fixed"><parent link="l4"/><child link="tip"/><origin xyz="1 0 0"/></joint></robot>')
robot = predik.Robot.from_urdf_string(urdf, "planar4.urdf")
q0 = np.radians([20.0, -10.0, -70.0, 120.0])
r0 = robot.kinematics("tip", q0, order=0)["p"][:2]
r1, r2 = r0 + [1.5, 0.6], r0 - [1.0, 2.0]
bezier = lambda t: ((4 - t) ** 2 * r0 + 2 * t * (4 - t) * r1 + t * t * r2) / 16 if t < 4 else r2
velocity = lambda t: (-2 * (4 - t) * r0 + 2 * (4 - 2 * t) * r1 + 2 * t * r2) / 16 if t < 4 else np.zeros(2)
target = lambda t: (np.append(bezier(t), 0.0), None, np.array([0, 0, 0, *velocity(t), 0]))
fig, (ax_e, ax_a) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
for method in ["standard", "explicit", "newmark", "bspline"]:
    task = predik.Task("tip", "position", target, gain=10.0, weight=1000.0, axes="xy")
    ik = predik.PredictiveIK(robot, [task], method=method, dt=0.005, velocity_weight=1e-3,
                             acceleration_weight=0.0 if method == "standard" else 1e-4,
                             jacobian="frozen" if method == "explicit" else "second_order", q0=q0)
    run = ik.run(800)
    assert run["status"] == "optimal", (method, run["status"])
    error = [np.linalg.norm(bezier(t) - robot.kinematics("tip", q, order=0)["p"][:2]) for t, q in zip(run["t"], run["q"])]
    ax_e.semilogy(run["t"], error, label=method)
    ax_a.plot(run["t"], run["ddq"][:, 2], label=method)
    print(f"{method:9s} max |e| for t >= 2 s: {max(e for t, e in zip(run['t'], error) if t >= 2):.3g} m")
ax_e.set_ylabel("|e| (m)"), ax_a.set_ylabel("joint 3 acceleration (rad/s^2)"), ax_a.set_xlabel("t (s)"), ax_e.legend()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "planar4.png", dpi=100)
