"""Scene.from_dict: the YAML's structure as Python values, the same scene as the file,
and errors that name key paths."""

import numpy as np
import pytest

import quatray

SCENE = {
    "format": 1,
    "output": {"width": 96, "height": 54, "samples": 2},
    "camera": {"position": [0, 1.5, 6], "look_at": [0, 0, 0], "fov": 40},
    "lights": [{"type": "directional", "direction": [-1, -2, -1], "intensity": 0.9}],
    "nodes": [
        {"name": "base", "shape": "box", "rotate": {"axis": [0, 1, 0], "angle": 30}},
        {"name": "arm", "shape": "sphere", "translate": (1.5, 0, 0)},
        {"name": "tip", "shape": "cone", "rotate": {"axis": np.array([0.0, 0.0, 1.0]),
                                                     "angle": np.float64(45)}},
    ],
}

YAML = """format: 1
output: {width: 96, height: 54, samples: 2}
camera: {position: [0, 1.5, 6], look_at: [0, 0, 0], fov: 40}
lights:
  - {type: directional, direction: [-1, -2, -1], intensity: 0.9}
nodes:
  - {name: base, shape: box, rotate: {axis: [0, 1, 0], angle: 30}}
  - {name: arm, shape: sphere, translate: [1.5, 0, 0]}
  - {name: tip, shape: cone, rotate: {axis: [0, 0, 1], angle: 45}}
"""


def broken(**changes):
    d = {k: v for k, v in SCENE.items()}
    d["nodes"] = [dict(n) for n in SCENE["nodes"]]
    for node, (key, value) in changes.items():
        d["nodes"][int(node[1:])][key] = value
    return d


def test_dict_is_the_yaml():
    from_dict = quatray.Scene.from_dict(SCENE)
    from_text = quatray.loads(YAML)
    assert np.array_equal(from_dict.render(), from_text.render())
    assert from_dict.explain() == from_text.explain()
    assert from_dict.render()[..., :3].std() > 5


def test_error_names_the_key_path():
    with pytest.raises(quatray.SceneError) as raised:
        quatray.Scene.from_dict(broken(n2=("rotate", {"axis": [0, 0, 1], "angle": "oops"})))
    (message,) = raised.value.messages
    assert message.startswith("nodes[2].rotate.angle: error: "), message


def test_every_error_at_once():
    d = broken(n0=("rotaton", {"axis": [0, 0, 1], "angle": 3}), n1=("shape", "cube"))
    d["nodes"][2]["rotate"] = {"axis": [0, 0, 1, 5], "angle": 10}
    with pytest.raises(quatray.SceneError) as raised:
        quatray.Scene.from_dict(d)
    paths = [m.split(": error: ")[0] for m in raised.value.messages]
    assert paths[0] == "nodes[0].rotaton", raised.value.messages
    assert paths[1] == "nodes[1].shape", raised.value.messages
    assert paths[2].startswith("nodes[2].rotate.axis"), raised.value.messages
    assert "did you mean \"rotate\"" in raised.value.messages[0]
    assert "<dict>" not in "\n".join(raised.value.messages)


def test_not_a_scene_value():
    with pytest.raises(TypeError, match="nodes\\[0\\].shape"):
        quatray.Scene.from_dict(broken(n0=("shape", object())))
    with pytest.raises(TypeError):
        quatray.Scene.from_dict([1, 2])


def test_dict_params_and_set():
    d = dict(SCENE, params={"turn": {"value": 30, "min": 0, "max": 90}})
    d["nodes"] = [dict(SCENE["nodes"][0], rotate={"axis": [0, 1, 0], "angle": "$turn"})]
    scene = quatray.Scene.from_dict(d)
    assert scene.params == {"turn": 30.0}
    q30 = scene.explain()["nodes"][0]["world"]["q"]
    scene.set(turn=60)
    assert scene.params == {"turn": 60.0}
    assert scene.explain()["nodes"][0]["world"]["angle"] == pytest.approx(60)
    assert scene.explain()["nodes"][0]["world"]["q"] != q30
    with pytest.raises(ValueError):
        scene.set(turn=100)
