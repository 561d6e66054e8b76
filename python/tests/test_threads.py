"""A render lets other Python threads run (the GIL is released), Ctrl-C stops it between
tiles as KeyboardInterrupt, and repeated renders do not grow the process."""

import os
import signal
import threading
import time

import numpy as np

import quatray
from conftest import scene_path


def test_gil_released_while_rendering():
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    counted = [0]
    running = threading.Event()
    done = threading.Event()

    def count():
        running.set()
        while not done.is_set():
            counted[0] += 1

    other = threading.Thread(target=count)
    other.start()
    running.wait()
    before = counted[0]
    start = time.monotonic()
    scene.render(width=480, height=270, samples=16)
    elapsed = time.monotonic() - start
    during = counted[0] - before
    done.set()
    other.join()
    # Held for the whole render, the GIL would have let the counter run for at most a
    # switch interval (5 ms) of the call.
    assert elapsed > 0.1
    assert during > 10000, f"the other thread counted {during} in {elapsed:.2f} s"


def test_keyboard_interrupt_stops_between_tiles():
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    # Far more work than the test waits for: 1920x1080 at 256 samples takes minutes here.
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    try:
        scene.render(width=1920, height=1080, samples=256)
        raised = False
    except KeyboardInterrupt:
        raised = True
    elapsed = time.monotonic() - start
    timer.join()
    assert raised
    assert elapsed < 5.0, f"stopped only after {elapsed:.2f} s"
    # Nothing stays stopped: the next render is whole, from the BVHs the stopped one built.
    image = scene.render(width=64, height=36, samples=1)
    assert image.shape == (36, 64, 4) and image[..., :3].std() > 5
    assert scene._handle.builds == 1


def resident_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_memory_flat_over_200_renders():
    # 160x90: an image kept per call by mistake (57 kB as uint8, 230 kB as the renderer's
    # floats), or a build, would grow the process by 11 MB or more over 200 renders.
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    size = {"width": 160, "height": 90, "samples": 1}
    times = [0.05 * (k % 41) for k in range(200)]  # each at another moment: re-posed

    def renders():
        for t in times:
            image = scene.render(time=t, **size)
        return image

    first = scene.render(time=0.0, **size)
    # Allocators and caches (fonts, the labels' texts at these moments, malloc's arenas
    # for the threads each call and TBB use) settle first: measured, by up to 1.5 MB over
    # the first 200 renders and 0.1 to 0.6 MB over the next on a quiet machine, 2.2 MB
    # once while other builds kept both cores busy (the threads then touch more arenas).
    # The bound, 5 MB, stays under half the smallest leak it is for.
    renders()
    before = resident_bytes()
    image = renders()
    grown = resident_bytes() - before
    assert np.array_equal(scene.render(time=0.0, **size), first)
    assert not np.array_equal(image, first)
    assert scene._handle.builds == 1
    assert grown < 5 * 1024 * 1024, f"grew by {grown / 1e6:.1f} MB over 200 renders"


def test_two_threads_render_at_once():
    scenes = [quatray.load(scene_path("hierarchy.yaml")),
              quatray.load(scene_path("lectures/sandwich.yaml"))]
    alone = [s.render(width=96, height=54, samples=2) for s in scenes]
    together = [None, None]

    def render(k):
        together[k] = scenes[k].render(width=96, height=54, samples=2)

    threads = [threading.Thread(target=render, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(a, b) for a, b in zip(alone, together))


def test_two_threads_render_one_scene():
    # They share the scene's kept instances, re-posed for each moment: the renders take
    # turns, and each is its moment's picture.
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    times = [0.25, 1.5, 2.75, 4.0]
    alone = {t: scene.render(time=t, width=96, height=54, samples=2) for t in times}
    together = {}

    def render(ts):
        for t in ts:
            together[t] = scene.render(time=t, width=96, height=54, samples=2)

    threads = [threading.Thread(target=render, args=(ts,)) for ts in (times, times[::-1])]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(np.array_equal(alone[t], together[t]) for t in times)
    assert len({alone[t].tobytes() for t in times}) == len(times)
    assert scene._handle.builds == 1
