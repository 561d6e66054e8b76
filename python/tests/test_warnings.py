"""What the command line prints as warnings (the loader's, the labels') reaches Python as
warnings.warn with the category quatray.SceneWarning, the same lines, and not on stderr."""

import base64
import json
import struct
import warnings

import pytest

import quatray


def morph_gltf(folder):
    """A triangle with a morph target, which quatray says it does not draw."""
    base = [0, 0, 0, 1, 0, 0, 0, 1, 0]
    target = [0, 0, 0.5] * 3
    data = struct.pack("<18f", *base, *target)
    gltf = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"name": "tri", "primitives": [
            {"attributes": {"POSITION": 0}, "targets": [{"POSITION": 1}]}]}],
        "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64,"
                     + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0.5], "max": [0, 0, 0.5]}],
    }
    path = folder / "tri.gltf"
    path.write_text(json.dumps(gltf))
    return path


def scene_importing(folder, model):
    path = folder / "scene.yaml"
    path.write_text(f"""format: 1
output: {{width: 64, height: 36, samples: 1}}
camera: {{position: [0, 0, 4], look_at: [0, 0, 0]}}
nodes:
  - {{name: model, import: {model.name}}}
""")
    return path


def scene_warnings(call):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = call()
    return result, [w for w in caught if issubclass(w.category, quatray.SceneWarning)], caught


@pytest.mark.parametrize("how", ["scene", "model"])
def test_loader_warning_is_a_scene_warning(cli, tmp_path, capfd, how):
    model = morph_gltf(tmp_path)
    path = scene_importing(tmp_path, model) if how == "scene" else model
    expected = cli("explain", path).stderr.strip().split("\n")
    assert len(expected) == 1 and ": warning: meshes[0] (\"tri\") has morph targets" in expected[0]
    capfd.readouterr()
    scene, ours, caught = scene_warnings(lambda: quatray.load(path))
    assert [str(w.message) for w in ours] == expected
    assert ours[0].filename == __file__  # attributed to the caller's line, not the package's
    assert capfd.readouterr().err == ""  # not on stderr as well
    assert issubclass(quatray.SceneWarning, UserWarning)
    # set() loads again, and so warns again.
    _, again, _ = scene_warnings(lambda: scene.set())
    assert [str(w.message) for w in again] == expected


def test_warnings_can_be_errors(tmp_path):
    path = scene_importing(tmp_path, morph_gltf(tmp_path))
    with warnings.catch_warnings():
        warnings.simplefilter("error", quatray.SceneWarning)
        with pytest.raises(quatray.SceneWarning, match="morph targets"):
            quatray.load(path)


LABELS = """format: 1
output: {width: 320, height: 180, samples: 1}
camera: {position: [0, 0, 5], look_at: [0, 0, 0]}
nodes:
  - {name: box, shape: box}
labels:
  - {text: inside, at: [10, 10]}
  - {text: outside, at: [400, 10]}
"""


def test_label_warning_from_render(cli, tmp_path, capfd):
    path = tmp_path / "labels.yaml"
    path.write_text(LABELS)
    done = cli("render", path, "-o", tmp_path / "x.png")
    expected = [line for line in done.stderr.split("\n") if ": warning: " in line]
    assert expected == [f"{path}:8:5: warning: labels[1] is not drawn: it lies outside the image"]
    scene = quatray.load(path)
    capfd.readouterr()
    for call in [scene.render, scene.render_png]:
        _, ours, _ = scene_warnings(call)
        assert [str(w.message) for w in ours] == expected
    assert capfd.readouterr().err == ""
    # Without labels nothing is drawn, so nothing is warned of.
    _, ours, _ = scene_warnings(lambda: scene.render(labels=False))
    assert ours == []


def test_dict_warning_names_the_key_path():
    d = {"format": 1, "output": {"width": 320, "height": 180, "samples": 1},
         "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
         "nodes": [{"name": "box", "shape": "box"}],
         "labels": [{"text": "inside", "at": [10, 10]}, {"text": "outside", "at": [400, 10]}]}
    _, ours, _ = scene_warnings(lambda: quatray.Scene.from_dict(d).render())
    assert [str(w.message) for w in ours] == [
        "labels[1]: warning: labels[1] is not drawn: it lies outside the image"]
