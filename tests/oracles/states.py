"""What the conventions' oracles share: running the CLI, and the states they check (every
lesson's key state, then random cameras from a fixed seed)."""

import json
import subprocess

import numpy as np


def run(hypercam, *args):
    """The JSON `hypercam ARGS` prints (it must succeed)."""
    out = subprocess.run([hypercam, *args], capture_output=True, text=True)
    assert out.returncode == 0, f"hypercam {' '.join(args)}: {out.stderr}"
    return json.loads(out.stdout)


def states(hypercam, samples, seed):
    """Every lesson's key states, then `samples` random cameras (q, target, distance)."""
    for lesson in run(hypercam, "lessons"):
        for key in lesson["key_states"]:
            yield key["state"]
    rng = np.random.default_rng(seed)
    for _ in range(samples):
        q = rng.normal(size=4)
        target = rng.uniform(-3, 3, size=3)
        dist = float(rng.uniform(0.5, 20))
        yield f"q={','.join(repr(float(x)) for x in q)}&target={','.join(repr(float(x)) for x in target)}&dist={dist!r}"
