#!/usr/bin/env python3
# %% [markdown]
# # Slerp in quatray and in SciPy
#
# A notebook-style example (cells marked `# %%`; Jupyter, VS Code and jupytext open it as
# a notebook, and it runs as a plain script): the interpolation lecture's scene rendered
# into an array, its slerp node's keys handed to SciPy's `Slerp`, the two compared at 200
# moments, and the rotation angle of each interpolation method plotted against time.
#
#     PYTHONPATH=build/release/python /usr/bin/python3 docs/python-example.py [OUT_DIR]
#
# Writes OUT_DIR/interpolation.png (the render) and OUT_DIR/angles.png (the plot),
# default out/python-example; prints the largest difference between the two slerps.

# %%
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed: the figures go to files
import matplotlib.pyplot as plt
import numpy as np
from scipy.spatial.transform import Rotation, Slerp

import quatray

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "out/python-example"
os.makedirs(out, exist_ok=True)

# %% [markdown]
# The scene: five copies of one object, each turned through the same three keys (0, 2 and
# 4 s) by another interpolation method. Its parameters are the keys' Euler angles.

# %%
scene = quatray.load(os.path.join(here, "../scenes/lectures/interpolation.yaml"))
print("parameters:", scene.params)
image = scene.render(time=2.5, width=640, height=360)  # (360, 640, 4) uint8
plt.imsave(os.path.join(out, "interpolation.png"), image)

# %% [markdown]
# quatray's poses as data: `explain` gives every node's local and world rotation as a
# quaternion [w, x, y, z] (scalar first), axis, angle in degrees and matrix.


# %%
def node(pose, name):
    return next(n for n in pose["nodes"] if n["name"] == name)


def rotation(q):
    """A quatray quaternion [w, x, y, z] as SciPy's Rotation, which takes [x, y, z, w]."""
    w, x, y, z = q
    return Rotation.from_quat([x, y, z, w])


key_times = [0.0, 2.0, 4.0]
keys = Rotation.concatenate(
    [rotation(node(scene.explain(time=t), "slerp")["local"]["q"]) for t in key_times])
scipy_slerp = Slerp(key_times, keys)

# %% [markdown]
# The same keys through both slerps, at 200 moments between the first key and the last:
# the angle of the rotation taking one result to the other.

# %%
times = np.linspace(0.0, 4.0, 200)
poses = [scene.explain(time=t) for t in times]
ours = Rotation.concatenate([rotation(node(p, "slerp")["local"]["q"]) for p in poses])
theirs = scipy_slerp(times)
difference = np.degrees((ours.inv() * theirs).magnitude())
print(f"quatray slerp vs SciPy Slerp: largest difference {difference.max():.3g} degrees "
      f"over {len(times)} moments")

# %% [markdown]
# Each method's rotation angle against time: slerp and SciPy's lie on each other; the
# others leave the keys at other rates, or (euler, matrix) on other paths.

# %%
fig, ax = plt.subplots(figsize=(8, 4.5))
for method in ["slerp", "squad", "nlerp", "euler", "matrix"]:
    ax.plot(times, [node(p, method)["local"]["angle"] for p in poses], label=f"quatray {method}")
ax.plot(times, np.degrees(theirs.magnitude()), "k:", linewidth=2, label="SciPy Slerp")
ax.set_xlabel("time (s)")
ax.set_ylabel("rotation angle (degrees)")
ax.set_title("The same three keys, five interpolations")
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(out, "angles.png"), dpi=100)
print("wrote", os.path.join(out, "interpolation.png"), "and", os.path.join(out, "angles.png"))
