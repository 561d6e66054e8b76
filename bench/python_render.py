#!/usr/bin/env python3
"""A render from Python against the same image from the command line (issue 24's speed:
at most 5 % over the CLI's frame time, nothing per call that grows with the calls).

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_render.py \
        [SCENE] [--width W --height H --samples N] [--runs R] [--step S]

Each run renders the moment output.time + k * S (k = 0, 1, ...; S = 0 by default: the
same moment) twice, interleaved: `quatray render SCENE --time T -o tmp.png`, from which
it takes frame_s (the tracing, as the summary line prints it) and its wall time, and
`scene.render(time=T)` on one scene loaded once in this process, whose wall time counts
everything a call does: posing the kept instances, tracing, labels, the 8-bit array, the
thread and GIL handling. The first Python call builds the scene's BVHs and is reported
apart; later ones reuse them. Prints the medians and Python's wall over the CLI's
frame_s."""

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


def cli_render(scene, size, t, out):
    start = time.perf_counter()
    done = subprocess.run([BINARY, "render", scene, "-o", out, "--width", str(size[0]),
                           "--height", str(size[1]), "--samples", str(size[2]),
                           "--time", repr(t)],
                          capture_output=True, text=True, check=True)
    wall = time.perf_counter() - start
    return wall, float(re.search(r"frame_s=([0-9.]+)", done.stderr).group(1))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("scene", nargs="?", default=os.path.join(HERE, "../scenes/showcase.yaml"))
    p.add_argument("--width", type=int, default=960)
    p.add_argument("--height", type=int, default=540)
    p.add_argument("--samples", type=int, default=16)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--step", type=float, default=0.0)
    a = p.parse_args()
    size = (a.width, a.height, a.samples)
    scene = quatray.load(a.scene)
    start_time = quatray.load(a.scene)._handle.time
    start = time.perf_counter()
    scene.render(time=start_time, width=a.width, height=a.height, samples=a.samples)
    first = time.perf_counter() - start
    cli_wall, cli_frame, py_wall = [], [], []
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "frame.png")
        for k in range(a.runs):
            t = start_time + (k + 1) * a.step
            wall, frame = cli_render(a.scene, size, t, out)
            cli_wall.append(wall)
            cli_frame.append(frame)
            start = time.perf_counter()
            scene.render(time=t, width=a.width, height=a.height, samples=a.samples)
            py_wall.append(time.perf_counter() - start)
    assert scene._handle.builds == 1
    m = statistics.median
    print(f"{os.path.basename(a.scene)} {a.width}x{a.height} {a.samples} spp, {a.runs} runs, "
          f"step {a.step} s (medians): CLI wall {m(cli_wall):.3f} s, CLI frame_s "
          f"{m(cli_frame):.3f} s; Python render {m(py_wall):.3f} s (first, with the build: "
          f"{first:.3f} s); Python / CLI frame_s = {m(py_wall) / m(cli_frame):.3f}")


if __name__ == "__main__":
    main()
