"""A scene keeps its Embree prototypes and top level between renders: built once, at the
first render, and re-posed for every other moment, the pixels still those `quatray
render --time T` writes for each (a scene that moves, one skinned, one with motion blur,
whose instances get new time steps at each moment)."""

import pytest

import quatray
from conftest import scene_path

SMALL = {"width": 96, "height": 54, "samples": 2}


def cli_png(cli, tmp_path, scene, time):
    out = tmp_path / f"cli-{time}.png"
    cli("render", scene, "-o", out, "--width", SMALL["width"], "--height", SMALL["height"],
        "--samples", SMALL["samples"], "--time", time)
    return out.read_bytes()


def with_shutter(tmp_path):
    """The interpolation scene (every node turning) with the camera's shutter open."""
    text = open(scene_path("interpolation.yaml"), encoding="utf-8").read()
    camera = "camera: {position: [0, 2.5, 12.5], look_at: [0, -0.2, 0], fov: 38}"
    assert camera in text
    path = tmp_path / "shutter.yaml"
    path.write_text(text.replace(camera, camera[:-1] + ", shutter: 0.5}"), encoding="utf-8")
    return str(path)


@pytest.mark.parametrize("name", ["lectures/hierarchy.yaml", "skin-twist.yaml", "shutter"])
def test_built_once_and_re_posed(cli, tmp_path, name):
    path = with_shutter(tmp_path) if name == "shutter" else scene_path(name)
    scene = quatray.load(path)
    assert scene._handle.builds == 0
    pictures = []
    for time in [0.5, 1.75, 0.25, 0.25]:
        png = scene.render_png(time=time, **SMALL)
        assert png == cli_png(cli, tmp_path, path, time), f"at {time} s"
        pictures.append(png)
    assert scene._handle.builds == 1
    assert len(set(pictures)) == 3  # the moments differ; the same moment twice is the same


def test_size_and_samples_rebuild_nothing(cli, tmp_path):
    path = scene_path("lectures/hierarchy.yaml")
    scene = quatray.load(path)
    scene.render(time=1.0, width=32, height=18, samples=1)
    assert scene.render_png(time=1.0, **SMALL) == cli_png(cli, tmp_path, path, 1.0)
    assert scene._handle.builds == 1


def test_set_builds_the_new_scene():
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    before = scene.render(**SMALL)
    handle = scene._handle
    scene.set(shoulder=10)
    assert scene._handle is not handle and scene._handle.builds == 0
    after = scene.render(**SMALL)
    assert scene._handle.builds == 1
    assert (before != after).any()


def test_a_failed_pose_builds_afresh_next_time():
    # Past t = 1 the node is scaled beyond what quatray traces: a scene error at that
    # moment only; the moments before it still render, from a build made afresh.
    scene = quatray.loads("""format: 1
output: {width: 32, height: 18, samples: 1}
camera: {position: [0, 0, 6], look_at: [0, 0, 0]}
nodes:
  - {name: grows, shape: box, scale: "=1 + 1e12 * max(0, t - 1)"}
""")
    good = scene.render(time=0.5)
    with pytest.raises(quatray.SceneError):
        scene.render(time=2.0)
    assert (scene.render(time=0.5) == good).all()
    assert scene._handle.builds == 2
