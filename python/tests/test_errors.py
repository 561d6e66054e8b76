"""Scenes that do not load raise quatray.SceneError with every message the command line
prints; parameters are read and set as --set sets them."""

import pytest

import quatray
from conftest import scene_path

BROKEN = """format: 1
camera: {position: [0, 0, 5], look_at: [0, 0, 0]}
nodes:
  - name: a
    shape: cube
    rotaton: {axis: [0, 0, 1], angle: 30}
  - name: b
    shape: sphere
    rotate: {axis: [0, 0, 1], angle: oops}
"""


def test_scene_error_carries_every_message(cli, tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text(BROKEN)
    with pytest.raises(quatray.SceneError) as raised:
        quatray.load(path)
    messages = raised.value.messages
    done = cli("render", path, "-o", tmp_path / "x.png", check=False)
    assert done.returncode == 2
    assert messages == done.stderr.strip().split("\n")
    assert len(messages) == 3  # every problem at once, in file order
    assert messages[0].startswith(f"{path}:5:12: error: unknown shape \"cube\"")
    assert messages[1].startswith(f"{path}:6:5: error: unknown key \"rotaton\"")
    assert str(raised.value) == "\n".join(messages)
    assert isinstance(raised.value, ValueError)


def test_loads_names_its_text():
    with pytest.raises(quatray.SceneError) as raised:
        quatray.loads(BROKEN)
    assert raised.value.messages[1].startswith("<string>:6:5: error: unknown key \"rotaton\"")


def test_missing_file():
    with pytest.raises(quatray.SceneError) as raised:
        quatray.load("/nonexistent/scene.yaml")
    assert "/nonexistent/scene.yaml" in raised.value.messages[0]


def test_params_and_set(cli, tmp_path):
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    assert scene.params["shoulder"] == 55.0
    assert set(scene.params) == {"shoulder", "elbow", "bend", "wave", "orbit", "moon"}
    before = scene.render_png(width=64, height=36, samples=1)
    assert scene.set(shoulder=20.5, moon=-90) is scene
    assert scene.params["shoulder"] == 20.5 and scene.params["moon"] == -90.0
    out = tmp_path / "set.png"
    cli("render", scene_path("lectures/hierarchy.yaml"), "-o", out, "--width", 64, "--height",
        36, "--samples", 1, "--set", "shoulder=20.5", "--set", "moon=-90")
    after = scene.render_png(width=64, height=36, samples=1)
    assert after == out.read_bytes() and after != before


def test_set_refuses_what_the_cli_refuses():
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    with pytest.raises(ValueError, match="did you mean \"shoulder\""):
        scene.set(shouldr=10)
    with pytest.raises(ValueError, match="shoulder"):
        scene.set(shoulder=1000)  # max 90
    assert scene.params["shoulder"] == 55.0  # a refused value changes nothing


def test_render_size_too_big():
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    with pytest.raises(ValueError):
        scene.render(width=2000000, height=2000000)
