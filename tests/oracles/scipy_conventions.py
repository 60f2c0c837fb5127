"""`hypercam conventions` against scipy's rotations and numpy, an oracle outside the demo (issue 22).

For each state (every lesson's key states, then a sample of random cameras), `hypercam
conventions STATE` gives every system's entry and `hypercam inspect STATE` the lecture's q and
eye. Then, for every system:
  1. its matrix is B·R·C (or its transpose, world-to-camera), computed here with numpy from the
     entry's basis and camera axes and scipy's matrix of the lecture's q;
  2. its quaternion, read by scipy in the system's component order, is that matrix (JPL's and
     MATLAB's frame reading: its transpose); scipy's own entry is read as printed;
  3. its Euler angles, given to scipy's from_euler (upper-case axes for intrinsic, lower-case for
     extrinsic: scipy's own convention), rebuild the camera-to-world rotation;
  4. a camera's translation puts the camera centre at B·eye.

Usage: python3 scipy_conventions.py PATH/TO/hypercam [SAMPLES]. Prints one line per system
with the number of states checked, and exits 1 on the first disagreement, naming it.
"""

import sys

import numpy as np
from scipy.spatial.transform import Rotation

import states as states_mod

HYPERCAM = sys.argv[1]
SAMPLES = int(sys.argv[2]) if len(sys.argv) > 2 else 40
TOL = 1e-9


def run(*args):
    return states_mod.run(HYPERCAM, *args)


def states():
    return states_mod.states(HYPERCAM, SAMPLES, 22)


def xyzw(entry):
    q = entry["quat"]
    return np.array(q if entry["quat_order"] == "xyzw" else [q[1], q[2], q[3], q[0]])


def fail(state, entry, what):
    print(f"{entry['name']}: {what} (state '{state}')")
    sys.exit(1)


def check(state, counts):
    report = run("inspect", state)
    w, x, y, z = report["q"]
    r = Rotation.from_quat([x, y, z, w]).as_matrix()
    eye = np.array(report["eye"])
    for entry in run("conventions", state)["conventions"]:
        b, c = np.array(entry["basis"]), np.array(entry["camera_axes"])
        m = b @ r @ c
        stored = m if entry["direction"] == "camera_to_world" else m.T
        matrix = np.array(entry["matrix"])
        if not np.allclose(matrix, stored, atol=TOL, rtol=0):
            fail(state, entry, f"matrix {matrix.tolist()} is not B·R·C {stored.tolist()}")
        if entry["name"] == "scipy":
            # scipy's own reading of the numbers as printed (as_quat's order), no reordering.
            raw = Rotation.from_quat(entry["quat"]).as_matrix()
            if not np.allclose(raw, matrix, atol=TOL, rtol=0):
                fail(state, entry, "scipy's from_quat(quat) is not the matrix")
        read = Rotation.from_quat(xyzw(entry)).as_matrix()
        transposed = entry["name"] in ("jpl", "matlab_frame")
        if not np.allclose(read.T if transposed else read, matrix, atol=TOL, rtol=0):
            fail(state, entry, f"scipy reads quat {entry['quat']} ({entry['quat_order']}) as {read.tolist()}")
        if entry["euler"] is not None:
            e = entry["euler"]
            seq = e["order"].upper() if e["intrinsic"] else e["order"].lower()
            # A system's own angle is the right-hand one times its sign (Unreal's roll and pitch).
            rebuilt = Rotation.from_euler(seq, np.array(e["signs"]) * e["deg"], degrees=True).as_matrix()
            if not np.allclose(rebuilt, m, atol=1e-8, rtol=0):
                fail(state, entry, f"scipy's from_euler('{seq}', {e['deg']}) is not the rotation")
        if entry["kind"] == "camera":
            t = np.array(entry["translation"])
            centre = t if entry["direction"] == "camera_to_world" else -(matrix.T @ t)
            if not np.allclose(centre, b @ eye, atol=1e-9 * (1 + np.linalg.norm(eye)), rtol=0):
                fail(state, entry, f"the camera centre {centre.tolist()} is not B·eye {(b @ eye).tolist()}")
        elif entry["translation"] is not None:
            fail(state, entry, "a rotation system has no translation")
        counts[entry["name"]] = counts.get(entry["name"], 0) + 1


def main():
    counts = {}
    for state in states():
        check(state, counts)
    for name, n in counts.items():
        print(f"{name}: {n} states agree")


main()
