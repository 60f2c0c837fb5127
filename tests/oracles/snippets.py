"""The snippets of `hypercam conventions`, run in the real libraries (issue 22).

For each state (every lesson's key state, then a sample of random cameras), each snippet that
can run here is run as it stands, and what it prints (three lines of the matrix, then a
camera's translation) must equal the entry's `matrix` and `translation` to 1e-6:
  - Python: scipy, transforms3d, OpenCV (cv2), pycolmap, numpy (jpl), mathutils where it is
    installed (Blender's, built from source: it needs Eigen's headers);
  - JavaScript: three.js (threejs, gltf, and OpenGL's cameras: opengl, opengl_view, nerf);
  - C++: Eigen, compiled with g++;
  - Rust: glam, compiled with cargo (offline, the workspace's glam).
Each Python snippet runs in a namespace of its own in this process; the others are gathered
into one program per language (one compile), each snippet its own function or file.

The rest (MATLAB, Unity, Unreal, Godot, PyTorch3D, ROS's tf_transformations) do not install
here: the Rust tests and scipy_conventions.py check their numbers against their documented
formulas. Usage: python3 snippets.py PATH/TO/hypercam ROOT [SAMPLES]. Prints one line per
system run, and exits 1 on the first disagreement, naming the state.
"""

import contextlib
import io
import os
import re
import shutil
import subprocess
import sys

import numpy as np

import states as states_mod

HYPERCAM, ROOT = sys.argv[1], sys.argv[2]
SAMPLES = int(sys.argv[3]) if len(sys.argv) > 3 else 10
TOL = 1e-6
WORK = os.path.join(ROOT, "target", "snippets")

PYTHON = {"scipy", "transforms3d", "opencv", "colmap", "jpl", "mathutils", "blender_camera"}
JAVASCRIPT = {"threejs", "gltf", "opengl", "opengl_view", "nerf"}


def run(*args):
    return states_mod.run(HYPERCAM, *args)


def states():
    return states_mod.states(HYPERCAM, SAMPLES, 2222)


def printed(text):
    return [[float(v) for v in line.split()] for line in text.strip().splitlines()]


def compare(name, state, entry, lines):
    want = entry["matrix"] + ([entry["translation"]] if entry["kind"] == "camera" else [])
    got = np.array(lines, dtype=float) if lines and all(len(l) == 3 for l in lines) else None
    if got is None or got.shape != (len(want), 3) or not np.allclose(got, want, atol=TOL, rtol=0):
        print(f"{name}: the snippet printed {lines}, the entry says {want} (state '{state}')")
        sys.exit(1)


def installed(module):
    try:
        __import__(module)
        return True
    except ImportError:
        return False


def main():
    all_states = list(states())
    entries = [(s, {e["name"]: e for e in run("conventions", s)["conventions"]}) for s in all_states]
    counts = {}
    skipped = []
    python = set(PYTHON)
    if not installed("mathutils"):
        python -= {"mathutils", "blender_camera"}
        skipped.append("mathutils and blender_camera (mathutils is not installed)")
    # Python: each snippet in a namespace of its own.
    for state, by_name in entries:
        for name in sorted(python):
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                exec(compile(by_name[name]["snippet"], f"<{name}>", "exec"), {"__name__": "__snippet__"})
            compare(name, state, by_name[name], printed(out.getvalue()))
            counts[name] = counts.get(name, 0) + 1
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    # JavaScript: a module each, run by node from the repository (three.js from its node_modules).
    js_dir = os.path.join(ROOT, "tests", "oracles", ".snippets")
    shutil.rmtree(js_dir, ignore_errors=True)
    os.makedirs(js_dir)
    try:
        for k, (state, by_name) in enumerate(entries):
            for name in sorted(JAVASCRIPT):
                path = os.path.join(js_dir, f"{name}-{k}.mjs")
                with open(path, "w") as f:
                    f.write(by_name[name]["snippet"])
                out = subprocess.run(["node", path], capture_output=True, text=True)
                assert out.returncode == 0, f"{name} (state '{state}'): {out.stderr}"
                compare(name, state, by_name[name], printed(out.stdout))
                counts[name] = counts.get(name, 0) + 1
    finally:
        shutil.rmtree(js_dir, ignore_errors=True)
    # C++ (Eigen): every snippet a function of one program, separated by a marker line.
    cpp = ["#include <cstdio>"]
    calls = []
    for k, (_, by_name) in enumerate(entries):
        body = by_name["eigen"]["snippet"].replace("int main()", f"static void snippet_{k}()")
        cpp.append(body)
        calls.append(f'  snippet_{k}(); std::printf("--\\n");')
    cpp.append("int main() {\n" + "\n".join(calls) + "\n}\n")
    source = os.path.join(WORK, "eigen.cpp")
    with open(source, "w") as f:
        f.write("\n".join(cpp))
    binary = os.path.join(WORK, "eigen")
    build = subprocess.run(["g++", "-std=c++17", "-O1", "-I/usr/include/eigen3", source, "-o", binary], capture_output=True, text=True)
    assert build.returncode == 0, f"g++ could not build the Eigen snippets (apt-get install g++ libeigen3-dev): {build.stderr[:2000]}"
    check_blocks("eigen", entries, subprocess.run([binary], capture_output=True, text=True, check=True).stdout, counts)
    # Rust (glam): every snippet a module of one crate, built offline with the workspace's glam.
    crate = os.path.join(WORK, "glam-snippets")
    os.makedirs(os.path.join(crate, "src"))
    glam = re.search(r'name = "glam"\nversion = "([^"]+)"', open(os.path.join(ROOT, "Cargo.lock")).read()).group(1)
    with open(os.path.join(crate, "Cargo.toml"), "w") as f:
        f.write(f'[package]\nname = "glam-snippets"\nversion = "0.0.0"\nedition = "2021"\n\n[dependencies]\nglam = "={glam}"\n\n[workspace]\n')
    mods, calls = [], []
    for k, (_, by_name) in enumerate(entries):
        mods.append(f"mod snippet_{k} {{\n" + by_name["glam"]["snippet"].replace("fn main()", "pub fn main()") + "}\n")
        calls.append(f'    snippet_{k}::main();\n    println!("--");')
    with open(os.path.join(crate, "src", "main.rs"), "w") as f:
        f.write("\n".join(mods) + "\nfn main() {\n" + "\n".join(calls) + "\n}\n")
    cargo = subprocess.run(["cargo", "run", "--quiet", "--offline", "--release"], cwd=crate, capture_output=True, text=True, env={**os.environ, "CARGO_TARGET_DIR": os.path.join(WORK, "target")})
    assert cargo.returncode == 0, f"the glam snippets did not build or run: {cargo.stderr[:2000]}"
    check_blocks("glam", entries, cargo.stdout, counts)
    for name, n in sorted(counts.items()):
        print(f"{name}: {n} states agree")
    for s in skipped:
        print(f"skipped: {s}", file=sys.stderr)


def check_blocks(name, entries, stdout, counts):
    blocks = stdout.split("--\n")[:-1]
    assert len(blocks) == len(entries), f"{name}: {len(blocks)} outputs for {len(entries)} snippets"
    for (state, by_name), block in zip(entries, blocks):
        compare(name, state, by_name[name], printed(block))
        counts[name] = counts.get(name, 0) + 1


main()
