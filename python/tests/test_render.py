"""Scene.render gives the pixels `quatray render` writes: the same PNG bytes from
render_png, and the same values, pixel for pixel, as an array."""

import io

import numpy as np
import pytest
from PIL import Image

import quatray
from conftest import scene_path

# (scene, extra command-line options, the same as render() keywords): labels, a moment
# other than output.time, alpha, motion blur (shutter), a parameter set.
CASES = [
    ("lectures/hierarchy.yaml", [], {}),
    ("lectures/hierarchy.yaml", ["--time", "1.25", "--set", "shoulder=20"],
     {"time": 1.25, "set": {"shoulder": 20}}),
    ("lectures/sandwich.yaml", ["--alpha"], {"alpha": True}),
    ("skin-twist.yaml", ["--time", "0.5"], {"time": 0.5}),
    ("solar-system.yaml", ["--no-labels"], {"labels": False}),
]
SMALL = {"width": 120, "height": 68, "samples": 4}


def cli_png(cli, tmp_path, scene, options):
    out = tmp_path / "cli.png"
    cli("render", scene_path(scene), "-o", out, "--width", SMALL["width"], "--height",
        SMALL["height"], "--samples", SMALL["samples"], *options)
    return out.read_bytes()


@pytest.mark.parametrize("scene,options,keywords", CASES)
def test_render_is_the_cli_png(cli, tmp_path, scene, options, keywords):
    keywords = dict(keywords)
    loaded = quatray.load(scene_path(scene), set=keywords.pop("set", None))
    expected = cli_png(cli, tmp_path, scene, options)
    assert loaded.render_png(**SMALL, **keywords) == expected

    image = loaded.render(**SMALL, **keywords)
    assert image.dtype == np.uint8 and image.shape == (SMALL["height"], SMALL["width"], 4)
    decoded = np.asarray(Image.open(io.BytesIO(expected)).convert("RGBA"))
    assert np.array_equal(image, decoded)
    assert image[..., :3].std() > 5  # a picture, not a blank


def test_render_defaults_are_the_scenes(cli, tmp_path):
    # No size given: output.width/height/samples and output.time, as `quatray render`.
    scene = quatray.load(scene_path("lectures/double-cover.yaml"))
    out = tmp_path / "full.png"
    cli("render", scene_path("lectures/double-cover.yaml"), "-o", out)
    assert scene.render_png() == out.read_bytes()
    assert scene._repr_png_() == out.read_bytes()


def test_loads_is_load(cli, tmp_path):
    path = scene_path("hierarchy.yaml")
    text = open(path, encoding="utf-8").read()
    from_text = quatray.loads(text, path=path)
    assert from_text.render_png(**SMALL) == cli_png(cli, tmp_path, "hierarchy.yaml", [])


def test_linear_is_the_float_image():
    scene = quatray.load(scene_path("lectures/sandwich.yaml"))
    linear = scene.render(**SMALL, linear=True)
    assert linear.dtype == np.float32 and linear.shape == (SMALL["height"], SMALL["width"], 3)
    with_alpha = scene.render(**SMALL, linear=True, alpha=True)
    assert with_alpha.shape[2] == 4
    # sRGB-encoding the linear values gives the 8-bit ones (up to rounding).
    linear = scene.render(**SMALL, linear=True, labels=False)
    srgb = np.where(linear <= 0.0031308, 12.92 * linear,
                    1.055 * np.power(np.clip(linear, 0, 1), 1 / 2.4) - 0.055)
    eight = scene.render(**SMALL, labels=False)[..., :3].astype(np.float64)
    assert np.abs(np.clip(srgb, 0, 1) * 255 - eight).max() <= 0.5 + 1e-3


def test_animate_is_render_at_each_time():
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"))
    times = [0.0, 0.5, 2.0]
    frames = list(scene.animate(times, **SMALL))
    assert len(frames) == 3
    for t, frame in zip(times, frames):
        assert np.array_equal(frame, scene.render(time=t, **SMALL))
    assert not np.array_equal(frames[0], frames[2])
