"""solve_qp: known optima, statuses, and the messages of `predik qp` for invalid input."""
import json
import math
import subprocess

import numpy as np
import pytest

import predik

SOLVERS = ["active-set", "slsqp"]


def load(root, name):
    d = json.loads((root / "tests/data/qp" / (name + ".json")).read_text())
    return d


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", ["HS21", "HS35", "HS118"])
def test_maros_meszaros_known_optimum(root, name, solver):
    d = load(root, name)
    l = [(-math.inf if v is None else v) for v in d["l"]]
    u = [(math.inf if v is None else v) for v in d["u"]]
    res = predik.solve_qp(np.array(d["P"]), d["q"], d["A"], l, u, r=d.get("r", 0.0), solver=solver)
    assert res["status"] == "optimal"
    assert res["solver"] == solver
    assert abs(res["objective"] - d["objective"]) <= d["objective_tolerance_rel"] * max(1.0, abs(d["objective"]))
    assert res["x"].shape == (len(d["q"]),) and res["iterations"] >= 0


def test_analytic_optimum():
    # minimize 1/2 |x|^2 - x1 - x2 s.t. x1 + x2 <= 1, x1 >= 0.7: x = (0.7, 0.3)
    res = predik.solve_qp(np.eye(2), [-1.0, -1.0], [[1.0, 1.0]], [-np.inf], [1.0], lb=[0.7, -np.inf])
    assert res["status"] == "optimal"
    np.testing.assert_allclose(res["x"], [0.7, 0.3], atol=1e-12)
    assert res["objective"] == pytest.approx(0.5 * (0.49 + 0.09) - 1.0, abs=1e-12)
    assert res["y_rows"].shape == (1,) and res["y_bounds"].shape == (2,)


def test_infeasible():
    res = predik.solve_qp(np.eye(2), [0.0, 0.0], [[1.0, 1.0]], [3.0], [np.inf], lb=[0, 0], ub=[1, 1])
    assert res["status"] == "infeasible"
    # SLSQP does not tell infeasibility apart; it reports a failure status too
    res = predik.solve_qp(np.eye(2), [0.0, 0.0], [[1.0, 1.0]], [3.0], [np.inf], lb=[0, 0], ub=[1, 1], solver="slsqp")
    assert res["status"] != "optimal"


def test_unconstrained_and_bounds_only():
    res = predik.solve_qp([[2.0]], [-2.0])
    assert res["status"] == "optimal" and res["x"][0] == pytest.approx(1.0)
    res = predik.solve_qp([[2.0]], [-2.0], lb=[-1.0], ub=[0.5])
    assert res["x"][0] == pytest.approx(0.5)


def cli_message(cli, tmp_path, P, q, A, l, u):
    f = tmp_path / "bad.json"
    f.write_text(json.dumps({"P": P, "q": q, "A": A, "l": l, "u": u}))
    r = subprocess.run([cli, "qp", str(f)], capture_output=True, text=True)
    assert r.returncode == 1
    return r.stderr.strip().split(f"qp: {f}: ", 1)[1]


@pytest.mark.parametrize(
    "P, q, l, u",
    [
        ([[1.0, 1.0], [2.0, 1.0]], [0.0, 0.0], [0.0], [1.0]),  # not symmetric
        ([[1.0, 0.0], [0.0, 1.0]], [0.0, 0.0], [2.0], [1.0]),  # l > u
        ([[1.0, 0.0], [0.0, -1.0]], [0.0, 0.0], [0.0], [1.0]),  # not convex
    ],
)
def test_invalid_problem_has_the_tool_message(cli, tmp_path, P, q, l, u):
    A = [[1.0, 1.0]]
    with pytest.raises(ValueError) as e:
        predik.solve_qp(P, q, A, l, u)
    assert str(e.value) == cli_message(cli, tmp_path, P, q, A, l, u)


def test_invalid_values():
    with pytest.raises(ValueError, match=r"^invalid problem: H is not symmetric: H\[0\]\[1\] = 1 but H\[1\]\[0\] = 2"):
        predik.solve_qp([[1.0, 1.0], [2.0, 1.0]], [0.0, 0.0])
    with pytest.raises(ValueError, match=r"^q\[1\]: not finite$"):
        predik.solve_qp(np.eye(2), [0.0, np.nan])
    with pytest.raises(ValueError, match=r"^P\[0\]\[1\]: not finite$"):
        predik.solve_qp([[1.0, np.inf], [np.inf, 1.0]], [0.0, 0.0])
    with pytest.raises(ValueError, match=r"^row 0: l = 2.000000 > u = 1.000000$"):
        predik.solve_qp(np.eye(2), [0.0, 0.0], [[1.0, 1.0]], [2.0], [1.0])
    with pytest.raises(ValueError, match=r"^invalid problem: row 0: a bound is NaN"):
        predik.solve_qp(np.eye(2), [0.0, 0.0], [[1.0, 1.0]], [np.nan], [1.0])
    with pytest.raises(ValueError, match=r"lb = 2 > ub = 1"):
        predik.solve_qp(np.eye(1), [0.0], lb=[2.0], ub=[1.0])
    with pytest.raises(ValueError, match="not positive semi-definite"):
        predik.solve_qp(-np.eye(2), [0.0, 0.0])


def test_nonconvex_without_the_check_is_a_status():
    res = predik.solve_qp(-np.eye(2), [1.0, 0.0], check=False)
    assert res["status"] == "unbounded_or_nonconvex"


def test_wrong_shapes_name_the_argument():
    with pytest.raises(ValueError, match=r"^P: expected a square 2-D array \(n x n\), got shape \(2, 3\)$"):
        predik.solve_qp(np.zeros((2, 3)), [0, 0])
    with pytest.raises(ValueError, match=r"^q has 3 values, P is 2 x 2$"):
        predik.solve_qp(np.eye(2), [0, 0, 0])
    with pytest.raises(ValueError, match=r"^A has 3 columns, P is 2 x 2$"):
        predik.solve_qp(np.eye(2), [0, 0], np.ones((1, 3)), [0], [1])
    with pytest.raises(ValueError, match=r"^u has 2 values, A has 1 rows$"):
        predik.solve_qp(np.eye(2), [0, 0], np.ones((1, 2)), [0], [1, 2])
    with pytest.raises(ValueError, match=r"^lb has 1 values, P is 2 x 2$"):
        predik.solve_qp(np.eye(2), [0, 0], lb=[0])
    with pytest.raises(ValueError, match=r"^l given without A$"):
        predik.solve_qp(np.eye(2), [0, 0], l=[0])
    with pytest.raises(ValueError, match=r"^q: expected an array of numbers, got str$"):
        predik.solve_qp(np.eye(2), "ab")
    with pytest.raises(ValueError, match=r"unknown solver 'qr' \(expected active-set or slsqp\)"):
        predik.solve_qp(np.eye(1), [0.0], solver="qr")


def test_any_memory_order_gives_the_same_answer():
    rng = np.random.default_rng(3)
    M = rng.normal(size=(5, 5))
    P = M @ M.T + np.eye(5)
    q = rng.normal(size=5)
    A = rng.normal(size=(3, 5))
    a = predik.solve_qp(P, q, A, -np.ones(3), np.ones(3))
    b = predik.solve_qp(np.asfortranarray(P), q[::-1][::-1], np.asfortranarray(A), -np.ones(3), np.ones(3))
    np.testing.assert_array_equal(a["x"], b["x"])
    assert a["status"] == "optimal"
