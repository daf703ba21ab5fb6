"""No leak and no reference cycle over 10^4 IK steps (tracemalloc and gc counts)."""
import gc
import sys
import tracemalloc
import weakref

import numpy as np

import predik
from test_ik import Q0, Bezier, planar_robot


class Target:
    """A callable target that can be weakly referenced, to see it freed."""

    def __init__(self, ref):
        self.ref = ref

    def __call__(self, t):
        return self.ref(t)


def test_ten_thousand_steps_leak_nothing():
    robot = planar_robot()
    target = Target(Bezier(robot.kinematics("tip", Q0, order=0)["p"][:2]))
    alive = weakref.ref(target)
    base_refs = sys.getrefcount(target)
    ik = predik.PredictiveIK(robot, [predik.Task("tip", "position", target, axes="xy")], method="standard",
                             dt=0.005, q0=Q0)
    for _ in range(500):  # warm up caches and allocators
        ik.step()
    gc.collect()
    objects = len(gc.get_objects())
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    for k in range(10_000):
        r = ik.step()
        assert r.advanced
        if k % 1000 == 999:
            ik.reset(0.0, Q0)
            ik.run(10)
            robot.kinematics("tip", ik.q, ik.dq, order=2)
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(s.size_diff for s in after.compare_to(before, "filename"))
    assert grown < 64 * 1024, f"{grown} bytes more after 10^4 steps"
    gc.collect()
    assert len(gc.get_objects()) - objects < 100
    # the IK holds the target once (its std::function); deleting the IK frees it without the cycle collector
    del ik, r
    assert sys.getrefcount(target) == base_refs
    del target
    assert alive() is None


def test_robot_outlives_its_python_name():
    """The IK keeps the robot alive (it holds the C++ model by reference)."""
    robot = planar_robot()
    ik = predik.PredictiveIK(robot, [predik.Task("tip", "position", (np.array([2.0, 1.0, 0.0]),), axes="xy")], q0=Q0)
    alive = weakref.ref(robot)
    del robot
    gc.collect()
    assert ik.step().advanced
    assert alive() is not None
    del ik
    gc.collect()
    assert alive() is None
