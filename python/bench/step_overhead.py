"""What Python adds to one IK step, and the cost of Robot.kinematics per call.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/step_overhead.py

The planar 4-DoF arm of `predik planar4` (from a URDF), Newmark-beta, one
position task on sampled arrays (no Python code inside the step): N steps in
the C++ loop of ik.run(N) against N calls of ik.step() from Python; then the
same with the target as a Python callable; then robot.kinematics() at orders
0 and 2 on the arm and on the Panda. Medians of 7 repetitions, in us.
"""
import math
import pathlib
import statistics
import time

import numpy as np

import predik

ROOT = pathlib.Path(__file__).resolve().parents[2]
JOINT = ('<joint name="joint{i}" type="continuous"><parent link="{parent}"/><child link="link{i}"/>'
         '<origin xyz="{x} 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="0.5"/></joint>')
URDF = ('<robot name="planar4"><link name="base"/><link name="link1"/><link name="link2"/><link name="link3"/>'
        '<link name="link4"/><link name="tip"/>{joints}<joint name="tip_joint" type="fixed"><parent link="link4"/>'
        '<child link="tip"/><origin xyz="1 0 0"/></joint></robot>')


def median_us(f, n, repeat=7):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f(n)
        times.append((time.perf_counter() - t0) / n)
    return 1e6 * statistics.median(times)


def main():
    joints = "".join(JOINT.format(i=i, parent="base" if i == 1 else f"link{i - 1}", x=0 if i == 1 else 1)
                     for i in range(1, 5))
    robot = predik.Robot.from_urdf_string(URDF.format(joints=joints))
    q0 = np.radians([20.0, -10.0, -70.0, 120.0])
    p0 = robot.kinematics("tip", q0, order=0)["p"]
    times = np.arange(0, 4.001, 0.005)
    positions = p0 + np.outer(np.sin(times), [0.3, -0.2, 0.0])
    sampled = predik.Task("tip", "position", times=times, positions=positions, axes="xy")

    def target(t):
        return p0 + math.sin(t) * np.array([0.3, -0.2, 0.0]), None, None

    callable_task = predik.Task("tip", "position", target, axes="xy")

    def make(task):
        return predik.PredictiveIK(robot, [task], method="newmark", dt=0.005, q0=q0)

    def in_cpp(n):
        make(sampled).run(n)

    def from_python(n):
        ik = make(sampled)
        for _ in range(n):
            ik.step()

    def with_callable(n):
        ik = make(callable_task)
        for _ in range(n):
            ik.step()

    n = 400
    cpp, py, cb = median_us(in_cpp, n), median_us(from_python, n), median_us(with_callable, n)
    print(f"IK step, C++ loop (run):          {cpp:8.2f} us")
    print(f"IK step, step() from Python:      {py:8.2f} us  (+{py - cpp:.2f} us)")
    print(f"IK step, Python callable target:  {cb:8.2f} us  (+{cb - cpp:.2f} us)")
    panda = predik.Robot.from_urdf(str(ROOT / "data/robots/panda.urdf"))
    for name, r, frame in (("planar4", robot, "tip"), ("panda", panda, "panda_hand")):
        q = np.zeros(r.nv)
        for order in (0, 2):
            us = median_us(lambda k: [r.kinematics(frame, q, q, q, order=order) for _ in range(k)], 2000)
            print(f"kinematics {name:8s} order {order}:      {us:8.2f} us")


if __name__ == "__main__":
    main()
