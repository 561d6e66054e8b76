"""docs/python-example.py, the notebook-style example, runs headless: SciPy's Slerp and
quatray's agree on the lecture scene's keys, and it writes its render and its plot."""

import os
import re
import subprocess
import sys

from conftest import SOURCE


def test_example_runs_headless(tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("DISPLAY", None)
    done = subprocess.run([sys.executable, str(SOURCE / "docs/python-example.py"), str(tmp_path)],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, done.stderr
    difference = float(re.search(r"largest difference (\S+) degrees", done.stdout).group(1))
    assert difference < 1e-9
    for name in ["interpolation.png", "angles.png"]:
        data = (tmp_path / name).read_bytes()
        assert data.startswith(b"\x89PNG") and len(data) > 10000
