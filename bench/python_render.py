#!/usr/bin/env python3
"""A render from Python against the same image from the command line (issue 24's speed).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_render.py \
        [SCENE] [--width W --height H --samples N] [--runs R]

For each run: `quatray render SCENE -o tmp.png` (its wall time and the frame_s it prints,
the tracing alone) and `scene.render()` in this process (its wall time: device, BVHs,
tracing, labels, the 8-bit values). Prints the medians and the ratio of Python's render
to the CLI's wall time less the process start and the scene's loading, which Python
does not do per call (measured as the wall time of `quatray explain --json SCENE`, which
starts, loads and poses the scene and builds nothing). The CLI's PNG writing stays in."""

import argparse
import os
import re
import statistics
import subprocess
import tempfile
import time

import quatray

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get("QUATRAY_BINARY", os.path.join(HERE, "../build/release/src/quatray"))


def cli_render(scene, size, out):
    start = time.monotonic()
    done = subprocess.run([BINARY, "render", scene, "-o", out, "--width", str(size[0]),
                           "--height", str(size[1]), "--samples", str(size[2])],
                          capture_output=True, text=True, check=True)
    wall = time.monotonic() - start
    return wall, float(re.search(r"frame_s=([0-9.]+)", done.stderr).group(1))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("scene", nargs="?", default=os.path.join(HERE, "../scenes/showcase.yaml"))
    p.add_argument("--width", type=int, default=960)
    p.add_argument("--height", type=int, default=540)
    p.add_argument("--samples", type=int, default=16)
    p.add_argument("--runs", type=int, default=5)
    a = p.parse_args()
    size = (a.width, a.height, a.samples)
    scene = quatray.load(a.scene)
    scene.render(width=8, height=8, samples=1)  # fonts and TBB's threads, once
    cli_wall, cli_frame, cli_fixed, py_wall = [], [], [], []
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "frame.png")
        for _ in range(a.runs):
            wall, frame = cli_render(a.scene, size, out)
            cli_wall.append(wall)
            cli_frame.append(frame)
            start = time.monotonic()
            subprocess.run([BINARY, "explain", "--json", a.scene], capture_output=True,
                           check=True)
            cli_fixed.append(time.monotonic() - start)
            start = time.monotonic()
            scene.render(width=a.width, height=a.height, samples=a.samples)
            py_wall.append(time.monotonic() - start)
    m = statistics.median
    cli_image = m(cli_wall) - m(cli_fixed)
    print(f"{os.path.basename(a.scene)} {a.width}x{a.height} {a.samples} spp, {a.runs} runs "
          f"(medians): CLI wall {m(cli_wall):.3f} s, frame_s {m(cli_frame):.3f} s, "
          f"explain wall {m(cli_fixed):.3f} s; Python render {m(py_wall):.3f} s; "
          f"Python / (CLI wall - explain wall) = {m(py_wall) / cli_image:.3f}")


if __name__ == "__main__":
    main()
