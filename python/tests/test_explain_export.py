"""Scene.explain is `quatray explain --json` as a dict; Scene.export is the mesh
`quatray export` writes."""

import json

import numpy as np
import pytest

import quatray
from conftest import scene_path


@pytest.mark.parametrize("scene,time", [("lectures/hierarchy.yaml", None),
                                        ("lectures/interpolation.yaml", 1.3),
                                        ("random-rotations.yaml", 0.0),
                                        ("skin-twist.yaml", 0.75)])
def test_explain_is_the_cli_json(cli, scene, time):
    args = ["explain", "--json", scene_path(scene)] + ([] if time is None else ["--time", time])
    expected = json.loads(cli(*args).stdout)
    got = quatray.load(scene_path(scene)).explain(time=time)
    assert got == expected
    assert got["nodes"] and len(got["nodes"][0]["world"]["q"]) == 4


def test_explain_follows_set(cli):
    scene = quatray.load(scene_path("lectures/hierarchy.yaml"), set={"elbow": 10})
    expected = json.loads(cli("explain", "--json", scene_path("lectures/hierarchy.yaml"),
                              "--set", "elbow=10").stdout)
    assert scene.explain() == expected


def read_ply(path):
    """Vertices (float32 as float64) and triangles of quatray's binary little-endian PLY."""
    data = path.read_bytes()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    vertices = int(next(h for h in header if h.startswith("element vertex")).split()[2])
    faces = int(next(h for h in header if h.startswith("element face")).split()[2])
    v = np.frombuffer(data, dtype="<f4", count=vertices * 3, offset=end).reshape(-1, 3)
    record = np.dtype([("n", "u1"), ("i", "<i4", 3)])
    f = np.frombuffer(data, dtype=record, count=faces, offset=end + vertices * 12)
    assert (f["n"] == 3).all()
    return v.astype(np.float64), f["i"].astype(np.int64)


@pytest.mark.parametrize("scene,time", [("hierarchy.yaml", 0.0), ("skin-bend.yaml", 1.0),
                                        ("random-rotations.yaml", 0.0)])
def test_export_is_the_cli_ply(cli, tmp_path, scene, time):
    out = tmp_path / "mesh.ply"
    cli("export", scene_path(scene), "-o", out, "--time", time)
    expected_v, expected_f = read_ply(out)
    vertices, triangles = quatray.load(scene_path(scene)).export(time=time)
    assert vertices.dtype == np.float64 and vertices.shape[1] == 3
    assert triangles.dtype == np.int64 and triangles.shape[1] == 3
    assert np.array_equal(vertices, expected_v)
    assert np.array_equal(triangles, expected_f)
    assert len(triangles) > 0 and triangles.max() < len(vertices)
    # float64 holding float32 values, exactly: what the PLY file holds.
    assert np.array_equal(vertices.astype(np.float32).astype(np.float64), vertices)
