"""The exercises' answers against scipy's rotations, an oracle outside the demo (issue 21).

For each rotation kind and each of the first SEEDS seeds, the givens come from
`hypercam inspect`; scipy computes the answer from them by its own conventions (its
`from_euler` with upper-case axes for intrinsic, lower-case for extrinsic; quaternions scalar
first on request). Then two things are checked:
  1. the demo's answer is scipy's rotation (up to the sign of q, where the kind allows it);
  2. scipy's answer, typed to 6 decimals, is marked right by `hypercam check` (exit 0).
The NDC kind is checked against numpy, with the lecture's pipeline written out here.

Usage: python3 scipy_exercises.py PATH/TO/hypercam [SEEDS]. Prints one line per kind and
exits 1 on the first disagreement, naming the state.
"""

import json
import subprocess
import sys

import numpy as np
from scipy.spatial.transform import Rotation, Slerp

HYPERCAM = sys.argv[1]
SEEDS = int(sys.argv[2]) if len(sys.argv) > 2 else 40


def run(*args):
    return subprocess.run([HYPERCAM, *args], capture_output=True, text=True)


def inspect(state):
    out = run("inspect", state)
    assert out.returncode == 0, f"{state}: {out.stderr}"
    return json.loads(out.stdout)["exercise"]


def numbers(answer):
    return np.array([float(x) for x in answer.split("=", 1)[1].split(",")])


def rot(wxyz):
    return Rotation.from_quat(np.asarray(wxyz, dtype=float), scalar_first=True)


def same_rotation(a, b, tol_deg=1e-6):
    return np.degrees((a * b.inv()).magnitude()) < tol_deg


def typed(field, xs):
    return field + "=" + ",".join(f"{x:.6f}" for x in xs)


def marked_right(state, answer):
    out = run("check", state, answer)
    return out.returncode == 0, out.stdout + out.stderr


def fail(state, why):
    print(f"scipy disagrees on {state}: {why}")
    sys.exit(1)


def euler_seq(g):
    """scipy's sequence: upper case intrinsic, lower case extrinsic (about the fixed axes)."""
    return g["order"].lower() if g.get("extrinsic") else g["order"].upper()


def scipy_answer(kind, g):
    """The right answer by scipy, as a Rotation, or the answer's numbers for the matrix."""
    if kind == "quat":
        return Rotation.from_euler(euler_seq(g), g["euler"], degrees=True)
    if kind in ("euler", "matrix"):
        return rot(g["q"])
    if kind == "axisangle":
        axis = np.array(g["axis"], dtype=float)
        return Rotation.from_rotvec(axis / np.linalg.norm(axis) * np.radians(g["angle"]))
    if kind == "product":
        # scipy's composition r1 * r2 applies r2 first: its quaternion is Hamilton's q1 q2.
        return rot(g["q1"]) * rot(g["q2"])
    if kind == "slerp":
        return Slerp([0.0, 1.0], Rotation.concatenate([rot(g["a"]), rot(g["b"])]))([g["t"]])[0]
    if kind == "reach":
        return rot(g["q"])
    raise ValueError(kind)


def check_rotation_kind(kind):
    checked = 0
    for seed in range(1, SEEDS + 1):
        state = f"ex={kind}&seed={seed}"
        e = inspect(state)
        g = e["givens"]
        if kind == "slerp" and g["way"] != "short":
            continue  # scipy's Slerp takes the short way only
        want = scipy_answer(kind, g)
        ours = numbers(e["answer"])
        if kind == "matrix":
            if not np.allclose(ours.reshape(3, 3), want.as_matrix(), atol=1e-12):
                fail(state, f"{e['answer']} is not {want.as_matrix().tolist()}")
            answer = typed("m", want.as_matrix().reshape(-1))
        elif kind == "euler":
            seq = g["order"].upper()
            if not same_rotation(Rotation.from_euler(seq, ours, degrees=True), want):
                fail(state, f"{e['answer']} is not the rotation {g['q']}")
            # scipy's own triple (warns at gimbal lock, where any split is right).
            with np.errstate(all="ignore"):
                import warnings

                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    answer = typed("euler", want.as_euler(seq, degrees=True))
        else:
            if not same_rotation(rot(ours), want):
                fail(state, f"{e['answer']} is not scipy's {want.as_quat(scalar_first=True).tolist()}")
            if kind == "product" and not np.allclose(ours, want.as_quat(scalar_first=True, canonical=False), atol=1e-12):
                fail(state, f"{e['answer']} has not the sign of q1 q2")
            answer = typed("q", want.as_quat(scalar_first=True, canonical=False))
        ok, why = marked_right(state, answer)
        if not ok:
            fail(state, f"scipy's answer {answer} is marked wrong: {why}")
        checked += 1
    print(f"{kind}: {checked} seeds agree with scipy {__import__('scipy').__version__}")


def check_ndc():
    for seed in range(1, SEEDS + 1):
        state = f"ex=ndc&seed={seed}"
        e = inspect(state)
        g = e["givens"]
        r = rot(g["q"]).as_matrix()
        eye = np.array(g["target"]) + r @ np.array([0.0, 0.0, g["dist"]])
        v = r.T @ (np.array(g["probe"]) - eye)
        f = 1.0 / np.tan(np.radians(g["fov"]) / 2.0)
        n, fa = g["near"], g["far"]
        proj = np.array(
            [
                [f / g["aspect"], 0, 0, 0],
                [0, f, 0, 0],
                [0, 0, (fa + n) / (n - fa), 2 * fa * n / (n - fa)],
                [0, 0, -1, 0],
            ]
        )
        c = proj @ np.append(v, 1.0)
        want = c[:3] / c[3]
        if not np.allclose(numbers(e["answer"]), want, atol=1e-12):
            fail(state, f"{e['answer']} is not numpy's {want.tolist()}")
        ok, why = marked_right(state, typed("ndc", want))
        if not ok:
            fail(state, f"numpy's answer is marked wrong: {why}")
    print(f"ndc: {SEEDS} seeds agree with numpy {np.__version__}")


for kind in ("reach", "quat", "euler", "matrix", "axisangle", "product", "slerp"):
    check_rotation_kind(kind)
check_ndc()
