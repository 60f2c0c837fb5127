"""`hypercam conventions --which QUAT MATRIX` on what the real libraries print (issue 22).

For random rotations, each library that installs here prints its own quaternion and matrix of
one rotation, as a student's code would (scipy's as_quat and as_matrix, transforms3d's
mat2quat and quat2mat, Blender's mathutils, three.js's Quaternion and Matrix4, JPL's formula
with numpy); the CLI must list that library's system among those that agree. A quaternion with
another rotation's matrix, and a matrix that is no rotation, must be answered "none".

Beside the quaternion, the Euler angles each library prints by default (transforms3d's
quat2euler, 'sxyz'; Blender's to_euler(), 'XYZ'; three.js's Euler, 'XYZ'; all radians) must
name that library; and a line of COLMAP's images.txt made by pycolmap (the world-to-camera
rotation of OpenCV's camera axes, its quaternion pycolmap's) must name scipy beside scipy's
quaternion of the lecture's camera.

Usage: python3 which.py PATH/TO/hypercam ROOT [COUNT]. Prints one line per library, and exits 1
on the first wrong answer.
"""

import json
import os
import subprocess
import sys

import numpy as np
from scipy.spatial.transform import Rotation
from transforms3d import quaternions

HYPERCAM, ROOT = sys.argv[1], sys.argv[2]
COUNT = int(sys.argv[3]) if len(sys.argv) > 3 else 20


def which(q, beside):
    if not isinstance(beside, str):
        beside = " ".join(map(repr, map(float, np.ravel(beside))))
    out = subprocess.run([HYPERCAM, "conventions", "--which", " ".join(map(repr, map(float, q))), beside], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def expect(library, system, q, beside, counts):
    answer = which(q, beside)
    if system not in answer["agree"]:
        print(f"{library}: {system} is not among {answer} for q={list(q)} beside {beside}")
        sys.exit(1)
    counts[library] = counts.get(library, 0) + 1


def colmap_line(r):
    """The images.txt line of the lecture's camera turned by r, as pycolmap stores it."""
    import pycolmap

    cam_from_world = pycolmap.Rotation3d(np.ascontiguousarray((r.as_matrix() @ np.diag([1.0, -1.0, -1.0])).T))
    x, y, z, w = map(float, cam_from_world.quat)
    return f"1 {w!r} {x!r} {y!r} {z!r} 0.5 -1.0 2.0 1 image.png"


def jpl_matrix(x, y, z, q4):
    q = np.array([x, y, z])
    cross = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return (2 * q4**2 - 1) * np.eye(3) - 2 * q4 * cross + 2 * np.outer(q, q)


def main():
    rotations = Rotation.random(COUNT, random_state=2022)
    counts = {}
    try:
        import mathutils
    except ImportError:
        mathutils = None
        print("skipped: mathutils (not installed)", file=sys.stderr)
    for r in rotations:
        expect("scipy", "scipy", r.as_quat(), r.as_matrix(), counts)
        m = quaternions.quat2mat(quaternions.mat2quat(r.as_matrix()))
        expect("transforms3d", "transforms3d", quaternions.mat2quat(r.as_matrix()), m, counts)
        x, y, z, w = r.as_quat()
        expect("jpl", "jpl", [x, y, z, w], jpl_matrix(x, y, z, w), counts)
        if mathutils is not None:
            mq = mathutils.Quaternion((w, x, y, z))
            expect("mathutils", "mathutils", list(mq), [list(row) for row in mq.to_matrix()], counts)
            expect("mathutils euler", "mathutils", list(mq), list(mq.to_euler()), counts)
        from transforms3d import euler

        q4 = quaternions.mat2quat(r.as_matrix())
        expect("transforms3d euler", "transforms3d", q4, list(euler.quat2euler(q4)), counts)
        expect("colmap line", "scipy", r.as_quat(), colmap_line(r), counts)
    # three.js, in one node run: each rotation's quaternion (x, y, z, w) and its matrix, row by row.
    script = "import * as THREE from 'three';\nconst qs = JSON.parse(process.argv[2]);\nconsole.log(JSON.stringify(qs.map((q) => { const t = new THREE.Quaternion(...q); const e = new THREE.Matrix4().makeRotationFromQuaternion(t).elements; const a = new THREE.Euler().setFromQuaternion(t); return [t.toArray(), [0, 1, 2].map((i) => [e[i], e[i + 4], e[i + 8]]), [a.x, a.y, a.z]]; })));\n"
    path = os.path.join(ROOT, "tests", "oracles", ".which.mjs")
    with open(path, "w") as f:
        f.write(script)
    try:
        out = subprocess.run(["node", path, json.dumps([list(r.as_quat()) for r in rotations])], capture_output=True, text=True, check=True)
    finally:
        os.remove(path)
    for q, m, angles in json.loads(out.stdout):
        expect("threejs", "threejs", q, m, counts)
        expect("threejs euler", "threejs", q, angles, counts)
    # None: another rotation's matrix, and a matrix that is no rotation.
    a, b = rotations[0], rotations[1]
    for m, why in ((b.as_matrix(), "not this quaternion's"), (2 * a.as_matrix(), "not a rotation")):
        answer = which(a.as_quat(), m)
        if answer["agree"] or why not in answer.get("none", ""):
            print(f"none: {answer} for another matrix ({why})")
            sys.exit(1)
    counts["none"] = 2
    for library, n in sorted(counts.items()):
        print(f"{library}: {n} pairs answered")


main()
